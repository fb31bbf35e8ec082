//! Truncated power series (forward-mode Taylor arithmetic) and the [`Scalar`] trait the energies
//! are written against.
//!
//! A [`Tps<N>`] holds the first `N` Taylor coefficients $c_k = f^{(k)}(x_0)/k!$ of a function of
//! one variable about a point. Evaluating an energy with the seed [`Tps::variable`] gives its exact
//! derivatives (to rounding) at that point: no finite differences anywhere in this crate.

// Index loops mirror the coefficient recurrences as written in the literature.
#![allow(clippy::needless_range_loop)]

use std::ops::{Add, Div, Mul, Neg, Sub};

/// The number type the energies are generic over: `f64` (values) or [`Tps`] (derivatives).
///
/// Every nonlinear operation used by the strain energies and the ellipsoid geometry is here; a
/// new strain-energy model written with these operations gets exact derivatives for free.
pub trait Scalar:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
{
    /// A constant.
    fn cst(x: f64) -> Self;
    /// The value (the constant Taylor coefficient).
    fn value(&self) -> f64;
    /// $e^x$.
    fn exp(self) -> Self;
    /// $\ln x$.
    fn ln(self) -> Self;
    /// $\ln(1 + x)$, accurate for small $x$.
    fn ln_1p(self) -> Self;
    /// $x^p$ for real $p$ (and $x > 0$).
    fn powf(self, p: f64) -> Self;
    /// $x^p - 1$, accurate when $x^p$ is close to 1 (the 0/0 cancellations at the sphere).
    fn powf_m1(self, p: f64) -> Self;
    /// $\sqrt{x}$.
    fn sqrt(self) -> Self {
        self.powf(0.5)
    }
    /// $1/x$.
    fn recip(self) -> Self {
        Self::cst(1.0) / self
    }
    /// The same number with its value (constant coefficient) replaced by `v`.
    fn with_value(self, v: f64) -> Self;
    /// $f(x)$ for a function known by its value (`value`) and by its Taylor coefficients about a
    /// point (`series(x0, order)` returns the coefficients $c_0, \dots, c_\text{order}$ about `x0`).
    fn map(self, value: impl Fn(f64) -> f64, series: impl Fn(f64, usize) -> Vec<f64>) -> Self;
}

impl Scalar for f64 {
    #[inline]
    fn cst(x: f64) -> Self {
        x
    }
    #[inline]
    fn value(&self) -> f64 {
        *self
    }
    #[inline]
    fn exp(self) -> Self {
        f64::exp(self)
    }
    #[inline]
    fn ln(self) -> Self {
        f64::ln(self)
    }
    #[inline]
    fn ln_1p(self) -> Self {
        f64::ln_1p(self)
    }
    #[inline]
    fn powf(self, p: f64) -> Self {
        f64::powf(self, p)
    }
    #[inline]
    fn powf_m1(self, p: f64) -> Self {
        f64::exp_m1(p * f64::ln(self))
    }
    #[inline]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline]
    fn with_value(self, v: f64) -> Self {
        v
    }
    #[inline]
    fn map(self, value: impl Fn(f64) -> f64, _series: impl Fn(f64, usize) -> Vec<f64>) -> Self {
        value(self)
    }
}

/// A truncated power series: the first `N` Taylor coefficients of a function about a point.
///
/// `c[k]` is $f^{(k)}(x_0)/k!$. Arithmetic follows the usual recurrences (Griewank & Walther,
/// *Evaluating Derivatives*, ch. 13), exact up to rounding.
///
/// ```
/// use elastocap_shape::Tps;
/// // d/dx x^3 at x = 2 is 12, d²/dx² is 12 (so c₂ = 6).
/// let x = Tps::<3>::variable(2.0);
/// let y = x * x * x;
/// assert_eq!(y.c, [8.0, 12.0, 6.0]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tps<const N: usize> {
    /// Taylor coefficients, `c[k] = f⁽ᵏ⁾(x₀)/k!`.
    pub c: [f64; N],
}

