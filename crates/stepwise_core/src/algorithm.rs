//! Algorithms as registry entries: typed specs and their object-safe faces.

use std::marker::PhantomData;

use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::edit::{Edit, Editor, FieldSchema, LinkReader, Schema};
use crate::link::Link;
use crate::stepper::DynStepper;
#[cfg(feature = "json")]
use crate::stepper::ItemLog;
use crate::timeline::AnyTimeline;
use crate::{
    DEFAULT_KEYFRAME_INTERVAL, DEFAULT_MAX_STEPS, InputError, Listing, Milestones, Scene,
    StepEvent, StepInfo, Stepper,
};

/// A chapter of the lecture script: the sidebar groups algorithms by it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Chapter {
    /// The chapter's number in the script.
    pub number: u8,
    /// Its title.
    pub title: &'static str,
}

impl std::fmt::Display for Chapter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} {}", self.number, self.title)
    }
}

/// Written as the CLI has always printed it: `"6 Scan conversion"`.
impl Serialize for Chapter {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

/// What the registry, the CLI and the app know about an algorithm before running it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Meta {
    /// Stable identifier used on the command line and in share links, e.g. `line.bresenham`.
    pub id: &'static str,
    /// Human-readable title.
    pub title: &'static str,
    /// The lecture script's section, e.g. `6.1.2`.
    pub section: &'static str,
    /// The script's chapter, for grouping in the sidebar.
    pub chapter: Chapter,
}

/// A typed algorithm: its input, its stepper, its listing and how its items become output.
///
/// Implement this once per algorithm and register `Registered::<MyAlgorithm>::boxed()`.
pub trait AlgorithmSpec: Send + Sync + 'static {
    /// The input as JSON sees it (`#[serde(deny_unknown_fields)]` keeps typos from going unnoticed).
    type Input: Serialize + DeserializeOwned + Clone + Edit + 'static;
    /// The state machine.
    type Stepper: Stepper + 'static;

    /// Identity and section.
    const META: Meta;

    /// An input that shows the algorithm well; `describe` prints it and the app opens with it.
    fn example_input() -> Self::Input;

    /// Inputs that show the algorithm's cases, each with a short name: the app's preset row, the
    /// golden pictures and the CLI tests take them from here.
    fn presets() -> Vec<(&'static str, Self::Input)> {
        Vec::new()
    }

    /// The pseudocode the stepper's events index into; it may depend on the input (a variant can
    /// change lines), and `describe` shows the one for the example input.
    fn listing(input: &Self::Input) -> Listing;

    /// Validates the input (naming the field at fault) and builds the stepper at step 0.
    fn stepper(input: &Self::Input) -> Result<Self::Stepper, InputError>;

    /// The result as of the items written so far. Outputs for growing prefixes of the items must be
    /// prefixes of the final output.
    fn output(input: &Self::Input, items: &[<Self::Stepper as Stepper>::Item])
    -> serde_json::Value;

    /// The step to show after a click on the canvas set the input's picked point, if any: a
    /// ray caster's pixel clicked on its image opens the run at that pixel's ray. The app asks
    /// only after a click; links keep their own step.
    fn focus_step(_input: &Self::Input) -> Option<usize> {
        None
    }
}

/// One step of a run as the CLI's `--events` prints it.
#[cfg(feature = "json")]
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EventRecord {
    /// The step's index (1-based: the state after this many steps).
    pub step: usize,
    /// Listing line executed.
    pub line: u16,
    /// Milestone level: 0 line, 1 write, 2 phase.
    pub milestone: u8,
    /// What the step did.
    pub narration: String,
    /// All variables after the step, in listing order.
    pub variables: serde_json::Map<String, serde_json::Value>,
    /// Names of the variables the step changed.
    pub changed: Vec<&'static str>,
}

/// An algorithm's input behind a trait object: it can be edited by any [`Editor`], written as
/// JSON and started ([`AnyInput::start`]).
pub trait AnyInput: Edit {
    /// Identity of the algorithm.
    fn meta(&self) -> Meta;
    /// The input as JSON.
    #[cfg(feature = "json")]
    fn to_json(&self) -> serde_json::Value;
    /// The pseudocode for this input.
    fn listing(&self) -> Listing;
    /// Validates the input (naming the field at fault) and builds the stepper at step 0.
    fn stepper(&self) -> Result<Box<dyn DynStepper>, InputError>;
    /// The result as of the first `items_len` items of `items`, the log of a run of this input.
    #[cfg(feature = "json")]
    fn output(&self, items: &dyn ItemLog, items_len: usize) -> serde_json::Value;
    /// A copy.
    fn boxed_clone(&self) -> Box<dyn AnyInput>;
    /// [`AlgorithmSpec::focus_step`].
    fn focus_step(&self) -> Option<usize>;
}

