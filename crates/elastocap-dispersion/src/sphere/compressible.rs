//! Beyond the paper: the compressible droplet (finite bulk modulus $B$), with longitudinal and
//! transverse potentials, reducing to Eq. DispersionSphere as $B \to \infty$.
//!
//! # Derivation
//! $\mathbf u = \nabla\phi + \nabla\times\nabla\times(\mathbf r\chi)$ with
//! $\phi = A\,j_l(hr)Y_l$, $\chi = C\,j_l(kr)Y_l$, $k = \tilde\omega_R$ (shear),
//! $h = \tilde\omega_R/\sqrt m$ (longitudinal), $m = M/\mu = B/\mu + 4/3$. The boundary conditions
//! at $r = R$ are those of the incompressible case: $\sigma_{r\theta} = 0$ and
//! $\sigma_{rr} = -\Gamma(l-1)(l+2)u_r/R^2$ (Eq. SphericalStressMatch with the effective tension
//! $\Gamma$ of Eq. SphericalGammaShift2). With $f = j_l(h)$, $f' = lf - hj_{l+1}(h)$ (same for $g$ at
//! $k$), $L_2 = l(l+1)$, $L_r = (l-1)(l+2)$, in units $R = \mu = \rho = 1$:
//! $$\begin{pmatrix}-\omega^2 f - 4f' + 2L_2 f + \Gamma L_r f' & 2L_2(g'-g) + \Gamma L_rL_2 g\\
//!   2(f'-f) & (2(l^2-1)-\omega^2)g + 2kj_{l+1}(k)\end{pmatrix}\begin{pmatrix}A\\C\end{pmatrix} = 0.$$
//! At $\Gamma = 0$ it is the free sphere of Lamb (1882) / Sato & Usami (1962). Both columns
//! tend to multiples of $r^l$ as $\omega \to 0$ (column 1 → column 2 /(l+1)), so the determinant
//! has the trivial factor $\omega^2$; replacing column 1 by column 1 − column 2/(l+1) and
//! dividing by $x = \omega^2$ leaves an entire function of $x$ ([`compressible_relation`]),
//! evaluated with the divided difference of ₀F₁ at the two arguments, so nothing cancels as
//! $x \to 0$. In the limit $m \to \infty$ it equals $D(x)/(2l+3)$ of the incompressible module.
//!
//! Its value at $x = 0$ is linear in $\Gamma$, which gives the static threshold in closed form
//! (sympy, `data/gen-sphere-reference.py`):
//! $$\Gamma_c(l, m) = -\frac{2(2l^2m - 2l^2 + 4lm - 6l + 3m - 4)}{(l+2)(2l^2m + lm - 2l - 2)}.$$

use elastocap_special::hyp0f1;

use super::{Mode, SolveOptions, check_finite, check_l, omega_of};
use crate::Error;
use elastocap_special::roots::{BrentOptions, try_brent_with_ends};

/// Largest polar number of the compressible relation (its ₀F₁ values are not rescaled).
pub const MAX_L_COMPRESSIBLE: u32 = 200;

fn check_bulk(bulk_r: f64) -> Result<f64, Error> {
    if bulk_r.is_finite() && bulk_r >= 0.0 {
        Ok(bulk_r + 4.0 / 3.0)
    } else {
        Err(Error::InvalidParameter {
            name: "bulk_r",
            value: bulk_r,
            allowed: "finite B/μ ≥ 0",
        })
    }
}

fn check_lc(l: u32) -> Result<(), Error> {
    check_l(l)?;
    if l > MAX_L_COMPRESSIBLE {
        return Err(Error::InvalidParameter {
            name: "l",
            value: f64::from(l),
            allowed: "2 ≤ l ≤ 200 for the compressible sphere",
        });
    }
    Ok(())
}

/// $[{}_0F_1(;b;z_1) - {}_0F_1(;b;z_2)]/(z_1 - z_2)$ without cancellation for small arguments.
fn hyp0f1_divided_difference(b: f64, z1: f64, z2: f64) -> f64 {
    let big = z1.abs().max(z2.abs());
    if big > b + 1.0 && (z1 - z2).abs() > 0.25 * big {
        return (hyp0f1(b, z1) - hyp0f1(b, z2)) / (z1 - z2);
    }
    // Σ_{k≥1} h_k/(k!(b)_k), h_k = (z1^k − z2^k)/(z1 − z2) = z1 h_{k−1} + z2^{k−1}
    let (mut h, mut p2) = (1.0_f64, 1.0_f64);
    let mut c = 1.0 / b; // 1/(k!(b)_k) at k = 1
    let mut s = c * h;
    for k in 2..400 {
        let kf = f64::from(k);
        p2 *= z2;
        h = z1 * h + p2;
        c /= kf * (b + kf - 1.0);
        let t = c * h;
        s += t;
        if t.abs() <= 0.25 * f64::EPSILON * s.abs() && k as f64 > big.sqrt() {
            break;
        }
    }
    s
}

