//! Warnock's algorithm (script 7.2.4): recursive subdivision of the image into cells until each cell
//! is simple enough to decide.
//!
//! Cells are rectangles of pixels `[x0, x1) x [y0, y1)`. Since pixel `(x, y)` is sampled at the
//! integer point `(x, y)`, a cell's samples fill the closed rectangle `S = [x0, x1 - 1] x [y0, y1 - 1]`
//! (a single point for a one-pixel cell). Each polygon's projection `Q` onto the image plane is
//! classified against `S`, with a small margin `eps` (`1e-9` of the largest coordinate, at least
//! `1e-9`) that keeps rounding on the safe side:
//!
//! - *surrounding*: every corner of `S` lies inside `Q`, farther than `eps` from each edge line, so
//!   every sample of the cell is inside `Q`;
//! - *outside*: a separating line, an axis of `S` or an edge line of `Q`, has `Q` and `S` more than
//!   `eps` apart on its two sides (exact for convex shapes), so no sample is inside `Q`;
//! - *contained*: otherwise, when every vertex of `Q` lies in `S`;
//! - *intersecting*: otherwise.
//!
//! A cell is then decided by the script's cases, in order: (1) no polygon meets it: background;
//! (2) one polygon meets it, intersecting or contained: background, then that polygon's pixels within
//! the cell, by the shared scan-conversion rule ([`super::covered_pixels`]); (3) one polygon meets it
//! and surrounds it: its colour; (4) several meet it, and one surrounding polygon's plane is nearer
//! (smaller z) at all four corners of `S` than every other meeting polygon's plane: its colour (the
//! difference of two planes' depths is affine, so being nearer at the corners means being nearer at
//! every sample). Otherwise a cell of one pixel takes the nearest polygon covering the pixel by the
//! shared rule (a z-buffer of one pixel; the lowest id wins ties), and a larger cell is subdivided:
//! into four quadrants at its centre (`"split": "quadrants"`), or, with `"split": "vertices"`, around
//! the first vertex of a meeting, non-surrounding polygon that lies inside the cell (as in the
//! script's Fig. 7.15), falling back to the centre. A side of one pixel is not split, so a cell
//! becomes two or four cells. Polygons outside a cell are left out of its subcells.
//!
//! The margins make the image agree pixel for pixel with painting by the shared rule in depth order
//! (a z-buffer). Polygons seen edge-on (their plane contains the z direction) cover no pixel and are
//! left out. The input's `viewer` is accepted for uniformity and not used: the image is the
//! orthographic projection along +z.
//!
//! Every cell is a leaf or has at least two children, and there are at most `width * height`
//! leaves, so a run takes at most about `4 * width * height` steps.

mod cell;
mod draw;
mod input;
mod narration;
pub mod presets;
mod stepper;

use serde_json::{Value, json};
use stepwise_core::{AlgorithmSpec, InputError, Listing, Meta};

pub use cell::{Case, Cell, Decision, Fill, Relation};
pub use input::{SplitRule, WarnockInput};
pub use stepper::WarnockStepper;

use draw::id_buffer;

/// The registry entry.
pub struct Warnock;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The whole image is the first cell.
        Start => "push the whole image as a cell",
        /// Pop a cell and classify the polygons.
        Classify => "pop a cell; classify each polygon: surrounding / intersecting / contained / outside",
        /// Case 1.
        NoPolygon => "  case 1: no polygon meets the cell -> background",
        /// Case 2.
        OnePolygon => "  case 2: one intersecting or contained polygon -> background, then its pixels in the cell",
        /// Case 3.
        Surrounded => "  case 3: one polygon, surrounding -> fill with its colour",
        /// Case 4.
        NearestSurrounding => "  case 4: a surrounding polygon is nearer than all others at the 4 corners -> its colour",
        /// A single pixel by depth.
        Pixel => "  a single pixel -> the nearest polygon covering it (z-buffer)",
        /// Subdivide.
        Subdivide => "  else: subdivide the cell (centre, or around a vertex) and push the parts",
    }
}

/// The line that decides a cell by `case`.
fn case_line(case: Case) -> Line {
    match case {
        Case::NoPolygon => Line::NoPolygon,
        Case::OnePolygon => Line::OnePolygon,
        Case::Surrounded => Line::Surrounded,
        Case::NearestSurrounding => Line::NearestSurrounding,
        Case::Pixel => Line::Pixel,
    }
}

impl AlgorithmSpec for Warnock {
    type Input = WarnockInput;
    type Stepper = WarnockStepper;

    const META: Meta = Meta {
        id: "hidden.warnock",
        title: "Warnock's area subdivision",
        section: "7.2.4",
        chapter: crate::chapters::HIDDEN,
    };

    fn presets() -> Vec<(&'static str, WarnockInput)> {
        presets::all()
    }

    fn example_input() -> WarnockInput {
        presets::simple()
    }

    fn listing(_input: &WarnockInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &WarnockInput) -> Result<WarnockStepper, InputError> {
        let scene = input.scene();
        let faces = scene.faces()?;
        scene.viewer()?;
        Ok(WarnockStepper::new(
            &faces,
            input.width,
            input.height,
            input.split,
        ))
    }

    /// `null` until every pixel is decided, then `{"ids": ...}`.
    fn output(input: &WarnockInput, items: &[Decision]) -> Value {
        let decided: usize = items.iter().map(|d| d.cell.area()).sum();
        if decided < input.width as usize * input.height as usize {
            return Value::Null;
        }
        json!({ "ids": id_buffer(input.width, input.height, items).to_json() })
    }
}
