//! Linear mapping functions from texture space to a surface (8.5.1): the constants of
//! θ = A u + B, φ = C v + D solved from the control points, then each texture point taken to the
//! spherical patch (the script's octant and Table 8.1); and the cylinder's (u, v) of a point on its
//! wall, with the rule for y < 0.
//!
//! ```
//! use stepwise_algorithms::texture::mapping::{MappingInput, octant_point};
//!
//! // The script's octant: u = 1/4 is θ = π/8; v = 0 is φ = π/2, the equator.
//! let input = MappingInput::octant(vec![[0.25, 0.0]]);
//! let point = octant_point(&input, [0.25, 0.0]);
//! assert!((point.theta - std::f64::consts::PI / 8.0).abs() < 1e-12);
//! assert!((point.x - 0.3827).abs() < 1e-4 && point.y.abs() < 1e-12);
//! ```

use std::f64::consts::TAU;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Choice, Editor, Field, Number};
use stepwise_core::{AlgorithmSpec, Edit, InputError, Listing, Meta};

use super::{TEXTURE_FIELDS, Texture};
use crate::color::num;
use crate::trace::TraceStepper;
use crate::transform::{check_count, check_points, check_value};

/// The registry entry.
pub struct TextureMapping;

/// The most points one run maps.
pub const MAX_POINTS: usize = 32;

/// How far (relative to the radius) a point may lie off the cylinder's wall.
pub const WALL_TOLERANCE: f64 = 1e-3;

/// The surface mapped onto.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Surface {
    /// A patch of the unit sphere between two θ and two φ, by default the script's octant.
    Octant,
    /// A cylinder about the z axis.
    Cylinder,
}

impl Choice for Surface {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::Octant, "spherical octant: (u, v) to the surface"),
        (Self::Cylinder, "cylinder: the wall to (u, v)"),
    ];
}

/// What to map: texture points onto a spherical patch, or points of a cylinder's wall into
/// texture space.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MappingInput {
    /// The surface.
    pub surface: Surface,
    /// The texture points (u, v) mapped onto the spherical patch.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub uv: Vec<[f64; 2]>,
    /// θ at u = 0 and at u = 1, in degrees (the control points; the script's 0 and 90).
    #[serde(default = "default_theta")]
    pub theta_at: [f64; 2],
    /// φ at v = 0 and at v = 1, in degrees (the script's 90 and 45).
    #[serde(default = "default_phi")]
    pub phi_at: [f64; 2],
    /// The cylinder's radius C_r.
    #[serde(default = "one")]
    pub radius: f64,
    /// The cylinder's height C_h.
    #[serde(default = "one")]
    pub height: f64,
    /// Points on the cylinder's wall, mapped into texture space.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub points: Vec<[f64; 3]>,
    /// The texture drawn on the surface.
    #[serde(default = "script_texture")]
    pub texture: Texture,
}

const fn default_theta() -> [f64; 2] {
    [0.0, 90.0]
}

const fn default_phi() -> [f64; 2] {
    [90.0, 45.0]
}

const fn one() -> f64 {
    1.0
}

const fn script_texture() -> Texture {
    Texture::SCRIPT
}

/// Texture coordinates in the fields.
const UNIT: Number = Number::range(0.0, 1.0).snap(0.0625).decimals(4);
/// Angles of the control points.
const ANGLE: Number = Number::range(0.0, 360.0).snap(0.5);
/// The cylinder's sizes.
const SIZE: Number = Number::range(0.1, 100.0).snap(0.1);
/// Points on the wall.
const COORDINATE: Number = Number::range(-100.0, 100.0).snap(0.001).decimals(4);

