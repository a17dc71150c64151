#![allow(clippy::unwrap_used, clippy::float_cmp)] // tests: exact values are the point

use super::*;
use crate::error::MapError;

fn text(s: &str) -> Result<FloorMap, MapError> {
    FloorMap::from_text(s, &TextOptions::default())
}

#[test]
fn text_grid_orientation_and_round_trip() {
    // first line = top row; origin at the bottom-left corner
    let m = FloorMap::from_text(
        "##.\n...\n.#.\n",
        &TextOptions {
            cell: 0.5,
            origin: [10.0, -2.0],
        },
    )
    .unwrap();
    assert_eq!(m.size(), (3, 3));
    assert!(m.is_free(0, 0) && !m.is_free(1, 0) && m.is_free(2, 0));
    assert!(!m.is_free(0, 2) && !m.is_free(1, 2) && m.is_free(2, 2));
    assert!(!m.is_free(3, 0) && !m.is_free_at(-1, 0));
    assert_eq!(m.free_cells(), 6);
    assert_eq!(m.area(), 1.5);
    assert_eq!(m.bbox(), ([10.0, -2.0], [11.5, -0.5]));
    assert_eq!(m.centre(2, 2), [11.25, -0.75]);
    assert_eq!(m.normalise([11.5, -2.0]), [1.0, 0.0]);
    assert_eq!(m.to_text(), "##.\n...\n.#.\n");
    // CRLF and trailing empty lines are accepted
    assert_eq!(
        text("##.\r\n...\r\n.#.\r\n\r\n\n").unwrap().mask(),
        m.mask()
    );
}

#[test]
fn text_grid_errors_name_line_and_column() {
    assert_eq!(
        text("...\n..\n...\n").unwrap_err(),
        MapError::Ragged {
            line: 2,
            expected: 3,
            found: 2
        }
    );
    // an empty line inside the grid is a ragged line
    assert!(matches!(
        text("..\n\n..\n").unwrap_err(),
        MapError::Ragged { line: 2, .. }
    ));
    assert_eq!(
        text("...\n.o.\n").unwrap_err(),
        MapError::Character {
            line: 2,
            column: 2,
            found: 'o'
        }
    );
    // a space is not a cell either (it would be ambiguous at line ends)
    assert!(matches!(
        text(".. \n...\n").unwrap_err(),
        MapError::Character { column: 3, .. }
    ));
    assert_eq!(text("").unwrap_err(), MapError::Empty);
    assert_eq!(text("\n\n").unwrap_err(), MapError::Empty);
    assert_eq!(text("##\n##\n").unwrap_err(), MapError::NoFreeCell);
    let bad = FloorMap::from_text(
        "..\n",
        &TextOptions {
            cell: 0.0,
            ..Default::default()
        },
    );
    assert!(matches!(
        bad.unwrap_err(),
        MapError::Parameter {
            name: "cell size",
            ..
        }
    ));
}

#[test]
fn components_use_edges_not_corners() {
    // two cells touching at a corner, plus a 3-cell room: three components
    let e = text(".#...\n#.###\n").unwrap_err();
    let MapError::Disconnected { components } = &e else {
        panic!("expected Disconnected, got {e}");
    };
    let got: Vec<(usize, usize, usize)> = components
        .iter()
        .map(|c| (c.cells, c.column, c.row))
        .collect();
    // largest first; ties in row-major order from the bottom row
    assert_eq!(got, vec![(3, 2, 1), (1, 1, 0), (1, 0, 1)]);
    assert_eq!(components[0].centre, [2.5, 1.5]);
    let msg = e.to_string();
    assert!(msg.contains("3 components"), "{msg}");
    assert!(
        msg.contains("3 cells, e.g. column 2, row 1 (centre (2.5, 1.5))"),
        "{msg}"
    );
    // joined through an edge: one component
    assert!(text(".#...\n.....\n").is_ok());
}

#[test]
fn first_free_cell_is_nearest_the_lower_left_corner() {
    let m = text("...\n##.\n##.\n").unwrap();
    // centres (2.5, 0.5), (2.5, 1.5), (0.5, 2.5), ...: (2.5, 0.5) has d^2 = 6.5,
    // (0.5, 2.5) also 6.5: the lower row wins
    assert_eq!(m.first_free_cell(), (2, 0));
    let m = text("...\n#..\n##.\n").unwrap();
    assert_eq!(m.first_free_cell(), (1, 1)); // d^2 = 4.5 < 6.5
}

/// A 4 x 3 grey image, rows from the top, with the ROS map_saver values
/// 254 (free), 0 (occupied) and 205 (unknown).
const IMG: [u32; 12] = [254, 254, 0, 205, 254, 0, 0, 254, 254, 254, 254, 254];

