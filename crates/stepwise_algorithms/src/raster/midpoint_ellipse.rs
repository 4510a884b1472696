//! The midpoint ellipse algorithm (script 6.3), first quadrant plus four-way symmetry.
//!
//! Region 1 (slope above -1) steps x and chooses E or SE by `d1`, evaluated at the midpoint
//! `(x + 1, y - 1/2)`; region 2 steps y and chooses SE or S by `d2` at `(x + 1/2, y - 1)`. The first
//! `d1` is `F(1, b - 1/2) = b^2 + a^2 (1/4 - b)`; the script's listing misprints it (see
//! `docs/errata.md`).
//!
//! The decision variables are quarter-integers. They are kept exactly as four times their value in
//! 128-bit integers, so semi-axes up to 2^20 (where `a^2 b^2` needs 80 bits) are decided exactly;
//! narration and variables show the real values. Ties (`d = 0`) take the script's `else` branch.
//!
//! The script's loop ends when y reaches 0, which for flat ellipses (b much smaller than a, and
//! b = 0) happens before x reaches a; a final loop walks the remaining pixels along the x axis so
//! that the ellipse always reaches `(±a, 0)`.

use serde::{Deserialize, Serialize};
use serde_json::Value;
use stepwise_core::edit::{Along, Editor, Field, Place};
use stepwise_core::{
    AlgorithmSpec, Anchor, DVec2, Edit, InputError, Listing, Meta, Milestone, Role, Scene, Shape,
    StepEvent, StepInfo, Stepper, VarValue,
};

use super::{
    COORDINATE_BOUND, LENGTH, PIXEL, Pixel, at, check_point, distinct_in_order, grid_scene, pixel,
    pixels_output, sign_role,
};

/// The registry entry.
pub struct MidpointEllipse;

/// Input of `ellipse.midpoint`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EllipseInput {
    /// The centre pixel.
    pub center: [i64; 2],
    /// The semi-axis along x, `0..=2^20`.
    pub a: i64,
    /// The semi-axis along y, `0..=2^20`.
    pub b: i64,
}

impl Edit for EllipseInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        let center = at(self.center[0], self.center[1]);
        e.integers(
            &Field::new("center", "center").point(),
            &mut self.center,
            &PIXEL,
        );
        for (name, label, value, along) in [
            ("a", "semi-axis a", &mut self.a, Along::X),
            ("b", "semi-axis b", &mut self.b, Along::Y),
        ] {
            let field = Field::new(name, label).placed(Place::Length {
                origin: center,
                along,
            });
            e.integer(&field, value, &LENGTH);
        }
    }
}

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// Start at the top with region 1's decision variable.
        Init => "x = 0;  y = b;  d1 = b^2 - a^2*b + a^2/4   -- the script prints b*b*a*a*b+a*a/4",
        /// The first point's four pixels.
        FirstPoints => "EllipsePoints(x, y)   -- the 4 mirrored pixels",
        /// Region 1's loop test.
        Region1Loop => "while a^2*(y - 1/2) > b^2*(x + 1):   -- region 1",
        /// Region 1: choose E.
        Region1E => "  if d1 < 0:  d1 += b^2*(2x + 3)   -- E",
        /// Region 1: choose SE.
        Region1Se => "  else:  d1 += b^2*(2x + 3) + a^2*(2 - 2y);  y -= 1   -- SE",
        /// Region 1: step x.
        Region1Advance => "  x += 1",
        /// Region 1: the next point's four pixels.
        Region1Points => "  EllipsePoints(x, y)",
        /// Region 2's decision variable.
        Region2Init => "d2 = b^2*(x + 1/2)^2 + a^2*(y - 1)^2 - a^2*b^2   -- region 2",
        /// Region 2's loop test.
        Region2Loop => "while y > 0:",
        /// Region 2: choose SE.
        Region2Se => "  if d2 < 0:  d2 += b^2*(2x + 2) + a^2*(3 - 2y);  x += 1   -- SE",
        /// Region 2: choose S.
        Region2S => "  else:  d2 += a^2*(3 - 2y)   -- S",
        /// Region 2: step y.
        Region2Advance => "  y -= 1",
        /// Region 2: the next point's four pixels.
        Region2Points => "  EllipsePoints(x, y)",
        /// The flat tail's loop test.
        TailLoop => "while x < a:   -- flat ellipse: finish along the x axis",
        /// The flat tail: step x and write the four pixels.
        TailPoints => "  x += 1;  EllipsePoints(x, 0)",
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Init,
    Points,
    Region1Test,
    Region1Decide,
    Region1Advance,
    Region2Init,
    Region2Test,
    Region2Decide,
    Region2Advance,
    TailTest,
    TailAdvance,
    Done,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Last {
    Nothing,
    Init,
    Points { line: Line },
    Region1Test { more: bool },
    ChoseE { before: i128 },
    ChoseSe1 { before: i128 },
    Region1Advance,
    Region2Init,
    Region2Test { more: bool },
    ChoseSe2 { before: i128 },
    ChoseS { before: i128 },
    Region2Advance,
    TailTest { more: bool },
    TailAdvance,
}

