//! `cargo xtask`: reproduce the paper's figures, run the regression suite, benchmark error
//! against run time, and check the workspace's own rules.
//!
//! The library part holds the frameworks scenes and benchmarks are written against (the scene
//! context, the plotting helpers, the bench rows); `main.rs` only calls [`run_cli`].
#![warn(missing_docs)]

pub mod bench;
pub mod browser;
pub mod cache;
pub mod claims;
pub mod ctx;
pub mod gallery;
pub mod outcome;
pub mod plot;
pub mod reproduce;
pub mod scenes;
pub mod tidy;

use anyhow::{Context, bail};
use clap::{Parser, Subcommand};
use std::path::{Path, PathBuf};
use std::process::Command;

#[derive(Parser)]
#[command(
    name = "cargo xtask",
    about = "elastocap's reproduction, regression and benchmark driver"
)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Regenerate figures of the paper (data JSON + SVG + PNG) and the gallery
    /// (<out>/index.html). All scenes when none is named; scenes whose inputs did not change
    /// since their last run are reused.
    Reproduce {
        /// Scene names (see `cargo xtask list`), or `all`.
        scenes: Vec<String>,
        /// Coarse settings that still exercise every code path.
        #[arg(long)]
        quick: bool,
        /// Output directory.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Do not draw progress bars.
        #[arg(long)]
        no_progress: bool,
        /// Recompute every selected scene, even when its cached outputs are current.
        #[arg(long)]
        force: bool,
        /// Scenes run at once (default: the cores available); 1 shows progress bars.
        #[arg(long)]
        jobs: Option<usize>,
    },
    /// Load a gallery (<dir>/index.html) in headless Chromium: every image must load with a
    /// non-zero size and no error event may occur; saves a screenshot.
    CheckGallery {
        /// The folder `reproduce` wrote.
        #[arg(default_value = "out")]
        dir: PathBuf,
        /// Where the screenshot goes (default <dir>/gallery-screenshot.png).
        #[arg(long)]
        screenshot: Option<PathBuf>,
    },
    /// List the scenes and the paper figure each reproduces.
    List,
    /// Run the cross-crate regression suite (tests/data/regression.json).
    Regress {
        /// Only checks whose id starts with one of these prefixes.
        filters: Vec<String>,
        /// Print a JSON array instead of a table.
        #[arg(long)]
        json: bool,
        /// Rewrite the expected values with the computed ones.
        #[arg(long)]
        bless: bool,
    },
    /// Error against run time for every method with an accuracy knob; writes docs/error-vs-runtime.md.
    Bench {
        /// Only these areas (special, dispersion, shape, mesh, springs, sweeps); the saved
        /// report keeps the other areas' rows.
        areas: Vec<String>,
        /// Fewer repetitions and smaller problems.
        #[arg(long)]
        quick: bool,
        /// Also run the Python comparisons (SciPy, gmsh) in a virtual environment under target/.
        #[arg(long)]
        python: bool,
        /// Where the markdown report goes.
        #[arg(long, default_value = "docs/error-vs-runtime.md")]
        report: PathBuf,
        /// Rewrite the report and plots from the rows saved beside it (`<report>.json`) without
        /// measuring anything.
        #[arg(long)]
        replot: bool,
    },
    /// Check the workspace's structural rules (dependency direction, no plotting in libraries).
    Tidy,
    /// Write docs/results.md, the table of the paper's claims (tests/data/claims.json).
    Claims,
    /// Run `.ci/run` (fmt, clippy, tests, docs, tidy, regress, reproduce --quick, the
    /// gallery in a browser) without installing anything.
    Ci,
}

/// Parses the command line and runs the subcommand.
pub fn run_cli() -> anyhow::Result<()> {
    let cli = Cli::parse();
    std::env::set_current_dir(workspace_root()).context("cannot enter the workspace root")?;
    match cli.cmd {
        Cmd::Reproduce {
            scenes,
            quick,
            out,
            no_progress,
            force,
            jobs,
        } => reproduce::run(
            &reproduce::Opts {
                names: scenes,
                quick,
                out,
                progress: !no_progress,
                force,
                jobs,
            },
            &workspace_root(),
        )
        .map(|_| ()),
        Cmd::CheckGallery { dir, screenshot } => {
            let shot = screenshot.unwrap_or_else(|| dir.join("gallery-screenshot.png"));
            let r = browser::check_gallery(&dir.join("index.html"), &shot)?;
            println!(
                "gallery ok: {} images loaded, no errors; screenshot {}",
                r.images,
                shot.display()
            );
            Ok(())
        }
        Cmd::List => {
            let all = scenes::all();
            let wn = all.iter().map(|s| s.name.len()).max().unwrap_or(5).max(5);
            let wf = all
                .iter()
                .map(|s| s.figure.chars().count())
                .max()
                .unwrap_or(6)
                .max(6);
            println!("{:<wn$} {:<wf$} about", "scene", "figure");
            for s in all {
                println!("{:<wn$} {:<wf$} {}", s.name, s.figure, s.about);
            }
            println!("\nnot reproduced (no data or computed shape):");
            for (panel, why) in scenes::SCHEMATIC {
                println!("  {panel:<24} {why}");
            }
            Ok(())
        }
        Cmd::Regress {
            filters,
            json,
            bless,
        } => regress(&filters, json, bless),
        Cmd::Bench {
            areas,
            quick,
            python,
            report,
            replot,
        } => {
            if replot {
                let (rows, meta) = bench::report::read(&report)?;
                bench::report::write(&rows, &report, &meta)?;
                println!("replotted {} rows into {}", rows.len(), report.display());
                Ok(())
            } else {
                bench_main(&areas, quick, python, &report)
            }
        }
        Cmd::Tidy => tidy::run(),
        Cmd::Claims => claims::run(),
        Cmd::Ci => ci(),
    }
}

