//! The turn that replaces one corner (docs/missions.md sections 2 and 3):
//! a circular fillet of radius `R`, or a continuous-curvature (CC) turn of
//! two clothoids of curvature rate `sigma` around a circular arc of radius
//! `R` (two clothoids alone when the deflection is too small for the arc),
//! symmetric about the corner's bisector.
//!
//! In the corner's local frame (arrival along `+x`, turning left by the
//! deflection `theta`, `0 < theta < pi`) the turn starts on the arrival
//! segment at distance `T` (the tangent length) before the vertex and ends
//! on the departure segment at `T` after it; its apex, half-way along it,
//! lies on the bisector, `standoff` from the vertex.

use crate::geom::Piece;

/// The shape of every turn: the radius and, for CC turns, the curvature rate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TurnShape {
    /// Minimum turning radius `R` (> 0): the largest curvature is `1/R`.
    pub radius: f64,
    /// Curvature rate `sigma` of clothoid transitions (> 0), or `None`
    /// for circular fillets (a jump of curvature at each end).
    pub sigma: Option<f64>,
}

/// A turn in the local frame of its corner.
#[derive(Clone, Debug, PartialEq)]
pub struct LocalTurn {
    /// Distance from the vertex to the turn's start (and end) along the segments.
    pub tangent: f64,
    /// Distance from the vertex to the turn's apex.
    pub standoff: f64,
    /// `(kappa0, sigma, length)` of the turn's pieces for a left turn.
    pub pieces: Vec<(f64, f64, f64)>,
}

impl TurnShape {
    /// The turn of deflection `theta` in `(0, pi)`.
    ///
    /// Circular (docs/missions.md eq. 2.1): `T = R tan(theta/2)`, standoff
    /// `R (1/cos(theta/2) - 1) = R (1/sin(beta/2) - 1)` with `beta = pi - theta`
    /// the angle between the segments. CC (eq. 3.2): each clothoid turns by
    /// `delta = 1/(2 sigma R^2)`; if `2 delta <= theta` the arc turns the
    /// rest, otherwise the clothoids meet at the peak curvature
    /// `sqrt(sigma theta)`; `T` and the standoff follow from the end point
    /// and the apex of the turn started at the origin.
    pub fn local(&self, theta: f64) -> LocalTurn {
        let r = self.radius;
        let half = 0.5 * theta;
        let Some(sigma) = self.sigma else {
            return LocalTurn {
                tangent: r * half.tan(),
                standoff: r * (1.0 / half.cos() - 1.0),
                pieces: vec![(1.0 / r, 0.0, r * theta)],
            };
        };
        let kmax = 1.0 / r;
        let delta = 0.5 * kmax * kmax / sigma;
        let pieces = if 2.0 * delta <= theta {
            let ls = kmax / sigma;
            vec![
                (0.0, sigma, ls),
                (kmax, 0.0, (theta - 2.0 * delta) / kmax),
                (kmax, -sigma, ls),
            ]
        } else {
            let kp = (sigma * theta).sqrt();
            let ls = kp / sigma;
            vec![(0.0, sigma, ls), (kp, -sigma, ls)]
        };
        let (end, apex) = walk(&pieces);
        let tangent = end[0].hypot(end[1]) / (2.0 * half.cos());
        let standoff = (apex[0] - tangent).hypot(apex[1]);
        LocalTurn {
            tangent,
            standoff,
            pieces,
        }
    }
}

/// End point and mid-length point of `pieces` started at the origin
/// heading `+x`.
fn walk(pieces: &[(f64, f64, f64)]) -> ([f64; 2], [f64; 2]) {
    let total: f64 = pieces.iter().map(|p| p.2).sum();
    let mut at = Piece::line([0.0, 0.0], 0.0, 0.0);
    let (mut s, mut apex) = (0.0, [0.0, 0.0]);
    for &(k, sg, l) in pieces {
        at = Piece {
            kappa: k,
            sigma: sg,
            length: l,
            ..at
        };
        if s <= 0.5 * total && 0.5 * total <= s + l {
            apex = at.point_at(0.5 * total - s);
        }
        let (end, heading) = (at.end(), at.heading_at(l));
        at.start = end;
        at.heading = heading;
        s += l;
    }
    (at.start, apex)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cc_turn_tends_to_the_fillet_as_sigma_grows() {
        // sigma -> infinity: clothoids of length 1/(sigma R) vanish
        let theta = 2.0;
        let c = TurnShape {
            radius: 0.5,
            sigma: None,
        }
        .local(theta);
        let cc = TurnShape {
            radius: 0.5,
            sigma: Some(1e7),
        }
        .local(theta);
        // the tangent length grows by about half a clothoid's length (1e-7 scale)
        assert!((cc.tangent - c.tangent).abs() < 1e-6 && cc.tangent > c.tangent);
        assert!((cc.standoff - c.standoff).abs() < 1e-6);
    }

    #[test]
    fn two_clothoid_turn_matches_its_peak_curvature() {
        // small deflection: pure clothoids, peak sqrt(sigma theta) < 1/R
        let t = TurnShape {
            radius: 1.0,
            sigma: Some(1.0),
        }
        .local(0.3);
        assert_eq!(t.pieces.len(), 2);
        assert!((t.pieces[1].0 - 0.3f64.sqrt()).abs() < 1e-15);
        // the heading change of the two pieces is the deflection
        let turned: f64 = t.pieces.iter().map(|p| p.2 * (p.0 + 0.5 * p.1 * p.2)).sum();
        assert!((turned - 0.3).abs() < 1e-15);
    }
}
