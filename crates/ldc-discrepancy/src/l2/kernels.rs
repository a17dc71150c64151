//! The `O(n^2 d)` double sum of the L2 family: the pair factors of each
//! kind (docs/MATH.md section 2.2), register-blocked kernels with compensated
//! lanes, and a reduction in a fixed order (thread-count invariant).

use super::*;

/// Rows per work unit of the double sum (fixed: the reduction tree does not
/// depend on the thread count).
pub(super) const ROW_BLOCK: usize = 32;

/// Partners per register block of the double sum (two AVX2 vectors).
pub(super) const LANES: usize = 8;
/// Partner blocks per cache chunk (512 points: the chunk's columns stay in L2).
pub(super) const CHUNK_BLOCKS: usize = 64;
/// Blocks per flush of the plain lane sums into the compensated row sum
/// (every lane then holds at most 8 positive terms: a few ulp).
pub(super) const FLUSH_BLOCKS: usize = 8;

/// One coordinate's factor `q_k(x_i, x_j)` of the double sum (docs/MATH.md
/// section 2.2, scipy's definitions), from precomputed per-point parts: the
/// row point contributes `(r0, r1)`, the partner `(c0, c1)`.
pub(super) trait PairFactor {
    /// Rows that share each block of partner loads (register pressure decides).
    const GROUP: usize;
    /// `(r0, r1, c0, c1)` of a coordinate `x`.
    fn prep(x: f64) -> [f64; 4];
    /// The factor.
    fn f<const FMA: bool>(r0: f64, r1: f64, c0: f64, c1: f64) -> f64;
    /// The factor of coordinate 0, where the points are sorted so that the
    /// partner's coordinate is at least the row's (no absolute value needed).
    fn first<const FMA: bool>(r0: f64, r1: f64, c0: f64, c1: f64) -> f64;
}

/// `a b + c`: one fused multiply-add where that is fast (`FMA`, the
/// `run_fma` path of [`ldc_core::simd::dispatch`]), else a product and a sum
/// (`f64::mul_add` without hardware FMA is a slow library call).
#[inline(always)]
pub(super) fn madd<const FMA: bool>(a: f64, b: f64, c: f64) -> f64 {
    if FMA {
        a.mul_add(b, c)
    } else {
        a * b + c
    }
}

/// L2-star: `1 - max(x_i, x_j) = min(1 - x_i, 1 - x_j)`.
pub(super) struct StarF;
impl PairFactor for StarF {
    const GROUP: usize = 4;
    fn prep(x: f64) -> [f64; 4] {
        [1.0 - x, 0.0, 1.0 - x, 0.0]
    }
    #[inline(always)]
    fn f<const FMA: bool>(r0: f64, _r1: f64, c0: f64, _c1: f64) -> f64 {
        if r0 < c0 {
            r0
        } else {
            c0
        }
    }
    #[inline(always)]
    fn first<const FMA: bool>(_r0: f64, _r1: f64, c0: f64, _c1: f64) -> f64 {
        c0 // 1 - x_j <= 1 - x_i
    }
}

/// Centered: `1 + a_i/2 + a_j/2 - |x_i - x_j|/2`, `a = |x - 1/2|`.
pub(super) struct CenteredF;
impl PairFactor for CenteredF {
    const GROUP: usize = 2;
    fn prep(x: f64) -> [f64; 4] {
        let a = (x - 0.5).abs();
        [0.5 * x, 1.0 + 0.5 * a, 0.5 * x, 0.5 * a]
    }
    #[inline(always)]
    fn f<const FMA: bool>(r0: f64, r1: f64, c0: f64, c1: f64) -> f64 {
        (r1 + c1) - (r0 - c0).abs()
    }
    #[inline(always)]
    fn first<const FMA: bool>(r0: f64, r1: f64, c0: f64, c1: f64) -> f64 {
        (r1 + c1) - (c0 - r0)
    }
}

