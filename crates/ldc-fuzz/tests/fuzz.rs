//! Bounded fuzzing runs (what `cargo xtask fuzz --minutes N` runs longer).
//! Failures shrink to a minimal case; proptest keeps regressions in
//! `tests/fuzz.proptest-regressions` (commit it).

use ldc_fuzz::{
    check_cli, check_read_error, check_reader, check_run, check_spec, check_table, cli_case,
    reader_case, spec_text,
};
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

/// The checks accept good runs (the real CLI and reader)...
#[test]
fn checks_pass_good_behaviour() {
    // a reader check on input the reader must refuse: passes (an error is fine)
    assert!(check_reader(b"0.1,abc\n", ldc_cli::input::HeaderArg::No).is_ok());
    let ok = ldc_fuzz::CliCase {
        args: vec!["spaces".into(), "--json".into(), "--quiet".into()],
        input: vec![],
    };
    assert!(check_cli(&ok).is_ok());
    let nonsense = ldc_fuzz::CliCase {
        args: vec!["frobnicate".into()],
        input: vec![],
    };
    assert!(
        check_cli(&nonsense).is_ok(),
        "an unknown subcommand is exit 2 with one line"
    );
}

/// ... and each of them fires on the bad run it is there for (fed to the
/// check directly: the real programs do not misbehave on demand).
#[test]
fn checks_fire_on_bad_behaviour() {
    let disc = |measure: &str| {
        vec![
            "discrepancy".to_string(),
            "--measure".into(),
            measure.into(),
        ]
    };
    let run = |args: &[String], code: i32, out: &str, err: &str| {
        check_run(args, code, out.as_bytes(), err)
    };
    let star = disc("star");
    // a good report passes
    assert!(run(
        &star,
        0,
        r#"{"measure":"star","lower":0.1,"upper":0.2,"value":0.1}"#,
        ""
    )
    .is_ok());
    // crossed, out of [0, 1], NaN (not JSON), a missing upper, a value outside
    for bad in [
        r#"{"measure":"star","lower":0.3,"upper":0.2,"value":0.3}"#,
        r#"{"measure":"extreme","lower":0.3,"upper":1.5,"value":0.3}"#,
        r#"{"measure":"star","lower":NaN,"upper":0.2,"value":0.1}"#,
        r#"{"measure":"star","lower":-0.1,"upper":0.2,"value":0.1}"#,
        r#"{"measure":"star","lower":0.1,"value":0.1}"#,
        r#"{"measure":"star","lower":0.1,"upper":0.2,"value":0.5}"#,
        r#"{"measure":"star","upper":0.2}"#,
    ] {
        assert!(run(&star, 0, bad, "").is_err(), "not caught: {bad}");
    }
    // exit 0 with a message; exit 2 with stdout; exit 2 with no or two lines; a crash
    assert!(run(
        &star,
        0,
        r#"{"measure":"star","lower":0.1,"upper":0.2}"#,
        "warning"
    )
    .is_err());
    assert!(run(&star, 2, "partial", "error: bad input").is_err());
    assert!(run(&star, 2, "", "").is_err());
    assert!(run(&star, 2, "", "error: one\ntwo\n").is_err());
    assert!(run(&star, 101, "", "thread 'main' panicked").is_err());
    assert_eq!(run(&star, 2, "", "error: bad input\n"), Ok(2));
    // a curve CSV with a non-finite or non-numeric value
    let curve = vec!["curve".to_string()];
    assert!(run(&curve, 0, "s,x1,x2\n0,0.5,0.5\n", "").is_ok());
    assert!(run(&curve, 0, "s,x1,x2\n0,NaN,0.5\n", "").is_err());
    assert!(run(&curve, 0, "s,x1,x2\n0,inf,0.5\n", "").is_err());
    assert!(run(&curve, 0, "s,x1,x2\n0,abc,0.5\n", "").is_err());
    // the reader's checks: a NaN accepted, ragged rows, a lost row, no table, a bad refusal
    let text = b"0.1,0.2\n0.3,0.4\n";
    assert!(check_table(text, 2, &[0.1, 0.2, 0.3, 0.4]).is_ok());
    assert!(check_table(text, 2, &[0.1, f64::NAN, 0.3, 0.4]).is_err());
    assert!(check_table(text, 2, &[0.1, 0.2, 0.3]).is_err());
    assert!(
        check_table(text, 2, &[0.1, 0.2]).is_ok(),
        "one line may be a header"
    );
    assert!(check_table(b"0.1,0.2\n0.3,0.4\n0.5,0.6\n", 2, &[0.1, 0.2]).is_err());
    assert!(check_table(text, 0, &[]).is_err());
    assert!(check_read_error(2, "bad number `abc` on line 1").is_ok());
    assert!(check_read_error(1, "bad number").is_err());
    assert!(check_read_error(2, "").is_err());
    assert!(check_read_error(2, "two\nlines").is_err());
}
