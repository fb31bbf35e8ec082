//! The regression checker: expected values from `tests/data/regression.json`, computed values from
//! the crates.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::PathBuf;

mod dispersion;
mod mesh;
mod shape;
mod special;
mod springs;

/// A function computing one regression quantity; `Err` carries why it could not.
pub type CheckFn = fn() -> Result<f64, String>;

/// Every check the code knows, by id. Each area owns one module. An id defined twice keeps its
/// first definition; [`duplicate_ids`] lists such ids (a test requires it to be empty).
pub fn checks() -> BTreeMap<&'static str, CheckFn> {
    let mut all = BTreeMap::new();
    for (id, f) in all_checks() {
        all.entry(id).or_insert(f);
    }
    all
}

/// The ids that more than one area's module defines (none, as a test checks).
pub fn duplicate_ids() -> Vec<&'static str> {
    let mut seen = std::collections::BTreeSet::new();
    all_checks()
        .into_iter()
        .filter_map(|(id, _)| (!seen.insert(id)).then_some(id))
        .collect()
}

fn all_checks() -> Vec<(&'static str, CheckFn)> {
    special::checks()
        .into_iter()
        .chain(dispersion::checks())
        .chain(shape::checks())
        .chain(mesh::checks())
        .chain(springs::checks())
        .collect()
}

/// One entry of `tests/data/regression.json`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Entry {
    /// Stable id, e.g. `planar.q_star`.
    pub id: String,
    /// What the number is, in words with the paper's notation.
    pub quantity: String,
    /// The parameters the check uses (documentation; the code is authoritative).
    #[serde(default)]
    pub params: serde_json::Value,
    /// The expected value.
    pub value: f64,
    /// Absolute tolerance.
    pub abs_tol: f64,
    /// Relative tolerance.
    pub rel_tol: f64,
    /// Where the expected value comes from (paper equation, closed form, reference script).
    pub source: String,
}

/// The outcome of one check.
#[derive(Clone, Debug, Serialize)]
pub struct Outcome {
    /// The check id.
    pub id: String,
    /// The computed value (NaN when it could not be computed).
    pub value: f64,
    /// The expected value.
    pub expected: f64,
    /// Absolute tolerance.
    pub abs_tol: f64,
    /// Relative tolerance.
    pub rel_tol: f64,
    /// Whether |value − expected| ≤ abs_tol + rel_tol·|expected|.
    pub pass: bool,
    /// Source of the expected value.
    pub source: String,
    /// Why the check failed to compute, if it did.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}

/// Path of the committed regression file.
pub fn data_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/regression.json")
}

/// Reads the committed regression entries.
pub fn load() -> Result<Vec<Entry>, String> {
    let path = data_path();
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// Whether `value` is within tolerance of `expected`.
pub fn within(value: f64, expected: f64, abs_tol: f64, rel_tol: f64) -> bool {
    value.is_finite() && (value - expected).abs() <= abs_tol + rel_tol * expected.abs()
}

/// Runs the checks whose id starts with one of `filters` (all when empty).
///
/// An entry with no code, and code with no entry, are both failures: the file and the code must
/// agree.
pub fn run(filters: &[String]) -> Result<Vec<Outcome>, String> {
    let entries = load()?;
    let code = checks();
    let selected =
        |id: &str| filters.is_empty() || filters.iter().any(|f| id.starts_with(f.as_str()));
    let mut out = Vec::new();
    for e in entries.iter().filter(|e| selected(&e.id)) {
        let (value, error) = match code.get(e.id.as_str()) {
            Some(f) => match f() {
                Ok(v) => (v, None),
                Err(msg) => (f64::NAN, Some(msg)),
            },
            None => (f64::NAN, Some("no code computes this id".to_string())),
        };
        out.push(Outcome {
            id: e.id.clone(),
            value,
            expected: e.value,
            abs_tol: e.abs_tol,
            rel_tol: e.rel_tol,
            pass: error.is_none() && within(value, e.value, e.abs_tol, e.rel_tol),
            source: e.source.clone(),
            error,
        });
    }
    for id in code.keys().filter(|id| selected(id)) {
        if !entries.iter().any(|e| e.id == *id) {
            out.push(Outcome {
                id: id.to_string(),
                value: f64::NAN,
                expected: f64::NAN,
                abs_tol: 0.0,
                rel_tol: 0.0,
                pass: false,
                source: String::new(),
                error: Some("computed by code but missing from regression.json".into()),
            });
        }
    }
    Ok(out)
}

/// Rewrites the expected values in `regression.json` with freshly computed ones (`--bless`).
/// Returns the ids whose value changed, with old and new values.
pub fn bless() -> Result<Vec<(String, f64, f64)>, String> {
    let mut entries = load()?;
    let code = checks();
    let mut changed = Vec::new();
    for e in entries.iter_mut() {
        if let Some(f) = code.get(e.id.as_str()) {
            let v = f()?;
            if v != e.value {
                changed.push((e.id.clone(), e.value, v));
                e.value = v;
            }
        }
    }
    let text = serde_json::to_string_pretty(&entries).map_err(|e| e.to_string())? + "\n";
    std::fs::write(data_path(), text).map_err(|e| e.to_string())?;
    Ok(changed)
}
