//! The cone as a stack of stretched cylinders (Methods, "Feature sharpening": Eqs. Zintermsofz,
//! rhointermsofz, cusp).

use super::{CUSP_EXPONENT, CylinderConvention, stretch_of_x};
use crate::Error;
use elastocap_special::GaussLegendre;

/// Largest quadrature order accepted by the cone integrator.
pub const MAX_ORDER: usize = 512;

/// Quadrature order (nodes per panel) giving Z(z) to ≈ 1e-15 relative for every z: measured max
/// error 2.2e-16 over z/a ∈ [1e-9, 1e12] against the closed form (order 12: 5e-13, order 8: 2e-9;
/// see `cargo xtask bench shape`).
pub const DEFAULT_ORDER: usize = 16;

/// Beyond z = ZETA_FAR·a the stretch is λ = 1 + (2/3)(a/z) + (2/9)(a/z)² + O((a/z)³) and the rest of
/// Z(z) is integrated analytically; the dropped term is ≤ (4/81)·ZETA_FAR⁻²·a/2, i.e. below 1e-17 a.
const ZETA_FAR: f64 = 1e8;

/// Ratio of successive geometric panels of the quadrature in z/a ∈ [1, ZETA_FAR]. The integrand's
/// branch points are at z = ±i a, so each panel [A, 4A] sees them at the same relative distance and
/// converges at the same geometric rate in the order.
const PANEL_RATIO: f64 = 4.0;

/// A solid cone of slope θ (radius ρ = θz at undeformed height z above the tip) under negative
/// surface tension of elastocapillary length l_γ = |γ|/μ, each slice stretched as a cylinder.
///
/// Each slice z → z + dz is a cylinder of radius ρ = θz with the stretch of
/// [`stretch`](super::stretch) at γ/(μρ) = −l_γ/(θz):
///
/// $$\lambda(z) = \Lambda(a/z),\quad \Lambda(s) = \big(s + \sqrt{1+s^2}\big)^{2/3},\quad
///   a = c\,l_\gamma/\theta,$$
///
/// c = 1/4 for the paper's energy and 1/2 for the standard one ([`CylinderConvention`]). The deformed
/// height and radius are
///
/// $$Z(z) = \int_0^z \lambda(z')\,dz',\qquad R(z) = \frac{\theta z}{\sqrt{\lambda(z)}}$$
///
/// (Eqs. Zintermsofz and rhointermsofz of the paper), and near the tip (z ≪ a)
///
/// $$Z \simeq 3(2c)^{2/3}\Big(\frac{l_\gamma}{\theta}\Big)^{2/3} z^{1/3},\quad
///   R \simeq (2c)^{-1/3}\, l_\gamma \Big(\frac{\theta z}{l_\gamma}\Big)^{4/3},\quad
///   Z \simeq 3(2c)^{3/4}\,\theta^{-1} l_\gamma^{3/4} R^{1/4},$$
///
/// the last being Eq. cusp with its prefactor: 3·2^{−3/4} ≈ 1.784 (paper's energy) or 3
/// (standard). The local exponent is d ln Z/d ln R = 1/4 + (15/224)(z/a)² + …, i.e.
/// ≈ 1/4 + (15√2/224)(R/(c l_γ))^{3/2}: the cusp law holds for R ≪ c·l_γ, far from the tip the
/// cone is undeformed (exponent 1).
///
/// `theta` is the slope dρ/dz (tan of the half-angle; the paper's "angle θ" for small θ). All
/// lengths (l_γ, z, R, Z) are in the same, arbitrary, unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cone {
    /// Slope θ = ρ/z of the undeformed cone, > 0.
    pub theta: f64,
    /// Elastocapillary length l_γ = |γ|/μ, ≥ 0 (γ < 0: active, negative surface tension).
    pub l_gamma: f64,
    /// Which cylinder energy the slices minimise.
    pub convention: CylinderConvention,
}

/// One point of the deformed cone profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConePoint {
    /// Undeformed height z above the tip.
    pub z: f64,
    /// Deformed radius R(z) = θz/√λ(z).
    pub radius: f64,
    /// Deformed height Z(z) = ∫₀^z λ dz'.
    pub height: f64,
}

