//! One view per registered algorithm: its current input, its run, and what the canvas and the
//! input panel do with them.
//!
//! Views are made from `stepwise_algorithms::registry()`, the only list of algorithms; nothing in
//! the app knows an algorithm by name. Everything an input editor, a drag handle or a share link
//! needs comes from the input's own description ([`stepwise_core::Edit`]).

use std::rc::Rc;
use std::time::Duration;

use egui::Ui;
use stepwise_core::edit::{Click, Drag, Fingerprint, Handle, Handles};
use stepwise_core::{Algorithm, AnyInput, DVec2, InputError, Link, Meta, Run, Scene, StepInfo};
use web_time::Instant;

use crate::editor::{EguiEditor, presets_ui};

/// How long a new run is built before it is shown: most runs are complete by then. A longer run
/// goes on building [`BUILD_PER_FRAME`] per frame, playable as far as it is built.
pub const BUILD_AT_ONCE: Duration = Duration::from_millis(30);

/// How long each frame builds a run that is not complete, so that frames keep coming.
pub const BUILD_PER_FRAME: Duration = Duration::from_millis(8);

/// An algorithm with its input and the run of that input.
pub struct View {
    algorithm: Box<dyn Algorithm>,
    input: Box<dyn AnyInput>,
    /// The input's values, to tell whether an edit changed it.
    fingerprint: Fingerprint,
    /// The run, started when the view is first shown (`None` before): opening the page starts
    /// one run, not one per algorithm.
    run: Option<Result<Box<dyn Run>, String>>,
    /// The scene, info and handles of the step last shown: idle frames, panning and zooming
    /// redraw them without asking the stepper again.
    shown: Option<Shown>,
    /// A step asked for (by a link, or kept across an edit) that the run has not reached yet.
    pending_step: Option<usize>,
}

/// Builds `run` for about `budget` (in slices sized to the time they take); returns whether the
/// run is complete.
pub fn build_for(run: &mut dyn Run, budget: Duration) -> Result<bool, InputError> {
    let start = Instant::now();
    let mut slice: usize = 4096;
    loop {
        let slice_start = Instant::now();
        if run.build(slice)? {
            return Ok(true);
        }
        if start.elapsed() >= budget {
            return Ok(false);
        }
        // Aim for slices of about a quarter of the budget.
        let took = slice_start.elapsed().as_secs_f64().max(1e-6);
        let wanted = slice as f64 * budget.as_secs_f64() / 4.0 / took;
        slice = (wanted as usize).clamp(256, 1 << 22);
    }
}

/// Validates `input` and builds its run for up to [`BUILD_AT_ONCE`].
fn begin(input: &dyn AnyInput) -> Result<Box<dyn Run>, String> {
    let mut run = input.start_building().map_err(|e| e.to_string())?;
    build_for(run.as_mut(), BUILD_AT_ONCE).map_err(|e| e.to_string())?;
    Ok(run)
}

/// What a step looks like, kept while the step and the input stay.
#[derive(Clone)]
pub struct Shown {
    /// The step.
    pub step: usize,
    /// Its picture.
    pub scene: Rc<Scene>,
    /// Its narration, variables and tables.
    pub info: Rc<StepInfo>,
    /// The input's drag handles.
    pub handles: Rc<Vec<Handle>>,
}

impl View {
    /// The view of `algorithm` with its example input, at step 0.
    pub fn new(algorithm: Box<dyn Algorithm>) -> Self {
        let mut input = algorithm.example();
        Self {
            fingerprint: Fingerprint::of(&mut *input),
            run: None,
            input,
            algorithm,
            shown: None,
            pending_step: None,
        }
    }

    /// The steps built so far while the run is still being built; `None` when it is complete.
    pub fn building(&self) -> Option<usize> {
        self.run()
            .filter(|run| !run.is_complete())
            .map(Run::total_steps)
    }

