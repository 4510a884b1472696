//! The pieces clipping makes, what the run writes, and the bounding-box and half-plane helpers.

use std::rc::Rc;

use stepwise_core::DVec2;

use crate::hidden::{Face, face_name};

/// A piece of a polygon's projection, made by clipping, with the polygon it belongs to.
#[derive(Debug, Clone, PartialEq)]
pub struct Piece {
    /// The polygon's id (its index in the input).
    pub id: usize,
    /// The outline, counter-clockwise.
    pub points: Vec<DVec2>,
    /// The last clips that made it, e.g. `["out P0", "in P1"]` (at most [`HISTORY`]).
    history: Vec<String>,
    /// Whether earlier clips were left out of `history`.
    elided: bool,
}

/// How many of a piece's clips its name shows.
const HISTORY: usize = 3;

impl Piece {
    pub(super) fn whole(face: &Face, outline: Vec<DVec2>) -> Self {
        Self {
            id: face.id,
            points: outline,
            history: Vec::new(),
            elided: false,
        }
    }

    /// A part of this piece after one more clip, e.g. `in P0`.
    pub(super) fn part(&self, points: Vec<DVec2>, clip: String) -> Self {
        let mut history = self.history.clone();
        let mut elided = self.elided;
        if history.len() == HISTORY {
            history.remove(0);
            elided = true;
        }
        history.push(clip);
        Self {
            id: self.id,
            points,
            history,
            elided,
        }
    }

    /// The name in the script's notation: `P2 out P0 in P1` is the part of P2 outside P0 and then
    /// inside P1 (the script's `C_out A_in B`); `…` stands for clips left out.
    pub fn name(&self) -> String {
        let mut name = face_name(self.id);
        if self.elided {
            name.push_str(" …");
        }
        for clip in &self.history {
            name.push(' ');
            name.push_str(clip);
        }
        name
    }
}

/// What the algorithm writes: a displayed piece, and the end of the run.
#[derive(Debug, Clone, PartialEq)]
pub enum WaItem {
    /// A piece displayed (scan-converted), in drawing order.
    Drawn(Rc<Piece>),
    /// The list is empty: the image is complete.
    Finished,
}

pub(super) fn bounds(points: &[DVec2]) -> (DVec2, DVec2) {
    points.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    )
}

pub(super) fn bounds_size(points: &[DVec2]) -> f64 {
    let (min, max) = bounds(points);
    (max - min).max_element().max(0.0)
}

pub(super) fn boxes_meet(a: &[DVec2], b: &[DVec2]) -> bool {
    let ((a_min, a_max), (b_min, b_max)) = (bounds(a), bounds(b));
    a_min.x <= b_max.x && b_min.x <= a_max.x && a_min.y <= b_max.y && b_min.y <= a_max.y
}

/// A convex polygon clipped to where `value >= 0` (`value` linear): one Sutherland-Hodgman stage.
pub(super) fn clip_convex(polygon: &[DVec2], value: impl Fn(DVec2) -> f64) -> Vec<DVec2> {
    let count = polygon.len();
    let mut out = Vec::with_capacity(count + 1);
    for i in 0..count {
        let (s, e) = (polygon[i], polygon[(i + 1) % count]);
        let (vs, ve) = (value(s), value(e));
        if vs >= 0.0 {
            out.push(s);
        }
        if (vs >= 0.0) != (ve >= 0.0) {
            out.push(s + (e - s) * (vs / (vs - ve)));
        }
    }
    out
}
