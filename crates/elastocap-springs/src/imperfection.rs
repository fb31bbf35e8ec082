//! Imperfection sensitivity of a body's transition: the rest mesh stretched into a slight
//! spheroid, so that the reference body itself leans prolate or oblate, and the sweep followed
//! through the transition. An instability at a linear threshold γ_c that an imperfection of size
//! ε triggers early (a fold of the imperfect branch) moves with ε (as √ε for an asymmetric
//! bifurcation, Koiter's law) and tends to γ_c as ε → 0; a transition that does not move with ε
//! is set by the body's own nonlinear response instead.

use crate::sweep::{SweepOptions, sweep};
use crate::transition::{check_mu, gyration_axes, poly_fit};
use crate::{Conventions, Error, Material, Model};
use elastocap_mesh::TetMesh;

/// Largest |ε| [`spheroidal_imperfection`] accepts.
pub const MAX_IMPERFECTION: f64 = 0.5;

/// `mesh` stretched by 1 + ε along z and by (1 + ε)^{-1/2} across (volume kept): the rest
/// body becomes a spheroid of axis ratio (1 + ε)^{3/2}, prolate for ε > 0, oblate for ε < 0.
///
/// Errors: ε not finite or |ε| > [`MAX_IMPERFECTION`] ([`Error::InvalidParameter`]).
pub fn spheroidal_imperfection(mesh: &TetMesh, eps: f64) -> Result<TetMesh, Error> {
    if !(eps.is_finite() && eps.abs() <= MAX_IMPERFECTION) {
        return Err(Error::InvalidParameter {
            name: "eps",
            value: eps,
            allowed: "a finite number with |eps| <= 0.5",
        });
    }
    let t = (1.0 + eps).powf(-0.5);
    let mut m = mesh.clone();
    for v in &mut m.vertices {
        v[0] *= t;
        v[1] *= t;
        v[2] *= 1.0 + eps;
    }
    Ok(m)
}

/// Anisotropy ln(a₃/a₁) of sorted gyration axes: 0 for a sphere, continuous through a change
/// of branch (unlike a signed strain, which reads a triaxial shape as prolate or oblate).
pub fn anisotropy(axes: [f64; 3]) -> f64 {
    (axes[2] / axes[0]).ln()
}

/// One accepted step of [`imperfect_sweep`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathPoint {
    /// The activity.
    pub lambda_m: f64,
    /// |γ̃_R| of the network's surface stress with the caller's μ (R = 1).
    pub gamma_r_abs: f64,
    /// [`anisotropy`] of the relaxed vertices.
    pub anisotropy: f64,
    /// The sweep found a fold (snap-through) between the previous step and this one.
    pub fold: bool,
}

/// A sweep of an imperfect body ([`imperfect_sweep`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ImperfectPath {
    /// The imposed ε.
    pub eps: f64,
    /// [`anisotropy`] of the rest mesh.
    pub rest_anisotropy: f64,
    /// Every step, in sweep order.
    pub points: Vec<PathPoint>,
    /// Every relaxation converged with no inverted cell.
    pub all_ok: bool,
}

impl ImperfectPath {
    /// The pair of consecutive steps between which the anisotropy changes fastest per unit
    /// |γ̃_R|: where the body leaves its near-spherical branch, fold or not.
    pub fn fastest_change(&self) -> Option<(PathPoint, PathPoint)> {
        let rate = |p: &(PathPoint, PathPoint)| {
            (p.1.anisotropy - p.0.anisotropy).abs() / (p.1.gamma_r_abs - p.0.gamma_r_abs).abs()
        };
        self.points
            .windows(2)
            .map(|w| (w[0], w[1]))
            .filter(|p| p.1.gamma_r_abs > p.0.gamma_r_abs)
            .max_by(|a, b| rate(a).total_cmp(&rate(b)))
    }

    /// |γ̃_R| brackets of the folds the sweep found.
    pub fn folds(&self) -> Vec<(f64, f64)> {
        self.points
            .windows(2)
            .filter(|w| w[1].fold)
            .map(|w| (w[0].gamma_r_abs, w[1].gamma_r_abs))
            .collect()
    }

    /// Southwell estimate of the critical |γ̃_R| from the path over |γ̃_R| in (lo, hi]: near a
    /// linear instability at γ_c the growth δ of the anisotropy over its rest value obeys
    /// δ/γ = (δ + δ₀)/γ_c, so 1/γ_c is the slope of δ/γ against δ. `None` with fewer than three
    /// points there or a slope that is not positive.
    pub fn southwell(&self, lo: f64, hi: f64) -> Option<f64> {
        let pts: Vec<(f64, f64)> = self
            .points
            .iter()
            .filter(|p| p.gamma_r_abs > lo && p.gamma_r_abs <= hi)
            .map(|p| {
                let d = (p.anisotropy - self.rest_anisotropy).abs();
                (d, d / p.gamma_r_abs)
            })
            .collect();
        let (c, _) = poly_fit(&pts, 1)?;
        (c[1] > 0.0).then(|| 1.0 / c[1])
    }
}

