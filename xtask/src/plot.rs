//! The plotting helpers of `elastocap-plot`, plus [`save`] and [`save_custom`], which write a
//! scene's pictures as `DIR/<scene><suffix>.svg` and `.png` and record them in its [`Ctx`].
//!
//! Everything else (charts, series, colours, [`Draw`], the bundled font) is re-exported from
//! [`elastocap_plot`].

pub use elastocap_plot::*;

use crate::ctx::Ctx;

/// `DIR/<scene><suffix>`, the base path (no extension) of a scene's picture.
fn base(ctx: &Ctx, suffix: &str) -> std::path::PathBuf {
    ctx.out_dir.join(format!("{}{}", ctx.name, suffix))
}

/// Writes `DIR/<scene><suffix>.svg` and `.png` of `picture` at `size` pixels and notes both in
/// `ctx` (see [`save_custom_to`]).
pub fn save_custom(
    ctx: &mut Ctx,
    suffix: &str,
    size: (u32, u32),
    picture: &impl Draw,
) -> anyhow::Result<()> {
    for file in save_custom_to(&base(ctx, suffix), size, picture)? {
        ctx.wrote(file);
    }
    Ok(())
}

/// Writes a grid of charts (`rows × cols`) as SVG and PNG; each panel is [`PANEL_SIZE`]
/// (560 × 420) pixels (see [`save_to`]).
pub fn save(
    ctx: &mut Ctx,
    suffix: &str,
    rows: usize,
    cols: usize,
    charts: &[Chart],
) -> anyhow::Result<()> {
    for file in save_to(&base(ctx, suffix), rows, cols, charts)? {
        ctx.wrote(file);
    }
    Ok(())
}
