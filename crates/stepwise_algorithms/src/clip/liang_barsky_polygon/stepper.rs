//! The state machine: the edges one after the other, each in the steps of the pseudocode.

use std::rc::Rc;

use stepwise_core::{
    DVec2, InputError, Milestone, Scene, StepEvent, StepInfo, Stepper, Table, VarValue,
};

use super::edge::{Decision, EdgeAnalysis, Entry};
use super::narration::t_value;
use super::{LbItem, Line, VertexKind};
use crate::clip::{PolygonClipInput, Rect};

/// A vertex output, with the edge that output it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct OutVertex {
    pub(super) at: DVec2,
    pub(super) kind: VertexKind,
    pub(super) edge: usize,
}

/// The steps of one edge, then the end.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Step {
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

/// What a run is given: the polygon and the window.
#[derive(Debug)]
pub(super) struct Fixed {
    pub(super) subject: Vec<DVec2>,
    pub(super) rect: Rect,
}

/// The state of a Liang-Barsky polygon clipping run.
#[derive(Debug, Clone)]
pub struct LiangBarskyPolygonStepper {
    pub(super) fixed: Rc<Fixed>,
    /// The edge from vertex `edge` to the next.
    pub(super) edge: usize,
    pub(super) current: EdgeAnalysis,
    /// Where the current edge's outputs begin in `output`.
    pub(super) edge_output: usize,
    pub(super) output: Vec<OutVertex>,
    next: Step,
    pub(super) last: Step,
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

    pub(super) fn n(&self) -> usize {
        self.fixed.subject.len()
    }

    pub(super) fn analyse(&self, edge: usize) -> EdgeAnalysis {
        let subject = &self.fixed.subject;
        EdgeAnalysis::new(
            &self.fixed.rect,
            subject[edge],
            subject[(edge + 1) % subject.len()],
        )
    }

    pub(super) fn edge_name(&self, edge: usize) -> String {
        format!("P{}P{}", edge + 1, (edge + 1) % self.n() + 1)
    }

    /// How far the current edge's values are known: 0 nothing, 1 direction, 2 exits, 3 entries,
    /// 4 decision, 5 corner.
    pub(super) fn revealed(&self) -> u8 {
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
            StepEvent::new(Line::Corner, Milestone::Write)
        } else {
            StepEvent::new(Line::Corner, Milestone::Line)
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
                (Line::Edge, Milestone::Phase)
            }
            Step::Exits => {
                self.next = Step::Entries;
                (Line::Exits, Milestone::Line)
            }
            Step::Entries => {
                self.next = if self.current.entry.is_some() {
                    Step::Decide
                } else {
                    self.after_edge()
                };
                (Line::Entries, Milestone::Line)
            }
            Step::Decide => {
                self.next = if self.current.decided().next().is_some() {
                    Step::Output(0)
                } else {
                    Step::Corner
                };
                let line = if matches!(self.current.decision, Decision::Passes { .. }) {
                    Line::Passes
                } else {
                    Line::Visible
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
                    VertexKind::Turning => Line::Turning,
                    VertexKind::Entering => Line::Entering,
                    _ => Line::Leaving,
                };
                (line, Milestone::Write)
            }
            Step::Corner => return Some(self.corner_step(out, step)),
            Step::Finish => {
                out.push(LbItem::Done);
                self.next = Step::Done;
                (Line::Finish, Milestone::Phase)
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
        self.picture()
    }

    fn state_bytes(&self) -> usize {
        size_of::<Self>() + self.output.capacity() * size_of::<OutVertex>()
    }
}
