//! The minimiser: completeness against a dense scan, accuracy, near-critical bistability.

use elastocap_shape::{GentEllipsoid, MinimaOptions, MooneyRivlinEllipsoid, Shape, critical_point};

/// Newton's last step bounds the distance to the true root; the target is 1e-10 in λ.
const LAMBDA_TOL: f64 = 1e-10;

fn dense_scan_minima(f: impl Fn(f64) -> f64, lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let r = (hi / lo).ln();
    let xs: Vec<f64> = (0..n)
        .map(|i| lo * (r * i as f64 / (n - 1) as f64).exp())
        .collect();
    let fs: Vec<f64> = xs.iter().map(|&x| f(x)).collect();
    (1..n - 1)
        .filter(|&i| fs[i] < fs[i - 1] && fs[i] <= fs[i + 1])
        .map(|i| xs[i])
        .collect()
}

#[test]
fn both_worm_and_pancake_are_found_next_to_the_critical_point() {
    let k = 0.3;
    let (gs, as_) = critical_point(k).unwrap();
    let e = MooneyRivlinEllipsoid {
        alpha: as_,
        kappa_r: k,
        gamma_r: gs - 0.01,
        lambda0: 1.0,
    };
    let rep = e.minima(&MinimaOptions::default()).unwrap();
    let shapes: Vec<Shape> = rep.minima.iter().map(|m| m.shape).collect();
    assert_eq!(shapes, vec![Shape::Pancake, Shape::Worm], "{rep:?}");
    let (p, w) = (rep.minima[0], rep.minima[1]);
    // Landau: ε ≈ ±√(−r/2u) ≈ ±0.065, energies within ~1e-5 of each other.
    assert!((p.lambda - 0.935).abs() < 0.01 && (w.lambda - 1.065).abs() < 0.01);
    let gap = (p.energy - w.energy).abs();
    assert!(gap < 3e-5 && gap > 1e-7, "gap {gap}");
    for m in &rep.minima {
        let d = e.derivatives(m.lambda);
        assert!((d[1] / d[2]).abs() < LAMBDA_TOL * 1e-2, "{m:?}");
    }
}

#[test]
fn closer_still_the_pair_inside_one_grid_cell_is_found() {
    // ε ≈ ±0.0065: both minima and the sphere maximum fall into one or two cells of a coarse
    // grid; the F''' / F'' refinement must still separate them.
    let k = 0.3;
    let (gs, as_) = critical_point(k).unwrap();
    let e = MooneyRivlinEllipsoid {
        alpha: as_,
        kappa_r: k,
        gamma_r: gs - 1e-4,
        lambda0: 1.0,
    };
    let coarse = MinimaOptions {
        grid: 40,
        ..Default::default()
    };
    let rep = e.minima(&coarse).unwrap();
    let shapes: Vec<Shape> = rep.minima.iter().map(|m| m.shape).collect();
    assert_eq!(shapes, vec![Shape::Pancake, Shape::Worm], "{rep:?}");
}

#[test]
fn stable_sphere_is_exactly_one() {
    let e = MooneyRivlinEllipsoid {
        alpha: 0.5,
        kappa_r: 0.3,
        gamma_r: -1.0,
        lambda0: 1.0,
    };
    let rep = e.minima(&MinimaOptions::default()).unwrap();
    let g = rep.global_minimum().unwrap();
    assert_eq!(g.shape, Shape::Sphere);
    assert!((g.lambda - 1.0).abs() < 1e-14);
}

#[test]
fn minima_agree_with_a_dense_scan() {
    let cases = [
        (0.0, 0.3, -3.2, 1.0),
        (0.6, 0.3, -3.0, 1.0),
        (0.6, 0.3, -4.5, 1.0),
        (1.0, 0.0, -1.2, 1.0),
        (0.45, 0.3, -3.1, 1.1),
        (0.45, 0.3, -3.1, 0.9),
        (0.2, 1.0, -8.0, 1.0),
    ];
    for (alpha, kappa_r, gamma_r, lambda0) in cases {
        let e = MooneyRivlinEllipsoid {
            alpha,
            kappa_r,
            gamma_r,
            lambda0,
        };
        let got = e.local_minima().unwrap();
        let scan = dense_scan_minima(|l| e.energy(l), 0.02, 50.0, 200_000);
        assert_eq!(got.len(), scan.len(), "{e:?}: {got:?} vs {scan:?}");
        for (a, b) in got.iter().zip(&scan) {
            // The scan's spacing in λ is 4e-5·λ.
            assert!((a - b).abs() < 1e-4 * b, "{e:?}: {a} vs {b}");
        }
    }
}

#[test]
fn gent_minima_stay_inside_the_extensibility_limit() {
    let e = GentEllipsoid {
        beta: 0.2,
        kappa_r: 0.8,
        gamma_r: -7.0,
        lambda0: 1.0,
    };
    let rep = e.minima(&MinimaOptions::default()).unwrap();
    assert!(!rep.minima.is_empty());
    for m in &rep.minima {
        assert!(e.energy(m.lambda).is_finite());
    }
    let scan = dense_scan_minima(|l| e.energy(l), 0.02, 50.0, 200_000);
    assert_eq!(rep.minima.len(), scan.len(), "{rep:?} vs {scan:?}");
}

#[test]
fn runaway_pancake_without_bending() {
    // κ̃ = 0, α̃ = 0: F ~ (4π/3 + 2πγ̃)/λ as λ → 0, unbounded below for γ̃ < −2/3.
    let e = MooneyRivlinEllipsoid {
        alpha: 0.0,
        kappa_r: 0.0,
        gamma_r: -1.0,
        lambda0: 1.0,
    };
    let rep = e.minima(&MinimaOptions::default()).unwrap();
    assert!(rep.runaway_low && !rep.runaway_high);
}

#[test]
fn bad_options_are_rejected() {
    let e = MooneyRivlinEllipsoid::default();
    for o in [
        MinimaOptions {
            lambda_lo: 0.0,
            ..Default::default()
        },
        MinimaOptions {
            lambda_lo: 2.0,
            lambda_hi: 1.0,
            ..Default::default()
        },
        MinimaOptions {
            tol: 0.0,
            ..Default::default()
        },
    ] {
        assert!(e.minima(&o).is_err());
    }
}

#[test]
fn search_interval_outside_the_gent_domain_is_an_error() {
    let e = GentEllipsoid {
        beta: 1.0,
        ..Default::default()
    };
    let o = MinimaOptions {
        lambda_lo: 5.0,
        lambda_hi: 50.0,
        ..Default::default()
    };
    assert!(matches!(
        e.minima(&o),
        Err(elastocap_shape::Error::InvalidParameter {
            name: "lambda_lo",
            ..
        })
    ));
}
