//! Scenes of the microscopic model on bodies other than the paper's ball, and of the ball
//! towards its continuum limit:
//!
//! - `universality`: the paper's claim (Landau theory, Eq. LandauFreeEnergy) that a body with
//!   the symmetry of a sphere (a "spherical top", e.g. a cube) has no linear term h, so its shape
//!   transition meets the same kind of critical point as the ball's. A cube of the ball's volume
//!   and the ball, meshed at the same edge, swept in λ_m at several α_m up to their first
//!   snap-through: where each snaps, by how much, and into which shape.
//! - `cone-sharpening`: Fig. 1f and Eq. cusp on the microscopic model. A truncated cone (the
//!   authors' cone runs: height 6, radii 1 and 0.1, base pinned) under increasing activity; the
//!   deformed profile against the slice-by-slice cylinder model (Eq. CylinderStretch in the
//!   neo-Hookean convention of docs/paper-corrections.md) with the network's own μ and surface
//!   stress, and the local exponent d ln Z / d ln R against the 1/4 of Eq. cusp.
//!
//! Both use the rest-angle bending reference (`bending_reference: rest`): under the printed
//! flat reference the cube's and the cone's sharp edges carry bending forces of order κ_m at
//! rest, and the cube relaxes into a ball (inverted cells included) before any activity.

use super::Scene;
use elastocap_mesh::{Solid, TetMesh, mesh_solid};
use elastocap_springs::sweep::SweepOptions;
pub(super) use elastocap_springs::transition::poly_fit;
use elastocap_springs::transition::{FirstTransition, first_transition};
#[cfg(test)]
use elastocap_springs::transition::{gyration_axes, signed_strain};
use elastocap_springs::{BendingReference, Conventions, Material, SpringConstant};
use serde::Serialize;
use serde_json::json;

mod cone;
mod limit;
mod universality;

pub(super) fn scenes() -> Vec<Scene> {
    vec![
        Scene {
            name: "universality",
            figure: "Fig. Nonlineartheory b (Landau theory, spherical tops)",
            about: "a cube of the ball's volume against the ball: first snap-through of the ball-spring model at several α_m, its location, jump and selected shape",
            run: universality::universality,
        },
        Scene {
            name: "cone-sharpening",
            figure: "Fig. 1f (Eq. cusp), simulated",
            about: "a pinned truncated cone of the ball-spring model under increasing activity: profile against the slice-by-slice cylinder model and the local exponent against 1/4",
            run: cone::cone_sharpening,
        },
        Scene {
            name: "continuum-limit",
            figure: "Fig. Nonlineartheory e towards a → 0",
            about: "the α_m = 0.4 ball sweep at several mesh spacings and seeds with the continuum parameters held fixed: the transition extrapolated to a → 0 against the continuum theory",
            run: limit::continuum_limit,
        },
    ]
}

/// Mesh seed of both scenes.
pub(super) const SEED: u64 = 1;
/// Vertex count of the paper's ball (gmsh at size 0.2), which sets the common edge.
pub(super) const VERTICES: usize = 661;
/// Edge of the coarse meshes of `--quick`.
pub(super) const QUICK_EDGE: f64 = 0.45;
/// Small strain of the μ measurements.
pub(super) const MU_STRAIN: f64 = 0.01;

/// The conventions of both scenes: k ∝ r₀² (under which the ball destabilises at all) and the
/// rest-angle bending reference (the rest mesh is bending-free; see the module docs).
pub(super) fn conventions() -> Conventions {
    Conventions {
        spring_constant: SpringConstant::RestLengthSquared,
        bending_reference: BendingReference::Rest,
        ..Default::default()
    }
}

pub(super) fn conventions_json(c: &Conventions) -> serde_json::Value {
    json!({
        "spring_constant": format!("{:?}", c.spring_constant),
        "surface_stiffness": format!("{:?}", c.surface_stiffness),
        "surface_model": format!("{:?}", c.surface_model),
        "bending_reference": format!("{:?}", c.bending_reference),
    })
}

// ---------------------------------------------------------------------------------------------
// A body's sweep to its first transition (universality, continuum-limit)

/// One step of a body's sweep, as the scenes write it
/// ([`elastocap_springs::transition::TransitionStep`]).
#[derive(Clone, Debug, Serialize)]
pub(super) struct BodyStep {
    pub(super) lambda_m: f64,
    /// Surface stress of the network (negative: active).
    pub(super) gamma: f64,
    /// |γ̃_R| = |γ|/(μR) with the body's measured μ and R the equal-volume radius (1).
    pub(super) gamma_r_abs: f64,
    pub(super) gyration_axes: [f64; 3],
    pub(super) signed_strain: f64,
    pub(super) lowest_eigenvalue: Option<f64>,
    pub(super) converged: bool,
    pub(super) inverted_cells: usize,
}

