//! The bending rigidity κ and the Gaussian modulus κ_G of the surface network, measured from
//! the energy of Eq. DiscreteBending, κ_m Σ(1 − n_α·n_β), on bent shapes, and the faceting of
//! the rest mesh.
//!
//! Size: about half is tests (lattice closed forms, cap identity, bad input, faceting).
//!
//! A [`SurfacePatch`] is a flat triangulation: a regular triangular lattice, or a cap of the
//! disordered ball's own surface flattened by the stereographic projection (conformal: every
//! triangle keeps its angles, only its size changes, and the energy per area of a small
//! triangle pair does not depend on its size). The patch is mapped isometrically onto cylinders
//! of radius R (several axis directions) and conformally onto spheres of radius R (the inverse
//! stereographic map, so that the ball's cap at R = R₀ is the ball's own surface). The energy per
//! area over the interior edges (each edge owns a third of its two triangles) is fitted over R
//! against Helfrich's energy: cylinder κ/(2R²), sphere (2κ + κ_G)/R², each with an O(a²/R⁴)
//! correction. Compare with Eq. kappamtokappa (κ = κ_m/(2√3), [`crate::continuum::paper_kappa`])
//! and the regular lattice's κ = √3κ_m/2, κ_G = −2κ_m/√3 ([`crate::continuum::lattice_kappa`],
//! [`crate::continuum::lattice_kappa_gaussian`]; `docs/paper-corrections.md`).

use std::collections::BTreeMap;
use std::f64::consts::PI;

use super::{Spread, fit2};
use crate::continuum::{lattice_kappa, lattice_kappa_gaussian, paper_kappa};
use crate::solve::{Newton, NewtonOptions};
use crate::{BendingReference, Conventions, Error, Material, Model, Objective};
use elastocap_mesh::TetMesh;
use elastocap_mesh::vec3::{cross, dot, norm, sub};

/// A flat triangulated patch: points in the plane, counter-clockwise triangles, and the
/// interior edges (hinges) the bending energy runs over.
#[derive(Clone, Debug, PartialEq)]
pub struct SurfacePatch {
    points: Vec<[f64; 2]>,
    triangles: Vec<[usize; 3]>,
    /// Per interior edge: the two triangles sharing it.
    hinges: Vec<[usize; 2]>,
    /// The point the sphere map is centred on (the patch's centre).
    centre: [f64; 2],
}

impl SurfacePatch {
    /// A patch from points and triangles (any orientation: each is made counter-clockwise);
    /// the sphere map is centred on the mean of the points.
    ///
    /// Errors ([`Error::InvalidInput`]): no triangle, an index out of range, a coordinate that
    /// is not finite, a triangle of zero area, an edge shared by more than two triangles, no
    /// interior edge.
    pub fn new(points: Vec<[f64; 2]>, triangles: Vec<[usize; 3]>) -> Result<Self, Error> {
        let n = points.len().max(1) as f64;
        let centre = [
            points.iter().map(|p| p[0]).sum::<f64>() / n,
            points.iter().map(|p| p[1]).sum::<f64>() / n,
        ];
        Self::with_centre(points, triangles, centre)
    }

    fn with_centre(
        points: Vec<[f64; 2]>,
        mut triangles: Vec<[usize; 3]>,
        centre: [f64; 2],
    ) -> Result<Self, Error> {
        let bad = |what: String| Err(Error::InvalidInput { what });
        if triangles.is_empty() {
            return bad("the patch has no triangle".into());
        }
        if points.iter().flatten().any(|c| !c.is_finite()) {
            return bad("a patch point has a coordinate that is not finite".into());
        }
        for (k, t) in triangles.iter_mut().enumerate() {
            if t.iter().any(|&i| i >= points.len()) {
                return bad(format!(
                    "triangle {k} names a point beyond the {} given",
                    points.len()
                ));
            }
            let [a, b, c] = t.map(|i| points[i]);
            let twice = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
            let scale = (b[0] - a[0]).hypot(b[1] - a[1]).powi(2);
            if twice.is_nan() || twice.abs() <= 1e-12 * scale {
                return bad(format!("triangle {k} has zero area"));
            }
            if twice < 0.0 {
                t.swap(1, 2);
            }
        }
        let mut by_edge: BTreeMap<(usize, usize), Vec<usize>> = BTreeMap::new();
        for (k, t) in triangles.iter().enumerate() {
            for e in 0..3 {
                let (p, q) = (t[e], t[(e + 1) % 3]);
                by_edge.entry((p.min(q), p.max(q))).or_default().push(k);
            }
        }
        let mut hinges = Vec::new();
        for (e, ts) in &by_edge {
            match ts.len() {
                1 => {}
                2 => hinges.push([ts[0], ts[1]]),
                m => {
                    return bad(format!(
                        "edge {}–{} is shared by {m} triangles (at most 2)",
                        e.0, e.1
                    ));
                }
            }
        }
        if hinges.is_empty() {
            return bad("the patch has no interior edge".into());
        }
        Ok(SurfacePatch {
            points,
            triangles,
            hinges,
            centre,
        })
    }

