//! `.npy` input: NumPy's array file format (NEP 1; `numpy.lib.format`).
//!
//! A file is the magic `\x93NUMPY`, a major and a minor version byte, the
//! header's length (2 bytes little-endian in version 1, 4 in versions 2
//! and 3), the header, and the array's values. The header is a Python dict
//! literal with exactly the keys `descr` (the dtype, `'<f8'` say),
//! `fortran_order` (`True` or `False`) and `shape` (a tuple of integers),
//! padded with spaces and ended by a newline. The points are a 1-D array
//! (`n` points in one coordinate) or a 2-D array (`n` points of `d`
//! coordinates) of float64 or float32 in either byte order and either
//! layout. The values are streamed into the table (memory: the points as
//! `f64`, nothing more), and a file that ends early or has bytes after its
//! values is refused, never read in part.
//!
//! The header is parsed here rather than by a crate: the only `.npy`
//! reader on crates.io (npyz) parses the header with a generated PEG
//! parser whose build (pest and its derive, a stack guard with a C build
//! step) cost more compile time than the rest of the command-line crate's
//! dependencies; the format's header is three keys.

use super::*;
use std::io::Read;

/// What a valid file looks like, for the errors about its structure.
const VALID: &str = "(valid: the magic \\x93NUMPY, a version byte pair and the header dict {'descr': '<f8', 'fortran_order': False, 'shape': (n, d)})";

/// Longest header read (numpy writes a few hundred bytes at most).
const MAX_HEADER: usize = 1 << 20;

fn err(source: &str, what: impl std::fmt::Display) -> CliError {
    CliError::usage(format!("{source}: {what}"))
}

fn invalid(source: &str, what: impl std::fmt::Display) -> CliError {
    err(source, format!("not a valid .npy file: {what} {VALID}"))
}

/// A value of the header dict.
#[derive(Debug, PartialEq)]
enum Lit {
    Str(String),
    Bool(bool),
    Tuple(Vec<u64>),
    /// A list (a structured dtype's `descr`).
    List,
}

/// A recursive-descent parser of the header's dict literal.
struct Parser<'a> {
    s: &'a [u8],
    i: usize,
}

