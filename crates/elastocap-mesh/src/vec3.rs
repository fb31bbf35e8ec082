//! Small vector helpers on `[f64; 3]`, the one home for them in the mesh code (and for the
//! crates built on meshes).
//!
//! Plain component formulas in a fixed order, so results are bit-for-bit reproducible (the
//! generated meshes are pinned bit for bit); `nalgebra` would be an extra dependency for four
//! one-liners.

/// `a − b`.
#[inline]
pub fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `a · b`, summed x, y, z.
#[inline]
pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `a × b` (right-handed).
#[inline]
pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `|a|` = √(a · a).
#[inline]
pub fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

/// `|a − b|²`.
#[inline]
pub fn dist2(a: [f64; 3], b: [f64; 3]) -> f64 {
    let d = sub(a, b);
    dot(d, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn right_handed_basis_and_lagrange_identity() {
        let (x, y, z) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
        assert_eq!(cross(x, y), z);
        assert_eq!(cross(y, z), x);
        assert_eq!(cross(z, x), y);
        // Integers: every identity holds exactly.
        let (a, b) = ([3.0, -1.0, 2.0], [-4.0, 5.0, 7.0]);
        let c = cross(a, b);
        assert_eq!((dot(c, a), dot(c, b)), (0.0, 0.0));
        // |a × b|² = |a|²|b|² − (a · b)²
        assert_eq!(dot(c, c), dot(a, a) * dot(b, b) - dot(a, b).powi(2));
        assert_eq!(cross(b, a), c.map(|v| -v));
        assert_eq!(norm([3.0, 4.0, 12.0]), 13.0);
        assert_eq!(dist2(a, b), dot(sub(a, b), sub(a, b)));
        assert_eq!(sub(a, b), [7.0, -6.0, -5.0]);
    }
}
