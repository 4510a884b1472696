//! Liang-Barsky polygon clipping (script 5.3.3) against a window, edge by edge in parameter space.
//!
//! The window's four boundary lines cut the plane into nine regions, named by how many of the
//! window's inside half-planes they lie in: the window itself (inside 4), the four side regions
//! (inside 3) and the four corner regions (inside 2). Each polygon edge `P(t) = (1 - t) P[i] +
//! t P[i+1]` is followed along its line: from its direction come the boundaries it meets first
//! (`xIn`, `yIn`) and last (`xOut`, `yOut`) and their parameters. With `tIn1 <= tIn2` the entries
//! and `tOut1 <= tOut2` the exits, the line is in the window for `tIn2 <= t <= tOut1`; when
//! `tOut1 < tIn2` it misses the window and passes a corner region in between. Whenever the edge
//! enters a corner region (at `tOut1` past a corner, or at `tOut2` beyond the window) the region's
//! window corner, the turning vertex, is output, so the result follows the window's boundary
//! around the corners the polygon goes round. The result may therefore hold edges along the
//! window's boundary that a clipped polygon of the same area would not need.
//!
//! The steps follow the algorithm of Liang and Barsky as Foley, van Dam, Feiner and Hughes give it,
//! which the script's pseudocode abbreviates: an edge that starts inside outputs nothing at its
//! start (its start is the previous edge's end, already output), where the script's listing outputs
//! the start vertex again (see `docs/errata.md`). Vertical and horizontal edges get the special
//! values the script mentions: an edge with `dx = 0` never leaves the x range (`tOutX = +inf`) if it
//! lies in it, and has left it already (`tOutX = -inf`) if not; its `tInX` is `-inf`.

mod draw;
mod edge;
mod narration;
mod stepper;

use serde_json::{Value, json};
use stepwise_core::{AlgorithmSpec, InputError, Listing, Meta};

pub use edge::{LbItem, VertexKind};
pub use stepper::LiangBarskyPolygonStepper;

use super::PolygonClipInput;

/// The registry entry.
pub struct LiangBarskyPolygon;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// An edge's direction picks its boundaries.
        Edge => "for each edge P[i] -> P[i+1]:  dx, dy give the boundaries met first (xIn, yIn) and last (xOut, yOut)",
        /// The exit parameters.
        Exits => "  tOutX, tOutY = t where the line leaves the x and y ranges;  tOut1 = the smaller, tOut2 = the larger",
        /// The entry parameters.
        Entries => "  if tOut2 > 0:  tInX, tInY = t where it enters them;  tIn1 = the smaller, tIn2 = the larger",
        /// No visible part: the line passes a corner region.
        Passes => "    if tOut1 < tIn2:   -- no visible part: between them the line crosses a corner region",
        /// Output the turning vertex.
        Turning => "      if 0 < tOut1 <= 1:  output the turning vertex, that region's window corner",
        /// A visible part.
        Visible => "    else if 0 < tOut1 and tIn2 <= 1:   -- a visible part from tIn2 to tOut1",
        /// Output the entering intersection.
        Entering => "      if 0 < tIn2:  output the entering intersection",
        /// Output the leaving intersection, or the edge's end.
        Leaving => "      if tOut1 < 1:  output the leaving intersection,  else:  output P[i+1]",
        /// Output the corner of the region entered at `tOut2`.
        Corner => "    if 0 < tOut2 <= 1:  output the corner (xOut, yOut) of the region entered at tOut2",
        /// The output list is the clipped polygon.
        Finish => "output list = the clipped polygon",
    }
}

/// A diamond around the window `[-1, 1] x [-1, 1]`: no edge enters the window, each passes a corner
/// region, and the four turning vertices make the window itself the clipped polygon.
pub fn enclosing_example() -> PolygonClipInput {
    PolygonClipInput {
        window: Some([-1.0, -1.0, 1.0, 1.0]),
        clip: None,
        polygon: vec![[0.0, -3.0], [3.0, 0.0], [0.0, 3.0], [-3.0, 0.0]],
    }
}

impl AlgorithmSpec for LiangBarskyPolygon {
    type Input = PolygonClipInput;
    type Stepper = LiangBarskyPolygonStepper;

    const META: Meta = Meta {
        id: "clip.liang_barsky_polygon",
        title: "Liang-Barsky polygon clipping",
        section: "5.3.3",
        chapter: crate::chapters::CLIPPING,
    };

    fn presets() -> Vec<(&'static str, PolygonClipInput)> {
        // It clips against windows only.
        super::polygon_presets()
            .into_iter()
            .filter(|(_, input)| input.clip.is_none())
            .collect()
    }

    fn example_input() -> PolygonClipInput {
        super::sutherland_hodgman::script_example()
    }

    fn listing(_input: &PolygonClipInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &PolygonClipInput) -> Result<LiangBarskyPolygonStepper, InputError> {
        LiangBarskyPolygonStepper::new(input)
    }

    /// `{"polygon": null}` until every edge is done, then the vertices output.
    fn output(_input: &PolygonClipInput, items: &[LbItem]) -> Value {
        if items.last() != Some(&LbItem::Done) {
            return json!({ "polygon": null });
        }
        let polygon: Vec<[f64; 2]> = items
            .iter()
            .filter_map(|item| match item {
                LbItem::Vertex { at, .. } => Some([at.x, at.y]),
                LbItem::Done => None,
            })
            .collect();
        json!({ "polygon": polygon })
    }
}
