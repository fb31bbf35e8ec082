//! The static normal stiffness of a relaxed ball to a radial surface traction of one polar
//! number l (module docs of [`super`], "Static stiffness").

use super::harmonics::{BoundaryWeights, boundary_weights, ylm_at};
use super::{axpy, dot, rigid_modes};
use crate::Error;
use crate::model::Model;
use crate::solve::{Newton, NewtonOptions};

/// The normal stiffness of one polar number l ([`radial_stiffness`]).
#[derive(Clone, Debug, PartialEq)]
pub struct RadialStiffness {
    /// Polar number.
    pub l: u32,
    /// K_lm for m = −l..=l (pressure per normal displacement, units of μ/R).
    pub per_m: Vec<f64>,
    /// Σ_m ⟨t_m, t_m⟩ / Σ_m F_mᵀu_m: independent of how the ball is oriented against the
    /// harmonics' axes (the sums over m of Y_lm(n)Y_lm(n′) are rotation invariant).
    pub mean: f64,
}

/// The static normal stiffness of the state `x` of `model` (an equilibrium: relaxed, with a
/// positive definite Hessian once the rigid motions are fixed) to the radial surface traction
/// t = Y_lm(n) n of polar number `l`, for each real m.
///
/// On the boundary vertices (directions n from the surface centroid, weights A_i a third of
/// the adjacent surface triangles' areas) the nodal forces are F_i = A_i Y_lm(n_i) n_i, with
/// the net force and torque projected out ([`rigid_modes`]; an equilibrated load has a static
/// response); the response is u = H⁻¹F with the six gauge dofs of [`Model::gauge_dofs`] fixed
/// (which fixes only the rigid part of u, and Fᵀu does not see it) and
/// K_lm = ⟨t, t⟩_A / Fᵀu = Σ_i A_i Y_lm(n_i)² / Fᵀu. In the linear theory of the sphere
/// (Eq. DispersionSphere, static) a normal displacement u_r = ε Y_lm needs the pressure
/// K_l ε Y_lm with K_l = K_el(l) + (l − 1)(l + 2)(γ + κ l(l + 1)/R²)/R², the elastic part
/// K_el(l) = (l − 1)(l + 2)|Γ_c(l)|μ/R: tension and bending
/// enter only through Γ = γ̃_R + κ̃_R l(l + 1), so [`super::effective_kappa`] applies to K_l as
/// to an eigenvalue of polar number l — without having to find the mode (the static response
/// to a radial Y_lm traction is one field, whatever modes it excites).
///
/// Errors: `x` of the wrong length or not finite, l = 0 or l above 20
/// ([`Error::InvalidInput`], [`Error::InvalidParameter`]); a Hessian at `x` that is not positive
/// definite with the rigid motions fixed (not a stable equilibrium: [`Error::InvalidInput`]);
/// what [`Model::gauge_dofs`] and [`Newton::new`] reject.
pub fn radial_stiffness(model: &Model, x: &[f64], l: u32) -> Result<RadialStiffness, Error> {
    radial_stiffnesses(model, x, &[l]).map(|mut v| v.remove(0))
}

