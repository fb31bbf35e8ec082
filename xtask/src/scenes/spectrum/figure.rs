//! The figure of the `spectrum` scene: (a) the Hessian spectrum against |γ̃_R| with the
//! predicted l = 2 thresholds, (b) κ_eff against κ_m, (c) the static K_2 along the sweep.

use super::{ALPHA_M, CurveRow, RADIUS, STATIC_LS, Statics, l_color};
use crate::ctx::Ctx;
use crate::plot::{self, Axis, Chart, Legend, Series};
use elastocap_springs::continuum::{lattice_kappa, paper_kappa};
use elastocap_springs::spectrum::SpectrumStep;
use plotters::prelude::RGBColor;

/// What the figure shows.
#[derive(Clone, Copy)]
pub(super) struct Figure<'a> {
    pub steps: &'a [SpectrumStep],
    /// (name, μ, γ_c) of each predicted threshold.
    pub predictions: &'a [(String, f64, f64)],
    pub fold_gamma: Option<f64>,
    /// γ where the lowest l = 2 eigenvalue extrapolates to zero.
    pub zero: Option<f64>,
    pub mu_pinned: f64,
    pub curve: &'a [CurveRow],
    /// Best proportional κ_eff = c κ_m of the l = 2 quintet.
    pub best_ratio: f64,
    /// (γ, K_2, K_3) along the sweep.
    pub k_track: &'a [(f64, f64, f64)],
    pub statics: &'a Statics,
    pub vertices: usize,
    pub quick: bool,
}

