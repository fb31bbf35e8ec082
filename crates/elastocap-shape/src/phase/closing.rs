//! Closing lines at the critical point ($\lambda_0 = 1$, critical point inside the window).
//!
//! Next to the critical point the full-energy correctors lose the band between a first-order
//! line and its spinodal (it narrows like $\Delta p^2$). There the regularised Landau-series
//! systems of [`crate::near_critical`] (sphere coexistence $G = G' = 0$, folds $H = H' = 0$, the
//! pancake–worm pair in the order parameter $q = d^2$) are exact, and:
//!
//! - seed every line that emanates from the critical point a few percent of the window away
//!   from it, so the five lines meeting there are found even when they hug the window edge;
//! - trace a line on the series alone where the full energy rejects every seed (its order
//!   parameter stays $|\epsilon| \lesssim 10^{-2}$ all the way to the window edge);
//! - continue lines that end within 5 % of the window of the critical point to within
//!   [`NEAR_CRITICAL_GAP`] of it, and end them on the critical point itself.

use super::continuation::{LineSolver, continue_curve, same_branch};
use super::corrector::{Correctors, FirstOrder, Spinodal};
use super::line::{
    LineEnd, LineKind, LinePoint, TraceOptions, TransitionLine, Window, ends_near, near_existing,
    shape_of,
};
use crate::Ellipsoid;
use crate::critical::critical_point_along;
use crate::material::StrainEnergy;
use crate::minimize::Shape;
use crate::near_critical::{Branch, Local, MAX_EPS, solve};

/// How close in p (fraction of the window's p range) the series continuation comes to the
/// critical point before the critical point itself closes the line. A line steep in γ̃ (the
/// pancake–worm line of Fig. 3b: |dγ̃/dα̃| ≈ 25) is then ~1e-7 of the window away, well inside
/// the 1e-6 asked for; the series stays exact there (ε ~ 1e-4 to 1e-8).
pub const NEAR_CRITICAL_GAP: f64 = 1e-8;

/// The critical point as a line point (`lambdas == [1.0]`), if the family has one inside the
/// window (λ₀ = 1 only; found from A₂ = A₃ = 0 along p).
fn critical_point_in<M: StrainEnergy>(
    make: &impl Fn(f64) -> Ellipsoid<M>,
    win: &Window,
) -> Option<LinePoint> {
    if make(win.x.0).lambda0 != 1.0 {
        return None;
    }
    let c = critical_point_along(make, win.x.0, win.x.1, 1e-15).ok()?;
    win.contains(c.parameter, c.gamma_r).then(|| LinePoint {
        x: c.parameter,
        gamma_r: c.gamma_r,
        lambdas: vec![1.0],
    })
}

/// Next to the critical point the band between a first-order line and its spinodal narrows like
/// the square of the distance, and the corrector on the full energy stops short (Δp ~ 1e-2).
/// Lines ending within 5 % of the window of the critical point are continued to it on the
/// regularised series systems of [`crate::near_critical`], at p approaching p* geometrically
/// down to [`NEAR_CRITICAL_GAP`] of the window, and end at the critical point itself (whose
/// `lambdas` is `[1.0]`; that end's reason becomes [`LineEnd::CriticalPoint`]).
pub(crate) fn close_at_critical_point<M: StrainEnergy>(
    make: &impl Fn(f64) -> Ellipsoid<M>,
    win: &Window,
    opts: &TraceOptions,
    lines: &mut [TransitionLine],
) {
    let Some(cp) = critical_point_in(make, win) else {
        return;
    };
    let (xs, gs) = win.spans();
    let d = |p: &LinePoint| ((p.x - cp.x) / xs).hypot((p.gamma_r - cp.gamma_r) / gs);
    for l in lines.iter_mut() {
        if l.kind == LineKind::SphereStability {
            continue;
        }
        let (Some(p0), Some(pn)) = (l.points.first(), l.points.last()) else {
            continue;
        };
        let (first, last) = (d(p0), d(pn));
        let at_end = last <= first;
        if first.min(last) >= 0.05 {
            continue;
        }
        let end = if at_end { pn } else { p0 };
        let mut ext = extend_to_critical(make, l.kind, end, &cp, xs, opts);
        ext.push(cp.clone());
        if at_end {
            l.points.extend(ext);
            l.ends[1] = LineEnd::CriticalPoint;
        } else {
            ext.reverse();
            ext.append(&mut l.points);
            l.points = ext;
            l.ends[0] = LineEnd::CriticalPoint;
        }
    }
}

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

