//! Shading (script 8.2): where the lighting model of 8.1 is evaluated on a mesh of triangles.
//!
//! - Flat shading (8.2.1) evaluates it once per triangle, at the centroid with the face normal.
//! - Gouraud shading (8.2.2) evaluates it at the vertices with their vertex normals and
//!   interpolates the intensities along the edges and then along each span.
//! - Phong shading (8.2.3) interpolates the vertex normals the same way, normalizes the result at
//!   every pixel and evaluates the model there.
//!
//! The camera is chapter 7's: left-handed, x to the right, y up, the view along +z, a smaller z
//! nearer; the image is the orthographic projection onto xy, pixel `(x, y)` sampled at its centre
//! `(x + 0.5, y + 0.5)`. A triangle whose normal N = (V1 - V0) × (V2 - V0) has N · (0, 0, 1) >= 0
//! turns away from the viewer (or is seen edge-on) and is culled; the others are scan-converted
//! into one depth buffer, so the nearest triangle shows at each pixel. The viewer's position is
//! the point V of the lighting model (its direction differs from point to point).
//!
//! Every evaluation of the model goes through [`crate::light::model::evaluate`], so the numbers
//! agree with `light.phong`'s. The intensities are not clamped (the output is the model's); the
//! pictures clamp them to 1 for display.
//!
//! Input: `{"width", "height", "mesh", "light", "material", "viewer"}` and optionally `"ambient"`,
//! `"specular"`, `"normals"` (`faces` or `edges`) and `"inspect"` (a pixel whose lighting
//! equation the table shows). The mesh is `{"vertices": [[x, y, z], ...], "triangles": [[i, j, k],
//! ...]}`, a UV sphere `{"sphere": {"center", "radius", "polygons"}}` or a terrain `{"terrain":
//! [[x, y, z], ...]}` (Delaunay-triangulated over (x, y)).

mod fixed;
mod input;
mod listing;
pub mod mesh;
pub mod presets;
mod run;
pub mod scan;
mod scene;

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_mesh;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::Choice;
use stepwise_core::{AlgorithmSpec, InputError, Listing, Meta};

use super::model::{Material, PointLight, Specular, check_unit};
use crate::trace::TraceStepper;
use crate::transform::vector::{cross, length};
use crate::transform::{check_components, check_value};
pub use input::{
    MeshKind, MeshSource, ShadingInput, Sphere, SphereSource, TerrainSource, TriangleMesh,
};
use mesh::SphereGrid;
pub use run::ShadeState;

/// The largest image side.
pub const MAX_SIDE: u32 = 96;
/// The most vertices a mesh may have.
pub const MAX_VERTICES: usize = 300;
/// The most triangles a mesh may have.
pub const MAX_TRIANGLES: usize = 600;
/// The fewest polygons a sphere may ask for (2 bands of 3 sectors).
pub const MIN_SPHERE_POLYGONS: u32 = 6;
/// The most polygons a sphere may ask for.
pub const MAX_SPHERE_POLYGONS: u32 = 300;
/// The most terrain points.
pub const MAX_TERRAIN_POINTS: usize = 64;
/// The most steps a run may take; beyond, the input is refused (naming `mesh`).
pub const MAX_STEPS: usize = 40_000;

/// How vertex normals are formed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NormalRule {
    /// The normalized sum of the unit normals of the triangles at the vertex (8.2.2, step 2).
    #[default]
    Faces,
    /// The normalized sum of the cross products of the edges leaving the vertex, one pair per
    /// triangle (8.2.3): each triangle weighs as much as its area.
    Edges,
}

impl Choice for NormalRule {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::Faces, "sum of unit face normals"),
        (Self::Edges, "sum of edge cross products"),
    ];
}

/// Which of the three shadings runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Once per triangle (8.2.1).
    Flat,
    /// Intensities at the vertices, interpolated (8.2.2).
    Gouraud,
    /// Normals interpolated, the model at every pixel (8.2.3).
    Phong,
}

