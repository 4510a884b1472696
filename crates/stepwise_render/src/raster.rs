//! The tiny-skia backend: Scene -> Pixmap -> PNG, and frames -> GIF.

use image::RgbaImage;
use stepwise_core::{Anchor, DVec2, Image, Palette, Rgba, Role, Scene, Shape};
use tiny_skia::{
    Color, ColorU8, FillRule, FilterQuality, LineCap, Paint, PathBuilder, Pixmap, PixmapPaint,
    PremultipliedColorU8, Rect, Stroke, StrokeDash, Transform,
};

use crate::gif::{RgbaFrame, encode_gif};
use crate::layout::{arrowhead, dot_px, stroke_px};
use crate::text::TextPainter;
use crate::{Layout, RenderError, RenderOptions};

/// A new pixmap, or the error for a picture too large to allocate.
fn new_pixmap(width: u32, height: u32) -> Result<Pixmap, RenderError> {
    Pixmap::new(width, height).ok_or(RenderError::TooLarge {
        width: u64::from(width),
        height: u64::from(height),
        limit: crate::layout::MAX_SIDE,
    })
}

/// Draws `scene` into a new pixmap: its panels side by side, the caption under all of them.
pub fn render_pixmap(scene: &Scene, options: &RenderOptions) -> Result<Pixmap, RenderError> {
    if scene.panels.is_empty() {
        return render_panel(scene, options);
    }
    let parts = crate::compose::parts(scene);
    let no_caption = RenderOptions {
        caption: false,
        ..*options
    };
    let pictures = parts
        .iter()
        .map(|part| render_panel(part, &no_caption))
        .collect::<Result<Vec<_>, _>>()?;
    let sizes: Vec<(u32, u32)> = pictures.iter().map(|p| (p.width(), p.height())).collect();
    let frame = crate::compose::Frame::new(&sizes, &scene.caption, options)?;
    let mut pixmap = new_pixmap(frame.width, frame.height)?;
    pixmap.fill(color(options.palette.background));
    for (picture, x) in pictures.iter().zip(&frame.lefts) {
        pixmap.draw_pixmap(
            *x as i32,
            0,
            picture.as_ref(),
            &PixmapPaint::default(),
            Transform::identity(),
            None,
        );
    }
    let mut text = TextPainter::new();
    for (i, line) in frame.caption_lines.iter().enumerate() {
        let y = frame.caption_top + i as f64 * frame.caption_font_px * 1.35;
        draw_text(
            &mut pixmap,
            &mut text,
            line,
            DVec2::new(frame.caption_left, y),
            Anchor::Left,
            frame.caption_font_px,
            options.palette.color(Role::Label),
        );
    }
    Ok(pixmap)
}

/// Draws one panel (its panels ignored) into a new pixmap.
fn render_panel(scene: &Scene, options: &RenderOptions) -> Result<Pixmap, RenderError> {
    // Shapes in space are drawn from the scene's own orbit.
    let flat = scene.flattened(None);
    let scene: &Scene = &flat;
    let layout = Layout::new(scene, options)?;
    let mut pixmap = new_pixmap(layout.width, layout.height)?;
    let mut canvas = Canvas {
        pixmap: &mut pixmap,
        layout: &layout,
        palette: options.palette,
        text: TextPainter::new(),
    };
    canvas.pixmap.fill(color(options.palette.background));
    for shape in &scene.shapes {
        canvas.shape(shape);
    }
    // Labels last, placed so that none overlaps another.
    let labels = layout.labels(scene, &|text| canvas.text.width(text, layout.font_px));
    for label in &labels {
        // Only a text over an image gets its backing here; point names are drawn bare in the
        // raster pictures, as they always were (the SVG and the app back them too).
        if label.over_image
            && let Some(alpha) = label.backing_alpha()
        {
            canvas.backing(label, alpha);
        }
        canvas.text(
            &label.text,
            label.at,
            Anchor::Left,
            layout.font_px,
            label.role,
        );
    }
    if !scene.title.is_empty() {
        canvas.text(
            &scene.title,
            DVec2::new(layout.origin.x * 0.25, layout.title_top),
            Anchor::Left,
            layout.caption_font_px(),
            Role::Label,
        );
    }
    for (i, line) in layout.caption_lines.iter().enumerate() {
        let y = layout.caption_top + i as f64 * layout.caption_font_px() * 1.35;
        canvas.text(
            line,
            DVec2::new(layout.origin.x * 0.25, y),
            Anchor::Left,
            layout.caption_font_px(),
            Role::Label,
        );
    }
    Ok(pixmap)
}

