//! Inputs that describe themselves.
//!
//! Every algorithm's input implements [`Edit`] once, beside its type: it walks its fields and hands
//! each one, with its [`Field`] description, to an [`Editor`]. The editors are written once for
//! every input: the share-link writer and reader ([`crate::link`]), the schema that `stepwise
//! describe` prints ([`Schema`]), the drag handles on the canvas ([`Handles`], [`Drag`],
//! [`Click`]), and the app's egui editor. Adding a field kind means adding it here, not to every
//! algorithm.
//!
//! ```
//! use stepwise_core::edit::{Edit, Editor, Field, LinkWriter, Number};
//!
//! struct Line { from: [i64; 2], to: [i64; 2] }
//!
//! impl Edit for Line {
//!     fn edit(&mut self, e: &mut dyn Editor) {
//!         let pixel = Number::range(-100.0, 100.0).snap(1.0);
//!         e.integers(&Field::new("from", "from").point(), &mut self.from, &pixel);
//!         e.integers(&Field::new("to", "to").point(), &mut self.to, &pixel);
//!     }
//! }
//!
//! let mut line = Line { from: [0, 0], to: [11, -4] };
//! let mut writer = LinkWriter::default();
//! line.edit(&mut writer);
//! assert_eq!(writer.params, [("from".into(), "0,0".into()), ("to".into(), "11,-4".into())]);
//! ```

use glam::DVec2;
use serde::Serialize;

/// How a number is bounded, edited and snapped.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Number {
    /// Smallest accepted value.
    pub min: f64,
    /// Largest accepted value.
    pub max: f64,
    /// Dragged values (fields and handles) round to multiples of this; 0 keeps them as they are.
    pub snap: f64,
    /// Change per pixel when a field is dragged.
    pub speed: f64,
    /// Decimals shown in fields.
    pub decimals: usize,
    /// Shown as a slider rather than a drag field.
    pub slider: bool,
    /// A slider with a logarithmic scale.
    pub logarithmic: bool,
}

impl Number {
    /// A number between `min` and `max`, dragged in steps of a hundredth of the range.
    pub const fn range(min: f64, max: f64) -> Self {
        Self {
            min,
            max,
            snap: 0.0,
            speed: 0.0,
            decimals: 4,
            slider: false,
            logarithmic: false,
        }
    }

    /// Dragged values round to multiples of `snap`.
    #[must_use]
    pub const fn snap(mut self, snap: f64) -> Self {
        self.snap = snap;
        self
    }

    /// Change per pixel of a drag.
    #[must_use]
    pub const fn speed(mut self, speed: f64) -> Self {
        self.speed = speed;
        self
    }

    /// Decimals shown in fields.
    #[must_use]
    pub const fn decimals(mut self, decimals: usize) -> Self {
        self.decimals = decimals;
        self
    }

    /// Shown as a slider.
    #[must_use]
    pub const fn slider(mut self) -> Self {
        self.slider = true;
        self
    }

    /// Shown as a logarithmic slider.
    #[must_use]
    pub const fn logarithmic(mut self) -> Self {
        self.slider = true;
        self.logarithmic = true;
        self
    }

    /// The drag speed: as given, or the snap step, or a two-hundredth of the range.
    pub fn drag_speed(&self) -> f64 {
        if self.speed > 0.0 {
            self.speed
        } else if self.snap > 0.0 {
            self.snap.min((self.max - self.min) / 200.0).max(1e-6)
        } else {
            ((self.max - self.min) / 200.0).max(1e-6)
        }
    }

    /// `value` snapped and clamped to the range.
    pub fn snapped(&self, value: f64) -> f64 {
        let value = if self.snap > 0.0 {
            (value / self.snap).round() * self.snap
        } else {
            value
        };
        let value = value.clamp(self.min, self.max);
        // Keep -0 out of fields and links.
        if value == 0.0 { 0.0 } else { value }
    }
}

/// Where a field's drag handles sit on the canvas.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Place {
    /// One handle at world (v\[x\] * scale, v\[y\] * scale).
    Point {
        /// The component drawn across.
        x: usize,
        /// The component drawn upwards.
        y: usize,
        /// World units per input unit.
        scale: f64,
    },
    /// A length (a radius, a semi-axis) measured from `origin` along `along`.
    Length {
        /// Where the length starts, in world coordinates.
        #[serde(skip)]
        origin: DVec2,
        /// The direction it is measured in.
        along: Along,
    },
    /// A rectangle `[xmin, ymin, xmax, ymax]`: handles at its lower-left and upper-right corners,
    /// kept one snap step apart so the rectangle never empties.
    Rect,
    /// Every vertex of the first polygon, named `A, B, ...` or with a prefix (`C1, C2, ...`).
    Vertices {
        /// The names' prefix; empty for letters.
        prefix: &'static str,
    },
}

