//! Cast shadows from a point light (script 8.4): the scan-line algorithm with shadow projections
//! (8.4.1, [`scanline`]) and shadow volumes (8.4.2, [`volumes`]).
//!
//! Both take chapter 7's scene (planar convex polygons in the left-handed camera system: x right,
//! y up, the view along +z, a smaller z nearer; pixel `(x, y)` sampled at the integer point
//! `(x, y)`) plus a point light L, and both answer the same question for every pixel: the visible
//! polygon (the nearest one, as the z-buffer of 7.2.1 finds it) and whether the light is blocked
//! between the visible point and L by *another* polygon. That is the shadow factor S_i of (8.28):
//! the side of a polygon facing away from the light is dark through N·L < 0 in the lighting
//! equation, not through a cast shadow, so it is not marked here.
//!
//! Shared here: the input and its validation, the visible polygon and depth of every pixel, the
//! scan rule's spans on one scanline, clipping a convex polygon by a plane (Sutherland-Hodgman in
//! space), where a segment crosses a polygon, the written pixels and the output, and the drawing
//! both algorithms use (the image with its shadows darkened, the scene in space).

pub mod presets;
pub mod scanline;
pub mod volume_model;
pub mod volumes;

mod draw;
mod geometry;
#[cfg(test)]
mod tests;
mod volume_draw;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field};
use stepwise_core::{DVec2, DVec3, Edit, InputError};

use crate::hidden::{
    Face, HIDDEN_BOUND, IdBuffer, PolygonSpec, SCENE_COORDINATE, SceneInput, covered_pixels,
    edit_scene,
};

pub use geometry::{Crossing, clip_keep, inside_convex, row_spans, segment_crossing};

/// The largest width or height of a shadow image: every covered pixel is a few steps.
pub const MAX_SHADOW_SIDE: u32 = 48;

/// The most polygons a shadow scene may have (the scan-line algorithm projects n (n - 1) pairs).
pub const MAX_SHADOW_POLYGONS: usize = 8;

/// The most vertices a polygon of a shadow scene may have (each edge may become a shadow polygon).
pub const MAX_SHADOW_VERTICES: usize = 12;

/// Where the rays of the shadow tests pass through a pixel: a hair beside its integer point, by
/// amounts no scene coordinate shares, so that a ray never runs exactly through an edge where two
/// shadow polygons meet (it would be counted twice or not at all). The visible polygon is still
/// the one of the integer point.
pub const NUDGE: DVec2 = DVec2::new(1.414_213_6e-7, 1.732_050_8e-7);

/// The input: chapter 7's scene plus a point light,
/// `{"width": W, "height": H, "polygons": [{"vertices": [[x, y, z], ...]}, ...], "viewer": [x, y, z],
/// "light": [x, y, z]}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShadowInput {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The polygons, their index being their id in the output.
    pub polygons: Vec<PolygonSpec>,
    /// The eye of the shadow volumes' counter (its z is the eye plane); in front of the scene when
    /// absent. The scan-line algorithm does not use it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub viewer: Option<[f64; 3]>,
    /// The point light L.
    pub light: [f64; 3],
}

impl Edit for ShadowInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        let size = (&mut self.width, &mut self.height);
        edit_scene(e, size, &mut self.polygons, &mut self.viewer, None);
        // The light's handle sits on the image at its (x, y): drag it over the picture.
        e.reals(
            &Field::new("light", "point light L").point(),
            &mut self.light,
            &SCENE_COORDINATE.snap(0.5),
        );
    }
}

/// A validated shadow scene.
#[derive(Debug, Clone, PartialEq)]
pub struct ShadowScene {
    /// Image width in pixels.
    pub width: usize,
    /// Image height in pixels.
    pub height: usize,
    /// The polygons.
    pub faces: Vec<Face>,
    /// The light L.
    pub light: DVec3,
    /// The viewer, if given.
    pub viewer: Option<DVec3>,
    /// `A x + B y + C z + D` of each polygon's plane at the light: never zero (the light is off
    /// every plane); its sign tells which side of the polygon the light is on.
    pub light_side: Vec<f64>,
}

impl ShadowInput {
    /// The scene part, as chapter 7 sees it.
    pub fn scene_input(&self) -> SceneInput {
        SceneInput {
            width: self.width,
            height: self.height,
            polygons: self.polygons.clone(),
            viewer: self.viewer,
        }
    }

