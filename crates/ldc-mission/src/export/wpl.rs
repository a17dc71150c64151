//! The QGC WPL 110 text format (docs/missions.md section 7.4): the line
//! `QGC WPL 110`, then one tab-separated line per item, `INDEX CURRENT
//! FRAME COMMAND P1 P2 P3 P4 LAT LON ALT AUTOCONTINUE`. Item 0 is the home
//! position (frame 0, absolute altitude, current = 1); the others are the
//! items of the [`qgc`](super::qgc) plan, NaN parameters written as 0 as
//! the autopilots' tools do. Coordinates are written with 8 decimals
//! (about 1 mm).

use super::qgc::{Plan, NAV_WAYPOINT};
use super::Origin;
use crate::error::MissionError;
use serde::{Deserialize, Serialize};

/// The first line.
pub const MAGIC: &str = "QGC WPL 110";

/// One line of the file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WplItem {
    /// 0-based index.
    pub index: u32,
    /// Whether this is the current item (home).
    pub current: bool,
    /// `MAV_FRAME`.
    pub frame: u8,
    /// `MAV_CMD`.
    pub command: u16,
    /// Parameters 1 to 4.
    pub params: [f64; 4],
    /// Latitude, degrees (parameter 5).
    pub lat: f64,
    /// Longitude, degrees (parameter 6).
    pub lon: f64,
    /// Altitude, metres (parameter 7).
    pub alt: f64,
    /// Continue to the next item by itself.
    pub autocontinue: bool,
}

/// The items of a plan, home first.
pub fn from_plan(p: &Plan) -> Vec<WplItem> {
    let h = p.mission.planned_home_position;
    let mut out = vec![WplItem {
        index: 0,
        current: true,
        frame: 0,
        command: NAV_WAYPOINT,
        params: [0.0; 4],
        lat: h[0],
        lon: h[1],
        alt: h[2],
        autocontinue: true,
    }];
    for (k, i) in p.mission.items.iter().enumerate() {
        let v = |j: usize| i.params[j].unwrap_or(0.0);
        out.push(WplItem {
            index: k as u32 + 1,
            current: false,
            frame: i.frame,
            command: i.command,
            params: [v(0), v(1), v(2), v(3)],
            lat: v(4),
            lon: v(5),
            alt: v(6),
            autocontinue: i.auto_continue,
        });
    }
    out
}

/// The text of the items.
pub fn to_text(items: &[WplItem]) -> String {
    let mut s = String::with_capacity(96 * (items.len() + 1));
    s.push_str(MAGIC);
    s.push('\n');
    for i in items {
        let p = i.params;
        s.push_str(&format!(
            "{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{:.8}\t{:.8}\t{:.3}\t{}\n",
            i.index,
            u8::from(i.current),
            i.frame,
            i.command,
            p[0],
            p[1],
            p[2],
            p[3],
            i.lat,
            i.lon,
            i.alt,
            u8::from(i.autocontinue)
        ));
    }
    s
}

/// Read the items of a QGC WPL 110 text.
pub fn parse(text: &str) -> Result<Vec<WplItem>, MissionError> {
    let mut lines = text.lines();
    if lines.next().map(str::trim) != Some(MAGIC) {
        return Err(MissionError::Export(format!(
            "the first line is not `{MAGIC}`"
        )));
    }
    let mut out = vec![];
    for (k, l) in lines.enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        let f: Vec<&str> = l.split('\t').map(str::trim).collect();
        let bad = |what: &str| MissionError::Export(format!("line {}: {what}", k + 2));
        if f.len() != 12 {
            return Err(bad(&format!("{} fields, 12 expected", f.len())));
        }
        let num = |j: usize| {
            f[j].parse::<f64>()
                .map_err(|_| bad(&format!("field {} `{}` is not a number", j + 1, f[j])))
        };
        let int = |j: usize| {
            f[j].parse::<u32>()
                .map_err(|_| bad(&format!("field {} `{}` is not an integer", j + 1, f[j])))
        };
        out.push(WplItem {
            index: int(0)?,
            current: int(1)? == 1,
            frame: int(2)? as u8,
            command: int(3)? as u16,
            params: [num(4)?, num(5)?, num(6)?, num(7)?],
            lat: num(8)?,
            lon: num(9)?,
            alt: num(10)?,
            autocontinue: int(11)? == 1,
        });
    }
    Ok(out)
}

/// The local positions of the waypoints after home.
pub fn waypoints(items: &[WplItem], origin: &Origin) -> Vec<[f64; 2]> {
    items
        .iter()
        .skip(1)
        .filter(|i| i.command == NAV_WAYPOINT)
        .map(|i| {
            let (e, n) = origin.to_local(i.lat, i.lon);
            [e, n]
        })
        .collect()
}
