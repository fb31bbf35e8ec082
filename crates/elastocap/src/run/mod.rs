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
//! A scene may give lists for material and mesh parameters ([`grid::GRID_KEYS`]): the run is
//! then a grid of runs, one folder each, indexed in `runs.csv` ([`grid`]); `--shard I/N` runs
//! one interleaved part, [`merge`] joins the parts, [`slurm`] writes the job array that runs
//! them on a cluster. `outputs.movie` adds [`movie`].
//!
//! A step that did not converge is kept and marked (`converged` false), never dropped. A fresh
//! run replaces what an earlier run left in the directory (`series.*`, `step_*.vtu`, `state/`).

pub mod atomic;
pub mod grid;
pub mod merge;
pub mod movie;
mod one;
pub mod plot;
pub mod scene;
pub mod series;
pub mod slurm;
pub mod state;

use std::fmt::Write as _;
use std::io::{IsTerminal as _, Write as _};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use anyhow::Context as _;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::json;

use crate::command::{Global, Run};
use crate::error::SceneError;
use crate::{ArgError, Output};
use grid::{Grid, RunStatus, Shard};
pub use one::is_step_file;
use scene::MeshSource;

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
    /// Only the I-th of N interleaved parts of a grid (runs I, I+N, I+2N, ...; 0 ≤ I < N)
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// Runs of a grid in parallel; the cores are shared out, no run gets fewer than one
    #[arg(long, default_value_t = 1, value_name = "K")]
    pub jobs: usize,
    /// Run a grid of more than the limit of runs (see docs/scenes.md)
    #[arg(long)]
    pub yes: bool,
}

/// The progress bar: visible only on a terminal and without `--no-progress`.
fn progress(show: bool, what: &str) -> ProgressBar {
    if !show {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(0);
    if let Ok(style) = ProgressStyle::with_template(&format!(
        "  {what} {{msg:<26}} [{{bar:30}}] {{pos}}/{{len}} {{elapsed}}/{{eta}}"
    )) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

/// A scene file read, expanded and checked: every run's mesh source.
pub struct Loaded {
    /// The expanded grid (one run for a scene without lists).
    pub grid: Grid,
    /// The mesh source of each run.
    pub sources: Vec<MeshSource>,
}

/// Reads a scene file, expands its lists and checks every run (before any work starts); a
/// grid of more than [`grid::LIMIT`] runs is refused without `yes` before it is expanded.
pub fn load_scene(path: &Path, yes: bool) -> anyhow::Result<Loaded> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| SceneError::file(format!("cannot read the scene file: {e}")))?;
    let grid = grid::parse_checked(&text, yes)?;
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let mut sources = Vec::with_capacity(grid.runs.len());
    for r in &grid.runs {
        let src = r.scene.check(dir);
        let src = if grid.axes.is_empty() {
            src?
        } else {
            src.with_context(|| format!("grid run {}", r.folder))?
        };
        sources.push(src);
    }
    Ok(Loaded { grid, sources })
}

