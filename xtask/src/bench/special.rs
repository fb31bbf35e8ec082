//! Error-vs-runtime benchmarks of the special area: each function of `elastocap-special` in
//! each of its regimes, on the mpmath reference inputs of
//! `crates/elastocap-special/data/reference.json`; `complex-bessel` (pure-Rust AMOS) on the same
//! inputs through the crate's `vs_amos` example, and with `--python` SciPy's
//! `scipy.special.spherical_jn` (scripts/bench/scipy_spherical_jn.py).

use super::python::root;
use super::{BenchOpts, Row, time_per_call};
use elastocap_special as sp;
use num_complex::Complex64;
use serde_json::Value;
use std::process::Command;

/// A reference point of `j_l`: `(l, z, j_l(z), j_{l+1}(z)/j_l(z))`.
type JnPoint = (u32, Complex64, Complex64, Complex64);

/// The error measure of the `spherical_jn` rows.
const JN_KIND: &str = "max rel err vs mpmath (away from zeros)";

/// Same "away from zeros" filter as the crate's tests (relative condition number of the point).
const COND_AWAY_FROM_ZERO: f64 = 2e3;

fn row(method: &str, knob: &str, kv: f64, error: f64, kind: &str, s: f64, note: &str) -> Row {
    Row::new("special", method, knob, kv, error, kind, s, note)
}

/// Max of `err` over `pts`, and the time per point of `eval` over all of them (summed, so the
/// calls are not optimised away).
fn sweep<P>(
    budget: f64,
    pts: &[P],
    err: impl Fn(&P) -> f64,
    eval: impl Fn(&P) -> f64,
) -> (f64, f64) {
    let e = pts.iter().map(&err).fold(0.0, f64::max);
    let t =
        time_per_call_min(budget, || pts.iter().map(&eval).sum::<f64>()) / pts.len().max(1) as f64;
    (e, t)
}

/// Like [`time_per_call`] but the fastest of the 5 samples rather than the median: the same
/// statistic as the comparisons it is set against (complex-bessel in `vs_amos`: best of 3;
/// SciPy: `min(timeit.repeat)`), so a busy machine does not penalise one side only.
fn time_per_call_min<T>(budget: f64, mut f: impl FnMut() -> T) -> f64 {
    use std::hint::black_box;
    use std::time::Instant;
    let t0 = Instant::now();
    black_box(f());
    let once = t0.elapsed().as_secs_f64().max(1e-9);
    let reps = ((budget / 5.0 / once).ceil() as usize).clamp(1, 1_000_000);
    (0..5)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..reps {
                black_box(f());
            }
            t.elapsed().as_secs_f64() / reps as f64
        })
        .fold(f64::INFINITY, f64::min)
}

fn num(v: &Value) -> f64 {
    match v {
        Value::String(s) => s.parse().unwrap_or(f64::NAN),
        _ => v.as_f64().unwrap_or(f64::NAN),
    }
}

/// The regimes of `spherical_jn` reported separately (also in vs_amos.rs and the SciPy script).
fn regime(l: u32, z: Complex64) -> &'static str {
    let lf = f64::from(l);
    if z.norm_sqr() <= lf + 1.5 {
        "small |z|² ≤ l+3/2 (series)"
    } else if z.im.abs() > 100.0 {
        "large |Im z| > 100"
    } else if l >= 100 {
        "large l ≥ 100"
    } else {
        "moderate l < 100, |Im z| ≤ 100"
    }
}

const REGIMES: [&str; 4] = [
    "small |z|² ≤ l+3/2 (series)",
    "moderate l < 100, |Im z| ≤ 100",
    "large l ≥ 100",
    "large |Im z| > 100",
];

