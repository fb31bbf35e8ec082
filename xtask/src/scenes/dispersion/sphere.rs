//! Scenes of the spherical droplet: Figs. 2b, 2c, 2d.

use super::super::Scene;
use crate::ctx::Ctx;
use crate::plot::{self, Axis, CellMap, Chart, Legend, Series, color, viridis};
use elastocap_dispersion::sphere::{self, Droplet, SolveOptions};
use elastocap_special::real_spherical_harmonic;
use plotters::style::RGBColor;
use serde_json::json;

/// κ̃_R range of Fig. 2b (log axis) and its |γ̃_R| range.
const KAPPA_RANGE: (f64, f64) = (1e-4, 10.0);
const GAMMA_RANGE: (f64, f64) = (0.1, 100.0);
/// The κ̃_R of the three Fig. 2c points (l = 4 is selected there: b_4 < 0.012 < b_3), and the
/// factors of its threshold γ̃_c: just below, at, just above (below l = 5's threshold, 1.038 γ̃_c,
/// so a single mode is unstable).
const FIG2C_KAPPA: f64 = 0.012;
const FIG2C_FACTORS: [(f64, &str); 3] = [
    (0.95, "|γ̃_R| = 0.95 |γ̃_c|"),
    (1.0, "|γ̃_R| = |γ̃_c|"),
    (1.03, "|γ̃_R| = 1.03 |γ̃_c|"),
];
/// The κ̃_γ of the half-space curves (the same values and colours as Figs. 2e–f).
const FIG2D_KAPPAS: [(f64, &str); 5] = [
    (0.1, "κ̃_γ = 0.1"),
    (0.045, "κ̃_γ = 0.045"),
    (1.0 / 27.0, "κ̃_γ = κ̃* = 1/27"),
    (0.03, "κ̃_γ = 0.03"),
    (0.02, "κ̃_γ = 0.02"),
];

pub(super) fn scenes() -> Vec<Scene> {
    vec![
        Scene {
            name: "fig2b",
            figure: "Fig. 2b",
            about: "sphere phase diagram: |γ̃_R| threshold against κ̃_R (log), coloured by the first unstable l; insets of the l = 2, 3, 4 shapes (fig2b-modes)",
            run: fig2b,
        },
        Scene {
            name: "fig2c",
            figure: "Fig. 2c",
            about: "Re ω̃_R (solid) and Im ω̃_R (dashed) of the s = 1 branch against l at three points of Fig. 2b",
            run: fig2c,
        },
        Scene {
            name: "fig2d",
            figure: "Fig. 2d",
            about: "half-space limit: the sphere threshold against the curves |γ̃_R| = (κ̃_R/κ̃_γ)^{1/3}",
            run: fig2d,
        },
    ]
}

fn l_color(l: u32, lmax: u32) -> RGBColor {
    // log spacing so the many small-κ̃ modes do not wash out l = 2, 3, 4
    let t = (f64::from(l) / 2.0).ln() / (f64::from(lmax.max(3)) / 2.0).ln();
    viridis(t)
}

/// The threshold and the selected l at `n` log-spaced κ̃_R: the Fig. 2b data.
pub(crate) fn fig2b_data(n: usize) -> anyhow::Result<Vec<(f64, u32, f64)>> {
    let (k0, k1) = KAPPA_RANGE;
    (0..n)
        .map(|i| {
            let k = k0 * (k1 / k0).powf((i as f64 + 0.5) / n as f64);
            let (l, g) = sphere::first_unstable_mode(k)?;
            Ok((k, l, g))
        })
        .collect()
}

