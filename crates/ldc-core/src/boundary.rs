//! The per-axis boundary rule: what a curve does at the walls `0` and `1` of
//! one normalised axis, and equally what the axis *is* (an angle that closes
//! up, or an interval with walls). Unit-cube curves and metrics share this
//! one type (docs/MATH.md sections 1 and 3).

use std::fmt;
use std::str::FromStr;

/// How one normalised axis `[0, 1]` closes up, and what a curve does there.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Boundary {
    /// The axis is periodic (an angle: `0` and `1` are the same point). A
    /// curve leaves through one wall and re-enters through the opposite one
    /// (`x_i = frac(y_i)`).
    Wrap,
    /// The axis is an interval with walls at `0` and `1`. A curve bounces
    /// like a billiard ball (`x_i = tri(y_i) = 1 - |1 - (y_i mod 2)|`; the
    /// unfolded period is 2).
    Reflect,
}

/// The names [`Boundary::from_str`] accepts, for messages.
pub const BOUNDARY_NAMES: &str = "wrap (or w, periodic), reflect (or r, mirror, bounded)";

/// A boundary rule name that is not one of [`BOUNDARY_NAMES`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("`{given}` is not a boundary rule: valid rules are {BOUNDARY_NAMES} (any case)")]
pub struct BoundaryParseError {
    /// What was given.
    pub given: String,
}

impl Boundary {
    /// Period of the unfolded coordinate: 1 for wrap, 2 for reflect.
    pub fn period(self) -> f64 {
        match self {
            Boundary::Wrap => 1.0,
            Boundary::Reflect => 2.0,
        }
    }

    /// `"wrap"` or `"reflect"` (what [`fmt::Display`] prints and
    /// [`Boundary::from_str`] reads back).
    pub fn name(self) -> &'static str {
        match self {
            Boundary::Wrap => "wrap",
            Boundary::Reflect => "reflect",
        }
    }

    /// Fold an unfolded coordinate `t` into `[0, 1]` by this rule (plain
    /// `f64`; the cube curves use a digit-preserving version of the same map).
    pub fn fold(self, t: f64) -> f64 {
        match self {
            Boundary::Wrap => t - t.floor(),
            Boundary::Reflect => {
                let m = t.rem_euclid(2.0);
                1.0 - (1.0 - m).abs()
            }
        }
    }
}

impl fmt::Display for Boundary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Boundary {
    type Err = BoundaryParseError;

    /// `wrap` / `reflect` and their aliases, case-insensitively, surrounding
    /// blanks ignored.
    fn from_str(s: &str) -> Result<Self, BoundaryParseError> {
        match s.trim().to_ascii_lowercase().as_str() {
            "wrap" | "w" | "periodic" => Ok(Boundary::Wrap),
            "reflect" | "r" | "mirror" | "bounded" => Ok(Boundary::Reflect),
            _ => Err(BoundaryParseError {
                given: s.to_string(),
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_any_case_and_round_trip() {
        for (s, b) in [
            ("wrap", Boundary::Wrap),
            (" Wrap ", Boundary::Wrap),
            ("PERIODIC", Boundary::Wrap),
            ("W", Boundary::Wrap),
            ("Reflect", Boundary::Reflect),
            ("mirror", Boundary::Reflect),
            ("Bounded", Boundary::Reflect),
            ("r", Boundary::Reflect),
        ] {
            assert_eq!(s.parse::<Boundary>(), Ok(b), "{s}");
        }
        for b in [Boundary::Wrap, Boundary::Reflect] {
            assert_eq!(b.to_string().parse::<Boundary>(), Ok(b));
        }
        let e = "bounce".parse::<Boundary>().unwrap_err().to_string();
        assert!(e.contains("bounce") && e.contains("wrap") && e.contains("reflect"));
    }

    #[test]
    fn fold_matches_the_definitions() {
        // wrap: frac; reflect: the triangle wave of period 2.
        for (t, w, r) in [
            (0.25, 0.25, 0.25),
            (1.25, 0.25, 0.75),
            (2.5, 0.5, 0.5),
            (-0.25, 0.75, 0.25),
            (3.0, 0.0, 1.0),
        ] {
            assert!((Boundary::Wrap.fold(t) - w).abs() < 1e-15, "{t}");
            assert!((Boundary::Reflect.fold(t) - r).abs() < 1e-15, "{t}");
        }
        assert!((Boundary::Wrap.period() - 1.0).abs() < 1e-300);
        assert!((Boundary::Reflect.period() - 2.0).abs() < 1e-300);
    }
}
