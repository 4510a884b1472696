//! The periodogram of any point set (script 11.3.5: the spectral estimate behind (11.33)-(11.43)),
//! a row of frequencies `ky` per step: each power is `|Σ_j exp(-2πi k·x_j)|² / n` (see
//! [`crate::sampling::periodogram`]), then the radial average.
//!
//! ```
//! use stepwise_algorithms::sampling::spectrum::SpectrumInput;
//!
//! let input = SpectrumInput { points: vec![[0.5, 0.5]], width: 1.0, height: 1.0, size: 4 };
//! assert!(input.validated().is_ok());
//! ```

use std::rc::Rc;

use glam::DVec2;
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field, Number};
use stepwise_core::{
    AlgorithmSpec, Edit, InputError, Listing, Meta, Milestone, Role, Scene, Shape, StepInfo,
    VarValue, WorldRect,
};

use crate::color::num;
use crate::sampling::outline;
use crate::sampling::periodogram::{
    MAX_SIZE, add_panels, image, periodogram, radial_average, white_noise,
};
use crate::trace::{Recorder, Snapshot, TraceStepper};

/// The registry entry.
pub struct Spectrum;

/// The most points.
pub const MAX_POINTS: usize = 4096;

/// The largest side of the domain.
pub const MAX_SIDE: f64 = 1e4;

/// Points in a domain, and the periodogram's size.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpectrumInput {
    /// The points, `[x, y]` with `0 ≤ x < width`, `0 ≤ y < height`.
    pub points: Vec<[f64; 2]>,
    /// The domain's width.
    pub width: f64,
    /// The domain's height.
    pub height: f64,
    /// Frequencies per side, `kx` and `ky` from `-size/2` to `size - size/2 - 1`.
    pub size: usize,
}

impl Edit for SpectrumInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.polygon_2d(
            &Field::new("points", "the points"),
            &mut self.points,
            &Number::range(0.0, MAX_SIDE),
        );
        let side = Number {
            decimals: 1,
            ..Number::range(0.1, MAX_SIDE)
        };
        e.real(&Field::new("width", "domain width"), &mut self.width, &side);
        e.real(
            &Field::new("height", "domain height"),
            &mut self.height,
            &side,
        );
        let mut frequencies = self.size as u32;
        e.size(
            &Field::new("size", "frequencies per side"),
            &mut frequencies,
            &Number::range(1.0, MAX_SIZE as f64),
        );
        self.size = frequencies as usize;
    }
}

impl SpectrumInput {
    /// Checks the domain (finite sides, 0 < side ≤ [`MAX_SIDE`]), the points (1 ..=
    /// [`MAX_POINTS`], finite, in the domain) and the size (1 ..= [`MAX_SIZE`]).
    pub fn validated(&self) -> Result<(), InputError> {
        for (name, side) in [("width", self.width), ("height", self.height)] {
            if !side.is_finite() || side <= 0.0 || side > MAX_SIDE {
                return Err(InputError::field(
                    name,
                    format!("{side} is not a side greater than 0 and at most {MAX_SIDE}"),
                ));
            }
        }
        if self.points.is_empty() {
            return Err(InputError::field(
                "points",
                "there are no points: give at least one",
            ));
        }
        if self.points.len() > MAX_POINTS {
            return Err(InputError::field(
                "points",
                format!(
                    "{} points is more than the {MAX_POINTS} allowed",
                    self.points.len()
                ),
            ));
        }
        for (i, p) in self.points.iter().enumerate() {
            if !p[0].is_finite() || !p[1].is_finite() {
                return Err(InputError::field(
                    format!("points[{i}]"),
                    "must be finite numbers",
                ));
            }
            if !(0.0..=self.width).contains(&p[0]) || !(0.0..=self.height).contains(&p[1]) {
                return Err(InputError::field(
                    format!("points[{i}]"),
                    format!(
                        "({}, {}) lies outside the {} x {} domain",
                        p[0], p[1], self.width, self.height
                    ),
                ));
            }
        }
        if !(1..=MAX_SIZE).contains(&self.size) {
            return Err(InputError::field(
                "size",
                format!(
                    "{} frequencies per side: size must be from 1 to {MAX_SIZE}",
                    self.size
                ),
            ));
        }
        Ok(())
    }
}