/// The direction a [`Place::Length`] handle is dragged in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Along {
    /// Along +x; the length is |x - origin.x|.
    X,
    /// Along +y; the length is |y - origin.y|.
    Y,
}

/// One field of an input: how links, the editor and the schema name and treat it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Field {
    /// The field's path in the JSON input (`from`, `primaries.r`).
    pub name: &'static str,
    /// Its key in share links (`r` for `radius`); the name unless given.
    pub key: &'static str,
    /// What the editor shows beside it.
    pub label: &'static str,
    /// Names of the components (`x`, `y`, `z`; `xmin`, ...), shown before each value.
    pub components: &'static [&'static str],
    /// What a link without this key means.
    pub missing: Missing,
    /// A choice whose first option is not written into links.
    pub omit_first: bool,
    /// Bounds per component, where they differ (hue, saturation, value); otherwise the field's
    /// [`Number`] holds for all.
    pub per_component: &'static [Number],
    /// Where its drag handles sit, if it has any.
    pub handle: Option<Place>,
    /// The scene panel its handles sit on (0: the main one).
    pub panel: usize,
    /// A click on the canvas background sets this point (the colour to analyse).
    pub picked_by_click: bool,
    /// The field is a colour: the editor shows its swatch.
    pub colour: bool,
}

/// What a share link that leaves a field out means.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Missing {
    /// The link is refused: the field is required.
    Refused,
    /// The field keeps the example input's value.
    Example,
    /// A choice gets its first option.
    FirstOption,
}

/// Component names of points.
pub const XYZW: &[&str] = &["x", "y", "z", "W"];
/// Component names of rectangles.
pub const RECT: &[&str] = &["xmin", "ymin", "xmax", "ymax"];
/// Component names of colours.
pub const RGB: &[&str] = &["r", "g", "b"];

impl Field {
    /// A field named `name` in JSON and links, shown as `label`.
    pub const fn new(name: &'static str, label: &'static str) -> Self {
        Self {
            name,
            key: name,
            label,
            components: XYZW,
            missing: Missing::Refused,
            omit_first: false,
            per_component: &[],
            handle: None,
            panel: 0,
            picked_by_click: false,
            colour: false,
        }
    }

    /// Its share-link key, when it differs from the name.
    #[must_use]
    pub const fn key(mut self, key: &'static str) -> Self {
        self.key = key;
        self
    }

    /// Component names.
    #[must_use]
    pub const fn components(mut self, components: &'static [&'static str]) -> Self {
        self.components = components;
        self
    }

    /// A link may leave it out; it then keeps the example input's value.
    #[must_use]
    pub const fn or_example(mut self) -> Self {
        self.missing = Missing::Example;
        self
    }

    /// A choice written into links only when it is not the first option; a link without it
    /// gets the first option.
    #[must_use]
    pub const fn omit_first(mut self) -> Self {
        self.omit_first = true;
        self.or_first()
    }

    /// A choice that a link may leave out; it then gets the first option.
    #[must_use]
    pub const fn or_first(mut self) -> Self {
        self.missing = Missing::FirstOption;
        self
    }

    /// Bounds per component.
    #[must_use]
    pub const fn per_component(mut self, numbers: &'static [Number]) -> Self {
        self.per_component = numbers;
        self
    }

    /// The bounds of component `index`.
    pub fn number<'a>(&'a self, index: usize, number: &'a Number) -> &'a Number {
        self.per_component.get(index).unwrap_or(number)
    }

    /// A point with a handle at its (x, y).
    #[must_use]
    pub const fn point(self) -> Self {
        self.placed(Place::Point {
            x: 0,
            y: 1,
            scale: 1.0,
        })
    }

    /// A field with handles placed as given.
    #[must_use]
    pub const fn placed(mut self, place: Place) -> Self {
        self.handle = Some(place);
        self
    }

    /// Its handles sit on panel `panel` of the scene (0 is the main panel).
    #[must_use]
    pub const fn in_panel(mut self, panel: usize) -> Self {
        self.panel = panel;
        self
    }

    /// A click on the canvas background sets it.
    #[must_use]
    pub const fn picked_by_click(mut self) -> Self {
        self.picked_by_click = true;
        self
    }

    /// A colour (its swatch is shown).
    #[must_use]
    pub const fn colour(mut self) -> Self {
        self.colour = true;
        self.components = RGB;
        self
    }
}

