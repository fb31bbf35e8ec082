//! `continuum-limit`: the α_m = 0.4 sweep of the ball at several mesh spacings with the
//! microscopic parameters scaled so that the continuum parameters stay fixed, several seeds
//! each; the transition extrapolated to a → 0 and set beside the continuum theory's thresholds
//! at the measured μ (see the [parent](super)).
//!
//! Scaling (under k ∝ r₀², `rest_length_squared`): the measured μ of these meshes scales as
//! k_m/a³ (Eq. DimensionalAnalysis; with k_m ∝ a² it still grew as ā^{−1.15} between ā = 0.57
//! and 0.47), so the scene takes k_m ∝ a³ (μ fixed), B_m ∝ a⁻³ (B ~ B_m a³), κ_m and α_m fixed
//! (κ ~ κ_m, Eq. kappamtokappa), and measures μ on every mesh, so that "μ stays fixed" is
//! checked, not assumed. The surface stress of the pre-stressed network then falls as k_m/a²
//! ∝ a at fixed λ_m: a finer mesh needs a smaller λ_m for the same |γ̃_R|.

use super::{BodyRun, MU_STRAIN, conventions, conventions_json};
use crate::ctx::Ctx;
use crate::plot::{self, Axis, Chart, Legend, Series, color};
use elastocap_shape::critical_point;
use elastocap_springs::continuum::{lattice_kappa, paper_kappa};
use elastocap_springs::transition::{GAMMA_C2, LimitOptions, continuum_limit as study};
use serde::Serialize;
use serde_json::json;
use std::time::Instant;

/// The α_m of the paper's fitted sweep.
const ALPHA_M: f64 = 0.4;

/// One (edge, seed) run, as the scene writes it.
#[derive(Clone, Debug, Serialize)]
struct LimitRun {
    edge: f64,
    seed: u64,
    vertices: usize,
    edge_mean: f64,
    material: [f64; 4],
    mu: f64,
    /// |γ̃_R| of the ball's static linear l = 2 threshold (K_2's linear zero).
    static_threshold: Option<f64>,
    static_error: Option<String>,
    run: BodyRun,
}

