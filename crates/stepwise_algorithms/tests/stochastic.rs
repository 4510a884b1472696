//! Stochastic supersampling (11.3.5), `aa.stochastic`: the three patterns checked against their
//! definitions, their low-frequency noise ordered as theory says, and the 1D processes' measured
//! spectra against the closed forms, the FFRNS among them against its renewal-process definition
//! computed here with complex numbers.

mod common;

use common::{assert_refusals_name_fields, run_json};
use serde_json::{Value, json};
use stepwise_algorithms::aa::stochastic::{
    Process, StochasticInput, expected_spectrum, ffrns, measured_spectrum, presets,
};
use stepwise_algorithms::sampling::periodogram::{periodogram, radial_average};

/// The algorithm these tests run.
const ID: &str = "aa.stochastic";

fn points(output: &Value, name: &str) -> Vec<[f64; 2]> {
    serde_json::from_value(output[name].clone()).expect("[[x, y], ...]")
}

#[test]
fn the_three_patterns_keep_to_their_definitions_and_repeat_per_seed() {
    let input = json!({"cells": 12, "alpha": 0.8, "r": 0.8, "gap_share": 0.5, "seed": 3});
    let (output, steps) = run_json(ID, &input);
    assert_eq!(output, run_json(ID, &input).0);
    // Start, three patterns and their analyses, three processes, the return.
    assert_eq!(steps, 1 + 6 + 3 + 1);
    let side = 12.0;
    let uniform = points(&output, "uniform");
    assert_eq!(uniform.len(), 144);
    assert!(
        uniform
            .iter()
            .all(|p| (0.0..side).contains(&p[0]) && (0.0..side).contains(&p[1]))
    );
    let jittered = points(&output, "jittered");
    assert_eq!(jittered.len(), 144);
    for (index, p) in jittered.iter().enumerate() {
        let centre = [(index % 12) as f64 + 0.5, (index / 12) as f64 + 0.5];
        for axis in 0..2 {
            assert!((p[axis] - centre[axis]).abs() <= 0.4 + 1e-12, "{p:?}");
        }
    }
    let disk = points(&output, "poisson_disk");
    assert!(disk.len() > 100, "{} samples", disk.len());
    for (i, a) in disk.iter().enumerate() {
        for b in &disk[i + 1..] {
            assert!((a[0] - b[0]).hypot(a[1] - b[1]) >= 0.8);
        }
    }
    let other = run_json(
        ID,
        &json!({"cells": 12, "alpha": 0.8, "r": 0.8, "gap_share": 0.5, "seed": 4}),
    )
    .0;
    assert_ne!(points(&other, "uniform"), uniform);
}

/// Mean radial power over the rings 1 ..= 4 of a 16 x 16 domain's periodogram.
fn low_power(samples: &[[f64; 2]]) -> f64 {
    let radial = radial_average(&periodogram(samples, 16.0, 16.0, 64));
    radial[..4].iter().map(|p| p[1]).sum::<f64>() / 4.0
}

#[test]
fn uniform_samples_are_noisy_at_low_frequencies_jitter_and_poisson_disk_are_not() {
    for seed in [1, 2, 3] {
        let input = json!({"cells": 16, "alpha": 1.0, "r": 0.75, "gap_share": 0.75, "seed": seed});
        let output = run_json(ID, &input).0;
        let uniform = low_power(&points(&output, "uniform"));
        let jittered = low_power(&points(&output, "jittered"));
        let disk = low_power(&points(&output, "poisson_disk"));
        // White noise is 1 on average; 1 - sinc² is below 0.06 for |k| ≤ 4 of 16 cycles.
        assert!((0.4..2.0).contains(&uniform), "seed {seed}: {uniform}");
        assert!(jittered < 0.25, "seed {seed}: {jittered}");
        assert!(disk < 0.25, "seed {seed}: {disk}");
    }
}

