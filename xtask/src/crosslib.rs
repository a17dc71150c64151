//! Cross-library section: one point set (the unscrambled Halton set of
//! 1000 points in d = 2 and 5) scored by every kernel, the exact rational
//! value beside ours, scipy's, DiceDesign's, SSJ's, QMCPy's and DEM's. The
//! exact and the peers' values are committed fixtures
//! (`docs/crosslib/values_*.csv`, written once by the scripts beside them,
//! which name the versions); this section computes ours, checks ours and
//! every peer's against the exact value within each one's rounding bound,
//! and writes the table to `docs/crosslib.md`.

use crate::report::Report;
use ldcurves::discrepancy::{l2_evaluate, L2Kind, L2Method, PointSet, Weights};
use ldcurves::prelude::Par;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The point counts and dimensions of the fixture's sets.
const N: usize = 1000;
const DIMS: [usize; 2] = [2, 5];

/// The peers, by the name of their values file, with the column title.
const PEERS: [(&str, &str); 5] = [
    ("scipy", "scipy"),
    ("dicedesign", "DiceDesign"),
    ("ssj", "SSJ"),
    ("qmcpy", "QMCPy"),
    ("dem", "DEM"),
];

/// A row of the table: its name in the fixtures, what it is, and how we
/// compute it (`None`: the exact star discrepancy).
struct Row {
    name: &'static str,
    what: &'static str,
    l2: Option<(L2Kind, bool)>,
    /// `max_x K(x, x)` of the one-coordinate kernel the pair term
    /// multiplies (`1 + eta` with unit product weights, `eta` for the
    /// classical L2-star and unanchored forms): docs/qmc.md table 1's
    /// `eta(x, x)` column. A positive semi-definite kernel has
    /// `|K(x, y)| <= max_x K(x, x)`, so `M^d` bounds every pair term and
    /// every single-sum term (`|p(x)| = |int eta(x, y) dy| <= max eta`).
    m: f64,
}

fn rows() -> Vec<Row> {
    use std::f64::consts::PI;
    let zeta = |alpha: u8| match alpha {
        2 => PI.powi(2) / 6.0,
        4 => PI.powi(4) / 90.0,
        _ => PI.powi(6) / 945.0,
    };
    let row = |name, what, kind, unit, m| Row {
        name,
        what,
        l2: Some((kind, unit)),
        m,
    };
    // `eta(x, x) = 2 zeta(alpha)` (docs/qmc.md table 1)
    let periodic = |alpha: u8, name, what| {
        let m = 1.0 + 2.0 * zeta(alpha);
        row(name, what, L2Kind::Periodic(alpha), false, m)
    };
    vec![
        row("CD", "centered", L2Kind::Centered, false, 1.5),
        row("WD", "wrap-around", L2Kind::WrapAround, false, 1.5),
        row("MD", "mixture", L2Kind::Mixture, false, 15.0 / 8.0),
        row("L2-star", "Warnock", L2Kind::L2Star, false, 1.0),
        row(
            "M2",
            "modified: the L2-star kernel, unit product weights",
            L2Kind::L2Star,
            true,
            2.0,
        ),
        row(
            "L2",
            "unanchored, Morokoff-Caflisch",
            L2Kind::Unanchored,
            false,
            0.25,
        ),
        row("S2", "symmetric", L2Kind::Symmetric, false, 2.0),
        periodic(2, "P2", "periodic, alpha = 2"),
        periodic(4, "P4", "periodic, alpha = 4"),
        periodic(6, "P6", "periodic, alpha = 6"),
        Row {
            name: "star",
            what: "star discrepancy, sup over anchored boxes",
            l2: None,
            m: 1.0,
        },
    ]
}

/// The form a library returns a value in.
#[derive(Clone, Copy, PartialEq)]
enum Form {
    Squared,
    Root,
    /// A supremum (the star discrepancy), printed by DEM with `%g`.
    Sup,
}

