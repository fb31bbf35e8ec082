//! Ellipsoid energies against the mpmath reference, Eq. EllipsoidTaylor, Eq. Location,
//! Eq. LandauFreeEnergy/EllipsoidLandau and Eq. GentExpansion.

use elastocap_shape::{
    Ellipsoid, GentEllipsoid, MooneyRivlin, MooneyRivlinEllipsoid, NeoHookean, Tps, critical_point,
    ellipsoid_area, ellipsoid_bending, gent_critical_point,
};
use serde_json::Value;
use std::f64::consts::PI;

/// Closed forms in double precision: a handful of elementary operations each rounding once,
/// the asin/atanh ratios to ~1 ulp; 1e-13 relative leaves room for ~400 ulp, far tighter than
/// any modelling error, and far looser than the 50-digit reference.
const REF_REL: f64 = 1e-13;

fn reference() -> Value {
    let text = include_str!("../../data/ellipsoid-reference.json");
    serde_json::from_str(text).unwrap()
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1.0)
}

#[test]
fn geometry_matches_mpmath_from_1e_minus_3_to_1e3() {
    for row in reference()["geometry"].as_array().unwrap() {
        let l = row["stretch"].as_f64().unwrap();
        let (a, b) = (
            row["area"].as_f64().unwrap(),
            row["bending"].as_f64().unwrap(),
        );
        assert!(
            close(ellipsoid_area(l), a, REF_REL),
            "area {l}: {} vs {a}",
            ellipsoid_area(l)
        );
        assert!(
            close(ellipsoid_bending(l), b, REF_REL),
            "bending {l}: {} vs {b}",
            ellipsoid_bending(l)
        );
    }
}

#[test]
fn energies_match_mpmath() {
    let r = reference();
    for row in r["mooney_rivlin"].as_array().unwrap() {
        let g = |k: &str| row[k].as_f64().unwrap();
        let e = MooneyRivlinEllipsoid {
            alpha: g("alpha"),
            kappa_r: g("kappa_r"),
            gamma_r: g("gamma_r"),
            lambda0: g("lambda0"),
        };
        assert!(close(e.energy(g("lambda")), g("energy"), REF_REL), "{row}");
    }
    for row in r["gent"].as_array().unwrap() {
        let g = |k: &str| row[k].as_f64().unwrap();
        let e = GentEllipsoid {
            beta: g("beta"),
            kappa_r: g("kappa_r"),
            gamma_r: g("gamma_r"),
            lambda0: g("lambda0"),
        };
        assert!(close(e.energy(g("lambda")), g("energy"), REF_REL), "{row}");
    }
}

/// mpmath.taylor differentiates numerically at 50 digits; its 4th coefficient is good to ~1e-30.
/// Our Tps coefficients carry the rounding of the closed forms amplified by the composition, a
/// few hundred ulp on O(10) numbers.
const TAYLOR_ABS: f64 = 1e-12;

