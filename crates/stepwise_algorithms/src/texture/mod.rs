//! Texture mapping (script 8.5): textures as rasters of texels, the mapping of texture space to a
//! surface's parameters and back, and what a pixel covers in the texture.
//!
//! Texture space runs `u` across and `v` up, both from 0 to 1 over the texture; texel `(i, j)`
//! covers `[i / w, (i + 1) / w] x [j / h, (j + 1) / h]`. Every algorithm of the section samples
//! its texture through [`Texels`], so a value in a table is the value the picture shows.

#![allow(
    clippy::doc_markdown,
    reason = "the docs write the script's formulas (θ = A u + B, P_s x P_t), which are not code"
)]
#![allow(
    clippy::many_single_char_names,
    reason = "the script names its constants A, B, C, D and its coordinates u, v, x, y, z"
)]

pub mod bump;
pub mod filtering;
pub mod images;
pub mod inverse;
pub mod mapping;
pub mod reflection;
pub mod render;
pub mod subdivision;

use std::sync::Arc;

use glam::DVec2;
use serde::{Deserialize, Serialize};
use stepwise_core::edit::{Choice, Editor, Field, Lines, Number};
use stepwise_core::{Image, InputError, Pixels, Readout, Role, Scene, Shape, WorldRect};

/// The largest texture side, in texels (an image larger than this is averaged down to it).
pub const MAX_TEXELS: u32 = 512;

/// A texture: a procedural one, written in JSON as `{"lines": 64}`, `{"checker": 8}` or
/// `{"bricks": 4}`, or the user's own image, `{"image": "photo.png"}` (see [`images`]).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Texture {
    /// The script's line texture (Fig. 8.26 a): `n` x `n` texels (at least 8), one-texel lines
    /// at the texels holding u and v = 0, 1/4, 1/2, 3/4 and at the far edges.
    Lines(u32),
    /// A checkerboard of `n` x `n` squares, [`CHECKER_SQUARE`] texels each.
    Checker(u32),
    /// `n` rows of bricks, each twice as long as it is high, every other row shifted by half a
    /// brick, with mortar between them; [`BRICK_ROW`] texels a row.
    Bricks(u32),
    /// An image opened by the user, by its name in [`images`].
    Image(String),
}

/// Texels per side of a checkerboard's square.
pub const CHECKER_SQUARE: u32 = 8;
/// Texels per row of bricks.
pub const BRICK_ROW: u32 = 16;

/// The kinds of [`Texture`], for the editor's choice.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TextureKind {
    /// [`Texture::Lines`].
    Lines,
    /// [`Texture::Checker`].
    Checker,
    /// [`Texture::Bricks`].
    Bricks,
    /// [`Texture::Image`].
    Image,
}

impl Choice for TextureKind {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::Lines, "lines (the script's 64 x 64)"),
        (Self::Checker, "checkerboard"),
        (Self::Bricks, "bricks"),
        (Self::Image, "your image (drop a PNG or JPEG)"),
    ];
}

/// The counts the editor offers (texels for lines, squares for a checkerboard, rows of bricks).
const COUNT: Number = Number::range(1.0, 512.0).snap(1.0);
// Each kind's own limits are checked by `validated` (lines at least 8, at most 512 texels).

impl Texture {
    /// The script's 64 x 64 line texture.
    pub const SCRIPT: Self = Self::Lines(64);

    /// Its kind.
    pub const fn kind(&self) -> TextureKind {
        match self {
            Self::Lines(_) => TextureKind::Lines,
            Self::Checker(_) => TextureKind::Checker,
            Self::Bricks(_) => TextureKind::Bricks,
            Self::Image(_) => TextureKind::Image,
        }
    }

    /// Its count (texels, squares or rows; 0 for an image).
    pub const fn count(&self) -> u32 {
        match self {
            Self::Lines(n) | Self::Checker(n) | Self::Bricks(n) => *n,
            Self::Image(_) => 0,
        }
    }

    /// A procedural texture of `kind` with `count`, or for [`TextureKind::Image`] the image
    /// opened last (none yet: an empty name, which validation refuses with a hint).
    pub fn of_kind(kind: TextureKind, count: u32) -> Self {
        match kind {
            TextureKind::Lines => Self::Lines(count),
            TextureKind::Checker => Self::Checker(count),
            TextureKind::Bricks => Self::Bricks(count),
            TextureKind::Image => Self::Image(images::latest().unwrap_or_default()),
        }
    }