/// One option of a choice: its serde name (used in JSON and links) and its label.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct ChoiceOption {
    /// The name JSON and links use.
    pub name: String,
    /// What the editor shows.
    pub label: &'static str,
}

/// An enum field: its options in the order shown. Names come from the enum's serde form.
pub trait Choice: Copy + PartialEq + Serialize + 'static {
    /// Every option with its label.
    const OPTIONS: &'static [(Self, &'static str)];
}

/// Polygons as an editor sees them: vertices with `dim` components (2 or 3; a third component
/// is 0 in 2D).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Polygons {
    /// Components per vertex.
    pub dim: usize,
    /// The polygons' vertices.
    pub polygons: Vec<Vec<[f64; 3]>>,
}

impl Polygons {
    /// Polygons in the plane.
    pub fn from_2d<'a>(polygons: impl IntoIterator<Item = &'a [[f64; 2]]>) -> Self {
        Self {
            dim: 2,
            polygons: polygons
                .into_iter()
                .map(|p| p.iter().map(|[x, y]| [*x, *y, 0.0]).collect())
                .collect(),
        }
    }

    /// Polygons in space.
    pub fn from_3d<'a>(polygons: impl IntoIterator<Item = &'a [[f64; 3]]>) -> Self {
        Self {
            dim: 3,
            polygons: polygons.into_iter().map(<[[f64; 3]]>::to_vec).collect(),
        }
    }

    /// The polygons in the plane.
    pub fn to_2d(&self) -> Vec<Vec<[f64; 2]>> {
        self.polygons
            .iter()
            .map(|p| p.iter().map(|[x, y, _]| [*x, *y]).collect())
            .collect()
    }
}

/// Something that visits an input's fields: reads them, writes them, draws them or describes
/// them. Each method may change the value it is given.
pub trait Editor {
    /// Integers with a fixed number of components (a pixel, a radius, a size).
    fn integers(&mut self, field: &Field, values: &mut [i64], number: &Number);
    /// Reals with a fixed number of components (a coordinate, a point, a window, a colour).
    fn reals(&mut self, field: &Field, values: &mut [f64], number: &Number);
    /// Reals whose count may lie in `counts` (a homogeneous point with or without W).
    fn real_list(
        &mut self,
        field: &Field,
        values: &mut Vec<f64>,
        counts: (usize, usize),
        number: &Number,
    );
    /// One of `options`, by index.
    fn choice(&mut self, field: &Field, selected: &mut usize, options: &[ChoiceOption]);
    /// Yes or no.
    fn flag(&mut self, field: &Field, value: &mut bool);
    /// A list of polygons.
    fn polygons(&mut self, field: &Field, polygons: &mut Polygons, number: &Number);
    /// A field that may be absent. The editor may switch `present`; it returns whether the
    /// field's value is to be visited next (with the same `field`).
    fn optional(&mut self, field: &Field, present: &mut bool) -> bool;
}

impl dyn Editor + '_ {
    /// One integer.
    pub fn integer(&mut self, field: &Field, value: &mut i64, number: &Number) {
        self.integers(field, std::slice::from_mut(value), number);
    }

    /// One non-negative integer held as `u32` (an image size).
    pub fn size(&mut self, field: &Field, value: &mut u32, number: &Number) {
        let mut wide = i64::from(*value);
        self.integer(field, &mut wide, number);
        *value = u32::try_from(wide.max(0)).unwrap_or(u32::MAX);
    }

    /// One real.
    pub fn real(&mut self, field: &Field, value: &mut f64, number: &Number) {
        self.reals(field, std::slice::from_mut(value), number);
    }

    /// An enum field.
    pub fn choose<T: Choice>(&mut self, field: &Field, value: &mut T) {
        let options = choice_options::<T>();
        let mut selected = T::OPTIONS
            .iter()
            .position(|(option, _)| option == value)
            .unwrap_or(0);
        self.choice(field, &mut selected, &options);
        if let Some((option, _)) = T::OPTIONS.get(selected) {
            *value = *option;
        }
    }

    /// A field that may be absent; `default` fills it when an editor switches it on, and
    /// `inner` visits its value.
    pub fn option<T>(
        &mut self,
        field: &Field,
        value: &mut Option<T>,
        default: impl FnOnce() -> T,
        inner: impl FnOnce(&mut Self, &Field, &mut T),
    ) {
        let mut present = value.is_some();
        if self.optional(field, &mut present) && present {
            inner(self, field, value.get_or_insert_with(default));
        }
        if !present {
            *value = None;
        }
    }

    /// One polygon in the plane.
    pub fn polygon_2d(&mut self, field: &Field, polygon: &mut Vec<[f64; 2]>, number: &Number) {
        let mut polygons = Polygons::from_2d([polygon.as_slice()]);
        let before = polygons.clone();
        self.polygons(field, &mut polygons, number);
        if polygons != before {
            *polygon = polygons.to_2d().into_iter().flatten().collect();
        }
    }

    /// Polygons in the plane.
    pub fn polygons_2d(&mut self, field: &Field, value: &mut Vec<Vec<[f64; 2]>>, number: &Number) {
        let mut polygons = Polygons::from_2d(value.iter().map(Vec::as_slice));
        let before = polygons.clone();
        self.polygons(field, &mut polygons, number);
        if polygons != before {
            *value = polygons.to_2d();
        }
    }
}

