//! A stepper's whole run, with random access to every step.
//!
//! The run's logic lives once, in [`AnyTimeline`], over a stepper behind [`DynStepper`]; the typed
//! [`Timeline`] wraps it for code that knows the stepper's type. (One copy of the logic per
//! algorithm cost the web module about 120 KB.)

use std::collections::VecDeque;
use std::marker::PhantomData;

use crate::stepper::{DynStepper, ItemLog};
use crate::{InputError, Milestones, StepEvent, StepInfo, Stepper};

/// Steps between two keyframes unless a timeline is built with another interval.
pub const DEFAULT_KEYFRAME_INTERVAL: usize = 256;

/// Longest run a timeline accepts unless built with another limit. A Bresenham line across the whole
/// coordinate range (2^21 pixels, three steps per pixel) stays well below it.
pub const DEFAULT_MAX_STEPS: usize = 1 << 25;

/// Bytes the keyframes of one run may hold. Keyframes start `keyframe_interval` steps apart; when
/// they outgrow this budget every other one is dropped and the interval doubles, so a run of any
/// length with a state of any size keeps them as close as the budget allows (a z-buffer's 800 KB
/// state gets about 80 keyframes, a Bresenham line's 100 bytes up to 670,000).
const KEYFRAME_BUDGET_BYTES: usize = 64 << 20;

/// Bytes the states kept behind the cursor may hold, so that stepping back one step at a time
/// restores a kept state instead of replaying from a keyframe.
const BACK_BUDGET_BYTES: usize = 1 << 20;

/// At most this many states are kept behind the cursor, however small.
const MAX_BACK_STATES: usize = 64;

/// The stepper's state at a step.
struct Keyframe {
    step: usize,
    stepper: Box<dyn DynStepper>,
    items_len: usize,
}

/// A stepper's run from start to finish, with a cursor that can move to any step.
///
/// Building a timeline runs the stepper to the end once, keeping a clone of it every
/// `keyframe_interval` steps (further apart once the keyframes reach their memory budget, see
/// [`Stepper::state_bytes`]), the log of items written, and the steps that are milestones. Seeking
/// restores the nearest keyframe before the target and replays the rest, so any seek replays at
/// most one interval; moving forward by a few steps replays only those, and the last few states
/// before the cursor are kept, so that stepping back one step at a time replays nothing.
///
/// Step `0` is the state before anything ran; step `k` is the state after `k` calls to
/// [`Stepper::step`]. [`AnyTimeline::total_steps`] is the last valid step.
pub struct AnyTimeline {
    keyframes: Vec<Keyframe>,
    items: Box<dyn ItemLog>,
    /// Which steps (1-based: the step that produced state `k`) are milestones.
    milestones: Milestones,
    total_steps: usize,
    cursor: Cursor,
    /// The states of the steps just before the cursor's, oldest first and without gaps: the last
    /// one is the cursor's previous state (to mark changed variables), and stepping back pops it.
    back: VecDeque<Cursor>,
    /// The run still being built ([`AnyTimeline::start`]), or `None` once it is complete.
    building: Option<Building>,
    /// Whether building was stopped before the run's end ([`AnyTimeline::stop_building`]).
    cut: bool,
}

/// What building the rest of a run needs.
struct Building {
    /// The stepper at the last step built.
    running: Box<dyn DynStepper>,
    /// Steps between keyframes (doubled each time the keyframes outgrow their budget).
    keyframe_interval: usize,
    /// Bytes the keyframes hold ([`Stepper::state_bytes`] summed).
    keyframe_bytes: usize,
    /// [`KEYFRAME_BUDGET_BYTES`], a field so that tests can thin keyframes of small states.
    keyframe_budget: usize,
    max_steps: usize,
    /// Steps built since the last keyframe.
    since_keyframe: usize,
}

/// The state at the timeline's current step.
struct Cursor {
    stepper: Box<dyn DynStepper>,
    step_index: usize,
    items_len: usize,
    event: Option<StepEvent>,
}

