//! Feature sharpening: the cylinder under surface tension (Eq. CylinderStretch) and the cone that
//! sharpens to a cusp (Eq. cusp); Methods, "Feature sharpening", and Fig. 1f.
//!
//! # The cylinder
//! An incompressible neo-Hookean cylinder of undeformed radius ρ and shear modulus μ is stretched
//! along its axis by λ (radius ρ/√λ). Per unit *undeformed* length its curved area is 2πρ√λ, and
//! the standard neo-Hookean energy W = μ(I₁ − 3)/2 with I₁ = λ² + 2/λ gives
//!
//! $$E_{\mathrm{el}} = K\,\pi\mu\rho^2\Big(\lambda^2 + \frac{2}{\lambda} - 3\Big),\qquad
//!   E = E_{\mathrm{el}} + 2\pi\gamma\rho\sqrt{\lambda},$$
//!
//! with K = ½. The paper writes E_elastic = 2πμρ²[(1/λ − 1) + (λ² − 1)/2], which is the same with
//! K = 1, i.e. **twice** the standard energy ([`CylinderConvention`] selects which). Setting
//! dE/dλ = 0 gives λ^{3/2} − λ^{−3/2} = −γ/(2Kμρ), whose only positive root is
//!
//! $$\lambda = \Big[-x + \sqrt{1 + x^2}\Big]^{2/3},\qquad x = \frac{\gamma}{4K\mu\rho}
//!   = c\,\frac{\gamma}{\mu\rho},$$
//!
//! c = 1/4 for the paper (Eq. CylinderStretch as printed) and c = 1/2 for the standard energy.
//! The stationary point is the global minimum (E → ∞ as λ → 0 and λ → ∞ and it is unique).
//!
//! # The cone
//! See [`Cone`]: a stack of such cylinders of radius ρ = θz, integrated to the deformed profile
//! Z(R) ≈ 3(2c)^{3/4} θ^{−1} l_γ^{3/4} R^{1/4} near the tip (Eq. cusp with its prefactor).

mod cone;

pub use cone::{Cone, ConePoint, CuspFit, DEFAULT_ORDER, MAX_ORDER};

use crate::Error;

/// Exponent of the thin-cylinder law λ ∝ (l_γ/ρ)^{2/3} (Methods, below Eq. CylinderStretch).
pub const THIN_CYLINDER_EXPONENT: f64 = 2.0 / 3.0;

/// Exponent of the cusp law Z ∝ R^{1/4}, Eq. cusp of the paper.
pub const CUSP_EXPONENT: f64 = 0.25;

/// Which cylinder elastic energy the minimisation uses.
///
/// The two differ by a factor 2 in E_elastic, hence by a factor 2 in the effective surface tension:
/// `stretch(NeoHookean, g) == stretch(Paper, 2 g)`. Exponents (2/3, 1/4) are the same in both;
/// prefactors are not.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum CylinderConvention {
    /// The paper's E_elastic = 2πμρ²[(1/λ − 1) + (λ² − 1)/2] (Methods, "Feature sharpening"),
    /// which gives Eq. CylinderStretch with γ/(4μρ). Twice the standard energy.
    #[default]
    Paper,
    /// The standard incompressible neo-Hookean energy W = μ(I₁ − 3)/2 integrated over the cross
    /// section: E_elastic = πμρ²(λ² + 2/λ − 3)/2 per unit undeformed length; gives γ/(2μρ).
    NeoHookean,
}

impl CylinderConvention {
    /// K in E_el = Kπμρ²(λ² + 2/λ − 3): 1 for [`Paper`](Self::Paper), ½ for
    /// [`NeoHookean`](Self::NeoHookean).
    pub fn elastic_factor(self) -> f64 {
        match self {
            CylinderConvention::Paper => 1.0,
            CylinderConvention::NeoHookean => 0.5,
        }
    }

