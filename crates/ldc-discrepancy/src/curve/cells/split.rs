//! Splitting a cell: at a step in its boundary, at a kink, or in the middle.

use super::*;

impl Model<'_> {
    /// Split a cell: at a step lying in its boundary, else along its widest
    /// interval at the kink coordinate nearest the middle (if it is in the
    /// middle half), else in the middle. `None` if the cell is a point.
    pub(super) fn split(&self, cell: Cell) -> Option<(Cell, Cell)> {
        let mut at: Option<(usize, f64)> = None;
        // the parameter with the largest slack: width times (volume slope 1 +
        // the slopes |len / (L d_k)| of the kinked terms using it), plus jumps
        let mut score: Vec<f64> = cell.iv.iter().map(|v| v.width()).collect();
        for &t in &cell.kinked {
            let (s, corner) = self.split_term(t);
            let (p, _, dir, w) = self.seg(s);
            for k in 0..self.d {
                let i = self.param(k, corner);
                let v = cell.iv[i];
                if dir[k] == 0.0 {
                    if incl(p[k], v.hi) && !incl(p[k], v.lo) {
                        score[i] += w;
                    }
                } else {
                    score[i] += v.width() * (w / dir[k]).abs();
                }
            }
        }
        let (mut j, mut sj) = (0usize, -1.0f64);
        for (i, &sc) in score.iter().enumerate() {
            if sc > sj && cell.iv[i].width() > 0.0 {
                sj = sc;
                j = i;
            }
        }
        let wj = cell.iv[j].width();
        let mid = 0.5 * (cell.iv[j].lo.x + cell.iv[j].hi.x);
        let mut best_c = (f64::INFINITY, mid);
        'terms: for &t in &cell.kinked {
            let (s, corner) = self.split_term(t);
            let (p, q, dir, _) = self.seg(s);
            for k in 0..self.d {
                let i = self.param(k, corner);
                let v = cell.iv[i];
                if dir[k] == 0.0 {
                    if incl(p[k], v.hi) && !incl(p[k], v.lo) {
                        if same(p[k], v.lo.x) || same(p[k], v.hi.x) {
                            at = Some((i, p[k]));
                            break 'terms;
                        }
                        if i == j {
                            best_c = (0.0, p[k]); // a jump: always split there
                        }
                    }
                } else if i == j {
                    for x in [p[k], q[k]] {
                        if v.lo.x < x && x < v.hi.x && (x - mid).abs() < best_c.0 {
                            best_c = ((x - mid).abs(), x);
                        }
                    }
                }
            }
        }
        let (i, x) = match at {
            Some(a) => a,
            None => {
                if wj <= 0.0 {
                    return None;
                }
                let x = if best_c.0 <= 0.25 * wj { best_c.1 } else { mid };
                if !(cell.iv[j].lo.x < x && x < cell.iv[j].hi.x) {
                    return None;
                }
                (j, x)
            }
        };
        let mut b = cell.clone();
        let mut a = cell;
        a.iv[i].hi = Ext { x, plus: false };
        b.iv[i].lo = Ext { x, plus: true };
        Some((a, b))
    }
}
