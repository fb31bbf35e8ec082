//! Planar half-space: thresholds, roots, velocities, limits, hard corners, bad input.

use elastocap_dispersion::Error;
use elastocap_dispersion::planar::*;
use num_complex::Complex64;

/// References from `data/gen-planar-reference.py` (mpmath, 40 digits; 30 written).
fn reference(key: &str) -> f64 {
    let text = include_str!("../../data/planar-reference.json");
    let v: serde_json::Value = serde_json::from_str(text).unwrap();
    v[key].as_str().unwrap().parse().unwrap()
}

/// A few ulps of an O(1) quantity computed by O(10) flops.
const ROUND: f64 = 1e-14;
/// The region edges are nested Brent searches at 1e-14 over roots at 1e-15; the tip sits on a flat
/// maximum, so its q̃ is good to ~√ε relative in principle, measured ~1e-13.
const REGION_Q: f64 = 1e-10;

#[test]
fn critical_point_is_3_and_1_over_27() {
    let (q, k) = critical_point();
    assert!((q - 3.0).abs() <= ROUND, "{q}");
    assert!((k - 1.0 / 27.0).abs() <= ROUND / 27.0, "{k}");
    assert!((q - reference("q_star")).abs() <= ROUND);
    assert!((k - reference("kappa_star")).abs() <= ROUND / 27.0);
    // the static curve κ̃_u(q̃) peaks there
    for dq in [-1e-3, 1e-3] {
        assert!(unstable_kappa(3.0 + dq) < k);
    }
}

#[test]
fn double_root_at_the_critical_point() {
    let (qs, ks) = critical_point();
    let par = Params::active(ks);
    // ω̃² ≥ 0 touches zero quadratically: ω̃²(q*±h)/h² tends to the same constant from both sides
    let c: Vec<f64> = [1e-2, 1e-3, -1e-3, -1e-2]
        .iter()
        .map(|&h| par.solve(qs + h).unwrap().omega2 / (h * h))
        .collect();
    assert!(c.iter().all(|&x| x > 0.0), "{c:?}");
    assert!((c[1] - c[2]).abs() < 1e-2 * c[1], "{c:?}");
    let r = par.solve(qs).unwrap();
    assert!(r.omega2.abs() < 1e-14, "{}", r.omega2);
    assert!(par.domega2_dq(qs).unwrap().abs() < 1e-13);
    // and the band closes: just below κ̃* it has width ∝ √(κ̃* − κ̃)
    let w = |dk: f64| {
        let (a, b) = unstable_band(ks - dk).unwrap().unwrap();
        b - a
    };
    let ratio = w(1e-6) / w(1e-8);
    assert!((ratio - 10.0).abs() < 1e-2, "{ratio}");
    assert!(unstable_band(ks).unwrap().is_none());
}

#[test]
fn residual_small_over_the_whole_range() {
    for &tension in &[Tension::Active, Tension::Passive] {
        for &k in &[0.0, 1e-8, 1e-5, 1e-2, 1.0 / 27.0, 0.1, 1.0, 1e2, 1e4] {
            let par = Params {
                tension,
                ..Params::active(k)
            };
            let qc = par.cutoff().unwrap().unwrap_or(1e6);
            for i in 1..=40 {
                let q = qc * (i as f64 / 41.0).powi(2);
                let r = par.solve(q).unwrap();
                assert!(r.residual < 1e-13, "{tension:?} κ={k} q={q}: {r:?}");
                assert!(r.alpha > 0.0 && r.iterations < 20, "{r:?}");
                // ω̃ real > 0 when stable, iσ with σ > 0 when unstable
                if r.omega2 >= 0.0 {
                    assert!(r.omega.im == 0.0 && r.omega.re >= 0.0);
                } else {
                    assert!(r.omega.re == 0.0 && r.omega.im > 0.0);
                }
            }
        }
    }
}

#[test]
fn roots_match_mpmath() {
    let w = omega(1.0, 0.1).unwrap();
    assert!((w.re - reference("omega_q1_k0.1")).abs() < 1e-14, "{w}");
    let w = omega(2.5, 0.01).unwrap();
    assert!(
        w.re == 0.0 && (w.im - reference("sigma_q2.5_k0.01")).abs() < 1e-14,
        "{w}"
    );
    let w = Params::passive(0.2).omega(0.5).unwrap();
    assert!(
        (w.re - reference("omega_passive_q0.5_k0.2")).abs() < 1e-14,
        "{w}"
    );
    let qc = Params::active(1.0).cutoff().unwrap().unwrap();
    assert!((qc - reference("cutoff_k1")).abs() < 1e-14);
}

