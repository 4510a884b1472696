//! Jittered samples (script 11.3.5, (11.39)-(11.43)): the domain cut into `nx` x `ny` cells, one
//! sample per cell, at the cell's centre moved by two independent offsets, each uniform over
//! `α` times the cell's side. `α = 1` spreads a sample over its whole cell, and the expected
//! periodogram is `1 - |γ(k)|²` away from the grid's frequencies, with
//! `γ(k) = sinc(α kx / nx) sinc(α ky / ny)` (normalized sinc, `sin(πt)/(πt)`; (11.42)-(11.43) in
//! 2D), plus spikes of height `n |γ(k)|²` at the multiples of the grid's frequency: `α = 0` is the
//! regular grid, which aliases.
//!
//! ```
//! use stepwise_algorithms::sampling::jitter::{JitterInput, jittered};
//!
//! let input = JitterInput { cells: [4, 3], width: 8.0, height: 6.0, alpha: 1.0, seed: 5 };
//! let points = jittered(&input);
//! assert_eq!(points.len(), 12);
//! // Cell (1, 0) is [2, 4) x [0, 2).
//! assert!((2.0..4.0).contains(&points[1][0]) && (0.0..2.0).contains(&points[1][1]));
//! ```

use std::rc::Rc;

use glam::DVec2;
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field, Number};
use stepwise_core::{
    AlgorithmSpec, Edit, InputError, Listing, Meta, Milestone, Role, Scene, Series, Shape,
    StepInfo, VarValue, WorldRect,
};

use crate::color::num;
use crate::sampling::outline;
use crate::sampling::periodogram::{add_panels, periodogram, radial_average};
use crate::signal::sinc;
use crate::trace::{Recorder, Snapshot, TraceStepper};

/// The registry entry.
pub struct Jitter;

/// The most cells.
pub const MAX_CELLS: usize = 4096;

/// The largest side of the domain.
pub const MAX_SIDE: f64 = 64.0;

/// The grid, the domain, the jitter and the seed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JitterInput {
    /// Cells across and up, `[nx, ny]`.
    pub cells: [u32; 2],
    /// The domain's width.
    pub width: f64,
    /// The domain's height.
    pub height: f64,
    /// The jitter interval as a share of the cell: 0 (the regular grid) to 1 (the whole cell).
    pub alpha: f64,
    /// The random generator's seed: the same seed gives the same samples.
    pub seed: u32,
}

impl Edit for JitterInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        let mut cells = [i64::from(self.cells[0]), i64::from(self.cells[1])];
        e.integers(
            &Field::new("cells", "cells across and up"),
            &mut cells,
            &Number::range(1.0, 64.0),
        );
        self.cells = cells.map(|c| u32::try_from(c.max(0)).unwrap_or(u32::MAX));
        let side = Number {
            decimals: 1,
            ..Number::range(1.0, MAX_SIDE)
        };
        e.real(&Field::new("width", "domain width"), &mut self.width, &side);
        e.real(
            &Field::new("height", "domain height"),
            &mut self.height,
            &side,
        );
        e.real(
            &Field::new("alpha", "jitter interval α (share of a cell)"),
            &mut self.alpha,
            &Number {
                decimals: 2,
                slider: true,
                ..Number::range(0.0, 1.0)
            },
        );
        e.size(
            &Field::new("seed", "random seed"),
            &mut self.seed,
            &Number::range(0.0, f64::from(u32::MAX)),
        );
    }
}

