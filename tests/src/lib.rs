//! Cross-crate scenarios and the regression suite of elastocap.
//!
//! The regression values live in one committed file, `tests/data/regression.json`. Each entry
//! names a check by id; [`regression::checks`] maps every id to the code that computes it. The
//! same checker serves `cargo xtask regress` and the `#[test]` in `tests/tests/regression.rs`.
//! [`claims`] joins the paper's claims (`tests/data/claims.json`) with those values into
//! `docs/results.md`.
#![warn(missing_docs)]

pub mod claims;
pub mod regression;

/// The README's code blocks run as doctests here, so the README cannot drift from the API.
#[doc = include_str!("../../README.md")]
mod readme {}
