//! Argument pieces shared by several subcommands: the space, the domain,
//! directions, lists of numbers, threads and time budgets. Every subcommand
//! takes them from here, so one flag means one thing everywhere.
//!
//! A floor plan is named `grid:FILE` (a text grid, a PGM image or a ROS
//! map_server YAML, see [`crate::floor`]): it is not a metric space, so the
//! prefix is recognised here, before the one parser of spaces
//! ([`ldcurves::metric::Space`]) sees the text.

use crate::CliError;
use ldcurves::cube::{Direction, DirectionFamily};
use ldcurves::metric::Space;
use ldcurves::{Budget, Par};
use nalgebra::SVector;
use std::fmt;
use std::path::PathBuf;

/// Parse `--space` with the library's one parser of space specifications
/// (`NAME[:key=value,...]`, see `ldc spaces`).
pub fn parse_space(text: &str) -> Result<Space, String> {
    text.parse::<Space>().map_err(|e| e.to_string())
}

/// The prefix of a floor-plan file in `--space` and `--domain`.
pub const GRID_PREFIX: &str = "grid:";

/// The file of `grid:FILE`, if `text` has the prefix.
fn grid_file(text: &str) -> Option<Result<PathBuf, String>> {
    text.strip_prefix(GRID_PREFIX).map(|f| {
        if f.is_empty() {
            Err("grid: needs a map file, e.g. grid:docs/maps/l-room.txt".to_string())
        } else {
            Ok(PathBuf::from(f))
        }
    })
}

/// `--space`: a space of the catalogue or a floor plan.
#[derive(Clone, Debug, PartialEq)]
pub enum SpaceArg {
    /// A space of `ldc spaces`.
    Metric(Space),
    /// The free space of the floor plan in this file.
    Grid(PathBuf),
}

impl fmt::Display for SpaceArg {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SpaceArg::Metric(s) => s.fmt(f),
            SpaceArg::Grid(p) => write!(f, "{GRID_PREFIX}{}", p.display()),
        }
    }
}

/// Parse `--space`: `grid:FILE`, or a space specification for
/// [`parse_space`].
pub fn parse_space_arg(text: &str) -> Result<SpaceArg, String> {
    match grid_file(text) {
        Some(f) => f.map(SpaceArg::Grid),
        None => parse_space(text).map(SpaceArg::Metric),
    }
}

/// `--domain`: where a path lives, for the subcommands that measure or
/// plan paths.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DomainArg {
    /// The unit square (cube).
    Unit,
    /// The free space of the floor plan in this file.
    Grid(PathBuf),
}

impl fmt::Display for DomainArg {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DomainArg::Unit => write!(f, "unit"),
            DomainArg::Grid(p) => write!(f, "{GRID_PREFIX}{}", p.display()),
        }
    }
}

/// Parse `--domain`: `unit` or `grid:FILE`.
pub fn parse_domain(text: &str) -> Result<DomainArg, String> {
    match grid_file(text) {
        Some(f) => f.map(DomainArg::Grid),
        None if text == "unit" => Ok(DomainArg::Unit),
        None => Err(format!(
            "`{text}`: give unit (the unit square) or grid:FILE (a floor plan: text grid, PGM image or ROS map YAML)"
        )),
    }
}

/// `--cell SIZE`, the cell side of a floor plan read from a text grid or a
/// PGM image (a ROS map YAML gives its own `resolution`).
#[derive(Clone, Copy, Debug, Default, PartialEq, clap::Args)]
pub struct CellArg {
    /// Cell size of a `grid:` text grid or PGM image, in map units (default
    /// 1); a ROS map YAML gives its own resolution.
    #[arg(long = "cell", value_name = "SIZE")]
    pub size: Option<f64>,
    /// Grow the obstacles of a `grid:` map by the robot's radius R (map
    /// units) before anything else, as a costmap's inflation layer does.
    #[arg(long = "inflate", value_name = "R")]
    pub inflate: Option<f64>,
}

/// `--domain` with its `--cell`, for subcommands to flatten into their
/// arguments.
#[derive(Clone, Debug, PartialEq, clap::Args)]
pub struct DomainArgs {
    /// Where the path lives: `unit` (the unit square or cube) or `grid:FILE` (the
    /// free space of a floor plan: a text grid, `.pgm` image or ROS map
    /// `.yaml`; paths are read and written in map coordinates).
    #[arg(long, value_name = "unit|grid:FILE", default_value = "unit", value_parser = parse_domain)]
    pub domain: DomainArg,
    /// The map's cell size.
    #[command(flatten)]
    pub cell: CellArg,
}

