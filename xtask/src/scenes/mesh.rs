//! Scenes of the mesh area.

use super::Scene;

pub(super) fn scenes() -> Vec<Scene> {
    vec![]
}
