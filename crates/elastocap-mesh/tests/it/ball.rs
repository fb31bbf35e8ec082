//! The ball mesh of the paper's Methods ("Microscopic Model"): topology, geometry, statistics.

use elastocap_mesh::vec3::{cross, dot, norm, sub};
use elastocap_mesh::{
    Error, MeshOptions, SLIVER_DIHEDRAL_DEG, Solid, TetMesh, ball, mesh_solid_with,
};
use std::f64::consts::PI;

/// Double-precision unit roundoff.
const EPS: f64 = f64::EPSILON;

fn paper_ball() -> TetMesh {
    ball(1.0, 0.2, 2024).unwrap()
}

#[test]
fn closed_manifold_surface_with_euler_characteristic_two() {
    let m = paper_ball();
    let t = m.topology().unwrap();
    assert_eq!(t.surface_euler_characteristic(), 2);
    // Closed triangulated surface: 3F = 2E_s, and one bending pair per surface edge.
    let es = t.edge_on_surface.iter().filter(|&&s| s).count();
    assert_eq!(3 * t.surface_triangles.len(), 2 * es);
    assert_eq!(t.triangle_pairs.len(), es);
    // Pairs really share their edge.
    for (p, &e) in t.triangle_pairs.iter().zip(&t.pair_edge) {
        for f in p {
            let tri = t.surface_triangles[*f];
            assert!(t.edges[e].iter().all(|v| tri.contains(v)));
        }
    }
    // Every tetrahedron positively oriented.
    assert!((0..m.tets.len()).all(|i| m.tet_volume(i) > 0.0));
}

#[test]
fn boundary_on_the_sphere_and_interior_inside() {
    let m = paper_ball();
    let t = m.topology().unwrap();
    for (i, p) in m.vertices.iter().enumerate() {
        let r = norm(*p);
        if t.vertex_on_surface[i] {
            // Radial projection p/|p|: a few roundings of |p| ≈ 1.
            assert!(
                (r - 1.0).abs() <= 4.0 * EPS,
                "vertex {i}: |p| − 1 = {:e}",
                r - 1.0
            );
        } else {
            // Interior points keep a gap of ≥ a/4 from the surface (smoothing bound).
            assert!(r < 1.0 - 0.2 / 4.0, "interior vertex {i} at radius {r}");
        }
    }
}

#[test]
fn surface_outward_and_tets_fill_it_exactly() {
    let m = paper_ball();
    let t = m.topology().unwrap();
    // Divergence theorem: volume enclosed by the oriented surface = Σ over triangles of
    // (origin, triangle) signed volumes. Equal to Σ_t V_t iff the cells tile the region once.
    let mut enclosed = 0.0;
    // Solid angle of each triangle seen from the centre (Van Oosterom–Strackee): sums to 4π for
    // a closed, outward surface around the centre.
    let mut omega = 0.0;
    for f in &t.surface_triangles {
        let [a, b, c] = f.map(|i| m.vertices[i]);
        enclosed += dot(a, cross(b, c)) / 6.0;
        let (la, lb, lc) = (norm(a), norm(b), norm(c));
        let num = dot(a, cross(b, c));
        let den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
        omega += 2.0 * num.atan2(den);
        // Outward from the tetrahedron it bounds: its fourth vertex is behind the face.
        let tet = m.tets
            [t.surface_triangle_tet[t.surface_triangles.iter().position(|g| g == f).unwrap()]];
        let d = tet.iter().find(|v| !f.contains(v)).unwrap();
        assert!(dot(cross(sub(b, a), sub(c, a)), sub(m.vertices[*d], a)) < 0.0);
    }
    let vol = m.volume();
    // Sums of ~5,000 terms of size ~1e-3: rounding ≲ 1e-13 relative.
    assert!((vol - enclosed).abs() < 1e-12 * vol, "{vol} vs {enclosed}");
    assert!((omega - 4.0 * PI).abs() < 1e-10, "{omega}");
}

