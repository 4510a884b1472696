//! Hidden lines and hidden surfaces (script chapter 7).
//!
//! A scene is a set of planar convex polygons in the script's left-handed camera system: x to the
//! right, y up, the view along +z, so a smaller z is nearer. The image is the orthographic projection
//! onto the xy plane: pixel `(x, y)`, for `0 <= x < width` and `0 <= y < height`, is sampled at the
//! integer point `(x, y)`. A viewer position matters only where an algorithm orders polygons for a
//! viewer (the BSP traversal); by default the viewer is far away along -z, looking along +z.
//!
//! Shared here: the input, its validation (planar, convex, non-degenerate polygons, a buffer of
//! bounded size), the validated [`Face`] with its plane `A x + B y + C z + D = 0`, the id buffer
//! output, and scene helpers.

pub mod appel;
pub mod backface;
pub mod bsp;
pub mod depth_sort;
pub mod polygon_clip;
pub mod polyhedra;
pub mod warnock;
pub mod weiler_atherton;
pub mod zbuffer;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::Edit;
use stepwise_core::edit::{Editor, Field, Number, Place, Polygons};
use stepwise_core::{Anchor, DVec2, DVec3, Image, InputError, Pixels, Role, Scene, Shape, Shape3};

/// The largest width or height of the image buffers.
pub const MAX_BUFFER_SIDE: u32 = 256;

/// The most polygons a scene may have.
pub const MAX_POLYGONS: usize = 200;

/// The largest absolute coordinate accepted.
pub const HIDDEN_BOUND: f64 = 1e5;

/// One polygon of the input.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PolygonSpec {
    /// The vertices in order, `[x, y, z]`: a planar convex polygon.
    pub vertices: Vec<[f64; 3]>,
}

/// The input of the hidden-surface algorithms:
/// `{"width": W, "height": H, "polygons": [{"vertices": [[x, y, z], ...]}, ...], "viewer": [x, y, z]}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneInput {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The polygons, their index being their id in the output.
    pub polygons: Vec<PolygonSpec>,
    /// Where the viewer is, for algorithms that order polygons for a viewer; far along -z when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub viewer: Option<[f64; 3]>,
}

/// Vertex coordinates of scenes in fields.
pub const SCENE_COORDINATE: Number = Number::range(-HIDDEN_BOUND, HIDDEN_BOUND).speed(0.25);

/// The image size of a scene: 1 to [`MAX_BUFFER_SIDE`] pixels.
const SIDE: Number = Number::range(1.0, MAX_BUFFER_SIDE as f64).snap(1.0);

/// Edits polygons in space (the scenes' polygons, a solid's faces).
pub fn edit_polygon_specs(e: &mut dyn Editor, field: &Field, specs: &mut Vec<PolygonSpec>) {
    let mut polygons = Polygons::from_3d(specs.iter().map(|p| p.vertices.as_slice()));
    let before = polygons.clone();
    e.polygons(field, &mut polygons, &SCENE_COORDINATE);
    if polygons != before {
        *specs = polygons
            .polygons
            .into_iter()
            .map(|vertices| PolygonSpec { vertices })
            .collect();
    }
}

/// The fields every scene input shares, in link order: `w`, `h`, `p` and `viewer`. `viewer_handle`
/// places the viewer's handle (the BSP top view drags it); `None` edits it in fields only.
pub fn edit_scene(
    e: &mut dyn Editor,
    (width, height): (&mut u32, &mut u32),
    polygons: &mut Vec<PolygonSpec>,
    viewer: &mut Option<[f64; 3]>,
    viewer_handle: Option<Place>,
) {
    e.size(&Field::new("width", "image width W").key("w"), width, &SIDE);
    e.size(
        &Field::new("height", "image height H").key("h"),
        height,
        &SIDE,
    );
    edit_polygon_specs(e, &Field::new("polygons", "polygons").key("p"), polygons);
    let mut field = Field::new("viewer", "viewer");
    field.handle = viewer_handle;
    let default_viewer = [f64::from(*width) / 2.0, 0.0, -4.0];
    e.option(
        &field,
        viewer,
        || default_viewer,
        |e, field, viewer| {
            e.reals(field, viewer, &SCENE_COORDINATE.snap(0.5));
        },
    );
}

