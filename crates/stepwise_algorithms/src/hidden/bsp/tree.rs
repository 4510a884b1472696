//! The tree: pieces, nodes, building it with splits (`make_tree`) and the drawing order (`display`).

use stepwise_core::{DVec3, InputError};

use super::RootChoice;
use crate::hidden::{Face, Plane, Viewer, face_name};

/// A polygon or a part of one left by splits.
#[derive(Debug, Clone, PartialEq)]
pub struct Piece {
    /// The id of the polygon it is part of.
    pub id: usize,
    /// Its name: the polygon's (`P3`), with `f` or `b` appended for the front or back part of each
    /// split (`P3fb`).
    pub name: String,
    /// Its vertices, in the polygon's order.
    pub vertices: Vec<DVec3>,
    /// The polygon's plane, scaled so that its largest coefficient of x, y, z is 1 in size.
    pub plane: Plane,
}

impl Piece {
    /// The mean of the vertices.
    pub fn centroid(&self) -> DVec3 {
        self.vertices.iter().copied().sum::<DVec3>() / self.vertices.len().max(1) as f64
    }
}

/// Where a polygon of a list goes with respect to the root's plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Class {
    /// No vertex behind, some in front: the front list.
    Front,
    /// No vertex in front, some behind: the back list.
    Back,
    /// Every vertex on the plane: the front list.
    Coplanar,
    /// Vertices on both sides: split into two new pieces (indices into [`BspTree::pieces`]).
    Split {
        /// The part in front.
        front: usize,
        /// The part behind.
        back: usize,
    },
}

/// One polygon of a list classified against the root.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// The piece classified.
    pub piece: usize,
    /// The root plane's value at each of its vertices.
    pub values: Vec<f64>,
    /// The verdict.
    pub class: Class,
}

/// Which side of its parent a subtree hangs on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// The front subtree.
    Front,
    /// The back subtree.
    Back,
}

/// A node of the tree: one `make_tree` call on a non-empty list.
#[derive(Debug, Clone, PartialEq)]
pub struct BspNode {
    /// The root piece (index into [`BspTree::pieces`]).
    pub piece: usize,
    /// The list the call received, in order.
    pub list: Vec<usize>,
    /// With fewest-splits roots, how many others of the list each list entry's plane cuts; empty
    /// otherwise.
    pub split_counts: Vec<usize>,
    /// The root's position in `list`.
    pub root_at: usize,
    /// The other entries of `list`, in order, classified.
    pub outcomes: Vec<Outcome>,
    /// The front list (pieces in front of or in the root's plane).
    pub front: Vec<usize>,
    /// The back list.
    pub back: Vec<usize>,
    /// The front subtree's node, if the front list is not empty.
    pub front_child: Option<usize>,
    /// The back subtree's node.
    pub back_child: Option<usize>,
    /// The parent and the side this node hangs on; `None` for the root.
    pub parent: Option<(usize, Side)>,
    /// Depth in the tree, 0 at the root.
    pub depth: usize,
}

impl BspNode {
    /// The subtree on `side`.
    pub fn child(&self, side: Side) -> Option<usize> {
        match side {
            Side::Front => self.front_child,
            Side::Back => self.back_child,
        }
    }
}

/// A built tree: every piece made and every node, in the order `make_tree` creates them (pre-order,
/// front subtree first).
#[derive(Debug, Clone, PartialEq)]
pub struct BspTree {
    /// The input polygons first (piece `i` is polygon `i`), then the parts of each split, front part
    /// first, in the order the splits happen.
    pub pieces: Vec<Piece>,
    /// The nodes; node 0 is the root.
    pub nodes: Vec<BspNode>,
    /// Distance (in plane values) within which a vertex counts as on a plane.
    pub tolerance: f64,
    /// How many input polygons there are (the first pieces).
    pub originals: usize,
}

/// The most pieces a tree may have: each becomes a few steps and is drawn in the scene.
pub const MAX_PIECES: usize = 50_000;

/// How many candidate-against-polygon tests the fewest-splits choice may make in all.
const MAX_CANDIDATE_TESTS: usize = 1 << 24;

