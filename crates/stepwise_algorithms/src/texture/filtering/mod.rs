//! Filtering of textures (11.3.2): a checkerboard plane seen in perspective, sampled once per
//! pixel, and the remedies for its aliasing. Each pixel's footprint in texture space is the image
//! of its circle under the Jacobian J = ∂(u, v)/∂(x, y): an ellipse whose size and orientation vary
//! across the image (Figs. 11.9, 11.10). Beyond the script, and marked so in the listing: the
//! mip-map pyramid with ρ, λ = log2 ρ and trilinear blending, the summed-area table queried with four
//! lookups, and affine against perspective-correct interpolation along a column.
//!
//! ```
//! use stepwise_algorithms::texture::filtering::{FilterInput, Method, Scene3};
//!
//! let input = FilterInput::example(Method::Trilinear);
//! let scene = Scene3::new(&input);
//! // The bottom row is close to the camera: a pixel covers under a texel there (λ < 0)...
//! let near = scene.footprint(32, 0).expect("the plane");
//! assert!(near.lambda < 0.0);
//! // ...and near the horizon it covers many (λ > 2).
//! let far = scene.footprint(32, 22).expect("the plane");
//! assert!(far.lambda > 2.0);
//! ```

mod steps;

pub use steps::FilterStepper;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Choice, Editor, Field, Number, Place};
use stepwise_core::{AlgorithmSpec, Edit, InputError, Listing, Meta};

use super::{TEXTURE_FIELDS, Tap, Texels, Texture};
use crate::color::num;
use crate::transform::check_value;

/// The registry entry.
pub struct TextureFiltering;

/// The largest image.
pub const MAX_SIZE: [u32; 2] = [192, 144];
/// The smallest.
pub const MIN_SIDE: u32 = 4;

/// The camera's height above the plane.
const EYE_HEIGHT: f64 = 1.0;
/// The camera's vertical field of view, degrees.
const FIELD_OF_VIEW: f64 = 50.0;
/// World units per repetition of the texture on the plane.
pub const TILE: f64 = 4.0;
/// The sky's colour.
pub const SKY: [f64; 3] = [0.72, 0.82, 0.95];

/// How a pixel takes its value from the texture.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// The texel holding (u, v): one sample per pixel, which aliases.
    Nearest,
    /// The four texels around (u, v), weighted by distance.
    Bilinear,
    /// The mip-map level nearest λ, bilinear within it.
    Mipmap,
    /// The two levels around λ, each bilinear, blended by λ's fraction.
    Trilinear,
    /// The average over the footprint's bounding box, from a summed-area table.
    Sat,
}

impl Choice for Method {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::Nearest, "nearest texel (one sample)"),
        (Self::Bilinear, "bilinear"),
        (Self::Mipmap, "mip-map (nearest level)"),
        (Self::Trilinear, "trilinear mip-map"),
        (Self::Sat, "summed-area table"),
    ];
}

impl Method {
    /// Every method, in the order of the comparison panel.
    pub const ALL: [Self; 5] = [
        Self::Nearest,
        Self::Bilinear,
        Self::Mipmap,
        Self::Trilinear,
        Self::Sat,
    ];

    /// A short name.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Nearest => "nearest",
            Self::Bilinear => "bilinear",
            Self::Mipmap => "mip-map",
            Self::Trilinear => "trilinear",
            Self::Sat => "summed areas",
        }
    }
}

/// A textured plane below a camera that looks down at it by `tilt`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FilterInput {
    /// The texture on the plane.
    #[serde(default = "checker")]
    pub texture: Texture,
    /// The image's width and height in pixels.
    pub size: [u32; 2],
    /// The filter.
    pub method: Method,
    /// How far the camera looks down, degrees (the horizon rises as it shrinks).
    #[serde(default = "default_tilt")]
    pub tilt: f64,
    /// The pixel to follow (click the image), if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pixel: Option<[f64; 2]>,
}