impl Edit for SceneInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        let size = (&mut self.width, &mut self.height);
        edit_scene(e, size, &mut self.polygons, &mut self.viewer, None);
    }
}

/// Where the viewer is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Viewer {
    /// At a point.
    At(DVec3),
    /// Infinitely far along -z, looking along +z (the orthographic projection's viewer).
    FarAlongNegativeZ,
}

impl Viewer {
    /// The sign of `plane` at the viewer: positive, negative or zero (on the plane, or, for the
    /// distant viewer, a plane seen edge-on).
    pub fn side(&self, plane: &Plane) -> f64 {
        match self {
            Self::At(p) => plane.value(*p),
            // As z goes to -infinity, A x + B y + C z + D takes the sign of -C.
            Self::FarAlongNegativeZ => -plane.normal.z,
        }
    }
}

/// A plane `normal . p + d = 0`, with `normal = (A, B, C)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plane {
    /// `(A, B, C)`.
    pub normal: DVec3,
    /// `D`.
    pub d: f64,
}

impl Plane {
    /// `A x + B y + C z + D` at `p`: zero on the plane, its sign tells the side.
    pub fn value(&self, p: DVec3) -> f64 {
        self.normal.dot(p) + self.d
    }

    /// The plane's z over the image point `(x, y)`, or `None` for a plane seen edge-on (`C = 0`).
    pub fn depth_at(&self, x: f64, y: f64) -> Option<f64> {
        (self.normal.z != 0.0)
            .then(|| (-self.d - self.normal.x * x - self.normal.y * y) / self.normal.z)
    }

    /// The same plane in lowest terms when its coefficients are integers after a small power-of-two
    /// factor (`72y + 72z - 1296` becomes `y + z - 18`, `1.25x + 5y - 5z - 10` becomes
    /// `x + 4y - 4z - 8`), so that panels show readable equations and test values; otherwise the
    /// plane unchanged. Only a positive factor is removed: every point keeps its side.
    #[must_use]
    pub fn reduced(&self) -> Self {
        let coefficients = [self.normal.x, self.normal.y, self.normal.z, self.d];
        let largest = coefficients.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
        if largest == 0.0 || !largest.is_finite() {
            return *self;
        }
        for factor in [1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0] {
            let scaled = coefficients.map(|c| c * factor);
            let integral = scaled
                .iter()
                .all(|c| (c - c.round()).abs() <= 1e-12 * largest * factor);
            if !integral || largest * factor > 1e12 {
                continue;
            }
            let rounded = scaled.map(|c| c.round() as i64);
            let divisor = rounded.iter().fold(0_i64, |g, c| gcd(g, c.abs())).max(1);
            let [a, b, c, d] = rounded.map(|c| (c / divisor) as f64);
            return Self {
                normal: DVec3::new(a, b, c),
                d,
            };
        }
        *self
    }

    /// The equation as the panels show it, e.g. `15x - 8y - 13z + 6 = 0`.
    pub fn equation(&self) -> String {
        let mut text = String::new();
        for (value, name) in [
            (self.normal.x, "x"),
            (self.normal.y, "y"),
            (self.normal.z, "z"),
            (self.d, ""),
        ] {
            if value == 0.0 {
                continue;
            }
            let magnitude = crate::clip::num(value.abs());
            let sign = if value < 0.0 {
                if text.is_empty() { "-" } else { " - " }
            } else if text.is_empty() {
                ""
            } else {
                " + "
            };
            let coefficient = if magnitude == "1" && !name.is_empty() {
                String::new()
            } else {
                magnitude
            };
            text.push_str(sign);
            text.push_str(&coefficient);
            text.push_str(name);
        }
        if text.is_empty() {
            text.push('0');
        }
        text.push_str(" = 0");
        text
    }
}

