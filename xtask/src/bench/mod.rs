//! `cargo xtask bench`: error against run time for every method with an accuracy knob.
//!
//! Each area owns one module returning [`Row`]s; the driver tabulates them into
//! `docs/error-vs-runtime.md` and plots error against time per method.

use serde::Serialize;

mod dispersion;
mod mesh;
/// Markdown and plot output.
pub mod report;
mod shape;
mod shape_cylinder;
mod special;

/// One measurement: a method at one setting of its accuracy knob.
#[derive(Clone, Debug, Serialize)]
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
    pub error: f64,
    /// What `error` measures.
    pub error_kind: String,
    /// Wall time per call (or per run) in seconds.
    pub seconds: f64,
    /// Free-form note (inputs, regime, comparison partner).
    pub note: String,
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
