//! Spherical Bessel functions of the first kind, `j_l(z)` for complex `z`, and the modified
//! function `i_l(x)`.
//!
//! Size: the regime dispatch of every public function with its documented error bounds;
//! the regimes' kernels live in `debye.rs`, `batch.rs` and the series tables.
//!
//! # Regimes of [`spherical_jn`] (tried in this order; `ν = l + 1/2`)
//!
//! | regime | method | error bound and why it is stable there |
//! |---|---|---|
//! | `|z|² ≤ l + 3/2`, `l ≤ 255` | power series `j_l(z) = z^l/(2l+1)!! · Σ_k a_k(l) w^k`, `w = −z²/4`, 17 terms, coefficients `a_k = 1/(k!(l+3/2)_k)` and `1/(2l+1)!!` built once in double-double (crate-private module `series`), Estrin evaluation, `z^l` by four interleaved chains | first omitted term `< 4^{−17}/17! < 2e-25`; cancellation at most `e^{1/2}`; `z^l` carries `√l·ε` (no shared powers); measured ≤ 2.8e-15 |
//! | same, `l > 255` | the same series with `z^l/(2l+1)!!` accumulated term by term with a separate exponent (huge `l` underflow detected early) | as above |
//! | `l ≥ 2`, `|w| ≤ 3(l+3/2)` and `Σ|terms| ≤ 8·|Σ terms|` | the series with 33 terms | first omitted term `< 3^{33}/33! < 6e-22` of `Σ|terms|`; cancellation checked at run time (≤ 8) |
//! | `l ≤ 1` otherwise | closed forms `sin z/z`, `(sin z/z − cos z)/z` | `|z| > 1.2`, so no cancellation beyond a factor ~3 |
//! | `(l+1)² ≤ 2|z|`, or `l+1 ≤ |z|/2`, `l ≤ 64` and `l²|Im z| ≤ 2|z|²` | forward recurrence from `j_0`, `j_1`, dividing by `z` as `z̄·(s_h + s_l)` with `1/|z|² = s_h + s_l` in double-double (each step rounds only its own product, as a division would; no rounded `1/z` perturbs `z`) | the two Hankel solutions grow at rates differing by `e^{l²|Im z|/|z|²}` ≤ e² (the error gain); errors are relative to the envelope |
//! | Debye screen `|p|³/ν ≤ 0.012`, `|p|/ν ≤ 0.02`, `p = ν/√(ν²−z²)` | Debye's expansion (crate-private module `debye`): `j_l = e^{−E}S₊/(2√(zR)) + [Im E > 0] e^{E}S₋/(2√(−zR))`, `E = ν ln((ν+R)/z) − R` in double-double, `S± = Σ (±1)^k U_k(p)/ν^k` summed until a term is `< 2^{-56}` (≤ 24 terms) | truncation: the first neglected term (`< 1.4e-17`); exponent: absolute error ≲ 1e-19·|E| + 4e-19·ν (an ordinary double `E` would cost 1e-13 at `|E| ~ 10³`); the Stokes-switched term is `< 1e-17` where it is switched; measured ≤ 4.3e-15 |
//! | near the turning point `z ≈ ν`, `|z| ≥ 20` | Miller's algorithm started from the Debye value at the nearest order `m > l` where the screen holds (normalisation exact at `m`), backward recurrence from `M > m` where the start error has died out by `e^{−40}`; compensated (error-free) steps from `l = 1500` | rounding `√(M−l)·ε`, amplified ~5× across the turning point: measured 1.1e-14 at `j_1000(1000)`, ≤ 4e-15 for `l = 2000..10⁴` (compensated) |
//! | otherwise (`|z| < 20` near the turning point) | continued fraction (modified Lentz) for `j_{l+1}/j_l`, then backward recurrence to `l = 0`, normalised by `j_0` or `j_1` (whichever is larger) | `j_l` is the minimal solution as `l` grows; `O(l + |z|)` with `|z| < 20` |
//!
//! [`spherical_jn_real`] follows the same table in real arithmetic: the real Debye forms are
//! `j_l = e^{−E}S/(2√(xR))` for `x < ν` and `j_l = (S_e cos ψ + S_o sin ψ)/√(xρ)`,
//! `ρ = √(x² − ν²)`, `ψ = ρ − ν atan(ρ/ν) − π/4` (double-double) for `x > ν`; the forward
//! recurrence is used for `l + 1 ≤ x/2` up to `l = 40`.
//!
//! Measured worst relative errors against the committed mpmath references (points away from
//! zeros, relative condition number `|z j_l'/j_l| ≤ 2e3`), asserted by the crate's tests
//! (`tests/it/bessel.rs`, bound 2e-14): series 2.7e-15, moderate orders 2.5e-15, `l ≥ 100`
//! 1.1e-14, `|Im z| > 100` 5.9e-16, real path 8.9e-15, `l = 2000..10⁴` 3.8e-15 (bound 1e-14). Near zeros the error is
//! relative to the local envelope (bounded by the condition number times those figures).
//!
//! Cost: `O(1)` (≲ 25 series terms plus a double-double exponent) wherever the Debye screen
//! holds, `O(l)` with `l ≤ 64` on the forward paths, `O(ν^{1/3})` recurrence steps near the
//! turning point, `O(l + |z|)` only for `|z| < 20`; no input makes it loop for long (the Miller
//! search is capped at `4000 + 50 ν^{1/3}` orders, beyond which the continued fraction runs).
//!
//! Large `|Im z|`: `|j_l(z)| ~ e^{|Im z|}/(2|z|)`, so `sin z`, `cos z` are evaluated scaled by
//! `e^{−|Im z|}`, the recurrences carry a separate power-of-two exponent, and the scale is
//! restored once at the end: the result is `inf` only if the true value exceeds `f64::MAX`
//! and underflows (gradually) to `0` only if the true value is below the smallest subnormal.
//!
//! NaN in any argument gives NaN out; nothing here panics.