/// Re[(1 + φ)/(1 - φ)] for the gaps' characteristic function φ(u) = e^{i u l0} b / (b - i u):
/// the spectrum of a renewal process over its rate, written out with complex numbers.
fn renewal_spectrum(l0: f64, f: f64) -> f64 {
    let b = 1.0 / (1.0 - l0);
    let u = std::f64::consts::TAU * f;
    // b / (b - iu) = b (b + iu) / (b² + u²)
    let q = (b * b / (b * b + u * u), b * u / (b * b + u * u));
    let turn = ((u * l0).cos(), (u * l0).sin());
    let phi = (turn.0 * q.0 - turn.1 * q.1, turn.0 * q.1 + turn.1 * q.0);
    let (num, den) = ((1.0 + phi.0, phi.1), (1.0 - phi.0, -phi.1));
    (num.0 * den.0 + num.1 * den.1) / (den.0 * den.0 + den.1 * den.1)
}

#[test]
fn the_ffrns_is_the_renewal_spectrum_and_has_its_limits() {
    for l0 in [0.0, 0.25, 0.5, 0.75, 0.95] {
        for step in 1..200 {
            let f = f64::from(step) * 0.0125;
            let (ours, reference) = (ffrns(l0, f), renewal_spectrum(l0, f));
            assert!(
                (ours - reference).abs() < 1e-9 * reference.max(1.0),
                "l0 = {l0}, f = {f}: {ours} against {reference}"
            );
        }
    }
    // Poisson: white. Near the grid (l0 -> 1): tiny at low frequencies, towards 1 far out.
    assert!((ffrns(0.0, 0.7) - 1.0).abs() < 1e-12);
    assert!(ffrns(0.95, 0.3) < 0.01);
    assert!((ffrns(0.5, 40.0) - 1.0).abs() < 0.05);
    // The limit at u -> 0 meets the curve.
    assert!((ffrns(0.5, 0.0) - ffrns(0.5, 1e-3)).abs() < 1e-4);
}

/// The mean of `[f, value]` over `lo ≤ f < hi`, whole frequencies left out (jitter's spikes).
fn band(points: &[[f64; 2]], lo: f64, hi: f64) -> f64 {
    let values: Vec<f64> = points
        .iter()
        .filter(|[f, _]| (lo..hi).contains(f) && (f - f.round()).abs() > 1e-9)
        .map(|p| p[1])
        .collect();
    values.iter().sum::<f64>() / values.len() as f64
}

#[test]
fn measured_1d_spectra_follow_their_closed_forms_band_by_band() {
    let inputs: Vec<StochasticInput> = vec![
        presets::gap(0.5),
        presets::gap(0.95),
        presets::standard(),
        presets::half_jitter(),
    ];
    for input in &inputs {
        for kind in Process::ALL {
            let measured = measured_spectrum(kind, input);
            let expected: Vec<[f64; 2]> = measured
                .iter()
                .map(|&[f, _]| [f, expected_spectrum(kind, input, f)])
                .collect();
            // Bands clear of whole f (the mean gap's frequency and its multiples), where the
            // nearly regular processes peak more sharply than one frequency of the window
            // resolves.
            for (lo, hi) in [(0.05, 0.5), (0.5, 0.85), (1.25, 1.85), (2.25, 2.5)] {
                let (m, e) = (band(&measured, lo, hi), band(&expected, lo, hi));
                // 16 realizations of about 60 frequencies a band: a few per cent of noise.
                assert!(
                    (m - e).abs() < 0.12 * e + 0.02,
                    "{kind:?} of {input:?}, {lo}..{hi}: measured {m}, expected {e}"
                );
            }
        }
    }
}

#[test]
fn bad_inputs_name_their_field() {
    assert_refusals_name_fields(
        ID,
        &[
            (
                json!({"cells": 2, "alpha": 1, "r": 0.75, "gap_share": 0.5, "seed": 1}),
                "cells",
            ),
            (
                json!({"cells": 16, "alpha": 1.5, "r": 0.75, "gap_share": 0.5, "seed": 1}),
                "alpha",
            ),
            (
                json!({"cells": 16, "alpha": 1, "r": 0.1, "gap_share": 0.5, "seed": 1}),
                "r",
            ),
            (
                json!({"cells": 32, "alpha": 1, "r": 0.5, "gap_share": 0.5, "seed": 1}),
                "r",
            ),
            (
                json!({"cells": 16, "alpha": 1, "r": 0.75, "gap_share": 1.0, "seed": 1}),
                "gap_share",
            ),
        ],
    );
}
