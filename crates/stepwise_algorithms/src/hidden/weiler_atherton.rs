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

use std::rc::Rc;

use serde_json::{Value, json};
use stepwise_core::{
    AlgorithmSpec, Anchor, DEFAULT_MAX_STEPS, DVec2, InputError, Listing, Meta, Milestone, Panel,
    Role, Scene, Shape, StepEvent, StepInfo, Stepper, Table, WorldRect,
};

use super::polygon_clip::{clip_polygon, signed_area};
use super::{Face, SceneInput, face_name, face_role, paint};
use crate::clip::{draw_outline, num};

/// The registry entry.
pub struct WeilerAtherton;

const LISTING: Listing = Listing::new(&[
    "list = copies of all polygons, sorted by nearest z (front-most first)",
    "stack = empty",
    "while list is not empty:  subdivide(polygon of the list's first piece, list)",
    "subdivide(C, list):",
    "  for each piece of list:  clip it against C's outline;  parts inside -> in, outside -> out",
    "  for each piece of in not of C:  delete its part behind C  -- script: if wholly behind",
    "  for each piece of in in front of C whose polygon is not on the stack:",
    "    push C;  subdivide(polygon of that piece, in);  pop",
    "  display every piece of in",
    "  list = out",
]);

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
    fn whole(face: &Face, outline: Vec<DVec2>) -> Self {
        Self {
            id: face.id,
            points: outline,
            history: Vec::new(),
            elided: false,
        }
    }

    /// A part of this piece after one more clip, e.g. `in P0`.
    fn part(&self, points: Vec<DVec2>, clip: String) -> Self {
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

/// Where an inside piece stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Status {
    /// A piece of the clip polygon itself.
    OfClip,
    /// Not yet compared with the clip polygon.
    Untested,
    /// In front of the clip polygon.
    InFront,
    /// In front, but its polygon is on the stack (a cyclic overlap).
    Stacked,
}

#[derive(Debug, Clone)]
struct Entry {
    piece: Rc<Piece>,
    status: Status,
}

/// One call of `subdivide`.
#[derive(Debug, Clone)]
struct Frame {
    /// The clip polygon's id.
    clip: usize,
    /// The list passed in.
    list: Vec<Rc<Piece>>,
    /// How many pieces of the list have been clipped.
    clipped: usize,
    inside: Vec<Entry>,
    outside: Vec<Rc<Piece>>,
    /// The next inside piece to test, or to display.
    cursor: usize,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Sort,
    Stack,
    Loop,
    Enter,
    Clip,
    Test,
    Scan,
    Push(usize),
    Pop,
    Display,
    Return,
    Done,
}

/// How a piece came out of a clip.
#[derive(Debug, Clone, PartialEq)]
enum Clipped {
    /// A piece of the clip polygon: inside, without clipping.
    OfClip,
    /// The bounding boxes do not meet: outside, without clipping.
    Apart,
    /// Clipped: the names of the parts inside and outside.
    Parts {
        inside: Vec<String>,
        outside: Vec<String>,
    },
}

/// What the depth comparison found.
#[derive(Debug, Clone, PartialEq)]
enum Verdict {
    Behind,
    InFront,
    /// Cut where the depths agree: the names of the parts in front.
    Cut(Vec<String>),
}

#[derive(Debug, Clone, PartialEq)]
enum Last {
    Nothing,
    Sorted,
    Stack,
    Loop(Option<String>),
    Enter,
    Clipped {
        piece: String,
        how: Clipped,
    },
    Tested {
        piece: String,
        points: Vec<(DVec2, f64)>,
        verdict: Verdict,
    },
    Scanned {
        found: Option<String>,
        stacked: Vec<String>,
    },
    Pushed {
        pushed: usize,
        piece: String,
    },
    Popped {
        child: usize,
    },
    Displayed {
        piece: Rc<Piece>,
        status: Status,
    },
    Returned {
        clip: usize,
        outside: usize,
    },
    Done,
}

/// The result of a clip or a cut, computed once.
#[derive(Debug, Clone)]
enum Outcome {
    Clip {
        inside: Vec<Rc<Piece>>,
        outside: Vec<Rc<Piece>>,
    },
    Cut(Vec<Rc<Piece>>),
}

/// Everything fixed at the start.
#[derive(Debug)]
struct Fixed {
    width: usize,
    height: usize,
    faces: Vec<Face>,
    /// Each polygon's projection, counter-clockwise (empty when seen edge-on).
    outlines: Vec<Vec<DVec2>>,
    /// Polygon ids by nearest z, front-most first (edge-on ones left out).
    sorted: Vec<usize>,
    edge_on: Vec<usize>,
    /// Depth differences within this count as equal.
    tolerance: f64,
    view: WorldRect,
}

/// The state of a Weiler-Atherton run.
#[derive(Debug, Clone)]
pub struct WeilerAthertonStepper {
    fixed: Rc<Fixed>,
    /// The clips and cuts of the whole run in order, filled by the first run and replayed after.
    trace: Rc<Vec<Outcome>>,
    /// How many outcomes of the trace this run has used.
    used: usize,
    /// Whether this run records the trace (the first run) or replays it.
    recording: bool,
    /// The main loop's list (while no `subdivide` runs).
    list: Vec<Rc<Piece>>,
    /// The calls of `subdivide` in progress, outermost first; the stack holds all but the last's
    /// clip polygon.
    frames: Vec<Frame>,
    drawn: usize,
    next: Next,
    last: Last,
}

