//! Error-vs-runtime benchmarks of the dispersion area: the planar half-space
//! (`dispersion_planar.rs`) and the spherical droplet (`dispersion_sphere.rs`).

use super::{BenchOpts, Row};

#[path = "dispersion_planar.rs"]
mod planar;
#[path = "dispersion_sphere.rs"]
mod sphere;

pub(super) fn run(opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    let mut v = planar::run(opts)?;
    v.extend(sphere::run(opts)?);
    Ok(v)
}
