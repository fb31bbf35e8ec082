//! Exact geometric predicates with a symbolic tie-break for co-spherical points.
//!
//! `robust` (Shewchuk's adaptive predicates) decides signs exactly for the given floating-point
//! coordinates. Points projected onto a sphere, or taken from a lattice, are often exactly
//! co-spherical, where `insphere` returns 0. We then break the tie by *simulation of simplicity*
//! on the lifting map: each point is lifted to `|p|² + δ(p)` with infinitesimal weights ordered
//! by the points' lexicographic order (x, then y, then z), so δ of a lexicographically larger
//! point dominates. This turns the Delaunay triangulation into the regular triangulation of
//! generic weights: it is unique (independent of insertion order, since the order is a property
//! of the points, not of their indices), and every cell has positive volume.

use robust::{Coord3D, insphere, orient3d};

#[inline]
fn c(p: &[f64; 3]) -> Coord3D<f64> {
    Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    }
}

/// Six times the signed volume of `(a, b, c, d)`, sign exact: positive when `d` lies on the side
/// of triangle `abc` that its right-handed normal points to (the VTK/gmsh convention).
#[inline]
pub(crate) fn orient(a: &[f64; 3], b: &[f64; 3], cc: &[f64; 3], d: &[f64; 3]) -> f64 {
    // Shewchuk's orient3d is positive for the opposite (left-handed) order.
    -orient3d(c(a), c(b), c(cc), c(d))
}

/// Whether point `e` (index `ie`) lies strictly inside the circumsphere of the positively
/// oriented tetrahedron `t` (indices `it`), with the symbolic tie-break of the module doc.
///
/// Never returns "on the sphere": the answer is a consistent total order.
pub(crate) fn in_sphere_sos(pts: &[[f64; 3]], it: [usize; 4], ie: usize) -> bool {
    // Shewchuk's insphere wants a left-handed tetrahedron: swap the first two.
    let q = [it[1], it[0], it[2], it[3], ie];
    let r = insphere(
        c(&pts[q[0]]),
        c(&pts[q[1]]),
        c(&pts[q[2]]),
        c(&pts[q[3]]),
        c(&pts[q[4]]),
    );
    if r != 0.0 {
        return r > 0.0;
    }
    sos_sign(pts, q) > 0.0
}

/// The sign of the ε-perturbed `insphere(q0..q4)` when its exact value is 0.
///
/// insphere is the 5×5 determinant with rows (x, y, z, w, 1), alternating in its rows, with
/// ∂/∂w_{q4} = −orient3d(q0, q1, q2, q3) (raising the last point's lift moves it outside).
/// Swapping rows j and 4 gives ∂/∂w_{qj} = +orient3d(q with qj replaced by q4). The largest
/// perturbation (lexicographically largest point) whose cofactor is non-zero decides.
fn sos_sign(pts: &[[f64; 3]], q: [usize; 5]) -> f64 {
    let mut order = [0usize, 1, 2, 3, 4];
    let lex = |i: usize, j: usize| {
        let (a, b) = (&pts[q[i]], &pts[q[j]]);
        a[0].total_cmp(&b[0])
            .then(a[1].total_cmp(&b[1]))
            .then(a[2].total_cmp(&b[2]))
    };
    order.sort_by(|&x, &y| lex(y, x));
    for &j in &order {
        let s = if j == 4 {
            -orient3d(c(&pts[q[0]]), c(&pts[q[1]]), c(&pts[q[2]]), c(&pts[q[3]]))
        } else {
            let mut r = [q[0], q[1], q[2], q[3]];
            r[j] = q[4];
            orient3d(c(&pts[r[0]]), c(&pts[r[1]]), c(&pts[r[2]]), c(&pts[r[3]]))
        };
        if s != 0.0 {
            return s;
        }
    }
    // Five coplanar points: cannot occur for a non-degenerate tetrahedron (the j = 4 cofactor is
    // its volume); answer "outside" so the caller's cavity stays as small as possible.
    -1.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orientation_is_right_handed() {
        let o = [0.0, 0.0, 0.0];
        let (x, y, z) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
        assert_eq!(orient(&o, &x, &y, &z), 1.0);
        assert_eq!(orient(&o, &y, &x, &z), -1.0);
    }

    #[test]
    fn insphere_strict_and_tie_break_consistent() {
        // Unit-cube corners are co-spherical: exact insphere is 0, the tie-break must decide,
        // and answer oppositely for the two tetrahedra sharing a face with the point between.
        let pts = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [1.0, 1.0, 1.0],
            [0.1, 0.1, 0.1],
            [5.0, 5.0, 5.0],
        ];
        let t = [0, 1, 2, 3];
        assert!(orient(&pts[0], &pts[1], &pts[2], &pts[3]) > 0.0);
        assert!(in_sphere_sos(&pts, t, 5));
        assert!(!in_sphere_sos(&pts, t, 6));
        // Co-spherical: the answer exists and is the same however the query is phrased
        // (the same tetrahedron given by an even permutation of its vertices).
        let a = in_sphere_sos(&pts, [0, 1, 2, 3], 4);
        let b = in_sphere_sos(&pts, [1, 0, 3, 2], 4);
        let d = in_sphere_sos(&pts, [2, 3, 0, 1], 4);
        assert_eq!(a, b);
        assert_eq!(a, d);
    }
}
