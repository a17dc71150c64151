"""The derived sequence ``C(n step)`` of a unit-cube curve as a
``scipy.stats.qmc.QMCEngine`` (needs scipy; importing ldcurves does not)."""

from __future__ import annotations

from typing import Optional, Sequence, Union

import numpy as np

from ._api import ArrayLike, CubeCurve

try:
    from scipy.stats import qmc as _qmc

    _Base = _qmc.QMCEngine
except ImportError:  # pragma: no cover - scipy is optional
    _Base = object

#: Default arc-length step of the derived sequence: the golden ratio conjugate.
GOLDEN_STEP = (5.0**0.5 - 1.0) / 2.0


class CurveSequence(_Base):
    """The points ``C(0), C(step), C(2 step), ...`` of a unit-cube curve (the
    paper's derived sequence), as a scipy QMC engine: ``random(n)``,
    ``reset()``, ``fast_forward(n)``, ``integers(...)`` behave as for
    ``scipy.stats.qmc.Halton``. The points are deterministic (the curve's
    closed form); ``rng`` is accepted for scipy's interface and used by
    scipy's optional ``optimization`` only.
    """

    def __init__(
        self,
        d: int,
        *,
        step: float = GOLDEN_STEP,
        kind: str = "C",
        rules: Optional[Sequence[str]] = None,
        direction: Union[str, ArrayLike] = "golden",
        start: Optional[ArrayLike] = None,
        optimization=None,
        rng=None,
    ) -> None:
        if _Base is object:
            raise ImportError("CurveSequence needs scipy (pip install scipy)")
        if not (np.isfinite(step) and step > 0):
            raise ValueError(f"step = {step}: a finite arc-length step > 0")
        self.curve = CubeCurve(d, kind=kind, rules=rules, direction=direction, start=start)
        self.step = float(step)
        super().__init__(d=d, optimization=optimization, rng=rng)

    def _random(self, n: int = 1, *, workers: int = 1) -> np.ndarray:
        return self.curve.derived(self.step, int(n), first=int(self.num_generated))

    def reset(self) -> "CurveSequence":
        self.num_generated = 0
        return self

    def fast_forward(self, n: int) -> "CurveSequence":
        self.num_generated += int(n)
        return self
