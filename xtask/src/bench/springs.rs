//! Error-vs-runtime benchmarks of the spring-mesh model (`elastocap-springs`): the paper's
//! material (α_m = 0.4, k_m = 0.013, κ_m = 2.5, B_m = 5·10⁴) under k ∝ r₀² on balls of radius 1
//! (mesh seed 1), relaxed by the continuation in λ_m.
//!
//! Size: the springs bench areas (per-step times, scaling, tolerances, SciPy baseline) share their
//! mesh and sweep set-up in one file.
//!
//! * Time per λ_m step against degrees of freedom: the ten-step segment λ_m = 1.0 → 0.55
//!   (0.05 apart), every step to ‖g‖∞ ≤ 1e-8 by Newton (`sweep`, its default lowest-eigenvalue
//!   estimate on), on balls of edge 0.3, 0.2 (the paper's mesh: the 661-vertex target of
//!   `edge_for_vertices`), 0.15, 0.1 (--quick: 0.3, 0.2), and a fitted exponent p of time per
//!   step ∝ dofs^p. Without --quick the a = 0.05 ball (≈ 170k dofs) is meshed and its
//!   Cholesky factor sized (only when the size predicted from the smaller meshes fits in a
//!   quarter of the available memory), then the segment is run in full, cut to two steps, or
//!   skipped by the time the fit predicts (≤ 120 s); peak resident memory is VmHWM, reset
//!   before each mesh (`/proc/self/clear_refs`).
//! * The whole sweep 1.0 → 0.3 in 0.025 steps on the paper's mesh (target: < 3 s
//!   on 2 cores; --quick stops at 0.45, before the snap-through).
//! * The accuracy knob `gradient_tol` ∈ {1e-2 (the paper's), 1e-4, 1e-6, 1e-8, 1e-10} of the
//!   continuation to λ_m = 0.5 (before the snap-through) and 0.4 (after it; not with --quick),
//!   Newton (by `sweep`) and L-BFGS (its own loop on the same grid), against a Newton run at
//!   1e-12. L-BFGS converges linearly: below 1e-6 it stops at λ_m = 0.5, and a tolerance is
//!   skipped (and the row says so) when its predicted time would take the L-BFGS runs past
//!   their budget.
//! * λ at λ_m = 0.55 against the mesh edge a, the finest mesh as reference.
//! * The factorisation's fill-reducing ordering (`NewtonOptions::ordering`): one relaxation
//!   of the ball from rest (λ_m = 1, ‖g‖∞ ≤ 1e-8) with AMD and with nested dissection, on the
//!   paper's mesh, a = 0.15 and a = 0.1 (--quick: the paper's mesh), side by side: time, factor
//!   entries, and which one `FactorOrdering::Auto` picks.
//! * With `--python`, scripts/springs_scipy_newton.py (the same energy written in NumPy/SciPy:
//!   analytic sparse Hessian, `splu` on H + τI, Armijo) on the same mesh and segment at
//!   ‖g‖∞ ≤ 1e-6, side by side with ours in one run; both final states fitted by the same
//!   `fit_ellipsoid`, and our energy evaluated at the SciPy state.
//!
//! Besides the report's error-against-time plot, time per step against dofs (log-log, with the
//! fit) goes beside the report as `<report stem>-springs-scaling.svg` and `.png`. Scratch files
//! (the mesh handed to Python, its final positions) go to target/bench-springs.

use super::{BenchOpts, Row};
use crate::plot::{self, Axis, Chart, Series};
use elastocap_mesh::{Solid, TetMesh, ball, edge_for_vertices};
use elastocap_springs::fit::{EllipsoidFit, ShapeClass, fit_ellipsoid};
use elastocap_springs::solve::{FactorOrdering, LbfgsOptions, NewtonOptions, lbfgs};
use elastocap_springs::sweep::{StepRecord, SweepOptions, boundary_points, sweep};
use elastocap_springs::{Conventions, Material, Model, Objective, SpringConstant};
use std::path::PathBuf;
use std::time::Instant;

const SEED: u64 = 1;
/// The paper's mesh: gmsh at size 0.2 gave ≈ 660 vertices; ours is matched by vertex count.
const PAPER_VERTICES: usize = 661;
/// The segment of the scaling rows and the SciPy comparison: 1.0 → 0.55, 0.05 apart.
const SEGMENT: (f64, f64, f64) = (1.0, 0.55, 0.05);
/// Steps of the segment.
const SEGMENT_STEPS: usize = 10;
/// Largest run (seconds) the a = 0.05 ball may take in full.
const LARGE_BUDGET: f64 = 120.0;
/// The tolerances of the accuracy knob, loosest (the paper's) first, and the reference.
const TOLS: [f64; 5] = [1e-2, 1e-4, 1e-6, 1e-8, 1e-10];
const TOL_REF: f64 = 1e-12;
/// λ_m before and after the snap-through of the α_m = 0.4 sweep (fold near 0.43).
const LM_BEFORE: f64 = 0.5;
const LM_AFTER: f64 = 0.4;
/// Wall-time budget (s) of the L-BFGS accuracy runs (full, --quick): L-BFGS converges linearly,
/// and on the paper's mesh 1e-10 takes ~10⁵ iterations.
const LBFGS_BUDGET: f64 = 360.0;
const LBFGS_BUDGET_QUICK: f64 = 45.0;
/// L-BFGS runs at tolerances below this stop at λ_m = 0.5 (before the snap-through).
const LBFGS_THROUGH_SNAP: f64 = 1e-6;

fn row(
    method: &str,
    knob: &str,
    value: f64,
    error: f64,
    kind: &str,
    seconds: f64,
    note: String,
) -> Row {
    Row::new("springs", method, knob, value, error, kind, seconds, note)
}

fn material() -> Material {
    Material::paper(0.4)
}

fn conventions() -> Conventions {
    Conventions {
        spring_constant: SpringConstant::RestLengthSquared,
        ..Default::default()
    }
}

