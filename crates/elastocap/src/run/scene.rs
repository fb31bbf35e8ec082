//! The scene file of `elastocap run`: one JSON object naming the mesh, the microscopic
//! parameters of Eq. MicroscopicEnergy, the λ_m grid of the continuation, the solver, the
//! conventions the paper leaves open, the continuum mapping and the outputs.
//!
//! Size: the scene file's schema, defaults and field-path validation in one place, so that a key
//! and its check cannot drift apart.
//!
//! `docs/scenes.md` documents every key (type, default, unit, range, the paper's quantity).
//! Unknown keys are rejected everywhere; errors name the field path (`material.k_m`) and, for
//! JSON errors, the line and column.

use std::path::{Path, PathBuf};

/// The keys that may be lists, in the order the product is expanded (the first varies
/// slowest) and folder names list them.
pub const GRID_KEYS: [&str; 8] = [
    "mesh.ball.radius",
    "mesh.ball.edge",
    "mesh.ball.vertices",
    "mesh.ball.seed",
    "material.k_m",
    "material.alpha_m",
    "material.kappa_m",
    "material.b_m",
];

use anyhow::Context as _;
use elastocap_springs::solve::NewtonOptions;
use elastocap_springs::sweep::SweepOptions;
use elastocap_springs::{
    BendingReference, Conventions, Material, SpringConstant, SurfaceModel, SurfaceStiffness,
};
use serde::{Deserialize, Serialize};

use crate::ArgError;
use crate::error::{SceneError, flags};

/// μ of the meshed ball, used for γ̃_R = γ/(μR) when the scene gives no `continuum.mu`: the
/// paper's "independent measurement of μ for the meshed sphere used in simulation places
/// μ ≈ 4" (Methods, "Numerical Methods"; the dimensional estimate k_m/a³ of
/// Eq. DimensionalAnalysis gives 1.6 at a = 0.2, the paper says ≈ 5).
pub const PAPER_MU: f64 = 4.0;

/// A scene: everything one run needs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// The mesh: a file or a generated ball.
    pub mesh: MeshSpec,
    /// The microscopic parameters k_m, α_m, κ_m, B_m.
    pub material: MaterialSpec,
    /// The λ_m grid of the continuation.
    pub activity: Activity,
    /// The relaxation at each step.
    #[serde(default)]
    pub solver: Solver,
    /// The conventions the paper leaves open.
    #[serde(default)]
    pub conventions: ConventionsSpec,
    /// The mapping to the continuum: μ and the nominal edge a.
    #[serde(default)]
    pub continuum: Continuum,
    /// Which optional outputs to write.
    #[serde(default)]
    pub outputs: Outputs,
}

/// `mesh`: exactly one of `file` and `ball`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshSpec {
    /// A gmsh MSH 4.1 (`.msh`) or VTU (`.vtu`) file of tetrahedra, relative to the scene file's
    /// directory unless absolute.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// A disordered ball ([`elastocap_mesh::ball`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ball: Option<BallSpec>,
}

/// `mesh.ball`: radius, exactly one of `edge` and `vertices`, seed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BallSpec {
    /// Radius R (default 1, the paper's spatial unit).
    #[serde(default = "one")]
    pub radius: f64,
    /// Mean edge length a of the mesh.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub edge: Option<f64>,
    /// About this many vertices instead of an edge ([`elastocap_mesh::edge_for_vertices`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertices: Option<usize>,
    /// Seed of the random point placement (default 1).
    #[serde(default = "one_u64")]
    pub seed: u64,
}

fn one() -> f64 {
    1.0
}
fn one_u64() -> u64 {
    1
}
fn yes() -> bool {
    true
}