impl JitterInput {
    /// Checks the cells (each ≥ 1, at most [`MAX_CELLS`] in all), the sides (1 ..= [`MAX_SIDE`])
    /// and α (0 ..= 1).
    pub fn validated(&self) -> Result<(), InputError> {
        let [nx, ny] = self.cells;
        if nx == 0 || ny == 0 {
            return Err(InputError::field(
                "cells",
                "a grid needs at least one cell across and one up",
            ));
        }
        if u64::from(nx) * u64::from(ny) > MAX_CELLS as u64 {
            return Err(InputError::field(
                "cells",
                format!("{nx} x {ny} cells is more than the {MAX_CELLS} allowed"),
            ));
        }
        for (name, side) in [("width", self.width), ("height", self.height)] {
            if !side.is_finite() || !(1.0..=MAX_SIDE).contains(&side) {
                return Err(InputError::field(
                    name,
                    format!("{side} is not a side from 1 to {MAX_SIDE}"),
                ));
            }
        }
        if !self.alpha.is_finite() || !(0.0..=1.0).contains(&self.alpha) {
            return Err(InputError::field(
                "alpha",
                format!("{} is not a jitter interval from 0 to 1", self.alpha),
            ));
        }
        Ok(())
    }

    fn cell_size(&self) -> DVec2 {
        DVec2::new(
            self.width / f64::from(self.cells[0]),
            self.height / f64::from(self.cells[1]),
        )
    }
}

/// One sample per cell, row by row from the bottom, left to right: the cell's centre plus
/// `α (u - 1/2)` cells across and `α (v - 1/2)` up, `u` and `v` uniform in [0, 1).
pub fn jittered(input: &JitterInput) -> Vec<[f64; 2]> {
    let mut rng = fastrand::Rng::with_seed(u64::from(input.seed));
    let cell = input.cell_size();
    let [nx, ny] = input.cells;
    let mut points = Vec::with_capacity(nx as usize * ny as usize);
    for j in 0..ny {
        for i in 0..nx {
            let (u, v) = (rng.f64(), rng.f64());
            points.push([
                (f64::from(i) + 0.5 + input.alpha * (u - 0.5)) * cell.x,
                (f64::from(j) + 0.5 + input.alpha * (v - 0.5)) * cell.y,
            ]);
        }
    }
    points
}

/// The expected periodogram of jittered samples on the same frequencies as [`periodogram`]:
/// `1 - |γ|²`, plus `n |γ|²` where `k` is a multiple of the grid's frequency (DC included).
pub fn expected_periodogram(input: &JitterInput, size: usize) -> Vec<Vec<f64>> {
    let [nx, ny] = input.cells;
    let n = f64::from(nx) * f64::from(ny);
    let half = (size / 2) as i64;
    (0..size as i64)
        .map(|j| {
            let ky = j - half;
            (0..size as i64)
                .map(|i| {
                    let kx = i - half;
                    let gamma = sinc(input.alpha * kx as f64 / f64::from(nx))
                        * sinc(input.alpha * ky as f64 / f64::from(ny));
                    let g2 = gamma * gamma;
                    let on_lattice = kx % i64::from(nx) == 0 && ky % i64::from(ny) == 0;
                    1.0 - g2 + if on_lattice { n * g2 } else { 0.0 }
                })
                .collect()
        })
        .collect()
}

stepwise_core::listing! {
    /// The lines of jittering.
    pub enum Line {
        /// The grid.
        Start => "cut the domain into nx x ny cells of w/nx x h/ny",
        /// A cell's centre, where the regular grid samples.
        Centre => "for each cell (i, j):   y = ((i + 1/2) w/nx, (j + 1/2) h/ny)   -- the regular grid's sample",
        /// The sample moved.
        Sample => "    x = y + (α (u - 1/2) w/nx, α (v - 1/2) h/ny),   u, v uniform in [0, 1)   -- (11.39)",
        /// The result.
        Return => "return the samples",
    }
}

/// What is written for good: a sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Written {
    /// A sample's position.
    Sample([f64; 2]),
}

/// A measured periodogram and the expected one, rows of powers with DC at the centre.
pub type Powers = (Vec<Vec<f64>>, Vec<Vec<f64>>);

/// The state after a step.
#[derive(Debug, Clone, PartialEq)]
pub struct JitterState {
    /// The input.
    pub input: JitterInput,
    /// Every sample, in order.
    pub points: Rc<[[f64; 2]]>,
    /// Cells visited so far (the last one's sample perhaps not yet moved).
    pub placed: usize,
    /// Whether the last cell's sample has been moved off its centre.
    pub moved: bool,
    /// The periodogram and its expected value, once returned.
    pub power: Option<Rc<Powers>>,
}

