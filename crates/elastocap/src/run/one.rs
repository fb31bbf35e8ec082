//! One run of a scene in one folder: the engine behind `elastocap run` for a single scene and
//! for every run of a grid. Writes each finished step at once (through [`super::atomic`]),
//! keeps what `--resume` needs in `state/` ([`super::state`]), and resumes from it.
//!
//! Size: the step writer, the resume checks and the final outputs share one run's open state
//! (files written so far, the state record, the timing of the machinery); split, they would pass
//! it all around.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::Context as _;
use elastocap_mesh::TetMesh;
use elastocap_springs::Model;
use elastocap_springs::sweep::{StepRecord, SweepStart, sweep_from};
use indicatif::ProgressBar;
use serde_json::{Value, json};

use super::scene::{MeshSource, Scene};
use super::series::{self, Mapping};
use super::state::{self, RunState};
use super::{atomic, movie, plot};
use crate::Output;
use crate::error::{Flag, SceneError, flags};
use crate::output::{json_num, num};

/// What one run needs besides the scene.
pub struct RunSpec<'a> {
    /// The scene (checked).
    pub scene: &'a Scene,
    /// Where the mesh comes from ([`Scene::check`]).
    pub source: &'a MeshSource,
    /// The scene file, for the outputs.
    pub scene_file: &'a str,
    /// A short name for the plot's title (the scene file's stem, or the run folder).
    pub label: &'a str,
    /// The run's folder.
    pub dir: &'a Path,
    /// Continue from `dir/state` if there is one.
    pub resume: bool,
    /// The progress bar of the steps (hidden when not wanted).
    pub bar: ProgressBar,
}

/// What a run ended with.
pub struct RunOutcome {
    /// The summary, as text and JSON.
    pub output: Output,
    /// Grid steps written.
    pub steps: usize,
    /// Every written step converged.
    pub all_converged: bool,
    /// The grid step the run resumed at (`None`: started afresh).
    pub resumed_at: Option<usize>,
    /// Seconds in the sweep itself (relaxations, fits), without writing the outputs.
    pub sweep_seconds: f64,
    /// Seconds of the machinery: writing every output and the state, the resume checks and
    /// read-back, the plot and the movie.
    pub overhead_seconds: f64,
}

/// `step_<digits>.vtu`.
pub fn is_step_file(name: &str) -> bool {
    numbered(name, "step_", ".vtu").is_some()
}

/// The number in `<prefix><digits><suffix>`.
pub fn numbered(name: &str, prefix: &str, suffix: &str) -> Option<usize> {
    name.strip_prefix(prefix)
        .and_then(|s| s.strip_suffix(suffix))
        .filter(|d| !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit()))
        .and_then(|d| d.parse().ok())
}

/// The files a run writes in its folder, besides `state/`: these (and only these) are removed
/// by a fresh run, and those of steps not yet committed by a resume.
fn ours(name: &str) -> Option<Option<usize>> {
    if matches!(
        name,
        "series.csv"
            | "series.json"
            | "series.json.tmp"
            | "series.png"
            | "series.svg"
            | "series.pvd"
            | "movie.gif"
    ) || atomic::is_tmp(name)
    {
        return Some(None);
    }
    numbered(name, "step_", ".vtu")
        .or_else(|| numbered(name, "frame_", ".png"))
        .map(Some)
}

