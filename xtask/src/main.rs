//! `cargo xtask verify`: see [`verify`].
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod arms;
mod coverage;
mod coverage_figs;
mod coverage_floors;
mod crosslib;
mod cube;
mod discrepancy;
mod figures;
mod figures_several;
mod figures_spaces;
mod filling;
mod floors;
mod fuzz;
mod plot;
mod report;
mod several;
mod spaces;
mod verify;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let code = match args.first().map(String::as_str) {
        Some("verify") => verify::main(&args[1..]),
        Some("figures-spaces") => figures_spaces::main(&args[1..]),
        Some("fuzz") => fuzz::main(&args[1..]),
        Some("floors") => floors::main(&args[1..]),
        Some("coverage") => coverage::main(&args[1..]),
        _ => {
            eprintln!(
                "usage: cargo xtask verify [--quick] [--out DIR] | cargo xtask floors [--quick] [--out DIR] | cargo xtask coverage [--quick] [--out DIR] | cargo xtask fuzz [--minutes N] [--seed S]"
            );
            2
        }
    };
    std::process::exit(code);
}
