//! Limited-memory BFGS with a strong-Wolfe line search, for meshes too large to factorise.
//!
//! See the [module docs](super) for the method and the accuracy knob.

use std::time::Instant;

use super::common::{
    ARMIJO_C1, SolveReport, StopReason, all_finite, check_fixed, check_tol_iter, check_x, dot,
    energy_noise, free_dofs, gather, norm_inf, norm2,
};
use crate::{Error, Objective};

/// Strong-Wolfe curvature constant c2 (the usual quasi-Newton value).
const WOLFE_C2: f64 = 0.9;
/// Function evaluations per line search.
const MAX_LS_EVALS: usize = 40;

/// Options of [`lbfgs`].
#[derive(Debug, Clone, PartialEq)]
pub struct LbfgsOptions {
    /// Stop when ‖g‖∞ over the free dofs is at or below this (default 1e-8): the accuracy knob.
    pub gradient_tol: f64,
    /// Maximum number of iterations (line searches), default 10 000.
    pub max_iterations: usize,
    /// Number of correction pairs (s, y) kept (default 10, must be ≥ 1).
    pub memory: usize,
    /// Dofs held at their initial value (gauge fixing or pinned boundary), left out of ‖g‖∞.
    pub fixed: Vec<usize>,
}

impl Default for LbfgsOptions {
    fn default() -> Self {
        LbfgsOptions {
            gradient_tol: 1e-8,
            max_iterations: 10_000,
            memory: 10,
            fixed: Vec::new(),
        }
    }
}

impl LbfgsOptions {
    /// Checks the options for an objective with `dim` unknowns: `gradient_tol` finite and > 0,
    /// `max_iterations` ≥ 1, `memory` ≥ 1, every fixed dof < `dim` and listed once.
    pub fn validate(&self, dim: usize) -> Result<(), Error> {
        check_tol_iter(self.gradient_tol, self.max_iterations)?;
        if self.memory == 0 {
            return Err(Error::InvalidParameter {
                name: "memory",
                value: 0.0,
                allowed: ">= 1",
            });
        }
        check_fixed(&self.fixed, dim)
    }
}

/// A point on the search line: step, energy, directional derivative.
#[derive(Debug, Clone, Copy)]
struct LinePoint {
    alpha: f64,
    f: f64,
    slope: f64,
}

/// Evaluation state shared by the line search.
struct Ctx<'a, O: Objective> {
    obj: &'a O,
    free: &'a [usize],
    /// Start point (full coordinates).
    x0: &'a [f64],
    /// Search direction over the free dofs.
    d: &'a [f64],
    x_trial: Vec<f64>,
    g_full: Vec<f64>,
    /// Gradient over the free dofs at the last evaluated trial point.
    g: Vec<f64>,
    evals: usize,
}

impl<O: Objective> Ctx<'_, O> {
    /// Energy and slope at x0 + α d (None if not finite).
    fn eval(&mut self, alpha: f64) -> Option<LinePoint> {
        self.evals += 1;
        self.x_trial.copy_from_slice(self.x0);
        for (&i, &di) in self.free.iter().zip(self.d) {
            self.x_trial[i] += alpha * di;
        }
        let f = self.obj.gradient(&self.x_trial, &mut self.g_full);
        gather(&self.g_full, self.free, &mut self.g);
        if !(f.is_finite() && all_finite(&self.g)) {
            return None;
        }
        Some(LinePoint {
            alpha,
            f,
            slope: dot(&self.g, self.d),
        })
    }
}

/// Safeguarded cubic interpolation of the minimiser between two line points, kept in the
/// middle 80 % of the interval.
fn cubic_step(a: LinePoint, b: LinePoint) -> f64 {
    let (lo, hi) = if a.alpha < b.alpha {
        (a.alpha, b.alpha)
    } else {
        (b.alpha, a.alpha)
    };
    let h = b.alpha - a.alpha;
    let d1 = a.slope + b.slope - 3.0 * (a.f - b.f) / (a.alpha - b.alpha);
    let disc = d1 * d1 - a.slope * b.slope;
    let mut t = f64::NAN;
    if disc >= 0.0 && h != 0.0 {
        let d2 = h.signum() * disc.sqrt();
        let den = b.slope - a.slope + 2.0 * d2;
        if den != 0.0 {
            t = b.alpha - h * (b.slope + d2 - d1) / den;
        }
    }
    let (l, u) = (lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo));
    if t.is_finite() && t >= l && t <= u {
        t
    } else {
        0.5 * (lo + hi)
    }
}