/// The options of a choice, named by their serde form.
pub fn choice_options<T: Choice>() -> Vec<ChoiceOption> {
    T::OPTIONS
        .iter()
        .map(|(option, label)| ChoiceOption {
            name: serde_json::to_value(option)
                .ok()
                .and_then(|v| v.as_str().map(str::to_owned))
                .unwrap_or_default(),
            label,
        })
        .collect()
}

/// An input that describes itself to an [`Editor`].
pub trait Edit {
    /// Visits every field, in the order links list them.
    fn edit(&mut self, editor: &mut dyn Editor);
}

/// Formats a real for links and text fields: integers without a fraction, others in Rust's
/// shortest round-trip form; -0 as 0.
pub fn real_text(value: f64) -> String {
    let value = if value == 0.0 { 0.0 } else { value };
    if value.fract() == 0.0 && value.abs() < 1e15 {
        format!("{value:.0}")
    } else {
        format!("{value}")
    }
}

/// Reals separated by commas.
pub fn reals_text(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| real_text(*v))
        .collect::<Vec<_>>()
        .join(",")
}

/// Polygons as text: vertices' components separated by `,`, vertices by `;`, polygons by
/// `separator` (`|` in links, a new line in the editor).
pub fn polygons_text(polygons: &Polygons, separator: &str) -> String {
    polygons
        .polygons
        .iter()
        .map(|polygon| {
            polygon
                .iter()
                .map(|vertex| reals_text(&vertex[..polygons.dim.min(3)]))
                .collect::<Vec<_>>()
                .join(";")
        })
        .collect::<Vec<_>>()
        .join(separator)
}

/// Parses finite reals separated by commas.
pub fn parse_reals(text: &str) -> Option<Vec<f64>> {
    text.split(',')
        .map(|s| s.trim().parse::<f64>().ok().filter(|v| v.is_finite()))
        .collect()
}

/// At most 40 characters of `text`, for messages.
pub(crate) fn shorten(text: &str) -> String {
    let mut short: String = text.chars().take(40).collect();
    if text.chars().count() > 40 {
        short.push('…');
    }
    short
}

/// Reads polygons written by [`polygons_text`]: polygons separated by `|` or new lines.
pub fn parse_polygons(text: &str, dim: usize) -> Result<Polygons, String> {
    let names = if dim == 3 { "x,y,z" } else { "x,y" };
    let polygons = text
        .split(['\n', '|'])
        .map(str::trim)
        .filter(|line| !line.is_empty())
        .enumerate()
        .map(|(index, line)| {
            line.split(';')
                .map(str::trim)
                .filter(|v| !v.is_empty())
                .map(|vertex| {
                    parse_reals(vertex)
                        .filter(|v| v.len() == dim)
                        .map(|v| [v[0], v[1], v.get(2).copied().unwrap_or(0.0)])
                        .ok_or_else(|| {
                            format!(
                                "polygon {index}: vertex `{}` is not {dim} numbers {names}",
                                shorten(vertex)
                            )
                        })
                })
                .collect::<Result<Vec<_>, _>>()
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Polygons { dim, polygons })
}

/// Writes an input's share-link parameters, in the order of its fields.
#[derive(Debug, Default)]
pub struct LinkWriter {
    /// The parameters written so far.
    pub params: Vec<(String, String)>,
}

impl LinkWriter {
    fn push(&mut self, field: &Field, value: String) {
        self.params.push((field.key.to_owned(), value));
    }
}

impl Editor for LinkWriter {
    fn integers(&mut self, field: &Field, values: &mut [i64], _: &Number) {
        let text = values
            .iter()
            .map(i64::to_string)
            .collect::<Vec<_>>()
            .join(",");
        self.push(field, text);
    }

    fn reals(&mut self, field: &Field, values: &mut [f64], _: &Number) {
        self.push(field, reals_text(values));
    }

    fn real_list(&mut self, field: &Field, values: &mut Vec<f64>, _: (usize, usize), _: &Number) {
        self.push(field, reals_text(values));
    }

    fn choice(&mut self, field: &Field, selected: &mut usize, options: &[ChoiceOption]) {
        if field.omit_first && *selected == 0 {
            return;
        }
        if let Some(option) = options.get(*selected) {
            self.push(field, option.name.clone());
        }
    }

    fn flag(&mut self, field: &Field, value: &mut bool) {
        self.push(field, if *value { "1" } else { "0" }.to_owned());
    }

    fn polygons(&mut self, field: &Field, polygons: &mut Polygons, _: &Number) {
        self.push(field, polygons_text(polygons, "|"));
    }

    fn optional(&mut self, _: &Field, present: &mut bool) -> bool {
        *present
    }
}

/// Reads an input's fields from share-link parameters into an input that starts as the
/// example input. The first problem is kept in `error`; fields after it are left alone.
#[derive(Debug)]
pub struct LinkReader<'a> {
    params: &'a [(String, String)],
    /// Keys read so far, to report keys that belong to no field.
    used: Vec<&'static str>,
    /// The first problem found.
    pub error: Option<String>,
}

