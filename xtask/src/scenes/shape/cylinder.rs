//! Scenes of the shape area: feature sharpening (Fig. 1f).

use super::Scene;
use crate::ctx::Ctx;
use crate::plot::{self, Axis, Chart, Legend, Series, color};
use elastocap_shape::cylinder::{CUSP_EXPONENT, Cone, CylinderConvention, DEFAULT_ORDER};

pub(super) fn scenes() -> Vec<Scene> {
    vec![Scene {
        name: "fig1f",
        figure: "Fig. 1f",
        about: "a cone of slope θ sharpened to a cusp Z ∝ R^{1/4} by negative surface tension",
        run: fig1f,
    }]
}

fn log_space(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| (lo.ln() + (hi.ln() - lo.ln()) * i as f64 / (n - 1) as f64).exp())
        .collect()
}

fn fig1f(ctx: &mut Ctx) -> anyhow::Result<()> {
    let n = if ctx.quick { 40 } else { 240 };
    let order = DEFAULT_ORDER;
    ctx.param("order", order);
    ctx.param(
        "convention",
        "paper (E_elastic = 2πμρ²[(1/λ − 1) + (λ² − 1)/2]) unless marked",
    );
    ctx.param(
        "units",
        "lengths in units of l_γ = |γ|/μ of the reference cone (l_γ = 1)",
    );

    // a: the deformed solid, mirrored about its axis, for several slopes (l_γ = 1, z ≤ 2).
    let thetas = [0.1, 0.2, 0.4];
    ctx.param("panel_a_thetas", thetas);
    let z_max = 2.0;
    let mut a = Chart::new(
        "f  deformed cones, l_γ = 1 (z ≤ 2)",
        Axis::lin("R / l_γ"),
        Axis::lin("Z / l_γ"),
    );
    a.legend = Legend::UpperLeft;
    let mut prof_data = Vec::new();
    for (i, &theta) in thetas.iter().enumerate() {
        let cone = Cone::new(theta, 1.0);
        let mut zs = vec![0.0];
        zs.extend(log_space(1e-9 * z_max, z_max, n));
        zs.extend((1..=n).map(|k| z_max * k as f64 / n as f64));
        zs.sort_by(f64::total_cmp);
        let prof = cone.profile(&zs, order)?;
        let right: Vec<(f64, f64)> = prof.iter().map(|p| (p.radius, p.height)).collect();
        let left: Vec<(f64, f64)> = prof.iter().map(|p| (-p.radius, p.height)).collect();
        a = a
            .with(Series::line(
                &format!("θ = {theta}"),
                right.clone(),
                color(i),
            ))
            .with(Series::line("", left, color(i)).unlabelled())
            .with(
                Series::dashed(
                    "",
                    vec![(-theta * z_max, z_max), (0.0, 0.0), (theta * z_max, z_max)],
                    color(i),
                )
                .unlabelled(),
            );
        prof_data.push(serde_json::json!({ "theta": theta, "l_gamma": 1.0, "R": right.iter().map(|p| p.0).collect::<Vec<_>>(), "Z": right.iter().map(|p| p.1).collect::<Vec<_>>() }));
    }
    a = a.label((0.25, 10.5), "dashed: undeformed cones", plot::color(7));
    ctx.data("profiles", &prof_data);

    // b: log-log Z(R) near the tip and beyond, with the fitted R^p law over R ≤ 1e-3 c l_γ.
    let cases = [(0.1, 1.0), (0.4, 1.0), (0.1, 0.1), (1.0, 10.0)];
    let mut b = Chart::new(
        "Z(R) and the fitted tip law Z = K R^p",
        Axis::log("R / l_γ"),
        Axis::log("Z / l_γ"),
    );
    b.legend = Legend::LowerRight;
    let mut fits = Vec::new();
    for (i, &(theta, l)) in cases.iter().enumerate() {
        let cone = Cone::new(theta, l);
        let cl = CylinderConvention::Paper.tension_factor() * l;
        let (r_lo, r_hi) = (1e-7 * cl, 1e-3 * cl);
        let fit = cone.fit_cusp(r_lo, r_hi, 25, order)?;
        let rs = log_space(1e-9, 100.0, n);
        let pts: Vec<(f64, f64)> = rs
            .iter()
            .map(|&r| {
                let z = cone.height_at_radius(r)?;
                Ok((r, cone.deformed_height(z, order)?))
            })
            .collect::<Result<_, elastocap_shape::Error>>()?;
        let law: Vec<(f64, f64)> = [1e-9, 10.0 * cl]
            .iter()
            .map(|&r| (r, fit.prefactor * r.powf(fit.exponent)))
            .collect();
        b = b
            .with(Series::line(
                &format!("θ = {theta}, l_γ = {l}: p = {:.7}", fit.exponent),
                pts.clone(),
                color(i),
            ))
            .with(Series::dashed("", law, color(i)).unlabelled());
        fits.push(serde_json::json!({
            "theta": theta, "l_gamma": l, "window": [r_lo, r_hi],
            "exponent": fit.exponent, "prefactor": fit.prefactor,
            "reduced_prefactor": fit.reduced_prefactor,
            "R": pts.iter().map(|p| p.0).collect::<Vec<_>>(), "Z": pts.iter().map(|p| p.1).collect::<Vec<_>>(),
        }));
    }
    b = b.label(
        (1e-8, 30.0),
        "dashed: fits over R ≤ 1e-3·l_γ/4",
        plot::color(7),
    );
    ctx.data("tip_fits", &fits);

    // c: the fitted exponent over decade windows [R/10, R] against the window's top.
    let mut c = Chart::new(
        "excess p − 1/4 of the fit over windows [R/10, R]",
        Axis::log("R / (c·l_γ)"),
        Axis::log("p − 1/4"),
    );
    // The curves climb to the 3/4 plateau along the top; the lower right is empty.
    c.legend = Legend::LowerRight;
    let tops = log_space(1e-4, 1e4, if ctx.quick { 9 } else { 41 });
    let mut windows = Vec::new();
    let variants = [
        (Cone::new(0.1, 1.0), "θ = 0.1, l_γ = 1"),
        (Cone::new(1.0, 10.0), "θ = 1, l_γ = 10"),
        (
            Cone {
                theta: 0.1,
                l_gamma: 1.0,
                convention: CylinderConvention::NeoHookean,
            },
            "θ = 0.1, l_γ = 1, standard energy",
        ),
    ];
    for (i, (cone, name)) in variants.iter().enumerate() {
        let cl = cone.convention.tension_factor() * cone.l_gamma;
        let ps: Vec<(f64, f64)> = tops
            .iter()
            .map(|&t| {
                let p = cone.fit_cusp(0.1 * t * cl, t * cl, 9, order)?.exponent;
                Ok((t, p - CUSP_EXPONENT))
            })
            .collect::<Result<_, elastocap_shape::Error>>()?;
        let series = if i == 2 {
            Series::points(name, ps.clone(), color(i))
        } else {
            Series::line(name, ps.clone(), color(i))
        };
        c = c.with(series);
        windows.push(serde_json::json!({ "case": name, "window_top_over_c_l": tops, "exponent_minus_quarter": ps.iter().map(|p| p.1).collect::<Vec<_>>() }));
    }
    let pred: Vec<(f64, f64)> = tops
        .iter()
        .filter(|&&t| t <= 10.0)
        .map(|&t| (t, 15.0 * 2f64.sqrt() / 224.0 * t.powf(1.5)))
        .collect();
    let ends = (tops[0], tops[tops.len() - 1]);
    c = c
        .with(Series::dashed(
            "local excess at the top: (15√2/224)(R/c·l_γ)^{3/2}",
            pred,
            color(5),
        ))
        .with(Series::dashed(
            "undeformed cone: p − 1/4 = 3/4",
            vec![(ends.0, 0.75), (ends.1, 0.75)],
            color(6),
        ));
    ctx.data("window_dependence", &windows);

    plot::save(ctx, "", 1, 3, &[a, b, c])
}
