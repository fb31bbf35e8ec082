//! Linear dispersion of active elastocapillary solids: the planar half-space ([`planar`]) and the
//! spherical droplet ([`sphere`]).
//!
//! Re-exports: the two geometries stay namespaces (`planar::omega` and `sphere::omega` share a
//! name, as do their options and thresholds), so only [`Error`] is at the crate root.
#![warn(missing_docs)]

mod error;
pub mod planar;
pub mod sphere;

pub use error::Error;
