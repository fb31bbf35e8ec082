//! Disordered tetrahedral meshes of a ball and other solids.
//!
//! The spring model of the paper (Methods, "Microscopic Model", Fig. MicroscopicModel) runs on a
//! disordered tetrahedral mesh of a ball of radius R = 1 with typical edge a = 0.2. This crate
//! builds such meshes: boundary points spread by repulsion on the true surface, interior points by
//! Poisson-disk sampling relaxed by optimal-Delaunay smoothing, our own Bowyer–Watson Delaunay
//! tetrahedralisation with exact predicates ([`delaunay()`]), and sliver removal. Shapes and their
//! boundary projections come from `parry3d-f64`.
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
mod generate;
mod io;
mod mesh;
mod predicates;
mod quality;
mod solid;

pub use mesh::{TetMesh, Topology};
pub use solid::Solid;

pub use delaunay::delaunay;
pub use generate::{
    MAX_VERTICES, MeshOptions, MeshReport, ball, estimate_vertices, mesh_solid, mesh_solid_with,
};
pub use quality::{
    EdgeStats, Quality, SLIVER_DIHEDRAL_DEG, dihedral_angles, min_dihedral_angle, radius_ratio,
};

use std::path::PathBuf;

/// Errors of this crate.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A parameter is outside its valid range.
    #[error("invalid parameter {name} = {value}: allowed {allowed}")]
    InvalidParameter {
        /// The parameter's name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// The requested mesh would exceed the vertex limit.
    #[error("parameter {name} asks for about {estimated} vertices, more than the limit {limit}")]
    TooLarge {
        /// The parameter that sets the size.
        name: &'static str,
        /// The estimated vertex count.
        estimated: f64,
        /// The limit.
        limit: usize,
    },
    /// Degenerate geometry (coincident, coplanar or non-finite points) or an internal failure
    /// of the triangulation.
    #[error("degenerate geometry: {what}")]
    Degenerate {
        /// What is degenerate.
        what: String,
    },
    /// A mesh fails a validity check (inverted cell, non-manifold surface, bad index).
    #[error("invalid mesh: {what}")]
    InvalidMesh {
        /// What is wrong.
        what: String,
    },
    /// A file could not be parsed.
    #[error("{path}: line {line}: {what}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// The 1-based line where parsing failed.
        line: usize,
        /// What was expected.
        what: String,
    },
    /// An I/O error.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
}
