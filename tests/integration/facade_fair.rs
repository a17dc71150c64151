//! The facade's fair curves through its public API: the builders, the
//! rolled cube surface, the odometer and the fairness summary (these were
//! unit tests of `ldcurves::fair`; here they compile once with the other
//! integration tests instead of into a second build of the facade).

mod builders {
    use ldcurves::cube::Direction;
    use ldcurves::fair::*;
    use ldcurves::metric::{Arm3, Boundary, Metric, Terrain, Torus};
    use nalgebra::SVector;

    // The rolled curve takes a direction and a start by name. Before the
    // first grid line the cube stands on face 4 and the contact point is the
    // plane point start + s unit(direction) (computed here independently);
    // with start and direction swapped the curve is a different one.
    #[test]
    fn rolled_curve_direction_and_start_are_not_swapped() {
        let (start, dir): ([f64; 2], [f64; 2]) = ([0.1, 0.7], [1.0, 0.2]);
        let n = dir[0].hypot(dir[1]);
        let mut c = RolledCurve::builder()
            .direction(dir)
            .start(start)
            .build()
            .unwrap();
        for s in [0.0, 0.2, 0.5, 0.8] {
            let p = c.next_point(s).unwrap();
            assert_eq!((p.face, p.cell), (4, [0, 0]));
            let want = [start[0] + s * dir[0] / n, start[1] + s * dir[1] / n, 0.0];
            for i in 0..3 {
                assert!(
                    (p.point[i] - want[i]).abs() < 1e-12,
                    "s {s}: {p:?} vs {want:?}"
                );
            }
        }
        // After the first crossing (x = 1 at s = 0.9 n) the cube has rolled
        // over the edge x = 1 onto face 1 (x = 1 of the body).
        let p = c.next_point(0.95 * n).unwrap();
        assert_eq!((p.face, p.cell), (1, [1, 0]));
        // Swapped, the start (1, 0.2) lies on the edge and the curve differs.
        let mut w = RolledCurve::builder()
            .direction(start)
            .start(dir)
            .build()
            .unwrap();
        let q = w.next_point(0.5).unwrap();
        let mut c = RolledCurve::builder()
            .direction(dir)
            .start(start)
            .build()
            .unwrap();
        assert!((c.next_point(0.5).unwrap().point[0] - q.point[0]).abs() > 0.1);
        assert!(RolledCurve::builder().start([1.5, 0.0]).build().is_err());
        assert!(RolledCurve::builder()
            .direction([0.0, 0.0])
            .build()
            .is_err());
    }

    // The builder's defaults and options: golden direction, origin, fair;
    // a start point is honoured; naive skips the solve.
    #[test]
    fn builder_defaults_and_options() {
        let c = FairCurve::builder(Torus::default()).build().unwrap();
        assert_eq!(
            c.cube_curve().direction().vector(),
            Direction::<2>::golden().vector()
        );
        assert!(c.reparam().is_some() && c.axis() == 1);
        assert_eq!(c.cube_curve().rules(), &[Boundary::Wrap; 2]);
        let p = c.params(0.0).unwrap();
        assert!(p.norm() < 1e-12, "{p}");
        let start = SVector::from([0.3, 0.6]);
        let c = FairCurve::builder(Torus::default())
            .direction(SVector::from([1.0, 0.3]))
            .start(start)
            .build()
            .unwrap();
        assert!((c.params(0.0).unwrap() - start).norm() < 1e-12);
        let n = FairCurve::builder(Torus::default())
            .start(start)
            .naive(true)
            .build()
            .unwrap();
        assert!(n.reparam().is_none());
        assert!((n.params_at_cube_arc(0.0) - start).norm() < 1e-15);
        // too steep along the reparametrised axis: the solve's typed error
        let e = FairCurve::builder(Torus::default())
            .direction(SVector::from([1.0, 1.5]))
            .build()
            .unwrap_err();
        assert!(
            matches!(e, FairCurveError::Fair(FairError::Infeasible { .. })),
            "{e}"
        );
        assert!(FairCurve::builder(Torus::default())
            .start(SVector::from([0.3, 1.2]))
            .build()
            .is_err());
        assert!(c.midpoint_samples(3, 0.0).is_err());
        assert_eq!(c.midpoint_samples(3, 0.1).unwrap().len(), 3);
    }

