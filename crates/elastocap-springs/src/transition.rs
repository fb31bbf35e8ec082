//! A body's sweep in activity up to its first shape transition, and the continuum limit of that
//! transition for the ball (issue "micro meets continuum"; Fig. Nonlineartheory e towards
//! a → 0).
//!
//! The transition is read off the shape of the whole vertex cloud: the semi-axes of its
//! gyration tensor, normalised by their geometric mean, are (1, 1, 1) for any spherical top
//! (ball or cube), and the signed strain ln(odd axis / mean of the other two) is positive for a
//! prolate (worm) and negative for an oblate (pancake) body. The first accepted step with
//! |strain| > [`TRANSITION_STRAIN`] is the transition; [`first_transition`] follows the new
//! branch for [`STEPS_PAST`] more accepted steps and stops.
//!
//! [`continuum_limit`] repeats that for the ball at several mesh spacings and seeds with the
//! microscopic parameters scaled so that the continuum ones stay fixed ([`scaled_material`]:
//! k_m ∝ a³ keeps μ ~ k_m/a³, B_m ∝ a⁻³ keeps B ~ B_m a³, κ_m and α_m fixed), measures μ on every
//! mesh, extrapolates the transition's |γ̃_R| linearly in the mean edge ā to a → 0, and sets it
//! beside the static l = 2 threshold of Eq. DispersionSphere, |γ̃_R,c| = 19/20 + 6κ̃_R
//! (Γ_c(2) = −19/20, `docs/paper-corrections.md`).

use crate::Error;
use crate::continuum::model_surface_stress;
use crate::measure::measure_moduli;
use crate::model::{Conventions, Material, Model};
use crate::spectrum::static_l2_threshold;
use crate::sweep::{SweepOptions, SweepStart, sweep_with};
use elastocap_mesh::{TetMesh, ball};
use std::ops::ControlFlow;
use std::time::Instant;

/// |signed strain| above which a body has left the spherical top: the transition.
pub const TRANSITION_STRAIN: f64 = 0.25;
/// Accepted steps followed past the transition (to see where the new branch goes).
pub const STEPS_PAST: usize = 2;
/// Γ_c(2) = −19/20: the l = 2 threshold of Eq. DispersionSphere at κ̃_R = 0; with bending
/// γ̃_R,c = Γ_c(2) − 6κ̃_R.
pub const GAMMA_C2: f64 = -0.95;

/// Semi-axes of the gyration tensor of the points x = (x₀, y₀, z₀, x₁, ...) (square roots of
/// its eigenvalues), sorted and divided by their geometric mean.
///
/// Errors: no points, or a cloud that is flat or degenerate ([`Error::InvalidInput`]).
///
/// ```
/// use elastocap_springs::transition::gyration_axes;
/// // The 8 corners of a box stretched 2× along z: axes ∝ (1, 1, 2).
/// let x: Vec<f64> = (0..8)
///     .flat_map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, 2.0 * ((i >> 2) & 1) as f64])
///     .collect();
/// let a = gyration_axes(&x).unwrap();
/// assert!((a[2] / a[0] - 2.0).abs() < 1e-12 && (a[1] / a[0] - 1.0).abs() < 1e-12);
/// ```
pub fn gyration_axes(x: &[f64]) -> Result<[f64; 3], Error> {
    let n = x.len() / 3;
    if n == 0 || x.len() % 3 != 0 || x.iter().any(|v| !v.is_finite()) {
        return Err(Error::InvalidInput {
            what: format!(
                "gyration axes need finite points as 3 coordinates each, got {} values",
                x.len()
            ),
        });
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
        return Err(Error::InvalidInput {
            what: "the point cloud is flat or degenerate (a zero gyration axis)".into(),
        });
    }
    Ok(v.map(|a| a / g))
}

