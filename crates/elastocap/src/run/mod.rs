//! `elastocap run SCENE.json`: one run of the spring-mesh model (Methods, "Numerics"): build or
//! read the mesh, set up Eq. MicroscopicEnergy ([`elastocap_springs::Model`]), continue in the
//! activity λ_m ([`elastocap_springs::sweep::sweep`]) and write each step as it finishes.
//!
//! The scene format is [`scene::Scene`] (documented key by key in `docs/scenes.md`). Outputs in
//! the directory `--out` (default `out/<scene file stem>`):
//!
//! - `series.csv`: a header ([`series::COLUMNS`]), then one row per λ_m step, rewritten
//!   (atomically) when the step finishes;
//! - `series.json`: the scene as parsed, the mesh, the model's terms and every step so far,
//!   rewritten (atomically) after each step; `finished` is true once the sweep is done;
//! - `step_0000.vtu`, ... (unless `outputs.vtu` is false): the deformed mesh of each step with
//!   point data `boundary`, `displacement` and cell data `energy`, `volume_ratio` (besides the
//!   mesh's own `surface`, `radius_ratio`);
//! - `series.png`, `series.svg` (unless `outputs.png` is false): λ against |γ̃_R|.
//!
//! - `state/`: what `--resume` needs ([`state`]).
//!
//! Every file is written under a temporary name and renamed into place ([`atomic`]), so a run
//! killed at any moment loses at most the step in flight and leaves no file half-written;
//! `--resume` continues it from the last finished step and gives the same `series.csv`, bit for
//! bit, as an uninterrupted run (the `seconds` column aside): the solver's sums are grouped the
//! same way on any thread count, and the sweep carries nothing from one grid step to the next
//! but the positions (saved bit for bit) and what follows from them
//! ([`elastocap_springs::sweep::sweep_from`]).
//!
//! A step that did not converge is kept and marked (`converged` false), never dropped. A fresh
//! run replaces what an earlier run left in the directory (`series.*`, `step_*.vtu`, `state/`).

pub mod atomic;
mod one;
pub mod plot;
pub mod scene;
pub mod series;
pub mod state;

use std::io::{IsTerminal as _, Write as _};
use std::path::{Path, PathBuf};

use anyhow::Context as _;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};

use crate::Output;
use crate::cli::{Global, Run};
pub use one::is_step_file;
use scene::Scene;

/// Arguments of `elastocap run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// The scene: a JSON file (see docs/scenes.md; examples in scenes/)
    pub scene: PathBuf,
    /// Output directory [default: out/STEM, STEM the scene file name without its extension]
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// No progress bar on stderr (there is none when stderr is not a terminal)
    #[arg(long)]
    pub no_progress: bool,
    /// Continue a killed run in --out from its last finished step (a missing or empty --out
    /// starts afresh); refused when the scene changed
    #[arg(long)]
    pub resume: bool,
}

/// The progress bar: visible only on a terminal and without `--no-progress`.
fn progress(show: bool) -> ProgressBar {
    if !show {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(0);
    if let Ok(style) =
        ProgressStyle::with_template("  λ_m {msg:<26} [{bar:30}] {pos}/{len} {elapsed}/{eta}")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

impl Run for RunArgs {
    fn run(&self, _global: &Global) -> anyhow::Result<Output> {
        let show = !self.no_progress && std::io::stderr().is_terminal();
        let scene_path = self.scene.display().to_string();
        let ctx = || format!("scene {scene_path}");
        let scene = Scene::load(&self.scene).with_context(ctx)?;
        let scene_dir = self
            .scene
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        let source = scene.check(scene_dir).with_context(ctx)?;
        let stem = self
            .scene
            .file_stem()
            .map_or_else(|| "scene".into(), |s| s.to_string_lossy().into_owned());
        let out_dir = self
            .out
            .clone()
            .unwrap_or_else(|| Path::new("out").join(&stem));
        atomic::ensure_writable_dir(&out_dir)?;
        let outcome = one::run_one(&one::RunSpec {
            scene: &scene,
            source: &source,
            scene_file: &scene_path,
            label: &stem,
            dir: &out_dir,
            resume: self.resume,
            bar: progress(show),
        })
        .with_context(ctx)?;
        let _ = writeln!(
            std::io::stderr(),
            "elastocap run: {} steps{}, {}; outputs in {}",
            outcome.steps,
            outcome
                .resumed_at
                .map_or(String::new(), |k| format!(" (resumed at step {k})")),
            if outcome.all_converged {
                "all converged"
            } else {
                "NOT all converged"
            },
            out_dir.display()
        );
        Ok(outcome.output)
    }
}
