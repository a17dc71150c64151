//! The input reader: random bytes, and random tables of awkward numbers.

use crate::AWKWARD_NUMBERS;
use ldc_cli::input::{read_bytes, HeaderArg};
use ldcurves::Budget;
use proptest::prelude::*;

/// One input for the reader.
#[derive(Clone, Debug)]
pub struct ReaderCase {
    /// The file's bytes.
    pub bytes: Vec<u8>,
    /// `--header`.
    pub header: HeaderArg,
}

fn header_arg() -> impl Strategy<Value = HeaderArg> {
    prop_oneof![
        Just(HeaderArg::Auto),
        Just(HeaderArg::Yes),
        Just(HeaderArg::No)
    ]
}

/// A table: rows of numbers (mostly well-formed, some awkward), a random
/// delimiter, maybe a header, comments and blank lines.
fn table_text() -> impl Strategy<Value = String> {
    let value = prop_oneof![
        8 => (0.0f64..=1.0).prop_map(|v| format!("{v:?}")),
        2 => proptest::sample::select(AWKWARD_NUMBERS).prop_map(String::from),
        1 => any::<f64>().prop_map(|v| format!("{v:e}")),
    ];
    let cols = 1usize..5;
    (cols, 0usize..12, 0usize..4, any::<bool>(), any::<u8>()).prop_flat_map(
        move |(d, n, delim, header, noise)| {
            let row = proptest::collection::vec(value.clone(), d..=d + usize::from(noise % 7 == 0));
            proptest::collection::vec(row, n..=n).prop_map(move |rows| {
                let sep = [",", "\t", " ", " , "][delim];
                let mut t = String::new();
                if header {
                    let names: Vec<String> = (1..=d).map(|k| format!("p{k}")).collect();
                    t.push_str(&names.join(sep));
                    t.push('\n');
                }
                for (i, r) in rows.iter().enumerate() {
                    if noise % 5 == 1 && i == 1 {
                        t.push_str("# a comment\n\n");
                    }
                    t.push_str(&r.join(sep));
                    t.push('\n');
                }
                t
            })
        },
    )
}

/// A well-formed table of numbers in `[0, 1]`, with or without a header.
fn table_text_in_unit_cube() -> impl Strategy<Value = String> {
    (1usize..4, 2usize..40, any::<bool>()).prop_flat_map(|(d, n, header)| {
        proptest::collection::vec(proptest::collection::vec(0.0f64..=1.0, d..=d), n..=n).prop_map(
            move |rows| {
                let mut t = String::new();
                if header {
                    let names: Vec<String> = (1..=d).map(|k| format!("p{k}")).collect();
                    t.push_str(&names.join(","));
                    t.push('\n');
                }
                for r in rows {
                    let r: Vec<String> = r.iter().map(|v| format!("{v:?}")).collect();
                    t.push_str(&r.join(","));
                    t.push('\n');
                }
                t
            },
        )
    })
}

/// A `.npy` file with a well-formed header of random dtype, order, shape
/// and format version, and values whose count may miss the shape by a few
/// bytes either way (or a mutated header byte).
fn npy_file() -> impl Strategy<Value = Vec<u8>> {
    let descr = prop_oneof![
        Just("<f8"),
        Just(">f8"),
        Just("<f4"),
        Just(">f4"),
        Just("=f8"),
        Just("<i8"),
        Just("|u1"),
        Just("<f2"),
        Just("<c16"),
        Just("f8"),
    ];
    let shape = proptest::collection::vec(0u64..6, 0..4);
    (
        descr,
        any::<bool>(),
        shape,
        1u8..4,
        -9i64..9,
        any::<(u8, u8)>(),
        0.0f64..=1.0,
    )
        .prop_map(|(descr, fortran, shape, version, extra, (at, byte), v)| {
            let dims: Vec<String> = shape.iter().map(u64::to_string).collect();
            let tuple = match dims.len() {
                1 => format!("({},)", dims[0]),
                _ => format!("({})", dims.join(", ")),
            };
            let fo = if fortran { "True" } else { "False" };
            let mut dict =
                format!("{{'descr': '{descr}', 'fortran_order': {fo}, 'shape': {tuple}, }}");
            dict.push('\n');
            let mut f = vec![0x93, b'N', b'U', b'M', b'P', b'Y', version, 0];
            if version == 1 {
                f.extend_from_slice(&(dict.len() as u16).to_le_bytes());
            } else {
                f.extend_from_slice(&(dict.len() as u32).to_le_bytes());
            }
            f.extend_from_slice(dict.as_bytes());
            let count: u64 = shape.iter().product();
            let bytes = (count as i64 * 8 + extra).max(0) as usize;
            f.extend(v.to_le_bytes().iter().copied().cycle().take(bytes));
            // now and then one byte of the header changed
            if at % 4 == 0 {
                let i = 8 + usize::from(at) % (f.len() - 8);
                f[i] = byte;
            }
            f
        })
}

/// Random bytes, random text, or a random table.
pub fn reader_case() -> impl Strategy<Value = ReaderCase> {
    let bytes = prop_oneof![
        1 => proptest::collection::vec(any::<u8>(), 0..200),
        3 => table_text_in_unit_cube().prop_map(String::into_bytes),
        1 => "[ -~\\n\\t]{0,200}".prop_map(String::into_bytes),
        4 => table_text().prop_map(String::into_bytes),
        1 => proptest::collection::vec(any::<u8>(), 0..120)
            .prop_map(|mut b| { let mut v = b"\x93NUMPY\x01\x00".to_vec(); v.append(&mut b); v }),
        2 => npy_file(),
    ];
    (bytes, header_arg()).prop_map(|(bytes, header)| ReaderCase { bytes, header })
}

/// Data lines of a text input: lines that are neither blank nor comments.
fn data_lines(text: &str) -> usize {
    text.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .count()
}

/// What must hold for every input: a table of finite values with a row per
/// data line (less the header), or a usage error of one line.
pub fn check_reader(bytes: &[u8], header: HeaderArg) -> Result<(), String> {
    let meter = Budget::default().start();
    match read_bytes(bytes.to_vec(), "fuzz.csv", header, &meter) {
        Ok(t) => check_table(bytes, t.d, &t.data),
        Err(e) => check_read_error(e.code, &e.message),
    }
}

/// The check of [`check_reader`] on a table read from `bytes`: `d >= 1`
/// coordinates, whole rows, finite values, and (text input) a row per data
/// line or per data line less a header.
pub fn check_table(bytes: &[u8], d: usize, data: &[f64]) -> Result<(), String> {
    if d == 0 || !data.len().is_multiple_of(d) || data.is_empty() {
        return Err(format!("a table of {} values in d = {d}", data.len()));
    }
    if let Some(v) = data.iter().find(|v| !v.is_finite()) {
        return Err(format!("a non-finite value {v} was accepted"));
    }
    if !bytes.starts_with(b"\x93NUMPY") {
        let text = std::str::from_utf8(bytes).map_err(|_| "non-UTF-8 accepted".to_string())?;
        let (lines, rows) = (data_lines(text), data.len() / d);
        if rows != lines && rows + 1 != lines {
            return Err(format!("{rows} rows read from {lines} data lines"));
        }
    }
    Ok(())
}

/// The check of [`check_reader`] on a refusal: exit code 2 and a message of
/// one line.
pub fn check_read_error(code: i32, message: &str) -> Result<(), String> {
    if code == 2 && !message.is_empty() && !message.contains('\n') {
        Ok(())
    } else {
        Err(format!("bad error: code {code} message {message:?}"))
    }
}
