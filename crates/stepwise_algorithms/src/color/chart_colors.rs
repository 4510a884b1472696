//! The chart's colours (script 2.4.2 to 2.4.4), computed pixel by pixel: each cell of the chart
//! gets its chromaticity (x, y); a cell outside the spectral locus stays background, since no light
//! has that chromaticity; inside, the chromaticity becomes XYZ with luminance Y = 1, the
//! monitor's linear RGB through the inverse of the calibration matrix (Eq. 2.10), an in-gamut
//! colour (a negative component means the chromaticity lies outside the monitor's triangle: clip
//! the negatives to 0, or desaturate by adding white until none is negative), the brightest colour
//! of that chromaticity the monitor shows (divided by the largest component), and last the display
//! values through sRGB's transfer function.
//!
//! The luminance Y = 1 is arbitrary: scaling to the largest component removes it, so every pixel
//! shows its chromaticity as bright as the monitor can.
//!
//! The scene has its own scale: `10 * resolution` world units per unit of chromaticity, so that
//! cell (i, j) is the unit cell centred on (i, j) and its chromaticity is (i, j) / (10 *
//! resolution). The display values are the chosen monitor's; the swatches show them on the
//! viewer's (sRGB) screen, so only with the sRGB primaries are the swatches the colours themselves.
//!
//! ```
//! use stepwise_algorithms::color::chart_colors::{GamutHandling, chart_color};
//! use stepwise_algorithms::color::calibration::{calibrate, presets};
//!
//! let srgb = calibrate(&presets::srgb()).expect("valid primaries");
//! let red = chart_color([0.64, 0.33], &srgb.xyz_to_rgb, GamutHandling::Clip).expect("y > 0");
//! assert_eq!(red.bytes, [255, 0, 0]);
//! ```

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::Edit;
use stepwise_core::edit::{Choice, Editor, Field, Number};
use stepwise_core::{
    AlgorithmSpec, DVec2, InputError, Listing, Meta, Milestone, Role, Scene, StepEvent, StepInfo,
    Stepper, Table, VarValue,
};

use super::calibration::{Calibrated, CalibrationInput, Matrix3, apply, calibrate, presets};
use super::chromaticity::inside_spectral_locus;
use super::data::xy_to_xyz;
use super::{
    ChartPlacement, chart_frame_at, draw_locus_at, draw_triangle_at, num, srgb_transfer, to_byte,
    triple,
};

/// The registry entry.
pub struct ChartColors;

/// The largest resolution (cells per 0.1 of x and y).
pub const MAX_RESOLUTION: i64 = 50;

/// A component above this much below 0 counts as out of gamut; smaller negatives are rounding
/// (a primary's own chromaticity gives its other components as tiny negatives) and become 0.
pub const GAMUT_TOLERANCE: f64 = 1e-9;

/// The monitors whose colours the chart can show (the calibration presets).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ChartPrimaries {
    /// sRGB with D65.
    #[default]
    Srgb,
    /// The NTSC phosphors with illuminant C.
    Ntsc,
    /// The script's short-persistence phosphors with D65.
    ShortPersistence,
    /// The script's long-persistence phosphors with D65.
    LongPersistence,
}

impl ChartPrimaries {
    /// The name as the input spells it.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Srgb => "srgb",
            Self::Ntsc => "ntsc",
            Self::ShortPersistence => "short-persistence",
            Self::LongPersistence => "long-persistence",
        }
    }

    /// The name as the narration writes it.
    pub const fn title(self) -> &'static str {
        match self {
            Self::Srgb => "sRGB",
            Self::Ntsc => "NTSC",
            Self::ShortPersistence => "short-persistence",
            Self::LongPersistence => "long-persistence",
        }
    }

    /// The calibration input of these primaries.
    pub fn calibration(self) -> CalibrationInput {
        match self {
            Self::Srgb => presets::srgb(),
            Self::Ntsc => presets::ntsc(),
            Self::ShortPersistence => presets::short_persistence(),
            Self::LongPersistence => presets::long_persistence(),
        }
    }
}

/// What to do with a chromaticity the monitor cannot show (a negative component).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum GamutHandling {
    /// Set the negative components to 0 (the hue shifts a little toward the triangle's edge).
    #[default]
    Clip,
    /// Add the same amount to every component until none is negative: mixing in the monitor's
    /// white moves the chromaticity along the straight line toward the white point onto the
    /// triangle, keeping the dominant wavelength.
    Desaturate,
}

