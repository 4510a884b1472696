//! Bresenham's midpoint line algorithm (script 6.1.2).
//!
//! In the first octant (0 <= dy <= dx) the stepper is the script's algorithm line for line:
//! `d = 2dy - dx`, `d <= 0` chooses E (`d += incE = 2dy`), otherwise NE (`d += incNE = 2(dy - dx)`).
//! Every other octant is reduced to the first by swapping and negating axes (Fig. 6.4) and each
//! pixel is mapped back.
//!
//! Conventions, which matter only where the midpoint M lies exactly on the line (`d = 0`):
//! - a tie chooses E, the step along the driving axis alone, as the script's `d <= 0` does;
//! - the line is drawn from `from` to `to`, so swapping the endpoints reflects the frame and can
//!   move a tied pixel to the other candidate;
//! - when |dx| = |dy| x is the driving axis (the diagonal needs no decision anyway).

use serde_json::Value;
use stepwise_core::{
    AlgorithmSpec, Anchor, InputError, Listing, Meta, Milestone, Role, Scene, StepEvent, StepInfo,
    Stepper, VarValue,
};

use super::{LineInput, Octant, Pixel, at, grid_scene, pixel, pixels_output, sign_role};

/// The registry entry.
pub struct Bresenham;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The deltas.
        Deltas => "dx = x1 - x0;  dy = y1 - y0",
        /// Reflect into the first octant.
        Reflect => "reflect into octant 1 (0 <= dy <= dx)",
        /// The decision variable and its increments.
        Init => "d = 2*dy - dx;  incE = 2*dy;  incNE = 2*(dy - dx)",
        /// The first pixel.
        Start => "x = x0;  y = y0;  write pixel (x, y)",
        /// The loop test.
        Loop => "while x < x1:",
        /// Choose E.
        ChooseE => "  if d <= 0:  d += incE   -- M above the line: E",
        /// Choose NE.
        ChooseNe => "  else:  d += incNE;  y += 1   -- M below the line: NE",
        /// Step x and write the pixel.
        Advance => "  x += 1;  write pixel (x, y)",
    }
}

/// Where the stepper is in the listing, in the listing's order (a value is known once the step
/// that computes it has run).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Next {
    Deltas,
    Reflect,
    Init,
    Start,
    Test,
    Decide,
    Advance,
    Done,
}

/// What the last step did, for narration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Last {
    Nothing,
    Deltas,
    Reflect,
    Init,
    Start,
    Test { more: bool },
    ChoseE { d_before: i64 },
    ChoseNe { d_before: i64 },
    Advance,
}

/// The state of a Bresenham run. Coordinates `x`, `y` are in the first-octant frame anchored at
/// `from`; [`Octant`] maps them back to the world.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BresenhamStepper {
    from: [i64; 2],
    to: [i64; 2],
    octant: Octant,
    /// |dx| and |dy| in the first-octant frame (dx along the driving axis).
    dx: i64,
    dy: i64,
    d: i64,
    inc_e: i64,
    inc_ne: i64,
    /// Offsets from `from` along the driving and the other axis.
    u: i64,
    v: i64,
    next: Next,
    last: Last,
}

impl BresenhamStepper {
    /// A stepper at step 0 for a validated input.
    pub fn new(input: &LineInput) -> Self {
        Self {
            from: input.from,
            to: input.to,
            octant: Octant::of(input.to[0] - input.from[0], input.to[1] - input.from[1]),
            dx: 0,
            dy: 0,
            d: 0,
            inc_e: 0,
            inc_ne: 0,
            u: 0,
            v: 0,
            next: Next::Deltas,
            last: Last::Nothing,
        }
    }

    /// The world pixel at first-octant offset `(u, v)`.
    #[inline]
    fn world(&self, u: i64, v: i64) -> [i64; 2] {
        let [x, y] = self.octant.world_int(u, v);
        [self.from[0] + x, self.from[1] + y]
    }

    #[inline]
    fn write(&self, out: &mut Vec<Pixel>) {
        let [x, y] = self.world(self.u, self.v);
        out.push(pixel(x, y));
    }

    fn current_text(&self) -> String {
        let [x, y] = self.world(self.u, self.v);
        format!("({x}, {y})")
    }
}

impl Stepper for BresenhamStepper {
    type Item = Pixel;

