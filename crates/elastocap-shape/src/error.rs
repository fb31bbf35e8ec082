//! The crate's error type.

/// Everything that can go wrong in `elastocap-shape`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A parameter is outside its allowed range (or NaN).
    #[error("invalid parameter {name} = {value}: allowed {allowed}")]
    InvalidParameter {
        /// Parameter name as in the API (`alpha`, `kappa_r`, `lambda0`, ...).
        name: &'static str,
        /// The value given.
        value: f64,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// An iterative solver did not converge.
    #[error("solver did not converge after {iterations} iterations (residual {residual:e})")]
    NotConverged {
        /// Iterations used.
        iterations: usize,
        /// Last residual.
        residual: f64,
    },
    /// No solution exists where one was sought.
    #[error("no solution: {what}")]
    NoSolution {
        /// What was sought, in words.
        what: String,
    },
}

/// The shared root finder's errors in this crate's terms (the public API keeps one error type).
impl From<elastocap_special::Error> for Error {
    fn from(e: elastocap_special::Error) -> Self {
        use elastocap_special::Error as S;
        match e {
            S::InvalidParameter {
                name,
                value,
                allowed,
            } => Error::InvalidParameter {
                name,
                value,
                allowed,
            },
            S::NotConverged {
                iterations,
                residual,
            } => Error::NotConverged {
                iterations,
                residual,
            },
            other => Error::NoSolution {
                what: other.to_string(),
            },
        }
    }
}
