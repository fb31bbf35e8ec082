//! Integration tests of elastocap-mesh (one binary; modules are added beside this file).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // a failed unwrap is a failed test

mod ball;
mod extreme;
mod files;
mod fuzz;
mod pinned;
mod solids;