use crate::debye;
use crate::scale::{exponent, ldexp, mul_exp2, mul_exp2_c};
use crate::series;
use num_complex::Complex64;

const EPS: f64 = f64::EPSILON;
/// Rescale the recurrences when a component exceeds 2^RESCALE_BITS.
const RESCALE_BITS: i64 = 500;
const TINY: f64 = 1e-300;
/// Forward recurrence is used while `(l+1)² ≤ FORWARD_GAIN·|z|`: its rounding errors grow like
/// `e^{l²/|z|}` (measured: 2e-16 at l²/|z| = 1, 1.5e-15 at 4, 2e-13 at 9 on z = 100i), so 2
/// keeps the gain below e² ≈ 7.
const FORWARD_GAIN: f64 = 2.0;
/// Forward recurrence is also used in the oscillatory region `l + 1 ≤ FORWARD_OSC·|z|` while
/// `l²|Im z|/|z|² ≤ FORWARD_GAIN`: there the two Hankel solutions grow at rates differing by
/// `e^{l²|Im z|/|z|²}`, the error gain of the recurrence.
const FORWARD_OSC: f64 = 0.5;
/// Beyond these orders the Debye expansion (one evaluation) is cheaper than the `l`-step
/// oscillatory-region forward recurrence (measured, complex and real arithmetic).
const FORWARD_MAX_L: u32 = 64;
/// Beyond this order the deep-oscillatory forward recurrence (`(l+1)² ≤ 2|z|`, `O(l)`) gives way
/// to the Debye expansion (`O(1)`), and is only the fallback if the expansion's screen fails.
const FORWARD_MAX_L_STABLE: u32 = 1000;
/// `|z| ≥ HANKEL_LEADING·(l+1)²`: the first omitted term of Hankel's expansion,
/// `l(l+1)/(2|z|)`, is below `5e-18`, so `j_l(z) = sin(z − lπ/2)/z` to rounding.
const HANKEL_LEADING: f64 = 1e17;
const FORWARD_MAX_L_REAL: u32 = 40;
/// Below this `|z|²` the continued fraction (`O(l + |z|)`) is cheaper than a Miller start from
/// the Debye expansion at a distant order.
const MILLER_MIN_ABS2: f64 = 400.0;

/// `2k + 1` in floating point (no u32 overflow for huge `l`).
#[inline]
fn odd(k: u32) -> f64 {
    2.0 * f64::from(k) + 1.0
}

fn big_c(z: Complex64) -> f64 {
    z.re.abs().max(z.im.abs())
}

/// `a / b` by Smith's algorithm: no overflow of `|b|²` for huge `|b|`, and rounding errors
/// that are independent from call to call (no systematically rounded `1/z` reused).
#[inline]
pub(crate) fn cdiv(a: Complex64, b: Complex64) -> Complex64 {
    if b.re.abs() >= b.im.abs() {
        let r = b.im / b.re;
        let d = b.re + b.im * r;
        Complex64::new((a.re + a.im * r) / d, (a.im - a.re * r) / d)
    } else {
        let r = b.re / b.im;
        let d = b.re * r + b.im;
        Complex64::new((a.re * r + a.im) / d, (a.im * r - a.re) / d)
    }
}

fn nan_c() -> Complex64 {
    Complex64::new(f64::NAN, f64::NAN)
}