/// A validated polygon: planar, convex, with a non-zero area.
#[derive(Debug, Clone, PartialEq)]
pub struct Face {
    /// Its id: the index in the input.
    pub id: usize,
    /// The vertices.
    pub vertices: Vec<DVec3>,
    /// Its plane, with Newell's normal of the vertex order (its direction follows the order; the
    /// algorithms use the plane's sign at points, and back-face culling orients it).
    pub plane: Plane,
}

impl Face {
    /// Checks one polygon, naming `field` (e.g. `polygons[2]`) and the vertex at fault.
    pub fn new(field: &str, id: usize, vertices: &[[f64; 3]]) -> Result<Self, InputError> {
        let vertices_field = format!("{field}.vertices");
        if vertices.len() < 3 {
            return Err(InputError::field(
                vertices_field,
                format!(
                    "a polygon needs at least 3 vertices, not {}",
                    vertices.len()
                ),
            ));
        }
        if vertices.len() > 64 {
            return Err(InputError::field(
                vertices_field,
                format!("{} vertices is more than the 64 allowed", vertices.len()),
            ));
        }
        let mut points = Vec::with_capacity(vertices.len());
        for (index, vertex) in vertices.iter().enumerate() {
            for (axis, value) in vertex.iter().enumerate() {
                if !value.is_finite() || value.abs() > HIDDEN_BOUND {
                    return Err(InputError::field(
                        format!("{vertices_field}[{index}][{axis}]"),
                        format!(
                            "must be a finite number within -{HIDDEN_BOUND:e}..={HIDDEN_BOUND:e}"
                        ),
                    ));
                }
            }
            points.push(DVec3::from_array(*vertex));
        }
        // Newell's normal: robust for any planar polygon, zero for a degenerate one.
        let count = points.len();
        let mut normal = DVec3::ZERO;
        for i in 0..count {
            let (a, b) = (points[i], points[(i + 1) % count]);
            normal += DVec3::new(
                (a.y - b.y) * (a.z + b.z),
                (a.z - b.z) * (a.x + b.x),
                (a.x - b.x) * (a.y + b.y),
            );
        }
        let extent = points
            .iter()
            .fold(0.0_f64, |m, p| m.max((*p - points[0]).length()));
        if normal.length() <= 1e-9 * extent * extent || extent == 0.0 {
            return Err(InputError::field(
                vertices_field,
                "is degenerate: its vertices are collinear or repeated, so it has no area",
            ));
        }
        let unit = normal.normalize();
        let centroid = points.iter().copied().sum::<DVec3>() / count as f64;
        for (index, p) in points.iter().enumerate() {
            let distance = unit.dot(*p - centroid);
            if distance.abs() > 1e-7 * extent.max(1.0) {
                return Err(InputError::field(
                    format!("{vertices_field}[{index}]"),
                    format!(
                        "lies {} off the plane of the others: the polygon is not planar",
                        crate::clip::num(distance.abs())
                    ),
                ));
            }
        }
        // Convex: every turn has the same sense about the normal.
        for index in 0..count {
            let (before, here, after) = (
                points[(index + count - 1) % count],
                points[index],
                points[(index + 1) % count],
            );
            let turn = (here - before).cross(after - here).dot(unit);
            if turn < -1e-9 * extent * extent {
                return Err(InputError::field(
                    format!("{vertices_field}[{index}]"),
                    "makes the polygon concave: give convex polygons (split concave ones)",
                ));
            }
        }
        Ok(Self {
            id,
            plane: Plane {
                normal,
                d: -normal.dot(centroid),
            },
            vertices: points,
        })
    }

