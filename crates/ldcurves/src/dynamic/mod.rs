//! Curves whose dimension or space is known only at run time (a command
//! line, a Python call). [`AnyCubeCurve`] dispatches once, at
//! construction, to a [`CubeCurve<D>`] for `D = 1..=16`, and offers the
//! curve's operations on slices; [`AnyFairCurve`] and
//! [`any_fairness_summary`] do the same for the fair curve of a built-in
//! [`ldc_metric::Space`] or of an erased metric ([`AnyMetric`]).
//!
//! ```
//! use ldcurves::dynamic::AnyCubeCurve;
//! use ldcurves::cube::{Boundary, DirectionFamily};
//! let c = AnyCubeCurve::new(3, &[Boundary::Reflect; 3], &AnyCubeCurve::family(3, DirectionFamily::Golden), None).unwrap();
//! let mut x = [0.0; 3];
//! c.position_into(2.5, &mut x);
//! assert!(x.iter().all(|v| (0.0..=1.0).contains(v)));
//! // the polyline's rows: the start, every wall event, the end
//! let mut rows = 0;
//! c.for_each_vertex(10.0, &mut |_, _| { rows += 1; std::ops::ControlFlow::Continue(()) }).unwrap();
//! assert!(rows > 10);
//! ```

mod fair;

pub use fair::{
    any_fairness_summary, metric_fairness_summary, AnyFairCurve, AnyFairError, AnyFairOptions,
    AnyMetric, AnySample,
};
use ldc_cube::{Boundary, Class, CubeCurve, CubeError, Direction, DirectionFamily};
use nalgebra::SVector;
use std::ops::ControlFlow;

/// Largest dimension [`AnyCubeCurve`] dispatches to.
pub const MAX_DIM: usize = ldc_metric::dim::MAX_DIM;

/// A row callback: `(s, point)`; `Break` stops the walk early.
pub type RowFn<'a> = dyn FnMut(f64, &[f64]) -> ControlFlow<()> + 'a;

