//! The digital differential analyzer (script 6.1.1): step the driving coordinate by one and add the
//! slope to the other, rounding it to a pixel.
//!
//! For |m| <= 1 x drives and y accumulates `m = dy/dx` per column, as in the script; for |m| > 1 the
//! roles of x and y swap and x accumulates `dx/dy` per row. The accumulated coordinate is a real
//! (`f64`) and is rounded half away from zero, like C's `round`. Lines run from `from` to `to`.

use serde_json::Value;
use stepwise_core::{
    AlgorithmSpec, DVec2, InputError, Listing, Meta, Milestone, Role, Scene, StepEvent, StepInfo,
    Stepper,
};

use super::{LineInput, Pixel, at, grid_scene, pixel, pixels_output};

/// The registry entry.
pub struct Dda;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The deltas.
        Deltas => "dx = x1 - x0;  dy = y1 - y0",
        /// x drives: the slope per column.
        XDrives => "if |dy| <= |dx|:  x drives, m = dy / |dx|",
        /// y drives: the inverse slope per row.
        YDrives => "else:  y drives, m = dx / |dy|   -- roles of x and y swap",
        /// The pixel count and the start.
        Init => "n = max(|dx|, |dy|);  x = x0;  y = y0",
        /// The loop test.
        Loop => "repeat n + 1 times:",
        /// Write the rounded pixel.
        Write => "  write pixel (x, round(y))   -- or (round(x), y) when y drives",
        /// Step both coordinates.
        Advance => "  step the driving coordinate by 1 towards the end;  add m to the other",
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Deltas,
    Slope,
    Init,
    Test,
    Write,
    Advance,
    Done,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Last {
    Nothing,
    Deltas,
    Slope,
    Init,
    Test { more: bool },
    Write { rounded: i64 },
    Advance,
}

/// The state of a DDA run.
#[derive(Debug, Clone)]
pub struct DdaStepper {
    from: [i64; 2],
    to: [i64; 2],
    x_major: bool,
    /// +1 or -1: the direction the driving coordinate moves.
    step: i64,
    /// The increment of the other coordinate per step.
    m: f64,
    n: i64,
    /// Steps done along the driving axis.
    k: i64,
    /// The driving coordinate (integer) and the other one (real).
    major: i64,
    minor: f64,
    next: Next,
    last: Last,
}

impl DdaStepper {
    /// A stepper at step 0 for a validated input.
    pub fn new(input: &LineInput) -> Self {
        Self {
            from: input.from,
            to: input.to,
            x_major: true,
            step: 1,
            m: 0.0,
            n: 0,
            k: 0,
            major: input.from[0],
            minor: input.from[1] as f64,
            next: Next::Deltas,
            last: Last::Nothing,
        }
    }

    #[inline]
    fn dx(&self) -> i64 {
        self.to[0] - self.from[0]
    }

    #[inline]
    fn dy(&self) -> i64 {
        self.to[1] - self.from[1]
    }

    /// The current position as (x, y) with the minor coordinate still real.
    fn position(&self) -> DVec2 {
        if self.x_major {
            DVec2::new(self.major as f64, self.minor)
        } else {
            DVec2::new(self.minor, self.major as f64)
        }
    }

    /// The pixel for the current position: the minor coordinate rounded.
    #[inline]
    fn rounded_pixel(&self) -> [i64; 2] {
        let rounded = self.minor.round() as i64;
        if self.x_major {
            [self.major, rounded]
        } else {
            [rounded, self.major]
        }
    }
}

impl Stepper for DdaStepper {
    type Item = Pixel;

