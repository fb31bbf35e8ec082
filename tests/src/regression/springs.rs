//! Regression checks of the spring-mesh model (`springs.*`): the paper's estimate of κ̃_R, the
//! measured μ of the meshed ball and the κ̃_R fitted to the α_m = 0.4 sweep by the critical
//! point (Methods, "Numerical Methods"); the moduli measured on the paper's mesh
//! (`elastocap_springs::measure`): B, γ(λ_m = 0.45), κ, κ_G and α̃ at α_m = 0.4.

use super::CheckFn;
use elastocap_mesh::{Solid, ball, edge_for_vertices};
use elastocap_springs::continuum::{dimensional_mu, paper_gamma, paper_kappa};
use elastocap_springs::kappa_fit::kappa_r_from_fold;
use elastocap_springs::measure::{
    BendingOptions, SurfacePatch, measure_bending, measure_moduli, measure_nonlinearity,
    surface_stress,
};
use elastocap_springs::sweep::{SweepOptions, sweep};
use elastocap_springs::{Conventions, Material, Model, SpringConstant};

/// The paper's mesh: ≈ 660 vertices (gmsh at size 0.2), matched by vertex count.
const VERTICES: usize = 661;
/// Mesh seed of the regression runs.
const SEED: u64 = 1;
/// The paper's nominal mesh spacing, used in Eq. lambdamtogamma.
const A: f64 = 0.2;
/// The paper's measured μ of the meshed ball, used to place its data on the |γ̃_R| axis.
pub const PAPER_MU: f64 = 4.0;

/// The conventions of the regression runs: k ∝ r₀², the reading under which the ball
/// destabilises at all (docs/springs.md).
pub fn conventions() -> Conventions {
    Conventions {
        spring_constant: SpringConstant::RestLengthSquared,
        ..Default::default()
    }
}

fn paper_ball() -> Result<elastocap_mesh::TetMesh, String> {
    let edge =
        edge_for_vertices(&Solid::Ball { radius: 1.0 }, VERTICES).map_err(|e| e.to_string())?;
    ball(1.0, edge, SEED).map_err(|e| e.to_string())
}

/// λ_m of the `springs.gamma_measured` regression.
pub const GAMMA_LAMBDA_M: f64 = 0.45;
/// Spheroidal stretches of the `springs.alpha_measured` fit.
pub const STRETCHES: [f64; 8] = [0.7, 0.8, 0.9, 0.95, 1.05, 1.15, 1.3, 1.5];

/// κ and κ_G of the paper's mesh: its six hemispherical surface caps on cylinders and spheres of
/// radii 1–6 (six axes).
fn bending() -> Result<elastocap_springs::measure::Bending, String> {
    let caps = SurfacePatch::ball_caps(&paper_ball()?, std::f64::consts::FRAC_PI_2)
        .map_err(|e| e.to_string())?;
    measure_bending(&caps, 2.5, &BendingOptions::default()).map_err(|e| e.to_string())
}

/// λ_m at the first snap-through of the α_m = 0.4 sweep (midpoint of the bracket).
pub fn fold_lambda_m() -> Result<f64, String> {
    let mesh = paper_ball()?;
    let mut model =
        Model::new(&mesh, Material::paper(0.4), conventions(), 1.0).map_err(|e| e.to_string())?;
    let mut x = model.rest_positions().to_vec();
    let opts = SweepOptions {
        to: 0.35,
        stop_after_snap: true,
        ..Default::default()
    };
    let recs = sweep(&mut model, &mut x, &opts, |_, _| Ok(())).map_err(|e| e.to_string())?;
    if let Some(bad) = recs.iter().find(|r| !r.report.converged) {
        return Err(format!(
            "step at lambda_m = {} did not converge",
            bad.lambda_m
        ));
    }
    recs.iter()
        .find_map(|r| r.fold)
        .map(|(a, b)| 0.5 * (a + b))
        .ok_or_else(|| "no snap-through down to lambda_m = 0.35".to_string())
}

pub(super) fn checks() -> Vec<(&'static str, CheckFn)> {
    vec![
        ("springs.kappa_r_estimate", || {
            // κ̃_R = κ/(μR³) with κ by Eq. kappamtokappa and μ ~ k_m/a³ (Eq. DimensionalAnalysis).
            Ok(paper_kappa(2.5) / dimensional_mu(0.013, A))
        }),
        ("springs.mu_estimate", || {
            // μ ~ k_m/a³ (Eq. DimensionalAnalysis) with the paper's k_m = 0.013, a = 0.2.
            Ok(dimensional_mu(0.013, A))
        }),
        ("springs.kappa_estimate", || {
            // κ = κ_m/(2√3) (Eq. kappamtokappa) with the paper's κ_m = 2.5.
            Ok(paper_kappa(2.5))
        }),
        ("springs.mu_measured", || {
            let m = measure_moduli(
                &paper_ball()?,
                Material::paper(0.0),
                conventions(),
                0.01,
                1e-10,
            )
            .map_err(|e| e.to_string())?;
            if m.runs.iter().any(|r| !r.converged) {
                return Err("a calibration relaxation did not converge".into());
            }
            Ok(m.mu_spheroid)
        }),
        ("springs.bulk_measured", || {
            let m = measure_moduli(
                &paper_ball()?,
                Material::paper(0.0),
                conventions(),
                0.01,
                1e-10,
            )
            .map_err(|e| e.to_string())?;
            if m.runs.iter().any(|r| !r.converged) {
                return Err("a calibration relaxation did not converge".into());
            }
            Ok(m.bulk)
        }),
        ("springs.gamma_measured", || {
            let model = Model::new(
                &paper_ball()?,
                Material::paper(0.4),
                conventions(),
                GAMMA_LAMBDA_M,
            )
            .map_err(|e| e.to_string())?;
            surface_stress(&model, model.rest_positions(), A)
                .map(|s| s.gamma)
                .map_err(|e| e.to_string())
        }),
        ("springs.kappa_measured", || Ok(bending()?.kappa.mean)),
        ("springs.kappa_gaussian_measured", || {
            Ok(bending()?.kappa_gaussian.mean)
        }),
        ("springs.alpha_measured", || {
            let n = measure_nonlinearity(
                &paper_ball()?,
                Material::paper(0.4),
                conventions(),
                &STRETCHES,
                1e-9,
            )
            .map_err(|e| e.to_string())?;
            if n.points.iter().any(|p| !p.converged) {
                return Err("a finite-stretch relaxation did not converge".into());
            }
            Ok(n.alpha)
        }),
        ("springs.fitted_kappa_r", || {
            let lm = fold_lambda_m()?;
            let gamma_r = -paper_gamma(0.013, A, lm) / PAPER_MU;
            kappa_r_from_fold(gamma_r)
                .map(|f| f.kappa_r)
                .map_err(|e| e.to_string())
        }),
    ]
}
