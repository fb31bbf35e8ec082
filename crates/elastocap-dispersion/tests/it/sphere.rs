//! The spherical droplet: roots against the 30-digit mpmath references of
//! `data/gen-sphere-reference.py` (which solves Eq. DispersionSphere as printed), closed-form
//! thresholds and boundaries, the classical limits (Lamb's passive sphere, Rayleigh's drop, the
//! half-space), the branch structure, and the hard corners.
//!
//! Size: the sphere dispersion tests against the committed high-precision references, one
//! reference set per test.

use elastocap_dispersion::Error;
use elastocap_dispersion::sphere::{
    self, Droplet, Form, SolveOptions, branch_edges, critical_tension, first_unstable_mode, mode,
    mode_boundary, mode_for_tension, planar_scaling, printed_relation, reduced_relation,
    tension_of_omega2, threshold_gamma, threshold_gamma_c0,
};
use num_complex::Complex64;
use serde_json::Value;

/// Roots against the 30-digit references: the solver's 1e-12 relative tolerance plus the
/// conditioning of ω̃² in the ratio R_l (a few ulps amplified by at most ~10 at l = 1000).
const REF_REL_TOL: f64 = 2e-11;

fn reference() -> Value {
    let text = include_str!("../../data/sphere-reference.json");
    serde_json::from_str(text).expect("reference JSON parses")
}

fn num(v: &Value) -> f64 {
    v.as_str()
        .map(|s| s.parse::<f64>().expect("number"))
        .or_else(|| v.as_f64())
        .expect("numeric value")
}

#[test]
fn roots_match_mpmath_reference_for_every_radial_order() {
    let r = reference();
    let roots = r["roots"].as_array().unwrap();
    assert!(roots.len() >= 20);
    for e in roots {
        let l = e["l"].as_u64().unwrap() as u32;
        let s = e["s"].as_u64().unwrap() as u32;
        let (g, k) = (num(&e["gamma_r"]), num(&e["kappa_r"]));
        let want = num(&e["omega2"]);
        let m = mode(l, s, &Droplet::new(g, k), &SolveOptions::default())
            .unwrap_or_else(|e| panic!("l={l} s={s} γ={g} κ={k}: {e}"));
        assert!(
            (m.omega2 - want).abs() <= REF_REL_TOL * want.abs(),
            "l={l} s={s} γ={g} κ={k}: {} vs {want}",
            m.omega2
        );
        // ω̃ = √x or i√(−x), never a leaky complex value.
        if want < 0.0 {
            assert!(m.omega.re == 0.0 && m.omega.im > 0.0);
        } else {
            assert!(m.omega.im == 0.0 && m.omega.re > 0.0);
        }
        assert!(m.branch.0 < m.omega2 && m.omega2 < m.branch.1);
    }
}

#[test]
fn roots_are_roots_of_the_printed_equation() {
    // Residual of Eq. DispersionSphere as printed, relative to the size of its two terms.
    for (l, g, s) in [
        (2, 0.0, 1),
        (2, 0.0, 3),
        (3, -0.5, 1),
        (4, -1.0, 1),
        (6, 3.0, 2),
    ] {
        let m = mode_for_tension(l, s, g, &SolveOptions::default()).unwrap();
        let w = m.omega;
        let f = printed_relation(l, w, g).unwrap();
        let lf = f64::from(l);
        let scale = (w * elastocap_special::spherical_jn(l, w)).norm()
            * (w * w).norm().max(lf.powi(3) * (1.0 + g.abs()))
            + 2.0
                * elastocap_special::spherical_jn(l + 1, w).norm()
                * (w * w).norm().max(lf.powi(3));
        // 1e-12 solver tolerance on ω̃², times the size of ω̃ dF/dω̃ relative to the terms (≲ 10)
        assert!(
            f.norm() <= 1e-11 * scale,
            "l={l} Γ={g} s={s}: {f} vs {scale}"
        );
        // and of the entire reduced form D(x)
        let d = reduced_relation(l, m.omega2, g).unwrap();
        let dscale = (2.0 * lf + 3.0) * (m.omega2.abs() + lf.powi(3) * (1.0 + g.abs()));
        assert!(d.abs() <= 1e-11 * dscale, "D = {d}");
    }
}