/// Mean and sample standard deviation.
fn mean_std(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    if v.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    let m = v.iter().sum::<f64>() / n;
    let s = if v.len() > 1 {
        (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
    } else {
        0.0
    };
    (m, s)
}

pub(super) fn continuum_limit(ctx: &mut Ctx) -> anyhow::Result<()> {
    let edge0 = LimitOptions::paper_edge()?;
    // The full run: the regression's four spacings (springs.continuum_limit_gap) and two finer
    // ones; --quick: three coarse meshes, two seeds, 0.1 steps.
    let mut lo = LimitOptions::paper(vec![0.35, 0.3, 0.25, edge0, 0.2, 0.15])?;
    if ctx.quick {
        lo.edges = vec![0.55, 0.5, 0.45];
        lo.seeds = vec![1, 2];
        lo.sweep.step = 0.1;
        lo.sweep.min_step = 0.1 / 4.0;
    }
    lo.alpha_m = ALPHA_M;
    lo.mu_strain = MU_STRAIN;
    let c = conventions();
    anyhow::ensure!(
        lo.conventions == c,
        "the study's conventions differ from the scenes'"
    );
    let (edges, seeds) = (lo.edges.clone(), lo.seeds.clone());
    let opts = lo.sweep.clone();
    ctx.param("edges", &edges);
    ctx.param("paper_edge", edge0);
    ctx.param("seeds", &seeds);
    ctx.param("alpha_m", ALPHA_M);
    ctx.param(
        "scaling",
        "k_m = 0.013 (edge/edge0)³, B_m = 5e4 (edge0/edge)³, κ_m = 2.5, α_m = 0.4; edge0 = the paper mesh's edge (661 vertices)",
    );
    ctx.param("conventions", conventions_json(&c));
    ctx.param(
        "sweep",
        json!({"from": opts.from, "to": opts.to, "step": opts.step, "min_step": opts.min_step,
               "gradient_tol": opts.newton.gradient_tol,
               "stop": "two accepted steps past the first |strain| > 0.25, or two consecutive unconverged relaxations"}),
    );
    let t0 = Instant::now();
    let pb = ctx.progress((edges.len() * seeds.len()) as u64, "sweeps");
    let limit = study(&lo, |_| pb.inc(1))?;
    pb.finish_and_clear();
    ctx.param("seconds", t0.elapsed().as_secs_f64());
    let runs: Vec<LimitRun> = limit
        .runs
        .iter()
        .map(|r| LimitRun {
            edge: r.edge,
            seed: r.seed,
            vertices: r.run.vertices,
            edge_mean: r.run.edge_mean,
            material: [
                r.material.k_m,
                r.material.alpha_m,
                r.material.kappa_m,
                r.material.b_m,
            ],
            mu: r.mu,
            static_threshold: r.static_threshold,
            static_error: r.static_error.clone(),
            run: BodyRun::new("ball", r.run.clone()),
        })
        .collect();

    // Per spacing: μ and the transition, mean ± std over seeds.
    let mut per_edge = Vec::new();
    let mut pts = Vec::new();
    for &e in &edges {
        let mine: Vec<&LimitRun> = runs.iter().filter(|r| r.edge == e).collect();
        let mus: Vec<f64> = mine.iter().map(|r| r.mu).collect();
        let abar: Vec<f64> = mine.iter().map(|r| r.edge_mean).collect();
        let g: Vec<f64> = mine
            .iter()
            .filter_map(|r| r.run.transition_gamma_r_abs)
            .collect();
        let (mu_m, mu_s) = mean_std(&mus);
        let (a_m, _) = mean_std(&abar);
        let (g_m, g_s) = mean_std(&g);
        let st: Vec<f64> = mine.iter().filter_map(|r| r.static_threshold).collect();
        let (st_m, st_s) = mean_std(&st);
        for r in &mine {
            if let Some(v) = r.run.transition_gamma_r_abs {
                pts.push((r.edge_mean, v));
            }
        }
        per_edge.push(json!({
            "edge": e, "edge_mean": a_m, "vertices": mine.iter().map(|r| r.vertices).collect::<Vec<_>>(),
            "mu_mean": mu_m, "mu_std": mu_s,
            "transition_gamma_r_abs_mean": g_m, "transition_gamma_r_abs_std": g_s,
            "transitions": g.len(), "runs": mine.len(),
            "static_threshold_mean": st_m, "static_threshold_std": st_s, "static_thresholds": st.len(),
            "selected": mine.iter().map(|r| r.run.selected).collect::<Vec<_>>(),
            "snap_through": mine.iter().map(|r| r.run.snap_through).collect::<Vec<_>>(),
        }));
    }
    let mu_all: Vec<f64> = runs.iter().map(|r| r.mu).collect();
    let (_, mu_sd) = mean_std(&mu_all);
    let mu_bar = limit.mu_mean;
    // The continuum theory at the measured μ: κ̃_R with the lattice κ = √3κ_m/2 and with
    // Eq. kappamtokappa's κ_m/(2√3); the l = 2 threshold and the critical point.
    let theory = |kappa: f64, name: &str| -> anyhow::Result<serde_json::Value> {
        let kr = kappa / mu_bar;
        // No critical point with 0 ≤ α̃* ≤ 1 at large κ̃_R: recorded, not an error.
        let (g_star, a_star, why) = match critical_point(kr) {
            Ok((g, a)) => (Some(g.abs()), Some(a), None),
            Err(e) => (None, None, Some(e.to_string())),
        };
        Ok(json!({"kappa": name, "kappa_value": kappa, "kappa_r": kr,
                  "l2_threshold_gamma_r_abs": limit.l2_threshold(kappa),
                  "gamma_c2": GAMMA_C2,
                  "critical_gamma_r_abs": g_star, "critical_alpha": a_star,
                  "no_critical_point": why}))
    };
    let th = [
        theory(lattice_kappa(2.5), "lattice √3κ_m/2")?,
        theory(paper_kappa(2.5), "Eq. kappamtokappa κ_m/(2√3)")?,
    ];
    let extrapolated = limit.linear.map(|(c0, _, se)| (c0, se));
    ctx.data("per_edge", &per_edge);
    ctx.data(
        "extrapolation",
        json!({
            "variable": "mean edge ā of each mesh",
            "linear": limit.linear.map(|(c0, c1, se)| json!({"intercept": c0, "slope": c1, "intercept_se": se})),
            "quadratic": limit.quadratic.map(|(c0, se)| json!({"intercept": c0, "intercept_se": se})),
            "model_spread": match (limit.linear, limit.quadratic) {
                (Some((l, _, _)), Some((q, _))) => Some((l - q).abs()),
                _ => None,
            },
        }),
    );
    ctx.data("mu", json!({"mean": mu_bar, "std": mu_sd}));
    ctx.data("theory", &th);
    if let Some((g0, se)) = extrapolated {
        let gaps: Vec<serde_json::Value> = th
            .iter()
            .map(|t| {
                json!({"kappa": t["kappa"],
                       "gap_to_critical": t["critical_gamma_r_abs"].as_f64().map(|g| g0 - g),
                       "gap_to_l2_threshold": t["l2_threshold_gamma_r_abs"].as_f64().map(|g| g0 - g),
                       "extrapolation_se": se})
            })
            .collect();
        ctx.data("gap", gaps);
    }
    ctx.data("runs", &runs);

    // a: transition against ā with the extrapolation and the theory's lines; b: μ against ā;
    // c: the strain against |γ̃_R| per spacing (seed 1).
    let amax = runs.iter().map(|r| r.edge_mean).fold(0.0, f64::max) * 1.1;
    let mut tr = Chart::new(
        "a  transition against mesh spacing",
        Axis::lin("mean edge ā").range(0.0, amax),
        Axis::lin("|γ̃_R| at the transition"),
    )
    .with(Series::points("runs (each seed)", pts.clone(), color(0)))
    .with(Series::points(
        "static K_2 linear zero (each seed)",
        runs.iter()
            .filter_map(|r| r.static_threshold.map(|g| (r.edge_mean, g)))
            .collect(),
        color(5),
    ));
    if let Some((c0, c1, _)) = limit.linear {
        tr = tr.with(Series::line(
            "linear extrapolation",
            vec![(0.0, c0), (amax, c0 + c1 * amax)],
            color(0),
        ));
    }
    for (i, t) in th.iter().enumerate() {
        let l2 = t["l2_threshold_gamma_r_abs"].as_f64().unwrap_or(f64::NAN);
        // Short legend names (the JSON names the κ in full): the κ̃_R each line uses.
        let k = format!("κ̃_R = {:.2}", t["kappa_r"].as_f64().unwrap_or(f64::NAN));
        if let Some(g) = t["critical_gamma_r_abs"].as_f64() {
            tr = tr.with(Series::dashed(
                &format!("critical point, {k}"),
                vec![(0.0, g), (amax, g)],
                color(i + 1),
            ));
        }
        tr = tr.with(Series::dashed(
            &format!("l = 2 threshold, {k}"),
            vec![(0.0, l2), (amax, l2)],
            color(i + 3),
        ));
    }
    tr.legend = Legend::Outside;
    let mut mu = Chart::new(
        "b  measured μ (k_m ∝ a³)",
        Axis::lin("mean edge ā").range(0.0, amax),
        Axis::lin("μ"),
    )
    .with(Series::points(
        "spheroid calibration",
        runs.iter().map(|r| (r.edge_mean, r.mu)).collect(),
        color(2),
    ));
    mu.legend = Legend::UpperLeft;
    let mut br = Chart::new(
        "c  shape against activity (seed 1)",
        Axis::lin("|γ̃_R|"),
        Axis::lin("signed strain (> 0 prolate)"),
    );
    for (i, r) in runs.iter().filter(|r| r.seed == seeds[0]).enumerate() {
        let mut s = Series::line(
            &format!("ā = {:.3}", r.edge_mean),
            r.run
                .steps
                .iter()
                .filter(|s| s.converged)
                .map(|s| (s.gamma_r_abs, s.signed_strain))
                .collect(),
            plot::viridis(i as f64 / (edges.len().max(2) - 1) as f64),
        );
        s.style = plot::Style::LinePoints;
        br = br.with(s);
    }
    br.legend = Legend::Outside;
    plot::save(ctx, "", 1, 3, &[tr, mu, br])?;
    Ok(())
}
