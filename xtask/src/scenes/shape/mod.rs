//! Scenes of the shape area: ellipsoid shapes, worm/pancake phase diagrams and energy
//! landscapes (Fig. 3a–c, 3f and the Methods figures on κ̃_R and the Gent model).
//!
//! Size: six scenes that share one phase-diagram helper (`diagram`) and its data layout.
//!
//! κ̃_R = 0.3 throughout Fig. 3 (the value of the Fig. 3e fit, Methods "Numerical Methods").

use super::Scene;
use crate::ctx::Ctx;
use crate::plot::{self, Axis, CellMap, Chart, Legend, Series, color};
use elastocap_shape::{
    Ellipsoid, Gent, LineKind, MinimaOptions, MooneyRivlin, Phase, Shape, StrainEnergy,
    TraceOptions, TransitionLine, Window, critical_point, critical_point_along, phase_grid,
    transition_lines,
};
use plotters::style::RGBColor;
use serde_json::json;

mod cylinder;

pub(super) fn scenes() -> Vec<Scene> {
    let v = vec![
        Scene {
            name: "fig3a",
            figure: "Fig. 3a",
            about: "uniaxial ellipsoids of stretch λ: worms (λ > 1) and pancakes (λ < 1)",
            run: fig3a,
        },
        Scene {
            name: "fig3b",
            figure: "Fig. 3b",
            about: "worm/pancake phase diagram in α̃ × |γ̃_R| at κ̃_R = 0.3 with the transition lines",
            run: fig3b,
        },
        Scene {
            name: "fig3c",
            figure: "Fig. 3c",
            about: "energy landscapes F̃(λ) across the three first-order lines of Fig. 3b",
            run: fig3c,
        },
        Scene {
            name: "fig3f",
            figure: "Fig. 3f",
            about: "initial anisotropy λ₀ splits the critical point; Ising-like cut |γ̃_R| × λ₀",
            run: fig3f,
        },
        Scene {
            name: "figS-varying-kappa",
            figure: "Methods fig. VaryingKappa",
            about: "transition lines and the critical point moving with κ̃_R",
            run: fig_varying_kappa,
        },
        Scene {
            name: "figS-gent",
            figure: "Methods fig. PhasePlaneGent",
            about: "Gent model: κ̃_R × |γ̃_R| at β = 0 and β > 0; β × |γ̃_R| below and above κ̃_R*",
            run: fig_gent,
        },
    ];
    v.into_iter().chain(cylinder::scenes()).collect()
}

const KAPPA: f64 = 0.3;

fn mr(kappa_r: f64, lambda0: f64) -> impl Fn(f64) -> Ellipsoid<MooneyRivlin> + Sync + Copy {
    move |alpha| Ellipsoid {
        material: MooneyRivlin { alpha },
        kappa_r,
        gamma_r: 0.0,
        lambda0,
    }
}

fn phase_color(p: Phase) -> Option<RGBColor> {
    match p {
        Phase::Minimum(Shape::Sphere) => Some(RGBColor(225, 225, 225)),
        Phase::Minimum(Shape::Worm) => Some(RGBColor(253, 205, 150)),
        Phase::Minimum(Shape::Pancake) => Some(RGBColor(165, 205, 235)),
        Phase::Runaway => Some(RGBColor(240, 170, 170)),
        _ => None,
    }
}

fn phase_name(p: Phase) -> &'static str {
    match p {
        Phase::Minimum(Shape::Sphere) => "sphere",
        Phase::Minimum(Shape::Worm) => "worm",
        Phase::Minimum(Shape::Pancake) => "pancake",
        Phase::Runaway => "runaway",
        _ => "none",
    }
}

fn line_name(k: LineKind) -> String {
    match k {
        LineKind::FirstOrder { low, high } => format!("first-order {low:?}–{high:?}"),
        LineKind::Spinodal { lost } => format!("spinodal ({lost:?} lost)"),
        LineKind::SphereStability => "sphere stability A₂ = 0".into(),
    }
}

struct Diagram {
    chart: Chart,
    data: serde_json::Value,
    lines: Vec<TransitionLine>,
}

