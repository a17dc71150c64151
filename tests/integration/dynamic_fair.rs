//! The run-time fair curve of the facade (`ldcurves::dynamic`) against the
//! typed one: the erased metric forwards every method of `Metric`, so the
//! rows and the summaries are the same numbers, bit for bit; and its
//! errors name what was wrong.

use ldcurves::dynamic::{
    any_fairness_summary, metric_fairness_summary, AnyFairCurve, AnyFairError, AnyFairOptions,
    AnyMetric,
};
use ldcurves::fair::{fairness_summary, FairCurve, Fairness, SummaryOptions};
use ldcurves::metric::{Embedding, Metric, Space, Torus};
use ldcurves::Boundary;
use nalgebra::SVector;

/// Rows `(t, s, p, x)` of the typed curve at `rs`.
fn typed_rows<M, const D: usize, const E: usize>(c: &FairCurve<M, D>, rs: &[f64]) -> Vec<Vec<f64>>
where
    M: Metric<D> + Embedding<D, E> + Clone + Sync,
{
    c.samples_at(rs.to_vec())
        .map(|r| {
            let r = r.unwrap();
            let x: SVector<f64, E> = c.space().embed(&r.p);
            [
                vec![r.t, r.s],
                r.p.as_slice().to_vec(),
                x.as_slice().to_vec(),
            ]
            .concat()
        })
        .collect()
}

fn any_rows(c: &AnyFairCurve, rs: &[f64]) -> Vec<Vec<f64>> {
    let owned: Vec<f64> = rs.to_vec(); // the rows' iterator is 'static
    c.samples_at(Box::new(owned.into_iter()))
        .map(|r| {
            let r = r.unwrap();
            [vec![r.t, r.s], r.p, r.x].concat()
        })
        .collect()
}

#[test]
fn the_torus_rows_equal_the_typed_curves() {
    let space: Space = "torus:a=2,b=1".parse().unwrap();
    let rs: Vec<f64> = (0..40).map(|k| k as f64 * 0.37).collect();
    for fairness in [Fairness::Length, Fairness::Time] {
        let o = AnyFairOptions {
            fairness,
            start: Some(vec![0.1, 0.2]),
            ..AnyFairOptions::default()
        };
        let any = AnyFairCurve::of_space(&space, &o).unwrap();
        let torus = Torus::new(2.0, 1.0).unwrap();
        // without a direction, the facade takes the space's default
        let typed = FairCurve::builder(torus)
            .direction(torus.default_direction())
            .fairness(fairness)
            .start(SVector::from([0.1, 0.2]))
            .build()
            .unwrap();
        assert_eq!((any.dim(), any.embed_dim()), (2, 3));
        assert_eq!(any.solver_name(), typed.solver_name());
        assert_eq!(
            any.direction(),
            typed.cube_curve().direction().vector().as_slice()
        );
        assert_eq!(any_rows(&any, &rs), typed_rows::<_, 2, 3>(&typed, &rs));
    }
}

#[test]
fn the_summaries_equal_the_typed_ones() {
    let space: Space = "torus:a=2,b=1".parse().unwrap();
    let torus = Torus::new(2.0, 1.0).unwrap();
    let o = SummaryOptions::default();
    let any = any_fairness_summary(&space, Some(&[1.0, 0.7]), &o).unwrap();
    let typed = fairness_summary(&torus, &SVector::from([1.0, 0.7]), &o).unwrap();
    assert_eq!(any, typed);
    // a metric of the caller's own, erased
    let erased = metric_fairness_summary(&AnyMetric::<2>::new(torus), Some(&[1.0, 0.7]), &o);
    assert_eq!(erased.unwrap(), typed);
}

#[test]
fn the_cube_takes_its_rules() {
    let space: Space = "cube:d=3".parse().unwrap();
    let o = AnyFairOptions {
        cube_rules: Some(vec![Boundary::Reflect, Boundary::Wrap, Boundary::Reflect]),
        ..AnyFairOptions::default()
    };
    let c = AnyFairCurve::of_space(&space, &o).unwrap();
    assert_eq!(
        c.boundaries(),
        [Boundary::Reflect, Boundary::Wrap, Boundary::Reflect]
    );
    // the Euclidean cube: Riemannian arc length is cube arc length
    let r = c.params(2.5).unwrap();
    assert!(r.iter().all(|x| (0.0..=1.0).contains(x)));
}

