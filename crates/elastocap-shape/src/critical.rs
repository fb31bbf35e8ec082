//! The critical point $A_2 = A_3 = 0$ of the effective energy, found from the energy itself.
//!
//! $\tilde F$ is linear in $\tilde\gamma_R$: $A_k = P_k(p) + \tilde\gamma_R S_k$ with $S_k$ the
//! Taylor coefficients of the sphere's area. So $A_2 = 0$ fixes $\tilde\gamma_R(p) =
//! -P_2(p)/S_2$ exactly, and the critical value of any other parameter $p$ is a root of the
//! scalar $A_3(p, \tilde\gamma_R(p))$, bracketed and solved by the shared Brent method
//! ([`elastocap_special::roots`]). Every
//! material model gets a critical point this way; nothing here knows the Mooney–Rivlin formula.

use crate::material::{Gent, MooneyRivlin, StrainEnergy, check_range};
use crate::{Ellipsoid, Error};
use elastocap_special::roots::{BrentOptions, try_brent_with_ends};

/// A critical point in the plane ($p$, $\tilde\gamma_R$) for a one-parameter family of bodies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CriticalPoint {
    /// The family parameter $p^*$ ($\tilde\alpha^*$, $\tilde\kappa_R^*$, ...).
    pub parameter: f64,
    /// $\tilde\gamma_R^*$.
    pub gamma_r: f64,
    /// $A_4 = u$ there, the quartic Taylor coefficient of $\tilde F$ about the critical stretch
    /// (positive: the critical point is stable).
    pub a4: f64,
    /// Iterations of the root finder.
    pub iterations: usize,
    /// The critical stretch $\lambda$ (1 for the sphere's critical point; off 1 for the
    /// critical end point of [`critical_end_point_along`]).
    pub lambda: f64,
}

/// The critical point of the family `make(p)` (each with $\lambda_0 = 1$; its $\tilde\gamma_R$ is
/// ignored) for $p$ in the bracket `[p_lo, p_hi]`, where $A_3$ at $A_2 = 0$ must change sign.
///
/// ```
/// use elastocap_shape::{critical_point_along, Ellipsoid, NeoHookean};
/// // Neo-Hookean in κ̃_R: κ̃* = 5/8, γ̃* = −5 (Eq. Location with α̃ = 0).
/// let make = |k| Ellipsoid { material: NeoHookean, kappa_r: k, gamma_r: 0.0, lambda0: 1.0 };
/// let c = critical_point_along(make, 0.0, 10.0, 1e-15).unwrap();
/// assert!((c.parameter - 0.625).abs() < 1e-13 && (c.gamma_r + 5.0).abs() < 1e-12);
/// ```
pub fn critical_point_along<M: StrainEnergy>(
    make: impl Fn(f64) -> Ellipsoid<M>,
    p_lo: f64,
    p_hi: f64,
    tol: f64,
) -> Result<CriticalPoint, Error> {
    let eval = |p: f64| -> Result<(f64, f64, f64), Error> {
        let mut e = make(p);
        e.gamma_r = 0.0;
        if e.lambda0 != 1.0 {
            return Err(Error::InvalidParameter {
                name: "lambda0",
                value: e.lambda0,
                allowed: "lambda0 = 1 (a critical point needs the symmetric shape)",
            });
        }
        let (pp, ss) = e.parts(crate::Tps::<5>::variable(1.0));
        let g = -pp.c[2] / ss.c[2];
        Ok((pp.c[3] + g * ss.c[3], g, pp.c[4] + g * ss.c[4]))
    };
    let (fa, _, _) = eval(p_lo)?;
    let (fb, _, _) = eval(p_hi)?;
    if !(fa.is_finite() && fb.is_finite()) || (fa < 0.0) == (fb < 0.0) {
        return Err(Error::NoSolution {
            what: format!("A3 has no sign change for the parameter in [{p_lo}, {p_hi}]"),
        });
    }
    // `tol` both relative and absolute: the bracket closes to tol·max(|p*|, 1).
    let root = try_brent_with_ends(
        |p| eval(p).map(|r| r.0),
        (p_lo, fa),
        (p_hi, fb),
        BrentOptions::new(tol, tol),
    )?;
    let (_, g, a4) = eval(root.x)?;
    Ok(CriticalPoint {
        parameter: root.x,
        gamma_r: g,
        a4,
        iterations: root.iterations,
        lambda: 1.0,
    })
}