pub(super) fn run(opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    let budget = if opts.quick { 0.02 } else { 0.3 };
    let path = root().join("crates/elastocap-special/data/reference.json");
    let data: Value = serde_json::from_str(&std::fs::read_to_string(&path)?)?;
    let mut rows = vec![];

    // --- spherical_jn, by regime, and the ratio -----------------------------------------
    let mut pts = vec![];
    for e in data["jn"].as_array().into_iter().flatten() {
        let want = Complex64::new(num(&e["j_re"]), num(&e["j_im"]));
        let ratio = Complex64::new(num(&e["ratio_re"]), num(&e["ratio_im"]));
        if num(&e["cond"]) > COND_AWAY_FROM_ZERO || want.norm().is_nan() || want.norm() <= 2.3e-308
        {
            continue;
        }
        let l = e["l"].as_u64().unwrap_or(0) as u32;
        pts.push((l, Complex64::new(num(&e["re"]), num(&e["im"])), want, ratio));
    }
    // The comparison with complex-bessel and SciPy is repeated in 5 rounds (ours, complex-bessel,
    // SciPy, ours, …) and each row keeps its fastest round: the machine is shared, and
    // alternating the three keeps a slow spell from favouring one of them.
    let rounds = if opts.quick { 1 } else { 5 };
    let mut best: Vec<Row> = vec![];
    for round in 0..rounds {
        let r = jn_rows(opts, budget, &pts);
        if round == 0 {
            best = r;
        } else if r.len() == best.len() {
            for (b, n) in best.iter_mut().zip(r) {
                if n.seconds < b.seconds {
                    b.seconds = n.seconds;
                }
            }
        }
    }
    rows.extend(target_rows(&best));
    rows.extend(best);
    rows.extend(batch_rows(budget, &pts));

    // --- i_l -----------------------------------------------------------------------------
    let ins: Vec<(u32, f64, f64)> = data["in"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|e| {
            (
                e["l"].as_u64().unwrap_or(0) as u32,
                num(&e["x"]),
                num(&e["i_scaled"]),
            )
        })
        .filter(|p| p.2 > 2.3e-308)
        .collect();
    let (err, t) = sweep(
        budget,
        &ins,
        |&(l, x, w)| (sp::spherical_in_scaled(l, x) - w).abs() / w,
        |&(l, x, _)| sp::spherical_in_scaled(l, x),
    );
    rows.push(row(
        "spherical_in_scaled",
        "points",
        ins.len() as f64,
        err,
        "max rel err vs mpmath",
        t,
        "l ≤ 1000, 1e-8 ≤ x ≤ 1000",
    ));

    // --- hyp0f1 by regime ----------------------------------------------------------------
    let hyp_regime = |b: f64, x: f64| -> &'static str {
        if x >= 0.0 {
            "series, x ≥ 0"
        } else if -x <= b {
            "series, −b ≤ x < 0"
        } else {
            let nu = b - 1.0;
            let t = 2.0 * (-x).sqrt();
            if nu.abs() <= 30.0 && t >= 40.0 + nu * nu {
                "Hankel asymptotic, x < 0"
            } else {
                "backward contiguous recurrence, x < 0"
            }
        }
    };
    let hyp: Vec<(f64, f64, f64, f64)> = data["hyp0f1"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|e| (num(&e["b"]), num(&e["x"]), num(&e["f"]), num(&e["cond"])))
        .filter(|p| p.2.is_finite() && p.2 != 0.0)
        .collect();
    for reg in [
        "series, x ≥ 0",
        "series, −b ≤ x < 0",
        "Hankel asymptotic, x < 0",
        "backward contiguous recurrence, x < 0",
    ] {
        let p: Vec<_> = hyp.iter().filter(|p| hyp_regime(p.0, p.1) == reg).collect();
        if p.is_empty() {
            continue;
        }
        // Ill-conditioned points (cond > 1e3) are timed but left out of the error maximum.
        let (err, t) = sweep(
            budget,
            &p,
            |&&(b, x, w, cond)| {
                if cond <= 1e3 {
                    (sp::hyp0f1(b, x) - w).abs() / w.abs()
                } else {
                    0.0
                }
            },
            |&&(b, x, _, _)| sp::hyp0f1(b, x),
        );
        let xmax = p.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
        rows.push(row(
            "hyp0f1",
            "points",
            p.len() as f64,
            err,
            "max rel err vs mpmath (cond ≤ 1e3)",
            t,
            &format!("{reg}; 0.1 ≤ b ≤ 200, |x| ≤ {xmax:.0e}"),
        ));
    }

    // --- ellipsoid ratios ----------------------------------------------------------------
    let ell: Vec<(f64, f64, Option<f64>)> = data["ellipsoid"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|e| (num(&e["s"]), num(&e["asin"]), e.get("atanh").map(num)))
        .collect();
    for (name, near) in [
        ("|s| < 0.1 (series)", true),
        ("|s| ≥ 0.1 (closed forms)", false),
    ] {
        let p: Vec<_> = ell.iter().filter(|p| (p.0.abs() < 0.1) == near).collect();
        let (ea, ta) = sweep(
            budget,
            &p,
            |p| (sp::asin_sqrt_ratio(p.0) - p.1).abs() / p.1,
            |p| sp::asin_sqrt_ratio(p.0),
        );
        rows.push(row(
            "asin_sqrt_ratio (Eq. AEllipsoid)",
            "points",
            p.len() as f64,
            ea / f64::EPSILON,
            "max rel err vs mpmath in ulp (ε)",
            ta,
            name,
        ));
        let q: Vec<_> = p.iter().filter_map(|p| p.2.map(|w| (p.0, w))).collect();
        let (et, tt) = sweep(
            budget,
            &q,
            |&(s, w)| (sp::atanh_sqrt_ratio(s) - w).abs() / w,
            |p| sp::atanh_sqrt_ratio(p.0),
        );
        rows.push(row(
            "atanh_sqrt_ratio (Eq. Fbend)",
            "points",
            q.len() as f64,
            et / f64::EPSILON,
            "max rel err vs mpmath in ulp (ε)",
            tt,
            name,
        ));
    }
    let tay: Vec<(String, f64, Vec<f64>)> = data["taylor"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|e| {
            (
                e["fn"].as_str().unwrap_or("").to_string(),
                num(&e["s0"]),
                e["coeffs"]
                    .as_array()
                    .into_iter()
                    .flatten()
                    .map(num)
                    .collect(),
            )
        })
        .collect();
    let taylor = |f: &str, s0: f64, n: usize| {
        if f == "asin" {
            sp::asin_sqrt_ratio_taylor(s0, n)
        } else {
            sp::atanh_sqrt_ratio_taylor(s0, n)
        }
    };
    let err = tay
        .iter()
        .flat_map(|(f, s0, c)| {
            let got = taylor(f, *s0, c.len() - 1);
            got.into_iter()
                .zip(c.clone())
                .map(|(g, w)| (g - w).abs() / w.abs())
        })
        .fold(0.0, f64::max);
    let t = time_per_call(budget, || {
        tay.iter()
            .map(|(f, s0, c)| taylor(f, *s0, c.len() - 1)[1])
            .sum::<f64>()
    }) / tay.len().max(1) as f64;
    rows.push(row(
        "asin/atanh_sqrt_ratio_taylor (ODE recurrence)",
        "order",
        8.0,
        err,
        "max rel err of c_0..c_8 vs mpmath",
        t,
        "−100 ≤ s0 ≤ 0.99; Miller backward where f is minimal, forward otherwise",
    ));

    // --- Gauss–Legendre: order vs error of a known integral ------------------------------
    // ∫_{-1}^{1} dx/(1+25x²) = (2/5) atan 5: poles at ±i/5 make the error fall only like
    // ρ^{−2n}, ρ = 1/5 + √(1 + 1/25), so the knob's effect is visible over many n.
    let exact = 0.4 * 5f64.atan();
    let ns: &[usize] = if opts.quick {
        &[4, 16, 64, 1000]
    } else {
        &[2, 4, 8, 16, 32, 64, 128, 256, 1000]
    };
    for &n in ns {
        let gl = sp::GaussLegendre::new(n)?;
        let v = gl.integrate(|x| 1.0 / (1.0 + 25.0 * x * x), -1.0, 1.0);
        let t = time_per_call(budget, || {
            sp::GaussLegendre::new(n)
                .map(|g| g.integrate(|x| 1.0 / (1.0 + 25.0 * x * x), -1.0, 1.0))
                .unwrap_or(f64::NAN)
        });
        let wsum: f64 = gl.weights().iter().sum();
        rows.push(row(
            "Gauss–Legendre (Newton + double-double polish)",
            "n",
            n as f64,
            (v - exact).abs() / exact,
            "rel err of ∫ dx/(1+25x²)",
            t,
            &format!(
                "construction + one integral; |Σw − 2| = {:.1e}",
                (wsum - 2.0).abs()
            ),
        ));
    }

    // --- real spherical harmonics ----------------------------------------------------------
    for l in [10u32, 50, 200] {
        let thetas = [0.01, 0.7, 1.2, 2.9];
        let want = (2.0 * f64::from(l) + 1.0) / (4.0 * std::f64::consts::PI);
        let err = thetas
            .iter()
            .map(|&th| {
                let s: f64 = (-(l as i32)..=(l as i32))
                    .map(|m| sp::real_spherical_harmonic(l, m, th, 0.3).powi(2))
                    .sum();
                (s - want).abs() / want
            })
            .fold(0.0, f64::max);
        let t = time_per_call(budget, || {
            sp::real_spherical_harmonic(l, (l / 2) as i32, 0.7, 0.3)
        });
        rows.push(row(
            "real_spherical_harmonic",
            "l",
            f64::from(l),
            err,
            "rel err of Σ_m Y_lm² = (2l+1)/4π",
            t,
            "per call at m = l/2",
        ));
    }

    Ok(rows)
}

