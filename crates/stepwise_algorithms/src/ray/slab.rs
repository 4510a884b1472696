//! The slab test (script 10.3.5): a ray against an axis-aligned box, one pair of parallel planes
//! (a slab) at a time, keeping the largest entering parameter `t_near` and the smallest leaving
//! one `t_far`, exactly as Liang–Barsky keeps `tE` and `tL` against a window's edges (5.2.3).
//!
//! ```
//! use stepwise_algorithms::ray::slab::{BoxInput, Extent, slab_test};
//!
//! let input = BoxInput {
//!     origin: [0.0, 0.5, 0.5],
//!     direction: [2.0, 0.0, 0.0],
//!     bounds: Extent { min: [1.0, 0.0, 0.0], max: [3.0, 1.0, 1.0] },
//! };
//! // The ray is parallel to the y and z slabs and inside both; it crosses x = 1 and x = 3 at
//! // t = 0.5 and t = 1.5 (t counts lengths of the direction as given).
//! assert_eq!(slab_test(&input), Some([0.5, 1.5]));
//! ```

use serde::{Deserialize, Serialize};
use serde_json::Value;
use stepwise_core::edit::{Editor, Field, Number};
use stepwise_core::{AlgorithmSpec, Edit, InputError, Listing, Meta, Milestone, Scene, StepInfo};
use stepwise_core::{Table, VarValue};

use super::{check_ray, t_text};
use crate::color::num;
use crate::trace::{Recorder, Snapshot, TraceStepper};
use crate::transform::check_components;
use crate::transform::vector::text;

/// The registry entry.
pub struct RayBox;

/// An axis-aligned box by its lowest and highest corner.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Extent {
    /// The corner B_l = (x_l, y_l, z_l).
    pub min: [f64; 3],
    /// The corner B_h = (x_h, y_h, z_h).
    pub max: [f64; 3],
}

/// A ray and a box.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxInput {
    /// The ray's origin R_0.
    pub origin: [f64; 3],
    /// Its direction R_d (any length but 0); `t` counts lengths of it.
    pub direction: [f64; 3],
    /// The box.
    #[serde(rename = "box")]
    pub bounds: Extent,
}

/// Coordinates in the fields.
const COORDINATE: Number = Number::range(-100.0, 100.0).snap(0.1);

impl Edit for BoxInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.reals(
            &Field::new("origin", "origin R_0").key("o"),
            &mut self.origin,
            &COORDINATE,
        );
        e.reals(
            &Field::new("direction", "direction R_d").key("d"),
            &mut self.direction,
            &COORDINATE,
        );
        e.reals(
            &Field::new("box.min", "box corner B_l").key("lo"),
            &mut self.bounds.min,
            &COORDINATE,
        );
        e.reals(
            &Field::new("box.max", "box corner B_h").key("hi"),
            &mut self.bounds.max,
            &COORDINATE,
        );
    }
}

