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
    /// $A_4 = u$ there (positive: the critical point is stable).
    pub a4: f64,
    /// Iterations of the root finder.
    pub iterations: usize,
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
