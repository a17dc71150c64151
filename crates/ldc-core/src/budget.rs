//! Budgets for long computations: a wall-clock limit, a work limit, and a
//! cancellation flag, one type for every entry point of the workspace.
//!
//! A caller builds a [`Budget`] (the default is unlimited) and passes it in
//! the options of a computation; the computation calls [`Budget::start`] once
//! and asks the returned [`Meter`] between units of work whether it must
//! stop. What a computation returns when it stops early is its own
//! business, but the rule of the workspace is: a computation that has bounds
//! returns the bounds it reached, marked as not exact.
//!
//! ```
//! use ldc_core::{Budget, Stop};
//! use std::time::Duration;
//! // No limit at all (also what `Duration::MAX` means).
//! let m = Budget::default().start();
//! assert_eq!(m.check(u64::MAX), None);
//! let m = Budget::time(Duration::MAX).start();
//! assert_eq!(m.check(0), None);
//! // A work limit of 10 units: the 11th unit is over budget.
//! let m = Budget::work(10).start();
//! assert_eq!(m.check(10), None);
//! assert_eq!(m.check(11), Some(Stop::Work));
//! // Seconds from a command line: finite and >= 0; infinity means no limit.
//! assert!(Budget::seconds(f64::NAN).is_err());
//! assert!(Budget::seconds(f64::INFINITY).unwrap().time_limit().is_none());
//! ```

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Why a computation stopped before it finished.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    /// The wall-clock limit passed.
    Time,
    /// The work limit was reached.
    Work,
    /// The caller raised the cancellation flag (e.g. Ctrl-C).
    Cancelled,
}

impl Stop {
    /// `"time"`, `"work"` or `"cancelled"`.
    pub fn name(self) -> &'static str {
        match self {
            Stop::Time => "time",
            Stop::Work => "work",
            Stop::Cancelled => "cancelled",
        }
    }
}

/// A bad budget value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("invalid time budget {value} s: a number of seconds >= 0 is needed (inf: no limit)")]
pub struct BudgetError {
    /// The value given.
    pub value: f64,
}

/// Limits of a computation: wall-clock time, units of work (each entry
/// point documents what a unit is), and a cancellation flag. Every limit is
/// optional; `Budget::default()` is unlimited.
#[derive(Clone, Debug, Default)]
pub struct Budget {
    time: Option<Duration>,
    work: Option<u64>,
    cancel: Option<Arc<AtomicBool>>,
}

impl Budget {
    /// No limit.
    pub fn unlimited() -> Self {
        Budget::default()
    }

    /// A wall-clock limit (`Duration::MAX`, or any duration too long to be
    /// added to the current instant, means no limit).
    pub fn time(limit: Duration) -> Self {
        Budget::default().with_time(limit)
    }

    /// A work limit.
    pub fn work(units: u64) -> Self {
        Budget::default().with_work(units)
    }

    /// A wall-clock limit in seconds, validated: finite and `>= 0`, or
    /// `+inf` for no limit.
    ///
    /// This is the one budget rule of the front-ends (`ldc ... --budget S`,
    /// Python's `time_budget=S`): `S >= 0` seconds for the whole call, `inf`
    /// (Python: `None`) for no limit, anything else (negative, NaN) bad
    /// input. `0` stops at the first check. When it runs out, a computation
    /// with bounds returns the bounds it reached (`exact: false`); one
    /// without bounds (the L2 family, the ergodic metric) is refused up
    /// front when the library's cost estimate exceeds the time left; a
    /// solve with no partial result (the spectral solve, the transport
    /// tables) is an error naming the budget.
    pub fn seconds(seconds: f64) -> Result<Self, BudgetError> {
        if seconds == f64::INFINITY {
            return Ok(Budget::default());
        }
        if !(seconds.is_finite() && seconds >= 0.0) {
            return Err(BudgetError { value: seconds });
        }
        Ok(Budget::time(
            Duration::try_from_secs_f64(seconds).unwrap_or(Duration::MAX),
        ))
    }

    /// The same budget with a wall-clock limit.
    pub fn with_time(mut self, limit: Duration) -> Self {
        self.time = Some(limit);
        self
    }

    /// The same budget with a work limit.
    pub fn with_work(mut self, units: u64) -> Self {
        self.work = Some(units);
        self
    }

    /// The same budget, cancelled when `flag` becomes `true`.
    pub fn with_cancel(mut self, flag: Arc<AtomicBool>) -> Self {
        self.cancel = Some(flag);
        self
    }

    /// The wall-clock limit, if any.
    pub fn time_limit(&self) -> Option<Duration> {
        self.time
    }

    /// The work limit, if any.
    pub fn work_limit(&self) -> Option<u64> {
        self.work
    }

    /// Start the clock.
    pub fn start(&self) -> Meter {
        let start = Instant::now();
        Meter {
            start,
            deadline: self.time.and_then(|t| start.checked_add(t)),
            time: self.time,
            work: self.work,
            cancel: self.cancel.clone(),
        }
    }
}

/// A started [`Budget`]: answers "must I stop?" cheaply and from any thread.
#[derive(Clone, Debug)]
pub struct Meter {
    start: Instant,
    deadline: Option<Instant>,
    time: Option<Duration>,
    work: Option<u64>,
    cancel: Option<Arc<AtomicBool>>,
}

