//! TT-cross on a tensor grid (docs/MATH.md section 7.4): a tensor-train
//! approximation `f(i_1..i_m) ~ G_1[i_1] ... G_m[i_m]` of a function known
//! only through its values, built from `O(m r^2 N)` of them.
//!
//! One left-to-right sweep at level `l` evaluates the fibre matrix
//! `C[(a, i), b] = f(I_<l[a], i, J_>l[b])` for the current left and right
//! index sets, orthogonalises it (`C = Q R`), picks the rows of `Q` with
//! (quasi-)maximal volume (maxvol, Goreinov, Oseledets, Savostyanov,
//! Tyrtyshnikov, Zamarashkin 2010) and keeps `G_l = Q Q[rows]^-1`, which
//! interpolates at those rows; the rows become the next left index set.
//! A right-to-left sweep updates the right index sets the same way. The
//! rank grows between sweeps (random right indices added) until the
//! approximation holds at random grid points, then TT rounding (SVD
//! truncation, Oseledets 2011) removes the surplus rank.

use nalgebra::DMatrix;

/// A tensor train on a grid of `n[l]` nodes per level: core `l` is
/// `[a][i][b]`, `ranks[l] x n[l] x ranks[l + 1]`, row-major.
#[derive(Debug, Clone)]
pub(crate) struct NodalTt {
    pub n: Vec<usize>,
    pub ranks: Vec<usize>,
    pub cores: Vec<Vec<f64>>,
}

impl NodalTt {
    /// The value at a multi-index.
    pub fn eval(&self, idx: &[usize]) -> f64 {
        let mut v = vec![1.0];
        for (l, core) in self.cores.iter().enumerate() {
            let (r0, nl, r1) = (self.ranks[l], self.n[l], self.ranks[l + 1]);
            let mut w = vec![0.0; r1];
            for (a, va) in v.iter().enumerate().take(r0) {
                let row = &core[(a * nl + idx[l]) * r1..(a * nl + idx[l] + 1) * r1];
                for (wb, c) in w.iter_mut().zip(row) {
                    *wb += va * c;
                }
            }
            v = w;
        }
        v[0]
    }
}

/// A small deterministic generator (SplitMix64) for the random indices.
#[derive(Debug, Clone)]
pub(crate) struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in `[0, 1)`.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.uniform() * n as f64) as usize % n.max(1)
    }
}

/// The function on the grid, evaluated in batches of multi-indices.
pub(crate) type Sampler<'a, E> = dyn FnMut(&[Vec<usize>]) -> Result<Vec<f64>, E> + 'a;

/// Left index sets `I[l]` (multi-indices over levels `0..l`) and right
/// index sets `J[l]` (over levels `l..m`), `I[0] = J[m] = {()}`.
#[derive(Debug, Clone)]
pub(crate) struct Cross {
    n: Vec<usize>,
    left: Vec<Vec<Vec<usize>>>,
    right: Vec<Vec<Vec<usize>>>,
}

/// Rows of (quasi-)maximal volume of a tall matrix with full column rank:
/// greedy pivoting, then swaps while an entry of `A A[rows]^-1` exceeds
/// `1 + 1e-2` in modulus (at most 100 swaps).
pub(crate) fn maxvol(a: &DMatrix<f64>) -> Vec<usize> {
    let (n, r) = a.shape();
    // greedy start: Gaussian elimination with row pivoting
    let mut work = a.clone();
    let mut rows = Vec::with_capacity(r);
    let mut used = vec![false; n];
    for j in 0..r {
        let mut best = (0.0_f64, usize::MAX);
        for i in (0..n).filter(|&i| !used[i]) {
            let v = work[(i, j)].abs();
            if v > best.0 || best.1 == usize::MAX {
                best = (v, i);
            }
        }
        let p = best.1;
        used[p] = true;
        rows.push(p);
        let piv = work[(p, j)];
        if piv != 0.0 {
            for i in 0..n {
                if i != p {
                    let f = work[(i, j)] / piv;
                    if f != 0.0 {
                        for k in j..r {
                            let v = work[(p, k)];
                            work[(i, k)] -= f * v;
                        }
                    }
                }
            }
        }
    }
    for _ in 0..100 {
        let sub = a.select_rows(rows.iter());
        let Some(inv) = sub.try_inverse() else {
            break;
        };
        let b = a * inv;
        let mut best = (0.0_f64, 0, 0);
        for i in 0..n {
            for j in 0..r {
                let v = b[(i, j)].abs();
                if v > best.0 {
                    best = (v, i, j);
                }
            }
        }
        if best.0 <= 1.0 + 1e-2 {
            break;
        }
        rows[best.2] = best.1;
    }
    rows
}