    #[inline]
    fn step(&mut self, out: &mut Vec<Pixel>) -> Option<StepEvent> {
        let (line, milestone) = match self.next {
            Next::Deltas => {
                self.next = Next::Reflect;
                self.last = Last::Deltas;
                (Line::Deltas, Milestone::Line)
            }
            Next::Reflect => {
                let raw = [self.to[0] - self.from[0], self.to[1] - self.from[1]];
                let (major, minor) = if self.octant.x_major {
                    (raw[0], raw[1])
                } else {
                    (raw[1], raw[0])
                };
                self.dx = major.abs();
                self.dy = minor.abs();
                self.next = Next::Init;
                self.last = Last::Reflect;
                (Line::Reflect, Milestone::Line)
            }
            Next::Init => {
                self.d = 2 * self.dy - self.dx;
                self.inc_e = 2 * self.dy;
                self.inc_ne = 2 * (self.dy - self.dx);
                self.next = Next::Start;
                self.last = Last::Init;
                (Line::Init, Milestone::Line)
            }
            Next::Start => {
                self.write(out);
                self.next = Next::Test;
                self.last = Last::Start;
                (Line::Start, Milestone::Write)
            }
            Next::Test => {
                let more = self.u < self.dx;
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
                let d_before = self.d;
                self.next = Next::Advance;
                if self.d <= 0 {
                    self.d += self.inc_e;
                    self.last = Last::ChoseE { d_before };
                    (Line::ChooseE, Milestone::Line)
                } else {
                    self.d += self.inc_ne;
                    self.v += 1;
                    self.last = Last::ChoseNe { d_before };
                    (Line::ChooseNe, Milestone::Line)
                }
            }
            Next::Advance => {
                self.u += 1;
                self.write(out);
                self.next = Next::Test;
                self.last = Last::Advance;
                (Line::Advance, Milestone::Write)
            }
            Next::Done => return None,
        };
        Some(StepEvent::new(line, milestone))
    }

    /// Executes whole passes of the loop body (test, decision, advance: three steps) at once while
    /// they fit in the budget, and single steps otherwise. The fields written are exactly those the
    /// three single steps write; `fused_runs_match_single_steps` checks this at every step count.
    #[inline]
    fn run(
        &mut self,
        out: &mut Vec<Pixel>,
        max_steps: usize,
        record: &mut impl FnMut(Milestone),
    ) -> usize {
        let mut done = 0;
        while done < max_steps {
            let passes = usize::try_from(self.dx - self.u)
                .unwrap_or(0)
                .min((max_steps - done) / 3);
            if self.next == Next::Test && passes > 0 {
                // The loop body's variables in locals, and the pixel moved by the octant's unit
                // steps instead of mapped from (u, v) each time: the same pixels, fewer loads.
                let origin = self.world(0, 0);
                let [eu, ev] = [self.world(1, 0), self.world(0, 1)]
                    .map(|[x, y]| [x - origin[0], y - origin[1]]);
                let mut at = self.world(self.u, self.v);
                let (mut d, mut v) = (self.d, self.v);
                out.reserve(passes);
                for _ in 0..passes {
                    if d <= 0 {
                        d += self.inc_e;
                    } else {
                        d += self.inc_ne;
                        v += 1;
                        at = [at[0] + ev[0], at[1] + ev[1]];
                    }
                    at = [at[0] + eu[0], at[1] + eu[1]];
                    out.push(pixel(at[0], at[1]));
                    record(Milestone::Line);
                    record(Milestone::Line);
                    record(Milestone::Write);
                }
                self.d = d;
                self.v = v;
                self.u += passes as i64;
                self.last = Last::Advance;
                done += 3 * passes;
            } else if let Some(event) = self.step(out) {
                record(event.milestone);
                done += 1;
            } else {
                break;
            }
        }
        done
    }

    fn info(&self) -> StepInfo {
        let narration = match self.last {
            Last::Nothing => format!(
                "Ready to draw from ({}, {}) to ({}, {}).",
                self.from[0], self.from[1], self.to[0], self.to[1]
            ),
            Last::Deltas => format!(
                "dx = {}, dy = {} in world coordinates.",
                self.to[0] - self.from[0],
                self.to[1] - self.from[1]
            ),
            Last::Reflect => format!(
                "{}; there dx = {}, dy = {}.",
                self.octant.describe(),
                self.dx,
                self.dy
            ),
            Last::Init => format!(
                "d = 2*{} - {} = {}, incE = {}, incNE = {}.",
                self.dy, self.dx, self.d, self.inc_e, self.inc_ne
            ),
            Last::Start => format!("Write the start pixel {}.", self.current_text()),
            Last::Test { more: true } => format!(
                "x = {} < x1 = {}: another column to go.",
                self.frame_x0() + self.u,
                self.frame_x0() + self.dx
            ),
            Last::Test { more: false } => {
                format!(
                    "x = x1 = {}: the line is complete with {} pixels.",
                    self.frame_x0() + self.u,
                    self.dx + 1
                )
            }
            Last::ChoseE { d_before } => format!(
                "d = {d_before} <= 0: the midpoint M is on or above the line, choose E; d becomes {}.",
                self.d
            ),
            Last::ChoseNe { d_before } => format!(
                "d = {d_before} > 0: the midpoint M is below the line, choose NE; d becomes {}, y = {}.",
                self.d,
                self.frame_y0() + self.v
            ),
            Last::Advance => format!(
                "x = {}: write pixel {}.",
                self.frame_x0() + self.u,
                self.current_text()
            ),
        };
        let started = !matches!(self.last, Last::Nothing | Last::Deltas);
        // "?" until the step that assigns a variable has run, as in the other listings.
        let known = |after: Next, value: i64| -> VarValue {
            if self.next > after {
                VarValue::Int(value)
            } else {
                VarValue::Text("?".to_owned())
            }
        };
        let mut info = StepInfo::new(narration)
            .var(
                "dx",
                known(
                    Next::Deltas,
                    if started {
                        self.dx
                    } else {
                        self.to[0] - self.from[0]
                    },
                ),
            )
            .var(
                "dy",
                known(
                    Next::Deltas,
                    if started {
                        self.dy
                    } else {
                        self.to[1] - self.from[1]
                    },
                ),
            )
            .var(
                "octant",
                known(Next::Reflect, i64::from(self.octant.number())),
            )
            .var("d", known(Next::Init, self.d))
            .var("incE", known(Next::Init, self.inc_e))
            .var("incNE", known(Next::Init, self.inc_ne))
            .var("x", known(Next::Init, self.frame_x0() + self.u))
            .var("y", known(Next::Init, self.frame_y0() + self.v))
            .var("x1", known(Next::Init, self.frame_x0() + self.dx));
        if self.octant.number() != 1 {
            info = info.var("pixel", self.current_text());
        }
        info
    }

