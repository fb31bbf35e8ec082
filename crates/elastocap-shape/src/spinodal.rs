//! Spinodals (folds) of the effective energy: $\tilde F' = \tilde F'' = 0$.
//!
//! $\tilde F = P(\lambda) + \tilde\gamma_R S(\lambda)$ is linear in $\tilde\gamma_R$, so
//! $\tilde F' = 0$ gives $\tilde\gamma_R = -P'/S'$, and $\tilde F'' = 0$ becomes one equation in
//! $\lambda$ alone, $\psi(\lambda) = P''S' - P'S'' = 0$, solved by Newton with the exact
//! $\psi'$ from the series arithmetic. The phase diagrams trace spinodal lines with it; the
//! critical end point ([`crate::critical_end_point_along`]) solves $\psi = \psi' = 0$.

use crate::Ellipsoid;
use crate::material::StrainEnergy;
use crate::tps::Tps;

/// $\psi = P''S' - P'S''$ at `x` with its first three $\lambda$-derivatives, the
/// $\tilde\gamma_R = -P'/S'$ that makes `x` stationary, and $S'$:
/// `(ψ, ψ', ψ'', ψ''', −P'/S', S')`.
pub(crate) fn psi(e: &Ellipsoid<impl StrainEnergy>, x: f64) -> (f64, f64, f64, f64, f64, f64) {
    let (p, s) = e.parts(Tps::<6>::variable(x));
    let d = |t: &Tps<6>, k: usize| t.derivative(k);
    let (p1, p2, p3, p4, p5) = (d(&p, 1), d(&p, 2), d(&p, 3), d(&p, 4), d(&p, 5));
    let (s1, s2, s3, s4, s5) = (d(&s, 1), d(&s, 2), d(&s, 3), d(&s, 4), d(&s, 5));
    let f = p2 * s1 - p1 * s2;
    let f1 = p3 * s1 - p1 * s3;
    let f2 = p4 * s1 + p3 * s2 - p2 * s3 - p1 * s4;
    let f3 = p5 * s1 + 2.0 * p4 * s2 - 2.0 * p2 * s4 - p1 * s5;
    (f, f1, f2, f3, -p1 / s1, s1)
}

/// Spinodal point near `l` at fixed body `e`: $(\tilde\gamma_R, \lambda)$ with
/// $\tilde F' = \tilde F'' = 0$ (a minimum merging with a maximum).
///
/// ```
/// use elastocap_shape::{spinodal_point, MooneyRivlinEllipsoid};
/// let e = MooneyRivlinEllipsoid { alpha: 0.1, kappa_r: 0.3, ..Default::default() }.ellipsoid();
/// let (g, l) = spinodal_point(&e, 0.9, 1e-14).unwrap();
/// let mut at = e;
/// at.gamma_r = g;
/// let d = at.derivatives(l);
/// assert!(d[1].abs() < 1e-11 && d[2].abs() < 1e-10);
/// ```
pub fn spinodal_point<M: StrainEnergy>(e: &Ellipsoid<M>, l: f64, tol: f64) -> Option<(f64, f64)> {
    let mut x = l;
    for _ in 0..60 {
        let (f, f1, ..) = psi(e, x);
        if !(f.is_finite() && f1.is_finite()) || f1 == 0.0 {
            return None;
        }
        let step = (f / f1).clamp(-0.2 * x, 0.2 * x);
        x -= step;
        if step.abs() <= tol * x {
            let (_, _, _, _, g, s1) = psi(e, x);
            // At λ₀λ = 1 the area is stationary and γ̃ = −P'/S' is 0/0: not a fold.
            return (s1.abs() > 1e-10 && g.is_finite()).then_some((g, x));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{MinimaOptions, MooneyRivlinEllipsoid, Shape};

    fn mr(alpha: f64) -> Ellipsoid<crate::MooneyRivlin> {
        MooneyRivlinEllipsoid {
            alpha,
            kappa_r: 0.3,
            ..Default::default()
        }
        .ellipsoid()
    }

    #[test]
    fn the_sphere_is_stationary_for_every_tension() {
        // λ₀ = 1: the sphere is stress-free (P'(1) = 0) and of least area (S'(1) = 0), so ψ(1)
        // = P''S' − P'S'' vanishes and γ̃ = −P'/S' is 0/0 there.
        let (f, _, _, _, _, s1) = psi(&mr(0.4), 1.0);
        assert!(f.abs() < 1e-13 && s1.abs() < 1e-14, "{f} {s1}");
        assert!(spinodal_point(&mr(0.4), 1.0, 1e-14).is_none());
    }

    #[test]
    fn psi_derivatives_match_finite_differences() {
        let e = mr(0.2);
        // Central differences at h = 1e-5: truncation h²ψ⁽ᵏ⁺²⁾/6 and rounding both below 1e-7
        // relative here.
        let (x, h) = (0.8, 1e-5);
        let at = |x| psi(&e, x);
        let (f, f1, f2, f3, ..) = at(x);
        let (fp, fp1, fp2, ..) = at(x + h);
        let (fm, fm1, fm2, ..) = at(x - h);
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
        assert!(rel((fp - fm) / (2.0 * h), f1) < 1e-7, "{f1}");
        assert!(rel((fp1 - fm1) / (2.0 * h), f2) < 1e-7, "{f2}");
        assert!(rel((fp2 - fm2) / (2.0 * h), f3) < 1e-6, "{f3}");
        assert!(rel((fp - 2.0 * f + fm) / (h * h), f2) < 1e-5);
    }

    #[test]
    fn the_pancake_minimum_disappears_at_the_spinodal() {
        // Independent of ψ: the minimiser sees the pancake minimum on one side of the fold's
        // γ̃ and not on the other.
        let e = mr(0.1);
        let (g, l) = spinodal_point(&e, 0.9, 1e-14).unwrap();
        assert!(l < 1.0);
        let pancakes = |g: f64| {
            let mut at = e;
            at.gamma_r = g;
            let r = at.minima(&MinimaOptions::default()).unwrap();
            r.minima
                .iter()
                .filter(|m| m.shape == Shape::Pancake)
                .count()
        };
        let d = 1e-6 * g.abs();
        assert_ne!(pancakes(g - d), pancakes(g + d), "γ̃ = {g}");
    }
}
