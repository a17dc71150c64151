//! `ldc drive`: a path made drivable (docs/missions.md). Every corner of
//! the polyline of `--input` becomes a turn of radius `--turn-radius`
//! (with `--sigma`, continuous-curvature turns with clothoids); on a floor
//! plan every turn is checked against the map. With `--vmax`, `--amax` and
//! `--alat` the rows carry the time-optimal speed profile: columns
//! `t,s,x1,x2,heading,v,kappa` (without limits: `s,x1,x2,heading,kappa`).
//! `--jerk J` adds `|d^2v/dt^2| <= J` by a conservative construction (a
//! moving average of the acceleration-limited profile under eroded speed
//! caps, docs/missions.md section 5.1): every limit holds, the time is not
//! optimal; its rows are at equal time steps.
//!
//! Before the rows, `# key = value` comment lines (skipped by the reader of
//! [`crate::input`] and by `numpy.loadtxt`) give the length, the time, the
//! standoff of the turns from each wall family and, with
//! `--sensor-radius r`, the band `max(0, standoff - r)` along those walls
//! the sensor never sees; `--overfly auto` grows the unit square by that
//! band on every side (the input's vertices scaled about the centre) so
//! that the band lies outside the area. `--discrepancy` adds the star
//! discrepancy of the path by length (the curve measure, eq. 8) beside that
//! of its equal-time samples (where the robot spends its time).
//!
//! Refusals (exit 2, nothing on stdout): a turn that does not fit (the
//! first such corner, by file line, and the largest radius that fits), a
//! reversal, a jump (a repeated `s`), a turn leaving free space.

use crate::args::{DomainArg, DomainArgs};
use crate::floor::{arc_length_error, load_map};
use crate::input::{read_table_as, Coords, HeaderArg, Table};
use crate::output::{open_out, Format, RowWriter};
use crate::CliError;
use ldcurves::mission::{
    check_free, drive, jerk_profile, overfly_margin, speed_profile, wall_families, DrivePath,
    JerkProfile, Limits, MissionError, Profile, Sample, TurnShape, WallFamily,
};
use ldcurves::{curve_jumps, Budget};
use serde_json::Map;
use std::io::Write;
use std::path::PathBuf;

/// `--overfly` values.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum OverflyArg {
    /// Keep the path as given.
    #[default]
    None,
    /// Grow the unit square by the uncovered band (needs `--sensor-radius`).
    Auto,
}

