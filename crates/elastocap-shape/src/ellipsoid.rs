//! The uniaxial ellipsoid: area, bending energy and total effective energy $\tilde F(\lambda)$.
//!
//! # Model
//! A body of volume $4\pi R^3/3$ whose stress-free shape is a uniaxial ellipsoid of stretch
//! $\lambda_0$ (radii $R\lambda_0^{-1/2}, R\lambda_0^{-1/2}, R\lambda_0$; $\lambda_0 = 1$ is the
//! sphere) is stretched homogeneously by $\lambda$ along the same axis. Its current shape is the
//! ellipsoid of stretch $\Lambda = \lambda_0\lambda$. Elasticity is measured from the stress-free
//! state, so it depends on $\lambda$; area and bending are properties of the current shape, so
//! they depend on $\Lambda$:
//! $$\tilde F(\lambda) = \frac{F}{\mu R^3} = \frac{4\pi}{3} W(\lambda) + \tilde\gamma_R\,
//! \tilde A(\lambda_0\lambda) + \tilde\kappa_R\,\tilde F_\mathrm{bend}(\lambda_0\lambda),$$
//! with $W$ the strain-energy density over $\mu$ (Eq. Fel; the $4\pi/3$ volume factor is the
//! Methods normalisation, which the main-text $\tilde F_\mathrm{NH}$, $\tilde F_\mathrm{MR}$ omit),
//! $\tilde A$ from Eq. AEllipsoid and $\tilde F_\mathrm{bend}$ from Eq. Fbend of the paper.

use crate::Error;
use crate::material::{Gent, MooneyRivlin, StrainEnergy, UniaxialStretch, check_range};
use crate::tps::{Scalar, Tps};
use std::f64::consts::PI;

use elastocap_special as sp;

/// Area $\tilde A = A/R^2$ of the uniaxial ellipsoid of stretch $\Lambda$ (Eq. AEllipsoid):
/// $$\tilde A(\Lambda) = \frac{2\pi}{\Lambda}\left[1 + \Lambda^{3/2}\,\frac{\arcsin e}{e}\right],
/// \quad e^2 = 1 - \Lambda^{-3}.$$
///
/// For $\Lambda < 1$ ($e^2 < 0$) the ratio is the analytic continuation
/// $\operatorname{arsinh}\sqrt{-e^2}/\sqrt{-e^2}$, and at $\Lambda = 1$ it is 1; both come from
/// `elastocap_special::asin_sqrt_ratio`, and $e^2$ is formed as $-\mathrm{expm1}(-3\ln\Lambda)$
/// so no cancellation is lost. Valid for $10^{-3} \le \Lambda \le 10^3$ (and well beyond).
///
/// ```
/// use elastocap_shape::ellipsoid_area;
/// assert!((ellipsoid_area(1.0_f64) - 4.0 * std::f64::consts::PI).abs() < 1e-14);
/// ```
pub fn ellipsoid_area<T: Scalar>(stretch: T) -> T {
    let e2 = -stretch.powf_m1(-3.0);
    let mut g = e2.map(sp::asin_sqrt_ratio, sp::asin_sqrt_ratio_taylor);
    let s = e2.value();
    if s > 0.5 {
        // For a long worm 1 − e² = Λ⁻³ is known exactly here but not from the rounded e², which
        // would cost √(1/(1 − e²)) ulp (3e-13 at Λ = 10³): arcsin e = atan2(e, Λ^{-3/2}).
        let e = s.sqrt();
        g = g.with_value(e.atan2(stretch.value().powf(-1.5)) / e);
    }
    (stretch.powf(1.5) * g + 1.0) * (2.0 * PI) / stretch
}

/// Helfrich bending energy over $\kappa$ of the uniaxial ellipsoid of stretch $\Lambda$ with
/// $c_0 = 0$ (Eq. Fbend):
/// $$\frac{F_\mathrm{bend}}{\kappa} = \frac{2\pi}{3}\left(\frac{2}{\Lambda^3} + 3\Lambda^3\,
/// \frac{\operatorname{artanh}\sqrt{1-\Lambda^3}}{\sqrt{1-\Lambda^3}} + 7\right).$$
///
/// For $\Lambda > 1$ the ratio is continued to $\arctan\sqrt{\Lambda^3-1}/\sqrt{\Lambda^3-1}$,
/// and at $\Lambda = 1$ it is 1 (`elastocap_special::atanh_sqrt_ratio`). The sphere gives $8\pi$.
///
/// ```
/// use elastocap_shape::ellipsoid_bending;
/// assert!((ellipsoid_bending(1.0_f64) - 8.0 * std::f64::consts::PI).abs() < 1e-13);
/// ```
pub fn ellipsoid_bending<T: Scalar>(stretch: T) -> T {
    let s = -stretch.powf_m1(3.0);
    let mut h = s.map(sp::atanh_sqrt_ratio, sp::atanh_sqrt_ratio_taylor);
    let sv = s.value();
    if stretch.value() < 0.1 {
        // A flat pancake (Λ³ < 10⁻³): 1 − s = Λ³ is known exactly here but not from the rounded
        // s, which reaches 1 (artanh 1 = ∞) once Λ³ < ε: artanh u = ln(1 + u) − ½ ln Λ³, u = √s.
        let u = sv.sqrt();
        h = h.with_value((u.ln_1p() - 1.5 * stretch.value().ln()) / u);
    }
    (stretch.powf(-3.0) * 2.0 + stretch.powf(3.0) * h * 3.0 + 7.0) * (2.0 * PI / 3.0)
}