impl<'a> LinkReader<'a> {
    /// A reader of `params`.
    pub fn new(params: &'a [(String, String)]) -> Self {
        Self {
            params,
            used: Vec::new(),
            error: None,
        }
    }

    /// Reads `input` from the parameters; fails on the first bad or unknown parameter.
    pub fn read(params: &[(String, String)], input: &mut dyn Edit) -> Result<(), String> {
        let mut reader = LinkReader::new(params);
        input.edit(&mut reader);
        if let Some(error) = reader.error {
            return Err(error);
        }
        if let Some((key, _)) = params
            .iter()
            .find(|(key, _)| !reader.used.contains(&key.as_str()))
        {
            return Err(format!(
                "the link has `{}`, which this algorithm does not take",
                shorten(key)
            ));
        }
        Ok(())
    }

    /// The value of the field's key; records a missing required key as the error.
    fn value(&mut self, field: &Field) -> Option<&'a str> {
        if self.error.is_some() {
            return None;
        }
        self.used.push(field.key);
        let found = self
            .params
            .iter()
            .find(|(key, _)| key == field.key)
            .map(|(_, value)| value.as_str());
        if found.is_none() && field.missing == Missing::Refused {
            self.error = Some(format!("the link lacks `{}` ({})", field.key, field.label));
        }
        found
    }

    fn fail(&mut self, field: &Field, text: &str, expected: &str) {
        self.error = Some(format!(
            "`{}={}` is not {expected}",
            field.key,
            shorten(text)
        ));
    }
}

/// "2 whole numbers x,y" and the like, for messages.
fn expected(count: usize, kind: &str, field: &Field) -> String {
    let names = field
        .components
        .iter()
        .take(count)
        .copied()
        .collect::<Vec<_>>()
        .join(",");
    if count == 1 {
        format!("a {kind}")
    } else {
        format!("{count} {kind}s {names}")
    }
}

