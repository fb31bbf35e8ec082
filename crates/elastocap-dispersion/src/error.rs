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
    /// No root was found where one was sought.
    #[error("no root found: {what}")]
    NoRoot {
        /// What was sought, in words.
        what: String,
    },
}

/// The shared root finder's failures, in this crate's terms: a missing sign change or a
/// non-finite function value means no root where one was sought ([`Error::NoRoot`]).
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
            S::NoBracket { a, b, fa, fb } => Error::NoRoot {
                what: format!("sign change in [{a:e}, {b:e}] (f = {fa:e}, {fb:e})"),
            },
            S::NonFinite { x, fx } => Error::NoRoot {
                what: format!("f is not finite at x = {x:e} (f = {fx})"),
            },
            other => Error::NoRoot {
                what: other.to_string(),
            },
        }
    }
}
