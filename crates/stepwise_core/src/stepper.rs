//! The state-machine trait every algorithm implements.

use crate::{Milestone, Scene, StepEvent, StepInfo};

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
    fn tables(&self) -> Vec<crate::Table> {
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