impl Mode {
    /// The name narration uses.
    pub fn name(self) -> &'static str {
        match self {
            Self::Flat => "flat",
            Self::Gouraud => "Gouraud",
            Self::Phong => "Phong",
        }
    }
}

/// Where a validated mesh came from, for the narration.
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    /// Typed in.
    Typed,
    /// A UV sphere asked for with about `asked` polygons.
    Sphere {
        /// The polygons asked for.
        asked: u32,
        /// The grid made.
        grid: SphereGrid,
    },
    /// A terrain's points.
    Terrain,
}

/// A validated input: the mesh generated, the options resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct Prepared {
    /// Image width.
    pub width: usize,
    /// Image height.
    pub height: usize,
    /// The vertices.
    pub vertices: Vec<[f64; 3]>,
    /// The triangles.
    pub triangles: Vec<[usize; 3]>,
    /// Where they came from.
    pub source: Source,
    /// The light.
    pub light: PointLight,
    /// The material.
    pub material: Material,
    /// The viewer.
    pub viewer: [f64; 3],
    /// The ambient light.
    pub ambient: [f64; 3],
    /// The specular term.
    pub specular: Specular,
    /// The vertex-normal rule.
    pub normals: NormalRule,
    /// The pixel to inspect, if given.
    pub inspect: Option<[usize; 2]>,
}

/// Checks a list of vertices (count and components), naming `field[i][j]`.
fn check_vertices(
    field: &str,
    vertices: &[[f64; 3]],
    fewest: usize,
    most: usize,
) -> Result<(), InputError> {
    if vertices.len() < fewest {
        return Err(InputError::field(
            field,
            format!("give at least {fewest} points, not {}", vertices.len()),
        ));
    }
    if vertices.len() > most {
        return Err(InputError::field(
            field,
            format!("{} points is more than the {most} allowed", vertices.len()),
        ));
    }
    for (i, vertex) in vertices.iter().enumerate() {
        check_components(&format!("{field}[{i}]"), vertex)?;
    }
    Ok(())
}

