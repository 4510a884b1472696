//! Appel's hidden-line algorithm (script 7.1.2): quantitative invisibility propagated along the
//! edges of the front faces of closed polyhedra.
//!
//! The view is the orthographic one along +z (`R = (0, 0, 1)`), so the image plane is the xy plane.
//! The quantitative invisibility (QI) of a point is the number of front faces that cover it and lie
//! in front of it; the point is visible when it is 0. Faces are culled as in back-face culling
//! ([`super::backface::facing`]; edge-on faces count as back faces). Only edges of front faces are
//! followed. A contour line is an edge between a front and a back face (the solids are closed, so
//! no front-face edge is unshared). The QI along an edge changes only where the edge's projection
//! crosses a contour line's projection and the contour line is nearer there: by +1 when the edge
//! moves onto the side of the contour's front face (behind it), by -1 when it moves off.
//!
//! A run starts at a vertex of a contour line whose QI it counts by brute force, then walks the
//! edges depth first (a stack of edges waiting with the QI at their start vertex). Where an edge
//! leaves a vertex, the front faces at that vertex can hide its start (possible only at a vertex
//! where the solid is not convex): each such face adds 1 (the script's special case). The same
//! test at the far vertex takes its faces off again, since a vertex lies on their boundary and is
//! not hidden by them. When the stack runs dry while edges remain (another solid, or a separate
//! group of front faces), a new start is picked.
//!
//! Crossings are found exactly as the image-plane intersections of segments, in general position:
//! a contour line through an endpoint of the edge, or a contour vertex exactly on the edge, is
//! handled consistently (a contour vertex on the edge's line counts as lying on its left) but
//! configurations where projections overlap along a stretch are not resolved.

use std::rc::Rc;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::Edit;
use stepwise_core::{
    AlgorithmSpec, Anchor, DEFAULT_MAX_STEPS, DVec2, DVec3, InputError, Listing, Meta, Milestone,
    Role, Scene, Shape, StepEvent, StepInfo, Stepper, Table, WorldRect,
};

use super::backface::{Facing, facing};
use super::polyhedra::{Mesh, Polyhedron, edit_solid, mesh_of};
use super::{PolygonSpec, face_name, face_role};
use crate::clip::{num, point_text, point3_text, windowed_rows};

/// The registry entry.
pub struct Appel;

/// The input: closed polyhedra seen along +z.
///
/// `{"polyhedron": "boxes"}`, or your own closed polyhedra as
/// `{"faces": [{"vertices": [[x, y, z], ...]}, ...]}` with every face's normal pointing out of its
/// solid (see [`super::polyhedra`]). Solids must not penetrate each other.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AppelInput {
    /// A built-in set of solids; give this or `faces`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub polyhedron: Option<Polyhedron>,
    /// Your own closed, outward-oriented polyhedra; give this or `polyhedron`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub faces: Option<Vec<PolygonSpec>>,
}

impl Edit for AppelInput {
    fn edit(&mut self, e: &mut dyn stepwise_core::edit::Editor) {
        edit_solid(e, &mut self.polyhedron, &mut self.faces);
    }
}

/// What the algorithm writes: a stretch of an edge with one QI, in the image plane, in the
/// direction the edge was walked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    /// The edge's index in the mesh.
    pub edge: usize,
    /// Start of the stretch.
    pub from: DVec2,
    /// End of the stretch.
    pub to: DVec2,
    /// Its quantitative invisibility: visible when 0.
    pub qi: i64,
}

/// What an edge is to the algorithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    /// Between a front and a back face: a contour line.
    Contour,
    /// Between two front faces.
    Inner,
    /// Between two back faces: never visible, not followed.
    Hidden,
}

impl Kind {
    fn text(self) -> &'static str {
        match self {
            Self::Contour => "contour",
            Self::Inner => "front | front",
            Self::Hidden => "back | back (skipped)",
        }
    }
}

/// Where an edge's projection crosses a contour line's projection.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Crossing {
    /// The contour line (an edge index).
    contour: usize,
    /// The parameter along the edge from `ends[0]` to `ends[1]`.
    t: f64,
    /// The crossing in the image plane.
    at: DVec2,
    /// Depth of the edge there.
    z_edge: f64,
    /// Depth of the contour line there.
    z_contour: f64,
    /// Walking from `ends[0]` to `ends[1]`, the edge moves onto the side of the contour's front face.
    enters: bool,
}

impl Crossing {
    fn in_front(&self) -> bool {
        self.z_contour < self.z_edge
    }
}

#[derive(Debug)]
struct Fixed {
    mesh: Mesh,
    /// Per face: front-facing.
    front: Vec<bool>,
    /// Per edge.
    kind: Vec<Kind>,
    /// Per vertex: the followed edges (of front faces) there.
    edges_at: Vec<Vec<usize>>,
    /// Per vertex: the front faces having it as a corner.
    front_at: Vec<Vec<usize>>,
    /// Per edge: every crossing with a contour line, by `t`.
    crossings: Vec<Vec<Crossing>>,
    /// Per edge: the indices into `crossings` of those where the contour line is in front.
    in_front: Vec<Vec<usize>>,
    followed: usize,
    contours: usize,
    view: WorldRect,
}

