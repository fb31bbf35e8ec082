//! `cargo xtask reproduce`: runs the scenes (independent ones in parallel), reuses cached
//! outputs whose inputs did not change, keeps going when one fails, prints a summary and writes
//! the gallery (`<out>/index.html`).

pub use crate::outcome::{Outcome, SceneRun};
use crate::{cache, ctx, gallery, scenes};
use anyhow::bail;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// What to run and how.
#[derive(Debug, Clone)]
pub struct Opts {
    /// Scene names; empty or containing `all` means every scene.
    pub names: Vec<String>,
    /// Coarse settings.
    pub quick: bool,
    /// Output folder.
    pub out: PathBuf,
    /// Draw progress bars (only on a terminal, and only with one job).
    pub progress: bool,
    /// Recompute even when the cache says the outputs are current.
    pub force: bool,
    /// Scenes run at once (default: the cores available).
    pub jobs: Option<usize>,
}

/// Runs the selected scenes; errors when a name is unknown or any scene failed (after all ran
/// and the summary and gallery were written).
pub fn run(opts: &Opts, root: &Path) -> anyhow::Result<Vec<SceneRun>> {
    let all = scenes::all();
    let selected: Vec<&scenes::Scene> =
        if opts.names.is_empty() || opts.names.iter().any(|n| n == "all") {
            all.iter().collect()
        } else {
            let mut v = Vec::new();
            for n in &opts.names {
                match all.iter().find(|s| s.name == n) {
                    Some(s) => v.push(s),
                    None => {
                        let valid: Vec<&str> = all.iter().map(|s| s.name).collect();
                        bail!(
                            "unknown scene `{n}`; valid scenes: {} (or `all`)",
                            valid.join(", ")
                        );
                    }
                }
            }
            v
        };
    if selected.is_empty() {
        bail!("no scenes are registered yet");
    }
    run_selected(&selected, opts, root)
}

/// Runs the given scenes (see [`run`]).
pub fn run_selected(
    selected: &[&scenes::Scene],
    opts: &Opts,
    root: &Path,
) -> anyhow::Result<Vec<SceneRun>> {
    std::fs::create_dir_all(&opts.out)
        .map_err(|e| anyhow::anyhow!("cannot create {}: {e}", opts.out.display()))?;
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let jobs = opts.jobs.unwrap_or(cores).clamp(1, selected.len());
    if opts.jobs == Some(0) {
        bail!("--jobs must be at least 1");
    }
    // Longest first (by the last run's time; never-run scenes first), so that the parallel
    // schedule ends with the short ones.
    let mut order: Vec<usize> = (0..selected.len()).collect();
    let last_time = |s: &scenes::Scene| {
        std::fs::read_to_string(opts.out.join(format!("{}.json", s.name)))
            .ok()
            .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
            .and_then(|v| v["runtime_seconds"].as_f64())
            .unwrap_or(f64::INFINITY)
    };
    let times: Vec<f64> = selected.iter().map(|s| last_time(s)).collect();
    order.sort_by(|&a, &b| times[b].total_cmp(&times[a]).then(a.cmp(&b)));
    let progress =
        opts.progress && jobs == 1 && std::io::IsTerminal::is_terminal(&std::io::stderr());
    let t0 = Instant::now();
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<SceneRun>>> = Mutex::new(vec![None; selected.len()]);
    std::thread::scope(|sc| {
        for _ in 0..jobs {
            sc.spawn(|| {
                loop {
                    let k = next.fetch_add(1, Ordering::SeqCst);
                    let Some(&i) = order.get(k) else { break };
                    let r = run_one(selected[i], opts, root, progress);
                    if let Ok(mut v) = results.lock() {
                        v[i] = Some(r);
                    }
                }
            });
        }
    });
    let runs: Vec<SceneRun> = results
        .into_inner()
        .unwrap_or_default()
        .into_iter()
        .flatten()
        .collect();
    print_summary(&runs, t0.elapsed().as_secs_f64(), jobs);
    let page = gallery::write(&opts.out, root, &runs, opts.quick)?;
    println!("gallery: {}", page.display());
    let failed: Vec<&str> = runs
        .iter()
        .filter(|r| matches!(r.outcome, Outcome::Failed { .. }))
        .map(|r| r.name)
        .collect();
    if !failed.is_empty() {
        bail!("{} scene(s) failed: {}", failed.len(), failed.join(", "));
    }
    Ok(runs)
}

