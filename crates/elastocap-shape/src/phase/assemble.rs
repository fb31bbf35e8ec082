//! Assembling transition lines: seeding every line of a window, tracing each once, dropping
//! duplicates, joining pieces and closing them at the critical point.
//!
//! Lines are seeded where a coarse grid changes phase (along its columns for shallow lines,
//! along its rows for steep ones), at the spinodal roots of each column, and next to the
//! critical point ([`super::closing`]); a seed within 1e-3 of the window of a line already
//! traced is skipped, a trace covered by a longer one dropped, and pieces of one line that
//! stalled in a thin band and were resumed from another seed are joined.

use super::closing::{close_at_critical_point, lines_from_critical_point};
use super::continuation::continue_curve;
use super::corrector::{Correctors, FirstOrder, Spinodal, coexisting, spinodal_seeds};
use super::grid::{Phase, PhaseGrid, minima_along_gamma, phase_grid};
use super::line::{
    LineEnd, LineKind, LinePoint, TraceOptions, TransitionLine, Window, near_existing, shape_of,
};
use crate::material::StrainEnergy;
use crate::tps::Tps;
use crate::{Ellipsoid, Error, MinimaReport};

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
    opts.validate()?;
    win.validate()?;
    let mut lines: Vec<TransitionLine> = Vec::new();
    lines.extend(sphere_stability_line(&make, win, opts));
    let correctors = Correctors::new(&make, win, opts);
    let seeds = SeedGrid::new(&make, win, opts)?;
    seed_along_columns(&make, &correctors, &seeds, win, opts, &mut lines);
    seed_along_rows(&correctors, &seeds, win, opts, &mut lines);
    seed_spinodals(&make, &correctors, &seeds, win, opts, &mut lines)?;
    lines_from_critical_point(&make, &correctors, win, opts, &mut lines);
    let mut kept = join_pieces(drop_covered(lines, win), win);
    close_at_critical_point(&make, win, opts, &mut kept);
    Ok(kept)
}

/// The sphere's stability limit, exact $A_2 = 0$ ($\tilde\gamma_R = -P_2/S_2$) at
/// `1/max_step` steps across the window (λ₀ = 1 only).
fn sphere_stability_line<M: StrainEnergy>(
    make: &impl Fn(f64) -> Ellipsoid<M>,
    win: &Window,
    opts: &TraceOptions,
) -> Option<TransitionLine> {
    if make(win.x.0).lambda0 != 1.0 {
        return None;
    }
    // `validate` keeps max_step ≥ 1e-6: at most a million samples.
    let n = (1.0 / opts.max_step).ceil() as usize;
    let mut inside = (0..=n).filter_map(|i| {
        let x = win.x.0 + (win.x.1 - win.x.0) * i as f64 / n as f64;
        let e = make(x);
        let (p, s) = e.parts(Tps::<3>::variable(1.0));
        let g = -p.c[2] / s.c[2];
        win.contains(x, g).then_some((
            i,
            LinePoint {
                x,
                gamma_r: g,
                lambdas: vec![1.0],
            },
        ))
    });
    let (i0, p0) = inside.next()?;
    let mut points = vec![p0];
    let mut i1 = i0;
    for (i, p) in inside {
        points.push(p);
        i1 = i;
    }
    // A sample outside the window before the first (after the last) inside: the line left
    // the window in γ̃ there; otherwise it runs to the window's edge in p.
    let end = |edge: bool| {
        if edge {
            LineEnd::WindowEdge
        } else {
            LineEnd::LeftWindow
        }
    };
    Some(TransitionLine {
        kind: LineKind::SphereStability,
        points,
        ends: [end(i0 == 0), end(i1 == n)],
    })
}

/// The coarse seed grid: `opts.seeds` columns (cell centres in p) × rows (γ̃ from end to end),
/// its phases and the minima at each node.
struct SeedGrid {
    xs: Vec<f64>,
    gs: Vec<f64>,
    grid: PhaseGrid,
    /// `reps[ix][iy]`: the minima at `(xs[ix], gs[iy])`.
    reps: Vec<Vec<MinimaReport>>,
}

