//! Inverse mapping (8.5.3, 2): a pixel's four corners taken from the screen back onto the rotated
//! spherical octant (through the camera's inverse) and on into texture space, where the pixel's
//! footprint covers texels whose average is the pixel's value.
//!
//! ```
//! use stepwise_algorithms::texture::inverse::{InverseInput, corners};
//!
//! // The script's pixel 21 ≤ P_x ≤ 22, 15 ≤ P_y ≤ 16 of the octant turned -45° about y, 35° about x.
//! let corners = corners(&InverseInput::script()).unwrap();
//! assert_eq!(corners[0].pixel, [21.0, 15.0]);
//! assert!((corners[0].camera[0] - 0.3125).abs() < 1e-12);
//! assert!((corners[0].u - 0.734).abs() < 1e-3 && (corners[0].v - 0.656).abs() < 1e-3);
//! ```

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};

use glam::DVec2;
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field, Number, Place};
use stepwise_core::{AlgorithmSpec, Edit, InputError, Listing, Meta};

use super::{TEXTURE_FIELDS, Tap, Texels, Texture, angle_text, rgba_bytes};
use crate::color::num;
use crate::trace::TraceStepper;
use crate::transform::check_value;

/// The registry entry.
pub struct InverseMapping;

/// The most pixels across the image.
pub const MAX_RESOLUTION: u32 = 256;
/// The fewest.
pub const MIN_RESOLUTION: u32 = 4;

/// A pixel of the rotated octant's image.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InverseInput {
    /// The pixel `[P_x, P_y]`: its lower-left corner, the pixel covering P_x to P_x + 1.
    pub pixel: [f64; 2],
    /// Pixels across and up the image of the unit sphere (the script's 32).
    pub resolution: u32,
    /// The turn about y, degrees (the script's -45), applied first.
    pub rotate_y: f64,
    /// The turn about x, degrees (the script's 35).
    pub rotate_x: f64,
    /// The texture on the octant.
    #[serde(default = "script_texture")]
    pub texture: Texture,
}

const fn script_texture() -> Texture {
    Texture::SCRIPT
}

/// Pixels in the field (clicked on the image).
const PIXEL: Number = Number::range(0.0, 255.0).snap(1.0);
/// Resolutions.
const RESOLUTION: Number = Number::range(4.0, 256.0).snap(1.0);
/// Turns.
const TURN: Number = Number::range(-180.0, 180.0).snap(1.0);

impl Edit for InverseInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.reals(
            &Field::new("pixel", "pixel [P_x, P_y]")
                .key("px")
                .placed(Place::Point {
                    x: 0,
                    y: 1,
                    scale: 1.0,
                })
                .picked_by_click(),
            &mut self.pixel,
            &PIXEL,
        );
        e.size(
            &Field::new("resolution", "pixels across").key("res"),
            &mut self.resolution,
            &RESOLUTION,
        );
        e.real(
            &Field::new("rotate_y", "turn about y (degrees, first)").key("ry"),
            &mut self.rotate_y,
            &TURN,
        );
        e.real(
            &Field::new("rotate_x", "turn about x (degrees, then)").key("rx"),
            &mut self.rotate_x,
            &TURN,
        );
        self.texture.edit(e, &TEXTURE_FIELDS);
    }
}

/// The camera transform as the script writes it: `[x' y' z'] = [x y z] · T`, `T = R_y · R_x`.
pub type Matrix3 = [[f64; 3]; 3];

impl InverseInput {
    /// The script's example: pixel (21, 15) of 32, turned -45° about y and 35° about x.
    pub fn script() -> Self {
        Self {
            pixel: [21.0, 15.0],
            resolution: 32,
            rotate_y: -45.0,
            rotate_x: 35.0,
            texture: Texture::SCRIPT,
        }
    }

    /// The camera transform T (row vectors times T): the turn about y, then about x.
    pub fn camera(&self) -> Matrix3 {
        let (sy, cy) = self.rotate_y.to_radians().sin_cos();
        let (sx, cx) = self.rotate_x.to_radians().sin_cos();
        let r_y = [[cy, 0.0, -sy], [0.0, 1.0, 0.0], [sy, 0.0, cy]];
        let r_x = [[1.0, 0.0, 0.0], [0.0, cx, sx], [0.0, -sx, cx]];
        multiply(&r_y, &r_x)
    }