/// Removes what an earlier run left in `dir` (all of `state/`, every file of [`ours`]) or, with
/// `keep = Some(k)`, only the step files of grid steps ≥ k, temporary files and state files
/// other than `keep_x`.
fn clean(dir: &Path, keep: Option<usize>, keep_x: Option<&str>) -> anyhow::Result<()> {
    let ctx = || format!("output directory {}", dir.display());
    for entry in std::fs::read_dir(dir).with_context(ctx)? {
        let entry = entry.with_context(ctx)?;
        let name = entry.file_name();
        let name = name.to_string_lossy();
        let remove = match (ours(&name), keep) {
            (None, _) => false,
            (Some(_), None) => true,
            (Some(None), Some(_)) => atomic::is_tmp(&name) || name == "series.json.tmp",
            (Some(Some(i)), Some(k)) => i >= k,
        };
        if remove {
            std::fs::remove_file(entry.path())
                .with_context(|| format!("removing {}", entry.path().display()))?;
        }
    }
    let sdir = state::dir(dir);
    if sdir.is_dir() {
        for entry in std::fs::read_dir(&sdir).with_context(ctx)? {
            let entry = entry.with_context(ctx)?;
            let name = entry.file_name();
            let name = name.to_string_lossy();
            let stale = keep.is_none()
                || atomic::is_tmp(&name)
                || (name.starts_with("x_") && Some(name.as_ref()) != keep_x);
            if stale {
                std::fs::remove_file(entry.path())
                    .with_context(|| format!("removing {}", entry.path().display()))?;
            }
        }
    }
    std::fs::create_dir_all(&sdir).with_context(ctx)
}

/// The mesh and what the run needs to know about where it came from.
struct Built {
    mesh: TetMesh,
    /// R: the ball's radius, or the mean distance of the boundary vertices from their centroid.
    radius: f64,
    /// The ball's edge when the scene gave it (the default nominal edge).
    edge_given: Option<f64>,
    /// For `series.json`.
    info: Value,
}

fn build_mesh(source: &MeshSource) -> anyhow::Result<Built> {
    match source {
        MeshSource::Ball {
            radius,
            edge,
            edge_given,
            seed,
        } => {
            let table: [Flag; 2] = [
                ("radius", "mesh.ball.radius", radius),
                ("edge", "mesh.ball.edge", edge),
            ];
            let mesh = elastocap_mesh::ball(*radius, *edge, *seed).map_err(|e| flags(e, &table))?;
            Ok(Built {
                mesh,
                radius: *radius,
                edge_given: edge_given.then_some(*edge),
                info: json!({"source": "ball", "radius": radius, "edge": edge, "seed": seed}),
            })
        }
        MeshSource::File(path) => {
            let mesh = super::scene::read_mesh(path)?;
            let topo = mesh.topology()?;
            let b = &topo.boundary_vertices;
            let mut c = [0.0; 3];
            for &i in b {
                for (ck, pk) in c.iter_mut().zip(mesh.vertices[i]) {
                    *ck += pk / b.len() as f64;
                }
            }
            let radius = b
                .iter()
                .map(|&i| {
                    let p = mesh.vertices[i];
                    ((p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2) + (p[2] - c[2]).powi(2)).sqrt()
                })
                .sum::<f64>()
                / b.len().max(1) as f64;
            Ok(Built {
                mesh,
                radius,
                edge_given: None,
                info: json!({"source": "file", "file": path.display().to_string()}),
            })
        }
    }
}

/// The fingerprint of a mesh: its vertices' bits and its tetrahedra.
fn mesh_hash(mesh: &TetMesh) -> String {
    let mut bytes = Vec::with_capacity(24 * mesh.vertices.len() + 32 * mesh.tets.len());
    for p in &mesh.vertices {
        for v in p {
            bytes.extend(v.to_le_bytes());
        }
    }
    for t in &mesh.tets {
        for &i in t {
            bytes.extend((i as u64).to_le_bytes());
        }
    }
    atomic::fnv1a_hex(&bytes)
}

/// What the sweep's callback keeps between steps.
struct Writer<'a> {
    dir: PathBuf,
    /// `series.csv` so far (header and one line per finished step).
    csv: String,
    head: Value,
    steps: Vec<Value>,
    map: Mapping,
    /// The VTU snapshots (none when `outputs.vtu` is false).
    vtu: Option<Snapshots>,
    /// The movie (none unless `outputs.movie`).
    movie: Option<movie::Movie>,
    state: RunState,
    bar: &'a ProgressBar,
    /// Time spent writing steps.
    io: std::time::Duration,
}

