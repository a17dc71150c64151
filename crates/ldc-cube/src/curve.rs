//! The straight-line flow in the unit cube with a boundary rule per axis
//! (paper section 3, classes A, B, C and Theorem 3; docs/MATH.md section 1).

use crate::{CubeError, Direction};
use ldc_core::{
    floor_fast, floor_small, round_down_half, split_bits, two_prod, two_sum, Boundary, Dd, Par,
    ParError,
};
use nalgebra::SVector;

/// The paper's curve classes (Fig. 1, Theorems 1-3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Class {
    /// Every axis wraps.
    A,
    /// Axis 2 reflects (top and bottom), the other axes wrap.
    B,
    /// Every axis reflects: the curve is continuous.
    C,
}

impl Class {
    /// The boundary rule of each axis.
    pub fn rules<const D: usize>(self) -> Result<[Boundary; D], CubeError> {
        Ok(match self {
            Class::A => [Boundary::Wrap; D],
            Class::C => [Boundary::Reflect; D],
            Class::B => {
                if D < 2 {
                    return Err(CubeError::ClassB { d: D });
                }
                let mut r = [Boundary::Wrap; D];
                r[1] = Boundary::Reflect;
                r
            }
        })
    }
}

/// Fold an unfolded coordinate given as a large part `p` (any size) plus a
/// small part `r` (|r| of order 1) into `[0, 1]` by the boundary rule,
/// without losing the digits of `r` to the magnitude of `p`.
#[inline(always)]
fn fold(p: f64, r: f64, rule: Boundary) -> f64 {
    match rule {
        Boundary::Wrap => {
            let m = p - floor_fast(p); // exact
            let f = m + r;
            let v = f - floor_small(f);
            if v >= 1.0 {
                0.0
            } else {
                v
            }
        }
        Boundary::Reflect => {
            let m = p - 2.0 * floor_fast(0.5 * p); // exact, in [0, 2)
            let f = m + r;
            let f = f - 2.0 * floor_small(0.5 * f);
            1.0 - (1.0 - f).abs()
        }
    }
}

/// A low-discrepancy curve in `[0,1]^D`: the line `y(t) = x0 + t a` folded
/// into the cube by one [`Boundary`] rule per axis, in arc-length (natural)
/// parametrisation `s = |a| t`.
///
/// Positions are computed in closed form from `s` (never by accumulating
/// steps), with the unit direction held in double-double so that the error
/// stays at a few ulps of the coordinates even at `s = 1e9` (docs/MATH.md
/// section 1.4, exact positions).
///
/// ```
/// use ldc_cube::{CubeCurve, Direction};
/// let c = CubeCurve::<3>::class_a(Direction::golden()).unwrap();
/// let x = c.position(2.5);
/// assert!(x.iter().all(|v| (0.0..1.0).contains(v)));
/// ```
#[derive(Clone, Debug)]
pub struct CubeCurve<const D: usize> {
    dir: Direction<D>,
    rules: [Boundary; D],
    start: SVector<f64, D>,
    /// Unit direction `a / |a|`, double-double per axis.
    u: [Dd; D],
}

impl<const D: usize> CubeCurve<D> {
    /// A curve with the given direction and one boundary rule per axis,
    /// starting at the origin.
    pub fn new(dir: Direction<D>, rules: [Boundary; D]) -> Result<Self, CubeError> {
        if D == 0 {
            return Err(CubeError::Dimension {
                d: 0,
                max: usize::MAX,
            });
        }
        let a = dir.vector();
        let mut n2 = Dd::ZERO;
        for &ai in a.iter() {
            n2 += Dd::mul_f64(ai, ai);
        }
        let norm = n2.sqrt();
        let u = std::array::from_fn(|i| Dd::from(a[i]) / norm);
        Ok(CubeCurve {
            dir,
            rules,
            start: SVector::zeros(),
            u,
        })
    }

    /// A curve of one of the paper's classes.
    pub fn with_class(dir: Direction<D>, class: Class) -> Result<Self, CubeError> {
        Self::new(dir, class.rules::<D>()?)
    }

    /// Class A: every axis wraps.
    pub fn class_a(dir: Direction<D>) -> Result<Self, CubeError> {
        Self::with_class(dir, Class::A)
    }

    /// Class B: axis 2 reflects, the others wrap (needs `D >= 2`).
    pub fn class_b(dir: Direction<D>) -> Result<Self, CubeError> {
        Self::with_class(dir, Class::B)
    }

