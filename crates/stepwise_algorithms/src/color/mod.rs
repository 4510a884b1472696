//! Chapter 2, light and colour: the colorimetric data ([`data`], [`chromaticity`]) and the colour
//! model conversions of 2.4.4 and 2.5 as steppers, one file per algorithm; beside them the
//! constructions: the CIE chart with a colour's dominant wavelength ([`cie_chart`]), the chart in
//! XYZ space ([`xyz_space`]), a spectrum's luminous flux and colour ([`spectrum`]), and the chart's
//! and the HSV hexcone's colours pixel by pixel ([`chart_colors`], [`hexcone_colors`]).
//!
//! Each conversion follows the script's formulas or listing line by line; a step is one line. A
//! conversion's result is written once, by the last line, so its output is `null` until then; the
//! constructions write as they go (points, pixels, sums), and their outputs grow. Where
//! the script is wrong (the Luv `v'`, D65's white point, Planck's constants, ...) the algorithms do
//! the right thing and `docs/errata.md` says what the script prints.

#![allow(
    clippy::float_cmp,
    reason = "the script's conversions test exact values (v == 0, r == v, h == -1, h == 360)"
)]
#![allow(
    clippy::many_single_char_names,
    reason = "the script names its variables r, g, b, h, s, v, m, n, k"
)]

pub mod calibration;
pub mod chart_colors;
pub mod chromaticity;
pub mod cie_chart;
pub mod data;
pub mod hexcone_colors;
pub mod hsv_to_rgb;
pub mod rgb_to_cmy;
pub mod rgb_to_hsv;
pub mod rgb_to_yiq;
pub mod spectrum;
pub mod xyz_space;
pub mod xyz_to_lab;
pub mod xyz_to_luv;

use serde::{Deserialize, Serialize};
use stepwise_core::edit::{Choice, Editor, Field, Number};
use stepwise_core::{
    Anchor, DVec2, DVec3, Edit, InputError, Orbit, Panel, Role, Scene, Shape, VarValue, WorldRect,
};

/// Input of the conversions that start from an RGB colour.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RgbInput {
    /// Red, green and blue, each in [0, 1].
    pub rgb: [f64; 3],
}

/// A component between 0 and 1, on a slider.
pub const UNIT: Number = Number::range(0.0, 1.0).decimals(3).slider();

/// A chromaticity coordinate in a field: thousandths, as dragging on the chart snaps them.
pub const CHROMATICITY: Number = Number::range(0.0, 1.0).snap(0.001).speed(0.002);

impl Edit for RgbInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.reals(&Field::new("rgb", "colour").colour(), &mut self.rgb, &UNIT);
    }
}

/// The RGB colours of the conversions' preset rows.
pub fn rgb_presets() -> Vec<(&'static str, RgbInput)> {
    presets::ALL
        .iter()
        .map(|(name, rgb)| (*name, RgbInput { rgb: *rgb }))
        .collect()
}

impl RgbInput {
    /// Checks that every component is a finite number in [0, 1], naming `rgb[i]` otherwise.
    pub fn validated(&self) -> Result<[f64; 3], InputError> {
        for (i, value) in self.rgb.iter().enumerate() {
            check_unit(&format!("rgb[{i}]"), *value)?;
        }
        Ok(self.rgb)
    }
}

/// Which lightness formula the perception-oriented spaces use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Formula {
    /// The script's form (2.13, 2.14): L* = 25 (100 Y / Yw)^(1/3) - 16 and plain cube roots,
    /// meant for 100 Y / Yw of at least 1.
    Lecture,
    /// CIE 1976: L* = 116 f(Y / Yw) - 16 with f(t) = t^(1/3) above (6/29)^3 and the straight
    /// line t / (3 (6/29)^2) + 4/29 below, so that L* runs down to 0 at black.
    Cie1976,
}

impl Choice for Formula {
    // CIE 1976 first: a link without `formula` has always meant it.
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::Cie1976, "CIE 1976 (linear toe)"),
        (Self::Lecture, "lecture: 25 (100 Y/Yw)^(1/3) - 16"),
    ];
}

