//! The listing, the state after each line, and the recorded run with its narration: per bin the
//! basis wave, the products with the signal and their sum; then the FFT for comparison and, with
//! a kernel, the convolution theorem.

use std::rc::Rc;

use stepwise_core::{Milestone, Scene, StepInfo, Table, VarValue};

use super::{Complex64, FourierInput, basis, bin, circular_convolution, fft, inverse_fft};
use crate::color::{compact, num};
use crate::trace::{Recorder, Snapshot, TraceStepper};

stepwise_core::listing! {
    /// The lines of the stepped transform.
    pub enum Line {
        /// The spectrum's length.
        Start => "N = len(x);   X(0 .. N-1) = 0",
        /// The basis wave of bin k.
        Basis => "for k = 0 .. N-1:   w(n) = e^(-2πi k n / N)   -- k turns round the unit circle",
        /// The products with the signal.
        Product => "    p(n) = x(n) · w(n)   for n = 0 .. N-1",
        /// Their sum, (11.7) corrected.
        Sum => "    X(k) = Σ_n p(n)      -- (11.7), corrected: minus in the exponent, no 1/N",
        /// The fast transform, for comparison.
        Fft => "F = FFT(x)   -- the same N bins in N log N steps: compare with X",
        /// The kernel's spectrum.
        Kernel => "if a kernel g is given:   G = FFT(g padded with zeros to N)",
        /// The product of the spectra, (11.15).
        Multiply => "    Y(k) = X(k) · G(k)     -- (11.15): convolution becomes a product",
        /// Back to samples: the circular convolution.
        Inverse => "    y = IFFT(Y) / N = x * g   -- the circular convolution of x and g",
        /// The spectrum.
        Return => "return X",
    }
}

/// What is written for good: a bin of the spectrum, a sample of the convolution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Written {
    /// `X(k)`.
    Bin(usize, Complex64),
    /// `(x * g)(n)`, by the convolution theorem.
    Convolved(usize, Complex64),
}

/// How far the current bin has got.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// The basis wave is known.
    Basis,
    /// The products are known.
    Products,
    /// X(k) is summed.
    Summed,
}

/// Where the run is after the bins.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Stage {
    /// Computing the bins one by one.
    Bins,
    /// Compared with the FFT.
    Compared,
    /// The kernel's spectrum is known.
    Kernel,
    /// The spectra are multiplied.
    Multiplied,
    /// Transformed back.
    Inverted,
    /// The spectrum is returned.
    Returned,
}

/// The convolution theorem's values, all known before the run is recorded.
#[derive(Debug, Clone, PartialEq)]
pub struct Theorem {
    /// The kernel's own length, before padding.
    pub len: usize,
    /// g padded with zeros to N.
    pub g: Vec<Complex64>,
    /// G = FFT(g).
    pub kernel_spectrum: Vec<Complex64>,
    /// Y = X · G.
    pub product: Vec<Complex64>,
    /// IFFT(Y) / N.
    pub inverse: Vec<Complex64>,
    /// The circular convolution summed directly, for comparison.
    pub direct: Vec<Complex64>,
}

/// The values known after a line.
#[derive(Debug, Clone, PartialEq)]
pub struct FourierState {
    /// The signal.
    pub x: Rc<[Complex64]>,
    /// Its spectrum by the FFT (shown for comparison, and for the pictures' scale).
    pub fft: Rc<[Complex64]>,
    /// The convolution theorem's values, with a kernel.
    pub theorem: Option<Rc<Theorem>>,
    /// The largest partial sum of products in size over every bin: the complex plane's scale,
    /// the same for every step.
    pub reach: f64,
    /// The bin being computed, and how far.
    pub at: Option<(usize, Phase)>,
    /// X(0), X(1), ... as far as summed.
    pub spectrum: Vec<Complex64>,
    /// Where the run is.
    pub stage: Stage,
}

