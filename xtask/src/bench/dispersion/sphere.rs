//! Error-vs-runtime benchmarks of the spherical droplet: the root finders against the 30-digit
//! mpmath references, the ₀F₁ and Bessel forms of the ratio R_l, and the full Fig. 2b/2c jobs
//! (with a SciPy counterpart under `--python`).

use super::super::{BenchOpts, Row, time_per_call};
use super::row;
use elastocap_dispersion::sphere::{self, Droplet, Form, SolveOptions};

const REFERENCE: &str =
    include_str!("../../../../crates/elastocap-dispersion/data/sphere-reference.json");

/// The Fig. 2b grid: 400 log-spaced κ̃_R in [1e-4, 10], thresholds of every l ≤ 200.
const FIG2B_N: usize = 400;
const FIG2B_LMAX: u32 = 200;
/// The Fig. 2c job: three γ̃_R at κ̃_R = 0.012 (0.95, 1, 1.03 × the threshold), l = 2..16.
const FIG2C_KAPPA: f64 = 0.012;
const FIG2C_FACTORS: [f64; 3] = [0.95, 1.0, 1.03];
const FIG2C_LMAX: u32 = 16;

/// (l, s, γ̃_R, κ̃_R, ω̃²) of one reference case.
type Case = (u32, u32, f64, f64, f64);

/// The cases of the reference file.
fn cases() -> anyhow::Result<Vec<Case>> {
    let v: serde_json::Value = serde_json::from_str(REFERENCE)?;
    let num = |x: &serde_json::Value| -> f64 {
        x.as_str()
            .and_then(|s| s.parse().ok())
            .or_else(|| x.as_f64())
            .unwrap_or(f64::NAN)
    };
    Ok(v["roots"]
        .as_array()
        .map(|a| {
            a.iter()
                .map(|e| {
                    (
                        e["l"].as_u64().unwrap_or(2) as u32,
                        e["s"].as_u64().unwrap_or(1) as u32,
                        num(&e["gamma_r"]),
                        num(&e["kappa_r"]),
                        num(&e["omega2"]),
                    )
                })
                .collect()
        })
        .unwrap_or_default())
}

/// Max relative error of ω̃² over `set` and the mean time per root.
fn measure(set: &[(u32, u32, f64, f64, f64)], opts: &SolveOptions, budget: f64) -> (f64, f64) {
    let solve = |&(l, s, g, k, _): &(u32, u32, f64, f64, f64)| {
        sphere::mode(l, s, &Droplet::new(g, k), opts)
            .map(|m| m.omega2)
            .unwrap_or(f64::NAN)
    };
    let err = set
        .iter()
        .map(|c| {
            let e = (solve(c) - c.4).abs() / c.4.abs();
            if e.is_nan() { f64::INFINITY } else { e }
        })
        .fold(0.0, f64::max);
    let t = time_per_call(budget, || set.iter().map(solve).sum::<f64>()) / set.len() as f64;
    (err, t)
}

/// Brute force over l ≤ 200 at 400 κ̃_R: the Fig. 2b job done the direct way.
fn fig2b_brute() -> Vec<(u32, f64)> {
    (0..FIG2B_N)
        .map(|i| {
            let k = 1e-4 * (1e5f64).powf((i as f64 + 0.5) / FIG2B_N as f64);
            let mut best = (2, f64::NEG_INFINITY);
            for l in 2..=FIG2B_LMAX {
                let t = sphere::threshold_gamma(l, k).unwrap_or(f64::NEG_INFINITY);
                if t > best.1 {
                    best = (l, t);
                }
            }
            best
        })
        .collect()
}

fn fig2b_selected() -> Vec<(u32, f64)> {
    (0..FIG2B_N)
        .map(|i| {
            let k = 1e-4 * (1e5f64).powf((i as f64 + 0.5) / FIG2B_N as f64);
            sphere::first_unstable_mode(k).unwrap_or((0, f64::NAN))
        })
        .collect()
}

/// All of Fig. 2c: 3 × 15 s = 1 roots; returns (γ̃_R, l, ω̃_R re, im).
fn fig2c_job() -> Vec<(f64, u32, f64, f64)> {
    let (_, gc) = sphere::first_unstable_mode(FIG2C_KAPPA).unwrap_or((4, f64::NAN));
    let opts = SolveOptions::default();
    let mut out = Vec::new();
    for f in FIG2C_FACTORS {
        for l in 2..=FIG2C_LMAX {
            let w = sphere::mode(l, 1, &Droplet::new(gc * f, FIG2C_KAPPA), &opts)
                .map(|m| m.omega)
                .unwrap_or(num_complex::Complex64::new(f64::NAN, f64::NAN));
            out.push((gc * f, l, w.re, w.im));
        }
    }
    out
}

