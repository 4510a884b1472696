//! The elementary 3D operations of script 3.4 (translation, scaling, the rotations about x, y, z
//! or any axis, the mirrors, the three shears), each scaling or rotation optionally about a point,
//! with their homogeneous 4x4 matrices, their JSON form
//! (`{"rotate": 60, "axis": [1, 2, 2], "through": [1, 0, 0]}`) and their text form
//! (`rotate 60 axis 1 2 2 through 1 0 0`), which the app's editor and share links use.
//!
//! The rotation about any axis is (3.23) with its sign error fixed: entry (2, 3) is
//! `u_y u_z (1 - cos θ) - u_x sin θ` (the script prints `+ u_x sin θ`), for the axis made a unit
//! vector first.
//!
//! ```
//! use stepwise_algorithms::transform::ops3d::Op3d;
//!
//! let op: Op3d = serde_json::from_str(r#"{"rotate": 90, "axis": "z"}"#).expect("an operation");
//! assert_eq!(op.to_string(), "rotate 90 axis z");
//! // (3.16): (1, 0, 0, 1) turned by 90° about z is (0, 1, 0, 1).
//! assert_eq!(op.matrix().apply([1.0, 0.0, 0.0, 1.0]).map(f64::round), [0.0, 1.0, 0.0, 1.0]);
//! ```

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::InputError;
use stepwise_core::edit::{Lines, real_text};

use super::matrix::Matrix;
use super::ops::{Words, parse_lines};
use super::vector::normalized;
use super::{check_angle, check_value};

/// A coordinate axis: what a named rotation turns about and what a mirror negates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Coord {
    /// The x axis.
    X,
    /// The y axis.
    Y,
    /// The z axis.
    Z,
}

impl Coord {
    /// Its index in (x, y, z).
    pub const fn index(self) -> usize {
        match self {
            Self::X => 0,
            Self::Y => 1,
            Self::Z => 2,
        }
    }

    /// Its name, `x`, `y` or `z`.
    pub const fn name(self) -> &'static str {
        match self {
            Self::X => "x",
            Self::Y => "y",
            Self::Z => "z",
        }
    }

    /// The axis named `word`, if any.
    fn parse(word: &str) -> Option<Self> {
        match word.to_ascii_lowercase().as_str() {
            "x" => Some(Self::X),
            "y" => Some(Self::Y),
            "z" => Some(Self::Z),
            _ => None,
        }
    }
}

/// What a rotation turns about: a coordinate axis, or any direction U (made a unit vector).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "Value", into = "Value")]
pub enum Axis {
    /// A coordinate axis: (3.16), (3.17) or (3.18).
    Named(Coord),
    /// Any direction U = (ux, uy, uz), not necessarily of unit length: (3.23).
    Vector([f64; 3]),
}

impl TryFrom<Value> for Axis {
    type Error = String;

    fn try_from(value: Value) -> Result<Self, String> {
        let wanted = "expected \"x\", \"y\", \"z\" or a direction [ux, uy, uz]";
        match &value {
            Value::String(name) => Coord::parse(name)
                .map(Self::Named)
                .ok_or_else(|| format!("`{name}`: {wanted}")),
            Value::Array(items) if items.len() == 3 => {
                let mut u = [0.0; 3];
                for (component, item) in u.iter_mut().zip(items) {
                    *component = item.as_f64().ok_or_else(|| wanted.to_owned())?;
                }
                Ok(Self::Vector(u))
            }
            _ => Err(wanted.to_owned()),
        }
    }
}

impl From<Axis> for Value {
    fn from(axis: Axis) -> Self {
        match axis {
            Axis::Named(coord) => json!(coord.name()),
            Axis::Vector(u) => json!(u),
        }
    }
}

impl Axis {
    /// The axis as a unit vector, or `None` for a zero direction.
    pub fn unit(&self) -> Option<[f64; 3]> {
        match *self {
            Self::Named(coord) => {
                let mut u = [0.0; 3];
                u[coord.index()] = 1.0;
                Some(u)
            }
            Self::Vector(u) => normalized(u),
        }
    }
}

