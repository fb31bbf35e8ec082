use super::harmonics::{unit, ylm_at};
use super::*;
use crate::{Conventions, Material, Model, SpringConstant};
use elastocap_mesh::vec3::dot as dot3;
use nalgebra::DMatrix;
use nalgebra::DVector;

fn conventions() -> Conventions {
    Conventions {
        spring_constant: SpringConstant::RestLengthSquared,
        ..Default::default()
    }
}

/// The coarse ball (edge 0.45) relaxed at λ_m with the paper's parameters.
fn relaxed(lambda_m: f64, kappa_m: f64) -> (Model, Vec<f64>) {
    let mesh = elastocap_mesh::ball(1.0, 0.45, 3).unwrap();
    let material = Material {
        kappa_m,
        ..Material::paper(0.4)
    };
    let model = Model::new(&mesh, material, conventions(), lambda_m).unwrap();
    let mut x = model.rest_positions().to_vec();
    let opts = NewtonOptions {
        gradient_tol: 1e-11,
        fixed: model.gauge_dofs(&x).unwrap(),
        lowest_eigenvalue: false,
        ..Default::default()
    };
    let rep = Newton::new(&model, opts)
        .unwrap()
        .minimize(&model, &mut x)
        .unwrap();
    assert!(rep.converged, "{rep:?}");
    (model, x)
}

fn dense_hessian(model: &Model, x: &[f64]) -> DMatrix<f64> {
    let p = model.hessian_pattern();
    let mut v = vec![0.0; p.nnz()];
    model.hessian_values(x, &mut v);
    DMatrix::from_fn(p.n, p.n, |i, j| p.find(i, j).map_or(0.0, |k| v[k]))
}

#[test]
fn eigenpairs_match_a_dense_solver_without_the_rigid_modes() {
    let (model, x) = relaxed(0.7, 2.5);
    let n = model.dim();
    let opts = SpectrumOptions {
        count: 12,
        ..Default::default()
    };
    let mut spec = Spectrum::new(&model, opts).unwrap();
    let e = spec.compute(&model, &x).unwrap();
    eprintln!(
        "n = {n}: λ = {:?}, residuals {:?}, basis {}, solves {}, shift {:e}",
        e.values, e.residuals, e.basis, e.solves, e.shift
    );
    assert!(e.converged);
    assert_eq!(e.values.len(), 12);
    let h = dense_hessian(&model, &x);
    let scale = (0..n).map(|i| h[(i, i)].abs()).fold(0.0, f64::max);
    // ‖Hv − λv‖ small, recomputed here with the dense H; orthonormal; ⊥ rigid modes.
    let q = rigid_modes(&x).unwrap();
    for (i, (lam, v)) in e.values.iter().zip(&e.vectors).enumerate() {
        let hv = &h * DVector::from_column_slice(v);
        let r: f64 = hv
            .iter()
            .zip(v)
            .map(|(a, b)| (a - lam * b).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(
            r <= 1e-9 * scale,
            "residual {r} of pair {i} (scale {scale})"
        );
        for (j, w) in e.vectors.iter().enumerate() {
            let d = dot(v, w) - f64::from(u8::from(i == j));
            assert!(d.abs() <= 1e-10, "v{i}·v{j} off by {d}");
        }
        for r in &q {
            assert!(dot(v, r).abs() <= 1e-10, "a rigid component in pair {i}");
        }
    }
    // Dense reference: six (numerically) zero eigenvalues, the rigid motions, then ours.
    let eig = SymmetricEigen::new(h);
    let mut all: Vec<f64> = eig.eigenvalues.iter().copied().collect();
    all.sort_by(f64::total_cmp);
    eprintln!("dense lowest 8: {:?}", &all[..8]);
    for z in &all[..6] {
        assert!(z.abs() <= 1e-8 * scale, "rigid eigenvalue {z}");
    }
    assert!(all[6] > 1e-4, "the state is stable: {}", all[6]);
    for (i, lam) in e.values.iter().enumerate() {
        let d = all[6 + i];
        assert!(
            (lam - d).abs() <= 1e-9 * d.abs().max(1e-3),
            "λ_{i}: Lanczos {lam} dense {d}"
        );
    }
    // The same spectrum again from the same analysis (no state carried over).
    let again = spec.compute(&model, &x).unwrap();
    assert_eq!(again.values, e.values);
}

#[test]
fn rigid_modes_are_orthonormal_null_vectors_at_equilibrium() {
    let (model, x) = relaxed(0.8, 2.5);
    let q = rigid_modes(&x).unwrap();
    assert_eq!(q.len(), 6);
    let p = model.hessian_pattern();
    let mut hv = vec![0.0; p.nnz()];
    model.hessian_values(&x, &mut hv);
    let scale = hv.iter().fold(0.0f64, |m, a: &f64| m.max(a.abs()));
    for (i, a) in q.iter().enumerate() {
        for (j, b) in q.iter().enumerate() {
            let d = dot(a, b) - f64::from(u8::from(i == j));
            assert!(d.abs() <= 1e-13);
        }
        let mut y = vec![0.0; x.len()];
        p.mul_vec(&hv, a, &mut y);
        assert!(norm2(&y) <= 1e-8 * scale, "H q_{i} = {}", norm2(&y));
    }
    assert!(rigid_modes(&[0.0; 4]).is_err());
    assert!(rigid_modes(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0]).is_err());
}

