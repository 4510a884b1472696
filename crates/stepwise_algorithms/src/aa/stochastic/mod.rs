//! Stochastic supersampling (script 11.3.5): the three sample patterns side by side, each beside
//! its periodogram and its Delaunay triangulation and Voronoi diagram, then the 1D processes of
//! the script's analysis with their measured spectra against the closed forms.
//!
//! - Uniform random samples (Poisson sampling, (11.31)-(11.32)): every sample uniform in the
//!   domain, independently of the others. The periodogram is flat, 1 on average (11.33): no
//!   spikes, so no aliasing, but noise at every frequency, even the lowest.
//! - Jittered samples ((11.39)-(11.43)): one per cell of a regular grid, moved by up to α/2 of a
//!   cell each way. The noise is `1 - |γ|²`, low near the centre; spikes stay at the grid's
//!   frequencies for α < 1.
//! - Poisson-disk samples (minimum distance r, by Bridson's algorithm): a dark disc around the
//!   centre out to about 1/r, then about 1: "blue noise".
//!
//! The 1D processes, with one sample per unit length on average (β = 1) and frequencies `f` in
//! cycles per unit (angular `u = 2πf`):
//!
//! - Poisson: gaps exponential, spectrum 1 (11.34 without the DC term).
//! - Minimum-distance Poisson ((11.36)-(11.37)): gaps `l0 + exponential(β_y)`. Its noise spectrum
//!   (the FFRNS) is `1 / [1 + 2 (β_y/u) sin(l0 u) + 2 (β_y/u)² (1 - cos(l0 u))]`, derived here for
//!   a renewal process (`Re[(1 + φ)/(1 - φ)]` with the gaps' characteristic function
//!   `φ(u) = e^{i u l0} β_y / (β_y - i u)`); the script prints (11.38) inverted, with every sign
//!   of the bracket's β_y terms changed and β_y in place of β_y/u (see the errata).
//! - Jitter: `1 - sinc²(α f)` (11.43), plus spikes at whole `f` for α < 1.
//!
//! ```
//! use stepwise_algorithms::aa::stochastic::ffrns;
//!
//! // l0 = 0 is Poisson sampling: white noise.
//! assert!((ffrns(0.0, 1.3) - 1.0).abs() < 1e-12);
//! // Close to a regular grid (l0 β = 0.95) the low frequencies are almost free of noise.
//! assert!(ffrns(0.95, 0.2) < 0.05);
//! ```

#![allow(
    clippy::doc_markdown,
    reason = "the docs write the script's formulas, which are not code"
)]

mod run;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field, Number};
use stepwise_core::{AlgorithmSpec, Edit, InputError, Listing, Meta};

use crate::sampling::jitter::{JitterInput, jittered};
use crate::sampling::poisson_disk::{PoissonDiskInput, bridson};
use crate::signal::sinc;
use crate::trace::TraceStepper;
pub use run::{Line, StochasticState, Written, run};

/// The registry entry.
pub struct Stochastic;

/// The most cells per side (the domain is `cells` x `cells` units, a sample per unit square).
pub const MAX_CELLS: u32 = 32;

/// The least cells per side.
pub const MIN_CELLS: u32 = 4;

/// The largest minimum-distance share `l0 β` of the 1D process: at 1 it is the regular grid, whose
/// noise vanishes and whose spikes the closed form does not hold.
pub const MAX_GAP_SHARE: f64 = 0.95;

/// Candidates per picked sample in Bridson's algorithm, as Bridson proposes.
pub const BRIDSON_K: u32 = 30;

/// The three patterns' settings and the 1D process's minimum distance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StochasticInput {
    /// Cells per side: the domain is `cells` x `cells` units, and the uniform and jittered
    /// patterns have `cells²` samples.
    pub cells: u32,
    /// The jitter interval as a share of a cell (0: the regular grid, 1: the whole cell).
    pub alpha: f64,
    /// The Poisson-disk pattern's least distance, in cells.
    pub r: f64,
    /// `l0 β` of the 1D minimum-distance process: its least gap as a share of the mean gap.
    pub gap_share: f64,
    /// The random generator's seed: the same seed gives the same samples.
    pub seed: u32,
}

