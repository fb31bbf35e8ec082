//! Debye's uniform asymptotic expansion of `j_l(z)` for complex `z` in the closed first
//! quadrant, with the exponent carried in double-double arithmetic.
//!
//! Size: the expansion, its double-double exponent and the Miller start it seeds share one set
//! of small arithmetic kernels; split, each part would re-export them.
//!
//! With `ν = l + 1/2`, `R = √(ν² − z²)` (the branch with `Re R ≥ 0`, `Im R ≤ 0`),
//! `p = ν/R` and `E = ν ln((ν + R)/z) − R`,
//!
//! `j_l(z) = e^{−E} S₊/(2√(zR)) + [Im E > 0] e^{+E} S₋/(2√(−zR))`,
//! `S± = Σ_k (±1)^k U_k(p)/ν^k`
//!
//! (DLMF 10.41.3 with `J_ν(νt) = e^{iνπ/2} I_ν(−iνt)`, and `j_l = √(π/(2z)) J_ν`). The second
//! term is the Stokes-switched recessive exponential: its coefficient is 1 where `Im E > 0`
//! (the neighbourhood of the oscillatory ray `z > ν`) and 0 elsewhere; at the switching line
//! `Im E = 0`, `Re E < 0` its relative size is `e^{2 Re E} < 1e-17` wherever the expansion is
//! used (checked against mpmath at 40 digits over a grid of the first quadrant).
//!
//! Truncation: terms are summed until one is below `2^-56` of the sum (the error estimate is the
//! first neglected term) and at most [`K_MAX`] terms; the expansion is only tried where the
//! cheap screen `|p|³/ν ≤ 0.012` and `|p|/ν ≤ 0.02` holds, and is abandoned (the caller falls
//! back to recurrences) if the terms stop decreasing before that tolerance.
//!
//! Rounding: `|E|` reaches ~10³ (`j_l` spans 10^±300), so an ordinary double `E` would carry an
//! absolute error ~1e-13, i.e. a relative error 1e-13 in `j_l`. `E` is therefore formed from the
//! exact input in double-double: `ν² − z²` with error-free products, one Newton step for `R`,
//! `ln|q| = ½ ln(|ν+R|²/|z|²)` by argument reduction of that quotient to `[1/√2, √2]` (the
//! quotient itself is never formed) and the `atanh` series, `arg q` by reduction to
//! `atan(j/8)` and the `atan` series; its absolute error is ≲ 1e-19·|E| + 4e-19·ν (the second
//! term: the double-rounded series part of the logarithm, up to ε·0.0034, near the edges of the
//! argument reduction), below 5e-16 for ν ≤ 1000.

use crate::debye_coeffs::{ATAN_J8, HALF_PI, K_MAX, LN2, OFF, P};
use crate::scale::{exponent, ldexp, mul_exp2_c};
use num_complex::Complex64;

/// `x = hi + lo` with `|lo| ≤ ulp(hi)/2` (approximately).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Dd {
    pub(crate) hi: f64,
    pub(crate) lo: f64,
}

#[inline]
fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let bb = s - a;
    Dd {
        hi: s,
        lo: (a - (s - bb)) + (b - bb),
    }
}

#[inline]
fn quick_two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    Dd {
        hi: s,
        lo: b - (s - a),
    }
}

/// Veltkamp's split `a = hi + lo` with 26-bit halves (no FMA needed: without a `target-cpu`
/// flag `f64::mul_add` is a library call, far slower than these few operations).
#[inline]
fn split(a: f64) -> (f64, f64) {
    let t = 134217729.0 * a; // 2^27 + 1
    let hi = t - (t - a);
    (hi, a - hi)
}

/// `a·b = hi + lo` exactly (Dekker), for `|a|, |b| < 2^996`.
#[inline]
fn two_prod(a: f64, b: f64) -> Dd {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    Dd {
        hi: p,
        lo: ((ah * bh - p) + ah * bl + al * bh) + al * bl,
    }
}

/// `a·b = hi + lo` exactly when `b` has at most 26 significant bits (small integers,
/// half-integers, `j/8`, powers of two): only `a` needs splitting.
#[inline]
fn two_prod_short(a: f64, b: f64) -> Dd {
    let p = a * b;
    let (ah, al) = split(a);
    Dd {
        hi: p,
        lo: (ah * b - p) + al * b,
    }
}

/// `a · 2^k`-type exact scaling of both parts.
#[inline]
fn scale2(x: Dd, s: f64) -> Dd {
    Dd {
        hi: x.hi * s,
        lo: x.lo * s,
    }
}

impl Dd {
    /// Product with a `b` of at most 26 significant bits (see [`two_prod_short`]).
    #[inline]
    fn mul_short(self, b: f64) -> Dd {
        let p = two_prod_short(self.hi, b);
        quick_two_sum(p.hi, p.lo + self.lo * b)
    }

    #[inline]
    pub(crate) fn new(hi: f64) -> Dd {
        Dd { hi, lo: 0.0 }
    }
    #[inline]
    fn add(self, o: Dd) -> Dd {
        let s = two_sum(self.hi, o.hi);
        quick_two_sum(s.hi, s.lo + self.lo + o.lo)
    }
    #[inline]
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
    #[inline]
    fn sub(self, o: Dd) -> Dd {
        self.add(o.neg())
    }
    #[inline]
    fn mul(self, o: Dd) -> Dd {
        let p = two_prod(self.hi, o.hi);
        quick_two_sum(p.hi, p.lo + self.hi * o.lo + self.lo * o.hi)
    }
    #[inline]
    pub(crate) fn mul_f(self, b: f64) -> Dd {
        let p = two_prod(self.hi, b);
        quick_two_sum(p.hi, p.lo + self.lo * b)
    }
    #[inline]
    pub(crate) fn div(self, o: Dd) -> Dd {
        let q1 = self.hi / o.hi;
        let r = self.sub(o.mul_f(q1));
        let q2 = r.hi / o.hi;
        quick_two_sum(q1, q2)
    }
}

/// The coefficients of `P_k` as rows of a square table (`ROWS[k][j]`, `j ≤ k`, zero beyond):
/// the same values as `P[OFF[k]..OFF[k + 1]]`, indexed without per-row slice bounds.
const ROWS: [[f64; K_MAX + 1]; K_MAX + 1] = {
    let mut t = [[0.0; K_MAX + 1]; K_MAX + 1];
    let mut k = 0;
    while k <= K_MAX {
        assert!(OFF[k + 1] - OFF[k] == k + 1);
        let mut j = 0;
        while j <= k {
            t[k][j] = P[OFF[k] + j];
            j += 1;
        }
        k += 1;
    }
    t
};

