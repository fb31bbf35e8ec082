//! Table-driven power series `j_l(z) = z^l/(2l+1)!! Σ_k a_k(l) (−z²/4)^k`,
//! `a_k(l) = 1/(k! (l+3/2)_k)`, for `|z|² ≤ l + 3/2` and `l ≤` [`L_TAB`].
//!
//! The coefficients `a_k(l)` (`k ≤ 16`) and `1/(2l+1)!!` (as mantissa and binary exponent) are
//! built once, in double-double, and rounded once; the series is then a fixed 17-term
//! polynomial in `w = −z²/4` evaluated by Estrin's scheme (short dependency chains): with
//! `|w|/(l+3/2) ≤ 1/4` the first omitted term is below `4^{−17}/17! < 2e-22` of the sum.
//! `z^l` is formed from the exactly scaled `ẑ = z·2^{−e}` (`|ẑ| ∈ [1/2, 1)`) by four
//! interleaved chains of multiplications by `ẑ` itself (each rounding independent: error
//! `~√l·ε`, not the `l·ε` of repeated squaring); the scale `2^{el}` is applied once at the end.

use crate::debye::Dd;
use crate::scale::{exponent, ldexp};
use num_complex::Complex64;
use std::sync::OnceLock;

/// Largest order served by the tables.
pub(crate) const L_TAB: u32 = 255;
/// Number of terms after the constant one (long form, `|w|/(l+3/2) ≤ 4`).
const NL: usize = 32;
/// The short form is used up to this `u = |w|/(l+3/2)`: the first omitted term is below
/// `u^17/17! < 2e-25`.
const U_SHORT: f64 = 0.25;
/// The long form up to this `u`: first omitted term below `u^33/33! < 6e-22` (relative to
/// `Σ|terms|`, itself at most [`LOSS_MAX`] times the sum).
const U_LONG: f64 = 3.0;
/// The long form is rejected if `Σ|terms| > LOSS_MAX · |Σ terms|`.
const LOSS_MAX: f64 = 8.0;

struct Tab {
    /// `a_k(l)`, `k = 0..=NL`, per `l`.
    a: Vec<[f64; NL + 1]>,
    /// `1/(2l+1)!! = m · 2^e`, `m ∈ [1, 2)`.
    dfact: Vec<(f64, i64)>,
}

fn tab() -> &'static Tab {
    static T: OnceLock<Tab> = OnceLock::new();
    T.get_or_init(|| {
        let mut a = Vec::with_capacity(L_TAB as usize + 1);
        let mut dfact = Vec::with_capacity(L_TAB as usize + 1);
        // (2l+1)!! as a double-double mantissa in [1, 2) and an exponent.
        let mut m = Dd::new(1.0);
        let mut e: i64 = 0;
        for l in 0..=L_TAB {
            if l > 0 {
                m = m.mul_f(2.0 * f64::from(l) + 1.0);
                let ee = exponent(m.hi);
                m = Dd {
                    hi: ldexp(m.hi, -ee),
                    lo: ldexp(m.lo, -ee),
                };
                e += ee;
            }
            let inv = Dd::new(1.0).div(m);
            let ei = exponent(inv.hi);
            dfact.push((ldexp(inv.hi, -ei), ei - e));
            let b = f64::from(l) + 1.5;
            let mut d = Dd::new(1.0);
            let mut row = [0.0; NL + 1];
            row[0] = 1.0;
            for (k, r) in row.iter_mut().enumerate().skip(1) {
                let kf = k as f64;
                d = d.mul_f(kf * (b + kf - 1.0));
                *r = Dd::new(1.0).div(d).hi;
            }
            a.push(row);
        }
        Tab { a, dfact }
    })
}

/// `Σ_{k≤16} c_k w^k` by Estrin's scheme, given `w, w², w⁴, w⁸, w¹⁶`.
#[inline]
fn estrin16(c: &[f64], w: Complex64, w2: Complex64, w4: Complex64, w8: Complex64) -> Complex64 {
    let p = |i: usize| w * c[i + 1] + c[i];
    let q0 = p(0) + w2 * p(2);
    let q1 = p(4) + w2 * p(6);
    let q2 = p(8) + w2 * p(10);
    let q3 = p(12) + w2 * p(14);
    let r0 = q0 + w4 * q1;
    let r1 = q2 + w4 * q3;
    r0 + w8 * r1
}

/// Real version of [`estrin16`].
#[inline]
fn estrin16_r(c: &[f64], w: f64, w2: f64, w4: f64, w8: f64) -> f64 {
    let p = |i: usize| c[i] + c[i + 1] * w;
    let q0 = p(0) + w2 * p(2);
    let q1 = p(4) + w2 * p(6);
    let q2 = p(8) + w2 * p(10);
    let q3 = p(12) + w2 * p(14);
    let r0 = q0 + w4 * q1;
    let r1 = q2 + w4 * q3;
    r0 + w8 * r1
}

/// `Σ_{k≤16} c_k w^k`.
#[inline]
fn estrin(c: &[f64; NL + 1], w: Complex64) -> Complex64 {
    let w2 = w * w;
    let w4 = w2 * w2;
    let w8 = w4 * w4;
    estrin16(&c[..16], w, w2, w4, w8) + w8 * w8 * c[16]
}

