//! The SVG backend: the same layout as the raster pictures, as text.

use std::fmt::Write as _;

use base64::Engine as _;
use stepwise_core::{Anchor, DVec2, Image, Palette, Rgba, Role, Scene, Shape};

use crate::fonts::FONT_FAMILY;
use crate::layout::{arrowhead, dot_px, stroke_px};
use crate::{Layout, RenderError, RenderOptions};

/// Turns an image's pixels (width, height, 4 bytes RGBA per pixel, top row first) into the URL of
/// an image file, normally `data:image/png;base64,...`; `None` leaves the image out.
pub type EncodeImage<'a> = &'a dyn Fn(u32, u32, &[u8]) -> Option<String>;

/// Writes `scene` as a standalone SVG document with the geometry of the PNG at the same options:
/// its panels side by side (each a nested `<svg>`), the caption under them. Raster images are
/// embedded as PNGs encoded by `tiny-skia`.
#[cfg(feature = "raster")]
pub fn render_svg(scene: &Scene, options: &RenderOptions) -> Result<String, RenderError> {
    render_svg_with(scene, options, &png_data_url)
}

/// A PNG data URL of the pixels, encoded by `tiny-skia`.
#[cfg(feature = "raster")]
fn png_data_url(width: u32, height: u32, rgba: &[u8]) -> Option<String> {
    let mut source = tiny_skia::Pixmap::new(width, height)?;
    for (pixel, rgba) in source.pixels_mut().iter_mut().zip(rgba.chunks_exact(4)) {
        *pixel = tiny_skia::ColorU8::from_rgba(rgba[0], rgba[1], rgba[2], rgba[3]).premultiply();
    }
    let png = source.encode_png().ok()?;
    Some(format!(
        "data:image/png;base64,{}",
        base64::engine::general_purpose::STANDARD.encode(png)
    ))
}

/// [`render_svg`] with raster images embedded by `encode_image` (in the browser the page's canvas
/// encodes them, so that the web module needs no PNG encoder).
pub fn render_svg_with(
    scene: &Scene,
    options: &RenderOptions,
    encode_image: EncodeImage<'_>,
) -> Result<String, RenderError> {
    if scene.panels.is_empty() {
        return render_panel(scene, options, encode_image).map(|(svg, _)| svg);
    }
    let no_caption = RenderOptions {
        caption: false,
        ..*options
    };
    let parts = crate::compose::parts(scene)
        .iter()
        .map(|part| render_panel(part, &no_caption, encode_image))
        .collect::<Result<Vec<_>, _>>()?;
    let sizes: Vec<(u32, u32)> = parts.iter().map(|(_, size)| *size).collect();
    let frame = crate::compose::Frame::new(&sizes, &scene.caption, options)?;
    let (w, h) = (frame.width, frame.height);
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}">"#
    );
    let _ = writeln!(
        out,
        r#"<rect width="{w}" height="{h}" fill="{}"/>"#,
        css(options.palette.background)
    );
    for ((svg, _), x) in parts.iter().zip(&frame.lefts) {
        // A nested document keeps each panel's coordinates; only its position is added.
        let inner = svg.replacen(
            r#"<svg xmlns="http://www.w3.org/2000/svg" "#,
            &format!(r#"<svg x="{x}" y="0" "#),
            1,
        );
        out.push_str(&inner);
    }
    for (i, line) in frame.caption_lines.iter().enumerate() {
        let y = frame.caption_top + i as f64 * frame.caption_font_px * 1.35;
        let _ = writeln!(
            out,
            r#"<text xml:space="preserve" x="{:.2}" y="{y:.2}" font-family="{FONT_FAMILY}" font-size="{:.1}" fill="{}" dominant-baseline="central">{}</text>"#,
            frame.caption_left,
            frame.caption_font_px,
            css(options.palette.color(Role::Label)),
            escape(line)
        );
    }
    out.push_str("</svg>\n");
    Ok(out)
}

/// One panel (its panels ignored) as a standalone SVG document, with its size.
fn render_panel(
    scene: &Scene,
    options: &RenderOptions,
    encode_image: EncodeImage<'_>,
) -> Result<(String, (u32, u32)), RenderError> {
    // Shapes in space are drawn from the scene's own orbit.
    let flat = scene.flattened(None);
    let scene: &Scene = &flat;
    let layout = Layout::new(scene, options)?;
    let mut writer = SvgWriter {
        out: String::new(),
        layout: &layout,
        palette: options.palette,
        encode_image,
    };
    writer.begin();
    for shape in &scene.shapes {
        writer.shape(shape);
    }
    // Labels last, placed so that none overlaps another. Monospace: 0.6 em per character.
    let font_px = layout.font_px;
    for label in layout.labels(scene, &|text| text.chars().count() as f64 * font_px * 0.6) {
        writer.label(&label);
    }
    if !scene.title.is_empty() {
        writer.text(
            &scene.title,
            DVec2::new(layout.origin.x * 0.25, layout.title_top),
            Anchor::Left,
            layout.caption_font_px(),
            Role::Label,
        );
    }
    for (i, line) in layout.caption_lines.iter().enumerate() {
        let y = layout.caption_top + i as f64 * layout.caption_font_px() * 1.35;
        writer.text(
            line,
            DVec2::new(layout.origin.x * 0.25, y),
            Anchor::Left,
            layout.caption_font_px(),
            Role::Label,
        );
    }
    writer.out.push_str("</svg>\n");
    Ok((writer.out, (layout.width, layout.height)))
}

