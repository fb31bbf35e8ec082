//! Kelvin–Voigt viscoelastic half-space, $\mu(\omega) = \mu - i\nu\omega$: the full inertial + viscous
//! relation (complex ω) and its overdamped limit.

use num_complex::Complex64;

use super::{Params, Tension, check_nonneg, check_positive, check_tol};
use crate::Error;

/// Newton iterations allowed per continuation step.
const MAX_NEWTON: usize = 60;

/// A Kelvin–Voigt half-space: Eq. Dispersion with $\mu \to \mu - i\nu\omega$, in the units of
/// Eq. nondim1 and $\tilde\nu = \nu/(\mu\tau_\gamma)$, so $\tilde\mu(\tilde\omega) = 1 - i\tilde\nu\tilde\omega$.
///
/// With $\tilde\alpha = \tilde q a$ and $\tilde\omega^2 = \tilde\mu\tilde q^2(1-a^2)$ the relation is the pair of
/// polynomial equations (no square root, no branch cut)
/// $$\tilde\mu\,(a^3 + a^2 + 3a - 1) + p\,(a + 1) = 0,\qquad \tilde\omega^2 - \tilde\mu\tilde q^2(1 - a^2) = 0,$$
/// solved by Newton's method in $(\tilde\omega, a)$ with the analytic Jacobian; the decaying root has
/// $\operatorname{Re} a > 0$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viscous {
    /// Sign of γ.
    pub tension: Tension,
    /// Bending modulus κ̃_γ ≥ 0.
    pub kappa_gamma: f64,
    /// Viscosity $\tilde\nu = \nu/(\mu\tau_\gamma) \ge 0$.
    pub nu: f64,
    /// Relative tolerance of the Newton iteration (step size relative to |ω̃| + |a|).
    pub tol: f64,
}

/// A complex root with its convergence report.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ComplexRoot {
    /// $\tilde\omega$ (Im ω̃ < 0 is damped, > 0 growing).
    pub omega: Complex64,
    /// $a = \tilde\alpha/\tilde q$ (decaying: Re a > 0).
    pub a: Complex64,
    /// Newton iterations used in total.
    pub iterations: usize,
    /// Max-norm of the two equations at the root.
    pub residual: f64,
}

/// The overdamped Kelvin–Voigt rate: neglecting inertia, $i\tilde\omega_\nu - 1 - p/2 = 0$ with
/// $\tilde\omega_\nu = \nu\omega/\mu$ and $p = \operatorname{sgn}\gamma\,\tilde q + \tilde\kappa\tilde q^3$; for
/// sgn γ = −1 this is the paper's $i\tilde\omega_\nu - 1 + \tilde q/2 - \tilde\kappa\tilde q^3/2 = 0$
/// (Methods, "The effect of viscosity"). Purely imaginary: unstable iff $p < -2$, the same threshold as
/// Eq. qkcrit.
///
/// ```
/// use elastocap_dispersion::planar::{overdamped_omega, Tension};
/// // q̃ = 3, κ̃ = 1/27: p = −2, the marginal mode
/// assert!(overdamped_omega(Tension::Active, 1.0 / 27.0, 3.0).unwrap().norm() < 1e-15);
/// assert_eq!(overdamped_omega(Tension::Active, 0.0, 1.0).unwrap().im, -0.5);
/// ```
pub fn overdamped_omega(
    tension: Tension,
    kappa_gamma: f64,
    q_gamma: f64,
) -> Result<Complex64, Error> {
    check_nonneg("kappa_gamma", kappa_gamma)?;
    check_positive("q_gamma", q_gamma)?;
    let p = tension.sign() * q_gamma + kappa_gamma * q_gamma.powi(3);
    Ok(Complex64::new(0.0, -(1.0 + 0.5 * p)))
}

impl Viscous {
    /// Checks the parameters.
    pub fn validate(&self) -> Result<(), Error> {
        check_nonneg("kappa_gamma", self.kappa_gamma)?;
        check_nonneg("nu", self.nu)?;
        check_tol(self.tol)
    }

    fn p(&self, q: f64) -> f64 {
        self.tension.sign() * q + self.kappa_gamma * q.powi(3)
    }

