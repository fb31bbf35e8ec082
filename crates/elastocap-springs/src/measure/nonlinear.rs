//! α̃ from α_m: the relaxed ball's energy at finite spheroidal stretch fitted against the
//! Mooney–Rivlin energy of the continuum theory (Eq. Fel; [`elastocap_shape::MooneyRivlin`]):
//! W = μ[(1 − α̃)(I₁ − 3) + α̃(I₂ − 3)]/2 with I₁ = 2/λ + λ², I₂ = 1/λ² + 2λ for the
//! volume-preserving stretch diag(λ^{-1/2}, λ^{-1/2}, λ). The paper's estimate is
//! α̃ ~ α_m (Eq. DimensionalAnalysis).

use super::fit2;
use super::moduli::AffineProbe;
use crate::Error;
use crate::model::{Conventions, Material};
use elastocap_mesh::TetMesh;
use elastocap_shape::UniaxialStretch;

/// One stretch, averaged over the three stretch axes x, y, z.
#[derive(Clone, Debug, PartialEq)]
pub struct StretchPoint {
    /// The stretch λ along the axis.
    pub stretch: f64,
    /// Energy above rest with the interior relaxed (boundary pinned at the affine positions).
    pub energy: f64,
    /// Energy of the affine deformation.
    pub affine_energy: f64,
    /// (I₁ − 3)/2 and (I₂ − 3)/2 of the stretch (the two Mooney–Rivlin terms per μ and unit
    /// volume).
    pub invariants: [f64; 2],
    /// All three relaxations converged.
    pub converged: bool,
}

/// μ and α̃ of the ball at finite strain ([`measure_nonlinearity`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Nonlinearity {
    /// α_m of the bulk springs.
    pub alpha_m: f64,
    /// Fitted μ (relaxed).
    pub mu: f64,
    /// Fitted α̃ (relaxed); the paper's estimate is α_m.
    pub alpha: f64,
    /// rms relative residual of the relaxed fit (0 for an exactly Mooney–Rivlin response).
    pub residual: f64,
    /// μ fitted to the affine energies.
    pub mu_affine: f64,
    /// α̃ fitted to the affine energies.
    pub alpha_affine: f64,
    /// rms relative residual of the affine fit.
    pub residual_affine: f64,
    /// α̃ of the affinely deformed isotropic network of the same springs at the same
    /// stretches ([`network_alpha`]) with the surface springs' α = 0 mixed in: α_m times the
    /// bulk springs' share of Σk. The lattice-sum prediction.
    pub alpha_network: f64,
    /// The bulk springs' share of Σk (the rest is the surface springs, α = 0).
    pub bulk_share: f64,
    /// Volume V of the undeformed mesh.
    pub volume: f64,
    /// Every stretch.
    pub points: Vec<StretchPoint>,
}

/// Fits (μ, α̃) of ΔE/V = μ[(1 − α̃)(I₁ − 3) + α̃(I₂ − 3)]/2 to energies at the given
/// stretches, each point weighted by its neo-Hookean energy (relative residuals).
pub(crate) fn fit_mooney_rivlin(points: &[(f64, f64)]) -> Result<(f64, f64, f64), Error> {
    let rows: Vec<_> = points
        .iter()
        .map(|&(l, w)| {
            let s = UniaxialStretch::new(l);
            let (a, b) = (0.5 * s.i1_minus_3, 0.5 * s.i2_minus_3);
            ([a, b], w, a)
        })
        .collect();
    let ([c1, c2], rms) = fit2(&rows)?;
    let mu = c1 + c2;
    if !(mu > 0.0 && mu.is_finite()) {
        return Err(Error::Fit {
            what: format!("the fitted shear modulus is {mu}, not positive"),
        });
    }
    Ok((mu, c2 / mu, rms))
}

