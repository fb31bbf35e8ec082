//! Stage 3, Delaunay: our Bowyer–Watson tetrahedralisation of all points, with the flat cells
//! of boundary points only peeled off the boundary.

use crate::Error;
use crate::delaunay::delaunay;
use crate::quality::{SLIVER_DIHEDRAL_DEG, min_dihedral_angle};

/// The Delaunay cells of `pts` (the first `ns` on the boundary) and how many flat boundary cells
/// were peeled off.
pub(super) fn triangulate(pts: &[[f64; 3]], ns: usize) -> Result<(Vec<[usize; 4]>, usize), Error> {
    let mut t = delaunay(pts)?;
    let peeled = peel_flat_boundary_tets(pts, &mut t, ns);
    Ok((t, peeled))
}

/// Removes slivers whose four vertices are boundary points (index < `ns`) and two of whose faces
/// are on the boundary, which flips the boundary edge they share to the other diagonal.
///
/// The Delaunay cells of a convex point set fill the convex hull, and the hull of points on a
/// surface that is straight along its generators (cylinder, cone) has long thin facets spanning
/// several rows of points, with flat cells under them; peeling those cells leaves the boundary
/// on the same points, off the hull by the cells' negligible thickness. Points on a sphere never
/// form such cells: their circumsphere is the sphere itself, which contains every interior point.
/// A peel is skipped when the new boundary edge is already on the boundary (non-manifold).
fn peel_flat_boundary_tets(pts: &[[f64; 3]], tets: &mut Vec<[usize; 4]>, ns: usize) -> usize {
    use std::collections::{HashMap, HashSet};
    let mut peeled = 0;
    let flat_on_boundary = |t: &[usize; 4]| {
        t.iter().all(|&i| i < ns)
            && min_dihedral_angle(t.map(|i| pts[i])).to_degrees() < SLIVER_DIHEDRAL_DEG
    };
    if !tets.iter().any(flat_on_boundary) {
        return 0;
    }
    for _pass in 0..50 {
        let mut faces: HashMap<[usize; 3], u8> = HashMap::new();
        let key = |t: &[usize; 4], f: &[usize; 3]| {
            let mut k = f.map(|j| t[j]);
            k.sort_unstable();
            k
        };
        // Only faces of boundary points can be on the hull: count those alone.
        for t in tets.iter() {
            for f in &crate::mesh::FACES {
                let k = key(t, f);
                if k[2] < ns {
                    *faces.entry(k).or_insert(0) += 1;
                }
            }
        }
        let mut surface_edges: HashSet<[usize; 2]> = HashSet::new();
        for (f, &c) in &faces {
            if c == 1 {
                surface_edges.insert([f[0], f[1]]);
                surface_edges.insert([f[1], f[2]]);
                surface_edges.insert([f[0], f[2]]);
            }
        }
        let mut touched: HashSet<[usize; 3]> = HashSet::new();
        let mut remove = vec![false; tets.len()];
        let mut any = false;
        for (ti, t) in tets.iter().enumerate() {
            if t.iter().any(|&i| i >= ns) {
                continue;
            }
            let bnd: Vec<usize> = (0..4)
                .filter(|&k| faces[&key(t, &crate::mesh::FACES[k])] == 1)
                .collect();
            if bnd.len() != 2 {
                continue;
            }
            let d = min_dihedral_angle(t.map(|i| pts[i])).to_degrees();
            if d >= SLIVER_DIHEDRAL_DEG {
                continue;
            }
            // Boundary faces are opposite vertices bnd[0], bnd[1]: those two span the new edge.
            let (c, e) = (t[bnd[0]], t[bnd[1]]);
            let new_edge = [c.min(e), c.max(e)];
            if surface_edges.contains(&new_edge) {
                continue;
            }
            let fk: Vec<[usize; 3]> = crate::mesh::FACES.iter().map(|f| key(t, f)).collect();
            if fk.iter().any(|f| touched.contains(f)) {
                continue;
            }
            touched.extend(fk);
            surface_edges.insert(new_edge);
            remove[ti] = true;
            any = true;
            peeled += 1;
        }
        if !any {
            break;
        }
        let mut k = 0;
        tets.retain(|_| {
            k += 1;
            !remove[k - 1]
        });
    }
    peeled
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vec3::{cross, dot, sub};

    #[test]
    fn a_box_with_its_centre_is_filled_exactly_by_positive_cells() {
        // The 8 corners (boundary) and the centre: the cells fill the box, volume 8·hx·hy·hz.
        let h = [0.6, 0.4, 0.3];
        let mut pts: Vec<[f64; 3]> = (0..8)
            .map(|c| [0, 1, 2].map(|k| if (c >> k) & 1 == 1 { h[k] } else { -h[k] }))
            .collect();
        pts.push([0.0, 0.0, 0.0]);
        let (tets, peeled) = triangulate(&pts, 8).unwrap();
        assert_eq!(peeled, 0);
        let vol: f64 = tets
            .iter()
            .map(|t| {
                let p = t.map(|i| pts[i]);
                let v = dot(sub(p[1], p[0]), cross(sub(p[2], p[0]), sub(p[3], p[0]))) / 6.0;
                assert!(v > 0.0);
                v
            })
            .sum();
        assert!((vol - 8.0 * h[0] * h[1] * h[2]).abs() < 1e-15, "{vol}");
        // Every cell has the centre as a vertex (no cell of four corners of one face).
        assert!(tets.iter().all(|t| t.contains(&8)));
    }
}