    /// Newton on the polynomial pair from the guess `(omega, a)` at viscosity `nu`.
    fn newton(
        &self,
        q: f64,
        nu: f64,
        mut w: Complex64,
        mut a: Complex64,
    ) -> Result<ComplexRoot, Error> {
        let p = self.p(q);
        let i = Complex64::i();
        let q2 = q * q;
        let eqs = |w: Complex64, a: Complex64| {
            let mu = 1.0 - i * nu * w;
            let c = a * a * a + a * a + 3.0 * a - 1.0;
            (
                mu * c + p * (a + 1.0),
                w * w - mu * q2 * (1.0 - a * a),
                c,
                mu,
            )
        };
        let scale2 = q2 * (1.0 + p.abs());
        for it in 1..=MAX_NEWTON {
            let (f1, f2, c, mu) = eqs(w, a);
            let j11 = -i * nu * c;
            let j12 = mu * (3.0 * a * a + 2.0 * a + 3.0) + p;
            let j21 = 2.0 * w + i * nu * q2 * (1.0 - a * a);
            let j22 = 2.0 * mu * q2 * a;
            let det = j11 * j22 - j12 * j21;
            if det.norm() == 0.0 || !det.is_finite() {
                break;
            }
            let dw = (f1 * j22 - j12 * f2) / det;
            let da = (j11 * f2 - j21 * f1) / det;
            w -= dw;
            a -= da;
            let size = w.norm() / q + a.norm();
            if dw.norm() / q + da.norm() <= self.tol * size {
                let (f1, f2, _, _) = eqs(w, a);
                let residual = f1.norm().max(f2.norm() / scale2);
                return Ok(ComplexRoot {
                    omega: w,
                    a,
                    iterations: it,
                    residual,
                });
            }
        }
        let (f1, f2, _, _) = eqs(w, a);
        Err(Error::NotConverged {
            iterations: MAX_NEWTON,
            residual: f1.norm().max(f2.norm() / scale2),
        })
    }

    /// The surface-wave root, continued in $\tilde\nu$ from the elastic root of [`Params::solve`]
    /// (geometric steps, so the Newton guess is always close).
    ///
    /// ```
    /// use elastocap_dispersion::planar::{Params, Tension, Viscous};
    /// // ν̃ → 0 recovers the elastic root
    /// let v = Viscous { tension: Tension::Active, kappa_gamma: 0.1, nu: 1e-9, tol: 1e-14 };
    /// let r = v.solve(1.0).unwrap();
    /// let w0 = Params::active(0.1).omega(1.0).unwrap();
    /// assert!((r.omega - w0).norm() < 1e-8);
    /// ```
    pub fn solve(&self, q_gamma: f64) -> Result<ComplexRoot, Error> {
        self.validate()?;
        check_positive("q_gamma", q_gamma)?;
        let el = Params {
            tension: self.tension,
            kappa_gamma: self.kappa_gamma,
            tol: 1e-15,
        }
        .solve(q_gamma)?;
        let mut w = el.omega;
        let mut a = Complex64::new(1.0 - el.e, 0.0);
        let mut total = 0;
        // Continuation ladder: ν̃ from a small value to the target, ×2 per step.
        let start = 1e-3 / (q_gamma * (1.0 + w.norm()));
        let mut nus = Vec::new();
        let mut nu = start;
        while nu < self.nu {
            nus.push(nu);
            nu *= 2.0;
        }
        nus.push(self.nu);
        let mut last = None;
        for nu in nus {
            let r = self.newton(q_gamma, nu, w, a)?;
            total += r.iterations;
            w = r.omega;
            a = r.a;
            last = Some(r);
        }
        let mut r = last.ok_or_else(|| Error::NoRoot {
            what: "viscous continuation".into(),
        })?;
        r.iterations = total;
        if r.a.re.is_nan() || r.a.re <= 0.0 {
            return Err(Error::NoRoot {
                what: format!("decaying viscous root at q = {q_gamma} (Re a = {})", r.a.re),
            });
        }
        Ok(r)
    }