impl Clone for Cursor {
    fn clone(&self) -> Self {
        Self {
            stepper: self.stepper.boxed_clone(),
            step_index: self.step_index,
            items_len: self.items_len,
            event: self.event,
        }
    }

    /// Reuses the stepper's allocations where its `clone_from` does (a large state's buffers).
    fn clone_from(&mut self, source: &Self) {
        self.stepper.clone_from_dyn(&*source.stepper);
        self.step_index = source.step_index;
        self.items_len = source.items_len;
        self.event = source.event;
    }
}

impl AnyTimeline {
    /// Runs `stepper` to the end, keeping a keyframe every `keyframe_interval` steps (at least 1), and
    /// refuses runs longer than `max_steps`.
    pub fn with_limits(
        stepper: Box<dyn DynStepper>,
        keyframe_interval: usize,
        max_steps: usize,
    ) -> Result<Self, InputError> {
        let mut timeline = Self::start(stepper, keyframe_interval, max_steps);
        while !timeline.build(usize::MAX)? {}
        Ok(timeline)
    }

    /// A timeline of step 0 only, to be built a slice at a time with [`AnyTimeline::build`] (the
    /// app builds a few milliseconds per frame, so that a long run never freezes the page). The
    /// cursor can move over the steps built so far.
    pub fn start(stepper: Box<dyn DynStepper>, keyframe_interval: usize, max_steps: usize) -> Self {
        let items = stepper.new_run_log();
        let keyframe_bytes = stepper.state_bytes_dyn();
        Self {
            keyframes: vec![Keyframe {
                step: 0,
                stepper: stepper.boxed_clone(),
                items_len: 0,
            }],
            items,
            milestones: Milestones::default(),
            total_steps: 0,
            building: Some(Building {
                running: stepper.boxed_clone(),
                keyframe_interval: keyframe_interval.max(1),
                keyframe_bytes,
                keyframe_budget: KEYFRAME_BUDGET_BYTES,
                max_steps,
                since_keyframe: 0,
            }),
            cut: false,
            cursor: Cursor {
                stepper,
                step_index: 0,
                items_len: 0,
                event: None,
            },
            back: VecDeque::new(),
        }
    }

    /// Builds about `steps` more steps of the run (at least one, when any are left); returns
    /// whether the run is complete. A run longer than the step limit is an error (and the
    /// timeline keeps the steps built so far, marked as cut).
    pub fn build(&mut self, steps: usize) -> Result<bool, InputError> {
        let Self {
            keyframes,
            items,
            milestones,
            total_steps,
            building,
            cut,
            ..
        } = self;
        let Some(state) = building.as_mut() else {
            return Ok(true);
        };
        let mut left = steps.max(1);
        while left > 0 {
            let interval = state.keyframe_interval;
            let to_keyframe = interval.saturating_sub(state.since_keyframe).max(1);
            // Never more than one step past the limit.
            let budget = to_keyframe
                .min(left)
                .min(state.max_steps + 1 - *total_steps);
            milestones.reserve_through(*total_steps + budget);
            let ran = state
                .running
                .run_dyn(items.as_any_mut(), budget, milestones, *total_steps);
            *total_steps += ran;
            if *total_steps > state.max_steps {
                let limit = state.max_steps;
                *total_steps = limit;
                milestones.finish(limit);
                *building = None;
                *cut = true;
                return Err(InputError::TooManySteps { limit });
            }
            if ran < budget {
                milestones.finish(*total_steps);
                *building = None;
                return Ok(true);
            }
            left = left.saturating_sub(ran);
            state.since_keyframe += ran;
            if state.since_keyframe >= interval {
                let stepper = state.running.boxed_clone();
                // The clone's own size: the running state's buffers may have grown beyond their
                // length, and a clone allocates only the length.
                state.keyframe_bytes += stepper.state_bytes_dyn();
                keyframes.push(Keyframe {
                    step: *total_steps,
                    stepper,
                    items_len: items.len(),
                });
                state.since_keyframe = 0;
                if state.keyframe_bytes > state.keyframe_budget && keyframes.len() > 2 {
                    thin(keyframes, state, *total_steps);
                }
            }
        }
        Ok(false)
    }