    /// Class C: every axis reflects (a continuous billiard path).
    pub fn class_c(dir: Direction<D>) -> Result<Self, CubeError> {
        Self::with_class(dir, Class::C)
    }

    /// Set the start point (default: the origin); it must lie in `[0,1]^D`.
    pub fn with_start(mut self, start: SVector<f64, D>) -> Result<Self, CubeError> {
        for (axis, &v) in start.iter().enumerate() {
            if !v.is_finite() {
                return Err(CubeError::NonFinite {
                    what: "start point",
                    axis,
                    value: v,
                });
            }
            if !(0.0..=1.0).contains(&v) {
                return Err(CubeError::StartOutside { axis, value: v });
            }
        }
        self.start = start;
        Ok(self)
    }

    /// The direction.
    pub fn direction(&self) -> &Direction<D> {
        &self.dir
    }

    /// The boundary rules.
    pub fn rules(&self) -> &[Boundary; D] {
        &self.rules
    }

    /// The start point.
    pub fn start(&self) -> &SVector<f64, D> {
        &self.start
    }

    /// The unit direction (velocity of the unfolded line), rounded to `f64`.
    pub fn unit_direction(&self) -> SVector<f64, D> {
        SVector::from_fn(|i, _| self.u[i].to_f64())
    }

    /// Position at arc length `s` (`|s| <=` [`MAX_ARC_LENGTH`], where the
    /// error bound below holds; negative runs backwards).
    ///
    /// Closed form: `x_i = fold_i(x0_i + s u_i)` with `s u_i` formed exactly
    /// (`two_prod`) and its integer part removed before the small parts are
    /// added. Error: a few ulps of 1 plus `|s| * 2^-104`.
    #[inline]
    pub fn position(&self, s: f64) -> SVector<f64, D> {
        SVector::from_fn(|i, _| self.axis_position(i, s))
    }

    #[inline(always)]
    fn axis_position(&self, i: usize, s: f64) -> f64 {
        self.axis_position_rule(i, s, self.rules[i])
    }

    /// [`CubeCurve::axis_position`] with the rule of the axis given (a
    /// constant in loops specialised for one rule).
    #[inline(always)]
    fn axis_position_rule(&self, i: usize, s: f64, rule: Boundary) -> f64 {
        let (p, e) = two_prod(s, self.u[i].hi);
        let r = e + s * self.u[i].lo + self.start[i];
        fold(p, r, rule)
    }

    /// Unfolded coordinate `y_i(s) = x0_i + s u_i` as a double-double.
    fn unfolded(&self, i: usize, s: f64) -> Dd {
        let (p, e) = two_prod(s, self.u[i].hi);
        Dd::new(p, e + s * self.u[i].lo) + Dd::from(self.start[i])
    }

    /// Unit tangent of the folded curve at `s` (reflecting axes flip sign on
    /// every bounce; at a wall the outgoing tangent is returned).
    pub fn tangent(&self, s: f64) -> SVector<f64, D> {
        SVector::from_fn(|i, _| {
            let u = self.u[i].to_f64();
            match self.rules[i] {
                Boundary::Wrap => u,
                Boundary::Reflect => {
                    let y = self.unfolded(i, s);
                    // Cell index: even cells move with u, odd cells against it.
                    let k = y.floor();
                    let k = if y == k && u < 0.0 { k - Dd::ONE } else { k };
                    let odd = (k.hi - 2.0 * (0.5 * k.hi).floor()) + k.lo != 0.0;
                    if odd {
                        -u
                    } else {
                        u
                    }
                }
            }
        })
    }

    /// Write the samples `x_n = C(n ds)` for `n = first, first + 1, ...` into
    /// `out` (the paper's derived sequence, section 3).
    ///
    /// Samples are computed in blocks of [`SAMPLE_BLOCK`] indices aligned to
    /// multiples of the block length: the phase at each block start is
    /// computed exactly in double-double, then `x0 + n ds u` inside the block
    /// is `phase + j ds u` with `j ds u_hi` exact (the step is split so that
    /// its leading part times `j < 2^10` has no rounding). The result for an
    /// index is therefore the same whatever `first` or the buffer length, and
    /// the error is a few ulps of the coordinate (it does not grow with `n`).
    ///
    /// Errors when `ds` is not finite and positive or the last index is
    /// beyond `2^50` steps (use [`CubeCurve::position`] there).
    pub fn fill_samples(
        &self,
        ds: f64,
        first: u64,
        out: &mut [SVector<f64, D>],
    ) -> Result<(), CubeError> {
        let stepper = SampleStepper::new(self, ds, first, out.len())?;
        stepper.fill(first, out);
        Ok(())
    }

