//! Planar half-space beyond Eq. DispersionDimensionless: compressible, Kelvin–Voigt, bulk dispersion.

use elastocap_dispersion::Error;
use elastocap_dispersion::planar::*;

#[test]
fn compressible_reduces_to_incompressible_at_rate_mu_over_m() {
    for &(k, q) in &[(0.1, 1.5), (0.01, 2.5), (1.0, 0.5)] {
        let inc = Params::active(k).solve(q).unwrap().omega2;
        let dev = |m: f64| {
            let c = Compressible {
                tension: Tension::Active,
                kappa_gamma: k,
                m,
                tol: 1e-15,
            };
            c.omega2(q).unwrap() - inc
        };
        // O(μ/M): ten times stiffer, ten times closer
        let r = dev(1e4) / dev(1e5);
        assert!((r - 10.0).abs() < 0.01, "κ={k} q={q}: ratio {r}");
        assert!(dev(1e8).abs() < 1e-7 * inc.abs().max(1.0));
    }
}

#[test]
fn compressible_rayleigh_wave_poisson_quarter() {
    // λ = μ (M = 3μ): ξ² = 2 − 2/√3 (Landau & Lifshitz §24, problem 1); p = 0 at q̃ = κ̃ = 1 (active)
    let c = Compressible {
        tension: Tension::Active,
        kappa_gamma: 1.0,
        m: 3.0,
        tol: 1e-15,
    };
    assert!((c.omega2(1.0).unwrap() - (2.0 - 2.0 / 3f64.sqrt())).abs() < 1e-14);
}

#[test]
fn compressible_static_threshold_and_cutoff() {
    for m in [1.5, 4.0, 100.0] {
        let (qs, ks) = compressible_critical_point(m).unwrap();
        assert!((qs - 3.0 * (1.0 - 1.0 / m)).abs() < 1e-15);
        let c = Compressible {
            tension: Tension::Active,
            kappa_gamma: ks,
            m,
            tol: 1e-15,
        };
        // double static root: ω̃²(q*) = 0, ω̃² > 0 on both sides
        assert!(
            c.omega2(qs).unwrap().abs() < 1e-13,
            "{}",
            c.omega2(qs).unwrap()
        );
        assert!(c.omega2(qs * 0.99).unwrap() > 0.0 && c.omega2(qs * 1.01).unwrap() > 0.0);
        let below = Compressible {
            kappa_gamma: 0.9 * ks,
            ..c
        };
        assert!(below.omega2(qs).unwrap() < 0.0);
        let qc = c.cutoff().unwrap().unwrap();
        assert!(c.omega2(qc * (1.0 - 1e-9)).is_ok());
        assert!(matches!(
            c.omega2(qc * (1.0 + 1e-9)),
            Err(Error::NoDecayingRoot { .. })
        ));
    }
    assert!(matches!(
        compressible_critical_point(1.0),
        Err(Error::InvalidParameter { name: "m", .. })
    ));
}

#[test]
fn viscous_inviscid_limit_and_residual() {
    let el = Params::active(0.1).omega(1.0).unwrap();
    let dev = |nu: f64| {
        let v = Viscous {
            tension: Tension::Active,
            kappa_gamma: 0.1,
            nu,
            tol: 1e-14,
        };
        let r = v.solve(1.0).unwrap();
        assert!(r.residual < 1e-13 && r.a.re > 0.0, "{r:?}");
        assert!(r.omega.im < 0.0, "viscosity damps: {r:?}");
        (r.omega - el).norm()
    };
    // first order in ν̃
    let r = dev(1e-3) / dev(1e-4);
    assert!((r - 10.0).abs() < 0.05, "{r}");
}

#[test]
fn viscous_overdamped_limit_rate() {
    for &(k, q) in &[(0.1, 1.0), (0.01, 2.5), (0.1, 0.3)] {
        let od = overdamped_omega(Tension::Active, k, q).unwrap();
        let dev = |nu: f64| {
            let v = Viscous {
                tension: Tension::Active,
                kappa_gamma: k,
                nu,
                tol: 1e-14,
            };
            let r = v.solve_overdamped(q).unwrap();
            assert!(
                r.omega.re.abs() < 1e-12 * r.omega.norm(),
                "overdamped root is imaginary: {r:?}"
            );
            (r.omega * nu - od).norm()
        };
        // inertia enters as (ω̃/ν̃)·ω̃ ∝ 1/ν̃²
        let r = dev(100.0) / dev(1000.0);
        assert!((r - 100.0).abs() < 1.0, "κ={k} q={q}: {r}");
    }
    // unstable in the overdamped limit exactly where inertial theory is: p < −2
    assert!(overdamped_omega(Tension::Active, 0.01, 2.5).unwrap().im > 0.0);
}