#[test]
fn lamb_incompressible_sphere_l2_fundamental() {
    // γ̃ = κ̃ = 0: the classical passive incompressible sphere (Lamb 1882). The reference is the
    // c_L/c_T → ∞ limit of the compressible Sato–Usami (1962) determinant, computed
    // independently in data/gen-sphere-reference.py.
    let r = reference();
    let lamb = num(&r["lamb_l2_incompressible"]["omega_R"]);
    let w = sphere::omega(2, 0.0, 0.0).unwrap();
    // Richardson extrapolation of the compressible roots leaves ~1e-15 of its own error.
    assert!((w.re - lamb).abs() < 1e-12, "{} vs {lamb}", w.re);
}

#[test]
fn thresholds_match_closed_form_and_numerics() {
    let r = reference();
    let table = r["closed_forms"]["gamma_c_table"].as_object().unwrap();
    for (l, v) in table {
        let l: u32 = l.parse().unwrap();
        let want = num(&v[1]);
        let got = critical_tension(l).unwrap();
        assert!(
            (got - want).abs() <= 2.0 * f64::EPSILON * want.abs(),
            "l={l}"
        );
        // Φ_l(0) is the same number through the Bessel ratio.
        let phi = tension_of_omega2(l, 0.0, Form::BesselRatio).unwrap();
        assert!((phi - want).abs() <= 4.0 * f64::EPSILON * want.abs());
    }
    // Numeric check independent of the closed form: the sign of ω̃² flips at Γ_c, and D(0; Γ_c)
    // vanishes relative to its terms.
    for l in [2u32, 3, 7, 40, 1000] {
        let gc = critical_tension(l).unwrap();
        for (sgn, eps) in [(-1.0, 1e-9), (1.0, 1e-9)] {
            let m =
                mode_for_tension(l, 1, gc * (1.0 - sgn * eps), &SolveOptions::default()).unwrap();
            // Γ above Γ_c (less negative) is stable
            assert_eq!(m.omega2 > 0.0, sgn > 0.0, "l={l} sgn={sgn}: {}", m.omega2);
        }
        if l <= 40 {
            let d = reduced_relation(l, 0.0, gc).unwrap();
            let lf = f64::from(l);
            assert!(
                d.abs() <= 1e-13 * (lf - 1.0) * lf.powi(3) * 4.0,
                "l={l}: D(0) = {d}"
            );
        }
        // with bending: γ̃_c = Γ_c − κ̃ l(l+1)
        let kap = 0.01;
        let t = threshold_gamma(l, kap).unwrap();
        let lf = f64::from(l);
        assert!((t - (gc - kap * lf * (lf + 1.0))).abs() < 1e-12 * t.abs());
    }
}

#[test]
fn threshold_from_the_printed_equation_at_small_frequency() {
    // Independent of the reduction: at ω = 1e-3 the printed equation (with j_l evaluated as
    // Bessel functions) vanishes for Γ = Γ_c + O(ω²); bisect in Γ.
    for l in [2u32, 3, 5] {
        let w = Complex64::new(1e-3, 0.0);
        let f = |g: f64| printed_relation(l, w, g).unwrap().re;
        let (mut a, mut b) = (-3.0, 0.0);
        assert!(f(a).signum() != f(b).signum());
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if f(m).signum() == f(a).signum() {
                a = m;
            } else {
                b = m;
            }
        }
        let gc = critical_tension(l).unwrap();
        // O(ω²) = 1e-6 shift of the root in Γ
        assert!((0.5 * (a + b) - gc).abs() < 1e-5, "l={l}: {a} vs {gc}");
    }
}

#[test]
fn mode_boundaries_closed_form_and_selection() {
    let r = reference();
    let table = r["closed_forms"]["boundary_table"].as_object().unwrap();
    for (l, v) in table {
        let l: u32 = l.parse().unwrap();
        let want = num(&v[1]);
        let b = mode_boundary(l).unwrap();
        assert!((b - want).abs() <= 4.0 * f64::EPSILON * want, "l={l}");
        // at b_l the two thresholds are equal
        let (t1, t2) = (
            threshold_gamma(l, b).unwrap(),
            threshold_gamma(l + 1, b).unwrap(),
        );
        assert!(
            (t1 - t2).abs() <= 8.0 * f64::EPSILON * t1.abs(),
            "l={l}: {t1} {t2}"
        );
    }
    // Near-degenerate: one part in 1e12 either side of each boundary selects the right mode,
    // and the selection agrees with a brute-force maximum of the thresholds.
    for l in [2u32, 3, 10, 100, 1000] {
        let b = mode_boundary(l).unwrap();
        let above = first_unstable_mode(b * (1.0 + 1e-12)).unwrap();
        let below = first_unstable_mode(b * (1.0 - 1e-12)).unwrap();
        assert_eq!(above.0, l, "just above b_{l}");
        assert_eq!(below.0, l + 1, "just below b_{l}");
        assert!(
            threshold_gamma(l, b * (1.0 + 1e-12)).unwrap()
                > threshold_gamma(l + 1, b * (1.0 + 1e-12)).unwrap()
        );
        assert!(
            threshold_gamma(l + 1, b * (1.0 - 1e-12)).unwrap()
                > threshold_gamma(l, b * (1.0 - 1e-12)).unwrap()
        );
        assert_eq!(
            first_unstable_mode(b).unwrap().0,
            l,
            "ties go to the smaller l"
        );
    }
}