/// One peer's values: `(kernel, d) -> (form, value)`, and its `#` line.
struct Peer {
    title: &'static str,
    version: String,
    values: BTreeMap<(String, usize), (Form, f64)>,
}

/// A path of the repository.
fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

/// The fixtures' folder.
fn dir() -> PathBuf {
    repo("docs/crosslib")
}

fn read_points(d: usize) -> Result<PointSet<'static>, String> {
    let path = dir().join(format!("halton_d{d}.csv"));
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut flat = Vec::with_capacity(N * d);
    for (i, line) in text.lines().enumerate() {
        let row: Result<Vec<f64>, _> = line.split(',').map(str::parse).collect();
        match row {
            Ok(r) if r.len() == d => flat.extend(r),
            _ => {
                return Err(format!(
                    "{}: row {} is not {d} numbers",
                    path.display(),
                    i + 1
                ))
            }
        }
    }
    if flat.len() != N * d {
        return Err(format!(
            "{}: {} rows, expected {N}",
            path.display(),
            flat.len() / d
        ));
    }
    PointSet::new(flat, d).map_err(|e| format!("{}: {e}", path.display()))
}

fn read_peer(file: &str, title: &'static str) -> Result<Peer, String> {
    let path = dir().join(format!("values_{file}.csv"));
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut peer = Peer {
        title,
        version: String::new(),
        values: BTreeMap::new(),
    };
    for line in text.lines() {
        if let Some(v) = line.strip_prefix("# ") {
            peer.version = v.to_string();
            continue;
        }
        let bad = || format!("{}: bad row `{line}` (kernel,d,form,value)", path.display());
        let f: Vec<&str> = line.split(',').collect();
        let [kernel, d, form, value] = f[..] else {
            return Err(bad());
        };
        let form = match form {
            "squared" => Form::Squared,
            "root" => Form::Root,
            "sup" => Form::Sup,
            _ => return Err(bad()),
        };
        let d: usize = d.parse().map_err(|_| bad())?;
        let value: f64 = value.parse().map_err(|_| bad())?;
        peer.values.insert((kernel.to_string(), d), (form, value));
    }
    Ok(peer)
}

/// Our value of a row by `method`: `D^2`, or the exact star discrepancy.
fn ours(row: &Row, p: &PointSet, method: L2Method) -> Result<f64, String> {
    match row.l2 {
        Some((kind, unit)) => {
            let w = if unit {
                Weights::Product(vec![1.0; p.d()])
            } else {
                Weights::Classical
            };
            l2_evaluate(p, kind, &w, method, Par::Auto)
                .map(|v| v.squared())
                .map_err(|e| format!("{}: {e}", row.name))
        }
        None => Ok(crate::discrepancy::star_value(p)),
    }
}

/// The unit roundoff.
const U: f64 = f64::EPSILON / 2.0;

/// The operations of one pair or single-sum term: a coordinate factor
/// takes at most 8 (the mixture's), the product `d - 1` more, plus slack.
fn term_ops(d: usize) -> f64 {
    (8 * d + 20) as f64
}

/// Worst-case rounding bound of a double-precision evaluation of (1) of
/// docs/qmc.md by plain loops (Higham, Accuracy and Stability of Numerical
/// Algorithms, 2002, eq. 4.4: recursive summation of `N` terms errs by at
/// most `(N - 1) u sum |t|`): `n^2` pair terms and `2n` single-sum terms
/// of magnitude at most `M^d`, each term off by at most `k u M^d` for its
/// `k` operations, and a dozen operations combining the sums. A root `r`
/// returned and squared here adds `3u D^2`. Pairwise summation (numpy's)
/// has a smaller bound, so this one holds for every peer.
fn peer_bound(n: usize, d: usize, m: f64, d2: f64, form: Form) -> f64 {
    let n = n as f64;
    let sums = n * n + 2.0 * n + 3.0 * term_ops(d) + 12.0;
    let root = if form == Form::Root {
        3.0 * U * d2
    } else {
        0.0
    };
    1.01 * (U * m.powi(d as i32) * sums + root)
}

