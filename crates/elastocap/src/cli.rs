//! The command line: parsing (clap derive), dispatch, printing, exit statuses and the panic hook.
//!
//! # Adding a subcommand
//!
//! A subcommand is one module plus one variant. The module (say `src/run.rs`, declared in
//! `lib.rs`) defines its arguments and implements [`Run`]:
//!
//! ```ignore
//! /// Arguments of `elastocap run`.
//! #[derive(Debug, clap::Args)]
//! pub struct RunArgs {
//!     /// Scene to run.
//!     pub scene: String,
//! }
//!
//! impl crate::command::Run for RunArgs {
//!     fn run(&self, _global: &crate::command::Global) -> anyhow::Result<crate::Output> {
//!         let json = serde_json::json!({ "command": "run", "scene": self.scene });
//!         Ok(crate::Output::new(format!("ran {}\n", self.scene), json))
//!     }
//! }
//! ```
//!
//! and [`Command`] gets the variant (its doc comment is the line in `elastocap --help`) and the
//! arm in `Command::run`:
//!
//! ```ignore
//! /// Run a spring-mesh scene.
//! Run(crate::run::RunArgs),
//! // ...
//! Command::Run(a) => a.run(global),
//! ```
//!
//! A group of subcommands (`elastocap sphere threshold`) is an `Args` struct holding a
//! `#[command(subcommand)]` enum, as in [`crate::quick::sphere`]. Bad values are reported by
//! mapping the library's typed error with [`crate::error::flags`] (exit status 2); any other
//! error returned from `run` is a runtime error (exit status 1).

use std::io::{self, Write};
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use crate::Output;
pub use crate::command::{Global, Run};
use crate::error::{ArgError, SceneError};
use crate::quick;

/// `elastocap`: quick questions about active elastocapillary solids (negative surface tension).
#[derive(Debug, Parser)]
#[command(
    name = "elastocap",
    version,
    about = "Active elastocapillarity from the command line: droplet thresholds, half-space \
             dispersion, ellipsoid shape minima, ball meshes, spring-mesh runs",
    long_about = None,
    arg_required_else_help = true,
    propagate_version = true
)]
pub struct Cli {
    /// Options that apply to every subcommand.
    #[command(flatten)]
    pub global: Global,
    /// The subcommand.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands; each variant's doc comment is its line in `elastocap --help`.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Spherical droplet: instability thresholds γ̃_R(l, κ̃_R) and the first unstable mode
    Sphere(quick::sphere::SphereArgs),
    /// Planar half-space: surface-wave frequency ω̃_γ(q̃_γ, κ̃_γ)
    Planar(quick::planar::PlanarArgs),
    /// Ellipsoid shapes: local minima of the Mooney–Rivlin energy F̃(λ)
    Shape(quick::shape::ShapeArgs),
    /// Tetrahedral meshes: a disordered ball written as VTU
    Mesh(quick::mesh::MeshArgs),
    /// Spring-mesh scene: relax the meshed ball while the activity λ_m falls; CSV, JSON, VTU, plot
    Run(crate::run::RunArgs),
    /// Measure μ, B, γ(λ_m), κ, κ_G and α̃ of a scene's mesh; the paper's estimates beside them
    Measure(crate::measure::MeasureArgs),
    /// Join the folders of a grid's shards (`run --shard I/N`) into one grid folder
    Merge(crate::run::merge::MergeArgs),
    /// Write (and with --submit, submit) a Slurm job array running a grid's shards, and its merge
    Slurm(crate::run::slurm::SlurmArgs),
}

impl Command {
    /// Dispatches to the subcommand's [`Run`] implementation.
    pub fn run(&self, global: &Global) -> anyhow::Result<Output> {
        match self {
            Command::Sphere(a) => a.run(global),
            Command::Planar(a) => a.run(global),
            Command::Shape(a) => a.run(global),
            Command::Mesh(a) => a.run(global),
            Command::Run(a) => a.run(global),
            Command::Measure(a) => a.run(global),
            Command::Merge(a) => a.run(global),
            Command::Slurm(a) => a.run(global),
        }
    }
}