    /// As [`CubeCurve::fill_samples`], split over threads (`Par`). The
    /// output is bitwise identical for every thread count.
    pub fn fill_samples_par(
        &self,
        ds: f64,
        first: u64,
        out: &mut [SVector<f64, D>],
        par: Par,
    ) -> Result<(), SampleError> {
        let stepper = SampleStepper::new(self, ds, first, out.len())?;
        if !par.is_parallel() || out.len() < 4 * PAR_CHUNK {
            stepper.fill(first, out);
            return Ok(());
        }
        par.install(|| {
            ldc_core::par::for_each_chunk_mut(out, PAR_CHUNK, |c, chunk| {
                stepper.fill(first + (c * PAR_CHUNK) as u64, chunk)
            });
        })?;
        Ok(())
    }

    /// Iterator over `(s, x)` at `s = n ds` for `n = 0, 1, ...` while `s <= length`
    /// (the `--step` rows of `ldc curve`), computed block-wise by
    /// [`CubeCurve::fill_samples`].
    pub fn samples(&self, ds: f64, length: f64) -> Result<Samples<'_, D>, CubeError> {
        check_length(length)?;
        check_step(ds)?;
        // Number of rows: n ds <= length, with a relative slack of 1e-12 so
        // that e.g. length 1, step 0.1 includes s = 1.
        let n_max = (length / ds * (1.0 + 1e-12)).floor();
        if n_max >= MAX_STEPS as f64 {
            return Err(CubeError::Argument {
                what: "length / step",
                value: n_max,
                valid: "the number of samples must be below 2^50",
            });
        }
        let count = n_max as u64 + 1;
        Ok(Samples {
            stepper: SampleStepper::new(self, ds, 0, count as usize)?,
            ds,
            count,
            next: 0,
            buf: Vec::new(),
            pos: 0,
        })
    }

    /// Iterator over `n >= 2` equally spaced samples from `s = 0` to `s = length`,
    /// both included (the `--samples` rows of `ldc curve`); `s_k = length * k / (n-1)`.
    pub fn samples_n(
        &self,
        length: f64,
        n: u64,
    ) -> Result<impl Iterator<Item = (f64, SVector<f64, D>)> + '_, CubeError> {
        check_length(length)?;
        if n < 2 {
            return Err(CubeError::Argument {
                what: "number of samples",
                value: n as f64,
                valid: "at least 2 (both ends are included)",
            });
        }
        let den = (n - 1) as f64;
        Ok((0..n).map(move |k| {
            let s = if k == n - 1 {
                length
            } else {
                length * (k as f64) / den
            };
            (s, self.position(s))
        }))
    }

    /// The exact polyline of the curve from `s = 0` to `s = length`: one
    /// [`Segment`] between consecutive wall events. Where a wrapping axis
    /// jumps, the next segment starts on the opposite wall (its `a` differs
    /// from the previous `b`).
    pub fn polyline(&self, length: f64) -> Result<Polyline<'_, D>, CubeError> {
        check_length(length)?;
        Ok(Polyline::new(self, length))
    }
}

/// Longest arc length at which positions keep their accuracy: `2^50`.
///
/// [`CubeCurve::position`] forms `s u_i` exactly and folds its integer
/// part away; the fold's floor is exact for `|s u_i| < 2^51` and the
/// rounding error `e` of the product stays below `ulp(2^50) / 2 = 2^-3`
/// (so `e + s lo + x0` remains the small part the fold expects, docs/MATH.md
/// section 1.4). Beyond, positions lose digits and, past `2^996`, the
/// product overflows: the iterators refuse such lengths.
pub const MAX_ARC_LENGTH: f64 = (1u64 << 50) as f64;

/// A curve length the iterators accept: finite, `>= 0` and at most
/// [`MAX_ARC_LENGTH`].
pub fn check_length(length: f64) -> Result<(), CubeError> {
    if !(length.is_finite() && (0.0..=MAX_ARC_LENGTH).contains(&length)) {
        return Err(CubeError::Argument {
            what: "length",
            value: length,
            valid: "the curve length must be a finite number from 0 to 2^50 (1.1259e15; positions lose accuracy beyond)",
        });
    }
    Ok(())
}

