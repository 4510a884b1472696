//! The midpoint circle algorithm (script 6.2) in its three forms, which write identical pixels:
//!
//! - `float` (6.2.1): `d = 5/4 - R` in real arithmetic;
//! - `integer` (6.2.2): `h = d - 1/4`, so `h = 1 - R` and every update is an integer; since `h` only
//!   takes integer values, `d < 0` (that is `h < -1/4`) is the same test as `h < 0`;
//! - `second-order` (6.2.3): the increments `deltaE`, `deltaSE` are themselves updated by the
//!   constants 2 and 2 (after E) or 2 and 4 (after SE).
//!
//! The loop walks the second octant from `(0, R)` to the diagonal `x = y`; every point is written
//! eight times by symmetry (`CirclePoints`), which is a step of its own. A tie (`d = 0`, M on the
//! circle) chooses SE, as the script's `else` branch does.

use serde::{Deserialize, Serialize};
use serde_json::Value;
use stepwise_core::edit::{Along, Choice, Editor, Field, Place};
use stepwise_core::{
    AlgorithmSpec, Anchor, DVec2, Edit, InputError, Listing, Meta, Milestone, Role, Scene, Shape,
    StepEvent, StepInfo, Stepper,
};

use super::{
    COORDINATE_BOUND, LENGTH, PIXEL, Pixel, at, check_point, distinct_in_order, grid_scene, pixel,
    pixels_output, sign_role,
};

/// The registry entry.
pub struct MidpointCircle;

/// Which form of the decision variable the run uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CircleVariant {
    /// Real arithmetic, `d = 5/4 - R` (6.2.1).
    #[default]
    Float,
    /// Integer arithmetic, `h = 1 - R` (6.2.2).
    Integer,
    /// Integer arithmetic with second-order differences (6.2.3).
    SecondOrder,
}

/// Input of `circle.midpoint`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CircleInput {
    /// The centre pixel.
    pub center: [i64; 2],
    /// The radius in pixels, `0..=2^20`.
    pub radius: i64,
    /// The form of the decision variable (default `float`).
    #[serde(default)]
    pub variant: CircleVariant,
}

impl Choice for CircleVariant {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::Float, "float (d = 5/4 - R)"),
        (Self::Integer, "integer (h = 1 - R)"),
        (Self::SecondOrder, "second-order"),
    ];
}

impl Edit for CircleInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        let center = at(self.center[0], self.center[1]);
        e.integers(
            &Field::new("center", "center").point(),
            &mut self.center,
            &PIXEL,
        );
        let radius = Field::new("radius", "radius R")
            .key("r")
            .placed(Place::Length {
                origin: center,
                along: Along::X,
            });
        e.integer(&radius, &mut self.radius, &LENGTH);
        e.choose(
            &Field::new("variant", "variant").or_first(),
            &mut self.variant,
        );
    }
}

stepwise_core::listing! {
    /// The lines of the float form's listing (`Line::LISTING`); the integer and second-order forms
    /// below number their lines alike.
    enum Line {
        /// Start at the top with the decision variable.
        Init => "x = 0;  y = R;  d = 5/4 - R",
        /// The first point's eight pixels.
        FirstPoints => "CirclePoints(x, y)   -- the 8 mirrored pixels",
        /// The loop test.
        Loop => "while y > x:",
        /// Choose E.
        ChooseE => "  if d < 0:  d += 2*x + 3   -- M inside: E",
        /// Choose SE.
        ChooseSe => "  else:  d += 2*(x - y) + 5;  y -= 1   -- M on or outside: SE",
        /// Step x.
        Advance => "  x += 1",
        /// The next point's eight pixels.
        Points => "  CirclePoints(x, y)",
    }
}

/// The integer form's listing, numbered as [`Line`].
const INTEGER_LISTING: Listing = Listing::new(&[
    "x = 0;  y = R;  h = 1 - R   -- h = d - 1/4",
    "CirclePoints(x, y)   -- the 8 mirrored pixels",
    "while y > x:",
    "  if h < 0:  h += 2*x + 3   -- M inside: E",
    "  else:  h += 2*(x - y) + 5;  y -= 1   -- M on or outside: SE",
    "  x += 1",
    "  CirclePoints(x, y)",
]);