    /// Builds the run further for about `budget`, and moves to a pending step once it is built.
    /// Returns a notice for the player (the run hit the step limit; a link's step lies past the
    /// end).
    pub fn build_slice(&mut self, budget: Duration) -> Option<String> {
        self.started();
        let run = self.run.as_mut()?.as_deref_mut().ok()?;
        let mut notice = None;
        if !run.is_complete()
            && let Err(error) = build_for(run, budget)
        {
            notice = Some(format!(
                "{error}; the run stops at step {}.",
                run.total_steps()
            ));
        }
        if let Some(step) = self.pending_step {
            let total = run.total_steps();
            if step <= total {
                run.seek(step);
                self.pending_step = None;
            } else if run.is_complete() {
                run.seek(total);
                self.pending_step = None;
                notice.get_or_insert(format!(
                    "The link's step {step} is past the end of this run ({total}); showing the last step."
                ));
            }
        }
        notice
    }

    /// Stops building the run: it ends at the steps built so far. Returns the notice to show.
    pub fn stop_building(&mut self) -> Option<String> {
        let run = self.run.as_mut()?.as_deref_mut().ok()?;
        if run.is_complete() {
            return None;
        }
        run.stop_building();
        self.pending_step = None;
        Some(format!(
            "Stopped building: this run ends at step {} (change the input to build it again).",
            run.total_steps()
        ))
    }

    /// Moves to `step` once the run is built that far (now, if it is).
    pub fn seek_when_built(&mut self, step: usize) {
        if let Some(run) = self.run_mut() {
            run.seek(step);
            if run.step_index() != step && !run.is_complete() {
                self.pending_step = Some(step);
            }
        }
    }

    /// The current step's scene, info and handles: computed once per step shown, and again only
    /// when the step or the input changes.
    pub fn shown(&mut self) -> Option<Shown> {
        self.started();
        let step = self.run()?.step_index();
        if let Some(shown) = self.shown.as_ref().filter(|shown| shown.step == step) {
            return Some(shown.clone());
        }
        let (scene, info) = self.run()?.shown();
        let shown = Shown {
            step,
            scene: Rc::new(scene),
            info: Rc::new(info),
            handles: Rc::new(self.handles()),
        };
        self.shown = Some(shown.clone());
        Some(shown)
    }

    /// The algorithm's identity.
    pub fn meta(&self) -> Meta {
        self.algorithm.meta()
    }

    /// The run for the current input, unless the input is invalid.
    pub fn run(&self) -> Option<&dyn Run> {
        self.run.as_ref()?.as_deref().ok()
    }

    /// The run, mutable (to seek).
    pub fn run_mut(&mut self) -> Option<&mut (dyn Run + 'static)> {
        self.started().as_deref_mut().ok()
    }

    /// The run, started now if it was not yet.
    fn started(&mut self) -> &mut Result<Box<dyn Run>, String> {
        self.run.get_or_insert_with(|| begin(&*self.input))
    }

    /// Why the current input was refused.
    pub fn error(&self) -> Option<&str> {
        self.run.as_ref()?.as_ref().err().map(String::as_str)
    }

    /// The share link of the current input at `step`.
    pub fn link(&self, step: Option<usize>) -> Link {
        Link::of(self.meta().id, &mut *self.input.clone(), step)
    }

    /// Takes the input from a share link; on error the view keeps its input.
    ///
    /// A texture naming an image that is not open here (a link carries an image's name, not its
    /// pixels) becomes the script's line texture, so that the link's other settings still open;
    /// the names of such images are returned.
    pub fn apply_link(&mut self, link: &Link) -> Result<Vec<String>, String> {
        if link.params.is_empty() {
            // A bare `#id` opens the algorithm with the input it has.
            return self
                .started()
                .as_ref()
                .map(|_| Vec::new())
                .map_err(Clone::clone);
        }
        let mut input = self
            .algorithm
            .input_from_link(link)
            .map_err(|e| e.to_string())?;
        let missing = crate::images::forget_missing_images(&mut *input);
        // Validate before replacing, so a bad link leaves the view as it was.
        let run = begin(&*input)?;
        self.fingerprint = Fingerprint::of(&mut *input);
        self.input = input;
        self.run = Some(Ok(run));
        self.shown = None;
        self.pending_step = None;
        Ok(missing)
    }

    /// Replaces the input and reruns, keeping the current step where the new run is long enough.
    /// Returns whether the input changed.
    fn set_input(&mut self, mut input: Box<dyn AnyInput>) -> bool {
        let fingerprint = Fingerprint::of(&mut *input);
        if fingerprint == self.fingerprint && !matches!(self.run, Some(Err(_))) {
            return false;
        }
        self.replace_input(input, fingerprint);
        true
    }