/// `--direction` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum DirectionArg {
    /// `(1, phi^-1, ..., phi^-(d-1))`, phi the generalised golden ratio.
    Golden,
    /// Square roots of the first d primes.
    SqrtPrimes,
    /// Floor plans only: the slope matched to each room's aspect (the
    /// golden slope relative to it, docs/MATH.md section 9).
    Auto,
}

impl From<DirectionArg> for DirectionFamily {
    fn from(a: DirectionArg) -> Self {
        match a {
            DirectionArg::Golden | DirectionArg::Auto => DirectionFamily::Golden,
            DirectionArg::SqrtPrimes => DirectionFamily::SqrtPrimes,
        }
    }
}

/// `--fairness` values (docs/MATH.md section 7).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum FairnessArg {
    /// Length in a region proportional to its volume (rows at equal
    /// Riemannian arc length).
    #[default]
    Length,
    /// Time in a region proportional to its volume, by transport (rows at
    /// equal time).
    Time,
}

impl From<FairnessArg> for ldcurves::fair::Fairness {
    fn from(a: FairnessArg) -> Self {
        match a {
            FairnessArg::Length => ldcurves::fair::Fairness::Length,
            FairnessArg::Time => ldcurves::fair::Fairness::Time,
        }
    }
}

/// `--solver` values: the length-fair solver.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum SolverArg {
    /// One-coordinate for a metric that depends on one coordinate, spectral
    /// for several.
    #[default]
    Auto,
    /// The one-coordinate reparametrisation (docs/MATH.md section 4).
    OneCoordinate,
    /// The pseudo-spectral deformation (docs/MATH.md section 7.2).
    Spectral,
}

impl From<SolverArg> for ldcurves::fair::Solver {
    fn from(a: SolverArg) -> Self {
        match a {
            SolverArg::Auto => ldcurves::fair::Solver::Auto,
            SolverArg::OneCoordinate => ldcurves::fair::Solver::OneCoordinate,
            SolverArg::Spectral => ldcurves::fair::Solver::Spectral,
        }
    }
}

/// The CLI error of a failed fair-curve build: no certified length-fair
/// curve is a computation failure (exit 1) that names `--fairness time`;
/// the one-coordinate solver on a several-coordinate metric names
/// `--solver`; a bad direction names `--alpha`.
pub fn fair_curve_error(e: ldcurves::fair::FairCurveError) -> CliError {
    use ldcurves::fair::FairCurveError as E;
    match e {
        E::NoLengthFair { space, source } => CliError::failure(format!(
            "{space}: no certified length-fair curve ({source}); use --fairness time for a time-fair curve (transport, docs/MATH.md section 7.1, exact for any metric)"
        )),
        e if e.stopped() => CliError::failure(format!("{e}; raise --budget")),
        e @ E::SeveralCoordinates { .. } => CliError::usage(format!("--solver: {e}")),
        E::Fair(ldcurves::fair::FairError::Transport(t)) => {
            CliError::failure(format!("time-fair transport: {t}"))
        }
        E::Fair(ldcurves::fair::FairError::Spectral(
            s @ ldcurves::fair::SpectralError::Option { what: "grid", .. },
        )) => CliError::usage(format!("--spectral-grid: {s}")),
        E::Fair(ldcurves::fair::FairError::Spectral(s)) => {
            CliError::failure(format!("spectral solve: {s}"))
        }
        e @ E::Metric(_) => CliError::usage(format!("--start: {e}")),
        e => CliError::usage(format!("--alpha: {e}")),
    }
}

/// Parse a comma-separated list of finite numbers for argument `arg`,
/// expecting `d` of them.
pub fn parse_list(arg: &str, text: &str, d: usize) -> Result<Vec<f64>, CliError> {
    let vals: Result<Vec<f64>, _> = text.split(',').map(|t| t.trim().parse::<f64>()).collect();
    let vals = vals.map_err(|_| {
        CliError::usage(format!(
            "{arg}: `{text}` is not a comma-separated list of numbers"
        ))
    })?;
    if vals.len() != d {
        return Err(CliError::usage(format!(
            "{arg}: expected {d} comma-separated numbers (one per dimension), got {}",
            vals.len()
        )));
    }
    if let Some(v) = vals.iter().find(|v| !v.is_finite()) {
        return Err(CliError::usage(format!(
            "{arg}: {v} is not a finite number"
        )));
    }
    Ok(vals)
}

/// The direction given by `--alpha` or `--direction`, if any, validated
/// for dimension `D`.
pub fn direction_arg<const D: usize>(
    alpha: Option<&str>,
    family: Option<DirectionArg>,
) -> Result<Option<Direction<D>>, CliError> {
    Ok(match (alpha, family) {
        (Some(a), _) => {
            let v = parse_list("--alpha", a, D)?;
            Some(
                Direction::<D>::from_slice(&v)
                    .map_err(|e| CliError::usage(format!("--alpha: {e}")))?,
            )
        }
        (None, Some(DirectionArg::Auto)) => {
            return Err(CliError::usage(
                "--direction auto: a slope matched to the rooms of a floor plan; use it with --space grid:FILE (elsewhere golden or sqrt-primes)",
            ));
        }
        (None, Some(f)) => Some(Direction::<D>::family(f.into())),
        (None, None) => None,
    })
}

