//! The speed profile: its limits on the output rows, closed forms, and
//! optimality against an independent discretised forward-backward pass.

use super::golden_billiard;
use ldc_mission::*;

const LIM: Limits = Limits {
    vmax: 1.0,
    amax: 0.5,
    alat: 0.5,
};

/// The limits on rows: curvature, lateral acceleration, and tangential
/// acceleration as the mean `dv/dt` between consecutive rows (a mean of
/// `a_t`, so bounded by its largest value).
fn check_rows(rows: &[Sample], r: f64, lim: &Limits) {
    for w in rows.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        assert!(b.t >= a.t && b.s >= a.s);
        if b.t > a.t + 1e-9 {
            let at = (b.v - a.v) / (b.t - a.t);
            assert!(at.abs() <= lim.amax + 1e-9, "a_t = {at} at s = {}", a.s);
        }
    }
    for q in rows {
        assert!(q.kappa.abs() <= 1.0 / r + 1e-12);
        assert!(
            q.v * q.v * q.kappa.abs() <= lim.alat + 1e-9,
            "v^2 kappa at s = {}",
            q.s
        );
        assert!(q.v <= lim.vmax + 1e-12);
    }
}

/// An independent forward-backward pass on a grid of step `h`: the limit
/// curve at the grid points, `q_{i+1} <= q_i + 2 a h` both ways, time by
/// `2 h / (v_i + v_{i+1})` (exact for linear `q`).
fn discrete_time(path: &DrivePath, lim: &Limits, h: f64) -> f64 {
    let n = (path.length / h).ceil() as usize;
    let h = path.length / n as f64;
    let mut q: Vec<f64> = (0..=n)
        .map(|i| {
            let (_, _, k) = path.pose(i as f64 * h);
            (lim.vmax * lim.vmax).min(lim.alat / k.abs())
        })
        .collect();
    q[0] = 0.0;
    q[n] = 0.0;
    for i in 1..=n {
        q[i] = q[i].min(q[i - 1] + 2.0 * lim.amax * h);
    }
    for i in (0..n).rev() {
        q[i] = q[i].min(q[i + 1] + 2.0 * lim.amax * h);
    }
    (0..n)
        .map(|i| 2.0 * h / (q[i].sqrt() + q[i + 1].sqrt()))
        .sum()
}

#[test]
fn straight_lines_follow_the_trapezoid_and_the_triangle() {
    let shape = TurnShape {
        radius: 1.0,
        sigma: None,
    };
    // long: T = L / vmax + vmax / amax
    let p = drive(&[[0.0, 0.0], [5.0, 0.0]], &shape).unwrap();
    let t = speed_profile(&p, &LIM).unwrap().total_time;
    assert!((t - (5.0 + 2.0)).abs() < 1e-12, "{t}");
    // short (L < vmax^2 / amax): T = 2 sqrt(L / amax)
    let p = drive(&[[0.0, 0.0], [1.0, 0.0]], &shape).unwrap();
    let t = speed_profile(&p, &LIM).unwrap().total_time;
    assert!((t - 2.0 * 2f64.sqrt()).abs() < 1e-12, "{t}");
}

#[test]
fn limits_hold_on_the_rows_of_fillets_and_cc_turns() {
    let v = golden_billiard(60.0, 10.0);
    for sigma in [None, Some(5.0), Some(20.0)] {
        let shape = TurnShape { radius: 0.4, sigma };
        let path = drive(&v, &shape).unwrap();
        let prof = speed_profile(&path, &LIM).unwrap();
        check_rows(&prof.rows_by_length(&path, Some(0.05), 0.02), 0.4, &LIM);
        check_rows(&prof.rows_by_time(&path, 0.1), 0.4, &LIM);
        // the law's own acceleration inside every span
        for (k, sp) in prof.spans.iter().enumerate() {
            for f in [0.0, 0.5, 1.0] {
                let u = sp.u0 + f * (sp.u1 - sp.u0);
                assert!(prof.accel(k, u).abs() <= LIM.amax * (1.0 + 1e-9));
            }
        }
        // time at the rows is the inverse of the time-resampled rows
        let rows = prof.rows_by_length(&path, None, 0.1);
        for r in rows.iter().step_by(7) {
            let back = prof.at_time(&path, r.t);
            assert!(
                (back.s - r.s).abs() < 1e-9 * (1.0 + r.s),
                "{} {}",
                back.s,
                r.s
            );
        }
    }
}

#[test]
fn profile_is_optimal_against_a_fine_discrete_pass() {
    // a short CC path (a few turns), a grid of 1e-5: the discrete pass's
    // error is O(h) at the few switches of the envelope, ~1e-8 of the time
    let v = golden_billiard(25.0, 10.0);
    for sigma in [None, Some(5.0)] {
        let path = drive(&v, &TurnShape { radius: 0.4, sigma }).unwrap();
        let exact = speed_profile(&path, &LIM).unwrap().total_time;
        let fine = discrete_time(&path, &LIM, 1e-5);
        assert!(
            ((exact - fine) / exact).abs() < 1e-6,
            "{sigma:?}: exact {exact} grid {fine}"
        );
    }
}