/// Field u(n) at each boundary vertex of a fine rest mesh, decomposed.
fn decompose(f: impl Fn([f64; 3]) -> [f64; 3]) -> Harmonics {
    let mesh = elastocap_mesh::ball(1.0, 0.3, 2).unwrap();
    let model = Model::new(&mesh, Material::paper(0.0), conventions(), 1.0).unwrap();
    let x = model.rest_positions().to_vec();
    let basis = SurfaceBasis::new(&model, &x, None).unwrap();
    let mut v = vec![0.0; x.len()];
    // Directions from the same area-weighted centroid the basis uses (≈ 0 for the ball).
    let topo = model.topology();
    for &i in &topo.boundary_vertices {
        let n = unit([x[3 * i], x[3 * i + 1], x[3 * i + 2]]);
        let u = f(n);
        v[3 * i..3 * i + 3].copy_from_slice(&u);
    }
    let h = basis.project(&v).unwrap();
    eprintln!(
        "l_max {}: dominant {} fraction {:.12} unresolved {:.2e}",
        basis.l_max(),
        h.dominant_l,
        h.fraction,
        h.unresolved
    );
    h
}

fn tangential(g: [f64; 3], n: [f64; 3]) -> [f64; 3] {
    let a = dot3(g, n);
    [g[0] - a * n[0], g[1] - a * n[1], g[2] - a * n[2]]
}

#[test]
fn analytic_harmonic_fields_project_onto_their_l() {
    // The centroid of the rest mesh's surface is not exactly 0, so the fields built on the
    // directions from 0 are only nearly in the span: fractions to ~1e-4.
    for m in -2..=2 {
        let h = decompose(|n| {
            let y = ylm_at(2, m, n);
            [y * n[0], y * n[1], y * n[2]]
        });
        assert_eq!(h.dominant_l, 2);
        assert!(h.fraction > 0.999, "radial Y_2{m}: {}", h.fraction);
        assert!(h.by_l[2].radial > 0.999);
    }
    for m in [-3, 0, 2] {
        let h = decompose(|n| {
            let y = ylm_at(3, m, n);
            [y * n[0], y * n[1], y * n[2]]
        });
        assert_eq!(h.dominant_l, 3);
        assert!(h.fraction > 0.999, "radial Y_3{m}: {}", h.fraction);
    }
    // ∇_S z² (l = 2, spheroidal) and n × ∇_S z² (l = 2, toroidal): exact gradients.
    let grad_z2 = |n: [f64; 3]| tangential([0.0, 0.0, 2.0 * n[2]], n);
    let h = decompose(grad_z2);
    assert_eq!(h.dominant_l, 2);
    assert!(h.by_l[2].spheroidal > 0.999, "{:?}", h.by_l[2]);
    let h = decompose(|n| cross(n, grad_z2(n)));
    assert_eq!(h.dominant_l, 2);
    assert!(h.by_l[2].toroidal > 0.999, "{:?}", h.by_l[2]);
    // ∇_S(xyz), a cubic harmonic: l = 3 spheroidal.
    let h = decompose(|n| tangential([n[1] * n[2], n[0] * n[2], n[0] * n[1]], n));
    assert_eq!(h.dominant_l, 3);
    assert!(h.by_l[3].spheroidal > 0.999, "{:?}", h.by_l[3]);
    // A rigid rotation ω × n is toroidal l = 1; a translation is l = 1 radial + spheroidal.
    let h = decompose(|n| cross([0.3, -0.2, 1.0], n));
    assert_eq!(h.dominant_l, 1);
    assert!(h.by_l[1].toroidal > 0.999, "{:?}", h.by_l[1]);
    let h = decompose(|_| [0.0, 1.0, 0.0]);
    assert_eq!(h.dominant_l, 1);
    assert!(h.fraction > 0.999);
    assert!(
        (h.by_l[1].radial - 1.0 / 3.0).abs() < 0.01,
        "{:?}",
        h.by_l[1]
    );
}

