//! Minimisers of an [`Objective`](crate::Objective): the relaxation of the spring mesh at each
//! step of the continuation in the activity λ_m (Methods, "Numerics").
//!
//! The paper relaxes the mesh with SciPy's BFGS to a gradient norm of 10⁻²; here the mesh is
//! relaxed much more tightly (‖g‖∞ = 10⁻⁸ by default) so that shapes and the snap-through
//! points of the continuation do not depend on the stopping rule.
//!
//! # Methods
//!
//! * [`Newton`] — sparse Newton on the free dofs (fixed dofs removed from the system). The
//!   Hessian's symbolic Cholesky analysis (faer, AMD ordering) is done once in [`Newton::new`]
//!   and reused by every numeric factorisation. Indefinite Hessians — near folds of the
//!   continuation, where the Hessian becomes singular — are handled by factorising H + τI with
//!   a shift τ ≥ 0 raised tenfold until the sparse Cholesky succeeds (τ = 0 first; the first
//!   non-zero τ is at least 10⁻⁸ max|H_ii| and above −min H_ii; each iteration starts from a
//!   tenth of the previous τ, Levenberg–Marquardt style; Nocedal & Wright, "Cholesky with
//!   added multiple of the identity"), so every direction is a descent direction. The
//!   report can carry an estimate of the lowest eigenvalue of the reduced Hessian at the
//!   solution, the stability test of the continuation. Optionally
//!   ([`Newton::set_reuse_factor`]) a minimisation begins with chord steps on the factorisation
//!   already held from a nearby point, while each cuts ‖g‖∞ at least fourfold
//!   ([`REUSE_CONTRACTION`]); the continuation uses this, so a step along a smooth branch needs
//!   no factorisation of its own.
//! * [`lbfgs`] — limited-memory BFGS with a strong-Wolfe line search, for meshes too large to
//!   factorise. Linear convergence; expect many more iterations.
//!
//! # Accuracy: `gradient_tol`
//!
//! Both stop when ‖g‖∞ over the free dofs is at or below `gradient_tol`
//! ([`NewtonOptions::gradient_tol`], [`LbfgsOptions::gradient_tol`]). That is the one accuracy
//! knob. Reaching 10⁻⁸ on energies of order 1–100 needs steps whose energy change is below what
//! F can resolve in floating point (|ΔF| ≲ ε|F|), where a plain Armijo test is decided by
//! round-off. The line searches therefore accept a step either by Armijo (c1 = 10⁻⁴) or, when
//! |ΔF| ≤ 100 ε max(1, |F|), if the gradient norm ‖g‖₂ decreased; Newton also accepts the full
//! step when the quadratic model predicts a change below that level, the observed change is at
//! most 1000 times it, and ‖g‖₂ decreased. When no acceptable step exists the solver stops with
//! [`StopReason::LineSearchFailed`]: the tolerance is below what this objective's round-off
//! allows.
//!
//! Not converging is never an error: the [`SolveReport`] says `converged: false` and why.
//! Errors are for invalid options or input and for genuine linear-algebra failures.
//!
//! # Example
//!
//! ```
//! use elastocap_springs::solve::{Newton, NewtonOptions};
//! use elastocap_springs::{Objective, SparsePattern};
//!
//! /// Two unit springs 0–1–2 of rest length 1 on a line: translation invariant.
//! struct Springs(SparsePattern);
//! impl Objective for Springs {
//!     fn dim(&self) -> usize { 3 }
//!     fn energy(&self, x: &[f64]) -> f64 {
//!         0.5 * ((x[1] - x[0] - 1.0).powi(2) + (x[2] - x[1] - 1.0).powi(2))
//!     }
//!     fn gradient(&self, x: &[f64], g: &mut [f64]) -> f64 {
//!         let (a, b) = (x[1] - x[0] - 1.0, x[2] - x[1] - 1.0);
//!         g.copy_from_slice(&[-a, a - b, b]);
//!         self.energy(x)
//!     }
//!     fn hessian_pattern(&self) -> &SparsePattern { &self.0 }
//!     fn hessian_values(&self, _x: &[f64], v: &mut [f64]) {
//!         // lower triangle, column by column: (0,0) (1,0) (1,1) (2,1) (2,2)
//!         v.copy_from_slice(&[1.0, -1.0, 2.0, -1.0, 1.0]);
//!     }
//! }
//!
//! let obj = Springs(SparsePattern::from_entries(3, [(1, 0), (2, 1)]));
//! // Fix dof 0: gauge fixing of the translation.
//! let opts = NewtonOptions { fixed: vec![0], ..Default::default() };
//! let mut newton = Newton::new(&obj, opts)?;
//! let mut x = vec![0.0, 0.5, 3.0];
//! let report = newton.minimize(&obj, &mut x)?;
//! assert!(report.converged);
//! assert!((x[2] - 2.0).abs() < 1e-12);
//! // Reduced Hessian [[2, -1], [-1, 1]]: λ_min = (3 - √5) / 2.
//! let lam = report.lowest_eigenvalue.unwrap();
//! assert!((lam - (3.0 - 5f64.sqrt()) / 2.0).abs() < 1e-12);
//! # Ok::<(), elastocap_springs::Error>(())
//! ```

mod common;
mod lbfgs;
mod newton;
mod ordering;
#[cfg(test)]
mod test_objectives;

pub use common::{SolveReport, StopReason};
pub use lbfgs::{LbfgsOptions, lbfgs};
pub use newton::{
    FactorOrdering, NESTED_DISSECTION_MIN_DOFS, Newton, NewtonOptions, REUSE_CONTRACTION,
};
