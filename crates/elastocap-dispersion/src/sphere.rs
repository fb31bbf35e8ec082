//! The spherical active elastocapillary droplet (Methods, "Linear instability and shape change in
//! an active elastocapillary droplet"): spheroidal modes of an incompressible elastic sphere whose
//! surface carries a (possibly negative) tension and a bending modulus.
//!
//! # Units and notation
//! R units (the variables after Eq. DispersionSphere): $\tilde\gamma_R = \gamma/(\mu R)$
//! (`gamma_r`, negative for activity), $\tilde\kappa_R = \kappa/(\mu R^3)$ (`kappa_r`),
//! $\tilde c_0 = c_0 R$ (`c0_r`), $\tilde\omega_R = \omega R\sqrt{\rho/\mu}$, polar number $l$,
//! radial order $s = 1, 2, \dots$. Bending and spontaneous curvature enter only through the
//! effective tension of Eq. SphericalGammaShift2,
//! $$\Gamma = \tilde\gamma_R + 2\tilde\kappa_R\tilde c_0(2+\tilde c_0) + \tilde\kappa_R\, l(l+1).$$
//!
//! # The method
//! Eq. DispersionSphere simplifies to
//! $\omega A\, j_l(\omega) - 2B\, j_{l+1}(\omega) = 0$ with
//! $A = \omega^2 - 2(l-1)(2l+1) - \Gamma L$, $B = \omega^2 - L(2+\Gamma)$, $L = l(l-1)(l+2)$.
//! With $j_l(\omega) = \omega^l/(2l+1)!!\;{}_0F_1(;l+3/2;-\omega^2/4)$ the trivial factor
//! $\omega^{l+1}/(2l+1)!!$ divides out and leaves the entire function of $x = \omega^2$
//! $$D(x) = (2l+3)A f_l(x) - 2B f_{l+1}(x),\qquad f_l(x) = {}_0F_1(;l+3/2;-x/4),$$
//! real for real $x$ ([`reduced_relation`]). Because $\Gamma$ enters $D$ linearly, the relation
//! can be solved for it explicitly ([`tension_of_omega2`]):
//! $$\Gamma = \Phi_l(x) = \frac{x}{L} + \frac{4(R_l(x)-\beta_l)}{2l+3-2R_l(x)},\quad
//!   R_l = \frac{f_{l+1}}{f_l},\quad \beta_l = \frac{(2l+1)(2l+3)}{2l(l+2)}.$$
//! $R_l$ increases between its poles (Mittag-Leffler: $R_l = (2l+3)\sum_k 2/(j_{\nu,k}^2 - x)$),
//! and $d\Phi_l/dR_l \propto (2l+3)(l^2-1) > 0$, so $\Phi_l$ increases wherever it is finite. It
//! is infinite only at the edges $P_1 < P_2 < \dots$, the zeros of $(2l+3)f_l - 2f_{l+1}$, one
//! between consecutive zeros of $j_l$. Hence the radial order $s$ is exactly the branch
//! $x \in (P_{s-1}, P_s)$, $P_0 = -\infty$, on which $\Phi_l$ rises from $-\infty$ to $+\infty$:
//! every $\Gamma$ has one root per branch, and since $P_1 > 0$ only $s = 1$ can go unstable.
//!
//! The $s = 1$ root is found from $\Phi_l(x) = \Gamma_c + xK(x)$ with
//! $K(x) = 1/L + cR_l(x)R_{l+1}(x)/(2l+3-2R_l(x))$, $c = 4(l^2-1)/(l(l+2)(2l+1)(2l+5))$
//! (from $R_l - 1 = xR_lR_{l+1}/((2l+3)(2l+5))$, a contiguous relation of ₀F₁), so
//! $xK(x) = \Gamma - \Gamma_c$ keeps full relative accuracy as $\omega \to 0$ and an unstable
//! root $x < 0$ ($\tilde\omega_R = i\sigma$) lies in the explicit bracket
//! $[(\Gamma-\Gamma_c)L,\ (\Gamma-\Gamma_c)/K(0)]$. All in real arithmetic.
//!
//! # Static threshold
//! At $x = 0$, $R_l = 1$: the mode $l$ is marginal at
//! $$\Gamma_c(l) = -\frac{2(2l^2+4l+3)}{l(l+2)(2l+1)},\qquad
//!   \tilde\gamma_{R,c}(l) = \Gamma_c(l) - \tilde\kappa_R\,l(l+1)$$
//! ([`critical_tension`], [`threshold_gamma`]). The first mode to go unstable maximises
//! $\tilde\gamma_{R,c}(l)$; $l$ and $l+1$ tie at $\tilde\kappa_R = b_l$ ([`mode_boundary`]),
//! $$b_l = \frac{4l^4+24l^3+62l^2+72l+27}{l(l+1)^2(l+2)(l+3)(2l+1)(2l+3)},$$
//! strictly decreasing in $l$, so $l$ is selected on $b_l \le \tilde\kappa_R < b_{l-1}$ (and
//! $l = 2$ for $\tilde\kappa_R \ge b_2 = 3/56$). For $\tilde\kappa_R \to 0$:
//! $l \approx \tilde\kappa_R^{-1/3}$, $\tilde\gamma_{R,c} \approx -3\tilde\kappa_R^{1/3}$, the
//! half-space threshold $\tilde\kappa_\gamma^* = 1/27$ (Fig. 2d).
//!
//! # Beyond the paper
//! The compressible droplet (finite bulk modulus, longitudinal and transverse potentials):
//! [`compressible_relation`], [`compressible_critical_tension`] (closed form) and
//! [`compressible_mode`]; it reduces to Eq. DispersionSphere as $B/\mu \to \infty$ at rate
//! $\mu/B$.