/// Draws the figure into the scene's SVG and PNG.
pub(super) fn draw(ctx: &mut Ctx, f: &Figure) -> anyhow::Result<()> {
    let Figure {
        steps,
        predictions,
        fold_gamma,
        zero,
        mu_pinned,
        curve,
        best_ratio: c,
        k_track,
        statics,
        vertices,
        quick,
    } = *f;
    let abs_gr = |g: f64| g.abs() / (mu_pinned * RADIUS);
    // The picture: eigenvalue against |γ̃_R| per l, and the predicted thresholds.
    let mut by_l: std::collections::BTreeMap<u32, Vec<(f64, f64)>> = Default::default();
    let mut after: Vec<(f64, f64)> = Vec::new();
    for s in steps {
        let Some(sp) = &s.spectrum else { continue };
        for m in &sp.modes {
            let p = (abs_gr(s.record.gamma_stress), m.eigenvalue);
            if s.record.snap_through {
                after.push(p);
            } else {
                by_l.entry(m.harmonics.dominant_l).or_default().push(p);
            }
        }
    }
    let ymax = by_l.values().flatten().map(|p| p.1).fold(0.0f64, f64::max) * 1.05;
    let xmax = predictions
        .iter()
        .map(|p| abs_gr(p.2))
        .chain(fold_gamma.map(abs_gr))
        .fold(0.0f64, f64::max)
        * 1.08;
    let mut chart = Chart::new(
        &format!(
            "a  Hessian spectrum, {}-vertex ball{}, α_m = {ALPHA_M}",
            vertices,
            if quick { ", quick" } else { "" }
        ),
        Axis::lin(&format!(
            "|γ̃_R| = |γ|/(μR), μ = μ_pin = {mu_pinned:.2} (pinned boundary)"
        ))
        .range(0.0, xmax),
        Axis::lin("eigenvalue of the Hessian").range(-0.05 * ymax, ymax),
    );
    chart.legend = Legend::Outside;
    for (l, pts) in &by_l {
        chart = chart.with(Series::points(
            &format!("l = {l}"),
            pts.clone(),
            l_color(*l),
        ));
    }
    if !after.is_empty() {
        chart = chart.with(Series::points(
            "after the snap (any l)",
            after,
            plot::color(7),
        ));
    }
    for (i, (name, _, g)) in predictions.iter().enumerate() {
        let xg = abs_gr(*g);
        let line = vec![(xg, -0.05 * ymax), (xg, ymax)];
        chart = chart.with(Series::dashed(
            // The static l = 2 threshold of Eq. DispersionSphere with these μ and κ (short:
            // the key beside the plot has about 35 characters).
            &format!("l = 2: {} ({xg:.2})", name.replace("μ pinned", "μ_pin")),
            line,
            plot::color(8 + i),
        ));
    }
    if let Some(g) = fold_gamma {
        let xg = abs_gr(g);
        chart = chart.with(Series::line(
            &format!("fold of the sweep ({xg:.2})"),
            vec![(xg, -0.05 * ymax), (xg, ymax)],
            RGBColor(0, 0, 0),
        ));
    }
    if let Some(z) = zero {
        let xg = abs_gr(z);
        chart = chart.with(Series::points(
            &format!("l = 2 extrapolated to 0 ({xg:.2})"),
            vec![(xg, 0.0)],
            RGBColor(0, 0, 0),
        ));
    }
    // Panel b: κ_eff of the l = 2 quintet against κ_m, beside the two constant ratios.
    let kmax = curve.iter().map(|r| r.0).fold(0.0f64, f64::max) * 1.05;
    let ratio_line = |c: f64| vec![(0.0, 0.0), (kmax, c * kmax)];
    let mut kchart = Chart::new(
        "b  κ_eff of the ball against κ_m: l = 2 quintet, static K_l",
        Axis::lin("κ_m").range(0.0, kmax),
        Axis::lin("κ_eff").range(0.0, (lattice_kappa(1.0) * kmax).max(1e-12)),
    );
    kchart.legend = Legend::Outside;
    let mut measured = Series::line(
        "measured (l = 2 quintet)",
        curve.iter().map(|r| (r.0, r.1)).collect(),
        RGBColor(0, 0, 0),
    );
    measured.style = plot::Style::LinePoints;
    kchart = kchart
        .with(measured)
        .with(Series::dashed(
            "lattice √3κ_m/2",
            ratio_line(lattice_kappa(1.0)),
            plot::color(10),
        ))
        .with(Series::dashed(
            "Eq. kappamtokappa κ_m/(2√3)",
            ratio_line(paper_kappa(1.0)),
            plot::color(9),
        ))
        .with(Series::dashed(
            &format!("best proportional ({c:.3} κ_m)"),
            ratio_line(c),
            plot::color(7),
        ));
    for (i, &l) in STATIC_LS.iter().enumerate() {
        let mut st = Series::line(
            &format!("static K_{l} (l = {l})"),
            curve.iter().map(|r| (r.0, r.4[i])).collect(),
            l_color(l),
        );
        st.style = plot::Style::LinePoints;
        kchart = kchart.with(st);
    }
    // Panel c: the static stiffness along the sweep, and K_2's tangent at λ_m = 1.
    let kpts = |f: fn(&(f64, f64, f64)) -> f64| -> Vec<(f64, f64)> {
        k_track.iter().map(|t| (abs_gr(t.0), f(t))).collect()
    };
    let k2max = k_track.iter().map(|t| t.1).fold(statics.kk[0], f64::max) * 1.1;
    let zx = abs_gr(statics.zero);
    let cmax = zx.max(fold_gamma.map_or(0.0, abs_gr)) * 1.1;
    let mut sc = Chart::new(
        &format!(
            "c  static K_2 along the sweep (μ = K_2(κ_m = 0)/3.8 = {:.3})",
            statics.mu
        ),
        Axis::lin("|γ̃_R| (μ pinned)").range(0.0, cmax.max(1e-9)),
        Axis::lin("K_2, pressure per normal displacement").range(0.0, k2max),
    );
    sc.legend = Legend::Outside;
    let mut k2 = Series::line("K_2 (κ_m on)", kpts(|t| t.1), l_color(2));
    k2.style = plot::Style::LinePoints;
    sc = sc.with(k2).with(Series::dashed(
        &format!("tangent at λ_m = 1, zero at {zx:.2}"),
        vec![(abs_gr(0.0), statics.kk[0]), (zx, 0.0)],
        RGBColor(0, 0, 0),
    ));
    if let Some(z) = zero {
        let xg = abs_gr(z);
        sc = sc.with(Series::points(
            &format!("l = 2 eigenvalue's zero ({xg:.2})"),
            vec![(xg, 0.0)],
            RGBColor(0, 0, 0),
        ));
    }
    if let Some(g) = fold_gamma {
        let xg = abs_gr(g);
        sc = sc.with(Series::line(
            &format!("fold of the sweep ({xg:.2})"),
            vec![(xg, 0.0), (xg, k2max)],
            RGBColor(0, 0, 0),
        ));
    }
    // Wider than one panel: the key outside names five thresholds.
    let grid = plot::Grid {
        rows: 3,
        cols: 1,
        charts: &[chart, kchart, sc],
    };
    plot::save_custom(ctx, "", (860, 1320), &grid)?;
    Ok(())
}