impl BoxInput {
    /// Checks the ray and that the box is not inverted (a flat box, min = max in an axis, is a
    /// slab of no thickness and allowed).
    pub fn validated(&self) -> Result<(), InputError> {
        check_ray(self.origin, self.direction)?;
        check_components("box.min", &self.bounds.min)?;
        check_components("box.max", &self.bounds.max)?;
        for axis in 0..3 {
            let (low, high) = (self.bounds.min[axis], self.bounds.max[axis]);
            if low > high {
                return Err(InputError::field(
                    format!("box.max[{axis}]"),
                    format!(
                        "{} is below box.min[{axis}] = {}: the box is inverted (give its lowest \
                         corner as min and its highest as max)",
                        num(high),
                        num(low)
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// The slab test without the steps: `[t_near, t_far]` when the ray meets the box.
pub fn slab_test(input: &BoxInput) -> Option<[f64; 2]> {
    let mut t_near = f64::NEG_INFINITY;
    let mut t_far = f64::INFINITY;
    for axis in 0..3 {
        let (o, d) = (input.origin[axis], input.direction[axis]);
        let (low, high) = (input.bounds.min[axis], input.bounds.max[axis]);
        if d == 0.0 {
            if o < low || o > high {
                return None;
            }
            continue;
        }
        let (mut t1, mut t2) = ((low - o) / d, (high - o) / d);
        if t1 > t2 {
            std::mem::swap(&mut t1, &mut t2);
        }
        // The listing's comparisons (f64::max may pick either of -0 and +0).
        if t1 > t_near {
            t_near = t1;
        }
        if t2 < t_far {
            t_far = t2;
        }
        if t_near > t_far || t_far < 0.0 {
            return None;
        }
    }
    Some([t_near, t_far])
}

stepwise_core::listing! {
    /// The lines of the listing.
    pub enum Line {
        /// The interval before any slab.
        Start => "t_near = -∞;  t_far = +∞           -- every t lies in the box so far",
        /// The loop over the slabs.
        Slab => "for each axis a = x, y, z:  the slab l_a ≤ a ≤ h_a",
        /// The parallel case.
        Parallel => "  if d_a == 0:                   -- corrected: the script tests xd == x0",
        /// The origin outside a slab it runs parallel to.
        Outside => "    if o_a < l_a or o_a > h_a: return no hit   -- script: x1 for xl",
        /// Where the ray crosses the two planes.
        Planes => "  else:  t1 = (l_a - o_a) / d_a;  t2 = (h_a - o_a) / d_a",
        /// Entering before leaving.
        Swap => "    if t1 > t2: swap t1, t2      -- t1 enters the slab, t2 leaves it",
        /// The latest entry.
        Near => "    if t1 > t_near: t_near = t1",
        /// The earliest exit.
        Far => "    if t2 < t_far: t_far = t2",
        /// The intervals no longer overlap.
        Miss => "    if t_near > t_far: return no hit",
        /// The box lies behind the ray.
        Behind => "    if t_far < 0: return no hit  -- the box is behind the origin",
        /// The result.
        Hit => "return hit, [t_near, t_far]     -- t_near < 0: the origin is inside",
    }
}

/// What one slab has shown so far.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SlabInterval {
    /// Not reached yet.
    Unknown,
    /// The ray runs parallel to the slab, inside it (every t) or outside it (no t).
    Parallel {
        /// Whether the origin lies in the slab.
        inside: bool,
    },
    /// The parameters of the two planes, entering first once ordered.
    Planes {
        /// Where the ray enters the slab (after the swap).
        t1: f64,
        /// Where it leaves.
        t2: f64,
        /// Whether the swap was needed (a negative direction component).
        swapped: bool,
    },
}

/// Why the ray misses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Exit {
    /// Parallel to the slab of this axis and outside it.
    Outside(usize),
    /// The slabs' intervals stopped overlapping at this axis.
    Apart(usize),
    /// The box lies behind the origin (found at this axis).
    Behind(usize),
}

/// The values known after a line.
#[derive(Debug, Clone, PartialEq)]
pub struct SlabState {
    /// The input as given.
    pub input: BoxInput,
    /// The largest entering parameter so far.
    pub t_near: f64,
    /// The smallest leaving parameter so far.
    pub t_far: f64,
    /// The slab being tested.
    pub axis: Option<usize>,
    /// What each slab has shown.
    pub slabs: [SlabInterval; 3],
    /// Why the ray missed, once it did.
    pub exit: Option<Exit>,
    /// The result once returned: `[t_near, t_far]` or no hit.
    pub result: Option<Option<[f64; 2]>>,
}

/// The result, written once at the end.
pub type Written = super::Interval;

/// The names of the axes.
pub(crate) const AXES: [&str; 3] = ["x", "y", "z"];

impl SlabState {
    fn new(input: &BoxInput) -> Self {
        Self {
            input: input.clone(),
            t_near: f64::NEG_INFINITY,
            t_far: f64::INFINITY,
            axis: None,
            slabs: [SlabInterval::Unknown; 3],
            exit: None,
            result: None,
        }
    }
}

impl Snapshot for SlabState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let axis = self.axis.map_or("-", |a| AXES[a]);
        let (t1, t2) = match self.axis.map(|a| self.slabs[a]) {
            Some(SlabInterval::Planes { t1, t2, .. }) => (t_text(t1), t_text(t2)),
            _ => ("-".to_owned(), "-".to_owned()),
        };
        info.var("R_0", text(self.input.origin))
            .var("R_d", text(self.input.direction))
            .var("slab", axis)
            .var("t1", t1)
            .var("t2", t2)
            .var("t_near", t_text(self.t_near))
            .var("t_far", t_text(self.t_far))
            .var("result", VarValue::Text(super::result_text(self.result)))
    }

    fn tables(&self) -> Vec<Table> {
        let rows = (0..3)
            .map(|a| {
                let (low, high) = (self.input.bounds.min[a], self.input.bounds.max[a]);
                let (t1, t2) = match self.slabs[a] {
                    SlabInterval::Unknown => (String::new(), String::new()),
                    SlabInterval::Parallel { inside: true } => ("-∞".to_owned(), "+∞".to_owned()),
                    SlabInterval::Parallel { inside: false } => {
                        ("none".to_owned(), "none".to_owned())
                    }
                    SlabInterval::Planes { t1, t2, swapped } => (
                        t_text(t1) + if swapped { " (swapped)" } else { "" },
                        t_text(t2),
                    ),
                };
                vec![
                    AXES[a].to_owned(),
                    format!("[{}, {}]", num(low), num(high)),
                    num(self.input.origin[a]),
                    num(self.input.direction[a]),
                    t1,
                    t2,
                ]
            })
            .collect();
        vec![Table {
            title: "the three slabs".to_owned(),
            columns: vec!["slab", "[l, h]", "o", "d", "t1 (enter)", "t2 (leave)"],
            rows,
            highlight: self.axis,
        }]
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        super::draw::box_scene(self)
    }
}

/// `(a - b) / c = value` with the numbers.
fn quotient(a: f64, b: f64, c: f64, value: f64) -> String {
    format!("({} - {}) / {} = {}", num(a), num(b), num(c), t_text(value))
}

/// Records the slab test line by line.
#[allow(
    clippy::too_many_lines,
    reason = "the listing's lines in order, each with its narration"
)]
#[allow(
    clippy::needless_range_loop,
    reason = "the axis indexes the origin, the direction, both corners and the slabs alike"
)]
pub fn run(input: &BoxInput) -> TraceStepper<SlabState> {
    let mut st = SlabState::new(input);
    let mut rec = Recorder::new(
        format!(
            "The ray R(t) = {} + t · {} against the box from {} to {}: three slabs, each the \
             space between two parallel planes, clipped like a line against a window's edges \
             in Liang–Barsky (5.2.3).",
            text(input.origin),
            text(input.direction),
            text(input.bounds.min),
            text(input.bounds.max)
        ),
        &st,
    );
    rec.line(
        Line::Start,
        "t_near = -∞, t_far = +∞: before any slab is tested, every point of the line could be \
         in the box.",
        &st,
    );
    for axis in 0..3 {
        let name = AXES[axis];
        let (o, d) = (input.origin[axis], input.direction[axis]);
        let (low, high) = (input.bounds.min[axis], input.bounds.max[axis]);
        st.axis = Some(axis);
        rec.write(
            Line::Slab,
            Milestone::Phase,
            format!(
                "The {name} slab: {} ≤ {name} ≤ {}, between the planes {name} = {} and \
                 {name} = {}.",
                num(low),
                num(high),
                num(low),
                num(high)
            ),
            &st,
            Vec::new(),
        );
        if d == 0.0 {
            rec.line(
                Line::Parallel,
                format!(
                    "d_{name} = 0: the ray runs parallel to the slab's planes, so its {name} \
                     stays o_{name} = {} for every t (the script compares xd with x0; the test \
                     is whether xd is 0).",
                    num(o)
                ),
                &st,
            );
            let inside = !(o < low || o > high);
            st.slabs[axis] = SlabInterval::Parallel { inside };
            if !inside {
                st.exit = Some(Exit::Outside(axis));
                st.result = Some(None);
                let side = if o < low {
                    format!("o_{name} = {} < l_{name} = {}", num(o), num(low))
                } else {
                    format!("o_{name} = {} > h_{name} = {}", num(o), num(high))
                };
                rec.write(
                    Line::Outside,
                    Milestone::Write,
                    format!("{side}: the ray never enters the slab, so it misses the box. No hit."),
                    &st,
                    vec![None],
                );
                return rec.finish();
            }
            let on_plane = if o == low || o == high {
                " It lies on one of the planes, which counts as inside."
            } else {
                ""
            };
            rec.line(
                Line::Outside,
                format!(
                    "{} ≤ o_{name} = {} ≤ {}: the whole ray lies in the slab, for every t, so \
                     t_near and t_far stay as they are.{on_plane}",
                    num(low),
                    num(o),
                    num(high)
                ),
                &st,
            );
            continue;
        }
        rec.line(
            Line::Parallel,
            format!(
                "d_{name} = {} ≠ 0: the ray crosses both planes of the slab.",
                num(d)
            ),
            &st,
        );
        let (t1, t2) = ((low - o) / d, (high - o) / d);
        st.slabs[axis] = SlabInterval::Planes {
            t1,
            t2,
            swapped: false,
        };
        rec.line(
            Line::Planes,
            format!(
                "t1 = (l_{name} - o_{name}) / d_{name} = {}; t2 = (h_{name} - o_{name}) / \
                 d_{name} = {}.",
                quotient(low, o, d, t1),
                quotient(high, o, d, t2)
            ),
            &st,
        );
        let (enter, leave) = if t1 > t2 { (t2, t1) } else { (t1, t2) };
        let swap = if t1 > t2 {
            st.slabs[axis] = SlabInterval::Planes {
                t1: enter,
                t2: leave,
                swapped: true,
            };
            format!(
                "t1 = {} > t2 = {}: d_{name} < 0, so the ray meets the high plane first; swapped, \
                 it enters the slab at t1 = {} and leaves at t2 = {}.",
                t_text(t1),
                t_text(t2),
                t_text(enter),
                t_text(leave)
            )
        } else {
            format!(
                "t1 = {} ≤ t2 = {}: the ray enters the slab at the low plane; no swap.",
                t_text(t1),
                t_text(t2)
            )
        };
        rec.line(Line::Swap, swap, &st);
        let near = if enter > st.t_near {
            let before = st.t_near;
            st.t_near = enter;
            format!(
                "t1 = {} > t_near = {}: the ray is in every slab so far only after it enters \
                 this one, so t_near = {}.",
                t_text(enter),
                t_text(before),
                t_text(enter)
            )
        } else {
            format!(
                "t1 = {} ≤ t_near = {}: the ray enters this slab no later than the others; \
                 t_near stays.",
                t_text(enter),
                t_text(st.t_near)
            )
        };
        rec.line(Line::Near, near, &st);
        let far = if leave < st.t_far {
            let before = st.t_far;
            st.t_far = leave;
            format!(
                "t2 = {} < t_far = {}: leaving this slab leaves the box, so t_far = {}.",
                t_text(leave),
                t_text(before),
                t_text(leave)
            )
        } else {
            format!(
                "t2 = {} ≥ t_far = {}: the ray leaves another slab no later than this one; \
                 t_far stays.",
                t_text(leave),
                t_text(st.t_far)
            )
        };
        rec.line(Line::Far, far, &st);
        if st.t_near > st.t_far {
            st.exit = Some(Exit::Apart(axis));
            st.result = Some(None);
            rec.write(
                Line::Miss,
                Milestone::Write,
                format!(
                    "t_near = {} > t_far = {}: the ray leaves one slab before it enters another, \
                     so no point lies in all of them. No hit.",
                    t_text(st.t_near),
                    t_text(st.t_far)
                ),
                &st,
                vec![None],
            );
            return rec.finish();
        }
        let touch = if st.t_near == st.t_far {
            " (one point: the ray grazes an edge or a corner)"
        } else {
            ""
        };
        rec.line(
            Line::Miss,
            format!(
                "t_near = {} ≤ t_far = {}: the slabs so far overlap along the ray{touch}.",
                t_text(st.t_near),
                t_text(st.t_far)
            ),
            &st,
        );
        if st.t_far < 0.0 {
            st.exit = Some(Exit::Behind(axis));
            st.result = Some(None);
            rec.write(
                Line::Behind,
                Milestone::Write,
                format!(
                    "t_far = {} < 0: the box lies behind the origin, where the ray does not go. \
                     No hit.",
                    t_text(st.t_far)
                ),
                &st,
                vec![None],
            );
            return rec.finish();
        }
        rec.line(
            Line::Behind,
            format!(
                "t_far = {} ≥ 0: the interval reaches in front of the origin.",
                t_text(st.t_far)
            ),
            &st,
        );
    }
    st.axis = None;
    let hit = [st.t_near, st.t_far];
    st.result = Some(Some(hit));
    let inside = if st.t_near < 0.0 {
        " t_near < 0: the origin is inside the box, so the ray starts inside and only leaves it."
    } else {
        ""
    };
    rec.write(
        Line::Hit,
        Milestone::Write,
        format!(
            "Every slab passed: the line through the ray is in the box for t in [{}, {}], from \
             R(t_near) = {} to R(t_far) = {}.{inside}",
            t_text(hit[0]),
            t_text(hit[1]),
            text(point_at(input, hit[0])),
            text(point_at(input, hit[1]))
        ),
        &st,
        vec![Some(hit)],
    );
    rec.finish()
}