/// The critical end point of the first-order line of a family `make(p)` with initial
/// anisotropy $\lambda_0 \ne 1$ (Fig. 3f): the point in ($p$, $\tilde\gamma_R$) where
/// $\tilde F' = \tilde F'' = \tilde F''' = 0$ at one stretch $\lambda_c$.
///
/// With $\tilde F = P + \tilde\gamma_R S$, $\tilde F' = 0$ gives $\tilde\gamma_R = -P'/S'$ and
/// $\tilde F'' = 0$ becomes $\psi = P''S' - P'S'' = 0$ (the spinodals); $\tilde F''' = 0$ is then
/// $\psi' = 0$: the end point is the cusp where the two spinodals of the line merge. It is
/// solved by Newton in $(\lambda, p)$ on $\psi = \psi' = 0$ (exact $\lambda$-derivatives, central
/// differences in $p$), continued in $\lambda_0$ from the sphere's critical point
/// ([`critical_point_along`] on `[p_lo, p_hi]` with $\lambda_0 = 1$), starting from the Landau
/// solution of Eq. LandauFreeEnergy with $h$: $w = (16u^2h)^{1/3}$, $r = 3w^2/(8u)$,
/// $\epsilon_c = w/(4u)$ (so the end point leaves the critical point like $h^{1/3}$).
///
/// `Err(InvalidParameter)` for $\lambda_0 = 1$ (use [`critical_point_along`]) or when the end
/// point's body is invalid (e.g. $\tilde\alpha$ outside $[0, 1]$: the end point has left the
/// physical range), `Err(NotConverged)` if the continuation fails.
///
/// ```
/// use elastocap_shape::{critical_end_point_along, Ellipsoid, MooneyRivlin};
/// let make = |a| Ellipsoid { material: MooneyRivlin { alpha: a }, kappa_r: 0.3, gamma_r: 0.0, lambda0: 0.99999 };
/// let c = critical_end_point_along(make, 0.0, 1.0, 1e-13).unwrap();
/// let mut e = make(c.parameter);
/// e.gamma_r = c.gamma_r;
/// let d = e.derivatives(c.lambda);
/// assert!(d[1].abs() < 1e-12 && d[2].abs() < 1e-10 && d[3].abs() < 1e-8);
/// ```
pub fn critical_end_point_along<M: StrainEnergy>(
    make: impl Fn(f64) -> Ellipsoid<M>,
    p_lo: f64,
    p_hi: f64,
    tol: f64,
) -> Result<CriticalPoint, Error> {
    let target = make(p_lo).lambda0;
    if target == 1.0 {
        return Err(Error::InvalidParameter {
            name: "lambda0",
            value: target,
            allowed: "lambda0 != 1 (the sphere's critical point: critical_point_along)",
        });
    }
    let at = |p: f64, l0: f64| {
        let mut e = make(p);
        e.gamma_r = 0.0;
        e.lambda0 = l0;
        e
    };
    let sym = critical_point_along(|p| at(p, 1.0), p_lo, p_hi, 1e-15)?;
    // Landau start at a small anisotropy: the end point is within O(h^{1/3}) of the critical
    // point there, inside Newton's basin. (r, w) are solved for (p, γ̃) with h, u held fixed.
    let hp = |p: f64| 1e-6 * p.abs().max(1.0);
    let coeffs = |p: f64, l0: f64| {
        let e = at(p, l0);
        let (pp, ss) = e.parts(crate::Tps::<5>::variable(1.0));
        (pp.c, ss.c)
    };
    // Start at |λ₀ − 1| = 1e-7: ε_c ~ 4e-3 there, large enough for ψ (~ε²) to be resolved.
    let mut t = (1e-7 / (target - 1.0).abs()).min(1.0);
    let mut l0 = 1.0 + (target - 1.0) * t;
    let (pc, sc) = coeffs(sym.parameter, l0);
    let (h, u) = (-(pc[1] + sym.gamma_r * sc[1]), pc[4] + sym.gamma_r * sc[4]);
    let w = (16.0 * u * u * h).cbrt();
    let (r_want, w_want) = (3.0 * w * w / (8.0 * u), w);
    let (mut p, mut g) = (sym.parameter, sym.gamma_r);
    for _ in 0..20 {
        let res = |p: f64, g: f64| {
            let (pc, sc) = coeffs(p, l0);
            (pc[2] + g * sc[2] - r_want, -(pc[3] + g * sc[3]) - w_want)
        };
        let (f1, f2) = res(p, g);
        let d = hp(p);
        let ((a1, a2), (b1, b2)) = (res(p + d, g), res(p - d, g));
        let (j11, j21) = ((a1 - b1) / (2.0 * d), (a2 - b2) / (2.0 * d));
        let (_, sc) = coeffs(p, l0);
        let (j12, j22) = (sc[2], -sc[3]);
        let det = j11 * j22 - j12 * j21;
        let (dp, dg) = ((f1 * j22 - f2 * j12) / det, (j11 * f2 - j21 * f1) / det);
        if !(dp.is_finite() && dg.is_finite()) {
            break;
        }
        p -= dp;
        g -= dg;
        if dp.abs() < 1e-14 && dg.abs() < 1e-14 {
            break;
        }
    }
    let mut lam = 1.0 + w / (4.0 * u);
    // Newton in (λ, p) on ψ = ψ' = 0.
    let newton = |lam: f64, p: f64, l0: f64| -> Option<(f64, f64, usize)> {
        let (mut lam, mut p) = (lam, p);
        let mut last = f64::INFINITY;
        for it in 1..=60 {
            let (f, f1, f2, ..) = crate::spinodal::psi(&at(p, l0), lam);
            let d = hp(p);
            let (fa, fa1, ..) = crate::spinodal::psi(&at(p + d, l0), lam);
            let (fb, fb1, ..) = crate::spinodal::psi(&at(p - d, l0), lam);
            let (fp, f1p) = ((fa - fb) / (2.0 * d), (fa1 - fb1) / (2.0 * d));
            let det = f1 * f1p - fp * f2;
            let dl = (f * f1p - fp * f1) / det;
            let dp = (f1 * f1 - f2 * f) / det;
            if !(dl.is_finite() && dp.is_finite()) {
                return None;
            }
            lam -= dl.clamp(-0.1 * lam, 0.1 * lam);
            p -= dp;
            let size = (dl / lam).abs().max(dp.abs() / p.abs().max(1.0));
            // Converged, or at the rounding floor of ψ (O(ε²) near the sphere: ~1e-10 in p).
            if size <= tol || (size < 1e-8 && size >= 0.5 * last) {
                return Some((lam, p, it));
            }
            last = size;
        }
        None
    };
    let mut iterations = 0;
    let mut step = t;
    loop {
        let Some((l, pn, it)) = newton(lam, p, l0) else {
            return Err(Error::NotConverged {
                iterations,
                residual: t,
            });
        };
        lam = l;
        p = pn;
        iterations += it;
        if t >= 1.0 {
            break;
        }
        step *= 4.0;
        t = (t + step).min(1.0);
        l0 = 1.0 + (target - 1.0) * t;
    }
    let mut e = make(p);
    e.validate()?;
    let (_, _, _, _, g, _) = crate::spinodal::psi(&e, lam);
    e.gamma_r = g;
    Ok(CriticalPoint {
        parameter: p,
        gamma_r: g,
        a4: e.taylor::<5>(lam)[4],
        iterations,
        lambda: lam,
    })
}