/// Input: how fine the cells are, which monitor, and how to treat colours it cannot show.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChartColorsInput {
    /// Cells per 0.1 of x and of y, 1 to 50 (10 when left out: 80 x 90 cells).
    #[serde(default = "default_resolution")]
    pub resolution: i64,
    /// The monitor: `srgb` (the default), `ntsc`, `short-persistence`, `long-persistence`.
    #[serde(default)]
    pub primaries: ChartPrimaries,
    /// `clip` (the default) or `desaturate`.
    #[serde(default)]
    pub gamut: GamutHandling,
}

impl Choice for ChartPrimaries {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::Srgb, "sRGB"),
        (Self::Ntsc, "NTSC"),
        (Self::ShortPersistence, "short persistence"),
        (Self::LongPersistence, "long persistence"),
    ];
}

impl Choice for GamutHandling {
    const OPTIONS: &'static [(Self, &'static str)] =
        &[(Self::Clip, "clip"), (Self::Desaturate, "desaturate")];
}

impl Edit for ChartColorsInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        let cells = Field::new("resolution", "cells per 0.1")
            .key("n")
            .or_example();
        e.integer(
            &cells,
            &mut self.resolution,
            &Number::range(1.0, 50.0).snap(1.0).slider(),
        );
        e.choose(
            &Field::new("primaries", "primaries").or_example(),
            &mut self.primaries,
        );
        e.choose(
            &Field::new("gamut", "out of gamut").or_example(),
            &mut self.gamut,
        );
    }
}

const fn default_resolution() -> i64 {
    10
}

impl Default for ChartColorsInput {
    fn default() -> Self {
        Self {
            resolution: default_resolution(),
            primaries: ChartPrimaries::default(),
            gamut: GamutHandling::default(),
        }
    }
}

/// Every preset with its name.
pub fn input_presets() -> [(&'static str, ChartColorsInput); 4] {
    let with = |resolution, primaries, gamut| ChartColorsInput {
        resolution,
        primaries,
        gamut,
    };
    [
        (
            "sRGB, clipped",
            with(10, ChartPrimaries::Srgb, GamutHandling::Clip),
        ),
        (
            "sRGB, desaturated",
            with(10, ChartPrimaries::Srgb, GamutHandling::Desaturate),
        ),
        (
            "NTSC, coarse",
            with(4, ChartPrimaries::Ntsc, GamutHandling::Clip),
        ),
        (
            "sRGB, fine",
            with(25, ChartPrimaries::Srgb, GamutHandling::Desaturate),
        ),
    ]
}

/// One chromaticity's way to the screen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChartColor {
    /// XYZ with luminance Y = 1.
    pub xyz: [f64; 3],
    /// The monitor's linear RGB, M^-1 XYZ.
    pub linear: [f64; 3],
    /// Whether a component is negative (beyond [`GAMUT_TOLERANCE`]).
    pub out_of_gamut: bool,
    /// After the gamut handling: no component negative.
    pub in_gamut: [f64; 3],
    /// The largest component of `in_gamut`.
    pub max: f64,
    /// `in_gamut / max`: the largest component is 1.
    pub scaled: [f64; 3],
    /// Through sRGB's transfer function.
    pub display: [f64; 3],
    /// The display values in 8 bits.
    pub bytes: [u8; 3],
}

/// How chromaticity `xy` is shown on a monitor with `xyz_to_rgb` (the inverse calibration
/// matrix), brightest and with out-of-gamut colours handled by `gamut`; `None` for y <= 0, which
/// has no XYZ of positive luminance. Whether `xy` is a real colour (inside the spectral locus) is
/// the caller's test.
pub fn chart_color(xy: [f64; 2], xyz_to_rgb: &Matrix3, gamut: GamutHandling) -> Option<ChartColor> {
    if xy[1] <= 0.0 {
        return None;
    }
    let xyz = xy_to_xyz(xy, 1.0)?;
    let linear = apply(xyz_to_rgb, xyz);
    let min = linear.iter().copied().fold(f64::INFINITY, f64::min);
    let out_of_gamut = min < -GAMUT_TOLERANCE;
    let in_gamut = match gamut {
        GamutHandling::Desaturate if out_of_gamut => linear.map(|c| (c - min).max(0.0)),
        _ => linear.map(|c| c.max(0.0)),
    };
    let max = in_gamut.iter().copied().fold(0.0, f64::max);
    let scaled = if max > 0.0 {
        in_gamut.map(|c| c / max)
    } else {
        [0.0; 3]
    };
    let display = scaled.map(srgb_transfer);
    Some(ChartColor {
        xyz,
        linear,
        out_of_gamut,
        in_gamut,
        max,
        scaled,
        display,
        bytes: display.map(to_byte),
    })
}

