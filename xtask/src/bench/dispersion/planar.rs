//! Error-vs-runtime benchmarks of the planar half-space root finders.

use super::super::{BenchOpts, Row, time_per_call};
use super::row;
use elastocap_dispersion::planar::{self, Compressible, Params, Tension, Viscous};
use num_complex::Complex64;
use std::path::Path;

const FIG2F_KAPPAS: [f64; 5] = [0.1, 0.045, 1.0 / 27.0, 0.03, 0.02];
const Q_MAX: f64 = 5.0;

/// Sample points (q̃, κ̃) of the active half-space: stable, near-marginal, unstable, near-cutoff.
fn samples() -> Vec<(f64, f64)> {
    let mut v = Vec::new();
    for &k in &[1e-6, 1e-3, 0.02, 1.0 / 27.0, 0.045, 0.1, 1.0, 100.0] {
        let qc = Params::active(k).cutoff().ok().flatten().unwrap_or(50.0);
        for i in 1..=16 {
            v.push((qc * i as f64 / 17.0, k));
        }
    }
    v
}

fn fig2f_set(n: usize) -> Vec<(f64, f64, Complex64)> {
    let mut out = Vec::with_capacity(5 * n);
    for &k in &FIG2F_KAPPAS {
        let par = Params::active(k);
        for j in 1..=n {
            let q = Q_MAX * j as f64 / n as f64;
            match par.omega(q) {
                Ok(w) => out.push((k, q, w)),
                Err(_) => break,
            }
        }
    }
    out
}

pub(super) fn run(opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    let budget = if opts.quick { 0.02 } else { 0.3 };
    let mut rows = Vec::new();
    let tols = [1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14, 1e-16];

    // 1. incompressible surface wave: Newton on the cubic in e = 1 − α/q
    let pts = samples();
    let reference: Vec<f64> = pts
        .iter()
        .map(|&(q, k)| {
            Ok(Params {
                tol: 1e-16,
                ..Params::active(k)
            }
            .solve(q)?
            .omega2)
        })
        .collect::<Result<_, elastocap_dispersion::Error>>()?;
    for &tol in &tols {
        let mut err = 0.0f64;
        for (&(q, k), &w2) in pts.iter().zip(&reference) {
            let r = Params {
                tol,
                ..Params::active(k)
            }
            .solve(q)?;
            err = err.max((r.omega2 - w2).abs() / w2.abs().max(1e-300));
        }
        let t = time_per_call(budget, || {
            pts.iter()
                .map(|&(q, k)| {
                    Params {
                        tol,
                        ..Params::active(k)
                    }
                    .solve(q)
                    .map_or(0.0, |r| r.omega2)
                })
                .sum::<f64>()
        }) / pts.len() as f64;
        rows.push(row(
            "planar::Params::solve (Newton, cubic in e)",
            "tolerance",
            tol,
            err,
            "max rel. error of ω̃² vs tol 1e-16, 128 (q̃, κ̃) incl. near-marginal",
            t,
            "κ̃ ∈ [1e-6, 100], q̃ up to the cutoff",
        ));
    }
    // and against mpmath at the default tolerance
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../crates/elastocap-dispersion/data/planar-reference.json"),
    )?;
    let refj: serde_json::Value = serde_json::from_str(&text)?;
    let get = |k: &str| -> anyhow::Result<f64> {
        Ok(refj[k]
            .as_str()
            .ok_or_else(|| anyhow::anyhow!("missing {k}"))?
            .parse()?)
    };
    let e1 = (planar::omega(1.0, 0.1)?.re / get("omega_q1_k0.1")? - 1.0).abs();
    let e2 = (planar::omega(2.5, 0.01)?.im / get("sigma_q2.5_k0.01")? - 1.0).abs();
    let t = time_per_call(budget, || planar::omega(1.0, 0.1).map_or(0.0, |w| w.re));
    rows.push(row(
        "planar::omega (default tolerance)",
        "tolerance",
        planar::DEFAULT_TOL,
        e1.max(e2),
        "max rel. error vs mpmath (40 digits), 2 points",
        t,
        "data/gen-planar-reference.py",
    ));

    // 2. compressible: Brent on the reduced determinant
    let cpts: Vec<(f64, f64)> = pts
        .iter()
        .copied()
        .filter(|&(q, k)| k >= 1e-3 && q < 6.0)
        .collect();
    let cref: Vec<f64> = cpts
        .iter()
        .map(|&(q, k)| {
            Compressible {
                tension: Tension::Active,
                kappa_gamma: k,
                m: 10.0,
                tol: 1e-16,
            }
            .omega2(q)
        })
        .collect::<Result<_, _>>()?;
    for &tol in &tols[..7] {
        let c = |k| Compressible {
            tension: Tension::Active,
            kappa_gamma: k,
            m: 10.0,
            tol,
        };
        let mut err = 0.0f64;
        for (&(q, k), &w2) in cpts.iter().zip(&cref) {
            err = err.max((c(k).omega2(q)? - w2).abs() / w2.abs().max(1e-300));
        }
        let t = time_per_call(budget, || {
            cpts.iter()
                .map(|&(q, k)| c(k).omega2(q).unwrap_or(0.0))
                .sum::<f64>()
        }) / cpts.len() as f64;
        rows.push(row(
            "planar::Compressible::omega2 (Brent, M/μ = 10)",
            "tolerance",
            tol,
            err,
            "max rel. error of ω̃² vs tol 1e-16",
            t,
            "same points, κ̃ ≥ 1e-3, q̃ < 6",
        ));
    }

    // 3. Kelvin–Voigt: complex Newton with continuation in ν̃
    let v = |tol| Viscous {
        tension: Tension::Active,
        kappa_gamma: 0.1,
        nu: 0.5,
        tol,
    };
    let vref = v(1e-15).solve(1.0)?.omega;
    for &tol in &[1e-4, 1e-8, 1e-12, 1e-15] {
        let r = v(tol).solve(1.0)?;
        let t = time_per_call(budget, || v(tol).solve(1.0).map_or(0.0, |r| r.omega.re));
        rows.push(row(
            "planar::Viscous::solve (complex Newton, ν̃-continuation)",
            "tolerance",
            tol,
            (r.omega - vref).norm() / vref.norm(),
            "rel. error of ω̃ vs tol 1e-15",
            t,
            &format!("q̃ = 1, κ̃ = 0.1, ν̃ = 0.5; {} Newton steps", r.iterations),
        ));
    }

    // 4. the negative-group-velocity region (nested Brent)
    let reg = planar::neg_group_velocity_region()?;
    let t = time_per_call(budget.max(0.05), || {
        planar::neg_group_velocity_region().map_or(0.0, |r| r.kappa_max)
    });
    rows.push(row(
        "planar::neg_group_velocity_region (nested Brent)",
        "tolerance",
        1e-14,
        (reg.kappa_max / get("ngv_kappa_max")? - 1.0).abs(),
        "rel. error of κ̃_max vs mpmath",
        t,
        "tip and onset of the Fig. 2e grey region",
    ));

    // 5. the full Fig. 2f curve set
    let n = 800;
    let set = fig2f_set(n);
    let worst = set
        .iter()
        .map(|&(k, q, w)| planar::residual(Tension::Active, k, q, (w * w).re))
        .fold(0.0f64, f64::max);
    let t = time_per_call(budget, || fig2f_set(n).len());
    rows.push(row(
        "fig2f curve set (planar::omega)",
        "points",
        set.len() as f64,
        worst,
        "max relative residual of Eq. DispersionDimensionless",
        t,
        "5 κ̃ × 800 q̃",
    ));

    if opts.python {
        match scipy_fig2f(n, &set) {
            Ok(r) => rows.push(r),
            Err(e) => rows.push(row(
                "fig2f curve set (SciPy brentq)",
                "points",
                set.len() as f64,
                f64::NAN,
                "not run",
                f64::NAN,
                &format!("python comparison failed: {e}"),
            )),
        }
    }
    Ok(rows)
}

