//! Correctors on the full energy: the points a transition line passes through at fixed p (or
//! fixed $\tilde\gamma_R$), and the seeds its tracing starts from.
//!
//! - First-order points: Newton in $\tilde\gamma_R$ on
//!   $\Delta = \tilde F(\lambda_a) - \tilde F(\lambda_b)$ with the exact slope
//!   $\partial_{\tilde\gamma}\Delta = S(\lambda_a) - S(\lambda_b)$ (envelope theorem),
//!   re-minimising $\lambda_a$, $\lambda_b$ at each step; at fixed $\tilde\gamma_R$ the secant
//!   method in p on the same $\Delta$.
//! - Spinodal points: [`crate::spinodal_point`] at fixed p, the secant method in p at fixed
//!   $\tilde\gamma_R$.
//! - A coexistence is a phase boundary only if no third minimum is lower.

use super::continuation::{LineSolver, Solved, secant};
use super::line::{LineKind, TraceOptions, Window, shape_of};
use crate::material::StrainEnergy;
use crate::minimize::{self, D5, MinimaOptions};
use crate::spinodal::{psi, spinodal_point};
use crate::{Ellipsoid, Error, MinimaReport};
use std::marker::PhantomData;

/// Relative Newton-step tolerance for re-minimising λ on a line: rounding noise in F' allows
/// ~1e-14; 1e-13 is reached reliably, far inside the 1e-10 the phase diagrams need.
const POLISH_TOL: f64 = 1e-13;

/// Equal-energy point of two minima near `la`, `lb` at fixed body `e`, starting from `g`:
/// returns $(\tilde\gamma_R, \lambda_a, \lambda_b)$ with $\tilde F(\lambda_a) = \tilde F(\lambda_b)$,
/// both local minima, or `None` if they merge or one disappears on the way.
///
/// ```
/// use elastocap_shape::{first_order_point, MooneyRivlinEllipsoid};
/// let e = MooneyRivlinEllipsoid { alpha: 0.5, kappa_r: 0.3, ..Default::default() }.ellipsoid();
/// let (g, a, b) = first_order_point(&e, -4.4, 0.6, 1.5, 1e-14).unwrap();
/// let mut on = e;
/// on.gamma_r = g;
/// assert!((on.energy(a) - on.energy(b)).abs() < 1e-12);
/// assert!(a < 1.0 && b > 1.0); // pancake and worm
/// ```
pub fn first_order_point<M: StrainEnergy>(
    e: &Ellipsoid<M>,
    g: f64,
    la: f64,
    lb: f64,
    tol: f64,
) -> Option<(f64, f64, f64)> {
    let mut e = *e;
    let (mut g, mut la, mut lb) = (g, la, lb);
    e.gamma_r = g;
    la = minimize::polish(&e, la, POLISH_TOL)?.0;
    lb = minimize::polish(&e, lb, POLISH_TOL)?.0;
    for _ in 0..60 {
        if (la - lb).abs() < 1e-7 * la {
            return None;
        }
        let (pa, sa) = e.parts(la);
        let (pb, sb) = e.parts(lb);
        let slope = sa - sb;
        let delta = pa - pb + g * slope;
        if slope == 0.0 || !delta.is_finite() {
            return None;
        }
        let mut step = delta / slope;
        // Backtrack: a full step may cross a spinodal, where one of the minima vanishes.
        let mut moved = None;
        for _ in 0..40 {
            e.gamma_r = g - step;
            if let (Some(a), Some(b)) = (
                minimize::polish(&e, la, POLISH_TOL),
                minimize::polish(&e, lb, POLISH_TOL),
            ) {
                moved = Some((a.0, b.0));
                break;
            }
            step *= 0.5;
        }
        let (a, b) = moved?;
        g -= step;
        la = a;
        lb = b;
        if step.abs() <= tol * g.abs().max(1.0) {
            return ((la - lb).abs() >= 1e-7 * la).then_some((g, la, lb));
        }
    }
    None
}