impl WeilerAthertonStepper {
    /// A stepper at step 0 for validated faces and an image size.
    pub fn new(faces: Vec<Face>, width: usize, height: usize) -> Self {
        let scale = faces
            .iter()
            .flat_map(|f| f.vertices.iter())
            .fold(1.0_f64, |m, p| m.max(p.abs().max_element()));
        let mut outlines = Vec::with_capacity(faces.len());
        let mut edge_on = Vec::new();
        for face in &faces {
            let mut outline = face.projected();
            let area = signed_area(&outline);
            let extent = bounds_size(&outline);
            if area.abs() <= 1e-9 * extent * extent || face.plane.normal.z == 0.0 {
                edge_on.push(face.id);
                outlines.push(Vec::new());
                continue;
            }
            if area < 0.0 {
                outline.reverse();
            }
            outlines.push(outline);
        }
        let mut sorted: Vec<usize> = faces
            .iter()
            .map(|f| f.id)
            .filter(|id| !edge_on.contains(id))
            .collect();
        sorted.sort_by(|a, b| {
            faces[*a]
                .z_range()
                .0
                .total_cmp(&faces[*b].z_range().0)
                .then(a.cmp(b))
        });
        let image = WorldRect::from_corners(
            DVec2::splat(-0.5),
            DVec2::new(width as f64 - 0.5, height as f64 - 0.5),
        );
        let around = WorldRect::around(outlines.iter().flatten().copied()).unwrap_or(image);
        let limit = image.expand(width.max(height) as f64 * 0.25);
        let view = WorldRect {
            min: around.min.min(image.min).max(limit.min),
            max: around.max.max(image.max).min(limit.max),
        }
        .expand(1.0);
        Self {
            fixed: Rc::new(Fixed {
                width,
                height,
                faces,
                outlines,
                sorted,
                edge_on,
                tolerance: 1e-9 * scale,
                view,
            }),
            trace: Rc::new(Vec::new()),
            used: 0,
            recording: true,
            list: Vec::new(),
            frames: Vec::new(),
            drawn: 0,
            next: Next::Sort,
            last: Last::Nothing,
        }
    }

    /// The stepper (at step 0) after a first run to the end that records every clip, so that the
    /// run, and every replay of a step, reuses them; refuses runs longer than `max_steps`.
    pub fn record(mut self, max_steps: usize) -> Result<Self, InputError> {
        let start = self.clone();
        // A trace of its own, so that the recording run owns it alone.
        self.trace = Rc::new(Vec::new());
        self.recording = true;
        let mut scratch = Vec::new();
        let mut steps = 0_usize;
        while self.step(&mut scratch).is_some() {
            scratch.clear();
            steps += 1;
            if steps > max_steps {
                return Err(InputError::field(
                    "polygons",
                    format!(
                        "the scene needs more than {max_steps} steps (its polygons cut each other \
                         into too many pieces): give fewer or less overlapping polygons"
                    ),
                ));
            }
        }
        Ok(Self {
            trace: self.trace,
            recording: false,
            ..start
        })
    }

    /// The current clip polygon's id, while a `subdivide` runs.
    pub fn current_clip(&self) -> Option<usize> {
        self.frame().map(|f| f.clip)
    }

    /// The polygons on the stack, outermost first.
    pub fn stacked(&self) -> Vec<usize> {
        self.stack().collect()
    }

    fn face(&self, id: usize) -> &Face {
        &self.fixed.faces[id]
    }

    fn outline(&self, id: usize) -> &[DVec2] {
        &self.fixed.outlines[id]
    }

    /// The depth of polygon `id` over an image point.
    fn depth(&self, id: usize, p: DVec2) -> f64 {
        self.face(id)
            .plane
            .depth_at(p.x, p.y)
            .unwrap_or(f64::INFINITY)
    }

