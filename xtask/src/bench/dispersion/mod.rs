//! Error-vs-runtime benchmarks of the dispersion area: the planar half-space
//! (`planar.rs`) and the spherical droplet (`sphere.rs`).

use super::{BenchOpts, Row};

mod planar;
mod sphere;

/// One row of the dispersion area.
fn row(method: &str, knob: &str, v: f64, error: f64, kind: &str, seconds: f64, note: &str) -> Row {
    Row::new("dispersion", method, knob, v, error, kind, seconds, note)
}

pub(super) fn run(opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    let mut v = planar::run(opts)?;
    v.extend(sphere::run(opts)?);
    Ok(v)
}