/// Offsets in p from the critical point (fractions of the window's p range) at which lines
/// are seeded from the series: far enough that the full-energy corrector converges
/// (|ε| ≳ 1e-2 for Fig. 3b at 0.04), near enough that the line has not left the window.
const CRITICAL_SEED_OFFSETS: [f64; 4] = [0.04, 0.02, 0.01, 0.005];

/// A line's point next to the critical point, solved on the series systems.
struct CriticalSeed {
    kind: LineKind,
    branch: Branch,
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
fn series_kind(branch: Branch, v: [f64; 2], sph_tol: f64) -> Option<(LineKind, Vec<f64>)> {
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
    let Some(cp) = critical_point_in(make, win) else {
        return Vec::new();
    };
    let xspan = win.spans().0;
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
/// longer exact); with the reason it ended.
fn series_march<M: StrainEnergy>(
    make: &impl Fn(f64) -> Ellipsoid<M>,
    c: &CriticalSeed,
    win: &Window,
    opts: &TraceOptions,
) -> (Vec<LinePoint>, LineEnd) {
    let (xl, xh) = win.x_range();
    let h = opts.max_step * (xh - xl);
    let size = |v: [f64; 2]| match c.branch {
        Branch::TwoMinima => v[0].abs() + v[1].max(0.0).sqrt(),
        _ => v[0].abs(),
    };
    let mut pts = vec![c.point.clone()];
    let mut last_lambdas = c.point.lambdas.clone();
    let (mut x, mut g, mut v) = (c.point.x, c.point.gamma_r, c.v);
    loop {
        if pts.len() >= opts.max_points {
            return (pts, LineEnd::MaxPoints);
        }
        if !(x > xl && x < xh) {
            return (pts, LineEnd::WindowEdge);
        }
        let xn = (x + c.side * h).clamp(xl, xh);
        let Some((gn, vn)) = solve(&Local::new(&make(xn)), c.branch, g, v) else {
            return (pts, LineEnd::SeriesLimit);
        };
        let Some((kind, lambdas)) = series_kind(c.branch, vn, opts.minima.sphere_tol) else {
            return (pts, LineEnd::SeriesLimit);
        };
        if kind != c.kind || size(vn) > MAX_EPS || !same_branch(&last_lambdas, &lambdas) {
            return (pts, LineEnd::SeriesLimit);
        }
        (x, g, v) = (xn, gn, vn);
        last_lambdas.clone_from(&lambdas);
        pts.push(LinePoint {
            x,
            gamma_r: g,
            lambdas,
        });
        if !win.contains(x, g) {
            return (pts, LineEnd::LeftWindow);
        }
    }
}

/// Lines that emanate from the critical point but hug the window edge can slip between the
/// seed grid's nodes: each kind not yet in `lines` is seeded from the series solution next to
/// the critical point ([`critical_seeds`]) and traced on the full energy from the first seed
/// it confirms; where the full energy confirms none (|ε| ≲ 1e-2 all the way to the window
/// edge: the pancake side of κ̃_R = 0.6 is 0.034 wide in α̃), the series, exact there, traces
/// the line ([`series_march`]).
pub(crate) fn lines_from_critical_point<M: StrainEnergy, F: Fn(f64) -> Ellipsoid<M>>(
    make: &F,
    correctors: &Correctors<'_, M, F>,
    win: &Window,
    opts: &TraceOptions,
    lines: &mut Vec<TransitionLine>,
) {
    let (xspan, gspan) = win.spans();
    let seeds = critical_seeds(make, win, opts);
    let mut seeded: Vec<LineKind> = Vec::new();
    let found = |lines: &[TransitionLine], c: &CriticalSeed| {
        near_existing(lines, c.kind, c.point.x, c.point.gamma_r, win)
            || lines
                .iter()
                .any(|l| l.kind == c.kind && ends_near(l, &c.cp, win, 0.05))
    };
    let (first_order, spinodal) = (FirstOrder(correctors), Spinodal(correctors));
    for c in &seeds {
        if seeded.contains(&c.kind) || found(lines, c) {
            continue;
        }
        let (x, g, l) = (c.point.x, c.point.gamma_r, &c.point.lambdas);
        let solver: &dyn LineSolver = if matches!(c.kind, LineKind::Spinodal { .. }) {
            &spinodal
        } else {
            &first_order
        };
        let Some((g, l)) = solver.at_x(x, g, l).filter(|(_, f)| same_branch(l, f)) else {
            continue;
        };
        let (tx, tg) = ((x - c.cp.x) / xspan, (g - c.cp.gamma_r) / gspan);
        let n = tx.hypot(tg);
        seeded.push(c.kind);
        lines.push(continue_curve(
            c.kind,
            (x, g, l),
            (tx / n, tg / n),
            solver,
            win,
            opts,
        ));
    }
    for c in seeds.iter().rev() {
        if seeded.contains(&c.kind) || found(lines, c) {
            continue;
        }
        let (points, end) = series_march(make, c, win, opts);
        if points.len() >= 2 {
            seeded.push(c.kind);
            lines.push(TransitionLine {
                kind: c.kind,
                points,
                ends: [LineEnd::Seed, end],
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{MooneyRivlin, MooneyRivlinEllipsoid};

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

    const WIN: Window = Window {
        x: (0.0, 1.0),
        gamma: (-2.0, -6.0),
    };

    /// Eq. Location: γ̃* = −(5 + 24κ̃_R)/4, α̃* = (6/35)(5 − 8κ̃_R).
    fn location(k: f64) -> (f64, f64) {
        (6.0 / 35.0 * (5.0 - 8.0 * k), -(5.0 + 24.0 * k) / 4.0)
    }

    #[test]
    fn the_critical_point_is_found_in_the_window_at_its_closed_form() {
        let cp = critical_point_in(&mr(0.3), &WIN).unwrap();
        let (a, g) = location(0.3);
        assert!((cp.x - a).abs() < 1e-13 && (cp.gamma_r - g).abs() < 1e-12);
        assert_eq!(cp.lambdas, [1.0]);
        // Outside the window, or for an anisotropic body, there is none to close at.
        let narrow = Window {
            x: (0.5, 1.0),
            ..WIN
        };
        assert!(critical_point_in(&mr(0.3), &narrow).is_none());
        let aniso = |a: f64| Ellipsoid {
            lambda0: 1.05,
            ..mr(0.3)(a)
        };
        assert!(critical_point_in(&aniso, &WIN).is_none());
    }

    #[test]
    fn series_solutions_name_their_lines() {
        let fo = |low, high| LineKind::FirstOrder { low, high };
        let (k, l) = series_kind(Branch::SphereCoexistence, [-0.01, 0.0], 1e-8).unwrap();
        assert_eq!((k, l), (fo(Shape::Pancake, Shape::Sphere), vec![0.99, 1.0]));
        let (k, l) = series_kind(Branch::SphereCoexistence, [0.02, 0.0], 1e-8).unwrap();
        assert_eq!((k, l), (fo(Shape::Sphere, Shape::Worm), vec![1.0, 1.02]));
        let (k, _) = series_kind(Branch::Fold, [0.02, 0.0], 1e-8).unwrap();
        assert_eq!(k, LineKind::Spinodal { lost: Shape::Worm });
        // (s, q) = (0, 1e-4): the pair 1 ± 0.01 either side of the sphere.
        let (k, l) = series_kind(Branch::TwoMinima, [0.0, 1e-4], 1e-8).unwrap();
        assert_eq!(k, fo(Shape::Pancake, Shape::Worm));
        assert!((l[0] - 0.99).abs() < 1e-15 && (l[1] - 1.01).abs() < 1e-15);
        // No pair for q ≤ 0, and the sphere itself is no line.
        assert!(series_kind(Branch::TwoMinima, [0.0, 0.0], 1e-8).is_none());
        assert!(series_kind(Branch::Fold, [0.0, 0.0], 1e-8).is_none());
    }

    #[test]
    fn critical_seeds_are_exact_solutions_of_the_full_energy() {
        // Every seed, solved on the series, satisfies the full energy's own conditions: equal
        // energies and stationary stretches (first-order), F' = F'' = 0 (spinodal).
        let make = mr(0.3);
        let seeds = critical_seeds(&make, &WIN, &TraceOptions::default());
        let mut kinds: Vec<LineKind> = seeds.iter().map(|c| c.kind).collect();
        kinds.dedup();
        kinds.sort_by_key(|k| format!("{k:?}"));
        kinds.dedup();
        assert_eq!(kinds.len(), 5, "{kinds:?}");
        let (a_star, _) = location(0.3);
        let mut pair = Vec::new();
        for c in &seeds {
            let off = (c.point.x - a_star).abs();
            assert!(
                CRITICAL_SEED_OFFSETS
                    .iter()
                    .any(|&o| (off - o).abs() < 1e-12),
                "{off}"
            );
            let mut e = make(c.point.x);
            e.gamma_r = c.point.gamma_r;
            match (c.kind, c.point.lambdas.as_slice()) {
                (LineKind::FirstOrder { .. }, &[a, b]) => {
                    let (ea, eb) = (e.energy(a), e.energy(b));
                    let err = ((ea - eb) / ea).abs();
                    let slope = e.derivatives(a)[1].abs().max(e.derivatives(b)[1].abs());
                    if c.branch == Branch::TwoMinima {
                        // The pancake–worm pair sits either side of the sphere: the truncated
                        // series is exact only close in, and converges as p → p*.
                        pair.push((off, err, slope));
                    } else {
                        assert!(err < 1e-14 && slope < 1e-13, "{:?}: {err} {slope}", c.kind);
                    }
                }
                (LineKind::Spinodal { .. }, &[l]) => {
                    let d = e.derivatives(l);
                    assert!(
                        d[1].abs() < 1e-10 && d[2].abs() < 1e-8,
                        "{:?} {d:?}",
                        c.kind
                    );
                }
                other => panic!("{other:?}"),
            }
        }
        pair.sort_by(|a, b| b.0.total_cmp(&a.0));
        assert!(pair.len() >= 2);
        for w in pair.windows(2) {
            assert!(w[1].1 < w[0].1 && w[1].2 < w[0].2, "{pair:?}");
        }
        let nearest = pair[pair.len() - 1];
        assert!(nearest.1 < 1e-12 && nearest.2 < 1e-9, "{nearest:?}");
    }

    #[test]
    fn a_line_ending_near_the_critical_point_is_closed_on_it() {
        let make = mr(0.3);
        let opts = TraceOptions::default();
        let seeds = critical_seeds(&make, &WIN, &opts);
        let wp = LineKind::FirstOrder {
            low: Shape::Pancake,
            high: Shape::Worm,
        };
        // The worm–pancake seed nearest to the critical point (0.5 % of the window in p, 3 %
        // in window units: the line is steep), as a line's end.
        let c = seeds.iter().rfind(|c| c.kind == wp).unwrap();
        let far = LinePoint {
            x: c.point.x + 0.5 * c.side,
            ..c.point.clone()
        };
        let mut lines = [TransitionLine {
            kind: wp,
            points: vec![far, c.point.clone()],
            ends: [LineEnd::WindowEdge, LineEnd::Stalled],
        }];
        close_at_critical_point(&make, &WIN, &opts, &mut lines);
        let l = &lines[0];
        assert_eq!(l.ends, [LineEnd::WindowEdge, LineEnd::CriticalPoint]);
        let (a_star, g_star) = location(0.3);
        let last = &l.points[l.points.len() - 1];
        assert!((last.x - a_star).abs() < 1e-13 && (last.gamma_r - g_star).abs() < 1e-12);
        // The extension approaches p* monotonically, down to the gap and no closer, and its
        // pair of minima closes onto the sphere: λ_a < 1 < λ_b, λ_b − λ_a shrinking.
        let ext = &l.points[2..l.points.len() - 1];
        assert!(ext.len() > 10);
        for w in ext.windows(2) {
            assert!((w[1].x - a_star).abs() < (w[0].x - a_star).abs());
            assert!(w[1].lambdas[1] - w[1].lambdas[0] < w[0].lambdas[1] - w[0].lambdas[0]);
        }
        for p in ext {
            assert!((p.x - a_star).abs() >= NEAR_CRITICAL_GAP);
            assert!(p.lambdas[0] < 1.0 && p.lambdas[1] > 1.0);
        }
        // A line far from the critical point is left alone.
        let mut far_line = [TransitionLine {
            kind: wp,
            points: vec![LinePoint {
                x: 0.9,
                gamma_r: -2.5,
                lambdas: vec![0.7, 1.4],
            }],
            ends: [LineEnd::Stalled, LineEnd::Stalled],
        }];
        let before = far_line.clone();
        close_at_critical_point(&make, &WIN, &opts, &mut far_line);
        assert_eq!(far_line, before);
    }
}