/// Wrap-around: `3/2 - u (1 - u)`, `u = |x_i - x_j|`.
pub(super) struct WrapF;
impl PairFactor for WrapF {
    const GROUP: usize = 2;
    fn prep(x: f64) -> [f64; 4] {
        [x, 0.0, x, 0.0]
    }
    #[inline(always)]
    fn f<const FMA: bool>(r0: f64, _r1: f64, c0: f64, _c1: f64) -> f64 {
        let t = r0 - c0;
        madd::<FMA>(t, t, 1.5 - t.abs())
    }
    #[inline(always)]
    fn first<const FMA: bool>(r0: f64, _r1: f64, c0: f64, _c1: f64) -> f64 {
        let u = c0 - r0;
        madd::<FMA>(u, u, 1.5 - u)
    }
}

/// Mixture: `15/8 - a_i/4 - a_j/4 - 3u/4 + u^2/2`.
pub(super) struct MixtureF;
impl PairFactor for MixtureF {
    const GROUP: usize = 2;
    fn prep(x: f64) -> [f64; 4] {
        let a = (x - 0.5).abs();
        [x, 15.0 / 8.0 - 0.25 * a, x, -0.25 * a]
    }
    #[inline(always)]
    fn f<const FMA: bool>(r0: f64, r1: f64, c0: f64, c1: f64) -> f64 {
        let u = (r0 - c0).abs();
        madd::<FMA>(u, madd::<FMA>(0.5, u, -0.75), r1 + c1)
    }
    #[inline(always)]
    fn first<const FMA: bool>(r0: f64, r1: f64, c0: f64, c1: f64) -> f64 {
        let u = c0 - r0;
        madd::<FMA>(u, madd::<FMA>(0.5, u, -0.75), r1 + c1)
    }
}

/// Precomputed operands of the double sum: row parts row-major, partner
/// parts in blocks of [`LANES`] points (`[(b d + k) LANES + l]` holds
/// coordinate `k` of point `b LANES + l`; the last block is padded).
pub(super) struct Operands {
    pub(super) n: usize,
    pub(super) d: usize,
    pub(super) r0: Vec<f64>,
    pub(super) r1: Vec<f64>,
    pub(super) c0: Vec<f64>,
    pub(super) c1: Vec<f64>,
}

impl Operands {
    /// `order` lists the points by their coordinate 0 (ascending).
    pub(super) fn new<P: PairFactor>(points: &PointSet, order: &[usize]) -> Self {
        let (n, d) = (points.n(), points.d());
        let nb = n.div_ceil(LANES);
        let mut o = Operands {
            n,
            d,
            r0: Vec::with_capacity(n * d),
            r1: Vec::with_capacity(n * d),
            c0: vec![0.0; nb * d * LANES],
            c1: vec![0.0; nb * d * LANES],
        };
        for (j, p) in order.iter().map(|&i| points.point(i)).enumerate() {
            for (k, &x) in p.iter().enumerate() {
                let [r0, r1, c0, c1] = P::prep(x);
                o.r0.push(r0);
                o.r1.push(r1);
                let at = ((j / LANES) * d + k) * LANES + j % LANES;
                o.c0[at] = c0;
                o.c1[at] = c1;
            }
        }
        o
    }
}

/// `sum_{i,j} q(x_i, x_j)` = diagonal + 2 * upper triangle.
pub(super) fn double_sum(points: &PointSet, kind: L2Kind, parallel: bool) -> Dd {
    match kind {
        L2Kind::L2Star => double_sum_with::<StarF>(points, kind, parallel),
        L2Kind::Centered => double_sum_with::<CenteredF>(points, kind, parallel),
        L2Kind::WrapAround => double_sum_with::<WrapF>(points, kind, parallel),
        L2Kind::Mixture => double_sum_with::<MixtureF>(points, kind, parallel),
    }
}

