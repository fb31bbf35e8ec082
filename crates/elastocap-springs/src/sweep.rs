//! Continuation in the activity λ_m (Methods, "Numerical Methods"): λ_m decreases from 1 in
//! steps, each relaxation warm-started from the last, with the step shrinking automatically
//! where the solver struggles or the shape changes fast, an optional sweep back up (hysteresis),
//! and the snap-through detected and reported.

use crate::Error;
use crate::continuum::model_surface_stress;
use crate::fit::{EllipsoidFit, fit_ellipsoid};
use crate::model::{Model, TermEnergies};
use crate::solve::{Newton, NewtonOptions, SolveReport};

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
    /// A change of the fitted stretch λ larger than this between two solves triggers a finer
    /// sub-step, down to `step / 2^jump_refinements`; a jump that persists there is a
    /// snap-through (a fold of the branch: no finer step removes it, so refining further only
    /// repeats the expensive relaxation onto the new branch).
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
            if !(v > 0.0 && v <= 1.5) {
                return bad(name, v, "0 < lambda_m <= 1.5");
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
    /// step; a fast continuous change does): a snap-through between the previous grid point and
    /// this one.
    pub snap_through: bool,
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

fn shape_lambda(model: &Model, x: &[f64]) -> Option<f64> {
    let f = fit_ellipsoid(&boundary_points(model, x)).ok()?;
    // Use the odd axis when uniaxial, else the largest deviation from the mean: a scalar that
    // moves when the shape does.
    let r = (f.semi_axes[0] * f.semi_axes[1] * f.semi_axes[2]).cbrt();
    Some(f.lambda.unwrap_or_else(|| {
        if f.semi_axes[2] - f.semi_axes[1] > f.semi_axes[1] - f.semi_axes[0] {
            f.semi_axes[2] / r
        } else {
            f.semi_axes[0] / r
        }
    }))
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
    sweep_from(model, x, opts, 0, on_step)
}

/// [`sweep`] from grid index `start` (0 ≤ `start` ≤ the grid's length; at the length nothing
/// is left to do), x the state after grid step `start − 1`: resumes an interrupted sweep.
///
/// The only state a sweep carries from one grid step to the next is x, the previous grid λ_m
/// (a function of the grid) and the fitted shape of x (a function of x), so a sweep resumed
/// from the x of step k − 1, saved bit for bit, repeats the uninterrupted sweep's steps k, ...
/// exactly, given the same gauge: pass the uninterrupted run's `opts.newton.fixed` (for a
/// sweep that began at the rest positions, [`Model::gauge_dofs`] of
/// [`Model::rest_positions`]). When `fixed` is empty, the gauge is chosen from x itself, as in
/// [`sweep`]. The records' `index` is the grid index.
pub fn sweep_from(
    model: &mut Model,
    x: &mut [f64],
    opts: &SweepOptions,
    start: usize,
    mut on_step: impl FnMut(&StepRecord, &[f64]) -> Result<(), Error>,
) -> Result<Vec<StepRecord>, Error> {
    opts.validate()?;
    let grid = opts.grid();
    if start > grid.len() {
        return Err(Error::InvalidInput {
            what: format!(
                "sweep start index {start} beyond the grid of {} points",
                grid.len()
            ),
        });
    }
    if start == grid.len() {
        return Ok(Vec::new());
    }
    let mut nopts = opts.newton.clone();
    if nopts.fixed.is_empty() {
        nopts.fixed = model.gauge_dofs(x)?;
    }
    model.set_lambda_m(grid[0].0)?;
    let mut newton = Newton::new(model, nopts)?;
    let mut records = Vec::with_capacity(grid.len());
    let mut lam = grid[start.saturating_sub(1)].0;
    // No reference shape before the first relaxation: the rest mesh is not a relaxed state.
    let mut shape: Option<f64> = if start == 0 {
        None
    } else {
        shape_lambda(model, x)
    };
    for (index, &(target, branch)) in grid.iter().enumerate().skip(start) {
        let t0 = std::time::Instant::now();
        let mut substeps = 0;
        let mut iterations = 0;
        let mut snap = false;
        let mut fold = None;
        let mut h = target - lam;
        // Size of the last jump that was refined away: a fold's jump does not shrink with the
        // step, a fast but continuous change does (roughly in proportion).
        let mut refined_jump: Option<f64> = None;
        // Rate |Δλ|/|Δλ_m| of a fast but continuous change already classified in this grid
        // step: later jumps are examined again only when much faster (a fold hiding behind it).
        let mut settled_rate: Option<f64> = None;
        let jump_floor = opts.step / f64::from(2u32.pow(opts.jump_refinements.min(20)));
        let mut report;
        loop {
            let next = if (target - lam).abs() <= h.abs() * (1.0 + 1e-12) {
                target
            } else {
                lam + h
            };
            model.set_lambda_m(next)?;
            let mut trial = x.to_vec();
            report = newton.minimize(model, &mut trial)?;
            substeps += 1;
            iterations += report.iterations;
            let s_new = shape_lambda(model, &trial);
            let jump_size = match (shape, s_new) {
                (Some(a), Some(b)) => (a - b).abs(),
                _ => 0.0,
            };
            let rate = jump_size / (next - lam).abs().max(f64::MIN_POSITIVE);
            let jump =
                jump_size > opts.max_shape_jump && settled_rate.is_none_or(|r| rate > 3.0 * r);
            let half = h.abs() / 2.0;
            let refine = (!report.converged && half >= opts.min_step * (1.0 - 1e-12))
                || (jump && half >= jump_floor * (1.0 - 1e-12));
            if refine && next != lam {
                if jump {
                    refined_jump = Some(jump_size);
                }
                h /= 2.0;
                continue;
            }
            if jump {
                if refined_jump.is_none_or(|j| jump_size > 0.6 * j) {
                    snap = true;
                    fold = Some((lam, next));
                    // One fold per grid step: the new branch is not refined again.
                    settled_rate = Some(f64::INFINITY);
                } else {
                    settled_rate = Some(rate);
                }
                refined_jump = None;
            }
            x.copy_from_slice(&trial);
            lam = next;
            shape = s_new;
            if lam == target {
                break;
            }
            // Grow back towards the full step after a successful sub-step.
            h = (2.0 * h).clamp(-(target - lam).abs(), (target - lam).abs());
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
        };
        on_step(&rec, x)?;
        let stop = rec.snap_through && opts.stop_after_snap;
        records.push(rec);
        if stop {
            break;
        }
    }
    Ok(records)
}
