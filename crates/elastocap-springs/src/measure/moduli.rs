//! μ and the effective bulk modulus B of the meshed ball from small homogeneous deformations of
//! the boundary with the interior relaxed (non-affine relaxation included), the energy compared
//! with the continuum energy of the same deformation; over several meshes (seeds), with their
//! spread.
//!
//! - μ from a volume-preserving spheroidal stretch diag(λ, λ^{-1/2}, λ^{-1/2}) of the boundary
//!   (the authors' calibration, most likely the paper's "independent measurement of μ for the
//!   meshed sphere", μ ≈ 4): ΔE = μV(λ² + 2/λ − 3)/2, the neo-Hookean energy;
//! - μ from a simple shear x += s z: ΔE = μVs²/2;
//! - the effective bulk modulus K from a dilation (1 + ε)I: ΔE = K V (ΔV/V)²/2.
//!
//! The boundary vertices are pinned at the affine positions (not sliding on the deformed
//! surface), the model is the passive one (λ_m = 1) without bending (κ_m = 0): bulk and surface
//! springs at rest and the volume penalty. Eq. DimensionalAnalysis estimates μ ~ k_m/a³ and
//! B ~ B_m a³ ([`crate::continuum::dimensional_mu`], [`crate::continuum::dimensional_bulk`]);
//! [`affine_bulk_modulus`] is the lattice sum the dilation reduces to without relaxation.

use crate::model::{Conventions, Material, Model};
use crate::solve::{Newton, NewtonOptions};
use crate::{Error, Objective};
use elastocap_mesh::TetMesh;

use super::Spread;

/// One measurement.
#[derive(Clone, Debug, PartialEq)]
pub struct Modulus {
    /// What was applied ("spheroid", "shear", "dilation").
    pub deformation: &'static str,
    /// Its amplitude (λ − 1, s or ε).
    pub strain: f64,
    /// Energy above the rest state after relaxing the interior.
    pub energy: f64,
    /// Energy of the affine deformation without relaxation.
    pub affine_energy: f64,
    /// The modulus this implies (relaxed).
    pub modulus: f64,
    /// The relaxation converged.
    pub converged: bool,
}

/// μ (spheroid and shear) and K (dilation) of the mesh.
#[derive(Clone, Debug, PartialEq)]
pub struct Moduli {
    /// μ from the spheroidal stretch (mean of λ = 1 + ε and 1/(1 + ε)).
    pub mu_spheroid: f64,
    /// μ from simple shear (mean of the three shear planes).
    pub mu_shear: f64,
    /// Effective bulk modulus.
    pub bulk: f64,
    /// Every deformation applied.
    pub runs: Vec<Modulus>,
}

/// Measures μ and K with strain amplitude `strain` (e.g. 0.01) and relaxation tolerance
/// `gradient_tol`.
pub fn measure_moduli(
    mesh: &TetMesh,
    material: Material,
    conventions: Conventions,
    strain: f64,
    gradient_tol: f64,
) -> Result<Moduli, Error> {
    check_small_strain(strain)?;
    let mut probe = AffineProbe::new(mesh, material, conventions, gradient_tol)?;
    let volume = probe.volume;
    let mut run = |f: [[f64; 3]; 3]| probe.deform(f);
    let mut runs = Vec::new();
    let mut mus = Vec::new();
    for l in [1.0 + strain, 1.0 / (1.0 + strain)] {
        let s = 1.0 / l.sqrt();
        let (e, a, c) = run([[l, 0.0, 0.0], [0.0, s, 0.0], [0.0, 0.0, s]])?;
        let w = 0.5 * (l * l + 2.0 / l - 3.0) * volume;
        mus.push(e / w);
        runs.push(Modulus {
            deformation: "spheroid",
            strain: l - 1.0,
            energy: e,
            affine_energy: a,
            modulus: e / w,
            converged: c,
        });
    }
    let mu_spheroid = mus.iter().sum::<f64>() / mus.len() as f64;
    let mut shear = Vec::new();
    for (i, j) in [(0, 2), (1, 0), (2, 1)] {
        let mut f = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        f[i][j] = strain;
        let (e, a, c) = run(f)?;
        let mu = 2.0 * e / (volume * strain * strain);
        shear.push(mu);
        runs.push(Modulus {
            deformation: "shear",
            strain,
            energy: e,
            affine_energy: a,
            modulus: mu,
            converged: c,
        });
    }
    let mu_shear = shear.iter().sum::<f64>() / shear.len() as f64;
    let l = 1.0 + strain;
    let (e, a, c) = run([[l, 0.0, 0.0], [0.0, l, 0.0], [0.0, 0.0, l]])?;
    let dv = l.powi(3) - 1.0;
    let bulk = 2.0 * e / (volume * dv * dv);
    runs.push(Modulus {
        deformation: "dilation",
        strain,
        energy: e,
        affine_energy: a,
        modulus: bulk,
        converged: c,
    });
    Ok(Moduli {
        mu_spheroid,
        mu_shear,
        bulk,
        runs,
    })
}

