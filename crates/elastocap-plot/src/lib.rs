//! Pictures with no system libraries: plotters with its SVG and bitmap backends and the bundled
//! DejaVu Sans font through `ab_glyph`.
//!
//! This is a presentation crate for elastocap's applications (`xtask` and the `elastocap`
//! program); no physics library depends on it (`cargo xtask tidy` checks that).
//!
//! Most pictures describe their panels declaratively with [`Chart`] (lines, dashed lines, points,
//! a cell map for phase diagrams, text labels) and call [`save_to`], which writes `<base>.svg` and
//! `<base>.png` from the same description. Pictures that need more implement [`Draw`] and call
//! [`save_custom_to`].
//!
//! Log axes are drawn by plotting log₁₀ of the data on a linear axis and labelling ticks as
//! powers of ten, so every combination of linear and log axes takes one code path.
//!
//! Bitmaps are drawn through [`MarkAware`], which puts combining diacritics (the tilde of `γ̃`,
//! `κ̃`, `q̃`) over their letter; SVG text is left to the viewer's text layout.
//!
//! Re-exports: every item is at the crate root and the modules are private.
//!
//! ```no_run
//! use elastocap_plot::{Axis, Chart, Series, color};
//! use std::path::Path;
//!
//! let chart = Chart::new("a  growth rate", Axis::log("q̃"), Axis::lin("σ̃"))
//!     .with(Series::line("κ̃ = 1", vec![(0.1, 0.2), (1.0, 0.5), (10.0, -1.0)], color(0)));
//! let files = elastocap_plot::save_to(Path::new("out/growth"), 1, 1, &[chart])?;
//! assert_eq!(files.len(), 2); // out/growth.svg, out/growth.png
//! # Ok::<(), elastocap_plot::Error>(())
//! ```
#![warn(missing_docs)]

mod backend;
mod chart;

pub use backend::MarkAware;
pub use chart::{Axis, CellMap, Chart, Grid, Label, Legend, Series, Style};

use plotters::coord::Shift;
use plotters::prelude::*;
use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::sync::Once;

/// The bundled font (DejaVu Sans, see `crates/elastocap-plot/assets/DejaVuSans-LICENSE.txt`).
const FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
/// The font family name registered for plotters.
pub const FAMILY: &str = "sans-serif";

static FONT_ONCE: Once = Once::new();

/// Registers the bundled font with plotters (idempotent; the save functions and
/// [`Chart`]'s [`Draw`] call it, custom pictures drawing text themselves on their own backend
/// should too).
pub fn init_font() {
    FONT_ONCE.call_once(|| {
        for style in [
            FontStyle::Normal,
            FontStyle::Bold,
            FontStyle::Italic,
            FontStyle::Oblique,
        ] {
            // A bundled, known-good font cannot fail to parse.
            let _ = plotters::style::register_font(FAMILY, style, FONT);
        }
    });
}

/// Why a picture could not be drawn or written.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// plotters failed: drawing, laying out text, or writing the SVG / PNG file.
    #[error("plotting failed: {message}")]
    Plot {
        /// plotters' error (its type depends on the backend), formatted.
        message: String,
    },
    /// A [`Draw`] implementation failed for a reason of its own.
    #[error(transparent)]
    Other(Box<dyn std::error::Error + Send + Sync + 'static>),
}

impl Error {
    /// Wraps an error of a [`Draw`] implementation that is not a plotters error.
    pub fn other(e: impl Into<Box<dyn std::error::Error + Send + Sync + 'static>>) -> Self {
        Error::Other(e.into())
    }
}

/// `Result` with this crate's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Maps a plotters error (whose type depends on the backend) to [`Error::Plot`]; use as
/// `.map_err(pe)?`.
pub fn pe<E: std::fmt::Debug>(e: E) -> Error {
    Error::Plot {
        message: format!("{e:?}"),
    }
}