impl FourierState {
    /// The number of samples, N.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Whether the signal is empty (never, for a validated input).
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// The products `x(n) · w(n)` of bin `k`.
    pub fn products(&self, k: usize) -> Vec<Complex64> {
        (0..self.len())
            .map(|n| self.x[n] * basis(k, n, self.len()))
            .collect()
    }

    /// Whether the signal has an imaginary part.
    pub fn is_complex(&self) -> bool {
        self.x.iter().any(|v| v.im != 0.0)
    }

    /// The largest `|X(k) - F(k)|` over the bins summed so far.
    fn fft_difference(&self) -> f64 {
        self.spectrum
            .iter()
            .zip(self.fft.iter())
            .map(|(x, f)| (x - f).norm())
            .fold(0.0, f64::max)
    }
}

/// A complex number as the narration and the tables show it: `0.5 - 1.2071i`, `3`, `-2i`.
pub(crate) fn complex_text(value: Complex64) -> String {
    let (re, im) = (num(value.re), num(value.im.abs()));
    let im_zero = im == "0";
    let im_text = if im == "1" { String::new() } else { im };
    match (re.as_str(), im_zero) {
        (_, true) => re,
        ("0", false) if value.im < 0.0 => format!("-{im_text}i"),
        ("0", false) => format!("{im_text}i"),
        _ if value.im < 0.0 => format!("{re} - {im_text}i"),
        _ => format!("{re} + {im_text}i"),
    }
}

impl Snapshot for FourierState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let dash = || VarValue::Text("-".to_owned());
        let info = info.var("N", VarValue::Text(self.len().to_string()));
        let info = match self.at {
            Some((k, phase)) => {
                let info = info.var("k", VarValue::Text(k.to_string()));
                match phase {
                    Phase::Summed => {
                        info.var("X(k)", VarValue::Text(complex_text(self.spectrum[k])))
                    }
                    _ => info.var("X(k)", dash()),
                }
            }
            None => info.var("k", dash()).var("X(k)", dash()),
        };
        if self.stage >= Stage::Compared {
            info.var(
                "max |X(k) - F(k)|",
                VarValue::Text(compact(self.fft_difference())),
            )
        } else {
            info
        }
    }

    fn tables(&self) -> Vec<Table> {
        let mut tables = Vec::new();
        if let Some((k, phase)) = self.at {
            tables.push(products_table(self, k, phase));
        }
        if let Some(theorem) = &self.theorem
            && self.stage >= Stage::Kernel
        {
            tables.extend(theorem_tables(theorem, &self.spectrum, self.stage));
        } else if !self.spectrum.is_empty() {
            tables.push(spectrum_table(self));
        }
        tables
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        super::draw::draw(self)
    }
}

/// n, x(n), w(n) and, once multiplied, p(n) and their sum.
fn products_table(st: &FourierState, k: usize, phase: Phase) -> Table {
    let len = st.len();
    let products = st.products(k);
    let mut rows: Vec<Vec<String>> = (0..len)
        .map(|n| {
            let mut row = vec![
                n.to_string(),
                complex_text(st.x[n]),
                complex_text(basis(k, n, len)),
            ];
            if phase != Phase::Basis {
                row.push(complex_text(products[n]));
            }
            row
        })
        .collect();
    if phase == Phase::Summed {
        rows.push(vec![
            "Σ".to_owned(),
            String::new(),
            String::new(),
            complex_text(st.spectrum[k]),
        ]);
    }
    let columns = if phase == Phase::Basis {
        vec!["n", "x(n)", "w(n)"]
    } else {
        vec!["n", "x(n)", "w(n)", "p(n) = x(n) w(n)"]
    };
    Table {
        title: format!("bin k = {k}"),
        columns,
        rows,
        highlight: None,
    }
}

