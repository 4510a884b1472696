//! The discrete Fourier transform (script 11.1.2, (11.7)): `X(k) = Σ_n x(n) e^(-2πi k n / N)` for
//! `k = 0 .. N-1`, one bin at a time: the basis wave of frequency `k`, the products with the
//! signal, their sum. The fast Fourier transform (rustfft) computes the same spectrum for
//! comparison, and with a kernel `g` the convolution theorem (11.15) is shown: the inverse
//! transform of `X · G` is the circular convolution of `x` and `g`.
//!
//! The transform is unnormalized, as rustfft and most libraries write it; the script divides by
//! `N` in (11.7) and prints its exponent without the minus sign (see the errata).
//!
//! ```
//! use stepwise_algorithms::signal::fourier::{Complex64, dft};
//!
//! // A single spike at n = 0 has a flat spectrum.
//! let x = [Complex64::new(1.0, 0.0), Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0)];
//! assert!(dft(&x).iter().all(|bin| (bin - Complex64::new(1.0, 0.0)).norm() < 1e-12));
//! ```

#![allow(
    clippy::doc_markdown,
    reason = "the docs write the script's formulas (x(n) e^(-2πi k n / N)), which are not code"
)]

mod draw;
mod run;

use std::sync::Arc;

use rustfft::algorithm::{BluesteinsAlgorithm, Radix4};
pub use rustfft::num_complex::Complex64;
use rustfft::{Fft, FftDirection};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field, Lines, real_text};
use stepwise_core::{AlgorithmSpec, Edit, InputError, Listing, Meta};

use crate::trace::TraceStepper;
pub use run::{FourierState, Line, Written, run};

/// The registry entry.
pub struct Fourier;

/// The most samples a signal may have: a bin's products stay readable in a table, and the
/// stepped transform (N² products) stays small.
pub const MAX_SAMPLES: usize = 256;

/// The largest sample value in size.
pub const MAX_VALUE: f64 = 1e6;

/// One sample: a real number, or `[re, im]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Sample {
    /// A real sample, written as a number.
    Real(f64),
    /// A complex sample, written `[re, im]`.
    Complex([f64; 2]),
}

impl Sample {
    /// The sample as a complex number.
    pub fn value(self) -> Complex64 {
        match self {
            Self::Real(re) => Complex64::new(re, 0.0),
            Self::Complex([re, im]) => Complex64::new(re, im),
        }
    }
}

/// A sample is read by hand rather than as an untagged enum, whose error ("did not match any
/// variant") would not say what to write.
impl<'de> Deserialize<'de> for Sample {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct SampleVisitor;

        impl<'de> serde::de::Visitor<'de> for SampleVisitor {
            type Value = Sample;

            fn expecting(&self, formatter: &mut std::fmt::Formatter) -> std::fmt::Result {
                formatter.write_str("a number, or a complex number written [re, im]")
            }

            fn visit_f64<E: serde::de::Error>(self, value: f64) -> Result<Sample, E> {
                Ok(Sample::Real(value))
            }

            #[allow(
                clippy::cast_precision_loss,
                reason = "a sample is a float; integers beyond 2^53 are refused as too large anyway"
            )]
            fn visit_i64<E: serde::de::Error>(self, value: i64) -> Result<Sample, E> {
                Ok(Sample::Real(value as f64))
            }

            #[allow(
                clippy::cast_precision_loss,
                reason = "a sample is a float; integers beyond 2^53 are refused as too large anyway"
            )]
            fn visit_u64<E: serde::de::Error>(self, value: u64) -> Result<Sample, E> {
                Ok(Sample::Real(value as f64))
            }

            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                mut seq: A,
            ) -> Result<Sample, A::Error> {
                let pair = "a complex number written [re, im]: two numbers";
                let re: f64 = seq
                    .next_element()?
                    .ok_or_else(|| serde::de::Error::invalid_length(0, &pair))?;
                let im: f64 = seq
                    .next_element()?
                    .ok_or_else(|| serde::de::Error::invalid_length(1, &pair))?;
                if seq.next_element::<serde::de::IgnoredAny>()?.is_some() {
                    return Err(serde::de::Error::invalid_length(3, &pair));
                }
                Ok(Sample::Complex([re, im]))
            }
        }

        deserializer.deserialize_any(SampleVisitor)
    }
}

