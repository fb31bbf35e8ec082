//! Bulk dispersion $\mu(q) = \mu_0 + \mu_1 q^2$ with κ = 0: Eq. DispersionBulkDispersion.

use num_complex::Complex64;

use super::{
    Tension, check_nonneg, check_positive, check_tol, rayleigh_xi, solve_e, static_p, w_derivs,
};
use crate::Error;

/// Half-space with a wavenumber-dependent shear modulus, Eq. DispersionBulkDispersion, in the units
/// of Eq. nondim1 built on $\mu_0$ and $\tilde\mu_\gamma = (l_\mu/l_\gamma)^2 = \mu_1\mu_0/\gamma^2$.
///
/// With $\tilde\mu(\tilde q) = 1 + \tilde\mu_\gamma\tilde q^2$ the relation is the cubic of the module docs with
/// $p = \operatorname{sgn}\gamma\,\tilde q/\tilde\mu(\tilde q)$ and $\tilde\omega^2 = \tilde\mu\,\tilde q^2 e(2-e)$.
/// Large $\tilde q$: $\tilde\omega^2 = \xi^2\tilde\mu_\gamma\tilde q^4 + c_1\operatorname{sgn}\gamma\,\tilde q^3 + O(\tilde q^2)$
/// with $c_1 = 2a_R(1+a_R)/(3a_R^2+2a_R+3) = 0.198777$ ($a_R = \sqrt{1-\xi^2}$), not 1 as printed in
/// Eq. DispersionBulkDispersionAsymptotic.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BulkDispersion {
    /// Sign of γ.
    pub tension: Tension,
    /// $\tilde\mu_\gamma = (l_\mu/l_\gamma)^2 \ge 0$.
    pub mu_gamma: f64,
    /// Relative tolerance of the root.
    pub tol: f64,
}

/// Critical point $(\tilde q^*, \tilde\mu_\gamma^*)$ of the active solid with bulk dispersion: the double
/// root of $\tilde q/(1 + \tilde\mu_\gamma\tilde q^2) = -p_0 = 2$, i.e. $(4, 1/16)$.
///
/// ```
/// let (q, m) = elastocap_dispersion::planar::bulk_critical_point();
/// assert!((q - 4.0).abs() < 1e-15 && (m - 1.0 / 16.0).abs() < 1e-17);
/// ```
pub fn bulk_critical_point() -> (f64, f64) {
    // −p0 μ̃γ q² − q − p0 = 0 has a double root when 1 = 4 p0² μ̃γ.
    let p0 = static_p();
    let m = 1.0 / (4.0 * p0 * p0);
    (-1.0 / (2.0 * m * p0), m)
}

impl BulkDispersion {
    /// Checks the parameters.
    pub fn validate(&self) -> Result<(), Error> {
        check_nonneg("mu_gamma", self.mu_gamma)?;
        check_tol(self.tol)
    }