/// α̃ of an affinely deformed network of Mooney–Rivlin springs (Eq. MicroscopicEnergySpring
/// with α_m) with isotropically distributed directions, fitted at `stretches` as
/// [`measure_nonlinearity`] fits the mesh: the average over directions of the spring energy at
/// λ_s² = λ² cos²θ + sin²θ/λ (midpoint rule, 2000 nodes in cos θ). Not 0 at α_m = 0: a network
/// of neo-Hookean springs is not a neo-Hookean solid at finite strain (⟨λ_s²⟩ = I₁/3, but
/// ⟨1/λ_s⟩ is no combination of I₁ and I₂). Returns α̃ and the fit's rms relative residual.
///
/// Errors: as for the stretches of [`measure_nonlinearity`]; α_m outside [0, 1].
pub fn network_alpha(alpha_m: f64, stretches: &[f64]) -> Result<(f64, f64), Error> {
    if !(0.0..=1.0).contains(&alpha_m) {
        return Err(Error::InvalidParameter {
            name: "alpha_m",
            value: alpha_m,
            allowed: "0 <= alpha_m <= 1",
        });
    }
    check_stretches(stretches)?;
    let n = 2000;
    let pts: Vec<_> = stretches
        .iter()
        .map(|&l| {
            let mut w = 0.0;
            for i in 0..n {
                let c = -1.0 + (i as f64 + 0.5) * 2.0 / n as f64;
                let ls = (l * l * c * c + (1.0 - c * c) / l).sqrt();
                let (e, _, _) = crate::terms::spring::profile(alpha_m, ls);
                w += (e - 1.5) / n as f64;
            }
            (l, w)
        })
        .collect();
    let (_, alpha, rms) = fit_mooney_rivlin(&pts)?;
    Ok((alpha, rms))
}

fn check_stretches(stretches: &[f64]) -> Result<(), Error> {
    if let Some(&l) = stretches
        .iter()
        .find(|l| !((0.5..=2.0).contains(*l) && (**l - 1.0).abs() >= 0.005))
    {
        return Err(Error::InvalidParameter {
            name: "stretches",
            value: l,
            allowed: "stretches in [0.5, 2], at least 0.005 away from 1",
        });
    }
    let mut distinct = stretches.to_vec();
    distinct.sort_by(f64::total_cmp);
    distinct.dedup();
    if distinct.len() < 2 {
        return Err(Error::InvalidInput {
            what: format!(
                "{} distinct stretches given: fitting μ and α̃ needs at least two",
                distinct.len()
            ),
        });
    }
    Ok(())
}

