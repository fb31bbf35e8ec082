//! Regression checks of the spring-mesh model (`springs.*`): the paper's estimate of κ̃_R, the
//! measured μ of the meshed ball (boundary pinned and sliding), the κ̃_R fitted to the α_m = 0.4 sweep by the critical
//! point (Methods, "Numerical Methods"), the l = 2 threshold of the ball's spectrum against
//! Eq. DispersionSphere, and the moduli measured on the paper's mesh
//! (`elastocap_springs::measure`): B, γ(λ_m = 0.45), κ, κ_G and α̃ at α_m = 0.4.

use super::CheckFn;
use elastocap_mesh::{Solid, ball, edge_for_vertices};
use elastocap_springs::continuum::model_surface_stress;
use elastocap_springs::continuum::{dimensional_mu, paper_gamma, paper_kappa};
use elastocap_springs::imperfection::imperfect_sweep;
use elastocap_springs::kappa_fit::kappa_r_from_fold;
use elastocap_springs::measure::{
    BendingOptions, SurfacePatch, measure_bending, measure_moduli, measure_mu_sliding,
    measure_nonlinearity, surface_stress,
};
use elastocap_springs::solve::{Newton, NewtonOptions};
use elastocap_springs::spectrum::{
    Spectrum, SpectrumOptions, effective_kappa, modes_at, predicted_threshold_gamma,
    radial_stiffnesses, static_l2_threshold, sweep_with_spectrum, zero_crossing,
};
use elastocap_springs::sweep::{SweepOptions, sweep};
use elastocap_springs::transition::{
    ContinuumLimit, LimitOptions, continuum_limit, poly_fit, scaled_material,
};
use elastocap_springs::{Conventions, Material, Model, SpringConstant};
use std::sync::OnceLock;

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

/// The l = 2 threshold of the α_m = 0.4 sweep: measured on the spectrum and predicted by the
/// static limit of Eq. DispersionSphere, as γ̃_R = γ/(μR) with the pinned-boundary μ.
#[derive(Clone, Debug)]
pub struct L2Threshold {
    /// γ̃_R (< 0) where the lowest l = 2 eigenvalue of the accepted states before the fold,
    /// extrapolated linearly in γ from its minimum and the state before, reaches zero.
    pub measured: f64,
    /// γ̃_R,c = Γ_c(2) − 6κ̃_R with κ the ball's effective κ (from its passive spectrum).
    pub predicted: f64,
}

/// The paper's ball (α_m = 0.4, bending κ_m) relaxed at λ_m to ‖g‖∞ ≤ 1e-10.
fn passive_state(
    mesh: &elastocap_mesh::TetMesh,
    kappa_m: f64,
    lambda_m: f64,
) -> Result<(Model, Vec<f64>), String> {
    let e = |e: elastocap_springs::Error| e.to_string();
    let mat = Material {
        kappa_m,
        ..Material::paper(0.4)
    };
    let model = Model::new(mesh, mat, conventions(), lambda_m).map_err(e)?;
    let mut x = model.rest_positions().to_vec();
    let o = NewtonOptions {
        gradient_tol: 1e-10,
        fixed: model.gauge_dofs(&x).map_err(e)?,
        lowest_eigenvalue: false,
        ..Default::default()
    };
    let rep = Newton::new(&model, o)
        .map_err(e)?
        .minimize(&model, &mut x)
        .map_err(e)?;
    if !rep.converged {
        return Err(format!(
            "passive relaxation at lambda_m = {lambda_m} did not converge"
        ));
    }
    Ok((model, x))
}

/// The passive l = 2 cluster mean (5 lowest l = 2 modes) of the paper's ball at λ_m, κ_m, and
/// its surface stress.
fn passive_l2(
    mesh: &elastocap_mesh::TetMesh,
    kappa_m: f64,
    lambda_m: f64,
) -> Result<(f64, f64), String> {
    let e = |e: elastocap_springs::Error| e.to_string();
    let (model, x) = passive_state(mesh, kappa_m, lambda_m)?;
    let opts = SpectrumOptions {
        count: 16,
        ..Default::default()
    };
    let mut sp = Spectrum::new(&model, opts).map_err(e)?;
    let s = modes_at(&mut sp, &model, &x, None).map_err(e)?;
    let m = s
        .mean_of_l(2, 5)
        .ok_or_else(|| format!("fewer than five l = 2 modes at lambda_m = {lambda_m}"))?;
    Ok((model_surface_stress(&model), m))
}

