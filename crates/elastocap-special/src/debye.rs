//! Debye's uniform asymptotic expansion of `j_l(z)` for complex `z` in the closed first
//! quadrant, with the exponent carried in double-double arithmetic.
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
//! `ln|q|` by argument reduction to `[1/√2, √2]` and the `atanh` series, `arg q` by reduction to
//! `atan(j/8)` and the `atan` series; its absolute error is ~1e-19·|E|.

use crate::debye_coeffs::{ATAN_J8, HALF_PI, K_MAX, LN2, OFF, P};
use crate::scale::{exponent, ldexp, mul_exp2_c};
use num_complex::Complex64;

/// `x = hi + lo` with `|lo| ≤ ulp(hi)/2` (approximately).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Dd {
    pub hi: f64,
    pub lo: f64,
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

#[inline]
fn two_prod(a: f64, b: f64) -> Dd {
    let p = a * b;
    Dd {
        hi: p,
        lo: a.mul_add(b, -p),
    }
}

impl Dd {
    #[inline]
    fn new(hi: f64) -> Dd {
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
    fn mul_f(self, b: f64) -> Dd {
        let p = two_prod(self.hi, b);
        quick_two_sum(p.hi, p.lo + self.lo * b)
    }
    #[inline]
    fn div(self, o: Dd) -> Dd {
        let q1 = self.hi / o.hi;
        let r = self.sub(o.mul_f(q1));
        let q2 = r.hi / o.hi;
        quick_two_sum(q1, q2)
    }
}

/// `ln x` for a finite positive normal double, to ~1e-19 relative.
fn ln_dd(x: f64) -> Dd {
    let mut k = exponent(x);
    let mut f = ldexp(x, -k);
    if f > std::f64::consts::SQRT_2 {
        f *= 0.5;
        k += 1;
    }
    // u = (f − 1)/(f + 1), |u| ≤ 0.1716; ln f = 2 atanh u = 2u (1 + u²/3 + u⁴/5 + …).
    let u = Dd::new(f - 1.0).div(two_sum(f, 1.0));
    let u2 = u.hi * u.hi;
    // Σ_{n=1}^{12} u^{2n}/(2n+1): remainder < u^26/27 < 1e-21.
    let mut t: f64 = 1.0 / 25.0;
    for n in (1..12).rev() {
        t = t.mul_add(u2, 1.0 / f64::from(2 * n + 1));
    }
    let t = t * u2;
    let lnf = Dd {
        hi: 2.0 * u.hi,
        lo: 2.0 * u.lo,
    }
    .add(Dd::new(2.0 * u.hi * t));
    let kf = k as f64;
    let kl = two_prod(kf, LN2.0);
    Dd {
        hi: kl.hi,
        lo: kl.lo + kf * LN2.1,
    }
    .add(lnf)
}

/// `atan v` for `0 ≤ v ≤ 1` (double-double), to ~1e-19 relative.
fn atan_dd01(v: Dd) -> Dd {
    let j = (v.hi * 8.0).round().clamp(0.0, 8.0);
    let c = j / 8.0;
    // r = (v − c)/(1 + v c), |r| ≤ 1/16.
    let num = v.add(Dd::new(-c));
    let den = Dd::new(1.0).add(v.mul_f(c));
    let r = num.div(den);
    let r2 = r.hi * r.hi;
    // atan r = r (1 − r²/3 + r⁴/5 − …); 9 terms: remainder < r^20/21 < 1e-25.
    let mut t: f64 = -1.0 / 19.0;
    for n in (1..9).rev() {
        let s = if n % 2 == 1 { -1.0 } else { 1.0 };
        t = t.mul_add(r2, s / f64::from(2 * n + 1));
    }
    let t = t * r2;
    let (ah, al) = ATAN_J8[j as usize];
    Dd { hi: ah, lo: al }.add(r).add(Dd::new(r.hi * t))
}

/// `atan2(y, x)` for `x, y ≥ 0` not both 0 (double-double), in `[0, π/2]`.
fn atan2_dd_q1(y: Dd, x: Dd) -> Dd {
    if y.hi <= x.hi {
        atan_dd01(y.div(x))
    } else {
        let (h, l) = HALF_PI;
        Dd { hi: h, lo: l }.sub(atan_dd01(x.div(y)))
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

/// Screen limits: `|p|³/ν` and `|p|/ν` (see the module docs).
const X_MAX: f64 = 0.012;
const W_MAX: f64 = 0.02;
/// Stop when a term is below this fraction of the sum (2^-56).
const TERM_TOL: f64 = 1.3877787807814457e-17;

/// `j_l(z)` for `Re z ≥ 0`, `Im z ≥ 0` by the Debye expansion, or `None` where it is not
/// accurate to ~1e-16 (turning point `z ≈ ν`, small `ν` with small `|z|`).
pub(crate) fn jn_first_quadrant(l: u32, z: Complex64) -> Option<Complex64> {
    let nu = f64::from(l) + 0.5;
    let (x, y) = (z.re, z.im);
    // D = ν² − z² in double-double (ν² is exact for l < 2^26).
    let nu2 = two_prod(nu, nu);
    let x2 = two_prod(x, x);
    let y2 = two_prod(y, y);
    let dre = nu2.sub(x2).add(y2);
    let dim = two_prod(x, y).mul_f(-2.0);
    let r0 = sqrt_lower(dre.hi, dim.hi);
    if r0.re == 0.0 && r0.im == 0.0 {
        return None;
    }
    let p = Complex64::new(nu, 0.0) / r0;
    let ap = p.norm();
    let w = ap / nu;
    if ap * ap * w > X_MAX || w > W_MAX {
        return None;
    }
    // The series S± = Se ± So (even and odd k).
    let a = p / nu;
    let q = p * p;
    let mut se = Complex64::new(1.0, 0.0);
    let mut so = Complex64::new(0.0, 0.0);
    let mut pw = Complex64::new(1.0, 0.0);
    let mut prev = f64::INFINITY;
    let mut converged = false;
    for k in 1..=K_MAX {
        pw *= a;
        let c = &P[OFF[k]..OFF[k + 1]];
        let mut h = Complex64::new(c[c.len() - 1], 0.0);
        for &cj in c[..c.len() - 1].iter().rev() {
            h = h * q + cj;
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
    let ri = two_prod(r0.re, r0.im).mul_f(2.0);
    let res = Complex64::new(
        dre.sub(rr).hi,
        Dd::new(dim.hi).add(Dd::new(dim.lo)).sub(ri).hi,
    );
    let dl = res / (r0 * 2.0);
    let r_re = two_sum(r0.re, dl.re);
    let r_im = two_sum(r0.im, dl.im);
    // N = ν + R (Re N > 0, Im N ≤ 0), q = N/z; ln q = ln|N|/|z| + i(arg N − arg z).
    let n_re = Dd::new(nu).add(r_re);
    let n_im = r_im;
    let n2 = n_re.mul(n_re).add(n_im.mul(n_im));
    let z2 = x2.add(y2);
    let rho = n2.div(z2);
    let lnrho = ln_dd(rho.hi).add(Dd::new(rho.lo / rho.hi));
    let l_re = Dd {
        hi: 0.5 * lnrho.hi,
        lo: 0.5 * lnrho.lo,
    };
    let arg_n = atan2_dd_q1(n_im.neg(), n_re).neg();
    let arg_z = atan2_dd_q1(Dd::new(y), Dd::new(x));
    let l_im = arg_n.sub(arg_z);
    // E = ν ln q − R.
    let e_re = l_re.mul_f(nu).sub(r_re);
    let e_im = l_im.mul_f(nu).sub(r_im);
    let r = Complex64::new(r_re.hi + r_re.lo, r_im.hi + r_im.lo);
    let zr = z * r;
    let mut sum = (se + so) / csqrt(zr);
    if e_im.hi > 0.0 && e_re.hi < 1.0 {
        // e^{2E} S₋/√(−zR), |e^{2E}| < 1.
        let (s2, c2) = (2.0 * e_im.hi).sin_cos();
        let m2 = (2.0 * e_re.hi).exp() * (1.0 + 2.0 * e_re.lo);
        let ph2 = Complex64::new(c2, s2) * Complex64::new(1.0, 2.0 * e_im.lo);
        sum += ph2 * m2 * (se - so) / csqrt(-zr);
    }
    let (s1, c1) = (-e_im.hi).sin_cos();
    let ph = Complex64::new(c1, s1) * Complex64::new(1.0 - e_re.lo, -e_im.lo);
    Some(mul_exp2_c(sum * ph * 0.5, -e_re.hi, 0))
}
