//! The listing, the state after each step (how far the run has got over an analysis made once),
//! the narration and the pictures: the three patterns side by side, their periodograms, the
//! radial averages and the 1D spectra against their closed forms.

use std::rc::Rc;

use glam::DVec2;
use stepwise_core::{
    Anchor, Milestone, Panel, Plot, Role, Scene, Series, Shape, StepInfo, VarValue, WorldRect,
};

use super::{Pattern, Process, StochasticInput, expected_spectrum, measured_spectrum, pattern};
use crate::color::num;
use crate::sampling::jitter::expected_periodogram;
use crate::sampling::periodogram::{image, radial_average};
use crate::sampling::poisson_disk::{Analysis, analyse};
use crate::trace::{Recorder, Snapshot, TraceStepper};

stepwise_core::listing! {
    /// The lines of the comparison.
    pub enum Line {
        /// The domain.
        Start => "domain: cells x cells units, about one sample per unit square in each pattern",
        /// The uniform pattern.
        Uniform => "uniform: every x_k uniform in the domain, independently   -- Poisson sampling (11.31)-(11.32)",
        /// The jittered pattern.
        Jitter => "jittered: each cell's centre + α (u - 1/2, v - 1/2), u, v uniform   -- (11.39)",
        /// The Poisson-disk pattern.
        PoissonDisk => "Poisson disk: Bridson's algorithm, no two samples closer than r",
        /// A pattern analysed.
        Analyse => "    each: P(k) = |Σ_j exp(-2πi k·x_j)|² / n, its radial average; Delaunay triangulation, Voronoi cells",
        /// A 1D process measured; (11.37) and (11.38) corrected.
        Process => "1D, β = 1: |S(f)|² / βX over realizations against (11.34), (11.43) and the FFRNS 1 / [1 + 2 (β_y/u) sin(l0 u) + 2 (β_y/u)² (1 - cos(l0 u))]   -- (11.38), corrected",
        /// The result.
        Return => "return the three patterns: spikes (aliasing) or noise, and where the noise lies",
    }
}

/// What is written for good: a pattern's samples.
#[derive(Debug, Clone, PartialEq)]
pub enum Written {
    /// The samples of one pattern.
    Pattern {
        /// Which.
        pattern: Pattern,
        /// Its samples.
        points: Vec<[f64; 2]>,
    },
}

/// Everything the run shows, computed once.
#[derive(Debug, PartialEq)]
pub struct Study {
    /// Each pattern's samples and analysis, in [`Pattern::ALL`]'s order.
    pub patterns: Vec<(Vec<[f64; 2]>, Analysis)>,
    /// The jittered pattern's expected radial average, `1 - |γ|²`.
    pub jitter_expected: Vec<[f64; 2]>,
    /// Each 1D process's measured spectrum, in [`Process::ALL`]'s order.
    pub spectra: Vec<Vec<[f64; 2]>>,
}

/// The state after a step.
#[derive(Debug, Clone, PartialEq)]
pub struct StochasticState {
    /// The input.
    pub input: StochasticInput,
    /// The whole study.
    pub study: Rc<Study>,
    /// Patterns generated so far.
    pub shown: usize,
    /// Patterns analysed so far.
    pub analysed: usize,
    /// 1D processes measured so far.
    pub measured: usize,
}

/// The frequencies per side of each periodogram.
pub const PERIODOGRAM_SIZE: usize = 64;

/// Mean power over the rings `1 ..= cells / 4` (the lowest frequencies, where a reconstruction
/// keeps the noise).
fn low_noise(radial: &[[f64; 2]], cells: u32) -> f64 {
    let top = f64::from(cells / 4).max(1.0);
    let low: Vec<f64> = radial
        .iter()
        .filter(|[ring, _]| *ring <= top)
        .map(|p| p[1])
        .collect();
    low.iter().sum::<f64>() / low.len().max(1) as f64
}

impl Snapshot for StochasticState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let text = |s: String| VarValue::Text(s);
        let current = self.shown.checked_sub(1).map(|i| Pattern::ALL[i]);
        let info = info.var(
            "pattern",
            text(current.map_or("-", Pattern::title).to_owned()),
        );
        let info = match self.shown.checked_sub(1) {
            Some(i) => info.var("samples", text(self.study.patterns[i].0.len().to_string())),
            None => info.var("samples", text("-".to_owned())),
        };
        match self.analysed.checked_sub(1) {
            Some(i) if self.analysed == self.shown => {
                let radial = radial_average(&self.study.patterns[i].1.power);
                info.var("low noise", text(num(low_noise(&radial, self.input.cells))))
            }
            _ => info.var("low noise", text("-".to_owned())),
        }
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        draw(self)
    }
}

/// The gap between two patterns' domains, in domain sides.
const GAP: f64 = 0.18;

