//! PGM images (P2 ASCII and P5 binary, 8 and 16 bit) and their
//! interpretation as occupancy, with the rules of ROS map_server.
//!
//! A pixel value `v` of an image with maximum value `M` has occupancy
//! `p = (M - v) / M` (dark is occupied), or `p = v / M` with `negate`. In
//! the `trinary` (default) and `scale` modes a cell is occupied when
//! `p > occupied_thresh`, free when `p < free_thresh`, and unknown in
//! between; unknown cells count as occupied (the billiard must not enter
//! them). In `raw` mode the (possibly negated) value itself is the
//! occupancy in percent, and only 0 is free. ROS defines `p` with `M = 255`
//! for its 8-bit images; dividing by the header's `M` is the same there and
//! extends the rule to 16-bit images. The first image row is the top row of
//! the map.

use super::FloorMap;
use crate::error::MapError;

/// How pixel occupancy becomes a free/occupied cell (ROS map_server `mode`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ThresholdMode {
    /// Free, occupied or unknown by the two thresholds (the default).
    #[default]
    Trinary,
    /// As trinary; ROS scales the unknown band into probabilities, which
    /// are not free here either.
    Scale,
    /// The pixel value is the occupancy; only 0 is free.
    Raw,
}

impl ThresholdMode {
    /// `trinary`, `scale` or `raw`.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "trinary" => Some(ThresholdMode::Trinary),
            "scale" => Some(ThresholdMode::Scale),
            "raw" => Some(ThresholdMode::Raw),
            _ => None,
        }
    }
}

/// The occupancy rule of a map image.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Occupancy {
    /// Swap black and white (ROS `negate`, default false).
    pub negate: bool,
    /// `p` above this is occupied (ROS default 0.65).
    pub occupied_thresh: f64,
    /// `p` below this is free (ROS default 0.196).
    pub free_thresh: f64,
    /// The mode (default trinary).
    pub mode: ThresholdMode,
}

impl Default for Occupancy {
    fn default() -> Self {
        Occupancy {
            negate: false,
            occupied_thresh: 0.65,
            free_thresh: 0.196,
            mode: ThresholdMode::Trinary,
        }
    }
}

impl Occupancy {
    /// Check the thresholds: `0 <= free_thresh <= occupied_thresh <= 1`.
    pub fn check(&self) -> Result<(), MapError> {
        let ok = |t: f64| (0.0..=1.0).contains(&t);
        if !ok(self.occupied_thresh) {
            return Err(MapError::Parameter {
                name: "occupied_thresh",
                value: self.occupied_thresh.to_string(),
                valid: "a number in [0, 1] is needed",
            });
        }
        if !ok(self.free_thresh) || self.free_thresh > self.occupied_thresh {
            return Err(MapError::Parameter {
                name: "free_thresh",
                value: self.free_thresh.to_string(),
                valid: "a number in [0, occupied_thresh] is needed",
            });
        }
        Ok(())
    }

    /// Whether a pixel value `v` (maximum `maxval`) is a free cell.
    pub fn is_free(&self, v: u32, maxval: u32) -> bool {
        let v = if self.negate { maxval - v } else { v };
        match self.mode {
            ThresholdMode::Raw => v == 0,
            ThresholdMode::Trinary | ThresholdMode::Scale => {
                let p = f64::from(maxval - v) / f64::from(maxval);
                p < self.free_thresh
            }
        }
    }
}

/// Placement and occupancy rule of a PGM image read on its own.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PgmOptions {
    /// Cell side (default 1).
    pub cell: f64,
    /// Lower-left corner (default `(0, 0)`).
    pub origin: [f64; 2],
    /// Occupancy rule (default: the ROS defaults).
    pub occupancy: Occupancy,
}

impl Default for PgmOptions {
    fn default() -> Self {
        PgmOptions {
            cell: 1.0,
            origin: [0.0, 0.0],
            occupancy: Occupancy::default(),
        }
    }
}

/// A decoded grey image, rows from the top.
pub(super) struct Gray {
    pub width: usize,
    pub height: usize,
    pub maxval: u32,
    pub pixels: Vec<u32>,
}

impl FloorMap {
    /// Read a PGM image (P2 or P5, maximum value up to 65535) as a map.
    ///
    /// ```
    /// use ldc_floor::{FloorMap, PgmOptions};
    /// // 3 x 2 pixels: white is free, black occupied (the top row first).
    /// let pgm = b"P2\n# a comment\n3 2\n255\n255 255 0\n255 255 255\n";
    /// let m = FloorMap::from_pgm(pgm, &PgmOptions::default()).unwrap();
    /// assert_eq!(m.size(), (3, 2));
    /// assert!(!m.is_free(2, 1) && m.is_free(2, 0));
    /// ```
    pub fn from_pgm(bytes: &[u8], options: &PgmOptions) -> Result<Self, MapError> {
        options.occupancy.check()?;
        let img = decode(bytes)?;
        FloorMap::from_gray(&img, options)
    }

    pub(super) fn from_gray(img: &Gray, options: &PgmOptions) -> Result<Self, MapError> {
        let (nx, ny) = (img.width, img.height);
        let mut free = vec![false; nx * ny];
        for r in 0..ny {
            let j = ny - 1 - r;
            for i in 0..nx {
                free[j * nx + i] = options
                    .occupancy
                    .is_free(img.pixels[r * nx + i], img.maxval);
            }
        }
        FloorMap::new(options.origin, options.cell, nx, ny, free)
    }
}

