//! Signals (11.1) against references written here: the convolution as the outer sum of every
//! product `f(i) g(j)` into `h(i + j)` (not the overlap the stepper walks), and the laws a
//! convolution obeys (commutativity, sums and variances that add).

#![allow(
    clippy::float_cmp,
    reason = "sums of small integers are exact in binary"
)]

use serde_json::{Value, json};
use stepwise_algorithms::find;
use stepwise_algorithms::signal::convolution::{convolve, presets};

/// A xorshift generator: the random inputs, the same on every run.
struct Rng(u64);

impl Rng {
    fn bits(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    fn below(&mut self, n: u64) -> usize {
        usize::try_from(self.bits() % n).expect("small")
    }

    /// A multiple of 1/4 in [-5, 5]: products and sums stay exact.
    fn quarter(&mut self) -> f64 {
        f64::from(i32::try_from(self.bits() % 41).expect("small") - 20) / 4.0
    }
}

/// Every product f(i) g(j) added into h(i + j).
fn outer_sum(f: &[f64], g: &[f64]) -> Vec<f64> {
    let mut h = vec![0.0; f.len() + g.len() - 1];
    for (i, a) in f.iter().enumerate() {
        for (j, b) in g.iter().enumerate() {
            h[i + j] += a * b;
        }
    }
    h
}

/// Runs `signal.convolution` on `input` to its end: the output and the number of steps.
fn run(input: &Value) -> (Value, usize) {
    let algorithm = find("signal.convolution").expect("registered");
    let mut run = algorithm
        .input(input)
        .and_then(|input| input.start())
        .expect("a valid input");
    let steps = run.total_steps();
    run.seek(steps);
    (run.output(), steps)
}

fn result(output: &Value) -> Vec<f64> {
    output["result"]
        .as_array()
        .expect("an array")
        .iter()
        .map(|v| v.as_f64().expect("a number"))
        .collect()
}

#[test]
fn random_convolutions_equal_the_outer_sum_of_every_product() {
    let mut rng = Rng(0x5eed_c0de);
    for _ in 0..300 {
        let f: Vec<f64> = (0..=rng.below(20)).map(|_| rng.quarter()).collect();
        let g: Vec<f64> = (0..=rng.below(12)).map(|_| rng.quarter()).collect();
        let (output, steps) = run(&json!({ "f": f, "g": g }));
        let h = result(&output);
        assert_eq!(h, outer_sum(&f, &g), "f = {f:?}, g = {g:?}");
        // One step to start, three per sample of h, one to return.
        assert_eq!(steps, 2 + 3 * h.len());
        // Convolution commutes.
        assert_eq!(convolve(&g, &f), h);
    }
}

#[test]
fn a_box_convolved_with_itself_is_a_tent_and_then_a_quadratic_hill() {
    let (output, _) = run(&json!({ "f": [1, 1, 1, 1], "g": [1, 1, 1, 1] }));
    assert_eq!(result(&output), [1.0, 2.0, 3.0, 4.0, 3.0, 2.0, 1.0]);
    let tent_box = presets::tent_box();
    let (output, _) = run(&serde_json::to_value(&tent_box).expect("json"));
    // The B-spline of order 3 (11.27): the discrete quadratic pieces 1, 3, 6, 10, then symmetric.
    assert_eq!(
        result(&output),
        [1.0, 3.0, 6.0, 10.0, 12.0, 12.0, 10.0, 6.0, 3.0, 1.0]
    );
}

#[test]
fn sums_multiply_and_the_variances_of_two_gaussians_add() {
    let input = presets::gaussians();
    let (f, g) = (&input.f.0, &input.g.0);
    let (output, _) = run(&serde_json::to_value(&input).expect("json"));
    let h = result(&output);
    let sum = |s: &[f64]| s.iter().sum::<f64>();
    assert!((sum(&h) - sum(f) * sum(g)).abs() < 1e-12);
    // As distributions (normalized by their sums) a convolution's mean and variance are the
    // sums of the two: the samples of f sit at 0.., g at 0.., h at 0.. .
    let moments = |s: &[f64]| {
        let total = sum(s);
        let mean = s.iter().enumerate().map(|(k, v)| k as f64 * v).sum::<f64>() / total;
        let variance = s
            .iter()
            .enumerate()
            .map(|(k, v)| (k as f64 - mean).powi(2) * v)
            .sum::<f64>()
            / total;
        (mean, variance)
    };
    let ((mf, vf), (mg, vg), (mh, vh)) = (moments(f), moments(g), moments(&h));
    assert!((mh - (mf + mg)).abs() < 1e-9, "{mh} {mf} {mg}");
    assert!((vh - (vf + vg)).abs() < 1e-9, "{vh} {vf} {vg}");
    // σ² = 1.5² + 2² = 6.25 for the Gaussians sampled, to about the rounding of the samples.
    assert!((vh - 6.25).abs() < 0.05, "{vh}");
}

#[test]
fn a_spike_copies_the_kernel_to_its_place() {
    let (output, _) = run(&serde_json::to_value(presets::spike()).expect("json"));
    assert_eq!(result(&output), [0.0, 0.0, 0.0, 0.5, 1.0, 0.25, 0.0, 0.0]);
}

#[test]
fn bad_signals_are_refused_naming_the_field() {
    let algorithm = find("signal.convolution").expect("registered");
    for (input, field) in [
        (json!({ "f": [], "g": [1] }), "`f`"),
        (json!({ "f": [1], "g": vec![1; 65] }), "`g`"),
        (json!({ "f": [1, 2e7], "g": [1] }), "`f[1]`"),
    ] {
        let error = algorithm
            .input(&input)
            .and_then(|input| input.start())
            .err()
            .map(|error| error.to_string())
            .unwrap_or_default();
        assert!(error.contains(field), "{input}: {error}");
    }
}
