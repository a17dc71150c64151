//! Every format: round trip through its own text, the format's rules read
//! with a general JSON/YAML reader, and geographic round trips.

use super::golden_billiard;
use ldc_mission::export::{geojson, nav_path, qgc, wpl, Origin, Track};
use ldc_mission::*;
use serde_json::Value;

const ZURICH: &str = "47.3977,8.5456,488";

/// A timed path: the golden billiard in a 10 m square, R = 0.4.
fn timed() -> Track {
    let path = drive(
        &golden_billiard(40.0, 10.0),
        &TurnShape {
            radius: 0.4,
            sigma: None,
        },
    )
    .unwrap();
    let prof = speed_profile(
        &path,
        &Limits {
            vmax: 1.0,
            amax: 0.5,
            alat: 0.5,
        },
    )
    .unwrap();
    let rows = prof.rows_by_length(&path, None, 0.2);
    Track {
        x: rows.iter().map(|r| r.x).collect(),
        heading: rows.iter().map(|r| r.heading).collect(),
        t: Some(rows.iter().map(|r| r.t).collect()),
        v: Some(rows.iter().map(|r| r.v).collect()),
    }
}

/// A 10 km mission: a square spiral out to 5 km from the origin.
fn ten_km() -> Track {
    let mut x = vec![];
    for k in 0..20 {
        let r = 250.0 * (k + 1) as f64;
        x.extend([[r, -r], [r, r], [-r, r], [-r, -r]]);
    }
    Track::from_polyline(x).unwrap()
}

/// Equal JSON values, numbers to 1e-15 relative (serde_json's default
/// float parser may be one ulp off the shortest representation).
fn assert_close(a: &Value, b: &Value) {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!((x - y).abs() <= 1e-15 * x.abs().max(y.abs()), "{x} {y}");
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len());
            x.iter().zip(y).for_each(|(p, q)| assert_close(p, q));
        }
        (Value::Object(x), Value::Object(y)) => {
            assert_eq!(x.keys().collect::<Vec<_>>(), y.keys().collect::<Vec<_>>());
            x.iter().for_each(|(k, p)| assert_close(p, &y[k]));
        }
        _ => assert_eq!(a, b),
    }
}

fn max_err(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(p, q)| (p[0] - q[0]).hypot(p[1] - q[1]))
        .fold(0.0, f64::max)
}

#[test]
fn nav_path_round_trip_quaternions_stamps_and_spacing() {
    let tr = timed();
    let p = nav_path::nav_path(&tr, "map", Some(0.05)).unwrap();
    let text = nav_path::to_yaml(&p).unwrap();
    assert_eq!(nav_path::from_yaml(&text).unwrap(), p);
    // the rules, read as plain YAML values
    let v: serde_yaml_ng::Value = serde_yaml_ng::from_str(&text).unwrap();
    assert_eq!(v["header"]["frame_id"].as_str(), Some("map"));
    let poses = v["poses"].as_sequence().unwrap();
    assert_eq!(poses.len(), p.poses.len());
    for (k, q) in p.poses.iter().enumerate() {
        let o = q.pose.orientation;
        assert_eq!((o.x, o.y), (0.0, 0.0));
        assert!((o.z * o.z + o.w * o.w - 1.0).abs() < 1e-15);
        assert!(o.w >= 0.0 || o.z.abs() > 0.0);
        let _ = k;
    }
    // every row of the track is a pose, with its heading and time
    let mut j = 0;
    for (k, x) in tr.x.iter().enumerate() {
        while p.poses[j].pose.position.x != x[0] || p.poses[j].pose.position.y != x[1] {
            j += 1;
        }
        let q = &p.poses[j];
        assert!(angle_diff(q.pose.orientation.to_yaw(), tr.heading[k]).abs() < 1e-12);
        assert!((q.header.stamp.secs() - tr.t.as_ref().unwrap()[k]).abs() < 1e-9);
    }
    // and consecutive poses are at most ds apart
    for w in p.poses.windows(2) {
        let (a, b) = (w[0].pose.position, w[1].pose.position);
        assert!((a.x - b.x).hypot(a.y - b.y) <= 0.05 + 1e-12);
        assert!(w[1].header.stamp.secs() >= w[0].header.stamp.secs());
    }
    assert!(nav_path::nav_path(&tr, "map", Some(0.0)).is_err());
}

