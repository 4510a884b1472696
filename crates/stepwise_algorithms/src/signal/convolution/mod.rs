//! Discrete convolution (script 11.1.1, (11.2)): `h(x) = Σ_m f(m) g(x - m)`, for every `x` at
//! which the two overlap, `0 ≤ x ≤ len(f) + len(g) - 2` (the full convolution). For each `x`, `g`
//! is mirrored and its sample 0 moved to `m = x`; the products `f(m) g(x - m)` over the overlap
//! are summed into `h(x)`.
//!
//! With a sample spacing `dx` the signals stand for functions sampled every `dx`, and
//! `h(x) = Σ_m f(m) g(x - m) dx` is the Riemann sum of the integral (11.1): the continuous form,
//! sampled finely.
//!
//! The script prints (11.2) and (11.4) with `g_e(xm)` where `g_e(x - m)` is meant (see the errata).
//!
//! ```
//! use stepwise_algorithms::signal::convolution::convolve;
//!
//! // A box convolved with itself is a tent.
//! assert_eq!(convolve(&[1.0, 1.0, 1.0], &[1.0, 1.0, 1.0]), [1.0, 2.0, 3.0, 2.0, 1.0]);
//! ```

#![allow(
    clippy::doc_markdown,
    reason = "the docs write the script's formulas (f(m) g(x - m)), which are not code"
)]

mod run;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field, Lines, Number, real_text};
use stepwise_core::{AlgorithmSpec, Edit, InputError, Listing, Meta};

use crate::trace::TraceStepper;
pub use run::{ConvolutionState, Line, Written, run};

/// The registry entry.
pub struct Convolution;

/// The most samples a signal may have: enough for a smooth Gaussian, few enough to see each
/// product.
pub const MAX_SAMPLES: usize = 64;

/// The largest sample value in size.
pub const MAX_VALUE: f64 = 1e6;

/// A discrete signal, sample 0 first; written in JSON as an array of numbers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(transparent)]
pub struct Signal(pub Vec<f64>);

impl Lines for Signal {
    fn syntax(&self) -> &'static str {
        "the samples, sample 0 first, separated by spaces"
    }

    fn lines(&self) -> Vec<String> {
        vec![
            self.0
                .iter()
                .map(|&v| real_text(v))
                .collect::<Vec<_>>()
                .join(" "),
        ]
    }

    fn set_lines(&mut self, lines: &[&str]) -> Result<(), String> {
        let mut samples = Vec::new();
        for word in lines.iter().flat_map(|line| line.split_whitespace()) {
            let value: f64 = word
                .parse()
                .map_err(|_| format!("`{word}` is not a number"))?;
            samples.push(value);
        }
        self.0 = samples;
        Ok(())
    }
}

/// Two signals to convolve.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConvolutionInput {
    /// The signal that stays.
    pub f: Signal,
    /// The signal mirrored and slid along `f` (the filter kernel).
    pub g: Signal,
    /// The sample spacing of functions sampled finely: each sum is multiplied by it, so that
    /// `h` approximates the integral (11.1). Absent: discrete signals (dx = 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dx: Option<f64>,
}

/// The smallest sample spacing: 64 samples then still span 1/16.
pub const MIN_DX: f64 = 1e-3;

impl ConvolutionInput {
    /// The sample spacing, 1 for discrete signals.
    pub fn spacing(&self) -> f64 {
        self.dx.unwrap_or(1.0)
    }
}

impl Edit for ConvolutionInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.lines(&Field::new("f", "f (sample 0 first)"), &mut self.f);
        e.lines(
            &Field::new("g", "g, the kernel (sample 0 first)"),
            &mut self.g,
        );
        e.option(
            &Field::new("dx", "sampled functions: the spacing dx"),
            &mut self.dx,
            || 0.125,
            |e, field, dx| {
                e.real(
                    field,
                    dx,
                    &Number {
                        decimals: 4,
                        ..Number::range(MIN_DX, 1.0)
                    },
                );
            },
        );
    }
}

impl ConvolutionInput {
    /// Checks that each signal has 1 to [`MAX_SAMPLES`] finite samples, at most [`MAX_VALUE`]
    /// in size, and that `dx`, if given, lies in [`MIN_DX`] ..= 1.
    pub fn validated(&self) -> Result<(), InputError> {
        if let Some(dx) = self.dx
            && !(MIN_DX..=1.0).contains(&dx)
        {
            return Err(InputError::field(
                "dx",
                format!("{dx} is not a sample spacing from {MIN_DX} to 1"),
            ));
        }
        for (name, signal) in [("f", &self.f), ("g", &self.g)] {
            let samples = &signal.0;
            if samples.is_empty() {
                return Err(InputError::field(
                    name,
                    "the signal is empty: give at least one sample",
                ));
            }
            if samples.len() > MAX_SAMPLES {
                return Err(InputError::field(
                    name,
                    format!(
                        "{} samples is more than the {MAX_SAMPLES} allowed",
                        samples.len()
                    ),
                ));
            }
            for (i, value) in samples.iter().enumerate() {
                if !value.is_finite() {
                    return Err(InputError::field(
                        format!("{name}[{i}]"),
                        "must be a finite number",
                    ));
                }
                if value.abs() > MAX_VALUE {
                    return Err(InputError::field(
                        format!("{name}[{i}]"),
                        format!("{value} is larger than {MAX_VALUE} in size"),
                    ));
                }
            }
        }
        Ok(())
    }
}

/// The overlap of `g` mirrored at `x` with `f`: the `m` with `0 ≤ m < len(f)` and
/// `0 ≤ x - m < len(g)`, as `first..=last`.
pub fn overlap(x: usize, f_len: usize, g_len: usize) -> std::ops::RangeInclusive<usize> {
    let first = x.saturating_sub(g_len.saturating_sub(1));
    let last = x.min(f_len.saturating_sub(1));
    first..=last
}

