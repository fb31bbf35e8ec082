//! Scenes of the dispersion area: the spherical droplet (Figs. 2b–2d, `dispersion_sphere.rs`) and
//! the planar half-space (Figs. 2e–2f, `dispersion_planar.rs`).

use super::Scene;

#[path = "dispersion_planar.rs"]
mod planar;
#[path = "dispersion_sphere.rs"]
mod sphere;

pub(super) fn scenes() -> Vec<Scene> {
    let mut v = sphere::scenes();
    v.extend(planar::scenes());
    v
}
