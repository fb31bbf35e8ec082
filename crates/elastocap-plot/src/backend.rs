//! A bitmap-backend wrapper that draws combining diacritics over their letter.

use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
};

type R<E> = Result<(), DrawingErrorKind<E>>;

/// A bitmap backend that places combining diacritics (the tilde of γ̃, κ̃, q̃, ω̃) over their base
/// letter. plotters' `ab_glyph` text path lays glyphs out one advance at a time without the font's
/// mark positioning, so a combining tilde would land *after* its letter; here the marks are taken
/// out of the string and drawn as their spacing forms centred over the letter, in the same
/// (possibly rotated) text frame. Every other call goes straight to the wrapped backend.
pub struct MarkAware<B>(pub B);

fn spacing_form(mark: char) -> Option<char> {
    Some(match mark {
        '\u{0300}' => '`',
        '\u{0301}' => '\u{00B4}',
        '\u{0302}' => '\u{02C6}',
        '\u{0303}' => '\u{02DC}',
        '\u{0304}' => '\u{00AF}',
        '\u{0307}' => '\u{02D9}',
        '\u{0308}' => '\u{00A8}',
        _ => return None,
    })
}

fn is_mark(c: char) -> bool {
    ('\u{0300}'..='\u{036F}').contains(&c)
}

impl<B: DrawingBackend> DrawingBackend for MarkAware<B> {
    type ErrorType = B::ErrorType;
    fn get_size(&self) -> (u32, u32) {
        self.0.get_size()
    }
    fn ensure_prepared(&mut self) -> R<B::ErrorType> {
        self.0.ensure_prepared()
    }
    fn present(&mut self) -> R<B::ErrorType> {
        self.0.present()
    }
    fn draw_pixel(&mut self, p: BackendCoord, c: BackendColor) -> R<B::ErrorType> {
        self.0.draw_pixel(p, c)
    }
    fn draw_line<S: BackendStyle>(
        &mut self,
        a: BackendCoord,
        b: BackendCoord,
        s: &S,
    ) -> R<B::ErrorType> {
        self.0.draw_line(a, b, s)
    }
    fn draw_rect<S: BackendStyle>(
        &mut self,
        a: BackendCoord,
        b: BackendCoord,
        s: &S,
        fill: bool,
    ) -> R<B::ErrorType> {
        self.0.draw_rect(a, b, s, fill)
    }
    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        p: I,
        s: &S,
    ) -> R<B::ErrorType> {
        self.0.draw_path(p, s)
    }
    fn draw_circle<S: BackendStyle>(
        &mut self,
        c: BackendCoord,
        r: u32,
        s: &S,
        fill: bool,
    ) -> R<B::ErrorType> {
        self.0.draw_circle(c, r, s, fill)
    }
    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        v: I,
        s: &S,
    ) -> R<B::ErrorType> {
        self.0.fill_polygon(v, s)
    }
    fn blit_bitmap(&mut self, pos: BackendCoord, size: (u32, u32), src: &[u8]) -> R<B::ErrorType> {
        self.0.blit_bitmap(pos, size, src)
    }
    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), DrawingErrorKind<B::ErrorType>> {
        let base: String = text.chars().filter(|c| !is_mark(*c)).collect();
        self.0.estimate_text_size(&base, style)
    }
    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> R<B::ErrorType> {
        if !text.chars().any(is_mark) {
            return self.0.draw_text(text, style, pos);
        }
        // Base text, and each mark with the number of base characters before it.
        let mut base = String::new();
        let mut marks = Vec::new();
        for c in text.chars() {
            if is_mark(c) {
                if let Some(s) = spacing_form(c) {
                    marks.push((base.chars().count(), s));
                }
            } else {
                base.push(c);
            }
        }
        let font_err = |e: S::FontError| DrawingErrorKind::FontError(Box::new(e));
        // The same frame as plotters' default `draw_text`: local layout, anchor shift,
        // rotation, then the anchor point.
        let ((min_x, min_y), (max_x, max_y)) = style.layout_box(&base).map_err(font_err)?;
        let (width, height) = (max_x - min_x, max_y - min_y);
        let dx = match style.anchor().h_pos {
            HPos::Left => 0,
            HPos::Right => -width,
            HPos::Center => -width / 2,
        };
        let dy = match style.anchor().v_pos {
            VPos::Top => 0,
            VPos::Center => -height / 2,
            VPos::Bottom => -height,
        };
        let trans = style.transform();
        let (w, h) = self.0.get_size();
        let inner = &mut self.0;
        let mut put = |s: &str, shift_x: i32| -> R<B::ErrorType> {
            let res = style.draw(s, (0, 0), |x, y, color| {
                let (x, y) = trans.transform(x + shift_x + dx - min_x, y + dy - min_y);
                let (x, y) = (pos.0 + x, pos.1 + y);
                if x >= 0 && x < w as i32 && y >= 0 && y < h as i32 {
                    inner.draw_pixel((x, y), color)
                } else {
                    Ok(())
                }
            });
            match res {
                Ok(r) => r,
                Err(e) => Err(DrawingErrorKind::FontError(Box::new(e))),
            }
        };
        put(&base, 0)?;
        let advance = |n: usize| -> Result<i32, DrawingErrorKind<B::ErrorType>> {
            if n == 0 {
                return Ok(min_x);
            }
            let prefix: String = base.chars().take(n).collect();
            Ok(style.layout_box(&prefix).map_err(font_err)?.1.0)
        };
        for (n, mark) in marks {
            if n == 0 {
                continue;
            }
            let (left, right) = (advance(n - 1)?, advance(n)?);
            let m = mark.to_string();
            let ((mx0, _), (mx1, _)) = style.layout_box(&m).map_err(font_err)?;
            let centre = (left + right) / 2;
            put(&m, centre - (mx0 + mx1) / 2)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::MarkAware;
    use crate::{FAMILY, init_font};
    use plotters::prelude::*;

    /// Columns of a 60×40 bitmap touched by drawing `text` at (10, 10).
    fn inked_columns(text: &str) -> (Vec<usize>, Vec<usize>) {
        init_font();
        let mut buf = vec![255u8; 60 * 40 * 3];
        {
            let root =
                MarkAware(BitMapBackend::with_buffer(&mut buf, (60, 40))).into_drawing_area();
            root.draw(&Text::new(text, (10, 10), (FAMILY, 24).into_font()))
                .unwrap();
            root.present().unwrap();
        }
        let ink = |x: usize, y: usize| buf[(y * 60 + x) * 3] < 128;
        let cols = (0..60).filter(|&x| (0..40).any(|y| ink(x, y))).collect();
        let top = (0..40).filter(|&y| (0..60).any(|x| ink(x, y))).collect();
        (cols, top)
    }

    #[test]
    fn combining_tilde_sits_over_its_letter() {
        let (plain_cols, plain_rows) = inked_columns("γ");
        let (tilde_cols, tilde_rows) = inked_columns("γ\u{303}");
        // The tilde adds ink above the letter but no width beyond it (one pixel of antialiasing).
        assert!(
            tilde_rows.first() < plain_rows.first(),
            "tilde must be above the letter"
        );
        let (lo, hi) = (plain_cols[0], *plain_cols.last().unwrap());
        assert!(
            tilde_cols.iter().all(|&x| x + 1 >= lo && x <= hi + 1),
            "{tilde_cols:?} vs {lo}..{hi}"
        );
    }
}