/// k, X(k), |X(k)| so far; from the comparison on, the FFT's F(k) beside them.
fn spectrum_table(st: &FourierState) -> Table {
    let compared = st.stage >= Stage::Compared;
    let rows = st
        .spectrum
        .iter()
        .enumerate()
        .map(|(k, value)| {
            let mut row = vec![k.to_string(), complex_text(*value), num(value.norm())];
            if compared {
                row.push(complex_text(st.fft[k]));
            }
            row
        })
        .collect();
    Table {
        title: if compared {
            "X by direct sums, F by the FFT".to_owned()
        } else {
            "X so far".to_owned()
        },
        columns: if compared {
            vec!["k", "X(k)", "|X(k)|", "F(k)"]
        } else {
            vec!["k", "X(k)", "|X(k)|"]
        },
        rows,
        highlight: st.at.map(|(k, _)| k),
    }
}

/// The spectra X, G and Y per bin; once transformed back, y beside the direct convolution.
fn theorem_tables(theorem: &Theorem, spectrum: &[Complex64], stage: Stage) -> Vec<Table> {
    let multiplied = stage >= Stage::Multiplied;
    let mut tables = vec![Table {
        title: "the spectra".to_owned(),
        columns: if multiplied {
            vec!["k", "X(k)", "G(k)", "Y(k) = X(k) G(k)"]
        } else {
            vec!["k", "X(k)", "G(k)"]
        },
        rows: (0..spectrum.len())
            .map(|k| {
                let mut row = vec![
                    k.to_string(),
                    complex_text(spectrum[k]),
                    complex_text(theorem.kernel_spectrum[k]),
                ];
                if multiplied {
                    row.push(complex_text(theorem.product[k]));
                }
                row
            })
            .collect(),
        highlight: None,
    }];
    if stage >= Stage::Inverted {
        tables.push(Table {
            title: "back to samples".to_owned(),
            columns: vec!["n", "IFFT(Y)(n) / N", "(x * g)(n) summed"],
            rows: (0..spectrum.len())
                .map(|n| {
                    vec![
                        n.to_string(),
                        complex_text(theorem.inverse[n]),
                        complex_text(theorem.direct[n]),
                    ]
                })
                .collect(),
            highlight: None,
        });
    }
    tables
}

/// The convolution theorem's values for signal `x` (spectrum `spectrum`) and kernel `kernel`.
fn theorem(x: &[Complex64], spectrum: &[Complex64], kernel: &[Complex64]) -> Theorem {
    let mut g = kernel.to_vec();
    g.resize(x.len(), Complex64::new(0.0, 0.0));
    let kernel_spectrum = fft(&g);
    let product: Vec<Complex64> = spectrum
        .iter()
        .zip(&kernel_spectrum)
        .map(|(a, b)| a * b)
        .collect();
    Theorem {
        len: kernel.len(),
        inverse: inverse_fft(&product),
        direct: circular_convolution(x, &g),
        g,
        kernel_spectrum,
        product,
    }
}

/// The largest partial sum `|Σ_{m <= n} p(m)|` over every bin (at least 1).
fn reach(x: &[Complex64]) -> f64 {
    let len = x.len();
    let mut reach = 1.0_f64;
    for k in 0..len {
        let mut sum = Complex64::new(0.0, 0.0);
        for (n, value) in x.iter().enumerate() {
            sum += value * basis(k, n, len);
            reach = reach.max(sum.norm());
        }
    }
    reach
}

/// The frequency the basis wave of bin `k` stands for: `k` up to N/2, `k - N` above (the same
/// samples turning the other way).
pub fn signed_frequency(k: usize, len: usize) -> i64 {
    let (k, len) = (k as i64, len as i64);
    if 2 * k > len { k - len } else { k }
}

