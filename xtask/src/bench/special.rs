//! Error-vs-runtime benchmarks of the special area.

use super::{BenchOpts, Row};

pub(super) fn run(_opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    Ok(vec![])
}