/// Runs scripts/bench/scipy_planar.py in target/bench-venv (created on demand).
fn scipy_fig2f(n: usize, ours: &[(f64, f64, Complex64)]) -> anyhow::Result<Row> {
    let v = crate::bench::python::run_json(
        crate::bench::python::SCIPY,
        "scripts/bench/scipy_planar.py",
        &[n.to_string()],
    )?;
    let seconds = v["seconds"].as_f64().unwrap_or(f64::NAN);
    let pts = v["points"].as_array().cloned().unwrap_or_default();
    // compare point by point on the same (κ̃, q̃); ω̃² relative to q̃² (ω̃ itself vanishes at q̃*)
    let mut err = 0.0f64;
    let mut matched = 0;
    for p in &pts {
        let f = |i: usize| p[i].as_f64().unwrap_or(f64::NAN);
        let (k, q) = (f(0), f(1));
        let w2_py = f(2) * f(2) - f(3) * f(3);
        if let Some(&(_, _, w)) = ours.iter().find(|o| o.0 == k && (o.1 - q).abs() < 1e-12) {
            err = err.max(((w * w).re - w2_py).abs() / (q * q));
            matched += 1;
        }
    }
    anyhow::ensure!(
        matched == pts.len() && matched == ours.len(),
        "point sets differ: {matched} of {}",
        pts.len()
    );
    Ok(row(
        "fig2f curve set (SciPy brentq)",
        "points",
        pts.len() as f64,
        err,
        "max |Δω̃²|/q̃² against planar::omega",
        seconds,
        "scripts/bench/scipy_planar.py on Eq. DispersionDimensionless as printed",
    ))
}
