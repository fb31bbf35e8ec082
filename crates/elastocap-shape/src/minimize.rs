//! All local minima of $\tilde F(\lambda)$ on an interval, found robustly.
//!
//! Roots of $\tilde F'$ are bracketed on a logarithmic grid, but a grid alone misses pairs of
//! roots inside one cell (near the critical point the worm and pancake minima sit a few percent
//! either side of the sphere). So the grid is refined first at the roots of $\tilde F'''$, then of
//! $\tilde F''$: between consecutive roots of $\tilde F''$ the function $\tilde F'$ is monotone and
//! has at most one root, which a sign change brackets. Every root is refined by safeguarded
//! Newton (bisection fallback) with the exact next derivative from [`crate::Tps`].

use crate::material::StrainEnergy;
use crate::tps::Tps;
use crate::{Ellipsoid, Error, GentEllipsoid, MooneyRivlinEllipsoid};

/// Settings of the minimiser; `Default` searches the interval $[0.02, 50]$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MinimaOptions {
    /// Lower end of the search interval in $\lambda$ (clipped to the material's domain).
    pub lambda_lo: f64,
    /// Upper end of the search interval.
    pub lambda_hi: f64,
    /// Number of log-spaced grid nodes.
    pub grid: usize,
    /// Relative step tolerance of the Newton refinement (the accuracy knob).
    pub tol: f64,
    /// Iteration cap per root.
    pub max_iter: usize,
    /// $|\lambda_0\lambda - 1|$ below which a minimum is called a sphere.
    pub sphere_tol: f64,
}

impl Default for MinimaOptions {
    fn default() -> Self {
        MinimaOptions {
            lambda_lo: 0.02,
            lambda_hi: 50.0,
            grid: 400,
            tol: 1e-14,
            max_iter: 200,
            sphere_tol: 1e-8,
        }
    }
}

impl MinimaOptions {
    /// Checks the options.
    pub fn validate(&self) -> Result<(), Error> {
        let bad = |name, value, allowed| {
            Err(Error::InvalidParameter {
                name,
                value,
                allowed,
            })
        };
        if !(self.lambda_lo > 0.0 && self.lambda_lo < self.lambda_hi && self.lambda_hi.is_finite())
        {
            return bad(
                "lambda_lo",
                self.lambda_lo,
                "0 < lambda_lo < lambda_hi < infinity",
            );
        }
        if self.grid < 3 {
            return bad("grid", self.grid as f64, "grid >= 3");
        }
        if !(self.tol > 0.0 && self.tol < 1e-3) {
            return bad("tol", self.tol, "0 < tol < 1e-3");
        }
        Ok(())
    }
}

/// The shape of a stationary state, by the current stretch $\Lambda = \lambda_0\lambda$.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Shape {
    /// $\Lambda < 1$: oblate.
    Pancake,
    /// $|\Lambda - 1| \le$ `sphere_tol`.
    Sphere,
    /// $\Lambda > 1$: prolate.
    Worm,
}

/// One local minimum.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Minimum {
    /// The minimiser $\lambda$.
    pub lambda: f64,
    /// $\tilde F(\lambda)$.
    pub energy: f64,
    /// $\tilde F''(\lambda) > 0$.
    pub curvature: f64,
    /// Its shape class.
    pub shape: Shape,
}

/// Every local minimum on the interval, and how the energy behaves at its ends.
#[derive(Clone, Debug, PartialEq)]
pub struct MinimaReport {
    /// Interior local minima, ascending in $\lambda$.
    pub minima: Vec<Minimum>,
    /// Index in `minima` of the lowest one.
    pub global: Option<usize>,
    /// $\tilde F$ still decreases at the lower end of the interval (a pancake running away;
    /// happens without bending, e.g. $\tilde\kappa_R = 0$, $\tilde\alpha = 0$, $\tilde\gamma_R < -2/3$).
    pub runaway_low: bool,
    /// $\tilde F$ still decreases at the upper end.
    pub runaway_high: bool,
    /// Newton iterations used in total.
    pub iterations: usize,
}

