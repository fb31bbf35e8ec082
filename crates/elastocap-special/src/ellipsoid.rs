//! Removable-singularity-safe building blocks of the ellipsoid closed forms.
//!
//! Eq. AEllipsoid contains `arcsin(e)/e` with `e² = s = 1 − λ^{−3}`; Eq. Fbend contains
//! `artanh(√s)/√s` with `s = 1 − λ³`. For `λ < 1` the eccentricity is imaginary (`s < 0`,
//! `arcsin → arsinh`), for `λ > 1` the artanh argument is imaginary (`s < 0`, `artanh → arctan`),
//! and at `λ = 1` both are `0/0`. Written as functions of `s` both are real-analytic on
//! `s < 1` (they are `₂F₁(1/2, 1/2; 3/2; s)` and `₂F₁(1/2, 1; 3/2; s)`), which is how they are
//! evaluated here: a Taylor series for `|s| < 0.1`, elsewhere closed forms written so that no
//! step loses relative accuracy (`arcsin √s = atan2(√s, √(1−s))`,
//! `artanh √s = ln(1+√s) − ½ ln(1−s)` with `1 − s` exact for `s ≥ 1/2`).
//!
//! Taylor coefficients at any `s0 < 1` follow from the hypergeometric equation
//! `s(1−s) f'' + (c − (a+b+1)s) f' − ab f = 0`, which gives the three-term recurrence
//! `s0(1−s0)(k+1)(k+2) c_{k+2} + (k+1)((1−2s0)k + c − (a+b+1)s0) c_{k+1} − (k+a)(k+b) c_k = 0`.
//! It is run forward (from `c_0 = f(s0)`, `c_1 = f'(s0)`) where `f` is the dominant solution
//! (`|s0| ≥ 0.8|1−s0|`) and backward (Miller, normalised by `c_0 = f(s0)`) where `f` is the
//! minimal one, which also covers `s0 ≈ 0` where the leading coefficient vanishes.

use crate::Error;

const EPS: f64 = f64::EPSILON;
/// Below this |s| the Maclaurin series is used (≤ 16 terms for full precision).
const SERIES_RADIUS: f64 = 0.1;

/// `arcsin(√s)/√s` continued analytically to `s ≤ 1`.
///
/// `= arcsin(√s)/√s` for `0 < s ≤ 1`, `arsinh(√−s)/√−s` for `s < 0`, `1` at `s = 0`:
/// the ratio `arcsin(e)/e` of Eq. AEllipsoid of the paper with `s = e² = 1 − λ^{−3}`
/// (`s < 0` for `λ < 1`). Accurate to a few ulp for all `s ≤ 1`; tends to `0` as `s → −∞`
/// (`ln(2√−s)/√−s`), equals `π/2` at `s = 1`. Returns NaN for `s > 1` (complex there) and NaN in.
///
/// ```
/// use elastocap_special::asin_sqrt_ratio;
/// assert_eq!(asin_sqrt_ratio(0.0), 1.0);
/// assert!((asin_sqrt_ratio(1.0) - std::f64::consts::FRAC_PI_2).abs() < 1e-16);
/// assert!((asin_sqrt_ratio(-3.0) - 3.0_f64.sqrt().asinh() / 3.0_f64.sqrt()).abs() < 1e-16);
/// ```
pub fn asin_sqrt_ratio(s: f64) -> f64 {
    if s.is_nan() || s > 1.0 {
        return f64::NAN;
    }
    if s == f64::NEG_INFINITY {
        return 0.0;
    }
    if s.abs() < SERIES_RADIUS {
        // (1/2)_k/(k!(2k+1)) s^k
        let mut c = 1.0;
        let mut p = 1.0;
        let mut sum = 1.0;
        for k in 1..40 {
            let kf = k as f64;
            c *= (kf - 0.5) / kf;
            p *= s;
            let t = c * p / (2.0 * kf + 1.0);
            sum += t;
            if t.abs() < 0.25 * EPS * sum {
                break;
            }
        }
        return sum;
    }
    if s > 0.0 {
        let u = s.sqrt();
        u.atan2((1.0 - s).sqrt()) / u
    } else {
        let u = (-s).sqrt();
        asinh_accurate(u) / u
    }
}

