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
            let steps = (value / self.snap).round() * self.snap;
            // 41 * 0.2 is 8.200000000000001: written with the snap's decimals and read back, the
            // multiple is the number a person would type, and links stay short.
            let decimals = (0..=12)
                .find(|d| {
                    let scaled = self.snap * 10f64.powi(*d);
                    (scaled - scaled.round()).abs() < 1e-9
                })
                .unwrap_or(12) as usize;
            format!("{steps:.decimals$}").parse().unwrap_or(steps)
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
    /// One handle on a plan seen from above, at world (v\[x\], -v\[z\]): x across, z towards
    /// the viewer (down the page), as a map of a scene in space is drawn.
    Plan {
        /// The component drawn across.
        x: usize,
        /// The component drawn downwards.
        z: usize,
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

/// A list of records written one per line (the operations of a composite transform, a list of
/// rotations): every editor treats it as text, so that one field kind serves every such list.
/// Links join the lines with `|`, the app shows a text box, `stepwise describe` prints the syntax.
pub trait Lines {
    /// How a line is written, for the editor's hint and the schema (`translate tx ty | ...`).
    fn syntax(&self) -> &'static str;
    /// The records, one line each.
    fn lines(&self) -> Vec<String>;
    /// Replaces the records with those `lines` describe (blank lines skipped); the message names
    /// the first line that cannot be read, and the records are unchanged then.
    ///
    /// # Errors
    /// A line that is not a record of this kind.
    fn set_lines(&mut self, lines: &[&str]) -> Result<(), String>;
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
    /// A list of records, one per line.
    fn lines(&mut self, field: &Field, value: &mut dyn Lines);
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

    /// One polygon, or a list of points, in space.
    pub fn polygon_3d(&mut self, field: &Field, polygon: &mut Vec<[f64; 3]>, number: &Number) {
        let mut polygons = Polygons::from_3d([polygon.as_slice()]);
        let before = polygons.clone();
        self.polygons(field, &mut polygons, number);
        if polygons != before {
            *polygon = polygons.polygons.into_iter().flatten().collect();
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

mod fingerprint;
mod generate;
mod handles;
mod link;
mod schema;
mod text;

pub use fingerprint::Fingerprint;
pub use generate::{Blend, Extreme, Random};
pub use handles::{Click, Drag, Handle, Handles, MAX_VERTEX_HANDLES, vertex_name};
pub use link::{LinkReader, LinkWriter};
pub use schema::{FieldKind, FieldSchema, Schema};
pub(crate) use text::shorten;
pub use text::{parse_polygons, parse_reals, polygons_text, real_text, reals_text};

#[cfg(test)]
mod tests {
    use super::Number;

    #[test]
    fn snapped_values_are_the_multiples_a_person_would_type() {
        let tenths = Number::range(-100.0, 100.0).snap(0.1);
        assert_eq!(tenths.snapped(8.2049).to_string(), "8.2");
        assert_eq!(tenths.snapped(-15.63).to_string(), "-15.6");
        assert_eq!(tenths.snapped(6.1).to_string(), "6.1");
        let quarters = Number::range(-100.0, 100.0).snap(0.25);
        assert_eq!(quarters.snapped(1.3).to_string(), "1.25");
        let fine = Number::range(0.0, 96.0).snap(0.01);
        assert_eq!(fine.snapped(13.530_000_000_000_001).to_string(), "13.53");
        let binary = Number::range(-10.0, 10.0).snap(1.0 / 1024.0);
        assert_eq!((binary.snapped(0.3) * 1024.0).to_string(), "307");
        assert_eq!(tenths.snapped(-0.01).to_string(), "0");
        assert_eq!(tenths.snapped(1e9).to_string(), "100");
    }
}