impl Edit for StochasticInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.size(
            &Field::new("cells", "cells per side"),
            &mut self.cells,
            &Number::range(f64::from(MIN_CELLS), f64::from(MAX_CELLS)),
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
        e.real(
            &Field::new("r", "Poisson-disk distance r (cells)"),
            &mut self.r,
            &Number {
                decimals: 2,
                slider: true,
                ..Number::range(0.5, 1.2)
            },
        );
        e.real(
            &Field::new("gap_share", "1D least gap l0 β"),
            &mut self.gap_share,
            &Number {
                decimals: 2,
                slider: true,
                ..Number::range(0.0, MAX_GAP_SHARE)
            },
        );
        e.size(
            &Field::new("seed", "random seed"),
            &mut self.seed,
            &Number::range(0.0, f64::from(u32::MAX)),
        );
    }
}

impl StochasticInput {
    /// Checks the cells ([`MIN_CELLS`] ..= [`MAX_CELLS`]), α (0 ..= 1), r (0.5 ..= 1.2 cells, and
    /// few enough Poisson-disk samples fit) and `l0 β` (0 ..= [`MAX_GAP_SHARE`]).
    pub fn validated(&self) -> Result<(), InputError> {
        if !(MIN_CELLS..=MAX_CELLS).contains(&self.cells) {
            return Err(InputError::field(
                "cells",
                format!(
                    "{} cells per side: choose {MIN_CELLS} to {MAX_CELLS}",
                    self.cells
                ),
            ));
        }
        // The jittered pattern's own checks: α under the same name; its cells and sides hold for
        // every count of cells above.
        self.jitter().validated()?;
        if !self.r.is_finite() || !(0.5..=1.2).contains(&self.r) {
            return Err(InputError::field(
                "r",
                format!(
                    "{} is not a least distance from 0.5 to 1.2 cells (about one sample per \
                     cell, as the other two patterns have)",
                    self.r
                ),
            ));
        }
        // The Poisson-disk pattern's own limit (how many samples fit), named as this input's `r`.
        self.poisson_disk()
            .validated()
            .map_err(|error| match error {
                InputError::Field { problem, .. } => InputError::field("r", problem),
                other => other,
            })?;
        if !self.gap_share.is_finite() || !(0.0..=MAX_GAP_SHARE).contains(&self.gap_share) {
            return Err(InputError::field(
                "gap_share",
                format!(
                    "{} is not a least gap l0 β from 0 (Poisson) to {MAX_GAP_SHARE}",
                    self.gap_share
                ),
            ));
        }
        Ok(())
    }

    /// The domain's side.
    pub fn side(&self) -> f64 {
        f64::from(self.cells)
    }

    /// The jittered pattern's input.
    pub fn jitter(&self) -> JitterInput {
        JitterInput {
            cells: [self.cells; 2],
            width: self.side(),
            height: self.side(),
            alpha: self.alpha,
            seed: self.seed,
        }
    }

    /// The Poisson-disk pattern's input.
    pub fn poisson_disk(&self) -> PoissonDiskInput {
        PoissonDiskInput {
            width: self.side(),
            height: self.side(),
            r: self.r,
            k: BRIDSON_K,
            seed: self.seed,
        }
    }
}

/// The three patterns, in the order the run shows them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pattern {
    /// Independent uniform samples.
    Uniform,
    /// One jittered sample per cell.
    Jittered,
    /// Minimum-distance samples by Bridson's algorithm.
    PoissonDisk,
}

impl Pattern {
    /// All three, in order.
    pub const ALL: [Self; 3] = [Self::Uniform, Self::Jittered, Self::PoissonDisk];

    /// Its name in the output and the pictures.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Uniform => "uniform",
            Self::Jittered => "jittered",
            Self::PoissonDisk => "poisson_disk",
        }
    }

    /// Its heading.
    pub const fn title(self) -> &'static str {
        match self {
            Self::Uniform => "uniform random",
            Self::Jittered => "jittered",
            Self::PoissonDisk => "Poisson disk",
        }
    }
}

/// `cells²` samples, each uniform in the domain, independently.
pub fn uniform(input: &StochasticInput) -> Vec<[f64; 2]> {
    // A stream of its own: the seed + 1, so that it does not repeat the jitter's offsets.
    let mut rng = fastrand::Rng::with_seed(u64::from(input.seed) + 1);
    let side = input.side();
    (0..input.cells * input.cells)
        .map(|_| [rng.f64() * side, rng.f64() * side])
        .collect()
}