const fn checker() -> Texture {
    Texture::Checker(8)
}

const fn default_tilt() -> f64 {
    12.0
}

/// Image sides in the fields.
const SIDE: Number = Number::range(4.0, 192.0).snap(1.0);
/// Tilts.
const TILT: Number = Number::range(2.0, 80.0).snap(1.0);
/// Pixels.
const PIXEL: Number = Number::range(0.0, 191.0).snap(1.0);

impl Edit for FilterInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        self.texture.edit(e, &TEXTURE_FIELDS);
        let mut size = [i64::from(self.size[0]), i64::from(self.size[1])];
        e.integers(
            &Field::new("size", "image width, height")
                .key("size")
                .components(&["w", "h"]),
            &mut size,
            &SIDE,
        );
        self.size = size.map(|s| u32::try_from(s.max(0)).unwrap_or(u32::MAX));
        e.choose(&Field::new("method", "filter").key("m"), &mut self.method);
        e.real(
            &Field::new("tilt", "camera looks down by (degrees)").key("tilt"),
            &mut self.tilt,
            &TILT,
        );
        e.option(
            &Field::new("pixel", "pixel")
                .key("px")
                .placed(Place::Point {
                    x: 0,
                    y: 1,
                    scale: 1.0,
                })
                .picked_by_click(),
            &mut self.pixel,
            || [0.0, 0.0],
            |e, field, pixel| e.reals(field, pixel, &PIXEL),
        );
    }
}

impl FilterInput {
    /// The default scene filtered by `method`.
    pub fn example(method: Method) -> Self {
        Self {
            texture: checker(),
            size: [64, 48],
            method,
            tilt: default_tilt(),
            pixel: None,
        }
    }

    /// Checks the size, the tilt, the texture and the pixel.
    pub fn validated(&self) -> Result<(), InputError> {
        self.texture.validated("texture")?;
        for (c, (&side, &most)) in self.size.iter().zip(&MAX_SIZE).enumerate() {
            if !(MIN_SIDE..=most).contains(&side) {
                return Err(InputError::field(
                    "size",
                    format!(
                        "{} = {side} pixels is not between {MIN_SIDE} and {most}",
                        ["width", "height"][c]
                    ),
                ));
            }
        }
        check_value("tilt", self.tilt)?;
        if !(2.0..=80.0).contains(&self.tilt) {
            return Err(InputError::field(
                "tilt",
                format!("{}° is not between 2° and 80°", num(self.tilt)),
            ));
        }
        if let Some(pixel) = self.pixel {
            self.pixel_index(pixel)?;
        }
        Ok(())
    }

    /// The followed pixel as indices, checked against the image.
    fn pixel_index(&self, pixel: [f64; 2]) -> Result<[u32; 2], InputError> {
        let mut out = [0; 2];
        for (c, value) in pixel.iter().enumerate() {
            check_value("pixel", *value)?;
            let limit = f64::from(self.size[c]);
            if value.fract() != 0.0 || *value < 0.0 || *value >= limit {
                return Err(InputError::field(
                    "pixel",
                    format!(
                        "{} = {} is not a pixel 0 to {} of the image",
                        ["x", "y"][c],
                        num(*value),
                        self.size[c] - 1
                    ),
                ));
            }
            #[allow(
                clippy::cast_possible_truncation,
                clippy::cast_sign_loss,
                reason = "a whole number within the image, checked above"
            )]
            {
                out[c] = *value as u32;
            }
        }
        Ok(out)
    }
}

/// Where a pixel looks on the plane and what it covers there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Footprint {
    /// The point hit on the plane, (x, z).
    pub hit: [f64; 2],
    /// The pixel centre's texture point, in texels (u · width, v · height), not wrapped.
    pub texel: [f64; 2],
    /// J: the texels moved per pixel along x (first column) and along y (second), if both
    /// neighbours' half-pixel offsets still meet the plane.
    pub jacobian: Option<[[f64; 2]; 2]>,
    /// ρ = max(|J e_x|, |J e_y|), texels per pixel (infinite at the horizon).
    pub rho: f64,
    /// λ = log2 ρ.
    pub lambda: f64,
    /// The depth along the view direction, w.
    pub depth: f64,
}

