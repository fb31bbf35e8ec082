//! The fitted bending modulus κ̃_R (Methods, "Numerical Methods"): "we use the location of the
//! critical point to fit the continuum theory Eq. NonlinearFreeEnergy to this data, with κ̃_R,
//! α̃ as fitting parameters ... κ̃_R = 0.3, α̃ = α̃* via Eq. Location".
//!
//! Two readings, both reported:
//! - [`kappa_r_from_fold`]: the critical point of Eq. Location, γ̃*_R = −(5 + 24κ̃_R)/4, placed
//!   at the snap-through of the α_m = 0.4 sweep, so κ̃_R = (−4γ̃_fold − 5)/24 and α̃ = α̃*(κ̃_R)
//!   = 6(5 − 8κ̃_R)/35;
//! - [`fit_kappa_r`]: least squares of the fitted stretches λ against the continuum minima at
//!   α̃ = α̃*(κ̃_R), over κ̃_R ∈ (0, 5/8] (where α̃* ∈ [0, 1]).

use crate::Error;
use elastocap_shape::{MinimaOptions, MooneyRivlinEllipsoid, critical_point};

/// A fitted κ̃_R with the critical point it implies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KappaFit {
    /// κ̃_R.
    pub kappa_r: f64,
    /// α̃*(κ̃_R) from Eq. Location, `None` when it leaves [0, 1] (κ̃_R > 5/8: no critical point
    /// for a Mooney–Rivlin body).
    pub alpha_star: Option<f64>,
    /// γ̃*_R(κ̃_R) = −(5 + 24κ̃_R)/4.
    pub gamma_star: f64,
    /// RMS of λ_data − λ_theory over the points used (least-squares fit only).
    pub rms: Option<f64>,
    /// Points used.
    pub n_points: usize,
}

/// γ̃*_R(κ̃_R) of Eq. Location.
fn gamma_star(kappa_r: f64) -> f64 {
    -(5.0 + 24.0 * kappa_r) / 4.0
}

/// κ̃_R whose critical point sits at the observed fold γ̃_R (negative): the inverse of
/// Eq. Location's γ̃*_R(κ̃_R), checked against [`elastocap_shape::critical_point`].
///
/// ```
/// let f = elastocap_springs::kappa_fit::kappa_r_from_fold(-3.05).unwrap();
/// assert!((f.kappa_r - 0.3).abs() < 1e-14);
/// assert!((f.alpha_star.unwrap() - 6.0 * (5.0 - 2.4) / 35.0).abs() < 1e-12);
/// ```
pub fn kappa_r_from_fold(gamma_r_fold: f64) -> Result<KappaFit, Error> {
    if !(gamma_r_fold <= -1.25 && gamma_r_fold.is_finite()) {
        return Err(Error::InvalidParameter {
            name: "gamma_r_fold",
            value: gamma_r_fold,
            allowed: "finite gamma_r <= -5/4 (the critical point at kappa_r = 0)",
        });
    }
    let kappa_r = (-4.0 * gamma_r_fold - 5.0) / 24.0;
    let alpha_star = critical_point(kappa_r).ok().map(|(_, a)| a);
    Ok(KappaFit {
        kappa_r,
        alpha_star,
        gamma_star: gamma_star(kappa_r),
        rms: None,
        n_points: 1,
    })
}

/// λ of the continuum local minimum nearest `lambda_data` at (α̃, κ̃_R, γ̃_R): the data follow a
/// branch, so the nearest minimum, not the global one, is its counterpart.
fn nearest_minimum(alpha: f64, kappa_r: f64, gamma_r: f64, lambda_data: f64) -> Option<f64> {
    let body = MooneyRivlinEllipsoid {
        alpha,
        kappa_r,
        gamma_r,
        lambda0: 1.0,
    };
    let opts = MinimaOptions {
        grid: 120,
        tol: 1e-10,
        ..Default::default()
    };
    let rep = body.minima(&opts).ok()?;
    rep.minima
        .iter()
        .map(|m| m.lambda)
        .min_by(|a, b| (a - lambda_data).abs().total_cmp(&(b - lambda_data).abs()))
}

