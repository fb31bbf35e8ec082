//! Real spherical harmonics: mpmath values, orthonormality by quadrature, addition theorem.

use crate::reference::{f, num, table};
use elastocap_special::{GaussLegendre, real_spherical_harmonic};
use std::f64::consts::PI;

#[test]
fn matches_mpmath_to_l_200() {
    for e in table("ylm") {
        let l = e["l"].as_u64().unwrap() as u32;
        let m = e["m"].as_i64().unwrap() as i32;
        let (th, ph) = (f(&e["theta"]), f(&e["phi"]));
        let want = num(&e["y"]).value;
        let got = real_spherical_harmonic(l, m, th, ph);
        // The l-step recurrence accumulates ~√l ulp; 1e-12 relative (plus an absolute floor at
        // 1e-14 of the O(1) scale, for values near a node of P_l^m or of cos/sin mφ).
        assert!(
            (got - want).abs() <= 1e-12 * want.abs() + 1e-14,
            "Y_{l}^{m}({th},{ph}) = {got}, want {want}"
        );
    }
}

#[test]
fn addition_theorem_to_l_200() {
    for l in [0u32, 1, 7, 50, 200] {
        for &th in &[0.0, 0.01, 0.7, 1.2, 2.9, PI] {
            let ph = 0.37;
            let sum: f64 = (-(l as i32)..=(l as i32))
                .map(|m| real_spherical_harmonic(l, m, th, ph).powi(2))
                .sum();
            let want = (2.0 * f64::from(l) + 1.0) / (4.0 * PI);
            // 2l+1 squares of relative error ~√l ε each.
            assert!(
                (sum - want).abs() <= 1e-12 * want,
                "l={l} θ={th}: {sum} vs {want}"
            );
        }
    }
}

#[test]
fn orthonormal_by_quadrature() {
    // Gauss–Legendre in cos θ (exact for polynomial P_l^m P_l'^m products of degree ≤ 2n−1 in
    // cos θ after the sin^{2m} factor combines) times the trapezoid rule in φ (exact for
    // trigonometric polynomials of degree < nφ).
    let lmax = 12u32;
    let gl = GaussLegendre::new(lmax as usize + 1).unwrap();
    let nphi = 2 * lmax as usize + 2;
    let mut idx = vec![];
    for l in 0..=lmax {
        for m in -(l as i32)..=(l as i32) {
            idx.push((l, m));
        }
    }
    let mut vals = vec![vec![0.0; gl.len() * nphi]; idx.len()];
    for (a, &(l, m)) in idx.iter().enumerate() {
        for (i, &x) in gl.nodes().iter().enumerate() {
            for j in 0..nphi {
                let ph = 2.0 * PI * j as f64 / nphi as f64;
                vals[a][i * nphi + j] = real_spherical_harmonic(l, m, x.acos(), ph);
            }
        }
    }
    for a in 0..idx.len() {
        for b in 0..=a {
            let mut s = 0.0;
            for (i, w) in gl.weights().iter().enumerate() {
                for j in 0..nphi {
                    s += w * vals[a][i * nphi + j] * vals[b][i * nphi + j];
                }
            }
            s *= 2.0 * PI / nphi as f64;
            let want = if a == b { 1.0 } else { 0.0 };
            assert!(
                (s - want).abs() < 1e-13,
                "<{:?},{:?}> = {s}",
                idx[a],
                idx[b]
            );
        }
    }
}

#[test]
fn out_of_range_and_nan() {
    assert_eq!(real_spherical_harmonic(2, 3, 0.4, 0.1), 0.0);
    assert_eq!(real_spherical_harmonic(2, -3, 0.4, 0.1), 0.0);
    assert!(real_spherical_harmonic(2, 1, f64::NAN, 0.1).is_nan());
}
