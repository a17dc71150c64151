//! ROS map_server map descriptions: a small YAML file beside a map image
//! (PGM as map_saver writes it, PNG as Nav2's map_saver writes it with
//! `--fmt png`, or any other format of [`FloorMap::from_image`]).
//!
//! The file is a flat list of `key: value` lines with the keys `image`,
//! `resolution`, `origin: [x, y, yaw]` (required), `negate`,
//! `occupied_thresh`, `free_thresh` and `mode` (optional; defaults
//! `0`, `0.65`, `0.196`, `trinary`). That small subset is parsed here rather
//! than with a YAML crate: the one general Rust YAML crate that was widely
//! used (serde_yaml) is archived and unmaintained, and these seven flat keys
//! need no general YAML. Unknown keys, indented (nested) lines and repeated
//! keys are errors, so that nothing in the file is silently ignored.

use super::image::{free_mask, Occupancy, ThresholdMode};
use super::load::RawGrid;
use super::FloorMap;
use crate::error::MapError;
use std::path::Path;

/// The contents of a ROS map_server YAML file.
#[derive(Clone, Debug, PartialEq)]
pub struct RosMap {
    /// The image file as written (relative to the YAML's folder unless absolute).
    pub image: String,
    /// Cell side in metres.
    pub resolution: f64,
    /// Map coordinates of the lower-left pixel's corner.
    pub origin: [f64; 2],
    /// The occupancy rule.
    pub occupancy: Occupancy,
}

const KEYS: &str = "image, resolution, origin, negate, occupied_thresh, free_thresh, mode";

fn err(line: usize, what: impl Into<String>) -> MapError {
    MapError::Yaml {
        line,
        what: what.into(),
    }
}

/// The line without its comment (`#` at the start or after whitespace,
/// outside quotes).
fn strip_comment(l: &str) -> &str {
    let mut quote: Option<char> = None;
    let mut prev_space = true;
    for (k, ch) in l.char_indices() {
        match quote {
            Some(q) if ch == q => quote = None,
            Some(_) => {}
            None if ch == '"' || ch == '\'' => quote = Some(ch),
            None if ch == '#' && prev_space => return &l[..k],
            None => {}
        }
        prev_space = ch.is_whitespace();
    }
    l
}

fn unquote(v: &str) -> &str {
    for q in ['"', '\''] {
        if v.len() >= 2 && v.starts_with(q) && v.ends_with(q) {
            return &v[1..v.len() - 1];
        }
    }
    v
}

fn float(line: usize, key: &str, v: &str) -> Result<f64, MapError> {
    unquote(v)
        .parse::<f64>()
        .ok()
        .filter(|x| x.is_finite())
        .ok_or_else(|| err(line, format!("{key}: `{v}` is not a finite number")))
}

fn origin(line: usize, v: &str) -> Result<[f64; 3], MapError> {
    let inner = v
        .strip_prefix('[')
        .and_then(|s| s.strip_suffix(']'))
        .ok_or_else(|| err(line, format!("origin: `{v}` is not a list [x, y, yaw]")))?;
    let parts: Vec<&str> = inner.split(',').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(err(
            line,
            format!(
                "origin: {} values given, three are needed: [x, y, yaw]",
                parts.len()
            ),
        ));
    }
    let mut o = [0.0; 3];
    for (k, p) in parts.iter().enumerate() {
        o[k] = float(line, "origin", p)?;
    }
    Ok(o)
}

fn boolean(line: usize, v: &str) -> Result<bool, MapError> {
    match unquote(v) {
        "0" | "false" | "False" => Ok(false),
        "1" | "true" | "True" => Ok(true),
        _ => Err(err(
            line,
            format!("negate: `{v}` is not 0, 1, true or false"),
        )),
    }
}

