//! Phase diagrams and transition lines: lines against independent bisection of the phase
//! boundary, spinodal conditions, the meeting at the critical point.

use elastocap_shape::{
    Ellipsoid, LineKind, MinimaOptions, MooneyRivlin, NEAR_CRITICAL_GAP, Phase, Shape, Tps,
    TraceOptions, TransitionLine, Window, critical_point, first_order_point, phase_grid,
    spinodal_point, transition_lines,
};

fn mr(kappa_r: f64, lambda0: f64) -> impl Fn(f64) -> Ellipsoid<MooneyRivlin> + Sync {
    move |alpha| Ellipsoid {
        material: MooneyRivlin { alpha },
        kappa_r,
        gamma_r: 0.0,
        lambda0,
    }
}

fn fig3b_lines() -> Vec<TransitionLine> {
    let win = Window {
        x: (0.0, 1.0),
        gamma: (-2.0, -6.0),
    };
    transition_lines(mr(0.3, 1.0), &win, &TraceOptions::default()).unwrap()
}

fn global_shape(e: &Ellipsoid<MooneyRivlin>, g: f64) -> Shape {
    let mut e = *e;
    e.gamma_r = g;
    e.minima(&MinimaOptions::default())
        .unwrap()
        .global_minimum()
        .unwrap()
        .shape
}

/// Lines are traced to 1e-8 in |γ̃_R|.
const LINE_TOL: f64 = 1e-8;

#[test]
fn the_three_first_order_lines_meet_at_the_critical_point() {
    let lines = fig3b_lines();
    let (gs, as_) = critical_point(0.3).unwrap();
    let first_order: Vec<&TransitionLine> = lines
        .iter()
        .filter(|l| matches!(l.kind, LineKind::FirstOrder { .. }))
        .collect();
    let kinds: Vec<LineKind> = first_order.iter().map(|l| l.kind).collect();
    for want in [
        (Shape::Pancake, Shape::Sphere),
        (Shape::Sphere, Shape::Worm),
        (Shape::Pancake, Shape::Worm),
    ] {
        let k = LineKind::FirstOrder {
            low: want.0,
            high: want.1,
        };
        assert_eq!(kinds.iter().filter(|&&x| x == k).count(), 1, "{kinds:?}");
    }
    for l in first_order {
        let ends = [&l.points[0], l.points.last().unwrap()];
        assert!(
            ends.iter()
                .any(|p| (p.x - as_).abs() < 1e-12 && (p.gamma_r - gs).abs() < 1e-12),
            "{:?} does not end at the critical point",
            l.kind
        );
    }
}

#[test]
fn first_order_points_match_bisection_of_the_global_phase() {
    let lines = fig3b_lines();
    let make = mr(0.3, 1.0);
    for l in lines
        .iter()
        .filter(|l| matches!(l.kind, LineKind::FirstOrder { .. }))
    {
        // A few points away from the critical point, where the two minima are distinct enough
        // for a bisection on the global shape ±1e-4 in γ̃ (the near-critical points are checked
        // in `lines_are_continued_to_the_critical_point`).
        let (gs, as_) = critical_point(0.3).unwrap();
        for p in l
            .points
            .iter()
            .filter(|p| {
                p.lambdas.len() == 2 && (p.x - as_).abs().hypot((p.gamma_r - gs) / 4.0) > 0.02
            })
            .step_by(17)
        {
            let e = make(p.x);
            // Equal energies of two distinct minima.
            let mut eg = e;
            eg.gamma_r = p.gamma_r;
            let (fa, fb) = (eg.energy(p.lambdas[0]), eg.energy(p.lambdas[1]));
            assert!((fa - fb).abs() < 1e-11 * fa.abs(), "{p:?}");
            // Independent: bisect γ̃ for the change of global shape at this p.
            let (mut lo, mut hi) = (p.gamma_r + 1e-4, p.gamma_r - 1e-4);
            let s_lo = global_shape(&e, lo);
            assert_ne!(s_lo, global_shape(&e, hi), "{p:?}");
            for _ in 0..40 {
                let m = 0.5 * (lo + hi);
                if global_shape(&e, m) == s_lo {
                    lo = m;
                } else {
                    hi = m;
                }
            }
            assert!(
                (0.5 * (lo + hi) - p.gamma_r).abs() < LINE_TOL,
                "{p:?} vs {lo}"
            );
        }
    }
}

#[test]
fn spinodal_points_are_inflection_stationary_points() {
    let lines = fig3b_lines();
    let make = mr(0.3, 1.0);
    let mut n = 0;
    for l in lines
        .iter()
        .filter(|l| matches!(l.kind, LineKind::Spinodal { .. }))
    {
        for p in l.points.iter().filter(|p| p.lambdas[0] != 1.0) {
            let mut e = make(p.x);
            e.gamma_r = p.gamma_r;
            let d = e.derivatives(p.lambdas[0]);
            // F' and F'' are O(10) sums cancelling to zero: rounding ~1e-13.
            assert!(d[1].abs() < 1e-11 && d[2].abs() < 1e-10, "{p:?}: {d:?}");
            n += 1;
        }
    }
    assert!(n > 50);
}