/// Draws `scene` as PNG bytes.
pub fn render_png(scene: &Scene, options: &RenderOptions) -> Result<Vec<u8>, RenderError> {
    render_pixmap(scene, options)?
        .encode_png()
        .map_err(|error| RenderError::Encode(error.to_string()))
}

/// Draws `scene` as a straight-alpha RGBA image (for GIF frames and image comparisons).
pub fn render_rgba(scene: &Scene, options: &RenderOptions) -> Result<RgbaImage, RenderError> {
    let pixmap = render_pixmap(scene, options)?;
    let mut data = Vec::with_capacity(pixmap.data().len());
    for pixel in pixmap.pixels() {
        let c = pixel.demultiply();
        data.extend_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
    }
    RgbaImage::from_raw(pixmap.width(), pixmap.height(), data)
        .ok_or_else(|| RenderError::Encode("pixel buffer has the wrong size".to_owned()))
}

/// Encodes scenes as an endlessly looping animated GIF, `frame_ms` milliseconds per frame. Frames of
/// different sizes are drawn at the size of the first, anchored top-left.
pub fn render_gif(
    scenes: &[Scene],
    options: &RenderOptions,
    frame_ms: u32,
) -> Result<Vec<u8>, RenderError> {
    let frames = scenes
        .iter()
        .map(|scene| {
            let image = render_rgba(scene, options)?;
            Ok(RgbaFrame {
                width: image.width(),
                height: image.height(),
                pixels: image.into_raw(),
            })
        })
        .collect::<Result<Vec<_>, RenderError>>()?;
    encode_gif(&frames, frame_ms, options.palette.background)
}

fn color(rgba: Rgba) -> Color {
    Color::from_rgba8(rgba[0], rgba[1], rgba[2], rgba[3])
}

fn paint(rgba: Rgba) -> Paint<'static> {
    let mut paint = Paint::default();
    paint.set_color(color(rgba));
    paint.anti_alias = true;
    paint
}

struct Canvas<'a> {
    pixmap: &'a mut Pixmap,
    layout: &'a Layout,
    palette: Palette,
    text: TextPainter,
}