    /// Clip polygons on the stack (every call's but the innermost).
    fn stack(&self) -> impl Iterator<Item = usize> + '_ {
        let count = self.frames.len().saturating_sub(1);
        self.frames[..count].iter().map(|f| f.clip)
    }

    fn frame(&self) -> Option<&Frame> {
        self.frames.last()
    }

    /// The next outcome: replayed from the trace, or computed (and recorded on the first run).
    fn outcome(&mut self, compute: impl FnOnce(&Self) -> Outcome) -> Outcome {
        let index = self.used;
        self.used += 1;
        if let Some(outcome) = self.trace.get(index) {
            return outcome.clone();
        }
        let outcome = compute(self);
        if self.recording
            && let Some(trace) = Rc::get_mut(&mut self.trace)
        {
            trace.push(outcome.clone());
        }
        outcome
    }

    fn clip_piece(&self, piece: &Rc<Piece>, clip: usize) -> Outcome {
        let parts = clip_polygon(&piece.points, self.outline(clip));
        let name = face_name(clip);
        let named = |list: Vec<Vec<DVec2>>, side: &str| -> Vec<Rc<Piece>> {
            let count = list.len();
            list.into_iter()
                .enumerate()
                .map(|(index, points)| {
                    let label = if count > 1 {
                        format!("{side} {name} #{}", index + 1)
                    } else {
                        format!("{side} {name}")
                    };
                    Rc::new(piece.part(points, label))
                })
                .collect()
        };
        if parts.inside.is_empty() {
            // Wholly outside: the piece stays as it is.
            return Outcome::Clip {
                inside: Vec::new(),
                outside: vec![Rc::clone(piece)],
            };
        }
        if parts.outside.is_empty() {
            return Outcome::Clip {
                inside: vec![Rc::clone(piece)],
                outside: Vec::new(),
            };
        }
        Outcome::Clip {
            inside: named(parts.inside, "in"),
            outside: named(parts.outside, "out"),
        }
    }

    /// The parts of `piece` in front of polygon `clip`'s plane: the piece clipped against the region
    /// of the image where its depth is less than the clip polygon's.
    fn cut_piece(&self, piece: &Rc<Piece>, clip: usize) -> Outcome {
        let (own, other) = (self.face(piece.id).plane, self.face(clip).plane);
        // depth = (-D - A x - B y) / C, so the difference is a x + b y + c.
        let a = -own.normal.x / own.normal.z + other.normal.x / other.normal.z;
        let b = -own.normal.y / own.normal.z + other.normal.y / other.normal.z;
        let c = -own.d / own.normal.z + other.d / other.normal.z;
        let (min, max) = bounds(&piece.points);
        let margin = 1.0 + (max - min).max_element();
        let rect = [
            DVec2::new(min.x - margin, min.y - margin),
            DVec2::new(max.x + margin, min.y - margin),
            DVec2::new(max.x + margin, max.y + margin),
            DVec2::new(min.x - margin, max.y + margin),
        ];
        let front = clip_convex(&rect, |p| -(a * p.x + b * p.y + c));
        let name = face_name(clip);
        let parts = clip_polygon(&piece.points, &front).inside;
        let count = parts.len();
        Outcome::Cut(
            parts
                .into_iter()
                .enumerate()
                .map(|(index, points)| {
                    let label = if count > 1 {
                        format!("front of {name} #{}", index + 1)
                    } else {
                        format!("front of {name}")
                    };
                    Rc::new(piece.part(points, label))
                })
                .collect(),
        )
    }

    fn step_clip(&mut self) -> (u16, Milestone) {
        let Some(frame) = self.frames.last() else {
            return self.finish();
        };
        let clip = frame.clip;
        let Some(piece) = frame.list.get(frame.clipped).cloned() else {
            self.after_clipping();
            return (4, Milestone::Line);
        };
        let piece_name = piece.name();
        let (inside, outside, how) = if piece.id == clip {
            (vec![piece], Vec::new(), Clipped::OfClip)
        } else if !boxes_meet(&piece.points, self.outline(clip)) {
            (Vec::new(), vec![piece], Clipped::Apart)
        } else {
            let (inside, outside) = match self.outcome(|s| s.clip_piece(&piece, clip)) {
                Outcome::Clip { inside, outside } => (inside, outside),
                Outcome::Cut(_) => (Vec::new(), vec![Rc::clone(&piece)]),
            };
            let how = Clipped::Parts {
                inside: inside.iter().map(|p| p.name()).collect(),
                outside: outside.iter().map(|p| p.name()).collect(),
            };
            (inside, outside, how)
        };
        if let Some(frame) = self.frames.last_mut() {
            frame.clipped += 1;
            frame.inside.extend(inside.into_iter().map(|piece| Entry {
                status: if piece.id == clip {
                    Status::OfClip
                } else {
                    Status::Untested
                },
                piece,
            }));
            frame.outside.extend(outside);
        }
        self.last = Last::Clipped {
            piece: piece_name,
            how,
        };
        self.after_clipping();
        (4, Milestone::Line)
    }

    /// After a clip: clip the next piece, or go on to the depth tests.
    fn after_clipping(&mut self) {
        let Some(frame) = self.frames.last_mut() else {
            return;
        };
        if frame.clipped < frame.list.len() {
            self.next = Next::Clip;
            return;
        }
        frame.cursor = 0;
        self.next = Next::Test;
        self.advance_test();
    }

    /// Moves the cursor to the next untested inside piece, or on to the scan when none is left.
    fn advance_test(&mut self) {
        let Some(frame) = self.frames.last_mut() else {
            return;
        };
        while frame
            .inside
            .get(frame.cursor)
            .is_some_and(|e| e.status != Status::Untested)
        {
            frame.cursor += 1;
        }
        if frame.cursor >= frame.inside.len() {
            self.next = Next::Scan;
        }
    }

    fn step_test(&mut self) -> (u16, Milestone) {
        let Some(frame) = self.frames.last() else {
            return self.finish();
        };
        let (clip, index) = (frame.clip, frame.cursor);
        let Some(entry) = frame.inside.get(index).cloned() else {
            self.next = Next::Scan;
            return (5, Milestone::Line);
        };
        let piece = entry.piece;
        let points: Vec<(DVec2, f64)> = piece
            .points
            .iter()
            .map(|p| (*p, self.depth(piece.id, *p) - self.depth(clip, *p)))
            .collect();
        let (low, high) = points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (_, dz)| {
                (lo.min(*dz), hi.max(*dz))
            });
        let tolerance = self.fixed.tolerance;
        // Equal depths count as behind: the clip polygon wins ties.
        let (verdict, replacement) = if low >= -tolerance {
            (Verdict::Behind, Vec::new())
        } else if high <= tolerance {
            (Verdict::InFront, vec![Rc::clone(&piece)])
        } else {
            let front = match self.outcome(|s| s.cut_piece(&piece, clip)) {
                Outcome::Cut(front) => front,
                Outcome::Clip { .. } => Vec::new(),
            };
            (
                Verdict::Cut(front.iter().map(|p| p.name()).collect()),
                front,
            )
        };
        if let Some(frame) = self.frames.last_mut() {
            let kept = replacement.len();
            frame.inside.splice(
                index..=index,
                replacement.into_iter().map(|piece| Entry {
                    piece,
                    status: Status::InFront,
                }),
            );
            frame.cursor = index + kept;
        }
        self.last = Last::Tested {
            piece: piece.name(),
            points,
            verdict,
        };
        self.next = Next::Test;
        self.advance_test();
        (5, Milestone::Line)
    }

    fn step_scan(&mut self) -> (u16, Milestone) {
        let stack: Vec<usize> = self.stack().collect();
        let Some(frame) = self.frames.last_mut() else {
            return self.finish();
        };
        let mut found = None;
        let mut stacked = Vec::new();
        for (index, entry) in frame.inside.iter_mut().enumerate() {
            match entry.status {
                Status::InFront if stack.contains(&entry.piece.id) => {
                    entry.status = Status::Stacked;
                    stacked.push(entry.piece.name());
                }
                Status::InFront if found.is_none() => found = Some(index),
                Status::Stacked => stacked.push(entry.piece.name()),
                _ => {}
            }
        }
        let found_name = found
            .and_then(|i| frame.inside.get(i))
            .map(|e| e.piece.name());
        if let Some(index) = found {
            self.next = Next::Push(index);
        } else {
            frame.cursor = 0;
            self.next = if frame.inside.is_empty() {
                Next::Return
            } else {
                Next::Display
            };
        }
        self.last = Last::Scanned {
            found: found_name,
            stacked,
        };
        (6, Milestone::Line)
    }

    fn step_push(&mut self, index: usize) -> (u16, Milestone) {
        let Some(frame) = self.frames.last_mut() else {
            return self.finish();
        };
        let pushed = frame.clip;
        let Some(entry) = frame.inside.get(index) else {
            self.next = Next::Scan;
            return (7, Milestone::Line);
        };
        let (clip, piece) = (entry.piece.id, entry.piece.name());
        let list: Vec<Rc<Piece>> = frame.inside.drain(..).map(|e| e.piece).collect();
        frame.cursor = 0;
        self.frames.push(Frame {
            clip,
            list,
            clipped: 0,
            inside: Vec::new(),
            outside: Vec::new(),
            cursor: 0,
        });
        self.last = Last::Pushed { pushed, piece };
        self.next = Next::Enter;
        (7, Milestone::Line)
    }

    fn step_display(&mut self, out: &mut Vec<WaItem>) -> (u16, Milestone) {
        let Some(frame) = self.frames.last_mut() else {
            return self.finish();
        };
        let Some(entry) = frame.inside.get(frame.cursor).cloned() else {
            self.next = Next::Return;
            return (8, Milestone::Line);
        };
        frame.cursor += 1;
        if frame.cursor >= frame.inside.len() {
            self.next = Next::Return;
        }
        out.push(WaItem::Drawn(Rc::clone(&entry.piece)));
        self.drawn += 1;
        self.last = Last::Displayed {
            piece: entry.piece,
            status: entry.status,
        };
        (8, Milestone::Write)
    }

    fn step_return(&mut self) -> (u16, Milestone) {
        let Some(frame) = self.frames.pop() else {
            return self.finish();
        };
        self.last = Last::Returned {
            clip: frame.clip,
            outside: frame.outside.len(),
        };
        if let Some(parent) = self.frames.last_mut() {
            // The caller's in list is this call's out list.
            let parent_clip = parent.clip;
            parent.inside = frame
                .outside
                .into_iter()
                .map(|piece| Entry {
                    status: if piece.id == parent_clip {
                        Status::OfClip
                    } else {
                        Status::InFront
                    },
                    piece,
                })
                .collect();
            parent.cursor = 0;
            self.next = Next::Pop;
        } else {
            self.list = frame.outside;
            self.next = Next::Loop;
        }
        (9, Milestone::Phase)
    }

    /// Ends a run whose state went wrong (never expected): nothing more happens.
    fn finish(&mut self) -> (u16, Milestone) {
        self.next = Next::Done;
        self.last = Last::Done;
        (2, Milestone::Phase)
    }
}

