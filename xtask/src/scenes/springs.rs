//! Scenes of the microscopic ball-spring model (Fig. Nonlineartheory d–e; Methods, "Numerics"):
//! continuation sweeps in the activity λ_m of the meshed ball, the fitted stretch λ against the
//! active driving |γ̃_R| with the Mooney–Rivlin continuum minima overlaid, renderings of the
//! relaxed shapes, and the same sweeps under every convention the paper leaves open.
//!
//! Size: every springs figure and table of docs/springs.md in one scene (fig3d, fig3e, conventions
//! and their shared runs); to split by figure.
//!
//! fig3d and fig3e show the same three sweeps (α_m = 0, 0.3, 0.4); they are computed once per
//! process (per `--quick` flag) and shared, since `cargo xtask reproduce` runs scenes one after
//! the other in one process.

use super::Scene;
use crate::ctx::Ctx;
use crate::plot::{self, Axis, Chart, Draw, FAMILY, Legend, Series, pe, viridis};
use anyhow::anyhow;
use elastocap_mesh::{Solid, TetMesh, ball, edge_for_vertices};
use elastocap_shape::{
    MinimaOptions, MooneyRivlinEllipsoid, Shape, critical_point, minima_along_gamma,
};
use elastocap_springs::continuum::{gamma_r, model_surface_stress, paper_gamma};
use elastocap_springs::fit::{EllipsoidFit, ShapeClass};
use elastocap_springs::kappa_fit::{KappaFit, fit_kappa_r, kappa_r_from_fold};
use elastocap_springs::measure::{Moduli, measure_moduli};
use elastocap_springs::sweep::{StepRecord, SweepOptions, sweep};
use elastocap_springs::{
    BendingReference, Conventions, Material, Model, SpringConstant, SurfaceModel, SurfaceStiffness,
};
use indicatif::ProgressBar;
use plotters::coord::Shift;
use plotters::prelude::*;
use rayon::prelude::*;
use serde::Serialize;
use serde_json::json;
use std::sync::{Arc, Mutex};
use std::time::Instant;

pub(super) fn scenes() -> Vec<Scene> {
    vec![
        Scene {
            name: "fig3d",
            figure: "Fig. Nonlineartheory d",
            about: "relaxed ball-spring meshes: near-sphere, worm-like shape after the snap-through, pancake, and the shapes either side of the second snap",
            run: fig3d,
        },
        Scene {
            name: "fig3e",
            figure: "Fig. Nonlineartheory e",
            about: "fitted stretch λ of the ball-spring mesh against |γ̃_R| for α_m = 0, 0.3, 0.4 (both λ_m → γ mappings) with the Mooney–Rivlin minima",
            run: fig3e,
        },
        Scene {
            name: "conventions",
            figure: "Methods, Microscopic Model (conventions)",
            about: "onset, fold, final shape and mesh health of the α_m = 0 and 0.4 sweeps under every distinct convention combination",
            run: conventions,
        },
    ]
}

/// Mesh seed (the one of `elastocap-springs`' `probe_sweep` example).
const SEED: u64 = 1;
/// Ball radius R (the spatial unit).
const RADIUS: f64 = 1.0;
/// Vertex count of the paper's mesh: gmsh at mesh size 0.2 gives about 660 vertices.
const VERTICES: usize = 661;
/// Edge of the coarse ball of `--quick`.
const QUICK_EDGE: f64 = 0.45;
/// The mesh size a of Eq. lambdamtogamma.
const A_PAPER: f64 = 0.2;
/// The paper's measured shear modulus of the meshed ball (Methods, "Numerical Methods").
const MU_PAPER: f64 = 4.0;
/// κ̃_R of the paper's fit (Methods, "Numerical Methods").
const KAPPA_PAPER: f64 = 0.3;
/// The microscopic nonlinearities of Fig. Nonlineartheory e.
const ALPHAS: [f64; 3] = [0.0, 0.3, 0.4];
/// The α_m whose sweep the paper fits (orange squares).
const ALPHA_FIT: f64 = 0.4;
/// |shape − 1| above which a shape counts as deformed (the onset).
const ONSET_TOL: f64 = 0.02;
/// Small strain of the μ measurement.
const MU_STRAIN: f64 = 0.01;

// Colours and markers of the paper's Fig. Nonlineartheory e.
const GREEN: RGBColor = RGBColor(44, 160, 44);
const BLUE: RGBColor = RGBColor(31, 119, 180);
const ORANGE: RGBColor = RGBColor(255, 127, 14);
const GREY: RGBColor = RGBColor(120, 120, 120);
const DARK_RED: RGBColor = RGBColor(170, 0, 0);
const RED: RGBColor = RGBColor(214, 39, 40);
const PURPLE: RGBColor = RGBColor(148, 103, 189);

/// Marker, colour and size (pixels) of each α_m: sizes nest, so coinciding series stay visible.
fn alpha_style(alpha: f64) -> (Marker, RGBColor, i32) {
    if alpha < 0.15 {
        (Marker::Triangle, GREEN, 8)
    } else if alpha < 0.35 {
        (Marker::Circle, BLUE, 6)
    } else {
        (Marker::Square, ORANGE, 4)
    }
}

// ---------------------------------------------------------------------------------------------
// Sweeps

/// One continuation sweep with every relaxed state.
struct Run {
    alpha_m: f64,
    /// The model (at the last λ_m): topology, per-cell energies.
    model: Model,
    records: Vec<StepRecord>,
    /// Relaxed positions at each record.
    positions: Vec<Vec<f64>>,
    /// Cut short after consecutive non-converged steps.
    stopped_early: bool,
    seconds: f64,
}

/// Runs one sweep from the undeformed ball. With `stop_after = Some(n)` the sweep is cut short
/// after n consecutive non-converged grid points (the mesh has run away; the rest would only
/// repeat expensive failing relaxations); `Run::stopped_early` says so.
fn run_sweep(
    mesh: &TetMesh,
    material: Material,
    conventions: Conventions,
    opts: &SweepOptions,
    pb: &ProgressBar,
    stop_after: Option<usize>,
) -> anyhow::Result<Run> {
    let t0 = Instant::now();
    let mut model = Model::new(mesh, material, conventions, opts.from)?;
    let mut x = model.rest_positions().to_vec();
    let mut positions = Vec::new();
    let mut records = Vec::new();
    let mut failures = 0;
    let mut stopped_early = false;
    let result = sweep(&mut model, &mut x, opts, |r, xs| {
        positions.push(xs.to_vec());
        records.push(r.clone());
        pb.inc(1);
        failures = if r.report.converged { 0 } else { failures + 1 };
        if stop_after.is_some_and(|n| failures >= n) {
            stopped_early = true;
            return Err(elastocap_springs::Error::InvalidInput {
                what: format!("stopped after {failures} consecutive non-converged steps"),
            });
        }
        Ok(())
    });
    if let Err(e) = result
        && !stopped_early
    {
        return Err(e.into());
    }
    Ok(Run {
        alpha_m: material.alpha_m,
        model,
        records,
        positions,
        stopped_early,
        seconds: t0.elapsed().as_secs_f64(),
    })
}

/// The three sweeps of Fig. Nonlineartheory d–e.
struct Sweeps {
    edge: f64,
    vertices: usize,
    boundary_vertices: usize,
    edge_mean: f64,
    mesh_seconds: f64,
    opts: SweepOptions,
    conventions: Conventions,
    runs: Vec<Run>,
    moduli: Result<Moduli, String>,
    seconds: f64,
}

/// The computed sweeps, by quick flag (scenes run sequentially in one process).
static CACHE: Mutex<Vec<(bool, Arc<Sweeps>)>> = Mutex::new(Vec::new());

fn paper_opts(quick: bool) -> SweepOptions {
    let step = if quick { 0.1 } else { 0.025 };
    SweepOptions {
        from: 1.0,
        to: if quick { 0.5 } else { 0.3 },
        step,
        min_step: step / 16.0,
        ..Default::default()
    }
}

fn paper_conventions() -> Conventions {
    Conventions {
        spring_constant: SpringConstant::RestLengthSquared,
        ..Default::default()
    }
}

fn paper_mesh(quick: bool) -> anyhow::Result<(f64, TetMesh)> {
    let edge = if quick {
        QUICK_EDGE
    } else {
        edge_for_vertices(&Solid::Ball { radius: RADIUS }, VERTICES)?
    };
    Ok((edge, ball(RADIUS, edge, SEED)?))
}

fn paper_sweeps(ctx: &Ctx) -> anyhow::Result<Arc<Sweeps>> {
    let mut cache = CACHE
        .lock()
        .map_err(|_| anyhow!("the sweep cache is poisoned"))?;
    if let Some((_, s)) = cache.iter().find(|(q, _)| *q == ctx.quick) {
        return Ok(s.clone());
    }
    let t0 = Instant::now();
    let (edge, mesh) = paper_mesh(ctx.quick)?;
    let mesh_seconds = t0.elapsed().as_secs_f64();
    let topo = mesh.topology()?;
    let opts = paper_opts(ctx.quick);
    let conventions = paper_conventions();
    let moduli = measure_moduli(
        &mesh,
        Material::paper(ALPHA_FIT),
        conventions,
        MU_STRAIN,
        1e-8,
    )
    .map_err(|e| e.to_string());
    let pb = ctx.progress((ALPHAS.len() * opts.grid().len()) as u64, "λ_m sweeps");
    let runs = ALPHAS
        .par_iter()
        .map(|&a| run_sweep(&mesh, Material::paper(a), conventions, &opts, &pb, None))
        .collect::<anyhow::Result<Vec<Run>>>()?;
    pb.finish_and_clear();
    let edge_mean = runs[0].model.edge_mean();
    let s = Arc::new(Sweeps {
        edge,
        vertices: mesh.vertices.len(),
        boundary_vertices: topo.boundary_vertices.len(),
        edge_mean,
        mesh_seconds,
        opts,
        conventions,
        runs,
        moduli,
        seconds: t0.elapsed().as_secs_f64(),
    });
    cache.push((ctx.quick, s.clone()));
    Ok(s)
}

