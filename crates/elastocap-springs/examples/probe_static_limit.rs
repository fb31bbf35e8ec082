//! Diagnostic probe: the static linear l = 2 threshold (`spectrum::static_l2_threshold`) of the
//! continuum-limit study's balls, without their sweeps: per (edge, seed) the mesh, its μ
//! calibration and K_2's linear zero, then the linear extrapolation in the mean edge.
//! `cargo run --release -p elastocap-springs --example probe_static_limit -- [EDGE ...]`
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // an example stops at its first failure
use elastocap_springs::measure::measure_moduli;
use elastocap_springs::spectrum::static_l2_threshold;
use elastocap_springs::transition::{LimitOptions, poly_fit, scaled_material};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let edge0 = LimitOptions::paper_edge()?;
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
        println!("linear in ā: {:.4} ± {se:.4} at a → 0, slope {:.4}", c[0], c[1]);
    }
    Ok(())
}
