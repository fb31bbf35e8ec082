//! The model of Eq. MicroscopicEnergy on a mesh: which terms it holds, their parameters and
//! conventions, and the assembly of energy, gradient and sparse Hessian.
//!
//! Size: the spring model's energy, gradient and Hessian assembly over all terms, with the slots
//! that tie them to one pattern.

use crate::Error;
use crate::hessian::{Objective, SparsePattern};
use crate::terms::bending::{self, Pair};
use crate::terms::spring::{Spring, TensionBond};
use crate::terms::volume::{Tet, signed_volume};
use crate::terms::{Local, norm, sub};
use elastocap_mesh::{TetMesh, Topology};

/// The microscopic parameters of Eq. MicroscopicEnergy (Methods, "Microscopic Model").
///
/// The paper's Fig. Nonlineartheory e uses k_m = 0.013, κ_m = 2.5, B_m = 5·10⁴ and
/// α_m ∈ {0, 0.3, 0.4} on a ball of radius 1 with mesh size 0.2 ([`Material::paper`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Spring constant k_m (0 < k_m ≤ 1e100), in energy units (the spatial unit is the ball
    /// radius R).
    pub k_m: f64,
    /// Mooney–Rivlin nonlinearity α_m ∈ [0, 1] of the bulk springs (the surface springs keep
    /// α = 0, as the paper says).
    pub alpha_m: f64,
    /// Bending constant κ_m ∈ [0, 1e100] of Eq. DiscreteBending; 0 leaves the bending term out.
    pub kappa_m: f64,
    /// Volume penalty B_m ∈ [0, 1e100] of Eq. VolumeConstraint; 0 leaves the term out.
    pub b_m: f64,
}

impl Material {
    /// The paper's parameters (Methods, "Numerical Methods") with the given α_m.
    pub fn paper(alpha_m: f64) -> Self {
        Material {
            k_m: 0.013,
            alpha_m,
            kappa_m: 2.5,
            b_m: 5e4,
        }
    }

    /// Checks the ranges stated on the fields.
    pub fn validate(&self) -> Result<(), Error> {
        let bad = |name, value, allowed| {
            Err(Error::InvalidParameter {
                name,
                value,
                allowed,
            })
        };
        // Above 1e100 the energy of a mesh (up to ~10⁶ terms of order k_m, κ_m or B_m) and its
        // force differences leave double precision (at f64::MAX, ∞ − ∞ = NaN forces).
        if !(self.k_m > 0.0 && self.k_m <= MATERIAL_MAX) {
            return bad("k_m", self.k_m, "0 < k_m <= 1e100");
        }
        if !(0.0..=1.0).contains(&self.alpha_m) {
            return bad("alpha_m", self.alpha_m, "0 <= alpha_m <= 1");
        }
        if !(0.0..=MATERIAL_MAX).contains(&self.kappa_m) {
            return bad("kappa_m", self.kappa_m, "0 <= kappa_m <= 1e100");
        }
        if !(0.0..=MATERIAL_MAX).contains(&self.b_m) {
            return bad("b_m", self.b_m, "0 <= b_m <= 1e100");
        }
        Ok(())
    }
}

/// How each spring's constant is set. The paper's text gives one k_m for every spring; a constant
/// proportional to the squared rest length (k = k_h r₀²/3, the spring network of a continuum
/// with uniform modulus) is the other common reading.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SpringConstant {
    /// k = k_m for every spring (the paper's text).
    #[default]
    Uniform,
    /// k = k_m (ℓ/ā)², ℓ the spring's rest length and ā the mean edge length of the undeformed
    /// mesh, so that k_m stays the constant of a typical spring (k_h = 3k_m/ā²).
    RestLengthSquared,
}

/// Which length sets a pre-stressed surface spring's constant under
/// [`SpringConstant::RestLengthSquared`] (irrelevant under [`SpringConstant::Uniform`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SurfaceStiffness {
    /// The pre-stressed rest length r₀/λ_m: the surface springs stiffen as λ_m falls.
    #[default]
    PreStressedRestLength,
    /// The undeformed mesh length r₀.
    UndeformedLength,
}

/// The model of the active surface.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SurfaceModel {
    /// Surface springs (neo-Hookean) whose rest length is r₀/λ_m: in the undeformed mesh they sit
    /// at extension λ_m < 1 and push outwards (the paper's text).
    #[default]
    PreStressed,
    /// Surface springs at their rest length plus a pure area tension γ r²/(2√3) on each surface
    /// bond (an earlier version of the authors' code), with γ the stress of the pre-stressed
    /// network, γ(λ_m) = √3 k_m (1 − λ_m⁻³)/ā² ([`crate::continuum::network_surface_stress`]).
    AreaTension,
}