#[test]
fn first_unstable_mode_is_the_brute_force_maximum_over_kappa_1e_8_to_1e4() {
    let n = 60;
    for i in 0..=n {
        let kap = 10f64.powf(-8.0 + 12.0 * f64::from(i) / f64::from(n));
        let (l, g) = first_unstable_mode(kap).unwrap();
        let lmax = (3.0 * kap.powf(-1.0 / 3.0)) as u32 + 10;
        let (mut best_l, mut best) = (2, f64::NEG_INFINITY);
        for k in 2..=lmax {
            let t = threshold_gamma(k, kap).unwrap();
            if t > best {
                best = t;
                best_l = k;
            }
        }
        assert_eq!(l, best_l, "κ̃={kap}");
        assert_eq!(g, best);
        assert!(g < 0.0);
        // the mode is marginal there: ω̃² ≈ 0 at its threshold, positive just above
        let m = mode(
            l,
            1,
            &Droplet::new(g * (1.0 - 1e-6), kap),
            &SolveOptions::default(),
        )
        .unwrap();
        assert!(m.omega2 > 0.0 && m.omega2.is_finite());
        let m = mode(
            l,
            1,
            &Droplet::new(g * (1.0 + 1e-6), kap),
            &SolveOptions::default(),
        )
        .unwrap();
        assert!(m.omega2 < 0.0 && m.omega2.is_finite());
    }
    // κ̃ → 0: |γ̃_c| → 3 κ̃^{1/3} (the half-space threshold κ̃_γ* = 1/27)
    let kap = 1e-8;
    let (_, g) = first_unstable_mode(kap).unwrap();
    let ratio = -g / (3.0 * kap.cbrt());
    assert!((ratio - 1.0).abs() < 0.02, "{ratio}");
}

#[test]
fn omega_over_kappa_1e_8_to_1e4_is_finite_and_consistent() {
    for &kap in &[1e-8, 1e-6, 1e-4, 1e-2, 1.0, 1e2, 1e4] {
        for l in [2u32, 5, 30] {
            let t = threshold_gamma(l, kap).unwrap();
            for f in [0.5, 0.999, 1.001, 2.0] {
                let g = t * f;
                let w = sphere::omega(l, g, kap).unwrap();
                assert!(w.re.is_finite() && w.im.is_finite());
                assert_eq!(w.im > 0.0, f > 1.0, "l={l} κ̃={kap} f={f}: {w}");
                // Φ_l is increasing: the root is bracketed by Φ_l(x(1 ∓ 1e-10)) around Γ (a
                // residual test of Φ itself would be ill-posed near the branch edge, where Φ_l is steep).
                let x = if w.im > 0.0 {
                    -w.im * w.im
                } else {
                    w.re * w.re
                };
                let gam = g + kap * f64::from(l * (l + 1));
                let phi = |x: f64| tension_of_omega2(l, x, Form::BesselRatio).unwrap();
                let (lo, hi) = (phi(x - 1e-10 * x.abs()), phi(x + 1e-10 * x.abs()));
                assert!(
                    lo <= gam && gam <= hi,
                    "l={l} κ̃={kap} f={f}: Φ∈[{lo}, {hi}] Γ={gam}"
                );
            }
        }
    }
}

