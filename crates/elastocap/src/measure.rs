//! `elastocap measure SCENE.json`: the continuum moduli of the meshed ball measured on the mesh
//! itself ([`elastocap_springs::measure`]), each beside the paper's estimate and its equation:
//! μ and B over mesh seeds, the surface stress γ(λ_m) and area modulus of the pre-stressed
//! surface, κ and κ_G of the surface triangulation on cylinders and spheres, the faceting of the
//! rest mesh, and α̃ from the finite-stretch response against Mooney–Rivlin.
//!
//! Size: the scene schema, its checks, the measurements' table rows and the output form one
//! subcommand; splitting them would scatter one contract.
//!
//! The scene is a run scene's `mesh`, `material`, `conventions`, `continuum` and `solver` keys
//! (`activity` and `outputs` are accepted and ignored, so a run scene can be measured as it is)
//! plus the optional `measure` key (`docs/scenes.md`). Prints a table (text) or one JSON object
//! (`--json`); `--out DIR` also writes `measure.json` and `measure.csv`.

use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::Context as _;
use clap::Args;
use elastocap_mesh::TetMesh;
use elastocap_springs::continuum::{dimensional_bulk, dimensional_mu};
use elastocap_springs::measure::{
    BendingOptions, Spread, SurfacePatch, affine_bulk_modulus, measure_bending, measure_moduli,
    measure_nonlinearity, rest_faceting, surface_stress,
};
use elastocap_springs::{Conventions, Material, Model};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};

use crate::command::{Global, Run};
use crate::error::{SceneError, flags};
use crate::run::atomic;
use crate::run::scene::{
    Continuum, ConventionsSpec, MaterialSpec, MeshSource, MeshSpec, Scene, Solver, read_mesh,
};
use crate::{ArgError, Output};

/// Arguments of `elastocap measure`.
#[derive(Debug, Args)]
pub struct MeasureArgs {
    /// The scene: a JSON file with mesh, material, conventions and an optional `measure` key
    /// (docs/scenes.md; example scenes/measure-quick.json)
    pub scene: PathBuf,
    /// Also write measure.json and measure.csv into this directory
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// A measure scene: a run scene's keys, `measure` added, `activity` and `outputs` ignored.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeasureScene {
    /// The mesh (as in `elastocap run`).
    pub mesh: MeshSpec,
    /// The microscopic parameters k_m, α_m, κ_m, B_m.
    pub material: MaterialSpec,
    /// The conventions the paper leaves open.
    #[serde(default)]
    pub conventions: ConventionsSpec,
    /// The nominal edge a of Eqs. DimensionalAnalysis and lambdamtogamma (`continuum.edge`).
    #[serde(default)]
    pub continuum: Continuum,
    /// The relaxations' tolerance (`solver.gradient_tol`; the rest is not used).
    #[serde(default)]
    pub solver: Solver,
    /// A run scene's continuation: accepted, not used.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub activity: Option<Value>,
    /// A run scene's outputs: accepted, not used.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outputs: Option<Value>,
    /// What to measure.
    #[serde(default)]
    pub measure: MeasureSpec,
}

/// `measure`: seeds, strain amplitudes, radii, λ_m values, stretches.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MeasureSpec {
    /// Mesh seeds of `mesh.ball` (default: `mesh.ball.seed` and the next two); a `mesh.file` is
    /// one mesh.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seeds: Option<Vec<u64>>,
    /// Strain amplitudes of the small deformations for μ and B (each 0 < ε < 0.2).
    pub strains: Vec<f64>,
    /// Activities λ_m at which γ and the area modulus are measured (each 1e-3 ≤ λ_m ≤ 1.5, the model's range).
    pub lambda_m: Vec<f64>,
    /// Cylinder and sphere radii, in units of the ball's radius (at least two distinct).
    pub radii: Vec<f64>,
    /// Cylinder axis directions (1 to 360).
    pub axes: usize,
    /// Half-angle of the six surface caps, degrees (0 < angle ≤ 120).
    pub cap_angle_deg: f64,
    /// Spheroidal stretches λ of the α̃ fit (each in [0.5, 2], 0.005 away from 1; at least
    /// two distinct).
    pub stretches: Vec<f64>,
}

