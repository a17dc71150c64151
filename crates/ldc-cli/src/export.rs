//! `ldc export`: a path in the format a robot loads (docs/missions.md
//! section 7). The path is any of ours: a polyline (`ldc curve
//! --polyline`, `ldc baseline`), whose vertices become the waypoints, or a
//! timed path (`ldc drive` with limits), whose `t`, `heading` and `v`
//! columns go along. `--origin LAT,LON[,ALT]` is the geographic position of
//! the map's `(0, 0)` (x1 east, x2 north, metres), required by the
//! geographic formats.
//!
//! * `nav-path`: `nav_msgs/Path` YAML in `--frame` (default `map`), one
//!   pose per row and, with `--ds`, every `ds` between them;
//! * `geojson`: an RFC 7946 FeatureCollection (WGS 84, 7 decimals);
//! * `qgc-plan`: a QGroundControl `.plan` for `--firmware` and `--vehicle`,
//!   refused past `--max-items` (default: the firmware's 718 or 2000);
//!   its geofence is `--domain` (the area included, a floor plan's
//!   occupied cells excluded);
//! * `wpl`: the QGC WPL 110 text of the same items.

use crate::args::{DomainArg, DomainArgs};
use crate::drive::read_polyline;
use crate::floor::load_map;
use crate::input::HeaderArg;
use crate::output::open_out;
use crate::CliError;
use ldcurves::floor::FloorMap;
use ldcurves::mission::export::qgc::{Fence, Firmware, PlanOptions, Vehicle};
use ldcurves::mission::export::{geojson, nav_path, qgc, wpl, Origin, Track};
use std::io::Write;
use std::path::PathBuf;

/// `--format` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ExportFormat {
    /// nav_msgs/Path as YAML.
    NavPath,
    /// GeoJSON FeatureCollection (RFC 7946).
    Geojson,
    /// QGroundControl .plan.
    QgcPlan,
    /// QGC WPL 110 text.
    Wpl,
}

/// `--firmware` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum FirmwareArg {
    /// PX4 (2000 mission items).
    Px4,
    /// ArduPilot (718 mission items).
    Ardupilot,
}

/// `--vehicle` values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum VehicleArg {
    /// A multirotor.
    Multirotor,
    /// A fixed-wing aircraft.
    FixedWing,
    /// A ground rover.
    Rover,
}

/// Arguments of `ldc export`.
#[derive(Debug, clap::Args)]
pub struct ExportArgs {
    /// The path (a polyline with x1, x2, or a timed path of `ldc drive`); `-` reads standard input.
    #[arg(long)]
    pub input: PathBuf,
    /// Whether the first row of a text file is a header (auto: unless it is all numbers).
    #[arg(long, value_enum, default_value = "auto")]
    pub header: HeaderArg,
    /// The format.
    #[arg(long, value_enum)]
    pub format: ExportFormat,
    /// Geographic position of the map's (0, 0): LAT,LON or LAT,LON,ALT
    /// (degrees, degrees, metres above the WGS 84 ellipsoid).
    #[arg(long, value_name = "LAT,LON[,ALT]")]
    pub origin: Option<String>,
    /// Frame id of the nav_msgs/Path.
    #[arg(long, default_value = "map")]
    pub frame: String,
    /// Pose spacing of the nav_msgs/Path (every row is kept too).
    #[arg(long, value_name = "D")]
    pub ds: Option<f64>,
    /// Autopilot of the plan.
    #[arg(long, value_enum, default_value = "px4")]
    pub firmware: FirmwareArg,
    /// Vehicle of the plan.
    #[arg(long, value_enum, default_value = "multirotor")]
    pub vehicle: VehicleArg,
    /// Altitude above home of the plan's waypoints (metres).
    #[arg(long, value_name = "H", default_value_t = 10.0)]
    pub altitude: f64,
    /// Speed of the plan (m/s; default: the timed path's top speed, else 1).
    #[arg(long, value_name = "V")]
    pub speed: Option<f64>,
    /// Most mission items the vehicle stores (default: the firmware's).
    #[arg(long, value_name = "N")]
    pub max_items: Option<usize>,
    /// The area of the plan's geofence.
    #[command(flatten)]
    pub domain: DomainArgs,
    /// Write to this file instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

/// The track of `--input`: a timed path's own columns, or a polyline's
/// vertices.
fn read_track(a: &ExportArgs) -> Result<Track, CliError> {
    let (t, x) = read_polyline(&a.input, a.header)?;
    let mut track =
        Track::from_polyline(x).map_err(|e| CliError::usage(format!("{}: {e}", t.source)))?;
    if let Some(times) = t.column("t") {
        track.t = Some(times.to_vec());
        track.v = t.column("v").map(<[f64]>::to_vec);
        if let Some(h) = t.column("heading") {
            track.heading = h.to_vec();
        }
    }
    track
        .check()
        .map_err(|e| CliError::usage(format!("{}: {e}", t.source)))?;
    Ok(track)
}

/// The fence of `--domain`: the unit square, or a floor plan's bounding
/// box with its occupied cells excluded (runs of a row merged).
fn fence(d: &DomainArgs) -> Result<Fence, CliError> {
    match &d.domain {
        DomainArg::Unit => Ok(Fence {
            inclusion: Some(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]),
            exclusions: vec![],
        }),
        DomainArg::Grid(f) => Ok(map_fence(&load_map("--domain", f, d.cell)?)),
    }
}