    /// The smallest and largest z of the vertices.
    pub fn z_range(&self) -> (f64, f64) {
        self.vertices
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p.z), hi.max(p.z))
            })
    }

    /// The projection onto the image plane.
    pub fn projected(&self) -> Vec<DVec2> {
        self.vertices.iter().map(|p| p.truncate()).collect()
    }

    /// Whether the image point lies strictly inside the projection, at least `margin` from every
    /// edge (for tests that skip pixel centres on edges). A polygon seen edge-on contains no point.
    pub fn contains_strictly(&self, point: DVec2, margin: f64) -> bool {
        let projected = self.projected();
        let count = projected.len();
        let mut sign = 0.0;
        for i in 0..count {
            let (a, b) = (projected[i], projected[(i + 1) % count]);
            let edge = b - a;
            let length = edge.length();
            if length == 0.0 {
                continue;
            }
            let side = edge.perp_dot(point - a) / length;
            if side.abs() <= margin {
                return false;
            }
            if sign == 0.0 {
                sign = side.signum();
            } else if side.signum() * sign < 0.0 {
                return false;
            }
        }
        sign != 0.0
    }
}

impl SceneInput {
    /// Validates the buffer size and every polygon.
    pub fn faces(&self) -> Result<Vec<Face>, InputError> {
        for (field, value) in [("width", self.width), ("height", self.height)] {
            if value == 0 || value > MAX_BUFFER_SIDE {
                return Err(InputError::field(
                    field,
                    format!(
                        "{value} is outside 1..={MAX_BUFFER_SIDE}: the buffers would be too large"
                    ),
                ));
            }
        }
        if self.polygons.is_empty() {
            return Err(InputError::field("polygons", "needs at least one polygon"));
        }
        if self.polygons.len() > MAX_POLYGONS {
            return Err(InputError::field(
                "polygons",
                format!(
                    "{} polygons is more than the {MAX_POLYGONS} allowed",
                    self.polygons.len()
                ),
            ));
        }
        self.polygons
            .iter()
            .enumerate()
            .map(|(id, polygon)| Face::new(&format!("polygons[{id}]"), id, &polygon.vertices))
            .collect()
    }

    /// The validated viewer.
    pub fn viewer(&self) -> Result<Viewer, InputError> {
        match self.viewer {
            None => Ok(Viewer::FarAlongNegativeZ),
            Some(point) => {
                for (axis, value) in point.iter().enumerate() {
                    if !value.is_finite() || value.abs() > HIDDEN_BOUND * 10.0 {
                        return Err(InputError::field(
                            format!("viewer[{axis}]"),
                            "must be a finite number within -1e6..=1e6",
                        ));
                    }
                }
                Ok(Viewer::At(DVec3::from_array(point)))
            }
        }
    }
}

/// An image of polygon ids, row `y` = 0 first, `-1` for the background.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct IdBuffer {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// `width * height` ids, row by row.
    pub ids: Vec<i32>,
}

impl IdBuffer {
    /// A buffer of background.
    pub fn new(width: usize, height: usize) -> Self {
        Self {
            width,
            height,
            ids: vec![-1; width * height],
        }
    }

    /// The id at `(x, y)`.
    pub fn get(&self, x: usize, y: usize) -> i32 {
        self.ids[y * self.width + x]
    }

    /// Sets the id at `(x, y)`.
    pub fn set(&mut self, x: usize, y: usize, id: i32) {
        self.ids[y * self.width + x] = id;
    }

    /// As JSON: `height` rows of `width` ids.
    pub fn to_json(&self) -> Value {
        let rows: Vec<&[i32]> = self.ids.chunks(self.width.max(1)).collect();
        json!(rows)
    }
}

