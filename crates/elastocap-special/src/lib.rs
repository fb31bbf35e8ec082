//! Special functions for active elastocapillarity.
//!
//! * [`spherical_jn`], [`spherical_jn_real`], [`spherical_jn_ratio`]: spherical Bessel functions
//!   of the first kind for complex argument (Eq. DispersionSphere), and [`spherical_in`],
//!   [`spherical_in_scaled`] for imaginary frequencies `ω = iσ` (unstable modes).
//! * [`batch`]: all orders `0..=l` at one argument ([`spherical_jn_orders`],
//!   [`spherical_jn_real_orders`]) and one order over a slice ([`spherical_jn_slice`],
//!   [`spherical_jn_real_slice`]).
//! * [`hyp0f1`]: `₀F₁(; b; x)`, the entire form `j_l(ω) = ω^l/(2l+1)!! ₀F₁(; l+3/2; −ω²/4)`
//!   used with the trivial `ω → 0` factor of Eq. DispersionSphere removed.
//! * [`asin_sqrt_ratio`], [`atanh_sqrt_ratio`] and their Taylor coefficients: the
//!   removable-singularity-safe pieces of Eq. AEllipsoid and Eq. Fbend.
//! * [`GaussLegendre`] quadrature and [`real_spherical_harmonic`].
//! * [`roots::brent`]: Brent's bracketing root finder with typed errors, used by the dispersion
//!   solvers.
//!
//! Re-exports: every function and type is at the crate root except the root finder, which is
//! its own namespace ([`roots`]); the modules stay public for their docs, which give the numerical regimes
//! ([`bessel`]: which method serves which `(l, z)`; [`hyp`]: `₀F₁` and its relation to `j_l`;
//! [`ellipsoid`]: the analytic continuation to `s < 0` and the Taylor recurrences).
//!
//! NaN in gives NaN out; no function panics on any argument. Cost: `O(1)` for `j_l` wherever
//! Debye's expansion holds, `O(l)` with `l ≤ 64` on the forward recurrences, `O(l + |z|)` only
//! for `|z| < 20` (the table in [`bessel`]); `O(n²)` for building a Gauss–Legendre rule.
#![warn(missing_docs)]

pub mod batch;
pub mod bessel;
mod debye;
#[allow(clippy::approx_constant, clippy::excessive_precision)]
mod debye_coeffs;
pub mod ellipsoid;
mod error;
pub mod harmonics;
pub mod hyp;
pub mod quadrature;
pub mod roots;
mod scale;
mod series;

pub use batch::{
    MAX_BATCH_ORDER, spherical_jn_orders, spherical_jn_orders_into, spherical_jn_real_orders,
    spherical_jn_real_orders_into, spherical_jn_real_slice, spherical_jn_slice,
};
pub use bessel::{
    spherical_in, spherical_in_scaled, spherical_jn, spherical_jn_ratio, spherical_jn_real,
};
pub use ellipsoid::{
    MAX_TAYLOR_ORDER, asin_sqrt_ratio, asin_sqrt_ratio_taylor, atanh_sqrt_ratio,
    atanh_sqrt_ratio_taylor, try_asin_sqrt_ratio_taylor, try_atanh_sqrt_ratio_taylor,
};
pub use error::Error;
pub use harmonics::real_spherical_harmonic;
pub use hyp::{hyp0f1, try_hyp0f1};
pub use num_complex::Complex64;
pub use quadrature::{GAUSS_LEGENDRE_MAX_N, GaussLegendre};