/// Spherical Bessel function of the first kind `j_l(z)` for complex `z`.
///
/// `j_l(z) = √(π/(2z)) J_{l+1/2}(z) = z^l/(2l+1)!! · ₀F₁(; l+3/2; −z²/4)`, the radial
/// function of Eq. DispersionSphere of the paper (`j_l(ω̃_R)`, `j_{l+1}(ω̃_R)`).
///
/// Valid for every `l ≥ 0` and every complex `z`; relative error ≤ 2e-14 against 40-digit
/// references for `l ≤ 1000`, `1e-8 ≤ |z| ≤ 1e3`, `|Im z| ≤ 700` away from zeros, and for
/// `l = 2000..10⁴` near and away from the turning point (see the module docs for the regimes
/// and their bounds). Returns `inf` components only where the true value exceeds
/// `f64::MAX` and `0` where it underflows. NaN in gives NaN out.
///
/// ```
/// use elastocap_special::spherical_jn;
/// use num_complex::Complex64;
/// // mpmath: sqrt(pi/2/z)*besselj(2.5, z) at z = 1+2i
/// let v = spherical_jn(2, Complex64::new(1.0, 2.0));
/// let want = Complex64::new(-0.15013127056923784, 0.38603772637600963);
/// assert!((v - want).norm() < 1e-14 * want.norm());
/// ```
pub fn spherical_jn(l: u32, z: Complex64) -> Complex64 {
    if z.re.is_nan() || z.im.is_nan() {
        return nan_c();
    }
    if z.re.is_infinite() || z.im.is_infinite() {
        // Bounded only on the real axis, where it tends to 0.
        return if z.im == 0.0 {
            Complex64::new(0.0, 0.0)
        } else {
            nan_c()
        };
    }
    if z == Complex64::new(0.0, 0.0) {
        return if l == 0 {
            Complex64::new(1.0, 0.0)
        } else {
            Complex64::new(0.0, 0.0)
        };
    }
    let lf = f64::from(l);
    if let Some(v) = hankel_leading(l, z) {
        return v;
    }
    let r2 = z.norm_sqr();
    if r2 <= lf + 1.5 {
        return if l <= series::L_TAB {
            series::jn_c(l, z, false)
        } else {
            series_c(l, z, false)
        };
    }
    if l >= 2 && series::long_may_apply(l, r2) {
        if let Some(v) = series::jn_c_long(l, z) {
            return v;
        }
    }
    let ay = z.im.abs();
    let absz = r2.sqrt();
    let fwd_stable = (lf + 1.0) * (lf + 1.0) <= FORWARD_GAIN * absz;
    let forward = (fwd_stable && l <= FORWARD_MAX_L_STABLE)
        || (lf + 1.0 <= FORWARD_OSC * absz
            && lf * lf * ay <= FORWARD_GAIN * r2
            && l <= FORWARD_MAX_L);
    if l >= 2 && !forward {
        if let Some(v) = debye_any(l, z) {
            return v;
        }
    }
    let forward = forward || fwd_stable;
    let (j0s, j1s) = j01_scaled(z);
    match l {
        0 => return mul_exp2_c(j0s, ay, 0),
        1 => return mul_exp2_c(j1s, ay, 0),
        _ => {}
    }
    if forward {
        let (jl, _) = forward_c(l, z, j0s, j1s);
        return mul_exp2_c(jl, ay, 0);
    }
    let r = ratio_cf_c(l, z);
    let (f0, f1, e) = backward_c(l, z, r);
    let m = if big_c(j0s) >= big_c(j1s) {
        cdiv(j0s, f0)
    } else {
        cdiv(j1s, f1)
    };
    mul_exp2_c(m, ay, -e)
}

/// `sin(z − lπ/2)/z` where it is exact to rounding (`|z| ≥ HANKEL_LEADING·(l+1)²`, also
/// beyond `|z|² > f64::MAX`), with `e^{−|Im z|}` scaling and the phase `lπ/2` applied exactly.
fn hankel_leading(l: u32, z: Complex64) -> Option<Complex64> {
    // max(|x|, |y|) ≤ |z|: a sufficient test without a hypot (every |z| > 1e150 passes, as
    // HANKEL_LEADING·(l+1)² < 2e36 for every u32 order).
    let big = z.re.abs().max(z.im.abs());
    let lf = f64::from(l);
    if big.is_nan() || big < HANKEL_LEADING * (lf + 1.0) * (lf + 1.0) {
        return None;
    }
    let ay = z.im.abs();
    let em = (-2.0 * ay).exp_m1();
    let c = 1.0 + 0.5 * em;
    let sh = (-0.5 * em).copysign(z.im);
    let (sx, cx) = z.re.sin_cos();
    // sin(x − lπ/2) and cos(x − lπ/2) by l mod 4.
    let (s1, c1) = match l % 4 {
        0 => (sx, cx),
        1 => (-cx, sx),
        2 => (-sx, -cx),
        _ => (cx, -sx),
    };
    // e^{−|y|} sin(w) for w = x' + iy: sin x' cosh y + i cos x' sinh y.
    let sin_s = Complex64::new(s1 * c, c1 * sh);
    Some(mul_exp2_c(cdiv(sin_s, z), ay, 0))
}

