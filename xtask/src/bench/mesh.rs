//! Error-vs-runtime benchmarks of the mesh area.

use super::{BenchOpts, Row};

pub(super) fn run(_opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    Ok(vec![])
}