fn check_step(ds: f64) -> Result<(), CubeError> {
    if !(ds.is_finite() && ds > 0.0) {
        return Err(CubeError::Argument {
            what: "step",
            value: ds,
            valid: "the arc-length step must be a finite number > 0",
        });
    }
    Ok(())
}

/// Block length of the sample loop (indices per exactly computed phase).
pub const SAMPLE_BLOCK: usize = 1 << SAMPLE_BITS;
const SAMPLE_BITS: u32 = 6;
const WRAP: u8 = 0;
const REFLECT: u8 = 1;
const MIXED: u8 = 2;
const PAR_CHUNK: usize = 1 << 16;
/// Samples the [`Samples`] iterator computes at a time.
const ITER_BUFFER: usize = 1024;
/// Largest sample index supported by the fast sample loop.
pub const MAX_STEPS: u64 = 1 << 50;

/// Error of the parallel sample fill.
#[derive(Debug, thiserror::Error)]
pub enum SampleError {
    /// Bad arguments.
    #[error(transparent)]
    Curve(#[from] CubeError),
    /// The thread pool could not be built.
    #[error(transparent)]
    Par(#[from] ParError),
}

/// Precomputed step of the sample loop.
struct SampleStepper<'a, const D: usize> {
    curve: &'a CubeCurve<D>,
    /// Step per index, `ds u_i` in double-double.
    c: [Dd; D],
    /// `j c` reduced to `[0, period)` for `j < SAMPLE_BLOCK`, as an exact leading
    /// part and a rounded tail.
    tab_hi: Vec<[f64; D]>,
    tab_lo: Vec<[f64; D]>,
    /// The rule when every axis has the same one.
    uniform: Option<Boundary>,
    /// Inverse of the unfolded period per axis (1 wrap, 2 reflect), and 1.0 for reflecting axes.
    inv_per: [f64; D],
    reflect: [f64; D],
}

impl<'a, const D: usize> SampleStepper<'a, D> {
    fn new(curve: &'a CubeCurve<D>, ds: f64, first: u64, len: usize) -> Result<Self, CubeError> {
        check_step(ds)?;
        let last = first.saturating_add(len as u64);
        if last > MAX_STEPS {
            return Err(CubeError::Argument {
                what: "sample index",
                value: last as f64,
                valid: "sample indices must stay below 2^50",
            });
        }
        // The step per index, reduced by whole periods (exact: an integer
        // multiple of the period is subtracted), so |c| <= period / 2.
        let c: [Dd; D] = std::array::from_fn(|i| {
            let per = curve.rules[i].period();
            let c = curve.u[i].scale(ds);
            c.add_f64(-per * (c.hi / per).round())
        });
        // The reduced step keeps every digit only while ds u_i is far below
        // 2^53; the check comes first in `check_step` order of importance.
        if ds >= 1e9 {
            return Err(CubeError::Argument {
                what: "step",
                value: ds,
                valid: "the step must be below 1e9",
            });
        }
        let per: [f64; D] = std::array::from_fn(|i| curve.rules[i].period());
        // Blocks of SAMPLE_BLOCK samples, with `j c mod period` tabulated. `j ch` is
        // exact (ch has 53 - SAMPLE_BITS bits and j < SAMPLE_BLOCK = 2^SAMPLE_BITS), and so is
        // removing whole periods from it: the sum with the block phase stays
        // below two periods and rounds once, on a number of order 1.
        let mut tab_hi = Vec::with_capacity(SAMPLE_BLOCK);
        let mut tab_lo = Vec::with_capacity(SAMPLE_BLOCK);
        let ch: [f64; D] = std::array::from_fn(|i| split_bits::<SAMPLE_BITS>(c[i].hi).0);
        let cl: [f64; D] = std::array::from_fn(|i| (c[i].hi - ch[i]) + c[i].lo);
        for j in 0..SAMPLE_BLOCK {
            let jf = j as f64;
            tab_hi.push(std::array::from_fn(|i| {
                let t = jf * ch[i];
                t - per[i] * floor_small(t / per[i])
            }));
            tab_lo.push(std::array::from_fn(|i| jf * cl[i]));
        }
        Ok(SampleStepper {
            tab_hi,
            tab_lo,
            uniform: if curve.rules.iter().all(|r| *r == curve.rules[0]) {
                Some(curve.rules[0])
            } else {
                None
            },
            curve,
            c,
            inv_per: std::array::from_fn(|i| 1.0 / per[i]),
            reflect: std::array::from_fn(|i| {
                f64::from(u8::from(curve.rules[i] == Boundary::Reflect))
            }),
        })
    }

