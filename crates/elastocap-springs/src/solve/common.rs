//! Pieces shared by the Newton and L-BFGS minimisers: the report, option checks, the free-dof
//! bookkeeping and the round-off-aware step acceptance.

use std::fmt;

use crate::Error;

/// Why a minimisation stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum StopReason {
    /// ‖g‖∞ over the free dofs reached the requested gradient tolerance: converged.
    GradientTolerance,
    /// The iteration budget ran out before the gradient tolerance was reached.
    MaxIterations,
    /// No acceptable step could be found along the search direction, even after increasing the
    /// Hessian shift (Newton) or restarting from steepest descent (L-BFGS). Usually the gradient
    /// tolerance is below what the objective's round-off allows at this point.
    LineSearchFailed,
    /// The energy, gradient or Hessian at the current point is NaN or infinite.
    NonFinite,
}

impl StopReason {
    /// A short machine-readable label for CSV output: `"gradient_tol"`, `"max_iterations"`,
    /// `"line_search_failed"` or `"non_finite"`.
    pub fn as_str(self) -> &'static str {
        match self {
            StopReason::GradientTolerance => "gradient_tol",
            StopReason::MaxIterations => "max_iterations",
            StopReason::LineSearchFailed => "line_search_failed",
            StopReason::NonFinite => "non_finite",
        }
    }
}

impl fmt::Display for StopReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// What a minimisation did and where it ended.
///
/// Non-convergence is reported here (`converged == false` and the [`StopReason`]), not as an
/// error; the coordinates passed in hold the last accepted iterate either way.
#[derive(Debug, Clone, PartialEq)]
pub struct SolveReport {
    /// `true` iff ‖g‖∞ over the free dofs is at or below the gradient tolerance at the end.
    pub converged: bool,
    /// Why the iteration stopped.
    pub stop: StopReason,
    /// Number of accepted steps (Newton or L-BFGS iterations).
    pub iterations: usize,
    /// ‖g‖∞ over the free dofs at the final point.
    pub gradient_inf: f64,
    /// The energy at the final point.
    pub energy: f64,
    /// Numeric sparse factorisations attempted (successful or not, including the one for
    /// [`SolveReport::lowest_eigenvalue`]); 0 for L-BFGS.
    pub factorizations: usize,
    /// Largest Hessian shift τ of any step taken (0 if every step was a pure Newton step; always
    /// 0 for L-BFGS).
    pub max_shift: f64,
    /// The shift τ of the last step taken (0 for a pure Newton step, or when no step was taken;
    /// always 0 for L-BFGS).
    pub final_shift: f64,
    /// Estimate of the smallest eigenvalue of the reduced Hessian (free dofs only) at the final
    /// point, when requested (Newton only); negative means the final point is not a local
    /// minimum of the reduced problem. See
    /// [`NewtonOptions::lowest_eigenvalue`](crate::solve::NewtonOptions::lowest_eigenvalue).
    pub lowest_eigenvalue: Option<f64>,
    /// Steps (counted in `iterations` too) taken with a factorisation held from an earlier
    /// point, without a new Hessian or factorisation
    /// ([`Newton::set_reuse_factor`](crate::solve::Newton::set_reuse_factor)); 0 for L-BFGS.
    pub reused_factor_steps: usize,
    /// Line-search trial points rejected because they inverted elements
    /// ([`NewtonOptions::keep_orientation`](crate::solve::NewtonOptions::keep_orientation));
    /// 0 without that option and for L-BFGS.
    pub orientation_rejections: usize,
    /// Wall-clock time of the call, in seconds.
    pub seconds: f64,
}

/// Armijo sufficient-decrease constant c1.
pub(super) const ARMIJO_C1: f64 = 1e-4;

/// Energy differences at or below this are indistinguishable from round-off in the evaluation
/// of an energy of magnitude `max(|f0|, |f1|, 1)`: 100 ε max(1, |F|).
pub(super) fn energy_noise(f0: f64, f1: f64) -> f64 {
    1e2 * f64::EPSILON * f0.abs().max(f1.abs()).max(1.0)
}

/// Checks a gradient tolerance and an iteration budget.
pub(super) fn check_tol_iter(gradient_tol: f64, max_iterations: usize) -> Result<(), Error> {
    if !(gradient_tol.is_finite() && gradient_tol > 0.0) {
        return Err(Error::InvalidParameter {
            name: "gradient_tol",
            value: gradient_tol,
            allowed: "finite and > 0",
        });
    }
    if max_iterations == 0 {
        return Err(Error::InvalidParameter {
            name: "max_iterations",
            value: 0.0,
            allowed: ">= 1",
        });
    }
    Ok(())
}

/// Checks that every fixed dof is `< dim` and appears once.
pub(super) fn check_fixed(fixed: &[usize], dim: usize) -> Result<(), Error> {
    let mut seen = vec![false; dim];
    for &i in fixed {
        if i >= dim {
            return Err(Error::InvalidInput {
                what: format!("fixed dof {i} out of range for {dim} unknowns"),
            });
        }
        if seen[i] {
            return Err(Error::InvalidInput {
                what: format!("fixed dof {i} listed more than once"),
            });
        }
        seen[i] = true;
    }
    Ok(())
}

/// The free dofs in increasing order, given a validated list of fixed ones.
pub(super) fn free_dofs(fixed: &[usize], dim: usize) -> Vec<usize> {
    let mut is_fixed = vec![false; dim];
    for &i in fixed {
        if i < dim {
            is_fixed[i] = true;
        }
    }
    (0..dim).filter(|&i| !is_fixed[i]).collect()
}

/// Checks the length and finiteness of the coordinates handed to a minimiser.
pub(super) fn check_x(x: &[f64], dim: usize) -> Result<(), Error> {
    if x.len() != dim {
        return Err(Error::InvalidInput {
            what: format!(
                "coordinate vector has length {}, objective has {dim} unknowns",
                x.len()
            ),
        });
    }
    if let Some(i) = x.iter().position(|v| !v.is_finite()) {
        return Err(Error::InvalidInput {
            what: format!("coordinate {i} is not finite ({})", x[i]),
        });
    }
    Ok(())
}

/// `out[k] = full[free[k]]`.
pub(super) fn gather(full: &[f64], free: &[usize], out: &mut [f64]) {
    for (o, &i) in out.iter_mut().zip(free) {
        *o = full[i];
    }
}

/// max |v_i| (0 for an empty slice; NaN-propagating).
pub(super) fn norm_inf(v: &[f64]) -> f64 {
    let mut m = 0.0f64;
    for &a in v {
        if a.is_nan() {
            return f64::NAN;
        }
        m = m.max(a.abs());
    }
    m
}

/// Euclidean norm.
pub(super) fn norm2(v: &[f64]) -> f64 {
    dot(v, v).sqrt()
}

/// Dot product.
pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// `true` when every entry is finite.
pub(super) fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|a| a.is_finite())
}