/// Sweeps `mesh` made imperfect by ε ([`spheroidal_imperfection`]) from its rest positions with
/// `opts`, recording each step's |γ̃_R| (surface stress over `mu`), anisotropy and folds.
///
/// Errors: `mu` not a finite number > 0 ([`Error::InvalidParameter`]); what
/// [`spheroidal_imperfection`], [`Model::new`] and [`sweep`] reject.
pub fn imperfect_sweep(
    mesh: &TetMesh,
    eps: f64,
    material: Material,
    conventions: Conventions,
    mu: f64,
    opts: &SweepOptions,
) -> Result<ImperfectPath, Error> {
    check_mu(mu)?;
    let m = spheroidal_imperfection(mesh, eps)?;
    let mut model = Model::new(&m, material, conventions, opts.from)?;
    let mut x = model.rest_positions().to_vec();
    let rest_anisotropy = anisotropy(gyration_axes(&x)?);
    let mut points = Vec::new();
    let mut all_ok = true;
    sweep(&mut model, &mut x, opts, |r, xs| {
        all_ok &= r.ok();
        points.push(PathPoint {
            lambda_m: r.lambda_m,
            gamma_r_abs: r.gamma_stress.abs() / mu,
            anisotropy: anisotropy(gyration_axes(xs)?),
            fold: r.fold.is_some() || r.snap_through,
        });
        Ok(())
    })?;
    Ok(ImperfectPath {
        eps,
        rest_anisotropy,
        points,
        all_ok,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_stretch_keeps_volume_and_sets_the_axis_ratio() {
        let mesh = elastocap_mesh::ball(1.0, 0.5, 1).unwrap();
        let vol = |m: &TetMesh| -> f64 {
            m.tets
                .iter()
                .map(|t| {
                    let p = t.map(|i| m.vertices[i]);
                    crate::terms::volume::signed_volume(&p)
                })
                .sum()
        };
        for eps in [-0.2, 0.0, 0.1] {
            let m = spheroidal_imperfection(&mesh, eps).unwrap();
            assert!((vol(&m) / vol(&mesh) - 1.0).abs() < 1e-12);
            let zmax = m.vertices.iter().map(|v| v[2].abs()).fold(0.0, f64::max);
            let z0 = mesh.vertices.iter().map(|v| v[2].abs()).fold(0.0, f64::max);
            assert!((zmax / z0 - (1.0 + eps)).abs() < 1e-12);
        }
        for mu in [0.0, f64::NAN] {
            assert!(matches!(
                imperfect_sweep(
                    &mesh,
                    0.0,
                    Material::paper(0.4),
                    Conventions::default(),
                    mu,
                    &SweepOptions::default()
                ),
                Err(Error::InvalidParameter { name: "mu", .. })
            ));
        }
        for bad in [f64::NAN, 0.6, -0.51] {
            assert!(matches!(
                spheroidal_imperfection(&mesh, bad),
                Err(Error::InvalidParameter { name: "eps", .. })
            ));
        }
    }

    /// A synthetic path δ = δ₀ γ/(γ_c − γ) (the linear amplification of an imperfection δ₀ at a
    /// threshold γ_c) gives back γ_c by Southwell's construction, and its fastest change is its
    /// last step.
    #[test]
    fn southwell_recovers_the_threshold_of_a_linear_amplification() {
        let (gc, d0, a0) = (2.0, 0.01, 0.02);
        let points: Vec<PathPoint> = (0..40)
            .map(|i| {
                let g = 0.045 * i as f64;
                PathPoint {
                    lambda_m: 1.0 - 0.01 * i as f64,
                    gamma_r_abs: g,
                    anisotropy: a0 + d0 * g / (gc - g),
                    fold: false,
                }
            })
            .collect();
        let path = ImperfectPath {
            eps: 0.0,
            rest_anisotropy: a0,
            points,
            all_ok: true,
        };
        let s = path.southwell(0.5, 1.5).unwrap();
        assert!((s - gc).abs() < 1e-9, "{s}");
        let (_, q) = path.fastest_change().unwrap();
        assert_eq!(q.gamma_r_abs, 0.045 * 39.0);
        assert!(path.folds().is_empty());
        assert!(path.southwell(5.0, 6.0).is_none());
    }
}