#[test]
fn omega_near_zero_keeps_relative_accuracy() {
    // ω̃² = δ/K(0) (1 + O(δ)) with δ = Γ − Γ_c: the leading coefficient from the closed form
    // K(0) = 1/L + 4(l²−1)/(l(l+2)(2l+1)²(2l+5)).
    for l in [2u32, 10, 1000] {
        let lf = f64::from(l);
        let k0 = 1.0 / (lf * (lf - 1.0) * (lf + 2.0))
            + 4.0 * (lf * lf - 1.0)
                / (lf * (lf + 2.0) * (2.0 * lf + 1.0).powi(2) * (2.0 * lf + 5.0));
        let gc = critical_tension(l).unwrap();
        for delta in [1e-14, -1e-14, 1e-10, -1e-10] {
            let m = mode_for_tension(l, 1, gc + delta, &SolveOptions::default()).unwrap();
            let lead = (gc + delta - gc) / k0;
            // relative deviation O(x) from the leading term, far above the tolerance only for |x| ≳ 1e-4
            assert!(
                (m.omega2 / lead - 1.0).abs() < 1e-6,
                "l={l} δ={delta}: {} vs {lead}",
                m.omega2
            );
            assert!(m.residual < 1e-13);
        }
        let m = mode_for_tension(l, 1, gc, &SolveOptions::default()).unwrap();
        assert_eq!(m.omega2, 0.0);
    }
}

#[test]
fn large_l_1000() {
    let l = 1000;
    let p = branch_edges(l, 2).unwrap();
    // the explicit inverse is increasing on branch 1 (stable and unstable sides)
    let mut prev = f64::NEG_INFINITY;
    for i in 0..40 {
        let x = -4e6 + (4e6 + p[0]) * f64::from(i) / 40.0;
        let phi = tension_of_omega2(l, x, Form::BesselRatio).unwrap();
        assert!(phi > prev, "x = {x}");
        prev = phi;
    }
    // P_1, P_2 are zeros of ω j_l − 2 j_{l+1}, P_1 before the first zero of j_1000 (≈ 1019.2, beyond
    // ν = 1000.5), P_2 after it
    use elastocap_special::spherical_jn_real as j;
    for (k, &x) in p.iter().enumerate() {
        let w = x.sqrt();
        let h = w * j(l, w) - 2.0 * j(l + 1, w);
        assert!(h.abs() < 1e-9 * (w * j(l, w)).abs(), "P_{}: {h}", k + 1);
        assert_eq!(j(l, w) > 0.0, k == 0);
    }
    assert!(p[0] > 1000.5_f64.powi(2), "{p:?}");
    // s = 2 at l = 1000 is found and lies in its branch
    let m = mode_for_tension(l, 2, -0.001, &SolveOptions::default()).unwrap();
    assert!(m.omega2 > p[0] && m.omega2 < p[1]);
}

/// Eq. DispersionDimensionless (sgn γ = −1) for the planar surface wave, solved here by bisection
/// on the decay ratio a = α/q ∈ (0, ∞): ω̃² = q²(1 − a²), the cubic a³ + a² + (3+p)a + p − 1 = 0
/// with p = −q + κq³ (valid while p < 1).
fn planar_omega2(q: f64, kap: f64) -> f64 {
    let p = -q + kap * q.powi(3);
    let f = |a: f64| ((a + 1.0) * a + 3.0 + p) * a + p - 1.0;
    let (mut lo, mut hi) = (0.0, 1.0);
    while f(hi) < 0.0 {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let m = 0.5 * (lo + hi);
        if f(m) < 0.0 {
            lo = m;
        } else {
            hi = m;
        }
    }
    let a = 0.5 * (lo + hi);
    q * q * (1.0 - a * a)
}

#[test]
fn large_l_limit_is_the_planar_half_space_at_rate_one_over_l() {
    // At fixed (q̃_γ, κ̃_γ) the sphere's s = 1 mode tends to the half-space surface wave; the
    // error falls like 1/l (curvature corrections), shown by the error ratio on doubling l.
    for &(q, kap) in &[(1.0, 0.1), (3.0, 1.0 / 27.0 * 1.5), (3.0, 0.02), (0.5, 0.0)] {
        let want = planar_omega2(q, kap);
        // the planar module agrees with this independent bisection
        let p = elastocap_dispersion::planar::omega(q, kap).unwrap();
        let p2 = (p * p).re;
        assert!(
            (p2 - want).abs() < 1e-12 * (1.0 + want.abs()),
            "planar::omega {p2} vs {want}"
        );
        let mut errs = Vec::new();
        for l in [125u32, 250, 500, 1000] {
            let (g, k) = planar_scaling(l, q, kap).unwrap();
            let m = mode(l, 1, &Droplet::new(g, k), &SolveOptions::default()).unwrap();
            let w2_gamma = m.omega2 * (q / f64::from(l)).powi(2);
            errs.push((w2_gamma - want).abs());
        }
        assert!(
            errs[3] < 0.02 * (1.0 + want.abs()),
            "q={q} κ={kap}: {errs:?}"
        );
        for i in 0..3 {
            let rate = errs[i] / errs[i + 1];
            assert!(
                (rate - 2.0).abs() < 0.15,
                "q={q} κ={kap}: ratio {rate}, errors {errs:?}"
            );
        }
    }
}

