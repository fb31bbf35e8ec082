//! Phase diagrams in a plane (p, $\tilde\gamma_R$), and their transition lines as curves.
//!
//! `p` is any parameter of the body, set by a closure `make(p) -> Ellipsoid` ($\tilde\alpha$,
//! $\tilde\kappa_R$, $\lambda_0$, $\beta$, ...). The energy is linear in $\tilde\gamma_R$,
//! $\tilde F = P(\lambda) + \tilde\gamma_R S(\lambda)$, which every routine here uses:
//!
//! - [`phase_grid`]: the global minimum's shape on a grid; the derivatives of $P$ and $S$ at the
//!   search nodes are computed once per column and reused for every $\tilde\gamma_R$ (rayon over
//!   columns).
//! - First-order lines (two minima of equal energy): at fixed p, Newton in $\tilde\gamma_R$ on
//!   $\Delta = \tilde F(\lambda_a) - \tilde F(\lambda_b)$ with the exact slope
//!   $\partial_{\tilde\gamma}\Delta = S(\lambda_a) - S(\lambda_b)$ (envelope theorem), re-minimising
//!   $\lambda_a$, $\lambda_b$ at each step.
//! - Spinodals ($\tilde F' = \tilde F'' = 0$): eliminating $\tilde\gamma_R = -P'/S'$ leaves one
//!   equation $\psi(\lambda) = P''S' - P'S'' = 0$, solved by Newton with the exact $\psi'$.
//! - The sphere's own stability limit ($\lambda_0 = 1$): $A_2 = 0$, i.e.
//!   $\tilde\gamma_R = -P_2/S_2$, exact at each p.
//!
//! Lines are traced by continuation from seeds found on a coarse grid: steps in p with a
//! secant predictor while the line is shallow, steps in $\tilde\gamma_R$ (solving for p by the
//! secant method) where it is steep, adaptive step length. They end where the two minima merge
//! (the critical point), where a third minimum becomes lower (a triple point), or at the edge.
//! Next to the critical point ($\lambda_0 = 1$) the full-energy correctors lose the band (it
//! narrows like $\Delta p^2$); lines ending there are continued on the regularised Landau-series
//! systems (sphere coexistence $G = G' = 0$, folds $H = H' = 0$, the pancake–worm pair in the
//! order parameter $q = d^2$) to within [`NEAR_CRITICAL_GAP`] of the window, and end at the
//! critical point itself.

use crate::material::StrainEnergy;
use crate::minimize::{self, D5, MinimaOptions, Shape};
use crate::tps::Tps;
use crate::{Ellipsoid, Error};
#[cfg(feature = "parallel")]
use rayon::prelude::*;

/// Relative Newton-step tolerance for re-minimising λ on a line: rounding noise in F' allows
/// ~1e-14; 1e-13 is reached reliably, far inside the 1e-10 the contract asks.
const POLISH_TOL: f64 = 1e-13;

/// The global state at one point of a phase diagram.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Phase {
    /// The global minimum is of this shape.
    Minimum(Shape),
    /// The energy decreases to the end of the search interval (lower than any minimum).
    Runaway,
    /// No minimum and no runaway (does not happen for valid bodies; kept for completeness).
    Undetermined,
}

/// A phase diagram on a grid: `phases[iy * xs.len() + ix]` at `(xs[ix], gammas[iy])`.
#[derive(Clone, Debug, PartialEq)]
pub struct PhaseGrid {
    /// Parameter values p.
    pub xs: Vec<f64>,
    /// $\tilde\gamma_R$ values.
    pub gammas: Vec<f64>,
    /// The global phase, row-major from the first $\tilde\gamma_R$.
    pub phases: Vec<Phase>,
    /// Number of local minima at each point (metastability).
    pub minima_count: Vec<u8>,
}

fn parts5<M: StrainEnergy>(e: &Ellipsoid<M>, x: f64) -> (D5, D5) {
    let (p, s) = e.parts(Tps::<5>::variable(x));
    (minimize::d5_from(p.c), minimize::d5_from(s.c))
}

/// The body at one γ̃, as a series in λ (`P + γ̃ S`).
struct AtGamma<M> {
    e: Ellipsoid<M>,
    g: f64,
}

impl<M: StrainEnergy> minimize::Series for AtGamma<M> {
    fn coeffs<const N: usize>(&self, x: f64) -> [f64; N] {
        let (p, s) = self.e.parts(Tps::<N>::variable(x));
        let mut c = p.c;
        for (ck, sk) in c.iter_mut().zip(s.c) {
            *ck += self.g * sk;
        }
        c
    }
}

fn combine(p: &D5, s: &D5, g: f64) -> D5 {
    let mut d = [0.0; 5];
    for k in 0..5 {
        d[k] = p[k] + g * s[k];
    }
    d
}

/// The minima report for every $\tilde\gamma_R$ in `gammas` at one body `e` (its own
/// $\tilde\gamma_R$ ignored), reusing the node derivatives.
pub fn minima_along_gamma<M: StrainEnergy>(
    e: &Ellipsoid<M>,
    gammas: &[f64],
    opts: &MinimaOptions,
) -> Result<Vec<crate::MinimaReport>, Error> {
    opts.validate()?;
    let mut e0 = *e;
    e0.gamma_r = 0.0;
    e0.validate()?;
    minimize::check_domain(&e0, opts)?;
    for &g in gammas {
        crate::material::check_range("gamma_r", g, f64::MIN, f64::MAX, "finite gamma_r")?;
    }
    let nodes: Vec<(f64, D5, D5)> = minimize::grid(&e0, opts)
        .into_iter()
        .map(|x| {
            let (p, s) = parts5(&e0, x);
            (x, p, s)
        })
        .collect();
    gammas
        .iter()
        .map(|&g| {
            let body = AtGamma { e: e0, g };
            let eval = |x: f64, need: usize| minimize::upto(&body, x, need);
            let pts: Vec<(f64, D5)> = nodes
                .iter()
                .map(|(x, p, s)| (*x, combine(p, s, g)))
                .collect();
            let ends = (pts[0].1, pts[pts.len() - 1].1);
            let mut it = 0;
            let roots = minimize::stationary_points(pts, &eval, opts, &mut it)?;
            Ok(minimize::report(&roots, e0.lambda0, ends, opts, it))
        })
        .collect()
}