#[test]
fn bad_input_is_named() {
    let torus: Space = "torus:a=2,b=1".parse().unwrap();
    let wrong = AnyFairOptions {
        direction: Some(vec![1.0, 0.5, 0.2]),
        ..AnyFairOptions::default()
    };
    let e = AnyFairCurve::of_space(&torus, &wrong).unwrap_err();
    assert!(
        matches!(
            e,
            AnyFairError::Length {
                what: "direction",
                got: 3,
                d: 2
            }
        ),
        "{e}"
    );
    let zero = AnyFairOptions {
        direction: Some(vec![1.0, 0.0]),
        ..AnyFairOptions::default()
    };
    let e = AnyFairCurve::of_space(&torus, &zero).unwrap_err();
    assert!(matches!(e, AnyFairError::Direction(_)), "{e}");
    let start = AnyFairOptions {
        start: Some(vec![0.5]),
        ..AnyFairOptions::default()
    };
    let e = AnyFairCurve::of_space(&torus, &start).unwrap_err();
    assert!(
        matches!(e, AnyFairError::Length { what: "start", .. }),
        "{e}"
    );
    let surface: Space = "cube-surface".parse().unwrap();
    let e = AnyFairCurve::of_space(&surface, &AnyFairOptions::default()).unwrap_err();
    assert!(matches!(e, AnyFairError::Rolled), "{e}");
    let e = any_fairness_summary(&surface, None, &SummaryOptions::default()).unwrap_err();
    assert!(matches!(e, AnyFairError::Rolled), "{e}");
}

/// The length fraction of the band `p2 <= 0.4` of `space`'s curve (fair,
/// or naive), from samples at equal Riemannian steps `ds = 0.02` over
/// length 2000.
fn band_fraction(space: &Space, naive: bool) -> f64 {
    let o = AnyFairOptions {
        direction: Some(vec![1.0, 3.0]),
        naive,
        ..AnyFairOptions::default()
    };
    let c = AnyFairCurve::of_space(space, &o).unwrap();
    let (ds, n) = (0.02, 100_000);
    let rs = (0..n).map(move |i| (i as f64 + 0.5) * ds);
    let (mut inside, mut total) = (0usize, 0usize);
    for r in c.samples_at(Box::new(rs)) {
        total += 1;
        inside += usize::from(r.unwrap().p[1] <= 0.4);
    }
    inside as f64 / total as f64
}

/// A space added to the catalogue (the cone frustum: its own file and one
/// catalogue line) has a fair curve through the run-time path with no
/// other code: the length fraction of a band along the slant is the
/// band's closed-form area share (docs/MATH.md section 5.6), and the naive
/// curve's is not. The tolerance is that of the other spaces' fairness
/// tests (fair_spaces.rs: `3e-3`, an order of magnitude above the observed
/// error, 1e-4 here); the naive curve is off by 3.3e-2 along this
/// direction (along the golden one the cone's naive curve is nearly fair:
/// its speed is nearly proportional to the radius).
#[test]
fn the_cone_is_fair_with_no_code_beyond_its_file() {
    let space: Space = "cone:r0=1,r1=0.4,h=0.8".parse().unwrap();
    let Space::Cone(cone) = space.clone() else {
        unreachable!("cone parses to Space::Cone");
    };
    let share = cone.band_share(0.0, 0.4);
    let fair = band_fraction(&space, false);
    assert!((fair - share).abs() < 3e-3, "{fair} vs {share}");
    let naive = band_fraction(&space, true);
    assert!((naive - share).abs() > 3e-2 / 2.0, "{naive} vs {share}");
}

// The budget of the build also bounds the length a curve accumulates (its
// cost grows with the length on a metric of several coordinates, arm3's):
// a length of 1e11 (hours of quadrature) stops at 0.2 s with the stopped
// error, and a short one inside the same budget is answered; lengths past
// 2^50, where positions lose their digits, are refused.
#[test]
fn the_budget_bounds_the_sampling() {
    let space: Space = "arm3".parse().unwrap();
    let opts = AnyFairOptions {
        naive: true,
        budget: ldcurves::Budget::seconds(0.2).unwrap(),
        ..AnyFairOptions::default()
    };
    let c = AnyFairCurve::of_space(&space, &opts).unwrap();
    assert_eq!(c.params(0.5).unwrap().len(), 3);
    let started = std::time::Instant::now();
    let e = c.params(1e11).unwrap_err();
    assert!(e.stopped(), "{e}");
    assert!(started.elapsed().as_secs_f64() < 30.0);
    let unlimited = AnyFairOptions {
        naive: true,
        ..AnyFairOptions::default()
    };
    let far = AnyFairCurve::of_space(&space, &unlimited).unwrap();
    assert!(!far.params(2e15).unwrap_err().stopped());
    let torus: Space = "torus".parse().unwrap();
    let t = AnyFairCurve::of_space(&torus, &AnyFairOptions::default()).unwrap();
    assert!(t.params(2e15).is_err() && t.params(1e6).is_ok());
}