/// A least-squares fit ln Z = p ln R + ln K over a window of deformed radii.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CuspFit {
    /// The fitted exponent p (Eq. cusp: 1/4 as R → 0).
    pub exponent: f64,
    /// The fitted K in Z = K R^p.
    pub prefactor: f64,
    /// C in Z = C θ⁻¹ l_γ^{3/4} R^{1/4} with the exponent fixed at 1/4 (least squares in ln Z);
    /// → 3(2c)^{3/4} as the window shrinks to the tip.
    pub reduced_prefactor: f64,
    /// Largest |ln Z − (p ln R + ln K)| over the samples.
    pub max_residual: f64,
    /// Number of samples, log-spaced in R.
    pub samples: usize,
}

impl Cone {
    /// A cone with the paper's energy convention.
    pub fn new(theta: f64, l_gamma: f64) -> Self {
        Cone {
            theta,
            l_gamma,
            convention: CylinderConvention::Paper,
        }
    }

    /// Checks θ > 0 and l_γ ≥ 0 (finite), and that a = c·l_γ/θ is finite.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming `theta` or `l_gamma`.
    pub fn validate(&self) -> Result<(), Error> {
        if !(self.theta.is_finite() && self.theta > 0.0) {
            return Err(Error::InvalidParameter {
                name: "theta",
                value: self.theta,
                allowed: "finite and > 0",
            });
        }
        if !(self.l_gamma.is_finite() && self.l_gamma >= 0.0) {
            return Err(Error::InvalidParameter {
                name: "l_gamma",
                value: self.l_gamma,
                allowed: "finite and >= 0",
            });
        }
        if !self.tip_length().is_finite() {
            return Err(Error::InvalidParameter {
                name: "theta",
                value: self.theta,
                allowed: "large enough that l_gamma/theta is finite",
            });
        }
        Ok(())
    }

    /// a = c·l_γ/θ: the height below which the slices are thin cylinders (λ ≫ 1).
    ///
    /// ```
    /// assert_eq!(elastocap_shape::Cone::new(0.5, 2.0).tip_length(), 1.0); // c = 1/4
    /// ```
    pub fn tip_length(&self) -> f64 {
        self.convention.tension_factor() * self.l_gamma / self.theta
    }

    /// λ(z) = Λ(a/z), the stretch of the slice at undeformed height z > 0.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for bad cone parameters or z not finite and > 0.
    ///
    /// ```
    /// use elastocap_shape::cylinder::Cone;
    /// let cone = Cone::new(0.5, 1.0);
    /// // ρ = θz = 0.25 = l_γ/4: γ/(4μρ) = −1, λ = (1 + √2)^{2/3}.
    /// let l = cone.stretch(0.5).unwrap();
    /// assert!((l - (1.0 + 2f64.sqrt()).powf(2.0 / 3.0)).abs() < 1e-15);
    /// ```
    pub fn stretch(&self, z: f64) -> Result<f64, Error> {
        self.validate()?;
        if !(z.is_finite() && z > 0.0) {
            return Err(Error::InvalidParameter {
                name: "z",
                value: z,
                allowed: "finite and > 0",
            });
        }
        Ok(self.lambda(z))
    }

    fn lambda(&self, z: f64) -> f64 {
        let a = self.tip_length();
        if a == 0.0 { 1.0 } else { lam_q(z / a) }
    }

    /// R(z) = θz/√λ(z), Eq. rhointermsofz of the paper (exact, not only its scaling); R(0) = 0.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for bad cone parameters or z not finite and ≥ 0.
    ///
    /// ```
    /// use elastocap_shape::cylinder::Cone;
    /// let cone = Cone::new(0.5, 1.0);
    /// let r = cone.deformed_radius(0.5).unwrap();
    /// assert!((r - 0.25 / (1.0 + 2f64.sqrt()).powf(1.0 / 3.0)).abs() < 1e-15);
    /// ```
    pub fn deformed_radius(&self, z: f64) -> Result<f64, Error> {
        self.validate()?;
        check_z(z)?;
        Ok(self.radius_unchecked(z))
    }

    fn radius_unchecked(&self, z: f64) -> f64 {
        if z == 0.0 {
            return 0.0;
        }
        self.theta * z / self.lambda(z).sqrt()
    }