impl SeedGrid {
    fn new<M: StrainEnergy>(
        make: &(impl Fn(f64) -> Ellipsoid<M> + Sync),
        win: &Window,
        opts: &TraceOptions,
    ) -> Result<Self, Error> {
        let (nx, ny) = opts.seeds;
        let xs: Vec<f64> = (0..nx)
            .map(|i| win.x.0 + (win.x.1 - win.x.0) * (i as f64 + 0.5) / nx as f64)
            .collect();
        let gs: Vec<f64> = (0..ny)
            .map(|i| {
                win.gamma_lo() + (win.gamma_hi() - win.gamma_lo()) * i as f64 / (ny - 1) as f64
            })
            .collect();
        let grid = phase_grid(make, &xs, &gs, &opts.minima)?;
        let reps = xs
            .iter()
            .map(|&x| minima_along_gamma(&make(x), &gs, &opts.minima))
            .collect::<Result<_, _>>()?;
        Ok(SeedGrid { xs, gs, grid, reps })
    }

    fn phase(&self, ix: usize, iy: usize) -> Phase {
        self.grid.phases[iy * self.xs.len() + ix]
    }

    /// Whether the nodes `a` and `b` (each `(ix, iy)`) hold different minimum phases.
    fn boundary_between(&self, a: (usize, usize), b: (usize, usize)) -> bool {
        let (p0, p1) = (self.phase(a.0, a.1), self.phase(b.0, b.1));
        matches!((p0, p1), (Phase::Minimum(_), Phase::Minimum(_))) && p0 != p1
    }
}

/// First-order lines crossing a grid column: bisected in γ̃ to a coexistence, then solved at
/// the column's p and traced starting along p.
fn seed_along_columns<M: StrainEnergy, F: Fn(f64) -> Ellipsoid<M>>(
    make: &F,
    c: &Correctors<'_, M, F>,
    s: &SeedGrid,
    win: &Window,
    opts: &TraceOptions,
    lines: &mut Vec<TransitionLine>,
) {
    for ix in 0..s.xs.len() {
        for iy in 0..s.gs.len() - 1 {
            if !s.boundary_between((ix, iy), (ix, iy + 1)) {
                continue;
            }
            let Some((g0, pair)) = coexisting(
                &make(s.xs[ix]),
                (s.gs[iy], s.gs[iy + 1]),
                &s.reps[ix][iy],
                &s.reps[ix][iy + 1],
                &opts.minima,
            ) else {
                continue;
            };
            let Some((g, l)) = c.first_order(s.xs[ix], g0, &pair) else {
                continue;
            };
            let kind = c.first_order_kind(s.xs[ix], &l);
            if near_existing(lines, kind, s.xs[ix], g, win) {
                continue;
            }
            let line = continue_curve(
                kind,
                (s.xs[ix], g, l),
                (1.0, 0.0),
                &FirstOrder(c),
                win,
                opts,
            );
            lines.push(line);
        }
    }
}

/// First-order lines too steep to cross a column: solved in p at a grid row's γ̃ between two
/// nodes of different phase, traced starting along γ̃.
fn seed_along_rows<M: StrainEnergy, F: Fn(f64) -> Ellipsoid<M>>(
    c: &Correctors<'_, M, F>,
    s: &SeedGrid,
    win: &Window,
    opts: &TraceOptions,
    lines: &mut Vec<TransitionLine>,
) {
    let ordered = |m0: f64, m1: f64| if m0 < m1 { [m0, m1] } else { [m1, m0] };
    for iy in 0..s.gs.len() {
        for ix in 0..s.xs.len() - 1 {
            if !s.boundary_between((ix, iy), (ix + 1, iy)) {
                continue;
            }
            // Minimum phases have a global minimum.
            let (Some(m0), Some(m1)) = (
                s.reps[ix][iy].global_minimum(),
                s.reps[ix + 1][iy].global_minimum(),
            ) else {
                continue;
            };
            let Some((x, l)) = c.first_order_at_gamma(
                s.gs[iy],
                s.xs[ix + 1],
                s.xs[ix],
                &ordered(m0.lambda, m1.lambda),
            ) else {
                continue;
            };
            let kind = c.first_order_kind(x, &l);
            if near_existing(lines, kind, x, s.gs[iy], win) {
                continue;
            }
            let line = continue_curve(
                kind,
                (x, s.gs[iy], l),
                (0.0, 1.0),
                &FirstOrder(c),
                win,
                opts,
            );
            lines.push(line);
        }
    }
}