/// Pixels written so far as one image of true colours: each unit cell with its 8-bit RGB.
pub(crate) fn push_colour_cells(
    scene: &mut Scene,
    pixels: impl Iterator<Item = ([i64; 2], [u8; 3])>,
) {
    let (cells, colors): (Vec<[i64; 2]>, Vec<stepwise_core::Rgba>) = pixels
        .map(|(cell, [r, g, b])| (cell, [r, g, b, 255]))
        .unzip();
    if let Some(image) = stepwise_core::Image::from_cells(&cells, &colors) {
        scene.push(Shape::Image(image));
    }
}

/// A chromaticity (x, y) with its handle on the chart.
pub fn chart_field(name: &'static str, label: &'static str) -> Field {
    Field::new(name, label).placed(stepwise_core::edit::Place::Point {
        x: 0,
        y: 1,
        scale: CHART_SCALE,
    })
}

/// Tristimulus values in fields.
const TRISTIMULUS: Number = Number::range(0.0, 1000.0).speed(0.5).decimals(3);

impl Edit for XyzInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        let names = &["X", "Y", "Z"];
        e.reals(
            &Field::new("xyz", "colour X Y Z").components(names),
            &mut self.xyz,
            &TRISTIMULUS,
        );
        let white = Field::new("white", "white Xw Yw Zw").components(&["Xw", "Yw", "Zw"]);
        e.reals(&white, &mut self.white, &TRISTIMULUS);
        e.choose(
            &Field::new("formula", "formula").or_first(),
            &mut self.formula,
        );
    }
}

impl Formula {
    /// The name as the input spells it.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Lecture => "lecture",
            Self::Cie1976 => "cie1976",
        }
    }
}

/// Where CIE 1976's straight toe begins: (6/29)^3.
pub const CIE_EPSILON: f64 = 216.0 / 24_389.0;

/// CIE 1976's f(t): the cube root above [`CIE_EPSILON`], the straight line t / (3 (6/29)^2) + 4/29
/// below it, which meets the cube root with the same slope.
pub fn cie_f(t: f64) -> f64 {
    if t > CIE_EPSILON {
        t.cbrt()
    } else {
        t * 841.0 / 108.0 + 4.0 / 29.0
    }
}

/// L* from the luminance ratio t = Y / Yw in either formula.
pub fn lightness(t: f64, formula: Formula) -> f64 {
    match formula {
        Formula::Lecture => 25.0 * (100.0 * t).cbrt() - 16.0,
        Formula::Cie1976 => 116.0 * cie_f(t) - 16.0,
    }
}

/// Input of the perception-oriented conversions (2.5.5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct XyzInput {
    /// The colour's tristimulus values X, Y, Z (not negative).
    pub xyz: [f64; 3],
    /// The white point's tristimulus values Xw, Yw, Zw (positive), on the same scale as `xyz`.
    pub white: [f64; 3],
    /// The lightness formula: `lecture` or `cie1976`.
    pub formula: Formula,
}

impl XyzInput {
    /// Checks that the colour's values are finite and not negative and the white's positive.
    pub fn validated(&self) -> Result<([f64; 3], [f64; 3]), InputError> {
        for (i, value) in self.xyz.iter().enumerate() {
            let field = format!("xyz[{i}]");
            check_finite(&field, *value)?;
            if *value < 0.0 {
                return Err(InputError::field(
                    field,
                    format!(
                        "{} is negative; tristimulus values are at least 0",
                        num(*value)
                    ),
                ));
            }
        }
        for (i, value) in self.white.iter().enumerate() {
            let field = format!("white[{i}]");
            check_finite(&field, *value)?;
            if *value <= 0.0 {
                return Err(InputError::field(
                    field,
                    format!(
                        "{} is not positive; a white point is bright in X, Y and Z",
                        num(*value)
                    ),
                ));
            }
        }
        Ok((self.xyz, self.white))
    }

    /// An example: a warm orange seen under D65, both on the scale Yw = 100.
    pub fn example(formula: Formula) -> Self {
        Self {
            xyz: [41.24, 34.5, 8.2],
            // D65_WHITE_XYZ to four decimals, as a student types it into the field.
            white: [95.0456, 100.0, 108.9058],
            formula,
        }
    }
}