/// An active elastocapillary body of material `M`, stretched uniaxially (see the module docs).
///
/// The energy is $\tilde F = F/(\mu R^3)$; `gamma_r` $= \tilde\gamma_R = \gamma/(\mu R)$ (negative
/// for active, tensile-to-compressive surfaces), `kappa_r` $= \tilde\kappa_R = \kappa/(\mu R^3)$,
/// `lambda0` the stress-free stretch $\lambda_0$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipsoid<M> {
    /// The strain-energy model.
    pub material: M,
    /// $\tilde\kappa_R \ge 0$.
    pub kappa_r: f64,
    /// $\tilde\gamma_R$ (any finite sign).
    pub gamma_r: f64,
    /// $\lambda_0 > 0$.
    pub lambda0: f64,
}

/// Landau coefficients of $\tilde F$ about $\lambda = 1$ in the convention of
/// Eq. LandauFreeEnergy: $\tilde F - \tilde F(1) = r\epsilon^2 - w\epsilon^3 + u\epsilon^4 -
/// h\epsilon + O(\epsilon^5)$, $\epsilon = \lambda - 1$.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Landau {
    /// $r = A_2$.
    pub r: f64,
    /// $w = -A_3$.
    pub w: f64,
    /// $u = A_4$.
    pub u: f64,
    /// $h = -A_1$ (zero for $\lambda_0 = 1$).
    pub h: f64,
}

/// The allowed stress-free stretch λ₀: the energy at λ from 10⁻³ to 10³ is finite over it (at
/// λ₀ = 10⁻¹⁵⁰ the ellipsoid's Λ⁻³ overflows and the energy was NaN).
pub const LAMBDA0_RANGE: (f64, f64) = (1e-6, 1e6);

impl<M: StrainEnergy> Ellipsoid<M> {
    /// Checks all parameters: `kappa_r` $\ge 0$, `gamma_r` finite, `lambda0` in
    /// [`LAMBDA0_RANGE`], and the material's own.
    pub fn validate(&self) -> Result<(), Error> {
        check_range(
            "kappa_r",
            self.kappa_r,
            0.0,
            f64::MAX,
            "0 <= kappa_r < infinity",
        )?;
        check_range(
            "gamma_r",
            self.gamma_r,
            f64::MIN,
            f64::MAX,
            "finite gamma_r",
        )?;
        check_range(
            "lambda0",
            self.lambda0,
            LAMBDA0_RANGE.0,
            LAMBDA0_RANGE.1,
            "1e-6 <= lambda0 <= 1e6 (beyond, the shape functions leave double precision)",
        )?;
        self.material.validate()
    }

    /// The two parts of $\tilde F = P(\lambda) + \tilde\gamma_R S(\lambda)$: the
    /// $\tilde\gamma_R$-independent part $P$ (elastic and bending) and the area $S =
    /// \tilde A(\lambda_0\lambda)$. The energy is linear in $\tilde\gamma_R$, which the phase
    /// diagrams and line tracers exploit.
    pub fn parts<T: Scalar>(&self, lambda: T) -> (T, T) {
        let el = self.material.density(&UniaxialStretch::new(lambda)) * (4.0 * PI / 3.0);
        let shape = lambda * self.lambda0;
        let area = ellipsoid_area(shape);
        let p = if self.kappa_r == 0.0 {
            el
        } else {
            el + ellipsoid_bending(shape) * self.kappa_r
        };
        (p, area)
    }

    /// $\tilde F$ in any [`Scalar`]: `f64` for values, [`Tps`] for derivatives.
    pub fn energy_t<T: Scalar>(&self, lambda: T) -> T {
        let (p, s) = self.parts(lambda);
        p + s * self.gamma_r
    }