/// [`radial_stiffness`] for several polar numbers with one factorisation.
///
/// Errors: as [`radial_stiffness`], and an empty `ls` ([`Error::InvalidInput`]).
pub fn radial_stiffnesses(
    model: &Model,
    x: &[f64],
    ls: &[u32],
) -> Result<Vec<RadialStiffness>, Error> {
    if ls.is_empty() {
        return Err(Error::InvalidInput {
            what: "no polar number l given".into(),
        });
    }
    if let Some(&l) = ls.iter().find(|&&l| l == 0 || l > 20) {
        return Err(Error::InvalidParameter {
            name: "l",
            value: f64::from(l),
            allowed: "1 <= l <= 20 (l = 0 is a uniform pressure, not a shape)",
        });
    }
    let BoundaryWeights {
        vertices, w, dirs, ..
    } = boundary_weights(model, x)?;
    let opts = NewtonOptions {
        fixed: model.gauge_dofs(x)?,
        lowest_eigenvalue: false,
        ..Default::default()
    };
    let mut newton = Newton::new(model, opts)?;
    let shift = newton.factorize_at(model, x)?;
    if shift != 0.0 {
        return Err(Error::InvalidInput {
            what: format!(
                "the Hessian at x is not positive definite with the rigid motions fixed (a \
                 shift {shift:e} was needed): the static response needs a stable equilibrium"
            ),
        });
    }
    let q = rigid_modes(x)?;
    let mut out = Vec::with_capacity(ls.len());
    for &l in ls {
        let (mut num, mut den) = (0.0, 0.0);
        let mut per_m = Vec::with_capacity(2 * l as usize + 1);
        for m in -(l as i32)..=(l as i32) {
            let mut f = vec![0.0; x.len()];
            let mut norm_t = 0.0;
            for (&v, n) in vertices.iter().zip(&dirs) {
                let y = ylm_at(l, m, *n);
                norm_t += w[v] * y * y;
                for k in 0..3 {
                    f[3 * v + k] = w[v] * y * n[k];
                }
            }
            for u in &q {
                let a = dot(&f, u);
                axpy(-a, u, &mut f);
            }
            let mut u = f.clone();
            if !newton.solve_factored(&mut u) {
                return Err(Error::LinearAlgebra {
                    what: "the factorised Hessian could not be solved with".into(),
                });
            }
            let work = dot(&f, &u);
            if !(work > 0.0 && work.is_finite()) {
                return Err(Error::InvalidInput {
                    what: format!(
                        "the response to the l = {l}, m = {m} traction does no positive work \
                         ({work:e}): not a stable equilibrium"
                    ),
                });
            }
            per_m.push(norm_t / work);
            num += norm_t;
            den += work;
        }
        out.push(RadialStiffness {
            l,
            per_m,
            mean: num / den,
        });
    }
    Ok(out)
}

/// λ_m step of [`static_l2_threshold`]'s slope.
pub const STATIC_SLOPE_STEP: f64 = 0.025;

/// The l = 2 threshold of the static linear theory of the ball itself: γ (< 0, the network's
/// surface stress, [`crate::continuum::model_surface_stress`]) where its static normal
/// stiffness K_2 ([`radial_stiffness`]), extrapolated linearly in γ from the passive state at
/// λ_m = 1 with its slope between λ_m = 1 and 1 − [`STATIC_SLOPE_STEP`], reaches zero. Each
/// state is relaxed from the rest positions to ‖g‖∞ ≤ `gradient_tol` with the rigid motions
/// fixed. No fitted parameter: on the paper's ball it lies 7 % beyond the zero of the lowest
/// l = 2 eigenvalue and 15 % beyond the sweep's fold (docs/springs.md, "Spectrum").
///
/// Errors: a relaxation that does not converge, a K_2 that does not fall with γ
/// ([`Error::InvalidInput`]); what [`Model::new`], [`Newton`] and [`radial_stiffness`] reject.
pub fn static_l2_threshold(
    mesh: &elastocap_mesh::TetMesh,
    material: crate::Material,
    conventions: crate::Conventions,
    gradient_tol: f64,
) -> Result<f64, Error> {
    let mut pts = Vec::with_capacity(2);
    for lambda_m in [1.0, 1.0 - STATIC_SLOPE_STEP] {
        let model = Model::new(mesh, material, conventions, lambda_m)?;
        let mut x = model.rest_positions().to_vec();
        let opts = NewtonOptions {
            gradient_tol,
            fixed: model.gauge_dofs(&x)?,
            lowest_eigenvalue: false,
            ..Default::default()
        };
        let rep = Newton::new(&model, opts)?.minimize(&model, &mut x)?;
        if !rep.converged {
            return Err(Error::InvalidInput {
                what: format!(
                    "the passive relaxation at λ_m = {lambda_m} did not converge (‖g‖∞ = {:e})",
                    rep.gradient_inf
                ),
            });
        }
        let k = radial_stiffness(&model, &x, 2)?.mean;
        pts.push((crate::continuum::model_surface_stress(&model), k));
    }
    let (g1, k1) = pts[0];
    let (g2, k2) = pts[1];
    let slope = (k1 - k2) / (g1 - g2);
    if !(slope > 0.0 && slope.is_finite()) {
        return Err(Error::InvalidInput {
            what: format!("K_2 does not fall as the surface stress falls (dK_2/dγ = {slope:e})"),
        });
    }
    Ok(g1 - k1 / slope)
}
