//! Maps from the microscopic parameters to the continuum ones (Methods, "Microscopic Model",
//! Eqs. DimensionalAnalysis, kappamtokappa, lambdamtogamma), as printed and as corrected.
//!
//! `docs/paper-corrections.md` records why they differ: Eq. lambdamtogamma is twice the energy
//! per area of the pre-stressed triangular network, not its surface stress (which vanishes at
//! λ_m = 1), and the dihedral bending energy of a regular lattice has mean-curvature modulus
//! √3κ_m/2, three times Eq. kappamtokappa.

use crate::model::{Model, SpringConstant, SurfaceModel, SurfaceStiffness};

/// |γ| by Eq. lambdamtogamma as printed: (2√3/a²) k_m (1 + 2/λ_m³) — what the paper used to
/// place its data on the |γ̃_R| axis of Fig. Nonlineartheory e.
///
/// ```
/// let g = elastocap_springs::continuum::paper_gamma(0.013, 0.2, 1.0);
/// assert!((g - 2.0 * 3f64.sqrt() / 0.04 * 0.013 * 3.0).abs() < 1e-14);
/// ```
pub fn paper_gamma(k_m: f64, a: f64, lambda_m: f64) -> f64 {
    2.0 * 3f64.sqrt() / (a * a) * k_m * (1.0 + 2.0 / lambda_m.powi(3))
}

pub use crate::network::network_surface_stress;

/// Area modulus K_s = A d²E/dA² of the same network (triangular, neo-Hookean springs of
/// constant k and rest length ℓ held at extension λ) under isotropic dilation:
/// 3√3 k/(2λ³ℓ²); at λ = 1 the harmonic network's √3k_h/2 with k_h = 3k/ℓ².
///
/// ```
/// use elastocap_springs::continuum::network_area_modulus;
/// let k_h = 3.0 * 0.013 / 0.04; // E''(ℓ) of a spring of rest length 0.2
/// assert!((network_area_modulus(0.013, 0.2, 1.0) - 3f64.sqrt() / 2.0 * k_h).abs() < 1e-14);
/// ```
pub fn network_area_modulus(k: f64, rest_length: f64, lambda: f64) -> f64 {
    1.5 * 3f64.sqrt() * k / (lambda.powi(3) * rest_length * rest_length)
}

/// κ_G of a regular triangular lattice's dihedral energy: −2κ_m/√3, so that the sphere's total
/// 4π(2κ + κ_G) is Boal's 4πκ_m/√3 (`docs/paper-corrections.md`).
pub fn lattice_kappa_gaussian(kappa_m: f64) -> f64 {
    -2.0 * kappa_m / 3f64.sqrt()
}

/// The surface stress γ of the model's own surface network at its activity, for the typical
/// surface spring (undeformed length ā, the mean edge): the pre-stressed springs have rest
/// length ā/λ_m and the constant the conventions give them; under the area-tension model it is
/// the applied tension.
pub fn model_surface_stress(model: &Model) -> f64 {
    let c = model.conventions();
    let (km, abar, lm) = (model.material().k_m, model.edge_mean(), model.lambda_m());
    if c.surface_model == SurfaceModel::AreaTension {
        return model.area_tension();
    }
    let rest = abar / lm;
    let k = match (c.spring_constant, c.surface_stiffness) {
        (SpringConstant::Uniform, _) => km,
        (SpringConstant::RestLengthSquared, SurfaceStiffness::PreStressedRestLength) => {
            km * (rest / abar).powi(2)
        }
        (SpringConstant::RestLengthSquared, SurfaceStiffness::UndeformedLength) => km,
    };
    network_surface_stress(k, rest, lm)
}

/// κ by Eq. kappamtokappa as printed: κ_m/(2√3) (Boal's sphere calibration 4πκ_m/√3 = 8πκ).
pub fn paper_kappa(kappa_m: f64) -> f64 {
    kappa_m / (2.0 * 3f64.sqrt())
}

/// κ of a regular triangular lattice's dihedral energy: √3κ_m/2, the mean-curvature modulus
/// (the sphere calibration of Eq. kappamtokappa lumps in the Gaussian term).
pub fn lattice_kappa(kappa_m: f64) -> f64 {
    3f64.sqrt() * kappa_m / 2.0
}

/// μ ~ k_m/a³ (Eq. DimensionalAnalysis).
pub fn dimensional_mu(k_m: f64, a: f64) -> f64 {
    k_m / a.powi(3)
}

/// B ~ B_m a³ (Eq. DimensionalAnalysis).
pub fn dimensional_bulk(b_m: f64, a: f64) -> f64 {
    b_m * a.powi(3)
}

/// γ̃_R = γ/(μR) (the dimensionless activity of the sphere).
pub fn gamma_r(gamma: f64, mu: f64, radius: f64) -> f64 {
    gamma / (mu * radius)
}

/// κ̃_R = κ/(μR³).
pub fn kappa_r(kappa: f64, mu: f64, radius: f64) -> f64 {
    kappa / (mu * radius.powi(3))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn printed_gamma_is_twice_the_network_energy_per_area() {
        // Energy per current area of a network with rest a at extension λ:
        // √3 k (2λ⁻³ + 1)/a²; the printed map is twice it.
        for l in [0.4f64, 0.7, 1.0] {
            let w = 3f64.sqrt() * 0.013 * (2.0 / l.powi(3) + 1.0) / 0.04;
            assert!((paper_gamma(0.013, 0.2, l) / w - 2.0).abs() < 1e-14);
        }
    }

    #[test]
    fn the_paper_estimates() {
        // κ ≈ 0.72 from κ_m = 2.5 and μ ~ k_m/a³ = 1.625 at a = 0.2 (the paper says ≈ 5).
        assert!((paper_kappa(2.5) - 0.7216878364870323).abs() < 1e-15);
        assert!((dimensional_mu(0.013, 0.2) - 1.625).abs() < 1e-12);
        assert!((lattice_kappa(2.5) / paper_kappa(2.5) - 3.0).abs() < 1e-15);
    }
}