use num_complex::Complex64;

use crate::Error;

mod compressible;
mod eval;
mod roots;

pub use compressible::{
    MAX_L_COMPRESSIBLE, compressible_critical_tension, compressible_mode, compressible_relation,
};
use elastocap_special::roots::{BrentOptions, try_brent_with_ends};
pub use eval::Form;
use eval::{Consts, critical_tension_unchecked, d_hat, h_s1, k0, tension_of};
use roots::{EDGE_TOL_FINE, edges};

/// Default relative tolerance of the root finders (on $\tilde\omega_R^2$).
pub const DEFAULT_TOL: f64 = 1e-12;

/// Iteration cap of the bracketing solver; Brent's method on these brackets needs 10–30.
const MAX_ITER: usize = 200;

/// Largest polar number accepted (the edge search walks ~l/2.5 steps for $s \ge 2$).
pub const MAX_L: u32 = 1_000_000;

/// Surface parameters of the droplet in R units (Eq. SphericalGammaShift2 of the paper).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Droplet {
    /// $\tilde\gamma_R = \gamma/(\mu R)$; negative is activity. Any finite value.
    pub gamma_r: f64,
    /// $\tilde\kappa_R = \kappa/(\mu R^3) \ge 0$.
    pub kappa_r: f64,
    /// Spontaneous curvature $\tilde c_0 = c_0 R$ (finite; the paper's main text uses 0).
    pub c0_r: f64,
}

impl Droplet {
    /// A droplet without spontaneous curvature.
    pub fn new(gamma_r: f64, kappa_r: f64) -> Self {
        Droplet {
            gamma_r,
            kappa_r,
            c0_r: 0.0,
        }
    }

    /// Checks the parameters: finite, $\tilde\kappa_R \ge 0$.
    pub fn validate(&self) -> Result<(), Error> {
        check_finite("gamma_r", self.gamma_r)?;
        check_kappa(self.kappa_r)?;
        check_finite("c0_r", self.c0_r)
    }

    /// The effective tension of mode $l$, Eq. SphericalGammaShift2 of the paper:
    /// $\Gamma = \tilde\gamma_R + 2\tilde\kappa_R\tilde c_0(2+\tilde c_0) + \tilde\kappa_R l(l+1)$.
    ///
    /// The shift is the coefficient of $-2\,\delta H$ in Eq. SphericalStressMatch; the printed
    /// Eq. SphericalGammaShift has the opposite overall sign (see `docs/paper-corrections.md`).
    ///
    /// ```
    /// use elastocap_dispersion::sphere::Droplet;
    /// let d = Droplet { gamma_r: -1.0, kappa_r: 0.1, c0_r: -1.0 };
    /// // −1 + 2·0.1·(−1)·(1) + 0.1·6
    /// assert!((d.effective_tension(2).unwrap() - (-0.6)).abs() < 1e-15);
    /// ```
    pub fn effective_tension(&self, l: u32) -> Result<f64, Error> {
        self.validate()?;
        check_l(l)?;
        let lf = f64::from(l);
        Ok(self.gamma_r
            + 2.0 * self.kappa_r * self.c0_r * (2.0 + self.c0_r)
            + self.kappa_r * lf * (lf + 1.0))
    }
}

