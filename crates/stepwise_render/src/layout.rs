//! Where the world lands in the picture: shared by the raster and SVG writers.

use stepwise_core::{Anchor, DVec2, Palette, Scene};

use crate::RenderError;

/// The largest side of a picture, in pixels.
pub const MAX_SIDE: u32 = 8192;

/// The smallest longer side, in pixels, of the drawing of a scene without a pixel grid.
pub const MIN_CONTINUOUS_SIDE: f64 = 560.0;

/// The longest side, in pixels, a picture of continuous geometry is drawn at: a viewport in
/// device coordinates (hundreds of units) is scaled down to it rather than refused.
pub const MAX_CONTINUOUS_SIDE: f64 = 1200.0;

/// How to draw a scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RenderOptions {
    /// Picture pixels per world unit (one grid cell).
    pub scale: f64,
    /// Colours.
    pub palette: Palette,
    /// Whether to print the scene's caption under the picture.
    pub caption: bool,
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self {
            scale: 24.0,
            palette: Palette::LIGHT,
            caption: true,
        }
    }
}

/// The picture's geometry for one scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// Picture width in pixels.
    pub width: u32,
    /// Picture height in pixels.
    pub height: u32,
    /// Picture pixels per world unit.
    pub scale: f64,
    /// Top-left corner of the world view in picture pixels.
    pub origin: DVec2,
    /// World point at the view's top-left corner.
    pub world_top_left: DVec2,
    /// Font size of labels, in pixels.
    pub font_px: f64,
    /// Caption lines, already wrapped, with the baseline of the first.
    pub caption_lines: Vec<String>,
    /// Baseline of the first caption line.
    pub caption_top: f64,
    /// Baseline of the panel's heading, when it has one.
    pub title_top: f64,
    /// Whether the scene is continuous geometry (no pixel grid): its labels sit just beside their
    /// points rather than beyond a cell's half width.
    pub gridless: bool,
}

impl Layout {
    /// Lays out `scene` with `options`, refusing pictures over [`MAX_SIDE`].
    ///
    /// A scene without a pixel grid (clipping, shapes in space) is continuous geometry whose units
    /// need not be pixels: it is scaled up, if need be, to [`MIN_CONTINUOUS_SIDE`] pixels across,
    /// or down to [`MAX_CONTINUOUS_SIDE`].
    pub fn new(scene: &Scene, options: &RenderOptions) -> Result<Self, RenderError> {
        let mut scale = options.scale.clamp(1.0, 256.0);
        let gridless = !scene
            .shapes
            .iter()
            .any(|shape| matches!(shape, stepwise_core::Shape::Grid { .. }));
        let longest = scene.view.size().max_element();
        if gridless && longest > 0.0 && longest * scale < MIN_CONTINUOUS_SIDE {
            scale = (MIN_CONTINUOUS_SIDE / longest).min(256.0);
        }
        if gridless && longest * scale > MAX_CONTINUOUS_SIDE {
            scale = MAX_CONTINUOUS_SIDE / longest;
        }
        let font_px = (scale * 0.5).clamp(11.0, 18.0);
        let margin_left = font_px * 4.0;
        let margin = font_px * 1.5;
        // A panel's heading sits above its picture.
        let title_h = if scene.title.is_empty() {
            0.0
        } else {
            font_px.max(14.0) * 1.6
        };
        let size = scene.view.size() * scale;
        let view_w = size.x.max(1.0);
        let view_h = size.y.max(1.0);
        let width_f = (view_w + margin_left + margin).ceil().max(160.0);
        let mut caption_lines = Vec::new();
        let caption_font = font_px.max(14.0);
        if options.caption && !scene.caption.is_empty() {
            let chars_per_line = ((width_f - 2.0 * margin) / (caption_font * 0.6))
                .floor()
                .max(10.0) as usize;
            caption_lines = wrap(&scene.caption, chars_per_line);
        }
        let caption_h = caption_lines.len() as f64 * caption_font * 1.35;
        let grid_labels_h = font_px * 1.8;
        let height_f =
            (title_h + margin + view_h + grid_labels_h + caption_h + margin * 0.5).ceil();
        if width_f > f64::from(MAX_SIDE) || height_f > f64::from(MAX_SIDE) {
            return Err(RenderError::TooLarge {
                width: width_f as u64,
                height: height_f as u64,
                limit: MAX_SIDE,
            });
        }
        Ok(Self {
            width: width_f as u32,
            height: height_f as u32,
            scale,
            origin: DVec2::new(margin_left, title_h + margin),
            world_top_left: DVec2::new(scene.view.min.x, scene.view.max.y),
            font_px,
            caption_top: title_h + margin + view_h + grid_labels_h + caption_font,
            title_top: font_px.max(14.0) * 1.2,
            caption_lines,
            gridless,
        })
    }

    /// Picture position of a world point (y flips: the world's y grows upwards).
    pub fn to_picture(&self, world: DVec2) -> DVec2 {
        DVec2::new(
            self.origin.x + (world.x - self.world_top_left.x) * self.scale,
            self.origin.y + (self.world_top_left.y - world.y) * self.scale,
        )
    }

    /// Font size of the caption.
    pub fn caption_font_px(&self) -> f64 {
        self.font_px.max(14.0)
    }