/// The reference angle of the bending term.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum BendingReference {
    /// E = κ_m(1 − n_α·n_β): Eq. DiscreteBending as printed; the faceted rest mesh is not
    /// bending-free.
    #[default]
    Flat,
    /// E = κ_m(1 − cos(θ − θ₀)) with θ₀ each pair's angle in the undeformed mesh.
    Rest,
}

/// The conventions the paper leaves open, each an explicit choice.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Conventions {
    /// Per-spring constant.
    pub spring_constant: SpringConstant,
    /// Surface stiffness under [`SpringConstant::RestLengthSquared`].
    pub surface_stiffness: SurfaceStiffness,
    /// The active surface.
    pub surface_model: SurfaceModel,
    /// Reference angle of the bending term.
    pub bending_reference: BendingReference,
}

/// Energy of each term, `None` for a term the model does not hold.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct TermEnergies {
    /// Mooney–Rivlin springs on the bulk edges.
    pub bulk_springs: f64,
    /// Springs on the surface edges (pre-stressed, or at rest under the area-tension model).
    pub surface_springs: f64,
    /// The area tension term (area-tension model only).
    pub area_tension: Option<f64>,
    /// The bending term (κ_m > 0 only).
    pub bending: Option<f64>,
    /// The volume penalty (B_m > 0 only).
    pub volume: Option<f64>,
}

impl TermEnergies {
    /// The total.
    pub fn total(&self) -> f64 {
        self.bulk_springs
            + self.surface_springs
            + self.area_tension.unwrap_or(0.0)
            + self.bending.unwrap_or(0.0)
            + self.volume.unwrap_or(0.0)
    }
}

/// Positions of the lower-triangle entries of one element's blocks in the global values array.
#[derive(Clone, Debug, Default)]
struct Slots {
    /// For each element, for each unordered local pair (p ≤ q, in a fixed order), the value
    /// positions of the three columns' first stored row of that block.
    pos: Vec<[u32; 3]>,
}

/// A set of K-vertex elements of one term.
trait Elements<const K: usize>: Sync {
    fn count(&self) -> usize;
    fn verts(&self, e: usize) -> [usize; K];
    fn energy(&self, e: usize, p: &[[f64; 3]; K]) -> f64;
    fn local(&self, e: usize, p: &[[f64; 3]; K], hess: bool) -> Local<K>;
}

struct SpringSet<'a>(&'a [Spring]);
impl Elements<2> for SpringSet<'_> {
    fn count(&self) -> usize {
        self.0.len()
    }
    fn verts(&self, e: usize) -> [usize; 2] {
        [self.0[e].i, self.0[e].j]
    }
    fn energy(&self, e: usize, p: &[[f64; 3]; 2]) -> f64 {
        self.0[e].energy(p[0], p[1])
    }
    fn local(&self, e: usize, p: &[[f64; 3]; 2], hess: bool) -> Local<2> {
        self.0[e].local(p, hess)
    }
}
struct TensionSet<'a>(&'a [TensionBond], f64);
impl Elements<2> for TensionSet<'_> {
    fn count(&self) -> usize {
        self.0.len()
    }
    fn verts(&self, e: usize) -> [usize; 2] {
        [self.0[e].i, self.0[e].j]
    }
    fn energy(&self, e: usize, p: &[[f64; 3]; 2]) -> f64 {
        self.0[e].energy(self.1, p[0], p[1])
    }
    fn local(&self, e: usize, p: &[[f64; 3]; 2], hess: bool) -> Local<2> {
        self.0[e].local(self.1, p, hess)
    }
}
struct PairSet<'a>(&'a [Pair], f64);
impl Elements<4> for PairSet<'_> {
    fn count(&self) -> usize {
        self.0.len()
    }
    fn verts(&self, e: usize) -> [usize; 4] {
        self.0[e].v
    }
    fn energy(&self, e: usize, p: &[[f64; 3]; 4]) -> f64 {
        self.0[e].energy(self.1, p)
    }
    fn local(&self, e: usize, p: &[[f64; 3]; 4], hess: bool) -> Local<4> {
        self.0[e].local(self.1, p, hess)
    }
}
struct TetSet<'a>(&'a [Tet], f64);
impl Elements<4> for TetSet<'_> {
    fn count(&self) -> usize {
        self.0.len()
    }
    fn verts(&self, e: usize) -> [usize; 4] {
        self.0[e].v
    }
    fn energy(&self, e: usize, p: &[[f64; 3]; 4]) -> f64 {
        self.0[e].energy(self.1, p)
    }
    fn local(&self, e: usize, p: &[[f64; 3]; 4], hess: bool) -> Local<4> {
        self.0[e].local(self.1, p, hess)
    }
}

