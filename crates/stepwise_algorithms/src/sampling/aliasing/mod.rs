//! Sampling and aliasing (script 11.2.1, 11.2.2): a sum of cosines sampled at a rate the user
//! sets, its spectrum periodized by the sampling (copies at every multiple of the rate), the
//! copies overlapping when the rate is below twice the highest frequency (11.18, 11.19), and the
//! reconstruction with a box, tent, Gaussian or sinc filter beside the original. In 2D a zone
//! plate or a receding checkerboard is sampled once per pixel, where the moiré appears beyond the
//! Nyquist frequency, beside the same picture averaged over 4 x 4 samples per pixel.
//!
//! ```
//! use stepwise_algorithms::sampling::aliasing::alias_of;
//!
//! // 3 cycles per unit sampled 4 times per unit looks like 1 cycle per unit.
//! assert!((alias_of(3.0, 4.0) - 1.0).abs() < 1e-12);
//! // Below half the rate a frequency is its own alias.
//! assert!((alias_of(1.5, 4.0) - 1.5).abs() < 1e-12);
//! ```

#![allow(
    clippy::doc_markdown,
    reason = "the docs write the script's formulas, which are not code"
)]

mod moire;
mod run;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Choice, Editor, Field, Lines, Number, real_text};
use stepwise_core::{AlgorithmSpec, Edit, InputError, Listing, Meta};

pub use crate::signal::sinc;
use crate::trace::TraceStepper;
pub use moire::{MAX_PIXELS, MIN_PIXELS, SUPERSAMPLES, pattern_value};
pub use run::{AliasingState, Line, Written, run};

/// The registry entry.
pub struct Aliasing;

/// The window sampled, `[0, WINDOW]`.
pub const WINDOW: f64 = 4.0;

/// The highest frequency of a component, in cycles per unit.
pub const MAX_FREQUENCY: f64 = 8.0;

/// The sampling rates allowed, in samples per unit.
pub const RATES: (f64, f64) = (0.5, 16.0);

/// The most cosines in the signal.
pub const MAX_COMPONENTS: usize = 4;

/// What is sampled: the 1D signal, or a 2D pattern.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum View {
    /// The sum of cosines along x.
    #[default]
    Signal,
    /// `(1 + cos(π k r²)) / 2`, whose frequency grows with the distance from the centre.
    ZonePlate,
    /// A checkerboard on the ground, seen in perspective towards the horizon.
    Checkerboard,
}

impl Choice for View {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::Signal, "1D: cosines sampled and reconstructed"),
        (Self::ZonePlate, "2D: a zone plate, once per pixel"),
        (
            Self::Checkerboard,
            "2D: a receding checkerboard, once per pixel",
        ),
    ];
}

/// The reconstruction filter, its width one sample spacing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Reconstruction {
    /// Nearest sample: 1 over half a spacing each way.
    Box,
    /// Linear interpolation between neighbours.
    Tent,
    /// A Gaussian of σ = half a spacing.
    Gaussian,
    /// `sinc`, the ideal low pass at half the rate (over the window's samples).
    Sinc,
}

impl Choice for Reconstruction {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::Box, "box (nearest sample)"),
        (Self::Tent, "tent (linear)"),
        (Self::Gaussian, "Gaussian (σ = Δx/2)"),
        (Self::Sinc, "sinc (ideal low pass)"),
    ];
}

/// The Gaussian's σ in sample spacings.
const SIGMA: f64 = 0.5;

impl Reconstruction {
    /// Its weight at `t` sample spacings from a sample.
    pub fn weight(self, t: f64) -> f64 {
        match self {
            Self::Box => {
                if (-0.5..0.5).contains(&t) {
                    1.0
                } else {
                    0.0
                }
            }
            Self::Tent => (1.0 - t.abs()).max(0.0),
            Self::Gaussian => {
                (-t * t / (2.0 * SIGMA * SIGMA)).exp() / (SIGMA * std::f64::consts::TAU.sqrt())
            }
            Self::Sinc => sinc(t),
        }
    }

    /// Its frequency response at `u` cycles per unit for a sampling rate `rate`.
    pub fn response(self, u: f64, rate: f64) -> f64 {
        let t = u / rate;
        match self {
            Self::Box => sinc(t),
            Self::Tent => sinc(t).powi(2),
            Self::Gaussian => (-2.0 * (std::f64::consts::PI * SIGMA * t).powi(2)).exp(),
            Self::Sinc => {
                if t.abs() <= 0.5 {
                    1.0
                } else {
                    0.0
                }
            }
        }
    }

    /// Its name in narration.
    pub const fn title(self) -> &'static str {
        match self {
            Self::Box => "box",
            Self::Tent => "tent",
            Self::Gaussian => "Gaussian",
            Self::Sinc => "sinc",
        }
    }
}