    /// Checks the pixel (whole, inside the image, its corners on the textured octant), the
    /// resolution and the turns.
    pub fn validated(&self) -> Result<(), InputError> {
        self.validated_view()?;
        corners(self).map(|_| ())
    }

    /// Checks the texture, the resolution, the turns and that the pixel is a whole pixel of the
    /// image (not where it falls).
    pub fn validated_view(&self) -> Result<(), InputError> {
        self.texture.validated("texture")?;
        if !(MIN_RESOLUTION..=MAX_RESOLUTION).contains(&self.resolution) {
            return Err(InputError::field(
                "resolution",
                format!(
                    "{} pixels is not between {MIN_RESOLUTION} and {MAX_RESOLUTION}",
                    self.resolution
                ),
            ));
        }
        for (field, value) in [("rotate_y", self.rotate_y), ("rotate_x", self.rotate_x)] {
            check_value(field, value)?;
            if value.abs() > 360.0 {
                return Err(InputError::field(
                    field,
                    format!("{} is beyond ±360°", num(value)),
                ));
            }
        }
        let side = f64::from(self.resolution);
        for (c, value) in self.pixel.iter().enumerate() {
            check_value("pixel", *value)?;
            if value.fract() != 0.0 || *value < 0.0 || *value >= side {
                return Err(InputError::field(
                    "pixel",
                    format!(
                        "{} = {} is not a whole pixel 0 to {} of the {} x {} image",
                        ["P_x", "P_y"][c],
                        num(*value),
                        self.resolution - 1,
                        self.resolution,
                        self.resolution
                    ),
                ));
            }
        }
        Ok(())
    }
}

fn multiply(a: &Matrix3, b: &Matrix3) -> Matrix3 {
    let mut m = [[0.0; 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    m
}

pub(crate) fn transposed(m: &Matrix3) -> Matrix3 {
    let mut t = [[0.0; 3]; 3];
    for (i, row) in m.iter().enumerate() {
        for (j, value) in row.iter().enumerate() {
            t[j][i] = *value;
        }
    }
    t
}

/// The row vector `v` times `m`.
pub(crate) fn row_times(v: [f64; 3], m: &Matrix3) -> [f64; 3] {
    [0, 1, 2].map(|j| (0..3).map(|k| v[k] * m[k][j]).sum())
}

/// One corner of the pixel, from the screen to texture space.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Corner {
    /// `[P_x, P_y]`.
    pub pixel: [f64; 2],
    /// `[x', y', z']` on the unit sphere in camera coordinates.
    pub camera: [f64; 3],
    /// `[x, y, z]` in world coordinates.
    pub world: [f64; 3],
    /// φ = acos y, radians.
    pub phi: f64,
    /// θ = asin(x / sin φ), radians.
    pub theta: f64,
    /// u = θ / (π/2).
    pub u: f64,
    /// v = (π/2 - φ) / (π/4).
    pub v: f64,
}

/// The corner of pixel coordinates `[px, py]` in an image of `resolution`, if it shows the sphere.
pub(crate) fn corner_at(pixel: [f64; 2], resolution: u32, inverse: &Matrix3) -> Option<Corner> {
    let half = f64::from(resolution) / 2.0;
    let (x, y) = (pixel[0] / half - 1.0, pixel[1] / half - 1.0);
    let rest = 1.0 - (x * x + y * y);
    if rest < 0.0 {
        return None;
    }
    let camera = [x, y, rest.sqrt()];
    let world = row_times(camera, inverse);
    let phi = world[1].clamp(-1.0, 1.0).acos();
    // asin(x / sin φ) as the script writes it; atan2 is the same angle for z ≥ 0 and stays
    // right at the pole, where sin φ = 0.
    let theta = world[0].atan2(world[2]);
    Some(Corner {
        pixel,
        camera,
        world,
        phi,
        theta,
        u: theta / FRAC_PI_2,
        v: (FRAC_PI_2 - phi) / FRAC_PI_4,
    })
}

/// The four corners in the script's order: (P_x, P_y), (P_x + 1, P_y), (P_x + 1, P_y + 1),
/// (P_x, P_y + 1).
///
/// # Errors
/// A corner outside the sphere's image, or showing the sphere outside the textured octant.
pub fn corners(input: &InverseInput) -> Result<[Corner; 4], InputError> {
    let inverse = transposed(&input.camera());
    let [px, py] = input.pixel;
    let mut out = [None; 4];
    for (slot, offset) in out.iter_mut().zip(CORNER_OFFSETS) {
        let pixel = [px + offset[0], py + offset[1]];
        let corner = corner_at(pixel, input.resolution, &inverse).ok_or_else(|| {
            InputError::field(
                "pixel",
                format!(
                    "its corner ({}, {}) lies outside the sphere's image (x'² + y'² > 1); \
                     choose a pixel inside the disc",
                    num(pixel[0]),
                    num(pixel[1])
                ),
            )
        })?;
        if !on_octant(&corner) {
            return Err(InputError::field(
                "pixel",
                format!(
                    "its corner ({}, {}) shows the sphere at θ = {}, φ = {}, outside the \
                     textured octant (0 ≤ θ ≤ 90°, 45° ≤ φ ≤ 90°); choose a pixel on the \
                     textured patch",
                    num(pixel[0]),
                    num(pixel[1]),
                    angle_text(corner.theta),
                    angle_text(corner.phi)
                ),
            ));
        }
        *slot = Some(corner);
    }
    match out {
        [Some(a), Some(b), Some(c), Some(d)] => Ok([a, b, c, d]),
        _ => Err(InputError::field("pixel", "has no corners")),
    }
}

/// The corners' offsets from the pixel's lower-left corner, in the script's table order.
const CORNER_OFFSETS: [[f64; 2]; 4] = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];