/// Strong-Wolfe line search (Nocedal–Wright Alg. 3.5/3.6) with the round-off-aware
/// acceptance: a point whose energy differs from f(x0) by no more than F resolves is accepted
/// when ‖g‖₂ decreased. On success `ctx.g` holds the gradient at the returned point.
fn wolfe_search<O: Objective>(
    ctx: &mut Ctx<'_, O>,
    p0: LinePoint,
    gnorm0: f64,
    alpha_init: f64,
    roundoff: bool,
) -> Option<LinePoint> {
    let sufficient = |p: &LinePoint| p.f <= p0.f + ARMIJO_C1 * p.alpha * p0.slope;
    let strong_curv = |p: &LinePoint| p.slope.abs() <= -WOLFE_C2 * p0.slope;
    let roundoff_ok = |p: &LinePoint, g: &[f64]| {
        roundoff && (p.f - p0.f).abs() <= energy_noise(p0.f, p.f) && norm2(g) < gnorm0
    };
    let mut prev = p0;
    let mut alpha = alpha_init;
    let mut bracket: Option<(LinePoint, LinePoint)> = None; // (lo, hi)
    // Bracketing phase.
    let mut first = true;
    while ctx.evals < MAX_LS_EVALS {
        let Some(p) = ctx.eval(alpha) else {
            // Non-finite energy: shrink towards the last good point.
            alpha = prev.alpha + 0.1 * (alpha - prev.alpha);
            if alpha - prev.alpha <= f64::EPSILON * alpha.max(1e-300) {
                return None;
            }
            continue;
        };
        if roundoff_ok(&p, &ctx.g) {
            return Some(p);
        }
        if !sufficient(&p) || (!first && p.f >= prev.f) {
            bracket = Some((prev, p));
            break;
        }
        if strong_curv(&p) {
            return Some(p);
        }
        if p.slope >= 0.0 {
            bracket = Some((p, prev));
            break;
        }
        first = false;
        prev = p;
        alpha *= 4.0;
        if !alpha.is_finite() {
            return None;
        }
    }
    let (mut lo, mut hi) = bracket?;
    // Zoom phase.
    while ctx.evals < MAX_LS_EVALS {
        if (hi.alpha - lo.alpha).abs() <= f64::EPSILON * lo.alpha.abs().max(hi.alpha.abs()) {
            break;
        }
        let a = cubic_step(lo, hi);
        let Some(p) = ctx.eval(a) else {
            // Non-finite energy: a new upper end; f = MAX makes the next trial a bisection
            // (the cubic through it falls outside the safeguarded interval).
            hi = LinePoint {
                alpha: a,
                f: f64::MAX,
                slope: 0.0,
            };
            continue;
        };
        if roundoff_ok(&p, &ctx.g) {
            return Some(p);
        }
        if !sufficient(&p) || p.f >= lo.f {
            hi = p;
        } else {
            if strong_curv(&p) {
                return Some(p);
            }
            if p.slope * (hi.alpha - lo.alpha) >= 0.0 {
                hi = lo;
            }
            lo = p;
        }
    }
    // Out of evaluations: fall back to the best sufficient-decrease point found, if any.
    if lo.alpha > 0.0 && sufficient(&lo) && lo.f < p0.f {
        return ctx.eval(lo.alpha);
    }
    None
}

/// Minimises `obj` from `x` by L-BFGS (two-loop recursion, initial inverse Hessian
/// γ = sᵀy / yᵀy, memory pairs with sᵀy ≤ 0 skipped) and a strong-Wolfe line search; `x`
/// ends at the last accepted iterate, fixed dofs unchanged.
///
/// No Hessian is used (`hessian_values` is never called). When a line search fails the
/// memory is cleared and steepest descent tried; a second failure stops with
/// [`StopReason::LineSearchFailed`]. The report has `factorizations = 0`, no shifts and no
/// eigenvalue estimate.
///
/// Errors only for invalid options or input (wrong length or non-finite `x`).
pub fn lbfgs(
    obj: &impl Objective,
    x: &mut [f64],
    opts: &LbfgsOptions,
) -> Result<SolveReport, Error> {
    lbfgs_impl(obj, x, opts, true)
}