    /// Z(z) = ∫₀^z λ(z') dz', Eq. Zintermsofz of the paper, by Gauss–Legendre quadrature.
    ///
    /// The tip singularity λ ∝ z^{−2/3} is removed by z' = z₁t³ on [0, z₁], z₁ = min(z, a) (the
    /// integrand becomes analytic in t); [a, min(z, 10⁸a)] is cut into geometric panels of ratio 4;
    /// beyond 10⁸a the expansion λ = 1 + (2/3)(a/z) + (2/9)(a/z)² is integrated exactly. `order` is
    /// the number of nodes per panel (the accuracy knob, 1..=512; [`DEFAULT_ORDER`] gives ≈ 1e-15).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for bad cone parameters, z not finite and ≥ 0, or a bad order.
    ///
    /// ```
    /// use elastocap_shape::cylinder::{Cone, DEFAULT_ORDER};
    /// // z = a: Z/a = 4.862108749812532… (closed form, data/gen-cylinder-reference.py).
    /// let cone = Cone::new(0.25, 1.0); // a = l_γ/(4θ) = 1
    /// let z = cone.deformed_height(1.0, DEFAULT_ORDER).unwrap();
    /// assert!((z - 4.862108749812532).abs() < 1e-14);
    /// ```
    pub fn deformed_height(&self, z: f64, order: usize) -> Result<f64, Error> {
        self.validate()?;
        check_z(z)?;
        let rule = rule(order)?;
        Ok(self.height_with(&rule, z))
    }

    fn height_with(&self, rule: &GaussLegendre, z: f64) -> f64 {
        let a = self.tip_length();
        if a == 0.0 || z == 0.0 {
            return z;
        }
        let zeta = z / a;
        let z1 = zeta.min(1.0);
        // ∫₀^{z₁} Λ(1/q) dq with q = z₁t³: the integrand 3z₁t²Λ(1/(z₁t³)) = 3z₁^{1/3}(1 + √(1+z₁²t⁶))^{2/3}.
        let c = 3.0 * z1.cbrt();
        let mut zhat = rule.integrate(
            |t| {
                let q = z1 * t * t * t;
                c * (1.0 + 1f64.hypot(q)).powf(2.0 / 3.0)
            },
            0.0,
            1.0,
        );
        if zeta <= 1.0 {
            return a * zhat;
        }
        let far = zeta.min(ZETA_FAR);
        let mut lo = 1.0;
        while lo < far {
            let hi = (lo * PANEL_RATIO).min(far);
            zhat += rule.integrate(lam_q, lo, hi);
            lo = hi;
        }
        if zeta <= ZETA_FAR {
            return a * zhat;
        }
        // Far field: Z = z + a[Ẑ(ζ_f) − ζ_f + (2/3) ln(ζ/ζ_f) + (2/9)(1/ζ_f − 1/ζ)].
        let log_ratio = z.ln() - a.ln() - ZETA_FAR.ln();
        let excess =
            zhat - ZETA_FAR + (2.0 / 3.0) * log_ratio + (2.0 / 9.0) * (1.0 / ZETA_FAR - 1.0 / zeta);
        z + a * excess
    }

    /// The profile (z, R(z), Z(z)) at the given undeformed heights.
    ///
    /// # Errors
    /// As [`deformed_height`](Self::deformed_height), for the first bad z.
    ///
    /// ```
    /// use elastocap_shape::cylinder::{Cone, DEFAULT_ORDER};
    /// let cone = Cone::new(0.25, 1.0); // a = 1
    /// let p = cone.profile(&[0.0, 10.0], DEFAULT_ORDER).unwrap();
    /// assert_eq!((p[0].radius, p[0].height), (0.0, 0.0));
    /// assert!((p[1].height - 15.55434081066682).abs() < 1e-13); // Z/a at z/a = 10 (mpmath)
    /// ```
    pub fn profile(&self, z: &[f64], order: usize) -> Result<Vec<ConePoint>, Error> {
        self.validate()?;
        let rule = rule(order)?;
        z.iter()
            .map(|&z| {
                check_z(z)?;
                Ok(ConePoint {
                    z,
                    radius: self.radius_unchecked(z),
                    height: self.height_with(&rule, z),
                })
            })
            .collect()
    }

