//! `hyp0f1` against mpmath, both signs of x, large |x|.

use crate::reference::{f, num, table};
use elastocap_special::{Error, hyp0f1, spherical_jn_real, try_hyp0f1};

/// Target relative error of `₀F₁` away from zeros of `J_{b−1}(2√−x)`.
const TOL: f64 = 1e-13;
/// For `x < 0` the evaluation passes through `t = 2√|x|`, whose rounding costs relative
/// `~ t·ε/2` in the phase of the oscillation: the allowance grows with the reference's condition
/// number `|x F'/F|` (≈ t/2 · cot away from zeros) beyond this value.
const COND_SCALE: f64 = 1e3;

#[test]
fn hyp0f1_matches_mpmath() {
    let mut worst: f64 = 0.0;
    for e in table("hyp0f1") {
        let (b, x) = (f(&e["b"]), f(&e["x"]));
        let want = num(&e["f"]);
        let cond = f(&e["cond"]);
        let got = hyp0f1(b, x);
        if want.log10 > 308.25 {
            assert_eq!(got, f64::INFINITY, "0F1({b}; {x}) overflows");
            continue;
        }
        let tol = TOL * (cond / COND_SCALE).max(1.0);
        let err = (got - want.value).abs() / want.value.abs();
        assert!(
            err <= tol,
            "0F1(;{b};{x}) = {got}, want {}, rel err {err:e} > {tol:e} (cond {cond:e})",
            want.value
        );
        if cond < COND_SCALE {
            worst = worst.max(err);
        }
    }
    eprintln!("hyp0f1: worst rel err {worst:e}");
}

/// `j_l(ω) = ω^l/(2l+1)!! · ₀F₁(; l+3/2; −ω²/4)`: the relation used for Eq. DispersionSphere.
#[test]
fn hyp0f1_reproduces_spherical_bessel() {
    for l in [0u32, 1, 2, 5, 12] {
        for &w in &[0.3, 2.0, 7.5, 19.0] {
            let mut pref = 1.0;
            for k in 1..=l {
                pref *= w / f64::from(2 * k + 1);
            }
            let via = pref * hyp0f1(f64::from(l) + 1.5, -w * w / 4.0);
            let direct = spherical_jn_real(l, w);
            // Both are ~1e-15 accurate; their difference is bounded by the sum, scaled by the
            // conditioning of j_l at w (≤ 20 here, away from zeros).
            assert!(
                (via - direct).abs() <= 1e-13 * direct.abs().max(1e-3),
                "l={l} w={w}: {via} vs {direct}"
            );
            // j_{l+1}/j_l = ω/(2l+3) · ₀F₁(; l+5/2; −ω²/4)/₀F₁(; l+3/2; −ω²/4)
            let lf = f64::from(l);
            let ratio = w / (2.0 * lf + 3.0) * hyp0f1(lf + 2.5, -w * w / 4.0)
                / hyp0f1(lf + 1.5, -w * w / 4.0);
            let want =
                elastocap_special::spherical_jn_ratio(l, elastocap_special::Complex64::new(w, 0.0))
                    .re;
            assert!(
                (ratio - want).abs() <= 1e-12 * want.abs().max(1.0),
                "ratio l={l} w={w}: {ratio} vs {want}"
            );
        }
    }
}

/// Unstable modes ω = iσ (ω² < 0) in real arithmetic:
/// `σ^l/(2l+1)!! · ₀F₁(; l+3/2; σ²/4) = i_l(σ) = (−i)^l j_l(iσ)`.
#[test]
fn hyp0f1_positive_argument_is_modified_bessel() {
    for l in [0u32, 1, 3, 10, 40] {
        for &s in &[0.5, 4.0, 25.0, 120.0] {
            let mut pref = 1.0;
            for k in 1..=l {
                pref *= s / f64::from(2 * k + 1);
            }
            let via = pref * hyp0f1(f64::from(l) + 1.5, s * s / 4.0);
            let direct = elastocap_special::spherical_in(l, s);
            // Positive series and a stable recurrence: both ≲ 1e-14; l products in `pref`.
            assert!(
                (via - direct).abs() <= 1e-13 * direct,
                "l={l} σ={s}: {via} vs {direct}"
            );
        }
    }
}

#[test]
fn hyp0f1_bad_input() {
    assert!(hyp0f1(0.0, 1.0).is_nan());
    assert!(hyp0f1(-2.5, 1.0).is_nan());
    assert!(hyp0f1(f64::NAN, 1.0).is_nan());
    assert!(hyp0f1(1.0, f64::NAN).is_nan());
    assert!(matches!(
        try_hyp0f1(0.0, 1.0),
        Err(Error::InvalidParameter { name: "b", .. })
    ));
    assert!(matches!(
        try_hyp0f1(1.0, f64::INFINITY),
        Err(Error::InvalidParameter { name: "x", .. })
    ));
    assert_eq!(hyp0f1(3.0, 0.0), 1.0);
}