    /// The texels across and up of a procedural texture, which is square (0 for an image: see
    /// [`Texture::size`]).
    pub const fn side(&self) -> u32 {
        match self {
            Self::Lines(n) => *n,
            Self::Checker(n) => n.saturating_mul(CHECKER_SQUARE),
            Self::Bricks(n) => n.saturating_mul(BRICK_ROW),
            Self::Image(_) => 0,
        }
    }

    /// Its texels across and up, without building them (0 x 0 for an image that is not open).
    pub fn size(&self) -> [usize; 2] {
        match self {
            Self::Image(name) => images::get(name).map_or([0; 2], |image| image.size()),
            procedural => [procedural.side() as usize; 2],
        }
    }

    /// A short name for narration: `the 64 x 64 line texture`.
    pub fn describe(&self) -> String {
        let side = self.side();
        match self {
            Self::Lines(_) => format!("the {side} x {side} line texture"),
            Self::Checker(n) => {
                format!("a checkerboard of {n} x {n} squares ({side} x {side} texels)")
            }
            Self::Bricks(n) => format!("a wall of {n} rows of bricks ({side} x {side} texels)"),
            Self::Image(name) => images::get(name).map_or_else(
                || format!("the image {name}"),
                |image| format!("your image {}", image.describe()),
            ),
        }
    }

    /// Checks the count against the texture's limits, or that the image named is open; `field`
    /// names it in the message.
    pub fn validated(&self, field: &str) -> Result<(), InputError> {
        let (least, name) = match self {
            Self::Lines(_) => (8, "texels across"),
            Self::Checker(_) => (1, "squares across"),
            Self::Bricks(_) => (1, "rows of bricks"),
            Self::Image(name) => return image_validated(name, field),
        };
        let n = self.count();
        if n < least {
            return Err(InputError::field(
                field,
                format!("{n} {name} is too few: at least {least}"),
            ));
        }
        if self.side() > MAX_TEXELS {
            return Err(InputError::field(
                field,
                format!(
                    "{n} {name} makes {} texels across, more than the allowed {MAX_TEXELS}",
                    self.side()
                ),
            ));
        }
        Ok(())
    }

    /// Its texels (an image's are shared, not copied).
    pub fn texels(&self) -> Arc<Texels> {
        if let Self::Image(name) = self {
            if let Some(image) = images::get(name) {
                return image.texels;
            }
            // Not reached: a run takes its texels once, when it starts, right after validation
            // refused an input naming an image that is not open.
            return Self::SCRIPT.texels();
        }
        let side = self.side().max(1) as usize;
        let mut values = Vec::with_capacity(side * side);
        for j in 0..side {
            for i in 0..side {
                values.push(self.texel(i, j, side));
            }
        }
        Arc::new(Texels {
            width: side,
            height: side,
            values,
        })
    }

    fn texel(&self, i: usize, j: usize, side: usize) -> [f32; 3] {
        const PAPER: [f32; 3] = [0.96, 0.94, 0.86];
        const INK: [f32; 3] = [0.12, 0.14, 0.32];
        match self {
            Self::Lines(_) => {
                // At the texels holding u = 0, 1/4, 1/2, 3/4, and the last one.
                let on = |k: usize| (0..4).any(|q| k == q * side / 4) || k + 1 == side;
                if on(i) || on(j) { INK } else { PAPER }
            }
            Self::Checker(_) => {
                let square = CHECKER_SQUARE as usize;
                if (i / square + j / square).is_multiple_of(2) {
                    [0.92, 0.92, 0.9]
                } else {
                    [0.16, 0.16, 0.2]
                }
            }
            Self::Bricks(_) => {
                let row = BRICK_ROW as usize;
                let (course, y) = (j / row, j % row);
                // Every other course starts half a brick (one row height) later.
                let shifted = i + if course % 2 == 1 { row } else { 0 };
                let x = shifted % (2 * row);
                let mortar = row / 8;
                if y < mortar || x < mortar {
                    [0.84, 0.82, 0.77]
                } else {
                    // A slight change of shade from brick to brick, as fired bricks have.
                    let brick = (shifted / (2 * row) + 3 * course) % 4;
                    let shade = 0.05 * brick as f32;
                    [0.66 + shade, 0.25 + shade * 0.5, 0.16]
                }
            }
            // Never reached: `texels` takes an image's texels from the store.
            Self::Image(_) => [0.5; 3],
        }
    }

