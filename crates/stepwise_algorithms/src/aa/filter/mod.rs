//! Band limitation by filtering (script 11.3.1): B-spline filters built by convolving the box
//! with itself (11.26, 11.27), each with its frequency response `sincⁿ f`, the Gaussian of the
//! same variance (11.28) and the ideal low pass (11.29), their pass, transition and stop bands
//! marked (Fig. 11.7); then one of the script's discrete 7 x 7 kernels (Gauss, box, bilinear)
//! run over an image pixel by pixel.
//!
//! The 1D filters are sampled finely ([`SAMPLES_PER_UNIT`] per unit); their spectra are computed
//! from the samples (`G(f) = Σ g(x) cos(2πfx) dx`, the filters being even) and drawn beside the
//! closed forms. The bands use the thresholds of [`PASS`] and [`STOP`].
//!
//! ```
//! use stepwise_algorithms::aa::filter::{bspline, response};
//!
//! // The order-2 B-spline is the tent: 1 at 0, 1/2 at ±1/2, and sinc² in frequency.
//! let tent = bspline(2);
//! assert!((tent.at(0.0) - 1.0).abs() < 0.02);
//! assert!((tent.at(0.5) - 0.5).abs() < 0.02);
//! let sinc = (std::f64::consts::PI * 0.5).sin() / (std::f64::consts::PI * 0.5);
//! assert!((response(&tent, 0.5) - sinc * sinc).abs() < 1e-3);
//! ```

#![allow(
    clippy::doc_markdown,
    reason = "the docs write the script's formulas, which are not code"
)]

mod run;

use std::sync::Arc;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Choice, Editor, Field, Number};
use stepwise_core::{AlgorithmSpec, Edit, InputError, Listing, Meta};

use crate::signal::convolution::convolve;
pub use crate::signal::sinc;
use crate::texture::{TEXTURE_FIELDS, Texels, Texture};
use crate::trace::TraceStepper;
pub use run::{FilterState, Line, Written, run};

/// The registry entry.
pub struct Filter;

/// The highest B-spline order.
pub const MAX_ORDER: u32 = 8;

/// The largest image filtered, in pixels each way (a larger one is averaged down to it first):
/// a step per pixel.
pub const MAX_SIDE: usize = 96;

/// Samples per unit of the 1D filters.
pub const SAMPLES_PER_UNIT: usize = 64;

/// The pass band is where the response stays at least this (1 dB is 0.89).
pub const PASS: f64 = 0.9;

/// The stop band is where the response stays at most this, out to [`MAX_FREQUENCY`] (-20 dB).
pub const STOP: f64 = 0.1;

/// The highest frequency examined, in cycles per unit.
pub const MAX_FREQUENCY: f64 = 4.0;

/// The ideal low pass's cut-off, in cycles per unit: half the sampling rate of a unit grid.
pub const CUT_OFF: f64 = 0.5;

/// The ideal low pass is drawn and applied over `|x| ≤` this.
pub const SINC_REACH: f64 = 4.0;

/// One of the script's discrete 7 x 7 kernels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Kernel {
    /// The Gauss kernel as the script prints it.
    Gauss,
    /// All ones.
    Box,
    /// The tensor product of `1 2 3 4 3 2 1` with itself: the order-2 B-spline (11.30).
    Bilinear,
}

impl Choice for Kernel {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::Gauss, "Gauss (the script's 7 x 7)"),
        (Self::Box, "box (7 x 7 ones)"),
        (Self::Bilinear, "bilinear (1 2 3 4 3 2 1 squared)"),
    ];
}

/// The script's Gauss kernel, row by row.
const GAUSS: [[u32; 7]; 7] = [
    [1, 4, 8, 10, 8, 4, 1],
    [4, 12, 25, 29, 25, 12, 4],
    [8, 25, 49, 58, 49, 25, 8],
    [10, 29, 58, 67, 58, 29, 10],
    [8, 25, 49, 58, 49, 25, 8],
    [4, 12, 25, 29, 25, 12, 4],
    [1, 4, 8, 10, 8, 4, 1],
];

/// The tent `1 2 3 4 3 2 1`, whose tensor product is the bilinear kernel.
const TENT: [u32; 7] = [1, 2, 3, 4, 3, 2, 1];

