//! Element quality and mesh statistics.

use crate::mesh::TetMesh;
use crate::vec3::{cross, dot, norm, sub};

/// A tetrahedron is a sliver (nearly flat) when its smallest dihedral angle is below this, in
/// degrees. 10° is stricter than the 5° often used in the literature (TetGen's `-q` bound on
/// the radius–edge ratio does not exclude slivers at all), so counts here are conservative.
pub const SLIVER_DIHEDRAL_DEG: f64 = 10.0;

/// Outward unit normals of the four faces (face k opposite vertex k), on the stack: the sliver
/// passes call the angle functions below millions of times.
fn unit_face_normals(p: [[f64; 3]; 4]) -> [[f64; 3]; 4] {
    crate::mesh::FACES.map(|f| {
        let c = cross(sub(p[f[1]], p[f[0]]), sub(p[f[2]], p[f[0]]));
        let l = norm(c);
        [c[0] / l, c[1] / l, c[2] / l]
    })
}

/// The six dihedral angles of a tetrahedron in radians, one per edge
/// (01, 02, 03, 12, 13, 23).
///
/// ```
/// // Regular tetrahedron: arccos(1/3) = 70.528779…° at every edge.
/// let s = 1.0 / 2f64.sqrt();
/// let p = [[1.0, 0.0, -s], [-1.0, 0.0, -s], [0.0, 1.0, s], [0.0, -1.0, s]];
/// for d in elastocap_mesh::dihedral_angles(p) {
///     assert!((d.to_degrees() - 70.52877936550931).abs() < 1e-12);
/// }
/// ```
pub fn dihedral_angles(p: [[f64; 3]; 4]) -> [f64; 6] {
    // Outward face normals n_k (face opposite vertex k); the dihedral angle at the edge
    // shared by faces k and l is π − ∠(n_k, n_l).
    let n = unit_face_normals(p);
    let pairs = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];
    // Edge (i, j) is shared by the faces opposite the other two vertices.
    pairs.map(|(i, j)| {
        let others: Vec<usize> = (0..4).filter(|&m| m != i && m != j).collect();
        let c = dot(n[others[0]], n[others[1]]).clamp(-1.0, 1.0);
        std::f64::consts::PI - c.acos()
    })
}

/// The smallest and largest dihedral angles of a tetrahedron in radians (two arccos, not six).
pub fn dihedral_extremes(p: [[f64; 3]; 4]) -> (f64, f64) {
    let n = unit_face_normals(p);
    let (mut c_max, mut c_min) = (-1.0f64, 1.0f64);
    for k in 0..4 {
        for l in k + 1..4 {
            let c = -dot(n[k], n[l]);
            c_max = c_max.max(c);
            c_min = c_min.min(c);
        }
    }
    (c_max.clamp(-1.0, 1.0).acos(), c_min.clamp(-1.0, 1.0).acos())
}

/// The smallest dihedral angle of a tetrahedron in radians (the first of [`dihedral_extremes`]).
pub fn min_dihedral_angle(p: [[f64; 3]; 4]) -> f64 {
    dihedral_extremes(p).0
}

/// Radius ratio 3·r_in/R_circ: 1 for the regular tetrahedron, 0 for a flat one.
///
/// ```
/// // Corner tetrahedron: r_in = 1/(3 + √3), R_circ = √3/2.
/// let p = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
/// let expect = 2.0 * 3f64.sqrt() / (3.0 + 3f64.sqrt());
/// assert!((elastocap_mesh::radius_ratio(p) - expect).abs() < 1e-15);
/// ```
pub fn radius_ratio(p: [[f64; 3]; 4]) -> f64 {
    let (a, b, c) = (sub(p[1], p[0]), sub(p[2], p[0]), sub(p[3], p[0]));
    let six_v = dot(a, cross(b, c));
    if six_v == 0.0 {
        return 0.0;
    }
    let area: f64 = crate::mesh::FACES
        .iter()
        .map(|f| 0.5 * norm(cross(sub(p[f[1]], p[f[0]]), sub(p[f[2]], p[f[0]]))))
        .sum();
    let r_in = 0.5 * six_v.abs() / area;
    // Circumcentre offset: (|a|²(b×c) + |b|²(c×a) + |c|²(a×b)) / (2·6V).
    let (bc, ca, ab) = (cross(b, c), cross(c, a), cross(a, b));
    let (la, lb, lc) = (dot(a, a), dot(b, b), dot(c, c));
    let o = [
        (la * bc[0] + lb * ca[0] + lc * ab[0]) / (2.0 * six_v),
        (la * bc[1] + lb * ca[1] + lc * ab[1]) / (2.0 * six_v),
        (la * bc[2] + lb * ca[2] + lc * ab[2]) / (2.0 * six_v),
    ];
    3.0 * r_in / norm(o)
}

/// Quality figures of a mesh.
#[derive(Clone, Debug, PartialEq)]
pub struct Quality {
    /// Smallest dihedral angle over all tetrahedra, degrees.
    pub min_dihedral_deg: f64,
    /// Largest dihedral angle, degrees.
    pub max_dihedral_deg: f64,
    /// Smallest radius ratio 3r_in/R_circ.
    pub min_radius_ratio: f64,
    /// Mean radius ratio.
    pub mean_radius_ratio: f64,
    /// Histogram of radius ratios in 10 bins of width 0.1 on [0, 1].
    pub radius_ratio_histogram: [usize; 10],
    /// Tetrahedra with a dihedral angle below [`SLIVER_DIHEDRAL_DEG`].
    pub slivers: usize,
    /// Per-tetrahedron radius ratio (the VTU "quality" cell data).
    pub radius_ratios: Vec<f64>,
}