/// D65's tristimulus values on the scale Yw = 100, from its standard chromaticity (0.3127, 0.3290).
pub const D65_WHITE_XYZ: [f64; 3] = [
    0.3127 / 0.3290 * 100.0,
    100.0,
    (1.0 - 0.3127 - 0.3290) / 0.3290 * 100.0,
];

/// Named colours for the examples and the app's presets.
pub mod presets {
    /// An orange between red and yellow: the hue lies in the first sector.
    pub const ORANGE: [f64; 3] = [1.0, 0.6, 0.2];
    /// A muted teal, neither saturated nor bright.
    pub const TEAL: [f64; 3] = [0.2, 0.5, 0.45];
    /// A violet whose hue lies between blue and magenta.
    pub const VIOLET: [f64; 3] = [0.55, 0.25, 0.9];
    /// Middle grey: saturation 0, hue undefined.
    pub const GREY: [f64; 3] = [0.5, 0.5, 0.5];
    /// Pure red: hue 0.
    pub const RED: [f64; 3] = [1.0, 0.0, 0.0];
    /// Yellow: red and green tie for the maximum.
    pub const YELLOW: [f64; 3] = [1.0, 1.0, 0.0];
    /// Every named colour with its name.
    pub const ALL: [(&str, [f64; 3]); 6] = [
        ("orange", ORANGE),
        ("teal", TEAL),
        ("violet", VIOLET),
        ("grey", GREY),
        ("red", RED),
        ("yellow", YELLOW),
    ];
}

/// Checks that `value` is a finite number in [0, 1].
pub(crate) fn check_unit(field: &str, value: f64) -> Result<f64, InputError> {
    check_finite(field, value)?;
    if (0.0..=1.0).contains(&value) {
        Ok(value)
    } else {
        Err(InputError::field(
            field,
            format!(
                "{} is outside [0, 1]; components lie between 0 and 1",
                num(value)
            ),
        ))
    }
}

/// Checks that `value` is a finite number.
pub(crate) fn check_finite(field: &str, value: f64) -> Result<f64, InputError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(InputError::field(field, "is not a finite number"))
    }
}

/// A number as the narration and the panels show it (up to four decimals, no `-0`).
pub(crate) fn num(value: f64) -> String {
    let value = if value == 0.0 { 0.0 } else { value };
    VarValue::Real(value).to_string()
}

/// A triple as the narration shows it: `(0.1, 0.2, 0.3)`.
pub(crate) fn triple(values: [f64; 3]) -> String {
    format!(
        "({}, {}, {})",
        num(values[0]),
        num(values[1]),
        num(values[2])
    )
}

/// A number of any size as the narration shows it: like [`num`] between 0.001 and a million,
/// in scientific notation (four decimals) beyond.
pub(crate) fn compact(value: f64) -> String {
    if value != 0.0 && !(1e-3..1e6).contains(&value.abs()) {
        format!("{value:.4e}")
    } else {
        num(value)
    }
}

/// A triple of numbers of any size: `(1.2e-5, 0.5, 3)`.
pub(crate) fn compact_triple(values: [f64; 3]) -> String {
    format!(
        "({}, {}, {})",
        compact(values[0]),
        compact(values[1]),
        compact(values[2])
    )
}

/// A variable that may not be computed yet: its value, or `?`.
pub(crate) fn maybe(value: Option<f64>) -> VarValue {
    value.map_or_else(|| VarValue::Text("?".to_owned()), VarValue::Real)
}

/// Side of the RGB cube and height of the hexcone in scene units.
const SPACE_UNIT: f64 = 10.0;

/// The RGB cube in space: R along x, G up, B toward the viewer; corners labelled; `point` (if any)
/// with dashed lines showing its coordinates.
pub(crate) fn rgb_cube(scene: &mut Scene, point: Option<([f64; 3], String)>, names: [&str; 8]) {
    let corner = |bits: usize| {
        DVec3::new(
            (bits & 1) as f64 * SPACE_UNIT,
            ((bits >> 1) & 1) as f64 * SPACE_UNIT,
            ((bits >> 2) & 1) as f64 * SPACE_UNIT,
        )
    };
    for a in 0..8 {
        for bit in [1, 2, 4] {
            if a & bit == 0 {
                scene.segment3(corner(a), corner(a | bit), Role::Guide, false);
            }
        }
    }
    scene.segment3(corner(0), corner(7), Role::Grid, true);
    for (bits, name) in names.iter().enumerate() {
        scene.point3(corner(bits), *name, Role::Label);
    }
    if let Some((rgb, label)) = point {
        let at = DVec3::from_array(rgb) * SPACE_UNIT;
        let foot = DVec3::new(at.x, 0.0, at.z);
        scene.segment3(DVec3::new(at.x, 0.0, 0.0), foot, Role::Guide, true);
        scene.segment3(foot, at, Role::Guide, true);
        scene.point3(at, label, Role::Current);
    }
}

