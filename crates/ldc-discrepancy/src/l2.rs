//! The L2 family of point-set discrepancies: Warnock's L2-star and
//! Hickernell's centered, wrap-around and mixture discrepancies, with the
//! definitions of `scipy.stats.qmc.discrepancy` (docs/MATH.md section 2.2).
//!
//! Every member is `C - (a/n) sum_i p(x_i) + (1/n^2) sum_ij q(x_i, x_j)`,
//! a small number left after the three terms cancel. We therefore
//! * evaluate the constant `C`, the single sum and the diagonal of the
//!   double sum in double-double (`5/3`, `13/12`, ... are not doubles);
//! * sum the `n(n-1)/2` off-diagonal terms once (i-j symmetry), each product
//!   in `f64` (all factors are positive, so there is no cancellation inside
//!   the double sum) with compensated lanes per row and double-double row
//!   totals, reduced in a fixed order: bitwise identical for every thread
//!   count;
//! * for L2-star in `d = 2, 3` use an `O(n log^(d-1) n)` sweep (Fenwick tree
//!   over fixed-point integers, exact) instead of the `O(n^2 d)` double sum;
//! * for the centered, wrap-around and mixture discrepancies in `d = 2` use
//!   an `O(n log n)` sweep over polynomial moments (the pair factors are
//!   polynomials in `|x_i - x_j|` and `|x - 1/2|`), fixed-point moments in a
//!   Fenwick tree and double-double coefficients.

use crate::{DiscrepancyError, PointSet};
use ldc_core::sum::DdSum;
use ldc_core::{two_sum, Dd, Par};

/// Which member of the L2 family.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum L2Kind {
    /// Warnock's L2-star discrepancy (scipy `"L2-star"`; scipy returns the root).
    L2Star,
    /// Hickernell's centered discrepancy (scipy `"CD"`; scipy returns the square).
    Centered,
    /// Wrap-around discrepancy (scipy `"WD"`; scipy returns the square).
    WrapAround,
    /// Mixture discrepancy (scipy `"MD"`; scipy returns the square).
    Mixture,
}

impl L2Kind {
    /// Whether `scipy.stats.qmc.discrepancy` returns the squared value.
    pub fn scipy_squared(self) -> bool {
        !matches!(self, L2Kind::L2Star)
    }

    /// scipy's method name.
    pub fn scipy_name(self) -> &'static str {
        match self {
            L2Kind::L2Star => "L2-star",
            L2Kind::Centered => "CD",
            L2Kind::WrapAround => "WD",
            L2Kind::Mixture => "MD",
        }
    }
}

/// Algorithm choice for [`l2_discrepancy_with`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum L2Method {
    /// The fast sweep where one exists (L2-star in `d = 2, 3`; centered,
    /// wrap-around and mixture in `d = 2`), else the double sum.
    #[default]
    Auto,
    /// Always the `O(n^2 d)` double sum.
    DoubleSum,
}

/// A value of the L2 family. The discrepancy `D` is the square root of the
/// closed form; both forms are available.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct L2Discrepancy {
    /// Which discrepancy.
    pub kind: L2Kind,
    /// `D^2` in double-double (before rounding).
    pub squared_dd: Dd,
}

impl L2Discrepancy {
    /// `D^2`.
    pub fn squared(&self) -> f64 {
        self.squared_dd.to_f64()
    }

    /// `D` (the square root; 0 if rounding made `D^2` slightly negative).
    pub fn root(&self) -> f64 {
        self.squared_dd.sqrt().to_f64()
    }

    /// The value in the form scipy returns (squared for CD, WD, MD; root for L2-star).
    pub fn scipy(&self) -> f64 {
        if self.kind.scipy_squared() {
            self.squared()
        } else {
            self.root()
        }
    }
}

/// The L2 discrepancy `kind` of `points`, with the default algorithm.
///
/// ```
/// use ldc_core::Par;
/// use ldc_discrepancy::{l2_discrepancy, L2Kind, PointSet};
/// // One point at the centre of the square: T^2 = 1/9 - 2^(-1) (3/4)^2 + 1/4.
/// let p = PointSet::new(vec![0.5, 0.5], 2).unwrap();
/// let t = l2_discrepancy(&p, L2Kind::L2Star, Par::Seq).unwrap();
/// assert!((t.squared() - (1.0 / 9.0 - 0.5 * 0.5625 + 0.25)).abs() < 1e-15);
/// ```
pub fn l2_discrepancy(
    points: &PointSet,
    kind: L2Kind,
    par: Par,
) -> Result<L2Discrepancy, DiscrepancyError> {
    l2_discrepancy_with(points, kind, par, L2Method::Auto)
}

/// Largest point count (exclusive) of the exact fixed-point sweeps.
const MAX_SWEEP_POINTS: usize = 1 << 26;

/// [`l2_discrepancy`] with an explicit algorithm.
///
/// Errors with [`DiscrepancyError::InvalidParameter`] when a sweep
/// (`L2Method::Auto` in 2D, and for L2-star in 3D) would get `2^26` points
/// or more.
pub fn l2_discrepancy_with(
    points: &PointSet,
    kind: L2Kind,
    par: Par,
    method: L2Method,
) -> Result<L2Discrepancy, DiscrepancyError> {
    let d = points.d();
    let auto = method == L2Method::Auto;
    let fast = auto && kind == L2Kind::L2Star && (d == 2 || d == 3);
    let sweep = auto && kind != L2Kind::L2Star && d == 2;
    // The sweeps sum fixed-point integers (scale 2^100) in i128: exact up to
    // 2^26 points. (The O(n^2 d) double sum would need days there.)
    if (fast || sweep) && points.n() >= MAX_SWEEP_POINTS {
        return Err(DiscrepancyError::InvalidParameter {
            name: "number of points",
            value: points.n().to_string(),
            valid: "below 2^26 (67108864) for the exact 2D/3D sweeps",
        });
    }
    let squared_dd = par.install(|| {
        let parallel = par.is_parallel();
        if sweep {
            let pairs = match kind {
                L2Kind::Centered => poly_sweep_2d::<CenteredS, 3, 9, 6>(points, kind, parallel),
                L2Kind::Mixture => poly_sweep_2d::<MixtureS, 4, 16, 8>(points, kind, parallel),
                _ => poly_sweep_2d::<WrapS, 3, 9, 6>(points, kind, parallel),
            };
            combine(kind, points, single_sum(points, kind), pairs)
        } else if fast {
            let (single, pairs) = if d == 2 {
                l2star_sweep_2d(points, parallel)
            } else {
                l2star_cdq_3d(points, parallel)
            };
            combine(kind, points, single, pairs)
        } else {
            let single = single_sum(points, kind);
            let pairs = double_sum(points, kind, parallel);
            combine(kind, points, single, pairs)
        }
    })?;
    Ok(L2Discrepancy { kind, squared_dd })
}