/// Whether the triangle has (nearly) no area: its cross product is tiny against its longest
/// edge squared.
pub fn degenerate(vertices: &[[f64; 3]], [i, j, k]: [usize; 3]) -> bool {
    let (a, b, c) = (vertices[i], vertices[j], vertices[k]);
    let d = |p: [f64; 3], q: [f64; 3]| length([p[0] - q[0], p[1] - q[1], p[2] - q[2]]);
    let longest = d(a, b).max(d(b, c)).max(d(c, a));
    let n = cross(
        [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
        [c[0] - a[0], c[1] - a[1], c[2] - a[2]],
    );
    longest == 0.0 || length(n) <= 1e-9 * longest * longest
}

fn typed_triangles(mesh: &TriangleMesh) -> Result<Vec<[usize; 3]>, InputError> {
    check_vertices("mesh.vertices", &mesh.vertices, 3, MAX_VERTICES)?;
    let count = mesh.triangles.len();
    if count == 0 {
        return Err(InputError::field(
            "mesh.triangles",
            "give at least one triangle",
        ));
    }
    if count > MAX_TRIANGLES {
        return Err(InputError::field(
            "mesh.triangles",
            format!("{count} triangles is more than the {MAX_TRIANGLES} allowed"),
        ));
    }
    let n = mesh.vertices.len();
    let mut triangles = Vec::with_capacity(count);
    for (i, triangle) in mesh.triangles.iter().enumerate() {
        let mut indices = [0; 3];
        for (j, index) in triangle.iter().enumerate() {
            indices[j] = usize::try_from(*index)
                .ok()
                .filter(|index| *index < n)
                .ok_or_else(|| {
                    InputError::field(
                        format!("mesh.triangles[{i}][{j}]"),
                        format!(
                            "vertex index {index} is out of range: there are {n} vertices, 0 to {}",
                            n - 1
                        ),
                    )
                })?;
        }
        let [a, b, c] = indices;
        if a == b || b == c || c == a {
            return Err(InputError::field(
                format!("mesh.triangles[{i}]"),
                format!("[{a}, {b}, {c}] uses a vertex twice: a triangle needs three"),
            ));
        }
        if degenerate(&mesh.vertices, indices) {
            return Err(InputError::field(
                format!("mesh.triangles[{i}]"),
                "is degenerate: its vertices lie on one line, so it has no area",
            ));
        }
        triangles.push(indices);
    }
    Ok(triangles)
}

impl ShadingInput {
    /// Validates every field (naming it) and generates the mesh.
    pub fn prepared(&self) -> Result<Prepared, InputError> {
        for (field, value) in [("width", self.width), ("height", self.height)] {
            if value == 0 || value > MAX_SIDE {
                return Err(InputError::field(
                    field,
                    format!("{value} is outside 1..={MAX_SIDE}: the run steps through every pixel"),
                ));
            }
        }
        let (vertices, triangles, source) = match &self.mesh {
            MeshSource::Triangles(mesh) => {
                let triangles = typed_triangles(mesh)?;
                (mesh.vertices.clone(), triangles, Source::Typed)
            }
            MeshSource::Sphere(SphereSource { sphere }) => {
                check_components("mesh.sphere.center", &sphere.center)?;
                check_value("mesh.sphere.radius", sphere.radius)?;
                if sphere.radius <= 0.0 {
                    return Err(InputError::field(
                        "mesh.sphere.radius",
                        format!("{} is not positive: a sphere needs a radius", sphere.radius),
                    ));
                }
                if !(MIN_SPHERE_POLYGONS..=MAX_SPHERE_POLYGONS).contains(&sphere.polygons) {
                    return Err(InputError::field(
                        "mesh.sphere.polygons",
                        format!(
                            "{} is outside {MIN_SPHERE_POLYGONS}..={MAX_SPHERE_POLYGONS}",
                            sphere.polygons
                        ),
                    ));
                }
                let grid = SphereGrid::about(sphere.polygons);
                let (vertices, triangles) = mesh::sphere(sphere.center, sphere.radius, grid);
                let source = Source::Sphere {
                    asked: sphere.polygons,
                    grid,
                };
                (vertices, triangles, source)
            }
            MeshSource::Terrain(TerrainSource { terrain }) => {
                check_vertices("mesh.terrain", terrain, 3, MAX_TERRAIN_POINTS)?;
                let triangles = mesh::terrain(terrain)?;
                if let Some(t) = triangles.iter().find(|t| degenerate(terrain, **t)) {
                    return Err(InputError::field(
                        "mesh.terrain",
                        format!(
                            "the points V{}, V{}, V{} make a triangle of no area: move one of them",
                            t[0] + 1,
                            t[1] + 1,
                            t[2] + 1
                        ),
                    ));
                }
                (terrain.clone(), triangles, Source::Terrain)
            }
        };
        self.light.validated("light")?;
        self.material.validated()?;
        check_components("viewer", &self.viewer)?;
        check_unit("ambient", &self.ambient)?;
        let inspect = match self.inspect {
            None => None,
            Some(pixel) => {
                let mut at = [0; 2];
                for (axis, (value, side)) in pixel.iter().zip([self.width, self.height]).enumerate()
                {
                    if !value.is_finite() || *value < 0.0 || *value >= f64::from(side) {
                        return Err(InputError::field(
                            format!("inspect[{axis}]"),
                            format!("{value} is outside the image, 0 to {side}"),
                        ));
                    }
                    at[axis] = value.floor() as usize;
                }
                Some(at)
            }
        };
        Ok(Prepared {
            width: self.width as usize,
            height: self.height as usize,
            vertices,
            triangles,
            source,
            light: self.light,
            material: self.material,
            viewer: self.viewer,
            ambient: self.ambient,
            specular: self.specular,
            normals: self.normals,
            inspect,
        })
    }
}

/// A phase of the run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// 1: the face normals and the back-face test.
    FaceNormals,
    /// 2: the vertex normals.
    VertexNormals,
    /// 3: the lighting model at the vertices (Gouraud) or the faces (flat).
    Lighting,
    /// 4: the scan conversion.
    Scan,
}

