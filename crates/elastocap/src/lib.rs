//! `elastocap`: the command-line program of the workspace, for quick questions about active
//! elastocapillary solids (Results and Methods of "Active elastocapillarity in soft solids with
//! negative surface tension") without writing Rust.
//!
//! # Usage
//!
//! ```text
//! elastocap sphere threshold --l 2 --kappa-r 0.1     # γ̃_R at which mode l goes unstable
//! elastocap sphere mode --kappa-r 0.01               # first unstable l and its γ̃_R
//! elastocap planar omega --q 1 --kappa 0.1           # ω̃_γ of the active half-space
//! elastocap shape minima --alpha 0.4 --kappa-r 0.3 --gamma-r -3.2
//!                                                    # local minima of F̃(λ), Mooney–Rivlin
//! elastocap mesh ball --edge 0.2 --out ball.vtu      # disordered ball mesh (VTU)
//! elastocap mesh ball --vertices 650 --out ball.vtu  # ... edge chosen for ~650 vertices
//! elastocap --json sphere mode --kappa-r 0.01        # one JSON object, for scripts
//! elastocap run scenes/quick.json                    # spring-mesh run: λ_m from 1 down,
//!                                                    # out/quick/series.{csv,json,png,svg}, VTU
//! elastocap run scene.json --out d --resume          # continue a killed run where it stopped
//! elastocap run grid.json --out g --shard 0/4        # a scene with lists: one part of its grid
//! elastocap measure scenes/measure-quick.json      # μ, B, γ, κ, κ_G, α̃ measured on the mesh
//! elastocap merge --out g g0 g1 g2 g3                # join a grid's shards
//! elastocap slurm grid.json --out g --submit         # a Slurm job array and its merge job
//! ```
//!
//! Every command prints plain text by default; with `--json` (anywhere on the command line) it
//! prints one JSON object instead, with the inputs and results as named fields, a `command`
//! field (`"sphere threshold"`, ...) and a `units` object naming the unit or notation of each
//! field. Infinite values (an open end of a range) are `null` in JSON.
//!
//! Notation and units are the paper's: R units for the droplet ($\tilde\gamma_R = \gamma/(\mu R)$,
//! $\tilde\kappa_R = \kappa/(\mu R^3)$, effective tension
//! $\Gamma = \tilde\gamma_R + \tilde\kappa_R\,l(l+1)$), $l_\gamma = |\gamma|/\mu$ units for the
//! half-space ($\tilde q_\gamma$, $\tilde\kappa_\gamma$, $\tilde\omega_\gamma$), the energy
//! $\tilde F = F/(\mu R^3)$ of the ellipsoid, and the mesh in the length unit of `--radius`.
//!
//! # Exit status
//!
//! - 0: success (also `--help`, `--version`);
//! - 1: the computation failed (no solution, no convergence, an I/O error);
//! - 2: a usage error: clap's own (unknown subcommand, missing or unparsable argument), or an
//!   argument value the libraries reject (`--kappa-r -1`, `--edge 0`, `--q nan`);
//! - 101: an internal error (a bug: a panic caught by the hook of [`cli::main`]).
//!
//! Errors are one line on stderr, `error: ...`, naming the argument, its value and what is
//! allowed.
//!
//! # Adding a subcommand
//!
//! One module holding an `Args` type that implements [`cli::Run`], one variant of
//! [`cli::Command`] and its arm in `Command::run` (see [`cli`]).
#![warn(missing_docs)]

pub mod cli;
pub mod command;
pub mod error;
pub mod measure;
pub mod output;
pub mod quick;
pub mod run;

pub use error::ArgError;
pub use output::Output;
