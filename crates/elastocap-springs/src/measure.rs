//! Continuum moduli of the meshed ball, measured on the mesh itself: homogeneous deformations of
//! the boundary with the interior relaxed (non-affine relaxation included), the energy compared
//! with the continuum energy of the same deformation.
//!
//! - μ from a volume-preserving spheroidal stretch diag(λ, λ^{-1/2}, λ^{-1/2}) of the boundary
//!   (the authors' calibration, most likely the paper's "independent measurement of μ for the
//!   meshed sphere", μ ≈ 4): ΔE = μV(λ² + 2/λ − 3)/2, the neo-Hookean energy;
//! - μ from a simple shear x += s z: ΔE = μVs²/2;
//! - the effective bulk modulus K from a dilation (1 + ε)I: ΔE = K V (ΔV/V)²/2.
//!
//! The boundary vertices are pinned at the affine positions (not sliding on the deformed
//! surface), the model is the passive one (λ_m = 1) without bending (κ_m = 0): bulk and surface
//! springs at rest and the volume penalty.

use crate::model::{Conventions, Material, Model};
use crate::solve::{Newton, NewtonOptions};
use crate::{Error, Objective};
use elastocap_mesh::TetMesh;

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
    if !(strain > 0.0 && strain < 0.2) {
        return Err(Error::InvalidParameter {
            name: "strain",
            value: strain,
            allowed: "0 < strain < 0.2 (small deformations)",
        });
    }
    let passive = Material {
        kappa_m: 0.0,
        ..material
    };
    let model = Model::new(mesh, passive, conventions, 1.0)?;
    let rest = model.rest_positions().to_vec();
    let e0 = model.energy(&rest);
    let volume: f64 = model.cell_volumes(&rest)?.iter().sum();
    let fixed: Vec<usize> = model
        .topology()
        .boundary_vertices
        .iter()
        .flat_map(|&i| [3 * i, 3 * i + 1, 3 * i + 2])
        .collect();
    let mut newton = Newton::new(
        &model,
        NewtonOptions {
            gradient_tol,
            fixed,
            lowest_eigenvalue: false,
            ..Default::default()
        },
    )?;
    let mut run = |f: [[f64; 3]; 3]| -> Result<(f64, f64, bool), Error> {
        let mut x: Vec<f64> = rest
            .chunks(3)
            .flat_map(|p| [0, 1, 2].map(|r| f[r][0] * p[0] + f[r][1] * p[1] + f[r][2] * p[2]))
            .collect();
        let affine = model.energy(&x) - e0;
        let rep = newton.minimize(&model, &mut x)?;
        Ok((model.energy(&x) - e0, affine, rep.converged))
    };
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