fn css(rgba: Rgba) -> String {
    format!("#{:02x}{:02x}{:02x}", rgba[0], rgba[1], rgba[2])
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

struct SvgWriter<'a> {
    out: String,
    layout: &'a Layout,
    palette: Palette,
    encode_image: EncodeImage<'a>,
}

impl SvgWriter<'_> {
    fn begin(&mut self) {
        let (w, h) = (self.layout.width, self.layout.height);
        let _ = writeln!(
            self.out,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}">"#
        );
        let _ = writeln!(
            self.out,
            r#"<rect width="{w}" height="{h}" fill="{}"/>"#,
            css(self.palette.background)
        );
    }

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
                self.line(*from, *to, *role, stroke_px(self.layout.scale), *dashed);
            }
            Shape::Ellipse {
                center,
                radii,
                role,
            } => {
                let c = self.layout.to_picture(*center);
                let r = *radii * self.layout.scale;
                let _ = writeln!(
                    self.out,
                    r#"<ellipse cx="{:.2}" cy="{:.2}" rx="{:.2}" ry="{:.2}" fill="none" stroke="{}" stroke-width="{:.2}"/>"#,
                    c.x,
                    c.y,
                    r.x,
                    r.y,
                    css(self.palette.color(*role)),
                    stroke_px(self.layout.scale)
                );
            }
            Shape::Point { at, role, .. } => self.point(*at, *role),
            Shape::Arrow { from, to, role } => {
                self.line(
                    *from,
                    *to,
                    *role,
                    stroke_px(self.layout.scale) * 0.75,
                    false,
                );
                let (a, b) = (self.layout.to_picture(*from), self.layout.to_picture(*to));
                if let Some((l, r)) = arrowhead(a, b, (self.layout.scale * 0.35).clamp(6.0, 14.0)) {
                    let _ = writeln!(
                        self.out,
                        r#"<polygon points="{:.2},{:.2} {:.2},{:.2} {:.2},{:.2}" fill="{}"/>"#,
                        b.x,
                        b.y,
                        l.x,
                        l.y,
                        r.x,
                        r.y,
                        css(self.palette.color(*role))
                    );
                }
            }
            Shape::Polygon { points, role } => {
                let list: Vec<String> = points
                    .iter()
                    .map(|p| {
                        let p = self.layout.to_picture(*p);
                        format!("{:.2},{:.2}", p.x, p.y)
                    })
                    .collect();
                let color = css(self.palette.color(*role));
                let _ = writeln!(
                    self.out,
                    r#"<polygon points="{}" fill="{color}" fill-opacity="{:.2}" stroke="{color}" stroke-width="{:.2}"/>"#,
                    list.join(" "),
                    f64::from(role.fill_alpha()) / 255.0,
                    stroke_px(self.layout.scale)
                );
            }
            // Drawn with the points' names once the shapes are (see `Layout::labels`).
            Shape::Text { .. } => {}
            Shape::Image(image) => self.image(image),
            Shape::Polyline {
                points,
                role,
                dashed,
            } => self.polyline(points, *role, *dashed),
        }
    }

    fn polyline(&mut self, points: &[DVec2], role: Role, dashed: bool) {
        let list: Vec<String> = points
            .iter()
            .map(|p| {
                let p = self.layout.to_picture(*p);
                format!("{:.2},{:.2}", p.x, p.y)
            })
            .collect();
        let width = stroke_px(self.layout.scale);
        let dash = if dashed {
            format!(
                r#" stroke-dasharray="{:.1} {:.1}""#,
                width * 3.0,
                width * 3.0
            )
        } else {
            String::new()
        };
        let _ = writeln!(
            self.out,
            r#"<polyline points="{}" fill="none" stroke="{}" stroke-width="{width:.2}"{dash}/>"#,
            list.join(" "),
            css(self.palette.color(role)),
        );
    }

    /// The image as one embedded PNG, scaled up without smoothing.
    fn image(&mut self, image: &Image) {
        let (Ok(width), Ok(height)) = (u32::try_from(image.width), u32::try_from(image.height))
        else {
            return;
        };
        let rgba: Vec<u8> = image
            .rows_from_top(&self.palette)
            .into_iter()
            .flatten()
            .collect();
        let Some(url) = (self.encode_image)(width, height, &rgba) else {
            return;
        };
        let bounds = image.bounds();
        let top_left = self
            .layout
            .to_picture(DVec2::new(bounds.min.x, bounds.max.y));
        let size = bounds.size() * self.layout.scale;
        let _ = writeln!(
            self.out,
            r#"<image x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}" preserveAspectRatio="none" image-rendering="pixelated" style="image-rendering:pixelated" href="{url}"/>"#,
            top_left.x, top_left.y, size.x, size.y
        );
    }

    /// A point's dot; its name is drawn with the other labels (see `Layout::labels`).
    fn point(&mut self, at: DVec2, role: Role) {
        let c = self.layout.to_picture(at);
        let radius = dot_px(self.layout.scale);
        let _ = writeln!(
            self.out,
            r#"<circle cx="{:.2}" cy="{:.2}" r="{radius:.2}" fill="{}"/>"#,
            c.x,
            c.y,
            css(self.palette.color(role))
        );
    }

    /// A placed label; a point's name, or a text over an image, on a backing, so that it reads
    /// over lines and pixels.
    fn label(&mut self, label: &stepwise_core::PlacedLabel) {
        if let Some(alpha) = label.backing_alpha() {
            let _ = writeln!(
                self.out,
                r#"<rect x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}" fill="{}" fill-opacity="{:.2}"/>"#,
                label.at.x - 2.0,
                label.at.y - label.size.y / 2.0,
                label.size.x + 4.0,
                label.size.y,
                css(self.palette.background),
                f64::from(alpha) / 255.0
            );
        }
        self.text(
            &label.text,
            label.at,
            Anchor::Left,
            self.layout.font_px,
            label.role,
        );
    }

    fn grid(&mut self, min: [i64; 2], max: [i64; 2]) {
        let color = css(self.palette.color(Role::Grid));
        let lines = self.layout.grid_lines(min, max);
        if !lines.is_empty() {
            let mut path = String::new();
            for [a, b] in lines {
                let _ = write!(path, "M{:.2} {:.2}L{:.2} {:.2}", a.x, a.y, b.x, b.y);
            }
            let _ = writeln!(
                self.out,
                r#"<path d="{path}" stroke="{color}" stroke-width="1" fill="none"/>"#
            );
        }
        let size = self.layout.font_px * 0.85;
        for (text, at, anchor) in self.layout.grid_labels(min, max) {
            self.text(&text, at, anchor, size, Role::Guide);
        }
    }

    fn cells(&mut self, cells: &[[i64; 2]], role: Role) {
        let _ = writeln!(self.out, r#"<g fill="{}">"#, css(self.palette.color(role)));
        for &[x, y] in cells {
            let (corner, side) = self.layout.cell_square(x, y);
            let _ = writeln!(
                self.out,
                r#"<rect x="{:.2}" y="{:.2}" width="{side:.2}" height="{side:.2}"/>"#,
                corner.x, corner.y
            );
        }
        self.out.push_str("</g>\n");
    }

    fn line(&mut self, from: DVec2, to: DVec2, role: Role, width: f64, dashed: bool) {
        let (a, b) = (self.layout.to_picture(from), self.layout.to_picture(to));
        let dash = if dashed {
            format!(r#" stroke-dasharray="{0:.2} {0:.2}""#, width * 3.0)
        } else {
            String::new()
        };
        let _ = writeln!(
            self.out,
            r#"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="{}" stroke-width="{width:.2}" stroke-linecap="round"{dash}/>"#,
            a.x,
            a.y,
            b.x,
            b.y,
            css(self.palette.color(role))
        );
    }

    fn text(&mut self, text: &str, at: DVec2, anchor: Anchor, size_px: f64, role: Role) {
        let anchor = match anchor {
            Anchor::Left => "start",
            Anchor::Center => "middle",
            Anchor::Right => "end",
        };
        let _ = writeln!(
            self.out,
            r#"<text xml:space="preserve" x="{:.2}" y="{:.2}" font-family="{FONT_FAMILY}" font-size="{size_px:.1}" fill="{}" text-anchor="{anchor}" dominant-baseline="central">{}</text>"#,
            at.x,
            at.y,
            css(self.palette.color(role)),
            escape(text)
        );
    }
}

/// `svg` with the labels' font (Hack, cut down as the app ships it) embedded as a data URL, for
/// rasterizing the SVG where Hack is not installed: the browser draws an SVG image without the
/// page's fonts, and the picture should look like the CLI's PNG.
pub fn with_embedded_font(svg: &str) -> String {
    let Some(end_of_root) = svg.find('>') else {
        return svg.to_owned();
    };
    let font = base64::engine::general_purpose::STANDARD.encode(crate::fonts::HACK);
    format!(
        "{}<style>@font-face{{font-family:Hack;src:url(data:font/ttf;base64,{font})}}</style>{}",
        &svg[..=end_of_root],
        &svg[end_of_root + 1..]
    )
}
