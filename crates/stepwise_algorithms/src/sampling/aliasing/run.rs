//! The 1D run: the listing, the state after each step, the narration and the two plots (the
//! signal with its samples and reconstruction; the spectrum with its copies and the filter).

use std::rc::Rc;

use stepwise_core::{Milestone, Panel, Plot, Role, Scene, Series, StepInfo, VarValue};

use super::{AliasingInput, View, WINDOW, alias_of, middle_error, moire, reconstructed};
use crate::color::num;
use crate::trace::{Recorder, Snapshot, TraceStepper};

stepwise_core::listing! {
    /// The lines of sampling and reconstruction.
    pub enum Line {
        /// The signal and its highest frequency.
        Start => "s(x) = Σ cos(2π f x) / K;   W = max f;   sample every Δx = 1/rate, Nyquist: rate ≥ 2W   -- (11.18), (11.19)",
        /// A sample.
        Sample => "for n = 0, 1, ...:   s_n = s(n Δx)   -- s times the impulse comb (11.17)",
        /// The spectrum.
        Spectrum => "S(u): a pair of lines ±f for each cosine",
        /// Copies of the spectrum.
        Copies => "sampling periodizes S: copies at every multiple k · rate",
        /// Overlap.
        Overlap => "a copy inside |u| < rate/2 that is not the original: f appears as its alias",
        /// The filter.
        Filter => "reconstruction filter h, its response G(u): keep |u| < rate/2, remove the copies",
        /// A sample's kernel added.
        Add => "for each n:   r(x) += s_n h((x - n Δx) / Δx)",
        /// The result.
        Return => "return r, beside s",
    }
}

/// What is written for good: a sample, or a row of a 2D picture.
#[derive(Debug, Clone, PartialEq)]
pub enum Written {
    /// A sample `[x, s(x)]`.
    Sample([f64; 2]),
    /// A row of pixels sampled once each (grey, 0 to 1), from the bottom.
    Row(Vec<f64>),
}

/// How far a run has got.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Phase {
    /// Nothing yet.
    Start,
    /// This many samples taken.
    Sampling(usize),
    /// The spectrum with this many pairs of copies (0: the original only).
    Spectrum(usize),
    /// The aliases named.
    Overlap,
    /// The filter's response drawn.
    Filter,
    /// This many samples' kernels added.
    Adding(usize),
    /// Returned.
    Done,
    /// 2D: this many rows sampled.
    Rows(usize),
    /// 2D: the 4 x 4 average shown.
    Averaged,
    /// 2D: where aliasing starts marked.
    Marked,
}

/// Everything the run shows, computed once.
#[derive(Debug, PartialEq)]
pub struct Study {
    /// The samples `[x_n, s_n]`.
    pub samples: Vec<[f64; 2]>,
    /// 2D: the pattern sampled once per pixel, rows from the bottom.
    pub once: Vec<f64>,
    /// 2D: the pattern averaged over 4 x 4 samples per pixel.
    pub averaged: Vec<f64>,
}

/// The state after a step.
#[derive(Debug, Clone, PartialEq)]
pub struct AliasingState {
    /// The input.
    pub input: AliasingInput,
    /// The whole study.
    pub study: Rc<Study>,
    /// How far the run has got.
    pub phase: Phase,
}

impl AliasingState {
    fn taken(&self) -> usize {
        match self.phase {
            Phase::Start => 0,
            Phase::Sampling(n) => n,
            _ => self.study.samples.len(),
        }
    }

    fn added(&self) -> usize {
        match self.phase {
            Phase::Adding(n) => n,
            Phase::Done => self.study.samples.len(),
            _ => 0,
        }
    }
}

