//! Rotation with quaternions (script 3.5): each rotation as the unit quaternion
//! `q_i = cos(θ_i/2) + sin(θ_i/2) n_i`, their concatenation by the Hamilton product (3.30) term
//! by term, the point turned by the two products `q p q*` (3.52), the same point from the three
//! terms of (3.50), and the same rotation as the matrix `R(q)`. `q*` is the conjugate `c - u`,
//! which the script writes as q with a bar (the fonts Stepwise ships have no combining bar).
//!
//! # Order of the rotations
//!
//! `rotations[0]` acts first. Without `translations` every axis is fixed in the world, so each
//! further rotation multiplies from the left: `q = q_k ··· q_2 q_1` and `P' = q p q*`.
//!
//! # Camera path (optional `translations`)
//!
//! With `translations` (one per rotation), step i is the operator `M_i = M(t_i, q_i)`:
//! `p ↦ q_i p q*_i + t_i` (3.56), which turns first and then moves
//! (`M(t, q) = M(t, 1) · M(0, q)`; the script's (3.57) prints the factors the other way round).
//! The steps are concatenated as in (3.58) and (3.60), new moves on the right:
//!
//! `M = M_1 · M_2 ··· M_k`, that is `P' = M(P) = M_1(M_2(··· M_k(P)))`,
//!
//! with "·" the composition of maps (the right operand acts first) and the law
//! `M(t, q) · M(t', q') = M(t + q t' q*, q q')` (3.59, whose printed rotation part `r r*` is 1).
//! Read from the camera's side, `M_1` places the camera in the world, and every later `M_i`
//! turns about the camera's current axes (`n_i` is in camera coordinates, about the camera's
//! origin) and then moves by `t_i`, also in camera coordinates. After i steps the camera frame
//! has its origin at `t` and its axes `q e_x`, `q e_y`, `q e_z`, where `(t, q)` is the running
//! pair, updated as `(t, q) ← (t + q t_i q*, q · q_i)`. `point` is given in the last camera
//! frame's coordinates and `P' = q p q* + t` is where it lies in the world. So the rotations
//! multiply on the right here, `q = q_1 q_2 ··· q_k`, the reverse of the order without
//! translations: turns about the moving camera's axes compose the other way round from turns
//! about fixed world axes. The output then has a fourth field, `t`.
//!
//! ```
//! use stepwise_algorithms::transform::quaternion::algebra::Quaternion;
//!
//! // x by 90°, then y by 90°: q = q_2 q_1, and the reverse order is another rotation.
//! let q1 = Quaternion::rotation([1.0, 0.0, 0.0], 90.0);
//! let q2 = Quaternion::rotation([0.0, 1.0, 0.0], 90.0);
//! let p = q2.mul(&q1).rotate([0.0, 0.0, 1.0]);
//! assert!((p[0] - 0.0).abs() < 1e-12 && (p[1] + 1.0).abs() < 1e-12);
//! let reverse = q1.mul(&q2).rotate([0.0, 0.0, 1.0]);
//! assert!((reverse[0] - 1.0).abs() < 1e-12);
//! ```

pub mod algebra;
mod run;
mod scene;
#[cfg(test)]
mod tests;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field, Lines, Number, real_text};
use stepwise_core::{AlgorithmSpec, Edit, InputError, Listing, Meta};

use super::matrix::clean;
use super::ops::{Words, parse_lines};
use super::{MAX_OPS, check_angle, check_components, check_count};
use crate::trace::TraceStepper;
pub use run::{Line, QuaternionState, Written, run};

/// The registry entry.
pub struct QuaternionRotate;

/// One rotation: `deg` degrees about `axis` (any non-zero length), counter-clockwise looking
/// from the axis' tip toward the origin.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rotation {
    /// The axis through the origin.
    pub axis: [f64; 3],
    /// The angle in degrees.
    pub deg: f64,
}

/// The text form: `axis 0 0 1 deg 90`.
impl std::fmt::Display for Rotation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let [x, y, z] = self.axis.map(real_text);
        write!(f, "axis {x} {y} {z} deg {}", real_text(self.deg))
    }
}

impl std::str::FromStr for Rotation {
    type Err = String;

