//! Phase diagrams and transition lines: lines against independent bisection of the phase
//! boundary, spinodal conditions, the meeting at the critical point.

use elastocap_shape::{
    Ellipsoid, LineKind, MinimaOptions, MooneyRivlin, Phase, Shape, TraceOptions, TransitionLine,
    Window, critical_point, phase_grid, transition_lines,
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

/// The contract asks for lines to 1e-8 in |γ̃_R|.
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
        // A few points away from the critical point (the closing segment is not a solve).
        for p in l.points.iter().filter(|p| p.lambdas.len() == 2).step_by(17) {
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