/// Elements per parallel task: fixed, so sums are grouped the same way on any thread count and
/// results are bit-for-bit reproducible.
const CHUNK: usize = 512;

/// `f` over chunks 0..ceil(n/CHUNK), in parallel when the `parallel` feature is on; results in
/// chunk order.
fn map_chunks<T: Send>(n: usize, f: impl Fn(std::ops::Range<usize>) -> T + Sync) -> Vec<T> {
    let chunks = n.div_ceil(CHUNK);
    let range = |c: usize| c * CHUNK..((c + 1) * CHUNK).min(n);
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        if chunks > 1 {
            return (0..chunks).into_par_iter().map(|c| f(range(c))).collect();
        }
    }
    (0..chunks).map(|c| f(range(c))).collect()
}

#[inline]
fn gather<const K: usize>(x: &[f64], v: [usize; K]) -> [[f64; 3]; K] {
    v.map(|i| [x[3 * i], x[3 * i + 1], x[3 * i + 2]])
}

fn term_energy<const K: usize>(set: &impl Elements<K>, x: &[f64]) -> f64 {
    map_chunks(set.count(), |r| {
        r.map(|e| set.energy(e, &gather(x, set.verts(e))))
            .sum::<f64>()
    })
    .into_iter()
    .sum()
}

fn add_gradient<const K: usize>(set: &impl Elements<K>, x: &[f64], g: &mut [f64]) -> f64 {
    // Keep only energy and gradient of each element: the local Hessian block array is ten
    // times larger and copying it dominated the gradient's cost.
    let parts = map_chunks(set.count(), |r| {
        r.map(|e| {
            let l = set.local(e, &gather(x, set.verts(e)), false);
            (l.energy, l.grad)
        })
        .collect::<Vec<_>>()
    });
    let mut energy = 0.0;
    let mut e = 0;
    for part in parts {
        let mut s = 0.0;
        for (le, lg) in part {
            s += le;
            for (a, &vi) in set.verts(e).iter().enumerate() {
                for k in 0..3 {
                    g[3 * vi + k] += lg[a][k];
                }
            }
            e += 1;
        }
        energy += s;
    }
    energy
}

/// Unordered local pairs (p, q) with p ≤ q, in a fixed order.
fn local_pairs<const K: usize>() -> impl Iterator<Item = (usize, usize)> {
    (0..K).flat_map(|p| (p..K).map(move |q| (p, q)))
}

fn build_slots<const K: usize>(set: &impl Elements<K>, pattern: &SparsePattern) -> Slots {
    let mut pos = Vec::with_capacity(set.count() * K * (K + 1) / 2);
    for e in 0..set.count() {
        let v = set.verts(e);
        for (p, q) in local_pairs::<K>() {
            let (hi, lo) = if v[p] >= v[q] {
                (v[p], v[q])
            } else {
                (v[q], v[p])
            };
            let diag = hi == lo;
            let mut s = [0u32; 3];
            for (b, sb) in s.iter_mut().enumerate() {
                let row = 3 * hi + if diag { b } else { 0 };
                // The pattern holds every vertex pair's full block, so this always finds it.
                *sb = pattern.find(row, 3 * lo + b).unwrap_or(0) as u32;
            }
            pos.push(s);
        }
    }
    Slots { pos }
}

fn add_hessian<const K: usize>(
    set: &impl Elements<K>,
    slots: &Slots,
    x: &[f64],
    values: &mut [f64],
) {
    let parts = map_chunks(set.count(), |r| {
        r.map(|e| set.local(e, &gather(x, set.verts(e)), true))
            .collect::<Vec<_>>()
    });
    let npairs = K * (K + 1) / 2;
    let mut e = 0;
    for part in parts {
        for l in part {
            let v = set.verts(e);
            for (k, (p, q)) in local_pairs::<K>().enumerate() {
                let s = slots.pos[e * npairs + k];
                let (hi, lo) = if v[p] >= v[q] { (p, q) } else { (q, p) };
                if v[hi] == v[lo] {
                    // Diagonal block: lower triangle only; a self pair (p == q) once.
                    let blk = l.hess[p][p];
                    for b in 0..3 {
                        for a in b..3 {
                            values[s[b] as usize + (a - b)] += blk[a][b];
                        }
                    }
                } else {
                    let blk = l.hess[hi][lo];
                    for b in 0..3 {
                        for a in 0..3 {
                            values[s[b] as usize + a] += blk[a][b];
                        }
                    }
                }
            }
            e += 1;
        }
    }
}

