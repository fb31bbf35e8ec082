//! Integration tests of elastocap-shape (one binary; modules are added beside this file).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // a failed unwrap is a failed test

mod cylinder;
mod derivatives;
mod energy;
mod extreme;
mod minima;
mod phase;
mod plugin;
mod quadrature;
