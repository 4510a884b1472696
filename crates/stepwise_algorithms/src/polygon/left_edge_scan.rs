//! Scan conversion of a left polygon edge with integers only (script 6.4.4): `x` moves by `1/m` per
//! scanline, kept as a numerator that overflows its denominator.
//!
//! Starting with `inc = denom` makes `x` the ceiling of the edge's exact `x` on every scanline, the
//! leftmost pixel inside the polygon. The script's listing covers edges leaning right by at most one
//! pixel per scanline (`0 <= num <= denom`); the overflow test becomes a loop for flatter edges, and a
//! mirror loop handles edges leaning left (see `docs/errata.md`).

use serde_json::Value;
use stepwise_core::{
    AlgorithmSpec, InputError, Listing, Meta, Milestone, Role, Scene, StepEvent, StepInfo, Stepper,
};

use crate::raster::{LineInput, Pixel, at, grid_scene, pixel, pixels_output};

/// The registry entry.
pub struct LeftEdgeScan;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// Start at the lower end with the counter.
        Init => "x = xmin;  num = xmax - xmin;  denom = ymax - ymin;  inc = denom",
        /// The scanline loop.
        Loop => "for y = ymin to ymax:",
        /// Write the pixel.
        Write => "  write pixel (x, y)",
        /// Add the run to the counter.
        Add => "  inc += num",
        /// Overflow: step x right.
        Carry => "  while inc > denom:  x += 1;  inc -= denom     -- overflow: round up",
        /// Underflow: step x left.
        Borrow => "  while inc <= 0:  x -= 1;  inc += denom        -- an edge leaning left",
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Init,
    Test,
    Write,
    Add,
    Carry,
    Done,
}

/// The state of a left-edge scan.
#[derive(Debug, Clone)]
pub struct LeftEdgeStepper {
    from: [i64; 2],
    to: [i64; 2],
    x: i64,
    y: i64,
    num: i64,
    denom: i64,
    inc: i64,
    next: Next,
    /// The line last executed and how far x moved (for the loop test: whether it went on).
    last: Option<(Line, i64)>,
}

impl LeftEdgeStepper {
    /// A stepper at step 0 for an edge going up from `from` to `to`.
    pub fn new(input: &LineInput) -> Self {
        Self {
            from: input.from,
            to: input.to,
            x: input.from[0],
            y: input.from[1],
            num: 0,
            denom: 0,
            inc: 0,
            next: Next::Init,
            last: None,
        }
    }
}

impl Stepper for LeftEdgeStepper {
    type Item = Pixel;

    fn step(&mut self, out: &mut Vec<Pixel>) -> Option<StepEvent> {
        let event = match self.next {
            Next::Init => {
                self.x = self.from[0];
                self.y = self.from[1];
                self.num = self.to[0] - self.from[0];
                self.denom = self.to[1] - self.from[1];
                self.inc = self.denom;
                self.next = Next::Test;
                self.last = Some((Line::Init, 0));
                StepEvent::new(Line::Init, Milestone::Line)
            }
            Next::Test => {
                let more = self.y <= self.to[1];
                self.next = if more { Next::Write } else { Next::Done };
                self.last = Some((Line::Loop, i64::from(more)));
                StepEvent::new(
                    Line::Loop,
                    if more {
                        Milestone::Line
                    } else {
                        Milestone::Phase
                    },
                )
            }
            Next::Write => {
                out.push(pixel(self.x, self.y));
                self.next = Next::Add;
                self.last = Some((Line::Write, 0));
                StepEvent::new(Line::Write, Milestone::Write)
            }
            Next::Add => {
                self.inc += self.num;
                self.next = Next::Carry;
                self.last = Some((Line::Add, 0));
                StepEvent::new(Line::Add, Milestone::Line)
            }
            Next::Carry => {
                // Both loops as one step each: the whole carry of this scanline at once.
                let (line, moved) = if self.inc > self.denom {
                    let carry = (self.inc - 1) / self.denom;
                    self.x += carry;
                    self.inc -= carry * self.denom;
                    (Line::Carry, carry)
                } else if self.inc <= 0 {
                    let borrow = (-self.inc) / self.denom + 1;
                    self.x -= borrow;
                    self.inc += borrow * self.denom;
                    (Line::Borrow, -borrow)
                } else {
                    (Line::Carry, 0)
                };
                self.y += 1;
                self.next = Next::Test;
                self.last = Some((line, moved));
                StepEvent::new(line, Milestone::Line)
            }
            Next::Done => return None,
        };
        Some(event)
    }

    fn info(&self) -> StepInfo {
        let narration = match self.last {
            None => format!(
                "Ready to scan the left edge from ({}, {}) up to ({}, {}).",
                self.from[0], self.from[1], self.to[0], self.to[1]
            ),
            Some((Line::Init, _)) => format!(
                "num = {}, denom = {}, inc starts at denom = {}.",
                self.num, self.denom, self.inc
            ),
            Some((Line::Loop, 1)) => format!("Scanline y = {}.", self.y),
            Some((Line::Loop, _)) => "Past ymax: the edge is scanned.".to_owned(),
            Some((Line::Write, _)) => format!("Write pixel ({}, {}).", self.x, self.y),
            Some((Line::Add, _)) => format!("inc = {} after adding num.", self.inc),
            Some((_, 0)) => format!("inc = {} <= denom: x stays; next scanline.", self.inc),
            Some((Line::Carry, moved)) => format!(
                "inc overflowed: x += {moved} to {}, inc = {}.",
                self.x, self.inc
            ),
            Some((_, moved)) => format!(
                "inc fell to 0 or below: x -= {} to {}, inc = {}.",
                -moved, self.x, self.inc
            ),
        };
        StepInfo::new(narration)
            .var("x", self.x)
            .var("y", self.y)
            .var("num", self.num)
            .var("denom", self.denom)
            .var("inc", self.inc)
    }

    fn scene(&self, items: &[Pixel]) -> Scene {
        let lo = [self.from[0].min(self.to[0]), self.from[1]];
        let hi = [self.from[0].max(self.to[0]), self.to[1]];
        let mut scene = grid_scene(lo, hi, items);
        scene.segment(
            at(self.from[0], self.from[1]),
            at(self.to[0], self.to[1]),
            Role::Ideal,
        );
        if self.last.is_some() && self.next != Next::Done {
            scene.cells(vec![[self.x, self.y]], Role::Current);
        }
        scene
    }
}

impl AlgorithmSpec for LeftEdgeScan {
    type Input = LineInput;
    type Stepper = LeftEdgeStepper;

    const META: Meta = Meta {
        id: "edge.left_scan",
        title: "Left edge scan with integer overflow",
        section: "6.4.4",
        chapter: crate::chapters::SCAN_CONVERSION,
    };

    fn example_input() -> LineInput {
        LineInput {
            from: [2, 1],
            to: [7, 9],
        }
    }

    fn listing(_input: &LineInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &LineInput) -> Result<LeftEdgeStepper, InputError> {
        input.validate()?;
        if input.to[1] <= input.from[1] {
            return Err(InputError::field(
                "to[1]",
                format!(
                    "{} must be above from[1] = {}: a left edge is scanned upwards",
                    input.to[1], input.from[1]
                ),
            ));
        }
        Ok(LeftEdgeStepper::new(input))
    }

    fn output(_input: &LineInput, items: &[Pixel]) -> Value {
        pixels_output(items)
    }
}
