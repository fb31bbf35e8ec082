//! Diagnostic probe: μ and K of the meshed ball at the paper's parameters.
//! `cargo run --release -p elastocap-springs --example probe_moduli -- [vertices] [convention]`
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // an example stops at its first failure
use elastocap_mesh::{Solid, ball, edge_for_vertices};
use elastocap_springs::measure::measure_moduli;
use elastocap_springs::{Conventions, Material, SpringConstant};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let nv: usize = args.get(1).map(|s| s.parse()).transpose()?.unwrap_or(661);
    let conv = args.get(2).map(String::as_str).unwrap_or("r2");
    let edge = edge_for_vertices(&Solid::Ball { radius: 1.0 }, nv)?;
    for seed in 1..=3 {
        let mesh = ball(1.0, edge, seed)?;
        let c = Conventions {
            spring_constant: if conv == "uniform" {
                SpringConstant::Uniform
            } else {
                SpringConstant::RestLengthSquared
            },
            ..Default::default()
        };
        let m = measure_moduli(&mesh, Material::paper(0.0), c, 0.01, 1e-10)?;
        println!(
            "seed {seed}: {} vertices: mu_spheroid {:.4} mu_shear {:.4} K {:.1}",
            mesh.vertices.len(),
            m.mu_spheroid,
            m.mu_shear,
            m.bulk
        );
        for r in &m.runs {
            println!(
                "   {} {:+.3} E {:.4e} affine {:.4e} modulus {:.4} conv {}",
                r.deformation, r.strain, r.energy, r.affine_energy, r.modulus, r.converged
            );
        }
    }
    Ok(())
}
