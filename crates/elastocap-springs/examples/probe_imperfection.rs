//! Diagnostic probe: imperfection sensitivity of the ball's first transition
//! (`elastocap_springs::imperfection`). The rest mesh of the continuum-limit study's
//! paper-spacing ball is stretched into a spheroid (z by 1 + ε, x and y by (1 + ε)^{-1/2}), so
//! the reference body itself leans prolate (ε > 0) or oblate (ε < 0), and the study's sweep is
//! followed to λ_m = 0.38 at each ε with the μ of the undeformed ball. Per ε it prints the
//! static linear zero of the imperfect ball (`spectrum::static_l2_threshold`), a Southwell
//! estimate of the critical |γ̃_R| from the path over |γ̃_R| in (1.1, 1.45], the step where the
//! anisotropy ln(a₃/a₁) changes fastest, and the folds the sweep found: a transition that an
//! imperfection triggers moves with ε; one set by the ball's own response does not.
//! `cargo run --release -p elastocap-springs --example probe_imperfection -- [SEED [STEP [ε ...]]] [--steps]`
//! (defaults: seed 1, step 0.005, ε = ±0.04, ±0.02, ±0.01, 0; `--steps`: every step as well).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // an example stops at its first failure
use elastocap_springs::imperfection::{imperfect_sweep, spheroidal_imperfection};
use elastocap_springs::measure::measure_moduli;
use elastocap_springs::spectrum::static_l2_threshold;
use elastocap_springs::transition::{LimitOptions, gyration_axes, scaled_material, signed_strain};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let verbose = args.iter().any(|a| a == "--steps");
    args.retain(|a| a != "--steps");
    let window = (1.1, 1.45);
    let seed: u64 = args.first().map(|s| s.parse()).transpose()?.unwrap_or(1);
    let step: f64 = args.get(1).map(|s| s.parse()).transpose()?.unwrap_or(0.005);
    let mut eps: Vec<f64> = args
        .iter()
        .skip(2)
        .map(|s| s.parse())
        .collect::<Result<_, _>>()?;
    if eps.is_empty() {
        eps = vec![-0.04, -0.02, -0.01, 0.0, 0.01, 0.02, 0.04];
    }
    let edge = LimitOptions::paper_edge()?;
    let mut lo = LimitOptions::paper(vec![edge])?;
    lo.sweep.step = step;
    lo.sweep.min_step = step / 4.0;
    lo.sweep.to = 0.38;
    let mesh = elastocap_mesh::ball(1.0, edge, seed)?;
    let mat = scaled_material(edge, lo.edge0, lo.alpha_m);
    let mu =
        measure_moduli(&mesh, mat, lo.conventions, lo.mu_strain, lo.mu_gradient_tol)?.mu_spheroid;
    let rest: Vec<f64> = mesh.vertices.iter().flatten().copied().collect();
    let s0 = signed_strain(gyration_axes(&rest)?);
    println!(
        "seed {seed}: {} vertices, μ {mu:.4}, rest gyration strain {s0:+.5}, sweep step {step}",
        mesh.vertices.len()
    );
    for &e in &eps {
        let m = spheroidal_imperfection(&mesh, e)?;
        let g0 = static_l2_threshold(&m, mat, lo.conventions, lo.mu_gradient_tol)?.abs() / mu;
        let t0 = std::time::Instant::now();
        let path = imperfect_sweep(&mesh, e, mat, lo.conventions, mu, &lo.sweep)?;
        if verbose {
            for p in &path.points {
                println!(
                    "    λm {:.5} |γ̃_R| {:.4} anisotropy {:.4} fold {}",
                    p.lambda_m, p.gamma_r_abs, p.anisotropy, p.fold
                );
            }
        }
        let folds: Vec<(f64, f64)> = path
            .folds()
            .iter()
            .map(|&(a, b)| ((a * 1e3).round() / 1e3, (b * 1e3).round() / 1e3))
            .collect();
        println!(
            "ε {e:+.4}: static zero {g0:.4}, rest anisotropy {:.4}, Southwell γ_c on ({}, {}] {:.4}, steepest {}, folds {folds:?}, all converged {} ({:.1} s)",
            path.rest_anisotropy,
            window.0,
            window.1,
            path.southwell(window.0, window.1).unwrap_or(f64::NAN),
            path.fastest_change()
                .map_or("none".into(), |(p, q)| format!(
                    "|γ̃_R| {:.3} → {:.3} anisotropy {:.3} → {:.3}",
                    p.gamma_r_abs, q.gamma_r_abs, p.anisotropy, q.anisotropy
                )),
            path.all_ok,
            t0.elapsed().as_secs_f64()
        );
    }
    Ok(())
}
