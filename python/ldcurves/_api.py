"""The Python layer over the compiled module: argument conversion (any
array-like to float64 without a copy when it already is one), type hints
and docstrings."""

from __future__ import annotations

from typing import List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _ldcurves

ArrayLike = Union[np.ndarray, Sequence[float], Sequence[Sequence[float]]]


def _points(sample: ArrayLike, name: str = "sample") -> np.ndarray:
    """An ``(n, d)`` float64 array (no copy when ``sample`` already is one,
    C or Fortran order)."""
    a = np.asarray(sample, dtype=np.float64)
    if a.ndim != 2:
        raise ValueError(f"{name} must be a 2-D array of shape (n, d), got {a.ndim} dimension(s)")
    return a


def _vector(x: ArrayLike, name: str) -> np.ndarray:
    a = np.asarray(x, dtype=np.float64)
    if a.ndim != 1:
        raise ValueError(f"{name} must be a 1-D array, got {a.ndim} dimension(s)")
    return a


def discrepancy(sample: ArrayLike, *, iterative: bool = False, method: str = "CD", workers: int = 1) -> float:
    """Discrepancy of a point set in ``[0, 1]^d``, as ``scipy.stats.qmc.discrepancy``.

    ``method`` is ``"CD"`` (centered), ``"WD"`` (wrap-around), ``"MD"``
    (mixture) or ``"L2-star"`` (Warnock). Like scipy, CD, WD and MD are
    returned squared and L2-star as its root. ``workers`` (``-1``: all
    cores) never changes the result: the sums are reduced in a fixed order.
    ``iterative=True`` computes the value as if the sample had ``n + 1``
    points, the starting value of :func:`update_discrepancy`.
    """
    if iterative:
        raise ValueError("iterative=True needs update support, not available in this build")
    return _ldcurves.discrepancy(_points(sample), method, int(workers))


class CubeCurve:
    """A low-discrepancy curve in the unit cube ``[0, 1]^d``.

    The straight line ``x0 + t a`` folded into the cube by one boundary rule
    per axis: the paper's class ``"A"`` (every axis wraps), ``"B"`` (axis 2
    reflects, the others wrap) or ``"C"`` (every axis reflects: a
    continuous billiard path); or ``rules``, one ``"wrap"``/``"reflect"`` per
    axis. ``direction`` is ``"golden"`` (the generalised golden ratio, the
    default), ``"sqrt-primes"`` or an array of ``d`` non-zero numbers.
    Positions are computed in closed form from the arc length: no drift on
    long curves.
    """

    def __init__(
        self,
        d: int,
        *,
        kind: str = "C",
        rules: Optional[Sequence[str]] = None,
        direction: Union[str, ArrayLike] = "golden",
        start: Optional[ArrayLike] = None,
    ) -> None:
        if isinstance(direction, str):
            name, vec = direction, None
        else:
            name, vec = None, [float(v) for v in _vector(direction, "direction")]
        st = None if start is None else [float(v) for v in _vector(start, "start")]
        self._c = _ldcurves.CubeCurve(
            int(d), kind, None if rules is None else list(rules), name, vec, st
        )

    @property
    def d(self) -> int:
        """Dimension."""
        return self._c.d

    @property
    def direction(self) -> np.ndarray:
        """The direction (as given, not normalised)."""
        return np.array(self._c.direction)

    @property
    def rules(self) -> List[str]:
        """The boundary rule of each axis."""
        return list(self._c.rules)

    @property
    def start(self) -> np.ndarray:
        """The start point."""
        return np.array(self._c.start)

    def position(self, s: Union[float, ArrayLike]) -> np.ndarray:
        """The point at arc length ``s``: shape ``(d,)`` for a scalar ``s``,
        ``(n, d)`` for an array of ``n`` arc lengths."""
        a = np.asarray(s, dtype=np.float64)
        if a.ndim == 0:
            return self._c.positions(a.reshape(1))[0]
        return self._c.positions(a.reshape(-1)).reshape(a.shape + (self.d,))

    def sample(self, length: float, step: float) -> Tuple[np.ndarray, np.ndarray]:
        """Points at ``s = 0, step, 2 step, ...`` up to ``length``: ``(s, points)``."""
        return self._c.sample(float(length), float(step))

    def polyline(self, length: float) -> Tuple[np.ndarray, np.ndarray]:
        """The exact polyline up to ``length``: ``(s, points)`` with the start,
        every wall event and the end. Where a wrapping axis jumps, two rows
        have the same ``s`` (exit point, then re-entry point): the curve CSV
        contract of the ``ldc`` command line."""
        return self._c.polyline(float(length))

    def derived(self, step: float, n: int, first: int = 0) -> np.ndarray:
        """The derived sequence ``C(k step)`` for ``k = first, ..., first + n - 1``."""
        return self._c.derived(float(step), int(first), int(n))

    def __repr__(self) -> str:
        return f"CubeCurve(d={self.d}, rules={self.rules}, direction={self.direction.tolist()})"


