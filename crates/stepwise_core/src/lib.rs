//! The algorithm-agnostic core of Stepwise.
//!
//! An algorithm is a [`Stepper`]: a deterministic, cloneable state machine that executes one line of its
//! [`Listing`] per call to [`Stepper::step`]. A [`Timeline`] runs a stepper to the end once, keeps a
//! keyframe every few steps and the items the algorithm wrote, and can then [`Timeline::seek`] to any
//! step by replaying at most one keyframe interval. A [`Scene`] is the display list a stepper draws
//! at its current step; the renderers and the app only ever see scenes.
//!
//! [`AlgorithmSpec`] ties an input type, a stepper and a listing together, and [`Algorithm`] is its
//! object-safe face for registries (the CLI and the app list algorithms through it).
//!
//! ```
//! use stepwise_core::{Milestone, StepEvent, StepInfo, Stepper, Timeline, Scene};
//!
//! /// Counts to three, writing each number: the smallest possible stepper.
//! #[derive(Clone)]
//! struct Count { n: u32 }
//!
//! impl Stepper for Count {
//!     type Item = u32;
//!     fn step(&mut self, out: &mut Vec<u32>) -> Option<StepEvent> {
//!         (self.n < 3).then(|| {
//!             self.n += 1;
//!             out.push(self.n);
//!             StepEvent::new(0_u16, Milestone::Write)
//!         })
//!     }
//!     fn info(&self) -> StepInfo { StepInfo::new(format!("n = {}", self.n)) }
//!     fn scene(&self, _items: &[u32]) -> Scene { Scene::default() }
//! }
//!
//! let mut timeline = Timeline::new(Count { n: 0 }).expect("a short run");
//! assert_eq!(timeline.total_steps(), 3);
//! timeline.seek(2);
//! assert_eq!(timeline.items(), &[1, 2]);
//! assert_eq!(timeline.info().narration, "n = 2");
//! ```

mod algorithm;
pub mod edit;
mod error;
pub mod link;
mod listing;
mod milestones;
mod panels;
mod scene;
mod sort;
mod step;
mod stepper;
mod timeline;

#[cfg(feature = "json")]
pub use algorithm::EventRecord;
pub use algorithm::{Algorithm, AlgorithmSpec, AnyInput, Chapter, Meta, Registered, Run};
pub use edit::Edit;
pub use error::InputError;
pub use link::Link;
pub use listing::Listing;
pub use milestones::Milestones;
pub use scene::{
    Anchor, Image, LabelSpace, Orbit, Palette, Panel, Pixels, PlacedLabel, Readout, Rgba, Role,
    SPACE_DIAMETER, Scene, Shape, Shape3, Space, WorldRect, label_interval, place_labels,
};
pub use sort::sort_by_number;
pub use step::{Milestone, Plot, Series, StepEvent, StepInfo, Table, Var, VarValue};
pub use stepper::{DynStepper, ItemLog, Replayed, Stepper};
pub use timeline::{AnyTimeline, DEFAULT_KEYFRAME_INTERVAL, DEFAULT_MAX_STEPS, Timeline};

/// Re-exported so that algorithm crates build scenes with the same vector type.
pub use glam::{DVec2, DVec3};