pub(crate) fn on_octant(corner: &Corner) -> bool {
    const SLACK: f64 = 1e-9;
    (-SLACK..=1.0 + SLACK).contains(&corner.u) && (-SLACK..=1.0 + SLACK).contains(&corner.v)
}

/// How a pixel's value is filtered from its footprint.
#[derive(Debug, Clone, PartialEq)]
pub struct Filtered {
    /// The texels taken with their weights.
    pub taps: Vec<Tap>,
    /// The footprint's area in texels.
    pub area: f64,
    /// Whether the footprint was smaller than a texel, so the texels were interpolated bilinearly
    /// at its centre instead of averaged.
    pub bilinear: bool,
    /// The value.
    pub value: [f64; 3],
}

/// Sub-samples per texel side when measuring how much of a texel the footprint covers.
const COVERAGE_SAMPLES: usize = 4;

/// The pixel's value from the footprint `uv` (a quadrilateral in texture space): the texels it
/// covers averaged, each weighted by the part of it covered (measured on 4 x 4 points per texel);
/// bilinear at the centre when the footprint is smaller than one texel.
pub fn filter(texels: &Texels, uv: &[[f64; 2]; 4]) -> Filtered {
    let quad = uv.map(|[u, v]| DVec2::new(u * texels.width as f64, v * texels.height as f64));
    let area = quad_area(&quad);
    if area < 1.0 {
        let centre = quad.iter().copied().sum::<DVec2>() / 4.0;
        let (u, v) = (
            centre.x / texels.width as f64,
            centre.y / texels.height as f64,
        );
        let taps = texels.bilinear_taps(u, v).to_vec();
        return Filtered {
            value: texels.weighted(&taps),
            taps,
            area,
            bilinear: true,
        };
    }
    let (lo, hi) = quad.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    let mut taps = Vec::new();
    let mut total = 0.0;
    let index = |x: f64| {
        #[allow(
            clippy::cast_possible_truncation,
            reason = "within the texture's texels"
        )]
        let i = x.floor() as i64;
        i
    };
    for j in index(lo.y)..=index(hi.y) {
        for i in index(lo.x)..=index(hi.x) {
            let mut inside = 0;
            for sj in 0..COVERAGE_SAMPLES {
                for si in 0..COVERAGE_SAMPLES {
                    let p = DVec2::new(
                        i as f64 + (si as f64 + 0.5) / COVERAGE_SAMPLES as f64,
                        j as f64 + (sj as f64 + 0.5) / COVERAGE_SAMPLES as f64,
                    );
                    if inside_quad(&quad, p) {
                        inside += 1;
                    }
                }
            }
            if inside > 0 {
                let weight = f64::from(inside);
                total += weight;
                let wrap = |k: i64, n: usize| {
                    usize::try_from(k.rem_euclid(i64::try_from(n.max(1)).unwrap_or(1))).unwrap_or(0)
                };
                taps.push(Tap {
                    texel: [wrap(i, texels.width), wrap(j, texels.height)],
                    weight,
                });
            }
        }
    }
    if taps.is_empty() {
        // A sliver that misses every sample point: read it at its centre.
        let centre = quad.iter().copied().sum::<DVec2>() / 4.0;
        let taps = texels
            .bilinear_taps(
                centre.x / texels.width as f64,
                centre.y / texels.height as f64,
            )
            .to_vec();
        return Filtered {
            value: texels.weighted(&taps),
            taps,
            area,
            bilinear: true,
        };
    }
    for tap in &mut taps {
        tap.weight /= total;
    }
    Filtered {
        value: texels.weighted(&taps),
        taps,
        area,
        bilinear: false,
    }
}

