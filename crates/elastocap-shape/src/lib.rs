//! Nonlinear shape energies of active elastocapillary ellipsoids (Results, "Nonlinear Elasticity and
//! Universality"; Methods, "Nonlinear theory", "Degenerate material nonlinearity: the Gent model",
//! "Feature sharpening").
#![warn(missing_docs)]

pub mod cylinder;
mod error;

pub use cylinder::{Cone, CylinderConvention, cylinder_stretch};
pub use error::Error;
