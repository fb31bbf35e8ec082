//! The surface stress γ(λ_m) of the pre-stressed surface network and its elastic area modulus,
//! measured on the mesh: the derivatives of the surface terms' energy under an isotropic
//! in-plane dilation of the surface.
//!
//! A uniform dilation x → s·x of the body stretches every surface bond by s and the surface
//! area by s², on a curved surface as on a flat one: with E(s) the energy of the surface springs
//! (and area-tension bonds), γ = dE/dA = E′(1)/(2A) — the virial Σ r ∂E/∂r over the surface
//! bonds divided by 2A — and the area modulus K_s = A d²E/dA² = (E″(1) − E′(1))/(4A). Both are
//! exact sums over the bonds (no finite differences).

use crate::continuum::{model_surface_stress, network_area_modulus, paper_gamma};
use crate::{Error, Model};
use elastocap_mesh::vec3::{cross, norm, sub};

/// The surface network's stress and area modulus at one state, beside the closed forms.
#[derive(Clone, Debug, PartialEq)]
pub struct SurfaceStress {
    /// The activity λ_m of the model.
    pub lambda_m: f64,
    /// Area A of the triangulated surface at the positions measured.
    pub area: f64,
    /// Number of surface bonds.
    pub bonds: usize,
    /// Mean length of the surface bonds at the positions measured.
    pub mean_bond: f64,
    /// Energy of the surface terms.
    pub energy: f64,
    /// Measured surface stress γ = dE/dA (negative: dilational).
    pub gamma: f64,
    /// Measured area modulus K_s = A d²E/dA².
    pub area_modulus: f64,
    /// γ of a regular triangular lattice of the model's typical surface spring
    /// ([`crate::continuum::model_surface_stress`]: rest ā/λ_m, ā the mean edge of the
    /// undeformed mesh).
    pub gamma_lattice: f64,
    /// K_s of the same lattice ([`crate::continuum::network_area_modulus`]).
    pub area_modulus_lattice: f64,
    /// |γ| by Eq. lambdamtogamma as printed, with the nominal edge given
    /// ([`crate::continuum::paper_gamma`]); positive by construction.
    pub gamma_paper: f64,
}

/// The surface stress γ and the area modulus of `model`'s surface network at positions `x`
/// (the undeformed mesh, `model.rest_positions()`, gives γ(λ_m) as Eq. lambdamtogamma means
/// it; a relaxed state gives the stress the ball actually carries). `edge` is the nominal mesh
/// edge a of Eq. lambdamtogamma (the paper's 0.2).
///
/// On a regular (equilateral) triangulation with uniform springs, γ equals the lattice sum
/// √3k(1 − λ⁻³)/ℓ² ([`crate::continuum::network_surface_stress`]) exactly, uniformly dilated
/// or not; Eq. lambdamtogamma is twice the network's energy per area, not its stress
/// (`docs/paper-corrections.md`).
///
/// Errors: `x` of the wrong length ([`Error::InvalidInput`]); `edge` not finite and > 0
/// ([`Error::InvalidParameter`]); a surface of zero area ([`Error::InvalidInput`]).
pub fn surface_stress(model: &Model, x: &[f64], edge: f64) -> Result<SurfaceStress, Error> {
    if !(edge > 0.0 && edge.is_finite()) {
        return Err(Error::InvalidParameter {
            name: "edge",
            value: edge,
            allowed: "a finite number > 0 (the nominal mesh edge a)",
        });
    }
    let [energy, d1, d2] = model.surface_dilation_sums(x)?;
    let topo = model.topology();
    let p = |i: usize| [x[3 * i], x[3 * i + 1], x[3 * i + 2]];
    let area: f64 = topo
        .surface_triangles
        .iter()
        .map(|&[a, b, c]| 0.5 * norm(cross(sub(p(b), p(a)), sub(p(c), p(a)))))
        .sum();
    if !(area > 0.0 && area.is_finite()) {
        return Err(Error::InvalidInput {
            what: format!("the surface has area {area} at these positions"),
        });
    }
    let surface_edges: Vec<[usize; 2]> = topo
        .edges
        .iter()
        .zip(&topo.edge_on_surface)
        .filter(|(_, s)| **s)
        .map(|(e, _)| *e)
        .collect();
    let bonds = surface_edges.len();
    let mean_bond = surface_edges
        .iter()
        .map(|&[i, j]| norm(sub(p(j), p(i))))
        .sum::<f64>()
        / bonds.max(1) as f64;
    let gamma_lattice = model_surface_stress(model);
    Ok(SurfaceStress {
        lambda_m: model.lambda_m(),
        area,
        bonds,
        mean_bond,
        energy,
        gamma: d1 / (2.0 * area),
        area_modulus: (d2 - d1) / (4.0 * area),
        gamma_lattice,
        area_modulus_lattice: lattice_area_modulus(model),
        gamma_paper: paper_gamma(model.material().k_m, edge, model.lambda_m()),
    })
}