fn draw(st: &StochasticState) -> Scene {
    let side = st.input.side();
    let pitch = side * (1.0 + GAP);
    let mut scene = Scene::new(WorldRect::from_corners(
        DVec2::new(-side * 0.05, -side * 0.08),
        DVec2::new(pitch * 2.0 + side * 1.05, side * 1.2),
    ))
    .titled("uniform random, jittered and Poisson-disk samples");
    for (index, kind) in Pattern::ALL.into_iter().enumerate() {
        let offset = DVec2::new(pitch * index as f64, 0.0);
        scene.push(Shape::Polyline {
            points: [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]]
                .map(|[x, y]| offset + DVec2::new(x, y) * side)
                .to_vec(),
            role: Role::Label,
            dashed: false,
        });
        scene.text(
            offset + DVec2::new(side / 2.0, side * 1.08),
            kind.title(),
            Anchor::Center,
            Role::Label,
        );
        if index >= st.shown {
            continue;
        }
        let (points, analysis) = &st.study.patterns[index];
        if index < st.analysed {
            // The triangulation only while its pattern is the one just analysed: three of them
            // with the three Voronoi diagrams are over 4,000 segments, more than a frame's budget
            // of drawing (the frame benchmark measured 3.7-4.7 ms for them).
            if index + 1 == st.analysed && st.measured == 0 {
                // Solid and faint rather than dashed: dashes split every edge into pieces.
                for [a, b] in &analysis.delaunay {
                    scene.segment(*a + offset, *b + offset, Role::Grid);
                }
            }
            for [a, b] in &analysis.voronoi {
                scene.segment(*a + offset, *b + offset, Role::Series(1));
            }
        }
        let current = index + 1 == st.shown && st.measured == 0;
        for p in points {
            scene.push(Shape::Point {
                at: DVec2::new(p[0], p[1]) + offset,
                label: None,
                role: if current { Role::Current } else { Role::Set },
            });
        }
    }
    if st.analysed > 0 {
        periodogram_panel(&mut scene, st);
        radial_panel(&mut scene, st);
    }
    if st.measured > 0 {
        spectra_panel(&mut scene, st);
    }
    scene
}

/// The periodograms of the patterns analysed so far, side by side.
fn periodogram_panel(scene: &mut Scene, st: &StochasticState) {
    let size = PERIODOGRAM_SIZE as f64;
    let pitch = size * (1.0 + GAP);
    let mut panel = Scene::new(WorldRect::from_corners(
        DVec2::new(-1.5, -1.5),
        DVec2::new(pitch * 2.0 + size + 1.0, size * 1.15),
    ))
    .titled("periodograms, DC at the centre");
    for (index, kind) in Pattern::ALL.into_iter().enumerate().take(st.analysed) {
        let origin = DVec2::new(pitch * index as f64, 0.0);
        panel.push(Shape::Image(image(
            &st.study.patterns[index].1.power,
            origin,
        )));
        panel.text(
            origin + DVec2::new(size / 2.0, size * 1.07),
            kind.title(),
            Anchor::Center,
            Role::Label,
        );
    }
    scene.add_panel(Panel::Scene(Box::new(panel)));
}

/// The radial averages against what theory expects.
fn radial_panel(scene: &mut Scene, st: &StochasticState) {
    let edge = (PERIODOGRAM_SIZE / 2) as f64;
    let mut series = vec![Series {
        name: "uniform: 1 (11.33)".to_owned(),
        points: vec![[1.0, 1.0], [edge, 1.0]],
        role: Role::Guide,
        filled: false,
        dashed: true,
    }];
    if st.analysed >= 2 {
        series.push(Series {
            name: if st.input.alpha < 1.0 {
                "jitter: 1 - |γ|², spikes n |γ|² (11.43)".to_owned()
            } else {
                "jitter: 1 - |γ|² (11.43)".to_owned()
            },
            points: st.study.jitter_expected.clone(),
            role: Role::Series(1),
            filled: false,
            dashed: true,
        });
    }
    for (index, kind) in Pattern::ALL.into_iter().enumerate().take(st.analysed) {
        series.push(Series {
            name: format!("{} (measured)", kind.title()),
            points: radial_average(&st.study.patterns[index].1.power),
            role: Role::Series(index as u8),
            filled: false,
            dashed: false,
        });
    }
    scene.add_panel(Panel::Plot(Plot {
        title: format!(
            "radial averages; the grid's frequency is {} cycles per side",
            st.input.cells
        ),
        x_label: "|k| (cycles per side)".to_owned(),
        y_label: "mean power".to_owned(),
        series,
    }));
}

/// The highest power drawn in the 1D plot: a jitter with α < 1 has spikes of about K |γ|² at
/// whole frequencies, which would flatten every other curve.
const SPECTRUM_CEILING: f64 = 3.0;