/// The `spherical_jn` rows by regime (ours, the ratio, the real path), complex-bessel's and
/// (with `--python`) SciPy's on the same points: one round of the comparison.
fn jn_rows(opts: &BenchOpts, budget: f64, pts: &[JnPoint]) -> Vec<Row> {
    let mut rows = vec![];
    let kind = JN_KIND;
    for reg in REGIMES {
        let p: Vec<_> = pts.iter().filter(|p| regime(p.0, p.1) == reg).collect();
        let (err, t) = sweep(
            budget,
            &p,
            |&&(l, z, w, _)| (sp::spherical_jn(l, z) - w).norm() / w.norm(),
            |&&(l, z, _, _)| sp::spherical_jn(l, z).re,
        );
        rows.push(row(
            "spherical_jn",
            "points",
            p.len() as f64,
            err,
            kind,
            t,
            reg,
        ));
        let (errr, tr) = sweep(
            budget,
            &p,
            |&&(l, z, _, r)| (sp::spherical_jn_ratio(l, z) - r).norm() / r.norm(),
            |&&(l, z, _, _)| sp::spherical_jn_ratio(l, z).re,
        );
        rows.push(row(
            "spherical_jn_ratio (Lentz)",
            "points",
            p.len() as f64,
            errr,
            kind,
            tr,
            reg,
        ));
    }
    // Real fast path vs the complex routine on the real-axis inputs.
    let real: Vec<_> = pts.iter().filter(|p| p.1.im == 0.0).collect();
    let (err, t_real) = sweep(
        budget,
        &real,
        |&&(l, z, w, _)| (sp::spherical_jn_real(l, z.re) - w.re).abs() / w.re.abs(),
        |&&(l, z, _, _)| sp::spherical_jn_real(l, z.re),
    );
    let (_, t_cplx) = sweep(
        budget,
        &real,
        |_| 0.0,
        |&&(l, z, _, _)| sp::spherical_jn(l, z).re,
    );
    rows.push(row(
        "spherical_jn_real (real fast path)",
        "points",
        real.len() as f64,
        err,
        kind,
        t_real,
        &format!(
            "real axis, all regimes; spherical_jn on the same inputs: {:.0} ns",
            t_cplx * 1e9
        ),
    ));

    // --- complex-bessel (pure-Rust AMOS) on the same inputs -----------------------------
    match amos_rows(opts) {
        Ok(r) => rows.extend(r),
        Err(e) => eprintln!("special bench: complex-bessel comparison skipped: {e}"),
    }
    // --- SciPy -----------------------------------------------------------------------------
    if opts.python {
        match scipy_rows() {
            Ok(r) => rows.extend(r),
            Err(e) => rows.push(row(
                "scipy.special.spherical_jn",
                "points",
                0.0,
                f64::NAN,
                JN_KIND,
                f64::NAN,
                &format!("python comparison failed: {e}"),
            )),
        }
    }
    rows
}

