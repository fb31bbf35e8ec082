//! Overhead of the sweep machinery of the `elastocap` program (atomic outputs, the resume
//! state, grids, shards, merge) against the bare library sweep a user would otherwise run,
//! side by side in one run, on the paper's mesh (661-vertex ball, seed 1; α_m = 0.4, k_m =
//! 0.013, κ_m = 2.5, B_m = 5·10⁴, k ∝ r₀²; λ_m from 1 in steps of 0.025 to 0.3, the paper's
//! whole sweep through the snap-through, --quick to 0.7; ‖g‖∞ ≤ 1e-8).
//!
//! The program is the release binary (built here with `cargo build --release -p elastocap`),
//! run as a child process with `--json`; it reports `sweep_seconds` (its sweep, outputs not
//! counted) and `overhead_seconds` (writing every output and the state, the resume checks and
//! read-back, the plot). Each row's error column is overhead / sweep time; its note has the
//! side-by-side wall times (process against the library's mesh + model + sweep, best of the
//! repetitions), which include process start and are noisier.

use super::{BenchOpts, Row};
use elastocap_mesh::{Solid, ball, edge_for_vertices};
use elastocap_springs::sweep::{SweepOptions, sweep};
use elastocap_springs::{Conventions, Material, Model, SpringConstant};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

fn row(method: &str, steps: usize, error: f64, seconds: f64, note: String) -> Row {
    Row::new(
        "sweeps",
        method,
        "steps",
        steps as f64,
        error,
        "machinery time / sweep time",
        seconds,
        note,
    )
}

fn scene(to: f64, alpha: &str, outputs: &str) -> String {
    format!(
        r#"{{
  "mesh": {{"ball": {{"radius": 1, "vertices": 661, "seed": 1}}}},
  "material": {{"k_m": 0.013, "alpha_m": {alpha}, "kappa_m": 2.5, "b_m": 5e4}},
  "activity": {{"lambda_m": {{"from": 1, "to": {to}, "step": 0.025}}}},
  "conventions": {{"spring_constant": "rest_length_squared"}},
  "solver": {{"gradient_tol": 1e-8}},
  "outputs": {outputs}
}}"#
    )
}

/// The library's own sweep on the same mesh and options, mesh and model construction
/// included: wall seconds.
fn library(to: f64) -> anyhow::Result<f64> {
    let t = Instant::now();
    let edge = edge_for_vertices(&Solid::Ball { radius: 1.0 }, 661)?;
    let mesh = ball(1.0, edge, 1)?;
    let conv = Conventions {
        spring_constant: SpringConstant::RestLengthSquared,
        ..Default::default()
    };
    let mut model = Model::new(&mesh, Material::paper(0.4), conv, 1.0)?;
    let mut x = model.rest_positions().to_vec();
    let opts = SweepOptions {
        from: 1.0,
        to,
        step: 0.025,
        min_step: 0.025 / 16.0,
        ..Default::default()
    };
    sweep(&mut model, &mut x, &opts, |_, _| Ok(()))?;
    Ok(t.elapsed().as_secs_f64())
}

/// The release binary, built if needed.
fn binary() -> anyhow::Result<PathBuf> {
    let root = super::python::root();
    let ok = Command::new(env!("CARGO"))
        .args(["build", "--release", "--quiet", "-p", "elastocap"])
        .current_dir(&root)
        .status()?
        .success();
    anyhow::ensure!(ok, "cargo build --release -p elastocap failed");
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    Ok(target.join("release/elastocap"))
}

/// A program run: its JSON and the process's wall seconds.
type Run = (Value, f64);

