//! Scenes of the microscopic model on bodies other than the ball (issue "micro meets
//! continuum"):
//!
//! - `universality`: the paper's claim (Landau theory, Eq. LandauFreeEnergy) that a body with
//!   the symmetry of a sphere (a "spherical top", e.g. a cube) has no linear term h, so its shape
//!   transition meets the same kind of critical point as the ball's. A cube of the ball's volume
//!   and the ball, meshed at the same edge, swept in λ_m at several α_m up to their first
//!   snap-through: where each snaps, by how much, and into which shape.
//! - `cone-sharpening`: Fig. 1f and Eq. cusp on the microscopic model. A truncated cone (the
//!   authors' cone runs: height 6, radii 1 and 0.1, base pinned) under increasing activity; the
//!   deformed profile against the slice-by-slice cylinder model (Eq. CylinderStretch in the
//!   neo-Hookean convention of docs/paper-corrections.md) with the network's own μ and surface
//!   stress, and the local exponent d ln Z / d ln R against the 1/4 of Eq. cusp.
//!
//! Both use the rest-angle bending reference (`bending_reference: rest`): under the printed
//! flat reference the cube's and the cone's sharp edges carry bending forces of order κ_m at
//! rest, and the cube relaxes into a ball (inverted cells included) before any activity.

use super::Scene;
use crate::ctx::Ctx;
use crate::plot::{self, Axis, Chart, Legend, Series, color};
use anyhow::anyhow;
use elastocap_mesh::{Solid, TetMesh, edge_for_vertices, mesh_solid};
use elastocap_shape::CylinderConvention;
use elastocap_shape::cylinder::{Cone, DEFAULT_ORDER};
use elastocap_springs::continuum::model_surface_stress;
use elastocap_springs::measure::measure_moduli;
use elastocap_springs::sweep::{StepRecord, SweepOptions, sweep};
use elastocap_springs::{BendingReference, Conventions, Material, Model, SpringConstant};
use plotters::prelude::*;
use rayon::prelude::*;
use serde::Serialize;
use serde_json::json;
use std::time::Instant;

pub(super) fn scenes() -> Vec<Scene> {
    vec![
        Scene {
            name: "universality",
            figure: "Fig. Nonlineartheory b (Landau theory, spherical tops)",
            about: "a cube of the ball's volume against the ball: first snap-through of the ball-spring model at several α_m, its location, jump and selected shape",
            run: universality,
        },
        Scene {
            name: "cone-sharpening",
            figure: "Fig. 1f (Eq. cusp), simulated",
            about: "a pinned truncated cone of the ball-spring model under increasing activity: profile against the slice-by-slice cylinder model and the local exponent against 1/4",
            run: cone_sharpening,
        },
    ]
}

/// Mesh seed of both scenes.
const SEED: u64 = 1;
/// Vertex count of the paper's ball (gmsh at size 0.2), which sets the common edge.
const VERTICES: usize = 661;
/// Edge of the coarse meshes of `--quick`.
const QUICK_EDGE: f64 = 0.45;
/// Small strain of the μ measurements.
const MU_STRAIN: f64 = 0.01;

/// The conventions of both scenes: k ∝ r₀² (under which the ball destabilises at all) and the
/// rest-angle bending reference (the rest mesh is bending-free; see the module docs).
fn conventions() -> Conventions {
    Conventions {
        spring_constant: SpringConstant::RestLengthSquared,
        bending_reference: BendingReference::Rest,
        ..Default::default()
    }
}

fn conventions_json(c: &Conventions) -> serde_json::Value {
    json!({
        "spring_constant": format!("{:?}", c.spring_constant),
        "surface_stiffness": format!("{:?}", c.surface_stiffness),
        "surface_model": format!("{:?}", c.surface_model),
        "bending_reference": format!("{:?}", c.bending_reference),
    })
}

