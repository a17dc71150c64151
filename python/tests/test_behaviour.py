"""What a Python user expects of every function: array-likes, no copy of a
float64 array, the GIL released, workers that never change a result, and
the library's messages as ValueError."""

import threading

import numpy as np
import pytest
from scipy.stats import qmc

import ldcurves
from ldcurves import _api


def test_float64_arrays_are_not_copied_in_python():
    x = np.random.default_rng(0).random((50, 3))
    assert _api._points(x) is x
    f = np.asfortranarray(x)
    assert _api._points(f) is f
    assert _api._points(x.tolist()) is not x


@pytest.mark.parametrize("order", ["C", "F"])
def test_every_function_takes_array_likes_in_either_order(order):
    x = np.asarray(qmc.Halton(d=2, seed=4).random(40), order=order)
    lists = x.tolist()
    assert ldcurves.star_discrepancy(x).lower == ldcurves.star_discrepancy(lists).lower
    s = np.arange(40, dtype=np.float64)
    assert ldcurves.curve_discrepancy(s, x).upper == ldcurves.curve_discrepancy(s.tolist(), lists).upper
    assert ldcurves.ergodic_metric(x) == ldcurves.ergodic_metric(lists)
    start = ldcurves.discrepancy(x[:-1], iterative=True)
    assert ldcurves.update_discrepancy(x[-1], x[:-1], start) == ldcurves.update_discrepancy(
        lists[-1], lists[:-1], start
    )


def test_workers_never_change_curve_and_ergodic_values():
    c = ldcurves.CubeCurve(3)
    s, p = c.polyline(8.0)
    one = ldcurves.curve_discrepancy(s, p, gap=1e-3, workers=1)
    two = ldcurves.curve_discrepancy(s, p, gap=1e-3, workers=2)
    assert (one.lower, one.upper) == (two.lower, two.upper)
    x = qmc.Halton(d=3, seed=1).random(500)
    assert ldcurves.ergodic_metric(x, workers=1) == ldcurves.ergodic_metric(x, workers=2)


def test_kernels_release_the_gil():
    """Two threads computing at once give the same values as one after the
    other (the kernels run without the GIL on their own threads)."""
    x = qmc.Halton(d=5, seed=2).random(3000)
    want = ldcurves.discrepancy(x, method="MD")
    got = [None, None]

    def work(i):
        got[i] = ldcurves.discrepancy(x, method="MD")

    ts = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    assert got == [want, want]


def test_library_messages_reach_python():
    with pytest.raises(ValueError, match=r"point 1, coordinate 0: value 2 is outside the unit cube \[0, 1\]"):
        ldcurves.star_discrepancy([[0.5, 0.5], [2.0, 0.5]])
    with pytest.raises(ValueError, match="workers"):
        ldcurves.star_discrepancy([[0.5, 0.5]], workers=0)
    with pytest.raises(ValueError, match="2-D"):
        ldcurves.ergodic_metric([0.5, 0.5])


def test_ctrl_c_raises_keyboard_interrupt():
    """SIGINT during a long exact star discrepancy (a 5 s budget it would
    otherwise use up and return from normally) raises KeyboardInterrupt."""
    import os
    import signal

    x = qmc.Halton(d=6, seed=1).random(3000)
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            ldcurves.star_discrepancy(x, method="exact", time_budget=5.0)
    finally:
        timer.cancel()


@pytest.mark.parametrize("entry", ["fairness", "fair_curve"])
def test_ctrl_c_stops_a_spectral_solve(entry):
    """SIGINT 0.3 s into a spectral solve of a built-in space (the terrain,
    a metric of two coordinates, on a first grid of 256 points per axis:
    seconds of Newton steps) raises KeyboardInterrupt within a second, and
    the solve itself stops: the cancellation flag reaches it, so no kernel
    is left running on a detached thread (it would be after the 0.5 s
    grace if the flag were dropped)."""
    import os
    import signal
    import time

    from ldcurves import _ldcurves

    spec = "terrain:amp=0.2"
    if entry == "fairness":
        call = lambda: ldcurves.fairness(spec, solver="spectral", spectral_grid=256)
    else:
        call = lambda: ldcurves.fair_curve(spec, length=1.0, step=0.5, solver="spectral", spectral_grid=256)
    # kernels of earlier tests that do not take the budget may still run
    before = _ldcurves._detached()
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            call()
    finally:
        timer.cancel()
    assert time.monotonic() - start < 1.3
    assert _ldcurves._detached() <= before


@pytest.mark.parametrize("method", ["CD", "WD", "MD", "L2-star"])
def test_a_c_contiguous_array_read_in_place_equals_its_fortran_copy(method):
    # C order is read in place (no copy), Fortran order, a strided view and
    # float32 are converted once: the values are bitwise the same.
    x = qmc.Halton(d=3, seed=5).random(300)
    v = ldcurves.discrepancy(x, method=method)
    assert ldcurves.discrepancy(np.asfortranarray(x), method=method) == v
    wide = np.zeros((300, 6))
    wide[:, ::2] = x
    assert ldcurves.discrepancy(wide[:, ::2], method=method) == v
    x32 = x.astype(np.float32)
    assert ldcurves.discrepancy(x32, method=method) == ldcurves.discrepancy(x32.astype(np.float64), method=method)
    start = ldcurves.discrepancy(x[:-1], iterative=True, method=method)
    assert ldcurves.update_discrepancy(x[-1], x[:-1], start, method=method) == ldcurves.update_discrepancy(
        x[-1], np.asfortranarray(x[:-1]), start, method=method
    )


def test_a_long_kernel_on_a_worker_thread_gives_the_in_place_value():
    # n = 2e5 in 2D is estimated above the inline limit: the worker owns a
    # copy; the value is the same as for the Fortran-order copy.
    x = qmc.Halton(d=2, seed=6).random(200_000)
    v = ldcurves.discrepancy(x, method="L2-star")
    assert v == ldcurves.discrepancy(np.asfortranarray(x), method="L2-star")