impl Writer<'_> {
    fn json(&self, finished: bool) -> Value {
        let mut v = self.head.clone();
        v["steps"] = Value::Array(self.steps.clone());
        v["all_converged"] = Value::Bool(
            self.steps
                .iter()
                .all(|s| s["converged"] == Value::Bool(true)),
        );
        v["finished"] = Value::Bool(finished);
        v
    }

    fn write_json(&self, finished: bool) -> anyhow::Result<()> {
        let text = serde_json::to_string_pretty(&self.json(finished))? + "\n";
        atomic::write(&self.dir.join("series.json"), text.as_bytes())
    }

    fn write_state(&self) -> anyhow::Result<()> {
        let text = serde_json::to_string_pretty(&self.state)? + "\n";
        atomic::write(&state::file(&self.dir), text.as_bytes())
    }

    /// Writes one finished step: its VTU (and movie frame), its state, `series.csv`,
    /// `series.json`, then commits it in `state/run.json`.
    fn step(&mut self, rec: &StepRecord, x: &[f64]) -> anyhow::Result<()> {
        let t0 = Instant::now();
        let r = self.write_step(rec, x);
        self.io += t0.elapsed();
        r
    }

    fn write_step(&mut self, rec: &StepRecord, x: &[f64]) -> anyhow::Result<()> {
        let cells = series::cells(rec, &self.map);
        let vtu = match &mut self.vtu {
            Some(snap) => snap.write(&self.dir, rec, x)?,
            None => None,
        };
        if let Some(m) = &mut self.movie {
            m.step(
                &self.dir,
                rec.index,
                rec.lambda_m,
                rec.branch.as_str(),
                vtu.as_deref(),
            )?;
        }
        let name = state::x_name(rec.index);
        let bytes = state::x_bytes(x);
        atomic::write(&state::dir(&self.dir).join(&name), &bytes)?;
        self.csv.push_str(&series::csv_line(&cells));
        atomic::write(&self.dir.join("series.csv"), self.csv.as_bytes())?;
        self.steps
            .push(series::json_step(rec, &cells, vtu.as_deref()));
        self.write_json(false)?;
        let old = self.state.x.replace(name);
        self.state.x_hash = Some(atomic::fnv1a_hex(&bytes));
        self.state.next = rec.index + 1;
        self.state.sub_step = Some(rec.next_sub_step);
        self.state.series_hash = Some(state::series_hash(&self.csv));
        self.state.steps_hash = Some(state::steps_hash(&self.steps));
        self.write_state()?;
        if let Some(old) = old {
            let _ = std::fs::remove_file(state::dir(&self.dir).join(old));
        }
        self.bar.set_message(format!(
            "{} {}",
            num(rec.lambda_m),
            rec.fit
                .as_ref()
                .map_or(series::FIT_FAILED, |f| f.shape.as_str())
        ));
        self.bar.inc(1);
        Ok(())
    }
}

/// The VTU snapshots: a copy of the model for the per-cell energies (the sweep holds the model
/// itself), the rest volumes, the mesh whose vertices each step moves, and what was written.
pub struct Snapshots {
    shadow: Model,
    rest_volumes: Vec<f64>,
    mesh: TetMesh,
    /// Why a step's file is missing.
    skipped: Vec<String>,
}

impl Snapshots {
    fn new(model: &Model, mesh: &TetMesh) -> anyhow::Result<Self> {
        let shadow = model.clone();
        Ok(Snapshots {
            rest_volumes: shadow.cell_volumes(shadow.rest_positions())?,
            shadow,
            mesh: mesh.clone(),
            skipped: Vec::new(),
        })
    }

