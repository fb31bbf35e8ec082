//! Size, volume error and quality of meshes of every solid: `cargo run --release --example probe_solids_stats`.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // an example stops at its first failure
use elastocap_mesh::{MeshOptions, Solid, mesh_solid_with};

fn main() {
    let solids = [
        Solid::Cuboid {
            half_extents: [1.0, 0.6, 0.4],
        },
        Solid::Cylinder {
            half_height: 0.8,
            radius: 0.5,
        },
        Solid::Cone {
            half_height: 0.8,
            radius: 0.6,
        },
        Solid::TruncatedCone {
            half_height: 1.0,
            bottom_radius: 0.8,
            top_radius: 0.3,
        },
    ];
    for s in solids {
        let (m, r) = mesh_solid_with(&s, 0.15, 3, &MeshOptions::default()).unwrap();
        let topo = m.topology().unwrap();
        let q = m.quality();
        let e = m.edge_stats(&topo.edges);
        let off = topo
            .boundary_vertices
            .iter()
            .map(|&i| s.boundary_distance(m.vertices[i]))
            .fold(0.0, f64::max);
        println!(
            "{s:?}: V={} T={} vol_rel_err={:.3e} off_surface={off:.1e} edge={:.4}±{:.4} dih=[{:.1},{:.1}] slivers {}->{} peeled {} euler {}",
            m.vertices.len(),
            m.tets.len(),
            1.0 - m.volume() / s.volume(),
            e.mean,
            e.std,
            q.min_dihedral_deg,
            q.max_dihedral_deg,
            r.slivers_before,
            r.slivers_after,
            r.peeled,
            topo.surface_euler_characteristic()
        );
    }
}