/// Tableau-10 colours: distinguishable, also in greyscale print.
pub const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Colour `i` of [`PALETTE`], cycling.
pub fn color(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// A perceptually ordered colour for `t ∈ [0, 1]` (a viridis approximation).
pub fn viridis(t: f64) -> RGBColor {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    const STOPS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let x = t * 4.0;
    let i = (x.floor() as usize).min(3);
    let f = x - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Something that draws itself on any plotters backend.
pub trait Draw {
    /// Draws on `area` (already filled white).
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()>;
}

/// The size in pixels of one panel of [`save_to`]'s grids.
pub const PANEL_SIZE: (u32, u32) = (560, 420);

/// `<base>.<ext>`: the extension is appended, so a dot in the file stem is kept.
fn with_ext(base: &Path, ext: &str) -> PathBuf {
    let mut s = OsString::from(base.as_os_str());
    s.push(".");
    s.push(ext);
    PathBuf::from(s)
}

/// Writes `<base>.svg` and `<base>.png` of `picture` at `size` pixels and returns the paths
/// written, SVG first. `base` is the path without extension (`out/fig2b` writes `out/fig2b.svg`
/// and `out/fig2b.png`); its directory must exist. On an error the SVG may already be written.
pub fn save_custom_to(base: &Path, size: (u32, u32), picture: &impl Draw) -> Result<Vec<PathBuf>> {
    init_font();
    let svg = with_ext(base, "svg");
    {
        let root = SVGBackend::new(&svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(pe)?;
        picture.draw(&root)?;
        root.present().map_err(pe)?;
    }
    let png = with_ext(base, "png");
    {
        let root = MarkAware(BitMapBackend::new(&png, size)).into_drawing_area();
        root.fill(&WHITE).map_err(pe)?;
        picture.draw(&root)?;
        root.present().map_err(pe)?;
    }
    Ok(vec![svg, png])
}

/// Writes a grid of charts (`rows × cols`, row-major, each panel [`PANEL_SIZE`]) as
/// `<base>.svg` and `<base>.png` and returns the paths written, SVG first (see
/// [`save_custom_to`]).
pub fn save_to(base: &Path, rows: usize, cols: usize, charts: &[Chart]) -> Result<Vec<PathBuf>> {
    let size = (
        PANEL_SIZE.0 * cols.max(1) as u32,
        PANEL_SIZE.1 * rows.max(1) as u32,
    );
    save_custom_to(base, size, &Grid { rows, cols, charts })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viridis_ends() {
        assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
        assert_eq!(viridis(1.0), RGBColor(253, 231, 37));
        assert_eq!(viridis(f64::NAN), RGBColor(68, 1, 84));
    }

    #[test]
    fn save_to_writes_svg_and_png_beside_base() {
        let dir = std::env::temp_dir().join(format!("elastocap-plot-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let chart = Chart::new("t", Axis::lin("x"), Axis::log("y")).with(Series::line(
            "l",
            vec![(0.0, 1.0), (1.0, 10.0)],
            color(0),
        ));
        let files = save_to(&dir.join("a.b"), 1, 2, &[chart]).unwrap();
        assert_eq!(files, [dir.join("a.b.svg"), dir.join("a.b.png")]);
        for f in &files {
            assert!(std::fs::metadata(f).unwrap().len() > 0, "{f:?} is empty");
        }
        let png = std::fs::read(&files[1]).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        // 2 panels wide, 1 high.
        let w = u32::from_be_bytes(png[16..20].try_into().unwrap());
        let h = u32::from_be_bytes(png[20..24].try_into().unwrap());
        assert_eq!((w, h), (2 * PANEL_SIZE.0, PANEL_SIZE.1));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn errors_say_what_failed() {
        let e = pe("no such directory");
        assert_eq!(e.to_string(), "plotting failed: \"no such directory\"");
        let missing = Path::new("/nonexistent-elastocap-plot-dir/x");
        assert!(matches!(
            save_to(missing, 1, 1, &[]),
            Err(Error::Plot { .. })
        ));
        let o = Error::other("custom picture broke");
        assert_eq!(o.to_string(), "custom picture broke");
    }
}
