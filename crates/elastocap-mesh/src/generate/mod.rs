//! Disordered point sets in a convex solid and their tetrahedral mesh, in the four stages of
//! the crate docs, one file each:
//!
//! 1. `boundary`: fixed points on sharp features (corners, edges, rims) and rings on the
//!    lateral surfaces of axisymmetric solids, then dart throwing of uniform samples on the
//!    rest and a few repulsion sweeps, each followed by projection back onto the true boundary.
//! 2. `interior`: Bridson's Poisson-disk sampling seeded from the boundary points, keeping away
//!    from the boundary; then optimal-Delaunay-triangulation (ODT) smoothing of interior
//!    points: each moves to the volume-weighted mean of its cells' circumcentres,
//!    re-triangulating after every sweep.
//! 3. `triangulate`: the Delaunay tetrahedralisation ([`crate::delaunay()`]), flat cells of
//!    boundary points only peeled off.
//! 4. `slivers`: one free vertex of every cell with a dihedral angle outside [15°, 155°] is
//!    lifted off the opposite face (or moved at random, boundary points along the boundary);
//!    moves that worsen the cells around the vertex are undone, and the best configuration seen
//!    is kept. Then a polish with the connectivity fixed: each vertex of a cell still outside
//!    the targets moves to the best of a few trial positions for the cells around it (free
//!    boundary points stay on their face, rim and ring points on their circle).
//!    Re-triangulating cannot finish the job near the rims and disks of cylinders and cones,
//!    where the Delaunay connectivity of points on circles and planes is degenerate and each
//!    re-triangulation undoes part of what the moves gained.
//!
//! The Delaunay tetrahedralisation of points of a convex set fills their convex hull, so
//! every cell lies in the solid and the boundary triangles are the hull of the boundary points
//! (up to the peeled flat cells). One seed gives one random stream, drawn in stage order, so a
//! mesh is bit-for-bit the same for the same seed.

mod boundary;
mod buckets;
mod interior;
mod slivers;
mod triangulate;

use crate::mesh::TetMesh;
use crate::{Error, Solid};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The largest mesh we agree to build (estimated vertices); about 1 GB of working memory.
pub const MAX_VERTICES: usize = 5_000_000;

/// Volume per interior vertex in units of a³ (the density itself is set by [`POISSON_RADIUS`],
/// calibrated so the mean edge is a, see the edge-length test). With [`INTERIOR_INSET`] and the
/// hexagonal density √3/2·a² per boundary vertex it predicts the vertex counts of ball, cuboid,
/// cylinder, cone and frustum meshes at a = 0.07–0.3 within −4 % … +7 % (fitted to them).
pub(crate) const VOLUME_PER_VERTEX: f64 = 0.65;
/// Thickness of the boundary layer without interior vertices, in units of a.
const INTERIOR_INSET: f64 = 0.32;
/// Poisson-disk radius of interior points in units of a (sets the density before smoothing).
pub(crate) const POISSON_RADIUS: f64 = 0.70;
/// Interior points keep at least this distance from the boundary, in units of a (a regular
/// tetrahedron of edge a has height 0.816·a).
pub(crate) const BOUNDARY_GAP: f64 = 0.55;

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

/// What the mesher did, stage by stage.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshReport {
    /// Stage 1: boundary vertices.
    pub boundary_vertices: usize,
    /// Stage 1: of those, fixed points on sharp features (corners, edges, rims, apex, disk
    /// centres).
    pub feature_vertices: usize,
    /// Stage 1: free boundary points dropped for sliding next to a feature point.
    pub boundary_dropped: usize,
    /// Stage 2: interior vertices.
    pub interior_vertices: usize,
    /// Stage 2: interior-point moves of the ODT smoothing sweeps.
    pub smoothing_moves: usize,
    /// Stage 3: cells of the Delaunay tetrahedralisation of the smoothed points (flat boundary
    /// cells peeled).
    pub delaunay_cells: usize,
    /// Stage 4: cells outside the dihedral-angle targets of [`MeshOptions`] before sliver
    /// removal.
    pub slivers_before: usize,
    /// Slivers (a dihedral angle below [`SLIVER_DIHEDRAL_DEG`](crate::SLIVER_DIHEDRAL_DEG)) left.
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
/// 650 vertices (about the paper's mesh: gmsh at size 0.2) needs a ≈ 0.234, since our mean edge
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

/// [`mesh_solid`] with explicit settings, also returning what was done (stage by stage).
pub fn mesh_solid_with(
    solid: &Solid,
    edge: f64,
    seed: u64,
    opts: &MeshOptions,
) -> Result<(TetMesh, MeshReport), Error> {
    check_input(solid, edge, opts)?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let h = edge;
    // 1. Boundary points.
    let boundary = boundary::boundary_points(solid, h, opts.surface_sweeps, &mut rng);
    let (ns, n_fixed) = (boundary.points.len(), boundary.fixed);
    let mut pts = boundary.points;
    // 2. Interior points.
    interior::interior_points(solid, h, &mut pts, &mut rng);
    let smoothing_moves = interior::smooth(solid, h, &mut pts, ns, opts.smoothing_sweeps)?;
    // 3. Delaunay.
    let cells = triangulate::triangulate(&pts, ns)?;
    let delaunay_cells = cells.0.len();
    // 4. Sliver removal.
    let s = slivers::remove_slivers(solid, pts, cells, (ns, n_fixed), h, opts, &mut rng)?;
    let mesh = TetMesh::new(s.points, s.tets)?;
    let report = MeshReport {
        boundary_vertices: ns,
        feature_vertices: n_fixed,
        boundary_dropped: boundary.dropped,
        interior_vertices: mesh.vertices.len() - ns,
        smoothing_moves,
        delaunay_cells,
        slivers_before: s.before,
        slivers_after: mesh.quality().slivers,
        off_target_after: s.off_target,
        sliver_rounds: s.rounds,
        peeled: s.peeled,
        polish_moves: s.polish_moves,
    };
    Ok((mesh, report))
}

/// The checks of [`mesh_solid_with`]: a valid solid, an edge in (0, half the smallest
/// dimension], and an estimated size within `opts.max_vertices`.
fn check_input(solid: &Solid, edge: f64, opts: &MeshOptions) -> Result<(), Error> {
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
    Ok(())
}
