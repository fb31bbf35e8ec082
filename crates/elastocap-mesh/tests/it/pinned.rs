//! Generated meshes are bit-identical for a seed: the regression suite and the springs numbers
//! are computed on them, so a refactor of the mesher must not change a single bit.
//!
//! The expected values below were computed with the mesher as it was BEFORE `mesh_solid_with`
//! was split into its four stages (commit 74d26a7, issue 13) and committed unchanged; a change
//! of any vertex coordinate bit, cell index or report count changes them. If the mesher is
//! changed on purpose, the regressions must be re-run and these values re-pinned in the same
//! commit, saying so.

use elastocap_mesh::{MeshOptions, MeshReport, Solid, TetMesh, mesh_solid_with};

/// FNV-1a (64 bit) over the vertices' coordinate bits and the cells' indices, in order.
fn fingerprint(m: &TetMesh) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |x: u64| {
        for b in x.to_le_bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    for v in &m.vertices {
        for c in v {
            eat(c.to_bits());
        }
    }
    for t in &m.tets {
        for &i in t {
            eat(i as u64);
        }
    }
    h
}

fn pinned(solid: Solid, edge: f64, seed: u64) -> (usize, usize, u64, MeshReport) {
    let (m, r) = mesh_solid_with(&solid, edge, seed, &MeshOptions::default()).unwrap();
    (m.vertices.len(), m.tets.len(), fingerprint(&m), r)
}

/// (vertices, cells, fingerprint, boundary vertices, slivers before, sliver rounds, peeled,
/// polish moves), computed before the refactor. The four solids run every stage: the cylinder
/// and cone peel flat boundary cells, the cone also needs the fixed-connectivity polish.
#[test]
fn meshes_are_bit_identical_for_a_seed() {
    let cases = [
        (
            Solid::Ball { radius: 1.0 },
            0.3,
            7,
            (327, 1421, 2623015665797203145, 161, 4, 1, 0, 0),
        ),
        (
            Solid::Cuboid {
                half_extents: [0.6, 0.4, 0.3],
            },
            0.25,
            3,
            (108, 338, 787322244943302327, 87, 4, 2, 0, 0),
        ),
        (
            Solid::Cylinder {
                half_height: 0.7,
                radius: 0.6,
            },
            0.3,
            2,
            (140, 505, 5876301832775661465, 94, 3, 2, 117, 0),
        ),
        (
            Solid::Cone {
                half_height: 0.7,
                radius: 0.8,
            },
            0.3,
            4,
            (95, 293, 12194677341360101725, 75, 3, 8, 107, 6),
        ),
    ];
    for (solid, edge, seed, want) in cases {
        let (nv, nt, fp, r) = pinned(solid, edge, seed);
        let got = (
            nv,
            nt,
            fp,
            r.boundary_vertices,
            r.slivers_before,
            r.sliver_rounds,
            r.peeled,
            r.polish_moves,
        );
        assert_eq!(got, want, "{solid:?} at a = {edge}, seed {seed}");
        assert_eq!(r.interior_vertices, nv - r.boundary_vertices);
        assert_eq!((r.slivers_after, r.off_target_after), (0, 0), "{solid:?}");
        // The stage fields added with the split: a sphere has no feature points, the other
        // solids do; the first triangulation has cells of every vertex.
        let ball = matches!(solid, Solid::Ball { .. });
        assert_eq!(r.feature_vertices == 0, ball, "{solid:?}");
        assert!(r.feature_vertices <= r.boundary_vertices);
        assert!(r.delaunay_cells >= nv && r.smoothing_moves > 0, "{r:?}");
    }
}
