//! Feature sharpening: Eq. CylinderStretch (both energy conventions), the thin-cylinder law, and the
//! cone's cusp Z ∝ R^{1/4} (Eq. cusp), against `data/cylinder-reference.json` (mpmath, 60 digits,
//! made by `data/gen-cylinder-reference.py`).

use elastocap_shape::Error;
use elastocap_shape::cylinder::{
    CUSP_EXPONENT, Cone, CylinderConvention, DEFAULT_ORDER, THIN_CYLINDER_EXPONENT,
    cylinder_energy, cylinder_stretch, stretch, thin_cylinder_stretch,
};
use proptest::prelude::*;
use serde_json::Value;

const CONVENTIONS: [CylinderConvention; 2] =
    [CylinderConvention::Paper, CylinderConvention::NeoHookean];

/// λ from hypot, one addition and powf: each ≤ 1 ulp, amplified by at most the exponent 2/3;
/// 8 ulp leaves room for the reciprocal.
const STRETCH_REL_TOL: f64 = 8.0 * f64::EPSILON;

/// Golden-section search on a smooth minimum can only locate λ* to ≈ √ε relative (the energy is
/// flat to second order there); 1e-7 is a few times that.
const MINIMISER_REL_TOL: f64 = 1e-7;

/// Z(z) at the default order against the closed form: sums of ≲ 300 positive terms and a cube
/// root per node, ≈ 1e-15 observed; 1e-14 leaves a margin.
const HEIGHT_REL_TOL: f64 = 1e-14;

fn reference() -> Value {
    serde_json::from_str(include_str!("../../data/cylinder-reference.json"))
        .expect("reference JSON")
}

fn num(v: &Value) -> f64 {
    v.as_str()
        .expect("numbers are stored as strings")
        .parse()
        .expect("parsable number")
}

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

#[test]
fn stretch_matches_mpmath_for_both_conventions_and_extreme_arguments() {
    let data = reference();
    let rows = data["stretch"].as_array().unwrap();
    assert!(rows.len() >= 21);
    for row in rows {
        let g = num(&row["g"]);
        for (conv, key) in [
            (CylinderConvention::Paper, "paper"),
            (CylinderConvention::NeoHookean, "neo_hookean"),
        ] {
            let want = num(&row[key]);
            let got = stretch(conv, g).unwrap();
            assert!(
                rel(got, want) <= STRETCH_REL_TOL,
                "{key} g = {g}: {got} vs {want}"
            );
        }
        // The public function is Eq. CylinderStretch as printed: the paper's convention.
        assert_eq!(
            cylinder_stretch(g).unwrap(),
            stretch(CylinderConvention::Paper, g).unwrap()
        );
    }
}