impl BspTree {
    /// Builds the tree of validated faces with the given root rule.
    ///
    /// # Errors
    ///
    /// When the splits would make more than [`MAX_PIECES`] pieces, or choosing fewest-split roots
    /// would take too long; the message says so.
    pub fn build(faces: &[Face], rule: RootChoice) -> Result<Self, InputError> {
        let scale = faces
            .iter()
            .flat_map(|f| f.vertices.iter())
            .fold(1.0_f64, |m, p| m.max(p.abs().max_element()));
        let mut tree = Self {
            pieces: faces
                .iter()
                .map(|face| Piece {
                    id: face.id,
                    name: face_name(face.id),
                    vertices: face.vertices.clone(),
                    plane: scaled(face.plane),
                })
                .collect(),
            nodes: Vec::new(),
            tolerance: 1e-9 * scale,
            originals: faces.len(),
        };
        let mut calls = vec![Call {
            list: (0..faces.len()).collect(),
            parent: None,
            depth: 0,
        }];
        let mut candidate_tests = 0_usize;
        while let Some(call) = calls.pop() {
            if call.list.is_empty() {
                continue;
            }
            let (root_at, split_counts) = match rule {
                RootChoice::First => (0, Vec::new()),
                RootChoice::FewestSplits => {
                    candidate_tests += call.list.len() * call.list.len();
                    if candidate_tests > MAX_CANDIDATE_TESTS {
                        return Err(InputError::field(
                            "root",
                            "choosing the fewest-splits roots would test too many pairs of polygons; use \"first\"",
                        ));
                    }
                    tree.fewest_splits(&call.list)
                }
            };
            let index = tree.nodes.len();
            let node = tree.partition(call, root_at, split_counts)?;
            if let Some((parent, side)) = node.parent {
                match side {
                    Side::Front => tree.nodes[parent].front_child = Some(index),
                    Side::Back => tree.nodes[parent].back_child = Some(index),
                }
            }
            // Popped in reverse: the front list's call comes first.
            for (side, list) in [(Side::Back, &node.back), (Side::Front, &node.front)] {
                calls.push(Call {
                    list: list.clone(),
                    parent: Some((index, side)),
                    depth: node.depth + 1,
                });
            }
            tree.nodes.push(node);
        }
        Ok(tree)
    }

    /// For each entry of `list`, how many others its plane cuts; and the position of the first with
    /// the fewest.
    fn fewest_splits(&self, list: &[usize]) -> (usize, Vec<usize>) {
        let counts: Vec<usize> = list
            .iter()
            .map(|&c| {
                let plane = self.pieces[c].plane;
                list.iter()
                    .filter(|&&p| {
                        p != c && is_cut(&self.pieces[p].vertices, &plane, self.tolerance)
                    })
                    .count()
            })
            .collect();
        let best = (0..list.len()).min_by_key(|&i| (counts[i], i)).unwrap_or(0);
        (best, counts)
    }

    /// Classifies the call's list against its root at `root_at`, splitting where needed: the node
    /// without children yet.
    fn partition(
        &mut self,
        call: Call,
        root_at: usize,
        split_counts: Vec<usize>,
    ) -> Result<BspNode, InputError> {
        let root = call.list[root_at];
        let plane = self.pieces[root].plane;
        let (mut front, mut back, mut outcomes) = (Vec::new(), Vec::new(), Vec::new());
        for (i, &p) in call.list.iter().enumerate() {
            if i == root_at {
                continue;
            }
            let values: Vec<f64> = self.pieces[p]
                .vertices
                .iter()
                .map(|v| plane.value(*v))
                .collect();
            let class = match classify(&values, self.tolerance) {
                Verdict::Front => Class::Front,
                Verdict::Back => Class::Back,
                Verdict::Coplanar => Class::Coplanar,
                Verdict::Split => {
                    let piece = &self.pieces[p];
                    let (front_part, back_part) = split(&piece.vertices, &values, self.tolerance);
                    let part = |suffix: char, vertices: Vec<DVec3>| Piece {
                        id: piece.id,
                        name: format!("{}{suffix}", piece.name),
                        vertices,
                        plane: piece.plane,
                    };
                    let parts = [part('f', front_part), part('b', back_part)];
                    let at = self.pieces.len();
                    self.pieces.extend(parts);
                    if self.pieces.len() > MAX_PIECES {
                        return Err(InputError::field(
                            "polygons",
                            format!(
                                "the splits would make more than {MAX_PIECES} pieces; give fewer polygons"
                            ),
                        ));
                    }
                    Class::Split {
                        front: at,
                        back: at + 1,
                    }
                }
            };
            match class {
                Class::Front | Class::Coplanar => front.push(p),
                Class::Back => back.push(p),
                Class::Split { front: f, back: b } => {
                    front.push(f);
                    back.push(b);
                }
            }
            outcomes.push(Outcome {
                piece: p,
                values,
                class,
            });
        }
        Ok(BspNode {
            piece: root,
            list: call.list,
            split_counts,
            root_at,
            outcomes,
            front,
            back,
            front_child: None,
            back_child: None,
            parent: call.parent,
            depth: call.depth,
        })
    }

    /// How many splits the build made (each adds two pieces and retires one).
    pub fn splits(&self) -> usize {
        (self.pieces.len() - self.originals) / 2
    }