/// R(t) = o + t d.
pub(crate) fn point_at(input: &BoxInput, t: f64) -> [f64; 3] {
    std::array::from_fn(|k| input.origin[k] + t * input.direction[k])
}

impl AlgorithmSpec for RayBox {
    type Input = BoxInput;
    type Stepper = TraceStepper<SlabState>;

    const META: Meta = Meta {
        id: "ray.box",
        title: "Ray and box: the slab test",
        section: "10.3.5",
        chapter: crate::chapters::RAY_TRACING,
    };

    fn example_input() -> BoxInput {
        presets::through()
    }

    fn presets() -> Vec<(&'static str, BoxInput)> {
        presets::all()
    }

    fn listing(_input: &BoxInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &BoxInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(_input: &BoxInput, items: &[Written]) -> Value {
        super::hit_output(items)
    }
}

/// The presets: a plain hit and the cases that break naive code.
pub mod presets {
    use super::{BoxInput, Extent};

    /// The box of every preset.
    const BOX: Extent = Extent {
        min: [1.0, 1.0, 1.0],
        max: [4.0, 3.0, 2.0],
    };

    fn ray(origin: [f64; 3], direction: [f64; 3]) -> BoxInput {
        BoxInput {
            origin,
            direction,
            bounds: BOX,
        }
    }