impl MinimaReport {
    /// The global minimum, if any interior minimum exists.
    pub fn global_minimum(&self) -> Option<&Minimum> {
        self.global.map(|i| &self.minima[i])
    }
}

/// Derivatives `[F, F', F'', F''', F'''']` of a function of λ.
pub(crate) type D5 = [f64; 5];

pub(crate) fn d5_from(c: [f64; 5]) -> D5 {
    [c[0], c[1], 2.0 * c[2], 6.0 * c[3], 24.0 * c[4]]
}

/// A function of λ that can produce its first `N` Taylor coefficients at any point.
pub(crate) trait Series {
    /// Taylor coefficients `c₀ … c_{N−1}` at `x`.
    fn coeffs<const N: usize>(&self, x: f64) -> [f64; N];
}

impl<M: StrainEnergy> Series for Ellipsoid<M> {
    fn coeffs<const N: usize>(&self, x: f64) -> [f64; N] {
        self.taylor::<N>(x)
    }
}

/// `[F, F', …]` up to derivative `need` (at least 2) at `x`, the rest NaN: the series arithmetic
/// costs grow with the order, and refining a root of `F⁽ᵏ⁾` needs only `F⁽ᵏ⁺¹⁾`.
pub(crate) fn upto(f: &impl Series, x: f64, need: usize) -> D5 {
    let nan = f64::NAN;
    match need {
        0..=2 => {
            let c = f.coeffs::<3>(x);
            [c[0], c[1], 2.0 * c[2], nan, nan]
        }
        3 => {
            let c = f.coeffs::<4>(x);
            [c[0], c[1], 2.0 * c[2], 6.0 * c[3], nan]
        }
        _ => d5_from(f.coeffs::<5>(x)),
    }
}

/// The search interval must overlap the material's domain (Gent: β(I₁ − 3) < 1).
pub(crate) fn check_domain<M: StrainEnergy>(
    e: &Ellipsoid<M>,
    opts: &MinimaOptions,
) -> Result<(), Error> {
    let (dlo, dhi) = e.material.stretch_domain();
    if opts.lambda_lo.max(dlo) >= opts.lambda_hi.min(dhi) {
        return Err(Error::InvalidParameter {
            name: "lambda_lo",
            value: opts.lambda_lo,
            allowed: "a search interval [lambda_lo, lambda_hi] that overlaps the material's domain",
        });
    }
    Ok(())
}

/// The log-spaced nodes of the search interval, clipped to the material's domain.
pub(crate) fn grid<M: StrainEnergy>(e: &Ellipsoid<M>, opts: &MinimaOptions) -> Vec<f64> {
    let (dlo, dhi) = e.material.stretch_domain();
    // Stay a hair inside an open domain: the energy is +∞ on its edge.
    let lo = opts.lambda_lo.max(dlo * (1.0 + 1e-9));
    let hi = opts.lambda_hi.min(dhi * (1.0 - 1e-9));
    let n = opts.grid;
    let r = (hi / lo).ln();
    (0..n)
        .map(|i| {
            if i == n - 1 {
                hi
            } else {
                lo * (r * i as f64 / (n - 1) as f64).exp()
            }
        })
        .collect()
}