    /// Phase at block base index `b`: `x0 + b c` reduced modulo the period,
    /// as `(hi, lo)` with `hi` in `[0, period)`.
    #[inline(always)]
    fn phase(&self, b: u64) -> ([f64; D], [f64; D]) {
        let bf = b as f64; // exact: b < 2^50
        let mut hi = [0.0; D];
        let mut lo = [0.0; D];
        for i in 0..D {
            let per = self.curve.rules[i].period();
            let (p, e) = two_prod(bf, self.c[i].hi);
            let r = e + bf * self.c[i].lo + self.curve.start[i];
            let m = p - per * floor_fast(p / per);
            let (h, l) = two_sum(m, r);
            hi[i] = h - per * floor_small(h / per);
            lo[i] = l;
        }
        (hi, lo)
    }

    /// Folds the unfolded coordinate `y` of axis `i` (with `y / period` in
    /// `[-2, 3)`) into `[0, 1]`; `MODE` is [`WRAP`], [`REFLECT`] or [`MIXED`].
    #[inline(always)]
    fn fold_small<const MODE: u8>(&self, i: usize, y: f64) -> f64 {
        // z in (0, 1] (z = 1 only where 0 is meant too); wrap keeps z,
        // reflect takes the tent 1 - |1 - 2z|.
        let z = y * self.inv_per[i];
        let z = z - round_down_half(z);
        match MODE {
            WRAP => {
                if z < 1.0 {
                    z
                } else {
                    0.0
                }
            }
            REFLECT => 1.0 - (1.0 - 2.0 * z).abs(),
            _ => {
                let tent = 1.0 - (1.0 - 2.0 * z).abs();
                let w = if z < 1.0 { z } else { 0.0 };
                w + self.reflect[i] * (tent - w)
            }
        }
    }

    /// The sample loop of one block: `j c mod period` from the table, so
    /// the sum with the phase stays below two periods.
    #[inline(always)]
    fn table_loop<const MODE: u8>(
        &self,
        ph: &[f64; D],
        pl: &[f64; D],
        j0: usize,
        dst: &mut [SVector<f64, D>],
    ) {
        let hi = &self.tab_hi[j0..j0 + dst.len()];
        let lo = &self.tab_lo[j0..j0 + dst.len()];
        for ((x, th), tl) in dst.iter_mut().zip(hi).zip(lo) {
            for i in 0..D {
                let y = (ph[i] + th[i]) + (tl[i] + pl[i]);
                x[i] = self.fold_small::<MODE>(i, y);
            }
        }
    }

    fn fill(&self, first: u64, out: &mut [SVector<f64, D>]) {
        let block = SAMPLE_BLOCK as u64;
        let mut idx = first;
        let mut done = 0usize;
        while done < out.len() {
            let base = idx - idx % block;
            let j0 = (idx - base) as usize;
            let take = (SAMPLE_BLOCK - j0).min(out.len() - done);
            let (ph, pl) = self.phase(base);
            let dst = &mut out[done..done + take];
            // One loop per rule pattern, so that uniform classes (A, C) do
            // not pay for the blend between the two folds.
            match self.uniform {
                Some(Boundary::Wrap) => self.table_loop::<WRAP>(&ph, &pl, j0, dst),
                Some(Boundary::Reflect) => self.table_loop::<REFLECT>(&ph, &pl, j0, dst),
                None => self.table_loop::<MIXED>(&ph, &pl, j0, dst),
            }
            done += take;
            idx += take as u64;
        }
    }
}

/// Iterator of `(s, x)` at equal arc-length steps; see [`CubeCurve::samples`].
pub struct Samples<'a, const D: usize> {
    stepper: SampleStepper<'a, D>,
    ds: f64,
    count: u64,
    next: u64,
    buf: Vec<SVector<f64, D>>,
    pos: usize,
}

impl<const D: usize> Samples<'_, D> {
    /// Number of samples the iterator yields in total.
    pub fn total(&self) -> u64 {
        self.count
    }
}