/// The speed and accuracy targets, per regime, read off the rows of one run: our time per element against
/// SciPy's (at least 3× faster) and complex-bessel's (faster), and our worst relative error
/// (at most 2e-14). A regime whose comparison rows are missing (no `--python`) says so.
fn target_rows(rows: &[Row]) -> Vec<Row> {
    const SPEEDUP: f64 = 3.0;
    const MAX_ERR: f64 = 2e-14;
    let find = |method: &dyn Fn(&str) -> bool, reg: &str| {
        rows.iter()
            .find(|r| method(&r.method) && r.note.starts_with(reg))
    };
    REGIMES
        .iter()
        .filter_map(|&reg| {
            let ours = find(&|m| m == "spherical_jn", reg)?;
            let scipy = find(&|m| m.starts_with("scipy.special.spherical_jn"), reg);
            let amos = find(&|m| m.starts_with("complex-bessel"), reg);
            let vs_scipy = scipy.map(|r| r.seconds / ours.seconds);
            let vs_amos = amos.map(|r| r.seconds / ours.seconds);
            let fmt = |v: Option<f64>| v.map_or("not measured".to_string(), |v| format!("{v:.2}×"));
            let met = vs_scipy.is_some_and(|v| v >= SPEEDUP)
                && vs_amos.is_some_and(|v| v > 1.0)
                && ours.error <= MAX_ERR;
            Some(row(
                "spherical_jn speed-up (SciPy time / ours)",
                "SciPy/ours",
                vs_scipy.unwrap_or(f64::NAN),
                ours.error,
                "our max rel err vs mpmath (away from zeros)",
                ours.seconds,
                &format!(
                    "{reg}; complex-bessel/ours {}; SciPy/ours {}; target ≥ {SPEEDUP}× SciPy, \
                     faster than complex-bessel, error ≤ {MAX_ERR:.0e}: {}",
                    fmt(vs_amos),
                    fmt(vs_scipy),
                    if met {
                        "met"
                    } else if vs_scipy.is_none() {
                        "SciPy not run (--python)"
                    } else {
                        "not met"
                    }
                ),
            ))
        })
        .collect()
}