    /// A ray through the box, entering by the x slab and leaving by the y slab.
    pub fn through() -> BoxInput {
        ray([-1.0, 0.5, 1.5], [2.0, 1.5, 0.2])
    }

    /// Every preset with its name.
    pub fn all() -> Vec<(&'static str, BoxInput)> {
        vec![
            ("through the box", through()),
            (
                "d_y = 0 inside the y slab",
                ray([0.0, 2.0, 1.5], [1.0, 0.0, 0.0]),
            ),
            (
                "d_y = 0 outside the y slab: no hit",
                ray([0.0, 3.5, 1.5], [1.0, 0.0, 0.0]),
            ),
            (
                "d_y = 0 on the plane y = h_y: inside",
                ray([0.0, 3.0, 1.5], [1.0, 0.0, 0.0]),
            ),
            (
                "grazing an edge: t_near = t_far",
                ray([0.0, 2.0, 1.5], [1.0, 1.0, 0.0]),
            ),
            (
                "the box behind the ray",
                ray([6.0, 2.0, 1.5], [1.0, 0.5, 0.0]),
            ),
            (
                "the origin inside the box",
                ray([2.0, 2.0, 1.5], [-1.0, 0.5, 0.25]),
            ),
            (
                "slabs apart: a miss",
                ray([-1.0, 0.0, 1.5], [1.0, 2.0, 0.0]),
            ),
        ]
    }
}