stepwise_core::listing! {
    /// The lines of the listing that clips (`Line::LISTING`); the one that desaturates numbers its
    /// lines alike.
    enum Line {
        /// The row loop.
        Row => "for each row j:                                  -- y = j / N, N = 10 * resolution",
        /// The column loop: the pixel's chromaticity.
        Cell => "  for each column i:  (x, y) = (i / N, j / N)    -- the pixel's chromaticity",
        /// Skip pixels outside the spectral locus.
        Inside => "    if (x, y) is outside the spectral locus:  skip      -- no light: background",
        /// The chromaticity's XYZ.
        Xyz => "    (X, Y, Z) = (x / y, 1, (1 - x - y) / y)      -- luminance Y = 1",
        /// The monitor's linear RGB.
        Rgb => "    (R, G, B) = M^-1 (X, Y, Z)                   -- the monitor's linear RGB",
        /// Bring the colour into the gamut.
        Gamut => "    if a component < 0:  set it to 0             -- out of gamut: clip",
        /// Scale to full brightness.
        Scale => "    (R, G, B) = (R, G, B) / max(R, G, B)         -- as bright as the monitor can",
        /// The display values.
        Transfer => "    (R', G', B') = sRGB transfer of (R, G, B)    -- display values",
        /// Write the pixel.
        Write => "    write the pixel (R', G', B') in 8 bits",
        /// The chart is done.
        Done => "done",
    }
}

/// The listing that desaturates, numbered as `Line`.
const LISTING_DESATURATE: Listing = Listing::new(&[
    "for each row j:                                  -- y = j / N, N = 10 * resolution",
    "  for each column i:  (x, y) = (i / N, j / N)    -- the pixel's chromaticity",
    "    if (x, y) is outside the spectral locus:  skip      -- no light: background",
    "    (X, Y, Z) = (x / y, 1, (1 - x - y) / y)      -- luminance Y = 1",
    "    (R, G, B) = M^-1 (X, Y, Z)                   -- the monitor's linear RGB",
    "    if m = min(R, G, B) < 0:  add -m to each     -- out of gamut: add white",
    "    (R, G, B) = (R, G, B) / max(R, G, B)         -- as bright as the monitor can",
    "    (R', G', B') = sRGB transfer of (R, G, B)    -- display values",
    "    write the pixel (R', G', B') in 8 bits",
    "done",
]);

/// A written pixel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChartPixel {
    /// The cell (i, j); its chromaticity is (i, j) / (10 * resolution).
    pub cell: [i64; 2],
    /// The chromaticity.
    pub xy: [f64; 2],
    /// The 8-bit display values.
    pub rgb: [u8; 3],
    /// Whether the monitor cannot show the chromaticity (the gamut handling changed it).
    pub out_of_gamut: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Row,
    Cell,
    Inside,
    Xyz,
    Rgb,
    Gamut,
    Scale,
    Transfer,
    Write,
    Done,
    Finished,
}

/// What the last step did, for the narration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Last {
    Nothing,
    Row,
    Cell,
    Inside,
    Xyz,
    Rgb,
    Gamut,
    Scale,
    Transfer,
    Write,
    Done,
}

/// The state of a run: the cell it is at and how far that cell's colour has got.
#[derive(Debug, Clone)]
pub struct ChartColorsStepper {
    /// Cells per unit of chromaticity.
    n: i64,
    columns: i64,
    rows: i64,
    primaries: ChartPrimaries,
    gamut: GamutHandling,
    calibrated: Calibrated,
    white: [f64; 2],
    i: i64,
    j: i64,
    next: Next,
    last: Last,
    inside: Option<bool>,
    color: Option<ChartColor>,
    written: usize,
    out_of_gamut: usize,
}