#[test]
fn taylor_coefficients_including_h_match_mpmath() {
    for row in reference()["taylor"].as_array().unwrap() {
        let g = |k: &str| row[k].as_f64().unwrap();
        let want: Vec<f64> = row["coefficients"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let got: [f64; 5] = if row["model"] == "gent" {
            GentEllipsoid {
                beta: g("beta"),
                kappa_r: g("kappa_r"),
                gamma_r: g("gamma_r"),
                lambda0: g("lambda0"),
            }
            .taylor::<5>(1.0)
        } else {
            MooneyRivlinEllipsoid {
                alpha: g("alpha"),
                kappa_r: g("kappa_r"),
                gamma_r: g("gamma_r"),
                lambda0: g("lambda0"),
            }
            .taylor::<5>(1.0)
        };
        for k in 0..5 {
            assert!(
                (got[k] - want[k]).abs() < TAYLOR_ABS * want[k].abs().max(1.0),
                "{row} k={k}: {} vs {}",
                got[k],
                want[k]
            );
        }
    }
}

fn a_paper(alpha: f64, gamma: f64, kappa: f64) -> [f64; 3] {
    [
        2.0 / 5.0 * PI * (4.0 * gamma + 24.0 * kappa + 5.0),
        -4.0 * PI / 105.0 * (35.0 * alpha + 52.0 * gamma + 360.0 * kappa + 35.0),
        2.0 / 105.0 * PI * (105.0 * alpha + 110.0 * gamma + 1056.0 * kappa + 70.0),
    ]
}

/// Eq. EllipsoidTaylor is exact rational multiples of π; our coefficients differ by rounding only.
const EXACT_TOL: f64 = 1e-13;

#[test]
fn taylor_matches_eq_ellipsoid_taylor_including_edges() {
    for &alpha in &[0.0, 0.3, 1.0] {
        for &gamma in &[0.0, -1.5, -4.0, 2.0] {
            for &kappa in &[0.0, 0.3, 1.2] {
                let e = MooneyRivlinEllipsoid {
                    alpha,
                    kappa_r: kappa,
                    gamma_r: gamma,
                    lambda0: 1.0,
                };
                let c = e.taylor::<5>(1.0);
                let a = a_paper(alpha, gamma, kappa);
                assert!(c[1].abs() < EXACT_TOL, "A1 = {}", c[1]);
                for k in 0..3 {
                    let scale = a[k].abs().max(10.0);
                    assert!(
                        (c[k + 2] - a[k]).abs() < EXACT_TOL * scale,
                        "A{} at {alpha},{gamma},{kappa}: {} vs {}",
                        k + 2,
                        c[k + 2],
                        a[k]
                    );
                }
            }
        }
    }
}

#[test]
fn critical_point_matches_eq_location() {
    for &k in &[0.0, 0.1, 0.3, 0.5, 0.625] {
        let (g, a) = critical_point(k).unwrap();
        assert!(
            (g + (5.0 + 24.0 * k) / 4.0).abs() < EXACT_TOL * 10.0,
            "{k}: {g}"
        );
        assert!(
            (a - 6.0 / 35.0 * (5.0 - 8.0 * k)).abs() < EXACT_TOL,
            "{k}: {a}"
        );
    }
    assert!(critical_point(0.7).is_err(), "alpha* < 0 beyond 5/8");
    assert!(critical_point(-0.1).is_err());
    assert!(critical_point(f64::NAN).is_err());
}

#[test]
fn gent_critical_kappa_is_five_eighths_for_every_beta() {
    for beta in [0.0, 0.1, 1.0, 10.0] {
        let (g, k) = gent_critical_point(beta).unwrap();
        assert!((k - 0.625).abs() < EXACT_TOL, "beta {beta}: {k}");
        assert!((g + 5.0).abs() < EXACT_TOL * 10.0);
    }
}

#[test]
fn gent_elastic_expansion_is_eq_gent_expansion_times_volume() {
    for beta in [0.0, 0.4, 3.0] {
        let e = GentEllipsoid {
            beta,
            ..Default::default()
        };
        let c = e.taylor::<5>(1.0);
        let v = 4.0 * PI / 3.0;
        assert!((c[2] - v * 1.5).abs() < EXACT_TOL * 10.0);
        assert!((c[3] + v).abs() < EXACT_TOL * 10.0);
        assert!((c[4] - v * (9.0 * beta + 4.0) / 4.0).abs() < EXACT_TOL * 100.0);
    }
}

/// Eq. EllipsoidLandau as printed names the ε³ coefficient u and the ε⁴ one w, with +wε³ where
/// Eq. LandauFreeEnergy has −wε³. This test pins down what is right.
#[test]
fn ellipsoid_landau_swaps_w_and_u() {
    let ks = 0.3;
    let (gs, as_) = critical_point(ks).unwrap();
    let (da, dg, dk) = (0.02, -0.05, 0.01);
    let e = MooneyRivlinEllipsoid {
        alpha: as_ + da,
        kappa_r: ks + dk,
        gamma_r: gs + dg,
        lambda0: 1.0,
    };
    let c = e.taylor::<5>(1.0);
    let l = e.landau();
    let r_paper = 8.0 / 5.0 * PI * (dg + 6.0 * dk);
    let u_printed = PI / 105.0 * (-140.0 * da - 208.0 * dg - 1440.0 * dk);
    let w_printed = PI / 105.0 * (504.0 * ks + 45.0);
    assert!((c[2] - r_paper).abs() < EXACT_TOL * 10.0);
    // The printed "u" is the ε³ coefficient A₃ (exactly: A₃ is linear in the parameters) ...
    assert!((c[3] - u_printed).abs() < EXACT_TOL * 10.0);
    // ... and in Eq. LandauFreeEnergy's convention w = −A₃.
    assert!((l.w + u_printed).abs() < EXACT_TOL * 10.0);
    // The printed "w" is A₄ at the critical point (A₄ changes by O(Δ) away from it).
    let at_cp = MooneyRivlinEllipsoid {
        alpha: as_,
        kappa_r: ks,
        gamma_r: gs,
        lambda0: 1.0,
    };
    assert!((at_cp.landau().u - w_printed).abs() < EXACT_TOL * 10.0);
    assert!(l.u > 0.0);
}

#[test]
fn landau_h_grows_as_four_pi_delta_at_the_critical_point() {
    // h = −λ₀[γ̃ Ã'(λ₀) + κ̃ B̃'(λ₀)] ≈ −(16π/5)(γ̃ + 6κ̃)(λ₀ − 1); at the critical point
    // γ̃* + 6κ̃ = −5/4, so h ≈ 4π(λ₀ − 1) with an O((λ₀ − 1)²) correction.
    let ks = 0.3;
    let (gs, as_) = critical_point(ks).unwrap();
    for d in [1e-3, -1e-3, 1e-5] {
        let l = MooneyRivlinEllipsoid {
            alpha: as_,
            kappa_r: ks,
            gamma_r: gs,
            lambda0: 1.0 + d,
        }
        .landau();
        assert!(
            (l.h / d - 4.0 * PI).abs() < 50.0 * d.abs(),
            "{d}: {}",
            l.h / d
        );
    }
}

#[test]
fn mooney_rivlin_is_the_generic_ellipsoid_and_neo_hookean_its_alpha_zero() {
    let g = Ellipsoid {
        material: NeoHookean,
        kappa_r: 0.2,
        gamma_r: -1.0,
        lambda0: 1.3,
    };
    let m = Ellipsoid {
        material: MooneyRivlin { alpha: 0.0 },
        kappa_r: g.kappa_r,
        gamma_r: g.gamma_r,
        lambda0: g.lambda0,
    };
    for l in [0.2, 0.9, 1.0, 3.0] {
        assert_eq!(g.energy(l), m.energy(l));
    }
}

/// Continuity through λ = 1, where both closed forms switch branch: values and three
/// derivatives on either side differ by O(δ) only.
#[test]
fn continuous_through_the_sphere() {
    let e = MooneyRivlinEllipsoid {
        alpha: 0.4,
        kappa_r: 0.3,
        gamma_r: -3.0,
        lambda0: 1.0,
    };
    let at = e.derivatives(1.0);
    for d in [1e-12, 1e-9, 1e-6] {
        let lo = e.derivatives(1.0 - d);
        let hi = e.derivatives(1.0 + d);
        for k in 0..4 {
            // |F^(k+1)| ≲ 200 near the sphere, so the change over δ is ≲ 200δ, plus rounding.
            let tol = 200.0 * d + 1e-11;
            assert!(
                (lo[k] - at[k]).abs() < tol,
                "k={k} d={d}: {} vs {}",
                lo[k],
                at[k]
            );
            assert!(
                (hi[k] - at[k]).abs() < tol,
                "k={k} d={d}: {} vs {}",
                hi[k],
                at[k]
            );
        }
    }
}

#[test]
fn extreme_stretches_are_finite_with_finite_derivatives() {
    let e = MooneyRivlinEllipsoid {
        alpha: 1.0,
        kappa_r: 0.0,
        gamma_r: -2.0,
        lambda0: 1.0,
    };
    for l in [1e-3, 1e-2, 1e2, 1e3] {
        let t = e.energy_t_check(l);
        assert!(t.iter().all(|v| v.is_finite()), "{l}: {t:?}");
    }
}

trait Check {
    fn energy_t_check(&self, l: f64) -> [f64; 5];
}
impl Check for MooneyRivlinEllipsoid {
    fn energy_t_check(&self, l: f64) -> [f64; 5] {
        self.ellipsoid().energy_t(Tps::<5>::variable(l)).c
    }
}

#[test]
fn domain_edges() {
    let e = MooneyRivlinEllipsoid::default();
    assert!(e.energy(0.0).is_nan() && e.energy(-1.0).is_nan() && e.energy(f64::NAN).is_nan());
    let g = GentEllipsoid {
        beta: 0.5,
        ..Default::default()
    };
    assert_eq!(g.energy(3.0), f64::INFINITY); // β(I₁ − 3) = 0.5·(2/3 + 6) > 1
    assert!(g.energy(1.5).is_finite());
}
