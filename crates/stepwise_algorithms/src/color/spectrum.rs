//! A spectrum's luminous flux and chromaticity (script 2.1 to 2.3, Eqs. 2.1, 2.5, 2.7, 2.8): the
//! spectral power Φe(λ) of a black body (Planck's law at a chosen temperature), of illuminant D65
//! or A, or of the equal-energy spectrum E is weighted with the eye's luminous efficiency, V(λ) by
//! day or V'(λ) by night, and summed band by band to the luminous flux Φ = K Σ Φe(λ) V(λ) Δλ with
//! K = 683 lm/W (photopic) or 1700 lm/W (scotopic); then weighted with x̄, ȳ, z̄ and summed to X, Y, Z,
//! whose proportions are the chromaticity (x, y).
//!
//! The sums run over the tables' 1 nm rows (Δλ = 1 nm), ten rows to a step: 360-830 nm for V and
//! x̄, ȳ, z̄ (the range of the CIE's tables, which CIE 015 integrates over; the script writes
//! 380-780 nm, and V is below 4e-5 outside it), 380-780 nm for V', which is tabulated only there,
//! and only where the source has a value (the D65 and A tables end at 780 nm). The sums are
//! accumulated row by row in the same order as [`data::tristimulus`], so a black body's (x, y) is
//! [`data::planck_xy`] to the last bit.
//!
//! Units: a black body's Φe is its spectral radiant exitance in W m⁻² nm⁻¹, so Φ is the luminous
//! exitance in lm m⁻² (per square metre of the radiator). D65 and A are relative spectra (100 at
//! 560 nm), read as W nm⁻¹, so Φ is in lumen for a source that emits the table's value in watts per
//! nanometre; E emits 1 W nm⁻¹ at every wavelength, Φ in lumen. X, Y, Z are the same sums without
//! K, in the spectrum's units; the photopic Φ is K Y.
//!
//! ```
//! use stepwise_algorithms::color::spectrum::Spectrum;
//! use stepwise_algorithms::color::data;
//! use stepwise_core::Registered;
//!
//! let mut run = Registered::<Spectrum>::boxed()
//!     .start_text(r#"{"source": "blackbody", "temperature": 2856}"#)
//!     .expect("a temperature");
//! run.seek(run.total_steps());
//! let xy = &run.output()["xy"];
//! assert_eq!(xy[0].as_f64(), Some(data::planck_xy(2856.0)[0]));
//! ```

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::Edit;
use stepwise_core::edit::{Choice, Editor, Field, Number};
use stepwise_core::{
    AlgorithmSpec, Anchor, DVec2, InputError, Listing, Meta, Milestone, Panel, Plot, Role, Scene,
    Series, Shape, StepInfo, VarValue, WorldRect,
};

use super::chromaticity::{chart_spectral_locus, purple_line};
use super::data::{
    self, CMF_FIRST_NM, CMF_LAST_NM, K_M, K_M_SCOTOPIC, PLANCKIAN_TEMPERATURES, planck,
    planckian_locus,
};
use super::{ChartPlacement, check_finite, compact, compact_triple, maybe, num};
use crate::trace::{Recorder, Snapshot, TraceStepper};

/// The registry entry.
pub struct Spectrum;

/// The lowest temperature of a black body, K.
pub const MIN_KELVIN: f64 = 1000.0;
/// The highest temperature of a black body, K.
pub const MAX_KELVIN: f64 = 25000.0;
/// The temperature of a black body when the input leaves it out, K.
pub const DEFAULT_KELVIN: f64 = 6500.0;
/// Nanometres summed per step.
pub const BAND_NM: u32 = 10;

/// Where the light comes from.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Source {
    /// A black body at the input's temperature (Planck's law, Eq. 2.5).
    #[default]
    #[serde(rename = "blackbody")]
    Blackbody,
    /// CIE illuminant D65, daylight (tabulated 300-780 nm).
    D65,
    /// CIE illuminant A, the incandescent lamp (tabulated 300-780 nm).
    A,
    /// The equal-energy spectrum: 1 W nm⁻¹ at every wavelength.
    E,
}

