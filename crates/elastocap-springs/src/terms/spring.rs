//! Mooney–Rivlin springs, Eq. MicroscopicEnergySpring:
//! $E = \frac{k}{2}\left[(1-\alpha)(2\lambda^{-1} + \lambda^2) + \alpha(\lambda^{-2} + 2\lambda)\right]$,
//! $\lambda = r/r_0$, the energy of an incompressible Mooney–Rivlin rod at uniaxial stretch λ.
//! The bracket is read as the sum of both terms (the printed bracket placement is loose).

use super::{Local, dot, sub};

/// One spring between vertices `i` and `j`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Spring {
    pub i: usize,
    pub j: usize,
    /// Spring constant k.
    pub k: f64,
    /// Rest length r₀ > 0.
    pub r0: f64,
    /// Mooney–Rivlin nonlinearity α (0 gives the neo-Hookean spring).
    pub alpha: f64,
}

/// E(λ)/k, dE/dλ /k and d²E/dλ² /k.
#[inline]
pub(crate) fn profile(alpha: f64, l: f64) -> (f64, f64, f64) {
    let il = 1.0 / l;
    let il2 = il * il;
    // Neo-Hookean part: (2/λ + λ²)/2.
    let mut e = 0.5 * (2.0 * il + l * l);
    let mut d1 = l - il2;
    let mut d2 = 1.0 + 2.0 * il2 * il;
    if alpha != 0.0 {
        // Mooney–Rivlin part: (1/λ² + 2λ)/2, only when the scene asks for it.
        let em = 0.5 * (il2 + 2.0 * l);
        let d1m = 1.0 - il2 * il;
        let d2m = 3.0 * il2 * il2;
        e = (1.0 - alpha) * e + alpha * em;
        d1 = (1.0 - alpha) * d1 + alpha * d1m;
        d2 = (1.0 - alpha) * d2 + alpha * d2m;
    }
    (e, d1, d2)
}

impl Spring {
    /// Energy at positions `pi`, `pj`.
    #[inline]
    pub(crate) fn energy(&self, pi: [f64; 3], pj: [f64; 3]) -> f64 {
        let d = sub(pj, pi);
        let l = dot(d, d).sqrt() / self.r0;
        self.k * profile(self.alpha, l).0
    }

    /// Energy, gradient and Hessian: with u the unit vector from i to j,
    /// ∇_j E = E'(r) u, H_jj = E''(r) uuᵀ + (E'(r)/r)(I − uuᵀ), H_ii = H_jj = −H_ij.
    pub(crate) fn local(&self, p: &[[f64; 3]; 2], hess: bool) -> Local<2> {
        let mut out = Local::zero();
        let d = sub(p[1], p[0]);
        let r = dot(d, d).sqrt();
        let l = r / self.r0;
        let (e, d1, d2) = profile(self.alpha, l);
        out.energy = self.k * e;
        let er = self.k * d1 / self.r0; // dE/dr
        let u = [d[0] / r, d[1] / r, d[2] / r];
        for a in 0..3 {
            out.grad[1][a] = er * u[a];
            out.grad[0][a] = -er * u[a];
        }
        if hess {
            let err = self.k * d2 / (self.r0 * self.r0);
            let t = er / r;
            for a in 0..3 {
                for b in 0..3 {
                    let delta = if a == b { 1.0 } else { 0.0 };
                    let h = err * u[a] * u[b] + t * (delta - u[a] * u[b]);
                    out.hess[0][0][a][b] = h;
                    out.hess[1][1][a][b] = h;
                    out.hess[0][1][a][b] = -h;
                    out.hess[1][0][a][b] = -h;
                }
            }
        }
        out
    }
}

/// A surface bond carrying a pure area tension, E = γ r²/(2√3): on an equilateral triangular
/// lattice the bonds' sum is exactly γ times the area (each triangle has three bonds, each bond
/// two triangles, and √3r²/4 = (3/2)·r²/(2√3)). An isotropic surface energy with no surface
/// elasticity; γ < 0 is the active, dilational case.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct TensionBond {
    pub i: usize,
    pub j: usize,
}

impl TensionBond {
    pub(crate) fn energy(&self, gamma: f64, pi: [f64; 3], pj: [f64; 3]) -> f64 {
        let d = sub(pj, pi);
        gamma * dot(d, d) / (2.0 * 3f64.sqrt())
    }

    pub(crate) fn local(&self, gamma: f64, p: &[[f64; 3]; 2], hess: bool) -> Local<2> {
        let c = gamma / (2.0 * 3f64.sqrt());
        let d = sub(p[1], p[0]);
        let mut out = Local::zero();
        out.energy = c * dot(d, d);
        for a in 0..3 {
            out.grad[1][a] = 2.0 * c * d[a];
            out.grad[0][a] = -2.0 * c * d[a];
        }
        if hess {
            for a in 0..3 {
                out.hess[0][0][a][a] = 2.0 * c;
                out.hess[1][1][a][a] = 2.0 * c;
                out.hess[0][1][a][a] = -2.0 * c;
                out.hess[1][0][a][a] = -2.0 * c;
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
    fn rest_length_is_a_minimum_for_every_alpha() {
        for alpha in [0.0, 0.3, 0.4, 1.0] {
            let (e, d1, d2) = profile(alpha, 1.0);
            assert!((e - 1.5).abs() < 1e-15, "E(1) = 3/2 k");
            assert!(d1.abs() < 1e-15);
            // E''(1) = 3 for the neo-Hookean and 3 for the MR part: Young's modulus 3k/r0².
            assert!((d2 - 3.0).abs() < 1e-14);
        }
    }

    #[test]
    fn gradient_and_hessian_match_central_differences() {
        let s = Spring {
            i: 0,
            j: 1,
            k: 0.013,
            r0: 0.21,
            alpha: 0.4,
        };
        for p in [
            [[0.0, 0.0, 0.0], [0.2, 0.05, -0.03]],
            [[0.1, -0.2, 0.3], [0.25, -0.1, 0.35]],
            [[0.0, 0.0, 0.0], [0.02, 0.01, 0.0]], // strongly compressed
        ] {
            let (eg, eh) = fd_mismatch(|q| s.local(q, true), p, 1e-6);
            assert!(eg < 1e-8 && eh < 1e-6, "{eg} {eh}");
            assert!(asymmetry(&s.local(&p, true)) < 1e-15);
            assert!((s.local(&p, false).energy - s.energy(p[0], p[1])).abs() < 1e-18);
        }
        let t = TensionBond { i: 0, j: 1 };
        let p = [[0.0, 0.1, 0.0], [0.2, 0.05, -0.03]];
        let (eg, eh) = fd_mismatch(|q| t.local(-0.3, q, true), p, 1e-6);
        assert!(eg < 1e-8 && eh < 1e-8, "{eg} {eh}");
    }
}