/// What a run writes.
#[derive(Debug, Clone, PartialEq)]
pub enum ShadeItem {
    /// A face normal (unnormalized) and whether the face is drawn.
    FaceNormal {
        /// The triangle.
        face: usize,
        /// N_T.
        normal: [f64; 3],
        /// Whether it faces the viewer.
        front: bool,
    },
    /// A vertex normal.
    VertexNormal {
        /// The vertex.
        vertex: usize,
        /// N_V at unit length (zero if undefined).
        normal: [f64; 3],
    },
    /// The model at a vertex (Gouraud).
    VertexIntensity {
        /// The vertex.
        vertex: usize,
        /// I_V.
        intensity: [f64; 3],
    },
    /// The model at a face's centroid (flat).
    FaceIntensity {
        /// The triangle.
        face: usize,
        /// I_T.
        intensity: [f64; 3],
    },
    /// A pixel written (a later write to the same pixel replaces it).
    Pixel {
        /// Column.
        x: usize,
        /// Row.
        y: usize,
        /// Its intensity.
        intensity: [f64; 3],
    },
    /// A phase ended; `count` items of it were written (vertices or faces).
    Completed {
        /// The phase.
        phase: Phase,
        /// The number of vertices or faces it covers.
        count: usize,
    },
    /// The run ended.
    Finished,
}

/// Picks an item's index and triple for one output list.
type Pick<'a> = &'a dyn Fn(&ShadeItem) -> Option<(usize, [f64; 3])>;

/// The output as of `items`: every field null until its phase is complete.
pub fn output(mode: Mode, input: &ShadingInput, items: &[ShadeItem]) -> Value {
    let completed = |wanted: Phase| {
        items.iter().find_map(|item| match item {
            ShadeItem::Completed { phase, count } if *phase == wanted => Some(*count),
            _ => None,
        })
    };
    let listed = |count: usize, pick: Pick<'_>| {
        let mut values = vec![Value::Null; count];
        for (index, value) in items.iter().filter_map(pick) {
            if let Some(slot) = values.get_mut(index) {
                *slot = json!(value);
            }
        }
        Value::Array(values)
    };
    let vertex_normals = completed(Phase::VertexNormals).map_or(Value::Null, |count| {
        listed(count, &|item| match item {
            ShadeItem::VertexNormal { vertex, normal } => Some((*vertex, *normal)),
            _ => None,
        })
    });
    let lighting = completed(Phase::Lighting);
    let finished = items.last() == Some(&ShadeItem::Finished);
    let image = if finished {
        let (width, height) = (input.width as usize, input.height as usize);
        let mut pixels: Vec<Option<[f64; 3]>> = vec![None; width * height];
        for item in items {
            if let ShadeItem::Pixel { x, y, intensity } = item
                && *x < width
                && *y < height
            {
                pixels[y * width + x] = Some(*intensity);
            }
        }
        let rows: Vec<Value> = pixels.chunks(width.max(1)).map(|row| json!(row)).collect();
        Value::Array(rows)
    } else {
        Value::Null
    };
    let mut out = serde_json::Map::new();
    out.insert("vertex_normals".to_owned(), vertex_normals);
    match mode {
        Mode::Gouraud => {
            let intensities = lighting.map_or(Value::Null, |count| {
                listed(count, &|item| match item {
                    ShadeItem::VertexIntensity { vertex, intensity } => Some((*vertex, *intensity)),
                    _ => None,
                })
            });
            out.insert("vertex_intensity".to_owned(), intensities);
        }
        Mode::Flat => {
            let intensities = lighting.map_or(Value::Null, |count| {
                listed(count, &|item| match item {
                    ShadeItem::FaceIntensity { face, intensity } => Some((*face, *intensity)),
                    _ => None,
                })
            });
            out.insert("face_intensity".to_owned(), intensities);
        }
        Mode::Phong => {}
    }
    out.insert("image".to_owned(), image);
    Value::Object(out)
}