    /// The undeformed height z whose slice has deformed radius R (inverse of R(z), which increases
    /// monotonically), by Newton's method in ln z (globally convergent: ln R is concave in ln z).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for bad cone parameters or R not finite and ≥ 0;
    /// [`Error::NotConverged`] if Newton fails (not observed).
    ///
    /// ```
    /// use elastocap_shape::cylinder::Cone;
    /// let cone = Cone::new(0.3, 2.0);
    /// let z = cone.height_at_radius(1e-3).unwrap();
    /// assert!((cone.deformed_radius(z).unwrap() / 1e-3 - 1.0).abs() < 1e-14);
    /// ```
    pub fn height_at_radius(&self, r: f64) -> Result<f64, Error> {
        self.validate()?;
        if !(r.is_finite() && r >= 0.0) {
            return Err(Error::InvalidParameter {
                name: "r",
                value: r,
                allowed: "finite and >= 0",
            });
        }
        let a = self.tip_length();
        if a == 0.0 || r == 0.0 {
            return Ok(r / self.theta);
        }
        // R̂ = R/(θa) as a function of ζ = z/a: ln R̂ = ln ζ − ½ ln Λ(1/ζ), d ln R̂/d ln ζ = 1 + 1/(3√(1+ζ²)).
        let target = r.ln() - self.theta.ln() - a.ln();
        let rhat_target = target.exp();
        let mut u = if rhat_target < 1.0 {
            0.75 * (target + 2f64.ln() / 3.0)
        } else {
            target
        };
        let mut residual = f64::INFINITY;
        for _ in 0..100 {
            let zeta = u.exp();
            let f = u - 0.5 * lam_q(zeta).ln() - target;
            let df = 1.0 + 1.0 / (3.0 * 1f64.hypot(zeta));
            let du = f / df;
            u -= du;
            residual = f.abs();
            if du.abs() <= 4.0 * f64::EPSILON * u.abs().max(1.0) {
                return Ok(a * u.exp());
            }
        }
        Err(Error::NotConverged {
            iterations: 100,
            residual,
        })
    }

    /// The local cusp exponent d ln Z/d ln R = (zλ/Z)/(1 + 1/(3√(1 + (z/a)²))) at height z > 0;
    /// 1/4 at the tip (Eq. cusp), 1 far from it.
    ///
    /// # Errors
    /// As [`deformed_height`](Self::deformed_height); z must be > 0.
    ///
    /// ```
    /// use elastocap_shape::cylinder::{Cone, DEFAULT_ORDER};
    /// let cone = Cone::new(0.25, 1.0); // a = 1
    /// // At z = a: 0.29953341691736958… (closed form, data/gen-cylinder-reference.py).
    /// let p = cone.local_exponent(1.0, DEFAULT_ORDER).unwrap();
    /// assert!((p - 0.2995334169173696).abs() < 1e-14);
    /// ```
    pub fn local_exponent(&self, z: f64, order: usize) -> Result<f64, Error> {
        self.validate()?;
        if !(z.is_finite() && z > 0.0) {
            return Err(Error::InvalidParameter {
                name: "z",
                value: z,
                allowed: "finite and > 0",
            });
        }
        let rule = rule(order)?;
        let a = self.tip_length();
        if a == 0.0 {
            return Ok(1.0);
        }
        let big_z = self.height_with(&rule, z);
        Ok(z * self.lambda(z) / big_z / (1.0 + 1.0 / (3.0 * 1f64.hypot(z / a))))
    }

    /// Least-squares fit of ln Z = p ln R + ln K over `samples` radii log-spaced in [r_min, r_max].
    ///
    /// For a window R ≤ r_max ≪ c·l_γ the fitted p exceeds 1/4 by at most
    /// [`cusp_exponent_bias`](Self::cusp_exponent_bias)(r_max) (the local exponent grows
    /// monotonically with R). l_γ = 0 gives p = 1 (the undeformed cone).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for bad cone parameters, 0 < r_min < r_max finite violated,
    /// samples < 3, or a bad order.
    ///
    /// ```
    /// use elastocap_shape::cylinder::{Cone, DEFAULT_ORDER};
    /// let fit = Cone::new(0.1, 1.0).fit_cusp(1e-8, 1e-4, 20, DEFAULT_ORDER).unwrap();
    /// assert!((fit.exponent - 0.25).abs() < 1e-6); // Eq. cusp
    /// assert!((fit.reduced_prefactor - 3.0 * 2f64.powf(-0.75)).abs() < 1e-5);
    /// ```
    pub fn fit_cusp(
        &self,
        r_min: f64,
        r_max: f64,
        samples: usize,
        order: usize,
    ) -> Result<CuspFit, Error> {
        self.validate()?;
        if !(r_min.is_finite() && r_min > 0.0) {
            return Err(Error::InvalidParameter {
                name: "r_min",
                value: r_min,
                allowed: "finite and > 0",
            });
        }
        if !(r_max.is_finite() && r_max > r_min) {
            return Err(Error::InvalidParameter {
                name: "r_max",
                value: r_max,
                allowed: "finite and > r_min",
            });
        }
        if samples < 3 {
            return Err(Error::InvalidParameter {
                name: "samples",
                value: samples as f64,
                allowed: ">= 3",
            });
        }
        let rule = rule(order)?;
        let (lo, hi) = (r_min.ln(), r_max.ln());
        let mut xs = Vec::with_capacity(samples);
        let mut ys = Vec::with_capacity(samples);
        for i in 0..samples {
            let x = lo + (hi - lo) * i as f64 / (samples - 1) as f64;
            let z = self.height_at_radius(x.exp())?;
            // Use the radius actually reached (equal to e^x to ~ulp) so x and y belong together.
            xs.push(self.radius_unchecked(z).ln());
            ys.push(self.height_with(&rule, z).ln());
        }
        let n = samples as f64;
        let mx = xs.iter().sum::<f64>() / n;
        let my = ys.iter().sum::<f64>() / n;
        let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
        let sxx: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
        let p = sxy / sxx;
        let ln_k = my - p * mx;
        let max_residual = xs
            .iter()
            .zip(&ys)
            .map(|(x, y)| (y - p * x - ln_k).abs())
            .fold(0.0, f64::max);
        let ln_c_quarter = my - CUSP_EXPONENT * mx;
        let reduced = (ln_c_quarter + self.theta.ln() - 0.75 * self.l_gamma.ln()).exp();
        Ok(CuspFit {
            exponent: p,
            prefactor: ln_k.exp(),
            reduced_prefactor: reduced,
            max_residual,
            samples,
        })
    }

