//! Parallelism control passed explicitly by the caller.

use std::num::NonZeroUsize;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Mutex, MutexGuard, PoisonError};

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
                let mut f = Some(f);
                let mut out = None;
                install_erased(n, &mut || {
                    if let Some(f) = f.take() {
                        out = Some(f());
                    }
                })?;
                out.ok_or(ParError {
                    threads: n.get(),
                    message: "the pool returned without running the task".into(),
                })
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
            let items: Vec<Mutex<Option<T>>> = v.into_iter().map(|t| Mutex::new(Some(t))).collect();
            map_range(true, items.len(), |i| {
                let item = lock(&items[i]).take();
                item.map(&f)
            })
            .into_iter()
            .flatten()
            .collect()
        } else {
            v.into_iter().map(f).collect()
        }
    }
}

// The generic entry points below erase their closures to `dyn` before they
// reach rayon, so that rayon's job, latch and splitting machinery is
// compiled once for the workspace, not once per caller and per type (it
// was half of the generated code of the discrepancy crate, whose kernels
// are generic over the kernel and the dimension). The per-item cost is one
// uncontended lock, small beside the work items these are used for
// (chunks, blocks, search batches, restarts).

/// A poisoned lock still holds its value: a panic in a task reaches the
/// caller through rayon anyway.
fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(PoisonError::into_inner)
}

/// `f(i)` for every `i < n` on the current rayon pool: the one
/// instantiation of rayon's parallel iterators behind [`map_range`] and
/// its relatives.
fn for_each_index(n: usize, f: &(dyn Fn(usize) + Sync)) {
    use rayon::prelude::*;
    (0..n).into_par_iter().for_each(f);
}

/// `f` inside a fresh pool of `n` threads (the one instantiation of
/// `ThreadPool::install`).
fn install_erased(n: NonZeroUsize, f: &mut (dyn FnMut() + Send)) -> Result<(), ParError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(n.get())
        .build()
        .map_err(|e| ParError {
            threads: n.get(),
            message: e.to_string(),
        })?;
    pool.install(f);
    Ok(())
}

/// The one instantiation of `rayon::join`.
fn join_erased(a: &mut (dyn FnMut() + Send), b: &mut (dyn FnMut() + Send)) {
    rayon::join(a, b);
}

/// `f(0), ..., f(n - 1)`, evaluated in parallel on the current rayon pool
/// when `parallel` (else in order on this thread), returned in index order
/// either way (so an ordered reduction of them does not depend on the
/// thread count).
pub fn map_range<R: Send>(parallel: bool, n: usize, f: impl Fn(usize) -> R + Sync) -> Vec<R> {
    if !parallel {
        return (0..n).map(f).collect();
    }
    let slots: Vec<Mutex<Option<R>>> = (0..n).map(|_| Mutex::new(None)).collect();
    for_each_index(n, &|i| {
        let r = f(i);
        *lock(&slots[i]) = Some(r);
    });
    // every slot is filled: a task that panicked has re-raised the panic here
    slots
        .into_iter()
        .filter_map(|m| m.into_inner().unwrap_or_else(PoisonError::into_inner))
        .collect()
}

/// `f(c, chunk)` for the `c`-th chunk of `chunk` items of `data` (the last
/// may be shorter), in parallel on the current rayon pool
/// (`par_chunks_mut(chunk).enumerate().for_each`).
pub fn for_each_chunk_mut<T: Send>(
    data: &mut [T],
    chunk: usize,
    f: impl Fn(usize, &mut [T]) + Sync,
) {
    let chunks: Vec<Mutex<&mut [T]>> = data.chunks_mut(chunk.max(1)).map(Mutex::new).collect();
    for_each_index(chunks.len(), &|c| f(c, &mut lock(&chunks[c])));
}

/// `f(i, item)` for every item of `data` in parallel on the current rayon
/// pool until one fails (`par_iter_mut().enumerate().try_for_each`): `Ok`
/// if every call succeeded, else the error of the failing call with the
/// lowest index among those that ran (items after a failure may be
/// skipped).
pub fn try_for_each_mut<T: Send, E: Send>(
    data: &mut [T],
    f: impl Fn(usize, &mut T) -> Result<(), E> + Sync,
) -> Result<(), E> {
    let items: Vec<Mutex<&mut T>> = data.iter_mut().map(Mutex::new).collect();
    let failed = AtomicBool::new(false);
    let first: Mutex<Option<(usize, E)>> = Mutex::new(None);
    for_each_index(items.len(), &|i| {
        if failed.load(Ordering::Relaxed) {
            return;
        }
        if let Err(e) = f(i, &mut lock(&items[i])) {
            failed.store(true, Ordering::Relaxed);
            let mut slot = lock(&first);
            if slot.as_ref().is_none_or(|(j, _)| i < *j) {
                *slot = Some((i, e));
            }
        }
    });
    match first.into_inner().unwrap_or_else(PoisonError::into_inner) {
        Some((_, e)) => Err(e),
        None => Ok(()),
    }
}

/// `(a(), b())`, the two possibly in parallel on the current rayon pool
/// (`rayon::join`).
pub fn join<RA: Send, RB: Send>(
    a: impl FnOnce() -> RA + Send,
    b: impl FnOnce() -> RB + Send,
) -> (RA, RB) {
    let (mut a, mut b) = (Some(a), Some(b));
    let (mut ra, mut rb) = (None, None);
    join_erased(&mut || ra = a.take().map(|a| a()), &mut || {
        rb = b.take().map(|b| b())
    });
    match (ra, rb) {
        (Some(ra), Some(rb)) => (ra, rb),
        // rayon::join runs both closures once before it returns (a panic
        // in either is re-raised above)
        _ => unreachable!("rayon::join returned without running both closures"),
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

    /// The erased helpers against their sequential meaning, on a pool of
    /// three threads (so that the parallel paths run).
    #[test]
    fn erased_helpers_match_the_sequential_loops() {
        Par::threads_n(3)
            .install(|| {
                let f = |i: usize| (i * i) as u64 % 97;
                let want: Vec<u64> = (0..1000).map(f).collect();
                assert_eq!(map_range(true, 1000, f), want);
                assert_eq!(map_range(false, 1000, f), want);
                assert!(map_range(true, 0, f).is_empty());
                let v: Vec<String> = (0..50).map(|i| i.to_string()).collect();
                let lens = Par::threads_n(3).map(v.clone(), |s| s.len());
                assert_eq!(lens, v.iter().map(String::len).collect::<Vec<_>>());

                let mut data = vec![0usize; 1003];
                for_each_chunk_mut(&mut data, 10, |c, chunk| {
                    for (j, x) in chunk.iter_mut().enumerate() {
                        *x = c * 10 + j;
                    }
                });
                assert_eq!(data, (0..1003).collect::<Vec<_>>());

                let mut ok = vec![1.0f64; 500];
                let r: Result<(), usize> = try_for_each_mut(&mut ok, |i, x| {
                    *x += i as f64;
                    Ok(())
                });
                assert!(r.is_ok());
                assert!(ok.iter().enumerate().all(|(i, &x)| x == 1.0 + i as f64));
                // every item from 200 on fails: the error is one of theirs
                let e = try_for_each_mut(&mut ok, |i, _| if i >= 200 { Err(i) } else { Ok(()) });
                assert!(matches!(e, Err(i) if i >= 200), "{e:?}");

                let (a, b) = join(|| (0..100u64).sum::<u64>(), || "right".to_string());
                assert_eq!((a, b.as_str()), (4950, "right"));
            })
            .unwrap();
    }
}
