//! Evaluation of the reduced dispersion relation of the incompressible sphere in real
//! arithmetic in $x = \tilde\omega_R^2$.
//!
//! Everything is built on one real function of $x$, the ratio
//! $R_l(x) = {}_0F_1(;l+5/2;-x/4)\,/\,{}_0F_1(;l+3/2;-x/4) = (2l+3)\,j_{l+1}(\omega)/(\omega\, j_l(\omega))$,
//! with $R_l(0) = 1$, increasing on every interval between its poles (the zeros of $j_l$).

use elastocap_special::{hyp0f1, spherical_jn_ratio, spherical_jn_real};
use num_complex::Complex64;

use crate::Error;

/// How the Bessel ratio $R_l(x)$ is evaluated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[non_exhaustive]
pub enum Form {
    /// The continued fraction of `elastocap_special::spherical_jn_ratio` at $\omega = \sqrt{x}$
    /// ($x > 0$) or $\omega = i\sqrt{-x}$ ($x < 0$); never overflows. The default.
    #[default]
    BesselRatio,
    /// The quotient of two `elastocap_special::hyp0f1` values; overflows for large $-x$ and is
    /// slower for large $x$ (kept for the bench and as an independent check).
    Hyp0f1,
}

/// The $l$-dependent constants of the reduced relation.
#[derive(Clone, Copy, Debug)]
pub(super) struct Consts {
    pub l: u32,
    /// $L = l(l-1)(l+2)$, Rayleigh's factor.
    pub big_l: f64,
    /// $T = (2l+3)/2$: $R_l = T$ at the edges $P_k$ of the radial branches.
    pub t: f64,
    /// $\beta = (2l+1)(2l+3)/(2l(l+2))$.
    pub beta: f64,
    /// $c = 4(l^2-1)/(l(l+2)(2l+1)(2l+5))$, the coefficient in $K(x)$.
    pub c: f64,
    /// $\Gamma_c(l)$, the static threshold.
    pub gamma_c: f64,
}

impl Consts {
    pub fn new(l: u32) -> Self {
        let lf = f64::from(l);
        Consts {
            l,
            big_l: lf * (lf - 1.0) * (lf + 2.0),
            t: lf + 1.5,
            beta: (2.0 * lf + 1.0) * (2.0 * lf + 3.0) / (2.0 * lf * (lf + 2.0)),
            c: 4.0 * (lf * lf - 1.0) / (lf * (lf + 2.0) * (2.0 * lf + 1.0) * (2.0 * lf + 5.0)),
            gamma_c: critical_tension_unchecked(l),
        }
    }
}

/// $\Gamma_c(l) = -2(2l^2+4l+3)/(l(l+2)(2l+1))$ without validation.
pub(super) fn critical_tension_unchecked(l: u32) -> f64 {
    let lf = f64::from(l);
    -2.0 * (2.0 * lf * lf + 4.0 * lf + 3.0) / (lf * (lf + 2.0) * (2.0 * lf + 1.0))
}

/// $R_l(x)$; `Err` only for [`Form::Hyp0f1`] where ₀F₁ overflows.
pub(super) fn ratio(l: u32, x: f64, form: Form) -> Result<f64, Error> {
    if x == 0.0 {
        return Ok(1.0);
    }
    let k = f64::from(2 * l + 3);
    let v = match form {
        Form::BesselRatio => {
            if x > 0.0 {
                let w = x.sqrt();
                k * spherical_jn_ratio(l, Complex64::new(w, 0.0)).re / w
            } else {
                // j_{l+1}(iy)/j_l(iy) = i · i_{l+1}(y)/i_l(y): the real ratio sits in the imaginary part.
                let y = (-x).sqrt();
                k * spherical_jn_ratio(l, Complex64::new(0.0, y)).im / y
            }
        }
        Form::Hyp0f1 => {
            let lf = f64::from(l);
            hyp0f1(lf + 2.5, -0.25 * x) / hyp0f1(lf + 1.5, -0.25 * x)
        }
    };
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::InvalidParameter {
            name: "omega2",
            value: x,
            allowed: "|ω̃²| small enough that ₀F₁ stays finite (use Form::BesselRatio)",
        })
    }
}