    /// Visits the texture's fields: its kind, then its count or the image's name (the field
    /// names and keys are `field`'s).
    pub fn edit(&mut self, e: &mut dyn Editor, field: &TextureFields) {
        let mut kind = self.kind();
        e.choose(
            &Field::new(field.name, field.label).key(field.key),
            &mut kind,
        );
        if kind != self.kind() {
            *self = Self::of_kind(
                kind,
                match kind {
                    TextureKind::Lines => 64,
                    TextureKind::Checker => 8,
                    TextureKind::Bricks | TextureKind::Image => 4,
                },
            );
        }
        if let Self::Image(name) = self {
            e.lines(
                &Field::new(field.image_name, "image").key(field.image_key),
                &mut ImageName(name),
            );
            return;
        }
        let mut count = self.count();
        let name = match kind {
            TextureKind::Lines => field.count_names[0],
            TextureKind::Checker => field.count_names[1],
            TextureKind::Bricks | TextureKind::Image => field.count_names[2],
        };
        e.size(
            &Field::new(name, field.count_label).key(field.count_key),
            &mut count,
            &COUNT,
        );
        *self = Self::of_kind(kind, count);
    }
}

/// The fields a texture is edited with.
#[derive(Debug, Clone, Copy)]
pub struct TextureFields {
    /// The kind's JSON path.
    pub name: &'static str,
    /// The kind's label.
    pub label: &'static str,
    /// The kind's link key.
    pub key: &'static str,
    /// The count's JSON path for each kind (lines, checker, bricks).
    pub count_names: [&'static str; 3],
    /// The count's label.
    pub count_label: &'static str,
    /// The count's link key.
    pub count_key: &'static str,
    /// The image name's JSON path.
    pub image_name: &'static str,
    /// The image name's link key.
    pub image_key: &'static str,
}

/// An image's name as a one-line text field (a link carries the name, never the pixels).
struct ImageName<'a>(&'a mut String);

impl Lines for ImageName<'_> {
    fn syntax(&self) -> &'static str {
        "the image's name as opened in the app (dropped, or with Open image); for the CLI, an image file"
    }

    fn lines(&self) -> Vec<String> {
        vec![self.0.clone()]
    }

    fn set_lines(&mut self, lines: &[&str]) -> Result<(), String> {
        // A name typed over two lines is one name with a space (names keep single spaces).
        *self.0 = lines
            .iter()
            .map(|line| line.trim())
            .filter(|line| !line.is_empty())
            .collect::<Vec<_>>()
            .join(" ");
        Ok(())
    }
}

/// An input's image must be open: a link or a JSON file names it, but cannot carry it.
fn image_validated(name: &str, field: &str) -> Result<(), InputError> {
    if name.is_empty() {
        return Err(InputError::field(
            field,
            "no image is open: drop a PNG or JPEG on the app (or use Open image) to use it as the \
             texture",
        ));
    }
    if images::get(name).is_none() {
        return Err(InputError::field(
            format!("{field}.image"),
            format!(
                "the image `{name}` is not open here (a link names an image but cannot carry \
                 it): drop it on the app or use Open image; with the CLI, name the image file in \
                 the input"
            ),
        ));
    }
    Ok(())
}

/// The fields of an input's `texture`.
pub const TEXTURE_FIELDS: TextureFields = TextureFields {
    name: "texture",
    label: "texture",
    key: "tex",
    count_names: ["texture.lines", "texture.checker", "texture.bricks"],
    count_label: "texels / squares / rows",
    count_key: "texn",
    image_name: "texture.image",
    image_key: "teximg",
};

/// A raster of texels, row 0 at v = 0.
#[derive(Debug, Clone, PartialEq)]
pub struct Texels {
    /// Texels across (along u).
    pub width: usize,
    /// Texels up (along v).
    pub height: usize,
    /// The colours, row by row from v = 0, each channel 0 to 1.
    pub values: Vec<[f32; 3]>,
}