/// The camera over the plane, ready to trace any point of the image.
#[derive(Debug, Clone)]
pub struct Scene3 {
    /// Image size.
    pub size: [u32; 2],
    /// The texture's texels across and up.
    pub texels: [usize; 2],
    forward: [f64; 3],
    up: [f64; 3],
    half_height: f64,
}

impl Scene3 {
    /// The camera of `input`.
    pub fn new(input: &FilterInput) -> Self {
        let (sin, cos) = input.tilt.to_radians().sin_cos();
        Self {
            size: input.size,
            texels: input.texture.size(),
            forward: [0.0, -sin, -cos],
            up: [0.0, cos, -sin],
            half_height: (FIELD_OF_VIEW / 2.0).to_radians().tan(),
        }
    }

    /// The ray through image point (x, y) (pixel units, y up, pixel (i, j)'s centre at
    /// (i + 1/2, j + 1/2)) meets the plane at (x, z), in front of the camera; with its depth.
    pub fn hit(&self, x: f64, y: f64) -> Option<([f64; 2], f64)> {
        let [w, h] = self.size.map(f64::from);
        let sx = (x / w * 2.0 - 1.0) * self.half_height * w / h;
        let sy = (y / h * 2.0 - 1.0) * self.half_height;
        let d =
            [0, 1, 2].map(|k| self.forward[k] + sy * self.up[k] + if k == 0 { sx } else { 0.0 });
        if d[1] >= -1e-9 {
            return None;
        }
        let t = EYE_HEIGHT / -d[1];
        // The depth along the view direction (the forward vector has unit length).
        Some(([t * d[0], t * d[2]], t))
    }

    /// The texture point of plane point (x, z), in texels.
    pub fn texel_of(&self, [x, z]: [f64; 2]) -> [f64; 2] {
        // The longer side spans one tile; texels stay square, so a wide image is not squeezed.
        let per_unit = self.texels[0].max(self.texels[1]) as f64 / TILE;
        [x * per_unit, -z * per_unit]
    }

    /// Pixel (i, j)'s footprint, if its centre sees the plane.
    pub fn footprint(&self, i: u32, j: u32) -> Option<Footprint> {
        let (cx, cy) = (f64::from(i) + 0.5, f64::from(j) + 0.5);
        let (hit, depth) = self.hit(cx, cy)?;
        let texel = self.texel_of(hit);
        let at = |x: f64, y: f64| self.hit(x, y).map(|(p, _)| self.texel_of(p));
        let jacobian = match (
            at(cx - 0.5, cy),
            at(cx + 0.5, cy),
            at(cx, cy - 0.5),
            at(cx, cy + 0.5),
        ) {
            (Some(left), Some(right), Some(below), Some(above)) => Some([
                [right[0] - left[0], right[1] - left[1]],
                [above[0] - below[0], above[1] - below[1]],
            ]),
            _ => None,
        };
        let rho = jacobian.map_or(f64::INFINITY, |[ex, ey]| {
            ex[0].hypot(ex[1]).max(ey[0].hypot(ey[1]))
        });
        Some(Footprint {
            hit,
            texel,
            jacobian,
            rho,
            lambda: rho.log2(),
            depth,
        })
    }
}

/// The mip-map pyramid: level 0 the texture, each next level half as large, each texel the average
/// of the 2 x 2 below it.
#[derive(Debug, Clone, PartialEq)]
pub struct Pyramid {
    /// The levels, finest first.
    pub levels: Vec<Texels>,
}

impl Pyramid {
    /// Builds every level down to one texel.
    pub fn new(texture: &Texels) -> Self {
        let mut levels = vec![texture.clone()];
        while let Some(last) = levels.last() {
            if last.width <= 1 && last.height <= 1 {
                break;
            }
            let next = half(last);
            levels.push(next);
        }
        Self { levels }
    }