/// What the basis wave of bin `k` does, for the narration.
fn basis_text(k: usize, len: usize) -> String {
    let head = format!("k = {k}: w(n) = e^(-2πi·{k}n/{len})");
    if k == 0 {
        return format!(
            "{head} = 1 for every n, so X(0) is the plain sum of the samples: the mean times N \
             (the DC term)."
        );
    }
    if 2 * k == len {
        return format!(
            "{head} = (-1)^n: half a turn per sample, the highest frequency {len} samples can \
             hold (the Nyquist frequency)."
        );
    }
    let frequency = signed_frequency(k, len);
    if frequency < 0 {
        format!(
            "{head} turns {k}/{len} of a turn clockwise per sample, which on samples is the same \
             as {}/{len} anticlockwise: bin {k} is the frequency {frequency}. The bins above N/2 \
             are the negative frequencies.",
            -frequency
        )
    } else {
        format!(
            "{head} turns {k}/{len} of a turn clockwise per sample, {k} turn{} over the {len} \
             samples: cos(2π·{k}n/{len}) - i sin(2π·{k}n/{len}).",
            if k == 1 { "" } else { "s" }
        )
    }
}

/// The nonzero products of bin `k` as the narration writes them, at most six.
fn products_text(st: &FourierState, k: usize) -> String {
    let len = st.len();
    let products = st.products(k);
    let nonzero: Vec<usize> = (0..len).filter(|&n| st.x[n].norm() > 0.0).collect();
    let mut terms: Vec<String> = nonzero
        .iter()
        .take(6)
        .map(|&n| {
            format!(
                "x({n})·w({n}) = {}·({}) = {}",
                complex_text(st.x[n]),
                complex_text(basis(k, n, len)),
                complex_text(products[n])
            )
        })
        .collect();
    if nonzero.len() > 6 {
        terms.push(format!("… ({} more)", nonzero.len() - 6));
    }
    let zeros = len - nonzero.len();
    let zero_text = match zeros {
        0 => String::new(),
        1 => " One sample is 0, and so is its product.".to_owned(),
        _ => format!(" {zeros} samples are 0, and so are their products."),
    };
    format!(
        "{}.{zero_text} Drawn head to tail in the complex plane, the products walk to X({k}).",
        terms.join(", ")
    )
}

/// The sum of bin `k`, for the narration.
fn sum_text(st: &FourierState, k: usize) -> String {
    let value = st.spectrum[k];
    let size = value.norm();
    let why = if size < 1e-9 * st.reach {
        " The products cancel: the signal holds none of this frequency."
    } else if size < 1e-3 * st.reach {
        // A preset's samples are rounded to four decimals, which leaves such crumbs.
        " The products all but cancel: next to nothing of this frequency (samples rounded to \
         a few decimals leave crumbs like this)."
    } else {
        ""
    };
    format!(
        "X({k}) = Σ p(n) = {}, |X({k})| = {}.{why}",
        complex_text(value),
        num(size)
    )
}

/// The comparison with the FFT, for the narration.
fn compare_text(st: &FourierState) -> String {
    let len = st.len();
    let log = (len as f64).log2().ceil().max(1.0);
    let difference = st.fft_difference();
    let agreement = if difference == 0.0 {
        "they agree to the last bit".to_owned()
    } else {
        format!(
            "they differ by at most {}, rounding only",
            compact(difference)
        )
    };
    format!(
        "The fast Fourier transform (rustfft) gives the same {len} bins in about N log2(N) = {} \
         operations instead of the N² = {} products just walked: {agreement}.",
        num((len as f64 * log).round()),
        len * len,
    )
}

