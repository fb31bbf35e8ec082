//! The phase diagram of the active half-space in the $(\tilde q_\gamma, \tilde\kappa_\gamma)$ plane
//! (Fig. 2e): unstable, negative group velocity, stable, leaky.
//!
//! The sign of the group velocity of a stable wave is the sign of
//! $B(\tilde q, \tilde\kappa) = \tilde q^{-1} d\tilde\omega^2/d\tilde q = 2W + \tilde q W'(p)\,p_{\tilde q}$,
//! $W = \tilde\omega^2/\tilde q^2$, $p = -\tilde q + \tilde\kappa\tilde q^3$. $B$ increases with
//! $\tilde\kappa$ (checked by a test), so at each $\tilde q$ the negative-group-velocity region is
//! the interval $\tilde\kappa_u(\tilde q) < \tilde\kappa < \tilde\kappa_b(\tilde q)$ between the static
//! curve and the curve $B = 0$.

use elastocap_special::roots::{BrentOptions, try_brent};

use super::{
    Params, check_nonneg, check_positive, critical_point, static_p, unstable_band, w_derivs,
};
use crate::Error;

/// Tolerance of the nested Brent searches of the region boundary (relative, in q̃ and κ̃).
const REGION_TOL: f64 = 1e-14;

fn region_tol() -> BrentOptions {
    BrentOptions::new(REGION_TOL, 0.0)
}

/// $\tilde\kappa_u(\tilde q) = (\tilde q + p_0)/\tilde q^3 = (\tilde q - 2)/\tilde q^3$: the active half-space is
/// unstable at $\tilde q$ iff $\tilde\kappa < \tilde\kappa_u$ (Eq. zeros solved for κ̃). Its maximum over
/// q̃ is the critical point (3, 1/27).
///
/// ```
/// use elastocap_dispersion::planar::unstable_kappa;
/// assert!((unstable_kappa(3.0) - 1.0 / 27.0).abs() < 1e-17);
/// ```
pub fn unstable_kappa(q_gamma: f64) -> f64 {
    (q_gamma + static_p()) / q_gamma.powi(3)
}

/// $\tilde\kappa_c(\tilde q) = (1 + \tilde q)/\tilde q^3$: the active surface wave is leaky (no decaying root)
/// iff $\tilde\kappa \ge \tilde\kappa_c$ (the cutoff condition $p = 1$ solved for κ̃).
///
/// ```
/// use elastocap_dispersion::planar::leaky_kappa;
/// assert_eq!(leaky_kappa(1.0), 2.0);
/// ```
pub fn leaky_kappa(q_gamma: f64) -> f64 {
    (1.0 + q_gamma) / q_gamma.powi(3)
}

/// $B = \tilde q^{-1}\,d\tilde\omega^2/d\tilde q$ and $\partial B/\partial\tilde q$ for the active half-space.
fn b_and_bq(q: f64, kappa: f64) -> Result<(f64, f64), Error> {
    let par = Params {
        tol: 1e-15,
        ..Params::active(kappa)
    };
    let r = par.solve(q)?;
    let (w, wp, wpp) = w_derivs(r.e, r.p);
    let pq = -1.0 + 3.0 * kappa * q * q;
    let pqq = 6.0 * kappa * q;
    let b = 2.0 * w + q * wp * pq;
    let bq = 3.0 * wp * pq + q * wpp * pq * pq + q * wp * pqq;
    Ok((b, bq))
}

fn b_fn(q: f64, kappa: f64) -> Result<f64, Error> {
    Ok(b_and_bq(q, kappa)?.0)
}

/// The upper edge $\tilde\kappa_b(\tilde q)$ of the negative-group-velocity region at `q_gamma`: stable
/// waves at $\tilde q$ have $d\tilde\omega/d\tilde q < 0$ for $\max(0, \tilde\kappa_u) < \tilde\kappa < \tilde\kappa_b$.
/// `None` where no κ̃ ≥ 0 gives negative group velocity (q̃ below the onset or q̃ ≥ 3).
///
/// ```
/// use elastocap_dispersion::planar::{neg_group_velocity_kappa, Params};
/// let kb = neg_group_velocity_kappa(2.5).unwrap().unwrap();
/// // on the curve the group velocity vanishes
/// assert!(Params::active(kb).group_velocity(2.5).unwrap().norm() < 1e-12);
/// ```
pub fn neg_group_velocity_kappa(q_gamma: f64) -> Result<Option<f64>, Error> {
    check_positive("q_gamma", q_gamma)?;
    let lo = unstable_kappa(q_gamma).max(0.0);
    if b_fn(q_gamma, lo)? >= 0.0 {
        return Ok(None);
    }
    // B → 2 at the leaky edge (W → 1, W' → 0); stay just inside it.
    let hi = leaky_kappa(q_gamma) * (1.0 - 1e-9);
    let k = try_brent(|k| b_fn(q_gamma, k), lo, hi, region_tol())?.x;
    Ok(Some(k))
}