/// `1/(2n+1)`, `n = 1..=12` (the `atanh` series).
const INV_ODD: [f64; 12] = [
    1.0 / 3.0,
    1.0 / 5.0,
    1.0 / 7.0,
    1.0 / 9.0,
    1.0 / 11.0,
    1.0 / 13.0,
    1.0 / 15.0,
    1.0 / 17.0,
    1.0 / 19.0,
    1.0 / 21.0,
    1.0 / 23.0,
    1.0 / 25.0,
];

/// `Σ_{n=1}^{N} c_n v^n` by Estrin's scheme (short dependency chains), `c = INV_ODD` with
/// alternating signs if `alt`.
#[inline]
fn odd_series(v: f64, n: usize, alt: bool) -> f64 {
    let c = |i: usize| {
        if alt && i % 2 == 0 {
            -INV_ODD[i]
        } else {
            INV_ODD[i]
        }
    };
    // pairs (c_i + c_{i+1} v), then combine with v², v⁴, v⁸.
    let v2 = v * v;
    let v4 = v2 * v2;
    let v8 = v4 * v4;
    let pair = |i: usize| {
        let a = if i < n { c(i) } else { 0.0 };
        let b = if i + 1 < n { c(i + 1) } else { 0.0 };
        a + b * v
    };
    let q0 = pair(0) + pair(2) * v2;
    let q1 = pair(4) + pair(6) * v2;
    let q2 = pair(8) + pair(10) * v2;
    v * ((q0 + q1 * v4) + q2 * v8)
}

/// `ln x` for a finite positive normal double, to ~1e-19 relative.
fn ln_dd(x: f64) -> Dd {
    let mut k = exponent(x);
    let mut f = ldexp(x, -k);
    if f > std::f64::consts::SQRT_2 {
        f *= 0.5;
        k += 1;
    }
    // u = (f − 1)/(f + 1), |u| ≤ 0.1716; ln f = 2 atanh u = 2u (1 + u²/3 + u⁴/5 + …);
    // Σ_{n=1}^{12} u^{2n}/(2n+1) leaves < u^26/27 < 1e-21.
    let num = f - 1.0;
    let den = two_sum(f, 1.0);
    let uh = num / den.hi;
    // u = uh + ul exactly to first order: ul = (num − uh·den)/den.
    let ul = Dd::new(num).sub(den.mul_f(uh)).hi / den.hi;
    ln_from_atanh(k, uh, ul)
}

/// `k ln 2 + 2 atanh(u)` for `u = uh + ul`, `|u| ≤ 0.1716` (the reduced form of [`ln_dd`]):
/// `2 atanh u = 2u (1 + u²/3 + u⁴/5 + …)`; `Σ_{n=1}^{12} u^{2n}/(2n+1)` leaves
/// `< u^26/27 < 1e-21`, and the series part (`≤ 0.0034`) is evaluated in double precision at
/// `uh`. Its change from `uh` to `u` is `ul·2u²/(1 − u²)` (`d(2 atanh u − 2u)/du`), up to
/// `0.06·|ul|` (`~1e-18` for `|ul| ~ 1.5ε|u|`), so it is added as `2 ul u²(1 + u²)`, leaving
/// `< 2|ul|u⁶/(1 − u²) < 2e-21`.
#[inline]
fn ln_from_atanh(k: i64, uh: f64, ul: f64) -> Dd {
    let u2 = uh * uh;
    let t = odd_series(u2, 12, false);
    let lnf = Dd {
        hi: 2.0 * uh,
        lo: 2.0 * ul + 2.0 * ul * u2 * (1.0 + u2),
    }
    .add(Dd::new(2.0 * uh * t));
    let kf = k as f64;
    let kl = two_prod_short(LN2.0, kf);
    Dd {
        hi: kl.hi,
        lo: kl.lo + kf * LN2.1,
    }
    .add(lnf)
}

/// `ln(a/b)` for positive double-doubles with `a.hi/b.hi` a normal number and `a.hi`,
/// `b.hi ≥ 1e-290` (so that `b·2^k` below stays normal), to ~1e-19 relative.
///
/// The quotient is never formed: with `2^k` the power of two that brings `f = a/(b 2^k)` into
/// `[1/√2, √2]` (found from the once-rounded `a.hi/b.hi`; being off by one rounding moves `f`
/// out of that range by `≤ 2ε`, which the series bound absorbs), `b 2^k` is exact and
/// `u = (f − 1)/(f + 1) = (a − b 2^k)/(a + b 2^k)` comes from two double-double sums and one
/// reciprocal. `uh = num·(1/den)` is within `1.5ε` of `u`, and `ul = (num − den·uh)/den` (the
/// residual formed in double-double, absolute error `~ε²|a|`) restores `u` to `~2ε²` absolute,
/// as in [`ln_dd`]; a dd quotient `a/b` followed by [`ln_dd`] costs three more divisions.
fn ln_ratio_dd(a: Dd, b: Dd) -> Dd {
    let t = a.hi / b.hi;
    // t = m·2^k, m ∈ [1, 2) (t normal and positive): read off the bits.
    let bits = t.to_bits();
    let mut k = ((bits >> 52) & 0x7ff) as i64 - 1023;
    if f64::from_bits((bits & ((1u64 << 52) - 1)) | (1023u64 << 52)) > std::f64::consts::SQRT_2 {
        k += 1;
    }
    // 2^k is normal: |k| ≤ 1023 for a normal t.
    let bs = scale2(b, f64::from_bits(((1023 + k) as u64) << 52));
    let num = a.sub(bs);
    let den = a.add(bs);
    let inv = 1.0 / den.hi;
    let uh = num.hi * inv;
    let ul = num.sub(den.mul_f(uh)).hi * inv;
    ln_from_atanh(k, uh, ul)
}

