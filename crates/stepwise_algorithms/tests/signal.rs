//! Signals (11.1) against references written here: the convolution as the outer sum of every
//! product `f(i) g(j)` into `h(i + j)` (not the overlap the stepper walks), and the laws a
//! convolution obeys (commutativity, sums and variances that add); the discrete Fourier
//! transform against a direct sum of cosines and sines written here, Parseval's theorem, the
//! closed forms of the script's Fourier pairs, and the convolution theorem against a circular
//! convolution summed here.

#![allow(
    clippy::float_cmp,
    reason = "sums of small integers are exact in binary"
)]

mod common;

use common::{refusal, run_json};
use serde_json::{Value, json};
use stepwise_algorithms::find;
use stepwise_algorithms::signal::convolution::{convolve, presets};
use stepwise_algorithms::signal::fourier;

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
    run_json("signal.convolution", input)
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
    for (input, field) in [
        (json!({ "f": [], "g": [1] }), "`f`"),
        (json!({ "f": [1], "g": vec![1; 65] }), "`g`"),
        (json!({ "f": [1, 2e7], "g": [1] }), "`f[1]`"),
    ] {
        let error = refusal("signal.convolution", &input);
        assert!(error.contains(field), "{input}: {error}");
    }
}

/// Runs `signal.fourier` on `input` to its end: the output and the number of steps.
fn fourier_run(input: &Value) -> (Value, usize) {
    run_json("signal.fourier", input)
}

/// `[re, im]` pairs from the output field `field`.
fn pairs(output: &Value, field: &str) -> Vec<[f64; 2]> {
    output[field]
        .as_array()
        .expect("an array")
        .iter()
        .map(|pair| [pair[0].as_f64().expect("re"), pair[1].as_f64().expect("im")])
        .collect()
}

/// The transform written out: `X(k) = Σ x(n) (cos θ - i sin θ)`, θ = 2π k n / N.
fn direct_dft(x: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let len = x.len() as f64;
    (0..x.len())
        .map(|k| {
            x.iter()
                .enumerate()
                .fold([0.0, 0.0], |[re, im], (n, [a, b])| {
                    let theta = std::f64::consts::TAU * (k * n) as f64 / len;
                    let (c, s) = (theta.cos(), theta.sin());
                    // (a + ib)(c - is) = (ac + bs) + i(bc - as)
                    [re + a * c + b * s, im + b * c - a * s]
                })
        })
        .collect()
}

fn close(a: &[[f64; 2]], b: &[[f64; 2]], tolerance: f64) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(p, q)| (p[0] - q[0]).hypot(p[1] - q[1]) <= tolerance)
}

#[test]
fn random_spectra_equal_the_direct_sum_and_keep_parsevals_energy() {
    let mut rng = Rng(0xf0f0_1234);
    for round in 0..120 {
        let len = 1 + rng.below(40);
        let complex = round % 2 == 1;
        let x: Vec<[f64; 2]> = (0..len)
            .map(|_| [rng.quarter(), if complex { rng.quarter() } else { 0.0 }])
            .collect();
        let input = if complex {
            json!({ "samples": x })
        } else {
            json!({ "samples": x.iter().map(|v| v[0]).collect::<Vec<_>>() })
        };
        let (output, steps) = fourier_run(&input);
        let spectrum = pairs(&output, "spectrum");
        assert!(close(&spectrum, &direct_dft(&x), 1e-9), "{input}");
        // One step to start, three per bin, the comparison with the FFT, the return.
        assert_eq!(steps, 3 * len + 3);
        // Parseval: Σ |x(n)|² = (1/N) Σ |X(k)|².
        let energy: f64 = x.iter().map(|[a, b]| a * a + b * b).sum();
        let spectral: f64 = spectrum.iter().map(|[a, b]| a * a + b * b).sum::<f64>() / len as f64;
        assert!(
            (energy - spectral).abs() < 1e-9 * energy.max(1.0),
            "{input}"
        );
        // The FFT and its inverse agree with the direct sums.
        let values: Vec<fourier::Complex64> = x
            .iter()
            .map(|[a, b]| fourier::Complex64::new(*a, *b))
            .collect();
        let fast: Vec<[f64; 2]> = fourier::fft(&values).iter().map(|v| [v.re, v.im]).collect();
        assert!(close(&fast, &spectrum, 1e-9), "{input}");
        let back = fourier::inverse_fft(&fourier::fft(&values));
        assert!(
            back.iter().zip(&values).all(|(a, b)| (a - b).norm() < 1e-9),
            "{input}"
        );
        // A real signal's spectrum is conjugate symmetric: X(N - k) = conj X(k).
        if !complex {
            for k in 1..len {
                let (a, b) = (spectrum[k], spectrum[len - k]);
                assert!((a[0] - b[0]).abs() < 1e-9 && (a[1] + b[1]).abs() < 1e-9);
            }
        }
    }
}

