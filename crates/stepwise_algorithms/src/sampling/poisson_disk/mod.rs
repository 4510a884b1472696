//! Minimum-distance Poisson sampling (script 11.3.5, (11.36)-(11.37) in 1D) in the plane, by
//! Bridson's algorithm ("Fast Poisson disk sampling in arbitrary dimensions", 2007; beyond the
//! script, which gives no algorithm): samples at random, none closer than `r` to another.
//!
//! A background grid of cells `r/√2` across holds at most one sample each, so a candidate is
//! checked against the samples of the 5 x 5 cells around its own. The first sample is uniform
//! in the domain; while the active list is not empty, an active sample is picked at random and
//! up to `k` candidates are drawn uniformly from the annulus `r ≤ d < 2r` around it. The first
//! candidate inside the domain and at least `r` from every sample is accepted (and becomes
//! active); after `k` rejections the picked sample is retired.
//!
//! ```
//! use stepwise_algorithms::sampling::poisson_disk::{PoissonDiskInput, bridson};
//!
//! let input = PoissonDiskInput { width: 6.0, height: 4.0, r: 1.0, k: 30, seed: 7 };
//! let points = bridson(&input).points;
//! for (i, a) in points.iter().enumerate() {
//!     for b in &points[i + 1..] {
//!         assert!((a[0] - b[0]).hypot(a[1] - b[1]) >= 1.0);
//!     }
//! }
//! ```

mod run;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field, Number};
use stepwise_core::{AlgorithmSpec, Edit, InputError, Listing, Meta};

use crate::trace::TraceStepper;
pub(crate) use run::analyse;
pub use run::{Analysis, Line, PoissonDiskState, Written, run};

/// The registry entry.
pub struct PoissonDisk;

/// The most samples a domain may hold at the distance asked for (by the packing bound below).
pub const MAX_POINTS: usize = 1500;

/// The largest side of the domain.
pub const MAX_SIDE: f64 = 40.0;

/// The most candidates per picked sample.
pub const MAX_K: u32 = 50;

/// The domain, the distance and the generator's settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PoissonDiskInput {
    /// The domain's width: samples have `0 ≤ x < width`.
    pub width: f64,
    /// The domain's height: samples have `0 ≤ y < height`.
    pub height: f64,
    /// The least distance between two samples.
    pub r: f64,
    /// Candidates drawn around a picked sample before it is retired (Bridson uses 30).
    pub k: u32,
    /// The random generator's seed: the same seed gives the same samples.
    pub seed: u32,
}

impl Edit for PoissonDiskInput {
    fn edit(&mut self, e: &mut dyn Editor) {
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
            &Field::new("r", "least distance r"),
            &mut self.r,
            &Number {
                decimals: 2,
                ..Number::range(0.1, 20.0)
            },
        );
        e.size(
            &Field::new("k", "candidates per sample k"),
            &mut self.k,
            &Number::range(1.0, f64::from(MAX_K)),
        );
        e.size(
            &Field::new("seed", "random seed"),
            &mut self.seed,
            &Number::range(0.0, f64::from(u32::MAX)),
        );
    }
}

/// At most this many samples fit: discs of radius `r/2` around them do not overlap and lie in
/// the domain grown by `r/2`.
pub fn packing_bound(width: f64, height: f64, r: f64) -> f64 {
    (width + r) * (height + r) / (std::f64::consts::PI * r * r / 4.0)
}

impl PoissonDiskInput {
    /// Checks the sides (finite, 1 ..= [`MAX_SIDE`]), `r` (> 0, and few enough samples fit:
    /// [`MAX_POINTS`] by [`packing_bound`]) and `k` (1 ..= [`MAX_K`]).
    pub fn validated(&self) -> Result<(), InputError> {
        for (name, side) in [("width", self.width), ("height", self.height)] {
            if !side.is_finite() || !(1.0..=MAX_SIDE).contains(&side) {
                return Err(InputError::field(
                    name,
                    format!("{side} is not a side from 1 to {MAX_SIDE}"),
                ));
            }
        }
        if !self.r.is_finite() || self.r <= 0.0 {
            return Err(InputError::field(
                "r",
                format!("{} is not a distance: r must be greater than 0", self.r),
            ));
        }
        let bound = packing_bound(self.width, self.height, self.r);
        if bound > MAX_POINTS as f64 {
            return Err(InputError::field(
                "r",
                format!(
                    "r = {} fits up to {} samples into {} x {}, more than the {MAX_POINTS} \
                     allowed: choose a larger r or a smaller domain",
                    self.r,
                    bound.floor(),
                    self.width,
                    self.height
                ),
            ));
        }
        if !(1..=MAX_K).contains(&self.k) {
            return Err(InputError::field(
                "k",
                format!("{} candidates: k must be from 1 to {MAX_K}", self.k),
            ));
        }
        Ok(())
    }
}

/// Why a candidate was rejected, or that it was accepted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Verdict {
    /// It became sample `index`.
    Accepted(usize),
    /// It lies outside the domain.
    Outside,
    /// Sample `index` is closer than r (the nearest such sample).
    TooClose(usize),
}

/// One event of the run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Event {
    /// The first sample, uniform in the domain.
    Seed,
    /// Sample `sample` is picked from the active list (which had `active` samples).
    Pick {
        /// The sample picked.
        sample: usize,
        /// The active list's length.
        active: usize,
    },
    /// Candidate `attempt` (1-based) around sample `around`, at `at`.
    Candidate {
        /// The picked sample.
        around: usize,
        /// Which try this is, 1 to k.
        attempt: u32,
        /// Where.
        at: [f64; 2],
        /// What became of it.
        verdict: Verdict,
    },
    /// Sample `sample` is retired after k rejections.
    Retire {
        /// The sample retired.
        sample: usize,
    },
}

