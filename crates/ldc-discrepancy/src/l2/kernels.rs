//! The `O(n^2 d)` double sum of the L2 family: the pair factors of each
//! kind (docs/MATH.md section 2.2), register-blocked kernels with compensated
//! lanes, and a reduction in a fixed order (thread-count invariant).

use super::*;
use ldc_core::two_sum;

/// Rows per work unit of the double sum (fixed: the reduction tree does not
/// depend on the thread count).
pub(crate) const ROW_BLOCK: usize = 32;

/// Partners per register block of the double sum (two AVX2 vectors).
pub(crate) const LANES: usize = 8;
/// Partner blocks per cache chunk (512 points: the chunk's columns stay in L2).
pub(crate) const CHUNK_BLOCKS: usize = 64;
/// Blocks per flush of the plain lane sums into the compensated row sum
/// (every lane then holds at most 8 positive terms: a few ulp).
pub(crate) const FLUSH_BLOCKS: usize = 8;

/// One coordinate's factor `alpha + beta eta(x_i, x_j)` of the double sum
/// (docs/qmc.md table 1; `alpha`, `beta` of [`Spec`]), from precomputed
/// per-point parts `(a0, a1)` of the row point and `(b0, b1)` of the partner
/// and the coordinate's constants `(w0, w1)`.
///
/// `f` is symmetric bit for bit (`f(a, b) == f(b, a)`: every operation on
/// the two points is commutative or an absolute difference), and `first`
/// gives the same bits as `f` where `b0 >= a0`: a pair's term is the same
/// double whichever of its points is the row and whichever block (of the
/// exact partials) holds it.
pub(crate) trait PairFactor {
    /// Rows that share each block of partner loads (register pressure decides).
    const GROUP: usize;
    /// `(a0, a1)` of a coordinate `x` with the factor's `alpha` (`one`) and `beta`.
    fn prep(x: f64, one: f64, beta: f64) -> [f64; 2];
    /// `(w0, w1)` of a coordinate.
    fn coef(one: f64, beta: f64) -> [f64; 2];
    /// The factor.
    fn f<const FMA: bool>(w: [f64; 2], a0: f64, a1: f64, b0: f64, b1: f64) -> f64;
    /// The factor of coordinate 0, where the points are sorted so that the
    /// partner's `b0` is at least the row's `a0` (no absolute value needed).
    fn first<const FMA: bool>(w: [f64; 2], a0: f64, a1: f64, b0: f64, b1: f64) -> f64;
}

/// `a b + c`: one fused multiply-add where that is fast (`FMA`, the
/// `run_fma` path of [`ldc_core::simd::dispatch`]), else a product and a sum
/// (`f64::mul_add` without hardware FMA is a slow library call).
#[inline(always)]
pub(crate) fn madd<const FMA: bool>(a: f64, b: f64, c: f64) -> f64 {
    if FMA {
        a.mul_add(b, c)
    } else {
        a * b + c
    }
}

/// L2-star: `alpha + beta (1 - max(x_i, x_j)) = min(a_i, a_j)`, `a = alpha + beta (1 - x)`.
pub(crate) struct StarF;
impl PairFactor for StarF {
    const GROUP: usize = 4;
    fn prep(x: f64, one: f64, beta: f64) -> [f64; 2] {
        [one + beta * (1.0 - x), 0.0]
    }
    fn coef(_: f64, _: f64) -> [f64; 2] {
        [0.0; 2]
    }
    #[inline(always)]
    fn f<const FMA: bool>(_: [f64; 2], a0: f64, _a1: f64, b0: f64, _b1: f64) -> f64 {
        if a0 < b0 {
            a0
        } else {
            b0
        }
    }
    #[inline(always)]
    fn first<const FMA: bool>(_: [f64; 2], _a0: f64, _a1: f64, b0: f64, _b1: f64) -> f64 {
        // the partner's x is at least the row's, so its a is at most the
        // row's (a decreases with x): min(a0, b0) is b0, as `f` returns it
        b0
    }
}

