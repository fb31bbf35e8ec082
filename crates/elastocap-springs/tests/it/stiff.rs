//! Stiff and extreme cases: B_m up to 10⁷ against k_m = 0.013, no and strong bending, a mesh
//! with slivers, an inverted tetrahedron.

use super::{perturbed, small_ball};
use elastocap_mesh::{MeshOptions, Solid, mesh_solid_with};
use elastocap_springs::solve::{Newton, NewtonOptions};
use elastocap_springs::{Conventions, Material, Model, SpringConstant};

fn r2() -> Conventions {
    Conventions {
        spring_constant: SpringConstant::RestLengthSquared,
        ..Default::default()
    }
}

/// Relaxes the model from its rest state at tolerance `tol`; returns (converged, |ΔV/V|, x).
fn relax(model: &Model, tol: f64) -> (bool, f64, Vec<f64>) {
    let mut x = model.rest_positions().to_vec();
    let fixed = model.gauge_dofs(&x).unwrap();
    let mut n = Newton::new(
        model,
        NewtonOptions {
            gradient_tol: tol,
            fixed,
            ..Default::default()
        },
    )
    .unwrap();
    let rep = n.minimize(model, &mut x).unwrap();
    (rep.converged, model.volume_change(&x).unwrap().abs(), x)
}

#[test]
fn volume_change_falls_as_b_m_grows_up_to_1e7() {
    let mesh = small_ball(11);
    let mut last = f64::INFINITY;
    let mut changes = Vec::new();
    for b_m in [1e2, 1e3, 1e4, 1e5, 1e6, 1e7] {
        let m = Model::new(
            &mesh,
            Material {
                b_m,
                ..Material::paper(0.4)
            },
            r2(),
            0.6,
        )
        .unwrap();
        // The volume penalty's forces reach B_m·V·ΔV; the tolerance scales with its stiffness
        // ratio to the springs (≈ 10⁹ at B_m = 10⁷), still far below the springs' forces.
        let tol = 1e-8 * (b_m / 1e4).max(1.0);
        let (ok, dv, x) = relax(&m, tol);
        assert!(ok, "B_m = {b_m}: not converged");
        assert!(m.inverted_cells(&x).unwrap().is_empty());
        assert!(
            dv < last,
            "B_m = {b_m}: |ΔV/V| = {dv:e} did not fall below {last:e}"
        );
        changes.push(dv);
        last = dv;
    }
    // In the stiff limit the body is incompressible to O(1/B_m).
    let ratio = changes[4] / changes[5];
    assert!(ratio > 5.0 && ratio < 20.0, "{changes:?}");
}

#[test]
fn no_bending_and_strong_bending_both_relax() {
    let mesh = small_ball(12);
    for kappa_m in [0.0, 2.5, 250.0] {
        let m = Model::new(
            &mesh,
            Material {
                kappa_m,
                ..Material::paper(0.0)
            },
            r2(),
            0.5,
        )
        .unwrap();
        let (ok, _, x) = relax(&m, 1e-8);
        assert!(ok, "kappa_m = {kappa_m}");
        let mut g = vec![0.0; x.len()];
        use elastocap_springs::Objective;
        m.gradient(&x, &mut g);
        assert!(g.iter().all(|v| v.abs() <= 1e-8), "kappa_m = {kappa_m}");
    }
}

#[test]
fn a_mesh_with_slivers_relaxes_without_inverting() {
    // Sliver removal switched off: the raw Delaunay mesh of the ball keeps its slivers.
    let opts = MeshOptions {
        sliver_rounds: 0,
        polish_passes: 0,
        ..Default::default()
    };
    let (mesh, report) = mesh_solid_with(&Solid::Ball { radius: 1.0 }, 0.45, 5, &opts).unwrap();
    let slivers = mesh.quality().slivers;
    assert!(slivers > 0 || report.slivers_before > 0, "expected slivers");
    let m = Model::new(&mesh, Material::paper(0.4), r2(), 0.7).unwrap();
    let (ok, _, x) = relax(&m, 1e-8);
    assert!(ok);
    assert!(m.inverted_cells(&x).unwrap().is_empty());
}

#[test]
fn an_inverted_tetrahedron_is_reported_and_the_signed_penalty_restores_it() {
    let mesh = small_ball(13);
    let m = Model::new(&mesh, Material::paper(0.0), r2(), 1.0).unwrap();
    let topo = m.topology();
    let t = (0..mesh.tets.len())
        .find(|&t| mesh.tets[t].iter().all(|&v| !topo.vertex_on_surface[v]))
        .unwrap();
    let [a, b, c, d] = mesh.tets[t];
    let mut x = perturbed(m.rest_positions(), 0.0, 0);
    for k in 0..3 {
        let centroid = (x[3 * b + k] + x[3 * c + k] + x[3 * d + k]) / 3.0;
        x[3 * a + k] = centroid + 0.3 * (centroid - x[3 * a + k]);
    }
    let before = m.inverted_cells(&x).unwrap();
    assert!(
        before.contains(&t),
        "the mirrored cell is reported: {before:?}"
    );
    use elastocap_springs::Objective;
    assert_eq!(m.inverted_count(&x), before.len());
    let fixed = m.gauge_dofs(&x).unwrap();
    let start = x.clone();
    let mut n = Newton::new(
        &m,
        NewtonOptions {
            fixed: fixed.clone(),
            ..Default::default()
        },
    )
    .unwrap();
    let rep = n.minimize(&m, &mut x).unwrap();
    assert!(rep.converged);
    // |V| would have a second minimum at the mirror image; the signed penalty has not.
    assert!(m.inverted_cells(&x).unwrap().is_empty());
    // Keeping orientation refuses only new inversions: the start's inverted cell may (and
    // does) turn back, to the same minimum.
    let mut y = start;
    let mut n = Newton::new(
        &m,
        NewtonOptions {
            fixed,
            keep_orientation: true,
            ..Default::default()
        },
    )
    .unwrap();
    let rep = n.minimize(&m, &mut y).unwrap();
    assert!(rep.converged, "{rep:?}");
    assert_eq!(m.inverted_count(&y), 0);
    let dmax = x
        .iter()
        .zip(&y)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(dmax < 1e-6, "the two relaxations differ by {dmax}");
}
