//! μ of the meshed ball from the volume-preserving spheroidal stretch with the boundary free
//! to slide on the stretched surface, beside the pinned calibration of [`super::measure_moduli`].
//!
//! The pinned calibration imposes the affine motion x = F·x⁰ on every boundary vertex, which
//! also strains the surface network in its own plane. Eq. DispersionSphere's sphere has a
//! surface that is free in shear (σ_rθ = 0) and has no surface elasticity, so its l = 2
//! stiffness belongs to a boundary that may slide. Here each boundary vertex b is held (by a
//! stiff penalty) on the affine image of the sphere through its rest position,
//! |F⁻¹(x_b − c)| = |x⁰_b − c| (c the rest centroid), and may move along it; the whole mesh is
//! relaxed. The energy above the rest state, against the neo-Hookean ΔE = μV(λ² + 2/λ − 3)/2,
//! gives μ. Every configuration the pinned calibration allows is allowed here, so this μ is at
//! most the pinned one (up to the penalty's slack, which can only lower it further).
//!
//! The orientation is held by the six gauge dofs of [`Model::gauge_dofs`] at their affine
//! values (the vertex nearest the centre, two tangential dofs at the +x pole, one at +y). With
//! only the rotation about the stretch axis removed, the disordered body turns slowly inside
//! the spheroidal shell towards the orientation its mesh anisotropy prefers (on a 250-vertex
//! ball: lowest eigenvalue 7·10⁻⁴, still descending after 200 Newton steps), which is not the
//! modulus at a fixed orientation that the pinned calibration measures.

use crate::Error;
use crate::hessian::{Objective, SparsePattern};
use crate::model::{Conventions, Material, Model};
use crate::solve::{Newton, NewtonOptions};
use elastocap_mesh::TetMesh;

use super::Modulus;

/// Penalty stiffness per unit squared distance from the surface, over max |H_ii| of the rest
/// model's Hessian.
const PENALTY_REL: f64 = 1e4;

/// μ from the sliding-boundary spheroidal stretch.
#[derive(Clone, Debug, PartialEq)]
pub struct SlidingMu {
    /// μ (mean of λ = 1 + ε and 1/(1 + ε)).
    pub mu: f64,
    /// The two stretches applied (`deformation` = "sliding spheroid").
    pub runs: Vec<Modulus>,
    /// Largest distance of a boundary vertex from its surface at the relaxed states, over the
    /// mean edge length of the rest mesh (the penalty's slack).
    pub max_slack: f64,
}

/// The passive model plus the penalty holding the boundary on a spheroid.
struct Sliding<'a> {
    model: &'a Model,
    boundary: Vec<usize>,
    rest_radius: Vec<f64>,
    centre: [f64; 3],
    /// Diagonal of F⁻¹.
    inv: [f64; 3],
    k: f64,
    /// Positions in the Hessian values of each boundary vertex's lower 3 × 3 block, in the
    /// order (0,0), (1,0), (2,0), (1,1), (2,1), (2,2).
    slots: Vec<[usize; 6]>,
}

impl Sliding<'_> {
    /// φ_b = |G y| − r_b (y = x_b − c, G = F⁻¹), its gradient and Hessian in x_b.
    fn local(&self, x: &[f64], j: usize) -> (f64, [f64; 3], [[f64; 3]; 3]) {
        let b = self.boundary[j];
        let y = [0, 1, 2].map(|k| x[3 * b + k] - self.centre[k]);
        let gy = [0, 1, 2].map(|k| self.inv[k] * y[k]);
        let n = (gy[0] * gy[0] + gy[1] * gy[1] + gy[2] * gy[2])
            .sqrt()
            .max(1e-300);
        let phi = n - self.rest_radius[j];
        // ∇φ = GᵀGy / |Gy|; ∇²φ = GᵀG/|Gy| − ∇φ∇φᵀ/|Gy|.
        let d = [0, 1, 2].map(|k| self.inv[k] * gy[k] / n);
        let mut h = [[0.0; 3]; 3];
        for r in 0..3 {
            for c in 0..3 {
                let gg = if r == c {
                    self.inv[r] * self.inv[r]
                } else {
                    0.0
                };
                h[r][c] = (gg - d[r] * d[c]) / n;
            }
        }
        (phi, d, h)
    }

    fn penalty(&self, x: &[f64], mut g: Option<&mut [f64]>) -> f64 {
        let mut e = 0.0;
        for (j, &b) in self.boundary.iter().enumerate() {
            let (phi, d, _) = self.local(x, j);
            e += 0.5 * self.k * phi * phi;
            if let Some(g) = g.as_deref_mut() {
                for k in 0..3 {
                    g[3 * b + k] += self.k * phi * d[k];
                }
            }
        }
        e
    }

    fn max_slack(&self, x: &[f64]) -> f64 {
        (0..self.boundary.len())
            .map(|j| self.local(x, j).0.abs())
            .fold(0.0, f64::max)
    }
}

