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

Appending rows: ``discrepancy(x, state=True)`` returns a
:class:`DiscrepancyState` (the value and the merged exact partial of
``x``); ``update_discrepancy(y, x, state)`` adds the rows ``y`` after
``x`` with only the new pairs (``x`` blocks against ``y`` blocks, and ``y``
with itself), and its value has the bits of the whole set computed at once.

The star discrepancy: ``star_bounds(x, gap=...)`` spreads the certified
bound search over slabs of the corners (one task each, the points gathered
once), pruned against one heuristic box; the merged bounds are certified.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np

from . import _ldcurves
from ._api import ArrayLike, Bounds, _seconds, _star_bounds_of, _weights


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


def _state(parts, n, d, method, w, o, alpha):
    merged = _ldcurves._l2_merge(list(parts), d, method, w, o, alpha)
    value = _ldcurves._l2_combine([merged], n, d, method, w, o, alpha)
    return DiscrepancyState(value, n, d, method, w, o, alpha, merged)


@dataclass(frozen=True)
class DiscrepancyState:
    """The L2 discrepancy of a set of rows with what is needed to append
    more: ``value`` (scipy's form), ``n`` and ``d``, the kernel (``method``,
    weights, ``alpha``) and ``partial``, the merged exact partial of every
    pair of rows (plain Python data, picklable: keep it between sessions)."""

    value: float
    n: int
    d: int
    method: str
    weights: Optional[list]
    order_weights: Optional[list]
    alpha: Optional[int]
    partial: Tuple


def _rows(x, block_rows, name):
    """``x`` as a dask array chunked along rows only (a numpy array or a
    list is one block, one row if it is 1-D; ``block_rows`` rechunks)."""
    import dask.array as da

    if isinstance(x, (np.ndarray, list, tuple)):
        a = np.asarray(x, dtype=np.float64)
        a = a.reshape(1, -1) if a.ndim == 1 else a
        x = da.from_array(a, chunks=a.shape if a.ndim == 2 else -1)
    if not isinstance(x, da.Array):
        raise ValueError(f"{name} must be a dask.array (for numpy arrays use ldcurves.discrepancy)")
    if x.ndim != 2:
        raise ValueError(f"{name} must be 2-D (n points, d coordinates), got {x.ndim} dimension(s)")
    if block_rows is not None:
        if int(block_rows) < 1:
            raise ValueError(f"block_rows = {block_rows}: a number of rows >= 1")
        x = x.rechunk((int(block_rows), -1))
    if len(x.chunks[1]) != 1:
        raise ValueError(
            f"{name} is chunked along its second axis ({len(x.chunks[1])} chunks of columns); "
            f"chunk along rows only: {name}.rechunk({{1: -1}}) or block_rows="
        )
    n, d = (int(v) for v in x.shape)
    if n == 0 or d == 0:
        raise ValueError(
            f"{name} has shape ({n}, {d}): at least one point of at least one coordinate is needed"
        )
    return x


def _blocks(x, first_row, first_block):
    """``(delayed block, block index, offset of its first row)`` per block;
    indices and rows count on from ``first_block`` and ``first_row``."""
    offsets = first_row + np.concatenate([[0], np.cumsum(x.chunks[0])]).astype(int)
    return [(b, first_block + i, int(offsets[i])) for i, b in enumerate(x.to_delayed().ravel())]


def discrepancy(
    x,
    *,
    method: str = "CD",
    weights: Optional[ArrayLike] = None,
    order_weights: Optional[ArrayLike] = None,
    alpha: Optional[int] = None,
    block_rows: Optional[int] = None,
    compute: bool = True,
    state: bool = False,
):
    """The L2 discrepancy (``method`` and weights as
    :func:`ldcurves.discrepancy`, scipy's output form) of the dask array
    ``x``, ``(n, d)``, chunked along rows only (``block_rows`` rechunks).
    ``state=True`` returns a :class:`DiscrepancyState` for
    :func:`update_discrepancy` instead of the value; ``compute=False``
    returns the ``dask.delayed`` result instead."""
    import dask
    import dask.array as da

    if not isinstance(x, da.Array):
        raise ValueError("x must be a dask.array (for numpy arrays use ldcurves.discrepancy)")
    x = _rows(x, block_rows, "x")
    n, d = (int(v) for v in x.shape)
    w, o = _weights(weights, order_weights)
    a = None if alpha is None else int(alpha)
    blocks = _blocks(x, 0, 0)
    task = dask.delayed(_partial, pure=True)
    parts = []
    for i, (bi, ii, oi) in enumerate(blocks):
        parts.append(task(bi, None, ii, None, oi, 0, method, w, o, a))
        for bj, ij, oj in blocks[i + 1 :]:
            parts.append(task(bi, bj, ii, ij, oi, oj, method, w, o, a))
    value = dask.delayed(_state if state else _combine, pure=True)(parts, n, d, method, w, o, a)
    return value.compute() if compute else value