/// Spinodals, seeded from all roots of ψ in each seed column.
fn seed_spinodals<M: StrainEnergy, F: Fn(f64) -> Ellipsoid<M>>(
    make: &F,
    c: &Correctors<'_, M, F>,
    s: &SeedGrid,
    win: &Window,
    opts: &TraceOptions,
    lines: &mut Vec<TransitionLine>,
) -> Result<(), Error> {
    for &x in &s.xs {
        let e = make(x);
        for (g, l) in spinodal_seeds(&e, win, opts)? {
            let kind = LineKind::Spinodal {
                lost: shape_of(e.lambda0, l, opts.minima.sphere_tol),
            };
            if near_existing(lines, kind, x, g, win) {
                continue;
            }
            let line = continue_curve(kind, (x, g, vec![l]), (1.0, 0.0), &Spinodal(c), win, opts);
            lines.push(line);
        }
    }
    Ok(())
}

/// A seed whose trace stalled at once is covered by a later trace through it: lines all of
/// whose points lie on a longer line of the same kind are dropped.
fn drop_covered(lines: Vec<TransitionLine>, win: &Window) -> Vec<TransitionLine> {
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
    kept
}

/// Joins pieces of the same kind whose ends lie within 2 % of the window of each other (a trace
/// that stalled in a thin coexistence band, resumed from another seed).
pub(crate) fn join_pieces(mut lines: Vec<TransitionLine>, win: &Window) -> Vec<TransitionLine> {
    let (xs, gs) = win.spans();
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
                // An empty piece has no end to join at.
                let (Some(a_last), Some(b_first), Some(b_last)) = (a.last(), b.first(), b.last())
                else {
                    continue;
                };
                let forward = if d(a_last, b_first) < 0.02 {
                    true
                } else if d(a_last, b_last) < 0.02 {
                    false
                } else {
                    continue;
                };
                let tail = lines.remove(j);
                let tail = if forward { tail } else { tail.reversed() };
                let head = &mut lines[if j < i { i - 1 } else { i }];
                head.points.extend(tail.points);
                head.ends[1] = tail.ends[1];
                continue 'outer;
            }
        }
        return lines;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{MooneyRivlin, MooneyRivlinEllipsoid, Shape};

    fn mr(kappa_r: f64) -> impl Fn(f64) -> Ellipsoid<MooneyRivlin> + Sync {
        move |alpha| {
            MooneyRivlinEllipsoid {
                alpha,
                kappa_r,
                ..Default::default()
            }
            .ellipsoid()
        }
    }

    fn piece(kind: LineKind, xs: &[f64], ends: [LineEnd; 2]) -> TransitionLine {
        TransitionLine {
            kind,
            points: xs
                .iter()
                .map(|&x| LinePoint {
                    x,
                    gamma_r: -3.0,
                    lambdas: vec![0.9, 1.1],
                })
                .collect(),
            ends,
        }
    }

    #[test]
    fn pieces_join_end_to_end_in_either_orientation() {
        let win = Window {
            x: (0.0, 1.0),
            gamma: (-2.0, -6.0),
        };
        let k = LineKind::FirstOrder {
            low: Shape::Pancake,
            high: Shape::Worm,
        };
        let other = LineKind::Spinodal {
            lost: Shape::Pancake,
        };
        let lines = vec![
            // Reversed second piece: its last point meets the first piece's last point.
            piece(k, &[0.9, 0.8, 0.61], [LineEnd::Seed, LineEnd::WindowEdge]),
            piece(other, &[0.2, 0.3], [LineEnd::Stalled, LineEnd::Stalled]),
            piece(k, &[0.0, 0.3, 0.6], [LineEnd::WindowEdge, LineEnd::Stalled]),
        ];
        let joined = join_pieces(lines, &win);
        assert_eq!(joined.len(), 2);
        let xs: Vec<f64> = joined[0].points.iter().map(|p| p.x).collect();
        assert_eq!(xs, [0.9, 0.8, 0.61, 0.6, 0.3, 0.0]);
        assert_eq!(joined[0].ends, [LineEnd::Seed, LineEnd::WindowEdge]);
        assert_eq!(joined[1].kind, other);
        // Pieces 2 % of the window apart or more stay apart.
        let apart = vec![
            piece(k, &[0.0, 0.5], [LineEnd::WindowEdge, LineEnd::Stalled]),
            piece(k, &[0.52, 1.0], [LineEnd::Stalled, LineEnd::WindowEdge]),
        ];
        assert_eq!(join_pieces(apart, &win).len(), 2);
    }

    #[test]
    fn sphere_stability_is_exact_and_ends_where_it_leaves_the_window() {
        // A₂ = 0 at γ̃ = −(5 + 24κ̃_R)/4 for every α̃: −3.05 at κ̃_R = 0.3, across the window.
        let win = Window {
            x: (0.0, 1.0),
            gamma: (-2.0, -6.0),
        };
        let opts = TraceOptions {
            max_step: 0.1,
            ..Default::default()
        };
        let l = sphere_stability_line(&mr(0.3), &win, &opts).unwrap();
        assert_eq!(l.points.len(), 11);
        assert_eq!(l.ends, [LineEnd::WindowEdge, LineEnd::WindowEdge]);
        for p in &l.points {
            assert!((p.gamma_r + 3.05).abs() < 1e-13, "{}", p.gamma_r);
        }
        // In κ̃_R the limit −(5 + 24κ̃_R)/4 enters the window at γ̃ = −2 (κ̃_R = 1/8) and
        // leaves it at γ̃ = −6 (κ̃_R = 19/24).
        let make = |k: f64| mr(k)(0.3);
        let l = sphere_stability_line(&make, &win, &opts).unwrap();
        assert_eq!(l.ends, [LineEnd::LeftWindow, LineEnd::LeftWindow]);
        let (first, last) = (l.points[0].x, l.points[l.points.len() - 1].x);
        assert!((0.125..0.225).contains(&first), "{first}");
        assert!(last <= 19.0 / 24.0 && last > 19.0 / 24.0 - 0.1, "{last}");
        // Not for an anisotropic body.
        let aniso = |a: f64| Ellipsoid {
            lambda0: 1.05,
            ..mr(0.3)(a)
        };
        assert!(sphere_stability_line(&aniso, &win, &opts).is_none());
    }

    #[test]
    fn bad_settings_are_typed_errors_before_any_work() {
        let win = Window {
            x: (0.0, 1.0),
            gamma: (-2.0, -6.0),
        };
        let opts = TraceOptions {
            max_step: 0.0,
            ..Default::default()
        };
        assert!(matches!(
            transition_lines(mr(0.3), &win, &opts),
            Err(Error::InvalidParameter {
                name: "max_step",
                ..
            })
        ));
        let win = Window {
            gamma: (-2.0, f64::NAN),
            ..win
        };
        assert!(matches!(
            transition_lines(mr(0.3), &win, &TraceOptions::default()),
            Err(Error::InvalidParameter {
                name: "window.gamma",
                ..
            })
        ));
    }
}
