//! Derivatives, symmetries and bookkeeping of the model.

use super::{perturbed, small_ball};
use elastocap_springs::{
    BendingReference, Conventions, Material, Model, Objective, SpringConstant, SurfaceModel,
    SurfaceStiffness,
};
use proptest::prelude::*;

fn all_conventions() -> Vec<Conventions> {
    let mut v = Vec::new();
    for spring_constant in [SpringConstant::Uniform, SpringConstant::RestLengthSquared] {
        for surface_stiffness in [
            SurfaceStiffness::PreStressedRestLength,
            SurfaceStiffness::UndeformedLength,
        ] {
            for surface_model in [SurfaceModel::PreStressed, SurfaceModel::AreaTension] {
                for bending_reference in [BendingReference::Flat, BendingReference::Rest] {
                    v.push(Conventions {
                        spring_constant,
                        surface_stiffness,
                        surface_model,
                        bending_reference,
                    });
                }
            }
        }
    }
    v
}

/// Max relative mismatch of the gradient against central differences of the energy, and of
/// H·v against central differences of the gradient along a random v.
fn mismatch(model: &Model, x: &[f64], seed: u64) -> (f64, f64) {
    let n = x.len();
    let mut g = vec![0.0; n];
    model.gradient(x, &mut g);
    let gmax = g.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let h = 1e-6;
    let mut eg = 0.0f64;
    // A sample of 40 coordinates (all of them would be slow and add nothing).
    for k in (0..n).step_by((n / 40).max(1)) {
        let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
        xp[k] += h;
        xm[k] -= h;
        let fd = (model.energy(&xp) - model.energy(&xm)) / (2.0 * h);
        eg = eg.max((fd - g[k]).abs() / gmax);
    }
    let v = perturbed(&vec![0.0; n], 1.0, seed);
    let pat = model.hessian_pattern();
    let mut vals = vec![0.0; pat.nnz()];
    model.hessian_values(x, &mut vals);
    let mut hv = vec![0.0; n];
    pat.mul_vec(&vals, &v, &mut hv);
    let (mut gp, mut gm) = (vec![0.0; n], vec![0.0; n]);
    let xp: Vec<f64> = x.iter().zip(&v).map(|(a, b)| a + h * b).collect();
    let xm: Vec<f64> = x.iter().zip(&v).map(|(a, b)| a - h * b).collect();
    model.gradient(&xp, &mut gp);
    model.gradient(&xm, &mut gm);
    let hmax = hv.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let eh = (0..n)
        .map(|k| ((gp[k] - gm[k]) / (2.0 * h) - hv[k]).abs() / hmax)
        .fold(0.0f64, f64::max);
    (eg, eh)
}

