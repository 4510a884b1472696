//! A ray-traced scene: a pinhole camera, point lights (the lights of chapter 8's model), and
//! objects with Phong materials plus transmission. One scene serves `ray.cast` and `ray.trace`,
//! which read it from the same JSON, edit it with the same fields and light it with the same
//! function.
//!
//! The local model is (10.2): the ambient term and, per light, the diffuse and the halfway-vector
//! specular term of [`crate::light::model::evaluate`], each multiplied by the shadow ray's S_i
//! (1 when the light is visible, 0 when an object is in the way). The recursive part adds k_s
//! times the reflected and k_t times the transmitted intensity (see `tree.rs`).

use serde::{Deserialize, Serialize};
use stepwise_core::InputError;
use stepwise_core::edit::{Editor, Field, Lines, Number, Place, real_text};

use super::geometry::{Hit, Shape};
use crate::color::num;
use crate::light::model::{
    self, COLOUR, Lighting, MAX_EXPONENT, Material, PointLight, SCENE_LIGHTS, Specular, check_unit,
};
use crate::transform::check_components;
use crate::transform::ops::{Words, parse_lines};
use crate::transform::vector::{add, cross, length, normalized, scale, sub};

/// The most objects a scene may have.
pub const MAX_OBJECTS: usize = 8;

/// The smallest distance a secondary ray counts a surface at: it starts on a surface and must not
/// find that surface again through rounding.
pub const T_MIN: f64 = 1e-6;

/// The largest refractive index accepted (diamond is 2.42).
pub const MAX_ETA: f64 = 5.0;

/// The smallest sphere radius, triangle side and checker square accepted.
pub const MIN_SIZE: f64 = 1e-3;

/// A pinhole camera looking from `eye` towards `look_at`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Camera {
    /// The centre of projection.
    pub eye: [f64; 3],
    /// The point seen in the middle of the image.
    pub look_at: [f64; 3],
    /// Which way is up (any vector not along the view direction).
    pub up: [f64; 3],
    /// The vertical field of view in degrees.
    pub fov: f64,
}

/// A checkerboard on a surface: `color` on every other cube of side `size` (the cubes of a grid
/// over space, so a plane shows squares).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Checker {
    /// The second colour (the first is O_d).
    pub color: [f64; 3],
    /// The side of a square.
    pub size: f64,
}

/// A surface's material: the Phong coefficients of chapter 8, k_s also weighting the reflected
/// ray as in (10.2), and transmission k_t with the refractive index η of the object's inside.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Surface {
    /// Ambient coefficient k_a.
    pub ka: f64,
    /// Diffuse coefficient k_d.
    pub kd: f64,
    /// Specular coefficient k_s: the highlight and the reflected ray's weight.
    pub ks: f64,
    /// Specular exponent n.
    pub n: f64,
    /// Diffuse colour O_d.
    pub od: [f64; 3],
    /// Specular colour O_s.
    pub os: [f64; 3],
    /// Transmission coefficient k_t: the transmitted ray's weight.
    pub kt: f64,
    /// Refractive index of the inside (solids; a sheet lets rays pass straight).
    pub eta: f64,
    /// A checkerboard, if any.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub checker: Option<Checker>,
}

impl Default for Surface {
    fn default() -> Self {
        Self {
            ka: 0.2,
            kd: 0.7,
            ks: 0.2,
            n: 20.0,
            od: [0.8, 0.8, 0.8],
            os: [1.0, 1.0, 1.0],
            kt: 0.0,
            eta: 1.0,
            checker: None,
        }
    }
}

/// One object of the scene.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Object {
    /// Its shape.
    pub shape: Shape,
    /// Its material (defaults for what is left out).
    #[serde(default)]
    pub material: Surface,
}

/// The objects, written one per line in the editor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(transparent)]
pub struct Objects(pub Vec<Object>);

/// A scene to ray trace.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct World {
    /// The camera.
    pub camera: Camera,
    /// The ambient light I_a.
    pub ambient: [f64; 3],
    /// The colour of a ray that leaves the scene.
    pub background: [f64; 3],
    /// One to four point lights.
    pub lights: Vec<PointLight>,
    /// One to [`MAX_OBJECTS`] objects; object i is `objects[i]` (numbered from 0 in the JSON and
    /// from 1 in the narration, as "object 1").
    pub objects: Objects,
}

fn words_text(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| real_text(*v))
        .collect::<Vec<_>>()
        .join(" ")
}

