//! The branch edges $P_k$ of the sphere's radial orders.

use elastocap_special::roots::{BrentOptions, try_brent_with_ends};
use elastocap_special::spherical_jn_real;

use super::eval::{Consts, Form, ratio};
use crate::Error;

/// Largest step in $\omega$ of the edge search: below π, the least spacing of the zeros of
/// $J_\nu$ for $\nu > 1/2$ (Watson §15.8), so at most one zero of $j_l$ lies between two samples.
const STEP_W: f64 = 2.5;

/// Relative tolerance (in ω) of the edges where they are bracket ends of a function with a pole
/// there (branches s ≥ 2, [`super::branch_edges`]): full precision, so the end stays on the right
/// side of the pole.
pub(super) const EDGE_TOL_FINE: f64 = 1e-15;

/// The first `n` edges $P_1 < \dots < P_n$ (in $x = \omega^2$) of the radial branches: the zeros of
/// $(2l+3) f_l - 2 f_{l+1}$, one between consecutive zeros of $j_l$ (with $j_{l,0} = 0$).
///
/// Branch $s$ is $x \in (P_{s-1}, P_s)$ with $P_0 = -\infty$; on it $\Phi_l$ rises from
/// $-\infty$ to $+\infty$. `rel_tol` is the relative accuracy in $\omega$ of the refined edges
/// (the zeros of $j_l$ stepped over are always refined fully: they locate the poles).
pub(super) fn edges(
    k: &Consts,
    n: usize,
    form: Form,
    max_iter: usize,
    rel_tol: f64,
) -> Result<Vec<f64>, Error> {
    let l = k.l;
    let t = k.t;
    let mut out = Vec::with_capacity(n);
    if n == 0 {
        return Ok(out);
    }
    let rw = |w: f64| ratio(l, w * w, form);
    let fine = BrentOptions {
        rel_tol: 1e-15,
        abs_tol: 0.0,
        max_iter,
    };
    // Bounded, monotone between poles of R: (R − T)/(1 + |R|).
    let q = |w: f64| -> Result<f64, Error> {
        let r = rw(w)?;
        Ok((r - t) / (1.0 + r.abs()))
    };
    let coarse = BrentOptions {
        rel_tol: rel_tol.max(EDGE_TOL_FINE),
        ..fine
    };
    let refine_p = |a: f64, b: f64| -> Result<f64, Error> {
        let r = try_brent_with_ends(q, (a, q(a)?), (b, q(b)?), coarse)?;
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
            let jz = |v: f64| Ok::<_, Error>(spherical_jn_real(l, v));
            let zr =
                try_brent_with_ends(jz, (w_prev, spherical_jn_real(l, w_prev)), (w, jl), fine)?;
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