/// `Q` of a thin QR decomposition (`rows x min(rows, cols)`).
fn thin_q(c: DMatrix<f64>) -> DMatrix<f64> {
    c.qr().q()
}

impl Cross {
    /// Empty index sets, the right ones filled with `rank` random
    /// multi-indices (fewer where the grid has fewer).
    pub fn new(n: &[usize], rank: usize, rng: &mut Rng) -> Self {
        let m = n.len();
        let mut c = Cross {
            n: n.to_vec(),
            left: vec![Vec::new(); m + 1],
            right: vec![Vec::new(); m + 1],
        };
        c.left[0] = vec![Vec::new()];
        c.right[m] = vec![Vec::new()];
        c.pad(rank, rng);
        c
    }

    /// Add random right multi-indices until each set has `rank` of them
    /// (or as many as its levels have).
    pub fn pad(&mut self, rank: usize, rng: &mut Rng) {
        let m = self.n.len();
        for l in 1..m {
            let cap = self.n[l..]
                .iter()
                .try_fold(1usize, |acc, &k| acc.checked_mul(k))
                .unwrap_or(usize::MAX);
            let want = rank.min(cap);
            let mut tries = 0;
            while self.right[l].len() < want && tries < 100 * want {
                tries += 1;
                let idx: Vec<usize> = self.n[l..].iter().map(|&k| rng.below(k)).collect();
                if !self.right[l].contains(&idx) {
                    self.right[l].push(idx);
                }
            }
        }
    }

    /// Evaluate the fibre of level `l`: `out[(a * N + i) * rb + b]`.
    fn fibre<E>(&self, l: usize, f: &mut Sampler<'_, E>) -> Result<Vec<f64>, E> {
        let nl = self.n[l];
        let mut pts = Vec::with_capacity(self.left[l].len() * nl * self.right[l + 1].len());
        for il in &self.left[l] {
            for i in 0..nl {
                for jr in &self.right[l + 1] {
                    let mut idx = il.clone();
                    idx.push(i);
                    idx.extend_from_slice(jr);
                    pts.push(idx);
                }
            }
        }
        f(&pts)
    }

    /// A left-to-right sweep: new left index sets and the interpolating
    /// cores.
    pub fn sweep_right<E>(&mut self, f: &mut Sampler<'_, E>) -> Result<NodalTt, E> {
        let m = self.n.len();
        let mut cores = Vec::with_capacity(m);
        let mut ranks = vec![1; m + 1];
        for l in 0..m {
            let (ra, nl, rb) = (self.left[l].len(), self.n[l], self.right[l + 1].len());
            let vals = self.fibre(l, f)?;
            if l + 1 == m {
                cores.push(vals);
                break;
            }
            let c = DMatrix::from_row_slice(ra * nl, rb, &vals);
            let q = thin_q(c);
            let rows = maxvol(&q);
            let sub = q.select_rows(rows.iter());
            let inv = sub
                .try_inverse()
                .unwrap_or_else(|| DMatrix::identity(rows.len(), rows.len()));
            let g = &q * inv;
            let k = rows.len();
            let mut core = vec![0.0; ra * nl * k];
            for r in 0..ra * nl {
                for j in 0..k {
                    core[r * k + j] = g[(r, j)];
                }
            }
            cores.push(core);
            ranks[l + 1] = k;
            self.left[l + 1] = rows
                .iter()
                .map(|&r| {
                    let mut idx = self.left[l][r / nl].clone();
                    idx.push(r % nl);
                    idx
                })
                .collect();
        }
        Ok(NodalTt {
            n: self.n.clone(),
            ranks,
            cores,
        })
    }

