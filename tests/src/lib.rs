//! Cross-crate scenarios and the regression suite of elastocap.
//!
//! The regression values live in one committed file, `tests/data/regression.json`. Each entry
//! names a check by id; [`regression::checks`] maps every id to the code that computes it. The
//! same checker serves `cargo xtask regress` and the `#[test]` in `tests/tests/regression.rs`.
#![warn(missing_docs)]

pub mod regression;
