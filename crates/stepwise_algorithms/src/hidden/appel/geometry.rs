//! What a run fixes at the start: the faces classified, the kinds of edges, and every crossing of
//! an edge's projection with a contour line's.

use stepwise_core::{DVec2, DVec3, WorldRect};

use crate::hidden::backface::{Facing, facing};
use crate::hidden::polyhedra::Mesh;

/// What an edge is to the algorithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Kind {
    /// Between a front and a back face: a contour line.
    Contour,
    /// Between two front faces.
    Inner,
    /// Between two back faces: never visible, not followed.
    Hidden,
}

impl Kind {
    pub(super) fn text(self) -> &'static str {
        match self {
            Self::Contour => "contour",
            Self::Inner => "front | front",
            Self::Hidden => "back | back (skipped)",
        }
    }
}

/// Where an edge's projection crosses a contour line's projection.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Crossing {
    /// The contour line (an edge index).
    pub(super) contour: usize,
    /// The parameter along the edge from `ends[0]` to `ends[1]`.
    pub(super) t: f64,
    /// The crossing in the image plane.
    pub(super) at: DVec2,
    /// Depth of the edge there.
    pub(super) z_edge: f64,
    /// Depth of the contour line there.
    pub(super) z_contour: f64,
    /// Walking from `ends[0]` to `ends[1]`, the edge moves onto the side of the contour's front face.
    pub(super) enters: bool,
}

impl Crossing {
    pub(super) fn in_front(&self) -> bool {
        self.z_contour < self.z_edge
    }
}

/// Everything computed once at the start and shared by all clones.
#[derive(Debug)]
pub(super) struct Fixed {
    pub(super) mesh: Mesh,
    /// Per face: front-facing.
    pub(super) front: Vec<bool>,
    /// Per edge.
    pub(super) kind: Vec<Kind>,
    /// Per vertex: the followed edges (of front faces) there.
    pub(super) edges_at: Vec<Vec<usize>>,
    /// Per vertex: the front faces having it as a corner.
    pub(super) front_at: Vec<Vec<usize>>,
    /// Per edge: every crossing with a contour line, by `t`.
    pub(super) crossings: Vec<Vec<Crossing>>,
    /// Per edge: the indices into `crossings` of those where the contour line is in front.
    pub(super) in_front: Vec<Vec<usize>>,
    pub(super) followed: usize,
    pub(super) contours: usize,
    pub(super) view: WorldRect,
}

impl Fixed {
    pub(super) fn new(mesh: Mesh) -> Self {
        let r = DVec3::Z;
        let front: Vec<bool> = mesh
            .faces
            .iter()
            .map(|f| facing(f.plane.normal, r) == Facing::Front)
            .collect();
        let kind: Vec<Kind> = mesh
            .edges
            .iter()
            .map(|e| match (front[e.faces[0]], front[e.faces[1]]) {
                (true, true) => Kind::Inner,
                (false, false) => Kind::Hidden,
                _ => Kind::Contour,
            })
            .collect();
        let mut edges_at = vec![Vec::new(); mesh.points.len()];
        for (index, edge) in mesh.edges.iter().enumerate() {
            if kind[index] != Kind::Hidden {
                edges_at[edge.ends[0]].push(index);
                edges_at[edge.ends[1]].push(index);
            }
        }
        let mut front_at = vec![Vec::new(); mesh.points.len()];
        for (face, ring) in mesh.corners.iter().enumerate() {
            if front[face] {
                for &v in ring {
                    front_at[v].push(face);
                }
            }
        }
        let contour_list: Vec<usize> = (0..mesh.edges.len())
            .filter(|&e| kind[e] == Kind::Contour)
            .collect();
        let mut crossings = vec![Vec::new(); mesh.edges.len()];
        let mut in_front = vec![Vec::new(); mesh.edges.len()];
        for edge in 0..mesh.edges.len() {
            if kind[edge] == Kind::Hidden {
                continue;
            }
            let mut list: Vec<Crossing> = contour_list
                .iter()
                .filter_map(|&c| crossing(&mesh, &front, edge, c))
                .collect();
            stepwise_core::sort_by_number(&mut list, |crossing| crossing.t);
            in_front[edge] = (0..list.len()).filter(|&i| list[i].in_front()).collect();
            crossings[edge] = list;
        }
        let drawn = mesh
            .corners
            .iter()
            .enumerate()
            .filter(|(face, _)| front[*face])
            .flat_map(|(_, ring)| ring.iter().map(|&v| mesh.points[v].truncate()));
        let view = WorldRect::around(drawn).unwrap_or(WorldRect::from_corners(
            DVec2::splat(-1.0),
            DVec2::splat(1.0),
        ));
        let margin = 0.08 * view.size().max_element() + 0.25;
        Self {
            followed: kind.iter().filter(|k| **k != Kind::Hidden).count(),
            contours: contour_list.len(),
            mesh,
            front,
            kind,
            edges_at,
            front_at,
            crossings,
            in_front,
            view: view.expand(margin),
        }
    }

