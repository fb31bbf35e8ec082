//! Prints size, timing and quality of ball meshes: `cargo run --release --example probe_ball_stats -- 0.2 0.1`.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // an example stops at its first failure
use elastocap_mesh::{MeshOptions, Solid, mesh_solid_with};
use std::time::Instant;

fn main() {
    let edges: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let edges = if edges.is_empty() {
        vec![0.3, 0.2, 0.1]
    } else {
        edges
    };
    for a in edges {
        let t0 = Instant::now();
        let (m, r) =
            mesh_solid_with(&Solid::Ball { radius: 1.0 }, a, 1, &MeshOptions::default()).unwrap();
        let dt = t0.elapsed().as_secs_f64();
        let t1 = Instant::now();
        let n = elastocap_mesh::delaunay(&m.vertices).unwrap().len();
        println!(
            "  delaunay alone: {:.4}s ({n} tets)",
            t1.elapsed().as_secs_f64()
        );
        let topo = m.topology().unwrap();
        let q = m.quality();
        let all = m.edge_stats(&topo.edges);
        let surf: Vec<[usize; 2]> = topo
            .edges
            .iter()
            .zip(&topo.edge_on_surface)
            .filter(|(_, s)| **s)
            .map(|(e, _)| *e)
            .collect();
        let se = m.edge_stats(&surf);
        let exact = 4.0 / 3.0 * std::f64::consts::PI;
        println!(
            "a={a} t={dt:.3}s V={} (surf {}, int {}) T={} vol_err={:.4e} 3<s2>/8={:.4e} edge mean={:.4} std={:.4} surf mean={:.4} aniso={:.4} dih=[{:.2},{:.2}] rr min={:.3} mean={:.3} slivers {}->{} in {} rounds, hist={:?} euler={}",
            m.vertices.len(),
            r.boundary_vertices,
            r.interior_vertices,
            m.tets.len(),
            1.0 - m.volume() / exact,
            3.0 * (se.mean * se.mean + se.std * se.std) / 8.0,
            all.mean,
            all.std,
            se.mean,
            all.anisotropy(),
            q.min_dihedral_deg,
            q.max_dihedral_deg,
            q.min_radius_ratio,
            q.mean_radius_ratio,
            r.slivers_before,
            r.slivers_after,
            r.sliver_rounds,
            q.radius_ratio_histogram,
            topo.surface_euler_characteristic()
        );
    }
}

#[allow(dead_code)]
fn unused() {}
