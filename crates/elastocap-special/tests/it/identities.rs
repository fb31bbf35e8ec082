//! Identities on random inputs (proptest).

use elastocap_special::{Complex64, spherical_in, spherical_jn, spherical_jn_real};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;

/// Fixed seed: CI runs the same cases every time (a failure reproduces exactly).
const SEED: u64 = 20261214;

fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        rng_seed: RngSeed::Fixed(SEED),
        ..ProptestConfig::default()
    }
}

/// Identities mix several evaluations, each ≲ 1e-14 relative; 1e-12 leaves room for the
/// conditioning of a sum that partly cancels (measured against the sum of magnitudes).
const TOL: f64 = 1e-12;

fn z_strategy() -> impl Strategy<Value = Complex64> {
    (-3.0f64..3.0, -1.0f64..1.0, 0.0f64..1.0).prop_map(|(lr, ang, _)| {
        let r = 10f64.powf(lr);
        let a = ang * std::f64::consts::PI;
        // keep |Im z| ≤ 700
        let z = Complex64::from_polar(r, a);
        Complex64::new(z.re, z.im.clamp(-700.0, 700.0))
    })
}

proptest! {
    #![proptest_config(config(200))]

    /// j_{l−1} + j_{l+1} = (2l+1)/z j_l
    #[test]
    fn three_term_recurrence(l in 1u32..300, z in z_strategy()) {
        // Keep j_l(z) ≳ (|z|/2l)^l away from underflow: l ≤ 10|z| + 5.
        let l = l.min((10.0 * z.norm()) as u32 + 5).max(1);
        let a = spherical_jn(l - 1, z);
        let b = spherical_jn(l, z);
        let c = spherical_jn(l + 1, z);
        let lhs = a + c;
        let rhs = b * (f64::from(2 * l + 1) / z);
        let scale = a.norm() + c.norm() + rhs.norm();
        prop_assume!(scale > 1e-290 && scale.is_finite());
        prop_assert!((lhs - rhs).norm() <= TOL * scale, "l={} z={} {} {}", l, z, lhs, rhs);
    }

    /// j_l(−z) = (−1)^l j_l(z) and j_l(z̄) = conj j_l(z)
    #[test]
    fn parity_and_conjugation(l in 0u32..1000, z in z_strategy()) {
        let v = spherical_jn(l, z);
        let sign = if l % 2 == 0 { 1.0 } else { -1.0 };
        let vm = spherical_jn(l, -z);
        let vc = spherical_jn(l, z.conj());
        let tol = 1e-14 * v.norm();
        prop_assert!((vm - v * sign).norm() <= tol, "{} {}", vm, v);
        prop_assert!((vc - v.conj()).norm() <= tol, "{} {}", vc, v);
    }

    /// Σ_l (2l+1) j_l(x)² = 1 for real x (truncated where the terms have died out).
    #[test]
    fn sum_rule(x in -200.0f64..200.0) {
        let lmax = (x.abs() + 40.0 + 4.0 * x.abs().cbrt()) as u32;
        let s: f64 = (0..=lmax).map(|l| f64::from(2 * l + 1) * spherical_jn_real(l, x).powi(2)).sum();
        prop_assert!((s - 1.0).abs() <= 1e-13 * f64::from(lmax).sqrt(), "x={} sum={}", x, s);
    }

    /// Real path = complex path on the real axis (same regimes, real vs complex arithmetic).
    #[test]
    fn real_path_agrees(l in 0u32..600, x in -1000.0f64..1000.0) {
        let a = spherical_jn_real(l, x);
        let b = spherical_jn(l, Complex64::new(x, 0.0));
        prop_assert!(b.im == 0.0);
        // Near a zero of j_l the two roundings differ by ~ε times the envelope 1/|x|.
        let envelope = if f64::from(l) < x.abs() { 1.0 / x.abs() } else { 0.0 };
        prop_assert!((a - b.re).abs() <= 1e-13 * (a.abs() + envelope), "l={} x={} {} {}", l, x, a, b.re);
    }

    /// Closed forms for l ≤ 3 at moderate |z| (where they do not cancel).
    #[test]
    fn closed_forms(r in 2.0f64..50.0, a in -std::f64::consts::PI..std::f64::consts::PI) {
        let z = Complex64::from_polar(r, a);
        let (s, c) = (z.sin(), z.cos());
        let j = [
            s / z,
            s / (z * z) - c / z,
            (3.0 / (z * z) - 1.0) * s / z - 3.0 * c / (z * z),
            (15.0 / (z * z * z) - 6.0 / z) * s / z - (15.0 / (z * z) - 1.0) * c / z,
        ];
        for (l, want) in j.iter().enumerate() {
            let got = spherical_jn(l as u32, z);
            let scale = (s.norm() + c.norm()) / z.norm();
            prop_assert!((got - want).norm() <= 1e-13 * scale, "l={} z={} {} {}", l, z, got, want);
        }
    }

    /// i_l(x) = (−i)^l j_l(i x)
    #[test]
    fn modified_is_imaginary_axis(l in 0u32..200, x in -600.0f64..600.0) {
        let j = spherical_jn(l, Complex64::new(0.0, x));
        let mi = Complex64::new(0.0, -1.0).powu(l);
        let want = (mi * j).re;
        let got = spherical_in(l, x);
        prop_assert!((got - want).abs() <= 1e-13 * got.abs().max(1e-300), "l={} x={} {} {}", l, x, got, want);
    }
}

proptest! {
    #![proptest_config(config(100))]

    /// An independent implementation, complex-bessel (pure-Rust AMOS 644), agrees:
    /// j_l(z) = √(π/(2z)) J_{l+1/2}(z). AMOS itself is good to ~1e-12 here (see the bench), so
    /// 1e-11 tests agreement without claiming AMOS' accuracy for ours. Off-axis points
    /// (|arg z| mod π ≥ 0.05) keep clear of the real zeros.
    #[test]
    fn agrees_with_complex_bessel(l in 0u32..200, r in 0.01f64..300.0, a in 0.05f64..(std::f64::consts::PI - 0.05)) {
        let z = Complex64::from_polar(r, a);
        prop_assume!(z.im.abs() < 300.0);
        let ours = spherical_jn(l, z);
        prop_assume!(ours.norm() > 1e-290 && ours.norm() < 1e290);
        let j = complex_bessel::besselj(f64::from(l) + 0.5, z);
        prop_assume!(j.is_ok());
        let amos = (Complex64::new(std::f64::consts::FRAC_PI_2, 0.0) / z).sqrt() * j.unwrap();
        prop_assert!((ours - amos).norm() <= 1e-11 * ours.norm(), "l={} z={} {} {}", l, z, ours, amos);
    }
}