    /// c = 1/(4K) in x = c·γ/(μρ): 1/4 for the paper, 1/2 for the standard energy.
    ///
    /// ```
    /// use elastocap_shape::CylinderConvention::*;
    /// assert_eq!((Paper.tension_factor(), NeoHookean.tension_factor()), (0.25, 0.5));
    /// assert_eq!((Paper.elastic_factor(), NeoHookean.elastic_factor()), (1.0, 0.5));
    /// ```
    pub fn tension_factor(self) -> f64 {
        match self {
            CylinderConvention::Paper => 0.25,
            CylinderConvention::NeoHookean => 0.5,
        }
    }
}

/// The cylinder's energy per unit undeformed length, E/(μρ²), as a function of the stretch λ.
///
/// E/(μρ²) = π[K(λ² + 2/λ − 3) + 2g√λ], g = γ/(μρ), K from [`CylinderConvention::elastic_factor`]
/// (Methods, "Feature sharpening", the equation above Eq. CylinderStretch). Minimised by
/// [`stretch`]. Dimensionless; NaN for λ ≤ 0 or NaN arguments (a plain f64 for speed).
///
/// ```
/// use elastocap_shape::cylinder::{cylinder_energy, CylinderConvention};
/// // λ = 1: no elastic energy, only the area 2πρ.
/// let e = cylinder_energy(CylinderConvention::Paper, -3.0, 1.0);
/// assert!((e - 2.0 * std::f64::consts::PI * -3.0).abs() < 1e-14);
/// ```
pub fn cylinder_energy(convention: CylinderConvention, gamma_over_mu_rho: f64, lambda: f64) -> f64 {
    if lambda.is_nan() || lambda <= 0.0 || gamma_over_mu_rho.is_nan() {
        return f64::NAN;
    }
    let k = convention.elastic_factor();
    std::f64::consts::PI
        * (k * (lambda * lambda + 2.0 / lambda - 3.0) + 2.0 * gamma_over_mu_rho * lambda.sqrt())
}

/// Eq. CylinderStretch of the paper, as printed: λ = [−γ/(4μρ) + √(1 + (γ/(4μρ))²)]^{2/3}.
///
/// Input g = γ/(μρ), either sign (γ < 0 stretches, λ > 1). Uses the paper's energy
/// E_elastic = 2πμρ²[(1/λ − 1) + (λ² − 1)/2], which is **twice** the standard neo-Hookean energy
/// per unit length; [`stretch`] with [`CylinderConvention::NeoHookean`] gives the standard result.
/// Accurate to a few ulp for every finite g (no cancellation for g > 0, no overflow at |g| ~ 1e308).
///
/// # Errors
/// [`Error::InvalidParameter`] if g is NaN or infinite.
///
/// ```
/// // x = γ/(4μρ) = −2 gives λ = (2 + √5)^{2/3} = φ², φ the golden ratio.
/// let lambda = elastocap_shape::cylinder_stretch(-8.0).unwrap();
/// assert!((lambda - (3.0 + 5f64.sqrt()) / 2.0).abs() < 1e-15);
/// ```
pub fn cylinder_stretch(gamma_over_mu_rho: f64) -> Result<f64, Error> {
    stretch(CylinderConvention::Paper, gamma_over_mu_rho)
}

/// The minimiser of [`cylinder_energy`]: λ = [−x + √(1 + x²)]^{2/3}, x = c·γ/(μρ).
///
/// c = 1/4 for [`CylinderConvention::Paper`] (Eq. CylinderStretch of the paper) and 1/2 for
/// [`CylinderConvention::NeoHookean`]. Input g = γ/(μρ), any finite value. λ(g)·λ(−g) = 1.
///
/// For x > 0 the printed form −x + √(1+x²) cancels catastrophically; it is evaluated as
/// 1/(x + √(1+x²)) (with `hypot`, and with the large-|x| limit 2|x| taken apart to avoid overflow).
///
/// # Errors
/// [`Error::InvalidParameter`] if g is NaN or infinite.
///
/// ```
/// use elastocap_shape::cylinder::{stretch, CylinderConvention};
/// // Standard energy, γ/(2μρ) = −2: λ = φ².
/// let lambda = stretch(CylinderConvention::NeoHookean, -4.0).unwrap();
/// assert!((lambda - (3.0 + 5f64.sqrt()) / 2.0).abs() < 1e-15);
/// ```
pub fn stretch(convention: CylinderConvention, gamma_over_mu_rho: f64) -> Result<f64, Error> {
    if !gamma_over_mu_rho.is_finite() {
        return Err(Error::InvalidParameter {
            name: "gamma_over_mu_rho",
            value: gamma_over_mu_rho,
            allowed: "a finite real number",
        });
    }
    Ok(stretch_of_x(
        convention.tension_factor() * gamma_over_mu_rho,
    ))
}

