//! The closed forms Eq. AEllipsoid and Eq. Fbend against Gauss–Legendre quadrature of the
//! surface integrals: once with the geometry of a spheroid built here from its principal
//! curvatures, once with the Methods' printed area element and bending integrand.

use elastocap_shape::{ellipsoid_area, ellipsoid_bending};
use elastocap_special::GaussLegendre;
use std::f64::consts::PI;

/// Composite 30-point Gauss–Legendre on 512 panels integrates these smooth integrands to
/// rounding for 0.05 ≤ Λ ≤ 20 (the flat pancake's rim at Λ = 0.05 needed more than 64 panels;
/// with 512, halving the panels changes nothing above 1e-14).
const QUAD_REL: f64 = 4e-14;

fn integrate(f: impl Fn(f64) -> f64) -> f64 {
    let gl = GaussLegendre::new(30).unwrap();
    let n = 512;
    let h = PI / n as f64;
    (0..n)
        .map(|i| gl.integrate(&f, i as f64 * h, (i + 1) as f64 * h))
        .sum()
}

/// Spheroid with semi-axes a = Λ^{-1/2} (equator) and c = Λ (pole), polar angle v.
fn spheroid(l: f64) -> (f64, f64) {
    let (a, c) = (l.powf(-0.5), l);
    let q = |v: f64| a * a * v.cos().powi(2) + c * c * v.sin().powi(2);
    let da = |v: f64| 2.0 * PI * a * v.sin() * q(v).sqrt();
    let h = |v: f64| {
        let k_meridian = a * c / q(v).powf(1.5);
        let k_parallel = c / (a * q(v).sqrt());
        0.5 * (k_meridian + k_parallel)
    };
    (integrate(da), integrate(|v| 2.0 * h(v).powi(2) * da(v)))
}

fn methods_integrals(l: f64) -> (f64, f64) {
    let q = |v: f64| 1.0 / (l * l) + l + (1.0 / (l * l) - l) * (2.0 * v).cos();
    let area = integrate(|v| 2.0 * PI * q(v).sqrt() * v.sin() / 2f64.sqrt());
    let bend = integrate(|v| {
        let num = 3.0 + l.powi(3) - (l.powi(3) - 1.0) * (2.0 * v).cos();
        4.0 * PI * num * num * v.sin() / (2.0 * 2f64.sqrt() * l * l * q(v).powf(2.5))
    });
    (area, bend)
}

#[test]
fn closed_forms_match_quadrature() {
    for l in [0.05, 0.3, 0.8, 0.99, 1.0, 1.01, 1.5, 4.0, 20.0] {
        let (a, b) = (ellipsoid_area(l), ellipsoid_bending(l));
        // The printed integrand forms q = 1/Λ² + Λ + (1/Λ² − Λ)cos 2v, which cancels to 2Λ at
        // the pancake's rim: ~1/Λ³ ulp lost there, so its tolerance grows for flat shapes.
        let loose = QUAD_REL * (0.01 / l.powi(3)).max(1.0);
        for ((qa, qb), tol) in [(spheroid(l), QUAD_REL), (methods_integrals(l), loose)] {
            assert!((a - qa).abs() < tol * qa, "area {l}: {a} vs {qa}");
            assert!((b - qb).abs() < tol * qb, "bending {l}: {b} vs {qb}");
        }
    }
}
