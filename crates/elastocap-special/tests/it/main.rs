//! Integration tests of elastocap-special (one binary; modules are added beside this file).
//!
//! Reference values: `data/reference.json`, written by the committed script
//! `data/gen-reference.py` (mpmath, 40 digits, exact binary64 inputs).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // a failed unwrap is a failed test

mod batch;
mod bessel;
mod ellipsoid;
mod extreme;
mod harmonics;
mod hyp;
mod identities;
mod quadrature;
mod reference;
