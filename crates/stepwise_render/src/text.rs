//! Text for the raster pictures: Hack (the monospace font egui ships) rasterized with `ab_glyph`.

use ab_glyph::{Font, FontRef, PxScale, ScaleFont, point};
use stepwise_core::{Anchor, DVec2};

/// A loaded font.
pub(crate) struct TextPainter {
    font: Option<FontRef<'static>>,
}

impl TextPainter {
    pub fn new() -> Self {
        // The font is compiled in; if it ever failed to parse, pictures are drawn without text.
        Self {
            font: FontRef::try_from_slice(crate::fonts::HACK).ok(),
        }
    }

    /// `ab_glyph` scales a font to the height from its descender to its ascender; SVG and CSS
    /// sizes (and the layout's 0.6 em per character) count the em square. The same `size_px`
    /// thus draws the same text as the SVG export, and as the browser's PNG drawn from it.
    fn px_scale(font: &FontRef<'_>, size_px: f64) -> PxScale {
        let em = font.units_per_em().unwrap_or(1.0);
        PxScale::from(size_px as f32 * font.height_unscaled() / em)
    }

    /// Width of `text` at `size_px`.
    pub fn width(&self, text: &str, size_px: f64) -> f64 {
        let Some(font) = &self.font else {
            return 0.0;
        };
        let scaled = font.as_scaled(Self::px_scale(font, size_px));
        text.chars()
            .map(|c| f64::from(scaled.h_advance(font.glyph_id(c))))
            .sum()
    }

    /// Calls `plot(x, y, coverage)` for every covered picture pixel of `text` placed at `at` with
    /// `anchor` (vertically centred on `at`).
    pub fn draw(
        &self,
        text: &str,
        at: DVec2,
        anchor: Anchor,
        size_px: f64,
        mut plot: impl FnMut(i64, i64, f32),
    ) {
        let Some(font) = &self.font else {
            return;
        };
        let px_scale = Self::px_scale(font, size_px);
        let scaled = font.as_scaled(px_scale);
        let width = self.width(text, size_px);
        let left = match anchor {
            Anchor::Left => at.x,
            Anchor::Center => at.x - width / 2.0,
            Anchor::Right => at.x - width,
        };
        // Centre the x-height band on `at`.
        let baseline = at.y + f64::from(scaled.ascent() + scaled.descent()) / 2.0;
        let mut caret = left as f32;
        for c in text.chars() {
            let id = font.glyph_id(c);
            let glyph = id.with_scale_and_position(px_scale, point(caret, baseline as f32));
            caret += scaled.h_advance(id);
            if let Some(outline) = font.outline_glyph(glyph) {
                let bounds = outline.px_bounds();
                outline.draw(|gx, gy, coverage| {
                    plot(
                        i64::from(bounds.min.x as i32) + i64::from(gx),
                        i64::from(bounds.min.y as i32) + i64::from(gy),
                        coverage,
                    );
                });
            }
        }
    }
}