#[test]
fn rayleigh_drop_as_shear_modulus_vanishes() {
    // Rescaled: Ω² = ω²ρR³/γ = ω̃²/Γ against μ̃ = μR/γ = 1/Γ. As μ̃ → 0, Ω² → L = l(l−1)(l+2)
    // (Rayleigh), with the leading correction Ω² − L ≈ 2(l−1)(2l+1) μ̃ (from the reduced relation).
    // Active drop (γ < 0): the unstable s = 1 mode, Γ → −∞.
    for l in [2u32, 3, 8] {
        let lf = f64::from(l);
        let big_l = lf * (lf - 1.0) * (lf + 2.0);
        let a = 2.0 * (lf - 1.0) * (2.0 * lf + 1.0);
        let mut prev = f64::INFINITY;
        for &g in &[-1e2, -1e4, -1e6, -1e8] {
            let m = mode_for_tension(l, 1, g, &SolveOptions::default()).unwrap();
            let omega2_cap = m.omega2 / g;
            let mu = 1.0 / g;
            assert!((omega2_cap / big_l - 1.0).abs() < 3.0 * a * mu.abs() / big_l);
            // next order: (Ω² − L)/μ̃ − a = O(|Γ|^{-1/2})
            let c = ((omega2_cap - big_l) / mu - a).abs();
            assert!(c < prev, "l={l} Γ={g}: {c}");
            assert!(
                c < 20.0 * big_l / (g.abs() * big_l).sqrt() + 1e-6 * a,
                "l={l} Γ={g}: {c}"
            );
            prev = c;
        }
    }
    // Passive drop (γ > 0): the capillary mode is the branch whose interval holds ΓL; its root
    // tends to Rayleigh's frequency at the same rate.
    for l in [2u32, 4] {
        let lf = f64::from(l);
        let big_l = lf * (lf - 1.0) * (lf + 2.0);
        for &g in &[1e2, 1e3, 1e4] {
            let p = branch_edges(l, 400).unwrap();
            let target = g * big_l;
            let s = p.iter().position(|&e| e > target).unwrap() as u32 + 1;
            // the nearest root among the branch and its neighbours
            let best = (s.saturating_sub(1).max(1)..=s + 1)
                .map(|s| {
                    mode_for_tension(l, s, g, &SolveOptions::default())
                        .unwrap()
                        .omega2
                })
                .min_by(|a, b| (a - target).abs().total_cmp(&(b - target).abs()))
                .unwrap();
            let rel = (best / g / big_l - 1.0).abs();
            assert!(rel < 30.0 / g, "l={l} Γ={g}: {rel}");
        }
    }
}

#[test]
fn branch_structure_roots_interlace_with_edges() {
    for l in [2u32, 7, 60] {
        let p = branch_edges(l, 5).unwrap();
        assert!(p.windows(2).all(|w| w[0] < w[1]) && p[0] > 0.0);
        for &g in &[-3.0, -0.2, 0.0, 1.5, 40.0] {
            let mut prev = f64::NEG_INFINITY;
            for s in 1..=5u32 {
                let m = mode_for_tension(l, s, g, &SolveOptions::default()).unwrap();
                assert!(m.omega2 > prev, "l={l} Γ={g} s={s}");
                if s >= 2 {
                    assert!(m.omega2 > p[s as usize - 2] && m.omega2 < p[s as usize - 1]);
                    assert!(m.omega2 > 0.0, "only s = 1 can be unstable");
                } else {
                    assert!(m.omega2 < p[0]);
                }
                // Φ_l(root) = Γ
                let phi = tension_of_omega2(l, m.omega2, Form::BesselRatio).unwrap();
                assert!(
                    (phi - g).abs() < 1e-8 * (1.0 + g.abs()),
                    "l={l} Γ={g} s={s}: Φ={phi}"
                );
                prev = m.omega2;
            }
        }
    }
}

#[test]
fn hyp0f1_and_bessel_forms_give_the_same_roots() {
    for (l, g, s) in [(2, -1.2, 1), (3, 0.4, 1), (5, -0.1, 2), (12, -0.5, 1)] {
        let a = mode_for_tension(l, s, g, &SolveOptions::default()).unwrap();
        let opts = SolveOptions {
            form: Form::Hyp0f1,
            ..SolveOptions::default()
        };
        let b = mode_for_tension(l, s, g, &opts).unwrap();
        assert!(
            (a.omega2 - b.omega2).abs() < 1e-11 * a.omega2.abs(),
            "{a:?} {b:?}"
        );
    }
}

