//! `ldc discrepancy`: discrepancy of a point set or a polyline read from CSV.
//!
//! Input: CSV with a header. The columns `p1..pd` are used when present (so
//! `ldc curve` output works directly), otherwise every numeric column (for
//! polylines, except `s`). With `--as polyline`, consecutive rows are joined
//! by segments, except where two consecutive rows have the same `s` (the
//! `ldc curve --polyline` convention for a jump that no segment joins).
//!
//! Output (`--format json`): `{"measure", "n", "d", "value", "lower",
//! "upper", "exact", "squared"}`; `n` is the number of points, or of
//! segments for a polyline; `lower == upper == value` when exact; for
//! certified curve bounds `value` is the midpoint of `[lower, upper]`.
//!
//! `--measure star` on points (the L-infinity star discrepancy, paper eq. 1)
//! takes `--method exact|bounds|heuristic|auto` and `--budget SECONDS`, and
//! adds `"method"` (the one that ran) and `"box"` (the attaining box:
//! `corner`, `kind` open/closed, `count`, `volume`, `local`); `value` is then
//! the exact value, or the certified lower bound (bounds) or the heuristic's
//! lower bound (`upper` is `null`).
//!
//! `--budget SECONDS` also bounds the certified curve bounds of polylines
//! (`--measure star|extreme` with `--as polyline`, outside the exact 2D
//! cases): on expiry the message gives the certified bounds reached, exit
//! status 1 (a computation that did not finish, as for the other budgets).

use super::CliError;
use ldc_core::Par;
use ldc_discrepancy::star::{star_discrepancy_set, StarMethod, StarOptions, StarReport};
use ldc_discrepancy::{
    curve_discrepancy, ergodic_points, ergodic_polyline, l2_discrepancy, CurveMeasure,
    CurveOptions, DiscrepancyError, ErgodicParams, L2Kind, PointSet, Polyline,
};
use std::io::Write;
use std::path::PathBuf;
use std::time::Duration;

/// How to read the rows of the input.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum InputKind {
    /// Each row is a point.
    Points,
    /// Rows are the vertices of a polyline.
    Polyline,
}

/// Which discrepancy.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Measure {
    /// Star discrepancy (anchored boxes `[0, r]`).
    Star,
    /// Extreme discrepancy (any box), polylines.
    Extreme,
    /// Warnock's L2-star (points).
    L2Star,
    /// Centered L2 discrepancy (points).
    Centered,
    /// Wrap-around L2 discrepancy (points).
    WrapAround,
    /// Mixture L2 discrepancy (points).
    Mixture,
    /// Mathew-Mezic ergodic metric (points or polylines).
    Ergodic,
}

impl Measure {
    fn name(self) -> &'static str {
        match self {
            Measure::Star => "star",
            Measure::Extreme => "extreme",
            Measure::L2Star => "l2-star",
            Measure::Centered => "centered",
            Measure::WrapAround => "wrap-around",
            Measure::Mixture => "mixture",
            Measure::Ergodic => "ergodic",
        }
    }
}

/// Which form of an L2-type value to print.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Form {
    /// As `scipy.stats.qmc.discrepancy` returns it (CD, WD, MD squared; L2-star root); ergodic squared.
    Scipy,
    /// The square `D^2` (`Phi^2` for ergodic).
    Squared,
    /// The root `D` (`Phi` for ergodic).
    Root,
}

/// Output format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// One JSON object.
    Json,
}

/// Arguments of `ldc discrepancy`.
#[derive(Debug, clap::Args)]
pub struct DiscrepancyArgs {
    /// CSV file with a header row.
    #[arg(long)]
    pub input: PathBuf,
    /// Read rows as points or as polyline vertices.
    #[arg(long = "as", value_enum, default_value = "points")]
    pub kind: InputKind,
    /// The discrepancy to compute.
    #[arg(long, value_enum)]
    pub measure: Measure,
    /// Requested gap `upper - lower` of certified bounds (curves in d >= 3; 2D curves are exact).
    #[arg(long, default_value_t = 1e-4)]
    pub gap: f64,
    /// Threads (1 = sequential; default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Squared or root form of L2-type values and the ergodic metric.
    #[arg(long, value_enum, default_value = "scipy")]
    pub form: Form,
    /// Modes per axis of the ergodic metric (`k_i in 0..modes`).
    #[arg(long, default_value_t = 10)]
    pub modes: usize,
    /// Output format.
    #[arg(long, value_enum, default_value = "json")]
    pub format: Format,
    /// Algorithm of `--measure star` on points.
    #[arg(long, value_enum, default_value = "auto")]
    pub method: StarMethodArg,
    /// Time budget in seconds: of `--measure star` on points (auto: exact if
    /// its estimated cost fits, else certified bounds within it), and of the
    /// certified bounds of polylines (`--measure star|extreme`; on expiry the
    /// bounds reached are reported and the exit status is 1).
    #[arg(long, default_value_t = 60.0)]
    pub budget: f64,
    /// Seed of the heuristic lower bound (`--measure star`).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
}

