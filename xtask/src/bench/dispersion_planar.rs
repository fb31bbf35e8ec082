//! Error-vs-runtime benchmarks of the planar half-space root finders.

use super::super::{BenchOpts, Row};

pub(super) fn run(_opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    Ok(vec![])
}