    /// Replaces the input and reruns, also when it reads the same (an image of the same name
    /// opened again).
    fn replace_input(&mut self, input: Box<dyn AnyInput>, fingerprint: Fingerprint) {
        let step = self.run().map_or(0, Run::step_index);
        self.run = Some(begin(&*input));
        self.input = input;
        self.fingerprint = fingerprint;
        self.shown = None;
        self.pending_step = None;
        self.seek_when_built(step);
    }

    /// Makes the open image `name` the input's texture (its first texture field). Returns the
    /// label of that field ("texture", "bump map of the pictures"), if the input takes one.
    pub fn use_image(&mut self, name: &str) -> Option<&'static str> {
        let mut input = self.input.clone();
        let label = crate::images::UseImage::apply(&mut *input, name)?;
        let fingerprint = Fingerprint::of(&mut *input);
        self.replace_input(input, fingerprint);
        Some(label)
    }

    /// The draggable points of the input.
    pub fn handles(&self) -> Vec<Handle> {
        Handles::of(&mut *self.input.clone())
    }

    /// Drags handle `index` to `world`; returns whether the input changed (and the run restarted).
    pub fn drag_handle(&mut self, index: usize, world: DVec2) -> bool {
        let mut input = self.input.clone();
        Drag::apply(&mut *input, index, world);
        self.set_input(input)
    }

    /// A click on the canvas background: sets the input's picked point (the chart's colour) when
    /// the input then still starts. Returns whether the input changed, or why the point clicked
    /// cannot be picked (a pixel off the textured patch), the input then unchanged.
    pub fn click(&mut self, world: DVec2) -> Result<bool, String> {
        let mut input = self.input.clone();
        if !Click::apply(&mut *input, world) {
            return Ok(false);
        }
        if let Err(error) = input.start_building() {
            return Err(error.to_string());
        }
        let changed = self.set_input(input);
        // A click that picks a pixel of a ray caster opens the run at that pixel's ray, also when
        // the same pixel is clicked again.
        if let Some(step) = self.input.focus_step() {
            self.seek_when_built(step);
        }
        Ok(changed)
    }

    /// The preset row and the input's fields; returns whether the input changed.
    pub fn input_ui(&mut self, ui: &mut Ui) -> bool {
        let mut input = self.input.clone();
        let mut changed = false;
        if let Some(preset) = presets_ui(ui, &self.algorithm.presets()) {
            input = preset;
            changed = true;
        }
        let mut editor = EguiEditor::new(ui, self.meta().id);
        input.edit(&mut editor);
        changed |= editor.changed;
        changed && self.set_input(input)
    }

    /// Goes back to the example input.
    pub fn reset_input(&mut self) {
        self.set_input(self.algorithm.example());
    }
}