/// Header tokens and the position after them.
struct Header {
    magic: [u8; 2],
    width: usize,
    height: usize,
    maxval: u32,
    /// Offset of the first byte after the maximum value.
    end: usize,
}

fn header_error(what: impl Into<String>) -> MapError {
    MapError::Pgm { what: what.into() }
}

/// Skip whitespace and `#` comments from `pos`.
fn skip_space(b: &[u8], mut pos: usize) -> usize {
    while pos < b.len() {
        if b[pos].is_ascii_whitespace() {
            pos += 1;
        } else if b[pos] == b'#' {
            while pos < b.len() && b[pos] != b'\n' && b[pos] != b'\r' {
                pos += 1;
            }
        } else {
            break;
        }
    }
    pos
}

/// A decimal number at `pos` (after whitespace); `None` if none is there.
fn number(b: &[u8], pos: usize) -> (Option<u64>, usize) {
    let start = skip_space(b, pos);
    let mut end = start;
    let mut v: u64 = 0;
    while end < b.len() && b[end].is_ascii_digit() {
        v = v
            .saturating_mul(10)
            .saturating_add(u64::from(b[end] - b'0'));
        end += 1;
    }
    if end == start {
        return (None, start);
    }
    (Some(v), end)
}

fn header(b: &[u8]) -> Result<Header, MapError> {
    if b.len() < 2 || b[0] != b'P' || !(b[1] == b'2' || b[1] == b'5') {
        return Err(header_error(
            "the file does not start with P2 or P5 (only grey PGM images are read)",
        ));
    }
    let mut pos = 2;
    let mut vals = [0u64; 3];
    for (k, name) in ["width", "height", "maximum value"].iter().enumerate() {
        let (v, p) = number(b, pos);
        match v {
            Some(v) => vals[k] = v,
            None => {
                return Err(header_error(format!(
                    "the {name} is missing or not a number"
                )))
            }
        }
        pos = p;
    }
    let [w, h, m] = vals;
    if w == 0 || h == 0 {
        return Err(MapError::Empty);
    }
    if !(1..=65535).contains(&m) {
        return Err(header_error(format!(
            "maximum value {m}: a value in 1..=65535 is needed"
        )));
    }
    if w.checked_mul(h).is_none_or(|n| n > super::MAX_CELLS as u64) {
        return Err(MapError::TooLarge {
            nx: w as usize,
            ny: h as usize,
            max: super::MAX_CELLS,
        });
    }
    Ok(Header {
        magic: [b[0], b[1]],
        width: w as usize,
        height: h as usize,
        maxval: m as u32,
        end: pos,
    })
}

pub(super) fn decode(b: &[u8]) -> Result<Gray, MapError> {
    let h = header(b)?;
    let n = h.width * h.height;
    let pixels = if h.magic[1] == b'5' {
        binary(b, &h, n)?
    } else {
        ascii(b, &h, n)?
    };
    if let Some((index, &value)) = pixels.iter().enumerate().find(|(_, &v)| v > h.maxval) {
        return Err(MapError::PgmValue {
            index,
            row: index / h.width,
            column: index % h.width,
            value,
            maxval: h.maxval,
        });
    }
    Ok(Gray {
        width: h.width,
        height: h.height,
        maxval: h.maxval,
        pixels,
    })
}

fn binary(b: &[u8], h: &Header, n: usize) -> Result<Vec<u32>, MapError> {
    // exactly one whitespace byte separates the maximum value from the raster
    if h.end >= b.len() || !b[h.end].is_ascii_whitespace() {
        return Err(header_error(
            "a single whitespace byte must follow the maximum value",
        ));
    }
    let data = &b[h.end + 1..];
    let bytes = if h.maxval < 256 { 1 } else { 2 };
    let need = n * bytes;
    if data.len() < need {
        return Err(MapError::PgmTruncated {
            width: h.width,
            height: h.height,
            expected: n,
            found: data.len() / bytes,
        });
    }
    if data.len() > need {
        return Err(MapError::PgmTrailing {
            extra: data.len() - need,
        });
    }
    Ok(if bytes == 1 {
        data.iter().map(|&v| u32::from(v)).collect()
    } else {
        data.chunks_exact(2)
            .map(|c| u32::from(u16::from_be_bytes([c[0], c[1]])))
            .collect()
    })
}

fn ascii(b: &[u8], h: &Header, n: usize) -> Result<Vec<u32>, MapError> {
    let mut out = Vec::with_capacity(n);
    let mut pos = h.end;
    while out.len() < n {
        let (v, p) = number(b, pos);
        match v {
            Some(v) => out.push(v.min(u64::from(u32::MAX)) as u32),
            None => {
                if p < b.len() {
                    return Err(header_error(format!(
                        "raster value {}: byte {:?} is not a decimal number",
                        out.len(),
                        char::from(b[p])
                    )));
                }
                return Err(MapError::PgmTruncated {
                    width: h.width,
                    height: h.height,
                    expected: n,
                    found: out.len(),
                });
            }
        }
        pos = p;
    }
    let rest = skip_space(b, pos);
    if rest < b.len() {
        return Err(MapError::PgmTrailing {
            extra: b.len() - rest,
        });
    }
    Ok(out)
}