#[test]
fn surface_gradient_of_y20_matches_the_closed_form() {
    // Y_20 = √(5/16π)(3z² − 1): ∇_S Y_20 = √(5/16π) 6z (ẑ − z n).
    let c = (5.0 / (16.0 * std::f64::consts::PI)).sqrt();
    for n in [[0.6, 0.0, 0.8], [0.0, 0.0, 1.0], [0.36, 0.48, -0.8]] {
        let (y, g) = ylm_and_gradient(2, 0, n);
        assert!((y - c * (3.0 * n[2] * n[2] - 1.0)).abs() < 1e-14);
        let e = tangential([0.0, 0.0, 6.0 * c * n[2]], n);
        for k in 0..3 {
            assert!((g[k] - e[k]).abs() < 1e-8, "{n:?}: {g:?} vs {e:?}");
        }
    }
}

#[test]
fn the_modes_of_the_relaxed_ball_have_an_l() {
    let (model, x) = relaxed(1.0, 2.5);
    let mut spec = Spectrum::new(&model, SpectrumOptions::default()).unwrap();
    let e = spec.compute(&model, &x).unwrap();
    let basis = SurfaceBasis::new(&model, &x, None).unwrap();
    let hs: Vec<Harmonics> = e
        .vectors
        .iter()
        .map(|v| basis.project(v).unwrap())
        .collect();
    for (lam, h) in e.values.iter().zip(&hs) {
        eprintln!("λ = {lam:.6e}: l = {} ({:.3})", h.dominant_l, h.fraction);
        assert!(h.fraction > 0.0 && h.fraction <= 1.0 + 1e-12);
        assert!(h.unresolved >= 0.0);
    }
    // Rigid modes are gone, so no mode is a rigid l = 1 motion.
    assert!(e.values[0] > 1e-4);
}

#[test]
fn bad_input_is_a_typed_error() {
    let (model, x) = relaxed(1.0, 0.0);
    let bad = |o: SpectrumOptions| Spectrum::new(&model, o).err();
    assert!(matches!(
        bad(SpectrumOptions {
            count: 0,
            ..Default::default()
        }),
        Some(Error::InvalidParameter { name: "count", .. })
    ));
    assert!(matches!(
        bad(SpectrumOptions {
            tol: f64::NAN,
            ..Default::default()
        }),
        Some(Error::InvalidParameter { name: "tol", .. })
    ));
    assert!(matches!(
        bad(SpectrumOptions {
            max_basis: 3,
            ..Default::default()
        }),
        Some(Error::InvalidParameter {
            name: "max_basis",
            ..
        })
    ));
    let mut spec = Spectrum::new(&model, SpectrumOptions::default()).unwrap();
    assert!(spec.compute(&model, &x[..6]).is_err());
    let mut y = x.clone();
    y[0] = f64::NAN;
    assert!(spec.compute(&model, &y).is_err());
    assert!(SurfaceBasis::new(&model, &y, None).is_err());
    assert!(SurfaceBasis::new(&model, &x, Some(21)).is_err());
    // Too many harmonics for the coarse ball's boundary.
    assert!(matches!(
        SurfaceBasis::new(&model, &x, Some(12)),
        Err(Error::Fit { .. })
    ));
    let basis = SurfaceBasis::new(&model, &x, None).unwrap();
    assert!(basis.project(&vec![0.0; x.len()]).is_err());
    assert!(basis.project(&[1.0; 3]).is_err());
    assert!(predicted_threshold_gamma(2, 0.0, 1.0, 1.0).is_err());
    assert!(predicted_threshold_gamma(1, 1.0, 1.0, 1.0).is_err());
    assert!(effective_kappa(2, 1.0, -1.0, 1.0).is_err());
    assert!(effective_mu(f64::NAN, 1.0, 1.0).is_err());
}

