//! Batch forms of the spherical Bessel functions: all orders `0..=l` at one argument, and one
//! order over a slice of arguments.
//!
//! # All orders at one `z`
//!
//! [`spherical_jn_orders_into`] evaluates the two top orders `j_L`, `j_{L+1}` with
//! [`spherical_jn`] (each to the accuracy documented in [`crate::bessel`]) and fills the rest by
//! the backward recurrence `j_{k−1} = (2k+1)/z · j_k − j_{k+1}` (with a double-double `1/z`),
//! compensated: every step's rounding error is captured by error-free products and sums and
//! carried along, so the recurrence adds ~`L·ε²` instead of `√L·ε` (near zeros of `j_l` the
//! latter would be amplified by the envelope ratio; measured 4.5e-14 at `j_50(100)` without
//! compensation). Downwards, `j_l` is the dominant solution where `l > |z|` and the recurrence is
//! neutral in the oscillatory region `l < |z|` (for complex `z` the other Hankel solution even
//! dies out), so the top pair's errors do not grow. Cost: two scalar evaluations and `L`
//! recurrence steps of ~30 (real) or ~80 (complex) flops. Where the top orders underflow (`|j_L| < 1e-280`), the highest order
//! with a normal value is found by bisection and the orders above it are evaluated one by one;
//! where they overflow (`|Im z| ≳ 700`) every order is evaluated by [`spherical_jn`].
//!
//! # One order over many `z`
//!
//! [`spherical_jn_slice`] and [`spherical_jn_real_slice`] are loops over the scalar functions
//! (identical results), checked for matching lengths.

use crate::bessel::{spherical_jn, spherical_jn_real};
use crate::debye::{re_e, recur_comp_c, recur_comp_r};
use crate::error::Error;
use crate::scale::ldexp;

fn scale_c(v: Complex64, e: i64) -> Complex64 {
    Complex64::new(ldexp(v.re, e), ldexp(v.im, e))
}
use num_complex::Complex64;

/// Largest `lmax` accepted by the allocating forms ([`spherical_jn_orders`],
/// [`spherical_jn_real_orders`]).
pub const MAX_BATCH_ORDER: u32 = 1 << 24;

/// Smallest magnitude accepted for the recurrence's top pair (well above the subnormal range).
const SAFE_MIN: f64 = 1e-280;

fn big(v: Complex64) -> f64 {
    v.re.abs().max(v.im.abs())
}

/// The highest order `t' < t` whose pair `(j_t', j_{t'+1})` is `safe` (bisection; `safe` is
/// monotone in the order there, as `|j_t|` decreases with `t` above `|z|`), with that pair;
/// `None` if even order 0 is not safe.
fn highest_safe<P: Copy>(
    t: u32,
    pair: &impl Fn(u32) -> P,
    safe: &impl Fn(P) -> bool,
) -> Option<(u32, P)> {
    let p0 = pair(0);
    if !safe(p0) {
        return None;
    }
    let (mut lo, mut hi, mut plo) = (0u32, t, p0);
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        let pm = pair(mid);
        if safe(pm) {
            lo = mid;
            plo = pm;
        } else {
            hi = mid;
        }
    }
    Some((lo, plo))
}