#[test]
fn omega_vanishes_linearly_at_the_band_edges() {
    let k = 0.01;
    let (q1, q2) = unstable_band(k).unwrap().unwrap();
    let par = Params::active(k);
    for q_edge in [q1, q2] {
        let slope = par.domega2_dq(q_edge).unwrap();
        for h in [1e-4, 1e-6, 1e-8] {
            for dq in [h, -h] {
                let q = q_edge * (1.0 + dq);
                let w2 = par.solve(q).unwrap().omega2;
                let lin = slope * (q - q_edge);
                // relative departure from the linear law is O(h): curvature, not rounding
                assert!(
                    (w2 / lin - 1.0).abs() < 30.0 * h,
                    "edge {q_edge} h {dq}: {w2} vs {lin}"
                );
            }
        }
    }
    // stable outside, unstable inside
    assert!(par.solve(q1 * 0.999).unwrap().omega2 > 0.0);
    assert!(par.solve(q1 * 1.001).unwrap().omega2 < 0.0);
    assert!(par.solve(q2 * 1.001).unwrap().omega2 > 0.0);
}

#[test]
fn unstable_band_extremes() {
    // κ̃ → 0: q̃1 → 2 + 4κ̃ (expanding κ̃q³ − q + 2 = 0), q̃2 ~ 1/√κ̃ − 1
    for k in [1e-8, 1e-6] {
        let (q1, q2) = unstable_band(k).unwrap().unwrap();
        assert!((q1 - (2.0 + 8.0 * k)).abs() < 1e3 * k * k + ROUND, "{q1}");
        assert!(
            (q2 - (1.0 / k.sqrt() - 1.0)).abs() < 10.0 * k.sqrt(),
            "{q2}"
        );
        for q in [q1, q2] {
            assert!((k * q * q * q - q + 2.0).abs() < 1e-12 * q);
        }
    }
    assert_eq!(unstable_band(0.0).unwrap(), Some((2.0, f64::INFINITY)));
    assert!(unstable_band(1e4).unwrap().is_none());
}

#[test]
fn leaky_cutoff_below_and_above() {
    for par in [
        Params::active(1e-3),
        Params::active(1.0),
        Params::active(1e4),
        Params::passive(0.0),
        Params::passive(1.0),
    ] {
        let qc = par.cutoff().unwrap().unwrap();
        assert!((par.stiffness(qc) - 1.0).abs() < 1e-14);
        // just below: phase speed → c_T, penetration depth → ∞
        let r = par.solve(qc * (1.0 - 1e-10)).unwrap();
        assert!(
            (r.omega.re / (qc * (1.0 - 1e-10)) - 1.0).abs() < 1e-9,
            "{r:?}"
        );
        // f(a) ≈ (p − 1) + 4a near a = 0: the decay rate vanishes linearly (rounding of 1 − p ~ 1e-9
        // limits the comparison to ~1e-6)
        let qb = qc * (1.0 - 1e-10);
        let a_lin = (1.0 - par.stiffness(qb)) / 4.0;
        assert!(
            (r.alpha / qb / a_lin - 1.0).abs() < 1e-5,
            "{} vs {a_lin}",
            r.alpha / qb
        );
        // just above: a typed error carrying the cutoff
        match par.solve(qc * (1.0 + 1e-10)) {
            Err(Error::NoDecayingRoot { q, cutoff }) => {
                assert_eq!(q, qc * (1.0 + 1e-10));
                assert_eq!(cutoff, qc);
            }
            other => panic!("{other:?}"),
        }
    }
    // active without bending is never leaky
    assert_eq!(Params::active(0.0).cutoff().unwrap(), None);
    assert!(Params::active(0.0).solve(1e8).is_ok());
}

#[test]
fn passive_limits_rayleigh_and_capillary() {
    let xi = rayleigh_xi();
    assert!((xi - reference("rayleigh_xi")).abs() < ROUND);
    let x = xi * xi;
    assert!((x * x * x - 8.0 * x * x + 24.0 * x - 16.0).abs() < 1e-13);
    // q̃ → 0: surface terms vanish, ω̃/q̃ → ξ with an O(q̃) correction (both signs of γ)
    for par in [Params::passive(0.0), Params::active(0.0)] {
        let d1 = par.phase_velocity(1e-4).unwrap().re - xi;
        let d2 = par.phase_velocity(1e-5).unwrap().re - xi;
        assert!((d1 / d2 - 10.0).abs() < 1e-3, "{d1} {d2}");
    }
    // capillary waves: the radiating root has Re ω̃² / q̃³ → 1 with an O(1/q̃) correction
    let dev = |q: f64| Params::passive(0.0).radiating_omega2(q).unwrap().re / q.powi(3) - 1.0;
    let r = dev(1e3) / dev(1e4);
    assert!((r - 10.0).abs() < 0.1, "{r}");
    assert!(Params::passive(0.0).radiating_omega2(1e3).unwrap().im < 0.0);
}

