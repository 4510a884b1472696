//! The input of the three shadings, its mesh sources and how the editor shows them.

use serde::de::{self, MapAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};
use stepwise_core::DVec2;
use stepwise_core::Edit;
use stepwise_core::edit::{Along, Choice, Editor, Field, Lines, Number, Place};

use super::{MAX_SIDE, MAX_SPHERE_POLYGONS, MIN_SPHERE_POLYGONS, NormalRule, presets};
use crate::light::model::{
    Material, POSITION, PointLight, SINGLE_LIGHT, Specular, edit_light, edit_material,
};
use crate::transform::TRANSFORM_BOUND;

/// A mesh typed in: vertices and triangles of vertex indices (from 0).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TriangleMesh {
    /// The vertices `[x, y, z]`.
    pub vertices: Vec<[f64; 3]>,
    /// The triangles, three vertex indices each, clockwise in the image for a front face.
    pub triangles: Vec<[i64; 3]>,
}

/// A UV sphere.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sphere {
    /// Its centre.
    pub center: [f64; 3],
    /// Its radius (positive).
    pub radius: f64,
    /// About how many polygons approximate it.
    pub polygons: u32,
}

/// `{"sphere": {...}}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SphereSource {
    /// The sphere.
    pub sphere: Sphere,
}

/// `{"terrain": [[x, y, z], ...]}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TerrainSource {
    /// The points; their (x, y) are triangulated, z is the height towards the viewer.
    pub terrain: Vec<[f64; 3]>,
}

/// Where the mesh comes from. Read by its keys (`vertices` and `triangles`, `sphere`, or
/// `terrain`), so that an error inside it names its path (`mesh.sphere.polygons`), which an
/// untagged enum would not.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum MeshSource {
    /// Vertices and triangles typed in.
    Triangles(TriangleMesh),
    /// A UV sphere (Fig. 8.12).
    Sphere(SphereSource),
    /// Points triangulated by Delaunay.
    Terrain(TerrainSource),
}

/// Reads a [`MeshSource`] from the keys present: `vertices` and `triangles`, `sphere`, or
/// `terrain`.
struct MeshVisitor;

impl<'de> Visitor<'de> for MeshVisitor {
    type Value = MeshSource;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(
            "a mesh: {\"vertices\", \"triangles\"}, {\"sphere\": {...}} or {\"terrain\": [...]}",
        )
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<MeshSource, A::Error> {
        const KEYS: &[&str] = &["vertices", "triangles", "sphere", "terrain"];
        let (mut vertices, mut triangles, mut sphere, mut terrain) = (None, None, None, None);
        while let Some(key) = map.next_key::<String>()? {
            match key.as_str() {
                "vertices" => vertices = Some(map.next_value()?),
                "triangles" => triangles = Some(map.next_value()?),
                "sphere" => sphere = Some(map.next_value()?),
                "terrain" => terrain = Some(map.next_value()?),
                other => return Err(de::Error::unknown_field(other, KEYS)),
            }
        }
        match (vertices, triangles, sphere, terrain) {
            (Some(vertices), Some(triangles), None, None) => {
                Ok(MeshSource::Triangles(TriangleMesh {
                    vertices,
                    triangles,
                }))
            }
            (None, None, Some(sphere), None) => Ok(MeshSource::Sphere(SphereSource { sphere })),
            (None, None, None, Some(terrain)) => Ok(MeshSource::Terrain(TerrainSource { terrain })),
            (Some(_), None, None, None) => Err(de::Error::missing_field("triangles")),
            (None, Some(_), None, None) => Err(de::Error::missing_field("vertices")),
            _ => Err(de::Error::custom(
                "give `vertices` and `triangles`, or `sphere`, or `terrain`: one kind of mesh",
            )),
        }
    }
}

impl<'de> Deserialize<'de> for MeshSource {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_map(MeshVisitor)
    }
}

/// The kinds of [`MeshSource`], for the editor's choice.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MeshKind {
    /// A UV sphere.
    Sphere,
    /// A terrain.
    Terrain,
    /// Triangles typed in.
    Triangles,
}

impl Choice for MeshKind {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::Sphere, "UV sphere"),
        (Self::Terrain, "terrain (Delaunay)"),
        (Self::Triangles, "triangles typed in"),
    ];
}

impl MeshSource {
    /// Its kind.
    pub fn kind(&self) -> MeshKind {
        match self {
            Self::Triangles(_) => MeshKind::Triangles,
            Self::Sphere(_) => MeshKind::Sphere,
            Self::Terrain(_) => MeshKind::Terrain,
        }
    }

    /// A mesh of `kind` to start editing from.
    pub fn of_kind(kind: MeshKind) -> Self {
        match kind {
            MeshKind::Sphere => presets::sphere_source([24.0, 24.0, 0.0], 20.0, 24),
            MeshKind::Terrain => presets::terrain_source(),
            MeshKind::Triangles => presets::two_triangles_source(),
        }
    }
}

/// The input of the three shadings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShadingInput {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The mesh.
    pub mesh: MeshSource,
    /// The point light.
    pub light: PointLight,
    /// The surface.
    pub material: Material,
    /// Where the viewer is (the V of the lighting model).
    pub viewer: [f64; 3],
    /// The ambient light I_a.
    #[serde(default)]
    pub ambient: [f64; 3],
    /// Which specular term.
    #[serde(default)]
    pub specular: Specular,
    /// How vertex normals are formed.
    #[serde(default)]
    pub normals: NormalRule,
    /// A pixel `[px, py]` whose lighting equation the table shows (its integer parts); the pixel
    /// where Gouraud and Phong differ most when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inspect: Option<[f64; 2]>,
}

