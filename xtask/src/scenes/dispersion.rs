//! Scenes of the dispersion area.

use super::Scene;

pub(super) fn scenes() -> Vec<Scene> {
    vec![]
}
