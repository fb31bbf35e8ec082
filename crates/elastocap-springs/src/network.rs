//! The surface stress of a pre-stressed spring network: a leaf that both the model (which
//! applies it as a tension under the area-tension convention) and the continuum maps use.

/// Surface stress γ = dE/dA of a triangular network of neo-Hookean springs (constant k, rest
/// length ℓ) held at extension λ: √3 k (1 − λ⁻³)/ℓ², negative (dilational) for λ < 1 and zero
/// for the unstressed network.
///
/// ```
/// use elastocap_springs::continuum::network_surface_stress;
/// assert_eq!(network_surface_stress(0.013, 0.2, 1.0), 0.0);
/// assert!(network_surface_stress(0.013, 0.2, 0.5) < 0.0);
/// ```
pub fn network_surface_stress(k: f64, rest_length: f64, lambda: f64) -> f64 {
    3f64.sqrt() * k * (1.0 - lambda.powi(-3)) / (rest_length * rest_length)
}