    /// Texels of the texture per texel of `level`, across and up: 2^level while the sides halve
    /// evenly, otherwise the sides' ratio (a side shrunk to 1 stops halving).
    pub fn span(&self, level: usize) -> [f64; 2] {
        let (Some(base), Some(texels)) = (self.levels.first(), self.levels.get(level)) else {
            return [1.0; 2];
        };
        {
            [
                base.width as f64 / texels.width.max(1) as f64,
                base.height as f64 / texels.height.max(1) as f64,
            ]
        }
    }

    /// The coarsest level's index.
    pub fn top(&self) -> usize {
        self.levels.len() - 1
    }
}

/// The level above `level`: each texel the mean of the 2 x 2 block below it (a last odd row or
/// column joins the block before it).
pub fn half(level: &Texels) -> Texels {
    let (w, h) = ((level.width / 2).max(1), (level.height / 2).max(1));
    let mut values = Vec::with_capacity(w * h);
    for j in 0..h {
        for i in 0..w {
            let (i0, i1) = (2 * i, if i + 1 == w { level.width } else { 2 * i + 2 });
            let (j0, j1) = (2 * j, if j + 1 == h { level.height } else { 2 * j + 2 });
            let mut sum = [0.0_f64; 3];
            let mut count = 0.0;
            for y in j0..j1.min(level.height) {
                for x in i0..i1.min(level.width) {
                    let c = level.values[y * level.width + x];
                    for (s, c) in sum.iter_mut().zip(c) {
                        *s += f64::from(c);
                    }
                    count += 1.0;
                }
            }
            #[allow(clippy::cast_possible_truncation, reason = "a colour channel 0 to 1")]
            values.push(sum.map(|s| (s / f64::max(count, 1.0)) as f32));
        }
    }
    Texels {
        width: w,
        height: h,
        values,
    }
}

/// The summed-area table: entry (i, j) the sum of the texels below and left of (i, j), with a row
/// and a column of zeros in front, so that any box's sum is four lookups.
#[derive(Debug, Clone, PartialEq)]
pub struct SummedArea {
    /// (width + 1) x (height + 1) sums per channel, row by row.
    pub sums: Vec<[f64; 3]>,
    /// Texels across.
    pub width: usize,
    /// Texels up.
    pub height: usize,
}

impl SummedArea {
    /// S(i, j) = t(i - 1, j - 1) + S(i - 1, j) + S(i, j - 1) - S(i - 1, j - 1), S = 0 on the first
    /// row and column.
    pub fn new(texture: &Texels) -> Self {
        let (w, h) = (texture.width, texture.height);
        let mut sums = vec![[0.0; 3]; (w + 1) * (h + 1)];
        for j in 1..=h {
            for i in 1..=w {
                let t = texture.values[(j - 1) * w + (i - 1)];
                let (left, below, corner) = (
                    sums[j * (w + 1) + i - 1],
                    sums[(j - 1) * (w + 1) + i],
                    sums[(j - 1) * (w + 1) + i - 1],
                );
                sums[j * (w + 1) + i] =
                    [0, 1, 2].map(|k| f64::from(t[k]) + left[k] + below[k] - corner[k]);
            }
        }
        Self {
            sums,
            width: w,
            height: h,
        }
    }

    /// S(i, j) for 0 <= i <= width, 0 <= j <= height.
    pub fn at(&self, i: usize, j: usize) -> [f64; 3] {
        self.sums
            .get(j.min(self.height) * (self.width + 1) + i.min(self.width))
            .copied()
            .unwrap_or([0.0; 3])
    }