pub(super) fn run(opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    let budget = if opts.quick { 0.02 } else { 0.3 };
    let mut rows = Vec::new();
    let all = cases()?;
    let s1: Vec<_> = all.iter().copied().filter(|c| c.1 == 1).collect();
    let sh: Vec<_> = all.iter().copied().filter(|c| c.1 >= 2).collect();
    let small: Vec<_> = all.iter().copied().filter(|c| c.0 <= 50).collect();

    // 1. root-finder tolerance
    let tols = [1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14];
    for &tol in &tols {
        let o = SolveOptions {
            tol,
            ..SolveOptions::default()
        };
        let (e, t) = measure(&s1, &o, budget);
        rows.push(row(
            "sphere s = 1 root (Brent on xK(x) = Γ − Γ_c)",
            "tol",
            tol,
            e,
            "max rel. error of ω̃_R² vs mpmath (30 digits)",
            t,
            &format!(
                "{} reference roots, l = 2..1000, stable and unstable; edge P_1 located to tol",
                s1.len()
            ),
        ));
        let (e, t) = measure(&sh, &o, budget);
        rows.push(row(
            "sphere s ≥ 2 root (branch edges + Brent on D̂)",
            "tol",
            tol,
            e,
            "max rel. error of ω̃_R² vs mpmath (30 digits)",
            t,
            &format!(
                "{} reference roots, s = 2, 3; edges always to 1e-15 (pole ends)",
                sh.len()
            ),
        ));
    }

    // 2. the two forms of R_l (the ₀F₁ quotient vs the Bessel continued fraction)
    for (form, name) in [
        (Form::BesselRatio, "R_l by Bessel continued fraction"),
        (Form::Hyp0f1, "R_l by ₀F₁ quotient"),
    ] {
        for &tol in &[1e-6, 1e-12] {
            let o = SolveOptions {
                tol,
                form,
                ..SolveOptions::default()
            };
            let (e, t) = measure(&small, &o, budget);
            rows.push(row(
                &format!("sphere root, {name}"),
                "tol",
                tol,
                e,
                "max rel. error of ω̃_R² vs mpmath (30 digits)",
                t,
                &format!("{} reference roots with l ≤ 50, all s", small.len()),
            ));
        }
    }

    // 3. the compressible droplet (beyond the paper) against the Sato–Usami roots
    let v: serde_json::Value = serde_json::from_str(REFERENCE)?;
    let comp: Vec<(u32, f64, f64)> = v["compressible_free_sphere"]
        .as_array()
        .map(|a| {
            a.iter()
                .map(|e| {
                    let p = |k: &str| {
                        e[k].as_str()
                            .and_then(|s| s.parse().ok())
                            .unwrap_or(f64::NAN)
                    };
                    (e["l"].as_u64().unwrap_or(2) as u32, p("m"), p("omega_R"))
                })
                .collect()
        })
        .unwrap_or_default();
    for &tol in &[1e-4, 1e-8, 1e-12] {
        let o = SolveOptions {
            tol,
            ..SolveOptions::default()
        };
        let solve = |&(l, m, _): &(u32, f64, f64)| {
            sphere::compressible_mode(l, 0.0, m - 4.0 / 3.0, &o)
                .map(|r| r.omega.re)
                .unwrap_or(f64::NAN)
        };
        let err = comp
            .iter()
            .map(|c| (solve(c) - c.2).abs() / c.2)
            .fold(0.0, f64::max);
        let t = time_per_call(budget, || comp.iter().map(solve).sum::<f64>())
            / comp.len().max(1) as f64;
        rows.push(row(
            "compressible sphere s = 1 root (march + Brent)",
            "tol",
            tol,
            err,
            "max rel. error of ω̃_R vs Sato–Usami (mpmath)",
            t,
            &format!("{} free-sphere roots, c_L²/c_T² = 3.5, 10", comp.len()),
        ));
    }

    // 4. the Fig. 2b and 2c jobs
    let brute = fig2b_brute();
    let sel = fig2b_selected();
    let dis = brute
        .iter()
        .zip(&sel)
        .map(|(a, b)| {
            if a.0 == b.0 {
                (a.1 - b.1).abs()
            } else {
                f64::INFINITY
            }
        })
        .fold(0.0, f64::max);
    let t = time_per_call(budget, || fig2b_brute().len());
    rows.push(row(
        "fig2b data, brute force max over l ≤ 200 (closed-form thresholds)",
        "kappa values",
        FIG2B_N as f64,
        dis,
        "max |Δγ̃_c| vs first_unstable_mode (inf if l differs)",
        t,
        "400 κ̃_R in [1e-4, 10] × l = 2..200",
    ));
    let t = time_per_call(budget, || fig2b_selected().len());
    rows.push(row(
        "fig2b data, first_unstable_mode (boundaries b_l)",
        "kappa values",
        FIG2B_N as f64,
        0.0,
        "exact (closed form)",
        t,
        "400 κ̃_R in [1e-4, 10]",
    ));
    let c = fig2c_job();
    let worst = c
        .iter()
        .map(|&(g, l, re, im)| {
            let x = if im > 0.0 { -im * im } else { re * re };
            let gam = g + FIG2C_KAPPA * f64::from(l * (l + 1));
            // bracketing residual: Γ between Φ_l(x(1 ∓ 1e-10)) (Φ_l increasing)
            let phi =
                |x: f64| sphere::tension_of_omega2(l, x, Form::BesselRatio).unwrap_or(f64::NAN);
            let (lo, hi) = (phi(x - 1e-10 * x.abs()), phi(x + 1e-10 * x.abs()));
            if lo <= gam && gam <= hi {
                0.0
            } else {
                (phi(x) - gam).abs() / gam.abs().max(1.0)
            }
        })
        .fold(0.0, f64::max);
    let t2c = time_per_call(budget, || fig2c_job().len());
    rows.push(row(
        "fig2c data, s = 1 roots",
        "modes",
        c.len() as f64,
        worst,
        "0 if every root is bracketed to 1e-10 relative by Φ_l, else |Φ_l − Γ|",
        t2c,
        "3 γ̃_R × l = 2..16 at κ̃_R = 0.012",
    ));
    rows.push(row(
        "fig2b + fig2c jobs (brute-force 2b + all 2c)",
        "total",
        1.0,
        dis.max(worst),
        "max of the two rows above",
        t + t2c,
        "target: well under 1 s on one core",
    ));

    if opts.python {
        match scipy_job(&c) {
            Ok(r) => rows.extend(r),
            Err(e) => rows.push(row(
                "fig2b + fig2c jobs (SciPy)",
                "total",
                1.0,
                f64::NAN,
                "not run",
                f64::NAN,
                &format!("python comparison failed: {e}"),
            )),
        }
    }
    Ok(rows)
}