/// `atan(y/x)` for `0 ≤ y ≤ x`, `x > 0` (double-double), to ~1e-19 relative.
fn atan_dd01(y: Dd, x: Dd) -> Dd {
    let j = ((y.hi / x.hi) * 8.0 + 0.5) as usize;
    let j = j.min(8);
    let c = j as f64 / 8.0;
    // r = (y − c x)/(x + c y) = tan(θ − atan c), |r| ≤ 1/16.
    let num = y.sub(x.mul_short(c));
    let den = x.add(y.mul_short(c));
    // One reciprocal for both quotients: `rh` is within 1.5ε of r, and the residual
    // `num − den·rh` (double-double) restores it, `rl` to relative ε (`~2.5ε²|r|` overall).
    let inv = 1.0 / den.hi;
    let rh = num.hi * inv;
    // atan r = r (1 − r²/3 + r⁴/5 − …); 9 terms leave < r^20/21 < 1e-25.
    let t = odd_series(rh * rh, 9, true);
    let rl = num.sub(den.mul_f(rh)).hi * inv;
    let (ah, al) = ATAN_J8[j];
    Dd { hi: ah, lo: al }
        .add(Dd { hi: rh, lo: rl })
        .add(Dd::new(rh * t))
}

/// `atan2(y, x)` for `x, y ≥ 0` not both 0 (double-double), in `[0, π/2]`.
fn atan2_dd_q1(y: Dd, x: Dd) -> Dd {
    if y.hi <= x.hi {
        atan_dd01(y, x)
    } else {
        let (h, l) = HALF_PI;
        Dd { hi: h, lo: l }.sub(atan_dd01(x, y))
    }
}

/// `atan2(y, x)` for `y ≥ 0` (double-double), in `[0, π]`.
fn atan2_dd_upper(y: Dd, x: Dd) -> Dd {
    if x.hi >= 0.0 {
        atan2_dd_q1(y, x)
    } else {
        let (h, l) = HALF_PI;
        Dd {
            hi: 2.0 * h,
            lo: 2.0 * l,
        }
        .sub(atan2_dd_q1(y, x.neg()))
    }
}

/// Principal square root with a stable formula (no polar form).
#[inline]
pub(crate) fn csqrt(w: Complex64) -> Complex64 {
    let (a, b) = (w.re, w.im);
    let r = (a * a + b * b).sqrt();
    if a >= 0.0 {
        let t = (0.5 * (r + a)).sqrt();
        if t == 0.0 {
            return Complex64::new(0.0, b);
        }
        Complex64::new(t, b / (2.0 * t))
    } else {
        let t = (0.5 * (r - a)).sqrt();
        Complex64::new(b.abs() / (2.0 * t), t.copysign(b))
    }
}

/// `√D` with `Re ≥ 0`, `Im ≤ 0` for `Im D ≤ 0` (also on the cut `Im D = ±0`).
#[inline]
fn sqrt_lower(a: f64, b: f64) -> Complex64 {
    let r = (a * a + b * b).sqrt();
    if a >= 0.0 {
        let t = (0.5 * (r + a)).sqrt();
        Complex64::new(t, -b.abs() / (2.0 * t))
    } else {
        let t = (0.5 * (r - a)).sqrt();
        Complex64::new(b.abs() / (2.0 * t), -t)
    }
}

/// `1/z = wh + wl` to ~1e-32 relative, for `1e-100 ≤ |z| ≤ 1e100`: multiplying by both
/// parts acts like an exact division by `z` (a once-rounded `1/z` alone would perturb `z`).
///
/// `wh = z̄/|z|²` (relative error `δ ≤ 3ε`), and the residual `e = 1 − z·wh` (`|e| ≤ 3ε`) is
/// formed exactly from error-free products: `Re(z·wh) = s + (a_l − b_l)` with `s` the two-sum
/// of the high parts, where `1 − s` is exact (Sterbenz, `s ∈ [1/2, 2]`); the high parts of
/// `Im(z·wh)` are opposite to within `3ε`, so their sum is exact (Sterbenz). Then
/// `wl = e·wh` instead of `e/z`: that relative change in `wl` is `|e| ≤ 3ε`, i.e. `≤ 9ε²` of
/// `1/z` (plus the rounding of the small sums, `O(ε²)`).
#[inline]
pub(crate) fn recip_dd(z: Complex64) -> (Complex64, Complex64) {
    let inv_n = 1.0 / z.norm_sqr();
    let wh = Complex64::new(z.re * inv_n, -z.im * inv_n);
    let a = two_prod(z.re, wh.re);
    let b = two_prod(z.im, wh.im);
    let d = two_prod(z.re, wh.im);
    let g = two_prod(z.im, wh.re);
    let s = two_sum(a.hi, -b.hi);
    let e_re = ((1.0 - s.hi) - s.lo) - (a.lo - b.lo);
    let e_im = -(d.hi + g.hi) - (d.lo + g.lo);
    (wh, Complex64::new(e_re, e_im) * wh)
}

/// `1/|z|² = sh + sl` to ~1e-32 relative, for `1e-100 ≤ |z| ≤ 1e100`: `|z|²` from
/// error-free squares (double-double, relative error `~ε²`), `sh` its rounded reciprocal, and
/// `sl = (1 − |z|²·sh)·sh` with the residual from an error-free product (`1 − p_hi` is exact by
/// Sterbenz, `p_hi ∈ [1/2, 2]`; the residual is `≤ 2ε`, so using `·sh` instead of `/|z|²`
/// changes `sl` by `≤ 2ε` of itself, `~4ε²` of `1/|z|²`).
#[inline]
pub(crate) fn recip_abs2_dd(z: Complex64) -> (f64, f64) {
    let n = two_prod(z.re, z.re).add(two_prod(z.im, z.im));
    let sh = 1.0 / n.hi;
    let p = two_prod(n.hi, sh);
    let r = ((1.0 - p.hi) - p.lo) - n.lo * sh;
    (sh, r * sh)
}

/// `1/√(−w)` (principal branch, as [`csqrt`] gives it, signed zeros included) from
/// `1/√w`: `√(−w) = −i√w` where `Im w` has a positive sign (`+0` included: then `−w` has
/// `Im = −0`, below the cut) and `+i√w` where it has a negative sign.
#[inline]
fn inv_sqrt_neg(w: Complex64, inv_sqrt_w: Complex64) -> Complex64 {
    if w.im.is_sign_positive() {
        // 1/(−i√w) = i/√w
        Complex64::new(-inv_sqrt_w.im, inv_sqrt_w.re)
    } else {
        // 1/(i√w) = −i/√w
        Complex64::new(inv_sqrt_w.im, -inv_sqrt_w.re)
    }
}