/// Accuracy and method of the root finders.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolveOptions {
    /// Relative tolerance on $\tilde\omega_R^2$ (default [`DEFAULT_TOL`]); in $(0, 0.1]$.
    pub tol: f64,
    /// Iteration cap; [`Error::NotConverged`] beyond it.
    pub max_iter: usize,
    /// How $R_l$ is evaluated.
    pub form: Form,
}

impl Default for SolveOptions {
    fn default() -> Self {
        SolveOptions {
            tol: DEFAULT_TOL,
            max_iter: MAX_ITER,
            form: Form::BesselRatio,
        }
    }
}

impl SolveOptions {
    /// Checks the tolerance and the iteration cap.
    pub fn validate(&self) -> Result<(), Error> {
        if !(self.tol > 0.0 && self.tol <= 0.1) {
            return Err(Error::InvalidParameter {
                name: "tol",
                value: self.tol,
                allowed: "0 < tol ≤ 0.1",
            });
        }
        if self.max_iter == 0 {
            return Err(Error::InvalidParameter {
                name: "max_iter",
                value: 0.0,
                allowed: "max_iter ≥ 1",
            });
        }
        Ok(())
    }
}

/// One spheroidal mode: the root and how it was found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mode {
    /// Polar number $l \ge 2$.
    pub l: u32,
    /// Radial order $s \ge 1$.
    pub s: u32,
    /// The effective tension $\Gamma$ used.
    pub gamma_eff: f64,
    /// $\tilde\omega_R^2$ (negative: unstable).
    pub omega2: f64,
    /// $\tilde\omega_R$: $\sqrt{x}$ if stable, $i\sqrt{-x}$ (growth rate $\sigma > 0$) if unstable.
    pub omega: Complex64,
    /// Solver iterations.
    pub iterations: usize,
    /// Relative residual of the solved equation at the root.
    pub residual: f64,
    /// The branch $(P_{s-1}, P_s)$ in $\tilde\omega_R^2$ the root lies in ($P_0 = -\infty$;
    /// $P_1$ is reported as `inf` when it was not needed; for $s = 1$ it is located only to the
    /// solve tolerance, relative, since it serves as a bracket end there).
    pub branch: (f64, f64),
}

fn check_finite(name: &'static str, v: f64) -> Result<(), Error> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            value: v,
            allowed: "a finite number",
        })
    }
}

fn check_kappa(kappa_r: f64) -> Result<(), Error> {
    if kappa_r.is_finite() && kappa_r >= 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name: "kappa_r",
            value: kappa_r,
            allowed: "finite κ̃_R ≥ 0",
        })
    }
}

fn check_l(l: u32) -> Result<(), Error> {
    if (2..=MAX_L).contains(&l) {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name: "l",
            value: f64::from(l),
            allowed: "2 ≤ l ≤ 1e6 (l = 0 is excluded by incompressibility, l = 1 is a rigid translation)",
        })
    }
}

fn check_s(s: u32) -> Result<(), Error> {
    if s >= 1 {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name: "s",
            value: f64::from(s),
            allowed: "radial order s ≥ 1",
        })
    }
}

fn omega_of(x: f64) -> Complex64 {
    if x >= 0.0 {
        Complex64::new(x.sqrt(), 0.0)
    } else {
        Complex64::new(0.0, (-x).sqrt())
    }
}

