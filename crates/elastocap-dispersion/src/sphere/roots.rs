//! Bracketing root finder and the branch edges $P_k$ of the sphere's radial orders.

use elastocap_special::spherical_jn_real;

use super::eval::{Consts, Form, ratio};
use crate::Error;

/// What [`brent`] found.
#[derive(Clone, Copy, Debug)]
pub(super) struct Root {
    pub x: f64,
    pub fx: f64,
    pub iterations: usize,
}

/// Stopping rule of [`brent`]: bracket below `rel·|x| + abs`, at most `max_iter` steps.
#[derive(Clone, Copy, Debug)]
pub(super) struct Tol {
    pub rel: f64,
    pub abs: f64,
    pub max_iter: usize,
}

/// Brent's method (zeroin) on a bracket `[a, b]` with `f(a)`, `f(b)` of opposite signs (or one
/// zero).
pub(super) fn brent(
    mut f: impl FnMut(f64) -> Result<f64, Error>,
    (mut a, mut fa): (f64, f64),
    (mut b, mut fb): (f64, f64),
    tol: Tol,
) -> Result<Root, Error> {
    let (rel_tol, abs_tol, max_iter) = (tol.rel, tol.abs, tol.max_iter);
    if fa == 0.0 {
        return Ok(Root {
            x: a,
            fx: 0.0,
            iterations: 0,
        });
    }
    if fb == 0.0 {
        return Ok(Root {
            x: b,
            fx: 0.0,
            iterations: 0,
        });
    }
    if (fa > 0.0) == (fb > 0.0) || !fa.is_finite() || !fb.is_finite() {
        return Err(Error::NoRoot {
            what: format!("no sign change on [{a:e}, {b:e}] (f = {fa:e}, {fb:e})"),
        });
    }
    let (mut c, mut fc) = (a, fa);
    let (mut d, mut e) = (b - a, b - a);
    for it in 1..=max_iter {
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
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * (rel_tol * b.abs() + abs_tol);
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return Ok(Root {
                x: b,
                fx: fb,
                iterations: it,
            });
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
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
            return Err(Error::NotConverged {
                iterations: it,
                residual: fb,
            });
        }
    }
    Err(Error::NotConverged {
        iterations: max_iter,
        residual: fb.abs(),
    })
}

/// Largest step in $\omega$ of the edge search: below π, the least spacing of the zeros of
/// $J_\nu$ for $\nu > 1/2$ (Watson §15.8), so at most one zero of $j_l$ lies between two samples.
const STEP_W: f64 = 2.5;

/// The first `n` edges $P_1 < \dots < P_n$ (in $x = \omega^2$) of the radial branches: the zeros of
/// $(2l+3) f_l - 2 f_{l+1}$, one between consecutive zeros of $j_l$ (with $j_{l,0} = 0$).
///
/// Branch $s$ is $x \in (P_{s-1}, P_s)$ with $P_0 = -\infty$; on it $\Phi_l$ rises from
/// $-\infty$ to $+\infty$.
pub(super) fn edges(k: &Consts, n: usize, form: Form, max_iter: usize) -> Result<Vec<f64>, Error> {
    let l = k.l;
    let t = k.t;
    let mut out = Vec::with_capacity(n);
    if n == 0 {
        return Ok(out);
    }
    let rw = |w: f64| ratio(l, w * w, form);
    let fine = Tol {
        rel: 1e-15,
        abs: 0.0,
        max_iter,
    };
    // Bounded, monotone between poles of R: (R − T)/(1 + |R|).
    let q = |w: f64| -> Result<f64, Error> {
        let r = rw(w)?;
        Ok((r - t) / (1.0 + r.abs()))
    };
    let refine_p = |a: f64, b: f64| -> Result<f64, Error> {
        let r = brent(q, (a, q(a)?), (b, q(b)?), fine)?;
        Ok(r.x * r.x)
    };
    // (0, ν] lies below the first zero of j_l (j_{ν,1} > ν), where R increases from 1.
    let nu = f64::from(l) + 0.5;
    let mut w_prev = nu;
    let mut r_prev = rw(nu)?;
    if r_prev >= t {
        out.push(refine_p(0.0, nu)?);
        // R > T on (P_1, j_1): continue from ν, which is past P_1 but before j_1.
    }
    let mut s_prev = 1.0_f64;
    let mut steps = 0usize;
    while out.len() < n {
        steps += 1;
        if steps > 10_000_000 {
            return Err(Error::NotConverged {
                iterations: steps,
                residual: f64::NAN,
            });
        }
        let w = w_prev + STEP_W;
        let r = rw(w)?;
        let jl = spherical_jn_real(l, w);
        let s = if jl == 0.0 { -s_prev } else { jl.signum() };
        if s == s_prev {
            if r_prev < t && r >= t {
                out.push(refine_p(w_prev, w)?);
            }
        } else {
            // One zero z of j_l in (w_prev, w): R → +∞ below it, −∞ above.
            let jz = |v: f64| Ok(spherical_jn_real(l, v));
            let zr = brent(jz, (w_prev, spherical_jn_real(l, w_prev)), (w, jl), fine)?;
            // Step off the pole: the continued fraction's pole and the zero of j_l agree to a few
            // ulps only, while the edge P sits ≈ 2/z below z (R ≈ 2(2l+3)/(z² − ω²) there).
            let z = zr.x;
            let dz = (1e-9 * z).min(0.1 / z);
            let (zl, zh) = (z - dz, z + dz);
            if r_prev < t && out.len() < n {
                out.push(refine_p(w_prev, zl)?);
            }
            if r >= t && out.len() < n {
                out.push(refine_p(zh, w)?);
            }
        }
        w_prev = w;
        r_prev = r;
        s_prev = s;
    }
    Ok(out)
}
