//! One edge worked through: the boundaries met first and last, the exit and entry parameters,
//! and the vertices it outputs.

use stepwise_core::DVec2;

use crate::clip::Rect;

/// What kind of vertex the algorithm output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VertexKind {
    /// The window corner of the corner region an edge crosses between leaving one range and
    /// entering the other (`0 < tOut1 <= 1`).
    Turning,
    /// Where the edge enters the window (`tIn2`).
    Entering,
    /// Where the edge leaves the window (`tOut1 < 1`).
    Leaving,
    /// The end of an edge that is inside there (`tOut1 >= 1`).
    End,
    /// The corner `(xOut, yOut)` of the region the edge enters beyond the window (`0 < tOut2 <= 1`).
    Corner,
}

impl VertexKind {
    pub(super) fn name(self) -> &'static str {
        match self {
            Self::Turning => "turning vertex",
            Self::Entering => "entering",
            Self::Leaving => "leaving",
            Self::End => "end vertex",
            Self::Corner => "corner",
        }
    }

    /// Whether the vertex is a window corner added by the algorithm.
    pub(super) fn is_corner(self) -> bool {
        matches!(self, Self::Turning | Self::Corner)
    }
}

/// What Liang-Barsky writes: the output vertices in order, then the end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LbItem {
    /// A vertex of the clipped polygon.
    Vertex {
        /// The vertex.
        at: DVec2,
        /// Why it was output.
        kind: VertexKind,
    },
    /// Every edge is done: the vertices output are the clipped polygon.
    Done,
}

/// The parameter where the edge's coordinate, running from `start` to `end`, reaches `bound`.
///
/// Exactly 1 at the end and on the correct side of 1 otherwise: a crossing at a vertex must count
/// for exactly one of its two edges (the test is `0 < t <= 1`), which rounding could break.
#[allow(
    clippy::float_cmp,
    reason = "a boundary through the end vertex must give exactly t = 1"
)]
fn crossing(bound: f64, start: f64, end: f64) -> f64 {
    if bound == end {
        return 1.0;
    }
    let t = (bound - start) / (end - start);
    let past_end = (end > start) == (bound > end);
    if past_end && t <= 1.0 {
        1.0_f64.next_up()
    } else if !past_end && t >= 1.0 {
        1.0_f64.next_down()
    } else {
        // `+ 0.0` turns the -0 of a crossing at the start into 0.
        t + 0.0
    }
}

/// The entry parameters, computed only when `tOut2 > 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(
    clippy::struct_field_names,
    reason = "the names are the script's tInX, tInY, tIn1, tIn2"
)]
pub(super) struct Entry {
    pub(super) t_in_x: f64,
    pub(super) t_in_y: f64,
    pub(super) t_in1: f64,
    pub(super) t_in2: f64,
}

/// The decision for an edge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Decision {
    /// `tOut2 <= 0`: the edge lies in the corner region it entered before it started.
    Beyond,
    /// `tOut1 < tIn2`: no visible part; the turning vertex if the edge enters the corner region.
    Passes { turning: Option<DVec2> },
    /// A visible part on the edge: the entering intersection (none when the edge starts inside)
    /// and the leaving point, which is the edge's end when `ends`.
    Visible {
        entering: Option<DVec2>,
        leaving: DVec2,
        ends: bool,
    },
    /// The line meets the window, but not for `0 < t <= 1`.
    Misses,
}

/// One edge worked through: every value of the pseudocode and what it outputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct EdgeAnalysis {
    pub(super) start: DVec2,
    pub(super) end: DVec2,
    pub(super) d: DVec2,
    pub(super) x_in: f64,
    pub(super) x_out: f64,
    pub(super) y_in: f64,
    pub(super) y_out: f64,
    pub(super) t_out_x: f64,
    pub(super) t_out_y: f64,
    pub(super) t_out1: f64,
    pub(super) t_out2: f64,
    pub(super) entry: Option<Entry>,
    pub(super) decision: Decision,
    pub(super) corner: Option<DVec2>,
}

