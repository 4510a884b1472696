//! Each algorithm's largest inputs, from its schema's ranges: the example and the presets, and the
//! example and first preset pushed to the ends of every field's range in all eight ways
//! ([`Extreme`]). Where validation refuses an extreme (a fill's area, a run's step limit), the
//! inputs part of the way toward it ([`Blend`], halving the distance) are tried, so that the largest
//! accepted input near each extreme is found. The bounded-run test and `benches/bounds.rs` build
//! every one.

use std::time::{Duration, Instant};

use stepwise_core::edit::{Blend, Extreme};
use stepwise_core::{Algorithm, AnyInput, InputError, Run};

/// One input to try, with the smaller ones to fall back to.
pub struct Candidate {
    /// Where it came from: `example`, `preset <name>`, or the extreme applied to one of them.
    pub name: String,
    /// The inputs to try in order, each with how far it lies toward the extreme (1 for the
    /// extreme itself and for examples and presets).
    pub tries: Vec<(f64, Box<dyn AnyInput>)>,
}

/// How many times the distance to a refused extreme is halved.
const HALVINGS: usize = 12;

/// The name of the largest image allowed, opened for the extremes that choose an image texture.
pub const LARGEST_IMAGE: &str = "largest allowed.png";

/// Opens a 2048 x 2048 image (the largest allowed), so that an extreme choosing the image texture
/// (the last option of a texture's kind) runs with it rather than being refused.
fn open_largest_image() {
    static OPENED: std::sync::Once = std::sync::Once::new();
    OPENED.call_once(|| {
        let side = stepwise_algorithms::texture::images::MAX_IMAGE_SIDE;
        let rgba: Vec<u8> = (0..side * side)
            .flat_map(|k| {
                let (x, y) = (k % side, k / side);
                [(x % 256) as u8, (y % 256) as u8, ((x ^ y) % 256) as u8, 255]
            })
            .collect();
        let opened =
            stepwise_algorithms::texture::images::load_rgba(LARGEST_IMAGE, [side, side], &rgba);
        assert!(opened.is_ok(), "{opened:?}");
    });
}

/// The inputs to try for `algorithm`.
pub fn candidates(algorithm: &dyn Algorithm) -> Vec<Candidate> {
    open_largest_image();
    let mut found = vec![Candidate {
        name: "example".to_owned(),
        tries: vec![(1.0, algorithm.example())],
    }];
    let presets = algorithm.presets();
    for (name, input) in &presets {
        found.push(Candidate {
            name: format!("preset {name}"),
            tries: vec![(1.0, input.boxed_clone())],
        });
    }
    let mut bases = vec![("example".to_owned(), algorithm.example())];
    if let Some((name, input)) = presets.first() {
        bases.push((format!("preset {name}"), input.boxed_clone()));
    }
    for (base, input) in bases {
        for extreme in Extreme::all() {
            let mut pushed = input.boxed_clone();
            let mut editor = extreme;
            pushed.edit(&mut editor);
            let mut tries = Vec::new();
            let mut fraction = 1.0;
            for _ in 0..=HALVINGS {
                let mut blended = input.boxed_clone();
                let mut blend = Blend::record(pushed.as_mut(), fraction);
                blended.edit(&mut blend);
                tries.push((fraction, blended));
                fraction /= 2.0;
            }
            found.push(Candidate {
                name: format!(
                    "{base} at {}{}{}",
                    if extreme.toward_max { "max" } else { "min" },
                    if extreme.alternate {
                        " alternating"
                    } else {
                        ""
                    },
                    if extreme.last_choice {
                        ", last options"
                    } else {
                        ""
                    },
                ),
                tries,
            });
        }
    }
    found
}

/// What building a candidate gave.
pub struct Built {
    /// The candidate's name, with the fraction toward its extreme when below 1.
    pub name: String,
    /// The run, or the error of the last input tried.
    pub run: Result<Box<dyn Run>, InputError>,
    /// The errors of the refused inputs before it.
    pub refusals: Vec<InputError>,
    /// The time to build the accepted run.
    pub build: Duration,
    /// The peak heap while building it (bytes above what was live before), when measured.
    pub peak: usize,
}

/// Builds `candidate`'s inputs in order until one is accepted; `peak` measures heap use around
/// one build (`reset` before, `read` after).
pub fn build(candidate: Candidate, reset: fn() -> usize, read: fn() -> usize) -> Built {
    let mut refusals = Vec::new();
    let tries = candidate.tries.len();
    for (index, (fraction, input)) in candidate.tries.into_iter().enumerate() {
        let before = reset();
        let start = Instant::now();
        let run = input.start();
        let build = start.elapsed();
        let peak = read().saturating_sub(before);
        match run {
            Ok(run) => {
                let name = if fraction < 1.0 {
                    format!(
                        "{} (1/{} of the way)",
                        candidate.name,
                        (1.0 / fraction).round()
                    )
                } else {
                    candidate.name
                };
                return Built {
                    name,
                    run: Ok(run),
                    refusals,
                    build,
                    peak,
                };
            }
            Err(error) if index + 1 == tries => {
                return Built {
                    name: candidate.name,
                    run: Err(error),
                    refusals,
                    build,
                    peak,
                };
            }
            Err(error) => refusals.push(error),
        }
    }
    Built {
        name: candidate.name,
        run: Err(InputError::field("input", "no input to try")),
        refusals,
        build: Duration::ZERO,
        peak: 0,
    }
}
