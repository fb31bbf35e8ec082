//! Checks behind claims of the paper that no crate test decides (docs/results.md, entries in
//! docs/paper-corrections.md, "Planar half-space").
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // a failed unwrap is a failed test

use elastocap_dispersion::planar::{self, Params};

/// Methods, "Half space": "α_T ≈ q (strictly true in the Rayleigh wave limit q → 0)". The
/// Rayleigh wave has ω = ξ c_T q at small q, so α_T/q = √(1 − ξ²) ≈ 0.2956 there; α_T = q holds
/// at ω = 0, the static threshold, where Eq. Dispersion is exactly −2q²(μ + γq/2 + κq³/2). So
/// the restoring force of the active solid vanishes at q̃ = 2 (κ̃ = 0), not at q̃ = 1 as the main
/// text's shift μ → μ − |γ|q would have it.
#[test]
fn alpha_t_equals_q_only_in_the_static_limit() {
    let xi = planar::rayleigh_xi();
    for par in [Params::passive(0.0), Params::active(0.0)] {
        let c = par.phase_velocity(1e-6).unwrap().re;
        let alpha_over_q = (1.0 - c * c).sqrt();
        assert!(
            (alpha_over_q - (1.0 - xi * xi).sqrt()).abs() < 1e-5,
            "{alpha_over_q}"
        );
        assert!((alpha_over_q - 0.2956).abs() < 1e-4, "{alpha_over_q}");
    }
    // Static limit: the active solid at κ̃ = 0 has ω = 0 (α_T = q) at q̃ = 2, where
    // 1 − q̃/2 = 0; at q̃ = 1, where 1 − q̃ would vanish, the wave is well alive.
    let w2 = planar::omega(2.0, 0.0).unwrap();
    assert!(w2.norm() < 1e-7, "{w2}");
    let alpha_over_q = (1.0 - (w2.norm() / 2.0).powi(2)).sqrt();
    assert!((alpha_over_q - 1.0).abs() < 1e-14);
    let w1 = planar::omega(1.0, 0.0).unwrap();
    assert!(
        (w1.re - 0.759_395_585_480_273_9).abs() < 1e-12 && w1.im == 0.0,
        "{w1}"
    );
    // Just below and above q̃ = 2: stable, then unstable (ω imaginary).
    assert!(planar::omega(1.99, 0.0).unwrap().im == 0.0);
    assert!(planar::omega(2.01, 0.0).unwrap().im > 0.0);
}

type Strain = [[f64; 3]; 3];

fn trace(u: &Strain) -> f64 {
    u[0][0] + u[1][1] + u[2][2]
}

/// Eq. approach1 as printed: B u_ii² + μ(u_ik − δ_ik u_ll)².
fn energy_printed(u: &Strain, b: f64, mu: f64) -> f64 {
    let t = trace(u);
    let mut shear = 0.0;
    for (i, row) in u.iter().enumerate() {
        for (k, &x) in row.iter().enumerate() {
            let d = if i == k { t } else { 0.0 };
            shear += (x - d).powi(2);
        }
    }
    b * t * t + mu * shear
}

/// The standard isotropic energy (Landau & Lifshitz §4): (B/2) u_ll² + μ(u_ik − δ_ik u_ll/3)².
fn energy_standard(u: &Strain, b: f64, mu: f64) -> f64 {
    let t = trace(u);
    let mut shear = 0.0;
    for (i, row) in u.iter().enumerate() {
        for (k, &x) in row.iter().enumerate() {
            let d = if i == k { t / 3.0 } else { 0.0 };
            shear += (x - d).powi(2);
        }
    }
    0.5 * b * t * t + mu * shear
}

/// The stress printed before Eq. BulkAnsatz: σ_ij = B δ_ij u_kk + 2μ(u_ij − δ_ij u_kk/d), d = 3.
fn stress_printed(u: &Strain, b: f64, mu: f64) -> Strain {
    let t = trace(u);
    let mut s = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let d = if i == j { 1.0 } else { 0.0 };
            s[i][j] = b * d * t + 2.0 * mu * (u[i][j] - d * t / 3.0);
        }
    }
    s
}

/// σ_ij = ∂F/∂u_ij by central differences (the energies are quadratic: exact up to rounding).
fn stress_of(f: impl Fn(&Strain) -> f64, u: &Strain) -> Strain {
    let h = 1e-4;
    let mut s = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let (mut p, mut m) = (*u, *u);
            p[i][j] += h;
            m[i][j] -= h;
            s[i][j] = (f(&p) - f(&m)) / (2.0 * h);
        }
    }
    s
}

fn max_diff(a: &Strain, b: &Strain) -> f64 {
    let mut m = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            m = m.max((a[i][j] - b[i][j]).abs());
        }
    }
    m
}

/// Eq. approach1 writes the bulk energy as B u_ii² + μ(u_ik − δ_ik u_ll)². Its stress is not the
/// stress tensor the same Methods section states, σ_ij = Bδ_ij u_kk + 2μ(u_ij − δ_ij u_kk/d): the
/// deviatoric part needs u_ll/3 and the bulk term B/2. With the printed form a pure dilation
/// costs shear energy (12με²). For incompressible strains (u_ll = 0), the case the paper solves,
/// the two agree.
#[test]
fn eq_approach1_needs_the_deviatoric_third_and_half_the_bulk_term() {
    let (b, mu) = (2.7, 1.3);
    let u: Strain = [[0.3, 0.1, -0.2], [0.1, -0.5, 0.4], [-0.2, 0.4, 0.7]];
    let want = stress_printed(&u, b, mu);
    let standard = stress_of(|u| energy_standard(u, b, mu), &u);
    assert!(max_diff(&standard, &want) < 1e-9, "{standard:?}");
    let printed = stress_of(|u| energy_printed(u, b, mu), &u);
    assert!(max_diff(&printed, &want) > 0.1, "{printed:?}");
    // A pure dilation u = εI: no shear energy in the standard form, 12με² in the printed one.
    let e = 0.01;
    let dil: Strain = [[e, 0.0, 0.0], [0.0, e, 0.0], [0.0, 0.0, e]];
    assert!(energy_standard(&dil, 0.0, mu).abs() < 1e-20);
    assert!((energy_printed(&dil, 0.0, mu) - 12.0 * mu * e * e).abs() < 1e-15);
    // Incompressible strain (trace zero): the shear parts agree.
    let v: Strain = [[0.3, 0.1, -0.2], [0.1, -0.5, 0.4], [-0.2, 0.4, 0.2]];
    assert!(trace(&v).abs() < 1e-15);
    assert!((energy_printed(&v, 0.0, mu) - energy_standard(&v, 0.0, mu)).abs() < 1e-15);
}