    /// Writes `dir/step_NNNN.vtu` (through a temporary file), inverted cells included; `None`
    /// (and a note) only when the positions are not finite or the rest mesh itself is invalid.
    fn write(&mut self, dir: &Path, rec: &StepRecord, x: &[f64]) -> anyhow::Result<Option<String>> {
        self.shadow.set_lambda_m(rec.lambda_m)?;
        let energy = self.shadow.cell_energies(x)?;
        let volume_ratio: Vec<f64> = self
            .shadow
            .cell_volumes(x)?
            .iter()
            .zip(&self.rest_volumes)
            .map(|(v, v0)| v / v0)
            .collect();
        let rest = self.shadow.rest_positions();
        let mut displacement = Vec::with_capacity(self.mesh.vertices.len());
        let mut positions = Vec::with_capacity(self.mesh.vertices.len());
        for i in 0..self.mesh.vertices.len() {
            let p = [x[3 * i], x[3 * i + 1], x[3 * i + 2]];
            let d: f64 = (0..3).map(|k| (p[k] - rest[3 * i + k]).powi(2)).sum();
            displacement.push(d.sqrt());
            positions.push(p);
        }
        let name = format!("step_{:04}.vtu", rec.index);
        let path = dir.join(&name);
        let tmp = atomic::tmp_path(&path);
        // The rest mesh's topology: a state with inverted cells is written too (volume_ratio
        // ≤ 0 marks them).
        match self.mesh.write_vtu_deformed(
            &tmp,
            &positions,
            &[("displacement", &displacement)],
            &[("energy", &energy), ("volume_ratio", &volume_ratio)],
        ) {
            Ok(()) => {
                atomic::rename(&tmp, &path)?;
                Ok(Some(name))
            }
            Err(
                e @ (elastocap_mesh::Error::InvalidMesh { .. }
                | elastocap_mesh::Error::InvalidParameter { .. }),
            ) => {
                self.skipped
                    .push(format!("{name} not written: deformed mesh invalid ({e})"));
                Ok(None)
            }
            Err(e) => Err(anyhow::Error::new(e).context(format!("writing {}", path.display()))),
        }
    }
}

/// A finished step as read back from `series.json` (for the plot and the summary, which
/// must also cover the steps of an earlier, interrupted run).
struct Row {
    lambda_m: f64,
    converged: bool,
    inverted: bool,
    snap: bool,
    shape: &'static str,
    lambda: Option<f64>,
    axes: Option<[f64; 3]>,
}

impl Row {
    fn from_json(v: &Value) -> Row {
        let f = |k: &str| v[k].as_f64();
        let shape = v["shape"].as_str().unwrap_or(series::FIT_FAILED);
        let axes = match (f("axis_1"), f("axis_2"), f("axis_3")) {
            (Some(a), Some(b), Some(c)) => Some([a, b, c]),
            _ => None,
        };
        Row {
            lambda_m: f("lambda_m").unwrap_or(f64::NAN),
            converged: v["converged"] == Value::Bool(true),
            inverted: v["inverted_cells"].as_u64().is_some_and(|n| n > 0),
            snap: v["snap_through"] == Value::Bool(true),
            shape: ["sphere", "prolate", "oblate", "triaxial"]
                .into_iter()
                .find(|s| *s == shape)
                .unwrap_or(series::FIT_FAILED),
            lambda: f("lambda"),
            axes,
        }
    }
    fn ok(&self) -> bool {
        self.converged && !self.inverted
    }
}

