//! Error-vs-runtime benchmarks of feature sharpening (Fig. 1f): the cone height Z(z) against the
//! quadrature order, Eq. CylinderStretch against mpmath, and the cusp fit against its window.

use super::shape::row;
use crate::bench::{BenchOpts, Row, time_per_call};
use elastocap_shape::cylinder::{Cone, CylinderConvention, DEFAULT_ORDER, stretch};
use serde_json::Value;

const REFERENCE: &str =
    include_str!("../../../crates/elastocap-shape/data/cylinder-reference.json");

fn num(v: &Value) -> anyhow::Result<f64> {
    Ok(v.as_str()
        .ok_or_else(|| anyhow::anyhow!("reference numbers are strings"))?
        .parse()?)
}

pub(super) fn run(opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    let budget = if opts.quick { 0.02 } else { 0.3 };
    let data: Value = serde_json::from_str(REFERENCE)?;
    let mut rows = Vec::new();

    // Z(z) over z/a from 1e-9 to 1e12 against the closed form (mpmath).
    let cone = Cone::new(0.1, 1.0);
    let a = cone.tip_length();
    let mut cases = Vec::new();
    for r in data["cone"]
        .as_array()
        .ok_or_else(|| anyhow::anyhow!("no cone rows"))?
    {
        cases.push((num(&r["zeta"])? * a, a * num(&r["zhat"])?));
    }
    let orders: &[usize] = if opts.quick {
        &[2, 8, DEFAULT_ORDER]
    } else {
        &[1, 2, 3, 4, 6, 8, 10, 12, 16, 20, 24, 32, 48]
    };
    for &order in orders {
        let mut err: f64 = 0.0;
        for &(z, want) in &cases {
            let got = cone.deformed_height(z, order)?;
            err = err.max(((got - want) / want).abs());
        }
        let secs = time_per_call(budget, || {
            cases
                .iter()
                .map(|&(z, _)| cone.deformed_height(z, order).unwrap_or(f64::NAN))
                .sum::<f64>()
        }) / cases.len() as f64;
        rows.push(row(
            "cone Z(z): Gauss-Legendre, z = t^3 at the tip + ratio-4 panels",
            "order",
            order as f64,
            err,
            "max rel error vs closed form",
            secs,
            &format!(
                "z/a in [1e-9, 1e12], {} points; time per Z(z) incl. rule construction",
                cases.len()
            ),
        ));
        let zs: Vec<f64> = cases.iter().map(|c| c.0).collect();
        let secs = time_per_call(budget, || {
            cone.profile(&zs, order).map(|p| p.len()).unwrap_or(0)
        }) / zs.len() as f64;
        rows.push(row(
            "cone profile (R, Z): rule built once per call",
            "order",
            order as f64,
            err,
            "max rel error of Z vs closed form",
            secs,
            "same points; time per profile point",
        ));
    }

    // Eq. CylinderStretch (closed form, no knob) against mpmath over |g| in [1e-12, 1e12].
    let mut gs = Vec::new();
    for r in data["stretch"]
        .as_array()
        .ok_or_else(|| anyhow::anyhow!("no stretch rows"))?
    {
        gs.push((num(&r["g"])?, num(&r["paper"])?, num(&r["neo_hookean"])?));
    }
    for (conv, name) in [
        (CylinderConvention::Paper, "paper"),
        (CylinderConvention::NeoHookean, "neo-Hookean"),
    ] {
        let mut err: f64 = 0.0;
        for &(g, p, n) in &gs {
            let want = if conv == CylinderConvention::Paper {
                p
            } else {
                n
            };
            err = err.max(((stretch(conv, g)? - want) / want).abs());
        }
        let secs = time_per_call(budget, || {
            gs.iter()
                .map(|&(g, _, _)| stretch(conv, g).unwrap_or(f64::NAN))
                .sum::<f64>()
        }) / gs.len() as f64;
        rows.push(row(
            &format!("cylinder stretch, {name} energy (stable closed form)"),
            "none",
            0.0,
            err,
            "max rel error vs mpmath",
            secs,
            "g = gamma/(mu rho) in ±[1e-12, 1e12] and 0",
        ));
    }

    // Cusp fit: the bias |p − 1/4| is set by the window's top R_max/(c l_γ), not by the quadrature.
    let cl = 0.25;
    let tops: &[f64] = if opts.quick {
        &[1e-3, 1e-1]
    } else {
        &[1e-4, 1e-3, 1e-2, 1e-1, 1.0]
    };
    for &top in tops {
        let fit = cone.fit_cusp(top * cl * 1e-4, top * cl, 25, DEFAULT_ORDER)?;
        let secs = time_per_call(budget, || {
            cone.fit_cusp(top * cl * 1e-4, top * cl, 25, DEFAULT_ORDER)
                .map(|f| f.exponent)
                .unwrap_or(f64::NAN)
        });
        rows.push(row(
            "cusp exponent fit (least squares in ln Z vs ln R)",
            "window top R/(c l_gamma)",
            top,
            (fit.exponent - 0.25).abs(),
            "|p - 1/4| (Eq. cusp)",
            secs,
            "25 samples over 4 decades, theta = 0.1, l_gamma = 1, default order",
        ));
    }
    Ok(rows)
}
