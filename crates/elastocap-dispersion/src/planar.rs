//! The planar active elastocapillary half-space (Methods, "Waves and instabilities in an active
//! elastocapillary half space", and "Modifications to active elastocapillarity").
//!
//! # Units and notation
//! Everything is in the units of Eq. nondim1 of the paper: lengths in $l_\gamma = |\gamma|/\mu$,
//! times in $\tau_\gamma = l_\gamma/\sqrt{\mu/\rho}$, so $\tilde q_\gamma = q l_\gamma$
//! (`q_gamma`), $\tilde\omega_\gamma = \omega\tau_\gamma$, $\tilde\kappa_\gamma = \kappa\mu^2/|\gamma|^3$
//! (`kappa_gamma`). Velocities are in units of the shear speed $c_T = \sqrt{\mu/\rho}$.
//!
//! # The method
//! Eq. DispersionDimensionless,
//! $$\tilde\omega^2 - \frac{4\tilde q^2\tilde\alpha}{\tilde q + \tilde\alpha} - \operatorname{sgn}(\gamma)\,\tilde q^3 - \tilde\kappa\tilde q^5 = 0,\qquad \tilde\alpha = \sqrt{\tilde q^2 - \tilde\omega^2},$$
//! is solved for the decay rate instead of the frequency. With $a = \tilde\alpha/\tilde q$ (so
//! $\tilde\omega^2 = \tilde q^2(1-a^2)$) and the surface stiffness
//! $p = \operatorname{sgn}(\gamma)\tilde q + \tilde\kappa\tilde q^3$ it becomes the cubic
//! $$f(a) = a^3 + a^2 + (3+p)\,a + (p-1) = 0$$
//! (derivation: `data/derive-planar.py`). For $p < 1$ it has exactly one root $a > 0$ (the surface
//! wave, always simple); for $p \ge 1$ none (the wave would outrun the shear wave: leaky). The root is
//! found in $e = 1 - a$, where $\tilde\omega^2 = \tilde q^2 e(2-e)$ keeps full relative accuracy as
//! $\tilde\omega \to 0$; $e < 0$ ($\alpha > q$ real) is an unstable mode $\tilde\omega = i\sigma$. No
//! complex square root is ever taken. The full determinant of the boundary conditions is
//! $(a-1)f(a)$: the factor $a - 1$ is the trivial $\omega = 0$ root, divided out here.

use elastocap_special::roots::BrentOptions;
use num_complex::Complex64;

use crate::Error;

mod bulk;
mod compressible;
mod region;
mod viscous;

pub use bulk::{BulkDispersion, bulk_critical_point, gamma_coefficient as bulk_gamma_coefficient};
pub use compressible::{Compressible, compressible_critical_point};
pub use region::{
    NegGroupVelocityRegion, leaky_kappa, neg_group_velocity_band, neg_group_velocity_kappa,
    neg_group_velocity_region, unstable_kappa,
};
pub use viscous::{ComplexRoot, Viscous, overdamped_omega};

/// Default relative tolerance of the root finders.
pub const DEFAULT_TOL: f64 = 1e-12;

/// Most Newton steps any root finder here takes before it reports [`Error::NotConverged`]; the
/// iterations converge monotonically, quadratically at simple roots, so this is never reached in
/// practice.
const MAX_ITER: usize = 200;

/// The sign of the surface tension γ.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tension {
    /// Negative surface tension, sgn γ = −1 (active solid).
    Active,
    /// Positive surface tension, sgn γ = +1 (passive solid).
    Passive,
}

impl Tension {
    /// sgn γ as a float.
    pub fn sign(self) -> f64 {
        match self {
            Tension::Active => -1.0,
            Tension::Passive => 1.0,
        }
    }
}

