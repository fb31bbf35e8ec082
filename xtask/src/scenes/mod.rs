//! The scene registry. A scene is one figure (or panel group) of the paper; it computes only
//! what that figure plots. Each area owns one module and lists its scenes there, with the
//! inputs its output depends on (for the cache of `cargo xtask reproduce`).

use crate::ctx::Ctx;

mod bodies;
mod dispersion;
mod mesh;
mod shape;
mod special;
mod spectrum;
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

/// Files and folders (relative to the workspace root) every scene's output depends on: the
/// lock file, the plotting crate and the xtask code around the scenes.
pub const COMMON_INPUTS: &[&str] = &[
    "Cargo.lock",
    "Cargo.toml",
    "crates/elastocap-plot",
    "xtask/src/ctx.rs",
    "xtask/src/plot.rs",
    "xtask/src/scenes/mod.rs",
];

/// An area's scenes and the inputs (crates with their workspace dependencies, and the scene
/// code) their output depends on besides [`COMMON_INPUTS`].
struct Area {
    scenes: fn() -> Vec<Scene>,
    inputs: &'static [&'static str],
}

const SPECIAL: &str = "crates/elastocap-special";

fn areas() -> [Area; 7] {
    [
        Area {
            scenes: special::scenes,
            inputs: &[SPECIAL, "xtask/src/scenes/special.rs"],
        },
        Area {
            scenes: dispersion::scenes,
            inputs: &[
                SPECIAL,
                "crates/elastocap-dispersion",
                "xtask/src/scenes/dispersion",
            ],
        },
        Area {
            scenes: shape::scenes,
            inputs: &[SPECIAL, "crates/elastocap-shape", "xtask/src/scenes/shape"],
        },
        Area {
            scenes: springs::scenes,
            inputs: &[
                SPECIAL,
                "crates/elastocap-dispersion",
                "crates/elastocap-mesh",
                "crates/elastocap-shape",
                "crates/elastocap-springs",
                "xtask/src/scenes/springs.rs",
            ],
        },
        Area {
            scenes: bodies::scenes,
            inputs: &[
                SPECIAL,
                "crates/elastocap-dispersion",
                "crates/elastocap-mesh",
                "crates/elastocap-shape",
                "crates/elastocap-springs",
                "xtask/src/scenes/bodies",
            ],
        },
        Area {
            scenes: spectrum::scenes,
            inputs: &[
                SPECIAL,
                "crates/elastocap-dispersion",
                "crates/elastocap-mesh",
                "crates/elastocap-shape",
                "crates/elastocap-springs",
                "xtask/src/scenes/spectrum",
            ],
        },
        Area {
            scenes: mesh::scenes,
            inputs: &["crates/elastocap-mesh", "xtask/src/scenes/mesh.rs"],
        },
    ]
}

/// All scenes, in the paper's order.
pub fn all() -> Vec<Scene> {
    areas().iter().flat_map(|a| (a.scenes)()).collect()
}

/// The inputs of the named scene: [`COMMON_INPUTS`] and its area's (empty for an unknown name).
pub fn inputs(name: &str) -> Vec<&'static str> {
    let mut v: Vec<&'static str> = COMMON_INPUTS.to_vec();
    for a in areas() {
        if (a.scenes)().iter().any(|s| s.name == name) {
            v.extend(a.inputs);
        }
    }
    v
}

/// Panels of the paper that carry no data or computed shape, with why they are not reproduced.
pub const SCHEMATIC: &[(&str, &str)] = &[
    (
        "Fig. 1a",
        "schematic: an active surface layer on a soft solid (cutaway and zoom), no data",
    ),
    (
        "Fig. 1b",
        "illustration of a nanoscale mechanism (polymer insertion, from the literature)",
    ),
    (
        "Fig. 1c",
        "illustration of an active metamaterial (from the literature)",
    ),
    (
        "Fig. 1d",
        "cartoon of the sphere-to-shape switching; the computed version is Fig. 2b and 3b",
    ),
    (
        "Fig. 1e",
        "cartoon of negative group velocity; the computed version is Fig. 2e and 2f",
    ),
    (
        "Fig. 1g",
        "cartoon of crack promotion; the paper computes nothing for it",
    ),
    (
        "Fig. 2a",
        "schematic of the stress-matching condition, Eq. StressMatch",
    ),
    (
        "Fig. MicroscopicModel a",
        "schematic of the mesh notation (vertices, edges, plaquettes, tetrahedra)",
    ),
];
