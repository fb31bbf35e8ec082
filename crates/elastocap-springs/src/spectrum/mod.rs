//! The spectrum of a relaxed ball against the linear theory of the sphere
//! (Eq. DispersionSphere of the paper, static limit ω → 0).
//!
//! # What is computed
//!
//! [`Spectrum::compute`] gives the lowest `count` eigenpairs of the Hessian H of the model's
//! energy at a state x, **with the six rigid modes removed**, and [`SurfaceBasis`] projects each
//! eigenvector's surface displacement onto vector spherical harmonics, so that each mode gets
//! the polar number l that carries most of its norm.
//!
//! ## Rigid modes: deflation of the full Hessian
//!
//! The sweeps relax the mesh with six gauge dofs fixed ([`crate::Model::gauge_dofs`]); the spectrum of
//! that *reduced* Hessian is a different matrix's (the Hessian restricted to the vectors that
//! leave those six coordinates alone): its eigenvalues interlace with, but are not, the elastic
//! eigenvalues, and its eigenvectors are bent by the constraint. Here the **full** Hessian
//! (3N unknowns, nothing fixed) is used instead, and the rigid motions are deflated: Q is an
//! orthonormal basis of the three translations and the three infinitesimal rotations about the
//! centroid of x ([`rigid_modes`]), P = I − QQᵀ, and the iteration runs on the operator
//! P (H + sI)⁻¹ P. For an energy invariant under rigid motions, at an equilibrium, the columns of
//! Q are exact null vectors of H, so P commutes with H and the eigenpairs found are exactly the
//! non-rigid eigenpairs of H (away from equilibrium, those of PHP: the rotations are null
//! vectors of H only up to terms in the gradient, ‖g‖∞ ≤ 10⁻⁸ at the sweeps' states).
//!
//! ## Shift-invert block Lanczos with full reorthogonalisation
//!
//! H + sI is factorised once per state with faer's sparse Cholesky, through [`Newton`] built
//! with no fixed dofs (its symbolic analysis is done once per mesh in [`Spectrum::new`] and
//! reused at every state; [`Newton::factorize_shifted_at`], [`Newton::solve_shifted`]). The
//! shift s > 0 is 10⁻⁷ max|H_ii| by default (H is positive semi-definite at a stable state, so
//! H + sI is positive definite), raised tenfold until the factorisation succeeds at an unstable
//! state (then the negative eigenvalues above −s are the ones found first). A block of
//! [`SpectrumOptions::block`] vectors is multiplied by P (H + sI)⁻¹ P (one triangular solve per
//! vector), orthogonalised twice against Q and every earlier basis vector (full
//! reorthogonalisation: the Krylov basis stays orthonormal to round-off) and appended. The
//! block, not a single vector, is what finds the (2l + 1)-fold near-degenerate clusters of a
//! nearly spherical ball. After each block the Rayleigh–Ritz problem of H itself on the basis V
//! (VᵀHV, with H V kept alongside V) gives Ritz pairs (θ, y); the iteration stops when the
//! lowest `count` have ‖Hy − θy‖ ≤ `tol`·max|H_ii| (or the basis reaches its cap, reported as
//! not converged).
//!
//! ## Vector spherical harmonics
//!
//! On the boundary vertices (directions n from the surface centroid, weights one third of the
//! adjacent surface triangles' areas) the displacement u is fitted by weighted least squares
//! with the real orthonormal harmonics of [`elastocap_special::real_spherical_harmonic`] in the
//! three families Y_lm n (radial), ∇_S Y_lm/√(l(l+1)) (spheroidal, tangential) and
//! n × ∇_S Y_lm/√(l(l+1)) (toroidal), 0 ≤ l ≤ l_max (the tangential ones from l = 1); ∇_S by
//! central differences along two tangent directions (step 10⁻⁵, error ≈ 10⁻¹⁰). The share of
//! the fitted field's weighted norm in each l (and family) gives the mode's dominant l and its
//! fraction; what the fit leaves is reported as `unresolved`. The mode shapes of Eq.
//! DispersionSphere are the spheroidal ones (radial and tangential parts of one l); toroidal
//! modes do not change the shape.
//!
//! ## Against the linear theory
//!
//! The static threshold of Eq. DispersionSphere (docs/paper-corrections.md):
//! Γ = γ̃_R + κ̃_R l(l + 1) reaches Γ_c(l) = −2(2l² + 4l + 3)/(l(l + 2)(2l + 1)) (−19/20 for
//! l = 2), i.e. γ_c = μR Γ_c(l) − κ l(l + 1)/R² in dimensional units
//! ([`predicted_threshold_gamma`]). The stiffness of a mode of polar number l is, in that
//! theory, linear in the surface stress with a slope that bending shares: adding κ shifts it as
//! a tension κ l(l + 1)/R² would. [`effective_kappa`] and [`effective_mu`] invert that for the
//! ball's own eigenvalues.
//!
//! ## Static stiffness
//!
//! [`radial_stiffness`] asks the ball directly what the static theory is about: the normal
//! stiffness K_l (pressure per normal displacement) to a radial surface traction Y_lm n, one
//! sparse solve per m with the factorised Hessian. In the static limit of Eq. DispersionSphere
//! K_l = (l − 1)(l + 2)[|Γ_c(l)|μ/R + (γ + κ l(l + 1)/R²)/R²]: its elastic part gives μ, its
//! slope in γ the coupling to the surface stress, its stiffening by bending κ for each l, and
//! its zero the threshold ([`static_l2_threshold`] extrapolates K_2 linearly in γ from the
//! passive ball). No mode has to be found or labelled, and the mass matrix (the identity here)
//! does not enter.

