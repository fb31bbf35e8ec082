//! The quick-question subcommands: closed forms and fast solves, answered in well under a
//! second (the mesh in a few).
//!
//! - [`sphere`]: `elastocap sphere threshold`, `elastocap sphere mode`;
//! - [`planar`]: `elastocap planar omega`;
//! - [`shape`]: `elastocap shape minima`;
//! - [`mesh`]: `elastocap mesh ball`.

pub mod mesh;
pub mod planar;
pub mod shape;
pub mod sphere;
