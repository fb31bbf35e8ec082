//! The crate's error type.

/// Everything that can go wrong in `elastocap-springs`.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A parameter is outside its allowed range (or NaN).
    #[error("invalid parameter {name} = {value}: allowed {allowed}")]
    InvalidParameter {
        /// Parameter name as in the API and the scene (`k_m`, `lambda_m`, ...).
        name: &'static str,
        /// The value given.
        value: f64,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// Input of the wrong size or shape (coordinate vectors, point sets, dof lists).
    #[error("invalid input: {what}")]
    InvalidInput {
        /// What is wrong, in words.
        what: String,
    },
    /// The mesh cannot carry the model (no surface, degenerate rest geometry, ...).
    #[error(transparent)]
    Mesh(#[from] elastocap_mesh::Error),
    /// A sparse factorisation failed for a reason other than indefiniteness.
    #[error("linear algebra failure: {what}")]
    LinearAlgebra {
        /// What failed.
        what: String,
    },
    /// A computation would need more memory than its budget (checked before allocating).
    #[error("{what} needs {bytes} bytes, more than the limit of {limit} bytes")]
    TooLarge {
        /// What would be allocated.
        what: String,
        /// Bytes it needs.
        bytes: u64,
        /// The budget.
        limit: u64,
    },
    /// A least-squares fit has no (unique) answer, e.g. a quadric that is not an ellipsoid.
    #[error("fit failed: {what}")]
    Fit {
        /// Why.
        what: String,
    },
    /// The continuum side of a comparison failed.
    #[error(transparent)]
    Shape(#[from] elastocap_shape::Error),
    /// The shared root finder failed.
    #[error(transparent)]
    Special(#[from] elastocap_special::Error),
}