#[test]
fn viscous_unstable_mode_stays_unstable_and_imaginary() {
    let v = Viscous {
        tension: Tension::Active,
        kappa_gamma: 0.01,
        nu: 0.3,
        tol: 1e-14,
    };
    let r = v.solve(2.5).unwrap();
    assert!(r.omega.im > 0.0 && r.omega.re.abs() < 1e-12, "{r:?}");
    let sigma0 = Params::active(0.01).omega(2.5).unwrap().im;
    assert!(r.omega.im < sigma0, "viscosity slows growth");
}

#[test]
fn bulk_dispersion_threshold_and_asymptote() {
    let (qs, ms) = bulk_critical_point();
    assert!((qs - 4.0).abs() < 1e-15 && (ms - 1.0 / 16.0).abs() < 1e-17);
    let b = BulkDispersion {
        tension: Tension::Active,
        mu_gamma: ms,
        tol: 1e-15,
    };
    assert!(b.omega2(qs).unwrap().abs() < 1e-12);
    assert!(b.omega2(qs * 0.98).unwrap() > 0.0 && b.omega2(qs * 1.02).unwrap() > 0.0);
    let below = BulkDispersion {
        mu_gamma: 0.05,
        ..b
    };
    let (q1, q2) = below.unstable_band().unwrap().unwrap();
    for q in [q1, q2] {
        assert!(below.omega2(q).unwrap().abs() < 1e-11 * q * q);
    }
    assert!(below.omega2(0.5 * (q1 + q2)).unwrap() < 0.0);
    // the two-term asymptote leaves O(q̃²); with the paper's coefficient 1 the remainder grows as q̃³
    let b = BulkDispersion {
        tension: Tension::Active,
        mu_gamma: 0.1,
        tol: 1e-15,
    };
    let rem = |q: f64| (b.omega2(q).unwrap() - b.asymptote(q)) / (q * q);
    assert!(
        (rem(1e3) / rem(1e4) - 1.0).abs() < 0.01,
        "{} {}",
        rem(1e3),
        rem(1e4)
    );
    let xi = rayleigh_xi();
    let paper =
        |q: f64| (b.omega2(q).unwrap() - (xi * xi * 0.1 * q.powi(4) - q.powi(3))) / q.powi(3);
    assert!((paper(1e4) - (1.0 - bulk_gamma_coefficient())).abs() < 1e-3);
    // Rayleigh waves ∝ √μ₁ q² at large q (the q̃³ term shifts the ratio by c₁/(2ξ²μ̃q̃) ≈ 1e-4)
    let w = |q: f64| b.omega(q).unwrap().re;
    assert!((w(2e4) / w(1e4) - 4.0).abs() < 1e-3);
    assert!((w(1e6) / (xi * 0.1f64.sqrt() * 1e12) - 1.0).abs() < 1e-5);
}

#[test]
fn bulk_gamma_coefficient_matches_mpmath() {
    let text = include_str!("../../data/planar-reference.json");
    let v: serde_json::Value = serde_json::from_str(text).unwrap();
    let c: f64 = v["bulk_gamma_coefficient"]
        .as_str()
        .unwrap()
        .parse()
        .unwrap();
    assert!((bulk_gamma_coefficient() - c).abs() < 1e-15);
}

#[test]
fn bulk_passive_leaky_window() {
    // passive with μ̃γ < 1/4: leaky for q̃ between the roots of μ̃q̃² − q̃ + 1 = 0
    let b = BulkDispersion {
        tension: Tension::Passive,
        mu_gamma: 0.2,
        tol: 1e-14,
    };
    let qa = 2.0 / (1.0 + (1.0f64 - 0.8).sqrt());
    let qb = 1.0 / (0.2 * qa);
    assert!(b.omega2(qa * 0.999).is_ok() && b.omega2(qb * 1.001).is_ok());
    match b.omega2(0.5 * (qa + qb)) {
        Err(Error::NoDecayingRoot { cutoff, .. }) => assert!((cutoff - qa).abs() < 1e-14),
        other => panic!("{other:?}"),
    }
}

/// Five-point central difference (test-only; O(h⁴) truncation, O(ε/h) rounding).
fn d5(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
    (f(x - 2.0 * h) - 8.0 * f(x - h) + 8.0 * f(x + h) - f(x + 2.0 * h)) / (12.0 * h)
}