fn workspace_root() -> PathBuf {
    // xtask lives one level below the workspace root.
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

fn regress(filters: &[String], json: bool, bless: bool) -> anyhow::Result<()> {
    use elastocap_tests::regression;
    if bless {
        let changed = regression::bless().map_err(anyhow::Error::msg)?;
        eprintln!(
            "!!! --bless REWROTE {} with computed values: {} changed",
            regression::data_path().display(),
            changed.len()
        );
        for (id, old, new) in &changed {
            eprintln!("!!!   {id}: {old:e} -> {new:e}");
        }
        eprintln!(
            "!!! Expected values must come from independent sources; review the diff before committing."
        );
        return Ok(());
    }
    let outcomes = regression::run(filters).map_err(anyhow::Error::msg)?;
    if json {
        println!("{}", serde_json::to_string_pretty(&outcomes)?);
    } else {
        println!(
            "{:<44} {:>22} {:>22} {:>9} {:>9}  {:<4}  source",
            "id", "value", "expected", "abs_tol", "rel_tol", "ok"
        );
        for o in &outcomes {
            println!(
                "{:<44} {:>22.15e} {:>22.15e} {:>9.1e} {:>9.1e}  {:<4}  {}{}",
                o.id,
                o.value,
                o.expected,
                o.abs_tol,
                o.rel_tol,
                if o.pass { "ok" } else { "FAIL" },
                o.source,
                o.error
                    .as_ref()
                    .map(|e| format!(" [{e}]"))
                    .unwrap_or_default()
            );
        }
    }
    let failed = outcomes.iter().filter(|o| !o.pass).count();
    eprintln!("{} passed, {} failed", outcomes.len() - failed, failed);
    if outcomes.is_empty() {
        bail!("no regression checks matched");
    }
    if failed > 0 {
        bail!("{failed} regression check(s) failed");
    }
    Ok(())
}

fn bench_main(areas: &[String], quick: bool, python: bool, report: &Path) -> anyhow::Result<()> {
    let opts = bench::BenchOpts { quick, python };
    let known = bench::areas();
    let mut rows = Vec::new();
    for a in areas {
        if !known.iter().any(|(n, _)| n == a) {
            let names: Vec<&str> = known.iter().map(|(n, _)| *n).collect();
            bail!("unknown bench area `{a}`; valid: {}", names.join(", "));
        }
    }
    for (name, run) in known {
        if !areas.is_empty() && !areas.iter().any(|a| a == name) {
            continue;
        }
        eprintln!("bench {name}");
        rows.extend(run(&opts).with_context(|| format!("bench area {name}"))?);
    }
    let mut meta = bench::report::Meta::now(quick);
    if !areas.is_empty() {
        // Re-measuring some areas: keep the other areas' rows (and when they were measured)
        // from the rows saved beside the report.
        if let Ok((old_rows, old_meta)) = bench::report::read(report) {
            let mut kept_areas = old_meta.areas.clone();
            for r in &old_rows {
                if !areas.contains(&r.area) {
                    kept_areas
                        .entry(r.area.clone())
                        .or_insert_with(|| old_meta.area(false));
                }
            }
            kept_areas.retain(|a, _| !areas.contains(a));
            let kept: Vec<_> = old_rows
                .into_iter()
                .filter(|r| !areas.contains(&r.area))
                .collect();
            let n_kept = kept.len();
            rows.extend(kept);
            meta.areas = kept_areas;
            eprintln!(
                "kept {n_kept} rows of other areas from {}",
                report.display()
            );
        }
        for a in areas {
            meta.areas.insert(a.clone(), meta.area(python));
        }
    }
    bench::report::write(&rows, report, &meta)?;
    println!("wrote {} rows to {}", rows.len(), report.display());
    Ok(())
}

fn ci() -> anyhow::Result<()> {
    // `.ci/run` is the one definition of CI; locally it installs nothing.
    let script = workspace_root().join(".ci/run");
    let status = Command::new("bash")
        .arg(&script)
        .env("ELASTOCAP_CI_LOCAL", "1")
        .status()
        .with_context(|| format!("cannot run {}", script.display()))?;
    if !status.success() {
        bail!("{} failed ({status})", script.display());
    }
    Ok(())
}
