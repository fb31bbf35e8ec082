//! The confluent hypergeometric limit function `₀F₁(; b; x)` for real `b > 0` and real `x`.
//!
//! # Relation to the spherical Bessel functions (Eq. DispersionSphere)
//!
//! `j_l(ω) = ω^l/(2l+1)!! · ₀F₁(; l+3/2; −ω²/4)` and
//! `i_l(σ) = σ^l/(2l+1)!! · ₀F₁(; l+3/2; σ²/4)`.
//! Dividing Eq. DispersionSphere by the trivial factor `ω^l/(2l+1)!!` leaves an entire
//! function of `ω²` that is real for real `ω²`: for stable modes `x = −ω²/4 < 0`, for unstable
//! modes `ω = iσ`, `x = σ²/4 > 0`, so both cases stay in real arithmetic. Also
//! `j_{l+1}(ω)/j_l(ω) = ω/(2l+3) · ₀F₁(; l+5/2; x)/₀F₁(; l+3/2; x)`.
//!
//! # Regimes
//!
//! * `x ≥ 0`, or `x < 0` with `|x| ≤ b`: the defining series (positive terms, or cancellation
//!   costing at most a factor `e²`).
//! * `x < 0`, `t = 2√|x| ≥ 40 + ν²` with `ν = b − 1 ≤ 30`: Hankel's asymptotic expansion of
//!   `J_ν(t)` in `₀F₁(; b; −t²/4) = Γ(b) (t/2)^{−ν} J_ν(t)`.
//! * otherwise (`x < 0`): exact series values at `b + N`, `b + N + 1` with `b + N ≥ |x|`, then
//!   the backward contiguous recurrence `F(b−1) = F(b) + x/(b(b−1)) F(b+1)`, stable because
//!   `₀F₁(; b; x<0)` is the minimal solution (Bessel `J`) as `b` grows. Cost ∝ `|x| − b`.

use crate::Error;
use crate::scale::{exponent, ldexp};

const EPS: f64 = f64::EPSILON;

/// `₀F₁(; b; x) = Σ_k x^k / ((b)_k k!)` for real `b > 0` and real `x` of either sign.
///
/// Used for Eq. DispersionSphere of the paper with the trivial factor removed:
/// `j_l(ω) = ω^l/(2l+1)!! · ₀F₁(; l+3/2; −ω²/4)` (see the module docs). Relative error of
/// order 1e-15 for `x > 0` and for `x < 0` away from the zeros of `J_{b−1}(2√−x)`;
/// overflows to `inf` only where the true value does (`x ≳ 1.2e5` for `b ~ 1`).
///
/// Returns NaN if `b ≤ 0`, `b` or `x` is NaN, or `x = ±∞` (use [`try_hyp0f1`] for a typed error).
///
/// ```
/// use elastocap_special::hyp0f1;
/// // ₀F₁(; 3/2; −x²/4) = sin x / x
/// let x = 3.0_f64;
/// assert!((hyp0f1(1.5, -x * x / 4.0) - x.sin() / x).abs() < 1e-15);
/// // ₀F₁(; 1/2; x²/4) = cosh x
/// assert!((hyp0f1(0.5, 4.0) - 4.0_f64.cosh()).abs() < 1e-14 * 4.0_f64.cosh());
/// ```
pub fn hyp0f1(b: f64, x: f64) -> f64 {
    try_hyp0f1(b, x).unwrap_or(f64::NAN)
}

/// [`hyp0f1`] with a typed error for `b ≤ 0` or non-finite arguments.
///
/// ```
/// use elastocap_special::{try_hyp0f1, Error};
/// assert!(matches!(try_hyp0f1(-1.0, 1.0), Err(Error::InvalidParameter { name: "b", .. })));
/// assert_eq!(try_hyp0f1(2.0, 0.0), Ok(1.0));
/// ```
pub fn try_hyp0f1(b: f64, x: f64) -> Result<f64, Error> {
    if b.is_nan() || b <= 0.0 || !b.is_finite() {
        return Err(Error::InvalidParameter {
            name: "b",
            value: b,
            allowed: "finite b > 0",
        });
    }
    if !x.is_finite() {
        return Err(Error::InvalidParameter {
            name: "x",
            value: x,
            allowed: "finite x",
        });
    }
    if x >= 0.0 || -x <= b {
        return Ok(series(b, x));
    }
    let y = -x;
    let nu = b - 1.0;
    let sq = y.sqrt();
    let t = 2.0 * sq;
    if nu.abs() <= 30.0 && t >= 40.0 + nu * nu {
        // t = 2√y carried as t + t_lo: the phase of J_ν(t) needs t to better than ulp(t),
        // else the rounding of √y costs t·ε/2 relative (measured 1e-12 at y = 1e5).
        let t_lo = 2.0 * (-sq).mul_add(sq, y) / (2.0 * sq);
        return Ok(hankel(b, t, t_lo));
    }
    // Backward contiguous recurrence from the series region.
    let n = (y - b).ceil().max(0.0) + 1.0;
    if n > 1e9 {
        return Err(Error::NotConverged {
            iterations: 0,
            residual: n,
        });
    }
    let n = n as u64;
    let btop = b + n as f64;
    let mut hi = series(btop + 1.0, x);
    let mut cur = series(btop, x);
    // Between c ≈ |x| and c ≈ 2√|x| both solutions shrink by up to e^{−|x|/…}: keep a
    // separate binary exponent so that nothing underflows on the way down.
    let mut e: i64 = 0;
    for k in (0..n).rev() {
        // F(c) with c = b + k from F(c+1), F(c+2): F(c) = F(c+1) + x/((c+1)c) F(c+2).
        let c = b + k as f64;
        let lo = cur + x / ((c + 1.0) * c) * hi;
        hi = cur;
        cur = lo;
        let m = cur.abs().max(hi.abs());
        if m != 0.0 && !(1e-150..=1e150).contains(&m) {
            let ee = exponent(m);
            cur = ldexp(cur, -ee);
            hi = ldexp(hi, -ee);
            e += ee;
        }
    }
    Ok(ldexp(cur, e))
}