impl ChartColorsStepper {
    /// A stepper at step 0 for a validated input.
    pub fn new(input: &ChartColorsInput) -> Result<Self, InputError> {
        if !(1..=MAX_RESOLUTION).contains(&input.resolution) {
            return Err(InputError::field(
                "resolution",
                format!(
                    "{} is outside 1..={MAX_RESOLUTION} (cells per 0.1 of x and y)",
                    input.resolution
                ),
            ));
        }
        let calibration = input.primaries.calibration();
        let calibrated = calibrate(&calibration)?;
        Ok(Self {
            n: 10 * input.resolution,
            columns: 8 * input.resolution,
            rows: 9 * input.resolution,
            primaries: input.primaries,
            gamut: input.gamut,
            calibrated,
            white: calibration.white,
            i: 0,
            j: 0,
            next: Next::Row,
            last: Last::Nothing,
            inside: None,
            color: None,
            written: 0,
            out_of_gamut: 0,
        })
    }

    fn xy(&self) -> [f64; 2] {
        [self.i as f64 / self.n as f64, self.j as f64 / self.n as f64]
    }

    /// On to the next cell of the row, or to the next row.
    fn advance(&mut self) {
        self.i += 1;
        if self.i >= self.columns {
            self.i = 0;
            self.j += 1;
            self.next = Next::Row;
        } else {
            self.next = Next::Cell;
        }
    }

    /// The cell the last step looked at (after a row's last cell the step moved on already).
    fn shown_cell(&self) -> [i64; 2] {
        [self.i, self.j]
    }

    fn narration(&self) -> String {
        let [x, y] = self.xy();
        let color = self.color;
        match (self.last, color) {
            (Last::Nothing, _) => format!(
                "Colour the chart's {} x {} cells, {} per 0.1, on the {} monitor.",
                self.columns,
                self.rows,
                self.n / 10,
                self.primaries.title()
            ),
            (Last::Row, _) => format!(
                "Row j = {}: y = {}, {} cells from x = 0 to {}.",
                self.j,
                num(y),
                self.columns,
                num((self.columns - 1) as f64 / self.n as f64)
            ),
            (Last::Cell, _) => format!(
                "Pixel ({}, {}) has the chromaticity (x, y) = ({}, {}).",
                self.i,
                self.j,
                num(x),
                num(y)
            ),
            (Last::Inside, _) if self.inside == Some(true) => {
                "Inside the horseshoe: light of this chromaticity exists.".to_owned()
            }
            (Last::Inside, _) => "Outside the spectral locus: no light has this chromaticity, \
                 so the pixel stays background."
                .to_owned(),
            (Last::Xyz, Some(c)) => format!(
                "With luminance Y = 1, (X, Y, Z) = {}; any Y would do, the scaling below removes it.",
                triple(c.xyz)
            ),
            (Last::Rgb, Some(c)) => format!(
                "M^-1 (X, Y, Z) = {}: the {} monitor's linear RGB for this chromaticity.",
                triple(c.linear),
                self.primaries.title()
            ),
            (Last::Gamut, Some(c)) if !c.out_of_gamut => {
                "No component is negative: the chromaticity lies inside the monitor's triangle."
                    .to_owned()
            }
            (Last::Gamut, Some(c)) => {
                let min = c.linear.iter().copied().fold(f64::INFINITY, f64::min);
                match self.gamut {
                    GamutHandling::Clip => format!(
                        "min = {} < 0: outside the triangle, no mix of the primaries shows it; \
                         clipped to {}.",
                        num(min),
                        triple(c.in_gamut)
                    ),
                    GamutHandling::Desaturate => format!(
                        "min = {} < 0: outside the triangle; adding {} of white to each \
                         component moves it toward the white point: {}.",
                        num(min),
                        num(-min),
                        triple(c.in_gamut)
                    ),
                }
            }
            (Last::Scale, Some(c)) => format!(
                "Divided by the largest component {}: {}, as bright as the monitor shows it.",
                num(c.max),
                triple(c.scaled)
            ),
            (Last::Transfer, Some(c)) => format!(
                "sRGB's transfer function gives the display values {}.",
                triple(c.display)
            ),
            (Last::Write, Some(c)) => {
                let [i, j] = self.written_cell();
                format!(
                    "Write pixel ({i}, {j}) as ({}, {}, {}).",
                    c.bytes[0], c.bytes[1], c.bytes[2]
                )
            }
            (Last::Done, _) => format!(
                "All {} pixels inside the horseshoe are written; {} of them lie outside the \
                 monitor's triangle.",
                self.written, self.out_of_gamut
            ),
            _ => String::new(),
        }
    }

