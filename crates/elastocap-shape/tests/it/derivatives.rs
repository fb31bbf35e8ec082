//! Exact derivatives against central differences on random inputs.

use elastocap_shape::{GentEllipsoid, MooneyRivlinEllipsoid};
use proptest::prelude::*;

/// Central difference with step h = 1e-5·λ: truncation h²|F'''|/6 ≲ 1e-10·λ²|F'''| and rounding
/// ε|F|/h ≲ 1e-11·|F|/λ. Relative to max(|F|, |F'|, 1)/λ both stay well below 1e-7 for
/// λ ∈ [0.05, 20] (Gent: away from the extensibility limit, see the assumption below).
const FD_REL: f64 = 1e-7;

/// `f` gives value and exact first derivative; checks F' against a difference of F and F''
/// against a difference of the exact F'.
fn check(f: impl Fn(f64) -> [f64; 4], l: f64) -> Result<(), TestCaseError> {
    let h = 1e-5 * l;
    let (p, m, d) = (f(l + h), f(l - h), f(l));
    let fd1 = (p[0] - m[0]) / (2.0 * h);
    let fd2 = (p[1] - m[1]) / (2.0 * h);
    let scale1 = d[0].abs().max(d[1].abs()).max(1.0);
    prop_assert!(
        (fd1 - d[1]).abs() < FD_REL * scale1 / l,
        "F' {} vs {}",
        d[1],
        fd1
    );
    let scale2 = d[1].abs().max(d[2].abs()).max(1.0);
    prop_assert!(
        (fd2 - d[2]).abs() < FD_REL * scale2 / l,
        "F'' {} vs {}",
        d[2],
        fd2
    );
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn mooney_rivlin_derivatives(alpha in 0.0..=1.0f64, kappa_r in 0.0..2.0f64,
                                 gamma_r in -8.0..2.0f64, lambda0 in 0.5..2.0f64,
                                 ln_l in (0.05f64).ln()..(20.0f64).ln()) {
        let e = MooneyRivlinEllipsoid { alpha, kappa_r, gamma_r, lambda0 };
        let l = ln_l.exp();
        check(|x| e.derivatives(x), l)?;
    }

    #[test]
    fn gent_derivatives(beta in 0.0..1.0f64, kappa_r in 0.0..2.0f64, gamma_r in -8.0..2.0f64,
                        ln_l in (0.3f64).ln()..(3.0f64).ln()) {
        let e = GentEllipsoid { beta, kappa_r, gamma_r, lambda0: 1.0 };
        let l = ln_l.exp();
        // Near the extensibility limit F''' diverges; stay where β(I₁ − 3) ≤ 0.8.
        let i1m3 = (l - 1.0).powi(2) * (l + 2.0) / l;
        prop_assume!(beta * i1m3 <= 0.8);
        check(|x| e.derivatives(x), l)?;
    }
}