/// The full discrete convolution of `f` and `g` (`len(f) + len(g) - 1` samples; empty if either
/// is empty), summed as (11.2) does.
pub fn convolve(f: &[f64], g: &[f64]) -> Vec<f64> {
    if f.is_empty() || g.is_empty() {
        return Vec::new();
    }
    (0..f.len() + g.len() - 1)
        .map(|x| overlap(x, f.len(), g.len()).map(|m| f[m] * g[x - m]).sum())
        .collect()
}

impl AlgorithmSpec for Convolution {
    type Input = ConvolutionInput;
    type Stepper = TraceStepper<ConvolutionState>;

    const META: Meta = Meta {
        id: "signal.convolution",
        title: "Convolution",
        section: "11.1.1",
        chapter: crate::chapters::ANTIALIASING,
    };

    fn example_input() -> ConvolutionInput {
        presets::box_box()
    }

    fn presets() -> Vec<(&'static str, ConvolutionInput)> {
        vec![
            ("box * box = tent", presets::box_box()),
            ("tent * box: a smoother hill", presets::tent_box()),
            ("a step smoothed by a box", presets::step_box()),
            ("a spike copies the kernel", presets::spike()),
            (
                "Gaussian * Gaussian: a wider Gaussian",
                presets::gaussians(),
            ),
            ("a sinc smoothed by a tent", presets::sinc_tent()),
            ("sampled finely: box * box, dx = 1/8", presets::fine_boxes()),
            (
                "sampled finely: Gaussian * Gaussian, dx = 1/8",
                presets::fine_gaussians(),
            ),
        ]
    }

    fn listing(_input: &ConvolutionInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &ConvolutionInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(_input: &ConvolutionInput, items: &[Written]) -> Value {
        let result: Vec<f64> = items.iter().map(|Written::Sample(_, h)| *h).collect();
        json!({ "result": result })
    }
}

/// The presets' signals.
pub mod presets {
    use super::{ConvolutionInput, Signal};

    fn input(f: Vec<f64>, g: Vec<f64>) -> ConvolutionInput {
        ConvolutionInput {
            f: Signal(f),
            g: Signal(g),
            dx: None,
        }
    }

    /// The spacing of the finely sampled presets.
    const FINE: f64 = 0.125;

    /// Two unit boxes (width 1, height 1) sampled every 1/8: the integral is the tent of width 2
    /// and height 1, which the Riemann sum meets at its samples.
    pub fn fine_boxes() -> ConvolutionInput {
        ConvolutionInput {
            dx: Some(FINE),
            ..input(vec![1.0; 8], vec![1.0; 8])
        }
    }

    /// e^(-t²/2) sampled every 1/8 over -3 ..= 3, convolved with itself: the integral is
    /// √π e^(-x²/4), a Gaussian √2 times as wide.
    pub fn fine_gaussians() -> ConvolutionInput {
        let samples: Vec<f64> = (-24_i32..=24)
            .map(|k| {
                let t = f64::from(k) * FINE;
                round((-t * t / 2.0).exp())
            })
            .collect();
        ConvolutionInput {
            dx: Some(FINE),
            ..input(samples.clone(), samples)
        }
    }

    /// Two boxes of 4 samples: their convolution is a tent (the B-spline of order 2, 11.27).
    pub fn box_box() -> ConvolutionInput {
        input(vec![1.0; 4], vec![1.0; 4])
    }

    /// A tent and a box: a piecewise quadratic hill (order 3).
    pub fn tent_box() -> ConvolutionInput {
        input(vec![1.0, 2.0, 3.0, 4.0, 3.0, 2.0, 1.0], vec![1.0; 4])
    }

    /// A unit step smoothed by a box of 5 (normalized): the edge becomes a ramp.
    pub fn step_box() -> ConvolutionInput {
        let mut step = vec![0.0; 6];
        step.extend([1.0; 8]);
        input(step, vec![0.2; 5])
    }

    /// A single spike at 3: the convolution is the kernel moved there.
    pub fn spike() -> ConvolutionInput {
        input(vec![0.0, 0.0, 0.0, 1.0, 0.0, 0.0], vec![0.5, 1.0, 0.25])
    }

    /// Two sampled Gaussians (σ = 1.5 and 2 samples, out to 4σ): the result is a Gaussian of
    /// σ = 2.5, since variances add.
    pub fn gaussians() -> ConvolutionInput {
        input(gaussian(1.5, 6), gaussian(2.0, 8))
    }

    /// The sinc sin(πx/2)/(πx/2) over 15 samples, smoothed by a tent of 3.
    pub fn sinc_tent() -> ConvolutionInput {
        let sinc = (-7_i32..=7)
            .map(|k| {
                let x = f64::from(k) * std::f64::consts::FRAC_PI_2;
                if k == 0 { 1.0 } else { round(x.sin() / x) }
            })
            .collect();
        input(sinc, vec![0.25, 0.5, 0.25])
    }

    /// exp(-k²/2σ²) for k = -half..=half, normalized to sum 1, rounded to 4 decimals (short
    /// numbers keep the link short).
    fn gaussian(sigma: f64, half: i32) -> Vec<f64> {
        let raw: Vec<f64> = (-half..=half)
            .map(|k| (-f64::from(k * k) / (2.0 * sigma * sigma)).exp())
            .collect();
        let total: f64 = raw.iter().sum();
        raw.iter().map(|v| round(v / total)).collect()
    }

    fn round(value: f64) -> f64 {
        (value * 1e4).round() / 1e4
    }
}
