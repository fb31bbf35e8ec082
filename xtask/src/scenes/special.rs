//! Scenes of the special area: the spherical Bessel functions `j_l` of Eq. DispersionSphere
//! along the real axis, along complex rays and over the complex plane, and the accuracy map of
//! `elastocap_special::spherical_jn` against the mpmath references of
//! `crates/elastocap-special/data/reference.json`.

use super::Scene;
use crate::ctx::Ctx;
use crate::plot::{self, Axis, CellMap, Chart, Legend, Series, color, viridis};
use elastocap_special::spherical_jn;
use num_complex::Complex64;
use plotters::style::RGBColor;
use serde_json::Value;
use std::path::Path;

pub(super) fn scenes() -> Vec<Scene> {
    vec![Scene {
        name: "special-functions",
        figure: "Methods (special functions)",
        about: "j_l on the real axis, along complex rays and over the complex plane; accuracy map vs mpmath",
        run: special_functions,
    }]
}

/// Points nearer a zero than this (relative condition number |z j_l'/j_l|) are shown apart.
const COND_AWAY_FROM_ZERO: f64 = 2e3;

fn num(v: &Value) -> f64 {
    match v {
        Value::String(s) => s.parse().unwrap_or(f64::NAN),
        _ => v.as_f64().unwrap_or(f64::NAN),
    }
}