/// A texel sampled: where, and with what weight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tap {
    /// The texel (wrapped into the texture).
    pub texel: [usize; 2],
    /// Its weight in the sample.
    pub weight: f64,
}

impl Texels {
    /// The texel at `(i, j)`, repeating the texture beyond its edges.
    pub fn at(&self, i: i64, j: i64) -> [f64; 3] {
        let [i, j] = self.wrapped(i, j);
        self.values
            .get(j * self.width + i)
            .map_or([0.0; 3], |c| c.map(f64::from))
    }

    fn wrapped(&self, i: i64, j: i64) -> [usize; 2] {
        let wrap = |k: i64, n: usize| {
            let n = i64::try_from(n.max(1)).unwrap_or(i64::MAX);
            usize::try_from(k.rem_euclid(n)).unwrap_or(0)
        };
        [wrap(i, self.width), wrap(j, self.height)]
    }

    /// The texel that holds `(u, v)`.
    pub fn texel_of(&self, u: f64, v: f64) -> [i64; 2] {
        [
            texel_index(u * self.width as f64),
            texel_index(v * self.height as f64),
        ]
    }

    /// The nearest texel's colour.
    pub fn nearest(&self, u: f64, v: f64) -> [f64; 3] {
        let [i, j] = self.texel_of(u, v);
        self.at(i, j)
    }

    /// The four texels around `(u, v)` (texel centres at `(i + 1/2) / w`) and their bilinear
    /// weights.
    pub fn bilinear_taps(&self, u: f64, v: f64) -> [Tap; 4] {
        let x = u * self.width as f64 - 0.5;
        let y = v * self.height as f64 - 0.5;
        let (i, j) = (texel_index(x), texel_index(y));
        let (fx, fy) = (x - i as f64, y - j as f64);
        let tap = |di: i64, dj: i64, weight: f64| Tap {
            texel: self.wrapped(i + di, j + dj),
            weight,
        };
        [
            tap(0, 0, (1.0 - fx) * (1.0 - fy)),
            tap(1, 0, fx * (1.0 - fy)),
            tap(0, 1, (1.0 - fx) * fy),
            tap(1, 1, fx * fy),
        ]
    }

    /// The bilinear interpolation between the four texels around `(u, v)`.
    pub fn bilinear(&self, u: f64, v: f64) -> [f64; 3] {
        self.weighted(&self.bilinear_taps(u, v))
    }

    /// The taps' weighted sum.
    pub fn weighted(&self, taps: &[Tap]) -> [f64; 3] {
        let mut sum = [0.0; 3];
        for tap in taps {
            let [i, j] = tap.texel;
            let c = self.at(i as i64, j as i64);
            for (s, c) in sum.iter_mut().zip(c) {
                *s += tap.weight * c;
            }
        }
        sum
    }