/// $\Phi_l(x)$: the effective tension $\Gamma$ for which $x = \tilde\omega_R^2$ solves the relation.
///
/// $\Phi_l(x) = x/L + 4(R-\beta)/(2l+3-2R)$, or with $S = 1/R$ when $|R| > 1$ so that the
/// poles of $R$ (zeros of $j_l$, where $\Phi$ is finite) cost nothing.
pub(super) fn tension_of(k: &Consts, x: f64, form: Form) -> Result<f64, Error> {
    let r = ratio(k.l, x, form)?;
    let two_t = 2.0 * k.t;
    let v = if r.abs() <= 1.0 {
        x / k.big_l + 4.0 * (r - k.beta) / (two_t - 2.0 * r)
    } else {
        let s = 1.0 / r;
        x / k.big_l + 4.0 * (1.0 - k.beta * s) / (two_t * s - 2.0)
    };
    Ok(v)
}

/// $\hat D(x) = D(x)/(L(|f_l| + |f_{l+1}|))$ up to a positive factor: the entire relation
/// $D(x) = (2l+3)A f_l - 2Bf_{l+1}$ rescaled so it never overflows; same sign and zeros as $D$.
///
/// Only for $x > 0$ (the branches $s \ge 2$), where the signs of $f_l$, $f_{l+1}$ are those of
/// $j_l(\omega)$, $j_{l+1}(\omega)$.
pub(super) fn d_hat(k: &Consts, x: f64, big_gamma: f64, form: Form) -> Result<f64, Error> {
    let r = ratio(k.l, x, form)?;
    let w = x.sqrt();
    let two_t = 2.0 * k.t;
    let a = x / k.big_l - big_gamma;
    let v = if r.abs() <= 1.0 {
        let sgn = spherical_jn_real(k.l, w).signum();
        sgn * (a * (two_t - 2.0 * r) + 4.0 * (r - k.beta)) / (1.0 + r.abs())
    } else {
        let s = 1.0 / r;
        let sgn = spherical_jn_real(k.l + 1, w).signum();
        sgn * (a * (two_t * s - 2.0) + 4.0 * (1.0 - k.beta * s)) / (1.0 + s.abs())
    };
    Ok(v)
}

/// The s = 1 function $\tilde h(x) = x[(2l+3-2R_l)/L + cR_lR_{l+1}] - \delta(2l+3-2R_l)$,
/// $\delta = \Gamma - \Gamma_c$: $(2l+3-2R_l)(\Phi_l(x)-\Gamma)$ written so that no term cancels
/// as $x \to 0$. Valid on $(-\infty, P_1]$. Returns $(\tilde h, \text{scale})$ with the size of
/// its terms before cancellation, for a relative residual.
pub(super) fn h_s1(k: &Consts, x: f64, delta: f64, form: Form) -> Result<(f64, f64), Error> {
    let r0 = ratio(k.l, x, form)?;
    let r1 = ratio(k.l + 1, x, form)?;
    let n = 2.0 * k.t - 2.0 * r0;
    let a = x * (n / k.big_l + k.c * r0 * r1);
    let b = delta * n;
    // the size of the terms before any cancellation, n included (it vanishes at P_1)
    let n_size = 2.0 * k.t + 2.0 * r0.abs();
    let scale = x.abs() * (n_size / k.big_l + k.c * (r0 * r1).abs()) + delta.abs() * n_size;
    Ok((a - b, scale))
}

/// $K(0) = 1/L + c/(2l+1)$: $\Phi_l(x) = \Gamma_c + xK(x)$ and $K(x) \le K(0)$ for $x \le 0$.
pub(super) fn k0(k: &Consts) -> f64 {
    1.0 / k.big_l + k.c / (2.0 * k.t - 2.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forms_agree_in_the_safe_range() {
        for l in [2u32, 5, 30] {
            for x in [-50.0, -1.0, -1e-6, 1e-6, 3.0, 40.0] {
                let a = ratio(l, x, Form::BesselRatio).unwrap();
                let b = ratio(l, x, Form::Hyp0f1).unwrap();
                assert!((a - b).abs() <= 1e-13 * a.abs(), "l={l} x={x}: {a} vs {b}");
            }
        }
    }

    #[test]
    fn ratio_is_one_at_zero_and_continuous() {
        for l in [2u32, 1000] {
            let r = ratio(l, 1e-300, Form::BesselRatio).unwrap();
            assert!((r - 1.0).abs() < 1e-15);
            let r = ratio(l, -1e-300, Form::BesselRatio).unwrap();
            assert!((r - 1.0).abs() < 1e-15);
        }
    }
}
