//! Sampling and aliasing (11.2), `sampling.aliasing`: aliases against brute-force samples, the
//! reconstruction filters' responses against their Fourier integrals computed here, the
//! reconstruction above and below the Nyquist rate, and the 2D pictures' moiré where theory puts
//! it.

mod common;

use common::{assert_refusals_name_fields, refusal, run_json};
use serde_json::{Value, json};
use stepwise_algorithms::sampling::aliasing::{
    AliasingInput, Reconstruction, View, alias_of, pattern_value, presets, reconstructed,
};

/// The algorithm these tests run.
const ID: &str = "sampling.aliasing";

#[test]
fn a_frequency_and_its_alias_give_the_same_samples() {
    let mut rng = fastrand::Rng::with_seed(11);
    for _ in 0..500 {
        let f = 0.01 + rng.f64() * 7.99;
        let rate = 0.5 + rng.f64() * 15.5;
        let alias = alias_of(f, rate);
        assert!(alias <= rate / 2.0 + 1e-12);
        for n in 0..40 {
            let x = f64::from(n) / rate;
            let (a, b) = (
                (std::f64::consts::TAU * f * x).cos(),
                (std::f64::consts::TAU * alias * x).cos(),
            );
            assert!((a - b).abs() < 1e-6, "f = {f}, rate = {rate}, n = {n}");
        }
        if f < rate / 2.0 {
            assert!((alias - f).abs() < 1e-12);
        }
    }
}

#[test]
fn the_filters_responses_are_their_fourier_integrals() {
    // G(u) = ∫ h(t) cos(2π u t / rate) dt over t in sample spacings (h(x / Δx) / Δx in x), the
    // kernels even; summed finely here at three rates.
    for rate in [0.5, 1.0, 4.0] {
        for filter in [
            Reconstruction::Box,
            Reconstruction::Tent,
            Reconstruction::Gaussian,
        ] {
            for m in 0..=40 {
                let u = f64::from(m) * 0.05 * rate;
                let dt = 1e-3;
                let integral: f64 = (-6000..=6000)
                    .map(|k| {
                        let t = f64::from(k) * dt;
                        filter.weight(t) * (std::f64::consts::TAU * u * t / rate).cos() * dt
                    })
                    .sum();
                assert!(
                    (integral - filter.response(u, rate)).abs() < 2e-3,
                    "{filter:?} at u = {u}, rate {rate}: {integral} against {}",
                    filter.response(u, rate)
                );
            }
        }
    }
}

#[test]
fn box_and_tent_pass_through_the_samples() {
    let input = presets::two_cosines();
    let samples: Vec<[f64; 2]> = input
        .sample_positions()
        .into_iter()
        .map(|x| [x, input.signal(x)])
        .collect();
    for filter in [Reconstruction::Box, Reconstruction::Tent] {
        for [x, s] in &samples {
            assert!((reconstructed(filter, input.rate, &samples, *x) - s).abs() < 1e-12);
        }
    }
}

fn middle_distance(input: &AliasingInput, samples: &[[f64; 2]], other: impl Fn(f64) -> f64) -> f64 {
    (0..=100)
        .map(|k| 1.0 + f64::from(k) * 0.02)
        .map(|x| (reconstructed(input.filter, input.rate, samples, x) - other(x)).abs())
        .fold(0.0, f64::max)
}

#[test]
fn above_nyquist_sinc_recovers_the_signal_below_it_the_alias() {
    let (output, steps) = run_json(
        ID,
        &serde_json::to_value(presets::above_nyquist()).expect("json"),
    );
    let samples: Vec<[f64; 2]> =
        serde_json::from_value(output["samples"].clone()).expect("samples");
    assert_eq!(samples.len(), 17);
    // Start, the samples, spectrum and two copies, overlap, filter, the kernels, the return.
    assert_eq!(steps, 1 + 17 + 3 + 1 + 1 + 17 + 1);
    assert!(output["error"].as_f64().expect("error") < 0.05, "{output}");
    assert_eq!(output["aliases"][0]["appears_at"].as_f64(), Some(1.25));

    let low = presets::aliased();
    let (output, _) = run_json(ID, &serde_json::to_value(&low).expect("json"));
    assert_eq!(output["aliases"][0]["appears_at"].as_f64(), Some(0.75));
    let samples: Vec<[f64; 2]> =
        serde_json::from_value(output["samples"].clone()).expect("samples");
    let to_alias = middle_distance(&low, &samples, |x| (std::f64::consts::TAU * 0.75 * x).cos());
    let to_signal = middle_distance(&low, &samples, |x| low.signal(x));
    assert!(to_alias < 0.25 && to_signal > 1.0, "{to_alias} {to_signal}");
}