/// Signed uniaxial strain of sorted normalised axes: ln of the odd axis over the mean of the
/// other two, positive for prolate (the long axis is the odd one), negative for oblate.
///
/// ```
/// use elastocap_springs::transition::signed_strain;
/// let l: f64 = 1.2;
/// let prolate = [1.0 / l.sqrt(), 1.0 / l.sqrt(), l];
/// assert!((signed_strain(prolate) - 1.5 * l.ln()).abs() < 1e-14);
/// ```
pub fn signed_strain(s: [f64; 3]) -> f64 {
    let prolate = (s[2] / s[1]).ln() >= (s[1] / s[0]).ln();
    if prolate {
        (s[2] / (s[0] * s[1]).sqrt()).ln()
    } else {
        (s[0] / (s[1] * s[2]).sqrt()).ln()
    }
}

/// One finished step of a body's sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct TransitionStep {
    /// The activity.
    pub lambda_m: f64,
    /// Surface stress of the network (negative: active).
    pub gamma: f64,
    /// |γ̃_R| = |γ|/(μR) with the body's measured μ and R = 1 (the equal-volume radius).
    pub gamma_r_abs: f64,
    /// [`gyration_axes`] of the relaxed vertices.
    pub gyration_axes: [f64; 3],
    /// [`signed_strain`] of those axes.
    pub signed_strain: f64,
    /// Lowest eigenvalue of the reduced Hessian, when the sweep estimated it.
    pub lowest_eigenvalue: Option<f64>,
    /// The relaxation converged.
    pub converged: bool,
    /// Cells with signed volume ≤ 0.
    pub inverted_cells: usize,
}

/// The shape a transition selects.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Selected {
    /// Signed strain > 0: a worm.
    Prolate,
    /// Signed strain < 0: a pancake.
    Oblate,
}

impl Selected {
    /// "prolate" or "oblate".
    pub fn as_str(self) -> &'static str {
        match self {
            Selected::Prolate => "prolate",
            Selected::Oblate => "oblate",
        }
    }
}

/// A body's sweep to its first transition.
#[derive(Clone, Debug, PartialEq)]
pub struct FirstTransition {
    /// α_m of the material.
    pub alpha_m: f64,
    /// Vertices of the mesh.
    pub vertices: usize,
    /// Mean edge ā of the rest mesh ([`Model::edge_mean`]).
    pub edge_mean: f64,
    /// The μ that scales γ into γ̃_R (the caller's measurement).
    pub mu: f64,
    /// Every finished step, converged or not.
    pub steps: Vec<TransitionStep>,
    /// λ_m of the last converged step with |strain| ≤ [`TRANSITION_STRAIN`] and of the first
    /// beyond it.
    pub transition: Option<(f64, f64)>,
    /// |γ̃_R| of the network at the midpoint of `transition`.
    pub transition_gamma_r_abs: Option<f64>,
    /// The sweep found a fold there (a jump that does not shrink with the step: a
    /// snap-through), not a fast continuous change.
    pub snap_through: bool,
    /// Signed strain just before the transition.
    pub strain_before: Option<f64>,
    /// Signed strain just after it.
    pub strain_after: Option<f64>,
    /// The shape the transition selects.
    pub selected: Option<Selected>,
    /// The sweep stopped after two consecutive relaxations that did not converge.
    pub stopped_unconverged: bool,
    /// Wall time, seconds.
    pub seconds: f64,
}

/// Sweeps `mesh` (material, conventions) with `opts` from its rest positions to the first
/// accepted step with |signed strain| > [`TRANSITION_STRAIN`], follows [`STEPS_PAST`] more
/// accepted steps and stops; also stops, marked, after two consecutive relaxations that do not
/// converge. `mu` (> 0) scales the network's surface stress into |γ̃_R|.
///
/// Errors: `mu` not a finite number > 0 ([`Error::InvalidParameter`]); what [`Model::new`] and
/// [`crate::sweep::sweep`] reject.
pub fn first_transition(
    mesh: &TetMesh,
    material: Material,
    conventions: Conventions,
    mu: f64,
    opts: &SweepOptions,
) -> Result<FirstTransition, Error> {
    first_transition_with(mesh, material, conventions, mu, opts, |_| ())
}