/// Runs scripts/bench/scipy_sphere.py in target/bench-venv (created on demand).
fn scipy_job(ours: &[(f64, u32, f64, f64)]) -> anyhow::Result<Vec<Row>> {
    let v = crate::bench::python::run_json(
        crate::bench::python::SCIPY,
        "scripts/bench/scipy_sphere.py",
        &[],
    )?;
    let f = |k: &str| v[k].as_f64().unwrap_or(f64::NAN);
    let pts = v["fig2c"].as_array().cloned().unwrap_or_default();
    let (mut err, mut err_at) = (0.0f64, 0.0f64);
    for (p, &(_, _, re, im)) in pts.iter().zip(ours) {
        let (pre, pim) = (
            p[2].as_f64().unwrap_or(f64::NAN),
            p[3].as_f64().unwrap_or(f64::NAN),
        );
        let ours = num_complex::Complex64::new(re, im);
        let d = (num_complex::Complex64::new(pre, pim) - ours).norm();
        if ours.norm() > 1e-6 {
            err = err.max(d / ours.norm());
        } else {
            err_at = err_at.max(d);
        }
    }
    let sel = fig2b_selected();
    let theirs = v["fig2b_l"].as_array().cloned().unwrap_or_default();
    anyhow::ensure!(
        theirs.len() == sel.len(),
        "fig2b_l has {} entries",
        theirs.len()
    );
    let mism = theirs
        .iter()
        .zip(&sel)
        .filter(|(a, b)| a.as_u64() != Some(u64::from(b.0)))
        .count() as f64;
    Ok(vec![
        row(
            "fig2b data (SciPy/NumPy, closed-form thresholds, argmax over l ≤ 200)",
            "kappa values",
            FIG2B_N as f64,
            mism,
            "κ̃ values whose selected l differs from first_unstable_mode",
            f("fig2b_seconds"),
            "scripts/bench/scipy_sphere.py",
        ),
        row(
            "fig2c data (SciPy brentq on Eq. DispersionSphere as printed)",
            "modes",
            pts.len() as f64,
            err,
            "max rel. difference of ω̃_R from sphere::mode (|ω̃| > 1e-6)",
            f("fig2c_seconds"),
            &format!(
                "at the exact threshold (ω̃ = 0) SciPy's root is off by {err_at:.1e} in absolute terms"
            ),
        ),
    ])
}