#[test]
fn the_script_pairs_have_their_closed_forms() {
    let magnitudes = |input: &fourier::FourierInput| -> Vec<f64> {
        let (output, _) = fourier_run(&serde_json::to_value(input).expect("json"));
        pairs(&output, "spectrum")
            .iter()
            .map(|[a, b]| a.hypot(*b))
            .collect()
    };
    let n = 32.0;
    let periodic_sinc = |width: f64, k: usize| {
        let angle = std::f64::consts::PI * k as f64 / n;
        if k == 0 {
            width
        } else {
            ((width * angle).sin() / angle.sin()).abs()
        }
    };
    // Box of 7 <-> |sin(7πk/N) / sin(πk/N)|.
    for (k, size) in magnitudes(&fourier::presets::box_sinc()).iter().enumerate() {
        assert!((size - periodic_sinc(7.0, k)).abs() < 1e-9, "box, k = {k}");
    }
    // The tent is box4 * box4 / 4, so its spectrum is the square of box4's, over 4.
    for (k, size) in magnitudes(&fourier::presets::tent_sinc2())
        .iter()
        .enumerate()
    {
        let expected = periodic_sinc(4.0, k).powi(2) / 4.0;
        assert!((size - expected).abs() < 1e-9, "tent, k = {k}");
    }
    // A Gaussian of σ = 2 samples <-> √(2π) σ e^(-2π² σ² f²) at the frequency f = k'/N
    // (k' = k or k - N): a Gaussian of σ = N / 4π bins. Samples rounded to 4 decimals.
    for (k, size) in magnitudes(&fourier::presets::gaussian()).iter().enumerate() {
        let f = if k > 16 { k as f64 - n } else { k as f64 } / n;
        let sigma = 2.0;
        let expected = (std::f64::consts::TAU).sqrt()
            * sigma
            * (-2.0 * std::f64::consts::PI.powi(2) * sigma * sigma * f * f).exp();
        assert!(
            (size - expected).abs() < 2e-3,
            "Gaussian, k = {k}: {size} {expected}"
        );
    }
    // cos(2π 3n/N): N/2 at k = 3 and k = N - 3, nothing elsewhere.
    for (k, size) in magnitudes(&fourier::presets::cosine()).iter().enumerate() {
        let expected = if k == 3 || k == 29 { 16.0 } else { 0.0 };
        assert!((size - expected).abs() < 1e-2, "cosine, k = {k}: {size}");
    }
    // e^(2πi 5n/N): N at k = 5 only (the minus sign of (11.7) puts it at +5).
    for (k, size) in magnitudes(&fourier::presets::complex_wave())
        .iter()
        .enumerate()
    {
        let expected = if k == 5 { 32.0 } else { 0.0 };
        assert!(
            (size - expected).abs() < 1e-2,
            "complex wave, k = {k}: {size}"
        );
    }
    // A spike: every bin exactly 1.
    let (output, _) = fourier_run(&serde_json::to_value(fourier::presets::spike()).expect("json"));
    assert!(pairs(&output, "spectrum").iter().all(|v| *v == [1.0, 0.0]));
}

#[test]
fn spectra_multiplied_give_the_circular_convolution() {
    let (output, steps) =
        fourier_run(&serde_json::to_value(fourier::presets::convolution_theorem()).expect("json"));
    // One more step each for G, Y = X G and the inverse.
    assert_eq!(steps, 3 * 16 + 6);
    let mut tent = [0.0; 16];
    tent[..7].copy_from_slice(&[1.0, 2.0, 3.0, 4.0, 3.0, 2.0, 1.0]);
    let expected: Vec<[f64; 2]> = tent.iter().map(|v| [*v, 0.0]).collect();
    assert!(close(&pairs(&output, "convolution"), &expected, 1e-9));
    let mut rng = Rng(0xabcd_ef01);
    for _ in 0..60 {
        let len = 1 + rng.below(24);
        let kernel_len = 1 + rng.below(len as u64);
        let x: Vec<f64> = (0..len).map(|_| rng.quarter()).collect();
        let g: Vec<f64> = (0..kernel_len).map(|_| rng.quarter()).collect();
        let (output, _) = fourier_run(&json!({ "samples": x, "kernel": g }));
        // Σ_m x(m) g((n - m) mod N), g zero beyond its own length.
        let circular: Vec<[f64; 2]> = (0..len)
            .map(|n| {
                let sum = (0..len)
                    .map(|m| x[m] * g.get((n + len - m) % len).copied().unwrap_or(0.0))
                    .sum::<f64>();
                [sum, 0.0]
            })
            .collect();
        assert!(
            close(&pairs(&output, "convolution"), &circular, 1e-9),
            "x = {x:?}, g = {g:?}"
        );
    }
}