    /// The cell written by the last write: the one before the current position.
    fn written_cell(&self) -> [i64; 2] {
        if self.i == 0 && self.next == Next::Row {
            [self.columns - 1, self.j - 1]
        } else {
            [self.i - 1, self.j]
        }
    }

    /// The cell the narration and the highlight refer to.
    fn focus(&self) -> Option<[i64; 2]> {
        match self.last {
            Last::Nothing | Last::Row | Last::Done => None,
            Last::Write => Some(self.written_cell()),
            Last::Inside if self.inside == Some(false) => Some(self.written_cell()),
            _ => Some(self.shown_cell()),
        }
    }

    fn focus_xy(&self) -> Option<[f64; 2]> {
        self.focus()
            .map(|[i, j]| [i as f64 / self.n as f64, j as f64 / self.n as f64])
    }

    /// How many of the current cell's steps are done: 0 none, 1 xy, 2 inside, 3 XYZ, ... 7 display.
    fn stage(&self) -> u8 {
        match self.last {
            Last::Nothing | Last::Row | Last::Done => 0,
            Last::Cell => 1,
            Last::Inside => 2,
            Last::Xyz => 3,
            Last::Rgb => 4,
            Last::Gamut => 5,
            Last::Scale => 6,
            Last::Transfer | Last::Write => 7,
        }
    }
}

fn shown(stage: u8, at_least: u8, value: impl FnOnce() -> VarValue) -> VarValue {
    if stage >= at_least {
        value()
    } else {
        VarValue::Text("?".to_owned())
    }
}

impl Stepper for ChartColorsStepper {
    type Item = ChartPixel;

    fn step(&mut self, out: &mut Vec<ChartPixel>) -> Option<StepEvent> {
        let (line, milestone) = match self.next {
            Next::Row => {
                if self.j >= self.rows {
                    self.next = Next::Done;
                    return self.step(out);
                }
                self.next = Next::Cell;
                self.last = Last::Row;
                self.inside = None;
                self.color = None;
                (Line::Row, Milestone::Phase)
            }
            Next::Cell => {
                self.inside = None;
                self.color = None;
                self.next = Next::Inside;
                self.last = Last::Cell;
                (Line::Cell, Milestone::Line)
            }
            Next::Inside => {
                let xy = self.xy();
                let color = inside_spectral_locus(xy)
                    .then(|| chart_color(xy, &self.calibrated.xyz_to_rgb, self.gamut))
                    .flatten();
                self.inside = Some(color.is_some());
                self.color = color;
                self.last = Last::Inside;
                if color.is_some() {
                    self.next = Next::Xyz;
                } else {
                    self.advance();
                }
                (Line::Inside, Milestone::Line)
            }
            Next::Xyz => self.line(Next::Rgb, Last::Xyz, Line::Xyz),
            Next::Rgb => self.line(Next::Gamut, Last::Rgb, Line::Rgb),
            Next::Gamut => self.line(Next::Scale, Last::Gamut, Line::Gamut),
            Next::Scale => self.line(Next::Transfer, Last::Scale, Line::Scale),
            Next::Transfer => self.line(Next::Write, Last::Transfer, Line::Transfer),
            Next::Write => {
                if let Some(color) = self.color {
                    out.push(ChartPixel {
                        cell: [self.i, self.j],
                        xy: self.xy(),
                        rgb: color.bytes,
                        out_of_gamut: color.out_of_gamut,
                    });
                    self.written += 1;
                    self.out_of_gamut += usize::from(color.out_of_gamut);
                }
                self.last = Last::Write;
                self.advance();
                (Line::Write, Milestone::Write)
            }
            Next::Done => {
                self.next = Next::Finished;
                self.last = Last::Done;
                self.inside = None;
                self.color = None;
                (Line::Done, Milestone::Phase)
            }
            Next::Finished => return None,
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let stage = self.stage();
        let focus = self.focus().unwrap_or([self.i, self.j]);
        let xy = self.focus_xy();
        let color = self.color;
        let text = |f: fn(&ChartColor) -> [f64; 3]| {
            move || color.map_or(VarValue::Text("?".to_owned()), |c| triple(f(&c)).into())
        };
        let in_row = self.last != Last::Done && self.last != Last::Nothing;
        StepInfo::new(self.narration())
            .var("j", shown(u8::from(in_row), 1, || focus[1].into()))
            .var("i", shown(stage, 1, || focus[0].into()))
            .var("x", shown(stage, 1, || xy.map_or(0.0, |[x, _]| x).into()))
            .var("y", shown(stage, 1, || xy.map_or(0.0, |[_, y]| y).into()))
            .var(
                "inside",
                shown(stage, 2, || self.inside.unwrap_or(false).into()),
            )
            .var("XYZ", shown(stage, 3, text(|c| c.xyz)))
            .var("RGB", shown(stage, 4, text(|c| c.linear)))
            .var(
                "out of gamut",
                shown(stage, 5, || color.is_some_and(|c| c.out_of_gamut).into()),
            )
            .var("RGB in gamut", shown(stage, 5, text(|c| c.in_gamut)))
            .var(
                "max",
                shown(stage, 6, || color.map_or(0.0, |c| c.max).into()),
            )
            .var("RGB scaled", shown(stage, 6, text(|c| c.scaled)))
            .var("R'G'B'", shown(stage, 7, text(|c| c.display)))
            .var("pixels", self.written as i64)
    }

    fn tables(&self) -> Vec<Table> {
        let m = self.calibrated.xyz_to_rgb;
        vec![Table {
            title: format!("M^-1: XYZ to {} RGB", self.primaries.title()),
            columns: vec!["", "X", "Y", "Z"],
            rows: m
                .iter()
                .zip(["R", "G", "B"])
                .map(|(row, name)| {
                    std::iter::once(name.to_owned())
                        .chain(row.iter().map(|v| format!("{v:.6}")))
                        .collect()
                })
                .collect(),
            highlight: None,
        }]
    }

    fn scene(&self, items: &[ChartPixel]) -> Scene {
        let chart = ChartPlacement::scaled(self.n as f64);
        let mut scene = chart_frame_at(chart);
        super::push_colour_cells(&mut scene, items.iter().map(|p| (p.cell, p.rgb)));
        draw_locus_at(&mut scene, chart);
        let primaries = self.primaries.calibration().primaries.all();
        draw_triangle_at(&mut scene, primaries, Role::Guide, true, chart);
        scene.point(chart.at(self.white), "white", Role::Midpoint);
        if let Some(cell) = self.focus() {
            let at = DVec2::new(cell[0] as f64, cell[1] as f64);
            let corners = [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)]
                .map(|(dx, dy)| at + DVec2::new(dx, dy));
            for k in 0..4 {
                scene.segment(corners[k], corners[(k + 1) % 4], Role::Current);
            }
            let label = self
                .focus_xy()
                .map(|[x, y]| format!("({}, {})", num(x), num(y)))
                .unwrap_or_default();
            scene.point(at, label, Role::Current);
        }
        scene
    }

