//! Map images (any format ROS map_server reads that the `image` crate
//! decodes here: PGM/PNM, PNG, BMP, JPEG) and their interpretation as
//! occupancy, with the rules of ROS map_server (ROS 1 `image_loader.cpp`,
//! Nav2 `map_io.cpp`; docs/floorplans.md, "Maps").
//!
//! Every pixel's *shade* is the mean of its channels scaled to `[0, 1]`
//! (a grey image has one channel; RGB is averaged, as map_server does). An
//! alpha channel counts as map_server's modes count it: in `trinary` mode
//! it is averaged in with the colour channels (a transparent pixel is
//! darker, hence more occupied); in `scale` and `raw` mode it is left out
//! of the mean, and in `scale` mode a pixel that is not opaque is unknown.
//! The occupancy is `p = 1 - shade` (dark is occupied), or `p = shade`
//! with `negate`. In the `trinary` (default) and `scale` modes a cell is
//! occupied when `p > occupied_thresh`, free when `p < free_thresh`, and
//! unknown in between; **unknown cells count as occupied** (the robot must
//! not plan through space its map has not seen). In `raw` mode the
//! (possibly negated) value `255 shade` itself is the occupancy in percent,
//! and only 0 is free. The first image row is the top row of the map.

use super::FloorMap;
use crate::error::MapError;
use image::{DynamicImage, GenericImageView};

/// How pixel occupancy becomes a free/occupied cell (ROS map_server `mode`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ThresholdMode {
    /// Free, occupied or unknown by the two thresholds (the default).
    #[default]
    Trinary,
    /// As trinary, the alpha channel left out of the mean and a pixel that
    /// is not opaque unknown; ROS scales the unknown band into
    /// probabilities, which are not free here either.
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

    /// Whether a grey value `v` of an image with maximum value `maxval`
    /// (opaque) is a free cell.
    pub fn is_free(&self, v: u32, maxval: u32) -> bool {
        self.pixel_free(f64::from(v) / f64::from(maxval), true)
    }

    /// Whether a pixel of shade `shade in [0, 1]` (the channel mean of the
    /// module docs) is free; `opaque`: its alpha is full.
    pub fn pixel_free(&self, shade: f64, opaque: bool) -> bool {
        let shade = if self.negate { 1.0 - shade } else { shade };
        match self.mode {
            // 255 shade rounds to 0: value 0 of an 8-bit image
            ThresholdMode::Raw => shade * 255.0 < 0.5,
            ThresholdMode::Scale if !opaque => false,
            ThresholdMode::Trinary | ThresholdMode::Scale => 1.0 - shade < self.free_thresh,
        }
    }
}

/// Placement and occupancy rule of a map image read on its own.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImageOptions {
    /// Cell side (default 1).
    pub cell: f64,
    /// Lower-left corner (default `(0, 0)`).
    pub origin: [f64; 2],
    /// Occupancy rule (default: the ROS defaults).
    pub occupancy: Occupancy,
}

impl Default for ImageOptions {
    fn default() -> Self {
        ImageOptions {
            cell: 1.0,
            origin: [0.0, 0.0],
            occupancy: Occupancy::default(),
        }
    }
}

/// The free mask of an image, row-major from the bottom row, and its size.
pub(super) fn free_mask(
    bytes: &[u8],
    occupancy: &Occupancy,
) -> Result<(usize, usize, Vec<bool>), MapError> {
    occupancy.check()?;
    let img = decode(bytes)?;
    let (w, h) = img.dimensions();
    let (nx, ny) = (w as usize, h as usize);
    if nx == 0 || ny == 0 {
        return Err(MapError::Empty);
    }
    let color = img.color();
    let rgb = color.has_color();
    // trinary mode averages alpha in with the colour channels (map_server)
    let mean_alpha = color.has_alpha() && occupancy.mode == ThresholdMode::Trinary;
    let n = if rgb { 3.0 } else { 1.0 } + if mean_alpha { 1.0 } else { 0.0 };
    if let DynamicImage::ImageLuma8(g) = &img {
        // the common case (ROS map_saver's PGM, a grey PNG): no conversion
        let mut free = vec![false; nx * ny];
        let table: Vec<bool> = (0..=255u32).map(|v| occupancy.is_free(v, 255)).collect();
        for (r, row) in g.as_raw().chunks_exact(nx).enumerate() {
            let j = ny - 1 - r;
            for (f, &v) in free[j * nx..(j + 1) * nx].iter_mut().zip(row) {
                *f = table[usize::from(v)];
            }
        }
        return Ok((nx, ny, free));
    }
    let px = img.to_rgba16();
    let mut free = vec![false; nx * ny];
    for (x, y, p) in px.enumerate_pixels() {
        let [r, g, b, a] = p.0.map(f64::from);
        // a grey image decodes to r = g = b
        let colour = if rgb { r + g + b } else { r };
        let sum = if mean_alpha { colour + a } else { colour };
        let shade = sum / (n * 65535.0);
        let opaque = p.0[3] == u16::MAX;
        let j = ny - 1 - y as usize;
        free[j * nx + x as usize] = occupancy.pixel_free(shade, opaque);
    }
    Ok((nx, ny, free))
}

/// Decode an image of any format the `image` crate reads here.
fn decode(bytes: &[u8]) -> Result<DynamicImage, MapError> {
    let limits_ok = |w: u32, h: u32| (w as u64) * (h as u64) <= super::MAX_CELLS as u64;
    let reader = image::io::Reader::new(std::io::Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| MapError::Image {
            what: e.to_string(),
        })?;
    if reader.format().is_none() {
        return Err(MapError::Image {
            what: "not an image format that is read (PGM/PNM, PNG, BMP or JPEG, as ROS map_server writes and reads them)".into(),
        });
    }
    let (w, h) = reader.into_dimensions().map_err(|e| MapError::Image {
        what: image_error(e),
    })?;
    if !limits_ok(w, h) {
        return Err(MapError::TooLarge {
            nx: w as usize,
            ny: h as usize,
            max: super::MAX_CELLS,
        });
    }
    image::load_from_memory(bytes).map_err(|e| MapError::Image {
        what: image_error(e),
    })
}

/// The `image` crate's message, with what a short file means.
fn image_error(e: image::ImageError) -> String {
    let s = e.to_string();
    let lower = s.to_ascii_lowercase();
    if lower.contains("short") || lower.contains("eof") || lower.contains("end of file") {
        format!("{s} (the file is truncated: it holds fewer pixels than its header says)")
    } else {
        s
    }
}

impl FloorMap {
    /// Read a map image (PGM/PNM, PNG, BMP, JPEG) as a map; free space must
    /// be connected (see [`FloorMap::load_with`] for the reader that keeps
    /// one component).
    ///
    /// ```
    /// use ldc_floor::{FloorMap, ImageOptions};
    /// // 3 x 2 pixels: white is free, black occupied (the top row first).
    /// let pgm = b"P2\n# a comment\n3 2\n255\n255 255 0\n255 255 255\n";
    /// let m = FloorMap::from_image(pgm, &ImageOptions::default()).unwrap();
    /// assert_eq!(m.size(), (3, 2));
    /// assert!(!m.is_free(2, 1) && m.is_free(2, 0));
    /// ```
    pub fn from_image(bytes: &[u8], options: &ImageOptions) -> Result<Self, MapError> {
        let (nx, ny, free) = free_mask(bytes, &options.occupancy)?;
        FloorMap::new(options.origin, options.cell, nx, ny, free)
    }
}
