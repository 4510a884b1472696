//! Refraction (script 8.3, 8.3.1): the direction T of a ray that passes from a medium of index
//! η_i into one of index η_t, as the combination T = α I + β N of the incident direction I and
//! the unit normal N, and the mirror direction R beside it.
//!
//! With C_i = N · (-I) = cos θ_i and η = η_i / η_t (the script's η_it), Snell's law
//! η_i sin θ_i = η_t sin θ_t gives sin² θ_t = η² (1 - C_i²), so
//! C_t² = 1 + η² (C_i² - 1). When that radicand is negative no angle θ_t exists: the ray is
//! totally reflected (it can only happen when η > 1, going into a thinner medium, beyond the
//! critical angle asin(η_t / η_i)). Otherwise C_t = √(radicand) and
//! T = η I + (η C_i - C_t) N, a unit vector in the plane of I and N.
//!
//! ```
//! use stepwise_algorithms::light::refraction::refract;
//!
//! // Straight down into glass: no bending.
//! let t = refract([0.0, -1.0, 0.0], [0.0, 1.0, 0.0], 1.0 / 1.52).expect("enters");
//! assert!((t[1] + 1.0).abs() < 1e-12);
//! // Out of glass at 60°: beyond the critical angle of 41°, nothing gets through.
//! let (s, c) = 60_f64.to_radians().sin_cos();
//! assert!(refract([s, -c, 0.0], [0.0, 1.0, 0.0], 1.52 / 1.0003).is_none());
//! ```

#![allow(
    clippy::doc_markdown,
    reason = "the docs write the script's formulas (C_i, η_i, θ_t), which are not code"
)]

mod draw;
mod run;
#[cfg(test)]
mod tests;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field, Number};
use stepwise_core::{AlgorithmSpec, Edit, InputError, Listing, Meta};

use crate::color::num;
use crate::trace::TraceStepper;
use crate::transform::check_components;
use crate::transform::vector::{add, dot, normalized, scale, term, text};
pub use run::{Line, RefractionState, Written, run};

/// The registry entry.
pub struct Refraction;

/// The largest index of refraction accepted: real media lie between 1 and about 4.
pub const MAX_INDEX: f64 = 10.0;

/// The script's table of indices (Fig. 8.18, right), measured against vacuum.
pub const MEDIA: [(&str, f64); 9] = [
    ("water", 1.33),
    ("ethyl alcohol", 1.36),
    ("carbon bisulfide", 1.63),
    ("air (1 atm, 20 °C)", 1.0003),
    ("methylene iodide", 1.74),
    ("fused quartz", 1.46),
    ("crown glass", 1.52),
    ("dense flint glass", 1.66),
    ("sodium chloride", 1.53),
];

/// A ray meeting a surface between two media.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RefractionInput {
    /// The direction the ray travels in (any length but 0).
    pub incident: [f64; 3],
    /// The surface normal, pointing to the side the ray comes from (any length but 0).
    pub normal: [f64; 3],
    /// The index of refraction on the incident side.
    pub eta_i: f64,
    /// The index of refraction on the other side.
    pub eta_t: f64,
}

/// Components of directions in the fields.
const DIRECTION: Number = Number::range(-10.0, 10.0).snap(0.01);
/// Indices of refraction in the fields.
const INDEX: Number = Number::range(0.01, MAX_INDEX).snap(0.01);

impl Edit for RefractionInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.reals(
            &Field::new("incident", "incident direction I"),
            &mut self.incident,
            &DIRECTION,
        );
        e.reals(
            &Field::new("normal", "normal N (incident side)"),
            &mut self.normal,
            &DIRECTION,
        );
        e.real(
            &Field::new("eta_i", "index η_i (incident side)"),
            &mut self.eta_i,
            &INDEX,
        );
        e.real(
            &Field::new("eta_t", "index η_t (other side)"),
            &mut self.eta_t,
            &INDEX,
        );
    }
}

/// Checks that an index of refraction is a number in (0, [`MAX_INDEX`]], naming `field`.
fn check_index(field: &str, value: f64) -> Result<(), InputError> {
    if !value.is_finite() {
        return Err(InputError::field(field, "must be a finite number"));
    }
    if value <= 0.0 {
        return Err(InputError::field(
            field,
            format!("{value} is not positive: an index of refraction is c / v > 0"),
        ));
    }
    if value > MAX_INDEX {
        return Err(InputError::field(
            field,
            format!("{value} is larger than the allowed maximum {MAX_INDEX}"),
        ));
    }
    Ok(())
}

impl RefractionInput {
    /// Checks the numbers, that I and N have directions, and that N points to the incident side.
    pub fn validated(&self) -> Result<(), InputError> {
        check_components("incident", &self.incident)?;
        check_components("normal", &self.normal)?;
        let Some(i) = normalized(self.incident) else {
            return Err(InputError::field(
                "incident",
                "the incident direction (0, 0, 0) is zero: the ray goes nowhere",
            ));
        };
        let Some(n) = normalized(self.normal) else {
            return Err(InputError::field(
                "normal",
                "the normal (0, 0, 0) is zero: the surface has no orientation",
            ));
        };
        let c_i = -dot(n, i);
        if c_i <= 1e-12 {
            let why = if c_i < -1e-12 {
                format!(
                    "N · (-I) = {} < 0: the normal faces away from the incoming ray",
                    num(c_i)
                )
            } else {
                "N · (-I) = 0: the ray grazes the surface and never crosses it".to_owned()
            };
            return Err(InputError::field(
                "normal",
                format!(
                    "{why}; it must point to the incident side (N · (-I) > 0), so turn it round"
                ),
            ));
        }
        check_index("eta_i", self.eta_i)?;
        check_index("eta_t", self.eta_t)
    }
}