/// The strain amplitude of a small-deformation calibration: 0 < `strain` < 0.2.
pub(super) fn check_small_strain(strain: f64) -> Result<(), Error> {
    if strain > 0.0 && strain < 0.2 {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name: "strain",
            value: strain,
            allowed: "0 < strain < 0.2 (small deformations)",
        })
    }
}

/// μ and B over several meshes of the same body (e.g. mesh seeds): each measured by
/// [`measure_moduli`], with mean, standard deviation and the per-mesh values.
#[derive(Clone, Debug, PartialEq)]
pub struct SeedModuli {
    /// μ from the spheroidal stretch.
    pub mu_spheroid: Spread,
    /// μ from simple shear.
    pub mu_shear: Spread,
    /// Effective bulk modulus (dilation, interior relaxed).
    pub bulk: Spread,
    /// The affine lattice sum of the bulk modulus ([`affine_bulk_modulus`]) per mesh.
    pub bulk_affine: Spread,
    /// Each mesh's measurement, in the order given.
    pub per_mesh: Vec<Moduli>,
}

impl SeedModuli {
    /// Whether every relaxation of every mesh converged.
    pub fn converged(&self) -> bool {
        self.per_mesh
            .iter()
            .all(|m| m.runs.iter().all(|r| r.converged))
    }
}

/// [`measure_moduli`] on each mesh of `meshes` (one or more; the spread needs two), compared
/// with Eq. DimensionalAnalysis (μ ~ k_m/a³, B ~ B_m a³) by the caller.
///
/// Errors: no mesh ([`Error::InvalidInput`]); anything [`measure_moduli`] rejects.
pub fn measure_moduli_over_meshes(
    meshes: &[TetMesh],
    material: Material,
    conventions: Conventions,
    strain: f64,
    gradient_tol: f64,
) -> Result<SeedModuli, Error> {
    if meshes.is_empty() {
        return Err(Error::InvalidInput {
            what: "no mesh to measure (give at least one; the error bars need two)".into(),
        });
    }
    let mut per_mesh = Vec::with_capacity(meshes.len());
    let mut affine = Vec::with_capacity(meshes.len());
    for mesh in meshes {
        per_mesh.push(measure_moduli(
            mesh,
            material,
            conventions,
            strain,
            gradient_tol,
        )?);
        affine.push(affine_bulk_modulus(mesh, material, conventions)?);
    }
    collect(per_mesh, affine)
}

/// [`measure_moduli_over_meshes`] on the meshes `build(seed)` makes for each seed (e.g.
/// `|s| elastocap_mesh::ball(1.0, 0.3, s)`), one mesh in memory at a time.
///
/// Errors: no seed or a seed listed twice ([`Error::InvalidInput`]); the builder's mesh error;
/// anything [`measure_moduli`] rejects.
pub fn measure_moduli_over_seeds(
    seeds: &[u64],
    mut build: impl FnMut(u64) -> Result<TetMesh, elastocap_mesh::Error>,
    material: Material,
    conventions: Conventions,
    strain: f64,
    gradient_tol: f64,
) -> Result<SeedModuli, Error> {
    super::check_seeds(seeds)?;
    let mut per_mesh = Vec::with_capacity(seeds.len());
    let mut affine = Vec::with_capacity(seeds.len());
    for &seed in seeds {
        let mesh = build(seed)?;
        per_mesh.push(measure_moduli(
            &mesh,
            material,
            conventions,
            strain,
            gradient_tol,
        )?);
        affine.push(affine_bulk_modulus(&mesh, material, conventions)?);
    }
    collect(per_mesh, affine)
}