/// Validates the input and records the run of `mode`.
fn start(mode: Mode, input: &ShadingInput) -> Result<TraceStepper<ShadeState>, InputError> {
    let prepared = input.prepared()?;
    let fixed = fixed::Fixed::new(mode, prepared);
    if fixed.total_steps > MAX_STEPS {
        return Err(InputError::field(
            "mesh",
            format!(
                "the run would take {} steps, more than the {MAX_STEPS} allowed: use fewer or \
                 smaller triangles, or a smaller image",
                fixed.total_steps
            ),
        ));
    }
    Ok(run::record(&std::rc::Rc::new(fixed)))
}

/// The registry entry of flat shading (8.2.1).
pub struct Flat;
/// The registry entry of Gouraud shading (8.2.2).
pub struct Gouraud;
/// The registry entry of Phong shading (8.2.3).
pub struct PhongShading;

impl AlgorithmSpec for Flat {
    type Input = ShadingInput;
    type Stepper = TraceStepper<ShadeState>;

    const META: Meta = Meta {
        id: "shade.flat",
        title: "Flat shading",
        section: "8.2.1",
        chapter: crate::chapters::LIGHTING,
    };

    fn example_input() -> ShadingInput {
        presets::coarse_sphere()
    }

    fn presets() -> Vec<(&'static str, ShadingInput)> {
        presets::all()
    }

    fn listing(_input: &ShadingInput) -> Listing {
        listing::FlatLine::LISTING
    }

    fn stepper(input: &ShadingInput) -> Result<Self::Stepper, InputError> {
        start(Mode::Flat, input)
    }

    fn output(input: &ShadingInput, items: &[ShadeItem]) -> Value {
        output(Mode::Flat, input, items)
    }
}

impl AlgorithmSpec for Gouraud {
    type Input = ShadingInput;
    type Stepper = TraceStepper<ShadeState>;

    const META: Meta = Meta {
        id: "shade.gouraud",
        title: "Gouraud shading",
        section: "8.2.2",
        chapter: crate::chapters::LIGHTING,
    };

    fn example_input() -> ShadingInput {
        presets::coarse_sphere()
    }

    fn presets() -> Vec<(&'static str, ShadingInput)> {
        presets::all()
    }

    fn listing(_input: &ShadingInput) -> Listing {
        listing::GouraudLine::LISTING
    }

    fn stepper(input: &ShadingInput) -> Result<Self::Stepper, InputError> {
        start(Mode::Gouraud, input)
    }

    fn output(input: &ShadingInput, items: &[ShadeItem]) -> Value {
        output(Mode::Gouraud, input, items)
    }
}

impl AlgorithmSpec for PhongShading {
    type Input = ShadingInput;
    type Stepper = TraceStepper<ShadeState>;

    const META: Meta = Meta {
        id: "shade.phong",
        title: "Phong shading",
        section: "8.2.3",
        chapter: crate::chapters::LIGHTING,
    };

    fn example_input() -> ShadingInput {
        presets::coarse_sphere()
    }

    fn presets() -> Vec<(&'static str, ShadingInput)> {
        presets::all()
    }

    fn listing(_input: &ShadingInput) -> Listing {
        listing::PhongLine::LISTING
    }

    fn stepper(input: &ShadingInput) -> Result<Self::Stepper, InputError> {
        start(Mode::Phong, input)
    }

    fn output(input: &ShadingInput, items: &[ShadeItem]) -> Value {
        output(Mode::Phong, input, items)
    }
}
