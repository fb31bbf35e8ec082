//! The error-vs-runtime report: a markdown table per area and a log-log plot per area.

use super::Row;
use crate::plot::{self, Axis, Chart, Series};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

/// Writes `report` (markdown), `<report stem>.json` (all rows) and one SVG/PNG plot per area
/// next to it.
pub fn write(rows: &[Row], report: &Path, quick: bool) -> anyhow::Result<()> {
    let dir = report.parent().unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir)?;
    let stem = report
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("error-vs-runtime");
    let (commit, dirty) = crate::ctx::git_state();
    let mut md = String::new();
    writeln!(md, "# Error against run time\n")?;
    writeln!(
        md,
        "Written by `cargo xtask bench{}` at commit {}{} on a machine with {} cores. Seconds are wall \
         time per call (or per run, where the method is a whole run); errors are measured against \
         the reference named in each row.\n",
        if quick { " --quick" } else { "" },
        commit.as_deref().unwrap_or("unknown"),
        if dirty == Some(true) { " (dirty)" } else { "" },
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)
    )?;
    let mut by_area: BTreeMap<&str, Vec<&Row>> = BTreeMap::new();
    for r in rows {
        by_area.entry(r.area.as_str()).or_default().push(r);
    }
    for (area, rows) in &by_area {
        writeln!(md, "## {area}\n")?;
        writeln!(md, "![error vs time]({stem}-{area}.svg)\n")?;
        writeln!(
            md,
            "| method | knob | value | error | error measure | seconds | note |"
        )?;
        writeln!(md, "|---|---|---:|---:|---|---:|---|")?;
        for r in rows {
            writeln!(
                md,
                "| {} | {} | {:.3e} | {:.2e} | {} | {:.3e} | {} |",
                r.method, r.knob, r.knob_value, r.error, r.error_kind, r.seconds, r.note
            )?;
        }
        writeln!(md)?;
        // One series per method: error against seconds.
        let mut methods: BTreeMap<&str, Vec<(f64, f64)>> = BTreeMap::new();
        for r in rows {
            methods
                .entry(r.method.as_str())
                .or_default()
                .push((r.seconds, r.error.max(1e-17)));
        }
        let mut chart = Chart::new(
            &format!("{area}: error against run time"),
            Axis::log("seconds per call"),
            Axis::log("error"),
        );
        for (i, (m, mut pts)) in methods.into_iter().enumerate() {
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut s = Series::line(m, pts, plot::color(i));
            s.style = plot::Style::LinePoints;
            chart = chart.with(s);
        }
        plot_area(dir, &format!("{stem}-{area}"), &chart)?;
    }
    std::fs::write(report, md)?;
    std::fs::write(
        dir.join(format!("{stem}.json")),
        serde_json::to_string_pretty(rows)? + "\n",
    )?;
    Ok(())
}

fn plot_area(dir: &Path, stem: &str, chart: &Chart) -> anyhow::Result<()> {
    // Reuse the scene writer: a context named after the file stem writes <stem>.svg and .png.
    let name: &'static str = Box::leak(stem.to_string().into_boxed_str());
    let mut ctx = crate::ctx::Ctx::new(name, "", false, dir, false);
    plot::save(&mut ctx, "", 1, 1, std::slice::from_ref(chart))
}
