//! Scenes of the shape area.

use super::Scene;

pub(super) fn scenes() -> Vec<Scene> {
    vec![]
}