/// `material`: the parameters of Eq. MicroscopicEnergy ([`Material`]), all required.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialSpec {
    /// Spring constant k_m > 0 (Eq. MicroscopicEnergySpring).
    pub k_m: f64,
    /// Mooney–Rivlin nonlinearity α_m ∈ [0, 1] of the bulk springs.
    pub alpha_m: f64,
    /// Bending constant κ_m ≥ 0 (Eq. DiscreteBending).
    pub kappa_m: f64,
    /// Volume penalty B_m ≥ 0 (Eq. VolumeConstraint).
    pub b_m: f64,
}

impl From<MaterialSpec> for Material {
    fn from(m: MaterialSpec) -> Self {
        Material {
            k_m: m.k_m,
            alpha_m: m.alpha_m,
            kappa_m: m.kappa_m,
            b_m: m.b_m,
        }
    }
}

/// `activity`: the continuation in λ_m ([`SweepOptions`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Activity {
    /// The grid from, from ∓ step, ..., to (inclusive).
    pub lambda_m: LambdaGrid,
    /// Sweep back to `from` after reaching `to` (hysteresis; default false).
    #[serde(default)]
    pub back: bool,
    /// Smallest automatic sub-step when a relaxation does not converge (default the step
    /// times [`SweepOptions::default`]'s min_step/step).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_step: Option<f64>,
    /// Change of the fitted λ between two solves that triggers a finer sub-step (default that
    /// of [`SweepOptions::default`]).
    #[serde(default = "default_jump")]
    pub max_shape_jump: f64,
    /// How many times a step is halved to localise a shape jump (default that of
    /// [`SweepOptions::default`]; 0 disables).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub jump_refinements: Option<u32>,
    /// End the sweep at the first snap-through (default false).
    #[serde(default)]
    pub stop_after_snap: bool,
}

fn default_jump() -> f64 {
    SweepOptions::default().max_shape_jump
}

/// `activity.lambda_m`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LambdaGrid {
    /// First λ_m (usually 1, the passive ball).
    pub from: f64,
    /// Last λ_m.
    pub to: f64,
    /// Spacing (> 0).
    pub step: f64,
}

/// `solver`: the Newton relaxation at each step ([`NewtonOptions`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Solver {
    /// Stop when ‖g‖∞ over the free dofs is at or below this (default 1e-8).
    pub gradient_tol: f64,
    /// Newton steps per relaxation (default 200).
    pub max_iterations: usize,
    /// Estimate the lowest eigenvalue of the reduced Hessian at each step (default true).
    pub lowest_eigenvalue: bool,
    /// Refuse line-search steps that invert a cell (default false;
    /// [`NewtonOptions::keep_orientation`]).
    pub keep_orientation: bool,
}

impl Default for Solver {
    fn default() -> Self {
        let n = NewtonOptions::default();
        Solver {
            gradient_tol: n.gradient_tol,
            max_iterations: n.max_iterations,
            lowest_eigenvalue: n.lowest_eigenvalue,
            keep_orientation: n.keep_orientation,
        }
    }
}

/// `conventions.spring_constant` ([`SpringConstant`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SpringConstantName {
    /// k = k_m for every spring (the paper's text).
    Uniform,
    /// k = k_m (ℓ/ā)².
    RestLengthSquared,
}

/// `conventions.surface_stiffness` ([`SurfaceStiffness`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SurfaceStiffnessName {
    /// The pre-stressed rest length r₀/λ_m sets the constant.
    #[serde(rename = "prestressed_rest_length")]
    PreStressedRestLength,
    /// The undeformed length r₀ sets it.
    #[serde(rename = "undeformed_length")]
    UndeformedLength,
}

/// `conventions.surface_model` ([`SurfaceModel`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SurfaceModelName {
    /// Surface springs with rest length r₀/λ_m (the paper's text).
    #[serde(rename = "prestressed")]
    PreStressed,
    /// Springs at rest plus an area tension.
    #[serde(rename = "area_tension")]
    AreaTension,
}

/// `conventions.bending_reference` ([`BendingReference`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BendingReferenceName {
    /// κ_m(1 − n_α·n_β), Eq. DiscreteBending as printed.
    Flat,
    /// κ_m(1 − cos(θ − θ₀)), θ₀ from the undeformed mesh.
    Rest,
}

