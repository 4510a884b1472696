//! Alpha blending (script 8.3.2): transparency without refraction. A layer of opacity α lets
//! the fraction 1 - α of the light from behind it through and adds α times its own colour, so
//! N layers in front of a background give (8.27)
//!
//! `I = Σ_i α_i I_i ∏_{b<i} (1 - α_b) + ∏_{b≤N} (1 - α_b) · background`
//!
//! (the script's sum leaves out the background term: it holds when the last layer is opaque,
//! and here the background is that opaque last layer). The sum can be evaluated front to back,
//! keeping the transmittance `T = ∏ (1 - α_b)` of the layers passed so far, or back to front with
//! the "over" operator `C = α_i I_i + (1 - α_i) C`, starting from the background. Both orders of
//! *evaluation* agree; the order of the *layers* matters: swapping the neighbours k and k + 1
//! changes the colour by `∏_{b<k} (1 - α_b) · α_k α_{k+1} (I_k - I_{k+1})`.
//!
//! ```
//! use stepwise_algorithms::light::alpha_blend::{Layer, back_to_front, front_to_back};
//!
//! let red = Layer { color: [1.0, 0.0, 0.0], alpha: 0.5 };
//! let blue = Layer { color: [0.0, 0.0, 1.0], alpha: 0.5 };
//! let white = [1.0, 1.0, 1.0];
//! let c = front_to_back(&[red, blue], white);
//! assert_eq!(c, back_to_front(&[red, blue], white));
//! assert_eq!(c, [0.75, 0.25, 0.5]);
//! // Blue in front instead: another colour.
//! assert_eq!(front_to_back(&[blue, red], white), [0.5, 0.25, 0.75]);
//! ```

#![allow(
    clippy::doc_markdown,
    reason = "the docs write the script's formulas (α_i, I_i, P_1), which are not code"
)]

mod draw;
mod run;
#[cfg(test)]
mod tests;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Choice, Editor, Field, Lines, Number, real_text};
use stepwise_core::{AlgorithmSpec, Edit, InputError, Listing, Meta};

use crate::trace::TraceStepper;
use crate::transform::ops::{Words, parse_lines};
pub use run::{BackLine, BlendState, FrontLine, Written, run};

/// The registry entry.
pub struct AlphaBlend;

/// The most layers accepted: enough for any stack of filters, few enough for the tables.
pub const MAX_LAYERS: usize = 16;

/// One translucent layer: its colour and its opacity α (0 clear, 1 opaque).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Layer {
    /// The colour I_i, each component in [0, 1].
    pub color: [f64; 3],
    /// The opacity α_i in [0, 1].
    pub alpha: f64,
}

/// The text form: `r g b α`, e.g. `1 0 0 0.5`.
impl std::fmt::Display for Layer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let [r, g, b] = self.color.map(real_text);
        write!(f, "{r} {g} {b} {}", real_text(self.alpha))
    }
}

impl std::str::FromStr for Layer {
    type Err = String;

    fn from_str(line: &str) -> Result<Self, String> {
        let mut words = Words::new(line);
        let [r, g, b, alpha] = words.numbers("four numbers: the colour r g b and the opacity α")?;
        words.end()?;
        Ok(Self {
            color: [r, g, b],
            alpha,
        })
    }
}

/// The layers, `layers[0]` in front (nearest the viewer).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(transparent)]
pub struct Layers(pub Vec<Layer>);

impl Lines for Layers {
    fn syntax(&self) -> &'static str {
        "r g b α   (one layer per line, the front one first)"
    }

    fn lines(&self) -> Vec<String> {
        self.0.iter().map(ToString::to_string).collect()
    }

    fn set_lines(&mut self, lines: &[&str]) -> Result<(), String> {
        self.0 = parse_lines(lines)?;
        Ok(())
    }
}

/// The order the sum is evaluated in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Order {
    /// From the viewer backwards, with the running transmittance (8.27).
    #[default]
    FrontToBack,
    /// From the background forwards, with the "over" operator.
    BackToFront,
}