#[test]
fn tolerance_knob_controls_the_error() {
    let exact = mode_for_tension(4, 1, -0.3, &SolveOptions::default()).unwrap();
    for tol in [1e-3, 1e-6, 1e-9] {
        let opts = SolveOptions {
            tol,
            ..SolveOptions::default()
        };
        let m = mode_for_tension(4, 1, -0.3, &opts).unwrap();
        assert!((m.omega2 - exact.omega2).abs() <= tol * exact.omega2.abs());
        assert!(m.iterations <= exact.iterations);
    }
}

#[test]
fn spontaneous_curvature_shifts_the_tension_uniformly() {
    // Eq. SphericalGammaShift2: Γ = γ̃ + 2κ̃ c̃₀(2 + c̃₀) + κ̃ l(l+1); c̃₀ = −2 and 0 coincide.
    let d0 = Droplet::new(-0.3, 0.02);
    let d2 = Droplet { c0_r: -2.0, ..d0 };
    for l in [2u32, 3, 9] {
        assert_eq!(
            d0.effective_tension(l).unwrap(),
            d2.effective_tension(l).unwrap()
        );
        let d1 = Droplet { c0_r: -1.0, ..d0 };
        let shift = d1.effective_tension(l).unwrap() - d0.effective_tension(l).unwrap();
        assert!((shift + 2.0 * 0.02).abs() < 1e-15);
        let t = threshold_gamma_c0(l, 0.02, -1.0).unwrap();
        assert!((t - (threshold_gamma(l, 0.02).unwrap() + 0.04)).abs() < 1e-15);
    }
}

#[test]
fn bad_input_is_a_typed_error_naming_the_parameter() {
    let name = |e: Error| match e {
        Error::InvalidParameter { name, .. } => name,
        other => panic!("unexpected {other:?}"),
    };
    assert_eq!(name(sphere::omega(1, 0.0, 0.0).unwrap_err()), "l");
    assert_eq!(name(sphere::omega(0, 0.0, 0.0).unwrap_err()), "l");
    assert_eq!(name(sphere::omega(2, 0.0, -1.0).unwrap_err()), "kappa_r");
    assert_eq!(
        name(sphere::omega(2, 0.0, f64::NAN).unwrap_err()),
        "kappa_r"
    );
    assert_eq!(
        name(sphere::omega(2, f64::NAN, 0.0).unwrap_err()),
        "gamma_r"
    );
    assert_eq!(name(threshold_gamma(1, 0.0).unwrap_err()), "l");
    assert_eq!(name(threshold_gamma(2, -1e-3).unwrap_err()), "kappa_r");
    assert_eq!(name(first_unstable_mode(0.0).unwrap_err()), "kappa_r");
    assert_eq!(name(first_unstable_mode(f64::NAN).unwrap_err()), "kappa_r");
    assert_eq!(
        name(first_unstable_mode(f64::INFINITY).unwrap_err()),
        "kappa_r"
    );
    assert_eq!(
        name(mode(2, 0, &Droplet::new(0.0, 0.0), &SolveOptions::default()).unwrap_err()),
        "s"
    );
    let bad = SolveOptions {
        tol: 0.0,
        ..SolveOptions::default()
    };
    assert_eq!(
        name(mode(2, 1, &Droplet::new(0.0, 0.0), &bad).unwrap_err()),
        "tol"
    );
    let d = Droplet {
        c0_r: f64::INFINITY,
        ..Droplet::new(0.0, 0.0)
    };
    assert_eq!(name(d.effective_tension(2).unwrap_err()), "c0_r");
    assert_eq!(name(planar_scaling(10, -1.0, 0.1).unwrap_err()), "q_gamma");
    assert_eq!(name(mode_boundary(1).unwrap_err()), "l");
}

// ---------------------------------------------------------------------------------------------
// Beyond the paper: the compressible droplet
// ---------------------------------------------------------------------------------------------

use elastocap_dispersion::sphere::{
    compressible_critical_tension, compressible_mode, compressible_relation,
};