fn fig2b(ctx: &mut Ctx) -> anyhow::Result<()> {
    let (nx, ny) = if ctx.quick { (60, 40) } else { (400, 240) };
    let (k0, k1) = KAPPA_RANGE;
    let (g0, g1) = GAMMA_RANGE;
    ctx.param("kappa_range", [k0, k1]);
    ctx.param("abs_gamma_range", [g0, g1]);
    ctx.param("cells", [nx, ny]);
    let data = fig2b_data(nx)?;
    let lmax = data.iter().map(|d| d.1).max().unwrap_or(2);
    // unstable above the threshold: colour the cell by the first l to go unstable at that κ̃
    let mut colors = vec![None; nx * ny];
    for (ix, &(_, l, g)) in data.iter().enumerate() {
        for iy in 0..ny {
            let ag = g0 * (g1 / g0).powf((iy as f64 + 0.5) / ny as f64);
            if ag > -g {
                colors[iy * nx + ix] = Some(l_color(l, lmax));
            }
        }
    }
    // the borders b_l inside the window
    let mut borders = Vec::new();
    let mut l = 2;
    while let Ok(b) = sphere::mode_boundary(l) {
        if b < k0 {
            break;
        }
        if b <= k1 {
            borders.push((l, b, sphere::threshold_gamma(l, b)?));
        }
        l += 1;
    }
    ctx.data(
        "threshold",
        data.iter()
            .map(|&(k, l, g)| json!({"kappa_r": k, "l": l, "gamma_r_c": g}))
            .collect::<Vec<_>>(),
    );
    ctx.data(
        "borders",
        borders
            .iter()
            .map(|&(l, b, g)| json!({"between": [l, l + 1], "kappa_r": b, "gamma_r": g}))
            .collect::<Vec<_>>(),
    );
    let mut legend: Vec<(String, RGBColor)> = (2..=7.min(lmax))
        .map(|l| (format!("l = {l}"), l_color(l, lmax)))
        .collect();
    if lmax > 7 {
        legend.push((format!("… l = {lmax}"), l_color(lmax, lmax)));
    }
    let mut chart = Chart::new(
        "b  sphere: first unstable mode",
        Axis::log("κ̃_R = κ/(μR³)").range(k0, k1),
        Axis::log("|γ̃_R| = |γ|/(μR)").range(g0, g1),
    );
    chart.cells = Some(CellMap {
        x: (k0, k1),
        y: (g0, g1),
        nx,
        ny,
        colors,
        legend,
    });
    // Every corner of this plot holds data (the coloured modes, the threshold), so the key goes
    // beside it.
    chart.legend = Legend::Outside;
    let line: Vec<(f64, f64)> = data.iter().map(|&(k, _, g)| (k, -g)).collect();
    chart = chart.with(Series::line("threshold |γ̃_c|", line, RGBColor(0, 0, 0)));
    // the three points of Fig. 2c
    let (_, gc) = sphere::first_unstable_mode(FIG2C_KAPPA)?;
    for (i, (f, name)) in FIG2C_FACTORS.iter().enumerate() {
        chart = chart.with(Series::points(
            name,
            vec![(FIG2C_KAPPA, -gc * f)],
            color(i + 3),
        ));
    }
    for &(l, b, _) in borders.iter().filter(|(l, _, _)| *l <= 5) {
        chart = chart.label(
            (b, g0 * 1.3),
            &format!("{l}|{}", l + 1),
            RGBColor(255, 255, 255),
        );
    }
    // Wider than a standard panel: the key sits beside the plot.
    plot::save_custom(
        ctx,
        "",
        (800, 440),
        &plot::Grid {
            rows: 1,
            cols: 1,
            charts: &[chart],
        },
    )?;
    fig2b_modes(ctx)
}

/// The insets: meridional sections r(θ) = 1 + ε Y_l0(θ)/max|Y_l0| of the l = 2, 3, 4 modes.
fn fig2b_modes(ctx: &mut Ctx) -> anyhow::Result<()> {
    let n = if ctx.quick { 90 } else { 360 };
    let eps = 0.3;
    let mut charts = Vec::new();
    let mut shapes = serde_json::Map::new();
    for (i, l) in [2u32, 3, 4].into_iter().enumerate() {
        let ymax = (0..=200)
            .map(|k| {
                real_spherical_harmonic(l, 0, std::f64::consts::PI * k as f64 / 200.0, 0.0).abs()
            })
            .fold(0.0, f64::max);
        let pts: Vec<(f64, f64)> = (0..=n)
            .map(|k| {
                // θ over a full turn: the φ = 0 half for θ ∈ [0, π], the φ = π half beyond
                let t = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
                let theta = if t <= std::f64::consts::PI {
                    t
                } else {
                    2.0 * std::f64::consts::PI - t
                };
                let r = 1.0 + eps * real_spherical_harmonic(l, 0, theta, 0.0) / ymax;
                (r * t.sin(), r * t.cos())
            })
            .collect();
        let circle: Vec<(f64, f64)> = (0..=n)
            .map(|k| {
                let t = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
                (t.sin(), t.cos())
            })
            .collect();
        shapes.insert(format!("l{l}"), json!(pts));
        let mut c = Chart::new(
            &format!("l = {l} (Y_{l}0, ε = {eps})"),
            Axis::lin("x/R").range(-1.45, 1.45),
            Axis::lin("z/R").range(-1.45, 1.45),
        )
        .with(Series::dashed("sphere", circle, RGBColor(160, 160, 160)).unlabelled())
        .with(Series::line("", pts, color(i)).unlabelled());
        c.legend = Legend::None;
        charts.push(c);
    }
    ctx.data("mode_shapes", shapes);
    plot::save_custom(
        ctx,
        "-modes",
        (3 * 380, 380),
        &plot::Grid {
            rows: 1,
            cols: 3,
            charts: &charts,
        },
    )
}

/// One Fig. 2c curve: (l, ω̃_R, ω̃_I) for l = 2..=lmax.
type Curve = Vec<(u32, f64, f64)>;