/// Corner names of the RGB cube, indexed by bits (1 red, 2 green, 4 blue).
pub(crate) const RGB_CORNERS: [&str; 8] =
    ["black", "R", "G", "yellow", "B", "magenta", "cyan", "white"];

/// The hexcone's rim vertex for hue sector `i` (0 red, 1 yellow, ... 5 magenta) at height 1.
fn hex_vertex(i: usize) -> DVec3 {
    let angle = (i % 6) as f64 * std::f64::consts::FRAC_PI_3;
    DVec3::new(angle.cos(), 1.0, -angle.sin()) * SPACE_UNIT
}

/// The point of the hexcone for hue `h` (degrees, -1 for none), saturation `s` and value `v`: at
/// height `v`, a fraction `s` of the way from the axis to the rim of the hexagon of size `v`.
pub(crate) fn hexcone_point(h: f64, s: f64, v: f64) -> DVec3 {
    if h < 0.0 {
        return DVec3::new(0.0, v * SPACE_UNIT, 0.0);
    }
    let sector = (h.rem_euclid(360.0)) / 60.0;
    let i = sector.floor() as usize;
    let f = sector - i as f64;
    let rim = hex_vertex(i).lerp(hex_vertex(i + 1), f);
    DVec3::new(rim.x * s * v, v * SPACE_UNIT, rim.z * s * v)
}

/// The HSV hexcone: black at the apex, the hexagon of full value on top with its hues named. Its
/// edges are drawn in the colours they stand for: the rim through the hues, each edge from the
/// apex from black to its hue.
pub(crate) fn hexcone(scene: &mut Scene) {
    /// Pieces per edge, so that the colour changes smoothly along it.
    const PIECES: u32 = 10;
    let apex = DVec3::ZERO;
    let top = DVec3::new(0.0, SPACE_UNIT, 0.0);
    let names = [
        "R 0°",
        "yellow 60°",
        "G 120°",
        "cyan 180°",
        "B 240°",
        "magenta 300°",
    ];
    for (i, name) in names.iter().enumerate() {
        let start = i as f64 * 60.0;
        for piece in 0..PIECES {
            let (a, b) = (f64::from(piece), f64::from(piece + 1));
            let along = |t: f64| t / f64::from(PIECES);
            // Along the rim, the hue turns; up the edge, the value grows.
            let color = Role::Rgb(hsv_bytes(start + 60.0 * along(a + 0.5), 1.0, 1.0));
            scene.segment3(
                hexcone_point(start + 60.0 * along(a), 1.0, 1.0),
                hexcone_point(start + 60.0 * along(b), 1.0, 1.0),
                color,
                false,
            );
            let color = Role::Rgb(hsv_bytes(start, 1.0, along(a + 0.5)));
            scene.segment3(
                hexcone_point(start, 1.0, along(a)),
                hexcone_point(start, 1.0, along(b)),
                color,
                false,
            );
        }
        scene.point3(hex_vertex(i), *name, Role::Label);
    }
    scene.segment3(apex, top, Role::Grid, true);
    scene.point3(apex, "black V = 0", Role::Label);
    scene.point3(top, "white", Role::Label);
}

/// The colour of hue `h` (degrees), saturation `s` and value `v` as bytes, in closed form: the
/// colours drawn on the hexcone and in swatches (the steppers compute it line by line).
pub(crate) fn hsv_bytes(h: f64, s: f64, v: f64) -> [u8; 3] {
    let sector = h.rem_euclid(360.0) / 60.0;
    let f = sector.fract();
    let hue = match sector.floor() as u8 {
        0 => [1.0, f, 0.0],
        1 => [1.0 - f, 1.0, 0.0],
        2 => [0.0, 1.0, f],
        3 => [0.0, 1.0 - f, 1.0],
        4 => [f, 0.0, 1.0],
        _ => [1.0, 0.0, 1.0 - f],
    };
    hue.map(|c: f64| to_byte(v * (1.0 - s + s * c)))
}