    /// A regular triangular lattice of `cols` × `rows` sites with edge `edge` (2 triangles per
    /// cell, one lattice direction along x).
    ///
    /// Errors: fewer than 2 × 2 sites or more than 10⁶, `edge` not finite and > 0.
    pub fn triangular_lattice(cols: usize, rows: usize, edge: f64) -> Result<Self, Error> {
        if cols < 2 || rows < 2 || cols.saturating_mul(rows) > 1_000_000 {
            return Err(Error::InvalidInput {
                what: format!(
                    "a lattice patch of {cols} × {rows} sites (allowed: at least 2 × 2, at most \
                     10⁶ sites)"
                ),
            });
        }
        if !(edge > 0.0 && edge.is_finite()) {
            return Err(Error::InvalidParameter {
                name: "edge",
                value: edge,
                allowed: "a finite number > 0",
            });
        }
        let h = 0.5 * 3f64.sqrt() * edge;
        let mut points = Vec::with_capacity(cols * rows);
        for j in 0..rows {
            for i in 0..cols {
                points.push([(i as f64 + 0.5 * j as f64) * edge, j as f64 * h]);
            }
        }
        let id = |i: usize, j: usize| j * cols + i;
        let mut triangles = Vec::new();
        for j in 0..rows - 1 {
            for i in 0..cols - 1 {
                triangles.push([id(i, j), id(i + 1, j), id(i, j + 1)]);
                triangles.push([id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
        Self::new(points, triangles)
    }

    /// The cap of `mesh`'s boundary within `cap_angle` (radians, 0 < angle ≤ 2π/3) of the unit
    /// direction `pole`, seen from the centre of the sphere fitted through the boundary
    /// vertices, flattened by the stereographic projection onto the tangent plane at the pole
    /// (scale 1 at the pole,
    /// 1/cos²(θ/2) at polar angle θ: 2 at the rim of a hemisphere). Mapped back onto a sphere of
    /// radius R₀ by [`SurfacePatch::on_sphere`], it is the ball's own cap
    /// (exactly, for vertices on a sphere). Only triangles with all three vertices in the cap
    /// are kept.
    ///
    /// Errors: a bad angle or pole ([`Error::InvalidParameter`], [`Error::InvalidInput`]); a
    /// mesh without a valid boundary; a cap with no interior edge.
    pub fn from_ball_surface(
        mesh: &TetMesh,
        pole: [f64; 3],
        cap_angle: f64,
    ) -> Result<Self, Error> {
        if !(cap_angle > 0.0 && cap_angle <= 2.0 * PI / 3.0) {
            return Err(Error::InvalidParameter {
                name: "cap_angle",
                value: cap_angle,
                allowed: "0 < cap_angle <= 2π/3 radians",
            });
        }
        let pn = norm(pole);
        if !(pn > 0.0 && pn.is_finite()) {
            return Err(Error::InvalidInput {
                what: format!("the cap's pole {pole:?} is not a finite nonzero vector"),
            });
        }
        let n = pole.map(|c| c / pn);
        let topo = mesh.topology()?;
        let (centre, r0) = boundary_sphere(mesh, &topo.boundary_vertices)?;
        // An orthonormal basis (e1, e2, n).
        let helper = if n[0].abs() < 0.9 {
            [1.0, 0.0, 0.0]
        } else {
            [0.0, 1.0, 0.0]
        };
        let e1 = {
            let c = cross(helper, n);
            c.map(|v| v / norm(c))
        };
        let e2 = cross(n, e1);
        let cos_cap = cap_angle.cos();
        let mut index = vec![usize::MAX; mesh.vertices.len()];
        let mut points = Vec::new();
        let mut triangles = Vec::new();
        for &t in &topo.surface_triangles {
            let us = t.map(|i| {
                let d = sub(mesh.vertices[i], centre);
                d.map(|c| c / norm(d))
            });
            if us.iter().any(|u| dot(*u, n) < cos_cap) {
                continue;
            }
            let mut tri = [0usize; 3];
            for (k, (&i, u)) in t.iter().zip(&us).enumerate() {
                if index[i] == usize::MAX {
                    let f = 2.0 * r0 / (1.0 + dot(*u, n));
                    index[i] = points.len();
                    points.push([f * dot(*u, e1), f * dot(*u, e2)]);
                }
                tri[k] = index[i];
            }
            triangles.push(tri);
        }
        Self::with_centre(points, triangles, [0.0, 0.0])
    }

    /// The six caps of `cap_angle` about ±x, ±y, ±z of `mesh`'s boundary
    /// ([`SurfacePatch::from_ball_surface`]); they overlap for angles above π/4.
    pub fn ball_caps(mesh: &TetMesh, cap_angle: f64) -> Result<Vec<Self>, Error> {
        let poles = [
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
        ];
        poles
            .iter()
            .map(|&p| Self::from_ball_surface(mesh, p, cap_angle))
            .collect()
    }

    /// The points in the plane.
    pub fn points(&self) -> &[[f64; 2]] {
        &self.points
    }
    /// The triangles (counter-clockwise).
    pub fn triangles(&self) -> &[[usize; 3]] {
        &self.triangles
    }
    /// Number of interior edges.
    pub fn interior_edges(&self) -> usize {
        self.hinges.len()
    }

    /// The patch wrapped isometrically on a cylinder of radius `radius` whose axis makes the
    /// angle `axis` (radians) with the x axis of the plane.
    pub fn on_cylinder(&self, radius: f64, axis: f64) -> Vec<[f64; 3]> {
        let (c, s) = (axis.cos(), axis.sin());
        self.points
            .iter()
            .map(|p| {
                let d = [p[0] - self.centre[0], p[1] - self.centre[1]];
                let along = d[0] * c + d[1] * s;
                let across = -d[0] * s + d[1] * c;
                let phi = across / radius;
                [along, radius * phi.sin(), radius * (1.0 - phi.cos())]
            })
            .collect()
    }

    /// The patch mapped on a sphere of radius `radius` by the inverse stereographic projection
    /// about the patch centre (conformal, scale 1 at the centre): polar angle 2 atan(ρ/2R).
    pub fn on_sphere(&self, radius: f64) -> Vec<[f64; 3]> {
        self.points
            .iter()
            .map(|p| {
                let d = [p[0] - self.centre[0], p[1] - self.centre[1]];
                let rho = d[0].hypot(d[1]);
                let theta = 2.0 * (rho / (2.0 * radius)).atan();
                let (ux, uy) = if rho > 0.0 {
                    (d[0] / rho, d[1] / rho)
                } else {
                    (1.0, 0.0)
                };
                let st = radius * theta.sin();
                [st * ux, st * uy, radius * (1.0 - theta.cos())]
            })
            .collect()
    }

    /// Σ(1 − n_α·n_β) over the interior edges of the patch placed at `x` (one 3-D point per
    /// patch point), and the area those edges own (a third of each of their two triangles).
    pub fn bending_sum(&self, x: &[[f64; 3]]) -> Result<(f64, f64), Error> {
        if x.len() != self.points.len() {
            return Err(Error::InvalidInput {
                what: format!(
                    "{} positions for a patch of {} points",
                    x.len(),
                    self.points.len()
                ),
            });
        }
        let tri: Vec<([f64; 3], f64)> = self
            .triangles
            .iter()
            .map(|&[a, b, c]| {
                let n = cross(sub(x[b], x[a]), sub(x[c], x[a]));
                let l = norm(n);
                (n.map(|v| v / l), 0.5 * l)
            })
            .collect();
        let mut sum = 0.0;
        let mut area = 0.0;
        for &[t1, t2] in &self.hinges {
            sum += 1.0 - dot(tri[t1].0, tri[t2].0);
            area += (tri[t1].1 + tri[t2].1) / 3.0;
        }
        if !(sum.is_finite() && area > 0.0) {
            return Err(Error::InvalidInput {
                what: "the placed patch has degenerate triangles".into(),
            });
        }
        Ok((sum, area))
    }
}

/// Centre and radius of the sphere through the boundary vertices (algebraic least squares,
/// |x|² = 2c·x + (r² − |c|²): exact for points on a sphere).
fn boundary_sphere(mesh: &TetMesh, boundary: &[usize]) -> Result<([f64; 3], f64), Error> {
    use nalgebra::{Matrix4, Vector4};
    if boundary.len() < 4 {
        return Err(Error::InvalidInput {
            what: format!(
                "the mesh has {} boundary vertices, too few for a sphere",
                boundary.len()
            ),
        });
    }
    let mut m = Matrix4::<f64>::zeros();
    let mut rhs = Vector4::<f64>::zeros();
    for &i in boundary {
        let p = mesh.vertices[i];
        let row = Vector4::new(2.0 * p[0], 2.0 * p[1], 2.0 * p[2], 1.0);
        m += row * row.transpose();
        rhs += row * dot(p, p);
    }
    let sol = m.lu().solve(&rhs).ok_or_else(|| Error::Fit {
        what: "the boundary vertices do not determine a sphere".into(),
    })?;
    let c = [sol[0], sol[1], sol[2]];
    let r2 = sol[3] + dot(c, c);
    if !(r2 > 0.0 && r2.is_finite()) {
        return Err(Error::Fit {
            what: "the boundary vertices do not determine a sphere".into(),
        });
    }
    Ok((c, r2.sqrt()))
}

/// The radii and axis directions of [`measure_bending`].
#[derive(Clone, Debug, PartialEq)]
pub struct BendingOptions {
    /// Radii R of the cylinders and spheres, in the patch's length unit (at least two
    /// distinct, each finite and > 0). The O(a²/R⁴) correction is fitted, so radii down to a
    /// few edges are fine.
    pub radii: Vec<f64>,
    /// Number of cylinder axis directions, evenly spaced in [0, π) (at least 1).
    pub axes: usize,
}

impl Default for BendingOptions {
    /// Radii 1, 1.5, 2, 3, 4, 6 (the unit ball's radius and beyond), six axes.
    fn default() -> Self {
        BendingOptions {
            radii: vec![1.0, 1.5, 2.0, 3.0, 4.0, 6.0],
            axes: 6,
        }
    }
}

impl BendingOptions {
    /// Checks the ranges stated on the fields.
    pub fn validate(&self) -> Result<(), Error> {
        if let Some(&r) = self.radii.iter().find(|r| !(**r > 0.0 && r.is_finite())) {
            return Err(Error::InvalidParameter {
                name: "radii",
                value: r,
                allowed: "finite radii > 0",
            });
        }
        let mut r = self.radii.clone();
        r.sort_by(f64::total_cmp);
        r.dedup();
        if r.len() < 2 {
            return Err(Error::InvalidInput {
                what: format!(
                    "{} distinct radii given: the fit of κ and its O(1/R⁴) correction needs at \
                     least two",
                    r.len()
                ),
            });
        }
        if self.axes == 0 || self.axes > 360 {
            return Err(Error::InvalidParameter {
                name: "axes",
                value: self.axes as f64,
                allowed: "1 to 360 cylinder axis directions",
            });
        }
        Ok(())
    }
}

/// One bent shape: the energy per area at one radius.
#[derive(Clone, Debug, PartialEq)]
pub struct BendPoint {
    /// Which patch (index into the patches given).
    pub patch: usize,
    /// `"cylinder"` or `"sphere"`.
    pub shape: &'static str,
    /// The cylinder's axis angle (radians; 0 for spheres).
    pub axis: f64,
    /// The radius R.
    pub radius: f64,
    /// Energy per area κ_m Σ(1 − n·n)/A.
    pub energy_per_area: f64,
    /// The modulus this one radius implies: 2R² e (κ) on a cylinder, R² e (2κ + κ_G) on a
    /// sphere.
    pub modulus: f64,
}

/// κ and κ_G of a surface triangulation, measured ([`measure_bending`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Bending {
    /// κ, one sample per patch and axis (the R → ∞ coefficient of each fit).
    pub kappa: Spread,
    /// 2κ + κ_G (the sphere's coefficient), one sample per patch.
    pub sphere_modulus: Spread,
    /// κ_G = sphere coefficient − 2κ (κ the patch's mean over axes), one sample per patch.
    pub kappa_gaussian: Spread,
    /// Largest rms relative residual of any of the fits.
    pub fit_residual: f64,
    /// Every shape evaluated.
    pub points: Vec<BendPoint>,
    /// κ_m given.
    pub kappa_m: f64,
    /// κ by Eq. kappamtokappa, κ_m/(2√3).
    pub kappa_paper: f64,
    /// κ of the regular lattice, √3κ_m/2.
    pub kappa_lattice: f64,
    /// κ_G of the regular lattice, −2κ_m/√3.
    pub kappa_gaussian_lattice: f64,
}

/// κ and κ_G of the triangulations `patches` (e.g. [`SurfacePatch::ball_caps`] of a mesh, or
/// one [`SurfacePatch::triangular_lattice`]) with bending constant κ_m of Eq. DiscreteBending:
/// the energy per area on cylinders (Helfrich κ/(2R²)) and spheres ((2κ + κ_G)/R²) of the
/// radii in `opts`, fitted as e(R) = c/R² + d/R⁴ for each patch (and each cylinder axis).
/// The quadratic order is the same for both bending references (`flat` and `rest`), so these
/// are the moduli of either; compare with Eq. kappamtokappa.
///
/// Errors: no patch, κ_m not finite and > 0, bad options; a fit without an answer.
pub fn measure_bending(
    patches: &[SurfacePatch],
    kappa_m: f64,
    opts: &BendingOptions,
) -> Result<Bending, Error> {
    if patches.is_empty() {
        return Err(Error::InvalidInput {
            what: "no surface patch to bend".into(),
        });
    }
    if !(kappa_m > 0.0 && kappa_m.is_finite()) {
        return Err(Error::InvalidParameter {
            name: "kappa_m",
            value: kappa_m,
            allowed: "a finite number > 0 (no bending, nothing to measure)",
        });
    }
    opts.validate()?;
    let mut points = Vec::new();
    let mut kappas = Vec::new();
    let mut spheres = Vec::new();
    let mut gaussians = Vec::new();
    let mut worst: f64 = 0.0;
    let mut fit = |rows: &[([f64; 2], f64, f64)]| -> Result<f64, Error> {
        let (c, rms) = fit2(rows)?;
        worst = worst.max(rms / c[0].abs());
        Ok(c[0])
    };
    for (pi, patch) in patches.iter().enumerate() {
        let mut patch_kappa = Vec::with_capacity(opts.axes);
        for a in 0..opts.axes {
            let axis = PI * a as f64 / opts.axes as f64;
            let mut rows = Vec::with_capacity(opts.radii.len());
            for &r in &opts.radii {
                let (sum, area) = patch.bending_sum(&patch.on_cylinder(r, axis))?;
                let e = kappa_m * sum / area;
                points.push(BendPoint {
                    patch: pi,
                    shape: "cylinder",
                    axis,
                    radius: r,
                    energy_per_area: e,
                    modulus: 2.0 * r * r * e,
                });
                let x = 1.0 / (r * r);
                // Relative weights: each row is R²e ≈ c + d/R².
                rows.push(([x, x * x], e, x));
            }
            let k = 2.0 * fit(&rows)?;
            patch_kappa.push(k);
            kappas.push(k);
        }
        let mut rows = Vec::with_capacity(opts.radii.len());
        for &r in &opts.radii {
            let (sum, area) = patch.bending_sum(&patch.on_sphere(r))?;
            let e = kappa_m * sum / area;
            points.push(BendPoint {
                patch: pi,
                shape: "sphere",
                axis: 0.0,
                radius: r,
                energy_per_area: e,
                modulus: r * r * e,
            });
            let x = 1.0 / (r * r);
            rows.push(([x, x * x], e, x));
        }
        let s = fit(&rows)?;
        spheres.push(s);
        let kmean = patch_kappa.iter().sum::<f64>() / patch_kappa.len() as f64;
        gaussians.push(s - 2.0 * kmean);
    }
    Ok(Bending {
        kappa: Spread::new(kappas)?,
        sphere_modulus: Spread::new(spheres)?,
        kappa_gaussian: Spread::new(gaussians)?,
        fit_residual: worst,
        points,
        kappa_m,
        kappa_paper: paper_kappa(kappa_m),
        kappa_lattice: lattice_kappa(kappa_m),
        kappa_gaussian_lattice: lattice_kappa_gaussian(kappa_m),
    })
}

/// What the rest mesh's faceting does under the bending reference of `conventions`
/// ([`rest_faceting`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Faceting {
    /// κ_m Σ(1 − n·n) of the undeformed ball (Eq. DiscreteBending as printed, the `flat`
    /// reference), whatever the conventions.
    pub flat_energy_rest: f64,
    /// The same for a regular lattice on a sphere, Boal's 4πκ_m/√3 (Eq. kappamtokappa's
    /// calibration).
    pub flat_energy_lattice_sphere: f64,
    /// The model's bending energy at rest (0 under the `rest` reference).
    pub bending_energy_rest: f64,
    /// ‖∇E‖∞ of the whole passive model at the undeformed mesh (0 where the rest mesh is an
    /// equilibrium).
    pub gradient_inf_rest: f64,
    /// The model's bending energy after relaxing the passive ball (λ_m = 1).
    pub bending_energy_relaxed: f64,
    /// Total energy released by that relaxation.
    pub energy_released: f64,
    /// Largest vertex displacement of the relaxation, in units of the mean edge ā.
    pub max_displacement: f64,
    /// Relative volume change of the relaxation.
    pub volume_change: f64,
    /// The relaxation converged.
    pub converged: bool,
}

/// The passive ball (λ_m = 1, the full `material` with its bending) relaxed from the
/// undeformed mesh: under the `flat` reference the faceted rest mesh is not bending-free
/// (every pair of boundary triangles meets at an angle of order a/R), so the bending forces
/// move the boundary before any activity; under `rest` nothing moves. The flat energy of the
/// rest ball beside Boal's 4πκ_m/√3 says how far the disordered triangulation is from the
/// regular one.
///
/// Errors: κ_m = 0 ([`Error::InvalidParameter`]); what [`Model::new`] and [`Newton`] reject.
pub fn rest_faceting(
    mesh: &TetMesh,
    material: Material,
    conventions: Conventions,
    gradient_tol: f64,
) -> Result<Faceting, Error> {
    if !(material.kappa_m > 0.0 && material.kappa_m.is_finite()) {
        return Err(Error::InvalidParameter {
            name: "kappa_m",
            value: material.kappa_m,
            allowed: "> 0 (without bending there is no faceting energy)",
        });
    }
    let flat = Model::new(
        mesh,
        material,
        Conventions {
            bending_reference: BendingReference::Flat,
            ..conventions
        },
        1.0,
    )?;
    let rest = flat.rest_positions().to_vec();
    let flat_energy_rest = flat.term_energies(&rest)?.bending.unwrap_or(0.0);
    let model = Model::new(mesh, material, conventions, 1.0)?;
    let e0 = model.energy(&rest);
    let bending_energy_rest = model.term_energies(&rest)?.bending.unwrap_or(0.0);
    let mut g = vec![0.0; rest.len()];
    model.gradient(&rest, &mut g);
    let gradient_inf_rest = g.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut x = rest.clone();
    let mut newton = Newton::new(
        &model,
        NewtonOptions {
            gradient_tol,
            fixed: model.gauge_dofs(&rest)?,
            lowest_eigenvalue: false,
            ..Default::default()
        },
    )?;
    let rep = newton.minimize(&model, &mut x)?;
    let max_displacement = x
        .chunks(3)
        .zip(rest.chunks(3))
        .map(|(p, q)| norm([p[0] - q[0], p[1] - q[1], p[2] - q[2]]))
        .fold(0.0f64, f64::max)
        / model.edge_mean();
    Ok(Faceting {
        flat_energy_rest,
        flat_energy_lattice_sphere: 4.0 * PI * material.kappa_m / 3f64.sqrt(),
        bending_energy_rest,
        gradient_inf_rest,
        bending_energy_relaxed: model.term_energies(&x)?.bending.unwrap_or(0.0),
        energy_released: e0 - model.energy(&x),
        max_displacement,
        volume_change: model.volume_change(&x)?,
        converged: rep.converged,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regular_lattice_gives_the_lattice_kappa_and_gaussian_modulus() {
        let patch = SurfacePatch::triangular_lattice(30, 30, 1.0).unwrap();
        let opts = BendingOptions {
            radii: vec![8.0, 12.0, 16.0, 24.0, 32.0],
            axes: 6,
        };
        let b = measure_bending(&[patch], 1.0, &opts).unwrap();
        // κ = √3κ_m/2 on average over the six axes (measured 0.866030 against 0.866025). Each
        // axis is within 2.5 % (0.8558–0.8864): the parallelogram's interior edges are not
        // balanced over the three lattice directions, an edge effect of the patch, which the
        // evenly spaced axes average out (the lattice itself is isotropic at this order).
        assert!(
            (b.kappa.mean / b.kappa_lattice - 1.0).abs() < 1e-4,
            "{:?}",
            b.kappa
        );
        for &k in &b.kappa.values {
            assert!(
                (k / b.kappa_lattice - 1.0).abs() < 0.025,
                "{k} vs {}",
                b.kappa_lattice
            );
        }
        // 2κ + κ_G = κ_m/√3 (Boal's sphere), κ_G = −2κ_m/√3.
        let s = b.sphere_modulus.mean;
        assert!((s * 3f64.sqrt() - 1.0).abs() < 1e-4, "{s}");
        let kg = b.kappa_gaussian.mean;
        assert!((kg / b.kappa_gaussian_lattice - 1.0).abs() < 1e-4, "{kg}");
        // Three times Eq. kappamtokappa.
        assert!((b.kappa.mean / b.kappa_paper - 3.0).abs() < 1e-3);
        assert!(b.fit_residual < 1e-3, "{}", b.fit_residual);
        // A flat patch stores nothing.
        let p = SurfacePatch::triangular_lattice(5, 5, 1.0).unwrap();
        let flat: Vec<[f64; 3]> = p.points().iter().map(|q| [q[0], q[1], 0.0]).collect();
        assert_eq!(p.bending_sum(&flat).unwrap().0, 0.0);
    }

    #[test]
    fn the_ball_cap_on_its_own_sphere_is_the_ball() {
        let mesh = elastocap_mesh::ball(1.0, 0.4, 3).unwrap();
        let cap = SurfacePatch::from_ball_surface(&mesh, [0.0, 0.0, 1.0], PI / 2.0).unwrap();
        // Mapped back at R₀ = 1 (boundary vertices lie on the unit sphere, centroid at ~0):
        // every triangle pair's angle is the ball's own.
        let topo = mesh.topology().unwrap();
        let (c, r0) = boundary_sphere(&mesh, &topo.boundary_vertices).unwrap();
        assert!((r0 - 1.0).abs() < 1e-12 && norm(c) < 1e-12, "{c:?} {r0}");
        let x = cap.on_sphere(r0);
        let (sum, _) = cap.bending_sum(&x).unwrap();
        // The ball's sum over the pairs whose two triangles lie in the cap.
        let inside = |t: [usize; 3]| {
            t.iter().all(|&i| {
                let d = sub(mesh.vertices[i], c);
                d[2] / norm(d) >= 0.0
            })
        };
        let normal = |t: [usize; 3]| {
            let [a, b, cc] = t.map(|i| mesh.vertices[i]);
            let n = cross(sub(b, a), sub(cc, a));
            n.map(|v| v / norm(n))
        };
        let direct: f64 = topo
            .triangle_pairs
            .iter()
            .map(|&[t1, t2]| (topo.surface_triangles[t1], topo.surface_triangles[t2]))
            .filter(|&(f1, f2)| inside(f1) && inside(f2))
            .map(|(f1, f2)| 1.0 - dot(normal(f1), normal(f2)))
            .sum();
        assert!((sum / direct - 1.0).abs() < 1e-6, "{sum} vs {direct}");
    }

    #[test]
    fn disordered_caps_are_stiffer_than_the_lattice_with_negative_kappa_g() {
        // A small ball (≈ 120 vertices): its caps are disordered triangulations whose κ lies
        // above the regular lattice's (irregular triangles raise Σθ², as on the icosphere).
        let mesh = elastocap_mesh::ball(1.0, 0.45, 1).unwrap();
        let caps = SurfacePatch::ball_caps(&mesh, PI / 2.0).unwrap();
        let b = measure_bending(&caps, 2.5, &BendingOptions::default()).unwrap();
        let k = b.kappa.mean;
        assert!(k > b.kappa_lattice && k < 2.0 * b.kappa_lattice, "{k}");
        assert!(b.kappa.std.unwrap() < 0.3 * k);
        // The Gaussian modulus is negative, as for the lattice.
        assert!(b.kappa_gaussian.mean < 0.0);
        assert_eq!(b.points.len(), 6 * (6 + 1) * 6);
    }

    #[test]
    fn bad_input_is_rejected() {
        let p = SurfacePatch::triangular_lattice(4, 4, 1.0).unwrap();
        let one = BendingOptions {
            radii: vec![2.0, 2.0],
            axes: 1,
        };
        assert!(matches!(
            measure_bending(std::slice::from_ref(&p), 1.0, &one),
            Err(Error::InvalidInput { .. })
        ));
        let neg = BendingOptions {
            radii: vec![2.0, -1.0],
            axes: 1,
        };
        assert!(measure_bending(std::slice::from_ref(&p), 1.0, &neg).is_err());
        assert!(
            measure_bending(std::slice::from_ref(&p), 0.0, &BendingOptions::default()).is_err()
        );
        assert!(measure_bending(&[], 1.0, &BendingOptions::default()).is_err());
        assert!(SurfacePatch::new(vec![[0.0, 0.0], [1.0, 0.0]], vec![[0, 1, 2]]).is_err());
        assert!(
            SurfacePatch::new(vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]], vec![[0, 1, 2]]).is_err()
        );
        // A lone triangle has no interior edge.
        assert!(
            SurfacePatch::new(vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]], vec![[0, 1, 2]]).is_err()
        );
        assert!(SurfacePatch::triangular_lattice(1, 4, 1.0).is_err());
        let mesh = elastocap_mesh::ball(1.0, 0.5, 1).unwrap();
        assert!(SurfacePatch::from_ball_surface(&mesh, [0.0; 3], 1.0).is_err());
        assert!(SurfacePatch::from_ball_surface(&mesh, [0.0, 0.0, 1.0], 3.0).is_err());
        assert!(p.bending_sum(&[[0.0; 3]]).is_err());
    }

