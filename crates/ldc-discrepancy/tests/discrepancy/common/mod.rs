//! Shared helpers of the integration tests.
#![allow(dead_code)]

/// Radical inverse of `i` in base `b` with `m` digits, as the integer numerator
/// over `b^m` (exact).
pub fn radical_inverse_num(mut i: u64, b: u64, m: u32) -> u64 {
    let mut a = 0;
    for _ in 0..m {
        a = a * b + i % b;
        i /= b;
    }
    a
}

/// First primes, the Halton bases.
pub const PRIMES: [u64; 10] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29];

/// Digits needed so that every index below `n` is represented exactly.
pub fn digits(n: u64, b: u64) -> u32 {
    let mut m = 0;
    let mut p = 1;
    while p < n {
        p *= b;
        m += 1;
    }
    m.max(1)
}

/// The first `n` unscrambled Halton points in dimension `d` (scipy's
/// `qmc.Halton(d, scramble=False)`, starting at the origin), as exact
/// numerators with their per-axis denominators, and as doubles.
pub fn halton(n: usize, d: usize) -> (Vec<Vec<u64>>, Vec<u64>, Vec<f64>) {
    let den: Vec<u64> = (0..d)
        .map(|k| PRIMES[k].pow(digits(n as u64, PRIMES[k])))
        .collect();
    let mut num = vec![vec![0u64; d]; n];
    let mut flat = Vec::with_capacity(n * d);
    for (i, row) in num.iter_mut().enumerate() {
        for k in 0..d {
            let m = digits(n as u64, PRIMES[k]);
            row[k] = radical_inverse_num(i as u64, PRIMES[k], m);
            flat.push(row[k] as f64 / den[k] as f64);
        }
    }
    (num, den, flat)
}