/// The mesh at nominal edge `a`; 0.2 stands for the paper's mesh (661-vertex target). Returns
/// the edge actually used.
pub(super) fn mesh_at(a: f64) -> anyhow::Result<(f64, TetMesh)> {
    let edge = if a == 0.2 {
        edge_for_vertices(&Solid::Ball { radius: 1.0 }, PAPER_VERTICES)?
    } else {
        a
    };
    Ok((edge, ball(1.0, edge, SEED)?))
}

pub(super) fn model(mesh: &TetMesh) -> anyhow::Result<Model> {
    Ok(Model::new(mesh, material(), conventions(), 1.0)?)
}

fn segment(tol: f64, eig: bool) -> SweepOptions {
    SweepOptions {
        from: SEGMENT.0,
        to: SEGMENT.1,
        step: SEGMENT.2,
        newton: NewtonOptions {
            gradient_tol: tol,
            lowest_eigenvalue: eig,
            ..Default::default()
        },
        ..Default::default()
    }
}

/// One sweep from the rest state: records, final positions, wall time (Newton's symbolic
/// analysis included, model construction not).
fn run_sweep(
    mesh: &TetMesh,
    opts: &SweepOptions,
) -> anyhow::Result<(Vec<StepRecord>, Vec<f64>, f64)> {
    let mut m = model(mesh)?;
    let mut x = m.rest_positions().to_vec();
    let t = Instant::now();
    let recs = sweep(&mut m, &mut x, opts, |_, _| Ok(()))?;
    Ok((recs, x, t.elapsed().as_secs_f64()))
}

/// Index of the semi-axis that carries the stretch: the short one of an oblate shape, else the
/// long one (the odd axis of a near-sphere).
fn odd_axis(f: &EllipsoidFit) -> usize {
    let s = f.semi_axes;
    match f.shape {
        ShapeClass::Oblate => 0,
        ShapeClass::Sphere if s[2] - s[1] <= s[1] - s[0] => 0,
        _ => 2,
    }
}

/// Semi-axis `idx` over the mean radius (abc)^(1/3): the fitted λ of a uniaxial shape, the
/// largest semi-axis ratio of a triaxial one (idx = 2).
fn axis_ratio(f: &EllipsoidFit, idx: usize) -> f64 {
    let s = f.semi_axes;
    s[idx] / (s[0] * s[1] * s[2]).cbrt()
}

fn fit_of(rec: &StepRecord) -> Option<&EllipsoidFit> {
    rec.fit.as_ref().ok()
}

fn fmt_axes(f: &EllipsoidFit) -> String {
    format!(
        "{} ({:.4}, {:.4}, {:.4})",
        f.shape.as_str(),
        f.semi_axes[0],
        f.semi_axes[1],
        f.semi_axes[2]
    )
}

/// `/proc/self/status` entry in kB (VmHWM, VmRSS).
pub(super) fn vm_kib(key: &str) -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    s.lines()
        .find(|l| l.starts_with(key))?
        .split_whitespace()
        .nth(1)?
        .parse()
        .ok()
}

/// `/proc/meminfo` entry in kB (MemAvailable).
fn meminfo_kib(key: &str) -> Option<u64> {
    let s = std::fs::read_to_string("/proc/meminfo").ok()?;
    s.lines()
        .find(|l| l.starts_with(key))?
        .split_whitespace()
        .nth(1)?
        .parse()
        .ok()
}

/// Resets VmHWM to the current RSS (`echo 5 > /proc/self/clear_refs`, Linux ≥ 4.0).
pub(super) fn reset_peak() -> bool {
    std::fs::write("/proc/self/clear_refs", "5").is_ok()
}

/// The 1-minute load average (the machine is shared: timings inflate with it).
pub(super) fn load() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|s| s.split_whitespace().next().map(str::to_string))
        .unwrap_or_else(|| "?".into())
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        f64::NAN
    } else {
        v[v.len() / 2]
    }
}

fn out_dir() -> anyhow::Result<PathBuf> {
    let d = super::python::root().join("target/bench-springs");
    std::fs::create_dir_all(&d)?;
    Ok(d)
}

pub(super) fn run(opts: &BenchOpts) -> anyhow::Result<Vec<Row>> {
    let mut rows = Vec::new();
    let scaling = scaling(opts, &mut rows)?;
    plot_scaling(&scaling)?;
    orderings(opts, &mut rows)?;
    full_sweep(opts, &mut rows)?;
    tolerance(opts, &mut rows)?;
    if opts.python {
        if let Err(e) = scipy(&mut rows) {
            rows.push(row(
                "SciPy Newton (scripts/springs_scipy_newton.py)",
                "gradient_tol",
                1e-6,
                f64::NAN,
                "not run",
                f64::NAN,
                format!("SciPy comparison failed: {e}"),
            ));
        }
    }
    Ok(rows)
}

/// One mesh of the scaling rows.
struct Scale {
    a: f64,
    dofs: usize,
    per_step: f64,
    /// Stored entries of the Cholesky factor of the reduced Hessian (the default ordering).
    factor_nnz: usize,
    measured: bool,
}

