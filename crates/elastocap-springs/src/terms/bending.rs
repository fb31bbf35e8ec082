//! The discrete bending energy, Eq. DiscreteBending, after Boal and Rao:
//! $E = \kappa_m (1 - \mathbf n_\alpha\cdot\mathbf n_\beta)$ for each pair of surface triangles
//! sharing an edge, or, with a reference angle θ₀ (the rest mesh is faceted and so not
//! bending-free), $E = \kappa_m (1 - \cos(\theta - \theta_0))$ with θ the signed angle between
//! the normals.
//!
//! A pair is stored as [a, b, c, d]: the shared edge a → b in the first triangle's
//! counter-clockwise order, c the first triangle's third vertex, d the second's. The normals are
//! m₁ = (b − a) × (c − a) and m₂ = (a − b) × (d − b) (both outward for a consistently oriented
//! surface), and sin θ = (n₁ × n₂)·ê with ê the unit vector along a → b.
//!
//! Derivatives go through the intermediate vectors u = (m₁, m₂, e): with J = ∂u/∂x,
//! H = Jᵀ H_u J + Σ_k (∂E/∂u_k) ∂²u_k/∂x², where the last term is constant in the cross
//! products. The flat form's H_u is closed-form; the reference-angle form's comes from exact
//! forward-mode second derivatives ([`super::hd`]).

use super::hd::Hd;
use super::{Local, M3, cross, dot, norm, skew, sub};

/// One pair of surface triangles.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Pair {
    pub v: [usize; 4],
    /// cos θ₀ and sin θ₀ of the reference angle ((1, 0) for the paper's flat reference).
    pub c0: f64,
    pub s0: f64,
}

/// (m₁, m₂, e) of the pair at positions p.
#[inline]
fn intermediates(p: &[[f64; 3]; 4]) -> ([f64; 3], [f64; 3], [f64; 3]) {
    let [a, b, c, d] = *p;
    let m1 = cross(sub(b, a), sub(c, a));
    let m2 = cross(sub(a, b), sub(d, b));
    (m1, m2, sub(b, a))
}

/// cos θ and sin θ at positions p.
pub(crate) fn angle(p: &[[f64; 3]; 4]) -> (f64, f64) {
    let (m1, m2, e) = intermediates(p);
    let (l1, l2, le) = (norm(m1), norm(m2), norm(e));
    (
        dot(m1, m2) / (l1 * l2),
        dot(cross(m1, m2), e) / (l1 * l2 * le),
    )
}

impl Pair {
    pub(crate) fn energy(&self, kappa: f64, p: &[[f64; 3]; 4]) -> f64 {
        let (c, s) = angle(p);
        kappa * (1.0 - self.c0 * c - self.s0 * s)
    }

