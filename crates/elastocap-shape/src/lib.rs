//! Nonlinear shape energies of active elastocapillary ellipsoids.
#![warn(missing_docs)]