/// Parameters of the incompressible planar half-space, Eq. DispersionDimensionless.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Sign of γ.
    pub tension: Tension,
    /// Bending modulus $\tilde\kappa_\gamma = \kappa\mu^2/|\gamma|^3 \ge 0$.
    pub kappa_gamma: f64,
    /// Relative tolerance of the root (the accuracy knob), in $[10^{-16}, 10^{-2}]$.
    pub tol: f64,
}

/// The decaying surface-wave root at one wavenumber.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Root {
    /// $\tilde\omega^2$ (negative when unstable).
    pub omega2: f64,
    /// $\tilde\omega$: real and positive when stable, $i\sigma$ with $\sigma > 0$ when unstable.
    pub omega: Complex64,
    /// Inverse penetration depth $\tilde\alpha = \sqrt{\tilde q^2 - \tilde\omega^2} > 0$.
    pub alpha: f64,
    /// $e = 1 - \tilde\alpha/\tilde q$, the variable actually solved for.
    pub e: f64,
    /// The surface stiffness $p = \operatorname{sgn}\gamma\,\tilde q + \tilde\kappa\tilde q^3$.
    pub p: f64,
    /// Newton iterations used.
    pub iterations: usize,
    /// |Eq. DispersionDimensionless| at the root, relative to its largest term.
    pub residual: f64,
}

pub(crate) fn check_positive(name: &'static str, v: f64) -> Result<(), Error> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            value: v,
            allowed: "finite and > 0",
        })
    }
}

pub(crate) fn check_nonneg(name: &'static str, v: f64) -> Result<(), Error> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            value: v,
            allowed: "finite and >= 0",
        })
    }
}

pub(crate) fn check_tol(v: f64) -> Result<(), Error> {
    if (1e-16..=1e-2).contains(&v) {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name: "tol",
            value: v,
            allowed: "in [1e-16, 1e-2]",
        })
    }
}

/// The coefficients $(c_0, c_1, c_2, c_3)$ of $g(e) = f(1-e) = c_0 + c_1 e + c_2 e^2 + c_3 e^3$.
fn cubic_e(p: f64) -> [f64; 4] {
    [4.0 + 2.0 * p, -(8.0 + p), 4.0, -1.0]
}

/// The value of the surface stiffness $p$ at which $\tilde\omega = 0$ is a root: $g(0) = 0$.
pub(crate) fn static_p() -> f64 {
    let c = cubic_e(0.0);
    let slope = cubic_e(1.0)[0] - c[0];
    -c[0] / slope
}

/// The decaying root $e = 1 - a$ of the cubic for surface stiffness `p < 1`, with iterations.
///
/// Newton from the left: $g$ is convex and decreasing left of the root, so the iterates increase
/// monotonically to it; the step's sign flipping means rounding level is reached.
pub(crate) fn solve_e(p: f64, tol: f64) -> Result<(f64, usize), Error> {
    debug_assert!(p < 1.0);
    let c = cubic_e(p);
    // Left of the root: e = 0 when g(0) >= 0 (p >= -2); else a = sqrt(-p) + 1 has f(a) > 0.
    let mut e = if c[0] >= 0.0 { 0.0 } else { -(-p).sqrt() };
    for it in 1..=MAX_ITER {
        let g = c[0] + e * (c[1] + e * (c[2] + e * c[3]));
        if g == 0.0 {
            return Ok((e, it - 1));
        }
        let dg = c[1] + e * (2.0 * c[2] + 3.0 * e * c[3]);
        let step = -g / dg;
        if step.is_nan() || step <= 0.0 {
            return Ok((e, it));
        }
        e += step;
        // below 2ε the monotone iterates only creep by ulps
        if step <= tol.max(2.0 * f64::EPSILON) * e.abs() {
            return Ok((e, it));
        }
    }
    Err(Error::NotConverged {
        iterations: MAX_ITER,
        residual: f64::NAN,
    })
}