impl std::fmt::Display for Object {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let numbers: Vec<f64> = match self.shape {
            Shape::Sphere { center, radius } => [center.as_slice(), &[radius]].concat(),
            Shape::Plane { point, normal } => [point, normal].concat(),
            Shape::Box { min, max } => [min, max].concat(),
            Shape::Triangle { a, b, c } => [a, b, c].concat(),
        };
        write!(f, "{} {}", self.shape.name(), words_text(&numbers))?;
        let m = &self.material;
        let d = Surface::default();
        for (key, value, default) in [
            ("ka", m.ka, d.ka),
            ("kd", m.kd, d.kd),
            ("ks", m.ks, d.ks),
            ("n", m.n, d.n),
            ("kt", m.kt, d.kt),
            ("eta", m.eta, d.eta),
        ] {
            if value != default {
                write!(f, " {key} {}", real_text(value))?;
            }
        }
        if m.od != d.od {
            write!(f, " od {}", words_text(&m.od))?;
        }
        if m.os != d.os {
            write!(f, " os {}", words_text(&m.os))?;
        }
        if let Some(checker) = m.checker {
            write!(
                f,
                " checker {} {}",
                words_text(&checker.color),
                real_text(checker.size)
            )?;
        }
        Ok(())
    }
}

const OBJECT_SYNTAX: &str = "sphere cx cy cz r | plane px py pz nx ny nz | box x0 y0 z0 x1 y1 z1 \
     | triangle ax ay az bx by bz cx cy cz, then any of: ka kd ks n kt eta v, od r g b, os r g b, \
     checker r g b size";

impl std::str::FromStr for Object {
    type Err = String;

    fn from_str(line: &str) -> Result<Self, String> {
        let mut words = Words::new(line);
        let shape = match words.word() {
            Some("sphere") => {
                let [x, y, z, radius] = words.numbers("the centre cx cy cz and the radius r")?;
                Shape::Sphere {
                    center: [x, y, z],
                    radius,
                }
            }
            Some("plane") => {
                let [px, py, pz, nx, ny, nz] =
                    words.numbers("a point px py pz and the normal nx ny nz")?;
                Shape::Plane {
                    point: [px, py, pz],
                    normal: [nx, ny, nz],
                }
            }
            Some("box") => {
                let [x0, y0, z0, x1, y1, z1] =
                    words.numbers("the corners x0 y0 z0 and x1 y1 z1")?;
                Shape::Box {
                    min: [x0, y0, z0],
                    max: [x1, y1, z1],
                }
            }
            Some("triangle") => {
                let [ax, ay, az, bx, by, bz, cx, cy, cz] =
                    words.numbers("the corners a, b and c, three numbers each")?;
                Shape::Triangle {
                    a: [ax, ay, az],
                    b: [bx, by, bz],
                    c: [cx, cy, cz],
                }
            }
            Some(other) => {
                return Err(format!(
                    "`{}`: `{other}` is no shape; give sphere, plane, box or triangle",
                    words.short()
                ));
            }
            None => return Err("an empty line".to_owned()),
        };
        let mut material = Surface::default();
        while let Some(key) = words.word() {
            match key {
                "ka" | "kd" | "ks" | "n" | "kt" | "eta" => {
                    let [value] = words.numbers(&format!("a number after {key}"))?;
                    *match key {
                        "ka" => &mut material.ka,
                        "kd" => &mut material.kd,
                        "ks" => &mut material.ks,
                        "n" => &mut material.n,
                        "kt" => &mut material.kt,
                        _ => &mut material.eta,
                    } = value;
                }
                "od" => material.od = words.numbers("three numbers r g b after od")?,
                "os" => material.os = words.numbers("three numbers r g b after os")?,
                "checker" => {
                    let [r, g, b, size] =
                        words.numbers("the second colour r g b and the square's size")?;
                    material.checker = Some(Checker {
                        color: [r, g, b],
                        size,
                    });
                }
                other => {
                    return Err(format!(
                        "`{}`: unexpected `{other}`; the material's keys are ka kd ks n kt eta \
                         od os checker",
                        words.short()
                    ));
                }
            }
        }
        words.end()?;
        Ok(Self { shape, material })
    }
}

impl Lines for Objects {
    fn syntax(&self) -> &'static str {
        OBJECT_SYNTAX
    }

    fn lines(&self) -> Vec<String> {
        self.0.iter().map(ToString::to_string).collect()
    }

    fn set_lines(&mut self, lines: &[&str]) -> Result<(), String> {
        self.0 = parse_lines(lines)?;
        Ok(())
    }
}

/// Positions in the fields.
const POSITION: Number = Number::range(-100.0, 100.0).snap(0.1);
/// The field of view.
const FOV: Number = Number::range(5.0, 150.0).snap(1.0).slider();

/// A handle on the plan (x across, z down the page).
const ON_PLAN: Place = Place::Plan { x: 0, z: 2 };

