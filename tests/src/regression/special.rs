//! Regression checks of the special area (`special.*`). Expected values: mpmath at 40 digits or
//! closed forms, registered by `crates/elastocap-special/data/gen-regression.py`.

use super::CheckFn;
use elastocap_special as sp;
use num_complex::Complex64;

/// The checks of this area, by id.
pub(super) fn checks() -> Vec<(&'static str, CheckFn)> {
    fn e(err: sp::Error) -> String {
        err.to_string()
    }
    vec![
        ("special.jn.l1000_z500", || {
            Ok(sp::spherical_jn(1000, Complex64::new(500.0, 0.0)).re)
        }),
        ("special.jn.l200_z150_300i.re", || {
            Ok(sp::spherical_jn(200, Complex64::new(150.0, 300.0)).re)
        }),
        ("special.jn.l200_z150_300i.im", || {
            Ok(sp::spherical_jn(200, Complex64::new(150.0, 300.0)).im)
        }),
        ("special.jn.l0_z700i", || {
            Ok(sp::spherical_jn(0, Complex64::new(0.0, 700.0)).re)
        }),
        ("special.jn.l1000_z1em8_underflow", || {
            Ok(sp::spherical_jn(1000, Complex64::new(1e-8, 0.0)).norm())
        }),
        ("special.jn_ratio.l50_z100", || {
            Ok(sp::spherical_jn_ratio(50, Complex64::new(100.0, 0.0)).re)
        }),
        ("special.in.l5_x700", || Ok(sp::spherical_in(5, 700.0))),
        ("special.in_scaled.l1000_x1000", || {
            Ok(sp::spherical_in_scaled(1000, 1000.0))
        }),
        ("special.hyp0f1.b2p5_xm1e4", || {
            sp::try_hyp0f1(2.5, -1e4).map_err(e)
        }),
        ("special.hyp0f1.b1p5_x1e5", || {
            sp::try_hyp0f1(1.5, 1e5).map_err(e)
        }),
        ("special.hyp0f1.b50p5_xm1e6", || {
            sp::try_hyp0f1(50.5, -1e6).map_err(e)
        }),
        ("special.hyp0f1.b0p1_xm30", || {
            sp::try_hyp0f1(0.1, -30.0).map_err(e)
        }),
        ("special.asin_sqrt_ratio.s_1m2em52", || {
            Ok(sp::asin_sqrt_ratio(1.0 - f64::EPSILON))
        }),
        ("special.asin_sqrt_ratio.s_m1e8", || {
            Ok(sp::asin_sqrt_ratio(-1e8))
        }),
        ("special.atanh_sqrt_ratio.s_1m2em52", || {
            Ok(sp::atanh_sqrt_ratio(1.0 - f64::EPSILON))
        }),
        ("special.atanh_sqrt_ratio.s_1em9", || {
            Ok(sp::atanh_sqrt_ratio(1e-9))
        }),
        ("special.asin_taylor.s0_0.c4", || {
            Ok(sp::try_asin_sqrt_ratio_taylor(0.0, 4).map_err(e)?[4])
        }),
        ("special.atanh_taylor.s0_m3.c5", || {
            Ok(sp::try_atanh_sqrt_ratio_taylor(-3.0, 5).map_err(e)?[5])
        }),
        ("special.gauss_legendre.n1000_weight_sum", || {
            Ok(sp::GaussLegendre::new(1000)
                .map_err(e)?
                .weights()
                .iter()
                .sum())
        }),
        ("special.gauss_legendre.n20_exp", || {
            Ok(sp::GaussLegendre::new(20)
                .map_err(e)?
                .integrate(f64::exp, -1.0, 1.0))
        }),
        ("special.ylm.l200_m150", || {
            Ok(sp::real_spherical_harmonic(200, 150, 1.0, 0.25))
        }),
        ("special.ylm.l200_addition", || {
            Ok((-200..=200)
                .map(|m| sp::real_spherical_harmonic(200, m, 0.7, 0.3).powi(2))
                .sum())
        }),
    ]
}