impl Fixed {
    fn new(mesh: Mesh) -> Self {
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
            list.sort_by(|a, b| a.t.total_cmp(&b.t));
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
    fn walk_ends(&self, edge: usize, from: usize) -> (usize, usize) {
        let [a, b] = self.mesh.edges[edge].ends;
        if from == a { (a, b) } else { (b, a) }
    }

    /// The front faces at `vertex` (other than those along the edge) that hide the start of the
    /// edge from `vertex` to `toward`: the edge leaves the vertex into the face's projected corner
    /// and runs behind the face's plane.
    fn hiders(&self, vertex: usize, toward: usize) -> Vec<usize> {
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
    fn covering(&self, vertex: usize) -> Vec<usize> {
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

/// An edge waiting on the stack.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Pending {
    edge: usize,
    from: usize,
    qi: i64,
}

/// The edge being walked.
#[derive(Debug, Clone, PartialEq)]
struct Walk {
    edge: usize,
    from: usize,
    to: usize,
    /// The QI the edge had at its start vertex.
    vertex_qi: i64,
    /// The faces at the start vertex that hide the edge's start.
    hiders: Vec<usize>,
    qi: i64,
    /// In-front crossings passed.
    passed: usize,
    /// Where the current stretch of constant QI began.
    stretch: DVec2,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Classify,
    Contours,
    Start,
    Take,
    Retest,
    Cross,
    Arrive,
    Finish,
    Done,
}

#[derive(Debug, Clone, PartialEq)]
enum Last {
    Nothing,
    Classified,
    Contours,
    Started {
        vertex: usize,
        contour: usize,
        covering: Vec<usize>,
        pushed: Vec<usize>,
    },
    Took,
    Retested {
        before: i64,
    },
    Crossed {
        /// Index into the edge's crossings.
        crossing: usize,
        before: i64,
        delta: i64,
    },
    Arrived {
        walk: Walk,
        hiders: Vec<usize>,
        vertex_qi: i64,
        /// The QI found for the vertex before, if any.
        earlier: Option<i64>,
        pushed: Vec<usize>,
    },
    Done,
}

/// The state of an Appel run.
#[derive(Debug, Clone)]
pub struct AppelStepper {
    fixed: Rc<Fixed>,
    /// Per edge: pushed onto the stack (or walked) already.
    pushed: Vec<bool>,
    /// Per vertex: its QI once known.
    vertex_qi: Vec<Option<i64>>,
    stack: Vec<Pending>,
    walk: Option<Walk>,
    edges_done: usize,
    starts: usize,
    visible_pieces: usize,
    next: Next,
    last: Last,
}

impl AppelStepper {
    /// A stepper at step 0 for a validated mesh.
    pub fn new(mesh: Mesh) -> Self {
        let fixed = Fixed::new(mesh);
        Self {
            pushed: vec![false; fixed.mesh.edges.len()],
            vertex_qi: vec![None; fixed.mesh.points.len()],
            fixed: Rc::new(fixed),
            stack: Vec::new(),
            walk: None,
            edges_done: 0,
            starts: 0,
            visible_pieces: 0,
            next: Next::Classify,
            last: Last::Nothing,
        }
    }

    /// An upper bound of the steps a run takes.
    fn step_bound(&self) -> usize {
        let fixed = &self.fixed;
        let crossings: usize = fixed.in_front.iter().map(Vec::len).sum();
        3 + fixed.followed * 5 + crossings
    }

    fn mesh(&self) -> &Mesh {
        &self.fixed.mesh
    }

    /// The in-front crossing the walk meets next (its index into the edge's crossings), if any.
    fn next_crossing(&self, walk: &Walk) -> Option<usize> {
        let list = &self.fixed.in_front[walk.edge];
        if walk.passed >= list.len() {
            return None;
        }
        let forward = self.mesh().edges[walk.edge].ends[0] == walk.from;
        Some(if forward {
            list[walk.passed]
        } else {
            list[list.len() - 1 - walk.passed]
        })
    }

    /// What follows once the current edge has no more in-front crossings, or a crossing is next.
    fn after_start_of_walk(&self, walk: &Walk) -> Next {
        if self.next_crossing(walk).is_some() {
            Next::Cross
        } else {
            Next::Arrive
        }
    }

    /// Pushes the unvisited followed edges at `vertex` with `qi`, so that the lowest-numbered
    /// one is taken first; returns them.
    fn push_edges(&mut self, vertex: usize, qi: i64) -> Vec<usize> {
        let fixed = Rc::clone(&self.fixed);
        let fresh: Vec<usize> = fixed.edges_at[vertex]
            .iter()
            .copied()
            .filter(|&e| !self.pushed[e])
            .collect();
        for &edge in fresh.iter().rev() {
            self.pushed[edge] = true;
            self.stack.push(Pending {
                edge,
                from: vertex,
                qi,
            });
        }
        fresh
    }

    fn after_edge(&self) -> Next {
        if !self.stack.is_empty() {
            Next::Take
        } else if self
            .pushed
            .iter()
            .zip(&self.fixed.kind)
            .any(|(p, k)| !p && *k != Kind::Hidden)
        {
            Next::Start
        } else {
            Next::Finish
        }
    }

    fn piece(walk: &Walk, to: DVec2) -> Piece {
        Piece {
            edge: walk.edge,
            from: walk.stretch,
            to,
            qi: walk.qi,
        }
    }

    /// Writes the stretch up to `to` unless it is empty; true when it was visible.
    fn write(&mut self, out: &mut Vec<Piece>, piece: Piece) -> bool {
        if piece.from == piece.to {
            return false;
        }
        out.push(piece);
        if piece.qi == 0 {
            self.visible_pieces += 1;
        }
        piece.qi == 0
    }

    fn edge_text(walk: &Walk) -> String {
        format!(
            "{} to {}",
            Mesh::vertex_name(walk.from),
            Mesh::vertex_name(walk.to)
        )
    }
}

fn names(faces: &[usize]) -> String {
    if faces.is_empty() {
        "none".to_owned()
    } else {
        faces
            .iter()
            .map(|f| face_name(*f))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

fn write_level(visible: bool) -> Milestone {
    if visible {
        Milestone::Write
    } else {
        Milestone::Line
    }
}

const LISTING: Listing = Listing::new(&[
    "classify the faces: front-facing if N . R < 0 (R = +z), else back-facing",
    "contour lines = edges between a front and a back face",
    "pick a vertex V of an unvisited contour line:  QI(V) = front faces in front of V (brute force);  push V's edges with QI(V)",
    "take an edge e from V to W off the stack:  QI = QI(V)",
    "  re-test at V:  QI += front faces at V that hide the start of e",
    "  e passes a contour line running in front of it:  draw the stretch so far if QI = 0;  QI += 1 going behind its face, QI -= 1 coming out",
    "  at W:  draw the last stretch if QI = 0;  QI(W) = QI - front faces at W hiding the end of e;  push W's unvisited edges with QI(W)",
    "every edge of a front face is done",
]);

impl Stepper for AppelStepper {
    type Item = Piece;

    fn step(&mut self, out: &mut Vec<Piece>) -> Option<StepEvent> {
        let (line, milestone) = match self.next {
            Next::Done => return None,
            Next::Classify => {
                self.last = Last::Classified;
                self.next = Next::Contours;
                (0, Milestone::Line)
            }
            Next::Contours => {
                self.last = Last::Contours;
                self.next = self.after_edge();
                (1, Milestone::Line)
            }
            Next::Start => self.start_step(),
            Next::Take => self.take_step(),
            Next::Retest => {
                let mut walk = self.walk.take()?;
                let before = walk.qi;
                walk.qi += walk.hiders.len() as i64;
                self.next = self.after_start_of_walk(&walk);
                self.walk = Some(walk);
                self.last = Last::Retested { before };
                (4, Milestone::Line)
            }
            Next::Cross => self.cross_step(out)?,
            Next::Arrive => self.arrive_step(out)?,
            Next::Finish => {
                self.last = Last::Done;
                self.next = Next::Done;
                (7, Milestone::Phase)
            }
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let mut info = StepInfo::new(self.narration());
        let walk = self.shown_walk();
        let dash = || "-".to_owned();
        info = info
            .var(
                "e",
                walk.map_or_else(dash, |w| self.mesh().edge_name(w.edge)),
            )
            .var("V", walk.map_or_else(dash, |w| Mesh::vertex_name(w.from)))
            .var("W", walk.map_or_else(dash, |w| Mesh::vertex_name(w.to)))
            .var("QI(V)", walk.map_or_else(dash, |w| w.vertex_qi.to_string()))
            .var("QI", walk.map_or_else(dash, |w| w.qi.to_string()));
        let crossings = walk.map_or_else(dash, |w| {
            format!("{} of {}", w.passed, self.fixed.in_front[w.edge].len())
        });
        info.var("in-front crossings passed", crossings)
            .var("stack", self.stack.len() as i64)
            .var(
                "edges done",
                format!("{} of {}", self.edges_done, self.fixed.followed),
            )
            .var("visible pieces", self.visible_pieces as i64)
    }

    fn tables(&self) -> Vec<Table> {
        let mut tables = Vec::new();
        if let Some(walk) = self.shown_walk() {
            tables.push(self.crossing_table(walk));
        }
        tables.push(Table {
            title: "Stack (top first)".to_owned(),
            columns: vec!["edge", "from", "QI"],
            rows: self
                .stack
                .iter()
                .rev()
                .take(crate::clip::MAX_TABLE_ROWS)
                .map(|p| {
                    vec![
                        self.mesh().edge_name(p.edge),
                        Mesh::vertex_name(p.from),
                        p.qi.to_string(),
                    ]
                })
                .collect(),
            highlight: None,
        });
        tables.push(self.edge_table());
        tables.push(self.vertex_table());
        tables
    }

    fn state_bytes(&self) -> usize {
        size_of::<Self>()
            + self.pushed.capacity()
            + self.vertex_qi.capacity() * size_of::<Option<i64>>()
            + self.stack.capacity() * size_of::<Pending>()
            + self
                .walk
                .as_ref()
                .map_or(0, |w| w.hiders.capacity() * size_of::<usize>())
    }

    fn scene(&self, items: &[Piece]) -> Scene {
        let fixed = &self.fixed;
        let mesh = self.mesh();
        let mut scene = Scene::new(fixed.view);
        // Front faces, translucent in their solid's colour, far ones first.
        let mut faces: Vec<(f64, usize)> = (0..mesh.faces.len())
            .filter(|&f| fixed.front[f])
            .map(|f| (mesh.centroid(f).z, f))
            .collect();
        faces.sort_by(|a, b| b.0.total_cmp(&a.0));
        for (_, face) in faces {
            scene.push(Shape::Polygon {
                points: mesh.faces[face].projected(),
                role: face_role(mesh.solid_of_face[face]),
            });
        }
        let walk = self.walk.as_ref();
        let mut stacked = vec![false; mesh.edges.len()];
        for pending in &self.stack {
            stacked[pending.edge] = true;
        }
        for (index, edge) in mesh.edges.iter().enumerate() {
            let walked = self.pushed[index] && !stacked[index];
            if fixed.kind[index] == Kind::Hidden || (walked && walk.is_none_or(|w| w.edge != index))
            {
                continue;
            }
            let [a, b] = edge.ends;
            scene.segment(
                mesh.points[a].truncate(),
                mesh.points[b].truncate(),
                Role::Grid,
            );
        }
        let label_length = 0.04 * fixed.view.size().max_element();
        for piece in items {
            if piece.qi == 0 {
                scene.segment(piece.from, piece.to, Role::Set);
            } else {
                scene.dashed(piece.from, piece.to, Role::Negative);
            }
            // Solid pieces are visible (QI 0); only hidden ones carry their QI.
            if piece.qi != 0 && piece.from.distance(piece.to) >= label_length {
                scene.text(
                    (piece.from + piece.to) * 0.5,
                    piece.qi.to_string(),
                    Anchor::Center,
                    Role::Label,
                );
            }
        }
        // The vertex in focus is labelled by the focus drawing instead, so labels do not overlap.
        let focus = self.focus_vertex();
        for (vertex, at) in mesh.points.iter().enumerate() {
            if fixed.front_at[vertex].is_empty() {
                continue;
            }
            let label = match (self.vertex_qi[vertex], focus == Some(vertex)) {
                (_, true) => String::new(),
                (Some(qi), false) => format!("{} ({qi})", Mesh::vertex_name(vertex)),
                (None, false) => Mesh::vertex_name(vertex),
            };
            scene.point(at.truncate(), label, Role::Guide);
        }
        self.draw_focus(&mut scene);
        scene
    }
}

impl AppelStepper {
    /// Picks a start vertex and counts its QI by brute force.
    fn start_step(&mut self) -> (u16, Milestone) {
        let fixed = Rc::clone(&self.fixed);
        // A vertex of the first unvisited contour line (of any unvisited edge if no contour line is
        // left, which closed solids do not produce).
        let unvisited = |only_contours: bool| {
            (0..fixed.kind.len()).find(|&e| {
                !self.pushed[e]
                    && fixed.kind[e] != Kind::Hidden
                    && (!only_contours || fixed.kind[e] == Kind::Contour)
            })
        };
        let Some(contour) = unvisited(true).or_else(|| unvisited(false)) else {
            // Not reached: a start is only planned while an edge is left.
            self.last = Last::Done;
            self.next = Next::Done;
            return (7, Milestone::Phase);
        };
        let vertex = fixed.mesh.edges[contour].ends[0];
        let covering = fixed.covering(vertex);
        let qi = covering.len() as i64;
        self.vertex_qi[vertex] = Some(qi);
        let pushed = self.push_edges(vertex, qi);
        self.starts += 1;
        self.last = Last::Started {
            vertex,
            contour,
            covering,
            pushed,
        };
        self.next = Next::Take;
        (2, Milestone::Phase)
    }

    /// Takes the edge on top of the stack and finds the faces at its start that hide it.
    fn take_step(&mut self) -> (u16, Milestone) {
        let Some(pending) = self.stack.pop() else {
            // Not reached: a take is only planned while the stack holds an edge.
            self.last = Last::Done;
            self.next = Next::Done;
            return (7, Milestone::Phase);
        };
        let fixed = &self.fixed;
        let (from, to) = fixed.walk_ends(pending.edge, pending.from);
        let walk = Walk {
            edge: pending.edge,
            from,
            to,
            vertex_qi: pending.qi,
            hiders: fixed.hiders(from, to),
            qi: pending.qi,
            passed: 0,
            stretch: fixed.mesh.points[from].truncate(),
        };
        self.next = if walk.hiders.is_empty() {
            self.after_start_of_walk(&walk)
        } else {
            Next::Retest
        };
        self.walk = Some(walk);
        self.last = Last::Took;
        (3, Milestone::Line)
    }

    /// Passes the next contour line in front: writes the stretch before it and counts.
    fn cross_step(&mut self, out: &mut Vec<Piece>) -> Option<(u16, Milestone)> {
        let mut walk = self.walk.take()?;
        let index = self.next_crossing(&walk)?;
        let crossing = self.fixed.crossings[walk.edge][index];
        let forward = self.mesh().edges[walk.edge].ends[0] == walk.from;
        let delta = if crossing.enters == forward { 1 } else { -1 };
        let visible = self.write(out, Self::piece(&walk, crossing.at));
        let before = walk.qi;
        walk.qi += delta;
        walk.passed += 1;
        walk.stretch = crossing.at;
        self.next = self.after_start_of_walk(&walk);
        self.walk = Some(walk);
        self.last = Last::Crossed {
            crossing: index,
            before,
            delta,
        };
        Some((5, write_level(visible)))
    }

    /// Reaches the far vertex: writes the last stretch and hands the QI on.
    fn arrive_step(&mut self, out: &mut Vec<Piece>) -> Option<(u16, Milestone)> {
        let walk = self.walk.take()?;
        let end = self.mesh().points[walk.to].truncate();
        let visible = self.write(out, Self::piece(&walk, end));
        let hiders = self.fixed.hiders(walk.to, walk.from);
        let vertex_qi = walk.qi - hiders.len() as i64;
        let earlier = self.vertex_qi[walk.to];
        if earlier.is_none() {
            self.vertex_qi[walk.to] = Some(vertex_qi);
        }
        let pushed = self.push_edges(walk.to, vertex_qi);
        self.edges_done += 1;
        self.last = Last::Arrived {
            walk,
            hiders,
            vertex_qi,
            earlier,
            pushed,
        };
        self.next = self.after_edge();
        Some((6, write_level(visible)))
    }

    /// The walk the panels describe: the current one, or the one just finished.
    fn shown_walk(&self) -> Option<&Walk> {
        match &self.last {
            Last::Arrived { walk, .. } => Some(walk),
            _ => self.walk.as_ref(),
        }
    }

    /// The front face whose boundary contour line `contour` is.
    fn contour_face(&self, contour: usize) -> usize {
        let faces = self.mesh().edges[contour].faces;
        if self.fixed.front[faces[0]] {
            faces[0]
        } else {
            faces[1]
        }
    }

    fn narration(&self) -> String {
        let fixed = &self.fixed;
        let mesh = self.mesh();
        match &self.last {
            Last::Nothing => format!(
                "Ready: {} faces of {}, seen along +z (R = (0, 0, 1)).",
                mesh.faces.len(),
                if mesh.solids == 1 {
                    "one solid".to_owned()
                } else {
                    format!("{} solids", mesh.solids)
                }
            ),
            Last::Classified => {
                let front = fixed.front.iter().filter(|f| **f).count();
                let edge_on = mesh
                    .faces
                    .iter()
                    .filter(|f| facing(f.plane.normal, DVec3::Z) == Facing::EdgeOn)
                    .count();
                format!(
                    "{front} faces have N . R < 0 and are front-facing; {} are back-facing \
                     ({edge_on} of them edge-on). Only edges of front faces can be visible.",
                    mesh.faces.len() - front
                )
            }
            Last::Contours => {
                let inner = fixed.kind.iter().filter(|k| **k == Kind::Inner).count();
                let hidden = fixed.kind.iter().filter(|k| **k == Kind::Hidden).count();
                format!(
                    "{} contour lines (a front and a back face meet), {inner} edges between two \
                     front faces, {hidden} between two back faces (never visible, skipped): {} \
                     edges to walk.",
                    fixed.contours, fixed.followed
                )
            }
            Last::Started {
                vertex,
                contour,
                covering,
                pushed,
            } => {
                let found = if covering.is_empty() {
                    "no front face covers it in front, so QI = 0".to_owned()
                } else {
                    format!(
                        "{} cover(s) it in front, so QI = {}",
                        names(covering),
                        covering.len()
                    )
                };
                format!(
                    "Start at {} = {} on the contour line {}: {found}. Pushed {}.",
                    Mesh::vertex_name(*vertex),
                    point3_text(mesh.points[*vertex]),
                    mesh.edge_name(*contour),
                    self.edge_list(pushed)
                )
            }
            Last::Took => self.walk.as_ref().map_or_else(String::new, |w| self.took_text(w)),
            Last::Retested { before } => self.walk.as_ref().map_or_else(String::new, |walk| {
                format!(
                    "Re-test at {}: {} lie(s) in front of the start of the edge, so QI = {before} + \
                     {} = {}. {}",
                    Mesh::vertex_name(walk.from),
                    names(&walk.hiders),
                    walk.hiders.len(),
                    walk.qi,
                    self.ahead(walk)
                )
            }),
            Last::Crossed {
                crossing,
                before,
                delta,
            } => self.walk.as_ref().map_or_else(String::new, |walk| {
                self.crossed_text(walk, *crossing, *before, *delta)
            }),
            Last::Arrived { .. } => self.arrived_text(),
            Last::Done => format!(
                "All {} edges of front faces are walked, from {} start(s): {} visible pieces drawn.",
                fixed.followed, self.starts, self.visible_pieces
            ),
        }
    }

    fn took_text(&self, walk: &Walk) -> String {
        let retest = if walk.hiders.is_empty() {
            format!(
                "none of the front faces at {} ({}) hides its start",
                Mesh::vertex_name(walk.from),
                names(&self.fixed.front_at[walk.from])
            )
        } else {
            format!(
                "{} at {} hide(s) its start: re-test next",
                names(&walk.hiders),
                Mesh::vertex_name(walk.from)
            )
        };
        // With a re-test pending, what lies ahead is told after it.
        let ahead = if walk.hiders.is_empty() {
            format!(" {}", self.ahead(walk))
        } else {
            String::new()
        };
        format!(
            "Take {} ({}) with QI = {}; {retest}.{ahead}",
            self.mesh().edge_name(walk.edge),
            Self::edge_text(walk),
            walk.vertex_qi,
        )
    }

    fn crossed_text(&self, walk: &Walk, crossing: usize, before: i64, delta: i64) -> String {
        let c = self.fixed.crossings[walk.edge][crossing];
        let face = face_name(self.contour_face(c.contour));
        let how = if delta > 0 {
            format!("goes behind {face}: QI = {before} + 1 = {}", walk.qi)
        } else {
            format!(
                "comes out from behind {face}: QI = {before} - 1 = {}",
                walk.qi
            )
        };
        let stretch = if before == 0 {
            "the stretch before it was visible and is drawn"
        } else {
            "the stretch before it was hidden"
        };
        format!(
            "At {} the contour line {} passes in front (z = {} < {}): {stretch}; the edge {how}. {}",
            point_text(c.at),
            self.mesh().edge_name(c.contour),
            num(c.z_contour),
            num(c.z_edge),
            self.ahead(walk)
        )
    }

    fn arrived_text(&self) -> String {
        let Last::Arrived {
            walk,
            hiders,
            vertex_qi,
            earlier,
            pushed,
        } = &self.last
        else {
            return String::new();
        };
        let last = if walk.qi == 0 {
            "its last stretch is visible and drawn"
        } else {
            "its last stretch is hidden"
        };
        let w = Mesh::vertex_name(walk.to);
        let correction = if hiders.is_empty() {
            format!("no front face at {w} hides the end of the edge, so QI({w}) = {vertex_qi}")
        } else {
            format!(
                "{} at {w} hide(s) the end of the edge but not {w} itself, so QI({w}) = {} - {} = \
                 {vertex_qi}",
                names(hiders),
                walk.qi,
                hiders.len()
            )
        };
        let check = match earlier {
            Some(q) if q == vertex_qi => " (as found before)".to_owned(),
            Some(q) => format!(" (found {q} before: a degenerate configuration)"),
            None => String::new(),
        };
        let then = if !self.stack.is_empty() {
            ""
        } else if self.next == Next::Start {
            " The stack is empty: pick a new start."
        } else {
            " The stack is empty and every edge is done."
        };
        format!(
            "Reached {w} with QI = {}: {last}; {correction}{check}. Pushed {}.{then}",
            walk.qi,
            self.edge_list(pushed)
        )
    }

    fn edge_list(&self, edges: &[usize]) -> String {
        if edges.is_empty() {
            "no new edges".to_owned()
        } else {
            edges
                .iter()
                .map(|e| self.mesh().edge_name(*e))
                .collect::<Vec<_>>()
                .join(", ")
        }
    }

    /// What comes next on the walk.
    fn ahead(&self, walk: &Walk) -> String {
        match self.next_crossing(walk) {
            Some(index) => {
                let c = self.fixed.crossings[walk.edge][index];
                format!(
                    "Next: the contour line {} in front at {}.",
                    self.mesh().edge_name(c.contour),
                    point_text(c.at)
                )
            }
            None => format!(
                "No more contour lines in front: QI stays {} up to {}.",
                walk.qi,
                Mesh::vertex_name(walk.to)
            ),
        }
    }

    fn crossing_table(&self, walk: &Walk) -> Table {
        let fixed = &self.fixed;
        let list = &fixed.crossings[walk.edge];
        let forward = self.mesh().edges[walk.edge].ends[0] == walk.from;
        let order: Vec<usize> = if forward {
            (0..list.len()).collect()
        } else {
            (0..list.len()).rev().collect()
        };
        let current = match &self.last {
            Last::Crossed { crossing, .. } => order.iter().position(|i| i == crossing),
            _ => None,
        };
        let rows = order
            .iter()
            .take(crate::clip::MAX_TABLE_ROWS)
            .map(|&i| {
                let c = list[i];
                let effect = if c.in_front() {
                    if c.enters == forward {
                        format!(
                            "in front: +1 (behind {})",
                            face_name(self.contour_face(c.contour))
                        )
                    } else {
                        format!(
                            "in front: -1 (out of {})",
                            face_name(self.contour_face(c.contour))
                        )
                    }
                } else {
                    "behind: no change".to_owned()
                };
                vec![
                    self.mesh().edge_name(c.contour),
                    num(if forward { c.t } else { 1.0 - c.t }),
                    point_text(c.at),
                    num(c.z_edge),
                    num(c.z_contour),
                    effect,
                ]
            })
            .collect();
        Table {
            title: format!(
                "Contour lines crossing {} ({})",
                self.mesh().edge_name(walk.edge),
                Self::edge_text(walk)
            ),
            columns: vec!["contour", "t", "at", "z of e", "z of contour", "effect"],
            rows,
            highlight: current,
        }
    }

    fn edge_table(&self) -> Table {
        let mesh = self.mesh();
        let fixed = &self.fixed;
        let mut stacked = vec![false; mesh.edges.len()];
        for pending in &self.stack {
            stacked[pending.edge] = true;
        }
        let current = self.shown_walk().map(|w| w.edge);
        let (rows, highlight) = windowed_rows(mesh.edges.len(), current, 4, |index| {
            let [f, g] = mesh.edges[index].faces;
            let status = if fixed.kind[index] == Kind::Hidden {
                ""
            } else if current == Some(index) {
                "walking"
            } else if stacked[index] {
                "on the stack"
            } else if self.pushed[index] {
                "done"
            } else {
                "to do"
            };
            vec![
                mesh.edge_name(index),
                format!("{} | {}", face_name(f), face_name(g)),
                fixed.kind[index].text().to_owned(),
                status.to_owned(),
            ]
        });
        Table {
            title: "Edges".to_owned(),
            columns: vec!["edge", "faces", "kind", "status"],
            rows,
            highlight,
        }
    }

    fn vertex_table(&self) -> Table {
        let mesh = self.mesh();
        let current = match &self.last {
            Last::Started { vertex, .. } => Some(*vertex),
            Last::Arrived { walk, .. } => Some(walk.to),
            _ => self.walk.as_ref().map(|w| w.from),
        };
        let (rows, highlight) = windowed_rows(mesh.points.len(), current, 3, |v| {
            vec![
                Mesh::vertex_name(v),
                point3_text(mesh.points[v]),
                self.vertex_qi[v].map_or_else(String::new, |q| q.to_string()),
            ]
        });
        Table {
            title: "Vertices".to_owned(),
            columns: vec!["vertex", "at", "QI"],
            rows,
            highlight,
        }
    }

    /// The vertex the step is at: a start, the start of the edge taken, or the vertex reached.
    fn focus_vertex(&self) -> Option<usize> {
        match &self.last {
            Last::Started { vertex, .. } => Some(*vertex),
            Last::Took | Last::Retested { .. } => self.walk.as_ref().map(|w| w.from),
            Last::Arrived { walk, .. } => Some(walk.to),
            _ => None,
        }
    }

    /// The current walk, crossing, start or re-test, drawn over the edges.
    fn draw_focus(&self, scene: &mut Scene) {
        let mesh = self.mesh();
        let outline = |scene: &mut Scene, face: usize| {
            let points = mesh.faces[face].projected();
            for i in 0..points.len() {
                scene.segment(points[i], points[(i + 1) % points.len()], Role::Candidate);
            }
        };
        let vertex_label =
            |vertex: usize, qi: i64| format!("{}: QI = {qi}", Mesh::vertex_name(vertex));
        match &self.last {
            Last::Started {
                vertex, covering, ..
            } => {
                for &face in covering {
                    outline(scene, face);
                }
                let qi = self.vertex_qi[*vertex].unwrap_or(0);
                scene.point(
                    mesh.points[*vertex].truncate(),
                    format!("start {}", vertex_label(*vertex, qi)),
                    Role::Chosen,
                );
            }
            Last::Took | Last::Retested { .. } => {
                if let Some(walk) = &self.walk {
                    for &face in &walk.hiders {
                        outline(scene, face);
                    }
                }
            }
            Last::Crossed { crossing, .. } => {
                if let Some(walk) = &self.walk {
                    let c = self.fixed.crossings[walk.edge][*crossing];
                    let [a, b] = mesh.edges[c.contour].ends;
                    scene.segment(
                        mesh.points[a].truncate(),
                        mesh.points[b].truncate(),
                        Role::Candidate,
                    );
                }
            }
            Last::Arrived {
                walk,
                hiders,
                vertex_qi,
                ..
            } => {
                for &face in hiders {
                    outline(scene, face);
                }
                scene.point(
                    mesh.points[walk.to].truncate(),
                    vertex_label(walk.to, *vertex_qi),
                    Role::Current,
                );
            }
            _ => {}
        }
        if let Some(walk) = &self.walk {
            let end = mesh.points[walk.to].truncate();
            scene.dashed(walk.stretch, end, Role::Current);
            let label = if walk.passed == 0 {
                vertex_label(walk.from, walk.qi)
            } else {
                format!("QI = {}", walk.qi)
            };
            let role = if matches!(self.last, Last::Crossed { .. }) {
                Role::Chosen
            } else {
                Role::Current
            };
            scene.point(walk.stretch, label, role);
        }
    }
}

/// Inputs that show the algorithm, named for the app.
pub fn presets() -> Vec<(&'static str, AppelInput)> {
    let input = |polyhedron| AppelInput {
        polyhedron: Some(polyhedron),
        faces: None,
    };
    vec![
        ("three boxes, partly hidden", input(Polyhedron::Boxes)),
        (
            "L-block: the vertex special case",
            input(Polyhedron::LBlock),
        ),
        (
            "icosahedron (one convex solid)",
            input(Polyhedron::Icosahedron),
        ),
        ("cube along an axis", input(Polyhedron::Cube)),
    ]
}

impl AlgorithmSpec for Appel {
    type Input = AppelInput;
    type Stepper = AppelStepper;

    const META: Meta = Meta {
        id: "hidden.appel",
        title: "Appel's algorithm (quantitative invisibility)",
        section: "7.1.2",
        chapter: crate::chapters::HIDDEN,
    };

    fn presets() -> Vec<(&'static str, AppelInput)> {
        presets()
    }

    fn example_input() -> AppelInput {
        AppelInput {
            polyhedron: Some(Polyhedron::Boxes),
            faces: None,
        }
    }

    fn listing(_input: &AppelInput) -> Listing {
        LISTING
    }

    fn stepper(input: &AppelInput) -> Result<AppelStepper, InputError> {
        let mesh = mesh_of(input.polyhedron, input.faces.as_deref())?;
        let stepper = AppelStepper::new(mesh);
        let bound = stepper.step_bound();
        if bound > DEFAULT_MAX_STEPS {
            return Err(InputError::field(
                "faces",
                format!(
                    "could need {bound} steps, more than the {DEFAULT_MAX_STEPS} a run may have: \
                     use fewer faces"
                ),
            ));
        }
        Ok(stepper)
    }

    fn output(_input: &AppelInput, items: &[Piece]) -> Value {
        let visible: Vec<Value> = items
            .iter()
            .filter(|p| p.qi == 0)
            .map(|p| json!([[p.from.x, p.from.y], [p.to.x, p.to.y]]))
            .collect();
        json!({ "visible": visible })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(input: &AppelInput) -> (Vec<Piece>, usize) {
        let mut stepper = Appel::stepper(input).expect("valid");
        let mut out = Vec::new();
        let mut steps = 0;
        while stepper.step(&mut out).is_some() {
            let _ = stepper.info();
            let _ = stepper.tables();
            let _ = stepper.scene(&out);
            steps += 1;
        }
        (out, steps)
    }

    #[test]
    fn presets_run_and_walk_every_edge_once() {
        for (name, input) in presets() {
            let (out, steps) = run(&input);
            let stepper = Appel::stepper(&input).expect("valid");
            assert!(steps <= stepper.step_bound(), "{name}");
            let mut walked: Vec<usize> = out.iter().map(|p| p.edge).collect();
            walked.dedup();
            let mut sorted = walked.clone();
            sorted.sort_unstable();
            sorted.dedup();
            assert_eq!(walked.len(), sorted.len(), "{name}: an edge walked twice");
            assert_eq!(sorted.len(), stepper.fixed.followed, "{name}");
            assert!(out.iter().all(|p| p.qi >= 0), "{name}");
        }
    }

    #[test]
    fn a_convex_solid_shows_every_front_edge() {
        let (out, _) = run(&presets()[2].1);
        assert!(out.iter().all(|p| p.qi == 0));
    }
}