impl Editor for LinkReader<'_> {
    fn integers(&mut self, field: &Field, values: &mut [i64], _: &Number) {
        let Some(text) = self.value(field) else {
            return;
        };
        let parsed: Option<Vec<i64>> = text.split(',').map(|s| s.trim().parse().ok()).collect();
        match parsed {
            Some(parsed) if parsed.len() == values.len() => values.copy_from_slice(&parsed),
            _ => self.fail(field, text, &expected(values.len(), "whole number", field)),
        }
    }

    fn reals(&mut self, field: &Field, values: &mut [f64], _: &Number) {
        let Some(text) = self.value(field) else {
            return;
        };
        match parse_reals(text) {
            Some(parsed) if parsed.len() == values.len() => values.copy_from_slice(&parsed),
            _ => self.fail(field, text, &expected(values.len(), "number", field)),
        }
    }

    fn real_list(
        &mut self,
        field: &Field,
        values: &mut Vec<f64>,
        (fewest, most): (usize, usize),
        _: &Number,
    ) {
        let Some(text) = self.value(field) else {
            return;
        };
        match parse_reals(text) {
            Some(parsed) if (fewest..=most).contains(&parsed.len()) => *values = parsed,
            _ => self.fail(
                field,
                text,
                &format!("{fewest} to {most} numbers separated by commas"),
            ),
        }
    }

    fn choice(&mut self, field: &Field, selected: &mut usize, options: &[ChoiceOption]) {
        let Some(text) = self.value(field) else {
            if field.missing == Missing::FirstOption {
                *selected = 0;
            }
            return;
        };
        if let Some(index) = options.iter().position(|option| option.name == text) {
            *selected = index;
        } else {
            let names: Vec<&str> = options.iter().map(|o| o.name.as_str()).collect();
            self.fail(field, text, &format!("one of {}", names.join(", ")));
        }
    }

    fn flag(&mut self, field: &Field, value: &mut bool) {
        let Some(text) = self.value(field) else {
            return;
        };
        match text {
            "1" | "true" => *value = true,
            "0" | "false" => *value = false,
            _ => self.fail(field, text, "1 or 0"),
        }
    }

    fn polygons(&mut self, field: &Field, polygons: &mut Polygons, _: &Number) {
        let Some(text) = self.value(field) else {
            return;
        };
        match parse_polygons(text, polygons.dim) {
            Ok(parsed) => *polygons = parsed,
            Err(message) => {
                self.error = Some(format!("`{}`: {message}", field.key));
            }
        }
    }

    fn optional(&mut self, field: &Field, present: &mut bool) -> bool {
        if self.error.is_some() {
            return false;
        }
        *present = self.params.iter().any(|(key, _)| key == field.key);
        if !*present {
            self.used.push(field.key);
        }
        *present
    }
}

/// The kind of a field, as the schema names it.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum FieldKind {
    /// Whole numbers.
    Integers {
        /// How many.
        count: usize,
    },
    /// Reals.
    Reals {
        /// How many.
        count: usize,
    },
    /// A variable number of reals.
    RealList {
        /// Fewest.
        fewest: usize,
        /// Most.
        most: usize,
    },
    /// One of some options.
    Choice {
        /// The options.
        options: Vec<ChoiceOption>,
    },
    /// Yes or no.
    Flag,
    /// Polygons.
    Polygons {
        /// Components per vertex.
        dim: usize,
    },
}

/// One field as `stepwise describe` prints it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FieldSchema {
    /// Path in the JSON input.
    pub name: &'static str,
    /// Share-link key.
    pub key: &'static str,
    /// Label.
    pub label: &'static str,
    /// What it holds.
    #[serde(flatten)]
    pub kind: FieldKind,
    /// Component names, where it has several.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub components: Vec<&'static str>,
    /// The range of its numbers.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub range: Option<[f64; 2]>,
    /// Whether the input may leave it out.
    pub optional: bool,
    /// Where its drag handles sit.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub handle: Option<Place>,
}

/// Collects an input's fields.
#[derive(Debug, Default)]
pub struct Schema {
    /// The fields, in order.
    pub fields: Vec<FieldSchema>,
    optional_next: bool,
}

impl Schema {
    /// The fields of `input`.
    pub fn of(input: &mut dyn Edit) -> Vec<FieldSchema> {
        let mut schema = Self::default();
        input.edit(&mut schema);
        schema.fields
    }

    fn push(&mut self, field: &Field, kind: FieldKind, count: usize, number: Option<&Number>) {
        let optional = std::mem::take(&mut self.optional_next) || field.missing != Missing::Refused;
        self.fields.push(FieldSchema {
            name: field.name,
            key: field.key,
            label: field.label,
            kind,
            components: if count > 1 {
                field.components.iter().take(count).copied().collect()
            } else {
                Vec::new()
            },
            range: number.map(|n| [n.min, n.max]),
            optional,
            handle: field.handle,
        });
    }
}

impl Editor for Schema {
    fn integers(&mut self, field: &Field, values: &mut [i64], number: &Number) {
        let count = values.len();
        self.push(field, FieldKind::Integers { count }, count, Some(number));
    }

    fn reals(&mut self, field: &Field, values: &mut [f64], number: &Number) {
        let count = values.len();
        self.push(field, FieldKind::Reals { count }, count, Some(number));
    }

    fn real_list(
        &mut self,
        field: &Field,
        _: &mut Vec<f64>,
        counts: (usize, usize),
        number: &Number,
    ) {
        let kind = FieldKind::RealList {
            fewest: counts.0,
            most: counts.1,
        };
        self.push(field, kind, counts.1, Some(number));
    }

    fn choice(&mut self, field: &Field, _: &mut usize, options: &[ChoiceOption]) {
        let kind = FieldKind::Choice {
            options: options.to_vec(),
        };
        self.push(field, kind, 1, None);
    }

