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
use anyhow::anyhow;
use elastocap_mesh::{Solid, TetMesh, mesh_solid};
use elastocap_springs::continuum::model_surface_stress;
use elastocap_springs::sweep::{SweepOptions, sweep};
use elastocap_springs::{BendingReference, Conventions, Material, Model, SpringConstant};
use serde::Serialize;
use serde_json::json;
use std::time::Instant;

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

/// Semi-axes of the gyration tensor of the vertices (square roots of its eigenvalues), sorted
/// and divided by their geometric mean: (1, 1, 1) for any spherical top (ball or cube).
pub(super) fn gyration_axes(x: &[f64]) -> anyhow::Result<[f64; 3]> {
    let n = x.len() / 3;
    if n == 0 {
        return Err(anyhow!("no vertices"));
    }
    let mut c = [0.0; 3];
    for p in x.chunks_exact(3) {
        for k in 0..3 {
            c[k] += p[k] / n as f64;
        }
    }
    let mut m = nalgebra::Matrix3::<f64>::zeros();
    for p in x.chunks_exact(3) {
        for a in 0..3 {
            for b in 0..3 {
                m[(a, b)] += (p[a] - c[a]) * (p[b] - c[b]) / n as f64;
            }
        }
    }
    let e = m.symmetric_eigen().eigenvalues;
    let mut v = [
        e[0].max(0.0).sqrt(),
        e[1].max(0.0).sqrt(),
        e[2].max(0.0).sqrt(),
    ];
    v.sort_by(f64::total_cmp);
    let g = (v[0] * v[1] * v[2]).cbrt();
    if g.is_nan() || g <= 0.0 {
        return Err(anyhow!("degenerate vertex cloud"));
    }
    Ok(v.map(|a| a / g))
}

/// Signed uniaxial strain of sorted normalised axes: ln of the odd axis over the mean of the
/// other two, positive for prolate (the long axis is the odd one), negative for oblate.
pub(super) fn signed_strain(s: [f64; 3]) -> f64 {
    let prolate = (s[2] / s[1]).ln() >= (s[1] / s[0]).ln();
    if prolate {
        (s[2] / (s[0] * s[1]).sqrt()).ln()
    } else {
        (s[0] / (s[1] * s[2]).sqrt()).ln()
    }
}

// ---------------------------------------------------------------------------------------------
// A body's sweep to its first transition (universality, continuum-limit)

/// One accepted step of a body's sweep.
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

/// |signed strain| above which a body has left the spherical top: the transition.
const TRANSITION_STRAIN: f64 = 0.25;
/// Accepted steps followed past the transition (to see where the new branch goes).
const STEPS_PAST: usize = 2;

/// A body's sweep to its first transition.
#[derive(Clone, Debug, Serialize)]
pub(super) struct BodyRun {
    pub(super) body: &'static str,
    pub(super) alpha_m: f64,
    pub(super) vertices: usize,
    pub(super) mu: f64,
    pub(super) steps: Vec<BodyStep>,
    /// λ_m of the last step with |strain| ≤ TRANSITION_STRAIN and of the first beyond it.
    pub(super) transition: Option<(f64, f64)>,
    /// |γ̃_R| at the transition's midpoint.
    pub(super) transition_gamma_r_abs: Option<f64>,
    /// The sweep found a fold there (a jump that does not shrink with the step: a
    /// snap-through), not a fast continuous change.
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

pub(super) fn body_run(
    body: &'static str,
    mesh: &TetMesh,
    mu: f64,
    material: Material,
    opts: &SweepOptions,
) -> anyhow::Result<BodyRun> {
    let alpha_m = material.alpha_m;
    let t0 = Instant::now();
    let mut model = Model::new(mesh, material, conventions(), opts.from)?;
    let mut x = model.rest_positions().to_vec();
    let mut steps = Vec::new();
    let mut transition = None;
    let mut snap_through = false;
    let mut strain_before = None;
    let mut strain_after = None;
    let mut last: Option<(f64, f64)> = None; // (λ_m, strain) of the last converged step
    let mut past = 0;
    let mut failures = 0;
    let mut stopped_unconverged = false;
    let mut done = false;
    let result = sweep(&mut model, &mut x, opts, |r, xs| {
        let axes = gyration_axes(xs).map_err(|e| elastocap_springs::Error::InvalidInput {
            what: e.to_string(),
        })?;
        let s = signed_strain(axes);
        steps.push(BodyStep {
            lambda_m: r.lambda_m,
            gamma: r.gamma_stress,
            gamma_r_abs: r.gamma_stress.abs() / mu,
            gyration_axes: axes,
            signed_strain: s,
            lowest_eigenvalue: r.report.lowest_eigenvalue,
            converged: r.report.converged,
            inverted_cells: r.inverted_cells,
        });
        let stop = |what: &str| elastocap_springs::Error::InvalidInput { what: what.into() };
        if !r.report.converged {
            failures += 1;
            if failures >= 2 {
                stopped_unconverged = true;
                return Err(stop("two consecutive relaxations did not converge"));
            }
            return Ok(());
        }
        failures = 0;
        if transition.is_some() {
            past += 1;
        } else if s.abs() > TRANSITION_STRAIN {
            transition = Some((last.map_or(opts.from, |l| l.0), r.lambda_m));
            snap_through = r.fold.is_some() || r.snap_through;
            strain_before = last.map(|l| l.1);
            strain_after = Some(s);
        }
        last = Some((r.lambda_m, s));
        if past >= STEPS_PAST {
            done = true;
            return Err(stop("followed past the transition"));
        }
        Ok(())
    });
    if let Err(e) = result
        && !done
        && !stopped_unconverged
    {
        return Err(e.into());
    }
    let transition_gamma_r_abs = match transition {
        Some((a, b)) => {
            model.set_lambda_m(0.5 * (a + b))?;
            Some(model_surface_stress(&model).abs() / mu)
        }
        None => None,
    };
    Ok(BodyRun {
        body,
        alpha_m,
        vertices: mesh.vertices.len(),
        mu,
        steps,
        transition,
        transition_gamma_r_abs,
        snap_through,
        strain_before,
        selected: strain_after.map(|s| if s >= 0.0 { "prolate" } else { "oblate" }),
        strain_after,
        stopped_unconverged,
        seconds: t0.elapsed().as_secs_f64(),
    })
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

/// Least-squares fit y = c₀ + c₁x (+ c₂x² …, `degree`): the coefficients and the standard
/// error of c₀ from the residuals (`None` with no more points than coefficients, or a singular
/// system).
pub(super) fn poly_fit(pts: &[(f64, f64)], degree: usize) -> Option<(Vec<f64>, f64)> {
    let n = pts.len();
    let p = degree + 1;
    if n <= p {
        return None;
    }
    let a = nalgebra::DMatrix::from_fn(n, p, |i, j| pts[i].0.powi(j as i32));
    let y = nalgebra::DVector::from_iterator(n, pts.iter().map(|q| q.1));
    let ata = a.transpose() * &a;
    let inv = ata.try_inverse()?;
    let c = &inv * a.transpose() * &y;
    let r = &y - &a * &c;
    let s2 = r.norm_squared() / (n - p) as f64;
    Some((c.iter().copied().collect(), (s2 * inv[(0, 0)]).sqrt()))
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
