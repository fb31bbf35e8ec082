//! Brent's bracketing root finder (private helper).

use crate::Error;

/// Root of `f` in `[a, b]` with `f(a) f(b) <= 0`, to `|Δx| <= tol |x| + abs_tol`.
/// Returns the root and the number of function evaluations.
pub(crate) fn brent(
    mut f: impl FnMut(f64) -> Result<f64, Error>,
    a: f64,
    b: f64,
    tol: f64,
    abs_tol: f64,
) -> Result<(f64, usize), Error> {
    const MAX_EVAL: usize = 300;
    let (mut a, mut b) = (a, b);
    let (mut fa, mut fb) = (f(a)?, f(b)?);
    let mut evals = 2;
    if fa == 0.0 {
        return Ok((a, evals));
    }
    if fb == 0.0 {
        return Ok((b, evals));
    }
    if fa.signum() == fb.signum() || fa.is_nan() || fb.is_nan() {
        return Err(Error::NoRoot {
            what: format!("sign change in [{a}, {b}] (f = {fa:e}, {fb:e})"),
        });
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    while evals < MAX_EVAL {
        if fb.signum() == fc.signum() {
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
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * (tol * b.abs() + abs_tol);
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol1 || fb == 0.0 {
            return Ok((b, evals));
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            if 2.0 * p < (3.0 * xm * q - (tol1 * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        fb = f(b)?;
        evals += 1;
    }
    Err(Error::NotConverged {
        iterations: evals,
        residual: fb.abs(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_cube_root_of_two() {
        let (x, n) = brent(|x| Ok(x * x * x - 2.0), 0.0, 2.0, 1e-15, 0.0).unwrap();
        assert!((x - 2f64.cbrt()).abs() < 4e-15, "{x}");
        assert!(n < 60);
    }

    #[test]
    fn no_sign_change_is_an_error() {
        assert!(matches!(
            brent(|x| Ok(x * x + 1.0), -1.0, 1.0, 1e-12, 0.0),
            Err(Error::NoRoot { .. })
        ));
    }
}