/// Our bound, either method: the terms rounded once per operation
/// (`3k u M^d` over the pair and single sums), summed exactly
/// (`L2Method::Exact`), compensated (the double sum: `2u |S|` more, and
/// `O(n^2 u^2)`) or from exact fixed-point moments (the 2D sweeps).
fn ours_bound(d: usize, m: f64) -> f64 {
    1.01 * (3.0 * term_ops(d) + 8.0) * U * m.powi(d as i32)
}

/// Half a unit in the sixth significant digit of `v` (DEM prints `%g`).
fn half_sixth_digit(v: f64) -> f64 {
    0.5 * 10f64.powi(v.abs().log10().floor() as i32 - 5) * (1.0 + 1e-9)
}

/// A value's cell, `(D^2 - exact) / exact` or `same bits`, and its
/// deviation over `bound` (the exact value's own rounding, `u/2`, added).
fn deviation(d2: f64, exact: f64, bound: f64) -> (String, f64) {
    let text = if d2.to_bits() == exact.to_bits() {
        "same bits".to_string()
    } else {
        format!("{:+.1e}", (d2 - exact) / exact)
    };
    (text, (d2 - exact).abs() / (bound + 0.5 * U * exact))
}

/// One peer's cell and `|deviation| / bound`.
fn peer_cell(row: &Row, d: usize, exact: f64, form: Form, v: f64) -> (String, f64) {
    if form == Form::Sup {
        return (
            format!("{v} (`%g`)"),
            (v - exact).abs() / half_sixth_digit(v),
        );
    }
    let d2 = if form == Form::Root { v * v } else { v };
    let (text, ratio) = deviation(d2, exact, peer_bound(N, d, row.m, exact, form));
    if v < 0.0 || (form == Form::Root && v == 0.0) {
        (format!("{text} (returned {v})"), ratio)
    } else {
        (text, ratio)
    }
}

/// Run the section: read the fixtures, compute ours, check, write the table.
/// `--quick` leaves out the exact star discrepancy in `d = 5` (12 s of
/// the section's 13) and does not rewrite the page.
pub fn run(r: &mut Report, quick: bool) {
    r.section_beyond("Cross-library table: one Halton set scored by every kernel, exact rational values beside ours, scipy, DiceDesign, SSJ, QMCPy and DEM (docs/crosslib.md)");
    if let Err(e) = checked(r, quick) {
        r.claim(
            "the cross-library fixtures read",
            "docs/crosslib/",
            e,
            "no error".into(),
            false,
        );
    }
}

/// The worst `|deviation| / bound` of a column and how many cells it has.
#[derive(Clone, Copy, Default)]
struct Worst(f64, usize);

impl Worst {
    fn add(&mut self, ratio: f64) {
        self.0 = self.0.max(ratio);
        self.1 += 1;
    }
}

fn checked(r: &mut Report, quick: bool) -> Result<(), String> {
    let exact = read_peer("exact", "exact")?;
    let peers: Vec<Peer> = PEERS
        .iter()
        .map(|(f, t)| read_peer(f, t))
        .collect::<Result<_, _>>()?;
    // the worst cells of our two columns, then of each peer's
    let mut worst = vec![Worst::default(); 2 + peers.len()];
    let mut tables = String::new();
    for d in DIMS {
        crate::report::progress(&format!("cross-library table, d = {d}"));
        tables += &table(d, &exact, &peers, &mut worst, quick && d > 2)?;
    }
    claims(r, &peers, &worst);
    let md = page(&peers, &tables);
    r.tables.push(("Cross-library table".into(), tables));
    if quick {
        return Ok(());
    }
    write_page(&md)
}

