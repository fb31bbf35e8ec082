//! Regression checks of the shape area.
//!
//! Two owners share this file: `energy_checks` (ellipsoid energies, Taylor coefficients, critical
//! point, Gent) and `cylinder_checks` (feature sharpening, Fig. 1f).

use super::CheckFn;

/// The checks of this area, by id.
pub(super) fn checks() -> Vec<(&'static str, CheckFn)> {
    energy_checks()
        .into_iter()
        .chain(cylinder_checks())
        .collect()
}

/// Ellipsoid energies, Landau coefficients, critical point and Gent checks.
fn energy_checks() -> Vec<(&'static str, CheckFn)> {
    use elastocap_shape::{
        MooneyRivlinEllipsoid, critical_point, ellipsoid_area, gent_critical_point,
    };
    fn e(r: Result<(f64, f64), elastocap_shape::Error>) -> Result<(f64, f64), String> {
        r.map_err(|e| e.to_string())
    }
    fn taylor(k: usize) -> f64 {
        MooneyRivlinEllipsoid {
            alpha: 0.3,
            kappa_r: 0.2,
            gamma_r: -2.0,
            lambda0: 1.0,
        }
        .taylor::<5>(1.0)[k]
    }
    vec![
        (
            "shape.critical_point.gamma_r",
            (|| Ok(e(critical_point(0.3))?.0)) as CheckFn,
        ),
        ("shape.critical_point.alpha", || {
            Ok(e(critical_point(0.3))?.1)
        }),
        ("shape.taylor.a2", || Ok(taylor(2))),
        ("shape.taylor.a3", || Ok(taylor(3))),
        ("shape.taylor.a4", || Ok(taylor(4))),
        ("shape.gent.kappa_star", || {
            Ok(e(gent_critical_point(1.0))?.1)
        }),
        ("shape.gent.gamma_star", || {
            Ok(e(gent_critical_point(1.0))?.0)
        }),
        ("shape.landau.h", || {
            Ok(MooneyRivlinEllipsoid {
                alpha: 6.0 / 35.0 * 2.6,
                kappa_r: 0.3,
                gamma_r: -3.05,
                lambda0: 1.05,
            }
            .landau()
            .h)
        }),
        ("shape.area.lambda_1e3", || Ok(ellipsoid_area(1000.0))),
        ("shape.energy.mooney_rivlin", || {
            Ok(MooneyRivlinEllipsoid {
                alpha: 0.4,
                kappa_r: 0.3,
                gamma_r: -3.0,
                lambda0: 1.0,
            }
            .energy(0.3))
        }),
    ]
}

/// Feature-sharpening checks (cylinder and cone).
fn cylinder_checks() -> Vec<(&'static str, CheckFn)> {
    use elastocap_shape::cylinder::{Cone, CylinderConvention, DEFAULT_ORDER, stretch};
    use elastocap_shape::cylinder_stretch;
    fn s(r: Result<f64, elastocap_shape::Error>) -> Result<f64, String> {
        r.map_err(|e| e.to_string())
    }
    vec![
        (
            "shape.cylinder_stretch.neg_1",
            (|| s(cylinder_stretch(-1.0))) as CheckFn,
        ),
        ("shape.cylinder_stretch.pos_1", || s(cylinder_stretch(1.0))),
        ("shape.cylinder_stretch.pos_1e-8", || {
            s(cylinder_stretch(1e-8))
        }),
        ("shape.cylinder_stretch.neg_1e12", || {
            s(cylinder_stretch(-1e12))
        }),
        ("shape.cylinder_stretch.pos_1e12", || {
            s(cylinder_stretch(1e12))
        }),
        ("shape.cylinder_stretch.neo_hookean_neg_1", || {
            s(stretch(CylinderConvention::NeoHookean, -1.0))
        }),
        ("shape.thin_cylinder_exponent", || {
            // d ln λ / d ln(l_γ/ρ) between l_γ/ρ = 1e8 and 1e10 (paper's convention).
            let l1 = s(cylinder_stretch(-1e8))?;
            let l2 = s(cylinder_stretch(-1e10))?;
            Ok((l2 / l1).ln() / 100f64.ln())
        }),
        ("shape.cusp_exponent", || {
            // Window R ∈ [1e-7, 1e-3]·c·l_γ near the tip, θ = 0.1, l_γ = 1, paper's convention.
            let cone = Cone::new(0.1, 1.0);
            let cl = 0.25;
            cone.fit_cusp(1e-7 * cl, 1e-3 * cl, 25, DEFAULT_ORDER)
                .map(|f| f.exponent)
                .map_err(|e| e.to_string())
        }),
        ("shape.cone.radius_exponent", || {
            // Secant slope of ln R against ln z over z ∈ [1e-8, 1e-6]·a (a = l_γ/(4θ)): 4/3.
            let cone = Cone::new(0.1, 1.0);
            let a = cone.tip_length();
            let (z1, z2) = (1e-8 * a, 1e-6 * a);
            let r1 = cone.deformed_radius(z1).map_err(|e| e.to_string())?;
            let r2 = cone.deformed_radius(z2).map_err(|e| e.to_string())?;
            Ok((r2 / r1).ln() / (z2 / z1).ln())
        }),
        ("shape.cone.height_exponent", || {
            // Secant slope of ln Z against ln z over the same window: 1/3 (Eq. Zintermsofz).
            let cone = Cone::new(0.1, 1.0);
            let a = cone.tip_length();
            let (z1, z2) = (1e-8 * a, 1e-6 * a);
            let h1 = cone
                .deformed_height(z1, DEFAULT_ORDER)
                .map_err(|e| e.to_string())?;
            let h2 = cone
                .deformed_height(z2, DEFAULT_ORDER)
                .map_err(|e| e.to_string())?;
            Ok((h2 / h1).ln() / (z2 / z1).ln())
        }),
        ("shape.cusp_prefactor", || {
            // C in Z = C θ⁻¹ l_γ^{3/4} R^{1/4}, same fit as shape.cusp_exponent.
            let cone = Cone::new(0.1, 1.0);
            let cl = 0.25;
            cone.fit_cusp(1e-7 * cl, 1e-3 * cl, 25, DEFAULT_ORDER)
                .map(|f| f.reduced_prefactor)
                .map_err(|e| e.to_string())
        }),
    ]
}