impl Edit for MappingInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        let before = self.surface;
        e.choose(
            &Field::new("surface", "surface").key("s"),
            &mut self.surface,
        );
        if self.surface != before {
            // A new surface starts from its first preset's points.
            let texture = std::mem::replace(&mut self.texture, Texture::SCRIPT);
            if let Some((_, preset)) = presets::all()
                .into_iter()
                .find(|(_, preset)| preset.surface == self.surface)
            {
                *self = preset;
                self.texture = texture;
            }
        }
        // Only the surface's own points are kept, so that a link and the JSON say the same.
        match self.surface {
            Surface::Octant => {
                self.points.clear();
                (self.radius, self.height) = (1.0, 1.0);
            }
            Surface::Cylinder => {
                self.uv.clear();
                (self.theta_at, self.phi_at) = (default_theta(), default_phi());
            }
        }
        match self.surface {
            Surface::Octant => {
                let mut points: Vec<[f64; 3]> =
                    self.uv.iter().map(|[u, v]| [*u, *v, 0.0]).collect();
                let mut polygons = stepwise_core::edit::Polygons {
                    dim: 2,
                    polygons: vec![std::mem::take(&mut points)],
                };
                let before = polygons.clone();
                e.polygons(
                    &Field::new("uv", "texture points (u, v)")
                        .key("uv")
                        .components(&["u", "v"]),
                    &mut polygons,
                    &UNIT,
                );
                if polygons != before {
                    self.uv = polygons
                        .polygons
                        .into_iter()
                        .flatten()
                        .map(|[u, v, _]| [u, v])
                        .collect();
                }
                e.reals(
                    &Field::new("theta_at", "θ at u = 0, u = 1 (degrees)")
                        .key("th")
                        .components(&["u=0", "u=1"]),
                    &mut self.theta_at,
                    &ANGLE,
                );
                e.reals(
                    &Field::new("phi_at", "φ at v = 0, v = 1 (degrees)")
                        .key("ph")
                        .components(&["v=0", "v=1"]),
                    &mut self.phi_at,
                    &ANGLE,
                );
            }
            Surface::Cylinder => {
                e.real(
                    &Field::new("radius", "radius C_r").key("r"),
                    &mut self.radius,
                    &SIZE,
                );
                e.real(
                    &Field::new("height", "height C_h").key("h"),
                    &mut self.height,
                    &SIZE,
                );
                e.polygon_3d(
                    &Field::new("points", "points R_i on the wall").key("p"),
                    &mut self.points,
                    &COORDINATE,
                );
            }
        }
        self.texture.edit(e, &TEXTURE_FIELDS);
    }
}

impl MappingInput {
    /// Whether this is Table 8.1's mapping: the line u = 1/4 onto the script's octant.
    #[allow(clippy::float_cmp, reason = "the script's values, compared exactly")]
    pub fn is_table_8_1(&self) -> bool {
        self.surface == Surface::Octant
            && self.uv.iter().all(|[u, _]| *u == 0.25)
            && self.theta_at == default_theta()
            && self.phi_at == default_phi()
    }

    /// The script's octant with texture points `uv`.
    pub fn octant(uv: Vec<[f64; 2]>) -> Self {
        Self {
            surface: Surface::Octant,
            uv,
            theta_at: default_theta(),
            phi_at: default_phi(),
            radius: 1.0,
            height: 1.0,
            points: Vec::new(),
            texture: Texture::SCRIPT,
        }
    }

    /// A cylinder of `radius` and `height` with points on its wall.
    pub fn cylinder(radius: f64, height: f64, points: Vec<[f64; 3]>) -> Self {
        Self {
            surface: Surface::Cylinder,
            uv: Vec::new(),
            theta_at: default_theta(),
            phi_at: default_phi(),
            radius,
            height,
            points,
            texture: Texture::SCRIPT,
        }
    }