/// The batch API: all orders `0..=l+40` at each reference `z` (the reference order reached by
/// the recurrence), time per element, against the scalar function per element.
fn batch_rows(budget: f64, pts: &[JnPoint]) -> Vec<Row> {
    const EXTRA: u32 = 40;
    let mut rows = vec![];
    let sel: Vec<_> = pts.iter().filter(|p| p.1.norm_sqr() > 1e-6).collect();
    let err = sel
        .iter()
        .map(|&&(l, z, w, _)| {
            let out = sp::spherical_jn_orders(l + EXTRA, z).unwrap_or_default();
            out.get(l as usize)
                .map_or(f64::INFINITY, |v| (v - w).norm() / w.norm())
        })
        .fold(0.0, f64::max);
    let elems: usize = sel.iter().map(|p| (p.0 + EXTRA + 1) as usize).sum();
    let t_batch = time_per_call(budget, || {
        sel.iter()
            .map(|&&(l, z, _, _)| {
                sp::spherical_jn_orders(l + EXTRA, z)
                    .map(|v| v[0].re)
                    .unwrap_or(0.0)
            })
            .sum::<f64>()
    }) / elems as f64;
    let t_scalar = time_per_call(budget, || {
        sel.iter()
            .map(|&&(l, z, _, _)| {
                (0..=l + EXTRA)
                    .map(|k| sp::spherical_jn(k, z).re)
                    .sum::<f64>()
            })
            .sum::<f64>()
    }) / elems as f64;
    rows.push(row(
        "spherical_jn_orders (all orders 0..=L at one z)",
        "elements",
        elems as f64,
        err,
        "max rel err vs mpmath at the reference order l, L = l + 40 (away from zeros)",
        t_batch,
        &format!(
            "time per element; spherical_jn per element on the same orders: {:.0} ns",
            t_scalar * 1e9
        ),
    ));
    rows
}

/// Runs `cargo run --release -p elastocap-special --example vs_amos` (complex-bessel is a
/// dev-dependency of the crate, not of xtask) and keeps its complex-bessel rows.
fn amos_rows(opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.current_dir(root()).args([
        "run",
        "--release",
        "-q",
        "-p",
        "elastocap-special",
        "--example",
        "vs_amos",
        "--",
    ]);
    if opts.quick {
        cmd.arg("--quick");
    }
    let out = cmd.output()?;
    anyhow::ensure!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut rows = vec![];
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        let v: Value = serde_json::from_str(line)?;
        let method = v["method"].as_str().unwrap_or("");
        let robustness = v["note"]
            .as_str()
            .unwrap_or("")
            .starts_with("all reference points");
        if !method.starts_with("complex-bessel") && !robustness {
            continue;
        }
        rows.push(row(
            method,
            v["knob"].as_str().unwrap_or("points"),
            num(&v["knob_value"]),
            num(&v["error"]),
            v["error_kind"].as_str().unwrap_or(""),
            num(&v["seconds"]),
            v["note"].as_str().unwrap_or(""),
        ));
    }
    Ok(rows)
}

/// Runs scripts/bench/scipy_spherical_jn.py in target/bench-venv (created on demand).
fn scipy_rows() -> anyhow::Result<Vec<Row>> {
    let out = super::python::run_script(
        super::python::SCIPY,
        "scripts/bench/scipy_spherical_jn.py",
        &[],
    )?;
    let mut rows = vec![];
    for line in out.lines() {
        let v: Value = serde_json::from_str(line)?;
        rows.push(row(
            &format!(
                "scipy.special.spherical_jn (SciPy {})",
                v["scipy"].as_str().unwrap_or("?")
            ),
            "points",
            num(&v["points"]),
            num(&v["error"]),
            "max rel err vs mpmath (away from zeros)",
            num(&v["seconds"]),
            &format!(
                "{}; {} non-finite results; vectorised NumPy call, time per element",
                v["regime"].as_str().unwrap_or(""),
                num(&v["nonfinite"])
            ),
        ));
    }
    Ok(rows)
}
