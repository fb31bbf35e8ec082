//! What running a scene gave: computed, reused from the cache, or failed (shared by
//! [`crate::reproduce`], which makes it, and [`crate::gallery`], which shows it).

use std::path::PathBuf;

/// How a scene's outputs came about.
#[derive(Debug, Clone)]
pub enum Outcome {
    /// Computed now.
    Computed {
        /// Run time, seconds.
        seconds: f64,
    },
    /// Reused from an earlier run.
    Reused {
        /// Run time of the run that made the outputs, seconds.
        seconds: f64,
        /// Commit of that run.
        commit: Option<String>,
    },
    /// Failed.
    Failed {
        /// Why.
        error: String,
    },
}

/// One scene's result.
#[derive(Debug, Clone)]
pub struct SceneRun {
    /// Scene name.
    pub name: &'static str,
    /// The paper figure.
    pub figure: &'static str,
    /// One line on what it shows.
    pub about: &'static str,
    /// Computed, reused or failed.
    pub outcome: Outcome,
    /// Files written (or reused), sidecar included.
    pub files: Vec<PathBuf>,
}