    /// The sum over texels [0, x) x [0, y) of the texture repeated without end, for any whole x, y:
    /// whole periods times the totals plus the table's entry for the rest.
    pub fn periodic(&self, x: i64, y: i64) -> [f64; 3] {
        let (w, h) = (self.width.max(1) as i64, self.height.max(1) as i64);
        let (qx, rx) = (x.div_euclid(w), x.rem_euclid(w));
        let (qy, ry) = (y.div_euclid(h), y.rem_euclid(h));
        let index = |v: i64| usize::try_from(v).unwrap_or(0);
        let (rx, ry) = (index(rx), index(ry));
        let total = self.at(self.width, self.height);
        let columns = self.at(rx, self.height);
        let rows = self.at(self.width, ry);
        let rest = self.at(rx, ry);
        let (qx, qy) = (qx as f64, qy as f64);
        [0, 1, 2].map(|k| qx * qy * total[k] + qy * columns[k] + qx * rows[k] + rest[k])
    }

    /// The box [x0, x1) x [y0, y1) of whole texels: its four lookups and its mean.
    pub fn box_mean(&self, [x0, y0, x1, y1]: [i64; 4]) -> ([[f64; 3]; 4], [f64; 3]) {
        let lookups = [
            self.periodic(x1, y1),
            self.periodic(x0, y1),
            self.periodic(x1, y0),
            self.periodic(x0, y0),
        ];
        let area = ((x1 - x0).max(1) * (y1 - y0).max(1)) as f64;
        let mean = [0, 1, 2]
            .map(|k| (lookups[0][k] - lookups[1][k] - lookups[2][k] + lookups[3][k]) / area);
        (lookups, mean)
    }
}

/// The footprint's bounding box in whole texels: the ellipse's extent along u and v, rounded
/// to texel edges, at least one texel, and at most [`MAX_BOX`] across.
pub fn footprint_box(footprint: &Footprint) -> [i64; 4] {
    let [cx, cy] = footprint.texel;
    let (hx, hy) = footprint
        .jacobian
        .map_or((MAX_BOX / 2.0, MAX_BOX / 2.0), |[ex, ey]| {
            (
                (0.5 * ex[0].hypot(ey[0])).min(MAX_BOX / 2.0),
                (0.5 * ex[1].hypot(ey[1])).min(MAX_BOX / 2.0),
            )
        });
    let edge = |v: f64| {
        #[allow(
            clippy::cast_possible_truncation,
            reason = "a texel coordinate of the plane within the image, rounded"
        )]
        let e = v.round().clamp(-1e15, 1e15) as i64;
        e
    };
    let (x0, y0) = (edge(cx - hx), edge(cy - hy));
    [x0, y0, edge(cx + hx).max(x0 + 1), edge(cy + hy).max(y0 + 1)]
}

/// The largest box a summed-area query spans, in texels (at the horizon the footprint has none).
pub const MAX_BOX: f64 = 1e6;

/// How one pixel was sampled, for narration and the texture panel.
#[derive(Debug, Clone, PartialEq)]
pub enum Sampled {
    /// One texel.
    Nearest([usize; 2]),
    /// Four taps of level `level` (0 for plain bilinear).
    Bilinear {
        /// The level.
        level: usize,
        /// The taps.
        taps: [Tap; 4],
    },
    /// Two levels blended.
    Trilinear {
        /// The finer level.
        level: usize,
        /// The coarser level's weight, λ - ⌊λ⌋.
        weight: f64,
        /// The finer level's taps.
        taps: [Tap; 4],
        /// The two levels' bilinear values.
        values: [[f64; 3]; 2],
    },
    /// A box from the summed-area table.
    Sat {
        /// [x0, y0, x1, y1] in texels.
        bounds: [i64; 4],
        /// S(x1, y1), S(x0, y1), S(x1, y0), S(x0, y0).
        lookups: [[f64; 3]; 4],
    },
}

/// What every method needs: the texture, its pyramid and its table.
#[derive(Debug, Clone)]
pub struct Filters {
    /// The mip-map pyramid (level 0 is the texture).
    pub pyramid: Pyramid,
    /// The summed-area table of level 0.
    pub table: SummedArea,
}