/// Arguments of `ldc drive`.
#[derive(Debug, clap::Args)]
pub struct DriveArgs {
    /// The polyline (`ldc curve --polyline`, `ldc baseline`: columns
    /// `x1, x2`); `-` reads standard input.
    #[arg(long)]
    pub input: PathBuf,
    /// Whether the first row of a text file is a header (auto: unless it is all numbers).
    #[arg(long, value_enum, default_value = "auto")]
    pub header: HeaderArg,
    /// Minimum turning radius R: every corner becomes a turn of curvature at most 1/R.
    #[arg(long, value_name = "R")]
    pub turn_radius: f64,
    /// Curvature rate of clothoid transitions (1/length^2): continuous-curvature turns.
    #[arg(long, value_name = "S")]
    pub sigma: Option<f64>,
    /// Where the path lives (a floor plan: every turn is checked against it).
    #[command(flatten)]
    pub domain: DomainArgs,
    /// Sensor radius r: report the band max(0, standoff - r) along each wall family.
    #[arg(long, value_name = "r")]
    pub sensor_radius: Option<f64>,
    /// `auto`: grow the unit square so the uncovered band lies outside it.
    #[arg(long, value_enum, default_value = "none")]
    pub overfly: OverflyArg,
    /// Top speed.
    #[arg(long, value_name = "V")]
    pub vmax: Option<f64>,
    /// Largest tangential acceleration (and deceleration).
    #[arg(long, value_name = "A")]
    pub amax: Option<f64>,
    /// Largest lateral acceleration v^2 |kappa|.
    #[arg(long, value_name = "B")]
    pub alat: Option<f64>,
    /// Largest jerk |d^2v/dt^2| (needs the limits): a conservative
    /// jerk-limited profile (feasible, not time-optimal; docs/missions.md
    /// section 5.1), rows at equal time steps.
    #[arg(long, value_name = "J")]
    pub jerk: Option<f64>,
    /// Rows at most this far apart along the path (default: the ends of
    /// every piece and span, turns in steps of 0.05 rad).
    #[arg(long, value_name = "D")]
    pub ds: Option<f64>,
    /// Rows at equal time steps instead (needs the limits).
    #[arg(long, value_name = "T")]
    pub dt: Option<f64>,
    /// Also report the star discrepancy by length and by time (unit square).
    #[arg(long)]
    pub discrepancy: bool,
    /// End the mission at the corner before the first turn that does not
    /// fit, instead of refusing the path (the corner is reported).
    #[arg(long)]
    pub truncate: bool,
    /// Write to this file instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

/// Heading step of the rows in turns (radians).
const DPSI: f64 = 0.05;

/// Read the polyline of `--input`: its table and vertices; a repeated `s`
/// (a jump) is refused.
pub fn read_polyline(
    input: &std::path::Path,
    header: HeaderArg,
) -> Result<(Table, Vec<[f64; 2]>), CliError> {
    let t = read_table_as(
        input,
        header,
        Coords::Embedded,
        &Budget::unlimited().start(),
    )?;
    if t.d != 2 {
        return Err(CliError::usage(format!(
            "{}: {} coordinate columns; a mission is planar: give x1, x2",
            t.source, t.d
        )));
    }
    if let Some(s) = &t.s {
        let jumps = curve_jumps(s).map_err(|e| arc_length_error(&t, e))?;
        if let Some(&k) = jumps.first() {
            return Err(CliError::usage(format!(
                "{}: a jump (s repeats the previous row's {}): a vehicle cannot follow it; split the path there",
                t.locate_s(k),
                s[k]
            )));
        }
    }
    let v = t.data.chunks_exact(2).map(|c| [c[0], c[1]]).collect();
    Ok((t, v))
}

/// A library error as a command-line error, rows as file lines.
pub fn mission_error(t: &Table, e: MissionError) -> CliError {
    let msg = match &e {
        MissionError::Reversal { row, .. }
        | MissionError::TurnDoesNotFit { row, .. }
        | MissionError::LeavesFreeSpace { row, .. }
        | MissionError::NonFinite { row, .. } => format!("{}: {e}", t.locate_row(*row)),
        MissionError::InvalidOption { name, .. } => format!("--{}: {e}", name.replace(' ', "-")),
        _ => format!("{}: {e}", t.source),
    };
    CliError::usage(msg)
}

fn limits(a: &DriveArgs) -> Result<Option<Limits>, CliError> {
    match (a.vmax, a.amax, a.alat) {
        (None, None, None) => Ok(None),
        (Some(vmax), Some(amax), Some(alat)) => {
            let l = Limits { vmax, amax, alat };
            l.check().map_err(|e| CliError::usage(format!("--{e}")))?;
            Ok(Some(l))
        }
        _ => Err(CliError::usage(
            "--vmax, --amax and --alat go together: give all three limits for a timed path, or none",
        )),
    }
}

fn positive(name: &str, v: Option<f64>) -> Result<(), CliError> {
    match v {
        Some(x) if !(x.is_finite() && x > 0.0) => Err(CliError::usage(format!(
            "{name} {x}: must be a finite number > 0"
        ))),
        _ => Ok(()),
    }
}

/// The path driven, the overfly margin applied (0 without), and the
/// number of input vertices it follows (all unless `--truncate` cut it).
fn build(a: &DriveArgs, t: &Table, v: &[[f64; 2]]) -> Result<(DrivePath, f64, usize), CliError> {
    let shape = TurnShape {
        radius: a.turn_radius,
        sigma: a.sigma,
    };
    let (path, end) = drive_truncated(v, &shape, a.truncate).map_err(|e| mission_error(t, e))?;
    if a.overfly == OverflyArg::None {
        return Ok((path, 0.0, end));
    }
    if a.domain.domain != DomainArg::Unit {
        return Err(CliError::usage(
            "--overfly auto: only the unit square can grow (a floor plan has walls)",
        ));
    }
    let Some(r) = a.sensor_radius else {
        return Err(CliError::usage(
            "--overfly auto needs --sensor-radius r (the band to push outside is max(0, standoff - r))",
        ));
    };
    let e = overfly_margin(&wall_families(&path, Some(r)));
    let grown: Vec<[f64; 2]> = v
        .iter()
        .map(|p| [-e + (1.0 + 2.0 * e) * p[0], -e + (1.0 + 2.0 * e) * p[1]])
        .collect();
    let (path, end) =
        drive_truncated(&grown, &shape, a.truncate).map_err(|e| mission_error(t, e))?;
    Ok((path, e, end))
}

/// [`drive`], or with `truncate` the longest prefix whose turns fit: the
/// path ends at the vertex of the first turn that does not fit (and again
/// earlier if the shortened path still does not fit).
fn drive_truncated(
    v: &[[f64; 2]],
    shape: &TurnShape,
    truncate: bool,
) -> Result<(DrivePath, usize), MissionError> {
    let mut end = v.len();
    loop {
        match drive(&v[..end], shape) {
            Err(MissionError::TurnDoesNotFit { row, .. }) if truncate && row >= 1 && row < end => {
                end = row + 1;
            }
            r => return r.map(|p| (p, end)),
        }
    }
}

/// Run `ldc drive`.
pub fn run(a: DriveArgs, stdout: &mut dyn Write) -> Result<(), CliError> {
    positive("--sensor-radius", a.sensor_radius)?;
    positive("--ds", a.ds)?;
    positive("--dt", a.dt)?;
    positive("--jerk", a.jerk)?;
    let lim = limits(&a)?;
    if a.dt.is_some() && lim.is_none() {
        return Err(CliError::usage(
            "--dt: rows at equal time need the limits --vmax, --amax, --alat",
        ));
    }
    if a.jerk.is_some() && lim.is_none() {
        return Err(CliError::usage(
            "--jerk: a jerk-limited profile needs the limits --vmax, --amax, --alat too",
        ));
    }
    let map = match &a.domain.domain {
        DomainArg::Grid(f) => Some(load_map("--domain", f, a.domain.cell)?),
        DomainArg::Unit => None,
    };
    let (table, v) = read_polyline(&a.input, a.header)?;
    let (path, margin, used) = build(&a, &table, &v)?;
    if let Some(m) = &map {
        check_free(&path, m).map_err(|e| mission_error(&table, e))?;
    }
    let profile = lim
        .map(|l| speed_profile(&path, &l))
        .transpose()
        .map_err(|e| mission_error(&table, e))?;
    let jerked = match (a.jerk, lim) {
        (Some(j), Some(l)) => {
            Some(jerk_profile(&path, &l, j).map_err(|e| mission_error(&table, e))?)
        }
        _ => None,
    };
    let families = wall_families(&path, a.sensor_radius);
    let mut notes = summary(&a, &path, profile.as_ref(), &families, margin);
    if let (Some(j), Some(p)) = (&jerked, &profile) {
        notes.retain(|(k, _)| k != "time");
        notes.push(("time".into(), format!("{:?}", j.total_time)));
        notes.push((
            "time without the jerk limit".into(),
            format!(
                "{:?} (a lower bound of the jerk-limited optimum)",
                p.total_time
            ),
        ));
        notes.push(("jerk window".into(), format!("{:?}", j.window)));
    }
    if a.truncate {
        notes.push(("vertices driven".into(), format!("{used} of {}", v.len())));
    }
    if a.discrepancy {
        notes.extend(discrepancies(&path, profile.as_ref(), margin)?);
    }
    let mut out = open_out(a.out.as_deref(), stdout)?;
    for (k, v) in &notes {
        writeln!(out, "# {k} = {v}")?;
    }
    let bbox = match &map {
        Some(m) => m.bbox(),
        None => ([-margin, -margin], [1.0 + margin, 1.0 + margin]),
    };
    match &jerked {
        Some(j) => write_jerk_rows(&mut *out, &a, &path, j, bbox)?,
        None => write_rows(&mut *out, &a, &path, profile.as_ref(), bbox)?,
    }
    out.flush()?;
    Ok(())
}

fn summary(
    a: &DriveArgs,
    path: &DrivePath,
    profile: Option<&Profile>,
    families: &[WallFamily],
    margin: f64,
) -> Vec<(String, String)> {
    let mut n = vec![
        ("length".to_string(), format!("{:?}", path.length)),
        ("turns".to_string(), path.corners.len().to_string()),
    ];
    if let Some(p) = profile {
        n.push(("time".into(), format!("{:?}", p.total_time)));
    }
    for f in families.iter().take(LISTED_FAMILIES) {
        n.push((
            format!("standoff {}", f.name),
            format!(
                "{:?} ({:.7} R, {} turns, largest {:?})",
                f.standoff,
                f.standoff / a.turn_radius,
                f.corners,
                f.standoff_max
            ),
        ));
        if let Some(b) = f.uncovered_band {
            n.push((format!("uncovered band {}", f.name), format!("{b:?}")));
        }
    }
    if let Some(rest) = families.get(LISTED_FAMILIES..).filter(|r| !r.is_empty()) {
        let turns: usize = rest.iter().map(|f| f.corners).sum();
        let least = rest
            .iter()
            .map(|f| f.standoff)
            .fold(f64::INFINITY, f64::min);
        n.push((
            "other wall families".into(),
            format!(
                "{} more, {turns} turns, smallest standoff {least:?} (turns with this many \
                 normals are not a billiard's bounces)",
                rest.len()
            ),
        ));
    }
    if a.overfly == OverflyArg::Auto {
        n.push(("overfly margin".into(), format!("{margin:?}")));
    }
    n
}

/// Wall families listed one by one in the summary; the rest in one line.
const LISTED_FAMILIES: usize = 16;

/// Samples for the discrepancies (exact 2D measures, O(n^2 log n)).
const DISCREPANCY_ROWS: usize = 1500;

/// Star discrepancy of the path by length (its polyline through rows at
/// equal arc length, the curve measure) and by time (the point set of
/// equal-time samples), in the unit square (grown by the overfly margin).
fn discrepancies(
    path: &DrivePath,
    profile: Option<&Profile>,
    margin: f64,
) -> Result<Vec<(String, String)>, CliError> {
    use ldcurves::discrepancy::{
        curve_discrepancy, star_discrepancy, CurveMeasure, CurveOptions, PointSet, Polyline,
        StarOptions,
    };
    let unit = |p: [f64; 2]| {
        [
            (p[0] + margin) / (1.0 + 2.0 * margin),
            (p[1] + margin) / (1.0 + 2.0 * margin),
        ]
    };
    let n = DISCREPANCY_ROWS;
    let by_len: Vec<f64> = (0..=n)
        .flat_map(|k| unit(path.pose(path.length * k as f64 / n as f64).0))
        .collect();
    if by_len.iter().any(|x| !(-1e-12..=1.0 + 1e-12).contains(x)) {
        return Err(CliError::usage(
            "--discrepancy: the path leaves the unit square (discrepancies are measured there)",
        ));
    }
    let clamp = |v: Vec<f64>| v.into_iter().map(|x| x.clamp(0.0, 1.0)).collect::<Vec<_>>();
    let fail =
        |e: ldcurves::discrepancy::DiscrepancyError| CliError::failure(format!("discrepancy: {e}"));
    let pts = PointSet::new(clamp(by_len), 2).map_err(fail)?;
    let poly = Polyline::from_vertices(&pts).map_err(fail)?;
    let d = curve_discrepancy(&poly, CurveMeasure::Star, &CurveOptions::default()).map_err(fail)?;
    let mut out = vec![(
        "star discrepancy by length".to_string(),
        format!("{:?}", d.upper),
    )];
    if let Some(p) = profile {
        let by_time: Vec<f64> = (0..n)
            .flat_map(|k| {
                unit(
                    p.at_time(path, p.total_time * (k as f64 + 0.5) / n as f64)
                        .x,
                )
            })
            .collect();
        let ps = PointSet::new(clamp(by_time), 2).map_err(fail)?;
        let d = star_discrepancy(&ps, &StarOptions::default()).map_err(fail)?;
        out.push(("star discrepancy by time".into(), format!("{:?}", d.upper)));
    }
    Ok(out)
}

/// Snap a coordinate within rounding (`1e-9` of the domain's size) outside
/// the domain's box back onto it: a turn computed from a vertex on a wall
/// may end a few ulps beyond it, and readers check that rows are inside.
fn snap(x: [f64; 2], (lo, hi): ([f64; 2], [f64; 2])) -> [f64; 2] {
    let tol = 1e-9 * (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1.0);
    let c = |v: f64, l: f64, h: f64| {
        if (l - tol..l).contains(&v) {
            l
        } else if v > h && v <= h + tol {
            h
        } else {
            v
        }
    };
    [c(x[0], lo[0], hi[0]), c(x[1], lo[1], hi[1])]
}

fn write_rows(
    out: &mut dyn Write,
    a: &DriveArgs,
    path: &DrivePath,
    profile: Option<&Profile>,
    bbox: ([f64; 2], [f64; 2]),
) -> Result<(), CliError> {
    let timed = profile.is_some();
    let names: &[&str] = if timed {
        &["t", "s", "x1", "x2", "heading", "v", "kappa"]
    } else {
        &["s", "x1", "x2", "heading", "kappa"]
    };
    let columns: Vec<String> = names.iter().map(|s| s.to_string()).collect();
    let mut w = RowWriter::begin(out, Format::Csv, &columns, Map::new())?;
    let rows: Vec<Sample> = match (profile, a.dt) {
        (Some(p), Some(dt)) => p.rows_by_time(path, dt),
        (Some(p), None) => p.rows_by_length(path, a.ds, DPSI),
        (None, _) => geometric_rows(path, a.ds),
    };
    for r in &rows {
        let x = snap(r.x, bbox);
        let r = &Sample { x, ..*r };
        if timed {
            w.row(&[r.t, r.s, r.x[0], r.x[1], r.heading, r.v, r.kappa])?;
        } else {
            w.row(&[r.s, r.x[0], r.x[1], r.heading, r.kappa])?;
        }
    }
    w.finish()?;
    Ok(())
}

/// Rows of a jerk-limited profile at equal time steps: `--dt`, by default
/// a quarter of the averaging window and at most a heading step of
/// [`DPSI`] in the sharpest turn at top speed.
fn write_jerk_rows(
    out: &mut dyn Write,
    a: &DriveArgs,
    path: &DrivePath,
    j: &JerkProfile,
    bbox: ([f64; 2], [f64; 2]),
) -> Result<(), CliError> {
    let names = ["t", "s", "x1", "x2", "heading", "v", "kappa"];
    let columns: Vec<String> = names.iter().map(|s| s.to_string()).collect();
    let mut w = RowWriter::begin(out, Format::Csv, &columns, Map::new())?;
    let vmax = j.base.limits.vmax;
    let dt =
        a.dt.unwrap_or_else(|| (0.25 * j.window).min(DPSI * a.turn_radius / vmax));
    for r in j.rows_by_time(path, dt) {
        let x = snap(r.x, bbox);
        w.row(&[r.t, r.s, x[0], x[1], r.heading, r.v, r.kappa])?;
    }
    w.finish()?;
    Ok(())
}

/// Rows of an untimed path: every piece's ends, turns in steps of
/// [`DPSI`], and every `ds` at most.
fn geometric_rows(path: &DrivePath, ds: Option<f64>) -> Vec<Sample> {
    let mut out = Vec::with_capacity(path.pieces.len() + 1);
    let row = |s: f64| {
        let (x, heading, kappa) = path.pose(s);
        Sample {
            t: 0.0,
            s,
            x,
            heading,
            v: 0.0,
            kappa,
        }
    };
    for (k, p) in path.pieces.iter().enumerate() {
        let mut n = ds.map_or(1, |d| (p.length / d).ceil() as usize).max(1);
        n = n.max((p.max_abs_kappa() * p.length / DPSI).ceil() as usize);
        for i in 0..n {
            out.push(row(path.starts[k] + p.length * i as f64 / n as f64));
        }
    }
    out.push(row(path.length));
    out
}