/// The operations of a cube curve on slices (one implementation per `D`).
trait DynCube: Send + Sync + std::fmt::Debug {
    fn position_into(&self, s: f64, out: &mut [f64]);
    fn direction(&self) -> Vec<f64>;
    fn rules(&self) -> Vec<Boundary>;
    fn start(&self) -> Vec<f64>;
    fn fill_samples(&self, ds: f64, first: u64, out: &mut [f64]) -> Result<(), CubeError>;
    fn for_each_sample(&self, ds: f64, length: f64, f: &mut RowFn<'_>) -> Result<(), CubeError>;
    fn for_each_sample_n(&self, length: f64, n: u64, f: &mut RowFn<'_>) -> Result<(), CubeError>;
    fn for_each_vertex(&self, length: f64, f: &mut RowFn<'_>) -> Result<(), CubeError>;
}

impl<const D: usize> DynCube for CubeCurve<D> {
    fn position_into(&self, s: f64, out: &mut [f64]) {
        out.copy_from_slice(self.position(s).as_slice());
    }
    fn direction(&self) -> Vec<f64> {
        self.direction().vector().as_slice().to_vec()
    }
    fn rules(&self) -> Vec<Boundary> {
        CubeCurve::rules(self).to_vec()
    }
    fn start(&self) -> Vec<f64> {
        CubeCurve::start(self).as_slice().to_vec()
    }
    fn fill_samples(&self, ds: f64, first: u64, out: &mut [f64]) -> Result<(), CubeError> {
        let mut buf = vec![SVector::<f64, D>::zeros(); out.len() / D];
        CubeCurve::fill_samples(self, ds, first, &mut buf)?;
        for (row, p) in out.chunks_exact_mut(D).zip(&buf) {
            row.copy_from_slice(p.as_slice());
        }
        Ok(())
    }
    fn for_each_sample(&self, ds: f64, length: f64, f: &mut RowFn<'_>) -> Result<(), CubeError> {
        for (s, p) in self.samples(ds, length)? {
            if f(s, p.as_slice()).is_break() {
                break;
            }
        }
        Ok(())
    }
    fn for_each_sample_n(&self, length: f64, n: u64, f: &mut RowFn<'_>) -> Result<(), CubeError> {
        for (s, p) in self.samples_n(length, n)? {
            if f(s, p.as_slice()).is_break() {
                break;
            }
        }
        Ok(())
    }
    fn for_each_vertex(&self, length: f64, f: &mut RowFn<'_>) -> Result<(), CubeError> {
        let mut prev: Option<SVector<f64, D>> = None;
        for seg in self.polyline(length)? {
            if prev != Some(seg.a) && f(seg.s0, seg.a.as_slice()).is_break() {
                return Ok(());
            }
            if f(seg.s1, seg.b.as_slice()).is_break() {
                return Ok(());
            }
            prev = Some(seg.b);
        }
        Ok(())
    }
}

/// A unit-cube curve of run-time dimension `1..=16`.
#[derive(Debug)]
pub struct AnyCubeCurve {
    d: usize,
    curve: Box<dyn DynCube>,
}

fn build<const D: usize>(
    rules: &[Boundary],
    direction: &[f64],
    start: Option<&[f64]>,
) -> Result<Box<dyn DynCube>, CubeError> {
    let dir = Direction::<D>::from_slice(direction)?;
    let rules: [Boundary; D] = rules.try_into().map_err(|_| CubeError::Length {
        what: "rules",
        got: rules.len(),
        d: D,
    })?;
    let mut c = CubeCurve::new(dir, rules)?;
    if let Some(s) = start {
        if s.len() != D {
            return Err(CubeError::Length {
                what: "start",
                got: s.len(),
                d: D,
            });
        }
        c = c.with_start(SVector::from_column_slice(s))?;
    }
    Ok(Box::new(c))
}

/// `$f::<D>$args` for the run-time `D = $d` (the one dimension dispatch,
/// [`ldc_metric::with_dim!`]), or the dimension error.
macro_rules! dispatch {
    ($d:expr, $f:ident $args:tt) => {
        ldc_metric::with_dim!($d, D => $f::<D> $args)
            .unwrap_or_else(|e| Err(CubeError::Dimension { d: e.d, max: e.max }))
    };
}

impl AnyCubeCurve {
    /// A curve in `[0,1]^d` with one boundary rule per axis, direction
    /// `direction` (`d` non-zero components) from `start` (default the
    /// origin).
    pub fn new(
        d: usize,
        rules: &[Boundary],
        direction: &[f64],
        start: Option<&[f64]>,
    ) -> Result<Self, CubeError> {
        let curve = dispatch!(d, build(rules, direction, start))?;
        Ok(AnyCubeCurve { d, curve })
    }

    /// The direction of a built-in family in dimension `d` (empty if `d`
    /// is not supported; [`AnyCubeCurve::new`] then says so).
    pub fn family(d: usize, family: DirectionFamily) -> Vec<f64> {
        fn one<const D: usize>(f: DirectionFamily) -> Result<Vec<f64>, CubeError> {
            Ok(Direction::<D>::family(f).vector().as_slice().to_vec())
        }
        dispatch!(d, one(family)).unwrap_or_default()
    }

    /// The boundary rules of a paper class in dimension `d`.
    pub fn class_rules(class: Class, d: usize) -> Result<Vec<Boundary>, CubeError> {
        fn one<const D: usize>(c: Class) -> Result<Vec<Boundary>, CubeError> {
            Ok(c.rules::<D>()?.to_vec())
        }
        dispatch!(d, one(class))
    }

    /// Dimension.
    pub fn d(&self) -> usize {
        self.d
    }

    /// The position at arc length `s` into `out` (`d` values; closed form,
    /// no drift).
    pub fn position_into(&self, s: f64, out: &mut [f64]) {
        self.curve.position_into(s, out);
    }

    /// The direction as given (not normalised).
    pub fn direction(&self) -> Vec<f64> {
        self.curve.direction()
    }

    /// The boundary rule of each axis.
    pub fn rules(&self) -> Vec<Boundary> {
        self.curve.rules()
    }

    /// The start point.
    pub fn start(&self) -> Vec<f64> {
        self.curve.start()
    }

    /// Samples `first, first + 1, ...` at arc lengths `n ds` into `out`
    /// (row-major, `out.len() / d` rows): the derived sequence `C(n ds)`.
    pub fn fill_samples(&self, ds: f64, first: u64, out: &mut [f64]) -> Result<(), CubeError> {
        self.curve.fill_samples(ds, first, out)
    }

    /// Call `f(s, x)` at `s = 0, ds, 2 ds, ...` up to `length`.
    pub fn for_each_sample(
        &self,
        ds: f64,
        length: f64,
        f: &mut RowFn<'_>,
    ) -> Result<(), CubeError> {
        self.curve.for_each_sample(ds, length, f)
    }

    /// Call `f(s, x)` at `n >= 2` equally spaced arc lengths from 0 to
    /// `length`, both ends included.
    pub fn for_each_sample_n(
        &self,
        length: f64,
        n: u64,
        f: &mut RowFn<'_>,
    ) -> Result<(), CubeError> {
        self.curve.for_each_sample_n(length, n, f)
    }

    /// Call `f(s, x)` at the polyline's rows: the start, every wall event
    /// and the end; where a wrapping axis jumps, the exit and the re-entry
    /// point have the same `s` (the curve CSV contract).
    pub fn for_each_vertex(&self, length: f64, f: &mut RowFn<'_>) -> Result<(), CubeError> {
        self.curve.for_each_vertex(length, f)
    }
}
