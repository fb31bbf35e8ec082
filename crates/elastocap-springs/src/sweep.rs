//! Continuation in the activity λ_m (Methods, "Numerical Methods"): λ_m decreases from 1 in
//! steps, each relaxation warm-started from the last, with the step shrinking automatically
//! where the solver struggles or the shape changes fast, an optional sweep back up (hysteresis),
//! and the snap-through detected and reported.
//!
//! Each accepted state is factorised once more (its Hessian, unshifted when positive definite):
//! that gives the lowest eigenvalue of the report and the tangent dx/dλ_m = −H⁻¹ ∂g/∂λ_m of the
//! branch, from which the next relaxation starts (a first-order predictor, used only while it
//! moves no vertex by more than a tenth of the mean edge). On the paper's ball it halves the
//! Newton iterations per step on the smooth part of the branch (3 → 2 at ‖g‖∞ ≤ 1e-8).
//!
//! The sub-step is controlled by the pace of the shape: after each accepted sub-step the next
//! is at most twice as long and, where the shape changes fast, the one expected to change it by
//! half of [`SweepOptions::max_shape_jump`] (never shorter than the finest refinement step). A
//! jump above the threshold is refined by halving; one that persists at the finest step, at
//! least 0.6 of the jump over twice that step or more than ten times the threshold, is a fold.
//! The lowest eigenvalue is estimated at the grid points only, the states the steps record.

use crate::Error;
use crate::Objective;
use crate::continuum::model_surface_stress;
use crate::fit::{EllipsoidFit, fit_ellipsoid};
use crate::model::{Model, TermEnergies};
use crate::solve::{Newton, NewtonOptions, SolveReport};
use std::ops::ControlFlow;

/// Settings of a sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepOptions {
    /// First λ_m of the grid (usually 1, the passive ball).
    pub from: f64,
    /// Last λ_m of the grid (inclusive when the grid lands on it).
    pub to: f64,
    /// Grid spacing (> 0); the grid runs from `from` towards `to`.
    pub step: f64,
    /// Smallest sub-step the automatic refinement may take when a relaxation does not converge
    /// (> 0, ≤ step).
    pub min_step: f64,
    /// A change of the fitted shape larger than this between two solves (the largest change of
    /// a semi-axis over the axes' geometric mean; for a spheroid about the change of λ)
    /// triggers a finer sub-step, down to `step / 2^jump_refinements`; a jump that persists
    /// there is a snap-through (a fold of the branch: no finer step removes it, so refining
    /// further only repeats the expensive relaxation onto the new branch). A jump that shrinks
    /// with the step is a fast but continuous change: its rate (shape change per unit λ_m) is
    /// remembered, also into the next grid steps while the shape keeps changing that fast, and
    /// only a change more than three times faster is examined again.
    pub max_shape_jump: f64,
    /// How many times a step is halved to localise a shape jump (0 disables).
    pub jump_refinements: u32,
    /// End the sweep at the first snap-through (to locate a fold without following the new
    /// branch).
    pub stop_after_snap: bool,
    /// After reaching `to`, sweep back to `from` on the same grid (hysteresis).
    pub back: bool,
    /// The relaxation at each step (`gradient_tol` is the accuracy knob).
    pub newton: NewtonOptions,
}

impl Default for SweepOptions {
    fn default() -> Self {
        SweepOptions {
            from: 1.0,
            to: 0.3,
            step: 0.025,
            min_step: 0.025 / 16.0,
            max_shape_jump: 0.05,
            jump_refinements: 3,
            stop_after_snap: false,
            back: false,
            newton: NewtonOptions::default(),
        }
    }
}

impl SweepOptions {
    /// Checks the options.
    pub fn validate(&self) -> Result<(), Error> {
        let bad = |name, value, allowed| {
            Err(Error::InvalidParameter {
                name,
                value,
                allowed,
            })
        };
        for (name, v) in [("lambda_m.from", self.from), ("lambda_m.to", self.to)] {
            if !(crate::model::LAMBDA_M_MIN..=crate::model::LAMBDA_M_MAX).contains(&v) {
                return bad(name, v, crate::model::LAMBDA_M_ALLOWED);
            }
        }
        if !(self.step > 0.0 && self.step.is_finite()) {
            return bad("lambda_m.step", self.step, "a finite number > 0");
        }
        if (self.from - self.to).abs() / self.step > 1e6 {
            return bad(
                "lambda_m.step",
                self.step,
                "at most 10^6 steps between from and to",
            );
        }
        if !(self.min_step > 0.0 && self.min_step <= self.step) {
            return bad("min_step", self.min_step, "0 < min_step <= step");
        }
        if self.jump_refinements > 20 {
            return bad(
                "jump_refinements",
                f64::from(self.jump_refinements),
                "0 <= jump_refinements <= 20",
            );
        }
        if self.max_shape_jump.is_nan() || self.max_shape_jump <= 0.0 {
            return bad("max_shape_jump", self.max_shape_jump, "a number > 0");
        }
        Ok(())
    }

