//! The `ldc` command line. Everything lives in [`ldcurves::cli`].
fn main() {
    let code = ldcurves::cli::main_from_env();
    std::process::exit(code);
}
