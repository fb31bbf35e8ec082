//! Curve continuation: a line through a seed, traced both ways by predictor–corrector steps.
//!
//! Steps in p with a secant predictor while the line is shallow, steps in $\tilde\gamma_R$
//! (solving for p by the secant method) where it is steep, adaptive step length in
//! window-normalised units. A step is accepted when the corrector converges near the
//! prediction on the same branch; a half ends where it leaves the window, reaches the
//! window's edge in p, runs out of points, or where no step down to the smallest converges.

use super::line::{LineEnd, LineKind, LinePoint, TraceOptions, TransitionLine, Window};

/// Whether the stretches of a new line point continue those of the last one: each moves by
/// less than 20 %, so a corrector that slid onto another branch (a pancake falling into the
/// sphere) is rejected and the step shortened.
pub(crate) fn same_branch(old: &[f64], new: &[f64]) -> bool {
    old.len() == new.len() && old.iter().zip(new).all(|(&a, &b)| (b / a).ln().abs() < 0.2)
}

/// What a corrector returns: the solved $\tilde\gamma_R$ (or p) and the stretches there.
pub(crate) type Solved = Option<(f64, Vec<f64>)>;

/// The two local solvers of a line.
pub(crate) trait LineSolver {
    /// At fixed p = `x`: $\tilde\gamma_R$ from the guess `g` and the stretches `l`.
    fn at_x(&self, x: f64, g: f64, l: &[f64]) -> Solved;
    /// At fixed $\tilde\gamma_R$ = `g`: p from the guess `x1` and the last point's `x0` (used
    /// where the line is steep).
    fn at_gamma(&self, g: f64, x1: f64, x0: f64, l: &[f64]) -> Solved;
}

/// A pair of closures `(at_x, at_gamma)` is a solver.
impl<A, B> LineSolver for (A, B)
where
    A: Fn(f64, f64, &[f64]) -> Solved,
    B: Fn(f64, f64, f64, &[f64]) -> Solved,
{
    fn at_x(&self, x: f64, g: f64, l: &[f64]) -> Solved {
        (self.0)(x, g, l)
    }
    fn at_gamma(&self, g: f64, x1: f64, x0: f64, l: &[f64]) -> Solved {
        (self.1)(g, x1, x0, l)
    }
}

/// The line of `kind` through `seed` = (p, $\tilde\gamma_R$, stretches), traced both ways,
/// starting along ±`start` (a direction in window-normalised coordinates). `ends[0]` is why
/// the half traced along −`start` ended, `ends[1]` the half along +`start`.
pub(crate) fn continue_curve(
    kind: LineKind,
    seed: (f64, f64, Vec<f64>),
    start: (f64, f64),
    solver: &dyn LineSolver,
    win: &Window,
    opts: &TraceOptions,
) -> TransitionLine {
    let seed = LinePoint {
        x: seed.0,
        gamma_r: seed.1,
        lambdas: seed.2,
    };
    let (forward, forward_end) = trace_half(&seed, (start.0, start.1), solver, win, opts);
    let (mut back, back_end) = trace_half(&seed, (-start.0, -start.1), solver, win, opts);
    back.reverse();
    back.pop(); // the seed, also first of the forward half
    back.extend(forward);
    TransitionLine {
        kind,
        points: back,
        ends: [back_end, forward_end],
    }
}