fn phase_of(
    rep: &crate::MinimaReport,
    e: &Ellipsoid<impl StrainEnergy>,
    lo: f64,
    hi: f64,
) -> Phase {
    let best = rep.global_minimum().map(|m| m.energy);
    let runaway = |l: f64| best.is_none_or(|b| e.energy(l) < b);
    if (rep.runaway_low && runaway(lo)) || (rep.runaway_high && runaway(hi)) {
        return Phase::Runaway;
    }
    match rep.global_minimum() {
        Some(m) => Phase::Minimum(m.shape),
        None => Phase::Undetermined,
    }
}

/// The global phase on the grid `xs` × `gammas` (see the module docs); parallel over columns.
///
/// ```
/// use elastocap_shape::{phase_grid, Ellipsoid, MooneyRivlin, MinimaOptions, Phase, Shape};
/// let make = |a| Ellipsoid { material: MooneyRivlin { alpha: a }, kappa_r: 0.3, gamma_r: 0.0, lambda0: 1.0 };
/// let g = phase_grid(make, &[0.1, 0.9], &[-1.0, -4.0], &MinimaOptions::default()).unwrap();
/// assert_eq!(g.phases[0], Phase::Minimum(Shape::Sphere));
/// assert_eq!(g.phases[2], Phase::Minimum(Shape::Pancake)); // α̃ = 0.1, γ̃ = −4
/// ```
pub fn phase_grid<M: StrainEnergy>(
    make: impl Fn(f64) -> Ellipsoid<M> + Sync,
    xs: &[f64],
    gammas: &[f64],
    opts: &MinimaOptions,
) -> Result<PhaseGrid, Error> {
    let column = |&x: &f64| -> Result<Vec<(Phase, u8)>, Error> {
        let e = make(x);
        let reps = minima_along_gamma(&e, gammas, opts)?;
        let grid = minimize::grid(&e, opts);
        let (lo, hi) = (grid[0], grid[grid.len() - 1]);
        Ok(reps
            .iter()
            .zip(gammas)
            .map(|(r, &g)| {
                let mut eg = e;
                eg.gamma_r = g;
                (phase_of(r, &eg, lo, hi), r.minima.len().min(255) as u8)
            })
            .collect())
    };
    // Columns are independent; with the `parallel` feature (default) rayon spreads them over
    // the cores.
    #[cfg(feature = "parallel")]
    let cols: Vec<_> = xs.par_iter().map(column).collect();
    #[cfg(not(feature = "parallel"))]
    let cols: Vec<_> = xs.iter().map(column).collect();
    let mut phases = vec![Phase::Undetermined; xs.len() * gammas.len()];
    let mut count = vec![0u8; xs.len() * gammas.len()];
    for (ix, col) in cols.into_iter().enumerate() {
        for (iy, (p, c)) in col?.into_iter().enumerate() {
            phases[iy * xs.len() + ix] = p;
            count[iy * xs.len() + ix] = c;
        }
    }
    Ok(PhaseGrid {
        xs: xs.to_vec(),
        gammas: gammas.to_vec(),
        phases,
        minima_count: count,
    })
}

/// What a transition line separates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineKind {
    /// Two minima of equal, globally lowest energy (`low` at the smaller λ).
    FirstOrder {
        /// Shape of the minimum at smaller λ.
        low: Shape,
        /// Shape of the minimum at larger λ.
        high: Shape,
    },
    /// A minimum of this shape merges with a maximum and disappears.
    Spinodal {
        /// The shape of the vanishing minimum.
        lost: Shape,
    },
    /// The sphere's linear stability limit $A_2 = 0$ ($\lambda_0 = 1$ only).
    SphereStability,
}

/// One point on a transition line.
#[derive(Clone, Debug, PartialEq)]
pub struct LinePoint {
    /// Parameter p.
    pub x: f64,
    /// $\tilde\gamma_R$ on the line.
    pub gamma_r: f64,
    /// The stretches involved (two for first-order lines, one for spinodals).
    pub lambdas: Vec<f64>,
}

/// A transition line: ordered points along the curve.
#[derive(Clone, Debug, PartialEq)]
pub struct TransitionLine {
    /// What it separates.
    pub kind: LineKind,
    /// Points, ordered along the line.
    pub points: Vec<LinePoint>,
}

/// Settings of the line tracer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceOptions {
    /// Largest step along the line, as a fraction of the plot window's extent (the knob that
    /// sets how finely the curve is resolved).
    pub max_step: f64,
    /// Smallest step before a line is declared ended (fraction of the window).
    pub min_step: f64,
    /// Relative tolerance of the corrector in $\tilde\gamma_R$ (and in p when solving for p).
    pub tol: f64,
    /// Cap on points per line.
    pub max_points: usize,
    /// Seed grid: columns × rows of the coarse phase grid.
    pub seeds: (usize, usize),
    /// Minimiser settings (for seeds and the triple-point check).
    pub minima: MinimaOptions,
}

impl Default for TraceOptions {
    fn default() -> Self {
        TraceOptions {
            max_step: 0.01,
            min_step: 1e-6,
            tol: 1e-13,
            max_points: 4000,
            seeds: (12, 60),
            minima: MinimaOptions::default(),
        }
    }
}