/// Runs (or reuses) one scene; never panics out (a panicking scene is a failed scene).
fn run_one(s: &scenes::Scene, opts: &Opts, root: &Path, progress: bool) -> SceneRun {
    let tag = if opts.quick { " [quick]" } else { "" };
    let key = cache::key(root, s.name, opts.quick, &scenes::inputs(s.name));
    let done = |outcome, files| SceneRun {
        name: s.name,
        figure: s.figure,
        about: s.about,
        outcome,
        files,
    };
    let key = match key {
        Ok(k) => k,
        Err(e) => {
            return done(
                Outcome::Failed {
                    error: format!("{e:#}"),
                },
                Vec::new(),
            );
        }
    };
    if !opts.force {
        if let Some(c) = cache::reusable(&opts.out, s.name, &key) {
            eprintln!(
                "scene {} ({}){tag}: reused (inputs unchanged since commit {})",
                s.name,
                s.figure,
                gallery::short(c.commit.as_deref())
            );
            return done(
                Outcome::Reused {
                    seconds: c.seconds,
                    commit: c.commit,
                },
                c.files,
            );
        }
    }
    eprintln!("scene {} ({}){tag}: running", s.name, s.figure);
    let mut ctx = ctx::Ctx::new(s.name, s.figure, opts.quick, &opts.out, progress);
    ctx.set_cache_key(key);
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        (s.run)(&mut ctx).and_then(|()| ctx.finish())
    }));
    let outcome = match result {
        Ok(Ok(seconds)) => {
            eprintln!("scene {}: done in {seconds:.1} s", s.name);
            Outcome::Computed { seconds }
        }
        Ok(Err(e)) => {
            eprintln!("scene {} failed: {e:#}", s.name);
            // A failed run must not be reused: drop a sidecar left from before.
            let _ = std::fs::remove_file(opts.out.join(format!("{}.json", s.name)));
            Outcome::Failed {
                error: format!("{e:#}"),
            }
        }
        Err(p) => {
            let msg = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            eprintln!("scene {} panicked: {msg}", s.name);
            let _ = std::fs::remove_file(opts.out.join(format!("{}.json", s.name)));
            Outcome::Failed {
                error: format!("panicked: {msg}"),
            }
        }
    };
    done(outcome, ctx.files().to_vec())
}

fn print_summary(runs: &[SceneRun], wall: f64, jobs: usize) {
    let wn = runs.iter().map(|s| s.name.len()).max().unwrap_or(5).max(5);
    let wf = runs
        .iter()
        .map(|s| s.figure.chars().count())
        .max()
        .unwrap_or(6)
        .max(6);
    println!("\n{:<wn$} {:<wf$} {:>16}  files", "scene", "figure", "time");
    let (mut computed, mut reused, mut failed) = (0, 0, 0);
    for r in runs {
        let time = match &r.outcome {
            Outcome::Computed { seconds } => {
                computed += 1;
                format!("{seconds:.3} s")
            }
            Outcome::Reused { seconds, .. } => {
                reused += 1;
                format!("reused ({seconds:.1} s)")
            }
            Outcome::Failed { .. } => {
                failed += 1;
                "FAILED".into()
            }
        };
        let files: Vec<String> = r.files.iter().map(|p| p.display().to_string()).collect();
        println!(
            "{:<wn$} {:<wf$} {time:>16}  {}",
            r.name,
            r.figure,
            files.join(" ")
        );
        if let Outcome::Failed { error } = &r.outcome {
            println!("{:<wn$} {:<wf$} {:>16}  {error}", "", "", "");
        }
    }
    println!(
        "{computed} computed, {reused} reused, {failed} failed; {wall:.1} s wall on {jobs} job(s)"
    );
}
