//! Meshes from other tools: a real gmsh 4.1 file.

use elastocap_mesh::TetMesh;
use std::path::PathBuf;

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

#[test]
fn reads_a_gmsh_ball() {
    // Written by gmsh 4.15 through scripts/bench/gmsh_ball.py (OpenCASCADE unit sphere, mesh
    // size 0.6): entities with degenerate pole curves and a seam, parametric surface nodes,
    // triangle and point blocks to skip. gmsh reported 65 nodes and 165 tetrahedra.
    let m = TetMesh::read_msh(data("gmsh_ball_a0.6.msh")).unwrap();
    assert_eq!(m.vertices.len(), 65);
    assert_eq!(m.tets.len(), 165);
    let t = m.topology().unwrap();
    assert_eq!(t.surface_euler_characteristic(), 2);
    for &i in &t.boundary_vertices {
        let r = m.vertices[i].iter().map(|x| x * x).sum::<f64>().sqrt();
        // gmsh puts boundary nodes on the OCC sphere to its 1e-7 geometric tolerance at worst.
        assert!((r - 1.0).abs() < 1e-6, "{r}");
    }
    let v = m.volume() / (4.0 / 3.0 * std::f64::consts::PI);
    assert!(v < 1.0 && v > 0.8, "{v}");
    // And through our VTU writer and reader unchanged.
    let p = std::env::temp_dir().join(format!("elastocap-gmsh-{}.vtu", std::process::id()));
    m.write_vtu(&p).unwrap();
    assert_eq!(TetMesh::read_vtu(&p).unwrap(), m);
}