    /// The grid of λ_m values: from, from ∓ step, ..., up to and including `to` (within 10⁻⁹
    /// of a step), then back when `back` is set. Each entry carries its branch.
    pub fn grid(&self) -> Vec<(f64, Branch)> {
        let n = ((self.from - self.to).abs() / self.step + 1e-9).floor() as usize;
        let dir = if self.to < self.from { -1.0 } else { 1.0 };
        let mut g: Vec<(f64, Branch)> = (0..=n)
            // Rounded to 12 decimals so that 1 − 14·0.025 is written 0.65, not 0.6499999999999999.
            .map(|k| {
                let v = self.from + dir * self.step * k as f64;
                ((v * 1e12).round() / 1e12, Branch::Forward)
            })
            .collect();
        if self.back {
            let down: Vec<f64> = g.iter().map(|p| p.0).collect();
            g.extend(down.iter().rev().skip(1).map(|&l| (l, Branch::Back)));
        }
        g
    }
}

/// Which leg of a sweep a step belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Branch {
    /// From `from` to `to`.
    Forward,
    /// Back from `to` to `from`.
    Back,
}

impl Branch {
    /// "forward" or "back".
    pub fn as_str(self) -> &'static str {
        match self {
            Branch::Forward => "forward",
            Branch::Back => "back",
        }
    }
}

/// One finished step of a sweep.
#[derive(Clone, Debug)]
pub struct StepRecord {
    /// Index in the grid.
    pub index: usize,
    /// The activity.
    pub lambda_m: f64,
    /// The leg of the sweep.
    pub branch: Branch,
    /// The last relaxation's report (`converged` false marks the step as not a result).
    pub report: SolveReport,
    /// Relaxations it took to get here from the previous grid point (1 without refinement).
    pub substeps: usize,
    /// Total Newton iterations over those relaxations.
    pub iterations: usize,
    /// When a snap-through happened in this step: the last λ_m still on the old branch and
    /// the first on the new one (the fold lies between).
    pub fold: Option<(f64, f64)>,
    /// Wall time of the step, seconds.
    pub seconds: f64,
    /// The ellipsoid fitted to the boundary vertices, or why it failed.
    pub fit: Result<EllipsoidFit, String>,
    /// Energy of each term.
    pub energies: TermEnergies,
    /// Σ V / Σ V⁰ − 1.
    pub volume_change: f64,
    /// Number of inverted cells (signed volume ≤ 0).
    pub inverted_cells: usize,
    /// Surface stress of the model's network at this λ_m ([`model_surface_stress`]).
    pub gamma_stress: f64,
    /// The shape jumped (by more than `max_shape_jump` in λ) within the smallest sub-step, by
    /// at least 0.6 of the jump over twice that step (a fold's jump does not shrink with the
    /// step; a fast continuous change does) or by more than ten times `max_shape_jump`: a
    /// snap-through between the previous grid point and this one.
    pub snap_through: bool,
    /// The sub-step the sweep carries into the next grid step (what a resumed sweep needs in
    /// [`SweepStart::sub_step`]).
    pub next_sub_step: f64,
}

impl StepRecord {
    /// Converged, no inverted cell: a result.
    pub fn ok(&self) -> bool {
        self.report.converged && self.inverted_cells == 0
    }
    /// The fitted stretch λ when the fit succeeded and the shape is uniaxial (or a sphere).
    pub fn fitted_lambda(&self) -> Option<f64> {
        self.fit.as_ref().ok().and_then(|f| f.lambda)
    }
}

/// Boundary-vertex positions of x.
pub fn boundary_points(model: &Model, x: &[f64]) -> Vec<[f64; 3]> {
    model
        .topology()
        .boundary_vertices
        .iter()
        .map(|&i| [x[3 * i], x[3 * i + 1], x[3 * i + 2]])
        .collect()
}