impl<const D: usize> Iterator for Samples<'_, D> {
    type Item = (f64, SVector<f64, D>);

    fn next(&mut self) -> Option<Self::Item> {
        if self.pos == self.buf.len() {
            let base = self.next;
            if base >= self.count {
                return None;
            }
            let take = (self.count - base).min(ITER_BUFFER as u64) as usize;
            self.buf.resize(take, SVector::zeros());
            self.stepper.fill(base, &mut self.buf);
            self.pos = 0;
        }
        let n = self.next;
        let x = self.buf[self.pos];
        self.pos += 1;
        self.next += 1;
        Some((n as f64 * self.ds, x))
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let r = (self.count - self.next) as usize;
        (r, Some(r))
    }
}

/// One straight piece of the curve between two wall events.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment<const D: usize> {
    /// Arc length at the start.
    pub s0: f64,
    /// Arc length at the end.
    pub s1: f64,
    /// Start point.
    pub a: SVector<f64, D>,
    /// End point.
    pub b: SVector<f64, D>,
}

impl<const D: usize> Segment<D> {
    /// Length of the segment (`s1 - s0`).
    pub fn length(&self) -> f64 {
        self.s1 - self.s0
    }
}

/// Iterator over the exact polyline; see [`CubeCurve::polyline`].
///
/// Wall events of axis `i` happen where the unfolded coordinate
/// `y_i = y0_i + s u_i` crosses an integer `k`; their arc lengths
/// `(k - y0_i) / u_i` are computed from the integer counter `k` (no
/// accumulation). Positions at events come from the closed form, with the
/// hitting axes set exactly on their wall.
pub struct Polyline<'a, const D: usize> {
    curve: &'a CubeCurve<D>,
    length: f64,
    s: f64,
    p: SVector<f64, D>,
    /// Unfolded start coordinate of each axis (the start, moved to the wall
    /// the flow enters from when a wrapping axis starts on the wall it leaves).
    y0: [f64; D],
    /// Unit direction rounded to f64.
    u: [f64; D],
    /// `1 / u`.
    inv_u: [f64; D],
    /// Folded value at the next crossing of a reflecting axis: 0 for an even
    /// integer, 1 for an odd one.
    wall: [f64; D],
    /// Next integer the unfolded coordinate crosses.
    k: [f64; D],
    /// Arc length of that crossing.
    next_s: [f64; D],
    done: bool,
    /// [`WRAP`] or [`REFLECT`] when every axis has that rule, else [`MIXED`].
    mode: u8,
}

impl<'a, const D: usize> Polyline<'a, D> {
    #[allow(clippy::float_cmp)] // a start exactly on a wall is a distinct case
    fn new(curve: &'a CubeCurve<D>, length: f64) -> Self {
        let u: [f64; D] = std::array::from_fn(|i| curve.u[i].to_f64());
        let mut p = curve.position(0.0);
        let mut y0 = [0.0; D];
        let mut k = [0.0; D];
        for i in 0..D {
            let x = curve.start[i];
            let mut y = x;
            if curve.rules[i] == Boundary::Wrap {
                // Walls 0 and 1 are the same point: start on the side the flow moves into.
                if u[i] < 0.0 && x == 0.0 {
                    y = 1.0;
                }
                if u[i] > 0.0 && x == 1.0 {
                    y = 0.0;
                }
                p[i] = y;
            }
            y0[i] = y;
            k[i] = if u[i] > 0.0 {
                y.floor() + 1.0
            } else {
                y.ceil() - 1.0
            };
        }
        let mut pl = Polyline {
            curve,
            length,
            s: 0.0,
            p,
            y0,
            u,
            inv_u: std::array::from_fn(|i| 1.0 / u[i]),
            wall: std::array::from_fn(|i| {
                let half = k[i] * 0.5;
                if half - half.floor() > 0.25 {
                    1.0
                } else {
                    0.0
                }
            }),
            k,
            next_s: [0.0; D],
            done: false,
            mode: match curve.rules {
                r if r.iter().all(|&b| b == Boundary::Wrap) => WRAP,
                r if r.iter().all(|&b| b == Boundary::Reflect) => REFLECT,
                _ => MIXED,
            },
        };
        for i in 0..D {
            pl.next_s[i] = pl.event_s(i);
        }
        pl
    }