/// Runs (or resumes) one scene in `spec.dir`.
pub fn run_one(spec: &RunSpec) -> anyhow::Result<RunOutcome> {
    let t0 = Instant::now();
    let scene = spec.scene;
    let dir = spec.dir;
    let canonical = serde_json::to_value(scene)?;
    let mut overhead = std::time::Duration::ZERO;
    let t_check = Instant::now();
    let resumed = if spec.resume { state::load(dir)? } else { None };
    if let Some(st) = &resumed {
        state::check_same_scene(dir, &st.scene, &canonical)?;
    }
    atomic::ensure_writable_dir(dir)?;
    overhead += t_check.elapsed();

    let built = build_mesh(spec.source)?;
    let mut opts = scene.sweep_options();
    let m = &scene.material;
    let table: [Flag; 5] = [
        ("k_m", "material.k_m", &m.k_m),
        ("alpha_m", "material.alpha_m", &m.alpha_m),
        ("kappa_m", "material.kappa_m", &m.kappa_m),
        ("b_m", "material.b_m", &m.b_m),
        ("lambda_m", "activity.lambda_m.from", &opts.from),
    ];
    let mut model = Model::new(
        &built.mesh,
        scene.material.into(),
        scene.conventions.into(),
        opts.from,
    )
    .map_err(|e| flags(e, &table))
    .context("setting up the model")?;
    // The gauge of the uninterrupted sweep (it starts at the rest positions), also on resume.
    opts.newton.fixed = model.gauge_dofs(model.rest_positions())?;
    let topo = model.topology();
    let map = Mapping {
        k_m: m.k_m,
        edge: scene
            .continuum
            .edge
            .or(built.edge_given)
            .unwrap_or(model.edge_mean()),
        mu: scene.continuum.mu,
        radius: built.radius,
    };
    let grid = opts.grid();
    let mut mesh_info = built.info.clone();
    mesh_info["vertices"] = json!(built.mesh.vertices.len());
    mesh_info["tets"] = json!(built.mesh.tets.len());
    mesh_info["boundary_vertices"] = json!(topo.boundary_vertices.len());
    mesh_info["edge_mean"] = json_num(model.edge_mean());
    let head = json!({
        "command": "run",
        "version": env!("CARGO_PKG_VERSION"),
        "scene_file": spec.scene_file,
        "scene": canonical,
        "mesh": mesh_info,
        "terms": model.terms(),
        "resolved": {
            "radius": json_num(map.radius),
            "edge_nominal": json_num(map.edge),
            "mu": json_num(map.mu),
            "min_step": json_num(opts.min_step),
            "grid_points": grid.len(),
        },
        "columns": series::COLUMNS,
        "units": series::units(),
    });
    let hash = mesh_hash(&built.mesh);
    let dofs = 3 * built.mesh.vertices.len();
    let mut x = model.rest_positions().to_vec();

    // Resume: check the state against this scene's mesh and grid, read back the finished steps.
    let t_resume = Instant::now();
    let mut csv = series::csv_header();
    let mut steps: Vec<Value> = Vec::new();
    let start = match &resumed {
        Some(st) => {
            if st.mesh != hash {
                return Err(SceneError::field(
                    "mesh",
                    format!(
                        "the mesh differs from the one the run in {} began with (a changed mesh \
                         file?); --resume needs the same mesh",
                        dir.display()
                    ),
                )
                .into());
            }
            if st.dofs != dofs || st.grid_points != grid.len() {
                return Err(state::Refused(format!(
                    "cannot resume in {}: its state has {} unknowns and {} grid points, the \
                     scene {} and {}",
                    dir.display(),
                    st.dofs,
                    st.grid_points,
                    dofs,
                    grid.len()
                ))
                .into());
            }
            if let Some(saved) = state::load_x(dir, st)? {
                x = saved;
            }
            (csv, steps) = read_back(dir, st.next)?;
            if let Some(h) = &st.series_hash
                && &state::series_hash(&csv) != h
            {
                return Err(state::Refused(format!(
                    "cannot resume in {}: series.csv is corrupt: its first {} rows are not the \
                     ones the run wrote (checksum in state/run.json)",
                    dir.display(),
                    st.next
                ))
                .into());
            }
            if let Some(h) = &st.steps_hash
                && &state::steps_hash(&steps) != h
            {
                return Err(state::Refused(format!(
                    "cannot resume in {}: series.json is corrupt: its first {} steps are not \
                     the ones the run wrote (checksum in state/run.json)",
                    dir.display(),
                    st.next
                ))
                .into());
            }
            clean(dir, Some(st.next), st.x.as_deref())?;
            st.next
        }
        None => {
            clean(dir, None, None)?;
            0
        }
    };
    let resumed_at = resumed.as_ref().map(|st| st.next);
    let already_finished = resumed.as_ref().is_some_and(|st| st.finished);
    let stopped = opts.stop_after_snap
        && steps
            .last()
            .is_some_and(|s| s["snap_through"] == Value::Bool(true));

    let vtu = if scene.outputs.vtu {
        Some(Snapshots::new(&model, &built.mesh)?)
    } else {
        None
    };
    let movie = if scene.outputs.movie {
        Some(movie::Movie::new(&model, &built.mesh, &steps)?)
    } else {
        None
    };
    spec.bar.set_length(grid.len() as u64);
    spec.bar.set_position(start as u64);
    let mut w = Writer {
        dir: dir.to_path_buf(),
        csv,
        head,
        steps,
        map,
        vtu,
        movie,
        state: RunState {
            format: state::FORMAT.into(),
            version: state::VERSION,
            program: env!("CARGO_PKG_VERSION").into(),
            scene: serde_json::to_value(scene)?,
            mesh: hash,
            dofs,
            grid_points: grid.len(),
            next: start,
            x: resumed.as_ref().and_then(|s| s.x.clone()),
            x_hash: resumed.as_ref().and_then(|s| s.x_hash.clone()),
            sub_step: resumed.as_ref().and_then(|s| s.sub_step),
            series_hash: resumed.as_ref().and_then(|s| s.series_hash.clone()),
            steps_hash: resumed.as_ref().and_then(|s| s.steps_hash.clone()),
            finished: false,
        },
        bar: &spec.bar,
        io: std::time::Duration::ZERO,
    };
    let mut sweep_time = std::time::Duration::ZERO;
    if already_finished {
        // The rows as read back: a series.csv with bytes after its last row is written clean.
        if std::fs::read(dir.join("series.csv")).ok().as_deref() != Some(w.csv.as_bytes()) {
            atomic::write(&dir.join("series.csv"), w.csv.as_bytes())?;
        }
        overhead += t_resume.elapsed();
    } else {
        // A fresh run starts its files; a resumed one drops a step written but not committed.
        atomic::write(&dir.join("series.csv"), w.csv.as_bytes())?;
        w.write_json(false)?;
        w.write_state()?;
        overhead += t_resume.elapsed();
        if !stopped {
            let t_sweep = Instant::now();
            // The callback can only return the springs crate's error: keep ours aside and stop
            // the sweep with a placeholder.
            let mut failed: Option<anyhow::Error> = None;
            let from = SweepStart {
                index: start,
                sub_step: resumed
                    .as_ref()
                    .and_then(|s| s.sub_step)
                    .unwrap_or(opts.step),
            };
            let result = sweep_from(&mut model, &mut x, &opts, from, |rec, x| {
                w.step(rec, x).map_err(|e| {
                    failed = Some(e);
                    elastocap_springs::Error::InvalidInput {
                        what: "writing the outputs failed".into(),
                    }
                })
            });
            sweep_time = t_sweep.elapsed().saturating_sub(w.io);
            match (result, failed) {
                (_, Some(e)) => return Err(e),
                (Err(e), None) => {
                    return Err(flags(e, &table).context("the continuation in λ_m"));
                }
                (Ok(_), None) => {}
            }
        }
    }
    spec.bar.finish_and_clear();
    let t_final = Instant::now();

    let rows: Vec<Row> = w.steps.iter().map(Row::from_json).collect();
    let mut files = vec!["series.csv".to_string(), "series.json".to_string()];
    files.extend(
        w.steps
            .iter()
            .filter_map(|s| s["vtu"].as_str().map(str::to_owned)),
    );
    let mut notes: Vec<String> = w
        .vtu
        .as_ref()
        .map(|s| s.skipped.clone())
        .unwrap_or_default();
    if let Some(k) = resumed_at {
        notes.push(if already_finished {
            "resumed a finished run: nothing left to do".to_string()
        } else {
            format!("resumed at step {k} of {}", grid.len())
        });
    }
    if !already_finished {
        if scene.outputs.png {
            let points: Vec<plot::Point> = rows
                .iter()
                .map(|r| plot::Point {
                    gamma_abs: -map.gamma_r_paper(r.lambda_m),
                    lambda: r.lambda,
                    shape: r.shape,
                    axes: r.axes,
                    ok: r.ok(),
                })
                .collect();
            let title = format!("λ against |γ̃_R|: {}, α_m = {}", spec.label, num(m.alpha_m));
            let base = dir.join(".series.tmp");
            plot::write(&base, &title, map.mu, &points)
                .context("writing series.svg and series.png")?;
            for ext in ["svg", "png"] {
                atomic::rename(
                    &dir.join(format!(".series.tmp.{ext}")),
                    &dir.join(format!("series.{ext}")),
                )?;
            }
        }
        if let Some(movie) = &mut w.movie {
            movie.finish(dir).context("writing the movie")?;
        }
        w.write_json(true)?;
        w.state.finished = true;
        w.write_state()?;
    }
    if scene.outputs.png {
        files.extend(["series.png".to_string(), "series.svg".to_string()]);
    }
    if let Some(movie) = &w.movie {
        files.extend(movie.files());
    }
    overhead += t_final.elapsed() + w.io;
    let seconds = t0.elapsed().as_secs_f64();
    let summary = Summary::new(&rows);
    let output = summary.output(&SummaryContext {
        scene: spec.scene_file,
        out_dir: dir,
        mesh: &built.mesh,
        boundary_vertices: model.topology().boundary_vertices.len(),
        map: &map,
        seconds,
        files: &files,
        notes: &notes,
        sweep_seconds: sweep_time.as_secs_f64(),
        overhead_seconds: overhead.as_secs_f64(),
    });
    Ok(RunOutcome {
        output,
        steps: rows.len(),
        all_converged: summary.converged == rows.len(),
        resumed_at,
        sweep_seconds: sweep_time.as_secs_f64(),
        overhead_seconds: overhead.as_secs_f64(),
    })
}