pub(super) fn lbfgs_impl(
    obj: &impl Objective,
    x: &mut [f64],
    opts: &LbfgsOptions,
    roundoff: bool,
) -> Result<SolveReport, Error> {
    let t0 = Instant::now();
    let dim = obj.dim();
    opts.validate(dim)?;
    check_x(x, dim)?;
    let free = free_dofs(&opts.fixed, dim);
    let n = free.len();
    let m = opts.memory;

    let mut g_full = vec![0.0; dim];
    let mut f = obj.gradient(x, &mut g_full);
    let mut g = vec![0.0; n];
    gather(&g_full, &free, &mut g);
    let mut rep = SolveReport {
        converged: false,
        stop: StopReason::MaxIterations,
        iterations: 0,
        gradient_inf: norm_inf(&g),
        energy: f,
        factorizations: 0,
        max_shift: 0.0,
        final_shift: 0.0,
        lowest_eigenvalue: None,
        reused_factor_steps: 0,
        orientation_rejections: 0,
        seconds: 0.0,
    };
    let mut s_hist: Vec<Vec<f64>> = Vec::with_capacity(m);
    let mut y_hist: Vec<Vec<f64>> = Vec::with_capacity(m);
    let mut rho: Vec<f64> = Vec::with_capacity(m);
    let mut d = vec![0.0; n];
    let mut q_alpha = vec![0.0; m];
    let mut x_trial = vec![0.0; dim];
    let mut g_trial_full = vec![0.0; dim];
    let mut g_trial = vec![0.0; n];
    let mut x_prev = vec![0.0; dim];

    let stop = if !f.is_finite() || !rep.gradient_inf.is_finite() {
        StopReason::NonFinite
    } else {
        let mut ginf = rep.gradient_inf;
        let mut restarted = false;
        loop {
            if ginf <= opts.gradient_tol {
                break StopReason::GradientTolerance;
            }
            if rep.iterations >= opts.max_iterations {
                break StopReason::MaxIterations;
            }
            // Two-loop recursion: d = −H_k g.
            d.copy_from_slice(&g);
            let k = s_hist.len();
            for i in (0..k).rev() {
                q_alpha[i] = rho[i] * dot(&s_hist[i], &d);
                let a = q_alpha[i];
                d.iter_mut()
                    .zip(&y_hist[i])
                    .for_each(|(di, yi)| *di -= a * yi);
            }
            let gamma = if k > 0 {
                dot(&s_hist[k - 1], &y_hist[k - 1]) / dot(&y_hist[k - 1], &y_hist[k - 1])
            } else {
                1.0
            };
            d.iter_mut().for_each(|di| *di *= gamma);
            for i in 0..k {
                let b = rho[i] * dot(&y_hist[i], &d);
                let a = q_alpha[i];
                d.iter_mut()
                    .zip(&s_hist[i])
                    .for_each(|(di, si)| *di += (a - b) * si);
            }
            d.iter_mut().for_each(|di| *di = -*di);
            let mut slope = dot(&g, &d);
            if slope.is_nan() || slope >= 0.0 || !all_finite(&d) {
                s_hist.clear();
                y_hist.clear();
                rho.clear();
                d.iter_mut().zip(&g).for_each(|(di, gi)| *di = -gi);
                slope = dot(&g, &d);
            }
            let gnorm = norm2(&g);
            // Without curvature information, a first step of unit length.
            let alpha_init = if s_hist.is_empty() {
                1.0 / gnorm.max(1.0)
            } else {
                1.0
            };
            let p0 = LinePoint {
                alpha: 0.0,
                f,
                slope,
            };
            let mut ctx = Ctx {
                obj,
                free: &free,
                x0: x,
                d: &d,
                x_trial: std::mem::take(&mut x_trial),
                g_full: std::mem::take(&mut g_trial_full),
                g: std::mem::take(&mut g_trial),
                evals: 0,
            };
            let found = wolfe_search(&mut ctx, p0, gnorm, alpha_init, roundoff);
            x_trial = ctx.x_trial;
            g_trial_full = ctx.g_full;
            g_trial = ctx.g;
            let Some(p) = found else {
                if restarted || s_hist.is_empty() {
                    break StopReason::LineSearchFailed;
                }
                restarted = true;
                s_hist.clear();
                y_hist.clear();
                rho.clear();
                continue;
            };
            restarted = false;
            x_prev.copy_from_slice(x);
            x.copy_from_slice(&x_trial);
            // New correction pair over the free dofs.
            let mut s = vec![0.0; n];
            let mut y = vec![0.0; n];
            for (k, &i) in free.iter().enumerate() {
                s[k] = x[i] - x_prev[i];
                y[k] = g_trial[k] - g[k];
            }
            let sy = dot(&s, &y);
            if sy > f64::EPSILON * norm2(&s) * norm2(&y) && sy.is_finite() {
                if s_hist.len() == m {
                    s_hist.remove(0);
                    y_hist.remove(0);
                    rho.remove(0);
                }
                s_hist.push(s);
                y_hist.push(y);
                rho.push(1.0 / sy);
            }
            std::mem::swap(&mut g, &mut g_trial);
            f = p.f;
            ginf = norm_inf(&g);
            rep.iterations += 1;
        }
    };
    rep.stop = stop;
    rep.converged = stop == StopReason::GradientTolerance;
    rep.energy = f;
    rep.gradient_inf = norm_inf(&g);
    rep.seconds = t0.elapsed().as_secs_f64();
    Ok(rep)
}

#[cfg(test)]
mod tests {
    use super::super::test_objectives::{Chain, max_diff, no_site, rosenbrock};
    use super::*;