/// The second-order form's listing, numbered as [`Line`].
const SECOND_ORDER_LISTING: Listing = Listing::new(&[
    "x = 0;  y = R;  h = 1 - R;  deltaE = 3;  deltaSE = 5 - 2*R",
    "CirclePoints(x, y)   -- the 8 mirrored pixels",
    "while y > x:",
    "  if h < 0:  h += deltaE;  deltaE += 2;  deltaSE += 2   -- E",
    "  else:  h += deltaSE;  deltaE += 2;  deltaSE += 4;  y -= 1   -- SE",
    "  x += 1",
    "  CirclePoints(x, y)",
]);

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Init,
    Points,
    Test,
    Decide,
    Advance,
    Done,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Last {
    Nothing,
    Init,
    Points,
    Test { more: bool },
    ChoseE { before: f64 },
    ChoseSe { before: f64 },
    Advance,
}

/// The state of a midpoint-circle run, relative to the centre.
#[derive(Debug, Clone)]
pub struct CircleStepper {
    center: [i64; 2],
    radius: i64,
    variant: CircleVariant,
    x: i64,
    y: i64,
    /// The real decision variable of the `float` form.
    d: f64,
    /// The integer decision variable of the `integer` and `second-order` forms.
    h: i64,
    delta_e: i64,
    delta_se: i64,
    next: Next,
    last: Last,
}

impl CircleStepper {
    /// A stepper at step 0 for a validated input.
    pub fn new(input: &CircleInput) -> Self {
        Self {
            center: input.center,
            radius: input.radius,
            variant: input.variant,
            x: 0,
            y: 0,
            d: 0.0,
            h: 0,
            delta_e: 0,
            delta_se: 0,
            next: Next::Init,
            last: Last::Nothing,
        }
    }

    /// The decision variable's current value, whichever form holds it.
    #[inline]
    fn decision(&self) -> f64 {
        match self.variant {
            CircleVariant::Float => self.d,
            CircleVariant::Integer | CircleVariant::SecondOrder => self.h as f64,
        }
    }

    fn decision_name(&self) -> &'static str {
        match self.variant {
            CircleVariant::Float => "d",
            CircleVariant::Integer | CircleVariant::SecondOrder => "h",
        }
    }

    /// The eight points symmetric to `(x, y)` about the axes and diagonals, in the order the
    /// octants are visited counter-clockwise from the second.
    #[inline]
    fn circle_points(&self) -> [[i64; 2]; 8] {
        let (x, y) = (self.x, self.y);
        let [cx, cy] = self.center;
        [
            [cx + x, cy + y],
            [cx + y, cy + x],
            [cx + y, cy - x],
            [cx + x, cy - y],
            [cx - x, cy - y],
            [cx - y, cy - x],
            [cx - y, cy + x],
            [cx - x, cy + y],
        ]
    }

    fn here(&self) -> DVec2 {
        at(self.center[0] + self.x, self.center[1] + self.y)
    }
}

impl Stepper for CircleStepper {
    type Item = Pixel;