    #[inline(always)]
    fn event_s(&self, i: usize) -> f64 {
        // A multiply, not a divide: this is on the loop-carried path from one
        // event to the next. Monotone in k, within an ulp of the quotient.
        (self.k[i] - self.y0[i]) * self.inv_u[i]
    }
}

impl<const D: usize> Iterator for Polyline<'_, D> {
    type Item = Segment<D>;

    #[inline]
    fn next(&mut self) -> Option<Segment<D>> {
        // One loop per rule pattern, so that classes A and C do not test
        // the rule of every axis.
        match self.mode {
            WRAP => self.step::<WRAP>(),
            REFLECT => self.step::<REFLECT>(),
            _ => self.step::<MIXED>(),
        }
    }
}

/// The rule of an axis in a loop specialised by `MODE`.
#[inline(always)]
fn rule_in<const MODE: u8>(rule: Boundary) -> Boundary {
    match MODE {
        WRAP => Boundary::Wrap,
        REFLECT => Boundary::Reflect,
        _ => rule,
    }
}

impl<const D: usize> Polyline<'_, D> {
    /// The next segment, from the event counters and the closed form.
    #[inline(always)]
    fn step<const MODE: u8>(&mut self) -> Option<Segment<D>> {
        if self.done {
            return None;
        }
        let mut s_ev = self.next_s[0];
        for &t in &self.next_s[1..] {
            s_ev = s_ev.min(t);
        }
        // Events closer than rounding are simultaneous (corners of rational
        // curves); an event within rounding of the end is the end.
        let tol = 4.0 * f64::EPSILON * s_ev.abs().max(1.0);
        let at_end = s_ev >= self.length - tol;
        if at_end && s_ev > self.length + tol {
            self.done = true;
            let b = self.point_at::<MODE>(self.length);
            return Some(Segment {
                s0: self.s,
                s1: self.length,
                a: self.p,
                b,
            });
        }
        let mut exit = SVector::<f64, D>::zeros();
        let mut entry = SVector::<f64, D>::zeros();
        let ds = s_ev - self.s;
        for i in 0..D {
            let rule = rule_in::<MODE>(self.curve.rules[i]);
            if self.next_s[i] - s_ev <= tol {
                // This axis is on its wall.
                let (out, inn) = match rule {
                    Boundary::Wrap => {
                        if self.u[i] > 0.0 {
                            (1.0, 0.0)
                        } else {
                            (0.0, 1.0)
                        }
                    }
                    Boundary::Reflect => (self.wall[i], self.wall[i]),
                };
                exit[i] = out;
                entry[i] = inn;
                if !at_end {
                    self.k[i] += self.u[i].signum();
                    self.next_s[i] = self.event_s(i);
                    // Consecutive integers alternate between the walls 0 and 1.
                    self.wall[i] = 1.0 - self.wall[i];
                }
            } else {
                let q = self.curve.axis_position_rule(i, s_ev, rule);
                let v = self.wrap_consistent(i, q, ds, rule);
                exit[i] = v;
                entry[i] = v;
            }
        }
        let seg = Segment {
            s0: self.s,
            s1: if at_end { self.length } else { s_ev },
            a: self.p,
            b: exit,
        };
        if at_end {
            // End exactly on a wall: the segment ends at the exit point.
            self.done = true;
        } else {
            self.s = s_ev;
            self.p = entry;
        }
        Some(seg)
    }
}

impl<const D: usize> Polyline<'_, D> {
    /// Keep a wrapping axis on the side the segment moves towards: near a
    /// wall the closed form may already have wrapped by an ulp.
    #[inline(always)]
    fn wrap_consistent(&self, i: usize, q: f64, ds: f64, rule: Boundary) -> f64 {
        if rule == Boundary::Wrap {
            let predicted = self.p[i] + ds * self.u[i];
            if q - predicted > 0.5 {
                return 0.0;
            } else if predicted - q > 0.5 {
                return 1.0;
            }
        }
        q
    }

    /// Closed-form position at `s` on the current segment.
    #[inline(always)]
    fn point_at<const MODE: u8>(&self, s: f64) -> SVector<f64, D> {
        let ds = s - self.s;
        SVector::from_fn(|i, _| {
            let rule = rule_in::<MODE>(self.curve.rules[i]);
            self.wrap_consistent(i, self.curve.axis_position_rule(i, s, rule), ds, rule)
        })
    }
}