    /// Leading-order excess of the local cusp exponent over 1/4 at deformed radius R:
    /// (15√2/224)·(R/(c·l_γ))^{3/2} (from the expansion in (z/a)² given in the type's docs).
    ///
    /// ```
    /// use elastocap_shape::cylinder::Cone;
    /// let cone = Cone::new(0.3, 4.0); // c·l_γ = 1
    /// assert!((cone.cusp_exponent_bias(1e-2) - 15.0 * 2f64.sqrt() / 224.0 * 1e-3).abs() < 1e-17);
    /// ```
    pub fn cusp_exponent_bias(&self, r: f64) -> f64 {
        15.0 * 2f64.sqrt() / 224.0
            * (r / (self.convention.tension_factor() * self.l_gamma)).powf(1.5)
    }

    /// The exact tip law's prefactor K in Z ≃ K R^{1/4}: K = 3(2c)^{3/4} θ⁻¹ l_γ^{3/4} (Eq. cusp).
    ///
    /// ```
    /// use elastocap_shape::cylinder::Cone;
    /// let k = Cone::new(0.5, 16.0).cusp_prefactor(); // 3·2^{-3/4}·8/0.5
    /// assert!((k - 3.0 * 2f64.powf(-0.75) * 16.0).abs() < 1e-13);
    /// ```
    pub fn cusp_prefactor(&self) -> f64 {
        self.convention.cusp_reduced_prefactor() * self.l_gamma.powf(0.75) / self.theta
    }
}

impl CylinderConvention {
    /// C = 3(2c)^{3/4} in Z ≃ C θ⁻¹ l_γ^{3/4} R^{1/4} (Eq. cusp with its prefactor): 3·2^{−3/4} for
    /// the paper's energy, 3 for the standard one.
    ///
    /// ```
    /// use elastocap_shape::CylinderConvention;
    /// assert_eq!(CylinderConvention::NeoHookean.cusp_reduced_prefactor(), 3.0);
    /// ```
    pub fn cusp_reduced_prefactor(self) -> f64 {
        3.0 * (2.0 * self.tension_factor()).powf(0.75)
    }
}

fn check_z(z: f64) -> Result<(), Error> {
    if z.is_finite() && z >= 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name: "z",
            value: z,
            allowed: "finite and >= 0",
        })
    }
}

fn rule(order: usize) -> Result<GaussLegendre, Error> {
    if !(1..=MAX_ORDER).contains(&order) {
        return Err(Error::InvalidParameter {
            name: "order",
            value: order as f64,
            allowed: "1..=512",
        });
    }
    // Order validated above; what the rule can still report keeps its structure (`From`).
    Ok(GaussLegendre::new(order)?)
}

/// Λ(1/q) = (1/q + √(1 + 1/q²))^{2/3}, the stretch at z = q·a, for q ≥ 0.
fn lam_q(q: f64) -> f64 {
    if q < 1e-300 {
        // 1/q would overflow; Λ(s) = (2s)^{2/3}(1 + O(s⁻²)).
        2f64.powf(2.0 / 3.0) * q.powf(-2.0 / 3.0)
    } else {
        stretch_of_x(-1.0 / q)
    }
}