stepwise_core::listing! {
    /// The lines of the periodogram.
    pub enum Line {
        /// The frequencies.
        Start => "n = the number of points;   k = (kx, ky) for kx, ky = -size/2 .. size - size/2 - 1",
        /// A row.
        Row => "for each ky:   P(kx, ky) = |Σ_j exp(-2πi (kx x_j / w + ky y_j / h))|² / n   for every kx",
        /// The radial average.
        Radial => "R(ρ) = the mean of P over the ring of frequencies with |k| ≈ ρ, ρ = 1, 2, ...",
        /// The result.
        Return => "return P (DC at the centre)",
    }
}

/// What is written for good: a row of powers.
#[derive(Debug, Clone, PartialEq)]
pub enum Written {
    /// Row `ky + size/2`.
    Row(Vec<f64>),
}

/// The state after a step.
#[derive(Debug, Clone, PartialEq)]
pub struct SpectrumState {
    /// The input.
    pub input: Rc<SpectrumInput>,
    /// The whole periodogram.
    pub power: Rc<Vec<Vec<f64>>>,
    /// Rows done.
    pub rows: usize,
    /// Whether the result was returned.
    pub done: bool,
}

impl Snapshot for SpectrumState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let half = (self.input.size / 2) as i64;
        let info = info.var("n", VarValue::Text(self.input.points.len().to_string()));
        match self.rows.checked_sub(1) {
            Some(row) if !self.done => {
                info.var("ky", VarValue::Text((row as i64 - half).to_string()))
            }
            _ => info.var("ky", VarValue::Text("-".to_owned())),
        }
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        let input = &self.input;
        let margin = input.width.max(input.height) * 0.05;
        let mut scene = Scene::new(WorldRect::from_corners(
            DVec2::splat(-margin),
            DVec2::new(input.width + margin, input.height + margin),
        ))
        .titled(format!("{} points", input.points.len()));
        outline(&mut scene, input.width, input.height);
        for p in &input.points {
            scene.push(Shape::Point {
                at: DVec2::new(p[0], p[1]),
                label: None,
                role: Role::Set,
            });
        }
        if self.done {
            add_panels(
                &mut scene,
                &self.power,
                "radial average".to_owned(),
                white_noise(input.size),
            );
        } else {
            let size = input.size;
            let half = (size / 2) as f64;
            let mut panel = Scene::new(WorldRect::from_corners(
                DVec2::splat(-half - 1.5),
                DVec2::splat(half + 1.0),
            ))
            .titled("the periodogram so far, a row of ky per step");
            let mut picture = image(&self.power, DVec2::splat(-half));
            if let stepwise_core::Pixels::Shades { values, .. } = &mut picture.pixels {
                for value in values.iter_mut().skip(self.rows * size) {
                    *value = f32::NAN;
                }
            }
            panel.push(Shape::Image(stepwise_core::Image::new(
                picture.origin,
                picture.width,
                picture.height,
                picture.pixels,
            )));
            scene.add_panel(stepwise_core::Panel::Scene(Box::new(panel)));
        }
        scene
    }
}