/// The reduced relation of the compressible droplet at $x = \tilde\omega_R^2$: the boundary
/// determinant (module docs) with its trivial factor $x$ removed; entire and real in $x$, equal
/// to $D(x)/(2l+3)$ of [`super::reduced_relation`] as $B/\mu \to \infty$ (Eq. DispersionSphere).
///
/// `bulk_r` $= B/\mu \ge 0$; $2 \le l \le 200$. `Err` where ₀F₁ overflows (large $-x$).
///
/// ```
/// use elastocap_dispersion::sphere::{compressible_relation, reduced_relation};
/// let (l, g, x) = (3, -0.4, 2.0);
/// let c = compressible_relation(l, x, g, 1e12).unwrap();
/// let d = reduced_relation(l, x, g).unwrap() / 9.0;
/// assert!((c - d).abs() < 1e-9 * d.abs());
/// ```
pub fn compressible_relation(
    l: u32,
    omega2: f64,
    gamma_eff: f64,
    bulk_r: f64,
) -> Result<f64, Error> {
    check_lc(l)?;
    check_finite("omega2", omega2)?;
    check_finite("gamma_eff", gamma_eff)?;
    let m = check_bulk(bulk_r)?;
    let v = relation_unchecked(l, omega2, gamma_eff, m);
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::InvalidParameter {
            name: "omega2",
            value: omega2,
            allowed: "|ω̃²| small enough that ₀F₁ stays finite",
        })
    }
}

fn relation_unchecked(l: u32, x: f64, g: f64, m: f64) -> f64 {
    let lf = f64::from(l);
    let (l2, lr) = (lf * (lf + 1.0), (lf - 1.0) * (lf + 2.0));
    let (b, b1) = (lf + 1.5, lf + 2.5);
    let (z1, z2) = (-0.25 * x / m, -0.25 * x);
    let fa = hyp0f1(b, z1);
    let ga = hyp0f1(b, z2);
    // Fb = h j_{l+1}(h) scaled, Gb likewise; here divided by x
    let fbx = hyp0f1(b1, z1) / (m * (2.0 * lf + 3.0));
    let gbx = hyp0f1(b1, z2) / (2.0 * lf + 3.0);
    let gb = gbx * x;
    // (Fa − Ga)/x = (1/4)(1 − 1/m) · divided difference
    let dfx = 0.25 * (1.0 - 1.0 / m) * hyp0f1_divided_difference(b, z1, z2);
    let gp = lf * ga - gb;
    let a11x = -fa + lf * (2.0 * (lf - 1.0) + g * lr) * dfx + (4.0 - g * lr) * fbx + 2.0 * lf * gbx;
    let a21x = 2.0 * (lf - 1.0) * dfx - 2.0 * fbx + ga / (lf + 1.0) - 2.0 * gbx / (lf + 1.0);
    let a12 = 2.0 * l2 * (gp - ga) + g * lr * l2 * ga;
    let a22 = (2.0 * (lf * lf - 1.0) - x) * ga + 2.0 * gb;
    a11x * a22 - a12 * a21x
}

/// The static threshold $\Gamma_c(l, m)$ of the compressible droplet, $m = B/\mu + 4/3$ (closed
/// form in the module docs; tends to [`super::critical_tension`] as $B \to \infty$).
///
/// ```
/// use elastocap_dispersion::sphere::{compressible_critical_tension, critical_tension};
/// // l = 2: −(19m − 24)/(4(5m − 3)); incompressible limit −19/20
/// let m = 2.0 + 4.0 / 3.0;
/// let g = compressible_critical_tension(2, 2.0).unwrap();
/// assert!((g + (19.0 * m - 24.0) / (4.0 * (5.0 * m - 3.0))).abs() < 1e-15);
/// let g = compressible_critical_tension(2, 1e12).unwrap();
/// assert!((g - critical_tension(2).unwrap()).abs() < 1e-11);
/// ```
pub fn compressible_critical_tension(l: u32, bulk_r: f64) -> Result<f64, Error> {
    check_lc(l)?;
    let m = check_bulk(bulk_r)?;
    let x = f64::from(l);
    Ok(
        -2.0 * (2.0 * x * x * m - 2.0 * x * x + 4.0 * x * m - 6.0 * x + 3.0 * m - 4.0)
            / ((x + 2.0) * (2.0 * x * x * m + x * m - 2.0 * x - 2.0)),
    )
}

