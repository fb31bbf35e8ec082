//! Strain-energy densities of incompressible solids under uniaxial stretch.
//!
//! A model implements [`StrainEnergy`]: the energy density $W/\mu$ as a function of the invariants
//! and principal stretches of $C = \Lambda^T\Lambda$ for $\Lambda = \mathrm{diag}(\lambda^{-1/2},
//! \lambda^{-1/2}, \lambda)$, written with [`Scalar`] operations so that value, derivatives and
//! Taylor coefficients come from the same code. The ellipsoid, minimiser, critical-point finder
//! and phase-diagram tracer only see this trait: a new model (Yeoh, Ogden, ...) plugs in by
//! implementing it.

use crate::Error;
use crate::tps::Scalar;
use elastocap_special::roots::{BrentOptions, brent};

/// Invariants and principal stretches of a uniaxial, incompressible stretch $\lambda$.
///
/// $I_1 = \mathrm{tr}\,C = 2/\lambda + \lambda^2$ and $I_2 = \tfrac12[(\mathrm{tr}\,C)^2 -
/// \mathrm{tr}(C^2)] = 1/\lambda^2 + 2\lambda$ ($I_3 = 1$). The differences from the unstretched
/// values are kept in factored form, $I_1 - 3 = (\lambda-1)^2(\lambda+2)/\lambda$ and
/// $I_2 - 3 = (\lambda-1)^2(2\lambda+1)/\lambda^2$, so that they carry full relative precision at
/// $\lambda \to 1$.
#[derive(Clone, Copy, Debug)]
pub struct UniaxialStretch<T> {
    /// The stretch $\lambda$ along the symmetry axis.
    pub lambda: T,
    /// $I_1$.
    pub i1: T,
    /// $I_2$.
    pub i2: T,
    /// $I_1 - 3$ without cancellation.
    pub i1_minus_3: T,
    /// $I_2 - 3$ without cancellation.
    pub i2_minus_3: T,
    /// Principal stretches $(\lambda^{-1/2}, \lambda^{-1/2}, \lambda)$.
    pub principal: [T; 3],
}

impl<T: Scalar> UniaxialStretch<T> {
    /// The invariants of the uniaxial stretch `lambda`.
    pub fn new(lambda: T) -> Self {
        let e = lambda - 1.0;
        let e2 = e * e;
        let inv = lambda.recip();
        let i1m3 = e2 * (lambda + 2.0) * inv;
        let i2m3 = e2 * (lambda * 2.0 + 1.0) * inv * inv;
        let side = lambda.powf(-0.5);
        UniaxialStretch {
            lambda,
            i1: i1m3 + 3.0,
            i2: i2m3 + 3.0,
            i1_minus_3: i1m3,
            i2_minus_3: i2m3,
            principal: [side, side, lambda],
        }
    }
}

/// A strain-energy density of an incompressible solid, in units of the shear modulus $\mu$.
///
/// Implementors must have $W'(1) = 0$ and $W''(1) = 3$ under uniaxial stretch (so that $\mu$ is
/// the linear shear modulus); [`crate::Ellipsoid`] multiplies $W$ by the volume $4\pi/3$ (Eq. Fel).
pub trait StrainEnergy: Copy + Send + Sync + std::fmt::Debug {
    /// $W/\mu$ at the given stretch; $+\infty$ (in the value) outside the model's domain.
    fn density<T: Scalar>(&self, s: &UniaxialStretch<T>) -> T;
    /// Checks the model's parameters.
    fn validate(&self) -> Result<(), Error>;
    /// The open interval of $\lambda$ where the energy is finite (default $(0, \infty)$).
    fn stretch_domain(&self) -> (f64, f64) {
        (0.0, f64::INFINITY)
    }
}

fn check(name: &'static str, value: f64, ok: bool, allowed: &'static str) -> Result<(), Error> {
    if ok && !value.is_nan() {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            value,
            allowed,
        })
    }
}

pub(crate) fn check_range(
    name: &'static str,
    value: f64,
    lo: f64,
    hi: f64,
    allowed: &'static str,
) -> Result<(), Error> {
    check(name, value, value >= lo && value <= hi, allowed)
}

/// The neo-Hookean solid, $W/\mu = I_1/2$ (Eq. Fel with $\tilde\alpha = 0$).
///
/// ```
/// use elastocap_shape::{NeoHookean, StrainEnergy, UniaxialStretch};
/// let w = NeoHookean.density(&UniaxialStretch::new(2.0_f64));
/// assert!((w - 0.5 * (1.0 + 4.0)).abs() < 1e-15); // (2/λ + λ²)/2
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NeoHookean;

impl StrainEnergy for NeoHookean {
    fn density<T: Scalar>(&self, s: &UniaxialStretch<T>) -> T {
        s.i1 * 0.5
    }
    fn validate(&self) -> Result<(), Error> {
        Ok(())
    }
}

