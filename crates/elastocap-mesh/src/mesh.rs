//! The tetrahedral mesh, its topology and its checks.

use crate::Error;
use crate::predicates::orient;
use crate::vec3::{cross, dot, sub};
use std::collections::HashMap;

/// A tetrahedral mesh: vertex positions and positively oriented tetrahedra.
///
/// "Positively oriented" means (b − a)·((c − a) × (d − a)) > 0 for `[a, b, c, d]`, the VTK and
/// gmsh convention. Meshes built by this crate or read from files are checked
/// ([`TetMesh::new`]); after editing the public fields, call [`TetMesh::validate`].
#[derive(Clone, Debug, PartialEq)]
pub struct TetMesh {
    /// Vertex positions.
    pub vertices: Vec<[f64; 3]>,
    /// Tetrahedra as indices into `vertices`, positively oriented.
    pub tets: Vec<[usize; 4]>,
}

/// Outward faces of a positively oriented tetrahedron `[0, 1, 2, 3]`; face `k` is opposite
/// vertex `k` and its right-handed normal points away from it.
pub(crate) const FACES: [[usize; 3]; 4] = [[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]];

/// What the spring simulator needs beyond cells: edges, the surface and its adjacency.
#[derive(Clone, Debug, PartialEq)]
pub struct Topology {
    /// Unique edges `[i, j]` with i < j, sorted.
    pub edges: Vec<[usize; 2]>,
    /// Whether each edge lies on the boundary surface.
    pub edge_on_surface: Vec<bool>,
    /// Boundary triangles, ordered so the right-handed normal points out of the tetrahedron
    /// they bound (not out of some interior point, so non-star-shaped bodies work).
    pub surface_triangles: Vec<[usize; 3]>,
    /// The tetrahedron each boundary triangle belongs to.
    pub surface_triangle_tet: Vec<usize>,
    /// Pairs of boundary triangles sharing an edge (indices into `surface_triangles`), one per
    /// surface edge: the plaquette pairs α, β of the bending energy, Eq. DiscreteBending.
    pub triangle_pairs: Vec<[usize; 2]>,
    /// The surface edge shared by each pair in `triangle_pairs` (index into `edges`).
    pub pair_edge: Vec<usize>,
    /// Vertices on the boundary, sorted.
    pub boundary_vertices: Vec<usize>,
    /// Whether each vertex is on the boundary.
    pub vertex_on_surface: Vec<bool>,
}

impl Topology {
    /// Euler characteristic V − E + F of the boundary surface (2 for a ball).
    pub fn surface_euler_characteristic(&self) -> i64 {
        let e = self.edge_on_surface.iter().filter(|&&s| s).count() as i64;
        self.boundary_vertices.len() as i64 - e + self.surface_triangles.len() as i64
    }
}

impl TetMesh {
    /// A mesh from vertices and tetrahedra, checked by [`TetMesh::validate`].
    pub fn new(vertices: Vec<[f64; 3]>, tets: Vec<[usize; 4]>) -> Result<Self, Error> {
        let m = TetMesh { vertices, tets };
        m.validate()?;
        Ok(m)
    }

    /// Checks finite coordinates, indices in range, every tetrahedron positively oriented
    /// (exact sign), every face in at most two tetrahedra, and a closed, oriented 2-manifold
    /// boundary (every surface edge in exactly two surface triangles, traversed oppositely, and
    /// every boundary vertex with a single fan of triangles).
    pub fn validate(&self) -> Result<(), Error> {
        self.topology().map(|_| ())
    }

    /// Signed volume of tetrahedron `t`.
    pub fn tet_volume(&self, t: usize) -> f64 {
        let [a, b, c, d] = self.tets[t].map(|i| self.vertices[i]);
        let u = sub(b, a);
        let v = sub(c, a);
        let w = sub(d, a);
        dot(u, cross(v, w)) / 6.0
    }

    /// Total volume Σ_t V_t.
    pub fn volume(&self) -> f64 {
        (0..self.tets.len()).map(|t| self.tet_volume(t)).sum()
    }

