//! The paper's map from microscopic spring parameters to continuum ones (Methods, "Microscopic
//! Model", Eqs. lambdamtogamma, kappamtokappa, DimensionalAnalysis), checked by direct summation
//! over spring lattices. These land ahead of the spring-mesh simulator so that
//! `docs/paper-corrections.md` rests on a test.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // a failed unwrap is a failed test

use std::f64::consts::PI;

/// Energy of one neo-Hookean spring (α_m = 0 in Eq. MicroscopicEnergySpring) at extension λ.
fn spring(k_m: f64, lambda: f64) -> f64 {
    0.5 * k_m * (2.0 / lambda + lambda * lambda)
}

/// Energy and area of an n × n periodic patch of the triangular lattice with rest edge `a`,
/// every spring at extension `lambda` (bonds counted once: (i+1, j), (i, j+1), (i+1, j−1)).
fn triangular_patch(n: usize, k_m: f64, a: f64, lambda: f64) -> (f64, f64) {
    let a1 = [lambda * a, 0.0];
    let a2 = [0.5 * lambda * a, 0.5 * 3f64.sqrt() * lambda * a];
    let mut energy = 0.0;
    for _i in 0..n {
        for _j in 0..n {
            for d in [[1.0, 0.0], [0.0, 1.0], [1.0, -1.0]] {
                let v = [d[0] * a1[0] + d[1] * a2[0], d[0] * a1[1] + d[1] * a2[1]];
                let len = (v[0] * v[0] + v[1] * v[1]).sqrt();
                energy += spring(k_m, len / a);
            }
        }
    }
    let area = (n * n) as f64 * (a1[0] * a2[1] - a1[1] * a2[0]);
    (energy, area)
}

/// Eq. lambdamtogamma as printed: |γ| = (2√3/a²) k_m (1 + 2/λ_m³).
fn paper_gamma(k_m: f64, a: f64, lambda_m: f64) -> f64 {
    2.0 * 3f64.sqrt() / (a * a) * k_m * (1.0 + 2.0 / lambda_m.powi(3))
}

#[test]
fn eq_lambdamtogamma_is_twice_the_energy_per_area_not_the_surface_stress() {
    let (k_m, a, n) = (0.013, 0.2, 8);
    for lambda_m in [0.6, 0.8, 0.95, 1.0, 1.1] {
        let (e, area) = triangular_patch(n, k_m, a, lambda_m);
        // Energy per *current* area of the prestressed network: the printed value is twice it.
        assert!((paper_gamma(k_m, a, lambda_m) / (e / area) - 2.0).abs() < 1e-12);
        // The surface stress is dE/dA under isotropic stretch of the same network (central
        // difference in λ, h = 1e-5: truncation ~h² ≈ 1e-10 relative).
        let h = 1e-5;
        let (ep, ap) = triangular_patch(n, k_m, a, lambda_m + h);
        let (em, am) = triangular_patch(n, k_m, a, lambda_m - h);
        let stress = (ep - em) / (ap - am);
        let closed = 3f64.sqrt() * k_m / (a * a) * (1.0 - lambda_m.powi(-3));
        assert!(
            (stress - closed).abs() < 1e-8 * (1.0 + closed.abs()),
            "λ_m = {lambda_m}: {stress} vs {closed}"
        );
    }
    // The printed map does not vanish for an unstressed network; the surface stress does.
    assert!(paper_gamma(k_m, a, 1.0) > 0.0);
    let (ep, ap) = triangular_patch(n, k_m, a, 1.0 + 1e-5);
    let (em, am) = triangular_patch(n, k_m, a, 1.0 - 1e-5);
    assert!(((ep - em) / (ap - am)).abs() < 1e-8);
}

