//! The space-spec parser: random names, cases, keys and values.

use crate::AWKWARD_NUMBERS;
use ldcurves::metric::{Space, CATALOGUE};
use proptest::prelude::*;

/// A random specification: a catalogue name (in random case) or noise,
/// with random `key=value` pairs, or arbitrary text.
pub fn spec_text() -> impl Strategy<Value = String> {
    let names: Vec<&'static str> = CATALOGUE
        .iter()
        .map(|s| s.name)
        .chain(["", "cube3", "grid"])
        .collect();
    let keys: Vec<&'static str> = CATALOGUE
        .iter()
        .flat_map(|s| s.params.iter().map(|p| p.name))
        .chain(["x", "", "D"])
        .collect();
    let pair = (
        proptest::sample::select(keys),
        proptest::sample::select(AWKWARD_NUMBERS),
    )
        .prop_map(|(k, v)| format!("{k}={v}"));
    let structured = (
        proptest::sample::select(names),
        any::<u8>(),
        proptest::collection::vec(pair, 0..5),
        prop_oneof![Just(":"), Just(": "), Just("::"), Just("")],
    )
        .prop_map(|(name, case, pairs, colon)| {
            let name = match case % 3 {
                0 => name.to_string(),
                1 => name.to_uppercase(),
                _ => name
                    .chars()
                    .enumerate()
                    .map(|(i, c)| {
                        if i % 2 == 0 {
                            c.to_ascii_uppercase()
                        } else {
                            c
                        }
                    })
                    .collect(),
            };
            if pairs.is_empty() {
                name
            } else {
                format!("{name}{colon}{}", pairs.join(","))
            }
        });
    prop_oneof![4 => structured, 1 => "\\PC{0,40}"]
}

/// What must hold: a space whose canonical text parses back to itself, or
/// an error with a one-line message.
pub fn check_spec(text: &str) -> Result<(), String> {
    match text.parse::<Space>() {
        Ok(s) => {
            let canonical = s.to_string();
            match canonical.parse::<Space>() {
                Ok(t) if t == s => Ok(()),
                Ok(t) => Err(format!("`{canonical}` parses to {t:?}, not {s:?}")),
                Err(e) => Err(format!(
                    "the canonical text `{canonical}` does not parse: {e}"
                )),
            }
        }
        Err(e) => {
            let m = e.to_string();
            if m.is_empty() || m.contains('\n') {
                Err(format!("bad message {m:?}"))
            } else {
                Ok(())
            }
        }
    }
}