    #[inline]
    fn step(&mut self, out: &mut Vec<Pixel>) -> Option<StepEvent> {
        let (line, milestone) = match self.next {
            Next::Deltas => {
                self.next = Next::Slope;
                self.last = Last::Deltas;
                (Line::Deltas, Milestone::Line)
            }
            Next::Slope => {
                let (dx, dy) = (self.dx(), self.dy());
                self.x_major = dy.abs() <= dx.abs();
                let (major, minor) = if self.x_major { (dx, dy) } else { (dy, dx) };
                self.step = if major < 0 { -1 } else { 1 };
                // A one-pixel line has no slope; 0 keeps the single step well defined.
                self.m = if major == 0 {
                    0.0
                } else {
                    minor as f64 / major.abs() as f64
                };
                self.next = Next::Init;
                self.last = Last::Slope;
                (
                    if self.x_major {
                        Line::XDrives
                    } else {
                        Line::YDrives
                    },
                    Milestone::Line,
                )
            }
            Next::Init => {
                self.n = self.dx().abs().max(self.dy().abs());
                let (major, minor) = if self.x_major {
                    (self.from[0], self.from[1])
                } else {
                    (self.from[1], self.from[0])
                };
                self.major = major;
                self.minor = minor as f64;
                self.next = Next::Test;
                self.last = Last::Init;
                (Line::Init, Milestone::Line)
            }
            Next::Test => {
                let more = self.k <= self.n;
                self.next = if more { Next::Write } else { Next::Done };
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
            Next::Write => {
                let [x, y] = self.rounded_pixel();
                out.push(pixel(x, y));
                self.next = Next::Advance;
                self.last = Last::Write {
                    rounded: self.minor.round() as i64,
                };
                (Line::Write, Milestone::Write)
            }
            Next::Advance => {
                self.k += 1;
                self.major += self.step;
                self.minor += self.m;
                self.next = Next::Test;
                self.last = Last::Advance;
                (Line::Advance, Milestone::Line)
            }
            Next::Done => return None,
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let (driving, other) = if self.x_major { ("x", "y") } else { ("y", "x") };
        let narration = match self.last {
            Last::Nothing => format!(
                "Ready to draw from ({}, {}) to ({}, {}).",
                self.from[0], self.from[1], self.to[0], self.to[1]
            ),
            Last::Deltas => format!("dx = {}, dy = {}.", self.dx(), self.dy()),
            Last::Slope if self.n == 0 && self.dx() == 0 && self.dy() == 0 => {
                "Both endpoints are the same pixel: no slope, one pixel to write.".to_owned()
            }
            Last::Slope if self.x_major => format!(
                "|dy| <= |dx|: x drives; y grows by m = {}/{} = {} per column.",
                self.dy(),
                self.dx().abs(),
                format_real(self.m)
            ),
            Last::Slope => format!(
                "|dy| > |dx|: y drives and the roles swap; x grows by {}/{} = {} per row.",
                self.dx(),
                self.dy().abs(),
                format_real(self.m)
            ),
            Last::Init => format!(
                "n = {}: {} pixels to write, starting at the first endpoint.",
                self.n,
                self.n + 1
            ),
            Last::Test { more: true } => format!("Pixel {} of {}.", self.k + 1, self.n + 1),
            Last::Test { more: false } => format!("All {} pixels written.", self.n + 1),
            Last::Write { rounded } => {
                let [x, y] = self.rounded_pixel();
                format!(
                    "round({other} = {}) = {rounded}: write pixel ({x}, {y}).",
                    format_real(self.minor)
                )
            }
            Last::Advance => format!(
                "{driving} = {}, {other} = {} (+ {}).",
                self.major,
                format_real(self.minor),
                format_real(self.m)
            ),
        };
        let position = self.position();
        StepInfo::new(narration)
            .var("dx", self.dx())
            .var("dy", self.dy())
            .var("m", self.m)
            .var("n", self.n)
            .var("x", position.x)
            .var("y", position.y)
    }

    fn scene(&self, items: &[Pixel]) -> Scene {
        let input = LineInput {
            from: self.from,
            to: self.to,
        };
        let (min, max) = input.bounds();
        let mut scene = grid_scene(min, max, items);
        scene.segment(
            at(self.from[0], self.from[1]),
            at(self.to[0], self.to[1]),
            Role::Ideal,
        );
        let looping = matches!(
            self.last,
            Last::Test { more: true } | Last::Write { .. } | Last::Advance
        );
        if looping {
            let position = self.position();
            // The two pixels the real coordinate lies between; rounding picks the nearer.
            let low = self.minor.floor() as i64;
            let high = self.minor.ceil() as i64;
            let candidates: Vec<[i64; 2]> = [low, high]
                .into_iter()
                .map(|c| {
                    if self.x_major {
                        [self.major, c]
                    } else {
                        [c, self.major]
                    }
                })
                .collect();
            if matches!(self.last, Last::Write { .. }) {
                scene.cells(vec![self.rounded_pixel()], Role::Chosen);
            } else if self.k <= self.n {
                scene.cells(candidates, Role::Candidate);
            }
            if self.k <= self.n {
                let label = format!("({}, {})", format_real(position.x), format_real(position.y));
                scene.point(position, label, Role::Midpoint);
            }
        }
        scene
    }

    fn items_hint(&self) -> usize {
        usize::try_from(self.dx().abs().max(self.dy().abs()) + 1).unwrap_or(0)
    }
}

/// A real number with at most four decimals.
fn format_real(value: f64) -> String {
    stepwise_core::VarValue::Real(value).to_string()
}

impl AlgorithmSpec for Dda {
    type Input = LineInput;
    type Stepper = DdaStepper;

    const META: Meta = Meta {
        id: "line.dda",
        title: "Digital differential analyzer (DDA)",
        section: "6.1.1",
        chapter: crate::chapters::SCAN_CONVERSION,
    };

    fn example_input() -> LineInput {
        LineInput {
            from: [0, 0],
            to: [9, 4],
        }
    }

    fn listing(_input: &LineInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &LineInput) -> Result<DdaStepper, InputError> {
        input.validate()?;
        Ok(DdaStepper::new(input))
    }

    fn output(_input: &LineInput, items: &[Pixel]) -> Value {
        pixels_output(items)
    }
}
