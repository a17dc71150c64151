//! Reference low-discrepancy point sequences (for tests, benchmarks and
//! comparisons): Halton and the 2D Sobol sequence, unscrambled, from the origin.

use crate::{DiscrepancyError, PointSet};

/// Radical inverse of `i` in base `b >= 2` (van der Corput; exact in binary
/// for base 2). A base below 2 is [`DiscrepancyError::InvalidParameter`].
///
/// ```
/// use ldc_discrepancy::sequences::radical_inverse;
/// assert_eq!(radical_inverse(3, 2).unwrap(), 0.75);
/// assert!(radical_inverse(3, 1).is_err());
/// ```
pub fn radical_inverse(i: u64, b: u64) -> Result<f64, DiscrepancyError> {
    if b < 2 {
        return Err(DiscrepancyError::InvalidParameter {
            name: "base",
            value: b.to_string(),
            valid: "an integer >= 2",
        });
    }
    Ok(vdc(i, b))
}

/// [`radical_inverse`] for a base known to be `>= 2`.
fn vdc(mut i: u64, b: u64) -> f64 {
    let inv = 1.0 / b as f64;
    let mut f = inv;
    let mut r = 0.0;
    while i > 0 {
        r += (i % b) as f64 * f;
        i /= b;
        f *= inv;
    }
    r
}

/// The first `d` primes (trial division: `d` is a dimension, small).
pub fn primes(d: usize) -> Vec<u64> {
    let mut p: Vec<u64> = Vec::with_capacity(d);
    let mut c = 2u64;
    while p.len() < d {
        if p.iter()
            .take_while(|&&q| q * q <= c)
            .all(|&q| !c.is_multiple_of(q))
        {
            p.push(c);
        }
        c += 1;
    }
    p
}

/// The first `n >= 1` points of the Halton sequence in any dimension
/// `d >= 1` (bases: the first `d` primes 2, 3, 5, ...), starting with the
/// origin (index 0); scipy's `Halton(d, scramble=False)`. `n = 0` is
/// [`DiscrepancyError::Empty`], `d = 0` [`DiscrepancyError::ZeroDimension`].
///
/// ```
/// use ldc_discrepancy::sequences::halton;
/// let h = halton(4, 2).unwrap();
/// assert_eq!(h.point(3), &[0.75, 1.0 / 9.0]);
/// assert_eq!(halton(2, 20).unwrap().point(1)[19], 1.0 / 71.0); // the 20th prime
/// ```
pub fn halton(n: usize, d: usize) -> Result<PointSet<'static>, DiscrepancyError> {
    if d == 0 {
        return Err(DiscrepancyError::ZeroDimension);
    }
    let bases = primes(d);
    let mut data = Vec::with_capacity(n.saturating_mul(d));
    for i in 0..n as u64 {
        data.extend(bases.iter().map(|&b| vdc(i, b)));
    }
    PointSet::new(data, d)
}

/// The first `n` points of the unscrambled 2D Sobol sequence (dimension 1:
/// van der Corput in base 2; dimension 2: primitive polynomial `x + 1`,
/// `m_1 = 1`, as in Joe and Kuo's tables), starting with the origin, in
/// natural order (point `i` is the XOR of the direction numbers selected by
/// the bits of `i`; the first `2^k` points are the same set as in Gray-code order).
pub fn sobol_2d(n: usize) -> Vec<Vec<f64>> {
    let bits = 32;
    let mut v2 = [0u64; 32];
    let mut m = 1u64;
    for (k, v) in v2.iter_mut().enumerate() {
        if k > 0 {
            m ^= m << 1;
        }
        *v = m << (bits - 1 - k);
    }
    let scale = 1.0 / (1u64 << bits) as f64;
    (0..n as u64)
        .map(|i| {
            let mut x2 = 0u64;
            for (j, v) in v2.iter().enumerate() {
                if i >> j & 1 == 1 {
                    x2 ^= v;
                }
            }
            vec![vdc(i, 2), x2 as f64 * scale]
        })
        .collect()
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // exact dyadic values
mod tests {
    use super::*;

    #[test]
    fn reference_sequences() {
        // Sobol second coordinate in natural order: the XOR of
        // v_1 = 1/2, v_2 = 3/4, v_3 = 5/8 by the bits of i.
        let s = sobol_2d(8);
        let want = [0.0, 0.5, 0.75, 0.25, 0.625, 0.125, 0.375, 0.875];
        for (p, w) in s.iter().zip(want) {
            assert_eq!(p[1], w);
        }
        assert_eq!(s[3][0], 0.75);
        let h = halton(4, 2).unwrap();
        assert_eq!(h.point(3), &[0.75, 1.0 / 9.0]);
    }

    #[test]
    fn bad_parameters_are_typed_errors() {
        for b in [0, 1] {
            assert!(matches!(
                radical_inverse(5, b),
                Err(DiscrepancyError::InvalidParameter { name: "base", .. })
            ));
        }
        assert_eq!(radical_inverse(5, 2).unwrap(), 0.625);
        assert!(matches!(halton(3, 0), Err(DiscrepancyError::ZeroDimension)));
        assert!(matches!(halton(0, 3), Err(DiscrepancyError::Empty)));
    }

    #[test]
    fn halton_in_every_dimension() {
        // the bases are the primes: compare with a sieve of Eratosthenes
        let n = 600;
        let mut sieve = vec![true; n];
        let mut want = Vec::new();
        for k in 2..n {
            if sieve[k] {
                want.push(k as u64);
                for m in (k * k..n).step_by(k) {
                    sieve[m] = false;
                }
            }
        }
        let d = want.len();
        assert_eq!(primes(d), want);
        // point 1 of the sequence is (1/p_1, ..., 1/p_d), beyond the old cap of 12
        let h = halton(2, d).unwrap();
        for (x, p) in h.point(1).iter().zip(&want) {
            assert_eq!(*x, 1.0 / *p as f64);
        }
    }
}