    #[test]
    fn flat_reference_moves_the_rest_mesh_and_rest_reference_does_not() {
        let mesh = elastocap_mesh::ball(1.0, 0.45, 2).unwrap();
        let f = rest_faceting(&mesh, Material::paper(0.0), Conventions::default(), 1e-9).unwrap();
        assert!(f.converged);
        assert!(
            f.gradient_inf_rest > 1e-3 && f.energy_released > 0.0,
            "{f:?}"
        );
        assert!(f.bending_energy_relaxed < f.bending_energy_rest);
        assert!(f.flat_energy_rest > f.flat_energy_lattice_sphere);
        let r = rest_faceting(
            &mesh,
            Material::paper(0.0),
            Conventions {
                bending_reference: BendingReference::Rest,
                ..Default::default()
            },
            1e-9,
        )
        .unwrap();
        assert!(
            r.bending_energy_rest.abs() < 1e-12 && r.gradient_inf_rest < 1e-9,
            "{r:?}"
        );
        assert!(r.max_displacement < 1e-9 && r.energy_released.abs() < 1e-12);
        assert_eq!(r.flat_energy_rest, f.flat_energy_rest);
        let none = Material {
            kappa_m: 0.0,
            ..Material::paper(0.0)
        };
        assert!(rest_faceting(&mesh, none, Conventions::default(), 1e-9).is_err());
    }
}
