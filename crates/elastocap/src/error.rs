//! Turning the libraries' typed errors into messages about the command line.
//!
//! The libraries name their parameters as in their APIs (`kappa_r`, `q_gamma`, `edge`); the
//! program names its flags (`--kappa-r`, `--q`, `--edge`). [`flags`] maps one to the other, so
//! that `--kappa-r -1` is reported as `invalid value '-1' for '--kappa-r': allowed finite κ̃_R ≥ 0`
//! with the library's own statement of the allowed range.

use std::fmt;

/// An argument value rejected by a library: a usage error (exit status 2).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ArgError {
    /// The flag, e.g. `--kappa-r`.
    pub flag: String,
    /// The value as given (formatted back from the parsed value).
    pub value: String,
    /// What is allowed, in words.
    pub allowed: String,
}

impl ArgError {
    /// An error for `flag` with `value`, allowing `allowed`.
    pub fn new(
        flag: impl Into<String>,
        value: impl Into<String>,
        allowed: impl Into<String>,
    ) -> Self {
        ArgError {
            flag: flag.into(),
            value: value.into(),
            allowed: allowed.into(),
        }
    }
}

impl fmt::Display for ArgError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "invalid value '{}' for '{}': allowed {}",
            self.value, self.flag, self.allowed
        )
    }
}

impl std::error::Error for ArgError {}

/// A scene file of `elastocap run` that cannot be used as written: unreadable, not JSON, an
/// unknown field, a field of the wrong type or a missing one, an inconsistent combination
/// (exit status 2, like an [`ArgError`]). Values out of range are [`ArgError`]s whose flag is
/// the field path (`material.k_m`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SceneError {
    /// The field path (`material.k_mm`, `mesh.ball`), when the error is about one field.
    pub field: Option<String>,
    /// What is wrong, with the line and column for JSON errors.
    pub what: String,
}

impl SceneError {
    /// An error about `field`.
    pub fn field(field: impl Into<String>, what: impl Into<String>) -> Self {
        SceneError {
            field: Some(field.into()),
            what: what.into(),
        }
    }

    /// An error about the whole file.
    pub fn file(what: impl Into<String>) -> Self {
        SceneError {
            field: None,
            what: what.into(),
        }
    }
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.field {
            Some(field) => write!(f, "{field}: {}", self.what),
            None => f.write_str(&self.what),
        }
    }
}

impl std::error::Error for SceneError {}

/// A library error that may be about one named parameter.
pub trait ParamError: std::error::Error + Send + Sync + 'static {
    /// `(parameter name, what is allowed)` if the error rejects a parameter value.
    fn rejected(&self) -> Option<(&'static str, String)>;
}

impl ParamError for elastocap_dispersion::Error {
    fn rejected(&self) -> Option<(&'static str, String)> {
        match self {
            elastocap_dispersion::Error::InvalidParameter { name, allowed, .. } => {
                Some((name, (*allowed).to_owned()))
            }
            _ => None,
        }
    }
}

impl ParamError for elastocap_shape::Error {
    fn rejected(&self) -> Option<(&'static str, String)> {
        match self {
            elastocap_shape::Error::InvalidParameter { name, allowed, .. } => {
                Some((name, (*allowed).to_owned()))
            }
            _ => None,
        }
    }
}

impl ParamError for elastocap_mesh::Error {
    fn rejected(&self) -> Option<(&'static str, String)> {
        match self {
            elastocap_mesh::Error::InvalidParameter { name, allowed, .. } => {
                Some((name, (*allowed).to_owned()))
            }
            elastocap_mesh::Error::TooLarge {
                name,
                estimated,
                limit,
            } => Some((
                name,
                format!("a mesh of at most {limit} vertices (this asks for about {estimated:.0})"),
            )),
            _ => None,
        }
    }
}

impl ParamError for elastocap_springs::Error {
    fn rejected(&self) -> Option<(&'static str, String)> {
        match self {
            elastocap_springs::Error::InvalidParameter { name, allowed, .. } => {
                Some((name, (*allowed).to_owned()))
            }
            elastocap_springs::Error::Mesh(e) => e.rejected(),
            _ => None,
        }
    }
}

/// One row of a [`flags`] table: library parameter name, flag, the value given.
pub type Flag<'a> = (&'static str, &'static str, &'a dyn fmt::Display);

/// Maps a library error to an [`ArgError`] when it rejects a parameter listed in `table`
/// (`(library name, flag, value)`), and passes it on unchanged (a runtime error) otherwise.
///
/// ```
/// use elastocap::{ArgError, error::flags};
/// let kappa_r = -1.0;
/// let e = elastocap_dispersion::sphere::threshold_gamma(2, kappa_r).unwrap_err();
/// let e = flags(e, &[("kappa_r", "--kappa-r", &kappa_r)]);
/// let arg = e.downcast_ref::<ArgError>().unwrap();
/// assert_eq!((arg.flag.as_str(), arg.value.as_str()), ("--kappa-r", "-1"));
/// ```
pub fn flags<E: ParamError>(e: E, table: &[Flag<'_>]) -> anyhow::Error {
    if let Some((name, allowed)) = e.rejected() {
        if let Some((_, flag, value)) = table.iter().find(|(n, _, _)| *n == name) {
            return ArgError::new(*flag, value.to_string(), allowed).into();
        }
    }
    anyhow::Error::new(e)
}
