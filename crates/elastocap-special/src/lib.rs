//! Special functions for active elastocapillarity.
//!
//! Contract (see `docs/ARCHITECTURE.md`): spherical Bessel functions of complex argument,
//! `₀F₁`, the removable-singularity-safe ellipsoid building blocks, Gauss–Legendre
//! quadrature and real spherical harmonics.
#![warn(missing_docs)]