/// One relaxation from rest under each fill-reducing ordering, side by side.
fn orderings(opts: &BenchOpts, rows: &mut Vec<Row>) -> anyhow::Result<()> {
    let sizes: &[f64] = if opts.quick {
        &[0.2]
    } else {
        &[0.2, 0.15, 0.1]
    };
    for &a_nom in sizes {
        eprintln!("  springs: orderings at a = {a_nom}");
        let (a, mesh) = mesh_at(a_nom)?;
        let m = model(&mesh)?;
        let fixed = m.gauge_dofs(m.rest_positions())?;
        let free = 3 * mesh.vertices.len() - fixed.len();
        let mut energies = Vec::new();
        let mut results = Vec::new();
        for (name, ordering) in [
            ("AMD", FactorOrdering::MinimumDegree),
            ("nested dissection", FactorOrdering::NestedDissection),
        ] {
            let t = Instant::now();
            let mut newton = elastocap_springs::solve::Newton::new(
                &m,
                NewtonOptions {
                    fixed: fixed.clone(),
                    lowest_eigenvalue: false,
                    ordering,
                    ..Default::default()
                },
            )?;
            let symbolic = t.elapsed().as_secs_f64();
            let mut x = m.rest_positions().to_vec();
            let rep = newton.minimize(&m, &mut x)?;
            let seconds = t.elapsed().as_secs_f64();
            energies.push(rep.energy);
            results.push((name, ordering, newton.factor_nnz(), symbolic, seconds, rep));
        }
        let de = (energies[0] - energies[1]).abs() / energies[0].abs().max(f64::MIN_POSITIVE);
        let auto_nested = free >= elastocap_springs::solve::NESTED_DISSECTION_MIN_DOFS;
        for (name, ordering, nnz, symbolic, seconds, rep) in results {
            let picked = (ordering == FactorOrdering::NestedDissection) == auto_nested;
            rows.push(row(
                &format!("Newton relaxation from rest, ordering {name}"),
                "dofs",
                free as f64,
                de,
                "relative energy difference between the two orderings' minima",
                seconds,
                format!(
                    "edge a = {a:.4}; {} vertices, {free} free unknowns; factor {nnz} entries; \
                     symbolic analysis {symbolic:.3} s (in the time); {} iterations, {} \
                     factorisations, final ‖g‖∞ {:.1e}, {}; {}; load average {}",
                    mesh.vertices.len(),
                    rep.iterations,
                    rep.factorizations,
                    rep.gradient_inf,
                    if rep.converged {
                        "converged"
                    } else {
                        "NOT converged"
                    },
                    if picked {
                        "the default (FactorOrdering::Auto) picks this one"
                    } else {
                        "not the default here"
                    },
                    load(),
                ),
            ));
        }
    }
    Ok(())
}

/// The symbolic Cholesky factor's size for the model on `mesh` (gauge dofs fixed).
fn factor_size(mesh: &TetMesh) -> anyhow::Result<usize> {
    let m = model(mesh)?;
    let opts = NewtonOptions {
        fixed: m.gauge_dofs(m.rest_positions())?,
        ..Default::default()
    };
    Ok(elastocap_springs::solve::Newton::new(&m, opts)?.factor_nnz())
}

/// Rows 1 (time per step against dofs, the exponent, the large ball) and the discretisation
/// rows (λ at λ_m = 0.55 against a).
fn scaling(opts: &BenchOpts, rows: &mut Vec<Row>) -> anyhow::Result<Vec<Scale>> {
    let sizes: &[f64] = if opts.quick {
        &[0.3, 0.2]
    } else {
        &[0.3, 0.2, 0.15, 0.1]
    };
    let mut out = Vec::new();
    // (a, fit at λ_m = 0.55, segment seconds, vertices)
    let mut lam = Vec::new();
    for &a_nom in sizes {
        eprintln!("  springs: segment at a = {a_nom}");
        let (a, mesh) = mesh_at(a_nom)?;
        let nv = mesh.vertices.len();
        let dofs = 3 * nv;
        let reset = reset_peak();
        let rss0 = vm_kib("VmRSS:").unwrap_or(0);
        // Small meshes run in well under a second: the median of three runs.
        let mut times = Vec::new();
        let mut last = None;
        for _ in 0..3 {
            let (recs, _, t) = run_sweep(&mesh, &segment(1e-8, true))?;
            times.push(t);
            last = Some(recs);
            if t > 1.0 {
                break;
            }
        }
        let hwm = vm_kib("VmHWM:").unwrap_or(0);
        let factor_nnz = factor_size(&mesh)?;
        let recs = last.unwrap_or_default();
        let runs = times.len();
        let total = median(&mut times);
        let per_step = total / recs.len().max(1) as f64;
        let converged = recs.iter().filter(|r| r.ok()).count();
        let iterations: usize = recs.iter().map(|r| r.iterations).sum();
        let substeps: usize = recs.iter().map(|r| r.substeps).sum();
        let gmax = recs
            .iter()
            .map(|r| r.report.gradient_inf)
            .fold(0.0, f64::max);
        let end = recs.last().and_then(fit_of).cloned();
        let lam_note = end
            .as_ref()
            .map(|f| format!("λ = {:.6}, {}", axis_ratio(f, odd_axis(f)), fmt_axes(f)))
            .unwrap_or_else(|| "no fit".into());
        rows.push(row(
            "elastocap Newton (sweep), λ_m 1.0→0.55 in 10 steps, ‖g‖∞ ≤ 1e-8: time per step",
            "dofs",
            dofs as f64,
            gmax,
            "max final ‖g‖∞ over the steps",
            per_step,
            format!(
                "edge a = {a:.4}{}; {nv} vertices, {} tets; total {total:.3} s (median of {runs}), \
                 {iterations} Newton iterations, {substeps} relaxations, {converged}/{} steps \
                 converged; lowest-eigenvalue estimate on (sweep default); Cholesky factor \
                 {factor_nnz} entries; peak RSS {} MiB (VmHWM{}, {} MiB before); at λ_m = 0.55 \
                 {lam_note}; load average {}{}",
                if a_nom == 0.2 {
                    " (the paper's mesh: 661-vertex target)"
                } else {
                    ""
                },
                mesh.tets.len(),
                recs.len(),
                hwm / 1024,
                if reset {
                    " reset before the run"
                } else {
                    " since start"
                },
                rss0 / 1024,
                load(),
                if a_nom == 0.1 {
                    // The target's "≈ 12k dof" undercounts this mesh (22.6k dofs); the whole
                    // sweep at this spacing, through the snap, is another matter (docs/springs.md).
                    format!(
                        "; target: the segment at a = 0.1 under 60 s on 2 cores: {}",
                        if total < 60.0 { "met" } else { "not met" }
                    )
                } else {
                    String::new()
                },
            ),
        ));
        if let Some(f) = end {
            lam.push((a, f, total, nv));
        }
        out.push(Scale {
            a,
            dofs,
            per_step,
            factor_nnz,
            measured: true,
        });
    }
    // Time per step ∝ dofs^p and factor size ∝ dofs^q: least squares in log-log.
    let (p, c, resid) = power_fit(&out, |s| s.per_step);
    let (q, cq, _) = power_fit(&out, |s| s.factor_nnz as f64);
    rows.push(row(
        "elastocap Newton time per step ∝ dofs^p (least-squares fit of the rows above)",
        "exponent p",
        p,
        resid,
        "rms residual of log10(time per step)",
        f64::NAN,
        format!(
            "p = {p:.3} over {} meshes ({}–{} dofs); time per step ≈ {:.3e} s · dofs^p; the \
             Cholesky factor grows as dofs^{q:.2} (the factorisation dominates a Newton \
             iteration); plot of time per step against dofs: {}",
            out.len(),
            out.first().map_or(0, |s| s.dofs),
            out.last().map_or(0, |s| s.dofs),
            10f64.powf(c),
            scaling_plot_base()
                .file_name()
                .map(|f| format!("{}.svg", f.to_string_lossy()))
                .unwrap_or_default(),
        ),
    ));
    if !opts.quick {
        large((p, c), (q, cq), rows, &mut out)?;
    }
    // λ at λ_m = 0.55 against a, the finest mesh as reference.
    if let Some((a_ref, f_ref, _, _)) = lam
        .iter()
        .min_by(|x, y| x.0.total_cmp(&y.0))
        .map(|v| (v.0, v.1.clone(), v.2, v.3))
    {
        let idx = odd_axis(&f_ref);
        let l_ref = axis_ratio(&f_ref, idx);
        for (a, f, total, nv) in lam.iter().filter(|v| v.0 != a_ref) {
            let l = axis_ratio(f, idx);
            rows.push(row(
                "fitted λ at λ_m = 0.55 against mesh edge a (Newton, ‖g‖∞ ≤ 1e-8)",
                "edge a",
                *a,
                (l - l_ref).abs(),
                "|λ(a) − λ(a_min)| at λ_m = 0.55; the finest mesh as reference",
                *total,
                format!(
                    "{nv} vertices; λ = {l:.6}, {}; reference a = {a_ref:.4}, λ = {l_ref:.6}; \
                     seconds = the 10-step segment. Not a convergence study: at fixed k_m, κ_m \
                     the continuum moduli move with a (μ ~ k_m/a³), and each a is another \
                     disordered mesh (its anisotropy sets the oblate λ < 1 before the snap)",
                    fmt_axes(f)
                ),
            ));
        }
    }
    Ok(out)
}