/// The model of Eq. MicroscopicEnergy on one mesh: the terms its parameters name and nothing
/// else, with an analytic gradient and sparse Hessian ([`Objective`]).
///
/// Unknowns are the vertex positions, flattened as x = (x₀, y₀, z₀, x₁, ...); the Hessian's
/// pattern holds the full 3 × 3 block of every pair of vertices that share an element.
#[derive(Clone, Debug)]
pub struct Model {
    material: Material,
    conventions: Conventions,
    lambda_m: f64,
    rest: Vec<f64>,
    topology: Topology,
    edge_mean: f64,
    bulk: Vec<Spring>,
    bulk_edge: Vec<usize>,
    surface: Vec<Spring>,
    surface_edge: Vec<usize>,
    surface_r0: Vec<f64>,
    tension: Vec<TensionBond>,
    gamma: f64,
    pairs: Vec<Pair>,
    pair_tets: Vec<[usize; 2]>,
    tets: Vec<Tet>,
    tet_vertices: Vec<[usize; 4]>,
    tet_edges: Vec<[usize; 6]>,
    edge_tet_count: Vec<u32>,
    pattern: SparsePattern,
    slots_bulk: Slots,
    slots_surface: Slots,
    slots_tension: Slots,
    slots_pairs: Slots,
    slots_tets: Slots,
}

