//! A first use of `elastocap-springs`: the paper's ball-spring model made active step by step
//! (continuation in λ_m), with the shape fitted at each step.
//!
//! `cargo run --release -p elastocap-springs --example active_ball`
use elastocap_mesh::{Solid, ball, edge_for_vertices};
use elastocap_springs::sweep::{SweepOptions, sweep};
use elastocap_springs::{Conventions, Material, Model, SpringConstant};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // A coarse ball (fast); the paper's has 661 vertices (edge_for_vertices(…, 661)).
    let mesh = ball(
        1.0,
        edge_for_vertices(&Solid::Ball { radius: 1.0 }, 250)?,
        1,
    )?;
    // The paper's parameters at α_m = 0.4, with spring constants ∝ the squared rest length
    // (the reading under which the ball destabilises; docs/springs.md).
    let conventions = Conventions {
        spring_constant: SpringConstant::RestLengthSquared,
        ..Default::default()
    };
    let mut model = Model::new(&mesh, Material::paper(0.4), conventions, 1.0)?;
    let mut x = model.rest_positions().to_vec();
    let opts = SweepOptions {
        from: 1.0,
        to: 0.4,
        step: 0.05,
        ..Default::default()
    };
    sweep(&mut model, &mut x, &opts, |r, _| {
        let shape = match &r.fit {
            Ok(f) => format!("{} {:.3?}", f.shape.as_str(), f.semi_axes),
            Err(e) => format!("no fit ({e})"),
        };
        println!(
            "λ_m = {:.3}: {} in {} Newton steps, surface stress γ = {:.3}, {shape}{}",
            r.lambda_m,
            if r.report.converged {
                "converged"
            } else {
                "NOT converged"
            },
            r.iterations,
            r.gamma_stress,
            if r.snap_through {
                "  <- snap-through"
            } else {
                ""
            }
        );
        Ok(())
    })?;
    Ok(())
}
