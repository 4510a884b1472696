//! The state-machine trait every algorithm implements.

use std::any::Any;

use crate::{Milestone, Milestones, Scene, StepEvent, StepInfo, Table};

/// A deterministic state machine that executes one pseudocode line per [`Stepper::step`].
///
/// Rules that make timelines and share links work:
/// - The same input gives the same sequence of steps and items (no clocks, no unseeded randomness, no
///   hash-map iteration order in anything observable).
/// - The stepper's own state stays small: whatever it writes for good goes to the `out` log passed to
///   `step`, which the [`crate::Timeline`] keeps once, instead of in the stepper, which the timeline
///   clones at every keyframe.
pub trait Stepper: Clone {
    /// What the algorithm writes (a pixel, a span, ...).
    type Item: Clone;

    /// Executes the next line, pushing anything written for good onto `out`. Returns `None`, and
    /// changes nothing, once the algorithm has finished.
    fn step(&mut self, out: &mut Vec<Self::Item>) -> Option<StepEvent>;

    /// Narration and variables describing the state after the last step (or the initial state).
    fn info(&self) -> StepInfo;

    /// Data tables of the current state (an edge table, an outcode table); none by default. Kept
    /// apart from [`Stepper::info`] because the timeline computes the previous state's info too
    /// (to mark changed variables) and tables can be costly.
    fn tables(&self) -> Vec<Table> {
        Vec::new()
    }

    /// The picture of the current state. `items` holds everything written so far, in order.
    fn scene(&self, items: &[Self::Item]) -> Scene;

    /// Runs up to `max_steps` steps, pushing items onto `out` and passing each step's milestone level
    /// to `record`, in order. Returns how many steps ran: fewer than `max_steps` only when the
    /// algorithm finished.
    ///
    /// The [`crate::Timeline`] builds a run through this method. The default calls [`Stepper::step`]
    /// in a loop; an algorithm whose runs get long may override it with a loop that executes several
    /// steps at once, provided the state, items and levels after every step count are exactly those
    /// of single steps (its tests must compare the two).
    #[inline]
    fn run(
        &mut self,
        out: &mut Vec<Self::Item>,
        max_steps: usize,
        record: &mut impl FnMut(Milestone),
    ) -> usize {
        let mut done = 0;
        while done < max_steps {
            let Some(event) = self.step(out) else {
                break;
            };
            record(event.milestone);
            done += 1;
        }
        done
    }

    /// Bytes a clone of the stepper holds (its own size plus what it owns on the heap). The timeline
    /// keeps keyframes of large states further apart. The default counts the struct only.
    fn state_bytes(&self) -> usize {
        size_of::<Self>()
    }

    /// A hint of how many items a run will write, so the log can be allocated once.
    fn items_hint(&self) -> usize {
        0
    }
}

/// A run's log of items with its item type erased, so that one [`crate::Timeline`] body serves
/// every algorithm instead of one copy per stepper type in the web module.
pub trait ItemLog: Any {
    /// Items written so far.
    fn len(&self) -> usize;
    /// Whether nothing was written.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Forgets the items, keeping the allocation.
    fn clear(&mut self);
    /// Bytes of the allocation.
    fn capacity_bytes(&self) -> usize;
    /// The log, for a downcast to its `Vec` by code that knows the item type.
    fn as_any(&self) -> &dyn Any;
    /// The log, for the stepper's downcast to its `Vec`.
    fn as_any_mut(&mut self) -> &mut dyn Any;
}

impl<T: Clone + 'static> ItemLog for Vec<T> {
    fn len(&self) -> usize {
        Vec::len(self)
    }

    fn clear(&mut self) {
        Vec::clear(self);
    }

    fn capacity_bytes(&self) -> usize {
        self.capacity() * size_of::<T>()
    }

    fn as_any(&self) -> &dyn Any {
        self
    }

    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
}

/// What [`DynStepper::replay_dyn`] replayed.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Replayed {
    /// Steps that ran.
    pub steps: usize,
    /// Items they wrote.
    pub items: usize,
    /// The event of the last of them (`None` when none ran).
    pub event: Option<StepEvent>,
}

