//! Accuracy and speed of `spherical_jn` against `complex-bessel` (pure-Rust port of AMOS
//! TOMS 644, `j_l(z) = √(π/(2z)) J_{l+1/2}(z)`), on the inputs of `data/reference.json`.
//!
//! Prints one JSON object per line (the fields of the xtask bench `Row`); run by
//! `cargo xtask bench special` as
//! `cargo run --release -p elastocap-special --example vs_amos -- [--quick]`.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // an example stops at its first failure

use elastocap_special::{Complex64, spherical_jn};
use std::hint::black_box;
use std::time::Instant;

/// Points whose relative condition number `|z j_l'/j_l|` exceeds this are "near a zero"
/// and left out of the error maximum (same convention as tests/it/bessel.rs).
const COND_AWAY_FROM_ZERO: f64 = 2e3;

struct Point {
    l: u32,
    z: Complex64,
    want: Complex64,
}

/// The regime label used by the bench (also by xtask/src/bench/special.rs).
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

fn amos_jn(l: u32, z: Complex64) -> Option<Complex64> {
    let nu = f64::from(l) + 0.5;
    let j = complex_bessel::besselj(nu, z).ok()?;
    let pre = (Complex64::new(std::f64::consts::FRAC_PI_2, 0.0) / z).sqrt();
    Some(pre * j)
}

fn time_per_call(points: &[&Point], reps: usize, f: impl Fn(u32, Complex64) -> Complex64) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let t = Instant::now();
        for _ in 0..reps {
            for p in points {
                black_box(f(black_box(p.l), black_box(p.z)));
            }
        }
        best = best.min(t.elapsed().as_secs_f64() / (reps * points.len()) as f64);
    }
    best
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/reference.json");
    let data: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).expect("reference.json"))
            .expect("json");
    let parse = |v: &serde_json::Value| -> f64 { v.as_str().unwrap().parse().unwrap() };
    let mut points = vec![];
    for e in data["jn"].as_array().unwrap() {
        let want = Complex64::new(parse(&e["j_re"]), parse(&e["j_im"]));
        let cond = e["cond"].as_f64().unwrap();
        if cond > COND_AWAY_FROM_ZERO || want.norm() < 2.3e-308 || !want.norm().is_finite() {
            continue;
        }
        points.push(Point {
            l: e["l"].as_u64().unwrap() as u32,
            z: Complex64::new(parse(&e["re"]), parse(&e["im"])),
            want,
        });
    }
    // Robustness over every reference point, including true under/overflow: a failure is an
    // error or non-finite result where the true value is finite in f64, or a result that is not
    // (nearly) zero where the true value underflows.
    let (mut fail_ours, mut fail_amos, mut total) = (0usize, 0usize, 0usize);
    for e in data["jn"].as_array().unwrap() {
        let l = e["l"].as_u64().unwrap() as u32;
        let z = Complex64::new(parse(&e["re"]), parse(&e["im"]));
        let want = Complex64::new(parse(&e["j_re"]), parse(&e["j_im"]));
        let finite = want.norm().is_finite();
        let bad = |v: Option<Complex64>| match v {
            None => finite,
            Some(v) if !(v.re.is_finite() && v.im.is_finite()) => finite,
            Some(v) if want.norm() < 1e-320 => v.norm() > 1e-300,
            Some(_) => false,
        };
        total += 1;
        fail_ours += usize::from(bad(Some(spherical_jn(l, z))));
        fail_amos += usize::from(bad(amos_jn(l, z)));
    }
    for (method, fails) in [
        ("spherical_jn (ours)", fail_ours),
        ("complex-bessel 0.5 √(π/2z)·J_{l+1/2}", fail_amos),
    ] {
        println!(
            "{}",
            serde_json::json!({
                "method": method, "knob": "points", "knob_value": total as f64,
                "error": fails as f64, "error_kind": "inputs with error/inf/NaN where the true j_l is finite, or non-zero where it underflows",
                "seconds": f64::NAN, "note": "all reference points incl. |Im z| = 700 and deep underflow",
            })
        );
    }
    let reps = if quick { 1 } else { 5 };
    for reg in [
        "small |z|² ≤ l+3/2 (series)",
        "moderate l < 100, |Im z| ≤ 100",
        "large l ≥ 100",
        "large |Im z| > 100",
    ] {
        let pts: Vec<&Point> = points.iter().filter(|p| regime(p.l, p.z) == reg).collect();
        let (mut worst_ours, mut worst_amos, mut failed) = (0.0_f64, 0.0_f64, 0usize);
        for p in &pts {
            let ours = spherical_jn(p.l, p.z);
            worst_ours = worst_ours.max((ours - p.want).norm() / p.want.norm());
            match amos_jn(p.l, p.z) {
                Some(v) if v.re.is_finite() && v.im.is_finite() => {
                    worst_amos = worst_amos.max((v - p.want).norm() / p.want.norm());
                }
                _ => failed += 1,
            }
        }
        let t_ours = time_per_call(&pts, reps, spherical_jn);
        let t_amos = time_per_call(&pts, reps, |l, z| {
            amos_jn(l, z).unwrap_or(Complex64::new(f64::NAN, f64::NAN))
        });
        let row = |method: &str, err: f64, t: f64, note: String| {
            serde_json::json!({
                "method": method, "knob": "points", "knob_value": pts.len() as f64,
                "error": err, "error_kind": "max rel err vs mpmath (away from zeros)",
                "seconds": t, "note": note,
            })
        };
        println!(
            "{}",
            row(
                "spherical_jn (ours)",
                worst_ours,
                t_ours,
                format!("{reg}; same inputs as complex-bessel")
            )
        );
        println!(
            "{}",
            row(
                "complex-bessel 0.5 √(π/2z)·J_{l+1/2}",
                worst_amos,
                t_amos,
                format!(
                    "{reg}; {failed} of {} inputs returned an error or non-finite value (excluded from the max)",
                    pts.len()
                )
            )
        );
    }
}