impl<const N: usize> Tps<N> {
    /// The independent variable $x_0 + t$ about $x_0$.
    pub fn variable(x0: f64) -> Self {
        let mut c = [0.0; N];
        c[0] = x0;
        if N > 1 {
            c[1] = 1.0;
        }
        Tps { c }
    }
    /// The constant `x`.
    pub fn constant(x: f64) -> Self {
        let mut c = [0.0; N];
        c[0] = x;
        Tps { c }
    }
    /// The `k`-th derivative $f^{(k)}(x_0) = k!\,c_k$.
    pub fn derivative(&self, k: usize) -> f64 {
        let mut f = 1.0;
        for j in 2..=k {
            f *= j as f64;
        }
        self.c[k] * f
    }
    /// Composes a function given by its Taylor coefficients `g` about `self.c[0]` with `self`.
    pub fn compose(&self, g: &[f64]) -> Self {
        let mut d = *self;
        d.c[0] = 0.0;
        let mut r = Tps::constant(g.get(N - 1).copied().unwrap_or(0.0));
        for k in (0..N - 1).rev() {
            r = r * d;
            r.c[0] += g.get(k).copied().unwrap_or(0.0);
        }
        r
    }
    fn ln_from(self, l0: f64) -> Self {
        let a = self.c;
        let mut l = [0.0; N];
        l[0] = l0;
        for k in 1..N {
            let mut s = 0.0;
            for j in 1..k {
                s += j as f64 * l[j] * a[k - j];
            }
            l[k] = (a[k] - s / k as f64) / a[0];
        }
        Tps { c: l }
    }
}

impl<const N: usize> Add for Tps<N> {
    type Output = Self;
    #[inline]
    fn add(mut self, o: Self) -> Self {
        for k in 0..N {
            self.c[k] += o.c[k];
        }
        self
    }
}
impl<const N: usize> Sub for Tps<N> {
    type Output = Self;
    #[inline]
    fn sub(mut self, o: Self) -> Self {
        for k in 0..N {
            self.c[k] -= o.c[k];
        }
        self
    }
}
impl<const N: usize> Neg for Tps<N> {
    type Output = Self;
    #[inline]
    fn neg(mut self) -> Self {
        for k in 0..N {
            self.c[k] = -self.c[k];
        }
        self
    }
}
impl<const N: usize> Mul for Tps<N> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        let mut c = [0.0; N];
        for k in 0..N {
            let mut s = 0.0;
            for i in 0..=k {
                s += self.c[i] * o.c[k - i];
            }
            c[k] = s;
        }
        Tps { c }
    }
}
impl<const N: usize> Div for Tps<N> {
    type Output = Self;
    #[inline]
    fn div(self, o: Self) -> Self {
        let mut q = [0.0; N];
        for k in 0..N {
            let mut s = self.c[k];
            for i in 1..=k {
                s -= o.c[i] * q[k - i];
            }
            q[k] = s / o.c[0];
        }
        Tps { c: q }
    }
}
impl<const N: usize> Add<f64> for Tps<N> {
    type Output = Self;
    #[inline]
    fn add(mut self, o: f64) -> Self {
        self.c[0] += o;
        self
    }
}
impl<const N: usize> Sub<f64> for Tps<N> {
    type Output = Self;
    #[inline]
    fn sub(mut self, o: f64) -> Self {
        self.c[0] -= o;
        self
    }
}
impl<const N: usize> Mul<f64> for Tps<N> {
    type Output = Self;
    #[inline]
    fn mul(mut self, o: f64) -> Self {
        for k in 0..N {
            self.c[k] *= o;
        }
        self
    }
}
impl<const N: usize> Div<f64> for Tps<N> {
    type Output = Self;
    #[inline]
    fn div(mut self, o: f64) -> Self {
        for k in 0..N {
            self.c[k] /= o;
        }
        self
    }
}