    /// Whether the whole run is built (or building was stopped).
    pub fn is_complete(&self) -> bool {
        self.building.is_none()
    }

    /// Stops building: the run ends at the steps built so far, marked as cut.
    pub fn stop_building(&mut self) {
        if self.building.take().is_some() {
            self.milestones.finish(self.total_steps);
            self.cut = true;
        }
    }

    /// Whether the run ends before the algorithm did (building was stopped or hit the limit).
    pub fn was_cut(&self) -> bool {
        self.cut
    }

    /// The number of steps in the whole run (of the part built so far while it is being built);
    /// valid step indices are `0..=total_steps()`.
    pub fn total_steps(&self) -> usize {
        self.total_steps
    }

    /// The current step index.
    pub fn step_index(&self) -> usize {
        self.cursor.step_index
    }

    /// Whether the cursor is at the last step.
    pub fn is_finished(&self) -> bool {
        self.cursor.step_index == self.total_steps
    }

    /// Moves the cursor to `step_index`, clamped to `0..=total_steps()`. Replays at most one
    /// keyframe interval of steps, and none when the target's state and its previous one are among
    /// the states kept behind the cursor (stepping back).
    pub fn seek(&mut self, step_index: usize) {
        let target = step_index.min(self.total_steps);
        let here = self.cursor.step_index;
        if target == here {
            return;
        }
        if target < here && self.restore_kept(target) {
            return;
        }
        let Some(first) = self.keyframes.first() else {
            return;
        };
        if target == 0 {
            self.cursor.stepper.clone_from_dyn(&*first.stepper);
            self.cursor.step_index = 0;
            self.cursor.items_len = 0;
            self.cursor.event = None;
            self.back.clear();
            return;
        }
        // The last keyframe strictly before the target, so that at least one step is replayed and
        // the event and previous state of the target are known.
        let keyframe_index = self
            .keyframes
            .partition_point(|k| k.step < target)
            .saturating_sub(1);
        let Some(keyframe) = self.keyframes.get(keyframe_index) else {
            return;
        };
        let replay_from_cursor = keyframe.step <= here && here < target;
        if !replay_from_cursor {
            self.cursor.stepper.clone_from_dyn(&*keyframe.stepper);
            self.cursor.step_index = keyframe.step;
            self.cursor.items_len = keyframe.items_len;
            self.cursor.event = None;
            self.back.clear();
        }
        // The states kept behind the target: as many as the budget allows for this state's size,
        // and at least the previous one.
        let keep = (BACK_BUDGET_BYTES / self.cursor.stepper.state_bytes_dyn().max(1))
            .clamp(1, MAX_BACK_STATES);
        // The steps too far from the target to be kept run in one replay.
        let unkept = target.saturating_sub(keep + self.cursor.step_index);
        if unkept > 0 {
            self.back.clear();
            let replayed = self.cursor.stepper.replay_dyn(unkept);
            self.cursor.step_index += replayed.steps;
            self.cursor.items_len += replayed.items;
            self.cursor.event = replayed.event.or(self.cursor.event);
            if replayed.steps < unkept {
                return;
            }
        }
        let mut scratch = self.cursor.stepper.new_log();
        while self.cursor.step_index < target {
            if self.cursor.step_index + keep >= target {
                while self.back.len() > keep {
                    self.back.pop_front();
                }
                // The oldest kept state's allocations are reused for the newest.
                let kept = if self.back.len() == keep {
                    self.back.pop_front().map(|mut oldest| {
                        oldest.clone_from(&self.cursor);
                        oldest
                    })
                } else {
                    None
                };
                self.back
                    .push_back(kept.unwrap_or_else(|| self.cursor.clone()));
            } else {
                // Too far from the target to be kept: the kept states must have no gaps.
                self.back.clear();
            }
            scratch.clear();
            let Some(event) = self.cursor.stepper.step_dyn(scratch.as_any_mut()) else {
                break;
            };
            self.cursor.step_index += 1;
            self.cursor.items_len += scratch.len();
            self.cursor.event = Some(event);
        }
    }