impl Kernel {
    /// Its weights `w[n][m]`, row n = -3 ..= 3 (index 0 is n = -3), column m likewise.
    pub fn weights(self) -> [[u32; 7]; 7] {
        match self {
            Self::Gauss => GAUSS,
            Self::Box => [[1; 7]; 7],
            Self::Bilinear => TENT.map(|a| TENT.map(|b| a * b)),
        }
    }

    /// The sum of its weights, by which the filtered value is divided.
    pub fn sum(self) -> u32 {
        self.weights().iter().flatten().sum()
    }

    /// Its name in narration.
    pub const fn title(self) -> &'static str {
        match self {
            Self::Gauss => "Gauss",
            Self::Box => "box",
            Self::Bilinear => "bilinear",
        }
    }

    /// Its response along u at `f` cycles per pixel: the columns' sums (the kernel seen by a
    /// pattern that varies along x only), `Σ_m c(m) cos(2π f m) / Σ w`.
    pub fn response(self, f: f64) -> f64 {
        let weights = self.weights();
        let total = f64::from(self.sum());
        (0..7)
            .map(|m| {
                let column: u32 = weights.iter().map(|row| row[m]).sum();
                f64::from(column) * (std::f64::consts::TAU * f * (m as f64 - 3.0)).cos()
            })
            .sum::<f64>()
            / total
    }
}

/// The filter and the image.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FilterInput {
    /// The B-spline order built up to: 1 is the box, 2 the tent, ...
    pub order: u32,
    /// The discrete kernel run over the image.
    pub kernel: Kernel,
    /// The image filtered.
    pub texture: Texture,
}

impl Edit for FilterInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.size(
            &Field::new("order", "B-spline order n"),
            &mut self.order,
            &Number::range(1.0, f64::from(MAX_ORDER)),
        );
        e.choose(&Field::new("kernel", "7 x 7 kernel"), &mut self.kernel);
        self.texture.edit(e, &TEXTURE_FIELDS);
    }
}

impl FilterInput {
    /// Checks the order (1 ..= [`MAX_ORDER`]) and the texture, of which a procedural one may be
    /// at most [`MAX_SIDE`] texels across.
    pub fn validated(&self) -> Result<(), InputError> {
        if !(1..=MAX_ORDER).contains(&self.order) {
            return Err(InputError::field(
                "order",
                format!(
                    "{} is not a B-spline order from 1 (the box) to {MAX_ORDER}",
                    self.order
                ),
            ));
        }
        self.texture.validated("texture")?;
        if !matches!(self.texture, Texture::Image(_)) && self.texture.side() as usize > MAX_SIDE {
            return Err(InputError::field(
                "texture",
                format!(
                    "{} is {} texels across, more than the {MAX_SIDE} filtered here (a step per \
                     pixel): choose a smaller one",
                    self.texture.describe(),
                    self.texture.side()
                ),
            ));
        }
        Ok(())
    }
}

/// A 1D filter sampled every `1 / SAMPLES_PER_UNIT` from `first`.
#[derive(Debug, Clone, PartialEq)]
pub struct Sampled {
    /// Where sample 0 lies.
    pub first: f64,
    /// The samples.
    pub values: Vec<f64>,
}

/// The spacing of [`Sampled`] filters.
pub const DX: f64 = 1.0 / SAMPLES_PER_UNIT as f64;

impl Sampled {
    /// Where sample `k` lies.
    pub fn x(&self, k: usize) -> f64 {
        self.first + k as f64 * DX
    }

    /// The sample nearest to `x` (0 outside).
    pub fn at(&self, x: f64) -> f64 {
        let k = ((x - self.first) / DX).round();
        if k < 0.0 || k >= self.values.len() as f64 {
            return 0.0;
        }
        #[allow(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "checked to lie within the samples"
        )]
        self.values[k as usize]
    }

    /// The samples as `[x, g(x)]`, every `stride`-th.
    pub fn points(&self, stride: usize) -> Vec<[f64; 2]> {
        self.values
            .iter()
            .enumerate()
            .step_by(stride.max(1))
            .map(|(k, &v)| [self.x(k), v])
            .collect()
    }
}

/// The box `g1` (11.26), sampled at the midpoints of its [`SAMPLES_PER_UNIT`] intervals so that
/// it sums to exactly 1.
pub fn unit_box() -> Sampled {
    Sampled {
        first: -0.5 + DX / 2.0,
        values: vec![1.0; SAMPLES_PER_UNIT],
    }
}

