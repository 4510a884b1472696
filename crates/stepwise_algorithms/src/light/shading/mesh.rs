//! The meshes the shadings draw, and their normals.
//!
//! A UV sphere (Fig. 8.12): `bands` bands from pole to pole and `sectors` sectors around, the
//! bands at the poles made of triangles, the others of quadrilaterals split into two triangles. A
//! terrain: points triangulated by the Delaunay triangulation of their (x, y) (spade), each
//! triangle turned to face the viewer. Face normals are the cross products of two edges; vertex
//! normals are formed from the faces around each vertex by one of the two rules of 8.2.2 and 8.2.3.
//!
//! Every triangle's vertex order fixes its normal N = (V1 - V0) × (V2 - V0). In the script's
//! left-handed camera system (x right, y up, the view along +z) a triangle that runs clockwise in
//! the image has a normal towards the viewer (negative z): (1, 0, 0) × (0, 1, 0) = (0, 0, 1) points
//! into the screen, and that triangle runs counter-clockwise.

use std::f64::consts::PI;

use spade::{DelaunayTriangulation, Point2, Triangulation};
use stepwise_core::InputError;

use super::NormalRule;
use crate::transform::vector::{add, cross, normalized, sub};

/// How a UV sphere is divided.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SphereGrid {
    /// Bands from pole to pole (at least 2).
    pub bands: usize,
    /// Sectors around the axis (at least 3).
    pub sectors: usize,
}

impl SphereGrid {
    /// The grid with about `polygons` polygons whose polygons are about as tall as wide at the
    /// equator: `sectors = 2 bands`, so `polygons = 2 bands²`.
    pub fn about(polygons: u32) -> Self {
        let wanted = f64::from(polygons.max(6));
        let bands = ((wanted / 2.0).sqrt().round() as usize).max(2);
        let sectors = ((wanted / bands as f64).round() as usize).max(3);
        Self { bands, sectors }
    }

    /// Its polygons: `bands × sectors`.
    pub fn polygons(self) -> usize {
        self.bands * self.sectors
    }

    /// Its triangles: one per polygon in the two polar bands, two per polygon elsewhere.
    pub fn triangles(self) -> usize {
        2 * self.sectors * (self.bands - 1)
    }

    /// Its vertices: the two poles and `bands - 1` rings of `sectors`.
    pub fn vertices(self) -> usize {
        2 + self.sectors * (self.bands - 1)
    }
}

/// The vertices and triangles of a UV sphere about `center` with the poles on the y axis (up in
/// the image). Sector 0 is centred on the side that faces the viewer (-z), so that with an odd
/// number of bands a polygon, not a vertex, sits in the middle of the picture. Every triangle runs
/// clockwise seen from outside: its normal points out.
pub fn sphere(center: [f64; 3], radius: f64, grid: SphereGrid) -> (Vec<[f64; 3]>, Vec<[usize; 3]>) {
    let SphereGrid { bands, sectors } = grid;
    let point = |theta: f64, phi: f64| {
        [
            center[0] + radius * theta.sin() * phi.cos(),
            center[1] + radius * theta.cos(),
            center[2] + radius * theta.sin() * phi.sin(),
        ]
    };
    let mut vertices = Vec::with_capacity(grid.vertices());
    vertices.push([center[0], center[1] + radius, center[2]]);
    for ring in 1..bands {
        let theta = PI * ring as f64 / bands as f64;
        for sector in 0..sectors {
            // φ = -π/2 faces the viewer; sector 0 spans -π/2 ± π/sectors.
            let phi = -PI / 2.0 - PI / sectors as f64 + 2.0 * PI * sector as f64 / sectors as f64;
            vertices.push(point(theta, phi));
        }
    }
    vertices.push([center[0], center[1] - radius, center[2]]);
    let south = vertices.len() - 1;
    let at = |ring: usize, sector: usize| 1 + (ring - 1) * sectors + sector % sectors;
    let mut triangles = Vec::with_capacity(grid.triangles());
    for sector in 0..sectors {
        // Seen from outside on the front, sector + 1 lies to the right and ring + 1 below.
        triangles.push([0, at(1, sector + 1), at(1, sector)]);
    }
    for ring in 1..bands - 1 {
        for sector in 0..sectors {
            let (a, b) = (at(ring, sector), at(ring, sector + 1));
            let (c, d) = (at(ring + 1, sector + 1), at(ring + 1, sector));
            triangles.push([a, b, c]);
            triangles.push([a, c, d]);
        }
    }
    for sector in 0..sectors {
        triangles.push([at(bands - 1, sector), at(bands - 1, sector + 1), south]);
    }
    (vertices, triangles)
}