    /// Makes the kept state of step `target` (before the cursor) current, when it and its previous
    /// state are kept (or the target is step 0); returns whether it did.
    fn restore_kept(&mut self, target: usize) -> bool {
        let Some(oldest) = self.back.front().map(|kept| kept.step_index) else {
            return false;
        };
        // The target's previous state must stay kept, unless there is none.
        if target < oldest || (target == oldest && target > 0) {
            return false;
        }
        while self.back.len() > 1
            && self
                .back
                .back()
                .is_some_and(|kept| kept.step_index > target)
        {
            self.back.pop_back();
        }
        match self.back.pop_back() {
            Some(kept) if kept.step_index == target => {
                self.cursor = kept;
                true
            }
            _ => {
                self.back.clear();
                false
            }
        }
    }

    /// Moves one step forward; returns whether it moved.
    pub fn step_forward(&mut self) -> bool {
        let before = self.cursor.step_index;
        self.seek(before + 1);
        self.cursor.step_index != before
    }

    /// Moves one step back; returns whether it moved.
    pub fn step_back(&mut self) -> bool {
        let before = self.cursor.step_index;
        self.seek(before.saturating_sub(1));
        self.cursor.step_index != before
    }

    /// The event of the step that produced the current state (`None` at step 0).
    pub fn event(&self) -> Option<StepEvent> {
        self.cursor.event
    }

    /// The stepper at step 0 (the first keyframe, pushed before the run and never removed).
    pub fn initial(&self) -> Option<&dyn DynStepper> {
        self.keyframes.first().map(|keyframe| &*keyframe.stepper)
    }

    /// The stepper in its current state.
    pub fn stepper(&self) -> &dyn DynStepper {
        &*self.cursor.stepper
    }

    /// Narration, variables and tables of the current state, with the variables the last step
    /// changed marked.
    pub fn info(&self) -> StepInfo {
        let mut info = self.cursor.stepper.info_dyn();
        if let Some(previous) = self
            .back
            .back()
            .filter(|kept| kept.step_index + 1 == self.cursor.step_index)
        {
            info.mark_changed_since(&previous.stepper.info_dyn());
        }
        info.tables = self.cursor.stepper.tables_dyn();
        info
    }

    /// The log of items written by the whole run.
    pub fn item_log(&self) -> &dyn ItemLog {
        &*self.items
    }

    /// How many items were written up to the current step.
    pub fn items_len(&self) -> usize {
        self.cursor.items_len
    }

    /// The scene at the current step.
    pub fn scene(&self) -> crate::Scene {
        self.cursor
            .stepper
            .scene_dyn(&*self.items, self.cursor.items_len)
    }

    /// The milestone steps of the whole run.
    pub fn milestones(&self) -> &Milestones {
        &self.milestones
    }

    /// The first milestone step after the current one, if any.
    pub fn next_milestone(&self) -> Option<usize> {
        self.milestones.next_after(self.cursor.step_index)
    }

    /// The last milestone step before the current one, or step 0.
    pub fn previous_milestone(&self) -> usize {
        self.milestones
            .previous_before(self.cursor.step_index)
            .unwrap_or(0)
    }

    /// How many keyframes the run keeps (for tests and benchmarks).
    pub fn keyframe_count(&self) -> usize {
        self.keyframes.len()
    }

    /// Bytes held by the keyframes (their steppers' own sizes, not the heap data a stepper owns),
    /// the item log and the milestone list, for memory budgets.
    pub fn approximate_bytes(&self) -> usize {
        self.keyframes.capacity() * size_of::<Keyframe>()
            + self
                .keyframes
                .iter()
                .map(|keyframe| size_of_val(keyframe.stepper.as_any()))
                .sum::<usize>()
            + self.items.capacity_bytes()
            + self.milestones.heap_bytes()
    }
}