impl Filters {
    /// Builds the pyramid and the table of `texture`.
    pub fn new(texture: &Texels) -> Self {
        Self {
            pyramid: Pyramid::new(texture),
            table: SummedArea::new(texture),
        }
    }

    /// The pixel's value by `method`, and how it was found.
    pub fn sample(&self, method: Method, footprint: &Footprint) -> ([f64; 3], Sampled) {
        let base = &self.pyramid.levels[0];
        let [tx, ty] = footprint.texel;
        let (u, v) = (tx / base.width as f64, ty / base.height as f64);
        let top = self.pyramid.top();
        match method {
            Method::Nearest => {
                let [i, j] = base.texel_of(u, v);
                let texel = wrap([i, j], base);
                (base.at(i, j), Sampled::Nearest(texel))
            }
            Method::Bilinear => {
                let taps = base.bilinear_taps(u, v);
                (base.weighted(&taps), Sampled::Bilinear { level: 0, taps })
            }
            Method::Mipmap => {
                let level = nearest_level(footprint.lambda, top);
                let texels = &self.pyramid.levels[level];
                let taps = texels.bilinear_taps(u, v);
                (texels.weighted(&taps), Sampled::Bilinear { level, taps })
            }
            Method::Trilinear => {
                let lambda = footprint.lambda.clamp(0.0, top as f64);
                #[allow(
                    clippy::cast_possible_truncation,
                    clippy::cast_sign_loss,
                    reason = "λ clamped to the pyramid's levels"
                )]
                let level = (lambda.floor() as usize).min(top);
                let weight = if level == top {
                    0.0
                } else {
                    lambda - level as f64
                };
                let finer = &self.pyramid.levels[level];
                let coarser = &self.pyramid.levels[(level + 1).min(top)];
                let taps = finer.bilinear_taps(u, v);
                let values = [finer.weighted(&taps), coarser.bilinear(u, v)];
                let value =
                    [0, 1, 2].map(|k| (1.0 - weight) * values[0][k] + weight * values[1][k]);
                (
                    value,
                    Sampled::Trilinear {
                        level,
                        weight,
                        taps,
                        values,
                    },
                )
            }
            Method::Sat => {
                let bounds = footprint_box(footprint);
                let (lookups, mean) = self.table.box_mean(bounds);
                (mean, Sampled::Sat { bounds, lookups })
            }
        }
    }
}

/// The mip level nearest λ (level 0 when magnified), within the pyramid.
pub fn nearest_level(lambda: f64, top: usize) -> usize {
    #[allow(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "λ clamped to the pyramid's levels"
    )]
    let level = lambda.round().clamp(0.0, top as f64) as usize;
    level
}

fn wrap([i, j]: [i64; 2], texels: &Texels) -> [usize; 2] {
    let w = |k: i64, n: usize| usize::try_from(k.rem_euclid(n.max(1) as i64)).unwrap_or(0);
    [w(i, texels.width), w(j, texels.height)]
}

stepwise_core::listing! {
    /// The lines of the listing.
    pub enum Line {
        /// A mip level.
        BuildLevel => "level k = 2 x 2 means of level k - 1, down to 1 texel   -- mip-map, beyond the script",
        /// A row of the table.
        BuildSat => "S(i, j) = t(i, j) + S(i-1, j) + S(i, j-1) - S(i-1, j-1)  -- summed-area table, beyond the script",
        /// The loop.
        ForPixel => "for each pixel (x, y), row by row from the top:",
        /// The ray and the footprint.
        Footprint => "    (u, v) = where the pixel's ray meets the plane;  J = ∂(u, v)/∂(x, y);  ρ = max(|J e_x|, |J e_y|), λ = log2 ρ",
        /// Above the horizon.
        Sky => "    no hit (above the horizon): the sky",
        /// Nearest.
        Nearest => "    value = t(⌊u⌋, ⌊v⌋)                     -- one sample: aliasing",
        /// Bilinear.
        Bilinear => "    value = the 4 texels around (u, v), weighted by distance",
        /// The nearest level.
        Mipmap => "    d = round(λ);  value = bilinear in level d                     -- beyond the script",
        /// Trilinear.
        Trilinear => "    d = ⌊λ⌋, f = λ - d;  value = (1 - f) · bilinear(d) + f · bilinear(d + 1)   -- beyond",
        /// The table's query.
        Sat => "    box [x0, x1) x [y0, y1) around the footprint:  value = (S(x1,y1) - S(x0,y1) - S(x1,y0) + S(x0,y0)) / area  -- beyond",
    }
}