#[test]
fn gradient_and_hessian_match_central_differences_for_every_convention() {
    let mesh = small_ball(3);
    for (k, c) in all_conventions().into_iter().enumerate() {
        let m = Model::new(
            &mesh,
            Material {
                k_m: 0.013,
                alpha_m: 0.4,
                kappa_m: 2.5,
                b_m: 50.0,
            },
            c,
            0.7,
        )
        .unwrap();
        let x = perturbed(m.rest_positions(), 0.03, k as u64);
        let (eg, eh) = mismatch(&m, &x, 100 + k as u64);
        // Central differences at h = 1e-6: truncation ~h² and round-off ~ε|F|/h ≈ 1e-9.
        assert!(
            eg < 1e-6 && eh < 1e-6,
            "{c:?}: gradient {eg:e}, Hessian {eh:e}"
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]
    #[test]
    fn derivatives_on_random_perturbed_meshes(
        seed in 0u64..1000,
        amp in 0.0f64..0.08,
        alpha in 0.0f64..1.0,
        lambda_m in 0.3f64..1.2,
    ) {
        let mesh = small_ball(seed % 7);
        let m = Model::new(
            &mesh,
            Material { k_m: 0.013, alpha_m: alpha, kappa_m: 1.0, b_m: 1e3 },
            Conventions { spring_constant: SpringConstant::RestLengthSquared, ..Default::default() },
            lambda_m,
        ).unwrap();
        let x = perturbed(m.rest_positions(), amp, seed);
        let (eg, eh) = mismatch(&m, &x, seed + 1);
        prop_assert!(eg < 1e-6 && eh < 1e-6, "gradient {:e}, Hessian {:e}", eg, eh);
    }
}

fn rotate(x: &[f64], axis: [f64; 3], angle: f64, shift: [f64; 3]) -> Vec<f64> {
    let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    let k = [axis[0] / n, axis[1] / n, axis[2] / n];
    let (s, c) = angle.sin_cos();
    x.chunks(3)
        .flat_map(|p| {
            let kxp = [
                k[1] * p[2] - k[2] * p[1],
                k[2] * p[0] - k[0] * p[2],
                k[0] * p[1] - k[1] * p[0],
            ];
            let kdp = k[0] * p[0] + k[1] * p[1] + k[2] * p[2];
            (0..3)
                .map(|i| p[i] * c + kxp[i] * s + k[i] * kdp * (1.0 - c) + shift[i])
                .collect::<Vec<_>>()
        })
        .collect()
}

#[test]
fn energy_is_invariant_under_rigid_motions_and_the_hessian_has_six_zero_modes() {
    let mesh = small_ball(5);
    let m = Model::new(&mesh, Material::paper(0.4), Conventions::default(), 0.6).unwrap();
    let x = perturbed(m.rest_positions(), 0.04, 9);
    let e0 = m.energy(&x);
    let y = rotate(&x, [0.3, -1.0, 0.5], 1.1, [0.4, -2.0, 7.0]);
    assert!(
        (m.energy(&y) - e0).abs() < 1e-12 * e0.abs(),
        "{} {}",
        m.energy(&y),
        e0
    );
    // H t = 0 for each translation t; H (ω × x) = ω × g for each rotation (zero at equilibria).
    let n = x.len();
    let mut g = vec![0.0; n];
    m.gradient(&x, &mut g);
    let pat = m.hessian_pattern();
    let mut vals = vec![0.0; pat.nnz()];
    m.hessian_values(&x, &mut vals);
    let hscale = vals.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let mut hv = vec![0.0; n];
    for d in 0..3 {
        let t: Vec<f64> = (0..n).map(|k| if k % 3 == d { 1.0 } else { 0.0 }).collect();
        pat.mul_vec(&vals, &t, &mut hv);
        let r = hv.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        assert!(r < 1e-10 * hscale, "translation {d}: {r:e}");
        let mut w = [0.0; 3];
        w[d] = 1.0;
        let rot: Vec<f64> = x
            .chunks(3)
            .flat_map(|p| {
                [
                    w[1] * p[2] - w[2] * p[1],
                    w[2] * p[0] - w[0] * p[2],
                    w[0] * p[1] - w[1] * p[0],
                ]
            })
            .collect();
        pat.mul_vec(&vals, &rot, &mut hv);
        let wg: Vec<f64> = g
            .chunks(3)
            .flat_map(|p| {
                [
                    w[1] * p[2] - w[2] * p[1],
                    w[2] * p[0] - w[0] * p[2],
                    w[0] * p[1] - w[1] * p[0],
                ]
            })
            .collect();
        let r = hv
            .iter()
            .zip(&wg)
            .fold(0.0f64, |a, (u, v)| a.max((u - v).abs()));
        assert!(r < 1e-9 * hscale, "rotation {d}: {r:e}");
    }
}

#[test]
fn the_passive_ball_without_bending_is_force_free_at_rest() {
    let mesh = small_ball(2);
    for c in all_conventions() {
        let m = Model::new(
            &mesh,
            Material {
                kappa_m: 0.0,
                ..Material::paper(0.3)
            },
            c,
            1.0,
        )
        .unwrap();
        let mut g = vec![0.0; m.dim()];
        m.gradient(m.rest_positions(), &mut g);
        let gi = g.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        assert!(gi < 1e-14, "{c:?}: |g| = {gi:e}");
    }
    // With the flat bending reference the faceted rest mesh is not bending-free; with the rest
    // reference it is.
    let flat = Model::new(&mesh, Material::paper(0.3), Conventions::default(), 1.0).unwrap();
    let rest = Model::new(
        &mesh,
        Material::paper(0.3),
        Conventions {
            bending_reference: BendingReference::Rest,
            ..Default::default()
        },
        1.0,
    )
    .unwrap();
    let force = |m: &Model| {
        let mut g = vec![0.0; m.dim()];
        m.gradient(m.rest_positions(), &mut g);
        g.iter().fold(0.0f64, |a, v| a.max(v.abs()))
    };
    assert!(force(&flat) > 1e-2);
    assert!(force(&rest) < 1e-13);
}

#[test]
fn a_model_holds_only_the_terms_its_parameters_name() {
    let mesh = small_ball(1);
    let bare = Model::new(
        &mesh,
        Material {
            k_m: 0.013,
            alpha_m: 0.0,
            kappa_m: 0.0,
            b_m: 0.0,
        },
        Conventions::default(),
        0.9,
    )
    .unwrap();
    assert_eq!(bare.terms(), vec!["bulk_springs", "surface_springs"]);
    assert!(!bare.has_mooney_rivlin());
    let e = bare.term_energies(bare.rest_positions()).unwrap();
    assert!(e.bending.is_none() && e.volume.is_none() && e.area_tension.is_none());
    let full = Model::new(
        &mesh,
        Material::paper(0.4),
        Conventions {
            surface_model: SurfaceModel::AreaTension,
            ..Default::default()
        },
        0.9,
    )
    .unwrap();
    assert_eq!(
        full.terms(),
        vec![
            "bulk_springs",
            "surface_springs",
            "area_tension",
            "bending",
            "volume"
        ]
    );
    assert!(full.has_mooney_rivlin());
    // The full model's pattern is larger: bending couples second neighbours.
    assert!(full.hessian_pattern().nnz() > bare.hessian_pattern().nnz());
}

#[test]
fn cell_energies_sum_to_the_total() {
    let mesh = small_ball(4);
    let m = Model::new(&mesh, Material::paper(0.4), Conventions::default(), 0.7).unwrap();
    let x = perturbed(m.rest_positions(), 0.02, 3);
    let cells = m.cell_energies(&x).unwrap();
    let total: f64 = cells.iter().sum();
    let e = m.energy(&x);
    assert!((total - e).abs() < 1e-12 * e.abs(), "{total} vs {e}");
    assert_eq!(cells.len(), mesh.tets.len());
}

#[test]
fn an_inverted_tetrahedron_is_detected_not_hidden() {
    let mesh = small_ball(6);
    let m = Model::new(&mesh, Material::paper(0.0), Conventions::default(), 1.0).unwrap();
    assert!(m.inverted_cells(m.rest_positions()).unwrap().is_empty());
    // Push an interior vertex of one cell through its opposite face.
    let topo = m.topology();
    let t = (0..mesh.tets.len())
        .find(|&t| mesh.tets[t].iter().all(|&v| !topo.vertex_on_surface[v]))
        .unwrap_or(0);
    let [a, b, c, d] = mesh.tets[t];
    let mut x = m.rest_positions().to_vec();
    let centroid: Vec<f64> = (0..3)
        .map(|k| (x[3 * b + k] + x[3 * c + k] + x[3 * d + k]) / 3.0)
        .collect();
    for k in 0..3 {
        x[3 * a + k] = 2.0 * centroid[k] - x[3 * a + k];
    }
    let inv = m.inverted_cells(&x).unwrap();
    assert!(inv.contains(&t), "{inv:?}");
    // The signed penalty sees the inversion: (V − V⁰)² = (2V⁰)² for the mirrored cell.
    let v = m.cell_volumes(&x).unwrap()[t];
    let v0 = m.cell_volumes(m.rest_positions()).unwrap()[t];
    assert!((v + v0).abs() < 1e-12 * v0.abs());
}

#[test]
fn invalid_parameters_are_typed_errors() {
    let mesh = small_ball(1);
    for (mat, lm) in [
        (
            Material {
                k_m: 0.0,
                ..Material::paper(0.0)
            },
            1.0,
        ),
        (
            Material {
                k_m: f64::NAN,
                ..Material::paper(0.0)
            },
            1.0,
        ),
        (Material::paper(1.5), 1.0),
        (
            Material {
                kappa_m: -1.0,
                ..Material::paper(0.0)
            },
            1.0,
        ),
        (
            Material {
                b_m: f64::INFINITY,
                ..Material::paper(0.0)
            },
            1.0,
        ),
        (Material::paper(0.0), 0.0),
        (Material::paper(0.0), f64::NAN),
    ] {
        let e = Model::new(&mesh, mat, Conventions::default(), lm).unwrap_err();
        assert!(e.to_string().contains("invalid parameter"), "{e}");
    }
    let m = Model::new(&mesh, Material::paper(0.0), Conventions::default(), 1.0).unwrap();
    assert!(m.term_energies(&[0.0; 5]).is_err());
}