/// Drops every other keyframe (keeping step 0's) and doubles the interval, when the keyframes
/// outgrow their budget.
fn thin(keyframes: &mut Vec<Keyframe>, state: &mut Building, built: usize) {
    let mut index = 0;
    keyframes.retain(|_| {
        index += 1;
        index % 2 == 1
    });
    state.keyframe_bytes = keyframes.iter().map(|k| k.stepper.state_bytes_dyn()).sum();
    state.keyframe_interval = state.keyframe_interval.saturating_mul(2);
    state.since_keyframe = keyframes.last().map_or(built, |k| built - k.step);
}

/// An [`AnyTimeline`] of a stepper whose type the caller knows: the stepper and its items typed.
pub struct Timeline<S> {
    run: AnyTimeline,
    stepper: PhantomData<fn() -> S>,
}

impl<S: Stepper + 'static> Timeline<S> {
    /// Runs `stepper` to the end with the default keyframe interval and step limit.
    pub fn new(stepper: S) -> Result<Self, InputError> {
        Self::with_limits(stepper, DEFAULT_KEYFRAME_INTERVAL, DEFAULT_MAX_STEPS)
    }

    /// [`AnyTimeline::with_limits`].
    pub fn with_limits(
        stepper: S,
        keyframe_interval: usize,
        max_steps: usize,
    ) -> Result<Self, InputError> {
        AnyTimeline::with_limits(Box::new(stepper), keyframe_interval, max_steps).map(Self::typed)
    }

    /// [`AnyTimeline::start`].
    pub fn start(stepper: S, keyframe_interval: usize, max_steps: usize) -> Self {
        Self::typed(AnyTimeline::start(
            Box::new(stepper),
            keyframe_interval,
            max_steps,
        ))
    }

    fn typed(run: AnyTimeline) -> Self {
        Self {
            run,
            stepper: PhantomData,
        }
    }

    /// The stepper at step 0.
    pub fn initial(&self) -> Option<&S> {
        self.run.initial()?.as_any().downcast_ref()
    }

    /// The stepper in its current state.
    pub fn stepper(&self) -> Option<&S> {
        self.run.stepper().as_any().downcast_ref()
    }

    /// Items written up to the current step, in order.
    pub fn items(&self) -> &[S::Item] {
        let all = self.all_items();
        &all[..self.run.items_len().min(all.len())]
    }

    /// Items written by the whole run.
    pub fn all_items(&self) -> &[S::Item] {
        self.run
            .item_log()
            .as_any()
            .downcast_ref::<Vec<S::Item>>()
            .map_or(&[], Vec::as_slice)
    }
}

/// The run's steps, cursor and pictures, which need no types. (Read-only: moving the cursor goes
/// through the typed methods, so that no `AnyTimeline` of another stepper type can be swapped in.)
impl<S> std::ops::Deref for Timeline<S> {
    type Target = AnyTimeline;

    fn deref(&self) -> &AnyTimeline {
        &self.run
    }
}

impl<S> Timeline<S> {
    /// [`AnyTimeline::build`].
    pub fn build(&mut self, steps: usize) -> Result<bool, InputError> {
        self.run.build(steps)
    }

    /// [`AnyTimeline::stop_building`].
    pub fn stop_building(&mut self) {
        self.run.stop_building();
    }

    /// [`AnyTimeline::seek`].
    pub fn seek(&mut self, step_index: usize) {
        self.run.seek(step_index);
    }

    /// [`AnyTimeline::step_forward`].
    pub fn step_forward(&mut self) -> bool {
        self.run.step_forward()
    }

    /// [`AnyTimeline::step_back`].
    pub fn step_back(&mut self) -> bool {
        self.run.step_back()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Milestone, Scene};

    /// Writes `0..n`, every third step a milestone, narrating its counter.
    #[derive(Clone)]
    struct Counter {
        at: usize,
        n: usize,
    }