fn conventions_json(c: &Conventions) -> serde_json::Value {
    json!({
        "spring_constant": format!("{:?}", c.spring_constant),
        "surface_stiffness": format!("{:?}", c.surface_stiffness),
        "surface_model": format!("{:?}", c.surface_model),
        "bending_reference": format!("{:?}", c.bending_reference),
    })
}

fn opts_json(o: &SweepOptions) -> serde_json::Value {
    json!({
        "from": o.from, "to": o.to, "step": o.step, "min_step": o.min_step,
        "max_shape_jump": o.max_shape_jump, "jump_refinements": o.jump_refinements,
        "gradient_tol": o.newton.gradient_tol, "max_iterations": o.newton.max_iterations,
    })
}

/// The parameters fig3d and fig3e share.
fn record_sweep_params(ctx: &mut Ctx, s: &Sweeps) {
    ctx.seed(SEED);
    ctx.param("quick", ctx.quick);
    ctx.param("radius", RADIUS);
    ctx.param(
        "mesh",
        json!({
            "generator": "elastocap_mesh::ball(R, edge, SEED)",
            "edge": s.edge,
            "edge_rule": if ctx.quick {
                format!("quick: coarse ball, edge {QUICK_EDGE}")
            } else {
                format!("edge_for_vertices(ball, {VERTICES}): matches the vertex count of the paper's gmsh mesh at size 0.2 (about 660 vertices)")
            },
            "vertices": s.vertices,
            "boundary_vertices": s.boundary_vertices,
            "edge_mean": s.edge_mean,
            "mesh_seconds": s.mesh_seconds,
        }),
    );
    ctx.param(
        "material",
        json!({"k_m": 0.013, "kappa_m": 2.5, "b_m": 5e4, "alpha_m": ALPHAS}),
    );
    ctx.param("conventions", conventions_json(&s.conventions));
    ctx.param("sweep", opts_json(&s.opts));
    ctx.param(
        "sweep_seconds",
        s.runs
            .iter()
            .map(|r| json!({"alpha_m": r.alpha_m, "seconds": r.seconds}))
            .collect::<Vec<_>>(),
    );
    ctx.param("sweeps_wall_seconds", s.seconds);
    ctx.param(
        "shape_measure",
        "the fitted λ (Methods: two semi-axes within δλ/λ < 0.1, the third over (abc)^(1/3)) when uniaxial; for a triaxial fit (no λ) the largest-deviation semi-axis over (abc)^(1/3), drawn hollow grey, never as λ",
    );
}

// ---------------------------------------------------------------------------------------------
// Shapes and mappings

/// The semi-axis farthest from the others over the geometric mean: the odd axis when uniaxial.
fn largest_deviation(s: [f64; 3]) -> f64 {
    let r = (s[0] * s[1] * s[2]).cbrt();
    if s[2] - s[1] > s[1] - s[0] {
        s[2] / r
    } else {
        s[0] / r
    }
}

/// The fitted λ, or the largest-deviation axis ratio for triaxial shapes.
fn shape_measure(f: &EllipsoidFit) -> f64 {
    f.lambda.unwrap_or_else(|| largest_deviation(f.semi_axes))
}

/// Worm-like or pancake-like, by which axis deviates most.
fn likeness(s: [f64; 3]) -> &'static str {
    if s[2] - s[1] > s[1] - s[0] {
        "worm-like"
    } else {
        "pancake-like"
    }
}

/// |γ̃_R| by Eq. lambdamtogamma (a = 0.2) over μR with the paper's μ = 4.
fn gamma_paper(k_m: f64, lambda_m: f64) -> f64 {
    gamma_r(paper_gamma(k_m, A_PAPER, lambda_m), MU_PAPER, RADIUS)
}

/// |γ̃_R| of the network's surface stress over μR with the paper's μ = 4.
fn gamma_stress(rec: &StepRecord) -> f64 {
    gamma_r(rec.gamma_stress, MU_PAPER, RADIUS).abs()
}

#[derive(Serialize)]
struct StepRow {
    lambda_m: f64,
    gamma_r_paper: f64,
    gamma_r_stress: f64,
    gamma_stress: f64,
    axes: Option<[f64; 3]>,
    shape: String,
    lambda: Option<f64>,
    shape_measure: Option<f64>,
    fit_rms_residual: Option<f64>,
    converged: bool,
    stop: String,
    gradient_inf: f64,
    iterations: usize,
    substeps: usize,
    lowest_eigenvalue: Option<f64>,
    inverted_cells: usize,
    volume_change: f64,
    snap_through: bool,
    fold: Option<(f64, f64)>,
    energy: f64,
    seconds: f64,
}

fn step_rows(run: &Run) -> Vec<StepRow> {
    let k_m = run.model.material().k_m;
    run.records
        .iter()
        .map(|r| {
            let fit = r.fit.as_ref().ok();
            StepRow {
                lambda_m: r.lambda_m,
                gamma_r_paper: gamma_paper(k_m, r.lambda_m),
                gamma_r_stress: gamma_stress(r),
                gamma_stress: r.gamma_stress,
                axes: fit.map(|f| f.semi_axes),
                shape: match &r.fit {
                    Ok(f) => f.shape.as_str().to_string(),
                    Err(e) => format!("fit failed: {e}"),
                },
                lambda: r.fitted_lambda(),
                shape_measure: fit.map(shape_measure),
                fit_rms_residual: fit.map(|f| f.rms_residual),
                converged: r.report.converged,
                stop: r.report.stop.as_str().to_string(),
                gradient_inf: r.report.gradient_inf,
                iterations: r.iterations,
                substeps: r.substeps,
                lowest_eigenvalue: r.report.lowest_eigenvalue,
                inverted_cells: r.inverted_cells,
                volume_change: r.volume_change,
                snap_through: r.snap_through,
                fold: r.fold,
                energy: r.energies.total(),
                seconds: r.seconds,
            }
        })
        .collect()
}

// ---------------------------------------------------------------------------------------------
// Continuum theory

/// The local minima λ(γ̃_R) of the Mooney–Rivlin ellipsoid along |γ̃_R|.
struct Theory {
    kappa_r: f64,
    alpha: f64,
    abs_gamma: Vec<f64>,
    /// Per |γ̃_R|: (λ, shape, global).
    minima: Vec<Vec<(f64, Shape, bool)>>,
}

fn theory(kappa_r: f64, alpha: f64, gmax: f64, n: usize) -> anyhow::Result<Theory> {
    let body = MooneyRivlinEllipsoid {
        alpha,
        kappa_r,
        gamma_r: 0.0,
        lambda0: 1.0,
    }
    .ellipsoid();
    let abs_gamma: Vec<f64> = (0..=n).map(|k| gmax * k as f64 / n as f64).collect();
    let neg: Vec<f64> = abs_gamma.iter().map(|g| -g).collect();
    let reps = minima_along_gamma(&body, &neg, &MinimaOptions::default())?;
    let minima = reps
        .iter()
        .map(|r| {
            r.minima
                .iter()
                .enumerate()
                .map(|(i, m)| (m.lambda, m.shape, r.global == Some(i)))
                .collect()
        })
        .collect();
    Ok(Theory {
        kappa_r,
        alpha,
        abs_gamma,
        minima,
    })
}

impl Theory {
    /// Curves of each branch (shape, rank within the shape), solid where global, dashed where
    /// metastable.
    fn curves(&self, color: RGBColor, width: u32) -> Vec<Curve> {
        let mut out = Vec::new();
        for shape in [Shape::Pancake, Shape::Sphere, Shape::Worm] {
            for rank in 0..2 {
                for global in [true, false] {
                    let pts: Vec<(f64, f64)> = self
                        .abs_gamma
                        .iter()
                        .zip(&self.minima)
                        .map(|(&g, ms)| {
                            ms.iter()
                                .filter(|m| m.1 == shape)
                                .nth(rank)
                                .filter(|m| m.2 == global)
                                .map_or((g, f64::NAN), |m| (g, m.0))
                        })
                        .collect();
                    if pts.iter().any(|p| p.1.is_finite()) {
                        out.push(Curve {
                            pts,
                            color,
                            dashed: !global,
                            width,
                        });
                    }
                }
            }
        }
        out
    }

    fn json(&self) -> serde_json::Value {
        json!({
            "kappa_r": self.kappa_r,
            "alpha": self.alpha,
            "abs_gamma_r": self.abs_gamma,
            "minima": self.minima.iter().map(|ms| ms.iter().map(|m| json!({
                "lambda": m.0, "shape": format!("{:?}", m.1), "global": m.2,
            })).collect::<Vec<_>>()).collect::<Vec<_>>(),
        })
    }
}

// ---------------------------------------------------------------------------------------------
// A scatter panel with the paper's marker shapes (the shared Chart draws only circles)

#[derive(Clone, Copy, Debug, PartialEq)]
enum Marker {
    Triangle,
    Circle,
    Square,
    Cross,
    Ring,
}

