//! The static threshold of Eq. DispersionSphere in dimensional units, and the moduli of the
//! ball that its own eigenvalues imply (module docs of [`super`]).

use crate::Error;

/// γ (dimensional surface stress, < 0) at which mode l of a sphere of radius R, shear modulus
/// μ and bending modulus κ goes unstable by Eq. DispersionSphere's static limit:
/// γ_c = μR Γ_c(l) − κ l(l + 1)/R² (Γ_c(2) = −19/20), through
/// [`elastocap_dispersion::sphere::threshold_gamma`].
///
/// ```
/// use elastocap_springs::spectrum::predicted_threshold_gamma;
/// let g = predicted_threshold_gamma(2, 2.0, 0.5, 1.0).unwrap();
/// assert!((g - (2.0 * -0.95 - 6.0 * 0.5)).abs() < 1e-14);
/// ```
///
/// Errors: μ or R not finite and > 0, κ not finite and ≥ 0, l outside 2..=10⁶
/// ([`Error::InvalidParameter`]).
pub fn predicted_threshold_gamma(l: u32, mu: f64, kappa: f64, radius: f64) -> Result<f64, Error> {
    for (name, v) in [("mu", mu), ("radius", radius)] {
        if !(v > 0.0 && v.is_finite()) {
            return Err(Error::InvalidParameter {
                name,
                value: v,
                allowed: "a finite number > 0",
            });
        }
    }
    if !(kappa >= 0.0 && kappa.is_finite()) {
        return Err(Error::InvalidParameter {
            name: "kappa",
            value: kappa,
            allowed: "a finite number >= 0",
        });
    }
    let kr = kappa / (mu * radius.powi(3));
    let g =
        elastocap_dispersion::sphere::threshold_gamma(l, kr).map_err(|e| Error::InvalidInput {
            what: format!("linear theory of the sphere: {e}"),
        })?;
    Ok(g * mu * radius)
}

/// κ of the ball from its own spectrum: in the linear theory a mode of polar number l stiffens
/// by bending as by a tension κ l(l + 1)/R², so with Δλ = λ_l(with κ) − λ_l(without) and
/// s = dλ_l/dγ (the slope of the same eigenvalue against the surface stress),
/// κ = Δλ R²/(l(l + 1) s).
///
/// ```
/// use elastocap_springs::spectrum::effective_kappa;
/// assert!((effective_kappa(2, 0.06, 0.01, 1.0).unwrap() - 1.0).abs() < 1e-14);
/// ```
///
/// Errors: a slope that is not finite and > 0, R not finite and > 0, a Δλ that is not finite,
/// l = 0 ([`Error::InvalidParameter`]).
pub fn effective_kappa(l: u32, delta_lambda: f64, slope: f64, radius: f64) -> Result<f64, Error> {
    check_slope(slope, radius)?;
    if l == 0 || !delta_lambda.is_finite() {
        return Err(Error::InvalidParameter {
            name: "delta_lambda",
            value: delta_lambda,
            allowed: "a finite eigenvalue difference, l >= 1",
        });
    }
    Ok(delta_lambda * radius * radius / (f64::from(l * (l + 1)) * slope))
}

/// μ of the ball from its own spectrum: in the linear theory the l = 2 stiffness without
/// bending vanishes at γ = μR Γ_c(2), linearly in γ, so with λ₂ at γ = 0 and the slope
/// s = dλ₂/dγ, μ = λ₂/(s R |Γ_c(2)|) — the shear modulus of the free (tangentially
/// traction-free) sphere that the threshold of Eq. DispersionSphere needs.
///
/// ```
/// use elastocap_springs::spectrum::effective_mu;
/// assert!((effective_mu(0.0095, 0.005, 1.0).unwrap() - 2.0).abs() < 1e-14);
/// ```
///
/// Errors: as [`effective_kappa`].
pub fn effective_mu(lambda2: f64, slope: f64, radius: f64) -> Result<f64, Error> {
    check_slope(slope, radius)?;
    if !lambda2.is_finite() {
        return Err(Error::InvalidParameter {
            name: "lambda2",
            value: lambda2,
            allowed: "a finite eigenvalue",
        });
    }
    Ok(lambda2 / (slope * radius * 19.0 / 20.0))
}

fn check_slope(slope: f64, radius: f64) -> Result<(), Error> {
    if !(slope > 0.0 && slope.is_finite()) {
        return Err(Error::InvalidParameter {
            name: "slope",
            value: slope,
            allowed: "a finite dλ/dγ > 0 (the mode softens as the surface stress falls)",
        });
    }
    if !(radius > 0.0 && radius.is_finite()) {
        return Err(Error::InvalidParameter {
            name: "radius",
            value: radius,
            allowed: "a finite number > 0",
        });
    }
    Ok(())
}