#[test]
fn volume_deficit_is_the_caps_under_the_flat_triangles() {
    // Each flat boundary triangle (area A, circumradius ρ, circumcentre offset δ from its
    // centroid, sides s_i) leaves a cap of the sphere outside; to leading order in a/R its
    // volume is A·(ρ² − δ² − Σs_i²/36)/(2R): the mean of (ρ² − |x − c|²)/(2R) over the triangle.
    // Corrections are relative O(ρ²/R²) ≈ a²/3 ≈ 1.3 % at a = 0.2; we allow (a/R)² = 4 %.
    let (r, a) = (1.0, 0.2);
    let m = ball(r, a, 11).unwrap();
    let t = m.topology().unwrap();
    let mut estimate = 0.0;
    for f in &t.surface_triangles {
        let [p, q, s] = f.map(|i| m.vertices[i]);
        let (u, v) = (sub(q, p), sub(s, p));
        let n = cross(u, v);
        let area = 0.5 * norm(n);
        // Circumcentre offset from p: (|u|² v − |v|² u) × n / (2|n|²)... in-plane formula.
        let (uu, vv) = (dot(u, u), dot(v, v));
        let w = sub(
            [vv * u[0], vv * u[1], vv * u[2]],
            [uu * v[0], uu * v[1], uu * v[2]],
        );
        let c = cross(w, n).map(|x| -x / (2.0 * dot(n, n)));
        let rho2 = dot(c, c);
        let g = [
            (u[0] + v[0]) / 3.0,
            (u[1] + v[1]) / 3.0,
            (u[2] + v[2]) / 3.0,
        ];
        let delta2 = dot(sub(c, g), sub(c, g));
        let ww = sub(v, u);
        let s2 = uu + vv + dot(ww, ww);
        assert!(
            (norm(sub(c, u)) - rho2.sqrt()).abs() < 1e-12
                && (norm(sub(c, v)) - rho2.sqrt()).abs() < 1e-12
        );
        estimate += area * (rho2 - delta2 - s2 / 36.0) / (2.0 * r);
    }
    let deficit = 4.0 / 3.0 * PI * r.powi(3) - m.volume();
    assert!(
        (deficit / estimate - 1.0).abs() < (a / r) * (a / r),
        "deficit {deficit}, estimate {estimate}"
    );
}

#[test]
fn edges_isotropic_and_centred_on_the_target_length() {
    for (a, seed) in [(0.2, 1), (0.25, 2)] {
        let m = ball(1.0, a, seed).unwrap();
        let t = m.topology().unwrap();
        let s = m.edge_stats(&t.edges);
        let n = s.count as f64;
        // Mean within 5 % of a (the density constants are calibrated to this; the spread is
        // reported: std/a ≈ 0.13).
        assert!(
            (s.mean / a - 1.0).abs() < 0.05,
            "a = {a}: mean edge {}",
            s.mean
        );
        assert!(s.std / a < 0.2, "a = {a}: spread {}", s.std / a);
        // Second moments ⟨u uᵀ⟩ = I/3 for isotropic directions; each entry of an average of n
        // independent u_x² has standard deviation √((1/5 − 1/9)/n). Allow 5σ.
        let tol2 = 5.0 * ((1.0 / 5.0 - 1.0 / 9.0) / n).sqrt();
        assert!(
            s.anisotropy() < tol2,
            "a = {a}: anisotropy {} > {tol2}",
            s.anisotropy()
        );
        // Fourth moments catch lattice directions that cubic symmetry hides from the second:
        // ⟨u_x⁴ + u_y⁴ + u_z⁴⟩ = 3/5 for isotropy (1 for edges along the axes, 1/3 along the
        // cube diagonals). Var(u_x⁴) = 1/9 − 1/25; allow 5σ of the sum, bounded by 3× one.
        let mut q = 0.0;
        for e in &t.edges {
            let d = sub(m.vertices[e[1]], m.vertices[e[0]]);
            let l = norm(d);
            q += d.iter().map(|x| (x / l).powi(4)).sum::<f64>();
        }
        q /= n;
        let tol4 = 5.0 * 3.0 * ((1.0 / 9.0 - 1.0 / 25.0) / n).sqrt();
        assert!(
            (q - 0.6).abs() < tol4,
            "a = {a}: ⟨Σu⁴⟩ = {q}, tolerance {tol4}"
        );
    }
}