/// Centered: `alpha + beta (z_i + z_j - |x_i - x_j|) / 2`, `z = |x - 1/2|`:
/// `a0 = beta x / 2`, `a1 = (alpha + beta z) / 2`.
pub(crate) struct CenteredF;
impl PairFactor for CenteredF {
    const GROUP: usize = 2;
    fn prep(x: f64, one: f64, beta: f64) -> [f64; 2] {
        let z = (x - 0.5).abs();
        [beta * (0.5 * x), 0.5 * (one + beta * z)]
    }
    fn coef(_: f64, _: f64) -> [f64; 2] {
        [0.0; 2]
    }
    #[inline(always)]
    fn f<const FMA: bool>(_: [f64; 2], a0: f64, a1: f64, b0: f64, b1: f64) -> f64 {
        (a1 + b1) - (a0 - b0).abs()
    }
    #[inline(always)]
    fn first<const FMA: bool>(_: [f64; 2], a0: f64, a1: f64, b0: f64, b1: f64) -> f64 {
        (a1 + b1) - (b0 - a0)
    }
}

/// Wrap-around: `alpha + beta (1/2 - u + u^2)`, `u = |x_i - x_j|`.
pub(crate) struct WrapF;
impl PairFactor for WrapF {
    const GROUP: usize = 2;
    fn prep(x: f64, _: f64, _: f64) -> [f64; 2] {
        [x, 0.0]
    }
    fn coef(one: f64, beta: f64) -> [f64; 2] {
        [beta, one]
    }
    #[inline(always)]
    fn f<const FMA: bool>(w: [f64; 2], a0: f64, _a1: f64, b0: f64, _b1: f64) -> f64 {
        let t = a0 - b0;
        madd::<FMA>(w[0], madd::<FMA>(t, t, 0.5 - t.abs()), w[1])
    }
    #[inline(always)]
    fn first<const FMA: bool>(w: [f64; 2], a0: f64, _a1: f64, b0: f64, _b1: f64) -> f64 {
        let u = b0 - a0;
        madd::<FMA>(w[0], madd::<FMA>(u, u, 0.5 - u), w[1])
    }
}

/// Mixture: `alpha + beta (7/8 - z_i/4 - z_j/4 - 3u/4 + u^2/2)`:
/// `a1 = alpha/2 + beta (7/16 - z/4)`.
pub(crate) struct MixtureF;
impl PairFactor for MixtureF {
    const GROUP: usize = 2;
    fn prep(x: f64, one: f64, beta: f64) -> [f64; 2] {
        let z = (x - 0.5).abs();
        [x, madd::<false>(beta, 7.0 / 16.0 - 0.25 * z, 0.5 * one)]
    }
    fn coef(_: f64, beta: f64) -> [f64; 2] {
        [beta, 0.0]
    }
    #[inline(always)]
    fn f<const FMA: bool>(w: [f64; 2], a0: f64, a1: f64, b0: f64, b1: f64) -> f64 {
        let u = (a0 - b0).abs();
        madd::<FMA>(w[0] * u, madd::<FMA>(0.5, u, -0.75), a1 + b1)
    }
    #[inline(always)]
    fn first<const FMA: bool>(w: [f64; 2], a0: f64, a1: f64, b0: f64, b1: f64) -> f64 {
        let u = b0 - a0;
        madd::<FMA>(w[0] * u, madd::<FMA>(0.5, u, -0.75), a1 + b1)
    }
}

/// Unanchored (Morokoff-Caflisch): `alpha + beta min(x_i, x_j) (1 - max(x_i, x_j))`.
pub(crate) struct UnanchoredF;
impl PairFactor for UnanchoredF {
    const GROUP: usize = 2;
    fn prep(x: f64, _: f64, _: f64) -> [f64; 2] {
        [x, 0.0]
    }
    fn coef(one: f64, beta: f64) -> [f64; 2] {
        [beta, one]
    }
    #[inline(always)]
    fn f<const FMA: bool>(w: [f64; 2], a0: f64, _a1: f64, b0: f64, _b1: f64) -> f64 {
        let (lo, hi) = if a0 < b0 { (a0, b0) } else { (b0, a0) };
        madd::<FMA>(w[0], lo * (1.0 - hi), w[1])
    }
    #[inline(always)]
    fn first<const FMA: bool>(w: [f64; 2], a0: f64, _a1: f64, b0: f64, _b1: f64) -> f64 {
        madd::<FMA>(w[0], a0 * (1.0 - b0), w[1])
    }
}