/// Every view, in the registry's order (the order of the script).
pub fn registry() -> Vec<View> {
    stepwise_algorithms::registry()
        .into_iter()
        .map(View::new)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use stepwise_core::edit::{Along, FieldSchema, Place};

    /// The link of the view's input reads back to the same input and is written the same way.
    fn assert_link_round_trips(view: &mut View, what: &str) {
        let link = view.link(Some(2));
        let parsed = Link::parse(&link.to_hash())
            .expect("parses")
            .expect("a link");
        let before = view.input.to_json();
        view.reset_input();
        view.apply_link(&parsed)
            .unwrap_or_else(|e| panic!("{} {what}: {e}", view.meta().id));
        assert_eq!(view.input.to_json(), before, "{} {what}", view.meta().id);
        assert_eq!(view.link(Some(2)), link, "{} {what}", view.meta().id);
    }

    #[test]
    fn link_round_trips_for_every_preset_and_random_inputs() {
        // A small linear congruential generator: the same "random" inputs every run.
        let mut seed: u64 = 0x5eed;
        let mut random = move || {
            seed = seed
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (seed >> 33) as f64 / f64::from(1u32 << 31)
        };
        let (mut presets, mut dragged) = (0, 0);
        for mut view in registry() {
            // The presets, and the example (algorithms without presets have only that).
            let mut starts = view.algorithm.presets();
            starts.push(("example", view.algorithm.example()));
            for (name, preset) in starts {
                view.set_input(preset);
                assert_link_round_trips(&mut view, name);
                presets += 1;
                // Inputs no preset has: its handles dragged to random places nearby.
                for round in 0..4 {
                    let handles = view.handles();
                    if handles.is_empty() {
                        break;
                    }
                    let index = (random() * handles.len() as f64) as usize % handles.len();
                    let offset = DVec2::new(random() - 0.5, random() - 0.5) * 8.0;
                    view.drag_handle(index, handles[index].at + offset);
                    if view.run().is_some() {
                        assert_link_round_trips(&mut view, &format!("{name}, drag {round}"));
                        dragged += 1;
                    }
                }
            }
        }
        assert!(
            presets > 80 && dragged > 150,
            "{presets} presets, {dragged} dragged inputs"
        );
    }

    /// Where a drag by `delta` must put a handle: the pointer snapped to its field's grid in the
    /// field's own units, or, for a length, the pointer's distance along its axis.
    fn expected_position(field: &FieldSchema, at: DVec2, delta: DVec2) -> DVec2 {
        let snap = |v: f64| {
            let [min, max] = field.range.expect("a number field");
            let v = field.snap.map_or(v, |s| (v / s).round() * s);
            v.clamp(min, max)
        };
        let world = at + delta;
        match field.handle.expect("a handle") {
            Place::Point { scale, .. } => {
                DVec2::new(snap(world.x / scale) * scale, snap(world.y / scale) * scale)
            }
            Place::Plan { .. } => DVec2::new(snap(world.x), -snap(-world.y)),
            Place::Length { along, .. } => match along {
                Along::X => DVec2::new(at.x + snap(delta.x), at.y),
                Along::Y => DVec2::new(at.x, at.y + snap(delta.y)),
            },
            Place::Rect | Place::Vertices { .. } => DVec2::new(snap(world.x), snap(world.y)),
        }
    }

    /// The field a handle belongs to, by its name.
    fn field_of<'a>(schema: &'a [FieldSchema], name: &str) -> &'a FieldSchema {
        let rect = name
            .strip_suffix(" min")
            .or_else(|| name.strip_suffix(" max"));
        schema
            .iter()
            .find(|field| match field.handle {
                Some(Place::Rect) => rect == Some(field.label),
                Some(Place::Vertices { prefix }) => {
                    let suffix = name.strip_prefix(prefix).unwrap_or("");
                    if prefix.is_empty() {
                        suffix.len() == 1 && suffix.chars().all(|c| c.is_ascii_uppercase())
                    } else {
                        !suffix.is_empty() && suffix.chars().all(|c| c.is_ascii_digit())
                    }
                }
                Some(_) => field.label == name,
                None => false,
            })
            .unwrap_or_else(|| panic!("no field for handle {name}"))
    }

    #[test]
    fn dragging_a_handle_moves_it_to_the_snapped_pointer() {
        let mut moved_handles = 0;
        for mut view in registry() {
            let id = view.meta().id;
            let schema = view.algorithm.schema();
            let count = view.handles().len();
            for index in 0..count {
                view.reset_input();
                let handle = view.handles()[index].clone();
                // Away from the window's other corner, so that the rectangle stays whole; a step
                // off every snap grid, so snapping shows.
                let delta = if handle.name.ends_with(" min") {
                    DVec2::new(-3.1, -5.9)
                } else {
                    DVec2::new(3.1, 5.9)
                };
                let field = field_of(&schema, &handle.name);
                let expected = expected_position(field, handle.at, delta);
                assert!(
                    view.drag_handle(index, handle.at + delta),
                    "{id} {}",
                    handle.name
                );
                let moved = &view.handles()[index];
                assert!(
                    moved.at.distance(expected) < 1e-9,
                    "{id} {}: at {:?}, expected {expected:?}",
                    handle.name,
                    moved.at
                );
                assert!(moved.at != handle.at, "{id} {} did not move", handle.name);
                moved_handles += 1;
            }
            // The example's handles moved one at a time leave a valid input for the last one.
            view.reset_input();
            if let Some(last) = count.checked_sub(1) {
                let at = view.handles()[last].at;
                view.drag_handle(last, at + DVec2::new(2.0, 3.0));
                assert!(view.run().is_some(), "{id}: {:?}", view.error());
            }
        }
        assert!(moved_handles > 40, "{moved_handles}");
    }
}