/// Edge statistics: lengths and orientation isotropy.
#[derive(Clone, Debug, PartialEq)]
pub struct EdgeStats {
    /// Number of edges.
    pub count: usize,
    /// Mean edge length.
    pub mean: f64,
    /// Standard deviation of edge lengths.
    pub std: f64,
    /// Smallest and largest edge length.
    pub min: f64,
    /// Largest edge length.
    pub max: f64,
    /// Second-moment tensor ⟨u uᵀ⟩ of unit edge directions (I/3 for isotropic edges).
    pub orientation_tensor: [[f64; 3]; 3],
}

impl EdgeStats {
    /// Largest |⟨u uᵀ⟩ − I/3| entry: the anisotropy of edge orientations.
    pub fn anisotropy(&self) -> f64 {
        let mut m: f64 = 0.0;
        for i in 0..3 {
            for j in 0..3 {
                let target = if i == j { 1.0 / 3.0 } else { 0.0 };
                m = m.max((self.orientation_tensor[i][j] - target).abs());
            }
        }
        m
    }
}

impl TetMesh {
    fn points_of(&self, t: usize) -> [[f64; 3]; 4] {
        self.tets[t].map(|i| self.vertices[i])
    }

    /// Dihedral angles, radius ratios and the sliver count.
    pub fn quality(&self) -> Quality {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        let mut slivers = 0;
        let mut hist = [0usize; 10];
        let mut rr = Vec::with_capacity(self.tets.len());
        for t in 0..self.tets.len() {
            let p = self.points_of(t);
            let d = dihedral_angles(p);
            let (a, b) = d
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                    (a.min(x), b.max(x))
                });
            lo = lo.min(a);
            hi = hi.max(b);
            if a.to_degrees() < SLIVER_DIHEDRAL_DEG {
                slivers += 1;
            }
            let r = radius_ratio(p);
            hist[((r * 10.0) as usize).min(9)] += 1;
            rr.push(r);
        }
        let mean = rr.iter().sum::<f64>() / rr.len().max(1) as f64;
        Quality {
            min_dihedral_deg: lo.to_degrees(),
            max_dihedral_deg: hi.to_degrees(),
            min_radius_ratio: rr.iter().copied().fold(f64::INFINITY, f64::min),
            mean_radius_ratio: mean,
            radius_ratio_histogram: hist,
            slivers,
            radius_ratios: rr,
        }
    }

    /// Edge-length and edge-orientation statistics over the given edges.
    pub fn edge_stats(&self, edges: &[[usize; 2]]) -> EdgeStats {
        let mut s = 0.0;
        let mut s2 = 0.0;
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        let mut m = [[0.0; 3]; 3];
        for e in edges {
            let d = sub(self.vertices[e[1]], self.vertices[e[0]]);
            let l = norm(d);
            s += l;
            s2 += l * l;
            lo = lo.min(l);
            hi = hi.max(l);
            for i in 0..3 {
                for j in 0..3 {
                    m[i][j] += d[i] * d[j] / (l * l);
                }
            }
        }
        let n = edges.len().max(1) as f64;
        let mean = s / n;
        for row in m.iter_mut() {
            for x in row.iter_mut() {
                *x /= n;
            }
        }
        EdgeStats {
            count: edges.len(),
            mean,
            std: (s2 / n - mean * mean).max(0.0).sqrt(),
            min: lo,
            max: hi,
            orientation_tensor: m,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regular_tetrahedron() {
        let s = 1.0 / 2f64.sqrt();
        let p = [
            [1.0, 0.0, -s],
            [-1.0, 0.0, -s],
            [0.0, 1.0, s],
            [0.0, -1.0, s],
        ];
        // arccos(1/3) = 70.528779...°, radius ratio exactly 1.
        for d in dihedral_angles(p) {
            assert!((d - (1.0f64 / 3.0).acos()).abs() < 1e-14);
        }
        assert!((radius_ratio(p) - 1.0).abs() < 1e-14);
    }

    #[test]
    fn corner_tetrahedron() {
        // The corner tetrahedron has three right dihedral angles at the origin's edges and
        // arccos(1/√3) = 54.7356...° at the others.
        let p = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        let d = dihedral_angles(p);
        for k in 0..3 {
            assert!((d[k] - std::f64::consts::FRAC_PI_2).abs() < 1e-14);
        }
        for k in 3..6 {
            assert!((d[k] - (1.0 / 3f64.sqrt()).acos()).abs() < 1e-14);
        }
        assert!((min_dihedral_angle(p) - (1.0 / 3f64.sqrt()).acos()).abs() < 1e-14);
        let (lo, hi) = dihedral_extremes(p);
        assert!((lo - (1.0 / 3f64.sqrt()).acos()).abs() < 1e-14);
        assert!((hi - std::f64::consts::FRAC_PI_2).abs() < 1e-14);
        // r_in = 1/(3+√3), R = √3/2: ratio 3·r_in/R = 2√3/(3+√3).
        let expect = 2.0 * 3f64.sqrt() / (3.0 + 3f64.sqrt());
        assert!((radius_ratio(p) - expect).abs() < 1e-14);
    }
}