/// μ and α̃ of `mesh` with `material` (passive, λ_m = 1, bending left out as in
/// [`super::measure_moduli`]) from volume-preserving spheroidal stretches of the boundary
/// (pinned at the affine positions, interior relaxed to ‖g‖∞ ≤ `gradient_tol`) along x, y and z,
/// the three energies averaged per stretch, fitted against the Mooney–Rivlin form of
/// `elastocap-shape` (Eq. Fel, α̃ ∈ [0, 1] there; the fit is not clamped). Compare α̃ with the
/// paper's α̃ ~ α_m (Eq. DimensionalAnalysis).
///
/// Errors: fewer than two distinct stretches, a stretch outside [0.5, 2] or within 0.005 of 1
/// ([`Error::InvalidInput`], [`Error::InvalidParameter`]); what [`crate::Model::new`] and [`crate::solve::Newton`]
/// reject; a fit without a positive μ.
pub fn measure_nonlinearity(
    mesh: &TetMesh,
    material: Material,
    conventions: Conventions,
    stretches: &[f64],
    gradient_tol: f64,
) -> Result<Nonlinearity, Error> {
    check_stretches(stretches)?;
    let mut probe = AffineProbe::new(mesh, material, conventions, gradient_tol)?;
    let volume = probe.volume;
    let mut points = Vec::with_capacity(stretches.len());
    for &l in stretches {
        let side = 1.0 / l.sqrt();
        let (mut e, mut a, mut ok) = (0.0, 0.0, true);
        for axis in 0..3 {
            let mut f = [[0.0; 3]; 3];
            for (k, row) in f.iter_mut().enumerate() {
                row[k] = if k == axis { l } else { side };
            }
            let (ek, ak, ck) = probe.deform(f)?;
            a += ak / 3.0;
            e += ek / 3.0;
            ok &= ck;
        }
        let s = UniaxialStretch::new(l);
        points.push(StretchPoint {
            stretch: l,
            energy: e,
            affine_energy: a,
            invariants: [0.5 * s.i1_minus_3, 0.5 * s.i2_minus_3],
            converged: ok,
        });
    }
    let relaxed: Vec<_> = points
        .iter()
        .map(|p| (p.stretch, p.energy / volume))
        .collect();
    let affine: Vec<_> = points
        .iter()
        .map(|p| (p.stretch, p.affine_energy / volume))
        .collect();
    let (mu, alpha, residual) = fit_mooney_rivlin(&relaxed)?;
    let (mu_affine, alpha_affine, residual_affine) = fit_mooney_rivlin(&affine)?;
    let (kb, ks) = probe.model.spring_constant_sums();
    let bulk_share = kb / (kb + ks);
    let (alpha_network, _) = network_alpha(material.alpha_m * bulk_share, stretches)?;
    Ok(Nonlinearity {
        alpha_m: material.alpha_m,
        mu,
        alpha,
        residual,
        mu_affine,
        alpha_affine,
        residual_affine,
        alpha_network,
        bulk_share,
        volume,
        points,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::SpringConstant;
    use elastocap_shape::{MooneyRivlin, StrainEnergy};

    const STRETCHES: [f64; 8] = [0.7, 0.8, 0.9, 0.95, 1.05, 1.15, 1.3, 1.5];

    #[test]
    fn fit_recovers_an_exact_mooney_rivlin_energy() {
        for alpha in [0.0, 0.3, 0.8] {
            let pts: Vec<_> = STRETCHES
                .iter()
                .map(|&l| {
                    let w = MooneyRivlin { alpha }.density(&UniaxialStretch::new(l)) - 1.5;
                    (l, 2.7 * w)
                })
                .collect();
            let (mu, a, rms) = fit_mooney_rivlin(&pts).unwrap();
            assert!((mu - 2.7).abs() < 1e-12 && (a - alpha).abs() < 1e-12 && rms < 1e-13);
        }
    }

    #[test]
    fn affine_alpha_is_the_isotropic_networks_and_grows_with_alpha_m() {
        let mesh = elastocap_mesh::ball(1.0, 0.45, 1).unwrap();
        let conv = Conventions {
            spring_constant: SpringConstant::RestLengthSquared,
            ..Default::default()
        };
        let mut last = f64::NEG_INFINITY;
        for am in [0.0, 0.4] {
            let m =
                measure_nonlinearity(&mesh, Material::paper(am), conv, &STRETCHES, 1e-9).unwrap();
            assert!(m.points.iter().all(|p| p.converged));
            // Relaxation only lowers the energy.
            assert!(m.points.iter().all(|p| p.energy <= p.affine_energy + 1e-12));
            // The mesh's affine response is the isotropic network's (its edges point every way),
            // with the surface springs' α = 0 mixed in.
            let iso = m.alpha_network;
            assert!(
                (m.alpha_affine - iso).abs() < 0.05,
                "α_m = {am}: affine mesh α̃ {} vs isotropic network {iso}",
                m.alpha_affine
            );
            // Relaxation hardly changes it (the ball is nearly affine, as for μ).
            assert!((m.alpha - m.alpha_affine).abs() < 0.02, "{m:?}");
            // At α_m = 0 the network is not neo-Hookean: α̃ ≈ −0.3, not 0 (measured −0.297 on
            // this mesh; isotropic network −0.30); α̃ grows with α_m.
            if am == 0.0 {
                assert!(m.alpha < -0.2 && m.alpha > -0.4, "{m:?}");
            }
            assert!(m.alpha > last);
            last = m.alpha;
            assert!(m.residual < 0.05, "{}", m.residual);
        }
    }

    #[test]
    fn isotropic_network_alpha_is_linear_between_its_end_points() {
        // The energy is linear in α_m and μ does not depend on it at small strain, so α̃ is
        // nearly linear in α_m; at α_m = 0 it is negative.
        let a0 = network_alpha(0.0, &STRETCHES).unwrap().0;
        let a1 = network_alpha(1.0, &STRETCHES).unwrap().0;
        let ah = network_alpha(0.5, &STRETCHES).unwrap().0;
        assert!(a0 < -0.2, "{a0}");
        assert!(
            a1 > a0 && (ah - 0.5 * (a0 + a1)).abs() < 0.02,
            "{a0} {ah} {a1}"
        );
        // Small stretches only: the fit sees the quartic order.
        assert!(network_alpha(1.5, &STRETCHES).is_err());
    }

    #[test]
    fn bad_stretches_are_rejected() {
        let mesh = elastocap_mesh::ball(1.0, 0.5, 1).unwrap();
        let c = Conventions::default();
        let m = Material::paper(0.0);
        assert!(measure_nonlinearity(&mesh, m, c, &[1.2], 1e-8).is_err());
        assert!(measure_nonlinearity(&mesh, m, c, &[1.2, 1.2], 1e-8).is_err());
        assert!(matches!(
            measure_nonlinearity(&mesh, m, c, &[1.2, 1.0], 1e-8),
            Err(Error::InvalidParameter { .. })
        ));
        assert!(measure_nonlinearity(&mesh, m, c, &[0.3, 1.2], 1e-8).is_err());
        assert!(measure_nonlinearity(&mesh, m, c, &[f64::NAN, 1.2], 1e-8).is_err());
    }
}
