//! Scene `spectrum`: the lowest non-rigid eigenvalues of the relaxed ball's Hessian along the
//! α_m = 0.4 sweep, each mode labelled by its polar number l (vector spherical harmonics of its
//! surface displacement), against |γ̃_R|, beside the static thresholds of Eq. DispersionSphere
//! with the measured μ and several κ (`elastocap_springs::spectrum`).
//!
//! Also measured here, from the passive ball's own spectrum (λ_m = 1 and 1 − δ, with and
//! without κ_m): the effective bending modulus κ and the shear modulus μ that the l = 2
//! eigenvalue implies, against the lattice κ = √3κ_m/2, Eq. kappamtokappa's κ_m/(2√3) and the
//! μ of the pinned-boundary calibration (`measure_moduli`) and of the sliding one
//! (`measure_mu_sliding`).
//!
//! And the static normal stiffness K_l of the same passive states to radial surface tractions
//! Y_lm n, l = 2, 3, 4 (`radial_stiffnesses`): in Eq. DispersionSphere's static limit
//! K_l = (l − 1)(l + 2)[|Γ_c(l)|μ/R + (γ + κ l(l + 1)/R²)/R²], so K_2 without bending gives μ,
//! the stiffening by κ_m over the γ slope gives κ_eff for each l (l = 3 and 4 included, whose
//! bent modes the eigenvalue search does not reach), and K_2 extrapolated linearly in γ gives the
//! threshold of the static linear theory of the ball itself (panel c, along the sweep).

mod figure;
mod statics;

use statics::Statics;

use super::Scene;
use crate::ctx::Ctx;
use crate::plot::color;
use anyhow::{Context, anyhow};
use elastocap_mesh::{Solid, TetMesh, ball, edge_for_vertices};
use elastocap_springs::continuum::{lattice_kappa, model_surface_stress, paper_kappa};
use elastocap_springs::measure::{measure_moduli, measure_mu_sliding};
use elastocap_springs::solve::{Newton, NewtonOptions};
use elastocap_springs::spectrum::{
    Spectrum, SpectrumOptions, SpectrumStep, StateSpectrum, effective_kappa, effective_mu,
    modes_at, predicted_threshold_gamma, radial_stiffnesses, sweep_with_spectrum, zero_crossing,
};
use elastocap_springs::sweep::SweepOptions;
use elastocap_springs::{Conventions, Material, Model, SpringConstant};
use plotters::prelude::RGBColor;
use serde_json::json;
use std::fmt::Write as _;

pub(super) fn scenes() -> Vec<Scene> {
    vec![Scene {
        name: "spectrum",
        figure: "Eq. DispersionSphere (static limit) vs the ball-spring model",
        about: "lowest non-rigid Hessian eigenvalues of the relaxed ball, labelled by l, against |γ̃_R| along the α_m = 0.4 sweep, beside the l = 2 thresholds of the linear theory with measured μ and κ",
        run: spectrum,
    }]
}

/// Mesh seed, radius and vertex target of the paper's ball (as in the springs scenes).
const SEED: u64 = 1;
const RADIUS: f64 = 1.0;
const VERTICES: usize = 661;
const QUICK_EDGE: f64 = 0.45;
const ALPHA_M: f64 = 0.4;
/// λ_m step of the passive slope (λ_m = 1 and 1 − δ).
const SLOPE_STEP: f64 = 0.025;
/// Eigenpairs per state in the sweep, and for the passive analysis (enough for the l = 2
/// quintet and the l = 3 septet).
const COUNT: usize = 10;
const COUNT_PASSIVE: usize = 24;

fn conventions() -> Conventions {
    Conventions {
        spring_constant: SpringConstant::RestLengthSquared,
        ..Default::default()
    }
}

fn relax(model: &Model) -> anyhow::Result<Vec<f64>> {
    let mut x = model.rest_positions().to_vec();
    let o = NewtonOptions {
        gradient_tol: 1e-10,
        fixed: model.gauge_dofs(&x)?,
        lowest_eigenvalue: false,
        ..Default::default()
    };
    let rep = Newton::new(model, o)?.minimize(model, &mut x)?;
    if !rep.converged {
        return Err(anyhow!("passive relaxation did not converge: {rep:?}"));
    }
    Ok(x)
}

/// Name of the static threshold among the predictions: K_2's linear zero.
const STATIC_ZERO: &str = "static K_2, linear in γ";

