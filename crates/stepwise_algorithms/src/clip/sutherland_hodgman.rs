//! Sutherland-Hodgman polygon clipping (script 5.3.2): the subject polygon, of any shape, is clipped
//! against one edge of a convex clip polygon at a time, and each stage's output list `Q` is the next
//! stage's input.
//!
//! Clip edges run counter-clockwise, so the clip region lies to the left of each directed edge
//! `A -> B`. The visibility test is the script's: the z component of `(X - A) x (B - A)`, positive to
//! the right of `A -> B`, zero on its line, negative to the left; a vertex is inside when `z <= 0`,
//! so points on the clip edge count as inside. A window is clipped in the order of the script's
//! worked example: left, top, right, bottom edge.
//!
//! Within a stage the steps follow the script's flowchart: the first vertex `F` goes to `Q` if it is
//! inside; then every edge `S -> P` of the input falls into one of four cases (in-in: append `P`;
//! in-out: append the intersection `I`; out-out: nothing; out-in: append `I`, then `P`), and the
//! closing edge from the last vertex back to `F` appends its intersection if it crosses. Repeated
//! vertices and edges running along the clip boundary are part of the result and are kept.

use std::fmt::Write as _;
use std::rc::Rc;

use serde_json::{Value, json};
use stepwise_core::{
    AlgorithmSpec, Anchor, DVec2, InputError, Listing, Meta, Milestone, Role, Scene, Shape,
    StepEvent, StepInfo, Stepper, Table, VarValue,
};

use super::{
    PolygonClipInput, draw_outline, line_across, num, point_text, view_around, windowed_rows,
};

/// The registry entry.
pub struct SutherlandHodgman;

/// The most clip edges accepted: each is a stage of the run and a column of the table of stages.
pub const MAX_CLIP_EDGES: usize = 64;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// A clip edge's stage begins.
        Begin => "for each clip edge A -> B:  input = Q (at first the subject);  Q = empty list",
        /// The first input vertex.
        First => "  F = first input vertex;  if z(F) <= 0: append F to Q   -- z(X) = ((X - A) x (B - A)).z",
        /// The loop over the further vertices.
        #[allow(dead_code, reason = "each pass is the step of its case")]
        Further => "  for each further input vertex P, with S the vertex before it:",
        /// Both inside.
        InIn => "    S inside, P inside:  append P",
        /// Leaving.
        InOut => "    S inside, P outside:  append I = intersection of SP with the clip line",
        /// Both outside.
        OutOut => "    S outside, P outside:  append nothing",
        /// Entering.
        OutIn => "    S outside, P inside:  append I, then P",
        /// The closing edge.
        Closing => "  closing edge S -> F:  append I if it crosses   -- script: as any edge, F twice",
        /// The clipped polygon.
        Result => "clipped polygon = Q",
    }
}

/// What Sutherland-Hodgman writes: the vertices appended to each stage's `Q`, then the end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShItem {
    /// A vertex appended to `Q` in stage `stage` (0 = the first clip edge).
    Vertex {
        /// The stage.
        stage: usize,
        /// The vertex.
        at: DVec2,
    },
    /// The run has ended: the `Q` of stage `stage` is the clipped polygon.
    Result {
        /// The last stage run (earlier than the last clip edge when a stage left `Q` empty).
        stage: usize,
    },
}

/// The worked example of the script (5.3.2): a concave nine-vertex polygon clipped against the
/// square `[-1, 1] x [-1, 1]`. The script lists `P3 = (-2, -2)`, but its own columns need
/// `P3 = (-2, 2)` (see `docs/errata.md`); this preset uses `(-2, 2)`.
pub fn script_example() -> PolygonClipInput {
    PolygonClipInput {
        window: Some([-1.0, -1.0, 1.0, 1.0]),
        clip: None,
        polygon: vec![
            [0.5, -1.5],
            [-2.0, -1.5],
            [-2.0, 2.0],
            [1.5, 2.0],
            [1.5, 0.0],
            [0.5, 0.0],
            [0.5, 1.5],
            [-1.5, 1.5],
            [-1.5, 0.5],
        ],
    }
}