#[test]
fn sphere_stability_is_a2_zero() {
    let lines = fig3b_lines();
    let l = lines
        .iter()
        .find(|l| l.kind == LineKind::SphereStability)
        .unwrap();
    for p in &l.points {
        assert!((p.gamma_r + (5.0 + 24.0 * 0.3) / 4.0).abs() < 1e-12);
    }
}

#[test]
fn anisotropy_splits_the_critical_point() {
    // λ₀ > 1: no sphere, no critical point at α̃* any more; the worm grows smoothly from the
    // initial shape, and the pancake is reached only through a first-order line.
    let win = Window {
        x: (0.0, 1.0),
        gamma: (-2.0, -6.0),
    };
    let opts = TraceOptions {
        seeds: (8, 40),
        ..Default::default()
    };
    let lines = transition_lines(mr(0.3, 1.05), &win, &opts).unwrap();
    assert!(lines.iter().all(|l| l.kind != LineKind::SphereStability));
    assert!(lines.iter().any(|l| l.kind
        == LineKind::FirstOrder {
            low: Shape::Pancake,
            high: Shape::Worm
        }));
    assert!(!lines.iter().any(|l| matches!(
        l.kind,
        LineKind::FirstOrder {
            low: Shape::Sphere,
            ..
        } | LineKind::FirstOrder {
            high: Shape::Sphere,
            ..
        }
    )));
}

#[test]
fn phase_grid_agrees_with_pointwise_minima() {
    let xs = [0.05, 0.45, 0.9];
    let gs = [-2.5, -3.04, -3.3, -5.0];
    let make = mr(0.3, 1.0);
    let g = phase_grid(&make, &xs, &gs, &MinimaOptions::default()).unwrap();
    for (iy, &gm) in gs.iter().enumerate() {
        for (ix, &x) in xs.iter().enumerate() {
            let want = Phase::Minimum(global_shape(&make(x), gm));
            assert_eq!(g.phases[iy * xs.len() + ix], want, "{x} {gm}");
        }
    }
    assert_eq!(g.phases[0], Phase::Minimum(Shape::Sphere));
    assert_eq!(g.phases[3 * 3], Phase::Minimum(Shape::Pancake));
    assert_eq!(g.phases[3 * 3 + 2], Phase::Minimum(Shape::Worm));
}

#[test]
fn phase_grid_rejects_bad_parameters() {
    let make = mr(-0.1, 1.0);
    assert!(phase_grid(&make, &[0.5], &[-3.0], &MinimaOptions::default()).is_err());
    let make = mr(0.3, 1.0);
    assert!(phase_grid(&make, &[1.5], &[-3.0], &MinimaOptions::default()).is_err());
    assert!(phase_grid(&make, &[0.5], &[f64::NAN], &MinimaOptions::default()).is_err());
}

/// The Landau coefficients $(A_2, A_3, A_4, A_5)$ of the body at γ̃ about the sphere.
fn a_k(e: &Ellipsoid<MooneyRivlin>, g: f64) -> [f64; 4] {
    let mut e = *e;
    e.gamma_r = g;
    let c = e.energy_t(Tps::<6>::variable(1.0)).c;
    [c[2], c[3], c[4], c[5]]
}

