//! Reference low-discrepancy point sequences (for tests, benchmarks and
//! comparisons): Halton and the 2D Sobol sequence, unscrambled, from the origin.

/// Radical inverse of `i` in base `b` (van der Corput; exact in binary for base 2).
pub fn radical_inverse(mut i: u64, b: u64) -> f64 {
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

/// The first twelve primes: the Halton bases.
pub const HALTON_BASES: [u64; 12] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37];

/// The first `n` points of the Halton sequence in `d` dimensions (bases 2,
/// 3, 5, ...; `d` is capped at 12), starting with the origin (index 0), as
/// rows; scipy's `Halton(d, scramble=False)`.
pub fn halton(n: usize, d: usize) -> Vec<Vec<f64>> {
    (0..n as u64)
        .map(|i| {
            HALTON_BASES[..d.min(12)]
                .iter()
                .map(|&b| radical_inverse(i, b))
                .collect()
        })
        .collect()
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
            vec![radical_inverse(i, 2), x2 as f64 * scale]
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
        let h = halton(4, 2);
        assert_eq!(h[3], vec![0.75, 1.0 / 9.0]);
    }
}