/// Real [`hankel_leading`].
fn hankel_leading_r(l: u32, x: f64) -> Option<f64> {
    let lf = f64::from(l);
    if x.is_nan() || x.abs() < HANKEL_LEADING * (lf + 1.0) * (lf + 1.0) {
        return None;
    }
    let (sx, cx) = x.sin_cos();
    let s1 = match l % 4 {
        0 => sx,
        1 => -cx,
        2 => -sx,
        _ => cx,
    };
    Some(s1 / x)
}

/// The Debye expansion at any `z`, through `j_l(−z) = (−1)^l j_l(z)` and
/// `j_l(z̄) = conj j_l(z)` (exact in floating point).
fn debye_any(l: u32, z: Complex64) -> Option<Complex64> {
    let flip = z.re < 0.0;
    let zq0 = if flip { -z } else { z };
    let conj = zq0.im < 0.0;
    let zq = if conj { zq0.conj() } else { zq0 };
    let v = debye::jn_first_quadrant(l, zq).or_else(|| {
        if zq.norm_sqr() >= MILLER_MIN_ABS2 {
            debye::miller_first_quadrant(l, zq)
        } else {
            None
        }
    })?;
    // Exact symmetries on the axes: j_l is real on the real axis and i^l·real on the imaginary
    // axis (the expansion leaves a rounding-level residue in the other component).
    let v = if zq.im == 0.0 {
        Complex64::new(v.re, 0.0)
    } else if zq.re == 0.0 {
        if l % 2 == 0 {
            Complex64::new(v.re, 0.0)
        } else {
            Complex64::new(0.0, v.im)
        }
    } else {
        v
    };
    let v = if conj { v.conj() } else { v };
    Some(if flip && l % 2 == 1 { -v } else { v })
}

/// Ratio `j_{l+1}(z)/j_l(z)` of consecutive spherical Bessel functions.
///
/// Evaluated by the continued fraction
/// `j_{l+1}/j_l = z/((2l+3) − z²/((2l+5) − z²/((2l+7) − …)))` (modified Lentz), which never
/// overflows even when `j_l` itself does; it is the quantity entering Eq. DispersionSphere
/// after division by `j_l`. Finite wherever `j_l(z) ≠ 0`; at a zero of `j_l` a huge value
/// (~1e300) is returned. `0` at `z = 0`; NaN in gives NaN out.
///
/// ```
/// use elastocap_special::spherical_jn_ratio;
/// use num_complex::Complex64;
/// // j_1(2)/j_0(2) = (sin 2/4 − cos 2/2)/(sin 2/2)
/// let x = 2.0_f64;
/// let want = (x.sin() / (x * x) - x.cos() / x) / (x.sin() / x);
/// let v = spherical_jn_ratio(0, Complex64::new(x, 0.0));
/// assert!((v.re - want).abs() < 1e-15 && v.im == 0.0);
/// ```
pub fn spherical_jn_ratio(l: u32, z: Complex64) -> Complex64 {
    if z.re.is_nan() || z.im.is_nan() || z.re.is_infinite() || z.im.is_infinite() {
        return nan_c();
    }
    if z == Complex64::new(0.0, 0.0) {
        return Complex64::new(0.0, 0.0);
    }
    let lf = f64::from(l);
    let absz = z.norm();
    if (lf + 2.0) * (lf + 2.0) <= FORWARD_GAIN * absz {
        // Huge |z|: the fraction would need ~|z| terms; forward recurrence is stable here.
        let (j0s, j1s) = j01_scaled(z);
        if l == 0 {
            return cdiv(j1s, j0s);
        }
        let (jl, jl1) = forward_c(l, z, j0s, j1s);
        return cdiv(jl1, jl);
    }
    ratio_cf_c(l, z)
}