/// The 1D spectra measured so far against their closed forms.
fn spectra_panel(scene: &mut Scene, st: &StochasticState) {
    let names = [
        "Poisson: 1 (11.34)",
        "minimum distance: FFRNS (11.38, corrected)",
        "jitter: 1 - sinc²(α f) (11.43)",
    ];
    let mut series = Vec::new();
    for (index, kind) in Process::ALL.into_iter().enumerate().take(st.measured) {
        let measured = &st.study.spectra[index];
        let cut = measured.iter().any(|p| p[1] > SPECTRUM_CEILING);
        series.push(Series {
            name: format!(
                "{} measured{}",
                ["Poisson", "minimum distance", "jitter"][index],
                if cut { " (spikes cut at 3)" } else { "" }
            ),
            points: measured
                .iter()
                .map(|&[f, p]| [f, p.min(SPECTRUM_CEILING)])
                .collect(),
            role: Role::Series(index as u8),
            filled: false,
            dashed: false,
        });
        // The closed form on a grid four times finer: the nearly regular processes peak more
        // sharply than the measured frequencies resolve.
        let last = measured.last().map_or(0.0, |p| p[0]);
        let fine = (1..=measured.len() * 4).map(|m| m as f64 * last / (measured.len() * 4) as f64);
        let expected: Vec<[f64; 2]> = fine
            .map(|f| [f, expected_spectrum(kind, &st.input, f)])
            .collect();
        let cut = expected.iter().any(|p| p[1] > SPECTRUM_CEILING);
        series.push(Series {
            name: format!("{}{}", names[index], if cut { " (cut at 3)" } else { "" }),
            points: expected
                .into_iter()
                .map(|[f, p]| [f, p.min(SPECTRUM_CEILING)])
                .collect(),
            role: Role::Series(index as u8),
            filled: false,
            dashed: true,
        });
    }
    scene.add_panel(Panel::Plot(Plot {
        title: format!(
            "1D noise spectra over β, l0 β = {}, α = {}",
            num(st.input.gap_share),
            num(st.input.alpha)
        ),
        x_label: "f (cycles per mean gap)".to_owned(),
        y_label: "|S(f)|² / βX".to_owned(),
        series,
    }));
}

/// The mean of a measured 1D spectrum over `lo ≤ f < hi` and the closed form's.
fn band_means(
    measured: &[[f64; 2]],
    kind: Process,
    input: &StochasticInput,
    lo: f64,
    hi: f64,
) -> (f64, f64) {
    let band: Vec<[f64; 2]> = measured
        .iter()
        .copied()
        .filter(|[f, _]| (lo..hi).contains(f) && (f - f.round()).abs() > 1e-9)
        .collect();
    let n = band.len().max(1) as f64;
    (
        band.iter().map(|p| p[1]).sum::<f64>() / n,
        band.iter()
            .map(|p| expected_spectrum(kind, input, p[0]))
            .sum::<f64>()
            / n,
    )
}

/// Records the run: a step per pattern, per analysis and per 1D process.
pub fn run(input: &StochasticInput) -> TraceStepper<StochasticState> {
    let patterns: Vec<(Vec<[f64; 2]>, Analysis)> = Pattern::ALL
        .into_iter()
        .map(|kind| {
            let points = pattern(input, kind);
            let analysis = analyse(&input.poisson_disk(), &points);
            (points, analysis)
        })
        .collect();
    let study = Rc::new(Study {
        patterns,
        jitter_expected: radial_average(&expected_periodogram(&input.jitter(), PERIODOGRAM_SIZE)),
        spectra: Process::ALL
            .into_iter()
            .map(|kind| measured_spectrum(kind, input))
            .collect(),
    });
    let mut st = StochasticState {
        input: input.clone(),
        study: Rc::clone(&study),
        shown: 0,
        analysed: 0,
        measured: 0,
    };
    let n = input.cells * input.cells;
    let mut rec = Recorder::new(
        format!(
            "Three ways to place about {n} samples in a {0} x {0} domain, so that a regular grid's \
             aliasing is traded for noise (11.3.5).",
            input.cells
        ),
        &st,
    );
    rec.line(
        Line::Start,
        format!(
            "The domain is {0} x {0} units; the uniform and jittered patterns have {n} samples, \
             the Poisson-disk one as many as fit at least r = {1} apart.",
            input.cells,
            num(input.r)
        ),
        &st,
    );
    let lines = [Line::Uniform, Line::Jitter, Line::PoissonDisk];
    for (index, kind) in Pattern::ALL.into_iter().enumerate() {
        st.shown = index + 1;
        let points = study.patterns[index].0.clone();
        rec.write(
            lines[index],
            Milestone::Write,
            pattern_text(input, kind, points.len()),
            &st,
            vec![Written::Pattern {
                pattern: kind,
                points,
            }],
        );
        st.analysed = index + 1;
        let radial = radial_average(&study.patterns[index].1.power);
        rec.line(
            Line::Analyse,
            analysis_text(input, kind, low_noise(&radial, input.cells)),
            &st,
        );
    }
    for (index, kind) in Process::ALL.into_iter().enumerate() {
        st.measured = index + 1;
        let (measured, expected) = band_means(&study.spectra[index], kind, input, 0.0, 0.5);
        rec.line(
            Line::Process,
            process_text(input, kind, measured, expected),
            &st,
        );
    }
    rec.line(
        Line::Return,
        "Uniform samples never alias but are noisy at every frequency; jitter and Poisson-disk \
         samples keep the noise away from the low frequencies the image is made of, where a \
         reconstruction filter cannot remove it.",
        &st,
    );
    rec.finish()
}

