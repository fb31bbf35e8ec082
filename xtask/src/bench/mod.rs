//! `cargo xtask bench`: error against run time for every method with an accuracy knob.
//!
//! Each area owns one module returning [`Row`]s; the driver tabulates them into
//! `docs/error-vs-runtime.md` and plots error against time per method.

use serde::{Deserialize, Serialize};

mod dispersion;
mod memory;
mod mesh;
/// Markdown and plot output.
pub mod report;
mod shape;
mod shape_cylinder;
mod special;
mod springs;
mod sweeps;

/// One measurement: a method at one setting of its accuracy knob.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Row {
    /// Area, e.g. `special`.
    pub area: String,
    /// Method, e.g. `spherical_jn (backward recurrence)`.
    pub method: String,
    /// The accuracy knob's name, e.g. `tolerance`, `order`, `edge`.
    pub knob: String,
    /// The knob's value.
    pub knob_value: f64,
    /// Error measure (say which in `error_kind`), e.g. max relative error against the reference.
    #[serde(deserialize_with = "null_as_nan")]
    pub error: f64,
    /// What `error` measures.
    pub error_kind: String,
    /// Wall time per call (or per run) in seconds; NaN (saved as `null`) where a row reports an
    /// accuracy only.
    #[serde(deserialize_with = "null_as_nan")]
    pub seconds: f64,
    /// Free-form note (inputs, regime, comparison partner).
    pub note: String,
}

impl Row {
    /// A row of `area`: `method` at `knob` = `knob_value`, its `error` (what it measures:
    /// `error_kind`), the wall time per call or run, and a note. The one constructor each area's
    /// own `row` helper fills in.
    #[allow(clippy::too_many_arguments)] // one per field of the row, named at every call
    pub fn new(
        area: &str,
        method: &str,
        knob: &str,
        knob_value: f64,
        error: f64,
        error_kind: &str,
        seconds: f64,
        note: impl Into<String>,
    ) -> Row {
        Row {
            area: area.into(),
            method: method.into(),
            knob: knob.into(),
            knob_value,
            error,
            error_kind: error_kind.into(),
            seconds,
            note: note.into(),
        }
    }
}

/// JSON has no NaN: serde_json writes it as `null`; read it back as NaN.
fn null_as_nan<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// Options passed to each area's benchmarks.
#[derive(Clone, Debug)]
pub struct BenchOpts {
    /// Fewer repetitions and smaller problems (used by CI smoke runs).
    pub quick: bool,
    /// Also run the Python comparisons (SciPy, gmsh) in a virtual environment under `target/`.
    pub python: bool,
}

/// One area's benchmark entry point.
pub type AreaFn = fn(&BenchOpts) -> anyhow::Result<Vec<Row>>;

/// Every area's benchmark entry points (an area may have several).
pub fn areas() -> Vec<(&'static str, AreaFn)> {
    vec![
        ("special", special::run),
        ("dispersion", dispersion::run),
        ("shape", shape::run),
        ("shape", shape_cylinder::run),
        ("mesh", mesh::run),
        ("springs", springs::run),
        ("sweeps", sweeps::run),
        ("memory", memory::run),
    ]
}

/// Median wall time of `f` in seconds over enough repetitions to last about `budget` seconds.
pub fn time_per_call<T>(budget: f64, mut f: impl FnMut() -> T) -> f64 {
    use std::hint::black_box;
    use std::time::Instant;
    let t0 = Instant::now();
    black_box(f());
    let once = t0.elapsed().as_secs_f64().max(1e-9);
    let reps = ((budget / 5.0 / once).ceil() as usize).clamp(1, 1_000_000);
    let mut samples = Vec::with_capacity(5);
    for _ in 0..5 {
        let t = Instant::now();
        for _ in 0..reps {
            black_box(f());
        }
        samples.push(t.elapsed().as_secs_f64() / reps as f64);
    }
    samples.sort_by(f64::total_cmp);
    samples[2]
}

/// The Python comparison runs (`--python`): one venv under `target/bench-venv`, created on demand.
pub mod python {
    use std::path::{Path, PathBuf};
    use std::process::Command;

    /// The workspace root (scripts are given relative to it).
    pub fn root() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
    }

    /// The venv's interpreter, after creating the venv (`python3 -m venv`) if missing and
    /// pip-installing every `(pip name, import name)` pair whose import fails.
    pub fn venv_python(packages: &[(&str, &str)]) -> anyhow::Result<PathBuf> {
        let venv = root().join("target/bench-venv");
        let py = venv.join("bin/python");
        if !py.exists() {
            let ok = Command::new("python3")
                .arg("-m")
                .arg("venv")
                .arg(&venv)
                .status()?
                .success();
            anyhow::ensure!(ok, "python3 -m venv failed");
        }
        let imports: Vec<&str> = packages.iter().map(|p| p.1).collect();
        let has = Command::new(&py)
            .args(["-c", &format!("import {}", imports.join(", "))])
            .stderr(std::process::Stdio::null())
            .status()?
            .success();
        if !has {
            let pips: Vec<&str> = packages.iter().map(|p| p.0).collect();
            let ok = Command::new(&py)
                .args(["-m", "pip", "install", "-q"])
                .args(&pips)
                .status()?
                .success();
            anyhow::ensure!(ok, "pip install {} failed", pips.join(" "));
        }
        Ok(py)
    }

    /// Runs `script` (relative to the workspace root) with `args` in the venv holding
    /// `packages` (see [`venv_python`]); its stdout, or an error carrying its stderr.
    pub fn run_script(
        packages: &[(&str, &str)],
        script: &str,
        args: &[String],
    ) -> anyhow::Result<String> {
        let py = venv_python(packages)?;
        let out = Command::new(&py)
            .arg(root().join(script))
            .args(args)
            .output()?;
        anyhow::ensure!(
            out.status.success(),
            "{script}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        Ok(String::from_utf8_lossy(&out.stdout).into_owned())
    }

    /// [`run_script`] for a script that prints one JSON document.
    pub fn run_json(
        packages: &[(&str, &str)],
        script: &str,
        args: &[String],
    ) -> anyhow::Result<serde_json::Value> {
        Ok(serde_json::from_str(&run_script(packages, script, args)?)?)
    }

    /// SciPy and NumPy, what most comparison scripts need.
    pub const SCIPY: &[(&str, &str)] = &[("scipy", "scipy"), ("numpy", "numpy")];
}