/// Golden-section minimisation of f on [lo, hi] (in ln λ), independent of the closed form.
fn golden_min(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let r = (5f64.sqrt() - 1.0) / 2.0;
    let mut c = hi - r * (hi - lo);
    let mut d = lo + r * (hi - lo);
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..200 {
        if fc < fd {
            hi = d;
            d = c;
            fd = fc;
            c = hi - r * (hi - lo);
            fc = f(c);
        } else {
            lo = c;
            c = d;
            fc = fd;
            d = lo + r * (hi - lo);
            fd = f(d);
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn closed_form_is_the_numerical_minimiser_in_both_conventions() {
    for conv in CONVENTIONS {
        for &g in &[
            -100.0, -10.0, -3.0, -1.0, -0.1, 0.0, 0.1, 1.0, 3.0, 10.0, 100.0,
        ] {
            let ln_min = golden_min(|u| cylinder_energy(conv, g, u.exp()), -12.0, 12.0);
            let numeric = ln_min.exp();
            let closed = stretch(conv, g).unwrap();
            assert!(
                rel(numeric, closed) <= MINIMISER_REL_TOL,
                "{conv:?} g = {g}: {numeric} vs {closed}"
            );
        }
    }
}

#[test]
fn the_two_conventions_differ_by_a_factor_two_in_the_tension() {
    // The minimiser of the standard energy is not Eq. CylinderStretch (the paper's energy is twice
    // the standard one) but Eq. CylinderStretch with γ doubled.
    let g = -1.0;
    let standard_min = golden_min(
        |u| cylinder_energy(CylinderConvention::NeoHookean, g, u.exp()),
        -5.0,
        5.0,
    )
    .exp();
    assert!(rel(standard_min, cylinder_stretch(g).unwrap()) > 0.1);
    assert!(rel(standard_min, cylinder_stretch(2.0 * g).unwrap()) <= MINIMISER_REL_TOL);
    for &g in &[-1e9, -7.0, -1e-6, 2e-3, 5.0, 3e10] {
        let a = stretch(CylinderConvention::NeoHookean, g).unwrap();
        let b = stretch(CylinderConvention::Paper, 2.0 * g).unwrap();
        assert!(rel(a, b) <= STRETCH_REL_TOL, "g = {g}");
    }
}

#[test]
fn energies_are_the_paper_formula_and_the_neo_hookean_strain_energy() {
    // Paper: E_elastic/(μρ²) = 2π[(1/λ − 1) + (λ² − 1)/2]. Standard: W = μ(I₁ − 3)/2 with principal
    // stretches (λ, λ^{−1/2}, λ^{−1/2}) over the cross-section πρ². Area 2π(ρ/√λ)·λ = 2πρ√λ.
    let pi = std::f64::consts::PI;
    for &l in &[0.05f64, 0.7, 1.0, 1.3, 20.0] {
        for &g in &[-2.0, 0.0, 0.5] {
            let area = 2.0 * pi * (1.0 / l.sqrt()) * l;
            let paper = 2.0 * pi * ((1.0 / l - 1.0) + 0.5 * (l * l - 1.0)) + g * area;
            let t = 1.0 / l.sqrt();
            let i1 = l * l + t * t + t * t;
            let standard = pi * 0.5 * (i1 - 3.0) + g * area;
            let scale = 1.0 + paper.abs() + standard.abs();
            assert!(
                (cylinder_energy(CylinderConvention::Paper, g, l) - paper).abs() <= 1e-14 * scale
            );
            assert!(
                (cylinder_energy(CylinderConvention::NeoHookean, g, l) - standard).abs()
                    <= 1e-14 * scale
            );
        }
    }
    assert!(cylinder_energy(CylinderConvention::Paper, 1.0, 0.0).is_nan());
    assert!(cylinder_energy(CylinderConvention::Paper, 1.0, -1.0).is_nan());
    assert!(cylinder_energy(CylinderConvention::Paper, f64::NAN, 1.0).is_nan());
}

#[test]
fn closed_form_is_stationary() {
    // dE/dλ by central differences vanishes at λ*, relative to the elastic curvature scale.
    for conv in CONVENTIONS {
        for &g in &[-50.0, -2.0, 0.3, 4.0] {
            let l = stretch(conv, g).unwrap();
            let h = 1e-5 * l;
            let d = (cylinder_energy(conv, g, l + h) - cylinder_energy(conv, g, l - h)) / (2.0 * h);
            let curvature = (cylinder_energy(conv, g, l + h) - 2.0 * cylinder_energy(conv, g, l)
                + cylinder_energy(conv, g, l - h))
                / (h * h);
            assert!(curvature > 0.0, "a minimum");
            // Central-difference error ~ ε|E|/h: a bound of 1e-6 relative to curvature·λ.
            assert!(
                d.abs() <= 1e-6 * curvature * l,
                "{conv:?} g = {g}: dE/dλ = {d}"
            );
        }
    }
}

#[test]
fn extreme_arguments_are_finite_and_reciprocal() {
    for conv in CONVENTIONS {
        for &g in &[1e-300, 1e-12, 1e12, 1e200, f64::MAX, 5e-324] {
            let up = stretch(conv, g).unwrap();
            let down = stretch(conv, -g).unwrap();
            assert!(up.is_finite() && up > 0.0 && down.is_finite());
            assert!((up * down - 1.0).abs() <= STRETCH_REL_TOL, "g = {g}");
        }
        assert_eq!(stretch(conv, 0.0).unwrap(), 1.0);
    }
}

#[test]
fn bad_inputs_are_typed_errors() {
    for g in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(matches!(
            cylinder_stretch(g),
            Err(Error::InvalidParameter {
                name: "gamma_over_mu_rho",
                ..
            })
        ));
    }
    assert!(matches!(
        thin_cylinder_stretch(CylinderConvention::Paper, -1.0),
        Err(Error::InvalidParameter {
            name: "l_gamma_over_rho",
            ..
        })
    ));
    let order = DEFAULT_ORDER;
    for theta in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = Cone::new(theta, 1.0).deformed_height(1.0, order);
        assert!(
            matches!(e, Err(Error::InvalidParameter { name: "theta", .. })),
            "{theta}: {e:?}"
        );
    }
    for l in [-1e-3, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            Cone::new(0.1, l).validate(),
            Err(Error::InvalidParameter {
                name: "l_gamma",
                ..
            })
        ));
    }
    // l/θ overflowing is rejected as a θ problem.
    assert!(matches!(
        Cone::new(1e-310, 1e10).validate(),
        Err(Error::InvalidParameter { name: "theta", .. })
    ));
    let cone = Cone::new(0.1, 1.0);
    for z in [-1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            cone.deformed_height(z, order),
            Err(Error::InvalidParameter { name: "z", .. })
        ));
        assert!(matches!(
            cone.deformed_radius(z),
            Err(Error::InvalidParameter { name: "z", .. })
        ));
    }
    assert!(matches!(
        cone.stretch(0.0),
        Err(Error::InvalidParameter { name: "z", .. })
    ));
    assert!(matches!(
        cone.local_exponent(0.0, order),
        Err(Error::InvalidParameter { name: "z", .. })
    ));
    assert!(matches!(
        cone.profile(&[0.1, -0.1], order),
        Err(Error::InvalidParameter { name: "z", .. })
    ));
    for o in [0, 513] {
        assert!(matches!(
            cone.deformed_height(1.0, o),
            Err(Error::InvalidParameter { name: "order", .. })
        ));
    }
    assert!(matches!(
        cone.height_at_radius(-1.0),
        Err(Error::InvalidParameter { name: "r", .. })
    ));
    assert!(matches!(
        cone.fit_cusp(0.0, 1.0, 10, order),
        Err(Error::InvalidParameter { name: "r_min", .. })
    ));
    assert!(matches!(
        cone.fit_cusp(1e-3, 1e-3, 10, order),
        Err(Error::InvalidParameter { name: "r_max", .. })
    ));
    assert!(matches!(
        cone.fit_cusp(1e-4, 1e-3, 2, order),
        Err(Error::InvalidParameter {
            name: "samples",
            ..
        })
    ));
}

