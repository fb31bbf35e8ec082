//! Cross-crate scenarios: places where two crates describe the same physics from different ends,
//! so each checks the other.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // a failed unwrap is a failed test

use elastocap_dispersion::sphere;
use elastocap_shape::{MooneyRivlinEllipsoid, ellipsoid_area};
use std::f64::consts::PI;

/// Exact linear elastodynamics (Eq. DispersionSphere) and the homogeneous-ellipsoid energy
/// (Eq. NonlinearFreeEnergy, whose ε² coefficient is A₂ of Eq. EllipsoidTaylor) both predict the
/// l = 2 instability. Bending enters both only through Γ = γ̃_R + 6κ̃_R, so the slopes agree
/// exactly. The ellipsoid restricts the displacement to a homogeneous field, a subset of the
/// admissible l = 2 fields, so by the variational principle it overestimates the elastic cost and
/// needs *more* activity: |γ̃_R| at A₂ = 0 must exceed the exact threshold.
#[test]
fn l2_threshold_exact_vs_homogeneous_ellipsoid() {
    for kappa_r in [0.0, 0.05, 0.3, 1.0, 10.0] {
        let exact = sphere::threshold_gamma(2, kappa_r).unwrap();
        // Find A₂ = 0 from the shape crate's own Taylor coefficients (linear in γ̃_R).
        let a2 = |gamma_r: f64| {
            MooneyRivlinEllipsoid {
                alpha: 0.3,
                kappa_r,
                gamma_r,
                lambda0: 1.0,
            }
            .taylor::<3>(1.0)[2]
        };
        let (g0, g1) = (0.0, -1.0);
        let homogeneous = g0 - a2(g0) * (g1 - g0) / (a2(g1) - a2(g0));
        let slope_exact = sphere::threshold_gamma(2, kappa_r + 1.0).unwrap() - exact;
        let a2_at = |k: f64| {
            let e = |gamma_r: f64| {
                MooneyRivlinEllipsoid {
                    alpha: 0.3,
                    kappa_r: k,
                    gamma_r,
                    lambda0: 1.0,
                }
                .taylor::<3>(1.0)[2]
            };
            g0 - e(g0) * (g1 - g0) / (e(g1) - e(g0))
        };
        let slope_homogeneous = a2_at(kappa_r + 1.0) - homogeneous;
        // Both slopes are −l(l+1) = −6; only rounding separates them.
        assert!(
            (slope_exact + 6.0).abs() < 1e-12,
            "exact slope {slope_exact}"
        );
        assert!(
            (slope_homogeneous + 6.0).abs() < 1e-10,
            "homogeneous slope {slope_homogeneous}"
        );
        // The variational ordering, with the gap independent of κ̃_R: 5/4 − 19/20 = 3/10.
        assert!(
            homogeneous < exact,
            "κ̃_R = {kappa_r}: {homogeneous} vs {exact}"
        );
        assert!(
            (exact - homogeneous - 0.3).abs() < 1e-10,
            "gap {}",
            exact - homogeneous
        );
    }
}

/// The sphere is the λ = 1 member of the ellipsoid family: the shape crate's area (built on the
/// special crate's continued arcsin(√s)/√s) is 4π there and continuous through it, and the
/// energy's linear term vanishes at λ₀ = 1 for any activity (no field h, Eq. LandauFreeEnergy).
#[test]
fn sphere_is_the_symmetric_member_of_the_ellipsoid_family() {
    assert!((ellipsoid_area(1.0_f64) - 4.0 * PI).abs() < 1e-13);
    let (below, above) = (
        ellipsoid_area(1.0 - 1e-9_f64),
        ellipsoid_area(1.0 + 1e-9_f64),
    );
    assert!((below - above).abs() < 1e-12, "{below} {above}");
    for gamma_r in [-2.0, -0.5, 0.7] {
        let e = MooneyRivlinEllipsoid {
            alpha: 0.5,
            kappa_r: 0.2,
            gamma_r,
            lambda0: 1.0,
        };
        assert!(e.landau().h.abs() < 1e-12, "h = {}", e.landau().h);
    }
}

/// A mesh of the unit ball stretched by (λ^{-1/2}, λ^{-1/2}, λ) is a polyhedral uniaxial ellipsoid:
/// its volume is unchanged (det = 1) and its surface area approaches Eq. AEllipsoid as the edge
/// shrinks. The polyhedral area deficit is second order in the edge, a²/R² ≈ 6 % at a = 0.25; the
/// *ratio* to the unstretched mesh cancels most of it.
#[test]
fn stretched_mesh_area_follows_the_ellipsoid_closed_form() {
    let mesh = elastocap_mesh::ball(1.0, 0.25, 11).unwrap();
    let area = |m: &elastocap_mesh::TetMesh| {
        let topo = m.topology().unwrap();
        topo.surface_triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.vertices[i]);
                let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
                let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
                let n = [
                    u[1] * v[2] - u[2] * v[1],
                    u[2] * v[0] - u[0] * v[2],
                    u[0] * v[1] - u[1] * v[0],
                ];
                0.5 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
            })
            .sum::<f64>()
    };
    let a_sphere = area(&mesh);
    assert!(
        (a_sphere / (4.0 * PI) - 1.0).abs() < 0.06,
        "unstretched area {a_sphere}"
    );
    for lambda in [0.6, 1.5, 2.5] {
        let s = 1.0 / f64::sqrt(lambda);
        let stretched = mesh.stretched([s, s, lambda]).unwrap();
        assert!((stretched.volume() / mesh.volume() - 1.0).abs() < 1e-12);
        let ratio_mesh = area(&stretched) / a_sphere;
        let ratio_exact = ellipsoid_area(lambda) / (4.0 * PI);
        // Residual after the ratio: the deficit's anisotropic part, well under 1 %.
        assert!(
            (ratio_mesh / ratio_exact - 1.0).abs() < 0.01,
            "λ = {lambda}: {ratio_mesh} vs {ratio_exact}"
        );
    }
}