/// $\partial e/\partial p$ and $\partial^2 e/\partial p^2$ at a root, by implicit differentiation of $g(e, p) = 0$.
pub(crate) fn de_dp(e: f64, p: f64) -> (f64, f64) {
    let g_e = -3.0 * e * e + 8.0 * e - (8.0 + p);
    let g_p = 2.0 - e;
    let g_ee = -6.0 * e + 8.0;
    let g_ep = -1.0;
    let ep = -g_p / g_e;
    let epp = -(2.0 * g_ep * ep + g_ee * ep * ep) / g_e;
    (ep, epp)
}

/// $W(p) = \tilde\omega^2/\tilde q^2 = e(2-e)$ and its first two derivatives in $p$.
pub(crate) fn w_derivs(e: f64, p: f64) -> (f64, f64, f64) {
    let (ep, epp) = de_dp(e, p);
    (
        e * (2.0 - e),
        (2.0 - 2.0 * e) * ep,
        (2.0 - 2.0 * e) * epp - 2.0 * ep * ep,
    )
}

/// The positive root of $\tilde\kappa q^3 + s q = c$ ($c > 0$), by monotone Newton from the right.
fn cubic_q_root(kappa: f64, s: f64, c: f64, tol: f64) -> Result<Option<f64>, Error> {
    if kappa == 0.0 {
        return Ok((s > 0.0).then_some(c / s));
    }
    let h = |q: f64| kappa * q * q * q + s * q - c;
    // Start on the right of the root, at an upper bound of it (h is convex on q > 0, so Newton
    // then descends monotonically): κq³ ≤ c (and q ≤ c/s) for s ≥ 0; κq³ = c + |s|q ≤
    // 2 max(c, |s|q) for s < 0. A start at O(1) needed ~log(κ)/log(3/2) steps for large κ̃
    // (more than MAX_ITER at κ̃ = 1e300, where the root is ~1e-100).
    let mut q = if s >= 0.0 {
        let b = (c / kappa).cbrt();
        if s > 0.0 { b.min(c / s) } else { b }
    } else {
        (2.0 * c / kappa).cbrt().max((-2.0 * s / kappa).sqrt())
    };
    for _ in 0..MAX_ITER {
        let step = h(q) / (3.0 * kappa * q * q + s);
        if step.is_nan() || step <= 0.0 {
            return Ok(Some(q));
        }
        q -= step;
        if step <= tol.max(2.0 * f64::EPSILON) * q {
            return Ok(Some(q));
        }
    }
    Err(Error::NotConverged {
        iterations: MAX_ITER,
        residual: h(q).abs(),
    })
}

impl Params {
    /// Active solid (sgn γ = −1) with bending modulus `kappa_gamma`, default tolerance.
    pub fn active(kappa_gamma: f64) -> Self {
        Params {
            tension: Tension::Active,
            kappa_gamma,
            tol: DEFAULT_TOL,
        }
    }

    /// Passive solid (sgn γ = +1) with bending modulus `kappa_gamma`, default tolerance.
    pub fn passive(kappa_gamma: f64) -> Self {
        Params {
            tension: Tension::Passive,
            kappa_gamma,
            tol: DEFAULT_TOL,
        }
    }

    /// Checks κ̃ ≥ 0 and the tolerance.
    pub fn validate(&self) -> Result<(), Error> {
        check_nonneg("kappa_gamma", self.kappa_gamma)?;
        check_tol(self.tol)
    }

    /// Surface stiffness $p = \operatorname{sgn}\gamma\,\tilde q + \tilde\kappa\tilde q^3$: the surface
    /// terms of Eq. DispersionDimensionless divided by $\tilde q^2$.
    pub fn stiffness(&self, q_gamma: f64) -> f64 {
        self.tension.sign() * q_gamma + self.kappa_gamma * q_gamma.powi(3)
    }

