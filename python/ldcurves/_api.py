"""The Python layer over the compiled module: argument conversion (any
array-like to float64 without a copy when it already is one; the compiled
module validates and reads a C-contiguous float64 array in place for the
L2 discrepancies run on the calling thread, and gathers a Fortran-order or
strided one once; a kernel on a worker thread, which may outlive a Ctrl-C,
owns a copy), type hints and docstrings."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _ldcurves

ArrayLike = Union[np.ndarray, Sequence[float], Sequence[Sequence[float]]]


def _seconds(time_budget: Optional[float]) -> Optional[float]:
    """A ``time_budget`` as the extension takes it (``None``: no limit)."""
    return None if time_budget is None else float(time_budget)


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


def _weights(weights, order_weights):
    """Weights as lists of floats (validated by the library, which names
    the bad entry)."""
    w = None if weights is None else [float(v) for v in np.asarray(weights, dtype=np.float64).ravel()]
    o = None if order_weights is None else [float(v) for v in np.asarray(order_weights, dtype=np.float64).ravel()]
    return w, o


def discrepancy(
    sample: ArrayLike,
    *,
    iterative: bool = False,
    method: str = "CD",
    workers: int = 1,
    weights: Optional[ArrayLike] = None,
    order_weights: Optional[ArrayLike] = None,
    alpha: Optional[int] = None,
    exact: bool = False,
    prefix: bool = False,
):
    """Discrepancy of a point set in ``[0, 1]^d``, as ``scipy.stats.qmc.discrepancy``.

    ``method`` is ``"CD"`` (centered), ``"WD"`` (wrap-around), ``"MD"``
    (mixture), ``"L2-star"`` (Warnock), ``"L2"`` (unanchored,
    Morokoff-Caflisch), ``"S2"`` (symmetric) or ``"periodic"`` (the
    lattice-rule kernel ``P_alpha``, ``alpha`` 2, 4 or 6; also ``"P2"``,
    ``"P4"``, ``"P6"``). Like scipy, CD, WD, MD (and the kernels scipy
    lacks) are returned squared and L2-star as its root. ``workers``
    (``-1``: all cores) never changes the result.

    ``weights``: product weights ``gamma_k`` (one per coordinate, ``>= 0``);
    with ``order_weights`` ``Gamma_1..Gamma_d``, POD weights
    ``gamma_u = Gamma_|u| prod gamma_k`` (docs/qmc.md). ``exact=True`` sums
    the double sum exactly (the same bits as any split into block
    partials). ``prefix=True`` returns the array of the values of every
    prefix ``sample[:k]``, ``k = 1..n`` (one pass, exact sums).
    ``iterative=True`` computes the value as if the sample had ``n + 1``
    points, the starting value of :func:`update_discrepancy`.
    """
    w, o = _weights(weights, order_weights)
    a = None if alpha is None else int(alpha)
    if prefix:
        if iterative:
            raise ValueError("prefix=True and iterative=True: choose one")
        return _ldcurves.discrepancy_prefix(_points(sample), method, int(workers), w, o, a)
    return _ldcurves.discrepancy(_points(sample), method, int(workers), bool(iterative), w, o, a, bool(exact))


def update_discrepancy(
    x_new: ArrayLike,
    sample: ArrayLike,
    initial_disc: float,
    *,
    method: str = "CD",
    weights: Optional[ArrayLike] = None,
    order_weights: Optional[ArrayLike] = None,
    alpha: Optional[int] = None,
) -> float:
    """The discrepancy of ``sample`` plus the point ``x_new`` in ``O(n d)``,
    as ``scipy.stats.qmc.update_discrepancy`` (which has ``"CD"`` only), for
    every method and weights of :func:`discrepancy`.

    ``initial_disc`` is ``discrepancy(sample, iterative=True, method=method)``
    (in scipy's form: L2-star as its root); the result equals
    ``discrepancy(np.vstack([sample, x_new]), method=method)``.
    """
    w, o = _weights(weights, order_weights)
    a = None if alpha is None else int(alpha)
    return _ldcurves.update_discrepancy(_vector(x_new, "x_new"), _points(sample), float(initial_disc), method, w, o, a)


def swap_update(
    sample: ArrayLike,
    i: int,
    j: int,
    k: int,
    disc: float,
    *,
    method: str = "CD",
    weights: Optional[ArrayLike] = None,
    order_weights: Optional[ArrayLike] = None,
    alpha: Optional[int] = None,
) -> float:
    """The discrepancy after exchanging coordinate ``k`` of points ``i`` and
    ``j`` of ``sample`` (whose discrepancy is ``disc``, scipy's form), in
    ``O(n d)``: the move of Latin-hypercube optimisers (``sample`` itself is
    not changed)."""
    w, o = _weights(weights, order_weights)
    a = None if alpha is None else int(alpha)
    return _ldcurves.swap_update(_points(sample), int(i), int(j), int(k), float(disc), method, w, o, a)


def optimize_lhs(
    sample: ArrayLike,
    *,
    method: str = "CD",
    n_nochange: int = 100,
    n_iters: int = 10000,
    seed: int = 0,
    weights: Optional[ArrayLike] = None,
    order_weights: Optional[ArrayLike] = None,
    alpha: Optional[int] = None,
) -> Tuple[np.ndarray, float]:
    """scipy's ``optimization="random-cd"`` for every kernel and weights:
    random exchanges of one coordinate between two points, kept when the
    discrepancy decreases (each scored in ``O(n d)`` as
    :func:`swap_update`, the loop in Rust), until ``n_nochange`` exchanges
    in a row did not help or ``n_iters`` were tried. A Latin hypercube stays
    one. Returns the optimised copy of ``sample`` and its discrepancy."""
    w, o = _weights(weights, order_weights)
    a = None if alpha is None else int(alpha)
    return _ldcurves.optimize_swaps(_points(sample), method, int(n_nochange), int(n_iters), int(seed), w, o, a)


def kronecker_discrepancy(
    generator: ArrayLike,
    n: int,
    *,
    method: str = "periodic",
    alpha: Optional[int] = None,
    weights: Optional[ArrayLike] = None,
    order_weights: Optional[ArrayLike] = None,
) -> np.ndarray:
    """The discrepancy of every prefix of the Kronecker sequence
    ``x_a = {s + a generator}`` (``a = 0..n-1``; a rank-1 lattice for
    ``generator = z / N``) in ``O(n d)``, for the shift-invariant kernels
    ``"periodic"`` and ``"WD"``: the pair terms depend on ``a - b`` only
    (docs/qmc.md section 4), so the values do not depend on the shift ``s``
    and none is taken. Squared values, one per prefix length ``1..n``."""
    w, o = _weights(weights, order_weights)
    a = None if alpha is None else int(alpha)
    return _ldcurves.kronecker_discrepancy(_vector(generator, "generator"), int(n), method, w, o, a)


@dataclass(frozen=True)
class StarBox:
    """An anchored box ``[0, corner)`` (``kind="open"``: its local
    discrepancy is ``volume - count/n``) or ``[0, corner]`` (``"closed"``:
    ``count/n - volume``)."""

    corner: np.ndarray
    kind: str
    count: int
    volume: float
    local: float


@dataclass(frozen=True)
class Bounds:
    """A discrepancy value or certified bounds on it: ``lower <= D <=
    upper``; ``exact`` when they are the value itself (``lower == upper``).
    ``box`` attains ``lower`` (point sets; ``None`` for curves and when an
    exact run stopped at its budget); ``method`` is what ran."""

    lower: float
    upper: Optional[float]
    exact: bool
    box: Optional[StarBox] = None
    method: Optional[str] = None

    @property
    def value(self) -> float:
        """The value by the library's one rule (Rust ``Bounds::value``, ``ldc``'s
        ``"value"``): exact, or the certified lower bound, the value of the best
        box found; never a number no box attains (such as the midpoint of
        ``[lower, upper]``)."""
        return self.lower


@dataclass(frozen=True)
class Dispersion:
    """The dispersion (covering radius) or certified bounds on it:
    ``lower <= disp <= upper``, ``exact`` when ``lower == upper``;
    ``point`` is a point of the cube at distance ``lower`` from the sample,
    ``method`` what ran (``"closed-form-1d"``, ``"voronoi-2d"``,
    ``"bounds"``)."""

    lower: float
    upper: float
    exact: bool
    point: np.ndarray
    method: str

    @property
    def value(self) -> float:
        """Exact, or the certified lower bound (the distance of ``point``)."""
        return self.lower


def star_discrepancy(
    sample: ArrayLike,
    *,
    method: str = "auto",
    gap: Optional[float] = None,
    time_budget: Optional[float] = None,
    workers: Optional[int] = None,
    seed: int = 0,
) -> Bounds:
    """The L-infinity star discrepancy of a point set (paper eq. 1),
    ``sup_r |#(P in [0, r)) / n - vol [0, r)|``.

    ``method``: ``"exact"`` (closed form in 1D, an ``O(n log^2 n)`` sweep in
    2D reported as ``"exact-sweep-2d"``, Dobkin-Eppstein-Mitchell in higher
    ``d``), ``"bounds"`` (certified ``[lower, upper]`` with ``upper -
    lower <= gap``, default 0.01), ``"heuristic"`` (a lower bound by
    threshold accepting, ``upper=1`` (the trivial bound), seeded) or ``"auto"`` (exact when
    its estimated cost fits ``time_budget``, else bounds). ``time_budget``
    in seconds (``None``: no limit); when it expires the bounds reached are
    returned with ``exact=False``. ``workers`` (``None``: all cores) never
    changes an exact value.
    """
    method_ran, exact, lower, upper, bx = _ldcurves.star_discrepancy(
        _points(sample),
        str(method),
        None if gap is None else float(gap),
        _seconds(time_budget),
        None if workers is None else int(workers),
        int(seed),
    )
    return _star_bounds_of((method_ran, exact, lower, upper, bx))


def _star_bounds_of(t) -> Bounds:
    """The :class:`Bounds` of a star tuple ``(method, exact, lower, upper, box)``."""
    method_ran, exact, lower, upper, bx = t
    box = None if bx is None else StarBox(np.array(bx[0]), bx[1], int(bx[2]), bx[3], bx[4])
    return Bounds(lower, upper, exact, box, method_ran)


def dispersion(
    sample: ArrayLike,
    *,
    gap: Optional[float] = None,
    time_budget: Optional[float] = None,
    workers: Optional[int] = None,
) -> Dispersion:
    """The dispersion (covering radius) of a point set in ``[0, 1]^d``: the
    largest Euclidean distance from a point of the cube to the nearest
    sample point.

    Exact in 1D (closed form) and 2D (Voronoi cells clipped to the square,
    ``method="voronoi-2d"``); certified ``[lower, upper]`` with ``upper -
    lower <= gap`` (default 0.001) in higher dimensions (``method="bounds"``).
    ``point`` is a point of the cube at distance ``lower`` from the sample.
    An expired ``time_budget`` (seconds) returns the bounds reached with
    ``exact=False``.
    """
    method_ran, exact, lower, upper, point = _ldcurves.dispersion(
        _points(sample),
        None if gap is None else float(gap),
        _seconds(time_budget),
        None if workers is None else int(workers),
    )
    return Dispersion(lower, upper, exact, np.array(point), method_ran)


def curve_discrepancy(
    s: ArrayLike,
    points: ArrayLike,
    *,
    measure: str = "star",
    gap: float = 1e-4,
    time_budget: Optional[float] = None,
    workers: Optional[int] = None,
) -> Bounds:
    """Star (``"star"``, boxes ``[0, r]``) or extreme (``"extreme"``, any
    axis-parallel box) discrepancy of a curve (paper eq. 8): the largest
    difference between the share of the curve's length in a box and the
    box's volume.

    The curve is ``(s, points)`` in the curve contract of
    :meth:`CubeCurve.polyline`: consecutive rows are joined by a segment, a
    repeated ``s`` is a jump. Exact in 2D, certified to ``gap`` otherwise;
    an expired ``time_budget`` (seconds) returns the bounds reached with
    ``exact=False``.
    """
    exact, lower, upper = _ldcurves.curve_discrepancy(
        _vector(s, "s"),
        _points(points, "points"),
        str(measure),
        float(gap),
        _seconds(time_budget),
        None if workers is None else int(workers),
    )
    return Bounds(lower, upper, exact)


def ergodic_metric(points: ArrayLike, *, polyline: bool = False, modes: int = 10, workers: int = 1) -> float:
    """The ergodic metric ``Phi^2`` of Mathew and Mezic with the paper's
    weights (``k_i in 0..modes`` per axis) of the rows of ``points`` as a
    point set, or (``polyline=True``) of the polyline through them, exact
    per segment."""
    return _ldcurves.ergodic_metric(_points(points, "points"), bool(polyline), int(modes), int(workers))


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


TOPOLOGIES = ("wrap", "reflect")


class Metric:
    """A Riemannian metric written in Python, for :func:`fairness` and
    :func:`fair_curve` in place of a built-in space's spec.

    ``tensor(p)`` returns the metric tensor ``g(p)``, a ``(dim, dim)``
    array-like, symmetric positive definite, at a point ``p`` (a float64
    array of shape ``(dim,)``) of the unit cube ``[0, 1]^dim`` in normalised
    coordinates. ``topology`` gives each axis's boundary rule: ``"wrap"``
    (an angle: periodic) or ``"reflect"`` (an interval with walls); one
    string applies to every axis; the default reflects on every axis.
    ``depends`` declares which coordinates the tensor depends on: ``None``
    (detected by sampling, the same points as the solvers' check),
    ``"constant"``, ``"several"`` or one axis ``k`` (then the exact
    one-coordinate reparametrisation of docs/MATH.md section 4 applies;
    several coordinates use the spectral solver of section 7.2 or the
    transport of section 7.1). ``dim`` is 1 to 4.

    The tensor is called on demand from the solvers (each call takes the
    GIL; the solvers' threads are serialised by it), not tabulated: the
    result is that of the same metric written in Rust. Every value is
    checked; a bad one raises ``ValueError`` naming the point, and an
    exception raised by ``tensor`` propagates unchanged. Example, the torus
    ``torus:a=2,b=1``::

        >>> import numpy as np, ldcurves
        >>> tau = 2 * np.pi
        >>> torus = ldcurves.Metric(
        ...     lambda p: np.diag([(tau * (2 + np.cos(tau * p[1]))) ** 2, tau**2]),
        ...     2, ("wrap", "wrap"), name="torus", depends=1)
        >>> round(ldcurves.fairness(torus)["q"], 6)  # doctest: +SKIP
        0.276202
    """

    def __init__(
        self,
        tensor: Callable[[np.ndarray], ArrayLike],
        dim: int,
        topology: Union[str, Sequence[str], None] = None,
        *,
        name: Optional[str] = None,
        depends: Union[int, str, None] = None,
    ) -> None:
        if not callable(tensor):
            raise ValueError(f"tensor must be a callable p -> (dim, dim) array, got {type(tensor).__name__}")
        if isinstance(dim, bool) or not isinstance(dim, (int, np.integer)) or not 1 <= dim <= 4:
            raise ValueError(f"dim = {dim!r}: an integer from 1 to 4")
        dim = int(dim)
        if topology is None:
            topology = "reflect"
        rules = (topology,) * dim if isinstance(topology, str) else tuple(topology)
        if len(rules) != dim or any(r not in TOPOLOGIES for r in rules):
            raise ValueError(
                f"topology = {topology!r}: {dim} of {', '.join(map(repr, TOPOLOGIES))} (one per axis), or one for all"
            )
        if depends is None:
            spec = "auto"
        elif depends in ("constant", "several"):
            spec = str(depends)
        elif isinstance(depends, (int, np.integer)) and not isinstance(depends, bool) and 0 <= depends < dim:
            spec = str(int(depends))
        else:
            raise ValueError(f'depends = {depends!r}: None (detect), "constant", "several" or an axis 0 to {dim - 1}')
        self.tensor = tensor
        self.dim = dim
        self.topology: Tuple[str, ...] = rules
        self.name = str(name) if name is not None else f"python-metric(dim={dim})"
        self.depends = depends
        self._depends = spec

    def __call__(self, p: ArrayLike) -> np.ndarray:
        """The tensor at ``p``, as a float64 array (unchecked)."""
        return np.asarray(self.tensor(np.asarray(p, dtype=np.float64)), dtype=np.float64)

    @classmethod
    def from_urdf(
        cls,
        path: str,
        *,
        base: Optional[str] = None,
        tip: Optional[str] = None,
        armature: float = 0.0,
    ) -> "Metric":
        """The joint-space kinetic-energy metric of a robot arm read from a
        URDF file (docs/MATH.md section 7.5, docs/robots.md): the mass
        matrix ``M(q)`` by the composite-rigid-body algorithm, in normalised
        coordinates ``g = D M D``, ``D = diag(upper - lower)``. The chain
        runs from ``base`` (default: the root link) to ``tip`` (default:
        the end of the one movable path); ``armature`` adds a rotor inertia
        to every joint. 1 to 7 movable joints. The result goes wherever a
        space goes, computed in Rust as the spec ``urdf:FILE,...`` (its
        :attr:`spec`); ``tensor(p)`` evaluates it from Python. Bad files
        raise ``ValueError`` naming the element and what would be valid::

            >>> arm = ldcurves.Metric.from_urdf("panda.urdf")  # doctest: +SKIP
            >>> ldcurves.fairness(arm, fairness="time")["dependence"]  # doctest: +SKIP
        """
        spec = f"urdf:{path}"
        for key, value in (("base", base), ("tip", tip)):
            if value is not None:
                spec += f",{key}={value}"
        if armature:
            spec += f",armature={float(armature)!r}"
        arm = _ldcurves.UrdfArm(spec)
        m = cls.__new__(UrdfMetric)
        m.tensor = lambda p: np.asarray(arm.tensor([float(v) for v in np.asarray(p, dtype=np.float64)]))
        m.dim = arm.dim
        m.topology = tuple(arm.topology)
        m.name = arm.spec
        deps = arm.depends
        m.depends = deps[0] if len(deps) == 1 else ("constant" if not deps else "several")
        m._depends = str(m.depends)
        m.spec = arm.spec
        m.joints = [j[0] for j in arm.joints]
        return m

    def __repr__(self) -> str:
        return f"Metric(dim={self.dim}, topology={self.topology}, name={self.name!r}, depends={self.depends!r})"


class UrdfMetric(Metric):
    """A robot arm's metric from :meth:`Metric.from_urdf` (its ``spec``
    ``urdf:FILE,...`` goes to the Rust solvers; ``joints`` are the movable
    joints' names)."""

    spec: str
    joints: List[str]

    def __repr__(self) -> str:
        return f"Metric.from_urdf({self.spec!r}, dim={self.dim})"


Space = Union[str, Metric, Callable[[np.ndarray], ArrayLike]]


def _space(space: Space, topology=None) -> Space:
    """A spec string, a Metric, or a bare tensor callable with ``topology``
    (one "wrap" or "reflect" per axis), made a Metric here."""
    if isinstance(space, UrdfMetric):
        if topology is not None:
            raise ValueError(f"topology= is for a tensor callable; {space!r} has its own topology")
        return space.spec
    if isinstance(space, (Metric, str)):
        if topology is not None:
            raise ValueError(
                "topology= is for a space given as a tensor callable; "
                f"{type(space).__name__} {space!r} has its own topology"
            )
        return space
    if callable(space):
        if topology is None or isinstance(topology, str):
            raise ValueError(
                "a space given as a callable (the metric tensor at a point) needs "
                "topology=: one 'wrap' or 'reflect' per axis, e.g. ('wrap', 'reflect'); "
                "or pass an ldcurves.Metric"
            )
        topology = tuple(topology)
        return Metric(space, len(topology), topology)
    raise ValueError(
        "space must be a spec string (see spaces()), an ldcurves.Metric, or a tensor "
        f"callable with topology=, got {type(space).__name__}"
    )


FAIRNESS_OPTIONS = ("grid", "fairness", "solver", "spectral_grid", "topology", "time_budget")


def fairness(space: Space, alpha: Optional[ArrayLike] = None, **options) -> dict:
    """The fairness report of a space, as ``ldc fairness --format json``
    (the same keys and values).

    ``space`` is a spec of :func:`spaces`, e.g. ``"torus:a=2,b=1"``, a
    :class:`Metric`, or a bare tensor callable ``g(p)`` with the option
    ``topology`` (one ``"wrap"`` or ``"reflect"`` per axis; it is made a
    :class:`Metric`); ``alpha`` the direction (default: the space's, the
    golden direction for a :class:`Metric`). Options:

    * ``fairness``: ``"length"`` (default) or ``"time"``;
    * ``solver`` (length-fair): ``"auto"`` (default: one-coordinate when the
      metric depends on one coordinate, spectral otherwise),
      ``"one-coordinate"`` or ``"spectral"``;
    * ``grid``: intervals of the ``h`` table (default 100);
    * ``spectral_grid``: points per axis of the first spectral grid
      (default 64 for one coordinate, 32 for several);
    * ``time_budget``: seconds for the spectral solve or the transport
      (default ``None``: no limit; the rule of ``ldc fairness --budget``:
      a number >= 0, ``inf`` for none); when it runs out, a
      ``RuntimeError``. Ctrl-C stops the solve (``KeyboardInterrupt``).

    Every report has ``space``, ``alpha``, ``fairness``, ``solver`` and
    ``axis``. One-coordinate (docs/MATH.md section 4): ``q`` (Q of the
    paper's eq. 27 after reparametrisation), ``q_min``, ``w_qmin``,
    ``max_feasible_ratio``, ``sheared``, ``residual``, ``naive_q_ratio``,
    ``naive_q_min``, ``naive_q_max`` and ``h`` (``[w, h(w)]`` rows).
    Spectral (section 7.2): ``q``, ``q_spectral``, ``residual``, ``grid``,
    ``check_grid``, ``q_coarse``, ``q_change``, ``tail``, ``min_j``,
    ``grid_axes``; no certified solution is a ``ValueError`` naming
    ``fairness="time"``. Time (the transport of section 7.1):
    ``transport_axes``, ``cells``, ``residual``, ``efficiency`` (mean / max
    speed), ``mean_speed``, ``max_speed``, ``min_speed``,
    ``speed_samples``, ``speed_length``.
    """
    import json

    unknown = sorted(set(options) - set(FAIRNESS_OPTIONS))
    if unknown:
        raise ValueError(f"unknown option(s) {unknown}: the options are {', '.join(FAIRNESS_OPTIONS)}")
    a = None if alpha is None else [float(v) for v in _vector(alpha, "alpha")]
    sg = options.get("spectral_grid")
    raw = _ldcurves.fairness(
        _space(space, options.get("topology")),
        a,
        int(options.get("grid", 100)),
        str(options.get("fairness", "length")),
        str(options.get("solver", "auto")),
        None if sg is None else int(sg),
        _seconds(options.get("time_budget")),
    )
    return json.loads(raw)


FAIRNESS = ("length", "time", "naive")


def fair_curve(
    space: Space,
    *,
    length: float,
    step: float,
    fairness: str = "length",
    alpha: Optional[ArrayLike] = None,
    embedded: bool = False,
    solver: str = "auto",
    topology: Optional[Sequence[str]] = None,
    time_budget: Optional[float] = None,
    spectral_grid: Optional[int] = None,
) -> Union[Tuple[np.ndarray, np.ndarray], Tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """The low-discrepancy curve of ``space`` (a spec of :func:`spaces`, a
    :class:`Metric`, or a bare tensor callable with ``topology``, one
    ``"wrap"`` or ``"reflect"`` per axis).

    ``fairness="length"`` (default) reparametrises it so that its
    Riemannian length in any region is proportional to the region's volume
    (docs/MATH.md sections 4 and 7.2, ``solver`` as in :func:`fairness`);
    rows at arc lengths ``s = 0, step, 2 step, ...`` up to ``length``,
    returned as ``(s, points)``. ``"naive"`` is the straight line in the
    parameters, also ``(s, points)``. ``"time"`` makes the *time* spent in a
    region proportional to its volume (the Knothe-Rosenblatt transport of
    section 7.1, any metric, dimension up to 4): rows at times ``t = 0,
    step, ...`` up to ``length``, returned as ``(t, s, points)`` with ``s``
    the Riemannian arc length so far (the columns of ``ldc curve --fairness
    time``). ``points`` are the normalised coordinates in ``[0, 1]^d``, or
    with ``embedded=True`` the embedding of a built-in space (e.g. the
    torus in 3D; a :class:`Metric` has none). ``cube-surface`` is rolled,
    not reparametrised (its faces are flat: length- and time-fair at once).
    ``time_budget`` bounds the solve and the lengths the sampling
    accumulates (their cost grows with ``length`` on a metric of several
    coordinates; ``RuntimeError`` when it runs out), and ``spectral_grid``
    sets the first spectral grid, as in :func:`fairness`.
    """
    if fairness not in FAIRNESS:
        raise ValueError(f"fairness = {fairness!r}: one of {', '.join(map(repr, FAIRNESS))}")
    space = _space(space, topology)
    if embedded and isinstance(space, Metric):
        raise ValueError(f"embedded=True: {space.name} is a Metric, which has no embedding; use embedded=False")
    a = None if alpha is None else [float(v) for v in _vector(alpha, "alpha")]
    t, s, u, x = _ldcurves.fair_curve(
        space,
        float(length),
        float(step),
        a,
        fairness,
        str(solver),
        _seconds(time_budget),
        None if spectral_grid is None else int(spectral_grid),
    )
    points = x if embedded else u
    return (t, s, points) if fairness == "time" else (s, points)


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
    unknown_radius: Optional[Sequence[float]] = None,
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
    ``domain`` is ``"unit"`` or ``"grid:FILE"`` (a floor plan). On a floor
    plan each coverage row also has ``share_error`` (the worst cell's
    time-share error of the path up to that stop), and the report has the
    scenarios ``interrupted`` (``horizon``, ``mean_coverage``: the mean
    coverage at a stop uniform in ``[0, length]``, ``worst_share_error``)
    and ``unknown_radius`` (``radius``, ``fraction`` for true radii
    ``F * radius``, ``F`` in ``unknown_radius``, default ``(0.5, 0.2)`` on
    plans; on the unit square only when given).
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
        _seconds(time_budget),
        int(workers),
        None if unknown_radius is None else [float(f) for f in unknown_radius],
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