/// A sampled signal, sample 0 first; in JSON an array of numbers and `[re, im]` pairs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(transparent)]
pub struct Samples(pub Vec<Sample>);

impl Samples {
    /// The samples as complex numbers.
    pub fn values(&self) -> Vec<Complex64> {
        self.0.iter().map(|s| s.value()).collect()
    }

    /// Real samples.
    pub fn real(values: impl IntoIterator<Item = f64>) -> Self {
        Self(values.into_iter().map(Sample::Real).collect())
    }
}

/// A complex sample as one word, `0.5-2i`, `3i`, `-i`: no spaces and no commas, which the editor
/// and share links use between samples.
fn complex_word([re, im]: [f64; 2]) -> String {
    // `i`, not `1i`, for a unit imaginary part.
    let size = Some(real_text(im.abs()))
        .filter(|text| text != "1")
        .unwrap_or_default();
    let sign = if im < 0.0 { "-" } else { "+" };
    if re == 0.0 {
        format!("{}{size}i", if im < 0.0 { "-" } else { "" })
    } else {
        format!("{}{sign}{size}i", real_text(re))
    }
}

/// Reads a sample written `2`, `0.5-2i`, `3i`, `-i` or `1e-3+2e-3i`.
fn parse_sample(word: &str) -> Result<Sample, String> {
    let wrong = || format!("`{word}` is not a number (a complex one is written like 0.5-2i)");
    let number = |text: &str| text.parse::<f64>().map_err(|_| wrong());
    let Some(body) = word.strip_suffix('i') else {
        return number(word).map(Sample::Real);
    };
    // The imaginary part starts at the last sign that is not the number's first character or
    // an exponent's.
    let bytes = body.as_bytes();
    let split = (1..bytes.len())
        .rev()
        .find(|&i| matches!(bytes[i], b'+' | b'-') && !matches!(bytes[i - 1], b'e' | b'E'));
    let (re, im) = match split {
        Some(i) => (number(&body[..i])?, &body[i..]),
        None => (0.0, body),
    };
    let im = match im {
        "" | "+" => 1.0,
        "-" => -1.0,
        text => number(text)?,
    };
    Ok(Sample::Complex([re, im]))
}

impl Lines for Samples {
    fn syntax(&self) -> &'static str {
        "the samples, sample 0 first, separated by spaces; a complex one written like 0.5-2i"
    }

    fn lines(&self) -> Vec<String> {
        let words: Vec<String> = self
            .0
            .iter()
            .map(|sample| match *sample {
                Sample::Real(re) => real_text(re),
                Sample::Complex(pair) => complex_word(pair),
            })
            .collect();
        vec![words.join(" ")]
    }

    fn set_lines(&mut self, lines: &[&str]) -> Result<(), String> {
        self.0 = lines
            .iter()
            .flat_map(|line| line.split_whitespace())
            .map(parse_sample)
            .collect::<Result<_, _>>()?;
        Ok(())
    }
}

/// A signal to transform, and a kernel for the convolution theorem.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FourierInput {
    /// The signal x(0), ..., x(N-1).
    pub samples: Samples,
    /// A kernel g of at most N samples, padded with zeros to N: the run then multiplies the
    /// spectra and transforms back, giving the circular convolution of x and g.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kernel: Option<Samples>,
}