impl Method {
    /// The listing line that samples by this method.
    pub const fn line(self) -> Line {
        match self {
            Self::Nearest => Line::Nearest,
            Self::Bilinear => Line::Bilinear,
            Self::Mipmap => Line::Mipmap,
            Self::Trilinear => Line::Trilinear,
            Self::Sat => Line::Sat,
        }
    }
}

/// A pixel written: its value and λ (when it saw the plane).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilteredPixel {
    /// Column.
    pub x: u32,
    /// Row, 0 at the bottom.
    pub y: u32,
    /// Its colour.
    pub value: [f64; 3],
    /// λ = log2 ρ, if the pixel saw the plane.
    pub lambda: Option<f64>,
}

impl AlgorithmSpec for TextureFiltering {
    type Input = FilterInput;
    type Stepper = FilterStepper;

    const META: Meta = Meta {
        id: "texture.filtering",
        title: "Filtering textures: aliasing, mip-maps, summed areas",
        section: "11.3.2",
        chapter: crate::chapters::ANTIALIASING,
    };

    fn example_input() -> FilterInput {
        FilterInput::example(Method::Nearest)
    }

    fn presets() -> Vec<(&'static str, FilterInput)> {
        let mut follow = FilterInput::example(Method::Trilinear);
        follow.pixel = Some([40.0, 30.0]);
        let mut bricks = FilterInput::example(Method::Sat);
        bricks.texture = Texture::Bricks(4);
        let mut steep = FilterInput::example(Method::Bilinear);
        steep.tilt = 35.0;
        vec![
            (
                "one sample per pixel: moiré at the horizon",
                FilterInput::example(Method::Nearest),
            ),
            (
                "bilinear: still aliased far away",
                FilterInput::example(Method::Bilinear),
            ),
            (
                "mip-map: the nearest level",
                FilterInput::example(Method::Mipmap),
            ),
            ("trilinear, following a far pixel", follow),
            ("summed-area table on bricks", bricks),
            ("looking down steeply, bilinear", steep),
        ]
    }

    fn listing(_input: &FilterInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &FilterInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(FilterStepper::new(input))
    }

    fn output(input: &FilterInput, items: &[FilteredPixel]) -> Value {
        let [w, h] = input.size.map(|s| s as usize);
        if items.len() < w * h {
            return Value::Null;
        }
        let mut image = vec![vec![[0.0; 3]; w]; h];
        let mut lambda = vec![vec![None; w]; h];
        for pixel in items {
            if let (Some(row), Some(lambda_row)) = (
                image.get_mut(pixel.y as usize),
                lambda.get_mut(pixel.y as usize),
            ) && (pixel.x as usize) < w
            {
                row[pixel.x as usize] = pixel.value;
                // Infinite at the horizon, where the footprint has no size: written as null.
                lambda_row[pixel.x as usize] = pixel.lambda.filter(|l| l.is_finite());
            }
        }
        if matches!(input.method, Method::Mipmap | Method::Trilinear) {
            json!({ "image": image, "lambda": lambda })
        } else {
            json!({ "image": image })
        }
    }

    fn focus_step(input: &FilterInput) -> Option<usize> {
        input.validated().ok()?;
        let pixel = input.pixel_index(input.pixel?).ok()?;
        Some(FilterStepper::new(input).footprint_step(pixel))
    }
}