#[test]
fn thin_cylinder_exponent_is_two_thirds_with_exact_prefactor() {
    for conv in CONVENTIONS {
        let c = conv.tension_factor();
        // Local slope d ln λ/d ln(l_γ/ρ) = (2/3)·s/√(1+s²), s = c·l_γ/ρ: 2/3 to ~1/(2s²).
        let (x1, x2) = (1e8, 1e10);
        let slope =
            (stretch(conv, -x2).unwrap() / stretch(conv, -x1).unwrap()).ln() / (x2 / x1).ln();
        // The slope error is ≤ 1/(2(c·1e8)²) ≈ 1e-15; ln of a ratio of 8-ulp numbers over ln 100 ≈ 4.6.
        assert!(
            (slope - THIN_CYLINDER_EXPONENT).abs() <= 1e-14,
            "{conv:?}: {slope}"
        );
        // Prefactor: λ/λ_thin − 1 = 1/(6s²) + O(s⁻⁴).
        for &l_over_rho in &[400.0, 4000.0] {
            let s = c * l_over_rho;
            let exact = stretch(conv, -l_over_rho).unwrap();
            let thin = thin_cylinder_stretch(conv, l_over_rho).unwrap();
            let coeff = (exact / thin - 1.0) * 6.0 * s * s;
            // Next term O(s⁻²) relative: ≤ 1e-3 for s ≥ 100.
            assert!(
                (coeff - 1.0).abs() <= 1e-3,
                "{conv:?} {l_over_rho}: {coeff}"
            );
        }
    }
    // The paper's λ ~ (l_γ/ρ)^{2/3} is exact (prefactor 1) only for the standard energy.
    assert!(
        (thin_cylinder_stretch(CylinderConvention::NeoHookean, 27.0).unwrap() - 9.0).abs() < 1e-14
    );
    assert!((thin_cylinder_stretch(CylinderConvention::Paper, 54.0).unwrap() - 9.0).abs() < 1e-14);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn reciprocal_symmetry_and_stationarity(log_g in -12.0f64..12.0, sign in prop::bool::ANY) {
        let g = if sign { 10f64.powf(log_g) } else { -10f64.powf(log_g) };
        for conv in CONVENTIONS {
            let l = stretch(conv, g).unwrap();
            let m = stretch(conv, -g).unwrap();
            // λ(g)·λ(−g) = 1 since (−x + √(1+x²))(x + √(1+x²)) = 1.
            prop_assert!((l * m - 1.0).abs() <= 2.0 * STRETCH_REL_TOL);
            // γ < 0 stretches, γ > 0 shortens.
            let right_side = if g < 0.0 { l > 1.0 } else { l < 1.0 };
            prop_assert!(right_side);
            // y − 1/y = −2x with y = λ^{3/2}, x = c·g, i.e. sinh(ln y) = −x; ln λ carries an
            // absolute error ~ the relative error of λ, magnified by cosh.
            let x = conv.tension_factor() * g;
            let u = 1.5 * l.ln();
            prop_assert!((u.sinh() + x).abs() <= u.cosh() * 1.5 * STRETCH_REL_TOL + 1e-14 * x.abs());
        }
    }

    #[test]
    fn stretch_decreases_with_tension(log_g in -6.0f64..6.0, factor in 1.001f64..10.0) {
        let g = 10f64.powf(log_g);
        for conv in CONVENTIONS {
            prop_assert!(stretch(conv, g * factor).unwrap() < stretch(conv, g).unwrap());
            prop_assert!(stretch(conv, -g * factor).unwrap() > stretch(conv, -g).unwrap());
        }
    }
}