/// The $s = 1$ frequency $\tilde\omega_R$ of mode $l$ of the droplet, Eq. DispersionSphere of
/// the paper, with $\Gamma = \tilde\gamma_R + \tilde\kappa_R l(l+1)$ (no spontaneous curvature).
///
/// Real and positive when stable; $i\sigma$, $\sigma > 0$, when unstable ($\tilde\gamma_R$ below
/// [`threshold_gamma`]). Roots to [`DEFAULT_TOL`] relative in $\tilde\omega_R^2$. Valid for
/// $2 \le l \le 10^6$ (tested to 1000), any finite $\tilde\gamma_R$, $\tilde\kappa_R \ge 0$.
///
/// ```
/// use elastocap_dispersion::sphere::omega;
/// // Passive incompressible elastic sphere, l = 2 fundamental (Lamb 1882); the 30-digit value
/// // from data/gen-sphere-reference.py.
/// let w = omega(2, 0.0, 0.0).unwrap();
/// assert!((w.re - 2.665622189235601).abs() < 1e-12 && w.im == 0.0);
/// // Past the l = 2 threshold (−19/20 at κ̃_R = 0): unstable, ω̃² = −1.9043036035... (mpmath)
/// let w = omega(2, -1.2, 0.0).unwrap();
/// assert!(w.re == 0.0 && (w.im * w.im - 1.904303603510).abs() < 1e-10);
/// ```
pub fn omega(l: u32, gamma_r: f64, kappa_r: f64) -> Result<Complex64, Error> {
    Ok(mode(
        l,
        1,
        &Droplet::new(gamma_r, kappa_r),
        &SolveOptions::default(),
    )?
    .omega)
}

/// Mode $(l, s)$ of a droplet: Eq. DispersionSphere of the paper with the effective tension of
/// Eq. SphericalGammaShift2 ([`Droplet::effective_tension`]).
///
/// ```
/// use elastocap_dispersion::sphere::{Droplet, SolveOptions, mode};
/// // l = 2, s = 2 of the passive sphere: ω̃_R = 5.473039811965716 (mpmath, printed equation)
/// let m = mode(2, 2, &Droplet::new(0.0, 0.0), &SolveOptions::default()).unwrap();
/// assert!((m.omega.re - 5.473039811965716).abs() < 1e-11);
/// ```
pub fn mode(l: u32, s: u32, droplet: &Droplet, opts: &SolveOptions) -> Result<Mode, Error> {
    let g = droplet.effective_tension(l)?;
    mode_for_tension(l, s, g, opts)
}

/// Mode $(l, s)$ for a given effective tension $\Gamma$ (Eq. DispersionSphere of the paper in the
/// form $\Gamma = \Phi_l(\tilde\omega_R^2)$; see the module docs).
///
/// ```
/// use elastocap_dispersion::sphere::{SolveOptions, mode_for_tension};
/// // Deep in the active regime the drop follows Rayleigh: ω̃² ≈ Γ l(l−1)(l+2) + 2(l−1)(2l+1).
/// let m = mode_for_tension(2, 1, -50.0, &SolveOptions::default()).unwrap();
/// assert!((m.omega2 - (-390.5692535545428)).abs() < 1e-9);
/// ```
pub fn mode_for_tension(
    l: u32,
    s: u32,
    gamma_eff: f64,
    opts: &SolveOptions,
) -> Result<Mode, Error> {
    check_l(l)?;
    check_s(s)?;
    check_finite("gamma_eff", gamma_eff)?;
    opts.validate()?;
    let k = Consts::new(l);
    if s == 1 {
        solve_s1(&k, gamma_eff, opts)
    } else {
        solve_higher(&k, s, gamma_eff, opts)
    }
}

