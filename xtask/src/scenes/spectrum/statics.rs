//! The static normal stiffness of the passive ball in the `spectrum` scene: what K_l at
//! λ_m = 1 and 1 − δ, with and without bending, implies (module docs of [`super`]).

use super::{RADIUS, STATIC_LS};
use elastocap_springs::spectrum::effective_kappa;

/// The static normal stiffness of the passive ball and what it implies (module docs).
#[derive(Clone, Debug)]
pub(super) struct Statics {
    /// K_l at λ_m = 1 without bending and with κ_m, l = [`STATIC_LS`].
    pub k0: Vec<f64>,
    pub kk: Vec<f64>,
    /// dK_l/dγ without bending (λ_m = 1 and 1 − δ).
    pub slope0: Vec<f64>,
    /// dK_2/dγ with κ_m.
    pub slope2_k: f64,
    /// κ_eff of each l: ΔK_l R²/(l(l + 1) s_l) with the slope without bending.
    pub kappa_eff: Vec<f64>,
    /// μ = K_2(κ_m = 0)/(4 · 19/20): the elastic part of the static l = 2 stiffness.
    pub mu: f64,
    /// γ (< 0) where K_2 with κ_m, extrapolated linearly from λ_m = 1, reaches zero.
    pub zero: f64,
}

impl Statics {
    /// From K_l at (κ_m = 0, λ_m = 1), (0, 1 − δ), (κ_m, 1), (κ_m, 1 − δ), each with its γ.
    pub(super) fn new(
        p0: (f64, &[f64]),
        p0s: (f64, &[f64]),
        pk: (f64, &[f64]),
        pks: (f64, &[f64]),
    ) -> anyhow::Result<Self> {
        let slope0: Vec<f64> = (0..STATIC_LS.len())
            .map(|i| (p0.1[i] - p0s.1[i]) / (p0.0 - p0s.0))
            .collect();
        let kappa_eff = STATIC_LS
            .iter()
            .enumerate()
            .map(|(i, &l)| effective_kappa(l, pk.1[i] - p0.1[i], slope0[i], RADIUS))
            .collect::<Result<Vec<f64>, _>>()?;
        let slope2_k = (pk.1[0] - pks.1[0]) / (pk.0 - pks.0);
        Ok(Statics {
            k0: p0.1.to_vec(),
            kk: pk.1.to_vec(),
            slope0,
            slope2_k,
            kappa_eff,
            mu: p0.1[0] / (4.0 * 0.95 / RADIUS),
            zero: pk.0 - pk.1[0] / slope2_k,
        })
    }
}
