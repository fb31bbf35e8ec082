//! Scenes of the spherical droplet: Figs. 2b, 2c, 2d.

use super::super::Scene;

pub(super) fn scenes() -> Vec<Scene> {
    vec![]
}
