//! Brent's bracketing root finder (zeroin), shared by the dispersion solvers.
//!
//! Given `[a, b]` with `f(a)`, `f(b)` of opposite signs (or one of them exactly zero), [`brent`]
//! returns a root of the continuous `f` to within `|Δx| ≤ rel_tol·|x| + abs_tol` (plus a few ulps,
//! `2ε|x|`, which no method can beat). Each step takes inverse quadratic interpolation or the
//! secant when it stays safely inside the bracket and shrinks it fast enough, and bisection
//! otherwise, so the bracket never grows and convergence is superlinear on smooth `f` while the
//! worst case stays within a constant factor of bisection (Brent 1973, *Algorithms for
//! Minimization without Derivatives*, ch. 4).
//!
//! [`try_brent`] and [`try_brent_with_ends`] take a fallible `f` (its error type must absorb
//! [`Error`]); the latter reuses endpoint values the caller already has.
//!
//! Errors: [`Error::NoBracket`] when `f(a)`, `f(b)` have the same sign, [`Error::NonFinite`] when
//! `f` returns NaN or ±∞ (at an end or at an iterate), [`Error::NotConverged`] after
//! `max_iter` steps, [`Error::InvalidParameter`] for a NaN/infinite end or a negative/NaN
//! tolerance.

use crate::Error;

/// Stopping rule of [`brent`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BrentOptions {
    /// Relative width of the final bracket (in units of `|x|`); `≥ 0`.
    pub rel_tol: f64,
    /// Absolute width of the final bracket; `≥ 0`. With both tolerances zero the bracket still
    /// closes to `≈ 4ε|x|` (the `2ε|x|` floor on each side).
    pub abs_tol: f64,
    /// Most interpolation/bisection steps (function evaluations after the two ends).
    pub max_iter: usize,
}

impl Default for BrentOptions {
    /// Full double precision (`rel_tol = 0`, `abs_tol = 0`, so the ulp floor decides) within 200
    /// steps: bisection alone halves a bracket of width `2¹⁰²⁴` to one ulp in about 2100 steps,
    /// but Brent's method on a smooth `f` needs a few dozen.
    fn default() -> Self {
        Self {
            rel_tol: 0.0,
            abs_tol: 0.0,
            max_iter: 200,
        }
    }
}

impl BrentOptions {
    /// Options with the given relative and absolute tolerances and the default step cap.
    pub fn new(rel_tol: f64, abs_tol: f64) -> Self {
        Self {
            rel_tol,
            abs_tol,
            ..Self::default()
        }
    }

    /// The same options with another step cap.
    pub fn with_max_iter(self, max_iter: usize) -> Self {
        Self { max_iter, ..self }
    }
}

/// Why [`brent`] stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum StopReason {
    /// `f(x)` is exactly zero (at an end or at an iterate).
    ExactZero,
    /// The bracket around `x` shrank below the tolerance.
    BracketWidth,
}

/// A root found by [`brent`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Root {
    /// The root: of the final bracket, the end with the smaller `|f|`.
    pub x: f64,
    /// `f(x)`, the residual.
    pub fx: f64,
    /// Steps taken (function evaluations beyond the two ends); 0 when an end is a root.
    pub iterations: usize,
    /// Why the iteration stopped.
    pub reason: StopReason,
}

/// Root of `f` in `[a, b]` by Brent's method, with `f(a) f(b) ≤ 0`.
///
/// Stops when the bracket is below `2ε|x| + ½(rel_tol·|x| + abs_tol)` on each side of `x`, so
/// `|x − x*| ≤ rel_tol·|x| + abs_tol + 4ε|x|` for the true root `x*` in the bracket. Either order
/// of `a`, `b` works. Cost: at most `max_iter + 2` evaluations of `f`.
///
/// ```
/// use elastocap_special::roots::{brent, BrentOptions};
/// // The Dottie number: the fixed point of cos (OEIS A003957).
/// let r = brent(|x| x.cos() - x, 0.0, 1.0, BrentOptions::default()).unwrap();
/// assert!((r.x - 0.739_085_133_215_160_6).abs() < 3e-16);
/// assert!(r.fx.abs() < 1e-15);
/// ```
pub fn brent(
    mut f: impl FnMut(f64) -> f64,
    a: f64,
    b: f64,
    opts: BrentOptions,
) -> Result<Root, Error> {
    try_brent(|x| Ok::<f64, Error>(f(x)), a, b, opts)
}