fn solve_s1(k: &Consts, gamma_eff: f64, opts: &SolveOptions) -> Result<Mode, Error> {
    let form = opts.form;
    let delta = gamma_eff - k.gamma_c;
    let finish = |x: f64, iterations: usize, residual: f64, p1: f64| Mode {
        l: k.l,
        s: 1,
        gamma_eff,
        omega2: x,
        omega: omega_of(x),
        iterations,
        residual,
        branch: (f64::NEG_INFINITY, p1),
    };
    if delta == 0.0 {
        return Ok(finish(0.0, 0, 0.0, f64::INFINITY));
    }
    if !(delta * k.big_l).is_finite() {
        // ω̃² ≈ Γ l(l−1)(l+2) itself would overflow
        return Err(Error::InvalidParameter {
            name: "gamma_eff",
            value: gamma_eff,
            allowed: "|Γ| l(l−1)(l+2) < f64::MAX (ω̃_R² must be representable)",
        });
    }
    let h = |x: f64| h_s1(k, x, delta, form).map(|v| v.0);
    let (a, b, p1) = if delta < 0.0 {
        (delta * k.big_l, delta / k0(k), f64::INFINITY)
    } else {
        // The root is below min(δL, P_1). Below ν² (< j_{l,1}²) no pole of R_l interferes, and
        // h̃ > 0 on (P_1, ν²], so [0, δL] is a valid bracket without knowing P_1.
        let nu = f64::from(k.l) + 0.5;
        let b = delta * k.big_l;
        if b <= nu * nu {
            (0.0, b, f64::INFINITY)
        } else {
            // The edge only bounds the root from above, and h̃ is smooth through P_1 (the pole
            // of R_l is at j_{l,1}² > P_1): refining P_1 to the requested tolerance and widening it
            // by twice that (x = ω²) plus rounding keeps an upper end ≥ P_1 ≥ root. The widening
            // stays below the pole: it is ≤ 0.4/(ν+2)² relative, while (j_{l,1}² − P_1)/P_1 ≈ 4/P_1
            // with P_1 < j_{l,1}² < 10(ν+2)². The sign of h̃ there is checked (h̃(0) < 0 < h̃ on
            // (P_1, next branch's root)), and a full-precision edge is the fallback should the next
            // branch's root lie inside the widening.
            let edge_tol = opts.tol.clamp(EDGE_TOL_FINE, 0.1 / (nu + 2.0).powi(2));
            let p1 = edges(k, 1, form, opts.max_iter, edge_tol)?[0];
            let up = p1 * (1.0 + 4.0 * (edge_tol + 4.0 * f64::EPSILON));
            if up >= b || h(up)? > 0.0 {
                (0.0, b.min(up), p1)
            } else {
                let p1 = edges(k, 1, form, opts.max_iter, EDGE_TOL_FINE)?[0];
                (0.0, b.min(p1), p1)
            }
        }
    };
    let (fa, fb) = (h(a)?, h(b)?);
    // The bracket ends are exact bounds; for extreme Γ the root sits at an end to within
    // rounding, and the sign of h̃ there is noise: then that end is the root.
    for (x, fx) in [(a, fa), (b, fb)] {
        let (_, scale) = h_s1(k, x, delta, form)?;
        if fx.abs() <= 64.0 * f64::EPSILON * scale {
            return Ok(finish(x, 0, fx.abs() / scale, p1));
        }
    }
    let tol = BrentOptions {
        rel_tol: opts.tol,
        abs_tol: f64::MIN_POSITIVE,
        max_iter: opts.max_iter,
    };
    let r = try_brent_with_ends(h, (a, fa), (b, fb), tol)?;
    let (hv, scale) = h_s1(k, r.x, delta, form)?;
    let residual = if scale > 0.0 { hv.abs() / scale } else { 0.0 };
    Ok(finish(r.x, r.iterations, residual, p1))
}

fn solve_higher(k: &Consts, s: u32, gamma_eff: f64, opts: &SolveOptions) -> Result<Mode, Error> {
    let form = opts.form;
    let p = edges(k, s as usize, form, opts.max_iter, EDGE_TOL_FINE)?;
    let (a, b) = (p[s as usize - 2], p[s as usize - 1]);
    let f = |x: f64| d_hat(k, x, gamma_eff, form);
    let tol = BrentOptions {
        rel_tol: opts.tol,
        abs_tol: 0.0,
        max_iter: opts.max_iter,
    };
    let r = try_brent_with_ends(f, (a, f(a)?), (b, f(b)?), tol)?;
    Ok(Mode {
        l: k.l,
        s,
        gamma_eff,
        omega2: r.x,
        omega: omega_of(r.x),
        iterations: r.iterations,
        residual: r.fx.abs(),
        branch: (a, b),
    })
}

/// The edges $P_1 < \dots < P_n$ (in $\tilde\omega_R^2$) of the radial branches of mode $l$: branch
/// $s$ occupies $(P_{s-1}, P_s)$ for every $\Gamma$ (see the module docs). They are the positive
/// zeros of $\omega j_l(\omega) - 2j_{l+1}(\omega)$, where $\Phi_l$ of Eq. DispersionSphere of the
/// paper has its poles.
///
/// ```
/// use elastocap_dispersion::sphere::branch_edges;
/// use elastocap_special::spherical_jn_real;
/// let p = branch_edges(2, 2).unwrap();
/// for x in p {
///     let w = x.sqrt();
///     assert!((w * spherical_jn_real(2, w) - 2.0 * spherical_jn_real(3, w)).abs() < 1e-14);
/// }
/// ```
pub fn branch_edges(l: u32, n: usize) -> Result<Vec<f64>, Error> {
    check_l(l)?;
    edges(
        &Consts::new(l),
        n,
        Form::BesselRatio,
        MAX_ITER,
        EDGE_TOL_FINE,
    )
}