/// Computes [`L2Threshold`] once per process.
pub fn l2_threshold() -> Result<L2Threshold, String> {
    static CACHE: OnceLock<Result<L2Threshold, String>> = OnceLock::new();
    CACHE.get_or_init(compute_l2_threshold).clone()
}

fn compute_l2_threshold() -> Result<L2Threshold, String> {
    let e = |e: elastocap_springs::Error| e.to_string();
    let mesh = paper_ball()?;
    let mu = measure_moduli(&mesh, Material::paper(0.4), conventions(), 0.01, 1e-8)
        .map_err(e)?
        .mu_spheroid;
    // κ_eff from the passive l = 2 cluster with and without κ_m, the slope with κ_m.
    let (g1, with1) = passive_l2(&mesh, 2.5, 1.0)?;
    let (g2, with2) = passive_l2(&mesh, 2.5, 0.975)?;
    let (_, without1) = passive_l2(&mesh, 0.0, 1.0)?;
    let slope = (with1 - with2) / (g1 - g2);
    let kappa_eff = effective_kappa(2, with1 - without1, slope, 1.0).map_err(e)?;
    let predicted = predicted_threshold_gamma(2, mu, kappa_eff.max(0.0), 1.0).map_err(e)? / mu;
    // The branch before the fold is the one continuously connected to the rest state, and
    // relaxations converge on it from any nearby start: coarse steps down to λ_m = 0.5 (no
    // shape jump, every step converged) reach the same state as the fine sweep, then steps of
    // 0.005 with the spectrum locate the softening near the fold.
    let mut model = Model::new(&mesh, Material::paper(0.4), conventions(), 1.0).map_err(e)?;
    let mut x = model.rest_positions().to_vec();
    let coarse = SweepOptions {
        from: 1.0,
        to: 0.5,
        step: 0.05,
        min_step: 0.05 / 16.0,
        stop_after_snap: true,
        ..Default::default()
    };
    let recs = sweep(&mut model, &mut x, &coarse, |_, _| Ok(())).map_err(e)?;
    if recs.iter().any(|r| !r.ok() || r.snap_through) {
        return Err("the coarse approach to lambda_m = 0.5 did not stay on the branch".into());
    }
    let fine = SweepOptions {
        from: 0.5,
        to: 0.4,
        step: 0.005,
        min_step: 0.005 / 16.0,
        stop_after_snap: true,
        ..Default::default()
    };
    let steps = sweep_with_spectrum(
        &mut model,
        &mut x,
        &fine,
        SpectrumOptions {
            count: 6,
            ..Default::default()
        },
        None,
        |_, _| Ok(()),
    )
    .map_err(e)?;
    let track: Vec<(f64, f64)> = steps
        .iter()
        .take_while(|s| !s.record.snap_through)
        .filter_map(|s| {
            let sp = s.spectrum.as_ref()?;
            Some((s.record.gamma_stress, sp.lowest_of_l(2)?))
        })
        .collect();
    let zero = zero_crossing(&track).ok_or("the l = 2 eigenvalue does not fall before the fold")?;
    Ok(L2Threshold {
        measured: zero / mu,
        predicted,
    })
}