    /// Each surface takes its own fields; the other's must stay at their defaults, so that what
    /// the CLI accepts a link carries.
    #[allow(
        clippy::float_cmp,
        reason = "the other surface's fields must equal their defaults exactly"
    )]
    fn check_own_fields(&self) -> Result<(), InputError> {
        let foreign = match self.surface {
            Surface::Octant => [
                ("radius", self.radius != 1.0),
                ("height", self.height != 1.0),
                ("points", !self.points.is_empty()),
            ],
            Surface::Cylinder => [
                ("theta_at", self.theta_at != default_theta()),
                ("phi_at", self.phi_at != default_phi()),
                ("uv", !self.uv.is_empty()),
            ],
        };
        if let Some((field, _)) = foreign.iter().find(|(_, given)| *given) {
            return Err(InputError::field(
                *field,
                format!(
                    "belongs to the {}, not to the {} surface given",
                    match self.surface {
                        Surface::Octant => "cylinder",
                        Surface::Cylinder => "octant",
                    },
                    match self.surface {
                        Surface::Octant => "octant",
                        Surface::Cylinder => "cylinder",
                    }
                ),
            ));
        }
        Ok(())
    }

    /// Checks the points (finite, in range, on the wall) and the control angles.
    pub fn validated(&self) -> Result<(), InputError> {
        self.texture.validated("texture")?;
        self.check_own_fields()?;
        match self.surface {
            Surface::Octant => {
                check_points("uv", &self.uv)?;
                check_count("uv", self.uv.len(), MAX_POINTS, "points")?;
                for (i, point) in self.uv.iter().enumerate() {
                    for (c, name) in point.iter().zip(["u", "v"]) {
                        if !(0.0..=1.0).contains(c) {
                            return Err(InputError::field(
                                format!("uv[{i}]"),
                                format!("{name} = {} lies outside the texture's 0 to 1", num(*c)),
                            ));
                        }
                    }
                }
                for (field, values, low, high) in [
                    ("theta_at", self.theta_at, 0.0, 360.0),
                    ("phi_at", self.phi_at, 0.0, 180.0),
                ] {
                    for value in values {
                        check_value(field, value)?;
                        if !(low..=high).contains(&value) {
                            return Err(InputError::field(
                                field,
                                format!("{} lies outside {low}° to {high}°", num(value)),
                            ));
                        }
                    }
                    if (values[0] - values[1]).abs() < 1e-9 {
                        return Err(InputError::field(
                            field,
                            "the two control angles are equal: the mapping would squeeze the \
                             texture into a line",
                        ));
                    }
                }
            }
            Surface::Cylinder => {
                for (field, value) in [("radius", self.radius), ("height", self.height)] {
                    check_value(field, value)?;
                    if value.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater)
                        || value > 1000.0
                    {
                        return Err(InputError::field(
                            field,
                            format!("{} is not between 0 and 1000", num(value)),
                        ));
                    }
                }
                check_points("points", &self.points)?;
                check_count("points", self.points.len(), MAX_POINTS, "points")?;
                for (i, &[x, y, z]) in self.points.iter().enumerate() {
                    let off = x.hypot(y) - self.radius;
                    if off.abs() > WALL_TOLERANCE * self.radius {
                        return Err(InputError::field(
                            format!("points[{i}]"),
                            format!(
                                "lies {} from the axis, not on the wall of radius {} (x² + y² \
                                 must be C_r²)",
                                num(x.hypot(y)),
                                num(self.radius)
                            ),
                        ));
                    }
                    let slack = WALL_TOLERANCE * self.height;
                    if z < -slack || z > self.height + slack {
                        return Err(InputError::field(
                            format!("points[{i}]"),
                            format!(
                                "z = {} is off the wall, which runs from z = 0 to C_h = {}",
                                num(z),
                                num(self.height)
                            ),
                        ));
                    }
                }
            }
        }
        Ok(())
    }

    /// The constants A, B, C, D of θ = A u + B, φ = C v + D (radians) from the control points.
    pub fn constants(&self) -> [f64; 4] {
        let [t0, t1] = self.theta_at.map(f64::to_radians);
        let [p0, p1] = self.phi_at.map(f64::to_radians);
        // Control points (0, 0) -> (t0, p0), (1, 0) -> (t1, p0), (0, 1) -> (t0, p1).
        let a = (t1 - t0) / (1.0 - 0.0);
        let b = t0 - a * 0.0;
        let c = (p1 - p0) / (1.0 - 0.0);
        let d = p0 - c * 0.0;
        [a, b, c, d]
    }
}

/// A texture point taken onto the sphere.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SurfacePoint {
    /// θ = A u + B, radians.
    pub theta: f64,
    /// φ = C v + D, radians.
    pub phi: f64,
    /// x = sin θ sin φ.
    pub x: f64,
    /// y = cos φ.
    pub y: f64,
    /// z = cos θ sin φ.
    pub z: f64,
}

/// The point of the unit sphere at (θ, φ).
pub fn sphere_point(theta: f64, phi: f64) -> [f64; 3] {
    [theta.sin() * phi.sin(), phi.cos(), theta.cos() * phi.sin()]
}