impl Default for MeasureSpec {
    fn default() -> Self {
        MeasureSpec {
            seeds: None,
            strains: vec![0.01],
            lambda_m: vec![1.0, 0.8, 0.6, 0.45],
            radii: BendingOptions::default().radii,
            axes: BendingOptions::default().axes,
            cap_angle_deg: 90.0,
            stretches: vec![0.7, 0.8, 0.9, 0.95, 1.05, 1.15, 1.3, 1.5],
        }
    }
}

impl MeasureScene {
    /// Parses a scene from JSON text: errors name the field path (exit status 2).
    pub fn parse(text: &str) -> anyhow::Result<MeasureScene> {
        let value: Value = serde_json::from_str(text)
            .map_err(|e| SceneError::file(format!("not a valid JSON scene: {e}")))?;
        let Some(obj) = value.as_object() else {
            return Err(
                SceneError::file("not a valid JSON scene: the file is not a JSON object").into(),
            );
        };
        // Lists belong in `measure` only (serde would fill a struct from an array by position).
        for (k, v) in obj.iter().filter(|(k, _)| k.as_str() != "measure") {
            if let Some(path) = first_array(v, k.clone()) {
                return Err(SceneError::field(
                    path,
                    "a JSON array, where the scene expects an object or a single value (lists \
                     are allowed only in measure: seeds, strains, lambda_m, radii, stretches)",
                )
                .into());
            }
        }
        let mut de = serde_json::Deserializer::from_str(text);
        let scene: MeasureScene = serde_path_to_error::deserialize(&mut de).map_err(|e| {
            let path = e.path().to_string();
            let inner = e.into_inner();
            if path == "." || inner.is_syntax() || inner.is_eof() {
                SceneError::file(format!("not a valid JSON scene: {inner}"))
            } else {
                SceneError::field(path, inner.to_string())
            }
        })?;
        Ok(scene)
    }

    /// Checks every value before any work: the material, the tolerance, the nominal edge, the
    /// mesh, and the `measure` lists. Returns the mesh source and the seeds.
    pub fn check(&self, dir: &Path) -> anyhow::Result<(MeshSource, Vec<u64>)> {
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
        let tol = self.solver.gradient_tol;
        if !(tol > 0.0 && tol.is_finite()) {
            return Err(ArgError::new(
                "solver.gradient_tol",
                tol.to_string(),
                "a finite number > 0",
            )
            .into());
        }
        if let Some(a) = self.continuum.edge
            && !(a > 0.0 && a.is_finite())
        {
            return Err(
                ArgError::new("continuum.edge", a.to_string(), "a finite number > 0").into(),
            );
        }
        // The run scene's mesh check, through a run scene with a dummy continuation.
        let probe = Scene {
            mesh: self.mesh.clone(),
            material: self.material,
            activity: serde_json::from_value(
                json!({"lambda_m": {"from": 1, "to": 0.9, "step": 0.1}}),
            )
            .map_err(|e| anyhow::anyhow!("internal scene probe: {e}"))?,
            solver: Solver::default(),
            conventions: self.conventions,
            continuum: Continuum::default(),
            outputs: Default::default(),
        };
        let source = probe.check(dir)?;
        let s = &self.measure;
        let list = |field: &'static str, v: &[f64], ok: &dyn Fn(f64) -> bool, allowed: &str| {
            if v.is_empty() {
                return Err(ArgError::new(
                    field,
                    "[]",
                    format!("a non-empty list of {allowed}"),
                ));
            }
            match v.iter().find(|x| !ok(**x)) {
                Some(x) => Err(ArgError::new(field, x.to_string(), allowed.to_string())),
                None => Ok(()),
            }
        };
        list(
            "measure.strains",
            &s.strains,
            &|x| x > 0.0 && x < 0.2,
            "strain amplitudes 0 < ε < 0.2",
        )?;
        list(
            "measure.lambda_m",
            &s.lambda_m,
            &|x| (elastocap_springs::LAMBDA_M_MIN..=elastocap_springs::LAMBDA_M_MAX).contains(&x),
            "activities 1e-3 ≤ λ_m ≤ 1.5 (the model's range)",
        )?;
        list(
            "measure.radii",
            &s.radii,
            &|x| x > 0.0 && x.is_finite(),
            "radii > 0 in units of the ball radius, at least two distinct",
        )?;
        if distinct(&s.radii) < 2 {
            return Err(SceneError::field(
                "measure.radii",
                "give at least two distinct radii (κ and its O(1/R⁴) correction are fitted)",
            )
            .into());
        }
        if s.axes == 0 || s.axes > 360 {
            return Err(ArgError::new("measure.axes", s.axes.to_string(), "1 to 360 axes").into());
        }
        if !(s.cap_angle_deg > 0.0 && s.cap_angle_deg <= 120.0) {
            return Err(ArgError::new(
                "measure.cap_angle_deg",
                s.cap_angle_deg.to_string(),
                "0 < angle ≤ 120 degrees",
            )
            .into());
        }
        list(
            "measure.stretches",
            &s.stretches,
            &|x| (0.5..=2.0).contains(&x) && (x - 1.0).abs() >= 0.005,
            "stretches in [0.5, 2], at least 0.005 away from 1",
        )?;
        if distinct(&s.stretches) < 2 {
            return Err(SceneError::field(
                "measure.stretches",
                "give at least two distinct stretches (μ and α̃ are fitted)",
            )
            .into());
        }
        let seeds = match (&source, &s.seeds) {
            (MeshSource::File(_), Some(_)) => {
                return Err(SceneError::field(
                    "measure.seeds",
                    "seeds need mesh.ball (a mesh file is one mesh)",
                )
                .into());
            }
            (MeshSource::File(_), None) => Vec::new(),
            (MeshSource::Ball { seed, .. }, None) => {
                vec![*seed, seed.wrapping_add(1), seed.wrapping_add(2)]
            }
            (MeshSource::Ball { .. }, Some(v)) => {
                let mut d = v.clone();
                d.sort_unstable();
                d.dedup();
                if v.is_empty() || d.len() != v.len() {
                    return Err(SceneError::field(
                        "measure.seeds",
                        "give a non-empty list of distinct seeds",
                    )
                    .into());
                }
                v.clone()
            }
        };
        Ok((source, seeds))
    }
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