impl Snapshot for AliasingState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let text = |s: String| VarValue::Text(s);
        let input = &self.input;
        if input.view != View::Signal {
            return moire::vars(self, info);
        }
        let info = info
            .var("rate", text(num(input.rate)))
            .var("2W", text(num(2.0 * input.highest())));
        let last = match self.phase {
            Phase::Sampling(n) | Phase::Adding(n) => n.checked_sub(1),
            _ => None,
        };
        match last.and_then(|n| self.study.samples.get(n).map(|p| (n, p))) {
            Some((n, [x, s])) => info
                .var("n", text(n.to_string()))
                .var("x_n", text(num(*x)))
                .var("s_n", text(num(*s))),
            None => info.var("n", text("-".to_owned())),
        }
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        if self.input.view == View::Signal {
            draw(self)
        } else {
            moire::draw(self)
        }
    }
}

/// Points along the window for the curves.
const CURVE_POINTS: usize = 480;

fn curve(f: impl Fn(f64) -> f64) -> Vec<[f64; 2]> {
    (0..=CURVE_POINTS)
        .map(|k| {
            let x = k as f64 * WINDOW / CURVE_POINTS as f64;
            [x, f(x)]
        })
        .collect()
}

/// Lines from 0 up to each `[u, height]` and back: a comb as one polyline.
fn comb(lines: impl IntoIterator<Item = [f64; 2]>) -> Vec<[f64; 2]> {
    lines
        .into_iter()
        .flat_map(|[u, h]| [[u, 0.0], [u, h], [u, 0.0]])
        .collect()
}

fn series(name: String, points: Vec<[f64; 2]>, role: Role, dashed: bool) -> Series {
    Series {
        name,
        points,
        role,
        filled: false,
        dashed,
    }
}

/// What the samples say: every cosine at its alias.
fn aliased_signal(input: &AliasingInput, x: f64) -> f64 {
    input
        .frequencies
        .iter()
        .map(|f| (std::f64::consts::TAU * alias_of(*f, input.rate) * x).cos())
        .sum::<f64>()
        / input.frequencies.len() as f64
}

fn any_aliased(input: &AliasingInput) -> bool {
    input
        .frequencies
        .iter()
        .any(|f| (alias_of(*f, input.rate) - f).abs() > 1e-9)
}

/// The spectrum's reach either way, in cycles per unit.
fn spectrum_reach(input: &AliasingInput) -> f64 {
    (2.5 * input.rate).max(1.25 * input.highest())
}

fn draw(st: &AliasingState) -> Scene {
    let input = &st.input;
    let mut scene = Scene::default().titled("sampling and reconstruction");
    let samples = &st.study.samples;
    let mut signal = vec![series(
        "s(x)".to_owned(),
        curve(|x| input.signal(x)),
        Role::Series(0),
        false,
    )];
    signal.push(series(
        format!("samples, Δx = {}", num(1.0 / input.rate)),
        comb(samples[..st.taken()].iter().copied()),
        Role::Series(1),
        false,
    ));
    if st.phase >= Phase::Overlap && any_aliased(input) {
        signal.push(series(
            "the aliases' sum".to_owned(),
            curve(|x| aliased_signal(input, x)),
            Role::Label,
            true,
        ));
    }
    let added = st.added();
    if added > 0 {
        let done = &samples[..added];
        signal.push(series(
            format!("r(x), {} filter", input.filter.title()),
            curve(|x| reconstructed(input.filter, input.rate, done, x)),
            Role::Series(2),
            false,
        ));
        if st.phase != Phase::Done {
            let [xn, sn] = samples[added - 1];
            signal.push(series(
                "s_n h((x - x_n) / Δx)".to_owned(),
                curve(|x| sn * input.filter.weight((x - xn) * input.rate)),
                Role::Guide,
                true,
            ));
        }
    }
    scene.add_panel(Panel::Plot(Plot {
        title: format!(
            "s(x) sampled {} times per unit over [0, {}]",
            num(input.rate),
            num(WINDOW)
        ),
        x_label: "x".to_owned(),
        y_label: "s(x)".to_owned(),
        series: signal,
    }));
    if let Phase::Spectrum(copies) = st.phase {
        scene.add_panel(spectrum_plot(input, copies, false));
    } else if st.phase >= Phase::Overlap && st.phase <= Phase::Done {
        scene.add_panel(spectrum_plot(input, usize::MAX, st.phase >= Phase::Filter));
    }
    scene
}