    fn flag(&mut self, field: &Field, _: &mut bool) {
        self.push(field, FieldKind::Flag, 1, None);
    }

    fn polygons(&mut self, field: &Field, polygons: &mut Polygons, number: &Number) {
        let kind = FieldKind::Polygons { dim: polygons.dim };
        self.push(field, kind, polygons.dim, Some(number));
    }

    fn optional(&mut self, _: &Field, present: &mut bool) -> bool {
        // Describe the value even when the example input leaves it out.
        *present = true;
        self.optional_next = true;
        true
    }
}

/// A drag handle on the canvas.
#[derive(Debug, Clone, PartialEq)]
pub struct Handle {
    /// What it sets, shown beside it (`from`, `radius`, `A`, ...).
    pub name: String,
    /// Where it is, in the world coordinates of its panel.
    pub at: DVec2,
    /// The scene panel it sits on (0: the main one).
    pub panel: usize,
}

/// The name of vertex `index` of a [`Place::Vertices`] field: `A, B, ...` without a prefix,
/// `C1, C2, ...` with one.
pub fn vertex_name(prefix: &str, index: usize) -> String {
    if prefix.is_empty() {
        let letter = char::from(b'A' + (index % 26) as u8);
        if index < 26 {
            letter.to_string()
        } else {
            format!("{letter}{}", index / 26)
        }
    } else {
        format!("{prefix}{}", index + 1)
    }
}

/// Most vertex handles shown for one polygon: enough to edit by hand, few enough to see the
/// picture.
pub const MAX_VERTEX_HANDLES: usize = 26;

/// Visits the handles of an input in order: gets each handle's name and position and returns
/// where to move it, if anywhere.
trait HandleVisitor {
    fn handle(&mut self, field: &Field, name: String, at: DVec2) -> Option<DVec2>;
}

fn visit_integers(
    visitor: &mut impl HandleVisitor,
    field: &Field,
    values: &mut [i64],
    number: &Number,
) {
    let mut reals: Vec<f64> = values.iter().map(|v| *v as f64).collect();
    if visit_reals(visitor, field, &mut reals, number) {
        for (value, real) in values.iter_mut().zip(reals) {
            *value = real.round() as i64;
        }
    }
}

/// Returns whether a value moved.
fn visit_reals(
    visitor: &mut impl HandleVisitor,
    field: &Field,
    values: &mut [f64],
    number: &Number,
) -> bool {
    let Some(place) = field.handle else {
        return false;
    };
    let snap = |v: f64| number.snapped(v);
    match place {
        Place::Point { x, y, scale } => {
            let (Some(&vx), Some(&vy)) = (values.get(x), values.get(y)) else {
                return false;
            };
            let at = DVec2::new(vx, vy) * scale;
            if let Some(world) = visitor.handle(field, field.label.to_owned(), at) {
                values[x] = snap(world.x / scale);
                values[y] = snap(world.y / scale);
                return true;
            }
        }
        Place::Length { origin, along } => {
            let Some(&length) = values.first() else {
                return false;
            };
            let at = match along {
                Along::X => origin + DVec2::new(length, 0.0),
                Along::Y => origin + DVec2::new(0.0, length),
            };
            if let Some(world) = visitor.handle(field, field.label.to_owned(), at) {
                values[0] = snap(match along {
                    Along::X => (world.x - origin.x).abs(),
                    Along::Y => (world.y - origin.y).abs(),
                });
                return true;
            }
        }
        Place::Rect => {
            if values.len() != 4 {
                return false;
            }
            let gap = if number.snap > 0.0 { number.snap } else { 1e-3 };
            let low = DVec2::new(values[0], values[1]);
            if let Some(world) = visitor.handle(field, format!("{} min", field.label), low) {
                values[0] = snap(world.x).min(values[2] - gap);
                values[1] = snap(world.y).min(values[3] - gap);
                return true;
            }
            let high = DVec2::new(values[2], values[3]);
            if let Some(world) = visitor.handle(field, format!("{} max", field.label), high) {
                values[2] = snap(world.x).max(values[0] + gap);
                values[3] = snap(world.y).max(values[1] + gap);
                return true;
            }
        }
        Place::Vertices { .. } => {}
    }
    false
}