/// The state of a midpoint-ellipse run, relative to the centre.
#[derive(Debug, Clone)]
pub struct EllipseStepper {
    center: [i64; 2],
    a: i64,
    b: i64,
    x: i64,
    y: i64,
    /// Four times `d1` and `d2`, exact.
    d1_x4: i128,
    d2_x4: i128,
    next: Next,
    last: Last,
}

impl EllipseStepper {
    /// A stepper at step 0 for a validated input.
    pub fn new(input: &EllipseInput) -> Self {
        Self {
            center: input.center,
            a: input.a,
            b: input.b,
            x: 0,
            y: 0,
            d1_x4: 0,
            d2_x4: 0,
            next: Next::Init,
            last: Last::Nothing,
        }
    }

    #[inline]
    fn a2(&self) -> i128 {
        i128::from(self.a) * i128::from(self.a)
    }

    #[inline]
    fn b2(&self) -> i128 {
        i128::from(self.b) * i128::from(self.b)
    }

    #[inline]
    fn ellipse_points(&self) -> [[i64; 2]; 4] {
        let [cx, cy] = self.center;
        [
            [cx + self.x, cy + self.y],
            [cx + self.x, cy - self.y],
            [cx - self.x, cy - self.y],
            [cx - self.x, cy + self.y],
        ]
    }

    /// Writes the four mirrored pixels and returns the event for listing line `line`.
    #[inline]
    fn points_then(&mut self, line: Line, next: Next, out: &mut Vec<Pixel>) -> (Line, Milestone) {
        out.extend(self.ellipse_points().map(|[x, y]| pixel(x, y)));
        self.next = next;
        self.last = Last::Points { line };
        (line, Milestone::Write)
    }

    /// Whether the midpoint of region 1's next decision still lies where the slope is above -1:
    /// `a^2 (y - 1/2) > b^2 (x + 1)`, doubled to stay in integers.
    #[inline]
    fn in_region1(&self) -> bool {
        self.a2() * (2 * i128::from(self.y) - 1) > 2 * self.b2() * (i128::from(self.x) + 1)
    }

    fn region(&self) -> u8 {
        match self.last {
            Last::TailTest { .. }
            | Last::TailAdvance
            | Last::Points {
                line: Line::TailPoints,
            } => 3,
            Last::Region2Init
            | Last::Region2Test { .. }
            | Last::ChoseSe2 { .. }
            | Last::ChoseS { .. }
            | Last::Region2Advance
            | Last::Points {
                line: Line::Region2Points,
            } => 2,
            _ => 1,
        }
    }
}

/// A quarter-integer held as four times its value, as a real for display.
fn quarters(value_x4: i128) -> f64 {
    value_x4 as f64 / 4.0
}

impl Stepper for EllipseStepper {
    type Item = Pixel;