impl Objective for Sliding<'_> {
    fn dim(&self) -> usize {
        self.model.dim()
    }
    fn energy(&self, x: &[f64]) -> f64 {
        self.model.energy(x) + self.penalty(x, None)
    }
    fn gradient(&self, x: &[f64], g: &mut [f64]) -> f64 {
        let e = self.model.gradient(x, g);
        e + self.penalty(x, Some(g))
    }
    fn hessian_pattern(&self) -> &SparsePattern {
        self.model.hessian_pattern()
    }
    fn hessian_values(&self, x: &[f64], values: &mut [f64]) {
        self.model.hessian_values(x, values);
        for j in 0..self.boundary.len() {
            let (phi, d, h) = self.local(x, j);
            let entry = |r: usize, c: usize| self.k * (d[r] * d[c] + phi * h[r][c]);
            let s = self.slots[j];
            for (slot, (r, c)) in s
                .iter()
                .zip([(0, 0), (1, 0), (2, 0), (1, 1), (2, 1), (2, 2)])
            {
                values[*slot] += entry(r, c);
            }
        }
    }
}

/// μ from the spheroidal stretch diag(λ, λ^{-1/2}, λ^{-1/2}), λ = 1 + `strain` and its inverse,
/// with the boundary sliding on the stretched surface and the whole mesh relaxed to
/// `gradient_tol`; the passive model (κ_m = 0, λ_m = 1), as [`super::measure_moduli`]. The
/// penalty's stiffness puts the gradient's round-off near 10⁻⁹ on the paper's mesh, so ask for
/// 10⁻⁸ or more (a tighter tolerance ends unconverged, reported in [`Modulus::converged`]).
///
/// Errors: `strain` outside (0, 0.2), an invalid material or mesh, a failed factorisation.
pub fn measure_mu_sliding(
    mesh: &TetMesh,
    material: Material,
    conventions: Conventions,
    strain: f64,
    gradient_tol: f64,
) -> Result<SlidingMu, Error> {
    super::moduli::check_small_strain(strain)?;
    let (model, rest, e0, volume) = super::moduli::passive_at_rest(mesh, material, conventions)?;
    let nv = rest.len() / 3;
    let mut centre = [0.0; 3];
    for p in rest.chunks(3) {
        for k in 0..3 {
            centre[k] += p[k] / nv as f64;
        }
    }
    let boundary = model.topology().boundary_vertices.clone();
    if boundary.is_empty() {
        return Err(Error::InvalidInput {
            what: "the mesh has no boundary vertices".into(),
        });
    }
    let rest_radius: Vec<f64> = boundary
        .iter()
        .map(|&b| {
            let y = [0, 1, 2].map(|k| rest[3 * b + k] - centre[k]);
            (y[0] * y[0] + y[1] * y[1] + y[2] * y[2]).sqrt()
        })
        .collect();
    let pattern = model.hessian_pattern();
    let mut slots = Vec::with_capacity(boundary.len());
    for &b in &boundary {
        let mut s = [0usize; 6];
        for (slot, (r, c)) in s
            .iter_mut()
            .zip([(0, 0), (1, 0), (2, 0), (1, 1), (2, 1), (2, 2)])
        {
            *slot = pattern
                .find(3 * b + r, 3 * b + c)
                .ok_or_else(|| Error::InvalidInput {
                    what: format!("Hessian pattern lacks the 3 × 3 block of vertex {b}"),
                })?;
        }
        slots.push(s);
    }
    let mut h = vec![0.0; pattern.nnz()];
    model.hessian_values(&rest, &mut h);
    let scale = (0..pattern.n)
        .filter_map(|i| pattern.find(i, i))
        .map(|k| h[k].abs())
        .fold(0.0, f64::max);
    let k = PENALTY_REL * scale.max(f64::MIN_POSITIVE);
    let edge = model.edge_mean();
    let mut runs = Vec::new();
    let mut mus = Vec::new();
    let mut max_slack = 0.0f64;
    for l in [1.0 + strain, 1.0 / (1.0 + strain)] {
        let s = 1.0 / l.sqrt();
        let f = [l, s, s];
        let obj = Sliding {
            model: &model,
            boundary: boundary.clone(),
            rest_radius: rest_radius.clone(),
            centre,
            inv: f.map(|v| 1.0 / v),
            k,
            slots: slots.clone(),
        };
        let mut x: Vec<f64> = rest
            .chunks(3)
            .flat_map(|p| [0, 1, 2].map(|r| centre[r] + f[r] * (p[r] - centre[r])))
            .collect();
        let affine = model.energy(&x) - e0;
        let mut newton = Newton::new(
            &obj,
            NewtonOptions {
                gradient_tol,
                fixed: model.gauge_dofs(&x)?,
                lowest_eigenvalue: false,
                ..Default::default()
            },
        )?;
        let rep = newton.minimize(&obj, &mut x)?;
        let e = model.energy(&x) - e0;
        let w = 0.5 * (l * l + 2.0 / l - 3.0) * volume;
        max_slack = max_slack.max(obj.max_slack(&x) / edge);
        mus.push(e / w);
        runs.push(Modulus {
            deformation: "sliding spheroid",
            strain: l - 1.0,
            energy: e,
            affine_energy: affine,
            modulus: e / w,
            converged: rep.converged,
        });
    }
    Ok(SlidingMu {
        mu: mus.iter().sum::<f64>() / mus.len() as f64,
        runs,
        max_slack,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::measure_moduli;
    use crate::{Objective, SpringConstant};
    use elastocap_mesh::{Solid, ball, edge_for_vertices};

    fn setup() -> (TetMesh, Material, Conventions) {
        let mesh = ball(
            1.0,
            edge_for_vertices(&Solid::Ball { radius: 1.0 }, 250).unwrap(),
            1,
        )
        .unwrap();
        let c = Conventions {
            spring_constant: SpringConstant::RestLengthSquared,
            ..Default::default()
        };
        (mesh, Material::paper(0.0), c)
    }

    #[test]
    fn sliding_mu_is_below_the_pinned_one_and_holds_the_surface() {
        let (mesh, m, c) = setup();
        let pinned = measure_moduli(&mesh, m, c, 0.01, 1e-9).unwrap();
        let slide = measure_mu_sliding(&mesh, m, c, 0.01, 1e-9).unwrap();
        eprintln!(
            "μ pinned {:.4}, sliding {:.4}, slack {:.2e} edges",
            pinned.mu_spheroid, slide.mu, slide.max_slack
        );
        assert!(slide.runs.iter().all(|r| r.converged), "{slide:?}");
        // Relaxing the boundary lowers the energy, but it stays a solid's: positive, and
        // below the affine energy.
        assert!(slide.mu < pinned.mu_spheroid, "{slide:?}");
        assert!(slide.mu > 0.3 * pinned.mu_spheroid, "{slide:?}");
        for r in &slide.runs {
            assert!(r.energy > 0.0 && r.energy < r.affine_energy, "{r:?}");
        }
        assert!(slide.max_slack < 1e-4, "{}", slide.max_slack);
        // Small strain: the two signs agree to O(ε).
        let (a, b) = (slide.runs[0].modulus, slide.runs[1].modulus);
        assert!((a - b).abs() < 0.05 * a, "{a} {b}");
    }

    #[test]
    fn penalty_gradient_and_hessian_match_differences() {
        let (mesh, m, c) = setup();
        let model = Model::new(&mesh, m, c, 1.0).unwrap();
        let boundary = model.topology().boundary_vertices[..5].to_vec();
        let rest = model.rest_positions().to_vec();
        let pattern = model.hessian_pattern();
        let slots = boundary
            .iter()
            .map(|&b| {
                let mut s = [0usize; 6];
                for (slot, (r, c)) in
                    s.iter_mut()
                        .zip([(0, 0), (1, 0), (2, 0), (1, 1), (2, 1), (2, 2)])
                {
                    *slot = pattern.find(3 * b + r, 3 * b + c).unwrap();
                }
                s
            })
            .collect();
        let obj = Sliding {
            model: &model,
            rest_radius: vec![0.9; boundary.len()],
            boundary,
            centre: [0.01, -0.02, 0.03],
            inv: [1.0 / 1.1, 1.1f64.sqrt(), 1.1f64.sqrt()],
            k: 3.0,
            slots,
        };
        let x: Vec<f64> = rest
            .iter()
            .enumerate()
            .map(|(i, v)| v * (1.0 + 0.01 * (i % 7) as f64))
            .collect();
        let n = x.len();
        let mut g = vec![0.0; n];
        obj.gradient(&x, &mut g);
        let mut h = vec![0.0; pattern.nnz()];
        obj.hessian_values(&x, &mut h);
        let eps = 1e-6;
        for &b in &obj.boundary {
            for r in 0..3 {
                let i = 3 * b + r;
                let (mut xp, mut xm) = (x.clone(), x.clone());
                xp[i] += eps;
                xm[i] -= eps;
                let fd = (obj.energy(&xp) - obj.energy(&xm)) / (2.0 * eps);
                assert!(
                    (fd - g[i]).abs() <= 1e-6 * (1.0 + g[i].abs()),
                    "g[{i}] {} fd {fd}",
                    g[i]
                );
                let (mut gp, mut gm) = (vec![0.0; n], vec![0.0; n]);
                obj.gradient(&xp, &mut gp);
                obj.gradient(&xm, &mut gm);
                for c in 0..3 {
                    let j = 3 * b + c;
                    if j > i {
                        continue;
                    }
                    let fd = (gp[j] - gm[j]) / (2.0 * eps);
                    let k = pattern.find(i, j).unwrap();
                    assert!(
                        (fd - h[k]).abs() <= 1e-5 * (1.0 + h[k].abs()),
                        "H[{i},{j}] {} fd {fd}",
                        h[k]
                    );
                }
            }
        }
    }
}
