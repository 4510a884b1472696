//! Closed polyhedra for the hidden-line algorithms (script 7.1): the presets, and a validated mesh
//! that knows which faces meet at each edge.
//!
//! A face's outward side is the one its Newell normal points to (the usual cross-product formula
//! applied to the vertex order). In the script's left-handed view (x right, y up, z into the screen)
//! such a face looks clockwise from outside. A mesh is accepted when every face is a valid
//! [`Face`], every edge is used by exactly two faces running it in opposite directions (closed,
//! consistently oriented), each solid encloses a positive volume (oriented outward), and no edge
//! passes through a face (no solid penetrates another or itself). Vertices are identified by their
//! exact coordinates.

use serde::{Deserialize, Serialize};
use stepwise_core::{DVec3, InputError};

use super::{Face, PolygonSpec};

/// The most faces a mesh may have.
pub const MAX_FACES: usize = 512;

/// The most face corners (vertices counted once per face) a mesh may have.
pub const MAX_CORNERS: usize = 4096;

/// A built-in set of solids.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Polyhedron {
    /// The cube `[-1, 1]^3`.
    Cube,
    /// The regular icosahedron with vertices `(0, ±1, ±φ)` and their cyclic permutations.
    Icosahedron,
    /// Three turned boxes at different depths, the nearest hiding parts of the others.
    Boxes,
    /// An L-shaped prism, turned so that one arm hides part of the other (not convex).
    LBlock,
}

impl stepwise_core::edit::Choice for Polyhedron {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::Cube, "cube"),
        (Self::Icosahedron, "icosahedron"),
        (Self::Boxes, "boxes"),
        (Self::LBlock, "L-block"),
    ];
}

/// The solid of the polyhedron inputs: a built-in one (`solid`) or faces of one's own (`faces`).
pub fn edit_solid(
    e: &mut dyn stepwise_core::edit::Editor,
    polyhedron: &mut Option<Polyhedron>,
    faces: &mut Option<Vec<PolygonSpec>>,
) {
    use stepwise_core::edit::Field;
    e.option(
        &Field::new("polyhedron", "solid").key("solid"),
        polyhedron,
        || Polyhedron::Cube,
        |e, field, solid| {
            e.choose(field, solid);
        },
    );
    e.option(
        &Field::new("faces", "faces").key("faces"),
        faces,
        Vec::new,
        |e, field, faces| {
            super::edit_polygon_specs(e, field, faces);
        },
    );
}

impl Polyhedron {
    /// Every preset, in menu order.
    pub const ALL: [Self; 4] = [Self::Cube, Self::Icosahedron, Self::Boxes, Self::LBlock];

    /// The name used in the input.
    pub fn name(self) -> &'static str {
        match self {
            Self::Cube => "cube",
            Self::Icosahedron => "icosahedron",
            Self::Boxes => "boxes",
            Self::LBlock => "l_block",
        }
    }

    /// The faces, oriented outward.
    pub fn faces(self) -> Vec<PolygonSpec> {
        match self {
            Self::Cube => cuboid([0.0; 3], [1.0; 3], [0.0; 3]),
            Self::Icosahedron => icosahedron(),
            Self::Boxes => {
                let mut faces = cuboid([0.0, 0.0, 12.0], [3.2, 2.2, 1.6], [0.55, 0.45, 0.12]);
                faces.extend(cuboid([1.8, 2.1, 2.0], [1.4, 1.2, 1.5], [-0.6, 0.5, 0.05]));
                faces.extend(cuboid([-0.5, 3.4, 6.5], [1.1, 1.9, 1.2], [0.35, -0.4, 0.3]));
                faces
            }
            Self::LBlock => l_block([0.0, 0.0, 0.0], [0.46, 0.34, 0.0]),
        }
    }
}

/// Turns `offset` by `angles = [yaw, pitch, roll]`: about y, then x, then z.
fn turn(offset: DVec3, [yaw, pitch, roll]: [f64; 3]) -> DVec3 {
    let (s, c) = yaw.sin_cos();
    let p = DVec3::new(
        c * offset.x + s * offset.z,
        offset.y,
        -s * offset.x + c * offset.z,
    );
    let (s, c) = pitch.sin_cos();
    let p = DVec3::new(p.x, c * p.y - s * p.z, s * p.y + c * p.z);
    let (s, c) = roll.sin_cos();
    DVec3::new(c * p.x - s * p.y, s * p.x + c * p.y, p.z)
}

fn spec(points: &[DVec3]) -> PolygonSpec {
    PolygonSpec {
        vertices: points.iter().map(DVec3::to_array).collect(),
    }
}