impl Choice for Order {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::FrontToBack, "front to back (8.27)"),
        (Self::BackToFront, "back to front (over)"),
    ];
}

/// Layers in front of a background.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AlphaBlendInput {
    /// The layers, front first.
    pub layers: Layers,
    /// The opaque background's colour.
    pub background: [f64; 3],
    /// The order the run evaluates the layers in (the result is the same).
    #[serde(default)]
    pub order: Order,
}

/// Colour components and opacities in the fields.
const UNIT: Number = Number::range(0.0, 1.0).snap(0.01);

impl Edit for AlphaBlendInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.lines(
            &Field::new("layers", "layers, front first (r g b α)"),
            &mut self.layers,
        );
        e.reals(
            &Field::new("background", "background").colour(),
            &mut self.background,
            &UNIT,
        );
        e.choose(
            &Field::new("order", "evaluate").omit_first(),
            &mut self.order,
        );
    }
}

/// Checks that `value` is a number in [0, 1], naming `field`.
fn check_unit(field: &str, value: f64) -> Result<(), InputError> {
    if !value.is_finite() {
        return Err(InputError::field(field, "must be a finite number"));
    }
    if !(0.0..=1.0).contains(&value) {
        return Err(InputError::field(
            field,
            format!("{value} is outside 0..=1"),
        ));
    }
    Ok(())
}

impl AlphaBlendInput {
    /// Checks the number of layers and that every colour component and opacity lies in [0, 1].
    pub fn validated(&self) -> Result<(), InputError> {
        let layers = &self.layers.0;
        if layers.is_empty() {
            return Err(InputError::field(
                "layers",
                "give at least one layer in front of the background",
            ));
        }
        if layers.len() > MAX_LAYERS {
            return Err(InputError::field(
                "layers",
                format!(
                    "{} layers is more than the {MAX_LAYERS} allowed",
                    layers.len()
                ),
            ));
        }
        for (i, layer) in layers.iter().enumerate() {
            for (j, value) in layer.color.iter().enumerate() {
                check_unit(&format!("layers[{i}].color[{j}]"), *value)?;
            }
            check_unit(&format!("layers[{i}].alpha"), layer.alpha)?;
        }
        for (j, value) in self.background.iter().enumerate() {
            check_unit(&format!("background[{j}]"), *value)?;
        }
        Ok(())
    }
}

/// `front` over `behind`: α I + (1 - α) C.
pub fn over(front: &Layer, behind: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|k| front.alpha * front.color[k] + (1.0 - front.alpha) * behind[k])
}

/// The colour seen through `layers` (front first) on `background`, evaluated back to front.
pub fn back_to_front(layers: &[Layer], background: [f64; 3]) -> [f64; 3] {
    layers
        .iter()
        .rev()
        .fold(background, |behind, layer| over(layer, behind))
}

/// The same colour evaluated front to back: each layer adds α_i T I_i and keeps the fraction
/// 1 - α_i of T; the background gets what is left.
pub fn front_to_back(layers: &[Layer], background: [f64; 3]) -> [f64; 3] {
    let mut seen = [0.0; 3];
    let mut transmittance = 1.0;
    for layer in layers {
        for (k, value) in seen.iter_mut().enumerate() {
            *value += layer.alpha * transmittance * layer.color[k];
        }
        transmittance *= 1.0 - layer.alpha;
    }
    [0, 1, 2].map(|k| seen[k] + transmittance * background[k])
}

/// The weight of layer `i` in (8.27), α_i ∏_{b<i} (1 - α_b), with the product written out; with
/// `i == layers.len()` the background's weight ∏_b (1 - α_b).
pub fn weight(layers: &[Layer], i: usize) -> f64 {
    let alpha = layers.get(i).map_or(1.0, |layer| layer.alpha);
    alpha
        * layers[..i.min(layers.len())]
            .iter()
            .map(|layer| 1.0 - layer.alpha)
            .product::<f64>()
}

