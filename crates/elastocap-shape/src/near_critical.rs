//! Transition lines next to the critical point, from the Taylor series of $\tilde F$ about the
//! sphere (the Landau expansion carried to high order).
//!
//! At $\lambda_0 = 1$ write $\tilde F(1 + \epsilon) - \tilde F(1) = \sum_{k\ge2} A_k\epsilon^k$,
//! $A_k = P_k + \tilde\gamma_R S_k$ (exact coefficients from [`Tps`], here to order
//! [`ORDER`]). Close to the critical point ($A_2 = A_3 = 0$) the minima that coexist or vanish
//! merge at $\epsilon = 0$, and the equations in $\lambda$ (equal energies, $\tilde F' = 0$) become
//! degenerate: the coexistence band narrows like $\Delta p^2$. Dividing the trivial factors out
//! leaves systems that stay regular through the critical point, solved at fixed $p$ by Newton with
//! exact derivatives in all unknowns:
//!
//! - sphere–worm and sphere–pancake lines ($\tilde F(\epsilon) = \tilde F(0)$, $\tilde F'(\epsilon)
//!   = 0$): with $G(\epsilon) = \sum_{k\ge2}A_k\epsilon^{k-2}$, solve $G = G' = 0$ in
//!   $(\tilde\gamma_R, \epsilon)$; Landau: $r = w^2/(4u)$, $\epsilon = w/(2u)$;
//! - spinodals of the worm or pancake ($\tilde F' = \tilde F'' = 0$, $\epsilon \ne 0$): with
//!   $\tilde F' = \epsilon H(\epsilon)$, $H = \sum_{k\ge2}kA_k\epsilon^{k-2}$, solve $H = H' = 0$;
//!   Landau: $r = 9w^2/(32u)$, $\epsilon = 3w/(8u)$;
//! - the pancake–worm line (minima at $s \mp d$): the even and odd parts of $H(s \pm d)$ and the
//!   energy difference, expanded in $q = d^2$ with the $O(q^0)$ parts that duplicate the other
//!   two equations removed, in $(\tilde\gamma_R, s, q)$; Landau with the quintic term
//!   $v = A_5$: $r = -2uq$, $w = vq$, so the line leaves the critical point along
//!   $w/r = -v/(2u)$, not along $w = 0$.
//!
//! The Jacobians at the critical point are $\det = 2S_2A_4$, $16S_2A_4$ and
//! $96A_4(S_3A_4 - S_2A_5/2)$ (with the factors of each system), non-zero for the models here.

use crate::Ellipsoid;
use crate::material::StrainEnergy;
use crate::tps::Tps;

/// Order of the series about the sphere. The coefficients of the energies here grow like
/// $k^2$ (radius of convergence 1 in $\epsilon$, singularities at $\lambda = 0$), so at the
/// handover $|\epsilon| \le 0.2$ the truncation is below $24^2\cdot0.2^{24} \approx 10^{-14}$ of
/// the leading terms, and below $10^{-30}$ within $|\epsilon| < 0.02$.
pub(crate) const ORDER: usize = 24;

/// Largest $|\epsilon|$ (or $|s| + d$) at which the series replaces the full energy.
pub(crate) const MAX_EPS: f64 = 0.2;

/// Which degenerate system a line obeys near the critical point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Branch {
    /// A non-sphere minimum of the sphere's energy: unknowns $(\tilde\gamma_R, \epsilon)$.
    SphereCoexistence,
    /// A non-sphere fold: unknowns $(\tilde\gamma_R, \epsilon)$.
    Fold,
    /// Pancake and worm of equal energy: unknowns $(\tilde\gamma_R, s, q)$.
    TwoMinima,
}

/// The coefficients $P_k$, $S_k$ about $\lambda = 1$ for one body.
pub(crate) struct Local {
    p: [f64; ORDER],
    s: [f64; ORDER],
}

impl Local {
    pub(crate) fn new<M: StrainEnergy>(e: &Ellipsoid<M>) -> Self {
        let (p, s) = e.parts(Tps::<ORDER>::variable(1.0));
        Local { p: p.c, s: s.c }
    }
}

/// Value and first two derivatives of $\sum_m c_m x^m$.
fn poly3(c: &[f64], x: f64) -> [f64; 3] {
    let (mut f, mut f1, mut f2) = (0.0, 0.0, 0.0);
    for &ck in c.iter().rev() {
        f2 = f2 * x + 2.0 * f1;
        f1 = f1 * x + f;
        f = f * x + ck;
    }
    [f, f1, f2]
}

/// Taylor coefficients about `x` of $\sum_m c_m t^m$ (a polynomial shift).
fn shift(c: &[f64], x: f64) -> Vec<f64> {
    let mut b = c.to_vec();
    let n = b.len();
    // Repeated synthetic division by (t − x).
    for i in 0..n {
        for j in (i..n - 1).rev() {
            b[j] += x * b[j + 1];
        }
    }
    b
}

