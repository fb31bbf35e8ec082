//! The compressible half-space: the determinant of Eq. Compressible for finite $M/\mu$.

use num_complex::Complex64;

use super::{Tension, check_nonneg, check_positive, check_tol, critical_point_for, cubic_q_root};
use crate::Error;
use elastocap_special::roots::{BrentOptions, try_brent};

/// A compressible half-space of longitudinal-to-shear modulus ratio $m = M/\mu$ (units of Eq. nondim1).
///
/// The determinant of Eq. Compressible (with the boundary conditions $\sigma_{zz} = \gamma h'' -
/// \kappa h''''$, $\sigma_{xz} = 0$) is, with $W = \tilde\omega^2/\tilde q^2$, $a = \sqrt{1-W}$,
/// $s_L = \alpha_L/q = \sqrt{1 - W/m}$,
/// $$\frac{D}{\mu q^4} = (2-W)^2 - 4 a s_L - p\,W s_L,$$
/// which vanishes trivially at $W = 0$. Divided by $W$ it is the reduced relation solved here,
/// $$R(W) = W - 4 + \frac{4\,(1 + (1-W)/m)}{1 + a s_L} - p\,s_L = 0,$$
/// reducing to Eq. DispersionDimensionless as $m \to \infty$ (derivation: `data/derive-planar.py`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Compressible {
    /// Sign of γ.
    pub tension: Tension,
    /// Bending modulus κ̃_γ ≥ 0.
    pub kappa_gamma: f64,
    /// $m = M/\mu > 1$ (in 3-D $M/\mu = B/\mu + 4/3$; $m \to \infty$ is incompressible).
    pub m: f64,
    /// Relative tolerance of the root in $W$.
    pub tol: f64,
}

/// The reduced compressible relation $R(W)$ for stiffness `p`.
fn reduced(w: f64, p: f64, m: f64) -> f64 {
    let a = (1.0 - w).max(0.0).sqrt();
    let sl = (1.0 - w / m).sqrt();
    w - 4.0 + 4.0 * (1.0 + (1.0 - w) / m) / (1.0 + a * sl) - p * sl
}

/// Static threshold of the compressible solid: $R(0) = 0$ gives $p_0 = -2(1 - 1/m)$.
fn static_p_compressible(m: f64) -> f64 {
    reduced(0.0, 0.0, m)
}

/// Critical point $(\tilde q^*, \tilde\kappa^*)$ of the active compressible half-space:
/// $\tilde q^* = 3(1 - \mu/M)$, $\tilde\kappa^* = 1/(3\tilde q^{*2})$, from the double static root.
///
/// ```
/// use elastocap_dispersion::planar::compressible_critical_point;
/// let (q, k) = compressible_critical_point(4.0).unwrap();
/// assert!((q - 2.25).abs() < 1e-15 && (k - 1.0 / (3.0 * 2.25f64.powi(2))).abs() < 1e-16);
/// ```
pub fn compressible_critical_point(m: f64) -> Result<(f64, f64), Error> {
    check_m(m)?;
    Ok(critical_point_for(static_p_compressible(m)))
}

fn check_m(m: f64) -> Result<(), Error> {
    if m.is_finite() && m > 1.0 {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name: "m",
            value: m,
            allowed: "finite and > 1 (M > mu)",
        })
    }
}

impl Compressible {
    /// Checks the parameters.
    pub fn validate(&self) -> Result<(), Error> {
        check_nonneg("kappa_gamma", self.kappa_gamma)?;
        check_m(self.m)?;
        check_tol(self.tol)
    }

    /// Leaky cutoff $\tilde q_c$ of the compressible half-space: $R(1) = 1 - p\sqrt{1 - 1/m} = 0$, i.e.
    /// $p(\tilde q_c) = 1/\sqrt{1 - 1/m}$ with $p = \operatorname{sgn}\gamma\,\tilde q + \tilde\kappa\tilde q^3$.
    ///
    /// Why there: since $m > 1$ the shear decay $a = \sqrt{1-W}$ reaches zero (at $W = 1$, phase speed =
    /// shear speed) before the longitudinal one $s_L = \sqrt{1 - W/m}$ does, so the wave stops decaying
    /// into the bulk when its root reaches $W = 1$. Near there $R(W) \approx R(1) - 4 a\,s_L(1)$, so the root
    /// approaches the shear line quadratically, $1 - W \approx \big(p'(\tilde q_c)(\tilde q_c - \tilde q)/4\big)^2$;
    /// for $p > p(\tilde q_c)$, $R < 0$ on all of $W < 1$ and [`Compressible::omega2`] returns
    /// [`Error::NoDecayingRoot`] carrying this $\tilde q_c$. As $m \to \infty$,
    /// $p(\tilde q_c) = 1 + 1/(2m) + O(m^{-2})$ tends to the incompressible cutoff $p = 1$ of
    /// [`super::Params::cutoff`]. `None` when there is no cutoff (active, κ̃ = 0).
    ///
    /// ```
    /// use elastocap_dispersion::planar::{Compressible, Tension};
    /// // passive, κ̃ = 0: q̃_c = 1/√(1 − 1/m) = √(4/3) for M = 4μ
    /// let c = Compressible { tension: Tension::Passive, kappa_gamma: 0.0, m: 4.0, tol: 1e-14 };
    /// assert!((c.cutoff().unwrap().unwrap() - (4.0f64 / 3.0).sqrt()).abs() < 1e-15);
    /// ```
    pub fn cutoff(&self) -> Result<Option<f64>, Error> {
        self.validate()?;
        let c = 1.0 / (1.0 - 1.0 / self.m).sqrt();
        cubic_q_root(self.kappa_gamma, self.tension.sign(), c, 1e-16)
    }