/// K_s of the regular lattice of the model's typical surface spring (as
/// [`model_surface_stress`] for γ); 0 under the area-tension model (a pure tension has no
/// area modulus: E = γA).
fn lattice_area_modulus(model: &Model) -> f64 {
    use crate::{SpringConstant, SurfaceModel, SurfaceStiffness};
    let c = model.conventions();
    if c.surface_model == SurfaceModel::AreaTension {
        // The bonds at rest (λ = 1) add their own modulus; the tension adds none.
        return network_area_modulus(model.material().k_m, model.edge_mean(), 1.0);
    }
    let (km, abar, lm) = (model.material().k_m, model.edge_mean(), model.lambda_m());
    let rest = abar / lm;
    let k = match (c.spring_constant, c.surface_stiffness) {
        (SpringConstant::Uniform, _) => km,
        (SpringConstant::RestLengthSquared, SurfaceStiffness::PreStressedRestLength) => {
            km * (rest / abar).powi(2)
        }
        (SpringConstant::RestLengthSquared, SurfaceStiffness::UndeformedLength) => km,
    };
    network_area_modulus(k, rest, lm)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::continuum::network_surface_stress;
    use crate::{Conventions, Material, SpringConstant, SurfaceModel};
    use elastocap_mesh::TetMesh;

    /// An icosahedron (edge ℓ) with its centre: 13 vertices, 20 cells, 30 equal surface bonds,
    /// a closed equilateral triangulation with the triangular lattice's bond density.
    pub(crate) fn icosahedron_ball(scale: f64) -> TetMesh {
        let t = (1.0 + 5f64.sqrt()) / 2.0;
        let mut v: Vec<[f64; 3]> = vec![
            [-1.0, t, 0.0],
            [1.0, t, 0.0],
            [-1.0, -t, 0.0],
            [1.0, -t, 0.0],
            [0.0, -1.0, t],
            [0.0, 1.0, t],
            [0.0, -1.0, -t],
            [0.0, 1.0, -t],
            [t, 0.0, -1.0],
            [t, 0.0, 1.0],
            [-t, 0.0, -1.0],
            [-t, 0.0, 1.0],
        ];
        for p in v.iter_mut() {
            *p = p.map(|c| c * scale);
        }
        v.push([0.0; 3]);
        let faces = [
            [0, 11, 5],
            [0, 5, 1],
            [0, 1, 7],
            [0, 7, 10],
            [0, 10, 11],
            [1, 5, 9],
            [5, 11, 4],
            [11, 10, 2],
            [10, 7, 6],
            [7, 1, 8],
            [3, 9, 4],
            [3, 4, 2],
            [3, 2, 6],
            [3, 6, 8],
            [3, 8, 9],
            [4, 9, 5],
            [2, 4, 11],
            [6, 2, 10],
            [8, 6, 7],
            [9, 8, 1],
        ];
        let tets = faces
            .iter()
            .map(|&[a, b, c]| {
                let vol =
                    crate::terms::dot(sub(v[a], v[12]), cross(sub(v[b], v[12]), sub(v[c], v[12])));
                if vol > 0.0 {
                    [12, a, b, c]
                } else {
                    [12, b, a, c]
                }
            })
            .collect();
        TetMesh::new(v, tets).unwrap()
    }

    #[test]
    fn equilateral_network_gives_the_lattice_stress_and_modulus_dilated_or_not() {
        let mesh = icosahedron_ball(0.3);
        let ell = 0.6; // the icosahedron's edge: 2 × scale
        let material = Material {
            k_m: 0.013,
            alpha_m: 0.0,
            kappa_m: 0.0,
            b_m: 0.0,
        };
        for lm in [0.45, 0.8, 1.0, 1.2] {
            let model = Model::new(&mesh, material, Conventions::default(), lm).unwrap();
            for s in [1.0, 0.9, 1.3] {
                let x: Vec<f64> = model.rest_positions().iter().map(|c| c * s).collect();
                let m = surface_stress(&model, &x, 0.2).unwrap();
                assert_eq!(m.bonds, 30);
                // Rest length ℓ/λ_m, current length sℓ: stretch sλ_m.
                let closed = network_surface_stress(0.013, ell / lm, s * lm);
                assert!(
                    (m.gamma - closed).abs() < 1e-13 * closed.abs().max(1e-3),
                    "λ_m {lm}, s {s}: {} vs {closed}",
                    m.gamma
                );
                let k_closed = network_area_modulus(0.013, ell / lm, s * lm);
                assert!((m.area_modulus / k_closed - 1.0).abs() < 1e-13);
                // Central difference of the surface energy in the area: the same γ.
                let h = 1e-5;
                let e = |f: f64| {
                    let y: Vec<f64> = x.iter().map(|c| c * f).collect();
                    model.term_energies(&y).unwrap().surface_springs
                };
                let fd =
                    (e(1.0 + h) - e(1.0 - h)) / (m.area * ((1.0 + h).powi(2) - (1.0 - h).powi(2)));
                assert!(
                    (fd - m.gamma).abs() < 1e-7 * (1.0 + m.gamma.abs()),
                    "{fd} vs {}",
                    m.gamma
                );
            }
            // Unstressed network: zero stress; printed map: (2√3/a²)k_m(1 + 2/λ_m³) > 0.
            let m = surface_stress(&model, model.rest_positions(), 0.2).unwrap();
            if lm == 1.0 {
                assert!(m.gamma.abs() < 1e-15);
            } else {
                assert_eq!(m.gamma < 0.0, lm < 1.0);
            }
            assert!((m.gamma_paper - paper_gamma(0.013, 0.2, lm)).abs() < 1e-15);
        }
    }

    #[test]
    fn area_tension_model_measures_its_applied_tension() {
        let mesh = icosahedron_ball(0.3);
        let conv = Conventions {
            surface_model: SurfaceModel::AreaTension,
            spring_constant: SpringConstant::Uniform,
            ..Default::default()
        };
        let model = Model::new(&mesh, Material::paper(0.0), conv, 0.6).unwrap();
        let m = surface_stress(&model, model.rest_positions(), 0.2).unwrap();
        // Bonds at rest carry no stress; the bonds' γr²/(2√3) is exactly γ × area on an
        // equilateral triangulation.
        assert!(
            (m.gamma / model.area_tension() - 1.0).abs() < 1e-13,
            "{m:?}"
        );
        assert!((m.gamma_lattice / model.area_tension() - 1.0).abs() < 1e-13);
    }

    #[test]
    fn bad_input_is_rejected() {
        let mesh = icosahedron_ball(0.3);
        let model = Model::new(&mesh, Material::paper(0.0), Conventions::default(), 0.6).unwrap();
        assert!(matches!(
            surface_stress(&model, model.rest_positions(), 0.0),
            Err(Error::InvalidParameter { name: "edge", .. })
        ));
        assert!(matches!(
            surface_stress(&model, &[0.0; 3], 0.2),
            Err(Error::InvalidInput { .. })
        ));
        let flat = vec![0.0; model.rest_positions().len()];
        assert!(surface_stress(&model, &flat, 0.2).is_err());
    }
}