/// `j_l(z)` for `l = 0..out.len()`, written to `out` (see the module docs).
///
/// ```
/// use elastocap_special::{Complex64, spherical_jn, spherical_jn_orders_into};
/// let z = Complex64::new(3.0, 0.5);
/// let mut out = [Complex64::new(0.0, 0.0); 8];
/// spherical_jn_orders_into(z, &mut out);
/// for (l, v) in out.iter().enumerate() {
///     let s = spherical_jn(l as u32, z);
///     assert!((v - s).norm() <= 1e-14 * s.norm());
/// }
/// ```
pub fn spherical_jn_orders_into(z: Complex64, out: &mut [Complex64]) {
    let n = out.len();
    let scalar = |out: &mut [Complex64], from: usize| {
        for (l, o) in out.iter_mut().enumerate().skip(from) {
            *o = spherical_jn(l as u32, z);
        }
    };
    let fin = |v: Complex64| v.re.is_finite() && v.im.is_finite();
    if n <= 2 || !fin(z) || z == Complex64::new(0.0, 0.0) || !(1e-100..=1e100).contains(&big(z)) {
        scalar(out, 0);
        return;
    }
    let Ok(lmax) = u32::try_from(n - 1) else {
        scalar(out, 0);
        return;
    };
    let az = z.norm();
    if z.im.abs() < NEAR_REAL && f64::from(lmax) + 1.0 <= FORWARD_FRACTION * az {
        // Oscillatory orders only: compensated forward recurrence from j_0, j_1.
        out[0] = spherical_jn(0, z);
        out[1] = spherical_jn(1, z);
        if !(fin(out[0]) && fin(out[1])) {
            scalar(out, 2);
            return;
        }
        let (a, b) = (out[1], out[0]);
        recur_comp_c(1..lmax, false, a, b, z, |k, v, e| out[k] = scale_c(v, e));
        return;
    }
    let top = backward_top(lmax, z);
    let pair = |t: u32| (spherical_jn(t, z), spherical_jn(t + 1, z));
    let safe =
        |p: (Complex64, Complex64)| big(p.0).max(big(p.1)) >= SAFE_MIN && fin(p.0) && fin(p.1);
    let mut t = top;
    let mut p = pair(t);
    if !safe(p) {
        if !(fin(p.0) && fin(p.1)) {
            scalar(out, 0);
            return;
        }
        // Bisection for the highest safe top order (|j_t| decreases with t above |z|).
        let Some((lo, plo)) = highest_safe(t, &pair, &safe) else {
            scalar(out, 0);
            return;
        };
        t = lo;
        p = plo;
        if (t as usize) + 2 <= lmax as usize {
            scalar(out, t as usize + 2);
        }
    }
    if t <= lmax {
        out[t as usize] = p.0;
        if t < lmax {
            out[t as usize + 1] = p.1;
        }
        recur_comp_c((1..=t).rev(), true, p.0, p.1, z, |k, v, e| {
            out[k] = scale_c(v, e)
        });
    } else {
        // Start above lmax: recur into a scratch buffer, keep the orders ≤ lmax.
        let mut buf = vec![Complex64::new(0.0, 0.0); t as usize + 1];
        recur_comp_c((1..=t).rev(), true, p.0, p.1, z, |k, v, e| {
            buf[k] = scale_c(v, e)
        });
        out.copy_from_slice(&buf[..n]);
    }
}

/// Near the real axis (`|Im z| <` this) the zeros of `j_l` lie close, and the top pair's
/// errors would be amplified there unless they die out first (see [`backward_top`]).
const NEAR_REAL: f64 = 10.0;
/// Orders `l + 1 ≤ FORWARD_FRACTION·|z|` are all oscillatory: forward recurrence from `j_0`,
/// `j_1` is neutral there (as in the scalar code).
const FORWARD_FRACTION: f64 = 0.5;
/// Required `Re E` at the start order of a backward recurrence near the real axis: the start
/// errors then reach the oscillatory orders damped by `e^{−2·3} < 3e-3`, which leaves them
/// below `1e-15` even at the envelope ratio ~100 of the reference points nearest to zeros.
const RE_E_START: f64 = 3.0;

