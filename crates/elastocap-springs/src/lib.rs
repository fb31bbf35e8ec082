//! The microscopic ball-spring model of active elastocapillarity (Methods, "Numerics",
//! "Microscopic Model" and "Numerical Methods"; Fig. MicroscopicModel, Fig. Nonlineartheory d–e).
//!
//! A disordered tetrahedral mesh of a ball ([`elastocap_mesh`]) carries the energy of
//! Eq. MicroscopicEnergy, F = F_spring + F_bend + F_vol:
//! Mooney–Rivlin springs on every edge (Eq. MicroscopicEnergySpring), surface springs pre-stressed
//! to extension λ_m < 1 (the active, dilational surface), the discrete bending energy of
//! Eq. DiscreteBending over neighbouring surface triangles, and the volume penalty of
//! Eq. VolumeConstraint.
//!
//! Re-exports: the model, its materials and conventions, the [`Objective`] trait and [`Error`]
//! are at the crate root; each job built on the model is a public namespace of its own
//! ([`solve`], [`sweep`], [`fit`], [`continuum`], [`kappa_fit`], [`measure`], [`spectrum`],
//! [`transition`]).
#![warn(missing_docs)]
#![allow(clippy::needless_range_loop)]

pub mod continuum;
mod error;
pub mod fit;
mod hessian;
pub mod imperfection;
pub mod kappa_fit;
pub mod measure;
mod model;
mod network;
pub mod solve;
pub mod spectrum;
pub mod sweep;
pub mod transition;

pub use error::Error;
pub use hessian::{Objective, SparsePattern};
pub use model::{
    BendingReference, Conventions, LAMBDA_M_MAX, LAMBDA_M_MIN, Material, Model, SpringConstant,
    SurfaceModel, SurfaceStiffness, TermEnergies,
};
mod terms;