fn series(b: f64, x: f64) -> f64 {
    let mut t = 1.0_f64;
    let mut s = 1.0_f64;
    // Terms peak near k ≈ √x for large x > 0; 4√|x| + 100 terms always suffice.
    let kmax = (4.0 * x.abs().sqrt()) as u64 + 200;
    for k in 1..=kmax {
        let kf = k as f64;
        t *= x / (kf * (b + kf - 1.0));
        s += t;
        if t.abs() <= 0.25 * EPS * s.abs() {
            break;
        }
        if s.is_infinite() {
            return s;
        }
    }
    s
}

/// `Γ(b) (t/2)^{−ν} J_ν(t)`, `ν = b − 1`, by Hankel's expansion for large `t`.
fn hankel(b: f64, t: f64, t_lo: f64) -> f64 {
    let nu = b - 1.0;
    let mu = 4.0 * nu * nu;
    // P ~ Σ (−1)^k a_{2k}/t^{2k}, Q ~ Σ (−1)^k a_{2k+1}/t^{2k+1}, a_k = Π(μ − (2j−1)²)/(k! 8^k)
    let mut p = 1.0;
    let mut q = 0.0;
    let mut term = 1.0_f64;
    let mut last = f64::INFINITY;
    for k in 1..60 {
        let kf = k as f64;
        let odd = 2.0 * kf - 1.0;
        term *= (mu - odd * odd) / (kf * 8.0 * t);
        if term.abs() > last {
            break; // asymptotic series began to diverge
        }
        last = term.abs();
        match k % 4 {
            1 => q += term,
            2 => p -= term,
            3 => q -= term,
            _ => p += term,
        }
        if term.abs() < 0.25 * EPS {
            break;
        }
    }
    let phi = (0.5 * nu + 0.25) * std::f64::consts::PI;
    let (st0, ct0) = t.sin_cos();
    // sin/cos(t + t_lo) to first order in t_lo (|t_lo| ≤ ulp(t)).
    let st = st0 + ct0 * t_lo;
    let ct = ct0 - st0 * t_lo;
    let (sp, cp) = phi.sin_cos();
    let cos_chi = ct * cp + st * sp;
    let sin_chi = st * cp - ct * sp;
    let j = (2.0 / (std::f64::consts::PI * t)).sqrt() * (p * cos_chi - q * sin_chi);
    // Γ(b) (t/2)^{−ν}: in logs only when needed.
    let g = gamma(b);
    let pw = (0.5 * t).powf(-nu);
    g * pw * j
}

/// Γ(x) for `0 < x < 171` by the Lanczos approximation (g = 607/128, 15 terms; relative
/// error ~1e-15).
pub(crate) fn gamma(x: f64) -> f64 {
    if x < 0.5 {
        return std::f64::consts::PI / ((std::f64::consts::PI * x).sin() * gamma(1.0 - x));
    }
    const G: f64 = 607.0 / 128.0;
    const C: [f64; 15] = [
        0.999_999_999_999_997_1,
        57.156_235_665_862_92,
        -59.597_960_355_475_49,
        14.136_097_974_741_746,
        -0.491_913_816_097_620_2,
        3.399_464_998_481_189e-5,
        4.652_362_892_704_858e-5,
        -9.837_447_530_487_956e-5,
        1.580_887_032_249_125e-4,
        -2.102_644_417_241_049e-4,
        2.174_396_181_152_126_5e-4,
        -1.643_181_065_367_639e-4,
        8.441_822_398_385_275e-5,
        -2.619_083_840_158_141e-5,
        3.689_918_265_953_162_5e-6,
    ];
    let x = x - 1.0;
    let mut a = C[0];
    let t = x + G + 0.5;
    for (i, c) in C.iter().enumerate().skip(1) {
        a += c / (x + i as f64);
    }
    // Split the power to avoid overflow of t^{x+0.5} before multiplying by e^{−t}.
    let h = t.powf(0.5 * (x + 0.5));
    (2.0 * std::f64::consts::PI).sqrt() * h * (h * (-t).exp()) * a
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gamma_values() {
        assert!((gamma(5.0) - 24.0).abs() < 1e-13 * 24.0);
        assert!((gamma(0.5) - std::f64::consts::PI.sqrt()).abs() < 1e-14);
        assert!((gamma(1.5) - 0.5 * std::f64::consts::PI.sqrt()).abs() < 1e-14);
    }

    #[test]
    fn half_integer_b_is_sinc() {
        for &x in &[1.0, 7.0, 30.0, 90.0, 300.0] {
            let v = hyp0f1(1.5, -x * x / 4.0);
            let want = f64::sin(x) / x;
            assert!(
                (v - want).abs() < 1e-12 * want.abs().max(1e-3 / x),
                "x={x} {v} {want}"
            );
        }
    }
}