impl Canvas<'_> {
    fn shape(&mut self, shape: &Shape) {
        match shape {
            Shape::Grid { min, max } => self.grid(*min, *max),
            Shape::Cells { cells, role } => self.cells(cells, *role),
            Shape::Segment {
                from,
                to,
                role,
                dashed,
            } => {
                let width = stroke_px(self.layout.scale);
                self.line(*from, *to, *role, width, *dashed);
            }
            Shape::Ellipse {
                center,
                radii,
                role,
            } => self.ellipse(*center, *radii, *role),
            Shape::Point { at, role, .. } => self.point(*at, *role),
            Shape::Arrow { from, to, role } => self.arrow(*from, *to, *role),
            Shape::Polygon { points, role } => self.polygon(points, *role),
            Shape::Image(image) => self.image(image),
            Shape::Polyline {
                points,
                role,
                dashed,
            } => {
                let mut builder = PathBuilder::new();
                for (i, p) in points.iter().enumerate() {
                    let p = self.layout.to_picture(*p);
                    if i == 0 {
                        builder.move_to(p.x as f32, p.y as f32);
                    } else {
                        builder.line_to(p.x as f32, p.y as f32);
                    }
                }
                let width = stroke_px(self.layout.scale);
                self.stroke_path(builder, self.palette.color(*role), width, *dashed);
            }
            // Drawn with the points' names once the shapes are (see `Layout::labels`).
            Shape::Text { .. } => {}
        }
    }

    fn stroke_path(&mut self, builder: PathBuilder, rgba: Rgba, width: f64, dashed: bool) {
        let Some(path) = builder.finish() else {
            return;
        };
        let mut stroke = Stroke {
            width: width as f32,
            line_cap: LineCap::Round,
            ..Stroke::default()
        };
        if dashed {
            let dash = (width * 3.0) as f32;
            stroke.dash = StrokeDash::new(vec![dash, dash], 0.0);
        }
        self.pixmap
            .stroke_path(&path, &paint(rgba), &stroke, Transform::identity(), None);
    }

    fn fill_path(&mut self, builder: PathBuilder, rgba: Rgba) {
        if let Some(path) = builder.finish() {
            self.pixmap.fill_path(
                &path,
                &paint(rgba),
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
    }

    fn grid(&mut self, min: [i64; 2], max: [i64; 2]) {
        let mut builder = PathBuilder::new();
        for [a, b] in self.layout.grid_lines(min, max) {
            builder.move_to(a.x as f32, a.y as f32);
            builder.line_to(b.x as f32, b.y as f32);
        }
        self.stroke_path(builder, self.palette.color(Role::Grid), 1.0, false);
        let size = self.layout.font_px * 0.85;
        for (text, at, anchor) in self.layout.grid_labels(min, max) {
            self.text(&text, at, anchor, size, Role::Guide);
        }
    }

    fn cells(&mut self, cells: &[[i64; 2]], role: Role) {
        let mut paint = paint(self.palette.color(role));
        paint.anti_alias = false;
        for &[x, y] in cells {
            let (corner, side) = self.layout.cell_square(x, y);
            if let Some(rect) =
                Rect::from_xywh(corner.x as f32, corner.y as f32, side as f32, side as f32)
            {
                self.pixmap
                    .fill_rect(rect, &paint, Transform::identity(), None);
            }
        }
    }

    fn line(&mut self, from: DVec2, to: DVec2, role: Role, width: f64, dashed: bool) {
        let (a, b) = (self.layout.to_picture(from), self.layout.to_picture(to));
        let mut builder = PathBuilder::new();
        builder.move_to(a.x as f32, a.y as f32);
        builder.line_to(b.x as f32, b.y as f32);
        self.stroke_path(builder, self.palette.color(role), width, dashed);
    }

    fn ellipse(&mut self, center: DVec2, radii: DVec2, role: Role) {
        let top_left = self
            .layout
            .to_picture(center + DVec2::new(-radii.x, radii.y));
        let size = radii * 2.0 * self.layout.scale;
        let width = stroke_px(self.layout.scale);
        if size.x < 0.5 || size.y < 0.5 {
            // A degenerate ellipse is a segment (or a point): draw what is left of it.
            self.line(center - radii, center + radii, role, width, false);
            return;
        }
        let Some(rect) = Rect::from_xywh(
            top_left.x as f32,
            top_left.y as f32,
            size.x as f32,
            size.y as f32,
        ) else {
            return;
        };
        let mut builder = PathBuilder::new();
        builder.push_oval(rect);
        self.stroke_path(builder, self.palette.color(role), width, false);
    }

    /// A point's dot; its name is drawn with the other labels (see `Layout::labels`).
    fn point(&mut self, at: DVec2, role: Role) {
        let center = self.layout.to_picture(at);
        let radius = dot_px(self.layout.scale);
        if let Some(dot) = PathBuilder::from_circle(center.x as f32, center.y as f32, radius as f32)
        {
            self.pixmap.fill_path(
                &dot,
                &paint(self.palette.color(role)),
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
    }

    fn arrow(&mut self, from: DVec2, to: DVec2, role: Role) {
        let width = stroke_px(self.layout.scale) * 0.75;
        self.line(from, to, role, width, false);
        let (a, b) = (self.layout.to_picture(from), self.layout.to_picture(to));
        if let Some((left, right)) = arrowhead(a, b, (self.layout.scale * 0.35).clamp(6.0, 14.0)) {
            let mut builder = PathBuilder::new();
            builder.move_to(b.x as f32, b.y as f32);
            builder.line_to(left.x as f32, left.y as f32);
            builder.line_to(right.x as f32, right.y as f32);
            builder.close();
            self.fill_path(builder, self.palette.color(role));
        }
    }

    fn polygon(&mut self, points: &[DVec2], role: Role) {
        let mut builder = PathBuilder::new();
        for (i, p) in points.iter().enumerate() {
            let p = self.layout.to_picture(*p);
            if i == 0 {
                builder.move_to(p.x as f32, p.y as f32);
            } else {
                builder.line_to(p.x as f32, p.y as f32);
            }
        }
        builder.close();
        let rgba = self.palette.color(role);
        let fill = [rgba[0], rgba[1], rgba[2], role.fill_alpha()];
        let outline = builder.clone();
        self.fill_path(builder, fill);
        self.stroke_path(outline, rgba, stroke_px(self.layout.scale), false);
    }

    /// A box of the background colour at opacity `alpha` under a label that lies on an image (as
    /// the SVG and the app draw it).
    fn backing(&mut self, label: &stepwise_core::PlacedLabel, alpha: u8) {
        let (lo, hi) = label.bounds();
        if let Some(rect) = Rect::from_ltrb(
            (lo.x - 2.0) as f32,
            lo.y as f32,
            (hi.x + 2.0) as f32,
            hi.y as f32,
        ) {
            let [r, g, b, _] = self.palette.background;
            self.pixmap.fill_path(
                &PathBuilder::from_rect(rect),
                &paint([r, g, b, alpha]),
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
    }

    fn text(&mut self, text: &str, at: DVec2, anchor: Anchor, size_px: f64, role: Role) {
        let rgba = self.palette.color(role);
        draw_text(self.pixmap, &mut self.text, text, at, anchor, size_px, rgba);
    }

    /// The image in one draw: a pixmap of its pixels, scaled up with nearest-neighbour filtering.
    fn image(&mut self, image: &Image) {
        let (Ok(width), Ok(height)) = (u32::try_from(image.width), u32::try_from(image.height))
        else {
            return;
        };
        let Some(mut source) = Pixmap::new(width, height) else {
            return;
        };
        for (pixel, rgba) in source
            .pixels_mut()
            .iter_mut()
            .zip(image.rows_from_top(&self.palette))
        {
            *pixel = ColorU8::from_rgba(rgba[0], rgba[1], rgba[2], rgba[3]).premultiply();
        }
        let top_left = self
            .layout
            .to_picture(image.bounds().min + DVec2::new(0.0, image.bounds().size().y));
        let scale = self.layout.scale as f32;
        let paint = PixmapPaint {
            quality: FilterQuality::Nearest,
            ..PixmapPaint::default()
        };
        let transform =
            Transform::from_row(scale, 0.0, 0.0, scale, top_left.x as f32, top_left.y as f32);
        self.pixmap
            .draw_pixmap(0, 0, source.as_ref(), &paint, transform, None);
    }
}

/// Draws text with `painter` onto `pixmap`, blending its coverage.
fn draw_text(
    pixmap: &mut Pixmap,
    painter: &mut TextPainter,
    text: &str,
    at: DVec2,
    anchor: Anchor,
    size_px: f64,
    rgba: Rgba,
) {
    let (width, height) = (i64::from(pixmap.width()), i64::from(pixmap.height()));
    let pixels = pixmap.pixels_mut();
    painter.draw(text, at, anchor, size_px, |x, y, coverage| {
        if (0..width).contains(&x) && (0..height).contains(&y) {
            let index = (y * width + x) as usize;
            if let Some(pixel) = pixels.get_mut(index) {
                *pixel = blend(*pixel, rgba, coverage);
            }
        }
    });
}

/// Source-over blending of a straight-alpha colour with `coverage` onto a premultiplied pixel.
fn blend(dst: PremultipliedColorU8, rgba: Rgba, coverage: f32) -> PremultipliedColorU8 {
    let alpha = f32::from(rgba[3]) / 255.0 * coverage.clamp(0.0, 1.0);
    let mix = |src: u8, dst: u8| -> u8 {
        (f32::from(src) * alpha + f32::from(dst) * (1.0 - alpha))
            .round()
            .clamp(0.0, 255.0) as u8
    };
    let out_alpha = mix(255, dst.alpha());
    let red = mix(rgba[0], dst.red()).min(out_alpha);
    let green = mix(rgba[1], dst.green()).min(out_alpha);
    let blue = mix(rgba[2], dst.blue()).min(out_alpha);
    PremultipliedColorU8::from_rgba(red, green, blue, out_alpha).unwrap_or(dst)
}
