//! A strain-energy model defined outside the crate plugs into everything: energy, exact Taylor
//! coefficients, critical point, minima.

use elastocap_shape::{
    Ellipsoid, Error, MinimaOptions, NeoHookean, Scalar, StrainEnergy, UniaxialStretch,
    critical_point_along,
};
use std::f64::consts::PI;

/// Yeoh, W/μ = (I₁ − 3)/2 + b (I₁ − 3)²: expansion 3/2 ε² − ε³ + (1 + 9b) ε⁴ (from
/// I₁ − 3 = 3ε² − 2ε³ + 2ε⁴ + …).
#[derive(Clone, Copy, Debug)]
struct Yeoh {
    b: f64,
}

impl StrainEnergy for Yeoh {
    fn density<T: Scalar>(&self, s: &UniaxialStretch<T>) -> T {
        s.i1_minus_3 * 0.5 + s.i1_minus_3 * s.i1_minus_3 * self.b
    }
    fn validate(&self) -> Result<(), Error> {
        if self.b >= 0.0 {
            Ok(())
        } else {
            Err(Error::InvalidParameter {
                name: "b",
                value: self.b,
                allowed: "b >= 0",
            })
        }
    }
}

/// One-term Ogden in principal stretches, W/μ = (2/a²) Σ (λᵢ^a − 1); a = 2 is neo-Hookean.
#[derive(Clone, Copy, Debug)]
struct Ogden {
    a: f64,
}

impl StrainEnergy for Ogden {
    fn density<T: Scalar>(&self, s: &UniaxialStretch<T>) -> T {
        let [l1, l2, l3] = s.principal;
        (l1.powf(self.a) + l2.powf(self.a) + l3.powf(self.a) - 3.0) * (2.0 / (self.a * self.a))
    }
    fn validate(&self) -> Result<(), Error> {
        Ok(())
    }
}

/// Exact rationals × π in double precision.
const TOL: f64 = 1e-12;

#[test]
fn yeoh_taylor_and_critical_point() {
    let b = 0.7;
    let e = Ellipsoid {
        material: Yeoh { b },
        kappa_r: 0.0,
        gamma_r: 0.0,
        lambda0: 1.0,
    };
    let c = e.taylor::<5>(1.0);
    let v = 4.0 * PI / 3.0;
    assert!((c[2] - 1.5 * v).abs() < TOL && (c[3] + v).abs() < TOL);
    assert!((c[4] - (1.0 + 9.0 * b) * v).abs() < TOL);
    // Nonlinearity only at ε⁴ again: the critical κ̃_R is the neo-Hookean 5/8.
    let make = |k| Ellipsoid {
        material: Yeoh { b },
        kappa_r: k,
        gamma_r: 0.0,
        lambda0: 1.0,
    };
    let cp = critical_point_along(make, 0.0, 5.0, 1e-15).unwrap();
    assert!((cp.parameter - 0.625).abs() < TOL);
    let mut active = make(0.3);
    active.gamma_r = -3.5;
    assert!(
        !active
            .minima(&MinimaOptions::default())
            .unwrap()
            .minima
            .is_empty()
    );
    assert!(
        Ellipsoid {
            material: Yeoh { b: -1.0 },
            ..e
        }
        .validate()
        .is_err()
    );
}

#[test]
fn ogden_two_is_neo_hookean_and_ogden_shifts_the_cubic_term() {
    let nh = Ellipsoid {
        material: NeoHookean,
        kappa_r: 0.2,
        gamma_r: -1.0,
        lambda0: 1.1,
    };
    let og = Ellipsoid {
        material: Ogden { a: 2.0 },
        kappa_r: 0.2,
        gamma_r: -1.0,
        lambda0: 1.1,
    };
    // Same up to the constant 3/2 of W_NH = I₁/2.
    for l in [0.3, 1.0, 2.5] {
        let d = og.energy(l) - nh.energy(l) + 2.0 * PI;
        assert!(d.abs() < 1e-12, "{l}: {d}");
    }
    // W = (2/a²)(λ^a + 2λ^{−a/2} − 3) has Taylor coefficients (2/a²)[C(a, k) + 2 C(−a/2, k)]
    // at λ = 1 (binomial series); c₂ = 3/2 for every a (unit shear modulus).
    let a: f64 = 3.0;
    let og3 = Ellipsoid {
        material: Ogden { a },
        kappa_r: 0.0,
        gamma_r: 0.0,
        lambda0: 1.0,
    };
    let c = og3.taylor::<4>(1.0);
    let w3 = 2.0 / (a * a)
        * (a * (a - 1.0) * (a - 2.0) + 2.0 * (-a / 2.0) * (-a / 2.0 - 1.0) * (-a / 2.0 - 2.0))
        / 6.0;
    let w2 = 2.0 / (a * a) * (a * (a - 1.0) + 2.0 * (-a / 2.0) * (-a / 2.0 - 1.0)) / 2.0;
    assert!((w2 - 1.5).abs() < TOL);
    assert!((c[2] - 4.0 * PI / 3.0 * w2).abs() < TOL);
    assert!((c[3] - 4.0 * PI / 3.0 * w3).abs() < TOL);
}
