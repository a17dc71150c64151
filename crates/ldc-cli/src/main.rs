//! The `ldc` binary. Everything lives in the `ldc_cli` library.
fn main() {
    let code = ldc_cli::main_from_env();
    std::process::exit(code);
}