/// Eq. DiscreteBending on a closed sphere: Σ(1 − n_α·n_β) over neighbouring triangles. For a
/// regular triangular lattice its continuum limit is 4π/√3 (Boal), the calibration behind
/// Eq. kappamtokappa. An icosphere is not regular (its triangles are distorted by the projection),
/// and its limit sits a few per cent higher: the calibration depends on the mesh.
#[test]
fn discrete_bending_of_an_icosphere_is_close_to_but_above_4pi_over_sqrt3() {
    let sums: Vec<f64> = [3, 4, 5]
        .iter()
        .map(|&level| {
            let (v, f) = icosphere(level);
            closed_surface_bending(&v, &f)
        })
        .collect();
    let boal = 4.0 * PI / 3f64.sqrt();
    // Converged: successive levels agree to 0.1 % (measured 7.5125, 7.5173, 7.5189).
    assert!((sums[2] / sums[1] - 1.0).abs() < 1e-3, "{sums:?}");
    // Above the regular-lattice value by 3.6 % (irregular triangles raise Σθ²), not below.
    let excess = sums[2] / boal - 1.0;
    assert!((0.02..0.05).contains(&excess), "excess {excess}");
}

/// The curvature-dependent part of Eq. DiscreteBending. A regular triangular lattice of edge a
/// wrapped on a cylinder of radius R (one lattice direction around it) stores, per unit area,
/// (√3/4) κ_m / R²: the Helfrich 2κH² with κ = √3κ_m/2 (Seung & Nelson 1988). The naive estimate
/// from centroid-to-centroid rotations alone, κ_m/(2√3 R²), misses the axial tilt of the chord
/// triangles and is 2/3 of it. The sphere total 4πκ_m/√3 (Boal) then needs a Gaussian modulus
/// κ_G = −2κ_m/√3: 8π(√3/2) − 4π(2/√3) = 4π/√3. Eq. kappamtokappa (κ = κ_m/(2√3)) lumps that
/// topological constant (Gauss–Bonnet) into κ: the modulus that resists shape change at fixed
/// topology is three times the printed one, for a regular lattice.
#[test]
fn wrapped_lattice_gives_the_mean_curvature_modulus_sqrt3_kappa_m_over_2() {
    let (kappa_m, a) = (1.0, 1.0);
    for n in [60usize, 120] {
        let r = n as f64 * a / (2.0 * PI);
        let rows = 8;
        let h = 0.5 * 3f64.sqrt() * a;
        // Lattice sites (i, j): x = (i + j/2) a around the circumference, y = j h along the axis.
        let site = |i: i64, j: i64| {
            let x = (i as f64 + 0.5 * j as f64) * a;
            let y = j as f64 * h;
            [r * (x / r).cos(), r * (x / r).sin(), y]
        };
        let normal = |p: [f64; 3], q: [f64; 3], s: [f64; 3]| {
            let (u, w) = (sub(q, p), sub(s, p));
            let c = [
                u[1] * w[2] - u[2] * w[1],
                u[2] * w[0] - u[0] * w[2],
                u[0] * w[1] - u[1] * w[0],
            ];
            let l = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
            [c[0] / l, c[1] / l, c[2] / l]
        };
        let dot = |p: [f64; 3], q: [f64; 3]| p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
        // Per lattice cell (i, j): an "up" triangle U = (i,j),(i+1,j),(i,j+1) and a "down" one
        // D = (i+1,j),(i+1,j+1),(i,j+1). Each cell owns three edges between triangles:
        // U|D (shared edge (i+1,j)–(i,j+1)), D|U(i+1) (edge (i+1,j)–(i+1,j+1)) and D|U(j+1)
        // (edge (i,j+1)–(i+1,j+1)).
        let up = |i: i64, j: i64| normal(site(i, j), site(i + 1, j), site(i, j + 1));
        let down = |i: i64, j: i64| normal(site(i + 1, j), site(i + 1, j + 1), site(i, j + 1));
        let mut sum = 0.0;
        for j in 0..rows {
            for i in 0..n as i64 {
                let d = down(i, j);
                sum += (1.0 - dot(up(i, j), d))
                    + (1.0 - dot(d, up(i + 1, j)))
                    + (1.0 - dot(d, up(i, j + 1)));
            }
        }
        let area = 2.0 * PI * r * rows as f64 * h;
        let per_area = kappa_m * sum / area;
        let lattice = 3f64.sqrt() / 4.0 * kappa_m / (r * r);
        // Chords versus arcs: relative corrections O((a/R)²) ≈ 1 % at n = 60, 0.3 % at n = 120.
        let tol = 3.0 * (a / r).powi(2);
        assert!(
            (per_area / lattice - 1.0).abs() < tol,
            "n = {n}: {per_area} vs {lattice}"
        );
        // With κ = κ_m/(2√3) (Eq. kappamtokappa) the Helfrich cylinder energy 2κH² = κ/(2R²) is
        // a third of what the lattice stores.
        let paper = (kappa_m / (2.0 * 3f64.sqrt())) / (2.0 * r * r);
        assert!((per_area / paper - 3.0).abs() < 3.0 * tol);
    }
}