impl Model {
    /// The model on `mesh` at activity λ_m (the surface springs' extension in the undeformed
    /// mesh; 1 is the passive ball, λ_m < 1 an active, dilational surface).
    pub fn new(
        mesh: &TetMesh,
        material: Material,
        conventions: Conventions,
        lambda_m: f64,
    ) -> Result<Self, Error> {
        material.validate()?;
        check_lambda_m(lambda_m)?;
        mesh.validate()?;
        let topology = mesh.topology()?;
        let n = mesh.vertices.len();
        let rest: Vec<f64> = mesh.vertices.iter().flatten().copied().collect();
        let len = |e: [usize; 2]| norm(sub(mesh.vertices[e[1]], mesh.vertices[e[0]]));
        let edge_mean = topology.edges.iter().map(|&e| len(e)).sum::<f64>()
            / topology.edges.len().max(1) as f64;
        if edge_mean.is_nan() || edge_mean <= 0.0 {
            return Err(Error::InvalidInput {
                what: "the mesh has no edges of positive length".into(),
            });
        }
        let mut bulk = Vec::new();
        let mut bulk_edge = Vec::new();
        let mut surface = Vec::new();
        let mut surface_edge = Vec::new();
        let mut surface_r0 = Vec::new();
        let mut tension = Vec::new();
        for (k, (&e, &on_surface)) in topology
            .edges
            .iter()
            .zip(&topology.edge_on_surface)
            .enumerate()
        {
            let r0 = len(e);
            if on_surface {
                surface.push(Spring {
                    i: e[0],
                    j: e[1],
                    k: 0.0,
                    r0,
                    alpha: 0.0,
                });
                surface_edge.push(k);
                surface_r0.push(r0);
                if conventions.surface_model == SurfaceModel::AreaTension {
                    tension.push(TensionBond { i: e[0], j: e[1] });
                }
            } else {
                let kk = match conventions.spring_constant {
                    SpringConstant::Uniform => material.k_m,
                    SpringConstant::RestLengthSquared => material.k_m * (r0 / edge_mean).powi(2),
                };
                bulk.push(Spring {
                    i: e[0],
                    j: e[1],
                    k: kk,
                    r0,
                    alpha: material.alpha_m,
                });
                bulk_edge.push(k);
            }
        }
        // Bending pairs [a, b, c, d] with a → b in the first triangle's order.
        let mut pairs = Vec::new();
        let mut pair_tets = Vec::new();
        if material.kappa_m > 0.0 {
            for &[t1, t2] in &topology.triangle_pairs {
                let (f1, f2) = (
                    topology.surface_triangles[t1],
                    topology.surface_triangles[t2],
                );
                let Some(v) = hinge(f1, f2) else {
                    return Err(Error::InvalidInput {
                        what: format!("surface triangles {t1} and {t2} do not share an edge"),
                    });
                };
                let p = gather(&rest, v);
                let (c0, s0) = match conventions.bending_reference {
                    BendingReference::Flat => (1.0, 0.0),
                    BendingReference::Rest => bending::angle(&p),
                };
                pairs.push(Pair { v, c0, s0 });
                pair_tets.push([
                    topology.surface_triangle_tet[t1],
                    topology.surface_triangle_tet[t2],
                ]);
            }
        }
        let tets: Vec<Tet> = if material.b_m > 0.0 {
            mesh.tets
                .iter()
                .map(|&v| Tet {
                    v,
                    v0: signed_volume(&gather(&rest, v)),
                })
                .collect()
        } else {
            Vec::new()
        };
        // Cells' edges, for per-cell energies.
        let mut edge_tet_count = vec![0u32; topology.edges.len()];
        let mut tet_edges = Vec::with_capacity(mesh.tets.len());
        for t in &mesh.tets {
            let mut te = [0usize; 6];
            let mut k = 0;
            for a in 0..4 {
                for b in a + 1..4 {
                    let key = [t[a].min(t[b]), t[a].max(t[b])];
                    let idx =
                        topology
                            .edges
                            .binary_search(&key)
                            .map_err(|_| Error::InvalidInput {
                                what: "a cell edge is missing from the topology".into(),
                            })?;
                    te[k] = idx;
                    edge_tet_count[idx] += 1;
                    k += 1;
                }
            }
            tet_edges.push(te);
        }
        // Pattern: every vertex pair sharing an element, full 3 × 3 blocks.
        let mut vp: Vec<(usize, usize)> = topology.edges.iter().map(|e| (e[1], e[0])).collect();
        for p in &pairs {
            for a in 0..4 {
                for b in 0..a {
                    vp.push((p.v[a].max(p.v[b]), p.v[a].min(p.v[b])));
                }
            }
        }
        for t in &mesh.tets {
            for a in 0..4 {
                for b in 0..a {
                    vp.push((t[a].max(t[b]), t[a].min(t[b])));
                }
            }
        }
        vp.extend((0..n).map(|i| (i, i)));
        vp.sort_unstable();
        vp.dedup();
        let pattern = SparsePattern::from_entries(
            3 * n,
            vp.iter().flat_map(|&(i, j)| {
                (0..3).flat_map(move |a| (0..3).map(move |b| (3 * i + a, 3 * j + b)))
            }),
        );
        let mut m = Model {
            material,
            conventions,
            lambda_m,
            rest,
            topology,
            edge_mean,
            bulk,
            bulk_edge,
            surface,
            surface_edge,
            surface_r0,
            tension,
            gamma: 0.0,
            pairs,
            pair_tets,
            tets,
            tet_vertices: mesh.tets.clone(),
            tet_edges,
            edge_tet_count,
            pattern,
            slots_bulk: Slots::default(),
            slots_surface: Slots::default(),
            slots_tension: Slots::default(),
            slots_pairs: Slots::default(),
            slots_tets: Slots::default(),
        };
        m.slots_bulk = build_slots(&SpringSet(&m.bulk), &m.pattern);
        m.slots_surface = build_slots(&SpringSet(&m.surface), &m.pattern);
        m.slots_tension = build_slots(&TensionSet(&m.tension, 0.0), &m.pattern);
        m.slots_pairs = build_slots(&PairSet(&m.pairs, 0.0), &m.pattern);
        m.slots_tets = build_slots(&TetSet(&m.tets, 0.0), &m.pattern);
        m.set_lambda_m(lambda_m)?;
        Ok(m)
    }

    /// Sets the activity λ_m ∈ (0, 1.5]: the surface springs' rest length becomes r₀/λ_m (and
    /// their constant follows [`SurfaceStiffness`]), or the area tension γ(λ_m).
    pub fn set_lambda_m(&mut self, lambda_m: f64) -> Result<(), Error> {
        check_lambda_m(lambda_m)?;
        self.lambda_m = lambda_m;
        let (km, abar) = (self.material.k_m, self.edge_mean);
        let pre = self.conventions.surface_model == SurfaceModel::PreStressed;
        for (s, &r0) in self.surface.iter_mut().zip(&self.surface_r0) {
            let rest = if pre { r0 / lambda_m } else { r0 };
            let stiff_len = match self.conventions.surface_stiffness {
                SurfaceStiffness::PreStressedRestLength => rest,
                SurfaceStiffness::UndeformedLength => r0,
            };
            s.r0 = rest;
            s.k = match self.conventions.spring_constant {
                SpringConstant::Uniform => km,
                SpringConstant::RestLengthSquared => km * (stiff_len / abar).powi(2),
            };
        }
        self.gamma = if pre {
            0.0
        } else {
            crate::network::network_surface_stress(km, abar, lambda_m)
        };
        Ok(())
    }

