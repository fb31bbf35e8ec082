//! The crate's error type.

/// Errors of `elastocap-special`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A parameter lies outside its documented domain.
    #[error("invalid parameter `{name}` = {value}: allowed {allowed}")]
    InvalidParameter {
        /// Name of the offending parameter.
        name: &'static str,
        /// The value passed.
        value: f64,
        /// Human-readable description of the allowed range.
        allowed: &'static str,
    },
    /// An iteration stopped before reaching its tolerance.
    #[error("not converged after {iterations} iterations (residual {residual:e})")]
    NotConverged {
        /// Iterations performed.
        iterations: usize,
        /// Residual at the last iteration.
        residual: f64,
    },
}