    impl Stepper for Counter {
        type Item = usize;
        fn step(&mut self, out: &mut Vec<usize>) -> Option<StepEvent> {
            if self.at == self.n {
                return None;
            }
            self.at += 1;
            if self.at.is_multiple_of(3) {
                out.push(self.at);
                Some(StepEvent::new(1_u16, Milestone::Write))
            } else {
                Some(StepEvent::new(0_u16, Milestone::Line))
            }
        }
        fn info(&self) -> StepInfo {
            StepInfo::new(format!("at {}", self.at)).var("at", self.at as i64)
        }
        fn scene(&self, _items: &[usize]) -> Scene {
            Scene::default()
        }
    }

    fn timeline(n: usize, interval: usize) -> Timeline<Counter> {
        Timeline::with_limits(Counter { at: 0, n }, interval, 10_000).expect("small run")
    }

    #[test]
    fn every_seek_matches_a_fresh_replay() {
        for interval in [1, 2, 5, 7, 64] {
            let mut t = timeline(40, interval);
            assert_eq!(t.total_steps(), 40);
            for target in [0, 40, 3, 17, 16, 15, 33, 34, 1, 0, 39, 40, 41, 7] {
                t.seek(target);
                let expected = target.min(40);
                assert_eq!(t.step_index(), expected);
                assert_eq!(t.stepper().expect("a counter").at, expected);
                assert_eq!(t.items().len(), expected / 3);
                assert_eq!(t.event().is_some(), expected > 0);
                if expected > 0 {
                    let line = u16::from(expected.is_multiple_of(3));
                    assert_eq!(t.event().map(|e| e.line), Some(line));
                    assert!(t.info().vars[0].changed);
                }
            }
        }
    }

    #[test]
    fn stepping_and_milestones() {
        let mut t = timeline(10, 4);
        assert!(!t.step_back());
        assert_eq!(t.next_milestone(), Some(3));
        t.seek(3);
        assert_eq!(t.next_milestone(), Some(6));
        assert_eq!(t.previous_milestone(), 0);
        t.seek(7);
        assert_eq!(t.previous_milestone(), 6);
        assert!(t.step_forward());
        assert_eq!(t.step_index(), 8);
        t.seek(10);
        assert!(t.is_finished());
        assert!(!t.step_forward());
        assert_eq!(t.next_milestone(), None);
    }

    #[test]
    fn a_run_built_in_slices_equals_the_run_built_at_once() {
        for (interval, chunk) in [(1, 1), (4, 3), (7, 5), (64, 2), (5, 1000)] {
            let whole = timeline(100, interval);
            let mut in_slices = Timeline::start(Counter { at: 0, n: 100 }, interval, 10_000);
            let mut slices = 0;
            // While it is built, the cursor moves over the part built so far.
            while !in_slices.build(chunk).expect("small run") {
                slices += 1;
                assert!(!in_slices.is_complete());
                let built = in_slices.total_steps();
                assert!(
                    built >= slices.min(100),
                    "{built} steps after {slices} slices"
                );
                in_slices.seek(usize::MAX);
                assert_eq!(in_slices.step_index(), built);
                assert_eq!(in_slices.stepper().expect("a counter").at, built);
            }
            assert!(in_slices.is_complete() && !in_slices.was_cut());
            assert_eq!(in_slices.total_steps(), whole.total_steps());
            assert_eq!(in_slices.all_items(), whole.all_items());
            for step in 0..=100 {
                assert_eq!(
                    in_slices.milestones().contains(step),
                    whole.milestones().contains(step)
                );
            }
            for target in [0, 100, 37, 36, 99, 1, 50] {
                in_slices.seek(target);
                assert_eq!(in_slices.stepper().expect("a counter").at, target);
                assert_eq!(in_slices.items().len(), target / 3);
            }
        }
    }

    #[test]
    fn stopping_a_build_cuts_the_run_where_it_is() {
        let mut t = Timeline::start(Counter { at: 0, n: 1000 }, 16, 10_000);
        assert!(!t.build(100).expect("small run"));
        t.stop_building();
        assert!(t.is_complete() && t.was_cut());
        let built = t.total_steps();
        assert!((100..1000).contains(&built), "{built}");
        assert!(t.build(100).expect("nothing left to build"));
        assert_eq!(t.total_steps(), built);
        t.seek(usize::MAX);
        assert!(t.is_finished());
    }