/// The first `next` rows of `series.csv` (verbatim) and steps of `series.json` of an
/// interrupted run.
fn read_back(dir: &Path, next: usize) -> anyhow::Result<(String, Vec<Value>)> {
    let refuse = |why: String| -> anyhow::Error {
        state::Refused(format!("cannot resume in {}: {why}", dir.display())).into()
    };
    let csv_path = dir.join("series.csv");
    let text = std::fs::read_to_string(&csv_path)
        .map_err(|e| refuse(format!("{} unreadable: {e}", csv_path.display())))?;
    let header = series::csv_header();
    let Some(body) = text.strip_prefix(&header) else {
        return Err(refuse(format!(
            "{} does not start with this program's header",
            csv_path.display()
        )));
    };
    let lines: Vec<&str> = body.split_inclusive('\n').collect();
    if lines.len() < next || lines[..next].iter().any(|l| !l.ends_with('\n')) {
        return Err(refuse(format!(
            "{} has {} complete rows, the state says {next} steps are finished",
            csv_path.display(),
            lines.len()
        )));
    }
    let csv = header + &lines[..next].concat();
    let json_path = dir.join("series.json");
    let v: Value = std::fs::read_to_string(&json_path)
        .map_err(|e| format!("unreadable: {e}"))
        .and_then(|t| serde_json::from_str(&t).map_err(|e| format!("corrupt: {e}")))
        .map_err(|why| refuse(format!("{} {why}", json_path.display())))?;
    let steps = v["steps"].as_array().cloned().unwrap_or_default();
    if steps.len() < next {
        return Err(refuse(format!(
            "{} has {} steps, the state says {next} are finished",
            json_path.display(),
            steps.len()
        )));
    }
    Ok((csv, steps[..next].to_vec()))
}