#[test]
fn compressible_free_sphere_matches_sato_usami() {
    // Γ = 0 at c_L²/c_T² = m: the lowest root of the Sato–Usami (1962) determinant (mpmath).
    let r = reference();
    let set = r["compressible_free_sphere"].as_array().unwrap();
    assert!(set.len() >= 4);
    for e in set {
        let l = e["l"].as_u64().unwrap() as u32;
        let m = num(&e["m"]);
        let want = num(&e["omega_R"]);
        let md = compressible_mode(l, 0.0, m - 4.0 / 3.0, &SolveOptions::default()).unwrap();
        assert!(
            (md.omega.re - want).abs() < 1e-11 * want,
            "l={l} m={m}: {} vs {want}",
            md.omega.re
        );
    }
}

#[test]
fn compressible_tends_to_incompressible_as_bulk_modulus_grows() {
    // Eq. DispersionSphere is the B → ∞ limit; the difference falls like μ/B (one decade per decade).
    for &(l, g) in &[(2u32, 0.0), (3, -0.4), (2, -1.2), (5, 1.0), (8, -0.5)] {
        let inc = mode_for_tension(l, 1, g, &SolveOptions::default())
            .unwrap()
            .omega2;
        let errs: Vec<f64> = [1e2, 1e3, 1e4, 1e5]
            .iter()
            .map(|&b| {
                let c = compressible_mode(l, g, b, &SolveOptions::default()).unwrap();
                (c.omega2 - inc).abs() / inc.abs()
            })
            .collect();
        assert!(errs[3] < 1e-3, "l={l} Γ={g}: {errs:?}");
        for w in errs.windows(2) {
            let rate = w[0] / w[1];
            assert!((rate - 10.0).abs() < 1.5, "l={l} Γ={g}: {errs:?}");
        }
    }
    // and the relations themselves: C(x) → D(x)/(2l+3)
    for &(l, g, x) in &[(2u32, 0.3, 5.0), (4, -0.7, -3.0), (6, 2.0, 40.0)] {
        let d = reduced_relation(l, x, g).unwrap() / f64::from(2 * l + 3);
        let c = compressible_relation(l, x, g, 1e10).unwrap();
        assert!((c - d).abs() < 1e-8 * d.abs(), "l={l}: {c} vs {d}");
    }
}

#[test]
fn compressible_threshold_closed_form_and_trivial_factor_removed() {
    for &b in &[0.0, 0.5, 2.0, 30.0] {
        for l in [2u32, 3, 7, 40] {
            let gc = compressible_critical_tension(l, b).unwrap();
            // the relation vanishes at ω = 0 exactly at Γ_c, relative to its Γ-slope
            let d0 = compressible_relation(l, 0.0, gc, b).unwrap();
            let slope = compressible_relation(l, 0.0, gc + 1.0, b).unwrap() - d0;
            assert!(
                d0.abs() < 1e-13 * slope.abs(),
                "l={l} B={b}: {d0} vs {slope}"
            );
            // no cancellation near x = 0: continuous to full precision
            let dp = compressible_relation(l, 1e-12, gc + 0.1, b).unwrap();
            let dm = compressible_relation(l, -1e-12, gc + 0.1, b).unwrap();
            let dz = compressible_relation(l, 0.0, gc + 0.1, b).unwrap();
            assert!((dp - dz).abs() < 1e-10 * dz.abs() && (dm - dz).abs() < 1e-10 * dz.abs());
            // stability flips there
            for (f, stable) in [(1.0 - 1e-7, true), (1.0 + 1e-7, false)] {
                let m = compressible_mode(l, gc * f, b, &SolveOptions::default()).unwrap();
                assert_eq!(m.omega2 > 0.0, stable, "l={l} B={b} f={f}: {}", m.omega2);
            }
        }
        // more compressible → (for l = 2) the threshold needs less activity than incompressible
        let gi = critical_tension(2).unwrap();
        assert!(compressible_critical_tension(2, b).unwrap() > gi);
    }
}

#[test]
fn compressible_bad_input() {
    let name = |e: Error| match e {
        Error::InvalidParameter { name, .. } => name,
        other => panic!("unexpected {other:?}"),
    };
    let o = SolveOptions::default();
    assert_eq!(
        name(compressible_mode(2, 0.0, -1.0, &o).unwrap_err()),
        "bulk_r"
    );
    assert_eq!(
        name(compressible_mode(2, 0.0, f64::NAN, &o).unwrap_err()),
        "bulk_r"
    );
    assert_eq!(name(compressible_mode(1, 0.0, 1.0, &o).unwrap_err()), "l");
    assert_eq!(name(compressible_mode(201, 0.0, 1.0, &o).unwrap_err()), "l");
    assert_eq!(
        name(compressible_relation(2, f64::NAN, 0.0, 1.0).unwrap_err()),
        "omega2"
    );
}