/// `elastocap --json ARGS`: its JSON and the process's wall seconds.
fn program(bin: &Path, args: &[&str]) -> anyhow::Result<Run> {
    let t = Instant::now();
    let out = Command::new(bin).arg("--json").args(args).output()?;
    let wall = t.elapsed().as_secs_f64();
    anyhow::ensure!(
        out.status.success(),
        "elastocap {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    Ok((serde_json::from_slice(&out.stdout)?, wall))
}

fn secs(v: &Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or(f64::NAN)
}

pub(super) fn run(opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    let to = if opts.quick { 0.7 } else { 0.3 };
    let steps = ((1.0 - to) / 0.025f64).round() as usize + 1;
    let reps = 2;
    let bin = binary()?;
    let dir = super::python::root().join("target/bench-sweeps");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir)?;
    let write = |name: &str, text: String| -> anyhow::Result<String> {
        let p = dir.join(name);
        std::fs::write(&p, text)?;
        Ok(p.display().to_string())
    };
    let lean = write(
        "lean.json",
        scene(to, "0.4", r#"{"vtu": false, "png": false}"#),
    )?;
    let full = write(
        "full.json",
        scene(to, "0.4", r#"{"vtu": true, "png": true}"#),
    )?;
    let grid = write(
        "grid.json",
        scene(to, "[0.3, 0.4]", r#"{"vtu": true, "png": true}"#),
    )?;
    let out = |n: &str| dir.join(n).display().to_string();

    // Side by side, interleaved: the library, then the program with and without the
    // optional outputs; best of `reps`.
    let mut lib = f64::INFINITY;
    let mut lean_best: Option<Run> = None;
    let mut full_best: Option<Run> = None;
    for _ in 0..reps {
        lib = lib.min(library(to)?);
        let l = program(
            &bin,
            &["run", &lean, "--out", &out("lean"), "--no-progress"],
        )?;
        if lean_best.as_ref().is_none_or(|b| l.1 < b.1) {
            lean_best = Some(l);
        }
        let f = program(
            &bin,
            &["run", &full, "--out", &out("full"), "--no-progress"],
        )?;
        if full_best.as_ref().is_none_or(|b| f.1 < b.1) {
            full_best = Some(f);
        }
    }
    let full_sweep = full_best
        .as_ref()
        .map_or(f64::NAN, |b| secs(&b.0, "sweep_seconds"));
    let mut rows = Vec::new();
    rows.push(Row {
        area: "sweeps".into(),
        method: "library sweep (elastocap_springs::sweep, no outputs): the baseline".into(),
        knob: "steps".into(),
        knob_value: steps as f64,
        error: f64::NAN,
        error_kind: "machinery time / sweep time".into(),
        seconds: lib,
        note: format!("mesh + model + sweep in-process, best of {reps}"),
    });
    for (name, best) in [
        (
            "elastocap run: series.csv, series.json, state (atomic)",
            lean_best,
        ),
        ("elastocap run: + VTU per step + series.png/svg", full_best),
    ] {
        let (v, wall) = best.ok_or_else(|| anyhow::anyhow!("no run"))?;
        let (sw, ov) = (secs(&v, "sweep_seconds"), secs(&v, "overhead_seconds"));
        rows.push(row(
            name,
            steps,
            ov / sw,
            wall,
            format!(
                "overhead {:.4} s over a {:.3} s sweep ({:.2} %); process wall {:.3} s against \
                 the library's {:.3} s ({:+.1} %, process start and noise included)",
                ov,
                sw,
                100.0 * ov / sw,
                wall,
                lib,
                100.0 * (wall / lib - 1.0)
            ),
        ));
    }
    // Resuming: the finished run again (its state read and checked, the steps read back).
    let (v, wall) = program(
        &bin,
        &[
            "run",
            &full,
            "--out",
            &out("full"),
            "--resume",
            "--no-progress",
        ],
    )?;
    let ov = secs(&v, "overhead_seconds");
    rows.push(row(
        "elastocap run --resume (a finished run: state, checks, read-back)",
        steps,
        ov / full_sweep,
        wall,
        format!(
            "resume checks and read-back {ov:.4} s; the process ({wall:.3} s) also rebuilds the \
             mesh and model, which any resumed run repeats once; relative to the full run's \
             {full_sweep:.3} s sweep"
        ),
    ));
    // A grid of two runs as two shards, then merged.
    let t = Instant::now();
    let (s0, _) = program(
        &bin,
        &[
            "run",
            &grid,
            "--out",
            &out("shard0"),
            "--shard",
            "0/2",
            "--no-progress",
        ],
    )?;
    let (s1, _) = program(
        &bin,
        &[
            "run",
            &grid,
            "--out",
            &out("shard1"),
            "--shard",
            "1/2",
            "--no-progress",
        ],
    )?;
    let (m, merge_wall) = program(
        &bin,
        &[
            "merge",
            "--out",
            &out("merged"),
            &out("shard0"),
            &out("shard1"),
        ],
    )?;
    let total = t.elapsed().as_secs_f64();
    let sweeps = secs(&s0, "sweep_seconds") + secs(&s1, "sweep_seconds");
    let machinery =
        secs(&s0, "overhead_seconds") + secs(&s1, "overhead_seconds") + secs(&m, "wall_seconds");
    rows.push(row(
        "elastocap run --shard 0/2, 1/2 + merge (grid α_m = 0.3, 0.4)",
        2 * steps,
        machinery / sweeps,
        total,
        format!(
            "expansion, indexing, the runs' outputs and the merge {machinery:.4} s over {sweeps:.3} \
             s of sweeps ({:.2} %); merge alone {:.4} s (process {merge_wall:.3} s)",
            100.0 * machinery / sweeps,
            secs(&m, "wall_seconds")
        ),
    ));
    Ok(rows)
}
