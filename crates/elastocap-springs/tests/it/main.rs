//! Integration tests of elastocap-springs: the model's derivatives and symmetries, the solver on
//! the real model, the continuation and the stiff and extreme cases.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // a failed unwrap is a failed test

mod determinism;
mod hostile;
mod model;
mod stiff;
mod sweep;

use elastocap_mesh::TetMesh;
use rand::{Rng, SeedableRng};

/// A small ball (R = 1, edge 0.45: about a hundred vertices), built once per test.
pub fn small_ball(seed: u64) -> TetMesh {
    elastocap_mesh::ball(1.0, 0.45, seed).expect("mesh")
}

/// The rest positions perturbed by uniform noise of amplitude `amp`.
pub fn perturbed(rest: &[f64], amp: f64, seed: u64) -> Vec<f64> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    rest.iter()
        .map(|v| v + amp * (2.0 * rng.random::<f64>() - 1.0))
        .collect()
}