/// Screen limits: `|p|³/ν` and `|p|/ν` (see the module docs).
const X_MAX: f64 = 0.012;
const W_MAX: f64 = 0.02;
/// Stop when a term is below this fraction of the sum (2^-56).
const TERM_TOL: f64 = 1.3877787807814457e-17;

/// `j_l(z)` for `Re z ≥ 0`, `Im z ≥ 0` by the Debye expansion, or `None` where it is not
/// accurate to ~1e-16 (turning point `z ≈ ν`, small `ν` with small `|z|`).
pub(crate) fn jn_first_quadrant(l: u32, z: Complex64) -> Option<Complex64> {
    let (m, y) = parts(l, z)?;
    Some(mul_exp2_c(m, y, 0))
}

/// The cheap screen at order `l`: `(|p|³/ν, |p|/ν)`; `None` at the turning point itself.
#[inline]
fn screen(l: u32, z: Complex64) -> Option<(f64, f64)> {
    let nu = f64::from(l) + 0.5;
    let d = Complex64::new((nu - z.re) * (nu + z.re) + z.im * z.im, -2.0 * z.re * z.im);
    let an = d.norm_sqr().sqrt().sqrt();
    if an == 0.0 {
        return None;
    }
    let ap = nu / an;
    let w = ap / nu;
    Some((ap * ap * w, w))
}

/// `d Re E/dν = ln|(ν + R)/z|` at order `l` (plain double): the rate at which the solution
/// that is recessive towards lower orders dies out, per order.
fn decay_rate(l: u32, z: Complex64) -> f64 {
    let nu = f64::from(l) + 0.5;
    let d = Complex64::new((nu - z.re) * (nu + z.re) + z.im * z.im, -2.0 * z.re * z.im);
    let r = sqrt_lower(d.re, d.im);
    ((r + nu) / z).norm().ln()
}

/// The least decay rate `d Re E/dν` accepted at the Miller start: the monotone side of the
/// turning point. Where the screen holds, `|1 − (z/ν)²|^{3/2} ≥ 1/(X_MAX ν)`, so the rate there is
/// at least `~(X_MAX ν)^{−1/3}`; half of that (or 0.02 for small `ν`) keeps the extra orders
/// `20/rate` below `~10 ν^{1/3}` (a fixed 0.02 would send `ν ~ 1e9` to the `O(l)` fallback).
fn min_rate(m: u32) -> f64 {
    (0.5 * (X_MAX * (f64::from(m) + 0.5)).cbrt().recip()).min(0.02)
}

/// Orders beyond `l` that the Miller start may use before giving up, plus
/// `MILLER_STEPS_PER_CBRT · ν^{1/3}` (the width of the turning-point zone grows like `ν^{1/3}`).
const MILLER_MAX_STEPS: u32 = 4000;
const MILLER_STEPS_PER_CBRT: f64 = 50.0;
/// From this order on, the Miller recurrence is compensated (error-free steps, ~8× the cost):
/// across the turning point its rounding is amplified ~5×, and over the ~`50 ν^{1/3}` orders
/// it spans at `l ≳ 2000` plain steps reach 1e-13 (measured at `j_5000(5050.5)`); below, plain
/// steps stay under 1.2e-14 on the reference points.
const MILLER_COMPENSATED_L: u32 = 1500;