    /// The activity λ_m.
    pub fn lambda_m(&self) -> f64 {
        self.lambda_m
    }
    /// The material.
    pub fn material(&self) -> &Material {
        &self.material
    }
    /// The conventions.
    pub fn conventions(&self) -> &Conventions {
        &self.conventions
    }
    /// The mesh topology (edges, surface, bending pairs).
    pub fn topology(&self) -> &Topology {
        &self.topology
    }
    /// Mean edge length ā of the undeformed mesh.
    pub fn edge_mean(&self) -> f64 {
        self.edge_mean
    }
    /// Number of vertices.
    pub fn n_vertices(&self) -> usize {
        self.rest.len() / 3
    }
    /// The undeformed positions, flattened.
    pub fn rest_positions(&self) -> &[f64] {
        &self.rest
    }
    /// The area tension γ of the area-tension surface model (0 under the pre-stressed model).
    pub fn area_tension(&self) -> f64 {
        self.gamma
    }
    /// Which terms the model holds, by name.
    pub fn terms(&self) -> Vec<&'static str> {
        let mut t = vec!["bulk_springs", "surface_springs"];
        if !self.tension.is_empty() {
            t.push("area_tension");
        }
        if !self.pairs.is_empty() {
            t.push("bending");
        }
        if !self.tets.is_empty() {
            t.push("volume");
        }
        t
    }
    /// Whether the bulk springs carry the Mooney–Rivlin branch (α_m ≠ 0).
    pub fn has_mooney_rivlin(&self) -> bool {
        self.material.alpha_m != 0.0
    }

    fn check_len(&self, x: &[f64]) -> Result<(), Error> {
        if x.len() != self.rest.len() {
            return Err(Error::InvalidInput {
                what: format!(
                    "positions have {} entries, the model {} (3 per vertex)",
                    x.len(),
                    self.rest.len()
                ),
            });
        }
        Ok(())
    }

    /// The energy of each term at positions x.
    pub fn term_energies(&self, x: &[f64]) -> Result<TermEnergies, Error> {
        self.check_len(x)?;
        Ok(TermEnergies {
            bulk_springs: term_energy(&SpringSet(&self.bulk), x),
            surface_springs: term_energy(&SpringSet(&self.surface), x),
            area_tension: (!self.tension.is_empty())
                .then(|| term_energy(&TensionSet(&self.tension, self.gamma), x)),
            bending: (!self.pairs.is_empty())
                .then(|| term_energy(&PairSet(&self.pairs, self.material.kappa_m), x)),
            volume: (!self.tets.is_empty())
                .then(|| term_energy(&TetSet(&self.tets, self.material.b_m), x)),
        })
    }

    /// Signed volume of every cell at positions x.
    pub fn cell_volumes(&self, x: &[f64]) -> Result<Vec<f64>, Error> {
        self.check_len(x)?;
        Ok(self
            .tet_vertices
            .iter()
            .map(|&v| signed_volume(&gather(x, v)))
            .collect())
    }

    /// Cells with signed volume ≤ 0 at positions x: inverted (or flattened) tetrahedra, which
    /// the penalty of Eq. VolumeConstraint would not notice by |V| and which the solver reports.
    pub fn inverted_cells(&self, x: &[f64]) -> Result<Vec<usize>, Error> {
        Ok(self
            .cell_volumes(x)?
            .iter()
            .enumerate()
            .filter(|(_, v)| **v <= 0.0)
            .map(|(k, _)| k)
            .collect())
    }

    /// Relative volume change Σ V_t / Σ V_t⁰ − 1 of the body.
    pub fn volume_change(&self, x: &[f64]) -> Result<f64, Error> {
        let now: f64 = self.cell_volumes(x)?.iter().sum();
        let rest: f64 = self.cell_volumes(&self.rest)?.iter().sum();
        Ok(now / rest - 1.0)
    }

    /// Energy per cell at positions x: each cell's volume penalty, an equal share of each spring
    /// on its edges (split among the cells that share the edge) and half of each bending pair
    /// charged to the cells that own its two triangles. The shares sum to the total energy.
    pub fn cell_energies(&self, x: &[f64]) -> Result<Vec<f64>, Error> {
        self.check_len(x)?;
        let mut edge_e = vec![0.0; self.topology.edges.len()];
        for (s, &k) in self.bulk.iter().zip(&self.bulk_edge) {
            edge_e[k] += s.energy(gather(x, [s.i])[0], gather(x, [s.j])[0]);
        }
        for (s, &k) in self.surface.iter().zip(&self.surface_edge) {
            edge_e[k] += s.energy(gather(x, [s.i])[0], gather(x, [s.j])[0]);
        }
        for (b, &k) in self.tension.iter().zip(&self.surface_edge) {
            edge_e[k] += b.energy(self.gamma, gather(x, [b.i])[0], gather(x, [b.j])[0]);
        }
        let mut cell: Vec<f64> = self
            .tet_edges
            .iter()
            .map(|te| {
                te.iter()
                    .map(|&k| edge_e[k] / self.edge_tet_count[k].max(1) as f64)
                    .sum()
            })
            .collect();
        for (t, c) in self.tets.iter().zip(cell.iter_mut()) {
            *c += t.energy(self.material.b_m, &gather(x, t.v));
        }
        for (p, ts) in self.pairs.iter().zip(&self.pair_tets) {
            let e = p.energy(self.material.kappa_m, &gather(x, p.v));
            cell[ts[0]] += 0.5 * e;
            cell[ts[1]] += 0.5 * e;
        }
        Ok(cell)
    }

    /// Every spring's constant (bulk springs, then surface springs at the current λ_m).
    pub(crate) fn spring_constants(&self) -> Vec<f64> {
        self.bulk.iter().chain(&self.surface).map(|s| s.k).collect()
    }

    /// Σ k over the bulk springs and over the surface springs (at the current λ_m).
    pub(crate) fn spring_constant_sums(&self) -> (f64, f64) {
        (
            self.bulk.iter().map(|s| s.k).sum(),
            self.surface.iter().map(|s| s.k).sum(),
        )
    }

    /// The surface terms' sums under a uniform dilation x → s·x about any point, at s = 1:
    /// [E, Σ r ∂E/∂r, Σ r² ∂²E/∂r²] over the surface springs and (area-tension model) the
    /// area-tension bonds, r each bond's length at positions x. With A the surface area these
    /// give the surface stress dE/dA = Σ r E′/(2A) and the area modulus A d²E/dA² =
    /// (Σ r²E″ − Σ r E′)/(4A) ([`crate::measure::surface_stress`]).
    pub(crate) fn surface_dilation_sums(&self, x: &[f64]) -> Result<[f64; 3], Error> {
        self.check_len(x)?;
        let mut out = [0.0; 3];
        for s in &self.surface {
            let d = sub(gather(x, [s.j])[0], gather(x, [s.i])[0]);
            let l = norm(d) / s.r0;
            let (e, d1, d2) = crate::terms::spring::profile(s.alpha, l);
            out[0] += s.k * e;
            out[1] += s.k * l * d1;
            out[2] += s.k * l * l * d2;
        }
        for b in &self.tension {
            let e = b.energy(self.gamma, gather(x, [b.i])[0], gather(x, [b.j])[0]);
            out[0] += e;
            out[1] += 2.0 * e;
            out[2] += 2.0 * e;
        }
        Ok(out)
    }

    /// Six dofs whose fixing removes the rigid motions exactly (the energy is invariant under
    /// them): all of the vertex nearest the centroid, the y and z of the vertex farthest along
    /// +x from it, and the z of the vertex farthest along +y. Any configuration can be moved
    /// rigidly onto these values, so the constrained minimum is the free one and its gradient
    /// vanishes on the fixed dofs too.
    pub fn gauge_dofs(&self, x: &[f64]) -> Result<Vec<usize>, Error> {
        self.check_len(x)?;
        let n = self.n_vertices();
        let p = |i: usize| [x[3 * i], x[3 * i + 1], x[3 * i + 2]];
        let mut c = [0.0; 3];
        for i in 0..n {
            for k in 0..3 {
                c[k] += p(i)[k] / n as f64;
            }
        }
        let argmax =
            |f: &dyn Fn(usize) -> f64| (0..n).max_by(|&a, &b| f(a).total_cmp(&f(b))).unwrap_or(0);
        let a = argmax(&|i| -norm(sub(p(i), c)));
        let pa = p(a);
        let b = argmax(&|i| {
            let d = sub(p(i), pa);
            d[0] - d[1].abs() - d[2].abs()
        });
        let cc = argmax(&|i| {
            let d = sub(p(i), pa);
            d[1] - d[0].abs() - d[2].abs()
        });
        let mut dofs = vec![
            3 * a,
            3 * a + 1,
            3 * a + 2,
            3 * b + 1,
            3 * b + 2,
            3 * cc + 2,
        ];
        dofs.sort_unstable();
        dofs.dedup();
        if dofs.len() != 6 {
            return Err(Error::InvalidInput {
                what: "the mesh is too small to fix its rigid motions".into(),
            });
        }
        Ok(dofs)
    }
}

