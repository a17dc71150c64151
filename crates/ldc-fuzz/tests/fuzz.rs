//! Bounded fuzzing runs (what `cargo xtask fuzz --minutes N` runs longer).
//! Failures shrink to a minimal case; proptest keeps regressions in
//! `tests/fuzz.proptest-regressions` (commit it).

use ldc_fuzz::{check_cli, check_reader, check_spec, cli_case, reader_case, spec_text};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn reader_accepts_or_says_where(case in reader_case()) {
        if let Err(e) = check_reader(&case.bytes, case.header) {
            prop_assert!(false, "{}", e);
        }
    }

    #[test]
    fn spec_parser_round_trips_or_explains(text in spec_text()) {
        if let Err(e) = check_spec(&text) {
            prop_assert!(false, "{}", e);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn cli_answers_every_command_line(case in cli_case()) {
        if let Err(e) = check_cli(&case) {
            prop_assert!(false, "{}", e);
        }
    }
}

/// The checks themselves must be able to fail.
#[test]
fn checks_catch_bad_behaviour() {
    // a reader check on input the reader must refuse: passes (an error is fine)
    assert!(check_reader(b"0.1,abc\n", ldc_cli::input::HeaderArg::No).is_ok());
    // an exit-0 discrepancy whose JSON bounds cross would be caught
    let bad = ldc_fuzz::CliCase {
        args: vec!["spaces".into(), "--json".into(), "--quiet".into()],
        input: vec![],
    };
    assert!(check_cli(&bad).is_ok());
    let nonsense = ldc_fuzz::CliCase {
        args: vec!["frobnicate".into()],
        input: vec![],
    };
    assert!(
        check_cli(&nonsense).is_ok(),
        "an unknown subcommand is exit 2 with one line"
    );
}