use crate::solve::{Newton, NewtonOptions};
use crate::{Error, Objective, SparsePattern};
use elastocap_mesh::vec3::{cross, sub};
use nalgebra::{DMatrix, SymmetricEigen};

mod harmonics;
mod stiffness;
mod theory;
mod track;

pub use harmonics::{Family, Harmonics, LShare, SurfaceBasis, default_l_max, ylm_and_gradient};
use std::time::Instant;
pub use stiffness::{
    RadialStiffness, STATIC_SLOPE_STEP, radial_stiffness, radial_stiffnesses, static_l2_threshold,
};
pub use theory::{effective_kappa, effective_mu, predicted_threshold_gamma};
pub use track::{Mode, SpectrumStep, StateSpectrum, modes_at, sweep_with_spectrum, zero_crossing};

/// Options of [`Spectrum`].
#[derive(Clone, Debug, PartialEq)]
pub struct SpectrumOptions {
    /// Number of lowest non-rigid eigenpairs wanted (≥ 1; default 10).
    pub count: usize,
    /// Vectors per block of the Lanczos iteration (≥ 1; default 6, above the 5-fold l = 2
    /// cluster).
    pub block: usize,
    /// Residual tolerance: ‖Hv − λv‖ ≤ `tol` · max|H_ii| (> 0; default 10⁻¹⁰).
    pub tol: f64,
    /// Largest basis (default 400 vectors); reaching it without convergence is reported.
    pub max_basis: usize,
    /// Shift s of H + sI relative to max|H_ii| (> 0; default 10⁻⁷); raised tenfold while
    /// H + sI cannot be factorised.
    pub relative_shift: f64,
}

impl Default for SpectrumOptions {
    fn default() -> Self {
        SpectrumOptions {
            count: 10,
            block: 6,
            tol: 1e-10,
            max_basis: 400,
            relative_shift: 1e-7,
        }
    }
}

impl SpectrumOptions {
    /// Checks the ranges stated on the fields.
    pub fn validate(&self) -> Result<(), Error> {
        let bad = |name, value: f64, allowed| {
            Err(Error::InvalidParameter {
                name,
                value,
                allowed,
            })
        };
        if self.count == 0 {
            return bad("count", 0.0, "count >= 1");
        }
        if self.block == 0 {
            return bad("block", 0.0, "block >= 1");
        }
        if !(self.tol > 0.0 && self.tol.is_finite()) {
            return bad("tol", self.tol, "a finite number > 0");
        }
        if self.max_basis < self.count + self.block {
            return bad(
                "max_basis",
                self.max_basis as f64,
                "max_basis >= count + block",
            );
        }
        if !(self.relative_shift > 0.0 && self.relative_shift < 1.0) {
            return bad(
                "relative_shift",
                self.relative_shift,
                "0 < relative_shift < 1",
            );
        }
        Ok(())
    }
}

