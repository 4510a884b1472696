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

use std::f64::consts::{FRAC_PI_2, TAU};

use glam::DVec3;
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Choice, Editor, Field, Number};
use stepwise_core::{
    AlgorithmSpec, Edit, InputError, Listing, Meta, Milestone, Orbit, Role, Scene, Shape3,
    StepInfo, Table, VarValue,
};

use super::{TEXTURE_FIELDS, Texels, Texture, angle_text, rgb_bytes};
use crate::color::num;
use crate::trace::{Recorder, Snapshot, TraceStepper};
use crate::transform::{check_count, check_points, check_value, space_axes};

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
            let texture = self.texture;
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

stepwise_core::listing! {
    /// The lines of the octant's listing.
    pub enum OctantLine {
        /// The control points.
        Control => "control points (u, v) -> (θ, φ): (0, 0), (1, 0), (0, 1), (1, 1)",
        /// A.
        SolveA => "A = (θ(1, 0) - θ(0, 0)) / (1 - 0)       -- θ = A u + B  (8.31)",
        /// B.
        SolveB => "B = θ(0, 0) - A · 0",
        /// C.
        SolveC => "C = (φ(0, 1) - φ(0, 0)) / (1 - 0)       -- φ = C v + D",
        /// D.
        SolveD => "D = φ(0, 0) - C · 0",
        /// The fourth control point.
        Check => "check (1, 1): A + B = θ(1, 1), C + D = φ(1, 1)",
        /// The inverse functions.
        Inverse => "u = (θ - B) / A,  v = (φ - D) / C       -- the inverse (8.30)",
        /// The loop.
        ForPoint => "for each texture point (u, v):",
        /// The parameters.
        Angles => "    θ = A u + B,  φ = C v + D",
        /// The surface point.
        Surface => "    x = sin θ sin φ,  y = cos φ,  z = cos θ sin φ",
    }
}

stepwise_core::listing! {
    /// The lines of the cylinder's listing.
    pub enum CylinderLine {
        /// The loop.
        ForPoint => "for each point R_i = (x_i, y_i, z_i) on the wall:",
        /// v.
        V => "    v = z_i / C_h                       -- along the wall, 0 at the base",
        /// u'.
        UPrime => "    u' = acos(x_i / C_r) / 2π           -- 0 at +x; acos gives 0 to π",
        /// The rule for y < 0.
        Side => "    if y_i < 0: u = 1 - u'  else u = u' -- the half that acos cannot tell",
    }
}

/// One point of the run as far as computed.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The given point: (u, v) on the octant, (x, y, z) on the cylinder.
    pub given: [f64; 3],
    /// The octant's θ and φ, once computed.
    pub angles: Option<[f64; 2]>,
    /// The octant's surface point, once computed.
    pub surface: Option<[f64; 3]>,
    /// The cylinder's v, once computed.
    pub v: Option<f64>,
    /// The cylinder's u', once computed.
    pub u_prime: Option<f64>,
    /// The cylinder's u, once decided.
    pub u: Option<f64>,
}

/// The values known after a line.
#[derive(Debug, Clone, PartialEq)]
pub struct MappingState {
    /// The input.
    pub input: std::rc::Rc<MappingInput>,
    /// A, B, C, D as far as solved.
    pub constants: [Option<f64>; 4],
    /// Whether the fourth control point was checked.
    pub checked: bool,
    /// The points.
    pub rows: Vec<Row>,
    /// The point being mapped.
    pub current: Option<usize>,
}

/// What the run writes: a surface point (octant) or texture coordinates (cylinder).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Written {
    /// An octant's point.
    Point(SurfacePoint),
    /// A cylinder's (u, v).
    Uv([f64; 2]),
}

fn maybe_angle(value: Option<f64>) -> String {
    value.map_or_else(|| "?".to_owned(), angle_text)
}

fn maybe_num(value: Option<f64>) -> String {
    value.map_or_else(String::new, num)
}