#[test]
fn geojson_follows_rfc_7946_and_maps_back_within_a_centimetre() {
    let o = Origin::parse(ZURICH).unwrap();
    let tr = ten_km();
    let fc = geojson::geojson(&tr, &o, "map").unwrap();
    let text = serde_json::to_string(&fc).unwrap();
    let back: geojson::FeatureCollection = serde_json::from_str(&text).unwrap();
    assert_close(
        &serde_json::to_value(&back).unwrap(),
        &serde_json::to_value(&fc).unwrap(),
    );
    let v: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["type"], "FeatureCollection");
    assert!(v.get("crs").is_none());
    let f = &v["features"][0];
    assert_eq!(f["type"], "Feature");
    assert_eq!(f["geometry"]["type"], "LineString");
    let coords = f["geometry"]["coordinates"].as_array().unwrap();
    assert_eq!(coords.len(), tr.len());
    for c in coords {
        let c = c.as_array().unwrap();
        assert_eq!(c.len(), 3);
        // longitude first: Zurich is near 8.5 E, 47.4 N
        assert!(
            (c[0].as_f64().unwrap() - 8.5).abs() < 0.2
                && (c[1].as_f64().unwrap() - 47.4).abs() < 0.1
        );
        for x in &c[..2] {
            let s = x.to_string();
            let dec = s.split('.').nth(1).map_or(0, str::len);
            assert!(dec <= 7, "{s}");
        }
    }
    // 7 decimals are 1.1 cm of latitude at most 0.56 cm off per axis
    let back = fc.local(&o).unwrap();
    let e = max_err(&back, &tr.x);
    assert!(e < 0.01, "{e}");
    // not a flat earth, but close to it: 5 km east is 5000 / (N cos lat) radians of longitude
    let (lat, lon) = o.to_wgs84(5000.0, 0.0);
    let n = 6_378_137.0 / (1.0 - 0.006_694_38 * (47.3977f64.to_radians().sin().powi(2))).sqrt();
    let flat = (5000.0 / ((n + 488.0) * 47.3977f64.to_radians().cos())).to_degrees();
    assert!(((lon - 8.5456) - flat).abs() / flat < 1e-5 && (lat - 47.3977).abs() < 1e-3);
    // timed: times and speeds are properties, one per position
    let t = timed();
    let v = serde_json::to_value(geojson::geojson(&t, &o, "map").unwrap()).unwrap();
    let pr = &v["features"][0]["properties"];
    assert_eq!(pr["times"].as_array().unwrap().len(), t.len());
    assert_eq!(pr["speeds"].as_array().unwrap().len(), t.len());
}

fn plan_options() -> qgc::PlanOptions {
    qgc::PlanOptions {
        firmware: qgc::Firmware::Px4,
        vehicle: qgc::Vehicle::Multirotor,
        altitude: 20.0,
        speed: 5.0,
        max_items: None,
    }
}

#[test]
fn qgc_plan_has_the_structure_qgroundcontrol_writes() {
    let o = Origin::parse(ZURICH).unwrap();
    let tr = ten_km();
    let fence = qgc::Fence {
        inclusion: Some(vec![
            [-6000.0, -6000.0],
            [6000.0, -6000.0],
            [6000.0, 6000.0],
            [-6000.0, 6000.0],
        ]),
        exclusions: vec![vec![[10.0, 10.0], [20.0, 10.0], [20.0, 20.0]]],
    };
    let p = qgc::plan(&tr, &o, &fence, &plan_options()).unwrap();
    let text = serde_json::to_string_pretty(&p).unwrap();
    let back: qgc::Plan = serde_json::from_str(&text).unwrap();
    assert_close(
        &serde_json::to_value(&back).unwrap(),
        &serde_json::to_value(&p).unwrap(),
    );
    let v: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["fileType"], "Plan");
    assert_eq!(v["version"], 1);
    assert_eq!(v["mission"]["version"], 2);
    assert_eq!(v["mission"]["firmwareType"], 12);
    assert_eq!(v["mission"]["vehicleType"], 2);
    assert_eq!(v["mission"]["cruiseSpeed"], 5.0);
    assert_eq!(v["mission"]["hoverSpeed"], 5.0);
    assert_eq!(
        v["mission"]["plannedHomePosition"]
            .as_array()
            .unwrap()
            .len(),
        3
    );
    assert_eq!(v["geoFence"]["version"], 2);
    assert_eq!(v["rallyPoints"]["version"], 2);
    let polys = v["geoFence"]["polygons"].as_array().unwrap();
    assert_eq!(
        (
            polys[0]["inclusion"].as_bool(),
            polys[1]["inclusion"].as_bool()
        ),
        (Some(true), Some(false))
    );
    let items = v["mission"]["items"].as_array().unwrap();
    let cmds: Vec<u64> = items
        .iter()
        .map(|i| i["command"].as_u64().unwrap())
        .collect();
    assert_eq!(cmds[0], 22);
    assert_eq!(cmds[1], 178);
    assert!(cmds[2..cmds.len() - 1].iter().all(|&c| c == 16));
    assert_eq!(cmds.len() - 3, tr.len());
    assert_eq!(*cmds.last().unwrap(), 20);
    for (k, i) in items.iter().enumerate() {
        assert_eq!(i["type"], "SimpleItem");
        assert_eq!(i["params"].as_array().unwrap().len(), 7);
        assert_eq!(i["doJumpId"].as_u64(), Some(k as u64 + 1));
        if i["command"] == 16 {
            assert_eq!(i["frame"], 3);
        }
    }
    assert!(max_err(&p.waypoints(&o), &tr.x) < 0.01);
    // ArduPilot stores 718 items: 80 waypoints fit, 716 do not
    let ard = qgc::PlanOptions {
        firmware: qgc::Firmware::ArduPilot,
        ..plan_options()
    };
    assert!(qgc::plan(&tr, &o, &fence, &ard).is_ok());
    let long =
        Track::from_polyline((0..716).map(|k| [k as f64, (k % 2) as f64]).collect()).unwrap();
    let e = qgc::plan(&long, &o, &fence, &ard).unwrap_err().to_string();
    assert!(e.contains("719 mission items") && e.contains("718"), "{e}");
    assert!(qgc::plan(&long, &o, &fence, &plan_options()).is_ok());
}