/// The lowest non-rigid eigenpairs at one state.
#[derive(Clone, Debug)]
pub struct Eigenpairs {
    /// Eigenvalues, ascending.
    pub values: Vec<f64>,
    /// Unit eigenvectors (full length 3N, orthogonal to the rigid modes), in the same order.
    pub vectors: Vec<Vec<f64>>,
    /// ‖Hv − λv‖ of each pair.
    pub residuals: Vec<f64>,
    /// Every residual at or below `tol` · max|H_ii|.
    pub converged: bool,
    /// The shift s of the factorised H + sI.
    pub shift: f64,
    /// Basis vectors built.
    pub basis: usize,
    /// Triangular solves (one per basis vector).
    pub solves: usize,
    /// Wall time, seconds.
    pub seconds: f64,
}

/// An orthonormal basis (Gram–Schmidt, twice) of the six rigid motions of the point set x
/// (flattened x, y, z per vertex): the three translations and the rotations about the three
/// axes through its centroid.
///
/// Errors: a length that is not a positive multiple of 3, non-finite entries, or points that
/// do not span a plane (fewer than six independent rigid motions) ([`Error::InvalidInput`]).
pub fn rigid_modes(x: &[f64]) -> Result<Vec<Vec<f64>>, Error> {
    if x.is_empty() || x.len() % 3 != 0 || !x.iter().all(|v| v.is_finite()) {
        return Err(Error::InvalidInput {
            what: format!(
                "rigid modes need finite coordinates, three per vertex (got {} values)",
                x.len()
            ),
        });
    }
    let n = x.len() / 3;
    let mut c = [0.0; 3];
    for p in x.chunks(3) {
        for k in 0..3 {
            c[k] += p[k] / n as f64;
        }
    }
    let mut q: Vec<Vec<f64>> = Vec::with_capacity(6);
    let mut candidates: Vec<Vec<f64>> = Vec::with_capacity(6);
    for k in 0..3 {
        candidates.push(
            (0..x.len())
                .map(|i| f64::from(u8::from(i % 3 == k)))
                .collect(),
        );
    }
    for k in 0..3 {
        let mut w = [0.0; 3];
        w[k] = 1.0;
        candidates.push(
            x.chunks(3)
                .flat_map(|p| cross(w, sub([p[0], p[1], p[2]], c)))
                .collect(),
        );
    }
    for mut v in candidates {
        let before = norm2(&v);
        for _ in 0..2 {
            for u in &q {
                let a = dot(&v, u);
                axpy(-a, u, &mut v);
            }
        }
        let after = norm2(&v);
        if after.is_nan() || after <= 1e-10 * before {
            return Err(Error::InvalidInput {
                what: "the points do not have six independent rigid motions (collinear?)".into(),
            });
        }
        v.iter_mut().for_each(|a| *a /= after);
        q.push(v);
    }
    Ok(q)
}

/// Shift-invert block Lanczos for the lowest non-rigid eigenpairs of an objective's Hessian
/// (module docs). Holds the symbolic factorisation of the full Hessian pattern, computed once.
pub struct Spectrum {
    opts: SpectrumOptions,
    newton: Newton,
    pattern: SparsePattern,
    h: Vec<f64>,
}

impl Spectrum {
    /// Validates the options and runs the symbolic analysis of `obj`'s full Hessian pattern
    /// (no fixed dofs).
    ///
    /// Errors: invalid options ([`Error::InvalidParameter`]), a dimension that is not a
    /// multiple of 3, or an invalid pattern ([`Error::InvalidInput`]), or the analysis failing
    /// ([`Error::LinearAlgebra`]).
    pub fn new(obj: &impl Objective, opts: SpectrumOptions) -> Result<Self, Error> {
        opts.validate()?;
        if obj.dim() == 0 || obj.dim() % 3 != 0 {
            return Err(Error::InvalidInput {
                what: format!(
                    "the spectrum needs three unknowns per vertex, the objective has {}",
                    obj.dim()
                ),
            });
        }
        let newton = Newton::new(
            obj,
            NewtonOptions {
                lowest_eigenvalue: false,
                ..Default::default()
            },
        )?;
        let pattern = obj.hessian_pattern().clone();
        let h = vec![0.0; pattern.nnz()];
        Ok(Spectrum {
            opts,
            newton,
            pattern,
            h,
        })
    }