/// $\Phi_l(x)$: the effective tension $\Gamma$ at which $x = \tilde\omega_R^2$ solves
/// Eq. DispersionSphere of the paper, the explicit inverse of the dispersion relation.
///
/// Increasing in $x$ between the branch edges ([`branch_edges`]); at an edge it has a pole (the
/// value there is huge or $\pm\infty$, never NaN). Any finite real $x$.
///
/// ```
/// use elastocap_dispersion::sphere::{Form, tension_of_omega2};
/// // At ω = 0 it is the static threshold −19/20 of l = 2.
/// assert!((tension_of_omega2(2, 0.0, Form::BesselRatio).unwrap() + 0.95).abs() < 1e-15);
/// ```
pub fn tension_of_omega2(l: u32, omega2: f64, form: Form) -> Result<f64, Error> {
    check_l(l)?;
    check_finite("omega2", omega2)?;
    tension_of(&Consts::new(l), omega2, form)
}

/// The reduced relation $D(x)$, Eq. DispersionSphere of the paper divided by the trivial factor
/// $\tilde\omega^{l+1}/(2l+1)!!$: $D(x) = (2l+3)A f_l(x) - 2Bf_{l+1}(x)$, entire and real in
/// $x = \tilde\omega_R^2$, with $f_l = {}_0F_1(;l+3/2;-x/4)$ from `elastocap_special::hyp0f1`.
///
/// For $x \to 0$: $D(0) = -(l-1)\,[4l^2+8l+6 + \Gamma\, l(l+2)(2l+1)]$. `Err` where ₀F₁ overflows
/// (large $-x$ at large $l$); the solvers use the overflow-free forms instead.
///
/// ```
/// use elastocap_dispersion::sphere::reduced_relation;
/// // D(0) = −(l−1)(4l²+8l+6 + Γ l(l+2)(2l+1)): l = 3, Γ = 1 → −2·(66 + 105)
/// assert!((reduced_relation(3, 0.0, 1.0).unwrap() + 342.0).abs() < 1e-12);
/// ```
pub fn reduced_relation(l: u32, omega2: f64, gamma_eff: f64) -> Result<f64, Error> {
    check_l(l)?;
    check_finite("omega2", omega2)?;
    check_finite("gamma_eff", gamma_eff)?;
    let lf = f64::from(l);
    let big_l = lf * (lf - 1.0) * (lf + 2.0);
    let x = omega2;
    let fl = elastocap_special::hyp0f1(lf + 1.5, -0.25 * x);
    let fl1 = elastocap_special::hyp0f1(lf + 2.5, -0.25 * x);
    let a = x - 2.0 * (lf - 1.0) * (2.0 * lf + 1.0) - gamma_eff * big_l;
    let b = x - big_l * (2.0 + gamma_eff);
    let d = (2.0 * lf + 3.0) * a * fl - 2.0 * b * fl1;
    if d.is_finite() {
        Ok(d)
    } else {
        Err(Error::InvalidParameter {
            name: "omega2",
            value: x,
            allowed: "|ω̃²| small enough that ₀F₁ stays finite",
        })
    }
}

/// Eq. DispersionSphere of the paper exactly as printed, for complex $\tilde\omega_R$:
/// $\tilde\omega[2+\tilde\omega^2 - l^3\Gamma + 2l(1+\Gamma) - l^2(4+\Gamma)]j_l(\tilde\omega)
///  - 2[\tilde\omega^2 + l(2+\Gamma)(2-l-l^2)]j_{l+1}(\tilde\omega)$.
///
/// It vanishes like $\tilde\omega^{l+1}$ at the origin and underflows for $|\tilde\omega| \ll l$;
/// use it for checks only (the solvers use [`reduced_relation`]'s overflow-free equivalents).
///
/// ```
/// use elastocap_dispersion::sphere::printed_relation;
/// use num_complex::Complex64;
/// let v = printed_relation(2, Complex64::new(2.665622189235601, 0.0), 0.0).unwrap();
/// assert!(v.norm() < 1e-14);
/// ```
pub fn printed_relation(l: u32, omega: Complex64, gamma_eff: f64) -> Result<Complex64, Error> {
    check_l(l)?;
    check_finite("gamma_eff", gamma_eff)?;
    check_finite("omega.re", omega.re)?;
    check_finite("omega.im", omega.im)?;
    let lf = f64::from(l);
    let g = gamma_eff;
    let w = omega;
    let w2 = w * w;
    let a = w2 + (2.0 - lf.powi(3) * g + 2.0 * lf * (1.0 + g) - lf * lf * (4.0 + g));
    let b = w2 + lf * (2.0 + g) * (2.0 - lf - lf * lf);
    Ok(w * a * elastocap_special::spherical_jn(l, w)
        - 2.0 * b * elastocap_special::spherical_jn(l + 1, w))
}

