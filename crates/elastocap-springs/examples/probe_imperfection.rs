//! Diagnostic probe: imperfection sensitivity of the ball's first transition. The rest mesh of
//! the continuum-limit study's paper-spacing ball is stretched into a spheroid of axis ratio
//! (1 + ε)^{3/2} (z by 1 + ε, x and y by (1 + ε)^{-1/2}: volume kept), which makes the reference
//! body itself slightly prolate (ε > 0) or oblate (ε < 0), and the study's sweep is run to the
//! first transition at each ε, with the μ of the undeformed ball. An l = 2 instability with a
//! cubic term (no up-down symmetry between prolate and oblate) folds early in proportion to
//! √|ε| on one side (Koiter's asymmetric law) and is smooth on the other; the printed rows say
//! which, and where the ball's own disorder sits.
//! Per ε it prints the static linear zero of the imperfect ball (`spectrum::static_l2_threshold`),
//! a Southwell estimate of the critical |γ̃_R| from the pre-transition path (the slope of δ/|γ̃_R|
//! against δ, δ the growth of the anisotropy ln(a₃/a₁) of the gyration axes, over |γ̃_R| in
//! (1.1, 1.45]), the step where the anisotropy changes fastest, and the folds the sweep found.
//! `cargo run --release -p elastocap-springs --example probe_imperfection -- [SEED [STEP [ε ...]]] [--steps]`
//! (`--steps`: every step as well).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // an example stops at its first failure
use elastocap_springs::measure::measure_moduli;
use elastocap_springs::spectrum::static_l2_threshold;
use elastocap_springs::transition::{
    LimitOptions, gyration_axes, poly_fit, scaled_material, signed_strain,
};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let verbose = args.iter().any(|a| a == "--steps");
    args.retain(|a| a != "--steps");
    let window = (1.1, 1.45);
    let seed: u64 = args.first().map(|s| s.parse()).transpose()?.unwrap_or(1);
    let step: f64 = args.get(1).map(|s| s.parse()).transpose()?.unwrap_or(0.025);
    let mut eps: Vec<f64> = args
        .iter()
        .skip(2)
        .map(|s| s.parse())
        .collect::<Result<_, _>>()?;
    if eps.is_empty() {
        eps = vec![-0.04, -0.02, -0.01, -0.005, 0.0, 0.005, 0.01, 0.02, 0.04];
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
        let mut m = mesh.clone();
        let t = (1.0 + e).powf(-0.5);
        for v in &mut m.vertices {
            v[0] *= t;
            v[1] *= t;
            v[2] *= 1.0 + e;
        }
        let g0 = static_l2_threshold(&m, mat, lo.conventions, lo.mu_gradient_tol)?.abs() / mu;
        let mut model = elastocap_springs::Model::new(&m, mat, lo.conventions, 1.0)?;
        let mut x = model.rest_positions().to_vec();
        let t0 = std::time::Instant::now();
        // (|γ̃_R|, anisotropy ln(a₃/a₁) of the gyration axes, a fold in the step)
        let mut path: Vec<(f64, f64, bool)> = Vec::new();
        elastocap_springs::sweep::sweep(&mut model, &mut x, &lo.sweep, |r, xs| {
            let a = gyration_axes(xs)?;
            let g = r.gamma_stress.abs() / mu;
            let an = (a[2] / a[0]).ln();
            if verbose {
                println!(
                    "    λm {:.5} |γ̃_R| {g:.4} axes {:.4} {:.4} {:.4} strain {:+.4} λ_min {:.3e} fold {:?} conv {} inv {}",
                    r.lambda_m,
                    a[0],
                    a[1],
                    a[2],
                    signed_strain(a),
                    r.report.lowest_eigenvalue.unwrap_or(f64::NAN),
                    r.fold,
                    r.report.converged,
                    r.inverted_cells
                );
            }
            if !r.report.converged {
                return Err(elastocap_springs::Error::InvalidParameter {
                    name: "converged",
                    value: r.lambda_m,
                    allowed: "a relaxation that converges",
                });
            }
            path.push((g, an, r.fold.is_some() || r.snap_through));
            Ok(())
        })?;
        // Southwell: the growth δ of the anisotropy over its rest value obeys δ/γ = (δ + δ₀)/γ_c
        // near a linear instability at γ_c, so the slope of δ/γ against δ is 1/γ_c.
        let a0 = path[0].1;
        let sw: Vec<(f64, f64)> = path
            .iter()
            .filter(|p| p.0 > window.0 && p.0 <= window.1)
            .map(|p| (p.1 - a0, (p.1 - a0) / p.0))
            .collect();
        let southwell = poly_fit(&sw, 1).map(|(c, _)| 1.0 / c[1]);
        let steep = (1..path.len())
            .max_by(|&i, &j| {
                let d = |k: usize| (path[k].1 - path[k - 1].1).abs() / (path[k].0 - path[k - 1].0);
                d(i).total_cmp(&d(j))
            })
            .map(|i| (path[i - 1], path[i]));
        let folds: Vec<(f64, f64)> = (1..path.len())
            .filter(|&i| path[i].2)
            .map(|i| {
                (
                    (path[i - 1].0 * 1e3).round() / 1e3,
                    (path[i].0 * 1e3).round() / 1e3,
                )
            })
            .collect();
        println!(
            "ε {e:+.4}: static zero {g0:.4}, rest anisotropy {a0:.4}, Southwell γ_c on ({}, {}] {:.4}, steepest {}, folds {folds:?}, end anisotropy {:.3} ({:.1} s)",
            window.0,
            window.1,
            southwell.unwrap_or(f64::NAN),
            steep.map_or("none".into(), |(p, q)| format!(
                "|γ̃_R| {:.3} → {:.3} anisotropy {:.3} → {:.3}",
                p.0, q.0, p.1, q.1
            )),
            path.last().map_or(f64::NAN, |p| p.1),
            t0.elapsed().as_secs_f64()
        );
    }
    Ok(())
}
