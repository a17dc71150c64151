//! Compensated accumulation with a deterministic order.
//!
//! [`DdSum`] keeps a double-double running sum (error about `n * 2^-104`
//! relative to the sum of magnitudes). Parallel reductions in this workspace
//! split the input into fixed chunks (independent of the thread count), sum
//! each chunk with a `DdSum` and add the chunk sums in index order, so results
//! are bitwise identical for every thread count.

use crate::dd::{two_sum, Dd};

/// A double-double accumulator.
#[derive(Clone, Copy, Debug, Default)]
pub struct DdSum {
    acc: Dd,
}

impl DdSum {
    /// An empty sum.
    pub fn new() -> Self {
        Self::default()
    }

    /// Add one `f64` term.
    #[inline(always)]
    pub fn add(&mut self, x: f64) {
        let (s, e) = two_sum(self.acc.hi, x);
        let lo = self.acc.lo + e;
        let (hi, lo) = two_sum(s, lo);
        self.acc = Dd { hi, lo };
    }

    /// Add a double-double term.
    #[inline]
    pub fn add_dd(&mut self, x: Dd) {
        self.acc += x;
    }

    /// The sum so far, as a double-double.
    pub fn value(&self) -> Dd {
        self.acc
    }
}

/// Fixed chunk length used by ordered parallel reductions (a constant, so the
/// reduction tree is the same whatever the thread count).
pub const CHUNK: usize = 4096;

/// Sum `f(i)` for `i in 0..n` in double-double, splitting into [`CHUNK`]s that
/// run on the current rayon pool when `parallel` is set, and adding the chunk
/// sums in index order (deterministic for every thread count).
pub fn ordered_sum<F>(n: usize, parallel: bool, f: F) -> Dd
where
    F: Fn(usize, &mut DdSum) + Sync,
{
    let chunks = n.div_ceil(CHUNK);
    let chunk_sum = |c: usize| {
        let mut s = DdSum::new();
        for i in c * CHUNK..((c + 1) * CHUNK).min(n) {
            f(i, &mut s);
        }
        s.value()
    };
    let parts: Vec<Dd> = crate::par::map_range(parallel && chunks > 1, chunks, chunk_sum);
    let mut total = Dd::ZERO;
    for p in parts {
        total += p;
    }
    total
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // exact values are the point of these checks
mod tests {
    use super::*;

    #[test]
    fn cancellation_is_recovered() {
        let mut s = DdSum::new();
        s.add(1e16);
        for _ in 0..1000 {
            s.add(1.0);
        }
        s.add(-1e16);
        assert_eq!(s.value().to_f64(), 1000.0);
    }

    #[test]
    fn ordered_sum_is_thread_invariant() {
        let f = |i: usize, s: &mut DdSum| {
            s.add(((i as f64) * 0.37).sin() * 1e-3 + 1.0 / (1.0 + i as f64))
        };
        let seq = ordered_sum(100_000, false, f);
        let par = crate::Par::threads_n(2)
            .install(|| ordered_sum(100_000, true, f))
            .unwrap();
        assert_eq!(seq, par);
    }
}
