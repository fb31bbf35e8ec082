//! Disordered point sets in a convex solid and their tetrahedral mesh.
//!
//! 1. Boundary: fixed points on sharp features (corners, edges, rims) and rings on the lateral
//!    surfaces of axisymmetric solids, then dart throwing of uniform samples on the rest and a
//!    few repulsion sweeps, each followed by projection back onto the true boundary.
//! 2. Interior: Bridson's Poisson-disk sampling seeded from the boundary points, keeping away
//!    from the boundary.
//! 3. Optimal-Delaunay-triangulation (ODT) smoothing of interior points: each moves to the
//!    volume-weighted mean of its cells' circumcentres, re-triangulating after every sweep.
//! 4. Sliver removal: one free vertex of every cell with a dihedral angle outside
//!    [15°, 155°] is lifted off the opposite face (or moved at random, boundary points along the
//!    boundary); moves that worsen the cells around the vertex are undone, and the best
//!    configuration seen is kept. Flat cells of boundary points only are peeled off.
//! 5. Polish with the connectivity fixed: each vertex of a cell still outside the targets moves
//!    to the best of a few trial positions for the cells around it (free boundary points stay
//!    on their face, rim and ring points on their circle). Re-triangulating cannot finish the
//!    job near the rims and disks of cylinders and cones, where the Delaunay connectivity of
//!    points on circles and planes is degenerate and each re-triangulation undoes part of
//!    what the moves gained.
//!
//! The Delaunay tetrahedralisation of points of a convex set fills their convex hull, so
//! every cell lies in the solid and the boundary triangles are the hull of the boundary points
//! (up to the peeled flat cells).

use crate::delaunay::delaunay;
use crate::mesh::{TetMesh, dot, norm, sub};
use crate::quality::{SLIVER_DIHEDRAL_DEG, dihedral_extremes, min_dihedral_angle};
use crate::{Error, Solid};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The largest mesh we agree to build (estimated vertices); about 1 GB of working memory.
pub const MAX_VERTICES: usize = 5_000_000;

/// Volume per interior vertex in units of a³ (the density itself is set by [`POISSON_RADIUS`],
/// calibrated so the mean edge is a, see the edge-length test). With [`INTERIOR_INSET`] and the
/// hexagonal density √3/2·a² per boundary vertex it predicts the vertex counts of ball, cuboid,
/// cylinder, cone and frustum meshes at a = 0.07–0.3 within −4 % … +7 % (fitted to them).
const VOLUME_PER_VERTEX: f64 = 0.65;
/// Thickness of the boundary layer without interior vertices, in units of a.
const INTERIOR_INSET: f64 = 0.32;
/// Poisson-disk radius of interior points in units of a (sets the density before smoothing).
const POISSON_RADIUS: f64 = 0.70;
/// Interior points keep at least this distance from the boundary, in units of a (a regular
/// tetrahedron of edge a has height 0.816·a).
const BOUNDARY_GAP: f64 = 0.55;

/// Settings of the mesher; the defaults are what [`ball`] and [`mesh_solid`] use.
///
/// The accuracy knob, the mean edge a, is an argument of [`mesh_solid_with`], not a setting;
/// to ask for a vertex count instead, pass `edge_for_vertices(solid, n)?` ([`edge_for_vertices`],
/// within −4 % … +7 % of n).
#[derive(Clone, Debug, PartialEq)]
pub struct MeshOptions {
    /// Repulsion sweeps on the boundary.
    pub surface_sweeps: usize,
    /// ODT smoothing sweeps of interior points.
    pub smoothing_sweeps: usize,
    /// Rounds of sliver perturbation (each re-triangulates).
    pub sliver_rounds: usize,
    /// Passes of the final polish: vertices of cells outside the dihedral targets move to the
    /// best of a few trial positions for the cells around them, connectivity kept.
    pub polish_passes: usize,
    /// Refuse meshes estimated to need more vertices than this.
    pub max_vertices: usize,
    /// Sliver removal perturbs vertices of cells with a smaller dihedral angle (degrees).
    pub target_min_dihedral_deg: f64,
    /// ... or with a larger dihedral angle (degrees).
    pub target_max_dihedral_deg: f64,
}

impl Default for MeshOptions {
    fn default() -> Self {
        MeshOptions {
            surface_sweeps: 30,
            smoothing_sweeps: 6,
            sliver_rounds: 8,
            polish_passes: 30,
            max_vertices: MAX_VERTICES,
            target_min_dihedral_deg: 15.0,
            target_max_dihedral_deg: 155.0,
        }
    }
}