struct Marks {
    pts: Vec<(f64, f64)>,
    marker: Marker,
    color: RGBColor,
    filled: bool,
    size: i32,
}

struct Curve {
    pts: Vec<(f64, f64)>,
    color: RGBColor,
    dashed: bool,
    width: u32,
}

struct Panel {
    title: String,
    xlabel: String,
    ylabel: String,
    x: (f64, f64),
    y: (f64, f64),
    curves: Vec<Curve>,
    marks: Vec<Marks>,
}

enum Key {
    Mark(Marker, RGBColor, bool, i32),
    Line(RGBColor, bool),
    Text,
}

fn tick(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

fn draw_marker<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: (i32, i32),
    m: Marker,
    c: RGBColor,
    filled: bool,
    s: i32,
) -> plot::Result<()> {
    let style = if filled {
        c.filled()
    } else {
        c.stroke_width(2)
    };
    let (x, y) = p;
    match m {
        Marker::Circle => area.draw(&Circle::new(p, s, style)),
        Marker::Square => area.draw(&Rectangle::new([(x - s, y - s), (x + s, y + s)], style)),
        Marker::Triangle => {
            let t = s + 1;
            let pts = vec![(x, y - t - 1), (x + t, y + s), (x - t, y + s)];
            if filled {
                area.draw(&Polygon::new(pts, style))
            } else {
                let mut q = pts.clone();
                q.push(pts[0]);
                area.draw(&PathElement::new(q, style))
            }
        }
        Marker::Cross => area.draw(&Cross::new(p, s + 1, c.stroke_width(2))),
        Marker::Ring => area.draw(&Circle::new(p, s + 4, c.stroke_width(1))),
    }
    .map_err(pe)
}

