//! `cargo xtask`: see the library documentation.

fn main() {
    if let Err(e) = xtask::run_cli() {
        eprintln!("error: {e:#}");
        std::process::exit(1);
    }
}
