//! `cargo xtask fuzz --minutes N [--seed S]`: the fuzz targets of
//! `ldc-fuzz` (the input reader, the space-spec parser, the `ldc` entry
//! point) for N minutes; prints the cases run and every failing case, and
//! exits 1 if there was one.

use std::time::Duration;

pub fn main(args: &[String]) -> i32 {
    let mut minutes = 1.0f64;
    let mut seed = 0u64;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let value = it.next().map(String::as_str);
        match (a.as_str(), value.map(str::parse::<f64>)) {
            ("--minutes", Some(Ok(m))) if m.is_finite() && m > 0.0 => minutes = m,
            ("--seed", Some(Ok(s))) if s >= 0.0 && s.fract() == 0.0 => seed = s as u64,
            _ => {
                eprintln!("usage: cargo xtask fuzz [--minutes N (> 0, default 1)] [--seed S]");
                return 2;
            }
        }
    }
    eprintln!("fuzzing for {minutes} min from seed {seed}");
    let report = ldc_fuzz::run_for(Duration::from_secs_f64(minutes * 60.0), seed, |r| {
        eprintln!(
            "  cases: reader {}, spec {}, cli {} (exit 0/1/2: {:?}); failures {}",
            r.cases[0],
            r.cases[1],
            r.cases[2],
            r.cli_exit,
            r.failures.len()
        );
    });
    println!(
        "cases: reader {}, spec {}, cli {} (exit 0/1/2: {:?})",
        report.cases[0], report.cases[1], report.cases[2], report.cli_exit
    );
    for f in &report.failures {
        println!("FAILED {f}");
    }
    println!("{} failing cases", report.failures.len());
    i32::from(!report.failures.is_empty())
}
