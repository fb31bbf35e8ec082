//! The crate's error type.

/// Everything that can go wrong in `elastocap-dispersion`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A parameter is outside its allowed range (or NaN).
    #[error("invalid parameter {name} = {value}: allowed {allowed}")]
    InvalidParameter {
        /// Parameter name as in the API (`q_gamma`, `kappa_r`, `l`, ...).
        name: &'static str,
        /// The value given.
        value: f64,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// No surface-wave root decays into the bulk: the wave would outrun the shear wave (leaky).
    #[error("no decaying surface-wave root at q = {q}: leaky beyond the cutoff q_c = {cutoff}")]
    NoDecayingRoot {
        /// The wavenumber asked for.
        q: f64,
        /// The cutoff wavenumber beyond which the root is leaky.
        cutoff: f64,
    },
    /// An iterative root finder did not converge.
    #[error("root finder did not converge after {iterations} iterations (residual {residual:e})")]
    NotConverged {
        /// Iterations used.
        iterations: usize,
        /// Last residual.
        residual: f64,
    },
    /// No root was found where one was sought (by this crate's own searches).
    #[error("no root found: {what}")]
    NoRoot {
        /// What was sought, in words.
        what: String,
    },
    /// The shared root finder of `elastocap-special` found no root: no sign change on its
    /// bracket ([`elastocap_special::Error::NoBracket`]) or a non-finite function value
    /// ([`elastocap_special::Error::NonFinite`]). The lower error is kept whole, so a caller
    /// can match on it and read its fields (the bracket and the function values there).
    #[error(transparent)]
    RootFinder(elastocap_special::Error),
}

/// The shared root finder's failures, in this crate's terms: an invalid parameter and a
/// non-converged iteration map to this crate's variants of the same name; a missing sign change
/// or a non-finite function value (no root where one was sought) is kept whole in
/// [`Error::RootFinder`].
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
            other => Error::RootFinder(other),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_bracket_keeps_its_fields() {
        // x² + 1 has no sign change on [-1, 2]: the shared Brent, run as this crate runs it
        // (its errors converted by `From`), says so with the bracket and f at its ends.
        use elastocap_special::roots::{BrentOptions, try_brent};
        let f = |x: f64| Ok::<f64, Error>(x * x + 1.0);
        let e = try_brent(f, -1.0, 2.0, BrentOptions::default()).unwrap_err();
        let lower = elastocap_special::Error::NoBracket {
            a: -1.0,
            b: 2.0,
            fa: 2.0,
            fb: 5.0,
        };
        match &e {
            Error::RootFinder(elastocap_special::Error::NoBracket { a, b, fa, fb }) => {
                assert_eq!((*a, *b, *fa, *fb), (-1.0, 2.0, 2.0, 5.0));
            }
            other => panic!("expected the wrapped NoBracket, got {other:?}"),
        }
        // Transparent: the message is the lower error's own.
        assert_eq!(e.to_string(), lower.to_string());
    }

    #[test]
    fn invalid_parameters_and_non_convergence_keep_their_variants() {
        let e: Error = elastocap_special::Error::NotConverged {
            iterations: 7,
            residual: 0.5,
        }
        .into();
        assert_eq!(
            e,
            Error::NotConverged {
                iterations: 7,
                residual: 0.5
            }
        );
        let e: Error = elastocap_special::Error::NonFinite {
            x: 1.0,
            fx: f64::INFINITY,
        }
        .into();
        assert!(matches!(
            e,
            Error::RootFinder(elastocap_special::Error::NonFinite { x, .. }) if x == 1.0
        ));
    }
}