/// The spherical patch's point for texture point `uv`.
pub fn octant_point(input: &MappingInput, [u, v]: [f64; 2]) -> SurfacePoint {
    let [a, b, c, d] = input.constants();
    let (theta, phi) = (a * u + b, c * v + d);
    let [x, y, z] = sphere_point(theta, phi);
    SurfacePoint {
        theta,
        phi,
        x,
        y,
        z,
    }
}

/// The cylinder's texture coordinates of a point on its wall, with u' before the y < 0 rule.
pub fn cylinder_uv(radius: f64, height: f64, [x, y, z]: [f64; 3]) -> ([f64; 2], f64) {
    let v = z / height;
    let u_prime = (x / radius).clamp(-1.0, 1.0).acos() / TAU;
    let u = if y < 0.0 { 1.0 - u_prime } else { u_prime };
    ([u, v], u_prime)
}

mod steps;

pub use steps::{CylinderLine, MappingState, OctantLine, Row, Written, run};

impl AlgorithmSpec for TextureMapping {
    type Input = MappingInput;
    type Stepper = TraceStepper<MappingState>;

    const META: Meta = Meta {
        id: "texture.mapping",
        title: "Texture mapping: linear mapping functions",
        section: "8.5.1",
        chapter: crate::chapters::LIGHTING,
    };

    fn example_input() -> MappingInput {
        presets::all()[0].1.clone()
    }

    fn presets() -> Vec<(&'static str, MappingInput)> {
        presets::all()
    }

    fn listing(input: &MappingInput) -> Listing {
        match input.surface {
            Surface::Octant => OctantLine::LISTING,
            Surface::Cylinder => CylinderLine::LISTING,
        }
    }

    fn stepper(input: &MappingInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(input: &MappingInput, items: &[Written]) -> Value {
        match input.surface {
            Surface::Octant => json!({
                "points": items
                    .iter()
                    .filter_map(|item| match item {
                        Written::Point(p) => Some(json!({
                            "theta": p.theta, "phi": p.phi, "x": p.x, "y": p.y, "z": p.z
                        })),
                        Written::Uv(_) => None,
                    })
                    .collect::<Vec<_>>()
            }),
            Surface::Cylinder => json!({
                "uv": items
                    .iter()
                    .filter_map(|item| match item {
                        Written::Uv(uv) => Some(*uv),
                        Written::Point(_) => None,
                    })
                    .collect::<Vec<_>>()
            }),
        }
    }
}

/// The presets: the script's Table 8.1 (the line u = 1/4), the line v = 1/2, the octant with a
/// checkerboard, and points round a cylinder on both sides of y = 0.
pub mod presets {
    use super::{MappingInput, Texture};

    /// Every preset with its name.
    pub fn all() -> Vec<(&'static str, MappingInput)> {
        let quarters = |fixed_u: Option<f64>| {
            (0..=4)
                .map(|k| {
                    let t = f64::from(k) / 4.0;
                    fixed_u.map_or([t, 0.5], |u| [u, t])
                })
                .collect::<Vec<_>>()
        };
        let mut checker = MappingInput::octant(vec![[0.0, 0.0], [0.5, 0.5], [1.0, 1.0]]);
        checker.texture = Texture::Checker(8);
        // Round the wall at 3-4-5 angles, climbing.
        let round = [
            [1.0, 0.0],
            [0.6, 0.8],
            [0.0, 1.0],
            [-0.8, 0.6],
            [-1.0, 0.0],
            [-0.6, -0.8],
            [0.0, -1.0],
            [0.8, -0.6],
        ]
        .iter()
        .zip([0.1, 0.4, 0.7, 1.0, 1.3, 1.6, 1.9, 0.5])
        .map(|(&[x, y], z)| [x, y, z])
        .collect();
        let mut bricks = MappingInput::cylinder(1.0, 2.0, round);
        bricks.texture = Texture::Bricks(4);
        let mut lined = bricks.clone();
        lined.texture = Texture::SCRIPT;
        vec![
            (
                "Table 8.1: the line u = 1/4",
                MappingInput::octant(quarters(Some(0.25))),
            ),
            ("the line v = 1/2", MappingInput::octant(quarters(None))),
            ("the octant with a checkerboard", checker),
            ("cylinder: points round the wall", lined),
            ("cylinder with bricks", bricks),
        ]
    }
}