/// Real-argument fast path of [`spherical_jn`]: `j_l(x)` for real `x`.
///
/// Same definition and accuracy as [`spherical_jn`] restricted to the real axis (Eq.
/// (DispersionSphere) for real frequencies), in real arithmetic (several times faster; see
/// `docs/error-vs-runtime.md`).
/// `j_l(−x) = (−1)^l j_l(x)`. NaN in gives NaN out; `j_l(±∞) = 0`.
///
/// ```
/// use elastocap_special::spherical_jn_real;
/// // mpmath: sqrt(pi/10)*besselj(3.5, 5)
/// let v = spherical_jn_real(3, 5.0);
/// assert!((v - 0.22982061816429601).abs() < 1e-15);
/// ```
pub fn spherical_jn_real(l: u32, x: f64) -> f64 {
    if x.is_nan() {
        return f64::NAN;
    }
    if x.is_infinite() {
        return 0.0;
    }
    if x == 0.0 {
        return if l == 0 { 1.0 } else { 0.0 };
    }
    if x < 0.0 {
        let v = spherical_jn_real(l, -x);
        return if l % 2 == 0 { v } else { -v };
    }
    if let Some(v) = hankel_leading_r(l, x) {
        return v;
    }
    let lf = f64::from(l);
    if x * x <= lf + 1.5 {
        if l <= series::L_TAB {
            let (m, e) = series::parts_r(l, x, -1.0);
            return ldexp(m, e);
        }
        return series_r(l, x, -1.0);
    }
    let (s, c) = x.sin_cos();
    let j0 = s / x;
    let j1 = (j0 - c) / x;
    match l {
        0 => return j0,
        1 => return j1,
        _ => {}
    }
    // Forward recurrence only deep in the oscillatory region: its error is absolute relative
    // to the envelope, so near zeros of j_l the backward route (error in the overall scale
    // only) is more accurate; measured 2e-12 vs 2e-15 at l = 517, x = 569.6.
    let fwd_stable = (lf + 1.0) * (lf + 1.0) <= FORWARD_GAIN * x;
    if (fwd_stable && l <= FORWARD_MAX_L_STABLE)
        || (lf + 1.0 <= FORWARD_OSC * x && l <= FORWARD_MAX_L_REAL)
        || (fwd_stable && debye::jn_real(l, x).is_none())
    {
        let (mut a, mut b) = (j0, j1);
        if x <= 1e100 {
            let (wh, wl) = debye::recip_dd_r(x);
            for k in 1..l {
                let t = odd(k) * b;
                let nb = (t * wh + t * wl) - a;
                a = b;
                b = nb;
            }
        } else {
            for k in 1..l {
                let nb = odd(k) * b / x - a;
                a = b;
                b = nb;
            }
        }
        return b;
    }
    if let Some(v) = debye::jn_real(l, x) {
        return v;
    }
    if x * x >= MILLER_MIN_ABS2 {
        if let Some(v) = debye::miller_real(l, x) {
            return v;
        }
    }
    let r = ratio_cf_r(l, x, -1.0);
    let (f0, f1, e) = backward_r(l, x, r, -1.0);
    let m = if j0.abs() >= j1.abs() {
        j0 / f0
    } else {
        j1 / f1
    };
    ldexp(m, -e)
}

/// Modified spherical Bessel function of the first kind `i_l(x)` for real `x`.
///
/// `i_l(x) = √(π/(2x)) I_{l+1/2}(x) = (−i)^l j_l(i x) = x^l/(2l+1)!! · ₀F₁(; l+3/2; x²/4)`:
/// the radial function of Eq. DispersionSphere for unstable modes `ω̃_R = iσ`.
/// Grows like `e^{|x|}/(2|x|)`; overflows to `inf` only for `|x| ≳ 716`. See
/// [`spherical_in_scaled`] for the overflow-free form. `i_l(−x) = (−1)^l i_l(x)`; NaN in gives NaN out.
///
/// ```
/// use elastocap_special::spherical_in;
/// // i_0(x) = sinh x / x
/// let v = spherical_in(0, 3.0);
/// assert!((v - 3.0_f64.sinh() / 3.0).abs() < 1e-15 * v);
/// ```
pub fn spherical_in(l: u32, x: f64) -> f64 {
    if x.is_nan() {
        return f64::NAN;
    }
    let (m, e) = in_scaled_parts(l, x.abs());
    let v = mul_exp2(m, x.abs(), e);
    if x < 0.0 && l % 2 == 1 { -v } else { v }
}

/// Exponentially scaled modified spherical Bessel function `e^{−|x|} i_l(x)`.
///
/// Finite for all finite `x` (≤ 1/(2|x|) for large `|x|`); see [`spherical_in`].
///
/// ```
/// use elastocap_special::spherical_in_scaled;
/// // e^{-x} sinh(x)/x → 1/(2x) for large x
/// let v = spherical_in_scaled(0, 1000.0);
/// assert!((v - 1.0 / 2000.0).abs() < 1e-16);
/// ```
pub fn spherical_in_scaled(l: u32, x: f64) -> f64 {
    if x.is_nan() {
        return f64::NAN;
    }
    if x.is_infinite() {
        return 0.0;
    }
    let (m, e) = in_scaled_parts(l, x.abs());
    let v = ldexp(m, e);
    if x < 0.0 && l % 2 == 1 { -v } else { v }
}