impl Parser<'_> {
    fn ws(&mut self) {
        while self.s.get(self.i).is_some_and(|c| c.is_ascii_whitespace()) {
            self.i += 1;
        }
    }

    fn eat(&mut self, c: u8) -> bool {
        self.ws();
        let hit = self.s.get(self.i) == Some(&c);
        self.i += usize::from(hit);
        hit
    }

    fn expect(&mut self, c: u8, what: &str) -> Result<(), String> {
        if self.eat(c) {
            Ok(())
        } else {
            Err(format!("the header has no {what} at byte {}", self.i))
        }
    }

    fn string(&mut self) -> Result<String, String> {
        self.ws();
        let q = match self.s.get(self.i) {
            Some(&q @ (b'\'' | b'"')) => q,
            _ => return Err(format!("the header has no quoted key at byte {}", self.i)),
        };
        let start = self.i + 1;
        let len = self.s[start..]
            .iter()
            .position(|&c| c == q || c == b'\\')
            .ok_or_else(|| format!("the string at byte {} of the header is not closed", self.i))?;
        if self.s[start + len] == b'\\' {
            return Err(format!(
                "the string at byte {} of the header has an escape (none is valid in a dtype)",
                self.i
            ));
        }
        self.i = start + len + 1;
        Ok(String::from_utf8_lossy(&self.s[start..start + len]).into_owned())
    }

    fn word(&mut self, w: &str) -> bool {
        let hit = self.s[self.i..].starts_with(w.as_bytes());
        self.i += if hit { w.len() } else { 0 };
        hit
    }

    fn tuple(&mut self) -> Result<Vec<u64>, String> {
        let mut out = Vec::new();
        loop {
            if self.eat(b')') {
                return Ok(out);
            }
            self.ws();
            let start = self.i;
            while self.s.get(self.i).is_some_and(u8::is_ascii_digit) {
                self.i += 1;
            }
            let digits = std::str::from_utf8(&self.s[start..self.i]).unwrap_or("");
            let v = digits
                .parse::<u64>()
                .map_err(|_| format!("the shape has no integer at byte {start} of the header"))?;
            out.push(v);
            // Python 2 wrote long integers with a suffix
            self.word("L");
            if !self.eat(b',') {
                self.expect(b')', "')' closing the shape")?;
                return Ok(out);
            }
        }
    }

    fn list(&mut self) -> Result<(), String> {
        let mut depth = 0usize;
        while let Some(&c) = self.s.get(self.i) {
            match c {
                b'[' | b'(' => depth += 1,
                b']' | b')' => depth -= 1,
                b'\'' | b'"' => {
                    self.string()?;
                    continue;
                }
                _ => {}
            }
            self.i += 1;
            if depth == 0 {
                return Ok(());
            }
        }
        Err("the list in the header is not closed".into())
    }

    fn value(&mut self) -> Result<Lit, String> {
        self.ws();
        match self.s.get(self.i) {
            Some(b'\'' | b'"') => Ok(Lit::Str(self.string()?)),
            Some(b'(') => {
                self.i += 1;
                Ok(Lit::Tuple(self.tuple()?))
            }
            Some(b'[') => self.list().map(|()| Lit::List),
            _ if self.word("True") => Ok(Lit::Bool(true)),
            _ if self.word("False") => Ok(Lit::Bool(false)),
            _ => Err(format!(
                "the header has a value that is no string, True, False or tuple at byte {}",
                self.i
            )),
        }
    }

    /// The dict's entries, in order.
    fn dict(&mut self) -> Result<Vec<(String, Lit)>, String> {
        self.expect(b'{', "dict")?;
        let mut out = Vec::new();
        loop {
            if self.eat(b'}') {
                break;
            }
            let key = self.string()?;
            self.expect(b':', "':' after a key")?;
            out.push((key, self.value()?));
            if !self.eat(b',') {
                self.expect(b'}', "'}' closing the dict")?;
                break;
            }
        }
        self.ws();
        if self.i < self.s.len() {
            return Err(format!(
                "the header goes on after its dict at byte {}",
                self.i
            ));
        }
        Ok(out)
    }
}

/// The header's three entries.
#[derive(Debug, PartialEq)]
struct Header {
    descr: Lit,
    fortran: bool,
    shape: Vec<u64>,
}

/// Parses a header's text (without the magic, version and length).
fn header(text: &[u8]) -> Result<Header, String> {
    let entries = Parser { s: text, i: 0 }.dict()?;
    let (mut descr, mut fortran, mut shape) = (None, None, None);
    for (key, value) in entries {
        match (key.as_str(), value) {
            ("descr", v) => descr = Some(v),
            ("fortran_order", Lit::Bool(b)) => fortran = Some(b),
            ("shape", Lit::Tuple(t)) => shape = Some(t),
            ("fortran_order" | "shape", _) => {
                return Err(format!("the header's '{key}' has the wrong type"));
            }
            _ => {
                // a key may hold any byte: escaped, so the message stays one
                // printable line
                let key = key.escape_debug();
                return Err(format!("the header has the unknown key '{key}'"));
            }
        }
    }
    match (descr, fortran, shape) {
        (Some(descr), Some(fortran), Some(shape)) => Ok(Header {
            descr,
            fortran,
            shape,
        }),
        _ => Err("the header lacks one of 'descr', 'fortran_order' and 'shape'".into()),
    }
}

/// Where a read stopped short: the bytes it got, and the error if it was
/// one (else the end of the file).
struct Short {
    got: usize,
    error: Option<std::io::Error>,
}

