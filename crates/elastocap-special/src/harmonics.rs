//! Real spherical harmonics.

use std::f64::consts::PI;

/// Orthonormal real spherical harmonic `Y_{lm}(θ, φ)` (no Condon–Shortley phase).
///
/// `Y_{l0} = N_{l0} P_l(cos θ)`, `Y_{lm} = √2 N_{lm} P_l^m(cos θ) cos(mφ)` for `m > 0`,
/// `Y_{l,−m} = √2 N_{lm} P_l^m(cos θ) sin(mφ)`, with `N_{lm} = √((2l+1)/(4π) (l−m)!/(l+m)!)` and
/// `P_l^m = (1−x²)^{m/2} d^m P_l/dx^m`, so that `∫ Y_{lm} Y_{l'm'} dΩ = δ_{ll'} δ_{mm'}`.
/// These are the mode shapes of the spherical dispersion (Eq. DispersionSphere, degenerate in m).
/// Evaluated by the normalised associated-Legendre recurrences (stable to `l = 200` and
/// beyond). `θ` is the polar angle, `φ` the azimuth (radians). `0` for `|m| > l`; NaN in gives NaN out.
///
/// ```
/// use elastocap_special::real_spherical_harmonic;
/// use std::f64::consts::PI;
/// // Y_10 = √(3/4π) cos θ
/// let v = real_spherical_harmonic(1, 0, 0.3, 1.0);
/// assert!((v - (3.0 / (4.0 * PI)).sqrt() * 0.3_f64.cos()).abs() < 1e-15);
/// ```
pub fn real_spherical_harmonic(l: u32, m: i32, theta: f64, phi: f64) -> f64 {
    if theta.is_nan() || phi.is_nan() {
        return f64::NAN;
    }
    let am = m.unsigned_abs();
    if am > l {
        return 0.0;
    }
    let p = normalized_assoc_legendre(l, am, theta);
    if m == 0 {
        p
    } else if m > 0 {
        std::f64::consts::SQRT_2 * p * (f64::from(am) * phi).cos()
    } else {
        std::f64::consts::SQRT_2 * p * (f64::from(am) * phi).sin()
    }
}

/// `N_{lm} P_l^m(cos θ)` for `0 ≤ m ≤ l`.
fn normalized_assoc_legendre(l: u32, m: u32, theta: f64) -> f64 {
    let (s, x) = theta.sin_cos();
    let s = s.abs();
    // P̄_m^m = √((2m+1)/(4π) Π_{k=1}^m (2k−1)/(2k)) sin^m θ, built up with a separate
    // exponent so that sin^m θ does not underflow before the recurrence in l.
    let mut pmm = (1.0 / (4.0 * PI)).sqrt();
    let mut e: i64 = 0;
    for k in 1..=m {
        let kf = f64::from(k);
        pmm *= ((2.0 * kf + 1.0) / (2.0 * kf)).sqrt() * s;
        if pmm != 0.0 && pmm.abs() < 1e-150 {
            pmm *= 1e150;
            e -= 1;
        }
    }
    let fin = |v: f64| {
        let mut v = v;
        for _ in 0..(-e) {
            v *= 1e-150;
        }
        v
    };
    if l == m {
        return fin(pmm);
    }
    let mf = f64::from(m);
    let mut p_prev = pmm;
    let mut p = (2.0 * mf + 3.0).sqrt() * x * pmm;
    for ll in (m + 2)..=l {
        let lf = f64::from(ll);
        let a = ((4.0 * lf * lf - 1.0) / (lf * lf - mf * mf)).sqrt();
        let b =
            (((lf - 1.0) * (lf - 1.0) - mf * mf) / (4.0 * (lf - 1.0) * (lf - 1.0) - 1.0)).sqrt();
        let next = a * (x * p - b * p_prev);
        p_prev = p;
        p = next;
    }
    fin(p)
}