/// What the mesher did.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshReport {
    /// Boundary vertices.
    pub boundary_vertices: usize,
    /// Interior vertices.
    pub interior_vertices: usize,
    /// Cells outside the dihedral-angle targets of [`MeshOptions`] before sliver removal.
    pub slivers_before: usize,
    /// Slivers (a dihedral angle below [`SLIVER_DIHEDRAL_DEG`]) left.
    pub slivers_after: usize,
    /// Cells still outside the dihedral-angle targets.
    pub off_target_after: usize,
    /// Sliver-removal rounds run.
    pub sliver_rounds: usize,
    /// Flat tetrahedra peeled off the boundary.
    pub peeled: usize,
    /// Vertex moves of the final fixed-connectivity polish.
    pub polish_moves: usize,
}

/// A disordered tetrahedral mesh of the ball of radius `radius` centred at the origin with
/// typical edge length `edge` (the a of the paper's Methods, "Microscopic Model"; R = 1,
/// a = 0.2 there), deterministic for a given `seed`.
///
/// `edge` is the mean edge length: measured ⟨ℓ⟩ = 1.02a with spread σ ≈ 0.14a at a = 0.2 (within
/// 5 % of a for a = 0.05–0.3). The vertex count follows from it, N ≈ 4πR²/(√3/2·a²) +
/// (4πR³/3 − 0.32·a·4πR²)/(0.65·a³) ([`estimate_vertices`]): the unit ball has 1,017 vertices
/// at a = 0.2 (363 on the surface), 7,526 at a = 0.1, 57,563 at a = 0.05. Meshers that take a
/// "mesh size" need not mean the mean edge: gmsh at size 0.2 gives 661 vertices with mean edge
/// 1.24 × 0.2. For a vertex count instead of an edge use [`edge_for_vertices`] (about 650
/// vertices: a ≈ 0.234).
///
/// Boundary vertices lie on the sphere to rounding; the volume falls short of 4πR³/3 by the
/// caps cut off by the flat boundary triangles, relative error ≈ 3⟨s²⟩/(8R²) for surface edges s.
///
/// Errors: `radius` or `edge` not finite and positive, `edge` > `radius`, or more than
/// [`MAX_VERTICES`] vertices needed.
///
/// ```
/// let m = elastocap_mesh::ball(1.0, 0.4, 1).unwrap();
/// let exact = 4.0 / 3.0 * std::f64::consts::PI;
/// // Polyhedral approximation: 3a²/8 = 6 % short for a = 0.4, within a factor of 2.
/// let deficit = 1.0 - m.volume() / exact;
/// assert!(deficit > 0.03 && deficit < 0.12, "{deficit}");
/// ```
pub fn ball(radius: f64, edge: f64, seed: u64) -> Result<TetMesh, Error> {
    mesh_solid(&Solid::Ball { radius }, edge, seed)
}

/// A disordered tetrahedral mesh of a convex [`Solid`] with typical edge `edge`.
///
/// Errors as for [`ball`], with the solid's dimensions named.
///
/// ```
/// use elastocap_mesh::{Solid, mesh_solid};
/// // A box is a polyhedron: corners and edges are sampled, so the volume is exact.
/// let s = Solid::Cuboid { half_extents: [0.6, 0.4, 0.3] };
/// let m = mesh_solid(&s, 0.25, 3).unwrap();
/// assert!((m.volume() - 8.0 * 0.6 * 0.4 * 0.3).abs() < 1e-13);
/// ```
pub fn mesh_solid(solid: &Solid, edge: f64, seed: u64) -> Result<TetMesh, Error> {
    mesh_solid_with(solid, edge, seed, &MeshOptions::default()).map(|(m, _)| m)
}

/// Estimated vertex count of a mesh of `solid` at edge `edge`: boundary vertices at the
/// hexagonal density, interior ones filling the solid but a layer 0.32a thick,
///
/// N(a) ≈ A/(√3/2·a²) + max(V − 0.32·a·A, 0)/(0.65·a³),
///
/// for boundary area A and volume V; within −4 % … +7 % of the meshes built (measured for all
/// solids at a = 0.07–0.3). The unit ball at a = 0.2: 363 + 651 ≈ 1,014 (1,017 built, seed 1).
///
/// ```
/// use elastocap_mesh::{Solid, estimate_vertices};
/// let n = estimate_vertices(&Solid::Ball { radius: 1.0 }, 0.2);
/// assert!((n - 1014.0).abs() < 1.0, "{n}");
/// ```
pub fn estimate_vertices(solid: &Solid, edge: f64) -> f64 {
    let (v, a) = (solid.volume(), solid.area());
    a / (0.75f64.sqrt() * edge * edge)
        + (v - INTERIOR_INSET * edge * a).max(0.0) / (VOLUME_PER_VERTEX * edge.powi(3))
}