/// The shape descriptor compared between solves: the sorted semi-axes of the fitted ellipsoid
/// over their geometric mean (dimensionless, continuous through every change of shape class,
/// unlike the odd axis λ, which switches axis when a triaxial shape turns over).
fn shape_axes(model: &Model, x: &[f64]) -> Option<[f64; 3]> {
    let f = fit_ellipsoid(&boundary_points(model, x)).ok()?;
    let r = (f.semi_axes[0] * f.semi_axes[1] * f.semi_axes[2]).cbrt();
    (r.is_finite() && r > 0.0).then(|| f.semi_axes.map(|a| a / r))
}

/// Largest change of a normalised semi-axis between two shapes.
fn shape_change(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max)
}

/// Most chord steps per relaxation with the factorisation of the last accepted state
/// ([`Newton::set_reuse_factor`]).
const REUSE_STEPS: usize = 8;

/// A shape jump larger than this multiple of [`SweepOptions::max_shape_jump`] at the finest
/// refinement step is a fold without the confirming relaxation at half that step: a continuous
/// change, paced by the step control at half the threshold per sub-step, would have had to
/// speed up twentyfold within one sub-step. That relaxation would cross the snap a second time
/// (on the paper's ball each crossing takes 100–120 Newton iterations).
const FOLD_JUMP: f64 = 10.0;

/// Largest predicted vertex move, in mean edge lengths, that the tangent predictor may make.
const PREDICTOR_CAP: f64 = 0.1;

/// Largest |component| of v.
fn norm_inf(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, a| m.max(a.abs()))
}

/// dx/dλ_m = −H⁻¹ ∂g/∂λ_m at an equilibrium x of the model at λ_m = `lam`, with the unshifted
/// factorisation `newton` holds there; ∂g/∂λ_m by a central difference (step 1e-6, one-sided at
/// the ends of the allowed range). Leaves the model at `lam`. `None` when the solve is not
/// possible or the result is not finite.
fn branch_tangent(
    model: &mut Model,
    newton: &mut Newton,
    x: &[f64],
    lam: f64,
) -> Result<Option<Vec<f64>>, Error> {
    let eps = 1e-6;
    let (lo, hi) = (
        (lam - eps).max(crate::model::LAMBDA_M_MIN),
        (lam + eps).min(crate::model::LAMBDA_M_MAX),
    );
    let mut g_hi = vec![0.0; x.len()];
    let mut g_lo = vec![0.0; x.len()];
    model.set_lambda_m(hi)?;
    model.gradient(x, &mut g_hi);
    model.set_lambda_m(lo)?;
    model.gradient(x, &mut g_lo);
    model.set_lambda_m(lam)?;
    let mut t: Vec<f64> = g_hi
        .iter()
        .zip(&g_lo)
        .map(|(a, b)| -(a - b) / (hi - lo))
        .collect();
    Ok((newton.solve_factored(&mut t) && t.iter().all(|v| v.is_finite())).then_some(t))
}

/// Runs the sweep from the state x (overwritten with the last state). `on_step` sees every
/// finished step with its positions, as it finishes (to write it at once); an error from it
/// stops the sweep. The model's λ_m is left at the last step's.
pub fn sweep(
    model: &mut Model,
    x: &mut [f64],
    opts: &SweepOptions,
    on_step: impl FnMut(&StepRecord, &[f64]) -> Result<(), Error>,
) -> Result<Vec<StepRecord>, Error> {
    sweep_from(model, x, opts, SweepStart::default(), on_step)
}

/// Where a resumed sweep starts: the grid index and the sub-step the sweep carried out of the
/// step before ([`StepRecord::next_sub_step`] of that step).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SweepStart {
    /// Grid index of the first step to run (0: the whole sweep).
    pub index: usize,
    /// The sub-step to start with (ignored when `index` is 0).
    pub sub_step: f64,
}