/// `--method` of `--measure star` on points.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum StarMethodArg {
    /// Exact (DEM decomposition).
    Exact,
    /// Certified bracketing bounds to `--gap`.
    Bounds,
    /// Threshold-accepting lower bound.
    Heuristic,
    /// Exact when its estimated cost fits `--budget`, else bounds.
    Auto,
}

/// The rows of a CSV file, validated.
struct Table {
    /// Row-major coordinates.
    data: Vec<f64>,
    d: usize,
    /// `s` per row, when the file has an `s` column.
    s: Option<Vec<f64>>,
}

fn read_table(path: &PathBuf, polyline: bool) -> Result<Table, CliError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::usage(format!("{name}: cannot read the input file: {e}")))?;
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let (_, header) = lines.next().ok_or_else(|| {
        CliError::usage(format!(
            "{name}: empty file (a CSV header and data rows are needed)"
        ))
    })?;
    let cols: Vec<String> = header.split(',').map(|c| c.trim().to_string()).collect();
    let rows: Vec<(usize, Vec<&str>)> = lines
        .map(|(n, l)| (n, l.split(',').map(str::trim).collect()))
        .collect();
    let (first_line, first) = rows
        .first()
        .ok_or_else(|| CliError::usage(format!("{name}: no data rows after the header")))?;
    for (n, r) in &rows {
        if r.len() != cols.len() {
            return Err(CliError::usage(format!(
                "{name}:{n}: {} fields, the header has {} (every row needs one value per column)",
                r.len(),
                cols.len()
            )));
        }
    }
    // p1..pd when present, otherwise numeric columns (polylines: except s)
    let mut use_cols = vec![];
    for k in 1.. {
        match cols.iter().position(|c| *c == format!("p{k}")) {
            Some(i) => use_cols.push(i),
            None => break,
        }
    }
    let s_col = cols.iter().position(|c| c == "s");
    if use_cols.is_empty() {
        use_cols = (0..cols.len())
            .filter(|&i| first[i].parse::<f64>().is_ok() && !(polyline && Some(i) == s_col))
            .collect();
    }
    if use_cols.is_empty() {
        return Err(CliError::usage(format!(
            "{name}:{first_line}: no numeric columns (expected p1..pd or numbers)"
        )));
    }
    let d = use_cols.len();
    let mut data = Vec::with_capacity(rows.len() * d);
    let mut s = s_col.map(|_| Vec::with_capacity(rows.len()));
    for (n, r) in &rows {
        for &c in &use_cols {
            let v: f64 = r[c].parse().map_err(|_| {
                CliError::usage(format!(
                    "{name}:{n}:{}: `{}` is not a number (column `{}`)",
                    c + 1,
                    r[c],
                    cols[c]
                ))
            })?;
            if !v.is_finite() {
                return Err(CliError::usage(format!(
                    "{name}:{n}:{}: non-finite value {v} (column `{}`; coordinates must be finite, in [0, 1])",
                    c + 1,
                    cols[c]
                )));
            }
            if !(0.0..=1.0).contains(&v) {
                return Err(CliError::usage(format!(
                    "{name}:{n}:{}: value {v} is outside [0, 1] (column `{}`)",
                    c + 1,
                    cols[c]
                )));
            }
            data.push(v);
        }
        if let (Some(sv), Some(sc)) = (s.as_mut(), s_col) {
            let v: f64 = r[sc].parse().map_err(|_| {
                CliError::usage(format!(
                    "{name}:{n}:{}: `{}` is not a number (column `s`)",
                    sc + 1,
                    r[sc]
                ))
            })?;
            sv.push(v);
        }
    }
    Ok(Table { data, d, s })
}

