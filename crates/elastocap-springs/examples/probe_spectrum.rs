//! The ball's spectrum along the α_m = 0.4 sweep (paper mesh, k ∝ r₀²): lowest eigenvalues and
//! their l at each accepted λ_m, the passive spectrum with and without κ_m, and μ.
//! `cargo run --release -p elastocap-springs --example probe_spectrum [to] [step]`

use elastocap_mesh::{Solid, ball, edge_for_vertices};
use elastocap_springs::continuum::model_surface_stress;
use elastocap_springs::measure::measure_moduli;
use elastocap_springs::solve::{Newton, NewtonOptions};
use elastocap_springs::spectrum::{Spectrum, SpectrumOptions, modes_at, sweep_with_spectrum};
use elastocap_springs::sweep::SweepOptions;
use elastocap_springs::{Conventions, Material, Model, SpringConstant};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let to = args.first().copied().unwrap_or(0.43);
    let step = args.get(1).copied().unwrap_or(0.025);
    let edge = edge_for_vertices(&Solid::Ball { radius: 1.0 }, 661)?;
    let mesh = ball(1.0, edge, 1)?;
    let c = Conventions {
        spring_constant: SpringConstant::RestLengthSquared,
        ..Default::default()
    };
    let t0 = std::time::Instant::now();
    let m = measure_moduli(&mesh, Material::paper(0.4), c, 0.01, 1e-8)?;
    println!(
        "mu_spheroid {} mu_shear {} bulk {} ({:.1}s)",
        m.mu_spheroid,
        m.mu_shear,
        m.bulk,
        t0.elapsed().as_secs_f64()
    );
    // Passive spectrum with and without κ_m, at λ_m = 1 and 0.975.
    for kappa_m in [0.0, 1.25, 2.5] {
        for lm in [1.0, 0.975, 0.95] {
            let mat = Material {
                kappa_m,
                ..Material::paper(0.4)
            };
            let model = Model::new(&mesh, mat, c, lm)?;
            let mut x = model.rest_positions().to_vec();
            let o = NewtonOptions {
                gradient_tol: 1e-10,
                fixed: model.gauge_dofs(&x)?,
                lowest_eigenvalue: false,
                ..Default::default()
            };
            let rep = Newton::new(&model, o)?.minimize(&model, &mut x)?;
            let mut sp = Spectrum::new(&model, SpectrumOptions::default())?;
            let s = modes_at(&mut sp, &model, &x, None)?;
            let desc: Vec<String> = s
                .modes
                .iter()
                .map(|md| {
                    let h = &md.harmonics;
                    let b = &h.by_l[h.dominant_l as usize];
                    format!(
                        "{:.5e}(l{} {:.2} r{:.2} s{:.2} t{:.2})",
                        md.eigenvalue, h.dominant_l, h.fraction, b.radial, b.spheroidal, b.toroidal
                    )
                })
                .collect();
            println!(
                "kappa_m {kappa_m} lm {lm} gamma {:.5} conv {} basis {} {:.2}s: {}",
                model_surface_stress(&model),
                rep.converged && s.converged,
                s.basis,
                s.seconds,
                desc.join(" ")
            );
        }
    }
    let mut model = Model::new(&mesh, Material::paper(0.4), c, 1.0)?;
    let mut x = model.rest_positions().to_vec();
    let opts = SweepOptions {
        to,
        step,
        min_step: step / 16.0,
        stop_after_snap: true,
        ..Default::default()
    };
    let t0 = std::time::Instant::now();
    sweep_with_spectrum(
        &mut model,
        &mut x,
        &opts,
        SpectrumOptions::default(),
        None,
        |st, _| {
            let r = &st.record;
            let desc = st.spectrum.as_ref().map_or("-".to_string(), |s| {
                s.modes
                    .iter()
                    .map(|md| format!("{:.4e}/l{}", md.eigenvalue, md.harmonics.dominant_l))
                    .collect::<Vec<_>>()
                    .join(" ")
            });
            println!(
                "lm {:.4} gamma {:.4} ok {} fold {:?} lowest_red {:?} [{:.2}s]: {desc}",
                r.lambda_m,
                r.gamma_stress,
                r.ok(),
                r.fold,
                r.report.lowest_eigenvalue,
                t0.elapsed().as_secs_f64()
            );
            Ok(())
        },
    )?;
    Ok(())
}
