//! Progress bars on stderr for work that may take more than a second, shown
//! only when stderr is a terminal and `--quiet` is not given (so pipes,
//! files and tests see nothing).
//!
//! Two shapes: a fraction done (arc length written against the length
//! asked for), and, for computations that cannot report their own
//! progress, the time used against the time budget. A background thread
//! ticks the bar and reveals it only after a second, so quick commands
//! never flash one.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Resolution of a fraction bar.
const FRACTION_STEPS: u64 = 1000;
/// A bar appears only once the work has taken this long.
const REVEAL_AFTER: Duration = Duration::from_secs(1);

/// Whether progress may be drawn at all.
pub fn enabled(quiet: bool) -> bool {
    !quiet && std::io::stderr().is_terminal()
}

/// A progress bar, or nothing.
pub struct Progress {
    bar: Option<ProgressBar>,
    ticker: Option<(Arc<AtomicBool>, std::thread::JoinHandle<()>)>,
}

impl Progress {
    /// No bar.
    pub fn hidden() -> Self {
        Progress {
            bar: None,
            ticker: None,
        }
    }

    /// A bar of the fraction done (`what` names the work).
    pub fn fraction(show: bool, what: &str) -> Self {
        let template =
            format!("{what}: {{elapsed_precise}} [{{bar:40}}] {{percent}}% ({{eta}} left)");
        Progress::start(show, Some(FRACTION_STEPS), &template, None)
    }

    /// The time used against `budget` while `what` runs (a spinner without
    /// a finite budget).
    pub fn timer(show: bool, budget: Option<Duration>, what: &str) -> Self {
        let ms = budget.map(|b| b.as_millis().min(u64::MAX as u128) as u64);
        let template = match ms {
            Some(_) => format!("{what}: {{elapsed_precise}} of the time budget [{{bar:40}}]"),
            None => format!("{what}: {{elapsed_precise}} {{spinner}}"),
        };
        Progress::start(show, ms, &template, ms)
    }

    fn start(show: bool, len: Option<u64>, template: &str, clock_ms: Option<u64>) -> Self {
        if !show {
            return Progress::hidden();
        }
        let bar = ProgressBar::with_draw_target(len, ProgressDrawTarget::hidden());
        if let Ok(style) = ProgressStyle::with_template(template) {
            bar.set_style(style.progress_chars("=> "));
        }
        let stop = Arc::new(AtomicBool::new(false));
        let (b, s) = (bar.clone(), stop.clone());
        let start = Instant::now();
        let handle = std::thread::spawn(move || {
            let mut shown = false;
            while !s.load(Ordering::Relaxed) {
                if !shown && start.elapsed() >= REVEAL_AFTER {
                    b.set_draw_target(ProgressDrawTarget::stderr());
                    shown = true;
                }
                match clock_ms {
                    Some(ms) => b.set_position((start.elapsed().as_millis() as u64).min(ms)),
                    None => b.tick(),
                }
                std::thread::sleep(Duration::from_millis(100));
            }
        });
        Progress {
            bar: Some(bar),
            ticker: Some((stop, handle)),
        }
    }

    /// Set the fraction done (`0..=1`) of a [`Progress::fraction`] bar.
    #[inline]
    pub fn set_fraction(&self, f: f64) {
        if let Some(b) = &self.bar {
            b.set_position((f.clamp(0.0, 1.0) * FRACTION_STEPS as f64) as u64);
        }
    }

    /// Remove the bar.
    pub fn finish(mut self) {
        self.stop();
    }

    fn stop(&mut self) {
        if let Some((flag, handle)) = self.ticker.take() {
            flag.store(true, Ordering::Relaxed);
            let _ = handle.join();
        }
        if let Some(b) = self.bar.take() {
            b.finish_and_clear();
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.stop();
    }
}
