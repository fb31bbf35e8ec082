//! Grid classification: the global minimum's shape at every point of a grid in
//! (p, $\tilde\gamma_R$), reusing the derivatives of $P$ and $S$ at the search nodes for every
//! $\tilde\gamma_R$ of a column.

use crate::material::StrainEnergy;
use crate::minimize::{self, D5, MinimaOptions, Shape};
use crate::tps::Tps;
use crate::{Ellipsoid, Error, MinimaReport};
#[cfg(feature = "parallel")]
use rayon::prelude::*;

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
) -> Result<Vec<MinimaReport>, Error> {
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

fn phase_of(rep: &MinimaReport, e: &Ellipsoid<impl StrainEnergy>, lo: f64, hi: f64) -> Phase {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{MooneyRivlin, MooneyRivlinEllipsoid};

    fn mr(alpha: f64, kappa_r: f64) -> Ellipsoid<MooneyRivlin> {
        MooneyRivlinEllipsoid {
            alpha,
            kappa_r,
            ..Default::default()
        }
        .ellipsoid()
    }

    #[test]
    fn reused_node_derivatives_give_the_pointwise_minima() {
        // The same minima as minimising each body afresh, to the refinement tolerance.
        let e = mr(0.4, 0.3);
        let gammas = [-1.0, -3.0, -3.9, -4.4, -5.5];
        let opts = MinimaOptions::default();
        let reps = minima_along_gamma(&e, &gammas, &opts).unwrap();
        for (r, &g) in reps.iter().zip(&gammas) {
            let mut eg = e;
            eg.gamma_r = g;
            let direct = eg.minima(&opts).unwrap();
            assert_eq!(r.minima.len(), direct.minima.len(), "γ̃ = {g}");
            assert_eq!(r.global, direct.global, "γ̃ = {g}");
            for (a, b) in r.minima.iter().zip(&direct.minima) {
                assert_eq!(a.shape, b.shape);
                assert!((a.lambda - b.lambda).abs() <= 1e-12 * b.lambda, "γ̃ = {g}");
                assert!((a.energy - b.energy).abs() <= 1e-12 * b.energy.abs().max(1.0));
            }
        }
    }

    #[test]
    fn the_sphere_is_a_minimum_down_to_its_stability_limit() {
        // A₂ = (2π/5)(4γ̃ + 24κ̃_R + 5) for λ₀ = 1 (any α̃): the sphere is a local minimum for
        // γ̃ > −(5 + 24κ̃_R)/4 = −3.05 at κ̃_R = 0.3 and not below.
        let limit = -(5.0 + 24.0 * 0.3) / 4.0;
        let gammas = [limit + 1e-3, limit - 1e-3];
        for alpha in [0.1, 0.5, 0.9] {
            let reps =
                minima_along_gamma(&mr(alpha, 0.3), &gammas, &MinimaOptions::default()).unwrap();
            let has_sphere = |r: &MinimaReport| r.minima.iter().any(|m| m.shape == Shape::Sphere);
            assert!(has_sphere(&reps[0]), "α̃ = {alpha}");
            assert!(!has_sphere(&reps[1]), "α̃ = {alpha}");
        }
    }

    #[test]
    fn grid_is_row_major_and_columns_are_independent() {
        let xs = [0.1, 0.5, 0.9];
        let gs = [-1.0, -4.0, -6.0];
        let make = |a| mr(a, 0.3);
        let opts = MinimaOptions::default();
        let g = phase_grid(make, &xs, &gs, &opts).unwrap();
        assert_eq!(g.phases.len(), 9);
        // Each column equals the grid of that column alone, and the columns reversed give the
        // grid mirrored in p.
        let rev: Vec<f64> = xs.iter().rev().copied().collect();
        let gr = phase_grid(make, &rev, &gs, &opts).unwrap();
        for (ix, &x) in xs.iter().enumerate() {
            let one = phase_grid(make, &[x], &gs, &opts).unwrap();
            for iy in 0..gs.len() {
                assert_eq!(g.phases[iy * 3 + ix], one.phases[iy]);
                assert_eq!(g.minima_count[iy * 3 + ix], one.minima_count[iy]);
                assert_eq!(g.phases[iy * 3 + ix], gr.phases[iy * 3 + (2 - ix)]);
            }
        }
        // γ̃ = −1 is above the sphere's limit −3.05: the sphere everywhere.
        assert!(
            g.phases[..3]
                .iter()
                .all(|&p| p == Phase::Minimum(Shape::Sphere))
        );
    }

    #[test]
    fn without_bending_a_pancake_runs_away() {
        // κ̃_R = 0, α̃ = 0: the energy keeps falling towards λ → 0 below γ̃ = −2/3.
        let g = phase_grid(
            |a| mr(a, 0.0),
            &[0.0],
            &[-0.3, -1.0],
            &MinimaOptions::default(),
        )
        .unwrap();
        assert_eq!(g.phases, [Phase::Minimum(Shape::Sphere), Phase::Runaway]);
    }

    #[test]
    fn bad_gamma_is_a_typed_error() {
        let r = minima_along_gamma(&mr(0.3, 0.3), &[-1.0, f64::NAN], &MinimaOptions::default());
        assert!(matches!(
            r,
            Err(Error::InvalidParameter {
                name: "gamma_r",
                ..
            })
        ));
    }
}
