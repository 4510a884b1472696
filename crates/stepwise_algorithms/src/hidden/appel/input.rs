//! The input (closed polyhedra seen along +z) and the pieces of edges the run writes.

use serde::{Deserialize, Serialize};
use stepwise_core::{DVec2, Edit};

use crate::hidden::PolygonSpec;
use crate::hidden::polyhedra::{Polyhedron, edit_solid};

/// The input: closed polyhedra seen along +z.
///
/// `{"polyhedron": "boxes"}`, or your own closed polyhedra as
/// `{"faces": [{"vertices": [[x, y, z], ...]}, ...]}` with every face's normal pointing out of its
/// solid (see [`crate::hidden::polyhedra`]). Solids must not penetrate each other.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AppelInput {
    /// A built-in set of solids; give this or `faces`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub polyhedron: Option<Polyhedron>,
    /// Your own closed, outward-oriented polyhedra; give this or `polyhedron`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub faces: Option<Vec<PolygonSpec>>,
}

impl Edit for AppelInput {
    fn edit(&mut self, e: &mut dyn stepwise_core::edit::Editor) {
        edit_solid(e, &mut self.polyhedron, &mut self.faces);
    }
}

/// What the algorithm writes: a stretch of an edge with one QI, in the image plane, in the
/// direction the edge was walked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    /// The edge's index in the mesh.
    pub edge: usize,
    /// Start of the stretch.
    pub from: DVec2,
    /// End of the stretch.
    pub to: DVec2,
    /// Its quantitative invisibility: visible when 0.
    pub qi: i64,
}