    fn items_hint(&self) -> usize {
        // The horseshoe covers a little under half of the 0.8 x 0.9 frame.
        (self.columns * self.rows / 2) as usize
    }
}

impl ChartColorsStepper {
    fn line(&mut self, next: Next, last: Last, line: Line) -> (Line, Milestone) {
        self.next = next;
        self.last = last;
        (line, Milestone::Line)
    }
}

impl AlgorithmSpec for ChartColors {
    type Input = ChartColorsInput;
    type Stepper = ChartColorsStepper;

    const META: Meta = Meta {
        id: "color.chart_colors",
        title: "The chart's colours",
        section: "2.4.4",
        chapter: crate::chapters::COLOUR,
    };

    fn presets() -> Vec<(&'static str, ChartColorsInput)> {
        input_presets().into()
    }

    fn example_input() -> ChartColorsInput {
        ChartColorsInput::default()
    }

    fn listing(input: &ChartColorsInput) -> Listing {
        match input.gamut {
            GamutHandling::Clip => Line::LISTING,
            GamutHandling::Desaturate => LISTING_DESATURATE,
        }
    }

    fn stepper(input: &ChartColorsInput) -> Result<Self::Stepper, InputError> {
        ChartColorsStepper::new(input)
    }

    fn output(input: &ChartColorsInput, items: &[ChartPixel]) -> Value {
        let pixels: Vec<Value> = items
            .iter()
            .map(|p| {
                json!({
                    "cell": p.cell,
                    "xy": p.xy,
                    "rgb": p.rgb,
                    "out_of_gamut": p.out_of_gamut,
                })
            })
            .collect();
        json!({
            "cells_per_unit": 10 * input.resolution,
            "pixels": pixels,
        })
    }
}