    /// The leaky cutoff $\tilde q_c$: the root of $p(\tilde q_c) = 1$, where the surface wave's phase
    /// speed reaches the shear speed ($\tilde\omega = \tilde q$, $\tilde\alpha = 0$). Beyond it no
    /// decaying root exists. `None` when there is no cutoff (active with κ̃ = 0).
    ///
    /// ```
    /// use elastocap_dispersion::planar::Params;
    /// // passive, no bending: q_c = 1; active with κ̃ = 1: q_c³ − q_c − 1 = 0 (the plastic number)
    /// assert!((Params::passive(0.0).cutoff().unwrap().unwrap() - 1.0).abs() < 1e-15);
    /// let qc = Params::active(1.0).cutoff().unwrap().unwrap();
    /// assert!((qc - 1.324_717_957_244_746).abs() < 1e-14);
    /// ```
    pub fn cutoff(&self) -> Result<Option<f64>, Error> {
        self.validate()?;
        cubic_q_root(self.kappa_gamma, self.tension.sign(), 1.0, 1e-16)
    }

    /// The decaying surface-wave root of Eq. DispersionDimensionless at `q_gamma`, with a report.
    ///
    /// Errors: [`Error::InvalidParameter`] for q̃ ≤ 0 or NaN and bad parameters;
    /// [`Error::NoDecayingRoot`] (with the cutoff) for $p(\tilde q) \ge 1$.
    ///
    /// ```
    /// use elastocap_dispersion::planar::Params;
    /// // p = −q̃ + κ̃q̃³ = 0 at q̃ = κ̃ = 1: the surface terms cancel and ω̃/q̃ is the Rayleigh
    /// // speed ratio ξ = 0.955312501025631... (root of ξ⁶ − 8ξ⁴ + 24ξ² − 16)
    /// let r = Params::active(1.0).solve(1.0).unwrap();
    /// assert!((r.omega.re - 0.955_312_501_025_631_5).abs() < 1e-14);
    /// ```
    pub fn solve(&self, q_gamma: f64) -> Result<Root, Error> {
        self.validate()?;
        check_positive("q_gamma", q_gamma)?;
        let p = self.stiffness(q_gamma);
        if p.is_nan() || p >= 1.0 || !p.is_finite() {
            let cutoff = self.cutoff()?.unwrap_or(f64::INFINITY);
            return Err(Error::NoDecayingRoot { q: q_gamma, cutoff });
        }
        let (e, iterations) = solve_e(p, self.tol)?;
        let q = q_gamma;
        let omega2 = q * q * e * (2.0 - e);
        let omega = if omega2 >= 0.0 {
            Complex64::new(omega2.sqrt(), 0.0)
        } else {
            Complex64::new(0.0, (-omega2).sqrt())
        };
        let alpha = q * (1.0 - e);
        let residual = residual(self.tension, self.kappa_gamma, q, omega2);
        Ok(Root {
            omega2,
            omega,
            alpha,
            e,
            p,
            iterations,
            residual,
        })
    }

    /// $\tilde\omega$ of the surface wave: real > 0 when stable, $i\sigma$ ($\sigma > 0$) when unstable.
    pub fn omega(&self, q_gamma: f64) -> Result<Complex64, Error> {
        Ok(self.solve(q_gamma)?.omega)
    }

    /// $d\tilde\omega^2/d\tilde q$ by implicit differentiation of the cubic (finite everywhere).
    pub fn domega2_dq(&self, q_gamma: f64) -> Result<f64, Error> {
        let r = self.solve(q_gamma)?;
        Ok(domega2_dq_at(self, q_gamma, &r))
    }