/// All spinodal points of body `e` with $\tilde\gamma_R$ in `gamma` range.
pub(crate) fn spinodal_seeds<M: StrainEnergy>(
    e: &Ellipsoid<M>,
    win: &Window,
    opts: &TraceOptions,
) -> Result<Vec<(f64, f64)>, Error> {
    let mut e0 = *e;
    e0.gamma_r = 0.0;
    let eval = |x: f64, _need: usize| {
        let (f, f1, f2, f3, ..) = psi(&e0, x);
        [0.0, f, f1, f2, f3]
    };
    let nodes: Vec<(f64, D5)> = minimize::grid(&e0, &opts.minima)
        .into_iter()
        .map(|x| (x, eval(x, 4)))
        .collect();
    let mut it = 0;
    let roots = minimize::stationary_points(nodes, &eval, &opts.minima, &mut it)?;
    Ok(roots
        .into_iter()
        .filter_map(|(l, _)| spinodal_point(&e0, l, opts.tol))
        .filter(|&(g, _)| g >= win.gamma_lo() && g <= win.gamma_hi())
        .collect())
}
/// Bisects γ̃ between two grid rows whose global minima differ until one γ̃ has both shapes as
/// local minima; returns that γ̃ and the two stretches (ascending).
pub(crate) fn coexisting<M: StrainEnergy>(
    e: &Ellipsoid<M>,
    gammas: (f64, f64),
    r0: &MinimaReport,
    r1: &MinimaReport,
    opts: &MinimaOptions,
) -> Option<(f64, [f64; 2])> {
    let s0 = r0.global_minimum()?.shape;
    let s1 = r1.global_minimum()?.shape;
    let both = |r: &MinimaReport| {
        let a = r.minima.iter().find(|m| m.shape == s0)?.lambda;
        let b = r.minima.iter().find(|m| m.shape == s1)?.lambda;
        Some(if a < b { [a, b] } else { [b, a] })
    };
    let (mut g0, mut g1) = gammas;
    if let Some(p) = both(r0) {
        return Some((g0, p));
    }
    if let Some(p) = both(r1) {
        return Some((g1, p));
    }
    for _ in 0..40 {
        let gm = 0.5 * (g0 + g1);
        let mut eg = *e;
        eg.gamma_r = gm;
        let r = eg.minima(opts).ok()?;
        if let Some(p) = both(&r) {
            return Some((gm, p));
        }
        match r.global_minimum()?.shape {
            s if s == s0 => g0 = gm,
            s if s == s1 => g1 = gm,
            _ => return None,
        }
    }
    None
}

/// The four correctors of a family `make(p)` in a window: first-order and spinodal points, each
/// at fixed p (for shallow lines) and at fixed $\tilde\gamma_R$ (for steep ones).
pub(crate) struct Correctors<'a, M, F> {
    make: &'a F,
    opts: &'a TraceOptions,
    /// Absolute tolerance in p of the secant solves at fixed $\tilde\gamma_R$.
    xtol: f64,
    body: PhantomData<M>,
}

impl<'a, M: StrainEnergy, F: Fn(f64) -> Ellipsoid<M>> Correctors<'a, M, F> {
    pub(crate) fn new(make: &'a F, win: &Window, opts: &'a TraceOptions) -> Self {
        Correctors {
            make,
            opts,
            xtol: opts.tol * (win.x.1 - win.x.0).abs(),
            body: PhantomData,
        }
    }

    /// No third minimum lower than the coexisting `a`, `b`: a third, lower minimum makes a
    /// coexistence metastable, not a phase boundary.
    fn globally(&self, eg: &Ellipsoid<M>, a: f64, b: f64) -> bool {
        let ea = eg.energy(a);
        let rep = match eg.minima(&self.opts.minima) {
            Ok(r) => r,
            Err(_) => return false,
        };
        !rep.minima.iter().any(|m| {
            m.energy < ea - 1e-12 * ea.abs().max(1.0)
                && (m.lambda - a).abs() > 1e-6 * a
                && (m.lambda - b).abs() > 1e-6 * b
        })
    }

    /// The first-order point at p = `x` from $\tilde\gamma_R$ `g` and the stretches `l`.
    pub(crate) fn first_order(&self, x: f64, g: f64, l: &[f64]) -> Solved {
        let mut e = (self.make)(x);
        let (g, a, b) = first_order_point(&e, g, l[0], l[1], self.opts.tol)?;
        e.gamma_r = g;
        self.globally(&e, a, b).then(|| (g, vec![a, b]))
    }