/// Semi-axes of the gyration tensor of the vertices (square roots of its eigenvalues), sorted
/// and divided by their geometric mean: (1, 1, 1) for any spherical top (ball or cube).
fn gyration_axes(x: &[f64]) -> anyhow::Result<[f64; 3]> {
    let n = x.len() / 3;
    if n == 0 {
        return Err(anyhow!("no vertices"));
    }
    let mut c = [0.0; 3];
    for p in x.chunks_exact(3) {
        for k in 0..3 {
            c[k] += p[k] / n as f64;
        }
    }
    let mut m = nalgebra::Matrix3::<f64>::zeros();
    for p in x.chunks_exact(3) {
        for a in 0..3 {
            for b in 0..3 {
                m[(a, b)] += (p[a] - c[a]) * (p[b] - c[b]) / n as f64;
            }
        }
    }
    let e = m.symmetric_eigen().eigenvalues;
    let mut v = [
        e[0].max(0.0).sqrt(),
        e[1].max(0.0).sqrt(),
        e[2].max(0.0).sqrt(),
    ];
    v.sort_by(f64::total_cmp);
    let g = (v[0] * v[1] * v[2]).cbrt();
    if g.is_nan() || g <= 0.0 {
        return Err(anyhow!("degenerate vertex cloud"));
    }
    Ok(v.map(|a| a / g))
}

/// Signed uniaxial strain of sorted normalised axes: ln of the odd axis over the mean of the
/// other two, positive for prolate (the long axis is the odd one), negative for oblate.
fn signed_strain(s: [f64; 3]) -> f64 {
    let prolate = (s[2] / s[1]).ln() >= (s[1] / s[0]).ln();
    if prolate {
        (s[2] / (s[0] * s[1]).sqrt()).ln()
    } else {
        (s[0] / (s[1] * s[2]).sqrt()).ln()
    }
}

// ---------------------------------------------------------------------------------------------
// Universality

/// One accepted step of a body's sweep.
#[derive(Clone, Debug, Serialize)]
struct BodyStep {
    lambda_m: f64,
    /// Surface stress of the network (negative: active).
    gamma: f64,
    /// |γ̃_R| = |γ|/(μR) with the body's measured μ and R the equal-volume radius (1).
    gamma_r_abs: f64,
    gyration_axes: [f64; 3],
    signed_strain: f64,
    lowest_eigenvalue: Option<f64>,
    converged: bool,
    inverted_cells: usize,
}

/// A body's sweep to its first snap-through.
#[derive(Clone, Debug, Serialize)]
struct BodyRun {
    body: &'static str,
    alpha_m: f64,
    vertices: usize,
    mu: f64,
    steps: Vec<BodyStep>,
    /// Bracket in λ_m of the first fold, if any.
    fold: Option<(f64, f64)>,
    /// |γ̃_R| at the fold's midpoint.
    fold_gamma_r_abs: Option<f64>,
    /// Signed strain just before and just after the fold.
    strain_before: Option<f64>,
    strain_after: Option<f64>,
    /// "prolate" or "oblate": the shape the snap selects.
    selected: Option<&'static str>,
    all_converged: bool,
    seconds: f64,
}

fn body_mesh(body: &str, edge: f64) -> anyhow::Result<TetMesh> {
    let solid = match body {
        "ball" => Solid::Ball { radius: 1.0 },
        // Half extent (π/6)^{1/3}: the volume 4π/3 of the unit ball.
        _ => Solid::Cuboid {
            half_extents: [(std::f64::consts::PI / 6.0).cbrt(); 3],
        },
    };
    Ok(mesh_solid(&solid, edge, SEED)?)
}

fn body_run(
    body: &'static str,
    mesh: &TetMesh,
    mu: f64,
    alpha_m: f64,
    opts: &SweepOptions,
) -> anyhow::Result<BodyRun> {
    let t0 = Instant::now();
    let mut model = Model::new(mesh, Material::paper(alpha_m), conventions(), opts.from)?;
    let mut x = model.rest_positions().to_vec();
    let mut steps = Vec::new();
    let mut fold = None;
    let mut strain_before = None;
    let mut strain_after = None;
    let mut last_strain = None;
    let records: Vec<StepRecord> = sweep(&mut model, &mut x, opts, |r, xs| {
        let axes = gyration_axes(xs).map_err(|e| elastocap_springs::Error::InvalidInput {
            what: e.to_string(),
        })?;
        let s = signed_strain(axes);
        if r.fold.is_some() && fold.is_none() {
            fold = r.fold;
            strain_before = last_strain;
            strain_after = Some(s);
        }
        last_strain = Some(s);
        steps.push(BodyStep {
            lambda_m: r.lambda_m,
            gamma: r.gamma_stress,
            gamma_r_abs: r.gamma_stress.abs() / mu,
            gyration_axes: axes,
            signed_strain: s,
            lowest_eigenvalue: r.report.lowest_eigenvalue,
            converged: r.report.converged,
            inverted_cells: r.inverted_cells,
        });
        Ok(())
    })?;
    let fold_gamma_r_abs = match fold {
        Some((a, b)) => {
            model.set_lambda_m(0.5 * (a + b))?;
            Some(model_surface_stress(&model).abs() / mu)
        }
        None => None,
    };
    Ok(BodyRun {
        body,
        alpha_m,
        vertices: mesh.vertices.len(),
        mu,
        all_converged: records.iter().all(|r| r.report.converged),
        steps,
        fold,
        fold_gamma_r_abs,
        strain_before,
        selected: strain_after.map(|s| if s >= 0.0 { "prolate" } else { "oblate" }),
        strain_after,
        seconds: t0.elapsed().as_secs_f64(),
    })
}