    /// Group velocity $d\tilde\omega/d\tilde q = (d\tilde\omega^2/d\tilde q)/(2\tilde\omega)$ in units of
    /// $c_T$, by implicit differentiation (no finite differences). Imaginary ($i\,d\sigma/d\tilde q$)
    /// when unstable; infinite exactly at a band edge where $\tilde\omega = 0$.
    ///
    /// ```
    /// use elastocap_dispersion::planar::Params;
    /// // Rayleigh limit q̃ → 0: v_g → ξ (plus O(q̃) from the surface tension)
    /// let vg = Params::active(0.0).group_velocity(1e-9).unwrap();
    /// assert!((vg.re - 0.955_312_501_025_631_5).abs() < 1e-8);
    /// ```
    ///
    /// Computed as (w + q̃ w′ ∂p/∂q̃ / 2)/√w with ω̃² = q̃² w: the factor q̃ cancels analytically, so
    /// the Rayleigh limit v_g → ξ holds down to the smallest q̃ (where ω̃² itself underflows).
    /// At the critical point (q̃*, κ̃*) = (3, 1/27), where the two roots merge, ω̃ ∝ |q̃ − q̃*|
    /// has a cusp and no derivative: that point is an [`Error::InvalidParameter`] on `q_gamma`.
    pub fn group_velocity(&self, q_gamma: f64) -> Result<Complex64, Error> {
        let r = self.solve(q_gamma)?;
        let q = q_gamma;
        let (w, wp, _) = w_derivs(r.e, r.p);
        let num = w + q * wp * dp_dq(self, q) / 2.0;
        if w == 0.0 {
            if num == 0.0 || num.is_nan() {
                return Err(Error::InvalidParameter {
                    name: "q_gamma",
                    value: q,
                    allowed: "a wavenumber off the double root of the critical point \
                              (there ω̃ ∝ |q̃ − q̃*| and the group velocity has no value)",
                });
            }
            // A band edge: ω̃ = 0 with dω̃²/dq̃ ≠ 0.
            return Ok(Complex64::new(f64::INFINITY.copysign(num), 0.0));
        }
        Ok(if w > 0.0 {
            Complex64::new(num / w.sqrt(), 0.0)
        } else {
            // ω̃ = iq̃√−w: v_g = num/(i√−w) = −i num/√−w.
            Complex64::new(0.0, -num / (-w).sqrt())
        })
    }

    /// The radiating (leaky) capillary root: the complex pair of the cubic, taking $\operatorname{Im} a < 0$
    /// so that $\operatorname{Re}\tilde\omega > 0 > \operatorname{Im}\tilde\omega$ (it loses energy to shear
    /// waves, $\operatorname{Re}\tilde\alpha < 0$ grows into the bulk). Not a surface eigenmode: it is
    /// offered separately, never returned by [`Params::solve`]. It is the capillary wave of the passive
    /// solid: $\tilde\omega^2 = \tilde q^3 + 4\tilde q^2 + O(\tilde q)$ as $\tilde q \to \infty$
    /// ($\rho\omega^2 = \gamma q^3$ as $\mu \to 0$).
    ///
    /// ```
    /// use elastocap_dispersion::planar::Params;
    /// let w2 = Params::passive(0.0).radiating_omega2(1e6).unwrap();
    /// // mpmath: Re ω̃²/q̃³ = 1.000003999996000024 at q̃ = 10⁶
    /// assert!((w2.re / 1e18 - 1.000_003_999_996).abs() < 1e-12 && w2.im < 0.0);
    /// ```
    pub fn radiating_omega2(&self, q_gamma: f64) -> Result<Complex64, Error> {
        self.validate()?;
        check_positive("q_gamma", q_gamma)?;
        let p = self.stiffness(q_gamma);
        // f(-1) = -4 < 0 and f(0) = p - 1: for p > 1 a real root lies in (-1, 0); deflate it.
        let f = |a: f64| ((a + 1.0) * a + 3.0 + p) * a + p - 1.0;
        let hi = if p > 1.0 { 0.0 } else { 10.0 + p.abs() };
        let r = elastocap_special::roots::brent(f, -1.0, hi, BrentOptions::new(1e-16, 0.0))?.x;
        // a^3 + a^2 + (3+p) a + (p-1) = (a - r)(a^2 + b a + c)
        let b = 1.0 + r;
        let c = 3.0 + p + r * b;
        let disc = b * b - 4.0 * c;
        if disc >= 0.0 {
            return Err(Error::NoRoot {
                what: format!("complex (radiating) root at q = {q_gamma}"),
            });
        }
        let a = Complex64::new(-0.5 * b, -0.5 * (-disc).sqrt());
        Ok(q_gamma * q_gamma * (1.0 - a * a))
    }

