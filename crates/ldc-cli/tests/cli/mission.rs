//! `ldc drive`, `ldc export`, `ldc split` end to end: the limits and
//! standoffs on the rows, the refusals, and the exports read back with a
//! general JSON reader.

use super::*;

const PHI: f64 = 1.618_033_988_749_895;

/// The README's vehicle limits (`vmax`, `amax`, `alat`).
const LIMITS: [&str; 6] = ["--vmax", "1", "--amax", "0.5", "--alat", "0.5"];

/// `# key = value` lines.
type Notes = Vec<(String, String)>;

/// `# key = value` lines and the CSV after them.
fn notes_and_rows(text: &str) -> (Notes, Vec<String>, Vec<Vec<f64>>) {
    let notes = text
        .lines()
        .filter_map(|l| l.strip_prefix("# "))
        .filter_map(|l| l.split_once(" = "))
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect();
    let csv: String = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| format!("{l}\n"))
        .collect();
    let (h, r) = parse_csv(&csv);
    (notes, h, r)
}

fn note(notes: &[(String, String)], key: &str) -> f64 {
    let v = &notes
        .iter()
        .find(|n| n.0 == key)
        .unwrap_or_else(|| panic!("{key}: {notes:?}"))
        .1;
    v.split_whitespace().next().unwrap().parse().unwrap()
}

fn billiard(length: &str) -> String {
    temp(
        &format!("billiard-{length}.csv"),
        ok(&["curve", "--class", "c", "--length", length, "--polyline"]),
    )
}

#[test]
fn drive_respects_its_limits_and_prints_the_golden_standoffs() {
    let input = billiard("30");
    let r = 0.01;
    let text = ok(&[
        "drive",
        "--input",
        &input,
        "--turn-radius",
        "0.01",
        "--sensor-radius",
        "0.005",
        "--vmax",
        "1",
        "--amax",
        "0.5",
        "--alat",
        "0.5",
    ]);
    let (notes, header, rows) = notes_and_rows(&text);
    assert_eq!(header, ["t", "s", "x1", "x2", "heading", "v", "kappa"]);
    // docs/missions.md eq. 4.1: R (sqrt(1 + phi^2) - 1) at vertical walls
    let sv = note(&notes, "standoff vertical walls");
    let sh = note(&notes, "standoff horizontal walls");
    assert!(
        (sv / r - ((1.0 + PHI * PHI).sqrt() - 1.0)).abs() < 1e-9,
        "{sv}"
    );
    assert!(
        (sh / r - ((1.0 + 1.0 / (PHI * PHI)).sqrt() - 1.0)).abs() < 1e-9,
        "{sh}"
    );
    assert!((note(&notes, "uncovered band vertical walls") - (sv - 0.005)).abs() < 1e-15);
    assert_eq!(note(&notes, "uncovered band horizontal walls"), 0.0);
    for w in rows.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        if b[0] > a[0] + 1e-9 {
            assert!(((b[5] - a[5]) / (b[0] - a[0])).abs() <= 0.5 + 1e-9);
        }
    }
    for q in &rows {
        assert!(q[6].abs() <= 1.0 / r + 1e-12);
        assert!(q[5] * q[5] * q[6].abs() <= 0.5 + 1e-9);
        assert!((0.0..=1.0).contains(&q[2]) && (0.0..=1.0).contains(&q[3]));
    }
    assert!((rows.last().unwrap()[0] - note(&notes, "time")).abs() < 1e-9);
}

#[test]
fn overfly_moves_the_band_outside_the_square() {
    let input = billiard("30");
    let text = ok(&[
        "drive",
        "--input",
        &input,
        "--turn-radius",
        "0.01",
        "--sensor-radius",
        "0.005",
        "--overfly",
        "auto",
    ]);
    let (notes, header, rows) = notes_and_rows(&text);
    assert_eq!(header, ["s", "x1", "x2", "heading", "kappa"]);
    let e = note(&notes, "overfly margin");
    assert!(
        (e - (0.01 * ((1.0 + PHI * PHI).sqrt() - 1.0) - 0.005)).abs() < 1e-12,
        "{e}"
    );
    // the apexes at the vertical walls of the grown square sit at
    // -e + standoff = r: the sensor just reaches the unit square's wall
    // (rows in turns, 0.05 rad apart: within R (1 - cos 0.025) = 3.2e-6 of the apex)
    let min_x = rows
        .iter()
        .filter(|q| q[4] != 0.0)
        .map(|q| q[1])
        .fold(f64::INFINITY, f64::min);
    assert!((0.005 - 1e-12..0.005 + 3.2e-6).contains(&min_x), "{min_x}");
    assert!(refused(&[
        "drive",
        "--input",
        &input,
        "--turn-radius",
        "0.01",
        "--overfly",
        "auto"
    ])
    .contains("--sensor-radius"));
}