/// `g * box`, the convolution integral as a sum over the samples times `dx` (11.27).
pub fn widened(g: &Sampled) -> Sampled {
    let bx = unit_box();
    Sampled {
        first: g.first + bx.first,
        values: convolve(&g.values, &bx.values)
            .into_iter()
            .map(|v| v * DX)
            .collect(),
    }
}

/// The B-spline of order `n` (at least 1): the box convolved with itself `n - 1` times.
pub fn bspline(n: u32) -> Sampled {
    let mut g = unit_box();
    for _ in 1..n {
        g = widened(&g);
    }
    g
}

/// The Gaussian (11.28) of variance `variance` over `|x| ≤ reach`.
pub fn gaussian(variance: f64, reach: f64) -> Sampled {
    let sigma = variance.sqrt();
    let count = (2.0 * reach / DX).round() as usize + 1;
    Sampled {
        first: -reach,
        values: (0..count)
            .map(|k| {
                let x = -reach + k as f64 * DX;
                (-x * x / (2.0 * variance)).exp() / (sigma * std::f64::consts::TAU.sqrt())
            })
            .collect(),
    }
}

/// The ideal low pass (11.29) with cut-off [`CUT_OFF`], `2 f_c sinc(2 f_c x)`, over
/// `|x| ≤ SINC_REACH`: truncated, as any filter applied in practice must be.
pub fn low_pass() -> Sampled {
    let count = (2.0 * SINC_REACH / DX).round() as usize + 1;
    Sampled {
        first: -SINC_REACH,
        values: (0..count)
            .map(|k| {
                let x = -SINC_REACH + k as f64 * DX;
                2.0 * CUT_OFF * sinc(2.0 * CUT_OFF * x)
            })
            .collect(),
    }
}

/// The frequency response at `f` of an even filter, from its samples: `Σ g(x) cos(2πfx) dx`.
pub fn response(g: &Sampled, f: f64) -> f64 {
    g.values
        .iter()
        .enumerate()
        .map(|(k, v)| v * (std::f64::consts::TAU * f * g.x(k)).cos())
        .sum::<f64>()
        * DX
}

/// Frequencies examined per cycle per unit.
pub const FREQUENCY_STEPS: usize = 64;

/// A filter's response `|G(f)|` from 0 to [`MAX_FREQUENCY`] as `[f, |G|]`.
pub fn spectrum(g: &Sampled) -> Vec<[f64; 2]> {
    let count = (MAX_FREQUENCY * FREQUENCY_STEPS as f64) as usize;
    (0..=count)
        .map(|m| {
            let f = m as f64 / FREQUENCY_STEPS as f64;
            [f, response(g, f).abs()]
        })
        .collect()
}

/// Where a response's bands meet: the pass band ends at the first frequency where it falls below
/// [`PASS`]; the stop band begins where it stays at or below [`STOP`] out to the end (`None` if
/// it never does).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bands {
    /// The pass band is `[0, pass_end)`.
    pub pass_end: f64,
    /// The stop band is `[stop_start, MAX_FREQUENCY]`.
    pub stop_start: Option<f64>,
}

/// The bands of a response given as `[f, |G|]` from f = 0 up.
pub fn bands(spectrum: &[[f64; 2]]) -> Bands {
    let pass_end = spectrum
        .iter()
        .find(|[_, g]| *g < PASS)
        .map_or(MAX_FREQUENCY, |p| p[0]);
    // The last frequency above STOP; the stop band starts after it.
    let stop_start = match spectrum.iter().rposition(|[_, g]| *g > STOP) {
        Some(last) if last + 1 < spectrum.len() => Some(spectrum[last + 1][0]),
        Some(_) => None,
        None => Some(0.0),
    };
    Bands {
        pass_end,
        stop_start,
    }
}