/// $\Gamma_c(l) = -2(2l^2+4l+3)/(l(l+2)(2l+1))$: the effective tension at which mode $l$ is
/// marginal ($\tilde\omega_R = 0$ solves Eq. DispersionSphere of the paper). Closed form; the
/// bending modulus enters only through $\Gamma$.
///
/// ```
/// use elastocap_dispersion::sphere::critical_tension;
/// assert!((critical_tension(2).unwrap() - (-19.0 / 20.0)).abs() < 1e-16);
/// assert!((critical_tension(3).unwrap() - (-22.0 / 35.0)).abs() < 1e-16);
/// ```
pub fn critical_tension(l: u32) -> Result<f64, Error> {
    check_l(l)?;
    Ok(critical_tension_unchecked(l))
}

/// $\tilde\gamma_R$ (< 0) at which mode $l$ goes unstable at bending modulus $\tilde\kappa_R$:
/// $\Gamma_c(l) - \tilde\kappa_R l(l+1)$ (Eq. DispersionSphere with Eq. SphericalGammaShift2 of
/// the paper, $c_0 = 0$). Valid for $2 \le l \le 10^6$, $\tilde\kappa_R \ge 0$.
///
/// ```
/// use elastocap_dispersion::sphere::threshold_gamma;
/// assert!((threshold_gamma(2, 0.0).unwrap() + 0.95).abs() < 1e-16);
/// assert!((threshold_gamma(2, 0.1).unwrap() + 1.55).abs() < 1e-15);
/// ```
pub fn threshold_gamma(l: u32, kappa_r: f64) -> Result<f64, Error> {
    threshold_gamma_c0(l, kappa_r, 0.0)
}

/// [`threshold_gamma`] with spontaneous curvature: $\Gamma_c(l) - \tilde\kappa_R[l(l+1) +
/// 2\tilde c_0(2+\tilde c_0)]$ (Eq. SphericalGammaShift2 of the paper). The shift does not depend
/// on $l$, so it moves every threshold alike and never changes the selected mode.
///
/// ```
/// use elastocap_dispersion::sphere::threshold_gamma_c0;
/// // c̃_0 = −1 (preferred curvature = the sphere's) lowers Γ by 2κ̃: the threshold rises by 2κ̃.
/// let t = threshold_gamma_c0(2, 0.1, -1.0).unwrap();
/// assert!((t - (-1.55 + 0.2)).abs() < 1e-15);
/// ```
pub fn threshold_gamma_c0(l: u32, kappa_r: f64, c0_r: f64) -> Result<f64, Error> {
    check_l(l)?;
    check_kappa(kappa_r)?;
    check_finite("c0_r", c0_r)?;
    let lf = f64::from(l);
    Ok(critical_tension_unchecked(l) - kappa_r * (lf * (lf + 1.0) + 2.0 * c0_r * (2.0 + c0_r)))
}

fn boundary_unchecked(l: u32) -> f64 {
    let x = f64::from(l);
    let num = (((4.0 * x + 24.0) * x + 62.0) * x + 72.0) * x + 27.0;
    let den = x * (x + 1.0) * (x + 1.0) * (x + 2.0) * (x + 3.0) * (2.0 * x + 1.0) * (2.0 * x + 3.0);
    num / den
}