    /// The same mesh mapped by x ↦ (sx·x, sy·y, sz·z) (an ellipsoid from a ball). Orientation is
    /// kept (vertex order reversed in each cell) when an odd number of factors is negative.
    ///
    /// ```
    /// // The volume-preserving stretch (λ₀, λ₀^(−1/2), λ₀^(−1/2)) of an initially elongated
    /// // ellipsoid (Fig. 3f) keeps the volume.
    /// let m = elastocap_mesh::ball(1.0, 0.4, 2).unwrap();
    /// let l0: f64 = 1.2;
    /// let e = m.stretched([l0, l0.powf(-0.5), l0.powf(-0.5)]).unwrap();
    /// assert!((e.volume() / m.volume() - 1.0).abs() < 1e-13);
    /// ```
    pub fn stretched(&self, factors: [f64; 3]) -> Result<TetMesh, Error> {
        for (k, name) in ["factors[0]", "factors[1]", "factors[2]"]
            .iter()
            .enumerate()
        {
            if !factors[k].is_finite() || factors[k] == 0.0 {
                return Err(Error::InvalidParameter {
                    name,
                    value: factors[k],
                    allowed: "finite and non-zero",
                });
            }
        }
        let vertices = self
            .vertices
            .iter()
            .map(|p| [p[0] * factors[0], p[1] * factors[1], p[2] * factors[2]])
            .collect();
        let flip = factors[0] * factors[1] * factors[2] < 0.0;
        let tets = self
            .tets
            .iter()
            .map(|t| if flip { [t[1], t[0], t[2], t[3]] } else { *t })
            .collect();
        TetMesh::new(vertices, tets)
    }