/// `conventions` ([`Conventions`]); each key defaults to [`Conventions::default`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ConventionsSpec {
    /// Per-spring constant.
    pub spring_constant: SpringConstantName,
    /// Surface-spring stiffness under `rest_length_squared`.
    pub surface_stiffness: SurfaceStiffnessName,
    /// The active surface.
    pub surface_model: SurfaceModelName,
    /// The reference angle of the bending term.
    pub bending_reference: BendingReferenceName,
}

impl From<Conventions> for ConventionsSpec {
    fn from(c: Conventions) -> Self {
        ConventionsSpec {
            spring_constant: match c.spring_constant {
                SpringConstant::Uniform => SpringConstantName::Uniform,
                SpringConstant::RestLengthSquared => SpringConstantName::RestLengthSquared,
            },
            surface_stiffness: match c.surface_stiffness {
                SurfaceStiffness::PreStressedRestLength => {
                    SurfaceStiffnessName::PreStressedRestLength
                }
                SurfaceStiffness::UndeformedLength => SurfaceStiffnessName::UndeformedLength,
            },
            surface_model: match c.surface_model {
                SurfaceModel::PreStressed => SurfaceModelName::PreStressed,
                SurfaceModel::AreaTension => SurfaceModelName::AreaTension,
            },
            bending_reference: match c.bending_reference {
                BendingReference::Flat => BendingReferenceName::Flat,
                BendingReference::Rest => BendingReferenceName::Rest,
            },
        }
    }
}

impl From<ConventionsSpec> for Conventions {
    fn from(c: ConventionsSpec) -> Self {
        Conventions {
            spring_constant: match c.spring_constant {
                SpringConstantName::Uniform => SpringConstant::Uniform,
                SpringConstantName::RestLengthSquared => SpringConstant::RestLengthSquared,
            },
            surface_stiffness: match c.surface_stiffness {
                SurfaceStiffnessName::PreStressedRestLength => {
                    SurfaceStiffness::PreStressedRestLength
                }
                SurfaceStiffnessName::UndeformedLength => SurfaceStiffness::UndeformedLength,
            },
            surface_model: match c.surface_model {
                SurfaceModelName::PreStressed => SurfaceModel::PreStressed,
                SurfaceModelName::AreaTension => SurfaceModel::AreaTension,
            },
            bending_reference: match c.bending_reference {
                BendingReferenceName::Flat => BendingReference::Flat,
                BendingReferenceName::Rest => BendingReference::Rest,
            },
        }
    }
}

impl Default for ConventionsSpec {
    fn default() -> Self {
        Conventions::default().into()
    }
}

/// `continuum`: the mapping of the run onto the continuum theory's axes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Continuum {
    /// Shear modulus μ of the meshed ball in γ̃_R = γ/(μR) (default [`PAPER_MU`]).
    #[serde(default = "paper_mu")]
    pub mu: f64,
    /// Nominal edge a of Eq. lambdamtogamma (default `mesh.ball.edge`, else the mesh's mean
    /// edge).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub edge: Option<f64>,
}

fn paper_mu() -> f64 {
    PAPER_MU
}

impl Default for Continuum {
    fn default() -> Self {
        Continuum {
            mu: PAPER_MU,
            edge: None,
        }
    }
}

/// `outputs`: the optional outputs (`series.csv` and `series.json` are always written).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Outputs {
    /// A VTU snapshot per step (default true).
    #[serde(default = "yes")]
    pub vtu: bool,
    /// `series.png` and `series.svg` (default true).
    #[serde(default = "yes")]
    pub png: bool,
    /// The relaxation as a movie: `series.pvd`, `frame_NNNN.png`, `movie.gif` (default false;
    /// needs `vtu`).
    #[serde(default)]
    pub movie: bool,
}

impl Default for Outputs {
    fn default() -> Self {
        Outputs {
            vtu: true,
            png: true,
            movie: false,
        }
    }
}