/// The plot window: p in `x`, $\tilde\gamma_R$ in `gamma`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Window {
    /// Range of p.
    pub x: (f64, f64),
    /// Range of $\tilde\gamma_R$ (either order).
    pub gamma: (f64, f64),
}

impl Window {
    fn gamma_lo(&self) -> f64 {
        self.gamma.0.min(self.gamma.1)
    }
    fn gamma_hi(&self) -> f64 {
        self.gamma.0.max(self.gamma.1)
    }
    fn contains(&self, x: f64, g: f64) -> bool {
        let (xl, xh) = (self.x.0.min(self.x.1), self.x.0.max(self.x.1));
        x >= xl && x <= xh && g >= self.gamma_lo() && g <= self.gamma_hi()
    }
}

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

pub(crate) fn psi(e: &Ellipsoid<impl StrainEnergy>, x: f64) -> (f64, f64, f64, f64, f64, f64) {
    let (p, s) = e.parts(Tps::<6>::variable(x));
    let d = |t: &Tps<6>, k: usize| t.derivative(k);
    let (p1, p2, p3, p4, p5) = (d(&p, 1), d(&p, 2), d(&p, 3), d(&p, 4), d(&p, 5));
    let (s1, s2, s3, s4, s5) = (d(&s, 1), d(&s, 2), d(&s, 3), d(&s, 4), d(&s, 5));
    let f = p2 * s1 - p1 * s2;
    let f1 = p3 * s1 - p1 * s3;
    let f2 = p4 * s1 + p3 * s2 - p2 * s3 - p1 * s4;
    let f3 = p5 * s1 + 2.0 * p4 * s2 - 2.0 * p2 * s4 - p1 * s5;
    (f, f1, f2, f3, -p1 / s1, s1)
}

/// Spinodal point near `l` at fixed body `e`: $(\tilde\gamma_R, \lambda)$ with
/// $\tilde F' = \tilde F'' = 0$ (a minimum merging with a maximum).
///
/// ```
/// use elastocap_shape::{spinodal_point, MooneyRivlinEllipsoid};
/// let e = MooneyRivlinEllipsoid { alpha: 0.1, kappa_r: 0.3, ..Default::default() }.ellipsoid();
/// let (g, l) = spinodal_point(&e, 0.9, 1e-14).unwrap();
/// let mut at = e;
/// at.gamma_r = g;
/// let d = at.derivatives(l);
/// assert!(d[1].abs() < 1e-11 && d[2].abs() < 1e-10);
/// ```
pub fn spinodal_point<M: StrainEnergy>(e: &Ellipsoid<M>, l: f64, tol: f64) -> Option<(f64, f64)> {
    let mut x = l;
    for _ in 0..60 {
        let (f, f1, ..) = psi(e, x);
        if !(f.is_finite() && f1.is_finite()) || f1 == 0.0 {
            return None;
        }
        let step = (f / f1).clamp(-0.2 * x, 0.2 * x);
        x -= step;
        if step.abs() <= tol * x {
            let (_, _, _, _, g, s1) = psi(e, x);
            // At λ₀λ = 1 the area is stationary and γ̃ = −P'/S' is 0/0: not a fold.
            return (s1.abs() > 1e-10 && g.is_finite()).then_some((g, x));
        }
    }
    None
}

