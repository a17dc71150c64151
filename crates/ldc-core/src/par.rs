//! Parallelism control passed explicitly by the caller.

use std::num::NonZeroUsize;

/// How many threads a computation may use.
///
/// Results never depend on the choice beyond what is documented by the
/// function that takes it (every reduction in this workspace is ordered, so
/// results are bitwise identical for every thread count unless a function says
/// otherwise).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Par {
    /// Run on the calling thread only.
    Seq,
    /// Run on a rayon pool of exactly this many threads.
    Rayon(NonZeroUsize),
    /// Run on the global rayon pool (all cores unless `RAYON_NUM_THREADS` says otherwise).
    #[default]
    Auto,
}

/// Error building a thread pool.
#[derive(Debug, thiserror::Error)]
#[error("could not build a rayon thread pool with {threads} threads: {message}")]
pub struct ParError {
    /// Requested thread count.
    pub threads: usize,
    /// The message of the underlying error.
    pub message: String,
}

impl Par {
    /// `Par::Seq` for `n <= 1`, otherwise `Par::Rayon(n)`.
    pub fn threads_n(n: usize) -> Self {
        match NonZeroUsize::new(n) {
            Some(n) if n.get() > 1 => Par::Rayon(n),
            _ => Par::Seq,
        }
    }

    /// Number of threads this choice will use.
    pub fn threads(self) -> usize {
        match self {
            Par::Seq => 1,
            Par::Rayon(n) => n.get(),
            Par::Auto => rayon::current_num_threads(),
        }
    }

    /// Run `f` inside a pool with the requested number of threads.
    ///
    /// For [`Par::Seq`] and [`Par::Auto`] no pool is built. For
    /// [`Par::Rayon`] a pool is built per call (cheap compared with the long
    /// computations this is meant for).
    pub fn install<R: Send>(self, f: impl FnOnce() -> R + Send) -> Result<R, ParError> {
        match self {
            Par::Seq | Par::Auto => Ok(f()),
            Par::Rayon(n) => {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(n.get())
                    .build()
                    .map_err(|e| ParError {
                        threads: n.get(),
                        message: e.to_string(),
                    })?;
                Ok(pool.install(f))
            }
        }
    }

    /// Whether work should be split at all.
    pub fn is_parallel(self) -> bool {
        self.threads() > 1
    }

    /// `f` over `v` in order, in parallel when [`Par::is_parallel`] (and
    /// there is more than one item): the one place that decides. The
    /// results are in the order of `v` either way, so any ordered
    /// reduction of them is thread-count independent.
    pub fn map<T: Send, R: Send>(self, v: Vec<T>, f: impl Fn(T) -> R + Sync + Send) -> Vec<R> {
        if self.is_parallel() && v.len() > 1 {
            use rayon::prelude::*;
            v.into_par_iter().map(f).collect()
        } else {
            v.into_iter().map(f).collect()
        }
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // exact values are the point of these checks
mod tests {
    use super::*;

    #[test]
    fn thread_counts() {
        assert_eq!(Par::threads_n(0), Par::Seq);
        assert_eq!(Par::threads_n(1), Par::Seq);
        assert_eq!(Par::threads_n(3).threads(), 3);
        let inside = Par::threads_n(3)
            .install(rayon::current_num_threads)
            .unwrap();
        assert_eq!(inside, 3);
    }
}
