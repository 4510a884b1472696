//! Reflection mapping (8.5.2): a mirror sphere seen orthographically; for a pixel, the vector v_e to
//! the eye, the normal n, the reflected v_r = 2 (n · v_e) n - v_e, where v_r meets a virtual sphere
//! around the scene that carries the texture, the texture coordinate there and the colour. A fast
//! stand-in for tracing the reflected ray into the scene.
//!
//! ```
//! use stepwise_algorithms::texture::reflection::{ReflectionInput, reflect_pixel};
//!
//! // The pixel at the centre sees the sphere's front, which reflects straight back to the eye.
//! let input = ReflectionInput { pixel: [24.0, 24.0], ..ReflectionInput::example() };
//! let r = reflect_pixel(&input).unwrap();
//! assert!(r.reflected[2] > 0.99);
//! ```

use std::f64::consts::{PI, TAU};
use std::rc::Rc;

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field, Number, Place};
use stepwise_core::{
    AlgorithmSpec, Edit, Image, InputError, Listing, Meta, Milestone, Orbit, Panel, Pixels, Role,
    Scene, Shape, StepInfo, VarValue,
};

use super::{TEXTURE_FIELDS, Texels, Texture, rgba_bytes};
use crate::color::{num, triple};
use crate::trace::{Recorder, Snapshot, TraceStepper};
use crate::transform::check_value;
use crate::transform::vector::{add, dot, scale, text};

/// The registry entry.
pub struct ReflectionMapping;

/// The most pixels across the image.
pub const MAX_RESOLUTION: u32 = 128;

/// A mirror sphere of radius 1 at the origin inside a textured virtual sphere.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReflectionInput {
    /// The pixel to follow, [x, y] (y up).
    pub pixel: [f64; 2],
    /// Pixels across and up; the mirror sphere fills the image.
    pub resolution: u32,
    /// The virtual sphere's radius (> 1: it surrounds the mirror).
    pub radius: f64,
    /// The texture on the virtual sphere, in latitude and longitude.
    #[serde(default = "bricks")]
    pub texture: Texture,
}

const fn bricks() -> Texture {
    Texture::Bricks(8)
}

const PIXEL: Number = Number::range(0.0, 127.0).snap(1.0);
const RESOLUTION: Number = Number::range(8.0, 128.0).snap(1.0);
const RADIUS: Number = Number::range(1.1, 1000.0).snap(0.1);

impl Edit for ReflectionInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.reals(
            &Field::new("pixel", "pixel")
                .key("px")
                .placed(Place::Point {
                    x: 0,
                    y: 1,
                    scale: 1.0,
                })
                .picked_by_click(),
            &mut self.pixel,
            &PIXEL,
        );
        e.size(
            &Field::new("resolution", "pixels across").key("res"),
            &mut self.resolution,
            &RESOLUTION,
        );
        e.real(
            &Field::new("radius", "virtual sphere's radius").key("r"),
            &mut self.radius,
            &RADIUS,
        );
        self.texture.edit(e, &TEXTURE_FIELDS);
    }
}

impl ReflectionInput {
    /// A 48-pixel image in a virtual sphere of radius 4 with bricks.
    pub fn example() -> Self {
        Self {
            pixel: [33.0, 30.0],
            resolution: 48,
            radius: 4.0,
            texture: bricks(),
        }
    }

    /// Checks the resolution, the radius, the texture and that the pixel's centre sees the mirror.
    pub fn validated(&self) -> Result<(), InputError> {
        self.texture.validated("texture")?;
        if !(8..=MAX_RESOLUTION).contains(&self.resolution) {
            return Err(InputError::field(
                "resolution",
                format!("{} is not between 8 and {MAX_RESOLUTION}", self.resolution),
            ));
        }
        check_value("radius", self.radius)?;
        if !(self.radius > 1.0 && self.radius <= 1000.0) {
            return Err(InputError::field(
                "radius",
                format!(
                    "{} must be above 1 (the virtual sphere surrounds the mirror) and at most 1000",
                    num(self.radius)
                ),
            ));
        }
        let side = f64::from(self.resolution);
        for (c, value) in self.pixel.iter().enumerate() {
            check_value("pixel", *value)?;
            if value.fract() != 0.0 || *value < 0.0 || *value >= side {
                return Err(InputError::field(
                    "pixel",
                    format!(
                        "{} = {} is not a pixel 0 to {} of the image",
                        ["x", "y"][c],
                        num(*value),
                        self.resolution - 1
                    ),
                ));
            }
        }
        if surface_point(self.resolution, self.pixel).is_none() {
            return Err(InputError::field(
                "pixel",
                "its centre misses the mirror sphere: choose a pixel inside the disc",
            ));
        }
        Ok(())
    }
}