/// The refracted direction for unit `incident` and unit `normal` (on the incident side) and
/// η = η_i / η_t, or `None` for total internal reflection: T = η I + (η C_i - C_t) N with
/// C_i = N · (-I) and C_t = √(1 + η² (C_i² - 1)).
pub fn refract(incident: [f64; 3], normal: [f64; 3], eta: f64) -> Option<[f64; 3]> {
    let c_i = -dot(normal, incident);
    let radicand = 1.0 + eta * eta * (c_i * c_i - 1.0);
    (radicand >= 0.0).then(|| {
        let c_t = radicand.sqrt();
        add(scale(eta, incident), scale(eta * c_i - c_t, normal))
    })
}

/// An angle in degrees as the narration shows it: two decimals at most.
fn degrees(value: f64) -> String {
    format!("{}°", num((value * 100.0).round() / 100.0))
}

fn opt(value: Option<f64>) -> String {
    value.map_or_else(|| "-".to_owned(), num)
}

fn opt_vec(value: Option<[f64; 3]>) -> String {
    value.map_or_else(|| "-".to_owned(), text)
}

/// The medium of the script's table with this index, if any.
fn medium(index: f64) -> Option<&'static str> {
    MEDIA
        .iter()
        .find(|(_, n)| (n - index).abs() < 5e-5)
        .map(|(name, _)| *name)
}

/// `η = 1.33 (water)` or just `η = 1.2`.
fn index_text(name: &str, index: f64) -> String {
    medium(index).map_or_else(
        || format!("{name} = {}", num(index)),
        |m| format!("{name} = {} ({m})", num(index)),
    )
}

/// The critical angle in degrees, asin(η_t / η_i), when there is one (η_i > η_t).
fn critical_angle(input: &RefractionInput) -> Option<f64> {
    (input.eta_i > input.eta_t).then(|| (input.eta_t / input.eta_i).asin().to_degrees())
}

/// The dot product written out: `(a_x·b_x + a_y·b_y + a_z·b_z)`.
fn dot_text(a: [f64; 3], b: [f64; 3]) -> String {
    let terms: Vec<String> = (0..3)
        .map(|k| format!("{}·{}", term(a[k]), term(b[k])))
        .collect();
    format!("({})", terms.join(" + "))
}

impl AlgorithmSpec for Refraction {
    type Input = RefractionInput;
    type Stepper = TraceStepper<RefractionState>;

    const META: Meta = Meta {
        id: "light.refraction",
        title: "Refraction vector",
        section: "8.3.1",
        chapter: crate::chapters::LIGHTING,
    };

    fn example_input() -> RefractionInput {
        presets::at_angle(45.0, presets::AIR, presets::WATER)
    }

    fn presets() -> Vec<(&'static str, RefractionInput)> {
        use presets::{AIR, CROWN, DENSE_FLINT, WATER, at_angle};
        vec![
            ("air to water, 45°", Self::example_input()),
            ("air to crown glass, 60°", at_angle(60.0, AIR, CROWN)),
            ("water to air, 35°", at_angle(35.0, WATER, AIR)),
            (
                "water to air, 60°: total reflection",
                at_angle(60.0, WATER, AIR),
            ),
            (
                "crown glass to air, 41°: near critical",
                at_angle(41.0, CROWN, AIR),
            ),
            (
                "air to dense flint, tilted surface",
                RefractionInput {
                    incident: [1.0, -2.0, -0.5],
                    normal: [0.3, 1.0, 0.2],
                    eta_i: AIR,
                    eta_t: DENSE_FLINT,
                },
            ),
        ]
    }

    fn listing(_input: &RefractionInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &RefractionInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(_input: &RefractionInput, items: &[Written]) -> Value {
        let refracted = items.iter().find_map(|item| match item {
            Written::Refracted(t) => Some(*t),
            Written::Reflected(_) => None,
        });
        let reflected = items.iter().find_map(|item| match item {
            Written::Reflected(r) => Some(*r),
            Written::Refracted(_) => None,
        });
        json!({"refracted": refracted, "reflected": reflected})
    }
}

/// The presets' media and rays.
pub mod presets {
    use super::RefractionInput;

    /// Air, from the script's table.
    pub const AIR: f64 = 1.0003;
    /// Water, from the script's table.
    pub const WATER: f64 = 1.33;
    /// Crown glass, from the script's table.
    pub const CROWN: f64 = 1.52;
    /// Dense flint glass, from the script's table.
    pub const DENSE_FLINT: f64 = 1.66;

    /// A ray arriving at `degrees` from the normal (0, 1, 0) in the x-y plane, from `eta_i` into
    /// `eta_t`; the direction rounded to 5 decimals.
    pub fn at_angle(degrees: f64, eta_i: f64, eta_t: f64) -> RefractionInput {
        let (s, c) = degrees.to_radians().sin_cos();
        let round = |v: f64| (v * 1e5).round() / 1e5;
        RefractionInput {
            incident: [round(s), round(-c), 0.0],
            normal: [0.0, 1.0, 0.0],
            eta_i,
            eta_t,
        }
    }
}