/// The six faces of a box with half-sides `half` along its own axes, turned about its centre
/// `center` by `angles = [yaw, pitch, roll]` (radians: about y, then x, then z), oriented outward.
pub fn cuboid(center: [f64; 3], half: [f64; 3], angles: [f64; 3]) -> Vec<PolygonSpec> {
    let center = DVec3::from_array(center);
    let half = DVec3::from_array(half);
    let mut faces = Vec::with_capacity(6);
    for axis in 0..3 {
        for sign in [1.0, -1.0] {
            // The other two axes, in the order that makes the formula normal point along `sign`.
            let (u, v) = if sign > 0.0 {
                ((axis + 1) % 3, (axis + 2) % 3)
            } else {
                ((axis + 2) % 3, (axis + 1) % 3)
            };
            let corner = |a: f64, b: f64| {
                let mut p = DVec3::ZERO;
                p[axis] = sign * half[axis];
                p[u] = a * half[u];
                p[v] = b * half[v];
                center + turn(p, angles)
            };
            faces.push(spec(&[
                corner(-1.0, -1.0),
                corner(1.0, -1.0),
                corner(1.0, 1.0),
                corner(-1.0, 1.0),
            ]));
        }
    }
    faces
}

/// The regular icosahedron of edge 2: its 20 faces are the triples of vertices at distance 2 from
/// each other, each oriented so that its normal points away from the centre.
fn icosahedron() -> Vec<PolygonSpec> {
    let phi = f64::midpoint(1.0, 5.0_f64.sqrt());
    let mut points = Vec::with_capacity(12);
    for a in [1.0, -1.0] {
        for b in [phi, -phi] {
            points.push(DVec3::new(0.0, a, b));
            points.push(DVec3::new(a, b, 0.0));
            points.push(DVec3::new(b, 0.0, a));
        }
    }
    let adjacent = |i: usize, j: usize| (points[i].distance_squared(points[j]) - 4.0).abs() < 1e-9;
    let mut faces = Vec::with_capacity(20);
    for i in 0..points.len() {
        for j in i + 1..points.len() {
            for k in j + 1..points.len() {
                if adjacent(i, j) && adjacent(j, k) && adjacent(i, k) {
                    let (a, b, c) = (points[i], points[j], points[k]);
                    let outward = (b - a).cross(c - a).dot(a + b + c) > 0.0;
                    faces.push(spec(&if outward { [a, b, c] } else { [a, c, b] }));
                }
            }
        }
    }
    faces
}

/// An L-shaped prism (an upright arm on a foot, 3 units each way, 1 thick, 1.2 deep), turned by
/// `angles` about the inner corner and moved to `at`. The two L-shaped caps are split into two
/// convex pieces each along the diagonal from the outer to the inner corner.
pub fn l_block(at: [f64; 3], angles: [f64; 3]) -> Vec<PolygonSpec> {
    // Counter-clockwise in xy; the inner corner is (1, 1).
    let outline = [
        [0.0, 0.0],
        [3.0, 0.0],
        [3.0, 1.0],
        [1.0, 1.0],
        [1.0, 3.0],
        [0.0, 3.0],
    ];
    let depth = 1.2;
    let at = DVec3::from_array(at);
    let place = |[x, y]: [f64; 2], z: f64| at + turn(DVec3::new(x - 1.0, y - 1.0, z), angles);
    let mut faces = Vec::with_capacity(10);
    for i in 0..outline.len() {
        let (p, q) = (outline[i], outline[(i + 1) % outline.len()]);
        faces.push(spec(&[
            place(p, 0.0),
            place(q, 0.0),
            place(q, depth),
            place(p, depth),
        ]));
    }
    let pieces: [&[usize]; 2] = [&[0, 1, 2, 3], &[0, 3, 4, 5]];
    for piece in pieces {
        // The far cap keeps the counter-clockwise order (normal +z), the near one is reversed.
        let far: Vec<DVec3> = piece.iter().map(|&i| place(outline[i], depth)).collect();
        let near: Vec<DVec3> = piece
            .iter()
            .rev()
            .map(|&i| place(outline[i], 0.0))
            .collect();
        faces.push(spec(&far));
        faces.push(spec(&near));
    }
    faces
}

/// The mesh an input describes: a preset or custom faces, exactly one of the two.
pub fn mesh_of(
    polyhedron: Option<Polyhedron>,
    faces: Option<&[PolygonSpec]>,
) -> Result<Mesh, InputError> {
    match (polyhedron, faces) {
        (Some(_), Some(_)) => Err(InputError::field(
            "faces",
            "give either `polyhedron` or `faces`, not both",
        )),
        (Some(preset), None) => Mesh::new("polyhedron", &preset.faces()),
        (None, Some(faces)) => Mesh::new("faces", faces),
        (None, None) => Err(InputError::field(
            "polyhedron",
            "is missing: give a preset (cube, icosahedron, boxes, l_block) or your own `faces`",
        )),
    }
}