    /// Phase velocity $\tilde\omega/\tilde q$ in units of $c_T$ (imaginary when unstable).
    pub fn phase_velocity(&self, q_gamma: f64) -> Result<Complex64, Error> {
        Ok(self.omega(q_gamma)? / q_gamma)
    }
}

fn domega2_dq_at(par: &Params, q: f64, r: &Root) -> f64 {
    let (w, wp, _) = w_derivs(r.e, r.p);
    2.0 * q * w + q * q * wp * dp_dq(par, q)
}

/// ∂p/∂q̃ = sgn γ + 3κ̃q̃², grouped as (κ̃q̃)q̃ so that κ̃ up to `f64::MAX` does not overflow
/// where κ̃q̃² is small.
fn dp_dq(par: &Params, q: f64) -> f64 {
    par.tension.sign() + 3.0 * ((par.kappa_gamma * q) * q)
}

/// Eq. DispersionDimensionless evaluated directly (real arithmetic, $\tilde\omega^2 \le \tilde q^2$),
/// relative to its largest term: the independent check of a returned root.
pub fn residual(tension: Tension, kappa_gamma: f64, q_gamma: f64, omega2: f64) -> f64 {
    let q = q_gamma;
    let alpha = (q * q - omega2).max(0.0).sqrt();
    let terms = [
        omega2,
        -4.0 * q * q * alpha / (q + alpha),
        -tension.sign() * q.powi(3),
        -kappa_gamma * q.powi(5),
    ];
    let scale = terms.iter().fold(0.0f64, |m, t| m.max(t.abs()));
    if scale == 0.0 {
        // Every term underflowed (q̃ near the smallest subnormal): the equation holds exactly.
        return 0.0;
    }
    terms.iter().sum::<f64>().abs() / scale
}

/// $\tilde\omega$ of the active half-space (sgn γ = −1), at the default tolerance.
///
/// Eq. DispersionDimensionless of the paper with sgn γ = −1; see the [module docs](self) for the
/// method. Real and positive when stable, $i\sigma$ when unstable; [`Error::NoDecayingRoot`] beyond the
/// leaky cutoff; [`Error::InvalidParameter`] for q̃ ≤ 0, κ̃ < 0 or NaN.
///
/// ```
/// use elastocap_dispersion::planar::omega;
/// // at the static threshold p = −2 (q̃ = 2, κ̃ = 0) the frequency vanishes
/// assert!(omega(2.0, 0.0).unwrap().norm() < 1e-7);
/// // q̃ = 1, κ̃ = 0: p = −1, cubic a³ + a² + 2a − 2 = 0 → a = 0.650629191439388..., ω̃ = √(1 − a²)
/// // = 0.759395585480273855... (mpmath)
/// let w = omega(1.0, 0.0).unwrap();
/// assert!((w.re - 0.759_395_585_480_273_9).abs() < 1e-15);
/// ```
pub fn omega(q_gamma: f64, kappa_gamma: f64) -> Result<Complex64, Error> {
    Params::active(kappa_gamma).omega(q_gamma)
}