/// The mirror's point seen through pixel `pixel`'s centre (x, y in -1 to 1, z towards the eye).
fn surface_point(resolution: u32, [px, py]: [f64; 2]) -> Option<[f64; 3]> {
    let half = f64::from(resolution) / 2.0;
    let (x, y) = ((px + 0.5) / half - 1.0, (py + 0.5) / half - 1.0);
    let rest = 1.0 - x * x - y * y;
    (rest >= 0.0).then(|| [x, y, rest.sqrt()])
}

/// One pixel's reflection.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reflection {
    /// The point P of the mirror.
    pub point: [f64; 3],
    /// n, the unit normal at P.
    pub normal: [f64; 3],
    /// v_e, the unit vector to the eye (orthographic: +z).
    pub to_eye: [f64; 3],
    /// v_r = 2 (n · v_e) n - v_e.
    pub reflected: [f64; 3],
    /// t with P + t v_r on the virtual sphere.
    pub t: f64,
    /// Q = P + t v_r.
    pub hit: [f64; 3],
    /// (u, v) of Q: u = longitude / 2π, v = latitude from the south pole / π.
    pub uv: [f64; 2],
}

/// The reflection through `input`'s pixel.
pub fn reflect_pixel(input: &ReflectionInput) -> Option<Reflection> {
    reflect(input.resolution, input.radius, input.pixel)
}

fn reflect(resolution: u32, radius: f64, pixel: [f64; 2]) -> Option<Reflection> {
    let point = surface_point(resolution, pixel)?;
    // On the unit sphere the normal is the point itself.
    let normal = point;
    let to_eye = [0.0, 0.0, 1.0];
    let reflected = add(
        scale(2.0 * dot(normal, to_eye), normal),
        scale(-1.0, to_eye),
    );
    // |P + t v_r|² = R², |v_r| = 1: t² + 2 (P · v_r) t + |P|² - R² = 0, the root in front.
    let b = dot(point, reflected);
    let c = dot(point, point) - radius * radius;
    let t = -b + (b * b - c).max(0.0).sqrt();
    let hit = add(point, scale(t, reflected));
    Some(Reflection {
        point,
        normal,
        to_eye,
        reflected,
        t,
        hit,
        uv: sphere_uv(hit),
    })
}

/// Latitude-longitude texture coordinates of a point: u round the y axis from -z, v up from the
/// south pole.
pub fn sphere_uv(q: [f64; 3]) -> [f64; 2] {
    let r = dot(q, q).sqrt().max(1e-300);
    let u = (q[0].atan2(-q[2]) / TAU).rem_euclid(1.0);
    let v = 1.0 - (q[1] / r).clamp(-1.0, 1.0).acos() / PI;
    [u, v]
}

stepwise_core::listing! {
    /// The lines of the listing.
    pub enum Line {
        /// The mirror's point.
        Point => "P = the mirror's point seen through the pixel's centre",
        /// The normal.
        Normal => "n = P / |P|                       -- the sphere's normal",
        /// The eye.
        Eye => "v_e = (0, 0, 1)                   -- towards the eye (orthographic)",
        /// The reflection.
        Reflect => "v_r = 2 (n · v_e) n - v_e",
        /// The virtual sphere.
        Hit => "Q = P + t v_r with |Q| = R         -- where v_r meets the virtual sphere",
        /// The texture coordinate.
        Coordinate => "(u, v) = (longitude / 2π, latitude / π) of Q",
        /// The colour.
        Colour => "colour = texture(u, v), bilinear",
    }
}

/// The values known after a line.
#[derive(Debug, Clone, PartialEq)]
pub struct ReflectionState {
    /// The input.
    pub input: Rc<ReflectionInput>,
    /// The whole computation (the picture shows what is reached).
    pub reflection: Reflection,
    /// How many lines have run.
    pub reached: usize,
    /// The colour, at the end.
    pub colour: Option<[f64; 3]>,
    /// The image, rendered once.
    pub image: Rc<[[u8; 4]]>,
    /// The texture's texels, as the run was started with (an image opened since changes no run).
    pub texels: std::sync::Arc<Texels>,
}

impl Snapshot for ReflectionState {
    type Item = [f64; 3];

    fn vars(&self, info: StepInfo) -> StepInfo {
        let r = &self.reflection;
        let show = |line: usize, value: String| {
            VarValue::Text(if self.reached > line {
                value
            } else {
                "?".to_owned()
            })
        };
        info.var("P", show(0, text(r.point)))
            .var("n", show(1, text(r.normal)))
            .var("v_e", show(2, text(r.to_eye)))
            .var("v_r", show(3, text(r.reflected)))
            .var("Q", show(4, text(r.hit)))
            .var(
                "(u, v)",
                show(5, format!("({}, {})", num(r.uv[0]), num(r.uv[1]))),
            )
            .var(
                "colour",
                VarValue::Text(self.colour.map_or_else(|| "?".to_owned(), triple)),
            )
    }