#[test]
fn a_fourier_run_keeps_its_views_and_bands_at_every_step() {
    // The app fits each panel once per input: a view that moved between steps would leave
    // bands or the complex plane off screen.
    let algorithm = find("signal.fourier").expect("registered");
    for input in [
        fourier::presets::complex_wave(),
        fourier::presets::convolution_theorem(),
    ] {
        let mut run = algorithm
            .input(&serde_json::to_value(&input).expect("json"))
            .and_then(|input| input.start())
            .expect("a valid input");
        let first = run.scene();
        for step in 0..=run.total_steps() {
            run.seek(step);
            let scene = run.scene();
            assert_eq!(scene.view, first.view, "step {step}");
            // The complex plane beside the bands while the bins are summed, then neither panel.
            let summing = step < 2 + 3 * input.samples.0.len();
            assert_eq!(scene.panels.len(), usize::from(summing), "step {step}");
            for (panel, first_panel) in scene.panels.iter().zip(&first.panels) {
                let (stepwise_core::Panel::Scene(a), stepwise_core::Panel::Scene(b)) =
                    (panel, first_panel)
                else {
                    panic!("scene panels");
                };
                assert_eq!(a.view, b.view, "step {step}");
            }
        }
    }
}

#[test]
fn bad_samples_are_refused_naming_the_field() {
    for (input, field) in [
        (json!({ "samples": [] }), "`samples`"),
        (json!({ "samples": vec![1; 257] }), "`samples`"),
        (json!({ "samples": [1, 2e7] }), "`samples[1]`"),
        (json!({ "samples": [1, [1, 2e7]] }), "`samples[1]`"),
        (json!({ "samples": [1, "one"] }), "`samples[1]`"),
        (
            json!({ "samples": [1, 2], "kernel": [1, 2, 3] }),
            "`kernel`",
        ),
        (json!({ "samples": [1, 2], "kernel": [] }), "`kernel`"),
        (json!({ "samples": [1], "window": 3 }), "window"),
    ] {
        let error = refusal("signal.fourier", &input);
        assert!(error.contains(field), "{input}: {error}");
    }
}

#[test]
fn finely_sampled_functions_approach_the_integral() {
    // Two unit boxes sampled every 1/8: the Riemann sums meet the tent of width 2 and height 1
    // at its samples (binary fractions, so exactly).
    let (output, _) = run(&serde_json::to_value(presets::fine_boxes()).expect("json"));
    let tent: Vec<f64> = (0..15_i32)
        .map(|j| f64::from(8 - (j - 7).abs()) / 8.0)
        .collect();
    assert_eq!(result(&output), tent);
    // e^(-t²/2) on -3 ..= 3 with itself, h(j) at x = -6 + j/8: near the middle √π e^(-x²/4);
    // everywhere the integral of the two truncated Gaussians, by Simpson's rule on 2,000
    // intervals.
    let (output, _) = run(&serde_json::to_value(presets::fine_gaussians()).expect("json"));
    let h = result(&output);
    assert_eq!(h.len(), 97);
    let truncated = |x: f64| {
        let (a, b) = ((x - 3.0).max(-3.0), (x + 3.0).min(3.0));
        let integrand = |t: f64| (-t * t / 2.0 - (x - t) * (x - t) / 2.0).exp();
        let n = 2000;
        let width = (b - a) / f64::from(n);
        (0..=n)
            .map(|i| {
                let weight = if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                weight * integrand(a + f64::from(i) * width)
            })
            .sum::<f64>()
            * width
            / 3.0
    };
    for (j, value) in h.iter().enumerate() {
        let x = -6.0 + j as f64 / 8.0;
        let expected = truncated(x);
        assert!(
            (value - expected).abs() < 2e-3,
            "x = {x}: {value} {expected}"
        );
        if x.abs() <= 1.0 {
            let closed = std::f64::consts::PI.sqrt() * (-x * x / 4.0).exp();
            assert!((value - closed).abs() < 2e-3, "x = {x}: {value} {closed}");
        }
    }
    // dx scales every sum, nothing else: the discrete result times dx.
    let mut rng = Rng(0x0dd_ba11);
    for _ in 0..50 {
        let f: Vec<f64> = (0..=rng.below(20)).map(|_| rng.quarter()).collect();
        let g: Vec<f64> = (0..=rng.below(12)).map(|_| rng.quarter()).collect();
        let (output, _) = run(&json!({ "f": f, "g": g, "dx": 0.25 }));
        let scaled: Vec<f64> = outer_sum(&f, &g).iter().map(|v| v * 0.25).collect();
        assert_eq!(result(&output), scaled);
    }
    for dx in [json!(0), json!(-0.5), json!(1.5), json!("fine")] {
        let error = refusal(
            "signal.convolution",
            &json!({ "f": [1], "g": [1], "dx": dx }),
        );
        assert!(error.contains("`dx`"), "{dx}: {error}");
    }
}
