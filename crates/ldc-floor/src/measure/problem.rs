//! One discrepancy problem: a path on a map, its cuts, and the cell models.

use super::area::AreaTable;
use super::cuts::{level, star_length, Axis, Ext, Span};
use super::model::{CellModel, Hinge};
use super::path::CellPath;
use crate::error::MeasureError;
use crate::FloorMap;

pub(crate) struct Problem {
    pub path: CellPath,
    pub xs: Axis,
    pub ys: Axis,
    area: AreaTable,
    /// `(1 / L, 1 / |Omega|)` in cell units.
    pub scale: (f64, f64),
}

impl Problem {
    pub fn new(map: &FloorMap, vertices: &[[f64; 2]]) -> Result<Self, MeasureError> {
        let path = CellPath::new(map, vertices)?;
        let (nx, ny) = map.size();
        let xs = Axis::new(&path, 0, nx);
        let ys = Axis::new(&path, 1, ny);
        let scale = (1.0 / path.total, 1.0 / map.free_cells() as f64);
        Ok(Problem {
            path,
            xs,
            ys,
            area: AreaTable::new(map),
            scale,
        })
    }

    /// `Phi(a, b)` of the star box with extended upper corner `(a, b)`,
    /// computed directly (`O(n)`).
    pub fn phi_direct(&self, a: Ext, b: Ext) -> f64 {
        let clamp = |v: f64, ax: &Axis| v.clamp(ax.cuts[0], ax.cuts[ax.cuts.len() - 1]);
        let area = self.area.area(clamp(a.x, &self.xs), clamp(b.x, &self.ys));
        star_length(&self.path, a, b) * self.scale.0 - area * self.scale.1
    }

    /// The local discrepancy `l(B)/L - A(B)/|Omega|` of the box with extended
    /// corners `lo`, `hi`, by inclusion-exclusion of `phi_direct`.
    pub fn box_value(&self, lo: [Ext; 2], hi: [Ext; 2]) -> f64 {
        self.phi_direct(hi[0], hi[1])
            - self.phi_direct(lo[0], hi[1])
            - self.phi_direct(hi[0], lo[1])
            + self.phi_direct(lo[0], lo[1])
    }

    fn cell_model(&self, sx: Span, sy: Span, corners: [f64; 3], hinges: Vec<Hinge>) -> CellModel {
        let mid = |s: Span| 0.5 * (s.lo.x + s.hi.x);
        let area = self.area.piece(mid(sx), mid(sy));
        CellModel::new(sx, sy, corners, hinges, area, self.scale)
    }

    /// The model of cell `(cx, cy)`, built directly (`O(n)`).
    pub fn model(&self, cx: usize, cy: usize) -> CellModel {
        let (sx, sy) = (self.xs.span(cx), self.ys.span(cy));
        let s = |a: Ext, b: Ext| star_length(&self.path, a, b);
        let corners = [s(sx.lo, sy.lo), s(sx.hi, sy.lo), s(sx.lo, sy.hi)];
        let (lo, hi) = ([sx.lo.x, sy.lo.x], [sx.hi.x, sy.hi.x]);
        let hinges = if hi[0] > lo[0] && hi[1] > lo[1] {
            self.path
                .segs
                .iter()
                .filter_map(|g| Hinge::new(g, lo, hi))
                .collect()
        } else {
            Vec::new()
        };
        self.cell_model(sx, sy, corners, hinges)
    }

    /// The models of every cell of row `cy` (two level sweeps and the
    /// segments crossing the row's band: `O(n log n + cells + crossings)`).
    pub fn row(&self, cy: usize) -> Vec<CellModel> {
        let sy = self.ys.span(cy);
        let lev_lo = level(&self.path, &self.xs, sy.lo);
        let lev_hi = if sy.hi == sy.lo {
            lev_lo.clone()
        } else {
            level(&self.path, &self.xs, sy.hi)
        };
        let nxc = self.xs.cells();
        let mut lists: Vec<Vec<usize>> = vec![Vec::new(); nxc];
        if sy.hi.x > sy.lo.x {
            for (k, g) in self.path.segs.iter().enumerate() {
                let (dx, dy) = (g.b[0] - g.a[0], g.b[1] - g.a[1]);
                if dx == 0.0 || dy == 0.0 {
                    continue;
                }
                let (ylo, yhi) = (g.a[1].min(g.b[1]), g.a[1].max(g.b[1]));
                if ylo > sy.lo.x || yhi < sy.hi.x {
                    continue;
                }
                let x_at = |y: f64| g.a[0] + (y - g.a[1]) / dy * dx;
                let (x0, x1) = (x_at(sy.lo.x), x_at(sy.hi.x));
                for cx in self.xs.cells_in(x0.min(x1), x0.max(x1)) {
                    lists[cx].push(k);
                }
            }
        }
        let pick = |lev: &[[f64; 2]], e: Ext, k: usize| lev[k][usize::from(e.plus)];
        (0..nxc)
            .map(|cx| {
                let sx = self.xs.span(cx);
                let corners = [
                    pick(&lev_lo, sx.lo, sx.lo_k),
                    pick(&lev_lo, sx.hi, sx.hi_k),
                    pick(&lev_hi, sx.lo, sx.lo_k),
                ];
                let (lo, hi) = ([sx.lo.x, sy.lo.x], [sx.hi.x, sy.hi.x]);
                let hinges = if hi[0] > lo[0] {
                    lists[cx]
                        .iter()
                        .filter_map(|&k| Hinge::new(&self.path.segs[k], lo, hi))
                        .collect()
                } else {
                    Vec::new()
                };
                self.cell_model(sx, sy, corners, hinges)
            })
            .collect()
    }
}