/// A panel of colour swatches, each a square of its colour over its name: what a colour
/// conversion is about, shown as colour.
pub(crate) fn swatches(entries: &[(String, [u8; 3])]) -> Panel {
    const SIDE: f64 = 4.0;
    const GAP: f64 = 2.0;
    let count = entries.len().max(1) as f64;
    let mut panel = Scene::new(WorldRect::from_corners(
        DVec2::new(-GAP, -2.5),
        DVec2::new(count * (SIDE + GAP), SIDE + 0.5),
    ))
    .titled("colours");
    for (index, (name, rgb)) in entries.iter().enumerate() {
        let left = index as f64 * (SIDE + GAP);
        let corners = [
            DVec2::new(left, 0.0),
            DVec2::new(left + SIDE, 0.0),
            DVec2::new(left + SIDE, SIDE),
            DVec2::new(left, SIDE),
        ];
        panel.push(Shape::Polygon {
            points: corners.to_vec(),
            role: Role::Rgb(*rgb),
        });
        // A thin frame, so that a white (or a black) swatch shows on either theme.
        for (k, corner) in corners.iter().enumerate() {
            panel.segment(*corner, corners[(k + 1) % 4], Role::Guide);
        }
        panel.text(
            DVec2::new(left + SIDE / 2.0, -1.2),
            name.clone(),
            Anchor::Center,
            Role::Label,
        );
    }
    Panel::Scene(Box::new(panel))
}

/// The hexagon of value `v` scaled by `s`, dashed, in `role` (the slice a computed V or S picks).
pub(crate) fn hex_slice(scene: &mut Scene, s: f64, v: f64, role: Role) {
    for i in 0..6 {
        let a = hexcone_point(f64::from(i) * 60.0, s, v);
        let b = hexcone_point(f64::from(i + 1) * 60.0, s, v);
        scene.segment3(a, b, role, true);
    }
}

/// A scene in space seen from the default orbit.
pub(crate) fn space_scene() -> Scene {
    Scene::new_space(Orbit::default())
}

/// World units per unit of chromaticity in the chart scenes (0.8 of x spans 24 units).
pub const CHART_SCALE: f64 = 30.0;

/// Where a chromaticity chart sits in a scene: world units per unit of chromaticity and the world
/// position of the chart's origin (x, y) = (0, 0). Lengths that belong to the drawing rather than
/// to the chart (label offsets) grow with the scale, so a chart looks the same at any scale.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChartPlacement {
    /// World units per unit of chromaticity.
    pub scale: f64,
    /// Where (0, 0) lies.
    pub origin: DVec2,
}

impl ChartPlacement {
    /// The placement of the chart scenes: [`CHART_SCALE`] with the origin at the world's origin.
    pub const STANDARD: Self = Self::scaled(CHART_SCALE);

    /// A chart at `scale` world units per unit of chromaticity with its origin at the world's.
    pub const fn scaled(scale: f64) -> Self {
        Self {
            scale,
            origin: DVec2::ZERO,
        }
    }

    /// A chromaticity in world coordinates.
    pub fn at(self, xy: [f64; 2]) -> DVec2 {
        self.origin + DVec2::new(xy[0], xy[1]) * self.scale
    }

    /// A drawing length given for the standard scale, at this placement's scale.
    pub fn length(self, standard: f64) -> f64 {
        standard * (self.scale / CHART_SCALE)
    }

    /// A drawing offset given for the standard scale, at this placement's scale.
    pub fn offset(self, x: f64, y: f64) -> DVec2 {
        DVec2::new(self.length(x), self.length(y))
    }

    /// The part of the world the chart's frame and labels need.
    pub fn view(self) -> WorldRect {
        WorldRect::from_corners(self.origin + self.offset(-2.5, -2.0), self.at([0.85, 0.93]))
    }
}

/// A chromaticity in the chart's world coordinates.
pub(crate) fn chart_point(xy: [f64; 2]) -> DVec2 {
    ChartPlacement::STANDARD.at(xy)
}