/// The frequencies per side of the periodogram shown.
pub const PERIODOGRAM_SIZE: usize = 64;

impl Snapshot for JitterState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let nx = self.input.cells[0] as usize;
        let info = info.var("samples", VarValue::Text(self.placed.to_string()));
        match self.placed.checked_sub(1) {
            Some(last) if self.power.is_none() => {
                let p = self.points[last];
                info.var(
                    "cell",
                    VarValue::Text(format!("({}, {})", last % nx, last / nx)),
                )
                .var(
                    "x",
                    VarValue::Text(format!("({}, {})", num(p[0]), num(p[1]))),
                )
            }
            _ => info
                .var("cell", VarValue::Text("-".to_owned()))
                .var("x", VarValue::Text("-".to_owned())),
        }
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        draw(self)
    }
}

fn draw(st: &JitterState) -> Scene {
    let input = &st.input;
    let cell = input.cell_size();
    let [nx, ny] = input.cells;
    let margin = cell.max_element();
    let mut scene = Scene::new(WorldRect::from_corners(
        DVec2::splat(-margin),
        DVec2::new(input.width + margin, input.height + margin),
    ))
    .titled(format!(
        "{} of {} jittered samples, α = {}",
        st.placed,
        st.points.len(),
        num(input.alpha)
    ));
    for i in 0..=nx {
        let x = f64::from(i) * cell.x;
        scene.segment(DVec2::new(x, 0.0), DVec2::new(x, input.height), Role::Grid);
    }
    for j in 0..=ny {
        let y = f64::from(j) * cell.y;
        scene.segment(DVec2::new(0.0, y), DVec2::new(input.width, y), Role::Grid);
    }
    outline(&mut scene, input.width, input.height);
    let nx = nx as usize;
    for (index, p) in st.points[..st.placed].iter().enumerate() {
        let at = DVec2::new(p[0], p[1]);
        let centre = DVec2::new(
            ((index % nx) as f64 + 0.5) * cell.x,
            ((index / nx) as f64 + 0.5) * cell.y,
        );
        let current = index + 1 == st.placed && st.power.is_none();
        if current {
            // The square the jitter may move the sample within: α of the cell around its centre.
            let half = cell * input.alpha / 2.0;
            scene.push(Shape::Polygon {
                points: vec![
                    centre - half,
                    centre + DVec2::new(half.x, -half.y),
                    centre + half,
                    centre + DVec2::new(-half.x, half.y),
                ],
                role: Role::Candidate,
            });
        }
        if current && !st.moved {
            // Only the centre so far.
            scene.point(centre, "y", Role::Current);
            continue;
        }
        if current {
            scene.push(Shape::Point {
                at: centre,
                label: Some("centre".to_owned()),
                role: Role::Guide,
            });
            scene.push(Shape::Arrow {
                from: centre,
                to: at,
                role: Role::Current,
            });
        }
        scene.push(Shape::Point {
            at,
            label: None,
            role: if current { Role::Current } else { Role::Set },
        });
    }
    if let Some(power) = &st.power {
        let (measured, expected) = &**power;
        add_panels(
            &mut scene,
            measured,
            "radial average against 1 - |γ|² of (11.43)".to_owned(),
            Series {
                name: "expected (11.43)".to_owned(),
                points: radial_average(expected),
                role: Role::Guide,
                filled: false,
                dashed: true,
            },
        );
    }
    scene
}