#[test]
fn the_threshold_helpers_invert_each_other() {
    // A linear l = 2 stiffness K(γ) = s (γ − μRΓ_c + 6κ/R²): its zero is the predicted
    // threshold, K(0) without κ gives μ back and the κ shift gives κ back.
    let (mu, kappa, r, s) = (2.6, 0.7, 1.1, 0.004);
    let k = |g: f64, kap: f64| s * (g - mu * r * (-0.95) + 6.0 * kap / (r * r));
    let gc = predicted_threshold_gamma(2, mu, kappa, r).unwrap();
    assert!(k(gc, kappa).abs() < 1e-15);
    assert!((effective_mu(k(0.0, 0.0), s, r).unwrap() - mu).abs() < 1e-13);
    let dk = k(0.0, kappa) - k(0.0, 0.0);
    assert!((effective_kappa(2, dk, s, r).unwrap() - kappa).abs() < 1e-13);
}

/// `v` rotated by the rotation `r` (row-major 3×3), vertex by vertex.
fn rotate(r: [[f64; 3]; 3], v: &[f64]) -> Vec<f64> {
    v.chunks(3)
        .flat_map(|p| (0..3).map(move |i| (0..3).map(|j| r[i][j] * p[j]).sum::<f64>()))
        .collect()
}

/// The static response agrees with the spectral sum Σ (Fᵀv_k)²/λ_k over the non-rigid
/// eigenpairs of the dense full Hessian (an independent path: no gauge dofs, no sparse factor).
#[test]
fn radial_stiffness_matches_the_dense_spectral_sum() {
    let (model, x) = relaxed(0.7, 2.5);
    let h = dense_hessian(&model, &x);
    let eig = nalgebra::SymmetricEigen::new(h);
    let top = eig.eigenvalues.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let q = rigid_modes(&x).unwrap();
    let bw = super::harmonics::boundary_weights(&model, &x).unwrap();
    for l in [2u32, 3] {
        let k = radial_stiffness(&model, &x, l).unwrap();
        assert_eq!(k.per_m.len(), 2 * l as usize + 1);
        for (im, m) in (-(l as i32)..=(l as i32)).enumerate() {
            let mut f = vec![0.0; x.len()];
            let mut norm_t = 0.0;
            for (&v, n) in bw.vertices.iter().zip(&bw.dirs) {
                let y = ylm_at(l, m, *n);
                norm_t += bw.w[v] * y * y;
                for c in 0..3 {
                    f[3 * v + c] = bw.w[v] * y * n[c];
                }
            }
            for u in &q {
                let a = super::dot(&f, u);
                super::axpy(-a, u, &mut f);
            }
            let fv = DVector::from_vec(f);
            let mut work = 0.0;
            for (kk, &lam) in eig.eigenvalues.iter().enumerate() {
                let v = eig.eigenvectors.column(kk);
                let c = v.dot(&fv);
                // The six rigid modes (|λ| ~ round-off) carry none of the equilibrated load.
                if lam.abs() > 1e-9 * top {
                    work += c * c / lam;
                } else {
                    assert!(c.abs() < 1e-9 * fv.norm(), "load on a rigid mode: {c:e}");
                }
            }
            let want = norm_t / work;
            let got = k.per_m[im];
            assert!(
                (got - want).abs() <= 1e-7 * want,
                "l = {l}, m = {m}: {got} against {want}"
            );
        }
        let total: f64 = k.per_m.iter().map(|v| 1.0 / v).sum::<f64>();
        assert!(k.mean > 0.0 && total > 0.0);
    }
}