/// `artanh(√s)/√s` continued analytically to `s < 1`.
///
/// `= artanh(√s)/√s` for `0 < s < 1`, `arctan(√−s)/√−s` for `s < 0`, `1` at `s = 0`:
/// the ratio in Eq. Fbend of the paper with `s = 1 − λ³` (`s < 0` for `λ > 1`).
/// Accurate to a few ulp; diverges like `−½ ln(1−s)` as `s → 1⁻` (returns `+inf` at
/// `s = 1`, i.e. λ = 0); tends to `0` like `π/(2√−s)` as `s → −∞`. NaN for `s > 1` and NaN in.
///
/// ```
/// use elastocap_special::atanh_sqrt_ratio;
/// assert_eq!(atanh_sqrt_ratio(0.0), 1.0);
/// assert!((atanh_sqrt_ratio(-1.0) - std::f64::consts::FRAC_PI_4).abs() < 1e-16);
/// assert!((atanh_sqrt_ratio(0.25) - 2.0 * 0.5_f64.atanh()).abs() < 1e-15);
/// ```
pub fn atanh_sqrt_ratio(s: f64) -> f64 {
    if s.is_nan() || s > 1.0 {
        return f64::NAN;
    }
    if s == 1.0 {
        return f64::INFINITY;
    }
    if s == f64::NEG_INFINITY {
        return 0.0;
    }
    if s.abs() < SERIES_RADIUS {
        let mut p = 1.0;
        let mut sum = 1.0;
        for k in 1..40 {
            p *= s;
            let t = p / (2.0 * k as f64 + 1.0);
            sum += t;
            if t.abs() < 0.25 * EPS * sum {
                break;
            }
        }
        return sum;
    }
    if s > 0.0 {
        let u = s.sqrt();
        let at = if s >= 0.5 {
            u.ln_1p() - 0.5 * (1.0 - s).ln()
        } else {
            0.5 * (2.0 * u / (1.0 - u)).ln_1p()
        };
        at / u
    } else {
        let u = (-s).sqrt();
        u.atan() / u
    }
}

/// `arsinh(u)` for `u > 0` with a few-ulp relative error (log form for large `u`, `ln_1p` form otherwise).
fn asinh_accurate(u: f64) -> f64 {
    if u > 1e8 {
        u.ln() + std::f64::consts::LN_2 + 0.25 / (u * u)
    } else {
        // asinh u = ln1p(u + u²/(1 + √(1+u²)))
        let u2 = u * u;
        (u + u2 / (1.0 + (1.0 + u2).sqrt())).ln_1p()
    }
}

/// Taylor coefficients of [`asin_sqrt_ratio`] at `s0`: `f(s0 + t) = Σ_{k=0}^{order} c_k t^k`.
///
/// For the expansions of Eq. AEllipsoid around λ = 1 (Eq. EllipsoidTaylor). Valid for
/// `s0 < 1` (radius of convergence `1 − s0`); relative accuracy ~1e-14 per coefficient.
/// Returns a vector of NaN for `s0 ≥ 1` or NaN (see [`try_asin_sqrt_ratio_taylor`]); `order`
/// is capped at [`MAX_TAYLOR_ORDER`].
///
/// ```
/// use elastocap_special::asin_sqrt_ratio_taylor;
/// let c = asin_sqrt_ratio_taylor(0.0, 3);
/// // 1 + s/6 + 3s²/40 + 5s³/112
/// let want = [1.0, 1.0 / 6.0, 3.0 / 40.0, 5.0 / 112.0];
/// for (a, b) in c.iter().zip(want) { assert!((a - b).abs() < 1e-16); }
/// ```
pub fn asin_sqrt_ratio_taylor(s0: f64, order: usize) -> Vec<f64> {
    try_asin_sqrt_ratio_taylor(s0, order)
        .unwrap_or_else(|_| vec![f64::NAN; order.min(MAX_TAYLOR_ORDER) + 1])
}

/// Taylor coefficients of [`atanh_sqrt_ratio`] at `s0` (Eq. Fbend around λ = 1).
///
/// Valid for `s0 < 1`; NaN vector otherwise (see [`try_atanh_sqrt_ratio_taylor`]).
///
/// ```
/// use elastocap_special::atanh_sqrt_ratio_taylor;
/// let c = atanh_sqrt_ratio_taylor(0.0, 3);
/// let want = [1.0, 1.0 / 3.0, 1.0 / 5.0, 1.0 / 7.0];
/// for (a, b) in c.iter().zip(want) { assert!((a - b).abs() < 1e-16); }
/// ```
pub fn atanh_sqrt_ratio_taylor(s0: f64, order: usize) -> Vec<f64> {
    try_atanh_sqrt_ratio_taylor(s0, order)
        .unwrap_or_else(|_| vec![f64::NAN; order.min(MAX_TAYLOR_ORDER) + 1])
}

/// Largest `order` accepted by the Taylor-coefficient functions.
pub const MAX_TAYLOR_ORDER: usize = 100_000;