#[test]
fn lines_are_continued_to_the_critical_point() {
    let lines = fig3b_lines();
    let (gs, as_) = critical_point(0.3).unwrap();
    let make = mr(0.3, 1.0);
    // Window units: α̃ span 1, γ̃ span 4.
    let dist = |p: &elastocap_shape::LinePoint| (p.x - as_).abs().hypot((p.gamma_r - gs) / 4.0);
    for l in lines.iter().filter(|l| l.kind != LineKind::SphereStability) {
        let n = l.points.len();
        let (near, before) = if dist(&l.points[0]) < dist(&l.points[n - 1]) {
            (&l.points[0], &l.points[1])
        } else {
            (&l.points[n - 1], &l.points[n - 2])
        };
        assert!(dist(near) < 1e-14, "{:?}", l.kind);
        // The last solved point is within the series continuation's gap (its last geometric
        // step may overshoot the gap by at most a factor 2).
        let d = dist(before);
        assert!(
            d < 2.0 * NEAR_CRITICAL_GAP * 25.0 && before.lambdas != [1.0],
            "{:?}: {d:e}",
            l.kind
        );
        // Traced, not closed by a segment: many solved points within 1 % of the critical point.
        let close = l
            .points
            .iter()
            .filter(|p| dist(p) < 0.01 && dist(p) > 0.0)
            .count();
        assert!(close >= 10, "{:?}: {close}", l.kind);

        for p in l.points.iter().filter(|p| dist(p) < 0.02 && dist(p) > 0.0) {
            let mut e = make(p.x);
            e.gamma_r = p.gamma_r;
            // Full-energy stationarity (O(10) terms cancelling: rounding ~1e-13).
            for &lam in &p.lambdas {
                if lam != 1.0 {
                    assert!(e.derivatives(lam)[1].abs() < 1e-11, "{p:?}");
                }
            }
            let a = a_k(&make(p.x), p.gamma_r);
            let eps = p
                .lambdas
                .iter()
                .map(|l| (l - 1.0).abs())
                .fold(0.0, f64::max);
            // A₂ ~ uε² cancels from O(10) terms: below ε ~ 1e-4 the test's own A₂ loses digits.
            if eps < 1e-4 {
                continue;
            }
            match l.kind {
                LineKind::FirstOrder { low, high }
                    if low == Shape::Sphere || high == Shape::Sphere =>
                {
                    let (fa, fb) = (e.energy(p.lambdas[0]), e.energy(p.lambdas[1]));
                    assert!((fa - fb).abs() < 1e-11 * fa.abs(), "{p:?}");
                    // Landau: r = w²/(4u), i.e. A₂A₄/A₃² → 1/4, with O(ε) corrections.
                    let ratio = a[0] * a[2] / (a[1] * a[1]);
                    assert!((ratio - 0.25).abs() < 20.0 * eps, "{p:?}: {ratio}");
                }
                LineKind::FirstOrder { .. } => {
                    let (fa, fb) = (e.energy(p.lambdas[0]), e.energy(p.lambdas[1]));
                    assert!((fa - fb).abs() < 1e-11 * fa.abs(), "{p:?}");
                    // Landau with the quintic term v = A₅: r = −2u d², w = v d², so
                    // A₃/A₂ → A₅/(2A₄) (the line is not w = 0).
                    let want = a[3] / (2.0 * a[2]);
                    assert!(
                        (a[1] / a[0] - want).abs() < 20.0 * eps * want.abs(),
                        "{p:?}"
                    );
                }
                LineKind::Spinodal { .. } => {
                    // Landau: r = 9w²/(32u).
                    let ratio = a[0] * a[2] / (a[1] * a[1]);
                    assert!((ratio - 9.0 / 32.0).abs() < 20.0 * eps, "{p:?}: {ratio}");
                }
                LineKind::SphereStability => unreachable!(),
            }
        }
    }
}

#[test]
fn series_continuation_agrees_with_the_full_energy_solvers() {
    // Where the full-energy correctors still work (1e-3 to 2e-2 from the critical point), the
    // series points must be their fixed points: Newton on the full energy from a series point
    // moves γ̃ by less than 1e-10 (the series is exact to ~1e-14 there).
    let lines = fig3b_lines();
    let (gs, as_) = critical_point(0.3).unwrap();
    let make = mr(0.3, 1.0);
    let dist = |p: &elastocap_shape::LinePoint| (p.x - as_).abs().hypot((p.gamma_r - gs) / 4.0);
    let mut checked = 0;
    for l in lines.iter().filter(|l| l.kind != LineKind::SphereStability) {
        for p in l.points.iter().filter(|p| dist(p) > 1e-3 && dist(p) < 0.02) {
            let e = make(p.x);
            let mut eg = e;
            eg.gamma_r = p.gamma_r;
            let area_slope = |l: f64| eg.parts(Tps::<2>::variable(l)).1.c[1];
            // The full-energy solvers are ill-conditioned here: γ̃ is found from a difference of
            // O(10) energies (or slopes) divided by the area difference ΔS (or S'), so their own
            // rounding error is ~64 ε_mach·|F|/|ΔS|; compare within that, never worse than 1e-10.
            let (got, cond) = match *p.lambdas.as_slice() {
                [a, b] => (
                    first_order_point(&e, p.gamma_r, a, b, 1e-12).map(|r| r.0),
                    64.0 * f64::EPSILON * eg.energy(a).abs()
                        / (eg.parts(a).1 - eg.parts(b).1).abs(),
                ),
                [x] => (
                    spinodal_point(&e, x, 1e-12).map(|r| r.0),
                    64.0 * f64::EPSILON * 30.0 / area_slope(x).abs(),
                ),
                _ => (None, 0.0),
            };
            if let Some(g) = got {
                let tol = 1e-11 + cond;
                assert!(
                    (g - p.gamma_r).abs() < tol,
                    "{:?} {p:?}: {g} tol {tol:e}",
                    l.kind
                );
                if tol <= 1e-10 {
                    checked += 1;
                }
            }
        }
    }
    assert!(checked >= 8, "{checked}");
}