impl Edit for FourierInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.lines(
            &Field::new("samples", "x (sample 0 first)"),
            &mut self.samples,
        );
        e.option(
            &Field::new("kernel", "a kernel g (convolution theorem)"),
            &mut self.kernel,
            || Samples::real([0.25, 0.5, 0.25]),
            |e, field, kernel| e.lines(field, kernel),
        );
    }
}

fn check_samples(name: &str, samples: &[Sample], most: usize) -> Result<(), InputError> {
    if samples.is_empty() {
        return Err(InputError::field(name, "has no samples: give at least one"));
    }
    if samples.len() > most {
        return Err(InputError::field(
            name,
            format!("{} samples is more than the {most} allowed", samples.len()),
        ));
    }
    for (i, sample) in samples.iter().enumerate() {
        let value = sample.value();
        for part in [value.re, value.im] {
            if !part.is_finite() {
                return Err(InputError::field(
                    format!("{name}[{i}]"),
                    "must be a finite number",
                ));
            }
            if part.abs() > MAX_VALUE {
                return Err(InputError::field(
                    format!("{name}[{i}]"),
                    format!("{part} is larger than {MAX_VALUE} in size"),
                ));
            }
        }
    }
    Ok(())
}

impl FourierInput {
    /// Checks that the signal has 1 to [`MAX_SAMPLES`] finite samples at most [`MAX_VALUE`] in
    /// size, and the kernel, if any, 1 to N of them.
    pub fn validated(&self) -> Result<(), InputError> {
        check_samples("samples", &self.samples.0, MAX_SAMPLES)?;
        if let Some(kernel) = &self.kernel {
            check_samples("kernel", &kernel.0, self.samples.0.len()).map_err(|error| {
                if kernel.0.len() > self.samples.0.len() {
                    InputError::field(
                        "kernel",
                        format!(
                            "{} samples is more than the signal's {}: the kernel is padded to \
                             the signal's length, never cut",
                            kernel.0.len(),
                            self.samples.0.len()
                        ),
                    )
                } else {
                    error
                }
            })?;
        }
        Ok(())
    }
}

/// The unit root `e^(-2πi k n / N)`, with `k n` reduced mod N first so that large products keep
/// their precision, and exact at the quarter turns (1, -i, -1, i), where the sine and cosine of a
/// rounded angle would leave a 1e-16 that the tables and the CLI would show.
pub fn basis(k: usize, n: usize, len: usize) -> Complex64 {
    let steps = (k * n) % len;
    if (4 * steps).is_multiple_of(len) {
        return match 4 * steps / len {
            0 => Complex64::new(1.0, 0.0),
            1 => Complex64::new(0.0, -1.0),
            2 => Complex64::new(-1.0, 0.0),
            _ => Complex64::new(0.0, 1.0),
        };
    }
    Complex64::from_polar(1.0, -std::f64::consts::TAU * steps as f64 / len as f64)
}

/// The bin `X(k)` summed directly: `Σ_n x(n) e^(-2πi k n / N)`.
pub fn bin(x: &[Complex64], k: usize) -> Complex64 {
    x.iter()
        .enumerate()
        .map(|(n, value)| value * basis(k, n, x.len()))
        .sum()
}

/// The whole spectrum by direct sums, N² products (what the stepper walks).
pub fn dft(x: &[Complex64]) -> Vec<Complex64> {
    (0..x.len()).map(|k| bin(x, k)).collect()
}

/// A fast transform of `len` samples: rustfft's radix-4 for a power of two, otherwise
/// Bluestein's algorithm over a radix-4 transform of at least 2N - 1. Built by hand rather than by
/// rustfft's planner, which links a butterfly for every small prime and the mixed-radix
/// algorithms: 150 KB more web module for the few hundred samples a lecture transforms.
fn plan(len: usize, direction: FftDirection) -> Arc<dyn Fft<f64>> {
    if len.is_power_of_two() {
        Arc::new(Radix4::new(len, direction))
    } else {
        let inner = (2 * len - 1).next_power_of_two();
        Arc::new(BluesteinsAlgorithm::new(
            len,
            Arc::new(Radix4::new(inner, direction)),
        ))
    }
}