/// The spectrum: the original lines, `copies` pairs of copies (all within reach for
/// `usize::MAX`), the band |u| < rate/2 and, with `filter`, the filter's response.
fn spectrum_plot(input: &AliasingInput, copies: usize, filter: bool) -> Panel {
    let reach = spectrum_reach(input);
    let height = 0.5 / input.frequencies.len() as f64;
    let lines = || {
        input
            .frequencies
            .iter()
            .flat_map(|f| [-f, *f])
            .collect::<Vec<f64>>()
    };
    let mut all = vec![series(
        "S(u): ±f".to_owned(),
        comb(lines().into_iter().map(|u| [u, height])),
        Role::Series(0),
        false,
    )];
    let most = ((reach + input.highest()) / input.rate).ceil() as usize;
    let mut shifted = Vec::new();
    for k in 1..=most.min(copies) {
        for sign in [-1.0, 1.0] {
            for u in lines() {
                let at = u + sign * k as f64 * input.rate;
                if at.abs() <= reach {
                    shifted.push([at, height]);
                }
            }
        }
    }
    if !shifted.is_empty() {
        all.push(series(
            format!("copies at k · {}", num(input.rate)),
            comb(shifted),
            Role::Series(1),
            false,
        ));
    }
    let half = input.rate / 2.0;
    all.push(series(
        format!("|u| < rate/2 = {}", num(half)),
        vec![[-half, 0.0], [-half, 0.6], [half, 0.6], [half, 0.0]],
        Role::Guide,
        true,
    ));
    if filter {
        let steps = 400;
        all.push(series(
            format!("G(u), {} filter", input.filter.title()),
            (0..=steps)
                .map(|k| {
                    let u = -reach + 2.0 * reach * f64::from(k) / f64::from(steps);
                    [u, input.filter.response(u, input.rate)]
                })
                .collect(),
            Role::Series(2),
            true,
        ));
    }
    Panel::Plot(Plot {
        title: "spectrum: the signal's lines and the copies sampling adds".to_owned(),
        x_label: "u (cycles per unit)".to_owned(),
        y_label: "weight".to_owned(),
        series: all,
    })
}

/// Records the run.
pub fn run(input: &AliasingInput) -> TraceStepper<AliasingState> {
    if input.view != View::Signal {
        return moire::run(input);
    }
    let samples: Vec<[f64; 2]> = input
        .sample_positions()
        .into_iter()
        .map(|x| [x, input.signal(x)])
        .collect();
    let study = Rc::new(Study {
        samples: samples.clone(),
        once: Vec::new(),
        averaged: Vec::new(),
    });
    let mut st = AliasingState {
        input: input.clone(),
        study: Rc::clone(&study),
        phase: Phase::Start,
    };
    let rate = input.rate;
    let mut rec = Recorder::new(
        format!(
            "Sampling a sum of {} cosine(s) {} times per unit, and reconstructing it with the {} \
             filter (11.2.1).",
            input.frequencies.len(),
            num(rate),
            input.filter.title()
        ),
        &st,
    );
    rec.line(Line::Start, start_text(input), &st);
    for (n, p) in samples.iter().enumerate() {
        st.phase = Phase::Sampling(n + 1);
        rec.write(
            Line::Sample,
            Milestone::Write,
            format!("s_{n} = s({}) = {}.", num(p[0]), num(p[1])),
            &st,
            vec![Written::Sample(*p)],
        );
    }
    st.phase = Phase::Spectrum(0);
    let pairs: Vec<String> = input
        .frequencies
        .iter()
        .map(|f| format!("±{}", num(*f)))
        .collect();
    rec.line(
        Line::Spectrum,
        format!(
            "Each cosine is a pair of lines of weight 1/(2K) in the spectrum: at {}.",
            pairs.join(", ")
        ),
        &st,
    );
    for k in 1..=2 {
        st.phase = Phase::Spectrum(k);
        rec.line(
            Line::Copies,
            format!(
                "Sampling every Δx multiplies by a comb, whose spectrum is a comb every {} \
                 (1/Δx): each line is copied, shifted by ±{} (k = {k}){}.",
                num(rate),
                num(k as f64 * rate),
                if k == 2 {
                    ", and so on for every k"
                } else {
                    ""
                }
            ),
            &st,
        );
    }
    st.phase = Phase::Overlap;
    rec.line(Line::Overlap, overlap_text(input), &st);
    st.phase = Phase::Filter;
    rec.line(Line::Filter, filter_text(input), &st);
    for (n, [xn, sn]) in samples.iter().enumerate() {
        st.phase = Phase::Adding(n + 1);
        rec.line(
            Line::Add,
            format!(
                "Add s_{n} = {} times h centred on x_{n} = {}.",
                num(*sn),
                num(*xn)
            ),
            &st,
        );
    }
    st.phase = Phase::Done;
    rec.line(Line::Return, return_text(input, &samples), &st);
    rec.finish()
}