/// An empty chromaticity chart: axes from 0 to 0.8 (x) and 0 to 0.9 (y) with a tick every 0.1.
pub(crate) fn chart_frame() -> Scene {
    chart_frame_at(ChartPlacement::STANDARD)
}

/// An empty chromaticity chart at `chart`, showing just the chart.
pub(crate) fn chart_frame_at(chart: ChartPlacement) -> Scene {
    let mut scene = Scene::new(chart.view());
    chart_axes(&mut scene, chart);
    scene.readout = Some(stepwise_core::Readout {
        origin: chart.origin,
        per_unit: DVec2::splat(chart.scale),
        decimals: 4,
        names: ["x", "y"],
        cells: None,
    });
    scene
}

/// The chart's axes with a grid line and a label every 0.1.
pub(crate) fn chart_axes(scene: &mut Scene, chart: ChartPlacement) {
    let origin = chart.at([0.0, 0.0]);
    scene.segment(origin, chart.at([0.8, 0.0]), Role::Grid);
    scene.segment(origin, chart.at([0.0, 0.9]), Role::Grid);
    for k in 1..=8 {
        let x = f64::from(k) / 10.0;
        scene.segment(chart.at([x, 0.0]), chart.at([x, 0.9]), Role::Grid);
        scene.text(
            chart.at([x, 0.0]) - chart.offset(0.0, 0.8),
            format!("{x:.1}"),
            Anchor::Center,
            Role::Label,
        );
    }
    for k in 1..=9 {
        let y = f64::from(k) / 10.0;
        scene.segment(chart.at([0.0, y]), chart.at([0.8, y]), Role::Grid);
        scene.text(
            chart.at([0.0, y]) - chart.offset(0.4, 0.0),
            format!("{y:.1}"),
            Anchor::Right,
            Role::Label,
        );
    }
    scene.text(
        chart.at([0.8, 0.0]) + chart.offset(1.0, 0.0),
        "x",
        Anchor::Left,
        Role::Label,
    );
    scene.text(
        chart.at([0.0, 0.9]) + chart.offset(0.0, 0.8),
        "y",
        Anchor::Center,
        Role::Label,
    );
}

/// The spectral locus (5 nm) as a solid outline closed by the dashed purple line, with a few
/// wavelengths labelled.
pub(crate) fn draw_locus(scene: &mut Scene) {
    draw_locus_at(scene, ChartPlacement::STANDARD);
}

/// [`draw_locus`] at `chart`.
pub(crate) fn draw_locus_at(scene: &mut Scene, chart: ChartPlacement) {
    let locus = chromaticity::chart_spectral_locus();
    for pair in locus.windows(2) {
        scene.segment(
            chart.at([pair[0][1], pair[0][2]]),
            chart.at([pair[1][1], pair[1][2]]),
            Role::Ideal,
        );
    }
    let [violet, red] = chromaticity::purple_line();
    scene.dashed(chart.at(violet), chart.at(red), Role::Ideal);
    for [nm, x, y] in &locus {
        let nm = *nm as u32;
        if [460, 480, 500, 520, 540, 560, 580, 600, 620].contains(&nm) {
            scene.text(
                chart.at([*x, *y]) + chart.offset(0.6, 0.3),
                format!("{nm}"),
                Anchor::Left,
                Role::Label,
            );
        }
    }
}

/// A triangle of primaries as an outline with its corners named.
pub(crate) fn draw_triangle(scene: &mut Scene, primaries: [[f64; 2]; 3], role: Role, names: bool) {
    draw_triangle_at(scene, primaries, role, names, ChartPlacement::STANDARD);
}

/// [`draw_triangle`] at `chart`.
pub(crate) fn draw_triangle_at(
    scene: &mut Scene,
    primaries: [[f64; 2]; 3],
    role: Role,
    names: bool,
    chart: ChartPlacement,
) {
    for i in 0..3 {
        scene.segment(
            chart.at(primaries[i]),
            chart.at(primaries[(i + 1) % 3]),
            role,
        );
    }
    if names {
        for (xy, name) in primaries.iter().zip(["R", "G", "B"]) {
            scene.point(chart.at(*xy), name, role);
        }
    }
}

