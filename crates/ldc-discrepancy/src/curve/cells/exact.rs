//! Exact mode (2D): the exact maximum of `|F|` over a cell whose kinked
//! terms only have oblique kinks, by the lines through the planes of the
//! arrangement (module docs of `cells`).

use super::*;

impl Model<'_> {
    /// Exact maximum of `|F|` over a cell whose kinked terms only have
    /// oblique kinks (d = 2, so at most 4 parameters; module docs).
    pub(super) fn solve_cell(&self, cell: &Cell) -> f64 {
        let m = self.m;
        debug_assert!(m <= MAXM);
        // hyperplanes a.z = b
        let mut planes: Vec<([f64; MAXM], f64)> = Vec::with_capacity(2 * m + cell.kinked.len());
        for i in 0..m {
            let mut a = [0.0; MAXM];
            a[i] = 1.0;
            planes.push((a, cell.iv[i].lo.x));
            if cell.iv[i].width() > 0.0 {
                planes.push((a, cell.iv[i].hi.x));
            }
        }
        for &t in &cell.kinked {
            let (s, corner) = self.split_term(t);
            let (p, _, dir, _) = self.seg(s);
            for k in 0..self.d {
                for l in (k + 1)..self.d {
                    if dir[k] == 0.0 || dir[l] == 0.0 {
                        continue;
                    }
                    // (z_k - p_k) d_l - (z_l - p_l) d_k = 0
                    let mut a = [0.0; MAXM];
                    a[self.param(k, corner)] += dir[l];
                    a[self.param(l, corner)] -= dir[k];
                    planes.push((a, p[k] * dir[l] - p[l] * dir[k]));
                }
            }
        }
        let mut best = 0.0f64;
        // the cell's vertices (covers cells without any line, e.g. points)
        let mut zx = [0.0; MAXM];
        for v in 0..(1usize << m) {
            for (i, z) in zx[..m].iter_mut().enumerate() {
                *z = if (v >> i) & 1 == 1 {
                    cell.iv[i].hi.x
                } else {
                    cell.iv[i].lo.x
                };
            }
            best = best.max(self.f_in_cell(cell, &zx).abs());
        }
        let r = m - 1;
        let np = planes.len();
        if np < r {
            return best;
        }
        let mut comb = [0usize; MAXM];
        for (i, c) in comb[..r].iter_mut().enumerate() {
            *c = i;
        }
        let mut center = [0.0; MAXM];
        for (c, v) in center.iter_mut().zip(&cell.iv) {
            *c = 0.5 * (v.lo.x + v.hi.x);
        }
        let scale: f64 = cell.iv.iter().map(|v| v.width()).fold(0.0, f64::max);
        let mut ts: Vec<f64> = Vec::with_capacity(np + 2);
        let mut fs: Vec<f64> = Vec::with_capacity(np + 2);
        loop {
            if let Some((z0, dir)) = line_through(&planes, &comb[..r], &center, m) {
                best = best.max(self.along_line(cell, &planes, &z0, &dir, scale, &mut ts, &mut fs));
            }
            // next combination
            let mut i = r;
            loop {
                if i == 0 {
                    return best;
                }
                i -= 1;
                if comb[i] < np - r + i {
                    comb[i] += 1;
                    for k in (i + 1)..r {
                        comb[k] = comb[k - 1] + 1;
                    }
                    break;
                }
            }
        }
    }

    /// `F` at a point of the cell (clamped into it; steps decided by the cell).
    pub(super) fn f_in_cell(&self, cell: &Cell, z: &[f64; MAXM]) -> f64 {
        let m = self.m;
        let mut zx = [0.0; MAXM];
        let mut e = [Ext { x: 0.0, plus: true }; MAXM];
        for i in 0..m {
            let v = cell.iv[i];
            let x = z[i].clamp(v.lo.x, v.hi.x);
            let plus = if x >= v.hi.x {
                v.hi.plus
            } else if x <= v.lo.x {
                v.lo.plus
            } else {
                true
            };
            zx[i] = x;
            e[i] = Ext { x, plus };
        }
        self.f_at(cell, &e[..m], &zx[..m])
    }

    #[allow(clippy::too_many_arguments)]
    pub(super) fn along_line(
        &self,
        cell: &Cell,
        planes: &[([f64; MAXM], f64)],
        z0: &[f64; MAXM],
        dir: &[f64; MAXM],
        scale: f64,
        ts: &mut Vec<f64>,
        fs: &mut Vec<f64>,
    ) -> f64 {
        let m = self.m;
        let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
        let tol = 1e-12 * scale.max(1e-300);
        for i in 0..m {
            let (lo, hi) = (cell.iv[i].lo.x, cell.iv[i].hi.x);
            if dir[i].abs() <= 1e-14 {
                if z0[i] < lo - tol || z0[i] > hi + tol {
                    return 0.0;
                }
            } else {
                let (a, b) = ((lo - z0[i]) / dir[i], (hi - z0[i]) / dir[i]);
                t0 = t0.max(a.min(b));
                t1 = t1.min(a.max(b));
            }
        }
        if t0 > t1 || !t0.is_finite() || !t1.is_finite() {
            return 0.0;
        }
        ts.clear();
        fs.clear();
        ts.push(t0);
        ts.push(t1);
        for (a, b) in planes {
            let ad: f64 = (0..m).map(|i| a[i] * dir[i]).sum();
            if ad.abs() > 1e-14 {
                let t = (b - (0..m).map(|i| a[i] * z0[i]).sum::<f64>()) / ad;
                if t > t0 && t < t1 {
                    ts.push(t);
                }
            }
        }
        ts.sort_by(f64::total_cmp);
        ts.dedup();
        // quadratic coefficient of F along the line: -prod w_k(dir)
        let gamma = -self.vol(&dir[..m]);
        let point = |t: f64| -> [f64; MAXM] {
            let mut z = [0.0; MAXM];
            for i in 0..m {
                z[i] = z0[i] + t * dir[i];
            }
            z
        };
        let mut best = 0.0f64;
        for &t in ts.iter() {
            let f = self.f_in_cell(cell, &point(t));
            best = best.max(f.abs());
            fs.push(f);
        }
        if gamma != 0.0 {
            for w in 0..ts.len().saturating_sub(1) {
                let (ta, tb) = (ts[w], ts[w + 1]);
                if tb <= ta {
                    continue;
                }
                let beta = (fs[w + 1] - fs[w]) / (tb - ta) - gamma * (ta + tb);
                let tc = -beta / (2.0 * gamma);
                if tc > ta && tc < tb {
                    best = best.max(self.f_in_cell(cell, &point(tc)).abs());
                }
            }
        }
        best
    }
}