/// Largest allowed k_m, κ_m and B_m.
pub(crate) const MATERIAL_MAX: f64 = 1e100;

/// Largest allowed activity λ_m.
pub const LAMBDA_M_MAX: f64 = 1.5;
/// Smallest allowed activity λ_m: the surface springs' rest length is r/λ_m, and below this
/// their forces, which grow as λ_m⁻², leave double precision on a mesh of unit size (at
/// λ_m = 5e-324 the rest length was infinite and the gradient NaN).
pub const LAMBDA_M_MIN: f64 = 1e-3;
/// The allowed range in words.
pub(crate) const LAMBDA_M_ALLOWED: &str = "1e-3 <= lambda_m <= 1.5";

fn check_lambda_m(lambda_m: f64) -> Result<(), Error> {
    if !(LAMBDA_M_MIN..=LAMBDA_M_MAX).contains(&lambda_m) {
        return Err(Error::InvalidParameter {
            name: "lambda_m",
            value: lambda_m,
            allowed: LAMBDA_M_ALLOWED,
        });
    }
    Ok(())
}

/// [a, b, c, d] for two triangles sharing an edge: a → b in f1's cyclic order.
fn hinge(f1: [usize; 3], f2: [usize; 3]) -> Option<[usize; 4]> {
    for k in 0..3 {
        let (a, b, c) = (f1[k], f1[(k + 1) % 3], f1[(k + 2) % 3]);
        if f2.contains(&a) && f2.contains(&b) {
            let d = *f2.iter().find(|&&v| v != a && v != b)?;
            return Some([a, b, c, d]);
        }
    }
    None
}