/// Polar numbers of the static normal stiffness ([`radial_stiffnesses`]).
const STATIC_LS: [u32; 3] = [2, 3, 4];

/// The spectrum of the ball relaxed at λ_m with bending κ_m, its surface stress and its static
/// normal stiffness K_l for [`STATIC_LS`].
fn passive(
    mesh: &TetMesh,
    kappa_m: f64,
    lambda_m: f64,
) -> anyhow::Result<(f64, StateSpectrum, Vec<f64>)> {
    let mat = Material {
        kappa_m,
        ..Material::paper(ALPHA_M)
    };
    let model = Model::new(mesh, mat, conventions(), lambda_m)?;
    let x = relax(&model)?;
    let opts = SpectrumOptions {
        count: COUNT_PASSIVE,
        ..Default::default()
    };
    let mut sp = Spectrum::new(&model, opts)?;
    let k = radial_stiffnesses(&model, &x, &STATIC_LS)?;
    Ok((
        model_surface_stress(&model),
        modes_at(&mut sp, &model, &x, None)?,
        k.iter().map(|r| r.mean).collect(),
    ))
}

/// Cluster means of l = 2 (5 modes) and l = 3 (7 modes).
fn clusters(s: &StateSpectrum) -> (Option<f64>, Option<f64>) {
    (s.mean_of_l(2, 5), s.mean_of_l(3, 7))
}

/// κ_eff from the l = 2 shape quintet at each bending constant of `kappa_ms`, against the
/// quintet without bending (`l2_kappa0`, at λ_m = 1): κ_eff = Δλ₂ R²/(6 s) with the slope s =
/// dλ₂/dγ measured at that κ_m ([`effective_kappa`]). Rows (κ_m, κ_eff, κ_eff/κ_m, s).
/// The fifth entry of a row: κ_eff of each l of [`STATIC_LS`] from the static stiffness at
/// that κ_m (against `statics`' K_l without bending, over its slope without bending).
fn kappa_eff_curve(
    mesh: &TetMesh,
    kappa_ms: &[f64],
    l2_kappa0: f64,
    statics: &Statics,
) -> anyhow::Result<Vec<CurveRow>> {
    let mut rows = Vec::new();
    for &km in kappa_ms {
        let (g1, s1, k1) = passive(mesh, km, 1.0)?;
        let (g2, s2, _) = passive(mesh, km, 1.0 - SLOPE_STEP)?;
        let (m1, m2) = (clusters(&s1).0, clusters(&s2).0);
        let (Some(m1), Some(m2)) = (m1, m2) else {
            return Err(anyhow!("no l = 2 quintet at κ_m = {km}"));
        };
        let slope = (m1 - m2) / (g1 - g2);
        let k = effective_kappa(2, m1 - l2_kappa0, slope, RADIUS)?;
        let st = STATIC_LS
            .iter()
            .enumerate()
            .map(|(i, &l)| effective_kappa(l, k1[i] - statics.k0[i], statics.slope0[i], RADIUS))
            .collect::<Result<Vec<f64>, _>>()?;
        rows.push((km, k, k / km, slope, st));
    }
    Ok(rows)
}

/// (κ_m, κ_eff of the l = 2 quintet, their ratio, dλ₂/dγ, static κ_eff per l).
type CurveRow = (f64, f64, f64, f64, Vec<f64>);

fn modes_json(s: &StateSpectrum) -> serde_json::Value {
    json!(
        s.modes
            .iter()
            .map(|m| {
                let h = &m.harmonics;
                let b = &h.by_l[h.dominant_l as usize];
                json!({
                    "eigenvalue": m.eigenvalue, "residual": m.residual, "l": h.dominant_l,
                    "fraction": h.fraction, "radial": b.radial, "spheroidal": b.spheroidal,
                    "toroidal": b.toroidal, "unresolved": h.unresolved,
                    "surface_fraction": m.surface_fraction,
                })
            })
            .collect::<Vec<_>>()
    )
}

/// Colour of polar number l.
fn l_color(l: u32) -> RGBColor {
    color(l as usize)
}

/// The sweep of the scene at grid step `step`: from λ_m = 1 to the first snap-through.
fn sweep_options(step: f64) -> SweepOptions {
    SweepOptions {
        from: 1.0,
        to: 0.3,
        step,
        min_step: step / 16.0,
        stop_after_snap: true,
        ..Default::default()
    }
}