    fn from_str(line: &str) -> Result<Self, String> {
        let mut words = Words::new(line);
        if !words.keyword("axis") {
            return Err(format!(
                "`{}`: a rotation is written `axis x y z deg θ`",
                words.short()
            ));
        }
        let axis = words.numbers("the axis x y z after `axis`")?;
        if !words.keyword("deg") {
            return Err(format!(
                "`{}`: expected `deg` and the angle after the axis",
                words.short()
            ));
        }
        let deg = words.numbers::<1>("an angle in degrees after `deg`")?[0];
        words.end()?;
        Ok(Self { axis, deg })
    }
}

/// The rotations, `rotations[0]` applied first.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(transparent)]
pub struct Rotations(pub Vec<Rotation>);

impl Lines for Rotations {
    fn syntax(&self) -> &'static str {
        "axis x y z deg θ"
    }

    fn lines(&self) -> Vec<String> {
        self.0.iter().map(ToString::to_string).collect()
    }

    fn set_lines(&mut self, lines: &[&str]) -> Result<(), String> {
        self.0 = parse_lines(lines)?;
        Ok(())
    }
}

/// One translation of a camera path, written `move x y z`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Translation([f64; 3]);

impl std::str::FromStr for Translation {
    type Err = String;

    fn from_str(line: &str) -> Result<Self, String> {
        let mut words = Words::new(line);
        if !words.keyword("move") {
            return Err(format!(
                "`{}`: a translation is written `move x y z`",
                words.short()
            ));
        }
        let t = words.numbers("a translation x y z after `move`")?;
        words.end()?;
        Ok(Self(t))
    }
}

/// The translations of a camera path, one per rotation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(transparent)]
pub struct Translations(pub Vec<[f64; 3]>);

impl Lines for Translations {
    fn syntax(&self) -> &'static str {
        "move x y z"
    }

    fn lines(&self) -> Vec<String> {
        self.0
            .iter()
            .map(|t| {
                format!(
                    "move {} {} {}",
                    real_text(t[0]),
                    real_text(t[1]),
                    real_text(t[2])
                )
            })
            .collect()
    }

    fn set_lines(&mut self, lines: &[&str]) -> Result<(), String> {
        self.0 = parse_lines::<Translation>(lines)?
            .into_iter()
            .map(|t| t.0)
            .collect();
        Ok(())
    }
}

/// Rotations applied to a point, optionally as the steps of a camera path.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QuaternionInput {
    /// The rotations, `rotations[0]` first.
    pub rotations: Rotations,
    /// The point P.
    pub point: [f64; 3],
    /// A camera path's translations, one per rotation: step i is `M(t_i, q_i)` and the steps
    /// concatenate as `M_1 · M_2 ··· M_k` (see the module documentation).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub translations: Option<Translations>,
}

/// Coordinates in the editor.
const COORDINATE: Number = Number::range(-100.0, 100.0).snap(0.5);

impl Edit for QuaternionInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.lines(
            &Field::new("rotations", "rotations (first applied first)"),
            &mut self.rotations,
        );
        e.reals(
            &Field::new("point", "point P").components(&["x", "y", "z"]),
            &mut self.point,
            &COORDINATE,
        );
        let count = self.rotations.0.len().max(1);
        e.option(
            &Field::new(
                "translations",
                "camera path: a translation per rotation (M = M_1 · M_2 ···)",
            ),
            &mut self.translations,
            || Translations(vec![[0.0; 3]; count]),
            |e, field, translations| e.lines(field, translations),
        );
    }
}

impl QuaternionInput {
    /// Checks the rotations, the point and the translations, naming the field at fault.
    pub fn validated(&self) -> Result<(), InputError> {
        let rotations = &self.rotations.0;
        check_count("rotations", rotations.len(), MAX_OPS, "rotations")?;
        for (index, rotation) in rotations.iter().enumerate() {
            let field = format!("rotations[{index}].axis");
            check_components(&field, &rotation.axis)?;
            if algebra::length(rotation.axis) < 1e-9 {
                return Err(InputError::field(
                    &field,
                    "the axis has no direction: give a non-zero vector",
                ));
            }
            check_angle(&format!("rotations[{index}].deg"), rotation.deg)?;
        }
        check_components("point", &self.point)?;
        if let Some(translations) = &self.translations {
            if translations.0.len() != rotations.len() {
                return Err(InputError::field(
                    "translations",
                    format!(
                        "give one translation per rotation: {} translations for {} rotations",
                        translations.0.len(),
                        rotations.len()
                    ),
                ));
            }
            for (index, t) in translations.0.iter().enumerate() {
                check_components(&format!("translations[{index}]"), t)?;
            }
        }
        Ok(())
    }
}