/// One half of [`continue_curve`]: the points from `seed` (included) along `tangent`, and why
/// it ended.
fn trace_half(
    seed: &LinePoint,
    tangent: (f64, f64),
    solver: &dyn LineSolver,
    win: &Window,
    opts: &TraceOptions,
) -> (Vec<LinePoint>, LineEnd) {
    let (xspan, gspan) = win.spans();
    let (xl, xh) = win.x_range();
    let mut pts = vec![seed.clone()];
    // The latest point, always `pts`'s last.
    let mut last = seed.clone();
    // Unit tangent in window-normalised coordinates.
    let mut tangent = tangent;
    let mut h = opts.max_step;
    while pts.len() < opts.max_points {
        // Secant tangent from the latest earlier point far enough away to be meaningful.
        if let Some(prev) = pts
            .iter()
            .rev()
            .skip(1)
            .find(|p| ((last.x - p.x) / xspan).hypot((last.gamma_r - p.gamma_r) / gspan) > 1e-4)
        {
            let (dx, dg) = (
                (last.x - prev.x) / xspan,
                (last.gamma_r - prev.gamma_r) / gspan,
            );
            let n = dx.hypot(dg);
            tangent = (dx / n, dg / n);
        }
        let steep = tangent.1.abs() > 2.0 * tangent.0.abs();
        let px = last.x + h * tangent.0 * xspan;
        let pg = last.gamma_r + h * tangent.1 * gspan;
        // Clip the step at the window's x edges so lines end on them.
        let at_edge = (last.x == xl && px < xl) || (last.x == xh && px > xh);
        if at_edge {
            return (pts, LineEnd::WindowEdge);
        }
        let px = px.clamp(xl, xh);
        let next = if !steep {
            // The predicted γ̃ can fall outside a thin coexistence band next to a spinodal,
            // where one minimum is missing; the last γ̃ is the safer start then.
            (solver.at_x(px, pg, &last.lambdas))
                .or_else(|| solver.at_x(px, last.gamma_r, &last.lambdas))
                .map(|(g, l)| (px, g, l))
        } else {
            (solver.at_gamma(pg, px, last.x, &last.lambdas)).map(|(x, l)| (x, pg, l))
        };
        match next {
            Some((x, g, l))
                if (x - last.x).abs() / xspan + (g - last.gamma_r).abs() / gspan < 3.0 * h
                    && same_branch(&last.lambdas, &l) =>
            {
                let inside = win.contains(x, g);
                last = LinePoint {
                    x,
                    gamma_r: g,
                    lambdas: l,
                };
                pts.push(last.clone());
                if !inside {
                    return (pts, LineEnd::LeftWindow);
                }
                h = (h * 1.5).min(opts.max_step);
            }
            _ => {
                h *= 0.5;
                if h < opts.min_step {
                    return (pts, LineEnd::Stalled);
                }
            }
        }
    }
    (pts, LineEnd::MaxPoints)
}

/// A residual in one unknown that also returns the stretches it found.
pub(crate) type SolveX1<'a> = &'a dyn Fn(f64, &[f64]) -> Solved;