/// The pixels of the image `0 <= x < width`, `0 <= y < height` whose integer points a polygon's
/// projection covers, scanline by scanline, with the span rule of scan conversion (script 6.4):
/// scanline y meets an edge when `ymin <= y < ymax`, crossings pair up by parity, and a span from
/// `xl` to `xr` covers `ceil(xl) <= x < ceil(xr)`. Works for concave pieces too. Shared by every
/// algorithm that scan-converts, so their images agree pixel for pixel.
pub fn covered_pixels(points: &[DVec2], width: usize, height: usize) -> Vec<[usize; 2]> {
    let mut pixels = Vec::new();
    let count = points.len();
    if count < 3 {
        return pixels;
    }
    let (lo, hi) = points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.y), hi.max(p.y))
        });
    let first = lo.ceil().max(0.0) as usize;
    let last = hi.ceil().min(height as f64) as usize;
    let mut crossings = Vec::with_capacity(count);
    for y in first..last {
        let yf = y as f64;
        crossings.clear();
        for i in 0..count {
            let (a, b) = (points[i], points[(i + 1) % count]);
            let (low, high) = if a.y <= b.y { (a, b) } else { (b, a) };
            if low.y <= yf && yf < high.y {
                crossings.push(low.x + (yf - low.y) * (high.x - low.x) / (high.y - low.y));
            }
        }
        stepwise_core::sort_by_number(&mut crossings, |&x| x);
        for pair in crossings.chunks_exact(2) {
            let start = pair[0].ceil().max(0.0);
            let end = pair[1].ceil().min(width as f64);
            let mut x = start;
            while x < end {
                pixels.push([x as usize, y]);
                x += 1.0;
            }
        }
    }
    pixels
}

/// Paints polygons one after the other (later ones over earlier ones, the painter's algorithm):
/// `pieces` are (id, projected vertices) in drawing order.
pub fn paint(pieces: &[(usize, Vec<DVec2>)], width: usize, height: usize) -> IdBuffer {
    let mut buffer = IdBuffer::new(width, height);
    for (id, points) in pieces {
        for [x, y] in covered_pixels(points, width, height) {
            buffer.set(x, y, *id as i32);
        }
    }
    buffer
}

/// The colour of polygon `id`.
pub fn face_role(id: usize) -> Role {
    Role::Series((id % 8) as u8)
}

/// The legend of a frame buffer's colours: a cell of each polygon's colour and its name, in a
/// row from `at` across `width` world units (the first eight polygons: the colours repeat).
pub fn polygon_legend(scene: &mut Scene, count: usize, at: DVec2, width: f64) {
    let shown = count.min(8);
    let spacing = (width / shown.max(1) as f64).max(3.0);
    for id in 0..shown {
        let cell = at + DVec2::new(id as f64 * spacing, 0.0);
        scene.push(Shape::Cells {
            cells: vec![[cell.x.round() as i64, cell.y.round() as i64]],
            role: face_role(id),
        });
        scene.text(
            cell + DVec2::new(0.9, 0.0),
            face_name(id),
            Anchor::Left,
            Role::Label,
        );
    }
}

/// A name for polygon `id` in narration and tables: `P0`, `P1`, ...
pub fn face_name(id: usize) -> String {
    format!("P{id}")
}

/// A point of the script's left-handed camera system in the scene's right-handed space: z is
/// mirrored, so that the initial view (looking along the space's -z) is the camera's view along +z
/// with x to the right.
pub fn to_space(p: DVec3) -> DVec3 {
    DVec3::new(p.x, p.y, -p.z)
}

/// Draws the faces in space, translucent in their colours, with their names at their centroids.
pub fn draw_faces(scene: &mut Scene, faces: &[Face]) {
    for face in faces {
        scene.push3(Shape3::Polygon {
            points: face.vertices.iter().copied().map(to_space).collect(),
            role: face_role(face.id),
        });
        let centroid = face.vertices.iter().copied().sum::<DVec3>() / face.vertices.len() as f64;
        scene.push3(Shape3::Text {
            at: to_space(centroid),
            text: face_name(face.id),
            role: Role::Label,
        });
    }
}

/// An id buffer as an image: each polygon's pixels in its colour, pixel (x, y) at world (x, y)
/// shifted by `origin`.
pub fn id_image(buffer: &IdBuffer, origin: DVec2) -> Image {
    let roles = buffer
        .ids
        .iter()
        .map(|id| usize::try_from(*id).ok().map(face_role))
        .collect();
    Image::new(origin, buffer.width, buffer.height, Pixels::Roles(roles))
}