/// The bending modulus $\tilde\kappa_R = b_l$ at which modes $l$ and $l+1$ go unstable at the
/// same $\tilde\gamma_R$: the border between the regions of Fig. 2b of the paper.
///
/// $b_l = (4l^4+24l^3+62l^2+72l+27)/(l(l+1)^2(l+2)(l+3)(2l+1)(2l+3))$, from
/// $\Gamma_c(l) - b_l l(l+1) = \Gamma_c(l+1) - b_l(l+1)(l+2)$; strictly decreasing, $\sim l^{-3}$.
///
/// ```
/// use elastocap_dispersion::sphere::mode_boundary;
/// assert!((mode_boundary(2).unwrap() - 3.0 / 56.0).abs() < 1e-17);
/// ```
pub fn mode_boundary(l: u32) -> Result<f64, Error> {
    check_l(l)?;
    Ok(boundary_unchecked(l))
}

/// Smallest $\tilde\kappa_R$ accepted by [`first_unstable_mode`]: the selected $l \approx
/// \tilde\kappa_R^{-1/3}$ must stay below [`MAX_L`].
pub const MIN_KAPPA_R: f64 = 1e-18;

/// The first mode to go unstable as activity grows, and its threshold: the $l \ge 2$ maximising
/// [`threshold_gamma`] at this $\tilde\kappa_R$ (Fig. 2b of the paper). Exactly on a boundary
/// $\tilde\kappa_R = b_l$ ([`mode_boundary`]) the smaller $l$ is returned.
///
/// Valid for $10^{-18} \le \tilde\kappa_R < \infty$; at $\tilde\kappa_R = 0$ every threshold is
/// below zero but they approach 0 as $l \to \infty$, so no mode is first (`Err`).
///
/// ```
/// use elastocap_dispersion::sphere::first_unstable_mode;
/// assert_eq!(first_unstable_mode(1.0).unwrap(), (2, -0.95 - 6.0));
/// let (l, g) = first_unstable_mode(0.03).unwrap(); // between b_3 = 0.0195 and b_2 = 0.0536
/// assert_eq!(l, 3);
/// assert!((g - (-22.0 / 35.0 - 0.36)).abs() < 1e-15);
/// ```
pub fn first_unstable_mode(kappa_r: f64) -> Result<(u32, f64), Error> {
    if !(kappa_r.is_finite() && kappa_r >= MIN_KAPPA_R) {
        return Err(Error::InvalidParameter {
            name: "kappa_r",
            value: kappa_r,
            allowed: "finite κ̃_R ≥ 1e-18 (at κ̃_R = 0 the thresholds approach 0 as l → ∞)",
        });
    }
    // b_l ≈ l^{-3}: start there, then walk to b_l ≤ κ̃ < b_{l−1}.
    let mut l = (kappa_r.powf(-1.0 / 3.0).floor() as u32).clamp(2, MAX_L);
    while l < MAX_L && boundary_unchecked(l) > kappa_r {
        l += 1;
    }
    while l > 2 && boundary_unchecked(l - 1) <= kappa_r {
        l -= 1;
    }
    Ok((l, threshold_gamma(l, kappa_r)?))
}

/// Maps the half-space variables of Eq. nondim1 to the sphere's at polar number $l$ (with
/// $l = qR$): $\tilde\gamma_R = -\tilde q_\gamma/l$, $\tilde\kappa_R = \tilde\kappa_\gamma\tilde
/// q_\gamma^3/l^3$; then $\tilde\omega_\gamma = \tilde\omega_R\,\tilde q_\gamma/l$. As $l \to \infty$
/// the sphere's $s = 1$ mode tends to the planar surface wave of Eq. DispersionDimensionless.
///
/// ```
/// use elastocap_dispersion::sphere::planar_scaling;
/// let (g, k) = planar_scaling(100, 3.0, 1.0 / 27.0).unwrap();
/// assert!((g + 0.03).abs() < 1e-16 && (k - 1e-6).abs() < 1e-20);
/// ```
pub fn planar_scaling(l: u32, q_gamma: f64, kappa_gamma: f64) -> Result<(f64, f64), Error> {
    check_l(l)?;
    if !(q_gamma.is_finite() && q_gamma > 0.0) {
        return Err(Error::InvalidParameter {
            name: "q_gamma",
            value: q_gamma,
            allowed: "finite q̃_γ > 0",
        });
    }
    if !(kappa_gamma.is_finite() && kappa_gamma >= 0.0) {
        return Err(Error::InvalidParameter {
            name: "kappa_gamma",
            value: kappa_gamma,
            allowed: "finite κ̃_γ ≥ 0",
        });
    }
    let lf = f64::from(l);
    Ok((-q_gamma / lf, kappa_gamma * (q_gamma / lf).powi(3)))
}