/// The Mooney–Rivlin solid, $W/\mu = \frac{1-\tilde\alpha}{2} I_1 + \frac{\tilde\alpha}{2} I_2$
/// (Eq. Fel of the paper), $\tilde\alpha = \alpha/\mu \in [0, 1]$.
///
/// In terms of $f = c_1 I_1 + c_2 I_2$ (Eq. elastic1) this is $c_1 = (\mu-\alpha)/2$,
/// $c_2 = \alpha/2$, i.e. $\mu = 2(c_1 + c_2)$ and $\alpha = 2 c_2$ (not $\tfrac12(c_1 \pm c_2)$
/// as printed; see `docs/paper-corrections.md`).
///
/// ```
/// use elastocap_shape::{MooneyRivlin, StrainEnergy, UniaxialStretch};
/// let w = MooneyRivlin { alpha: 1.0 }.density(&UniaxialStretch::new(2.0_f64));
/// assert!((w - 0.5 * (0.25 + 4.0)).abs() < 1e-15); // (1/λ² + 2λ)/2
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MooneyRivlin {
    /// Material nonlinearity $\tilde\alpha \in [0, 1]$.
    pub alpha: f64,
}

impl MooneyRivlin {
    /// The model from the coefficients of $f = c_1 I_1 + c_2 I_2$ (Eq. elastic1), with
    /// $\mu = 2(c_1 + c_2)$; returns the model and $\mu$.
    pub fn from_c1_c2(c1: f64, c2: f64) -> Result<(Self, f64), Error> {
        let mu = 2.0 * (c1 + c2);
        check("c1 + c2", c1 + c2, c1 + c2 > 0.0, "c1 + c2 > 0")?;
        let m = MooneyRivlin {
            alpha: 2.0 * c2 / mu,
        };
        m.validate()?;
        Ok((m, mu))
    }
}

impl StrainEnergy for MooneyRivlin {
    fn density<T: Scalar>(&self, s: &UniaxialStretch<T>) -> T {
        s.i1 * (0.5 * (1.0 - self.alpha)) + s.i2 * (0.5 * self.alpha)
    }
    fn validate(&self) -> Result<(), Error> {
        check_range("alpha", self.alpha, 0.0, 1.0, "0 <= alpha <= 1")
    }
}

/// The Gent solid, $W/\mu = -\frac{1}{2\beta}\ln[1 - \beta(I_1 - 3)]$ (Eq. Gent of the paper),
/// $\beta \ge 0$; $+\infty$ where $\beta(I_1 - 3) \ge 1$, and $(I_1 - 3)/2$ at $\beta = 0$.
///
/// Its expansion in $\epsilon = \lambda - 1$ is $\tfrac32\epsilon^2 - \epsilon^3 +
/// \tfrac14(9\beta + 4)\epsilon^4 + \dots$ (Eq. GentExpansion).
///
/// ```
/// use elastocap_shape::{Gent, StrainEnergy, UniaxialStretch};
/// let g = Gent { beta: 0.1 };
/// let w = g.density(&UniaxialStretch::new(2.0_f64)); // I₁ − 3 = 2
/// assert!((w - (-(0.8f64).ln() / 0.2)).abs() < 1e-14);
/// assert_eq!(g.density(&UniaxialStretch::new(5.0_f64)), f64::INFINITY);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Gent {
    /// Finite-extensibility parameter $\beta \ge 0$.
    pub beta: f64,
}