/// Starting runs: written once here rather than as provided trait methods, which would be
/// compiled once per algorithm.
impl dyn AnyInput + '_ {
    /// Validates the input and runs it.
    pub fn start(&self) -> Result<Box<dyn Run>, InputError> {
        let timeline = AnyTimeline::with_limits(
            self.stepper()?,
            DEFAULT_KEYFRAME_INTERVAL,
            DEFAULT_MAX_STEPS,
        )?;
        Ok(Box::new(AnyRun {
            input: self.boxed_clone(),
            timeline,
        }))
    }

    /// Validates the input and begins its run at step 0, to be built a slice at a time with
    /// [`Run::build`] (the app does, so that a long run never freezes it).
    pub fn start_building(&self) -> Result<Box<dyn Run>, InputError> {
        let timeline = AnyTimeline::start(
            self.stepper()?,
            DEFAULT_KEYFRAME_INTERVAL,
            DEFAULT_MAX_STEPS,
        );
        Ok(Box::new(AnyRun {
            input: self.boxed_clone(),
            timeline,
        }))
    }
}

impl Clone for Box<dyn AnyInput> {
    fn clone(&self) -> Self {
        self.boxed_clone()
    }
}

/// A typed input of the algorithm `T`.
struct TypedInput<T: AlgorithmSpec>(T::Input);

impl<T: AlgorithmSpec> Edit for TypedInput<T> {
    fn edit(&mut self, editor: &mut dyn Editor) {
        self.0.edit(editor);
    }
}

impl<T: AlgorithmSpec> AnyInput for TypedInput<T> {
    fn meta(&self) -> Meta {
        T::META
    }

    #[cfg(feature = "json")]
    fn to_json(&self) -> serde_json::Value {
        serde_json::to_value(&self.0).unwrap_or_default()
    }

    fn listing(&self) -> Listing {
        T::listing(&self.0)
    }

    fn stepper(&self) -> Result<Box<dyn DynStepper>, InputError> {
        Ok(Box::new(T::stepper(&self.0)?))
    }

    #[cfg(feature = "json")]
    fn output(&self, items: &dyn ItemLog, items_len: usize) -> serde_json::Value {
        let items: &[<T::Stepper as Stepper>::Item] = items
            .as_any()
            .downcast_ref::<Vec<_>>()
            .map_or(&[], |items| &items[..items_len.min(items.len())]);
        T::output(&self.0, items)
    }

    fn boxed_clone(&self) -> Box<dyn AnyInput> {
        Box::new(Self(self.0.clone()))
    }

    fn focus_step(&self) -> Option<usize> {
        T::focus_step(&self.0)
    }
}

/// A registry entry: an algorithm behind a trait object.
pub trait Algorithm: Send + Sync {
    /// Identity and section.
    fn meta(&self) -> Meta;
    /// The pseudocode.
    fn listing(&self) -> Listing;
    /// The example input.
    fn example(&self) -> Box<dyn AnyInput>;
    /// The presets, each with its name.
    fn presets(&self) -> Vec<(&'static str, Box<dyn AnyInput>)>;
    /// Reads an input from JSON, which must be an object of the algorithm's input fields (the
    /// fields are checked; the values are validated when the input starts).
    #[cfg(feature = "json")]
    fn input(&self, json: &serde_json::Value) -> Result<Box<dyn AnyInput>, InputError>;
}

/// What every algorithm does the same way: written once here rather than as provided trait
/// methods, which would be compiled once per algorithm.
impl dyn Algorithm + '_ {
    /// The example input as JSON.
    #[cfg(feature = "json")]
    pub fn example_input(&self) -> serde_json::Value {
        self.example().to_json()
    }

    /// Reads an input from a share link's parameters: the example input with the link's fields.
    pub fn input_from_link(&self, link: &Link) -> Result<Box<dyn AnyInput>, InputError> {
        let mut input = self.example();
        LinkReader::read(&link.params, &mut *input).map_err(InputError::Link)?;
        Ok(input)
    }

    /// The input's fields, with their kinds and ranges.
    pub fn schema(&self) -> Vec<FieldSchema> {
        Schema::of(&mut *self.example())
    }

    /// Parses JSON text and starts a run.
    #[cfg(feature = "json")]
    pub fn start_text(&self, text: &str) -> Result<Box<dyn Run>, InputError> {
        let value: serde_json::Value =
            serde_json::from_str(text).map_err(|error| InputError::Syntax(error.to_string()))?;
        self.start(&value)
    }