/// [`sweep`] from grid index `start.index` (0 ≤ index ≤ the grid's length; at the length
/// nothing is left to do), x the state after grid step `index − 1`: resumes an interrupted
/// sweep.
///
/// A sweep carries from one grid step to the next: x, the previous grid λ_m (a function of the
/// grid), the fitted shape of x and the branch tangent at x (functions of x, recomputed here
/// the same way), and the sub-step size ([`StepRecord::next_sub_step`], passed in `start`). So
/// a sweep resumed from the x of step k − 1, saved bit for bit, with that step's
/// `next_sub_step`, repeats the uninterrupted sweep's steps k, ... exactly, given the same
/// gauge: pass the uninterrupted run's `opts.newton.fixed` (for a sweep that began at the rest
/// positions, [`Model::gauge_dofs`] of [`Model::rest_positions`]). When `fixed` is empty, the
/// gauge is chosen from x itself, as in [`sweep`]. The records' `index` is the grid index.
///
/// Errors: as [`sweep`], and an index beyond the grid or a resumed sub-step that is not a
/// finite number > 0 ([`Error::InvalidInput`], [`Error::InvalidParameter`]).
pub fn sweep_from(
    model: &mut Model,
    x: &mut [f64],
    opts: &SweepOptions,
    start: SweepStart,
    mut on_step: impl FnMut(&StepRecord, &[f64]) -> Result<(), Error>,
) -> Result<Vec<StepRecord>, Error> {
    sweep_with(model, x, opts, start, |r, x| {
        on_step(r, x).map(|()| ControlFlow::Continue(()))
    })
}