impl Short {
    /// `what` ended early, with the error if it was one.
    fn say(&self, what: String) -> String {
        match &self.error {
            None => what,
            Some(e) => format!("{what} (read error: {e})"),
        }
    }
}

/// Reads `buf.len()` bytes, or says how many were there.
fn fill(reader: &mut dyn Read, buf: &mut [u8]) -> Result<(), Short> {
    let mut got = 0;
    while got < buf.len() {
        match reader.read(&mut buf[got..]) {
            Ok(0) => return Err(Short { got, error: None }),
            Ok(k) => got += k,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => {
                return Err(Short {
                    got,
                    error: Some(e),
                });
            }
        }
    }
    Ok(())
}

/// The float width (4 or 8 bytes) and whether little-endian, from `descr`.
fn float_type(source: &str, descr: &Lit) -> Result<(usize, bool), CliError> {
    let text = match descr {
        Lit::Str(s) => s.as_str(),
        _ => {
            return Err(err(
                source,
                "a .npy array of a structured dtype: float64 or float32 is needed",
            ));
        }
    };
    let unsupported = || {
        err(
            source,
            format!(
                "a .npy array of dtype {}: float64 or float32 is needed",
                text.escape_debug()
            ),
        )
    };
    let (order, rest) = text.split_at_checked(1).ok_or_else(unsupported)?;
    let little = match order {
        "<" => true,
        ">" => false,
        "=" | "|" => cfg!(target_endian = "little"),
        _ => return Err(unsupported()),
    };
    match rest.strip_prefix('f').map(str::parse::<usize>) {
        Some(Ok(w @ (4 | 8))) => Ok((w, little)),
        Some(Ok(w)) => Err(err(
            source,
            format!("a {w}-byte float .npy array: float64 or float32 is needed"),
        )),
        _ => Err(unsupported()),
    }
}

/// Reads a `.npy` file of `size` bytes if known (standard input: unknown).
pub(super) fn read(
    mut reader: Box<dyn BufRead>,
    source: String,
    size: Option<u64>,
) -> Result<Table, CliError> {
    let mut pre = [0u8; 8];
    fill(&mut reader, &mut pre).map_err(|e| {
        invalid(
            &source,
            e.say("it ends inside the magic and version".into()),
        )
    })?;
    if &pre[..6] != b"\x93NUMPY" {
        return Err(invalid(&source, "no magic string"));
    }
    // the header's length: 2 bytes in version 1, 4 in versions 2 and 3
    let field = match pre[6] {
        1 => 2,
        2 | 3 => 4,
        v => {
            return Err(invalid(
                &source,
                format!("format version {v}.{} (1.0, 2.0 and 3.0 are read)", pre[7]),
            ));
        }
    };
    let mut b = [0u8; 4];
    fill(&mut reader, &mut b[..field])
        .map_err(|e| invalid(&source, e.say("it ends inside the header length".into())))?;
    let len = u32::from_le_bytes(b) as usize;
    if len > MAX_HEADER {
        return Err(invalid(
            &source,
            format!("a header of {len} bytes (at most {MAX_HEADER})"),
        ));
    }
    let mut text = vec![0u8; len];
    fill(&mut reader, &mut text).map_err(|e| {
        invalid(
            &source,
            e.say(format!(
                "it ends after {} of the header's {len} bytes",
                e.got
            )),
        )
    })?;
    let h = header(&text).map_err(|what| invalid(&source, what))?;
    let (n, d) = match h.shape[..] {
        [n] => (n, 1),
        [n, d] => (n, d),
        ref s => {
            return Err(err(
                &source,
                format!(
                    "a .npy array of shape {s:?}: a 1-D array (n points) or a 2-D array (n x d) is needed"
                ),
            ));
        }
    };
    if n == 0 || d == 0 {
        return Err(err(
            &source,
            format!("an empty .npy array of shape ({n}, {d}): at least one point is needed"),
        ));
    }
    let (width, little) = float_type(&source, &h.descr)?;
    let too_big = || {
        err(
            &source,
            format!("a .npy array of shape ({n}, {d}) is too large"),
        )
    };
    let (n, d) = (
        usize::try_from(n).map_err(|_| too_big())?,
        usize::try_from(d).map_err(|_| too_big())?,
    );
    let total = n
        .checked_mul(d)
        .filter(|t| t.checked_mul(width).is_some())
        .ok_or_else(too_big)?;
    let cannot = |what: String| err(&source, format!("cannot read the .npy data: {what}"));
    // a file's size must be that of its header and values: checked before
    // the values are allocated, so a header cannot ask for more memory
    // than the file holds
    let start = (8 + field + len) as u64;
    let known = size.is_some();
    if let Some(size) = size {
        let want = start + (total * width) as u64;
        if size < want {
            let at = size.saturating_sub(start) / width as u64;
            return Err(cannot(format!(
                "the file ends after {at} of the {total} values of shape ({n}, {d})"
            )));
        }
        if size > want {
            return Err(cannot(follow(total, n, d)));
        }
    }
    let data = values(
        &mut reader,
        (n, d, total),
        (width, little, h.fortran),
        known,
    )
    .map_err(cannot)?;
    let t = Table {
        source,
        d,
        data,
        s: None,
        named: vec![],
        columns: (1..=d).collect(),
        s_column: None,
        lines: vec![],
        binary: true,
    };
    if let Some(k) = t.data.iter().position(|v| !v.is_finite()) {
        return Err(CliError::usage(format!(
            "{}: non-finite value {} (every value must be a finite number)",
            t.locate(k / d, k % d),
            t.data[k]
        )));
    }
    Ok(t)
}

