//! The scene registry. A scene is one figure (or panel group) of the paper; it computes only
//! what that figure plots. Each area owns one module and lists its scenes there.

use crate::ctx::Ctx;

mod dispersion;
mod mesh;
mod shape;
mod special;
mod springs;

/// One reproducible figure.
pub struct Scene {
    /// The name used on the command line, e.g. `fig2b`.
    pub name: &'static str,
    /// The paper figure it reproduces, e.g. `Fig. 2b`.
    pub figure: &'static str,
    /// One line on what it shows.
    pub about: &'static str,
    /// Computes the data, records it in the context and draws the picture(s).
    pub run: fn(&mut Ctx) -> anyhow::Result<()>,
}

/// All scenes, in the paper's order.
pub fn all() -> Vec<Scene> {
    let mut v = Vec::new();
    v.extend(special::scenes());
    v.extend(dispersion::scenes());
    v.extend(shape::scenes());
    v.extend(springs::scenes());
    v.extend(mesh::scenes());
    v
}