fn lib_err(e: DiscrepancyError) -> CliError {
    match e {
        DiscrepancyError::Par(_) | DiscrepancyError::BudgetExhausted { .. } => {
            CliError::failure(e.to_string())
        }
        _ => CliError::usage(e.to_string()),
    }
}

/// `--budget` as a duration (a usage error unless a number of seconds > 0).
fn budget_secs(args: &DiscrepancyArgs) -> Result<Duration, CliError> {
    if !(args.budget.is_finite() && args.budget > 0.0 && args.budget < 1e9) {
        return Err(CliError::usage(format!(
            "--budget {}: must be a number of seconds > 0",
            args.budget
        )));
    }
    Ok(Duration::from_secs_f64(args.budget))
}

/// Star discrepancy of a point set (the `star` module).
fn star_points(p: &PointSet, par: Par, args: &DiscrepancyArgs) -> Result<StarReport, CliError> {
    let budget = budget_secs(args)?;
    let method = match args.method {
        StarMethodArg::Exact => StarMethod::Exact,
        StarMethodArg::Bounds => StarMethod::Bounds,
        StarMethodArg::Heuristic => StarMethod::Heuristic,
        StarMethodArg::Auto => StarMethod::Auto,
    };
    let opts = StarOptions {
        method,
        gap: args.gap,
        budget,
        par,
        seed: args.seed,
    };
    star_discrepancy_set(p, &opts).map_err(|e| match e {
        DiscrepancyError::TimeBudgetExceeded { .. } => CliError::failure(format!(
            "{e} (raise --budget, or use --method bounds or auto)"
        )),
        DiscrepancyError::Internal(_) => CliError::failure(e.to_string()),
        e => lib_err(e),
    })
}

fn star_json(r: &StarReport) -> String {
    let b = &r.attained;
    let corner: Vec<String> = b.corner.iter().map(|&c| json_num(c)).collect();
    format!(
        ", \"method\": \"{}\", \"box\": {{\"corner\": [{}], \"kind\": \"{}\", \"count\": {}, \"volume\": {}, \"local\": {}}}",
        r.method.name(),
        corner.join(", "),
        b.kind.name(),
        b.count,
        json_num(b.volume),
        json_num(b.local)
    )
}

struct Report {
    n: usize,
    d: usize,
    value: f64,
    lower: f64,
    upper: f64,
    exact: bool,
    squared: bool,
    /// Extra JSON fields (`--measure star` on points).
    extra: String,
}

fn json_num(x: f64) -> String {
    if x.is_finite() {
        format!("{x:?}")
    } else {
        "null".into()
    }
}