#[test]
fn no_slivers_and_good_quality() {
    let m = paper_ball();
    let q = m.quality();
    assert_eq!(q.slivers, 0);
    assert!(
        q.min_dihedral_deg >= SLIVER_DIHEDRAL_DEG,
        "{}",
        q.min_dihedral_deg
    );
    assert!(q.max_dihedral_deg < 175.0, "{}", q.max_dihedral_deg);
    // Most cells near regular: mean radius ratio above 0.8 (gmsh's default mesher gives ~0.8).
    assert!(q.mean_radius_ratio > 0.8, "{}", q.mean_radius_ratio);
    assert_eq!(q.radius_ratio_histogram.iter().sum::<usize>(), m.tets.len());
}

#[test]
fn deterministic_for_a_seed() {
    let a = ball(1.0, 0.3, 5).unwrap();
    let b = ball(1.0, 0.3, 5).unwrap();
    assert_eq!(a, b);
    let c = ball(1.0, 0.3, 6).unwrap();
    assert_ne!(a.vertices, c.vertices);
}

#[test]
fn scales_with_radius() {
    // Same relative spacing gives the same topology class and a scaled volume deficit.
    let m = ball(2.5, 0.5, 3).unwrap();
    let t = m.topology().unwrap();
    assert_eq!(t.surface_euler_characteristic(), 2);
    for &i in &t.boundary_vertices {
        assert!((norm(m.vertices[i]) - 2.5).abs() <= 4.0 * 2.5 * EPS);
    }
    let rel = 1.0 - m.volume() / (4.0 / 3.0 * PI * 2.5f64.powi(3));
    // 3(a/R)²/8 = 1.5 % for a/R = 0.2; disorder adds ⟨s²⟩/a² − 1 ≈ 2 %.
    assert!(rel > 0.01 && rel < 0.02, "{rel}");
}

#[test]
fn ellipsoid_by_affine_stretch() {
    let (sx, sy, sz) = (1.3, 1.0 / 1.3f64.sqrt(), 1.0 / 1.3f64.sqrt());
    let m = ball(1.0, 0.3, 9).unwrap();
    let e = m.stretched([sx, sy, sz]).unwrap();
    // Volume scales by the determinant (here 1, volume-preserving as for Fig. 3f's λ₀).
    assert!((e.volume() - m.volume() * sx * sy * sz).abs() < 1e-13);
    let t = e.topology().unwrap();
    assert_eq!(t.surface_euler_characteristic(), 2);
    for &i in &t.boundary_vertices {
        let p = e.vertices[i];
        let f = (p[0] / sx).powi(2) + (p[1] / sy).powi(2) + (p[2] / sz).powi(2);
        assert!((f - 1.0).abs() < 16.0 * EPS, "{f}");
    }
}

#[test]
fn bad_input_is_a_typed_error() {
    let name = |r: Result<TetMesh, Error>| match r {
        Err(Error::InvalidParameter { name, .. }) => name,
        Err(Error::TooLarge { name, .. }) => name,
        other => panic!("expected a parameter error, got {other:?}"),
    };
    assert_eq!(name(ball(f64::NAN, 0.2, 0)), "radius");
    assert_eq!(name(ball(-1.0, 0.2, 0)), "radius");
    assert_eq!(name(ball(0.0, 0.2, 0)), "radius");
    assert_eq!(name(ball(1.0, f64::NAN, 0)), "edge");
    assert_eq!(name(ball(1.0, 0.0, 0)), "edge");
    assert_eq!(name(ball(1.0, -0.2, 0)), "edge");
    assert_eq!(name(ball(1.0, f64::INFINITY, 0)), "edge");
    // Edge larger than the body.
    assert_eq!(name(ball(1.0, 1.5, 0)), "edge");
    // Absurd size: refused before allocating (this returns at once).
    match ball(1.0, 1e-3, 0) {
        Err(Error::TooLarge {
            name,
            estimated,
            limit,
        }) => {
            assert_eq!(name, "edge");
            assert!(estimated > limit as f64);
        }
        other => panic!("{other:?}"),
    }
    let opts = MeshOptions {
        max_vertices: 100,
        ..MeshOptions::default()
    };
    assert!(matches!(
        mesh_solid_with(&Solid::Ball { radius: 1.0 }, 0.2, 0, &opts),
        Err(Error::TooLarge { .. })
    ));
}