fn pattern_text(input: &StochasticInput, kind: Pattern, count: usize) -> String {
    match kind {
        Pattern::Uniform => format!(
            "{count} samples, each uniform in the domain and independent of the others: clumps \
             and holes."
        ),
        Pattern::Jittered => format!(
            "{count} samples, one per cell, each moved from its cell's centre by up to α/2 = {} \
             of a cell each way.",
            num(input.alpha / 2.0)
        ),
        Pattern::PoissonDisk => format!(
            "Bridson's algorithm (k = {}) placed {count} samples, no two closer than r = {}: \
             even, without a grid (sampling.poisson_disk steps it).",
            super::BRIDSON_K,
            num(input.r)
        ),
    }
}

fn analysis_text(input: &StochasticInput, kind: Pattern, low: f64) -> String {
    let rings = (input.cells / 4).max(1);
    let head = format!("Mean power over |k| ≤ {rings}: {}.", num(low));
    let tail = match kind {
        Pattern::Uniform => {
            "The periodogram is flat, about 1 everywhere (11.33): no spikes, so nothing aliases, \
             but the noise reaches the lowest frequencies."
                .to_owned()
        }
        Pattern::Jittered if input.alpha < 1.0 => format!(
            "Low noise near the centre, 1 - |γ|² (11.43); with α = {} < 1 spikes stay at \
             multiples of {} cycles, the grid's frequency: what is left of its aliasing.",
            num(input.alpha),
            input.cells
        ),
        Pattern::Jittered => "Low noise near the centre, 1 - |γ|² (11.43), and no spikes: with \
                              α = 1 they vanish at the grid's frequencies."
            .to_owned(),
        Pattern::PoissonDisk => format!(
            "A dark disc out to about side / r = {} cycles, then about 1: blue noise, the pattern \
             of the eye's receptors.",
            num(input.side() / input.r)
        ),
    };
    format!("{head} {tail}")
}

/// Where the FFRNS is low and where it peaks, found on a fine grid.
fn ffrns_shape(gap_share: f64) -> String {
    if gap_share < 1e-9 {
        return "with l0 = 0 it is the Poisson process: the FFRNS is flat at 1.".to_owned();
    }
    let grid = (1..=1000).map(|m| f64::from(m) * 0.0025);
    let half = grid
        .clone()
        .find(|&f| super::ffrns(gap_share, f) >= 0.5)
        .unwrap_or(2.5);
    let (peak_f, peak) =
        grid.map(|f| (f, super::ffrns(gap_share, f)))
            .fold(
                (0.0, 0.0),
                |best, next| if next.1 > best.1 { next } else { best },
            );
    format!(
        "the FFRNS stays below 1/2 up to f = {}, peaks at {} near f = {} and tends to 1 far \
         above.",
        num(half),
        num(peak),
        num(peak_f)
    )
}

fn process_text(input: &StochasticInput, kind: Process, measured: f64, expected: f64) -> String {
    let band = format!(
        "Below f = 1/2, {} realizations of {} samples average {} against {} from the closed form.",
        super::REALIZATIONS,
        super::PROCESS_LENGTH,
        num(measured),
        num(expected)
    );
    let what = match kind {
        Process::Poisson => "Poisson process, gaps exponential with mean 1: white noise, \
                             |S(f)|²/K = 1 (11.34)."
            .to_owned(),
        Process::MinimumDistance => format!(
            "Minimum-distance Poisson (11.36, 11.37 corrected): gaps l0 + exponential with l0 = {}, \
             β_y = {}; {}",
            num(input.gap_share),
            num(1.0 / (1.0 - input.gap_share)),
            ffrns_shape(input.gap_share)
        ),
        Process::Jitter => format!(
            "Jitter on the unit grid over α = {}: 1 - sinc²(α f) (11.43){}.",
            num(input.alpha),
            if input.alpha < 1.0 {
                ", with spikes at whole f"
            } else {
                ""
            }
        ),
    };
    format!("{what} {band}")
}
