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
    /// A bracketing root finder got an interval whose ends do not differ in sign.
    #[error("no sign change on [{a:e}, {b:e}]: f = {fa:e}, {fb:e}")]
    NoBracket {
        /// One end.
        a: f64,
        /// The other end.
        b: f64,
        /// `f(a)`.
        fa: f64,
        /// `f(b)`.
        fb: f64,
    },
    /// The function given to an iterative solver returned NaN or ±∞.
    #[error("function not finite at x = {x:e}: f = {fx}")]
    NonFinite {
        /// Where it was evaluated.
        x: f64,
        /// What it returned.
        fx: f64,
    },
}