def update_discrepancy(
    y,
    x,
    state: DiscrepancyState,
    *,
    block_rows: Optional[int] = None,
    compute: bool = True,
) -> DiscrepancyState:
    """Append the rows ``y`` (a dask or numpy array, ``(m, d)``) after the
    rows ``x`` whose :class:`DiscrepancyState` is ``state``: the tasks are
    the new pairs only (every block of ``x`` against every block of ``y``,
    and ``y`` with itself), merged exactly into ``state.partial``. The
    result's ``value`` has the same bits as :func:`discrepancy` of the rows
    of ``x`` and ``y`` together (and as the in-memory exact value); the
    kernel is the state's. Errors name the block and the row (rows of ``y``
    count on from ``n``, its blocks from the number of blocks of ``x``).
    ``compute=False`` returns the ``dask.delayed`` state."""
    import dask

    if not isinstance(state, DiscrepancyState):
        raise ValueError(
            "state must be the DiscrepancyState of x "
            "(ldcurves.dask.discrepancy(x, state=True) or a previous update_discrepancy)"
        )
    x = _rows(x, None, "x")
    y = _rows(y, block_rows, "y")
    (n, d), (m, dy) = ((int(v) for v in x.shape), (int(v) for v in y.shape))
    if (n, d) != (state.n, state.d):
        raise ValueError(
            f"state is of {state.n} points in d = {state.d}, x has shape ({n}, {d}): "
            "pass the rows the state was computed from"
        )
    if dy != d:
        raise ValueError(f"y has {dy} coordinates per row, x has {d}")
    k = (state.method, state.weights, state.order_weights, state.alpha)
    xb = _blocks(x, 0, 0)
    yb = _blocks(y, n, len(xb))
    task = dask.delayed(_partial, pure=True)
    parts = [state.partial]
    for j, (bj, ij, oj) in enumerate(yb):
        parts.append(task(bj, None, ij, None, oj, 0, *k))
        for bl, il, ol in yb[j + 1 :]:
            parts.append(task(bj, bl, ij, il, oj, ol, *k))
        for bi, ii, oi in xb:
            parts.append(task(bi, bj, ii, ij, oi, oj, *k))
    new = dask.delayed(_state, pure=True)(parts, n + m, d, *k)
    return new.compute() if compute else new


def _gather(*blocks):
    return np.concatenate(blocks, axis=0)


def _star_known(points, seed, seconds):
    return _ldcurves.star_discrepancy(points, "heuristic", None, seconds, 1, int(seed))


def _star_part(points, part, parts, known, gap, seconds):
    return _ldcurves._star_bounds_part(points, part, parts, float(known[2]), gap, seconds)


def _star_merge(parts, known):
    return _ldcurves._star_bounds_merge(list(parts), known)


def star_bounds(
    x,
    *,
    gap: float = 0.01,
    parts: int = 16,
    seed: int = 0,
    time_budget: Optional[float] = None,
    compute: bool = True,
) -> Bounds:
    """Certified bounds ``lower <= D* <= upper`` on the star discrepancy of
    the dask array ``x`` (``(n, d)``, rows chunked), within ``gap`` unless a
    task's ``time_budget`` (seconds, per task) runs out (then ``stopped``
    results give ``upper - lower > gap``, never wrong bounds).

    One task gathers the blocks (checked, naming block and row) into the
    point set, which the scheduler sends once to each worker that needs it;
    one task finds a box by the heuristic (``seed``); ``parts`` tasks each
    run the branch and bound of :func:`ldcurves.star_discrepancy`'s
    ``"bounds"`` over one slab of the corners (the first coordinate cut at
    its quantiles: slabs tile the corners), pruned against that box; one
    task merges: the best box found is ``lower`` (its ``box`` attached), the
    largest slab bound ``upper``. The result depends on ``parts`` and
    ``seed``, never on the workers or the chunking. ``compute=False``
    returns the ``dask.delayed`` result."""
    import dask

    x = _rows(x, None, "x")
    if not (isinstance(parts, (int, np.integer)) and parts >= 1):
        raise ValueError(f"parts = {parts!r}: a number of slabs >= 1 (e.g. 4 per worker)")
    if not (np.isfinite(gap) and gap > 0):
        raise ValueError(f"gap = {gap!r}: a finite number > 0 (e.g. 0.01)")
    seconds = _seconds(time_budget)
    checked = [dask.delayed(_check, pure=True)(b, i, o) for b, i, o in _blocks(x, 0, 0)]
    points = dask.delayed(_gather, pure=True)(*checked)
    known = dask.delayed(_star_known, pure=True)(points, seed, seconds)
    part = dask.delayed(_star_part, pure=True)
    slabs = [part(points, k, int(parts), known, float(gap), seconds) for k in range(int(parts))]
    merged = dask.delayed(_star_merge, pure=True)(slabs, known)
    result = dask.delayed(_star_bounds_of, pure=True)(merged)
    return result.compute() if compute else result
