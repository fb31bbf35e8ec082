//! Scenes of the planar half-space: Fig. 2e (phase diagram) and Fig. 2f (dispersion curves).

use super::super::Scene;

pub(super) fn scenes() -> Vec<Scene> {
    vec![]
}