fn bounds(points: &[DVec2]) -> (DVec2, DVec2) {
    points.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    )
}

fn bounds_size(points: &[DVec2]) -> f64 {
    let (min, max) = bounds(points);
    (max - min).max_element().max(0.0)
}

fn boxes_meet(a: &[DVec2], b: &[DVec2]) -> bool {
    let ((a_min, a_max), (b_min, b_max)) = (bounds(a), bounds(b));
    a_min.x <= b_max.x && b_min.x <= a_max.x && a_min.y <= b_max.y && b_min.y <= a_max.y
}

/// A convex polygon clipped to where `value >= 0` (`value` linear): one Sutherland-Hodgman stage.
fn clip_convex(polygon: &[DVec2], value: impl Fn(DVec2) -> f64) -> Vec<DVec2> {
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

impl Stepper for WeilerAthertonStepper {
    type Item = WaItem;

    fn step(&mut self, out: &mut Vec<WaItem>) -> Option<StepEvent> {
        let (line, milestone) = match self.next {
            Next::Done => return None,
            Next::Sort => {
                self.list = self
                    .fixed
                    .sorted
                    .iter()
                    .map(|&id| {
                        Rc::new(Piece::whole(
                            &self.fixed.faces[id],
                            self.fixed.outlines[id].clone(),
                        ))
                    })
                    .collect();
                self.last = Last::Sorted;
                self.next = Next::Stack;
                (0, Milestone::Phase)
            }
            Next::Stack => {
                self.last = Last::Stack;
                self.next = Next::Loop;
                (1, Milestone::Line)
            }
            Next::Loop => {
                if let Some(first) = self.list.first() {
                    let name = first.name();
                    let clip = first.id;
                    self.frames.push(Frame {
                        clip,
                        list: std::mem::take(&mut self.list),
                        clipped: 0,
                        inside: Vec::new(),
                        outside: Vec::new(),
                        cursor: 0,
                    });
                    self.last = Last::Loop(Some(name));
                    self.next = Next::Enter;
                    (2, Milestone::Line)
                } else {
                    out.push(WaItem::Finished);
                    self.last = Last::Loop(None);
                    self.next = Next::Done;
                    (2, Milestone::Phase)
                }
            }
            Next::Enter => {
                self.last = Last::Enter;
                self.next = Next::Clip;
                (3, Milestone::Phase)
            }
            Next::Clip => self.step_clip(),
            Next::Test => self.step_test(),
            Next::Scan => self.step_scan(),
            Next::Push(index) => self.step_push(index),
            Next::Pop => {
                let child = match self.last {
                    Last::Returned { clip, .. } => clip,
                    _ => usize::MAX,
                };
                self.last = Last::Popped { child };
                self.next = Next::Scan;
                (7, Milestone::Line)
            }
            Next::Display => self.step_display(out),
            Next::Return => self.step_return(),
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let mut info = StepInfo::new(self.narration())
            .var("level", self.frames.len() as i64)
            .var(
                "C",
                self.frame()
                    .map_or_else(|| "-".to_owned(), |f| face_name(f.clip)),
            );
        let stack: Vec<String> = self.stack().map(face_name).collect();
        info = info.var(
            "stack",
            if stack.is_empty() {
                "empty".to_owned()
            } else {
                stack.join(", ")
            },
        );
        match self.frame() {
            Some(frame) => {
                info = info
                    .var("list", frame.list.len() as i64)
                    .var("in", frame.inside.len() as i64)
                    .var("out", frame.outside.len() as i64);
            }
            None => info = info.var("list", self.list.len() as i64),
        }
        if let Last::Tested { points, .. } = &self.last {
            let (low, high) = points
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (_, dz)| {
                    (lo.min(*dz), hi.max(*dz))
                });
            info = info.var("dz min", low).var("dz max", high);
        }
        info.var("drawn", self.drawn as i64)
    }

    fn tables(&self) -> Vec<Table> {
        let mut tables = vec![self.stack_table()];
        if let Some(frame) = self.frame() {
            tables.push(self.list_table(frame));
            tables.push(self.inside_table(frame));
            let rows = frame
                .outside
                .iter()
                .map(|piece| vec![piece_polygon(piece), piece.name()])
                .collect();
            tables.push(capped(Table {
                title: format!("out (outside {}'s outline)", face_name(frame.clip)),
                columns: vec!["polygon", "piece"],
                rows,
                highlight: None,
            }));
        } else {
            let rows = self
                .list
                .iter()
                .map(|piece| {
                    let (near, _) = self.face(piece.id).z_range();
                    vec![piece_polygon(piece), piece.name(), num(near)]
                })
                .collect();
            tables.push(capped(Table {
                title: "list".to_owned(),
                columns: vec!["polygon", "piece", "nearest z"],
                rows,
                highlight: None,
            }));
        }
        tables
    }

    fn scene(&self, items: &[WaItem]) -> Scene {
        let fixed = &self.fixed;
        let mut scene = Scene::new(fixed.view);
        scene.push(Shape::Grid {
            min: [0, 0],
            max: [fixed.width as i64 - 1, fixed.height as i64 - 1],
        });
        for item in items {
            if let WaItem::Drawn(piece) = item {
                scene.push(Shape::Polygon {
                    points: piece.points.clone(),
                    role: face_role(piece.id),
                });
            }
        }
        // The polygons' outlines, faint, with their names.
        for &id in &fixed.sorted {
            draw_outline(&mut scene, self.outline(id), Role::Grid, true);
            let centre = centroid(self.outline(id));
            scene.text(centre, face_name(id), Anchor::Center, Role::Label);
        }
        // The picture so far is the main panel; the clip at work is a panel beside it.
        let title = self.frame().map_or_else(
            || "the list still to display".to_owned(),
            |frame| {
                format!(
                    "clipping by {}: inside solid, outside dashed",
                    face_name(frame.clip)
                )
            },
        );
        let mut work = Scene::new(fixed.view).titled(title);
        work.push(Shape::Grid {
            min: [0, 0],
            max: [fixed.width as i64 - 1, fixed.height as i64 - 1],
        });
        "displayed so far".clone_into(&mut scene.title);
        let scene_main = scene;
        let mut scene = work;
        if let Some(frame) = self.frame() {
            for piece in &frame.list[frame.clipped.min(frame.list.len())..] {
                draw_outline(&mut scene, &piece.points, face_role(piece.id), true);
            }
            for entry in &frame.inside {
                draw_outline(
                    &mut scene,
                    &entry.piece.points,
                    face_role(entry.piece.id),
                    false,
                );
            }
            for piece in &frame.outside {
                draw_outline(&mut scene, &piece.points, face_role(piece.id), true);
            }
            for clip in self.stack() {
                draw_outline(&mut scene, self.outline(clip), Role::Guide, true);
            }
            draw_outline(&mut scene, self.outline(frame.clip), Role::Current, false);
        } else {
            for piece in &self.list {
                draw_outline(&mut scene, &piece.points, face_role(piece.id), true);
            }
        }
        match &self.last {
            Last::Tested { points, .. } => {
                for (p, dz) in points {
                    let role = if *dz >= -fixed.tolerance {
                        Role::Positive
                    } else {
                        Role::Negative
                    };
                    scene.point(*p, format!("dz = {}", num(*dz)), role);
                }
            }
            Last::Displayed { piece, .. } => {
                draw_outline(&mut scene, &piece.points, Role::Chosen, false);
            }
            Last::Clipped { .. } => {
                if let Some(frame) = self.frame()
                    && let Some(piece) = frame.list.get(frame.clipped.wrapping_sub(1))
                {
                    draw_outline(&mut scene, &piece.points, Role::Chosen, false);
                }
            }
            _ => {}
        }
        let mut main = scene_main;
        main.add_panel(Panel::Scene(Box::new(scene)));
        main
    }

    fn state_bytes(&self) -> usize {
        let pointer = size_of::<Rc<Piece>>();
        size_of::<Self>()
            + self.list.capacity() * pointer
            + self
                .frames
                .iter()
                .map(|f| {
                    size_of::<Frame>()
                        + (f.list.capacity() + f.outside.capacity()) * pointer
                        + f.inside.capacity() * size_of::<Entry>()
                })
                .sum::<usize>()
            + match &self.last {
                Last::Tested { points, .. } => points.capacity() * size_of::<(DVec2, f64)>(),
                _ => 0,
            }
    }
}

impl WeilerAthertonStepper {
    fn stack_table(&self) -> Table {
        let rows: Vec<Vec<String>> = self
            .frames
            .iter()
            .enumerate()
            .map(|(level, frame)| {
                let role = if level + 1 == self.frames.len() {
                    "current clip polygon"
                } else {
                    "on the stack"
                };
                vec![
                    (level + 1).to_string(),
                    face_name(frame.clip),
                    role.to_owned(),
                ]
            })
            .collect();
        Table {
            title: "Stack (and the current clip polygon)".to_owned(),
            columns: vec!["level", "polygon", ""],
            highlight: rows.len().checked_sub(1),
            rows,
        }
    }

    fn list_table(&self, frame: &Frame) -> Table {
        let rows = frame
            .list
            .iter()
            .enumerate()
            .map(|(i, piece)| {
                let state = match i.cmp(&frame.clipped) {
                    std::cmp::Ordering::Less => "clipped",
                    std::cmp::Ordering::Equal => "next",
                    std::cmp::Ordering::Greater => "",
                };
                vec![
                    piece.name(),
                    piece.points.len().to_string(),
                    state.to_owned(),
                ]
            })
            .collect();
        let clipped_last = matches!(self.last, Last::Clipped { .. });
        capped(Table {
            title: format!("list (clipped against {})", face_name(frame.clip)),
            columns: vec!["piece", "vertices", "state"],
            rows,
            highlight: if clipped_last {
                frame.clipped.checked_sub(1)
            } else {
                None
            },
        })
    }

    fn inside_table(&self, frame: &Frame) -> Table {
        let clip = face_name(frame.clip);
        let displaying = self.next == Next::Return
            || self.next == Next::Display
            || matches!(self.last, Last::Displayed { .. });
        let rows = frame
            .inside
            .iter()
            .enumerate()
            .map(|(i, entry)| {
                let mut state = match entry.status {
                    Status::OfClip => format!("of {clip}"),
                    Status::Untested => "to compare".to_owned(),
                    Status::InFront => format!("in front of {clip}"),
                    Status::Stacked => {
                        format!("in front, {} on the stack", face_name(entry.piece.id))
                    }
                };
                if displaying && i < frame.cursor {
                    state.push_str(", displayed");
                }
                vec![piece_polygon(&entry.piece), entry.piece.name(), state]
            })
            .collect();
        let highlight = match (&self.last, self.next) {
            (Last::Displayed { .. }, _) => frame.cursor.checked_sub(1),
            (_, Next::Push(index)) => Some(index),
            (_, Next::Test) => Some(frame.cursor),
            _ => None,
        };
        capped(Table {
            title: format!("in (inside {clip}'s outline)"),
            columns: vec!["polygon", "piece", "state"],
            rows,
            highlight,
        })
    }
}

/// Tables longer than this show their first rows and a count of the rest.
const MAX_ROWS: usize = 64;

fn capped(mut table: Table) -> Table {
    let total = table.rows.len();
    if total > MAX_ROWS {
        table.rows.truncate(MAX_ROWS);
        let mut last = vec![format!("... {} more", total - MAX_ROWS)];
        last.resize(table.columns.len(), String::new());
        table.rows.push(last);
        table.highlight = table.highlight.filter(|h| *h < MAX_ROWS);
    }
    table
}

fn piece_polygon(piece: &Piece) -> String {
    face_name(piece.id)
}

fn centroid(points: &[DVec2]) -> DVec2 {
    points.iter().copied().sum::<DVec2>() / points.len().max(1) as f64
}

fn names(list: &[String]) -> String {
    match list.len() {
        0 => "none".to_owned(),
        1..=6 => list.join(", "),
        n => format!("{}, … ({n} in all)", list[..5].join(", ")),
    }
}

fn pieces(count: usize) -> String {
    if count == 1 {
        "1 piece".to_owned()
    } else {
        format!("{count} pieces")
    }
}

impl WeilerAthertonStepper {
    #[allow(
        clippy::too_many_lines,
        reason = "one arm per kind of step reads best as one match"
    )]
    fn narration(&self) -> String {
        let clip = self.frame().map(|f| face_name(f.clip)).unwrap_or_default();
        match &self.last {
            Last::Nothing => format!(
                "Ready: {} polygons on a {} x {} image. Weiler-Atherton cuts them along each other's \
                 outlines, front-most polygon first.",
                self.fixed.faces.len(),
                self.fixed.width,
                self.fixed.height
            ),
            Last::Sorted => {
                let order: Vec<String> = self
                    .fixed
                    .sorted
                    .iter()
                    .map(|&id| format!("{} (z {})", face_name(id), num(self.face(id).z_range().0)))
                    .collect();
                let mut text = format!(
                    "Sorted by nearest z, the smallest first: {}. The list holds a copy of each.",
                    names(&order)
                );
                if !self.fixed.edge_on.is_empty() {
                    let edge_on: Vec<String> =
                        self.fixed.edge_on.iter().map(|&id| face_name(id)).collect();
                    text = format!(
                        "{text} Seen edge-on, so covering no area and left out: {}.",
                        names(&edge_on)
                    );
                }
                text
            }
            Last::Stack => "The stack of clip polygons waiting for their turn is empty.".to_owned(),
            Last::Loop(Some(first)) => format!(
                "The list holds {}; the first is {first}: subdivide with its polygon {} as the clip \
                 polygon.",
                pieces(self.frame().map_or(0, |f| f.list.len())),
                clip
            ),
            Last::Loop(None) => {
                format!(
                    "The list is empty: all {} visible pieces are displayed.",
                    self.drawn
                )
            }
            Last::Enter => format!(
                "subdivide({clip}) at level {}: clip the {} of the list against the outline of the \
                 original {clip}.",
                self.frames.len(),
                pieces(self.frame().map_or(0, |f| f.list.len()))
            ),
            Last::Clipped { piece, how } => match how {
                Clipped::OfClip => {
                    format!("{piece} is a piece of {clip} itself, so it lies inside: -> in.")
                }
                Clipped::Apart => format!(
                    "{piece} and {clip}'s outline have disjoint bounding boxes: -> out, whole."
                ),
                Clipped::Parts { inside, outside } if outside.is_empty() => {
                    format!("{piece} lies wholly inside {clip}'s outline: -> in.")
                }
                Clipped::Parts { inside, .. } if inside.is_empty() => {
                    format!("{piece} lies wholly outside {clip}'s outline: -> out.")
                }
                Clipped::Parts { inside, outside } => format!(
                    "{clip}'s outline cuts {piece}: {} -> in; {} -> out.",
                    names(inside),
                    names(outside)
                ),
            },
            Last::Tested {
                piece,
                points,
                verdict,
            } => {
                let (low, high) = points
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (_, dz)| {
                        (lo.min(*dz), hi.max(*dz))
                    });
                let range = format!(
                    "z({piece}) - z({clip}) at its {} vertices runs from {} to {}",
                    points.len(),
                    num(low),
                    num(high)
                );
                match verdict {
                    Verdict::Behind => format!(
                        "{range}: {clip} is nearer (or as near) everywhere over it, so it is hidden: deleted."
                    ),
                    Verdict::InFront => format!(
                        "{range}: it is nearer than {clip}, so it stays in front (misordered)."
                    ),
                    Verdict::Cut(front) if front.is_empty() => format!(
                        "{range}: it pierces {clip}'s plane, but no area of it lies in front: deleted."
                    ),
                    Verdict::Cut(front) => format!(
                        "{range}: it pierces {clip}'s plane. Cut where the depths agree: the part \
                         behind is deleted, {} stays in front.",
                        names(front)
                    ),
                }
            }
            Last::Scanned { found, stacked } => {
                let cyclic = match stacked.len() {
                    0 => String::new(),
                    1 => format!(
                        " {} lies in front of {clip}, but its polygon is on the stack (a cyclic \
                         overlap): whatever lay behind that polygon here is deleted already, so it \
                         needs no recursion.",
                        stacked[0]
                    ),
                    _ => format!(
                        " {} lie in front of {clip}, but their polygons are on the stack (a cyclic \
                         overlap): whatever lay behind those polygons here is deleted already, so \
                         they need no recursion.",
                        names(stacked)
                    ),
                };
                match found {
                    Some(piece) => format!(
                        "{piece} lies in front of {clip} and its polygon is not on the stack: \
                         recurse with it.{cyclic}"
                    ),
                    None => format!(
                        "No piece in front of {clip} whose polygon is off the stack is left.{cyclic}"
                    ),
                }
            }
            Last::Pushed { pushed, piece } => format!(
                "Push {} onto the stack; subdivide(polygon of {piece}, in): {clip} becomes the clip \
                 polygon for the in list.",
                face_name(*pushed)
            ),
            Last::Popped { child } => format!(
                "Back from subdivide({}): pop {clip} off the stack; in is now the {} that lay \
                 outside {}'s outline.",
                face_name(*child),
                pieces(self.frame().map_or(0, |f| f.inside.len())),
                face_name(*child)
            ),
            Last::Displayed { piece, status } => {
                let why = match status {
                    Status::OfClip => {
                        format!("a piece of {clip}, in front of all that is left here")
                    }
                    _ => format!(
                        "in front of {clip}; its polygon {} is on the stack",
                        face_name(piece.id)
                    ),
                };
                format!("Display {} ({why}).", piece.name())
            }
            Last::Returned {
                clip: done,
                outside,
            } => {
                if self.frames.is_empty() {
                    format!(
                        "subdivide({}) is done: the list is its out list, {}.",
                        face_name(*done),
                        pieces(*outside)
                    )
                } else {
                    format!(
                        "subdivide({}) is done: its out list, {}, becomes the caller's in list.",
                        face_name(*done),
                        pieces(*outside)
                    )
                }
            }
            Last::Done => "Finished.".to_owned(),
        }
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
        LISTING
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