/// Records the run: a step per cell.
pub fn run(input: &JitterInput) -> TraceStepper<JitterState> {
    let points: Rc<[[f64; 2]]> = jittered(input).into();
    let cell = input.cell_size();
    let mut st = JitterState {
        input: input.clone(),
        points: Rc::clone(&points),
        placed: 0,
        moved: false,
        power: None,
    };
    let mut rec = Recorder::new(
        format!(
            "Jittering (11.39): one sample per cell of a regular grid, moved from the cell's \
             centre by a random offset of at most α/2 = {} of a cell each way.",
            num(input.alpha / 2.0)
        ),
        &st,
    );
    rec.line(
        Line::Start,
        format!(
            "{} x {} cells of {} x {}.",
            input.cells[0],
            input.cells[1],
            num(cell.x),
            num(cell.y)
        ),
        &st,
    );
    let nx = input.cells[0] as usize;
    for (index, p) in points.iter().enumerate() {
        st.placed = index + 1;
        st.moved = false;
        let (i, j) = (index % nx, index / nx);
        let centre = [(i as f64 + 0.5) * cell.x, (j as f64 + 0.5) * cell.y];
        rec.line(
            Line::Centre,
            format!(
                "Cell ({i}, {j}): its centre y = ({}, {}) is where a regular grid samples.",
                num(centre[0]),
                num(centre[1])
            ),
            &st,
        );
        st.moved = true;
        let offset = [p[0] - centre[0], p[1] - centre[1]];
        rec.write(
            Line::Sample,
            Milestone::Write,
            format!(
                "Jittered by ({}, {}), at most α/2 of a cell each way: x = ({}, {}).",
                num(offset[0]),
                num(offset[1]),
                num(p[0]),
                num(p[1])
            ),
            &st,
            vec![Written::Sample(*p)],
        );
    }
    let measured = periodogram(&points, input.width, input.height, PERIODOGRAM_SIZE);
    let expected = expected_periodogram(input, PERIODOGRAM_SIZE);
    st.power = Some(Rc::new((measured, expected)));
    let spikes = if input.alpha < 1.0 {
        format!(
            "With α = {} < 1 the jitter does not fill the cells: spikes of height n |γ|² stay \
             at multiples of the grid's frequency ({} cycles across), where a regular grid \
             aliases.",
            num(input.alpha),
            input.cells[0]
        )
    } else {
        "With α = 1, |γ|² is 0 at every multiple of the grid's frequency: the spikes that \
         alias are gone, and the power is 1 - sinc² noise, low near the centre."
            .to_owned()
    };
    rec.line(
        Line::Return,
        format!("{} samples. {spikes}", points.len()),
        &st,
    );
    rec.finish()
}

impl AlgorithmSpec for Jitter {
    type Input = JitterInput;
    type Stepper = TraceStepper<JitterState>;

    const META: Meta = Meta {
        id: "sampling.jitter",
        title: "Jittered samples",
        section: "11.3.5",
        chapter: crate::chapters::ANTIALIASING,
    };

    fn example_input() -> JitterInput {
        presets::whole_cells()
    }

    fn presets() -> Vec<(&'static str, JitterInput)> {
        vec![
            ("α = 1: jitter over whole cells", presets::whole_cells()),
            (
                "α = 0.5: spikes at the grid's frequency",
                presets::half_cells(),
            ),
            ("α = 0: the regular grid", presets::regular()),
        ]
    }

    fn listing(_input: &JitterInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &JitterInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(_input: &JitterInput, items: &[Written]) -> Value {
        let points: Vec<[f64; 2]> = items.iter().map(|Written::Sample(p)| *p).collect();
        json!({ "points": points })
    }
}

/// The presets' inputs.
pub mod presets {
    use super::JitterInput;

    fn grid(alpha: f64) -> JitterInput {
        JitterInput {
            cells: [16, 16],
            width: 16.0,
            height: 16.0,
            alpha,
            seed: 4,
        }
    }

    /// 16 x 16 cells, α = 1.
    pub fn whole_cells() -> JitterInput {
        grid(1.0)
    }

    /// 16 x 16 cells, α = 0.5.
    pub fn half_cells() -> JitterInput {
        grid(0.5)
    }

    /// 16 x 16 cells, α = 0.
    pub fn regular() -> JitterInput {
        grid(0.0)
    }
}