/// Residuals and Jacobian in the non-γ unknowns for the series coefficients `a`
/// (`a[k]` multiplies $\epsilon^k$), at `v` (ε, or (s, q)).
fn system(branch: Branch, a: &[f64], v: [f64; 2]) -> ([f64; 3], [[f64; 2]; 3]) {
    match branch {
        Branch::SphereCoexistence => {
            let g = poly3(&a[2..], v[0]);
            ([g[0], g[1], 0.0], [[g[1], 0.0], [g[2], 0.0], [0.0, 0.0]])
        }
        Branch::Fold => {
            let h: Vec<f64> = (2..a.len()).map(|k| k as f64 * a[k]).collect();
            let d = poly3(&h, v[0]);
            ([d[0], d[1], 0.0], [[d[1], 0.0], [d[2], 0.0], [0.0, 0.0]])
        }
        Branch::TwoMinima => {
            let (s, q) = (v[0], v[1]);
            let h: Vec<f64> = (2..a.len()).map(|k| k as f64 * a[k]).collect();
            let b = shift(&h, s);
            let n = b.len();
            let bb = |i: usize| if i < n { b[i] } else { 0.0 };
            let (mut e1, mut e1s, mut e1q) = (0.0, 0.0, 0.0);
            let (mut e2, mut e2s, mut e2q) = (0.0, 0.0, 0.0);
            let (mut e3, mut e3s, mut e3q) = (0.0, 0.0, 0.0);
            let mut qj = 1.0; // q^j
            let mut qj1 = 0.0; // j q^(j−1)
            for j in 0..n.div_ceil(2) + 1 {
                let jf = j as f64;
                e1 += bb(2 * j) * qj;
                e1s += (2.0 * jf + 1.0) * bb(2 * j + 1) * qj;
                e1q += bb(2 * j) * qj1;
                e2 += bb(2 * j + 1) * qj;
                e2s += (2.0 * jf + 2.0) * bb(2 * j + 2) * qj;
                e2q += bb(2 * j + 1) * qj1;
                if j >= 1 {
                    // E3 = Σ_{j≥1} q^{j−1} c_j, c_j = b_{2j−1}(1/(2j+1) − 1/3) − 2j s b_{2j}/(2j+1):
                    // (E_F − s E1 − q E2/3)/q with E_F = [F(s+d) − F(s−d)]/(2d).
                    let c = bb(2 * j - 1) * (1.0 / (2.0 * jf + 1.0) - 1.0 / 3.0)
                        - 2.0 * jf * s * bb(2 * j) / (2.0 * jf + 1.0);
                    let cs = -(2.0 * jf / 3.0) * bb(2 * j) - 2.0 * jf * s * bb(2 * j + 1);
                    let qm = qpow(q, j - 1);
                    e3 += c * qm;
                    e3s += cs * qm;
                    if j >= 2 {
                        e3q += (jf - 1.0) * c * qpow(q, j - 2);
                    }
                }
                qj1 = (jf + 1.0) * qj;
                qj *= q;
            }
            ([e1, e2, e3], [[e1s, e1q], [e2s, e2q], [e3s, e3q]])
        }
    }
}

fn qpow(q: f64, n: usize) -> f64 {
    q.powi(n as i32)
}

/// Solves the 3×3 system `m x = r` by Gaussian elimination with partial pivoting.
fn solve3(mut m: [[f64; 3]; 3], mut r: [f64; 3]) -> Option<[f64; 3]> {
    for c in 0..3 {
        let piv = (c..3).max_by(|&i, &j| m[i][c].abs().total_cmp(&m[j][c].abs()))?;
        if m[piv][c] == 0.0 || !m[piv][c].is_finite() {
            return None;
        }
        m.swap(c, piv);
        r.swap(c, piv);
        for i in c + 1..3 {
            let f = m[i][c] / m[c][c];
            let pivot_row = m[c];
            for (mik, mck) in m[i].iter_mut().zip(pivot_row).skip(c) {
                *mik -= f * mck;
            }
            r[i] -= f * r[c];
        }
    }
    let mut x = [0.0; 3];
    for c in (0..3).rev() {
        let mut acc = r[c];
        for k in c + 1..3 {
            acc -= m[c][k] * x[k];
        }
        x[c] = acc / m[c][c];
    }
    Some(x)
}

