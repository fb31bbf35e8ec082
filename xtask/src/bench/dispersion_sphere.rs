//! Error-vs-runtime benchmarks of the spherical droplet.

use super::super::{BenchOpts, Row};

pub(super) fn run(_opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    Ok(vec![])
}
