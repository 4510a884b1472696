//! The input: a scene plus how `make_tree` chooses its roots, and its fields.

use serde::{Deserialize, Serialize};
use stepwise_core::Edit;
use stepwise_core::edit::{Choice, Editor, Field, Place};

use crate::hidden::{PolygonSpec, SceneInput, edit_scene};

/// How `make_tree` chooses the root of a list.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RootChoice {
    /// The first polygon of the list.
    #[default]
    First,
    /// The polygon whose plane cuts the fewest others of the list (the first of equals).
    FewestSplits,
}

/// The input: a [`SceneInput`] plus how roots are chosen.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BspInput {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The polygons, their index being their id in the output.
    pub polygons: Vec<PolygonSpec>,
    /// Where the viewer is; far along -z when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub viewer: Option<[f64; 3]>,
    /// How roots are chosen: `"first"` (the default) or `"fewest_splits"`.
    #[serde(default)]
    pub root: RootChoice,
}

impl Choice for RootChoice {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::First, "first polygon"),
        (Self::FewestSplits, "fewest splits"),
    ];
}

impl Edit for BspInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        // The viewer's handle sits on the top view: x across, z up the picture.
        let top_view = Place::Point {
            x: 0,
            y: 2,
            scale: 1.0,
        };
        let size = (&mut self.width, &mut self.height);
        edit_scene(
            e,
            size,
            &mut self.polygons,
            &mut self.viewer,
            Some(top_view),
        );
        e.choose(&Field::new("root", "root").omit_first(), &mut self.root);
    }
}

impl BspInput {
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