fn special_functions(ctx: &mut Ctx) -> anyhow::Result<()> {
    let quick = ctx.quick;
    let mut charts = Vec::new();

    // a: real axis.
    let ls_a = [0u32, 1, 3, 8, 20];
    let n = if quick { 150 } else { 1200 };
    let xmax = 30.0;
    ctx.param("a_l", ls_a);
    let mut a = Chart::new("a  j_l(x), real x", Axis::lin("x"), Axis::lin("j_l(x)"));
    let mut a_data = vec![];
    for (i, &l) in ls_a.iter().enumerate() {
        let pts: Vec<(f64, f64)> = (0..=n)
            .map(|k| {
                let x = xmax * k as f64 / n as f64;
                (x, elastocap_special::spherical_jn_real(l, x))
            })
            .collect();
        a_data.push(serde_json::json!({"l": l, "points": pts}));
        a = a.with(Series::line(&format!("l = {l}"), pts, color(i)));
    }
    ctx.data("a_real_axis", a_data);
    charts.push(a);

    // b: along rays z = r e^{iα}.
    let ls_b = [0u32, 20, 200];
    let alphas = [
        ("α = π/4", std::f64::consts::FRAC_PI_4),
        ("α = π/2", std::f64::consts::FRAC_PI_2),
    ];
    let nr = if quick { 60 } else { 400 };
    let mut b = Chart::new(
        "b  along rays z = r e^{iα}",
        Axis::log("r = |z|"),
        Axis::lin("log₁₀ |j_l(z)|"),
    );
    b.legend = Legend::UpperLeft;
    let mut b_data = vec![];
    for (i, &l) in ls_b.iter().enumerate() {
        for (j, &(aname, alpha)) in alphas.iter().enumerate() {
            let pts: Vec<(f64, f64)> = (0..=nr)
                .map(|k| {
                    let r = 10f64.powf(-3.0 + 6.0 * k as f64 / nr as f64);
                    let v = spherical_jn(l, Complex64::from_polar(r, alpha));
                    // Underflow to exactly 0 (true value < 1e-323) leaves a gap in the curve.
                    (
                        r,
                        if v.norm() > 0.0 {
                            v.norm().log10()
                        } else {
                            f64::NAN
                        },
                    )
                })
                .collect();
            b_data.push(serde_json::json!({"l": l, "alpha": alpha, "points": pts}));
            let label = format!("l = {l}, {aname}");
            b = b.with(if j == 0 {
                Series::line(&label, pts, color(i))
            } else {
                Series::dashed(&label, pts, color(i))
            });
        }
    }
    ctx.data("b_rays", b_data);
    charts.push(b);

    // c: the complex plane, log10 |j_5(z)|.
    let lc = 5u32;
    let (nx, ny) = if quick { (60, 30) } else { (240, 120) };
    let (xr, yr) = ((-20.0, 20.0), (-5.0, 5.0));
    let mut vals = Vec::with_capacity(nx * ny);
    for iy in 0..ny {
        for ix in 0..nx {
            let x = xr.0 + (xr.1 - xr.0) * (ix as f64 + 0.5) / nx as f64;
            let y = yr.0 + (yr.1 - yr.0) * (iy as f64 + 0.5) / ny as f64;
            vals.push(spherical_jn(lc, Complex64::new(x, y)).norm().log10());
        }
    }
    let (lo, hi) = (-4.0, 1.5);
    let colors = vals
        .iter()
        .map(|v| Some(viridis((v - lo) / (hi - lo))))
        .collect();
    let legend = [-4.0, -3.0, -2.0, -1.0, 0.0, 1.5]
        .iter()
        .map(|&v| (format!("log₁₀|j_5| = {v}"), viridis((v - lo) / (hi - lo))))
        .collect();
    let mut c = Chart::new(
        &format!("c  log₁₀ |j_{lc}(z)| over the complex plane"),
        Axis::lin("Re z").range(xr.0, xr.1),
        Axis::lin("Im z").range(yr.0, yr.1),
    );
    c.cells = Some(CellMap {
        x: xr,
        y: yr,
        nx,
        ny,
        colors,
        legend,
    });
    c.legend = Legend::LowerRight;
    ctx.param("c_l", lc);
    ctx.param("c_grid", [nx, ny]);
    ctx.data(
        "c_log10_abs_j5",
        serde_json::json!({"x": xr, "y": yr, "nx": nx, "ny": ny, "values": vals}),
    );
    charts.push(c);

    // d: accuracy map against mpmath.
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../crates/elastocap-special/data/reference.json");
    let data: Value = serde_json::from_str(&std::fs::read_to_string(&path)?)?;
    let entries = data["jn"].as_array().cloned().unwrap_or_default();
    let stride = if quick { 4 } else { 1 };
    let classes: [(&str, RGBColor); 5] = [
        ("err < 1e-15", viridis(0.0)),
        ("1e-15 ≤ err < 1e-14", viridis(0.35)),
        ("1e-14 ≤ err < 1e-13", viridis(0.7)),
        ("err ≥ 1e-13", RGBColor(214, 39, 40)),
        (
            "near a zero (cond > 2e3) or underflow",
            RGBColor(170, 170, 170),
        ),
    ];
    let mut buckets: Vec<Vec<(f64, f64)>> = vec![vec![]; classes.len()];
    let mut d_data = vec![];
    let mut worst: f64 = 0.0;
    for e in entries.iter().step_by(stride) {
        let l = e["l"].as_u64().unwrap_or(0) as u32;
        let z = Complex64::new(num(&e["re"]), num(&e["im"]));
        let want = Complex64::new(num(&e["j_re"]), num(&e["j_im"]));
        let cond = num(&e["cond"]);
        let got = spherical_jn(l, z);
        let err = (got - want).norm() / want.norm();
        let k = if cond > COND_AWAY_FROM_ZERO || want.norm().is_nan() || want.norm() <= 2.3e-308 {
            4
        } else {
            worst = worst.max(err);
            match err {
                e if e < 1e-15 => 0,
                e if e < 1e-14 => 1,
                e if e < 1e-13 => 2,
                _ => 3,
            }
        };
        // Jitter by arg z so that the points on one (l, |z|) cell do not overlap.
        let y = f64::from(l + 1) * (1.0 + 0.12 * z.arg() / std::f64::consts::PI);
        buckets[k].push((z.norm(), y));
        d_data.push(serde_json::json!({"l": l, "z": [z.re, z.im], "rel_err": err, "cond": cond}));
    }
    let mut d = Chart::new(
        &format!("d  accuracy vs mpmath (worst {worst:.1e} away from zeros)"),
        Axis::log("|z|"),
        Axis::log("l + 1 (offset by arg z)"),
    );
    d.legend = Legend::UpperLeft;
    for ((name, col), pts) in classes.iter().zip(buckets) {
        if !pts.is_empty() {
            d = d.with(Series::points(name, pts, *col));
        }
    }
    ctx.param(
        "d_reference",
        "crates/elastocap-special/data/reference.json (mpmath, dps=40)",
    );
    ctx.param("d_stride", stride);
    ctx.data("d_accuracy", d_data);
    charts.push(d);

    plot::save(ctx, "", 2, 2, &charts)
}