impl Snapshot for MappingState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let row = self.current.and_then(|i| self.rows.get(i));
        match self.input.surface {
            Surface::Octant => {
                let [a, b, c, d] = self.constants;
                let [u, v, _] = row.map_or([f64::NAN; 3], |r| r.given);
                let angles = row.and_then(|r| r.angles);
                let surface = row.and_then(|r| r.surface);
                info.var("A", maybe_angle(a))
                    .var("B", maybe_angle(b))
                    .var("C", maybe_angle(c))
                    .var("D", maybe_angle(d))
                    .var(
                        "u",
                        if row.is_some() {
                            num(u)
                        } else {
                            "-".to_owned()
                        },
                    )
                    .var(
                        "v",
                        if row.is_some() {
                            num(v)
                        } else {
                            "-".to_owned()
                        },
                    )
                    .var("θ", maybe_angle(angles.map(|[t, _]| t)))
                    .var("φ", maybe_angle(angles.map(|[_, p]| p)))
                    .var(
                        "(x, y, z)",
                        VarValue::Text(
                            surface.map_or_else(|| "?".to_owned(), crate::color::triple),
                        ),
                    )
            }
            Surface::Cylinder => info
                .var("C_r", self.input.radius)
                .var("C_h", self.input.height)
                .var(
                    "R_i",
                    VarValue::Text(
                        row.map_or_else(|| "-".to_owned(), |r| crate::color::triple(r.given)),
                    ),
                )
                .var("v", crate::color::maybe(row.and_then(|r| r.v)))
                .var("u'", crate::color::maybe(row.and_then(|r| r.u_prime)))
                .var("u", crate::color::maybe(row.and_then(|r| r.u))),
        }
    }

    fn tables(&self) -> Vec<Table> {
        match self.input.surface {
            Surface::Octant => {
                let [t0, t1] = self.input.theta_at.map(f64::to_radians);
                let [p0, p1] = self.input.phi_at.map(f64::to_radians);
                let control = [
                    (0, 0, t0, p0),
                    (1, 0, t1, p0),
                    (0, 1, t0, p1),
                    (1, 1, t1, p1),
                ]
                .iter()
                .map(|&(u, v, t, p)| {
                    vec![u.to_string(), v.to_string(), angle_text(t), angle_text(p)]
                })
                .collect();
                let rows = self
                    .rows
                    .iter()
                    .map(|row| {
                        let [u, v, _] = row.given;
                        let [x, y, z] = row.surface.map_or([None; 3], |p| p.map(Some));
                        vec![
                            num(u),
                            num(v),
                            row.angles.map_or_else(String::new, |[t, _]| angle_text(t)),
                            row.angles.map_or_else(String::new, |[_, p]| angle_text(p)),
                            maybe_num(x),
                            maybe_num(y),
                            maybe_num(z),
                        ]
                    })
                    .collect();
                vec![
                    Table {
                        title: "control points".to_owned(),
                        columns: vec!["u", "v", "θ", "φ"],
                        rows: control,
                        highlight: None,
                    },
                    Table {
                        title: if self.input.is_table_8_1() {
                            "texture points on the surface (Table 8.1)".to_owned()
                        } else {
                            "texture points on the surface".to_owned()
                        },
                        columns: vec!["u", "v", "θ", "φ", "x", "y", "z"],
                        rows,
                        highlight: self.current,
                    },
                ]
            }
            Surface::Cylinder => {
                let rows = self
                    .rows
                    .iter()
                    .map(|row| {
                        let [x, y, z] = row.given;
                        vec![
                            num(x),
                            num(y),
                            num(z),
                            maybe_num(row.v),
                            maybe_num(row.u_prime),
                            maybe_num(row.u),
                        ]
                    })
                    .collect();
                vec![Table {
                    title: "points of the wall in texture space".to_owned(),
                    columns: vec!["x", "y", "z", "v", "u'", "u"],
                    rows,
                    highlight: self.current,
                }]
            }
        }
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        let texels = self.input.texture.texels();
        let mut scene = match self.input.surface {
            Surface::Octant => self.octant_space(&texels),
            Surface::Cylinder => self.cylinder_space(&texels),
        };
        scene.add_panel(stepwise_core::Panel::Scene(Box::new(
            self.texture_panel(&texels),
        )));
        scene
    }
}

/// Faces across and up that draw a textured surface in space.
const FACES: usize = 32;

impl MappingState {
    /// Texture coordinates of row `i`, once known.
    fn uv_of(&self, row: &Row) -> Option<[f64; 2]> {
        match self.input.surface {
            Surface::Octant => Some([row.given[0], row.given[1]]),
            Surface::Cylinder => Some([row.u?, row.v?]),
        }
    }