/// Records the run: a step per row of frequencies.
pub fn run(input: &SpectrumInput) -> TraceStepper<SpectrumState> {
    let power = Rc::new(periodogram(
        &input.points,
        input.width,
        input.height,
        input.size,
    ));
    let mut st = SpectrumState {
        input: Rc::new(input.clone()),
        power: Rc::clone(&power),
        rows: 0,
        done: false,
    };
    let n = input.points.len();
    let half = (input.size / 2) as i64;
    let mut rec = Recorder::new(
        format!(
            "The periodogram of {n} points: how strongly they line up with each wave \
             exp(-2πi k·x). Points on a grid line up with its own frequencies (spikes: \
             aliasing); random points with none (noise)."
        ),
        &st,
    );
    rec.line(
        Line::Start,
        format!(
            "{0} x {0} frequencies, kx and ky from {1} to {2} cycles per side; P(0, 0) = n = {n}.",
            input.size,
            -half,
            input.size as i64 - half - 1
        ),
        &st,
    );
    for (row, values) in power.iter().enumerate() {
        st.rows = row + 1;
        let (peak_at, peak) =
            values
                .iter()
                .enumerate()
                .fold((0, f64::NEG_INFINITY), |best, (i, &v)| {
                    if v > best.1 { (i, v) } else { best }
                });
        let ky = row as i64 - half;
        let text = if peak < 1e-9 {
            format!("ky = {ky}: every power of the row is 0: the points' waves cancel.")
        } else {
            format!(
                "ky = {ky}: the largest power of the row is {} at kx = {}.",
                num(peak),
                peak_at as i64 - half
            )
        };
        rec.write(
            Line::Row,
            Milestone::Write,
            text,
            &st,
            vec![Written::Row(values.clone())],
        );
    }
    st.done = true;
    let radial = radial_average(&power);
    let mean = radial.iter().map(|[_, v]| v).sum::<f64>() / radial.len().max(1) as f64;
    rec.line(
        Line::Radial,
        format!(
            "Away from DC the rings average {}: about 1 is white noise (independent random \
             points), much lower near the centre is a Poisson-disk or jittered set, spikes are \
             a grid.",
            num(mean)
        ),
        &st,
    );
    rec.line(
        Line::Return,
        format!(
            "The {0} x {0} periodogram, DC (n = {n}) at the centre.",
            input.size
        ),
        &st,
    );
    rec.finish()
}

impl AlgorithmSpec for Spectrum {
    type Input = SpectrumInput;
    type Stepper = TraceStepper<SpectrumState>;

    const META: Meta = Meta {
        id: "sampling.periodogram",
        title: "Periodogram of samples",
        section: "11.3.5",
        chapter: crate::chapters::ANTIALIASING,
    };

    fn example_input() -> SpectrumInput {
        presets::grid()
    }

    fn presets() -> Vec<(&'static str, SpectrumInput)> {
        vec![
            ("a regular 8 x 8 grid: spikes", presets::grid()),
            ("uniform random points: noise", presets::random()),
        ]
    }

    fn listing(_input: &SpectrumInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &SpectrumInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(_input: &SpectrumInput, items: &[Written]) -> Value {
        let power: Vec<&Vec<f64>> = items.iter().map(|Written::Row(row)| row).collect();
        json!({ "power": power })
    }
}

/// The presets' inputs.
pub mod presets {
    use super::SpectrumInput;

    /// 8 x 8 points at the cell centres of an 8 x 8 domain.
    pub fn grid() -> SpectrumInput {
        let points = (0..64)
            .map(|i| [f64::from(i % 8) + 0.5, f64::from(i / 8) + 0.5])
            .collect();
        SpectrumInput {
            points,
            width: 8.0,
            height: 8.0,
            size: 32,
        }
    }

    /// 64 points uniform at random in an 8 x 8 domain (seed 9), to hundredths.
    pub fn random() -> SpectrumInput {
        let mut rng = fastrand::Rng::with_seed(9);
        let points = (0..64)
            // Two decimals: numbers a student can read in the input's field.
            .map(|_| {
                [
                    (rng.f64() * 800.0).floor() / 100.0,
                    (rng.f64() * 800.0).floor() / 100.0,
                ]
            })
            .collect();
        SpectrumInput {
            points,
            width: 8.0,
            height: 8.0,
            size: 32,
        }
    }
}