/// ω̃_R(l) of the s = 1 branch at the three points: the Fig. 2c data.
pub(crate) fn fig2c_data(lmax: u32) -> anyhow::Result<(f64, Vec<Curve>)> {
    let (_, gc) = sphere::first_unstable_mode(FIG2C_KAPPA)?;
    let opts = SolveOptions::default();
    let curves = FIG2C_FACTORS
        .iter()
        .map(|(f, _)| {
            (2..=lmax)
                .map(|l| {
                    let m = sphere::mode(l, 1, &Droplet::new(gc * f, FIG2C_KAPPA), &opts)?;
                    Ok((l, m.omega.re, m.omega.im))
                })
                .collect::<anyhow::Result<Vec<_>>>()
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    Ok((gc, curves))
}

fn fig2c(ctx: &mut Ctx) -> anyhow::Result<()> {
    let lmax = if ctx.quick { 8 } else { 16 };
    ctx.param("kappa_r", FIG2C_KAPPA);
    ctx.param("l_range", [2, lmax]);
    let (gc, curves) = fig2c_data(lmax)?;
    let (l_sel, _) = sphere::first_unstable_mode(FIG2C_KAPPA)?;
    ctx.param("selected_l", l_sel);
    ctx.param("gamma_r_c", gc);
    let mut chart = Chart::new(
        &format!("c  s = 1 dispersion at κ̃_R = {FIG2C_KAPPA} (l = {l_sel} selected)"),
        Axis::lin("l"),
        Axis::lin("ω̃_R = ωR√(ρ/μ)"),
    );
    chart.legend = Legend::UpperLeft;
    let mut rec = Vec::new();
    for (i, ((f, name), c)) in FIG2C_FACTORS.iter().zip(&curves).enumerate() {
        let re: Vec<(f64, f64)> = c.iter().map(|&(l, r, _)| (f64::from(l), r)).collect();
        // Im ω̃_R only where it is nonzero (the unstable modes), so stable curves stay readable
        let im: Vec<(f64, f64)> = c
            .iter()
            .map(|&(l, _, m)| (f64::from(l), if m > 0.0 { m } else { f64::NAN }))
            .collect();
        let mut s = Series::line(&format!("Re, {name}"), re, color(i + 3));
        s.style = plot::Style::LinePoints;
        chart = chart
            .with(s)
            .with(Series::dashed(
                &format!("Im, {name}"),
                im.clone(),
                color(i + 3),
            ))
            .with(Series::points("", im, color(i + 3)).unlabelled());
        rec.push(json!({"gamma_r": gc * f, "l_re_im": c}));
    }
    ctx.data("curves", rec);
    plot::save(ctx, "", 1, 1, &[chart])
}

fn fig2d(ctx: &mut Ctx) -> anyhow::Result<()> {
    let n = if ctx.quick { 40 } else { 200 };
    let (k0, k1): (f64, f64) = (1e-7, 1e-1);
    ctx.param("kappa_range", [k0, k1]);
    let ks: Vec<f64> = (0..n)
        .map(|i| k0 * (k1 / k0).powf(i as f64 / (n - 1) as f64))
        .collect();
    let thr: Vec<(f64, f64)> = ks
        .iter()
        .map(|&k| Ok((k, -sphere::first_unstable_mode(k)?.1)))
        .collect::<anyhow::Result<_>>()?;
    let mut chart = Chart::new(
        "d  half-space limit: |γ̃_R| = (κ̃_R/κ̃_γ)^{1/3}",
        Axis::log("κ̃_R"),
        Axis::log("|γ̃_R|"),
    );
    chart.legend = Legend::UpperLeft;
    let mut curves = serde_json::Map::new();
    for (i, (kg, name)) in FIG2D_KAPPAS.iter().enumerate() {
        let pts: Vec<(f64, f64)> = ks.iter().map(|&k| (k, (k / kg).cbrt())).collect();
        curves.insert(name.to_string(), json!(pts));
        chart = chart.with(Series::line(name, pts, color(i)));
    }
    // the sphere's threshold, which approaches κ̃_γ* = 1/27 as κ̃_R → 0 (l → ∞)
    let mut s = Series::points(
        "sphere threshold (first unstable l)",
        thr.clone(),
        RGBColor(0, 0, 0),
    );
    s.width = 2;
    chart = chart.with(s);
    let approach: Vec<(f64, f64)> = thr
        .iter()
        .map(|&(k, g)| (k, g / (3.0 * k.cbrt())))
        .collect();
    ctx.data("half_space_curves", curves);
    ctx.data("sphere_threshold", &thr);
    ctx.data("threshold_over_3_kappa_cuberoot", &approach);
    let mut ratio = Chart::new(
        "d  approach: |γ̃_c| / (3 κ̃_R^{1/3}) → 1",
        Axis::log("κ̃_R"),
        Axis::lin("|γ̃_c| / (3κ̃_R^{1/3})"),
    )
    .with(Series::line("sphere", approach, RGBColor(0, 0, 0)))
    .with(Series::dashed(
        "half space (κ̃_γ* = 1/27)",
        vec![(k0, 1.0), (k1, 1.0)],
        color(2),
    ));
    ratio.legend = Legend::UpperLeft;
    plot::save(ctx, "", 1, 2, &[chart, ratio])
}
