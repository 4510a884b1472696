//! The Weiler-Atherton algorithm (script 7.2.5): hidden surfaces by subdividing the image along
//! polygon outlines.
//!
//! The polygons are sorted front-most first (by their nearest z, the smallest in the script's
//! left-handed system). `subdivide(C, list)` clips every piece of the list against the outline of
//! polygon C, the clip polygon, into an inside list and an outside list. Inside pieces behind C
//! (C is nearer at every vertex; both are planar, so then everywhere) are deleted. An inside piece
//! in front of C makes its polygon the next clip polygon for the inside list, recursively, with C
//! pushed on a stack; a piece in front whose polygon is already on the stack is a cyclic overlap
//! and needs no recursion, because everything inside that polygon and behind it has gone already.
//! (With depths compared at the vertices this happens only where polygons pierce each other: where
//! polygons merely overlap cyclically, the piece in front of C covers just the region where C's own
//! piece lies behind it, which the recursion deletes.)
//! What is left of the inside list is displayed (the pieces do not overlap), and the outside list
//! becomes the list. The main loop subdivides with the polygon of the list's first piece until the
//! list is empty. Pieces keep their original polygon, and clipping is always against the original
//! polygon's outline (cheaper than against the pieces of it).
//!
//! Beyond the script: a piece that pierces C's plane (C nearer at some vertices, farther at others)
//! is cut along the line where both planes have the same depth (the depth difference of two planes
//! is linear over the image); the part behind is deleted and the part in front kept. So
//! interpenetrating polygons come out right too. Polygons seen edge-on cover no area of the image and
//! take no part.
//!
//! The clipping is [`super::polygon_clip`]: the pieces are concave in general. The stepper computes
//! each clip once; replaying a step reuses it.

mod draw;
mod narration;
mod piece;
pub mod presets;
mod stepper;
mod steps;

use std::rc::Rc;

use serde_json::{Value, json};
use stepwise_core::{AlgorithmSpec, DEFAULT_MAX_STEPS, DVec2, InputError, Listing, Meta};

pub use piece::{Piece, WaItem};
pub use stepper::WeilerAthertonStepper;

use super::{SceneInput, paint};

/// The registry entry.
pub struct WeilerAtherton;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// Copy and sort the polygons.
        Sort => "list = copies of all polygons, sorted by nearest z (front-most first)",
        /// The stack starts empty.
        Stack => "stack = empty",
        /// The main loop.
        Loop => "while list is not empty:  subdivide(polygon of the list's first piece, list)",
        /// A call of `subdivide` begins.
        Subdivide => "subdivide(C, list):",
        /// Clip a piece against C's outline.
        Clip => "  for each piece of list:  clip it against C's outline;  parts inside -> in, outside -> out",
        /// Delete what lies behind C.
        DeleteBehind => "  for each piece of in not of C:  delete its part behind C  -- script: if wholly behind",
        /// Look for a piece in front of C.
        Scan => "  for each piece of in in front of C whose polygon is not on the stack:",
        /// Recurse with that piece's polygon.
        Push => "    push C;  subdivide(polygon of that piece, in);  pop",
        /// Display the inside list.
        Display => "  display every piece of in",
        /// The outside list goes on.
        Return => "  list = out",
    }
}

impl AlgorithmSpec for WeilerAtherton {
    type Input = SceneInput;
    type Stepper = WeilerAthertonStepper;

    const META: Meta = Meta {
        id: "hidden.weiler_atherton",
        title: "Weiler-Atherton",
        section: "7.2.5",
        chapter: crate::chapters::HIDDEN,
    };

    fn presets() -> Vec<(&'static str, SceneInput)> {
        presets::all()
    }

    fn example_input() -> SceneInput {
        presets::like_figure_7_16()
    }

    fn listing(_input: &SceneInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &SceneInput) -> Result<WeilerAthertonStepper, InputError> {
        let faces = input.faces()?;
        WeilerAthertonStepper::new(faces, input.width as usize, input.height as usize)
            .record(DEFAULT_MAX_STEPS)
    }

    fn output(input: &SceneInput, items: &[WaItem]) -> Value {
        if items.last() != Some(&WaItem::Finished) {
            return Value::Null;
        }
        let drawn: Vec<&Rc<Piece>> = items
            .iter()
            .filter_map(|item| match item {
                WaItem::Drawn(piece) => Some(piece),
                WaItem::Finished => None,
            })
            .collect();
        let painted: Vec<(usize, Vec<DVec2>)> =
            drawn.iter().map(|p| (p.id, p.points.clone())).collect();
        let ids = paint(&painted, input.width as usize, input.height as usize);
        let order: Vec<Value> = drawn
            .iter()
            .map(|p| {
                json!({
                    "id": p.id,
                    "piece": p.name(),
                    "vertices": p.points.iter().map(|v| [v.x, v.y]).collect::<Vec<_>>(),
                })
            })
            .collect();
        json!({ "ids": ids.to_json(), "order": order })
    }
}