/// Newton on the branch's system at one body: returns $(\tilde\gamma_R, v)$ from the guess.
pub(crate) fn solve(loc: &Local, branch: Branch, g: f64, v: [f64; 2]) -> Option<(f64, [f64; 2])> {
    let (mut g, mut v) = (g, v);
    let three = branch == Branch::TwoMinima;
    let mut last = f64::INFINITY;
    for _ in 0..60 {
        let (rp, jp) = system(branch, &loc.p, v);
        let (rs, js) = system(branch, &loc.s, v);
        let r: [f64; 3] = std::array::from_fn(|i| rp[i] + g * rs[i]);
        let mut m = [[0.0; 3]; 3];
        for i in 0..3 {
            m[i][0] = rs[i];
            m[i][1] = jp[i][0] + g * js[i][0];
            m[i][2] = jp[i][1] + g * js[i][1];
        }
        if !three {
            // Two unknowns: pad with the identity in the unused one.
            m[2] = [0.0, 0.0, 1.0];
        }
        let dx = solve3(m, r)?;
        g -= dx[0];
        v[0] -= dx[1];
        if three {
            v[1] -= dx[2];
        }
        if !(g.is_finite() && v[0].is_finite() && v[1].is_finite()) || v[0].abs() > MAX_EPS {
            return None;
        }
        let size = (dx[0] / g.abs().max(1.0))
            .abs()
            .max(dx[1].abs())
            .max(dx[2].abs());
        // Converged, or quadratic convergence has reached the rounding floor.
        if size <= 1e-16 || (size < 1e-12 && size >= 0.5 * last) {
            return Some((g, v));
        }
        last = size;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shift_is_a_taylor_expansion() {
        // (1 + t)^3 about t = 2: 27 + 27 u + 9 u^2 + u^3.
        let b = shift(&[1.0, 3.0, 3.0, 1.0], 2.0);
        assert_eq!(b, vec![27.0, 27.0, 9.0, 1.0]);
        let d = poly3(&[1.0, 3.0, 3.0, 1.0], 2.0);
        assert_eq!(d, [27.0, 27.0, 18.0]);
    }

    /// Landau quartic F = rε² − wε³ + uε⁴ with γ̃ entering through `s_row`.
    fn quartic(r: f64, w: f64, u: f64, s_row: [f64; 5]) -> Local {
        let mut p = [0.0; ORDER];
        let mut s = [0.0; ORDER];
        p[2] = r;
        p[3] = -w;
        p[4] = u;
        s[..5].copy_from_slice(&s_row);
        Local { p, s }
    }

    // Closed forms of Eq. LandauFreeEnergy (h = 0), exact for a quartic; Newton to rounding.
    const TOL: f64 = 1e-14;

    #[test]
    fn sphere_coexistence_is_r_equals_w2_over_4u() {
        let (r0, w, u) = (0.3, 0.2, 1.5);
        let loc = quartic(r0, w, u, [0.0, 0.0, 1.0, 0.0, 0.0]); // r = r0 + γ
        let (g, v) = solve(&loc, Branch::SphereCoexistence, 0.0, [0.05, 0.0]).unwrap();
        assert!((r0 + g - w * w / (4.0 * u)).abs() < TOL, "{g}");
        assert!((v[0] - w / (2.0 * u)).abs() < TOL, "{v:?}");
    }

    #[test]
    fn fold_is_r_equals_9w2_over_32u() {
        let (r0, w, u) = (0.3, 0.2, 1.5);
        let loc = quartic(r0, w, u, [0.0, 0.0, 1.0, 0.0, 0.0]);
        let (g, v) = solve(&loc, Branch::Fold, 0.0, [0.05, 0.0]).unwrap();
        assert!((r0 + g - 9.0 * w * w / (32.0 * u)).abs() < TOL, "{g}");
        assert!((v[0] - 3.0 * w / (8.0 * u)).abs() < TOL, "{v:?}");
    }

    #[test]
    fn two_minima_of_the_symmetric_quartic() {
        // w = w0 − γ: equal minima at ±√(−r/(2u)) exactly when w = 0.
        let (r0, w0, u) = (-0.02, 0.1, 1.5);
        let loc = quartic(r0, w0, u, [0.0, 0.0, 0.0, 1.0, 0.0]);
        let (g, v) = solve(&loc, Branch::TwoMinima, 0.05, [0.01, 0.005]).unwrap();
        assert!((g - w0).abs() < TOL, "{g}");
        assert!(
            v[0].abs() < TOL && (v[1] + r0 / (2.0 * u)).abs() < TOL,
            "{v:?}"
        );
    }

    #[test]
    fn two_minima_system_on_a_landau_quintic() {
        // F = rε² − wε³ + uε⁴ + vε⁵ with minima at ±d and equal energies when w = v d² (to
        // leading order); check the residuals vanish at an exactly constructed pair instead:
        // H(ε) = 2A2 + 3A3 ε + 4A4 ε² with roots s ± d, and F(s+d) = F(s−d).
        let (s, d) = (0.0, 0.1);
        let a = [0.0, 0.0, -2.0 * d * d, 0.0, 1.0]; // H = 4(ε² − d²), symmetric
        let (r, _) = system(Branch::TwoMinima, &a, [s, d * d]);
        assert!(r.iter().all(|x| x.abs() < 1e-15), "{r:?}");
    }
}