    /// Starts a run from a JSON value, which must be an object of the algorithm's input fields.
    #[cfg(feature = "json")]
    pub fn start(&self, input: &serde_json::Value) -> Result<Box<dyn Run>, InputError> {
        self.input(input)?.start()
    }
}

/// A run of an algorithm behind a trait object: a [`Timeline`] with its input.
pub trait Run {
    /// Identity of the algorithm.
    fn meta(&self) -> Meta;
    /// The pseudocode.
    fn listing(&self) -> Listing;
    /// The validated input, as JSON.
    #[cfg(feature = "json")]
    fn input(&self) -> serde_json::Value;
    /// Steps in the whole run (in the part built so far while it is being built).
    fn total_steps(&self) -> usize;
    /// Builds about `steps` more steps of a run begun with [`AnyInput::start_building`]; returns
    /// whether the run is complete. Refuses a run over the step limit (keeping what was built).
    fn build(&mut self, steps: usize) -> Result<bool, InputError>;
    /// Whether the whole run is built (or building was stopped).
    fn is_complete(&self) -> bool;
    /// Stops building: the run ends at the steps built so far.
    fn stop_building(&mut self);
    /// Whether the run ends before the algorithm did (stopped, or over the step limit).
    fn was_cut(&self) -> bool;
    /// The current step.
    fn step_index(&self) -> usize;
    /// Moves to a step (clamped to the run).
    fn seek(&mut self, step_index: usize);
    /// The event of the step that led to the current state.
    fn event(&self) -> Option<StepEvent>;
    /// Narration and variables now.
    fn info(&self) -> StepInfo;
    /// The picture now, captioned with the narration.
    fn scene(&self) -> Scene;
    /// The picture and the info now, each computed once (the app shows both every frame).
    fn shown(&self) -> (Scene, StepInfo);
    /// The picture now with the step's tables as panels beside it (exports with tables).
    fn scene_with_tables(&self) -> Scene {
        let (mut scene, info) = self.shown();
        scene
            .panels
            .extend(info.tables.into_iter().map(crate::Panel::Table));
        scene
    }
    /// The result as of the current step.
    #[cfg(feature = "json")]
    fn output(&self) -> serde_json::Value;
    /// Milestone steps of the whole run.
    fn milestones(&self) -> &Milestones;
    /// The first milestone after the current step.
    fn next_milestone(&self) -> Option<usize>;
    /// The last milestone before the current step, or 0.
    fn previous_milestone(&self) -> usize;
    /// Every step of the run, described (from a fresh replay; the cursor does not move).
    #[cfg(feature = "json")]
    fn events(&self) -> Vec<EventRecord> {
        self.events_through(usize::MAX)
    }
    /// The records of steps `1..=last_step` (of the whole run when it is shorter): the work is
    /// proportional to the steps asked for.
    #[cfg(feature = "json")]
    fn events_through(&self, last_step: usize) -> Vec<EventRecord>;
}

/// Turns an [`AlgorithmSpec`] into a registry entry.
pub struct Registered<T>(PhantomData<fn() -> T>);

impl<T: AlgorithmSpec> Registered<T> {
    /// The entry, boxed for a `Vec<Box<dyn Algorithm>>`.
    pub fn boxed() -> Box<dyn Algorithm> {
        Box::new(Self(PhantomData))
    }

    /// Validates a typed input and runs it.
    pub fn run(input: T::Input) -> Result<Box<dyn Run>, InputError> {
        (&TypedInput::<T>(input) as &dyn AnyInput).start()
    }
}

impl<T: AlgorithmSpec> Algorithm for Registered<T> {
    fn meta(&self) -> Meta {
        T::META
    }

    fn listing(&self) -> Listing {
        T::listing(&T::example_input())
    }

    fn example(&self) -> Box<dyn AnyInput> {
        Box::new(TypedInput::<T>(T::example_input()))
    }

    fn presets(&self) -> Vec<(&'static str, Box<dyn AnyInput>)> {
        T::presets()
            .into_iter()
            .map(|(name, input)| (name, Box::new(TypedInput::<T>(input)) as Box<dyn AnyInput>))
            .collect()
    }

    #[cfg(feature = "json")]
    fn input(&self, input: &serde_json::Value) -> Result<Box<dyn AnyInput>, InputError> {
        if !input.is_object() {
            return Err(InputError::field(
                "input",
                "must be a JSON object such as the example input",
            ));
        }
        let input: T::Input = serde_path_to_error::deserialize(input).map_err(input_error)?;
        Ok(Box::new(TypedInput::<T>(input)))
    }
}