fn visit_polygons(
    visitor: &mut impl HandleVisitor,
    field: &Field,
    polygons: &mut Polygons,
    number: &Number,
) {
    let Some(Place::Vertices { prefix }) = field.handle else {
        return;
    };
    let Some(first) = polygons.polygons.first_mut() else {
        return;
    };
    for (index, vertex) in first.iter_mut().take(MAX_VERTEX_HANDLES).enumerate() {
        let at = DVec2::new(vertex[0], vertex[1]);
        if let Some(world) = visitor.handle(field, vertex_name(prefix, index), at) {
            vertex[0] = number.snapped(world.x);
            vertex[1] = number.snapped(world.y);
            return;
        }
    }
}

/// Implements [`Editor`] for a handle visitor: only fields with a [`Place`] matter.
macro_rules! handle_editor {
    ($type:ty) => {
        impl Editor for $type {
            fn integers(&mut self, field: &Field, values: &mut [i64], number: &Number) {
                visit_integers(self, field, values, number);
            }
            fn reals(&mut self, field: &Field, values: &mut [f64], number: &Number) {
                visit_reals(self, field, values, number);
            }
            fn real_list(
                &mut self,
                field: &Field,
                values: &mut Vec<f64>,
                _: (usize, usize),
                number: &Number,
            ) {
                visit_reals(self, field, values, number);
            }
            fn choice(&mut self, _: &Field, _: &mut usize, _: &[ChoiceOption]) {}
            fn flag(&mut self, _: &Field, _: &mut bool) {}
            fn polygons(&mut self, field: &Field, polygons: &mut Polygons, number: &Number) {
                visit_polygons(self, field, polygons, number);
            }
            fn optional(&mut self, _: &Field, present: &mut bool) -> bool {
                *present
            }
        }
    };
}

/// Collects an input's drag handles.
#[derive(Debug, Default)]
pub struct Handles {
    /// The handles, in field order.
    pub handles: Vec<Handle>,
}

impl Handles {
    /// The handles of `input`.
    pub fn of(input: &mut dyn Edit) -> Vec<Handle> {
        let mut handles = Self::default();
        input.edit(&mut handles);
        handles.handles
    }
}

impl HandleVisitor for Handles {
    fn handle(&mut self, field: &Field, name: String, at: DVec2) -> Option<DVec2> {
        self.handles.push(Handle {
            name,
            at,
            panel: field.panel,
        });
        None
    }
}

handle_editor!(Handles);

/// Moves handle `index` (as [`Handles`] numbers them) to `world`, snapped.
#[derive(Debug)]
pub struct Drag {
    index: usize,
    seen: usize,
    world: DVec2,
}

impl Drag {
    /// Drags handle `index` of `input` to `world`.
    pub fn apply(input: &mut dyn Edit, index: usize, world: DVec2) {
        input.edit(&mut Self {
            index,
            seen: 0,
            world,
        });
    }
}

impl HandleVisitor for Drag {
    fn handle(&mut self, _: &Field, _: String, _: DVec2) -> Option<DVec2> {
        self.seen += 1;
        (self.seen == self.index + 1).then_some(self.world)
    }
}

handle_editor!(Drag);

/// Sets the field marked [`Field::picked_by_click`] to a clicked point.
#[derive(Debug)]
pub struct Click {
    world: DVec2,
    /// Whether some field took the click.
    pub taken: bool,
}

impl Click {
    /// Applies a click at `world` to `input`; returns whether a field took it.
    pub fn apply(input: &mut dyn Edit, world: DVec2) -> bool {
        let mut click = Self {
            world,
            taken: false,
        };
        input.edit(&mut click);
        click.taken
    }
}

impl Editor for Click {
    fn integers(&mut self, _: &Field, _: &mut [i64], _: &Number) {}
    fn reals(&mut self, field: &Field, values: &mut [f64], number: &Number) {
        if !field.picked_by_click || self.taken {
            return;
        }
        if let Some(Place::Point { x, y, scale }) = field.handle
            && x < values.len()
            && y < values.len()
        {
            values[x] = number.snapped(self.world.x / scale);
            values[y] = number.snapped(self.world.y / scale);
            self.taken = true;
        }
    }
    fn real_list(&mut self, _: &Field, _: &mut Vec<f64>, _: (usize, usize), _: &Number) {}
    fn choice(&mut self, _: &Field, _: &mut usize, _: &[ChoiceOption]) {}
    fn flag(&mut self, _: &Field, _: &mut bool) {}
    fn polygons(&mut self, _: &Field, _: &mut Polygons, _: &Number) {}
    fn optional(&mut self, field: &Field, present: &mut bool) -> bool {
        // A click may fill an absent point.
        if field.picked_by_click && !self.taken {
            *present = true;
        }
        *present
    }
}
