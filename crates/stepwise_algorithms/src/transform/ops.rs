//! The elementary 2D operations of script 3.2 (translation, scaling, rotation, the two shears),
//! each optionally about a point, with their homogeneous matrices, their JSON form
//! (`{"rotate": 90, "about": [2, 1]}`) and their text form (`rotate 90 about 2 1`), which the app's
//! editor and share links use.
//!
//! ```
//! use stepwise_algorithms::transform::ops::Op2d;
//!
//! let op: Op2d = serde_json::from_str(r#"{"rotate": 90, "about": [2, 1]}"#).expect("an operation");
//! assert_eq!(op.to_string(), "rotate 90 about 2 1");
//! assert_eq!(op.matrix().apply([3.0, 1.0, 1.0]).map(f64::round), [2.0, 2.0, 1.0]);
//! ```

use serde::{Deserialize, Serialize};
use stepwise_core::edit::{Lines, real_text};

use stepwise_core::InputError;

use super::matrix::Matrix;
use super::{check_angle, check_value};

/// One operation of a composite 2D transform.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "Op2dJson", into = "Op2dJson")]
pub enum Op2d {
    /// Translation by (tx, ty).
    Translate([f64; 2]),
    /// Scaling by (sx, sy), about the origin or a point.
    Scale {
        /// The factors.
        factors: [f64; 2],
        /// The fixed point, if not the origin.
        about: Option<[f64; 2]>,
    },
    /// Rotation by an angle in degrees, counter-clockwise, about the origin or a point.
    Rotate {
        /// The angle in degrees.
        degrees: f64,
        /// The centre, if not the origin.
        about: Option<[f64; 2]>,
    },
    /// Shear in x: x' = x + a y.
    ShearX(f64),
    /// Shear in y: y' = y + b x.
    ShearY(f64),
}

