//! The hostile-parameter walk of the springs crate (docs/robustness.md): every material field,
//! λ_m and sweep setting over NaN, ±∞, −1, ±0, the smallest subnormal, 1e-300, 1e300 and
//! `f64::MAX`. Each is either refused with an `InvalidParameter` naming it, or accepted and then
//! gives an energy and gradient that are not NaN at the rest state and a relaxation that ends
//! with a report (never a panic); a relaxation whose energy or gradient is not finite says so
//! (`StopReason::NonFinite`, not converged).

use super::small_ball;
use elastocap_springs::solve::{Newton, NewtonOptions, StopReason};
use elastocap_springs::sweep::SweepOptions;
use elastocap_springs::{Error, Material, Model, Objective};

const VALUES: [f64; 12] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    -1.0,
    -0.0,
    0.0,
    5e-324,
    1e-300,
    0.5,
    1e300,
    f64::MAX,
    1.0,
];

fn named<T>(r: Result<T, Error>, field: &str) -> Option<T> {
    match r {
        Ok(v) => Some(v),
        Err(Error::InvalidParameter { name, .. }) => {
            assert_eq!(name, field, "the error names another parameter");
            None
        }
        Err(e) => panic!("{field}: unexpected error {e}"),
    }
}

#[test]
fn hostile_material_and_activity_are_refused_by_name_or_relaxed_with_a_report() {
    let mesh = small_ball(3);
    let base = Material::paper(0.4);
    let (mut refused, mut accepted, mut non_finite) = (0, 0, 0);
    for v in VALUES {
        let cases: [(&str, Material, f64); 5] = [
            ("k_m", Material { k_m: v, ..base }, 0.7),
            ("alpha_m", Material { alpha_m: v, ..base }, 0.7),
            ("kappa_m", Material { kappa_m: v, ..base }, 0.7),
            ("b_m", Material { b_m: v, ..base }, 0.7),
            ("lambda_m", base, v),
        ];
        for (field, m, lam) in cases {
            let what = format!("{field} = {v:e}");
            let Some(model) = named(Model::new(&mesh, m, Default::default(), lam), field) else {
                refused += 1;
                continue;
            };
            accepted += 1;
            let x = model.rest_positions().to_vec();
            let mut g = vec![0.0; x.len()];
            let f = model.gradient(&x, &mut g);
            assert!(!f.is_nan(), "{what}: F = {f}");
            assert!(g.iter().all(|v| !v.is_nan()), "{what}: NaN in the gradient");
            let mut y = x.clone();
            let opts = NewtonOptions {
                gradient_tol: 1e-8,
                max_iterations: 15,
                fixed: model.gauge_dofs(&x).unwrap(),
                lowest_eigenvalue: false,
                ..Default::default()
            };
            let mut newton = Newton::new(&model, opts).unwrap();
            match newton.minimize(&model, &mut y) {
                Ok(rep) => {
                    if rep.converged {
                        assert!(rep.energy.is_finite() && rep.gradient_inf <= 1e-8, "{what}");
                    }
                    if !(rep.energy.is_finite() && rep.gradient_inf.is_finite()) {
                        assert_eq!(rep.stop, StopReason::NonFinite, "{what}: {rep:?}");
                        non_finite += 1;
                    }
                    assert!(y.iter().all(|v| v.is_finite()), "{what}: x not finite");
                }
                // Only a Hessian no shift can factorise is an error; typed, named.
                Err(Error::LinearAlgebra { what: w }) => {
                    assert!(w.contains("not positive definite"), "{what}: {w}")
                }
                Err(e) => panic!("{what}: {e}"),
            }
            // Setting λ_m on an accepted model follows the same rule.
            let mut m2 = model.clone();
            if named(m2.set_lambda_m(v), "lambda_m").is_some() {
                assert_eq!(m2.lambda_m(), v);
            }
        }
    }
    // 5 fields × 12 values. Accepted: k_m ∈ {5e-324, 1e-300, 0.5, 1}; α_m, κ_m, B_m ∈ {−0, 0,
    // 5e-324, 1e-300, 0.5, 1} each; λ_m ∈ {0.5, 1}. Every accepted one relaxes to finite values.
    assert_eq!(
        (refused, accepted, non_finite),
        (36, 24, 0),
        "refused, accepted, marked non-finite"
    );
}

#[test]
fn hostile_sweep_settings_are_refused_by_name() {
    let ok = SweepOptions::default();
    ok.validate().unwrap();
    for v in VALUES {
        for (field, o) in [
            (
                "lambda_m.from",
                SweepOptions {
                    from: v,
                    ..ok.clone()
                },
            ),
            (
                "lambda_m.to",
                SweepOptions {
                    to: v,
                    ..ok.clone()
                },
            ),
            (
                "lambda_m.step",
                SweepOptions {
                    step: v,
                    min_step: v.min(ok.min_step).max(1e-300),
                    ..ok.clone()
                },
            ),
            (
                "max_shape_jump",
                SweepOptions {
                    max_shape_jump: v,
                    ..ok.clone()
                },
            ),
        ] {
            if let Err(e) = o.validate() {
                match e {
                    Error::InvalidParameter { name, .. } => assert!(
                        name == field || (field == "lambda_m.step" && name == "min_step"),
                        "{field} = {v:e}: names {name}"
                    ),
                    e => panic!("{field} = {v:e}: {e}"),
                }
            } else {
                // Accepted: a grid of at most 10⁶ + 1 points, never a loop without end.
                assert!(o.grid().len() <= 1_000_001, "{field} = {v:e}");
            }
        }
    }
}
