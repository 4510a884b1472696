//! Depth sort after Newell, Newell and Sancha (script 7.2.2).
//!
//! The polygons are sorted by their largest z, farthest first (in the left-handed camera system a
//! larger z is farther away). The first polygon P of the list may be drawn when it hides no other
//! polygon Q. For every Q, six tests of growing cost look for a reason why P cannot hide Q:
//!
//! 1. P lies entirely beyond Q in depth (`P.zmin >= Q.zmax`);
//! 2. the x extents do not overlap; 3. the y extents do not overlap;
//! 4. P lies entirely on the far side of Q's plane (the side away from the viewer);
//! 5. Q lies entirely on the viewer's side of P's plane;
//! 6. the projections onto the image plane do not overlap (a separating-axis test of the two
//!    convex outlines).
//!
//! When all six fail, P may hide Q, so the roles are swapped for tests 4 and 5: 4' Q lies entirely
//! on the far side of P's plane, 5' P lies entirely on the viewer's side of Q's plane. If one holds,
//! Q must be drawn before P: Q is marked and moved to the front, where it becomes the new P. If Q
//! was marked already, the polygons at the front of the list overlap cyclically; if neither holds,
//! P and Q cut each other's planes. In both cases a polygon is split by the plane of another (P by
//! Q's plane when P crosses it; else Q by P's plane; else, in a cycle, the first polygon of the
//! cycle that crosses the plane of another), the pieces replace it in the list, the marks are
//! cleared, and the tests start again. Each piece is cut from the original by Sutherland-Hodgman
//! against a plane, keeps the original's plane and id, and gets a piece number.
//!
//! Why this ends: a piece never crosses the plane that cut it again, so every split removes a
//! crossing of a polygon's plane, and between splits each polygon is moved at most once. A cycle
//! among the marked polygons always contains a polygon crossing another's plane (without one, a BSP
//! tree of them would give an order, so there would be no cycle); the tolerance could hide it, and
//! then P is drawn as it is: the depths involved agree to within the tolerance.
//!
//! Values within a tolerance of zero count as on the plane (a vertex on Q's plane is on both of its
//! sides), extents that only touch do not overlap, and outlines that only touch are apart.
//!
//! The image is the orthographic projection onto the xy plane, seen from far along -z; a `viewer`
//! in the input is not used (only the BSP traversal takes one).
//!
//! The script's worked example of tests 4 and 5 (Fig. 7.9, the preset `script example`) puts its
//! observer far out on +z instead, so the script's conclusion is the mirror of this run's: there Q1
//! lies on the side of P's plane away from the observer and Q2 on the observer's side; here Q1 is
//! on the viewer's side and Q2 on the far side.

mod draw;
mod geometry;
mod narration;
mod piece;
pub mod presets;
mod stepper;

use serde_json::{Value, json};
use stepwise_core::{AlgorithmSpec, DEFAULT_MAX_STEPS, DVec2, InputError, Listing, Meta, Stepper};

pub use geometry::{Apart, Cut, cut_by_plane, separating_axis};
pub use piece::{DepthSortItem, Piece, TestKind};
pub use stepper::DepthSortStepper;

use super::{IdBuffer, SceneInput, paint};
use draw::pieces_of;

/// The registry entry.
pub struct DepthSort;