/// The spectrum by the fast Fourier transform (rustfft), unnormalized like [`dft`].
pub fn fft(x: &[Complex64]) -> Vec<Complex64> {
    let mut buffer = x.to_vec();
    if !buffer.is_empty() {
        plan(buffer.len(), FftDirection::Forward).process(&mut buffer);
    }
    buffer
}

/// The inverse transform by the FFT, divided by N: `x(n) = 1/N Σ_k X(k) e^(+2πi k n / N)`.
pub fn inverse_fft(spectrum: &[Complex64]) -> Vec<Complex64> {
    let mut buffer = spectrum.to_vec();
    if !buffer.is_empty() {
        plan(buffer.len(), FftDirection::Inverse).process(&mut buffer);
    }
    let scale = 1.0 / buffer.len().max(1) as f64;
    buffer.iter().map(|v| v * scale).collect()
}

/// The circular convolution `Σ_m x(m) g((n - m) mod N)` of `x` with `g` padded to N, summed
/// directly.
pub fn circular_convolution(x: &[Complex64], g: &[Complex64]) -> Vec<Complex64> {
    let len = x.len();
    (0..len)
        .map(|n| {
            x.iter()
                .enumerate()
                .filter_map(|(m, value)| g.get((n + len - m) % len).map(|k| value * k))
                .sum()
        })
        .collect()
}

fn pairs(values: impl Iterator<Item = Complex64>) -> Vec<[f64; 2]> {
    values.map(|v| [v.re, v.im]).collect()
}

impl AlgorithmSpec for Fourier {
    type Input = FourierInput;
    type Stepper = TraceStepper<FourierState>;

    const META: Meta = Meta {
        id: "signal.fourier",
        title: "Discrete Fourier transform",
        section: "11.1.2",
        chapter: crate::chapters::ANTIALIASING,
    };

    fn example_input() -> FourierInput {
        presets::box_sinc()
    }

    fn presets() -> Vec<(&'static str, FourierInput)> {
        vec![
            ("box ↔ sinc", presets::box_sinc()),
            ("tent ↔ sinc²", presets::tent_sinc2()),
            ("Gaussian ↔ Gaussian", presets::gaussian()),
            ("a cosine: two spikes", presets::cosine()),
            ("e^(2πi 5n/N): one spike", presets::complex_wave()),
            ("a spike: a flat spectrum", presets::spike()),
            (
                "convolution theorem: box * box by X · G",
                presets::convolution_theorem(),
            ),
        ]
    }

    fn listing(_input: &FourierInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &FourierInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(_input: &FourierInput, items: &[Written]) -> Value {
        let bins = items.iter().filter_map(|item| match item {
            Written::Bin(_, value) => Some(*value),
            Written::Convolved(..) => None,
        });
        let mut output = json!({ "spectrum": pairs(bins) });
        let convolved: Vec<Complex64> = items
            .iter()
            .filter_map(|item| match item {
                Written::Convolved(_, value) => Some(*value),
                Written::Bin(..) => None,
            })
            .collect();
        if !convolved.is_empty() {
            output["convolution"] = json!(pairs(convolved.into_iter()));
        }
        output
    }
}

/// The presets: the script's Fourier pairs (11.1.2, Fig. 11.8) on 32 samples, and the
/// convolution theorem (11.15).
pub mod presets {
    use super::{FourierInput, Sample, Samples};

    /// The presets' length: 32 bins, 96 steps of the stepped transform.
    const N: usize = 32;

    fn input(samples: Samples) -> FourierInput {
        FourierInput {
            samples,
            kernel: None,
        }
    }

    fn round(value: f64) -> f64 {
        (value * 1e4).round() / 1e4
    }

    /// Sample n's distance from the middle, n - N/2.
    fn centred(n: usize) -> f64 {
        n as f64 - (N / 2) as f64
    }

