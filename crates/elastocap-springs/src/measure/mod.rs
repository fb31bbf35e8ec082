//! Continuum moduli of the meshed ball, measured on the mesh itself (issue "Micro meets
//! continuum", part "Measured, not estimated"), each beside the paper's estimate:
//!
//! | quantity | function | paper's estimate |
//! |---|---|---|
//! | μ, B (small homogeneous strains, interior relaxed) | [`measure_moduli`], [`measure_moduli_over_seeds`] | Eq. DimensionalAnalysis: μ ~ k_m/a³, B ~ B_m a³ |
//! | μ with the boundary sliding on the stretched surface | [`measure_mu_sliding`] | — |
//! | surface stress γ(λ_m), area modulus | [`surface_stress`] | Eq. lambdamtogamma ([`crate::continuum::paper_gamma`]) |
//! | κ, κ_G (surface network on cylinders and spheres) | [`measure_bending`], [`SurfacePatch`] | Eq. kappamtokappa ([`crate::continuum::paper_kappa`]) |
//! | the rest mesh's faceting under the flat reference | [`rest_faceting`] | — |
//! | α̃ (finite spheroidal stretch against Mooney–Rivlin) | [`measure_nonlinearity`] | Eq. DimensionalAnalysis: α̃ ~ α_m |
//!
//! The lattice sums of `docs/paper-corrections.md` (regular triangular lattice:
//! γ = √3k(1 − λ⁻³)/ℓ², κ = √3κ_m/2, κ_G = −2κ_m/√3) are in [`crate::continuum`]; the tests
//! check that each measurement reproduces them on regular geometry.

mod bending;
mod moduli;
mod nonlinear;
mod sliding;
mod surface;

pub use bending::{
    BendPoint, Bending, BendingOptions, Faceting, SurfacePatch, measure_bending, rest_faceting,
};
pub use moduli::{
    Moduli, Modulus, SeedModuli, affine_bulk_modulus, measure_moduli, measure_moduli_over_meshes,
    measure_moduli_over_seeds,
};
pub use nonlinear::{Nonlinearity, StretchPoint, measure_nonlinearity, network_alpha};
pub use sliding::{SlidingMu, measure_mu_sliding};
pub use surface::{SurfaceStress, surface_stress};

use crate::Error;

/// A measured quantity over several samples (mesh seeds, surface patches, axes): mean, sample
/// standard deviation and the values.
#[derive(Clone, Debug, PartialEq)]
pub struct Spread {
    /// The mean.
    pub mean: f64,
    /// The sample standard deviation (n − 1 in the denominator); `None` for a single sample.
    pub std: Option<f64>,
    /// Every sample, in order.
    pub values: Vec<f64>,
}

impl Spread {
    /// The spread of `values` (at least one, all finite).
    ///
    /// ```
    /// let s = elastocap_springs::measure::Spread::new(vec![1.0, 2.0, 3.0]).unwrap();
    /// assert_eq!((s.mean, s.std), (2.0, Some(1.0)));
    /// ```
    pub fn new(values: Vec<f64>) -> Result<Self, Error> {
        if values.is_empty() {
            return Err(Error::InvalidInput {
                what: "no samples to average".into(),
            });
        }
        if let Some(v) = values.iter().find(|v| !v.is_finite()) {
            return Err(Error::InvalidInput {
                what: format!("a sample is not finite ({v})"),
            });
        }
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let std = (values.len() > 1)
            .then(|| (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt());
        Ok(Spread { mean, std, values })
    }

    /// The standard error of the mean, std/√n (`None` for a single sample).
    pub fn standard_error(&self) -> Option<f64> {
        self.std.map(|s| s / (self.values.len() as f64).sqrt())
    }
}

/// At least one seed, none twice.
pub(crate) fn check_seeds(seeds: &[u64]) -> Result<(), Error> {
    if seeds.is_empty() {
        return Err(Error::InvalidInput {
            what: "no mesh seed given (give at least one; the error bars need two)".into(),
        });
    }
    let mut s = seeds.to_vec();
    s.sort_unstable();
    if let Some(w) = s.windows(2).find(|w| w[0] == w[1]) {
        return Err(Error::InvalidInput {
            what: format!("mesh seed {} is listed twice", w[0]),
        });
    }
    Ok(())
}

/// Least squares y ≈ c₁ f₁ + c₂ f₂ over rows (f₁, f₂, y) with weights 1/σ (divides each row
/// by σ): the two coefficients and the rms of the weighted residual.
pub(crate) fn fit2(rows: &[([f64; 2], f64, f64)]) -> Result<([f64; 2], f64), Error> {
    let (mut a11, mut a12, mut a22, mut b1, mut b2) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for &([f1, f2], y, sigma) in rows {
        let (f1, f2, y) = (f1 / sigma, f2 / sigma, y / sigma);
        a11 += f1 * f1;
        a12 += f1 * f2;
        a22 += f2 * f2;
        b1 += f1 * y;
        b2 += f2 * y;
    }
    let det = a11 * a22 - a12 * a12;
    if rows.len() < 2 || !det.is_finite() || det.abs() <= 1e-14 * a11 * a22 {
        return Err(Error::Fit {
            what: format!(
                "a two-parameter least-squares fit on {} points has no unique answer (give at \
                 least two distinct points)",
                rows.len()
            ),
        });
    }
    let c = [(a22 * b1 - a12 * b2) / det, (a11 * b2 - a12 * b1) / det];
    let rms = (rows
        .iter()
        .map(|&([f1, f2], y, s)| ((c[0] * f1 + c[1] * f2 - y) / s).powi(2))
        .sum::<f64>()
        / rows.len() as f64)
        .sqrt();
    Ok((c, rms))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spread_of_samples() {
        let s = Spread::new(vec![2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]).unwrap();
        assert_eq!(s.mean, 5.0);
        assert!((s.std.unwrap() - (32.0f64 / 7.0).sqrt()).abs() < 1e-15);
        assert!((s.standard_error().unwrap() - (32.0f64 / 56.0).sqrt()).abs() < 1e-15);
        assert_eq!(Spread::new(vec![3.0]).unwrap().std, None);
        assert!(Spread::new(vec![]).is_err());
        assert!(Spread::new(vec![1.0, f64::NAN]).is_err());
    }

    #[test]
    fn two_parameter_fit_is_exact_on_exact_data() {
        let rows: Vec<_> = [0.5, 1.0, 2.0, 3.0]
            .iter()
            .map(|&x: &f64| ([x, x * x], 3.0 * x - 0.5 * x * x, 1.0))
            .collect();
        let (c, rms) = fit2(&rows).unwrap();
        assert!((c[0] - 3.0).abs() < 1e-13 && (c[1] + 0.5).abs() < 1e-13 && rms < 1e-13);
        assert!(fit2(&rows[..1]).is_err());
        assert!(fit2(&[([1.0, 1.0], 1.0, 1.0), ([2.0, 2.0], 2.0, 1.0)]).is_err());
    }

    #[test]
    fn seeds_are_checked() {
        assert!(check_seeds(&[]).is_err());
        assert!(check_seeds(&[1, 2, 1]).is_err());
        assert!(check_seeds(&[3, 1, 2]).is_ok());
    }
}
