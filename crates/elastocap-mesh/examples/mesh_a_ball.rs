//! A first use of `elastocap-mesh`: a tetrahedral ball, its quality, and a VTU file for
//! ParaView (or meshio).
//!
//! `cargo run --release -p elastocap-mesh --example mesh_a_ball -- [edge] [out.vtu]`
use elastocap_mesh::{Solid, ball, edge_for_vertices};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    // The paper's mesh: gmsh at size 0.2 gave about 660 vertices; match that count.
    let edge = match args.next() {
        Some(a) => a.parse()?,
        None => edge_for_vertices(&Solid::Ball { radius: 1.0 }, 661)?,
    };
    let out = args.next().unwrap_or_else(|| "ball.vtu".into());
    let mesh = ball(1.0, edge, 1)?; // the same seed gives the same mesh, bit for bit
    let q = mesh.quality();
    let topo = mesh.topology()?;
    println!(
        "edge {edge:.4}: {} vertices ({} on the surface), {} tetrahedra",
        mesh.vertices.len(),
        topo.boundary_vertices.len(),
        mesh.tets.len()
    );
    println!(
        "dihedral angles {:.1}°–{:.1}°, radius ratio min {:.3} mean {:.3}, {} slivers",
        q.min_dihedral_deg, q.max_dihedral_deg, q.min_radius_ratio, q.mean_radius_ratio, q.slivers
    );
    mesh.write_vtu(&out)?;
    println!("wrote {out}");
    Ok(())
}