/// `e^{-x} i_l(x) = m · 2^e` for `x ≥ 0`.
fn in_scaled_parts(l: u32, x: f64) -> (f64, i64) {
    if x == 0.0 {
        return (if l == 0 { 1.0 } else { 0.0 }, 0);
    }
    if x.is_infinite() {
        return (f64::INFINITY, 0);
    }
    let lf = f64::from(l);
    if x * x <= 4.0 * (lf + 1.5) {
        // No cancellation: all terms positive. Fold e^{-x} in at the end.
        let (m, e) = if l <= series::L_TAB && x * x <= lf + 1.5 {
            series::parts_r(l, x, 1.0)
        } else {
            series_parts_r(l, x, 1.0)
        };
        return (mul_exp2(m, -x, 0), e);
    }
    // e^{-x} sinh x / x
    let i0s = -(-2.0 * x).exp_m1() / (2.0 * x);
    if l == 0 {
        return (i0s, 0);
    }
    let ch = 0.5 * (1.0 + (-2.0 * x).exp());
    let i1s = (ch - i0s) / x;
    if l == 1 {
        return (i1s, 0);
    }
    if (lf + 1.0) * (lf + 1.0) <= FORWARD_GAIN * x {
        let (mut a, mut b) = (i0s, i1s);
        for k in 1..l {
            let nb = a - odd(k) * b / x;
            a = b;
            b = nb;
        }
        return (b, 0);
    }
    let r = ratio_cf_r(l, x, 1.0);
    let (f0, _, e) = backward_r(l, x, r, 1.0);
    (i0s / f0, -e)
}

/// `(e^{-|Im z|} j_0(z), e^{-|Im z|} j_1(z))`.
fn j01_scaled(z: Complex64) -> (Complex64, Complex64) {
    let ay = z.im.abs();
    // cosh/sinh scaled by e^{−|y|}: ½(1 ± e^{−2|y|}); beyond |y| = 20, e^{−2|y|} < 2^-57 and
    // both round to exactly ½, so the two exponentials are skipped (identical results).
    let (c, s) = if ay > 20.0 {
        (0.5, 0.5f64.copysign(z.im))
    } else {
        let em = (-2.0 * ay).exp();
        (
            0.5 * (1.0 + em),
            (-0.5 * (-2.0 * ay).exp_m1()).copysign(z.im),
        )
    };
    let (sx, cx) = z.re.sin_cos();
    let sin_s = Complex64::new(sx * c, cx * s);
    let cos_s = Complex64::new(cx * c, -sx * s);
    if !(1e-300..=1e300).contains(&big_c(z)) {
        // A reciprocal of the denominator could leave the normal range here.
        let j0 = cdiv(sin_s, z);
        return (j0, cdiv(j0 - cos_s, z));
    }
    // Both divisions by z share Smith's ratio and one reciprocal (one division, not six).
    let by_z = SmithDiv::new(z);
    let j0 = by_z.div(sin_s);
    let j1 = by_z.div(j0 - cos_s);
    (j0, j1)
}

/// Division by a fixed `b` in Smith's form ([`cdiv`]) with the common denominator inverted
/// once: each quotient costs four multiplications and two additions.
struct SmithDiv {
    re_major: bool,
    r: f64,
    inv_d: f64,
}

impl SmithDiv {
    #[inline]
    fn new(b: Complex64) -> Self {
        if b.re.abs() >= b.im.abs() {
            let r = b.im / b.re;
            SmithDiv {
                re_major: true,
                r,
                inv_d: 1.0 / (b.re + b.im * r),
            }
        } else {
            let r = b.re / b.im;
            SmithDiv {
                re_major: false,
                r,
                inv_d: 1.0 / (b.re * r + b.im),
            }
        }
    }
    #[inline]
    fn div(&self, a: Complex64) -> Complex64 {
        let r = self.r;
        if self.re_major {
            Complex64::new(
                (a.re + a.im * r) * self.inv_d,
                (a.im - a.re * r) * self.inv_d,
            )
        } else {
            Complex64::new(
                (a.re * r + a.im) * self.inv_d,
                (a.im * r - a.re) * self.inv_d,
            )
        }
    }
}

/// Forward recurrence `j_{k+1} = (2k+1)/z j_k − j_{k−1}`; returns `(j_l, j_{l+1})` (scaled).
fn forward_c(l: u32, z: Complex64, j0: Complex64, j1: Complex64) -> (Complex64, Complex64) {
    // Dividing by z at every step (rather than multiplying by a once-rounded 1/z) keeps the
    // rounding errors independent; a shared 1/z acts like a perturbed z, amplified ~l times.
    // Here 1/z = z̄·(sh + sl) with 1/|z|² = sh + sl in double-double: each step rounds only
    // its own product c·b·z̄ (errors independent from step to step, as with a division),
    // and the shared factor is exact to ~ε².
    let (mut a, mut b) = (j0, j1);
    if (1e-100..=1e100).contains(&big_c(z)) {
        let (sh, sl) = debye::recip_abs2_dd(z);
        let zc = z.conj();
        // c = 2k + 1 as a float counter (exact below 2^53).
        let mut c = 3.0;
        for _ in 0..l {
            let u = (b * c) * zc;
            let nb = (u * sh + u * sl) - a;
            a = b;
            b = nb;
            c += 2.0;
        }
        return (a, b);
    }
    let mut c = 3.0;
    for _ in 0..l {
        let nb = cdiv(b * c, z) - a;
        a = b;
        b = nb;
        c += 2.0;
    }
    (a, b)
}

