//! Meshes of the other convex solids.

use elastocap_mesh::{SLIVER_DIHEDRAL_DEG, Solid, mesh_solid};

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

/// The axisymmetric solids of the tests: cylinder, cone, and a frustum like the
/// feature-sharpening bodies of Fig. 1f; with the smallest radius, for the volume bound.
fn axisymmetric() -> [(Solid, f64); 3] {
    [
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
    ]
}

/// Smallest dihedral angle we require (degrees). Measured with the default options over
/// a = 0.15 and 0.2, seeds 1–4, for these solids and a second set (cylinder h = 0.8, r = 0.5;
/// cone h = 0.8, r = 0.6; frustum h = 1, radii 0.8 and 0.3), 48 meshes: no sliver; cylinders
/// and frustums 15.0°–155.0°, cones 13.8°–164.1° (their worst cells are boundary cells at the
/// fixed apex; the cone tested here 14.2°–156.4°). Before the disks were sampled at full
/// density and the fixed-connectivity polish was added, the same meshes kept 0–5 slivers each,
/// smallest angle 5.6° (cylinder), 6.1° (frustum), 9.4° (cone).
const MIN_DIHEDRAL_DEG: f64 = 13.0;
/// Largest dihedral angle we require (degrees), against the measured 156.4° above.
const MAX_DIHEDRAL_DEG: f64 = 160.0;

/// Volume, boundary exactness, topology and quality of one axisymmetric mesh.
fn check_axisymmetric(s: Solid, r_min: f64, a: f64, seed: u64) {
    let m = mesh_solid(&s, a, seed).unwrap();
    let t = m.topology().unwrap();
    assert_eq!(t.surface_euler_characteristic(), 2, "{s:?}");
    // Polygonal rims of m ≈ 2πr/a sides and faceted lateral surfaces lose a relative volume of
    // order (a/r)²/6 (inscribed polygon); bound it by (a/r_min)².
    let deficit = 1.0 - m.volume() / s.volume();
    assert!(
        deficit > 0.0 && deficit < (a / r_min) * (a / r_min),
        "{s:?} a = {a}: {deficit}"
    );
    for &i in &t.boundary_vertices {
        // parry's and our projections, rotations of rim points about the axis: rounding of
        // O(1) coordinates.
        assert!(s.boundary_distance(m.vertices[i]) < 1e-14, "{s:?}");
    }
    let q = m.quality();
    assert_eq!(q.slivers, 0, "{s:?} a = {a} seed {seed}");
    assert!(
        q.min_dihedral_deg >= MIN_DIHEDRAL_DEG.max(SLIVER_DIHEDRAL_DEG)
            && q.max_dihedral_deg <= MAX_DIHEDRAL_DEG,
        "{s:?} a = {a} seed {seed}: dihedral angles {}°..{}°",
        q.min_dihedral_deg,
        q.max_dihedral_deg
    );
}

#[test]
fn cylinder_no_slivers() {
    let (s, r) = axisymmetric()[0];
    for (a, seed) in [(0.2, 1), (0.2, 2), (0.15, 3)] {
        check_axisymmetric(s, r, a, seed);
    }
}

#[test]
fn cone_no_slivers() {
    let (s, r) = axisymmetric()[1];
    for (a, seed) in [(0.2, 1), (0.2, 2), (0.15, 3)] {
        check_axisymmetric(s, r, a, seed);
    }
}

#[test]
fn truncated_cone_no_slivers() {
    let (s, r) = axisymmetric()[2];
    for (a, seed) in [(0.2, 1), (0.2, 2), (0.15, 3)] {
        check_axisymmetric(s, r, a, seed);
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

#[test]
fn vertex_count_target() {
    use elastocap_mesh::{Error, edge_for_vertices};
    // Measured (seed 1): ball 650 → 641 (−1.4 %), frustum 1000 → 999, cuboid 500 → 509; the
    // estimate is fitted within −4 % … +7 % over all solids at a = 0.07–0.3, hence the 8 % band.
    let band = 0.08;
    for (s, n) in [
        (Solid::Ball { radius: 1.0 }, 650),
        (
            Solid::TruncatedCone {
                half_height: 1.0,
                bottom_radius: 0.8,
                top_radius: 0.3,
            },
            1000,
        ),
        (
            Solid::Cuboid {
                half_extents: [1.0, 0.6, 0.4],
            },
            500,
        ),
    ] {
        let a = edge_for_vertices(&s, n).unwrap();
        let m = mesh_solid(&s, a, 1).unwrap();
        let got = m.vertices.len() as f64 / n as f64 - 1.0;
        assert!(
            got.abs() < band,
            "{s:?}: {n} asked, {} built",
            m.vertices.len()
        );
    }
    let ball = Solid::Ball { radius: 1.0 };
    assert!(matches!(
        edge_for_vertices(&ball, 3),
        Err(Error::InvalidParameter {
            name: "vertices",
            ..
        })
    ));
    assert!(matches!(
        edge_for_vertices(&ball, usize::MAX),
        Err(Error::TooLarge {
            name: "vertices",
            ..
        })
    ));
}
