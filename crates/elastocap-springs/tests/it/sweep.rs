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
    // On this mesh the ball elongates steeply from λ_m ≈ 0.4 and snaps between 0.375 and 0.35
    // (small folds: at a finer resolution the long axis jumps by ~0.3 within 1e-4 of λ_m).
    // Measured: long axis 1.33 at 0.4, 3.56 at 0.35, 4.46 at 0.3.
    let axes = |r: &elastocap_springs::sweep::StepRecord| r.fit.as_ref().unwrap().semi_axes;
    let series: Vec<_> = recs
        .iter()
        .map(|r| (r.lambda_m, r.snap_through, r.fold, r.substeps, axes(r)))
        .collect();
    let at = |l: f64| recs.iter().find(|r| (r.lambda_m - l).abs() < 1e-9).unwrap();
    assert!(axes(at(0.45))[2] < 1.2, "{series:?}");
    assert!(axes(at(0.35))[2] > 2.0 * axes(at(0.4))[2], "{series:?}");
    // Refinement resolved the fast change: more than one relaxation in those steps.
    assert!(at(0.35).substeps > 1, "{series:?}");
    let snaps: Vec<_> = recs.iter().filter(|r| r.snap_through).collect();
    assert!(!snaps.is_empty(), "{series:?}");
    let (hi, lo) = snaps[0].fold.unwrap();
    assert!(hi > lo && hi - lo <= 0.05 / 8.0 + 1e-12, "{series:?}");
    assert!(lo >= 0.35 && hi <= 0.4, "{series:?}");

    // The same branch at 1/50 of the step: its first fold lies in the coarse bracket (of width
    // at most 1e-3/8), and the long axis jumps by more than 0.1 over the 1e-3 grid step that
    // holds it (a rate above 100, against the smooth branch's 20–60 per unit λ_m).
    let mut fine_model = Model::new(&mesh, Material::paper(0.4), r2(), 1.0).unwrap();
    let mut y = fine_model.rest_positions().to_vec();
    let to_04 = SweepOptions {
        to: 0.4,
        ..opts.clone()
    };
    sweep(&mut fine_model, &mut y, &to_04, |_, _| Ok(())).unwrap();
    let fine = SweepOptions {
        from: 0.4,
        to: 0.35,
        step: 0.001,
        min_step: 0.001 / 16.0,
        stop_after_snap: true,
        ..Default::default()
    };
    let frecs = sweep(&mut fine_model, &mut y, &fine, |_, _| Ok(())).unwrap();
    let k = frecs
        .iter()
        .position(|r| r.snap_through)
        .expect("a fine fold");
    let (fh, fl) = frecs[k].fold.unwrap();
    assert!(fh - fl <= 0.001 / 8.0 + 1e-12);
    assert!(
        fl >= lo - 1e-12 && fh <= hi + 1e-12,
        "fine fold {fh}..{fl} outside {hi}..{lo}"
    );
    let jump = axes(&frecs[k])[2] - axes(&frecs[k - 1])[2];
    assert!(jump > 0.1, "long-axis jump across the fine fold: {jump}");
    let end = recs.last().unwrap();
    assert!(axes(end)[2] / axes(end)[0] > 3.0, "{series:?}");
    assert!((model.lambda_m() - 0.3).abs() < 1e-12);
}

#[test]
fn a_sweep_resumed_from_a_saved_state_repeats_the_uninterrupted_one_bit_for_bit() {
    // Through the steep elongation below λ_m = 0.4 (refined sub-steps whose jump test needs the
    // previous shape) and back up: the resumed sweep must rebuild the carried state exactly.
    use elastocap_springs::sweep::{SweepStart, sweep_from};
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
        let from = SweepStart {
            index: start,
            sub_step: full[start - 1].next_sub_step,
        };
        let rest_of = sweep_from(&mut m, &mut y, &opts, from, |_, _| Ok(())).unwrap();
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
    let beyond = SweepStart {
        index: 10,
        sub_step: 0.05,
    };
    assert!(sweep_from(&mut model, &mut y, &opts, beyond, |_, _| Ok(())).is_err());
    let no_sub_step = SweepStart {
        index: 2,
        sub_step: 0.0,
    };
    assert!(sweep_from(&mut model, &mut y, &opts, no_sub_step, |_, _| Ok(())).is_err());
}
