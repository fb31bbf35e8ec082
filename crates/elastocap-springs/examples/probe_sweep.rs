//! Diagnostic probe: one continuation at the paper's parameters, printed step by step.
//! `cargo run --release -p elastocap-springs --example probe_sweep -- [alpha_m] [vertices] [convention]`
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // an example stops at its first failure
use elastocap_mesh::{Solid, ball, edge_for_vertices};
use elastocap_springs::sweep::{SweepOptions, sweep};
use elastocap_springs::{Conventions, Material, Model, SpringConstant};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let alpha: f64 = args.get(1).map(|s| s.parse()).transpose()?.unwrap_or(0.4);
    let nv: usize = args.get(2).map(|s| s.parse()).transpose()?.unwrap_or(661);
    let conv = args.get(3).map(String::as_str).unwrap_or("r2");
    let b_m: f64 = args.get(4).map(|s| s.parse()).transpose()?.unwrap_or(5e4);
    let edge = edge_for_vertices(&Solid::Ball { radius: 1.0 }, nv)?;
    let mesh = ball(1.0, edge, 1)?;
    let conventions = Conventions {
        spring_constant: if conv == "uniform" {
            SpringConstant::Uniform
        } else {
            SpringConstant::RestLengthSquared
        },
        ..Default::default()
    };
    let mut model = Model::new(
        &mesh,
        Material {
            b_m,
            ..Material::paper(alpha)
        },
        conventions,
        1.0,
    )?;
    println!(
        "{} vertices, edge {edge:.4}, mean {:.4}, terms {:?}",
        mesh.vertices.len(),
        model.edge_mean(),
        model.terms()
    );
    let mut x = model.rest_positions().to_vec();
    let opts = SweepOptions::default();
    let t0 = std::time::Instant::now();
    sweep(&mut model, &mut x, &opts, |r, _| {
        let f = r.fit.as_ref().ok();
        println!(
            "λm {:.3} conv {} it {:3} reuse {} fact {} sub {} |g| {:.1e} eig {:?} axes {:?} {} λ {:?} dV {:.2e} inv {} snap {} {:.3}s",
            r.lambda_m,
            r.report.converged,
            r.iterations,
            r.report.reused_factor_steps,
            r.report.factorizations,
            r.substeps,
            r.report.gradient_inf,
            r.report.lowest_eigenvalue.map(|v| format!("{v:.2e}")),
            f.map(|f| f.semi_axes.map(|a| (a * 1000.0).round() / 1000.0)),
            f.map(|f| f.shape.as_str()).unwrap_or("-"),
            r.fitted_lambda().map(|l| (l * 1e4).round() / 1e4),
            r.volume_change,
            r.inverted_cells,
            r.snap_through,
            r.seconds
        );
        Ok(())
    })?;
    println!("total {:.2} s", t0.elapsed().as_secs_f64());
    Ok(())
}