/// The file names for people: the step VTU files as one item, `N step_*.vtu`, and the movie's
/// frames as `N frame_*.png`.
fn short_list(files: &[String]) -> String {
    let kind = |f: &str| {
        if is_step_file(f) {
            Some("step_*.vtu")
        } else if numbered(f, "frame_", ".png").is_some() {
            Some("frame_*.png")
        } else {
            None
        }
    };
    let mut out: Vec<String> = Vec::new();
    for f in files {
        match kind(f) {
            None => out.push(f.clone()),
            Some(k) => {
                if out.last().is_none_or(|l| !l.ends_with(k)) {
                    let n = files.iter().filter(|g| kind(g) == Some(k)).count();
                    out.push(format!("{n} {k}"));
                }
            }
        }
    }
    out.join(", ")
}

/// Counts over the steps.
struct Summary<'a> {
    rows: &'a [Row],
    converged: usize,
    inverted: usize,
    snaps: Vec<f64>,
}

/// What the printed summary says besides the steps.
struct SummaryContext<'a> {
    scene: &'a str,
    out_dir: &'a Path,
    mesh: &'a TetMesh,
    boundary_vertices: usize,
    map: &'a Mapping,
    seconds: f64,
    files: &'a [String],
    notes: &'a [String],
    sweep_seconds: f64,
    overhead_seconds: f64,
}