/// The most pieces the polygons may be split into before the input is refused.
pub const MAX_PIECES: usize = 2000;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// Sort by zmax, farthest first.
        Sort => "sort the polygons by zmax, farthest (largest zmax) first;  nothing is marked",
        /// P is the front of the list.
        Pick => "P = the first polygon of the list;  test it against every other polygon Q:",
        /// Test 1: depth.
        Depth => "  1: P.zmin >= Q.zmax (P lies entirely beyond Q)?  then P cannot hide Q",
        /// Test 2: x extents.
        XExtent => "  2: the x extents of P and Q do not overlap?  then P cannot hide Q",
        /// Test 3: y extents.
        YExtent => "  3: the y extents do not overlap?  then P cannot hide Q",
        /// Test 4: P beyond Q's plane.
        PBehindQ => "  4: P entirely on the far side of Q's plane (away from the viewer)?  then P cannot hide Q",
        /// Test 5: Q before P's plane.
        QBeforeP => "  5: Q entirely on the viewer's side of P's plane?  then P cannot hide Q",
        /// Test 6: the projections.
        Projections => "  6: the projections onto the xy plane do not overlap?  then P cannot hide Q",
        /// Test 4': Q beyond P's plane.
        QBehindP => "  all failed, P may hide Q:  4': Q entirely on the far side of P's plane?",
        /// Test 5': P before Q's plane.
        PBeforeQ => "    5': P entirely on the viewer's side of Q's plane?",
        /// Move Q to the front.
        Move => "    4' or 5' holds and Q is not marked:  mark Q, move it to the front (it becomes P)",
        /// Split by a plane.
        Split => "    else (Q marked: a cycle; or they cut each other's planes):  split by a plane, restart",
        /// Draw P.
        Draw => "  P hides no Q:  draw P over the frame buffer, remove it from the list",
        /// Every polygon is drawn.
        Finish => "the list is empty: every polygon is drawn, back to front",
    }
}

/// The frame buffer the drawn pieces leave, painted in drawing order.
pub fn ids_of(items: &[DepthSortItem], width: usize, height: usize) -> IdBuffer {
    let pieces: Vec<(usize, Vec<DVec2>)> = pieces_of(items)
        .map(|piece| (piece.id, piece.projected()))
        .collect();
    paint(&pieces, width, height)
}

impl AlgorithmSpec for DepthSort {
    type Input = SceneInput;
    type Stepper = DepthSortStepper;

    const META: Meta = Meta {
        id: "hidden.depth_sort",
        title: "Depth sort (Newell-Newell-Sancha)",
        section: "7.2.2",
        chapter: crate::chapters::HIDDEN,
    };

    fn presets() -> Vec<(&'static str, SceneInput)> {
        presets::all()
    }

    fn example_input() -> SceneInput {
        presets::pinwheel()
    }

    fn listing(_input: &SceneInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &SceneInput) -> Result<DepthSortStepper, InputError> {
        let faces = input.faces()?;
        input.viewer()?;
        let stepper = DepthSortStepper::new(
            faces,
            input.width as usize,
            input.height as usize,
            input.viewer.is_some(),
        );
        // A dry run: the splits a scene needs are known only by running it.
        let mut probe = stepper.clone();
        let mut scratch = Vec::new();
        let mut steps = 0_usize;
        while probe.step(&mut scratch).is_some() {
            scratch.clear();
            steps += 1;
            if steps > DEFAULT_MAX_STEPS {
                return Err(InputError::field(
                    "polygons",
                    format!(
                        "depth sort would take more than {DEFAULT_MAX_STEPS} steps for them; give \
                         fewer polygons"
                    ),
                ));
            }
            if probe.pieces() > MAX_PIECES {
                return Err(InputError::field(
                    "polygons",
                    format!(
                        "depth sort would split them into more than {MAX_PIECES} pieces; give \
                         fewer polygons that overlap cyclically or cut each other"
                    ),
                ));
            }
        }
        Ok(stepper)
    }

    /// `{"ids": null, "order": null}` until the last step, then the id buffer and the drawing
    /// order as `[polygon id, piece number]` pairs (piece 0 is a whole polygon).
    fn output(input: &SceneInput, items: &[DepthSortItem]) -> Value {
        if items.last() != Some(&DepthSortItem::Finished) {
            return json!({ "ids": null, "order": null });
        }
        let buffer = ids_of(items, input.width as usize, input.height as usize);
        let order: Vec<[usize; 2]> = pieces_of(items).map(|p| [p.id, p.number]).collect();
        json!({ "ids": buffer.to_json(), "order": order })
    }
}