/// A phase diagram in the plane (p, |γ̃_R|) with its transition lines; `xlabel` names p.
#[allow(clippy::too_many_arguments)]
fn diagram<M: StrainEnergy>(
    ctx: &Ctx,
    title: &str,
    xlabel: &str,
    make: impl Fn(f64) -> Ellipsoid<M> + Sync + Copy,
    x: (f64, f64),
    abs_gamma: (f64, f64),
    n: usize,
    critical: Option<(f64, f64)>,
) -> anyhow::Result<Diagram> {
    let (nx, ny) = (n, n);
    let xs: Vec<f64> = (0..nx)
        .map(|i| x.0 + (x.1 - x.0) * (i as f64 + 0.5) / nx as f64)
        .collect();
    let gs: Vec<f64> = (0..ny)
        .map(|i| -(abs_gamma.0 + (abs_gamma.1 - abs_gamma.0) * (i as f64 + 0.5) / ny as f64))
        .collect();
    let opts = MinimaOptions::default();
    let pb = ctx.progress(2, title);
    let grid = phase_grid(make, &xs, &gs, &opts)?;
    pb.inc(1);
    let trace = TraceOptions {
        max_step: if ctx.quick { 0.03 } else { 0.005 },
        seeds: if ctx.quick { (6, 30) } else { (16, 80) },
        ..Default::default()
    };
    let win = Window {
        x,
        gamma: (-abs_gamma.0, -abs_gamma.1),
    };
    let lines = transition_lines(make, &win, &trace)?;
    pb.finish_and_clear();

    let mut present: Vec<Phase> = Vec::new();
    for p in &grid.phases {
        if !present.contains(p) {
            present.push(*p);
        }
    }
    let cells = CellMap {
        x,
        y: abs_gamma,
        nx,
        ny,
        colors: grid.phases.iter().map(|&p| phase_color(p)).collect(),
        legend: present
            .iter()
            .filter_map(|&p| phase_color(p).map(|c| (phase_name(p).to_string(), c)))
            .collect(),
    };
    let mut chart = Chart::new(
        title,
        Axis::lin(xlabel).range(x.0, x.1),
        Axis::lin("|γ̃_R|").range(abs_gamma.0, abs_gamma.1),
    );
    chart.cells = Some(cells);
    chart.legend = Legend::UpperLeft;
    let mut seen = Vec::new();
    let (wx, wg) = (x.1 - x.0, abs_gamma.1 - abs_gamma.0);
    for l in &lines {
        let mut pts: Vec<(f64, f64)> = l.points.iter().map(|p| (p.x, -p.gamma_r)).collect();
        // A first-order line that stalls just short of a known critical point (the λ₀ cut,
        // which the tracer cannot close by itself) is drawn up to it.
        if let (Some((cx, cg)), LineKind::FirstOrder { .. }) = (critical, l.kind) {
            let near = |p: &(f64, f64)| ((p.0 - cx) / wx).hypot((p.1 + cg) / wg) < 0.05;
            if pts.last().is_some_and(near) && pts.last() != Some(&(cx, -cg)) {
                pts.push((cx, -cg));
            } else if pts.first().is_some_and(near) && pts.first() != Some(&(cx, -cg)) {
                pts.insert(0, (cx, -cg));
            }
        }
        let (name, s) = match l.kind {
            LineKind::FirstOrder { .. } => (
                "first-order",
                Series::line("first-order", pts, RGBColor(0, 0, 0)),
            ),
            LineKind::Spinodal { .. } => (
                "spinodal",
                Series::dashed("spinodal", pts, RGBColor(90, 90, 90)),
            ),
            LineKind::SphereStability => (
                "A₂ = 0",
                Series::dashed("A₂ = 0", pts, RGBColor(160, 160, 160)),
            ),
        };
        let s = if seen.contains(&name) {
            s.unlabelled()
        } else {
            s
        };
        seen.push(name);
        chart = chart.with(s);
    }
    if let Some((cx, cg)) = critical {
        chart = chart.with(Series::points("critical point", vec![(cx, -cg)], color(3)));
    }
    let data = json!({
        "x": xs,
        "gamma_r": gs,
        "phases": grid.phases.iter().map(|&p| phase_name(p)).collect::<Vec<_>>(),
        "lines": lines.iter().map(|l| json!({
            "kind": line_name(l.kind),
            "x": l.points.iter().map(|p| p.x).collect::<Vec<_>>(),
            "gamma_r": l.points.iter().map(|p| p.gamma_r).collect::<Vec<_>>(),
            "lambdas": l.points.iter().map(|p| p.lambdas.clone()).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
        "critical_point": critical.map(|(x, g)| json!({"x": x, "gamma_r": g})),
    });
    Ok(Diagram { chart, data, lines })
}

fn fig3a(ctx: &mut Ctx) -> anyhow::Result<()> {
    let lambdas: [f64; 7] = [0.4, 0.6, 0.8, 1.0, 1.3, 1.7, 2.2];
    ctx.param("lambdas", lambdas);
    ctx.param("radii", "(R/√λ, R/√λ, Rλ), R = 1; outline in the x–z plane");
    let n = if ctx.quick { 60 } else { 240 };
    // Equal aspect: the figure's width follows the row of outlines.
    let width: f64 = lambdas.iter().map(|l| 2.0 * l.powf(-0.5)).sum::<f64>() + 0.45 * 6.0;
    let (x0, x1) = (
        -lambdas[0].powf(-0.5) - 0.5,
        width - lambdas[0].powf(-0.5) + 0.5,
    );
    let (y0, y1) = (-2.9, 2.9);
    let mut chart = Chart::new(
        "a  uniaxial ellipsoids: pancakes (λ < 1), sphere, worms (λ > 1)",
        Axis::lin("x / R").range(x0, x1),
        Axis::lin("z / R").range(y0, y1),
    );
    chart.legend = Legend::None;
    let mut offset = 0.0;
    let mut data = Vec::new();
    for (i, &l) in lambdas.iter().enumerate() {
        let (a, c) = (l.powf(-0.5), l);
        offset += if i == 0 { 0.0 } else { a + 0.45 };
        let pts: Vec<(f64, f64)> = (0..=n)
            .map(|k| {
                let t = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
                (offset + a * t.cos(), c * t.sin())
            })
            .collect();
        let col = if l < 1.0 {
            RGBColor(31, 119, 180)
        } else if l > 1.0 {
            RGBColor(230, 120, 20)
        } else {
            RGBColor(90, 90, 90)
        };
        data.push(json!({"lambda": l, "a": a, "c": c, "center_x": offset}));
        chart = chart
            .with(Series::line(&format!("λ = {l}"), pts, col).unlabelled())
            .label(
                (offset - 0.4, if c < 1.6 { -c - 0.3 } else { c + 0.6 }),
                &format!("λ={l}"),
                RGBColor(0, 0, 0),
            );
        offset += a;
    }
    // Plot area ≈ (width − 94) × (420 − 94) pixels with the chart's margins and label areas.
    let px_w = 94.0 + (x1 - x0) / (y1 - y0) * 326.0;
    ctx.data("ellipsoids", data);
    plot::save_custom(
        ctx,
        "",
        (px_w.round() as u32, 420),
        &plot::Grid {
            rows: 1,
            cols: 1,
            charts: &[chart],
        },
    )
}

fn fig3b(ctx: &mut Ctx) -> anyhow::Result<()> {
    let n = if ctx.quick { 40 } else { 400 };
    let (gs, as_) = critical_point(KAPPA)?;
    ctx.param("kappa_r", KAPPA);
    ctx.param("lambda0", 1.0);
    ctx.param("grid", n);
    ctx.param("critical_point", json!({"alpha": as_, "gamma_r": gs}));
    let t = std::time::Instant::now();
    let mut d = diagram(
        ctx,
        "b  Mooney–Rivlin, κ̃_R = 0.3",
        "α̃",
        mr(KAPPA, 1.0),
        (0.0, 1.0),
        (2.5, 5.0),
        n,
        Some((as_, gs)),
    )?;
    ctx.param("diagram_seconds", t.elapsed().as_secs_f64());
    for (i, (a, g0, g1)) in arrows(&d.lines).iter().enumerate() {
        d.chart = d.chart.with(
            Series::line(
                &format!("arrow {}", i + 1),
                vec![(*a, -g0), (*a, -g1)],
                color(2),
            )
            .unlabelled(),
        );
        d.chart = d
            .chart
            .label((*a + 0.015, -g1), &format!("{}", i + 1), color(2));
    }
    // Zoom on the critical point, where the three weakly first-order lines meet.
    let z = diagram(
        ctx,
        "b (zoom)  the three lines meet at the critical point",
        "α̃",
        mr(KAPPA, 1.0),
        (as_ - 0.1, as_ + 0.1),
        (-gs - 0.006, -gs + 0.003),
        n / 2,
        Some((as_, gs)),
    )?;
    ctx.data("diagram", d.data);
    ctx.data("zoom", z.data);
    // In the zoom the lines reach every corner: the key goes beside the plot.
    let mut zc = z.chart;
    zc.legend = Legend::Outside;
    plot::save(ctx, "", 1, 2, &[d.chart, zc])
}

/// The three arrows of Fig. 3b/3c: (α̃, γ̃ start, γ̃ end) crossing the sphere–pancake,
/// sphere–worm and worm–pancake lines.
fn arrows(lines: &[TransitionLine]) -> Vec<(f64, f64, f64)> {
    let at = |kind: LineKind, a: f64| -> Option<f64> {
        let l = lines.iter().find(|l| l.kind == kind)?;
        l.points.windows(2).find_map(|w| {
            let (p, q) = (&w[0], &w[1]);
            ((p.x - a) * (q.x - a) <= 0.0 && p.x != q.x)
                .then(|| p.gamma_r + (q.gamma_r - p.gamma_r) * (a - p.x) / (q.x - p.x))
        })
    };
    let fo = |low, high| LineKind::FirstOrder { low, high };
    let mut v = Vec::new();
    if let Some(g) = at(fo(Shape::Pancake, Shape::Sphere), 0.15) {
        v.push((0.15, g + 0.2, g - 0.2));
    }
    if let Some(g) = at(fo(Shape::Sphere, Shape::Worm), 0.8) {
        v.push((0.8, g + 0.2, g - 0.2));
    }
    if let Some(g) = at(fo(Shape::Pancake, Shape::Worm), 0.5) {
        v.push((0.5, g + 0.3, g - 0.3));
    }
    v
}

fn fig3c(ctx: &mut Ctx) -> anyhow::Result<()> {
    ctx.param("kappa_r", KAPPA);
    let win = Window {
        x: (0.0, 1.0),
        gamma: (-2.5, -5.0),
    };
    let trace = TraceOptions {
        seeds: if ctx.quick { (6, 30) } else { (12, 60) },
        ..Default::default()
    };
    let lines = transition_lines(mr(KAPPA, 1.0), &win, &trace)?;
    let arrows = arrows(&lines);
    anyhow::ensure!(
        arrows.len() == 3,
        "expected three first-order lines, got {}",
        lines.len()
    );
    let n = if ctx.quick { 150 } else { 800 };
    let titles = [
        "c1  sphere → pancake",
        "c2  sphere → worm",
        "c3  worm → pancake",
    ];
    let gamma_c = -(5.0 + 24.0 * KAPPA) / 4.0;
    let mut charts = Vec::new();
    let mut data = Vec::new();
    for (k, &(alpha, _, _)) in arrows.iter().enumerate() {
        // The exact equal-energy point on this arrow, and its two minima.
        let fo = lines
            .iter()
            .filter(|l| matches!(l.kind, LineKind::FirstOrder { .. }))
            .flat_map(|l| {
                l.points
                    .windows(2)
                    .map(move |w| (l.kind, w[0].clone(), w[1].clone()))
            })
            .find(|(kind, p, q)| {
                let want = [
                    (Shape::Pancake, Shape::Sphere),
                    (Shape::Sphere, Shape::Worm),
                    (Shape::Pancake, Shape::Worm),
                ][k];
                *kind
                    == LineKind::FirstOrder {
                        low: want.0,
                        high: want.1,
                    }
                    && (p.x - alpha) * (q.x - alpha) <= 0.0
                    && p.lambdas.len() == 2
            })
            .ok_or_else(|| anyhow::anyhow!("no line point near α̃ = {alpha}"))?;
        let e0 = mr(KAPPA, 1.0)(alpha);
        let (g, la, lb) = elastocap_shape::first_order_point(
            &e0,
            fo.1.gamma_r,
            fo.1.lambdas[0],
            fo.1.lambdas[1],
            1e-14,
        )
        .ok_or_else(|| anyhow::anyhow!("first-order solve failed at α̃ = {alpha}"))?;
        // Stay inside the bistable band: the sphere is lost at A₂ = 0 (γ̃ = γ̃_c).
        let delta = if k < 2 {
            0.6 * (g - gamma_c).abs()
        } else {
            0.15
        };
        let (lo, hi) = (la.min(1.0) / 1.12, lb.max(1.0) * 1.12);
        let mut chart = Chart::new(
            &format!("{}  (α̃ = {alpha})", titles[k]),
            Axis::log("λ").range(lo, hi),
            Axis::lin("F̃(λ) − F̃(1)"),
        );
        chart.legend = Legend::UpperLeft;
        let mut rows = Vec::new();
        for (i, gg) in [g + delta, g, g - delta].into_iter().enumerate() {
            let mut e = e0;
            e.gamma_r = gg;
            let f1 = e.energy(1.0);
            let pts: Vec<(f64, f64)> = (0..=n)
                .map(|j| {
                    let l = lo * (hi / lo).powf(j as f64 / n as f64);
                    (l, e.energy(l) - f1)
                })
                .collect();
            let minima = e.minima(&MinimaOptions::default())?;
            rows.push(
                json!({"gamma_r": gg, "lambda": pts.iter().map(|p| p.0).collect::<Vec<_>>(),
                "energy_minus_sphere": pts.iter().map(|p| p.1).collect::<Vec<_>>(),
                "minima": minima.minima.iter().map(|m| m.lambda).collect::<Vec<_>>()}),
            );
            let label = match i {
                0 => format!("|γ̃_R| = {:.5} (before)", -gg),
                1 => format!("|γ̃_R| = {:.5} (on the line)", -gg),
                _ => format!("|γ̃_R| = {:.5} (after)", -gg),
            };
            let col = [color(0), RGBColor(0, 0, 0), color(3)][i];
            chart = chart.with(Series::line(&label, pts, col));
        }
        data.push(
            json!({"alpha": alpha, "gamma_r_line": g, "minima_on_line": [la, lb], "curves": rows}),
        );
        charts.push(chart);
    }
    ctx.data("landscapes", data);
    plot::save(ctx, "", 1, 3, &charts)
}

fn fig3f(ctx: &mut Ctx) -> anyhow::Result<()> {
    let n = if ctx.quick { 30 } else { 200 };
    let (gs, as_) = critical_point(KAPPA)?;
    ctx.param("kappa_r", KAPPA);
    ctx.param("grid", n);
    ctx.param("ising_cut_alpha", as_);
    let mut charts = Vec::new();
    let mut data = serde_json::Map::new();
    for (tag, l0) in [("worm_lambda0_1.05", 1.05), ("pancake_lambda0_0.95", 0.95)] {
        ctx.param(tag, l0);
        let d = diagram(
            ctx,
            &format!("f  λ₀ = {l0}, κ̃_R = 0.3"),
            "α̃",
            mr(KAPPA, l0),
            (0.0, 1.0),
            (2.5, 5.0),
            n,
            None,
        )?;
        data.insert(tag.into(), d.data);
        charts.push(d.chart);
    }
    // Ising-like cut through the critical point: α̃ = α̃*, λ₀ as the field.
    let make = move |l0: f64| Ellipsoid {
        material: MooneyRivlin { alpha: as_ },
        kappa_r: KAPPA,
        gamma_r: 0.0,
        lambda0: l0,
    };
    let d = diagram(
        ctx,
        "f  Ising-like cut at α̃ = α̃*, κ̃_R = 0.3",
        "λ₀",
        make,
        (0.9, 1.1),
        (2.5, 4.0),
        n,
        Some((1.0, gs)),
    )?;
    data.insert("ising_cut".into(), d.data);
    charts.insert(0, d.chart);
    ctx.data("diagrams", data);
    charts.push(end_point_path(ctx, as_, gs)?);
    plot::save(ctx, "", 2, 2, &charts)
}

/// The split critical points: for λ₀ ≠ 1 the critical point becomes the end point of the single
/// first-order line (F' = F'' = F''' = 0), leaving (α̃*, γ̃_R*) like (λ₀ − 1)^{1/3}; at
/// λ₀ = 1.05 and 0.95 it has already left α̃ ∈ [0, 1], so the path is drawn for small |λ₀ − 1|.
fn end_point_path(ctx: &mut Ctx, as_: f64, gs: f64) -> anyhow::Result<Chart> {
    let m = if ctx.quick { 8 } else { 40 };
    let deltas: Vec<f64> = (0..=m)
        .map(|i| 1e-7 * (2e-3f64 / 1e-7).powf(i as f64 / m as f64))
        .collect();
    ctx.param(
        "end_point_lambda0_minus_1",
        json!({"from": deltas[0], "to": deltas[m], "points": m + 1}),
    );
    let mut chart = Chart::new(
        "f  critical end points (α̃_c, |γ̃_R,c|) for λ₀ = 1 ± δ",
        Axis::lin("α̃").range(0.0, 1.0),
        Axis::lin("|γ̃_R|").range(2.99, 3.06),
    );
    chart.legend = Legend::LowerLeft;
    let mut data = serde_json::Map::new();
    for (i, (tag, sign)) in [("lambda0_above_1", 1.0), ("lambda0_below_1", -1.0)]
        .into_iter()
        .enumerate()
    {
        let pts: Vec<(f64, f64, f64)> = deltas
            .iter()
            .filter_map(|&d| {
                let l0 = 1.0 + sign * d;
                elastocap_shape::critical_end_point_along(mr(KAPPA, l0), 0.0, 1.0, 1e-13)
                    .ok()
                    .map(|c| (l0, c.parameter, -c.gamma_r))
            })
            .collect();
        let label = if sign > 0.0 { "λ₀ > 1" } else { "λ₀ < 1" };
        chart = chart.with(Series::line(
            label,
            pts.iter().map(|p| (p.1, p.2)).collect(),
            color(i),
        ));
        data.insert(
            tag.into(),
            json!({"lambda0": pts.iter().map(|p| p.0).collect::<Vec<_>>(),
                   "alpha": pts.iter().map(|p| p.1).collect::<Vec<_>>(),
                   "abs_gamma_r": pts.iter().map(|p| p.2).collect::<Vec<_>>()}),
        );
    }
    chart = chart.with(Series::points(
        "critical point (λ₀ = 1)",
        vec![(as_, -gs)],
        RGBColor(220, 30, 30),
    ));
    ctx.data("critical_end_points", data);
    Ok(chart)
}

fn fig_varying_kappa(ctx: &mut Ctx) -> anyhow::Result<()> {
    let kappas = [0.0, 0.15, 0.3, 0.45, 0.6];
    ctx.param("kappas", kappas);
    let trace = TraceOptions {
        max_step: if ctx.quick { 0.03 } else { 0.005 },
        seeds: if ctx.quick { (6, 30) } else { (12, 80) },
        ..Default::default()
    };
    let mut a = Chart::new(
        "a  first-order lines for several κ̃_R",
        Axis::lin("α̃").range(0.0, 1.0),
        Axis::lin("|γ̃_R|").range(1.0, 6.0),
    );
    a.legend = Legend::None;
    let mut data = Vec::new();
    for (i, &k) in kappas.iter().enumerate() {
        let (gs, as_) = critical_point(k)?;
        let win = Window {
            x: (0.0, 1.0),
            gamma: (-1.0, -6.0),
        };
        let lines = transition_lines(mr(k, 1.0), &win, &trace)?;
        let mut first = true;
        for l in lines
            .iter()
            .filter(|l| matches!(l.kind, LineKind::FirstOrder { .. }))
        {
            let pts: Vec<(f64, f64)> = l.points.iter().map(|p| (p.x, -p.gamma_r)).collect();
            let s = Series::line(&format!("κ̃_R = {k}"), pts, color(i));
            a = a.with(if first { s } else { s.unlabelled() });
            first = false;
        }
        a = a.with(Series::points("", vec![(as_, -gs)], color(i)).unlabelled());
        a = a.label((as_ + 0.01, -gs - 0.12), &format!("κ̃_R={k}"), color(i));
        data.push(json!({"kappa_r": k, "critical_alpha": as_, "critical_gamma_r": gs,
            "lines": lines.iter().filter(|l| matches!(l.kind, LineKind::FirstOrder { .. })).map(|l| json!({
                "kind": line_name(l.kind),
                "alpha": l.points.iter().map(|p| p.x).collect::<Vec<_>>(),
                "gamma_r": l.points.iter().map(|p| p.gamma_r).collect::<Vec<_>>()})).collect::<Vec<_>>()}));
    }
    // b: the critical point's path, found from A₂ = A₃ = 0 (Eq. Location).
    let m = if ctx.quick { 20 } else { 100 };
    let path: Vec<(f64, f64, f64)> = (0..=m)
        .filter_map(|i| {
            let k = 0.625 * i as f64 / m as f64;
            critical_point(k).ok().map(|(g, a)| (k, a, -g))
        })
        .collect();
    let mut b = Chart::new(
        "b  critical point (α̃*, |γ̃_R*|) as κ̃_R goes 0 → 5/8",
        Axis::lin("α̃*").range(-0.02, 1.0),
        Axis::lin("|γ̃_R*|").range(1.0, 5.3),
    );
    b.legend = Legend::UpperRight;
    b = b.with(Series::line(
        "from A₂ = A₃ = 0",
        path.iter().map(|p| (p.1, p.2)).collect(),
        color(0),
    ));
    for &k in &kappas {
        let (g, a) = critical_point(k)?;
        b = b.label((a + 0.01, -g), &format!("κ̃_R={k}"), RGBColor(0, 0, 0));
    }
    ctx.data("kappa_sweep", data);
    ctx.data(
        "critical_path",
        json!({"kappa_r": path.iter().map(|p| p.0).collect::<Vec<_>>(),
               "alpha": path.iter().map(|p| p.1).collect::<Vec<_>>(),
               "abs_gamma_r": path.iter().map(|p| p.2).collect::<Vec<_>>()}),
    );
    plot::save(ctx, "", 1, 2, &[a, b])
}

fn fig_gent(ctx: &mut Ctx) -> anyhow::Result<()> {
    let n = if ctx.quick { 30 } else { 200 };
    let beta_generic = 0.5;
    let (kappa_lo, kappa_hi) = (0.4, 0.9);
    ctx.param("grid", n);
    ctx.param("beta_generic", beta_generic);
    ctx.param("kappa_cuts", [kappa_lo, kappa_hi]);
    let mut charts = Vec::new();
    let mut data = serde_json::Map::new();
    for (tag, beta) in [("a_beta_0", 0.0), ("b_beta_generic", beta_generic)] {
        let make = move |k: f64| Ellipsoid {
            material: Gent { beta },
            kappa_r: k,
            gamma_r: 0.0,
            lambda0: 1.0,
        };
        let cp = critical_point_along(make, 0.0, 1.5, 1e-15)?;
        let d = diagram(
            ctx,
            &format!("{}  Gent, β = {beta}", &tag[..1]),
            "κ̃_R",
            make,
            (0.0, 1.5),
            (1.0, 12.0),
            n,
            Some((cp.parameter, cp.gamma_r)),
        )?;
        data.insert(tag.into(), d.data);
        charts.push(d.chart);
    }
    for (tag, k) in [
        ("c_below_kappa_star", kappa_lo),
        ("d_above_kappa_star", kappa_hi),
    ] {
        let make = move |beta: f64| Ellipsoid {
            material: Gent { beta },
            kappa_r: k,
            gamma_r: 0.0,
            lambda0: 1.0,
        };
        let d = diagram(
            ctx,
            &format!(
                "{}  Gent, κ̃_R = {k} ({} κ̃_R* = 5/8)",
                &tag[..1],
                if k < 0.625 { "<" } else { ">" }
            ),
            "β",
            make,
            (0.0, 2.0),
            (3.0, 12.0),
            n,
            None,
        )?;
        data.insert(tag.into(), d.data);
        let mut c = d.chart;
        // Above κ̃_R* the worm–pancake line comes down from the upper-left corner; the lower
        // right is uniform sphere.
        if k > 0.625 {
            c.legend = Legend::LowerRight;
        }
        charts.push(c);
    }
    ctx.data("diagrams", data);
    plot::save(ctx, "", 2, 2, &charts)
}