    /// A [`Counter`] that tallies the steps executed by all its clones.
    #[derive(Clone)]
    struct Tallied {
        counter: Counter,
        calls: std::rc::Rc<std::cell::Cell<usize>>,
    }

    impl Stepper for Tallied {
        type Item = usize;
        fn step(&mut self, out: &mut Vec<usize>) -> Option<StepEvent> {
            self.calls.set(self.calls.get() + 1);
            self.counter.step(out)
        }
        fn info(&self) -> StepInfo {
            self.counter.info()
        }
        fn scene(&self, items: &[usize]) -> Scene {
            self.counter.scene(items)
        }
    }

    #[test]
    fn stepping_back_restores_kept_states_without_replaying() {
        let calls = std::rc::Rc::default();
        let stepper = Tallied {
            counter: Counter { at: 0, n: 1000 },
            calls: std::rc::Rc::clone(&calls),
        };
        let mut t = Timeline::with_limits(stepper, 256, 10_000).expect("small run");
        t.seek(900);
        let replayed = calls.get();
        let mut back_steps = 0;
        let mut replays = 0;
        while t.step_index() > 0 {
            let before = calls.get();
            assert!(t.step_back());
            back_steps += 1;
            if calls.get() > before {
                replays += 1;
            }
            // The same state, items, event and changed marks as a fresh replay.
            let at = t.step_index();
            assert_eq!(t.stepper().expect("a counter").counter.at, at);
            assert_eq!(t.items().len(), at / 3);
            assert_eq!(t.event().is_some(), at > 0);
            if at > 0 {
                assert!(t.info().vars[0].changed, "step {at}");
            }
        }
        assert_eq!(back_steps, 900);
        // One replay refills the kept states for the next MAX_BACK_STATES - 1 steps back.
        assert!(
            replays <= 900 / (MAX_BACK_STATES - 1) + 1,
            "{replays} replays for 900 steps back ({replayed} steps to reach 900)"
        );
        // Forward again, then back: the states kept on the way forward are used.
        t.seek(500);
        let before = calls.get();
        for _ in 0..10 {
            assert!(t.step_back());
        }
        assert_eq!(calls.get(), before, "stepping back after stepping forward");
        assert_eq!(t.stepper().expect("a counter").counter.at, 490);
        // A jump back beyond the kept states replays from a keyframe.
        t.seek(100);
        assert_eq!(t.stepper().expect("a counter").counter.at, 100);
        assert!(t.info().vars[0].changed);
    }

    #[test]
    fn keyframes_outgrowing_their_budget_are_thinned() {
        let state = size_of::<Counter>();
        for budget_states in [3, 4, 10] {
            let mut t = Timeline::start(Counter { at: 0, n: 5000 }, 4, 10_000);
            if let Some(building) = t.run.building.as_mut() {
                building.keyframe_budget = budget_states * state;
            }
            while !t.build(37).expect("small run") {
                assert!(
                    t.keyframe_count() <= budget_states + 1,
                    "{} keyframes for a budget of {budget_states}",
                    t.keyframe_count()
                );
            }
            assert!(t.keyframe_count() <= budget_states + 1);
            // Keyframes still start at step 0, and every seek matches a fresh replay.
            assert_eq!(t.keyframes[0].step, 0);
            for target in [5000, 0, 4999, 2500, 1, 3333, 17] {
                t.seek(target);
                assert_eq!(t.stepper().expect("a counter").at, target);
                assert_eq!(t.items().len(), target / 3);
            }
        }
    }

    #[test]
    fn too_long_runs_are_refused() {
        let error = Timeline::with_limits(Counter { at: 0, n: 100 }, 8, 99).err();
        assert_eq!(error, Some(InputError::TooManySteps { limit: 99 }));
    }
}