/// Splits a polyline at NaN and at points outside the y range.
fn segments(pts: &[(f64, f64)], y: (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut cur = Vec::new();
    for &(a, b) in pts {
        if a.is_finite() && b.is_finite() && b >= y.0 && b <= y.1 {
            cur.push((a, b));
        } else if !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

impl Draw for Panel {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> plot::Result<()> {
        plot::init_font();
        let mut chart = ChartBuilder::on(area)
            .caption(&self.title, (FAMILY, 19))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(self.x.0..self.x.1, self.y.0..self.y.1)
            .map_err(pe)?;
        let f = |v: &f64| tick(*v);
        chart
            .configure_mesh()
            .x_desc(self.xlabel.as_str())
            .y_desc(self.ylabel.as_str())
            .axis_desc_style((FAMILY, 17))
            .label_style((FAMILY, 13))
            .x_label_formatter(&f)
            .y_label_formatter(&f)
            .light_line_style(RGBColor(235, 235, 235))
            .bold_line_style(RGBColor(215, 215, 215))
            .draw()
            .map_err(pe)?;
        for c in &self.curves {
            for seg in segments(&c.pts, self.y) {
                if c.dashed {
                    chart
                        .draw_series(DashedLineSeries::new(
                            seg,
                            7,
                            5,
                            c.color.stroke_width(c.width),
                        ))
                        .map_err(pe)?;
                } else {
                    chart
                        .draw_series(LineSeries::new(seg, c.color.stroke_width(c.width)))
                        .map_err(pe)?;
                }
            }
        }
        let base = area.get_base_pixel();
        for m in &self.marks {
            for &(x, y) in &m.pts {
                let inside = x >= self.x.0 && x <= self.x.1 && y >= self.y.0 && y <= self.y.1;
                if !inside {
                    continue;
                }
                let (px, py) = chart.backend_coord(&(x, y));
                draw_marker(
                    area,
                    (px - base.0, py - base.1),
                    m.marker,
                    m.color,
                    m.filled,
                    m.size,
                )?;
            }
        }
        Ok(())
    }
}

/// A legend column with free text lines.
fn draw_key<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(Key, String)],
    top: i32,
) -> plot::Result<()> {
    let mut y = top;
    for (k, text) in entries {
        let tx = match k {
            Key::Text => 12,
            _ => 46,
        };
        match k {
            Key::Mark(m, c, filled, size) => draw_marker(area, (24, y), *m, *c, *filled, *size)?,
            Key::Line(c, dashed) => {
                if *dashed {
                    for k in 0..3 {
                        let x0 = 8 + 11 * k;
                        area.draw(&PathElement::new(
                            vec![(x0, y), (x0 + 7, y)],
                            c.stroke_width(2),
                        ))
                        .map_err(pe)?;
                    }
                } else {
                    area.draw(&PathElement::new(vec![(8, y), (38, y)], c.stroke_width(2)))
                        .map_err(pe)?;
                }
            }
            Key::Text => {}
        }
        area.draw(&Text::new(
            text.clone(),
            (tx, y - 8),
            (FAMILY, 14).into_font(),
        ))
        .map_err(pe)?;
        y += 21;
    }
    Ok(())
}

struct Fig3e {
    panels: Vec<Panel>,
    key: Vec<(Key, String)>,
    panel_width: u32,
}

impl Draw for Fig3e {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> plot::Result<()> {
        let mut rest = area.clone();
        for p in &self.panels {
            let (left, right) = rest.split_horizontally(self.panel_width);
            p.draw(&left)?;
            rest = right;
        }
        draw_key(&rest, &self.key, 40)
    }
}

// ---------------------------------------------------------------------------------------------
// fig3e

/// Points of one run split by what they are.
struct Classified {
    uniaxial: Vec<(f64, f64)>,
    triaxial: Vec<(f64, f64)>,
    not_converged: Vec<(f64, f64)>,
    inverted: Vec<(f64, f64)>,
}

fn classify_run(run: &Run, x_of: &dyn Fn(&StepRecord) -> f64) -> Classified {
    let mut c = Classified {
        uniaxial: Vec::new(),
        triaxial: Vec::new(),
        not_converged: Vec::new(),
        inverted: Vec::new(),
    };
    for r in &run.records {
        let Ok(f) = &r.fit else { continue };
        let p = (x_of(r), shape_measure(f));
        if f.lambda.is_some() {
            c.uniaxial.push(p);
        } else {
            c.triaxial.push(p);
        }
        if !r.report.converged {
            c.not_converged.push(p);
        }
        if r.inverted_cells > 0 {
            c.inverted.push(p);
        }
    }
    c
}

/// κ̃_R fitted to the α_m = 0.4 points (converged, no inverted cells, uniaxial) on one mapping.
struct Fits {
    points: Vec<(f64, f64)>,
    least_squares: Result<KappaFit, String>,
    from_fold: Result<KappaFit, String>,
    fold_gamma: Option<f64>,
}

fn fits(run: &Run, x_of: &dyn Fn(&StepRecord) -> f64, fold_gamma: Option<f64>) -> Fits {
    let points: Vec<(f64, f64)> = run
        .records
        .iter()
        .filter(|r| r.ok())
        .filter_map(|r| r.fitted_lambda().map(|l| (-x_of(r), l)))
        .collect();
    let least_squares = fit_kappa_r(&points).map_err(|e| e.to_string());
    let from_fold = match fold_gamma {
        Some(g) => kappa_r_from_fold(-g).map_err(|e| e.to_string()),
        None => Err("no snap-through in the sweep".into()),
    };
    Fits {
        points,
        least_squares,
        from_fold,
        fold_gamma,
    }
}

fn kappa_json(f: &Result<KappaFit, String>) -> serde_json::Value {
    match f {
        Ok(k) => json!({
            "kappa_r": k.kappa_r, "alpha_star": k.alpha_star, "gamma_star": k.gamma_star,
            "rms": k.rms, "n_points": k.n_points,
        }),
        Err(e) => json!({"error": e}),
    }
}

fn fits_json(f: &Fits) -> serde_json::Value {
    json!({
        "points_gamma_r_lambda": f.points,
        "least_squares": kappa_json(&f.least_squares),
        "from_fold": kappa_json(&f.from_fold),
        "fold_abs_gamma_r": f.fold_gamma,
    })
}

/// The λ_m midpoint of the first fold of a run.
fn first_fold(run: &Run) -> Option<f64> {
    run.records
        .iter()
        .find_map(|r| r.fold.map(|(a, b)| 0.5 * (a + b)))
}

fn fig3e(ctx: &mut Ctx) -> anyhow::Result<()> {
    let s = paper_sweeps(ctx)?;
    record_sweep_params(ctx, &s);
    ctx.param(
        "gamma_mappings",
        json!({
            "paper": "|γ̃_R| = paper_gamma(k_m, a = 0.2, λ_m)/(μR), Eq. lambdamtogamma as printed",
            "stress": "|γ̃_R| = |γ_stress|/(μR), the surface stress of the pre-stressed network (model_surface_stress), the correct mapping (docs/paper-corrections.md)",
            "mu": MU_PAPER,
            "mu_source": "the paper's independent measurement of μ for the meshed sphere (Methods, Numerical Methods)",
            "sign": "gamma_r_paper and gamma_r_stress in data are magnitudes |γ̃_R|; gamma_stress is the signed stress (negative: dilational)",
        }),
    );
    match &s.moduli {
        Ok(m) => ctx.data(
            "measured_moduli",
            json!({"mu_spheroid": m.mu_spheroid, "mu_shear": m.mu_shear, "bulk": m.bulk,
                   "strain": MU_STRAIN, "note": "measured on this mesh (elastocap_springs::measure), not used for the axes"}),
        ),
        Err(e) => ctx.data("measured_moduli", json!({"error": e})),
    }
    let series: Vec<serde_json::Value> = s
        .runs
        .iter()
        .map(|r| {
            let rows = step_rows(r);
            let nc: Vec<f64> = rows
                .iter()
                .filter(|x| !x.converged)
                .map(|x| x.lambda_m)
                .collect();
            json!({"alpha_m": r.alpha_m, "non_converged_lambda_m": nc, "steps": rows})
        })
        .collect();
    ctx.data("series", series);

    let k_m = 0.013;
    let x_paper = |r: &StepRecord| gamma_paper(k_m, r.lambda_m);
    let x_stress = gamma_stress;
    let fit_run = s
        .runs
        .iter()
        .find(|r| (r.alpha_m - ALPHA_FIT).abs() < 1e-12)
        .ok_or_else(|| anyhow!("no α_m = {ALPHA_FIT} sweep"))?;
    let fold_lm = first_fold(fit_run);
    let fold_stress = fold_lm
        .map(|lm| -> anyhow::Result<f64> {
            let mut m = fit_run.model.clone();
            m.set_lambda_m(lm)?;
            Ok(gamma_r(model_surface_stress(&m), MU_PAPER, RADIUS).abs())
        })
        .transpose()?;
    let fits_paper = fits(fit_run, &x_paper, fold_lm.map(|l| gamma_paper(k_m, l)));
    let fits_stress = fits(fit_run, &x_stress, fold_stress);
    let (_, alpha_star) = critical_point(KAPPA_PAPER)?;
    ctx.data(
        "kappa_fit",
        json!({
            "paper_value": {"kappa_r": KAPPA_PAPER, "alpha_star": alpha_star},
            "fit_alpha_m": ALPHA_FIT,
            "fold_lambda_m": fold_lm,
            "paper_mapping": fits_json(&fits_paper),
            "stress_mapping": fits_json(&fits_stress),
            "method": "least_squares: elastocap_springs::kappa_fit::fit_kappa_r on (−|γ̃_R|, fitted λ) of the converged uniaxial steps of the α_m = 0.4 sweep; from_fold: kappa_r_from_fold at the first snap-through (Eq. Location)",
        }),
    );

    let mut panels = Vec::new();
    let mut theories = Vec::new();
    let n_theory = if ctx.quick { 150 } else { 800 };
    for (which, x_of, f, title) in [
        (
            "paper",
            &x_paper as &dyn Fn(&StepRecord) -> f64,
            &fits_paper,
            "e  |γ̃_R| by Eq. lambdamtogamma (μ = 4)",
        ),
        (
            "stress",
            &x_stress as &dyn Fn(&StepRecord) -> f64,
            &fits_stress,
            "e′  |γ̃_R| from the surface stress (μ = 4)",
        ),
    ] {
        let classified: Vec<(f64, Classified)> = s
            .runs
            .iter()
            .map(|r| (r.alpha_m, classify_run(r, x_of)))
            .collect();
        let all: Vec<(f64, f64)> = classified
            .iter()
            .flat_map(|(_, c)| c.uniaxial.iter().chain(&c.triaxial).copied())
            .collect();
        let xmax = all.iter().map(|p| p.0).fold(KAPPA_PAPER, f64::max) * 1.04;
        let gstar = -critical_point(KAPPA_PAPER)?.0;
        let xmax = xmax.max(gstar * 1.15);
        let (ylo, yhi) = all
            .iter()
            .map(|p| p.1)
            .fold((1.0f64, 1.0f64), |(a, b), y| (a.min(y), b.max(y)));
        let y = ((ylo - 0.1).max(0.0), (yhi + 0.12).min(4.0));
        // The fitted theory first and wider, so the paper's (black) stays visible on top.
        let mut curves = Vec::new();
        let mut tjson = Vec::new();
        if let Ok(k) = &f.least_squares
            && let Some(a) = k.alpha_star
        {
            let t = theory(k.kappa_r, a, xmax, n_theory)?;
            curves.extend(t.curves(PURPLE, 4));
            tjson.push(json!({"which": "fitted κ̃_R (least squares)", "theory": t.json()}));
        }
        let t_paper = theory(KAPPA_PAPER, alpha_star, xmax, n_theory)?;
        curves.extend(t_paper.curves(BLACK, 2));
        tjson.push(json!({"which": "paper fit κ̃_R = 0.3", "theory": t_paper.json()}));
        theories.push(json!({"mapping": which, "curves": tjson}));
        let mut marks = Vec::new();
        for (alpha, c) in &classified {
            let (m, col, size) = alpha_style(*alpha);
            marks.push(Marks {
                pts: c.triaxial.clone(),
                marker: m,
                color: GREY,
                filled: false,
                size,
            });
            marks.push(Marks {
                pts: c.uniaxial.clone(),
                marker: m,
                color: col,
                filled: true,
                size,
            });
        }
        for (_, c) in &classified {
            marks.push(Marks {
                pts: c.not_converged.clone(),
                marker: Marker::Cross,
                color: DARK_RED,
                filled: false,
                size: 5,
            });
            marks.push(Marks {
                pts: c.inverted.clone(),
                marker: Marker::Ring,
                color: RED,
                filled: false,
                size: 6,
            });
        }
        panels.push(Panel {
            title: title.to_string(),
            xlabel: "|γ̃_R|".into(),
            ylabel: "fitted λ (hollow grey: triaxial, see key)".into(),
            x: (0.0, xmax),
            y,
            curves,
            marks,
        });
    }
    ctx.data("theory", theories);

    let mut key: Vec<(Key, String)> = Vec::new();
    for r in &s.runs {
        let (m, col, size) = alpha_style(r.alpha_m);
        key.push((
            Key::Mark(m, col, true, size.min(6)),
            format!("α_m = {}: uniaxial, fitted λ", r.alpha_m),
        ));
    }
    for r in &s.runs {
        let (m, _, size) = alpha_style(r.alpha_m);
        key.push((
            Key::Mark(m, GREY, false, size.min(6)),
            format!("α_m = {}: triaxial (no λ) *", r.alpha_m),
        ));
    }
    key.push((
        Key::Mark(Marker::Cross, DARK_RED, false, 5),
        "not converged".into(),
    ));
    key.push((
        Key::Mark(Marker::Ring, RED, false, 5),
        "inverted cells in the mesh".into(),
    ));
    key.push((
        Key::Line(BLACK, false),
        format!("theory κ̃_R = 0.3, α̃ = α̃* = {alpha_star:.3}: global min"),
    ));
    key.push((
        Key::Line(BLACK, true),
        "    the same: metastable minima".into(),
    ));
    key.push((
        Key::Line(PURPLE, false),
        "theory, κ̃_R fitted to α_m = 0.4: global".into(),
    ));
    key.push((Key::Line(PURPLE, true), "    the same: metastable".into()));
    key.push((Key::Text, String::new()));
    key.push((
        Key::Text,
        "* plotted at the largest-deviation semi-axis".into(),
    ));
    key.push((Key::Text, "   over (abc)^⅓, not a λ; marker sizes".into()));
    key.push((Key::Text, "   nest where the α_m series coincide".into()));
    key.push((Key::Text, String::new()));
    let fit_line = |name: &str, f: &Fits| -> Vec<String> {
        let ls = match &f.least_squares {
            Ok(k) => format!(
                "κ̃_R = {:.3}{}, rms {:.3}",
                k.kappa_r,
                if k.kappa_r > 0.6249 {
                    " (5/8 bound)"
                } else {
                    ""
                },
                k.rms.unwrap_or(f64::NAN),
            ),
            Err(e) => format!("failed: {}", e.chars().take(30).collect::<String>()),
        };
        let ff = match (&f.from_fold, f.fold_gamma) {
            (Ok(k), _) => format!(
                "κ̃_R = {:.3}{}",
                k.kappa_r,
                if k.alpha_star.is_none() {
                    " (> 5/8: no α̃*)"
                } else {
                    ""
                }
            ),
            (Err(_), Some(g)) => format!("none (|γ̃| = {g:.2} < 5/4)"),
            (Err(_), None) => "none (no fold)".into(),
        };
        let n = f.points.len();
        vec![
            format!("{name} mapping, α_m = 0.4 fit ({n} pts):"),
            format!("   least squares {ls}"),
            format!("   fold at critical point: {ff}"),
        ]
    };
    for l in fit_line("e  paper", &fits_paper)
        .into_iter()
        .chain(fit_line("e′ stress", &fits_stress))
    {
        key.push((Key::Text, l));
    }
    key.push((Key::Text, "paper's fit: κ̃_R = 0.3".into()));
    if let Ok(m) = &s.moduli {
        key.push((
            Key::Text,
            format!("μ = 4 (paper); this mesh: μ = {:.2}", m.mu_spheroid),
        ));
    }
    key.push((
        Key::Text,
        format!(
            "{} vertices{}",
            s.vertices,
            if ctx.quick { " (quick)" } else { "" }
        ),
    ));
    let fig = Fig3e {
        panels,
        key,
        panel_width: 620,
    };
    plot::save_custom(ctx, "", (2 * 620 + 400, 600), &fig)?;
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// fig3d: renderings of relaxed meshes

// Camera: orthographic, elevation 35°, azimuth 30°, each shape rotated onto its fitted principal
// axes (long → x, middle → y, short → z).
const ELEVATION_DEG: f64 = 35.0;
const AZIMUTH_DEG: f64 = 30.0;

struct Camera {
    view: [f64; 3],
    right: [f64; 3],
    up: [f64; 3],
    light: [f64; 3],
}

fn camera() -> Camera {
    let (el, az) = (ELEVATION_DEG.to_radians(), AZIMUTH_DEG.to_radians());
    let view = [el.cos() * az.sin(), -el.cos() * az.cos(), el.sin()];
    let right = [az.cos(), az.sin(), 0.0];
    let up = cross(view, right);
    let l = [
        view[0] + 0.6 * up[0] - 0.4 * right[0],
        view[1] + 0.6 * up[1] - 0.4 * right[1],
        view[2] + 0.6 * up[2] - 0.4 * right[2],
    ];
    let n = dot(l, l).sqrt();
    Camera {
        view,
        right,
        up,
        light: [l[0] / n, l[1] / n, l[2] / n],
    }
}

struct Render {
    title: String,
    lines: Vec<String>,
    verts: Vec<[f64; 3]>,
    tris: Vec<[usize; 3]>,
    values: Vec<f64>,
}

/// The state of one record, rotated onto its principal axes, faces coloured by the excess energy
/// density of their cell.
fn render(run: &Run, idx: usize, title: String) -> anyhow::Result<Render> {
    let rec = &run.records[idx];
    let x = &run.positions[idx];
    let topo = run.model.topology();
    let mut m = run.model.clone();
    m.set_lambda_m(1.0)?;
    let rest = m.rest_positions().to_vec();
    let base = m.cell_energies(&rest)?;
    let v0 = m.cell_volumes(&rest)?;
    m.set_lambda_m(rec.lambda_m)?;
    let e = m.cell_energies(x)?;
    let values = topo
        .surface_triangle_tet
        .iter()
        .map(|&t| (e[t] - base[t]) / v0[t].abs().max(1e-300))
        .collect();
    let (centre, axes) = match &rec.fit {
        Ok(f) => {
            let mut ax = [f.axes[2], f.axes[1], f.axes[0]];
            if dot(cross(ax[0], ax[1]), ax[2]) < 0.0 {
                ax[2] = ax[2].map(|v| -v);
            }
            (f.centre, ax)
        }
        Err(_) => (
            [0.0; 3],
            [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        ),
    };
    let verts = x
        .chunks(3)
        .map(|p| {
            let d = [p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]];
            [dot(d, axes[0]), dot(d, axes[1]), dot(d, axes[2])]
        })
        .collect();
    let mut lines = vec![format!(
        "α_m = {}, λ_m = {:.4}{}",
        run.alpha_m,
        rec.lambda_m,
        if rec.report.converged {
            ""
        } else {
            "  NOT CONVERGED"
        }
    )];
    match &rec.fit {
        Ok(f) => {
            let a = f.semi_axes;
            let class = match f.shape {
                ShapeClass::Triaxial => format!("triaxial, {} (no λ)", likeness(a)),
                c => format!("{c}, λ = {:.3}", f.lambda.unwrap_or(f64::NAN)),
            };
            lines.push(format!(
                "axes {:.2}, {:.2}, {:.2}: {class}",
                a[0], a[1], a[2]
            ));
        }
        Err(e) => lines.push(format!("ellipsoid fit failed: {e}")),
    }
    if rec.inverted_cells > 0 {
        lines.push(format!("{} inverted cell(s)", rec.inverted_cells));
    }
    Ok(Render {
        title,
        lines,
        verts,
        tris: topo.surface_triangles.clone(),
        values,
    })
}

fn draw_render<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    r: &Render,
    scale: f64,
    vrange: (f64, f64),
    log: bool,
) -> plot::Result<()> {
    let cam = camera();
    let (w, h) = area.dim_in_pixel();
    area.draw(&Text::new(
        r.title.clone(),
        (12, 8),
        (FAMILY, 17).into_font(),
    ))
    .map_err(pe)?;
    for (k, l) in r.lines.iter().enumerate() {
        area.draw(&Text::new(
            l.clone(),
            (12, 32 + 18 * k as i32),
            (FAMILY, 14).into_font(),
        ))
        .map_err(pe)?;
    }
    let top = 32 + 18 * r.lines.len() as i32;
    let (cx, cy) = (w as f64 / 2.0, top as f64 + (h as f64 - top as f64) / 2.0);
    let proj = |p: [f64; 3]| -> (i32, i32) {
        (
            (cx + scale * dot(p, cam.right)).round() as i32,
            (cy - scale * dot(p, cam.up)).round() as i32,
        )
    };
    let mut vis: Vec<(f64, usize, f64)> = Vec::new();
    for (k, t) in r.tris.iter().enumerate() {
        let [a, b, c] = t.map(|i| r.verts[i]);
        let n = cross(sub(b, a), sub(c, a));
        let ln = dot(n, n).sqrt().max(1e-300);
        if dot(n, cam.view) <= 0.0 {
            continue;
        }
        let depth = dot(
            [
                (a[0] + b[0] + c[0]) / 3.0,
                (a[1] + b[1] + c[1]) / 3.0,
                (a[2] + b[2] + c[2]) / 3.0,
            ],
            cam.view,
        );
        let lam = (dot(n, cam.light) / ln).max(0.0);
        vis.push((depth, k, 0.4 + 0.6 * lam));
    }
    vis.sort_by(|x, y| x.0.total_cmp(&y.0));
    for (_, k, shade) in vis {
        let pts: Vec<(i32, i32)> = r.tris[k].iter().map(|&i| proj(r.verts[i])).collect();
        let t = colour_t(r.values[k], vrange, log);
        let RGBColor(cr, cg, cb) = viridis(t);
        let sc = |c: u8| (c as f64 * shade).round().clamp(0.0, 255.0) as u8;
        let fill = RGBColor(sc(cr), sc(cg), sc(cb));
        area.draw(&Polygon::new(pts.clone(), fill.filled()))
            .map_err(pe)?;
        let mut closed = pts.clone();
        closed.push(pts[0]);
        area.draw(&PathElement::new(
            closed,
            RGBColor(0, 0, 0).mix(0.25).stroke_width(1),
        ))
        .map_err(pe)?;
    }
    Ok(())
}

/// Three significant digits.
fn sig3(v: f64) -> String {
    let a = v.abs();
    if a >= 100.0 || a == 0.0 {
        format!("{v:.0}")
    } else if a >= 10.0 {
        format!("{v:.1}")
    } else if a >= 1.0 {
        format!("{v:.2}")
    } else {
        format!("{v:.3}")
    }
}

/// Position in [0, 1] of v on the colour scale.
fn colour_t(v: f64, (lo, hi): (f64, f64), log: bool) -> f64 {
    if log {
        (v.max(lo) / lo).ln() / (hi / lo).ln()
    } else {
        (v - lo) / (hi - lo)
    }
}

struct Fig3d {
    renders: Vec<Render>,
    overview: Chart,
    scale: f64,
    vrange: (f64, f64),
    /// Logarithmic colour scale (all values positive).
    log: bool,
    panel: (u32, u32),
    note: String,
}

impl Draw for Fig3d {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> plot::Result<()> {
        plot::init_font();
        let (top, bottom) = area.split_vertically(2 * self.panel.1);
        let cells = top.split_evenly((2, 3));
        for (k, cell) in cells.iter().enumerate() {
            if k < self.renders.len() {
                draw_render(cell, &self.renders[k], self.scale, self.vrange, self.log)?;
            } else if k == 5 {
                self.overview.draw(cell)?;
            }
        }
        // Colour bar.
        let (x0, y0, bw, bh) = (120i32, 18i32, 420i32, 18i32);
        for i in 0..bw {
            let c = viridis(i as f64 / (bw - 1) as f64);
            bottom
                .draw(&Rectangle::new(
                    [(x0 + i, y0), (x0 + i + 1, y0 + bh)],
                    c.filled(),
                ))
                .map_err(pe)?;
        }
        bottom
            .draw(&Rectangle::new(
                [(x0, y0), (x0 + bw, y0 + bh)],
                BLACK.stroke_width(1),
            ))
            .map_err(pe)?;
        for frac in [0.0, 0.25, 0.5, 0.75, 1.0] {
            let (lo, hi) = self.vrange;
            let v = if self.log {
                lo * (hi / lo).powf(frac)
            } else {
                lo + (hi - lo) * frac
            };
            let x = x0 + (frac * bw as f64) as i32;
            bottom
                .draw(&PathElement::new(
                    vec![(x, y0 + bh), (x, y0 + bh + 3)],
                    BLACK.stroke_width(1),
                ))
                .map_err(pe)?;
            bottom
                .draw(&Text::new(
                    sig3(v),
                    (x - 16, y0 + bh + 4),
                    (FAMILY, 13).into_font(),
                ))
                .map_err(pe)?;
        }
        bottom
            .draw(&Text::new(
                format!(
                    "excess cell energy density ({} colour scale)",
                    if self.log { "log" } else { "linear" }
                ),
                (x0 + bw + 50, y0 - 2),
                (FAMILY, 14).into_font(),
            ))
            .map_err(pe)?;
        bottom
            .draw(&Text::new(
                "(E_cell − E_cell of the passive ball) / V⁰_cell".to_string(),
                (x0 + bw + 50, y0 + 16),
                (FAMILY, 13).into_font(),
            ))
            .map_err(pe)?;
        bottom
            .draw(&Text::new(
                self.note.clone(),
                (x0, y0 + bh + 26),
                (FAMILY, 13).into_font(),
            ))
            .map_err(pe)?;
        Ok(())
    }
}

/// |ln| of the semi-axis ratio above which a change between grid points counts as the second
/// jump of fig3d (22 %).
const SECOND_JUMP_MIN: f64 = 0.2;

/// The pair of consecutive records after the first snap-through whose semi-axes change most
/// (max |ln(a′/a)| over the three sorted axes), with that change.
fn largest_later_change(run: &Run) -> Option<(usize, usize, f64)> {
    let first = run.records.iter().position(|r| r.snap_through)?;
    (first + 1..run.records.len())
        .filter_map(|i| {
            let a = run.records[i - 1].fit.as_ref().ok()?.semi_axes;
            let b = run.records[i].fit.as_ref().ok()?.semi_axes;
            let d = (0..3).map(|k| (b[k] / a[k]).ln().abs()).fold(0.0, f64::max);
            Some((i - 1, i, d))
        })
        .max_by(|x, y| x.2.total_cmp(&y.2))
}

/// Index of the record just before and at the `k`-th snap-through of a run.
fn snap_pair(run: &Run, k: usize) -> Option<(usize, usize)> {
    let i = run
        .records
        .iter()
        .enumerate()
        .filter(|(_, r)| r.snap_through)
        .nth(k)?
        .0;
    (i > 0).then_some((i - 1, i))
}

fn run_of(s: &Sweeps, alpha: f64) -> anyhow::Result<&Run> {
    s.runs
        .iter()
        .find(|r| (r.alpha_m - alpha).abs() < 1e-12)
        .ok_or_else(|| anyhow!("no α_m = {alpha} sweep"))
}

fn fold_text(run: &Run, i: usize) -> String {
    match run.records[i].fold {
        Some((a, b)) => format!(" (fold between λ_m = {a:.4} and {b:.4})"),
        None => String::new(),
    }
}

fn fig3d(ctx: &mut Ctx) -> anyhow::Result<()> {
    let s = paper_sweeps(ctx)?;
    record_sweep_params(ctx, &s);
    ctx.param(
        "camera",
        format!("orthographic, elevation {ELEVATION_DEG}°, azimuth {AZIMUTH_DEG}°, same scale in every panel; each relaxed mesh is moved rigidly onto its fitted ellipsoid's centre and principal axes (long → x, middle → y, short → z); boundary surface, flat shading, painter's algorithm"),
    );
    ctx.param(
        "colour",
        "per boundary face: (energy of its cell − the same cell's energy in the passive undeformed ball at λ_m = 1)/rest cell volume (Model::cell_energies), viridis over the 2–98 % range of all faces shown, on a log scale when that range is positive",
    );
    let r4 = run_of(&s, ALPHA_FIT)?;
    let r0 = run_of(&s, 0.0)?;
    let last = |r: &Run| r.records.len() - 1;
    let mut picks: Vec<(&Run, usize, String)> = Vec::new();
    let mut notes: Vec<String> = Vec::new();
    match snap_pair(r4, 0) {
        Some((b, a)) => {
            picks.push((r4, b, "A  before the first snap-through".into()));
            picks.push((r4, a, format!("B  just after it{}", fold_text(r4, a))));
        }
        None => {
            notes
                .push("α_m = 0.4: no snap-through reached; A and B show the last two steps".into());
            let n = last(r4);
            picks.push((
                r4,
                n.saturating_sub(1),
                "A  α_m = 0.4 (no snap reached)".into(),
            ));
            picks.push((r4, n, "B  α_m = 0.4, last step (no snap)".into()));
        }
    }
    picks.push((r0, last(r0), "C  α_m = 0 at the end of its sweep".into()));
    // The second jump: the largest change of a semi-axis between two grid points after the
    // first snap-through (α_m = 0.4 first, then the others), whether or not the sweep's
    // refinement flagged it as a snap-through.
    let mut extra: Vec<(usize, String)> = Vec::new();
    let second = std::iter::once(r4)
        .chain(s.runs.iter().filter(|r| r.alpha_m != ALPHA_FIT).rev())
        .find_map(|r| {
            largest_later_change(r)
                .filter(|c| c.2 >= SECOND_JUMP_MIN)
                .map(|c| (r, c))
        });
    match second {
        Some((r, (b, a, d))) => {
            picks.push((r, b, "D  before the largest later shape change".into()));
            picks.push((r, a, format!("E  just after it{}", fold_text(r, a))));
            extra.push((
                picks.len() - 1,
                format!(
                    "semi-axes change by up to {:.0} % from D; snap-through flagged: {}",
                    100.0 * (d.exp() - 1.0),
                    if r.records[a].snap_through { "yes" } else { "no" }
                ),
            ));
        }
        None => notes.push(format!(
            "no semi-axis changes by more than {:.0} % between grid points after the first snap in any sweep: panels D, E left out",
            100.0 * (SECOND_JUMP_MIN.exp() - 1.0)
        )),
    }
    let mut renders: Vec<Render> = picks
        .iter()
        .map(|(r, i, t)| render(r, *i, t.clone()))
        .collect::<anyhow::Result<_>>()?;
    for (k, line) in extra {
        renders[k].lines.push(line);
    }
    ctx.data(
        "renders",
        picks
            .iter()
            .zip(&renders)
            .map(|((r, i, t), rd)| {
                let rec = &r.records[*i];
                json!({
                    "panel": t, "alpha_m": r.alpha_m, "lambda_m": rec.lambda_m,
                    "axes": rec.fit.as_ref().ok().map(|f| f.semi_axes),
                    "shape": rec.fit.as_ref().map(|f| f.shape.as_str()).unwrap_or("fit failed"),
                    "lambda": rec.fitted_lambda(),
                    "converged": rec.report.converged,
                    "inverted_cells": rec.inverted_cells,
                    "fold": rec.fold,
                    "text": rd.lines,
                })
            })
            .collect::<Vec<_>>(),
    );
    ctx.data("notes", &notes);
    // Common colour range and scale.
    let mut vals: Vec<f64> = renders.iter().flat_map(|r| r.values.clone()).collect();
    vals.sort_by(f64::total_cmp);
    let q = |f: f64| vals[((vals.len() - 1) as f64 * f).round() as usize];
    let vrange = if vals.is_empty() {
        (0.0, 1.0)
    } else if q(0.98) > q(0.02) {
        (q(0.02), q(0.98))
    } else {
        (q(0.0), q(0.0) + 1.0)
    };
    let log = vrange.0 > 0.0;
    ctx.data("colour_range", json!({"range": vrange, "log": log}));
    let panel = (520u32, 430u32);
    let cam = camera();
    let mut scale = f64::INFINITY;
    for r in &renders {
        let ux = r
            .verts
            .iter()
            .map(|p| dot(*p, cam.right).abs())
            .fold(1e-9, f64::max);
        let uy = r
            .verts
            .iter()
            .map(|p| dot(*p, cam.up).abs())
            .fold(1e-9, f64::max);
        let top = 32.0 + 18.0 * r.lines.len() as f64;
        scale = scale
            .min((panel.0 as f64 / 2.0 - 12.0) / ux)
            .min(((panel.1 as f64 - top) / 2.0 - 8.0) / uy);
    }
    // Overview: the fitted semi-axes along the sweeps, with the rendered states.
    let mut overview = Chart::new(
        "F  fitted semi-axes a ≤ b ≤ c along the sweeps",
        Axis::lin("λ_m"),
        Axis::lin("semi-axis / R"),
    );
    for r in &s.runs {
        let (_, col, _) = alpha_style(r.alpha_m);
        for k in 0..3 {
            let pts: Vec<(f64, f64)> = r
                .records
                .iter()
                .map(|x| {
                    (
                        x.lambda_m,
                        x.fit.as_ref().map(|f| f.semi_axes[k]).unwrap_or(f64::NAN),
                    )
                })
                .collect();
            let mut series = Series {
                label: Some(format!("α_m = {}", r.alpha_m)),
                points: pts,
                color: col,
                style: if r.alpha_m == ALPHA_FIT {
                    plot::Style::LinePoints
                } else {
                    plot::Style::Dashed
                },
                width: 2,
            };
            if k > 0 {
                series = series.unlabelled();
            }
            overview = overview.with(series);
        }
    }
    for (r, i, t) in &picks {
        let rec = &r.records[*i];
        if let Ok(f) = &rec.fit {
            let letter = t.chars().next().unwrap_or('?').to_string();
            overview = overview.label(
                (rec.lambda_m + 0.008, f.semi_axes[2] + 0.12),
                &letter,
                BLACK,
            );
        }
    }
    overview.legend = Legend::UpperRight;
    let note = format!(
        "{} vertices; k_m = 0.013, κ_m = 2.5, B_m = 5·10⁴, R = 1; rest-length² spring constants{}{}",
        s.vertices,
        if ctx.quick {
            "; QUICK (coarse ball)"
        } else {
            ""
        },
        if notes.is_empty() {
            String::new()
        } else {
            format!("; {}", notes.join("; "))
        }
    );
    let fig = Fig3d {
        renders,
        overview,
        scale,
        vrange,
        log,
        panel,
        note,
    };
    plot::save_custom(ctx, "", (3 * panel.0, 2 * panel.1 + 80), &fig)?;
    Ok(())
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

// ---------------------------------------------------------------------------------------------
// conventions

/// Vertex count of the conventions scene's ball (full run).
/// Coarser than the paper's ≈ 660: 20 sweeps of the ≈ 660-vertex ball take 10+ minutes on 2 cores
/// (the snap-through steps dominate), ≈ 300 vertices keeps the scene near 2 minutes.
const CONV_VERTICES: usize = 300;
/// Grid step of the conventions scene.
const CONV_STEP: f64 = 0.05;
/// Consecutive non-converged grid points after which a conventions sweep is cut short.
const CONV_STOP_AFTER: usize = 2;
/// The α_m of the conventions scene.
const CONV_ALPHAS: [f64; 2] = [0.0, 0.4];

struct ConvSpec {
    code: String,
    c: Conventions,
}

/// Every distinct combination: under the uniform spring constant the surface stiffness is
/// irrelevant, and under the area-tension model the surface springs sit at their undeformed
/// length, so both surface-stiffness readings coincide there too.
fn convention_specs() -> Vec<ConvSpec> {
    let mut v = Vec::new();
    for surface_model in [SurfaceModel::PreStressed, SurfaceModel::AreaTension] {
        for (spring_constant, surface_stiffness, sc) in [
            (
                SpringConstant::Uniform,
                SurfaceStiffness::PreStressedRestLength,
                "uniform",
            ),
            (
                SpringConstant::RestLengthSquared,
                SurfaceStiffness::PreStressedRestLength,
                "r²·prestressed",
            ),
            (
                SpringConstant::RestLengthSquared,
                SurfaceStiffness::UndeformedLength,
                "r²·undeformed",
            ),
        ] {
            if surface_model == SurfaceModel::AreaTension
                && surface_stiffness == SurfaceStiffness::UndeformedLength
            {
                continue;
            }
            let sc = if surface_model == SurfaceModel::AreaTension
                && spring_constant == SpringConstant::RestLengthSquared
            {
                "r²"
            } else {
                sc
            };
            for (bending_reference, br) in [
                (BendingReference::Flat, "flat"),
                (BendingReference::Rest, "rest"),
            ] {
                let sm = match surface_model {
                    SurfaceModel::PreStressed => "pre-stressed",
                    SurfaceModel::AreaTension => "area tension",
                };
                v.push(ConvSpec {
                    code: format!("{sc} | {br} | {sm}"),
                    c: Conventions {
                        spring_constant,
                        surface_stiffness,
                        surface_model,
                        bending_reference,
                    },
                });
            }
        }
    }
    v
}

#[derive(Serialize)]
struct ConvRow {
    convention: String,
    conventions: serde_json::Value,
    alpha_m: f64,
    initial_shape_measure: Option<f64>,
    onset_lambda_m: Option<f64>,
    onset_relative_lambda_m: Option<f64>,
    fold_lambda_m: Option<f64>,
    fold_interval: Option<(f64, f64)>,
    snaps: usize,
    final_lambda_m: f64,
    final_shape: String,
    final_fit_error: Option<String>,
    stopped_early: bool,
    final_axes: Option<[f64; 3]>,
    final_lambda: Option<f64>,
    max_inverted_cells: usize,
    min_volume_change: f64,
    gamma_at_fold: Option<f64>,
    gamma_r_at_fold: Option<f64>,
    gamma_at_final: f64,
    gamma_r_at_final: f64,
    mu_used: f64,
    mu_source: String,
    non_converged_lambda_m: Vec<f64>,
    seconds: f64,
}

fn conv_row(spec: &ConvSpec, run: &Run, mu: (f64, String)) -> ConvRow {
    let recs = &run.records;
    let measure = |r: &StepRecord| r.fit.as_ref().ok().map(shape_measure);
    let onset_from = |m0: f64| {
        recs.iter().find_map(|r| {
            let m = measure(r)?;
            ((m - m0).abs() > ONSET_TOL).then_some(r.lambda_m)
        })
    };
    let initial = measure(&recs[0]);
    let first_snap = recs.iter().find(|r| r.snap_through);
    let fin = &recs[recs.len() - 1];
    let ffit = fin.fit.as_ref().ok();
    ConvRow {
        convention: spec.code.clone(),
        conventions: conventions_json(&spec.c),
        alpha_m: run.alpha_m,
        initial_shape_measure: initial,
        onset_lambda_m: onset_from(1.0),
        onset_relative_lambda_m: initial.and_then(onset_from),
        fold_lambda_m: first_snap.map(|r| r.lambda_m),
        fold_interval: first_snap.and_then(|r| r.fold),
        snaps: recs.iter().filter(|r| r.snap_through).count(),
        final_lambda_m: fin.lambda_m,
        final_shape: match &fin.fit {
            Ok(f) if f.shape == ShapeClass::Triaxial => {
                format!("triaxial ({})", likeness(f.semi_axes))
            }
            Ok(f) => f.shape.as_str().to_string(),
            Err(_) => "fit failed".into(),
        },
        final_fit_error: fin.fit.as_ref().err().cloned(),
        stopped_early: run.stopped_early,
        final_axes: ffit.map(|f| f.semi_axes),
        final_lambda: fin.fitted_lambda(),
        max_inverted_cells: recs.iter().map(|r| r.inverted_cells).max().unwrap_or(0),
        min_volume_change: recs
            .iter()
            .map(|r| r.volume_change)
            .fold(f64::INFINITY, f64::min),
        gamma_at_fold: first_snap.map(|r| r.gamma_stress),
        gamma_r_at_fold: first_snap.map(|r| gamma_r(r.gamma_stress, mu.0, RADIUS)),
        gamma_at_final: fin.gamma_stress,
        gamma_r_at_final: gamma_r(fin.gamma_stress, mu.0, RADIUS),
        mu_used: mu.0,
        mu_source: mu.1,
        non_converged_lambda_m: recs
            .iter()
            .filter(|r| !r.report.converged)
            .map(|r| r.lambda_m)
            .collect(),
        seconds: run.seconds,
    }
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("none".into(), |x| format!("{x:.digits$}"))
}

fn markdown(rows: &[ConvRow], header: &str) -> String {
    let mut s = String::from(header);
    s.push_str("\n\n| convention (spring constant \\| bending reference \\| surface model) | α_m | shape at λ_m = 1 | onset λ_m (shape vs 1) | onset λ_m (shape vs shape at λ_m = 1) | fold λ_m (interval) | snaps | final shape (λ_m) | final axes | max inverted | min ΔV/V | γ at fold (γ̃_R) | γ at final (γ̃_R) | μ used | non-converged | s |\n");
    s.push_str("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for r in rows {
        let fold = match (r.fold_lambda_m, r.fold_interval) {
            (Some(l), Some((a, b))) => format!("{l:.3} ({a:.4}–{b:.4})"),
            (Some(l), None) => format!("{l:.3}"),
            _ => "none".into(),
        };
        let axes = r.final_axes.map_or("-".into(), |a| {
            format!("{:.2}, {:.2}, {:.2}", a[0], a[1], a[2])
        });
        let gf = match (r.gamma_at_fold, r.gamma_r_at_fold) {
            (Some(g), Some(t)) => format!("{g:.3} ({t:.3})"),
            _ => "-".into(),
        };
        let nc = if r.non_converged_lambda_m.is_empty() {
            "0".into()
        } else {
            format!(
                "{} ({})",
                r.non_converged_lambda_m.len(),
                r.non_converged_lambda_m
                    .iter()
                    .map(|l| format!("{l:.3}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        };
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {} | {}{} ({:.3}) | {} | {} | {:.2e} | {} | {:.3} ({:.3}) | {:.3} | {} | {:.1} |\n",
            r.convention.replace('|', "\\|"),
            r.alpha_m,
            opt(r.initial_shape_measure, 3),
            opt(r.onset_lambda_m, 3),
            opt(r.onset_relative_lambda_m, 3),
            fold,
            r.snaps,
            r.final_shape,
            if r.stopped_early { ", stopped early" } else { "" },
            r.final_lambda_m,
            axes,
            r.max_inverted_cells,
            r.min_volume_change,
            gf,
            r.gamma_at_final,
            r.gamma_r_at_final,
            r.mu_used,
            nc,
            r.seconds,
        ));
    }
    s
}

struct ConvFigure {
    charts: Vec<Chart>,
    key: Vec<(Key, String)>,
    panel_width: u32,
}

impl Draw for ConvFigure {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> plot::Result<()> {
        let mut rest = area.clone();
        for c in &self.charts {
            let (left, right) = rest.split_horizontally(self.panel_width);
            c.draw(&left)?;
            rest = right;
        }
        draw_key(&rest, &self.key, 40)
    }
}

fn conventions(ctx: &mut Ctx) -> anyhow::Result<()> {
    let t0 = Instant::now();
    let (edge, opts) = if ctx.quick {
        (
            0.6,
            SweepOptions {
                from: 1.0,
                to: 0.8,
                step: 0.1,
                min_step: 0.1 / 16.0,
                ..Default::default()
            },
        )
    } else {
        (
            edge_for_vertices(&Solid::Ball { radius: RADIUS }, CONV_VERTICES)?,
            SweepOptions {
                from: 1.0,
                to: 0.3,
                step: CONV_STEP,
                min_step: CONV_STEP / 16.0,
                ..Default::default()
            },
        )
    };
    let mesh = ball(RADIUS, edge, SEED)?;
    ctx.seed(SEED);
    ctx.param("quick", ctx.quick);
    ctx.param(
        "mesh",
        json!({"edge": edge, "vertices": mesh.vertices.len(), "seed": SEED,
               "rule": if ctx.quick { "quick: tiny ball, edge 0.6".to_string() }
                       else { format!("edge_for_vertices(ball, {CONV_VERTICES}): coarser than the paper's ≈ 660 vertices (fig3e) to keep 20 sweeps near 2 minutes on 2 cores") }}),
    );
    ctx.param(
        "material",
        json!({"k_m": 0.013, "kappa_m": 2.5, "b_m": 5e4, "alpha_m": CONV_ALPHAS}),
    );
    ctx.param("sweep", opts_json(&opts));
    ctx.param(
        "onset",
        format!("onset_lambda_m: first λ_m where |shape − 1| > {ONSET_TOL}; onset_relative_lambda_m: first λ_m where |shape − shape(λ_m = 1)| > {ONSET_TOL}; shape the fitted λ or, when triaxial, the largest-deviation axis ratio"),
    );
    ctx.param(
        "stop_after_non_converged",
        format!("a sweep is cut short after {CONV_STOP_AFTER} consecutive non-converged grid points (stopped_early in the table): the mesh has run away and further steps only repeat failing relaxations"),
    );
    ctx.param(
        "fold",
        "λ_m of the first step flagged snap_through (the shape jumped by more than max_shape_jump within the smallest sub-step), with the sub-step interval",
    );
    ctx.param(
        "gamma",
        "γ: surface stress of the network (model_surface_stress, signed; under area tension the applied tension); γ̃_R = γ/(μR) with μ measured on this mesh for this spring-constant convention (measure_moduli, spheroidal stretch)",
    );
    ctx.param(
        "distinct_combinations",
        "spring_constant × surface_stiffness: uniform (surface stiffness irrelevant), rest-length² with the pre-stressed or the undeformed length; under the area-tension surface model the surface springs sit at their undeformed length, so both surface-stiffness readings coincide and only one is run; × bending reference flat/rest × surface model pre-stressed/area tension: 10 conventions",
    );
    let specs = convention_specs();
    // μ per spring-constant convention (the passive ball: bending off, surface springs at rest).
    let mut mus: Vec<(SpringConstant, Result<Moduli, String>)> = Vec::new();
    for sc in [SpringConstant::Uniform, SpringConstant::RestLengthSquared] {
        let c = Conventions {
            spring_constant: sc,
            ..Default::default()
        };
        let m = measure_moduli(&mesh, Material::paper(0.0), c, MU_STRAIN, 1e-8)
            .map_err(|e| e.to_string());
        mus.push((sc, m));
    }
    ctx.data(
        "measured_mu",
        mus.iter()
            .map(|(sc, m)| match m {
                Ok(m) => json!({"spring_constant": format!("{sc:?}"), "mu_spheroid": m.mu_spheroid, "mu_shear": m.mu_shear, "bulk": m.bulk}),
                Err(e) => json!({"spring_constant": format!("{sc:?}"), "error": e}),
            })
            .collect::<Vec<_>>(),
    );
    let mu_for = |sc: SpringConstant| -> (f64, String) {
        match mus.iter().find(|(s, _)| *s == sc).map(|(_, m)| m) {
            Some(Ok(m)) => (m.mu_spheroid, "measured (spheroid)".into()),
            _ => (MU_PAPER, "paper's μ = 4 (measurement failed)".into()),
        }
    };
    let jobs: Vec<(usize, f64)> = (0..specs.len())
        .flat_map(|i| CONV_ALPHAS.map(|a| (i, a)))
        .collect();
    let pb = ctx.progress((jobs.len() * opts.grid().len()) as u64, "convention sweeps");
    let runs = jobs
        .par_iter()
        .map(|&(i, a)| {
            run_sweep(
                &mesh,
                Material::paper(a),
                specs[i].c,
                &opts,
                &pb,
                Some(CONV_STOP_AFTER),
            )
        })
        .collect::<anyhow::Result<Vec<Run>>>()?;
    pb.finish_and_clear();
    let rows: Vec<ConvRow> = jobs
        .iter()
        .zip(&runs)
        .map(|(&(i, _), r)| conv_row(&specs[i], r, mu_for(specs[i].c.spring_constant)))
        .collect();
    ctx.data("table", &rows);
    ctx.data(
        "series",
        jobs.iter()
            .zip(&runs)
            .map(|(&(i, _), r)| {
                json!({
                    "convention": specs[i].code,
                    "alpha_m": r.alpha_m,
                    "lambda_m": r.records.iter().map(|x| x.lambda_m).collect::<Vec<_>>(),
                    "shape": r.records.iter().map(|x| x.fit.as_ref().map(|f| f.shape.as_str()).unwrap_or("fit failed")).collect::<Vec<_>>(),
                    "shape_measure": r.records.iter().map(|x| x.fit.as_ref().ok().map(shape_measure)).collect::<Vec<_>>(),
                    "converged": r.records.iter().map(|x| x.report.converged).collect::<Vec<_>>(),
                    "inverted_cells": r.records.iter().map(|x| x.inverted_cells).collect::<Vec<_>>(),
                })
            })
            .collect::<Vec<_>>(),
    );
    let total = t0.elapsed().as_secs_f64();
    ctx.param("total_seconds", total);

    // Markdown table.
    let header = format!(
        "# Ball-spring sweeps under each convention\n\nWritten by `cargo xtask reproduce conventions`{}. Ball R = 1, {} vertices (seed {SEED}); k_m = 0.013, κ_m = 2.5, B_m = 5·10⁴; λ_m from {} to {} in steps of {} (refined automatically at shape jumps), ‖g‖∞ ≤ {:.0e}. Onset: first λ_m with |shape − 1| > {ONSET_TOL}, and with |shape − shape at λ_m = 1| > {ONSET_TOL} (the flat bending reference already deforms the passive ball); shape: fitted λ, or the largest-deviation axis ratio when triaxial. A sweep is stopped early after {CONV_STOP_AFTER} consecutive non-converged grid points. Fold: first λ_m flagged as a snap-through. γ: network surface stress (signed), γ̃_R = γ/(μR) with μ measured on this mesh for the spring-constant convention. Total {total:.0} s.",
        if ctx.quick { " --quick" } else { "" },
        mesh.vertices.len(),
        opts.from,
        opts.to,
        opts.step,
        opts.newton.gradient_tol,
    );
    let md = markdown(&rows, &header);
    let path = ctx.path("", "md");
    std::fs::write(&path, md)?;
    ctx.wrote(path);

    // Charts: shape measure against λ_m, one panel per α_m.
    let palette = [
        RGBColor(31, 119, 180),
        RGBColor(255, 127, 14),
        RGBColor(44, 160, 44),
        RGBColor(214, 39, 40),
        RGBColor(148, 103, 189),
    ];
    let base_of =
        |code: &str| -> String { code.split(" | ").step_by(2).collect::<Vec<_>>().join(" | ") };
    let mut bases: Vec<String> = Vec::new();
    for s in &specs {
        let b = base_of(&s.code);
        if !bases.contains(&b) {
            bases.push(b);
        }
    }
    let mut charts = Vec::new();
    for (k, &a) in CONV_ALPHAS.iter().enumerate() {
        let mut ch = Chart::new(
            &format!("{}  α_m = {a}", ["a", "b"][k]),
            Axis::lin("λ_m"),
            Axis::lin("fitted λ, or largest-deviation ratio (triaxial)"),
        );
        ch.legend = Legend::None;
        let mut tri = Vec::new();
        let mut bad = Vec::new();
        for (&(i, aa), r) in jobs.iter().zip(&runs) {
            if aa != a {
                continue;
            }
            let b = base_of(&specs[i].code);
            let col = palette[bases.iter().position(|x| *x == b).unwrap_or(0) % palette.len()];
            let pts: Vec<(f64, f64)> = r
                .records
                .iter()
                .map(|x| {
                    (
                        x.lambda_m,
                        x.fit.as_ref().map(shape_measure).unwrap_or(f64::NAN),
                    )
                })
                .collect();
            for (x, p) in r.records.iter().zip(&pts) {
                if x.fit.as_ref().is_ok_and(|f| f.lambda.is_none()) {
                    tri.push(*p);
                }
                if !x.report.converged || x.inverted_cells > 0 {
                    bad.push(*p);
                }
            }
            let series = if specs[i].c.bending_reference == BendingReference::Rest {
                Series::dashed(&specs[i].code, pts, col)
            } else {
                Series::line(&specs[i].code, pts, col)
            };
            ch = ch.with(series);
        }
        ch = ch.with(Series::points("triaxial", tri, GREY));
        let mut bad_s = Series::points("not converged / inverted", bad, RED);
        bad_s.width = 5;
        ch = ch.with(bad_s);
        charts.push(ch);
    }
    let mut key: Vec<(Key, String)> = Vec::new();
    key.push((Key::Text, "spring constant | surface model:".into()));
    for (k, b) in bases.iter().enumerate() {
        key.push((Key::Line(palette[k % palette.len()], false), b.clone()));
    }
    key.push((Key::Text, "(uniform and r²·undeformed under".into()));
    key.push((Key::Text, " pre-stress nearly coincide)".into()));
    key.push((Key::Text, String::new()));
    key.push((Key::Text, "bending reference:".into()));
    key.push((Key::Line(BLACK, false), "flat (Eq. DiscreteBending)".into()));
    key.push((
        Key::Line(BLACK, true),
        "rest (θ₀ of the undeformed mesh)".into(),
    ));
    key.push((Key::Text, String::new()));
    key.push((
        Key::Mark(Marker::Circle, GREY, true, 4),
        "triaxial fit (no λ)".into(),
    ));
    key.push((
        Key::Mark(Marker::Circle, RED, true, 5),
        "not converged / inverted cells".into(),
    ));
    key.push((Key::Text, String::new()));
    key.push((
        Key::Text,
        format!(
            "{} vertices{}, λ_m step {}",
            mesh.vertices.len(),
            if ctx.quick { " (quick)" } else { "" },
            opts.step
        ),
    ));
    key.push((Key::Text, "table: conventions.md".into()));
    let fig = ConvFigure {
        charts,
        key,
        panel_width: 600,
    };
    plot::save_custom(ctx, "", (2 * 600 + 340, 520), &fig)?;
    Ok(())
}
