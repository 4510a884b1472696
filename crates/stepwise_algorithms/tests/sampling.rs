//! Sample patterns (11.3.5) against references written here: Poisson-disk sets checked pair by
//! pair and on a fine grid for holes, jittered points against their cells, the periodogram
//! against a direct sum of cosines and sines, a regular grid's spikes where theory puts them, and
//! the mean periodogram of jittered sets against `1 - sinc²` (11.43).

mod common;

use common::run_json;
use serde_json::{Value, json};
use stepwise_algorithms::sampling::jitter::{self, JitterInput, jittered};
use stepwise_algorithms::sampling::periodogram::{periodogram, radial_average};
use stepwise_algorithms::sampling::poisson_disk::{PoissonDiskInput, bridson};

fn points(output: &Value) -> Vec<[f64; 2]> {
    serde_json::from_value(output["points"].clone()).expect("[[x, y], ...]")
}

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

#[test]
fn poisson_disk_sets_keep_r_apart_leave_no_hole_of_2r_and_repeat_per_seed() {
    for (seed, (width, height, r)) in [
        (1, (6.0, 4.0, 1.0)),
        (2, (12.0, 12.0, 1.0)),
        (3, (10.0, 3.0, 0.7)),
        (4, (20.0, 20.0, 1.5)),
        (5, (5.0, 5.0, 2.0)),
    ] {
        let input = json!({"width": width, "height": height, "r": r, "k": 30, "seed": seed});
        let (output, _) = run_json("sampling.poisson_disk", &input);
        let samples = points(&output);
        assert_eq!(
            samples,
            points(&run_json("sampling.poisson_disk", &input).0)
        );
        for (i, a) in samples.iter().enumerate() {
            assert!((0.0..width).contains(&a[0]) && (0.0..height).contains(&a[1]));
            for b in &samples[i + 1..] {
                assert!(
                    distance(*a, *b) >= r,
                    "seed {seed}: {a:?} and {b:?} closer than {r}"
                );
            }
        }
        // No empty disc of radius 2r inside the domain: every point of a fine grid has a sample
        // within 2r (brute force over all samples, not the stepper's background grid).
        let fine = r / 8.0;
        let (columns, rows) = ((width / fine) as usize, (height / fine) as usize);
        for j in 0..=rows {
            for i in 0..=columns {
                let at = [i as f64 * fine, j as f64 * fine];
                let nearest = samples
                    .iter()
                    .map(|s| distance(*s, at))
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    nearest <= 2.0 * r,
                    "seed {seed}: a hole of radius {nearest} at {at:?}"
                );
            }
        }
    }
    let other_seed = json!({"width": 6, "height": 4, "r": 1, "k": 30, "seed": 99});
    let one = json!({"width": 6, "height": 4, "r": 1, "k": 30, "seed": 1});
    assert_ne!(
        points(&run_json("sampling.poisson_disk", &other_seed).0),
        points(&run_json("sampling.poisson_disk", &one).0)
    );
}

#[test]
fn poisson_disk_steps_are_a_pick_each_candidate_and_each_retirement() {
    let input = PoissonDiskInput {
        width: 8.0,
        height: 6.0,
        r: 1.0,
        k: 30,
        seed: 5,
    };
    let record = bridson(&input);
    let (output, steps) = run_json(
        "sampling.poisson_disk",
        &serde_json::to_value(&input).expect("json"),
    );
    assert_eq!(points(&output), record.points);
    // The grid line, the events, the return.
    assert_eq!(steps, record.events.len() + 2);
    // Every sample but the first was accepted once and retired once.
    let n = record.points.len();
    let retired = record
        .events
        .iter()
        .filter(|e| {
            matches!(
                e,
                stepwise_algorithms::sampling::poisson_disk::Event::Retire { .. }
            )
        })
        .count();
    assert_eq!(retired, n);
}

