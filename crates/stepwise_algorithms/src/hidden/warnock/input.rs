//! The input: a scene plus how undecided cells are subdivided, and its fields.

use serde::{Deserialize, Serialize};
use stepwise_core::Edit;
use stepwise_core::edit::{Choice, Editor, Field};

use crate::hidden::{PolygonSpec, SceneInput, edit_scene};

/// How an undecided cell is subdivided.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SplitRule {
    /// Into four quadrants at the centre.
    #[default]
    Quadrants,
    /// Around a polygon vertex inside the cell, else at the centre.
    Vertices,
}

/// The input: a [`SceneInput`] plus how cells are subdivided.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WarnockInput {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The polygons, their index being their id in the output.
    pub polygons: Vec<PolygonSpec>,
    /// Accepted for uniformity with the other hidden-surface inputs; not used.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub viewer: Option<[f64; 3]>,
    /// How cells are subdivided: `"quadrants"` (the default) or `"vertices"`.
    #[serde(default)]
    pub split: SplitRule,
}

impl Choice for SplitRule {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::Quadrants, "into quadrants"),
        (Self::Vertices, "around a vertex (Fig. 7.15)"),
    ];
}

impl Edit for WarnockInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        let size = (&mut self.width, &mut self.height);
        edit_scene(e, size, &mut self.polygons, &mut self.viewer, None);
        e.choose(
            &Field::new("split", "subdivide").omit_first(),
            &mut self.split,
        );
    }
}

impl WarnockInput {
    /// The scene part of the input.
    pub fn scene(&self) -> SceneInput {
        SceneInput {
            width: self.width,
            height: self.height,
            polygons: self.polygons.clone(),
            viewer: self.viewer,
        }
    }
}