impl EdgeAnalysis {
    /// Follows the pseudocode for the edge from `start` to `end`.
    pub(super) fn new(rect: &Rect, start: DVec2, end: DVec2) -> Self {
        let d = end - start;
        // Direction picks the boundary met first; an edge with dx = 0 right of the window is
        // treated as going right, so that its corners are the window's right ones.
        let (x_in, x_out) = if d.x > 0.0 || (d.x == 0.0 && start.x > rect.xmax) {
            (rect.xmin, rect.xmax)
        } else {
            (rect.xmax, rect.xmin)
        };
        let (y_in, y_out) = if d.y > 0.0 || (d.y == 0.0 && start.y > rect.ymax) {
            (rect.ymin, rect.ymax)
        } else {
            (rect.ymax, rect.ymin)
        };
        let exit = |bound: f64, s: f64, e: f64, min: f64, max: f64| {
            if e - s != 0.0 {
                crossing(bound, s, e)
            } else if (min..=max).contains(&s) {
                f64::INFINITY
            } else {
                f64::NEG_INFINITY
            }
        };
        let t_out_x = exit(x_out, start.x, end.x, rect.xmin, rect.xmax);
        let t_out_y = exit(y_out, start.y, end.y, rect.ymin, rect.ymax);
        let (t_out1, t_out2) = if t_out_x < t_out_y {
            (t_out_x, t_out_y)
        } else {
            (t_out_y, t_out_x)
        };
        let mut analysis = Self {
            start,
            end,
            d,
            x_in,
            x_out,
            y_in,
            y_out,
            t_out_x,
            t_out_y,
            t_out1,
            t_out2,
            entry: None,
            decision: Decision::Beyond,
            corner: None,
        };
        if t_out2 > 0.0 {
            let enter = |bound: f64, s: f64, e: f64| {
                if e - s == 0.0 {
                    f64::NEG_INFINITY
                } else {
                    crossing(bound, s, e)
                }
            };
            let t_in_x = enter(x_in, start.x, end.x);
            let t_in_y = enter(y_in, start.y, end.y);
            let t_in2 = if t_in_x < t_in_y { t_in_y } else { t_in_x };
            let entry = Entry {
                t_in_x,
                t_in_y,
                t_in1: t_in_x.min(t_in_y),
                t_in2,
            };
            analysis.entry = Some(entry);
            analysis.decision = analysis.decide(&entry);
            analysis.corner = (0.0 < t_out2 && t_out2 <= 1.0).then(|| DVec2::new(x_out, y_out));
        }
        analysis
    }

    fn decide(&self, entry: &Entry) -> Decision {
        let Entry {
            t_in_x,
            t_in_y,
            t_in2,
            ..
        } = *entry;
        let (start, d) = (self.start, self.d);
        if self.t_out1 < t_in2 {
            let turning = (0.0 < self.t_out1 && self.t_out1 <= 1.0).then(|| {
                // Out of the x range before entering the y range: the corner on xOut and yIn.
                if t_in_x < t_in_y {
                    DVec2::new(self.x_out, self.y_in)
                } else {
                    DVec2::new(self.x_in, self.y_out)
                }
            });
            Decision::Passes { turning }
        } else if 0.0 < self.t_out1 && t_in2 <= 1.0 {
            let entering = (0.0 < t_in2).then(|| {
                if t_in_x > t_in_y {
                    DVec2::new(self.x_in, start.y + t_in_x * d.y)
                } else {
                    DVec2::new(start.x + t_in_y * d.x, self.y_in)
                }
            });
            let (leaving, ends) = if self.t_out1 < 1.0 {
                let at = if self.t_out_x < self.t_out_y {
                    DVec2::new(self.x_out, start.y + self.t_out_x * d.y)
                } else {
                    DVec2::new(start.x + self.t_out_y * d.x, self.y_out)
                };
                (at, false)
            } else {
                (self.end, true)
            };
            Decision::Visible {
                entering,
                leaving,
                ends,
            }
        } else {
            Decision::Misses
        }
    }

    /// The vertices the decision outputs, in order (the corner comes after them).
    pub(super) fn decided(&self) -> impl Iterator<Item = (DVec2, VertexKind)> {
        let (first, second) = match self.decision {
            Decision::Passes {
                turning: Some(at), ..
            } => (Some((at, VertexKind::Turning)), None),
            Decision::Visible {
                entering,
                leaving,
                ends,
            } => (
                entering.map(|at| (at, VertexKind::Entering)),
                Some((
                    leaving,
                    if ends {
                        VertexKind::End
                    } else {
                        VertexKind::Leaving
                    },
                )),
            ),
            _ => (None, None),
        };
        first.into_iter().chain(second)
    }

    /// Everything the edge outputs, in order.
    pub(super) fn outputs(&self) -> impl Iterator<Item = (DVec2, VertexKind)> {
        self.decided()
            .chain(self.corner.map(|at| (at, VertexKind::Corner)))
    }
}