/// The mean difference between the once-sampled and the averaged picture over the pixels
/// `inside` picks.
fn mean_difference(output: &Value, view: View, n: u32, inside: impl Fn(f64, f64) -> bool) -> f64 {
    let image: Vec<f64> = serde_json::from_value(output["image"].clone()).expect("image");
    let side = n as usize;
    let mut total = 0.0;
    let mut count = 0.0;
    for (index, once) in image.iter().enumerate() {
        let (i, j) = ((index % side) as f64, (index / side) as f64);
        assert!((once - pattern_value(view, n, i, j)).abs() < 1e-12);
        if inside(i, j) {
            // The 4 x 4 average, written out here.
            let mut sum = 0.0;
            for a in 0..4 {
                for b in 0..4 {
                    let (dx, dy) = (-0.375 + 0.25 * f64::from(a), -0.375 + 0.25 * f64::from(b));
                    sum += pattern_value(view, n, i + dx, j + dy);
                }
            }
            total += (once - sum / 16.0).abs();
            count += 1.0;
        }
    }
    total / count
}

#[test]
fn the_moire_lies_beyond_half_a_cycle_per_pixel() {
    let n = 64;
    let (output, steps) = run_json(
        ID,
        &json!({"view": "zone_plate", "frequencies": [1], "rate": 2, "filter": "sinc", "pixels": n}),
    );
    assert_eq!(steps, 1 + 64 + 3);
    let centre = 31.5;
    let r = |i: f64, j: f64| (i - centre).hypot(j - centre);
    let inner = mean_difference(&output, View::ZonePlate, n, |i, j| r(i, j) < 10.0);
    let outer = mean_difference(&output, View::ZonePlate, n, |i, j| {
        r(i, j) > 24.0 && r(i, j) < 31.0
    });
    assert!(
        inner < 0.05 && outer > 5.0 * inner,
        "inside {inner}, outside {outer}"
    );

    let (output, _) = run_json(
        ID,
        &json!({"view": "checkerboard", "frequencies": [1], "rate": 2, "filter": "sinc", "pixels": n}),
    );
    // Aliasing starts √(h F Q) = 16 rows below the horizon at 0.85 · 64 = 54.4.
    let near = mean_difference(&output, View::Checkerboard, n, |_, j| j < 20.0);
    let far = mean_difference(&output, View::Checkerboard, n, |_, j| {
        (42.0..54.0).contains(&j)
    });
    assert!(near < 0.1 && far > 3.0 * near, "near {near}, far {far}");
}

#[test]
fn bad_inputs_name_their_field() {
    assert_refusals_name_fields(
        ID,
        &[
            (
                json!({"frequencies": [], "rate": 2, "filter": "box"}),
                "frequencies",
            ),
            (
                json!({"frequencies": [0.5, 1, 2, 3, 4], "rate": 2, "filter": "box"}),
                "frequencies",
            ),
            (
                json!({"frequencies": [9], "rate": 2, "filter": "box"}),
                "frequencies[0]",
            ),
            (
                json!({"frequencies": [1], "rate": 0.1, "filter": "box"}),
                "rate",
            ),
            (
                json!({"frequencies": [1], "rate": 2, "filter": "lanczos"}),
                "filter",
            ),
            (
                json!({"view": "zone_plate", "frequencies": [1], "rate": 2, "filter": "box", "pixels": 500}),
                "pixels",
            ),
        ],
    );
    // NaN cannot be written in JSON; a string in its place is refused by the parser.
    assert!(
        !refusal(
            ID,
            &json!({"frequencies": ["NaN"], "rate": 2, "filter": "box"})
        )
        .is_empty()
    );
}
