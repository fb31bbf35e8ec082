//! Scenes of the special area.

use super::Scene;

pub(super) fn scenes() -> Vec<Scene> {
    vec![]
}