/// The Delaunay triangulation of the points' (x, y), each triangle in clockwise order in the image
/// so that its normal points towards the viewer; sorted by their vertex indices. Fails, naming
/// `mesh.terrain`, when the points are fewer than 3, repeat an (x, y), or all lie on one line.
#[allow(
    clippy::float_cmp,
    reason = "two points at exactly the same (x, y) cannot both be triangulated"
)]
pub fn terrain(points: &[[f64; 3]]) -> Result<Vec<[usize; 3]>, InputError> {
    for (j, p) in points.iter().enumerate() {
        if let Some(i) = points[..j]
            .iter()
            .position(|q| q[0] == p[0] && q[1] == p[1])
        {
            return Err(InputError::field(
                format!("mesh.terrain[{j}]"),
                format!(
                    "has the same (x, y) as mesh.terrain[{i}]: a terrain has one height per place"
                ),
            ));
        }
    }
    let flat: Vec<Point2<f64>> = points.iter().map(|p| Point2::new(p[0], p[1])).collect();
    let triangulation = DelaunayTriangulation::<Point2<f64>>::bulk_load_stable(flat.clone())
        .map_err(|error| {
            InputError::field("mesh.terrain", format!("cannot be triangulated: {error}"))
        })?;
    let index_of = |p: &Point2<f64>| flat.iter().position(|q| q == p);
    let mut triangles = Vec::new();
    for face in triangulation.inner_faces() {
        let [a, b, c] = face.vertices().map(|v| index_of(v.data()));
        if let (Some(a), Some(b), Some(c)) = (a, b, c) {
            // spade's faces run counter-clockwise in (x, y); reversed, they face the viewer.
            triangles.push([a, c, b]);
        }
    }
    if triangles.is_empty() {
        return Err(InputError::field(
            "mesh.terrain",
            "the points' (x, y) all lie on one line: there is no triangle",
        ));
    }
    // Start each triangle at its smallest index (keeping the order), then sort the list.
    for t in &mut triangles {
        let first = (0..3).min_by_key(|&k| t[k]).unwrap_or(0);
        t.rotate_left(first);
    }
    triangles.sort_unstable();
    Ok(triangles)
}

/// The face normal N_T = (V1 - V0) × (V2 - V0), twice the triangle's area long.
pub fn face_normal(vertices: &[[f64; 3]], [i, j, k]: [usize; 3]) -> [f64; 3] {
    cross(sub(vertices[j], vertices[i]), sub(vertices[k], vertices[i]))
}

/// How one vertex normal was formed.
#[derive(Debug, Clone, PartialEq)]
pub struct VertexNormal {
    /// The triangles at the vertex.
    pub faces: Vec<usize>,
    /// Each triangle's term: its unit normal (rule `faces`) or the cross product of the two edges
    /// leaving the vertex, in the triangle's order (rule `edges`).
    pub terms: Vec<[f64; 3]>,
    /// The sum of the terms.
    pub sum: [f64; 3],
    /// The sum at unit length; zero when the sum is (no triangle, or terms that cancel).
    pub normal: [f64; 3],
}

/// The vertex normals by `rule`: the normalized sum of the unit face normals around each vertex
/// (8.2.2, step 2), or of the cross products of the edges leaving it in each triangle (8.2.3).
pub fn vertex_normals(
    vertices: &[[f64; 3]],
    triangles: &[[usize; 3]],
    face_normals: &[[f64; 3]],
    rule: NormalRule,
) -> Vec<VertexNormal> {
    let mut normals: Vec<VertexNormal> = (0..vertices.len())
        .map(|_| VertexNormal {
            faces: Vec::new(),
            terms: Vec::new(),
            sum: [0.0; 3],
            normal: [0.0; 3],
        })
        .collect();
    for (face, (&triangle, &face_normal)) in triangles.iter().zip(face_normals).enumerate() {
        for corner in 0..3 {
            let here = triangle[corner];
            let term = match rule {
                NormalRule::Faces => normalized(face_normal).unwrap_or([0.0; 3]),
                NormalRule::Edges => {
                    // The two edges leaving the vertex, in the triangle's order: V→next × V→previous.
                    let next = triangle[(corner + 1) % 3];
                    let previous = triangle[(corner + 2) % 3];
                    cross(
                        sub(vertices[next], vertices[here]),
                        sub(vertices[previous], vertices[here]),
                    )
                }
            };
            if let Some(entry) = normals.get_mut(here) {
                entry.faces.push(face);
                entry.terms.push(term);
                entry.sum = add(entry.sum, term);
            }
        }
    }
    for entry in &mut normals {
        entry.normal = normalized(entry.sum).unwrap_or([0.0; 3]);
    }
    normals
}
