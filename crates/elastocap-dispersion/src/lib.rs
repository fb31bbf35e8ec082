//! Linear dispersion of active elastocapillary solids: the planar half-space ([`planar`]) and the
//! spherical droplet ([`sphere`]).
#![warn(missing_docs)]

mod error;
pub mod planar;
pub mod sphere;

pub use error::Error;