    /// Every how many cells a coordinate label fits along an axis.
    pub fn label_every(&self) -> i64 {
        stepwise_core::label_interval(self.scale, self.font_px * 3.2)
    }

    /// Whether grid lines are far enough apart to draw.
    pub fn draws_grid_lines(&self) -> bool {
        self.scale >= 4.0
    }

    /// The grid's lines (cell borders) in picture coordinates, or none when cells are too small.
    pub(crate) fn grid_lines(&self, min: [i64; 2], max: [i64; 2]) -> Vec<[DVec2; 2]> {
        if !self.draws_grid_lines() {
            return Vec::new();
        }
        let lo = DVec2::new(min[0] as f64 - 0.5, min[1] as f64 - 0.5);
        let hi = DVec2::new(max[0] as f64 + 0.5, max[1] as f64 + 0.5);
        let vertical = (min[0]..=max[0] + 1).map(|x| {
            let x = x as f64 - 0.5;
            [DVec2::new(x, lo.y), DVec2::new(x, hi.y)]
        });
        let horizontal = (min[1]..=max[1] + 1).map(|y| {
            let y = y as f64 - 0.5;
            [DVec2::new(lo.x, y), DVec2::new(hi.x, y)]
        });
        vertical
            .chain(horizontal)
            .map(|[a, b]| [self.to_picture(a), self.to_picture(b)])
            .collect()
    }

    /// The coordinate labels along the grid's lower and left edges: text, position, anchor.
    pub(crate) fn grid_labels(&self, min: [i64; 2], max: [i64; 2]) -> Vec<(String, DVec2, Anchor)> {
        let every = self.label_every();
        let lo = DVec2::new(min[0] as f64 - 0.5, min[1] as f64 - 0.5);
        let font = self.font_px;
        let columns = (min[0]..=max[0])
            .filter(|x| x.rem_euclid(every) == 0)
            .map(|x| {
                let at = self.to_picture(DVec2::new(x as f64, lo.y)) + DVec2::new(0.0, font);
                (x.to_string(), at, Anchor::Center)
            });
        let rows = (min[1]..=max[1])
            .filter(|y| y.rem_euclid(every) == 0)
            .map(|y| {
                let at = self.to_picture(DVec2::new(lo.x, y as f64)) - DVec2::new(font * 0.5, 0.0);
                (y.to_string(), at, Anchor::Right)
            });
        columns.chain(rows).collect()
    }

    /// The square drawn for the pixel cell `(x, y)`: top-left corner and side. A small gap keeps
    /// neighbouring cells apart when they are large enough to show it.
    pub(crate) fn cell_square(&self, x: i64, y: i64) -> (DVec2, f64) {
        let inset = if self.scale >= 12.0 { 1.5 } else { 0.0 };
        let corner = self.to_picture(DVec2::new(x as f64 - 0.5, y as f64 + 0.5));
        (corner + DVec2::splat(inset), self.scale - 2.0 * inset)
    }

    /// Where a point's label starts: to the right, clear of the cell column the point sits in.
    pub(crate) fn point_label_at(&self, center: DVec2, dot_radius: f64) -> DVec2 {
        let clear_of_cell = if self.gridless {
            0.0
        } else {
            self.scale * 0.5 + 4.0
        };
        center + DVec2::new(clear_of_cell.max(dot_radius + 8.0), 0.0)
    }

    /// The scene's labels placed in the picture (above the caption) so that none overlaps
    /// another; `width` measures a text at the label size.
    pub(crate) fn labels(
        &self,
        scene: &Scene,
        width: &dyn Fn(&str) -> f64,
    ) -> Vec<stepwise_core::PlacedLabel> {
        let font_px = self.font_px;
        let bottom = if self.caption_lines.is_empty() {
            f64::from(self.height)
        } else {
            self.caption_top - self.caption_font_px()
        };
        let dot = dot_px(self.scale);
        let to_screen = |world: DVec2| self.to_picture(world);
        let measure = |text: &str| DVec2::new(width(text), font_px * 1.2);
        stepwise_core::place_labels(
            scene,
            &stepwise_core::LabelSpace {
                to_screen: &to_screen,
                measure: &measure,
                offset: self.point_label_at(DVec2::ZERO, dot).x,
                bounds: (DVec2::ZERO, DVec2::new(f64::from(self.width), bottom)),
            },
        )
    }
}

/// Greedy word wrap at `width` characters.
pub(crate) fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// Geometry of an arrowhead at `to`, pointing from `from`: the two back corners.
pub(crate) fn arrowhead(from: DVec2, to: DVec2, length: f64) -> Option<(DVec2, DVec2)> {
    let direction = (to - from).try_normalize()?;
    let back = to - direction * length;
    let side = direction.perp() * length * 0.45;
    Some((back + side, back - side))
}

/// The stroke width for shapes, in picture pixels.
pub(crate) fn stroke_px(scale: f64) -> f64 {
    (scale * 0.08).clamp(1.5, 4.0)
}

/// The radius of a point's dot, in picture pixels.
pub(crate) fn dot_px(scale: f64) -> f64 {
    (scale * 0.14).clamp(2.5, 7.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrapping_keeps_words_whole() {
        assert_eq!(
            wrap("d = -3 <= 0 so choose E", 10),
            ["d = -3 <=", "0 so", "choose E"]
        );
        assert!(wrap("", 10).is_empty());
    }
}
