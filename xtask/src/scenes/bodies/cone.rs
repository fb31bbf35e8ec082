//! `cone-sharpening`: a pinned cone of the ball-spring model under activity (see the
//! [parent](super)).

use super::{MU_STRAIN, SEED, conventions, conventions_json, fit_slope};
use crate::ctx::Ctx;
use crate::plot::{self, Axis, Chart, Legend, Series};
use anyhow::anyhow;
use elastocap_mesh::{Solid, TetMesh, mesh_solid};
use elastocap_shape::CylinderConvention;
use elastocap_shape::cylinder::{Cone, DEFAULT_ORDER};
use elastocap_springs::continuum::model_surface_stress;
use elastocap_springs::measure::measure_moduli;
use elastocap_springs::sweep::{StepRecord, SweepOptions, sweep};
use elastocap_springs::{Material, Model};
use plotters::prelude::*;
use serde::Serialize;
use serde_json::json;
use std::time::Instant;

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
/// The finer edge of the full run (about three times the vertices of edge 0.2).
const FINE_EDGE: f64 = 0.14;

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

pub(super) fn cone_sharpening(ctx: &mut Ctx) -> anyhow::Result<()> {
    let edge = if ctx.quick { 0.4 } else { 0.2 };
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
    // With the paper's bending and without it (the paper's cusp argument has no bending); in
    // the full run also at a finer edge with the continuum moduli held (k_m ∝ a³, B_m ∝ a⁻³,
    // κ_m fixed, as in the continuum-limit study), to see whether the thin end thins further.
    let mut runs: Vec<(f64, Material, bool)> = vec![
        (edge, material, false),
        (
            edge,
            Material {
                kappa_m: 0.0,
                ..material
            },
            false,
        ),
    ];
    if !ctx.quick {
        let r = (FINE_EDGE / edge).powi(3);
        runs.push((
            FINE_EDGE,
            Material {
                k_m: material.k_m * r,
                b_m: material.b_m / r,
                ..material
            },
            true,
        ));
    }
    let pb = ctx.progress((runs.len() * opts.grid().len()) as u64, "cone sweeps");
    let mut all = Vec::new();
    let mut charts = Vec::new();
    let letters = [["a", "b", "c"], ["d", "e", "f"], ["g", "h", "i"]];
    for (row, &(e, m, fine)) in runs.iter().enumerate() {
        let (fine_mesh, fine_parts);
        let (mesh_r, parts_r, mu_r) = if fine {
            fine_mesh = mesh_solid(&solid, e, SEED)?;
            fine_parts = cone_parts(&fine_mesh)?;
            let mm = measure_moduli(&fine_mesh, m, c, MU_STRAIN, 1e-10)?;
            if mm.runs.iter().any(|r| !r.converged) {
                return Err(anyhow!(
                    "a μ calibration relaxation did not converge (edge {e})"
                ));
            }
            (&fine_mesh, &fine_parts, mm.mu_spheroid)
        } else {
            (&mesh, &parts, mu)
        };
        let mut o = opts.clone();
        if fine {
            o.newton.fixed = parts_r
                .base
                .iter()
                .flat_map(|&v| [3 * v, 3 * v + 1, 3 * v + 2])
                .collect();
        }
        let (profiles, all_converged) = cone_sweep(mesh_r, parts_r, m, mu_r, &o, 2.0 * e, &pb)?;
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
        all.push(
            json!({"kappa_m": m.kappa_m, "edge": e, "k_m": m.k_m, "b_m": m.b_m,
                        "vertices": mesh_r.vertices.len(), "pinned_base_vertices": parts_r.base.len(),
                        "mu_measured": mu_r,
                        "slice_width": 2.0 * e, "all_converged": all_converged,
                        "summary": summary, "profiles": profiles}),
        );
        let title = if fine {
            format!("κ_m = {}, a = {e}", m.kappa_m)
        } else {
            format!("κ_m = {}", m.kappa_m)
        };
        charts.extend(cone_charts(&profiles, &title, !fine, letters[row]));
    }
    pb.finish_and_clear();
    ctx.param("seconds", t0.elapsed().as_secs_f64());
    ctx.data("runs", &all);
    plot::save(ctx, "", runs.len(), 3, &charts)?;
    Ok(())
}

/// The sweep of the pinned cone with the profile at every accepted step.
fn cone_sweep(
    mesh: &TetMesh,
    parts: &ConeParts,
    material: Material,
    mu: f64,
    opts: &SweepOptions,
    slice_width: f64,
    pb: &indicatif::ProgressBar,
) -> anyhow::Result<(Vec<Profile>, bool)> {
    let c = conventions();
    let mut profiles = Vec::new();
    let mut err = None;
    let mut model = Model::new(mesh, material, c, opts.from)?;
    let mut x = model.rest_positions().to_vec();
    let mut probe = Model::new(mesh, material, c, opts.from)?;
    let records = sweep(&mut model, &mut x, opts, |r, xs| {
        pb.inc(1);
        let mut one = || -> anyhow::Result<Profile> {
            probe.set_lambda_m(r.lambda_m)?;
            let gamma = model_surface_stress(&probe);
            profile(mesh, parts, xs, slice_width, gamma, mu, r)
        };
        match one() {
            Ok(p) => profiles.push(p),
            Err(e) => err = Some(e),
        }
        Ok(())
    })?;
    if let Some(e) = err {
        return Err(e);
    }
    Ok((profiles, records.iter().all(|r| r.report.converged)))
}

/// The three panels of one sweep: profile, stretch per slice, Z against R.
/// `note`: say in the profile's title that the lines are the slice model (the panels below
/// the first rows repeat the layout, and a longer title would not fit).
fn cone_charts(profiles: &[Profile], title: &str, note: bool, letters: [&str; 3]) -> Vec<Chart> {
    // a: profile (R, −Z); b: stretch against z; c: ln Z against ln R.
    let mut prof = Chart::new(
        &format!(
            "{}  {title}: profile{}",
            letters[0],
            if note { " (lines: slice model)" } else { "" }
        ),
        Axis::lin("distance from the axis R"),
        Axis::lin("depth below the tip −Z"),
    );
    let mut stretch = Chart::new(
        &format!("{}  {title}: stretch per slice", letters[1]),
        Axis::log("undeformed depth below the tip z"),
        Axis::log("stretch dZ/dz"),
    );
    let mut cusp = Chart::new(
        &format!("{}  {title}: Z against R (Eq. cusp)", letters[2]),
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
    vec![prof, stretch, cusp]
}

#[cfg(test)]
mod tests {
    use super::*;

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
