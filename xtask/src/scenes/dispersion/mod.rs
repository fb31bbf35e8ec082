//! Scenes of the dispersion area: the spherical droplet (Figs. 2b–2d, `sphere.rs`) and
//! the planar half-space (Figs. 2e–2f, `planar.rs`).

use super::Scene;

mod planar;
mod sphere;

pub(super) fn scenes() -> Vec<Scene> {
    let mut v = sphere::scenes();
    v.extend(planar::scenes());
    v
}