fn dd_ratio(a: f64, b: f64) -> Dd {
    Dd::from(a) / Dd::from(b)
}

fn dd_pow(x: Dd, d: usize) -> Dd {
    let mut r = Dd::ONE;
    for _ in 0..d {
        r = r * x;
    }
    r
}

/// `|x - 1/2|` exactly, as a double-double.
fn dist_half(x: f64) -> Dd {
    let (s, e) = two_sum(x, -0.5);
    Dd::new(s, e).abs()
}

/// The closed forms (docs/MATH.md section 2.2, scipy's definitions):
/// `T^2 = C - a/n S1 + S2 / n^2` where `S2` is the full double sum.
fn combine(kind: L2Kind, points: &PointSet, single: Dd, pairs: Dd) -> Dd {
    let d = points.d();
    let n = Dd::from(points.n() as f64);
    let (c, a) = match kind {
        L2Kind::L2Star => (
            dd_pow(dd_ratio(1.0, 3.0), d),
            Dd::from(2.0f64.powi(1 - d as i32)),
        ),
        L2Kind::Centered => (dd_pow(dd_ratio(13.0, 12.0), d), Dd::from(2.0)),
        L2Kind::WrapAround => (-dd_pow(dd_ratio(4.0, 3.0), d), Dd::ZERO),
        L2Kind::Mixture => (dd_pow(dd_ratio(19.0, 12.0), d), Dd::from(2.0)),
    };
    c - a * single / n + pairs / (n * n)
}

/// `sum_i p(x_i)` in double-double, plus nothing else.
fn single_sum(points: &PointSet, kind: L2Kind) -> Dd {
    let five_thirds = dd_ratio(5.0, 3.0);
    let mut s = DdSum::new();
    for p in points.iter() {
        let mut prod = Dd::ONE;
        for &x in p {
            let f = match kind {
                // 1 - x^2
                L2Kind::L2Star => Dd::ONE - Dd::mul_f64(x, x),
                // 1 + a/2 - a^2/2
                L2Kind::Centered => {
                    let a = dist_half(x);
                    Dd::ONE + (a - a * a).scale(0.5)
                }
                L2Kind::WrapAround => Dd::ZERO,
                // 5/3 - a/4 - a^2/4
                L2Kind::Mixture => {
                    let a = dist_half(x);
                    five_thirds - (a + a * a).scale(0.25)
                }
            };
            prod = prod * f;
        }
        s.add_dd(prod);
    }
    s.value()
}

/// Diagonal term `q(x, x)` in double-double.
fn diagonal_term(p: &[f64], kind: L2Kind) -> Dd {
    let mut prod = Dd::ONE;
    for &x in p {
        let f = match kind {
            L2Kind::L2Star => Dd::ONE - Dd::from(x),
            L2Kind::Centered => Dd::ONE + dist_half(x),
            L2Kind::WrapAround => Dd::from(1.5),
            L2Kind::Mixture => Dd::from(15.0 / 8.0) - dist_half(x).scale(0.5),
        };
        prod = prod * f;
    }
    prod
}

/// Rows per work unit of the double sum (fixed: the reduction tree does not
/// depend on the thread count).
const ROW_BLOCK: usize = 32;

/// Partners per register block of the double sum (two AVX2 vectors).
const LANES: usize = 8;
/// Partner blocks per cache chunk (512 points: the chunk's columns stay in L2).
const CHUNK_BLOCKS: usize = 64;
/// Blocks per flush of the plain lane sums into the compensated row sum
/// (every lane then holds at most 8 positive terms: a few ulp).
const FLUSH_BLOCKS: usize = 8;