/// Checks a chromaticity: finite, both coordinates in [0, 1], x + y at most 1 (so that
/// z = 1 - x - y is not negative).
pub(crate) fn check_xy(field: &str, xy: [f64; 2]) -> Result<(), InputError> {
    for (i, value) in xy.iter().enumerate() {
        let field = format!("{field}[{i}]");
        check_finite(&field, *value)?;
        if !(0.0..=1.0).contains(value) {
            return Err(InputError::field(
                field,
                format!(
                    "{} is outside [0, 1]; chromaticity coordinates lie between 0 and 1",
                    num(*value)
                ),
            ));
        }
    }
    if xy[0] + xy[1] > 1.0 {
        return Err(InputError::field(
            field,
            format!(
                "x + y = {} exceeds 1, so z = 1 - x - y would be negative",
                num(xy[0] + xy[1])
            ),
        ));
    }
    Ok(())
}

/// sRGB's transfer function (IEC 61966-2-1): a linear component in [0, 1] to the value a display
/// is driven with, 12.92 c up to 0.0031308 and 1.055 c^(1/2.4) - 0.055 above.
pub fn srgb_transfer(linear: f64) -> f64 {
    if linear <= 0.003_130_8 {
        12.92 * linear
    } else {
        1.055 * linear.powf(1.0 / 2.4) - 0.055
    }
}

/// A display value in [0, 1] (clamped) as an 8-bit code.
pub fn to_byte(value: f64) -> u8 {
    (value.clamp(0.0, 1.0) * 255.0).round() as u8
}