    #[inline]
    fn step(&mut self, out: &mut Vec<Pixel>) -> Option<StepEvent> {
        let (line, milestone) = match self.next {
            Next::Init => {
                self.x = 0;
                self.y = self.radius;
                match self.variant {
                    CircleVariant::Float => self.d = 5.0 / 4.0 - self.radius as f64,
                    CircleVariant::Integer => self.h = 1 - self.radius,
                    CircleVariant::SecondOrder => {
                        self.h = 1 - self.radius;
                        self.delta_e = 3;
                        self.delta_se = 5 - 2 * self.radius;
                    }
                }
                self.next = Next::Points;
                self.last = Last::Init;
                (Line::Init, Milestone::Line)
            }
            Next::Points => {
                out.extend(self.circle_points().map(|[x, y]| pixel(x, y)));
                let first = self.last == Last::Init;
                self.next = Next::Test;
                self.last = Last::Points;
                (
                    if first {
                        Line::FirstPoints
                    } else {
                        Line::Points
                    },
                    Milestone::Write,
                )
            }
            Next::Test => {
                let more = self.y > self.x;
                self.next = if more { Next::Decide } else { Next::Done };
                self.last = Last::Test { more };
                (
                    Line::Loop,
                    if more {
                        Milestone::Line
                    } else {
                        Milestone::Phase
                    },
                )
            }
            Next::Decide => {
                let before = self.decision();
                let choose_e = before < 0.0;
                match (self.variant, choose_e) {
                    (CircleVariant::Float, true) => self.d += (2 * self.x + 3) as f64,
                    (CircleVariant::Float, false) => self.d += (2 * (self.x - self.y) + 5) as f64,
                    (CircleVariant::Integer, true) => self.h += 2 * self.x + 3,
                    (CircleVariant::Integer, false) => self.h += 2 * (self.x - self.y) + 5,
                    (CircleVariant::SecondOrder, true) => {
                        self.h += self.delta_e;
                        self.delta_e += 2;
                        self.delta_se += 2;
                    }
                    (CircleVariant::SecondOrder, false) => {
                        self.h += self.delta_se;
                        self.delta_e += 2;
                        self.delta_se += 4;
                    }
                }
                self.next = Next::Advance;
                if choose_e {
                    self.last = Last::ChoseE { before };
                    (Line::ChooseE, Milestone::Line)
                } else {
                    self.y -= 1;
                    self.last = Last::ChoseSe { before };
                    (Line::ChooseSe, Milestone::Line)
                }
            }
            Next::Advance => {
                self.x += 1;
                self.next = Next::Points;
                self.last = Last::Advance;
                (Line::Advance, Milestone::Line)
            }
            Next::Done => return None,
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let name = self.decision_name();
        let value = |v: f64| stepwise_core::VarValue::Real(v).to_string();
        let narration = match self.last {
            Last::Nothing => format!(
                "Ready to draw a circle of radius {} around ({}, {}) ({} form).",
                self.radius,
                self.center[0],
                self.center[1],
                variant_name(self.variant)
            ),
            Last::Init => format!(
                "Start at (0, R) = (0, {}) with {name} = {}.",
                self.radius,
                value(self.decision())
            ),
            Last::Points => format!(
                "CirclePoints: ({}, {}) and its 7 mirror images about the axes and diagonals.",
                self.x, self.y
            ),
            Last::Test { more: true } => format!(
                "y = {} > x = {}: still in the second octant.",
                self.y, self.x
            ),
            Last::Test { more: false } => {
                format!(
                    "y = {} <= x = {}: the diagonal is reached, the circle is complete.",
                    self.y, self.x
                )
            }
            Last::ChoseE { before } => format!(
                "{name} = {} < 0: the midpoint M is inside the circle, choose E; {name} becomes {}.",
                value(before),
                value(self.decision())
            ),
            Last::ChoseSe { before } => format!(
                "{name} = {} >= 0: the midpoint M is on or outside the circle, choose SE; {name} becomes {}, y = {}.",
                value(before),
                value(self.decision()),
                self.y
            ),
            Last::Advance => format!("x = {}.", self.x),
        };
        let mut info = StepInfo::new(narration).var("x", self.x).var("y", self.y);
        info = match self.variant {
            CircleVariant::Float => info.var("d", self.d),
            CircleVariant::Integer => info.var("h", self.h),
            CircleVariant::SecondOrder => info
                .var("h", self.h)
                .var("deltaE", self.delta_e)
                .var("deltaSE", self.delta_se),
        };
        info.var("R", self.radius)
    }

    fn scene(&self, items: &[Pixel]) -> Scene {
        let [cx, cy] = self.center;
        let r = self.radius;
        let mut scene = grid_scene([cx - r, cy - r], [cx + r, cy + r], items);
        let center = at(cx, cy);
        let rf = r as f64;
        scene.push(Shape::Ellipse {
            center,
            radii: DVec2::splat(rf),
            role: Role::Ideal,
        });
        // The second octant, where the loop runs: from the y axis to the diagonal.
        scene.dashed(center, center + DVec2::new(0.0, rf + 0.5), Role::Guide);
        scene.dashed(
            center,
            center + DVec2::splat((rf + 0.5) / std::f64::consts::SQRT_2),
            Role::Guide,
        );
        if self.last == Last::Nothing {
            return scene;
        }
        if self.last == Last::Points {
            let here = self.here();
            for [x, y] in self.circle_points().into_iter().skip(1) {
                if [x, y] != [cx + self.x, cy + self.y] {
                    scene.push(Shape::Arrow {
                        from: here,
                        to: at(x, y),
                        role: Role::Guide,
                    });
                }
            }
            scene.cells(self.circle_points().to_vec(), Role::Chosen);
        }
        // The current (x, y) is filled once its eight points are written; before that it is an
        // outline, so that it is not mistaken for a written pixel.
        let current = [cx + self.x, cy + self.y];
        if self.last == Last::Points {
            scene.cells(vec![current], Role::Current);
        } else {
            crate::clip::outline_cell(&mut scene, current, Role::Current);
        }
        let deciding = self.next == Next::Decide;
        let decided = matches!(self.last, Last::ChoseE { .. } | Last::ChoseSe { .. });
        if deciding || decided {
            let y0 = if matches!(self.last, Last::ChoseSe { .. }) {
                self.y + 1
            } else {
                self.y
            };
            let e = [cx + self.x + 1, cy + y0];
            let se = [cx + self.x + 1, cy + y0 - 1];
            match self.last {
                Last::ChoseE { .. } => {
                    scene.cells(vec![se], Role::Candidate);
                    scene.cells(vec![e], Role::Chosen);
                }
                Last::ChoseSe { .. } => {
                    scene.cells(vec![e], Role::Candidate);
                    scene.cells(vec![se], Role::Chosen);
                }
                _ => scene.cells(vec![e, se], Role::Candidate),
            }
            let shown = match self.last {
                Last::ChoseE { before } | Last::ChoseSe { before } => before,
                _ => self.decision(),
            };
            scene.text(at(e[0], e[1]), "E", Anchor::Center, Role::Label);
            scene.text(at(se[0], se[1]), "SE", Anchor::Center, Role::Label);
            let midpoint = at(e[0], e[1]) - DVec2::new(0.0, 0.5);
            let label = format!(
                "M  {} = {}",
                self.decision_name(),
                stepwise_core::VarValue::Real(shown)
            );
            scene.point(midpoint, label, sign_role(shown >= 0.0));
        }
        // The radius as a construction line along the x axis, labelled half-way.
        scene.dashed(center, center + DVec2::new(rf, 0.0), Role::Guide);
        scene.text(
            center + DVec2::new(rf / 2.0, -0.5),
            format!("R = {r}"),
            Anchor::Center,
            Role::Label,
        );
        scene
    }

    fn items_hint(&self) -> usize {
        // Eight pixels per column of the second octant, R / sqrt(2) + 1 columns.
        usize::try_from(self.radius).unwrap_or(0) * 6 + 8
    }
}

fn variant_name(variant: CircleVariant) -> &'static str {
    match variant {
        CircleVariant::Float => "float",
        CircleVariant::Integer => "integer",
        CircleVariant::SecondOrder => "second-order",
    }
}

impl AlgorithmSpec for MidpointCircle {
    type Input = CircleInput;
    type Stepper = CircleStepper;

    const META: Meta = Meta {
        id: "circle.midpoint",
        title: "Midpoint circle",
        section: "6.2",
        chapter: crate::chapters::SCAN_CONVERSION,
    };

    fn example_input() -> CircleInput {
        CircleInput {
            center: [0, 0],
            radius: 8,
            variant: CircleVariant::Float,
        }
    }

    fn listing(input: &CircleInput) -> Listing {
        match input.variant {
            CircleVariant::Float => Line::LISTING,
            CircleVariant::Integer => INTEGER_LISTING,
            CircleVariant::SecondOrder => SECOND_ORDER_LISTING,
        }
    }

    fn stepper(input: &CircleInput) -> Result<CircleStepper, InputError> {
        check_point("center", input.center)?;
        InputError::check_non_negative("radius", input.radius, COORDINATE_BOUND)?;
        Ok(CircleStepper::new(input))
    }

    fn output(_input: &CircleInput, items: &[Pixel]) -> Value {
        pixels_output(&distinct_in_order(items))
    }
}