/// A point field's JSON path, label and link key.
type PointField = (&'static str, &'static str, &'static str);

/// The fields of one object's points that get drag handles on the plan: a sphere's centre, a
/// plane's point, a triangle's corners.
struct ObjectPoints {
    center: PointField,
    point: PointField,
    corners: [PointField; 3],
}

/// The point fields of objects 1 to [`MAX_OBJECTS`] (static names, as fields need them).
const OBJECT_POINTS: [ObjectPoints; MAX_OBJECTS] = [
    ObjectPoints {
        center: ("scene.objects[0].shape.center", "object 1 centre", "c1"),
        point: ("scene.objects[0].shape.point", "object 1 point", "p1"),
        corners: [
            ("scene.objects[0].shape.a", "object 1 corner a", "ta1"),
            ("scene.objects[0].shape.b", "object 1 corner b", "tb1"),
            ("scene.objects[0].shape.c", "object 1 corner c", "tc1"),
        ],
    },
    ObjectPoints {
        center: ("scene.objects[1].shape.center", "object 2 centre", "c2"),
        point: ("scene.objects[1].shape.point", "object 2 point", "p2"),
        corners: [
            ("scene.objects[1].shape.a", "object 2 corner a", "ta2"),
            ("scene.objects[1].shape.b", "object 2 corner b", "tb2"),
            ("scene.objects[1].shape.c", "object 2 corner c", "tc2"),
        ],
    },
    ObjectPoints {
        center: ("scene.objects[2].shape.center", "object 3 centre", "c3"),
        point: ("scene.objects[2].shape.point", "object 3 point", "p3"),
        corners: [
            ("scene.objects[2].shape.a", "object 3 corner a", "ta3"),
            ("scene.objects[2].shape.b", "object 3 corner b", "tb3"),
            ("scene.objects[2].shape.c", "object 3 corner c", "tc3"),
        ],
    },
    ObjectPoints {
        center: ("scene.objects[3].shape.center", "object 4 centre", "c4"),
        point: ("scene.objects[3].shape.point", "object 4 point", "p4"),
        corners: [
            ("scene.objects[3].shape.a", "object 4 corner a", "ta4"),
            ("scene.objects[3].shape.b", "object 4 corner b", "tb4"),
            ("scene.objects[3].shape.c", "object 4 corner c", "tc4"),
        ],
    },
    ObjectPoints {
        center: ("scene.objects[4].shape.center", "object 5 centre", "c5"),
        point: ("scene.objects[4].shape.point", "object 5 point", "p5"),
        corners: [
            ("scene.objects[4].shape.a", "object 5 corner a", "ta5"),
            ("scene.objects[4].shape.b", "object 5 corner b", "tb5"),
            ("scene.objects[4].shape.c", "object 5 corner c", "tc5"),
        ],
    },
    ObjectPoints {
        center: ("scene.objects[5].shape.center", "object 6 centre", "c6"),
        point: ("scene.objects[5].shape.point", "object 6 point", "p6"),
        corners: [
            ("scene.objects[5].shape.a", "object 6 corner a", "ta6"),
            ("scene.objects[5].shape.b", "object 6 corner b", "tb6"),
            ("scene.objects[5].shape.c", "object 6 corner c", "tc6"),
        ],
    },
    ObjectPoints {
        center: ("scene.objects[6].shape.center", "object 7 centre", "c7"),
        point: ("scene.objects[6].shape.point", "object 7 point", "p7"),
        corners: [
            ("scene.objects[6].shape.a", "object 7 corner a", "ta7"),
            ("scene.objects[6].shape.b", "object 7 corner b", "tb7"),
            ("scene.objects[6].shape.c", "object 7 corner c", "tc7"),
        ],
    },
    ObjectPoints {
        center: ("scene.objects[7].shape.center", "object 8 centre", "c8"),
        point: ("scene.objects[7].shape.point", "object 8 point", "p8"),
        corners: [
            ("scene.objects[7].shape.a", "object 8 corner a", "ta8"),
            ("scene.objects[7].shape.b", "object 8 corner b", "tb8"),
            ("scene.objects[7].shape.c", "object 8 corner c", "tc8"),
        ],
    },
];

/// Edits the scene under `scene.`: the camera, the ambient and background colours, the lights and
/// the objects (one per line). With `plan`, the eye, the point looked at, the lights and the
/// objects' points (a sphere's centre, a plane's point, a triangle's corners) get
/// drag handles on that panel (the plan of the scene seen from above).
pub fn edit_world(e: &mut dyn Editor, world: &mut World, plan: Option<usize>) {
    let placed = |field: Field| match plan {
        Some(panel) => field.placed(ON_PLAN).in_panel(panel),
        None => field,
    };
    let camera = &mut world.camera;
    e.reals(
        &placed(Field::new("scene.camera.eye", "camera eye").key("eye")),
        &mut camera.eye,
        &POSITION,
    );
    e.reals(
        &placed(Field::new("scene.camera.look_at", "looking at").key("at")),
        &mut camera.look_at,
        &POSITION,
    );
    e.reals(
        &Field::new("scene.camera.up", "up").key("up"),
        &mut camera.up,
        &POSITION,
    );
    e.real(
        &Field::new("scene.camera.fov", "field of view (degrees)").key("fov"),
        &mut camera.fov,
        &FOV,
    );
    e.reals(
        &Field::new("scene.ambient", "ambient light I_a")
            .key("ia")
            .colour(),
        &mut world.ambient,
        &COLOUR,
    );
    e.reals(
        &Field::new("scene.background", "background")
            .key("bg")
            .colour(),
        &mut world.background,
        &COLOUR,
    );
    model::edit_lights(e, &SCENE_LIGHTS, &mut world.lights, |_| {
        plan.map(|panel| (ON_PLAN, panel))
    });
    e.lines(
        &Field::new("scene.objects", "objects, one per line").key("obj"),
        &mut world.objects,
    );
    if plan.is_some() {
        for (object, fields) in world.objects.0.iter_mut().zip(&OBJECT_POINTS) {
            let point = |e: &mut dyn Editor, (name, label, key): PointField, at: &mut [f64; 3]| {
                e.reals(&placed(Field::new(name, label).key(key)), at, &POSITION);
            };
            match &mut object.shape {
                Shape::Sphere { center, .. } => point(e, fields.center, center),
                // Only an upright plane is a line on the plan; moving a floor's point across the
                // plan would change nothing.
                Shape::Plane { point: at, normal } if upright(*normal) => {
                    point(e, fields.point, at);
                }
                // A floor's point moved across the plan would change nothing, and a box's corners
                // are not dragged: one dragged past the other would leave an empty box, which the
                // app and the CLI both refuse.
                Shape::Plane { .. } | Shape::Box { .. } => {}
                Shape::Triangle { a, b, c } => {
                    for (field, at) in fields.corners.into_iter().zip([a, b, c]) {
                        point(e, field, at);
                    }
                }
            }
        }
    }
}

/// Whether a plane with this normal stands upright, so that the plan seen from above shows it as
/// a line (a floor or a ceiling covers the whole plan).
pub(crate) fn upright(normal: [f64; 3]) -> bool {
    normal[0].hypot(normal[2]) >= 1e-6 * length(normal)
}

fn check_positive(field: &str, value: f64, what: &str) -> Result<(), InputError> {
    if !value.is_finite() {
        return Err(InputError::field(field, "must be a finite number"));
    }
    if value < MIN_SIZE {
        return Err(InputError::field(
            field,
            format!(
                "{} is too small: {what} needs at least {MIN_SIZE}",
                num(value)
            ),
        ));
    }
    if value > 1000.0 {
        return Err(InputError::field(
            field,
            format!("{} is larger than the allowed maximum 1000", num(value)),
        ));
    }
    Ok(())
}

impl Surface {
    /// Checks the coefficients, naming `field.ka`, ...
    fn validated(&self, field: &str) -> Result<(), InputError> {
        for (key, value) in [
            ("ka", self.ka),
            ("kd", self.kd),
            ("ks", self.ks),
            ("kt", self.kt),
        ] {
            check_unit(&format!("{field}.{key}"), &[value]).map_err(|_| {
                InputError::field(
                    format!("{field}.{key}"),
                    format!("{} is outside 0..=1", num(value)),
                )
            })?;
        }
        if !self.n.is_finite() || !(0.0..=MAX_EXPONENT).contains(&self.n) {
            return Err(InputError::field(
                format!("{field}.n"),
                format!("{} is outside 0..={MAX_EXPONENT}", num(self.n)),
            ));
        }
        if !self.eta.is_finite() || !(0.1..=MAX_ETA).contains(&self.eta) {
            return Err(InputError::field(
                format!("{field}.eta"),
                format!(
                    "{} is outside 0.1..={MAX_ETA} (air 1, water 1.33, glass 1.5)",
                    num(self.eta)
                ),
            ));
        }
        check_unit(&format!("{field}.od"), &self.od)?;
        check_unit(&format!("{field}.os"), &self.os)?;
        if let Some(checker) = &self.checker {
            check_unit(&format!("{field}.checker.color"), &checker.color)?;
            check_positive(&format!("{field}.checker.size"), checker.size, "a square")?;
        }
        Ok(())
    }
}

impl Shape {
    /// Checks the shape's numbers, naming `field.center`, ...
    fn validated(&self, field: &str) -> Result<(), InputError> {
        match *self {
            Self::Sphere { center, radius } => {
                check_components(&format!("{field}.center"), &center)?;
                check_positive(&format!("{field}.radius"), radius, "a sphere")
            }
            Self::Plane { point, normal } => {
                check_components(&format!("{field}.point"), &point)?;
                check_components(&format!("{field}.normal"), &normal)?;
                if length(normal) < 1e-9 {
                    return Err(InputError::field(
                        format!("{field}.normal"),
                        "is zero: a plane needs a normal",
                    ));
                }
                Ok(())
            }
            Self::Box { min, max } => {
                check_components(&format!("{field}.min"), &min)?;
                check_components(&format!("{field}.max"), &max)?;
                for axis in 0..3 {
                    if max[axis] - min[axis] < MIN_SIZE {
                        return Err(InputError::field(
                            format!("{field}.max[{axis}]"),
                            format!(
                                "{} is not above min[{axis}] = {} by {MIN_SIZE}: the box is empty",
                                num(max[axis]),
                                num(min[axis])
                            ),
                        ));
                    }
                }
                Ok(())
            }
            Self::Triangle { a, b, c } => {
                check_components(&format!("{field}.a"), &a)?;
                check_components(&format!("{field}.b"), &b)?;
                check_components(&format!("{field}.c"), &c)?;
                let twice_area = length(cross(sub(b, a), sub(c, a)));
                if twice_area < MIN_SIZE * MIN_SIZE {
                    return Err(InputError::field(
                        format!("{field}.c"),
                        "lies on the line through a and b: the triangle has no area",
                    ));
                }
                Ok(())
            }
        }
    }
}

impl World {
    /// Checks the whole scene, naming fields under `scene.`.
    pub fn validated(&self) -> Result<(), InputError> {
        let camera = &self.camera;
        check_components("scene.camera.eye", &camera.eye)?;
        check_components("scene.camera.look_at", &camera.look_at)?;
        check_components("scene.camera.up", &camera.up)?;
        let Some(forward) = normalized(sub(camera.look_at, camera.eye)) else {
            return Err(InputError::field(
                "scene.camera.look_at",
                "equals the eye: the camera needs a direction to look in",
            ));
        };
        let up_length = length(camera.up);
        if up_length < 1e-9 || length(cross(forward, camera.up)) < 1e-6 * up_length {
            return Err(InputError::field(
                "scene.camera.up",
                "is zero or along the view direction: it cannot say which way is up",
            ));
        }
        if !camera.fov.is_finite() || !(FOV.min..=FOV.max).contains(&camera.fov) {
            return Err(InputError::field(
                "scene.camera.fov",
                format!(
                    "{} is outside {}..={} degrees",
                    num(camera.fov),
                    FOV.min,
                    FOV.max
                ),
            ));
        }
        check_unit("scene.ambient", &self.ambient)?;
        check_unit("scene.background", &self.background)?;
        if self.lights.is_empty() || self.lights.len() > model::MAX_LIGHTS {
            return Err(InputError::field(
                "scene.lights",
                format!(
                    "{} lights: give 1 to {}",
                    self.lights.len(),
                    model::MAX_LIGHTS
                ),
            ));
        }
        for (index, light) in self.lights.iter().enumerate() {
            light.validated(&format!("scene.lights[{index}]"))?;
        }
        let objects = &self.objects.0;
        if objects.is_empty() || objects.len() > MAX_OBJECTS {
            return Err(InputError::field(
                "scene.objects",
                format!("{} objects: give 1 to {MAX_OBJECTS}", objects.len()),
            ));
        }
        for (index, object) in objects.iter().enumerate() {
            // The editor numbers objects from 1, one per line: the message says which line.
            let which = |error: InputError| match error {
                InputError::Field { field, problem } => InputError::field(
                    field,
                    format!(
                        "object {} (line {} of the objects): {problem}",
                        index + 1,
                        index + 1
                    ),
                ),
                other => other,
            };
            object
                .shape
                .validated(&format!("scene.objects[{index}].shape"))
                .map_err(which)?;
            object
                .material
                .validated(&format!("scene.objects[{index}].material"))
                .map_err(which)?;
        }
        Ok(())
    }

    /// The camera's unit axes: forward (towards the point looked at), right and up (in the plane
    /// of forward and the given up).
    pub fn basis(&self) -> [[f64; 3]; 3] {
        let camera = &self.camera;
        let forward = normalized(sub(camera.look_at, camera.eye)).unwrap_or([0.0, 0.0, -1.0]);
        let right = normalized(cross(forward, camera.up)).unwrap_or([1.0, 0.0, 0.0]);
        [forward, right, cross(right, forward)]
    }

    /// The unit direction of the primary ray through the centre of pixel (x, y) of a
    /// `width` x `height` image, y counted upwards from the bottom row.
    pub fn primary(&self, width: u32, height: u32, x: u32, y: u32) -> [f64; 3] {
        self.primary_at(width, height, f64::from(x), f64::from(y))
    }

    /// The unit direction of the primary ray through image point `(x, y)` of a `width` x
    /// `height` image (pixel (i, j) centred on (i, j), y upwards): any point of a pixel, for
    /// supersampling.
    pub fn primary_at(&self, width: u32, height: u32, x: f64, y: f64) -> [f64; 3] {
        let camera = &self.camera;
        let [forward, right, up] = self.basis();
        let half_height = (camera.fov.to_radians() / 2.0).tan();
        let half_width = half_height * f64::from(width) / f64::from(height.max(1));
        let sx = ((x + 0.5) / f64::from(width.max(1)) * 2.0 - 1.0) * half_width;
        let sy = ((y + 0.5) / f64::from(height.max(1)) * 2.0 - 1.0) * half_height;
        normalized(add(add(forward, scale(sx, right)), scale(sy, up))).unwrap_or(forward)
    }

    /// The nearest object met by the ray beyond [`T_MIN`], with its hit.
    pub fn nearest(&self, origin: [f64; 3], direction: [f64; 3]) -> Option<(usize, Hit)> {
        closest(
            self.objects
                .0
                .iter()
                .map(|object| object.shape.intersect(origin, direction, T_MIN)),
        )
    }

    /// The shadow ray from `point` to light `light`: the first object in the way (index and
    /// distance), or `None` when the light is visible (S_i = 1).
    pub fn blocker(&self, point: [f64; 3], light: usize) -> Option<(usize, f64)> {
        let to_light = sub(self.lights.get(light)?.position, point);
        let distance = length(to_light);
        let direction = normalized(to_light)?;
        self.nearest(point, direction)
            .filter(|(_, hit)| hit.t < distance)
            .map(|(index, hit)| (index, hit.t))
    }

    /// The material of object `index` at `point` as the lighting model takes it: O_d is the
    /// checker's colour on every other square.
    pub fn material_at(&self, index: usize, point: [f64; 3]) -> Material {
        let surface = self
            .objects
            .0
            .get(index)
            .map(|o| o.material)
            .unwrap_or_default();
        let mut od = surface.od;
        if let Some(checker) = surface.checker {
            // The small offset keeps a plane at a square's border (y = 0) on one side of it.
            let parity: i64 = point
                .iter()
                .map(|c| (c / checker.size + 1e-7).floor() as i64)
                .sum();
            if parity.rem_euclid(2) == 1 {
                od = checker.color;
            }
        }
        Material {
            ka: surface.ka,
            kd: surface.kd,
            ks: surface.ks,
            n: surface.n,
            od,
            os: surface.os,
        }
    }

    /// The local model of (10.2) at `hit` on object `index`, seen along `direction`: the lighting
    /// equation's terms, and each light's shadow ray when `shadows` (else every S_i = 1).
    pub fn local(&self, index: usize, hit: &Hit, direction: [f64; 3], shadows: bool) -> LocalModel {
        let material = self.material_at(index, hit.point);
        let viewer = add(hit.point, scale(-1.0, direction));
        let lighting = model::evaluate(
            hit.point,
            hit.normal,
            viewer,
            self.ambient,
            &material,
            &self.lights,
            Specular::Halfway,
        );
        let blockers: Vec<Option<(usize, f64)>> = (0..self.lights.len())
            .map(|light| {
                if shadows && !lighting.lights[light].behind() {
                    self.blocker(hit.point, light)
                } else {
                    None
                }
            })
            .collect();
        let intensity = lighting
            .lights
            .iter()
            .zip(&blockers)
            .filter(|(_, blocker)| blocker.is_none())
            .fold(lighting.ambient, |sum, (terms, _)| add(sum, terms.total));
        LocalModel {
            lighting,
            blockers,
            intensity,
        }
    }

    /// Points that frame the scene: the eye, the lights and the objects (planes by their point).
    pub fn anchor_points(&self) -> Vec<[f64; 3]> {
        let mut points = vec![self.camera.eye, self.camera.look_at];
        points.extend(self.lights.iter().map(|l| l.position));
        for object in &self.objects.0 {
            points.extend(object.shape.anchor_points());
        }
        points
    }
}

/// The nearest of the objects' hits (object i's hit i-th), the first of equally near ones.
pub fn closest(hits: impl IntoIterator<Item = Option<Hit>>) -> Option<(usize, Hit)> {
    let mut best: Option<(usize, Hit)> = None;
    for (index, hit) in hits.into_iter().enumerate() {
        if let Some(hit) = hit
            && best.is_none_or(|(_, b)| hit.t < b.t)
        {
            best = Some((index, hit));
        }
    }
    best
}

/// The local model at one point.
#[derive(Debug, Clone, PartialEq)]
pub struct LocalModel {
    /// The terms of the lighting equation with every S_i = 1.
    pub lighting: Lighting,
    /// Per light: the object blocking its shadow ray and the distance to it (S_i = 0), or `None`
    /// (S_i = 1; also for a light behind the surface, which adds nothing anyway, and when the
    /// shadows were not asked for).
    pub blockers: Vec<Option<(usize, f64)>>,
    /// I_a k_a O_d + sum of S_i times the light's terms.
    pub intensity: [f64; 3],
}

/// A colour as display bytes, clamped to [0, 1].
pub fn bytes(color: [f64; 3]) -> [u8; 3] {
    color.map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8)
}