/// The table of one dimension; each cell's `|deviation| / bound` into
/// `worst` (our two columns, then the peers); `no_star`: without the star row.
fn table(
    d: usize,
    exact: &Peer,
    peers: &[Peer],
    worst: &mut [Worst],
    no_star: bool,
) -> Result<String, String> {
    let p = read_points(d)?;
    let titles: Vec<&str> = peers.iter().map(|p| p.title).collect();
    let mut t = format!(
        "\n## d = {d}\n\n| kernel | exact `D^2` (`D*` for star) | ours | ours, `--exact` | {} |\n|---|---|---|---|{}\n",
        titles.join(" | "),
        "---|".repeat(peers.len())
    );
    for row in rows().iter().filter(|r| r.l2.is_some() || !no_star) {
        let key = (row.name.to_string(), d);
        let (reference, mut line) = match row.l2 {
            Some(_) => {
                let &(_, e) = exact
                    .values
                    .get(&key)
                    .ok_or_else(|| format!("values_exact.csv has no {} in d = {d}", row.name))?;
                let mut cells = String::new();
                for (k, method) in [L2Method::Auto, L2Method::Exact].into_iter().enumerate() {
                    let (text, ratio) = deviation(ours(row, &p, method)?, e, ours_bound(d, row.m));
                    worst[k].add(ratio);
                    cells += &format!(" {text} |");
                }
                (e, cells)
            }
            None => (ours(row, &p, L2Method::Auto)?, " exact | - |".to_string()),
        };
        for (k, peer) in peers.iter().enumerate() {
            let cell = peer
                .values
                .get(&key)
                .map(|&(form, v)| peer_cell(row, d, reference, form, v));
            if let Some((_, ratio)) = cell {
                worst[2 + k].add(ratio);
            }
            line += &format!(" {} |", cell.map_or("-".into(), |c| c.0));
        }
        t += &format!("| {} ({}) | {reference:.16e} |{line}\n", row.name, row.what);
    }
    Ok(t)
}

/// One claim per column: ours (both methods) and each peer.
fn claims(r: &mut Report, peers: &[Peer], worst: &[Worst]) {
    let claim = |r: &mut Report, text: String, threshold: &str, w: Worst| {
        r.claim(
            &text,
            "docs/crosslib.md",
            format!("{:.1e} of the bound", w.0),
            format!("<= 1 ({threshold})"),
            w.1 > 0 && w.0 <= 1.0,
        );
    };
    for (k, how) in ["default algorithm", "--exact"].into_iter().enumerate() {
        let text = format!(
            "our {} L2 values ({how}) equal the exact rational ones within our rounding bound",
            worst[k].1
        );
        claim(
            r,
            text,
            "each term rounded once per operation: 3k u M^d",
            worst[k],
        );
    }
    for (peer, &w) in peers.iter().zip(&worst[2..]) {
        if peer.title == "DEM" {
            let text = format!(
                "DEM's exact star discrepancy ({} values) equals ours to the six digits it prints",
                w.1
            );
            claim(r, text, "half a unit of the sixth digit", w);
        } else {
            let text = format!(
                "{}'s {} values equal the exact ones within its worst-case rounding bound",
                peer.title, w.1
            );
            claim(
                r,
                text,
                "Higham's recursive-summation bound, n^2 terms of at most M^d",
                w,
            );
        }
    }
}

/// `docs/crosslib.md`, rewritten only when its text changes.
fn write_page(md: &str) -> Result<(), String> {
    let path = repo("docs/crosslib.md");
    if std::fs::read_to_string(&path).ok().as_deref() != Some(md) {
        std::fs::write(&path, md).map_err(|e| format!("{}: {e}", path.display()))?;
        crate::report::say("  updated docs/crosslib.md");
    }
    Ok(())
}

fn page(peers: &[Peer], tables: &str) -> String {
    let versions: String = peers
        .iter()
        .map(|p| format!("- **{}**: {}\n", p.title, p.version))
        .collect();
    format!(
        "{}\n\nThe peers' versions, as their fixture files record them:\n\n{versions}{tables}",
        include_str!("crosslib_intro.md").trim_end()
    )
}