impl RosMap {
    /// Parse the YAML text.
    ///
    /// ```
    /// use ldc_floor::RosMap;
    /// let y = "image: office.pgm\nresolution: 0.05\norigin: [-1.0, 2.5, 0.0]\nnegate: 0\n";
    /// let m = RosMap::parse(y).unwrap();
    /// assert_eq!((m.image.as_str(), m.resolution, m.origin), ("office.pgm", 0.05, [-1.0, 2.5]));
    /// assert_eq!(m.occupancy.free_thresh, 0.196);
    /// let e = RosMap::parse("image: a.pgm\nresolution: 1\norigin: [0, 0, 0.5]\n").unwrap_err();
    /// assert!(e.to_string().contains("yaw 0.5 is not 0"));
    /// ```
    pub fn parse(text: &str) -> Result<Self, MapError> {
        let mut seen: Vec<&str> = Vec::new();
        let (mut image, mut resolution, mut org) = (None, None, None);
        let mut occ = Occupancy::default();
        for (k, raw) in text.lines().enumerate() {
            let line = k + 1;
            let l = strip_comment(raw);
            if l.trim().is_empty() || l.trim() == "---" {
                continue;
            }
            if l.starts_with(char::is_whitespace) {
                return Err(err(
                    line,
                    "indented line: only flat `key: value` lines are read",
                ));
            }
            let (key, value) = l
                .split_once(':')
                .ok_or_else(|| err(line, format!("`{}` is not a `key: value` line", l.trim())))?;
            let (key, value) = (key.trim(), value.trim());
            if seen.contains(&key) {
                return Err(err(line, format!("the key `{key}` is repeated")));
            }
            match key {
                "image" => image = Some(unquote(value).to_string()),
                "resolution" => {
                    let r = float(line, key, value)?;
                    if r <= 0.0 {
                        return Err(err(line, format!("resolution {r}: a size > 0 is needed")));
                    }
                    resolution = Some(r);
                }
                "origin" => {
                    let o = origin(line, value)?;
                    if o[2] != 0.0 {
                        return Err(MapError::Yaw { line, yaw: o[2] });
                    }
                    org = Some([o[0], o[1]]);
                }
                "negate" => occ.negate = boolean(line, value)?,
                "occupied_thresh" => occ.occupied_thresh = float(line, key, value)?,
                "free_thresh" => occ.free_thresh = float(line, key, value)?,
                "mode" => {
                    occ.mode = ThresholdMode::parse(unquote(value)).ok_or_else(|| {
                        err(line, format!("mode `{value}`: use trinary, scale or raw"))
                    })?
                }
                other => {
                    return Err(err(
                        line,
                        format!("unknown key `{other}` (the keys are {KEYS})"),
                    ));
                }
            }
            seen.push(key);
        }
        occ.check()?;
        Ok(RosMap {
            image: image.ok_or(MapError::YamlMissing { key: "image" })?,
            resolution: resolution.ok_or(MapError::YamlMissing { key: "resolution" })?,
            origin: org.ok_or(MapError::YamlMissing { key: "origin" })?,
            occupancy: occ,
        })
    }
}

impl FloorMap {
    /// A map from a ROS map_server YAML text; its image is read from
    /// `dir` (the YAML's folder) unless its path is absolute.
    pub fn from_ros_yaml(text: &str, dir: &Path) -> Result<Self, MapError> {
        let g = raw_from_yaml(text, dir)?;
        FloorMap::new(g.origin, g.cell, g.nx, g.ny, g.free)
    }

    /// A map from a parsed ROS description and the bytes of its image.
    pub fn from_ros(ros: &RosMap, image: &[u8]) -> Result<Self, MapError> {
        let g = raw_from_ros(ros, image)?;
        FloorMap::new(g.origin, g.cell, g.nx, g.ny, g.free)
    }
}

/// The grid of a YAML text and the image it names.
pub(super) fn raw_from_yaml(text: &str, dir: &Path) -> Result<RawGrid, MapError> {
    let ros = RosMap::parse(text)?;
    let path = dir.join(&ros.image);
    let bytes = std::fs::read(&path).map_err(|e| MapError::Io {
        path: path.display().to_string(),
        message: format!(
            "{e} (the image named by the YAML's `image` key, relative to the YAML's folder)"
        ),
    })?;
    raw_from_ros(&ros, &bytes).map_err(|e| match e {
        MapError::Image { what } => MapError::Image {
            what: format!("{}: {what}", path.display()),
        },
        e => e,
    })
}

fn raw_from_ros(ros: &RosMap, image: &[u8]) -> Result<RawGrid, MapError> {
    let (nx, ny, free) = free_mask(image, &ros.occupancy)?;
    Ok(RawGrid {
        origin: ros.origin,
        cell: ros.resolution,
        nx,
        ny,
        free,
    })
}