/// What is sampled and how.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AliasingInput {
    /// 1D signal or 2D pattern.
    #[serde(default)]
    pub view: View,
    /// The signal's cosines, in cycles per unit: `s(x) = Σ cos(2π f x) / count` (absent: the
    /// first preset's, which a 2D view does not use).
    #[serde(default = "default_frequencies")]
    pub frequencies: Vec<f64>,
    /// Samples per unit.
    #[serde(default = "default_rate")]
    pub rate: f64,
    /// The reconstruction filter.
    #[serde(default = "default_filter")]
    pub filter: Reconstruction,
    /// The 2D patterns' pixels per side (one sample each).
    #[serde(default = "default_pixels")]
    pub pixels: u32,
}

fn default_pixels() -> u32 {
    64
}

fn default_frequencies() -> Vec<f64> {
    vec![1.25]
}

fn default_rate() -> f64 {
    2.0
}

fn default_filter() -> Reconstruction {
    Reconstruction::Sinc
}

/// The cosines' frequencies as one line of numbers.
struct FrequencyList<'a>(&'a mut Vec<f64>);

impl Lines for FrequencyList<'_> {
    fn syntax(&self) -> &'static str {
        "1 to 4 frequencies in cycles per unit, separated by spaces"
    }

    fn lines(&self) -> Vec<String> {
        vec![
            self.0
                .iter()
                .map(|&f| real_text(f))
                .collect::<Vec<_>>()
                .join(" "),
        ]
    }

    fn set_lines(&mut self, lines: &[&str]) -> Result<(), String> {
        let mut frequencies = Vec::new();
        for word in lines.iter().flat_map(|line| line.split_whitespace()) {
            frequencies.push(
                word.parse::<f64>()
                    .map_err(|_| format!("`{word}` is not a number"))?,
            );
        }
        *self.0 = frequencies;
        Ok(())
    }
}

impl Edit for AliasingInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.choose(
            &Field::new("view", "what is sampled").omit_first(),
            &mut self.view,
        );
        // Every field in every view, so that a link carries the whole input (a 2D view does not
        // use the 1D fields, but a link that dropped them would read back another input).
        e.lines(
            &Field::new("frequencies", "cosines, cycles per unit"),
            &mut FrequencyList(&mut self.frequencies),
        );
        e.real(
            &Field::new("rate", "samples per unit"),
            &mut self.rate,
            &Number {
                decimals: 2,
                slider: true,
                ..Number::range(RATES.0, RATES.1)
            },
        );
        e.choose(&Field::new("filter", "reconstruction"), &mut self.filter);
        e.size(
            &Field::new("pixels", "pixels per side"),
            &mut self.pixels,
            &Number::range(f64::from(MIN_PIXELS), f64::from(MAX_PIXELS)),
        );
    }
}

impl AliasingInput {
    /// Checks the cosines (1 to [`MAX_COMPONENTS`], each above 0 and at most
    /// [`MAX_FREQUENCY`]), the rate ([`RATES`]) and the pixels ([`MIN_PIXELS`] ..=
    /// [`MAX_PIXELS`]).
    pub fn validated(&self) -> Result<(), InputError> {
        if self.frequencies.is_empty() {
            return Err(InputError::field(
                "frequencies",
                "the signal is empty: give at least one frequency",
            ));
        }
        if self.frequencies.len() > MAX_COMPONENTS {
            return Err(InputError::field(
                "frequencies",
                format!(
                    "{} cosines are more than the {MAX_COMPONENTS} allowed",
                    self.frequencies.len()
                ),
            ));
        }
        for (index, f) in self.frequencies.iter().enumerate() {
            if !f.is_finite() || *f <= 0.0 || *f > MAX_FREQUENCY {
                return Err(InputError::field(
                    format!("frequencies[{index}]"),
                    format!("{f} is not a frequency above 0 and at most {MAX_FREQUENCY}"),
                ));
            }
        }
        if !self.rate.is_finite() || !(RATES.0..=RATES.1).contains(&self.rate) {
            return Err(InputError::field(
                "rate",
                format!(
                    "{} is not a sampling rate from {} to {} samples per unit",
                    self.rate, RATES.0, RATES.1
                ),
            ));
        }
        if !(MIN_PIXELS..=MAX_PIXELS).contains(&self.pixels) {
            return Err(InputError::field(
                "pixels",
                format!(
                    "{} pixels per side: choose {MIN_PIXELS} to {MAX_PIXELS}",
                    self.pixels
                ),
            ));
        }
        Ok(())
    }

    /// The signal at `x`.
    pub fn signal(&self, x: f64) -> f64 {
        self.frequencies
            .iter()
            .map(|f| (std::f64::consts::TAU * f * x).cos())
            .sum::<f64>()
            / self.frequencies.len() as f64
    }

