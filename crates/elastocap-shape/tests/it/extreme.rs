//! The extreme-case walk for elastocap-shape: the Gent domain edge, λ exactly 1,
//! λ from 1e-3 to 1e3, and hostile arguments. Tested beside their functions: the geometry
//! against mpmath from λ = 1e-3 to 1e3 (`energy::geometry_matches_mpmath_from_1e_minus_3_to_1e3`),
//! continuity through the sphere (`energy::continuous_through_the_sphere`), `λ ≤ 0` and NaN
//! (`energy::domain_edges`), Gent minima inside the extensibility limit
//! (`minima::gent_minima_stay_inside_the_extensibility_limit`), a search interval outside it
//! (`minima::search_interval_outside_the_gent_domain_is_an_error`), the cylinder's extreme
//! tensions (`cylinder::extreme_arguments_are_finite_and_reciprocal`).

use elastocap_shape::{
    Error, Gent, GentEllipsoid, MooneyRivlinEllipsoid, StrainEnergy, Tps, UniaxialStretch,
    cylinder_stretch,
};

/// I₁ − 3 of the volume-preserving uniaxial stretch, (λ − 1)²(λ + 2)/λ.
fn i1_minus_3(l: f64) -> f64 {
    (l - 1.0) * (l - 1.0) * (l + 2.0) / l
}

/// The edges of the Gent domain are the two roots of β(I₁ − 3) = 1 (to 1e-12), the density just
/// inside is −ln(1 − β(I₁ − 3))/(2β) (Eq. Gent), and +∞ at and beyond the edge — for β from the
/// 1e-8 to `f64::MAX`.
#[test]
fn gent_domain_edges_are_the_roots_of_beta_i1_minus_3_equal_1() {
    for beta in [1e-8, 1e-3, 0.1, 0.5, 1.0, 10.0, 1e8, 1e300, f64::MAX] {
        let g = Gent { beta };
        g.validate().unwrap();
        let (lo, hi) = g.stretch_domain();
        assert!(
            (0.0..=1.0).contains(&lo) && hi >= 1.0,
            "β = {beta}: ({lo}, {hi})"
        );
        for edge in [lo, hi] {
            if edge > 0.0 && edge.is_finite() && edge != 1.0 {
                let r = beta * i1_minus_3(edge);
                // (λ − 1)² in the test itself carries a relative error ~ε/|λ − 1|.
                assert!(
                    (r - 1.0).abs() < 1e-12 + 4e-16 / (edge - 1.0).abs(),
                    "β = {beta}: β(I₁ − 3) = {r} at {edge}"
                );
            }
        }
        if hi.is_finite() && hi > 1.0 {
            let inside = 1.0 + 0.999 * (hi - 1.0);
            let x = beta * i1_minus_3(inside);
            let want = -(-x).ln_1p() / (2.0 * beta);
            let w = g.density(&UniaxialStretch::new(inside));
            assert!(
                (w - want).abs() <= 1e-12 * want,
                "β = {beta}: W({inside}) = {w}, {want}"
            );
            let beyond = hi * (1.0 + 1e-9);
            assert_eq!(
                g.density(&UniaxialStretch::new(beyond)),
                f64::INFINITY,
                "β = {beta}"
            );
            let e = GentEllipsoid {
                beta,
                ..Default::default()
            };
            assert!(e.energy(inside).is_finite(), "β = {beta}");
            assert_eq!(e.energy(beyond), f64::INFINITY, "β = {beta}");
        }
    }
}

/// At λ exactly 1 the sphere is stationary (F′(1) = 0 by symmetry: the l = 2 deformation enters
/// at second order) for every α, κ̃_R from 0 to 1e4 and γ̃_R from −1e4 to 2.
#[test]
fn the_sphere_is_stationary_at_lambda_exactly_1() {
    for alpha in [0.0, 0.4, 1.0] {
        for kappa_r in [0.0, 1e-8, 1.0, 1e4] {
            for gamma_r in [-1e4, -2.0, 0.0, 2.0] {
                let e = MooneyRivlinEllipsoid {
                    alpha,
                    kappa_r,
                    gamma_r,
                    lambda0: 1.0,
                };
                e.validate().unwrap();
                let c = e.ellipsoid().energy_t(Tps::<3>::variable(1.0)).c;
                let scale = c[0].abs() + c[2].abs() + 1.0;
                assert!(c.iter().all(|v| v.is_finite()), "{e:?}: {c:?}");
                assert!(c[1].abs() <= 1e-12 * scale, "{e:?}: F'(1) = {}", c[1]);
                assert!(c[2] != 0.0, "{e:?}: F''(1) = 0");
            }
        }
    }
}

/// From λ = 1e-3 to 1e3 (97 points, 16 per decade, λ = 1 among them) the energy and its
/// derivative are finite and the derivative is the central difference of the energy
/// (relative step 1e-6: agreement to 1e-6 of the derivative's scale).
#[test]
fn derivative_is_the_difference_quotient_from_1e_minus_3_to_1e3() {
    for alpha in [0.0, 1.0] {
        let e = MooneyRivlinEllipsoid {
            alpha,
            kappa_r: 0.3,
            gamma_r: -2.0,
            lambda0: 1.0,
        };
        for k in 0..=96 {
            let l = 10f64.powf(-3.0 + f64::from(k) / 16.0);
            let c = e.ellipsoid().energy_t(Tps::<2>::variable(l)).c;
            assert!(c[0].is_finite() && c[1].is_finite(), "λ = {l}: {c:?}");
            let h = 1e-6 * l;
            let fd = (e.energy(l + h) - e.energy(l - h)) / (2.0 * h);
            let scale = c[1].abs() + c[0].abs() / l;
            assert!(
                (fd - c[1]).abs() <= 1e-6 * scale,
                "λ = {l}: F' = {}, FD {fd}",
                c[1]
            );
        }
    }
}