    /// Gradient and Hessian in u = (m₁, m₂, e) (9 components), energy first.
    fn in_intermediates(
        &self,
        kappa: f64,
        p: &[[f64; 3]; 4],
        force_ad: bool,
    ) -> (f64, [f64; 9], [[f64; 9]; 9]) {
        let (m1, m2, e) = intermediates(p);
        if self.s0 == 0.0 && self.c0 == 1.0 && !force_ad {
            // E = κ(1 − n₁·n₂): ∂C/∂m₁ = P₁n₂/|m₁|, ∂²C/∂m₁² = −[n₂n₁ᵀ + n₁n₂ᵀ + C(I − 3n₁n₁ᵀ)]/|m₁|²,
            // ∂²C/∂m₁∂m₂ = P₁P₂/(|m₁||m₂|), P = I − nnᵀ.
            let (l1, l2) = (norm(m1), norm(m2));
            let n1 = [m1[0] / l1, m1[1] / l1, m1[2] / l1];
            let n2 = [m2[0] / l2, m2[1] / l2, m2[2] / l2];
            let cth = dot(n1, n2);
            let mut g = [0.0; 9];
            let mut h = [[0.0; 9]; 9];
            let proj = |n: [f64; 3]| -> M3 {
                let mut pm = [[0.0; 3]; 3];
                for i in 0..3 {
                    for j in 0..3 {
                        pm[i][j] = if i == j { 1.0 } else { 0.0 } - n[i] * n[j];
                    }
                }
                pm
            };
            let (p1, p2) = (proj(n1), proj(n2));
            for i in 0..3 {
                g[i] = -kappa * (n2[i] - cth * n1[i]) / l1;
                g[3 + i] = -kappa * (n1[i] - cth * n2[i]) / l2;
            }
            for i in 0..3 {
                for j in 0..3 {
                    let delta = if i == j { 1.0 } else { 0.0 };
                    h[i][j] = kappa
                        * (n2[i] * n1[j] + n1[i] * n2[j] + cth * (delta - 3.0 * n1[i] * n1[j]))
                        / (l1 * l1);
                    h[3 + i][3 + j] = kappa
                        * (n1[i] * n2[j] + n2[i] * n1[j] + cth * (delta - 3.0 * n2[i] * n2[j]))
                        / (l2 * l2);
                    let mut pp = 0.0;
                    for k in 0..3 {
                        pp += p1[i][k] * p2[k][j];
                    }
                    h[i][3 + j] = -kappa * pp / (l1 * l2);
                    h[3 + j][i] = h[i][3 + j];
                }
            }
            return (kappa * (1.0 - cth), g, h);
        }
        let u: [Hd<9>; 9] = std::array::from_fn(|k| {
            let val = if k < 3 {
                m1[k]
            } else if k < 6 {
                m2[k - 3]
            } else {
                e[k - 6]
            };
            Hd::var(k, val)
        });
        let dot3 = |a: &[Hd<9>], b: &[Hd<9>]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let (a1, a2, ae) = (&u[0..3], &u[3..6], &u[6..9]);
        let l1 = dot3(a1, a1).sqrt();
        let l2 = dot3(a2, a2).sqrt();
        let le = dot3(ae, ae).sqrt();
        let x = [
            a1[1] * a2[2] - a1[2] * a2[1],
            a1[2] * a2[0] - a1[0] * a2[2],
            a1[0] * a2[1] - a1[1] * a2[0],
        ];
        let cth = dot3(a1, a2) / (l1 * l2);
        let sth = dot3(&x, ae) / (l1 * l2 * le);
        let f = (Hd::cst(1.0) - cth * self.c0 - sth * self.s0) * kappa;
        (f.v, f.g, f.h)
    }

    pub(crate) fn local(&self, kappa: f64, p: &[[f64; 3]; 4], hess: bool) -> Local<4> {
        self.local_impl(kappa, p, hess, false)
    }