#[test]
fn jittered_samples_stay_in_their_cells_and_alpha_zero_is_the_grid() {
    for alpha in [0.0, 0.3, 1.0] {
        let input = JitterInput {
            cells: [5, 3],
            width: 10.0,
            height: 6.0,
            alpha,
            seed: 8,
        };
        let (output, steps) = run_json(
            "sampling.jitter",
            &serde_json::to_value(&input).expect("json"),
        );
        let samples = points(&output);
        assert_eq!(samples.len(), 15);
        assert_eq!(steps, 2 * 15 + 2, "a centre and a jitter per cell");
        for (index, p) in samples.iter().enumerate() {
            let (i, j) = ((index % 5) as f64, (index / 5) as f64);
            let centre = [2.0 * i + 1.0, 2.0 * j + 1.0];
            assert!(
                (p[0] - centre[0]).abs() <= alpha + 1e-12,
                "{p:?} in cell ({i}, {j})"
            );
            assert!(
                (p[1] - centre[1]).abs() <= alpha + 1e-12,
                "{p:?} in cell ({i}, {j})"
            );
        }
    }
}

/// `|Σ exp(-2πi k·x)|² / n` by cosines and sines, frequency by frequency.
fn direct(points: &[[f64; 2]], width: f64, height: f64, kx: i64, ky: i64) -> f64 {
    let (mut re, mut im) = (0.0, 0.0);
    for p in points {
        let phase = std::f64::consts::TAU * (kx as f64 * p[0] / width + ky as f64 * p[1] / height);
        re += phase.cos();
        im -= phase.sin();
    }
    (re * re + im * im) / points.len() as f64
}

#[test]
fn the_periodogram_is_the_direct_sum_with_dc_at_the_centre() {
    let samples = jittered(&JitterInput {
        cells: [6, 4],
        width: 3.0,
        height: 2.0,
        alpha: 1.0,
        seed: 2,
    });
    for size in [1, 4, 7, 16] {
        let power = periodogram(&samples, 3.0, 2.0, size);
        let half = (size / 2) as i64;
        for (j, row) in power.iter().enumerate() {
            for (i, value) in row.iter().enumerate() {
                let expected = direct(&samples, 3.0, 2.0, i as i64 - half, j as i64 - half);
                assert!((value - expected).abs() < 1e-9, "size {size} [{j}][{i}]");
            }
        }
        assert!((power[size / 2][size / 2] - 24.0).abs() < 1e-9, "DC is n");
    }
    let cli = run_json(
        "sampling.periodogram",
        &json!({"points": samples, "width": 3.0, "height": 2.0, "size": 16}),
    )
    .0;
    let rows: Vec<Vec<f64>> = serde_json::from_value(cli["power"].clone()).expect("rows");
    assert_eq!(rows, periodogram(&samples, 3.0, 2.0, 16));
}

#[test]
fn a_regular_grid_has_spikes_of_height_n_at_multiples_of_its_frequency_and_nothing_else() {
    // 8 x 4 points at cell centres of a 16 x 8 domain: spikes at kx ≡ 0 (mod 8), ky ≡ 0 (mod 4).
    let grid = jittered(&JitterInput {
        cells: [8, 4],
        width: 16.0,
        height: 8.0,
        alpha: 0.0,
        seed: 0,
    });
    let power = periodogram(&grid, 16.0, 8.0, 32);
    for (j, row) in power.iter().enumerate() {
        for (i, value) in row.iter().enumerate() {
            let (kx, ky) = (i as i64 - 16, j as i64 - 16);
            let expected = if kx % 8 == 0 && ky % 4 == 0 {
                32.0
            } else {
                0.0
            };
            assert!((value - expected).abs() < 1e-6, "P({kx}, {ky}) = {value}");
        }
    }
}

#[test]
fn jittered_sets_average_near_one_minus_sinc_squared() {
    let size = 32;
    for alpha in [1.0, 0.5] {
        let mut mean = vec![vec![0.0; size]; size];
        let seeds = 60;
        let input = |seed| JitterInput {
            cells: [16, 16],
            width: 16.0,
            height: 16.0,
            alpha,
            seed,
        };
        for seed in 0..seeds {
            let power = periodogram(&jittered(&input(seed)), 16.0, 16.0, size);
            for (sum, row) in mean.iter_mut().zip(&power) {
                for (s, v) in sum.iter_mut().zip(row) {
                    *s += v / f64::from(seeds);
                }
            }
        }
        let expected = jitter::expected_periodogram(&input(0), size);
        // Rings average many frequencies, so the measured mean is close to the expected one.
        for ([radius, measured], [_, theory]) in
            radial_average(&mean).iter().zip(radial_average(&expected))
        {
            assert!(
                (measured - theory).abs() < 0.12 + 0.1 * theory,
                "α = {alpha}, |k| = {radius}: {measured} against {theory}"
            );
        }
    }
}