/// The lowest mode ($s = 1$: the lowest root in $\tilde\omega_R^2$) of polar number $l$ of the
/// compressible droplet at effective tension $\Gamma$ (Eq. SphericalGammaShift2) and $B/\mu$.
///
/// Unstable ($\tilde\omega_R^2 < 0$) exactly when $\Gamma < \Gamma_c(l, m)$
/// ([`compressible_critical_tension`]). The root is bracketed by a march in
/// $\tilde\omega_R$ of step 0.1 (below the spacing of shear resonances) and refined by Brent's
/// method to `opts.tol` (the `form` option is not used here). $2 \le l \le 200$.
///
/// ```
/// use elastocap_dispersion::sphere::{SolveOptions, compressible_mode};
/// // Γ = 0, ν = 0.3 (c_L²/c_T² = 3.5, B/μ = 3.5 − 4/3): Sato–Usami root (mpmath)
/// let m = compressible_mode(2, 0.0, 3.5 - 4.0 / 3.0, &SolveOptions::default()).unwrap();
/// assert!((m.omega.re - 2.646217034871664).abs() < 1e-11, "{}", m.omega.re);
/// ```
pub fn compressible_mode(
    l: u32,
    gamma_eff: f64,
    bulk_r: f64,
    opts: &SolveOptions,
) -> Result<Mode, Error> {
    check_lc(l)?;
    check_finite("gamma_eff", gamma_eff)?;
    let m = check_bulk(bulk_r)?;
    opts.validate()?;
    let f = |x: f64| -> Result<f64, Error> {
        let v = relation_unchecked(l, x, gamma_eff, m);
        if v.is_finite() {
            Ok(v)
        } else {
            Err(Error::NoRoot {
                what: format!("compressible relation overflows at ω̃² = {x:e}"),
            })
        }
    };
    let tol = BrentOptions {
        rel_tol: opts.tol,
        abs_tol: f64::MIN_POSITIVE,
        max_iter: opts.max_iter,
    };
    let f0 = f(0.0)?;
    if f0 == 0.0 {
        return Ok(Mode {
            l,
            s: 1,
            gamma_eff,
            omega2: 0.0,
            omega: omega_of(0.0),
            iterations: 0,
            residual: 0.0,
            branch: (f64::NEG_INFINITY, f64::INFINITY),
        });
    }
    let gc = compressible_critical_tension(l, bulk_r)?;
    let lf = f64::from(l);
    let big_l = lf * (lf - 1.0) * (lf + 2.0);
    let (a, fa, b, fb) = if gamma_eff < gc {
        // unstable: expand downwards from the Rayleigh-like scale until the sign changes
        let mut x = -((gc - gamma_eff) * big_l).max(1e-3);
        let mut fx = f(x)?;
        let mut it = 0;
        while fx.signum() == f0.signum() {
            x *= 2.0;
            fx = f(x)?;
            it += 1;
            if it > 200 {
                return Err(Error::NoRoot {
                    what: "no unstable compressible root below ω̃² = 0".into(),
                });
            }
        }
        (x, fx, 0.0, f0)
    } else {
        let dw = 0.1;
        let (mut w, mut fw) = (0.0_f64, f0);
        loop {
            let w2 = w + dw;
            let f2 = f(w2 * w2)?;
            if f2 == 0.0 || f2.signum() != fw.signum() {
                break (w * w, fw, w2 * w2, f2);
            }
            w = w2;
            fw = f2;
            if w > 50.0 * (lf + 10.0) {
                return Err(Error::NoRoot {
                    what: "no compressible root found below ω̃ = 50(l + 10)".into(),
                });
            }
        }
    };
    let r = try_brent_with_ends(f, (a, fa), (b, fb), tol)?;
    let scale = f0.abs().max(r.fx.abs()).max(f64::MIN_POSITIVE);
    Ok(Mode {
        l,
        s: 1,
        gamma_eff,
        omega2: r.x,
        omega: omega_of(r.x),
        iterations: r.iterations,
        residual: r.fx.abs() / scale,
        branch: (f64::NEG_INFINITY, f64::INFINITY),
    })
}