    /// The sample positions over the window, `n / rate` for `n = 0 ..= WINDOW · rate`.
    pub fn sample_positions(&self) -> Vec<f64> {
        let count = (WINDOW * self.rate + 1e-9).floor() as usize + 1;
        (0..count).map(|n| n as f64 / self.rate).collect()
    }

    /// The highest frequency, W of (11.18).
    pub fn highest(&self) -> f64 {
        self.frequencies.iter().copied().fold(0.0, f64::max)
    }
}

/// Where a cosine of `f` cycles per unit appears after sampling at `rate`: the distance from `f`
/// to the nearest multiple of the rate, at most half the rate.
pub fn alias_of(f: f64, rate: f64) -> f64 {
    (f - rate * (f / rate).round()).abs()
}

/// The reconstruction at `x` from the samples `(x_n, s_n)` at `rate`: `Σ s_n h((x - x_n) rate)`.
pub fn reconstructed(filter: Reconstruction, rate: f64, samples: &[[f64; 2]], x: f64) -> f64 {
    samples
        .iter()
        .map(|[xn, sn]| sn * filter.weight((x - xn) * rate))
        .sum()
}

/// The largest difference between the signal and its reconstruction over the middle half of the
/// window, where every filter has its neighbours, on a grid of 1/64.
pub fn middle_error(input: &AliasingInput, samples: &[[f64; 2]]) -> f64 {
    (0..=128)
        .map(|k| WINDOW / 4.0 + f64::from(k) * WINDOW / 2.0 / 128.0)
        .map(|x| (input.signal(x) - reconstructed(input.filter, input.rate, samples, x)).abs())
        .fold(0.0, f64::max)
}

impl AlgorithmSpec for Aliasing {
    type Input = AliasingInput;
    type Stepper = TraceStepper<AliasingState>;

    const META: Meta = Meta {
        id: "sampling.aliasing",
        title: "Sampling and aliasing",
        section: "11.2",
        chapter: crate::chapters::ANTIALIASING,
    };

    fn example_input() -> AliasingInput {
        presets::aliased()
    }

    fn presets() -> Vec<(&'static str, AliasingInput)> {
        vec![
            (
                "1.25 cycles at 2 samples per unit: below Nyquist, aliased",
                presets::aliased(),
            ),
            (
                "the same at 4 per unit: above Nyquist, sinc",
                presets::above_nyquist(),
            ),
            ("two cosines, tent filter", presets::two_cosines()),
            ("zone plate, 64 x 64 pixels", presets::zone_plate()),
            ("receding checkerboard", presets::checkerboard()),
        ]
    }

    fn listing(input: &AliasingInput) -> Listing {
        match input.view {
            View::Signal => Line::LISTING,
            View::ZonePlate | View::Checkerboard => moire::Line::LISTING,
        }
    }

    fn stepper(input: &AliasingInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(input: &AliasingInput, items: &[Written]) -> Value {
        let mut samples = Vec::new();
        let mut image = Vec::new();
        for item in items {
            match item {
                Written::Sample(p) => samples.push(*p),
                Written::Row(row) => image.extend(row.iter().copied()),
            }
        }
        if input.view != View::Signal {
            return json!({ "pixels": input.pixels, "image": image });
        }
        let aliases: Vec<Value> = input
            .frequencies
            .iter()
            .map(|f| json!({ "frequency": f, "appears_at": alias_of(*f, input.rate) }))
            .collect();
        json!({
            "samples": samples,
            "aliases": aliases,
            "error": middle_error(input, &samples),
        })
    }
}

/// The presets' inputs.
pub mod presets {
    use super::{AliasingInput, Reconstruction, View};

    fn signal(frequencies: Vec<f64>, rate: f64, filter: Reconstruction) -> AliasingInput {
        AliasingInput {
            view: View::Signal,
            frequencies,
            rate,
            filter,
            pixels: 64,
        }
    }

    /// 1.25 cycles per unit at 2 samples per unit, sinc: appears as 0.75.
    pub fn aliased() -> AliasingInput {
        signal(vec![1.25], 2.0, Reconstruction::Sinc)
    }

    /// 1.25 cycles per unit at 4 samples per unit, sinc.
    pub fn above_nyquist() -> AliasingInput {
        signal(vec![1.25], 4.0, Reconstruction::Sinc)
    }

    /// 0.5 and 1.5 cycles per unit at 4 samples per unit, tent.
    pub fn two_cosines() -> AliasingInput {
        signal(vec![0.5, 1.5], 4.0, Reconstruction::Tent)
    }

    /// A zone plate of 64 x 64 pixels.
    pub fn zone_plate() -> AliasingInput {
        AliasingInput {
            view: View::ZonePlate,
            ..aliased()
        }
    }

    /// A receding checkerboard of 64 x 64 pixels.
    pub fn checkerboard() -> AliasingInput {
        AliasingInput {
            view: View::Checkerboard,
            ..aliased()
        }
    }
}