/// Symmetric: `alpha + beta (1 - 2 u)`.
pub(crate) struct SymmetricF;
impl PairFactor for SymmetricF {
    const GROUP: usize = 2;
    fn prep(x: f64, _: f64, _: f64) -> [f64; 2] {
        [x, 0.0]
    }
    fn coef(one: f64, beta: f64) -> [f64; 2] {
        [beta, one]
    }
    #[inline(always)]
    fn f<const FMA: bool>(w: [f64; 2], a0: f64, _a1: f64, b0: f64, _b1: f64) -> f64 {
        let u = (a0 - b0).abs();
        madd::<FMA>(w[0], madd::<FMA>(-2.0, u, 1.0), w[1])
    }
    #[inline(always)]
    fn first<const FMA: bool>(w: [f64; 2], a0: f64, _a1: f64, b0: f64, _b1: f64) -> f64 {
        let u = b0 - a0;
        madd::<FMA>(w[0], madd::<FMA>(-2.0, u, 1.0), w[1])
    }
}

/// `B_A(u)` for `u` in `[0, 1]` through `v = u (1 - u)` (symmetric in
/// `u <-> 1 - u`, as `B_A({x - y})` is for even `A`):
/// `B_2 = 1/6 - v`, `B_4 = v^2 - 1/30`, `B_6 = 1/42 - v^2 (v + 1/2)`.
#[inline(always)]
pub(crate) fn bernoulli<const A: u8, const FMA: bool>(u: f64) -> f64 {
    let v = madd::<FMA>(-u, u, u);
    match A {
        4 => madd::<FMA>(v, v, -1.0 / 30.0),
        6 => madd::<FMA>(-(v * v), v + 0.5, 1.0 / 42.0),
        _ => 1.0 / 6.0 - v,
    }
}

/// Periodic `P_A`: `alpha + beta s_A B_A(u)` (`s_A` = [`periodic_scale`]).
pub(crate) struct PeriodicF<const A: u8>;
impl<const A: u8> PairFactor for PeriodicF<A> {
    const GROUP: usize = 2;
    fn prep(x: f64, _: f64, _: f64) -> [f64; 2] {
        [x, 0.0]
    }
    fn coef(one: f64, beta: f64) -> [f64; 2] {
        [beta * periodic_scale(A).to_f64(), one]
    }
    #[inline(always)]
    fn f<const FMA: bool>(w: [f64; 2], a0: f64, _a1: f64, b0: f64, _b1: f64) -> f64 {
        madd::<FMA>(w[0], bernoulli::<A, FMA>((a0 - b0).abs()), w[1])
    }
    #[inline(always)]
    fn first<const FMA: bool>(w: [f64; 2], a0: f64, _a1: f64, b0: f64, _b1: f64) -> f64 {
        madd::<FMA>(w[0], bernoulli::<A, FMA>(b0 - a0), w[1])
    }
}

/// Call `$f::<P>($args)` with the [`PairFactor`] `P` of `$kind`.
macro_rules! by_kind {
    ($kind:expr, $f:ident ( $($arg:expr),* )) => {
        match $kind {
            L2Kind::L2Star => $f::<StarF>($($arg),*),
            L2Kind::Centered => $f::<CenteredF>($($arg),*),
            L2Kind::WrapAround => $f::<WrapF>($($arg),*),
            L2Kind::Mixture => $f::<MixtureF>($($arg),*),
            L2Kind::Unanchored => $f::<UnanchoredF>($($arg),*),
            L2Kind::Symmetric => $f::<SymmetricF>($($arg),*),
            L2Kind::Periodic(4) => $f::<PeriodicF<4>>($($arg),*),
            L2Kind::Periodic(6) => $f::<PeriodicF<6>>($($arg),*),
            L2Kind::Periodic(_) => $f::<PeriodicF<2>>($($arg),*),
        }
    };
}
pub(crate) use by_kind;

/// Precomputed operands of the double sum: row parts row-major, partner
/// parts in blocks of [`LANES`] points (`[(b d + k) LANES + l]` holds
/// coordinate `k` of point `b LANES + l`; the last block is padded), and the
/// constants of every coordinate.
pub(crate) struct Operands {
    pub(crate) n: usize,
    pub(crate) d: usize,
    pub(crate) r0: Vec<f64>,
    pub(crate) r1: Vec<f64>,
    pub(crate) c0: Vec<f64>,
    pub(crate) c1: Vec<f64>,
    pub(crate) coef: Vec<[f64; 2]>,
}