    /// Edges, boundary triangles and their adjacency, after the checks of [`TetMesh::validate`].
    pub fn topology(&self) -> Result<Topology, Error> {
        let nv = self.vertices.len();
        if let Some(i) = self
            .vertices
            .iter()
            .position(|p| p.iter().any(|x| !x.is_finite()))
        {
            return Err(Error::InvalidMesh {
                what: format!("vertex {i} has a non-finite coordinate"),
            });
        }
        if self.tets.is_empty() {
            return Err(Error::InvalidMesh {
                what: "no tetrahedra".into(),
            });
        }
        for (ti, t) in self.tets.iter().enumerate() {
            if let Some(&i) = t.iter().find(|&&i| i >= nv) {
                return Err(Error::InvalidMesh {
                    what: format!("tetrahedron {ti} refers to vertex {i} of {nv}"),
                });
            }
            let [a, b, c, d] = t.map(|i| &self.vertices[i]);
            let o = orient(a, b, c, d);
            if o <= 0.0 {
                let how = if o == 0.0 {
                    "flat (zero volume)"
                } else {
                    "inverted (negative volume)"
                };
                return Err(Error::InvalidMesh {
                    what: format!("tetrahedron {ti} {t:?} is {how}"),
                });
            }
        }
        // Faces by sorted vertex triple.
        let mut faces: HashMap<[usize; 3], (usize, usize, u8)> =
            HashMap::with_capacity(2 * self.tets.len());
        for (ti, t) in self.tets.iter().enumerate() {
            for (k, f) in FACES.iter().enumerate() {
                let mut key = f.map(|j| t[j]);
                key.sort_unstable();
                let e = faces.entry(key).or_insert((ti, k, 0));
                e.2 += 1;
                if e.2 > 2 {
                    return Err(Error::InvalidMesh {
                        what: format!("face {key:?} is shared by more than two tetrahedra"),
                    });
                }
            }
        }
        let mut surface_triangles = Vec::new();
        let mut surface_triangle_tet = Vec::new();
        for (_, &(ti, k, count)) in faces.iter() {
            if count == 1 {
                let t = self.tets[ti];
                surface_triangles.push(FACES[k].map(|j| t[j]));
                surface_triangle_tet.push(ti);
            }
        }
        // Deterministic order, independent of the hash map.
        let mut order: Vec<usize> = (0..surface_triangles.len()).collect();
        order.sort_by_key(|&i| {
            let mut s = surface_triangles[i];
            s.sort_unstable();
            s
        });
        let surface_triangles: Vec<[usize; 3]> =
            order.iter().map(|&i| surface_triangles[i]).collect();
        let surface_triangle_tet: Vec<usize> =
            order.iter().map(|&i| surface_triangle_tet[i]).collect();

        let mut edges: Vec<[usize; 2]> = Vec::with_capacity(7 * self.tets.len() / 5 + 8);
        for t in &self.tets {
            for i in 0..4 {
                for j in i + 1..4 {
                    edges.push([t[i].min(t[j]), t[i].max(t[j])]);
                }
            }
        }
        edges.sort_unstable();
        edges.dedup();
        let edge_index = |e: [usize; 2]| edges.binary_search(&e).ok();

        // Directed surface edges: each must appear once, its reverse once.
        let mut directed: HashMap<(usize, usize), usize> =
            HashMap::with_capacity(3 * surface_triangles.len());
        for (fi, f) in surface_triangles.iter().enumerate() {
            for m in 0..3 {
                let (a, b) = (f[m], f[(m + 1) % 3]);
                if directed.insert((a, b), fi).is_some() {
                    return Err(Error::InvalidMesh {
                        what: format!(
                            "surface edge {a}-{b} is traversed twice in the same direction (non-manifold or inconsistently oriented surface)"
                        ),
                    });
                }
            }
        }
        let mut edge_on_surface = vec![false; edges.len()];
        let mut triangle_pairs = Vec::new();
        let mut pair_edge = Vec::new();
        for (&(a, b), &fi) in directed.iter() {
            let Some(&fj) = directed.get(&(b, a)) else {
                return Err(Error::InvalidMesh {
                    what: format!(
                        "surface edge {a}-{b} belongs to one surface triangle only (open surface)"
                    ),
                });
            };
            if a < b {
                let ei = edge_index([a, b]).ok_or_else(|| Error::InvalidMesh {
                    what: format!("surface edge {a}-{b} is no tetrahedron edge"),
                })?;
                edge_on_surface[ei] = true;
                triangle_pairs.push([fi.min(fj), fi.max(fj)]);
                pair_edge.push(ei);
            }
        }
        let mut po: Vec<usize> = (0..triangle_pairs.len()).collect();
        po.sort_by_key(|&i| pair_edge[i]);
        let triangle_pairs = po.iter().map(|&i| triangle_pairs[i]).collect();
        let pair_edge = po.iter().map(|&i| pair_edge[i]).collect();

        let mut vertex_on_surface = vec![false; nv];
        for f in &surface_triangles {
            for &v in f {
                vertex_on_surface[v] = true;
            }
        }
        // Vertex manifoldness: around each boundary vertex the triangles form a single fan, i.e.
        // following "next" edges b → c of the triangles (v, b, c) visits all of them once.
        let mut next: HashMap<usize, Vec<(usize, usize)>> = HashMap::new();
        for f in &surface_triangles {
            for m in 0..3 {
                next.entry(f[m])
                    .or_default()
                    .push((f[(m + 1) % 3], f[(m + 2) % 3]));
            }
        }
        for (&v, fan) in next.iter() {
            let start = fan[0].0;
            let mut cur = start;
            let mut steps = 0;
            loop {
                let Some(&(_, c)) = fan.iter().find(|(b, _)| *b == cur) else {
                    return Err(Error::InvalidMesh {
                        what: format!("surface around vertex {v} is not a closed fan"),
                    });
                };
                cur = c;
                steps += 1;
                if cur == start || steps > fan.len() {
                    break;
                }
            }
            if steps != fan.len() {
                return Err(Error::InvalidMesh {
                    what: format!(
                        "surface is non-manifold at vertex {v} ({} triangles, fan of {steps})",
                        fan.len()
                    ),
                });
            }
        }
        let boundary_vertices = (0..nv).filter(|&i| vertex_on_surface[i]).collect();
        Ok(Topology {
            edges,
            edge_on_surface,
            surface_triangles,
            surface_triangle_tet,
            triangle_pairs,
            pair_edge,
            boundary_vertices,
            vertex_on_surface,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The unit cube cut into 6 tetrahedra around the diagonal 0–7 (Kuhn triangulation).
    fn cube() -> TetMesh {
        let v: Vec<[f64; 3]> = (0..8)
            .map(|c| [(c & 1) as f64, ((c >> 1) & 1) as f64, ((c >> 2) & 1) as f64])
            .collect();
        let raw = [
            [0, 1, 3, 7],
            [0, 1, 5, 7],
            [0, 2, 3, 7],
            [0, 2, 6, 7],
            [0, 4, 5, 7],
            [0, 4, 6, 7],
        ];
        let tets = raw
            .iter()
            .map(|t: &[usize; 4]| {
                if orient(&v[t[0]], &v[t[1]], &v[t[2]], &v[t[3]]) > 0.0 {
                    *t
                } else {
                    [t[1], t[0], t[2], t[3]]
                }
            })
            .collect();
        TetMesh::new(v, tets).unwrap()
    }

    #[test]
    fn cube_topology() {
        let m = cube();
        assert!((m.volume() - 1.0).abs() < 1e-15);
        let t = m.topology().unwrap();
        // 12 surface triangles (2 per face), 18 surface edges (12 cube edges + 6 diagonals),
        // 8 boundary vertices: V − E + F = 2; 19 edges in total (plus the inner diagonal).
        assert_eq!(t.surface_triangles.len(), 12);
        assert_eq!(t.edge_on_surface.iter().filter(|&&s| s).count(), 18);
        assert_eq!(t.edges.len(), 19);
        assert_eq!(t.surface_euler_characteristic(), 2);
        assert_eq!(t.triangle_pairs.len(), 18);
        // Outward: the triangle normal points away from the cube centre for every face.
        for f in &t.surface_triangles {
            let [a, b, c] = f.map(|i| m.vertices[i]);
            let n = cross(sub(b, a), sub(c, a));
            let g = [
                (a[0] + b[0] + c[0]) / 3.0 - 0.5,
                (a[1] + b[1] + c[1]) / 3.0 - 0.5,
                (a[2] + b[2] + c[2]) / 3.0 - 0.5,
            ];
            assert!(dot(n, g) > 0.0);
        }
    }

    #[test]
    fn rejects_inverted_and_nonmanifold() {
        let mut m = cube();
        m.tets[2].swap(0, 1);
        let e = m.validate().unwrap_err().to_string();
        assert!(e.contains("tetrahedron 2") && e.contains("inverted"), "{e}");
        // Two cubes glued at one vertex: every edge is fine, the vertex is not.
        let mut m = cube();
        let n = m.vertices.len();
        for p in cube().vertices {
            m.vertices.push([p[0] + 1.0, p[1] + 1.0, p[2] + 1.0]);
        }
        // Glue: vertex 0 of the shifted copy is vertex 7 of the first cube.
        let glued: Vec<[usize; 4]> = cube()
            .tets
            .iter()
            .map(|t| t.map(|i| if i == 0 { 7 } else { i + n }))
            .collect();
        m.tets.extend(glued);
        let e = m.validate().unwrap_err().to_string();
        assert!(e.contains("non-manifold at vertex 7"), "{e}");
        let mut m = cube();
        m.tets[0][0] = 99;
        assert!(m.validate().unwrap_err().to_string().contains("vertex 99"));
    }

    #[test]
    fn non_star_shaped_body_is_oriented_from_its_cells() {
        // A U of 7 unit cubes (arms 3 high): no interior point sees the whole boundary, so an
        // orientation "away from an interior point" would fail; ours comes from the cells.
        let cubes = [(0, 0), (1, 0), (2, 0), (0, 1), (0, 2), (2, 1), (2, 2)];
        let one = cube();
        let mut index = HashMap::new();
        let mut vertices = Vec::new();
        let mut tets = Vec::new();
        for (cx, cy) in cubes {
            let mut local = [0usize; 8];
            for (k, p) in one.vertices.iter().enumerate() {
                let key = (p[0] as i64 + cx, p[1] as i64 + cy, p[2] as i64);
                local[k] = *index.entry(key).or_insert_with(|| {
                    vertices.push([key.0 as f64, key.1 as f64, key.2 as f64]);
                    vertices.len() - 1
                });
            }
            // The Kuhn triangulation is translation invariant, hence conforming across faces.
            tets.extend(one.tets.iter().map(|t| t.map(|i| local[i])));
        }
        let m = TetMesh::new(vertices, tets).unwrap();
        let t = m.topology().unwrap();
        assert_eq!(t.surface_euler_characteristic(), 2);
        // Divergence theorem with the triangles' orientation: Σ (origin, triangle) volumes = 7.
        let enclosed: f64 = t
            .surface_triangles
            .iter()
            .map(|f| {
                let [a, b, c] = f.map(|i| m.vertices[i]);
                dot(a, cross(b, c)) / 6.0
            })
            .sum();
        assert!((enclosed - 7.0).abs() < 1e-13 && (m.volume() - 7.0).abs() < 1e-13);
        // Every triangle's normal points away from its own cell.
        for (f, &ti) in t.surface_triangles.iter().zip(&t.surface_triangle_tet) {
            let [a, b, c] = f.map(|i| m.vertices[i]);
            let d = m.tets[ti].iter().find(|v| !f.contains(v)).unwrap();
            assert!(dot(cross(sub(b, a), sub(c, a)), sub(m.vertices[*d], a)) < 0.0);
        }
    }

    #[test]
    fn stretch_scales_volume() {
        let m = cube().stretched([2.0, 0.5, -3.0]).unwrap();
        assert!((m.volume() - 3.0).abs() < 1e-14);
        assert!(cube().stretched([1.0, 0.0, 1.0]).is_err());
    }
}