    /// The first-order point at $\tilde\gamma_R$ = `g`: secant in p from `x0`, `x1` on
    /// $\tilde F(\lambda_a) - \tilde F(\lambda_b)$, both re-minimised at each p.
    pub(crate) fn first_order_at_gamma(&self, g: f64, x1: f64, x0: f64, l: &[f64]) -> Solved {
        let delta = |x: f64, l: &[f64]| -> Solved {
            let mut e = (self.make)(x);
            e.gamma_r = g;
            let a = minimize::polish(&e, l[0], POLISH_TOL)?.0;
            let b = minimize::polish(&e, l[1], POLISH_TOL)?.0;
            ((a - b).abs() >= 1e-7 * a).then(|| (e.energy(a) - e.energy(b), vec![a, b]))
        };
        let (x, l) = secant(&delta, x0, x1, l, self.xtol)?;
        let mut e = (self.make)(x);
        e.gamma_r = g;
        self.globally(&e, l[0], l[1]).then_some((x, l))
    }

    /// The spinodal point at p = `x` from the stretch `l[0]` (its $\tilde\gamma_R$ follows).
    pub(crate) fn spinodal(&self, x: f64, _g: f64, l: &[f64]) -> Solved {
        let (g, l) = spinodal_point(&(self.make)(x), l[0], self.opts.tol)?;
        Some((g, vec![l]))
    }

    /// The spinodal point at $\tilde\gamma_R$ = `g`: secant in p from `x0`, `x1`.
    pub(crate) fn spinodal_at_gamma(&self, g: f64, x1: f64, x0: f64, l: &[f64]) -> Solved {
        let r = |x: f64, l: &[f64]| self.spinodal(x, g, l).map(|(gx, l)| (gx - g, l));
        secant(&r, x0, x1, l, self.xtol)
    }

    /// The kind of a first-order line through p = `x` with stretches `l` (ascending).
    pub(crate) fn first_order_kind(&self, x: f64, l: &[f64]) -> LineKind {
        let l0 = (self.make)(x).lambda0;
        let tol = self.opts.minima.sphere_tol;
        LineKind::FirstOrder {
            low: shape_of(l0, l[0], tol),
            high: shape_of(l0, l[1], tol),
        }
    }
}

/// The first-order correctors of a [`Correctors`] as one line solver.
pub(crate) struct FirstOrder<'c, 'a, M, F>(pub(crate) &'c Correctors<'a, M, F>);

impl<M: StrainEnergy, F: Fn(f64) -> Ellipsoid<M>> LineSolver for FirstOrder<'_, '_, M, F> {
    fn at_x(&self, x: f64, g: f64, l: &[f64]) -> Solved {
        self.0.first_order(x, g, l)
    }
    fn at_gamma(&self, g: f64, x1: f64, x0: f64, l: &[f64]) -> Solved {
        self.0.first_order_at_gamma(g, x1, x0, l)
    }
}

/// The spinodal correctors of a [`Correctors`] as one line solver.
pub(crate) struct Spinodal<'c, 'a, M, F>(pub(crate) &'c Correctors<'a, M, F>);

