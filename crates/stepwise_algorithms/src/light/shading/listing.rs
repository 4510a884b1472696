//! The three listings, and which of their lines each kind of step executes.

use super::{Mode, NormalRule};

stepwise_core::listing! {
    /// The lines of flat shading.
    pub(super) enum FlatLine {
        /// Face normal and back-face test.
        Face => "for each triangle T = (V0, V1, V2):  N_T = (V1 - V0) × (V2 - V0);  front if N_T · (0, 0, 1) < 0",
        /// Vertex normals (only for the picture).
        Normals => "N_V for every vertex V (only drawn: flat shading uses the face normals)",
        /// The model once per face.
        Light => "for each front triangle T:  I_T = lighting model at T's centroid with N_T / |N_T|",
        /// The edge table.
        Triangle => "for each front triangle T:  ET = its edges that are not horizontal, low end first",
        /// The active edges.
        Scanline => "  for each scanline y:  AET = the edges with y_low <= y + 0.5 < y_high",
        /// Interpolation along an edge.
        Crossing => "    for each AET edge:  t = (y + 0.5 - y_low) / (y_high - y_low);  x, z = low + t (high - low)",
        /// A pixel of the span.
        Pixel => "    for x with xl <= x + 0.5 < xr:  z = zl + s (zr - zl);  if z < zbuffer[x, y]: zbuffer = z, image = I_T",
        /// The end.
        Done => "done: each pixel shows the nearest front triangle's one intensity",
    }
}

stepwise_core::listing! {
    /// The lines of Gouraud shading.
    pub(super) enum GouraudLine {
        /// Step 1: face normals.
        Face => "for each triangle T = (V0, V1, V2):  N_T = (V1 - V0) × (V2 - V0);  front if N_T · (0, 0, 1) < 0",
        /// Step 2 by the face rule.
        NormalsFaces => "for each vertex V:  N_V = Σ N_T / |N_T| over the triangles T at V;  N_V = N_V / |N_V|",
        /// Step 2 by the edge rule.
        NormalsEdges => "  (normals = edges:  N_V = Σ (V_next - V) × (V_prev - V) over the triangles at V, normalized)  -- the script's V1V2 × V1V5 turns the other way",
        /// Step 3.
        Light => "for each vertex V:  I_V = lighting model at V with N_V",
        /// Step 4: the edge table.
        Triangle => "for each front triangle T:  ET = its edges that are not horizontal, with (x, y, z, I) at both ends",
        /// The active edges.
        Scanline => "  for each scanline y:  AET = the edges with y_low <= y + 0.5 < y_high",
        /// Interpolation along an edge.
        Crossing => "    for each AET edge:  t = (y + 0.5 - y_low) / (y_high - y_low);  x, z, I = low + t (high - low)",
        /// A pixel of the span.
        Pixel => "    for x with xl <= x + 0.5 < xr:  s = (x + 0.5 - xl) / (xr - xl);  z, I = left + s (right - left);  if z < zbuffer[x, y]: write I",
        /// The end.
        Done => "done: the vertex intensities, interpolated over every front triangle",
    }
}

stepwise_core::listing! {
    /// The lines of Phong shading.
    pub(super) enum PhongLine {
        /// Face normals.
        Face => "for each triangle T = (V0, V1, V2):  N_T = (V1 - V0) × (V2 - V0);  front if N_T · (0, 0, 1) < 0",
        /// Vertex normals by the face rule.
        NormalsFaces => "for each vertex V:  N_V = Σ N_T / |N_T| over the triangles T at V;  N_V = N_V / |N_V|",
        /// Vertex normals by the edge rule.
        NormalsEdges => "  (normals = edges:  N_V = Σ (V_next - V) × (V_prev - V) over the triangles at V, normalized)  -- the script's V1V2 × V1V5 turns the other way",
        /// The edge table.
        Triangle => "for each front triangle T:  ET = its edges that are not horizontal, with (x, y, z, N) at both ends",
        /// The active edges.
        Scanline => "  for each scanline y:  AET = the edges with y_low <= y + 0.5 < y_high",
        /// Interpolation along an edge.
        Crossing => "    for each AET edge:  t = (y + 0.5 - y_low) / (y_high - y_low);  x, z, N = low + t (high - low)",
        /// A pixel of the span.
        Pixel => "    for x with xl <= x + 0.5 < xr:  z, N = left + s (right - left);  if z < zbuffer[x, y]: N = N / |N|, write the model at (x + 0.5, y + 0.5, z) with N  -- the script leaves out N / |N|",
        /// The end.
        Done => "done: the lighting model evaluated at every pixel with an interpolated normal",
    }
}

/// What a step does, whatever the shading.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Stage {
    /// A face normal.
    Face,
    /// A vertex normal (or all of them, in flat shading).
    Normals,
    /// The model at a vertex or face.
    Light,
    /// A triangle's edge table.
    Triangle,
    /// A scanline's active edges.
    Scanline,
    /// An edge crossing.
    Crossing,
    /// A pixel.
    Pixel,
    /// The end.
    Done,
}

/// The listing line `stage` executes in `mode` with the vertex-normal rule `rule`.
pub(super) fn line(mode: Mode, stage: Stage, rule: NormalRule) -> u16 {
    match mode {
        Mode::Flat => match stage {
            Stage::Face => FlatLine::Face,
            Stage::Normals => FlatLine::Normals,
            Stage::Light => FlatLine::Light,
            Stage::Triangle => FlatLine::Triangle,
            Stage::Scanline => FlatLine::Scanline,
            Stage::Crossing => FlatLine::Crossing,
            Stage::Pixel => FlatLine::Pixel,
            Stage::Done => FlatLine::Done,
        }
        .into(),
        Mode::Gouraud => match stage {
            Stage::Face => GouraudLine::Face,
            Stage::Normals if rule == NormalRule::Edges => GouraudLine::NormalsEdges,
            Stage::Normals => GouraudLine::NormalsFaces,
            Stage::Light => GouraudLine::Light,
            Stage::Triangle => GouraudLine::Triangle,
            Stage::Scanline => GouraudLine::Scanline,
            Stage::Crossing => GouraudLine::Crossing,
            Stage::Pixel => GouraudLine::Pixel,
            Stage::Done => GouraudLine::Done,
        }
        .into(),
        Mode::Phong => match stage {
            Stage::Face => PhongLine::Face,
            Stage::Normals if rule == NormalRule::Edges => PhongLine::NormalsEdges,
            Stage::Normals => PhongLine::NormalsFaces,
            // Phong shading lights no vertex; the stage does not occur.
            Stage::Light | Stage::Triangle => PhongLine::Triangle,
            Stage::Scanline => PhongLine::Scanline,
            Stage::Crossing => PhongLine::Crossing,
            Stage::Pixel => PhongLine::Pixel,
            Stage::Done => PhongLine::Done,
        }
        .into(),
    }
}