/// The edge a at which a mesh of `solid` has about `vertices` vertices: the inverse of
/// [`estimate_vertices`] (so within −4 % … +7 %), for asking for a vertex count instead of an
/// edge, e.g. `mesh_solid(&s, edge_for_vertices(&s, 650)?, seed)`. The unit ball with about
/// 650 vertices (the count the brief quoted for a = 0.2) needs a ≈ 0.234, since our mean edge
/// is a (gmsh's mean edge is 1.24 × its size, hence its 661 vertices at size 0.2).
///
/// Errors: an invalid solid; `vertices` fewer than the count at the largest edge allowed (half
/// the smallest dimension); more than [`MAX_VERTICES`].
///
/// ```
/// use elastocap_mesh::{Solid, edge_for_vertices, estimate_vertices};
/// let ball = Solid::Ball { radius: 1.0 };
/// let a = edge_for_vertices(&ball, 650).unwrap();
/// assert!((estimate_vertices(&ball, a) - 650.0).abs() < 1e-6 && (a - 0.234).abs() < 1e-3);
/// ```
pub fn edge_for_vertices(solid: &Solid, vertices: usize) -> Result<f64, Error> {
    solid.validate()?;
    if vertices > MAX_VERTICES {
        return Err(Error::TooLarge {
            name: "vertices",
            estimated: vertices as f64,
            limit: MAX_VERTICES,
        });
    }
    let n = vertices as f64;
    let hi = 0.5 * solid.min_dimension();
    if n < estimate_vertices(solid, hi) {
        return Err(Error::InvalidParameter {
            name: "vertices",
            value: n,
            allowed: "at least the count at the largest edge (half the smallest dimension)",
        });
    }
    // The estimate decreases with a (for a below 1.5V/(0.32A), past the largest edge allowed):
    // bisect in log a down to rounding.
    let (mut lo, mut hi) = (hi * 1e-6, hi);
    for _ in 0..200 {
        let mid = (lo * hi).sqrt();
        if estimate_vertices(solid, mid) > n {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi / lo - 1.0 < 1e-14 {
            break;
        }
    }
    Ok(hi)
}

/// [`mesh_solid`] with explicit settings, also returning what was done.
pub fn mesh_solid_with(
    solid: &Solid,
    edge: f64,
    seed: u64,
    opts: &MeshOptions,
) -> Result<(TetMesh, MeshReport), Error> {
    solid.validate()?;
    if !(edge.is_finite() && edge > 0.0) {
        return Err(Error::InvalidParameter {
            name: "edge",
            value: edge,
            allowed: "finite and > 0",
        });
    }
    if edge > 0.5 * solid.min_dimension() {
        return Err(Error::InvalidParameter {
            name: "edge",
            value: edge,
            allowed: "at most half the smallest dimension of the body",
        });
    }
    let est = estimate_vertices(solid, edge);
    if est > opts.max_vertices as f64 {
        return Err(Error::TooLarge {
            name: "edge",
            estimated: est,
            limit: opts.max_vertices,
        });
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let h = edge;
    let (surface, n_fixed) = boundary_points(solid, h, opts.surface_sweeps, &mut rng);
    let ns = surface.len();
    let mut pts = surface;
    interior_points(solid, h, &mut pts, &mut rng);

    let movable = |solid: &Solid, p: [f64; 3]| {
        solid.contains(p) && solid.boundary_distance(p) >= 0.5 * BOUNDARY_GAP * h
    };
    for _ in 0..opts.smoothing_sweeps {
        let tets = delaunay(&pts)?;
        let mut acc = vec![[0.0f64; 4]; pts.len()];
        for t in &tets {
            let p = t.map(|i| pts[i]);
            let (c, v) = circumcentre_volume(p);
            for &i in t {
                if i >= ns {
                    for k in 0..3 {
                        acc[i][k] += v * c[k];
                    }
                    acc[i][3] += v;
                }
            }
        }
        for i in ns..pts.len() {
            if acc[i][3] <= 0.0 {
                continue;
            }
            let q = [
                acc[i][0] / acc[i][3],
                acc[i][1] / acc[i][3],
                acc[i][2] / acc[i][3],
            ];
            if norm(sub(q, pts[i])) < 0.5 * h && movable(solid, q) {
                pts[i] = q;
            }
        }
    }

    // Sliver removal.
    let triangulate = |pts: &[[f64; 3]]| -> Result<(Vec<[usize; 4]>, usize), Error> {
        let mut t = delaunay(pts)?;
        let peeled = peel_flat_boundary_tets(pts, &mut t, ns);
        Ok((t, peeled))
    };
    let (mut tets, mut peeled) = triangulate(&pts)?;
    let worst = |pts: &[[f64; 3]], tets: &[[usize; 4]]| {
        let mut w = vec![f64::INFINITY; pts.len()];
        let mut bad = Vec::new();
        let mut slivers = 0;
        for t in tets {
            let (lo, hi) = dihedral_extremes(t.map(|i| pts[i]));
            let d = (lo.to_degrees() / opts.target_min_dihedral_deg)
                .min((180.0 - hi.to_degrees()) / (180.0 - opts.target_max_dihedral_deg));
            for &i in t {
                w[i] = w[i].min(d);
            }
            if d < 1.0 {
                bad.push(*t);
            }
            if lo.to_degrees() < SLIVER_DIHEDRAL_DEG {
                slivers += 1;
            }
        }
        let score = w.iter().copied().fold(f64::INFINITY, f64::min);
        (w, bad, (slivers, score))
    };
    // Better configuration: fewer slivers, then a better worst cell.
    let better = |a: (usize, f64), b: (usize, f64)| a.0 < b.0 || (a.0 == b.0 && a.1 > b.1);
    let (mut w, mut bad, mut key) = worst(&pts, &tets);
    let slivers_before = bad.len();
    let mut best = (pts.clone(), tets.clone(), peeled, key, bad.len());
    let mut rounds = 0;
    // Stochastic search with one triangulation per round: one interior vertex of each cell
    // outside the targets gets a random displacement from its base position; a displacement
    // that made the worst cell around the vertex worse is dropped (and another tried) next
    // round. The best configuration seen is kept, since moves also change cells around.
    let mut base: Vec<Option<([f64; 3], f64)>> = vec![None; pts.len()];
    for _ in 0..opts.sliver_rounds {
        for i in 0..pts.len() {
            if let Some((b, wb)) = base[i] {
                if w[i] < wb {
                    pts[i] = b;
                }
                base[i] = None;
            }
        }
        // (vertex, unit normal of the opposite face pointing at it)
        let mut chosen: Vec<(usize, [f64; 3])> = bad
            .iter()
            .filter_map(|t| {
                // Interior vertices first; a cell of boundary points only moves a free one.
                let mut inner: Vec<usize> = (0..4).filter(|&k| t[k] >= ns).collect();
                if inner.is_empty() {
                    inner = (0..4).filter(|&k| t[k] >= n_fixed).collect();
                }
                if inner.is_empty() {
                    inner = (0..4).collect();
                }
                if inner.is_empty() {
                    return None;
                }
                let k = inner[rng.random_range(0..inner.len())];
                let f = crate::mesh::FACES[k].map(|j| pts[t[j]]);
                let n = crate::mesh::cross(sub(f[1], f[0]), sub(f[2], f[0]));
                let l = norm(n);
                // Outward normal of face k points away from vertex k: flip it.
                Some((t[k], [-n[0] / l, -n[1] / l, -n[2] / l]))
            })
            .collect();
        chosen.sort_unstable_by_key(|c| c.0);
        chosen.dedup_by_key(|c| c.0);
        if chosen.is_empty() {
            break;
        }
        rounds += 1;
        for &(i, n) in &chosen {
            if i < n_fixed {
                if let Some(q) = solid.slide_feature(pts[i], h, &mut rng) {
                    base[i] = Some((pts[i], w[i]));
                    pts[i] = q;
                }
                continue;
            }
            if i < ns {
                // A free boundary point slides along the boundary.
                for _ in 0..8 {
                    let d = [
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-1.0..1.0),
                    ];
                    let q = solid.project([
                        pts[i][0] + 0.25 * h * d[0],
                        pts[i][1] + 0.25 * h * d[1],
                        pts[i][2] + 0.25 * h * d[2],
                    ]);
                    if norm(sub(q, pts[i])) < 0.3 * h && solid.same_face(pts[i], q) {
                        base[i] = Some((pts[i], w[i]));
                        pts[i] = q;
                        break;
                    }
                }
                continue;
            }
            for attempt in 0..8 {
                // First lift the vertex off the opposite face (a flat cell gains height), then
                // fall back to random displacements.
                let d: [f64; 3] = if attempt == 0 {
                    let s = 0.1 + 0.1 * rng.random::<f64>();
                    [
                        s * n[0] + 0.05 * rng.random_range(-1.0..1.0),
                        s * n[1] + 0.05 * rng.random_range(-1.0..1.0),
                        s * n[2] + 0.05 * rng.random_range(-1.0..1.0),
                    ]
                } else {
                    [
                        0.2 * rng.random_range(-1.0..1.0),
                        0.2 * rng.random_range(-1.0..1.0),
                        0.2 * rng.random_range(-1.0..1.0),
                    ]
                };
                let q = [
                    pts[i][0] + h * d[0],
                    pts[i][1] + h * d[1],
                    pts[i][2] + h * d[2],
                ];
                if movable(solid, q) {
                    base[i] = Some((pts[i], w[i]));
                    pts[i] = q;
                    break;
                }
            }
        }
        (tets, peeled) = triangulate(&pts)?;
        (w, bad, key) = worst(&pts, &tets);
        if better(key, best.3) {
            best = (pts.clone(), tets.clone(), peeled, key, bad.len());
        }
        if bad.is_empty() {
            break;
        }
    }
    let (mut pts, tets, peeled, _, _) = best;
    let moves = polish(solid, &mut pts, &tets, (ns, n_fixed), h, opts, &mut rng);
    let score = |t: &[usize; 4]| cell_score(t.map(|i| pts[i]), opts);
    let off_target = tets.iter().filter(|t| score(t) < 1.0).count();
    let mesh = TetMesh::new(pts, tets)?;
    let report = MeshReport {
        boundary_vertices: ns,
        interior_vertices: mesh.vertices.len() - ns,
        slivers_before,
        slivers_after: mesh.quality().slivers,
        off_target_after: off_target,
        sliver_rounds: rounds,
        peeled,
        polish_moves: moves,
    };
    Ok((mesh, report))
}

/// How far a cell is inside the dihedral targets of `opts`: min(θ_min/target_min,
/// (180° − θ_max)/(180° − target_max)), ≥ 1 on target; −∞ for a cell that is not positively
/// oriented (exact sign).
fn cell_score(p: [[f64; 3]; 4], opts: &MeshOptions) -> f64 {
    if crate::predicates::orient(&p[0], &p[1], &p[2], &p[3]) <= 0.0 {
        return f64::NEG_INFINITY;
    }
    let (lo, hi) = dihedral_extremes(p);
    (lo.to_degrees() / opts.target_min_dihedral_deg)
        .min((180.0 - hi.to_degrees()) / (180.0 - opts.target_max_dihedral_deg))
}

/// Final sliver removal with the connectivity kept: every vertex of a cell outside the
/// dihedral targets tries a few positions (lifted off the opposite face of that cell, or at
/// random; free boundary points projected back onto their face, rim and ring points turned
/// about the axis on their circle; corners, apex and disk centres stay) and takes the one that
/// most improves the worst cell around it. Moves only ever raise the worst score of the cells
/// they touch and keep every cell positively oriented, so the mesh stays valid and the boundary
/// points stay on the true surface. Returns the number of moves.
///
/// The re-triangulating rounds before cannot finish this near the rims and disks of
/// axisymmetric solids: there the Delaunay connectivity of points on circles and planes is
/// degenerate, and each re-triangulation undoes part of what a move gained.
fn polish(
    solid: &Solid,
    pts: &mut [[f64; 3]],
    tets: &[[usize; 4]],
    (ns, n_fixed): (usize, usize),
    h: f64,
    opts: &MeshOptions,
    rng: &mut ChaCha8Rng,
) -> usize {
    let mut star: Vec<Vec<u32>> = vec![Vec::new(); pts.len()];
    for (ti, t) in tets.iter().enumerate() {
        for &i in t {
            star[i].push(ti as u32);
        }
    }
    let star_score = |pts: &[[f64; 3]], v: usize| {
        star[v]
            .iter()
            .map(|&ti| cell_score(tets[ti as usize].map(|i| pts[i]), opts))
            .fold(f64::INFINITY, f64::min)
    };
    let mut moves = 0;
    for _ in 0..opts.polish_passes {
        let mut bad: Vec<(f64, usize)> = tets
            .iter()
            .enumerate()
            .map(|(ti, t)| (cell_score(t.map(|i| pts[i]), opts), ti))
            .filter(|&(s, _)| s < 1.0)
            .collect();
        if bad.is_empty() {
            break;
        }
        bad.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let mut moved_any = false;
        for &(_, ti) in &bad {
            let t = tets[ti];
            for k in 0..4 {
                let v = t[k];
                if cell_score(t.map(|i| pts[i]), opts) >= 1.0 {
                    break;
                }
                let p0 = pts[v];
                let f = crate::mesh::FACES[k].map(|j| pts[t[j]]);
                let n = crate::mesh::cross(sub(f[1], f[0]), sub(f[2], f[0]));
                let l = norm(n);
                // Outward normal of face k points away from vertex k: flip it.
                let lift = [-n[0] / l, -n[1] / l, -n[2] / l];
                let mut best = (star_score(pts, v), p0);
                for c in 0..12 {
                    let q = if v < n_fixed {
                        match solid.slide_feature(p0, h, rng) {
                            Some(q) => q,
                            None => break,
                        }
                    } else {
                        let s = 0.2 * h * 0.5f64.powi(c % 4);
                        let d: [f64; 3] = if c < 4 {
                            lift
                        } else {
                            let u = [0, 1, 2].map(|_| rng.random_range(-1.0..1.0));
                            let lu = norm(u).max(1e-3);
                            u.map(|x| x / lu)
                        };
                        let q = [0, 1, 2].map(|j| p0[j] + s * d[j]);
                        if v < ns {
                            let q = solid.project(q);
                            if !solid.same_face(p0, q) {
                                continue;
                            }
                            q
                        } else if solid.contains(q) {
                            q
                        } else {
                            continue;
                        }
                    };
                    pts[v] = q;
                    let s = star_score(pts, v);
                    if s > best.0 {
                        best = (s, q);
                    }
                }
                pts[v] = best.1;
                if best.1 != p0 {
                    moves += 1;
                    moved_any = true;
                }
            }
        }
        if !moved_any {
            break;
        }
    }
    moves
}

/// Removes slivers whose four vertices are boundary points (index < `ns`) and two of whose faces
/// are on the boundary, which flips the boundary edge they share to the other diagonal.
///
/// The Delaunay cells of a convex point set fill the convex hull, and the hull of points on a
/// surface that is straight along its generators (cylinder, cone) has long thin facets spanning
/// several rows of points, with flat cells under them; peeling those cells leaves the boundary
/// on the same points, off the hull by the cells' negligible thickness. Points on a sphere never
/// form such cells: their circumsphere is the sphere itself, which contains every interior point.
/// A peel is skipped when the new boundary edge is already on the boundary (non-manifold).
fn peel_flat_boundary_tets(pts: &[[f64; 3]], tets: &mut Vec<[usize; 4]>, ns: usize) -> usize {
    use std::collections::{HashMap, HashSet};
    let mut peeled = 0;
    let flat_on_boundary = |t: &[usize; 4]| {
        t.iter().all(|&i| i < ns)
            && min_dihedral_angle(t.map(|i| pts[i])).to_degrees() < SLIVER_DIHEDRAL_DEG
    };
    if !tets.iter().any(flat_on_boundary) {
        return 0;
    }
    for _pass in 0..50 {
        let mut faces: HashMap<[usize; 3], u8> = HashMap::new();
        let key = |t: &[usize; 4], f: &[usize; 3]| {
            let mut k = f.map(|j| t[j]);
            k.sort_unstable();
            k
        };
        // Only faces of boundary points can be on the hull: count those alone.
        for t in tets.iter() {
            for f in &crate::mesh::FACES {
                let k = key(t, f);
                if k[2] < ns {
                    *faces.entry(k).or_insert(0) += 1;
                }
            }
        }
        let mut surface_edges: HashSet<[usize; 2]> = HashSet::new();
        for (f, &c) in &faces {
            if c == 1 {
                surface_edges.insert([f[0], f[1]]);
                surface_edges.insert([f[1], f[2]]);
                surface_edges.insert([f[0], f[2]]);
            }
        }
        let mut touched: HashSet<[usize; 3]> = HashSet::new();
        let mut remove = vec![false; tets.len()];
        let mut any = false;
        for (ti, t) in tets.iter().enumerate() {
            if t.iter().any(|&i| i >= ns) {
                continue;
            }
            let bnd: Vec<usize> = (0..4)
                .filter(|&k| faces[&key(t, &crate::mesh::FACES[k])] == 1)
                .collect();
            if bnd.len() != 2 {
                continue;
            }
            let d = min_dihedral_angle(t.map(|i| pts[i])).to_degrees();
            if d >= SLIVER_DIHEDRAL_DEG {
                continue;
            }
            // Boundary faces are opposite vertices bnd[0], bnd[1]: those two span the new edge.
            let (c, e) = (t[bnd[0]], t[bnd[1]]);
            let new_edge = [c.min(e), c.max(e)];
            if surface_edges.contains(&new_edge) {
                continue;
            }
            let fk: Vec<[usize; 3]> = crate::mesh::FACES.iter().map(|f| key(t, f)).collect();
            if fk.iter().any(|f| touched.contains(f)) {
                continue;
            }
            touched.extend(fk);
            surface_edges.insert(new_edge);
            remove[ti] = true;
            any = true;
            peeled += 1;
        }
        if !any {
            break;
        }
        let mut k = 0;
        tets.retain(|_| {
            k += 1;
            !remove[k - 1]
        });
    }
    peeled
}

/// Centre of the circumsphere and volume of a tetrahedron.
fn circumcentre_volume(p: [[f64; 3]; 4]) -> ([f64; 3], f64) {
    let (a, b, c) = (sub(p[1], p[0]), sub(p[2], p[0]), sub(p[3], p[0]));
    let bc = crate::mesh::cross(b, c);
    let six_v = dot(a, bc);
    let (ca, ab) = (crate::mesh::cross(c, a), crate::mesh::cross(a, b));
    let (la, lb, lc) = (dot(a, a), dot(b, b), dot(c, c));
    let mut o = [0.0; 3];
    for k in 0..3 {
        o[k] = p[0][k] + (la * bc[k] + lb * ca[k] + lc * ab[k]) / (2.0 * six_v);
    }
    (o, six_v / 6.0)
}

/// A uniform grid of buckets (linked lists) for neighbour queries within `cell`.
struct Grid {
    lo: [f64; 3],
    cell: f64,
    dims: [usize; 3],
    head: Vec<u32>,
    next: Vec<u32>,
}

impl Grid {
    fn new(half: [f64; 3], cell: f64) -> Self {
        let lo = [-half[0] - cell, -half[1] - cell, -half[2] - cell];
        let dims = [0, 1, 2].map(|k| ((2.0 * half[k] + 2.0 * cell) / cell).ceil() as usize + 1);
        Grid {
            lo,
            cell,
            dims,
            head: vec![u32::MAX; dims[0] * dims[1] * dims[2]],
            next: Vec::new(),
        }
    }
    fn coord(&self, p: [f64; 3]) -> [usize; 3] {
        [0, 1, 2].map(|k| {
            (((p[k] - self.lo[k]) / self.cell).floor().max(0.0) as usize).min(self.dims[k] - 1)
        })
    }
    fn insert(&mut self, i: usize, p: [f64; 3]) {
        let c = self.coord(p);
        let id = (c[2] * self.dims[1] + c[1]) * self.dims[0] + c[0];
        if self.next.len() <= i {
            self.next.resize(i + 1, u32::MAX);
        }
        self.next[i] = self.head[id];
        self.head[id] = i as u32;
    }
    /// Calls `f` on every stored index in the 27 cells around `p`.
    fn near(&self, p: [f64; 3], mut f: impl FnMut(usize)) {
        let c = self.coord(p);
        for z in c[2].saturating_sub(1)..=(c[2] + 1).min(self.dims[2] - 1) {
            for y in c[1].saturating_sub(1)..=(c[1] + 1).min(self.dims[1] - 1) {
                for x in c[0].saturating_sub(1)..=(c[0] + 1).min(self.dims[0] - 1) {
                    let mut j = self.head[(z * self.dims[1] + y) * self.dims[0] + x];
                    while j != u32::MAX {
                        f(j as usize);
                        j = self.next[j as usize];
                    }
                }
            }
        }
    }
}

fn dist2(a: [f64; 3], b: [f64; 3]) -> f64 {
    let d = sub(a, b);
    dot(d, d)
}

/// Boundary points: fixed feature points first, then relaxed free points. Returns the points
/// and how many are fixed.
fn boundary_points(
    solid: &Solid,
    h: f64,
    sweeps: usize,
    rng: &mut ChaCha8Rng,
) -> (Vec<[f64; 3]>, usize) {
    let mut pts = solid.feature_points(h, rng);
    let nf = pts.len();
    // Hexagonal packing at spacing h has √3/2·h² of area per point.
    let target = (solid.free_area() / (0.75f64.sqrt() * h * h)).round() as usize;
    // Feature points on the edge of the free area take part of it: a quarter each on the
    // cuboid's edges and corners, half on a rim, all of a disk centre.
    let taken: f64 = pts.iter().map(|&p| solid.free_area_share(p)).sum();
    let target = (target as f64 - taken).round().max(4.0) as usize;
    let half = solid.half_box();
    let r_min = 0.75 * h;
    let mut grid = Grid::new(half, h);
    for (i, &p) in pts.iter().enumerate() {
        grid.insert(i, p);
    }
    // Dart throwing: uniform samples kept when no kept point is nearer than r_min.
    let mut misses = 0;
    while pts.len() < nf + target && misses < 50 * target {
        let p = solid.sample_free(rng);
        let mut ok = true;
        grid.near(p, |j| ok &= dist2(p, pts[j]) >= r_min * r_min);
        if ok {
            grid.insert(pts.len(), p);
            pts.push(p);
            misses = 0;
        } else {
            misses += 1;
        }
    }
    // Repulsion within 1.2 h, then back onto the boundary.
    let cutoff = 1.2 * h;
    for _ in 0..sweeps {
        let mut grid = Grid::new(half, cutoff);
        for (i, &p) in pts.iter().enumerate() {
            grid.insert(i, p);
        }
        let mut moved = pts.clone();
        for i in nf..pts.len() {
            let p = pts[i];
            let mut f = [0.0; 3];
            grid.near(p, |j| {
                if j == i {
                    return;
                }
                let d = sub(p, pts[j]);
                let l = norm(d);
                if l < cutoff && l > 0.0 {
                    let s = (cutoff - l) / l;
                    for k in 0..3 {
                        f[k] += s * d[k];
                    }
                }
            });
            let q = [p[0] + 0.15 * f[0], p[1] + 0.15 * f[1], p[2] + 0.15 * f[2]];
            moved[i] = solid.project(q);
        }
        pts = moved;
    }
    // Free points that slid onto a feature next to a fixed point would make slivers.
    let mut grid = Grid::new(half, h);
    let mut kept = Vec::with_capacity(pts.len());
    for (i, &p) in pts.iter().enumerate() {
        let mut ok = true;
        grid.near(p, |j| ok &= dist2(p, kept[j]) >= (0.5 * h) * (0.5 * h));
        if ok || i < nf {
            grid.insert(kept.len(), p);
            kept.push(p);
        }
    }
    (kept, nf)
}

/// Bridson's Poisson-disk sampling of the interior, seeded from the boundary points.
fn interior_points(solid: &Solid, h: f64, pts: &mut Vec<[f64; 3]>, rng: &mut ChaCha8Rng) {
    let r = POISSON_RADIUS * h;
    let gap = BOUNDARY_GAP * h;
    let half = solid.half_box();
    let mut grid = Grid::new(half, r);
    for (i, &p) in pts.iter().enumerate() {
        grid.insert(i, p);
    }
    let target = (solid.volume() / (VOLUME_PER_VERTEX * h.powi(3))) as usize + 1;
    let mut active: Vec<usize> = (0..pts.len()).collect();
    // One seed deep inside in case the boundary's annuli miss the interior (small bodies).
    let centre = [0.0, 0.0, 0.0];
    if solid.contains(centre) && solid.boundary_distance(centre) >= gap {
        let mut ok = true;
        grid.near(centre, |j| ok &= dist2(centre, pts[j]) >= r * r);
        if ok {
            grid.insert(pts.len(), centre);
            active.push(pts.len());
            pts.push(centre);
        }
    }
    let start = pts.len();
    while let Some(k) = (!active.is_empty()).then(|| rng.random_range(0..active.len())) {
        let c = pts[active[k]];
        let mut found = false;
        for _ in 0..24 {
            // Uniform in the shell r..2r.
            let (u, z, t): (f64, f64, f64) = (
                rng.random(),
                rng.random_range(-1.0..1.0),
                rng.random_range(0.0..std::f64::consts::TAU),
            );
            let rad = r * (1.0 + 7.0 * u).cbrt();
            let s = (1.0 - z * z).sqrt();
            let q = [
                c[0] + rad * s * t.cos(),
                c[1] + rad * s * t.sin(),
                c[2] + rad * z,
            ];
            if !solid.contains(q) || solid.boundary_distance(q) < gap {
                continue;
            }
            let mut ok = true;
            grid.near(q, |j| ok &= dist2(q, pts[j]) >= r * r);
            if ok {
                grid.insert(pts.len(), q);
                active.push(pts.len());
                pts.push(q);
                found = true;
                break;
            }
        }
        if !found {
            active.swap_remove(k);
        }
        if pts.len() - start > 4 * target + 16 {
            break;
        }
    }
}