#[test]
fn drive_refusals_name_the_corner_and_what_fits() {
    let zig = temp("zig.csv", "x1,x2\n0,0\n2,0\n2,0.5\n4,0.5\n");
    let e = refused(&["drive", "--input", &zig, "--turn-radius", "0.3"]);
    assert!(
        e.contains("zig.csv:3")
            && e.contains("largest turn radius with which every turn fits is 0.250000000"),
        "{e}"
    );
    let back = temp("back.csv", "x1,x2\n0,0\n1,0\n0.5,0\n");
    assert!(refused(&["drive", "--input", &back, "--turn-radius", "0.1"]).contains("reversal"));
    let jump = temp("jump.csv", "s,x1,x2\n0,0,0\n1,1,0\n1,0,0\n2,1,0\n");
    assert!(refused(&["drive", "--input", &jump, "--turn-radius", "0.1"]).contains("jump"));
    assert!(refused(&[
        "drive",
        "--input",
        &zig,
        "--turn-radius",
        "0.1",
        "--vmax",
        "1"
    ])
    .contains("go together"));
    assert!(refused(&["drive", "--input", &zig, "--turn-radius", "0"]).contains("turn-radius"));
    assert!(refused(&[
        "drive",
        "--input",
        &zig,
        "--turn-radius",
        "0.1",
        "--vmax",
        "0",
        "--amax",
        "1",
        "--alat",
        "1"
    ])
    .contains("vmax"));
}

#[test]
fn drive_checks_turns_against_a_floor_plan() {
    let map = temp("pillar.txt", "....\n.##.\n.##.\n....\n");
    let p = temp("around.csv", "x1,x2\n0.5,0.9\n3.1,0.9\n3.1,3.5\n");
    let e = refused(&[
        "drive",
        "--input",
        &p,
        "--turn-radius",
        "1",
        "--domain",
        &format!("grid:{map}"),
    ]);
    assert!(
        e.contains("around.csv:3") && e.contains("leaves free space"),
        "{e}"
    );
    ok(&[
        "drive",
        "--input",
        &p,
        "--turn-radius",
        "0.1",
        "--domain",
        &format!("grid:{map}"),
    ]);
}

/// A lawnmower planned for a turning radius above half its pass spacing
/// drives to its end under that radius, the plain one is refused at its
/// first U-turn; the pass order is the only difference.
#[test]
fn lawnmower_for_a_turning_radius_drives_to_its_end() {
    let field = temp("field12.txt", "............\n".repeat(12));
    let domain = format!("grid:{field}");
    let plan = |rho: &[&str]| {
        let mut a = vec![
            "baseline",
            "--pattern",
            "boustrophedon",
            "--domain",
            &domain,
            "--radius",
            "0.5",
        ];
        a.extend_from_slice(rho);
        let text = ok(&a);
        let (_, _, rows) = notes_and_rows(&text);
        (temp(&format!("lm{}.csv", rho.len()), text), rows)
    };
    let (plain, plain_rows) = plan(&[]);
    let (skip, skip_rows) = plan(&["--turn-radius", "1"]);
    // the same passes (12 of 12 m), in another order: longer steps between
    let pass_len = |rows: &[Vec<f64>]| rows.windows(2).filter(|w| w[0][4] == w[1][4]).count();
    assert_eq!((pass_len(&plain_rows), pass_len(&skip_rows)), (12, 12));
    let drive = |input: &str| {
        let mut a = vec![
            "drive",
            "--input",
            input,
            "--turn-radius",
            "1",
            "--domain",
            &domain,
        ];
        a.extend_from_slice(&LIMITS);
        run(&a)
    };
    let (code, _, e) = drive(&plain);
    assert!(code == 2 && e.contains("does not fit"), "{e}");
    let (code, out, e) = drive(&skip);
    assert_eq!(code, 0, "{e}");
    let (_, header, rows) = notes_and_rows(&out);
    let s = header.iter().position(|h| h == "s").unwrap();
    let want = skip_rows.last().unwrap()[0];
    // fillets shorten each U-turn by (4 - pi) rho: 11 U-turns
    let got = rows.last().unwrap()[s];
    let fillets = 11.0 * (4.0 - std::f64::consts::PI);
    assert!(
        (got - (want - fillets)).abs() < 1e-6,
        "{got} vs {want} - {fillets}"
    );
    let e = refused(&[
        "baseline",
        "--pattern",
        "spiral",
        "--radius",
        "0.1",
        "--turn-radius",
        "1",
    ]);
    assert!(e.contains("only the boustrophedon"), "{e}");
    let e = refused(&[
        "baseline",
        "--pattern",
        "boustrophedon",
        "--radius",
        "0.1",
        "--turn-radius=-1",
    ]);
    assert!(e.contains("--turn-radius -1"), "{e}");
}

fn timed_path() -> String {
    let input = billiard("12");
    temp(
        "timed.csv",
        ok(&[
            "drive",
            "--input",
            &input,
            "--turn-radius",
            "0.02",
            "--vmax",
            "1",
            "--amax",
            "0.5",
            "--alat",
            "0.5",
        ]),
    )
}