fn start_text(input: &AliasingInput) -> String {
    let (w, rate) = (input.highest(), input.rate);
    let verdict = if rate > 2.0 * w {
        "above it: the samples hold the signal"
    } else if (rate - 2.0 * w).abs() < 1e-9 {
        "exactly at it: these cosines are sampled at their peaks, but a sine of the same \
         frequency would be sampled at its zeros; the theorem needs more than 2W"
    } else {
        "below it: the copies of the spectrum will overlap"
    };
    format!(
        "The highest frequency is W = {}, so the Nyquist rate is 2W = {}; sampling at {} is \
         {verdict}.",
        num(w),
        num(2.0 * w),
        num(rate)
    )
}

fn return_text(input: &AliasingInput, samples: &[[f64; 2]]) -> String {
    let error = middle_error(input, samples);
    let ending = if any_aliased(input) {
        "The samples were too few: r follows the aliases, lower frequencies that were never in s."
            .to_owned()
    } else {
        format!(
            "The copies lay apart; what is left is the {} filter's own error.",
            input.filter.title()
        )
    };
    format!(
        "Over the middle half of the window r differs from s by at most {}. {ending}",
        num(error)
    )
}

fn overlap_text(input: &AliasingInput) -> String {
    let half = input.rate / 2.0;
    let parts: Vec<String> = input
        .frequencies
        .iter()
        .map(|f| {
            let alias = alias_of(*f, input.rate);
            if (f - half).abs() < 1e-9 {
                format!("{} sits exactly at rate/2, where a copy meets it", num(*f))
            } else if (alias - f).abs() < 1e-9 {
                format!("{} stays inside |u| < {}", num(*f), num(half))
            } else {
                format!(
                    "{} lies beyond {}: a copy of it lands at {}, its alias",
                    num(*f),
                    num(half),
                    num(alias)
                )
            }
        })
        .collect();
    format!("{}.", parts.join("; "))
}

fn filter_text(input: &AliasingInput) -> String {
    let filter = input.filter;
    let rate = input.rate;
    let parts: Vec<String> = input
        .frequencies
        .iter()
        .map(|f| {
            let alias = alias_of(*f, rate);
            format!(
                "G({}) = {}, and the nearest copy at {} leaks through with G = {}",
                num(alias),
                num(filter.response(alias, rate)),
                num(rate - alias),
                num(filter.response(rate - alias, rate))
            )
        })
        .collect();
    let form = match filter {
        super::Reconstruction::Box => "sinc(u Δx)",
        super::Reconstruction::Tent => "sinc²(u Δx)",
        super::Reconstruction::Gaussian => "e^(-2π² σ² u²), σ = Δx/2",
        super::Reconstruction::Sinc => "1 for |u| < rate/2, else 0",
    };
    format!(
        "The {} filter's response is {form}: {}.",
        filter.title(),
        parts.join("; ")
    )
}
