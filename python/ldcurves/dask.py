"""The L2 family of a ``dask.array`` of shape ``(n, d)``, on any dask
scheduler (a laptop's threads, a ``LocalCluster``, a cluster through
dask-jobqueue): ``pip install ldcurves[dask]``.

The double sum is split into the upper triangle of block pairs: for ``B``
row blocks, ``B (B + 1) / 2`` tasks, each the exact partial of one block
(``I == J``) or one pair of blocks, then one reduction. The partials are
exact superaccumulators (docs/qmc.md section 3), so the value is the same
bits for every chunking, scheduler, worker count and order of completion,
and equals ``ldcurves.discrepancy(x, exact=True)`` of the whole array in
memory. Blocks are never concatenated; each task holds two blocks. The
kernels run on one thread inside a task with the GIL released (give the
workers one thread per core).
"""

from __future__ import annotations

from typing import Optional

import numpy as np

from . import _ldcurves
from ._api import ArrayLike, _weights


def _check(block: np.ndarray, index: int, offset: int) -> np.ndarray:
    # a block unpickled on a worker may be unaligned: copy it then
    a = np.require(block, dtype=np.float64, requirements=["C", "A"])
    bad = ~np.isfinite(a) | (a < 0.0) | (a > 1.0)
    if bad.any():
        r, c = (int(v) for v in np.argwhere(bad)[0])
        raise ValueError(
            f"block {index}: row {offset + r} (row {r} of the block), column {c}: "
            f"value {a[r, c]} is not a finite number in [0, 1]"
        )
    return a


def _partial(x, y, ix, iy, ox, oy, method, w, o, alpha):
    a = _check(x, ix, ox)
    b = None if y is None else _check(y, iy, oy)
    return _ldcurves._l2_partial(a, b, method, w, o, alpha)


def _combine(parts, n, d, method, w, o, alpha):
    return _ldcurves._l2_combine(list(parts), n, d, method, w, o, alpha)


def discrepancy(
    x,
    *,
    method: str = "CD",
    weights: Optional[ArrayLike] = None,
    order_weights: Optional[ArrayLike] = None,
    alpha: Optional[int] = None,
    block_rows: Optional[int] = None,
    compute: bool = True,
):
    """The L2 discrepancy (``method`` and weights as
    :func:`ldcurves.discrepancy`, scipy's output form) of the dask array
    ``x``, ``(n, d)``, chunked along rows only (``block_rows`` rechunks).
    ``compute=False`` returns the ``dask.delayed`` value instead."""
    import dask
    import dask.array as da

    if not isinstance(x, da.Array):
        raise ValueError("x must be a dask.array (for numpy arrays use ldcurves.discrepancy)")
    if x.ndim != 2:
        raise ValueError(f"x must be 2-D (n points, d coordinates), got {x.ndim} dimension(s)")
    if block_rows is not None:
        if int(block_rows) < 1:
            raise ValueError(f"block_rows = {block_rows}: a number of rows >= 1")
        x = x.rechunk((int(block_rows), -1))
    if len(x.chunks[1]) != 1:
        raise ValueError(
            f"x is chunked along its second axis ({len(x.chunks[1])} chunks of columns); "
            "chunk along rows only: x.rechunk({1: -1}) or block_rows="
        )
    n, d = (int(v) for v in x.shape)
    if n == 0 or d == 0:
        raise ValueError(f"an array of shape ({n}, {d}): at least one point of at least one coordinate is needed")
    w, o = _weights(weights, order_weights)
    a = None if alpha is None else int(alpha)
    blocks = x.to_delayed().ravel()
    offsets = np.concatenate([[0], np.cumsum(x.chunks[0])]).astype(int)
    task = dask.delayed(_partial, pure=True)
    parts = []
    for i in range(len(blocks)):
        parts.append(task(blocks[i], None, i, None, int(offsets[i]), 0, method, w, o, a))
        for j in range(i + 1, len(blocks)):
            parts.append(task(blocks[i], blocks[j], i, j, int(offsets[i]), int(offsets[j]), method, w, o, a))
    value = dask.delayed(_combine, pure=True)(parts, n, d, method, w, o, a)
    return value.compute() if compute else value