/// The interval $[\tilde q_a, \tilde q_b]$ of negative group velocity at fixed `kappa_gamma` (active).
/// For $\tilde\kappa < \tilde\kappa^*$ it ends at the unstable band's lower edge $\tilde q_1$ (where
/// $\tilde\omega \to 0$); for $\tilde\kappa^* \le \tilde\kappa < \tilde\kappa_{\max}$ it lies between the local
/// maximum and minimum of $\tilde\omega(\tilde q)$; `None` above $\tilde\kappa_{\max}$.
///
/// ```
/// use elastocap_dispersion::planar::neg_group_velocity_band;
/// let (qa, qb) = neg_group_velocity_band(0.0).unwrap().unwrap();
/// assert!((qb - 2.0).abs() < 1e-14 && qa > 1.37 && qa < 1.39);
/// ```
pub fn neg_group_velocity_band(kappa_gamma: f64) -> Result<Option<(f64, f64)>, Error> {
    check_nonneg("kappa_gamma", kappa_gamma)?;
    let k = kappa_gamma;
    // B(1, κ̃) > 0 for all κ̃ ≥ 0: q̃ = 1 lies below the onset.
    let q_left = 1.0;
    if let Some((q1, _)) = unstable_band(k)? {
        let qa = try_brent(|q| b_fn(q, k), q_left, q1, region_tol())?.x;
        return Ok(Some((qa, q1)));
    }
    let reg = neg_group_velocity_region()?;
    if k >= reg.kappa_max {
        return Ok(None);
    }
    let qt = reg.q_at_kappa_max;
    let qa = try_brent(|q| b_fn(q, k), q_left, qt, region_tol())?.x;
    let qb = try_brent(|q| b_fn(q, k), qt, critical_point().0, region_tol())?.x;
    Ok(Some((qa, qb)))
}

/// The extent of the negative-group-velocity region of the active half-space (Fig. 2e, grey).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NegGroupVelocityRegion {
    /// The largest κ̃_γ with negative group velocity (the tip of the region).
    pub kappa_max: f64,
    /// The q̃_γ at the tip.
    pub q_at_kappa_max: f64,
    /// The smallest q̃_γ with negative group velocity: its onset, reached as κ̃ → 0.
    pub q_onset: f64,
}

/// The tip and onset of the negative-group-velocity region, computed from $B = 0$ and
/// $\partial_{\tilde q}B = 0$ (the local maximum and minimum of $\tilde\omega(\tilde q)$ merge).
///
/// The paper's caption says "κ̃_γ ≲ 1.5 κ̃* and q̃_γ ≳ 0.8 q̃*"; the true values are
/// κ̃_max = 0.0490035 = 1.3231 κ̃* (at q̃ = 2.05047 = 0.6835 q̃*) and the onset q̃ = 1.37703 = 0.4590 q̃*
/// (reached as κ̃ → 0); see docs/paper-corrections.md.
///
/// ```
/// use elastocap_dispersion::planar::neg_group_velocity_region;
/// let r = neg_group_velocity_region().unwrap();
/// // reference: data/gen-planar-reference.py (mpmath, 40 digits)
/// assert!((r.kappa_max - 0.049_003_485_688_776_07).abs() < 1e-13);
/// assert!((r.q_onset - 1.377_025_197_661_186_2).abs() < 1e-13);
/// ```
pub fn neg_group_velocity_region() -> Result<NegGroupVelocityRegion, Error> {
    let (q_star, _) = critical_point();
    let q_onset = try_brent(|q| b_fn(q, 0.0), 1.0, -static_p(), region_tol())?.x;
    // κ̃_b(q̃) rises from 0 at the onset to its maximum and falls to κ̃* at q̃*; its slope has the sign
    // of −∂B/∂q̃ (∂B/∂κ̃ > 0).
    let slope = |q: f64| -> Result<f64, Error> {
        let k = neg_group_velocity_kappa(q)?.ok_or_else(|| Error::NoRoot {
            what: format!("negative-group-velocity edge at q = {q}"),
        })?;
        Ok(b_and_bq(q, k)?.1)
    };
    let lo = q_onset * (1.0 + 1e-6);
    let hi = q_star * (1.0 - 1e-6);
    let qt = try_brent(slope, lo, hi, BrentOptions::new(1e-13, 0.0))?.x;
    let kappa_max = neg_group_velocity_kappa(qt)?.ok_or_else(|| Error::NoRoot {
        what: "negative-group-velocity tip".into(),
    })?;
    Ok(NegGroupVelocityRegion {
        kappa_max,
        q_at_kappa_max: qt,
        q_onset,
    })
}