/// The Miller start order: the lowest order `m > l` (to within 1/8 of `m − l`) where `ok(m)`
/// holds, found by doubling `m − l` from 8 and then bisection; `None` beyond
/// `MILLER_MAX_STEPS + MILLER_STEPS_PER_CBRT·ν^{1/3}` orders or past `u32::MAX`. The search
/// assumes `ok` is monotone in `m` (true on the monotone side of the turning point).
fn miller_start_order(l: u32, ok: impl Fn(u32) -> bool) -> Option<u32> {
    let max_steps =
        f64::from(MILLER_MAX_STEPS) + MILLER_STEPS_PER_CBRT * (f64::from(l) + 0.5).cbrt();
    let mut lo = l;
    let mut d = 8u32;
    let mut hi = loop {
        let m = l.checked_add(d)?;
        if f64::from(d) > max_steps {
            return None;
        }
        if ok(m) {
            break m;
        }
        lo = m;
        d = d.checked_mul(2)?;
    };
    while hi - lo > 8 && (hi - lo) * 8 > hi - l {
        let mid = lo + (hi - lo) / 2;
        if ok(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some(hi)
}

/// `j_l(z)` (first quadrant) near the turning point: the Debye expansion at an order `m > l`
/// where it holds, and the backward recurrence `f_{k−1} = (2k+1)/z f_k − f_{k+1}` from an
/// order `M > m` down to `l`, normalised by `j_l = j_m f_l/f_m` (Miller's algorithm with an exact
/// normalisation at `m`). The start ratio `f_{M+1}/f_M = z/(ν+R)` is only approximate; its
/// error excites the solution that dies out towards lower orders, by `e^{−2(Re E_M − Re E_m)}`
/// with `Re E_M − Re E_m ≥ 20` (so below 1e-17 at `m`), and the result carries only the
/// recurrence's own rounding (`√(M−l)·ε`). `1/z` is used as a double-double, so no rounded
/// `1/z` perturbs the argument.
pub(crate) fn miller_first_quadrant(l: u32, z: Complex64) -> Option<Complex64> {
    let ok = |m: u32| match screen(m, z) {
        Some((x, w)) => x <= X_MAX && w <= W_MAX && decay_rate(m, z) > min_rate(m),
        None => false,
    };
    let m = miller_start_order(l, ok)?;
    let rate = decay_rate(m, z);
    let top = m.checked_add((20.0 / rate).ceil() as u32 + 2)?;
    let (jm, y) = parts(m, z)?;
    // Start ratio j_{M+1}/j_M ≈ z/(ν + R) at ν = M + 1.
    let nu1 = f64::from(top) + 1.5;
    let d = Complex64::new(
        (nu1 - z.re) * (nu1 + z.re) + z.im * z.im,
        -2.0 * z.re * z.im,
    );
    let r = z / (sqrt_lower(d.re, d.im) + nu1);
    if l >= MILLER_COMPENSATED_L {
        // Long recurrences across the turning point: compensated (no rounding accumulation).
        let mut fm = (Complex64::new(1.0, 0.0), 0i64);
        let mut fl = fm;
        recur_comp_c(
            (l + 1..=top).rev(),
            true,
            Complex64::new(1.0, 0.0),
            r,
            z,
            |k, v, e| {
                if k == m as usize {
                    fm = (v, e);
                }
                if k == l as usize {
                    fl = (v, e);
                }
            },
        );
        return Some(mul_exp2_c(jm * fl.0 / fm.0, y, fl.1 - fm.1));
    }
    let (wh, wl) = recip_dd(z);
    let thresh = f64::from_bits(((1023 + 500) as u64) << 52);
    let (mut hi_f, mut cur) = (r, Complex64::new(1.0, 0.0));
    let mut e: i64 = 0;
    let mut fm = (cur, 0i64);
    for k in (l + 1..=top).rev() {
        if k == m {
            fm = (cur, e);
        }
        let c = 2.0 * f64::from(k) + 1.0;
        let lo_f = (cur * wh + cur * wl) * c - hi_f;
        hi_f = cur;
        cur = lo_f;
        if cur.re.abs().max(cur.im.abs()) > thresh {
            cur = Complex64::new(ldexp(cur.re, -500), ldexp(cur.im, -500));
            hi_f = Complex64::new(ldexp(hi_f.re, -500), ldexp(hi_f.im, -500));
            e += 500;
        }
    }
    Some(mul_exp2_c(jm * cur / fm.0, y, e - fm.1))
}

/// The Debye expansion as `(mantissa, y)` with `j_l(z) = mantissa · e^y` (no over/underflow).
fn parts(l: u32, z: Complex64) -> Option<(Complex64, f64)> {
    let nu = f64::from(l) + 0.5;
    let (x, y) = (z.re, z.im);
    // D = ν² − z² in double-double.
    // ν² is exact, and ν has at most 26 significant bits, for l < 2^25.
    let short = l < (1 << 25);
    let nu2 = if short {
        Dd::new(nu * nu)
    } else {
        two_prod(nu, nu)
    };
    let x2 = two_prod(x, x);
    let y2 = two_prod(y, y);
    let dre = nu2.sub(x2).add(y2);
    let dim = scale2(two_prod(x, y), -2.0);
    let r0 = sqrt_lower(dre.hi, dim.hi);
    if r0.re == 0.0 && r0.im == 0.0 {
        return None;
    }
    // One division for all the reciprocals below: 1/|R0|² and 1/ν.
    let inv = 1.0 / (r0.norm_sqr() * nu);
    let inv_r2 = inv * nu;
    let inv_nu = inv * r0.norm_sqr();
    let p = r0.conj() * (nu * inv_r2);
    let ap = p.norm_sqr().sqrt();
    let w = ap * inv_nu;
    if ap * ap * w > X_MAX || w > W_MAX {
        return None;
    }
    // The series S± = Se ± So (even and odd k).
    let a = p * inv_nu;
    let q = p * p;
    let mut se = Complex64::new(1.0, 0.0);
    let mut so = Complex64::new(0.0, 0.0);
    let mut pw = Complex64::new(1.0, 0.0);
    let mut prev = f64::INFINITY;
    let mut converged = false;
    // Powers q^j, so that each P_k(q) is a real dot product (no complex Horner chain).
    let mut qp = [Complex64::new(0.0, 0.0); K_MAX + 1];
    qp[0] = Complex64::new(1.0, 0.0);
    for k in 1..=K_MAX {
        pw *= a;
        qp[k] = qp[k - 1] * q;
        // Both components in one accumulator (the same operations as two real dot products,
        // in packed arithmetic).
        let mut h = Complex64::new(0.0, 0.0);
        for (cj, qj) in ROWS[k][..=k].iter().zip(&qp[..=k]) {
            h += qj * *cj;
        }
        let t = pw * h;
        if k % 2 == 0 {
            se += t;
        } else {
            so += t;
        }
        let mt = t.re.abs() + t.im.abs();
        if mt <= TERM_TOL {
            converged = true;
            break;
        }
        if k >= 3 && mt > prev {
            return None;
        }
        prev = mt;
    }
    if !converged {
        return None;
    }
    // Newton step for R in double-double: R = R0 + (D − R0²)/(2 R0).
    let rr = two_prod(r0.re, r0.re).sub(two_prod(r0.im, r0.im));
    let ri = scale2(two_prod(r0.re, r0.im), 2.0);
    // D − R0², componentwise: the high parts differ by at most |D − R0²| + ulps ≤ 4ε|D|, so
    // their difference rounds with error ≤ 4ε²|D| (no double-double subtraction needed), and
    // the low parts add ≤ ε²|D|: the corrected R is off by ≤ 3ε²|R|.
    let res = Complex64::new(
        (dre.hi - rr.hi) + (dre.lo - rr.lo),
        (dim.hi - ri.hi) + (dim.lo - ri.lo),
    );
    let dl = res * r0.conj() * (0.5 * inv_r2);
    let r_re = two_sum(r0.re, dl.re);
    let r_im = two_sum(r0.im, dl.im);
    // N = ν + R (Re N > 0, Im N ≤ 0), q = N/z; ln q = ln|N|/|z| + i(arg N − arg z).
    let n_re = Dd::new(nu).add(r_re);
    let n_im = r_im;
    let n2 = n_re.mul(n_re).add(n_im.mul(n_im));
    let z2 = x2.add(y2);
    let lnrho = ln_ratio_dd(n2, z2);
    let l_re = Dd {
        hi: 0.5 * lnrho.hi,
        lo: 0.5 * lnrho.lo,
    };
    // arg q = arg(N z̄) ∈ [−π, 0]: N z̄ = (n_re x + n_im y) + i(n_im x − n_re y).
    let m_re = n_re.mul_f(x).add(n_im.mul_f(y));
    let m_im = n_im.mul_f(x).sub(n_re.mul_f(y));
    let l_im = atan2_dd_upper(m_im.neg(), m_re).neg();
    // E = ν ln q − R.
    let (e_re, e_im) = if short {
        (l_re.mul_short(nu).sub(r_re), l_im.mul_short(nu).sub(r_im))
    } else {
        (l_re.mul_f(nu).sub(r_re), l_im.mul_f(nu).sub(r_im))
    };
    let r = Complex64::new(r_re.hi + r_re.lo, r_im.hi + r_im.lo);
    let zr = z * r;
    // 1/√(zR) once; √(−zR) = ±i√(zR) (the principal branch of each), so the second term
    // needs no second square root.
    let sq = csqrt(zr);
    let inv_sq = sq.conj() * (1.0 / sq.norm_sqr());
    let mut sum = (se + so) * inv_sq;
    let (s1, c1) = (-e_im.hi).sin_cos();
    // The Stokes-switched term e^{2E} S₋/√(−zR) is below 2^-56 of the first where
    // 2 Re E < −39, so it is skipped there (this also keeps exp away from underflow).
    if e_im.hi > 0.0 && e_re.hi < 1.0 && 2.0 * e_re.hi > -39.0 {
        // e^{2iIm E} = conj(e^{−iIm E})²: one sin_cos for both phases (rounding ~2ε).
        let u = Complex64::new(c1, -s1);
        let m2 = (2.0 * e_re.hi).exp() * (1.0 + 2.0 * e_re.lo);
        let ph2 = (u * u) * Complex64::new(1.0, 2.0 * e_im.lo);
        let inv_sq_neg = inv_sqrt_neg(zr, inv_sq);
        sum += ph2 * m2 * (se - so) * inv_sq_neg;
    }
    let ph = Complex64::new(c1, s1) * Complex64::new(1.0 - e_re.lo, -e_im.lo);
    Some((sum * ph * 0.5, -e_re.hi))
}

/// The Debye sum for real `q = p²` and real `a`: returns `(Σ_{k even} σ_k a^k P_k(q),
/// Σ_{k odd} σ_k a^k P_k(q))` with `σ_k = 1` (`rot = false`, `p = aν` real) or
/// `σ_k = i^k / i^{k mod 2}` (`rot = true`, `p = i aν`: then the sum is `S_e + i S_o`), or
/// `None` if it does not converge.
#[inline]
fn sum_real(a: f64, q: f64, rot: bool) -> Option<(f64, f64)> {
    let mut se = 1.0;
    let mut so = 0.0;
    let mut pw = 1.0;
    let mut prev = f64::INFINITY;
    let mut qp = [0.0; K_MAX + 1];
    qp[0] = 1.0;
    for k in 1..=K_MAX {
        pw *= a;
        qp[k] = qp[k - 1] * q;
        let h: f64 = ROWS[k][..=k]
            .iter()
            .zip(&qp[..=k])
            .map(|(c, q)| c * q)
            .sum();
        let t = if rot && k % 4 >= 2 { -pw * h } else { pw * h };
        if k % 2 == 0 {
            se += t;
        } else {
            so += t;
        }
        let mt = t.abs();
        if mt <= TERM_TOL {
            return Some((se, so));
        }
        if k >= 3 && mt > prev {
            return None;
        }
        prev = mt;
    }
    None
}

/// `√(±(ν² − x²))` as a double-double (`sign = +1` for `x < ν`, `−1` for `x > ν`).
#[inline]
fn sqrt_dd_diff(nu: f64, x: f64, sign: f64, short: bool) -> Dd {
    let nu2 = if short {
        Dd::new(nu * nu)
    } else {
        two_prod(nu, nu)
    };
    let d = scale2(nu2.sub(two_prod(x, x)), sign);
    let r0 = d.hi.sqrt();
    let res = d.sub(two_prod(r0, r0)).hi;
    quick_two_sum(r0, res / (2.0 * r0))
}

/// Real `j_l(x)`, `x > 0`, by the Debye expansion as `(m, y)` with `j_l = m e^y`, or `None`
/// (see [`parts`]; here every quantity is real: for `x < ν`, `j_l = e^{−E} S/(2√(xR))`,
/// `R = √(ν² − x²)`; for `x > ν`, `j_l = (S_e cos ψ + S_o sin ψ)/√(xρ)`, `ρ = √(x² − ν²)`,
/// `ψ = ρ − ν atan(ρ/ν) − π/4`, `S_e ± i S_o` the sum at `p = iν/ρ`).
fn parts_real(l: u32, x: f64) -> Option<(f64, f64)> {
    let nu = f64::from(l) + 0.5;
    let short = l < (1 << 25);
    let d = (nu - x) * (nu + x);
    if d == 0.0 {
        return None;
    }
    let ap = nu / d.abs().sqrt();
    let w = ap / nu;
    if ap * ap * w > X_MAX || w > W_MAX {
        return None;
    }
    if d > 0.0 {
        let r = sqrt_dd_diff(nu, x, 1.0, short);
        let p = nu / r.hi;
        let (se, so) = sum_real(p / nu, p * p, false)?;
        // E = ν ln((ν + R)/x) − R.
        let q = Dd::new(nu).add(r).div(Dd::new(x));
        let lq = ln_dd(q.hi).add(Dd::new(q.lo / q.hi));
        let e = if short {
            lq.mul_short(nu)
        } else {
            lq.mul_f(nu)
        }
        .sub(r);
        let m = (se + so) / (2.0 * (x * (r.hi + r.lo)).sqrt()) * (1.0 - e.lo);
        Some((m, -e.hi))
    } else {
        let rho = sqrt_dd_diff(nu, x, -1.0, short);
        let pi0 = nu / rho.hi;
        // p = iπ₀: U_k(p)/ν^k = i^k (π₀/ν)^k P_k(−π₀²).
        let (se, so) = sum_real(pi0 / nu, -pi0 * pi0, true)?;
        let at = atan2_dd_q1(rho, Dd::new(nu));
        let at_nu = if short {
            at.mul_short(nu)
        } else {
            at.mul_f(nu)
        };
        let (h, lo) = HALF_PI;
        let psi = rho.sub(at_nu).sub(Dd {
            hi: 0.5 * h,
            lo: 0.5 * lo,
        });
        let (s, c) = psi.hi.sin_cos();
        let (cs, sn) = (c - psi.lo * s, s + psi.lo * c);
        Some(((se * cs + so * sn) / (x * (rho.hi + rho.lo)).sqrt(), 0.0))
    }
}

/// Real `j_l(x)`, `x > 0`, by the Debye expansion, or `None` where it does not hold.
pub(crate) fn jn_real(l: u32, x: f64) -> Option<f64> {
    let (m, y) = parts_real(l, x)?;
    Some(crate::scale::mul_exp2(m, y, 0))
}

/// `1/x = wh + wl` to ~1e-32 relative (`1e-100 ≤ |x| ≤ 1e100`).
#[inline]
pub(crate) fn recip_dd_r(x: f64) -> (f64, f64) {
    let wh = 1.0 / x;
    let p = two_prod(x, wh);
    (wh, Dd::new(1.0).sub(p).hi / x)
}

/// Real version of [`miller_first_quadrant`] for `x > 0`.
pub(crate) fn miller_real(l: u32, x: f64) -> Option<f64> {
    let rate = |m: u32| {
        let nu = f64::from(m) + 0.5;
        let d = (nu - x) * (nu + x);
        if d <= 0.0 {
            0.0
        } else {
            ((nu + d.sqrt()) / x).ln()
        }
    };
    let ok = |m: u32| {
        let nu = f64::from(m) + 0.5;
        let d = (nu - x) * (nu + x);
        if d <= 0.0 {
            return false;
        }
        let ap = nu / d.sqrt();
        let w = ap / nu;
        ap * ap * w <= X_MAX && w <= W_MAX && rate(m) > min_rate(m)
    };
    let m = miller_start_order(l, ok)?;
    let top = m.checked_add((20.0 / rate(m)).ceil() as u32 + 2)?;
    let (jm, y) = parts_real(m, x)?;
    let nu1 = f64::from(top) + 1.5;
    let r = x / (((nu1 - x) * (nu1 + x)).sqrt() + nu1);
    if l >= MILLER_COMPENSATED_L {
        let mut fm = (1.0, 0i64);
        let mut fl = fm;
        recur_comp_r((l + 1..=top).rev(), true, 1.0, r, x, |k, v, e| {
            if k == m as usize {
                fm = (v, e);
            }
            if k == l as usize {
                fl = (v, e);
            }
        });
        return Some(crate::scale::mul_exp2(jm * fl.0 / fm.0, y, fl.1 - fm.1));
    }
    let (wh, wl) = recip_dd_r(x);
    let thresh = f64::from_bits(((1023 + 500) as u64) << 52);
    let (mut hi_f, mut cur) = (r, 1.0);
    let mut e: i64 = 0;
    let mut fm = (cur, 0i64);
    for k in (l + 1..=top).rev() {
        if k == m {
            fm = (cur, e);
        }
        let c = 2.0 * f64::from(k) + 1.0;
        let t = cur * c;
        let lo_f = (t * wh + t * wl) - hi_f;
        hi_f = cur;
        cur = lo_f;
        if cur.abs() > thresh {
            cur = ldexp(cur, -500);
            hi_f = ldexp(hi_f, -500);
            e += 500;
        }
    }
    Some(crate::scale::mul_exp2(jm * cur / fm.0, y, e - fm.1))
}

/// Compensated three-term recurrence `f_{k∓1} = (2k+1)/x f_k − f_{k±1}` (real): from
/// `(f_s, f_{s±1}) = (p0, p1)` over the orders `ks` (each `k` produces `f_{k∓1}`, written to
/// `out` as `ldexp(·, e)` with the tracked scale). Every step's rounding error is captured
/// exactly (error-free products and sums) and carried in a second component, so the values
/// carry the start pair's errors plus ~`n·ε²` instead of `√n·ε` (near zeros of `j_l` the latter
/// would be amplified by the envelope ratio). The pair is normalised to `~1` first and rescaled
/// by `2^-400` whenever it exceeds `2^400` (the error-free products need `|f| < 2^996`).
pub(crate) fn recur_comp_r(
    ks: impl Iterator<Item = u32>,
    down: bool,
    p0: f64,
    p1: f64,
    x: f64,
    mut sink: impl FnMut(usize, f64, i64),
) {
    let (wh, wl) = recip_dd_r(x);
    let mut e = exponent(p0.abs().max(p1.abs()));
    let (mut ch, mut cl) = (ldexp(p0, -e), 0.0);
    let (mut hh, mut hl) = (ldexp(p1, -e), 0.0);
    for k in ks {
        let c = 2.0 * f64::from(k) + 1.0;
        let t = two_prod_short(ch, c);
        let u = two_prod(t.hi, wh);
        let corr = u.lo + t.lo * wh + t.hi * wl + c * cl * wh;
        let s = two_sum(u.hi, -hh);
        let n = quick_two_sum(s.hi, s.lo + corr - hl);
        hh = ch;
        hl = cl;
        ch = n.hi;
        cl = n.lo;
        if ch.abs() > 2f64.powi(400) {
            let f = 2f64.powi(-400);
            ch *= f;
            cl *= f;
            hh *= f;
            hl *= f;
            e += 400;
        }
        let idx = if down { k - 1 } else { k + 1 } as usize;
        sink(idx, ch, e);
    }
}

/// Complex version of [`recur_comp_r`].
pub(crate) fn recur_comp_c(
    ks: impl Iterator<Item = u32>,
    down: bool,
    p0: Complex64,
    p1: Complex64,
    z: Complex64,
    mut sink: impl FnMut(usize, Complex64, i64),
) {
    let (wh, wl) = recip_dd(z);
    let big = |v: Complex64| v.re.abs().max(v.im.abs());
    let mut e = exponent(big(p0).max(big(p1)));
    let sc = |v: Complex64, e: i64| Complex64::new(ldexp(v.re, e), ldexp(v.im, e));
    let (mut ch, mut cl) = (sc(p0, -e), Complex64::new(0.0, 0.0));
    let (mut hh, mut hl) = (sc(p1, -e), Complex64::new(0.0, 0.0));
    for k in ks {
        let c = 2.0 * f64::from(k) + 1.0;
        let tr = two_prod_short(ch.re, c);
        let ti = two_prod_short(ch.im, c);
        // u = t_hi · wh exactly as sums of error-free products.
        let a = two_prod(tr.hi, wh.re);
        let b = two_prod(ti.hi, wh.im);
        let d = two_prod(tr.hi, wh.im);
        let g = two_prod(ti.hi, wh.re);
        let ur = two_sum(a.hi, -b.hi);
        let ui = two_sum(d.hi, g.hi);
        let tl = Complex64::new(tr.lo, ti.lo);
        let th = Complex64::new(tr.hi, ti.hi);
        let corr = Complex64::new(ur.lo + a.lo - b.lo, ui.lo + d.lo + g.lo)
            + tl * wh
            + th * wl
            + cl * (c * wh);
        let sr = two_sum(ur.hi, -hh.re);
        let si = two_sum(ui.hi, -hh.im);
        let nr = quick_two_sum(sr.hi, sr.lo + corr.re - hl.re);
        let ni = quick_two_sum(si.hi, si.lo + corr.im - hl.im);
        hh = ch;
        hl = cl;
        ch = Complex64::new(nr.hi, ni.hi);
        cl = Complex64::new(nr.lo, ni.lo);
        if big(ch) > 2f64.powi(400) {
            let f = 2f64.powi(-400);
            ch *= f;
            cl *= f;
            hh *= f;
            hl *= f;
            e += 400;
        }
        let idx = if down { k - 1 } else { k + 1 } as usize;
        sink(idx, ch, e);
    }
}

/// `Re E` at order `m` in plain double (`E = ν ln((ν+R)/z) − R`; `j_m ~ e^{−E}`), for choosing
/// where a backward recurrence may start.
pub(crate) fn re_e(m: u32, z: Complex64) -> f64 {
    let nu = f64::from(m) + 0.5;
    let d = Complex64::new((nu - z.re) * (nu + z.re) + z.im * z.im, -2.0 * z.re * z.im);
    let r = sqrt_lower(d.re, d.im);
    nu * ((r + nu) / z).norm().ln() - r.re
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `ln_ratio_dd(a, b)` agrees with `ln_dd` of the double-double quotient to the rounding of
    /// the series part (`2e-18` absolute), across the range-reduction boundaries (`a/b` at powers of two, at `√2·2^k`,
    /// equal to 1) and with non-zero low parts.
    #[test]
    fn ln_ratio_dd_matches_ln_of_the_quotient() {
        let sqrt2 = std::f64::consts::SQRT_2;
        let mut cases = vec![];
        for &b in &[1.0, 3.0, 0.37, 7.5e5, 1.0e-3, 1.0e40] {
            for &f in &[
                1.0,
                1.0 + 1e-15,
                1.0 - 1e-15,
                2.0,
                0.5,
                sqrt2,
                sqrt2 * (1.0 + 2e-16),
                sqrt2 * (1.0 - 2e-16),
                1.0 / sqrt2,
                3.7,
                1e-20,
                1e25,
                0.99,
            ] {
                cases.push((
                    Dd {
                        hi: b * f,
                        lo: b * f * 3e-17,
                    },
                    Dd {
                        hi: b,
                        lo: b * -4e-17,
                    },
                ));
                cases.push((Dd::new(b * f), Dd::new(b)));
            }
        }
        for (a, b) in cases {
            let got = ln_ratio_dd(a, b);
            let q = a.div(b);
            let want = ln_dd(q.hi).add(Dd::new(q.lo / q.hi));
            let diff = got.sub(want);
            // Both carry the double-precision rounding of the series part (`≤ 0.0034`).
            let tol = 2e-18;
            assert!(
                (diff.hi + diff.lo).abs() <= tol,
                "a = {a:?}, b = {b:?}: {got:?} vs {want:?}"
            );
        }
        let z = ln_ratio_dd(Dd::new(5.0), Dd::new(5.0));
        assert_eq!((z.hi, z.lo), (0.0, 0.0));
    }

    /// Arguments on and off the axes, signed zeros and extreme magnitudes (z = 0 left out).
    fn reciprocal_test_points() -> impl Iterator<Item = Complex64> {
        const VALS: [f64; 10] = [
            -3.5,
            -1.0,
            -0.0,
            0.0,
            1e-90,
            0.25,
            2.0,
            699.0,
            1e90,
            1.0 / 3.0,
        ];
        VALS.iter()
            .flat_map(|&a| VALS.iter().map(move |&b| Complex64::new(a, b)))
            .filter(|z| z.norm() >= 1e-100)
    }

    /// `recip_abs2_dd(z)` multiplied back: `|z|²·(sh + sl) = 1` to ~1e-30.
    #[test]
    fn recip_abs2_dd_is_a_double_double_reciprocal() {
        for z in reciprocal_test_points() {
            let (sh, sl) = recip_abs2_dd(z);
            let n = two_prod(z.re, z.re).add(two_prod(z.im, z.im));
            let prod = n.mul(Dd { hi: sh, lo: sl }).sub(Dd::new(1.0));
            assert!((prod.hi + prod.lo).abs() < 1e-30, "z = {z}: {prod:?}");
        }
    }

    /// `recip_dd(z)` multiplied back: `z·(wh + wl) = 1` to ~1e-31 (the residual of the
    /// double-double product), on and off the axes and at extreme magnitudes.
    #[test]
    fn recip_dd_is_a_double_double_reciprocal() {
        for z in reciprocal_test_points() {
            let (wh, wl) = recip_dd(z);
            // Re, Im of z·wh exactly (two-products), then + z·wl.
            let re = two_prod(z.re, wh.re)
                .sub(two_prod(z.im, wh.im))
                .add(Dd::new((z * wl).re));
            let im = two_prod(z.re, wh.im)
                .add(two_prod(z.im, wh.re))
                .add(Dd::new((z * wl).im));
            let er = re.sub(Dd::new(1.0));
            assert!(
                (er.hi + er.lo).abs() < 1e-30 && (im.hi + im.lo).abs() < 1e-30,
                "z = {z}: {re:?} {im:?}"
            );
        }
    }

    /// `inv_sqrt_neg` is `1/csqrt(−w)` to rounding, on every side of the cut and for signed
    /// zeros, so the shared square root changes no branch of the second Debye term.
    #[test]
    fn inv_sqrt_neg_matches_the_principal_branch() {
        let vals = [-3.5, -1.0, -0.0, 0.0, 1e-100, 0.25, 2.0, 1e10];
        for &a in &vals {
            for &b in &vals {
                let w = Complex64::new(a, b);
                if w.norm() == 0.0 {
                    continue;
                }
                let s = csqrt(w);
                let inv = s.conj() * (1.0 / s.norm_sqr());
                let want = Complex64::new(1.0, 0.0) / csqrt(-w);
                let got = inv_sqrt_neg(w, inv);
                assert!(
                    (got - want).norm() <= 4.0 * f64::EPSILON * want.norm(),
                    "w = {w}: {got} vs {want}"
                );
            }
        }
    }
}