/// Cones used across tests: several slopes, lengths and both conventions.
fn cones() -> Vec<Cone> {
    let mut v = Vec::new();
    for conv in CONVENTIONS {
        for &(theta, l) in &[(0.05, 1.0), (0.2, 0.1), (1.0, 10.0), (0.25, 1.0)] {
            v.push(Cone {
                theta,
                l_gamma: l,
                convention: conv,
            });
        }
    }
    v
}

#[test]
fn cone_height_radius_and_local_exponent_match_closed_form() {
    let data = reference();
    for cone in cones() {
        let a = cone.tip_length();
        for row in data["cone"].as_array().unwrap() {
            let zeta = num(&row["zeta"]);
            let z = zeta * a;
            let height = cone.deformed_height(z, DEFAULT_ORDER).unwrap();
            let want = a * num(&row["zhat"]);
            assert!(
                rel(height, want) <= HEIGHT_REL_TOL,
                "{cone:?} ζ = {zeta}: {height} vs {want}"
            );
            let r = cone.deformed_radius(z).unwrap();
            let r_want = cone.theta * a * num(&row["rhat"]);
            // R = θz/√λ: a product, a quotient and a square root of an 8-ulp λ.
            assert!(
                rel(r, r_want) <= 2.0 * STRETCH_REL_TOL,
                "{cone:?} ζ = {zeta}: {r} vs {r_want}"
            );
            let p = cone.local_exponent(z, DEFAULT_ORDER).unwrap();
            let p_want = num(&row["local_exponent"]);
            assert!(
                rel(p, p_want) <= HEIGHT_REL_TOL,
                "{cone:?} ζ = {zeta}: p = {p} vs {p_want}"
            );
        }
    }
}

#[test]
fn height_converges_geometrically_with_order() {
    let data = reference();
    let cone = Cone::new(0.1, 1.0);
    let a = cone.tip_length();
    let max_err = |order: usize| {
        data["cone"]
            .as_array()
            .unwrap()
            .iter()
            .map(|row| {
                let zeta = num(&row["zeta"]);
                rel(
                    cone.deformed_height(zeta * a, order).unwrap(),
                    a * num(&row["zhat"]),
                )
            })
            .fold(0.0, f64::max)
    };
    let errs: Vec<f64> = [2, 4, 6, 8, 12].iter().map(|&n| max_err(n)).collect();
    for w in errs.windows(2) {
        // Geometric convergence: each step of 2–4 nodes gains at least a factor 20 until round-off.
        assert!(w[1] <= w[0] / 20.0 || w[1] <= 1e-15, "{errs:?}");
    }
    assert!(errs[0] > 1e-6, "order 2 is visibly inaccurate: {errs:?}");
    assert!(max_err(DEFAULT_ORDER) <= HEIGHT_REL_TOL);
}

