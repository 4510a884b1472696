//! Clipping in homogeneous coordinates (script 5.5): the perspective pyramid is turned into the
//! parallel box by the matrix `M` of (5.12), and the segment is clipped in homogeneous coordinates
//! before the division by `W`.
//!
//! The input's points are points of the perspective eye space: `[x, y, z]` stands for
//! `(x, y, z, 1)`, and four components `[X, Y, Z, W]` give a homogeneous point directly (so `P` and
//! `-P` are two names of one point). Both are multiplied by
//!
//! ```text
//!     | 1  0        0                 0         |
//! M = | 0  1        0                 0         |      (zmin != -1; here -1 < zmin < 0)
//!     | 0  0  1/(1+zmin)   -zmin/(1+zmin)       |
//!     | 0  0       -1                 0         |
//! ```
//!
//! which maps the pyramid `z <= x, y <= -z`, `-1 <= z <= zmin` onto the box
//! `-1 <= x, y <= 1`, `-1 <= z <= 0` (its front plane to `z = 0`, its back plane to `z = -1`). For
//! `W > 0` the box is region A, `-W <= X <= W`, `-W <= Y <= W`, `-W <= Z <= 0`: six linear conditions
//! `f(P) >= 0` (`W - X`, `W + X`, `W + Y`, `W - Y`, `-Z`, `W + Z`, in the order right, left, bottom,
//! top, front, back of the script's `Clip3D`). Along `P(t) = P0 + t (P1 - P0)` each `f` is linear in t,
//! so `CLIPt(denom = f(P1) - f(P0), num = -f(P0))` clips against it exactly as Liang-Barsky does.
//!
//! For `W < 0` the box is region B, where every inequality is reversed (`-f(P) >= 0`). A point and its
//! negation are the same 3D point; when that point lies in the box, one of the two is in region A and
//! the other in region B, and clipping against region A alone throws away the one with `W < 0`. So when an endpoint has `W < 0`, the segment is clipped against
//! region B as well. When the endpoints' `W` have opposite signs, `W` passes through 0 on the way:
//! the homogeneous segment crosses the plane at infinity, and its 3D image is not the segment between
//! the two 3D points but the rest of their line, running from one point out to infinity and back in
//! from the other side. Each region can keep one piece of it, so there may be two pieces; each is
//! divided by `W` to give a segment of the box.
//!
//! The script names a pair `P1`, `P2 = -P1` with the same 3D point but lists no numbers in our copy;
//! the presets use `P1 = (1, 3, -4, 6)`, which for `zmin = -1/2` `M` maps to `(1, 3, -2, 4)`, the 3D
//! point `(0.25, 0.75, -0.5)` inside the box, and `P2 = -P1`, which `M` maps to `(-1, -3, 2, -4)`.
//!
//! A segment whose endpoints are multiples of each other is a single 3D point (the line through them
//! passes through the homogeneous origin); its pieces are all that point, and it is written once.

mod draw;
mod input;
mod narration;
pub mod presets;
mod region;
mod stepper;

use serde_json::{Value, json};
use stepwise_core::{AlgorithmSpec, InputError, Listing, Meta};

pub use input::{HomogeneousClipInput, Point4};
pub use region::{Region, perspective_to_parallel};
pub use stepper::{HomogeneousItem, HomogeneousStepper};

use super::volume::check_zmin;
use input::check_end;

/// The registry entry.
pub struct Homogeneous;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The matrix `M` for `zmin`.
        Matrix => "M = (5.12) for zmin:  rows (1 0 0 0), (0 1 0 0), (0 0 1/(1+zmin) -zmin/(1+zmin)), (0 0 -1 0)",
        /// Transform the start.
        TransformP0 => "P0 = M P0        -- [x, y, z] stands for (x, y, z, 1)",
        /// Transform the end.
        TransformP1 => "P1 = M P1",
        /// Clip against region A.
        RegionA => "region A (W > 0):  tE = 0;  tL = 1;  f = W-X, W+X, W+Y, W-Y, -Z, W+Z;  inside: every f >= 0",
        /// The loop over the six conditions.
        #[allow(dead_code, reason = "a loop heading: each step is one of the cases below it")]
        ForEach => "  for each f (right, left, bottom, top, front, back):  CLIPt(denom = f(P1) - f(P0), num = -f(P0))",
        /// A potentially entering cut.
        Enter => "    denom > 0, PE:  t = num/denom;  if t > tL: reject the region;  else if t > tE: tE = t",
        /// A potentially leaving cut.
        Leave => "    denom < 0, PL:  t = num/denom;  if t < tE: reject the region;  else if t < tL: tL = t",
        /// A condition constant along the segment.
        Parallel => "    denom = 0:  if num > 0: reject the region    -- f(P0) < 0 all along",
        /// The region's piece.
        Piece => "  all six passed:  the piece P(tE) .. P(tL) lies in the region",
        /// Clip against region B when needed.
        RegionB => "if W0 < 0 or W1 < 0:  region B (W < 0):  the same with -f in place of f",
        /// Divide a piece by `W`.
        Divide => "for each piece:  divide by W:  (X/W, Y/W, Z/W)",
        /// The verdict.
        Verdict => "accepted if some piece is visible",
    }
}

/// The JSON output: `{"accepted": bool or null, "segments": [[[x, y, z], [x, y, z]], ...]}`, the
/// pieces as they are divided, `accepted` once decided.
fn output(items: &[HomogeneousItem]) -> Value {
    let segments: Vec<Value> = items
        .iter()
        .filter_map(|item| match item {
            HomogeneousItem::Piece([a, b]) => Some(json!([a.to_array(), b.to_array()])),
            _ => None,
        })
        .collect();
    let accepted = items.iter().find_map(|item| match item {
        HomogeneousItem::Verdict(accepted) => Some(*accepted),
        _ => None,
    });
    json!({"accepted": accepted, "segments": segments})
}

impl AlgorithmSpec for Homogeneous {
    type Input = HomogeneousClipInput;
    type Stepper = HomogeneousStepper;

    const META: Meta = Meta {
        id: "clip.homogeneous",
        title: "Clipping in homogeneous coordinates",
        section: "5.5",
        chapter: crate::chapters::CLIPPING,
    };

    fn presets() -> Vec<(&'static str, HomogeneousClipInput)> {
        vec![
            ("perspective segment", presets::perspective_segment()),
            ("P and -P (W < 0)", presets::negative_w_point()),
            ("segment with W < 0", presets::negative_w_segment()),
            ("through infinity", presets::through_infinity()),
        ]
    }

    fn example_input() -> HomogeneousClipInput {
        presets::perspective_segment()
    }

    fn listing(_input: &HomogeneousClipInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &HomogeneousClipInput) -> Result<HomogeneousStepper, InputError> {
        let zmin = check_zmin(input.zmin)?;
        let (from, three_from) = check_end("from", &input.from)?;
        let (to, three_to) = check_end("to", &input.to)?;
        Ok(HomogeneousStepper::new(
            zmin,
            from,
            to,
            [three_from, three_to],
        ))
    }

    fn output(_input: &HomogeneousClipInput, items: &[HomogeneousItem]) -> Value {
        output(items)
    }
}