/// One operation of a composite 3D transform.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "Op3dJson", into = "Op3dJson")]
pub enum Op3d {
    /// Translation by (tx, ty, tz) (3.14).
    Translate([f64; 3]),
    /// Scaling by (sx, sy, sz) (3.15), about the origin or a point.
    Scale {
        /// The factors.
        factors: [f64; 3],
        /// The fixed point, if not the origin.
        about: Option<[f64; 3]>,
    },
    /// Rotation by an angle in degrees, counter-clockwise looking from the axis' positive end
    /// toward the origin, about an axis through the origin or through a point.
    Rotate {
        /// The angle in degrees.
        degrees: f64,
        /// The axis' direction.
        axis: Axis,
        /// A point on the axis, if not the origin.
        through: Option<[f64; 3]>,
    },
    /// The mirror that negates one coordinate; `z` is the change between the right- and the
    /// left-handed system (3.24).
    Mirror(Coord),
    /// xy-shear (3.20): x += shx z, y += shy z.
    ShearXy([f64; 2]),
    /// xz-shear (3.21): x += shx y, z += shz y.
    ShearXz([f64; 2]),
    /// yz-shear (3.22): y += shy x, z += shz x.
    ShearYz([f64; 2]),
}

/// The JSON form: exactly one of the operation keys, `about` with scale, `axis` and `through`
/// with rotate.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Op3dJson {
    #[serde(skip_serializing_if = "Option::is_none")]
    translate: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    scale: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    about: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    rotate: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    axis: Option<Axis>,
    #[serde(skip_serializing_if = "Option::is_none")]
    through: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    mirror: Option<Coord>,
    #[serde(skip_serializing_if = "Option::is_none")]
    shear_xy: Option<[f64; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    shear_xz: Option<[f64; 2]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    shear_yz: Option<[f64; 2]>,
}

impl TryFrom<Op3dJson> for Op3d {
    type Error = String;

    fn try_from(json: Op3dJson) -> Result<Self, String> {
        let Op3dJson {
            translate,
            scale,
            about,
            rotate,
            axis,
            through,
            mirror,
            shear_xy,
            shear_xz,
            shear_yz,
        } = json;
        let kinds = [
            translate.is_some(),
            scale.is_some(),
            rotate.is_some(),
            mirror.is_some(),
            shear_xy.is_some(),
            shear_xz.is_some(),
            shear_yz.is_some(),
        ];
        if kinds.iter().filter(|k| **k).count() != 1 {
            return Err(
                "an operation has exactly one of translate, scale, rotate, mirror, \
                        shear_xy, shear_xz, shear_yz"
                    .to_owned(),
            );
        }
        if about.is_some() && scale.is_none() {
            return Err("`about` goes with scale (a rotation's point is `through`)".to_owned());
        }
        if (axis.is_some() || through.is_some()) && rotate.is_none() {
            return Err("`axis` and `through` go with rotate".to_owned());
        }
        let op = if let Some(factors) = scale {
            Self::Scale { factors, about }
        } else if let Some(degrees) = rotate {
            let axis = axis.ok_or_else(|| {
                "a rotation needs an `axis`: \"x\", \"y\", \"z\" or [ux, uy, uz]".to_owned()
            })?;
            Self::Rotate {
                degrees,
                axis,
                through,
            }
        } else if let Some(t) = translate {
            Self::Translate(t)
        } else if let Some(coord) = mirror {
            Self::Mirror(coord)
        } else if let Some(sh) = shear_xy {
            Self::ShearXy(sh)
        } else if let Some(sh) = shear_xz {
            Self::ShearXz(sh)
        } else {
            Self::ShearYz(shear_yz.unwrap_or_default())
        };
        Ok(op)
    }
}