/// The start order of the backward recurrence: `lmax`, or near the real axis the lowest order
/// `≥ lmax` with `Re E ≥ RE_E_START`.
fn backward_top(lmax: u32, z: Complex64) -> u32 {
    if z.im.abs() >= NEAR_REAL || re_e(lmax, z) >= RE_E_START {
        return lmax;
    }
    let mut lo = lmax;
    let mut d = 8u32;
    let mut hi = loop {
        let Some(m) = lmax.checked_add(d) else {
            return lmax;
        };
        if re_e(m, z) >= RE_E_START {
            break m;
        }
        lo = m;
        d = d.saturating_mul(2);
        if d > (1 << 28) {
            return lmax;
        }
    };
    while hi - lo > 4 {
        let mid = lo + (hi - lo) / 2;
        if re_e(mid, z) >= RE_E_START {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// `j_l(z)` for `l = 0..=lmax` (see [`spherical_jn_orders_into`]).
///
/// # Errors
/// [`Error::InvalidParameter`] if `lmax > MAX_BATCH_ORDER`.
pub fn spherical_jn_orders(lmax: u32, z: Complex64) -> Result<Vec<Complex64>, Error> {
    if lmax > MAX_BATCH_ORDER {
        return Err(Error::InvalidParameter {
            name: "lmax",
            value: f64::from(lmax),
            allowed: "lmax ≤ MAX_BATCH_ORDER = 2^24 (use spherical_jn for single high orders)",
        });
    }
    let mut out = vec![Complex64::new(0.0, 0.0); lmax as usize + 1];
    spherical_jn_orders_into(z, &mut out);
    Ok(out)
}

/// Real `j_l(x)` for `l = 0..out.len()`, written to `out` (as [`spherical_jn_orders_into`],
/// in real arithmetic).
///
/// ```
/// use elastocap_special::{spherical_jn_real, spherical_jn_real_orders_into};
/// let mut out = [0.0; 30];
/// spherical_jn_real_orders_into(12.5, &mut out);
/// for (l, v) in out.iter().enumerate() {
///     let s = spherical_jn_real(l as u32, 12.5);
///     assert!((v - s).abs() <= 1e-14 * s.abs().max(1e-3));
/// }
/// ```
pub fn spherical_jn_real_orders_into(x: f64, out: &mut [f64]) {
    let n = out.len();
    let scalar = |out: &mut [f64], from: usize| {
        for (l, o) in out.iter_mut().enumerate().skip(from) {
            *o = spherical_jn_real(l as u32, x);
        }
    };
    if n <= 2 || !x.is_finite() || !(1e-100..=1e100).contains(&x.abs()) {
        scalar(out, 0);
        return;
    }
    let Ok(lmax) = u32::try_from(n - 1) else {
        scalar(out, 0);
        return;
    };
    if f64::from(lmax) + 1.0 <= FORWARD_FRACTION * x.abs() {
        out[0] = spherical_jn_real(0, x);
        out[1] = spherical_jn_real(1, x);
        let (a, b) = (out[1], out[0]);
        recur_comp_r(1..lmax, false, a, b, x, |k, v, e| out[k] = ldexp(v, e));
        return;
    }
    let top = backward_top(lmax, Complex64::new(x.abs(), 0.0));
    let pair = |t: u32| (spherical_jn_real(t, x), spherical_jn_real(t + 1, x));
    let safe = |p: (f64, f64)| p.0.abs().max(p.1.abs()) >= SAFE_MIN;
    let mut t = top;
    let mut p = pair(t);
    if !safe(p) {
        // Bisection for the highest safe top order (|j_t| decreases with t above |z|).
        let Some((lo, plo)) = highest_safe(t, &pair, &safe) else {
            scalar(out, 0);
            return;
        };
        t = lo;
        p = plo;
        if (t as usize) + 2 <= lmax as usize {
            scalar(out, t as usize + 2);
        }
    }
    if t <= lmax {
        out[t as usize] = p.0;
        if t < lmax {
            out[t as usize + 1] = p.1;
        }
        recur_comp_r((1..=t).rev(), true, p.0, p.1, x, |k, v, e| {
            out[k] = ldexp(v, e)
        });
    } else {
        let mut buf = vec![0.0; t as usize + 1];
        recur_comp_r((1..=t).rev(), true, p.0, p.1, x, |k, v, e| {
            buf[k] = ldexp(v, e)
        });
        out.copy_from_slice(&buf[..n]);
    }
}

/// Real `j_l(x)` for `l = 0..=lmax` (see [`spherical_jn_real_orders_into`]).
///
/// # Errors
/// [`Error::InvalidParameter`] if `lmax > MAX_BATCH_ORDER`.
pub fn spherical_jn_real_orders(lmax: u32, x: f64) -> Result<Vec<f64>, Error> {
    if lmax > MAX_BATCH_ORDER {
        return Err(Error::InvalidParameter {
            name: "lmax",
            value: f64::from(lmax),
            allowed: "lmax ≤ MAX_BATCH_ORDER = 2^24 (use spherical_jn_real for single high orders)",
        });
    }
    let mut out = vec![0.0; lmax as usize + 1];
    spherical_jn_real_orders_into(x, &mut out);
    Ok(out)
}

/// `out[i] = j_l(zs[i])` (identical to calling [`spherical_jn`] per element).
///
/// ```
/// use elastocap_special::{Complex64, spherical_jn, spherical_jn_slice};
/// let zs = [Complex64::new(1.0, 0.0), Complex64::new(50.0, -3.0)];
/// let mut out = [Complex64::new(0.0, 0.0); 2];
/// spherical_jn_slice(7, &zs, &mut out).unwrap();
/// assert_eq!(out[1], spherical_jn(7, zs[1]));
/// ```
///
/// # Errors
/// [`Error::InvalidParameter`] if `zs` and `out` differ in length.
pub fn spherical_jn_slice(l: u32, zs: &[Complex64], out: &mut [Complex64]) -> Result<(), Error> {
    if zs.len() != out.len() {
        return Err(Error::InvalidParameter {
            name: "out.len()",
            value: out.len() as f64,
            allowed: "the length of the argument slice",
        });
    }
    for (o, &z) in out.iter_mut().zip(zs) {
        *o = spherical_jn(l, z);
    }
    Ok(())
}

/// `out[i] = j_l(xs[i])` for real arguments (identical to [`spherical_jn_real`] per element).
///
/// # Errors
/// [`Error::InvalidParameter`] if `xs` and `out` differ in length.
pub fn spherical_jn_real_slice(l: u32, xs: &[f64], out: &mut [f64]) -> Result<(), Error> {
    if xs.len() != out.len() {
        return Err(Error::InvalidParameter {
            name: "out.len()",
            value: out.len() as f64,
            allowed: "the length of the argument slice",
        });
    }
    for (o, &x) in out.iter_mut().zip(xs) {
        *o = spherical_jn_real(l, x);
    }
    Ok(())
}