impl Source {
    /// The name as the input spells it.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Blackbody => "blackbody",
            Self::D65 => "D65",
            Self::A => "A",
            Self::E => "E",
        }
    }

    /// The unit of the luminous flux for this source (for the relative spectra D65 and A: lumen for
    /// a source emitting the table's value in W/nm at every wavelength).
    pub const fn flux_unit(self) -> &'static str {
        match self {
            Self::Blackbody => "lm/m^2",
            Self::D65 | Self::A => "lm (the table's values read as W/nm)",
            Self::E => "lm",
        }
    }
}

/// Day or night vision.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Vision {
    /// Cones, the light-adapted eye: V(λ) = ȳ(λ), K = 683 lm/W.
    #[default]
    Photopic,
    /// Rods, the dark-adapted eye: V'(λ) (CIE 1951), K = 1700 lm/W.
    Scotopic,
}

impl Vision {
    /// K, lm/W.
    pub const fn k(self) -> f64 {
        match self {
            Self::Photopic => K_M,
            Self::Scotopic => K_M_SCOTOPIC,
        }
    }

    /// The efficiency function's name.
    pub const fn function(self) -> &'static str {
        match self {
            Self::Photopic => "V(λ)",
            Self::Scotopic => "V'(λ)",
        }
    }

    /// The efficiency at `nm` on the tables' 1 nm rows; `None` outside the table.
    pub fn efficiency(self, nm: f64) -> Option<f64> {
        match self {
            Self::Photopic => data::photopic_v(nm),
            Self::Scotopic => data::scotopic_v().at(nm),
        }
    }

    /// The first and last wavelength of the efficiency table, nm.
    pub fn range(self) -> (u32, u32) {
        match self {
            Self::Photopic => (CMF_FIRST_NM, CMF_LAST_NM),
            Self::Scotopic => {
                let table = data::scotopic_v();
                (table.first_nm as u32, table.last_nm() as u32)
            }
        }
    }
}

/// Input: the source, its temperature (black body only) and the kind of vision.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpectrumInput {
    /// `blackbody` (the default), `D65`, `A` or `E`.
    #[serde(default)]
    pub source: Source,
    /// The black body's temperature, 1000 to 25000 K (6500 K when left out); only for `blackbody`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub temperature: Option<f64>,
    /// `photopic` (the default) or `scotopic`.
    #[serde(default)]
    pub vision: Vision,
}

impl Choice for Source {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::Blackbody, "black body at T"),
        (Self::D65, "D65"),
        (Self::A, "A"),
        (Self::E, "E (equal energy)"),
    ];
}

impl Choice for Vision {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::Photopic, "photopic V(λ)"),
        (Self::Scotopic, "scotopic V'(λ)"),
    ];
}

impl Edit for SpectrumInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.choose(
            &Field::new("source", "source").or_example(),
            &mut self.source,
        );
        let kelvin = Number::range(1000.0, 25_000.0).decimals(0).logarithmic();
        e.option(
            &Field::new("temperature", "temperature T (K)").key("t"),
            &mut self.temperature,
            || DEFAULT_KELVIN,
            |e, field, t| e.real(field, t, &kelvin),
        );
        e.choose(
            &Field::new("vision", "vision").or_example(),
            &mut self.vision,
        );
    }
}

impl SpectrumInput {
    /// Checks the temperature: given only for a black body, finite, within 1000..=25000 K.
    pub fn validated(&self) -> Result<SpectrumSource, InputError> {
        match (self.source, self.temperature) {
            (Source::Blackbody, t) => {
                let kelvin = t.unwrap_or(DEFAULT_KELVIN);
                check_finite("temperature", kelvin)?;
                if !(MIN_KELVIN..=MAX_KELVIN).contains(&kelvin) {
                    return Err(InputError::field(
                        "temperature",
                        format!(
                            "{} K is outside {MIN_KELVIN}..={MAX_KELVIN} K, the chart's Planckian \
                             locus",
                            num(kelvin)
                        ),
                    ));
                }
                Ok(SpectrumSource {
                    source: Source::Blackbody,
                    kelvin,
                })
            }
            (source, None) => Ok(SpectrumSource {
                source,
                kelvin: f64::NAN,
            }),
            (source, Some(_)) => Err(InputError::field(
                "temperature",
                format!(
                    "only a black body has a temperature; {} is a fixed spectrum",
                    source.name()
                ),
            )),
        }
    }
}