    // The speed along the curve: the derivative of the Riemannian length
    // (central differences of the exact length table) and, for the naive
    // curve, the closed form sqrt(a^T g a) of the unit direction.
    #[test]
    fn speed_is_the_derivative_of_the_length() {
        for naive in [false, true] {
            let c = FairCurve::builder(Torus::default())
                .naive(naive)
                .build()
                .unwrap();
            for s in [0.3, 7.1, 123.4] {
                let h = 1e-5;
                let fd = (c.length_at_cube_arc(s + h).unwrap()
                    - c.length_at_cube_arc(s - h).unwrap())
                    / (2.0 * h);
                let v = c.speed_at_cube_arc(s);
                assert!(
                    (v - fd).abs() < 1e-6 * v,
                    "naive {naive}, s {s}: {v} vs {fd}"
                );
                if naive {
                    let u = c.cube_curve().unit_direction();
                    let want = c.space().speed(&c.params_at_cube_arc(s), &u);
                    assert!((v - want).abs() < 1e-12 * want);
                }
            }
        }
    }

    // Metrics that depend on several coordinates: the one-coordinate solver
    // is a typed error; the naive curve and the time-fair curve exist.
    #[test]
    fn several_coordinates_are_a_typed_error() {
        let e = FairCurve::builder(Arm3::default())
            .solver(Solver::OneCoordinate)
            .build()
            .unwrap_err();
        assert!(
            matches!(e, FairCurveError::SeveralCoordinates { .. }),
            "{e}"
        );
        let msg = e.to_string();
        assert!(
            msg.contains("arm3") && msg.contains("7.2") && msg.contains("7.1"),
            "{msg}"
        );
        // a flat terrain is constant: the one-coordinate curve exists
        assert!(FairCurve::builder(Terrain::new(0.0).unwrap())
            .build()
            .is_ok());
        // a density without time fairness is refused
        let g = DensityGrid::new(vec![2, 1], vec![1.0, 2.0]).unwrap();
        assert!(matches!(
            FairCurve::builder(Torus::default()).density(g).build(),
            Err(FairCurveError::Option { .. })
        ));
    }

    // The naive curve on terrain has no folded table: its accumulated length
    // is the integral of the speed (finite differences of the length), and
    // samples at equal length are where the length says.
    #[test]
    fn accumulated_length_of_a_naive_terrain_curve() {
        let c = FairCurve::builder(Terrain::new(0.2).unwrap())
            .naive(true)
            .build()
            .unwrap();
        assert_eq!(c.solver_name(), "none");
        for s in [0.3, 5.1] {
            let h = 1e-4;
            let fd = (c.length_at_cube_arc(s + h).unwrap() - c.length_at_cube_arc(s - h).unwrap())
                / (2.0 * h);
            assert!((fd - c.speed_at_cube_arc(s)).abs() < 1e-6, "{s}");
        }
        let rows: Vec<Sample<2>> = c.samples(0.5, 3.0).unwrap().map(|r| r.unwrap()).collect();
        assert_eq!(rows.len(), 7);
        for r in &rows {
            assert!(
                (c.length_at_cube_arc(r.t).unwrap() - r.s).abs() < 1e-10,
                "{r:?}"
            );
            assert!((c.params(r.s).unwrap() - r.p).norm() < 1e-9);
        }
    }

    // Time-fair on terrain: rows at equal time, their length is accumulated,
    // the map is the transport (density times det DT = 1) and the time
    // shares of bands follow the area shares.
    #[test]
    fn time_fair_terrain() {
        let ter = Terrain::new(0.08).unwrap();
        let c = FairCurve::builder(ter)
            .fairness(Fairness::Time)
            .build()
            .unwrap();
        assert_eq!(
            (c.fairness(), c.solver_name()),
            (Fairness::Time, "transport")
        );
        let rows: Vec<Sample<2>> = c.samples(0.25, 2.0).unwrap().map(|r| r.unwrap()).collect();
        for (k, r) in rows.iter().enumerate() {
            assert!((r.t - 0.25 * k as f64).abs() < 1e-15);
            assert!((c.length_at_cube_arc(r.t).unwrap() - r.s).abs() < 1e-10);
        }
        let t = c.transport().unwrap();
        let y = SVector::from([0.3, 0.7]);
        let u = t.map(&y).unwrap();
        let rho = ter.volume_density(&u) / t.mass();
        assert!((rho * t.det_jacobian(&y).unwrap() - 1.0).abs() < 1e-8);
        let samples = c.midpoint_samples(40_000, 0.01).unwrap();
        let bands = ldcurves::fair::measure::Region::bands(0, 3).unwrap();
        let cmp =
            ldcurves::fair::measure::compare(&ter, &samples, &bands, &Default::default()).unwrap();
        assert!(cmp.worst().error < 5e-3, "{:?}", cmp.worst());
        let r = c.fairness_report(50.0, 5000).unwrap();
        assert!(r.speed.efficiency > 0.5 && r.speed.efficiency <= 1.0);
        assert!((r.speed.efficiency - r.speed.mean / r.speed.max).abs() < 1e-15);
        assert_eq!(r.solver, "transport");
    }
}