/// A body's sweep to its first transition, as the scenes write it
/// ([`elastocap_springs::transition::FirstTransition`] with the body's name).
#[derive(Clone, Debug, Serialize)]
pub(super) struct BodyRun {
    pub(super) body: &'static str,
    pub(super) alpha_m: f64,
    pub(super) vertices: usize,
    pub(super) mu: f64,
    pub(super) steps: Vec<BodyStep>,
    /// λ_m of the last step with |strain| ≤ 0.25 and of the first beyond it.
    pub(super) transition: Option<(f64, f64)>,
    /// |γ̃_R| at the transition's midpoint.
    pub(super) transition_gamma_r_abs: Option<f64>,
    /// The sweep found a fold there (a snap-through), not a fast continuous change.
    pub(super) snap_through: bool,
    /// Signed strain just before and just after the transition.
    pub(super) strain_before: Option<f64>,
    pub(super) strain_after: Option<f64>,
    /// "prolate" or "oblate": the shape the transition selects.
    pub(super) selected: Option<&'static str>,
    /// The sweep stopped after two consecutive relaxations that did not converge.
    pub(super) stopped_unconverged: bool,
    pub(super) seconds: f64,
}

impl BodyRun {
    pub(super) fn new(body: &'static str, r: FirstTransition) -> Self {
        BodyRun {
            body,
            alpha_m: r.alpha_m,
            vertices: r.vertices,
            mu: r.mu,
            steps: r
                .steps
                .into_iter()
                .map(|s| BodyStep {
                    lambda_m: s.lambda_m,
                    gamma: s.gamma,
                    gamma_r_abs: s.gamma_r_abs,
                    gyration_axes: s.gyration_axes,
                    signed_strain: s.signed_strain,
                    lowest_eigenvalue: s.lowest_eigenvalue,
                    converged: s.converged,
                    inverted_cells: s.inverted_cells,
                })
                .collect(),
            transition: r.transition,
            transition_gamma_r_abs: r.transition_gamma_r_abs,
            snap_through: r.snap_through,
            strain_before: r.strain_before,
            strain_after: r.strain_after,
            selected: r.selected.map(|s| s.as_str()),
            stopped_unconverged: r.stopped_unconverged,
            seconds: r.seconds,
        }
    }
}

pub(super) fn body_mesh(body: &str, edge: f64) -> anyhow::Result<TetMesh> {
    let solid = match body {
        "ball" => Solid::Ball { radius: 1.0 },
        // Half extent (π/6)^{1/3}: the volume 4π/3 of the unit ball.
        _ => Solid::Cuboid {
            half_extents: [(std::f64::consts::PI / 6.0).cbrt(); 3],
        },
    };
    Ok(mesh_solid(&solid, edge, SEED)?)
}

/// [`first_transition`] of `mesh` under the scenes' [`conventions`], named `body`.
pub(super) fn body_run(
    body: &'static str,
    mesh: &TetMesh,
    mu: f64,
    material: Material,
    opts: &SweepOptions,
) -> anyhow::Result<BodyRun> {
    Ok(BodyRun::new(
        body,
        first_transition(mesh, material, conventions(), mu, opts)?,
    ))
}

/// Least-squares slope of ln y against ln x over the points with x, y > 0 (`None` for fewer
/// than three).
pub(super) fn fit_slope(pts: &[(f64, f64)]) -> Option<f64> {
    let logs: Vec<(f64, f64)> = pts
        .iter()
        .filter(|(a, b)| *a > 0.0 && *b > 0.0)
        .map(|&(a, b)| (a.ln(), b.ln()))
        .collect();
    poly_fit(&logs, 1).map(|(c, _)| c[1])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cube_mesh_is_a_spherical_top_and_a_stretch_is_seen_with_its_sign() {
        // A cube's gyration tensor is isotropic (its vertices fill it with cubic symmetry up to
        // the disorder of the mesh), so the strain at rest is small; a volume-preserving
        // stretch along y by 1.2 gives ln(1.2^{3/2}) = 0.2735 exactly for an isotropic cloud.
        let mesh = body_mesh("cube", 0.3).unwrap();
        let x: Vec<f64> = mesh.vertices.iter().flatten().copied().collect();
        let s0 = signed_strain(gyration_axes(&x).unwrap());
        assert!(s0.abs() < 0.03, "rest strain {s0}");
        let l: f64 = 1.2;
        let stretch = |x: &[f64], l: f64| -> Vec<f64> {
            x.chunks_exact(3)
                .flat_map(|p| [p[0] / l.sqrt(), p[1] * l, p[2] / l.sqrt()])
                .collect()
        };
        let sp = signed_strain(gyration_axes(&stretch(&x, l)).unwrap());
        assert!((sp - 1.5 * l.ln()).abs() < 0.03, "prolate {sp}");
        let so = signed_strain(gyration_axes(&stretch(&x, 1.0 / l)).unwrap());
        assert!((so + 1.5 * l.ln()).abs() < 0.03, "oblate {so}");
    }

    #[test]
    fn slope_fit_recovers_a_power_law_and_refuses_too_few_points() {
        let pts: Vec<(f64, f64)> = (1..=10)
            .map(|i| {
                let r = 0.01 * i as f64;
                (r, 3.0 * r.powf(0.25))
            })
            .collect();
        assert!((fit_slope(&pts).unwrap() - 0.25).abs() < 1e-12);
        assert_eq!(fit_slope(&pts[..2]), None);
    }
}