/// Spectra that show the integrals well.
pub fn input_presets() -> [(&'static str, SpectrumInput); 6] {
    let blackbody = |kelvin| SpectrumInput {
        source: Source::Blackbody,
        temperature: Some(kelvin),
        vision: Vision::Photopic,
    };
    let fixed = |source, vision| SpectrumInput {
        source,
        temperature: None,
        vision,
    };
    [
        ("black body 6500 K", blackbody(6500.0)),
        ("black body 2856 K (A)", blackbody(2856.0)),
        ("black body 1500 K", blackbody(1500.0)),
        ("D65", fixed(Source::D65, Vision::Photopic)),
        ("A by night", fixed(Source::A, Vision::Scotopic)),
        ("equal energy", fixed(Source::E, Vision::Photopic)),
    ]
}

/// A validated source: which spectrum and (for a black body) its temperature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectrumSource {
    /// The kind.
    pub source: Source,
    /// The temperature, K (NaN for the fixed spectra).
    pub kelvin: f64,
}

impl SpectrumSource {
    /// The spectral power at `nm`; `None` where the source has no value.
    pub fn power(&self, nm: f64) -> Option<f64> {
        match self.source {
            Source::Blackbody => Some(planck(nm, self.kelvin)),
            Source::D65 => data::illuminant_d65().at(nm),
            Source::A => data::illuminant_a().at(nm),
            Source::E => Some(1.0),
        }
    }

    /// The largest power on the 1 nm rows of 360-830 nm (to normalise the plot).
    pub fn peak(&self) -> f64 {
        (CMF_FIRST_NM..=CMF_LAST_NM)
            .filter_map(|nm| self.power(f64::from(nm)))
            .fold(0.0, f64::max)
    }

    fn describe(&self) -> String {
        match self.source {
            Source::Blackbody => format!(
                "a black body at {} K: Planck's law gives its spectral radiant exitance in \
                 W m⁻² nm⁻¹",
                num(self.kelvin)
            ),
            Source::D65 => {
                "illuminant D65, daylight: a relative spectrum, 100 at 560 nm, read as W/nm"
                    .to_owned()
            }
            Source::A => "illuminant A, the incandescent lamp: a relative spectrum, 100 at \
                          560 nm, read as W/nm"
                .to_owned(),
            Source::E => "the equal-energy spectrum E: 1 W/nm at every wavelength".to_owned(),
        }
    }
}

/// The 10 nm bands covering `first..=last`: `(from, to)` inclusive, the last band taking the
/// final row.
fn bands(first: u32, last: u32) -> Vec<(u32, u32)> {
    let mut bands = Vec::new();
    let mut from = first;
    while from + BAND_NM <= last {
        let to = if from + 2 * BAND_NM > last {
            last
        } else {
            from + BAND_NM - 1
        };
        bands.push((from, to));
        from = to + 1;
    }
    if from <= last {
        bands.push((from, last));
    }
    bands
}

stepwise_core::listing! {
    /// The lines of the photopic listing (`Line::LISTING`); the scotopic one numbers its lines
    /// alike.
    enum Line {
        /// The source's spectral power.
        Source => "Φe(λ) = the source's spectral power          -- a black body: Planck (2.5) at T",
        /// A band's share of the luminous flux.
        Flux => "for each 10 nm band:  S += Σ Φe(λ) V(λ) Δλ;  Φ = K S   -- Δλ = 1 nm; K = 683 lm/W (2.1)",
        /// A band's share of X, Y, Z.
        Xyz => "for each 10 nm band:  X += Σ Φe xbar Δλ;  Y += Σ Φe ybar Δλ;  Z += Σ Φe zbar Δλ   -- (2.7)",
        /// The chromaticity.
        Chromaticity => "x = X / (X + Y + Z);  y = Y / (X + Y + Z)      -- the chromaticity (2.8)",
        /// The run is done.
        Done => "done",
    }
}

/// The scotopic listing, numbered as `Line`.
const LISTING_SCOTOPIC: Listing = Listing::new(&[
    "Φe(λ) = the source's spectral power          -- a black body: Planck (2.5) at T",
    "for each 10 nm band:  S += Σ Φe(λ) V'(λ) Δλ;  Φ = K' S   -- Δλ = 1 nm; K' = 1700 lm/W",
    "for each 10 nm band:  X += Σ Φe xbar Δλ;  Y += Σ Φe ybar Δλ;  Z += Σ Φe zbar Δλ   -- (2.7)",
    "x = X / (X + Y + Z);  y = Y / (X + Y + Z)      -- the chromaticity (2.8)",
    "done",
]);