/// The image as filtered: its texels averaged down by a whole factor to at most [`MAX_SIDE`]
/// each way, and that factor.
pub fn image_of(texture: &Texture) -> (Arc<Texels>, usize) {
    let texels = texture.texels();
    let factor = texels.width.max(texels.height).div_ceil(MAX_SIDE).max(1);
    if factor == 1 {
        return (texels, 1);
    }
    let (width, height) = (
        (texels.width / factor).max(1),
        (texels.height / factor).max(1),
    );
    let mut values = Vec::with_capacity(width * height);
    for j in 0..height {
        for i in 0..width {
            let (mut sum, mut count) = ([0.0_f32; 3], 0.0_f32);
            for y in (j * factor..(j + 1) * factor).filter(|&y| y < texels.height) {
                for x in (i * factor..(i + 1) * factor).filter(|&x| x < texels.width) {
                    let texel = texels.values[y * texels.width + x];
                    for (s, t) in sum.iter_mut().zip(texel) {
                        *s += t;
                    }
                    count += 1.0;
                }
            }
            values.push(sum.map(|s| s / count.max(1.0)));
        }
    }
    (
        Arc::new(Texels {
            width,
            height,
            values,
        }),
        factor,
    )
}

/// The kernel applied at pixel `(i, j)`: `Σ_{m,n} w(m, n) f(i + m, j + n) / Σ w`, pixels outside
/// the image taken from the nearest edge.
pub fn filtered_at(texels: &Texels, kernel: Kernel, i: usize, j: usize) -> [f64; 3] {
    let weights = kernel.weights();
    let mut sum = [0.0; 3];
    for (row, line) in weights.iter().enumerate() {
        for (column, &w) in line.iter().enumerate() {
            let x = (i + column).saturating_sub(3).min(texels.width - 1);
            let y = (j + row).saturating_sub(3).min(texels.height - 1);
            let texel = texels.values[y * texels.width + x];
            for (s, t) in sum.iter_mut().zip(texel) {
                *s += f64::from(w) * f64::from(t);
            }
        }
    }
    sum.map(|s| s / f64::from(kernel.sum()))
}

impl AlgorithmSpec for Filter {
    type Input = FilterInput;
    type Stepper = TraceStepper<FilterState>;

    const META: Meta = Meta {
        id: "aa.filter",
        title: "Filters: B-splines, Gauss, low pass",
        section: "11.3.1",
        chapter: crate::chapters::ANTIALIASING,
    };

    fn example_input() -> FilterInput {
        presets::tent_gauss()
    }

    fn presets() -> Vec<(&'static str, FilterInput)> {
        vec![
            (
                "order 2 (the tent), Gauss kernel on a checkerboard",
                presets::tent_gauss(),
            ),
            (
                "order 4: close to the Gaussian; box kernel",
                presets::order_four_box(),
            ),
            (
                "bilinear kernel: the order-2 B-spline in 2D",
                presets::bilinear_lines(),
            ),
            ("order 1: the box and its sinc", presets::box_bricks()),
        ]
    }

    fn listing(_input: &FilterInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &FilterInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(input: &FilterInput, items: &[Written]) -> Value {
        let mut pixels = Vec::new();
        let mut size = [0, 0];
        for item in items {
            match item {
                Written::Size(s) => size = *s,
                // Six decimals: the image's channels are f32, whose digits beyond are noise.
                Written::Pixel(rgb) => pixels.push(rgb.map(|c| (c * 1e6).round() / 1e6)),
            }
        }
        json!({
            "kernel": input.kernel.weights(),
            "sum": input.kernel.sum(),
            "width": size[0],
            "height": size[1],
            "filtered": pixels,
        })
    }
}

/// The presets' inputs.
pub mod presets {
    use super::{FilterInput, Kernel};
    use crate::texture::Texture;

    /// Order 2, the Gauss kernel, a 4 x 4 checkerboard (32 x 32 texels).
    pub fn tent_gauss() -> FilterInput {
        FilterInput {
            order: 2,
            kernel: Kernel::Gauss,
            texture: Texture::Checker(4),
        }
    }

    /// Order 4, the box kernel.
    pub fn order_four_box() -> FilterInput {
        FilterInput {
            order: 4,
            kernel: Kernel::Box,
            texture: Texture::Checker(4),
        }
    }

    /// Order 2, the bilinear kernel, the line texture of 32 texels.
    pub fn bilinear_lines() -> FilterInput {
        FilterInput {
            order: 2,
            kernel: Kernel::Bilinear,
            texture: Texture::Lines(32),
        }
    }

    /// Order 1, the box kernel, two rows of bricks.
    pub fn box_bricks() -> FilterInput {
        FilterInput {
            order: 1,
            kernel: Kernel::Box,
            texture: Texture::Bricks(2),
        }
    }
}