mod robustness {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]
        /// Any valid input gives a finite root that solves the relation: Φ_l brackets Γ within
        /// 1e-9 relative in ω̃², and the sign of ω̃² is that of γ̃_R − γ̃_c.
        #[test]
        fn omega_is_finite_and_solves_the_relation(
            l in 2u32..400,
            g in -50.0f64..50.0,
            lk in -8.0f64..4.0,
        ) {
            let kap = 10f64.powf(lk);
            let m = mode(l, 1, &Droplet::new(g, kap), &SolveOptions::default()).unwrap();
            // 1e-12 tolerance in ω̃² times the slope x dh̃/dx relative to the terms of h̃, which
            // near the branch edge grows like x R_l'/(2l+3) ≲ x
            prop_assert!(m.residual < 1e-11 * (1.0 + m.omega2.abs()), "residual {}", m.residual);
            let w = m.omega;
            prop_assert_eq!(w, sphere::omega(l, g, kap).unwrap());
            prop_assert!(w.re.is_finite() && w.im.is_finite());
            prop_assert!(w.re == 0.0 || w.im == 0.0);
            let x = if w.im > 0.0 { -w.im * w.im } else { w.re * w.re };
            let t = threshold_gamma(l, kap).unwrap();
            prop_assert_eq!(x < 0.0, g < t);
            let gam = g + kap * f64::from(l) * f64::from(l + 1);
            let phi = |x: f64| tension_of_omega2(l, x, Form::BesselRatio).unwrap();
            // (not past the branch edge P_1, where Φ_l jumps; near it Γ is huge and Φ_l steep,
            // and a root within the tolerance of P_1 is P_1 itself)
            let d = 1e-9 * x.abs().max(1e-300);
            prop_assert!(phi(x - d) <= gam, "l={} Γ={} x={}", l, gam, x);
            if x < m.branch.1 * (1.0 - 1e-12) {
                let hi = (x + d).min(0.5 * (x + m.branch.1));
                prop_assert!(gam <= phi(hi), "l={} Γ={} x={}", l, gam, x);
            }
        }
    }

    #[test]
    fn extreme_tensions_are_errors_or_roots_never_nan() {
        for &g in &[-1e300, -1e200, 1e200, 1e300] {
            for l in [2u32, 1000] {
                match mode_for_tension(l, 1, g, &SolveOptions::default()) {
                    Ok(m) => assert!(m.omega2.is_finite(), "l={l} Γ={g}"),
                    Err(Error::InvalidParameter { name, .. }) => assert_eq!(name, "gamma_eff"),
                    Err(e) => panic!("l={l} Γ={g}: {e}"),
                }
            }
        }
    }
}

#[test]
fn loose_tolerance_edge_still_brackets_roots_hugging_p1() {
    // At large Γ the s = 1 root approaches the branch edge P_1 from below; with the edge located
    // only to the requested tolerance the bracket must still hold it and the root keep that
    // tolerance (Brent's bound: |x − x*| ≤ tol·|x| + 4ε|x|, plus the 1e-12 reference solve).
    for l in [2u32, 30, 1000] {
        let p1 = branch_edges(l, 1).unwrap()[0];
        let gc = critical_tension(l).unwrap();
        for g in [gc + 10.0, 1e3, 1e8] {
            let exact = mode_for_tension(l, 1, g, &SolveOptions::default()).unwrap();
            assert!(exact.omega2 > 0.0 && exact.omega2 < p1);
            for tol in [1e-2, 1e-4, 1e-8] {
                let opts = SolveOptions {
                    tol,
                    ..SolveOptions::default()
                };
                let m = mode_for_tension(l, 1, g, &opts).unwrap();
                assert!(
                    (m.omega2 - exact.omega2).abs() <= (tol + 1e-12) * exact.omega2,
                    "l={l} Γ={g} tol={tol}: {} vs {}",
                    m.omega2,
                    exact.omega2
                );
                if m.branch.1.is_finite() {
                    // ω to tol, x = ω²: twice that, relative
                    assert!(
                        (m.branch.1 - p1).abs() <= 2.0 * (tol + 1e-15) * p1 * 1.01,
                        "l={l} Γ={g} tol={tol}: P1 {} vs {p1}",
                        m.branch.1
                    );
                }
            }
        }
    }
}