fn rms_at(points: &[(f64, f64)], kappa_r: f64) -> Option<f64> {
    let (_, alpha) = critical_point(kappa_r).ok()?;
    let mut s = 0.0;
    for &(g, l) in points {
        let lt = nearest_minimum(alpha, kappa_r, g, l)?;
        s += (lt - l).powi(2);
    }
    Some((s / points.len() as f64).sqrt())
}

/// Least-squares κ̃_R of the continuum curve λ(γ̃_R) at α̃ = α̃*(κ̃_R) through the points
/// (γ̃_R, λ); a 40-point grid over (0, 5/8] and golden-section refinement of the best cell.
pub fn fit_kappa_r(points: &[(f64, f64)]) -> Result<KappaFit, Error> {
    if points.len() < 2 {
        return Err(Error::InvalidInput {
            what: format!(
                "need at least 2 points (gamma_r, lambda), got {}",
                points.len()
            ),
        });
    }
    if let Some(p) = points
        .iter()
        .find(|p| !(p.0.is_finite() && p.1.is_finite() && p.1 > 0.0))
    {
        return Err(Error::InvalidInput {
            what: format!("point {p:?}: gamma_r must be finite and lambda finite and > 0"),
        });
    }
    let (lo, hi) = (1e-3, 0.625);
    let n = 40;
    let grid: Vec<f64> = (0..=n)
        .map(|k| lo + (hi - lo) * k as f64 / n as f64)
        .collect();
    let vals: Vec<f64> = grid
        .iter()
        .map(|&k| rms_at(points, k).unwrap_or(f64::INFINITY))
        .collect();
    let (best, _) = vals
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .ok_or_else(|| Error::Fit {
            what: "empty grid".into(),
        })?;
    if !vals[best].is_finite() {
        return Err(Error::Fit {
            what: "the continuum theory has no minimum near the data for any kappa_r".into(),
        });
    }
    let (mut a, mut b) = (grid[best.saturating_sub(1)], grid[(best + 1).min(n)]);
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    let f = |k: f64| rms_at(points, k).unwrap_or(f64::INFINITY);
    let (mut c, mut d) = (b - phi * (b - a), a + phi * (b - a));
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..40 {
        if (b - a).abs() < 1e-7 {
            break;
        }
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - phi * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + phi * (b - a);
            fd = f(d);
        }
    }
    let kappa_r = 0.5 * (a + b);
    let rms = f(kappa_r);
    Ok(KappaFit {
        kappa_r,
        alpha_star: critical_point(kappa_r).ok().map(|(_, al)| al),
        gamma_star: gamma_star(kappa_r),
        rms: Some(rms),
        n_points: points.len(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fold_inversion_matches_the_critical_point() {
        for k in [0.0, 0.1, 0.3, 0.6] {
            let (g, a) = critical_point(k).unwrap();
            let f = kappa_r_from_fold(g).unwrap();
            assert!((f.kappa_r - k).abs() < 1e-12, "{k}: {}", f.kappa_r);
            assert!((f.alpha_star.unwrap() - a).abs() < 1e-12);
        }
        // Past κ̃_R = 5/8 the Mooney–Rivlin body has no critical point in α̃ ∈ [0, 1].
        assert!(kappa_r_from_fold(-9.0).unwrap().alpha_star.is_none());
        assert!(kappa_r_from_fold(-1.0).is_err());
        assert!(kappa_r_from_fold(f64::NAN).is_err());
    }

    #[test]
    fn least_squares_recovers_the_kappa_of_synthetic_continuum_data() {
        // Points on the continuum curve at κ̃_R = 0.3, α̃ = α̃*(0.3), sphere and beyond.
        let (_, alpha) = critical_point(0.3).unwrap();
        let pts: Vec<(f64, f64)> = [-2.0, -2.6, -3.2, -3.6, -4.0]
            .iter()
            .map(|&g| {
                let l = nearest_minimum(alpha, 0.3, g, if g < -3.05 { 1.3 } else { 1.0 }).unwrap();
                (g, l)
            })
            .collect();
        let f = fit_kappa_r(&pts).unwrap();
        assert!((f.kappa_r - 0.3).abs() < 1e-4, "{f:?}");
        assert!(f.rms.unwrap() < 1e-6);
        assert!(fit_kappa_r(&pts[..1]).is_err());
    }
}
