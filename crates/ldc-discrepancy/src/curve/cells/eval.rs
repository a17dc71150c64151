//! Bounds of `F` on a cell: the exact values at the vertices (attained) and
//! the multilinear upper and lower bounds of the kinked terms.

use super::*;

impl Model<'_> {
    /// Refine a cell from its parent's model. Returns the best attained `|F|`
    /// and whether the cell was solved exactly (then `upper` is that value).
    pub(super) fn eval(&self, cell: &mut Cell, exact: bool, lower: f64) -> (f64, bool) {
        let m = self.m;
        match m {
            1 => return self.eval_vertices::<2>(cell, exact, lower),
            2 => return self.eval_vertices::<4>(cell, exact, lower),
            3 => return self.eval_vertices::<8>(cell, exact, lower),
            4 => return self.eval_vertices::<16>(cell, exact, lower),
            5 => return self.eval_vertices::<32>(cell, exact, lower),
            6 => return self.eval_vertices::<64>(cell, exact, lower),
            _ => {}
        }
        let parent = std::mem::take(&mut cell.kinked);
        let mut keep = Vec::with_capacity(parent.len());
        let (mut kmin, mut kmax) = (0.0f64, 0.0f64);
        let mut oblique = true;
        // affine bounds of kinked terms: sum of +-A, one-sided slacks
        let mut tc0 = 0.0f64;
        let mut tg = vec![0.0f64; m];
        let (mut slack_plus, mut slack_minus) = (0.0f64, 0.0f64);
        let lo: Vec<Ext> = cell.iv.iter().map(|v| v.lo).collect();
        let hi: Vec<Ext> = cell.iv.iter().map(|v| v.hi).collect();
        let mut cands = Cands::new(false, exact);
        for t in parent {
            match self.classify(t, &cell.iv, &mut cands) {
                Class::Zero => {}
                Class::Linear { c, a, b } => cell.fold_linear(c, a, b),
                Class::Kinked { oblique: ob } => {
                    oblique &= ob;
                    if let Some((c, a, b, delta, sign)) = self.affine_bound(t, &cell.iv) {
                        tc0 += c;
                        if a.0 != NONE {
                            tg[a.0] += a.1;
                        }
                        if b.0 != NONE {
                            tg[b.0] += b.1;
                        }
                        if sign > 0.0 {
                            slack_minus += delta;
                        } else {
                            slack_plus += delta;
                        }
                    } else {
                        let (x, y) = (self.term_value(t, &lo), self.term_value(t, &hi));
                        kmin += x.min(y);
                        kmax += x.max(y);
                    }
                    keep.push(t);
                }
            }
        }
        cell.kinked = keep;
        if m <= 12 {
            let (mut best, mut worst) = ((f64::NEG_INFINITY, 0usize), (f64::INFINITY, 0usize));
            let mut zx = vec![0.0; m];
            for v in 0..(1usize << m) {
                for (i, z) in zx.iter_mut().enumerate() {
                    *z = if (v >> i) & 1 == 1 {
                        cell.iv[i].hi.x
                    } else {
                        cell.iv[i].lo.x
                    };
                }
                let f = self.lin(cell, &zx) - self.vol(&zx)
                    + tc0
                    + tg.iter().zip(&zx).map(|(g, z)| g * z).sum::<f64>();
                if f > best.0 {
                    best = (f, v);
                }
                if f < worst.0 {
                    worst = (f, v);
                }
            }
            cell.upper = (best.0 + kmax + slack_plus).max(-(worst.0 + kmin) + slack_minus);
            let mut attained = 0.0f64;
            for v in [best.1, worst.1] {
                let z: Vec<Ext> = (0..m)
                    .map(|i| if (v >> i) & 1 == 1 { hi[i] } else { lo[i] })
                    .collect();
                let zx: Vec<f64> = z.iter().map(|e| e.x).collect();
                attained = attained.max(self.f_at(cell, &z, &zx).abs());
            }
            self.finish(cell, exact && oblique, lower, attained)
        } else {
            // interval arithmetic for many parameters
            let c0 = cell.c0.value().to_f64() + tc0;
            let (mut lmax, mut lmin) = (c0, c0);
            let gs: Vec<f64> = cell.g.iter().zip(&tg).map(|(a, b)| a + b).collect();
            for (g, v) in gs.iter().zip(&cell.iv) {
                let (a, b) = (g * v.lo.x, g * v.hi.x);
                lmax += a.max(b);
                lmin += a.min(b);
            }
            let (mut vlo, mut vhi) = (1.0f64, 1.0f64);
            for k in 0..self.d {
                let (a, b) = if self.extreme {
                    (
                        cell.iv[2 * k + 1].lo.x - cell.iv[2 * k].hi.x,
                        cell.iv[2 * k + 1].hi.x - cell.iv[2 * k].lo.x,
                    )
                } else {
                    (cell.iv[k].lo.x, cell.iv[k].hi.x)
                };
                let c = [vlo * a, vlo * b, vhi * a, vhi * b];
                vlo = c.iter().copied().fold(f64::INFINITY, f64::min);
                vhi = c.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            }
            cell.upper = (lmax - vlo + kmax + slack_plus).max(vhi - lmin - kmin + slack_minus);
            let mut attained = 0.0f64;
            for z in [&lo, &hi] {
                let zx: Vec<f64> = z.iter().map(|e| e.x).collect();
                attained = attained.max(self.f_at(cell, z, &zx).abs());
            }
            (attained, false)
        }
    }

    /// Vertex bounds of one kinked term on a cell (module docs, "vertex
    /// bounds"): adds the signed exact values `+-S/L` at the cell's
    /// vertices to `ex`, and signed values of multilinear functions bounding
    /// the term from above and below on the whole cell to `up` and `lo`.
    #[allow(clippy::needless_range_loop)]
    pub(super) fn kinked_vertices<const NV: usize>(
        &self,
        t: u32,
        cands: &Cands,
        up: &mut [f64; NV],
        lo: &mut [f64; NV],
        ex: &mut [f64; NV],
    ) {
        let (s, corner) = self.split_term(t);
        let nv = NV;
        let sign = self.sign(corner);
        let w = self.seg(s).3;
        let (hc, nh) = (&cands.hc, cands.nh);
        let (lc, nl) = (&cands.lc, cands.nl);
        // vertices where a step fails: a mask on the bit of its parameter
        let step_fail_lo = cands.step_fail_lo;
        // g = t_hi - t_lo (concave) and the exact values at the vertices
        let mut g = [0.0f64; NV];
        let mut f = [0.0f64; NV];
        let mut ub = [0.0f64; NV];
        let mut lb = [0.0f64; NV];
        // candidates outer, vertices inner (branch-free selections)
        let mut th = [1.0f64; NV];
        for &(j, a, b) in &hc[..nh] {
            for v in 0..nv {
                th[v] = fmin(th[v], if (v >> j) & 1 == 1 { b } else { a });
            }
        }
        let mut tl = [0.0f64; NV];
        for &(j, a, b) in &lc[..nl] {
            for v in 0..nv {
                tl[v] = fmax(tl[v], if (v >> j) & 1 == 1 { b } else { a });
            }
        }
        let mut gmin = f64::INFINITY;
        for v in 0..nv {
            g[v] = w * (th[v] - tl[v]);
            gmin = fmin(gmin, g[v]);
            // a failing step at `lo` fails at the vertices taking `lo` there
            let ok = (!v) & step_fail_lo == 0;
            f[v] = if ok { fmax(g[v], 0.0) } else { 0.0 };
        }
        // upper: the constant S(hi) (monotonicity), or max(P, 0) for an
        // affine P = w (u_a - w_b) >= g (one candidate of each side, or the
        // constants 1 and 0): max(P, 0) is convex, below the multilinear
        // interpolant of its vertex values. Take the least vertex sum.
        let fhi = f[nv - 1];
        let mut best = fhi * nv as f64;
        let mut best_pair: Option<(usize, usize)> = None;
        // P depends on at most two parameters (distinct: one candidate per
        // axis), so its vertex sum has at most four distinct values
        let q = nv as f64 * 0.25;
        for a in 0..=nh {
            let (ua0, ua1) = if a < nh {
                (hc[a].1, hc[a].2)
            } else {
                (1.0, 1.0)
            };
            for b in 0..=nl {
                let (wb0, wb1) = if b < nl {
                    (lc[b].1, lc[b].2)
                } else {
                    (0.0, 0.0)
                };
                let sum = q
                    * (fmax(w * (ua0 - wb0), 0.0)
                        + fmax(w * (ua0 - wb1), 0.0)
                        + fmax(w * (ua1 - wb0), 0.0)
                        + fmax(w * (ua1 - wb1), 0.0));
                if sum < best {
                    best = sum;
                    best_pair = Some((a, b));
                }
            }
        }
        match best_pair {
            None => ub[..nv].fill(fhi),
            Some((a, b)) => {
                // a parameter index beyond the cell's bits selects the constant
                let (ja, ua0, ua1) = if a < nh { hc[a] } else { (0, 1.0, 1.0) };
                let (jb, wb0, wb1) = if b < nl { lc[b] } else { (0, 0.0, 0.0) };
                for v in 0..nv {
                    let ua = if (v >> ja) & 1 == 1 { ua1 } else { ua0 };
                    let wb = if (v >> jb) & 1 == 1 { wb1 } else { wb0 };
                    // at least the exact value (rounding of the two forms)
                    ub[v] = fmax(fmax(w * (ua - wb), 0.0), f[v]);
                }
            }
        }
        // lower: exact vertex values when the term is concave on the cell
        // (no failing step, g >= 0 at every vertex hence everywhere); else
        // the multilinear interpolant of g (g concave, S >= g) or the
        // constant S(lo), whichever has the larger vertex sum.
        if step_fail_lo == 0 && gmin >= 0.0 {
            lb[..nv].copy_from_slice(&f[..nv]);
        } else {
            let flo = f[0];
            let gsum: f64 = g[..nv].iter().sum();
            if step_fail_lo == 0 && gsum > flo * nv as f64 {
                for v in 0..nv {
                    lb[v] = fmin(g[v], f[v]);
                }
            } else {
                lb[..nv].fill(flo);
            }
        }
        let (uu, ll) = if sign > 0.0 { (&ub, &lb) } else { (&lb, &ub) };
        for v in 0..nv {
            up[v] += sign * uu[v];
            lo[v] += sign * ll[v];
            ex[v] += sign * f[v];
        }
    }

    /// [`Self::eval`] with vertex bounds of the kinked terms (`m <= MAXV`).
    pub(super) fn eval_vertices<const NV: usize>(
        &self,
        cell: &mut Cell,
        exact: bool,
        lower: f64,
    ) -> (f64, bool) {
        let m = self.m;
        let nv = NV;
        let parent = std::mem::take(&mut cell.kinked);
        let mut keep = Vec::with_capacity(parent.len());
        let mut oblique = true;
        let mut up = [0.0f64; NV];
        let mut lo = [0.0f64; NV];
        let mut ex = [0.0f64; NV];
        let mut cands = Cands::new(true, exact);
        for t in parent {
            match self.classify(t, &cell.iv, &mut cands) {
                Class::Zero => {}
                Class::Linear { c, a, b } => cell.fold_linear(c, a, b),
                Class::Kinked { oblique: ob } => {
                    oblique &= ob;
                    self.kinked_vertices(t, &cands, &mut up, &mut lo, &mut ex);
                    keep.push(t);
                }
            }
        }
        cell.kinked = keep;
        let c0 = cell.c0.value().to_f64();
        let mut zx = [0.0f64; MAXV];
        let (mut umax, mut lmin) = (f64::NEG_INFINITY, f64::INFINITY);
        let mut attained = 0.0f64;
        for v in 0..nv {
            for (i, z) in zx[..m].iter_mut().enumerate() {
                *z = if (v >> i) & 1 == 1 {
                    cell.iv[i].hi.x
                } else {
                    cell.iv[i].lo.x
                };
            }
            let base = c0 + cell.g.iter().zip(&zx[..m]).map(|(g, z)| g * z).sum::<f64>()
                - self.vol(&zx[..m]);
            umax = umax.max(base + up[v]);
            lmin = lmin.min(base + lo[v]);
            attained = attained.max((base + ex[v]).abs());
        }
        // the parent's bound holds on the child too
        cell.upper = umax.max(-lmin).min(cell.upper).max(attained);
        self.finish(cell, exact && oblique, lower, attained)
    }

    /// The end of both evaluations: in the exact mode (`solve`, every
    /// kinked term oblique) a cell with few kinked terms (or a tiny one)
    /// that can still beat the best value (`lower`, the snapshot at the
    /// start of the batch) is solved exactly; otherwise the attained value.
    fn finish(&self, cell: &mut Cell, solve: bool, lower: f64, attained: f64) -> (f64, bool) {
        let tiny = cell.iv.iter().all(|v| v.width() < 1e-12);
        if solve && (cell.kinked.len() <= EXACT_TERMS || tiny) && cell.upper > lower + EXACT_TOL {
            let v = self.solve_cell(cell).max(attained);
            cell.upper = v;
            return (v, true);
        }
        (attained, false)
    }
}