/// Σ(1 − n_α·n_β) over the edges of a closed triangulated surface.
fn closed_surface_bending(v: &[[f64; 3]], f: &[[usize; 3]]) -> f64 {
    let normal = |t: &[usize; 3]| {
        let [a, b, c] = t.map(|i| v[i]);
        let (u, w) = (sub(b, a), sub(c, a));
        let n = [
            u[1] * w[2] - u[2] * w[1],
            u[2] * w[0] - u[0] * w[2],
            u[0] * w[1] - u[1] * w[0],
        ];
        let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        [n[0] / l, n[1] / l, n[2] / l]
    };
    let mut by_edge = std::collections::HashMap::new();
    for (k, t) in f.iter().enumerate() {
        for e in 0..3 {
            let (p, q) = (t[e], t[(e + 1) % 3]);
            by_edge
                .entry((p.min(q), p.max(q)))
                .or_insert_with(Vec::new)
                .push(k);
        }
    }
    by_edge
        .values()
        .map(|ts| {
            assert_eq!(ts.len(), 2, "closed surface");
            let (n1, n2) = (normal(&f[ts[0]]), normal(&f[ts[1]]));
            1.0 - (n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2])
        })
        .sum()
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Icosahedron subdivided `level` times, vertices projected to the unit sphere.
fn icosphere(level: usize) -> (Vec<[f64; 3]>, Vec<[usize; 3]>) {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let mut v: Vec<[f64; 3]> = [
        [-1.0, t, 0.0],
        [1.0, t, 0.0],
        [-1.0, -t, 0.0],
        [1.0, -t, 0.0],
        [0.0, -1.0, t],
        [0.0, 1.0, t],
        [0.0, -1.0, -t],
        [0.0, 1.0, -t],
        [t, 0.0, -1.0],
        [t, 0.0, 1.0],
        [-t, 0.0, -1.0],
        [-t, 0.0, 1.0],
    ]
    .to_vec();
    let norm = |p: [f64; 3]| {
        let l = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
        [p[0] / l, p[1] / l, p[2] / l]
    };
    for p in v.iter_mut() {
        *p = norm(*p);
    }
    let mut f: Vec<[usize; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..level {
        let mut mid = std::collections::HashMap::new();
        let mut next = Vec::with_capacity(f.len() * 4);
        let mut midpoint = |a: usize, b: usize, v: &mut Vec<[f64; 3]>| -> usize {
            *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                let (p, q) = (v[a], v[b]);
                v.push(norm([p[0] + q[0], p[1] + q[1], p[2] + q[2]]));
                v.len() - 1
            })
        };
        for [a, b, c] in f {
            let ab = midpoint(a, b, &mut v);
            let bc = midpoint(b, c, &mut v);
            let ca = midpoint(c, a, &mut v);
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        f = next;
    }
    (v, f)
}