/// Maps a serde error with its path to an [`InputError`] that names the field.
#[cfg(feature = "json")]
fn input_error(error: serde_path_to_error::Error<serde_json::Error>) -> InputError {
    let path = error.path().to_string();
    let inner = error.into_inner();
    if inner.is_syntax() || inner.is_eof() {
        return InputError::Syntax(inner.to_string());
    }
    let mut problem = inner.to_string();
    // serde_json appends the position; the field path already says where.
    if let Some(at) = problem.rfind(" at line ") {
        problem.truncate(at);
    }
    let problem = problem
        .replace("expected i64", "expected an integer")
        .replace("expected i32", "expected an integer")
        .replace("expected f64", "expected a number");
    let parent = if path == "." { None } else { Some(path) };
    // "missing field `from`" names a field one level below the path serde reports.
    if let Some(name) = problem
        .strip_prefix("missing field `")
        .and_then(|rest| rest.strip_suffix('`'))
    {
        let field = parent.map_or_else(|| name.to_owned(), |p| format!("{p}.{name}"));
        return InputError::field(field, "is missing");
    }
    InputError::field(parent.unwrap_or_else(|| "input".to_owned()), problem)
}

/// A run: the input and the timeline of its stepper, one body for every algorithm.
struct AnyRun {
    input: Box<dyn AnyInput>,
    timeline: AnyTimeline,
}

impl Run for AnyRun {
    fn meta(&self) -> Meta {
        self.input.meta()
    }

    fn listing(&self) -> Listing {
        self.input.listing()
    }

    #[cfg(feature = "json")]
    fn input(&self) -> serde_json::Value {
        self.input.to_json()
    }

    fn total_steps(&self) -> usize {
        self.timeline.total_steps()
    }

    fn build(&mut self, steps: usize) -> Result<bool, InputError> {
        self.timeline.build(steps)
    }

    fn is_complete(&self) -> bool {
        self.timeline.is_complete()
    }

    fn stop_building(&mut self) {
        self.timeline.stop_building();
    }

    fn was_cut(&self) -> bool {
        self.timeline.was_cut()
    }

    fn step_index(&self) -> usize {
        self.timeline.step_index()
    }

    fn seek(&mut self, step_index: usize) {
        self.timeline.seek(step_index);
    }

    fn event(&self) -> Option<StepEvent> {
        self.timeline.event()
    }

    fn info(&self) -> StepInfo {
        self.timeline.info()
    }

    fn scene(&self) -> Scene {
        self.shown().0
    }

    fn shown(&self) -> (Scene, StepInfo) {
        let info = self.timeline.info();
        let mut scene = self.timeline.scene();
        scene.caption.clone_from(&info.narration);
        (scene, info)
    }

    #[cfg(feature = "json")]
    fn output(&self) -> serde_json::Value {
        self.input
            .output(self.timeline.item_log(), self.timeline.items_len())
    }

    fn milestones(&self) -> &Milestones {
        self.timeline.milestones()
    }

    fn next_milestone(&self) -> Option<usize> {
        self.timeline.next_milestone()
    }

    fn previous_milestone(&self) -> usize {
        self.timeline.previous_milestone()
    }

    #[cfg(feature = "json")]
    fn events_through(&self, last_step: usize) -> Vec<EventRecord> {
        let Some(initial) = self.timeline.initial() else {
            return Vec::new();
        };
        let mut stepper = initial.boxed_clone();
        let mut before = stepper.info_dyn();
        let mut scratch = stepper.new_log();
        let last = last_step.min(self.timeline.total_steps());
        let mut records = Vec::with_capacity(last);
        while records.len() < last
            && let Some(event) = stepper.step_dyn(scratch.as_any_mut())
        {
            scratch.clear();
            let mut info = stepper.info_dyn();
            info.mark_changed_since(&before);
            records.push(EventRecord {
                step: records.len() + 1,
                line: event.line,
                milestone: event.milestone.level(),
                narration: info.narration.clone(),
                variables: info
                    .vars
                    .iter()
                    .map(|var| (var.name.to_owned(), var_json(&var.value)))
                    .collect(),
                changed: info
                    .vars
                    .iter()
                    .filter(|var| var.changed)
                    .map(|var| var.name)
                    .collect(),
            });
            before = info;
        }
        records
    }
}

#[cfg(feature = "json")]
fn var_json(value: &crate::VarValue) -> serde_json::Value {
    serde_json::to_value(value).unwrap_or_default()
}