/// What the run writes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpectrumItem {
    /// The luminous flux.
    Flux(f64),
    /// X, Y, Z.
    Xyz([f64; 3]),
    /// The chromaticity.
    Xy([f64; 2]),
}

/// Which sum a step is in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Nothing done yet.
    Start,
    /// The spectrum is known.
    Source,
    /// Summing the flux; the band's index.
    Flux(usize),
    /// Summing X, Y, Z; the band's index.
    Xyz(usize),
    /// (x, y) known.
    Chromaticity,
}

/// The values known after a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectrumState {
    /// The source.
    pub source: SpectrumSource,
    /// The vision.
    pub vision: Vision,
    /// Where the run is.
    pub phase: Phase,
    /// The current band, nm (inclusive).
    pub band: (u32, u32),
    /// The current band's share of the sum (flux in lm, or X, Y, Z).
    pub band_sum: [f64; 3],
    /// The flux so far.
    pub flux: Option<f64>,
    /// X, Y, Z so far.
    pub xyz: Option<[f64; 3]>,
    /// The chromaticity.
    pub xy: Option<[f64; 2]>,
}

/// Where the chart panel's chart sits.
const INSET: ChartPlacement = ChartPlacement::scaled(16.0);

fn polyline(scene: &mut Scene, points: &[DVec2], role: Role, dashed: bool) {
    scene.push(Shape::Polyline {
        points: points.to_vec(),
        role,
        dashed,
    });
}

fn pair(xy: [f64; 2]) -> String {
    format!("({}, {})", num(xy[0]), num(xy[1]))
}

impl SpectrumState {
    fn draw_inset(&self, scene: &mut Scene) {
        let at = |xy: [f64; 2]| INSET.at(xy);
        scene.segment(at([0.0, 0.0]), at([0.8, 0.0]), Role::Grid);
        scene.segment(at([0.0, 0.0]), at([0.0, 0.9]), Role::Grid);
        for k in [4, 8] {
            let v = f64::from(k) / 10.0;
            scene.text(
                at([v, 0.0]) - DVec2::new(0.0, 0.6),
                num(v),
                Anchor::Center,
                Role::Label,
            );
            scene.text(
                at([0.0, v]) - DVec2::new(0.3, 0.0),
                num(v),
                Anchor::Right,
                Role::Label,
            );
        }
        let locus: Vec<DVec2> = chart_spectral_locus()
            .iter()
            .map(|[_, x, y]| at([*x, *y]))
            .collect();
        polyline(scene, &locus, Role::Ideal, false);
        let [violet, red] = purple_line();
        scene.dashed(at(violet), at(red), Role::Ideal);
        let planck: Vec<DVec2> = planckian_locus(&PLANCKIAN_TEMPERATURES)
            .iter()
            .map(|[_, x, y]| at([*x, *y]))
            .collect();
        polyline(scene, &planck, Role::Chosen, false);
        scene.text(at([0.4, 0.93]), "x, y", Anchor::Center, Role::Label);
        if let Some(xy) = self.xy {
            let label = if self.source.source == Source::Blackbody {
                format!("{} K", num(self.source.kelvin))
            } else {
                self.source.source.name().to_owned()
            };
            scene.point(at(xy), label, Role::Current);
        }
    }
}

/// A curve over wavelength as plot points `[nm, value]`, every `step` nm.
fn samples(first: u32, last: u32, step: usize, f: impl Fn(f64) -> Option<f64>) -> Vec<[f64; 2]> {
    (first..=last)
        .step_by(step)
        .chain(std::iter::once(last))
        .filter_map(|nm| {
            let nm = f64::from(nm);
            f(nm).map(|v| [nm, v])
        })
        .collect()
}