#[test]
fn wpl_round_trip_and_layout() {
    let o = Origin::parse(ZURICH).unwrap();
    let tr = ten_km();
    let p = qgc::plan(&tr, &o, &qgc::Fence::default(), &plan_options()).unwrap();
    let items = wpl::from_plan(&p);
    let text = wpl::to_text(&items);
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("QGC WPL 110"));
    for (k, l) in lines.enumerate() {
        let f: Vec<&str> = l.split('\t').collect();
        assert_eq!(f.len(), 12);
        assert_eq!(f[0], k.to_string());
        assert_eq!(f[1], if k == 0 { "1" } else { "0" });
    }
    let back = wpl::parse(&text).unwrap();
    assert_eq!(back.len(), items.len());
    // 8 decimals: 1.1 mm
    assert!(max_err(&wpl::waypoints(&back, &o), &tr.x) < 0.01);
    assert!(wpl::parse("QGC WPL 100\n").is_err());
}

#[test]
fn origins_are_checked() {
    for bad in ["", "1", "91,0", "0,181", "a,b", "1,2,3,4", "nan,0"] {
        assert!(Origin::parse(bad).is_err(), "{bad}");
    }
}

// The streamed GeoJSON is the text of the typed FeatureCollection,
// byte for byte, with and without altitude and times.
#[test]
fn streamed_geojson_is_the_typed_documents_text() {
    let cases = [
        (ten_km(), Origin::parse(ZURICH).unwrap()),
        (timed(), Origin::parse("-33.8568,151.2153").unwrap()),
        // degrees near and across 0 (the shortest text of tiny values)
        (ten_km(), Origin::parse("0.0002,-0.0004,-12.5").unwrap()),
    ];
    for (tr, o) in cases {
        let mut text = Vec::new();
        geojson::write(&tr, &o, "map \"x\"", &mut text).unwrap();
        let typed =
            serde_json::to_string(&geojson::geojson(&tr, &o, "map \"x\"").unwrap()).unwrap();
        assert!(text == typed.as_bytes(), "the streamed text differs");
    }
    let mut bad = ten_km();
    bad.x[3][0] = f64::NAN;
    let o = Origin::parse(ZURICH).unwrap();
    assert!(geojson::write(&bad, &o, "map", &mut Vec::new()).is_err());
}

// The frame's one Earth-centred solution per point against map_3d's own
// inverse (geodetic2enu at the origin's altitude): within 1 mm in the
// plane and in height over 10 km from the origin, at three latitudes
// (docs/missions.md section 7.1 bounds the neglected terms far below).
#[test]
fn frame_against_the_geodesy_crates_inverse_to_a_millimetre() {
    for origin in ["47.3977,8.5456,488", "-70.5,-120.25,2500", "0.1,179.9"] {
        let o = Origin::parse(origin).unwrap();
        let f = o.frame();
        for k in 0..64 {
            let a = k as f64 * 0.618_033_988_749_895 * std::f64::consts::TAU;
            let d = 10_000.0 * ((k % 8) as f64 + 1.0) / 8.0;
            let (e, n) = (d * a.cos(), d * a.sin());
            let (lat, lon) = f.to_wgs84(e, n);
            let (e2, n2, _) = map_3d::geodetic2enu(
                lat.to_radians(),
                lon.to_radians(),
                o.altitude(),
                o.lat.to_radians(),
                o.lon.to_radians(),
                o.altitude(),
                map_3d::Ellipsoid::WGS84,
            );
            assert!(
                (e2 - e).abs() < 1e-3 && (n2 - n).abs() < 1e-3,
                "{origin} {e} {n}: {e2} {n2}"
            );
            assert!(
                (f.height(e, n) - o.altitude()).abs() < 1e-3,
                "{origin} {e} {n}"
            );
        }
    }
}