fn p2(vals: &[u32], w: usize, h: usize, maxval: u32) -> Vec<u8> {
    let mut s = format!("P2\n# made by a test\n{w} {h}\n{maxval}\n");
    for row in vals.chunks(w) {
        let r: Vec<String> = row.iter().map(|v| v.to_string()).collect();
        s.push_str(&r.join(" "));
        s.push('\n');
    }
    s.into_bytes()
}

fn p5(vals: &[u32], w: usize, h: usize, maxval: u32) -> Vec<u8> {
    let mut b = format!("P5 {w}\n{h} #comment\n{maxval}\n").into_bytes();
    for &v in vals {
        if maxval < 256 {
            b.push(v as u8);
        } else {
            b.extend_from_slice(&(v as u16).to_be_bytes());
        }
    }
    b
}

#[test]
fn pgm_ascii_and_binary_agree_with_the_ros_rule() {
    let o = ImageOptions::default();
    let a = FloorMap::from_image(&p2(&IMG, 4, 3, 255), &o).unwrap();
    let b = FloorMap::from_image(&p5(&IMG, 4, 3, 255), &o).unwrap();
    assert_eq!(a, b);
    // top image row = top map row (j = 2); 205 is unknown, hence occupied
    let expect = "..##\n.##.\n....\n";
    assert_eq!(a.to_text(), expect);
    // 16 bit: the same picture scaled to 65535 (v * 257 keeps p exactly)
    let wide: Vec<u32> = IMG.iter().map(|v| v * 257).collect();
    let c = FloorMap::from_image(&p5(&wide, 4, 3, 65535), &o).unwrap();
    let d = FloorMap::from_image(&p2(&wide, 4, 3, 65535), &o).unwrap();
    assert_eq!(c.to_text(), expect);
    assert_eq!(c, d);
    // the threshold itself: p = 49/255 = 0.192 < 0.196 is free, 50/255 = 0.196078 is not
    let occ = Occupancy::default();
    assert!(occ.is_free(206, 255) && !occ.is_free(205, 255));
    // negate swaps black and white; raw: only value 0 is free
    let neg = Occupancy {
        negate: true,
        ..occ
    };
    assert!(neg.is_free(0, 255) && !neg.is_free(254, 255));
    let raw = Occupancy {
        mode: ThresholdMode::Raw,
        ..occ
    };
    assert!(raw.is_free(0, 255) && !raw.is_free(1, 255) && !raw.is_free(255, 255));
    let scale = Occupancy {
        mode: ThresholdMode::Scale,
        ..occ
    };
    assert!(scale.is_free(206, 255) && !scale.is_free(205, 255));
}

/// A PNG of `w x h` pixels of the given colour type, encoded by the
/// `image` crate (as Nav2's map_saver writes PNG maps).
fn png(pixels: &[u8], w: u32, h: u32, color: ::image::ColorType) -> Vec<u8> {
    let mut out = Vec::new();
    ::image::write_buffer_with_format(
        &mut std::io::Cursor::new(&mut out),
        pixels,
        w,
        h,
        color,
        ::image::ImageFormat::Png,
    )
    .unwrap();
    out
}

#[test]
fn png_grey_rgb_and_alpha_as_map_server_reads_them() {
    let o = ImageOptions::default();
    // grey PNG: the same picture as the PGM
    let grey: Vec<u8> = IMG.iter().map(|&v| v as u8).collect();
    let g = FloorMap::from_image(&png(&grey, 4, 3, ::image::ColorType::L8), &o).unwrap();
    assert_eq!(g.to_text(), "..##\n.##.\n....\n");
    // RGB is averaged: (255 + 255 + 150) / 3 = 220 -> p = 0.137, free;
    // (255 + 100 + 100) / 3 = 151.7 -> p = 0.405, unknown (occupied)
    let rgb = [255, 255, 150, 255, 100, 100, 254, 254, 254];
    let m = FloorMap::new_keeping(
        [0.0, 0.0],
        1.0,
        3,
        1,
        crate::map::image::free_mask(
            &png(&rgb, 3, 1, ::image::ColorType::Rgb8),
            &Occupancy::default(),
        )
        .unwrap()
        .2,
        Keep::Largest,
    )
    .unwrap()
    .0;
    assert!(m.is_free(0, 0) && !m.is_free(1, 0) && !m.is_free(2, 0));
    // alpha: trinary averages it in (white, alpha 0: mean 191 -> p = 0.25,
    // unknown); scale leaves it out but a pixel that is not opaque is
    // unknown; opaque white is free in both
    let la = [255, 0, 255, 255];
    let bytes = png(&la, 2, 1, ::image::ColorType::La8);
    let tri = crate::map::image::free_mask(&bytes, &Occupancy::default())
        .unwrap()
        .2;
    assert_eq!(tri, vec![false, true]);
    let sc = Occupancy {
        mode: ThresholdMode::Scale,
        ..Occupancy::default()
    };
    assert_eq!(
        crate::map::image::free_mask(&bytes, &sc).unwrap().2,
        vec![false, true]
    );
    // alpha 250 (nearly opaque): trinary mean 252.5 -> free; scale: not opaque
    let la = [255, 250];
    let bytes = png(&la, 1, 1, ::image::ColorType::La8);
    assert_eq!(
        crate::map::image::free_mask(&bytes, &Occupancy::default())
            .unwrap()
            .2,
        vec![true]
    );
    assert_eq!(
        crate::map::image::free_mask(&bytes, &sc).unwrap().2,
        vec![false]
    );
}