impl SpectrumState {
    /// The curves of the step: the eye's efficiency (the chosen one solid), the source's spectrum,
    /// the matching functions while X, Y, Z are summed, and the integrand summed so far with the
    /// band being added.
    fn plot(&self) -> Plot {
        let (first, last) = (CMF_FIRST_NM, CMF_LAST_NM);
        let series = |name: &str, points: Vec<[f64; 2]>, role: Role| Series {
            name: name.to_owned(),
            points,
            role,
            filled: false,
            dashed: false,
        };
        let chosen = self.vision == Vision::Photopic;
        let (s_first, s_last) = Vision::Scotopic.range();
        let mut plot = Plot {
            title: "Spectrum and the eye's efficiency".to_owned(),
            x_label: "λ / nm".to_owned(),
            y_label: "relative".to_owned(),
            series: vec![
                Series {
                    dashed: !chosen,
                    ..series(
                        "V(λ) photopic",
                        samples(first, last, 2, data::photopic_v),
                        Role::Series(2),
                    )
                },
                Series {
                    dashed: chosen,
                    ..series(
                        "V'(λ) scotopic",
                        samples(s_first, s_last, 2, |nm| data::scotopic_v().at(nm)),
                        Role::Series(4),
                    )
                },
            ],
        };
        if self.phase == Phase::Start {
            return plot;
        }
        let peak = self.source.peak();
        let source = self.source;
        let relative = move |nm: f64| source.power(nm).map(|p| p / peak);
        plot.series.push(series(
            "Φe(λ) / max",
            samples(first, last, 2, relative),
            Role::Ideal,
        ));
        self.add_integrand(&mut plot.series, relative);
        plot
    }

    /// The integrand's series: summed so far and the band being added (the flux), the matching
    /// functions and their bands (X, Y, Z), the whole sum once it is known.
    fn add_integrand(&self, out: &mut Vec<Series>, relative: impl Fn(f64) -> Option<f64> + Copy) {
        let (first, last) = (CMF_FIRST_NM, CMF_LAST_NM);
        let series = |name: &str, points: Vec<[f64; 2]>, role: Role| Series {
            name: name.to_owned(),
            points,
            role,
            filled: false,
            dashed: false,
        };
        let mut plot = Plot {
            series: std::mem::take(out),
            ..Plot::default()
        };
        let vision = self.vision;
        let weighted = move |nm: f64| Some(relative(nm)? * vision.efficiency(nm)?);
        match self.phase {
            Phase::Flux(_) => {
                let (from, _) = vision.range();
                let (band_from, band_to) = self.band;
                if band_from > from {
                    plot.series.push(Series {
                        filled: true,
                        ..series(
                            "Φe(λ) V(λ) summed",
                            samples(from, band_from, 1, weighted),
                            Role::Set,
                        )
                    });
                }
                plot.series.push(Series {
                    filled: true,
                    ..series(
                        "this band",
                        samples(band_from, band_to, 1, weighted),
                        Role::Current,
                    )
                });
            }
            Phase::Xyz(_) | Phase::Chromaticity => {
                for (k, name, role) in [(0, "xbar", Role::Series(5)), (2, "zbar", Role::Series(0))]
                {
                    plot.series.push(series(
                        name,
                        samples(first, last, 2, |nm| data::cmf(nm).map(|c| c[k])),
                        role,
                    ));
                }
                if self.phase != Phase::Chromaticity {
                    let (band_from, band_to) = self.band;
                    for (k, name, role) in [
                        (0, "X band", Role::Series(5)),
                        (1, "Y band", Role::Series(2)),
                        (2, "Z band", Role::Series(0)),
                    ] {
                        plot.series.push(Series {
                            filled: true,
                            ..series(
                                name,
                                samples(band_from, band_to, 1, |nm| {
                                    Some(relative(nm)? * data::cmf(nm)?[k])
                                }),
                                role,
                            )
                        });
                    }
                }
            }
            Phase::Start | Phase::Source => {}
        }
        if !matches!(self.phase, Phase::Start | Phase::Source | Phase::Flux(_)) {
            let (from, to) = vision.range();
            plot.series.push(Series {
                filled: true,
                ..series(
                    "Φe(λ) V(λ) summed",
                    samples(from, to, 1, weighted),
                    Role::Set,
                )
            });
        }
        *out = plot.series;
    }