/// The JSON form: exactly one of the operation keys, and `about` with scale or rotate.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Op2dJson {
    #[serde(skip_serializing_if = "Option::is_none")]
    translate: Option<[f64; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    scale: Option<[f64; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    rotate: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    shear_x: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    shear_y: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    about: Option<[f64; 2]>,
}

impl TryFrom<Op2dJson> for Op2d {
    type Error = String;

    fn try_from(json: Op2dJson) -> Result<Self, String> {
        let Op2dJson {
            translate,
            scale,
            rotate,
            shear_x,
            shear_y,
            about,
        } = json;
        let kinds = [
            translate.is_some(),
            scale.is_some(),
            rotate.is_some(),
            shear_x.is_some(),
            shear_y.is_some(),
        ];
        if kinds.iter().filter(|k| **k).count() != 1 {
            return Err(
                "an operation has exactly one of translate, scale, rotate, shear_x, shear_y"
                    .to_owned(),
            );
        }
        let op = if let Some(factors) = scale {
            Self::Scale { factors, about }
        } else if let Some(degrees) = rotate {
            Self::Rotate { degrees, about }
        } else if about.is_some() {
            return Err("`about` goes with scale or rotate".to_owned());
        } else if let Some(t) = translate {
            Self::Translate(t)
        } else if let Some(a) = shear_x {
            Self::ShearX(a)
        } else {
            Self::ShearY(shear_y.unwrap_or(0.0))
        };
        Ok(op)
    }
}

impl From<Op2d> for Op2dJson {
    fn from(op: Op2d) -> Self {
        let mut json = Self::default();
        match op {
            Op2d::Translate(t) => json.translate = Some(t),
            Op2d::Scale { factors, about } => {
                json.scale = Some(factors);
                json.about = about;
            }
            Op2d::Rotate { degrees, about } => {
                json.rotate = Some(degrees);
                json.about = about;
            }
            Op2d::ShearX(a) => json.shear_x = Some(a),
            Op2d::ShearY(b) => json.shear_y = Some(b),
        }
        json
    }
}

/// T(tx, ty).
pub fn translation(t: [f64; 2]) -> Matrix<3> {
    Matrix([[1.0, 0.0, t[0]], [0.0, 1.0, t[1]], [0.0, 0.0, 1.0]])
}

/// S(sx, sy) about the origin.
pub fn scaling(s: [f64; 2]) -> Matrix<3> {
    Matrix([[s[0], 0.0, 0.0], [0.0, s[1], 0.0], [0.0, 0.0, 1.0]])
}

/// R(θ) about the origin, θ in degrees, counter-clockwise.
pub fn rotation(degrees: f64) -> Matrix<3> {
    let (sin, cos) = degrees.to_radians().sin_cos();
    Matrix([[cos, -sin, 0.0], [sin, cos, 0.0], [0.0, 0.0, 1.0]])
}

/// `about`'s conjugation T(p) · M · T(-p): `m` with `p` as its fixed point.
fn about_point(m: Matrix<3>, about: Option<[f64; 2]>) -> Matrix<3> {
    match about {
        Some([x, y]) => translation([x, y]).mul(&m).mul(&translation([-x, -y])),
        None => m,
    }
}

impl Op2d {
    /// The operation's homogeneous matrix (about a point: T(p) · M · T(-p)).
    pub fn matrix(&self) -> Matrix<3> {
        match *self {
            Self::Translate(t) => translation(t),
            Self::Scale { factors, about } => about_point(scaling(factors), about),
            Self::Rotate { degrees, about } => about_point(rotation(degrees), about),
            Self::ShearX(a) => Matrix([[1.0, a, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
            Self::ShearY(b) => Matrix([[1.0, 0.0, 0.0], [b, 1.0, 0.0], [0.0, 0.0, 1.0]]),
        }
    }

    /// Checks its numbers, naming `field` and the number's key when one is not finite or out of
    /// range (angles up to ten turns, other numbers up to [`TRANSFORM_BOUND`]).
    pub fn check(&self, field: &str) -> Result<(), InputError> {
        let at = |key: &str| format!("{field}.{key}");
        let about = |p: Option<[f64; 2]>| -> Result<(), InputError> {
            if let Some([x, y]) = p {
                check_value(&at("about[0]"), x)?;
                check_value(&at("about[1]"), y)?;
            }
            Ok(())
        };
        match *self {
            Self::Translate([x, y]) => {
                check_value(&at("translate[0]"), x)?;
                check_value(&at("translate[1]"), y)
            }
            Self::Scale { factors, about: p } => {
                check_value(&at("scale[0]"), factors[0])?;
                check_value(&at("scale[1]"), factors[1])?;
                about(p)
            }
            Self::Rotate { degrees, about: p } => {
                check_angle(&at("rotate"), degrees)?;
                about(p)
            }
            Self::ShearX(a) => check_value(&at("shear_x"), a),
            Self::ShearY(b) => check_value(&at("shear_y"), b),
        }
    }

    /// The matrix's name as the script writes it: `T(2, 1)`, `R(90°)`, `T(2, 1) · R(90°) · T(-2, -1)`.
    pub fn formula(&self) -> String {
        let n = |v: f64| real_text(v);
        let around = |inner: String, about: Option<[f64; 2]>| match about {
            Some([x, y]) => format!("T({}, {}) · {inner} · T({}, {})", n(x), n(y), n(-x), n(-y)),
            None => inner,
        };
        match *self {
            Self::Translate([x, y]) => format!("T({}, {})", n(x), n(y)),
            Self::Scale { factors, about } => {
                around(format!("S({}, {})", n(factors[0]), n(factors[1])), about)
            }
            Self::Rotate { degrees, about } => around(format!("R({}°)", n(degrees)), about),
            Self::ShearX(a) => format!("SHx({})", n(a)),
            Self::ShearY(b) => format!("SHy({})", n(b)),
        }
    }

    /// What the operation does, in words.
    pub fn meaning(&self) -> String {
        let n = |v: f64| real_text(v);
        let about = |about: Option<[f64; 2]>| match about {
            Some([x, y]) => format!("about ({}, {})", n(x), n(y)),
            None => "about the origin".to_owned(),
        };
        match *self {
            Self::Translate([x, y]) => format!("move by ({}, {})", n(x), n(y)),
            Self::Scale { factors, about: p } => format!(
                "scale x by {} and y by {} {}",
                n(factors[0]),
                n(factors[1]),
                about(p)
            ),
            Self::Rotate { degrees, about: p } => {
                let sense = if degrees < 0.0 {
                    "clockwise"
                } else {
                    "counter-clockwise"
                };
                format!("turn {}° {sense} {}", n(degrees.abs()), about(p))
            }
            Self::ShearX(a) => format!("shear in x: x' = x + {} y", n(a)),
            Self::ShearY(b) => format!("shear in y: y' = y + {} x", n(b)),
        }
    }
}

/// The text form, as the editor and links show it.
impl std::fmt::Display for Op2d {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let n = |v: f64| real_text(v);
        let about = |about: Option<[f64; 2]>| {
            about.map_or_else(String::new, |[x, y]| format!(" about {} {}", n(x), n(y)))
        };
        match *self {
            Self::Translate([x, y]) => write!(f, "translate {} {}", n(x), n(y)),
            Self::Scale { factors, about: p } => {
                write!(f, "scale {} {}{}", n(factors[0]), n(factors[1]), about(p))
            }
            Self::Rotate { degrees, about: p } => write!(f, "rotate {}{}", n(degrees), about(p)),
            Self::ShearX(a) => write!(f, "shear_x {}", n(a)),
            Self::ShearY(b) => write!(f, "shear_y {}", n(b)),
        }
    }
}

/// The words and numbers of one line of a record list (`rotate 90 about 2 1`).
pub struct Words<'a> {
    line: &'a str,
    tokens: Vec<&'a str>,
    next: usize,
}

impl<'a> Words<'a> {
    /// The words of `line`, split at spaces and commas.
    pub fn new(line: &'a str) -> Self {
        Self {
            line,
            tokens: line
                .split([' ', ',', '\t'])
                .filter(|w| !w.is_empty())
                .collect(),
            next: 0,
        }
    }

    /// The next word, lower-cased comparisons being the caller's.
    pub fn word(&mut self) -> Option<&'a str> {
        let word = self.tokens.get(self.next).copied();
        self.next += usize::from(word.is_some());
        word
    }

    /// Whether the next word is `keyword`; consumes it if so.
    pub fn keyword(&mut self, keyword: &str) -> bool {
        let found = self
            .tokens
            .get(self.next)
            .is_some_and(|w| w.eq_ignore_ascii_case(keyword));
        self.next += usize::from(found);
        found
    }

    /// `N` finite numbers, or a message naming `what` they are.
    pub fn numbers<const N: usize>(&mut self, what: &str) -> Result<[f64; N], String> {
        let mut out = [0.0; N];
        for value in &mut out {
            *value = self
                .word()
                .and_then(|w| w.parse::<f64>().ok())
                .filter(|v| v.is_finite())
                .ok_or_else(|| format!("`{}`: expected {what}", self.short()))?;
        }
        Ok(out)
    }

    /// Fails unless every word has been read.
    pub fn end(&self) -> Result<(), String> {
        if self.next < self.tokens.len() {
            Err(format!(
                "`{}`: unexpected `{}`",
                self.short(),
                self.tokens[self.next]
            ))
        } else {
            Ok(())
        }
    }

    /// The line, shortened for messages.
    pub fn short(&self) -> String {
        let mut short: String = self.line.trim().chars().take(40).collect();
        if self.line.trim().chars().count() > 40 {
            short.push('…');
        }
        short
    }
}

impl std::str::FromStr for Op2d {
    type Err = String;

    fn from_str(line: &str) -> Result<Self, String> {
        let mut words = Words::new(line);
        let about = |words: &mut Words<'_>| -> Result<Option<[f64; 2]>, String> {
            if words.keyword("about") {
                Ok(Some(words.numbers("a point x y after `about`")?))
            } else {
                Ok(None)
            }
        };
        let kind = words.word().unwrap_or_default().to_ascii_lowercase();
        let op = match kind.as_str() {
            "translate" => Self::Translate(words.numbers("tx ty")?),
            "scale" => Self::Scale {
                factors: words.numbers("sx sy")?,
                about: about(&mut words)?,
            },
            "rotate" => Self::Rotate {
                degrees: words.numbers::<1>("an angle in degrees")?[0],
                about: about(&mut words)?,
            },
            "shear_x" => Self::ShearX(words.numbers::<1>("a shear factor")?[0]),
            "shear_y" => Self::ShearY(words.numbers::<1>("a shear factor")?[0]),
            _ => {
                return Err(format!(
                    "`{}`: an operation starts with translate, scale, rotate, shear_x or shear_y",
                    words.short()
                ));
            }
        };
        words.end()?;
        Ok(op)
    }
}

