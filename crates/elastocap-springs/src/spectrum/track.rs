//! The spectrum along a continuation sweep: at each accepted λ_m, the lowest non-rigid
//! eigenpairs ([`Spectrum`]) with the polar number of each mode ([`SurfaceBasis`]).

use super::{Eigenpairs, Harmonics, Spectrum, SpectrumOptions, SurfaceBasis};
use crate::Error;
use crate::model::Model;
use crate::sweep::{StepRecord, SweepOptions, sweep};

/// One eigenpair of a relaxed state, labelled by its vector spherical harmonics.
#[derive(Clone, Debug)]
pub struct Mode {
    /// The eigenvalue of the Hessian.
    pub eigenvalue: f64,
    /// ‖Hv − λv‖.
    pub residual: f64,
    /// Share of the unit eigenvector's squared norm on the boundary vertices.
    pub surface_fraction: f64,
    /// Its surface displacement in vector spherical harmonics.
    pub harmonics: Harmonics,
}

/// The labelled lowest modes at one state.
#[derive(Clone, Debug)]
pub struct StateSpectrum {
    /// Modes, eigenvalue ascending.
    pub modes: Vec<Mode>,
    /// Every residual within tolerance.
    pub converged: bool,
    /// The shift s of H + sI.
    pub shift: f64,
    /// Krylov basis size.
    pub basis: usize,
    /// Wall time, seconds (eigenpairs and projection).
    pub seconds: f64,
    /// Largest l of the harmonic fit.
    pub l_max: u32,
}

/// The lowest modes of `model` at the relaxed state `x`, each labelled by l (`l_max` None:
/// [`super::default_l_max`]).
///
/// Errors: as [`Spectrum::compute`] and [`SurfaceBasis::new`].
pub fn modes_at(
    spectrum: &mut Spectrum,
    model: &Model,
    x: &[f64],
    l_max: Option<u32>,
) -> Result<StateSpectrum, Error> {
    let t0 = std::time::Instant::now();
    let e: Eigenpairs = spectrum.compute(model, x)?;
    let basis = SurfaceBasis::new(model, x, l_max)?;
    let surface = &model.topology().vertex_on_surface;
    let mut modes = Vec::with_capacity(e.values.len());
    for ((&eigenvalue, v), &residual) in e.values.iter().zip(&e.vectors).zip(&e.residuals) {
        let surface_fraction = v
            .chunks(3)
            .zip(surface)
            .filter(|(_, s)| **s)
            .map(|(p, _)| p.iter().map(|a| a * a).sum::<f64>())
            .sum();
        modes.push(Mode {
            eigenvalue,
            residual,
            surface_fraction,
            harmonics: basis.project(v)?,
        });
    }
    Ok(StateSpectrum {
        modes,
        converged: e.converged,
        shift: e.shift,
        basis: e.basis,
        seconds: t0.elapsed().as_secs_f64(),
        l_max: basis.l_max(),
    })
}

/// A finished sweep step with the spectrum of its state (`None` for a step that is not a
/// result: not converged or with inverted cells).
#[derive(Clone, Debug)]
pub struct SpectrumStep {
    /// The sweep's record of the step.
    pub record: StepRecord,
    /// The labelled lowest modes.
    pub spectrum: Option<StateSpectrum>,
}

/// [`sweep`] from `x` with the spectrum of every accepted state. `on_step` sees each step as it
/// finishes, with its positions.
///
/// Errors: as [`sweep`], [`Spectrum::new`] and [`modes_at`].
pub fn sweep_with_spectrum(
    model: &mut Model,
    x: &mut [f64],
    opts: &SweepOptions,
    spectrum_opts: SpectrumOptions,
    l_max: Option<u32>,
    mut on_step: impl FnMut(&SpectrumStep, &[f64]) -> Result<(), Error>,
) -> Result<Vec<SpectrumStep>, Error> {
    let mut probe = model.clone();
    let mut spectrum = Spectrum::new(&probe, spectrum_opts)?;
    let mut out = Vec::new();
    sweep(model, x, opts, |rec, xs| {
        let spec = if rec.ok() {
            probe.set_lambda_m(rec.lambda_m)?;
            Some(modes_at(&mut spectrum, &probe, xs, l_max)?)
        } else {
            None
        };
        let step = SpectrumStep {
            record: rec.clone(),
            spectrum: spec,
        };
        on_step(&step, xs)?;
        out.push(step);
        Ok(())
    })?;
    Ok(out)
}

impl StateSpectrum {
    /// The modes whose dominant polar number is `l`, eigenvalue ascending.
    pub fn of_l(&self, l: u32) -> impl Iterator<Item = &Mode> {
        self.modes
            .iter()
            .filter(move |m| m.harmonics.dominant_l == l)
    }

    /// The shape modes of polar number `l`: dominant l, and more of that l in the radial and
    /// spheroidal families than in the toroidal one (the mode shapes of Eq. DispersionSphere;
    /// a toroidal twist does not change the shape).
    pub fn shape_modes_of_l(&self, l: u32) -> impl Iterator<Item = &Mode> {
        self.of_l(l).filter(move |m| {
            let b = &m.harmonics.by_l[l as usize];
            b.radial + b.spheroidal >= b.toroidal
        })
    }

    /// The lowest eigenvalue of a shape mode of polar number `l`, if one was found.
    pub fn lowest_of_l(&self, l: u32) -> Option<f64> {
        self.shape_modes_of_l(l).map(|m| m.eigenvalue).next()
    }

    /// Mean eigenvalue of the `n` lowest shape modes of polar number `l` (e.g. the 2l + 1 of a
    /// cluster split by the mesh's disorder); `None` when fewer were found.
    pub fn mean_of_l(&self, l: u32, n: usize) -> Option<f64> {
        let v: Vec<f64> = self
            .shape_modes_of_l(l)
            .take(n)
            .map(|m| m.eigenvalue)
            .collect();
        (n > 0 && v.len() == n).then(|| v.iter().sum::<f64>() / n as f64)
    }
}

/// Where the eigenvalue of a sweep's states (γ, λ), in the order the sweep visits them, reaches
/// λ = 0 by the line through the point of lowest λ and the one before it (the last two points
/// of the softening, where a fast but continuous change of shape stiffens the branch again
/// before the fold); `None` with fewer than two points up to the minimum, an eigenvalue that
/// does not fall there, or non-finite values.
///
/// ```
/// use elastocap_springs::spectrum::zero_crossing;
/// let z = zero_crossing(&[(0.0, 3.0), (-1.0, 2.0), (-2.0, 1.0), (-3.0, 1.5)]).unwrap();
/// assert!((z + 3.0).abs() < 1e-14);
/// ```
pub fn zero_crossing(points: &[(f64, f64)]) -> Option<f64> {
    let imin = points
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.1.total_cmp(&b.1.1))?
        .0;
    let [.., (g0, l0), (g1, l1)] = &points[..=imin] else {
        return None;
    };
    // The eigenvalue must fall along the sweep; the zero is then ahead of the last point (or
    // between the two, when the last is already negative).
    if !(g1 != g0 && l1 < l0) {
        return None;
    }
    let z = g1 - l1 * (g1 - g0) / (l1 - l0);
    z.is_finite().then_some(z)
}