/// Records the transform: three lines per bin, the comparison, the theorem with a kernel.
pub fn run(input: &FourierInput) -> TraceStepper<FourierState> {
    let x = input.samples.values();
    let len = x.len();
    let spectrum_fft = fft(&x);
    let kernel = input.kernel.as_ref().map(super::Samples::values);
    let mut st = FourierState {
        theorem: kernel
            .as_ref()
            .map(|g| Rc::new(theorem(&x, &spectrum_fft, g))),
        reach: reach(&x),
        fft: spectrum_fft.into(),
        x: x.into(),
        at: None,
        spectrum: Vec::with_capacity(len),
        stage: Stage::Bins,
    };
    let mut rec = Recorder::new(
        format!(
            "x has {len} samples. Its spectrum has as many bins: X(k) measures how much of the \
             wave that turns k times over the N samples the signal holds. The dots in the \
             |X(k)| band are the FFT's answer, for comparison.",
        ),
        &st,
    );
    rec.line(
        Line::Start,
        format!(
            "N = {len}: bins X(0) to X({}), each a sum of {len} products.",
            len - 1
        ),
        &st,
    );
    for k in 0..len {
        st.at = Some((k, Phase::Basis));
        rec.line(Line::Basis, basis_text(k, len), &st);
        st.at = Some((k, Phase::Products));
        rec.line(Line::Product, products_text(&st, k), &st);
        let value = bin(&st.x, k);
        st.spectrum.push(value);
        st.at = Some((k, Phase::Summed));
        rec.write(
            Line::Sum,
            Milestone::Write,
            sum_text(&st, k),
            &st,
            vec![Written::Bin(k, value)],
        );
    }
    st.at = None;
    st.stage = Stage::Compared;
    rec.line(Line::Fft, compare_text(&st), &st);
    if let Some(theorem) = st.theorem.clone() {
        record_theorem(&mut rec, &mut st, &theorem);
    }
    st.stage = Stage::Returned;
    rec.line(Line::Return, return_text(&st), &st);
    rec.finish()
}

/// The convolution theorem's three lines.
fn record_theorem(rec: &mut Recorder<FourierState>, st: &mut FourierState, theorem: &Theorem) {
    let len = st.len();
    st.stage = Stage::Kernel;
    rec.line(
        Line::Kernel,
        format!(
            "g has {} sample{}; padded with {} zeros to N = {len} it has a spectrum of N bins \
             too, G = FFT(g).",
            theorem.len,
            if theorem.len == 1 { "" } else { "s" },
            len - theorem.len
        ),
        st,
    );
    st.stage = Stage::Multiplied;
    rec.line(
        Line::Multiply,
        "Y(k) = X(k) · G(k), bin by bin: where either spectrum is small, so is the product. \
         Multiplying spectra is convolving signals (11.15), N products instead of N²."
            .to_owned(),
        st,
    );
    st.stage = Stage::Inverted;
    let difference = theorem
        .inverse
        .iter()
        .zip(&theorem.direct)
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max);
    let wrap = if theorem.len > 1 {
        format!(
            " It is circular: the last {} samples of x wrap round onto the first ones; pad x \
             with that many zeros to get the ordinary convolution.",
            theorem.len - 1
        )
    } else {
        String::new()
    };
    rec.write(
        Line::Inverse,
        Milestone::Write,
        format!(
            "The inverse transform of Y, divided by N, is the circular convolution x * g: it \
             differs from the convolution summed directly by at most {}.{wrap}",
            compact(difference)
        ),
        st,
        theorem
            .inverse
            .iter()
            .enumerate()
            .map(|(n, value)| Written::Convolved(n, *value))
            .collect(),
    );
}

/// The returned spectrum, for the narration.
fn return_text(st: &FourierState) -> String {
    let (peak, value) =
        st.spectrum
            .iter()
            .enumerate()
            .fold((0, 0.0_f64), |(best, size), (k, v)| {
                if v.norm() > size + 1e-12 {
                    (k, v.norm())
                } else {
                    (best, size)
                }
            });
    let symmetry = if st.is_complex() {
        " The signal is complex, so the spectrum need not be symmetric."
    } else {
        " The signal is real, so X(N - k) is the conjugate of X(k): the spectrum is mirrored \
         about N/2."
    };
    // Parseval (11.13) in the discrete form of an unnormalized transform.
    let energy: f64 = st.x.iter().map(Complex64::norm_sqr).sum();
    let spectral: f64 = st.spectrum.iter().map(Complex64::norm_sqr).sum::<f64>() / st.len() as f64;
    format!(
        "X is returned. Its largest bin is X({peak}), |X({peak})| = {}.{symmetry} The energy is \
         the same in both domains (Parseval, (11.13) corrected): Σ |x(n)|² = {} and \
         (1/N) Σ |X(k)|² = {}.",
        num(value),
        num(energy),
        num(spectral)
    )
}