/// The samples of one pattern.
pub fn pattern(input: &StochasticInput, pattern: Pattern) -> Vec<[f64; 2]> {
    match pattern {
        Pattern::Uniform => uniform(input),
        Pattern::Jittered => jittered(&input.jitter()),
        Pattern::PoissonDisk => bridson(&input.poisson_disk()).points,
    }
}

/// The 1D processes of the analysis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Process {
    /// Exponential gaps.
    Poisson,
    /// Gaps `l0 + exponential(β_y)`.
    MinimumDistance,
    /// `k + 1/2 + α (u - 1/2)`.
    Jitter,
}

impl Process {
    /// All three, in order.
    pub const ALL: [Self; 3] = [Self::Poisson, Self::MinimumDistance, Self::Jitter];
}

/// Samples per realization of a 1D process (over `[0, PROCESS_LENGTH)` at β = 1).
pub const PROCESS_LENGTH: usize = 256;

/// Realizations averaged for a measured 1D spectrum.
pub const REALIZATIONS: usize = 16;

/// Frequencies per unit of the 1D spectra: they are `m / FREQUENCY_STEPS` cycles per unit.
pub const FREQUENCY_STEPS: usize = 128;

/// Frequencies of the 1D spectra, m = 1 ..= this: out to 2.5 cycles per unit.
pub const FREQUENCIES: usize = FREQUENCY_STEPS * 5 / 2;

/// How far before the window a renewal process starts, in mean gaps, so that the samples inside
/// the window no longer remember the start.
const BURN_IN: f64 = 64.0;

/// One realization of a 1D process with one sample per unit on average: its samples in the
/// window `[0, PROCESS_LENGTH)`.
pub fn process(kind: Process, input: &StochasticInput, rng: &mut fastrand::Rng) -> Vec<f64> {
    let window = PROCESS_LENGTH as f64;
    if kind == Process::Jitter {
        return (0..PROCESS_LENGTH)
            .map(|k| k as f64 + 0.5 + input.alpha * (rng.f64() - 0.5))
            .collect();
    }
    // The mean gap is l0 + 1/β_y = 1.
    let (least, rate) = match kind {
        Process::MinimumDistance => (input.gap_share, 1.0 / (1.0 - input.gap_share)),
        _ => (0.0, 1.0),
    };
    let mut samples = Vec::with_capacity(PROCESS_LENGTH * 2);
    // A start shifted uniformly over one mean gap: a nearly regular process would otherwise
    // keep the phase of its start through the burn-in.
    let mut x = -BURN_IN - rng.f64();
    while x < window {
        // Exponential by inversion; 1 - U lies in (0, 1], so the logarithm is finite.
        x += least - (1.0 - rng.f64()).ln() / rate;
        if (0.0..window).contains(&x) {
            samples.push(x);
        }
    }
    samples
}

/// `|Σ_k exp(-2πi f x_k)|² / (β X)` over the window `X = PROCESS_LENGTH` (β = 1) at
/// `f = m / FREQUENCY_STEPS`; these are whole cycles per window, where the window's own
/// transform vanishes, so the DC term does not leak into them, m = 1 ..= [`FREQUENCIES`], averaged
/// over [`REALIZATIONS`] realizations, as `[f, power]`.
pub fn measured_spectrum(kind: Process, input: &StochasticInput) -> Vec<[f64; 2]> {
    let mut rng = fastrand::Rng::with_seed(u64::from(input.seed) + 2 + kind as u64);
    let mut sums = vec![0.0; FREQUENCIES];
    let (mut re, mut im) = (vec![0.0; FREQUENCIES], vec![0.0; FREQUENCIES]);
    for _ in 0..REALIZATIONS {
        let samples = process(kind, input, &mut rng);
        re.fill(0.0);
        im.fill(0.0);
        for x in &samples {
            // exp(-2πi m x / FREQUENCY_STEPS) for m = 1, 2, ...: one complex product per
            // frequency instead of a cosine and a sine.
            let angle = -std::f64::consts::TAU * x / FREQUENCY_STEPS as f64;
            let step = (angle.cos(), angle.sin());
            let mut turn = step;
            for (sum_re, sum_im) in re.iter_mut().zip(im.iter_mut()) {
                *sum_re += turn.0;
                *sum_im += turn.1;
                turn = (
                    turn.0 * step.0 - turn.1 * step.1,
                    turn.0 * step.1 + turn.1 * step.0,
                );
            }
        }
        for ((sum, a), b) in sums.iter_mut().zip(&re).zip(&im) {
            *sum += (a * a + b * b) / PROCESS_LENGTH as f64;
        }
    }
    sums.iter()
        .enumerate()
        .map(|(m, sum)| {
            [
                (m + 1) as f64 / FREQUENCY_STEPS as f64,
                sum / REALIZATIONS as f64,
            ]
        })
        .collect()
}

