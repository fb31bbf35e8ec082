//! The continuation: every step converges down to λ_m = 0.3, through a snap-through; the grid
//! and its validation; hysteresis legs.

use super::small_ball;
use elastocap_springs::sweep::{Branch, SweepOptions, sweep};
use elastocap_springs::{Conventions, Material, Model, SpringConstant};

fn r2() -> Conventions {
    Conventions {
        spring_constant: SpringConstant::RestLengthSquared,
        ..Default::default()
    }
}

#[test]
fn grid_is_inclusive_and_hysteresis_goes_back() {
    let o = SweepOptions {
        from: 1.0,
        to: 0.3,
        step: 0.1,
        back: true,
        ..Default::default()
    };
    let g = o.grid();
    assert_eq!(g.len(), 8 + 7);
    assert!((g[7].0 - 0.3).abs() < 1e-12 && g[7].1 == Branch::Forward);
    assert!((g[14].0 - 1.0).abs() < 1e-12 && g[14].1 == Branch::Back);
    for bad in [
        SweepOptions {
            step: 0.0,
            ..Default::default()
        },
        SweepOptions {
            to: 0.0,
            ..Default::default()
        },
        SweepOptions {
            step: 1e-9,
            ..Default::default()
        },
        SweepOptions {
            min_step: 1.0,
            ..Default::default()
        },
    ] {
        assert!(bad.validate().is_err(), "{bad:?}");
    }
}

#[test]
fn a_sweep_to_lambda_m_0_3_converges_at_every_step_through_the_snap_through() {
    // A small ball (≈ 110 vertices) at the paper's parameters snaps into a worm near
    // λ_m ≈ 0.43 and keeps elongating.
    let mesh = small_ball(21);
    let mut model = Model::new(&mesh, Material::paper(0.4), r2(), 1.0).unwrap();
    let mut x = model.rest_positions().to_vec();
    let opts = SweepOptions {
        step: 0.05,
        min_step: 0.05 / 16.0,
        ..Default::default()
    };
    let mut seen = 0;
    let recs = sweep(&mut model, &mut x, &opts, |r, xs| {
        assert_eq!(xs.len(), 3 * mesh.vertices.len());
        assert_eq!(r.index, seen);
        seen += 1;
        Ok(())
    })
    .unwrap();
    assert_eq!(recs.len(), 15);
    for r in &recs {
        assert!(r.report.converged, "λ_m = {}: {:?}", r.lambda_m, r.report);
        assert!(r.report.gradient_inf <= 1e-8);
        assert_eq!(r.inverted_cells, 0, "λ_m = {}", r.lambda_m);
    }
    assert!(
        !recs[0].snap_through,
        "the first step has no previous shape to jump from"
    );
    let snaps: Vec<f64> = recs
        .iter()
        .filter(|r| r.snap_through)
        .map(|r| r.lambda_m)
        .collect();
    assert!(
        !snaps.is_empty(),
        "no snap-through found: {:?}",
        recs.iter()
            .map(|r| (
                r.lambda_m,
                r.substeps,
                r.fit.as_ref().map(|f| f.semi_axes).ok()
            ))
            .collect::<Vec<_>>()
    );
    let first = recs.iter().find(|r| r.snap_through).unwrap();
    let (lo, hi) = first.fold.unwrap();
    assert!(
        lo > hi && lo - hi <= 0.05 / 8.0 + 1e-12,
        "fold bracket {lo}..{hi}"
    );
    // Before the fold the ball is nearly spherical, after it clearly not.
    let axes = |r: &elastocap_springs::sweep::StepRecord| r.fit.as_ref().unwrap().semi_axes;
    let before = recs.iter().rev().find(|r| r.lambda_m > lo + 1e-9).unwrap();
    let series: Vec<_> = recs
        .iter()
        .map(|r| (r.lambda_m, r.snap_through, axes(r)))
        .collect();
    // Measured on this mesh: long axis 1.33 at λ_m = 0.4, 3.56 at 0.35 (a worm), 4.46 at 0.3.
    assert!(axes(before)[2] < 1.5, "{series:?}");
    assert!(axes(first)[2] > 1.5 * axes(before)[2], "{series:?}");
    let end = recs.last().unwrap();
    assert!(axes(end)[2] / axes(end)[0] > 3.0, "{series:?}");
    assert!((model.lambda_m() - 0.3).abs() < 1e-12);
}