def spaces() -> List[dict]:
    """The built-in spaces: name, dimension, parameters with their defaults,
    parametrisation, embedding and boundary rules."""
    return list(_ldcurves.spaces())


def _domain(domain: str) -> str:
    if not isinstance(domain, str):
        raise ValueError('domain must be "unit" or "grid:FILE"')
    return domain


def coverage(
    s: ArrayLike,
    points: ArrayLike,
    *,
    radius: float,
    taus: Optional[Sequence[float]] = None,
    length: Optional[float] = None,
    modes: int = 10,
    domain: str = "unit",
    time_budget: Optional[float] = None,
    workers: int = 1,
) -> dict:
    """Coverage of a path by a sensor of radius ``radius`` (the keys of
    ``ldc coverage --format json``).

    The path is ``(s, points)`` in the curve contract: consecutive rows are
    joined by a segment, a repeated ``s`` is a jump. ``taus`` are normalised
    lengths ``tau = 2 r L / |Omega|`` (default: 20 up to the path's end);
    ``length`` truncates the path. The report has ``length``, ``radius``,
    ``area``, ``coverage`` (a list of ``{tau, length, fraction}``),
    ``expected_detection_length``, ``uncovered``, ``cover_length`` (``None``
    if the path never covers everything), ``ergodic`` (the ergodic metric,
    ``modes`` per axis; ``None`` on floor plans), ``turns`` and
    ``turning_angle``. Fractions are within 1e-3 (certified raster bounds).
    ``domain`` is ``"unit"`` or ``"grid:FILE"`` (a floor plan).
    """
    import json

    raw = _ldcurves.coverage(
        _vector(s, "s"),
        _points(points, "points"),
        float(radius),
        None if taus is None else [float(t) for t in taus],
        None if length is None else float(length),
        int(modes),
        _domain(domain),
        None if time_budget is None else float(time_budget),
        int(workers),
    )
    return json.loads(raw)


BASELINES = ("boustrophedon", "spiral", "hilbert", "random-walk", "smc")


def baseline(
    pattern: str,
    *,
    radius: float,
    length: float = float("inf"),
    seed: int = 0,
    domain: str = "unit",
) -> Tuple[np.ndarray, np.ndarray]:
    """A classical coverage pattern planned for sensor radius ``radius``:
    ``"boustrophedon"`` (passes 2r apart), ``"spiral"``, ``"hilbert"`` (a
    generalised Hilbert curve), ``"random-walk"`` (seeded) or ``"smc"``
    (Spectral Multiscale Coverage, Mathew and Mezic 2011). Returns
    ``(s, points)``, unit speed, stopped at ``length`` (the planned patterns
    end naturally when they have swept the domain)."""
    return _ldcurves.baseline(str(pattern), float(radius), float(length), int(seed), _domain(domain))
