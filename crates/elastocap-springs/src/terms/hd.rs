//! Second-order forward-mode numbers: a value with its exact gradient and Hessian in N
//! variables. Used where a closed-form Hessian would be long and fragile (the reference-angle
//! bending term, in 9 intermediate variables); arithmetic is exact calculus, no differences.

use std::ops::{Add, Div, Mul, Neg, Sub};

#[derive(Clone, Copy, Debug)]
pub(crate) struct Hd<const N: usize> {
    pub v: f64,
    pub g: [f64; N],
    pub h: [[f64; N]; N],
}

impl<const N: usize> Hd<N> {
    pub(crate) fn cst(v: f64) -> Self {
        Hd {
            v,
            g: [0.0; N],
            h: [[0.0; N]; N],
        }
    }
    pub(crate) fn var(i: usize, v: f64) -> Self {
        let mut x = Self::cst(v);
        x.g[i] = 1.0;
        x
    }
    /// φ(self) for a scalar function with φ(v), φ'(v), φ''(v) given.
    fn chain(self, f: f64, d1: f64, d2: f64) -> Self {
        let mut o = Self::cst(f);
        for i in 0..N {
            o.g[i] = d1 * self.g[i];
            for j in 0..N {
                o.h[i][j] = d1 * self.h[i][j] + d2 * self.g[i] * self.g[j];
            }
        }
        o
    }
    pub(crate) fn sqrt(self) -> Self {
        let s = self.v.sqrt();
        self.chain(s, 0.5 / s, -0.25 / (s * self.v))
    }
    pub(crate) fn recip(self) -> Self {
        let r = 1.0 / self.v;
        self.chain(r, -r * r, 2.0 * r * r * r)
    }
}

impl<const N: usize> Add for Hd<N> {
    type Output = Self;
    fn add(mut self, o: Self) -> Self {
        self.v += o.v;
        for i in 0..N {
            self.g[i] += o.g[i];
            for j in 0..N {
                self.h[i][j] += o.h[i][j];
            }
        }
        self
    }
}
impl<const N: usize> Neg for Hd<N> {
    type Output = Self;
    fn neg(mut self) -> Self {
        self.v = -self.v;
        for i in 0..N {
            self.g[i] = -self.g[i];
            for j in 0..N {
                self.h[i][j] = -self.h[i][j];
            }
        }
        self
    }
}
impl<const N: usize> Sub for Hd<N> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        self + (-o)
    }
}
impl<const N: usize> Mul for Hd<N> {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        let mut r = Self::cst(self.v * o.v);
        for i in 0..N {
            r.g[i] = self.g[i] * o.v + o.g[i] * self.v;
            for j in 0..N {
                r.h[i][j] = self.h[i][j] * o.v
                    + o.h[i][j] * self.v
                    + self.g[i] * o.g[j]
                    + o.g[i] * self.g[j];
            }
        }
        r
    }
}
impl<const N: usize> Mul<f64> for Hd<N> {
    type Output = Self;
    fn mul(mut self, c: f64) -> Self {
        self.v *= c;
        for i in 0..N {
            self.g[i] *= c;
            for j in 0..N {
                self.h[i][j] *= c;
            }
        }
        self
    }
}
impl<const N: usize> Div for Hd<N> {
    type Output = Self;
    #[allow(clippy::suspicious_arithmetic_impl)] // a / b = a · (1/b), the reciprocal's chain rule
    fn div(self, o: Self) -> Self {
        self * o.recip()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_of_a_known_function() {
        // f(x, y) = sqrt(x² + y²)/(x y) at (3, 4): f = 5/12.
        let (x, y) = (Hd::<2>::var(0, 3.0), Hd::<2>::var(1, 4.0));
        let f = (x * x + y * y).sqrt() / (x * y);
        assert!((f.v - 5.0 / 12.0).abs() < 1e-15);
        // ∂f/∂x = x/(r x y) − r/(x² y) = 3/60 − 5/36
        assert!((f.g[0] - (3.0 / 60.0 - 5.0 / 36.0)).abs() < 1e-15);
        // Symmetric Hessian; ∂²f/∂x² by hand: f = r/(xy), f_xx = (1/y)(r/x)'' where
        // (r/x)'' = (y²/r³)/x − 2(x/r)/x² + 2r/x³.
        let r: f64 = 5.0;
        let fxx = ((16.0 / r.powi(3)) / 3.0 - 2.0 * (3.0 / r) / 9.0 + 2.0 * r / 27.0) / 4.0;
        assert!((f.h[0][0] - fxx).abs() < 1e-14, "{} {fxx}", f.h[0][0]);
        assert_eq!(f.h[0][1], f.h[1][0]);
    }
}