/// ω̃²(q̃) in complex arithmetic (complex-step reference; test-only): Newton on the complex cubic
/// g(e) = 0 from the real root.
fn omega2_complex(par: &Params, q: Complex64) -> Complex64 {
    let s = par.tension.sign();
    let p = s * q + par.kappa_gamma * q * q * q;
    let mut e = Complex64::new(par.solve(q.re).unwrap().e, 0.0);
    for _ in 0..50 {
        let g = 4.0 + 2.0 * p - (8.0 + p) * e + 4.0 * e * e - e * e * e;
        let dg = -(8.0 + p) + 8.0 * e - 3.0 * e * e;
        e -= g / dg;
    }
    q * q * e * (2.0 - e)
}

#[test]
fn group_velocity_matches_complex_step_and_mpmath() {
    let h = 1e-30;
    for &(k, tension) in &[
        (0.1, Tension::Active),
        (0.045, Tension::Active),
        (0.01, Tension::Active),
        (0.3, Tension::Passive),
    ] {
        let par = Params {
            tension,
            ..Params::active(k)
        };
        for &q in &[0.3, 1.0, 1.9, 2.2, 2.5, 4.0] {
            let Ok(r) = par.solve(q) else { continue };
            let d_cs = omega2_complex(&par, Complex64::new(q, h)).im / h;
            let d = par.domega2_dq(q).unwrap();
            assert!(
                (d - d_cs).abs() < 1e-13 * (1.0 + d.abs()),
                "κ={k} q={q}: {d} vs {d_cs}"
            );
            let vg = par.group_velocity(q).unwrap();
            let expect = Complex64::new(d_cs, 0.0) / (2.0 * r.omega);
            assert!((vg - expect).norm() < 1e-12 * (1.0 + vg.norm()));
        }
    }
    let vg = Params::active(0.1).group_velocity(1.0).unwrap();
    assert!((vg.re - reference("vg_q1_k0.1")).abs() < 1e-13, "{vg}");
    let vg = Params::active(0.045).group_velocity(2.2).unwrap();
    assert!((vg.re - reference("vg_q2.2_k0.045")).abs() < 1e-13, "{vg}");
    // unstable: ω̃ = iσ gives v_g = i dσ/dq̃
    assert!(Params::active(0.01).group_velocity(2.5).unwrap().re == 0.0);
}

#[test]
fn negative_group_velocity_region_matches_mpmath() {
    let r = neg_group_velocity_region().unwrap();
    assert!(
        (r.kappa_max - reference("ngv_kappa_max")).abs() < 1e-13,
        "{r:?}"
    );
    assert!(
        (r.q_at_kappa_max - reference("ngv_q_at_kappa_max")).abs() < REGION_Q,
        "{r:?}"
    );
    assert!(
        (r.q_onset - reference("ngv_q_onset")).abs() < 1e-13,
        "{r:?}"
    );
    // the caption's "≈ 1.5 κ̃*" and "q̃ ≳ 0.8 q̃*" are not the region's extent
    let (qs, ks) = critical_point();
    assert!((r.kappa_max / ks - 1.5).abs() > 0.1 && (r.q_onset / qs - 0.8).abs() > 0.3);
}

#[test]
fn negative_group_velocity_band_edges() {
    for k in [0.0, 1e-3, 0.02, 1.0 / 27.0, 0.042, 0.048] {
        let (qa, qb) = neg_group_velocity_band(k).unwrap().unwrap();
        let par = Params::active(k);
        let vg = |q: f64| par.group_velocity(q).unwrap().re;
        assert!(
            vg(qa * (1.0 - 1e-6)) > 0.0 && vg(qa * (1.0 + 1e-6)) < 0.0,
            "κ={k}: {qa}"
        );
        assert!(vg(0.5 * (qa + qb)) < 0.0);
        if qb < unstable_band(k).unwrap().map_or(f64::INFINITY, |b| b.0) {
            assert!(
                vg(qb * (1.0 - 1e-6)) < 0.0 && vg(qb * (1.0 + 1e-6)) > 0.0,
                "κ={k}: {qb}"
            );
        }
    }
    assert!(neg_group_velocity_band(0.0491).unwrap().is_none());
}

