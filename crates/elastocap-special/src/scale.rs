//! Exact power-of-two scaling and `e^y` rescaling without intermediate overflow.
//!
//! The Bessel recurrences keep a mantissa in a safe range and count powers of two aside;
//! these helpers put the pieces back together so that the final result overflows to `inf`
//! or underflows (gradually) to `0` only when the true value does.

use num_complex::Complex64;

/// `x · 2^p` for any integer `p`, rounding once unless the result is subnormal.
pub(crate) fn ldexp(mut x: f64, mut p: i64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    while p > 1000 {
        x *= f64::from_bits(((1023 + 1000) as u64) << 52);
        p -= 1000;
        if x.is_infinite() {
            return x;
        }
    }
    while p < -1000 {
        x *= f64::from_bits(((1023 - 1000) as u64) << 52);
        p += 1000;
        if x == 0.0 {
            return x;
        }
    }
    // p in [-1000, 1000]: 2^p is a normal number.
    x * f64::from_bits(((1023 + p) as u64) << 52)
}

/// The binary exponent `e` with `|x| = m · 2^e`, `m ∈ [1, 2)`, for finite non-zero `x`.
pub(crate) fn exponent(x: f64) -> i64 {
    let bits = x.abs().to_bits();
    let e = ((bits >> 52) & 0x7ff) as i64;
    if e == 0 {
        // Subnormal: normalise first.
        exponent(x * f64::from_bits(((1023 + 64) as u64) << 52)) - 64
    } else {
        e - 1023
    }
}

/// `m · e^y · 2^p` computed without spurious overflow or underflow (real).
pub(crate) fn mul_exp2(m: f64, y: f64, p: i64) -> f64 {
    mul_exp2_c(Complex64::new(m, 0.0), y, p).re
}

/// `m · e^y · 2^p` computed without spurious overflow or underflow (complex).
///
/// The common case (`p = 0`, `|y| ≤ 700`) is inlined into the callers; the rest is
/// [`mul_exp2_c_slow`].
#[inline]
pub(crate) fn mul_exp2_c(m: Complex64, y: f64, p: i64) -> Complex64 {
    if p == 0 && y.abs() <= 700.0 {
        // e^y is a normal number: one rounding, overflow/underflow only where the true value
        // leaves the range (also covers NaN in m; NaN y fails the test).
        return m * y.exp();
    }
    mul_exp2_c_slow(m, y, p)
}

/// [`mul_exp2_c`] outside its inlined common case.
#[inline(never)]
fn mul_exp2_c_slow(m: Complex64, mut y: f64, mut p: i64) -> Complex64 {
    if m.re.is_nan() || m.im.is_nan() || y.is_nan() {
        return Complex64::new(f64::NAN, f64::NAN);
    }
    let big = m.re.abs().max(m.im.abs());
    if big == 0.0 || big.is_infinite() {
        return m;
    }
    // Normalise the mantissa so |max component| ∈ [1, 2).
    let e = exponent(big);
    let mut mm = Complex64::new(ldexp(m.re, -e), ldexp(m.im, -e));
    p += e;
    // Bring e^y into f64 range piecewise; 700 is exactly representable and e^700 < f64::MAX.
    const STEP: f64 = 700.0;
    let mut guard = 0;
    while y.abs() > STEP && guard < 1_000_000 {
        let s = STEP.copysign(y);
        let f = s.exp();
        mm *= f;
        let ee = exponent(mm.re.abs().max(mm.im.abs()));
        mm = Complex64::new(ldexp(mm.re, -ee), ldexp(mm.im, -ee));
        p += ee;
        y -= s;
        guard += 1;
        if !(-4000..=4000).contains(&p) {
            break;
        }
    }
    if p > 4000 {
        return Complex64::new(inf_like(mm.re), inf_like(mm.im));
    }
    if p < -4000 {
        return Complex64::new(0.0_f64.copysign(mm.re), 0.0_f64.copysign(mm.im));
    }
    mm *= y.exp();
    Complex64::new(ldexp(mm.re, p), ldexp(mm.im, p))
}

fn inf_like(x: f64) -> f64 {
    if x == 0.0 {
        x
    } else {
        f64::INFINITY.copysign(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ldexp_exact_and_limits() {
        assert_eq!(ldexp(1.5, 3), 12.0);
        assert_eq!(ldexp(1.0, -1074), f64::from_bits(1));
        assert_eq!(ldexp(1.0, -1076), 0.0);
        assert_eq!(ldexp(1.0, 1024), f64::INFINITY);
        assert_eq!(ldexp(f64::MAX, -2000), ldexp(ldexp(f64::MAX, -1000), -1000));
        assert_eq!(exponent(3.0), 1);
        assert_eq!(exponent(f64::from_bits(1)), -1074);
    }

    #[test]
    fn mul_exp2_no_spurious_overflow() {
        // e^800 · 2^-1200 = e^{800 − 1200 ln 2} ≈ e^{-31.77}
        let v = mul_exp2(1.0, 800.0, -1200);
        let want = (800.0 - 1200.0 * std::f64::consts::LN_2).exp();
        assert!((v - want).abs() < 1e-12 * want);
        assert_eq!(mul_exp2(1.0, 800.0, 0), f64::INFINITY);
        assert_eq!(mul_exp2(1.0, -800.0, 0), 0.0);
    }
}