/// [`sweep_from`] with a callback in the caller's own error type `E` (any type that a
/// [`crate::Error`] converts into, e.g. `anyhow::Error` or an application's enum) that can
/// also end the sweep: `Ok(ControlFlow::Break(()))` stops after recording that step, without
/// an error (a sweep "to the first transition", say); `Err(e)` stops with `e`. The crate's own
/// errors arrive as `E` too.
///
/// ```
/// use std::ops::ControlFlow;
/// use elastocap_springs::sweep::{SweepOptions, SweepStart, sweep_with};
/// use elastocap_springs::{Material, Model};
/// let mesh = elastocap_mesh::ball(1.0, 0.6, 1).unwrap();
/// let mut m = Model::new(&mesh, Material::paper(0.4), Default::default(), 1.0).unwrap();
/// let mut x = m.rest_positions().to_vec();
/// let opts = SweepOptions { step: 0.1, ..Default::default() };
/// // The caller's error type: the crate's errors and its own.
/// #[derive(Debug)]
/// enum AppError { Springs(elastocap_springs::Error), Unconverged(f64) }
/// impl From<elastocap_springs::Error> for AppError {
///     fn from(e: elastocap_springs::Error) -> Self { AppError::Springs(e) }
/// }
/// // Stop at λ_m ≤ 0.8; fail with our own error on a relaxation that does not converge.
/// let recs = sweep_with(&mut m, &mut x, &opts, SweepStart::default(), |r, _| {
///     if !r.report.converged {
///         return Err(AppError::Unconverged(r.lambda_m));
///     }
///     Ok(if r.lambda_m <= 0.8 { ControlFlow::Break(()) } else { ControlFlow::Continue(()) })
/// })
/// .unwrap();
/// assert_eq!(recs.len(), 3); // λ_m = 1, 0.9, 0.8
/// ```
pub fn sweep_with<E: From<Error>>(
    model: &mut Model,
    x: &mut [f64],
    opts: &SweepOptions,
    start: SweepStart,
    mut on_step: impl FnMut(&StepRecord, &[f64]) -> Result<ControlFlow<()>, E>,
) -> Result<Vec<StepRecord>, E> {
    opts.validate()?;
    let grid = opts.grid();
    if start.index > 0 && !(start.sub_step > 0.0 && start.sub_step.is_finite()) {
        return Err(E::from(Error::InvalidParameter {
            name: "sub_step",
            value: start.sub_step,
            allowed: "a finite number > 0 (the previous step's next_sub_step)",
        }));
    }
    let start_index = start.index;
    if start_index > grid.len() {
        return Err(E::from(Error::InvalidInput {
            what: format!(
                "sweep start index {start_index} beyond the grid of {} points",
                grid.len()
            ),
        }));
    }
    if start_index == grid.len() {
        return Ok(Vec::new());
    }
    let mut nopts = opts.newton.clone();
    if nopts.fixed.is_empty() {
        nopts.fixed = model.gauge_dofs(x)?;
    }
    // The lowest eigenvalue is estimated at accepted states only (never for a trial
    // relaxation that a refinement throws away).
    let want_eig = nopts.lowest_eigenvalue;
    nopts.lowest_eigenvalue = false;
    model.set_lambda_m(grid[0].0)?;
    let mut newton = Newton::new(model, nopts)?;
    // Each relaxation starts with the factorisation made at the last accepted state (for its
    // eigenvalue estimate and branch tangent) while it contracts the gradient fast.
    newton.set_reuse_factor(REUSE_STEPS);
    // dx/dλ_m at the last accepted state, when the Hessian there is positive definite.
    let mut tangent: Option<Vec<f64>> = None;
    let cap = PREDICTOR_CAP * model.edge_mean();
    let mut records = Vec::with_capacity(grid.len());
    let mut lam = grid[start_index.saturating_sub(1)].0;
    // No reference shape before the first relaxation: the rest mesh is not a relaxed state.
    let mut shape: Option<[f64; 3]> = if start.index == 0 {
        None
    } else {
        shape_axes(model, x)
    };
    let jump_floor = opts.step / f64::from(2u32.pow(opts.jump_refinements.min(20)));
    // Size of the next sub-step, carried across grid steps: where the shape changes fast the
    // sweep keeps taking the steps that change it by about half of `max_shape_jump`.
    let mut h_next = if start.index == 0 {
        opts.step
    } else {
        start.sub_step
    };
    if start.index > 0 {
        // The tangent predictor of the state we resume from, exactly as the uninterrupted
        // sweep computed it when it accepted that state.
        model.set_lambda_m(lam)?;
        let shift = if want_eig {
            newton.lowest_eigenvalue_at(model, x)?;
            newton.factor_shift()
        } else {
            Some(newton.factorize_at(model, x)?)
        };
        if shift == Some(0.0) {
            tangent = branch_tangent(model, &mut newton, x, lam)?;
        }
    }
    for (index, &(target, branch)) in grid.iter().enumerate().skip(start.index) {
        let t0 = std::time::Instant::now();
        let mut substeps = 0;
        let mut iterations = 0;
        let mut snap = false;
        let mut fold = None;
        let dir = if target < lam { -1.0 } else { 1.0 };
        let mut h = dir * h_next.min((target - lam).abs());
        // Size of the last jump that was refined away: a fold's jump does not shrink with the
        // step, a fast but continuous change does (roughly in proportion).
        let mut refined_jump: Option<f64> = None;
        // Rate |Δshape|/|Δλ_m| of a fast but continuous change classified at the smallest
        // sub-step in this grid step: later jumps are examined again only when much faster (a
        // fold hiding behind it).
        let mut settled_rate: Option<f64> = None;
        let mut report;
        loop {
            let next = if (target - lam).abs() <= h.abs() * (1.0 + 1e-12) {
                target
            } else {
                lam + h
            };
            model.set_lambda_m(next)?;
            let mut trial = x.to_vec();
            if let Some(t) = &tangent {
                // First-order predictor along the branch, unless it moves a vertex by more than
                // a fraction of an edge (near a fold dx/dλ_m grows without bound).
                let dl = next - lam;
                if dl.abs() * norm_inf(t) <= cap {
                    trial.iter_mut().zip(t).for_each(|(xi, ti)| *xi += dl * ti);
                }
            }
            report = newton.minimize(model, &mut trial)?;
            substeps += 1;
            iterations += report.iterations;
            let s_new = shape_axes(model, &trial);
            let jump_size = match (&shape, &s_new) {
                (Some(a), Some(b)) => shape_change(a, b),
                _ => 0.0,
            };
            let rate = jump_size / (next - lam).abs().max(f64::MIN_POSITIVE);
            let jump =
                jump_size > opts.max_shape_jump && settled_rate.is_none_or(|r| rate > 3.0 * r);
            let half = h.abs() / 2.0;
            // A jump is judged against the jump over twice the step: without one (the step
            // control brought the step this low), it is halved once more, below the floor,
            // unless it is far too large for a continuous change ([`FOLD_JUMP`]).
            let floor = if refined_jump.is_some() || jump_size > FOLD_JUMP * opts.max_shape_jump {
                jump_floor
            } else {
                jump_floor / 2.0
            };
            let refine = (!report.converged && half >= opts.min_step * (1.0 - 1e-12))
                || (jump && half >= floor * (1.0 - 1e-12));
            if refine && next != lam {
                if jump {
                    refined_jump = Some(jump_size);
                }
                h /= 2.0;
                continue;
            }
            let mut folded = false;
            if jump {
                if refined_jump.is_none_or(|j| jump_size > 0.6 * j) {
                    snap = true;
                    folded = true;
                    fold = Some((lam, next));
                    // One fold per grid step: the new branch is not refined again.
                    settled_rate = Some(f64::INFINITY);
                } else {
                    settled_rate = Some(rate);
                }
            }
            // A refinement compares jumps from one start point; the next sub-step starts anew.
            refined_jump = None;
            let taken = (next - lam).abs();
            x.copy_from_slice(&trial);
            lam = next;
            shape = s_new;
            // Factorise the Hessian at the accepted state: when it is positive definite, the
            // tangent of the branch for the next predictor, and at a grid point (the state the
            // step records) its lowest eigenvalue.
            let shift = if want_eig && lam == target {
                report.lowest_eigenvalue = newton.lowest_eigenvalue_at(model, x)?;
                newton.factor_shift()
            } else {
                Some(newton.factorize_at(model, x)?)
            };
            tangent = if shift == Some(0.0) {
                branch_tangent(model, &mut newton, x, lam)?
            } else {
                None
            };
            // Step control: grow at most twofold, and (except across a fold, whose jump says
            // nothing about the new branch's pace) aim at half the jump threshold, never below
            // the smallest refinement step.
            let by_rate = if folded || rate <= 0.0 {
                f64::INFINITY
            } else {
                (0.5 * opts.max_shape_jump / rate).max(jump_floor)
            };
            if taken > 0.0 {
                h_next = (2.0 * taken).min(by_rate).min(opts.step);
            }
            if lam == target {
                break;
            }
            h = dir * h_next.min((target - lam).abs());
            if h == 0.0 {
                break;
            }
        }
        let fit = fit_ellipsoid(&boundary_points(model, x)).map_err(|e| e.to_string());
        let rec = StepRecord {
            index,
            lambda_m: target,
            branch,
            report,
            substeps,
            iterations,
            fold,
            seconds: t0.elapsed().as_secs_f64(),
            fit,
            energies: model.term_energies(x)?,
            volume_change: model.volume_change(x)?,
            inverted_cells: model.inverted_cells(x)?.len(),
            gamma_stress: model_surface_stress(model),
            snap_through: snap,
            next_sub_step: h_next,
        };
        let asked = on_step(&rec, x)?.is_break();
        let stop = asked || (rec.snap_through && opts.stop_after_snap);
        records.push(rec);
        if stop {
            break;
        }
    }
    Ok(records)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Conventions, Material, SpringConstant};

    /// The tangent predictor is the derivative of the branch: against a central difference of
    /// two converged states.
    #[test]
    fn branch_tangent_is_the_derivative_of_the_equilibrium() {
        let mesh = elastocap_mesh::ball(1.0, 0.45, 3).unwrap();
        let c = Conventions {
            spring_constant: SpringConstant::RestLengthSquared,
            ..Default::default()
        };
        let mut model = Model::new(&mesh, Material::paper(0.4), c, 0.7).unwrap();
        let x0 = model.rest_positions().to_vec();
        let mut opts = NewtonOptions {
            gradient_tol: 1e-11,
            lowest_eigenvalue: false,
            ..Default::default()
        };
        opts.fixed = model.gauge_dofs(&x0).unwrap();
        let mut newton = Newton::new(&model, opts).unwrap();
        let relax = |model: &mut Model, newton: &mut Newton, lam: f64, x: &mut Vec<f64>| {
            model.set_lambda_m(lam).unwrap();
            let r = newton.minimize(model, x).unwrap();
            assert!(r.converged, "{r:?}");
        };
        let lam = 0.7;
        let mut x = x0.clone();
        relax(&mut model, &mut newton, lam, &mut x);
        assert_eq!(newton.factorize_at(&model, &x).unwrap(), 0.0);
        let t = branch_tangent(&mut model, &mut newton, &x, lam)
            .unwrap()
            .unwrap();
        assert_eq!(model.lambda_m(), lam);
        let d = 1e-4;
        let (mut xp, mut xm) = (x.clone(), x.clone());
        relax(&mut model, &mut newton, lam + d, &mut xp);
        relax(&mut model, &mut newton, lam - d, &mut xm);
        let tn = norm_inf(&t);
        assert!(tn > 1e-3, "the branch moves: {tn}");
        let err = t
            .iter()
            .zip(xp.iter().zip(&xm))
            .map(|(ti, (p, m))| (ti - (p - m) / (2.0 * d)).abs())
            .fold(0.0, f64::max);
        // Central difference error O(d²) plus the solves' 1e-11 over the smallest eigenvalue.
        assert!(err <= 1e-4 * tn, "tangent error {err} of {tn}");
    }
}