/// The whole run: the samples in the order they were accepted and every event.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    /// The samples, in order of acceptance.
    pub points: Vec<[f64; 2]>,
    /// The events, in order.
    pub events: Vec<Event>,
}

/// The side of a background-grid cell, `r/√2`: its diagonal is r, so it holds at most one sample.
pub fn cell_size(r: f64) -> f64 {
    r / std::f64::consts::SQRT_2
}

/// Runs Bridson's algorithm on a validated input.
pub fn bridson(input: &PoissonDiskInput) -> Record {
    let (width, height, r) = (input.width, input.height, input.r);
    let cell = cell_size(r);
    let columns = (width / cell).ceil() as usize;
    let rows = (height / cell).ceil() as usize;
    let mut grid: Vec<Option<usize>> = vec![None; columns * rows];
    let cell_of = |p: [f64; 2]| {
        (
            ((p[0] / cell) as usize).min(columns - 1),
            ((p[1] / cell) as usize).min(rows - 1),
        )
    };
    let mut rng = fastrand::Rng::with_seed(u64::from(input.seed));
    let mut points = Vec::new();
    let mut events = Vec::new();
    let first = [rng.f64() * width, rng.f64() * height];
    let (c, w) = cell_of(first);
    grid[w * columns + c] = Some(0);
    points.push(first);
    events.push(Event::Seed);
    let mut active = vec![0usize];
    while !active.is_empty() {
        // `u32`, not `usize`: the stream must be the same in the 32-bit web module as in the
        // CLI, or a link would open another set of samples.
        let slot = rng.u32(..u32::try_from(active.len()).unwrap_or(u32::MAX)) as usize;
        let around = active[slot];
        events.push(Event::Pick {
            sample: around,
            active: active.len(),
        });
        let centre = points[around];
        let mut accepted = false;
        for attempt in 1..=input.k {
            // Uniform in the annulus's area: the radius's square is uniform in [r², 4r²).
            let radius = (r * r * (1.0 + 3.0 * rng.f64())).sqrt();
            let angle = std::f64::consts::TAU * rng.f64();
            let at = [
                centre[0] + radius * angle.cos(),
                centre[1] + radius * angle.sin(),
            ];
            let verdict = if !(0.0..width).contains(&at[0]) || !(0.0..height).contains(&at[1]) {
                Verdict::Outside
            } else {
                let (c, w) = cell_of(at);
                let nearest = (w.saturating_sub(2)..(w + 3).min(rows))
                    .flat_map(|row| {
                        (c.saturating_sub(2)..(c + 3).min(columns)).map(move |col| (row, col))
                    })
                    .filter_map(|(row, col)| grid[row * columns + col])
                    .map(|index| (index, distance(points[index], at)))
                    .filter(|&(_, d)| d < r)
                    .min_by(|a, b| a.1.total_cmp(&b.1));
                if let Some((index, _)) = nearest {
                    Verdict::TooClose(index)
                } else {
                    let index = points.len();
                    points.push(at);
                    grid[w * columns + c] = Some(index);
                    active.push(index);
                    Verdict::Accepted(index)
                }
            };
            events.push(Event::Candidate {
                around,
                attempt,
                at,
                verdict,
            });
            if matches!(verdict, Verdict::Accepted(_)) {
                accepted = true;
                break;
            }
        }
        if !accepted {
            active.swap_remove(slot);
            events.push(Event::Retire { sample: around });
        }
    }
    Record { points, events }
}

/// The distance between two points.
pub fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

impl AlgorithmSpec for PoissonDisk {
    type Input = PoissonDiskInput;
    type Stepper = TraceStepper<PoissonDiskState>;

    const META: Meta = Meta {
        id: "sampling.poisson_disk",
        title: "Poisson-disk samples",
        section: "11.3.5",
        chapter: crate::chapters::ANTIALIASING,
    };

    fn example_input() -> PoissonDiskInput {
        presets::small()
    }

    fn presets() -> Vec<(&'static str, PoissonDiskInput)> {
        vec![
            ("a small domain, every candidate seen", presets::small()),
            ("a dark disc in the periodogram", presets::periodogram()),
            (
                "k = 3: gaps where candidates ran out",
                presets::few_candidates(),
            ),
        ]
    }

    fn listing(_input: &PoissonDiskInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &PoissonDiskInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(_input: &PoissonDiskInput, items: &[Written]) -> Value {
        let points: Vec<[f64; 2]> = items.iter().map(|Written::Sample(p)| *p).collect();
        json!({ "points": points })
    }
}

/// The presets' inputs.
pub mod presets {
    use super::PoissonDiskInput;

    /// A 6 x 4 domain at r = 1: about twenty samples, each candidate a step.
    pub fn small() -> PoissonDiskInput {
        PoissonDiskInput {
            width: 6.0,
            height: 4.0,
            r: 1.0,
            k: 30,
            seed: 1,
        }
    }

    /// A 16 x 16 domain at r = 1: enough samples for the periodogram's dark disc and ring.
    pub fn periodogram() -> PoissonDiskInput {
        PoissonDiskInput {
            width: 16.0,
            height: 16.0,
            r: 1.0,
            k: 30,
            seed: 2,
        }
    }

    /// Three candidates per sample: the active list empties early and leaves holes.
    pub fn few_candidates() -> PoissonDiskInput {
        PoissonDiskInput {
            width: 10.0,
            height: 10.0,
            r: 1.0,
            k: 3,
            seed: 3,
        }
    }
}
