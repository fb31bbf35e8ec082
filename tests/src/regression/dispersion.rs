//! Regression checks of the dispersion area: `planar.*` (planar half-space) and `sphere.*`
//! (spherical droplet), each owned by its own section below.

use super::CheckFn;

/// The checks of this area, by id.
pub(super) fn checks() -> Vec<(&'static str, CheckFn)> {
    let mut v = planar_checks();
    v.extend(sphere_checks());
    v
}

// ---------------------------------------------------------------------------------------------
// Planar half-space (`planar.*`)
// ---------------------------------------------------------------------------------------------

fn planar_checks() -> Vec<(&'static str, CheckFn)> {
    use elastocap_dispersion::planar;
    fn s(e: elastocap_dispersion::Error) -> String {
        e.to_string()
    }
    vec![
        ("planar.q_star", || Ok(planar::critical_point().0)),
        ("planar.kappa_star", || Ok(planar::critical_point().1)),
        ("planar.neg_group_velocity.kappa_max", || {
            Ok(planar::neg_group_velocity_region().map_err(s)?.kappa_max)
        }),
        ("planar.neg_group_velocity.q_onset", || {
            Ok(planar::neg_group_velocity_region().map_err(s)?.q_onset)
        }),
        ("planar.neg_group_velocity.q_at_kappa_max", || {
            Ok(planar::neg_group_velocity_region()
                .map_err(s)?
                .q_at_kappa_max)
        }),
        ("planar.rayleigh_xi", || Ok(planar::rayleigh_xi())),
        ("planar.omega.q1_k0.1", || {
            Ok(planar::omega(1.0, 0.1).map_err(s)?.re)
        }),
        ("planar.sigma.q2.5_k0.01", || {
            Ok(planar::omega(2.5, 0.01).map_err(s)?.im)
        }),
        ("planar.group_velocity.q2.2_k0.045", || {
            Ok(planar::Params::active(0.045)
                .group_velocity(2.2)
                .map_err(s)?
                .re)
        }),
        ("planar.cutoff.k1", || {
            planar::Params::active(1.0)
                .cutoff()
                .map_err(s)?
                .ok_or_else(|| "no cutoff".to_string())
        }),
        ("planar.bulk.gamma_coefficient", || {
            Ok(planar::bulk_gamma_coefficient())
        }),
        (
            "planar.bulk.mu_star",
            || Ok(planar::bulk_critical_point().1),
        ),
        ("planar.compressible.q_star.m4", || {
            Ok(planar::compressible_critical_point(4.0).map_err(s)?.0)
        }),
        ("planar.q_star_l_kappa", || {
            // q* l_κ = q̃*_γ (κ̃*_γ)^{1/3}: the main text's q* = 1/l_κ.
            let (q, k) = planar::critical_point();
            Ok(q * k.cbrt())
        }),
    ]
}

// ---------------------------------------------------------------------------------------------
// Spherical droplet (`sphere.*`)
// ---------------------------------------------------------------------------------------------

fn sphere_checks() -> Vec<(&'static str, CheckFn)> {
    use elastocap_dispersion::sphere;
    fn s(e: elastocap_dispersion::Error) -> String {
        e.to_string()
    }
    vec![
        ("sphere.threshold.l2", || {
            sphere::threshold_gamma(2, 0.0).map_err(s)
        }),
        ("sphere.threshold.l1000", || {
            sphere::threshold_gamma(1000, 0.0).map_err(s)
        }),
        ("sphere.boundary.l2_l3", || {
            sphere::mode_boundary(2).map_err(s)
        }),
        ("sphere.boundary.l3_l4", || {
            sphere::mode_boundary(3).map_err(s)
        }),
        ("sphere.first_mode.kappa_0.03", || {
            sphere::first_unstable_mode(0.03)
                .map(|(l, _)| f64::from(l))
                .map_err(s)
        }),
        ("sphere.lamb.l2", || {
            sphere::omega(2, 0.0, 0.0).map(|w| w.re).map_err(s)
        }),
        ("sphere.omega2.l2_s2_passive", || {
            let m = sphere::mode(
                2,
                2,
                &sphere::Droplet::new(0.0, 0.0),
                &sphere::SolveOptions::default(),
            )
            .map_err(s)?;
            Ok(m.omega2)
        }),
        ("sphere.omega2.l2_active", || {
            sphere::omega(2, -1.2, 0.0).map(|w| -w.im * w.im).map_err(s)
        }),
        ("sphere.compressible.threshold.l2_m3.5", || {
            sphere::compressible_critical_tension(2, 3.5 - 4.0 / 3.0).map_err(s)
        }),
        ("sphere.compressible.free.l2_m3.5", || {
            sphere::compressible_mode(2, 0.0, 3.5 - 4.0 / 3.0, &sphere::SolveOptions::default())
                .map(|m| m.omega.re)
                .map_err(s)
        }),
        // The R → ∞ limit of the first unstable mode at κ̃_R = 2e-9 (l* = 793): the half-space
        // threshold |γ̃_R| → 3κ̃_R^{1/3} (Fig. 2d), q̃* = l*|γ̃_R| → 3, q* l_κ = l*κ̃_R^{1/3} → 1.
        ("sphere.planar_limit.gamma_over_kappa_cube_root", || {
            let k = 2e-9f64;
            let (_, g) = sphere::first_unstable_mode(k).map_err(s)?;
            Ok(-g / k.cbrt())
        }),
        ("sphere.planar_limit.q_star", || {
            let (l, g) = sphere::first_unstable_mode(2e-9).map_err(s)?;
            Ok(-g * f64::from(l))
        }),
        ("sphere.planar_limit.q_l_kappa", || {
            let k = 2e-9f64;
            let (l, _) = sphere::first_unstable_mode(k).map_err(s)?;
            Ok(f64::from(l) * k.cbrt())
        }),
        ("sphere.omega2.l1000_active", || {
            sphere::omega(1000, -0.003, 0.0)
                .map(|w| -w.im * w.im)
                .map_err(s)
        }),
    ]
}
