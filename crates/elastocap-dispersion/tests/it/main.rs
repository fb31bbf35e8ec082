//! Integration tests of elastocap-dispersion (one binary; modules are added beside this file).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // a failed unwrap is a failed test
mod extreme;
mod planar;
mod planar_ext;
mod sphere;