/// Everything the scene computes on one mesh: the pinned μ, the passive spectra and the
/// effective moduli they imply, the sweep with the spectrum at each accepted state, the fold, the
/// measured l = 2 zero and the predicted thresholds.
struct Analysis {
    statics: Statics,
    /// (γ, K_2, K_3) at the accepted states before the snap.
    k_track: Vec<(f64, f64, f64)>,
    moduli: elastocap_springs::measure::Moduli,
    mu_pinned: f64,
    sliding: elastocap_springs::measure::SlidingMu,
    passive_json: Vec<serde_json::Value>,
    /// Mean of the l = 2 shape quintet at κ_m = 0, λ_m = 1.
    l2_kappa0: f64,
    s2_0: f64,
    s2_k: f64,
    mu_eff: f64,
    kappa_eff2: f64,
    kappa_eff3: Option<f64>,
    kappa_lattice: f64,
    kappa_paper: f64,
    steps: Vec<SpectrumStep>,
    fold: Option<(f64, f64)>,
    fold_gamma: Option<f64>,
    zero: Option<f64>,
    predictions: Vec<(String, f64, f64)>,
}

fn analyse(
    mesh: &TetMesh,
    material: Material,
    step: f64,
    on_step: impl Fn(),
) -> anyhow::Result<Analysis> {
    // μ of the pinned-boundary calibration.
    let moduli = measure_moduli(mesh, material, conventions(), 0.01, 1e-8)?;
    let mu_pinned = moduli.mu_spheroid;
    // μ with the boundary sliding on the stretched surface (the continuum sphere's free shear).
    let sliding = measure_mu_sliding(mesh, material, conventions(), 0.01, 1e-8)?;

    // The passive ball's spectrum: κ_eff and μ_eff.
    let kappa_m = material.kappa_m;
    let mut passive_json = Vec::new();
    let mut means = Vec::new();
    let mut static_k: Vec<(f64, f64, f64, Vec<f64>)> = Vec::new();
    for km in [0.0, kappa_m] {
        for lm in [1.0, 1.0 - SLOPE_STEP] {
            let (gamma, s, k) = passive(mesh, km, lm)?;
            let (m2, m3) = clusters(&s);
            passive_json.push(json!({
                "kappa_m": km, "lambda_m": lm, "gamma": gamma, "l2_mean": m2, "l3_mean": m3,
                "l2_lowest": s.lowest_of_l(2), "converged": s.converged, "modes": modes_json(&s),
                "static_l": STATIC_LS, "static_k": k,
            }));
            means.push((km, lm, gamma, m2, m3));
            static_k.push((km, lm, gamma, k));
        }
    }
    let get = |km: f64, lm: f64| {
        means
            .iter()
            .find(|m| m.0 == km && m.1 == lm)
            .copied()
            .ok_or_else(|| anyhow!("no passive state at κ_m = {km}, λ_m = {lm}"))
    };
    let (p0, p0s, pk, pks) = (
        get(0.0, 1.0)?,
        get(0.0, 1.0 - SLOPE_STEP)?,
        get(kappa_m, 1.0)?,
        get(kappa_m, 1.0 - SLOPE_STEP)?,
    );
    let need = |v: Option<f64>, what: &str| v.ok_or_else(|| anyhow!("no {what} cluster found"));
    let slope = |a: (f64, f64, f64, Option<f64>, Option<f64>),
                 b: (f64, f64, f64, Option<f64>, Option<f64>),
                 l3: bool|
     -> anyhow::Result<f64> {
        let (va, vb) = if l3 { (a.4, b.4) } else { (a.3, b.3) };
        Ok((need(va, "l")? - need(vb, "l")?) / (a.2 - b.2))
    };
    let s2_0 = slope(p0, p0s, false)?;
    let s2_k = slope(pk, pks, false)?;
    let l2_kappa0 = need(p0.3, "l = 2")?;
    let mu_eff = effective_mu(l2_kappa0, s2_0, RADIUS)?;
    let kappa_eff2 = effective_kappa(2, need(pk.3, "l = 2")? - l2_kappa0, s2_k, RADIUS)?;
    let kappa_eff3 = match (pk.4, p0.4, slope(pk, pks, true).ok()) {
        (Some(a), Some(b), Some(s3)) => effective_kappa(3, a - b, s3, RADIUS).ok(),
        _ => None,
    };
    let kappa_lattice = lattice_kappa(kappa_m);
    let kappa_paper = paper_kappa(kappa_m);
    let sget = |km: f64, lm: f64| {
        static_k
            .iter()
            .find(|m| m.0 == km && m.1 == lm)
            .map(|m| (m.2, m.3.as_slice()))
            .ok_or_else(|| anyhow!("no passive state at κ_m = {km}, λ_m = {lm}"))
    };
    let statics = Statics::new(
        sget(0.0, 1.0)?,
        sget(0.0, 1.0 - SLOPE_STEP)?,
        sget(kappa_m, 1.0)?,
        sget(kappa_m, 1.0 - SLOPE_STEP)?,
    )?;

    // The sweep with the spectrum at each accepted state.
    let opts = sweep_options(step);
    let mut model = Model::new(mesh, material, conventions(), 1.0)?;
    let mut x = model.rest_positions().to_vec();
    let probe_k = model.clone();
    let mut k_track: Vec<(f64, f64, f64)> = Vec::new();
    let steps = sweep_with_spectrum(
        &mut model,
        &mut x,
        &opts,
        SpectrumOptions {
            count: COUNT,
            ..Default::default()
        },
        None,
        |s, xs| {
            on_step();
            // The static stiffness of each accepted state before the snap (none where the
            // Hessian with the rigid motions fixed is not positive definite).
            if s.spectrum.is_some() && !s.record.snap_through {
                let mut m = probe_k.clone();
                m.set_lambda_m(s.record.lambda_m)?;
                if let Ok(k) = radial_stiffnesses(&m, xs, &STATIC_LS[..2]) {
                    k_track.push((s.record.gamma_stress, k[0].mean, k[1].mean));
                }
            }
            Ok(())
        },
    )?;
    let pre: Vec<&SpectrumStep> = steps
        .iter()
        .take_while(|s| !s.record.snap_through)
        .filter(|s| s.spectrum.is_some())
        .collect();
    let fold = steps.iter().find_map(|s| s.record.fold);
    let mut probe = model.clone();
    let gamma_of = |probe: &mut Model, lm: f64| -> anyhow::Result<f64> {
        probe.set_lambda_m(lm)?;
        Ok(model_surface_stress(probe))
    };
    let fold_gamma = match fold {
        Some((a, b)) => Some(gamma_of(&mut probe, 0.5 * (a + b))?),
        None => None,
    };
    let l2_track: Vec<(f64, f64)> = pre
        .iter()
        .filter_map(|s| {
            let sp = s.spectrum.as_ref()?;
            Some((s.record.gamma_stress, sp.lowest_of_l(2)?))
        })
        .collect();
    let zero = zero_crossing(&l2_track);

    // Predicted thresholds γ_c (dimensional, < 0) and their |γ̃_R| with the pinned μ.
    let predictions: Vec<(String, f64, f64)> = [
        ("μ pinned, κ = 0", mu_pinned, 0.0),
        ("μ pinned, κ = κ_m/(2√3)", mu_pinned, kappa_paper),
        ("μ pinned, κ = √3κ_m/2", mu_pinned, kappa_lattice),
        ("μ pinned, κ_eff", mu_pinned, kappa_eff2.max(0.0)),
        ("μ_eff, κ_eff", mu_eff, kappa_eff2.max(0.0)),
        ("μ sliding, κ_eff", sliding.mu, kappa_eff2.max(0.0)),
    ]
    .into_iter()
    .map(|(name, mu, k)| -> anyhow::Result<(String, f64, f64)> {
        Ok((
            name.to_string(),
            mu,
            predicted_threshold_gamma(2, mu, k, RADIUS).context(name)?,
        ))
    })
    .chain(std::iter::once(Ok((
        STATIC_ZERO.to_string(),
        statics.mu,
        statics.zero,
    ))))
    .collect::<anyhow::Result<_>>()?;
    Ok(Analysis {
        statics,
        k_track,
        moduli,
        mu_pinned,
        sliding,
        passive_json,
        l2_kappa0,
        s2_0,
        s2_k,
        mu_eff,
        kappa_eff2,
        kappa_eff3,
        kappa_lattice,
        kappa_paper,
        steps,
        fold,
        fold_gamma,
        zero,
        predictions,
    })
}