/// Secant iteration for a root of `r(x)` (which also returns a state) from `x0`, `x1`.
pub(crate) fn secant(
    r: SolveX1,
    x0: f64,
    x1: f64,
    state: &[f64],
    xtol: f64,
) -> Option<(f64, Vec<f64>)> {
    let (mut x0, mut x1) = (x0, x1);
    if x0 == x1 {
        x0 = x1 - 10.0 * xtol.max(f64::EPSILON * x1.abs());
    }
    let (mut r0, mut l) = r(x0, state)?;
    for _ in 0..60 {
        let (r1, l1) = r(x1, &l)?;
        if r1 == 0.0 {
            return Some((x1, l1));
        }
        if r1 == r0 {
            return None;
        }
        let x2 = x1 - r1 * (x1 - x0) / (r1 - r0);
        if (x2 - x1).abs() <= xtol {
            return r(x2, &l1).map(|(_, l2)| (x2, l2));
        }
        x0 = x1;
        r0 = r1;
        x1 = x2;
        l = l1;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    const KIND: LineKind = LineKind::SphereStability;

    fn unit() -> Window {
        Window {
            x: (0.0, 1.0),
            gamma: (0.0, 1.0),
        }
    }

    /// The curve γ̃ = c·p² with exact solvers both ways (the state is a dummy stretch).
    fn parabola(c: f64) -> impl LineSolver {
        (
            move |x: f64, _g: f64, _l: &[f64]| Some((c * x * x, vec![1.0])),
            move |g: f64, _x: f64, _x0: f64, _l: &[f64]| {
                (g >= 0.0).then(|| ((g / c).sqrt(), vec![1.0]))
            },
        )
    }

    #[test]
    fn secant_finds_a_known_root_and_carries_the_state() {
        let r = |x: f64, l: &[f64]| Some((x * x - 2.0, vec![l[0] + 1.0]));
        let (x, l) = secant(&r, 1.0, 2.0, &[0.0], 1e-14).unwrap();
        assert!((x - 2f64.sqrt()).abs() < 1e-14, "{x}");
        assert!(l[0] > 3.0); // one evaluation per iterate
        // A flat residual has no secant step.
        let flat = |_: f64, l: &[f64]| Some((1.0, l.to_vec()));
        assert!(secant(&flat, 0.0, 1.0, &[0.0], 1e-12).is_none());
    }

    #[test]
    fn a_shallow_curve_is_traced_edge_to_edge_on_the_curve() {
        let s = parabola(1.0);
        let opts = TraceOptions::default();
        let l = continue_curve(KIND, (0.5, 0.25, vec![1.0]), (1.0, 0.0), &s, &unit(), &opts);
        assert_eq!(l.ends, [LineEnd::WindowEdge, LineEnd::WindowEdge]);
        let (first, last) = (&l.points[0], &l.points[l.points.len() - 1]);
        assert_eq!((first.x, last.x), (0.0, 1.0));
        for w in l.points.windows(2) {
            assert!(w[1].x > w[0].x);
            // Steps at most max_step (window units, plus the corrector's move) apart.
            let d = (w[1].x - w[0].x) + (w[1].gamma_r - w[0].gamma_r).abs();
            assert!(d < 3.0 * opts.max_step, "{d}");
        }
        for p in &l.points {
            assert!((p.gamma_r - p.x * p.x).abs() < 1e-15);
        }
    }

    #[test]
    fn a_steep_curve_leaves_the_window_through_its_top() {
        // γ̃ = 16p² leaves the unit window at p = 1/4; the last point is the first outside.
        let s = parabola(16.0);
        let opts = TraceOptions::default();
        // Start along the curve's tangent (1, 32p) = (1, 6.4).
        let n = 6.4f64.hypot(1.0);
        let l = continue_curve(
            KIND,
            (0.2, 0.64, vec![1.0]),
            (1.0 / n, 6.4 / n),
            &s,
            &unit(),
            &opts,
        );
        assert_eq!(l.ends, [LineEnd::WindowEdge, LineEnd::LeftWindow]);
        let n = l.points.len();
        assert!(l.points[n - 1].gamma_r > 1.0 && l.points[n - 2].gamma_r <= 1.0);
        for p in &l.points {
            assert!((p.gamma_r - 16.0 * p.x * p.x).abs() < 1e-13 * p.gamma_r.max(1.0));
        }
    }

    #[test]
    fn a_corrector_that_fails_ends_the_line_as_stalled() {
        let at_x = |x: f64, _g: f64, _l: &[f64]| (x <= 0.7).then(|| (0.5, vec![1.0]));
        let at_gamma = |_g: f64, _x: f64, _x0: f64, _l: &[f64]| None;
        let s = (at_x, at_gamma);
        let opts = TraceOptions::default();
        let l = continue_curve(KIND, (0.5, 0.5, vec![1.0]), (1.0, 0.0), &s, &unit(), &opts);
        assert_eq!(l.ends, [LineEnd::WindowEdge, LineEnd::Stalled]);
        let end = l.points[l.points.len() - 1].x;
        // Halving from max_step down to min_step: ends within min_step of the failure.
        assert!(end <= 0.7 && end > 0.7 - 2.0 * opts.min_step, "{end}");
        // A branch jump (the stretch moving by 30 %) is rejected the same way.
        let jump = |x: f64, _g: f64, _l: &[f64]| Some((0.5, vec![if x > 0.6 { 1.3 } else { 1.0 }]));
        let s = (jump, at_gamma);
        let l = continue_curve(KIND, (0.5, 0.5, vec![1.0]), (1.0, 0.0), &s, &unit(), &opts);
        assert_eq!(l.ends[1], LineEnd::Stalled);
        assert!(l.points.iter().all(|p| p.x <= 0.6));
    }

    #[test]
    fn the_point_cap_ends_both_halves() {
        let s = parabola(1.0);
        let opts = TraceOptions {
            max_points: 5,
            ..Default::default()
        };
        let l = continue_curve(KIND, (0.5, 0.25, vec![1.0]), (1.0, 0.0), &s, &unit(), &opts);
        assert_eq!(l.ends, [LineEnd::MaxPoints, LineEnd::MaxPoints]);
        // Five points each way, sharing the seed.
        assert_eq!(l.points.len(), 9);
        assert_eq!(l.points[4].x, 0.5);
    }
}