    /// A box of 7 samples in the middle: its spectrum's magnitude is the periodic sinc
    /// |sin(7πk/N) / sin(πk/N)|.
    pub fn box_sinc() -> FourierInput {
        input(Samples::real(
            (0..N).map(|n| if centred(n).abs() < 4.0 { 1.0 } else { 0.0 }),
        ))
    }

    /// A tent of half-width 4 in the middle (box * box): the spectrum is the box's squared.
    pub fn tent_sinc2() -> FourierInput {
        input(Samples::real(
            (0..N).map(|n| (1.0 - centred(n).abs() / 4.0).max(0.0)),
        ))
    }

    /// A Gaussian of σ = 2 samples: the spectrum is a Gaussian of σ = N / (2π · 2) ≈ 2.55 bins.
    pub fn gaussian() -> FourierInput {
        input(Samples::real((0..N).map(|n| {
            let x = centred(n);
            round((-x * x / 8.0).exp())
        })))
    }

    /// cos(2π · 3n / N): the spikes at k = 3 and k = N - 3, each N/2 high.
    pub fn cosine() -> FourierInput {
        input(Samples::real((0..N).map(|n| {
            round((std::f64::consts::TAU * 3.0 * n as f64 / N as f64).cos())
        })))
    }

    /// e^(2πi · 5n / N), a complex wave: a single spike at k = 5, N high.
    pub fn complex_wave() -> FourierInput {
        input(Samples(
            (0..N)
                .map(|n| {
                    let angle = std::f64::consts::TAU * 5.0 * n as f64 / N as f64;
                    Sample::Complex([round(angle.cos()), round(angle.sin())])
                })
                .collect(),
        ))
    }

    /// One spike at n = 0 on 16 samples: every bin is 1.
    pub fn spike() -> FourierInput {
        input(Samples::real(
            (0..16).map(|n| if n == 0 { 1.0 } else { 0.0 }),
        ))
    }

    /// A box of 4 at the start of 16 samples and a box kernel of 4: the product of the spectra
    /// transforms back to the tent box * box.
    pub fn convolution_theorem() -> FourierInput {
        FourierInput {
            samples: Samples::real((0..16).map(|n| if n < 4 { 1.0 } else { 0.0 })),
            kernel: Some(Samples::real([1.0; 4])),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{Sample, Samples, complex_word, parse_sample};
    use stepwise_core::edit::Lines;

    #[test]
    fn complex_words_read_back_as_written() {
        for (word, sample) in [
            ("2", Sample::Real(2.0)),
            ("-1.5", Sample::Real(-1.5)),
            ("0.5-2i", Sample::Complex([0.5, -2.0])),
            ("3i", Sample::Complex([0.0, 3.0])),
            ("-i", Sample::Complex([0.0, -1.0])),
            ("i", Sample::Complex([0.0, 1.0])),
            ("1+i", Sample::Complex([1.0, 1.0])),
            ("1e-3+2e-3i", Sample::Complex([1e-3, 2e-3])),
            ("-2-1e-5i", Sample::Complex([-2.0, -1e-5])),
        ] {
            assert_eq!(parse_sample(word), Ok(sample), "{word}");
        }
        for pair in [
            [0.5, -2.0],
            [0.0, 1.0],
            [0.0, -3.0],
            [-1.0, 1.0],
            [2.0, 0.25],
        ] {
            assert_eq!(
                parse_sample(&complex_word(pair)),
                Ok(Sample::Complex(pair)),
                "{pair:?}"
            );
        }
        for word in ["x", "1+", "2ii", "1,2", "--1i"] {
            assert!(parse_sample(word).is_err(), "{word}");
        }
        let mut samples = Samples::default();
        assert!(samples.set_lines(&["1 0.5-2i", "3i"]).is_ok());
        assert_eq!(samples.lines(), ["1 0.5-2i 3i"]);
    }
}