    #[allow(
        clippy::too_many_lines,
        reason = "one match arm per listing line reads best as one match"
    )]
    fn step(&mut self, out: &mut Vec<Pixel>) -> Option<StepEvent> {
        let (a2, b2) = (self.a2(), self.b2());
        let (x, y) = (i128::from(self.x), i128::from(self.y));
        let (line, milestone) = match self.next {
            Next::Init => {
                self.x = 0;
                self.y = self.b;
                // 4 * (b^2 - a^2 b + a^2 / 4)
                self.d1_x4 = 4 * b2 - 4 * a2 * i128::from(self.b) + a2;
                self.next = Next::Points;
                self.last = Last::Init;
                (Line::Init, Milestone::Line)
            }
            Next::Points => {
                let (line, next) = match self.last {
                    Last::Init => (Line::FirstPoints, Next::Region1Test),
                    Last::Region1Advance => (Line::Region1Points, Next::Region1Test),
                    Last::Region2Advance => (Line::Region2Points, Next::Region2Test),
                    _ => (Line::TailPoints, Next::TailTest),
                };
                self.points_then(line, next, out)
            }
            Next::Region1Test => {
                let more = self.in_region1();
                self.next = if more {
                    Next::Region1Decide
                } else {
                    Next::Region2Init
                };
                self.last = Last::Region1Test { more };
                (
                    Line::Region1Loop,
                    if more {
                        Milestone::Line
                    } else {
                        Milestone::Phase
                    },
                )
            }
            Next::Region1Decide => {
                let before = self.d1_x4;
                self.next = Next::Region1Advance;
                if before < 0 {
                    self.d1_x4 += 4 * b2 * (2 * x + 3);
                    self.last = Last::ChoseE { before };
                    (Line::Region1E, Milestone::Line)
                } else {
                    self.d1_x4 += 4 * (b2 * (2 * x + 3) + a2 * (2 - 2 * y));
                    self.y -= 1;
                    self.last = Last::ChoseSe1 { before };
                    (Line::Region1Se, Milestone::Line)
                }
            }
            Next::Region1Advance => {
                self.x += 1;
                self.next = Next::Points;
                self.last = Last::Region1Advance;
                (Line::Region1Advance, Milestone::Line)
            }
            Next::Region2Init => {
                // 4 * (b^2 (x + 1/2)^2 + a^2 (y - 1)^2 - a^2 b^2)
                self.d2_x4 =
                    b2 * (2 * x + 1) * (2 * x + 1) + 4 * a2 * (y - 1) * (y - 1) - 4 * a2 * b2;
                self.next = Next::Region2Test;
                self.last = Last::Region2Init;
                (Line::Region2Init, Milestone::Line)
            }
            Next::Region2Test => {
                let more = self.y > 0;
                self.next = if more {
                    Next::Region2Decide
                } else {
                    Next::TailTest
                };
                self.last = Last::Region2Test { more };
                (
                    Line::Region2Loop,
                    if more {
                        Milestone::Line
                    } else {
                        Milestone::Phase
                    },
                )
            }
            Next::Region2Decide => {
                let before = self.d2_x4;
                self.next = Next::Region2Advance;
                if before < 0 {
                    self.d2_x4 += 4 * (b2 * (2 * x + 2) + a2 * (3 - 2 * y));
                    self.x += 1;
                    self.last = Last::ChoseSe2 { before };
                    (Line::Region2Se, Milestone::Line)
                } else {
                    self.d2_x4 += 4 * a2 * (3 - 2 * y);
                    self.last = Last::ChoseS { before };
                    (Line::Region2S, Milestone::Line)
                }
            }
            Next::Region2Advance => {
                self.y -= 1;
                self.next = Next::Points;
                self.last = Last::Region2Advance;
                (Line::Region2Advance, Milestone::Line)
            }
            Next::TailTest => {
                let more = self.x < self.a;
                self.next = if more { Next::TailAdvance } else { Next::Done };
                self.last = Last::TailTest { more };
                (
                    Line::TailLoop,
                    if more {
                        Milestone::Line
                    } else {
                        Milestone::Phase
                    },
                )
            }
            Next::TailAdvance => {
                self.x += 1;
                self.last = Last::TailAdvance;
                self.points_then(Line::TailPoints, Next::TailTest, out)
            }
            Next::Done => return None,
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let d1 = VarValue::Real(quarters(self.d1_x4));
        let d2 = VarValue::Real(quarters(self.d2_x4));
        let narration = match self.last {
            Last::Nothing => format!(
                "Ready to draw an ellipse with a = {}, b = {} around ({}, {}).",
                self.a, self.b, self.center[0], self.center[1]
            ),
            Last::Init => format!(
                "Start at (0, b) = (0, {}); d1 = F(1, b - 1/2) = {d1}.",
                self.b
            ),
            Last::Points { .. } => format!(
                "EllipsePoints: ({}, {}) and its 3 mirror images.",
                self.x, self.y
            ),
            Last::Region1Test { more: true } => {
                format!(
                    "The next midpoint is still in region 1 (slope above -1) at x = {}.",
                    self.x
                )
            }
            Last::Region1Test { more: false } => {
                format!(
                    "Region 1 ends at ({}, {}): the slope has passed -1.",
                    self.x, self.y
                )
            }
            Last::ChoseE { before } => format!(
                "d1 = {} < 0: M is inside the ellipse, choose E; d1 becomes {d1}.",
                VarValue::Real(quarters(before))
            ),
            Last::ChoseSe1 { before } => format!(
                "d1 = {} >= 0: M is on or outside the ellipse, choose SE; d1 becomes {d1}, y = {}.",
                VarValue::Real(quarters(before)),
                self.y
            ),
            Last::Region1Advance | Last::TailAdvance => format!("x = {}.", self.x),
            Last::Region2Init => format!(
                "Region 2 starts: d2 at the midpoint ({} + 1/2, {} - 1) is {d2}.",
                self.x, self.y
            ),
            Last::Region2Test { more: true } => format!("y = {} > 0: region 2 goes on.", self.y),
            Last::Region2Test { more: false } => {
                "y = 0: the quadrant's arc has reached the x axis.".to_owned()
            }
            Last::ChoseSe2 { before } => format!(
                "d2 = {} < 0: M is inside the ellipse, choose SE; d2 becomes {d2}, x = {}.",
                VarValue::Real(quarters(before)),
                self.x
            ),
            Last::ChoseS { before } => format!(
                "d2 = {} >= 0: M is on or outside the ellipse, choose S; d2 becomes {d2}.",
                VarValue::Real(quarters(before))
            ),
            Last::Region2Advance => format!("y = {}.", self.y),
            Last::TailTest { more: true } => {
                format!(
                    "x = {} < a = {}: the flat tip still needs pixels on the axis.",
                    self.x, self.a
                )
            }
            Last::TailTest { more: false } => "x = a: the ellipse is complete.".to_owned(),
        };
        StepInfo::new(narration)
            .var("region", i64::from(self.region().min(2)))
            .var("x", self.x)
            .var("y", self.y)
            .var("d1", d1)
            .var("d2", d2)
            .var("a", self.a)
            .var("b", self.b)
    }

    #[allow(
        clippy::too_many_lines,
        reason = "the candidates of both regions are drawn in one place"
    )]
    fn scene(&self, items: &[Pixel]) -> Scene {
        let [cx, cy] = self.center;
        let mut scene = grid_scene(
            [cx - self.a, cy - self.b],
            [cx + self.a, cy + self.b],
            items,
        );
        let center = at(cx, cy);
        let (af, bf) = (self.a as f64, self.b as f64);
        scene.push(Shape::Ellipse {
            center,
            radii: DVec2::new(af, bf),
            role: Role::Ideal,
        });
        // Where the tangent's slope is -1, the border between the regions: b^2 x = a^2 y on the ellipse.
        let norm = (af * af + bf * bf).sqrt();
        if norm > 0.0 {
            let switch = center + DVec2::new(af * af / norm, bf * bf / norm);
            scene.point(switch, "slope -1", Role::Guide);
            scene.dashed(center, switch, Role::Guide);
        }
        if self.last == Last::Nothing {
            return scene;
        }
        if matches!(self.last, Last::Points { .. }) {
            scene.cells(self.ellipse_points().to_vec(), Role::Chosen);
        }
        scene.cells(vec![[cx + self.x, cy + self.y]], Role::Current);
        let region_text = match self.region() {
            1 => "region 1: E or SE",
            2 => "region 2: SE or S",
            _ => "along the axis",
        };
        scene.text(
            center + DVec2::new(0.0, -0.5),
            region_text,
            Anchor::Center,
            Role::Label,
        );
        let midpoint_at = |px: i64, py: i64| at(cx + px, cy + py);
        let decision: Option<(DVec2, i128, &str)> = match (self.next, self.last) {
            (Next::Region1Decide, _) => Some((
                midpoint_at(self.x + 1, self.y) - DVec2::new(0.0, 0.5),
                self.d1_x4,
                "d1",
            )),
            (_, Last::ChoseE { before }) => Some((
                midpoint_at(self.x + 1, self.y) - DVec2::new(0.0, 0.5),
                before,
                "d1",
            )),
            (_, Last::ChoseSe1 { before }) => Some((
                midpoint_at(self.x + 1, self.y) + DVec2::new(0.0, 0.5),
                before,
                "d1",
            )),
            (Next::Region2Decide, _) => Some((
                midpoint_at(self.x, self.y - 1) + DVec2::new(0.5, 0.0),
                self.d2_x4,
                "d2",
            )),
            (_, Last::ChoseSe2 { before }) => Some((
                midpoint_at(self.x - 1, self.y - 1) + DVec2::new(0.5, 0.0),
                before,
                "d2",
            )),
            (_, Last::ChoseS { before }) => Some((
                midpoint_at(self.x, self.y - 1) + DVec2::new(0.5, 0.0),
                before,
                "d2",
            )),
            _ => None,
        };
        if let Some((midpoint, value_x4, name)) = decision {
            // The two candidates are the pixels on either side of the midpoint.
            let (first, second, names) = if name == "d1" {
                let x = midpoint.x.round() as i64;
                let y = (midpoint.y + 0.5).round() as i64;
                ([x, y], [x, y - 1], ["E", "SE"])
            } else {
                let x = (midpoint.x - 0.5).round() as i64;
                let y = midpoint.y.round() as i64;
                ([x, y], [x + 1, y], ["S", "SE"])
            };
            let chosen_second = match self.last {
                Last::ChoseSe1 { .. } | Last::ChoseS { .. } => Some(name == "d1"),
                Last::ChoseE { .. } | Last::ChoseSe2 { .. } => Some(name != "d1"),
                _ => None,
            };
            match chosen_second {
                Some(true) => {
                    scene.cells(vec![first], Role::Candidate);
                    scene.cells(vec![second], Role::Chosen);
                }
                Some(false) => {
                    scene.cells(vec![second], Role::Candidate);
                    scene.cells(vec![first], Role::Chosen);
                }
                None => scene.cells(vec![first, second], Role::Candidate),
            }
            scene.text(
                at(first[0], first[1]),
                names[0],
                Anchor::Center,
                Role::Label,
            );
            scene.text(
                at(second[0], second[1]),
                names[1],
                Anchor::Center,
                Role::Label,
            );
            let value = quarters(value_x4);
            scene.point(
                midpoint,
                format!("M  {name} = {}", VarValue::Real(value)),
                sign_role(value >= 0.0),
            );
        }
        scene
    }

    fn items_hint(&self) -> usize {
        usize::try_from(self.a + self.b).unwrap_or(0) * 4 + 4
    }
}

impl AlgorithmSpec for MidpointEllipse {
    type Input = EllipseInput;
    type Stepper = EllipseStepper;

    const META: Meta = Meta {
        id: "ellipse.midpoint",
        title: "Midpoint ellipse",
        section: "6.3",
        chapter: crate::chapters::SCAN_CONVERSION,
    };

    fn example_input() -> EllipseInput {
        EllipseInput {
            center: [0, 0],
            a: 10,
            b: 6,
        }
    }

    fn listing(_input: &EllipseInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &EllipseInput) -> Result<EllipseStepper, InputError> {
        check_point("center", input.center)?;
        InputError::check_non_negative("a", input.a, COORDINATE_BOUND)?;
        InputError::check_non_negative("b", input.b, COORDINATE_BOUND)?;
        Ok(EllipseStepper::new(input))
    }

    fn output(_input: &EllipseInput, items: &[Pixel]) -> Value {
        pixels_output(&distinct_in_order(items))
    }
}