fn universality(ctx: &mut Ctx) -> anyhow::Result<()> {
    let edge = if ctx.quick {
        QUICK_EDGE
    } else {
        edge_for_vertices(&Solid::Ball { radius: 1.0 }, VERTICES)?
    };
    let alphas: &[f64] = if ctx.quick {
        &[0.0, 0.4]
    } else {
        &[0.0, 0.1, 0.2, 0.3, 0.4]
    };
    let step = if ctx.quick { 0.1 } else { 0.025 };
    let opts = SweepOptions {
        from: 1.0,
        to: 0.3,
        step,
        min_step: step / 16.0,
        stop_after_snap: true,
        ..Default::default()
    };
    let c = conventions();
    ctx.param("edge", edge);
    ctx.seed(SEED);
    ctx.param(
        "bodies",
        [
            "ball R = 1",
            "cube of half extent (π/6)^{1/3} (equal volume)",
        ],
    );
    ctx.param("alpha_m", alphas);
    ctx.param(
        "material",
        json!({"k_m": 0.013, "kappa_m": 2.5, "b_m": 5e4}),
    );
    ctx.param("conventions", conventions_json(&c));
    ctx.param(
        "sweep",
        json!({"from": opts.from, "to": opts.to, "step": opts.step, "stop_after_snap": true,
               "gradient_tol": opts.newton.gradient_tol}),
    );
    ctx.param(
        "shape measure",
        "gyration tensor of the vertices, semi-axes over their geometric mean; signed strain = ln(odd axis / geometric mean of the other two), > 0 prolate",
    );
    let t0 = Instant::now();
    let bodies = ["ball", "cube"];
    let meshes: Vec<TetMesh> = bodies
        .iter()
        .map(|b| body_mesh(b, edge))
        .collect::<anyhow::Result<_>>()?;
    let mus: Vec<f64> = meshes
        .par_iter()
        .map(|m| -> anyhow::Result<f64> {
            let mm = measure_moduli(m, Material::paper(0.0), c, MU_STRAIN, 1e-10)?;
            if mm.runs.iter().any(|r| !r.converged) {
                return Err(anyhow!("a μ calibration relaxation did not converge"));
            }
            Ok(mm.mu_spheroid)
        })
        .collect::<anyhow::Result<_>>()?;
    let jobs: Vec<(usize, f64)> = (0..bodies.len())
        .flat_map(|b| alphas.iter().map(move |&a| (b, a)))
        .collect();
    let pb = ctx.progress(jobs.len() as u64, "sweeps");
    let runs: Vec<BodyRun> = jobs
        .par_iter()
        .map(|&(b, a)| {
            let r = body_run(bodies[b], &meshes[b], mus[b], a, &opts);
            pb.inc(1);
            r
        })
        .collect::<anyhow::Result<_>>()?;
    pb.finish_and_clear();
    ctx.param("seconds", t0.elapsed().as_secs_f64());
    let summary: Vec<serde_json::Value> = runs
        .iter()
        .map(|r| {
            json!({
                "body": r.body, "alpha_m": r.alpha_m, "vertices": r.vertices, "mu": r.mu,
                "fold_lambda_m": r.fold, "fold_gamma_r_abs": r.fold_gamma_r_abs,
                "strain_before": r.strain_before, "strain_after": r.strain_after,
                "selected": r.selected, "all_converged": r.all_converged, "seconds": r.seconds,
                "max_pre_fold_strain": r.steps.iter()
                    .take_while(|s| r.fold.is_none_or(|(a, _)| s.lambda_m >= a))
                    .map(|s| s.signed_strain.abs()).fold(0.0, f64::max),
            })
        })
        .collect();
    ctx.data("summary", &summary);
    ctx.data("runs", &runs);

    // Pictures: strain against |γ̃_R| per body and α_m; the lowest eigenvalue; the fold against
    // α_m with the jump.
    let alpha_color = |a: f64| plot::viridis(a / 0.45);
    let mut strain = Chart::new(
        "a  shape against activity",
        Axis::lin("|γ̃_R| = |γ|/(μR)"),
        Axis::lin("signed strain (> 0 prolate)"),
    );
    let mut eig = Chart::new(
        "b  softening",
        Axis::lin("|γ̃_R| = |γ|/(μR)"),
        Axis::log("lowest eigenvalue of the reduced Hessian"),
    );
    for r in &runs {
        let pts: Vec<(f64, f64)> = r
            .steps
            .iter()
            .filter(|s| s.converged)
            .map(|s| (s.gamma_r_abs, s.signed_strain))
            .collect();
        let label = format!("{} α_m = {}", r.body, r.alpha_m);
        let col = alpha_color(r.alpha_m);
        let mut s = if r.body == "ball" {
            Series::line(&label, pts, col)
        } else {
            Series::dashed(&label, pts, col)
        };
        s.style = if r.body == "ball" {
            plot::Style::LinePoints
        } else {
            plot::Style::Dashed
        };
        strain = strain.with(s);
        let e: Vec<(f64, f64)> = r
            .steps
            .iter()
            .filter_map(|s| {
                s.lowest_eigenvalue
                    .filter(|&v| v > 0.0 && s.converged)
                    .map(|v| (s.gamma_r_abs, v))
            })
            .collect();
        let mut es = if r.body == "ball" {
            Series::line(&label, e, col)
        } else {
            Series::dashed(&label, e, col)
        };
        es.label = None;
        eig = eig.with(es);
    }
    strain.legend = Legend::Outside;
    eig.legend = Legend::None;
    let mut folds = Chart::new(
        "c  first snap-through",
        Axis::lin("α_m").range(-0.02, 0.45),
        Axis::lin("|γ̃_R| at the fold"),
    );
    let mut jumps = Chart::new(
        "d  jump across it",
        Axis::lin("α_m").range(-0.02, 0.45),
        Axis::lin("signed strain before → after"),
    );
    for (i, body) in bodies.iter().enumerate() {
        let mine: Vec<&BodyRun> = runs.iter().filter(|r| r.body == *body).collect();
        let pts: Vec<(f64, f64)> = mine
            .iter()
            .filter_map(|r| r.fold_gamma_r_abs.map(|g| (r.alpha_m, g)))
            .collect();
        let mut s = Series::line(body, pts, color(i));
        s.style = plot::Style::LinePoints;
        folds = folds.with(s);
        let before: Vec<(f64, f64)> = mine
            .iter()
            .filter_map(|r| r.strain_before.map(|v| (r.alpha_m, v)))
            .collect();
        let after: Vec<(f64, f64)> = mine
            .iter()
            .filter_map(|r| r.strain_after.map(|v| (r.alpha_m, v)))
            .collect();
        jumps = jumps
            .with(Series::dashed(&format!("{body} before"), before, color(i)))
            .with({
                let mut s = Series::line(&format!("{body} after"), after, color(i));
                s.style = plot::Style::LinePoints;
                s
            });
    }
    jumps.legend = Legend::Outside;
    plot::save(ctx, "", 2, 2, &[strain, eig, folds, jumps])?;
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Cone sharpening

/// The cone: height 6 and base radius 1 (the proportions of the authors' cone runs,
/// EnergyMinimizationScriptCone.py: height 6, radii 1 and 0.1, whose top face is below the mesh
/// spacing; here the tip is a point, so that Z and R are measured from it), base pinned.
const CONE_HALF_HEIGHT: f64 = 3.0;
const CONE_RADIUS: f64 = 1.0;
/// Slope θ = ρ/z of the cone (the paper's "angle θ" for a slender cone).
const CONE_SLOPE: f64 = CONE_RADIUS / (2.0 * CONE_HALF_HEIGHT);
/// Slices with undeformed depth z below the tip up to this enter the exponent fit (the upper
/// third of the cone, where the slices are thinnest).
const FIT_DEPTH: f64 = 2.0;

/// One slice of the lateral surface, by undeformed depth z below the tip.
#[derive(Clone, Debug, Serialize)]
struct Slice {
    /// Undeformed depth of the slice's centre below the tip, and its radius ρ = θz.
    z: f64,
    rho: f64,
    /// Deformed depth below the deformed tip Z and mean distance from the axis R of its
    /// vertices.
    depth: f64,
    r: f64,
    /// Axial stretch dZ/dz from the neighbouring slices (central difference).
    stretch: Option<f64>,
    /// The slice model at the same z (elastocap_shape::Cone, neo-Hookean convention): the
    /// stretch λ(z) (Eq. CylinderStretch), R(z) (Eq. rhointermsofz) and Z(z) (Eq. Zintermsofz).
    model_stretch: f64,
    model_r: f64,
    model_depth: f64,
}

/// The profile at one activity.
#[derive(Clone, Debug, Serialize)]
struct Profile {
    lambda_m: f64,
    gamma: f64,
    /// Elastocapillary length l_γ = |γ|/μ.
    l_gamma: f64,
    /// c·l_γ/θ: the depth below which the model's slices are thin cylinders (λ ≫ 1).
    tip_length: f64,
    converged: bool,
    inverted_cells: usize,
    /// Height of the tip (its undeformed height is 3).
    tip_height: f64,
    slices: Vec<Slice>,
    /// Least-squares slope of ln Z against ln R over the slices with z ≤ FIT_DEPTH, simulation
    /// and slice model at the same z, and the model's exponent over the same window of R
    /// (`Cone::fit_cusp`, 20 log-spaced samples).
    exponent: Option<f64>,
    model_exponent: Option<f64>,
    model_window_exponent: Option<f64>,
    /// The window of R of the fit.
    window: Option<(f64, f64)>,
}

fn fit_slope(pts: &[(f64, f64)]) -> Option<f64> {
    let pts: Vec<(f64, f64)> = pts
        .iter()
        .filter(|(a, b)| *a > 0.0 && *b > 0.0)
        .map(|&(a, b)| (a.ln(), b.ln()))
        .collect();
    if pts.len() < 3 {
        return None;
    }
    let n = pts.len() as f64;
    let (mx, my) = (
        pts.iter().map(|p| p.0).sum::<f64>() / n,
        pts.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

/// The vertices of the cone's rest mesh by role.
struct ConeParts {
    base: Vec<usize>,
    lateral: Vec<usize>,
    tip: usize,
}

fn cone_parts(mesh: &TetMesh) -> anyhow::Result<ConeParts> {
    let topo = mesh.topology()?;
    let h = CONE_HALF_HEIGHT;
    let eps = 1e-9;
    let base = (0..mesh.vertices.len())
        .filter(|&v| mesh.vertices[v][1] <= -h + eps)
        .collect();
    let tip = (0..mesh.vertices.len())
        .max_by(|&a, &b| mesh.vertices[a][1].total_cmp(&mesh.vertices[b][1]))
        .ok_or_else(|| anyhow!("empty cone mesh"))?;
    if (mesh.vertices[tip][1] - h).abs() > 1e-6 {
        return Err(anyhow!(
            "the cone mesh has no vertex at its tip (highest at y = {})",
            mesh.vertices[tip][1]
        ));
    }
    let lateral = topo
        .boundary_vertices
        .iter()
        .copied()
        .filter(|&v| v != tip && mesh.vertices[v][1] > -h + eps)
        .collect();
    Ok(ConeParts { base, lateral, tip })
}

fn profile(
    mesh: &TetMesh,
    parts: &ConeParts,
    x: &[f64],
    slice_width: f64,
    gamma: f64,
    mu: f64,
    rec: &StepRecord,
) -> anyhow::Result<Profile> {
    let h = CONE_HALF_HEIGHT;
    let nslices = ((2.0 * h) / slice_width).round().max(1.0) as usize;
    let width = 2.0 * h / nslices as f64;
    let tip_height = x[3 * parts.tip + 1];
    let mut acc = vec![(0.0, 0.0, 0usize); nslices];
    for &v in &parts.lateral {
        let z0 = h - mesh.vertices[v][1];
        let k = ((z0 / width) as usize).min(nslices - 1);
        let p = &x[3 * v..3 * v + 3];
        acc[k].0 += tip_height - p[1];
        acc[k].1 += p[0].hypot(p[2]);
        acc[k].2 += 1;
    }
    let l_gamma = gamma.abs() / mu;
    let cone = Cone {
        theta: CONE_SLOPE,
        l_gamma,
        convention: CylinderConvention::NeoHookean,
    };
    let mut slices = Vec::new();
    for (k, &(sz, sr, n)) in acc.iter().enumerate() {
        if n == 0 {
            continue;
        }
        let z = (k as f64 + 0.5) * width;
        let m = cone.profile(&[z], DEFAULT_ORDER)?;
        let Some(m) = m.first() else {
            return Err(anyhow!("empty cone profile"));
        };
        slices.push(Slice {
            z,
            rho: CONE_SLOPE * z,
            depth: sz / n as f64,
            r: sr / n as f64,
            stretch: None,
            model_stretch: cone.stretch(z)?,
            model_r: m.radius,
            model_depth: m.height,
        });
    }
    for i in 1..slices.len().saturating_sub(1) {
        let (a, b) = (&slices[i - 1], &slices[i + 1]);
        slices[i].stretch = Some((b.depth - a.depth) / (b.z - a.z));
    }
    let upper: Vec<&Slice> = slices.iter().filter(|s| s.z <= FIT_DEPTH).collect();
    let exponent = fit_slope(&upper.iter().map(|s| (s.r, s.depth)).collect::<Vec<_>>());
    let model_exponent = fit_slope(
        &upper
            .iter()
            .map(|s| (s.model_r, s.model_depth))
            .collect::<Vec<_>>(),
    );
    let window = (upper.len() >= 3).then(|| {
        let lo = upper.iter().map(|s| s.r).fold(f64::MAX, f64::min);
        let hi = upper.iter().map(|s| s.r).fold(0.0, f64::max);
        (lo, hi)
    });
    let model_window_exponent = match window {
        Some((lo, hi)) if l_gamma > 0.0 && lo > 0.0 && hi > lo => {
            Some(cone.fit_cusp(lo, hi, 20, DEFAULT_ORDER)?.exponent)
        }
        _ => None,
    };
    Ok(Profile {
        lambda_m: rec.lambda_m,
        gamma,
        l_gamma,
        tip_length: cone.tip_length(),
        converged: rec.report.converged,
        inverted_cells: rec.inverted_cells,
        tip_height,
        slices,
        exponent,
        model_exponent,
        model_window_exponent,
        window,
    })
}

fn cone_sharpening(ctx: &mut Ctx) -> anyhow::Result<()> {
    let edge = if ctx.quick { 0.4 } else { 0.15 };
    let solid = Solid::Cone {
        half_height: CONE_HALF_HEIGHT,
        radius: CONE_RADIUS,
    };
    let t0 = Instant::now();
    let mesh = mesh_solid(&solid, edge, SEED)?;
    let parts = cone_parts(&mesh)?;
    let c = conventions();
    let material = Material::paper(0.0);
    let mm = measure_moduli(&mesh, material, c, MU_STRAIN, 1e-10)?;
    if mm.runs.iter().any(|r| !r.converged) {
        return Err(anyhow!("a μ calibration relaxation did not converge"));
    }
    let mu = mm.mu_spheroid;
    let step = if ctx.quick { 0.1 } else { 0.05 };
    let mut opts = SweepOptions {
        from: 1.0,
        to: if ctx.quick { 0.7 } else { 0.5 },
        step,
        min_step: step / 16.0,
        ..Default::default()
    };
    opts.newton.fixed = parts
        .base
        .iter()
        .flat_map(|&v| [3 * v, 3 * v + 1, 3 * v + 2])
        .collect();
    ctx.seed(SEED);
    ctx.param(
        "cone",
        json!({"height": 2.0 * CONE_HALF_HEIGHT, "base_radius": CONE_RADIUS, "slope": CONE_SLOPE,
               "edge": edge, "vertices": mesh.vertices.len(),
               "pinned_base_vertices": parts.base.len(), "lateral_vertices": parts.lateral.len()}),
    );
    ctx.param(
        "material",
        json!({"k_m": material.k_m, "alpha_m": material.alpha_m, "kappa_m": material.kappa_m,
               "b_m": material.b_m}),
    );
    ctx.param("conventions", conventions_json(&c));
    ctx.param(
        "sweep",
        json!({"from": opts.from, "to": opts.to, "step": opts.step,
               "gradient_tol": opts.newton.gradient_tol}),
    );
    ctx.param("mu_measured", mu);
    ctx.param(
        "slice model",
        "elastocap_shape::Cone (Eqs. CylinderStretch, Zintermsofz, rhointermsofz) in the neo-Hookean convention (docs/paper-corrections.md), θ = 1/6, l_γ = |γ|/μ with γ the network's surface stress and μ the cone's measured μ; no fitted parameter",
    );
    let slice_width = 2.0 * edge;
    ctx.param("slice_width", slice_width);
    let mut profiles = Vec::new();
    let mut err = None;
    let mut model = Model::new(&mesh, material, c, opts.from)?;
    let mut x = model.rest_positions().to_vec();
    let pb = ctx.progress(opts.grid().len() as u64, "cone sweep");
    let mut probe = Model::new(&mesh, material, c, opts.from)?;
    let records = sweep(&mut model, &mut x, &opts, |r, xs| {
        pb.inc(1);
        let mut one = || -> anyhow::Result<Profile> {
            probe.set_lambda_m(r.lambda_m)?;
            let gamma = model_surface_stress(&probe);
            profile(&mesh, &parts, xs, slice_width, gamma, mu, r)
        };
        match one() {
            Ok(p) => profiles.push(p),
            Err(e) => err = Some(e),
        }
        Ok(())
    })?;
    pb.finish_and_clear();
    if let Some(e) = err {
        return Err(e);
    }
    ctx.param("seconds", t0.elapsed().as_secs_f64());
    let summary: Vec<serde_json::Value> = profiles
        .iter()
        .map(|p| {
            json!({"lambda_m": p.lambda_m, "gamma": p.gamma, "l_gamma": p.l_gamma,
                   "tip_length": p.tip_length, "converged": p.converged,
                   "inverted_cells": p.inverted_cells, "tip_height": p.tip_height,
                   "exponent": p.exponent, "model_exponent": p.model_exponent,
                   "model_window_exponent": p.model_window_exponent, "window": p.window})
        })
        .collect();
    ctx.data("summary", &summary);
    ctx.data("all_converged", records.iter().all(|r| r.report.converged));
    ctx.data("profiles", &profiles);

    // a: profile (R, −Z); b: stretch against z; c: ln Z against ln R.
    let mut prof = Chart::new(
        "a  profile: simulation (points), slice model (lines)",
        Axis::lin("distance from the axis R"),
        Axis::lin("depth below the tip −Z"),
    );
    let mut stretch = Chart::new(
        "b  axial stretch of each slice",
        Axis::log("undeformed depth below the tip z"),
        Axis::log("stretch dZ/dz"),
    );
    let mut cusp = Chart::new(
        "c  Z against R (Eq. cusp)",
        Axis::log("deformed radius R"),
        Axis::log("depth below the tip Z"),
    );
    let n = profiles.len().max(2) as f64;
    for (i, p) in profiles.iter().enumerate() {
        let col = plot::viridis(i as f64 / (n - 1.0));
        let label = format!("λ_m = {:.2}", p.lambda_m);
        let near: Vec<&Slice> = p.slices.iter().filter(|s| s.z <= 2.0 * FIT_DEPTH).collect();
        prof = prof
            .with(Series::points(
                &label,
                near.iter().map(|s| (s.r, -s.depth)).collect(),
                col,
            ))
            .with(
                Series::line(
                    &label,
                    near.iter().map(|s| (s.model_r, -s.model_depth)).collect(),
                    col,
                )
                .unlabelled(),
            );
        stretch = stretch
            .with(
                Series::points(
                    &label,
                    p.slices
                        .iter()
                        .filter_map(|s| s.stretch.filter(|&v| v > 0.0).map(|v| (s.z, v)))
                        .collect(),
                    col,
                )
                .unlabelled(),
            )
            .with(
                Series::line(
                    &label,
                    p.slices.iter().map(|s| (s.z, s.model_stretch)).collect(),
                    col,
                )
                .unlabelled(),
            );
        cusp = cusp
            .with(
                Series::points(
                    &label,
                    near.iter()
                        .filter(|s| s.depth > 0.0 && s.r > 0.0)
                        .map(|s| (s.r, s.depth))
                        .collect(),
                    col,
                )
                .unlabelled(),
            )
            .with(
                Series::line(
                    &label,
                    near.iter()
                        .filter(|s| s.model_depth > 0.0 && s.model_r > 0.0)
                        .map(|s| (s.model_r, s.model_depth))
                        .collect(),
                    col,
                )
                .unlabelled(),
            );
    }
    // Guides through (0.1, 0.6): slope 1 (the undeformed cone, Z = R/θ) and 1/4 (Eq. cusp).
    cusp = cusp
        .with(Series::dashed(
            "slope 1 (undeformed cone)",
            vec![(0.05, 0.3), (0.5, 3.0)],
            RGBColor(120, 120, 120),
        ))
        .with(Series::dashed(
            "slope 1/4 (Eq. cusp)",
            vec![(0.05, 0.6), (0.5, 0.6 * 10f64.powf(0.25))],
            RGBColor(170, 0, 0),
        ));
    prof.legend = Legend::Outside;
    stretch.legend = Legend::None;
    cusp.legend = Legend::LowerRight;
    plot::save(ctx, "", 1, 3, &[prof, stretch, cusp])?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cube_mesh_is_a_spherical_top_and_a_stretch_is_seen_with_its_sign() {
        // A cube's gyration tensor is isotropic (its vertices fill it with cubic symmetry up to
        // the disorder of the mesh), so the strain at rest is small; a volume-preserving
        // stretch along y by 1.2 gives ln(1.2^{3/2}) = 0.2735 exactly for an isotropic cloud.
        let mesh = body_mesh("cube", 0.3).unwrap();
        let x: Vec<f64> = mesh.vertices.iter().flatten().copied().collect();
        let s0 = signed_strain(gyration_axes(&x).unwrap());
        assert!(s0.abs() < 0.03, "rest strain {s0}");
        let l: f64 = 1.2;
        let stretch = |x: &[f64], l: f64| -> Vec<f64> {
            x.chunks_exact(3)
                .flat_map(|p| [p[0] / l.sqrt(), p[1] * l, p[2] / l.sqrt()])
                .collect()
        };
        let sp = signed_strain(gyration_axes(&stretch(&x, l)).unwrap());
        assert!((sp - 1.5 * l.ln()).abs() < 0.03, "prolate {sp}");
        let so = signed_strain(gyration_axes(&stretch(&x, 1.0 / l)).unwrap());
        assert!((so + 1.5 * l.ln()).abs() < 0.03, "oblate {so}");
    }

    #[test]
    fn slope_fit_recovers_a_power_law_and_refuses_too_few_points() {
        let pts: Vec<(f64, f64)> = (1..=10)
            .map(|i| {
                let r = 0.01 * i as f64;
                (r, 3.0 * r.powf(0.25))
            })
            .collect();
        assert!((fit_slope(&pts).unwrap() - 0.25).abs() < 1e-12);
        assert_eq!(fit_slope(&pts[..2]), None);
    }

    #[test]
    fn cone_parts_find_the_tip_the_pinned_base_and_the_lateral_surface() {
        let mesh = mesh_solid(
            &Solid::Cone {
                half_height: CONE_HALF_HEIGHT,
                radius: CONE_RADIUS,
            },
            0.5,
            SEED,
        )
        .unwrap();
        let parts = cone_parts(&mesh).unwrap();
        assert_eq!(mesh.vertices[parts.tip][1], CONE_HALF_HEIGHT);
        assert!(!parts.base.is_empty());
        for &v in &parts.lateral {
            let p = mesh.vertices[v];
            let rho = CONE_SLOPE * (CONE_HALF_HEIGHT - p[1]);
            assert!(
                (p[0].hypot(p[2]) - rho).abs() < 1e-9,
                "vertex {v} off the cone"
            );
        }
    }
}