    /// The texels a rectangle `[u0, u1] x [v0, v1]` of texture space covers, each weighted by the
    /// part of it covered (the weights sum to 1): the average over the rectangle.
    pub fn area_taps(&self, u: [f64; 2], v: [f64; 2]) -> Vec<Tap> {
        let (w, h) = (self.width as f64, self.height as f64);
        let (x0, x1) = (u[0].min(u[1]) * w, u[0].max(u[1]) * w);
        let (y0, y1) = (v[0].min(v[1]) * h, v[0].max(v[1]) * h);
        let area = (x1 - x0) * (y1 - y0);
        if area.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            let [i, j] = self.texel_of(u[0], v[0]);
            return vec![Tap {
                texel: self.wrapped(i, j),
                weight: 1.0,
            }];
        }
        let mut taps = Vec::new();
        for j in texel_index(y0)..=texel_index(y1) {
            let dy = (y1.min(j as f64 + 1.0) - y0.max(j as f64)).max(0.0);
            for i in texel_index(x0)..=texel_index(x1) {
                let dx = (x1.min(i as f64 + 1.0) - x0.max(i as f64)).max(0.0);
                // A sliver left by rounding (u = 0.0625000000007) is no texel of the box.
                if dx * dy > 1e-9 {
                    taps.push(Tap {
                        texel: self.wrapped(i, j),
                        weight: dx * dy / area,
                    });
                }
            }
        }
        taps
    }

    /// The panel showing the texture, its coordinates under the pointer; texel `(i, j)` is
    /// centred on world `(i, j)`, so `(u, v)` sits at [`Texels::world`].
    pub fn panel(&self, title: &str) -> Scene {
        let (w, h) = (self.width as f64, self.height as f64);
        let margin = 0.04 * w.max(h);
        let mut scene = Scene::new(WorldRect::from_corners(
            DVec2::new(-0.5 - margin, -0.5 - margin),
            DVec2::new(w - 0.5 + margin, h - 0.5 + margin * 3.0),
        ))
        .titled(title);
        let colours = self
            .values
            .iter()
            .map(|c| {
                let [r, g, b] = c.map(channel_byte);
                [r, g, b, 255]
            })
            .collect();
        scene.push(Shape::Image(Image::new(
            DVec2::ZERO,
            self.width,
            self.height,
            Pixels::Colors(colours),
        )));
        scene.readout = Some(Readout {
            origin: DVec2::splat(-0.5),
            per_unit: DVec2::new(w, h),
            decimals: 3,
            names: ["u", "v"],
            cells: Some([self.width, self.height]),
        });
        scene
    }

    /// Where `(u, v)` lies in [`Texels::panel`]'s world.
    pub fn world(&self, u: f64, v: f64) -> DVec2 {
        DVec2::new(u * self.width as f64 - 0.5, v * self.height as f64 - 0.5)
    }

    /// The outline of texel `(i, j)` in the panel's world, for marking the texels a sample takes.
    pub fn texel_outline(scene: &mut Scene, texel: [usize; 2], role: Role) {
        let [i, j] = texel.map(|k| k as f64);
        let corners = [
            DVec2::new(i - 0.5, j - 0.5),
            DVec2::new(i + 0.5, j - 0.5),
            DVec2::new(i + 0.5, j + 0.5),
            DVec2::new(i - 0.5, j + 0.5),
            DVec2::new(i - 0.5, j - 0.5),
        ];
        scene.push(Shape::Polyline {
            points: corners.to_vec(),
            role,
            dashed: false,
        });
    }
}

/// The index of the texel holding the texel-space coordinate `x` (its floor, saturating).
#[allow(
    clippy::cast_possible_truncation,
    reason = "the floor of a coordinate within the texture's few thousand texels, saturating"
)]
fn texel_index(x: f64) -> i64 {
    x.floor() as i64
}

/// A colour channel 0 to 1 as a byte.
#[allow(
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss,
    reason = "clamped to 0..=255 first"
)]
pub(crate) fn channel_byte(value: f32) -> u8 {
    (value.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// A colour 0 to 1 as bytes, for a [`Role::Rgb`] face.
pub(crate) fn rgb_bytes(colour: [f64; 3]) -> [u8; 3] {
    #[allow(
        clippy::cast_possible_truncation,
        reason = "a channel 0 to 1, well within f32"
    )]
    colour.map(|c| channel_byte(c as f32))
}

/// A colour 0 to 1 as an opaque pixel of an image.
pub(crate) fn rgba_bytes(colour: [f64; 3]) -> [u8; 4] {
    let [r, g, b] = rgb_bytes(colour);
    [r, g, b, 255]
}

/// An angle in radians as the script writes it: a multiple of π when it is a simple fraction of
/// π, with its degrees after it (`7π/16 (78.75°)`); otherwise the degrees alone.
pub fn angle_text(radians: f64) -> String {
    let degrees = crate::color::num(radians.to_degrees());
    match pi_fraction(radians) {
        Some(fraction) if fraction == "0" => fraction,
        Some(fraction) => format!("{fraction} ({degrees}°)"),
        None => format!("{degrees}°"),
    }
}

/// `radians` as a fraction of π with a denominator up to 64 (`π/2`, `-3π/4`, `0`), if it is one.
pub fn pi_fraction(radians: f64) -> Option<String> {
    let turns = radians / std::f64::consts::PI;
    for denominator in [1_i64, 2, 3, 4, 6, 8, 12, 16, 32, 64] {
        let scaled = turns * denominator as f64;
        if (scaled - scaled.round()).abs() < 1e-9 && scaled.abs() < 1e6 {
            #[allow(clippy::cast_possible_truncation, reason = "below 1e6 in size")]
            let numerator = scaled.round() as i64;
            return Some(match (numerator, denominator) {
                (0, _) => "0".to_owned(),
                (n, 1) => format!("{}π", coefficient(n)),
                (n, d) => format!("{}π/{d}", coefficient(n)),
            });
        }
    }
    None
}

