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
use elastocap_springs::{BendingReference, Conventions, SpringConstant};
use serde_json::json;

mod cone;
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

/// Least-squares slope of ln y against ln x over the points with x, y > 0 (`None` for fewer
/// than three).
pub(super) fn fit_slope(pts: &[(f64, f64)]) -> Option<f64> {
    let pts: Vec<(f64, f64)> = pts
        .iter()
        .filter(|(a, b)| *a > 0.0 && *b > 0.0)
        .map(|&(a, b)| (a.ln(), b.ln()))
        .collect();
    if pts.len() < 3 {
        return None;
    }
    let n = pts.len() as f64;
    let (mx, my) = (
        pts.iter().map(|p| p.0).sum::<f64>() / n,
        pts.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

#[cfg(test)]
mod tests {
    use super::*;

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