/// The error of bytes after the values.
fn follow(total: usize, n: usize, d: usize) -> String {
    format!(
        "bytes follow the {total} values of shape ({n}, {d}) (a .npy file ends with its values)"
    )
}

/// The `total = n d` values, row-major, streamed through a small buffer;
/// a Fortran-order file is transposed on the way. With `known` (the
/// file's size matched the header) the table is allocated at once,
/// otherwise it grows as values arrive (a header read from a pipe cannot
/// reserve memory its values do not fill).
fn values(
    reader: &mut dyn Read,
    (n, d, total): (usize, usize, usize),
    (width, little, fortran): (usize, bool, bool),
    known: bool,
) -> Result<Vec<f64>, String> {
    const BUF: usize = 1 << 16;
    let direct = fortran && known;
    let mut data = if direct {
        vec![0.0; total]
    } else {
        Vec::with_capacity(if known { total } else { total.min(BUF) })
    };
    let mut buf = vec![0u8; BUF];
    let mut k = 0;
    while k < total {
        let m = (total - k).min(BUF / width);
        let bytes = &mut buf[..m * width];
        fill(reader, bytes).map_err(|e| {
            let at = k + e.got / width;
            e.say(format!(
                "the file ends after {at} of the {total} values of shape ({n}, {d})"
            ))
        })?;
        for (t, b) in bytes.chunks_exact(width).enumerate() {
            let v = match (width, little) {
                (8, true) => f64::from_le_bytes(b.try_into().unwrap_or([0; 8])),
                (8, false) => f64::from_be_bytes(b.try_into().unwrap_or([0; 8])),
                (_, true) => f64::from(f32::from_le_bytes(b.try_into().unwrap_or([0; 4]))),
                (_, false) => f64::from(f32::from_be_bytes(b.try_into().unwrap_or([0; 4]))),
            };
            if direct {
                let at = k + t;
                data[(at % n) * d + at / n] = v;
            } else {
                data.push(v);
            }
        }
        k += m;
    }
    let mut extra = [0u8; 1];
    if fill(reader, &mut extra).is_ok() {
        return Err(follow(total, n, d));
    }
    if fortran && !direct {
        data = (0..total).map(|at| data[(at % d) * n + at / d]).collect();
    }
    Ok(data)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Headers as numpy writes them, and the variants its reader accepts.
    #[test]
    fn headers_numpy_writes_parse() {
        let h = header(b"{'descr': '<f8', 'fortran_order': False, 'shape': (3, 2), }          \n")
            .unwrap();
        assert_eq!(
            h,
            Header {
                descr: Lit::Str("<f8".into()),
                fortran: false,
                shape: vec![3, 2]
            }
        );
        let h = header(b"{\"shape\": (7,), \"fortran_order\": True, \"descr\": \">f4\"}").unwrap();
        assert_eq!((h.shape, h.fortran), (vec![7], true));
        assert_eq!(
            header(b"{'descr':'<f8','fortran_order':False,'shape':(5L, 1L)}")
                .unwrap()
                .shape,
            vec![5, 1]
        );
        assert_eq!(
            header(b"{'descr': '<f8', 'fortran_order': False, 'shape': ()}")
                .unwrap()
                .shape,
            Vec::<u64>::new()
        );
        let h = header(
            b"{'descr': [('x', '<f8'), ('y', '<i4')], 'fortran_order': False, 'shape': (2,)}",
        )
        .unwrap();
        assert_eq!(h.descr, Lit::List);
    }

    /// Every malformed header is an error that names where.
    #[test]
    fn malformed_headers_are_refused() {
        for (text, want) in [
            (&b"\x0e"[..], "no dict"),
            (b"{'descr': '<f8', 'fortran_order': False}", "lacks one of"),
            (
                b"{'descr': '<f8', 'fortran_order': 0, 'shape': (1,)}",
                "no string, True",
            ),
            (
                b"{'descr': '<f8', 'fortran_order': False, 'shape': (1,), 'x': 1}",
                "no string, True",
            ),
            (
                b"{'descr': '<f8', 'fortran_order': False, 'shape': (1,), 'x': 'y'}",
                "unknown key 'x'",
            ),
            (
                b"{'descr': '<f8', 'fo\nrtran_order': False, 'shape': (1,)}",
                "unknown key 'fo\\nrtran_order'",
            ),
            (
                b"{'descr': '<f8', 'fortran_order': False, 'shape': (1,2}",
                "')' closing",
            ),
            (
                b"{'descr': '<f8', 'fortran_order': False, 'shape': (a,)}",
                "no integer",
            ),
            (
                b"{'descr': '<f8, 'fortran_order': False, 'shape': (1,)}",
                "'}' closing the dict at byte 17",
            ),
            (
                b"{'descr': '<f8', 'fortran_order': 'no', 'shape': (1,)}",
                "wrong type",
            ),
            (
                b"{'descr': '<f8', 'fortran_order': False, 'shape': (1,)} x",
                "goes on after",
            ),
            (
                b"{'descr': '<f\\x38', 'fortran_order': False, 'shape': (1,)}",
                "escape",
            ),
            (b"{'descr': '<f8", "not closed"),
        ] {
            let e = header(text).unwrap_err();
            assert!(e.contains(want), "{:?}: {e}", String::from_utf8_lossy(text));
        }
    }

    #[test]
    fn dtypes() {
        let ok = |s: &str| float_type("f", &Lit::Str(s.into())).ok();
        assert_eq!(ok("<f8"), Some((8, true)));
        assert_eq!(ok(">f4"), Some((4, false)));
        assert_eq!(ok("=f8"), Some((8, cfg!(target_endian = "little"))));
        for bad in ["<i8", "<f2", "f8", "", "<c16", "<f"] {
            assert!(ok(bad).is_none(), "{bad}");
        }
        // any byte of the dtype is escaped in the message (one printable line)
        let e = float_type("f", &Lit::Str("<\nf8".into())).unwrap_err();
        assert!(e.message.contains("dtype <\\nf8:"), "{}", e.message);
    }
}