/// Power series `z^l/(2l+1)!! Σ_k (w)^k / (k! (l+3/2)_k)` with `w = −z²/4` (or `+z²/4` for
/// `i_l`), assembled with a separate binary exponent.
fn series_c(l: u32, z: Complex64, modified: bool) -> Complex64 {
    let mut p = Complex64::new(1.0, 0.0);
    let mut e: i64 = 0;
    let absz = z.norm();
    for k in 1..=l {
        p = p * z / odd(k);
        let b = big_c(p);
        if !(1e-150..=1e150).contains(&b) {
            let ee = exponent(b);
            p = Complex64::new(ldexp(p.re, -ee), ldexp(p.im, -ee));
            e += ee;
            // Every remaining factor |z|/(2k+1) is < 1 and the series sum is ≤ e^{1/2}:
            // the result is below the smallest subnormal, so stop (huge l costs O(1) more).
            if e < -1200 && absz < odd(k + 1) {
                return Complex64::new(0.0, 0.0);
            }
        }
    }
    let sign = if modified { 1.0 } else { -1.0 };
    let w = z * z * (0.25 * sign);
    let bb = f64::from(l) + 0.5;
    let mut t = Complex64::new(1.0, 0.0);
    let mut s = t;
    for k in 1..200u32 {
        let kf = f64::from(k);
        t = t * w / (kf * (bb + kf));
        s += t;
        if big_c(t) <= 0.25 * EPS * big_c(s) {
            break;
        }
    }
    mul_exp2_c(p * s, 0.0, e)
}

/// Real series; `sign = −1` for `j_l`, `+1` for `i_l`.
fn series_r(l: u32, x: f64, sign: f64) -> f64 {
    let (m, e) = series_parts_r(l, x, sign);
    ldexp(m, e)
}

fn series_parts_r(l: u32, x: f64, sign: f64) -> (f64, i64) {
    let mut p = 1.0_f64;
    let mut e: i64 = 0;
    for k in 1..=l {
        p = p * x / odd(k);
        let b = p.abs();
        if !(1e-150..=1e150).contains(&b) {
            let ee = exponent(b);
            p = ldexp(p, -ee);
            e += ee;
            // Remaining factors are < 1 and the sum is ≤ e^{x²/(4l)} ≤ e: certain underflow.
            if e < -1200 && x.abs() < odd(k + 1) {
                return (0.0, e);
            }
        }
    }
    let w = sign * 0.25 * x * x;
    let bb = f64::from(l) + 0.5;
    let mut t = 1.0_f64;
    let mut s = 1.0_f64;
    for k in 1..400u32 {
        let kf = f64::from(k);
        t *= w / (kf * (bb + kf));
        s += t;
        if t.abs() <= 0.25 * EPS * s.abs() {
            break;
        }
    }
    (p * s, e)
}

/// Continued fraction for `j_{l+1}(z)/j_l(z)` (modified Lentz).
///
/// `r = 1/h`, `h = b_1 − 1/(b_2 − 1/(b_3 − …))`, `b_i = (2l + 2i + 1)/z`, each `b_i` from its
/// own division (independent roundings); `h` starts from `b_1 ≠ 0`.
fn ratio_cf_c(l: u32, z: Complex64) -> Complex64 {
    let one = Complex64::new(1.0, 0.0);
    // 1e-150: its square must not underflow inside a division.
    let tiny = Complex64::new(1e-150, 0.0);
    let max_iter = 100_000 + 4 * (z.norm() as usize).min(100_000_000);
    let b = |i: usize| {
        cdiv(
            Complex64::new(2.0 * f64::from(l) + 1.0 + 2.0 * i as f64, 0.0),
            z,
        )
    };
    let mut f = b(1);
    if big_c(f) < 1e-150 {
        f = tiny;
    }
    let mut c = f;
    let mut d = Complex64::new(0.0, 0.0);
    for i in 2..=max_iter {
        let bi = b(i);
        d = bi - d;
        if big_c(d) < 1e-150 {
            d = tiny;
        }
        c = bi - cdiv(one, c);
        if big_c(c) < 1e-150 {
            c = tiny;
        }
        d = cdiv(one, d);
        let delta = c * d;
        f *= delta;
        if big_c(delta - 1.0) <= EPS {
            break;
        }
    }
    cdiv(one, f)
}