impl Objective for Model {
    fn dim(&self) -> usize {
        self.rest.len()
    }

    fn energy(&self, x: &[f64]) -> f64 {
        self.term_energies(x).map(|t| t.total()).unwrap_or(f64::NAN)
    }

    fn gradient(&self, x: &[f64], g: &mut [f64]) -> f64 {
        g.iter_mut().for_each(|v| *v = 0.0);
        if x.len() != self.rest.len() || g.len() != x.len() {
            return f64::NAN;
        }
        let mut e = add_gradient(&SpringSet(&self.bulk), x, g);
        e += add_gradient(&SpringSet(&self.surface), x, g);
        e += add_gradient(&TensionSet(&self.tension, self.gamma), x, g);
        e += add_gradient(&PairSet(&self.pairs, self.material.kappa_m), x, g);
        e += add_gradient(&TetSet(&self.tets, self.material.b_m), x, g);
        e
    }

    fn hessian_pattern(&self) -> &SparsePattern {
        &self.pattern
    }

    fn inverted_count(&self, x: &[f64]) -> usize {
        if x.len() != self.rest.len() {
            return 0;
        }
        self.tet_vertices
            .iter()
            .filter(|&&v| signed_volume(&gather(x, v)) <= 0.0)
            .count()
    }

    fn hessian_values(&self, x: &[f64], values: &mut [f64]) {
        values.iter_mut().for_each(|v| *v = 0.0);
        if x.len() != self.rest.len() || values.len() != self.pattern.nnz() {
            return;
        }
        add_hessian(&SpringSet(&self.bulk), &self.slots_bulk, x, values);
        add_hessian(&SpringSet(&self.surface), &self.slots_surface, x, values);
        add_hessian(
            &TensionSet(&self.tension, self.gamma),
            &self.slots_tension,
            x,
            values,
        );
        add_hessian(
            &PairSet(&self.pairs, self.material.kappa_m),
            &self.slots_pairs,
            x,
            values,
        );
        add_hessian(
            &TetSet(&self.tets, self.material.b_m),
            &self.slots_tets,
            x,
            values,
        );
    }
}