mod summary {
    use ldcurves::fair::*;
    use ldcurves::metric::{Boundary, Dependence, Euclidean, Metric};
    use nalgebra::SMatrix;
    use nalgebra::SVector;
    use serde_json::{json, Value};

    /// The flat cube, declared to depend on its last axis (true: it depends
    /// on none; the axis a constant metric is reparametrised along), so the
    /// summary takes the long way: Q on every grid point.
    #[derive(Clone)]
    struct LongWay<const D: usize>(Euclidean<D>);

    impl<const D: usize> Metric<D> for LongWay<D> {
        fn tensor(&self, u: &SVector<f64, D>) -> SMatrix<f64, D, D> {
            self.0.tensor(u)
        }
        fn boundaries(&self) -> [Boundary; D] {
            self.0.boundaries()
        }
        fn dependence(&self) -> Dependence {
            Dependence::One(D - 1)
        }
        fn describe(&self) -> String {
            self.0.describe()
        }
    }

    /// The summary as `ldc fairness` prints it.
    fn summary<M: Metric<D> + Clone + Sync, const D: usize>(m: &M) -> Value {
        let a = m.default_direction();
        let s = fairness_summary(m, &a, &SummaryOptions::default()).unwrap();
        serde_json::to_value(s).unwrap()
    }

    /// Every number of `short` within `tol` (relative to 1 or the value) of
    /// the same number of `long`, arrays element by element.
    fn close(short: &Value, long: &Value, tol: f64, key: &str) {
        match (short, long) {
            (Value::Array(s), Value::Array(l)) => {
                assert_eq!(s.len(), l.len(), "{key}");
                for (s, l) in s.iter().zip(l) {
                    close(s, l, tol, key);
                }
            }
            (Value::Number(s), Value::Number(l)) => {
                let (s, l) = (s.as_f64().unwrap(), l.as_f64().unwrap());
                assert!((s - l).abs() <= tol * l.abs().max(1.0), "{key}: {s} vs {l}");
            }
            (s, l) => assert_eq!(s, l, "{key}"),
        }
    }

    // A constant metric's report (declared Constant: Q at one point, the
    // coefficients of the solver's quadratic computed once) is the long
    // way's (declared One: Q on the (n + 1)^3 grid, the coefficients at
    // every quadrature node) up to the solver's accuracy: about 1e-13
    // observed, 1e-10 asked of it (docs/MATH.md section 4.3). At q_min,
    // K = q_min^2 P D - C is zero in exact arithmetic and a few ulps of C
    // after rounding, so either's W(q_min) = sqrt(K / A) is at most
    // ~sqrt(4 eps) ~ 3e-8 (here A = C within a factor 3), and the feasible
    // ratio |a_k| / W(q_min) / |a_others| above 1e7 or unbounded.
    #[test]
    fn a_flat_cube_short_circuits_to_the_long_way() {
        let cube = Euclidean::<3>::new([Boundary::Wrap; 3]);
        let (short, long) = (summary(&cube), summary(&LongWay(cube)));
        let (short, long) = (short.as_object().unwrap(), long.as_object().unwrap());
        assert_eq!(
            short.keys().collect::<Vec<_>>(),
            long.keys().collect::<Vec<_>>()
        );
        for (key, l) in long {
            match key.as_str() {
                "w_qmin" => {
                    assert!(l.as_f64().unwrap() < 1e-7 && short[key].as_f64().unwrap() < 1e-7)
                }
                "max_feasible_ratio" => {
                    for r in [l, &short[key]] {
                        assert!(r.as_f64().is_none_or(|r| r > 1e7), "{r}");
                    }
                }
                _ => close(&short[key], l, 1e-10, key),
            }
        }
        assert_eq!(short["naive_q_ratio"], json!(1.0));
        // the identity map, to the tables' accuracy (1e-14 asked)
        for hw in short["h"].as_array().unwrap() {
            let (w, h) = (hw[0].as_f64().unwrap(), hw[1].as_f64().unwrap());
            assert!((h - w).abs() < 1e-12, "h({w}) = {h}");
        }
        assert_eq!(short["axis"], json!(2));
    }