/// [`first_transition`] with `on_step` seeing each step as it finishes (progress of a long run,
/// e.g. at a fine spacing on a cluster); the result is the same.
pub fn first_transition_with(
    mesh: &TetMesh,
    material: Material,
    conventions: Conventions,
    mu: f64,
    opts: &SweepOptions,
    mut on_step: impl FnMut(&TransitionStep),
) -> Result<FirstTransition, Error> {
    check_mu(mu)?;
    let t0 = Instant::now();
    let mut model = Model::new(mesh, material, conventions, opts.from)?;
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
    sweep_with(&mut model, &mut x, opts, SweepStart::default(), |r, xs| {
        let axes = gyration_axes(xs)?;
        let s = signed_strain(axes);
        steps.push(TransitionStep {
            lambda_m: r.lambda_m,
            gamma: r.gamma_stress,
            gamma_r_abs: r.gamma_stress.abs() / mu,
            gyration_axes: axes,
            signed_strain: s,
            lowest_eigenvalue: r.report.lowest_eigenvalue,
            converged: r.report.converged,
            inverted_cells: r.inverted_cells,
        });
        if let Some(step) = steps.last() {
            on_step(step);
        }
        if !r.report.converged {
            failures += 1;
            if failures >= 2 {
                stopped_unconverged = true;
                return Ok::<_, Error>(ControlFlow::Break(()));
            }
            return Ok(ControlFlow::Continue(()));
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
        Ok(if past >= STEPS_PAST {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        })
    })?;
    let transition_gamma_r_abs = match transition {
        Some((a, b)) => {
            model.set_lambda_m(0.5 * (a + b))?;
            Some(model_surface_stress(&model).abs() / mu)
        }
        None => None,
    };
    Ok(FirstTransition {
        alpha_m: material.alpha_m,
        vertices: mesh.vertices.len(),
        edge_mean: model.edge_mean(),
        mu,
        steps,
        transition,
        transition_gamma_r_abs,
        snap_through,
        strain_before,
        selected: strain_after.map(|s| {
            if s >= 0.0 {
                Selected::Prolate
            } else {
                Selected::Oblate
            }
        }),
        strain_after,
        stopped_unconverged,
        seconds: t0.elapsed().as_secs_f64(),
    })
}

/// `mu`, the modulus that scales a surface stress into |γ̃_R|, is a finite number > 0.
pub(crate) fn check_mu(mu: f64) -> Result<(), Error> {
    if mu > 0.0 && mu.is_finite() {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name: "mu",
            value: mu,
            allowed: "a finite number > 0",
        })
    }
}