/// The m-averaged stiffness does not depend on how the ball is turned against the harmonics'
/// axes (the per-m values do), and bending stiffens the higher l more.
#[test]
fn radial_stiffness_is_rotation_invariant_and_bending_stiffens_high_l() {
    // κ_m = 0 at λ_m = 1: the rest mesh is the equilibrium, and so is any rotation of it.
    let mesh = elastocap_mesh::ball(1.0, 0.45, 3).unwrap();
    let flat = Material {
        kappa_m: 0.0,
        ..Material::paper(0.4)
    };
    let model = Model::new(&mesh, flat, conventions(), 1.0).unwrap();
    let x = model.rest_positions().to_vec();
    let (c, s) = (0.6f64, 0.8f64);
    let (c2, s2) = (0.28f64, 0.96f64);
    // A rotation about z followed by one about x.
    let rz = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]];
    let rx = [[1.0, 0.0, 0.0], [0.0, c2, -s2], [0.0, s2, c2]];
    let xr = rotate(rx, &rotate(rz, &x));
    let a = radial_stiffnesses(&model, &x, &[2, 3]).unwrap();
    let b = radial_stiffnesses(&model, &xr, &[2, 3]).unwrap();
    for (ka, kb) in a.iter().zip(&b) {
        assert!(
            (ka.mean - kb.mean).abs() <= 1e-9 * ka.mean,
            "l = {}: {} against {}",
            ka.l,
            ka.mean,
            kb.mean
        );
        let spread = ka
            .per_m
            .iter()
            .zip(&kb.per_m)
            .map(|(p, q)| (p - q).abs() / p)
            .fold(0.0, f64::max);
        assert!(spread > 1e-6, "per-m values should see the rotation");
    }
    let (bent_model, bent_x) = relaxed(1.0, 2.5);
    let bent = radial_stiffnesses(&bent_model, &bent_x, &[2, 3]).unwrap();
    // ΔK_l grows with l(l + 1)(l − 1)(l + 2): 24 for l = 2, 120 for l = 3.
    let d2 = bent[0].mean - a[0].mean;
    let d3 = bent[1].mean - a[1].mean;
    assert!(d2 > 0.0 && d3 > 2.0 * d2, "ΔK_2 {d2}, ΔK_3 {d3}");
}

#[test]
fn radial_stiffness_refuses_bad_input_and_unstable_states() {
    let (model, x) = relaxed(1.0, 2.5);
    assert!(matches!(
        radial_stiffness(&model, &x, 0),
        Err(Error::InvalidParameter { name: "l", .. })
    ));
    assert!(matches!(
        radial_stiffness(&model, &x, 21),
        Err(Error::InvalidParameter { name: "l", .. })
    ));
    assert!(radial_stiffnesses(&model, &x, &[]).is_err());
    assert!(radial_stiffness(&model, &x[1..], 2).is_err());
    let mut bad = x.clone();
    bad[4] = f64::NAN;
    assert!(radial_stiffness(&model, &bad, 2).is_err());
    // The unrelaxed rest mesh under the flat bending reference is not a stable state.
    let r = radial_stiffness(&model, model.rest_positions(), 2);
    assert!(matches!(r, Err(Error::InvalidInput { .. })), "{r:?}");
}

/// Bending moves the static threshold out, by about 6κ_eff (the K_2 stiffening over its slope);
/// without bending it sits near Eq. DispersionSphere's −19/20 μ (within the network's 20 %
/// steeper tension slope); a relaxation that cannot converge is an error, not a number.
#[test]
fn static_l2_threshold_orders_with_bending_and_reports_failures() {
    let mesh = elastocap_mesh::ball(1.0, 0.45, 3).unwrap();
    let mat = |kappa_m: f64| Material {
        kappa_m,
        ..Material::paper(0.4)
    };
    let flat = static_l2_threshold(&mesh, mat(0.0), conventions(), 1e-10).unwrap();
    let bent = static_l2_threshold(&mesh, mat(2.5), conventions(), 1e-10).unwrap();
    assert!(flat < 0.0 && bent < 1.5 * flat, "{flat} {bent}");
    // μ of this coarse ball from its own K_2 without bending: the threshold over −19/20 μ.
    let model = Model::new(&mesh, mat(0.0), conventions(), 1.0).unwrap();
    let k2 = radial_stiffness(&model, model.rest_positions(), 2)
        .unwrap()
        .mean;
    let mu = k2 / 3.8;
    let ratio = flat / (-0.95 * mu);
    assert!(
        ratio > 0.7 && ratio < 1.0,
        "threshold / (−19/20 μ) = {ratio}"
    );
    assert!(static_l2_threshold(&mesh, mat(2.5), conventions(), 1e-300).is_err());
}