    // The time-fair report of a flat space: its speed profile is one
    // sample; the long way's 20000 samples are all equal, their mean within
    // rounding of the sum (20000 additions: < 1e-11 relative).
    #[test]
    fn a_flat_cube_time_report_is_one_speed() {
        let cube = Euclidean::<3>::new([Boundary::Reflect; 3]);
        let opts = SummaryOptions {
            fairness: Fairness::Time,
            ..SummaryOptions::default()
        };
        let a = cube.default_direction();
        let report = |m: &dyn Fn() -> FairnessSummary| serde_json::to_value(m()).unwrap();
        let short = report(&|| fairness_summary(&cube, &a, &opts).unwrap());
        let long = report(&|| fairness_summary(&LongWay(cube), &a, &opts).unwrap());
        for (key, l) in long.as_object().unwrap() {
            close(&short[key], l, 1e-11, key);
        }
        // g = I and the identity map: the cube curve's unit speed
        assert!((short["mean_speed"].as_f64().unwrap() - 1.0).abs() < 1e-15);
        assert_eq!(short["efficiency"], json!(1.0));
    }

    // The flat cube in 16 dimensions: Q = |a| / prod |a_i| (eq. 27 with
    // g = I) everywhere, and h the identity.
    #[test]
    fn a_flat_cube_in_16_dimensions_is_the_identity() {
        let cube = Euclidean::<16>::new([Boundary::Wrap; 16]);
        let r = summary(&cube);
        let a = cube.default_direction();
        let q = a.norm() / a.iter().map(|x| x.abs()).product::<f64>();
        for key in ["q", "naive_q_min", "naive_q_max"] {
            let v = r[key].as_f64().unwrap();
            assert!((v - q).abs() <= 1e-12 * q, "{key}: {v} vs {q}");
        }
        for row in r["h"].as_array().unwrap() {
            let (w, h) = (row[0].as_f64().unwrap(), row[1].as_f64().unwrap());
            assert!((h - w).abs() < 1e-12, "h({w}) = {h}");
        }
    }
}

mod odometer {
    use ldcurves::fair::*;

    // Against closed forms: v = 2 + sin(3t) integrates to
    // 2t + (1 - cos 3t) / 3; the inverse is checked by the forward map.
    #[test]
    fn length_and_time_against_the_closed_form() {
        let exact = |t: f64| 2.0 * t + (1.0 - (3.0 * t).cos()) / 3.0;
        let mut o = Odometer::new(|t: f64| 2.0 + (3.0 * t).sin());
        for t in [0.0, 0.01, 0.4, 3.7, 50.123] {
            let s = o.length_at(t).unwrap();
            assert!((s - exact(t)).abs() < 1e-11 * (1.0 + s), "{t}: {s}");
        }
        // backwards restarts from 0
        assert!((o.length_at(1.0).unwrap() - exact(1.0)).abs() < 1e-12);
        for r in [0.0, 0.5, 7.25, 99.0] {
            let t = o.time_at(r).unwrap();
            assert!((exact(t) - r).abs() < 1e-11 * (1.0 + r), "{r}: {t}");
        }
        let mut still = Odometer::new(|_t: f64| 0.0);
        assert_eq!(still.time_at(1.0), Err(OdometerError::Stalled { r: 1.0 }));
    }

    // A spent budget stops a long accumulation at the first look, and the
    // same query without a meter runs on.
    #[test]
    fn a_spent_budget_stops_the_accumulation() {
        let spent = ldcurves::Budget::time(std::time::Duration::ZERO).start();
        let mut o = Odometer::new(|_t: f64| 1.0).with_meter(Some(spent));
        assert!(matches!(
            o.length_at(1e9),
            Err(OdometerError::Stopped {
                stop: ldcurves::Stop::Time,
                ..
            })
        ));
        assert!(matches!(o.time_at(1e9), Err(OdometerError::Stopped { .. })));
        let mut free = Odometer::new(|_t: f64| 1.0);
        assert!((free.length_at(100.0).unwrap() - 100.0).abs() < 1e-9);
    }
}