/// Scenes that show the algorithm's cases, named for the app.
pub mod presets {
    use crate::hidden::{PolygonSpec, SceneInput};

    /// A strip from `from` to `to` (extended by `extend` past both ends), `half` wide on each side,
    /// its depth running from `z_from` to `z_to` along it.
    fn strip(
        from: [f64; 2],
        to: [f64; 2],
        half: f64,
        extend: [f64; 2],
        z: [f64; 2],
    ) -> PolygonSpec {
        let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
        let length = (dx * dx + dy * dy).sqrt();
        let (ux, uy) = (dx / length, dy / length);
        let (nx, ny) = (-uy * half, ux * half);
        let start = [from[0] - ux * extend[0], from[1] - uy * extend[0]];
        let end = [to[0] + ux * extend[1], to[1] + uy * extend[1]];
        PolygonSpec {
            vertices: vec![
                [start[0] + nx, start[1] + ny, z[0]],
                [start[0] - nx, start[1] - ny, z[0]],
                [end[0] - nx, end[1] - ny, z[1]],
                [end[0] + nx, end[1] + ny, z[1]],
            ],
        }
    }

    /// Like the script's Fig. 7.16: A = P0, B = P1, C = P2, D = P3, sorted A, B, D, C by nearest z.
    /// A, B and C are strips around a triangle overlapping cyclically at its corners (A in front of
    /// B, B in front of C, C in front of A); D lies behind A only. The clip polygons come in the
    /// order A, C (recursing: C's piece inside A is in front of A), B, D, C; the pieces of B and D
    /// inside A and the pieces of A inside C and of C inside B are deleted.
    pub fn like_figure_7_16() -> SceneInput {
        // Each strip starts a little before one corner of the triangle and ends at the next, inside
        // the strip that starts there, so each pair overlaps at one corner only.
        let (k1, k2, k3) = ([8.0, 7.0], [30.0, 7.0], [19.0, 25.0]);
        SceneInput {
            width: 40,
            height: 30,
            polygons: vec![
                strip(k1, k2, 2.5, [3.5, 0.0], [1.0, 10.0]),
                strip(k3, k1, 2.5, [3.5, 0.0], [2.0, 10.0]),
                strip(k2, k3, 2.5, [3.5, 0.0], [4.0, 10.0]),
                PolygonSpec {
                    vertices: vec![
                        [15.0, 0.5, 3.3],
                        [23.0, 0.5, 5.7],
                        [23.0, 7.0, 9.6],
                        [15.0, 7.0, 7.2],
                    ],
                },
            ],
            viewer: None,
        }
    }