/// An edge of a mesh: its two vertices and the two faces that meet there.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MeshEdge {
    /// Vertex indices; `faces[0]` runs from `ends[0]` to `ends[1]`, `faces[1]` the other way.
    pub ends: [usize; 2],
    /// The faces on either side.
    pub faces: [usize; 2],
}

/// A validated set of closed, outward-oriented, non-penetrating polyhedra.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// The faces; their planes' normals point outward.
    pub faces: Vec<Face>,
    /// The distinct vertices.
    pub points: Vec<DVec3>,
    /// Each face's vertices as indices into `points`, in the face's order.
    pub corners: Vec<Vec<usize>>,
    /// Every edge once, in order of first use.
    pub edges: Vec<MeshEdge>,
    /// Which solid (connected set of faces) each face belongs to, numbered from 0.
    pub solid_of_face: Vec<usize>,
    /// How many solids there are.
    pub solids: usize,
}

/// The faces using an edge, in either direction.
#[derive(Debug, Clone, Copy, Default)]
struct Uses {
    up: Option<usize>,
    down: Option<usize>,
}

/// A key identifying a point by its exact coordinates (-0 and 0 alike).
fn point_key(p: [f64; 3]) -> [u64; 3] {
    p.map(|v| if v == 0.0 { 0 } else { v.to_bits() })
}

fn join(parent: &mut [usize], a: usize, b: usize) {
    let (ra, rb) = (root(parent, a), root(parent, b));
    if ra != rb {
        parent[ra.max(rb)] = ra.min(rb);
    }
}

fn root(parent: &mut [usize], mut a: usize) -> usize {
    while parent[a] != a {
        parent[a] = parent[parent[a]];
        a = parent[a];
    }
    a
}

impl Mesh {
    /// Validates `polygons` as closed polyhedra, naming `field` (e.g. `faces`) in errors.
    pub fn new(field: &str, polygons: &[PolygonSpec]) -> Result<Self, InputError> {
        if polygons.len() < 4 {
            return Err(InputError::field(
                field,
                format!(
                    "a closed polyhedron needs at least 4 faces, not {}",
                    polygons.len()
                ),
            ));
        }
        if polygons.len() > MAX_FACES {
            return Err(InputError::field(
                field,
                format!(
                    "{} faces is more than the {MAX_FACES} allowed",
                    polygons.len()
                ),
            ));
        }
        let corner_count: usize = polygons.iter().map(|p| p.vertices.len()).sum();
        if corner_count > MAX_CORNERS {
            return Err(InputError::field(
                field,
                format!("{corner_count} face corners is more than the {MAX_CORNERS} allowed"),
            ));
        }
        let mut faces = Vec::with_capacity(polygons.len());
        // Distinct points by their exact coordinates, sorted for a binary search.
        let mut ids: Vec<([u64; 3], usize)> = Vec::new();
        let mut points = Vec::new();
        let mut corners = Vec::with_capacity(polygons.len());
        for (index, polygon) in polygons.iter().enumerate() {
            let name = format!("{field}[{index}]");
            faces.push(Face::new(&name, index, &polygon.vertices)?);
            let mut face_corners = Vec::with_capacity(polygon.vertices.len());
            for vertex in &polygon.vertices {
                let key = point_key(*vertex);
                let id = match ids.binary_search_by(|(known, _)| known.cmp(&key)) {
                    Ok(at) => ids[at].1,
                    Err(at) => {
                        points.push(DVec3::from_array(*vertex));
                        ids.insert(at, (key, points.len() - 1));
                        points.len() - 1
                    }
                };
                if face_corners.contains(&id) {
                    return Err(InputError::field(
                        format!("{name}.vertices"),
                        "repeats a vertex: every corner of a face must be distinct",
                    ));
                }
                face_corners.push(id);
            }
            corners.push(face_corners);
        }
        let edges = Self::match_edges(field, &corners, &points)?;
        let mut parent: Vec<usize> = (0..faces.len()).collect();
        for edge in &edges {
            join(&mut parent, edge.faces[0], edge.faces[1]);
        }
        // Solids numbered in the order of their first face.
        let mut solid_number: Vec<Option<usize>> = vec![None; faces.len()];
        let mut solids = 0;
        let mut solid_of_face = Vec::with_capacity(faces.len());
        for face in 0..faces.len() {
            let r = root(&mut parent, face);
            let number = *solid_number[r].get_or_insert_with(|| {
                solids += 1;
                solids - 1
            });
            solid_of_face.push(number);
        }
        let mesh = Self {
            faces,
            points,
            corners,
            edges,
            solid_of_face,
            solids,
        };
        mesh.check_orientation(field)?;
        mesh.check_penetration(field)?;
        Ok(mesh)
    }