/// Where the mesh comes from, after checking `mesh`.
#[derive(Debug, Clone, PartialEq)]
pub enum MeshSource {
    /// A file, its path resolved against the scene's directory.
    File(PathBuf),
    /// A ball of `radius` with mean edge `edge` (given, or chosen for `vertices`).
    Ball {
        /// Radius.
        radius: f64,
        /// The edge passed to the mesher.
        edge: f64,
        /// Whether `edge` was given (not chosen for a vertex count).
        edge_given: bool,
        /// Seed.
        seed: u64,
    },
}

impl Scene {
    /// Reads and parses a scene file. Errors are [`SceneError`]s (exit status 2) naming the field
    /// path and, for JSON errors, the line and column.
    pub fn load(path: &Path) -> anyhow::Result<Scene> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| SceneError::file(format!("cannot read the scene file: {e}")))?;
        Scene::parse(&text)
    }

    /// Parses a scene from JSON text.
    pub fn parse(text: &str) -> anyhow::Result<Scene> {
        // serde would fill a struct from an array by position; a scene has no arrays at all,
        // so one anywhere is a mistake, named by its path.
        let value: serde_json::Value = serde_json::from_str(text)
            .map_err(|e| SceneError::file(format!("not a valid JSON scene: {e}")))?;
        if !value.is_object() {
            return Err(
                SceneError::file("not a valid JSON scene: the file is not a JSON object").into(),
            );
        }
        if let Some(path) = first_array(&value, String::new()) {
            return Err(SceneError::field(
                path,
                format!(
                    "a JSON array, where the scene expects an object or a single value (lists \
                     are allowed only for the grid parameters {})",
                    GRID_KEYS.join(", ")
                ),
            )
            .into());
        }
        let mut de = serde_json::Deserializer::from_str(text);
        let scene: Scene = serde_path_to_error::deserialize(&mut de).map_err(|e| {
            let path = e.path().to_string();
            let inner = e.into_inner();
            if path == "." {
                SceneError::file(format!("not a valid JSON scene: {inner}"))
            } else if inner.is_syntax() || inner.is_eof() {
                // The text is valid JSON (parsed above): serde_json says "expected value" for a
                // number or a boolean where a name (an enum) is expected. Name the key.
                SceneError::field(path, format!("a value of the wrong type ({inner})"))
            } else {
                SceneError::field(path, inner.to_string())
            }
        })?;
        de.end()
            .map_err(|e| SceneError::file(format!("not a valid JSON scene: {e}")))?;
        Ok(scene)
    }

    /// Checks every value that can be checked without building the mesh: the material, the λ_m
    /// grid, the solver, the continuum mapping, and which mesh is asked for (the file exists).
    /// Returns where the mesh comes from. `dir` is the scene file's directory.
    pub fn check(&self, dir: &Path) -> anyhow::Result<MeshSource> {
        let m = Material::from(self.material);
        m.validate().map_err(|e| {
            flags(
                e,
                &[
                    ("k_m", "material.k_m", &m.k_m),
                    ("alpha_m", "material.alpha_m", &m.alpha_m),
                    ("kappa_m", "material.kappa_m", &m.kappa_m),
                    ("b_m", "material.b_m", &m.b_m),
                ],
            )
        })?;
        let s = self.sweep_options();
        let g = self.activity.lambda_m;
        s.validate().map_err(|e| {
            flags(
                e,
                &[
                    ("lambda_m.from", "activity.lambda_m.from", &g.from),
                    ("lambda_m.to", "activity.lambda_m.to", &g.to),
                    ("lambda_m.step", "activity.lambda_m.step", &g.step),
                    ("min_step", "activity.min_step", &s.min_step),
                    (
                        "jump_refinements",
                        "activity.jump_refinements",
                        &s.jump_refinements,
                    ),
                    (
                        "max_shape_jump",
                        "activity.max_shape_jump",
                        &s.max_shape_jump,
                    ),
                ],
            )
        })?;
        let n = &s.newton;
        n.validate(0).map_err(|e| {
            flags(
                e,
                &[
                    ("gradient_tol", "solver.gradient_tol", &n.gradient_tol),
                    ("max_iterations", "solver.max_iterations", &n.max_iterations),
                ],
            )
        })?;
        let mu = self.continuum.mu;
        if !(mu > 0.0 && mu.is_finite()) {
            return Err(
                ArgError::new("continuum.mu", mu.to_string(), "a finite number > 0").into(),
            );
        }
        if let Some(a) = self.continuum.edge
            && !(a > 0.0 && a.is_finite())
        {
            return Err(
                ArgError::new("continuum.edge", a.to_string(), "a finite number > 0").into(),
            );
        }
        if self.outputs.movie && !self.outputs.vtu {
            return Err(SceneError::field(
                "outputs.movie",
                "needs outputs.vtu true (the movie is made from the step VTU files)",
            )
            .into());
        }
        self.mesh_source(dir)
    }

    fn mesh_source(&self, dir: &Path) -> anyhow::Result<MeshSource> {
        match (&self.mesh.file, &self.mesh.ball) {
            (Some(file), None) => {
                let path = dir.join(file);
                let ext = path
                    .extension()
                    .and_then(|e| e.to_str())
                    .map(str::to_ascii_lowercase);
                if !matches!(ext.as_deref(), Some("msh" | "vtu")) {
                    return Err(ArgError::new(
                        "mesh.file",
                        path.display().to_string(),
                        "a gmsh MSH 4.1 file (.msh) or a VTU file (.vtu)",
                    )
                    .into());
                }
                if !path.is_file() {
                    return Err(SceneError::field(
                        "mesh.file",
                        format!("no such file: {}", path.display()),
                    )
                    .into());
                }
                Ok(MeshSource::File(path))
            }
            (None, Some(b)) => {
                let solid = elastocap_mesh::Solid::Ball { radius: b.radius };
                // The edge itself is checked by the mesher (0 < edge ≤ radius), which names it.
                solid
                    .validate()
                    .map_err(|e| flags(e, &[("radius", "mesh.ball.radius", &b.radius)]))?;
                let n = b.vertices.unwrap_or(0);
                let edge_given = b.edge.unwrap_or(f64::NAN);
                let table: [crate::error::Flag; 3] = [
                    ("radius", "mesh.ball.radius", &b.radius),
                    ("edge", "mesh.ball.edge", &edge_given),
                    ("vertices", "mesh.ball.vertices", &n),
                ];
                let edge = match (b.edge, b.vertices) {
                    (Some(edge), None) => edge,
                    (None, Some(n)) => elastocap_mesh::edge_for_vertices(&solid, n)
                        .map_err(|e| flags(e, &table))?,
                    _ => {
                        return Err(SceneError::field(
                            "mesh.ball",
                            "give exactly one of mesh.ball.edge and mesh.ball.vertices",
                        )
                        .into());
                    }
                };
                Ok(MeshSource::Ball {
                    radius: b.radius,
                    edge,
                    edge_given: b.edge.is_some(),
                    seed: b.seed,
                })
            }
            _ => {
                Err(SceneError::field("mesh", "give exactly one of mesh.file and mesh.ball").into())
            }
        }
    }

    /// The sweep settings of the scene (`activity`, `solver`); what the scene does not set is
    /// [`SweepOptions::default`]'s (`min_step` scaled with the step).
    // Options the scene does not name come from the default, also those added later.
    #[allow(clippy::needless_update)]
    pub fn sweep_options(&self) -> SweepOptions {
        let g = self.activity.lambda_m;
        let d = SweepOptions::default();
        SweepOptions {
            from: g.from,
            to: g.to,
            step: g.step,
            min_step: self
                .activity
                .min_step
                .unwrap_or(g.step * (d.min_step / d.step)),
            max_shape_jump: self.activity.max_shape_jump,
            jump_refinements: self.activity.jump_refinements.unwrap_or(d.jump_refinements),
            stop_after_snap: self.activity.stop_after_snap,
            back: self.activity.back,
            newton: NewtonOptions {
                gradient_tol: self.solver.gradient_tol,
                max_iterations: self.solver.max_iterations,
                fixed: Vec::new(),
                lowest_eigenvalue: self.solver.lowest_eigenvalue,
                keep_orientation: self.solver.keep_orientation,
                ..NewtonOptions::default()
            },
            ..d
        }
    }
}