fn gcd(mut a: i64, mut b: i64) -> i64 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    fn face(vertices: &[[f64; 3]]) -> Result<Face, InputError> {
        Face::new("polygons[0]", 0, vertices)
    }

    #[test]
    fn the_scripts_plane_of_p() {
        // Fig. 7.9's P: the plane 15x - 8y - 13z + 6 = 0 up to a factor.
        let p = face(&[[1.0, 1.0, 1.0], [4.0, 5.0, 2.0], [5.0, 2.0, 5.0]]).expect("valid");
        let scale = 15.0 / p.plane.normal.x;
        let n = p.plane.normal * scale;
        assert!((n - DVec3::new(15.0, -8.0, -13.0)).length() < 1e-9, "{n}");
        assert!((p.plane.d * scale - 6.0).abs() < 1e-9);
    }

    #[test]
    fn planes_reduce_to_lowest_terms() {
        let plane = |a: f64, b: f64, c: f64, d: f64| Plane {
            normal: DVec3::new(a, b, c),
            d,
        };
        assert_eq!(
            plane(0.0, 72.0, 72.0, -1296.0).reduced().equation(),
            "y + z - 18 = 0"
        );
        assert_eq!(
            plane(1.25, 5.0, -5.0, -10.0).reduced().equation(),
            "x + 4y - 4z - 8 = 0"
        );
        assert_eq!(
            plane(15.0, -8.0, -13.0, 6.000_000_000_000_001)
                .reduced()
                .equation(),
            "15x - 8y - 13z + 6 = 0"
        );
        let irrational = plane(std::f64::consts::PI, 1.0, 2.0, 3.0);
        assert_eq!(irrational.reduced(), irrational);
    }

    #[test]
    fn bad_polygons_are_named() {
        let error =
            face(&[[0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [2.0, 2.0, 2.0]]).expect_err("refused");
        assert!(error.to_string().contains("degenerate"), "{error}");
        let error = face(&[
            [0.0, 0.0, 0.0],
            [4.0, 0.0, 0.0],
            [4.0, 4.0, 1.0],
            [0.0, 4.0, 0.0],
        ])
        .expect_err("refused");
        assert!(error.to_string().contains("not planar"), "{error}");
        let error = face(&[
            [0.0, 0.0, 0.0],
            [4.0, 2.0, 0.0],
            [0.0, 4.0, 0.0],
            [1.0, 2.0, 0.0],
        ])
        .expect_err("refused");
        assert!(error.to_string().contains("concave"), "{error}");
        let input = SceneInput {
            width: 1000,
            height: 10,
            polygons: vec![],
            viewer: None,
        };
        assert!(
            input
                .faces()
                .expect_err("refused")
                .to_string()
                .contains("width")
        );
    }

    #[test]
    fn covered_pixels_follow_the_span_rule() {
        // A 4 x 3 rectangle from (1, 1): x in 1..5, y in 1..4, exclusive at the top and right.
        let rect = [
            DVec2::new(1.0, 1.0),
            DVec2::new(5.0, 1.0),
            DVec2::new(5.0, 4.0),
            DVec2::new(1.0, 4.0),
        ];
        let pixels = covered_pixels(&rect, 10, 10);
        assert_eq!(pixels.len(), 12);
        assert!(pixels.contains(&[1, 1]) && pixels.contains(&[4, 3]));
        assert!(!pixels.contains(&[5, 1]) && !pixels.contains(&[1, 4]));
        // Clipped to the image.
        assert_eq!(covered_pixels(&rect, 3, 2).len(), 2);
    }

    #[test]
    fn depth_and_containment() {
        let f = face(&[[0.0, 0.0, 2.0], [10.0, 0.0, 2.0], [0.0, 10.0, 12.0]]).expect("valid");
        assert!((f.plane.depth_at(0.0, 5.0).expect("not edge-on") - 7.0).abs() < 1e-9);
        assert!(f.contains_strictly(DVec2::new(2.0, 2.0), 1e-6));
        assert!(!f.contains_strictly(DVec2::new(6.0, 6.0), 1e-6));
        assert!(
            !f.contains_strictly(DVec2::new(0.0, 3.0), 1e-6),
            "on an edge"
        );
    }
}
