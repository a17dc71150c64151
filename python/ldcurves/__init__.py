"""ldcurves: low-discrepancy curves and exact, fast discrepancy.

Continuous paths whose length tracks their coverage (a robot driving one at
constant speed covers equal area in equal time and can stop at any moment),
in the unit cube of any dimension and on Riemannian spaces, and the
discrepancy of point sets and curves.

Where scipy has the same function, the signature and the return values are
scipy's (``scipy.stats.qmc.discrepancy``), so switching is one import::

    >>> import numpy as np, ldcurves
    >>> x = np.array([[0.25, 0.25], [0.75, 0.75]])
    >>> round(ldcurves.discrepancy(x, method="CD"), 12)  # doctest: +SKIP
    0.0703125

Every function releases the GIL while it computes, and Ctrl-C stops a long
run within a second (``KeyboardInterrupt``). Bad input raises ``ValueError``
with a message saying what was wrong and what would be valid.
"""

from ._api import (
    BASELINES,
    Bounds,
    CubeCurve,
    Dispersion,
    Metric,
    StarBox,
    baseline,
    coverage,
    curve_discrepancy,
    discrepancy,
    dispersion,
    kronecker_discrepancy,
    optimize_lhs,
    swap_update,
    ergodic_metric,
    fair_curve,
    fairness,
    spaces,
    star_discrepancy,
    update_discrepancy,
)
from ._qmc import CurveSequence

from . import _ldcurves

__version__ = _ldcurves.__version__

__all__ = [
    "BASELINES",
    "Bounds",
    "CubeCurve",
    "CurveSequence",
    "Dispersion",
    "Metric",
    "StarBox",
    "baseline",
    "coverage",
    "curve_discrepancy",
    "discrepancy",
    "dispersion",
    "kronecker_discrepancy",
    "optimize_lhs",
    "swap_update",
    "ergodic_metric",
    "fair_curve",
    "fairness",
    "spaces",
    "star_discrepancy",
    "update_discrepancy",
]