    /// $\tilde F(\lambda) = F/(\mu R^3)$ (module docs; Eqs. Fel, AEllipsoid, Fbend).
    ///
    /// NaN for $\lambda \le 0$ or NaN, $+\infty$ outside the material's domain (Gent's
    /// extensibility limit). Parameters are not validated here (see [`Self::validate`]).
    ///
    /// ```
    /// use elastocap_shape::MooneyRivlinEllipsoid;
    /// // The sphere: (4π/3)(3/2) + γ̃ 4π + κ̃ 8π.
    /// let e = MooneyRivlinEllipsoid { alpha: 0.4, kappa_r: 0.3, gamma_r: -2.0, lambda0: 1.0 };
    /// let pi = std::f64::consts::PI;
    /// assert!((e.energy(1.0) - (2.0 * pi - 8.0 * pi + 2.4 * pi)).abs() < 1e-13);
    /// ```
    pub fn energy(&self, lambda: f64) -> f64 {
        if lambda.is_nan() || lambda <= 0.0 {
            return f64::NAN;
        }
        self.energy_t(lambda)
    }

    /// The first `N` Taylor coefficients of $\tilde F$ in $\epsilon$ about `lambda`:
    /// $\tilde F(\lambda + \epsilon) = \sum_k c_k \epsilon^k$, exact to rounding.
    ///
    /// At $\lambda = 1$ these are Eq. EllipsoidTaylor's $A_k$.
    ///
    /// ```
    /// use elastocap_shape::MooneyRivlinEllipsoid;
    /// let e = MooneyRivlinEllipsoid { alpha: 0.0, kappa_r: 0.0, gamma_r: 0.0, lambda0: 1.0 };
    /// let c = e.taylor::<3>(1.0);
    /// assert!((c[2] - 2.0 * std::f64::consts::PI).abs() < 1e-13); // A₂ = 2π/5·5
    /// ```
    pub fn taylor<const N: usize>(&self, lambda: f64) -> [f64; N] {
        self.energy_t(Tps::<N>::variable(lambda)).c
    }

    /// $[\tilde F, \tilde F', \tilde F'', \tilde F''']$ at `lambda` (exact derivatives in $\lambda$).
    pub fn derivatives(&self, lambda: f64) -> [f64; 4] {
        let c = self.taylor::<4>(lambda);
        [c[0], c[1], 2.0 * c[2], 6.0 * c[3]]
    }

    /// The Landau coefficients $r, w, u, h$ of Eq. LandauFreeEnergy for these parameters.
    ///
    /// ```
    /// use elastocap_shape::MooneyRivlinEllipsoid;
    /// let pi = std::f64::consts::PI;
    /// let l = MooneyRivlinEllipsoid { alpha: 0.5, kappa_r: 0.1, gamma_r: -1.0, lambda0: 1.0 }.landau();
    /// // r = A₂ = (2π/5)(4γ̃ + 24κ̃ + 5), w = −A₃ = (4π/105)(35α̃ + 52γ̃ + 360κ̃ + 35)
    /// assert!((l.r - 2.0 * pi / 5.0 * (-4.0 + 2.4 + 5.0)).abs() < 1e-12);
    /// assert!((l.w - 4.0 * pi / 105.0 * (17.5 - 52.0 + 36.0 + 35.0)).abs() < 1e-12);
    /// assert!(l.h.abs() < 1e-13); // no linear term for the sphere
    /// ```
    pub fn landau(&self) -> Landau {
        let c = self.taylor::<5>(1.0);
        Landau {
            r: c[2],
            w: -c[3],
            u: c[4],
            h: -c[1],
        }
    }
}

/// The Mooney–Rivlin ellipsoid of Eq. NonlinearFreeEnergy (Methods normalisation):
/// $$\tilde F = \frac{4\pi}{3}\left[\frac{1-\tilde\alpha}{2}\left(\frac{2}{\lambda}+\lambda^2\right)
/// + \frac{\tilde\alpha}{2}\left(\frac{1}{\lambda^2}+2\lambda\right)\right]
/// + \tilde\gamma_R \tilde A(\lambda_0\lambda) + \tilde\kappa_R\tilde F_\mathrm{bend}(\lambda_0\lambda).$$
///
/// `alpha` $= \tilde\alpha \in [0, 1]$, `kappa_r` $\ge 0$, `gamma_r` finite, `lambda0` $> 0$.
///
/// ```
/// use elastocap_shape::MooneyRivlinEllipsoid;
/// let e = MooneyRivlinEllipsoid { alpha: 0.3, ..Default::default() };
/// assert_eq!(e.local_minima().unwrap().len(), 1); // passive: the sphere only
/// assert!((e.local_minima().unwrap()[0] - 1.0).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MooneyRivlinEllipsoid {
    /// $\tilde\alpha \in [0, 1]$.
    pub alpha: f64,
    /// $\tilde\kappa_R \ge 0$.
    pub kappa_r: f64,
    /// $\tilde\gamma_R$.
    pub gamma_r: f64,
    /// $\lambda_0 > 0$.
    pub lambda0: f64,
}