#[test]
fn tip_asymptotes_carry_exact_prefactors() {
    // Eq. Zintermsofz: Z ≃ 3(2c)^{2/3}(l/θ)^{2/3} z^{1/3}; Eq. rhointermsofz: R ≃ (2c)^{−1/3} l (θz/l)^{4/3}.
    for cone in cones() {
        let c = cone.convention.tension_factor();
        let (l, th) = (cone.l_gamma, cone.theta);
        let z = 1e-9 * cone.tip_length();
        let big_z = cone.deformed_height(z, DEFAULT_ORDER).unwrap();
        let r = cone.deformed_radius(z).unwrap();
        let z_law = 3.0 * (2.0 * c).powf(2.0 / 3.0) * (l / th).powf(2.0 / 3.0) * z.cbrt();
        let r_law = (2.0 * c).powf(-1.0 / 3.0) * l * (th * z / l).powf(4.0 / 3.0);
        // Relative corrections are (z/a)²/42 and (z/a)²/12 ≈ 1e-19, below round-off.
        assert!(
            rel(big_z, z_law) <= 1e-14 && rel(r, r_law) <= 1e-14,
            "{cone:?}"
        );
        assert!(
            rel(big_z, cone.cusp_prefactor() * r.powf(0.25)) <= 1e-14,
            "{cone:?}"
        );
    }
    assert!(
        (CylinderConvention::Paper.cusp_reduced_prefactor() - 3.0 * 2f64.powf(-0.75)).abs() < 1e-15
    );
    assert_eq!(CylinderConvention::NeoHookean.cusp_reduced_prefactor(), 3.0);
}

#[test]
fn cusp_exponent_is_one_quarter_for_several_cones() {
    for cone in cones() {
        let c_l = cone.convention.tension_factor() * cone.l_gamma;
        let (r_min, r_max) = (1e-7 * c_l, 1e-3 * c_l);
        let fit = cone.fit_cusp(r_min, r_max, 25, DEFAULT_ORDER).unwrap();
        let bias = cone.cusp_exponent_bias(r_max);
        // The local exponent rises monotonically from 1/4, so the fit lies in (1/4, 1/4 + bias].
        assert!(fit.exponent > CUSP_EXPONENT - 1e-12, "{cone:?}: {fit:?}");
        assert!(
            fit.exponent - CUSP_EXPONENT <= bias + 1e-12,
            "{cone:?}: {fit:?}, bias {bias}"
        );
        // Prefactor scaling θ⁻¹ l_γ^{3/4}: the reduced prefactor is universal per convention.
        let c = cone.convention.cusp_reduced_prefactor();
        assert!(rel(fit.reduced_prefactor, c) <= 1e-6, "{cone:?}: {fit:?}");
        // A curve whose slope varies by ≤ bias over the window leaves its best line by ≤ bias·width.
        assert!(fit.max_residual <= bias * (r_max / r_min).ln(), "{fit:?}");
    }
}

#[test]
fn fitted_exponent_depends_on_the_window_as_predicted() {
    // Decade windows [R/10, R]: the excess p − 1/4 grows as (R/(c l_γ))^{3/2} with coefficient
    // 15√2/224 at the tip, and tends to 1 (undeformed cone) far away.
    let cone = Cone::new(0.2, 1.0);
    let cl = 0.25;
    let mut prev = 0.0;
    for &top in &[1e-3, 1e-2, 1e-1, 1.0, 10.0, 1e3, 1e5] {
        let fit = cone
            .fit_cusp(top * cl / 10.0, top * cl, 9, DEFAULT_ORDER)
            .unwrap();
        let excess = fit.exponent - CUSP_EXPONENT;
        assert!(excess > prev, "window top {top}: {excess} ≤ {prev}");
        prev = excess;
        if top <= 1e-2 {
            // Within the window the bias runs from bias(R/10) to bias(R); its leading-order form is
            // accurate to O(R̂^{3/2}) relative, ≤ 10% at R̂ = 1e-2.
            let lo = cone.cusp_exponent_bias(top * cl / 10.0);
            let hi = cone.cusp_exponent_bias(top * cl);
            assert!(
                excess > 0.9 * lo && excess < 1.1 * hi,
                "{top}: {excess} not in [{lo}, {hi}]"
            );
        }
    }
    let far = cone.fit_cusp(1e6, 1e7, 5, DEFAULT_ORDER).unwrap();
    assert!((far.exponent - 1.0).abs() < 1e-5, "{far:?}");
}

