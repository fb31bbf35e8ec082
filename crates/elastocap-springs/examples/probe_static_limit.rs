//! Diagnostic probe: the static linear l = 2 threshold (`spectrum::static_l2_threshold`) of the
//! continuum-limit study's balls, without their sweeps: per (edge, seed) the mesh, its μ
//! calibration and K_2's linear zero, then the linear extrapolation in the mean edge.
//! `cargo run --release -p elastocap-springs --example probe_static_limit -- [EDGE ...]`;
//! with `--track EDGE SEED`, K_2 at every accepted state of that ball's sweep instead.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // an example stops at its first failure
use elastocap_springs::measure::measure_moduli;
use elastocap_springs::spectrum::static_l2_threshold;
use elastocap_springs::transition::{LimitOptions, poly_fit, scaled_material};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let edge0 = LimitOptions::paper_edge()?;
    let args: Vec<String> = std::env::args().collect();
    if args.get(1).map(String::as_str) == Some("--track") {
        let edge: f64 = args.get(2).ok_or("--track EDGE SEED")?.parse()?;
        let seed: u64 = args.get(3).ok_or("--track EDGE SEED")?.parse()?;
        return track(edge, seed);
    }
    let mut edges: Vec<f64> = std::env::args()
        .skip(1)
        .map(|s| s.parse())
        .collect::<Result<_, _>>()?;
    if edges.is_empty() {
        edges = vec![0.35, 0.3, 0.25, edge0, 0.2, 0.15];
    }
    let lo = LimitOptions::paper(edges.clone())?;
    let mut pts = Vec::new();
    for &edge in &edges {
        for &seed in &lo.seeds {
            let t0 = std::time::Instant::now();
            let mesh = elastocap_mesh::ball(1.0, edge, seed)?;
            let mat = scaled_material(edge, lo.edge0, lo.alpha_m);
            let mm = measure_moduli(&mesh, mat, lo.conventions, lo.mu_strain, lo.mu_gradient_tol)?;
            let g = static_l2_threshold(&mesh, mat, lo.conventions, lo.mu_gradient_tol)?;
            let abar = elastocap_springs::Model::new(&mesh, mat, lo.conventions, 1.0)?.edge_mean();
            let v = g.abs() / mm.mu_spheroid;
            pts.push((abar, v));
            println!(
                "edge {edge:.4} seed {seed}: {} vertices, ā {abar:.4}, μ {:.4}, static |γ̃_R| {v:.4} ({:.1} s)",
                mesh.vertices.len(),
                mm.mu_spheroid,
                t0.elapsed().as_secs_f64()
            );
        }
    }
    if let Some((c, se)) = poly_fit(&pts, 1) {
        println!(
            "linear in ā: {:.4} ± {se:.4} at a → 0, slope {:.4}",
            c[0], c[1]
        );
    }
    Ok(())
}

/// K_2 along the sweep of one ball of the study, beside the strain.
fn track(edge: f64, seed: u64) -> Result<(), Box<dyn std::error::Error>> {
    let lo = LimitOptions::paper(vec![edge])?;
    let mesh = elastocap_mesh::ball(1.0, edge, seed)?;
    let mat = scaled_material(edge, lo.edge0, lo.alpha_m);
    let mu =
        measure_moduli(&mesh, mat, lo.conventions, lo.mu_strain, lo.mu_gradient_tol)?.mu_spheroid;
    let g0 = static_l2_threshold(&mesh, mat, lo.conventions, lo.mu_gradient_tol)?;
    println!("μ {mu:.4}, static zero |γ̃_R| {:.4}", g0.abs() / mu);
    let mut model = elastocap_springs::Model::new(&mesh, mat, lo.conventions, 1.0)?;
    let probe = model.clone();
    let mut x = model.rest_positions().to_vec();
    elastocap_springs::sweep::sweep(&mut model, &mut x, &lo.sweep, |r, xs| {
        let mut m = probe.clone();
        m.set_lambda_m(r.lambda_m)?;
        let k = elastocap_springs::spectrum::radial_stiffness(&m, xs, 2).map(|k| k.mean);
        println!(
            "λm {:.3} |γ̃_R| {:.4} K_2 {:?} snap {} conv {}",
            r.lambda_m,
            r.gamma_stress.abs() / mu,
            k.map(|v| (v * 1e4).round() / 1e4)
                .map_err(|e| e.to_string()),
            r.snap_through,
            r.report.converged
        );
        Ok::<_, elastocap_springs::Error>(())
    })?;
    Ok(())
}