/// `Σ_{k≤16} c_k w^k` (real).
#[inline]
fn estrin_r(c: &[f64; NL + 1], w: f64) -> f64 {
    let w2 = w * w;
    let w4 = w2 * w2;
    let w8 = w4 * w4;
    estrin16_r(&c[..16], w, w2, w4, w8) + w8 * w8 * c[16]
}

/// `ẑ^l` by four interleaved chains (`|ẑ| ∈ [1/2, 1)`, no over/underflow for `l ≤ 1000`).
#[inline]
fn powu(zh: Complex64, l: u32) -> Complex64 {
    let one = Complex64::new(1.0, 0.0);
    let (mut a, mut b, mut c, mut d) = (one, one, one, one);
    for _ in 0..l / 4 {
        a *= zh;
        b *= zh;
        c *= zh;
        d *= zh;
    }
    for _ in 0..l % 4 {
        a *= zh;
    }
    (a * b) * (c * d)
}

/// A necessary condition for [`jn_c_long`] to apply, from `|z|²` alone (no complex square):
/// `|z|²/4 ≤ U_LONG (l + 3/2)` with a relative margin of `1e-12` over the rounding of
/// `|z²/4|`, so that `jn_c_long` itself makes every decision it made before.
#[inline]
pub(crate) fn long_may_apply(l: u32, abs2: f64) -> bool {
    l <= L_TAB && 0.25 * abs2 <= U_LONG * (f64::from(l) + 1.5) * (1.0 + 1e-12)
}

/// `j_l(z)` by the 33-term series for `l ≤ L_TAB` and `|z|²/4 ≤ U_LONG (l + 3/2)`, or `None`
/// where the terms cancel by more than a factor [`LOSS_MAX`] (near the real axis for larger
/// `|z|`). Error `≲ LOSS_MAX · 4ε` from the sum plus `√l·ε` from `z^l`.
pub(crate) fn jn_c_long(l: u32, z: Complex64) -> Option<Complex64> {
    let w = z * z * -0.25;
    let aw = w.norm_sqr().sqrt();
    let b = f64::from(l) + 1.5;
    if l > L_TAB || aw > U_LONG * b {
        return None;
    }
    if aw <= U_SHORT * b {
        return Some(jn_c(l, z, false));
    }
    let t = tab();
    let c = &t.a[l as usize];
    let w2 = w * w;
    let w4 = w2 * w2;
    let w8 = w4 * w4;
    let w16 = w8 * w8;
    let s = estrin16(&c[..16], w, w2, w4, w8)
        + w16 * (estrin16(&c[16..32], w, w2, w4, w8) + w16 * c[32]);
    // Σ|a_k||w|^k (all a_k > 0).
    let a2 = aw * aw;
    let a4 = a2 * a2;
    let a8 = a4 * a4;
    let a16 = a8 * a8;
    let sa = estrin16_r(&c[..16], aw, a2, a4, a8)
        + a16 * (estrin16_r(&c[16..32], aw, a2, a4, a8) + a16 * c[32]);
    if sa > LOSS_MAX * s.norm_sqr().sqrt() {
        return None;
    }
    let ez = exponent(z.re.abs().max(z.im.abs())) + 1;
    let zh = Complex64::new(ldexp(z.re, -ez), ldexp(z.im, -ez));
    let (dm, de) = t.dfact[l as usize];
    let v = powu(zh, l) * s * dm;
    let p = ez * i64::from(l) + de;
    Some(Complex64::new(ldexp(v.re, p), ldexp(v.im, p)))
}

/// `j_l(z)` (or `i_l`-type `modified` sign `+z²/4`) for `l ≤ L_TAB`, `|z|² ≤ l + 3/2`,
/// `z ≠ 0` finite.
pub(crate) fn jn_c(l: u32, z: Complex64, modified: bool) -> Complex64 {
    let t = tab();
    let ez = exponent(z.re.abs().max(z.im.abs())) + 1;
    let zh = Complex64::new(ldexp(z.re, -ez), ldexp(z.im, -ez));
    let w = z * z * if modified { 0.25 } else { -0.25 };
    let s = estrin(&t.a[l as usize], w);
    let (dm, de) = t.dfact[l as usize];
    let v = powu(zh, l) * s * dm;
    let p = ez * i64::from(l) + de;
    Complex64::new(ldexp(v.re, p), ldexp(v.im, p))
}

/// Real `j_l(x)` (`sign = −1`) or `i_l(x)` (`sign = +1`) as `(m, e)`, value `m · 2^e`, for
/// `l ≤ L_TAB`, `0 < x² ≤ l + 3/2`.
pub(crate) fn parts_r(l: u32, x: f64, sign: f64) -> (f64, i64) {
    let t = tab();
    let ex = exponent(x) + 1;
    let xh = ldexp(x, -ex);
    let w = sign * 0.25 * x * x;
    let s = estrin_r(&t.a[l as usize], w);
    let (dm, de) = t.dfact[l as usize];
    // x̂^l: four chains.
    let (mut a, mut b, mut c, mut d) = (1.0, 1.0, 1.0, 1.0);
    for _ in 0..l / 4 {
        a *= xh;
        b *= xh;
        c *= xh;
        d *= xh;
    }
    for _ in 0..l % 4 {
        a *= xh;
    }
    ((a * b) * (c * d) * s * dm, ex * i64::from(l) + de)
}