/// One seed's headline numbers: |γ̃_R| with its own pinned μ.
struct SeedNumbers {
    mu_pinned: f64,
    kappa_eff2: f64,
    kappa_eff3: Option<f64>,
    measured: Option<f64>,
    predicted: Option<f64>,
    /// K_2's linear zero ([`STATIC_ZERO`]).
    predicted_static: Option<f64>,
    fold: Option<f64>,
}

impl SeedNumbers {
    fn of(
        mu_pinned: f64,
        kappa_eff2: f64,
        kappa_eff3: Option<f64>,
        zero: Option<f64>,
        fold_gamma: Option<f64>,
        predictions: &[(String, f64, f64)],
    ) -> Self {
        let abs_gr = |g: f64| g.abs() / (mu_pinned * RADIUS);
        SeedNumbers {
            mu_pinned,
            kappa_eff2,
            kappa_eff3,
            measured: zero.map(abs_gr),
            predicted: predictions
                .iter()
                .find(|p| p.0 == "μ pinned, κ_eff")
                .map(|p| abs_gr(p.2)),
            predicted_static: predictions
                .iter()
                .find(|p| p.0 == STATIC_ZERO)
                .map(|p| abs_gr(p.2)),
            fold: fold_gamma.map(abs_gr),
        }
    }
}