    /// The chromaticity chart with the colour found, and the sums so far as text.
    fn chart_panel(&self) -> Scene {
        let mut scene = Scene::new(WorldRect::from_corners(
            INSET.at([-0.12, -0.1]),
            INSET.at([0.85, 1.2]),
        ))
        .titled("The colour in the chart");
        self.draw_inset(&mut scene);
        let mut lines = Vec::new();
        if let Some(flux) = self.flux {
            lines.push(format!(
                "Φ = {} {}",
                compact(flux),
                self.source.source.flux_unit()
            ));
        }
        if let Some([x, y, z]) = self.xyz {
            lines.push(format!(
                "X, Y, Z = {}, {}, {}",
                compact(x),
                compact(y),
                compact(z)
            ));
        }
        if let Some(xy) = self.xy {
            lines.push(format!("x, y = {}", pair(xy)));
        }
        for (k, line) in lines.iter().enumerate() {
            scene.text(
                INSET.at([0.3, 1.1 - 0.07 * k as f64]),
                line.clone(),
                Anchor::Left,
                Role::Label,
            );
        }
        scene
    }
}

impl Snapshot for SpectrumState {
    type Item = SpectrumItem;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let in_band = matches!(self.phase, Phase::Flux(_) | Phase::Xyz(_));
        let band = if in_band {
            VarValue::Text(format!("{}-{} nm", self.band.0, self.band.1))
        } else {
            VarValue::Text("?".to_owned())
        };
        let xyz = self.xyz.map_or([None; 3], |v| v.map(Some));
        let xy = self.xy.map_or([None; 2], |v| v.map(Some));
        info.var("K", self.vision.k())
            .var("band", band)
            .var(
                "band Φ",
                maybe(matches!(self.phase, Phase::Flux(_)).then_some(self.band_sum[0])),
            )
            .var("Φ", maybe(self.flux))
            .var("X", maybe(xyz[0]))
            .var("Y", maybe(xyz[1]))
            .var("Z", maybe(xyz[2]))
            .var("x", maybe(xy[0]))
            .var("y", maybe(xy[1]))
    }

    fn scene(&self, _items: &[SpectrumItem]) -> Scene {
        // The curves are a plot panel; the colour found is a chart panel beside it.
        let mut scene = Scene::default();
        scene.add_panel(Panel::Plot(self.plot()));
        scene.add_panel(Panel::Scene(Box::new(self.chart_panel())));
        scene
    }
}

/// The flux's steps, one per band (`Line::Flux`).
fn flux_steps(rec: &mut Recorder<SpectrumState>, st: &mut SpectrumState) {
    let (source, vision) = (st.source, st.vision);
    let k = vision.k();
    let (first, last) = vision.range();
    let flux_bands = bands(first, last);
    let mut sum = 0.0;
    for (index, band) in flux_bands.iter().enumerate() {
        let before = sum;
        for nm in band.0..=band.1 {
            let nm = f64::from(nm);
            if let (Some(p), Some(v)) = (source.power(nm), vision.efficiency(nm)) {
                sum += p * v;
            }
        }
        st.phase = Phase::Flux(index);
        st.band = *band;
        st.band_sum = [k * (sum - before), 0.0, 0.0];
        st.flux = Some(k * sum);
        let narration = format!(
            "{}-{} nm: K Σ Φe {} Δλ = {} adds to Φ = {} {}.",
            band.0,
            band.1,
            vision.function(),
            compact(st.band_sum[0]),
            compact(k * sum),
            source.source.flux_unit()
        );
        if index + 1 == flux_bands.len() {
            rec.write(
                Line::Flux,
                Milestone::Write,
                format!("{narration} That is the luminous flux."),
                &*st,
                vec![SpectrumItem::Flux(k * sum)],
            );
        } else {
            rec.line(Line::Flux, narration, &*st);
        }
    }
}