    /// Pairs the faces' edges: each must be run once in each direction.
    fn match_edges(
        field: &str,
        corners: &[Vec<usize>],
        points: &[DVec3],
    ) -> Result<Vec<MeshEdge>, InputError> {
        // Per edge (low, high), in the order first met: the faces running it from low to high and
        // from high to low; `edge_of[low]` lists (high, edge index).
        let mut uses: Vec<Uses> = Vec::new();
        let mut order = Vec::new();
        let mut edge_of: Vec<Vec<(usize, usize)>> = vec![Vec::new(); points.len()];
        let text = |i: usize| crate::clip::point3_text(points[i]);
        for (face, ring) in corners.iter().enumerate() {
            for i in 0..ring.len() {
                let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
                let key = (a.min(b), a.max(b));
                let known = edge_of[key.0]
                    .iter()
                    .find(|(high, _)| *high == key.1)
                    .map(|&(_, edge)| edge);
                let edge = known.unwrap_or_else(|| {
                    edge_of[key.0].push((key.1, order.len()));
                    order.push(key);
                    uses.push(Uses::default());
                    order.len() - 1
                });
                let entry = &mut uses[edge];
                let slot = if a < b {
                    &mut entry.up
                } else {
                    &mut entry.down
                };
                if let Some(other) = *slot {
                    return Err(InputError::field(
                        format!("{field}[{face}]"),
                        format!(
                            "runs the edge {} to {} in the same direction as {field}[{other}]: \
                             orient every face so that its normal points out of the solid",
                            text(a),
                            text(b)
                        ),
                    ));
                }
                *slot = Some(face);
            }
        }
        let mut edges = Vec::with_capacity(order.len());
        for (key, &Uses { up, down }) in order.into_iter().zip(&uses) {
            match (up, down) {
                (Some(first), Some(second)) => {
                    // faces[0] runs ends[0] -> ends[1]: take the face that used the edge first.
                    edges.push(if first <= second {
                        MeshEdge {
                            ends: [key.0, key.1],
                            faces: [first, second],
                        }
                    } else {
                        MeshEdge {
                            ends: [key.1, key.0],
                            faces: [second, first],
                        }
                    });
                }
                (Some(face), None) | (None, Some(face)) => {
                    return Err(InputError::field(
                        format!("{field}[{face}]"),
                        format!(
                            "its edge {} to {} belongs to no other face: the polyhedron is not \
                             closed (faces must meet edge to edge, with no vertex in the middle of \
                             another face's edge)",
                            text(key.0),
                            text(key.1)
                        ),
                    ));
                }
                (None, None) => {}
            }
        }
        Ok(edges)
    }

    /// Each solid must enclose a positive volume with its normals: outward, not inward.
    fn check_orientation(&self, field: &str) -> Result<(), InputError> {
        let mut volume = vec![0.0; self.solids];
        let mut origin: Vec<Option<DVec3>> = vec![None; self.solids];
        for (index, face) in self.faces.iter().enumerate() {
            let solid = self.solid_of_face[index];
            let o = *origin[solid].get_or_insert(face.vertices[0]);
            let first = face.vertices[0] - o;
            for pair in face.vertices[1..].windows(2) {
                volume[solid] += first.dot((pair[0] - o).cross(pair[1] - o));
            }
        }
        for (solid, v) in volume.iter().enumerate() {
            if *v <= 0.0 {
                let face = self.solid_of_face.iter().position(|s| *s == solid);
                return Err(InputError::field(
                    format!("{field}[{}]", face.unwrap_or(0)),
                    "and the faces joined to it are oriented inward (their normals point into the \
                     solid): reverse the vertex order of every face of that solid",
                ));
            }
        }
        Ok(())
    }

