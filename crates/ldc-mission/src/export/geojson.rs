//! GeoJSON (RFC 7946): one `FeatureCollection` with one `Feature` whose
//! geometry is a `LineString` of `[lon, lat]` or `[lon, lat, alt]` positions
//! on WGS 84 (longitude first, section 3.1.1; no `crs` member, section 4),
//! rounded to 7 decimals (about 1.1 cm; section 11.2 recommends no more
//! precision than needed). Times and speeds are `properties` arrays, one
//! value per position, never extra coordinates (section 3.1.1 allows
//! only altitude as a third element).

use super::{Origin, Track};
use crate::error::MissionError;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use serde_json::ser::{CompactFormatter, Formatter};
use std::io::Write;

/// Decimal places of longitude and latitude.
pub const DECIMALS: i32 = 7;

/// `{"type": "LineString", "coordinates": [...]}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LineString {
    /// Always `LineString`.
    #[serde(rename = "type")]
    pub kind: String,
    /// `[lon, lat]` or `[lon, lat, alt]`.
    pub coordinates: Vec<Vec<f64>>,
}

/// The mission's properties.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Properties {
    /// What the feature is.
    pub name: String,
    /// The local frame the path came from.
    pub frame: String,
    /// Seconds from the start, one per position (timed paths).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub times: Option<Vec<f64>>,
    /// Speed in m/s, one per position (timed paths).
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub speeds: Option<Vec<f64>>,
}

/// `{"type": "Feature", "geometry": ..., "properties": ...}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Feature {
    /// Always `Feature`.
    #[serde(rename = "type")]
    pub kind: String,
    /// The path.
    pub geometry: LineString,
    /// Its properties.
    pub properties: Properties,
}

/// `{"type": "FeatureCollection", "features": [...]}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FeatureCollection {
    /// Always `FeatureCollection`.
    #[serde(rename = "type")]
    pub kind: String,
    /// The features (one).
    pub features: Vec<Feature>,
}

/// `x` rounded to `d` decimals.
pub fn round_to(x: f64, d: i32) -> f64 {
    let s = 10f64.powi(d);
    (x * s).round() / s
}

/// The FeatureCollection of `track` placed at `origin`.
pub fn geojson(
    track: &Track,
    origin: &Origin,
    frame: &str,
) -> Result<FeatureCollection, MissionError> {
    track.check()?;
    let local = origin.frame();
    let coordinates = track
        .x
        .par_iter()
        .map(|p| {
            let (lat, lon) = local.to_wgs84(p[0], p[1]);
            let mut c = vec![round_to(lon, DECIMALS), round_to(lat, DECIMALS)];
            if let Some(alt) = origin.alt {
                c.push(round_to(alt, 3));
            }
            c
        })
        .collect();
    Ok(FeatureCollection {
        kind: "FeatureCollection".into(),
        features: vec![Feature {
            kind: "Feature".into(),
            geometry: LineString {
                kind: "LineString".into(),
                coordinates,
            },
            properties: Properties {
                name: "ldcurves mission".into(),
                frame: frame.into(),
                times: track.t.clone(),
                speeds: track.v.clone(),
            },
        }],
    })
}

/// Positions converted and formatted per parallel task by [`write`].
const CHUNK: usize = 1 << 14;

