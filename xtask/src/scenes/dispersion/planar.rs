//! Scenes of the planar half-space: Fig. 2e (phase diagram) and Fig. 2f (dispersion curves).

use super::super::Scene;
use crate::ctx::Ctx;
use crate::plot::{self, Axis, CellMap, Chart, Legend, Series, color};
use elastocap_dispersion::planar::{self, Params};
use plotters::style::RGBColor;
use serde_json::json;

/// The κ̃_γ of the Fig. 2f curves (and the coloured bars of Fig. 2e): stable above the
/// negative-group-velocity tip, inside it, at the threshold κ̃*, and unstable below.
const FIG2F_KAPPAS: [(f64, &str); 5] = [
    (0.1, "κ̃_γ = 0.1"),
    (0.045, "κ̃_γ = 0.045"),
    (1.0 / 27.0, "κ̃_γ = κ̃* = 1/27"),
    (0.03, "κ̃_γ = 0.03"),
    (0.02, "κ̃_γ = 0.02"),
];

const STABLE: RGBColor = RGBColor(200, 222, 245);
const NGV: RGBColor = RGBColor(170, 170, 170);
const UNSTABLE: RGBColor = RGBColor(120, 200, 120);
const LEAKY: RGBColor = RGBColor(255, 255, 255);

pub(super) fn scenes() -> Vec<Scene> {
    vec![
        Scene {
            name: "fig2e",
            figure: "Fig. 2e",
            about: "half-space phase diagram: stable, negative group velocity, unstable, in κ̃_γ (log) and q̃_γ",
            run: fig2e,
        },
        Scene {
            name: "fig2f",
            figure: "Fig. 2f",
            about: "planar dispersion Re ω̃_γ (solid) and Im ω̃_γ (dashed) against q̃_γ for several κ̃_γ",
            run: fig2f,
        },
    ]
}

fn kappa_color(i: usize) -> RGBColor {
    color(i)
}

fn fig2e(ctx: &mut Ctx) -> anyhow::Result<()> {
    let (q_star, k_star) = planar::critical_point();
    let reg = planar::neg_group_velocity_region()?;
    let (nq, nk) = if ctx.quick { (60, 40) } else { (320, 220) };
    let (q_lo, q_hi) = (0.0, 6.0);
    let (k_lo, k_hi): (f64, f64) = (1e-3, 1.0);
    ctx.param("q_range", [q_lo, q_hi]);
    ctx.param("kappa_range", [k_lo, k_hi]);
    ctx.param("cells", [nq, nk]);

    // (q̃, κ̃) map, classified at each cell centre
    let pb = ctx.progress(nk as u64, "fig2e cells");
    let mut colors = Vec::with_capacity(nq * nk);
    let mut classes = Vec::with_capacity(nq * nk);
    for iy in 0..nk {
        let k = k_lo * (k_hi / k_lo).powf((iy as f64 + 0.5) / nk as f64);
        for ix in 0..nq {
            let q = q_lo + (q_hi - q_lo) * (ix as f64 + 0.5) / nq as f64;
            let class = if k >= planar::leaky_kappa(q) {
                "leaky"
            } else if k < planar::unstable_kappa(q) {
                "unstable"
            } else if Params::active(k).domega2_dq(q)? < 0.0 {
                "negative group velocity"
            } else {
                "stable"
            };
            colors.push(Some(match class {
                "leaky" => LEAKY,
                "unstable" => UNSTABLE,
                "stable" => STABLE,
                _ => NGV,
            }));
            classes.push(class);
        }
        pb.inc(1);
    }
    pb.finish_and_clear();

    // boundary curves
    let nline = if ctx.quick { 60 } else { 400 };
    let grid = |a: f64, b: f64| (0..=nline).map(move |i| a + (b - a) * i as f64 / nline as f64);
    let unstable: Vec<(f64, f64)> = grid(2.0 + 1e-9, q_hi)
        .map(|q| (q, planar::unstable_kappa(q)))
        .collect();
    // the cutoff curve enters the plot where κ̃_c(q̃) = k_hi, i.e. at the cutoff of κ̃ = k_hi
    let q_enter = Params::active(k_hi).cutoff()?.unwrap_or(q_lo);
    let leaky: Vec<(f64, f64)> = grid(q_enter, q_hi)
        .map(|q| (q, planar::leaky_kappa(q)))
        .collect();
    let mut ngv_edge = Vec::new();
    for q in grid(reg.q_onset * (1.0 + 1e-9), q_star * (1.0 - 1e-9)) {
        if let Some(k) = planar::neg_group_velocity_kappa(q)? {
            ngv_edge.push((q, k));
        }
    }
    ctx.data("unstable_edge", &unstable);
    ctx.data("leaky_edge", &leaky);
    ctx.data("neg_group_velocity_edge", &ngv_edge);
    ctx.data(
        "thresholds",
        json!({"q_star": q_star, "kappa_star": k_star, "kappa_max": reg.kappa_max,
               "q_at_kappa_max": reg.q_at_kappa_max, "q_onset": reg.q_onset}),
    );
    ctx.data("cell_classes", &classes);

    let legend = vec![
        ("stable".to_string(), STABLE),
        ("dω̃/dq̃ < 0".to_string(), NGV),
        ("unstable".to_string(), UNSTABLE),
        ("leaky (no surface wave)".to_string(), LEAKY),
    ];
    let mut map = Chart::new(
        "e  phase plane (q̃_γ, κ̃_γ)",
        Axis::lin("q̃_γ = q|γ|/μ").range(q_lo, q_hi),
        Axis::log("κ̃_γ = κμ²/|γ|³").range(k_lo, k_hi),
    );
    map.cells = Some(CellMap {
        x: (q_lo, q_hi),
        y: (k_lo, k_hi),
        nx: nq,
        ny: nk,
        colors,
        legend: legend.clone(),
    });
    map.legend = Legend::UpperRight;
    map = map
        .with(Series::line(
            "κ̃_u = (q̃ − 2)/q̃³",
            unstable,
            RGBColor(30, 110, 30),
        ))
        .with(Series::line("dω̃/dq̃ = 0", ngv_edge, RGBColor(60, 60, 60)))
        .with(Series::dashed(
            "cutoff κ̃ = (1 + q̃)/q̃³",
            leaky,
            RGBColor(60, 90, 160),
        ))
        .with(Series::points(
            "(q̃*, κ̃*)",
            vec![(q_star, k_star)],
            RGBColor(0, 0, 0),
        ))
        .with(
            Series::points(
                "tip",
                vec![(reg.q_at_kappa_max, reg.kappa_max)],
                RGBColor(90, 90, 90),
            )
            .unlabelled(),
        );
    for (i, (k, _)) in FIG2F_KAPPAS.iter().enumerate() {
        map =
            map.with(Series::dashed("", vec![(q_lo, *k), (q_hi, *k)], kappa_color(i)).unlabelled());
    }

    // the one-dimensional diagram: what happens somewhere in q̃ at each κ̃
    let nbar = if ctx.quick { 60 } else { 400 };
    let bar_colors: Vec<Option<RGBColor>> = (0..nbar)
        .map(|i| {
            let k = k_lo * (k_hi / k_lo).powf((i as f64 + 0.5) / nbar as f64);
            Some(if k < k_star {
                UNSTABLE
            } else if k < reg.kappa_max {
                NGV
            } else {
                STABLE
            })
        })
        .collect();
    let mut bar = Chart::new(
        "e  1-D phase diagram in κ̃_γ",
        Axis::log("κ̃_γ").range(k_lo, k_hi),
        Axis::lin("").range(0.0, 1.0),
    );
    bar.cells = Some(CellMap {
        x: (k_lo, k_hi),
        y: (0.0, 1.0),
        nx: nbar,
        ny: 1,
        colors: bar_colors,
        legend: legend[..3].to_vec(),
    });
    bar.legend = Legend::UpperRight;
    for (i, (k, name)) in FIG2F_KAPPAS.iter().enumerate() {
        bar = bar.with(Series::line(
            name,
            vec![(*k, 0.0), (*k, 0.55)],
            kappa_color(i),
        ));
    }
    bar = bar
        .label((k_star * 0.55, 0.75), "κ̃*", RGBColor(0, 0, 0))
        .label((reg.kappa_max * 1.05, 0.75), "κ̃_max", RGBColor(0, 0, 0));
    plot::save(ctx, "", 1, 2, &[bar, map])
}