/// A concave arrow clipped against a convex hexagon: a clip polygon that is not a window.
pub fn hexagon_example() -> PolygonClipInput {
    PolygonClipInput {
        window: None,
        clip: Some(vec![
            [-2.0, -3.0],
            [2.0, -3.0],
            [4.0, 0.0],
            [2.0, 3.0],
            [-2.0, 3.0],
            [-4.0, 0.0],
        ]),
        polygon: vec![
            [-5.0, -1.0],
            [1.0, -1.0],
            [1.0, -4.0],
            [6.0, 1.0],
            [1.0, 5.0],
            [1.0, 2.0],
            [-5.0, 2.0],
        ],
    }
}

/// One clip edge, directed so that the clip region lies to its left.
#[derive(Debug, Clone)]
struct ClipEdge {
    /// `left edge`, `top edge`, ... for a window; `edge 1`, ... for a clip polygon.
    name: &'static str,
    /// Heading of its column in the table of stages.
    header: &'static str,
    a: DVec2,
    b: DVec2,
}

impl ClipEdge {
    /// The script's visibility test: the z component of `(X - A) x (B - A)`.
    fn side(&self, x: DVec2) -> f64 {
        (x.x - self.a.x) * (self.b.y - self.a.y) - (x.y - self.a.y) * (self.b.x - self.a.x)
    }

    /// Where `S -> P` crosses the clip line, given their sides of opposite signs (one may be 0).
    #[allow(clippy::float_cmp, reason = "exactly axis-parallel edges are snapped")]
    fn intersection(&self, s: DVec2, p: DVec2, zs: f64, zp: f64) -> DVec2 {
        let t = zs / (zs - zp);
        let mut at = s + (p - s) * t;
        // On an axis-parallel clip edge one coordinate is known exactly; rounding must not move the
        // vertex off the edge.
        if self.a.x == self.b.x {
            at.x = self.a.x;
        }
        if self.a.y == self.b.y {
            at.y = self.a.y;
        }
        at
    }
}

/// Numbered names for the edges of a clip polygon and the headings of their stages.
macro_rules! numbered {
    ($prefix:literal; $($n:literal)*) => { [$(concat!($prefix, $n)),*] };
}

const EDGE_NAMES: [&str; MAX_CLIP_EDGES] = numbered!("edge "; 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15
    16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47
    48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64);
const AFTER_EDGE: [&str; MAX_CLIP_EDGES] = numbered!("after edge "; 1 2 3 4 5 6 7 8 9 10 11 12 13
    14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45
    46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64);

/// Which side of the clip line `S` and `P` lie on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Case {
    InIn,
    InOut,
    OutOut,
    OutIn,
}

impl Case {
    fn of(zs: f64, zp: f64) -> Self {
        match (zs <= 0.0, zp <= 0.0) {
            (true, true) => Self::InIn,
            (true, false) => Self::InOut,
            (false, false) => Self::OutOut,
            (false, true) => Self::OutIn,
        }
    }

    fn name(self) -> &'static str {
        match self {
            Self::InIn => "in-in",
            Self::InOut => "in-out",
            Self::OutOut => "out-out",
            Self::OutIn => "out-in",
        }
    }

    fn line(self) -> Line {
        match self {
            Self::InIn => Line::InIn,
            Self::InOut => Line::InOut,
            Self::OutOut => Line::OutOut,
            Self::OutIn => Line::OutIn,
        }
    }
}