/// Write the FeatureCollection of `track` placed at `origin` as compact
/// JSON to `w`: the same text as `serde_json::to_writer` of
/// [`geojson`]'s value (tested), streamed without building it (no
/// per-position vectors; the WGS 84 conversion and the number formatting
/// run in parallel chunks of `CHUNK` rows, written in order, so the
/// memory beyond the track is a few chunks of text). Pass a buffered
/// writer; I/O failures come back as [`MissionError::Export`].
pub fn write<W: Write>(
    track: &Track,
    origin: &Origin,
    frame: &str,
    w: &mut W,
) -> Result<(), MissionError> {
    track.check()?;
    let io = |e: std::io::Error| MissionError::Export(format!("writing the GeoJSON: {e}"));
    let local = origin.frame();
    // the altitude is the same at every position: its text once
    let mut tail = Vec::new();
    if let Some(a) = origin.alt {
        tail.push(b',');
        number(&mut tail, round_to(a, 3));
    }
    tail.push(b']');
    w.write_all(br#"{"type":"FeatureCollection","features":[{"type":"Feature","geometry":{"type":"LineString","coordinates":["#)
        .map_err(io)?;
    write_array(w, track.len(), |k, buf| {
        let p = track.x[k];
        let (lat, lon) = local.to_wgs84(p[0], p[1]);
        buf.push(b'[');
        degrees(buf, lon);
        buf.push(b',');
        degrees(buf, lat);
        buf.extend_from_slice(&tail);
    })
    .map_err(io)?;
    w.write_all(br#"]},"properties":{"name":"ldcurves mission","frame":"#)
        .map_err(io)?;
    serde_json::to_writer(&mut *w, frame).map_err(|e| io(e.into()))?;
    for (key, col) in [("times", &track.t), ("speeds", &track.v)] {
        if let Some(col) = col {
            write!(w, r#","{key}":["#).map_err(io)?;
            write_array(w, col.len(), |k, buf| number(buf, col[k])).map_err(io)?;
            w.write_all(b"]").map_err(io)?;
        }
    }
    w.write_all(b"}}]}").map_err(io)
}

/// `round_to(x, DECIMALS)` as serde_json writes it (tested byte for byte):
/// for `1e-3 <= |x| < 1e9` the integer `k = round(x 10^7)` (the numerator
/// of [`round_to`]) with a point before its last seven digits, trailing
/// zeros dropped but one kept (`47.0`), which is the shortest decimal that
/// reads back as `k / 10^7`; other values through [`number`].
#[inline]
fn degrees(buf: &mut Vec<u8>, x: f64) {
    let r = round_to(x, DECIMALS);
    if !(r.abs() >= 1e-3 && r.abs() < 1e9) {
        number(buf, r);
        return;
    }
    let k = (x * 10f64.powi(DECIMALS)).round();
    // the text is built backwards in a stack buffer and copied once
    let mut text = [0u8; 32];
    let mut pos = text.len();
    let mut put = |c: u8| {
        pos -= 1;
        text[pos] = c;
    };
    let m = k.abs() as u64;
    let (mut int, mut frac) = (m / 10_000_000, m % 10_000_000);
    let mut places = 7;
    while places > 1 && frac % 10 == 0 {
        frac /= 10;
        places -= 1;
    }
    for _ in 0..places {
        put(b'0' + (frac % 10) as u8);
        frac /= 10;
    }
    put(b'.');
    loop {
        put(b'0' + (int % 10) as u8);
        int /= 10;
        if int == 0 {
            break;
        }
    }
    if k < 0.0 {
        put(b'-');
    }
    buf.extend_from_slice(&text[pos..]);
}

/// `x` as serde_json writes it (shortest round-trip digits; `null` when not
/// finite, which a checked track never has).
#[inline]
fn number(buf: &mut Vec<u8>, x: f64) {
    if x.is_finite() {
        // writing into a Vec cannot fail
        let _ = CompactFormatter.write_f64(buf, x);
    } else {
        buf.extend_from_slice(b"null");
    }
}

/// The elements `0..n`, each formatted by `item`, comma-separated, formatted
/// in parallel chunks and written in order.
fn write_array<W: Write + ?Sized>(
    w: &mut W,
    n: usize,
    item: impl Fn(usize, &mut Vec<u8>) + Sync,
) -> std::io::Result<()> {
    let slots = 4 * rayon::current_num_threads().max(1);
    // one text buffer per chunk of a batch, kept across batches: their
    // pages are touched once, not once per chunk
    let mut bufs: Vec<Vec<u8>> = vec![Vec::new(); slots];
    let mut start = 0;
    while start < n {
        let end = (start + slots * CHUNK).min(n);
        bufs.par_iter_mut().enumerate().for_each(|(i, buf)| {
            buf.clear();
            let a = start + i * CHUNK;
            for k in a..(a + CHUNK).min(end) {
                if k > 0 {
                    buf.push(b',');
                }
                item(k, buf);
            }
        });
        for b in &bufs {
            w.write_all(b)?;
        }
        start = end;
    }
    Ok(())
}

impl FeatureCollection {
    /// The local path back from the coordinates (the first feature).
    pub fn local(&self, origin: &Origin) -> Result<Vec<[f64; 2]>, MissionError> {
        let f = self
            .features
            .first()
            .ok_or_else(|| MissionError::Export("no feature".into()))?;
        f.geometry
            .coordinates
            .iter()
            .map(|c| match c.as_slice() {
                [lon, lat] | [lon, lat, _] => {
                    let (e, n) = origin.to_local(*lat, *lon);
                    Ok([e, n])
                }
                _ => Err(MissionError::Export(format!(
                    "a position has {} elements (2 or 3 expected)",
                    c.len()
                ))),
            })
            .collect()
    }
}