#[test]
fn compressible_and_bulk_group_velocity_match_five_point_derivative() {
    // h = 1e-3: truncation ~h⁴ ~ 1e-12, rounding ~1e-16/h ~ 1e-13
    const TOL: f64 = 1e-9;
    for &(k, q, m) in &[
        (0.1, 1.0, 3.0),
        (0.045, 2.2, 50.0),
        (0.01, 1.2, 10.0),
        (0.01, 2.5, 10.0),
    ] {
        let c = Compressible {
            tension: Tension::Active,
            kappa_gamma: k,
            m,
            tol: 1e-16,
        };
        let d = d5(|x| c.omega2(x).unwrap(), q, 1e-3);
        let w = c.omega(q).unwrap();
        let vg = c.group_velocity(q).unwrap();
        assert!(
            (vg * 2.0 * w - d).norm() < TOL * (1.0 + d.abs()),
            "κ={k} q={q} m={m}: {vg} vs {}",
            d
        );
    }
    for &(mu_g, q, tension) in &[
        (0.1, 1.0, Tension::Active),
        (0.05, 6.0, Tension::Active),
        (0.3, 2.0, Tension::Passive),
    ] {
        let b = BulkDispersion {
            tension,
            mu_gamma: mu_g,
            tol: 1e-16,
        };
        let d = d5(|x| b.omega2(x).unwrap(), q, 1e-3);
        let vg = b.group_velocity(q).unwrap();
        let w = b.omega(q).unwrap();
        assert!(
            (vg * 2.0 * w - d).norm() < TOL * (1.0 + d.abs()),
            "μ̃={mu_g} q={q}: {vg} vs {d}"
        );
    }
}

fn viscous_reference() -> serde_json::Value {
    let s = include_str!("../../data/viscous-reference.json");
    serde_json::from_str(s).unwrap()
}

fn jnum(v: &serde_json::Value, key: &str) -> f64 {
    v[key].as_str().unwrap().parse().unwrap()
}

#[test]
fn viscous_group_velocity_matches_mpmath_and_central_difference() {
    // mpmath: 36-digit roots of the printed relation, mp.diff; the Rust root is at tol 1e-15, and the
    // derivative is amplified by at most ~|J⁻¹| ~ 10 on these cases.
    const REF_TOL: f64 = 1e-12;
    // six-point-stencil central difference, h = 1e-3: truncation ~h⁶ |ω⁽⁷⁾| ≲ 1e-15, rounding ~1e-15/h
    const FD_TOL: f64 = 1e-10;
    let refs = viscous_reference();
    let cases = refs.as_object().unwrap();
    assert_eq!(cases.len(), 4);
    for (name, c) in cases {
        let tension = if c["tension"] == "active" {
            Tension::Active
        } else {
            Tension::Passive
        };
        let v = Viscous {
            tension,
            kappa_gamma: c["kappa"].as_f64().unwrap(),
            nu: c["nu"].as_f64().unwrap(),
            tol: 1e-15,
        };
        let q = c["q"].as_f64().unwrap();
        let vg = v.group_velocity(q).unwrap();
        let want = num_complex::Complex64::new(jnum(c, "vg_re"), jnum(c, "vg_im"));
        assert!(
            (vg - want).norm() < REF_TOL * (1.0 + want.norm()),
            "{name}: {vg} vs {want}"
        );
        let w = |x: f64| v.solve(x).unwrap().omega;
        let h = 1e-3;
        let fd = (w(q + 3.0 * h) - w(q - 3.0 * h) - 9.0 * (w(q + 2.0 * h) - w(q - 2.0 * h))
            + 45.0 * (w(q + h) - w(q - h)))
            / (60.0 * h);
        assert!(
            (vg - fd).norm() < FD_TOL * (1.0 + fd.norm()),
            "{name}: {vg} vs {fd}"
        );
    }
}

#[test]
fn viscous_group_velocity_inviscid_limit() {
    for &(k, q) in &[(0.1, 1.0), (0.045, 2.2), (0.01, 2.5), (0.01, 1.2)] {
        let el = Params::active(k).group_velocity(q).unwrap();
        let dev = |nu: f64| {
            let v = Viscous {
                tension: Tension::Active,
                kappa_gamma: k,
                nu,
                tol: 1e-15,
            };
            (v.group_velocity(q).unwrap() - el).norm()
        };
        // the viscous correction is first order in ν̃ (∝ ν̃ dω̃/dν̃), so the deviation shrinks 10×
        assert!(dev(1e-9) < 1e-7 * (1.0 + el.norm()), "κ={k} q={q}");
        let r = dev(1e-3) / dev(1e-4);
        assert!((r - 10.0).abs() < 0.1, "κ={k} q={q}: {r}");
    }
}