#[test]
fn bad_limits_are_refused() {
    let p = drive(
        &[[0.0, 0.0], [1.0, 0.0]],
        &TurnShape {
            radius: 1.0,
            sigma: None,
        },
    )
    .unwrap();
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(speed_profile(&p, &Limits { vmax: bad, ..LIM }).is_err());
        assert!(speed_profile(&p, &Limits { amax: bad, ..LIM }).is_err());
        assert!(speed_profile(&p, &Limits { alat: bad, ..LIM }).is_err());
    }
}

// The jerk-limited profile on a long straight line is the time-optimal
// double-S move, T = L / vmax + vmax / amax + amax / J (when vmax J >=
// amax^2 and the cruise lasts longer than amax / J; Biagiotti and
// Melchiorri 2008, section 3.4): the construction is exact there.
#[test]
fn jerk_limited_line_is_the_double_s_move() {
    let p = drive(
        &[[0.0, 0.0], [5.0, 0.0]],
        &TurnShape {
            radius: 1.0,
            sigma: None,
        },
    )
    .unwrap();
    let j = jerk_profile(&p, &LIM, 1.0).unwrap();
    assert!(
        (j.total_time - (5.0 + 2.0 + 0.5)).abs() < 1e-12,
        "{}",
        j.total_time
    );
    assert!((j.window - 0.5).abs() < 1e-15);
    let (s, v, a, _) = j.state(&p, j.total_time);
    assert!((s - 5.0).abs() < 1e-12 && v == 0.0 && a.abs() < 1e-12);
}

// Every limit on fine rows of fillets and CC turns: speed, lateral and
// tangential acceleration (mean dv/dt between rows), jerk (second
// differences of v, a mean of the jerk), rest at both ends, the position
// the integral of the speed (Simpson on each step), and the time between
// the acceleration-only optimum (a lower bound) and that plus the window.
#[test]
fn jerk_limited_profile_respects_every_limit() {
    let v = golden_billiard(40.0, 10.0);
    let jerk = 0.8;
    for sigma in [None, Some(5.0)] {
        let path = drive(&v, &TurnShape { radius: 0.4, sigma }).unwrap();
        let j = jerk_profile(&path, &LIM, jerk).unwrap();
        let h = 0.01;
        let rows = j.rows_by_time(&path, h);
        check_rows(&rows, 0.4, &LIM);
        let (first, last) = (rows[0], rows[rows.len() - 1]);
        assert!(first.v == 0.0 && first.s == 0.0 && last.v == 0.0);
        assert!((last.s - path.length).abs() < 1e-9 * path.length);
        for w in rows.windows(3) {
            if (w[2].t - w[1].t - h).abs() < 1e-12 && (w[1].t - w[0].t - h).abs() < 1e-12 {
                let jt = (w[2].v - 2.0 * w[1].v + w[0].v) / (h * h);
                assert!(
                    jt.abs() <= jerk * (1.0 + 1e-6) + 1e-6,
                    "jerk {jt} at t = {}",
                    w[1].t
                );
            }
        }
        for w in rows.windows(2) {
            let dt = w[1].t - w[0].t;
            let mid = j.at_time(&path, 0.5 * (w[0].t + w[1].t)).v;
            let simpson = dt / 6.0 * (w[0].v + 4.0 * mid + w[1].v);
            assert!(((w[1].s - w[0].s) - simpson).abs() < 1e-6, "t = {}", w[0].t);
            let (_, _, a, jt) = j.state(&path, w[0].t);
            assert!(a.abs() <= LIM.amax + 1e-9 && jt.abs() <= jerk + 1e-9);
        }
        let best = speed_profile(&path, &LIM).unwrap().total_time;
        assert!(j.total_time >= best && j.total_time <= j.base.total_time + j.window + 1e-9);
    }
    // a very large jerk limit gives back the acceleration-limited optimum
    // (fillets: every piece is flat, so the caps erode by vmax amax / J only)
    let path = drive(
        &v,
        &TurnShape {
            radius: 0.4,
            sigma: None,
        },
    )
    .unwrap();
    let best = speed_profile(&path, &LIM).unwrap().total_time;
    let j = jerk_profile(&path, &LIM, 1e7).unwrap();
    assert!(
        (j.total_time - best).abs() < 1e-5 * best,
        "{} {best}",
        j.total_time
    );
    assert!(jerk_profile(&path, &LIM, 0.0).is_err());
    assert!(jerk_profile(&path, &LIM, f64::NAN).is_err());
}