/// The Mooney–Rivlin critical point $(\tilde\gamma_R^*, \tilde\alpha^*)$ at bending modulus
/// $\tilde\kappa_R$ (Eq. Location): $\tilde\gamma_R^* = -\tfrac14(5 + 24\tilde\kappa_R)$,
/// $\tilde\alpha^* = \tfrac{6}{35}(5 - 8\tilde\kappa_R)$, here found from the energy.
///
/// `Err(InvalidParameter)` for $\tilde\kappa_R < 0$ or NaN; `Err(NoSolution)` when
/// $\tilde\alpha^*$ leaves $[0, 1]$ ($\tilde\kappa_R > 5/8$).
///
/// ```
/// let (g, a) = elastocap_shape::critical_point(0.3).unwrap();
/// assert!((g + 3.05).abs() < 1e-13);
/// assert!((a - 6.0 / 35.0 * 2.6).abs() < 1e-13);
/// ```
pub fn critical_point(kappa_r: f64) -> Result<(f64, f64), Error> {
    check_range("kappa_r", kappa_r, 0.0, f64::MAX, "0 <= kappa_r < infinity")?;
    let make = |alpha| Ellipsoid {
        material: MooneyRivlin { alpha },
        kappa_r,
        gamma_r: 0.0,
        lambda0: 1.0,
    };
    // The bracket extends past [0, 1]: the energy is a polynomial in α̃, so the root is found
    // wherever it is and then checked against the physical range.
    let c = critical_point_along(make, -10.0, 10.0, 1e-15)?;
    // Rounding of an exact α̃* = 0 (κ̃_R = 5/8) must not turn into an error.
    const EDGE: f64 = 1e-12;
    if !(c.parameter >= -EDGE && c.parameter <= 1.0 + EDGE) {
        return Err(Error::NoSolution {
            what: format!(
                "critical alpha* = {} outside [0, 1] at kappa_r = {kappa_r}",
                c.parameter
            ),
        });
    }
    Ok((c.gamma_r, c.parameter.clamp(0.0, 1.0)))
}

/// The Gent critical point $(\tilde\gamma_R^*, \tilde\kappa_R^*)$ at extensibility $\beta$:
/// $\beta$ enters only at $O(\epsilon^4)$ (Eq. GentExpansion), so this is
/// $(-5, 5/8)$ for every $\beta$ (Methods, "Degenerate material nonlinearity").
///
/// ```
/// let (g, k) = elastocap_shape::gent_critical_point(3.0).unwrap();
/// assert!((k - 0.625).abs() < 1e-13 && (g + 5.0).abs() < 1e-12);
/// ```
pub fn gent_critical_point(beta: f64) -> Result<(f64, f64), Error> {
    Gent { beta }.validate()?;
    let make = |kappa_r| Ellipsoid {
        material: Gent { beta },
        kappa_r,
        gamma_r: 0.0,
        lambda0: 1.0,
    };
    let c = critical_point_along(make, 0.0, 100.0, 1e-15)?;
    Ok((c.gamma_r, c.parameter))
}
