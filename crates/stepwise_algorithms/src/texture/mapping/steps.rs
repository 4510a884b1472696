//! The mapping's steps: its listings, the state after each line, the pictures (the surface in
//! space drawn in the texture's colours, the texture with the points) and the recorded run.

use std::f64::consts::{FRAC_PI_2, TAU};

use glam::DVec3;
use stepwise_core::{Milestone, Orbit, Role, Scene, Shape3, StepInfo, Table, VarValue};

use super::{MappingInput, Surface, SurfacePoint, cylinder_uv, octant_point};
use crate::color::num;
use crate::texture::{Texels, Texture, angle_text, rgb_bytes};
use crate::trace::{Recorder, Snapshot, TraceStepper};
use crate::transform::space_axes;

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
    /// The texture's texels, as the run was started with (an image opened since changes no run).
    pub texels: std::sync::Arc<Texels>,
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
        let texels = &self.texels;
        let mut scene = match self.input.surface {
            Surface::Octant => self.octant_space(texels),
            Surface::Cylinder => self.cylinder_space(texels),
        };
        scene.add_panel(stepwise_core::Panel::Scene(Box::new(
            self.texture_panel(texels),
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
        texels: input.texture.texels(),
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