    /// The texture with the points' (u, v) marked, the current one in its own colour.
    fn texture_panel(&self, texels: &Texels) -> Scene {
        let mut scene = texels.panel("texture space (u across, v up)");
        let mut path = Vec::new();
        for (i, row) in self.rows.iter().enumerate() {
            let Some([u, v]) = self.uv_of(row) else {
                continue;
            };
            let at = texels.world(u, v);
            path.push(at);
            let role = if self.current == Some(i) {
                Role::Current
            } else {
                Role::Chosen
            };
            scene.point(at, format!("P{}", i + 1), role);
        }
        if path.len() > 1 {
            scene.push(stepwise_core::Shape::Polyline {
                points: path,
                role: Role::Chosen,
                dashed: true,
            });
        }
        scene
    }

    /// The spherical patch in space, textured, with the points mapped so far.
    fn octant_space(&self, texels: &Texels) -> Scene {
        let input = &self.input;
        let mut scene = Scene::new_space(Orbit {
            yaw: 0.5,
            pitch: 0.45,
        })
        .titled("the surface in space");
        space_axes(&mut scene, DVec3::ZERO, DVec3::ONE);
        let at = |u: f64, v: f64| DVec3::from(octant_point(input, [u, v]).xyz());
        textured_faces(&mut scene, texels, at);
        if matches!(input.texture, Texture::Lines(_)) {
            // The texture's lines on the surface, sharper than the faces' means.
            for k in 0..=4 {
                let s = f64::from(k) / 4.0;
                iso_line(&mut scene, |t| at(s, t));
                iso_line(&mut scene, |t| at(t, s));
            }
        }
        for (i, row) in self.rows.iter().enumerate() {
            if let Some(p) = row.surface {
                let role = if self.current == Some(i) {
                    Role::Current
                } else {
                    Role::Chosen
                };
                // Just off the surface, so that the faces drawn over it do not hide the point.
                scene.point3(DVec3::from(p) * 1.02, format!("P{}", i + 1), role);
            }
        }
        scene
    }

    /// The cylinder in space, textured, with the given points on its wall.
    fn cylinder_space(&self, texels: &Texels) -> Scene {
        let (r, h) = (self.input.radius, self.input.height);
        let mut scene = Scene::new_space(Orbit {
            yaw: 0.6,
            pitch: 0.5,
        })
        .titled("the cylinder in space (its axis is z)");
        space_axes(&mut scene, DVec3::new(-r, -r, 0.0), DVec3::new(r, r, h));
        // u runs round from +x through +y (y > 0 for u < 1/2), v up the wall.
        let at = |u: f64, v: f64| {
            let angle = u * TAU;
            DVec3::new(r * angle.cos(), r * angle.sin(), v * h)
        };
        textured_faces(&mut scene, texels, at);
        if matches!(self.input.texture, Texture::Lines(_)) {
            for k in 0..=4 {
                let s = f64::from(k) / 4.0;
                iso_line(&mut scene, |t| at(s, t));
                iso_line(&mut scene, |t| at(t, s));
            }
        }
        // The seam u = 0 along +x and the direction u grows in.
        scene.segment3(
            DVec3::new(r, 0.0, 0.0),
            DVec3::new(r, 0.0, h),
            Role::Guide,
            false,
        );
        for (i, row) in self.rows.iter().enumerate() {
            let role = if self.current == Some(i) {
                Role::Current
            } else if row.u.is_some() {
                Role::Chosen
            } else {
                Role::Candidate
            };
            let [x, y, z] = row.given;
            scene.point3(
                DVec3::new(x * 1.02, y * 1.02, z),
                format!("R{}", i + 1),
                role,
            );
        }
        scene
    }
}

impl SurfacePoint {
    /// (x, y, z).
    pub const fn xyz(self) -> [f64; 3] {
        [self.x, self.y, self.z]
    }
}