    fn local_impl(&self, kappa: f64, p: &[[f64; 3]; 4], hess: bool, force_ad: bool) -> Local<4> {
        let [a, b, c, d] = *p;
        let (f, gu, hu) = self.in_intermediates(kappa, p, force_ad);
        // J blocks: ∂m₁/∂(a, b, c, d) = ([c−b]ₓ, −[c−a]ₓ, [b−a]ₓ, 0),
        // ∂m₂/∂(a, b, c, d) = (−[d−b]ₓ, [d−a]ₓ, 0, [a−b]ₓ), ∂e/∂(a, b, c, d) = (−I, I, 0, 0).
        let z = [[0.0; 3]; 3];
        let id = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let neg = |m: M3| -> M3 { m.map(|r| r.map(|v| -v)) };
        let j1 = [skew(sub(c, b)), neg(skew(sub(c, a))), skew(sub(b, a)), z];
        let j2 = [neg(skew(sub(d, b))), skew(sub(d, a)), z, skew(sub(a, b))];
        let je = [neg(id), id, z, z];
        let jac = [j1, j2, je]; // jac[block][vertex] is 3 × 3
        let mut out = Local::zero();
        out.energy = f;
        for v in 0..4 {
            for i in 0..3 {
                let mut s = 0.0;
                for blk in 0..3 {
                    for k in 0..3 {
                        s += gu[3 * blk + k] * jac[blk][v][k][i];
                    }
                }
                out.grad[v][i] = s;
            }
        }
        if !hess {
            return out;
        }
        // Jᵀ H_u J: first T = H_u J (9 × 12), then Jᵀ T.
        let mut t = [[[0.0; 3]; 4]; 9]; // t[r][v][j]
        for r in 0..9 {
            for v in 0..4 {
                for jj in 0..3 {
                    let mut s = 0.0;
                    for blk in 0..3 {
                        for k in 0..3 {
                            s += hu[r][3 * blk + k] * jac[blk][v][k][jj];
                        }
                    }
                    t[r][v][jj] = s;
                }
            }
        }
        for v in 0..4 {
            for w in 0..4 {
                for i in 0..3 {
                    for jj in 0..3 {
                        let mut s = 0.0;
                        for blk in 0..3 {
                            for k in 0..3 {
                                s += jac[blk][v][k][i] * t[3 * blk + k][w][jj];
                            }
                        }
                        out.hess[v][w][i][jj] = s;
                    }
                }
            }
        }
        // Σ g·∂²m: for g·((B − O) × (C − O)) over (O, B, C): H_BC = −[g]ₓ, H_CB = [g]ₓ,
        // H_OB = −[g]ₓ, H_BO = [g]ₓ, H_OC = [g]ₓ, H_CO = −[g]ₓ.
        let mut add = |o: usize, bb: usize, cc: usize, g: [f64; 3]| {
            let s = skew(g);
            for i in 0..3 {
                for jj in 0..3 {
                    out.hess[bb][cc][i][jj] -= s[i][jj];
                    out.hess[cc][bb][i][jj] += s[i][jj];
                    out.hess[o][bb][i][jj] -= s[i][jj];
                    out.hess[bb][o][i][jj] += s[i][jj];
                    out.hess[o][cc][i][jj] += s[i][jj];
                    out.hess[cc][o][i][jj] -= s[i][jj];
                }
            }
        };
        add(0, 1, 2, [gu[0], gu[1], gu[2]]);
        add(1, 0, 3, [gu[3], gu[4], gu[5]]);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::terms::testutil::{asymmetry, fd_mismatch};

    fn sample() -> [[f64; 3]; 4] {
        // A hinge bent by about 25°, slightly irregular.
        [
            [0.0, 0.0, 0.0],
            [1.0, 0.05, 0.02],
            [0.45, 0.9, 0.1],
            [0.55, -0.85, 0.42],
        ]
    }

    #[test]
    fn flat_form_matches_central_differences() {
        let pair = Pair {
            v: [0, 1, 2, 3],
            c0: 1.0,
            s0: 0.0,
        };
        let p = sample();
        let (eg, eh) = fd_mismatch(|q| pair.local(2.5, q, true), p, 1e-6);
        assert!(eg < 1e-8 && eh < 1e-7, "{eg} {eh}");
        assert!(asymmetry(&pair.local(2.5, &p, true)) < 1e-12);
        let (c, _) = angle(&p);
        assert!((pair.local(2.5, &p, false).energy - 2.5 * (1.0 - c)).abs() < 1e-15);
    }

    #[test]
    fn reference_angle_form_matches_central_differences_and_vanishes_at_rest() {
        let p = sample();
        let (c, s) = angle(&p);
        let pair = Pair {
            v: [0, 1, 2, 3],
            c0: c,
            s0: s,
        };
        let l = pair.local(2.5, &p, true);
        assert!(l.energy.abs() < 1e-15);
        assert!(l.grad.iter().flatten().all(|g| g.abs() < 1e-14));
        let mut q = p;
        q[3][2] += 0.2;
        let (eg, eh) = fd_mismatch(|x| pair.local(2.5, x, true), q, 1e-6);
        assert!(eg < 1e-8 && eh < 1e-7, "{eg} {eh}");
        // Same value as the flat form's closed form when θ₀ = 0.
        let flat = Pair {
            v: [0, 1, 2, 3],
            c0: 1.0,
            s0: 0.0,
        };
        let (a, b) = (
            flat.local_impl(1.0, &q, true, true),
            flat.local(1.0, &q, true),
        );
        for v in 0..4 {
            for w in 0..4 {
                for i in 0..3 {
                    for j in 0..3 {
                        assert!((a.hess[v][w][i][j] - b.hess[v][w][i][j]).abs() < 1e-13);
                    }
                }
            }
        }
    }

    #[test]
    fn sign_of_the_angle_follows_convexity() {
        // Convex hinge (d below the plane of a, b, c when normals point up): θ > 0.
        let p = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.5, 1.0, 0.0],
            [0.5, -1.0, -0.3],
        ];
        let (c, s) = angle(&p);
        assert!(c < 1.0 && c > 0.9);
        assert!(s.abs() > 0.1);
        let mut q = p;
        q[3][2] = 0.3;
        let (_, s2) = angle(&q);
        assert!(s2 * s < 0.0, "opposite fold, opposite sign");
    }
}