impl StrainEnergy for Gent {
    fn density<T: Scalar>(&self, s: &UniaxialStretch<T>) -> T {
        if self.beta == 0.0 {
            return s.i1_minus_3 * 0.5;
        }
        let x = s.i1_minus_3 * self.beta;
        if x.value() >= 1.0 || x.value().is_nan() {
            return T::cst(f64::INFINITY);
        }
        (-x).ln_1p() * (-0.5 / self.beta)
    }
    fn validate(&self) -> Result<(), Error> {
        check(
            "beta",
            self.beta,
            self.beta >= 0.0 && self.beta.is_finite(),
            "0 <= beta < infinity",
        )
    }
    fn stretch_domain(&self) -> (f64, f64) {
        if self.beta <= 0.0 {
            return (0.0, f64::INFINITY);
        }
        // Roots of λ³ − (3 + 1/β)λ + 2 = 0 on either side of λ = 1: β(I₁ − 3) = 1, with
        // I₁ − 3 = (λ − 1)²(λ + 2)/λ. Formed as β times it, grouped so that nothing overflows
        // for any β > 0 (1/β is ∞ below 5.6e-309; the edges are then ≈ 2β and ≈ β^{-1/2}).
        // For β ≥ 1 the plain form I₁ − 3 − 1/β cannot overflow either (and β(I₁ − 3) could).
        let beta = self.beta;
        let g = |l: f64| {
            if beta >= 1.0 {
                (l - 1.0) * (l - 1.0) * (l + 2.0) / l - 1.0 / beta
            } else if l < 1.0 {
                (beta / l) * (l + 2.0) * ((l - 1.0) * (l - 1.0)) - 1.0
            } else {
                (beta * (l - 1.0)) * (l - 1.0) * ((l + 2.0) / l) - 1.0
            }
        };
        // g is monotone on each side of λ = 1 and changes sign on the brackets below; full
        // double precision (the domain edge is where the energy becomes +∞). The loops below
        // guarantee the sign change, so Brent cannot fail; the midpoint is only a formal fallback.
        let root =
            |a: f64, b: f64| brent(g, a, b, BrentOptions::default()).map_or(0.5 * (a + b), |r| r.x);
        let mut hi = 2.0;
        while g(hi) < 0.0 {
            hi *= 2.0;
        }
        let mut lo = 0.5;
        while g(lo) < 0.0 && lo > 0.0 {
            lo *= 0.5;
        }
        // Each edge lies within a factor 2 of where its doubling loop stopped: Brent on that
        // bracket, not on [lo, 1] (from 1e-300 to 1 it would exhaust its steps bisecting).
        (root(lo, (2.0 * lo).min(1.0)), root((0.5 * hi).max(1.0), hi))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tps::Tps;

    // Exact rational coefficients evaluated in double precision.
    const TOL: f64 = 1e-13;

    fn taylor<M: StrainEnergy>(m: &M) -> [f64; 5] {
        m.density(&UniaxialStretch::new(Tps::<5>::variable(1.0))).c
    }

    #[test]
    fn every_model_has_unit_shear_modulus() {
        for c in [
            taylor(&NeoHookean),
            taylor(&MooneyRivlin { alpha: 0.37 }),
            taylor(&Gent { beta: 0.8 }),
        ] {
            assert!(c[1].abs() < TOL);
            assert!((c[2] - 1.5).abs() < TOL, "W''(1)/2 = 3/2, got {}", c[2]);
        }
    }

    #[test]
    fn gent_expansion_matches_eq_gent_expansion() {
        for beta in [0.0, 0.3, 2.0] {
            let c = taylor(&Gent { beta });
            assert!((c[2] - 1.5).abs() < TOL);
            assert!((c[3] + 1.0).abs() < TOL);
            assert!((c[4] - (9.0 * beta + 4.0) / 4.0).abs() < TOL);
        }
    }

    #[test]
    fn mooney_rivlin_from_c1_c2_has_shear_modulus_mu() {
        // f = c1 I1 + c2 I2 has f''(1) = 3·2(c1 + c2) under uniaxial stretch.
        let (c1, c2) = (0.7, 0.2);
        let (m, mu) = MooneyRivlin::from_c1_c2(c1, c2).unwrap();
        let f = |l: f64| {
            let s = UniaxialStretch::new(Tps::<3>::variable(l));
            s.i1 * c1 + s.i2 * c2
        };
        assert!((f(1.0).c[2] * 2.0 - 3.0 * mu).abs() < TOL);
        let w = m.density(&UniaxialStretch::new(Tps::<3>::variable(1.3)));
        let direct = f(1.3);
        for k in 0..3 {
            assert!((w.c[k] * mu - direct.c[k]).abs() < TOL);
        }
        assert!((mu - 1.8).abs() < TOL && (m.alpha - 0.4 / 1.8).abs() < TOL);
    }

    #[test]
    fn gent_domain_is_where_beta_i1m3_is_one() {
        let g = Gent { beta: 0.25 };
        let (lo, hi) = g.stretch_domain();
        for l in [lo, hi] {
            let s = UniaxialStretch::new(l);
            assert!((s.i1_minus_3 * 0.25 - 1.0).abs() < 1e-12);
        }
        assert!(lo < 1.0 && hi > 1.0);
    }

    #[test]
    fn gent_limits_scale_as_the_paper_says() {
        // Methods: divergences at λ ~ β (λ → 0) and λ ~ 1/√β (λ → ∞); precisely
        // λ_lo = 2β + O(β²) from 2/λ ≈ 1/β and λ_hi = β^{-1/2} + O(1).
        let beta = 1e-6;
        let (lo, hi) = Gent { beta }.stretch_domain();
        assert!((lo / (2.0 * beta) - 1.0).abs() < 1e-5, "{lo}");
        assert!((hi * beta.sqrt() - 1.0).abs() < 2e-3, "{hi}");
    }

    #[test]
    fn invalid_parameters_are_named() {
        let e = MooneyRivlin { alpha: 1.5 }.validate().unwrap_err();
        assert!(matches!(e, Error::InvalidParameter { name: "alpha", .. }));
        assert!(MooneyRivlin { alpha: f64::NAN }.validate().is_err());
        let e = Gent { beta: -1.0 }.validate().unwrap_err();
        assert!(matches!(e, Error::InvalidParameter { name: "beta", .. }));
    }
}