/// (8.27) with the background as an opaque last layer: Σ w_i I_i, each weight from its product.
pub fn closed_form(layers: &[Layer], background: [f64; 3]) -> [f64; 3] {
    let mut sum = [0.0; 3];
    for i in 0..=layers.len() {
        let color = layers.get(i).map_or(background, |layer| layer.color);
        let w = weight(layers, i);
        for (k, value) in sum.iter_mut().enumerate() {
            *value += w * color[k];
        }
    }
    sum
}

impl AlgorithmSpec for AlphaBlend {
    type Input = AlphaBlendInput;
    type Stepper = TraceStepper<BlendState>;

    const META: Meta = Meta {
        id: "light.alpha_blend",
        title: "Alpha blending",
        section: "8.3.2",
        chapter: crate::chapters::LIGHTING,
    };

    fn example_input() -> AlphaBlendInput {
        presets::filters()
    }

    fn presets() -> Vec<(&'static str, AlphaBlendInput)> {
        vec![
            ("three colour filters", presets::filters()),
            ("the filters, first two swapped", presets::filters_swapped()),
            ("two polygons (8.3.2)", presets::two_polygons()),
            ("an opaque layer hides the rest", presets::opaque()),
            (
                "the filters, back to front",
                presets::filters_back_to_front(),
            ),
        ]
    }

    fn listing(input: &AlphaBlendInput) -> Listing {
        match input.order {
            Order::FrontToBack => FrontLine::LISTING,
            Order::BackToFront => BackLine::LISTING,
        }
    }

    fn stepper(input: &AlphaBlendInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(_input: &AlphaBlendInput, items: &[Written]) -> Value {
        let color = items.iter().map(|Written::Color(c)| *c).next_back();
        json!({ "color": color })
    }
}

/// The presets' layers.
pub mod presets {
    use super::{AlphaBlendInput, Layer, Layers, Order};

    fn layer(color: [f64; 3], alpha: f64) -> Layer {
        Layer { color, alpha }
    }

    fn input(layers: Vec<Layer>, background: [f64; 3]) -> AlphaBlendInput {
        AlphaBlendInput {
            layers: Layers(layers),
            background,
            order: Order::FrontToBack,
        }
    }

    /// Cyan, magenta and yellow filters, half opaque, on white.
    pub fn filters() -> AlphaBlendInput {
        input(
            vec![
                layer([0.0, 1.0, 1.0], 0.5),
                layer([1.0, 0.0, 1.0], 0.6),
                layer([1.0, 1.0, 0.0], 0.4),
            ],
            [1.0, 1.0, 1.0],
        )
    }

    /// The filters with the front two swapped: another colour.
    pub fn filters_swapped() -> AlphaBlendInput {
        let mut swapped = filters();
        swapped.layers.0.swap(0, 1);
        swapped
    }

    /// The filters evaluated from the background forwards.
    pub fn filters_back_to_front() -> AlphaBlendInput {
        AlphaBlendInput {
            order: Order::BackToFront,
            ..filters()
        }
    }

    /// The script's case: a transparent polygon P_1 in front of an opaque polygon P_2, so
    /// I = α_1 I_1 + (1 - α_1) I_2 and the background is hidden.
    pub fn two_polygons() -> AlphaBlendInput {
        input(
            vec![layer([1.0, 0.8, 0.0], 0.3), layer([0.1, 0.3, 0.8], 1.0)],
            [1.0, 1.0, 1.0],
        )
    }

    /// A pale filter, an opaque grey layer, and two layers behind it that cannot be seen.
    pub fn opaque() -> AlphaBlendInput {
        input(
            vec![
                layer([1.0, 0.9, 0.2], 0.3),
                layer([0.5, 0.5, 0.5], 1.0),
                layer([1.0, 0.0, 0.0], 0.6),
                layer([0.0, 0.0, 1.0], 0.8),
            ],
            [0.2, 0.7, 0.3],
        )
    }
}