fn quad_area(quad: &[DVec2; 4]) -> f64 {
    let mut twice = 0.0;
    for k in 0..4 {
        let (a, b) = (quad[k], quad[(k + 1) % 4]);
        twice += a.perp_dot(b);
    }
    (twice / 2.0).abs()
}

/// Whether `p` lies inside the convex quadrilateral (either orientation).
fn inside_quad(quad: &[DVec2; 4], p: DVec2) -> bool {
    let mut sign = 0.0_f64;
    for k in 0..4 {
        let (a, b) = (quad[k], quad[(k + 1) % 4]);
        let side = (b - a).perp_dot(p - a);
        if side != 0.0 {
            if sign != 0.0 && (side.signum() - sign).abs() > 1.0 {
                return false;
            }
            sign = side.signum();
        }
    }
    true
}

/// Every pixel of the rotated octant: filtered from its footprint where all four corners show the
/// octant, the texel under the centre where only that does, grey where the sphere shows without
/// texture, and empty off the sphere.
pub fn rendered(input: &InverseInput, texels: &Texels) -> Vec<[u8; 4]> {
    let n = input.resolution;
    let inverse = transposed(&input.camera());
    let mut pixels = Vec::with_capacity((n * n) as usize);
    for j in 0..n {
        for i in 0..n {
            let (x, y) = (f64::from(i), f64::from(j));
            let footprint: Option<Vec<Corner>> = CORNER_OFFSETS
                .iter()
                .map(|[dx, dy]| corner_at([x + dx, y + dy], n, &inverse).filter(on_octant))
                .collect();
            let colour = if let Some(footprint) = footprint {
                let uv = [0, 1, 2, 3].map(|k| [footprint[k].u, footprint[k].v]);
                Some(filter(texels, &uv).value)
            } else {
                corner_at([x + 0.5, y + 0.5], n, &inverse).map(|centre| {
                    if on_octant(&centre) {
                        texels.nearest(centre.u, centre.v)
                    } else {
                        [0.7, 0.7, 0.72]
                    }
                })
            };
            pixels.push(colour.map_or([0; 4], rgba_bytes));
        }
    }
    pixels
}

mod steps;

pub use steps::{InverseState, Line, run};

impl AlgorithmSpec for InverseMapping {
    type Input = InverseInput;
    type Stepper = TraceStepper<InverseState>;

    const META: Meta = Meta {
        id: "texture.inverse_mapping",
        title: "Texture mapping: from a pixel back to the texels",
        section: "8.5.3",
        chapter: crate::chapters::LIGHTING,
    };

    fn example_input() -> InverseInput {
        InverseInput::script()
    }

    fn presets() -> Vec<(&'static str, InverseInput)> {
        let mut fine = InverseInput::script();
        fine.resolution = 256;
        fine.pixel = [168.0, 124.0];
        let mut checker = InverseInput::script();
        checker.texture = Texture::Checker(16);
        let mut edge = InverseInput::script();
        edge.pixel = [15.0, 7.0];
        vec![
            ("the script's pixel (21, 15)", InverseInput::script()),
            ("256 pixels: a texel covers several", fine),
            ("a pixel near the equator, stretched", edge),
            ("a checkerboard of 16 x 16", checker),
        ]
    }

    fn listing(_input: &InverseInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &InverseInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input, corners(input)?))
    }

    fn output(input: &InverseInput, items: &[[f64; 3]]) -> Value {
        let corners = corners(input).map(|c| c.to_vec()).unwrap_or_default();
        json!({
            "corners": corners
                .iter()
                .map(|c| json!({
                    "pixel": c.pixel,
                    "camera": c.camera,
                    "world": c.world,
                    "phi": c.phi,
                    "theta": c.theta,
                    "u": c.u,
                    "v": c.v,
                }))
                .collect::<Vec<_>>(),
            "value": items.last(),
        })
    }
}