#[test]
fn image_errors() {
    let o = ImageOptions::default();
    let e = |b: &[u8]| FloorMap::from_image(b, &o).unwrap_err();
    assert!(matches!(e(b"hello, not an image"), MapError::Image { .. }));
    assert!(matches!(e(b"P2\n2\n"), MapError::Image { .. }));
    // truncated rasters, ASCII and binary
    let t = e(b"P2\n2 2\n255\n255 255 255\n");
    assert!(matches!(t, MapError::Image { .. }), "{t}");
    let t = e(b"P5\n2 1\n255\n\xff");
    assert!(matches!(t, MapError::Image { .. }), "{t}");
    let full = png(&[255; 64], 8, 8, ::image::ColorType::L8);
    let t = e(&full[..full.len() / 2]);
    assert!(matches!(t, MapError::Image { .. }), "{t}");
    let bad = ImageOptions {
        occupancy: Occupancy {
            free_thresh: 0.7,
            ..Occupancy::default()
        },
        ..o
    };
    assert!(matches!(
        FloorMap::from_image(&p2(&IMG, 4, 3, 255), &bad).unwrap_err(),
        MapError::Parameter {
            name: "free_thresh",
            ..
        }
    ));
}

#[test]
fn keeping_one_component_and_inflating() {
    // four components: 6 cells (top left), 4 (top right), 3 (bottom left), 1 stray cell
    let t = "..#..\n..#.#\n..#.#\n#####\n...#.\n";
    let (nx, ny, free) = super::text::parse(t).unwrap();
    let (m, d) =
        FloorMap::new_keeping([0.0, 0.0], 1.0, nx, ny, free.clone(), Keep::Largest).unwrap();
    assert_eq!((m.free_cells(), d.components, d.cells), (6, 3, 4 + 3 + 1));
    // the start picks the component: (3.5, 4.5) is in the top right one
    let (m, d) = FloorMap::new_keeping(
        [0.0, 0.0],
        1.0,
        nx,
        ny,
        free.clone(),
        Keep::Containing([3.5, 4.5]),
    )
    .unwrap();
    assert_eq!((m.free_cells(), d.components), (4, 3));
    // on the edge between an occupied and a free cell: the free one
    let (m, _) = FloorMap::new_keeping(
        [0.0, 0.0],
        1.0,
        nx,
        ny,
        free.clone(),
        Keep::Containing([4.0, 0.5]),
    )
    .unwrap();
    assert_eq!(m.free_cells(), 1);
    for (p, what) in [
        ([2.5, 4.5], "in an occupied cell"),
        ([9.0, 1.0], "outside the map"),
    ] {
        let e = FloorMap::new_keeping([0.0, 0.0], 1.0, nx, ny, free.clone(), Keep::Containing(p))
            .unwrap_err();
        assert!(
            matches!(e, MapError::StartOutside { what: w, .. } if w == what),
            "{e}"
        );
    }
    // inflation: a 7 x 7 room keeps the cells at clearance >= R
    let mut g = super::load::RawGrid {
        origin: [0.0, 0.0],
        cell: 0.5,
        nx: 7,
        ny: 7,
        free: vec![true; 49],
    };
    // R = 0.5 = one cell: the border ring closes, 5 x 5 stay
    assert_eq!(g.clone().inflate(0.5).unwrap(), 24);
    // R = 1.0: 3 x 3 stay; 1.5: the centre; 1.6: nothing (widest clearance 1.5)
    assert_eq!(g.clone().inflate(1.0).unwrap(), 40);
    assert_eq!(g.clone().inflate(1.5).unwrap(), 48);
    assert_eq!(
        g.inflate(1.6).unwrap_err(),
        MapError::InflatedShut {
            radius: 1.6,
            widest: 1.5,
            decimals: 2
        }
    );
}