/// A [`Stepper`] behind a trait object: what a [`crate::Timeline`] needs of it. Every
/// `Stepper + 'static` is one; the methods take the item log erased and find their `Vec` by a
/// downcast (an item log of another type counts as a finished run: no step runs, no item shows).
pub trait DynStepper: Any {
    /// [`Stepper::step`].
    fn step_dyn(&mut self, out: &mut dyn Any) -> Option<StepEvent>;
    /// [`Stepper::run`], marking step `first + k` with the `k`-th step's milestone level.
    fn run_dyn(
        &mut self,
        out: &mut dyn Any,
        max_steps: usize,
        milestones: &mut Milestones,
        first: usize,
    ) -> usize;
    /// Runs up to `max_steps` steps, dropping the items they write (a seek's replay): how many
    /// steps ran, how many items they wrote and the last step's event. One call replays a whole
    /// stretch in the stepper's own loop, without a virtual call per step.
    fn replay_dyn(&mut self, max_steps: usize) -> Replayed;
    /// [`Stepper::info`].
    fn info_dyn(&self) -> StepInfo;
    /// [`Stepper::tables`].
    fn tables_dyn(&self) -> Vec<Table>;
    /// [`Stepper::scene`] of the first `items_len` items of `items`.
    fn scene_dyn(&self, items: &dyn ItemLog, items_len: usize) -> Scene;
    /// [`Stepper::state_bytes`].
    fn state_bytes_dyn(&self) -> usize;
    /// A clone.
    fn boxed_clone(&self) -> Box<dyn DynStepper>;
    /// Becomes a copy of `source`, reusing allocations where the stepper's `clone_from` does (a
    /// large state's buffers); a source of another type leaves it as it is.
    fn clone_from_dyn(&mut self, source: &dyn DynStepper);
    /// An empty item log of the stepper's item type, allocating nothing yet (a replay's scratch).
    fn new_log(&self) -> Box<dyn ItemLog>;
    /// An empty item log of the stepper's item type, sized by [`Stepper::items_hint`] (a whole
    /// run's log).
    fn new_run_log(&self) -> Box<dyn ItemLog>;
    /// The stepper, for a downcast by code that knows its type.
    fn as_any(&self) -> &dyn Any;
}

impl<S: Stepper + 'static> DynStepper for S {
    fn step_dyn(&mut self, out: &mut dyn Any) -> Option<StepEvent> {
        self.step(out.downcast_mut()?)
    }

    fn run_dyn(
        &mut self,
        out: &mut dyn Any,
        max_steps: usize,
        milestones: &mut Milestones,
        first: usize,
    ) -> usize {
        let Some(out) = out.downcast_mut() else {
            return 0;
        };
        milestones.record(first, |recorder| {
            self.run(out, max_steps, &mut |level| recorder.mark_next(level))
        })
    }

    fn replay_dyn(&mut self, max_steps: usize) -> Replayed {
        let mut replayed = Replayed::default();
        let mut scratch = Vec::new();
        while replayed.steps < max_steps {
            let Some(event) = self.step(&mut scratch) else {
                break;
            };
            replayed.steps += 1;
            replayed.items += scratch.len();
            replayed.event = Some(event);
            scratch.clear();
        }
        replayed
    }

    fn info_dyn(&self) -> StepInfo {
        self.info()
    }

    fn tables_dyn(&self) -> Vec<Table> {
        self.tables()
    }

    fn scene_dyn(&self, items: &dyn ItemLog, items_len: usize) -> Scene {
        let items: &[S::Item] = items
            .as_any()
            .downcast_ref::<Vec<S::Item>>()
            .map_or(&[], |items| &items[..items_len.min(items.len())]);
        self.scene(items)
    }

    fn state_bytes_dyn(&self) -> usize {
        self.state_bytes()
    }

    fn boxed_clone(&self) -> Box<dyn DynStepper> {
        Box::new(self.clone())
    }

    fn clone_from_dyn(&mut self, source: &dyn DynStepper) {
        if let Some(source) = source.as_any().downcast_ref::<S>() {
            self.clone_from(source);
        }
    }

    fn new_log(&self) -> Box<dyn ItemLog> {
        Box::new(Vec::<S::Item>::new())
    }

    fn new_run_log(&self) -> Box<dyn ItemLog> {
        Box::new(Vec::<S::Item>::with_capacity(self.items_hint()))
    }

    fn as_any(&self) -> &dyn Any {
        self
    }
}