/// A colour clamped to [0, 1], as the images and the CLI give it.
pub fn clamped(color: [f64; 3]) -> [f64; 3] {
    color.map(|c| c.clamp(0.0, 1.0))
}

/// A number with at most two decimals, for the tables (the narration gives four).
pub fn short_num(value: f64) -> String {
    let text = format!("{value:.2}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" { "0" } else { text }.to_owned()
}

/// A vector with at most two decimals per component, for the tables.
pub fn short_text(a: [f64; 3]) -> String {
    format!(
        "({}, {}, {})",
        short_num(a[0]),
        short_num(a[1]),
        short_num(a[2])
    )
}

/// "object 2 (sphere)" for object index 1.
pub fn object_name(world: &World, index: usize) -> String {
    world.objects.0.get(index).map_or_else(
        || format!("object {}", index + 1),
        |o| format!("object {} ({})", index + 1, o.shape.name()),
    )
}

/// The scenes of the presets.
pub mod scenes {
    use super::{Camera, Checker, Object, Objects, Surface, World};
    use crate::light::model::PointLight;
    use crate::ray::geometry::Shape;

    fn light(position: [f64; 3], level: f64) -> PointLight {
        PointLight {
            position,
            intensity: [level; 3],
            attenuation: [1.0, 0.0, 0.0],
            spot: None,
        }
    }

    fn camera(eye: [f64; 3], look_at: [f64; 3], fov: f64) -> Camera {
        Camera {
            eye,
            look_at,
            up: [0.0, 1.0, 0.0],
            fov,
        }
    }

    fn matte(od: [f64; 3]) -> Surface {
        Surface {
            od,
            ..Surface::default()
        }
    }

    fn floor(y: f64, checker: Option<Checker>, ks: f64) -> Object {
        Object {
            shape: Shape::Plane {
                point: [0.0, y, 0.0],
                normal: [0.0, 1.0, 0.0],
            },
            material: Surface {
                ks,
                n: 10.0,
                od: [0.9, 0.9, 0.9],
                checker,
                ..Surface::default()
            },
        }
    }

    /// A red sphere and a blue box on a grey floor under one light: what ray casting alone
    /// shows (shadows, no reflections).
    pub fn spheres_on_a_floor() -> World {
        World {
            camera: camera([0.0, 2.0, 8.0], [0.0, 0.8, 0.0], 40.0),
            ambient: [0.3, 0.3, 0.3],
            background: [0.1, 0.15, 0.3],
            lights: vec![light([-4.0, 8.0, 6.0], 1.0)],
            objects: Objects(vec![
                floor(0.0, None, 0.0),
                Object {
                    shape: Shape::Sphere {
                        center: [-0.8, 1.0, 0.0],
                        radius: 1.0,
                    },
                    material: Surface {
                        ks: 0.4,
                        n: 40.0,
                        ..matte([0.9, 0.2, 0.15])
                    },
                },
                Object {
                    shape: Shape::Box {
                        min: [0.8, 0.0, -0.5],
                        max: [2.0, 1.2, 0.7],
                    },
                    material: matte([0.2, 0.35, 0.9]),
                },
            ]),
        }
    }

    /// The scene of the script's Fig. 10.4: two lights A and B, a transparent and reflecting
    /// pane in front (the script's "plane 3"), sphere 4 between the pane and light B, sphere 6
    /// behind the pane, and a reflecting, transparent floor (the script's "plane 9").
    pub fn figure_10_4() -> World {
        let pane = Surface {
            ka: 0.1,
            kd: 0.2,
            ks: 0.3,
            n: 50.0,
            od: [0.7, 0.9, 1.0],
            kt: 0.6,
            ..Surface::default()
        };
        World {
            camera: camera([0.0, 1.5, 9.0], [0.0, 1.0, 0.0], 45.0),
            ambient: [0.2, 0.2, 0.2],
            background: [0.05, 0.05, 0.15],
            lights: vec![light([-6.0, 7.0, 6.0], 0.8), light([6.0, 2.0, 6.0], 0.7)],
            objects: Objects(vec![
                Object {
                    shape: Shape::Triangle {
                        a: [-2.5, 0.2, 3.0],
                        b: [2.5, 0.2, 3.0],
                        c: [0.0, 3.2, 3.0],
                    },
                    material: pane,
                },
                Object {
                    shape: Shape::Sphere {
                        center: [3.0, 1.6, 4.5],
                        radius: 0.6,
                    },
                    material: matte([0.9, 0.8, 0.2]),
                },
                Object {
                    shape: Shape::Sphere {
                        center: [0.0, 1.0, 0.0],
                        radius: 1.0,
                    },
                    material: Surface {
                        ks: 0.5,
                        n: 60.0,
                        ..matte([0.8, 0.2, 0.2])
                    },
                },
                Object {
                    shape: Shape::Plane {
                        point: [0.0, 0.0, 0.0],
                        normal: [0.0, 1.0, 0.0],
                    },
                    material: Surface {
                        ks: 0.3,
                        kt: 0.3,
                        n: 10.0,
                        od: [0.4, 0.6, 0.4],
                        ..Surface::default()
                    },
                },
            ]),
        }
    }

    /// A glass sphere (η = 1.5) in front of a checkerboard floor and wall: the refracted image
    /// of the squares is upside down inside the sphere.
    pub fn glass_sphere() -> World {
        let checker = Some(Checker {
            color: [0.15, 0.15, 0.15],
            size: 1.0,
        });
        World {
            camera: camera([0.0, 1.5, 6.0], [0.0, 1.0, 0.0], 45.0),
            ambient: [0.3, 0.3, 0.3],
            background: [0.2, 0.2, 0.3],
            lights: vec![light([3.0, 6.0, 5.0], 1.0)],
            objects: Objects(vec![
                floor(0.0, checker, 0.0),
                Object {
                    shape: Shape::Plane {
                        point: [0.0, 0.0, -4.0],
                        normal: [0.0, 0.0, 1.0],
                    },
                    material: Surface {
                        ks: 0.0,
                        od: [0.9, 0.8, 0.5],
                        checker,
                        ..Surface::default()
                    },
                },
                Object {
                    shape: Shape::Sphere {
                        center: [0.0, 1.0, 0.0],
                        radius: 1.0,
                    },
                    material: Surface {
                        ka: 0.0,
                        kd: 0.05,
                        ks: 0.1,
                        n: 100.0,
                        od: [1.0, 1.0, 1.0],
                        kt: 0.9,
                        eta: 1.5,
                        checker: None,
                        os: [1.0, 1.0, 1.0],
                    },
                },
            ]),
        }
    }

    /// Two facing mirrors on either side of a sphere: every extra level of depth adds one more
    /// image of the sphere in each mirror.
    pub fn mirror_room() -> World {
        let mirror = |x: f64, normal: f64| Object {
            shape: Shape::Plane {
                point: [x, 0.0, 0.0],
                normal: [normal, 0.0, 0.0],
            },
            material: Surface {
                ka: 0.05,
                kd: 0.1,
                ks: 0.8,
                n: 200.0,
                od: [0.8, 0.9, 1.0],
                ..Surface::default()
            },
        };
        World {
            camera: camera([-1.0, 1.8, 7.0], [0.5, 1.0, 0.0], 55.0),
            ambient: [0.3, 0.3, 0.3],
            background: [0.1, 0.1, 0.1],
            lights: vec![light([0.0, 5.0, 4.0], 1.0)],
            objects: Objects(vec![
                floor(
                    0.0,
                    Some(Checker {
                        color: [0.3, 0.3, 0.6],
                        size: 1.0,
                    }),
                    0.0,
                ),
                mirror(-3.0, 1.0),
                mirror(3.0, -1.0),
                Object {
                    shape: Shape::Sphere {
                        center: [0.0, 1.0, 0.0],
                        radius: 0.8,
                    },
                    material: Surface {
                        ks: 0.3,
                        n: 50.0,
                        ..matte([0.2, 0.8, 0.3])
                    },
                },
            ]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cosine(a: [f64; 3], b: [f64; 3]) -> f64 {
        crate::transform::vector::dot(a, b)
    }

    #[test]
    fn objects_read_back_from_their_lines() {
        for world in [
            scenes::spheres_on_a_floor(),
            scenes::figure_10_4(),
            scenes::glass_sphere(),
            scenes::mirror_room(),
        ] {
            world.validated().expect("valid");
            let mut objects = Objects::default();
            let lines = world.objects.lines();
            let refs: Vec<&str> = lines.iter().map(String::as_str).collect();
            objects.set_lines(&refs).expect("reads");
            assert_eq!(objects, world.objects, "{lines:?}");
        }
        let mut objects = Objects::default();
        let error = objects.set_lines(&["cone 1 2 3"]).expect_err("no cone");
        assert!(
            error.contains("line 1") && error.contains("cone"),
            "{error}"
        );
        let error = objects
            .set_lines(&["sphere 1 2 3 1 kx 2"])
            .expect_err("no kx");
        assert!(error.contains("kx"), "{error}");
    }

    #[test]
    fn the_primary_rays_fan_out_symmetrically_around_the_view_direction() {
        let world = scenes::spheres_on_a_floor();
        let forward = normalized(sub(world.camera.look_at, world.camera.eye)).expect("direction");
        let left = world.primary(8, 6, 0, 3);
        let right = world.primary(8, 6, 7, 3);
        assert!((cosine(left, forward) - cosine(right, forward)).abs() < 1e-12);
        let top = world.primary(8, 6, 4, 5);
        let bottom = world.primary(8, 6, 4, 0);
        assert!(top[1] > bottom[1]);
        // The vertical field of view: the centres of the top and bottom rows are 5/6 of it apart.
        let angle = cosine(top, bottom).acos().to_degrees();
        let expected = 2.0
            * ((world.camera.fov.to_radians() / 2.0).tan() * 5.0 / 6.0)
                .atan()
                .to_degrees();
        assert!(
            angle > expected * 0.99 && angle < expected * 1.01,
            "{angle} {expected}"
        );
    }
}