fn distinct(v: &[f64]) -> usize {
    let mut d = v.to_vec();
    d.sort_by(f64::total_cmp);
    d.dedup();
    d.len()
}

/// The dotted path of the first array in `v`, if any.
fn first_array(v: &Value, path: String) -> Option<String> {
    match v {
        Value::Array(_) => Some(path),
        Value::Object(m) => m
            .iter()
            .find_map(|(k, v)| first_array(v, format!("{path}.{k}"))),
        _ => None,
    }
}

/// One row of the table and the CSV.
#[derive(Debug, Clone, Serialize)]
pub struct Row {
    /// What was measured, with its conditions.
    pub quantity: String,
    /// Its symbol.
    pub symbol: String,
    /// Mean over the seeds.
    pub value: f64,
    /// Standard deviation over the seeds (`None` for one mesh).
    pub error: Option<f64>,
    /// The per-seed values.
    pub values: Vec<f64>,
    /// The paper's estimate (`None` where it gives none).
    pub paper: Option<f64>,
    /// The regular lattice's value (`None` where there is none).
    pub lattice: Option<f64>,
    /// The paper's equation the estimate comes from.
    pub equation: String,
}

fn row(
    quantity: String,
    symbol: &str,
    s: &Spread,
    paper: Option<f64>,
    lattice: Option<f64>,
    equation: &str,
) -> Row {
    Row {
        quantity,
        symbol: symbol.into(),
        value: s.mean,
        error: s.std,
        values: s.values.clone(),
        paper,
        lattice,
        equation: equation.into(),
    }
}

fn spread(v: Vec<f64>) -> anyhow::Result<Spread> {
    Spread::new(v).map_err(|e| anyhow::anyhow!("{e}"))
}

/// Mean radius of the boundary vertices about their centroid.
fn boundary_radius(mesh: &TetMesh) -> anyhow::Result<f64> {
    let b = mesh.topology()?.boundary_vertices;
    let n = b.len().max(1) as f64;
    let mut c = [0.0; 3];
    for &i in &b {
        for (ck, xk) in c.iter_mut().zip(mesh.vertices[i]) {
            *ck += xk / n;
        }
    }
    Ok(b.iter()
        .map(|&i| elastocap_mesh::vec3::norm(elastocap_mesh::vec3::sub(mesh.vertices[i], c)))
        .sum::<f64>()
        / n)
}