/// The steps of X, Y, Z, one per band (`Line::Xyz`); returns X, Y, Z.
fn xyz_steps(rec: &mut Recorder<SpectrumState>, st: &mut SpectrumState) -> [f64; 3] {
    let (source, vision) = (st.source, st.vision);
    let xyz_bands = bands(CMF_FIRST_NM, CMF_LAST_NM);
    let mut xyz = [0.0; 3];
    for (index, band) in xyz_bands.iter().enumerate() {
        let before = xyz;
        for row in data::cmf_table()
            .iter()
            .filter(|row| (f64::from(band.0)..=f64::from(band.1)).contains(&row.nm))
        {
            // The same order of additions as data::tristimulus.
            if let Some(s) = source.power(row.nm) {
                xyz = [xyz[0] + s * row.x, xyz[1] + s * row.y, xyz[2] + s * row.z];
            }
        }
        st.phase = Phase::Xyz(index);
        st.band = *band;
        st.band_sum = [0, 1, 2].map(|c| xyz[c] - before[c]);
        st.xyz = Some(xyz);
        let tabulated = (band.0..=band.1).any(|nm| source.power(f64::from(nm)).is_some());
        let narration = if tabulated {
            format!(
                "{}-{} nm adds {}: X, Y, Z = {}.",
                band.0,
                band.1,
                compact_triple(st.band_sum),
                compact_triple(xyz)
            )
        } else {
            format!(
                "{}-{} nm: {} has no values here, nothing to add; X, Y, Z = {}.",
                band.0,
                band.1,
                source.source.name(),
                compact_triple(xyz)
            )
        };
        if index + 1 == xyz_bands.len() {
            let check = if vision == Vision::Photopic {
                format!(" K Y = {} = Φ: ybar is V.", compact(K_M * xyz[1]))
            } else {
                String::new()
            };
            rec.write(
                Line::Xyz,
                Milestone::Write,
                format!("{narration}{check}"),
                &*st,
                vec![SpectrumItem::Xyz(xyz)],
            );
        } else {
            rec.line(Line::Xyz, narration, &*st);
        }
    }

    xyz
}

/// Records the run for a validated input.
pub fn run(input: &SpectrumInput) -> Result<TraceStepper<SpectrumState>, InputError> {
    let source = input.validated()?;
    let vision = input.vision;
    let mut st = SpectrumState {
        source,
        vision,
        phase: Phase::Start,
        band: (0, 0),
        band_sum: [0.0; 3],
        flux: None,
        xyz: None,
        xy: None,
    };
    let mut rec = Recorder::new(
        format!(
            "Weigh a spectrum with {} for its luminous flux, then with xbar, ybar, zbar for its colour.",
            vision.function()
        ),
        &st,
    );
    st.phase = Phase::Source;
    rec.line(
        Line::Source,
        format!("Φe(λ) is {}.", source.describe()),
        &st,
    );
    flux_steps(&mut rec, &mut st);
    let xyz = xyz_steps(&mut rec, &mut st);
    let xy = data::chromaticity(xyz).unwrap_or([f64::NAN; 2]);
    st.phase = Phase::Chromaticity;
    st.xy = Some(xy);
    let where_ = if source.source == Source::Blackbody {
        format!(
            ", a point of the Planckian locus at {} K",
            num(source.kelvin)
        )
    } else {
        String::new()
    };
    rec.write(
        Line::Chromaticity,
        Milestone::Write,
        format!("(x, y) = {}{where_}.", pair(xy)),
        &st,
        vec![SpectrumItem::Xy(xy)],
    );
    rec.write(
        Line::Done,
        Milestone::Phase,
        "The flux and the colour are computed.",
        &st,
        Vec::new(),
    );
    Ok(rec.finish())
}

impl AlgorithmSpec for Spectrum {
    type Input = SpectrumInput;
    type Stepper = TraceStepper<SpectrumState>;

    const META: Meta = Meta {
        id: "color.spectrum",
        title: "Spectra: flux and colour",
        section: "2.3",
        chapter: crate::chapters::COLOUR,
    };

    fn presets() -> Vec<(&'static str, SpectrumInput)> {
        input_presets().into()
    }

    fn example_input() -> SpectrumInput {
        SpectrumInput {
            source: Source::Blackbody,
            temperature: Some(DEFAULT_KELVIN),
            vision: Vision::Photopic,
        }
    }

    fn listing(input: &SpectrumInput) -> Listing {
        match input.vision {
            Vision::Photopic => Line::LISTING,
            Vision::Scotopic => LISTING_SCOTOPIC,
        }
    }

    fn stepper(input: &SpectrumInput) -> Result<Self::Stepper, InputError> {
        run(input)
    }

    fn output(input: &SpectrumInput, items: &[SpectrumItem]) -> Value {
        let mut flux = Value::Null;
        let mut xyz = Value::Null;
        let mut xy = Value::Null;
        for item in items {
            match item {
                SpectrumItem::Flux(f) => flux = json!(f),
                SpectrumItem::Xyz(v) => xyz = json!(v),
                SpectrumItem::Xy(v) => xy = json!(v),
            }
        }
        json!({
            "flux": flux,
            "flux_unit": input.source.flux_unit(),
            "xyz": xyz,
            "xy": xy,
        })
    }
}