    /// The options.
    pub fn options(&self) -> &SpectrumOptions {
        &self.opts
    }

    /// The lowest [`SpectrumOptions::count`] eigenpairs of the Hessian of `obj` at `x` with the
    /// rigid modes of x deflated (module docs). Not converging within the basis cap is
    /// reported in [`Eigenpairs::converged`], not an error.
    ///
    /// Errors: `x` of the wrong length or not finite, a Hessian that is not finite, another
    /// pattern than the one analysed ([`Error::InvalidInput`]); fewer non-rigid dofs than
    /// `count` ([`Error::InvalidParameter`]); no shift up to max|H_ii| that can be factorised
    /// ([`Error::LinearAlgebra`]).
    pub fn compute(&mut self, obj: &impl Objective, x: &[f64]) -> Result<Eigenpairs, Error> {
        let t0 = Instant::now();
        let n = self.pattern.n;
        if obj.dim() != n || x.len() != n {
            return Err(Error::InvalidInput {
                what: format!(
                    "spectrum built for {n} unknowns, got an objective of {} and x of {}",
                    obj.dim(),
                    x.len()
                ),
            });
        }
        let p = obj.hessian_pattern();
        if p.col_ptr != self.pattern.col_ptr || p.row_idx != self.pattern.row_idx {
            return Err(Error::InvalidInput {
                what: "objective's Hessian pattern differs from the one analysed".into(),
            });
        }
        let k = self.opts.count;
        if n < k + 6 {
            return Err(Error::InvalidParameter {
                name: "count",
                value: k as f64,
                allowed: "count <= 3N − 6 (the non-rigid dofs)",
            });
        }
        let q = rigid_modes(x)?;
        obj.hessian_values(x, &mut self.h);
        if !self.h.iter().all(|v| v.is_finite()) {
            return Err(Error::InvalidInput {
                what: "the Hessian at x is not finite".into(),
            });
        }
        let scale = (0..n)
            .filter_map(|j| self.pattern.find(j, j))
            .map(|kk| self.h[kk].abs())
            .fold(0.0f64, f64::max);
        let scale = if scale > 0.0 { scale } else { 1.0 };
        let mut shift = self.opts.relative_shift * scale;
        while !self.newton.factorize_shifted_at(obj, x, shift)? {
            shift *= 10.0;
            if shift > scale {
                return Err(Error::LinearAlgebra {
                    what: format!(
                        "H + sI not positive definite up to s = {shift:e} (max |H_ii| = {scale:e})"
                    ),
                });
            }
        }
        let cap = self.opts.max_basis.min(n - 6);
        let tol = self.opts.tol * scale;
        let mut basis: Vec<Vec<f64>> = Vec::new();
        let mut hbasis: Vec<Vec<f64>> = Vec::new();
        // VᵀHV, grown by rows and columns as the basis grows.
        let mut m = DMatrix::<f64>::zeros(0, 0);
        let mut solves = 0usize;
        let mut seed = 0u64;
        let mut block: Vec<Vec<f64>> = (0..self.opts.block)
            .map(|_| {
                seed += 1;
                hash_vector(n, seed)
            })
            .collect();
        let mut result: Option<RitzPairs> = None;
        let mut converged = false;
        loop {
            // Orthonormalise the new block against Q, the basis and itself (twice).
            let mut added = Vec::new();
            for mut v in block.drain(..) {
                let before = norm2(&v);
                if !(before > 0.0 && before.is_finite()) {
                    continue;
                }
                for _ in 0..2 {
                    for u in q.iter().chain(&basis).chain(&added) {
                        let a = dot(&v, u);
                        axpy(-a, u, &mut v);
                    }
                }
                let after = norm2(&v);
                if after > 1e-8 * before && basis.len() + added.len() < cap {
                    v.iter_mut().for_each(|a| *a /= after);
                    added.push(v);
                }
            }
            if added.is_empty() {
                // Invariant subspace (or cap): fresh directions while room is left.
                if basis.len() < cap && result.as_ref().is_none_or(|r| r.0.len() < k) {
                    seed += 1;
                    block.push(hash_vector(n, 1000 + seed));
                    if seed > 100 {
                        break;
                    }
                    continue;
                }
                break;
            }
            let old = basis.len();
            let mut mm = DMatrix::<f64>::zeros(old + added.len(), old + added.len());
            mm.view_mut((0, 0), (old, old)).copy_from(&m);
            for v in &added {
                let mut hv = vec![0.0; n];
                self.pattern.mul_vec(&self.h, v, &mut hv);
                basis.push(v.clone());
                hbasis.push(hv);
            }
            for j in old..basis.len() {
                for i in 0..=j {
                    let a = dot(&basis[i], &hbasis[j]);
                    mm[(i, j)] = a;
                    mm[(j, i)] = a;
                }
            }
            m = mm;
            // Rayleigh–Ritz with H on the basis.
            if basis.len() >= k {
                let eig =
                    SymmetricEigen::try_new(m.clone(), f64::EPSILON, 10_000).ok_or_else(|| {
                        Error::LinearAlgebra {
                            what: "dense eigen-solver of the Rayleigh–Ritz matrix did not converge"
                                .into(),
                        }
                    })?;
                let mut order: Vec<usize> = (0..eig.eigenvalues.len()).collect();
                order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
                let mut vals = Vec::with_capacity(k);
                let mut vecs = Vec::with_capacity(k);
                let mut res = Vec::with_capacity(k);
                for &c in order.iter().take(k) {
                    let theta = eig.eigenvalues[c];
                    let mut y = vec![0.0; n];
                    let mut hy = vec![0.0; n];
                    for (j, (v, hv)) in basis.iter().zip(&hbasis).enumerate() {
                        let s = eig.eigenvectors[(j, c)];
                        axpy(s, v, &mut y);
                        axpy(s, hv, &mut hy);
                    }
                    let ny = norm2(&y);
                    y.iter_mut().for_each(|a| *a /= ny);
                    hy.iter_mut().for_each(|a| *a /= ny);
                    axpy(-theta, &y, &mut hy);
                    res.push(norm2(&hy));
                    vals.push(theta);
                    vecs.push(y);
                }
                converged = res.iter().all(|&r| r <= tol);
                result = Some((vals, vecs, res));
                if converged {
                    break;
                }
            }
            if basis.len() >= cap {
                break;
            }
            // Next block: P (H + sI)⁻¹ P of the block just added.
            for v in &basis[old..] {
                let mut w = v.clone();
                if !self.newton.solve_shifted(&mut w) {
                    return Err(Error::LinearAlgebra {
                        what: "no factorisation of H + sI to solve with".into(),
                    });
                }
                solves += 1;
                block.push(w);
            }
        }
        let Some((values, vectors, residuals)) = result else {
            return Err(Error::LinearAlgebra {
                what: format!("the Krylov basis stopped at {} vectors", basis.len()),
            });
        };
        Ok(Eigenpairs {
            values,
            vectors,
            residuals,
            converged,
            shift,
            basis: basis.len(),
            solves,
            seconds: t0.elapsed().as_secs_f64(),
        })
    }
}

/// Ritz values, unit Ritz vectors and their residual norms.
type RitzPairs = (Vec<f64>, Vec<Vec<f64>>, Vec<f64>);

/// Deterministic structure-free vector (splitmix64 of index and seed), entries in [−½, ½).
fn hash_vector(n: usize, seed: u64) -> Vec<f64> {
    (0..n as u64)
        .map(|i| {
            let mut z = i
                .wrapping_add(seed.wrapping_mul(0xD1B5_4A32_D192_ED03))
                .wrapping_add(0x9E37_79B9_7F4A_7C15);
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            (z >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        })
        .collect()
}

pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

pub(crate) fn norm2(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

pub(crate) fn axpy(a: f64, x: &[f64], y: &mut [f64]) {
    y.iter_mut().zip(x).for_each(|(yi, xi)| *yi += a * xi);
}

#[cfg(test)]
mod tests;