impl<'a> Summary<'a> {
    fn new(rows: &'a [Row]) -> Self {
        Summary {
            rows,
            converged: rows.iter().filter(|r| r.converged).count(),
            inverted: rows.iter().filter(|r| r.inverted).count(),
            snaps: rows.iter().filter(|r| r.snap).map(|r| r.lambda_m).collect(),
        }
    }

    fn output(&self, c: &SummaryContext) -> Output {
        let last = self.rows.last();
        let mut t = String::new();
        let _ = writeln!(t, "elastocap run {}", c.scene);
        let _ = writeln!(
            t,
            "  mesh          {} vertices ({} on the surface), {} tetrahedra, R = {}",
            c.mesh.vertices.len(),
            c.boundary_vertices,
            c.mesh.tets.len(),
            num(c.map.radius)
        );
        let _ = writeln!(
            t,
            "  steps         {} ({} converged, {} with inverted cells)",
            self.rows.len(),
            self.converged,
            self.inverted
        );
        let snaps = if self.snaps.is_empty() {
            "none".to_string()
        } else {
            self.snaps
                .iter()
                .map(|&l| format!("λ_m = {}", num(l)))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let _ = writeln!(t, "  snap-through  {snaps}");
        if let Some(r) = last {
            let _ = writeln!(
                t,
                "  at the end    λ_m = {}: {}{}, γ̃_R = {} (Eq. lambdamtogamma, a = {}, μ = {})",
                num(r.lambda_m),
                r.shape,
                r.lambda.map_or(String::new(), |l| format!(" λ = {:.4}", l)),
                num(c.map.gamma_r_paper(r.lambda_m)),
                num(c.map.edge),
                num(c.map.mu)
            );
        }
        let _ = writeln!(t, "  wall time     {:.1} s", c.seconds);
        let _ = writeln!(
            t,
            "  wrote         {}: {}",
            c.out_dir.display(),
            short_list(c.files)
        );
        for n in c.notes {
            let _ = writeln!(t, "  note          {n}");
        }
        let json = json!({
            "command": "run",
            "scene": c.scene,
            "out": c.out_dir.display().to_string(),
            "steps": self.rows.len(),
            "converged": self.converged,
            "all_converged": self.converged == self.rows.len(),
            "inverted_steps": self.inverted,
            "snap_through": self.snaps,
            "final": last.map(|r| json!({
                "lambda_m": json_num(r.lambda_m),
                "shape": r.shape,
                "lambda": r.lambda.map(json_num),
                "gamma_r_paper": json_num(c.map.gamma_r_paper(r.lambda_m)),
            })),
            "vertices": c.mesh.vertices.len(),
            "tets": c.mesh.tets.len(),
            "radius": json_num(c.map.radius),
            "edge_nominal": json_num(c.map.edge),
            "mu": json_num(c.map.mu),
            "wall_seconds": json_num(c.seconds),
            "sweep_seconds": json_num(c.sweep_seconds),
            "overhead_seconds": json_num(c.overhead_seconds),
            "files": c.files,
            "notes": c.notes,
            "units": {
                "snap_through": "λ_m of the steps with a snap-through",
                "lambda_m": "activity of the surface springs (1 passive)",
                "lambda": "fitted stretch λ (odd semi-axis over (abc)^(1/3))",
                "gamma_r_paper": "γ̃_R = −|γ|/(μR), |γ| by Eq. lambdamtogamma",
                "radius": "R, length unit of the mesh",
                "edge_nominal": "a of Eq. lambdamtogamma, length unit",
                "mu": "μ of the meshed ball, energy per volume",
                "wall_seconds": "seconds",
                "sweep_seconds": "seconds in the sweep (relaxations, fits), outputs not counted",
                "overhead_seconds": "seconds writing outputs and state, resume checks, plot, movie",
            },
        });
        Output::new(t, json)
    }
}