fn fig2f(ctx: &mut Ctx) -> anyhow::Result<()> {
    let n = if ctx.quick { 80 } else { 800 };
    let q_hi = 5.0;
    ctx.param("q_max", q_hi);
    ctx.param("points_per_curve", n);
    ctx.param(
        "kappas",
        FIG2F_KAPPAS.iter().map(|k| k.0).collect::<Vec<_>>(),
    );
    let mut re_chart = Chart::new(
        "f  Re ω̃_γ (solid), Im ω̃_γ (dashed)",
        Axis::lin("q̃_γ").range(0.0, q_hi),
        Axis::lin("ω̃_γ = ω√(ργ²/μ³)"),
    );
    re_chart.legend = Legend::UpperLeft;
    let mut data = Vec::new();
    for (i, (k, name)) in FIG2F_KAPPAS.iter().enumerate() {
        let par = Params::active(*k);
        let cutoff = par.cutoff()?.unwrap_or(f64::INFINITY);
        let (mut re, mut im) = (Vec::new(), Vec::new());
        let mut rows = Vec::new();
        for j in 1..=n {
            let q = q_hi * j as f64 / n as f64;
            if q >= cutoff {
                break;
            }
            let w = par.omega(q)?;
            // a NaN breaks each line where the other part carries the mode
            re.push((q, if w.im > 0.0 { f64::NAN } else { w.re }));
            im.push((q, if w.im > 0.0 { w.im } else { f64::NAN }));
            rows.push([q, w.re, w.im]);
        }
        // the band edges, where ω̃ = 0 exactly, keep the curves closed
        if let Some((q1, q2)) = planar::unstable_band(*k)? {
            for q in [q1, q2] {
                if q < q_hi {
                    re.push((q, 0.0));
                    im.push((q, 0.0));
                }
            }
        }
        re.sort_by(|a, b| a.0.total_cmp(&b.0));
        im.sort_by(|a, b| a.0.total_cmp(&b.0));
        re_chart = re_chart
            .with(Series::line(name, re, kappa_color(i)))
            .with(Series::dashed("", im, kappa_color(i)).unlabelled());
        data.push(json!({"kappa_gamma": k, "cutoff": cutoff, "q_re_im": rows}));
    }
    ctx.data("curves", data);
    plot::save(ctx, "", 1, 1, &[re_chart])
}