/// The critical point $(\tilde q^*_\gamma, \tilde\kappa^*_\gamma)$ where the active half-space first goes
/// unstable, Eq. qkcrit of the paper (3, 1/27), computed from Eq. zeros.
///
/// The static root $\tilde\omega = 0$ ($e = 0$) needs $g(0) = 4 + 2p = 0$, i.e. $p_0 = -2$; the
/// threshold is the double root of $\tilde\kappa\tilde q^3 - \tilde q - p_0 = 0$ with
/// $3\tilde\kappa\tilde q^2 = 1$, so $\tilde q^* = -3p_0/2$, $\tilde\kappa^* = 1/(3\tilde q^{*2})$.
///
/// ```
/// let (q, k) = elastocap_dispersion::planar::critical_point();
/// assert!((q - 3.0).abs() < 1e-15 && (k - 1.0 / 27.0).abs() < 1e-17);
/// ```
pub fn critical_point() -> (f64, f64) {
    critical_point_for(static_p())
}

/// Double root in $\tilde q$ of $\tilde\kappa\tilde q^3 - \tilde q = p_0$.
pub(crate) fn critical_point_for(p0: f64) -> (f64, f64) {
    let q = -1.5 * p0;
    (q, 1.0 / (3.0 * q * q))
}

/// The unstable band $[\tilde q_1, \tilde q_2]$ of the active half-space: the roots of
/// $\tilde\kappa\tilde q^3 - \tilde q + 2 = 0$ (Eq. zeros), where $\tilde\omega^2 < 0$ in between.
/// `None` for $\tilde\kappa \ge \tilde\kappa^*$; $\tilde q_2 = \infty$ for $\tilde\kappa = 0$.
///
/// ```
/// use elastocap_dispersion::planar::unstable_band;
/// // κ̃ = 1/32: q³/32 − q + 2 = 0 has the roots 4 and 2(√5 − 1)
/// let (q1, q2) = unstable_band(1.0 / 32.0).unwrap().unwrap();
/// assert!((q1 - 2.0 * (5f64.sqrt() - 1.0)).abs() < 1e-13 && (q2 - 4.0).abs() < 1e-13);
/// ```
pub fn unstable_band(kappa_gamma: f64) -> Result<Option<(f64, f64)>, Error> {
    check_nonneg("kappa_gamma", kappa_gamma)?;
    let (_, kc) = critical_point();
    let p0 = static_p();
    if kappa_gamma == 0.0 {
        return Ok(Some((-p0, f64::INFINITY)));
    }
    if kappa_gamma >= kc {
        return Ok(None);
    }
    let k = kappa_gamma;
    let h = |q: f64| k * q * q * q - q - p0;
    let dh = |q: f64| 3.0 * k * q * q - 1.0;
    // h is convex on q > 0: Newton from q = 0 rises monotonically to q1, from 1/√κ̃ (h = −p0 > 0,
    // right of the minimum) falls monotonically to q2.
    let newton = |mut q: f64, dir: f64| -> Result<f64, Error> {
        for _ in 0..MAX_ITER {
            let step = -h(q) / dh(q);
            if step.is_nan() || step * dir <= 0.0 {
                return Ok(q);
            }
            q += step;
            if step.abs() <= 2.0 * f64::EPSILON * q {
                return Ok(q);
            }
        }
        Err(Error::NotConverged {
            iterations: MAX_ITER,
            residual: h(q).abs(),
        })
    };
    let q1 = newton(0.0, 1.0)?;
    let q2 = newton(1.0 / k.sqrt(), -1.0)?;
    Ok(Some((q1, q2)))
}

/// The Rayleigh speed ratio ξ of an incompressible solid: $\xi^2$ is the root in (0, 1) of the
/// Rayleigh cubic $\xi^6 - 8\xi^4 + 24\xi^2 - 16 = 0$; here computed as the passive surface wave at
/// $p = 0$ (no surface terms), $\xi = \tilde\omega/\tilde q$.
///
/// ```
/// let xi = elastocap_dispersion::planar::rayleigh_xi();
/// assert!((xi - 0.955_312_501_025_631_5).abs() < 1e-15);
/// ```
pub fn rayleigh_xi() -> f64 {
    let (e, _) = solve_e(0.0, 1e-16).unwrap_or((f64::NAN, 0));
    (e * (2.0 - e)).sqrt()
}