/// All spinodal points of body `e` with $\tilde\gamma_R$ in `gamma` range.
fn spinodal_seeds<M: StrainEnergy>(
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

/// Shape class of a stretch.
fn shape_of(lambda0: f64, l: f64, tol: f64) -> Shape {
    let s = lambda0 * l;
    if (s - 1.0).abs() <= tol {
        Shape::Sphere
    } else if s > 1.0 {
        Shape::Worm
    } else {
        Shape::Pancake
    }
}

/// Continuation of a curve given by a local solver `solve(x, gamma_guess, state)` at fixed x,
/// from `seed`, both ways. `state` carries the stretches.
/// Whether the stretches of a new line point continue those of the last one: each moves by
/// less than 20 %, so a corrector that slid onto another branch (a pancake falling into the
/// sphere) is rejected and the step shortened.
fn same_branch(old: &[f64], new: &[f64]) -> bool {
    old.len() == new.len() && old.iter().zip(new).all(|(&a, &b)| (b / a).ln().abs() < 0.2)
}

/// `solve_g(g, x_guess, x_prev, state)` solves at fixed γ̃ for x (used where the line is steep).
type SolveX<'a> = &'a dyn Fn(f64, f64, &[f64]) -> Option<(f64, Vec<f64>)>;
type SolveG<'a> = &'a dyn Fn(f64, f64, f64, &[f64]) -> Option<(f64, Vec<f64>)>;

fn continue_curve(
    seed: (f64, f64, Vec<f64>),
    start: (f64, f64),
    solve: SolveX,
    solve_g: SolveG,
    win: &Window,
    opts: &TraceOptions,
) -> Vec<LinePoint> {
    let xspan = (win.x.1 - win.x.0).abs();
    let gspan = (win.gamma.1 - win.gamma.0).abs();
    let mut halves: Vec<Vec<LinePoint>> = Vec::new();
    for dir in [1.0, -1.0] {
        let mut pts = vec![LinePoint {
            x: seed.0,
            gamma_r: seed.1,
            lambdas: seed.2.clone(),
        }];
        // Unit tangent in window-normalised coordinates; start along ±`start`.
        let mut tangent = (dir * start.0, dir * start.1);
        let mut h = opts.max_step;
        while pts.len() < opts.max_points {
            let last = pts.last().expect("seeded").clone();
            // Secant tangent from the latest earlier point far enough away to be meaningful.
            if let Some(prev) =
                pts.iter().rev().skip(1).find(|p| {
                    ((last.x - p.x) / xspan).hypot((last.gamma_r - p.gamma_r) / gspan) > 1e-4
                })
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
            let (xl, xh) = (win.x.0.min(win.x.1), win.x.0.max(win.x.1));
            let at_edge = (last.x == xl && px < xl) || (last.x == xh && px > xh);
            if at_edge {
                break;
            }
            let px = px.clamp(xl, xh);
            let next = if !steep {
                // The predicted γ̃ can fall outside a thin coexistence band next to a spinodal,
                // where one minimum is missing; the last γ̃ is the safer start then.
                solve(px, pg, &last.lambdas)
                    .or_else(|| solve(px, last.gamma_r, &last.lambdas))
                    .map(|(g, l)| (px, g, l))
            } else {
                solve_g(pg, px, last.x, &last.lambdas).map(|(x, l)| (x, pg, l))
            };
            match next {
                Some((x, g, l))
                    if (x - last.x).abs() / xspan + (g - last.gamma_r).abs() / gspan < 3.0 * h
                        && same_branch(&last.lambdas, &l) =>
                {
                    let inside = win.contains(x, g);
                    pts.push(LinePoint {
                        x,
                        gamma_r: g,
                        lambdas: l,
                    });
                    if !inside {
                        break;
                    }
                    h = (h * 1.5).min(opts.max_step);
                }
                _ => {
                    h *= 0.5;
                    if h < opts.min_step {
                        break;
                    }
                }
            }
        }
        halves.push(pts);
    }
    let mut back = halves.pop().expect("two halves");
    back.reverse();
    back.pop(); // the seed, also first of the forward half
    back.extend(halves.pop().expect("two halves"));
    back
}

/// A residual in one unknown that also returns the stretches it found.
type SolveX1<'a> = &'a dyn Fn(f64, &[f64]) -> Option<(f64, Vec<f64>)>;

/// Secant iteration for a root of `r(x)` (which also returns a state) from `x0`, `x1`.
fn secant(r: SolveX1, x0: f64, x1: f64, state: &[f64], xtol: f64) -> Option<(f64, Vec<f64>)> {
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

/// Bisects γ̃ between two grid rows whose global minima differ until one γ̃ has both shapes as
/// local minima; returns that γ̃ and the two stretches (ascending).
fn coexisting<M: StrainEnergy>(
    e: &Ellipsoid<M>,
    gammas: (f64, f64),
    r0: &crate::MinimaReport,
    r1: &crate::MinimaReport,
    opts: &MinimaOptions,
) -> Option<(f64, [f64; 2])> {
    let s0 = r0.global_minimum()?.shape;
    let s1 = r1.global_minimum()?.shape;
    let both = |r: &crate::MinimaReport| {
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

fn near_existing(lines: &[TransitionLine], kind: LineKind, x: f64, g: f64, win: &Window) -> bool {
    let (xs, gs) = ((win.x.1 - win.x.0).abs(), (win.gamma.1 - win.gamma.0).abs());
    lines.iter().filter(|l| l.kind == kind).any(|l| {
        l.points.windows(2).any(|w| {
            // Distance from (x, g) to the segment, in window units.
            let (ax, ag) = (w[0].x / xs, w[0].gamma_r / gs);
            let (bx, bg) = (w[1].x / xs, w[1].gamma_r / gs);
            let (px, pg) = (x / xs, g / gs);
            let (dx, dg) = (bx - ax, bg - ag);
            let len2 = dx * dx + dg * dg;
            let t = if len2 > 0.0 {
                (((px - ax) * dx + (pg - ag) * dg) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            ((ax + t * dx - px).powi(2) + (ag + t * dg - pg).powi(2)).sqrt() < 1e-3
        })
    })
}

/// All transition lines of the family `make(p)` in the window: first-order lines, spinodals
/// and (for $\lambda_0 = 1$) the sphere's stability limit, each as a traced curve.
///
/// Lines are seeded where a coarse grid (`opts.seeds`) changes phase, at the spinodal roots of
/// each grid column, and (for $\lambda_0 = 1$ with the critical point inside the window) from the
/// near-critical series next to the critical point, so that the five lines meeting there are
/// found even when they hug the window edge; such a line is traced on the series alone where
/// the full energy's corrector cannot resolve its small order parameter ($|\epsilon| \lesssim
/// 10^{-2}$) all the way to the edge.
///
/// ```no_run
/// use elastocap_shape::{transition_lines, Ellipsoid, MooneyRivlin, TraceOptions, Window};
/// let make = |a| Ellipsoid { material: MooneyRivlin { alpha: a }, kappa_r: 0.3, gamma_r: 0.0, lambda0: 1.0 };
/// let win = Window { x: (0.0, 1.0), gamma: (-2.0, -6.0) };
/// let lines = transition_lines(make, &win, &TraceOptions::default()).unwrap();
/// assert!(lines.len() >= 3);
/// ```
pub fn transition_lines<M: StrainEnergy>(
    make: impl Fn(f64) -> Ellipsoid<M> + Sync,
    win: &Window,
    opts: &TraceOptions,
) -> Result<Vec<TransitionLine>, Error> {
    let mut lines: Vec<TransitionLine> = Vec::new();
    let (nx, ny) = opts.seeds;
    let xs: Vec<f64> = (0..nx)
        .map(|i| win.x.0 + (win.x.1 - win.x.0) * (i as f64 + 0.5) / nx as f64)
        .collect();
    let gs: Vec<f64> = (0..ny)
        .map(|i| win.gamma_lo() + (win.gamma_hi() - win.gamma_lo()) * i as f64 / (ny - 1) as f64)
        .collect();
    let sph_tol = opts.minima.sphere_tol;

    // Sphere stability: exact A₂ = 0 at every x (λ₀ = 1 only).
    if make(win.x.0).lambda0 == 1.0 {
        let n = (1.0 / opts.max_step).ceil() as usize;
        let pts: Vec<LinePoint> = (0..=n)
            .filter_map(|i| {
                let x = win.x.0 + (win.x.1 - win.x.0) * i as f64 / n as f64;
                let e = make(x);
                let (p, s) = e.parts(Tps::<3>::variable(1.0));
                let g = -p.c[2] / s.c[2];
                win.contains(x, g).then(|| LinePoint {
                    x,
                    gamma_r: g,
                    lambdas: vec![1.0],
                })
            })
            .collect();
        if !pts.is_empty() {
            lines.push(TransitionLine {
                kind: LineKind::SphereStability,
                points: pts,
            });
        }
    }

    let xtol = opts.tol * (win.x.1 - win.x.0).abs();
    let (xspan, gspan) = ((win.x.1 - win.x.0).abs(), (win.gamma.1 - win.gamma.0).abs());
    // A third, lower minimum makes a coexistence metastable: not a phase boundary.
    let globally = |eg: &Ellipsoid<M>, a: f64, b: f64| -> bool {
        let ea = eg.energy(a);
        let rep = match eg.minima(&opts.minima) {
            Ok(r) => r,
            Err(_) => return false,
        };
        !rep.minima.iter().any(|m| {
            m.energy < ea - 1e-12 * ea.abs().max(1.0)
                && (m.lambda - a).abs() > 1e-6 * a
                && (m.lambda - b).abs() > 1e-6 * b
        })
    };
    let solve_fo = |x: f64, g: f64, l: &[f64]| -> Option<(f64, Vec<f64>)> {
        let mut e = make(x);
        let (g, a, b) = first_order_point(&e, g, l[0], l[1], opts.tol)?;
        e.gamma_r = g;
        globally(&e, a, b).then(|| (g, vec![a, b]))
    };
    // At fixed γ̃: secant in x on F(λ_a) − F(λ_b), both re-minimised at each x.
    let mk = &make;
    let delta_at = |g: f64| {
        move |x: f64, l: &[f64]| -> Option<(f64, Vec<f64>)> {
            let mut e = mk(x);
            e.gamma_r = g;
            let a = minimize::polish(&e, l[0], POLISH_TOL)?.0;
            let b = minimize::polish(&e, l[1], POLISH_TOL)?.0;
            ((a - b).abs() >= 1e-7 * a).then(|| (e.energy(a) - e.energy(b), vec![a, b]))
        }
    };
    let solve_fo_g = |g: f64, x1: f64, x0: f64, l: &[f64]| -> Option<(f64, Vec<f64>)> {
        let (x, l) = secant(&delta_at(g), x0, x1, l, xtol)?;
        let mut e = make(x);
        e.gamma_r = g;
        globally(&e, l[0], l[1]).then_some((x, l))
    };
    let kind_of = |x: f64, l: &[f64]| {
        let l0 = make(x).lambda0;
        LineKind::FirstOrder {
            low: shape_of(l0, l[0], sph_tol),
            high: shape_of(l0, l[1], sph_tol),
        }
    };
    let grid = phase_grid(&make, &xs, &gs, &opts.minima)?;
    let reps: Vec<Vec<crate::MinimaReport>> = xs
        .iter()
        .map(|&x| minima_along_gamma(&make(x), &gs, &opts.minima))
        .collect::<Result<_, _>>()?;
    let phase = |ix: usize, iy: usize| grid.phases[iy * nx + ix];
    let ordered = |m0: f64, m1: f64| if m0 < m1 { [m0, m1] } else { [m1, m0] };
    let _ = ordered;
    // Seeds along γ̃ (columns), then along x (rows) for lines too steep to cross a column.
    for ix in 0..nx {
        for iy in 0..ny - 1 {
            let (p0, p1) = (phase(ix, iy), phase(ix, iy + 1));
            let (Phase::Minimum(_), Phase::Minimum(_)) = (p0, p1) else {
                continue;
            };
            if p0 == p1 {
                continue;
            }
            let Some((g0, pair)) = coexisting(
                &make(xs[ix]),
                (gs[iy], gs[iy + 1]),
                &reps[ix][iy],
                &reps[ix][iy + 1],
                &opts.minima,
            ) else {
                continue;
            };
            let Some((g, l)) = solve_fo(xs[ix], g0, &pair) else {
                continue;
            };
            let kind = kind_of(xs[ix], &l);
            if near_existing(&lines, kind, xs[ix], g, win) {
                continue;
            }
            let points = continue_curve(
                (xs[ix], g, l),
                (1.0, 0.0),
                &solve_fo,
                &solve_fo_g,
                win,
                opts,
            );
            lines.push(TransitionLine { kind, points });
        }
    }
    for iy in 0..ny {
        for ix in 0..nx - 1 {
            let (p0, p1) = (phase(ix, iy), phase(ix + 1, iy));
            let (Phase::Minimum(_), Phase::Minimum(_)) = (p0, p1) else {
                continue;
            };
            if p0 == p1 {
                continue;
            }
            let m0 = reps[ix][iy].global_minimum().expect("a minimum phase");
            let m1 = reps[ix + 1][iy].global_minimum().expect("a minimum phase");
            let Some((x, l)) =
                solve_fo_g(gs[iy], xs[ix + 1], xs[ix], &ordered(m0.lambda, m1.lambda))
            else {
                continue;
            };
            let kind = kind_of(x, &l);
            if near_existing(&lines, kind, x, gs[iy], win) {
                continue;
            }
            let points = continue_curve(
                (x, gs[iy], l),
                (0.0, 1.0),
                &solve_fo,
                &solve_fo_g,
                win,
                opts,
            );
            lines.push(TransitionLine { kind, points });
        }
    }

    // Spinodals, seeded from all roots of ψ in each seed column.
    let solve_sp = |x: f64, _g: f64, l: &[f64]| -> Option<(f64, Vec<f64>)> {
        let (g, l) = spinodal_point(&make(x), l[0], opts.tol)?;
        Some((g, vec![l]))
    };
    let solve_sp_g = |g: f64, x1: f64, x0: f64, l: &[f64]| -> Option<(f64, Vec<f64>)> {
        let r = |x: f64, l: &[f64]| solve_sp(x, g, l).map(|(gx, l)| (gx - g, l));
        secant(&r, x0, x1, l, xtol)
    };
    for &x in &xs {
        let e = make(x);
        for (g, l) in spinodal_seeds(&e, win, opts)? {
            let kind = LineKind::Spinodal {
                lost: shape_of(e.lambda0, l, sph_tol),
            };
            if near_existing(&lines, kind, x, g, win) {
                continue;
            }
            let points = continue_curve(
                (x, g, vec![l]),
                (1.0, 0.0),
                &solve_sp,
                &solve_sp_g,
                win,
                opts,
            );
            lines.push(TransitionLine { kind, points });
        }
    }
    // Lines that emanate from the critical point but hug the window edge can slip between the
    // seed grid's nodes: seed each one from the series solution next to the critical point.
    let seeds = critical_seeds(&make, win, opts);
    let mut seeded: Vec<LineKind> = Vec::new();
    let found = |lines: &[TransitionLine], c: &CriticalSeed| {
        near_existing(lines, c.kind, c.point.x, c.point.gamma_r, win)
            || lines
                .iter()
                .any(|l| l.kind == c.kind && ends_near(l, &c.cp, win, 0.05))
    };
    for c in &seeds {
        if seeded.contains(&c.kind) || found(&lines, c) {
            continue;
        }
        let (x, g, l) = (c.point.x, c.point.gamma_r, &c.point.lambdas);
        let spinodal = matches!(c.kind, LineKind::Spinodal { .. });
        let full = if spinodal {
            solve_sp(x, g, l)
        } else {
            solve_fo(x, g, l)
        };
        let Some((g, l)) = full.filter(|(_, f)| same_branch(l, f)) else {
            continue;
        };
        let (tx, tg) = ((x - c.cp.x) / xspan, (g - c.cp.gamma_r) / gspan);
        let n = tx.hypot(tg);
        let points = if spinodal {
            continue_curve(
                (x, g, l),
                (tx / n, tg / n),
                &solve_sp,
                &solve_sp_g,
                win,
                opts,
            )
        } else {
            continue_curve(
                (x, g, l),
                (tx / n, tg / n),
                &solve_fo,
                &solve_fo_g,
                win,
                opts,
            )
        };
        seeded.push(c.kind);
        lines.push(TransitionLine {
            kind: c.kind,
            points,
        });
    }
    // Where the full energy rejects every seed (|ε| ≲ 1e-2 all the way to the window edge: the
    // pancake side of κ̃_R = 0.6 is 0.034 wide in α̃), the series, exact there, traces the line.
    for c in seeds.iter().rev() {
        if seeded.contains(&c.kind) || found(&lines, c) {
            continue;
        }
        let points = series_march(&make, c, win, opts);
        if points.len() >= 2 {
            seeded.push(c.kind);
            lines.push(TransitionLine {
                kind: c.kind,
                points,
            });
        }
    }
    // A seed whose trace stalled at once is covered by a later trace through it.
    let mut kept: Vec<TransitionLine> = Vec::new();
    for (i, l) in lines.iter().enumerate() {
        let longer: Vec<TransitionLine> = lines
            .iter()
            .enumerate()
            .filter(|&(j, o)| j != i && o.points.len() > l.points.len())
            .map(|(_, o)| o.clone())
            .collect();
        let covered = l
            .points
            .iter()
            .all(|p| near_existing(&longer, l.kind, p.x, p.gamma_r, win));
        if !covered {
            kept.push(l.clone());
        }
    }
    let mut kept = join_pieces(kept, win);
    close_at_critical_point(&make, win, opts, &mut kept);
    Ok(kept)
}

/// Joins pieces of the same kind whose ends lie within 2 % of the window of each other (a trace
/// that stalled in a thin coexistence band, resumed from another seed).
fn join_pieces(mut lines: Vec<TransitionLine>, win: &Window) -> Vec<TransitionLine> {
    let (xs, gs) = ((win.x.1 - win.x.0).abs(), (win.gamma.1 - win.gamma.0).abs());
    let d = |p: &LinePoint, q: &LinePoint| ((p.x - q.x) / xs).hypot((p.gamma_r - q.gamma_r) / gs);
    'outer: loop {
        for i in 0..lines.len() {
            for j in 0..lines.len() {
                if i == j
                    || lines[i].kind != lines[j].kind
                    || lines[i].kind == LineKind::SphereStability
                {
                    continue;
                }
                let (a, b) = (&lines[i].points, &lines[j].points);
                let (a_last, b_first, b_last) = (
                    a.last().expect("non-empty"),
                    b.first().expect("non-empty"),
                    b.last().expect("non-empty"),
                );
                let mut tail = if d(a_last, b_first) < 0.02 {
                    b.clone()
                } else if d(a_last, b_last) < 0.02 {
                    b.iter().rev().cloned().collect()
                } else {
                    continue;
                };
                let mut joined = lines[i].points.clone();
                joined.append(&mut tail);
                lines[i].points = joined;
                lines.remove(j);
                continue 'outer;
            }
        }
        return lines;
    }
}

/// Next to the critical point the band between a first-order line and its spinodal narrows like
/// the square of the distance, and the corrector on the full energy stops short (Δp ~ 1e-2).
/// Lines ending within 5 % of the window of the critical point (found from A₂ = A₃ = 0 along p,
/// λ₀ = 1 only) are continued to it on the regularised series systems of
/// [`crate::near_critical`], at p approaching p* geometrically down to
/// [`NEAR_CRITICAL_GAP`] of the window, and end at the critical point itself (whose `lambdas`
/// is `[1.0]`).
fn close_at_critical_point<M: StrainEnergy>(
    make: &impl Fn(f64) -> Ellipsoid<M>,
    win: &Window,
    opts: &TraceOptions,
    lines: &mut [TransitionLine],
) {
    if make(win.x.0).lambda0 != 1.0 {
        return;
    }
    let Ok(c) = crate::critical_point_along(make, win.x.0, win.x.1, 1e-15) else {
        return;
    };
    if !win.contains(c.parameter, c.gamma_r) {
        return;
    }
    let (xs, gs) = ((win.x.1 - win.x.0).abs(), (win.gamma.1 - win.gamma.0).abs());
    let cp = LinePoint {
        x: c.parameter,
        gamma_r: c.gamma_r,
        lambdas: vec![1.0],
    };
    let d = |p: &LinePoint| ((p.x - cp.x) / xs).hypot((p.gamma_r - cp.gamma_r) / gs);
    for l in lines.iter_mut() {
        if l.kind == LineKind::SphereStability || l.points.is_empty() {
            continue;
        }
        let (first, last) = (d(&l.points[0]), d(l.points.last().expect("non-empty")));
        let at_end = last <= first;
        if first.min(last) >= 0.05 {
            continue;
        }
        let end = if at_end {
            l.points.last().expect("non-empty")
        } else {
            &l.points[0]
        };
        let mut ext = extend_to_critical(make, l.kind, end, &cp, xs, opts);
        ext.push(cp.clone());
        if at_end {
            l.points.extend(ext);
        } else {
            ext.reverse();
            ext.append(&mut l.points);
            l.points = ext;
        }
    }
}

/// How close in p (fraction of the window's p range) the series continuation comes to the
/// critical point before the critical point itself closes the line. A line steep in γ̃ (the
/// pancake–worm line of Fig. 3b: |dγ̃/dα̃| ≈ 25) is then ~1e-7 of the window away, well inside
/// the 1e-6 asked for; the series stays exact there (ε ~ 1e-4 to 1e-8).
pub const NEAR_CRITICAL_GAP: f64 = 1e-8;

/// Points from `end` (excluded) towards the critical point `cp` (excluded) on the series
/// systems; stops early (returning what it has) if the series solve fails.
fn extend_to_critical<M: StrainEnergy>(
    make: &impl Fn(f64) -> Ellipsoid<M>,
    kind: LineKind,
    end: &LinePoint,
    cp: &LinePoint,
    xspan: f64,
    opts: &TraceOptions,
) -> Vec<LinePoint> {
    use crate::near_critical::{Branch, Local, solve};
    let (branch, mut v) = match (kind, end.lambdas.as_slice()) {
        (LineKind::FirstOrder { low, high }, &[a, b]) => {
            if low == Shape::Sphere || high == Shape::Sphere {
                let other = if low == Shape::Sphere { b } else { a };
                (Branch::SphereCoexistence, [other - 1.0, 0.0])
            } else {
                (
                    Branch::TwoMinima,
                    [0.5 * (a + b) - 1.0, (0.5 * (b - a)).powi(2)],
                )
            }
        }
        (LineKind::Spinodal { .. }, &[l]) => (Branch::Fold, [l - 1.0, 0.0]),
        _ => return Vec::new(),
    };
    let lambdas = |v: [f64; 2]| -> Option<Vec<f64>> {
        match branch {
            Branch::SphereCoexistence => Some(if v[0] < 0.0 {
                vec![1.0 + v[0], 1.0]
            } else {
                vec![1.0, 1.0 + v[0]]
            }),
            Branch::Fold => Some(vec![1.0 + v[0]]),
            Branch::TwoMinima => {
                let d = v[1].sqrt();
                (v[1] > 0.0).then(|| vec![1.0 + v[0] - d, 1.0 + v[0] + d])
            }
        }
    };
    let mut g = end.gamma_r;
    let mut out = Vec::new();
    let dx0 = end.x - cp.x;
    let mut t = 1.0;
    loop {
        // Steps no longer than the tracer's, shrinking geometrically towards p*.
        let step = (opts.max_step * xspan / (dx0.abs() * t)).min(0.3);
        t *= 1.0 - step;
        if dx0.abs() * t < NEAR_CRITICAL_GAP * xspan {
            break;
        }
        let x = cp.x + dx0 * t;
        let Some((gn, vn)) = solve(&Local::new(&make(x)), branch, g, v) else {
            break;
        };
        let Some(l) = lambdas(vn) else {
            break;
        };
        g = gn;
        v = vn;
        out.push(LinePoint {
            x,
            gamma_r: g,
            lambdas: l,
        });
    }
    out
}

/// Whether one end of `l` lies within `tol` (window units) of `p`.
fn ends_near(l: &TransitionLine, p: &LinePoint, win: &Window, tol: f64) -> bool {
    let (xs, gs) = ((win.x.1 - win.x.0).abs(), (win.gamma.1 - win.gamma.0).abs());
    let d = |q: &LinePoint| ((q.x - p.x) / xs).hypot((q.gamma_r - p.gamma_r) / gs);
    match (l.points.first(), l.points.last()) {
        (Some(a), Some(b)) => d(a).min(d(b)) < tol,
        _ => false,
    }
}

/// Offsets in p from the critical point (fractions of the window's p range) at which lines
/// are seeded from the series: far enough that the full-energy corrector converges
/// (|ε| ≳ 1e-2 for Fig. 3b at 0.04), near enough that the line has not left the window.
const CRITICAL_SEED_OFFSETS: [f64; 4] = [0.04, 0.02, 0.01, 0.005];

/// A line's point next to the critical point, solved on the series systems.
struct CriticalSeed {
    kind: LineKind,
    branch: crate::near_critical::Branch,
    /// Direction in p away from the critical point (±1).
    side: f64,
    point: LinePoint,
    /// The series unknowns at `point` (ε, or (s, q)).
    v: [f64; 2],
    /// The critical point.
    cp: LinePoint,
}

/// Stretches and kind of a series solution `v` of `branch`; `None` for the sphere itself or
/// q ≤ 0.
fn series_kind(
    branch: crate::near_critical::Branch,
    v: [f64; 2],
    sph_tol: f64,
) -> Option<(LineKind, Vec<f64>)> {
    use crate::near_critical::Branch;
    let out = match branch {
        Branch::SphereCoexistence => {
            let l = 1.0 + v[0];
            let s = shape_of(1.0, l, sph_tol);
            if l < 1.0 {
                (
                    LineKind::FirstOrder {
                        low: s,
                        high: Shape::Sphere,
                    },
                    vec![l, 1.0],
                )
            } else {
                (
                    LineKind::FirstOrder {
                        low: Shape::Sphere,
                        high: s,
                    },
                    vec![1.0, l],
                )
            }
        }
        Branch::Fold => {
            let l = 1.0 + v[0];
            (
                LineKind::Spinodal {
                    lost: shape_of(1.0, l, sph_tol),
                },
                vec![l],
            )
        }
        Branch::TwoMinima => {
            if v[1] <= 0.0 {
                return None;
            }
            let d = v[1].sqrt();
            let (a, b) = (1.0 + v[0] - d, 1.0 + v[0] + d);
            (
                LineKind::FirstOrder {
                    low: shape_of(1.0, a, sph_tol),
                    high: shape_of(1.0, b, sph_tol),
                },
                vec![a, b],
            )
        }
    };
    let sphere = |k: LineKind| match k {
        LineKind::FirstOrder { low, high } => low == high,
        LineKind::Spinodal { lost } => lost == Shape::Sphere,
        LineKind::SphereStability => true,
    };
    (!sphere(out.0)).then_some(out)
}

/// Seeds for every line that emanates from the critical point (λ₀ = 1, critical point inside
/// the window): the three first-order lines and the two spinodals, each solved on the
/// regularised series systems of [`crate::near_critical`] at p = p* ± δ by Newton started at
/// the critical point itself (the systems are regular there), for every δ of
/// [`CRITICAL_SEED_OFFSETS`] in turn (the caller keeps the first the full energy confirms).
fn critical_seeds<M: StrainEnergy>(
    make: &impl Fn(f64) -> Ellipsoid<M>,
    win: &Window,
    opts: &TraceOptions,
) -> Vec<CriticalSeed> {
    use crate::near_critical::{Branch, Local, solve};
    if make(win.x.0).lambda0 != 1.0 {
        return Vec::new();
    }
    let Ok(c) = crate::critical_point_along(make, win.x.0, win.x.1, 1e-15) else {
        return Vec::new();
    };
    if !win.contains(c.parameter, c.gamma_r) {
        return Vec::new();
    }
    let cp = LinePoint {
        x: c.parameter,
        gamma_r: c.gamma_r,
        lambdas: vec![1.0],
    };
    let xspan = (win.x.1 - win.x.0).abs();
    let mut out = Vec::new();
    for branch in [Branch::SphereCoexistence, Branch::Fold, Branch::TwoMinima] {
        for side in [1.0, -1.0] {
            for &off in &CRITICAL_SEED_OFFSETS {
                let x = cp.x + side * off * xspan;
                let Some((g, v)) = solve(&Local::new(&make(x)), branch, cp.gamma_r, [0.0, 0.0])
                else {
                    continue;
                };
                let Some((kind, lambdas)) = series_kind(branch, v, opts.minima.sphere_tol) else {
                    continue;
                };
                if win.contains(x, g) {
                    out.push(CriticalSeed {
                        kind,
                        branch,
                        side,
                        point: LinePoint {
                            x,
                            gamma_r: g,
                            lambdas,
                        },
                        v,
                        cp: cp.clone(),
                    });
                }
            }
        }
    }
    out
}

/// The line of seed `c` from its point away from the critical point, on the series alone, in
/// steps of the tracer's largest step, until it leaves the window, the series solve fails or
/// the order parameter passes [`crate::near_critical::MAX_EPS`] (beyond which the series is no
/// longer exact).
fn series_march<M: StrainEnergy>(
    make: &impl Fn(f64) -> Ellipsoid<M>,
    c: &CriticalSeed,
    win: &Window,
    opts: &TraceOptions,
) -> Vec<LinePoint> {
    use crate::near_critical::{Branch, Local, MAX_EPS, solve};
    let (xl, xh) = (win.x.0.min(win.x.1), win.x.0.max(win.x.1));
    let h = opts.max_step * (xh - xl);
    let size = |v: [f64; 2]| match c.branch {
        Branch::TwoMinima => v[0].abs() + v[1].max(0.0).sqrt(),
        _ => v[0].abs(),
    };
    let mut pts = vec![c.point.clone()];
    let (mut x, mut g, mut v) = (c.point.x, c.point.gamma_r, c.v);
    while pts.len() < opts.max_points && x > xl && x < xh {
        let xn = (x + c.side * h).clamp(xl, xh);
        let Some((gn, vn)) = solve(&Local::new(&make(xn)), c.branch, g, v) else {
            break;
        };
        let Some((kind, lambdas)) = series_kind(c.branch, vn, opts.minima.sphere_tol) else {
            break;
        };
        if kind != c.kind
            || size(vn) > MAX_EPS
            || !same_branch(&pts[pts.len() - 1].lambdas, &lambdas)
        {
            break;
        }
        (x, g, v) = (xn, gn, vn);
        pts.push(LinePoint {
            x,
            gamma_r: g,
            lambdas,
        });
        if !win.contains(x, g) {
            break;
        }
    }
    pts
}