/// λ = (−x + √(1+x²))^{2/3} without cancellation or overflow, for finite x.
pub(crate) fn stretch_of_x(x: f64) -> f64 {
    let ax = x.abs();
    // t = |x| + √(1+|x|²) ≥ 1; λ = t^{−2/3} for x > 0 and t^{2/3} for x < 0 (λ(x)λ(−x) = 1).
    let t_pow = if ax < 1e300 {
        (ax + 1f64.hypot(ax)).powf(2.0 / 3.0)
    } else {
        // t = 2|x|(1 + O(x⁻²)); 2|x| may overflow, its 2/3 power does not.
        2f64.powf(2.0 / 3.0) * ax.powf(2.0 / 3.0)
    };
    if x > 0.0 { 1.0 / t_pow } else { t_pow }
}

/// The thin-cylinder limit |γ|/μ ≫ ρ of Eq. CylinderStretch for γ < 0: λ ≈ (2c·l_γ/ρ)^{2/3}.
///
/// l_γ = |γ|/μ. The paper states λ ~ (l_γ/ρ)^{2/3}; the exact prefactor is 2^{−2/3} for the paper's
/// energy (c = 1/4) and 1 for the standard one (c = 1/2). Relative error of the limit
/// ≈ 1/(6(c·l_γ/ρ)²) (from λ = (2s)^{2/3}(1 + 1/(6s²) + O(s⁻⁴)), s = c·l_γ/ρ).
///
/// # Errors
/// [`Error::InvalidParameter`] unless l_γ/ρ is finite and ≥ 0.
///
/// ```
/// use elastocap_shape::cylinder::{thin_cylinder_stretch, CylinderConvention};
/// let l = thin_cylinder_stretch(CylinderConvention::Paper, 16.0).unwrap();
/// assert!((l - 4.0).abs() < 1e-14); // (16/2)^{2/3} = 4
/// ```
pub fn thin_cylinder_stretch(
    convention: CylinderConvention,
    l_gamma_over_rho: f64,
) -> Result<f64, Error> {
    if !(l_gamma_over_rho.is_finite() && l_gamma_over_rho >= 0.0) {
        return Err(Error::InvalidParameter {
            name: "l_gamma_over_rho",
            value: l_gamma_over_rho,
            allowed: "finite and >= 0",
        });
    }
    Ok((2.0 * convention.tension_factor() * l_gamma_over_rho).powf(THIN_CYLINDER_EXPONENT))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stationary_equation_holds() {
        // λ^{3/2} − λ^{−3/2} = −2x is the stationarity condition dE/dλ = 0.
        for &x in &[-1e6, -3.0, -0.5, -1e-9, 0.0, 1e-9, 0.5, 3.0, 1e6] {
            let l: f64 = stretch_of_x(x);
            let lhs = l.powf(1.5) - l.powf(-1.5);
            assert!(
                (lhs + 2.0 * x).abs() <= 1e-13 * (1.0 + x.abs()),
                "x = {x}: {lhs}"
            );
        }
    }

    #[test]
    fn huge_arguments_do_not_overflow() {
        for &g in &[f64::MAX, -f64::MAX, 1e300, -1e300] {
            for c in [CylinderConvention::Paper, CylinderConvention::NeoHookean] {
                let l = stretch(c, g).unwrap();
                assert!(l.is_finite() && l > 0.0, "{g}: {l}");
            }
        }
    }
}