/// [`asin_sqrt_ratio_taylor`] with a typed error for `s0 ≥ 1`, NaN, or `order > MAX_TAYLOR_ORDER`.
///
/// ```
/// use elastocap_special::{try_asin_sqrt_ratio_taylor, Error};
/// // at s0 = −1: f = arsinh(1) = ln(1+√2), f' = (1/√2 − f)/(−2)
/// let c = try_asin_sqrt_ratio_taylor(-1.0, 1).unwrap();
/// let f = 2f64.sqrt().ln_1p();
/// assert!((c[0] - f).abs() < 1e-16 && (c[1] - (0.5f64.sqrt() - f) / -2.0).abs() < 1e-15);
/// assert!(matches!(try_asin_sqrt_ratio_taylor(1.0, 2), Err(Error::InvalidParameter { .. })));
/// ```
pub fn try_asin_sqrt_ratio_taylor(s0: f64, order: usize) -> Result<Vec<f64>, Error> {
    check_s0(s0)?;
    check_order(order)?;
    let f0 = asin_sqrt_ratio(s0);
    // 2s f' + f = (1−s)^{−1/2}
    let f1 = || ((1.0 - s0).sqrt().recip() - f0) / (2.0 * s0);
    Ok(taylor_2f1(0.5, 0.5, 1.5, s0, f0, f1, order))
}

/// [`atanh_sqrt_ratio_taylor`] with a typed error for `s0 ≥ 1`, NaN, or `order > MAX_TAYLOR_ORDER`.
///
/// ```
/// use elastocap_special::try_atanh_sqrt_ratio_taylor;
/// // at s0 = −1: g = arctan(1) = π/4, g' = (1/2 − g)/(−2)
/// let c = try_atanh_sqrt_ratio_taylor(-1.0, 1).unwrap();
/// let g = std::f64::consts::FRAC_PI_4;
/// assert!((c[0] - g).abs() < 1e-16 && (c[1] - (0.5 - g) / -2.0).abs() < 1e-15);
/// ```
pub fn try_atanh_sqrt_ratio_taylor(s0: f64, order: usize) -> Result<Vec<f64>, Error> {
    check_s0(s0)?;
    check_order(order)?;
    let f0 = atanh_sqrt_ratio(s0);
    // 2s g' + g = 1/(1−s)
    let f1 = || ((1.0 - s0).recip() - f0) / (2.0 * s0);
    Ok(taylor_2f1(0.5, 1.0, 1.5, s0, f0, f1, order))
}

fn check_order(order: usize) -> Result<(), Error> {
    if order <= MAX_TAYLOR_ORDER {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name: "order",
            value: order as f64,
            allowed: "order ≤ 100000",
        })
    }
}

fn check_s0(s0: f64) -> Result<(), Error> {
    if s0.is_finite() && s0 < 1.0 {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name: "s0",
            value: s0,
            allowed: "finite s0 < 1",
        })
    }
}

/// Taylor coefficients at `s0` of the solution of the hypergeometric equation with value `f0`.
fn taylor_2f1(
    a: f64,
    b: f64,
    c: f64,
    s0: f64,
    f0: f64,
    f1: impl Fn() -> f64,
    order: usize,
) -> Vec<f64> {
    let aa = s0 * (1.0 - s0);
    let bb = 1.0 - 2.0 * s0;
    let dd = c - (a + b + 1.0) * s0;
    // Coefficients of c_{k+2}, c_{k+1}, c_k in the recurrence.
    let p2 = |k: f64| aa * (k + 1.0) * (k + 2.0);
    let p1 = |k: f64| (k + 1.0) * (bb * k + dd);
    let p0 = |k: f64| -(k + a) * (k + b);
    let rho = s0.abs() / (1.0 - s0);
    let mut out = vec![0.0; order + 1];
    out[0] = f0;
    if order == 0 {
        return out;
    }
    if rho >= 0.8 {
        out[1] = f1();
        for k in 0..order.saturating_sub(1) {
            let kf = k as f64;
            out[k + 2] = -(p1(kf) * out[k + 1] + p0(kf) * out[k]) / p2(kf);
        }
        return out;
    }
    // Miller: the wanted solution decays like (1−s0)^{−k} relative to |s0|^{−k} of the other.
    let extra = if rho == 0.0 {
        2
    } else {
        (38.0 / (1.0 / rho).ln()).ceil() as usize + 2
    };
    let top = order + extra;
    let mut hi = 0.0_f64; // c_{top+1}
    let mut cur = 1.0_f64; // c_top (arbitrary scale)
    let mut vals = vec![0.0; order + 1];
    for k in (0..top).rev() {
        // c_k = (p2(k) c_{k+2} + p1(k) c_{k+1}) / (−p0(k))
        let kf = k as f64;
        let lo = (p2(kf) * hi + p1(kf) * cur) / (-p0(kf));
        hi = cur;
        cur = lo;
        if cur.abs() > 1e200 {
            cur *= 1e-200;
            hi *= 1e-200;
            for v in vals.iter_mut() {
                *v *= 1e-200;
            }
        }
        if k <= order {
            vals[k] = cur;
        }
    }
    let scale = f0 / vals[0];
    for (o, v) in out.iter_mut().zip(vals) {
        *o = v * scale;
    }
    out[0] = f0;
    out
}