/// The compressible determinant of Eq. Compressible divided by its trivial factor W, evaluated from
/// the printed form D/(μq⁴) = (2−W)² − 4 a s_L − p W s_L (not from the library's reduced form).
fn compressible_d_over_w(w: f64, p: f64, m: f64) -> f64 {
    let a = (1.0 - w).sqrt();
    let sl = (1.0 - w / m).sqrt();
    ((2.0 - w).powi(2) - 4.0 * a * sl - p * w * sl) / w
}

#[test]
fn compressible_cutoff_below_above_and_shear_line_approach() {
    for &(tension, k, m) in &[
        (Tension::Active, 0.1, 3.0),
        (Tension::Active, 1.0, 1.5),
        (Tension::Passive, 0.0, 4.0),
        (Tension::Passive, 0.2, 20.0),
    ] {
        let c = Compressible {
            tension,
            kappa_gamma: k,
            m,
            tol: 1e-16,
        };
        let qc = c.cutoff().unwrap().unwrap();
        let s = tension.sign();
        let p = |q: f64| s * q + k * q.powi(3);
        // the defining condition p(q_c) = 1/√(1 − 1/m)
        assert!((p(qc) - 1.0 / (1.0 - 1.0 / m).sqrt()).abs() < 1e-14);
        // just below: the root exists and hugs the shear line, 1 − W ≈ (p'(q_c) δq / 4)²
        // (first correction relative O(δq), so 1e-4 at δq/q_c = 1e-4)
        let dp = s + 3.0 * k * qc * qc;
        for eps in [1e-3, 1e-4] {
            let q = qc * (1.0 - eps);
            let w = c.omega2(q).unwrap() / (q * q);
            assert!(w < 1.0);
            let want = (dp * qc * eps / 4.0).powi(2);
            assert!(
                ((1.0 - w) / want - 1.0).abs() < 20.0 * eps,
                "{tension:?} κ={k} m={m} ε={eps}: {} vs {want}",
                1.0 - w
            );
        }
        // just above: typed error carrying the cutoff, and no root of the printed determinant
        // anywhere on W < 1 (W = 0 is the trivial factor, excluded)
        for q in [qc * (1.0 + 1e-9), qc * 1.01, qc * 2.0] {
            match c.omega2(q) {
                Err(Error::NoDecayingRoot { q: eq, cutoff }) => {
                    assert_eq!(eq, q);
                    assert_eq!(cutoff, qc);
                }
                other => panic!("{tension:?} κ={k} m={m} q={q}: {other:?}"),
            }
            let pq = p(q);
            for i in 0..2000 {
                let w = 1.0 - 1e-9 - (i as f64 / 1999.0).powi(3) * 200.0;
                if w.abs() > 1e-6 {
                    assert!(
                        compressible_d_over_w(w, pq, m) < 0.0,
                        "root at W={w}, q={q}"
                    );
                }
            }
        }
    }
}

#[test]
fn compressible_cutoff_tends_to_incompressible_at_rate_one_over_2m() {
    for &(tension, k) in &[
        (Tension::Active, 0.1),
        (Tension::Passive, 0.0),
        (Tension::Passive, 0.5),
    ] {
        let inc = Params {
            tension,
            kappa_gamma: k,
            tol: 1e-15,
        }
        .cutoff()
        .unwrap()
        .unwrap();
        let dp = tension.sign() + 3.0 * k * inc * inc;
        for m in [1e3, 1e5, 1e7] {
            let qc = Compressible {
                tension,
                kappa_gamma: k,
                m,
                tol: 1e-15,
            }
            .cutoff()
            .unwrap()
            .unwrap();
            // p(q_c) − 1 = 1/(2m) + O(1/m²): q_c − q_c∞ = 1/(2m p'(q_c∞)) up to relative O(1/m)
            // (10/m: the O(1/m) correction; 1e-14·m: rounding of the two cutoffs, ~1e-16·q_c, over want ∝ 1/m)
            let want = 1.0 / (2.0 * m * dp);
            assert!(
                ((qc - inc) / want - 1.0).abs() < 10.0 / m + 1e-14 * m,
                "{tension:?} κ={k} m={m}: {} vs {want}",
                qc - inc
            );
        }
    }
    assert_eq!(
        Compressible {
            tension: Tension::Active,
            kappa_gamma: 0.0,
            m: 3.0,
            tol: 1e-14
        }
        .cutoff()
        .unwrap(),
        None
    );
}