impl From<Op3d> for Op3dJson {
    fn from(op: Op3d) -> Self {
        let mut json = Self::default();
        match op {
            Op3d::Translate(t) => json.translate = Some(t),
            Op3d::Scale { factors, about } => {
                json.scale = Some(factors);
                json.about = about;
            }
            Op3d::Rotate {
                degrees,
                axis,
                through,
            } => {
                json.rotate = Some(degrees);
                json.axis = Some(axis);
                json.through = through;
            }
            Op3d::Mirror(coord) => json.mirror = Some(coord),
            Op3d::ShearXy(sh) => json.shear_xy = Some(sh),
            Op3d::ShearXz(sh) => json.shear_xz = Some(sh),
            Op3d::ShearYz(sh) => json.shear_yz = Some(sh),
        }
        json
    }
}

/// T(tx, ty, tz) (3.14).
pub fn translation(t: [f64; 3]) -> Matrix<4> {
    Matrix([
        [1.0, 0.0, 0.0, t[0]],
        [0.0, 1.0, 0.0, t[1]],
        [0.0, 0.0, 1.0, t[2]],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// S(sx, sy, sz) about the origin (3.15).
pub fn scaling(s: [f64; 3]) -> Matrix<4> {
    Matrix([
        [s[0], 0.0, 0.0, 0.0],
        [0.0, s[1], 0.0, 0.0],
        [0.0, 0.0, s[2], 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// A 3x3 linear part placed in a 4x4 matrix that leaves W alone.
pub fn linear(a: [[f64; 3]; 3]) -> Matrix<4> {
    let mut m = Matrix::identity();
    for (row, values) in m.0.iter_mut().zip(a) {
        row[..3].copy_from_slice(&values);
    }
    m
}

/// The rotation about a coordinate axis by `degrees`, (3.16) to (3.18).
pub fn axis_rotation(coord: Coord, degrees: f64) -> Matrix<4> {
    let (s, c) = degrees.to_radians().sin_cos();
    linear(match coord {
        Coord::X => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        Coord::Y => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        Coord::Z => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    })
}

/// The rotation by `degrees` about the unit axis `u` through the origin: (3.23) with entry (2, 3)
/// corrected to `u_y u_z (1 - cos θ) - u_x sin θ`.
pub fn rotation_about(axis: [f64; 3], degrees: f64) -> Matrix<4> {
    let (sin, cos) = degrees.to_radians().sin_cos();
    let [x, y, z] = axis;
    let versine = 1.0 - cos;
    linear([
        [
            x * x + cos * (1.0 - x * x),
            x * y * versine - z * sin,
            z * x * versine + y * sin,
        ],
        [
            x * y * versine + z * sin,
            y * y + cos * (1.0 - y * y),
            y * z * versine - x * sin,
        ],
        [
            z * x * versine - y * sin,
            y * z * versine + x * sin,
            z * z + cos * (1.0 - z * z),
        ],
    ])
}

/// `m` with `p` as its fixed point: T(p) · m · T(-p).
fn about_point(m: Matrix<4>, p: Option<[f64; 3]>) -> Matrix<4> {
    match p {
        Some(p) => translation(p).mul(&m).mul(&translation(p.map(|v| -v))),
        None => m,
    }
}

impl Op3d {
    /// The operation's homogeneous matrix (about a point: T(p) · M · T(-p)). A zero axis, which
    /// [`Op3d::check`] refuses, leaves the identity.
    pub fn matrix(&self) -> Matrix<4> {
        match *self {
            Self::Translate(t) => translation(t),
            Self::Scale { factors, about } => about_point(scaling(factors), about),
            Self::Rotate {
                degrees,
                axis,
                through,
            } => {
                let turn = match axis {
                    Axis::Named(coord) => axis_rotation(coord, degrees),
                    Axis::Vector(_) => axis
                        .unit()
                        .map_or_else(Matrix::identity, |u| rotation_about(u, degrees)),
                };
                about_point(turn, through)
            }
            Self::Mirror(coord) => {
                let mut factors = [1.0; 3];
                factors[coord.index()] = -1.0;
                scaling(factors)
            }
            Self::ShearXy([a, b]) => linear([[1.0, 0.0, a], [0.0, 1.0, b], [0.0, 0.0, 1.0]]),
            Self::ShearXz([a, b]) => linear([[1.0, a, 0.0], [0.0, 1.0, 0.0], [0.0, b, 1.0]]),
            Self::ShearYz([a, b]) => linear([[1.0, 0.0, 0.0], [a, 1.0, 0.0], [b, 0.0, 1.0]]),
        }
    }

    /// Checks its numbers, naming `field` and the number's key when one is not finite or out of
    /// range, and a rotation's axis when it is zero.
    pub fn check(&self, field: &str) -> Result<(), InputError> {
        let at = |key: &str| format!("{field}.{key}");
        let values = |key: &str, values: &[f64]| -> Result<(), InputError> {
            for (index, value) in values.iter().enumerate() {
                check_value(&at(&format!("{key}[{index}]")), *value)?;
            }
            Ok(())
        };
        match *self {
            Self::Translate(t) => values("translate", &t),
            Self::Scale { factors, about } => {
                values("scale", &factors)?;
                about.map_or(Ok(()), |p| values("about", &p))
            }
            Self::Rotate {
                degrees,
                axis,
                through,
            } => {
                check_angle(&at("rotate"), degrees)?;
                if let Axis::Vector(u) = axis {
                    values("axis", &u)?;
                    if axis.unit().is_none() {
                        return Err(InputError::field(
                            at("axis"),
                            "the axis (0, 0, 0) has no direction to turn about",
                        ));
                    }
                }
                through.map_or(Ok(()), |p| values("through", &p))
            }
            Self::Mirror(_) => Ok(()),
            Self::ShearXy(sh) => values("shear_xy", &sh),
            Self::ShearXz(sh) => values("shear_xz", &sh),
            Self::ShearYz(sh) => values("shear_yz", &sh),
        }
    }

    /// The matrix's name as the script writes it: `T(1, 2, 3)`, `R_x(30°)`,
    /// `T(1, 0, 0) · R_U(60°) · T(-1, 0, 0)`, `SH_xy(1, 0.5)`.
    pub fn formula(&self) -> String {
        let n = |v: f64| real_text(v);
        let triple = |p: [f64; 3]| format!("{}, {}, {}", n(p[0]), n(p[1]), n(p[2]));
        let around = |inner: String, p: Option<[f64; 3]>| match p {
            Some(p) => format!("T({}) · {inner} · T({})", triple(p), triple(p.map(|v| -v))),
            None => inner,
        };
        match *self {
            Self::Translate(t) => format!("T({})", triple(t)),
            Self::Scale { factors, about } => around(format!("S({})", triple(factors)), about),
            Self::Rotate {
                degrees,
                axis,
                through,
            } => {
                let name = match axis {
                    Axis::Named(coord) => coord.name().to_owned(),
                    Axis::Vector(_) => "U".to_owned(),
                };
                around(format!("R_{name}({}°)", n(degrees)), through)
            }
            Self::Mirror(Coord::Z) => "M_RL = S(1, 1, -1)".to_owned(),
            Self::Mirror(coord) => {
                let mut factors = [1.0; 3];
                factors[coord.index()] = -1.0;
                format!("S({})", triple(factors))
            }
            Self::ShearXy([a, b]) => format!("SH_xy({}, {})", n(a), n(b)),
            Self::ShearXz([a, b]) => format!("SH_xz({}, {})", n(a), n(b)),
            Self::ShearYz([a, b]) => format!("SH_yz({}, {})", n(a), n(b)),
        }
    }

    /// What the operation does, in words.
    pub fn meaning(&self) -> String {
        let n = |v: f64| real_text(v);
        let point = |p: [f64; 3]| format!("({}, {}, {})", n(p[0]), n(p[1]), n(p[2]));
        match *self {
            Self::Translate(t) => format!("move by {}", point(t)),
            Self::Scale { factors, about } => format!(
                "scale x by {}, y by {} and z by {} about {}",
                n(factors[0]),
                n(factors[1]),
                n(factors[2]),
                about.map_or_else(|| "the origin".to_owned(), point)
            ),
            Self::Rotate {
                degrees,
                axis,
                through,
            } => {
                let axis = match (axis, through) {
                    (Axis::Named(coord), None) => format!("the {} axis", coord.name()),
                    (Axis::Named(coord), Some(p)) => {
                        format!("the {} direction through {}", coord.name(), point(p))
                    }
                    (Axis::Vector(u), None) => format!("U = {} through the origin", point(u)),
                    (Axis::Vector(u), Some(p)) => format!("U = {} through {}", point(u), point(p)),
                };
                let sense = if degrees < 0.0 {
                    "clockwise"
                } else {
                    "counter-clockwise"
                };
                format!(
                    "turn {}° {sense} (seen from the axis' tip) about {axis}",
                    n(degrees.abs())
                )
            }
            Self::Mirror(Coord::Z) => {
                "negate z: the change between the right- and the left-handed system (3.24)"
                    .to_owned()
            }
            Self::Mirror(coord) => format!(
                "mirror in the plane {} = 0: negate {}",
                coord.name(),
                coord.name()
            ),
            Self::ShearXy([a, b]) => format!("shear: x += {} z, y += {} z", n(a), n(b)),
            Self::ShearXz([a, b]) => format!("shear: x += {} y, z += {} y", n(a), n(b)),
            Self::ShearYz([a, b]) => format!("shear: y += {} x, z += {} x", n(a), n(b)),
        }
    }
}

/// The text form, as the editor and links show it.
impl std::fmt::Display for Op3d {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let n = |v: f64| real_text(v);
        let triple = |p: [f64; 3]| format!("{} {} {}", n(p[0]), n(p[1]), n(p[2]));
        let point = |key: &str, p: Option<[f64; 3]>| {
            p.map_or_else(String::new, |p| format!(" {key} {}", triple(p)))
        };
        match *self {
            Self::Translate(t) => write!(f, "translate {}", triple(t)),
            Self::Scale { factors, about } => {
                write!(f, "scale {}{}", triple(factors), point("about", about))
            }
            Self::Rotate {
                degrees,
                axis,
                through,
            } => {
                let axis = match axis {
                    Axis::Named(coord) => coord.name().to_owned(),
                    Axis::Vector(u) => triple(u),
                };
                write!(
                    f,
                    "rotate {} axis {axis}{}",
                    n(degrees),
                    point("through", through)
                )
            }
            Self::Mirror(coord) => write!(f, "mirror {}", coord.name()),
            Self::ShearXy([a, b]) => write!(f, "shear_xy {} {}", n(a), n(b)),
            Self::ShearXz([a, b]) => write!(f, "shear_xz {} {}", n(a), n(b)),
            Self::ShearYz([a, b]) => write!(f, "shear_yz {} {}", n(a), n(b)),
        }
    }
}

impl std::str::FromStr for Op3d {
    type Err = String;

    fn from_str(line: &str) -> Result<Self, String> {
        let mut words = Words::new(line);
        let point = |words: &mut Words<'_>, key: &str| -> Result<Option<[f64; 3]>, String> {
            if words.keyword(key) {
                Ok(Some(
                    words.numbers(&format!("a point x y z after `{key}`"))?,
                ))
            } else {
                Ok(None)
            }
        };
        let kind = words.word().unwrap_or_default().to_ascii_lowercase();
        let op = match kind.as_str() {
            "translate" => Self::Translate(words.numbers("tx ty tz")?),
            "scale" => Self::Scale {
                factors: words.numbers("sx sy sz")?,
                about: point(&mut words, "about")?,
            },
            "rotate" => {
                let degrees = words.numbers::<1>("an angle in degrees")?[0];
                if !words.keyword("axis") {
                    return Err(format!(
                        "`{}`: expected `axis x`, `axis y`, `axis z` or `axis ux uy uz`",
                        words.short()
                    ));
                }
                let named = [Coord::X, Coord::Y, Coord::Z]
                    .into_iter()
                    .find(|coord| words.keyword(coord.name()));
                let axis = match named {
                    Some(coord) => Axis::Named(coord),
                    None => {
                        Axis::Vector(words.numbers("x, y, z or a direction ux uy uz after `axis`")?)
                    }
                };
                Self::Rotate {
                    degrees,
                    axis,
                    through: point(&mut words, "through")?,
                }
            }
            "mirror" => Self::Mirror(words.word().and_then(Coord::parse).ok_or_else(|| {
                format!("`{}`: expected x, y or z after `mirror`", words.short())
            })?),
            "shear_xy" => Self::ShearXy(words.numbers("shx shy")?),
            "shear_xz" => Self::ShearXz(words.numbers("shx shz")?),
            "shear_yz" => Self::ShearYz(words.numbers("shy shz")?),
            _ => {
                return Err(format!(
                    "`{}`: an operation starts with translate, scale, rotate, mirror, shear_xy, \
                     shear_xz or shear_yz",
                    words.short()
                ));
            }
        };
        words.end()?;
        Ok(op)
    }
}

/// A list of 3D operations, `ops[0]` applied first.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(transparent)]
pub struct Ops3d(pub Vec<Op3d>);

impl Lines for Ops3d {
    fn syntax(&self) -> &'static str {
        "translate tx ty tz | scale sx sy sz [about x y z] | rotate deg axis x|y|z|ux uy uz \
         [through x y z] | mirror x|y|z | shear_xy shx shy | shear_xz shx shz | shear_yz shy shz"
    }

    fn lines(&self) -> Vec<String> {
        self.0.iter().map(ToString::to_string).collect()
    }

    fn set_lines(&mut self, lines: &[&str]) -> Result<(), String> {
        self.0 = parse_lines(lines)?;
        Ok(())
    }
}

/// The product `M_n ··· M_1` of `ops`' matrices, `ops[0]` acting first.
pub fn compose(ops: &[Op3d]) -> Matrix<4> {
    ops.iter()
        .fold(Matrix::identity(), |m, op| op.matrix().mul(&m))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close<const N: usize>(a: [f64; N], b: [f64; N]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12)
    }

    #[test]
    fn text_and_json_forms_round_trip() {
        let ops = [
            Op3d::Translate([3.0, -4.0, 0.5]),
            Op3d::Scale {
                factors: [0.5, 0.25, 2.0],
                about: Some([1.0, 2.0, 3.0]),
            },
            Op3d::Rotate {
                degrees: 45.0,
                axis: Axis::Named(Coord::Y),
                through: None,
            },
            Op3d::Rotate {
                degrees: -60.0,
                axis: Axis::Vector([1.0, 2.0, 2.0]),
                through: Some([1.0, 0.0, -1.0]),
            },
            Op3d::Mirror(Coord::Z),
            Op3d::ShearXy([2.0, -1.5]),
            Op3d::ShearXz([0.5, 1.0]),
            Op3d::ShearYz([-1.0, 3.0]),
        ];
        for op in ops {
            assert_eq!(op.to_string().parse::<Op3d>(), Ok(op), "{op}");
            let json = serde_json::to_string(&op).expect("serializes");
            assert_eq!(serde_json::from_str::<Op3d>(&json).expect("reads"), op);
        }
        assert_eq!(
            serde_json::to_value(ops[3]).expect("serializes"),
            json!({"rotate": -60.0, "axis": [1.0, 2.0, 2.0], "through": [1.0, 0.0, -1.0]})
        );
        assert_eq!(
            serde_json::to_value(ops[2]).expect("serializes"),
            json!({"rotate": 45.0, "axis": "y"})
        );
    }

    #[test]
    fn bad_operations_are_refused_with_a_reason() {
        for json in [
            r#"{"translate": [1, 2]}"#,
            r#"{"rotate": 30}"#,
            r#"{"rotate": 30, "axis": "w"}"#,
            r#"{"rotate": 30, "axis": [1, 2]}"#,
            r#"{"scale": [1, 1, 1], "through": [0, 0, 0]}"#,
            r#"{"rotate": 30, "axis": "x", "about": [0, 0, 0]}"#,
            r#"{"mirror": "q"}"#,
            r#"{"translate": [1, 2, 3], "mirror": "x"}"#,
            r#"{"shear_xy": [1, 2, 3]}"#,
        ] {
            assert!(serde_json::from_str::<Op3d>(json).is_err(), "{json}");
        }
        for line in [
            "spin 3",
            "rotate 30",
            "rotate 30 axis",
            "rotate 30 axis 1 2",
            "rotate 9 axis x through 1",
            "translate 1 2",
            "mirror w",
            "shear_yz 1",
        ] {
            assert!(line.parse::<Op3d>().is_err(), "{line}");
        }
        let zero = Op3d::Rotate {
            degrees: 30.0,
            axis: Axis::Vector([0.0, 0.0, 0.0]),
            through: None,
        };
        let error = zero.check("ops[2]").expect_err("refused");
        assert!(error.to_string().contains("`ops[2].axis`"), "{error}");
    }

    #[test]
    fn rotations_turn_the_way_the_script_says() {
        // 3.4.1: positive about x takes y to z, about y z to x, about z x to y.
        let turn = |coord, v: [f64; 4]| axis_rotation(coord, 90.0).apply(v).map(f64::round);
        assert!(close(
            turn(Coord::X, [0.0, 1.0, 0.0, 1.0]),
            [0.0, 0.0, 1.0, 1.0]
        ));
        assert!(close(
            turn(Coord::Y, [0.0, 0.0, 1.0, 1.0]),
            [1.0, 0.0, 0.0, 1.0]
        ));
        assert!(close(
            turn(Coord::Z, [1.0, 0.0, 0.0, 1.0]),
            [0.0, 1.0, 0.0, 1.0]
        ));
        // (3.23) for a coordinate axis is that axis' own rotation.
        for coord in [Coord::X, Coord::Y, Coord::Z] {
            let mut u = [0.0; 3];
            u[coord.index()] = 1.0;
            assert!(rotation_about(u, 37.0).approx_eq(&axis_rotation(coord, 37.0), 1e-12));
        }
    }

    #[test]
    fn shears_and_mirrors_move_the_way_the_script_says() {
        let p = [1.0, 2.0, 3.0, 1.0];
        assert!(close(
            Op3d::ShearXy([2.0, 3.0]).matrix().apply(p),
            [7.0, 11.0, 3.0, 1.0]
        ));
        assert!(close(
            Op3d::ShearXz([2.0, 3.0]).matrix().apply(p),
            [5.0, 2.0, 9.0, 1.0]
        ));
        assert!(close(
            Op3d::ShearYz([2.0, 3.0]).matrix().apply(p),
            [1.0, 4.0, 6.0, 1.0]
        ));
        assert!(close(
            Op3d::Mirror(Coord::X).matrix().apply(p),
            [-1.0, 2.0, 3.0, 1.0]
        ));
        // (3.24) is its own inverse.
        let m = Op3d::Mirror(Coord::Z).matrix();
        assert!(close(m.apply(p), [1.0, 2.0, -3.0, 1.0]));
        assert!(m.mul(&m).approx_eq(&Matrix::identity(), 0.0));
    }
}