/// Everything measured.
pub struct Measured {
    /// The rows of the table.
    pub rows: Vec<Row>,
    /// The details (per seed) as JSON.
    pub details: Value,
    /// Every relaxation converged.
    pub converged: bool,
}

/// Runs every measurement of `scene` on `meshes`.
pub fn measure(
    scene: &MeasureScene,
    meshes: &[TetMesh],
    nominal_edge: f64,
) -> anyhow::Result<Measured> {
    let material = Material::from(scene.material);
    let conv = Conventions::from(scene.conventions);
    let tol = scene.solver.gradient_tol;
    let spec = &scene.measure;
    let a = nominal_edge;
    let mut rows = Vec::new();
    let mut converged = true;
    let mut details = serde_json::Map::new();

    // μ and B.
    let mut moduli_json = Vec::new();
    for &eps in &spec.strains {
        let (mut mus, mut shears, mut bulks, mut affine) = (vec![], vec![], vec![], vec![]);
        for mesh in meshes {
            let m = measure_moduli(mesh, material, conv, eps, tol)
                .map_err(|e| flags(e, &[("strain", "measure.strains", &eps)]))?;
            converged &= m.runs.iter().all(|r| r.converged);
            mus.push(m.mu_spheroid);
            shears.push(m.mu_shear);
            bulks.push(m.bulk);
            affine.push(affine_bulk_modulus(mesh, material, conv)?);
        }
        let (mu, shear, bulk, aff) = (
            spread(mus)?,
            spread(shears)?,
            spread(bulks)?,
            spread(affine)?,
        );
        rows.push(row(
            format!("shear modulus, spheroidal stretch ε = {eps}, interior relaxed"),
            "μ",
            &mu,
            Some(dimensional_mu(material.k_m, a)),
            None,
            "DimensionalAnalysis (μ ~ k_m/a³; the paper measured μ ≈ 4)",
        ));
        rows.push(row(
            format!("shear modulus, simple shear ε = {eps}"),
            "μ_shear",
            &shear,
            Some(dimensional_mu(material.k_m, a)),
            None,
            "DimensionalAnalysis",
        ));
        rows.push(row(
            format!("effective bulk modulus, dilation ε = {eps}, interior relaxed"),
            "B",
            &bulk,
            Some(dimensional_bulk(material.b_m, a)),
            Some(aff.mean),
            "DimensionalAnalysis (B ~ B_m a³); lattice: affine sum (2B_m ΣV_t² + Σk/3)/V",
        ));
        moduli_json.push(
            json!({"strain": eps, "mu_spheroid": mu.values, "mu_shear": shear.values,
            "bulk": bulk.values, "bulk_affine": aff.values}),
        );
    }
    details.insert("moduli".into(), Value::Array(moduli_json));

    // γ(λ_m) and the area modulus at the undeformed mesh.
    let mut surf_json = Vec::new();
    for &lm in &spec.lambda_m {
        let (mut g, mut k, mut gl, mut kl, mut gp) = (vec![], vec![], vec![], vec![], vec![]);
        for mesh in meshes {
            let model = Model::new(mesh, material, conv, lm)
                .map_err(|e| flags(e, &[("lambda_m", "measure.lambda_m", &lm)]))?;
            let s = surface_stress(&model, model.rest_positions(), a)?;
            g.push(s.gamma);
            k.push(s.area_modulus);
            gl.push(s.gamma_lattice);
            kl.push(s.area_modulus_lattice);
            gp.push(s.gamma_paper);
        }
        let (g, k) = (spread(g)?, spread(k)?);
        rows.push(row(
            format!("surface stress dE/dA of the surface network, λ_m = {lm}"),
            "γ",
            &g,
            Some(-mean(&gp)),
            Some(mean(&gl)),
            "lambdamtogamma (printed |γ|, sign dilational); lattice √3k(1 − λ⁻³)/ℓ²",
        ));
        rows.push(row(
            format!("surface area modulus A d²E/dA², λ_m = {lm}"),
            "K_s",
            &k,
            None,
            Some(mean(&kl)),
            "— (lattice 3√3k/(2λ³ℓ²))",
        ));
        surf_json.push(
            json!({"lambda_m": lm, "gamma": g.values, "area_modulus": k.values,
            "gamma_lattice": gl, "area_modulus_lattice": kl, "gamma_paper_magnitude": gp}),
        );
    }
    details.insert("surface".into(), Value::Array(surf_json));

    // κ, κ_G and the faceting (only with bending).
    if material.kappa_m > 0.0 {
        let (mut kap, mut sph, mut kg, mut resid) = (vec![], vec![], vec![], vec![]);
        let mut fac_json = Vec::new();
        let (mut flat_rest, mut released, mut moved) = (vec![], vec![], vec![]);
        let mut kappa_at_r0 = Vec::new();
        for mesh in meshes {
            let r0 = boundary_radius(mesh)?;
            let caps = SurfacePatch::ball_caps(mesh, spec.cap_angle_deg.to_radians())?;
            let opts = BendingOptions {
                radii: spec.radii.iter().map(|r| r * r0).collect(),
                axes: spec.axes,
            };
            let b = measure_bending(&caps, material.kappa_m, &opts)?;
            kap.push(b.kappa.mean);
            sph.push(b.sphere_modulus.mean);
            kg.push(b.kappa_gaussian.mean);
            resid.push(b.fit_residual);
            // κ at the ball's own radius: the cylinders of radius R₀.
            let at: Vec<f64> = b
                .points
                .iter()
                .filter(|p| p.shape == "cylinder" && (p.radius - r0).abs() < 1e-12 * r0)
                .map(|p| p.modulus)
                .collect();
            if !at.is_empty() {
                kappa_at_r0.push(at.iter().sum::<f64>() / at.len() as f64);
            }
            let f = rest_faceting(mesh, material, conv, tol)?;
            converged &= f.converged;
            flat_rest.push(f.flat_energy_rest);
            released.push(f.energy_released);
            moved.push(f.max_displacement);
            fac_json.push(json!({
                "flat_energy_rest": f.flat_energy_rest,
                "flat_energy_lattice_sphere": f.flat_energy_lattice_sphere,
                "bending_energy_rest": f.bending_energy_rest,
                "gradient_inf_rest": f.gradient_inf_rest,
                "bending_energy_relaxed": f.bending_energy_relaxed,
                "energy_released": f.energy_released,
                "max_displacement_over_edge": f.max_displacement,
                "volume_change": f.volume_change,
                "converged": f.converged,
            }));
        }
        let km = material.kappa_m;
        let kappa = spread(kap)?;
        rows.push(row(
            "bending rigidity, cylinders of the surface caps fitted over radii".into(),
            "κ",
            &kappa,
            Some(elastocap_springs::continuum::paper_kappa(km)),
            Some(elastocap_springs::continuum::lattice_kappa(km)),
            "kappamtokappa (κ_m/(2√3)); lattice √3κ_m/2",
        ));
        if !kappa_at_r0.is_empty() {
            rows.push(row(
                "bending rigidity at the ball's own radius, 2R₀²e(R₀) on cylinders".into(),
                "κ(R₀)",
                &spread(kappa_at_r0)?,
                Some(elastocap_springs::continuum::paper_kappa(km)),
                Some(elastocap_springs::continuum::lattice_kappa(km)),
                "kappamtokappa",
            ));
        }
        rows.push(row(
            "Gaussian modulus, spheres minus twice the cylinders".into(),
            "κ_G",
            &spread(kg)?,
            Some(0.0),
            Some(elastocap_springs::continuum::lattice_kappa_gaussian(km)),
            "kappamtokappa (lumps κ_G into κ: 8πκ = 4πκ_m/√3); lattice −2κ_m/√3",
        ));
        rows.push(row(
            "sphere modulus 2κ + κ_G".into(),
            "2κ+κ_G",
            &spread(sph)?,
            Some(2.0 * elastocap_springs::continuum::paper_kappa(km)),
            Some(km / 3f64.sqrt()),
            "kappamtokappa (Boal: 4π(2κ+κ_G) = 4πκ_m/√3)",
        ));
        rows.push(row(
            "flat-reference bending energy of the undeformed ball".into(),
            "E_bend(rest)",
            &spread(flat_rest)?,
            Some(4.0 * PI * km / 3f64.sqrt()),
            Some(4.0 * PI * km / 3f64.sqrt()),
            "kappamtokappa (Boal's sphere 4πκ_m/√3)",
        ));
        rows.push(row(
            format!(
                "energy released relaxing the passive ball ({} reference)",
                match conv.bending_reference {
                    elastocap_springs::BendingReference::Flat => "flat",
                    elastocap_springs::BendingReference::Rest => "rest",
                }
            ),
            "ΔE_facet",
            &spread(released)?,
            None,
            None,
            "— (0 if the rest mesh were bending-free)",
        ));
        rows.push(row(
            "largest vertex displacement of that relaxation / ā".into(),
            "max|Δx|/ā",
            &spread(moved)?,
            None,
            None,
            "—",
        ));
        details.insert(
            "bending".into(),
            json!({"fit_residual": resid, "cap_angle_deg": spec.cap_angle_deg,
                "radii_over_r0": spec.radii, "axes": spec.axes, "faceting": fac_json}),
        );
    }

    // α̃.
    let (mut alpha, mut mu_fit, mut resid, mut alpha_aff) = (vec![], vec![], vec![], vec![]);
    let mut nl_json = Vec::new();
    for mesh in meshes {
        let n = measure_nonlinearity(mesh, material, conv, &spec.stretches, tol)?;
        converged &= n.points.iter().all(|p| p.converged);
        alpha.push(n.alpha);
        mu_fit.push(n.mu);
        resid.push(n.residual);
        alpha_aff.push(n.alpha_affine);
        nl_json.push(json!({
            "alpha": n.alpha, "mu": n.mu, "residual": n.residual,
            "alpha_affine": n.alpha_affine, "mu_affine": n.mu_affine,
            "residual_affine": n.residual_affine,
            "stretch": n.points.iter().map(|p| p.stretch).collect::<Vec<_>>(),
            "energy": n.points.iter().map(|p| p.energy).collect::<Vec<_>>(),
            "affine_energy": n.points.iter().map(|p| p.affine_energy).collect::<Vec<_>>(),
        }));
    }
    rows.push(row(
        format!(
            "Mooney–Rivlin nonlinearity, stretches {}–{}, interior relaxed",
            spec.stretches.iter().copied().fold(f64::INFINITY, f64::min),
            spec.stretches
                .iter()
                .copied()
                .fold(f64::NEG_INFINITY, f64::max)
        ),
        "α̃",
        &spread(alpha)?,
        Some(material.alpha_m),
        None,
        "DimensionalAnalysis (α̃ ~ α_m)",
    ));
    rows.push(row(
        "μ of the same Mooney–Rivlin fit".into(),
        "μ_MR",
        &spread(mu_fit)?,
        Some(dimensional_mu(material.k_m, a)),
        None,
        "DimensionalAnalysis",
    ));
    rows.push(row(
        "rms relative residual of the Mooney–Rivlin fit".into(),
        "res_MR",
        &spread(resid)?,
        None,
        None,
        "—",
    ));
    details.insert("nonlinearity".into(), Value::Array(nl_json));
    Ok(Measured {
        rows,
        details: Value::Object(details),
        converged,
    })
}

