//! `universality`: a cube of the ball's volume against the ball (see the [parent](super)).

use super::{
    MU_STRAIN, QUICK_EDGE, SEED, VERTICES, conventions, conventions_json, gyration_axes,
    signed_strain,
};
use crate::ctx::Ctx;
use crate::plot::{self, Axis, Chart, Legend, Series, color};
use anyhow::anyhow;
use elastocap_mesh::{Solid, TetMesh, edge_for_vertices, mesh_solid};
use elastocap_springs::continuum::model_surface_stress;
use elastocap_springs::measure::measure_moduli;
use elastocap_springs::sweep::{SweepOptions, sweep};
use elastocap_springs::{Material, Model};
use rayon::prelude::*;
use serde::Serialize;
use serde_json::json;
use std::time::Instant;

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

/// |signed strain| above which a body has left the spherical top: the transition.
const TRANSITION_STRAIN: f64 = 0.25;
/// Accepted steps followed past the transition (to see where the new branch goes).
const STEPS_PAST: usize = 2;

/// A body's sweep to its first transition.
#[derive(Clone, Debug, Serialize)]
struct BodyRun {
    body: &'static str,
    alpha_m: f64,
    vertices: usize,
    mu: f64,
    steps: Vec<BodyStep>,
    /// λ_m of the last step with |strain| ≤ TRANSITION_STRAIN and of the first beyond it.
    transition: Option<(f64, f64)>,
    /// |γ̃_R| at the transition's midpoint.
    transition_gamma_r_abs: Option<f64>,
    /// The sweep found a fold there (a jump that does not shrink with the step: a
    /// snap-through), not a fast continuous change.
    snap_through: bool,
    /// Signed strain just before and just after the transition.
    strain_before: Option<f64>,
    strain_after: Option<f64>,
    /// "prolate" or "oblate": the shape the transition selects.
    selected: Option<&'static str>,
    /// The sweep stopped after two consecutive relaxations that did not converge.
    stopped_unconverged: bool,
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
    let mut transition = None;
    let mut snap_through = false;
    let mut strain_before = None;
    let mut strain_after = None;
    let mut last: Option<(f64, f64)> = None; // (λ_m, strain) of the last converged step
    let mut past = 0;
    let mut failures = 0;
    let mut stopped_unconverged = false;
    let mut done = false;
    let result = sweep(&mut model, &mut x, opts, |r, xs| {
        let axes = gyration_axes(xs).map_err(|e| elastocap_springs::Error::InvalidInput {
            what: e.to_string(),
        })?;
        let s = signed_strain(axes);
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
        let stop = |what: &str| elastocap_springs::Error::InvalidInput { what: what.into() };
        if !r.report.converged {
            failures += 1;
            if failures >= 2 {
                stopped_unconverged = true;
                return Err(stop("two consecutive relaxations did not converge"));
            }
            return Ok(());
        }
        failures = 0;
        if transition.is_some() {
            past += 1;
        } else if s.abs() > TRANSITION_STRAIN {
            transition = Some((last.map_or(opts.from, |l| l.0), r.lambda_m));
            snap_through = r.fold.is_some() || r.snap_through;
            strain_before = last.map(|l| l.1);
            strain_after = Some(s);
        }
        last = Some((r.lambda_m, s));
        if past >= STEPS_PAST {
            done = true;
            return Err(stop("followed past the transition"));
        }
        Ok(())
    });
    if let Err(e) = result
        && !done
        && !stopped_unconverged
    {
        return Err(e.into());
    }
    let transition_gamma_r_abs = match transition {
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
        steps,
        transition,
        transition_gamma_r_abs,
        snap_through,
        strain_before,
        selected: strain_after.map(|s| if s >= 0.0 { "prolate" } else { "oblate" }),
        strain_after,
        stopped_unconverged,
        seconds: t0.elapsed().as_secs_f64(),
    })
}

pub(super) fn universality(ctx: &mut Ctx) -> anyhow::Result<()> {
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
        json!({"from": opts.from, "to": opts.to, "step": opts.step, "stop": "two accepted steps past the first |strain| > 0.25, or two consecutive unconverged relaxations",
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
                "transition_lambda_m": r.transition,
                "transition_gamma_r_abs": r.transition_gamma_r_abs,
                "snap_through": r.snap_through,
                "strain_before": r.strain_before, "strain_after": r.strain_after,
                "selected": r.selected, "stopped_unconverged": r.stopped_unconverged,
                "seconds": r.seconds,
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
        "c  first transition (|strain| > 0.25)",
        Axis::lin("α_m").range(-0.02, 0.45),
        Axis::lin("|γ̃_R| at the transition"),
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
            .filter_map(|r| r.transition_gamma_r_abs.map(|g| (r.alpha_m, g)))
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
}