fn coefficient(n: i64) -> String {
    match n {
        1 => String::new(),
        -1 => "-".to_owned(),
        n => n.to_string(),
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::float_cmp, reason = "the values compared are exact in binary")]
    use super::*;

    #[test]
    fn the_script_s_line_texture_has_its_lines_every_sixteen_texels() {
        let texels = Texture::SCRIPT.texels();
        assert_eq!((texels.width, texels.height), (64, 64));
        let dark = |i: i64, j: i64| texels.at(i, j)[0] < 0.5;
        for k in [0, 16, 32, 48, 63] {
            assert!(dark(k, 5) && dark(5, k), "line at {k}");
        }
        assert!(!dark(5, 5) && !dark(17, 40));
        // 16 lines' worth of texels: 5 columns and 5 rows of 64, their 25 crossings once.
        let count = texels.values.iter().filter(|c| c[0] < 0.5).count();
        assert_eq!(count, 5 * 64 + 5 * 64 - 25);
    }

    #[test]
    fn area_weights_sum_to_one_and_average_the_covered_texels() {
        let texels = Texture::SCRIPT.texels();
        let taps = texels.area_taps([0.0, 1.0 / 16.0], [0.0, 1.0 / 16.0]);
        assert_eq!(taps.len(), 16);
        let total: f64 = taps.iter().map(|t| t.weight).sum();
        assert!((total - 1.0).abs() < 1e-12);
        // The corner's 4 x 4 texels hold 7 line texels (row 0 and column 0).
        let ink = taps
            .iter()
            .filter(|t| texels.at(t.texel[0] as i64, t.texel[1] as i64)[0] < 0.5)
            .count();
        assert_eq!(ink, 7);
        // Half a texel at each end of a range counts half.
        let taps = texels.area_taps([0.5 / 64.0, 2.5 / 64.0], [0.0, 1.0 / 64.0]);
        let weights: Vec<f64> = taps.iter().map(|t| t.weight).collect();
        assert_eq!(weights, vec![0.25, 0.5, 0.25]);
    }

    #[test]
    fn bilinear_weights_interpolate_between_texel_centres() {
        let texels = Texture::Checker(2).texels();
        // At a texel centre the sample is that texel.
        let centre = texels.bilinear(0.5 / 16.0, 0.5 / 16.0);
        assert_eq!(centre, texels.at(0, 0));
        let taps = texels.bilinear_taps(1.0 / 16.0, 0.5 / 16.0);
        let weights: Vec<f64> = taps.iter().map(|t| t.weight).collect();
        assert_eq!(weights, vec![0.5, 0.5, 0.0, 0.0]);
        // Beyond the edge the texture repeats.
        assert_eq!(texels.at(-1, 0), texels.at(15, 0));
    }

    #[test]
    fn angles_read_as_fractions_of_pi() {
        use std::f64::consts::PI;
        assert_eq!(pi_fraction(PI / 2.0).as_deref(), Some("π/2"));
        assert_eq!(pi_fraction(7.0 * PI / 16.0).as_deref(), Some("7π/16"));
        assert_eq!(pi_fraction(-PI / 4.0).as_deref(), Some("-π/4"));
        assert_eq!(pi_fraction(0.0).as_deref(), Some("0"));
        assert_eq!(pi_fraction(1.0), None);
        assert_eq!(angle_text(PI / 8.0), "π/8 (22.5°)");
    }

    #[test]
    fn textures_beyond_the_limits_are_refused_by_name() {
        assert!(Texture::Checker(64).validated("texture").is_ok());
        let error = Texture::Checker(65)
            .validated("texture")
            .expect_err("over the limit");
        assert!(error.to_string().contains("520 texels"), "{error}");
        assert!(Texture::Lines(7).validated("texture").is_err());
        // Lines at the quarters for any size: 10 texels put them at 0, 2, 5, 7 and 9.
        let texels = Texture::Lines(10).texels();
        let ink: Vec<i64> = (0..10).filter(|&i| texels.at(i, 4)[0] < 0.5).collect();
        assert_eq!(ink, vec![0, 2, 5, 7, 9]);
    }
}