#[test]
fn cusp_sharpens_with_decreasing_angle() {
    // Z ∝ θ⁻¹ at fixed R near the tip (Eq. cusp): halving θ doubles the height at the same R.
    let r = 1e-6;
    let z_of = |theta: f64| {
        let cone = Cone::new(theta, 1.0);
        cone.deformed_height(cone.height_at_radius(r).unwrap(), DEFAULT_ORDER)
            .unwrap()
    };
    let ratio = z_of(0.05) / z_of(0.1);
    // Corrections ∝ (R/(c l))^{3/2} ≈ 1e-8.
    assert!((ratio - 2.0).abs() < 1e-6, "{ratio}");
}

#[test]
fn no_tension_leaves_the_cone_undeformed() {
    let cone = Cone::new(0.3, 0.0);
    for &z in &[0.0, 1e-3, 2.0, 1e9] {
        assert_eq!(cone.deformed_height(z, DEFAULT_ORDER).unwrap(), z);
        assert!(rel(cone.deformed_radius(z).unwrap(), 0.3 * z) <= f64::EPSILON || z == 0.0);
    }
    let fit = cone.fit_cusp(1e-3, 1.0, 5, DEFAULT_ORDER).unwrap();
    assert!((fit.exponent - 1.0).abs() < 1e-12);
}

#[test]
fn radius_inverse_and_profile_are_consistent() {
    for cone in cones() {
        let a = cone.tip_length();
        let zs: Vec<f64> = (-12..=12).map(|k| a * 10f64.powi(k)).collect();
        let prof = cone.profile(&zs, DEFAULT_ORDER).unwrap();
        for (p, w) in prof.iter().zip(prof.iter().skip(1)) {
            assert!(
                w.radius > p.radius && w.height > p.height,
                "monotone profile"
            );
        }
        for p in &prof {
            let z = cone.height_at_radius(p.radius).unwrap();
            // Newton stops at 4ε in ln z.
            assert!(rel(z, p.z) <= 1e-14, "{cone:?}: {z} vs {}", p.z);
            assert_eq!(p.height, cone.deformed_height(p.z, DEFAULT_ORDER).unwrap());
        }
        // Continuity across the switch to the analytic far field at 1e8 a.
        let below = cone
            .deformed_height(1e8 * a * (1.0 - 1e-12), DEFAULT_ORDER)
            .unwrap();
        let above = cone
            .deformed_height(1e8 * a * (1.0 + 1e-12), DEFAULT_ORDER)
            .unwrap();
        assert!(rel(above, below) <= 1e-11, "{cone:?}");
    }
    assert_eq!(Cone::new(0.1, 1.0).deformed_radius(0.0).unwrap(), 0.0);
    assert_eq!(Cone::new(0.1, 1.0).deformed_height(0.0, 4).unwrap(), 0.0);
}

#[test]
fn cone_slices_are_cylinders_of_radius_theta_z() {
    // λ(z) of the cone is the cylinder stretch at γ/(μρ) = −l_γ/(θz).
    for cone in cones() {
        for &z in &[1e-6, 0.03, 1.0, 40.0] {
            let want = stretch(cone.convention, -cone.l_gamma / (cone.theta * z)).unwrap();
            assert!(
                rel(cone.stretch(z).unwrap(), want) <= 2.0 * STRETCH_REL_TOL,
                "{cone:?} z = {z}"
            );
            let r = cone.theta * z / want.sqrt();
            assert!(rel(cone.deformed_radius(z).unwrap(), r) <= 2.0 * STRETCH_REL_TOL);
        }
    }
}
