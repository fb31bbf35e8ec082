//! The crate's error type.

use std::path::PathBuf;

/// Errors of this crate.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A parameter is outside its valid range.
    #[error("invalid parameter {name} = {value}: allowed {allowed}")]
    InvalidParameter {
        /// The parameter's name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// The requested mesh would exceed the vertex limit.
    #[error("parameter {name} asks for about {estimated} vertices, more than the limit {limit}")]
    TooLarge {
        /// The parameter that sets the size.
        name: &'static str,
        /// The estimated vertex count.
        estimated: f64,
        /// The limit.
        limit: usize,
    },
    /// Degenerate geometry (coincident, coplanar or non-finite points) or an internal failure
    /// of the triangulation.
    #[error("degenerate geometry: {what}")]
    Degenerate {
        /// What is degenerate.
        what: String,
    },
    /// A mesh fails a validity check (inverted cell, non-manifold surface, bad index).
    #[error("invalid mesh: {what}")]
    InvalidMesh {
        /// What is wrong.
        what: String,
    },
    /// A file could not be parsed.
    #[error("{path}: line {line}: {what}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// The 1-based line where parsing failed.
        line: usize,
        /// What was expected.
        what: String,
    },
    /// An I/O error.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
}
