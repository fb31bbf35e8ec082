//! Nonlinear shape energies of active elastocapillary ellipsoids (Results, "Nonlinear Elasticity and
//! Universality"; Methods, "Nonlinear theory", "Degenerate material nonlinearity: the Gent model",
//! "Feature sharpening").
//!
//! # Ellipsoid energies
//! - [`StrainEnergy`]: incompressible strain-energy densities over μ in the invariants and
//!   principal stretches of a uniaxial stretch ([`NeoHookean`], [`MooneyRivlin`], [`Gent`]; any
//!   other model plugs in by implementing the trait).
//! - [`Ellipsoid`] (and its two named forms [`MooneyRivlinEllipsoid`], [`GentEllipsoid`]):
//!   $\tilde F(\lambda) = F/(\mu R^3) = \frac{4\pi}{3}W(\lambda) + \tilde\gamma_R\tilde A(\lambda_0\lambda) +
//!   \tilde\kappa_R\tilde F_\mathrm{bend}(\lambda_0\lambda)$ (Methods normalisation, Eqs. Fel,
//!   AEllipsoid, Fbend); the stress-free body is an ellipsoid of stretch λ₀, elasticity sees λ,
//!   area and bending the current shape λ₀λ.
//! - Exact derivatives and Taylor coefficients through [`Tps`] (truncated power series);
//!   [`Landau`] coefficients of Eq. LandauFreeEnergy; [`critical_point`] ($A_2 = A_3 = 0$) for
//!   Mooney–Rivlin, [`gent_critical_point`], [`critical_point_along`] for any family.
//! - [`MinimaReport`]: every local minimum on $[\lambda_{lo}, \lambda_{hi}]$, classified as
//!   [`Shape`]; [`phase_grid`] and [`transition_lines`] for phase diagrams.
//!
//! Re-exports: every item is at the crate root and the modules are private, except the
//! feature-sharpening models, their own namespace ([`cylinder`]).
#![warn(missing_docs)]

mod critical;
pub mod cylinder;
mod ellipsoid;
mod error;
mod material;
mod minimize;
mod near_critical;
mod phase;
mod spinodal;
mod tps;

pub use critical::{
    CriticalPoint, critical_end_point_along, critical_point, critical_point_along,
    gent_critical_point,
};
pub use cylinder::{Cone, CylinderConvention, cylinder_stretch};
pub use ellipsoid::{
    Ellipsoid, GentEllipsoid, LAMBDA0_RANGE, Landau, MooneyRivlinEllipsoid, ellipsoid_area,
    ellipsoid_bending,
};
pub use error::Error;
pub use material::{Gent, MooneyRivlin, NeoHookean, StrainEnergy, UniaxialStretch};
pub use minimize::{MinimaOptions, MinimaReport, Minimum, Shape};
pub use phase::{
    LineEnd, LineKind, LinePoint, NEAR_CRITICAL_GAP, Phase, PhaseGrid, TraceOptions,
    TransitionLine, Window, first_order_point, minima_along_gamma, phase_grid, transition_lines,
};
pub use spinodal::spinodal_point;
pub use tps::{Scalar, Tps};
