//! `elastocap run SCENE.json`: one run of the spring-mesh model (Methods, "Numerics"): build or
//! read the mesh, set up Eq. MicroscopicEnergy ([`elastocap_springs::Model`]), continue in the
//! activity λ_m ([`elastocap_springs::sweep::sweep`]) and write each step as it finishes.
//!
//! The scene format is [`scene::Scene`] (documented key by key in `docs/scenes.md`). Outputs in
//! the directory `--out` (default `out/<scene file stem>`):
//!
//! - `series.csv`: a header ([`series::COLUMNS`]), then one row per λ_m step, appended and
//!   flushed when the step finishes;
//! - `series.json`: the scene as parsed, the mesh, the model's terms and every step so far,
//!   rewritten (atomically) after each step; `finished` is true once the sweep is done;
//! - `step_0000.vtu`, ... (unless `outputs.vtu` is false): the deformed mesh of each step with
//!   point data `boundary`, `displacement` and cell data `energy`, `volume_ratio` (besides the
//!   mesh's own `surface`, `radius_ratio`);
//! - `series.png`, `series.svg` (unless `outputs.png` is false): λ against |γ̃_R|.
//!
//! A step that did not converge is kept and marked (`converged` false), never dropped. The run
//! replaces what an earlier run left in the directory (`series.*`, `step_*.vtu`).

pub mod plot;
pub mod scene;
pub mod series;

use std::fmt::Write as _;
use std::fs::File;
use std::io::{IsTerminal as _, Write as _};
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::Context as _;
use clap::Args;
use elastocap_mesh::TetMesh;
use elastocap_springs::Model;
use elastocap_springs::sweep::{StepRecord, sweep};
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::{Value, json};

use crate::Output;
use crate::cli::{Global, Run};
use crate::error::{Flag, flags};
use crate::output::{json_num, num};
use scene::{MeshSource, Scene};
use series::Mapping;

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
}

/// The output directory's files, open for the run.
struct OutDir {
    dir: PathBuf,
    csv: File,
}

impl OutDir {
    /// Creates the directory, removes what an earlier run left there, and starts `series.csv`.
    fn prepare(dir: &Path) -> anyhow::Result<OutDir> {
        let ctx = || format!("output directory {}", dir.display());
        std::fs::create_dir_all(dir).with_context(ctx)?;
        for entry in std::fs::read_dir(dir).with_context(ctx)? {
            let entry = entry.with_context(ctx)?;
            let name = entry.file_name();
            let name = name.to_string_lossy();
            let ours = matches!(
                name.as_ref(),
                "series.json" | "series.json.tmp" | "series.png" | "series.svg"
            ) || is_step_file(&name);
            if ours {
                std::fs::remove_file(entry.path())
                    .with_context(|| format!("removing {}", entry.path().display()))?;
            }
        }
        let path = dir.join("series.csv");
        let mut csv = File::create(&path).with_context(|| format!("writing {}", path.display()))?;
        csv.write_all(series::csv_header().as_bytes())
            .with_context(|| format!("writing {}", path.display()))?;
        Ok(OutDir {
            dir: dir.to_path_buf(),
            csv,
        })
    }

    fn append_csv(&mut self, line: &str) -> anyhow::Result<()> {
        self.csv
            .write_all(line.as_bytes())
            .and_then(|()| self.csv.flush())
            .with_context(|| format!("writing {}", self.dir.join("series.csv").display()))
    }

    /// Writes `series.json` through a temporary file, so a reader never sees half of it.
    fn write_json(&self, v: &Value) -> anyhow::Result<()> {
        let path = self.dir.join("series.json");
        let tmp = self.dir.join("series.json.tmp");
        let text = serde_json::to_string_pretty(v)? + "\n";
        std::fs::write(&tmp, text).with_context(|| format!("writing {}", tmp.display()))?;
        std::fs::rename(&tmp, &path).with_context(|| format!("writing {}", path.display()))
    }
}

/// `step_<digits>.vtu`.
fn is_step_file(name: &str) -> bool {
    name.strip_prefix("step_")
        .and_then(|s| s.strip_suffix(".vtu"))
        .is_some_and(|d| !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit()))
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
            let mesh = scene::read_mesh(path)?;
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