impl AlgorithmSpec for QuaternionRotate {
    type Input = QuaternionInput;
    type Stepper = TraceStepper<QuaternionState>;

    const META: Meta = Meta {
        id: "quaternion.rotate",
        title: "Rotation with quaternions",
        section: "3.5",
        chapter: crate::chapters::TRANSFORMATIONS,
    };

    fn example_input() -> QuaternionInput {
        presets::two_rotations()
    }

    fn presets() -> Vec<(&'static str, QuaternionInput)> {
        vec![
            ("90° about z", presets::quarter_turn_about_z()),
            ("about (1,1,1) by 120°", presets::about_the_diagonal()),
            ("two rotations", presets::two_rotations()),
            ("-q: 270° about -z", presets::minus_q()),
            ("camera path", presets::camera_path()),
        ]
    }

    fn listing(_input: &QuaternionInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &QuaternionInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(input: &QuaternionInput, items: &[Written]) -> Value {
        let q = items.iter().find_map(|item| match item {
            Written::Quaternion(q) => Some(q.to_array().map(clean)),
            _ => None,
        });
        let matrix = items.iter().find_map(|item| match item {
            Written::Matrix(m) => Some(m.to_json()),
            _ => None,
        });
        let point = items.iter().find_map(|item| match item {
            Written::Point(p) => Some(p.map(clean)),
            _ => None,
        });
        if input.translations.is_some() {
            let t = items.iter().find_map(|item| match item {
                Written::Translation(t) => Some(t.map(clean)),
                _ => None,
            });
            json!({ "q": q, "matrix": matrix, "point": point, "t": t })
        } else {
            json!({ "q": q, "matrix": matrix, "point": point })
        }
    }
}

/// The presets: the script's checks, the diagonal that cycles the axes, two rotations in both
/// orders, -q, and a camera path (Fig. 3.12).
pub mod presets {
    use super::{QuaternionInput, Rotation, Rotations, Translations};

    fn rotations(list: &[([f64; 3], f64)]) -> Rotations {
        Rotations(
            list.iter()
                .map(|&(axis, deg)| Rotation { axis, deg })
                .collect(),
        )
    }

    /// q = cos 45° + sin 45° k takes (1, 0, 0) to (0, 1, 0).
    pub fn quarter_turn_about_z() -> QuaternionInput {
        QuaternionInput {
            rotations: rotations(&[([0.0, 0.0, 1.0], 90.0)]),
            point: [1.0, 0.0, 0.0],
            translations: None,
        }
    }

    /// 120° about (1, 1, 1) cycles the axes: x to y, y to z, z to x.
    pub fn about_the_diagonal() -> QuaternionInput {
        QuaternionInput {
            rotations: rotations(&[([1.0, 1.0, 1.0], 120.0)]),
            point: [1.0, 0.0, 0.0],
            translations: None,
        }
    }

    /// 90° about x, then 90° about y: the narration compares the reverse order.
    pub fn two_rotations() -> QuaternionInput {
        QuaternionInput {
            rotations: rotations(&[([1.0, 0.0, 0.0], 90.0), ([0.0, 1.0, 0.0], 90.0)]),
            point: [1.0, 2.0, 0.0],
            translations: None,
        }
    }

    /// 270° about -z is q' = -q of the quarter turn about z: the same rotation.
    pub fn minus_q() -> QuaternionInput {
        QuaternionInput {
            rotations: rotations(&[([0.0, 0.0, -1.0], 270.0)]),
            point: [1.0, 0.0, 0.0],
            translations: None,
        }
    }

    /// A camera that moves ahead along its own x axis and turns after every move; P sits one unit
    /// above the last camera.
    pub fn camera_path() -> QuaternionInput {
        QuaternionInput {
            rotations: rotations(&[
                ([0.0, 1.0, 0.0], 30.0),
                ([0.0, 1.0, 0.0], 45.0),
                ([0.0, 0.0, 1.0], 30.0),
                ([1.0, 0.0, 0.0], 60.0),
            ]),
            point: [0.0, 1.0, 0.0],
            translations: Some(Translations(vec![
                [1.0, 0.0, 0.0],
                [2.0, 0.0, 0.0],
                [2.0, 0.0, 0.0],
                [2.0, 0.5, 0.0],
            ])),
        }
    }
}
