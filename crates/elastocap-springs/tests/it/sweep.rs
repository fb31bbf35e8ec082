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
fn a_sweep_to_lambda_m_0_3_converges_at_every_step_through_the_shape_change() {
    // A small ball (≈ 110 vertices) at the paper's parameters turns into a worm below
    // λ_m ≈ 0.4 and keeps elongating.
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
    // On this mesh the ball elongates steeply but continuously between λ_m = 0.4 and 0.35 (the
    // jump halves with the sub-step: 1.88, 0.89, 0.18 over 0.05, 0.025, 0.0125), so it is not
    // called a snap-through; the 664-vertex ball's fold is checked by the regression
    // `springs.fitted_kappa_r`. Measured: long axis 1.33 at 0.4, 3.56 at 0.35, 4.46 at 0.3.
    let axes = |r: &elastocap_springs::sweep::StepRecord| r.fit.as_ref().unwrap().semi_axes;
    let series: Vec<_> = recs
        .iter()
        .map(|r| (r.lambda_m, r.snap_through, r.substeps, axes(r)))
        .collect();
    let at = |l: f64| recs.iter().find(|r| (r.lambda_m - l).abs() < 1e-9).unwrap();
    assert!(recs.iter().all(|r| !r.snap_through), "{series:?}");
    assert!(axes(at(0.45))[2] < 1.2, "{series:?}");
    assert!(axes(at(0.35))[2] > 2.0 * axes(at(0.4))[2], "{series:?}");
    // Refinement resolved the fast change: more than one relaxation in those steps.
    assert!(at(0.35).substeps > 1, "{series:?}");
    let end = recs.last().unwrap();
    assert!(axes(end)[2] / axes(end)[0] > 3.0, "{series:?}");
    assert!((model.lambda_m() - 0.3).abs() < 1e-12);
}

#[test]
fn a_sweep_resumed_from_a_saved_state_repeats_the_uninterrupted_one_bit_for_bit() {
    // Through the steep elongation below λ_m = 0.4 (refined sub-steps whose jump test needs the
    // previous shape) and back up: the resumed sweep must rebuild the carried state exactly.
    use elastocap_springs::sweep::sweep_from;
    let mesh = small_ball(21);
    let mut model = Model::new(&mesh, Material::paper(0.4), r2(), 1.0).unwrap();
    let rest = model.rest_positions().to_vec();
    let mut opts = SweepOptions {
        from: 0.5,
        to: 0.3,
        step: 0.05,
        min_step: 0.05 / 16.0,
        back: true,
        ..Default::default()
    };
    opts.newton.fixed = model.gauge_dofs(&rest).unwrap();
    let mut x = rest.clone();
    let mut states = Vec::new();
    let full = sweep(&mut model, &mut x, &opts, |_, xs| {
        states.push(xs.to_vec());
        Ok(())
    })
    .unwrap();
    assert_eq!(full.len(), 9);
    assert!(full.iter().any(|r| r.substeps > 1), "no refined step");
    for start in [2, 5, 9] {
        let mut m = Model::new(&mesh, Material::paper(0.4), r2(), 1.0).unwrap();
        let mut y = states[start - 1].clone();
        let rest_of = sweep_from(&mut m, &mut y, &opts, start, |_, _| Ok(())).unwrap();
        assert_eq!(rest_of.len(), full.len() - start);
        for (a, b) in full[start..].iter().zip(&rest_of) {
            assert_eq!(a.index, b.index);
            assert_eq!(a.lambda_m.to_bits(), b.lambda_m.to_bits());
            assert_eq!((a.substeps, a.iterations), (b.substeps, b.iterations));
            assert_eq!(
                a.energies.total().to_bits(),
                b.energies.total().to_bits(),
                "step {}",
                a.index
            );
            assert_eq!(
                a.report.gradient_inf.to_bits(),
                b.report.gradient_inf.to_bits()
            );
        }
        assert!(y.iter().zip(&x).all(|(a, b)| a.to_bits() == b.to_bits()));
    }
    let mut y = x.clone();
    assert!(sweep_from(&mut model, &mut y, &opts, 10, |_, _| Ok(())).is_err());
}