/// One coordinate's factor `q_k(x_i, x_j)` of the double sum (docs/MATH.md
/// section 2.2, scipy's definitions), from precomputed per-point parts: the
/// row point contributes `(r0, r1)`, the partner `(c0, c1)`.
trait PairFactor {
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
fn madd<const FMA: bool>(a: f64, b: f64, c: f64) -> f64 {
    if FMA {
        a.mul_add(b, c)
    } else {
        a * b + c
    }
}

/// L2-star: `1 - max(x_i, x_j) = min(1 - x_i, 1 - x_j)`.
struct StarF;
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
struct CenteredF;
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
struct WrapF;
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
struct MixtureF;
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
struct Operands {
    n: usize,
    d: usize,
    r0: Vec<f64>,
    r1: Vec<f64>,
    c0: Vec<f64>,
    c1: Vec<f64>,
}

impl Operands {
    /// `order` lists the points by their coordinate 0 (ascending).
    fn new<P: PairFactor>(points: &PointSet, order: &[usize]) -> Self {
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
fn double_sum(points: &PointSet, kind: L2Kind, parallel: bool) -> Dd {
    match kind {
        L2Kind::L2Star => double_sum_with::<StarF>(points, kind, parallel),
        L2Kind::Centered => double_sum_with::<CenteredF>(points, kind, parallel),
        L2Kind::WrapAround => double_sum_with::<WrapF>(points, kind, parallel),
        L2Kind::Mixture => double_sum_with::<MixtureF>(points, kind, parallel),
    }
}

fn double_sum_with<P: PairFactor>(points: &PointSet, kind: L2Kind, parallel: bool) -> Dd {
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
struct Unit<'a, P> {
    ops: &'a Operands,
    ranges: [(usize, usize); 2],
    _p: std::marker::PhantomData<P>,
}

/// Running state of one row: plain lane sums and their compensated total.
#[derive(Clone, Copy, Default)]
struct RowState {
    lanes: [f64; LANES],
    acc: Compensated,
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
    fn sums<const FMA: bool>(self) -> [Vec<Dd>; 2] {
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
fn group<P: PairFactor, const G: usize, const FMA: bool>(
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
fn tile_sum(t: &[f64]) -> f64 {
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
struct Compensated {
    s: f64,
    c: f64,
}

impl Compensated {
    #[inline(always)]
    fn add(&mut self, x: f64) {
        let (s, e) = two_sum(self.s, x);
        self.s = s;
        self.c += e;
    }
    fn value(&self) -> Dd {
        Dd::new(self.s, self.c)
    }
}

/// Fixed-point scale for the exact sweeps: `2^100`.
const FIX_BITS: i32 = 100;

/// `x * 2^100` truncated toward zero (exact for `|x| >= 2^-47`, error below
/// `2^-100` otherwise), for `|x| <= 1`, by integer operations on the bits
/// (a float-to-`i128` cast is a slow library call).
fn to_fix(x: f64) -> i128 {
    let b = x.to_bits();
    let e = ((b >> 52) & 0x7ff) as i32;
    if e == 0 {
        return 0; // zero or subnormal (below 2^-1022)
    }
    let m = ((b & ((1u64 << 52) - 1)) | (1u64 << 52)) as i128;
    // |x| = m 2^(e - 1075), so |x| 2^100 = m 2^(e - 975).
    let s = e - (1075 - FIX_BITS);
    let q = if s >= 0 {
        m << s
    } else if s > -64 {
        m >> -s
    } else {
        0
    };
    if b >> 63 == 0 {
        q
    } else {
        -q
    }
}

/// A fixed-point integer (scale `2^100`, `|q| < 2^126`) as a double-double
/// (about 106 bits), from three exact pieces converted by hardware
/// instructions (an `i128`-to-float cast is a slow library call).
fn from_fix(q: i128) -> Dd {
    const P32: f64 = 4294967296.0;
    let h = (q >> 64) as i64;
    let l = q as u64;
    let hf = h as f64;
    // `h - hf` exactly: `|h| < 2^62`, so `hf as i64` does not saturate, and
    // the rounding error is at most 2^9.
    let hr = h.wrapping_sub(hf as i64);
    // Exact: below 2^43.
    let mid = hr as f64 * P32 + ((l >> 32) as i64) as f64;
    let low = ((l & 0xffff_ffff) as i64) as f64;
    // Scaling by 2^-100 is exact, so it is folded into the pieces.
    const S64: f64 = 1.0 / (1u128 << (FIX_BITS - 64)) as f64;
    const S32: f64 = 1.0 / (1u128 << (FIX_BITS - 32)) as f64;
    const S0: f64 = S32 / P32;
    Dd::new(hf * S64, mid * S32).add_f64(low * S0)
}

/// Integer Fenwick tree over ranks, `K` values per node.
struct Fenwick<const K: usize> {
    t: Vec<[i128; K]>,
}

#[allow(clippy::needless_range_loop)]
impl<const K: usize> Fenwick<K> {
    fn new(n: usize) -> Self {
        Fenwick {
            t: vec![[0; K]; n + 1],
        }
    }
    fn add(&mut self, rank: usize, v: &[i128; K], sign: i128) {
        let mut i = rank + 1;
        while i < self.t.len() {
            for k in 0..K {
                self.t[i][k] += sign * v[k];
            }
            i += i & i.wrapping_neg();
        }
    }
    /// Back to all zeros.
    fn clear(&mut self) {
        self.t.fill([0; K]);
    }
    /// Sum over ranks `0..=rank`.
    fn prefix(&self, rank: usize) -> [i128; K] {
        let mut s = [0; K];
        let mut i = rank + 1;
        while i > 0 {
            for k in 0..K {
                s[k] += self.t[i][k];
            }
            i -= i & i.wrapping_neg();
        }
        s
    }
}

/// Order key of a coordinate in `[0, 1]`: the bits of a non-negative double
/// order like its value (`-0` is mapped to `+0`).
fn key(x: f64) -> u64 {
    (x + 0.0).to_bits()
}

/// Sorts `v` (in parallel if asked; unstable is fine: the keys are distinct
/// or identical).
fn sort_keys(v: &mut [u128], parallel: bool) {
    if parallel {
        use rayon::prelude::*;
        v.par_sort_unstable();
    } else {
        v.sort_unstable();
    }
}

/// For the values `v`: each one's slot in sorted order (distinct slots,
/// ties in index order) and the last slot of its tie group. (Slots are
/// `u32`: fine below 2^32 points, i.e. 64 GiB of 2D coordinates.)
fn slots(v: &[f64], parallel: bool) -> (Vec<u32>, Vec<u32>) {
    let mut kv: Vec<u128> = v
        .iter()
        .enumerate()
        .map(|(i, &x)| (u128::from(key(x)) << 64) | i as u128)
        .collect();
    sort_keys(&mut kv, parallel);
    let n = v.len();
    let (mut slot, mut last) = (vec![0u32; n], vec![0u32; n]);
    let mut a = 0;
    while a < n {
        let k = kv[a] >> 64;
        let mut b = a + 1;
        while b < n && kv[b] >> 64 == k {
            b += 1;
        }
        for (t, &e) in kv.iter().enumerate().take(b).skip(a) {
            let i = (e as u64) as usize;
            slot[i] = t as u32;
            last[i] = (b - 1) as u32;
        }
        a = b;
    }
    (slot, last)
}

/// Ranks of `v` among its sorted distinct values, and their number.
fn ranks(v: &[f64], parallel: bool) -> (Vec<usize>, usize) {
    let (slot, last) = slots(v, parallel);
    // Walk the slots in order: a new rank starts after every group end.
    let n = v.len();
    let mut at_slot = vec![0usize; n];
    for (i, &s) in slot.iter().enumerate() {
        at_slot[s as usize] = i;
    }
    let mut dense = vec![0usize; n];
    let mut r = 0;
    for (s, &i) in at_slot.iter().enumerate() {
        dense[i] = r;
        if last[i] as usize == s {
            r += 1;
        }
    }
    (dense, r)
}

/// Indices sorted lexicographically by the coordinates (a total order, so
/// the result does not depend on the input order).
fn lex_order(points: &PointSet, parallel: bool) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..points.n()).collect();
    let cmp = |&a: &usize, &b: &usize| {
        let (p, q) = (points.point(a), points.point(b));
        p.iter()
            .zip(q)
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    };
    if parallel {
        use rayon::prelude::*;
        idx.par_sort_by(cmp);
    } else {
        idx.sort_by(cmp);
    }
    idx
}

/// L2-star in 2D: single sum and full double sum `sum_ij (1 - max x)(1 - max y)`
/// by a sweep in `x` with a Fenwick tree over `y` slots (`O(n log n)`).
///
/// For `j` before `i` in `x` order, `1 - max(x_i, x_j) = 1 - x_i` and
/// `sum_j (1 - max(y_i, y_j)) = (1 - y_i) #{y_j <= y_i} + sum_{y_j > y_i} (1 - y_j)`;
/// the counts and the sums of `y_j` are exact fixed-point integers, and so is
/// the whole inner sum (plus the diagonal term's `1 - y_i`).
fn l2star_sweep_2d(points: &PointSet, parallel: bool) -> (Dd, Dd) {
    // Lexicographic (x, y) order: the keys carry both coordinates.
    let mut xy: Vec<u128> = points
        .iter()
        .map(|p| (u128::from(key(p[0])) << 64) | u128::from(key(p[1])))
        .collect();
    sort_keys(&mut xy, parallel);
    let ys: Vec<f64> = xy.iter().map(|&k| f64::from_bits(k as u64)).collect();
    let (slot, last) = slots(&ys, parallel);
    let fy: Vec<i128> = ys.iter().map(|&y| to_fix(y)).collect();
    let vals: Vec<[i128; 2]> = fy.iter().map(|&f| [1, f]).collect();
    let acc = dominance_sums(&slot, &last, &vals, SLOT_BLOCK);
    let one = 1i128 << FIX_BITS;
    let (mut tot_c, mut tot_y) = (0i128, 0i128);
    let mut pairs = DdSum::new();
    for (pos, &k) in xy.iter().enumerate() {
        let x = f64::from_bits((k >> 64) as u64);
        let [c_le, y_le] = acc[pos];
        let (c_gt, y_gt) = (tot_c - c_le, tot_y - y_le);
        // 2 sum_{j before i} (1 - max(y_i, y_j)) + (1 - y_i), times 2^100.
        let inner = 2 * ((one - fy[pos]) * c_le + c_gt * one - y_gt) + (one - fy[pos]);
        pairs.add_dd((Dd::ONE - Dd::from(x)) * from_fix(inner));
        tot_c += 1;
        tot_y += fy[pos];
    }
    (single_sum(points, L2Kind::L2Star), pairs.value())
}

/// Slots per cache block of [`dominance_sums`] (its Fenwick tree, 256 KiB, stays in L2).
const SLOT_BLOCK: usize = 8192;

/// For every position `i`: the sum of `vals[j]` over the earlier positions
/// `j < i` with `slot[j] <= last[i]` (exact integers).
///
/// The same as one Fenwick sweep over all slots, but cache-blocked: a coarse
/// tree over blocks of [`SLOT_BLOCK`] slots handles whole blocks, and each
/// block's partial prefix is a second sweep over just the positions that
/// touch it (events bucketed by a stable counting sort).
fn dominance_sums<const K: usize>(
    slot: &[u32],
    last: &[u32],
    vals: &[[i128; K]],
    block: usize,
) -> Vec<[i128; K]> {
    let n = slot.len();
    let blocks = n.div_ceil(block).max(1);
    let blk = |s: u32| s as usize / block;
    // Whole blocks below the query's block, in position order.
    let mut acc = vec![[0i128; K]; n];
    let mut coarse = Fenwick::<K>::new(blocks);
    for i in 0..n {
        let b = blk(last[i]);
        if b > 0 {
            acc[i] = coarse.prefix(b - 1);
        }
        coarse.add(blk(slot[i]), &vals[i], 1);
    }
    // Bucket queries (by the block of `last`) and insertions (by the block
    // of `slot`); a stable counting sort keeps positions ascending.
    let bucket = |key: &dyn Fn(usize) -> usize| -> (Vec<usize>, Vec<u32>) {
        let mut start = vec![0usize; blocks + 1];
        for i in 0..n {
            start[key(i) + 1] += 1;
        }
        for b in 0..blocks {
            start[b + 1] += start[b];
        }
        let mut fill = start.clone();
        let mut out = vec![0u32; n];
        for i in 0..n {
            let b = key(i);
            out[fill[b]] = i as u32;
            fill[b] += 1;
        }
        (start, out)
    };
    let (qs, qv) = bucket(&|i| blk(last[i]));
    let (is, iv) = bucket(&|i| blk(slot[i]));
    let mut fine = Fenwick::<K>::new(block.min(n));
    for b in 0..blocks {
        let base = b * block;
        let (queries, inserts) = (&qv[qs[b]..qs[b + 1]], &iv[is[b]..is[b + 1]]);
        let mut t = 0;
        for &q in queries {
            // Insert everything strictly before the query's position.
            while t < inserts.len() && inserts[t] < q {
                let j = inserts[t] as usize;
                fine.add(slot[j] as usize - base, &vals[j], 1);
                t += 1;
            }
            let q = q as usize;
            let p = fine.prefix(last[q] as usize - base);
            for (a, v) in acc[q].iter_mut().zip(p) {
                *a += v;
            }
        }
        fine.clear();
    }
    acc
}

/// One coordinate's pair factor of the centered, wrap-around or mixture
/// discrepancy (docs/MATH.md section 2.2, scipy's definitions) as a polynomial in
/// a basis `e_p` of the partner's coordinate `x'`:
/// `q(x, x') = sum_p A_p(x, s) e_p(x')` wherever `|x - x'| = s (x - x')`,
/// `s = +1` or `-1`. (At `x = x'` both signs give the same polynomial value.)
trait SweepFactor<const M: usize> {
    /// The basis `e_p(x)`, each in `[0, 1]` and exact in double-double.
    fn basis(x: f64) -> [Dd; M];
    /// The coefficients `A_p(x, s)`.
    fn coeffs(x: f64, s: f64) -> [Dd; M];
    /// `c` of the only sign-dependent term, `-c s (x - x')`.
    const SLOPE: f64;
}

/// Wrap-around: `3/2 - s (x - x') + (x - x')^2` in the basis `1, x', x'^2`.
struct WrapS;
impl SweepFactor<3> for WrapS {
    const SLOPE: f64 = 1.0;
    fn basis(x: f64) -> [Dd; 3] {
        [Dd::ONE, Dd::from(x), Dd::mul_f64(x, x)]
    }
    fn coeffs(x: f64, s: f64) -> [Dd; 3] {
        [
            Dd::from(1.5) - Dd::from(s * x) + Dd::mul_f64(x, x),
            Dd::from(s) - Dd::from(2.0 * x),
            Dd::ONE,
        ]
    }
}

/// Centered: `1 + a/2 + a'/2 - s (x - x')/2` in the basis `1, a', x'`
/// (`a = |x - 1/2|`).
struct CenteredS;
impl SweepFactor<3> for CenteredS {
    const SLOPE: f64 = 0.5;
    fn basis(x: f64) -> [Dd; 3] {
        [Dd::ONE, dist_half(x), Dd::from(x)]
    }
    fn coeffs(x: f64, s: f64) -> [Dd; 3] {
        [
            Dd::ONE + dist_half(x).scale(0.5) - Dd::from(0.5 * s * x),
            Dd::from(0.5),
            Dd::from(0.5 * s),
        ]
    }
}

/// Mixture: `15/8 - a/4 - a'/4 - 3 s (x - x')/4 + (x - x')^2/2` in the
/// basis `1, a', x', x'^2`.
struct MixtureS;
impl SweepFactor<4> for MixtureS {
    const SLOPE: f64 = 0.75;
    fn basis(x: f64) -> [Dd; 4] {
        [Dd::ONE, dist_half(x), Dd::from(x), Dd::mul_f64(x, x)]
    }
    fn coeffs(x: f64, s: f64) -> [Dd; 4] {
        [
            Dd::from(15.0 / 8.0) - dist_half(x).scale(0.25) - Dd::mul_f64(0.75 * s, x)
                + Dd::mul_f64(x, x).scale(0.5),
            Dd::from(-0.25),
            Dd::from(0.75 * s) - Dd::from(x),
            Dd::from(0.5),
        ]
    }
}

/// A double-double in `[-1, 1]` as a fixed-point integer (scale `2^100`;
/// error below `2^-99`).
fn dd_fix(v: Dd) -> i128 {
    to_fix(v.hi) + to_fix(v.lo)
}

/// The full double sum `sum_ij q(x_i, x_j)` of the centered, wrap-around or
/// mixture discrepancy in 2D by a sweep in `x` with a Fenwick tree over `y`
/// slots (`O(n M log n)`; `K = M^2`, `L = 2 M`).
///
/// For `j` before `i` in `x` order `|x_i - x_j| = x_i - x_j`; the `y` factor
/// with `s = -1` is right for `y_j >= y_i`, and for `y_j <= y_i` (ties
/// either way) the `s = +1` factor is that minus `2 c (y_i - y_j)`. So
///
/// ```text
/// sum_{j before i} q = sum_pq A_p(x_i, +1) B_q(y_i, -1) T_pq
///                      - 2 c sum_p A_p(x_i, +1) (y_i P_p - Q_p)
/// ```
///
/// with `T_pq = sum e_p(x_j) e_q(y_j)` over all `j` before `i` (a running
/// total) and `P_p = sum e_p(x_j)`, `Q_p = sum e_p(x_j) y_j` over those with
/// `y_j <= y_i` (from the tree). The moments are fixed-point integers (exact
/// sums of values rounded to `2^-100`), the coefficients double-double; the
/// cancellation between the expanded terms costs a few bits of the ~100.
fn poly_sweep_2d<F: SweepFactor<M>, const M: usize, const K: usize, const L: usize>(
    points: &PointSet,
    kind: L2Kind,
    parallel: bool,
) -> Dd {
    debug_assert!(K == M * M && L == 2 * M);
    let mut xy: Vec<u128> = points
        .iter()
        .map(|p| (u128::from(key(p[0])) << 64) | u128::from(key(p[1])))
        .collect();
    sort_keys(&mut xy, parallel);
    let xs: Vec<f64> = xy
        .iter()
        .map(|&k| f64::from_bits((k >> 64) as u64))
        .collect();
    let ys: Vec<f64> = xy.iter().map(|&k| f64::from_bits(k as u64)).collect();
    let (slot, last) = slots(&ys, parallel);
    let bases: Vec<[Dd; M]> = xs.iter().map(|&x| F::basis(x)).collect();
    let tree_vals: Vec<[i128; L]> = bases
        .iter()
        .zip(&ys)
        .map(|(bx, &y)| {
            let mut v = [0i128; L];
            for (p, &e) in bx.iter().enumerate() {
                v[p] = dd_fix(e);
                v[M + p] = dd_fix(e * Dd::from(y));
            }
            v
        })
        .collect();
    // Same tree footprint as the L2-star sweep's.
    let acc = dominance_sums(&slot, &last, &tree_vals, (SLOT_BLOCK * 2 / L).max(64));
    let mut tot = [0i128; K];
    let mut pairs = DdSum::new();
    for (pos, (&x, &y)) in xs.iter().zip(&ys).enumerate() {
        let a = F::coeffs(x, 1.0);
        let b = F::coeffs(y, -1.0);
        let mut inner = Dd::ZERO;
        for (p, &ap) in a.iter().enumerate() {
            let mut u = Dd::ZERO;
            for (q, &bq) in b.iter().enumerate() {
                u += bq * from_fix(tot[p * M + q]);
            }
            let (pp, qp) = (from_fix(acc[pos][p]), from_fix(acc[pos][M + p]));
            u -= (pp * Dd::from(y) - qp).scale(2.0 * F::SLOPE);
            inner += ap * u;
        }
        pairs.add_dd(inner.scale(2.0) + diagonal_term(&[x, y], kind));
        let by = F::basis(y);
        for (p, &ex) in bases[pos].iter().enumerate() {
            for (q, &ey) in by.iter().enumerate() {
                tot[p * M + q] += dd_fix(ex * ey);
            }
        }
    }
    pairs.value()
}

/// Per-point accumulators of the 3D divide and conquer (fixed point, scale 2^100):
/// `[#Q1, sum_Q2 (1 - z_j), sum_Q3 (1 - y_j), sum_Q4 (1 - y_j)(1 - z_j)]`.
type Acc3 = [i128; 4];

/// State of the 3D divide and conquer: positions in `x` order, their `y`
/// slots (`sy`, distinct) and tie-group ends (`ly`), `z` ranks, the values
/// `[1, y, z, y z]` in fixed point, the accumulators, two Fenwick trees over
/// `z` ranks, and the positions of each finished range sorted by `y`.
struct Cdq3 {
    sy: Vec<u32>,
    ly: Vec<u32>,
    sz: Vec<u32>,
    lz: Vec<u32>,
    rz: Vec<usize>,
    vals: Vec<Acc3>,
    acc: Vec<Acc3>,
    fw: StampedFenwick,
    sorted: Vec<u32>,
    zsorted: Vec<u32>,
    zle: Vec<Acc3>,
    tmp: Vec<u32>,
}

/// A Fenwick tree over `[i128; 4]` that is emptied in `O(1)` by a new stamp
/// (stale nodes read as zero).
struct StampedFenwick {
    t: Vec<Acc3>,
    stamp: Vec<u32>,
    cur: u32,
}

impl StampedFenwick {
    fn new(n: usize) -> Self {
        StampedFenwick {
            t: vec![[0; 4]; n + 1],
            stamp: vec![0; n + 1],
            cur: 0,
        }
    }
    fn clear(&mut self) {
        self.cur += 1;
    }
    #[allow(clippy::needless_range_loop)]
    fn add(&mut self, rank: usize, v: &Acc3) {
        let mut i = rank + 1;
        while i < self.t.len() {
            if self.stamp[i] != self.cur {
                self.stamp[i] = self.cur;
                self.t[i] = [0; 4];
            }
            for k in 0..4 {
                self.t[i][k] += v[k];
            }
            i += i & i.wrapping_neg();
        }
    }
    #[allow(clippy::needless_range_loop)]
    fn prefix(&self, rank: usize) -> Acc3 {
        let mut s = [0; 4];
        let mut i = rank + 1;
        while i > 0 {
            if self.stamp[i] == self.cur {
                for k in 0..4 {
                    s[k] += self.t[i][k];
                }
            }
            i -= i & i.wrapping_neg();
        }
        s
    }
}

impl Cdq3 {
    /// Adds the cross pairs of `[lo, hi)` to the accumulators (recursively:
    /// depth `log2 n`) and leaves `sorted[lo..hi]` ordered by `y` (merge sort;
    /// the integer sums do not depend on the processing order).
    fn rec(&mut self, lo: usize, hi: usize) {
        if hi - lo < 2 {
            if hi > lo {
                self.sorted[lo] = lo as u32;
                self.zsorted[lo] = lo as u32;
            }
            return;
        }
        let mid = (lo + hi) / 2;
        self.rec(lo, mid);
        self.rec(mid, hi);
        self.cross(lo, mid, hi);
        merge_by(&mut self.sorted, &mut self.tmp, &self.sy, lo, mid, hi);
        merge_by(&mut self.zsorted, &mut self.tmp, &self.sz, lo, mid, hi);
    }

    /// Pairs `j` in `[lo, mid)`, `i` in `[mid, hi)` (`j` before `i` in `x`).
    #[allow(clippy::needless_range_loop)]
    fn cross(&mut self, lo: usize, mid: usize, hi: usize) {
        let one = 1i128 << FIX_BITS;
        // z <= z_i over the whole left half: merge by z.
        let mut all = [0i128; 4];
        let mut li = lo;
        for t in mid..hi {
            let i = self.zsorted[t] as usize;
            while li < mid && self.sz[self.zsorted[li] as usize] <= self.lz[i] {
                let j = self.zsorted[li] as usize;
                for k in 0..4 {
                    all[k] += self.vals[j][k];
                }
                li += 1;
            }
            self.zle[i] = all;
        }
        for t in li..mid {
            let j = self.zsorted[t] as usize;
            for k in 0..4 {
                all[k] += self.vals[j][k];
            }
        }
        self.fw.clear();
        let mut ins = [0i128; 4];
        let mut li = lo;
        for t in mid..hi {
            let i = self.sorted[t] as usize;
            while li < mid && self.sy[self.sorted[li] as usize] <= self.ly[i] {
                let j = self.sorted[li] as usize;
                self.fw.add(self.rz[j], &self.vals[j]);
                for k in 0..4 {
                    ins[k] += self.vals[j][k];
                }
                li += 1;
            }
            let q1 = self.fw.prefix(self.rz[i]); // y<=, z<=
            let zle = self.zle[i]; // any y, z<=
            let mut q2 = [0i128; 4]; // y<=, z>
            let mut q3 = [0i128; 4]; // y>, z<=
            let mut q4 = [0i128; 4]; // y>, z>
            for k in 0..4 {
                q2[k] = ins[k] - q1[k];
                q3[k] = zle[k] - q1[k];
                q4[k] = all[k] - ins[k] - zle[k] + q1[k];
            }
            let a = &mut self.acc[i];
            a[0] += q1[0];
            a[1] += q2[0] * one - q2[2];
            a[2] += q3[0] * one - q3[1];
            a[3] += q4[0] * one - q4[1] - q4[2] + q4[3];
        }
    }
}

/// Merges the sorted runs `idx[lo..mid]` and `idx[mid..hi]` by `key`.
fn merge_by(idx: &mut [u32], tmp: &mut [u32], key: &[u32], lo: usize, mid: usize, hi: usize) {
    let (mut a, mut b) = (lo, mid);
    for t in tmp.iter_mut().take(hi).skip(lo) {
        if b >= hi || (a < mid && key[idx[a] as usize] < key[idx[b] as usize]) {
            *t = idx[a];
            a += 1;
        } else {
            *t = idx[b];
            b += 1;
        }
    }
    idx[lo..hi].copy_from_slice(&tmp[lo..hi]);
}

/// L2-star in 3D by divide and conquer over the `x` order (CDQ) with a
/// sweep in `y` and a Fenwick tree over `z` ranks: `O(n log^2 n)`.
///
/// For `j` before `i` in `x` order the pair term is `(1 - x_i)` times
/// `(1 - max(y_i, y_j)) (1 - max(z_i, z_j))`, split into the four quadrants
/// of `(y_j <= y_i, z_j <= z_i)`; every quadrant sum is an exact integer.
fn l2star_cdq_3d(points: &PointSet, parallel: bool) -> (Dd, Dd) {
    let order = lex_order(points, parallel);
    let n = order.len();
    let ys: Vec<f64> = order.iter().map(|&i| points.point(i)[1]).collect();
    let zs: Vec<f64> = order.iter().map(|&i| points.point(i)[2]).collect();
    let (rz, m) = ranks(&zs, parallel);
    let fy: Vec<i128> = ys.iter().map(|&y| to_fix(y)).collect();
    let fz: Vec<i128> = zs.iter().map(|&z| to_fix(z)).collect();
    let fyz: Vec<i128> = ys
        .iter()
        .zip(&zs)
        .map(|(&y, &z)| {
            let p = Dd::mul_f64(y, z);
            to_fix(p.hi) + to_fix(p.lo)
        })
        .collect();
    let (sy, ly) = slots(&ys, parallel);
    let (sz, lz) = slots(&zs, parallel);
    let mut cdq = Cdq3 {
        sy,
        ly,
        sz,
        lz,
        rz,
        vals: (0..n).map(|j| [1i128, fy[j], fz[j], fyz[j]]).collect(),
        acc: vec![[0; 4]; n],
        fw: StampedFenwick::new(m),
        sorted: vec![0; n],
        zsorted: vec![0; n],
        zle: vec![[0; 4]; n],
        tmp: vec![0; n],
    };
    cdq.rec(0, n);
    let acc = cdq.acc;
    let mut pairs = DdSum::new();
    for (pos, &i) in order.iter().enumerate() {
        let p = points.point(i);
        let a = &acc[pos];
        let uy = Dd::ONE - Dd::from(p[1]);
        let uz = Dd::ONE - Dd::from(p[2]);
        let inner = (uy * uz).scale(a[0] as f64)
            + uy * from_fix(a[1])
            + uz * from_fix(a[2])
            + from_fix(a[3]);
        pairs.add_dd(((Dd::ONE - Dd::from(p[0])) * inner).scale(2.0));
        pairs.add_dd(diagonal_term(p, L2Kind::L2Star));
    }
    (single_sum(points, L2Kind::L2Star), pairs.value())
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn lcg_points(n: usize, d: usize, seed: u64) -> PointSet {
        let mut s = seed;
        let data = (0..n * d)
            .map(|_| {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (s >> 11) as f64 / (1u64 << 53) as f64
            })
            .collect();
        PointSet::new(data, d).unwrap()
    }

    /// Naive formula in plain f64, a second independent implementation.
    fn naive(p: &PointSet, kind: L2Kind) -> f64 {
        let (n, d) = (p.n() as f64, p.d() as i32);
        let mut s1 = 0.0;
        let mut s2 = 0.0;
        for x in p.iter() {
            s1 += x
                .iter()
                .map(|&x| {
                    let a = (x - 0.5).abs();
                    match kind {
                        L2Kind::L2Star => 1.0 - x * x,
                        L2Kind::Centered => 1.0 + 0.5 * a - 0.5 * a * a,
                        L2Kind::WrapAround => 0.0,
                        L2Kind::Mixture => 5.0 / 3.0 - 0.25 * a - 0.25 * a * a,
                    }
                })
                .product::<f64>();
            for y in p.iter() {
                s2 += x
                    .iter()
                    .zip(y)
                    .map(|(&x, &y)| {
                        let (a, b, t) = ((x - 0.5).abs(), (y - 0.5).abs(), (x - y).abs());
                        match kind {
                            L2Kind::L2Star => 1.0 - x.max(y),
                            L2Kind::Centered => 1.0 + 0.5 * a + 0.5 * b - 0.5 * t,
                            L2Kind::WrapAround => 1.5 - t * (1.0 - t),
                            L2Kind::Mixture => {
                                15.0 / 8.0 - 0.25 * a - 0.25 * b - 0.75 * t + 0.5 * t * t
                            }
                        }
                    })
                    .product::<f64>();
            }
        }
        match kind {
            L2Kind::L2Star => 3f64.powi(-d) - 2f64.powi(1 - d) / n * s1 + s2 / (n * n),
            L2Kind::Centered => (13.0f64 / 12.0).powi(d) - 2.0 / n * s1 + s2 / (n * n),
            L2Kind::WrapAround => -(4.0f64 / 3.0).powi(d) + s2 / (n * n),
            L2Kind::Mixture => (19.0f64 / 12.0).powi(d) - 2.0 / n * s1 + s2 / (n * n),
        }
    }

    const KINDS: [L2Kind; 4] = [
        L2Kind::L2Star,
        L2Kind::Centered,
        L2Kind::WrapAround,
        L2Kind::Mixture,
    ];

    #[test]
    fn agrees_with_naive() {
        for d in 1..5 {
            let p = lcg_points(37, d, d as u64);
            for kind in KINDS {
                let v = l2_discrepancy(&p, kind, Par::Seq).unwrap().squared();
                // naive f64 loses ~1e-13 relative at this size
                assert_relative_eq!(v, naive(&p, kind), max_relative = 1e-10);
            }
        }
    }

    #[test]
    fn fast_sweeps_match_double_sum() {
        for d in [2, 3] {
            let mut p = lcg_points(300, d, 7).into_data();
            // ties in every coordinate
            p[3 * d] = p[0];
            p[5 * d + 1] = p[1];
            let first = p[0..d].to_vec();
            p[8 * d..9 * d].copy_from_slice(&first);
            p[9 * d + d - 1] = 1.0;
            p[10 * d] = 0.0;
            let p = PointSet::new(p, d).unwrap();
            let f = l2_discrepancy_with(&p, L2Kind::L2Star, Par::Seq, L2Method::Auto).unwrap();
            let s = l2_discrepancy_with(&p, L2Kind::L2Star, Par::Seq, L2Method::DoubleSum).unwrap();
            assert_relative_eq!(f.squared(), s.squared(), max_relative = 1e-13);
        }
    }

    #[test]
    fn sweep_2d_over_several_slot_blocks_matches_double_sum() {
        let mut p = lcg_points(SLOT_BLOCK + 900, 2, 5).into_data();
        for i in 0..400 {
            p[2 * i + 1] = (i % 5) as f64 / 4.0; // tie groups of y
        }
        let p = PointSet::new(p, 2).unwrap();
        let f = l2_discrepancy_with(&p, L2Kind::L2Star, Par::Seq, L2Method::Auto).unwrap();
        let s = l2_discrepancy_with(&p, L2Kind::L2Star, Par::Seq, L2Method::DoubleSum).unwrap();
        assert_relative_eq!(f.squared(), s.squared(), max_relative = 1e-12);
    }

    /// A 2D set with tie groups in `x` and in `y`, duplicate points and
    /// coordinates 0, 1/2 and 1.
    fn tied_2d(n: usize, seed: u64) -> PointSet {
        let mut p = lcg_points(n, 2, seed).into_data();
        for i in 0..n / 5 {
            p[2 * (3 * i % n) + 1] = (i % 9) as f64 / 8.0; // y on a grid
        }
        for i in 0..n / 7 {
            p[2 * (5 * i % n)] = (i % 5) as f64 / 4.0; // x on a grid
        }
        for i in 0..n / 11 {
            let (a, b) = (7 * i % n, (7 * i + 1) % n);
            let src = [p[2 * a], p[2 * a + 1]];
            p[2 * b..2 * b + 2].copy_from_slice(&src); // duplicates
        }
        p[0] = 0.0;
        p[1] = 1.0;
        p[2] = 1.0;
        p[3] = 0.5;
        PointSet::new(p, 2).unwrap()
    }

    #[test]
    fn poly_sweeps_match_double_sum() {
        // 3000 points: several blocks of the moment trees (2730 and 2048 slots).
        for (n, seed) in [(1, 1), (2, 2), (13, 3), (300, 4), (3000, 5)] {
            let p = if n < 5 {
                lcg_points(n, 2, seed)
            } else {
                tied_2d(n, seed)
            };
            for kind in [L2Kind::Centered, L2Kind::WrapAround, L2Kind::Mixture] {
                let fast = match kind {
                    L2Kind::Centered => poly_sweep_2d::<CenteredS, 3, 9, 6>(&p, kind, false),
                    L2Kind::Mixture => poly_sweep_2d::<MixtureS, 4, 16, 8>(&p, kind, false),
                    _ => poly_sweep_2d::<WrapS, 3, 9, 6>(&p, kind, false),
                };
                let slow = double_sum(&p, kind, false);
                let rel = ((fast - slow) / slow).abs().to_f64();
                assert!(rel < 1e-15, "{kind:?} n {n}: double sum rel {rel:e}");
                let f = l2_discrepancy_with(&p, kind, Par::Seq, L2Method::Auto).unwrap();
                let s = l2_discrepancy_with(&p, kind, Par::Seq, L2Method::DoubleSum).unwrap();
                assert_relative_eq!(f.squared(), s.squared(), max_relative = 1e-12);
            }
        }
    }

    #[test]
    fn poly_sweep_factors_expand_the_pair_factors() {
        // sum_p A_p(x, s) e_p(x') against the closed forms, both signs.
        fn check<F: SweepFactor<M>, const M: usize>(q: impl Fn(f64, f64) -> f64) {
            for (x, y) in [(0.3, 0.1), (0.9, 0.2), (0.5, 0.5), (0.0, 1.0), (0.7, 0.7)] {
                for (a, b) in [(x, y), (y, x)] {
                    let s = if a >= b { 1.0 } else { -1.0 };
                    let v: Dd = F::coeffs(a, s)
                        .iter()
                        .zip(F::basis(b))
                        .fold(Dd::ZERO, |acc, (&c, e)| acc + c * e);
                    assert_relative_eq!(v.to_f64(), q(a, b), max_relative = 1e-15);
                    // The sign enters only through -c s (a - b).
                    let w: Dd = F::coeffs(a, 1.0)
                        .iter()
                        .zip(F::coeffs(a, -1.0))
                        .zip(F::basis(b))
                        .fold(Dd::ZERO, |acc, ((&c, d), e)| acc + (c - d) * e);
                    let want = -2.0 * F::SLOPE * (a - b);
                    assert!((w.to_f64() - want).abs() < 1e-15, "{a} {b}");
                }
            }
        }
        let h = |x: f64| (x - 0.5).abs();
        check::<WrapS, 3>(|x, y| 1.5 - (x - y).abs() + (x - y) * (x - y));
        check::<CenteredS, 3>(|x, y| 1.0 + 0.5 * h(x) + 0.5 * h(y) - 0.5 * (x - y).abs());
        check::<MixtureS, 4>(|x, y| {
            let t = (x - y).abs();
            15.0 / 8.0 - 0.25 * h(x) - 0.25 * h(y) - 0.75 * t + 0.5 * t * t
        });
    }

    fn both_paths<P: PairFactor>(p: &PointSet) {
        let order: Vec<usize> = (0..p.n()).collect();
        let mut sorted = order.clone();
        sorted.sort_by(|&a, &b| p.point(a)[0].total_cmp(&p.point(b)[0]));
        let ops = Operands::new::<P>(p, &sorted);
        let n = p.n();
        let unit = || Unit::<P> {
            ops: &ops,
            ranges: [(0, n / 2), (n / 2, n)],
            _p: std::marker::PhantomData,
        };
        let (a, b) = (unit().sums::<false>(), unit().sums::<true>());
        for r in 0..2 {
            for (x, y) in a[r].iter().zip(&b[r]) {
                assert_relative_eq!(x.to_f64(), y.to_f64(), max_relative = 1e-13);
            }
        }
    }

    #[test]
    fn fused_and_plain_kernels_agree() {
        let p = lcg_points(150, 3, 9);
        both_paths::<StarF>(&p);
        both_paths::<CenteredF>(&p);
        both_paths::<WrapF>(&p);
        both_paths::<MixtureF>(&p);
    }

    #[test]
    fn blocked_dominance_sums_match_brute_force() {
        // Many ties (values on a grid of 7), so tie groups cross block ends.
        let ys: Vec<f64> = (0..200u64)
            .map(|i| ((i * 2654435761) % 7) as f64 / 7.0)
            .collect();
        let (slot, last) = slots(&ys, false);
        let fy: Vec<i128> = ys.iter().map(|&y| to_fix(y)).collect();
        for block in [1, 3, 4, 64, 1000] {
            let vals: Vec<[i128; 2]> = fy.iter().map(|&f| [1, f]).collect();
            let acc = dominance_sums(&slot, &last, &vals, block);
            for i in 0..ys.len() {
                let (mut c, mut s) = (0i128, 0i128);
                for j in 0..i {
                    if ys[j] <= ys[i] {
                        c += 1;
                        s += fy[j];
                    }
                }
                assert_eq!(acc[i], [c, s], "block {block}, position {i}");
            }
        }
    }

    #[test]
    fn from_fix_matches_the_i128_cast() {
        let mut s = 12345u64;
        for k in 0..2000 {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            // magnitudes from 2^0 to 2^125, both signs
            let q =
                ((u128::from(s) << 64 | u128::from(s.rotate_left(17))) >> (k % 125 + 3)) as i128;
            for q in [q, -q] {
                let hi = q as f64;
                let lo = (q - hi as i128) as f64;
                let want = Dd::new(hi, lo).scale(2f64.powi(-FIX_BITS));
                let got = from_fix(q);
                let err = (got - want).abs().to_f64();
                assert!(
                    err <= want.abs().to_f64() * 1e-31,
                    "{q}: {got:?} vs {want:?}"
                );
            }
        }
        assert_eq!(from_fix(0), Dd::ZERO);
        assert_eq!(from_fix(1i128 << 100), Dd::ONE);
        assert_eq!(from_fix(-(3i128 << 99)), Dd::from(-1.5));
    }

    #[test]
    fn fixed_point_matches_float_scaling() {
        for x in [
            0.0, -0.0, 1.0, 0.5, 0.1, 1e-10, 1e-20, 3e-31, 1e-300, 0.999999, -1.0, -0.3, -1e-17,
            -3e-31,
        ] {
            assert_eq!(to_fix(x), (x * 2f64.powi(FIX_BITS)) as i128, "{x}");
        }
    }

    #[test]
    fn thread_count_invariant() {
        for p in [lcg_points(3000, 3, 11), tied_2d(3000, 12)] {
            for kind in KINDS {
                for method in [L2Method::Auto, L2Method::DoubleSum] {
                    let a = l2_discrepancy_with(&p, kind, Par::Seq, method).unwrap();
                    let b = l2_discrepancy_with(&p, kind, Par::threads_n(2), method).unwrap();
                    let c = l2_discrepancy_with(&p, kind, Par::threads_n(3), method).unwrap();
                    assert_eq!(a.squared_dd, b.squared_dd);
                    assert_eq!(a.squared_dd, c.squared_dd);
                }
            }
        }
    }
}