fn collect(per_mesh: Vec<Moduli>, affine: Vec<f64>) -> Result<SeedModuli, Error> {
    let pick = |f: fn(&Moduli) -> f64| Spread::new(per_mesh.iter().map(f).collect());
    Ok(SeedModuli {
        mu_spheroid: pick(|m| m.mu_spheroid)?,
        mu_shear: pick(|m| m.mu_shear)?,
        bulk: pick(|m| m.bulk)?,
        bulk_affine: Spread::new(affine)?,
        per_mesh,
    })
}

/// The bulk modulus of the affine dilation in the small-strain limit, the lattice sum
/// (2B_m Σ_t V_t² + Σ_springs k/3)/V: every cell's penalty B_m(δV_t)² with δV_t = δ·V_t and
/// every spring's k(3/2)ε² with δ = 3ε, at λ_m = 1 without bending. The relaxed measurement of
/// [`measure_moduli`] can only lie below it; Eq. DimensionalAnalysis's B ~ B_m a³ is its
/// order of magnitude (a regular tetrahedron has V_t = a³/(6√2), so 2B_m⟨V_t⟩ ≈ 0.24 B_m a³).
///
/// Errors: what [`Model::new`] rejects.
pub fn affine_bulk_modulus(
    mesh: &TetMesh,
    material: Material,
    conventions: Conventions,
) -> Result<f64, Error> {
    let passive = Material {
        kappa_m: 0.0,
        ..material
    };
    let model = Model::new(mesh, passive, conventions, 1.0)?;
    let vols = model.cell_volumes(model.rest_positions())?;
    let volume: f64 = vols.iter().sum();
    let penalty = 2.0 * passive.b_m * vols.iter().map(|v| v * v).sum::<f64>();
    let springs = model.spring_constants().iter().sum::<f64>() / 3.0;
    Ok((penalty + springs) / volume)
}

/// The passive model (κ_m = 0, λ_m = 1) of the calibrations, its rest positions, rest energy
/// and rest volume (Σ of the cell volumes).
pub(super) fn passive_at_rest(
    mesh: &TetMesh,
    material: Material,
    conventions: Conventions,
) -> Result<(Model, Vec<f64>, f64, f64), Error> {
    let passive = Material {
        kappa_m: 0.0,
        ..material
    };
    let model = Model::new(mesh, passive, conventions, 1.0)?;
    let rest = model.rest_positions().to_vec();
    let e0 = model.energy(&rest);
    let volume: f64 = model.cell_volumes(&rest)?.iter().sum();
    Ok((model, rest, e0, volume))
}

/// The passive model (κ_m = 0, λ_m = 1) with its boundary pinned: homogeneous deformations F
/// of the boundary with the interior relaxed, energies measured from the rest state. Shared by
/// the small-strain moduli and the finite-stretch fit ([`super::measure_nonlinearity`]).
pub(super) struct AffineProbe {
    pub(super) model: Model,
    rest: Vec<f64>,
    e0: f64,
    /// Σ of the rest cell volumes.
    pub(super) volume: f64,
    newton: Newton,
}

impl AffineProbe {
    pub(super) fn new(
        mesh: &TetMesh,
        material: Material,
        conventions: Conventions,
        gradient_tol: f64,
    ) -> Result<Self, Error> {
        let (model, rest, e0, volume) = passive_at_rest(mesh, material, conventions)?;
        let fixed: Vec<usize> = model
            .topology()
            .boundary_vertices
            .iter()
            .flat_map(|&i| [3 * i, 3 * i + 1, 3 * i + 2])
            .collect();
        let newton = Newton::new(
            &model,
            NewtonOptions {
                gradient_tol,
                fixed,
                lowest_eigenvalue: false,
                ..Default::default()
            },
        )?;
        Ok(AffineProbe {
            model,
            rest,
            e0,
            volume,
            newton,
        })
    }

    /// x = F·x⁰ on every vertex, then the interior relaxed: (relaxed energy, affine energy,
    /// converged), both above the rest state.
    pub(super) fn deform(&mut self, f: [[f64; 3]; 3]) -> Result<(f64, f64, bool), Error> {
        let mut x: Vec<f64> = self
            .rest
            .chunks(3)
            .flat_map(|p| [0, 1, 2].map(|r| f[r][0] * p[0] + f[r][1] * p[1] + f[r][2] * p[2]))
            .collect();
        let affine = self.model.energy(&x) - self.e0;
        let rep = self.newton.minimize(&self.model, &mut x)?;
        Ok((self.model.energy(&x) - self.e0, affine, rep.converged))
    }
}