    /// $\tilde\omega^2$ of the decaying surface wave at `q_gamma` (negative when unstable), by Brent's
    /// method on $R(W)$, $W \in (W_{lo}, 1)$.
    ///
    /// ```
    /// use elastocap_dispersion::planar::{Compressible, Tension};
    /// // p = 0 (q̃ = κ̃ = 1, active), M = 3μ (Poisson ratio 1/4): the classical Rayleigh speed
    /// // ratio ξ² = 2 − 2/√3 = 0.845299... (Landau & Lifshitz §24)
    /// let c = Compressible { tension: Tension::Active, kappa_gamma: 1.0, m: 3.0, tol: 1e-14 };
    /// assert!((c.omega2(1.0).unwrap() - (2.0 - 2.0 / 3f64.sqrt())).abs() < 1e-13);
    /// ```
    pub fn omega2(&self, q_gamma: f64) -> Result<f64, Error> {
        self.validate()?;
        check_positive("q_gamma", q_gamma)?;
        let s = self.tension.sign();
        let p = s * q_gamma + self.kappa_gamma * q_gamma.powi(3);
        let r1 = reduced(1.0, p, self.m);
        if r1.is_nan() || r1 <= 0.0 {
            let cutoff = self.cutoff()?.unwrap_or(f64::INFINITY);
            return Err(Error::NoDecayingRoot { q: q_gamma, cutoff });
        }
        // R → −∞ as W → −∞: step down until the sign changes.
        let mut lo = -1.0;
        while reduced(lo, p, self.m) >= 0.0 {
            lo *= 4.0;
            if !lo.is_finite() {
                return Err(Error::NoRoot {
                    what: format!("compressible bracket at q = {q_gamma}"),
                });
            }
        }
        let w = try_brent(
            |w| Ok::<_, Error>(reduced(w, p, self.m)),
            lo,
            1.0,
            BrentOptions::new(self.tol, 0.0),
        )?
        .x;
        Ok(q_gamma * q_gamma * w)
    }

    /// $\tilde\omega$: real > 0 when stable, $i\sigma$ when unstable.
    pub fn omega(&self, q_gamma: f64) -> Result<Complex64, Error> {
        let w2 = self.omega2(q_gamma)?;
        Ok(if w2 >= 0.0 {
            Complex64::new(w2.sqrt(), 0.0)
        } else {
            Complex64::new(0.0, (-w2).sqrt())
        })
    }
}

impl Compressible {
    /// Group velocity $d\tilde\omega/d\tilde q$ by implicit differentiation of $R(W; p) = 0$:
    /// $dW/dp = -R_p/R_W$, $d\tilde\omega^2/d\tilde q = 2\tilde q W + \tilde q^2 W_p\,p_{\tilde q}$.
    /// Imaginary when unstable, infinite where $\tilde\omega = 0$.
    ///
    /// ```
    /// use elastocap_dispersion::planar::{Compressible, Tension};
    /// // nearly incompressible: close to the incompressible group velocity (mpmath 0.59164949393327)
    /// let c = Compressible { tension: Tension::Active, kappa_gamma: 0.1, m: 1e9, tol: 1e-15 };
    /// assert!((c.group_velocity(1.0).unwrap().re - 0.591_649_493_933_270_6).abs() < 1e-8);
    /// ```
    pub fn group_velocity(&self, q_gamma: f64) -> Result<Complex64, Error> {
        let w2 = self.omega2(q_gamma)?;
        let q = q_gamma;
        let w = w2 / (q * q);
        let m = self.m;
        let p = self.tension.sign() * q + self.kappa_gamma * q.powi(3);
        let a = (1.0 - w).max(0.0).sqrt();
        let sl = (1.0 - w / m).sqrt();
        let (da, dsl) = (-0.5 / a, -0.5 / (m * sl));
        let den = 1.0 + a * sl;
        let num = 4.0 * (1.0 + (1.0 - w) / m);
        let r_w = 1.0 + (-4.0 / m * den - num * (da * sl + a * dsl)) / (den * den) - p * dsl;
        let r_p = -sl;
        let w_p = -r_p / r_w;
        let p_q = self.tension.sign() + 3.0 * self.kappa_gamma * q * q;
        let d = 2.0 * q * w + q * q * w_p * p_q;
        let omega = if w2 >= 0.0 {
            Complex64::new(w2.sqrt(), 0.0)
        } else {
            Complex64::new(0.0, (-w2).sqrt())
        };
        Ok(Complex64::new(d, 0.0) / (2.0 * omega))
    }
}