/// `--alpha` or `--direction` as a direction of run-time dimension `d`,
/// if given (the library checks its components: [`direction_arg`]'s rule).
pub fn direction_vec(
    alpha: Option<&str>,
    family: Option<DirectionArg>,
    d: usize,
) -> Result<Option<Vec<f64>>, CliError> {
    match (alpha, family) {
        (Some(a), _) => parse_list("--alpha", a, d).map(Some),
        (None, Some(DirectionArg::Auto)) => direction_arg::<1>(None, family).map(|_| None),
        (None, Some(f)) => Ok(Some(ldcurves::dynamic::AnyCubeCurve::family(d, f.into()))),
        (None, None) => Ok(None),
    }
}

/// `--start` as a point of run-time dimension `d`, if given.
pub fn start_vec(start: Option<&str>, d: usize) -> Result<Option<Vec<f64>>, CliError> {
    start.map(|s| parse_list("--start", s, d)).transpose()
}

/// `--start` as a point of dimension `D`, if given.
pub fn start_arg<const D: usize>(start: Option<&str>) -> Result<Option<SVector<f64, D>>, CliError> {
    start
        .map(|s| parse_list("--start", s, D).map(|v| SVector::from_column_slice(&v)))
        .transpose()
}

/// `--threads N` (default: all cores).
pub fn par_arg(threads: Option<usize>) -> Result<Par, CliError> {
    match threads {
        None => Ok(Par::Auto),
        Some(0) => Err(CliError::usage(
            "--threads 0: need at least 1 thread (or leave it out for all cores)",
        )),
        Some(n) if n > MAX_THREADS => Err(CliError::usage(format!(
            "--threads {n}: at most {MAX_THREADS} threads (this machine has {})",
            std::thread::available_parallelism().map_or(1, |n| n.get())
        ))),
        Some(n) => Ok(Par::threads_n(n)),
    }
}

/// Most threads `--threads` accepts.
pub const MAX_THREADS: usize = 1024;

/// `--budget SECONDS`: the library's one rule ([`Budget::seconds`]: a
/// number of seconds >= 0, or `inf` for no limit).
pub fn budget_arg(seconds: f64) -> Result<Budget, CliError> {
    Budget::seconds(seconds).map_err(|e| CliError::usage(format!("--budget: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_and_numbers() {
        assert!(parse_list("--alpha", "1,2", 3).is_err());
        assert!(parse_list("--alpha", "1,x", 2).is_err());
        assert!(parse_list("--alpha", "1,inf", 2).is_err());
        assert_eq!(parse_list("--alpha", "1, 2.5", 2).unwrap(), vec![1.0, 2.5]);
        assert!(par_arg(Some(0)).is_err());
        assert_eq!(par_arg(Some(1)).unwrap(), Par::Seq);
        // the one rule (Budget::seconds): >= 0, inf for none; 0 is valid
        // (stop at the first check), a negative or NaN budget is not
        for bad in [-1.0, -0.5, f64::NAN] {
            assert_eq!(budget_arg(bad).unwrap_err().code, 2, "{bad}");
        }
        assert!(budget_arg(0.0).is_ok());
        assert!(budget_arg(f64::INFINITY).unwrap().time_limit().is_none());
        assert!(direction_arg::<2>(Some("1,0"), None).is_err());
        assert!(direction_arg::<2>(None, None).unwrap().is_none());
    }

    #[test]
    fn grid_prefix_before_the_space_parser() {
        assert_eq!(
            parse_space_arg("grid:maps/a.txt").unwrap(),
            SpaceArg::Grid(PathBuf::from("maps/a.txt"))
        );
        assert_eq!(
            parse_space_arg("cube:d=2").unwrap(),
            SpaceArg::Metric(parse_space("cube:d=2").unwrap())
        );
        assert!(parse_space_arg("grid:").is_err());
        assert_eq!(
            parse_space_arg("grid:a.pgm").unwrap().to_string(),
            "grid:a.pgm"
        );
        assert_eq!(parse_domain("unit").unwrap(), DomainArg::Unit);
        assert_eq!(
            parse_domain("grid:b.yaml").unwrap(),
            DomainArg::Grid(PathBuf::from("b.yaml"))
        );
        assert!(parse_domain("cube").unwrap_err().contains("grid:FILE"));
    }
}
