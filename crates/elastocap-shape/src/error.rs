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
    /// No solution exists where one was sought (by this crate's own searches).
    #[error("no solution: {what}")]
    NoSolution {
        /// What was sought, in words.
        what: String,
    },
    /// A shared solver of `elastocap-special` failed for lack of a solution: no sign change on
    /// a root finder's bracket ([`elastocap_special::Error::NoBracket`]), a non-finite function
    /// value ([`elastocap_special::Error::NonFinite`]). The lower error is kept whole, so a
    /// caller can match on it and read its fields.
    #[error(transparent)]
    Special(elastocap_special::Error),
}

/// The shared solvers' errors in this crate's terms (the public API keeps one error type): an
/// invalid parameter and a non-converged iteration map to this crate's variants of the same
/// name, everything else is kept whole in [`Error::Special`].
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
            other => Error::Special(other),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_bracket_keeps_its_fields() {
        // x² + 1 has no sign change on [-1, 2]: the shared Brent, its errors converted by
        // `From` as this crate's solvers convert them, reports the bracket and f at its ends.
        use elastocap_special::roots::{BrentOptions, try_brent};
        let f = |x: f64| Ok::<f64, Error>(x * x + 1.0);
        let e = try_brent(f, -1.0, 2.0, BrentOptions::default()).unwrap_err();
        let want = elastocap_special::Error::NoBracket {
            a: -1.0,
            b: 2.0,
            fa: 2.0,
            fb: 5.0,
        };
        assert_eq!(e, Error::Special(want.clone()));
        assert_eq!(e.to_string(), want.to_string());
        let e: Error = elastocap_special::Error::InvalidParameter {
            name: "n",
            value: 0.0,
            allowed: "n >= 1",
        }
        .into();
        assert!(matches!(e, Error::InvalidParameter { name: "n", .. }));
    }
}