/// Run `ldc discrepancy`.
pub fn run(args: DiscrepancyArgs, out: &mut dyn Write) -> Result<(), CliError> {
    if !(args.gap > 0.0 && args.gap.is_finite()) {
        return Err(CliError::usage(format!(
            "--gap {}: must be a finite number > 0",
            args.gap
        )));
    }
    let par = match args.threads {
        None => Par::Auto,
        Some(0) => return Err(CliError::usage("--threads 0: need at least 1 thread")),
        Some(n) => Par::threads_n(n),
    };
    let polyline = args.kind == InputKind::Polyline;
    let t = read_table(&args.input, polyline)?;
    let d = t.d;
    let exact_report = |n, value: f64, squared| Report {
        n,
        d,
        value,
        lower: value,
        upper: value,
        exact: true,
        squared,
        extra: String::new(),
    };
    let pick = |squared_v: f64, scipy_squared: bool| -> (f64, bool) {
        match args.form {
            Form::Squared => (squared_v, true),
            Form::Root => (squared_v.max(0.0).sqrt(), false),
            Form::Scipy if scipy_squared => (squared_v, true),
            Form::Scipy => (squared_v.max(0.0).sqrt(), false),
        }
    };
    let report = if polyline {
        let mut c = Polyline::new(d).map_err(lib_err)?;
        let nrows = t.data.len() / d;
        for i in 1..nrows {
            if let Some(s) = &t.s {
                if s[i].to_bits() == s[i - 1].to_bits() {
                    continue; // a jump
                }
            }
            c.push(
                &t.data[(i - 1) * d..i * d],
                &t.data[i * d..(i + 1) * d],
                i - 1,
            )
            .map_err(lib_err)?;
        }
        c.check_nonempty()
            .map_err(|e| CliError::usage(format!("{}: {e}", args.input.display())))?;
        let n = c.segments();
        match args.measure {
            Measure::Star | Measure::Extreme => {
                let m = if args.measure == Measure::Star {
                    CurveMeasure::Star
                } else {
                    CurveMeasure::Extreme
                };
                let b = curve_discrepancy(
                    &c,
                    m,
                    CurveOptions {
                        gap: args.gap,
                        par,
                        time_budget: Some(budget_secs(&args)?),
                        ..CurveOptions::default()
                    },
                )
                .map_err(|e| match e {
                    DiscrepancyError::TimeBudgetBounds { .. } => {
                        CliError::failure(format!("{e} (raise --budget or --gap)"))
                    }
                    e => lib_err(e),
                })?;
                Report {
                    n,
                    d,
                    value: if b.exact { b.upper } else { 0.5 * (b.lower + b.upper) },
                    lower: b.lower,
                    upper: b.upper,
                    exact: b.exact,
                    squared: false,
                    extra: String::new(),
                }
            }
            Measure::Ergodic => {
                let v = ergodic_polyline(&c, ErgodicParams { modes: args.modes }, par).map_err(lib_err)?;
                let (v, sq) = pick(v, true);
                exact_report(n, v, sq)
            }
            m => {
                return Err(CliError::usage(format!(
                    "--measure {} is defined for point sets; use --as points (curves: star, extreme, ergodic)",
                    m.name()
                )))
            }
        }
    } else {
        let p = PointSet::new(t.data, d).map_err(lib_err)?;
        let n = p.n();
        let l2 = |k: L2Kind| -> Result<Report, CliError> {
            let v = l2_discrepancy(&p, k, par).map_err(lib_err)?;
            let (v, sq) = pick(v.squared(), k.scipy_squared());
            Ok(exact_report(n, v, sq))
        };
        match args.measure {
            Measure::L2Star => l2(L2Kind::L2Star)?,
            Measure::Centered => l2(L2Kind::Centered)?,
            Measure::WrapAround => l2(L2Kind::WrapAround)?,
            Measure::Mixture => l2(L2Kind::Mixture)?,
            Measure::Ergodic => {
                let v = ergodic_points(&p, ErgodicParams { modes: args.modes }, par)
                    .map_err(lib_err)?;
                let (v, sq) = pick(v, true);
                exact_report(n, v, sq)
            }
            Measure::Star => {
                let r = star_points(&p, par, &args)?;
                Report {
                    n,
                    d,
                    value: r.value,
                    lower: r.lower,
                    upper: r.upper.unwrap_or(f64::NAN),
                    exact: r.exact,
                    squared: false,
                    extra: star_json(&r),
                }
            }
            Measure::Extreme => {
                return Err(CliError::usage(
                    "--measure extreme is implemented for curves only; use --as polyline",
                ))
            }
        }
    };
    match args.format {
        Format::Json => writeln!(
            out,
            "{{\"measure\": \"{}\", \"n\": {}, \"d\": {}, \"value\": {}, \"lower\": {}, \"upper\": {}, \"exact\": {}, \"squared\": {}{}}}",
            args.measure.name(),
            report.n,
            report.d,
            json_num(report.value),
            json_num(report.lower),
            json_num(report.upper),
            report.exact,
            report.squared,
            report.extra
        )?,
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use crate::cli::main_with;
    use std::io::Write;

    fn run(args: &[&str]) -> (i32, String, String) {
        let mut out = vec![];
        let mut err = vec![];
        let mut full = vec!["ldc", "discrepancy"];
        full.extend_from_slice(args);
        let code = main_with(full, &mut out, &mut err);
        (
            code,
            String::from_utf8(out).unwrap(),
            String::from_utf8(err).unwrap(),
        )
    }

    fn file(name: &str, text: &str) -> String {
        let dir = std::env::temp_dir().join(format!("ldc-disc-cli-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join(name);
        std::fs::File::create(&p)
            .unwrap()
            .write_all(text.as_bytes())
            .unwrap();
        p.display().to_string()
    }

    fn field(json: &str, key: &str) -> String {
        let k = format!("\"{key}\": ");
        let i = json.find(&k).unwrap() + k.len();
        json[i..]
            .split([',', '}'])
            .next()
            .unwrap()
            .trim()
            .trim_matches('"')
            .to_string()
    }

    #[test]
    fn points_l2_and_ergodic() {
        let f = file("pts.csv", "label,x,y\na,0.5,0.5\n");
        let (c, o, e) = run(&["--input", &f, "--measure", "l2-star", "--form", "squared"]);
        assert_eq!(c, 0, "{e}");
        let v: f64 = field(&o, "value").parse().unwrap();
        assert!((v - (1.0 / 9.0 - 0.5 * 0.5625 + 0.25)).abs() < 1e-15);
        assert_eq!(field(&o, "squared"), "true");
        assert_eq!(field(&o, "exact"), "true");
        assert_eq!(field(&o, "d"), "2");
        let (c, o, _) = run(&["--input", &f, "--measure", "centered"]);
        assert_eq!((c, field(&o, "squared")), (0, "true".to_string()));
    }

    #[test]
    fn polyline_with_jump_convention() {
        // the diagonal in two pieces, then a jump (equal s) to a horizontal segment:
        // s column present; p1, p2 used.
        let f = file(
            "diag.csv",
            "s,p1,p2\n0,0,0\n0.7,0.5,0.5\n1.4142135623730951,1,1\n",
        );
        let (c, o, e) = run(&[
            "--input",
            &f,
            "--as",
            "polyline",
            "--measure",
            "star",
            "--threads",
            "2",
        ]);
        assert_eq!(c, 0, "{e}");
        let v: f64 = field(&o, "value").parse().unwrap();
        assert!((v - 0.25).abs() < 1e-15);
        assert_eq!(field(&o, "n"), "2");
        // a jump: rows 2 and 3 have equal s, so (1,1) -> (0, 0.3) is not joined
        let g = file("jump.csv", "s,p1,p2\n0,0,0\n1,1,1\n1,0,0.3\n2,1,0.3\n");
        let (c, o, _) = run(&["--input", &g, "--as", "polyline", "--measure", "ergodic"]);
        assert_eq!((c, field(&o, "n")), (0, "2".to_string()));
        let (c, o, _) = run(&[
            "--input",
            &g,
            "--as",
            "polyline",
            "--measure",
            "extreme",
            "--gap",
            "0.01",
        ]);
        assert_eq!(c, 0);
        let (lo, hi): (f64, f64) = (
            field(&o, "lower").parse().unwrap(),
            field(&o, "upper").parse().unwrap(),
        );
        // 2D curves: the extreme discrepancy is exact too
        assert_eq!(field(&o, "exact"), "true");
        assert!((hi - lo).abs() <= 0.0);
        let want = ldc_discrepancy::curve_extreme_exact_2d(
            &{
                let mut p = ldc_discrepancy::Polyline::new(2).unwrap();
                p.push(&[0.0, 0.0], &[1.0, 1.0], 0).unwrap();
                p.push(&[0.0, 0.3], &[1.0, 0.3], 2).unwrap();
                p
            },
            ldc_discrepancy::CurveOptions::default(),
        )
        .unwrap();
        assert!((hi - want.upper).abs() < 1e-15, "{hi} vs {want:?}");
    }

    #[test]
    fn reads_ldc_curve_polyline_output() {
        // class A wraps on both axes: the polyline output has jumps (equal s).
        let dir = std::env::temp_dir().join(format!("ldc-disc-cli-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("curve.csv").display().to_string();
        let mut out = vec![];
        let mut err = vec![];
        let args = [
            "ldc",
            "curve",
            "--class",
            "a",
            "--length",
            "10",
            "--polyline",
            "--out",
            &f,
        ];
        assert_eq!(
            main_with(args, &mut out, &mut err),
            0,
            "{}",
            String::from_utf8_lossy(&err)
        );
        let (c, o, e) = run(&["--input", &f, "--as", "polyline", "--measure", "star"]);
        assert_eq!(c, 0, "{e}");
        let v: f64 = field(&o, "value").parse().unwrap();
        // the same curve built by the library (MATH.md: about 0.046 at L = 10)
        let cc = ldc_cube::CubeCurve::<2>::class_a(ldc_cube::Direction::golden()).unwrap();
        let mut p = ldc_discrepancy::Polyline::new(2).unwrap();
        for (i, s) in cc.polyline(10.0).unwrap().enumerate() {
            p.push(s.a.as_slice(), s.b.as_slice(), i).unwrap();
        }
        let want = ldc_discrepancy::curve_star_exact_2d(&p, ldc_core::Par::Seq).unwrap();
        assert!((v - want).abs() < 1e-9, "{v} vs {want}");
        assert!((v - 0.046).abs() < 0.002);
    }

    #[test]
    fn bad_input_names_file_line_column() {
        let f = file("bad.csv", "p1,p2\n0.1,0.2\n0.3,1.5\n");
        let (c, o, e) = run(&["--input", &f, "--measure", "mixture"]);
        assert_eq!(c, 2);
        assert!(o.is_empty());
        assert!(e.contains("bad.csv:3:2") && e.contains("outside"), "{e}");
        let f = file("nan.csv", "p1,p2\nNaN,0.2\n");
        let (c, _, e) = run(&["--input", &f, "--measure", "mixture"]);
        assert!(
            c == 2 && e.contains("nan.csv:2:1") && e.contains("non-finite"),
            "{e}"
        );
        let f = file("ragged.csv", "p1,p2\n0.1,0.2\n0.3\n");
        let (c, _, e) = run(&["--input", &f, "--measure", "mixture"]);
        assert!(c == 2 && e.contains("ragged.csv:3"), "{e}");
        let f = file("empty.csv", "");
        let (c, _, e) = run(&["--input", &f, "--measure", "mixture"]);
        assert!(
            c == 2 && e.contains("empty.csv") && e.contains("empty"),
            "{e}"
        );
        let (c, o, e) = run(&["--input", "/nonexistent/x.csv", "--measure", "mixture"]);
        assert!(
            c == 2 && o.is_empty() && e.contains("/nonexistent/x.csv"),
            "{e}"
        );
    }

    #[test]
    fn star_points_methods() {
        // the single point (g, g): D* = g, attained by the open box [0,1) x [0,g)
        let g = (5f64.sqrt() - 1.0) / 2.0;
        let f = file("star.csv", &format!("p1,p2\n{g:?},{g:?}\n"));
        let (c, o, e) = run(&["--input", &f, "--measure", "star"]);
        assert_eq!(c, 0, "{e}");
        assert_eq!(field(&o, "method"), "exact");
        assert_eq!(field(&o, "exact"), "true");
        let v: f64 = field(&o, "value").parse().unwrap();
        assert!((v - g).abs() < 1e-15);
        assert_eq!(field(&o, "kind"), "open");
        let (c, o, e) = run(&[
            "--input",
            &f,
            "--measure",
            "star",
            "--method",
            "bounds",
            "--gap",
            "0.01",
        ]);
        assert_eq!(c, 0, "{e}");
        assert_eq!(field(&o, "method"), "bounds");
        assert_eq!(field(&o, "exact"), "false");
        let lo: f64 = field(&o, "lower").parse().unwrap();
        let up: f64 = field(&o, "upper").parse().unwrap();
        assert!(lo <= g && g <= up && up - lo <= 0.01);
        let (c, o, _) = run(&["--input", &f, "--measure", "star", "--method", "heuristic"]);
        assert_eq!(c, 0);
        assert_eq!(field(&o, "upper"), "null");
        let (c, o, e) = run(&["--input", &f, "--measure", "star", "--budget", "0"]);
        assert!(c == 2 && o.is_empty() && e.contains("--budget"), "{e}");
    }

    #[test]
    fn polyline_time_budget() {
        // a long 3D polyline (1200 pseudo-random vertices) to a tiny gap
        // under a 1 ms budget: the typed error, quickly, nothing on stdout
        let mut csv = String::from("p1,p2,p3\n");
        let mut x = 12345u64;
        for _ in 0..1200 {
            let mut row = vec![];
            for _ in 0..3 {
                x = x
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                row.push(format!("{:?}", (x >> 11) as f64 / (1u64 << 53) as f64));
            }
            csv.push_str(&row.join(","));
            csv.push('\n');
        }
        let f = file("long3d.csv", &csv);
        let t = std::time::Instant::now();
        for measure in ["star", "extreme"] {
            let (c, o, e) = run(&[
                "--input",
                &f,
                "--as",
                "polyline",
                "--measure",
                measure,
                "--gap",
                "1e-9",
                "--budget",
                "0.001",
            ]);
            assert!(c == 1 && o.is_empty(), "{measure}: {c} {o} {e}");
            assert!(e.contains("time budget") && e.contains("--budget"), "{e}");
        }
        assert!(t.elapsed().as_secs() < 60);
        let (c, o, e) = run(&[
            "--input",
            &f,
            "--as",
            "polyline",
            "--measure",
            "star",
            "--budget",
            "0",
        ]);
        assert!(c == 2 && o.is_empty() && e.contains("--budget"), "{e}");
    }
}