/// The surface `at(u, v)` as [`FACES`] x [`FACES`] opaque faces, each the mean of the texels under
/// it (a face's centre alone would miss one-texel lines and alias a fine checkerboard).
fn textured_faces(scene: &mut Scene, texels: &Texels, at: impl Fn(f64, f64) -> DVec3) {
    let step = 1.0 / FACES as f64;
    for j in 0..FACES {
        for i in 0..FACES {
            let (u, v) = (i as f64 * step, j as f64 * step);
            let colour = texels.weighted(&texels.area_taps([u, u + step], [v, v + step]));
            scene.push3(Shape3::Polygon {
                points: vec![
                    at(u, v),
                    at(u + step, v),
                    at(u + step, v + step),
                    at(u, v + step),
                ],
                role: Role::Rgb(rgb_bytes(colour)),
            });
        }
    }
}

/// A curve of the surface, `at(t)` for t from 0 to 1, as segments.
fn iso_line(scene: &mut Scene, at: impl Fn(f64) -> DVec3) {
    const PIECES: usize = 24;
    let mut last = at(0.0);
    for k in 1..=PIECES {
        let next = at(k as f64 / PIECES as f64);
        scene.segment3(last, next, Role::Ideal, false);
        last = next;
    }
}

/// Records the mapping line by line.
#[allow(
    clippy::too_many_lines,
    reason = "the listing's lines in order, each with its narration"
)]
pub fn run(input: &MappingInput) -> TraceStepper<MappingState> {
    let given: Vec<[f64; 3]> = match input.surface {
        Surface::Octant => input.uv.iter().map(|[u, v]| [*u, *v, 0.0]).collect(),
        Surface::Cylinder => input.points.clone(),
    };
    let mut st = MappingState {
        input: std::rc::Rc::new(input.clone()),
        constants: [None; 4],
        checked: false,
        rows: given
            .iter()
            .map(|&given| Row {
                given,
                angles: None,
                surface: None,
                v: None,
                u_prime: None,
                u: None,
            })
            .collect(),
        current: None,
    };
    match input.surface {
        Surface::Octant => record_octant(input, st),
        Surface::Cylinder => {
            let mut rec = Recorder::new(
                format!(
                    "A cylinder of radius C_r = {} and height C_h = {} about the z axis. The \
                     texture is wrapped round its wall: u goes once round from the +x axis, v \
                     up from the base. Each point of the wall gets its (u, v).",
                    num(input.radius),
                    num(input.height)
                ),
                &st,
            );
            for i in 0..st.rows.len() {
                let [x, y, z] = st.rows[i].given;
                st.current = Some(i);
                rec.line(
                    CylinderLine::ForPoint,
                    format!("R{} = {}.", i + 1, crate::color::triple([x, y, z])),
                    &st,
                );
                let ([u, v], u_prime) = cylinder_uv(input.radius, input.height, [x, y, z]);
                st.rows[i].v = Some(v);
                rec.line(
                    CylinderLine::V,
                    format!(
                        "v = z / C_h = {} / {} = {}.",
                        num(z),
                        num(input.height),
                        num(v)
                    ),
                    &st,
                );
                st.rows[i].u_prime = Some(u_prime);
                rec.line(
                    CylinderLine::UPrime,
                    format!(
                        "u' = acos({} / {}) / 2π = {} / 2π = {}: the angle from +x, but acos \
                         cannot tell y > 0 from y < 0, so u' only reaches 1/2.",
                        num(x),
                        num(input.radius),
                        angle_text((x / input.radius).clamp(-1.0, 1.0).acos()),
                        num(u_prime)
                    ),
                    &st,
                );
                st.rows[i].u = Some(u);
                let rule = if y < 0.0 {
                    format!(
                        "y = {} < 0: the point is on the far half, u = 1 - u' = {}.",
                        num(y),
                        num(u)
                    )
                } else {
                    format!("y = {} ≥ 0: u = u' = {}.", num(y), num(u))
                };
                rec.write(
                    CylinderLine::Side,
                    Milestone::Write,
                    format!("{rule} R{} has (u, v) = ({}, {}).", i + 1, num(u), num(v)),
                    &st,
                    vec![Written::Uv([u, v])],
                );
            }
            rec.finish()
        }
    }
}