/// The dotted path of the first array in `v`, if any.
fn first_array(v: &serde_json::Value, path: String) -> Option<String> {
    match v {
        serde_json::Value::Array(_) => Some(path),
        serde_json::Value::Object(m) => m.iter().find_map(|(k, v)| {
            let p = if path.is_empty() {
                k.clone()
            } else {
                format!("{path}.{k}")
            };
            first_array(v, p)
        }),
        _ => None,
    }
}

/// Reads a mesh file by its extension; errors name `mesh.file` (a bad file is bad input).
pub fn read_mesh(path: &Path) -> anyhow::Result<elastocap_mesh::TetMesh> {
    let is_msh = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("msh"));
    let read = if is_msh {
        elastocap_mesh::TetMesh::read_msh(path)
    } else {
        elastocap_mesh::TetMesh::read_vtu(path)
    };
    read.map_err(|e| {
        let what = match e {
            elastocap_mesh::Error::Io { source, .. } => format!("cannot read it: {source}"),
            other => other.to_string(),
        };
        SceneError::field("mesh.file", format!("{}: {what}", path.display()))
    })
    .with_context(|| "reading the mesh".to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    const QUICK: &str = r#"{
        "mesh": {"ball": {"radius": 1, "edge": 0.5, "seed": 1}},
        "material": {"k_m": 0.013, "alpha_m": 0, "kappa_m": 2.5, "b_m": 5e4},
        "activity": {"lambda_m": {"from": 1, "to": 0.8, "step": 0.1}}
    }"#;

    fn scene_err(text: &str) -> SceneError {
        let e = Scene::parse(text).unwrap_err();
        e.downcast_ref::<SceneError>()
            .cloned()
            .unwrap_or_else(|| panic!("{e:#}"))
    }

    #[test]
    fn defaults_are_the_libraries() {
        let s = Scene::parse(QUICK).unwrap();
        assert_eq!(Conventions::from(s.conventions), Conventions::default());
        let o = s.sweep_options();
        let d = SweepOptions::default();
        assert_eq!(o.newton, d.newton);
        assert_eq!(o.max_shape_jump, d.max_shape_jump);
        assert_eq!(o.min_step, 0.1 * (d.min_step / d.step));
        assert_eq!(o.jump_refinements, d.jump_refinements);
        assert!(!o.stop_after_snap);
        assert_eq!(s.continuum.mu, PAPER_MU);
        assert!(s.outputs.vtu && s.outputs.png && !s.activity.back);
        assert_eq!(
            s.check(Path::new(".")).unwrap(),
            MeshSource::Ball {
                radius: 1.0,
                edge: 0.5,
                edge_given: true,
                seed: 1
            }
        );
        // The echo parses back to the same scene.
        let echo = serde_json::to_string(&s).unwrap();
        assert_eq!(Scene::parse(&echo).unwrap(), s);
    }

    #[test]
    fn convention_names_round_trip() {
        let all = r#"{"spring_constant": "rest_length_squared",
            "surface_stiffness": "undeformed_length", "surface_model": "area_tension",
            "bending_reference": "rest"}"#;
        let c: ConventionsSpec = serde_json::from_str(all).unwrap();
        let back = ConventionsSpec::from(Conventions::from(c));
        assert_eq!(back, c);
        assert_eq!(
            serde_json::to_value(c).unwrap(),
            serde_json::from_str::<serde_json::Value>(all).unwrap()
        );
        let d = serde_json::to_value(ConventionsSpec::default()).unwrap();
        assert_eq!(d["surface_stiffness"], "prestressed_rest_length");
        assert_eq!(d["surface_model"], "prestressed");
    }

    #[test]
    fn errors_name_the_field_path() {
        let e = scene_err(&QUICK.replace("\"k_m\"", "\"k_mm\""));
        assert_eq!(e.field.as_deref(), Some("material.k_mm"), "{e}");
        assert!(e.what.contains("line 3 column"), "{e}");
        let e = scene_err(&QUICK.replace("\"step\": 0.1", "\"step\": \"0.1\""));
        assert_eq!(e.field.as_deref(), Some("activity.lambda_m.step"), "{e}");
        let e = scene_err(&QUICK.replace("\"b_m\": 5e4", "\"b_n\": 5e4"));
        assert!(e.to_string().contains("b_n"), "{e}");
        let e = scene_err(&QUICK.replace("0.8,", "0.8"));
        assert_eq!(e.field, None);
        assert!(e.what.contains("line 4 column"), "{e}");
        let e = scene_err(&format!("{QUICK} x"));
        assert!(e.what.contains("trailing"), "{e}");
        // No filling structs by position.
        let e = scene_err(&QUICK.replace(
            r#"{"k_m": 0.013, "alpha_m": 0, "kappa_m": 2.5, "b_m": 5e4}"#,
            "[0.013, 0, 2.5, 5e4]",
        ));
        assert_eq!(e.field.as_deref(), Some("material"), "{e}");
        assert_eq!(scene_err("[1, 2]").field, None);
    }

    #[test]
    fn solver_keys_reach_the_newton_options() {
        let s = Scene::parse(&QUICK.replace(
            "\"material\"",
            "\"solver\": {\"max_iterations\": 40, \"keep_orientation\": true}, \"material\"",
        ))
        .unwrap();
        let n = s.sweep_options().newton;
        assert!(n.keep_orientation && n.max_iterations == 40);
        let n = Scene::parse(QUICK).unwrap().sweep_options().newton;
        assert!(!n.keep_orientation && n.max_iterations == 200);
    }

    #[test]
    fn values_out_of_range_name_the_field() {
        let check = |text: String| {
            let e = Scene::parse(&text)
                .unwrap()
                .check(Path::new("."))
                .unwrap_err();
            e.downcast_ref::<ArgError>()
                .cloned()
                .unwrap_or_else(|| panic!("{e:#}"))
        };
        let e = check(QUICK.replace("\"k_m\": 0.013", "\"k_m\": -1"));
        assert_eq!((e.flag.as_str(), e.value.as_str()), ("material.k_m", "-1"));
        let e = check(QUICK.replace("\"step\": 0.1", "\"step\": 0"));
        assert_eq!(
            (e.flag.as_str(), e.value.as_str()),
            ("activity.lambda_m.step", "0")
        );
        let e = check(QUICK.replace("\"from\": 1", "\"from\": 2"));
        assert_eq!(e.flag, "activity.lambda_m.from");
        let e = check(QUICK.replace(
            "\"material\"",
            "\"solver\": {\"gradient_tol\": 0}, \"material\"",
        ));
        assert_eq!(e.flag, "solver.gradient_tol");
        let e = check(QUICK.replace("\"material\"", "\"continuum\": {\"mu\": -4}, \"material\""));
        assert_eq!(e.flag, "continuum.mu");
        let e = check(QUICK.replace("\"radius\": 1", "\"radius\": 0"));
        assert_eq!(e.flag, "mesh.ball.radius");
        let both = QUICK.replace("\"edge\": 0.5", "\"edge\": 0.5, \"vertices\": 100");
        let e = Scene::parse(&both)
            .unwrap()
            .check(Path::new("."))
            .unwrap_err();
        let e = e.downcast_ref::<SceneError>().unwrap();
        assert_eq!(e.field.as_deref(), Some("mesh.ball"));
    }
}
