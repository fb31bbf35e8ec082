//! Diagnostic probe: cost of one energy, gradient, Hessian and Newton relaxation on the paper's
//! ball. `cargo run --release -p elastocap-springs --example probe_timing -- [vertices]`
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // an example stops at its first failure
use elastocap_mesh::{Solid, ball, edge_for_vertices};
use elastocap_springs::solve::{Newton, NewtonOptions};
use elastocap_springs::{Conventions, Material, Model, Objective, SpringConstant};
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let nv: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(661);
    let mesh = ball(1.0, edge_for_vertices(&Solid::Ball { radius: 1.0 }, nv)?, 1)?;
    let c = Conventions {
        spring_constant: SpringConstant::RestLengthSquared,
        ..Default::default()
    };
    let model = Model::new(&mesh, Material::paper(0.4), c, 0.6)?;
    let x = model.rest_positions().to_vec();
    let n = 50;
    let t = Instant::now();
    for _ in 0..n {
        std::hint::black_box(model.energy(&x));
    }
    println!(
        "energy   {:.3} ms",
        t.elapsed().as_secs_f64() * 1e3 / n as f64
    );
    let mut g = vec![0.0; x.len()];
    let t = Instant::now();
    for _ in 0..n {
        model.gradient(&x, &mut g);
    }
    println!(
        "gradient {:.3} ms",
        t.elapsed().as_secs_f64() * 1e3 / n as f64
    );
    let mut v = vec![0.0; model.hessian_pattern().nnz()];
    let t = Instant::now();
    for _ in 0..n {
        model.hessian_values(&x, &mut v);
    }
    println!(
        "hessian  {:.3} ms (nnz {})",
        t.elapsed().as_secs_f64() * 1e3 / n as f64,
        v.len()
    );
    for eig in [false, true] {
        let fixed = model.gauge_dofs(&x)?;
        let mut nt = Newton::new(
            &model,
            NewtonOptions {
                fixed,
                lowest_eigenvalue: eig,
                ..Default::default()
            },
        )?;
        println!("factor nnz {}", nt.factor_nnz());
        let mut y = x.clone();
        let t = Instant::now();
        let r = nt.minimize(&model, &mut y)?;
        println!(
            "newton (eig {eig}) {:.1} ms, {} it, {} fact, {:?}",
            t.elapsed().as_secs_f64() * 1e3,
            r.iterations,
            r.factorizations,
            r.stop
        );
    }
    Ok(())
}