    fn scene(&self, _items: &[[f64; 3]]) -> Scene {
        let n = self.input.resolution as usize;
        let mut scene = Scene::new(crate::ray::cast::image_view(n, n))
            .titled("the mirror sphere, reflection-mapped (click a pixel)");
        scene.push(Shape::Image(Image::new(
            DVec2::ZERO,
            n,
            n,
            Pixels::Colors(self.image.to_vec()),
        )));
        let [px, py] = self.input.pixel;
        let corners = [
            (-0.5, -0.5),
            (0.5, -0.5),
            (0.5, 0.5),
            (-0.5, 0.5),
            (-0.5, -0.5),
        ];
        scene.push(Shape::Polyline {
            points: corners
                .iter()
                .map(|(dx, dy)| DVec2::new(px + dx, py + dy))
                .collect(),
            role: Role::Current,
            dashed: false,
        });
        scene.add_panel(Panel::Scene(Box::new(self.space())));
        scene.add_panel(Panel::Scene(Box::new(self.texture_panel())));
        scene
    }
}

impl ReflectionState {
    /// The mirror, the virtual sphere's great circles, and the vectors reached.
    fn space(&self) -> Scene {
        let r = &self.reflection;
        let radius = self.input.radius;
        let mut scene = Scene::new_space(Orbit {
            yaw: 0.5,
            pitch: 0.3,
        })
        .titled("the mirror (radius 1) in the virtual sphere");
        circles(&mut scene, 1.0, Role::Guide);
        circles(&mut scene, radius, Role::Grid);
        let p = DVec3::from(r.point);
        let reach = radius.min(3.0);
        if self.reached > 0 {
            scene.point3(p, "P", Role::Current);
        }
        if self.reached > 1 {
            scene.segment3(p, p + DVec3::from(r.normal) * 0.8, Role::Ideal, false);
            scene.point3(p + DVec3::from(r.normal) * 0.8, "n", Role::Ideal);
        }
        if self.reached > 2 {
            scene.segment3(p, p + DVec3::from(r.to_eye) * reach, Role::Guide, true);
            scene.point3(
                p + DVec3::from(r.to_eye) * reach,
                "v_e (to the eye)",
                Role::Guide,
            );
        }
        if self.reached > 3 {
            let end = if self.reached > 4 {
                DVec3::from(r.hit)
            } else {
                p + DVec3::from(r.reflected) * 0.8
            };
            scene.segment3(p, end, Role::Chosen, false);
            scene.point3(p + DVec3::from(r.reflected) * 0.8, "v_r", Role::Chosen);
        }
        if self.reached > 4 {
            scene.point3(DVec3::from(r.hit), "Q", Role::Chosen);
        }
        scene
    }

    /// The texture in latitude and longitude, with Q's (u, v).
    fn texture_panel(&self) -> Scene {
        let texels = &self.texels;
        let mut scene = texels.panel("the virtual sphere's texture (u = longitude, v = latitude)");
        if self.reached > 5 {
            let [u, v] = self.reflection.uv;
            scene.point(texels.world(u, v), "Q", Role::Current);
            for tap in texels.bilinear_taps(u, v) {
                if tap.weight > 0.0 {
                    Texels::texel_outline(&mut scene, tap.texel, Role::Chosen);
                }
            }
        }
        scene
    }
}

/// Draws a sphere of `radius` as its three great circles.
fn circles(scene: &mut Scene, radius: f64, role: Role) {
    for axis in 0..3 {
        let at = |a: f64| {
            let (s, c) = a.sin_cos();
            let v = match axis {
                0 => DVec3::new(c, s, 0.0),
                1 => DVec3::new(c, 0.0, s),
                _ => DVec3::new(0.0, c, s),
            };
            v * radius
        };
        let mut last = at(0.0);
        for k in 1..=48 {
            let next = at(f64::from(k) * TAU / 48.0);
            scene.segment3(last, next, role, false);
            last = next;
        }
    }
}

/// Every pixel of the mirror, reflection-mapped; empty off the sphere.
pub fn rendered(input: &ReflectionInput, texels: &Texels) -> Vec<[u8; 4]> {
    let n = input.resolution;
    let mut pixels = Vec::with_capacity((n * n) as usize);
    for j in 0..n {
        for i in 0..n {
            pixels.push(
                reflect(n, input.radius, [f64::from(i), f64::from(j)])
                    .map_or([0; 4], |r| rgba_bytes(texels.bilinear(r.uv[0], r.uv[1]))),
            );
        }
    }
    pixels
}