/// The static normal stiffness K_l of the paper's ball to radial surface tractions
/// ([`radial_stiffnesses`]) and what it implies, in the units of the pinned μ.
#[derive(Clone, Debug)]
pub struct StaticL2 {
    /// γ̃_R (< 0) where K_2 of the ball with κ_m = 2.5, extrapolated linearly in γ from
    /// λ_m = 1 (its slope between λ_m = 1 and 0.975), reaches zero.
    pub threshold: f64,
    /// μ = K_2/(4 · 19/20) of the ball without bending at λ_m = 1 (the elastic part of the
    /// static l = 2 stiffness of Eq. DispersionSphere, (l − 1)(l + 2)|Γ_c(l)|μ/R).
    pub mu: f64,
    /// κ_eff of l = 2, 3, 4: ΔK_l R²/(l(l + 1) s_l) with ΔK_l the stiffening by κ_m = 2.5 at
    /// λ_m = 1 and s_l = dK_l/dγ without bending ([`effective_kappa`]).
    pub kappa_eff: [f64; 3],
}

/// Computes [`StaticL2`] once per process.
pub fn static_l2() -> Result<StaticL2, String> {
    static CACHE: OnceLock<Result<StaticL2, String>> = OnceLock::new();
    CACHE
        .get_or_init(|| {
            let e = |e: elastocap_springs::Error| e.to_string();
            let mesh = paper_ball()?;
            let mu = measure_moduli(&mesh, Material::paper(0.4), conventions(), 0.01, 1e-8)
                .map_err(e)?
                .mu_spheroid;
            let ls = [2u32, 3, 4];
            let at = |kappa_m: f64, lambda_m: f64| -> Result<(f64, Vec<f64>), String> {
                let (model, x) = passive_state(&mesh, kappa_m, lambda_m)?;
                let k = radial_stiffnesses(&model, &x, &ls).map_err(e)?;
                Ok((
                    model_surface_stress(&model),
                    k.iter().map(|r| r.mean).collect(),
                ))
            };
            let (g1, k1) = at(2.5, 1.0)?;
            let (g2, k2) = at(2.5, 0.975)?;
            let (_, f1) = at(0.0, 1.0)?;
            let (h2, f2) = at(0.0, 0.975)?;
            // The library's static threshold, from the same two passive states.
            let zero = static_l2_threshold(
                &mesh,
                Material {
                    kappa_m: 2.5,
                    ..Material::paper(0.4)
                },
                conventions(),
                1e-10,
            )
            .map_err(e)?;
            let manual = g1 - k1[0] / ((k1[0] - k2[0]) / (g1 - g2));
            if (zero - manual).abs() > 1e-9 * manual.abs() {
                return Err(format!(
                    "static_l2_threshold {zero} differs from K_2's own extrapolation {manual}"
                ));
            }
            let mut kappa_eff = [0.0; 3];
            for (i, &l) in ls.iter().enumerate() {
                let s0 = (f1[i] - f2[i]) / (g1 - h2);
                kappa_eff[i] = effective_kappa(l, k1[i] - f1[i], s0, 1.0).map_err(e)?;
            }
            Ok(StaticL2 {
                threshold: zero / mu,
                mu: f1[0] / (4.0 * 0.95),
                kappa_eff,
            })
        })
        .clone()
}

