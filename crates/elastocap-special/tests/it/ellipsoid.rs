//! Ellipsoid ratios (Eq. AEllipsoid, Eq. Fbend) and their Taylor coefficients against mpmath.

use crate::reference::{f, num, table};
use elastocap_special::{
    Error, asin_sqrt_ratio, asin_sqrt_ratio_taylor, atanh_sqrt_ratio, atanh_sqrt_ratio_taylor,
    try_atanh_sqrt_ratio_taylor,
};

/// "A few ulp": 4 ulp relative (the closed forms chain sqrt, atan2/log1p/asinh and a division,
/// each ≤ 1 ulp, and the conditioning of these functions in s is ≤ 1 away from s = 1).
const TOL_ULP: f64 = 4.0 * f64::EPSILON;
/// Near s = 1 the functions themselves are ill-conditioned (`s f'/f ~ 1/√(1−s)` and
/// `~ 1/((1−s) ln(1/(1−s)))`), but the inputs are exact doubles and `1 − s` is computed
/// exactly, so the few-ulp target still applies there.
#[test]
fn ratios_match_mpmath_to_a_few_ulp() {
    let mut worst_asin: f64 = 0.0;
    let mut worst_atanh: f64 = 0.0;
    for e in table("ellipsoid") {
        let s = f(&e["s"]);
        let want = num(&e["asin"]).value;
        let got = asin_sqrt_ratio(s);
        let err = (got - want).abs() / want;
        assert!(
            err <= TOL_ULP,
            "asin_sqrt_ratio({s}) = {got}, want {want}, {err:e}"
        );
        worst_asin = worst_asin.max(err);
        if let Some(v) = e.get("atanh") {
            let want = num(v).value;
            let got = atanh_sqrt_ratio(s);
            let err = (got - want).abs() / want;
            assert!(
                err <= TOL_ULP,
                "atanh_sqrt_ratio({s}) = {got}, want {want}, {err:e}"
            );
            worst_atanh = worst_atanh.max(err);
        }
    }
    eprintln!(
        "ellipsoid ratios: worst {:.2} ulp (asin), {:.2} ulp (atanh)",
        worst_asin / f64::EPSILON,
        worst_atanh / f64::EPSILON
    );
}

#[test]
fn ratios_limits_and_bad_input() {
    assert_eq!(asin_sqrt_ratio(0.0), 1.0);
    assert_eq!(atanh_sqrt_ratio(0.0), 1.0);
    assert_eq!(asin_sqrt_ratio(-0.0), 1.0);
    // s → 1⁻: artanh diverges logarithmically; +inf at s = 1 (λ = 0), documented.
    assert_eq!(atanh_sqrt_ratio(1.0), f64::INFINITY);
    let a = atanh_sqrt_ratio(1.0 - 1e-15);
    assert!(a.is_finite() && a > 17.0);
    assert_eq!(asin_sqrt_ratio(f64::NEG_INFINITY), 0.0);
    assert_eq!(atanh_sqrt_ratio(f64::NEG_INFINITY), 0.0);
    assert!(asin_sqrt_ratio(1.0 + 1e-15).is_nan());
    assert!(atanh_sqrt_ratio(2.0).is_nan());
    assert!(asin_sqrt_ratio(f64::NAN).is_nan());
    assert!(atanh_sqrt_ratio(f64::NAN).is_nan());
    // Continuity across the series/closed-form switch at |s| = 0.1.
    for s0 in [0.1_f64, -0.1] {
        let below = asin_sqrt_ratio(s0 * (1.0 - 1e-15));
        let above = asin_sqrt_ratio(s0);
        assert!((below - above).abs() <= 4.0 * f64::EPSILON);
        let below = atanh_sqrt_ratio(s0 * (1.0 - 1e-15));
        let above = atanh_sqrt_ratio(s0);
        assert!((below - above).abs() <= 4.0 * f64::EPSILON);
    }
    assert!(matches!(
        try_atanh_sqrt_ratio_taylor(1.0, 3),
        Err(Error::InvalidParameter { name: "s0", .. })
    ));
    assert!(asin_sqrt_ratio_taylor(1.5, 2).iter().all(|c| c.is_nan()));
}

/// Taylor coefficients: each `c_k` to 1e-13 relative (the recurrences add ≲ k ulp, and the
/// forward branch starts from `f'(s0)` obtained with a cancellation ≲ 10×).
const TOL_TAYLOR: f64 = 1e-13;

#[test]
fn taylor_coefficients_match_mpmath() {
    for e in table("taylor") {
        let s0 = f(&e["s0"]);
        let want: Vec<f64> = e["coeffs"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| num(v).value)
            .collect();
        let order = want.len() - 1;
        let got = match e["fn"].as_str().unwrap() {
            "asin" => asin_sqrt_ratio_taylor(s0, order),
            _ => atanh_sqrt_ratio_taylor(s0, order),
        };
        assert_eq!(got.len(), order + 1);
        for (k, (g, w)) in got.iter().zip(&want).enumerate() {
            let err = (g - w).abs() / w.abs();
            assert!(
                err <= TOL_TAYLOR,
                "{} taylor at s0={s0}, k={k}: {g} vs {w} ({err:e})",
                e["fn"]
            );
        }
    }
}
