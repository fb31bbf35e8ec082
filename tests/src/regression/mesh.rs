//! Regression checks of the mesh area (`mesh.*`): geometric and topological invariants of the
//! meshes, whose expected values are exact (topology, Gauss's solid-angle theorem, polyhedral
//! volume, isotropy) or closed-form estimates (the volume of the caps under flat boundary
//! triangles), never the code's own output.

use super::CheckFn;
use elastocap_mesh::{Solid, TetMesh, ball, mesh_solid};
use std::sync::OnceLock;

/// The paper's ball (Methods, "Microscopic Model": R = 1, a = 0.2), fixed seed.
fn paper_ball() -> Result<&'static TetMesh, String> {
    static M: OnceLock<Result<TetMesh, String>> = OnceLock::new();
    M.get_or_init(|| ball(1.0, 0.2, 2024).map_err(|e| e.to_string()))
        .as_ref()
        .map_err(Clone::clone)
}

fn unit_edges(m: &TetMesh) -> Result<Vec<[f64; 3]>, String> {
    let t = m.topology().map_err(|e| e.to_string())?;
    Ok(t.edges
        .iter()
        .map(|e| {
            let (p, q) = (m.vertices[e[0]], m.vertices[e[1]]);
            let d = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
            let l = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            [d[0] / l, d[1] / l, d[2] / l]
        })
        .collect())
}

/// The checks of this area, by id.
pub(super) fn checks() -> Vec<(&'static str, CheckFn)> {
    vec![
        ("mesh.ball.euler_characteristic", || {
            let t = paper_ball()?.topology().map_err(|e| e.to_string())?;
            Ok(t.surface_euler_characteristic() as f64)
        }),
        ("mesh.ball.solid_angle_sum", || {
            // Σ over boundary triangles of the solid angle seen from the centre (Van Oosterom–
            // Strackee): 4π for a closed, outward-oriented surface around the centre.
            let m = paper_ball()?;
            let t = m.topology().map_err(|e| e.to_string())?;
            let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
            let mut omega = 0.0;
            for f in &t.surface_triangles {
                let [a, b, c] = f.map(|i| m.vertices[i]);
                let bxc = [
                    b[1] * c[2] - b[2] * c[1],
                    b[2] * c[0] - b[0] * c[2],
                    b[0] * c[1] - b[1] * c[0],
                ];
                let (la, lb, lc) = (dot(a, a).sqrt(), dot(b, b).sqrt(), dot(c, c).sqrt());
                let den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
                omega += 2.0 * dot(a, bxc).atan2(den);
            }
            Ok(omega)
        }),
        ("mesh.ball.volume_rel_deficit", || {
            let m = paper_ball()?;
            Ok(1.0 - m.volume() / (4.0 / 3.0 * std::f64::consts::PI))
        }),
        ("mesh.ball.boundary_radius_max_deviation", || {
            let m = paper_ball()?;
            let t = m.topology().map_err(|e| e.to_string())?;
            Ok(t.boundary_vertices
                .iter()
                .map(|&i| {
                    let p = m.vertices[i];
                    ((p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt() - 1.0).abs()
                })
                .fold(0.0, f64::max))
        }),
        ("mesh.ball.mean_edge_over_a", || {
            let m = paper_ball()?;
            let t = m.topology().map_err(|e| e.to_string())?;
            Ok(m.edge_stats(&t.edges).mean / 0.2)
        }),
        ("mesh.ball.edge_orientation_anisotropy", || {
            // Largest entry of ⟨u uᵀ⟩ − I/3 over unit edge directions u.
            let u = unit_edges(paper_ball()?)?;
            let n = u.len() as f64;
            let mut worst: f64 = 0.0;
            for i in 0..3 {
                for j in 0..3 {
                    let m: f64 = u.iter().map(|d| d[i] * d[j]).sum::<f64>() / n;
                    worst = worst.max((m - if i == j { 1.0 / 3.0 } else { 0.0 }).abs());
                }
            }
            Ok(worst)
        }),
        ("mesh.ball.edge_fourth_moment", || {
            // ⟨u_x⁴ + u_y⁴ + u_z⁴⟩: 3/5 for isotropic directions, 1 along axes, 1/3 along diagonals.
            let u = unit_edges(paper_ball()?)?;
            Ok(u.iter()
                .map(|d| d.iter().map(|x| x.powi(4)).sum::<f64>())
                .sum::<f64>()
                / u.len() as f64)
        }),
        ("mesh.cuboid.volume_rel_error", || {
            let s = Solid::Cuboid {
                half_extents: [0.8, 0.5, 0.35],
            };
            let m = mesh_solid(&s, 0.2, 1).map_err(|e| e.to_string())?;
            Ok(m.volume() / s.volume() - 1.0)
        }),
    ]
}