/// [`brent`] for a fallible `f`: its errors pass through unchanged, the root finder's own
/// become `E` by `From<Error>`.
pub fn try_brent<E: From<Error>>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    a: f64,
    b: f64,
    opts: BrentOptions,
) -> Result<Root, E> {
    check_end("a", a)?;
    check_end("b", b)?;
    let fa = f(a)?;
    let fb = f(b)?;
    try_brent_with_ends(f, (a, fa), (b, fb), opts)
}

/// [`try_brent`] with the end values `f(a)`, `f(b)` already known (saves two evaluations).
pub fn try_brent_with_ends<E: From<Error>>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    (mut a, mut fa): (f64, f64),
    (mut b, mut fb): (f64, f64),
    opts: BrentOptions,
) -> Result<Root, E> {
    check_end("a", a)?;
    check_end("b", b)?;
    for (name, value) in [("rel_tol", opts.rel_tol), ("abs_tol", opts.abs_tol)] {
        if value.is_nan() || value < 0.0 {
            return Err(Error::InvalidParameter {
                name,
                value,
                allowed: "a tolerance >= 0",
            }
            .into());
        }
    }
    for (x, fx) in [(a, fa), (b, fb)] {
        if !fx.is_finite() {
            return Err(Error::NonFinite { x, fx }.into());
        }
    }
    let exact = |x| Root {
        x,
        fx: 0.0,
        iterations: 0,
        reason: StopReason::ExactZero,
    };
    if fa == 0.0 {
        return Ok(exact(a));
    }
    if fb == 0.0 {
        return Ok(exact(b));
    }
    if (fa > 0.0) == (fb > 0.0) {
        return Err(Error::NoBracket { a, b, fa, fb }.into());
    }
    // b is the best estimate, a the previous one, c the other end of the bracket [b, c].
    let (mut c, mut fc) = (a, fa);
    let (mut d, mut e) = (b - a, b - a);
    for it in 1..=opts.max_iter {
        if (fb > 0.0) == (fc > 0.0) {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * (opts.rel_tol * b.abs() + opts.abs_tol);
        let m = 0.5 * (c - b);
        if fb == 0.0 || m.abs() <= tol {
            return Ok(Root {
                x: b,
                fx: fb,
                iterations: it - 1,
                reason: if fb == 0.0 {
                    StopReason::ExactZero
                } else {
                    StopReason::BracketWidth
                },
            });
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                // Secant.
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                // Inverse quadratic interpolation.
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            // Accept the interpolation only if it lands inside the bracket and shrinks the step
            // at least as fast as bisection would two steps back.
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b)?;
        if !fb.is_finite() {
            return Err(Error::NonFinite { x: b, fx: fb }.into());
        }
    }
    Err(Error::NotConverged {
        iterations: opts.max_iter,
        residual: fb.abs(),
    }
    .into())
}

fn check_end(name: &'static str, x: f64) -> Result<(), Error> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            value: x,
            allowed: "a finite bracket end",
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What Brent's method can promise with zero tolerances: the `2ε|x|` floor on each side.
    const ULP_FLOOR: f64 = 4.0 * f64::EPSILON;

    #[test]
    fn closed_form_roots() {
        let opts = BrentOptions::default();
        type Case = (fn(f64) -> f64, f64, f64, f64);
        let cases: [Case; 4] = [
            (|x| x * x * x - 2.0, 0.0, 2.0, 2f64.cbrt()),
            (|x| x * x - 2.0, 0.0, 3.0, std::f64::consts::SQRT_2),
            (|x| x.sin(), 3.0, 4.0, std::f64::consts::PI),
            (|x| x.exp() - 10.0, 0.0, 5.0, 10f64.ln()),
        ];
        for (f, a, b, want) in cases {
            let r = brent(f, a, b, opts).unwrap();
            assert!(
                (r.x - want).abs() <= ULP_FLOOR * want.abs(),
                "{} vs {want}",
                r.x
            );
            assert_eq!(r.fx, f(r.x));
            assert!(r.iterations < 60, "{}", r.iterations);
            // Reversed ends give the same root.
            let rr = brent(f, b, a, opts).unwrap();
            assert!((rr.x - want).abs() <= ULP_FLOOR * want.abs());
        }
    }

    #[test]
    fn relative_tolerance_is_honoured_and_saves_steps() {
        let f = |x: f64| x.powi(3) - 1e6; // root 100
        let fine = brent(f, 0.0, 1000.0, BrentOptions::default()).unwrap();
        for rel in [1e-3, 1e-6, 1e-10] {
            let r = brent(f, 0.0, 1000.0, BrentOptions::new(rel, 0.0)).unwrap();
            assert!(
                (r.x - 100.0).abs() <= rel * 100.0 + ULP_FLOOR * 100.0,
                "{rel}: {}",
                r.x
            );
            assert!(r.iterations <= fine.iterations);
            assert_eq!(r.reason, StopReason::BracketWidth);
        }
    }

    #[test]
    fn absolute_tolerance_is_honoured() {
        // Root at 0, where a relative tolerance means nothing: abs_tol decides.
        let f = |x: f64| x.atan() + x.powi(3);
        for abs in [1e-2, 1e-8, 1e-14] {
            let r = brent(f, -1.0, 3.0, BrentOptions::new(0.0, abs)).unwrap();
            assert!(r.x.abs() <= abs, "{abs}: {}", r.x);
        }
    }

    #[test]
    fn no_sign_change_is_a_typed_error() {
        let err = brent(|x| x * x + 1.0, -1.0, 1.0, BrentOptions::default()).unwrap_err();
        assert_eq!(
            err,
            Error::NoBracket {
                a: -1.0,
                b: 1.0,
                fa: 2.0,
                fb: 2.0
            }
        );
    }

    #[test]
    fn step_cap_gives_not_converged() {
        let opts = BrentOptions::default().with_max_iter(3);
        let err = brent(|x| x.cos() - x, 0.0, 1.0, opts).unwrap_err();
        match err {
            Error::NotConverged {
                iterations,
                residual,
            } => {
                assert_eq!(iterations, 3);
                assert!(residual > 0.0 && residual < 0.1, "{residual}");
            }
            e => panic!("{e:?}"),
        }
    }

    #[test]
    fn exact_zero_at_an_end() {
        let mut calls = 0;
        let r = brent(
            |x| {
                calls += 1;
                x - 1.0
            },
            1.0,
            5.0,
            BrentOptions::default(),
        )
        .unwrap();
        assert_eq!((r.x, r.fx, r.iterations), (1.0, 0.0, 0));
        assert_eq!(r.reason, StopReason::ExactZero);
        assert_eq!(calls, 2);
        let r = brent(|x| x - 5.0, 1.0, 5.0, BrentOptions::default()).unwrap();
        assert_eq!((r.x, r.fx, r.iterations), (5.0, 0.0, 0));
    }

    #[test]
    fn exact_zero_at_an_iterate() {
        // The first secant step from (0, -1), (2, 1) lands on 1 exactly.
        let r = brent(|x| x - 1.0, 0.0, 2.0, BrentOptions::default()).unwrap();
        assert_eq!((r.x, r.fx), (1.0, 0.0));
        assert_eq!(r.reason, StopReason::ExactZero);
    }

    #[test]
    fn nan_and_infinity_are_typed_errors() {
        let opts = BrentOptions::default();
        assert!(matches!(
            brent(|_| f64::NAN, 0.0, 1.0, opts),
            Err(Error::NonFinite { x: 0.0, .. })
        ));
        // NaN only inside the bracket, reached by the first step.
        let r = brent(
            |x| {
                if x > 0.0 && x < 1.0 {
                    f64::NAN
                } else {
                    x - 0.5
                }
            },
            0.0,
            1.0,
            opts,
        );
        assert!(matches!(r, Err(Error::NonFinite { .. })), "{r:?}");
        assert!(matches!(
            brent(|x| 1.0 / x - 1.0, 0.0, 2.0, opts),
            Err(Error::NonFinite { x: 0.0, .. })
        ));
        assert!(matches!(
            brent(|x| x, f64::NAN, 1.0, opts),
            Err(Error::InvalidParameter { name: "a", .. })
        ));
        assert!(matches!(
            brent(|x| x, -1.0, 1.0, BrentOptions::new(f64::NAN, 0.0)),
            Err(Error::InvalidParameter {
                name: "rel_tol",
                ..
            })
        ));
    }

    #[test]
    fn errors_of_f_pass_through() {
        #[derive(Debug, PartialEq)]
        enum MyErr {
            Mine,
            Special(Error),
        }
        impl From<Error> for MyErr {
            fn from(e: Error) -> Self {
                MyErr::Special(e)
            }
        }
        let r = try_brent(
            |x| if x > 0.9 { Err(MyErr::Mine) } else { Ok(x) },
            -1.0,
            1.0,
            BrentOptions::default(),
        );
        assert_eq!(r, Err(MyErr::Mine));
        let r = try_brent(
            |x| Ok::<_, MyErr>(x * x + 1.0),
            -1.0,
            1.0,
            BrentOptions::default(),
        );
        assert!(matches!(r, Err(MyErr::Special(Error::NoBracket { .. }))));
    }
}
