//! The state of a run (the calls of `subdivide` as frames), the recorded clips, and `impl Stepper`.

use std::rc::Rc;

use stepwise_core::{
    DVec2, InputError, Milestone, Scene, StepEvent, StepInfo, Stepper, Table, WorldRect,
};

use super::narration::{capped, piece_polygon};
use super::piece::{bounds, bounds_size, clip_convex};
use super::{Line, Piece, WaItem};
use crate::clip::num;
use crate::hidden::polygon_clip::{clip_polygon, signed_area};
use crate::hidden::{Face, face_name};

/// Where an inside piece stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Status {
    /// A piece of the clip polygon itself.
    OfClip,
    /// Not yet compared with the clip polygon.
    Untested,
    /// In front of the clip polygon.
    InFront,
    /// In front, but its polygon is on the stack (a cyclic overlap).
    Stacked,
}

/// An inside piece and where it stands.
#[derive(Debug, Clone)]
pub(super) struct Entry {
    pub(super) piece: Rc<Piece>,
    pub(super) status: Status,
}

/// One call of `subdivide`.
#[derive(Debug, Clone)]
pub(super) struct Frame {
    /// The clip polygon's id.
    pub(super) clip: usize,
    /// The list passed in.
    pub(super) list: Vec<Rc<Piece>>,
    /// How many pieces of the list have been clipped.
    pub(super) clipped: usize,
    pub(super) inside: Vec<Entry>,
    pub(super) outside: Vec<Rc<Piece>>,
    /// The next inside piece to test, or to display.
    pub(super) cursor: usize,
}

/// What the next step does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Next {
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
pub(super) enum Clipped {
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
pub(super) enum Verdict {
    Behind,
    InFront,
    /// Cut where the depths agree: the names of the parts in front.
    Cut(Vec<String>),
}

/// What the last step did, for the panels.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Last {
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
pub(super) enum Outcome {
    Clip {
        inside: Vec<Rc<Piece>>,
        outside: Vec<Rc<Piece>>,
    },
    Cut(Vec<Rc<Piece>>),
}

/// Everything fixed at the start.
#[derive(Debug)]
pub(super) struct Fixed {
    pub(super) width: usize,
    pub(super) height: usize,
    pub(super) faces: Vec<Face>,
    /// Each polygon's projection, counter-clockwise (empty when seen edge-on).
    pub(super) outlines: Vec<Vec<DVec2>>,
    /// Polygon ids by nearest z, front-most first (edge-on ones left out).
    pub(super) sorted: Vec<usize>,
    pub(super) edge_on: Vec<usize>,
    /// Depth differences within this count as equal.
    pub(super) tolerance: f64,
    pub(super) view: WorldRect,
}

/// The state of a Weiler-Atherton run.
#[derive(Debug, Clone)]
pub struct WeilerAthertonStepper {
    pub(super) fixed: Rc<Fixed>,
    /// The clips and cuts of the whole run in order, filled by the first run and replayed after.
    trace: Rc<Vec<Outcome>>,
    /// How many outcomes of the trace this run has used.
    used: usize,
    /// Whether this run records the trace (the first run) or replays it.
    recording: bool,
    /// The main loop's list (while no `subdivide` runs).
    pub(super) list: Vec<Rc<Piece>>,
    /// The calls of `subdivide` in progress, outermost first; the stack holds all but the last's
    /// clip polygon.
    pub(super) frames: Vec<Frame>,
    pub(super) drawn: usize,
    pub(super) next: Next,
    pub(super) last: Last,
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
        // By nearest depth, then by face (two stable sorts, the last by the first key).
        stepwise_core::sort_by_number(&mut sorted, |&face| face as f64);
        stepwise_core::sort_by_number(&mut sorted, |&face| faces[face].z_range().0);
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

    pub(super) fn face(&self, id: usize) -> &Face {
        &self.fixed.faces[id]
    }

    pub(super) fn outline(&self, id: usize) -> &[DVec2] {
        &self.fixed.outlines[id]
    }

    /// The depth of polygon `id` over an image point.
    pub(super) fn depth(&self, id: usize, p: DVec2) -> f64 {
        self.face(id)
            .plane
            .depth_at(p.x, p.y)
            .unwrap_or(f64::INFINITY)
    }

    /// Clip polygons on the stack (every call's but the innermost).
    pub(super) fn stack(&self) -> impl Iterator<Item = usize> + '_ {
        let count = self.frames.len().saturating_sub(1);
        self.frames[..count].iter().map(|f| f.clip)
    }

    pub(super) fn frame(&self) -> Option<&Frame> {
        self.frames.last()
    }

    /// The next outcome: replayed from the trace, or computed (and recorded on the first run).
    pub(super) fn outcome(&mut self, compute: impl FnOnce(&Self) -> Outcome) -> Outcome {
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

    pub(super) fn clip_piece(&self, piece: &Rc<Piece>, clip: usize) -> Outcome {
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
    pub(super) fn cut_piece(&self, piece: &Rc<Piece>, clip: usize) -> Outcome {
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
                (Line::Sort, Milestone::Phase)
            }
            Next::Stack => {
                self.last = Last::Stack;
                self.next = Next::Loop;
                (Line::Stack, Milestone::Line)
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
                    (Line::Loop, Milestone::Line)
                } else {
                    out.push(WaItem::Finished);
                    self.last = Last::Loop(None);
                    self.next = Next::Done;
                    (Line::Loop, Milestone::Phase)
                }
            }
            Next::Enter => {
                self.last = Last::Enter;
                self.next = Next::Clip;
                (Line::Subdivide, Milestone::Phase)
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
                (Line::Push, Milestone::Line)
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
        self.picture(items)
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
