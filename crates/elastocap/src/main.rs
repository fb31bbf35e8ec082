//! The `elastocap` program; everything lives in the library ([`elastocap::cli::main`]).

fn main() -> std::process::ExitCode {
    elastocap::cli::main()
}