/// The progress bar: visible only on a terminal and without `--no-progress`.
fn progress(len: usize, show: bool) -> ProgressBar {
    if !show {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(len as u64);
    if let Ok(style) =
        ProgressStyle::with_template("  λ_m {msg:<26} [{bar:30}] {pos}/{len} {elapsed}/{eta}")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

/// What the sweep's callback keeps between steps.
struct Writer<'a> {
    out: OutDir,
    head: Value,
    steps: Vec<Value>,
    map: Mapping,
    /// The VTU snapshots (none when `outputs.vtu` is false).
    vtu: Option<Snapshots>,
    bar: &'a ProgressBar,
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

    fn step(&mut self, rec: &StepRecord, x: &[f64]) -> anyhow::Result<()> {
        let cells = series::cells(rec, &self.map);
        self.out.append_csv(&series::csv_line(&cells))?;
        let vtu = match &mut self.vtu {
            Some(snap) => snap.write(&self.out.dir, rec, x)?,
            None => None,
        };
        self.steps
            .push(series::json_step(rec, &cells, vtu.as_deref()));
        self.out.write_json(&self.json(false))?;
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
struct Snapshots {
    shadow: Model,
    rest_volumes: Vec<f64>,
    mesh: TetMesh,
    /// The files written, in order.
    written: Vec<String>,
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
            written: Vec::new(),
            skipped: Vec::new(),
        })
    }

    /// Writes `dir/step_NNNN.vtu`; `None` (and a note) when the deformed mesh has inverted
    /// cells, which the VTU writer's topology check rejects.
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
        for (i, p) in self.mesh.vertices.iter_mut().enumerate() {
            *p = [x[3 * i], x[3 * i + 1], x[3 * i + 2]];
            let d: f64 = (0..3).map(|k| (p[k] - rest[3 * i + k]).powi(2)).sum();
            displacement.push(d.sqrt());
        }
        let name = format!("step_{:04}.vtu", rec.index);
        let path = dir.join(&name);
        match self.mesh.write_vtu_with(
            &path,
            &[("displacement", &displacement)],
            &[("energy", &energy), ("volume_ratio", &volume_ratio)],
        ) {
            Ok(()) => {
                self.written.push(name.clone());
                Ok(Some(name))
            }
            Err(elastocap_mesh::Error::InvalidMesh { what }) => {
                self.skipped.push(format!(
                    "{name} not written: deformed mesh invalid ({what})"
                ));
                Ok(None)
            }
            Err(e) => Err(anyhow::Error::new(e).context(format!("writing {}", path.display()))),
        }
    }
}