impl<M: StrainEnergy, F: Fn(f64) -> Ellipsoid<M>> LineSolver for Spinodal<'_, '_, M, F> {
    fn at_x(&self, x: f64, g: f64, l: &[f64]) -> Solved {
        self.0.spinodal(x, g, l)
    }
    fn at_gamma(&self, g: f64, x1: f64, x0: f64, l: &[f64]) -> Solved {
        self.0.spinodal_at_gamma(g, x1, x0, l)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{MooneyRivlin, MooneyRivlinEllipsoid, Shape};

    fn mr(alpha: f64) -> Ellipsoid<MooneyRivlin> {
        MooneyRivlinEllipsoid {
            alpha,
            kappa_r: 0.3,
            ..Default::default()
        }
        .ellipsoid()
    }

    #[test]
    fn first_order_point_has_equal_energies_and_its_slope_is_the_area_jump() {
        let e = mr(0.5);
        let (g, a, b) = first_order_point(&e, -4.4, 0.6, 1.5, 1e-14).unwrap();
        let mut on = e;
        on.gamma_r = g;
        let (ea, eb) = (on.energy(a), on.energy(b));
        assert!((ea - eb).abs() <= 1e-12 * ea.abs(), "{ea} {eb}");
        // Both are minima: F' = 0, F'' > 0.
        for l in [a, b] {
            let d = on.derivatives(l);
            assert!(d[1].abs() < 1e-10 && d[2] > 0.0, "{d:?}");
        }
        // Clausius–Clapeyron at fixed p: moving γ̃ by δ shifts the energy difference by
        // δ (S(a) − S(b)) to first order (envelope theorem).
        let (_, sa) = e.parts(a);
        let (_, sb) = e.parts(b);
        let d = 1e-6;
        on.gamma_r = g + d;
        let (a2, b2) = (
            minimize::polish(&on, a, 1e-14).unwrap().0,
            minimize::polish(&on, b, 1e-14).unwrap().0,
        );
        let jump = on.energy(a2) - on.energy(b2);
        assert!((jump / (d * (sa - sb)) - 1.0).abs() < 1e-4, "{jump}");
    }

    #[test]
    fn coexistence_seed_lies_between_the_rows_with_both_minima() {
        let e = mr(0.5);
        let (g0, g1) = (-4.0, -5.0);
        let at = |g: f64| {
            let mut eg = e;
            eg.gamma_r = g;
            eg.minima(&MinimaOptions::default()).unwrap()
        };
        let (r0, r1) = (at(g0), at(g1));
        let s0 = r0.global_minimum().unwrap().shape;
        let s1 = r1.global_minimum().unwrap().shape;
        assert_ne!(s0, s1);
        let (g, pair) = coexisting(&e, (g0, g1), &r0, &r1, &MinimaOptions::default()).unwrap();
        assert!(g <= g0 && g >= g1 && pair[0] < pair[1]);
        let r = at(g);
        for l in pair {
            assert!(r.minima.iter().any(|m| (m.lambda - l).abs() < 1e-10 * l));
        }
        // The first-order point from this seed lies in the same bracket.
        let (gf, ..) = first_order_point(&e, g, pair[0], pair[1], 1e-14).unwrap();
        assert!(gf < g0 && gf > g1, "{gf}");
    }

    #[test]
    fn spinodal_seeds_are_folds_inside_the_window() {
        let e = mr(0.1);
        let win = Window {
            x: (0.0, 1.0),
            gamma: (-2.0, -6.0),
        };
        let seeds = spinodal_seeds(&e, &win, &TraceOptions::default()).unwrap();
        assert!(!seeds.is_empty());
        for (g, l) in seeds {
            assert!((-6.0..=-2.0).contains(&g));
            let mut at = e;
            at.gamma_r = g;
            let d = at.derivatives(l);
            assert!(d[1].abs() < 1e-10 && d[2].abs() < 1e-9, "{g} {l} {d:?}");
        }
    }

    #[test]
    fn correctors_at_fixed_p_and_at_fixed_gamma_agree() {
        // Solving for γ̃ at p, then for p at that γ̃, returns p (the same curve both ways).
        let make = mr;
        let win = Window {
            x: (0.0, 1.0),
            gamma: (-2.0, -6.0),
        };
        let opts = TraceOptions::default();
        let c = Correctors::new(&make, &win, &opts);
        let (g, l) = c.first_order(0.5, -4.4, &[0.6, 1.5]).unwrap();
        assert_eq!(
            c.first_order_kind(0.5, &l),
            LineKind::FirstOrder {
                low: Shape::Pancake,
                high: Shape::Worm
            }
        );
        let (x, _) = c.first_order_at_gamma(g, 0.51, 0.49, &l).unwrap();
        assert!((x - 0.5).abs() < 1e-10, "{x}");
        let (gs, ls) = c.spinodal(0.1, 0.0, &[0.9]).unwrap();
        let (xs, _) = c.spinodal_at_gamma(gs, 0.11, 0.09, &ls).unwrap();
        assert!((xs - 0.1).abs() < 1e-10, "{xs}");
    }
}
