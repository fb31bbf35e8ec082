//! Diagnostic probe: κ_eff of the passive ball from its static normal stiffness K_l to radial
//! surface tractions (l = 2, 3, 4), against the bending constant κ_m.
//! `cargo run --release -p elastocap-springs --example probe_static_kappa -- [seed] [kappa_m ...]`
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // an example stops at its first failure
use elastocap_mesh::{Solid, ball, edge_for_vertices};
use elastocap_springs::continuum::model_surface_stress;
use elastocap_springs::solve::{Newton, NewtonOptions};
use elastocap_springs::spectrum::{effective_kappa, radial_stiffnesses};
use elastocap_springs::{Conventions, Material, Model, SpringConstant};

fn model_at(mesh: &elastocap_mesh::TetMesh, mat: Material, conv: Conventions, lm: f64) -> Model {
    Model::new(mesh, mat, conv, lm).unwrap()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let seed: u64 = args.get(1).map(|s| s.parse()).transpose()?.unwrap_or(1);
    let mut kms: Vec<f64> = args[2.min(args.len())..]
        .iter()
        .map(|s| s.parse())
        .collect::<Result<_, _>>()?;
    if kms.is_empty() {
        kms = vec![2.5];
    }
    let edge = edge_for_vertices(&Solid::Ball { radius: 1.0 }, 661)?;
    let mesh = ball(1.0, edge, seed)?;
    let conv = Conventions {
        spring_constant: SpringConstant::RestLengthSquared,
        ..Default::default()
    };
    let ls = [2u32, 3, 4];
    let state = |km: f64, lm: f64| -> Result<(f64, Vec<f64>), Box<dyn std::error::Error>> {
        let mat = Material {
            kappa_m: km,
            ..Material::paper(0.4)
        };
        let model = Model::new(&mesh, mat, conv, lm)?;
        let mut x = model.rest_positions().to_vec();
        let o = NewtonOptions {
            gradient_tol: 1e-10,
            fixed: model.gauge_dofs(&x)?,
            lowest_eigenvalue: false,
            ..Default::default()
        };
        let rep = Newton::new(&model, o)?.minimize(&model, &mut x)?;
        assert!(rep.converged, "{rep:?}");
        let k = radial_stiffnesses(&model, &x, &ls)?;
        for r in &k {
            println!(
                "κm {km} λm {lm} l {}: K mean {:.5}, per m {:?}",
                r.l,
                r.mean,
                r.per_m
                    .iter()
                    .map(|v| (v * 1e4).round() / 1e4)
                    .collect::<Vec<_>>()
            );
        }
        Ok((
            model_surface_stress(&model),
            k.iter().map(|r| r.mean).collect(),
        ))
    };
    let (_, k0) = state(0.0, 1.0)?;
    let (g0b, k0b) = state(0.0, 0.975)?;
    if std::env::var_os("SWEEP").is_some() {
        let mat = Material {
            kappa_m: kms[0],
            ..Material::paper(0.4)
        };
        let mut model = Model::new(&mesh, mat, conv, 1.0)?;
        let mut x = model.rest_positions().to_vec();
        let opts = elastocap_springs::sweep::SweepOptions {
            to: 0.425,
            ..Default::default()
        };
        elastocap_springs::sweep::sweep(&mut model, &mut x, &opts, |r, xs| {
            let k = radial_stiffnesses(&model_at(&mesh, mat, conv, r.lambda_m), xs, &ls);
            println!(
                "SW λm {:.3} γ {:.4} eig {:?} K {:?}",
                r.lambda_m,
                r.gamma_stress,
                r.report.lowest_eigenvalue,
                k.map(|v| v
                    .iter()
                    .map(|k| (k.mean * 1e4).round() / 1e4)
                    .collect::<Vec<_>>())
            );
            Ok::<_, elastocap_springs::Error>(())
        })?;
        return Ok(());
    }
    for km in kms {
        let (g1, k1) = state(km, 1.0)?;
        let (g2, k2) = state(km, 0.975)?;
        for (i, l) in ls.iter().enumerate() {
            let s = (k1[i] - k2[i]) / (g1 - g2);
            let s0 = (k0[i] - k0b[i]) / (g1 - g0b);
            let kap = effective_kappa(*l, k1[i] - k0[i], s, 1.0);
            let kap0 = effective_kappa(*l, k1[i] - k0[i], s0, 1.0);
            println!(
                "κm {km} l {l}: K(0) {:.5} K(κm) {:.5} slope {s:.5} (κm=0: {s0:.5}) κ_eff {kap:?} (κm=0 slope: {kap0:?}); γ {g1:.4} {g2:.4}",
                k0[i], k1[i]
            );
        }
    }
    Ok(())
}