/// log10 y = c + p log10(dofs) over the measured meshes: (p, c, rms residual).
fn power_fit(s: &[Scale], y: impl Fn(&Scale) -> f64) -> (f64, f64, f64) {
    let pts: Vec<(f64, f64)> = s
        .iter()
        .filter(|v| v.measured)
        .map(|v| ((v.dofs as f64).log10(), y(v).log10()))
        .collect();
    let n = pts.len() as f64;
    let (mx, my) = (
        pts.iter().map(|p| p.0).sum::<f64>() / n,
        pts.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let p = sxy / sxx;
    let c = my - p * mx;
    let rss: f64 = pts.iter().map(|q| (q.1 - c - p * q.0).powi(2)).sum();
    (p, c, (rss / n).sqrt())
}

/// The a = 0.05 ball: meshed and its model built; Newton's symbolic analysis (which allocates
/// the factor) only when the factor size predicted by the fit fits in a quarter of the
/// available memory; then the segment run in full, truncated to two steps, or skipped, by the
/// time per step predicted by the fit.
fn large(
    (p, c): (f64, f64),
    (q, cq): (f64, f64),
    rows: &mut Vec<Row>,
    out: &mut Vec<Scale>,
) -> anyhow::Result<()> {
    let a = 0.05;
    eprintln!("  springs: a = 0.05");
    let reset = reset_peak();
    let t = Instant::now();
    let (_, mesh) = mesh_at(a)?;
    let t_mesh = t.elapsed().as_secs_f64();
    let nv = mesh.vertices.len();
    let dofs = 3 * nv;
    let mut m = model(&mesh)?;
    let mut x = m.rest_positions().to_vec();
    let gauge = m.gauge_dofs(&x)?;
    let predicted = 10f64.powf(c + p * (dofs as f64).log10());
    let nnz_predicted = 10f64.powf(cq + q * (dofs as f64).log10());
    let available = meminfo_kib("MemAvailable:").unwrap_or(0) as f64 * 1024.0;
    let mib = |bytes: f64| bytes / 1048576.0;
    let (factor_note, factor_nnz) = if 8.0 * nnz_predicted <= available / 4.0 {
        let t = Instant::now();
        let newton = elastocap_springs::solve::Newton::new(
            &m,
            NewtonOptions {
                fixed: gauge.clone(),
                ..Default::default()
            },
        )?;
        let nnz = newton.factor_nnz();
        (
            format!(
                "symbolic Cholesky (ordering Auto: nested dissection at this size) {:.2} s, factor {nnz} entries ({:.0} MiB of values; \
                 the fit predicted {nnz_predicted:.3e})",
                t.elapsed().as_secs_f64(),
                mib(8.0 * nnz as f64),
            ),
            Some(nnz),
        )
    } else {
        (
            format!(
                "factor not built: the fit predicts {nnz_predicted:.3e} entries ({:.0} MiB), more \
                 than a quarter of the {:.0} MiB available",
                mib(8.0 * nnz_predicted),
                mib(available),
            ),
            None,
        )
    };
    let hwm_setup = vm_kib("VmHWM:").unwrap_or(0);
    let setup_note = format!(
        "{nv} vertices, {} tets, {dofs} dofs; meshing {t_mesh:.1} s; {factor_note}; peak RSS \
         after setup {} MiB (VmHWM{}); the fit predicts {predicted:.1} s per step, {:.0} s for \
         the segment",
        mesh.tets.len(),
        hwm_setup / 1024,
        if reset {
            " reset before meshing"
        } else {
            " since start"
        },
        predicted * SEGMENT_STEPS as f64,
    );
    let steps = if factor_nnz.is_none() {
        0
    } else if predicted * SEGMENT_STEPS as f64 <= LARGE_BUDGET {
        SEGMENT_STEPS
    } else if predicted * 2.0 <= LARGE_BUDGET {
        2
    } else {
        0
    };
    if steps == 0 {
        rows.push(row(
            "elastocap Newton (sweep), λ_m 1.0→0.55 in 10 steps, ‖g‖∞ ≤ 1e-8: time per step",
            "dofs",
            dofs as f64,
            f64::NAN,
            "skipped",
            f64::NAN,
            format!(
                "edge a = 0.05 skipped: {}; {setup_note}",
                if factor_nnz.is_none() {
                    "the Cholesky factor would not fit in memory".to_string()
                } else {
                    format!("the fit predicts more than {LARGE_BUDGET} s even for two steps")
                }
            ),
        ));
        return Ok(());
    }
    let mut opts = segment(1e-8, true);
    opts.to = SEGMENT.0 - SEGMENT.2 * (steps - 1) as f64;
    opts.newton.fixed = gauge;
    let t = Instant::now();
    let recs = sweep(&mut m, &mut x, &opts, |_, _| Ok(()))?;
    let total = t.elapsed().as_secs_f64();
    let hwm = vm_kib("VmHWM:").unwrap_or(0);
    let per_step = total / recs.len().max(1) as f64;
    let converged = recs.iter().filter(|r| r.ok()).count();
    let iterations: usize = recs.iter().map(|r| r.iterations).sum();
    let gmax = recs
        .iter()
        .map(|r| r.report.gradient_inf)
        .fold(0.0, f64::max);
    rows.push(row(
        "elastocap Newton (sweep), λ_m 1.0→0.55 in 10 steps, ‖g‖∞ ≤ 1e-8: time per step",
        "dofs",
        dofs as f64,
        gmax,
        "max final ‖g‖∞ over the steps",
        per_step,
        format!(
            "edge a = 0.05; {} of the 10 steps (λ_m 1.0→{:.2}){}; total {total:.1} s, \
             {iterations} Newton iterations, {converged}/{} converged; peak RSS {} MiB; \
             {setup_note}; not in the fit",
            recs.len(),
            opts.to,
            if steps < SEGMENT_STEPS {
                format!(
                    ", truncated: the fit predicts {:.0} s for all ten",
                    predicted * 10.0
                )
            } else {
                String::new()
            },
            recs.len(),
            hwm / 1024,
        ),
    ));
    out.push(Scale {
        a,
        dofs,
        per_step,
        factor_nnz: factor_nnz.unwrap_or(0),
        measured: false,
    });
    Ok(())
}

/// Time per step against dofs, log-log, with the fitted power law.
fn plot_scaling(s: &[Scale]) -> anyhow::Result<()> {
    let (p, c, _) = power_fit(s, |v| v.per_step);
    let fit: Vec<(f64, f64)> = s
        .iter()
        .map(|v| (v.dofs as f64, 10f64.powf(c + p * (v.dofs as f64).log10())))
        .collect();
    let meas: Vec<(f64, f64)> = s.iter().map(|v| (v.dofs as f64, v.per_step)).collect();
    let mut measured = Series::line(
        "elastocap Newton (sweep), λ_m 1.0→0.55",
        meas,
        plot::color(0),
    );
    measured.style = plot::Style::LinePoints;
    let span = |f: &dyn Fn(&Scale) -> f64| {
        s.iter()
            .map(f)
            .filter(|v| v.is_finite() && *v > 0.0)
            .fold((f64::INFINITY, 0.0f64), |(l, h), v| (l.min(v), h.max(v)))
    };
    let (x0, x1) = span(&|v| v.dofs as f64);
    let (y0, y1) = span(&|v| v.per_step);
    let mut chart = Chart::new(
        "springs: time per λ_m step against dofs (Newton, ‖g‖∞ ≤ 1e-8)",
        Axis::log("degrees of freedom (3 × vertices)").range(x0 / 1.5, x1 * 2.5),
        Axis::log("seconds per step").range(y0 / 2.0, y1 * 10.0),
    )
    .with(measured)
    .with(Series::dashed(
        &format!("least-squares fit ∝ dofs^{p:.2}"),
        fit,
        plot::color(1),
    ));
    for v in s {
        chart = chart.label(
            (v.dofs as f64, v.per_step),
            &format!("  a = {:.3}", v.a),
            plot::color(0),
        );
    }
    let base = scaling_plot_base();
    if let Some(d) = base.parent() {
        std::fs::create_dir_all(d)?;
    }
    plot::save_custom_to(
        &base,
        (1000, 650),
        &plot::Grid {
            rows: 1,
            cols: 1,
            charts: std::slice::from_ref(&chart),
        },
    )?;
    Ok(())
}

/// Where the time-per-step plot goes: beside the report, as `<report stem>-springs-scaling`
/// (.svg, .png), like the area plots `report::write` draws. The report path is not passed to
/// the areas, so it is read from the driver's `--report` argument (default
/// docs/error-vs-runtime.md, relative to the workspace root, the driver's working directory).
fn scaling_plot_base() -> PathBuf {
    let args: Vec<String> = std::env::args().collect();
    let report = args
        .iter()
        .enumerate()
        .find_map(|(i, a)| match a.strip_prefix("--report=") {
            Some(v) => Some(v.to_string()),
            None if a == "--report" => args.get(i + 1).cloned(),
            None => None,
        })
        .unwrap_or_else(|| "docs/error-vs-runtime.md".into());
    let report = PathBuf::from(report);
    let stem = report
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("error-vs-runtime")
        .to_string();
    report
        .parent()
        .unwrap_or(std::path::Path::new("."))
        .join(format!("{stem}-springs-scaling"))
}

/// Row 2: the whole sweep on the paper's mesh.
fn full_sweep(opts: &BenchOpts, rows: &mut Vec<Row>) -> anyhow::Result<()> {
    eprintln!("  springs: whole sweep");
    let (a, mesh) = mesh_at(0.2)?;
    let sw = SweepOptions {
        to: if opts.quick { 0.45 } else { 0.3 },
        ..Default::default()
    };
    let (recs, _, total) = run_sweep(&mesh, &sw)?;
    let mut st: Vec<f64> = recs.iter().map(|r| r.seconds).collect();
    let max = st.iter().copied().fold(0.0, f64::max);
    let med = median(&mut st);
    let slowest = recs
        .iter()
        .max_by(|x, y| x.seconds.total_cmp(&y.seconds))
        .map_or(f64::NAN, |r| r.lambda_m);
    let converged = recs.iter().filter(|r| r.report.converged).count();
    let ok = recs.iter().filter(|r| r.ok()).count();
    let iterations: usize = recs.iter().map(|r| r.iterations).sum();
    let substeps: usize = recs.iter().map(|r| r.substeps).sum();
    let snaps: Vec<String> = recs
        .iter()
        .filter_map(|r| r.fold.map(|(x, y)| format!("{x:.4}→{y:.4}")))
        .collect();
    let gmax = recs
        .iter()
        .map(|r| r.report.gradient_inf)
        .fold(0.0, f64::max);
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    rows.push(row(
        &format!(
            "elastocap sweep λ_m 1.0→{} in 0.025 steps (Newton, ‖g‖∞ ≤ 1e-8), paper's mesh",
            sw.to
        ),
        "gradient_tol",
        1e-8,
        gmax,
        "max final ‖g‖∞ over the steps",
        total,
        format!(
            "{} vertices (a = {a:.4}); {} grid steps, {converged} converged ({ok} also without \
             inverted cells), {substeps} relaxations, {iterations} Newton iterations; step time \
             max {max:.2} s (λ_m = {slowest:.3}), median {med:.3} s; snap-throughs {}; target \
             < 3 s on 2 cores: {} ({total:.1} s on {cores} cores, load average {}){}",
            mesh.vertices.len(),
            recs.len(),
            if snaps.is_empty() {
                "none".into()
            } else {
                snaps.join(", ")
            },
            if total < 3.0 { "met" } else { "not met" },
            load(),
            if opts.quick {
                "; --quick stops before the snap-through"
            } else {
                ""
            },
        ),
    ));
    Ok(())
}

/// Shape fits at the two λ_m of the accuracy rows and the wall time to reach each.
#[derive(Default)]
struct PathResult {
    at: Vec<(f64, EllipsoidFit, f64)>,
    steps: usize,
    unconverged: usize,
    iterations: usize,
    max_g: f64,
}

fn near(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

/// Newton continuation (the product's `sweep`, 0.025 steps with its refinement) to `to`.
fn newton_path(mesh: &TetMesh, tol: f64, to: f64, targets: &[f64]) -> anyhow::Result<PathResult> {
    let mut m = model(mesh)?;
    let mut x = m.rest_positions().to_vec();
    let opts = SweepOptions {
        to,
        newton: NewtonOptions {
            gradient_tol: tol,
            lowest_eigenvalue: false,
            ..Default::default()
        },
        ..Default::default()
    };
    let mut res = PathResult::default();
    let t = Instant::now();
    let recs = sweep(&mut m, &mut x, &opts, |r, _| {
        if let (true, Ok(f)) = (targets.iter().any(|&l| near(l, r.lambda_m)), &r.fit) {
            res.at
                .push((r.lambda_m, f.clone(), t.elapsed().as_secs_f64()));
        }
        Ok(())
    })?;
    res.steps = recs.len();
    res.unconverged = recs.iter().filter(|r| !r.report.converged).count();
    res.iterations = recs.iter().map(|r| r.iterations).sum();
    res.max_g = recs
        .iter()
        .map(|r| r.report.gradient_inf)
        .fold(0.0, f64::max);
    Ok(res)
}

/// L-BFGS continuation on the same grid (no refinement: a fixed grid, each step warm-started).
fn lbfgs_path(mesh: &TetMesh, tol: f64, to: f64, targets: &[f64]) -> anyhow::Result<PathResult> {
    let mut m = model(mesh)?;
    let mut x = m.rest_positions().to_vec();
    let grid = SweepOptions {
        to,
        ..Default::default()
    }
    .grid();
    let lo = LbfgsOptions {
        gradient_tol: tol,
        fixed: m.gauge_dofs(&x)?,
        ..Default::default()
    };
    let mut res = PathResult::default();
    let t = Instant::now();
    for &(lm, _) in &grid {
        m.set_lambda_m(lm)?;
        let rep = lbfgs(&m, &mut x, &lo)?;
        res.steps += 1;
        res.iterations += rep.iterations;
        res.unconverged += usize::from(!rep.converged);
        res.max_g = res.max_g.max(rep.gradient_inf);
        if targets.iter().any(|&l| near(l, lm)) {
            let f = fit_ellipsoid(&boundary_points(&m, &x))?;
            res.at.push((lm, f, t.elapsed().as_secs_f64()));
        }
    }
    Ok(res)
}

/// Row 3: λ at λ_m = 0.5 and 0.4 against gradient_tol, Newton and L-BFGS, against a Newton
/// run at 1e-12.
fn tolerance(opts: &BenchOpts, rows: &mut Vec<Row>) -> anyhow::Result<()> {
    let (a, mesh) = mesh_at(0.2)?;
    // --quick stays before the snap-through.
    let targets: &[f64] = if opts.quick {
        &[LM_BEFORE]
    } else {
        &[LM_BEFORE, LM_AFTER]
    };
    let to = targets.iter().copied().fold(f64::INFINITY, f64::min);
    let reference = newton_path(&mesh, TOL_REF, to, targets)?;
    let budget = if opts.quick {
        LBFGS_BUDGET_QUICK
    } else {
        LBFGS_BUDGET
    };
    type PathFn = fn(&TetMesh, f64, f64, &[f64]) -> anyhow::Result<PathResult>;
    let solvers: [(&str, PathFn, bool); 2] = [
        (
            "elastocap Newton continuation (sweep, 0.025 steps)",
            newton_path,
            false,
        ),
        (
            "elastocap L-BFGS continuation (m = 10, same grid, no refinement)",
            lbfgs_path,
            true,
        ),
    ];
    for (name, solve, is_lbfgs) in solvers {
        // L-BFGS: tolerances tighter than LBFGS_THROUGH_SNAP stop at λ_m = 0.5, and a run is
        // skipped when its predicted time (the last run's times its growth) would take the
        // L-BFGS total past the budget.
        let mut spent = 0.0;
        let mut history: Vec<f64> = Vec::new();
        let mut skipped: Option<f64> = None;
        for &tol in &TOLS {
            let tgt: Vec<f64> = if is_lbfgs && tol < LBFGS_THROUGH_SNAP {
                vec![LM_BEFORE]
            } else {
                targets.to_vec()
            };
            let tgt_to = tgt.iter().copied().fold(f64::INFINITY, f64::min);
            if is_lbfgs {
                let n = history.len();
                let predicted = match n {
                    0 => 0.0,
                    1 => 3.0 * history[0],
                    _ => history[n - 1] * (history[n - 1] / history[n - 2]).max(1.0),
                };
                if skipped.is_some() || spent + predicted > budget {
                    let why = match skipped {
                        Some(t) => format!("skipped: tighter than the skipped {t:e}"),
                        None => format!(
                            "skipped: predicted {predicted:.0} s (growth over the looser \
                             tolerances) would take the L-BFGS runs past their budget of \
                             {budget:.0} s ({spent:.0} s spent)"
                        ),
                    };
                    skipped.get_or_insert(tol);
                    for &lm in &tgt {
                        rows.push(row(
                            &format!("{name} to λ_m = {lm}"),
                            "gradient_tol",
                            tol,
                            f64::NAN,
                            "skipped",
                            f64::NAN,
                            why.clone(),
                        ));
                    }
                    continue;
                }
            }
            eprintln!("  springs: {name} at {tol:e}");
            let t = Instant::now();
            let res = solve(&mesh, tol, tgt_to, &tgt)?;
            let took = t.elapsed().as_secs_f64();
            spent += took;
            // Growth is judged on the time to λ_m = 0.5, common to every run.
            history.push(
                res.at
                    .iter()
                    .find(|v| near(v.0, LM_BEFORE))
                    .map_or(took, |v| v.2),
            );
            for &lm in &tgt {
                let Some((_, f_ref, _)) = reference.at.iter().find(|v| near(v.0, lm)) else {
                    continue;
                };
                let idx = odd_axis(f_ref);
                let l_ref = axis_ratio(f_ref, idx);
                let (err, secs, note) = match res.at.iter().find(|v| near(v.0, lm)) {
                    Some((_, f, s)) => {
                        let l = axis_ratio(f, idx);
                        (
                            (l - l_ref).abs(),
                            *s,
                            format!("λ = {l:.8}, {}", fmt_axes(f)),
                        )
                    }
                    None => (f64::NAN, f64::NAN, "no fit at this λ_m".into()),
                };
                rows.push(row(
                    &format!("{name} to λ_m = {lm}"),
                    "gradient_tol",
                    tol,
                    err,
                    &format!(
                        "|λ − λ_ref| at λ_m = {lm} ({}), reference Newton at 1e-12",
                        if idx == 0 {
                            "short semi-axis ratio"
                        } else {
                            "long semi-axis ratio"
                        }
                    ),
                    secs,
                    format!(
                        "{note}; reference λ = {l_ref:.8}, {}; paper's mesh ({} vertices, a = \
                         {a:.4}); seconds = wall time from λ_m = 1 to {lm}; whole run (to \
                         λ_m = {tgt_to}) {} steps, {} iterations, {} not converged, max final \
                         ‖g‖∞ {:.1e}{}",
                        fmt_axes(f_ref),
                        mesh.vertices.len(),
                        res.steps,
                        res.iterations,
                        res.unconverged,
                        res.max_g,
                        if tol == 1e-2 {
                            "; 1e-2 is the paper's tolerance"
                        } else {
                            ""
                        },
                    ),
                ));
            }
        }
    }
    let rg = reference.max_g;
    rows.push(row(
        "reference: elastocap Newton continuation at gradient_tol 1e-12",
        "gradient_tol",
        TOL_REF,
        rg,
        "max final ‖g‖∞ over the steps",
        reference.at.last().map_or(f64::NAN, |v| v.2),
        format!(
            "{} steps, {} iterations, {} not converged; λ at {}",
            reference.steps,
            reference.iterations,
            reference.unconverged,
            reference
                .at
                .iter()
                .map(|(lm, f, _)| format!("λ_m = {lm}: {:.8}", axis_ratio(f, odd_axis(f))))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    ));
    Ok(())
}

/// Row 4: the SciPy baseline on the paper's mesh and segment at ‖g‖∞ ≤ 1e-6, with ours in the
/// same run.
fn scipy(rows: &mut Vec<Row>) -> anyhow::Result<()> {
    let tol = 1e-6;
    eprintln!("  springs: SciPy comparison");
    let (a, mesh) = mesh_at(0.2)?;
    let dir = out_dir()?;
    let mesh_path = dir.join("ball661.txt");
    let out_path = dir.join("scipy_positions.txt");
    let mut text = format!("{} {}\n", mesh.vertices.len(), mesh.tets.len());
    for v in &mesh.vertices {
        text.push_str(&format!("{:?} {:?} {:?}\n", v[0], v[1], v[2]));
    }
    for t in &mesh.tets {
        text.push_str(&format!("{} {} {} {}\n", t[0], t[1], t[2], t[3]));
    }
    std::fs::write(&mesh_path, text)?;
    let mat = material();
    let grid: Vec<f64> = segment(tol, false).grid().iter().map(|g| g.0).collect();
    let mut args = vec![
        mesh_path.display().to_string(),
        out_path.display().to_string(),
        "--k-m".into(),
        mat.k_m.to_string(),
        "--alpha-m".into(),
        mat.alpha_m.to_string(),
        "--kappa-m".into(),
        mat.kappa_m.to_string(),
        "--b-m".into(),
        mat.b_m.to_string(),
        "--tol".into(),
        tol.to_string(),
        "--lambda-m".into(),
    ];
    args.extend(grid.iter().map(|l| format!("{l:?}")));
    // Ours first (median of three), then SciPy, in the same process run.
    let mut times = Vec::new();
    let mut ours = None;
    for _ in 0..3 {
        let (recs, x, t) = run_sweep(&mesh, &segment(tol, false))?;
        times.push(t);
        ours = Some((recs, x));
    }
    let t_ours = median(&mut times);
    let (recs, _) = ours.ok_or_else(|| anyhow::anyhow!("no run"))?;
    let t_eig = run_sweep(&mesh, &segment(tol, true))?.2;
    let v = super::python::run_json(
        super::python::SCIPY,
        "scripts/springs_scipy_newton.py",
        &args,
    )?;
    let t_py = v["total_seconds"].as_f64().unwrap_or(f64::NAN);
    let setup_py = v["setup_seconds"].as_f64().unwrap_or(f64::NAN);
    let steps = v["steps"].as_array().cloned().unwrap_or_default();
    let it_py: u64 = steps.iter().filter_map(|s| s["iterations"].as_u64()).sum();
    let conv_py = steps
        .iter()
        .filter(|s| s["stop"].as_str() == Some("gradient_tol"))
        .count();
    let e_py = steps
        .last()
        .and_then(|s| s["energy"].as_f64())
        .unwrap_or(f64::NAN);
    // The SciPy final state, fitted and evaluated by our code.
    let xs: Vec<f64> = std::fs::read_to_string(&out_path)?
        .split_whitespace()
        .map(str::parse)
        .collect::<Result<_, _>>()?;
    let mut m = model(&mesh)?;
    m.set_lambda_m(*grid.last().unwrap_or(&SEGMENT.1))?;
    anyhow::ensure!(xs.len() == m.dim(), "SciPy wrote {} coordinates", xs.len());
    let mut g = vec![0.0; m.dim()];
    let e_ours_at_py = m.gradient(&xs, &mut g);
    let g_ours_at_py = g.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let f_py = fit_ellipsoid(&boundary_points(&m, &xs))?;
    let f_ours = recs
        .last()
        .and_then(fit_of)
        .cloned()
        .ok_or_else(|| anyhow::anyhow!("our last step has no fit"))?;
    let idx = odd_axis(&f_ours);
    let (l_ours, l_py) = (axis_ratio(&f_ours, idx), axis_ratio(&f_py, idx));
    let dl = (l_py - l_ours).abs();
    let it_ours: usize = recs.iter().map(|r| r.iterations).sum();
    let conv_ours = recs.iter().filter(|r| r.report.converged).count();
    let e_ours = recs.last().map_or(f64::NAN, |r| r.report.energy);
    let ratio = t_py / t_ours;
    let counts = &v["counts"];
    let topo = m.topology();
    let same_topology = counts["edges"].as_u64() == Some(topo.edges.len() as u64)
        && counts["surface_triangles"].as_u64() == Some(topo.surface_triangles.len() as u64)
        && counts["hinges"].as_u64() == Some(topo.triangle_pairs.len() as u64);
    let kind = "|λ_SciPy − λ_elastocap| at λ_m = 0.55 (same fit_ellipsoid)";
    let common = format!(
        "paper's mesh ({} vertices, a = {a:.4}), segment λ_m 1.0→0.55 in 10 steps at ‖g‖∞ ≤ \
         {tol:e}; λ_elastocap = {l_ours:.8}, λ_SciPy = {l_py:.8}, |Δλ| = {dl:.1e} (target \
         < 1e-4: {})",
        mesh.vertices.len(),
        if dl < 1e-4 { "met" } else { "not met" },
    );
    rows.push(row(
        "elastocap Newton (sweep), 10-step segment, side by side with SciPy",
        "gradient_tol",
        tol,
        dl,
        kind,
        t_ours,
        format!(
            "{common}; {it_ours} Newton iterations, {conv_ours}/{} converged, final energy \
             {e_ours:.12}; lowest-eigenvalue estimate off (SciPy has none; {t_eig:.3} s with it); \
             median of 3 runs; SciPy/elastocap time ratio {ratio:.1} (target ≥ 50: \
             {}); load average {}",
            recs.len(),
            if ratio >= 50.0 { "met" } else { "not met" },
            load(),
        ),
    ));
    rows.push(row(
        "SciPy Newton (NumPy analytic sparse Hessian, splu on H + τI, Armijo), 10-step segment",
        "gradient_tol",
        tol,
        dl,
        kind,
        t_py,
        format!(
            "{common}; scripts/springs_scipy_newton.py, SciPy {} NumPy {}; {it_py} Newton \
             iterations, {conv_py}/{} converged; setup (topology, COO indices) {setup_py:.3} s \
             not in the time; final energy {e_py:.12}, ours at the SciPy state {e_ours_at_py:.12} \
             (relative difference {:.1e}), our ‖g‖∞ there {g_ours_at_py:.1e}; topology counts \
             {} ours; ratio to ours {ratio:.1}",
            v["scipy"].as_str().unwrap_or("?"),
            v["numpy"].as_str().unwrap_or("?"),
            steps.len(),
            ((e_py - e_ours_at_py) / e_ours_at_py).abs(),
            if same_topology {
                "match"
            } else {
                "differ from"
            },
        ),
    ));
    Ok(())
}
