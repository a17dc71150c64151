//! What one pass keeps of the first-hit values: per level, how many pixels
//! are covered by then (estimate, certainly, possibly), the sums behind the
//! expected detection length and its bounds, and the largest first hits
//! (docs/coverage.md, sections Estimates and Accuracy).
//!
//! A tally adds up the pixels of one tile; tiles are merged in tile order,
//! so the totals do not depend on the thread count.

use ldc_core::sum::DdSum;

/// Counts and sums over a set of pixels.
#[derive(Clone, Debug)]
pub(crate) struct Tally {
    /// Pixels of the domain.
    pub pixels: u64,
    /// `est[b]`: pixels whose estimate falls in bin `b` (the number of
    /// levels below it; `levels.len()` for never).
    pub est: Vec<u64>,
    /// The same for the lower bounds `T_{r+D}`.
    pub lo: Vec<u64>,
    /// The same for the upper bounds `T_{r-D}`.
    pub hi: Vec<u64>,
    /// `sum min(T_r, L_end)`.
    pub sum_est: DdSum,
    /// `sum min(T_{r+D}, L_end)`.
    pub sum_lo: DdSum,
    /// `sum min(T_{r-D}, L_end)`.
    pub sum_hi: DdSum,
    /// `sum (min(T_{r-D}, L_end) - min(T_{r+D}, L_end))^2`.
    pub sum_range2: DdSum,
    /// Largest estimate (`inf` if a sample is never reached).
    pub max_est: f64,
    /// Largest upper bound.
    pub max_hi: f64,
}

impl Tally {
    /// An empty tally for `levels` levels.
    pub fn new(levels: usize) -> Self {
        Tally {
            pixels: 0,
            est: vec![0; levels + 1],
            lo: vec![0; levels + 1],
            hi: vec![0; levels + 1],
            sum_est: DdSum::new(),
            sum_lo: DdSum::new(),
            sum_hi: DdSum::new(),
            sum_range2: DdSum::new(),
            max_est: f64::NEG_INFINITY,
            max_hi: f64::NEG_INFINITY,
        }
    }

    /// Add `count` pixels that no segment reaches (a tile without segments).
    pub fn add_unreached(&mut self, count: u64, levels: &[f64]) {
        if count == 0 {
            return;
        }
        let m = levels.len();
        let l_end = levels[m - 1];
        self.pixels += count;
        self.est[m] += count;
        self.lo[m] += count;
        self.hi[m] += count;
        // min(inf, L_end) = L_end per pixel
        self.sum_est.add(count as f64 * l_end);
        self.sum_lo.add(count as f64 * l_end);
        self.sum_hi.add(count as f64 * l_end);
        self.max_est = f64::INFINITY;
        self.max_hi = f64::INFINITY;
    }

    /// Add the pixels of one tile (those marked free, or all), summing in
    /// pixel order. Neighbouring pixels mostly fall in the same bin: the
    /// previous pixel's bin is tried first.
    #[inline(always)]
    pub fn add_tile(
        &mut self,
        est: &[f64],
        lo: &[f64],
        hi: &[f64],
        free: Option<&[bool]>,
        levels: &[f64],
    ) {
        let m = levels.len();
        let l_end = levels[m - 1];
        let in_bin = |b: usize, t: f64| (b == 0 || levels[b - 1] < t) && (b == m || t <= levels[b]);
        let bin = |hint: usize, t: f64| {
            if in_bin(hint, t) {
                hint
            } else {
                levels.partition_point(|&l| l < t)
            }
        };
        let (mut s_est, mut s_lo, mut s_hi, mut s_r2) = (0.0, 0.0, 0.0, 0.0);
        let (mut max_est, mut max_hi) = (self.max_est, self.max_hi);
        let mut b = 0;
        for k in 0..est.len() {
            if free.is_some_and(|f| !f[k]) {
                continue;
            }
            let (e, l, h) = (est[k], lo[k], hi[k]);
            b = bin(b, e);
            self.est[b] += 1;
            self.lo[bin(b, l)] += 1;
            self.hi[bin(b, h)] += 1;
            self.pixels += 1;
            let (e, l, h) = (e.min(l_end), l.min(l_end), h.min(l_end));
            s_est += e;
            s_lo += l;
            s_hi += h;
            s_r2 += (h - l) * (h - l);
            max_est = max_est.max(est[k]);
            max_hi = max_hi.max(hi[k]);
        }
        self.sum_est.add(s_est);
        self.sum_lo.add(s_lo);
        self.sum_hi.add(s_hi);
        self.sum_range2.add(s_r2);
        self.max_est = max_est;
        self.max_hi = max_hi;
    }

    /// Add another tally (in tile order).
    pub fn merge(&mut self, o: &Tally) {
        self.pixels += o.pixels;
        for (a, b) in [
            (&mut self.est, &o.est),
            (&mut self.lo, &o.lo),
            (&mut self.hi, &o.hi),
        ] {
            for (x, y) in a.iter_mut().zip(b) {
                *x += y;
            }
        }
        self.sum_est.add_dd(o.sum_est.value());
        self.sum_lo.add_dd(o.sum_lo.value());
        self.sum_hi.add_dd(o.sum_hi.value());
        self.sum_range2.add_dd(o.sum_range2.value());
        self.max_est = self.max_est.max(o.max_est);
        self.max_hi = self.max_hi.max(o.max_hi);
    }

    /// Pixels reached by level `j` (`T <= levels[j]`), from a bin histogram.
    pub fn reached(hist: &[u64], j: usize) -> u64 {
        hist[..=j].iter().sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bins_and_counts() {
        let levels = [1.0, 2.0, 4.0];
        let mut t = Tally::new(3);
        let est = [0.5, 1.0, 3.0, f64::INFINITY, 0.1];
        let lo = [0.4, 0.9, 2.5, 3.9, 0.0];
        let hi = [0.6, 1.5, f64::INFINITY, f64::INFINITY, 0.2];
        // the last pixel is outside the domain
        t.add_tile(
            &est,
            &lo,
            &hi,
            Some(&[true, true, true, true, false]),
            &levels,
        );
        // estimate: 2 reached by 1.0 (0.5 and 1.0 <= 1), 3 by 4.0
        assert_eq!(Tally::reached(&t.est, 0), 2);
        assert_eq!(Tally::reached(&t.est, 1), 2);
        assert_eq!(Tally::reached(&t.est, 2), 3);
        // certainly (hi): 1 by 1.0, 2 by 2.0, 2 by 4.0
        assert_eq!(Tally::reached(&t.hi, 0), 1);
        assert_eq!(Tally::reached(&t.hi, 1), 2);
        assert_eq!(Tally::reached(&t.hi, 2), 2);
        // possibly (lo): 2 by 1.0, 2 by 2.0, 4 by 4.0
        assert_eq!(Tally::reached(&t.lo, 0), 2);
        assert_eq!(Tally::reached(&t.lo, 2), 4);
        assert!(t.max_est.is_infinite());
        let mut u = Tally::new(3);
        u.add_unreached(2, &levels);
        u.merge(&t);
        assert_eq!(u.pixels, 6);
        assert_eq!(Tally::reached(&u.lo, 2), 4);
        // sum of min(est, 4): 0.5 + 1 + 3 + 4 + 2 * 4
        assert!((u.sum_est.value().to_f64() - 16.5).abs() < 1e-15);
        // ranges: 0.2^2 + 0.6^2 + 1.5^2 + 0.1^2 (the last: 4 - 3.9)
        assert!((t.sum_range2.value().to_f64() - (0.04 + 0.36 + 2.25 + 0.01)).abs() < 1e-12);
    }
}