impl Operands {
    /// `order` lists the points by their coordinate 0 (ascending).
    pub(crate) fn new<P: PairFactor>(points: &PointSet, order: &[usize], spec: &Spec) -> Self {
        let (n, d) = (points.n(), points.d());
        let nb = n.div_ceil(LANES);
        let mut o = Operands {
            n,
            d,
            r0: Vec::with_capacity(n * d),
            r1: Vec::with_capacity(n * d),
            c0: vec![0.0; nb * d * LANES],
            c1: vec![0.0; nb * d * LANES],
            coef: spec.beta.iter().map(|&b| P::coef(spec.one, b)).collect(),
        };
        for (j, p) in order.iter().map(|&i| points.point(i)).enumerate() {
            for (k, &x) in p.iter().enumerate() {
                let [a0, a1] = P::prep(x, spec.one, spec.beta[k]);
                o.r0.push(a0);
                o.r1.push(a1);
                let at = ((j / LANES) * d + k) * LANES + j % LANES;
                o.c0[at] = a0;
                o.c1[at] = a1;
            }
        }
        o
    }
}

/// `sum_{i,j} q(x_i, x_j)` = diagonal + 2 * upper triangle (product forms).
pub(crate) fn double_sum(points: &PointSet, spec: &Spec, parallel: bool) -> Dd {
    by_kind!(spec.kind, double_sum_with(points, spec, parallel))
}

pub(crate) fn double_sum_with<P: PairFactor>(points: &PointSet, spec: &Spec, parallel: bool) -> Dd {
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
    let ops = Operands::new::<P>(points, &order, spec);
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
                s.add_dd(sums[r][t].scale(2.0) + spec.diag(points.point(order[i])));
            }
        }
        s.value()
    };
    let parts: Vec<Dd> = ldc_core::par::map_range(parallel, units, unit);
    let mut total = DdSum::new();
    for p in parts {
        total.add_dd(p);
    }
    total.value()
}

/// The upper-triangle row sums `sum_{j > i} q(x_i, x_j)` of two row ranges.
pub(crate) struct Unit<'a, P> {
    pub(crate) ops: &'a Operands,
    pub(crate) ranges: [(usize, usize); 2],
    pub(crate) _p: std::marker::PhantomData<P>,
}

/// Running state of one row: plain lane sums and their compensated total.
#[derive(Clone, Copy, Default)]
pub(crate) struct RowState {
    pub(crate) lanes: [f64; LANES],
    pub(crate) acc: Compensated,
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
    pub(crate) fn sums<const FMA: bool>(self) -> [Vec<Dd>; 2] {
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
pub(crate) fn group<P: PairFactor, const G: usize, const FMA: bool>(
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
    let width = d * LANES;
    for b in b0..ce {
        let blk0 = &ops.c0[b * width..(b + 1) * width];
        let blk1 = &ops.c1[b * width..(b + 1) * width];
        let (Some(x0), Some(v0)) = (blk0.first_chunk::<LANES>(), blk1.first_chunk::<LANES>())
        else {
            continue;
        };
        // (No closures here: they would not be compiled for the wide
        // instruction set.)
        let mut p = [[0.0f64; LANES]; G];
        let w = ops.coef[0];
        for g in 0..G {
            let (a, c) = (rows0[g][0], rows1[g][0]);
            for l in 0..LANES {
                p[g][l] = P::first::<FMA>(w, a, c, x0[l], v0[l]);
            }
        }
        let rest = blk0.chunks_exact(LANES).zip(blk1.chunks_exact(LANES));
        for (k, (x, v)) in rest.enumerate().skip(1) {
            let (Ok(x), Ok(v)) = (<&[f64; LANES]>::try_from(x), <&[f64; LANES]>::try_from(v))
            else {
                continue;
            };
            let w = ops.coef[k];
            for g in 0..G {
                let (a, c) = (rows0[g][k], rows1[g][k]);
                for l in 0..LANES {
                    p[g][l] *= P::f::<FMA>(w, a, c, x[l], v[l]);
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
pub(crate) fn tile_sum(t: &[f64]) -> f64 {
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
pub(crate) struct Compensated {
    pub(crate) s: f64,
    pub(crate) c: f64,
}

impl Compensated {
    #[inline(always)]
    pub(crate) fn add(&mut self, x: f64) {
        let (s, e) = two_sum(self.s, x);
        self.s = s;
        self.c += e;
    }
    pub(crate) fn value(&self) -> Dd {
        Dd::new(self.s, self.c)
    }
}