/// Where a vertex of `Q` came from (indices into the stage's input).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Origin {
    Vertex(usize),
    Intersection { from: usize, to: usize },
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct QVertex {
    at: DVec2,
    origin: Origin,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Begin,
    First,
    /// The edge ending at this input vertex.
    Pair(usize),
    Closing,
    Finish,
    Done,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Last {
    Nothing,
    Began,
    First {
        z: f64,
    },
    /// The edge from input vertex `p - 1` (or the last, for the closing edge) to `p`.
    Edge {
        s: usize,
        p: usize,
        zs: f64,
        zp: f64,
        case: Case,
        closing: bool,
        intersection: Option<DVec2>,
    },
    Finished,
}

#[derive(Debug)]
struct Fixed {
    subject: Rc<Vec<DVec2>>,
    clip: Vec<DVec2>,
    edges: Vec<ClipEdge>,
    window: bool,
}

/// The state of a Sutherland-Hodgman run.
#[derive(Debug, Clone)]
pub struct SutherlandHodgmanStepper {
    fixed: Rc<Fixed>,
    /// `Q` after each completed stage.
    stages: Vec<Rc<Vec<DVec2>>>,
    /// The stage running (the index of its clip edge).
    stage: usize,
    /// The stage's input: the subject, or the previous stage's `Q`.
    input: Rc<Vec<DVec2>>,
    q: Vec<QVertex>,
    next: Next,
    last: Last,
}

impl SutherlandHodgmanStepper {
    /// A stepper at step 0 for a validated input.
    pub fn new(input: &PolygonClipInput) -> Result<Self, InputError> {
        let subject = Rc::new(input.subject()?);
        let clip = input.convex()?;
        let window = input.window.is_some();
        let edges: Vec<ClipEdge> = if window {
            // The script's order; each edge directed counter-clockwise (inside to the left).
            let [lower_left, lower_right, upper_right, upper_left] = clip.vertices[..] else {
                return Err(InputError::field("window", "is not a rectangle"));
            };
            [
                ("left edge", "after left", upper_left, lower_left),
                ("top edge", "after top", upper_right, upper_left),
                ("right edge", "after right", lower_right, upper_right),
                ("bottom edge", "after bottom", lower_left, lower_right),
            ]
            .into_iter()
            .map(|(name, header, a, b)| ClipEdge { name, header, a, b })
            .collect()
        } else {
            if clip.vertices.len() > MAX_CLIP_EDGES {
                return Err(InputError::field(
                    "clip",
                    format!(
                        "{} vertices is more than the {MAX_CLIP_EDGES} clip edges shown here",
                        clip.vertices.len()
                    ),
                ));
            }
            clip.edges()
                .enumerate()
                .map(|(i, (a, b))| ClipEdge {
                    name: EDGE_NAMES[i],
                    header: AFTER_EDGE[i],
                    a,
                    b,
                })
                .collect()
        };
        Ok(Self {
            fixed: Rc::new(Fixed {
                subject: Rc::clone(&subject),
                clip: clip.vertices,
                edges,
                window,
            }),
            stages: Vec::new(),
            stage: 0,
            input: subject,
            q: Vec::new(),
            next: Next::Begin,
            last: Last::Nothing,
        })
    }

    fn edge(&self) -> &ClipEdge {
        &self.fixed.edges[self.stage]
    }

    fn append(&mut self, out: &mut Vec<ShItem>, at: DVec2, origin: Origin) {
        self.q.push(QVertex { at, origin });
        out.push(ShItem::Vertex {
            stage: self.stage,
            at,
        });
    }

    /// Classifies the edge from input vertex `s` to `p` and appends what its case says. The closing
    /// edge never appends `P = F`: it is already first in `Q`. Returns the case.
    fn edge_step(&mut self, out: &mut Vec<ShItem>, s: usize, p: usize, closing: bool) -> Case {
        let (sv, pv) = (self.input[s], self.input[p]);
        let edge = self.edge();
        let (zs, zp) = (edge.side(sv), edge.side(pv));
        let case = Case::of(zs, zp);
        let intersection =
            matches!(case, Case::InOut | Case::OutIn).then(|| edge.intersection(sv, pv, zs, zp));
        if let Some(at) = intersection {
            self.append(out, at, Origin::Intersection { from: s, to: p });
        }
        if !closing && matches!(case, Case::InIn | Case::OutIn) {
            self.append(out, pv, Origin::Vertex(p));
        }
        self.last = Last::Edge {
            s,
            p,
            zs,
            zp,
            case,
            closing,
            intersection,
        };
        case
    }

    /// The stage's output so far, as points.
    fn q_points(&self) -> Vec<DVec2> {
        self.q.iter().map(|v| v.at).collect()
    }

    /// Whether the last step completed the current stage.
    fn stage_complete(&self) -> bool {
        matches!(self.last, Last::Edge { closing: true, .. }) || self.next == Next::Done
    }

    /// How many input vertices of the stage have had their side computed.
    fn tested(&self) -> usize {
        match self.last {
            Last::Nothing | Last::Began => 0,
            Last::First { .. } => 1,
            Last::Edge { p, closing, .. } => {
                if closing {
                    self.input.len()
                } else {
                    p + 1
                }
            }
            Last::Finished => self.input.len(),
        }
    }
}

impl Stepper for SutherlandHodgmanStepper {
    type Item = ShItem;

    fn step(&mut self, out: &mut Vec<ShItem>) -> Option<StepEvent> {
        let (line, milestone) = match self.next {
            Next::Begin => {
                self.stage = self.stages.len();
                self.input = self
                    .stages
                    .last()
                    .map_or_else(|| Rc::clone(&self.fixed.subject), Rc::clone);
                self.q.clear();
                self.next = Next::First;
                self.last = Last::Began;
                (Line::Begin, Milestone::Phase)
            }
            Next::First => {
                let first = self.input[0];
                let z = self.edge().side(first);
                let written = z <= 0.0;
                if written {
                    self.append(out, first, Origin::Vertex(0));
                }
                self.next = if self.input.len() > 1 {
                    Next::Pair(1)
                } else {
                    Next::Closing
                };
                self.last = Last::First { z };
                (Line::First, write_level(written))
            }
            Next::Pair(p) => {
                let before = self.q.len();
                let case = self.edge_step(out, p - 1, p, false);
                self.next = if p + 1 < self.input.len() {
                    Next::Pair(p + 1)
                } else {
                    Next::Closing
                };
                (case.line(), write_level(self.q.len() > before))
            }
            Next::Closing => {
                let before = self.q.len();
                self.edge_step(out, self.input.len() - 1, 0, true);
                self.stages.push(Rc::new(self.q_points()));
                let last_edge = self.stage + 1 == self.fixed.edges.len();
                self.next = if last_edge || self.q.is_empty() {
                    Next::Finish
                } else {
                    Next::Begin
                };
                (Line::Closing, write_level(self.q.len() > before))
            }
            Next::Finish => {
                out.push(ShItem::Result { stage: self.stage });
                self.next = Next::Done;
                self.last = Last::Finished;
                (Line::Result, Milestone::Phase)
            }
            Next::Done => return None,
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let edge = self.edge();
        let count = self.fixed.edges.len();
        let dash = || VarValue::from("-");
        let (s, p, zs, zp, case) = match self.last {
            Last::First { z } => (
                dash(),
                VarValue::from(format!("F = P1 {}", point_text(self.input[0]))),
                dash(),
                VarValue::Real(z),
                dash(),
            ),
            Last::Edge {
                s, p, zs, zp, case, ..
            } => (
                VarValue::from(vertex_text(&self.input, s)),
                VarValue::from(vertex_text(&self.input, p)),
                VarValue::Real(zs),
                VarValue::Real(zp),
                VarValue::from(case.name()),
            ),
            Last::Nothing | Last::Began | Last::Finished => {
                (dash(), dash(), dash(), dash(), dash())
            }
        };
        StepInfo::new(self.narration())
            .var("stage", format!("{} of {count}", self.stage + 1))
            .var(
                "edge",
                format!(
                    "{}: {} -> {}",
                    edge.name,
                    point_text(edge.a),
                    point_text(edge.b)
                ),
            )
            .var("S", s)
            .var("P", p)
            .var("z(S)", zs)
            .var("z(P)", zp)
            .var("case", case)
            .var("|Q|", self.q.len() as i64)
    }

    fn tables(&self) -> Vec<Table> {
        vec![self.input_table(), self.q_table(), self.stages_table()]
    }

    fn scene(&self, _items: &[ShItem]) -> Scene {
        let fixed = &self.fixed;
        let mut scene = Scene::new(view_around(
            fixed.clip.iter().chain(fixed.subject.iter()).copied(),
        ));
        let unit = scene.view.size().max_element() * 0.05;
        draw_outline(&mut scene, &fixed.clip, Role::Ideal, false);
        draw_outline(&mut scene, &fixed.subject, Role::Grid, true);
        if self.next == Next::Done {
            let result = self.q_points();
            if !result.is_empty() {
                scene.push(Shape::Polygon {
                    points: result.clone(),
                    role: Role::Chosen,
                });
            }
            label_q(&mut scene, &result, unit);
            return scene;
        }
        if self.last != Last::Nothing {
            draw_outline(&mut scene, &self.input, Role::Candidate, false);
        }
        self.draw_clip_edge(&mut scene, unit);
        let q = self.q_points();
        if self.stage_complete() && !q.is_empty() {
            scene.push(Shape::Polygon {
                points: q.clone(),
                role: Role::Chosen,
            });
        } else {
            for pair in q.windows(2) {
                scene.segment(pair[0], pair[1], Role::Chosen);
            }
        }
        label_q(&mut scene, &q, unit);
        match self.last {
            Last::First { .. } => scene.point(self.input[0], "F", Role::Current),
            Last::Edge {
                s,
                p,
                closing,
                intersection,
                ..
            } => {
                let (sv, pv) = (self.input[s], self.input[p]);
                if sv != pv {
                    scene.push(Shape::Arrow {
                        from: sv,
                        to: pv,
                        role: Role::Current,
                    });
                }
                scene.point(sv, "S", Role::Current);
                scene.point(pv, if closing { "P = F" } else { "P" }, Role::Current);
                if let Some(at) = intersection {
                    scene.point(at, "I", Role::Midpoint);
                }
            }
            Last::Nothing | Last::Began | Last::Finished => {}
        }
        scene
    }

    fn state_bytes(&self) -> usize {
        size_of::<Self>()
            + self.q.capacity() * size_of::<QVertex>()
            + self.stages.capacity() * size_of::<Rc<Vec<DVec2>>>()
    }
}

fn write_level(written: bool) -> Milestone {
    if written {
        Milestone::Write
    } else {
        Milestone::Line
    }
}

/// `P3 (x, y)`: an input vertex by its 1-based name.
fn vertex_text(input: &[DVec2], index: usize) -> String {
    format!("P{} {}", index + 1, point_text(input[index]))
}

/// How a side value reads, e.g. `z(S) = -3 (inside)`.
fn side_text(name: &str, z: f64) -> String {
    let verdict = if z < 0.0 {
        "inside"
    } else if z == 0.0 {
        "on the clip line, inside"
    } else {
        "outside"
    };
    format!("z({name}) = {} ({verdict})", num(z))
}

/// Numbers the vertices of `Q` in the picture (small lists only: labels would cover a large one).
fn label_q(scene: &mut Scene, q: &[DVec2], unit: f64) {
    const MAX_LABELS: usize = 40;
    for (index, at) in q.iter().enumerate() {
        scene.point(*at, "", Role::Set);
        if q.len() <= MAX_LABELS {
            scene.text(
                *at + DVec2::new(unit * 0.5, unit * 0.5),
                format!("Q{}", index + 1),
                Anchor::Left,
                Role::Label,
            );
        }
    }
}

impl SutherlandHodgmanStepper {
    fn narration(&self) -> String {
        let edge = self.edge();
        match self.last {
            Last::Nothing => format!(
                "Ready: clip the {} subject vertices against {} edges, one stage per edge.",
                self.fixed.subject.len(),
                self.fixed.edges.len()
            ),
            Last::Began => format!(
                "Stage {}: clip the {} input vertices against the {} {} -> {}; inside is to its left. \
                 Q starts empty.",
                self.stage + 1,
                self.input.len(),
                edge.name,
                point_text(edge.a),
                point_text(edge.b)
            ),
            Last::First { z } => {
                let verdict = if z <= 0.0 {
                    "append F to Q"
                } else {
                    "not appended"
                };
                format!(
                    "First vertex F = P1 {}: {}, {verdict}.",
                    point_text(self.input[0]),
                    side_text("F", z)
                )
            }
            Last::Edge {
                s,
                p,
                zs,
                zp,
                case,
                closing,
                intersection,
            } => {
                let at = intersection.map_or_else(String::new, point_text);
                let action = match (case, closing) {
                    (Case::InIn, false) => format!("both inside: append P{}", p + 1),
                    (Case::InIn, true) => "both inside: nothing to append, F is first in Q".into(),
                    (Case::InOut, _) => format!("the edge leaves: append I = {at}"),
                    (Case::OutOut, _) => "both outside: append nothing".into(),
                    (Case::OutIn, false) => {
                        format!("the edge enters: append I = {at}, then P{}", p + 1)
                    }
                    (Case::OutIn, true) => {
                        format!("the edge enters: append I = {at} (F is first in Q)")
                    }
                };
                // The four cases append a vertex on the clip line twice: as S and then as I = S
                // (in-out), or as I = P and then as P (out-in; for the closing edge P = F is first
                // in Q). That is the script's rule, kept on purpose; see docs/errata.md.
                let again = match case {
                    Case::InOut if zs == 0.0 => {
                        " (S is on the clip line: emitted again, a zero-length edge)"
                    }
                    Case::OutIn if zp == 0.0 && closing => {
                        " (F is on the clip line: emitted again, a zero-length edge)"
                    }
                    Case::OutIn if zp == 0.0 => {
                        " (P is on the clip line: emitted twice, a zero-length edge)"
                    }
                    _ => "",
                };
                let which = if closing { "Closing edge" } else { "Edge" };
                let mut text = format!(
                    "{which} S = P{} -> P = P{}: {}, {}; {action}{again}.",
                    s + 1,
                    p + 1,
                    side_text("S", zs),
                    side_text("P", zp)
                );
                if closing {
                    let _ = write!(
                        text,
                        " Stage {} done: Q has {} vertices.",
                        self.stage + 1,
                        self.q.len()
                    );
                }
                text
            }
            Last::Finished if self.stage + 1 < self.fixed.edges.len() => format!(
                "Q is empty after the {}: the subject lies outside it, so the clipped polygon is \
                 empty and the remaining edges are skipped.",
                edge.name
            ),
            Last::Finished => format!(
                "Done: Q after the last edge is the clipped polygon, {} vertices.",
                self.q.len()
            ),
        }
    }

    /// The clip edge extended across the picture, with its inside side marked.
    fn draw_clip_edge(&self, scene: &mut Scene, unit: f64) {
        let edge = self.edge();
        if let Some((from, to)) = line_across(scene.view, edge.a, edge.b) {
            scene.dashed(from, to, Role::Guide);
        }
        scene.segment(edge.a, edge.b, Role::Current);
        let direction = (edge.b - edge.a).normalize_or_zero();
        let normal = direction.perp();
        let middle = (edge.a + edge.b) * 0.5;
        scene.push(Shape::Arrow {
            from: middle,
            to: middle + normal * unit * 1.5,
            role: Role::Positive,
        });
        scene.text(
            middle + normal * unit * 2.3,
            "inside",
            Anchor::Center,
            Role::Positive,
        );
        scene.text(
            middle - normal * unit * 1.0,
            edge.name,
            Anchor::Center,
            Role::Current,
        );
    }

    fn input_table(&self) -> Table {
        let tested = self.tested();
        let highlight = match self.last {
            Last::First { .. } => Some(0),
            Last::Edge { p, .. } => Some(p),
            _ => None,
        };
        let edge = self.edge();
        let (rows, highlight) = windowed_rows(self.input.len(), highlight, 4, |i| {
            let v = self.input[i];
            let (z, side) = if i < tested {
                let z = edge.side(v);
                (num(z), if z <= 0.0 { "in" } else { "out" })
            } else {
                (String::new(), "")
            };
            vec![format!("P{}", i + 1), point_text(v), z, side.to_owned()]
        });
        Table {
            title: format!("Input of stage {} ({})", self.stage + 1, edge.name),
            columns: vec!["", "vertex", "z", "side"],
            rows,
            highlight,
        }
    }

    fn q_table(&self) -> Table {
        let appended = match self.last {
            Last::First { z } => z <= 0.0,
            Last::Edge { case, closing, .. } => {
                case != Case::OutOut && !(closing && case == Case::InIn)
            }
            _ => false,
        };
        let highlight = (appended && !self.q.is_empty()).then(|| self.q.len() - 1);
        let (rows, highlight) = windowed_rows(self.q.len(), highlight, 3, |i| {
            let v = self.q[i];
            let origin = match v.origin {
                Origin::Vertex(p) => format!("P{}", p + 1),
                Origin::Intersection { from, to } => format!("I on P{}P{}", from + 1, to + 1),
            };
            vec![format!("Q{}", i + 1), point_text(v.at), origin]
        });
        Table {
            title: format!("Q (output of stage {})", self.stage + 1),
            columns: vec!["", "vertex", "from"],
            rows,
            highlight,
        }
    }

    fn stages_table(&self) -> Table {
        // The script's table has a column per stage; a projector shows about this many.
        const MAX_STAGE_COLUMNS: usize = 6;
        let done = self.stages.len();
        let first = done.saturating_sub(MAX_STAGE_COLUMNS);
        let mut columns: Vec<&[DVec2]> = vec![&self.fixed.subject];
        columns.extend(self.stages[first..].iter().map(|s| s.as_slice()));
        let mut headers = vec!["", "original"];
        headers.extend(self.fixed.edges[first..done].iter().map(|e| e.header));
        let total = columns.iter().map(|c| c.len()).max().unwrap_or(0);
        let (rows, _) = windowed_rows(total, None, headers.len(), |i| {
            let mut row = vec![format!("{}", i + 1)];
            row.extend(
                columns
                    .iter()
                    .map(|c| c.get(i).map_or_else(String::new, |v| point_text(*v))),
            );
            row
        });
        let shown = if first > 0 {
            format!(" (the last {MAX_STAGE_COLUMNS} of {done})")
        } else {
            String::new()
        };
        let clip = if self.fixed.window {
            "window"
        } else {
            "clip polygon"
        };
        Table {
            title: format!("Vertex lists after each {clip} edge{shown}"),
            columns: headers,
            rows,
            highlight: None,
        }
    }
}

impl AlgorithmSpec for SutherlandHodgman {
    type Input = PolygonClipInput;
    type Stepper = SutherlandHodgmanStepper;

    const META: Meta = Meta {
        id: "clip.sutherland_hodgman",
        title: "Sutherland-Hodgman polygon clipping",
        section: "5.3.2",
        chapter: crate::chapters::CLIPPING,
    };

    fn presets() -> Vec<(&'static str, PolygonClipInput)> {
        super::polygon_presets()
    }

    fn example_input() -> PolygonClipInput {
        script_example()
    }

    fn listing(_input: &PolygonClipInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &PolygonClipInput) -> Result<SutherlandHodgmanStepper, InputError> {
        SutherlandHodgmanStepper::new(input)
    }

    /// `{"polygon": null}` until the last stage has finished, then the vertex list of the result
    /// (empty when the subject lies outside).
    fn output(_input: &PolygonClipInput, items: &[ShItem]) -> Value {
        let Some(ShItem::Result { stage }) = items.last() else {
            return json!({ "polygon": null });
        };
        let polygon: Vec<[f64; 2]> = items
            .iter()
            .filter_map(|item| match item {
                ShItem::Vertex { stage: s, at } if s == stage => Some([at.x, at.y]),
                _ => None,
            })
            .collect();
        json!({ "polygon": polygon })
    }
}
