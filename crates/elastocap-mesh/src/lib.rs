//! Disordered tetrahedral meshes of a ball and other solids.
#![warn(missing_docs)]