const YAML: &str = "\
# a map saved by map_saver
image: \"floor.pgm\"   # the picture
resolution: 0.050000
origin: [-1.5, 2.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
";

#[test]
fn ros_yaml_subset() {
    let r = RosMap::parse(YAML).unwrap();
    assert_eq!(r.image, "floor.pgm");
    assert_eq!(r.resolution, 0.05);
    assert_eq!(r.origin, [-1.5, 2.0]);
    assert_eq!(r.occupancy, Occupancy::default());
    let m = FloorMap::from_ros(&r, &p5(&IMG, 4, 3, 255)).unwrap();
    assert_eq!(m.cell(), 0.05);
    assert_eq!(m.origin(), [-1.5, 2.0]);
    assert_eq!(m.to_text(), "..##\n.##.\n....\n");
    // negate and mode are applied
    let r = RosMap::parse(&YAML.replace("negate: 0", "negate: 1")).unwrap();
    assert!(r.occupancy.negate);
    let r = RosMap::parse("image: a.pgm\nresolution: 1\norigin: [0,0,0]\nmode: raw\n").unwrap();
    assert_eq!(r.occupancy.mode, ThresholdMode::Raw);
}

#[test]
fn ros_yaml_errors() {
    let e = |s: &str| RosMap::parse(s).unwrap_err();
    assert_eq!(
        e("resolution: 1\norigin: [0, 0, 0]\n"),
        MapError::YamlMissing { key: "image" }
    );
    assert_eq!(
        e("image: a.pgm\nresolution: 1\norigin: [0, 0, 0.1]\n"),
        MapError::Yaw { line: 3, yaw: 0.1 }
    );
    let u = e("image: a.pgm\ncolour: red\n");
    assert!(matches!(u, MapError::Yaml { line: 2, .. }));
    assert!(u.to_string().contains("unknown key `colour`"), "{u}");
    assert!(matches!(
        e("image: a.pgm\nimage: b.pgm\n"),
        MapError::Yaml { line: 2, .. }
    ));
    assert!(matches!(
        e("image: a.pgm\nresolution: -1\n"),
        MapError::Yaml { line: 2, .. }
    ));
    assert!(matches!(
        e("image: a.pgm\norigin: [1, 2]\n"),
        MapError::Yaml { line: 2, .. }
    ));
    assert!(matches!(
        e("image: a.pgm\nnegate: maybe\n"),
        MapError::Yaml { line: 2, .. }
    ));
    assert!(matches!(
        e("image: a.pgm\n  nested: 1\n"),
        MapError::Yaml { line: 2, .. }
    ));
    assert!(matches!(
        e("image: a.pgm\nmode: fuzzy\n"),
        MapError::Yaml { line: 2, .. }
    ));
}

#[test]
fn load_picks_the_reader_by_extension() {
    let dir = std::env::temp_dir().join(format!("ldc-floor-load-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("floor.pgm"), p5(&IMG, 4, 3, 255)).unwrap();
    std::fs::write(dir.join("floor.yaml"), YAML).unwrap();
    std::fs::write(dir.join("floor.txt"), "..##\n.##.\n....\n").unwrap();
    let y = FloorMap::load(&dir.join("floor.yaml")).unwrap();
    let p = FloorMap::load(&dir.join("floor.pgm")).unwrap();
    std::fs::write(
        dir.join("floor.png"),
        png(&IMG.map(|v| v as u8), 4, 3, ::image::ColorType::L8),
    )
    .unwrap();
    assert_eq!(FloorMap::load(&dir.join("floor.png")).unwrap(), p);
    let t = FloorMap::load(&dir.join("floor.txt")).unwrap();
    assert_eq!(y.mask(), p.mask());
    assert_eq!(p, t);
    assert_eq!((y.cell(), p.cell()), (0.05, 1.0));
    assert!(matches!(
        FloorMap::load(&dir.join("missing.txt")).unwrap_err(),
        MapError::Io { .. }
    ));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn office_floors_are_connected_with_doors_of_two_widths() {
    let o = OfficeOptions {
        room: 6,
        corridor: 2,
        door: 1,
        rooms_per_block: 2,
    };
    // FloorMap::new checks connectivity, for sizes that cut rooms and corridors
    for (nx, ny) in [(1, 1), (7, 5), (40, 30), (61, 47), (100, 13)] {
        let m = office_map(nx, ny, &o).unwrap();
        assert_eq!(m.size(), (nx, ny));
    }
    let m = office_map(40, 30, &o).unwrap();
    // row 6 is the wall between the first room row and the first corridor
    // (rows 7-8): room 0 (columns 0-5) has a door 1 cell wide at column 2,
    // room 2 (columns 17-22) one 2 cells wide at columns 19-20
    let row6: Vec<bool> = (0..24).map(|i| m.is_free(i, 6)).collect();
    let open: Vec<usize> = (0..24).filter(|&i| row6[i]).collect();
    assert_eq!(open, vec![2, 9, 14, 15, 19, 20], "corridor at 14-15");
    assert!(office_map(10, 10, &OfficeOptions { door: 0, ..o }).is_err());
}