fn map_fence(m: &FloorMap) -> Fence {
    let (lo, hi) = m.bbox();
    let (nx, ny) = m.size();
    let h = m.cell();
    let o = m.origin();
    let mut exclusions = vec![];
    for j in 0..ny {
        let mut i = 0;
        while i < nx {
            if m.is_free(i, j) {
                i += 1;
                continue;
            }
            let start = i;
            while i < nx && !m.is_free(i, j) {
                i += 1;
            }
            let (x0, x1) = (o[0] + start as f64 * h, o[0] + i as f64 * h);
            let (y0, y1) = (o[1] + j as f64 * h, o[1] + (j + 1) as f64 * h);
            exclusions.push(vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]);
        }
    }
    Fence {
        inclusion: Some(vec![lo, [hi[0], lo[1]], hi, [lo[0], hi[1]]]),
        exclusions,
    }
}

fn origin(a: &ExportArgs) -> Result<Origin, CliError> {
    let name = match a.format {
        ExportFormat::Geojson => "geojson",
        ExportFormat::QgcPlan => "qgc-plan",
        _ => "wpl",
    };
    let text = a.origin.as_deref().ok_or_else(|| {
        CliError::usage(format!(
            "--format {name} is geographic: give --origin LAT,LON[,ALT], the position of the map's (0, 0) (x1 east, x2 north, metres)"
        ))
    })?;
    Origin::parse(text).map_err(|e| CliError::usage(format!("--origin {e}")))
}

fn plan_options(a: &ExportArgs, track: &Track) -> Result<PlanOptions, CliError> {
    let speed = a.speed.unwrap_or_else(|| {
        track
            .v
            .as_ref()
            .map_or(1.0, |v| v.iter().copied().fold(0.0, f64::max))
    });
    if !(speed.is_finite() && speed > 0.0) {
        return Err(CliError::usage(format!(
            "--speed {speed}: the plan's speed must be a finite number > 0 (m/s)"
        )));
    }
    if !a.altitude.is_finite() {
        return Err(CliError::usage(
            "--altitude: must be a finite number (metres above home)",
        ));
    }
    Ok(PlanOptions {
        firmware: match a.firmware {
            FirmwareArg::Px4 => Firmware::Px4,
            FirmwareArg::Ardupilot => Firmware::ArduPilot,
        },
        vehicle: match a.vehicle {
            VehicleArg::Multirotor => Vehicle::Multirotor,
            VehicleArg::FixedWing => Vehicle::FixedWing,
            VehicleArg::Rover => Vehicle::Rover,
        },
        altitude: a.altitude,
        speed,
        max_items: a.max_items,
    })
}

/// Run `ldc export`.
pub fn run(a: ExportArgs, stdout: &mut dyn Write) -> Result<(), CliError> {
    let geo = a.format != ExportFormat::NavPath;
    let o = if geo { Some(origin(&a)?) } else { None };
    let track = read_track(&a)?;
    let text = match (a.format, o) {
        (ExportFormat::NavPath, _) => {
            let p = nav_path::nav_path(&track, &a.frame, a.ds)
                .map_err(|e| CliError::usage(format!("--{e}")))?;
            nav_path::to_yaml(&p).map_err(|e| CliError::failure(e.to_string()))?
        }
        (ExportFormat::Geojson, Some(o)) => {
            // streamed (millions of rows): the track was checked by
            // read_track, so what can fail here is writing
            let mut out =
                std::io::BufWriter::with_capacity(1 << 16, open_out(a.out.as_deref(), stdout)?);
            geojson::write(&track, &o, &a.frame, &mut out)
                .map_err(|e| CliError::failure(e.to_string()))?;
            writeln!(out)?;
            out.flush()?;
            return Ok(());
        }
        (f, Some(o)) => {
            let opts = plan_options(&a, &track)?;
            let plan = qgc::plan(&track, &o, &fence(&a.domain)?, &opts)
                .map_err(|e| CliError::usage(format!("--max-items: {e}")))?;
            if f == ExportFormat::QgcPlan {
                serde_json::to_string_pretty(&plan)? + "\n"
            } else {
                wpl::to_text(&wpl::from_plan(&plan))
            }
        }
        (_, None) => return Err(CliError::failure("internal: no origin")),
    };
    let mut out = open_out(a.out.as_deref(), stdout)?;
    out.write_all(text.as_bytes())?;
    out.flush()?;
    Ok(())
}