    /// A right-to-left sweep: new right index sets.
    pub fn sweep_left<E>(&mut self, f: &mut Sampler<'_, E>) -> Result<(), E> {
        let m = self.n.len();
        for l in (1..m).rev() {
            let (ra, nl, rb) = (self.left[l].len(), self.n[l], self.right[l + 1].len());
            let vals = self.fibre(l, f)?;
            // rows (i, b), columns a
            let c = DMatrix::from_fn(nl * rb, ra, |row, a| {
                let (i, b) = (row / rb, row % rb);
                vals[(a * nl + i) * rb + b]
            });
            let q = thin_q(c);
            let rows = maxvol(&q);
            self.right[l] = rows
                .iter()
                .map(|&r| {
                    let mut idx = vec![r / rb];
                    idx.extend_from_slice(&self.right[l + 1][r % rb]);
                    idx
                })
                .collect();
        }
        Ok(())
    }
}

/// TT rounding: right-to-left orthogonalisation, then left-to-right
/// truncated SVDs dropping singular values whose tail is below
/// `eps ||T||_F / sqrt(m - 1)` (so `||T - T~||_F <= eps ||T||_F`).
pub(crate) fn round(tt: &NodalTt, eps: f64) -> NodalTt {
    let m = tt.n.len();
    let mut cores = tt.cores.clone();
    let mut ranks = tt.ranks.clone();
    if m < 2 {
        return tt.clone();
    }
    for l in (1..m).rev() {
        let (ra, nl, rb) = (ranks[l], tt.n[l], ranks[l + 1]);
        // core_l as ra x (nl rb); its transpose = Q R
        let ct = DMatrix::from_fn(nl * rb, ra, |row, a| cores[l][a * nl * rb + row]);
        let qr = ct.qr();
        let (q, r) = (qr.q(), qr.r());
        let k = q.ncols();
        let mut core = vec![0.0; k * nl * rb];
        for a in 0..k {
            for row in 0..nl * rb {
                core[a * nl * rb + row] = q[(row, a)];
            }
        }
        cores[l] = core;
        // core_{l-1} (r_{l-1} n_{l-1} x ra) times R^T (ra x k)
        let (rp, np) = (ranks[l - 1], tt.n[l - 1]);
        let prev = DMatrix::from_row_slice(rp * np, ra, &cores[l - 1]);
        let next = prev * r.transpose();
        cores[l - 1] = row_major(&next);
        ranks[l] = k;
    }
    let norm = cores[0].iter().map(|v| v * v).sum::<f64>().sqrt();
    let delta = eps * norm / ((m - 1) as f64).sqrt();
    for l in 0..m - 1 {
        let (ra, nl, rb) = (ranks[l], tt.n[l], ranks[l + 1]);
        let c = DMatrix::from_row_slice(ra * nl, rb, &cores[l]);
        let svd = c.svd(true, true);
        let (Some(u), Some(vt)) = (svd.u, svd.v_t) else {
            continue;
        };
        let s = svd.singular_values;
        let mut order: Vec<usize> = (0..s.len()).collect();
        order.sort_by(|&a, &b| s[b].total_cmp(&s[a]));
        let mut k = order.len();
        let mut tail = 0.0;
        while k > 1 {
            let next = tail + s[order[k - 1]] * s[order[k - 1]];
            if next.sqrt() > delta {
                break;
            }
            tail = next;
            k -= 1;
        }
        let keep = &order[..k];
        let uk = u.select_columns(keep.iter());
        let svt = DMatrix::from_fn(k, rb, |i, j| s[keep[i]] * vt[(keep[i], j)]);
        cores[l] = row_major(&uk);
        let (nn, rc) = (tt.n[l + 1], ranks[l + 2]);
        let next = DMatrix::from_row_slice(rb, nn * rc, &cores[l + 1]);
        cores[l + 1] = row_major(&(svt * next));
        ranks[l + 1] = k;
    }
    NodalTt {
        n: tt.n.clone(),
        ranks,
        cores,
    }
}

fn row_major(a: &DMatrix<f64>) -> Vec<f64> {
    let (r, c) = a.shape();
    let mut out = vec![0.0; r * c];
    for i in 0..r {
        for j in 0..c {
            out[i * c + j] = a[(i, j)];
        }
    }
    out
}