    /// $\tilde\omega^2$ at `q_gamma` (negative when unstable). Leaky ([`Error::NoDecayingRoot`]) where
    /// $p \ge 1$: only passive with $\tilde\mu_\gamma < 1/4$, for $\tilde q$ between the roots of
    /// $\tilde\mu_\gamma\tilde q^2 - \tilde q + 1 = 0$ (the cutoff reported is the lower one).
    ///
    /// ```
    /// use elastocap_dispersion::planar::{BulkDispersion, Tension};
    /// // the static threshold: active, μ̃γ = 1/16, q̃ = 4 gives p = −2 and ω̃ = 0
    /// let b = BulkDispersion { tension: Tension::Active, mu_gamma: 1.0 / 16.0, tol: 1e-14 };
    /// assert!(b.omega2(4.0).unwrap().abs() < 1e-13);
    /// ```
    pub fn omega2(&self, q_gamma: f64) -> Result<f64, Error> {
        self.validate()?;
        check_positive("q_gamma", q_gamma)?;
        let q = q_gamma;
        let mu = 1.0 + self.mu_gamma * q * q;
        let p = self.tension.sign() * q / mu;
        if p >= 1.0 {
            let m = self.mu_gamma;
            let cutoff = if m == 0.0 {
                1.0
            } else {
                2.0 / (1.0 + (1.0 - 4.0 * m).sqrt())
            };
            return Err(Error::NoDecayingRoot { q, cutoff });
        }
        let (e, _) = solve_e(p, self.tol)?;
        Ok(mu * q * q * e * (2.0 - e))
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

    /// Group velocity $d\tilde\omega/d\tilde q$ by implicit differentiation of the cubic, with
    /// $\tilde\omega^2 = \tilde\mu\tilde q^2 W(p)$, $p = \operatorname{sgn}\gamma\,\tilde q/\tilde\mu$.
    ///
    /// ```
    /// use elastocap_dispersion::planar::{BulkDispersion, Tension, rayleigh_xi};
    /// // large q̃: ω̃ ≈ ξ√μ̃ q̃², so dω̃/dq̃ ≈ 2ξ√μ̃ q̃
    /// let b = BulkDispersion { tension: Tension::Active, mu_gamma: 0.1, tol: 1e-15 };
    /// let vg = b.group_velocity(1e5).unwrap().re;
    /// assert!((vg / (2.0 * rayleigh_xi() * 0.1f64.sqrt() * 1e5) - 1.0).abs() < 1e-5);
    /// ```
    pub fn group_velocity(&self, q_gamma: f64) -> Result<Complex64, Error> {
        let w2 = self.omega2(q_gamma)?;
        let q = q_gamma;
        let s = self.tension.sign();
        let m = self.mu_gamma;
        let mu = 1.0 + m * q * q;
        let p = s * q / mu;
        let (e, _) = solve_e(p, self.tol)?;
        let (w, w_p, _) = w_derivs(e, p);
        let p_q = s * (1.0 - m * q * q) / (mu * mu);
        let d = (2.0 * mu * q + 2.0 * m * q * q * q) * w + mu * q * q * w_p * p_q;
        let omega = if w2 >= 0.0 {
            Complex64::new(w2.sqrt(), 0.0)
        } else {
            Complex64::new(0.0, (-w2).sqrt())
        };
        Ok(Complex64::new(d, 0.0) / (2.0 * omega))
    }

    /// The exact two-term large-q̃ asymptote $\xi^2\tilde\mu_\gamma\tilde q^4 + c_1\operatorname{sgn}\gamma\,\tilde q^3$.
    pub fn asymptote(&self, q_gamma: f64) -> f64 {
        let xi = rayleigh_xi();
        xi * xi * self.mu_gamma * q_gamma.powi(4)
            + gamma_coefficient() * self.tension.sign() * q_gamma.powi(3)
    }

    /// The unstable band $[\tilde q_1, \tilde q_2]$ (active, $\tilde\mu_\gamma < 1/16$): roots of
    /// $2\tilde\mu_\gamma\tilde q^2 - \tilde q + 2 = 0$. `None` otherwise; $\tilde q_2 = \infty$ at $\tilde\mu_\gamma = 0$.
    pub fn unstable_band(&self) -> Result<Option<(f64, f64)>, Error> {
        self.validate()?;
        if self.tension == Tension::Passive {
            return Ok(None);
        }
        let c = -static_p(); // q/(1 + m q²) = c  ⇔  c m q² − q + c = 0
        let m = self.mu_gamma;
        if m == 0.0 {
            return Ok(Some((c, f64::INFINITY)));
        }
        let disc = 1.0 - 4.0 * c * c * m;
        if disc <= 0.0 {
            return Ok(None);
        }
        // stable quadratic roots: product 1/m, larger = (1 + √disc)/(2cm)
        let q2 = (1.0 + disc.sqrt()) / (2.0 * c * m);
        Ok(Some((1.0 / (m * q2), q2)))
    }
}

/// $c_1 = dW/dp|_{p=0} = 2a_R(1+a_R)/(3a_R^2+2a_R+3)$ ($W = \tilde\omega^2/\tilde q^2$, $a_R$ the
/// Rayleigh root of the cubic): the coefficient of $\gamma q^3$ in the large-q asymptote of
/// Eq. DispersionBulkDispersion; the paper's Eq. DispersionBulkDispersionAsymptotic has 1.
///
/// ```
/// assert!((elastocap_dispersion::planar::bulk_gamma_coefficient() - 0.198_776_544_712_312).abs() < 1e-14);
/// ```
pub fn gamma_coefficient() -> f64 {
    let a = 1.0 - solve_e(0.0, 1e-16).map_or(f64::NAN, |(e, _)| e);
    2.0 * a * (1.0 + a) / (3.0 * a * a + 2.0 * a + 3.0)
}
