//! Steppers for short, straight-line computations: the conversion runs once when the stepper is
//! built, recording after every listing line what the line did and the values known so far; the
//! stepper then walks through the record.
//!
//! A colour conversion has a dozen lines and no loop, so recording is cheap, and it keeps the
//! code that follows the script's listing in one readable function per algorithm.

use std::rc::Rc;

use stepwise_core::{Milestone, Scene, StepEvent, StepInfo, Stepper, Table};

/// What a recorded algorithm knows after a line: its variables, tables and picture.
pub trait Snapshot: Clone + std::fmt::Debug + 'static {
    /// What the algorithm writes for good (its results).
    type Item: Clone + std::fmt::Debug;

    /// Adds the variables, in listing order, to `info`.
    fn vars(&self, info: StepInfo) -> StepInfo;

    /// Data tables (a matrix, a list of points); none by default.
    fn tables(&self) -> Vec<Table> {
        Vec::new()
    }

    /// The picture, given everything written so far.
    fn scene(&self, items: &[Self::Item]) -> Scene;
}

/// The state after one recorded line.
#[derive(Debug)]
struct Frame<S: Snapshot> {
    event: Option<StepEvent>,
    narration: String,
    state: S,
    writes: Vec<S::Item>,
}

/// A stepper that replays a recorded run line by line.
#[derive(Debug, Clone)]
pub struct TraceStepper<S: Snapshot> {
    /// Frame 0 is the state before the first line; frame k the state after line k.
    frames: Rc<[Frame<S>]>,
    at: usize,
}

impl<S: Snapshot> TraceStepper<S> {
    /// The state after the current step.
    pub fn state(&self) -> &S {
        &self.frames[self.at].state
    }

    /// The state after the last step.
    pub fn last(&self) -> &S {
        &self.frames[self.frames.len() - 1].state
    }

    /// How many steps the run has.
    pub fn len(&self) -> usize {
        self.frames.len() - 1
    }

    /// Whether the run has no steps.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl<S: Snapshot> Stepper for TraceStepper<S> {
    type Item = S::Item;

    fn step(&mut self, out: &mut Vec<S::Item>) -> Option<StepEvent> {
        let frame = self.frames.get(self.at + 1)?;
        self.at += 1;
        out.extend(frame.writes.iter().cloned());
        frame.event
    }

    fn info(&self) -> StepInfo {
        let frame = &self.frames[self.at];
        frame.state.vars(StepInfo::new(frame.narration.clone()))
    }

    fn tables(&self) -> Vec<Table> {
        self.state().tables()
    }

    fn scene(&self, items: &[S::Item]) -> Scene {
        self.state().scene(items)
    }
}

/// Records a run: call [`Recorder::line`] after executing each listing line.
pub(crate) struct Recorder<S: Snapshot> {
    frames: Vec<Frame<S>>,
}

impl<S: Snapshot> Recorder<S> {
    /// A record that starts in `state`, described by `narration`.
    pub(crate) fn new(narration: impl Into<String>, state: &S) -> Self {
        Self {
            frames: vec![Frame {
                event: None,
                narration: narration.into(),
                state: state.clone(),
                writes: Vec::new(),
            }],
        }
    }

    /// Records that `line` (a line named by `stepwise_core::listing!`) ran, leaving `state`.
    pub(crate) fn line(&mut self, line: impl Into<u16>, narration: impl Into<String>, state: &S) {
        self.push(line.into(), Milestone::Line, narration, state, Vec::new());
    }

    /// Records that `line` ran and wrote `items` for good.
    pub(crate) fn write(
        &mut self,
        line: impl Into<u16>,
        milestone: Milestone,
        narration: impl Into<String>,
        state: &S,
        items: Vec<S::Item>,
    ) {
        self.push(line.into(), milestone, narration, state, items);
    }

    fn push(
        &mut self,
        line: u16,
        milestone: Milestone,
        narration: impl Into<String>,
        state: &S,
        writes: Vec<S::Item>,
    ) {
        self.frames.push(Frame {
            event: Some(StepEvent::new(line, milestone)),
            narration: narration.into(),
            state: state.clone(),
            writes,
        });
    }

    /// The state after the last recorded line (the initial state if none).
    pub(crate) fn last_state(&self) -> S {
        self.frames[self.frames.len() - 1].state.clone()
    }

    /// The stepper at step 0.
    pub(crate) fn finish(self) -> TraceStepper<S> {
        TraceStepper {
            frames: self.frames.into(),
            at: 0,
        }
    }
}
