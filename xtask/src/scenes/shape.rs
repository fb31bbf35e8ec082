//! Scenes of the shape area: ellipsoid phase diagrams (Fig. 3 and the Methods figures).

use super::Scene;

#[path = "shape_cylinder.rs"]
mod cylinder;

pub(super) fn scenes() -> Vec<Scene> {
    let v: Vec<Scene> = vec![];
    v.into_iter().chain(cylinder::scenes()).collect()
}