impl Run for RunArgs {
    fn run(&self, _global: &Global) -> anyhow::Result<Output> {
        let show = !self.no_progress && std::io::stderr().is_terminal();
        let scene_path = self.scene.display().to_string();
        let ctx = || format!("scene {scene_path}");
        let shard = self.shard.as_deref().map(Shard::parse).transpose()?;
        if self.jobs == 0 {
            return Err(ArgError::new("--jobs", "0", "at least 1 run at a time").into());
        }
        let t_expand = std::time::Instant::now();
        let loaded = load_scene(&self.scene, self.yes).with_context(ctx)?;
        let expand_seconds = t_expand.elapsed().as_secs_f64();
        let n = loaded.grid.runs.len();
        if let Some(s) = shard
            && s.count > n
        {
            return Err(ArgError::new(
                "--shard",
                s.to_string(),
                format!("I/N with N at most the scene's {n} runs"),
            )
            .into());
        }
        let stem = self
            .scene
            .file_stem()
            .map_or_else(|| "scene".into(), |s| s.to_string_lossy().into_owned());
        let out_dir = self
            .out
            .clone()
            .unwrap_or_else(|| Path::new("out").join(&stem));
        atomic::ensure_writable_dir(&out_dir)?;

        if loaded.grid.axes.is_empty() {
            let outcome = one::run_one(&one::RunSpec {
                scene: &loaded.grid.runs[0].scene,
                source: &loaded.sources[0],
                scene_file: &scene_path,
                label: &stem,
                dir: &out_dir,
                resume: self.resume,
                bar: progress(show, "λ_m"),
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
            return Ok(outcome.output);
        }
        run_grid(&GridJob {
            loaded: &loaded,
            scene_file: &scene_path,
            dir: &out_dir,
            shard,
            resume: self.resume,
            jobs: self.jobs,
            show,
            expand_seconds,
        })
        .with_context(ctx)
    }
}

/// A grid to run.
struct GridJob<'a> {
    loaded: &'a Loaded,
    scene_file: &'a str,
    dir: &'a Path,
    shard: Option<Shard>,
    resume: bool,
    jobs: usize,
    show: bool,
    /// Seconds spent reading, expanding and checking the scene.
    expand_seconds: f64,
}

/// Runs the runs of a grid (of one shard) in `job.dir/<folder>`, `job.jobs` at a time, each in
/// its own rayon pool of cores/jobs threads (the solver's results do not depend on the thread
/// count), keeping `runs.csv` up to date as runs finish.
fn run_grid(job: &GridJob) -> anyhow::Result<Output> {
    let t0 = std::time::Instant::now();
    let grid = &job.loaded.grid;
    let dir = job.dir;
    let t_index = std::time::Instant::now();
    grid::prepare(dir, grid, job.shard, job.resume)?;
    let todo: Vec<usize> = (0..grid.runs.len())
        .filter(|&i| job.shard.is_none_or(|s| s.has(i)))
        .collect();
    let sums: Mutex<(f64, f64)> = Mutex::new((0.0, 0.0));
    let status: Mutex<Vec<(usize, RunStatus)>> = Mutex::new(
        todo.iter()
            .map(|&i| (i, RunStatus::read(&grid::run_dir(dir, &grid.runs[i]))))
            .collect(),
    );
    // Without --resume the folders were removed: nothing is finished.
    if !job.resume {
        for s in status
            .lock()
            .map_err(|_| anyhow::anyhow!("poisoned"))?
            .iter_mut()
        {
            s.1 = RunStatus::default();
        }
    }
    grid::write_runs_csv(
        dir,
        grid,
        &status.lock().map_err(|_| anyhow::anyhow!("poisoned"))?,
    )?;
    let index_time = Mutex::new(t_index.elapsed());
    let bar = progress(job.show, "runs");
    bar.set_length(todo.len() as u64);
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let workers = job.jobs.min(todo.len()).max(1);
    let threads = (cores / workers).max(1);
    let next = AtomicUsize::new(0);
    let failures: Mutex<Vec<String>> = Mutex::new(Vec::new());
    let work = || -> anyhow::Result<()> {
        let pool = if workers > 1 {
            Some(
                rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .context("starting a thread pool")?,
            )
        } else {
            None
        };
        loop {
            let k = next.fetch_add(1, Ordering::SeqCst);
            let Some(&i) = todo.get(k) else {
                return Ok(());
            };
            let run = &grid.runs[i];
            let rdir = grid::run_dir(dir, run);
            let spec = one::RunSpec {
                scene: &run.scene,
                source: &job.loaded.sources[i],
                scene_file: job.scene_file,
                label: &run.folder,
                dir: &rdir,
                resume: job.resume,
                bar: ProgressBar::hidden(),
            };
            let result = match &pool {
                Some(p) => p.install(|| one::run_one(&spec)),
                None => one::run_one(&spec),
            };
            match result {
                Err(e) => {
                    if let Ok(mut f) = failures.lock() {
                        f.push(format!("{}: {e:#}", run.folder));
                    }
                }
                Ok(o) => {
                    if let Ok(mut t) = sums.lock() {
                        t.0 += o.sweep_seconds;
                        t.1 += o.overhead_seconds;
                    }
                }
            }
            let st = RunStatus::read(&rdir);
            if let Ok(mut s) = status.lock() {
                if let Some(row) = s.iter_mut().find(|r| r.0 == i) {
                    row.1 = st;
                }
                let t = std::time::Instant::now();
                grid::write_runs_csv(dir, grid, &s)?;
                if let Ok(mut it) = index_time.lock() {
                    *it += t.elapsed();
                }
            }
            bar.set_message(run.folder.clone());
            bar.inc(1);
        }
    };
    let results: Vec<anyhow::Result<()>> = std::thread::scope(|sc| {
        let handles: Vec<_> = (0..workers).map(|_| sc.spawn(work)).collect();
        handles
            .into_iter()
            .map(|h| {
                h.join()
                    .unwrap_or_else(|_| Err(anyhow::anyhow!("a run panicked")))
            })
            .collect()
    });
    bar.finish_and_clear();
    for r in results {
        r?;
    }
    let index_seconds = index_time
        .into_inner()
        .map_err(|_| anyhow::anyhow!("poisoned"))?
        .as_secs_f64();
    let (sweep_seconds, runs_overhead) =
        sums.into_inner().map_err(|_| anyhow::anyhow!("poisoned"))?;
    let status = status
        .into_inner()
        .map_err(|_| anyhow::anyhow!("poisoned"))?;
    let failures = failures
        .into_inner()
        .map_err(|_| anyhow::anyhow!("poisoned"))?;
    let finished = status.iter().filter(|s| s.1.finished).count();
    let converged = status.iter().filter(|s| s.1.converged).count();
    let seconds = t0.elapsed().as_secs_f64();
    let _ = writeln!(
        std::io::stderr(),
        "elastocap run: {} of {} runs{} finished, {converged} all converged, {seconds:.1} s; \
         index in {}",
        finished,
        status.len(),
        job.shard.map_or(String::new(), |s| format!(" (shard {s})")),
        dir.join("runs.csv").display()
    );
    if !failures.is_empty() {
        anyhow::bail!(
            "{} of {} runs failed: {}",
            failures.len(),
            status.len(),
            failures.join("; ")
        );
    }
    let mut t = String::new();
    let _ = writeln!(t, "elastocap run {} (grid)", job.scene_file);
    let _ = writeln!(
        t,
        "  runs          {} of {}{}, {finished} finished, {converged} all converged",
        status.len(),
        grid.runs.len(),
        job.shard.map_or(String::new(), |s| format!(" (shard {s})"))
    );
    for (i, s) in &status {
        let _ = writeln!(
            t,
            "  {:<13} {} steps, {}{}",
            i,
            s.steps,
            if s.converged {
                "converged"
            } else {
                "NOT all converged"
            },
            format_args!(", {}", grid.runs[*i].folder)
        );
    }
    let _ = writeln!(t, "  wall time     {seconds:.1} s");
    let _ = writeln!(
        t,
        "  wrote         {}: runs.csv, grid.json, one folder per run",
        dir.display()
    );
    let json = json!({
        "command": "run",
        "scene": job.scene_file,
        "out": dir.display().to_string(),
        "grid_runs": grid.runs.len(),
        "shard": job.shard.map(|s| s.to_string()),
        "parameters": grid::axis_paths(grid),
        "runs": status.iter().map(|(i, s)| json!({
            "run": i,
            "folder": grid.runs[*i].folder,
            "finished": s.finished,
            "converged": s.converged,
            "steps": s.steps,
        })).collect::<Vec<_>>(),
        "finished": finished,
        "converged": converged,
        "wall_seconds": seconds,
        "sweep_seconds": sweep_seconds,
        "overhead_seconds": runs_overhead + job.expand_seconds + index_seconds,
        "units": {
            "wall_seconds": "seconds",
            "steps": "λ_m grid steps written",
            "sweep_seconds": "seconds in the runs' sweeps, summed over runs",
            "overhead_seconds": "seconds expanding the grid, indexing (grid.json, runs.csv) and in the runs' own machinery (outputs, state), summed",
        },
    });
    Ok(Output::new(t, json))
}