/// The continuum-limit study of the `continuum-limit` scene (`cargo xtask reproduce`) on its
/// four coarser spacings: balls of nominal edge 0.35, 0.3, 0.25 and the paper mesh's edge,
/// seeds 1–3, with [`LimitOptions::paper`] (k_m ∝ a³, B_m ∝ a⁻³ from the paper's values at the
/// paper mesh's edge, κ_m = 2.5, α_m = 0.4), each swept to its first transition. The scene adds
/// the edges 0.2 and 0.15 (ten times the cost).
pub fn limit_study() -> Result<ContinuumLimit, String> {
    static STUDY: OnceLock<Result<ContinuumLimit, String>> = OnceLock::new();
    STUDY
        .get_or_init(|| {
            let e = |e: elastocap_springs::Error| e.to_string();
            let edge0 = LimitOptions::paper_edge().map_err(e)?;
            let opts = LimitOptions::paper(vec![0.35, 0.3, 0.25, edge0]).map_err(e)?;
            continuum_limit(&opts, |_| ()).map_err(e)
        })
        .clone()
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
        ("springs.mu_sliding", || {
            // The same stretch with the boundary sliding on the stretched spheroid, to 1e-8: the
            // penalty (10⁴ max|H_ii|) puts the gradient's round-off near 1e-9.
            let m = measure_mu_sliding(
                &paper_ball()?,
                Material::paper(0.0),
                conventions(),
                0.01,
                1e-8,
            )
            .map_err(|e| e.to_string())?;
            if m.runs.iter().any(|r| !r.converged) {
                return Err("a sliding calibration relaxation did not converge".into());
            }
            Ok(m.mu)
        }),
        ("springs.l2_threshold_gamma_r", || {
            l2_threshold().map(|t| t.measured)
        }),
        ("springs.l2_threshold_gamma_r_predicted", || {
            l2_threshold().map(|t| t.predicted)
        }),
        ("springs.l2_threshold_gamma_r_static", || {
            static_l2().map(|t| t.threshold)
        }),
        ("springs.mu_static_l2", || static_l2().map(|t| t.mu)),
        ("springs.kappa_eff_static_l3", || {
            static_l2().map(|t| t.kappa_eff[1])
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
        ("springs.continuum_limit_gap", || {
            // Extrapolated transition minus the l = 2 threshold with the lattice κ = √3κ_m/2
            // (the bent caps measure 2.28 against its 2.165).
            limit_study()?
                .gap_to_l2_threshold(elastocap_springs::continuum::lattice_kappa(2.5))
                .ok_or_else(|| "fewer than three transitions to extrapolate".to_string())
        }),
        ("springs.continuum_limit_static_threshold", || {
            // The balls' own static linear l = 2 threshold (K_2's linear zero), extrapolated
            // linearly in ā like the transitions.
            let l = limit_study()?;
            let pts: Vec<(f64, f64)> = l
                .runs
                .iter()
                .filter_map(|r| r.static_threshold.map(|g| (r.run.edge_mean, g)))
                .collect();
            if pts.len() != l.runs.len() {
                return Err("a run's static threshold could not be computed".into());
            }
            poly_fit(&pts, 1)
                .map(|(c, _)| c[0])
                .ok_or_else(|| "fewer than three static thresholds to extrapolate".to_string())
        }),
        ("springs.imperfection_transition_spread", || {
            // Spread of |γ̃_R| at the fastest change of the paper-spacing ball's shape over rest
            // spheroids ε = −0.04, 0, +0.04 (five to eight times the mesh's own anisotropy).
            let e = |e: elastocap_springs::Error| e.to_string();
            let edge0 = LimitOptions::paper_edge().map_err(e)?;
            let mut lo = LimitOptions::paper(vec![edge0]).map_err(e)?;
            lo.sweep.step = 0.005;
            lo.sweep.min_step = 0.005 / 4.0;
            lo.sweep.to = 0.42;
            let mesh = ball(1.0, edge0, SEED).map_err(|e| e.to_string())?;
            let mat = scaled_material(edge0, lo.edge0, lo.alpha_m);
            let mu = measure_moduli(&mesh, mat, lo.conventions, lo.mu_strain, lo.mu_gradient_tol)
                .map_err(e)?
                .mu_spheroid;
            let mids: Vec<Result<f64, String>> = std::thread::scope(|sc| {
                let runs: Vec<_> = [-0.04, 0.0, 0.04]
                    .map(|eps| {
                        let (mesh, lo) = (&mesh, &lo);
                        sc.spawn(move || {
                            let path =
                                imperfect_sweep(mesh, eps, mat, lo.conventions, mu, &lo.sweep)
                                    .map_err(|e| e.to_string())?;
                            let (p, q) = path
                                .fastest_change()
                                .ok_or_else(|| format!("ε = {eps}: no step"))?;
                            Ok(0.5 * (p.gamma_r_abs + q.gamma_r_abs))
                        })
                    })
                    .into_iter()
                    .collect();
                runs.into_iter()
                    .map(|h| h.join().unwrap_or_else(|_| Err("a sweep panicked".into())))
                    .collect()
            });
            let mids: Vec<f64> = mids.into_iter().collect::<Result<_, _>>()?;
            let (lo_, hi) = mids
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &m| {
                    (a.min(m), b.max(m))
                });
            Ok(hi - lo_)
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