/// Safeguarded Newton for component `k` of `eval` on a bracket with a sign change.
///
/// Not the shared Brent of `elastocap_special::roots` on purpose: every evaluation here already
/// yields the exact next derivative from the series arithmetic at almost no extra cost, so Newton
/// converges quadratically (3–5 steps from the secant start on the grid) where Brent would need
/// more evaluations; the bracket and bisection fallback keep it as safe as Brent.
fn refine(
    eval: &impl Fn(f64, usize) -> D5,
    k: usize,
    a: (f64, D5),
    b: (f64, D5),
    tol: f64,
    max_iter: usize,
    iters: &mut usize,
) -> Result<(f64, D5), Error> {
    let (mut lo, mut hi) = if a.1[k] < 0.0 { (a.0, b.0) } else { (b.0, a.0) };
    // Start from the secant point: on a fine grid it is already close to the root.
    let t = a.1[k] / (a.1[k] - b.1[k]);
    let mut x = if t.is_finite() {
        a.0 + t.clamp(0.05, 0.95) * (b.0 - a.0)
    } else {
        0.5 * (a.0 + b.0)
    };
    let mut dx_old = (b.0 - a.0).abs();
    let mut dx = dx_old;
    let mut last = f64::INFINITY;
    for _ in 0..max_iter {
        *iters += 1;
        let d = eval(x, k + 1);
        let (f, fp) = (d[k], d[k + 1]);
        last = f;
        if f == 0.0 {
            return Ok((x, d));
        }
        if f < 0.0 {
            lo = x;
        } else {
            hi = x;
        }
        let newton_ok = fp.is_finite()
            && fp != 0.0
            && ((x - hi) * fp - f) * ((x - lo) * fp - f) < 0.0
            && (2.0 * f).abs() <= (dx_old * fp).abs();
        dx_old = dx;
        let xn = if newton_ok {
            dx = f / fp;
            x - dx
        } else {
            dx = 0.5 * (hi - lo);
            lo + dx
        };
        if (xn - x).abs() <= tol * x.abs() || xn == lo || xn == hi {
            let d = eval(xn, k + 1);
            return Ok((xn, d));
        }
        x = xn;
    }
    Err(Error::NotConverged {
        iterations: max_iter,
        residual: last.abs(),
    })
}

/// Inserts the roots of component `k` between consecutive points (sign changes only).
fn insert_roots(
    pts: Vec<(f64, D5)>,
    k: usize,
    eval: &impl Fn(f64, usize) -> D5,
    opts: &MinimaOptions,
    iters: &mut usize,
    roots: &mut Vec<(f64, D5)>,
) -> Result<Vec<(f64, D5)>, Error> {
    let mut out = Vec::with_capacity(pts.len() + 4);
    for w in pts.windows(2) {
        out.push(w[0]);
        let (fa, fb) = (w[0].1[k], w[1].1[k]);
        if fa.is_finite() && fb.is_finite() && (fa < 0.0) != (fb < 0.0) {
            let r = refine(eval, k, w[0], w[1], opts.tol, opts.max_iter, iters)?;
            if r.0 > w[0].0 && r.0 < w[1].0 {
                out.push(r);
            }
            roots.push(r);
        }
    }
    if let Some(last) = pts.last() {
        out.push(*last);
    }
    Ok(out)
}

/// Relative tolerance for the auxiliary roots of F''' and F'' that split the grid cells.
const AUX_TOL: f64 = 1e-5;

/// All roots of `F'` given nodes with derivatives and a pointwise evaluator.
pub(crate) fn stationary_points(
    nodes: Vec<(f64, D5)>,
    eval: &impl Fn(f64, usize) -> D5,
    opts: &MinimaOptions,
    iters: &mut usize,
) -> Result<Vec<(f64, D5)>, Error> {
    let mut scratch = Vec::new();
    // Roots of F''' and F'' only split cells; they need not be accurate.
    let aux = MinimaOptions {
        tol: opts.tol.max(AUX_TOL),
        ..*opts
    };
    let p3 = insert_roots(nodes, 3, eval, &aux, iters, &mut scratch)?;
    let p2 = insert_roots(p3, 2, eval, &aux, iters, &mut scratch)?;
    let mut roots = Vec::new();
    insert_roots(p2, 1, eval, opts, iters, &mut roots)?;
    roots.sort_by(|a, b| a.0.total_cmp(&b.0));
    roots.dedup_by(|a, b| (a.0 - b.0).abs() <= 1e-12 * b.0);
    Ok(roots)
}

