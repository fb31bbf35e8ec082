//! Diagnostic probe: one relaxation just past the snap-through, with a large iteration budget,
//! to see how Newton behaves on the new branch.
//! `cargo run --release -p elastocap-springs --example probe_relax`
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // an example stops at its first failure
use elastocap_mesh::{Solid, ball, edge_for_vertices};
use elastocap_springs::solve::{Newton, NewtonOptions};
use elastocap_springs::sweep::{SweepOptions, sweep};
use elastocap_springs::{Conventions, Material, Model, SpringConstant};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mesh = ball(
        1.0,
        edge_for_vertices(&Solid::Ball { radius: 1.0 }, 661)?,
        1,
    )?;
    let c = Conventions {
        spring_constant: SpringConstant::RestLengthSquared,
        ..Default::default()
    };
    let mut model = Model::new(&mesh, Material::paper(0.4), c, 1.0)?;
    let mut x = model.rest_positions().to_vec();
    let opts = SweepOptions {
        to: 0.425,
        ..Default::default()
    };
    sweep(&mut model, &mut x, &opts, |_, _| Ok(()))?;
    let fixed = model.gauge_dofs(&x)?;
    for (target, maxit) in [(0.4, 2000), (0.4125, 2000)] {
        let mut nt = Newton::new(
            &model,
            NewtonOptions {
                fixed: fixed.clone(),
                max_iterations: maxit,
                ..Default::default()
            },
        )?;
        model.set_lambda_m(target)?;
        let mut y = x.clone();
        let t = std::time::Instant::now();
        let r = nt.minimize(&model, &mut y)?;
        println!(
            "0.425 -> {target}: {} it, {} fact, max shift {:.2e}, final {:.2e}, {:?}, |g| {:.1e}, {:.2} s",
            r.iterations,
            r.factorizations,
            r.max_shift,
            r.final_shift,
            r.stop,
            r.gradient_inf,
            t.elapsed().as_secs_f64()
        );
    }
    Ok(())
}