    /// The ends of `edge` in walking order from `from`.
    pub(super) fn walk_ends(&self, edge: usize, from: usize) -> (usize, usize) {
        let [a, b] = self.mesh.edges[edge].ends;
        if from == a { (a, b) } else { (b, a) }
    }

    /// The front faces at `vertex` (other than those along the edge) that hide the start of the
    /// edge from `vertex` to `toward`: the edge leaves the vertex into the face's projected corner
    /// and runs behind the face's plane.
    pub(super) fn hiders(&self, vertex: usize, toward: usize) -> Vec<usize> {
        let mesh = &self.mesh;
        let (v, w) = (mesh.points[vertex], mesh.points[toward]);
        let d = (w - v).truncate();
        let dz = w.z - v.z;
        self.front_at[vertex]
            .iter()
            .copied()
            .filter(|&face| {
                let ring = &mesh.corners[face];
                let Some(at) = ring.iter().position(|&c| c == vertex) else {
                    return false;
                };
                let count = ring.len();
                let (previous, next) = (ring[(at + count - 1) % count], ring[(at + 1) % count]);
                // The edge runs along this face's boundary: the face does not hide it.
                if previous == toward || next == toward {
                    return false;
                }
                let before = mesh.points[previous].truncate();
                let after = mesh.points[next].truncate();
                let here = v.truncate();
                // A front face projects clockwise: its inside is right of each edge.
                let inside = (here - before).perp_dot(d) < 0.0 && (after - here).perp_dot(d) < 0.0;
                let normal = mesh.faces[face].plane.normal;
                // The face's depth grows by -(A dx + B dy) / C along d; the edge's by dz.
                let face_dz = -(normal.x * d.x + normal.y * d.y) / normal.z;
                inside && face_dz < dz
            })
            .collect()
    }

    /// The front faces without `vertex` as a corner that cover it and lie in front of it.
    pub(super) fn covering(&self, vertex: usize) -> Vec<usize> {
        let mesh = &self.mesh;
        let p = mesh.points[vertex];
        let flat = p.truncate();
        (0..mesh.faces.len())
            .filter(|&face| self.front[face] && !mesh.corners[face].contains(&vertex))
            .filter(|&face| {
                let points = &mesh.faces[face].vertices;
                let count = points.len();
                let inside = (0..count).all(|i| {
                    let (a, b) = (points[i].truncate(), points[(i + 1) % count].truncate());
                    (b - a).perp_dot(flat - a) < 0.0
                });
                inside
                    && mesh.faces[face]
                        .plane
                        .depth_at(flat.x, flat.y)
                        .is_some_and(|z| z < p.z)
            })
            .collect()
    }
}

/// Where edge `edge`'s projection crosses contour `contour`'s, if it does strictly inside the edge
/// and the two share no vertex.
fn crossing(mesh: &Mesh, front: &[bool], edge: usize, contour: usize) -> Option<Crossing> {
    if edge == contour {
        return None;
    }
    let along = mesh.edges[edge];
    let across = mesh.edges[contour];
    if across.ends.iter().any(|v| along.ends.contains(v)) {
        return None;
    }
    // The contour runs from q0 to q1 as its front face runs it.
    let (first, second) = if front[across.faces[0]] {
        (across.ends[0], across.ends[1])
    } else {
        (across.ends[1], across.ends[0])
    };
    let (p0, p1) = (mesh.points[along.ends[0]], mesh.points[along.ends[1]]);
    let (q0, q1) = (mesh.points[first], mesh.points[second]);
    let (p0_flat, dir_edge) = (p0.truncate(), (p1 - p0).truncate());
    let (q0_flat, dir_contour) = (q0.truncate(), (q1 - q0).truncate());
    let denominator = dir_edge.perp_dot(dir_contour);
    if denominator == 0.0 {
        return None;
    }
    // The contour's ends on either side of the edge's line; an end on the line counts as left, so
    // a line through a contour vertex meets exactly one of its two contour edges there (or both or
    // neither when it only touches the silhouette).
    let left = |p: DVec2| dir_edge.perp_dot(p - p0_flat) >= 0.0;
    if left(q0_flat) == left(q0_flat + dir_contour) {
        return None;
    }
    let t = (q0_flat - p0_flat).perp_dot(dir_contour) / denominator;
    if !(t > 0.0 && t < 1.0) {
        return None;
    }
    let u = ((q0_flat - p0_flat).perp_dot(dir_edge) / denominator).clamp(0.0, 1.0);
    Some(Crossing {
        contour,
        t,
        at: p0_flat + dir_edge * t,
        z_edge: p0.z + (p1.z - p0.z) * t,
        z_contour: q0.z + (q1.z - q0.z) * u,
        // The front face lies right of q0 -> q1 (it projects clockwise): the edge enters it when it
        // crosses from left to right, that is when dir_edge x dir_contour > 0.
        enters: denominator > 0.0,
    })
}