/// Builds the report from stationary points and the end-point slopes.
pub(crate) fn report(
    roots: &[(f64, D5)],
    lambda0: f64,
    ends: (D5, D5),
    opts: &MinimaOptions,
    iterations: usize,
) -> MinimaReport {
    let minima: Vec<Minimum> = roots
        .iter()
        .filter(|(_, d)| d[2] > 0.0)
        .map(|&(lambda, d)| {
            let shape_stretch = lambda0 * lambda;
            let shape = if (shape_stretch - 1.0).abs() <= opts.sphere_tol {
                Shape::Sphere
            } else if shape_stretch > 1.0 {
                Shape::Worm
            } else {
                Shape::Pancake
            };
            Minimum {
                lambda,
                energy: d[0],
                curvature: d[2],
                shape,
            }
        })
        .collect();
    let global = minima
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.energy.total_cmp(&b.1.energy))
        .map(|(i, _)| i);
    MinimaReport {
        minima,
        global,
        runaway_low: ends.0[1] > 0.0,
        runaway_high: ends.1[1] < 0.0,
        iterations,
    }
}

pub(crate) fn minima<M: StrainEnergy>(
    e: &Ellipsoid<M>,
    opts: &MinimaOptions,
) -> Result<MinimaReport, Error> {
    opts.validate()?;
    check_domain(e, opts)?;
    let eval = |x: f64, need: usize| upto(e, x, need);
    let nodes: Vec<(f64, D5)> = grid(e, opts).into_iter().map(|x| (x, eval(x, 4))).collect();
    let ends = (nodes[0].1, nodes[nodes.len() - 1].1);
    let mut iters = 0;
    let roots = stationary_points(nodes, &eval, opts, &mut iters)?;
    Ok(report(&roots, e.lambda0, ends, opts, iters))
}

/// The minimiser as methods of the bodies (here, not in `ellipsoid`, so that the energy does
/// not depend on its minimiser).
impl<M: StrainEnergy> Ellipsoid<M> {
    /// Every local minimiser $\lambda$ of $\tilde F$ on the default interval, ascending
    /// (see [`MinimaOptions`]); `Err` on invalid parameters or if a refinement fails.
    pub fn local_minima(&self) -> Result<Vec<f64>, Error> {
        Ok(self
            .minima(&MinimaOptions::default())?
            .minima
            .iter()
            .map(|m| m.lambda)
            .collect())
    }

    /// All local minima with energies, shapes and the global minimum (see [`MinimaReport`]).
    pub fn minima(&self, opts: &MinimaOptions) -> Result<MinimaReport, Error> {
        self.validate()?;
        minima(self, opts)
    }
}

macro_rules! delegate_minima {
    ($($t:ty),*) => {$(
        impl $t {
            /// Every local minimiser, ascending; see [`Ellipsoid::local_minima`].
            pub fn local_minima(&self) -> Result<Vec<f64>, Error> {
                self.ellipsoid().local_minima()
            }
            /// See [`Ellipsoid::minima`].
            pub fn minima(&self, opts: &MinimaOptions) -> Result<MinimaReport, Error> {
                self.ellipsoid().minima(opts)
            }
        }
    )*};
}

delegate_minima!(MooneyRivlinEllipsoid, GentEllipsoid);

/// Minimum of $\tilde F$ near `guess` by damped Newton on $\tilde F'$ (used by continuation).
///
/// Stops when the Newton step is below `tol`·λ, or when it stops shrinking (quadratic
/// convergence has hit the rounding noise of $\tilde F'$, which for a shallow minimum,
/// $\tilde F'' \to 0$ at a spinodal or the critical point, sits above `tol`).
pub(crate) fn polish<M: StrainEnergy>(
    e: &Ellipsoid<M>,
    guess: f64,
    tol: f64,
) -> Option<(f64, [f64; 5])> {
    let mut x = guess;
    let mut last_step = f64::INFINITY;
    for _ in 0..60 {
        let d = d5_from(e.energy_t(Tps::<5>::variable(x)).c);
        if d[2].is_nan() || d[2] <= 0.0 {
            return None;
        }
        let step = d[1] / d[2];
        let noise_floor = step.abs() > 0.5 * last_step && step.abs() < 1e-7 * x;
        if step.abs() <= tol * x || noise_floor {
            return Some((x - step, d));
        }
        last_step = step.abs();
        x -= step.clamp(-0.2 * x, 0.2 * x);
    }
    None
}
