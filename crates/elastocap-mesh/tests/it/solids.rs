//! Meshes of the other convex solids.

use elastocap_mesh::{Solid, mesh_solid};

#[test]
fn cuboid_volume_is_exact_and_boundary_on_the_faces() {
    // Flat faces and sampled edges and corners: the hull is the box itself.
    let s = Solid::Cuboid {
        half_extents: [0.8, 0.5, 0.35],
    };
    let m = mesh_solid(&s, 0.2, 1).unwrap();
    let t = m.topology().unwrap();
    assert_eq!(t.surface_euler_characteristic(), 2);
    // Sum of ~2,000 cell volumes: rounding only.
    assert!((m.volume() / s.volume() - 1.0).abs() < 1e-12);
    for &i in &t.boundary_vertices {
        assert!(s.boundary_distance(m.vertices[i]) < 1e-15);
    }
    assert_eq!(m.quality().slivers, 0);
}

#[test]
fn axisymmetric_solids() {
    // Polygonal rims of m ≈ 2πr/a sides and faceted lateral surfaces lose a relative volume of
    // order (a/r)²/6 (inscribed polygon); bound it by (a/r_min)².
    let a = 0.2;
    for (s, r_min) in [
        (
            Solid::Cylinder {
                half_height: 0.7,
                radius: 0.6,
            },
            0.6,
        ),
        (
            Solid::Cone {
                half_height: 0.7,
                radius: 0.7,
            },
            0.7,
        ),
        (
            Solid::TruncatedCone {
                half_height: 0.8,
                bottom_radius: 0.8,
                top_radius: 0.4,
            },
            0.4,
        ),
    ] {
        let m = mesh_solid(&s, a, 2).unwrap();
        let t = m.topology().unwrap();
        assert_eq!(t.surface_euler_characteristic(), 2, "{s:?}");
        let deficit = 1.0 - m.volume() / s.volume();
        assert!(
            deficit > 0.0 && deficit < (a / r_min) * (a / r_min),
            "{s:?}: {deficit}"
        );
        for &i in &t.boundary_vertices {
            // parry's and our projections: rounding of O(1) coordinates.
            assert!(s.boundary_distance(m.vertices[i]) < 1e-14, "{s:?}");
        }
        let q = m.quality();
        // Few slivers survive where the rims meet the disks; none nearly flat.
        assert!(
            q.slivers * 100 <= m.tets.len(),
            "{s:?}: {} slivers of {}",
            q.slivers,
            m.tets.len()
        );
        assert!(q.min_dihedral_deg > 1.0, "{s:?}: {}", q.min_dihedral_deg);
    }
}

#[test]
fn invalid_solids() {
    assert!(
        mesh_solid(
            &Solid::Cuboid {
                half_extents: [1.0, -1.0, 1.0]
            },
            0.2,
            0
        )
        .is_err()
    );
    assert!(
        mesh_solid(
            &Solid::Cylinder {
                half_height: 0.1,
                radius: 1.0
            },
            0.3,
            0
        )
        .is_err()
    );
    assert!(
        mesh_solid(
            &Solid::TruncatedCone {
                half_height: 1.0,
                bottom_radius: f64::NAN,
                top_radius: 0.5
            },
            0.2,
            0
        )
        .is_err()
    );
}