/// The image's sides.
const SIDE: Number = Number::range(1.0, MAX_SIDE as f64).snap(1.0);
/// Mesh coordinates: pixel units, to the half pixel so vertices can sit on pixel centres.
const COORDINATE: Number = Number::range(-TRANSFORM_BOUND, TRANSFORM_BOUND).snap(0.5);
/// Sphere radii.
const RADIUS: Number = Number::range(0.5, TRANSFORM_BOUND).snap(0.5);
/// Sphere polygon counts.
const POLYGONS: Number =
    Number::range(MIN_SPHERE_POLYGONS as f64, MAX_SPHERE_POLYGONS as f64).snap(1.0);
/// The inspected pixel: fine enough that a click lands in the pixel clicked.
const PIXEL: Number = Number::range(0.0, MAX_SIDE as f64).snap(0.01);
/// The viewer's position.
const VIEWER: Number = Number::range(-TRANSFORM_BOUND, TRANSFORM_BOUND).snap(POSITION.snap);

/// A handle at a point's (x, y) on the image.
const ON_IMAGE: Place = Place::Point {
    x: 0,
    y: 1,
    scale: 1.0,
};

/// The triangles as text lines `i j k`.
struct TriangleLines<'a>(&'a mut Vec<[i64; 3]>);

impl Lines for TriangleLines<'_> {
    fn syntax(&self) -> &'static str {
        "i j k  (vertex indices from 0, clockwise in the image for a face towards the viewer)"
    }

    fn lines(&self) -> Vec<String> {
        self.0
            .iter()
            .map(|[i, j, k]| format!("{i} {j} {k}"))
            .collect()
    }

    fn set_lines(&mut self, lines: &[&str]) -> Result<(), String> {
        let mut triangles = Vec::new();
        for (number, line) in lines.iter().enumerate() {
            let line = line.trim();
            if line.is_empty() {
                continue;
            }
            let indices: Option<Vec<i64>> = line
                .split(|c: char| c.is_whitespace() || c == ',')
                .filter(|word| !word.is_empty())
                .map(|word| word.parse().ok())
                .collect();
            match indices.as_deref() {
                Some(&[i, j, k]) => triangles.push([i, j, k]),
                _ => {
                    return Err(format!(
                        "line {}: `{line}` is not three vertex indices `i j k`",
                        number + 1
                    ));
                }
            }
        }
        *self.0 = triangles;
        Ok(())
    }
}

fn edit_mesh(e: &mut dyn Editor, mesh: &mut MeshSource) {
    let mut kind = mesh.kind();
    e.choose(&Field::new("mesh", "mesh"), &mut kind);
    if kind != mesh.kind() {
        *mesh = MeshSource::of_kind(kind);
    }
    match mesh {
        MeshSource::Triangles(typed) => {
            e.polygon_3d(
                &Field::new("mesh.vertices", "vertices V1, V2, ...")
                    .key("mv")
                    .placed(Place::Vertices { prefix: "V" }),
                &mut typed.vertices,
                &COORDINATE,
            );
            e.lines(
                &Field::new("mesh.triangles", "triangles (index 0 is V1)").key("mt"),
                &mut TriangleLines(&mut typed.triangles),
            );
        }
        MeshSource::Sphere(SphereSource { sphere }) => {
            e.reals(
                &Field::new("mesh.sphere.center", "sphere centre")
                    .key("sc")
                    .placed(ON_IMAGE),
                &mut sphere.center,
                &COORDINATE,
            );
            let origin = DVec2::new(sphere.center[0], sphere.center[1]);
            e.real(
                &Field::new("mesh.sphere.radius", "radius")
                    .key("sr")
                    .placed(Place::Length {
                        origin,
                        along: Along::X,
                    }),
                &mut sphere.radius,
                &RADIUS,
            );
            let mut polygons = sphere.polygons;
            e.size(
                &Field::new("mesh.sphere.polygons", "about N polygons").key("sn"),
                &mut polygons,
                &POLYGONS,
            );
            sphere.polygons = polygons;
        }
        MeshSource::Terrain(TerrainSource { terrain }) => {
            e.polygon_3d(
                &Field::new("mesh.terrain", "terrain points V1, V2, ...")
                    .key("tp")
                    .placed(Place::Vertices { prefix: "V" }),
                terrain,
                &COORDINATE,
            );
        }
    }
}

impl Edit for ShadingInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.size(
            &Field::new("width", "image width").key("w"),
            &mut self.width,
            &SIDE,
        );
        e.size(
            &Field::new("height", "image height").key("h"),
            &mut self.height,
            &SIDE,
        );
        edit_mesh(e, &mut self.mesh);
        edit_light(e, &SINGLE_LIGHT, &mut self.light, Some((ON_IMAGE, 0)));
        edit_material(e, &mut self.material);
        e.reals(
            &Field::new("viewer", "viewer").key("eye"),
            &mut self.viewer,
            &VIEWER,
        );
        e.reals(
            &Field::new("ambient", "ambient light I_a")
                .key("ia")
                .colour(),
            &mut self.ambient,
            &crate::light::model::COLOUR,
        );
        e.choose(
            &Field::new("specular", "specular term")
                .key("spec")
                .omit_first(),
            &mut self.specular,
        );
        e.choose(
            &Field::new("normals", "vertex normals").omit_first(),
            &mut self.normals,
        );
        e.option(
            &Field::new("inspect", "inspected pixel")
                .key("at")
                .placed(ON_IMAGE)
                .picked_by_click(),
            &mut self.inspect,
            || [0.0, 0.0],
            |e, field, pixel| e.reals(field, pixel, &PIXEL),
        );
    }
}