pub(super) fn double_sum_with<P: PairFactor>(
    points: &PointSet,
    kind: L2Kind,
    parallel: bool,
) -> Dd {
    let n = points.n();
    // Sorted by coordinate 0 (ties by index): the coordinate-0 factor of a
    // pair then needs no absolute value.
    let mut keyed: Vec<u128> = points
        .iter()
        .enumerate()
        .map(|(i, p)| (u128::from(key(p[0])) << 64) | i as u128)
        .collect();
    sort_keys(&mut keyed, parallel);
    let order: Vec<usize> = keyed.iter().map(|&k| (k as u64) as usize).collect();
    let ops = Operands::new::<P>(points, &order);
    // Unit u: top rows [u RB, (u+1) RB) and their mirrors n-1-i, so that
    // every unit has the same work. The units are fixed (independent of the
    // thread count) and reduced in index order.
    let half = n.div_ceil(2);
    let units = half.div_ceil(ROW_BLOCK);
    let unit = |u: usize| -> Dd {
        let top = (u * ROW_BLOCK, ((u + 1) * ROW_BLOCK).min(half));
        // Mirrors of the top rows, ascending, without the self-mirrored middle row.
        let bottom = ((n - top.1).max(top.1), n - top.0);
        let sums = ldc_core::simd::dispatch(Unit::<P> {
            ops: &ops,
            ranges: [top, bottom],
            _p: std::marker::PhantomData,
        });
        let mut s = DdSum::new();
        for (r, (a, b)) in [top, bottom].into_iter().enumerate() {
            for (t, i) in (a..b).enumerate() {
                s.add_dd(sums[r][t].scale(2.0) + diagonal_term(points.point(order[i]), kind));
            }
        }
        s.value()
    };
    let parts: Vec<Dd> = if parallel {
        use rayon::prelude::*;
        (0..units).into_par_iter().map(unit).collect()
    } else {
        (0..units).map(unit).collect()
    };
    let mut total = DdSum::new();
    for p in parts {
        total.add_dd(p);
    }
    total.value()
}

/// The upper-triangle row sums `sum_{j > i} q(x_i, x_j)` of two row ranges.
pub(super) struct Unit<'a, P> {
    pub(super) ops: &'a Operands,
    pub(super) ranges: [(usize, usize); 2],
    pub(super) _p: std::marker::PhantomData<P>,
}

/// Running state of one row: plain lane sums and their compensated total.
#[derive(Clone, Copy, Default)]
pub(super) struct RowState {
    pub(super) lanes: [f64; LANES],
    pub(super) acc: Compensated,
}

impl<P: PairFactor> ldc_core::simd::Kernel for Unit<'_, P> {
    type Output = [Vec<Dd>; 2];
    #[inline(always)]
    fn run(self) -> [Vec<Dd>; 2] {
        self.sums::<false>()
    }
    #[inline(always)]
    fn run_fma(self) -> [Vec<Dd>; 2] {
        self.sums::<true>()
    }
}

impl<P: PairFactor> Unit<'_, P> {
    #[inline(always)]
    pub(super) fn sums<const FMA: bool>(self) -> [Vec<Dd>; 2] {
        let ops = self.ops;
        let nb = ops.n.div_ceil(LANES);
        let mut states: [Vec<RowState>; 2] = self
            .ranges
            .map(|(a, b)| vec![RowState::default(); b.saturating_sub(a)]);
        let first_block = self.ranges[0].0.min(self.ranges[1].0) / LANES;
        // Chunks of partners, so that their operands stay in cache while
        // every row of the unit passes over them.
        let mut cs = first_block;
        while cs < nb {
            let ce = (cs + CHUNK_BLOCKS).min(nb);
            for (r, &(a, b)) in self.ranges.iter().enumerate() {
                let st = &mut states[r];
                let mut i = a;
                if P::GROUP == 4 {
                    while i + 4 <= b {
                        group::<P, 4, FMA>(ops, i, cs, ce, &mut st[i - a..i - a + 4]);
                        i += 4;
                    }
                }
                while i + 2 <= b {
                    group::<P, 2, FMA>(ops, i, cs, ce, &mut st[i - a..i - a + 2]);
                    i += 2;
                }
                while i < b {
                    group::<P, 1, FMA>(ops, i, cs, ce, &mut st[i - a..i - a + 1]);
                    i += 1;
                }
            }
            cs = ce;
        }
        states.map(|s| s.iter().map(|r| r.acc.value()).collect())
    }
}