#[test]
fn exports_carry_times_and_refuse_what_they_cannot_hold() {
    let timed = timed_path();
    let origin = "47.3977,8.5456,488";
    // nav_msgs/Path: stamps from t, unit quaternions about z
    let y = ok(&[
        "export", "--input", &timed, "--format", "nav-path", "--frame", "odom", "--ds", "0.05",
    ]);
    assert!(y.contains("frame_id: odom") && y.contains("poses:") && y.contains("nanosec:"));
    // GeoJSON: lon first, times and speeds as properties
    let g = json(&ok(&[
        "export", "--input", &timed, "--format", "geojson", "--origin", origin,
    ]));
    let f = &g["features"][0];
    let n = f["geometry"]["coordinates"].as_array().unwrap().len();
    assert_eq!(f["properties"]["times"].as_array().unwrap().len(), n);
    assert_eq!(f["properties"]["speeds"].as_array().unwrap().len(), n);
    assert!(g.get("crs").is_none());
    assert!((f["geometry"]["coordinates"][0][0].as_f64().unwrap() - 8.5456).abs() < 1e-4);
    // QGroundControl: takeoff, speed, waypoints, return
    let p = json(&ok(&[
        "export",
        "--input",
        &timed,
        "--format",
        "qgc-plan",
        "--origin",
        origin,
        "--firmware",
        "ardupilot",
    ]));
    let items = p["mission"]["items"].as_array().unwrap();
    assert_eq!(items.len(), n + 3);
    assert_eq!(p["mission"]["firmwareType"], 3);
    assert_eq!(p["geoFence"]["polygons"][0]["inclusion"], true);
    let e = refused(&[
        "export",
        "--input",
        &timed,
        "--format",
        "qgc-plan",
        "--origin",
        origin,
        "--max-items",
        "10",
    ]);
    assert!(e.contains(&format!("needs {} mission items", n + 3)), "{e}");
    let w = ok(&[
        "export", "--input", &timed, "--format", "wpl", "--origin", origin,
    ]);
    assert!(w.starts_with("QGC WPL 110\n"));
    assert_eq!(w.lines().count(), n + 5);
    for f in ["geojson", "qgc-plan", "wpl"] {
        assert!(refused(&["export", "--input", &timed, "--format", f]).contains("--origin"));
    }
}

#[test]
fn split_among_robots_and_batteries() {
    let input = billiard("10");
    let r = json(&ok(&[
        "split", "--input", &input, "--robots", "3", "--radius", "0.05",
    ]));
    let d = r["closest_approach"]["distance"].as_f64().unwrap();
    assert!((0.0..1.5).contains(&d));
    assert_eq!(r["pieces"].as_array().unwrap().len(), 3);
    let u = r["union_coverage"].as_f64().unwrap();
    for p in r["pieces"].as_array().unwrap() {
        assert!(p["coverage"].as_f64().unwrap() <= u + 1e-3);
    }
    // the fleet against time: grows, and at the end the robots have
    // driven the whole path between them (computed as three runs with
    // jumps, against the path in one run)
    let f = r["fleet_coverage"].as_array().unwrap();
    assert_eq!(f.len(), 10);
    let c: Vec<f64> = f.iter().map(|p| p["coverage"].as_f64().unwrap()).collect();
    assert!(c.windows(2).all(|w| w[0] <= w[1]), "{c:?}");
    assert_eq!(f[9]["time"], r["length_each"]);
    assert!((c[9] - u).abs() < 1e-6, "{} against {u}", c[9]);
    // the first moment: three robots have driven a tenth of a share each,
    // a thirtieth of the path, which covers less than the pieces do
    let least = r["pieces"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["coverage"].as_f64().unwrap());
    assert!(c[0] > 0.0 && c[0] < least.fold(1.0, f64::min));
    let b = json(&ok(&["split", "--input", &input, "--battery", "4"]));
    assert_eq!(b["sorties"], 3);
    let s = b["pieces"].as_array().unwrap();
    assert_eq!(s[0]["end"], s[1]["start"]);
    assert!(refused(&["split", "--input", &input]).contains("--robots"));
    assert!(refused(&["split", "--input", &input, "--robots", "0"]).contains("--robots"));
}

#[test]
fn coverage_by_time_of_a_timed_path() {
    let timed = timed_path();
    let r = json(&ok(&[
        "coverage", "--input", &timed, "--radius", "0.02", "--time", "1,5,20",
    ]));
    let total = r["time"].as_f64().unwrap();
    let pts = r["coverage_by_time"].as_array().unwrap();
    assert_eq!(pts.len(), 3);
    // a robot at most 1 m/s has driven at most t metres by time t
    for p in pts {
        assert!(p["length"].as_f64().unwrap() <= p["time"].as_f64().unwrap() + 1e-9);
    }
    let f: Vec<f64> = pts
        .iter()
        .map(|p| p["fraction"].as_f64().unwrap())
        .collect();
    assert!(f[0] <= f[1] && f[1] <= f[2]);
    assert!(total > 12.0);
    let plain = billiard("5");
    assert!(
        refused(&["coverage", "--input", &plain, "--radius", "0.02", "--time", "1"])
            .contains("no t column")
    );
}
