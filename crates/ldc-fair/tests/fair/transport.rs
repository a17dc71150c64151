//! Time-fair transport (docs/MATH.md section 7.1) against independent
//! references: closed-form CDFs, the star-annulus closed form, brute-force
//! CDFs of density grids, finite differences, quadrature of the density,
//! and long unit-cube curves.

#![allow(clippy::float_cmp)] // exact values (faces, corners, identity axes) are the point of some checks
#![allow(clippy::unwrap_used)] // test helpers outside #[test] functions

use crate::support::{bisect, box_integral};
use ldc_core::Par;
use ldc_cube::{CubeCurve, Direction};
use ldc_fair::transport::*;
use ldc_fair::FairError;
use ldc_metric::metric::determinant;
use ldc_metric::{Arm3, Fourier, StarAnnulus, Terrain};
use ldc_metric::{Boundary, Dependence, Metric};
use nalgebra::{SMatrix, SVector};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

fn rng() -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(20240611)
}

fn random_point<const D: usize>(r: &mut ChaCha8Rng) -> SVector<f64, D> {
    SVector::from_fn(|_, _| r.r#gen::<f64>())
}

/// A smooth 3D density that depends on every axis.
fn smooth3(u: &[f64]) -> f64 {
    (0.5 * (2.0 * PI * u[0]).sin() * (2.0 * PI * u[1]).cos() + 0.3 * u[2] + 0.2 * u[0] * u[2]).exp()
}

/// A smooth 2D density.
fn smooth2(u: &[f64]) -> f64 {
    smooth3(&[u[0], u[1], 0.5])
}

/// `|rho(T(y)) det DT(y) - 1|` at random points, with `rho = mu / mass`.
fn det_identity<const D: usize>(t: &Transport<D>, mu: &dyn Fn(&SVector<f64, D>) -> f64) -> f64 {
    let mut r = rng();
    let mut worst = 0.0_f64;
    for _ in 0..300 {
        let y = random_point::<D>(&mut r);
        let u = t.map(&y).unwrap();
        let e = (mu(&u) / t.mass() * t.det_jacobian(&y).unwrap() - 1.0).abs();
        worst = worst.max(e);
    }
    worst
}

// Tolerance of the identity: the default tol (1e-9, max |rho~ - rho| /
// mean rho at the check points) divided by rho~ / mean rho (>= 0.3 for the
// densities here), times 3 for points between the check points.
const IDENTITY_TOL: f64 = 1e-8;

#[test]
fn det_identity_smooth_arm3_terrain() {
    let opts = TransportOptions::default();
    let t = Transport::<3>::build(&smooth3, &opts).unwrap();
    assert!(t.accuracy() <= opts.tol);
    assert_eq!(t.axes(), vec![0, 1, 2]);
    let e = det_identity(&t, &|u| smooth3(u.as_slice()));
    assert!(e < IDENTITY_TOL, "smooth3: {e:e}");

    // The arm's density depends on q2, q3 only: q1 is the identity.
    let arm = Arm3::default();
    let t = Transport::from_metric(&arm, &opts).unwrap();
    assert_eq!(t.axes(), vec![1, 2]);
    let e = det_identity(&t, &|u| arm.volume_density(u));
    assert!(e < IDENTITY_TOL, "arm3: {e:e}");
    let y = SVector::from([0.37, 0.2, 0.9]);
    assert_eq!(t.map(&y).unwrap()[0], 0.37);

    let ter = Terrain::new(0.05).unwrap();
    let t = Transport::from_metric(&ter, &opts).unwrap();
    let e = det_identity(&t, &|u| ter.volume_density(u));
    assert!(e < IDENTITY_TOL, "terrain: {e:e}");
}

#[test]
fn faces_fixed_and_inverse() {
    let t = Transport::<3>::build(&smooth3, &TransportOptions::default()).unwrap();
    let mut r = rng();
    for _ in 0..200 {
        let mut y = random_point::<3>(&mut r);
        // inverse(map(y)) = y (both from the same tables: to rounding of
        // the Newton stop, far below 1e-12).
        let u = t.map(&y).unwrap();
        assert!((t.inverse(&u).unwrap() - y).amax() < 1e-12);
        // Faces: a coordinate at 0 or 1 stays there.
        let axis = r.gen_range(0..3);
        y[axis] = if r.r#gen::<bool>() { 1.0 } else { 0.0 };
        let u = t.map(&y).unwrap();
        assert_eq!(u[axis], y[axis]);
    }
    // The corners are fixed.
    for c in 0..8 {
        let y = SVector::<f64, 3>::from_fn(|i, _| ((c >> i) & 1) as f64);
        assert_eq!(t.map(&y).unwrap(), y);
    }
}

/// For a product density the map is the product of the 1D inverse CDFs,
/// computed here from closed-form CDFs by bisection.
#[test]
fn product_density_is_product_of_inverse_cdfs() {
    let f1 = |x: f64| 1.0 + 0.5 * (2.0 * PI * x).sin();
    let f2 = |y: f64| 1.0 + 0.8 * y * y;
    let f3 = |z: f64| 2.0 - (2.0 * PI * z).cos();
    let cdf1 = |x: f64| x + (1.0 - (2.0 * PI * x).cos()) / (4.0 * PI);
    let cdf2 = |y: f64| (y + 0.8 * y * y * y / 3.0) / (1.0 + 0.8 / 3.0);
    let cdf3 = |z: f64| (2.0 * z - (2.0 * PI * z).sin() / (2.0 * PI)) / 2.0;
    let rho = move |u: &[f64]| f1(u[0]) * f2(u[1]) * f3(u[2]);
    let t = Transport::<3>::build(&rho, &TransportOptions::default()).unwrap();
    let mut r = rng();
    let mut worst = 0.0_f64;
    for _ in 0..200 {
        let y = random_point::<3>(&mut r);
        let u = t.map(&y).unwrap();
        let expect = [bisect(cdf1, y[0]), bisect(cdf2, y[1]), bisect(cdf3, y[2])];
        for i in 0..3 {
            worst = worst.max((u[i] - expect[i]).abs());
        }
    }
    // CDF errors are below the density error (1e-9 of the mean) and the
    // densities are >= 0.5 of their mean: 1e-8 on the map.
    assert!(worst < 1e-8, "{worst:e}");
}

/// The time a long unit-cube curve spends in a box is the box's rho-mass
/// (quadrature of the density itself); the untransported curve is far off.
#[test]
fn time_share_equals_mass() {
    let rho =
        |u: &[f64]| 1.0 + 0.8 * (2.0 * PI * u[0]).sin() * (2.0 * PI * u[1]).sin() + 0.5 * u[0];
    let t = Transport::<2>::build(&rho, &TransportOptions::default()).unwrap();
    let curve = CubeCurve::<2>::class_a(Direction::golden()).unwrap();
    let length = 2000.0;
    let n = 400_000;
    let mut pts = vec![SVector::<f64, 2>::zeros(); n];
    t.map_curve(&curve, length / n as f64, 0, &mut pts, Par::Seq)
        .unwrap();
    let mut raw = vec![SVector::<f64, 2>::zeros(); n];
    curve.fill_samples(length / n as f64, 0, &mut raw).unwrap();
    let boxes = [
        ([0.0, 0.0], [0.5, 0.5]),
        ([0.5, 0.0], [1.0, 0.5]),
        ([0.1, 0.6], [0.4, 0.95]),
        ([0.6, 0.2], [0.9, 0.7]),
        ([0.25, 0.25], [0.75, 0.75]),
    ];
    let mut worst_naive = 0.0_f64;
    for (lo, hi) in boxes {
        let mass = box_integral::<2>(&|u| rho(u.as_slice()), &lo, &hi, 12, 4) / 1.25;
        let inside = |p: &SVector<f64, 2>| (0..2).all(|i| p[i] >= lo[i] && p[i] < hi[i]);
        let share = pts.iter().filter(|p| inside(p)).count() as f64 / n as f64;
        let naive = raw.iter().filter(|p| inside(p)).count() as f64 / n as f64;
        // The curve's discrepancy at L = 2000 is of order 1e-3 for these
        // regions (their preimages are curved boxes).
        assert!(
            (share - mass).abs() < 3e-3,
            "{lo:?} {hi:?}: {share} vs {mass}"
        );
        worst_naive = worst_naive.max((naive - mass).abs());
    }
    assert!(
        worst_naive > 0.02,
        "the test must be able to fail: {worst_naive}"
    );
}

/// The star-convex annulus (`ldc_metric::StarAnnulus`): its closed-form
/// time-fair map has Jacobian determinant `A` in the plane (finite
/// differences), and the general transport of `sqrt(det g)` (angle first)
/// agrees with it.
#[test]
fn star_annulus_closed_form() {
    let inner = Fourier::new(1.0, vec![0.2, 0.0], vec![0.0, 0.1]);
    let outer = Fourier::new(2.5, vec![0.0, 0.0, -0.2], vec![0.3]);
    let s = StarAnnulus::new(inner, outer).unwrap();
    // A = (1/2) int (R2^2 - R1^2) by a fine trapezoid sum (exact for
    // trigonometric polynomials of low degree).
    let m = 4096;
    let area: f64 = (0..m)
        .map(|i| {
            let th = 2.0 * PI * i as f64 / m as f64;
            let (a, b) = (s.inner().eval(th), s.outer().eval(th));
            0.5 * (b * b - a * a) * 2.0 * PI / m as f64
        })
        .sum();
    assert!((s.area() - area).abs() < 1e-12 * area);
    let mut r = rng();
    let h = 1e-6;
    for _ in 0..50 {
        let y = SVector::from([0.05 + 0.9 * r.r#gen::<f64>(), 0.05 + 0.9 * r.r#gen::<f64>()]);
        let x = |y: SVector<f64, 2>| SVector::from(s.point(&s.fair_map(&y)));
        let dx1 = (x(y + SVector::from([h, 0.0])) - x(y - SVector::from([h, 0.0]))) / (2.0 * h);
        let dx2 = (x(y + SVector::from([0.0, h])) - x(y - SVector::from([0.0, h]))) / (2.0 * h);
        let det = dx1[0] * dx2[1] - dx1[1] * dx2[0];
        assert!(
            (det - s.area()).abs() < 1e-6 * s.area(),
            "{det} vs {}",
            s.area()
        );
    }
    let opts = TransportOptions {
        order: Some(vec![1, 0]),
        ..TransportOptions::default()
    };
    // the density from the tensor (not the closed-form volume density)
    let mu = |p: &[f64]| determinant(&s.tensor(&SVector::from([p[0], p[1]]))).sqrt();
    let t = Transport::<2>::build(&mu, &opts).unwrap();
    assert!((t.mass() - s.area()).abs() < 1e-10 * s.area());
    let mut worst = 0.0_f64;
    for _ in 0..300 {
        let y = random_point::<2>(&mut r);
        worst = worst.max((t.map(&y).unwrap() - s.fair_map(&y)).amax());
    }
    // Interpolation error 1e-9 of the mean density, density >= 0.3 of its
    // mean: 1e-8.
    assert!(worst < 1e-8, "{worst:e}");
}

/// `DT` against central differences of the map.
#[test]
fn jacobian_matches_finite_differences() {
    let t = Transport::<3>::build(&smooth3, &TransportOptions::default()).unwrap();
    let mut r = rng();
    let h = 1e-6;
    for _ in 0..30 {
        let y = SVector::<f64, 3>::from_fn(|_, _| 0.01 + 0.98 * r.r#gen::<f64>());
        let j = t.jacobian(&y).unwrap();
        let mut fd = SMatrix::<f64, 3, 3>::zeros();
        for c in 0..3 {
            let mut e = SVector::<f64, 3>::zeros();
            e[c] = h;
            let d = (t.map(&(y + e)).unwrap() - t.map(&(y - e)).unwrap()) / (2.0 * h);
            fd.set_column(c, &d);
        }
        // Central differences: error h^2 |T'''| ~ 1e-10 plus rounding
        // eps / h ~ 1e-10.
        assert!((j - fd).amax() < 1e-7 * j.amax(), "{j} vs {fd}");
        assert!((j[(0, 1)]).abs() + j[(0, 2)].abs() + j[(1, 2)].abs() == 0.0);
        let det = t.det_jacobian(&y).unwrap();
        assert!((det - j.determinant()).abs() < 1e-12 * det);
    }
}

/// On periodic axes the map is continuous across the seam of an earlier
/// axis (the terrain's density is periodic in both).
#[test]
fn continuous_across_periodic_seams() {
    let ter = Terrain::new(0.08).unwrap();
    let t = Transport::from_metric(&ter, &TransportOptions::default()).unwrap();
    for i in 0..=20 {
        let y2 = i as f64 / 20.0;
        let a = t.map(&SVector::from([0.0, y2])).unwrap();
        let b = t.map(&SVector::from([1.0, y2])).unwrap();
        assert!((a[1] - b[1]).abs() < 1e-12, "{a} {b}");
        // The derivative 1 / rho_cond is continuous too.
        let ja = t.jacobian(&SVector::from([0.0, y2])).unwrap();
        let jb = t.jacobian(&SVector::from([1.0, y2])).unwrap();
        assert!((ja - jb).amax() < 1e-9 * ja.amax());
    }
}

/// Sampling a curve: the walker (warm starts) agrees with cold maps, and
/// results are the same for every thread count and start index.
#[test]
fn map_curve_warm_cold_and_threads() {
    let arm = Arm3::default();
    let t = Transport::from_metric(&arm, &TransportOptions::default()).unwrap();
    let curve = CubeCurve::<3>::class_a(Direction::golden()).unwrap();
    let n = 20_000;
    let ds = 1e-3;
    let mut a = vec![SVector::<f64, 3>::zeros(); n];
    let mut b = a.clone();
    t.map_curve(&curve, ds, 0, &mut a, Par::Seq).unwrap();
    t.map_curve(&curve, ds, 0, &mut b, Par::threads_n(2))
        .unwrap();
    assert!(a == b, "threads changed the samples");
    let mut c = vec![SVector::<f64, 3>::zeros(); n - 5000];
    t.map_curve(&curve, ds, 5000, &mut c, Par::threads_n(2))
        .unwrap();
    assert!(a[5000..] == c[..], "the start index changed the samples");
    let mut y = vec![SVector::<f64, 3>::zeros(); n];
    curve.fill_samples(ds, 0, &mut y).unwrap();
    for (i, (u, yi)) in a.iter().zip(&y).enumerate().step_by(97) {
        assert!((t.map(yi).unwrap() - u).amax() < 1e-13, "sample {i}");
    }
}

/// A density that is constant along an axis gives the identity there, and
/// a flat (constant) density gives the identity map.
#[test]
fn identity_on_constant_axes() {
    let t = Transport::<3>::build(&|u: &[f64]| 1.0 + u[1] * u[1], &TransportOptions::default())
        .unwrap();
    assert_eq!(t.axes(), vec![1]);
    let y = SVector::from([0.3, 0.6, 0.9]);
    let u = t.map(&y).unwrap();
    assert_eq!((u[0], u[2]), (0.3, 0.9));
    let expect = bisect(|x| (x + x * x * x / 3.0) / (4.0 / 3.0), 0.6);
    assert!((u[1] - expect).abs() < 1e-10);
    let flat = Transport::<2>::build(&|_: &[f64]| 2.0, &TransportOptions::default()).unwrap();
    assert!(flat.axes().is_empty());
    let y = SVector::from([0.3, 0.6]);
    assert_eq!(flat.map(&y).unwrap(), y);
    assert_eq!(flat.det_jacobian(&y).unwrap(), 1.0);
}

/// Degree 1 (piecewise linear, never negative) handles a density that
/// vanishes on part of the box; the map lands where the density is positive.
#[test]
fn degree_one_with_zeros() {
    let rho = |u: &[f64]| ((2.0 * PI * u[0]).sin().max(0.0) + 0.0) * (1.0 + u[1]);
    let opts = TransportOptions {
        degree: 1,
        tol: 2e-3,
        max_grid: 128,
        ..TransportOptions::default()
    };
    let t = Transport::<2>::build(&rho, &opts).unwrap();
    let mut r = rng();
    for _ in 0..200 {
        let y = SVector::<f64, 2>::from_fn(|_, _| 0.001 + 0.998 * r.r#gen::<f64>());
        let u = t.map(&y).unwrap();
        assert!(u[0] <= 0.5 + 1.0 / 128.0, "{u}");
        assert!((t.inverse(&u).unwrap() - y).amax() < 1e-9);
    }
}

// ----- density grids -----

/// Brute-force Knothe-Rosenblatt map of a 2D grid: the piecewise-linear
/// CDFs of the first marginal and of the row, inverted by bisection.
fn grid_map_2d(shape: [usize; 2], v: &[f64], y: [f64; 2]) -> [f64; 2] {
    let [n0, n1] = shape;
    let col: Vec<f64> = (0..n0)
        .map(|i| (0..n1).map(|j| v[i * n1 + j]).sum())
        .collect();
    let total: f64 = col.iter().sum();
    let cdf = |w: &[f64], tot: f64, x: f64| -> f64 {
        let n = w.len();
        let k = ((x * n as f64).floor() as usize).min(n - 1);
        let before: f64 = w[..k].iter().sum();
        (before + w[k] * (x * n as f64 - k as f64)) / tot
    };
    let u0 = bisect(|x| cdf(&col, total, x), y[0]);
    let i = ((u0 * n0 as f64).floor() as usize).min(n0 - 1);
    let row = &v[i * n1..(i + 1) * n1];
    let u1 = bisect(|x| cdf(row, col[i], x), y[1]);
    [u0, u1]
}

#[test]
fn density_grid_is_exact() {
    let shape = [3, 4];
    let v = [1.0, 2.0, 0.5, 3.0, 0.0, 1.0, 4.0, 2.0, 2.5, 0.3, 1.0, 1.0];
    let g = DensityGrid::new(shape.to_vec(), v.to_vec()).unwrap();
    let t = Transport::<2>::from_grid(&g, &TransportOptions::default()).unwrap();
    assert_eq!(t.accuracy(), 0.0);
    let mean = v.iter().sum::<f64>() / 12.0;
    assert!((t.mass() - mean).abs() < 1e-15);
    let mut r = rng();
    for _ in 0..300 {
        let y = random_point::<2>(&mut r);
        let u = t.map(&y).unwrap();
        let bf = grid_map_2d(shape, &v, [y[0], y[1]]);
        assert!(
            (u[0] - bf[0]).abs() < 1e-13 && (u[1] - bf[1]).abs() < 1e-13,
            "{u} vs {bf:?}"
        );
        // Exact: rho(T(y)) det DT = 1 to rounding.
        let rho = g.value_at(u.as_slice()) / mean;
        assert!((rho * t.det_jacobian(&y).unwrap() - 1.0).abs() < 1e-12);
        assert!((t.inverse(&u).unwrap() - y).amax() < 1e-14);
    }
}

#[test]
fn density_grid_from_centres() {
    // A 2 x 3 grid given in shuffled order.
    let shape = [2usize, 3usize];
    let mut rows: Vec<(Vec<f64>, f64)> = Vec::new();
    for i in 0..2 {
        for j in 0..3 {
            let c = vec![(i as f64 + 0.5) / 2.0, (j as f64 + 0.5) / 3.0];
            rows.push((c, (1 + i * 3 + j) as f64));
        }
    }
    let mut r = rng();
    for k in (1..rows.len()).rev() {
        rows.swap(k, r.gen_range(0..=k));
    }
    let centres: Vec<Vec<f64>> = rows.iter().map(|r| r.0.clone()).collect();
    let values: Vec<f64> = rows.iter().map(|r| r.1).collect();
    let g = DensityGrid::from_centres(&centres, &values).unwrap();
    assert_eq!(g.shape(), &shape);
    assert_eq!(g.values(), &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
    // Centres printed with 7 digits still match.
    let rounded: Vec<Vec<f64>> = centres
        .iter()
        .map(|c| c.iter().map(|x| (x * 1e7).round() / 1e7).collect())
        .collect();
    assert_eq!(DensityGrid::from_centres(&rounded, &values).unwrap(), g);

    // A missing cell.
    let e = DensityGrid::from_centres(&centres[1..], &values[1..]).unwrap_err();
    let missing = centres[0]
        .iter()
        .zip(&shape)
        .map(|(x, &n)| (x * n as f64 - 0.5).round() as usize)
        .collect::<Vec<_>>();
    assert_eq!(
        e,
        GridError::Missing {
            cell: missing.clone(),
            centre: centres[0].clone(),
            shape: shape.to_vec()
        }
    );
    // A duplicated cell.
    let mut dup = centres.clone();
    dup.push(centres[2].clone());
    let mut dv = values.clone();
    dv.push(1.0);
    assert!(matches!(
        DensityGrid::from_centres(&dup, &dv).unwrap_err(),
        GridError::Duplicate {
            first: 2,
            second: 6,
            ..
        }
    ));
    // Not a regular grid: centres 0.25, 0.8 along p1.
    let mut bad = centres.clone();
    for c in bad.iter_mut() {
        if c[0] > 0.5 {
            c[0] = 0.8;
        }
    }
    match DensityGrid::from_centres(&bad, &values).unwrap_err() {
        GridError::NotRegular {
            axis,
            n,
            value,
            expected,
            ..
        } => {
            assert_eq!((axis, n), (0, 2));
            assert_eq!((value, expected), (0.8, 0.75));
        }
        e => panic!("{e}"),
    }
    // A negative value names its cell.
    let mut neg = values.clone();
    neg[3] = -1.0;
    let cell3 = centres[3]
        .iter()
        .zip(&shape)
        .map(|(x, &n)| (x * n as f64 - 0.5).round() as usize)
        .collect::<Vec<_>>();
    assert_eq!(
        DensityGrid::from_centres(&centres, &neg).unwrap_err(),
        GridError::Negative {
            cell: cell3,
            value: -1.0
        }
    );
    // Other input errors.
    assert_eq!(
        DensityGrid::new(vec![2, 2], vec![0.0; 4]).unwrap_err(),
        GridError::AllZero
    );
    assert!(matches!(
        DensityGrid::new(vec![2, 2], vec![1.0, f64::NAN, 1.0, 1.0]).unwrap_err(),
        GridError::NonFinite { .. }
    ));
    assert!(matches!(
        DensityGrid::new(vec![2, 0], vec![]).unwrap_err(),
        GridError::Shape { .. }
    ));
    assert!(matches!(
        DensityGrid::new(vec![2, 2], vec![1.0; 3]).unwrap_err(),
        GridError::Count { .. }
    ));
    let ragged = vec![vec![0.25, 0.5], vec![0.75]];
    assert!(matches!(
        DensityGrid::from_centres(&ragged, &[1.0, 1.0]).unwrap_err(),
        GridError::RowLength { row: 1, .. }
    ));
    assert!(matches!(
        DensityGrid::from_centres(&[vec![1.5]], &[1.0]).unwrap_err(),
        GridError::Centre {
            row: 0,
            axis: 0,
            ..
        }
    ));
    let none: Vec<Vec<f64>> = vec![];
    assert_eq!(
        DensityGrid::from_centres(&none, &[]).unwrap_err(),
        GridError::Empty
    );
    // Dimension mismatch with the transport.
    assert!(matches!(
        Transport::<3>::from_grid(&g, &TransportOptions::default()).unwrap_err(),
        FairError::Transport(TransportError::Dimension {
            got: 2,
            expected: 3
        })
    ));
}

// ----- speed profile -----

/// A 2D product metric `diag(a(u1)^2, b(u2)^2)`: the transport is the
/// product of the arc-length maps, so the speed is constant: efficiency 1.
#[derive(Debug, Clone, Copy)]
struct Product;
impl Metric<2> for Product {
    fn tensor(&self, u: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        let a = 1.0 + 0.5 * (2.0 * PI * u[0]).sin();
        let b = 2.0 + u[1] * u[1];
        SMatrix::<f64, 2, 2>::new(a * a, 0.0, 0.0, b * b)
    }
    fn boundaries(&self) -> [Boundary; 2] {
        [Boundary::Wrap, Boundary::Reflect]
    }
    fn dependence(&self) -> Dependence {
        Dependence::Several
    }
    fn describe(&self) -> String {
        "product".into()
    }
}

#[test]
fn speed_profile_length_fair_and_terrain() {
    let t = Transport::from_metric(&Product, &TransportOptions::default()).unwrap();
    let curve = CubeCurve::<2>::class_b(Direction::golden()).unwrap();
    let opts = SpeedOptions {
        length: 50.0,
        samples: 20_000,
        ..SpeedOptions::default()
    };
    let p = t.speed_profile(&Product, &curve, &opts).unwrap();
    // v = |(V1 y1', V2 y2')| with V1 = 1, V2 = 7/3 constant; unit direction
    // (c, s): v = sqrt(c^2 + (7/3)^2 s^2).
    let a = Direction::<2>::golden().unit();
    let v = (a[0] * a[0] + (7.0 / 3.0_f64).powi(2) * a[1] * a[1]).sqrt();
    assert!((p.efficiency - 1.0).abs() < 1e-8, "{p:?}");
    assert!((p.mean - v).abs() < 1e-8 * v && (p.max - v).abs() < 1e-8 * v);

    let ter = Terrain::new(0.1).unwrap();
    let t = Transport::from_metric(&ter, &TransportOptions::default()).unwrap();
    let curve = CubeCurve::<2>::class_a(Direction::golden()).unwrap();
    let p = t.speed_profile(&ter, &curve, &opts).unwrap();
    assert!(
        p.min <= p.mean && p.mean <= p.max && p.efficiency < 0.99,
        "{p:?}"
    );
    // The speed against a central difference of u(t) along the curve.
    let h = 1e-5;
    let tt = 3.3;
    let u = |s: f64| t.map(&curve.position(s)).unwrap();
    let du = (u(tt + h) - u(tt - h)) / (2.0 * h);
    let fd = ter.speed(&u(tt), &du);
    let one = SpeedOptions {
        length: tt,
        samples: 2,
        ..SpeedOptions::default()
    };
    let two = t.speed_profile(&ter, &curve, &one).unwrap();
    // Samples at t = 0 and t = tt: max or min is the speed at tt.
    let at0 = ter.speed(
        &u(0.0),
        &(t.jacobian(&curve.position(0.0)).unwrap() * curve.tangent(0.0)),
    );
    let at_tt = 2.0 * two.mean - at0;
    assert!((at_tt - fd).abs() < 1e-7 * fd, "{at_tt} vs {fd}");
}

// ----- errors -----

#[test]
fn typed_errors() {
    let opts = TransportOptions::default();
    let five = |u: &[f64]| 1.0 + u.iter().sum::<f64>();
    // full tables stop at MAX_TRANSPORT_AXES dependent axes ...
    let tables = TransportOptions {
        route: TransportRoute::Tables,
        ..TransportOptions::default()
    };
    match Transport::<5>::build(&five, &tables).unwrap_err() {
        FairError::Transport(TransportError::TooManyAxes { depends, max }) => {
            assert_eq!((depends, max), (vec![0, 1, 2, 3, 4], MAX_TRANSPORT_AXES));
        }
        e => panic!("{e}"),
    }
    // ... the automatic route (the tensor train beyond them) at MAX_TT_AXES
    let eight = |u: &[f64]| 1.0 + u.iter().sum::<f64>();
    match Transport::<8>::build(&eight, &opts).unwrap_err() {
        FairError::Transport(TransportError::TooManyAxes { depends, max }) => {
            assert_eq!((depends, max), ((0..8).collect::<Vec<_>>(), MAX_TT_AXES));
        }
        e => panic!("{e}"),
    }
    let neg = |u: &[f64]| u[0] - 0.5;
    assert!(matches!(
        Transport::<2>::build(&neg, &opts).unwrap_err(),
        FairError::Transport(TransportError::BadDensity { .. })
    ));
    let nan = |u: &[f64]| if u[0] > 0.7 { f64::NAN } else { 1.0 + u[0] };
    assert!(matches!(
        Transport::<2>::build(&nan, &opts).unwrap_err(),
        FairError::Transport(TransportError::BadDensity { .. })
    ));
    let zero = |u: &[f64]| 0.0 * u[0];
    assert!(matches!(
        Transport::<2>::build(&zero, &opts).unwrap_err(),
        FairError::Transport(TransportError::ZeroMass)
    ));
    for bad in [
        TransportOptions {
            grid: 0,
            ..TransportOptions::default()
        },
        TransportOptions {
            degree: 9,
            ..TransportOptions::default()
        },
        TransportOptions {
            tol: f64::NAN,
            ..TransportOptions::default()
        },
        TransportOptions {
            order: Some(vec![0, 0]),
            ..TransportOptions::default()
        },
    ] {
        assert!(matches!(
            Transport::<2>::build(&smooth2, &bad).unwrap_err(),
            FairError::Transport(TransportError::Option { .. })
        ));
    }
    // An accuracy out of reach on the grids allowed.
    let tight = TransportOptions {
        degree: 2,
        max_grid: 16,
        tol: 1e-12,
        ..TransportOptions::default()
    };
    match Transport::<2>::build(&smooth2, &tight).unwrap_err() {
        FairError::Transport(TransportError::Accuracy { cells, reached, .. }) => {
            assert_eq!(cells, 16);
            assert!(reached > 1e-12);
        }
        e => panic!("{e}"),
    }
    let t = Transport::<2>::build(&smooth2, &opts).unwrap();
    assert!(matches!(
        t.map(&SVector::from([0.5, 1.5])).unwrap_err(),
        FairError::Transport(TransportError::Point { axis: 1, .. })
    ));
    // A budget of zero time stops the build.
    let none = TransportOptions {
        budget: ldc_core::Budget::time(std::time::Duration::ZERO),
        ..TransportOptions::default()
    };
    assert!(matches!(
        Transport::<2>::build(&smooth2, &none).unwrap_err(),
        FairError::Transport(TransportError::Budget { .. })
    ));
}