/// The minimum-distance process's noise spectrum (FFRNS) over β, at `f` cycles per mean gap,
/// for a least gap `l0 β = gap_share` (β = 1): `1 / [1 + 2 (b/u) sin(l0 u) + 2 (b/u)² (1 - cos(l0
/// u))]` with `u = 2πf` and `b = β_y = 1 / (1 - l0)`.
pub fn ffrns(gap_share: f64, f: f64) -> f64 {
    let u = std::f64::consts::TAU * f;
    if u.abs() < 1e-12 {
        // The limit u -> 0: 1 / (1 + b l0)² = (1 - l0)².
        return (1.0 - gap_share).powi(2);
    }
    let b_over_u = 1.0 / ((1.0 - gap_share) * u);
    let l0u = gap_share * u;
    1.0 / (1.0 + 2.0 * b_over_u * l0u.sin() + 2.0 * b_over_u * b_over_u * (1.0 - l0u.cos()))
}

/// The closed form of a 1D process's noise spectrum at `f` (β = 1).
pub fn expected_spectrum(kind: Process, input: &StochasticInput, f: f64) -> f64 {
    match kind {
        Process::Poisson => 1.0,
        Process::MinimumDistance => ffrns(input.gap_share, f),
        Process::Jitter => 1.0 - sinc(input.alpha * f).powi(2),
    }
}

impl AlgorithmSpec for Stochastic {
    type Input = StochasticInput;
    type Stepper = TraceStepper<StochasticState>;

    const META: Meta = Meta {
        id: "aa.stochastic",
        title: "Stochastic sampling: three patterns",
        section: "11.3.5",
        chapter: crate::chapters::ANTIALIASING,
    };

    fn example_input() -> StochasticInput {
        presets::standard()
    }

    fn presets() -> Vec<(&'static str, StochasticInput)> {
        vec![
            (
                "16 x 16: whole-cell jitter, l0 β = 0.75",
                presets::standard(),
            ),
            ("Fig. 11.15: l0 β = 0.5", presets::gap(0.5)),
            ("Fig. 11.15: l0 β = 0.95", presets::gap(0.95)),
            ("Fig. 11.17: jitter α = 0.5", presets::half_jitter()),
        ]
    }

    fn listing(_input: &StochasticInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &StochasticInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(_input: &StochasticInput, items: &[Written]) -> Value {
        let mut out = serde_json::Map::new();
        for item in items {
            match item {
                Written::Pattern { pattern, points } => {
                    out.insert(pattern.name().to_owned(), json!(points));
                }
            }
        }
        Value::Object(out)
    }
}

/// The presets' inputs.
pub mod presets {
    use super::StochasticInput;

    /// 16 x 16 cells, α = 1, r = 0.75 cells, l0 β = 0.75.
    pub fn standard() -> StochasticInput {
        StochasticInput {
            cells: 16,
            alpha: 1.0,
            r: 0.75,
            gap_share: 0.75,
            seed: 7,
        }
    }

    /// The standard patterns with the 1D least gap `l0 β = share`.
    pub fn gap(share: f64) -> StochasticInput {
        StochasticInput {
            gap_share: share,
            ..standard()
        }
    }

    /// Jitter over half a cell: spikes at the grid's frequencies.
    pub fn half_jitter() -> StochasticInput {
        StochasticInput {
            alpha: 0.5,
            ..standard()
        }
    }
}