/// Rows `i..i + G` against partner blocks `[cs, ce)` (only partners `j > row`
/// count; blocks before a row's first partner are skipped or masked).
#[inline(always)]
pub(super) fn group<P: PairFactor, const G: usize, const FMA: bool>(
    ops: &Operands,
    i: usize,
    cs: usize,
    ce: usize,
    st: &mut [RowState],
) {
    let (n, d) = (ops.n, ops.d);
    let nb = n.div_ceil(LANES);
    let b0 = cs.max((i + 1) / LANES);
    if b0 >= ce || st.len() != G {
        return;
    }
    let rows0: [&[f64]; G] = std::array::from_fn(|g| &ops.r0[(i + g) * d..(i + g + 1) * d]);
    let rows1: [&[f64]; G] = std::array::from_fn(|g| &ops.r1[(i + g) * d..(i + g + 1) * d]);
    let mut lanes: [[f64; LANES]; G] = std::array::from_fn(|g| st[g].lanes);
    let mut acc: [Compensated; G] = std::array::from_fn(|g| st[g].acc);
    let w = d * LANES;
    for b in b0..ce {
        let blk0 = &ops.c0[b * w..(b + 1) * w];
        let blk1 = &ops.c1[b * w..(b + 1) * w];
        let (Some(x0), Some(v0)) = (blk0.first_chunk::<LANES>(), blk1.first_chunk::<LANES>())
        else {
            continue;
        };
        // (No closures here: they would not be compiled for the wide
        // instruction set.)
        let mut p = [[0.0f64; LANES]; G];
        for g in 0..G {
            let (a, c) = (rows0[g][0], rows1[g][0]);
            for l in 0..LANES {
                p[g][l] = P::first::<FMA>(a, c, x0[l], v0[l]);
            }
        }
        let rest = blk0.chunks_exact(LANES).zip(blk1.chunks_exact(LANES));
        for (k, (x, v)) in rest.enumerate().skip(1) {
            let (Ok(x), Ok(v)) = (<&[f64; LANES]>::try_from(x), <&[f64; LANES]>::try_from(v))
            else {
                continue;
            };
            for g in 0..G {
                let (a, c) = (rows0[g][k], rows1[g][k]);
                for l in 0..LANES {
                    p[g][l] *= P::f::<FMA>(a, c, x[l], v[l]);
                }
            }
        }
        let j0 = b * LANES;
        for g in 0..G {
            if j0 <= i + g || j0 + LANES > n {
                for (l, t) in p[g].iter_mut().enumerate() {
                    if j0 + l <= i + g || j0 + l >= n {
                        *t = 0.0;
                    }
                }
            }
            for l in 0..LANES {
                lanes[g][l] += p[g][l];
            }
        }
        if (b + 1) % FLUSH_BLOCKS == 0 || b + 1 == nb {
            for g in 0..G {
                acc[g].add(tile_sum(&lanes[g]));
                lanes[g] = [0.0; LANES];
            }
        }
    }
    for g in 0..G {
        st[g] = RowState {
            lanes: lanes[g],
            acc: acc[g],
        };
    }
}

/// Plain sum of at most 64 positive terms in 8 lanes (vectorises; error a
/// few ulp of the sum since every lane adds at most 8 terms).
#[inline(always)]
pub(super) fn tile_sum(t: &[f64]) -> f64 {
    const L: usize = 8;
    let mut s = [0.0f64; L];
    let mut ch = t.chunks_exact(L);
    for c in &mut ch {
        for l in 0..L {
            s[l] += c[l];
        }
    }
    let mut r = 0.0;
    for &x in ch.remainder() {
        r += x;
    }
    ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7])) + r
}

/// Neumaier-style running sum with an error-free two-sum per term.
#[derive(Clone, Copy, Default)]
pub(super) struct Compensated {
    pub(super) s: f64,
    pub(super) c: f64,
}

impl Compensated {
    #[inline(always)]
    pub(super) fn add(&mut self, x: f64) {
        let (s, e) = two_sum(self.s, x);
        self.s = s;
        self.c += e;
    }
    pub(super) fn value(&self) -> Dd {
        Dd::new(self.s, self.c)
    }
}
