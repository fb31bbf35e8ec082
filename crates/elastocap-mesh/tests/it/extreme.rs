//! The extreme-case walk for elastocap-mesh: a mesh with a sliver (a tetrahedron
//! flattened towards a square, heights 0.5 down to 1e-12) measured against closed forms, and
//! meshes with an inverted or a flat tetrahedron refused naming the cell, also when written to
//! a file (`write_vtu` refuses to write one). Tested elsewhere: bad and absurd mesher arguments, 10⁹-vertex requests included
//! (`ball::bad_input_is_a_typed_error`), hostile files (`fuzz`), generated meshes free of
//! slivers (`ball::no_slivers_and_good_quality`, `solids`), and a sliver mesh relaxed by the
//! simulator (elastocap-springs `stiff::a_mesh_with_slivers_relaxes_without_inverting`).

use elastocap_mesh::{SLIVER_DIHEDRAL_DEG, TetMesh, dihedral_angles, radius_ratio};

/// The "kite": (±1, 0, −h), (0, ±1, h), positively oriented. Volume 4h/3, circumradius
/// √(1 + h²) (centre at the origin), four congruent faces of area √(1 + 4h²), so the radius
/// ratio 3r_in/R = 3h/(√(1 + 4h²)√(1 + h²)); regular at h = 1/√2.
fn kite(h: f64) -> [[f64; 3]; 4] {
    [
        [-1.0, 0.0, -h],
        [1.0, 0.0, -h],
        [0.0, 1.0, h],
        [0.0, -1.0, h],
    ]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The dihedral angle at edge (i, j) computed another way than the library's (face normals):
/// the angle between the two other vertices' offsets projected perpendicular to the edge,
/// by atan2 (accurate also near 0 and π).
fn dihedral_by_projection(p: [[f64; 3]; 4], i: usize, j: usize) -> f64 {
    let o: Vec<usize> = (0..4).filter(|&m| m != i && m != j).collect();
    let e = sub(p[j], p[i]);
    let ee = dot(e, e);
    let perp = |v: [f64; 3]| {
        let s = dot(v, e) / ee;
        [v[0] - s * e[0], v[1] - s * e[1], v[2] - s * e[2]]
    };
    let u = perp(sub(p[o[0]], p[i]));
    let w = perp(sub(p[o[1]], p[i]));
    let c = cross(u, w);
    dot(c, c).sqrt().atan2(dot(u, w))
}

#[test]
fn a_sliver_is_measured_against_closed_forms() {
    let pairs = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];
    for h in [0.5, 1.0 / 2f64.sqrt(), 1e-2, 1e-4, 1e-8, 1e-12] {
        let p = kite(h);
        let m = TetMesh::new(p.to_vec(), vec![[0, 1, 2, 3]]).unwrap();
        let v = m.tet_volume(0);
        assert!((v - 4.0 * h / 3.0).abs() <= 1e-14 * v, "h = {h}: V = {v}");
        let rr = radius_ratio(p);
        let want = 3.0 * h / ((1.0 + 4.0 * h * h).sqrt() * (1.0 + h * h).sqrt());
        assert!(
            (rr - want).abs() <= 1e-10 * want,
            "h = {h}: ratio {rr}, closed form {want}"
        );
        // acos of the normals' cosine: accurate to ~√ε·(1/angle) near 0 and π.
        let d = dihedral_angles(p);
        for (k, &(i, j)) in pairs.iter().enumerate() {
            let q = dihedral_by_projection(p, i, j);
            assert!(
                (d[k] - q).abs() < 3e-8,
                "h = {h}, edge {i}{j}: {} vs {q}",
                d[k]
            );
        }
        let min_deg = d.iter().copied().fold(f64::INFINITY, f64::min).to_degrees();
        let q = m.quality();
        assert_eq!(
            q.slivers,
            usize::from(min_deg < SLIVER_DIHEDRAL_DEG),
            "h = {h}"
        );
        assert!((q.min_radius_ratio - rr).abs() == 0.0 && q.min_dihedral_deg.is_finite());
        if h == 1.0 / 2f64.sqrt() {
            assert!((rr - 1.0).abs() < 1e-14, "regular: {rr}");
        }
    }
}

#[test]
fn inverted_and_flat_tetrahedra_are_refused_naming_the_cell() {
    let p = kite(0.3);
    let e = TetMesh::new(p.to_vec(), vec![[1, 0, 2, 3]])
        .unwrap_err()
        .to_string();
    assert!(e.contains("tetrahedron 0") && e.contains("inverted"), "{e}");
    let e = TetMesh::new(kite(0.0).to_vec(), vec![[0, 1, 2, 3]])
        .unwrap_err()
        .to_string();
    assert!(e.contains("tetrahedron 0") && e.contains("flat"), "{e}");
    // A real mesh with one cell turned inside out; writing it as VTU is refused as well.
    let ball = elastocap_mesh::ball(1.0, 0.6, 2).unwrap();
    let k = ball.tets.len() / 2;
    let mut bad = ball.clone();
    bad.tets[k].swap(0, 1);
    let e = bad.validate().unwrap_err().to_string();
    assert!(
        e.contains(&format!("tetrahedron {k} ")) && e.contains("inverted"),
        "{e}"
    );
    let path = std::env::temp_dir().join(format!("elastocap-inverted-{}.vtu", std::process::id()));
    let e = bad.write_vtu(&path).unwrap_err().to_string();
    assert!(!path.exists());
    assert!(
        e.contains(&format!("tetrahedron {k} ")) && e.contains("inverted"),
        "{e}"
    );
}