fn fmt_opt(x: Option<f64>) -> String {
    x.map_or("—".into(), |v| format!("{v:.4}"))
}

/// The text table.
pub fn table(rows: &[Row]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{:<14} {:>24} {:>12} {:>12}  equation",
        "quantity", "measured ± sd", "paper", "lattice"
    );
    for r in rows {
        let m = match r.error {
            Some(e) => format!("{:.4} ± {:.2e}", r.value, e),
            None => format!("{:.4}", r.value),
        };
        let _ = writeln!(
            s,
            "{:<14} {:>24} {:>12} {:>12}  {}",
            r.symbol,
            m,
            fmt_opt(r.paper),
            fmt_opt(r.lattice),
            r.equation
        );
        let _ = writeln!(s, "{:<14} ({})", "", r.quantity);
    }
    s
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The CSV: one row per quantity.
pub fn csv(rows: &[Row]) -> String {
    let mut s = String::from("symbol,quantity,value,error,n,paper,lattice,equation\n");
    let o = |x: Option<f64>| x.map_or(String::new(), |v| format!("{v:e}"));
    for r in rows {
        let _ = writeln!(
            s,
            "{},{},{:e},{},{},{},{},{}",
            csv_field(&r.symbol),
            csv_field(&r.quantity),
            r.value,
            o(r.error),
            r.values.len(),
            o(r.paper),
            o(r.lattice),
            csv_field(&r.equation)
        );
    }
    s
}