/// A list of 2D operations, `ops[0]` applied first.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(transparent)]
pub struct Ops2d(pub Vec<Op2d>);

/// Reads records written one per line, skipping blank lines; the message names the line.
pub fn parse_lines<T: std::str::FromStr<Err = String>>(lines: &[&str]) -> Result<Vec<T>, String> {
    lines
        .iter()
        .map(|line| line.trim())
        .filter(|line| !line.is_empty())
        .enumerate()
        .map(|(index, line)| {
            line.parse::<T>()
                .map_err(|message| format!("line {}: {message}", index + 1))
        })
        .collect()
}

impl Lines for Ops2d {
    fn syntax(&self) -> &'static str {
        "translate tx ty | scale sx sy [about x y] | rotate deg [about x y] | shear_x a | shear_y b"
    }

    fn lines(&self) -> Vec<String> {
        self.0.iter().map(ToString::to_string).collect()
    }

    fn set_lines(&mut self, lines: &[&str]) -> Result<(), String> {
        self.0 = parse_lines(lines)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::float_cmp, reason = "the values compared are exact in binary")]
    use super::*;

    #[test]
    fn text_and_json_forms_round_trip() {
        let ops = [
            Op2d::Translate([3.0, -4.0]),
            Op2d::Scale {
                factors: [0.5, 0.25],
                about: Some([1.0, 2.0]),
            },
            Op2d::Rotate {
                degrees: 45.0,
                about: None,
            },
            Op2d::ShearX(2.0),
            Op2d::ShearY(-1.5),
        ];
        for op in ops {
            assert_eq!(op.to_string().parse::<Op2d>(), Ok(op));
            let json = serde_json::to_string(&op).expect("serializes");
            assert_eq!(serde_json::from_str::<Op2d>(&json).expect("reads"), op);
        }
        assert_eq!(
            serde_json::to_value(ops[1]).expect("serializes"),
            serde_json::json!({"scale": [0.5, 0.25], "about": [1.0, 2.0]})
        );
    }

    #[test]
    fn bad_operations_are_refused_with_a_reason() {
        for json in [
            r#"{"translate": [1, 2], "rotate": 3}"#,
            r#"{"shear_x": 1, "about": [0, 0]}"#,
            r"{}",
            r#"{"spin": 3}"#,
        ] {
            assert!(serde_json::from_str::<Op2d>(json).is_err(), "{json}");
        }
        for line in [
            "spin 3",
            "rotate",
            "rotate 9 about 1",
            "translate 1 2 3",
            "scale x y",
        ] {
            assert!(line.parse::<Op2d>().is_err(), "{line}");
        }
    }

    #[test]
    fn shears_move_the_way_the_script_says() {
        // Script 3.2.5 (with the y-shear corrected): SHx (x, y, 1) = (x + a y, y, 1) and
        // SHy (x, y, 1) = (x, y + b x, 1).
        assert_eq!(
            Op2d::ShearX(2.0).matrix().apply([1.0, 1.0, 1.0]),
            [3.0, 1.0, 1.0]
        );
        assert_eq!(
            Op2d::ShearY(3.0).matrix().apply([1.0, 1.0, 1.0]),
            [1.0, 4.0, 1.0]
        );
    }

    #[test]
    fn about_a_point_is_the_script_closed_form() {
        // Script 3.2.7: T(x1, y1) R(θ) T(-x1, -y1) has last column
        // (x1 (1 - cos θ) + y1 sin θ, y1 (1 - cos θ) - x1 sin θ).
        let (x1, y1, theta) = (2.5_f64, -1.0_f64, 37.0_f64);
        let m = Op2d::Rotate {
            degrees: theta,
            about: Some([x1, y1]),
        }
        .matrix();
        let (s, c) = theta.to_radians().sin_cos();
        assert!((m.0[0][2] - (x1 * (1.0 - c) + y1 * s)).abs() < 1e-12);
        assert!((m.0[1][2] - (y1 * (1.0 - c) - x1 * s)).abs() < 1e-12);
    }
}
