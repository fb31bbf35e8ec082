//! Disordered tetrahedral meshes of a ball and other solids.
//!
//! The spring model of the paper (Methods, "Microscopic Model", Fig. MicroscopicModel) runs on a
//! disordered tetrahedral mesh of a ball of radius R = 1 with typical edge a = 0.2. This crate
//! builds such meshes ([`ball`], [`mesh_solid`] for any [`Solid`], [`TetMesh::stretched`] for
//! ellipsoids):
//!
//! 1. boundary points by dart throwing and repulsion on the true surface (fixed points on corners,
//!    edges and rims; rings on the lateral surfaces of cylinders and cones), each projected back
//!    with `parry3d-f64`'s nearest-point queries;
//! 2. interior points by Poisson-disk sampling, relaxed by optimal-Delaunay (ODT) smoothing;
//! 3. our Bowyer–Watson Delaunay tetrahedralisation ([`delaunay()`]) with Shewchuk's exact
//!    predicates (`robust`) and a symbolic perturbation for co-spherical points (points on a
//!    sphere are co-spherical by construction);
//! 4. sliver removal: vertices of cells with a dihedral angle below 15° or above 155° are moved
//!    (and flat cells on non-spherical boundaries peeled), first re-triangulating after each
//!    round, then with the connectivity fixed, until none is left: no sliver below
//!    [`SLIVER_DIHEDRAL_DEG`] in any solid; cones keep a few cells at their fixed apex off the
//!    targets (measured 13.8°–164.1°).
//!
//! The accuracy knob is the edge a. The mean edge length is a (±5 %, spread σ ≈ 0.13a), so the
//! unit ball at a = 0.2 has about 1,000 vertices (gmsh at mesh size 0.2 gives 661 with mean edge
//! 1.24a; [`edge_for_vertices`] gives the edge for a vertex count, a ≈ 0.234 for 650).
//! The volume falls short of 4πR³/3 by the caps under the flat boundary triangles,
//! relatively ≈ 3⟨s²⟩/(8R²) ≈ 3a²/(8R²) (1.5 % at a = 0.2). Tetrahedra are positively
//! oriented: (b − a)·((c − a) × (d − a)) > 0. [`TetMesh::topology`] gives the edges, the outward
//! boundary triangles, the surface/bulk edge classification and the triangle pairs of the bending
//! energy; [`TetMesh::write_vtu`], [`TetMesh::read_vtu`] and [`TetMesh::read_msh`] move meshes
//! to and from ParaView, meshio, gmsh and TetGen (via gmsh or meshio).
//!
//! Re-exports: every item is at the crate root and the modules are private, except the small
//! `[f64; 3]` helpers ([`vec3`]), a namespace other crates may share.
//!
//! ```
//! let mesh = elastocap_mesh::ball(1.0, 0.3, 7).unwrap();
//! let topo = mesh.topology().unwrap();
//! // A ball: closed surface with Euler characteristic V − E + F = 2.
//! assert_eq!(topo.surface_euler_characteristic(), 2);
//! ```
#![warn(missing_docs)]
// Index loops over x, y, z components read like the formulas they implement.
#![allow(clippy::needless_range_loop)]

mod delaunay;
mod error;
mod generate;
mod io;
mod mesh;
mod predicates;
mod quality;
mod solid;
pub mod vec3;

pub use mesh::{TetMesh, Topology};
pub use solid::Solid;

pub use delaunay::delaunay;
pub use error::Error;
pub use generate::{
    MAX_VERTICES, MeshOptions, MeshReport, ball, edge_for_vertices, estimate_vertices, mesh_solid,
    mesh_solid_with,
};
pub use quality::{
    EdgeStats, Quality, SLIVER_DIHEDRAL_DEG, dihedral_angles, dihedral_extremes,
    min_dihedral_angle, radius_ratio,
};