/// Continued fraction for `j_{l+1}/j_l` (`sign = −1`) or `i_{l+1}/i_l` (`sign = +1`), real:
/// `r = 1/h`, `h = b_1 + sign/(b_2 + sign/(b_3 + …))`, `b_i = (2l + 2i + 1)/x`.
fn ratio_cf_r(l: u32, x: f64, sign: f64) -> f64 {
    let max_iter = 100_000 + 4 * (x.abs() as usize).min(100_000_000);
    let b = |i: usize| (2.0 * f64::from(l) + 1.0 + 2.0 * i as f64) / x;
    let mut f = b(1);
    let mut c = f;
    let mut d = 0.0;
    for i in 2..=max_iter {
        let bi = b(i);
        d = bi + sign * d;
        if d.abs() < TINY {
            d = TINY;
        }
        c = bi + sign / c;
        if c.abs() < TINY {
            c = TINY;
        }
        d = 1.0 / d;
        let delta = c * d;
        f *= delta;
        if (delta - 1.0).abs() <= EPS {
            break;
        }
    }
    1.0 / f
}

/// Backward recurrence from `(f_{l+1}, f_l) ∝ (r, 1)` down to `(f_0, f_1)`, with the
/// common power-of-two exponent `e` such that the true multiples are `f · 2^e`.
/// Normalised so that `f_l · 2^e = 1` overall.
fn backward_c(l: u32, z: Complex64, r: Complex64) -> (Complex64, Complex64, i64) {
    let (mut hi, mut cur) = if big_c(r) > 1.0 {
        (Complex64::new(1.0, 0.0), cdiv(Complex64::new(1.0, 0.0), r))
    } else {
        (r, Complex64::new(1.0, 0.0))
    };
    let mut e: i64 = 0;
    let scale_l = cur;
    for k in (1..=l).rev() {
        // f_{k−1} = (2k+1)/z f_k − f_{k+1}
        let lo = cdiv(cur * odd(k), z) - hi;
        hi = cur;
        cur = lo;
        let b = big_c(cur);
        if b > f64::from_bits(((1023 + RESCALE_BITS) as u64) << 52) {
            cur = Complex64::new(ldexp(cur.re, -RESCALE_BITS), ldexp(cur.im, -RESCALE_BITS));
            hi = Complex64::new(ldexp(hi.re, -RESCALE_BITS), ldexp(hi.im, -RESCALE_BITS));
            e += RESCALE_BITS;
        }
    }
    // cur = f_0 · 2^{-e}, hi = f_1 · 2^{-e} relative to f_l = scale_l.
    (cdiv(cur, scale_l), cdiv(hi, scale_l), e)
}

/// Real backward recurrence; `sign = −1` for `j`, `+1` for `i`
/// (`i_{k−1} = i_{k+1} + (2k+1)/x i_k`).
fn backward_r(l: u32, x: f64, r: f64, sign: f64) -> (f64, f64, i64) {
    let (mut hi, mut cur) = if r.abs() > 1.0 {
        (1.0, 1.0 / r)
    } else {
        (r, 1.0)
    };
    let scale_l = cur;
    let mut e: i64 = 0;
    let thresh = f64::from_bits(((1023 + RESCALE_BITS) as u64) << 52);
    for k in (1..=l).rev() {
        let lo = odd(k) * cur / x + sign * hi;
        hi = cur;
        cur = lo;
        if cur.abs() > thresh {
            cur = ldexp(cur, -RESCALE_BITS);
            hi = ldexp(hi, -RESCALE_BITS);
            e += RESCALE_BITS;
        }
    }
    (cur / scale_l, hi / scale_l, e)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_closed_forms() {
        for &x in &[0.3, 1.0, 2.0, 5.0, 17.0, 120.0] {
            let (s, c) = f64::sin_cos(x);
            let j0 = s / x;
            let j1 = s / (x * x) - c / x;
            let j2 = (3.0 / (x * x) - 1.0) * s / x - 3.0 * c / (x * x);
            let tol = 1e-13;
            assert!((spherical_jn_real(0, x) - j0).abs() < tol * j0.abs().max(1e-3));
            assert!((spherical_jn_real(1, x) - j1).abs() < tol * j1.abs().max(1e-2));
            assert!((spherical_jn_real(2, x) - j2).abs() < 1e-12 * j2.abs().max(1e-2));
            let zc = spherical_jn(2, Complex64::new(x, 0.0));
            assert!((zc.re - j2).abs() < 1e-12 * j2.abs().max(1e-2));
        }
    }
}