/// Records the pixel's reflection line by line.
pub fn run(input: &ReflectionInput, reflection: Reflection) -> TraceStepper<ReflectionState> {
    let texels = input.texture.texels();
    let mut st = ReflectionState {
        input: Rc::new(input.clone()),
        reflection,
        reached: 0,
        colour: None,
        image: rendered(input, &texels).into(),
        texels: std::sync::Arc::clone(&texels),
    };
    let r = reflection;
    let [px, py] = input.pixel;
    let mut rec = Recorder::new(
        format!(
            "A mirror sphere of radius 1 inside a virtual sphere of radius {} that carries {}. \
             Instead of tracing the reflected ray into a scene, reflection mapping looks up \
             where it meets the virtual sphere. Pixel ({}, {}):",
            num(input.radius),
            input.texture.describe(),
            num(px),
            num(py)
        ),
        &st,
    );
    let lines = [
        (
            Line::Point,
            format!(
                "The pixel's centre sees the mirror at P = {} (z = √(1 - x² - y²): the front of \
                 the sphere).",
                text(r.point)
            ),
        ),
        (
            Line::Normal,
            format!(
                "n = P / |P| = {}: on a unit sphere the point is its normal.",
                text(r.normal)
            ),
        ),
        (
            Line::Eye,
            "v_e = (0, 0, 1): with an orthographic view every pixel looks along -z, so the \
             vector to the eye is the same everywhere."
                .to_owned(),
        ),
        (
            Line::Reflect,
            format!(
                "n · v_e = {}; v_r = 2 · {} · n - v_e = {}: the angle to n on the far side equals \
                 v_e's.",
                num(dot(r.normal, r.to_eye)),
                num(dot(r.normal, r.to_eye)),
                text(r.reflected)
            ),
        ),
        (
            Line::Hit,
            format!(
                "|P + t v_r|² = R² gives t = {}; Q = {} on the virtual sphere. For R far larger \
                 than the mirror, Q's direction is v_r's and P no longer matters.",
                num(r.t),
                text(r.hit)
            ),
        ),
        (
            Line::Coordinate,
            format!(
                "Q's longitude and latitude give (u, v) = ({}, {}).",
                num(r.uv[0]),
                num(r.uv[1])
            ),
        ),
    ];
    for (line, narration) in lines {
        st.reached += 1;
        rec.line(line, narration, &st);
    }
    let colour = texels.bilinear(r.uv[0], r.uv[1]);
    st.reached += 1;
    st.colour = Some(colour);
    rec.write(
        Line::Colour,
        Milestone::Write,
        format!(
            "The texture at (u, v), bilinear: {}. The mirror shows the whole virtual sphere: \
             the part behind the viewer in its middle, the part behind the mirror squeezed into \
             its rim, where v_r turns back past the sphere.",
            triple(colour)
        ),
        &st,
        vec![colour],
    );
    rec.finish()
}

impl AlgorithmSpec for ReflectionMapping {
    type Input = ReflectionInput;
    type Stepper = TraceStepper<ReflectionState>;

    const META: Meta = Meta {
        id: "texture.reflection",
        title: "Reflection mapping: a mirror in a textured sphere",
        section: "8.5.2",
        chapter: crate::chapters::LIGHTING,
    };

    fn example_input() -> ReflectionInput {
        ReflectionInput::example()
    }

    fn presets() -> Vec<(&'static str, ReflectionInput)> {
        let centre = ReflectionInput {
            pixel: [24.0, 24.0],
            ..ReflectionInput::example()
        };
        let rim = ReflectionInput {
            pixel: [46.0, 24.0],
            ..ReflectionInput::example()
        };
        let far = ReflectionInput {
            radius: 100.0,
            texture: Texture::Checker(8),
            ..ReflectionInput::example()
        };
        vec![
            ("a pixel up and right", ReflectionInput::example()),
            ("the centre: straight back", centre),
            ("the rim: grazing", rim),
            ("a far virtual sphere, checkerboard", far),
        ]
    }

    fn listing(_input: &ReflectionInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &ReflectionInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        let reflection = reflect_pixel(input)
            .ok_or_else(|| InputError::field("pixel", "misses the mirror sphere"))?;
        Ok(run(input, reflection))
    }

    fn output(input: &ReflectionInput, items: &[[f64; 3]]) -> Value {
        let Some(r) = reflect_pixel(input) else {
            return Value::Null;
        };
        json!({
            "v_e": r.to_eye,
            "n": r.normal,
            "v_r": r.reflected,
            "hit": r.hit,
            "uv": r.uv,
            "color": items.last(),
        })
    }
}