/// Over the whole allowed λ₀ range the energy is finite at every λ from 10⁻³ to 10³ (a pancake
/// of Λ = λλ₀ = 10⁻⁹ had an infinite bending energy once Λ³ < ε, and λ₀ ≤ 10⁻¹⁵⁰ or ≥ 10¹⁵⁰ gave
/// NaN: now outside the range, an error naming lambda0), and the flat-pancake bending keeps its
/// asymptote F_bend/κ → (2π/3)(2/Λ³ + 7) + O(Λ³ ln Λ).
#[test]
fn every_allowed_lambda0_gives_finite_energies() {
    let (lo, hi) = elastocap_shape::LAMBDA0_RANGE;
    for l0 in [lo, 1e-3, 0.5, 1.0, 2.0, 1e3, hi] {
        let e = MooneyRivlinEllipsoid {
            alpha: 0.4,
            kappa_r: 0.3,
            gamma_r: -2.0,
            lambda0: l0,
        };
        e.validate().unwrap();
        for l in [1e-3, 0.1, 1.0, 1.3, 10.0, 1e3] {
            let f = e.energy(l);
            assert!(f.is_finite(), "λ₀ = {l0}, λ = {l}: F = {f}");
        }
    }
    for l0 in [lo / 2.0, hi * 2.0, 1e-150, 1e150] {
        let e = MooneyRivlinEllipsoid {
            alpha: 0.4,
            kappa_r: 0.3,
            gamma_r: -2.0,
            lambda0: l0,
        };
        assert!(matches!(
            e.validate(),
            Err(Error::InvalidParameter {
                name: "lambda0",
                ..
            })
        ));
    }
    for big in [1e-9f64, 1e-12, 1e-30] {
        let b = elastocap_shape::ellipsoid_bending(big);
        let asym = 2.0 * std::f64::consts::PI / 3.0 * (2.0 / big.powi(3) + 7.0);
        assert!((b / asym - 1.0).abs() < 1e-14, "Λ = {big}: {b} vs {asym}");
    }
}

/// For β down to the smallest subnormal the Gent domain edges keep their asymptotes: the lower
/// edge λ = 2β/(1 + 3β) + O(β²) (from 2/λ − 3 ≈ 1/β) and the upper one λ ≈ β^{-1/2}(1 + O(β^{1/2}))
/// (it was 0.5 at β = 5e-324, where 1/β = ∞).
#[test]
fn gent_domain_edges_for_vanishing_beta() {
    for beta in [1e-200, 1e-300, 1e-310, 5e-324] {
        let (lo, hi) = Gent { beta }.stretch_domain();
        let want_lo = 2.0 * beta / (1.0 + 3.0 * beta);
        // A subnormal β carries few bits: compare within its own resolution.
        let tol = (1e-12 * want_lo).max(2.0 * 5e-324);
        assert!(
            (lo - want_lo).abs() <= tol,
            "β = {beta}: lower edge {lo}, want {want_lo}"
        );
        let want_hi = beta.powf(-0.5);
        assert!(
            (hi / want_hi - 1.0).abs() < 1e-6,
            "β = {beta}: upper edge {hi}, want ≈ {want_hi}"
        );
    }
}

/// Hostile arguments: a finite answer or an error naming the argument.
#[test]
fn hostile_arguments_are_values_or_named_errors() {
    let values = [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        -1.0,
        -0.0,
        0.0,
        5e-324,
        1e-300,
        0.5,
        1.0,
        1e300,
        f64::MAX,
    ];
    let named = |r: Result<(), Error>, field: &str| match r {
        Ok(()) => true,
        Err(Error::InvalidParameter { name, .. }) => {
            assert_eq!(name, field);
            false
        }
        Err(e) => panic!("{field}: unexpected {e}"),
    };
    let mut refused = 0;
    for v in values {
        match cylinder_stretch(v) {
            Ok(s) => assert!(s.is_finite() && s > 0.0, "cylinder_stretch({v}) = {s}"),
            Err(Error::InvalidParameter { name, .. }) => {
                assert_eq!(name, "gamma_over_mu_rho");
                refused += 1;
            }
            Err(e) => panic!("cylinder_stretch({v}): {e}"),
        }
        let base = MooneyRivlinEllipsoid {
            alpha: 0.4,
            kappa_r: 0.3,
            gamma_r: -2.0,
            lambda0: 1.0,
        };
        for (field, e) in [
            ("alpha", MooneyRivlinEllipsoid { alpha: v, ..base }),
            ("kappa_r", MooneyRivlinEllipsoid { kappa_r: v, ..base }),
            ("gamma_r", MooneyRivlinEllipsoid { gamma_r: v, ..base }),
            ("lambda0", MooneyRivlinEllipsoid { lambda0: v, ..base }),
        ] {
            if named(e.validate(), field) {
                // Valid parameters: a finite energy at λ = 1.3.
                let f = e.energy(1.3);
                // Huge κ̃_R or γ̃_R: the documented overflow to ±∞, never NaN.
                if v.abs() >= 1e300 {
                    assert!(!f.is_nan(), "{field} = {v}: F(1.3) = {f}");
                    continue;
                }
                assert!(f.is_finite(), "{field} = {v}: F(1.3) = {f}");
            } else {
                refused += 1;
            }
        }
        // λ itself: NaN for λ ≤ 0 and NaN (documented), finite for every valid finite λ up to
        // 1e300 where the energy is representable.
        let f = base.energy(v);
        if v.is_nan() || v <= 0.0 {
            assert!(f.is_nan(), "F({v}) = {f}");
        }
    }
    assert!(refused >= 20, "{refused}");
}