/// Exit status of runtime errors.
pub const EXIT_RUNTIME: u8 = 1;
/// Exit status of usage errors (clap's own and rejected argument values).
pub const EXIT_USAGE: u8 = 2;
/// Exit status after an internal error (a panic), set by the panic hook.
pub const EXIT_INTERNAL: i32 = 101;

/// The program: installs the panic hook, parses `std::env::args`, runs the subcommand, prints
/// its output and maps errors to exit statuses (see the [crate docs](crate)).
pub fn main() -> ExitCode {
    install_panic_hook();
    main_from(std::env::args_os())
}

/// [`main`] on explicit arguments (the first is the program name), without the panic hook.
pub fn main_from<I, T>(args: I) -> ExitCode
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            // Help and version go to stdout with status 0, errors to stderr with status 2.
            let _ = e.print();
            return ExitCode::from(u8::try_from(e.exit_code()).unwrap_or(EXIT_USAGE));
        }
    };
    match cli.command.run(&cli.global) {
        Ok(out) => match out.print(cli.global.json) {
            Ok(()) => ExitCode::SUCCESS,
            // `elastocap ... | head`: the reader left, nothing more to say.
            Err(e) if e.kind() == io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
            Err(e) => report(&anyhow::Error::new(e).context("writing the output")),
        },
        Err(e) => report(&e),
    }
}

/// Prints `error: ...` (the whole cause chain on one line) and returns the exit status.
fn report(e: &anyhow::Error) -> ExitCode {
    let _ = writeln!(io::stderr(), "error: {e:#}");
    ExitCode::from(exit_status(e))
}

/// The exit status for an error: [`EXIT_USAGE`] for an [`ArgError`], a [`SceneError`] or a
/// refused output folder ([`crate::run::state::Refused`]), else [`EXIT_RUNTIME`].
pub fn exit_status(e: &anyhow::Error) -> u8 {
    if e.downcast_ref::<ArgError>().is_some()
        || e.downcast_ref::<SceneError>().is_some()
        || e.downcast_ref::<crate::run::state::Refused>().is_some()
    {
        EXIT_USAGE
    } else {
        EXIT_RUNTIME
    }
}

/// Replaces Rust's panic message by a one-line "internal error" report and exits with
/// [`EXIT_INTERNAL`]. A backstop: no code path is meant to panic.
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let location = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        let _ = writeln!(
            io::stderr(),
            "error: internal error{location}: {}; this is a bug in elastocap, please report it \
             with the command line that caused it",
            panic_message(info.payload())
        );
        std::process::exit(EXIT_INTERNAL);
    }));
}

/// The message of a panic payload (`&str` or `String`; anything else is unnamed).
pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> &str {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s
    } else {
        "unknown cause"
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clap_definition_is_consistent() {
        use clap::CommandFactory;
        Cli::command().debug_assert();
    }

    #[test]
    fn panic_payloads_are_named() {
        let s: Box<dyn std::any::Any + Send> = Box::new("boom");
        assert_eq!(panic_message(s.as_ref()), "boom");
        let s: Box<dyn std::any::Any + Send> = Box::new(String::from("bang"));
        assert_eq!(panic_message(s.as_ref()), "bang");
        let s: Box<dyn std::any::Any + Send> = Box::new(3);
        assert_eq!(panic_message(s.as_ref()), "unknown cause");
    }

    #[test]
    fn arg_errors_are_usage_errors() {
        let e = anyhow::Error::new(ArgError::new("--l", "0", "l ≥ 2"));
        assert_eq!(exit_status(&e), EXIT_USAGE);
        assert_eq!(exit_status(&anyhow::anyhow!("no root")), EXIT_RUNTIME);
        // Also under context (`scene x.json: ...`).
        let e = anyhow::Error::new(SceneError::field("material.k_mm", "unknown field"))
            .context("scene x.json");
        assert_eq!(exit_status(&e), EXIT_USAGE);
        let e = anyhow::Error::new(ArgError::new("material.k_m", "-1", "k_m > 0")).context("scene");
        assert_eq!(exit_status(&e), EXIT_USAGE);
    }
}