/// The Gent ellipsoid: [`MooneyRivlinEllipsoid`] with the Gent energy density (Eq. Gent).
///
/// `beta` $= \beta \ge 0$; energy $+\infty$ where $\beta(I_1 - 3) \ge 1$.
///
/// ```
/// use elastocap_shape::GentEllipsoid;
/// let e = GentEllipsoid { beta: 0.5, ..Default::default() };
/// assert_eq!(e.energy(20.0), f64::INFINITY);
/// assert!(e.energy(-1.0).is_nan());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GentEllipsoid {
    /// $\beta \ge 0$.
    pub beta: f64,
    /// $\tilde\kappa_R \ge 0$.
    pub kappa_r: f64,
    /// $\tilde\gamma_R$.
    pub gamma_r: f64,
    /// $\lambda_0 > 0$.
    pub lambda0: f64,
}

impl Default for MooneyRivlinEllipsoid {
    fn default() -> Self {
        MooneyRivlinEllipsoid {
            alpha: 0.0,
            kappa_r: 0.0,
            gamma_r: 0.0,
            lambda0: 1.0,
        }
    }
}

impl Default for GentEllipsoid {
    fn default() -> Self {
        GentEllipsoid {
            beta: 0.0,
            kappa_r: 0.0,
            gamma_r: 0.0,
            lambda0: 1.0,
        }
    }
}

macro_rules! delegate {
    ($t:ty, $m:ty, $field:ident, $ctor:expr) => {
        impl $t {
            /// The same body as a generic [`Ellipsoid`].
            pub fn ellipsoid(&self) -> Ellipsoid<$m> {
                Ellipsoid {
                    material: $ctor(self.$field),
                    kappa_r: self.kappa_r,
                    gamma_r: self.gamma_r,
                    lambda0: self.lambda0,
                }
            }
            /// See [`Ellipsoid::validate`].
            pub fn validate(&self) -> Result<(), Error> {
                self.ellipsoid().validate()
            }
            /// $\tilde F(\lambda)$; see [`Ellipsoid::energy`].
            pub fn energy(&self, lambda: f64) -> f64 {
                self.ellipsoid().energy(lambda)
            }
            /// See [`Ellipsoid::taylor`].
            pub fn taylor<const N: usize>(&self, lambda: f64) -> [f64; N] {
                self.ellipsoid().taylor::<N>(lambda)
            }
            /// See [`Ellipsoid::derivatives`].
            pub fn derivatives(&self, lambda: f64) -> [f64; 4] {
                self.ellipsoid().derivatives(lambda)
            }
            /// See [`Ellipsoid::landau`].
            pub fn landau(&self) -> Landau {
                self.ellipsoid().landau()
            }
        }
    };
}

delegate!(MooneyRivlinEllipsoid, MooneyRivlin, alpha, |alpha| {
    MooneyRivlin { alpha }
});
delegate!(GentEllipsoid, Gent, beta, |beta| Gent { beta });

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_values() {
        let e = MooneyRivlinEllipsoid::default();
        assert!((e.energy(1.0) - 2.0 * PI).abs() < 1e-14);
        assert!((ellipsoid_area(1.0) - 4.0 * PI).abs() < 1e-14);
    }

    #[test]
    fn invalid_inputs() {
        let bad = [
            MooneyRivlinEllipsoid {
                alpha: -0.1,
                ..Default::default()
            },
            MooneyRivlinEllipsoid {
                kappa_r: -1.0,
                ..Default::default()
            },
            MooneyRivlinEllipsoid {
                lambda0: 0.0,
                ..Default::default()
            },
            MooneyRivlinEllipsoid {
                gamma_r: f64::NAN,
                ..Default::default()
            },
        ];
        let names = ["alpha", "kappa_r", "lambda0", "gamma_r"];
        for (b, n) in bad.iter().zip(names) {
            match b.local_minima() {
                Err(Error::InvalidParameter { name, .. }) => assert_eq!(name, n),
                other => panic!("{n}: {other:?}"),
            }
        }
        let g = GentEllipsoid {
            beta: -0.5,
            ..Default::default()
        };
        assert!(matches!(
            g.validate(),
            Err(Error::InvalidParameter { name: "beta", .. })
        ));
    }
}