fn spectrum(ctx: &mut Ctx) -> anyhow::Result<()> {
    let edge = if ctx.quick {
        QUICK_EDGE
    } else {
        edge_for_vertices(&Solid::Ball { radius: RADIUS }, VERTICES)?
    };
    let mesh = ball(RADIUS, edge, SEED)?;
    let material = Material::paper(ALPHA_M);
    ctx.seed(SEED);
    ctx.param("quick", ctx.quick);
    ctx.param(
        "mesh",
        json!({"generator": "elastocap_mesh::ball(R, edge, SEED)", "edge": edge, "vertices": mesh.vertices.len(), "radius": RADIUS}),
    );
    ctx.param(
        "material",
        json!({"k_m": material.k_m, "kappa_m": material.kappa_m, "b_m": material.b_m, "alpha_m": ALPHA_M}),
    );
    ctx.param(
        "conventions",
        "spring_constant = rest_length_squared (k ∝ r₀²), the rest default",
    );

    let step = if ctx.quick { 0.05 } else { 0.025 };
    let pb = ctx.progress(sweep_options(step).grid().len() as u64, "sweep + spectrum");
    let Analysis {
        statics,
        k_track,
        moduli,
        mu_pinned,
        sliding,
        passive_json,
        l2_kappa0,
        s2_0,
        s2_k,
        mu_eff,
        kappa_eff2,
        kappa_eff3,
        kappa_lattice,
        kappa_paper,
        steps,
        fold,
        fold_gamma,
        zero,
        predictions,
    } = analyse(&mesh, material, step, || pb.inc(1))?;
    pb.finish_and_clear();

    // The same analysis on two more mesh seeds (full run only): the seed spread of the measured
    // and predicted thresholds and of the moduli behind them.
    let summary = |seed: u64, vertices: usize, a: &SeedNumbers| {
        json!({"seed": seed, "vertices": vertices, "mu_pinned": a.mu_pinned,
               "kappa_eff_l2": a.kappa_eff2, "kappa_eff_l3": a.kappa_eff3,
               "measured_abs_gamma_r": a.measured, "predicted_abs_gamma_r": a.predicted,
               "predicted_static_abs_gamma_r": a.predicted_static,
               "fold_abs_gamma_r": a.fold})
    };
    let first = SeedNumbers::of(
        mu_pinned,
        kappa_eff2,
        kappa_eff3,
        zero,
        fold_gamma,
        &predictions,
    );
    let mut seeds_json = vec![summary(SEED, mesh.vertices.len(), &first)];
    let mut per_seed = vec![first];
    if !ctx.quick {
        let pb = ctx.progress(2, "seeds 2 and 3");
        for seed in [2, 3] {
            let m = ball(RADIUS, edge, seed)?;
            let a = analyse(&m, material, step, || ())?;
            let n = SeedNumbers::of(
                a.mu_pinned,
                a.kappa_eff2,
                a.kappa_eff3,
                a.zero,
                a.fold_gamma,
                &a.predictions,
            );
            seeds_json.push(summary(seed, m.vertices.len(), &n));
            per_seed.push(n);
            pb.inc(1);
        }
        pb.finish_and_clear();
    }
    let spread = |f: fn(&SeedNumbers) -> Option<f64>| {
        let v: Vec<f64> = per_seed.iter().filter_map(f).collect();
        let n = v.len() as f64;
        let m = v.iter().sum::<f64>() / n;
        let sd = if v.len() > 1 {
            (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
        } else {
            0.0
        };
        json!({"mean": m, "std": sd, "n": v.len()})
    };
    ctx.data(
        "seeds",
        json!({
            "runs": seeds_json,
            "measured_abs_gamma_r": spread(|s| s.measured),
            "predicted_abs_gamma_r": spread(|s| s.predicted),
            "predicted_static_abs_gamma_r": spread(|s| s.predicted_static),
            "mu_pinned": spread(|s| Some(s.mu_pinned)),
            "kappa_eff_l2": spread(|s| Some(s.kappa_eff2)),
            "kappa_eff_l3": spread(|s| s.kappa_eff3),
            "note": "|γ̃_R| with each seed's own pinned μ; predicted: μ pinned and κ_eff from l = 2",
        }),
    );
    let abs_gr = |g: f64| g.abs() / (mu_pinned * RADIUS);

    // CSV of every mode at every accepted state.
    let mut csv = String::from(
        "lambda_m,gamma_stress,abs_gamma_r,branch_state,index,eigenvalue,residual,l,fraction,radial,spheroidal,toroidal,unresolved,surface_fraction\n",
    );
    let mut rows_json = Vec::new();
    for s in &steps {
        let Some(sp) = &s.spectrum else { continue };
        let r = &s.record;
        let state = if r.snap_through {
            "after_snap"
        } else {
            "pre_fold"
        };
        for (i, m) in sp.modes.iter().enumerate() {
            let h = &m.harmonics;
            let b = &h.by_l[h.dominant_l as usize];
            writeln!(
                csv,
                "{},{},{},{state},{i},{},{},{},{},{},{},{},{},{}",
                r.lambda_m,
                r.gamma_stress,
                abs_gr(r.gamma_stress),
                m.eigenvalue,
                m.residual,
                h.dominant_l,
                h.fraction,
                b.radial,
                b.spheroidal,
                b.toroidal,
                h.unresolved,
                m.surface_fraction
            )?;
        }
        rows_json.push(json!({
            "lambda_m": r.lambda_m, "gamma_stress": r.gamma_stress, "abs_gamma_r": abs_gr(r.gamma_stress),
            "snap_through": r.snap_through, "fold": r.fold, "converged": sp.converged,
            "krylov_basis": sp.basis, "spectrum_seconds": sp.seconds, "l_max": sp.l_max,
            "lowest_reduced_eigenvalue": r.report.lowest_eigenvalue, "modes": modes_json(sp),
        }));
    }
    let csv_path = ctx.path("", "csv");
    std::fs::write(&csv_path, csv)?;
    ctx.wrote(csv_path);

    // κ_eff against κ_m (seed 1): is the faceted ball's bending rigidity linear in κ_m?
    let kms: &[f64] = if ctx.quick {
        &[1.25]
    } else {
        &[0.625, 1.25, 5.0, 10.0]
    };
    let mut curve = kappa_eff_curve(&mesh, kms, l2_kappa0, &statics)?;
    curve.push((
        material.kappa_m,
        kappa_eff2,
        kappa_eff2 / material.kappa_m,
        s2_k,
        statics.kappa_eff.clone(),
    ));
    curve.sort_by(|a, b| a.0.total_cmp(&b.0));
    // Least squares through the origin, κ_eff = c κ_m, and the largest relative departure.
    let c =
        curve.iter().map(|r| r.0 * r.1).sum::<f64>() / curve.iter().map(|r| r.0 * r.0).sum::<f64>();
    let worst = curve
        .iter()
        .map(|r| (r.1 - c * r.0).abs() / (c * r.0))
        .fold(0.0, f64::max);
    ctx.data(
        "kappa_eff_vs_kappa_m",
        json!({
            "rows": curve.iter().map(|r| json!({"kappa_m": r.0, "kappa_eff_l2": r.1, "ratio": r.2, "slope_l2": r.3, "static_l": STATIC_LS, "kappa_eff_static": r.4})).collect::<Vec<_>>(),
            "proportional_fit": c,
            "worst_relative_departure": worst,
            "lattice_ratio": lattice_kappa(1.0),
            "paper_ratio": paper_kappa(1.0),
            "method": "the l = 2 quintet at each κ_m against κ_m = 0 (λ_m = 1), slope dλ₂/dγ at that κ_m between λ_m = 1 and 1 − δ; seed 1",
        }),
    );

    ctx.data(
        "moduli",
        json!({
            "mu_pinned": mu_pinned, "mu_shear_pinned": moduli.mu_shear, "bulk": moduli.bulk,
            "mu_sliding": sliding.mu, "mu_sliding_max_slack_edges": sliding.max_slack,
            "mu_sliding_converged": sliding.runs.iter().all(|r| r.converged),
            "mu_eff_l2": mu_eff, "kappa_eff_l2": kappa_eff2, "kappa_eff_l3": kappa_eff3,
            "kappa_lattice": kappa_lattice, "kappa_paper": kappa_paper,
            "slope_l2_kappa0": s2_0, "slope_l2_kappa": s2_k,
            "method": "cluster means of the 5 lowest l = 2 and 7 lowest l = 3 shape modes (radial + spheroidal ≥ toroidal; StateSpectrum::mean_of_l) at λ_m = 1 and 1 − δ (δ = 0.025); slope s = dλ/dγ between them; κ_eff = Δλ(κ_m vs 0) R²/(l(l+1) s); μ_eff = λ₂(κ_m = 0)/(s R 19/20)",
        }),
    );
    ctx.data("passive", passive_json);
    ctx.data(
        "static_stiffness",
        json!({
            "l": STATIC_LS,
            "k_kappa0": statics.k0, "k_kappa_m": statics.kk,
            "slope_kappa0": statics.slope0, "slope_l2_kappa_m": statics.slope2_k,
            "slope_continuum": STATIC_LS.iter().map(|&l| f64::from((l - 1) * (l + 2)) / (RADIUS * RADIUS)).collect::<Vec<_>>(),
            "kappa_eff": statics.kappa_eff,
            "mu_static_l2": statics.mu,
            "l2_zero_gamma": statics.zero, "l2_zero_abs_gamma_r": abs_gr(statics.zero),
            "track": k_track.iter().map(|t| json!({"gamma": t.0, "abs_gamma_r": abs_gr(t.0), "k2": t.1, "k3": t.2})).collect::<Vec<_>>(),
            "method": "K_l = Σ_m⟨t_m, t_m⟩/Σ_m F_mᵀH⁻¹F_m for the radial tractions t_m = Y_lm n on the boundary (elastocap_springs::spectrum::radial_stiffnesses); slopes dK/dγ between λ_m = 1 and 1 − δ; κ_eff = ΔK_l R²/(l(l+1) s_l) with s_l without bending; μ = K_2(κ_m = 0)/(4·19/20) (Eq. DispersionSphere's elastic part (l−1)(l+2)|Γ_c(l)|μ/R); the zero: K_2 with κ_m extrapolated linearly in γ from λ_m = 1",
        }),
    );
    ctx.data(
        "threshold",
        json!({
            "fold_lambda_m": fold, "fold_gamma": fold_gamma,
            "fold_abs_gamma_r": fold_gamma.map(abs_gr),
            "l2_zero_gamma": zero, "l2_zero_abs_gamma_r": zero.map(abs_gr),
            "l2_zero_method": "the lowest l = 2 eigenvalue of the accepted pre-fold states: the line through its minimum and the state before, extrapolated in γ to zero (zero_crossing)",
            "predicted": predictions.iter().map(|(n, mu, g)| json!({"which": n, "mu": mu, "gamma_c": g, "abs_gamma_r_pinned_mu": abs_gr(*g)})).collect::<Vec<_>>(),
            "axis": "|γ̃_R| = |γ|/(μ_pinned R), γ the surface stress of the network (model_surface_stress)",
        }),
    );
    ctx.data("steps", rows_json);

    figure::draw(
        ctx,
        &figure::Figure {
            steps: &steps,
            predictions: &predictions,
            fold_gamma,
            zero,
            mu_pinned,
            curve: &curve,
            best_ratio: c,
            k_track: &k_track,
            statics: &statics,
            vertices: mesh.vertices.len(),
            quick: ctx.quick,
        },
    )?;
    Ok(())
}