impl<const N: usize> Scalar for Tps<N> {
    fn cst(x: f64) -> Self {
        Tps::constant(x)
    }
    fn value(&self) -> f64 {
        self.c[0]
    }
    fn exp(self) -> Self {
        let a = self.c;
        let mut e = [0.0; N];
        e[0] = a[0].exp();
        for k in 1..N {
            let mut s = 0.0;
            for j in 1..=k {
                s += j as f64 * a[j] * e[k - j];
            }
            e[k] = s / k as f64;
        }
        Tps { c: e }
    }
    fn ln(self) -> Self {
        let l0 = self.c[0].ln();
        self.ln_from(l0)
    }
    fn ln_1p(self) -> Self {
        let l0 = self.c[0].ln_1p();
        (self + 1.0).ln_from(l0)
    }
    fn powf(self, p: f64) -> Self {
        let a = self.c;
        let mut y = [0.0; N];
        y[0] = a[0].powf(p);
        for k in 1..N {
            let mut s = 0.0;
            for j in 1..=k {
                s += ((p + 1.0) * j as f64 - k as f64) * a[j] * y[k - j];
            }
            y[k] = s / (k as f64 * a[0]);
        }
        Tps { c: y }
    }
    fn powf_m1(self, p: f64) -> Self {
        let mut y = self.powf(p);
        y.c[0] = (p * self.c[0].ln()).exp_m1();
        y
    }
    fn with_value(mut self, v: f64) -> Self {
        self.c[0] = v;
        self
    }
    fn map(self, _value: impl Fn(f64) -> f64, series: impl Fn(f64, usize) -> Vec<f64>) -> Self {
        let g = series(self.c[0], N - 1);
        self.compose(&g)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Recurrences are exact algebra; a few ulp of accumulated rounding on O(1) numbers.
    const TOL: f64 = 1e-14;

    #[test]
    fn elementary_functions_match_closed_form_derivatives() {
        let x0: f64 = 1.7;
        let x = Tps::<4>::variable(x0);
        let e = x.exp();
        for k in 0..4 {
            assert!((e.derivative(k) - x0.exp()).abs() < TOL * x0.exp());
        }
        let l = x.ln();
        let want = [x0.ln(), 1.0 / x0, -1.0 / x0.powi(2), 2.0 / x0.powi(3)];
        for k in 0..4 {
            assert!((l.derivative(k) - want[k]).abs() < TOL, "ln k={k}");
        }
        let p = x.powf(-1.5);
        let want = [
            x0.powf(-1.5),
            -1.5 * x0.powf(-2.5),
            3.75 * x0.powf(-3.5),
            -13.125 * x0.powf(-4.5),
        ];
        for k in 0..4 {
            assert!((p.derivative(k) - want[k]).abs() < TOL, "pow k={k}");
        }
        let q = x.ln_1p();
        let want = [x0.ln_1p(), 1.0 / (1.0 + x0), -1.0 / (1.0 + x0).powi(2)];
        for k in 0..3 {
            assert!((q.derivative(k) - want[k]).abs() < TOL, "ln_1p k={k}");
        }
    }

    #[test]
    fn division_inverts_multiplication_and_compose_is_horner() {
        let x = Tps::<5>::variable(1.3);
        let y = (x * x + 2.0).exp();
        let z = (y * x) / x;
        for k in 0..5 {
            assert!((z.c[k] - y.c[k]).abs() < TOL * y.c[k].abs().max(1.0));
        }
        // exp composed from its own Taylor coefficients about x0.
        let a = x * 2.0;
        let x0 = a.c[0];
        let g: Vec<f64> = (0..5)
            .map(|k| x0.exp() / (1..=k).product::<usize>().max(1) as f64)
            .collect();
        let w = a.compose(&g);
        let v = a.exp();
        for k in 0..5 {
            assert!((w.c[k] - v.c[k]).abs() < TOL * v.c[k].abs().max(1.0));
        }
    }

    #[test]
    fn powf_m1_keeps_the_cancellation() {
        // 1 + 2⁻⁴⁰ is exact; x⁻³ − 1 = −3·2⁻⁴⁰ + 6·2⁻⁸⁰ to double precision.
        let d = 2f64.powi(-40);
        let y = Tps::<2>::variable(1.0 + d).powf_m1(-3.0);
        assert!((y.c[0] - (-3.0 * d + 6.0 * d * d)).abs() < 1e-16 * 3.0 * d);
    }
}
