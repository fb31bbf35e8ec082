//! The tetrahedron volume penalty, Eq. VolumeConstraint: $E = B_m (V_t - V_t^0)^2$ with the
//! signed volume $V = \frac16 (b-a)\cdot((c-a)\times(d-a))$, so that an inverted tetrahedron
//! (V < 0) is seen as one and reported, never hidden by |V|.

use super::{Local, M3, cross, dot, skew, sub};

/// One tetrahedron [a, b, c, d] with rest volume V⁰ > 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Tet {
    pub v: [usize; 4],
    pub v0: f64,
}

/// Signed volume of [a, b, c, d].
#[inline]
pub(crate) fn signed_volume(p: &[[f64; 3]; 4]) -> f64 {
    dot(sub(p[1], p[0]), cross(sub(p[2], p[0]), sub(p[3], p[0]))) / 6.0
}

/// Gradient of the signed volume with respect to the four vertices.
#[inline]
fn volume_gradient(p: &[[f64; 3]; 4]) -> [[f64; 3]; 4] {
    let (b, c, d) = (sub(p[1], p[0]), sub(p[2], p[0]), sub(p[3], p[0]));
    let gb = cross(c, d);
    let gc = cross(d, b);
    let gd = cross(b, c);
    let mut g = [[0.0; 3]; 4];
    for k in 0..3 {
        g[1][k] = gb[k] / 6.0;
        g[2][k] = gc[k] / 6.0;
        g[3][k] = gd[k] / 6.0;
        g[0][k] = -(g[1][k] + g[2][k] + g[3][k]);
    }
    g
}

impl Tet {
    pub(crate) fn energy(&self, b_m: f64, p: &[[f64; 3]; 4]) -> f64 {
        let dv = signed_volume(p) - self.v0;
        b_m * dv * dv
    }

    /// H = 2B ∇V∇Vᵀ + 2B(V − V⁰)∇²V; ∇²V couples vertex pairs through the cross-product matrix of
    /// the difference of the other two vertices.
    pub(crate) fn local(&self, b_m: f64, p: &[[f64; 3]; 4], hess: bool) -> Local<4> {
        let mut out = Local::zero();
        let dv = signed_volume(p) - self.v0;
        out.energy = b_m * dv * dv;
        let g = volume_gradient(p);
        for a in 0..4 {
            for k in 0..3 {
                out.grad[a][k] = 2.0 * b_m * dv * g[a][k];
            }
        }
        if hess {
            // ∂²V/∂x_a∂x_b for a ≠ b: with (a, b, c, d) an even permutation of (0, 1, 2, 3),
            // ∂_a ∂_b V = [x_c − x_d]ₓ/6 (and its transpose for (b, a)).
            let c2 = 2.0 * b_m * dv / 6.0;
            let second = |a: usize, b: usize| -> M3 {
                // the remaining two vertices in the order making (a, b, c, d) even
                let (c, d) = match (a, b) {
                    (0, 1) => (2, 3),
                    (0, 2) => (3, 1),
                    (0, 3) => (1, 2),
                    (1, 2) => (0, 3),
                    (1, 3) => (2, 0),
                    (2, 3) => (0, 1),
                    (1, 0) => (3, 2),
                    (2, 0) => (1, 3),
                    (3, 0) => (2, 1),
                    (2, 1) => (3, 0),
                    (3, 1) => (0, 2),
                    (3, 2) => (1, 0),
                    _ => (a, a),
                };
                if c == a {
                    return [[0.0; 3]; 3];
                }
                skew(sub(p[c], p[d]))
            };
            for a in 0..4 {
                for b in 0..4 {
                    let s = second(a, b);
                    for i in 0..3 {
                        for j in 0..3 {
                            out.hess[a][b][i][j] = 2.0 * b_m * g[a][i] * g[b][j] + c2 * s[i][j];
                        }
                    }
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::terms::testutil::{asymmetry, fd_mismatch};

    #[test]
    fn unit_corner_tet_has_volume_one_sixth_and_sign() {
        let p = [[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert!((signed_volume(&p) - 1.0 / 6.0).abs() < 1e-16);
        let q = [p[0], p[2], p[1], p[3]];
        assert!((signed_volume(&q) + 1.0 / 6.0).abs() < 1e-16);
    }

    #[test]
    fn gradient_and_hessian_match_central_differences() {
        let t = Tet {
            v: [0, 1, 2, 3],
            v0: 1.0 / 6.0,
        };
        let p = [
            [0.01, -0.02, 0.03],
            [1.1, 0.05, -0.1],
            [0.1, 0.9, 0.07],
            [-0.05, 0.12, 1.2],
        ];
        let (eg, eh) = fd_mismatch(|q| t.local(5e4, q, true), p, 1e-6);
        assert!(eg < 1e-8 && eh < 1e-7, "{eg} {eh}");
        assert!(asymmetry(&t.local(5e4, &p, true)) < 1e-14);
        // Inverted: the penalty sees V < 0 and pushes back through zero.
        let inv = [p[0], p[2], p[1], p[3]];
        let l = t.local(1.0, &inv, true);
        assert!(l.energy > (1.0f64 / 6.0).powi(2));
        let (eg, eh) = fd_mismatch(|q| t.local(1.0, q, true), inv, 1e-6);
        assert!(eg < 1e-8 && eh < 1e-7, "{eg} {eh}");
    }
}