    fn opts(tol: f64) -> LbfgsOptions {
        LbfgsOptions {
            gradient_tol: tol,
            ..Default::default()
        }
    }

    #[test]
    fn chained_rosenbrock_to_1e_minus_6() {
        let n = 30;
        let obj = rosenbrock(n);
        let mut x = vec![0.0; n];
        let rep = lbfgs(&obj, &mut x, &opts(1e-6)).unwrap();
        eprintln!("lbfgs rosenbrock: {rep:?}");
        assert!(rep.converged, "{rep:?}");
        assert!(rep.gradient_inf <= 1e-6);
        assert_eq!(rep.factorizations, 0);
        assert_eq!(rep.lowest_eigenvalue, None);
        assert!(max_diff(&x, &vec![1.0; n]) <= 1e-5, "{x:?}");
    }

    #[test]
    fn springs_with_one_fixed_dof() {
        let n = 20;
        let obj = Chain::new(n, 0.0, no_site, |_, a: f64, b: f64| {
            let e = b - a - 0.7;
            let g = e + e * e * e;
            let h = 1.0 + 3.0 * e * e;
            (0.5 * e * e + 0.25 * e.powi(4), [-g, g], [h, -h, h])
        });
        let x0: Vec<f64> = (0..n).map(|i| 0.2 + 0.6 * i as f64).collect();
        let mut x = x0.clone();
        let o = LbfgsOptions {
            fixed: vec![0],
            ..opts(1e-9)
        };
        let rep = lbfgs(&obj, &mut x, &o).unwrap();
        eprintln!("lbfgs springs: {rep:?}");
        assert!(rep.converged, "{rep:?}");
        assert_eq!(x[0], x0[0]);
        let exact: Vec<f64> = (0..n).map(|i| x0[0] + 0.7 * i as f64).collect();
        assert!(max_diff(&x, &exact) <= 1e-7);
    }

    #[test]
    fn roundoff_regime_needs_the_gradient_norm_test() {
        // F = 20 + Σ 5e3 e², started 1e-10 off the minimum: F == 20 exactly along the line.
        let n = 5;
        let obj = Chain::new(
            n,
            20.0,
            |_, x: f64| {
                let e = x - 1.0;
                (5e3 * e * e, 1e4 * e, 1e4)
            },
            |_, _, _| (0.0, [0.0; 2], [0.0; 3]),
        );
        let x0: Vec<f64> = (0..n).map(|i| 1.0 + 1e-10 * (1.0 + i as f64)).collect();
        let mut x = x0.clone();
        let rep = lbfgs_impl(&obj, &mut x, &opts(1e-8), false).unwrap();
        eprintln!("lbfgs armijo only: {rep:?}");
        assert_eq!(rep.stop, StopReason::LineSearchFailed);
        assert!(!rep.converged);
        assert_eq!(rep.stop.as_str(), "line_search_failed");
        let mut x = x0.clone();
        let rep = lbfgs(&obj, &mut x, &opts(1e-8)).unwrap();
        eprintln!("lbfgs full: {rep:?}");
        assert!(rep.converged, "{rep:?}");
        assert!(max_diff(&x, &vec![1.0; n]) <= 1e-12);
    }

    #[test]
    fn max_iterations_and_invalid_input() {
        let obj = rosenbrock(6);
        let mut x = vec![-1.2; 6];
        let o = LbfgsOptions {
            max_iterations: 3,
            ..Default::default()
        };
        let rep = lbfgs(&obj, &mut x, &o).unwrap();
        assert!(!rep.converged);
        assert_eq!(rep.stop, StopReason::MaxIterations);
        assert_eq!(rep.iterations, 3);

        let mut x = vec![0.0; 6];
        let err = |o: LbfgsOptions, x: &mut [f64]| lbfgs(&obj, x, &o).unwrap_err();
        assert!(matches!(
            err(opts(0.0), &mut x),
            Error::InvalidParameter {
                name: "gradient_tol",
                ..
            }
        ));
        assert!(matches!(
            err(opts(f64::NAN), &mut x),
            Error::InvalidParameter { .. }
        ));
        assert!(matches!(
            err(
                LbfgsOptions {
                    memory: 0,
                    ..Default::default()
                },
                &mut x
            ),
            Error::InvalidParameter { name: "memory", .. }
        ));
        assert!(matches!(
            err(
                LbfgsOptions {
                    fixed: vec![6],
                    ..Default::default()
                },
                &mut x
            ),
            Error::InvalidInput { .. }
        ));
        assert!(matches!(
            err(opts(1e-8), &mut [0.0; 5]),
            Error::InvalidInput { .. }
        ));
        assert!(matches!(
            err(opts(1e-8), &mut [0.0, 0.0, f64::INFINITY, 0.0, 0.0, 0.0]),
            Error::InvalidInput { .. }
        ));
    }
}