/// The octant's record: the constants, then each point.
#[allow(
    clippy::too_many_lines,
    reason = "the listing's lines in order, each with its narration"
)]
fn record_octant(input: &MappingInput, mut st: MappingState) -> TraceStepper<MappingState> {
    let [t0, t1] = input.theta_at.map(f64::to_radians);
    let [p0, p1] = input.phi_at.map(f64::to_radians);
    let mut rec = Recorder::new(
        format!(
            "The patch of the unit sphere x = sin θ sin φ, y = cos φ, z = cos θ sin φ between θ = \
             {} and {} and φ = {} and {} gets {}. A linear mapping θ = A u + B, φ = C v + D takes \
             the texture's corners to the patch's; its constants come from the control points.",
            angle_text(t0),
            angle_text(t1),
            angle_text(p0),
            angle_text(p1),
            input.texture.describe()
        ),
        &st,
    );
    rec.line(
        OctantLine::Control,
        format!(
            "Control points: (0, 0) -> (θ, φ) = ({}, {}), (1, 0) -> ({}, {}), (0, 1) -> ({}, {}), \
             (1, 1) -> ({}, {}).",
            angle_text(t0),
            angle_text(p0),
            angle_text(t1),
            angle_text(p0),
            angle_text(t0),
            angle_text(p1),
            angle_text(t1),
            angle_text(p1)
        ),
        &st,
    );
    let [a, b, c, d] = input.constants();
    st.constants[0] = Some(a);
    rec.line(
        OctantLine::SolveA,
        format!(
            "A = ({} - {}) / 1 = {}: θ changes by A across the texture.",
            angle_text(t1),
            angle_text(t0),
            angle_text(a)
        ),
        &st,
    );
    st.constants[1] = Some(b);
    rec.line(OctantLine::SolveB, format!("B = {}.", angle_text(b)), &st);
    st.constants[2] = Some(c);
    let direction = if c < 0.0 {
        " C < 0: going up the texture goes up the sphere, towards the pole, where φ shrinks."
    } else {
        ""
    };
    rec.line(
        OctantLine::SolveC,
        format!(
            "C = ({} - {}) / 1 = {}.{direction}",
            angle_text(p1),
            angle_text(p0),
            angle_text(c)
        ),
        &st,
    );
    st.constants[3] = Some(d);
    rec.line(OctantLine::SolveD, format!("D = {}.", angle_text(d)), &st);
    st.checked = true;
    rec.line(
        OctantLine::Check,
        format!(
            "The fourth control point agrees: A + B = {} = θ(1, 1) and C + D = {} = φ(1, 1). Two \
             constants per coordinate fit any rectangle of control points.",
            angle_text(a + b),
            angle_text(c + d)
        ),
        &st,
    );
    rec.line(
        OctantLine::Inverse,
        format!(
            "Inverted: u = (θ - {}) / {}, v = (φ - {}) / {}, which takes a point of the surface \
             back to the texture (the inverse mapping of 8.5.3 uses it).",
            angle_text(b),
            angle_text(a),
            angle_text(d),
            angle_text(c)
        ),
        &st,
    );
    for i in 0..st.rows.len() {
        let [u, v, _] = st.rows[i].given;
        st.current = Some(i);
        rec.line(
            OctantLine::ForPoint,
            format!("P{}: (u, v) = ({}, {}).", i + 1, num(u), num(v)),
            &st,
        );
        let point = octant_point(input, [u, v]);
        st.rows[i].angles = Some([point.theta, point.phi]);
        rec.line(
            OctantLine::Angles,
            format!(
                "θ = {} · {} + {} = {}, φ = {} · {} + {} = {}.",
                angle_text(a),
                num(u),
                angle_text(b),
                angle_text(point.theta),
                angle_text(c),
                num(v),
                angle_text(d),
                angle_text(point.phi)
            ),
            &st,
        );
        st.rows[i].surface = Some(point.xyz());
        let equator = if (point.phi - FRAC_PI_2).abs() < 1e-12 {
            " φ = π/2 is the equator: y = 0."
        } else if (point.phi - input.phi_at[1].to_radians()).abs() < 1e-12 {
            " v = 1 is the patch's top edge."
        } else {
            ""
        };
        rec.write(
            OctantLine::Surface,
            Milestone::Write,
            format!(
                "x = sin({}) sin({}) = {}, y = cos({}) = {}, z = cos({}) sin({}) = {}.{equator}",
                angle_text(point.theta),
                angle_text(point.phi),
                num(point.x),
                angle_text(point.phi),
                num(point.y),
                angle_text(point.theta),
                angle_text(point.phi),
                num(point.z)
            ),
            &st,
            vec![Written::Point(point)],
        );
    }
    rec.finish()
}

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