/// The line through `m - 1` planes (`None` if they are dependent): a point
/// (the one nearest `center` along the direction) and the unit direction.
#[allow(clippy::needless_range_loop)]
pub(super) fn line_through(
    planes: &[([f64; MAXM], f64)],
    comb: &[usize],
    center: &[f64; MAXM],
    m: usize,
) -> Option<([f64; MAXM], [f64; MAXM])> {
    let r = comb.len();
    // direction: cofactors of the r x m matrix
    let mut dir = [0.0; MAXM];
    for i in 0..m {
        let mut mat = [[0.0; MAXM + 1]; MAXM];
        for (row, &c) in comb.iter().enumerate() {
            let mut col = 0;
            for k in 0..m {
                if k != i {
                    mat[row][col] = planes[c].0[k];
                    col += 1;
                }
            }
        }
        let det = det(&mut mat, r);
        dir[i] = if i % 2 == 0 { det } else { -det };
    }
    let norm = dir[..m].iter().map(|x| x * x).sum::<f64>().sqrt();
    if norm <= 1e-12 {
        return None;
    }
    for x in dir[..m].iter_mut() {
        *x /= norm;
    }
    let mut mat = [[0.0; MAXM + 1]; MAXM];
    for (row, &c) in comb.iter().enumerate() {
        mat[row][..m].copy_from_slice(&planes[c].0[..m]);
        mat[row][m] = planes[c].1;
    }
    mat[r][..m].copy_from_slice(&dir[..m]);
    mat[r][m] = (0..m).map(|i| dir[i] * center[i]).sum();
    let z0 = solve(&mut mat, m)?;
    Some((z0, dir))
}

/// Determinant of the leading `n x n` block by Gaussian elimination with
/// partial pivoting.
#[allow(clippy::needless_range_loop)]
pub(super) fn det(a: &mut [[f64; MAXM + 1]; MAXM], n: usize) -> f64 {
    let mut det = 1.0;
    for c in 0..n {
        let mut p = c;
        for x in c..n {
            if a[x][c].abs() > a[p][c].abs() {
                p = x;
            }
        }
        if a[p][c] == 0.0 {
            return 0.0;
        }
        if p != c {
            a.swap(p, c);
            det = -det;
        }
        det *= a[c][c];
        for rrow in (c + 1)..n {
            let f = a[rrow][c] / a[c][c];
            for k in c..n {
                let v = a[c][k];
                a[rrow][k] -= f * v;
            }
        }
    }
    det
}

/// Solve the augmented `n x (n+1)` system in place.
#[allow(clippy::needless_range_loop)]
pub(super) fn solve(a: &mut [[f64; MAXM + 1]; MAXM], n: usize) -> Option<[f64; MAXM]> {
    for c in 0..n {
        let mut p = c;
        for x in c..n {
            if a[x][c].abs() > a[p][c].abs() {
                p = x;
            }
        }
        if a[p][c].abs() < 1e-300 {
            return None;
        }
        a.swap(p, c);
        for rrow in 0..n {
            if rrow != c {
                let f = a[rrow][c] / a[c][c];
                for k in c..=n {
                    let v = a[c][k];
                    a[rrow][k] -= f * v;
                }
            }
        }
    }
    let mut z = [0.0; MAXM];
    for i in 0..n {
        z[i] = a[i][n] / a[i][i];
    }
    Some(z)
}