/// The RGB cube's edges as polylines and its chromatic corners, in an opponent plane.
pub(crate) type CubeImage = (Vec<Vec<[f64; 2]>>, Vec<(&'static str, [f64; 2])>);

/// The image of the RGB cube (sRGB primaries and white D65, scaled to the luminance of `white`) in
/// an opponent plane: each of the cube's twelve edges sampled and mapped by `to_opponent` (XYZ to
/// (L, first, second)), and the six chromatic corners. This is the distortion the script's Fig. 2.20
/// shows: straight edges of the cube become curves, equal steps unequal.
pub(crate) fn cube_image(white: [f64; 3], to_opponent: impl Fn([f64; 3]) -> [f64; 3]) -> CubeImage {
    let Ok(srgb) = calibration::calibrate(&calibration::presets::srgb()) else {
        return (Vec::new(), Vec::new());
    };
    let rgb_of = |bits: u8| {
        [
            f64::from(bits & 1),
            f64::from((bits >> 1) & 1),
            f64::from((bits >> 2) & 1),
        ]
    };
    let plane = |rgb: [f64; 3]| {
        let xyz = calibration::apply(&srgb.rgb_to_xyz, rgb).map(|c| c * white[1]);
        let [_, first, second] = to_opponent(xyz);
        [first, second]
    };
    let mut edges = Vec::new();
    for from in 0_u8..8 {
        for bit in [1_u8, 2, 4] {
            if from & bit == 0 {
                let (a, b) = (rgb_of(from), rgb_of(from | bit));
                let samples = (0..=16)
                    .map(|k| {
                        let t = f64::from(k) / 16.0;
                        plane([0, 1, 2].map(|i| a[i] + (b[i] - a[i]) * t))
                    })
                    .filter(|p| p.iter().all(|v| v.is_finite()))
                    .collect();
                edges.push(samples);
            }
        }
    }
    let corners = [(1, "R"), (3, "Y"), (2, "G"), (6, "C"), (4, "B"), (5, "M")]
        .map(|(bits, name)| (name, plane(rgb_of(bits))));
    (edges, corners.to_vec())
}

/// Draws a [`cube_image`] into an opponent plane (world units are tenths of the coordinates).
pub(crate) fn draw_cube_image(scene: &mut Scene, image: &CubeImage) {
    let (edges, corners) = image;
    for edge in edges {
        for pair in edge.windows(2) {
            scene.dashed(
                DVec2::from_array(pair[0]) / 10.0,
                DVec2::from_array(pair[1]) / 10.0,
                Role::Guide,
            );
        }
    }
    for (name, at) in corners {
        scene.text(
            DVec2::from_array(*at) / 10.0,
            *name,
            Anchor::Center,
            Role::Guide,
        );
    }
}

/// The plane of two opponent axes (a*, b* or u*, v*) with the colour's point and an L* scale
/// beside it: world units are tenths of the coordinates.
pub(crate) fn opponent_plane(
    names: [&str; 2],
    lightness: Option<f64>,
    point: Option<[f64; 2]>,
    cube: &CubeImage,
) -> Scene {
    // Room for the colour and the cube's image, and at least for |coordinates| <= 100.
    let cube_reach = cube
        .0
        .iter()
        .flatten()
        .fold(0.0_f64, |m, [a, b]| m.max(a.abs()).max(b.abs()));
    let reach = point
        .map_or(100.0_f64, |[a, b]| a.abs().max(b.abs()).max(100.0))
        .max(cube_reach)
        / 10.0;
    let mut scene = Scene::new(WorldRect::from_corners(
        DVec2::new(-reach - 1.5, -reach - 1.5),
        DVec2::new(reach + 9.0, reach + 1.5),
    ));
    let [first, second] = names;
    scene.segment(DVec2::new(-reach, 0.0), DVec2::new(reach, 0.0), Role::Grid);
    scene.segment(DVec2::new(0.0, -reach), DVec2::new(0.0, reach), Role::Grid);
    scene.push(Shape::Ellipse {
        center: DVec2::ZERO,
        radii: DVec2::splat(5.0),
        role: Role::Grid,
    });
    scene.text(
        DVec2::new(reach, 0.6),
        format!("+{first} red"),
        Anchor::Right,
        Role::Label,
    );
    scene.text(
        DVec2::new(-reach, 0.6),
        format!("-{first} green"),
        Anchor::Left,
        Role::Label,
    );
    scene.text(
        DVec2::new(0.4, reach),
        format!("+{second} yellow"),
        Anchor::Left,
        Role::Label,
    );
    scene.text(
        DVec2::new(0.4, -reach),
        format!("-{second} blue"),
        Anchor::Left,
        Role::Label,
    );
    scene.text(DVec2::new(5.0, -0.6), "50", Anchor::Center, Role::Label);
    // The L* scale: 0 at the bottom, 100 at the top.
    let x = reach + 3.5;
    let at = |l: f64| DVec2::new(x, -reach + l / 100.0 * 2.0 * reach);
    scene.segment(at(0.0), at(100.0), Role::Guide);
    scene.text(
        at(0.0) + DVec2::new(0.5, 0.0),
        "L* 0",
        Anchor::Left,
        Role::Label,
    );
    scene.text(
        at(100.0) + DVec2::new(0.5, 0.0),
        "100",
        Anchor::Left,
        Role::Label,
    );
    if let Some(l) = lightness {
        scene.point(
            at(l.clamp(-20.0, 120.0)),
            format!("L* = {}", num(l)),
            Role::Current,
        );
    }
    draw_cube_image(&mut scene, cube);
    if let Some([a, b]) = point {
        let p = DVec2::new(a, b) / 10.0;
        scene.dashed(DVec2::ZERO, p, Role::Guide);
        scene.point(p, format!("({}, {})", num(a), num(b)), Role::Current);
    }
    scene
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_components_name_the_field() {
        let input = RgbInput {
            rgb: [0.5, 1.5, 0.0],
        };
        assert_eq!(
            input.validated(),
            Err(InputError::field(
                "rgb[1]",
                "1.5 is outside [0, 1]; components lie between 0 and 1"
            ))
        );
        let input = RgbInput {
            rgb: [f64::NAN, 0.0, 0.0],
        };
        assert_eq!(
            input.validated(),
            Err(InputError::field("rgb[0]", "is not a finite number"))
        );
    }

    #[test]
    fn hexcone_points_lie_on_the_rim_at_full_saturation() {
        let red = hexcone_point(0.0, 1.0, 1.0);
        assert!((red - hex_vertex(0)).length() < 1e-9);
        let orange = hexcone_point(30.0, 1.0, 1.0);
        assert!((orange - hex_vertex(0).lerp(hex_vertex(1), 0.5)).length() < 1e-9);
        assert_eq!(hexcone_point(-1.0, 0.0, 0.5), DVec3::new(0.0, 5.0, 0.0));
    }
}