impl Meter {
    /// Whether the computation must stop after `used` units of work, and why
    /// (cancellation first, then time, then work).
    pub fn check(&self, used: u64) -> Option<Stop> {
        if let Some(s) = self.interrupted() {
            return Some(s);
        }
        match self.work {
            Some(w) if used > w => Some(Stop::Work),
            _ => None,
        }
    }

    /// Whether the time is up or the caller cancelled (the check for loops
    /// that do not count work).
    pub fn interrupted(&self) -> Option<Stop> {
        if self.cancelled() {
            return Some(Stop::Cancelled);
        }
        match self.deadline {
            Some(d) if Instant::now() >= d => Some(Stop::Time),
            _ => None,
        }
    }

    /// Whether the cancellation flag is raised.
    pub fn cancelled(&self) -> bool {
        self.cancel
            .as_ref()
            .is_some_and(|c| c.load(Ordering::Relaxed))
    }

    /// Time since [`Budget::start`].
    pub fn elapsed(&self) -> Duration {
        self.start.elapsed()
    }

    /// Time left before the deadline (`None`: no time limit).
    pub fn remaining(&self) -> Option<Duration> {
        self.deadline
            .map(|d| d.saturating_duration_since(Instant::now()))
    }

    /// The budget left, to hand to the next computation: the time before
    /// this meter's deadline (no limit if it has none), the same work limit
    /// and the same cancellation flag (a meter does not know how many of
    /// its units were used, and units differ between computations: the
    /// work limit passes unchanged). The one way to pass a budget on; a
    /// budget rebuilt from the seconds left would drop the work limit and
    /// the flag.
    pub fn budget_left(&self) -> Budget {
        Budget {
            time: self.remaining(),
            work: self.work,
            cancel: self.cancel.clone(),
        }
    }

    /// A meter for a part of the work: the same cancellation and work
    /// limit, and `fraction` (in `[0, 1]`) of the time left as its time
    /// limit (no limit if this meter has none).
    pub fn share(&self, fraction: f64) -> Meter {
        let now = Instant::now();
        let part = self
            .remaining()
            .map(|r| r.mul_f64(fraction.clamp(0.0, 1.0)));
        Meter {
            start: now,
            deadline: part.and_then(|p| now.checked_add(p)),
            time: part,
            work: self.work,
            cancel: self.cancel.clone(),
        }
    }

    /// The wall-clock limit this meter was started with.
    pub fn time_limit(&self) -> Option<Duration> {
        self.time
    }

    /// The work limit this meter was started with.
    pub fn work_limit(&self) -> Option<u64> {
        self.work
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn budget_left_keeps_work_and_cancellation() {
        let flag = Arc::new(AtomicBool::new(false));
        let b = Budget::time(Duration::from_secs(3600))
            .with_work(7)
            .with_cancel(flag.clone());
        let left = b.start().budget_left();
        assert_eq!(left.work_limit(), Some(7));
        let t = left.time_limit().unwrap_or(Duration::ZERO);
        assert!(
            t <= Duration::from_secs(3600) && t > Duration::from_secs(3590),
            "{t:?}"
        );
        // the flag is shared: raising it stops a meter of the budget left
        let m = left.start();
        assert_eq!(m.check(7), None);
        assert_eq!(m.check(8), Some(Stop::Work));
        flag.store(true, Ordering::Relaxed);
        assert_eq!(m.check(0), Some(Stop::Cancelled));
        // no time limit stays none
        assert_eq!(Budget::work(3).start().budget_left().time_limit(), None);
    }

    #[test]
    fn limits() {
        // A zero time budget is over at once.
        assert_eq!(
            Budget::time(Duration::ZERO).start().check(0),
            Some(Stop::Time)
        );
        // Huge durations do not overflow the instant: no limit.
        let m = Budget::time(Duration::MAX).start();
        assert!(m.remaining().is_none());
        assert_eq!(m.check(0), None);
        let m = Budget::seconds(1e300).unwrap().start();
        assert_eq!(m.check(0), None);
        // Validation.
        for bad in [f64::NAN, -1.0, f64::NEG_INFINITY] {
            assert!(Budget::seconds(bad).is_err(), "{bad}");
        }
        assert_eq!(
            Budget::seconds(2.5).unwrap().time_limit(),
            Some(Duration::from_millis(2500))
        );
        // Cancellation wins over everything.
        let flag = Arc::new(AtomicBool::new(false));
        let m = Budget::work(5).with_cancel(flag.clone()).start();
        assert_eq!(m.check(3), None);
        assert_eq!(m.check(6), Some(Stop::Work));
        flag.store(true, Ordering::Relaxed);
        assert_eq!(m.check(0), Some(Stop::Cancelled));
        assert_eq!(Stop::Cancelled.name(), "cancelled");
        // A share of a meter keeps its cancellation; no limit stays none.
        assert_eq!(m.share(0.5).check(0), Some(Stop::Cancelled));
        assert!(Budget::default().start().share(0.25).remaining().is_none());
        let part = Budget::time(Duration::from_secs(100)).start().share(0.25);
        assert!(part.remaining().unwrap() <= Duration::from_secs(25));
    }
}
