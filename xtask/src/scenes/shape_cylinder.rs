//! Scenes of the shape area: feature sharpening (Fig. 1f).

use super::Scene;

pub(super) fn scenes() -> Vec<Scene> {
    vec![]
}