    /// The slow (overdamped) root, Newton from the overdamped guess $\tilde\omega = \tilde\omega_\nu/\tilde\nu$,
    /// $a = 1$: the root that tends to [`overdamped_omega`] as $\tilde\nu \to \infty$.
    pub fn solve_overdamped(&self, q_gamma: f64) -> Result<ComplexRoot, Error> {
        self.validate()?;
        check_positive("q_gamma", q_gamma)?;
        check_positive("nu", self.nu)?;
        let w0 = overdamped_omega(self.tension, self.kappa_gamma, q_gamma)? / self.nu;
        let r = self.newton(q_gamma, self.nu, w0, Complex64::new(1.0, 0.0))?;
        if r.a.re.is_nan() || r.a.re <= 0.0 {
            return Err(Error::NoRoot {
                what: format!("decaying overdamped root at q = {q_gamma}"),
            });
        }
        Ok(r)
    }
}

impl Viscous {
    /// Complex group velocity $d\tilde\omega/d\tilde q$ of the damped surface wave of [`Viscous::solve`],
    /// by implicit differentiation of the polynomial pair the solver uses,
    /// $F_1 = \tilde\mu(\tilde\omega)\,c(a) + p(\tilde q)(a+1)$, $F_2 = \tilde\omega^2 - \tilde\mu\tilde q^2(1-a^2)$
    /// with $c(a) = a^3 + a^2 + 3a - 1$ (Eq. Dispersion with $\mu \to \mu - i\nu\omega$):
    /// $$J\begin{pmatrix} d\tilde\omega/d\tilde q \\ da/d\tilde q\end{pmatrix}
    ///   = -\begin{pmatrix} p'(\tilde q)\,(a+1) \\ -2\tilde\mu\tilde q(1-a^2)\end{pmatrix},\qquad
    ///   J = \frac{\partial(F_1, F_2)}{\partial(\tilde\omega, a)},$$
    /// with $p' = \operatorname{sgn}\gamma + 3\tilde\kappa\tilde q^2$ (units of $c_T$).
    /// $\operatorname{Re}$ is the group velocity of the damped wave,
    /// $\operatorname{Im} = d(\operatorname{Im}\tilde\omega)/d\tilde q$ the rate at which the
    /// damping (or growth) rate changes with $\tilde q$. As $\tilde\nu \to 0$ it tends to
    /// [`Params::group_velocity`]. [`Error::NoRoot`] where the Jacobian is singular (a double root).
    ///
    /// ```
    /// use elastocap_dispersion::planar::{Tension, Viscous};
    /// let v = Viscous { tension: Tension::Active, kappa_gamma: 0.1, nu: 0.2, tol: 1e-15 };
    /// let vg = v.group_velocity(1.0).unwrap();
    /// // mpmath (data/gen-viscous-group-velocity.py): mp.diff of the root of the same pair
    /// assert!((vg - num_complex::Complex64::new(0.574_648_340_635_184_1, -0.221_947_685_125_540_7)).norm() < 1e-12);
    /// ```
    pub fn group_velocity(&self, q_gamma: f64) -> Result<Complex64, Error> {
        let r = self.solve(q_gamma)?;
        self.domega_dq_at(q_gamma, &r)
    }

    fn domega_dq_at(&self, q: f64, r: &ComplexRoot) -> Result<Complex64, Error> {
        let i = Complex64::i();
        let (w, a, nu) = (r.omega, r.a, self.nu);
        let mu = 1.0 - i * nu * w;
        let c = a * a * a + a * a + 3.0 * a - 1.0;
        let q2 = q * q;
        let p = self.p(q);
        let j11 = -i * nu * c;
        let j12 = mu * (3.0 * a * a + 2.0 * a + 3.0) + p;
        let j21 = 2.0 * w + i * nu * q2 * (1.0 - a * a);
        let j22 = 2.0 * mu * q2 * a;
        let det = j11 * j22 - j12 * j21;
        let p_q = self.tension.sign() + 3.0 * self.kappa_gamma * q2;
        let b1 = -(p_q * (a + 1.0));
        let b2 = 2.0 * mu * q * (1.0 - a * a);
        let dw = (b1 * j22 - j12 * b2) / det;
        if det.norm() == 0.0 || !dw.is_finite() {
            return Err(Error::NoRoot {
                what: format!("group velocity at a double viscous root (q = {q})"),
            });
        }
        Ok(dw)
    }
}
