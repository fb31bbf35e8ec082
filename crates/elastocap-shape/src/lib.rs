//! Nonlinear shape energies of active elastocapillary ellipsoids (Results, "Nonlinear Elasticity and
//! Universality"; Methods, "Nonlinear theory", "Degenerate material nonlinearity: the Gent model",
//! "Feature sharpening").
#![warn(missing_docs)]

mod critical;
pub mod cylinder;
mod ellipsoid;
mod error;
mod material;
mod minimize;
mod phase;
mod tps;

pub use critical::{CriticalPoint, critical_point, critical_point_along, gent_critical_point};
pub use cylinder::{Cone, CylinderConvention, cylinder_stretch};
pub use ellipsoid::{
    Ellipsoid, GentEllipsoid, Landau, MooneyRivlinEllipsoid, ellipsoid_area, ellipsoid_bending,
};
pub use error::Error;
pub use material::{Gent, MooneyRivlin, NeoHookean, StrainEnergy, UniaxialStretch};
pub use minimize::{MinimaOptions, MinimaReport, Minimum, Shape};
pub use phase::{
    LineKind, LinePoint, Phase, PhaseGrid, TraceOptions, TransitionLine, Window, first_order_point,
    minima_along_gamma, phase_grid, spinodal_point, transition_lines,
};
pub use tps::{Scalar, Tps};