    /// No edge may pass through the inside of a face it does not touch.
    fn check_penetration(&self, field: &str) -> Result<(), InputError> {
        for edge in &self.edges {
            let [a, b] = edge.ends;
            let (p, q) = (self.points[a], self.points[b]);
            for (index, face) in self.faces.iter().enumerate() {
                if self.corners[index].contains(&a) || self.corners[index].contains(&b) {
                    continue;
                }
                if let Some(at) = crossing_inside(face, p, q) {
                    return Err(InputError::field(
                        format!("{field}[{index}]"),
                        format!(
                            "is pierced at {} by the edge shared by {field}[{}] and {field}[{}]: \
                             the solids must not penetrate each other or themselves",
                            crate::clip::point3_text(at),
                            edge.faces[0],
                            edge.faces[1]
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    /// The centroid of a face's vertices.
    pub fn centroid(&self, face: usize) -> DVec3 {
        let vertices = &self.faces[face].vertices;
        vertices.iter().copied().sum::<DVec3>() / vertices.len() as f64
    }

    /// The centre and radius of a sphere around every vertex.
    pub fn bounds(&self) -> (DVec3, f64) {
        let (min, max) = self.points.iter().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(*p), hi.max(*p)),
        );
        ((min + max) * 0.5, ((max - min).length() * 0.5).max(1e-9))
    }

    /// The edges at each vertex, by index.
    pub fn edges_at(&self) -> Vec<Vec<usize>> {
        let mut at = vec![Vec::new(); self.points.len()];
        for (index, edge) in self.edges.iter().enumerate() {
            at[edge.ends[0]].push(index);
            at[edge.ends[1]].push(index);
        }
        at
    }

    /// A vertex's name in narration and tables: `V0`, `V1`, ...
    pub fn vertex_name(vertex: usize) -> String {
        format!("V{vertex}")
    }

    /// An edge's name: `V2-V5`.
    pub fn edge_name(&self, edge: usize) -> String {
        let [a, b] = self.edges[edge].ends;
        format!("V{a}-V{b}")
    }
}

/// Where the segment `p q` passes through the inside of `face` (both ends strictly on opposite
/// sides of its plane, the crossing strictly inside the polygon), if it does.
fn crossing_inside(face: &Face, p: DVec3, q: DVec3) -> Option<DVec3> {
    let normal = face.plane.normal;
    let length = normal.length();
    let scale = p.abs().max(q.abs()).max_element().max(1.0);
    let (vp, vq) = (face.plane.value(p) / length, face.plane.value(q) / length);
    let tolerance = 1e-9 * scale;
    if !((vp > tolerance && vq < -tolerance) || (vp < -tolerance && vq > tolerance)) {
        return None;
    }
    let at = p + (q - p) * (vp / (vp - vq));
    let count = face.vertices.len();
    let inside = (0..count).all(|i| {
        let (a, b) = (face.vertices[i], face.vertices[(i + 1) % count]);
        (b - a).cross(at - a).dot(normal) / length > tolerance * (b - a).length()
    });
    inside.then_some(at)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_are_valid_closed_polyhedra() {
        for preset in Polyhedron::ALL {
            let mesh = Mesh::new("faces", &preset.faces()).expect("valid preset");
            let (faces, edges, vertices) = (mesh.faces.len(), mesh.edges.len(), mesh.points.len());
            // Euler: V - E + F = 2 per solid (all presets are spheres topologically).
            assert_eq!(
                vertices + faces,
                edges + 2 * mesh.solids,
                "{}",
                preset.name()
            );
        }
        let ico = Mesh::new("faces", &Polyhedron::Icosahedron.faces()).expect("valid");
        assert_eq!(
            (ico.faces.len(), ico.edges.len(), ico.points.len()),
            (20, 30, 12)
        );
        assert_eq!(
            Mesh::new("faces", &Polyhedron::Boxes.faces())
                .expect("valid")
                .solids,
            3
        );
    }

    #[test]
    fn bad_meshes_are_named() {
        let cube = Polyhedron::Cube.faces();
        let error = Mesh::new("faces", &cube[..5]).expect_err("open");
        assert!(error.to_string().contains("not closed"), "{error}");
        let inward: Vec<PolygonSpec> = cube
            .iter()
            .map(|f| PolygonSpec {
                vertices: f.vertices.iter().rev().copied().collect(),
            })
            .collect();
        let error = Mesh::new("faces", &inward).expect_err("inward");
        assert!(error.to_string().contains("inward"), "{error}");
        let mut flipped = cube.clone();
        flipped[2].vertices.reverse();
        let error = Mesh::new("faces", &flipped).expect_err("inconsistent");
        assert!(error.to_string().contains("same direction"), "{error}");
        let mut two = cube.clone();
        two.extend(cuboid([0.5, 0.5, 0.5], [1.0; 3], [0.1, 0.2, 0.3]));
        let error = Mesh::new("faces", &two).expect_err("penetrating");
        assert!(error.to_string().contains("penetrate"), "{error}");
    }
}
