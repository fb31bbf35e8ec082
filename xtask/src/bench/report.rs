//! The error-vs-runtime report: a markdown table per area and a log-log plot per area.

use super::Row;
use crate::plot::{self, Axis, Chart, Series};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

/// When and where the rows were measured (kept with them, so `--replot` does not lie).
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct Meta {
    /// Commit the measurement ran at.
    pub commit: Option<String>,
    /// Whether the tree had uncommitted changes.
    pub dirty: Option<bool>,
    /// `--quick` settings.
    pub quick: bool,
    /// Cores available.
    pub cores: usize,
    /// Per area, when its rows were measured (`cargo xtask bench <area>` re-measures only
    /// that area and keeps the others' rows and provenance). Empty: all rows share the fields
    /// above.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub areas: BTreeMap<String, AreaMeta>,
}

/// When and where one area's rows were measured.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct AreaMeta {
    /// Commit the measurement ran at.
    pub commit: Option<String>,
    /// Whether the tree had uncommitted changes.
    pub dirty: Option<bool>,
    /// `--quick` settings.
    pub quick: bool,
    /// `--python` comparisons included.
    #[serde(default)]
    pub python: bool,
}

impl Meta {
    /// The state of this checkout and machine now.
    pub fn now(quick: bool) -> Self {
        let (commit, dirty) = crate::ctx::git_state();
        let cores = std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1);
        Meta {
            commit,
            dirty,
            quick,
            cores,
            areas: BTreeMap::new(),
        }
    }

    /// This meta as one area's provenance.
    pub fn area(&self, python: bool) -> AreaMeta {
        AreaMeta {
            commit: self.commit.clone(),
            dirty: self.dirty,
            quick: self.quick,
            python,
        }
    }
}

/// Reads rows and their metadata saved by [`write()`].
pub fn read(report: &Path) -> anyhow::Result<(Vec<Row>, Meta)> {
    let json = report.with_extension("json");
    let text = std::fs::read_to_string(&json)
        .map_err(|e| anyhow::anyhow!("--replot reads {}: {e}", json.display()))?;
    let v: serde_json::Value = serde_json::from_str(&text)?;
    let rows: Vec<Row> = serde_json::from_value(v["rows"].clone())?;
    let meta: Meta = serde_json::from_value(v["meta"].clone())?;
    Ok((rows, meta))
}

/// Writes `report` (markdown), `<report stem>.json` (all rows) and one SVG/PNG plot per area
/// next to it.
pub fn write(rows: &[Row], report: &Path, meta: &Meta) -> anyhow::Result<()> {
    let dir = report.parent().unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir)?;
    let stem = report
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("error-vs-runtime");
    let mut md = String::new();
    writeln!(md, "# Error against run time\n")?;
    writeln!(
        md,
        "{} `cargo xtask bench{}` at commit {}{} on a machine with {} cores. Seconds \
         are wall time per call (or per run, where the method is a whole run); errors are measured \
         against the reference named in each row. `cargo xtask bench --replot` redraws this page \
         from `{stem}.json` without measuring.\n",
        if meta.areas.is_empty() {
            "Measured by"
        } else {
            "Latest measurement by"
        },
        if meta.quick { " --quick" } else { "" },
        meta.commit.as_deref().unwrap_or("unknown"),
        if meta.dirty == Some(true) {
            " (dirty)"
        } else {
            ""
        },
        meta.cores,
    )?;
    if !meta.areas.is_empty() {
        writeln!(
            md,
            "Areas were measured separately (`cargo xtask bench <area>` re-measures one area and \
             keeps the other areas' rows):\n"
        )?;
        for (a, m) in &meta.areas {
            writeln!(
                md,
                "- {a}: `cargo xtask bench{}{}` at commit {}{}",
                if m.quick { " --quick" } else { "" },
                if m.python { " --python" } else { "" },
                m.commit.as_deref().unwrap_or("unknown"),
                if m.dirty == Some(true) {
                    " (dirty)"
                } else {
                    ""
                },
            )?;
        }
        writeln!(md)?;
    }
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
        // Headroom above the data keeps the legend (upper right) off the points.
        let errs = methods.values().flatten().map(|p| p.1);
        let (lo, hi) = errs.fold((f64::INFINITY, 0.0f64), |(l, h), e| (l.min(e), h.max(e)));
        let mut chart = Chart::new(
            &format!("{area}: error against run time (error measures per method: see the table)"),
            Axis::log("seconds per call (or per run)"),
            Axis::log("error").range(
                lo / 3.0,
                hi * 10f64.powf(0.6 * methods.len() as f64).max(1e3),
            ),
        );
        for (i, (m, mut pts)) in methods.into_iter().enumerate() {
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut s = Series::line(m, pts, plot::color(i));
            // Past the ten palette colours, dashes tell methods apart.
            s.style = if i < plot::PALETTE.len() {
                plot::Style::LinePoints
            } else {
                plot::Style::Dashed
            };
            chart = chart.with(s);
        }
        plot_area(dir, &format!("{stem}-{area}"), &chart)?;
    }
    std::fs::write(report, md)?;
    let saved = serde_json::json!({ "meta": meta, "rows": rows });
    std::fs::write(
        dir.join(format!("{stem}.json")),
        serde_json::to_string_pretty(&saved)? + "\n",
    )?;
    Ok(())
}

fn plot_area(dir: &Path, stem: &str, chart: &Chart) -> anyhow::Result<()> {
    plot::save_custom_to(
        &dir.join(stem),
        (1000, 650),
        &plot::Grid {
            rows: 1,
            cols: 1,
            charts: std::slice::from_ref(chart),
        },
    )?;
    Ok(())
}