/// Least-squares fit y = c₀ + c₁x (+ c₂x² …, `degree`): the coefficients and the standard error
/// of c₀ from the residuals. `None` with no more points than coefficients or a singular system.
///
/// ```
/// use elastocap_springs::transition::poly_fit;
/// let pts: Vec<(f64, f64)> = (0..5).map(|i| (i as f64, 2.0 - 3.0 * i as f64)).collect();
/// let (c, se) = poly_fit(&pts, 1).unwrap();
/// assert!((c[0] - 2.0).abs() < 1e-12 && (c[1] + 3.0).abs() < 1e-12 && se < 1e-10);
/// ```
pub fn poly_fit(pts: &[(f64, f64)], degree: usize) -> Option<(Vec<f64>, f64)> {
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

// ---------------------------------------------------------------------------------------------
// The continuum limit of the ball's transition

/// The material at mesh edge `edge`, scaled from the paper's (k_m = 0.013, B_m = 5·10⁴,
/// κ_m = 2.5) at edge `edge0`: k_m ∝ a³, B_m ∝ a⁻³, κ_m and `alpha_m` fixed.
///
/// ```
/// use elastocap_springs::transition::scaled_material;
/// use elastocap_springs::Material;
/// assert_eq!(scaled_material(0.233, 0.233, 0.4), Material::paper(0.4));
/// let half = scaled_material(0.1165, 0.233, 0.4);
/// assert!((half.k_m - 0.013 / 8.0).abs() < 1e-15 && (half.b_m - 4e5).abs() < 1e-6);
/// ```
pub fn scaled_material(edge: f64, edge0: f64, alpha_m: f64) -> Material {
    let s = edge / edge0;
    Material {
        k_m: 0.013 * s * s * s,
        alpha_m,
        kappa_m: 2.5,
        b_m: 5e4 / (s * s * s),
    }
}

/// Settings of [`continuum_limit`].
#[derive(Clone, Debug, PartialEq)]
pub struct LimitOptions {
    /// Nominal mesh edges of the balls (radius 1).
    pub edges: Vec<f64>,
    /// The edge at which the material is the paper's ([`scaled_material`]).
    pub edge0: f64,
    /// Mesh seeds, each edge meshed once per seed.
    pub seeds: Vec<u64>,
    /// α_m of every run.
    pub alpha_m: f64,
    /// Conventions of every run.
    pub conventions: Conventions,
    /// The sweep of every run.
    pub sweep: SweepOptions,
    /// Strain amplitude of the μ calibration ([`measure_moduli`], spheroid, pinned boundary).
    pub mu_strain: f64,
    /// Relaxation tolerance of the μ calibration.
    pub mu_gradient_tol: f64,
}

/// Vertices of the paper's ball (gmsh at size 0.2), which fix the paper mesh's edge.
pub const PAPER_VERTICES: usize = 661;

impl LimitOptions {
    /// The edge of the paper's mesh: the ball of [`PAPER_VERTICES`] vertices
    /// ([`elastocap_mesh::edge_for_vertices`]), where [`scaled_material`] is the paper's.
    pub fn paper_edge() -> Result<f64, Error> {
        Ok(elastocap_mesh::edge_for_vertices(
            &elastocap_mesh::Solid::Ball { radius: 1.0 },
            PAPER_VERTICES,
        )?)
    }

    /// The study of the `continuum-limit` scene and the `springs.continuum_limit_gap`
    /// regression at the given nominal edges: the paper's material scaled from the paper mesh's
    /// edge, α_m = 0.4, seeds 1–3, k ∝ r₀² with the rest-angle bending reference (the rest mesh
    /// bending-free), the sweep from λ_m = 1 to 0.3 in steps of 0.025 (a step that does not
    /// converge halved at most twice), μ from spheroidal stretches of 1 % relaxed to 1e-10.
    pub fn paper(edges: Vec<f64>) -> Result<Self, Error> {
        let step = 0.025;
        Ok(LimitOptions {
            edges,
            edge0: Self::paper_edge()?,
            seeds: vec![1, 2, 3],
            alpha_m: 0.4,
            conventions: Conventions {
                spring_constant: crate::SpringConstant::RestLengthSquared,
                bending_reference: crate::BendingReference::Rest,
                ..Default::default()
            },
            sweep: SweepOptions {
                from: 1.0,
                to: 0.3,
                step,
                min_step: step / 4.0,
                ..Default::default()
            },
            mu_strain: 0.01,
            mu_gradient_tol: 1e-10,
        })
    }
}

/// One (edge, seed) run of [`continuum_limit`].
#[derive(Clone, Debug, PartialEq)]
pub struct LimitRun {
    /// Nominal edge.
    pub edge: f64,
    /// Mesh seed.
    pub seed: u64,
    /// The scaled material.
    pub material: Material,
    /// The mesh's own μ (spheroidal calibration).
    pub mu: f64,
    /// The sweep to the first transition.
    pub run: FirstTransition,
    /// |γ̃_R| (with `mu`) of the static linear threshold of this ball
    /// ([`crate::spectrum::static_l2_threshold`], at the calibration's tolerance); `None` when
    /// it could not be computed, with the reason in `static_error`.
    pub static_threshold: Option<f64>,
    /// Why `static_threshold` is missing.
    pub static_error: Option<String>,
}

/// The continuum-limit study: every run, the transition extrapolated to a → 0 and the
/// continuum threshold beside it.
#[derive(Clone, Debug, PartialEq)]
pub struct ContinuumLimit {
    /// One per (edge, seed), edges outer.
    pub runs: Vec<LimitRun>,
    /// Mean μ over the runs.
    pub mu_mean: f64,
    /// Linear fit of the transition |γ̃_R| against ā over every run with a transition:
    /// (intercept, slope, standard error of the intercept).
    pub linear: Option<(f64, f64, f64)>,
    /// The quadratic fit's intercept and its standard error (an estimate of how much the
    /// extrapolation depends on its model).
    pub quadratic: Option<(f64, f64)>,
}

impl ContinuumLimit {
    /// The static l = 2 threshold |γ̃_R,c| = −Γ_c(2) + 6κ/μ̄ (Eq. DispersionSphere, R = 1) at the
    /// mean measured μ and bending rigidity `kappa`.
    pub fn l2_threshold(&self, kappa: f64) -> f64 {
        -GAMMA_C2 + 6.0 * kappa / self.mu_mean
    }

    /// Extrapolated transition minus [`ContinuumLimit::l2_threshold`] at `kappa` (negative:
    /// the meshed ball goes unstable before the continuum sphere); `None` without a linear fit.
    pub fn gap_to_l2_threshold(&self, kappa: f64) -> Option<f64> {
        self.linear.map(|(c0, _, _)| c0 - self.l2_threshold(kappa))
    }
}

/// Runs the continuum-limit study ([module docs](self)): each (edge, seed) ball is meshed, its
/// μ measured, and swept to its first transition, in parallel over the runs with the
/// `parallel` feature (the same results on any thread count: each run is independent).
/// `on_run` sees each run as it finishes (for a progress display; in completion order).
///
/// Errors: no edges or seeds, an edge or `edge0` not a finite number > 0, a μ calibration that
/// does not converge ([`Error::InvalidInput`], [`Error::InvalidParameter`]); what
/// [`elastocap_mesh::ball`], [`measure_moduli`] and [`first_transition`] reject.
pub fn continuum_limit(
    opts: &LimitOptions,
    on_run: impl Fn(&LimitRun) + Sync,
) -> Result<ContinuumLimit, Error> {
    continuum_limit_with(opts, |_, _, _| (), on_run)
}

/// [`continuum_limit`] with `on_step(edge, seed, step)` seeing each sweep step of each run as
/// it finishes (runs in parallel interleave); the result is the same.
pub fn continuum_limit_with(
    opts: &LimitOptions,
    on_step: impl Fn(f64, u64, &TransitionStep) + Sync,
    on_run: impl Fn(&LimitRun) + Sync,
) -> Result<ContinuumLimit, Error> {
    if opts.edges.is_empty() || opts.seeds.is_empty() {
        return Err(Error::InvalidInput {
            what: "the continuum limit needs at least one edge and one seed".into(),
        });
    }
    for &e in opts.edges.iter().chain([&opts.edge0]) {
        if !(e > 0.0 && e.is_finite()) {
            return Err(Error::InvalidParameter {
                name: "edge",
                value: e,
                allowed: "a finite mesh edge > 0",
            });
        }
    }
    let jobs: Vec<(f64, u64)> = opts
        .edges
        .iter()
        .flat_map(|&e| opts.seeds.iter().map(move |&s| (e, s)))
        .collect();
    let one = |&(edge, seed): &(f64, u64)| -> Result<LimitRun, Error> {
        let mesh = ball(1.0, edge, seed)?;
        let material = scaled_material(edge, opts.edge0, opts.alpha_m);
        let c = opts.conventions;
        let mm = measure_moduli(&mesh, material, c, opts.mu_strain, opts.mu_gradient_tol)?;
        if mm.runs.iter().any(|r| !r.converged) {
            return Err(Error::InvalidInput {
                what: format!(
                    "a μ calibration relaxation did not converge (edge {edge}, seed {seed})"
                ),
            });
        }
        let run = first_transition_with(&mesh, material, c, mm.mu_spheroid, &opts.sweep, |st| {
            on_step(edge, seed, st)
        })?;
        let st = static_l2_threshold(&mesh, material, c, opts.mu_gradient_tol)
            .map(|g| g.abs() / mm.mu_spheroid);
        let r = LimitRun {
            edge,
            seed,
            material,
            mu: mm.mu_spheroid,
            run,
            static_threshold: st.as_ref().ok().copied(),
            static_error: st.err().map(|e| e.to_string()),
        };
        on_run(&r);
        Ok(r)
    };
    #[cfg(feature = "parallel")]
    let runs: Vec<LimitRun> = {
        use rayon::prelude::*;
        jobs.par_iter().map(one).collect::<Result<_, _>>()?
    };
    #[cfg(not(feature = "parallel"))]
    let runs: Vec<LimitRun> = jobs.iter().map(one).collect::<Result<_, _>>()?;
    let mu_mean = runs.iter().map(|r| r.mu).sum::<f64>() / runs.len() as f64;
    let pts: Vec<(f64, f64)> = runs
        .iter()
        .filter_map(|r| r.run.transition_gamma_r_abs.map(|g| (r.run.edge_mean, g)))
        .collect();
    let linear = poly_fit(&pts, 1).map(|(c, se)| (c[0], c[1], se));
    let quadratic = poly_fit(&pts, 2).map(|(c, se)| (c[0], se));
    Ok(ContinuumLimit {
        runs,
        mu_mean,
        linear,
        quadratic,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::BendingReference;
    use crate::SpringConstant;

    #[test]
    fn strain_sign_follows_the_shape_and_degenerate_clouds_are_errors() {
        let l: f64 = 1.3;
        let pro = [1.0 / l.sqrt(), 1.0 / l.sqrt(), l];
        let obl = [1.0 / l, l.sqrt(), l.sqrt()];
        assert!((signed_strain(pro) - 1.5 * l.ln()).abs() < 1e-14);
        assert!((signed_strain(obl) + 1.5 * l.ln()).abs() < 1e-14);
        assert!(gyration_axes(&[]).is_err());
        assert!(
            gyration_axes(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0]).is_err(),
            "a line"
        );
        assert!(gyration_axes(&[0.0, 0.0, f64::NAN]).is_err());
    }

    #[test]
    fn fits_refuse_too_few_points_and_recover_a_quadratic() {
        let q: Vec<(f64, f64)> = (0..6)
            .map(|i| {
                let x = i as f64 * 0.1;
                (x, 1.0 + x + 4.0 * x * x)
            })
            .collect();
        let (c, _) = poly_fit(&q, 2).unwrap();
        assert!((c[0] - 1.0).abs() < 1e-10 && (c[2] - 4.0).abs() < 1e-9);
        assert!(poly_fit(&q[..2], 1).is_none());
    }

    /// A coarse ball, strongly driven: the sweep leaves the sphere, the transition is bracketed
    /// by two converged steps whose strains straddle the threshold, and |γ̃_R| there is the
    /// network's stress at the bracket's midpoint over μ.
    #[test]
    fn a_coarse_ball_finds_its_transition_and_stops_past_it() {
        let mesh = ball(1.0, 0.5, 1).unwrap();
        let c = Conventions {
            spring_constant: SpringConstant::RestLengthSquared,
            bending_reference: BendingReference::Rest,
            ..Default::default()
        };
        let opts = SweepOptions {
            step: 0.05,
            min_step: 0.0125,
            ..Default::default()
        };
        let mu = 2.6;
        let mat = scaled_material(0.5, 0.233, 0.4);
        let mut seen = Vec::new();
        let r = first_transition_with(&mesh, mat, c, mu, &opts, |s| seen.push(s.clone())).unwrap();
        // The progress hook sees every recorded step, in order, as the result holds it.
        assert_eq!(seen, r.steps);
        let (a, b) = r.transition.expect("a transition down to lambda_m = 0.3");
        assert!(a > b && (a - b - 0.05).abs() < 1e-9, "{a} {b}");
        let before = r.steps.iter().find(|s| s.lambda_m == a).unwrap();
        let after = r.steps.iter().find(|s| s.lambda_m == b).unwrap();
        assert!(before.signed_strain.abs() <= TRANSITION_STRAIN);
        assert!(after.signed_strain.abs() > TRANSITION_STRAIN);
        assert_eq!(r.strain_after, Some(after.signed_strain));
        // Stopped STEPS_PAST accepted steps after the transition.
        let k = r.steps.iter().position(|s| s.lambda_m == b).unwrap();
        assert_eq!(r.steps.len(), k + 1 + STEPS_PAST);
        let mut m = Model::new(&mesh, mat, c, 0.5 * (a + b)).unwrap();
        let g = model_surface_stress(&m).abs() / mu;
        assert_eq!(r.transition_gamma_r_abs, Some(g));
        m.set_lambda_m(a).unwrap();
        assert!(
            model_surface_stress(&m).abs() / mu < g,
            "stress grows with activity"
        );
        assert!(first_transition(&mesh, mat, c, 0.0, &opts).is_err());
    }
}