#[test]
fn critical_end_point_obeys_the_landau_scaling() {
    // Eq. LandauFreeEnergy with h: F' = F'' = F''' = 0 at r = 3w²/(8u), h = w³/(16u²),
    // ε_c = w/(4u); corrections are O(ε_c) ~ (λ₀ − 1)^{1/3}: 4e-3 at λ₀ − 1 = ±1e-7.
    for l0 in [1.0 + 1e-7, 1.0 - 1e-7] {
        let make = mr(0.3, l0);
        let c = elastocap_shape::critical_end_point_along(&make, 0.0, 1.0, 1e-13).unwrap();
        let mut e = make(c.parameter);
        e.gamma_r = c.gamma_r;
        let d = e.derivatives(c.lambda);
        assert!(
            d[1].abs() < 1e-12 && d[2].abs() < 1e-10 && d[3].abs() < 1e-8,
            "{d:?}"
        );
        let l = e.landau();
        let eps = c.lambda - 1.0;
        assert!(eps.abs() > 1e-4 && eps.abs() < 1e-2, "{eps}");
        assert!(
            (l.r * l.u / (l.w * l.w) - 3.0 / 8.0).abs() < 10.0 * eps.abs(),
            "{l:?}"
        );
        assert!(
            (l.h * l.u * l.u / l.w.powi(3) - 1.0 / 16.0).abs() < 2.0 * eps.abs(),
            "{l:?}"
        );
        assert!(
            (eps * 4.0 * l.u / l.w - 1.0).abs() < 20.0 * eps.abs(),
            "{l:?}"
        );
        // It is the end of the first-order line: just beyond it (towards the sphere's critical
        // point) a pancake and a worm coexist, so the line continues on that side.
        let (_, a_star) = critical_point(0.3).unwrap();
        assert!((c.parameter - a_star).abs() < 0.05);
    }
    // λ₀ = 1 is the symmetric case of `critical_point_along`.
    assert!(elastocap_shape::critical_end_point_along(mr(0.3, 1.0), 0.0, 1.0, 1e-13).is_err());
    // At λ₀ = 1.05 the end point has left the physical range α̃ ∈ [0, 1].
    let e = elastocap_shape::critical_end_point_along(mr(0.3, 1.05), 0.0, 1.0, 1e-13);
    assert!(matches!(
        e,
        Err(elastocap_shape::Error::InvalidParameter { name: "alpha", .. })
    ));
}

/// Every line that meets at the critical point for λ₀ = 1 (sphere–pancake, sphere–worm and
/// pancake–worm coexistence, pancake and worm spinodals) is found on the coarse seed grid of
/// the quick scenes, even where it hugs the window edge (κ̃_R = 0.6: the pancake–worm line
/// leaves the critical point close to α̃ = 0), and each ends exactly at the critical point.
/// (For κ̃_R > 5/8 the critical point has α̃* < 0, outside the physical window: κ̃_R = 0.9
/// gives α̃* = −0.377.)
#[test]
fn all_five_lines_meet_at_the_critical_point_on_a_coarse_seed_grid() {
    let win = Window {
        x: (0.0, 1.0),
        gamma: (-1.0, -6.0),
    };
    let opts = TraceOptions {
        max_step: 0.03,
        seeds: (6, 30),
        ..Default::default()
    };
    let fo = |low, high| LineKind::FirstOrder { low, high };
    let want = [
        fo(Shape::Pancake, Shape::Sphere),
        fo(Shape::Sphere, Shape::Worm),
        fo(Shape::Pancake, Shape::Worm),
        LineKind::Spinodal {
            lost: Shape::Pancake,
        },
        LineKind::Spinodal { lost: Shape::Worm },
    ];
    // κ̃_R = 0.62: α̃* = 0.007, every line on the pancake side is shorter than one seed cell.
    for k in [0.3, 0.45, 0.6, 0.62] {
        let lines = transition_lines(mr(k, 1.0), &win, &opts).unwrap();
        let (gs, as_) = critical_point(k).unwrap();
        // Window units: α̃ span 1, γ̃ span 5.
        let dist = |p: &elastocap_shape::LinePoint| (p.x - as_).abs().hypot((p.gamma_r - gs) / 5.0);
        for kind in want {
            let at_cp = lines
                .iter()
                .filter(|l| l.kind == kind)
                .filter(|l| {
                    let (a, b) = (&l.points[0], l.points.last().unwrap());
                    dist(a).min(dist(b)) < 1e-14
                })
                .count();
            let kinds: Vec<LineKind> = lines.iter().map(|l| l.kind).collect();
            assert_eq!(at_cp, 1, "κ̃_R = {k}: {kind:?} in {kinds:?}");
        }
    }
}
