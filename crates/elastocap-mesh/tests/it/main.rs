//! Integration tests of elastocap-mesh (one binary; modules are added beside this file).

mod ball;
mod files;
mod fuzz;
mod pinned;
mod solids;