impl Run for RunArgs {
    fn run(&self, _global: &Global) -> anyhow::Result<Output> {
        let t0 = Instant::now();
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
        let out = OutDir::prepare(&out_dir)?;

        let built = build_mesh(&source).with_context(ctx)?;
        let opts = scene.sweep_options();
        let material = scene.material.into();
        let m = &scene.material;
        let table: [Flag; 5] = [
            ("k_m", "material.k_m", &m.k_m),
            ("alpha_m", "material.alpha_m", &m.alpha_m),
            ("kappa_m", "material.kappa_m", &m.kappa_m),
            ("b_m", "material.b_m", &m.b_m),
            ("lambda_m", "activity.lambda_m.from", &opts.from),
        ];
        let mut model = Model::new(&built.mesh, material, scene.conventions.into(), opts.from)
            .map_err(|e| flags(e, &table))
            .context("setting up the model")?;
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
            "scene_file": scene_path,
            "scene": serde_json::to_value(&scene)?,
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
        let bar = progress(grid.len(), show);
        let mut x = model.rest_positions().to_vec();
        let vtu = if scene.outputs.vtu {
            Some(Snapshots::new(&model, &built.mesh)?)
        } else {
            None
        };
        let mut w = Writer {
            out,
            head,
            steps: Vec::with_capacity(grid.len()),
            map,
            vtu,
            bar: &bar,
        };
        w.out.write_json(&w.json(false))?;

        // The callback can only return the springs crate's error: keep ours aside and stop the
        // sweep with a placeholder.
        let mut failed: Option<anyhow::Error> = None;
        let result = sweep(&mut model, &mut x, &opts, |rec, x| {
            w.step(rec, x).map_err(|e| {
                failed = Some(e);
                elastocap_springs::Error::InvalidInput {
                    what: "writing the outputs failed".into(),
                }
            })
        });
        bar.finish_and_clear();
        let records = match (result, failed) {
            (_, Some(e)) => return Err(e),
            (Err(e), None) => {
                return Err(flags(e, &table).context("the continuation in λ_m"));
            }
            (Ok(r), None) => r,
        };
        w.out.write_json(&w.json(true))?;

        let mut files = vec!["series.csv".to_string(), "series.json".to_string()];
        let (written, notes) = w.vtu.map(|s| (s.written, s.skipped)).unwrap_or_default();
        files.extend(written);
        if scene.outputs.png {
            let points: Vec<plot::Point> = records
                .iter()
                .map(|r| plot::Point {
                    gamma_abs: -map.gamma_r_paper(r.lambda_m),
                    lambda: r.fitted_lambda(),
                    shape: r
                        .fit
                        .as_ref()
                        .map_or(series::FIT_FAILED, |f| f.shape.as_str()),
                    axes: r.fit.as_ref().ok().map(|f| f.semi_axes),
                    ok: r.ok(),
                })
                .collect();
            let title = format!("λ against |γ̃_R|: {stem}, α_m = {}", num(m.alpha_m));
            plot::write(&out_dir.join("series"), &title, map.mu, &points)
                .context("writing series.svg and series.png")?;
            files.extend(["series.png".to_string(), "series.svg".to_string()]);
        }
        let seconds = t0.elapsed().as_secs_f64();
        let summary = Summary::new(&records);
        let _ = writeln!(
            std::io::stderr(),
            "elastocap run: {} steps, {} converged, {:.1} s; outputs in {}",
            records.len(),
            summary.converged,
            seconds,
            out_dir.display()
        );
        Ok(summary.output(&SummaryContext {
            scene: &scene_path,
            out_dir: &out_dir,
            mesh: &built.mesh,
            boundary_vertices: model.topology().boundary_vertices.len(),
            map: &map,
            seconds,
            files: &files,
            notes: &notes,
        }))
    }
}

/// The file names for people: the step VTU files as one item, `N step_*.vtu`.
fn short_list(files: &[String]) -> String {
    let steps = files.iter().filter(|f| is_step_file(f)).count();
    let mut out: Vec<String> = Vec::new();
    for f in files {
        if !is_step_file(f) {
            out.push(f.clone());
        } else if out.last().is_none_or(|l| !l.ends_with("step_*.vtu")) {
            out.push(format!("{steps} step_*.vtu"));
        }
    }
    out.join(", ")
}

/// Counts over the steps.
struct Summary<'a> {
    records: &'a [StepRecord],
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
}

impl<'a> Summary<'a> {
    fn new(records: &'a [StepRecord]) -> Self {
        Summary {
            records,
            converged: records.iter().filter(|r| r.report.converged).count(),
            inverted: records.iter().filter(|r| r.inverted_cells > 0).count(),
            snaps: records
                .iter()
                .filter(|r| r.snap_through)
                .map(|r| r.lambda_m)
                .collect(),
        }
    }

    fn output(&self, c: &SummaryContext) -> Output {
        let last = self.records.last();
        let shape = |r: &StepRecord| {
            r.fit
                .as_ref()
                .map_or(series::FIT_FAILED, |f| f.shape.as_str())
        };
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
            self.records.len(),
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
                shape(r),
                r.fitted_lambda()
                    .map_or(String::new(), |l| format!(" λ = {:.4}", l)),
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
            "steps": self.records.len(),
            "converged": self.converged,
            "all_converged": self.converged == self.records.len(),
            "inverted_steps": self.inverted,
            "snap_through": self.snaps,
            "final": last.map(|r| json!({
                "lambda_m": json_num(r.lambda_m),
                "shape": shape(r),
                "lambda": r.fitted_lambda().map(json_num),
                "gamma_r_paper": json_num(c.map.gamma_r_paper(r.lambda_m)),
            })),
            "vertices": c.mesh.vertices.len(),
            "tets": c.mesh.tets.len(),
            "radius": json_num(c.map.radius),
            "edge_nominal": json_num(c.map.edge),
            "mu": json_num(c.map.mu),
            "wall_seconds": json_num(c.seconds),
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
            },
        });
        Output::new(t, json)
    }
}