    /// The drawing order for `viewer`: node indices, as the traversal draws them.
    pub fn order(&self, viewer: &Viewer) -> Vec<usize> {
        let mut order = Vec::with_capacity(self.nodes.len());
        let mut tasks = vec![Task::Visit(Slot::Root)];
        while let Some(task) = tasks.pop() {
            match task {
                Task::Visit(slot) => {
                    if let Some(node) = self.resolve(slot) {
                        let (first, second) = self.sides_for(node, viewer);
                        tasks.push(Task::Visit(Slot::Child(node, second)));
                        tasks.push(Task::Draw(node));
                        tasks.push(Task::Visit(Slot::Child(node, first)));
                    }
                }
                Task::Draw(node) => order.push(node),
            }
        }
        order
    }

    /// Which subtree the traversal visits first and second at `node`: back first when the viewer is
    /// in front of the node's plane.
    pub(super) fn sides_for(&self, node: usize, viewer: &Viewer) -> (Side, Side) {
        if viewer.side(&self.plane_of(node)) > 0.0 {
            (Side::Back, Side::Front)
        } else {
            (Side::Front, Side::Back)
        }
    }

    pub(super) fn plane_of(&self, node: usize) -> Plane {
        self.pieces[self.nodes[node].piece].plane
    }

    pub(super) fn resolve(&self, slot: Slot) -> Option<usize> {
        match slot {
            Slot::Root => (!self.nodes.is_empty()).then_some(0),
            Slot::Child(node, side) => self.nodes.get(node).and_then(|n| n.child(side)),
        }
    }

    /// The steps a run takes: per node its root choice, its classifications and its recursion, one
    /// step per empty list, and in the traversal per node a side test and a draw, plus one step per
    /// empty subtree.
    pub(super) fn step_count(&self, rule: RootChoice) -> usize {
        let choose: usize = match rule {
            RootChoice::First => self.nodes.len(),
            RootChoice::FewestSplits => self.nodes.iter().map(|n| n.list.len() + 1).sum(),
        };
        let classify: usize = self.nodes.iter().map(|n| n.outcomes.len()).sum();
        let nils = self.nodes.len() + 1;
        choose + classify + self.nodes.len() + nils + 2 * self.nodes.len() + nils
    }
}

/// A `make_tree` call waiting during the build.
struct Call {
    list: Vec<usize>,
    parent: Option<(usize, Side)>,
    depth: usize,
}

/// The plane scaled so that its largest coefficient of x, y and z is 1 in size (the sign kept).
fn scaled(plane: Plane) -> Plane {
    let largest = plane.normal.abs().max_element();
    if largest > 0.0 {
        Plane {
            normal: plane.normal / largest,
            d: plane.d / largest,
        }
    } else {
        plane
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Verdict {
    Front,
    Back,
    Coplanar,
    Split,
}

/// The sign of a plane value, zero within the tolerance.
fn sign(value: f64, tolerance: f64) -> i8 {
    if value > tolerance {
        1
    } else if value < -tolerance {
        -1
    } else {
        0
    }
}

fn classify(values: &[f64], tolerance: f64) -> Verdict {
    let ahead = values.iter().any(|v| sign(*v, tolerance) > 0);
    let behind = values.iter().any(|v| sign(*v, tolerance) < 0);
    match (ahead, behind) {
        (true, true) => Verdict::Split,
        (true, false) => Verdict::Front,
        (false, true) => Verdict::Back,
        (false, false) => Verdict::Coplanar,
    }
}

pub(super) fn is_cut(vertices: &[DVec3], plane: &Plane, tolerance: f64) -> bool {
    let values: Vec<f64> = vertices.iter().map(|v| plane.value(*v)).collect();
    classify(&values, tolerance) == Verdict::Split
}

/// Splits a convex polygon whose vertices have plane values on both sides: each vertex goes to the
/// side of its sign (both for one on the plane), and where an edge crosses the plane from one side to
/// the other the crossing point goes to both parts.
fn split(vertices: &[DVec3], values: &[f64], tolerance: f64) -> (Vec<DVec3>, Vec<DVec3>) {
    let (mut front, mut back) = (Vec::new(), Vec::new());
    let count = vertices.len();
    for here in 0..count {
        let next = (here + 1) % count;
        let (start, end) = (vertices[here], vertices[next]);
        let (side, next_side) = (sign(values[here], tolerance), sign(values[next], tolerance));
        if side >= 0 {
            front.push(start);
        }
        if side <= 0 {
            back.push(start);
        }
        if side * next_side < 0 {
            let t = values[here] / (values[here] - values[next]);
            let crossing = start + (end - start) * t;
            front.push(crossing);
            back.push(crossing);
        }
    }
    (front, back)
}

/// A `make_tree` call or a subtree: the whole list, or a node's front or back list.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Slot {
    /// The whole list: the first call.
    Root,
    /// A node's front or back list.
    Child(usize, Side),
}

/// A task of the traversal's stack.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Task {
    /// Display a subtree.
    Visit(Slot),
    /// Draw a node's polygon.
    Draw(usize),
}
