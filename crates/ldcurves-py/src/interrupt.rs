//! Running a kernel without the GIL, interruptible by Ctrl-C.

use ldcurves::discrepancy::PointSet;
use ldcurves::Budget;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{mpsc, Arc};
use std::time::Duration;

/// How often the calling thread checks for signals while a kernel runs.
const POLL: Duration = Duration::from_millis(100);
/// How long an interrupted kernel may take to stop before it is detached.
const GRACE: Duration = Duration::from_millis(500);

/// Kernels still running after their caller was interrupted (detached
/// after [`GRACE`]: they do not check the budget, or not often enough).
static DETACHED: AtomicUsize = AtomicUsize::new(0);

/// The number of detached kernels still running (`_ldcurves._detached()`:
/// the tests' proof that a kernel stopped at Ctrl-C instead of running on).
#[pyfunction]
pub fn _detached() -> usize {
    DETACHED.load(Ordering::Relaxed)
}

/// Estimated seconds below which a kernel runs on the calling thread (GIL
/// released, no signal checks: Ctrl-C is seen within a second anyway) and
/// saves the hand-off to a worker thread, which costs milliseconds on a
/// loaded machine.
const INLINE: f64 = 0.25;

/// `kernel` on the points `p`: inline on the calling thread (GIL released,
/// no signal checks: Ctrl-C is seen within a second anyway) when `estimate`
/// (seconds) is below [`INLINE`], reading the caller's buffer in place
/// (a borrowed `p` is not copied) and saving the hand-off to a worker
/// thread, which costs milliseconds on a loaded machine; otherwise by
/// [`run`] on a copy of `p` owned by the worker (which may outlive the call
/// after Ctrl-C; the copy costs well under 1% of such a kernel).
pub fn run_on_points<T, F>(py: Python<'_>, estimate: f64, p: PointSet<'_>, kernel: F) -> PyResult<T>
where
    T: Send + 'static,
    F: FnOnce(&PointSet<'_>) -> T + Send + 'static,
{
    if estimate < INLINE {
        Ok(py.detach(|| kernel(&p)))
    } else {
        let p = p.into_owned();
        run(py, Budget::default(), move |_| kernel(&p))
    }
}

/// Run `kernel` on a worker thread with the GIL released; the calling
/// thread waits and checks for signals every [`POLL`]. On a signal (Ctrl-C:
/// `KeyboardInterrupt`) the budget's cancellation flag is raised, the kernel
/// stops at its next check, and the signal's exception is returned. A
/// kernel that does not check the budget (the L2 family, the star and curve
/// discrepancies, bounded by their own durations) is waited for [`GRACE`],
/// then detached: it finishes in the background and its result is dropped.
pub fn run<T, F>(py: Python<'_>, budget: Budget, kernel: F) -> PyResult<T>
where
    T: Send + 'static,
    F: FnOnce(Budget) -> T + Send + 'static,
{
    let cancel = Arc::new(AtomicBool::new(false));
    let budget = budget.with_cancel(cancel.clone());
    let (tx, mut rx) = mpsc::channel();
    let worker = std::thread::spawn(move || {
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| kernel(budget)));
        let _ = tx.send(r);
    });
    loop {
        let (got, back) = py.detach(move || (rx.recv_timeout(POLL), rx));
        rx = back;
        match got {
            Ok(Ok(v)) => {
                let _ = worker.join();
                return Ok(v);
            }
            Ok(Err(_)) | Err(mpsc::RecvTimeoutError::Disconnected) => {
                let _ = worker.join();
                return Err(PyRuntimeError::new_err(
                    "internal error: a kernel panicked (a bug: please report it)",
                ));
            }
            Err(mpsc::RecvTimeoutError::Timeout) => {
                if let Err(e) = py.check_signals() {
                    cancel.store(true, Ordering::Relaxed);
                    // A kernel that takes the budget stops at its next check;
                    // one bounded by a wall-clock duration only (the star and
                    // curve discrepancies) is left to finish on its detached
                    // thread, its result dropped: the caller gets the
                    // exception within a second either way.
                    py.detach(move || {
                        if rx.recv_timeout(GRACE).is_ok() {
                            let _ = worker.join();
                        } else {
                            // counted until the worker ends (its sender drops)
                            DETACHED.fetch_add(1, Ordering::Relaxed);
                            std::thread::spawn(move || {
                                let _ = rx.recv();
                                let _ = worker.join();
                                DETACHED.fetch_sub(1, Ordering::Relaxed);
                            });
                        }
                    });
                    return Err(e);
                }
            }
        }
    }
}
