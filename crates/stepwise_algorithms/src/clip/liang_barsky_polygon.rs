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

use std::rc::Rc;

use serde_json::{Value, json};
use stepwise_core::{
    AlgorithmSpec, Anchor, DVec2, InputError, Listing, Meta, Milestone, Role, Scene, Shape,
    StepEvent, StepInfo, Stepper, Table, VarValue,
};

use super::{
    AxisMark, PolygonClipInput, Rect, draw_outline, draw_rect, draw_regions, line_across, num,
    parameter_axis, point_text, view_around, windowed_rows,
};

/// The registry entry.
pub struct LiangBarskyPolygon;

const LISTING: Listing = Listing::new(&[
    "for each edge P[i] -> P[i+1]:  dx, dy give the boundaries met first (xIn, yIn) and last (xOut, yOut)",
    "  tOutX, tOutY = t where the line leaves the x and y ranges;  tOut1 = the smaller, tOut2 = the larger",
    "  if tOut2 > 0:  tInX, tInY = t where it enters them;  tIn1 = the smaller, tIn2 = the larger",
    "    if tOut1 < tIn2:   -- no visible part: between them the line crosses a corner region",
    "      if 0 < tOut1 <= 1:  output the turning vertex, that region's window corner",
    "    else if 0 < tOut1 and tIn2 <= 1:   -- a visible part from tIn2 to tOut1",
    "      if 0 < tIn2:  output the entering intersection",
    "      if tOut1 < 1:  output the leaving intersection,  else:  output P[i+1]",
    "    if 0 < tOut2 <= 1:  output the corner (xOut, yOut) of the region entered at tOut2",
    "output list = the clipped polygon",
]);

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
    fn name(self) -> &'static str {
        match self {
            Self::Turning => "turning vertex",
            Self::Entering => "entering",
            Self::Leaving => "leaving",
            Self::End => "end vertex",
            Self::Corner => "corner",
        }
    }

    /// Whether the vertex is a window corner added by the algorithm.
    fn is_corner(self) -> bool {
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

/// A diamond around the window `[-1, 1] x [-1, 1]`: no edge enters the window, each passes a corner
/// region, and the four turning vertices make the window itself the clipped polygon.
pub fn enclosing_example() -> PolygonClipInput {
    PolygonClipInput {
        window: Some([-1.0, -1.0, 1.0, 1.0]),
        clip: None,
        polygon: vec![[0.0, -3.0], [3.0, 0.0], [0.0, 3.0], [-3.0, 0.0]],
    }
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
struct Entry {
    t_in_x: f64,
    t_in_y: f64,
    t_in1: f64,
    t_in2: f64,
}

/// The decision for an edge.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Decision {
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
struct EdgeAnalysis {
    start: DVec2,
    end: DVec2,
    d: DVec2,
    x_in: f64,
    x_out: f64,
    y_in: f64,
    y_out: f64,
    t_out_x: f64,
    t_out_y: f64,
    t_out1: f64,
    t_out2: f64,
    entry: Option<Entry>,
    decision: Decision,
    corner: Option<DVec2>,
}

impl EdgeAnalysis {
    /// Follows the pseudocode for the edge from `start` to `end`.
    fn new(rect: &Rect, start: DVec2, end: DVec2) -> Self {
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
    fn decided(&self) -> impl Iterator<Item = (DVec2, VertexKind)> {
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
    fn outputs(&self) -> impl Iterator<Item = (DVec2, VertexKind)> {
        self.decided()
            .chain(self.corner.map(|at| (at, VertexKind::Corner)))
    }
}

/// A vertex output, with the edge that output it.
#[derive(Debug, Clone, Copy, PartialEq)]
struct OutVertex {
    at: DVec2,
    kind: VertexKind,
    edge: usize,
}

/// The steps of one edge, then the end.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Step {
    Start,
    Direction,
    Exits,
    Entries,
    Decide,
    /// Output the decision's vertex of this index.
    Output(usize),
    Corner,
    Finish,
    Done,
}

#[derive(Debug)]
struct Fixed {
    subject: Vec<DVec2>,
    rect: Rect,
}

/// The state of a Liang-Barsky polygon clipping run.
#[derive(Debug, Clone)]
pub struct LiangBarskyPolygonStepper {
    fixed: Rc<Fixed>,
    /// The edge from vertex `edge` to the next.
    edge: usize,
    current: EdgeAnalysis,
    /// Where the current edge's outputs begin in `output`.
    edge_output: usize,
    output: Vec<OutVertex>,
    next: Step,
    last: Step,
}

impl LiangBarskyPolygonStepper {
    /// A stepper at step 0 for a validated input.
    pub fn new(input: &PolygonClipInput) -> Result<Self, InputError> {
        let rect = input.window_only("Liang-Barsky polygon clipping")?;
        let subject = input.subject()?;
        let current = EdgeAnalysis::new(&rect, subject[0], subject[1 % subject.len()]);
        Ok(Self {
            fixed: Rc::new(Fixed { subject, rect }),
            edge: 0,
            current,
            edge_output: 0,
            output: Vec::new(),
            next: Step::Direction,
            last: Step::Start,
        })
    }

    fn n(&self) -> usize {
        self.fixed.subject.len()
    }

    fn analyse(&self, edge: usize) -> EdgeAnalysis {
        let subject = &self.fixed.subject;
        EdgeAnalysis::new(
            &self.fixed.rect,
            subject[edge],
            subject[(edge + 1) % subject.len()],
        )
    }

    fn edge_name(&self, edge: usize) -> String {
        format!("P{}P{}", edge + 1, (edge + 1) % self.n() + 1)
    }

    /// How far the current edge's values are known: 0 nothing, 1 direction, 2 exits, 3 entries,
    /// 4 decision, 5 corner.
    fn revealed(&self) -> u8 {
        match self.last {
            Step::Start => 0,
            Step::Direction => 1,
            Step::Exits => 2,
            Step::Entries => 3,
            Step::Decide | Step::Output(_) => 4,
            Step::Corner | Step::Finish | Step::Done => 5,
        }
    }

    fn after_edge(&self) -> Step {
        if self.edge + 1 < self.n() {
            Step::Direction
        } else {
            Step::Finish
        }
    }

    /// The last test of an edge: the corner of the region entered at `tOut2`.
    fn corner_step(&mut self, out: &mut Vec<LbItem>, step: Step) -> StepEvent {
        self.next = self.after_edge();
        self.last = step;
        if let Some(at) = self.current.corner {
            self.emit(out, at, VertexKind::Corner);
            StepEvent::new(8, Milestone::Write)
        } else {
            StepEvent::new(8, Milestone::Line)
        }
    }

    fn emit(&mut self, out: &mut Vec<LbItem>, at: DVec2, kind: VertexKind) {
        self.output.push(OutVertex {
            at,
            kind,
            edge: self.edge,
        });
        out.push(LbItem::Vertex { at, kind });
    }
}

impl Stepper for LiangBarskyPolygonStepper {
    type Item = LbItem;

    fn step(&mut self, out: &mut Vec<LbItem>) -> Option<StepEvent> {
        let step = self.next;
        let (line, milestone) = match step {
            Step::Direction => {
                if self.last != Step::Start {
                    self.edge += 1;
                }
                self.current = self.analyse(self.edge);
                self.edge_output = self.output.len();
                self.next = Step::Exits;
                (0, Milestone::Phase)
            }
            Step::Exits => {
                self.next = Step::Entries;
                (1, Milestone::Line)
            }
            Step::Entries => {
                self.next = if self.current.entry.is_some() {
                    Step::Decide
                } else {
                    self.after_edge()
                };
                (2, Milestone::Line)
            }
            Step::Decide => {
                self.next = if self.current.decided().next().is_some() {
                    Step::Output(0)
                } else {
                    Step::Corner
                };
                let line = if matches!(self.current.decision, Decision::Passes { .. }) {
                    3
                } else {
                    5
                };
                (line, Milestone::Line)
            }
            Step::Output(index) => {
                let current = self.current;
                let mut decided = current.decided().skip(index);
                let Some((at, kind)) = decided.next() else {
                    // Not reached (Decide and Output move on when no vertex is left); go on safely.
                    return Some(self.corner_step(out, Step::Corner));
                };
                self.emit(out, at, kind);
                self.next = if decided.next().is_some() {
                    Step::Output(index + 1)
                } else {
                    Step::Corner
                };
                let line = match kind {
                    VertexKind::Turning => 4,
                    VertexKind::Entering => 6,
                    _ => 7,
                };
                (line, Milestone::Write)
            }
            Step::Corner => return Some(self.corner_step(out, step)),
            Step::Finish => {
                out.push(LbItem::Done);
                self.next = Step::Done;
                (9, Milestone::Phase)
            }
            Step::Start | Step::Done => return None,
        };
        self.last = step;
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let a = &self.current;
        let shown = self.revealed();
        let unknown = || VarValue::from("?");
        let value = |level: u8, v: f64| {
            if shown >= level {
                t_value(v)
            } else {
                unknown()
            }
        };
        let entry = |pick: fn(&Entry) -> f64| match a.entry {
            Some(entry) if shown >= 3 => t_value(pick(&entry)),
            None if shown >= 3 => VarValue::from("not needed"),
            _ => unknown(),
        };
        let edge = if shown >= 1 {
            VarValue::from(self.edge_name(self.edge))
        } else {
            unknown()
        };
        StepInfo::new(self.narration())
            .var("edge", edge)
            .var("dx", value(1, a.d.x))
            .var("dy", value(1, a.d.y))
            .var("xIn", value(1, a.x_in))
            .var("xOut", value(1, a.x_out))
            .var("yIn", value(1, a.y_in))
            .var("yOut", value(1, a.y_out))
            .var("tOutX", value(2, a.t_out_x))
            .var("tOutY", value(2, a.t_out_y))
            .var("tOut1", value(2, a.t_out1))
            .var("tOut2", value(2, a.t_out2))
            .var("tInX", entry(|e| e.t_in_x))
            .var("tInY", entry(|e| e.t_in_y))
            .var("tIn1", entry(|e| e.t_in1))
            .var("tIn2", entry(|e| e.t_in2))
            .var("output", self.output.len() as i64)
    }

    fn tables(&self) -> Vec<Table> {
        vec![self.edge_table(), self.output_table()]
    }

    fn scene(&self, _items: &[LbItem]) -> Scene {
        let fixed = &self.fixed;
        let rect = fixed.rect;
        let mut scene = Scene::new(view_around(
            rect.corners()
                .into_iter()
                .chain(fixed.subject.iter().copied()),
        ));
        let area = scene.view;
        let unit = area.size().max_element() * 0.05;
        draw_regions(&mut scene, &rect);
        label_regions(&mut scene, &rect);
        draw_rect(&mut scene, &rect, Role::Ideal);
        draw_outline(&mut scene, &fixed.subject, Role::Candidate, true);
        if fixed.subject.len() <= MAX_LABELS {
            for (index, at) in fixed.subject.iter().enumerate() {
                scene.text(
                    *at + DVec2::new(-unit * 0.5, unit * 0.5),
                    format!("P{}", index + 1),
                    Anchor::Right,
                    Role::Label,
                );
            }
        }
        let points: Vec<DVec2> = self.output.iter().map(|v| v.at).collect();
        let finished = self.last == Step::Finish;
        if finished && !points.is_empty() {
            scene.push(Shape::Polygon {
                points: points.clone(),
                role: Role::Chosen,
            });
        } else {
            for pair in points.windows(2) {
                scene.segment(pair[0], pair[1], Role::Chosen);
            }
        }
        for (index, vertex) in self.output.iter().enumerate() {
            let role = if vertex.kind.is_corner() {
                Role::Midpoint
            } else {
                Role::Set
            };
            let label = if self.output.len() > MAX_LABELS {
                String::new()
            } else if vertex.kind.is_corner() {
                format!("Q{} {}", index + 1, vertex.kind.name())
            } else {
                format!("Q{}", index + 1)
            };
            scene.point(vertex.at, label, role);
        }
        if !finished && self.revealed() >= 1 {
            self.draw_edge(&mut scene, area);
        }
        scene
    }

    fn state_bytes(&self) -> usize {
        size_of::<Self>() + self.output.capacity() * size_of::<OutVertex>()
    }
}

/// Labels would cover a polygon with more vertices than this.
const MAX_LABELS: usize = 40;

/// A parameter as the variables show it: infinities spelt out.
fn t_value(t: f64) -> VarValue {
    if t == f64::INFINITY {
        VarValue::from("+inf")
    } else if t == f64::NEG_INFINITY {
        VarValue::from("-inf")
    } else {
        VarValue::Real(t)
    }
}

fn t_text(t: f64) -> String {
    t_value(t).to_string()
}

/// How the direction along one axis picks the boundaries met first and last.
fn direction_text(axis: &str, d: f64, beyond: bool, first: f64, last: f64) -> String {
    let how = if d > 0.0 {
        format!("d{axis} = {} > 0", num(d))
    } else if d < 0.0 {
        format!("d{axis} = {} < 0", num(d))
    } else {
        let side = if axis == "x" { "right of" } else { "above" };
        if beyond {
            format!("d{axis} = 0 {side} the window, taken as increasing")
        } else {
            format!("d{axis} = 0, not {side} the window, taken as decreasing")
        }
    };
    format!(
        "{how}: {axis}In = {}, {axis}Out = {}",
        num(first),
        num(last)
    )
}

/// How an exit parameter came about, with the special values of `d = 0`.
fn exit_text(axis: &str, d: f64, t: f64) -> String {
    let upper = axis.to_uppercase();
    if d != 0.0 {
        format!("tOut{upper} = {}", t_text(t))
    } else if t > 0.0 {
        format!("tOut{upper} = +inf (d{axis} = 0 inside the {axis} range: never leaves it)")
    } else {
        format!("tOut{upper} = -inf (d{axis} = 0 outside the {axis} range: left it already)")
    }
}

/// Names the nine regions by how many of the window's inside half-planes hold them.
fn label_regions(scene: &mut Scene, rect: &Rect) {
    let view = scene.view;
    let columns = [
        (view.min.x, rect.xmin, 1),
        (rect.xmin, rect.xmax, 2),
        (rect.xmax, view.max.x, 1),
    ];
    let rows = [
        (view.min.y, rect.ymin, 1),
        (rect.ymin, rect.ymax, 2),
        (rect.ymax, view.max.y, 1),
    ];
    for (x0, x1, inside_x) in columns {
        for (y0, y1, inside_y) in rows {
            if x1 > x0 && y1 > y0 {
                let at = DVec2::new((x0 + x1) * 0.5, (y0 + y1) * 0.5);
                let text = format!("inside {}", inside_x + inside_y);
                scene.text(at, text, Anchor::Center, Role::Grid);
            }
        }
    }
}

impl LiangBarskyPolygonStepper {
    /// The current edge, its line with the entry and exit points, and the parameter axis.
    fn draw_edge(&self, scene: &mut Scene, area: stepwise_core::WorldRect) {
        let a = &self.current;
        let shown = self.revealed();
        if let Some((from, to)) = line_across(scene.view, a.start, a.end) {
            scene.dashed(from, to, Role::Guide);
        }
        if a.start == a.end {
            scene.point(a.start, "", Role::Current);
        } else {
            scene.push(Shape::Arrow {
                from: a.start,
                to: a.end,
                role: Role::Current,
            });
        }
        let at = |t: f64| a.start + a.d * t;
        let mut on_line = Vec::new();
        let mut marks = Vec::new();
        if shown >= 2 {
            on_line.extend([
                (a.t_out_x, "tOutX", Role::Negative),
                (a.t_out_y, "tOutY", Role::Negative),
            ]);
            marks.extend([
                (a.t_out1, "tOut1", Role::Negative),
                (a.t_out2, "tOut2", Role::Negative),
            ]);
        }
        if let Some(entry) = a.entry.filter(|_| shown >= 3) {
            on_line.extend([
                (entry.t_in_x, "tInX", Role::Positive),
                (entry.t_in_y, "tInY", Role::Positive),
            ]);
            marks.extend([
                (entry.t_in1, "tIn1", Role::Positive),
                (entry.t_in2, "tIn2", Role::Positive),
            ]);
        }
        let view = scene.view;
        for (t, label, role) in on_line {
            let p = at(t);
            let visible = t.is_finite()
                && (view.min.x..=view.max.x).contains(&p.x)
                && (view.min.y..=view.max.y).contains(&p.y);
            if visible {
                scene.point(p, label, role);
            }
        }
        let interval = match (a.decision, a.entry) {
            (Decision::Visible { .. }, Some(entry)) if shown >= 4 => {
                Some((entry.t_in2.max(0.0), a.t_out1.min(1.0)))
            }
            _ => None,
        };
        if !marks.is_empty() {
            let marks: Vec<AxisMark> = marks
                .into_iter()
                .map(|(t, label, role)| AxisMark {
                    t,
                    label: label.to_owned(),
                    role,
                })
                .collect();
            parameter_axis(scene, area, &marks, interval);
        }
    }

    #[allow(
        clippy::too_many_lines,
        reason = "one arm per step of the pseudocode reads best as one match"
    )]
    fn narration(&self) -> String {
        let a = &self.current;
        let name = self.edge_name(self.edge);
        match self.last {
            Step::Start => format!(
                "Ready: clip the {} edges of the polygon against the window, one edge at a time.",
                self.n()
            ),
            Step::Direction => {
                let rect = &self.fixed.rect;
                format!(
                    "Edge {name} from {} to {}: {}; {}.",
                    point_text(a.start),
                    point_text(a.end),
                    direction_text("x", a.d.x, a.start.x > rect.xmax, a.x_in, a.x_out),
                    direction_text("y", a.d.y, a.start.y > rect.ymax, a.y_in, a.y_out)
                )
            }
            Step::Exits => format!(
                "Exits: {}, {}; tOut1 = {}, tOut2 = {}.",
                exit_text("x", a.d.x, a.t_out_x),
                exit_text("y", a.d.y, a.t_out_y),
                t_text(a.t_out1),
                t_text(a.t_out2)
            ),
            Step::Entries => match a.entry {
                Some(e) => format!(
                    "tOut2 = {} > 0, so the entries are needed: tInX = {}, tInY = {}; tIn1 = {}, \
                     tIn2 = {}.",
                    t_text(a.t_out2),
                    t_text(e.t_in_x),
                    t_text(e.t_in_y),
                    t_text(e.t_in1),
                    t_text(e.t_in2)
                ),
                None => format!(
                    "tOut2 = {} <= 0: the edge lies wholly in the corner region it entered before \
                     it started; nothing to output.",
                    t_text(a.t_out2)
                ),
            },
            Step::Decide => {
                let t_in2 = a.entry.map_or(f64::NAN, |e| e.t_in2);
                match a.decision {
                    Decision::Passes { .. } if a.t_out1 == f64::NEG_INFINITY => format!(
                        "tOut1 = -inf < tIn2 = {}: the line runs outside one of the window's \
                         ranges all along, so it has no visible part and passes no corner region \
                         between leaving and entering.",
                        t_text(t_in2)
                    ),
                    Decision::Passes { turning } => {
                        let then = if turning.is_some() {
                            "0 < tOut1 <= 1: the edge enters that region, so its corner is output"
                        } else {
                            "tOut1 is not in (0, 1]: this edge does not enter that region"
                        };
                        format!(
                            "tOut1 = {} < tIn2 = {}: no visible part; the line crosses a corner \
                             region between them. {then}.",
                            t_text(a.t_out1),
                            t_text(t_in2)
                        )
                    }
                    Decision::Visible { .. } => format!(
                        "tIn2 = {} <= tOut1 = {}, 0 < tOut1 and tIn2 <= 1: the edge has a visible \
                         part.",
                        t_text(t_in2),
                        t_text(a.t_out1)
                    ),
                    Decision::Misses | Decision::Beyond => format!(
                        "tIn2 = {} <= tOut1 = {}: the line meets the window, but not between t = 0 \
                         and t = 1 of this edge.",
                        t_text(t_in2),
                        t_text(a.t_out1)
                    ),
                }
            }
            Step::Output(_) => {
                let vertex = self.output.last().copied();
                let (at, kind) = vertex.map_or((a.end, VertexKind::End), |v| (v.at, v.kind));
                let why = match kind {
                    VertexKind::Turning => "the turning vertex (window corner)".to_owned(),
                    VertexKind::Entering => format!(
                        "the entering intersection, at t = tIn2 = {}",
                        t_text(a.entry.map_or(f64::NAN, |e| e.t_in2))
                    ),
                    VertexKind::Leaving => {
                        format!(
                            "the leaving intersection, at t = tOut1 = {}",
                            t_text(a.t_out1)
                        )
                    }
                    _ => format!(
                        "the edge's end P{}: tOut1 = {} >= 1, it is still inside there",
                        (self.edge + 1) % self.n() + 1,
                        t_text(a.t_out1)
                    ),
                };
                format!("Output Q{} = {}: {why}.", self.output.len(), point_text(at))
            }
            Step::Corner => match a.corner {
                Some(at) => format!(
                    "0 < tOut2 = {} <= 1: the edge enters the corner region beyond the window; \
                     output its corner Q{} = {}.",
                    t_text(a.t_out2),
                    self.output.len(),
                    point_text(at)
                ),
                None => format!(
                    "tOut2 = {} is not in (0, 1]: no corner region entered at tOut2 on this edge.",
                    t_text(a.t_out2)
                ),
            },
            Step::Finish | Step::Done => format!(
                "Done: the {} vertices output are the clipped polygon.",
                self.output.len()
            ),
        }
    }

    fn edge_table(&self) -> Table {
        let shown = self.revealed();
        let rows_known = if shown == 0 { 0 } else { self.edge + 1 };
        let highlight = (shown > 0 && self.last != Step::Finish).then_some(self.edge);
        let (rows, highlight) = windowed_rows(rows_known, highlight, 6, |edge| {
            let (analysis, level, outputs): (EdgeAnalysis, u8, Vec<String>) = if edge == self.edge {
                let outputs = self.output[self.edge_output..]
                    .iter()
                    .map(|v| output_text(v.at, v.kind))
                    .collect();
                (self.current, shown, outputs)
            } else {
                let analysis = self.analyse(edge);
                let outputs = analysis
                    .outputs()
                    .map(|(at, kind)| output_text(at, kind))
                    .collect();
                (analysis, 5, outputs)
            };
            let entry = analysis.entry;
            let done = level == 5 || (level >= 3 && entry.is_none());
            let t = |need: u8, v: Option<f64>| match v {
                Some(v) if level >= need => t_text(v),
                None if level >= need => "-".to_owned(),
                _ => String::new(),
            };
            let output = if outputs.is_empty() && done {
                "-".to_owned()
            } else {
                outputs.join("; ")
            };
            vec![
                self.edge_name(edge),
                t(3, entry.map(|e| e.t_in1)),
                t(3, entry.map(|e| e.t_in2)),
                t(2, Some(analysis.t_out1)),
                t(2, Some(analysis.t_out2)),
                output,
            ]
        });
        Table {
            title: "Edges".to_owned(),
            columns: vec!["edge", "tIn1", "tIn2", "tOut1", "tOut2", "output"],
            rows,
            highlight,
        }
    }

    fn output_table(&self) -> Table {
        let appended = matches!(self.last, Step::Output(_))
            || self.last == Step::Corner && self.current.corner.is_some();
        let highlight = (appended && !self.output.is_empty()).then(|| self.output.len() - 1);
        let (rows, highlight) = windowed_rows(self.output.len(), highlight, 3, |i| {
            let v = self.output[i];
            let kind = match v.kind {
                VertexKind::Entering | VertexKind::Leaving => {
                    format!("{} on {}", v.kind.name(), self.edge_name(v.edge))
                }
                VertexKind::End => format!("end vertex P{}", (v.edge + 1) % self.n() + 1),
                VertexKind::Turning | VertexKind::Corner => v.kind.name().to_owned(),
            };
            vec![format!("Q{}", i + 1), point_text(v.at), kind]
        });
        Table {
            title: "Output list".to_owned(),
            columns: vec!["", "vertex", "kind"],
            rows,
            highlight,
        }
    }
}

fn output_text(at: DVec2, kind: VertexKind) -> String {
    format!("{} {}", kind.name(), point_text(at))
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
        LISTING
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