    /// Three strips in cyclic overlap, which no order of whole polygons draws: the strip in front of
    /// the first clip polygon at one corner becomes the clip polygon there.
    pub fn cyclic_overlap() -> SceneInput {
        let (k1, k2, k3) = ([6.0, 6.0], [26.0, 6.0], [16.0, 23.0]);
        SceneInput {
            width: 32,
            height: 28,
            polygons: vec![
                strip(k1, k2, 2.5, [4.0, 4.0], [2.0, 12.0]),
                strip(k2, k3, 2.5, [4.0, 4.0], [2.5, 12.0]),
                strip(k3, k1, 2.5, [4.0, 4.0], [3.0, 12.0]),
            ],
            viewer: None,
        }
    }

    /// Two polygons piercing each other: P1's piece inside P0 is cut where their depths agree, its
    /// part in front makes P1 the clip polygon, and there the part of P0 in front of P1 belongs to
    /// P0, which is on the stack.
    pub fn piercing() -> SceneInput {
        SceneInput {
            width: 24,
            height: 20,
            polygons: vec![
                PolygonSpec {
                    vertices: vec![
                        [2.0, 3.0, 2.0],
                        [20.0, 3.0, 14.0],
                        [20.0, 15.0, 14.0],
                        [2.0, 15.0, 2.0],
                    ],
                },
                PolygonSpec {
                    vertices: vec![
                        [5.0, 1.0, 9.0],
                        [17.0, 1.0, 9.0],
                        [17.0, 18.0, 6.0],
                        [5.0, 18.0, 6.0],
                    ],
                },
            ],
            viewer: None,
        }
    }

    /// A small polygon in front of a large one: the large one's outside piece would have a hole, so
    /// it comes in two pieces.
    pub fn window() -> SceneInput {
        SceneInput {
            width: 24,
            height: 20,
            polygons: vec![
                PolygonSpec {
                    vertices: vec![
                        [1.0, 1.0, 8.0],
                        [22.0, 1.0, 8.0],
                        [22.0, 18.0, 10.0],
                        [1.0, 18.0, 10.0],
                    ],
                },
                PolygonSpec {
                    vertices: vec![[8.0, 6.0, 3.0], [16.0, 7.0, 3.0], [11.0, 13.0, 4.0]],
                },
            ],
            viewer: None,
        }
    }

    /// Every preset with a name for the app.
    pub fn all() -> Vec<(&'static str, SceneInput)> {
        vec![
            ("like Fig. 7.16", like_figure_7_16()),
            ("cyclic overlap", cyclic_overlap()),
            ("piercing polygons", piercing()),
            ("outside piece with a hole", window()),
        ]
    }
}