#[test]
fn group_velocity_sign_edge_rises_with_kappa() {
    // the region description needs ∂B/∂κ̃ > 0: sample d(ω̃²)/dq̃ along κ̃ at fixed q̃
    for &q in &[1.5, 2.0, 2.5, 2.9] {
        let mut last = f64::NEG_INFINITY;
        for i in 0..30 {
            let k = unstable_kappa(q).max(0.0) + 0.002 * i as f64;
            let d = Params::active(k).domega2_dq(q).unwrap();
            assert!(d > last, "q={q} κ={k}");
            last = d;
        }
        if let Some(kb) = neg_group_velocity_kappa(q).unwrap() {
            assert!(Params::active(kb).domega2_dq(q).unwrap().abs() < 1e-12);
        }
    }
    assert!(neg_group_velocity_kappa(1.2).unwrap().is_none());
    assert!(neg_group_velocity_kappa(3.2).unwrap().is_none());
}

#[test]
fn bad_input_is_a_typed_error() {
    let name_of = |e: Error| match e {
        Error::InvalidParameter { name, .. } => name,
        other => panic!("{other:?}"),
    };
    assert_eq!(name_of(omega(0.0, 0.1).unwrap_err()), "q_gamma");
    assert_eq!(name_of(omega(-1.0, 0.1).unwrap_err()), "q_gamma");
    assert_eq!(name_of(omega(f64::NAN, 0.1).unwrap_err()), "q_gamma");
    assert_eq!(name_of(omega(1.0, -0.1).unwrap_err()), "kappa_gamma");
    assert_eq!(name_of(omega(1.0, f64::NAN).unwrap_err()), "kappa_gamma");
    assert_eq!(name_of(unstable_band(-1.0).unwrap_err()), "kappa_gamma");
    assert_eq!(
        name_of(
            Params {
                tol: 0.0,
                ..Params::active(0.1)
            }
            .solve(1.0)
            .unwrap_err()
        ),
        "tol"
    );
    assert_eq!(
        name_of(neg_group_velocity_band(f64::INFINITY).unwrap_err()),
        "kappa_gamma"
    );
}

#[test]
fn tolerance_knob_controls_the_error() {
    let exact = reference("omega_q1_k0.1");
    let mut last_iter = 0;
    for tol in [1e-2, 1e-4, 1e-8, 1e-12, 1e-16] {
        let r = Params {
            tol,
            ..Params::active(0.1)
        }
        .solve(1.0)
        .unwrap();
        // Newton's stopping step bounds the error (quadratic convergence: error ≪ last step)
        assert!(
            (r.omega.re - exact).abs() <= tol * exact + 1e-16,
            "tol {tol}: {}",
            r.omega.re
        );
        assert!(r.iterations >= last_iter);
        last_iter = r.iterations;
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(200))]

    /// The method's premise: for p < 1 the cubic f(a) = a³ + a² + (3+p)a + p − 1 has exactly one root
    /// a > 0 and f changes sign only there on a ≥ 0; for p ≥ 1 it is positive on a ≥ 0 (leaky).
    #[test]
    fn cubic_has_one_decaying_root_or_none(lp in -8.0f64..0.0, sign in proptest::bool::ANY, k in 0.0f64..10.0) {
        let p = if sign { 1.0 - 10f64.powf(lp * 0.5 + 4.0) } else { 1.0 + 10f64.powf(lp) * k };
        let f = |a: f64| a * a * a + a * a + (3.0 + p) * a + p - 1.0;
        // q̃ with sgn γ q̃ + κ̃q̃³ = p for a passive solid with κ̃ = 0 is q̃ = p (p > 0), or active q̃ = −p
        if p < 1.0 {
            let (par, q) = if p > 0.0 { (Params::passive(0.0), p) } else { (Params::active(0.0), -p.min(-1e-300)) };
            let r = par.solve(q).unwrap();
            let a0 = 1.0 - r.e;
            proptest::prop_assert!(a0 > 0.0);
            for i in 0..200 {
                let a = a0 * (i as f64 / 100.0);
                if (a - a0).abs() > 1e-6 * a0 {
                    proptest::prop_assert!(f(a).signum() == (a - a0).signum(), "p={p} a={a} a0={a0}");
                }
            }
        } else {
            for i in 0..200 {
                let a = 10f64.powf(-6.0 + 0.05 * i as f64);
                proptest::prop_assert!(f(a) > 0.0 || (p - 1.0) < 1e-12, "p={p} a={a}");
            }
        }
    }
}