    fn scene(&self, items: &[Pixel]) -> Scene {
        let (min, max) = (
            [self.from[0].min(self.to[0]), self.from[1].min(self.to[1])],
            [self.from[0].max(self.to[0]), self.from[1].max(self.to[1])],
        );
        let mut scene = grid_scene(min, max, items);
        scene.segment(
            at(self.from[0], self.from[1]),
            at(self.to[0], self.to[1]),
            Role::Ideal,
        );
        let origin = at(self.from[0], self.from[1]);
        let world = |u: f64, v: f64| origin + self.octant.world(u, v);
        if !matches!(
            self.last,
            Last::Nothing | Last::Deltas | Last::Reflect | Last::Init
        ) {
            let [x, y] = self.world(self.u, self.v);
            scene.cells(vec![[x, y]], Role::Current);
        }
        let deciding = self.next == Next::Decide;
        let decided = matches!(self.last, Last::ChoseE { .. } | Last::ChoseNe { .. });
        if deciding || decided {
            // Candidates relative to the pixel before the decision.
            let v0 = if matches!(self.last, Last::ChoseNe { .. }) {
                self.v - 1
            } else {
                self.v
            };
            let e = self.world(self.u + 1, v0);
            let ne = self.world(self.u + 1, v0 + 1);
            let chosen_ne = matches!(self.last, Last::ChoseNe { .. });
            let (chosen, other) = if chosen_ne { (ne, e) } else { (e, ne) };
            if decided {
                scene.cells(vec![other], Role::Candidate);
                scene.cells(vec![chosen], Role::Chosen);
            } else {
                scene.cells(vec![e, ne], Role::Candidate);
            }
            let d_shown = match self.last {
                Last::ChoseE { d_before } | Last::ChoseNe { d_before } => d_before,
                _ => self.d,
            };
            scene.text(at(e[0], e[1]), "E", Anchor::Center, Role::Label);
            scene.text(at(ne[0], ne[1]), "NE", Anchor::Center, Role::Label);
            let midpoint = world(self.u as f64 + 1.0, v0 as f64 + 0.5);
            scene.point(
                midpoint,
                format!("M  d = {d_shown}"),
                sign_role(d_shown > 0),
            );
        }
        scene.point(origin, "", Role::Ideal);
        scene.point(at(self.to[0], self.to[1]), "", Role::Ideal);
        scene
    }

    fn items_hint(&self) -> usize {
        let dx = (self.to[0] - self.from[0]).unsigned_abs();
        let dy = (self.to[1] - self.from[1]).unsigned_abs();
        usize::try_from(dx.max(dy) + 1).unwrap_or(0)
    }
}

impl BresenhamStepper {
    /// `x0` of the first-octant frame (the frame is anchored at `from`).
    fn frame_x0(&self) -> i64 {
        if self.octant.x_major {
            self.from[0]
        } else {
            self.from[1]
        }
    }

    /// `y0` of the first-octant frame.
    fn frame_y0(&self) -> i64 {
        if self.octant.x_major {
            self.from[1]
        } else {
            self.from[0]
        }
    }
}

impl AlgorithmSpec for Bresenham {
    type Input = LineInput;
    type Stepper = BresenhamStepper;

    const META: Meta = Meta {
        id: "line.bresenham",
        title: "Bresenham's midpoint line",
        section: "6.1.2",
        chapter: crate::chapters::SCAN_CONVERSION,
    };

    fn example_input() -> LineInput {
        LineInput {
            from: [0, 0],
            to: [11, 4],
        }
    }

    fn listing(_input: &LineInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &LineInput) -> Result<BresenhamStepper, InputError> {
        input.validate()?;
        Ok(BresenhamStepper::new(input))
    }

    fn output(_input: &LineInput, items: &[Pixel]) -> Value {
        pixels_output(items)
    }
}