impl Run for MeasureArgs {
    fn run(&self, _global: &Global) -> anyhow::Result<Output> {
        let path = self.scene.display().to_string();
        let ctx = || format!("scene {path}");
        let text = std::fs::read_to_string(&self.scene)
            .map_err(|e| SceneError::file(format!("cannot read the scene file: {e}")))
            .with_context(ctx)?;
        let scene = MeasureScene::parse(&text).with_context(ctx)?;
        let dir = self
            .scene
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        let (source, seeds) = scene.check(dir).with_context(ctx)?;
        if let Some(out) = &self.out {
            atomic::ensure_writable_dir(out)?;
        }
        let t0 = std::time::Instant::now();
        let (meshes, edge_given) = match &source {
            MeshSource::File(p) => (vec![read_mesh(p).with_context(ctx)?], None),
            MeshSource::Ball {
                radius,
                edge,
                edge_given,
                ..
            } => {
                let mut v = Vec::with_capacity(seeds.len());
                for &s in &seeds {
                    v.push(elastocap_mesh::ball(*radius, *edge, s).map_err(|e| {
                        flags(
                            e,
                            &[
                                ("edge", "mesh.ball.edge", edge),
                                ("radius", "mesh.ball.radius", radius),
                            ],
                        )
                    })?);
                }
                (v, edge_given.then_some(*edge))
            }
        };
        let mean_edge = {
            let m = Model::new(
                &meshes[0],
                Material::from(scene.material),
                Conventions::from(scene.conventions),
                1.0,
            )?;
            m.edge_mean()
        };
        let a = scene.continuum.edge.or(edge_given).unwrap_or(mean_edge);
        let res = measure(&scene, &meshes, a).with_context(ctx)?;
        let seconds = t0.elapsed().as_secs_f64();
        let json = json!({
            "command": "measure",
            "scene_file": path,
            "scene": scene,
            "seeds": seeds,
            "vertices": meshes.iter().map(|m| m.vertices.len()).collect::<Vec<_>>(),
            "edge_mean": mean_edge,
            "edge_nominal": a,
            "converged": res.converged,
            "rows": res.rows,
            "details": res.details,
            "seconds": seconds,
            "units": {
                "mu": "energy / length³ (R = 1 units)", "B": "energy / length³",
                "gamma": "energy / length²", "K_s": "energy / length²",
                "kappa": "energy", "kappa_G": "energy", "alpha": "dimensionless",
                "error": "standard deviation over the mesh seeds",
                "edge_nominal": "a of Eqs. DimensionalAnalysis and lambdamtogamma",
            },
        });
        if let Some(out) = &self.out {
            let text = serde_json::to_string_pretty(&json)? + "\n";
            atomic::write(&out.join("measure.json"), text.as_bytes())?;
            atomic::write(&out.join("measure.csv"), csv(&res.rows).as_bytes())?;
        }
        let mut text = format!(
            "elastocap measure {path}: {} mesh{} ({} vertices), nominal edge a = {a:.4}, mean \
             edge ā = {mean_edge:.4}; {}; {seconds:.1} s\n\n",
            meshes.len(),
            if meshes.len() == 1 { "" } else { "es" },
            meshes
                .iter()
                .map(|m| m.vertices.len().to_string())
                .collect::<Vec<_>>()
                .join(", "),
            if res.converged {
                "every relaxation converged"
            } else {
                "SOME RELAXATIONS DID NOT CONVERGE"
            }
        );
        text.push_str(&table(&res.rows));
        if let Some(out) = &self.out {
            let _ = writeln!(
                text,
                "\nwritten: {}/measure.json, measure.csv",
                out.display()
            );
        }
        Ok(Output::new(text, json))
    }
}
