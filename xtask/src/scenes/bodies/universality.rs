//! `universality`: a cube of the ball's volume against the ball (see the [parent](super)).

use super::{
    BodyRun, MU_STRAIN, QUICK_EDGE, SEED, VERTICES, body_mesh, body_run, conventions,
    conventions_json,
};
use crate::ctx::Ctx;
use crate::plot::{self, Axis, Chart, Legend, Series, color};
use anyhow::anyhow;
use elastocap_mesh::{Solid, TetMesh, edge_for_vertices};
use elastocap_springs::Material;
use elastocap_springs::measure::measure_moduli;
use elastocap_springs::sweep::SweepOptions;
use rayon::prelude::*;
use serde_json::json;
use std::time::Instant;

/// The stiffer volume penalty of the comparison runs: ten times the paper's B_m.
const B_M_STIFF: f64 = 5e5;

// Universality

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
        // A step that does not converge is halved twice, not four times: past the cube's
        // transition every relaxation fails, each failing one costs the full iteration budget.
        min_step: step / 4.0,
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
            let r = body_run(bodies[b], &meshes[b], mus[b], Material::paper(a), &opts);
            pb.inc(1);
            r
        })
        .collect::<anyhow::Result<_>>()?;
    pb.finish_and_clear();

    // The same bodies with a ten times stiffer volume penalty (closer to the incompressible
    // continuum): at the paper's B_m the cube's sharpening edges invert cells past its
    // transition; here every relaxation converges. μ is measured again at this B_m.
    let stiff_alphas: &[f64] = if ctx.quick { &[0.4] } else { &[0.0, 0.4] };
    let stiff = |a: f64| Material {
        b_m: B_M_STIFF,
        ..Material::paper(a)
    };
    let mus_stiff: Vec<f64> = meshes
        .par_iter()
        .map(|m| -> anyhow::Result<f64> {
            let mm = measure_moduli(m, stiff(0.0), c, MU_STRAIN, 1e-10)?;
            if mm.runs.iter().any(|r| !r.converged) {
                return Err(anyhow!(
                    "a μ calibration relaxation did not converge (stiff bulk)"
                ));
            }
            Ok(mm.mu_spheroid)
        })
        .collect::<anyhow::Result<_>>()?;
    let stiff_jobs: Vec<(usize, f64)> = (0..bodies.len())
        .flat_map(|b| stiff_alphas.iter().map(move |&a| (b, a)))
        .collect();
    let pb = ctx.progress(stiff_jobs.len() as u64, "sweeps, stiff bulk");
    let stiff_runs: Vec<BodyRun> = stiff_jobs
        .par_iter()
        .map(|&(b, a)| {
            let r = body_run(bodies[b], &meshes[b], mus_stiff[b], stiff(a), &opts);
            pb.inc(1);
            r
        })
        .collect::<anyhow::Result<_>>()?;
    pb.finish_and_clear();
    ctx.param("seconds", t0.elapsed().as_secs_f64());
    let summarise = |runs: &[BodyRun]| -> Vec<serde_json::Value> {
        runs.iter()
            .map(|r| {
                json!({
                    "body": r.body, "alpha_m": r.alpha_m, "vertices": r.vertices, "mu": r.mu,
                    "transition_lambda_m": r.transition,
                    "transition_gamma_r_abs": r.transition_gamma_r_abs,
                    "snap_through": r.snap_through,
                    "strain_before": r.strain_before, "strain_after": r.strain_after,
                    "selected": r.selected, "stopped_unconverged": r.stopped_unconverged,
                    "max_inverted_cells": r.steps.iter().map(|s| s.inverted_cells).max(),
                    "seconds": r.seconds,
                })
            })
            .collect()
    };
    ctx.data("summary", summarise(&runs));
    ctx.data("runs", &runs);
    ctx.data(
        "stiff_bulk",
        json!({"b_m": B_M_STIFF, "mu": mus_stiff, "summary": summarise(&stiff_runs), "runs": &stiff_runs}),
    );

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
    for (i, body) in bodies.iter().enumerate() {
        let pts: Vec<(f64, f64)> = stiff_runs
            .iter()
            .filter(|r| r.body == *body)
            .filter_map(|r| r.transition_gamma_r_abs.map(|g| (r.alpha_m, g)))
            .collect();
        folds = folds.with(Series::dashed(
            &format!("{body}, B_m = {B_M_STIFF:.0e}"),
            pts,
            color(i),
        ));
        // The branch the stiffer penalty selects (it swaps between the bodies).
        let after: Vec<(f64, f64)> = stiff_runs
            .iter()
            .filter(|r| r.body == *body)
            .filter_map(|r| r.strain_after.map(|v| (r.alpha_m, v)))
            .collect();
        jumps = jumps.with(Series::points(
            &format!("{body} after, B_m = {B_M_STIFF:.0e}"),
            after,
            color(i),
        ));
    }
    jumps.legend = Legend::Outside;
    // Both bodies' lines span the full width at the top and bottom of the panel.
    folds.legend = Legend::Outside;
    plot::save(ctx, "", 2, 2, &[strain, eig, folds, jumps])?;
    Ok(())
}