    /// Checks the image size, the polygons (as chapter 7 does, plus this chapter's smaller
    /// limits), the viewer and the light, naming the field at fault.
    pub fn validated(&self) -> Result<ShadowScene, InputError> {
        for (field, value) in [("width", self.width), ("height", self.height)] {
            if value > MAX_SHADOW_SIDE {
                return Err(InputError::field(
                    field,
                    format!(
                        "{value} pixels is more than the {MAX_SHADOW_SIDE} a side that a shadow \
                         run steps through pixel by pixel"
                    ),
                ));
            }
        }
        if self.polygons.len() > MAX_SHADOW_POLYGONS {
            return Err(InputError::field(
                "polygons",
                format!(
                    "{} polygons is more than the {MAX_SHADOW_POLYGONS} a shadow run allows",
                    self.polygons.len()
                ),
            ));
        }
        for (index, polygon) in self.polygons.iter().enumerate() {
            if polygon.vertices.len() > MAX_SHADOW_VERTICES {
                return Err(InputError::field(
                    format!("polygons[{index}].vertices"),
                    format!(
                        "{} vertices is more than the {MAX_SHADOW_VERTICES} a shadow scene allows",
                        polygon.vertices.len()
                    ),
                ));
            }
        }
        let scene = self.scene_input();
        let faces = scene.faces()?;
        let viewer = match scene.viewer()? {
            crate::hidden::Viewer::At(point) => Some(point),
            crate::hidden::Viewer::FarAlongNegativeZ => None,
        };
        for (axis, value) in self.light.iter().enumerate() {
            if !value.is_finite() || value.abs() > HIDDEN_BOUND {
                return Err(InputError::field(
                    "light",
                    format!(
                        "component {axis} must be a finite number within \
                         -{HIDDEN_BOUND:e}..={HIDDEN_BOUND:e}"
                    ),
                ));
            }
        }
        let light = DVec3::from_array(self.light);
        let mut light_side = Vec::with_capacity(faces.len());
        for face in &faces {
            let value = face.plane.value(light);
            let distance = value.abs() / face.plane.normal.length();
            let extent = face
                .vertices
                .iter()
                .fold(1.0_f64, |m, p| m.max((*p - face.vertices[0]).length()));
            if distance <= 1e-6 * extent {
                let inside = inside_convex(&face.vertices, face.plane.normal, light);
                let where_ = if inside { "inside" } else { "in the plane of" };
                return Err(InputError::field(
                    "light",
                    format!(
                        "lies {where_} polygons[{}]: that polygon is edge-on to the light, so it \
                         casts no shadow of its own and its shadow projection is undefined; move \
                         the light off its plane",
                        face.id
                    ),
                ));
            }
            light_side.push(value);
        }
        Ok(ShadowScene {
            width: self.width as usize,
            height: self.height as usize,
            faces,
            light,
            viewer,
            light_side,
        })
    }
}

/// What a pixel's visible polygon is and how deep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// The polygon.
    pub id: usize,
    /// Its z at the pixel's integer point.
    pub z: f64,
}

/// Which polygons cover each pixel (by the scan rule of chapter 7) and which of them is nearest.
#[derive(Debug, Clone, PartialEq)]
pub struct Visible {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Per pixel, row by row: the covering polygons with their z, in input order.
    pub covering: Vec<Vec<Sample>>,
    /// Per pixel: the nearest of them (the first in input order among equals, as the z-buffer's
    /// `z < zbuffer[x, y]` keeps it), `None` for the background.
    pub nearest: Vec<Option<Sample>>,
}

impl Visible {
    /// Scan-converts every polygon and keeps the nearest per pixel.
    pub fn of(faces: &[Face], width: usize, height: usize) -> Self {
        let mut covering = vec![Vec::new(); width * height];
        for face in faces {
            // A polygon seen edge-on (C = 0) covers no pixel, as in the z-buffer.
            if face.plane.normal.z == 0.0 {
                continue;
            }
            for [x, y] in covered_pixels(&face.projected(), width, height) {
                if let Some(z) = face.plane.depth_at(x as f64, y as f64) {
                    covering[y * width + x].push(Sample { id: face.id, z });
                }
            }
        }
        let nearest = covering
            .iter()
            .map(|samples| {
                samples
                    .iter()
                    .fold(None, |best: Option<Sample>, s| match best {
                        Some(b) if b.z <= s.z => Some(b),
                        _ => Some(*s),
                    })
            })
            .collect();
        Self {
            width,
            height,
            covering,
            nearest,
        }
    }

    /// The samples at `(x, y)`.
    pub fn at(&self, x: usize, y: usize) -> &[Sample] {
        &self.covering[y * self.width + x]
    }

    /// The nearest sample at `(x, y)`.
    pub fn nearest_at(&self, x: usize, y: usize) -> Option<Sample> {
        self.nearest[y * self.width + x]
    }

    /// The id buffer (chapter 7's z-buffer output).
    pub fn ids(&self) -> IdBuffer {
        IdBuffer {
            width: self.width,
            height: self.height,
            ids: self
                .nearest
                .iter()
                .map(|s| s.map_or(-1, |s| s.id as i32))
                .collect(),
        }
    }
}

/// What a shadow run writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShadowItem {
    /// Pixel `(x, y)` shows polygon `id`, in shadow or lit.
    Pixel {
        /// Column.
        x: usize,
        /// Row.
        y: usize,
        /// The visible polygon.
        id: usize,
        /// Whether another polygon blocks the light there.
        shadow: bool,
    },
    /// Every pixel is decided.
    Finished,
}

/// The id buffer and shadow mask the items written so far describe.
pub fn buffers_of(items: &[ShadowItem], width: usize, height: usize) -> (IdBuffer, Vec<bool>) {
    let mut ids = IdBuffer::new(width, height);
    let mut shadow = vec![false; width * height];
    for item in items {
        if let ShadowItem::Pixel {
            x,
            y,
            id,
            shadow: dark,
        } = *item
            && x < width
            && y < height
        {
            ids.set(x, y, id as i32);
            shadow[y * width + x] = dark;
        }
    }
    (ids, shadow)
}

/// `{"ids": null, "shadow": null}` until the last step, then the id buffer (rows y = 0 first, -1
/// for the background) and the shadow mask (1 in shadow, 0 lit or background).
pub fn output(input: &ShadowInput, items: &[ShadowItem]) -> Value {
    if items.last() != Some(&ShadowItem::Finished) {
        return json!({ "ids": null, "shadow": null });
    }
    let (width, height) = (input.width as usize, input.height as usize);
    let (ids, shadow) = buffers_of(items, width, height);
    let rows: Vec<Vec<u8>> = shadow
        .chunks(width.max(1))
        .map(|row| row.iter().map(|&s| u8::from(s)).collect())
        .collect();
    json!({ "ids": ids.to_json(), "shadow": rows })
}

/// A point as the narration writes it; coordinates of a million and more (a projection near the
/// light's plane) in scientific notation.
pub(crate) fn point_text(p: DVec3) -> String {
    let c = crate::color::compact;
    format!("({}, {}, {})", c(p.x), c(p.y), c(p.z))
}
