//! Binary space partitioning trees (script 7.2.3): building the tree of polygons, then traversing it
//! from the viewer to get a drawing order.
//!
//! Building (`make_tree`): the root of a list of polygons is its first polygon, or (with
//! `"root": "fewest_splits"`) the one whose plane cuts the fewest of the others (the first of equals).
//! Every other polygon of the list is classified by the signs of the root's plane `A x + B y + C z + D`
//! at its vertices: no vertex behind (negative) puts it in the front list, no vertex in front puts it
//! in the back list, and vertices on both sides split it along the plane into a front part and a back
//! part (vertices within a tolerance of the plane count as on it; a polygon lying in the plane goes
//! to the front list). The two lists become the front and back subtrees, front first.
//!
//! Traversal (`display`): at a node, when the viewer is in front of the node's plane (the plane's
//! value at the viewer is positive), the back subtree is drawn first, then the node's polygon, then the
//! front subtree; otherwise the other way round. The resulting order is a valid painter's order for
//! the given viewer: whatever can cover a polygon from the viewer is drawn after it.
//!
//! A plane's front is the side its normal points to; the normal follows the polygon's vertex order
//! (Newell's normal: a polygon whose projection runs clockwise in the image, x right and y up, has
//! its front towards -z, facing the default viewer), scaled here so that its largest coefficient is
//! 1 in size, which keeps the values readable (`0.5x - z + 4.5 = 0`).
//!
//! The output image (`ids`) paints the pieces in the traversal order over the orthographic projection
//! along +z (the image plane xy, [`super::paint`]). That image is right when the viewer is the default
//! one, far away along -z; for a viewer at a point the order is right for that viewer, but the image
//! still shows the orthographic projection.
//!
//! The scene is a top view: scene x is world x and scene y is world z, so vertical walls (polygons
//! perpendicular to the xz plane, as in the script's Figs. 7.11 and 7.12) appear as segments.

use std::rc::Rc;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::Edit;
use stepwise_core::edit::{Choice, Editor, Field, Place};
use stepwise_core::{
    AlgorithmSpec, Anchor, DEFAULT_MAX_STEPS, DVec2, DVec3, InputError, Listing, Meta, Milestone,
    Panel, Role, Scene, Shape, StepEvent, StepInfo, Stepper, Table, WorldRect,
};

use super::{
    Face, Plane, PolygonSpec, SceneInput, Viewer, edit_scene, face_name, face_role, paint,
};
use crate::clip::num;

/// The registry entry.
pub struct Bsp;

/// How `make_tree` chooses the root of a list.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RootChoice {
    /// The first polygon of the list.
    #[default]
    First,
    /// The polygon whose plane cuts the fewest others of the list (the first of equals).
    FewestSplits,
}

/// The input: a [`SceneInput`] plus how roots are chosen.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BspInput {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The polygons, their index being their id in the output.
    pub polygons: Vec<PolygonSpec>,
    /// Where the viewer is; far along -z when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub viewer: Option<[f64; 3]>,
    /// How roots are chosen: `"first"` (the default) or `"fewest_splits"`.
    #[serde(default)]
    pub root: RootChoice,
}

impl Choice for RootChoice {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::First, "first polygon"),
        (Self::FewestSplits, "fewest splits"),
    ];
}

impl Edit for BspInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        // The viewer's handle sits on the top view: x across, z up the picture.
        let top_view = Place::Point {
            x: 0,
            y: 2,
            scale: 1.0,
        };
        let size = (&mut self.width, &mut self.height);
        edit_scene(
            e,
            size,
            &mut self.polygons,
            &mut self.viewer,
            Some(top_view),
        );
        e.choose(&Field::new("root", "root").omit_first(), &mut self.root);
    }
}

impl BspInput {
    /// The scene part of the input.
    pub fn scene(&self) -> SceneInput {
        SceneInput {
            width: self.width,
            height: self.height,
            polygons: self.polygons.clone(),
            viewer: self.viewer,
        }
    }
}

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
    fn sides_for(&self, node: usize, viewer: &Viewer) -> (Side, Side) {
        if viewer.side(&self.plane_of(node)) > 0.0 {
            (Side::Back, Side::Front)
        } else {
            (Side::Front, Side::Back)
        }
    }

    fn plane_of(&self, node: usize) -> Plane {
        self.pieces[self.nodes[node].piece].plane
    }

    fn resolve(&self, slot: Slot) -> Option<usize> {
        match slot {
            Slot::Root => (!self.nodes.is_empty()).then_some(0),
            Slot::Child(node, side) => self.nodes.get(node).and_then(|n| n.child(side)),
        }
    }

    /// The steps a run takes: per node its root choice, its classifications and its recursion, one
    /// step per empty list, and in the traversal per node a side test and a draw, plus one step per
    /// empty subtree.
    fn step_count(&self, rule: RootChoice) -> usize {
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

fn is_cut(vertices: &[DVec3], plane: &Plane, tolerance: f64) -> bool {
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
enum Slot {
    Root,
    Child(usize, Side),
}

/// A task of the traversal's stack.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Task {
    Visit(Slot),
    Draw(usize),
}

/// What the stepper writes for good.
#[derive(Debug, Clone, PartialEq)]
pub enum BspItem {
    /// A polygon split by a node's plane into two pieces.
    Split {
        /// The piece split.
        piece: String,
        /// The part in front.
        front: Piece,
        /// The part behind.
        back: Piece,
    },
    /// A piece drawn by the traversal, `order` counting from 1.
    Draw {
        /// The drawing number.
        order: usize,
        /// The piece.
        piece: Piece,
    },
}

const LISTING_FIRST: Listing = Listing::new(&[
    "make_tree(list):",
    "  if list is empty: return the empty tree",
    "  root = the first polygon of list",
    "  for each other polygon p of list, by the root plane's values at p's vertices:",
    "    none behind (< 0): add p to the front list",
    "    none in front (> 0): add p to the back list",
    "    both: split p along the plane; front part to the front list, back part to the back list",
    "  return node(make_tree(front list), root, make_tree(back list))",
    "display(tree):",
    "  if tree is empty: return",
    "  if the viewer is in front of the root's plane: first, second = back, front subtree",
    "  else: first, second = front, back subtree",
    "  display(first);  draw the root polygon;  display(second)",
]);

const LISTING_FEWEST: Listing = Listing::new(&[
    "make_tree(list):",
    "  if list is empty: return the empty tree",
    "  for each candidate c of list: splits(c) = polygons of list that c's plane cuts",
    "  root = the candidate with the fewest splits (the first of equals)",
    "  for each other polygon p of list, by the root plane's values at p's vertices:",
    "    none behind (< 0): add p to the front list",
    "    none in front (> 0): add p to the back list",
    "    both: split p along the plane; front part to the front list, back part to the back list",
    "  return node(make_tree(front list), root, make_tree(back list))",
    "display(tree):",
    "  if tree is empty: return",
    "  if the viewer is in front of the root's plane: first, second = back, front subtree",
    "  else: first, second = front, back subtree",
    "  display(first);  draw the root polygon;  display(second)",
]);

/// Listing lines, by meaning (the fewest-splits listing has one line more before the loop).
#[derive(Debug, Clone, Copy)]
struct Lines {
    fewest: bool,
}

impl Lines {
    const EMPTY: u16 = 1;
    const CANDIDATE: u16 = 2;
    fn root(self) -> u16 {
        if self.fewest { 3 } else { 2 }
    }
    fn shift(self, line: u16) -> u16 {
        line + u16::from(self.fewest)
    }
    fn class(self, class: Class) -> u16 {
        self.shift(match class {
            Class::Front | Class::Coplanar => 4,
            Class::Back => 5,
            Class::Split { .. } => 6,
        })
    }
    fn recurse(self) -> u16 {
        self.shift(7)
    }
    fn nil_visit(self) -> u16 {
        self.shift(9)
    }
    fn side(self, in_front: bool) -> u16 {
        self.shift(if in_front { 10 } else { 11 })
    }
    fn draw(self) -> u16 {
        self.shift(12)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Call,
    Candidate { node: usize, at: usize },
    Choose { node: usize },
    Classify { node: usize, at: usize },
    Recurse { node: usize },
    Visit,
    Done,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Last {
    Nothing,
    NilCall(Slot),
    Candidate { node: usize, at: usize },
    Root { node: usize },
    Classified { node: usize, at: usize },
    Recursed { node: usize },
    NilVisit(Slot),
    Side { node: usize, value: f64 },
    Drew { node: usize },
}

/// Everything computed once at the start and shared by all clones.
#[derive(Debug)]
struct Fixed {
    tree: BspTree,
    rule: RootChoice,
    viewer: Viewer,
    /// The top view's extent (world x across, world z up), viewer included.
    bounds: WorldRect,
    /// Each node's position in the tree diagram, or none when the tree is too large to draw.
    layout: Option<Vec<DVec2>>,
    /// For each piece that gets split, the index of its front part.
    parts: Vec<Option<usize>>,
}

/// The state of a BSP run: the tree is built once at the start (see [`BspTree::build`]); the steps
/// replay its construction call by call and then traverse it with a stack.
#[derive(Debug, Clone)]
pub struct BspStepper {
    fixed: Rc<Fixed>,
    next: Next,
    last: Last,
    /// `make_tree` calls waiting, the next on top.
    calls: Vec<Slot>,
    /// Traversal tasks waiting, the next on top.
    tasks: Vec<Task>,
    /// Nodes whose root is chosen.
    nodes_made: usize,
    /// Pieces that exist: the input polygons and the parts of the splits so far.
    pieces_made: usize,
    /// Splits so far.
    splits: usize,
    /// Nodes drawn, in drawing order.
    drawn: Vec<usize>,
    /// Whether the traversal has begun.
    displaying: bool,
}

/// Trees with more nodes than this are shown by the table only.
const MAX_DIAGRAM_NODES: usize = 40;

impl BspStepper {
    /// A stepper at step 0 for validated faces.
    ///
    /// # Errors
    ///
    /// When the tree would be too large (see [`BspTree::build`]) or the run too long.
    pub fn new(faces: &[Face], rule: RootChoice, viewer: Viewer) -> Result<Self, InputError> {
        let tree = BspTree::build(faces, rule)?;
        let steps = tree.step_count(rule);
        if steps > DEFAULT_MAX_STEPS {
            return Err(InputError::TooManySteps {
                limit: DEFAULT_MAX_STEPS,
            });
        }
        let top = faces
            .iter()
            .flat_map(|f| f.vertices.iter().map(|p| DVec2::new(p.x, p.z)));
        let mut bounds =
            WorldRect::around(top).unwrap_or(WorldRect::from_corners(DVec2::ZERO, DVec2::ONE));
        if let Viewer::At(p) = viewer {
            bounds =
                WorldRect::around([bounds.min, bounds.max, DVec2::new(p.x, p.z)]).unwrap_or(bounds);
        }
        let margin = 0.08 * bounds.size().max_element().max(1.0);
        let bounds = bounds.expand(margin);
        let layout = (tree.nodes.len() <= MAX_DIAGRAM_NODES).then(|| diagram_layout(&tree, bounds));
        let mut parts = vec![None; tree.pieces.len()];
        for outcome in tree.nodes.iter().flat_map(|n| n.outcomes.iter()) {
            if let Class::Split { front, .. } = outcome.class {
                parts[outcome.piece] = Some(front);
            }
        }
        Ok(Self {
            fixed: Rc::new(Fixed {
                tree,
                rule,
                viewer,
                bounds,
                layout,
                parts,
            }),
            next: Next::Call,
            last: Last::Nothing,
            calls: vec![Slot::Root],
            tasks: Vec::new(),
            nodes_made: 0,
            pieces_made: faces.len(),
            splits: 0,
            drawn: Vec::new(),
            displaying: false,
        })
    }

    /// The tree the run builds (complete from the start; the steps reveal it).
    pub fn tree(&self) -> &BspTree {
        &self.fixed.tree
    }

    fn lines(&self) -> Lines {
        Lines {
            fewest: self.fixed.rule == RootChoice::FewestSplits,
        }
    }

    fn node(&self, node: usize) -> &BspNode {
        &self.fixed.tree.nodes[node]
    }

    fn piece(&self, piece: usize) -> &Piece {
        &self.fixed.tree.pieces[piece]
    }

    fn node_name(&self, node: usize) -> &str {
        &self.piece(self.node(node).piece).name
    }

    /// The list a call receives.
    fn list_of(&self, slot: Slot) -> Vec<usize> {
        match slot {
            Slot::Root => (0..self.fixed.tree.originals).collect(),
            Slot::Child(node, Side::Front) => self.node(node).front.clone(),
            Slot::Child(node, Side::Back) => self.node(node).back.clone(),
        }
    }

    fn slot_text(&self, slot: Slot) -> String {
        match slot {
            Slot::Root => "all polygons".to_owned(),
            Slot::Child(node, Side::Front) => format!("the front list of {}", self.node_name(node)),
            Slot::Child(node, Side::Back) => format!("the back list of {}", self.node_name(node)),
        }
    }

    fn names(&self, pieces: &[usize]) -> String {
        if pieces.is_empty() {
            return "empty".to_owned();
        }
        let mut names: Vec<&str> = pieces
            .iter()
            .take(12)
            .map(|&p| self.piece(p).name.as_str())
            .collect();
        if pieces.len() > 12 {
            names.push("...");
        }
        names.join(", ")
    }

    /// Whether a piece exists now and has not been split (so it is drawn in the top view).
    fn live(&self, piece: usize) -> bool {
        piece < self.pieces_made && !self.split_already(piece)
    }

    fn split_already(&self, piece: usize) -> bool {
        // A piece is split by at most one node; its parts exist once that step ran.
        self.fixed.parts[piece].is_some_and(|front| front < self.pieces_made)
    }

    /// The node the panels are about: the one being built or traversed (not yet while its root is
    /// being chosen).
    fn current_node(&self) -> Option<usize> {
        match self.last {
            Last::Root { node }
            | Last::Classified { node, .. }
            | Last::Recursed { node }
            | Last::Side { node, .. }
            | Last::Drew { node } => Some(node),
            Last::NilCall(Slot::Child(node, _)) | Last::NilVisit(Slot::Child(node, _)) => {
                Some(node)
            }
            _ => None,
        }
    }

    fn after_root(&self, node: usize) -> Next {
        if self.node(node).outcomes.is_empty() {
            Next::Recurse { node }
        } else {
            Next::Classify { node, at: 0 }
        }
    }

    /// One traversal step: the next task of the display stack.
    fn visit(&mut self, out: &mut Vec<BspItem>) -> Option<(u16, Milestone)> {
        let lines = self.lines();
        let opening = !self.displaying;
        self.displaying = true;
        let Some(task) = self.tasks.pop() else {
            self.next = Next::Done;
            return None;
        };
        let (line, milestone) = match task {
            Task::Visit(slot) => match self.fixed.tree.resolve(slot) {
                None => {
                    self.last = Last::NilVisit(slot);
                    (lines.nil_visit(), Milestone::Line)
                }
                Some(node) => {
                    let fixed = Rc::clone(&self.fixed);
                    let value = fixed.viewer.side(&fixed.tree.plane_of(node));
                    let (first, second) = fixed.tree.sides_for(node, &fixed.viewer);
                    self.tasks.push(Task::Visit(Slot::Child(node, second)));
                    self.tasks.push(Task::Draw(node));
                    self.tasks.push(Task::Visit(Slot::Child(node, first)));
                    self.last = Last::Side { node, value };
                    (lines.side(value > 0.0), Milestone::Line)
                }
            },
            Task::Draw(node) => {
                self.drawn.push(node);
                out.push(BspItem::Draw {
                    order: self.drawn.len(),
                    piece: self.piece(self.node(node).piece).clone(),
                });
                self.last = Last::Drew { node };
                (lines.draw(), Milestone::Write)
            }
        };
        if self.tasks.is_empty() {
            self.next = Next::Done;
        }
        Some((line, if opening { Milestone::Phase } else { milestone }))
    }

    fn after_call(&mut self) -> Next {
        if self.calls.is_empty() {
            self.tasks.push(Task::Visit(Slot::Root));
            Next::Visit
        } else {
            Next::Call
        }
    }
}

impl Stepper for BspStepper {
    type Item = BspItem;

    fn step(&mut self, out: &mut Vec<BspItem>) -> Option<StepEvent> {
        let lines = self.lines();
        let (line, milestone) = match self.next {
            Next::Done => return None,
            Next::Call => {
                let Some(slot) = self.calls.pop() else {
                    // Not reached: a call is always waiting when the next step is one.
                    self.next = Next::Done;
                    return None;
                };
                let node = self.fixed.tree.resolve(slot);
                match node {
                    None => {
                        self.last = Last::NilCall(slot);
                        self.next = self.after_call();
                        (Lines::EMPTY, Milestone::Line)
                    }
                    Some(node) => {
                        if lines.fewest {
                            self.last = Last::Candidate { node, at: 0 };
                            self.next = if self.node(node).list.len() > 1 {
                                Next::Candidate { node, at: 1 }
                            } else {
                                Next::Choose { node }
                            };
                            (Lines::CANDIDATE, Milestone::Line)
                        } else {
                            self.nodes_made = self.nodes_made.max(node + 1);
                            self.last = Last::Root { node };
                            self.next = self.after_root(node);
                            (lines.root(), Milestone::Line)
                        }
                    }
                }
            }
            Next::Candidate { node, at } => {
                self.last = Last::Candidate { node, at };
                self.next = if at + 1 < self.node(node).list.len() {
                    Next::Candidate { node, at: at + 1 }
                } else {
                    Next::Choose { node }
                };
                (Lines::CANDIDATE, Milestone::Line)
            }
            Next::Choose { node } => {
                self.nodes_made = self.nodes_made.max(node + 1);
                self.last = Last::Root { node };
                self.next = self.after_root(node);
                (lines.root(), Milestone::Line)
            }
            Next::Classify { node, at } => {
                let fixed = Rc::clone(&self.fixed);
                let outcome = &fixed.tree.nodes[node].outcomes[at];
                let mut milestone = Milestone::Line;
                if let Class::Split { front, back } = outcome.class {
                    self.pieces_made = self.pieces_made.max(back + 1);
                    self.splits += 1;
                    out.push(BspItem::Split {
                        piece: self.piece(outcome.piece).name.clone(),
                        front: self.piece(front).clone(),
                        back: self.piece(back).clone(),
                    });
                    milestone = Milestone::Write;
                }
                self.last = Last::Classified { node, at };
                self.next = if at + 1 < self.node(node).outcomes.len() {
                    Next::Classify { node, at: at + 1 }
                } else {
                    Next::Recurse { node }
                };
                (lines.class(outcome.class), milestone)
            }
            Next::Recurse { node } => {
                self.calls.push(Slot::Child(node, Side::Back));
                self.calls.push(Slot::Child(node, Side::Front));
                self.last = Last::Recursed { node };
                self.next = Next::Call;
                (lines.recurse(), Milestone::Line)
            }
            Next::Visit => self.visit(out)?,
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let mut info = StepInfo::new(self.narration());
        info = info
            .var("nodes", self.nodes_made as i64)
            .var("splits", self.splits as i64)
            .var("waiting calls", self.calls.len() as i64);
        if let Some(node) = self.current_node() {
            let n = self.node(node);
            info = info
                .var("root", self.node_name(node).to_owned())
                .var("root plane", self.piece(n.piece).plane.equation());
        }
        match self.last {
            Last::Candidate { node, at } => {
                let n = self.node(node);
                let candidate = self.piece(n.list[at]);
                info = info
                    .var("candidate", candidate.name.clone())
                    .var("candidate plane", candidate.plane.equation())
                    .var("splits(candidate)", n.split_counts[at] as i64);
            }
            Last::Classified { node, at } => {
                let outcome = &self.node(node).outcomes[at];
                info = info
                    .var("p", self.piece(outcome.piece).name.clone())
                    .var("values at p", values_text(&outcome.values));
            }
            Last::Side { value, .. } => info = info.var("viewer's value", value),
            _ => {}
        }
        if matches!(
            self.last,
            Last::Side { .. } | Last::Drew { .. } | Last::NilVisit(_)
        ) {
            info = info
                .var("drawn", self.drawn.len() as i64)
                .var("display stack", self.tasks.len() as i64);
        }
        info
    }

    fn tables(&self) -> Vec<Table> {
        let mut tables = vec![self.tree_table()];
        if let Some(table) = self.list_table() {
            tables.push(table);
        }
        if self.displaying {
            tables.push(self.tasks_table());
        } else {
            tables.push(self.calls_table());
        }
        tables
    }

    fn state_bytes(&self) -> usize {
        size_of::<Self>()
            + self.calls.capacity() * size_of::<Slot>()
            + self.tasks.capacity() * size_of::<Task>()
            + self.drawn.capacity() * size_of::<usize>()
    }

    fn scene(&self, _items: &[BspItem]) -> Scene {
        self.top_view()
    }
}

/// Plane values as the panels show them.
fn values_text(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| num(*v))
        .collect::<Vec<_>>()
        .join(", ")
}

impl BspStepper {
    #[allow(
        clippy::too_many_lines,
        reason = "one arm per kind of step reads best as one match"
    )]
    fn narration(&self) -> String {
        match self.last {
            Last::Nothing => format!(
                "Ready: {} polygons; roots are {}.",
                self.fixed.tree.originals,
                match self.fixed.rule {
                    RootChoice::First => "the first polygon of each list",
                    RootChoice::FewestSplits => "the polygons whose planes cut the fewest others",
                }
            ),
            Last::NilCall(slot) => format!(
                "make_tree({}): the list is empty, so this subtree is empty.",
                self.slot_text(slot)
            ),
            Last::Candidate { node, at } => {
                let n = self.node(node);
                let candidate = n.list[at];
                let plane = self.piece(candidate).plane;
                let cut: Vec<usize> = n
                    .list
                    .iter()
                    .copied()
                    .filter(|&p| {
                        p != candidate
                            && is_cut(&self.piece(p).vertices, &plane, self.fixed.tree.tolerance)
                    })
                    .collect();
                let prefix = if at == 0 {
                    format!(
                        "make_tree({}) with {} polygons. ",
                        self.call_text(node),
                        n.list.len()
                    )
                } else {
                    String::new()
                };
                format!(
                    "{prefix}Candidate {}: its plane {} cuts {} of the others{}.",
                    self.piece(candidate).name,
                    plane.equation(),
                    cut.len(),
                    if cut.is_empty() {
                        String::new()
                    } else {
                        format!(" ({})", self.names(&cut))
                    }
                )
            }
            Last::Root { node } => {
                let n = self.node(node);
                let name = self.node_name(node);
                let plane = self.piece(n.piece).plane.equation();
                match self.fixed.rule {
                    RootChoice::First => format!(
                        "make_tree({}) with {} polygons: the root is the first, {name}, with plane {plane}.",
                        self.call_text(node),
                        n.list.len()
                    ),
                    RootChoice::FewestSplits => format!(
                        "The fewest splits, {}, come with {name}: it is the root, with plane {plane}.",
                        n.split_counts.get(n.root_at).copied().unwrap_or(0)
                    ),
                }
            }
            Last::Classified { node, at } => {
                let n = self.node(node);
                let outcome = &n.outcomes[at];
                let name = &self.piece(outcome.piece).name;
                let values = values_text(&outcome.values);
                let root = self.node_name(node);
                match outcome.class {
                    Class::Front => format!(
                        "{name}: {root}'s plane values {values}; none is negative, so {name} is in front: front list."
                    ),
                    Class::Back => format!(
                        "{name}: {root}'s plane values {values}; none is positive, so {name} is behind: back list."
                    ),
                    Class::Coplanar => format!(
                        "{name}: {root}'s plane values {values}; {name} lies in the plane: front list."
                    ),
                    Class::Split { front, back } => format!(
                        "{name}: {root}'s plane values {values} have both signs: split into {} (front list) and {} (back list).",
                        self.piece(front).name,
                        self.piece(back).name
                    ),
                }
            }
            Last::Recursed { node } => {
                let n = self.node(node);
                format!(
                    "Node {} is made: front list [{}], back list [{}]. Build the front subtree first, then the back one.",
                    self.node_name(node),
                    self.names(&n.front),
                    self.names(&n.back)
                )
            }
            Last::NilVisit(slot) => match slot {
                Slot::Root => "The tree is empty: nothing to draw.".to_owned(),
                Slot::Child(node, side) => format!(
                    "display({} subtree of {}): empty, nothing to draw.",
                    side_name(side),
                    self.node_name(node)
                ),
            },
            Last::Side { node, value } => {
                let name = self.node_name(node);
                let (first, second) = self.fixed.tree.sides_for(node, &self.fixed.viewer);
                let place = if value > 0.0 {
                    "in front of"
                } else if value < 0.0 {
                    "behind"
                } else {
                    "on"
                };
                let viewer = match self.fixed.viewer {
                    Viewer::At(_) => format!("the plane's value at the viewer is {}", num(value)),
                    Viewer::FarAlongNegativeZ => format!(
                        "for the viewer far along -z the value's sign is that of -C = {}",
                        num(value)
                    ),
                };
                format!(
                    "display({name}): {viewer}, so the viewer is {place} {name}'s plane: the {} subtree first, then {name}, then the {} subtree.",
                    side_name(first),
                    side_name(second)
                )
            }
            Last::Drew { node } if self.drawn.len() == 1 => format!(
                "Draw {} as number 1: it can hide no other polygon from the viewer, so it goes first.",
                self.node_name(node)
            ),
            Last::Drew { node } => format!(
                "Draw {} as number {}: every polygon it can hide from the viewer has been drawn before it.",
                self.node_name(node),
                self.drawn.len()
            ),
        }
    }

    /// Which call built a node, in words.
    fn call_text(&self, node: usize) -> String {
        match self.node(node).parent {
            None => self.slot_text(Slot::Root),
            Some((parent, side)) => self.slot_text(Slot::Child(parent, side)),
        }
    }

    fn tree_table(&self) -> Table {
        let shown = self.nodes_made;
        let child = |c: Option<usize>| {
            c.filter(|&c| c < self.nodes_made)
                .map_or_else(|| "-".to_owned(), |c| self.node_name(c).to_owned())
        };
        let rows: Vec<Vec<String>> = (0..shown)
            .take(MAX_ROWS)
            .map(|i| {
                let n = self.node(i);
                let order = self
                    .drawn
                    .iter()
                    .position(|&d| d == i)
                    .map_or_else(String::new, |k| (k + 1).to_string());
                vec![
                    i.to_string(),
                    self.node_name(i).to_owned(),
                    child(n.front_child),
                    child(n.back_child),
                    n.depth.to_string(),
                    order,
                ]
            })
            .collect();
        Table {
            title: "BSP tree".to_owned(),
            columns: vec![
                "node",
                "polygon",
                "front child",
                "back child",
                "depth",
                "drawn as",
            ],
            rows: cap_rows(rows, shown),
            highlight: self.current_node().filter(|n| *n < MAX_ROWS),
        }
    }

    /// The list of the node being built, with each entry's verdict so far.
    fn list_table(&self) -> Option<Table> {
        let (node, done, highlight_piece) = match self.last {
            Last::Candidate { node, at } => (node, None, Some(self.node(node).list[at])),
            Last::Root { node } => (node, Some(0), Some(self.node(node).piece)),
            Last::Classified { node, at } => {
                (node, Some(at + 1), Some(self.node(node).outcomes[at].piece))
            }
            Last::Recursed { node } => (node, Some(self.node(node).outcomes.len()), None),
            _ => return None,
        };
        let n = self.node(node);
        let counted = match self.last {
            Last::Candidate { at, .. } => at + 1,
            _ => n.split_counts.len(),
        };
        let fewest = !n.split_counts.is_empty();
        let rows: Vec<Vec<String>> = n
            .list
            .iter()
            .enumerate()
            .take(MAX_ROWS)
            .map(|(i, &p)| {
                let mut row = vec![self.piece(p).name.clone()];
                if fewest {
                    row.push(if i < counted {
                        n.split_counts[i].to_string()
                    } else {
                        String::new()
                    });
                }
                let outcome = n.outcomes.iter().position(|o| o.piece == p);
                let (values, goes) = match (done, outcome) {
                    (Some(_), None) => (String::new(), "root".to_owned()),
                    (Some(done), Some(k)) if k < done => {
                        let o = &n.outcomes[k];
                        let goes = match o.class {
                            Class::Front => "front".to_owned(),
                            Class::Back => "back".to_owned(),
                            Class::Coplanar => "front (in the plane)".to_owned(),
                            Class::Split { front, back } => format!(
                                "split: {} front, {} back",
                                self.piece(front).name,
                                self.piece(back).name
                            ),
                        };
                        (values_text(&o.values), goes)
                    }
                    _ => (String::new(), String::new()),
                };
                row.push(values);
                row.push(goes);
                row
            })
            .collect();
        let columns = if fewest {
            vec!["polygon", "splits as root", "root plane values", "goes to"]
        } else {
            vec!["polygon", "root plane values", "goes to"]
        };
        let highlight = highlight_piece.and_then(|h| n.list.iter().position(|&p| p == h));
        Some(Table {
            title: format!("make_tree({})", self.call_text(node)),
            columns,
            rows: cap_rows(rows, n.list.len()),
            highlight: highlight.filter(|h| *h < MAX_ROWS),
        })
    }

    fn calls_table(&self) -> Table {
        let rows: Vec<Vec<String>> = self
            .calls
            .iter()
            .rev()
            .take(MAX_ROWS)
            .map(|&slot| vec![self.slot_text(slot), self.names(&self.list_of(slot))])
            .collect();
        Table {
            title: "make_tree calls waiting (next first)".to_owned(),
            columns: vec!["call on", "list"],
            rows: cap_rows(rows, self.calls.len()),
            highlight: None,
        }
    }

    fn tasks_table(&self) -> Table {
        let rows: Vec<Vec<String>> = self
            .tasks
            .iter()
            .rev()
            .take(MAX_ROWS)
            .map(|&task| {
                vec![match task {
                    Task::Visit(Slot::Root) => "display(tree)".to_owned(),
                    Task::Visit(Slot::Child(node, side)) => format!(
                        "display({} subtree of {})",
                        side_name(side),
                        self.node_name(node)
                    ),
                    Task::Draw(node) => format!("draw {}", self.node_name(node)),
                }]
            })
            .collect();
        Table {
            title: "Display stack (next first)".to_owned(),
            columns: vec!["task"],
            rows: cap_rows(rows, self.tasks.len()),
            highlight: None,
        }
    }

    /// The top view: pieces as their x-z projections, the current node's plane, the viewer with
    /// lines of sight, drawing numbers; the tree diagram is a panel beside it.
    #[allow(
        clippy::too_many_lines,
        reason = "the layers of the picture are drawn in order, each a few lines"
    )]
    fn top_view(&self) -> Scene {
        let fixed = &self.fixed;
        let tree = &fixed.tree;
        let bounds = fixed.bounds;
        let mut scene = Scene::new(bounds).titled("top view (x across, z up)");
        let top = |p: DVec3| DVec2::new(p.x, p.z);
        let size = bounds.size().max_element();

        // The pieces.
        for (index, piece) in tree.pieces.iter().enumerate() {
            if !self.live(index) {
                continue;
            }
            scene.push(Shape::Polygon {
                points: piece.vertices.iter().map(|p| top(*p)).collect(),
                role: face_role(piece.id),
            });
        }
        // The current node's plane (or the candidate's), dashed across the view, and its sides.
        let focus = match self.last {
            Last::Candidate { node, at } => Some(self.node(node).list[at]),
            _ => self.current_node().map(|node| self.node(node).piece),
        };
        if let Some(focus) = focus {
            let root = self.piece(focus);
            let plane = root.plane;
            let center = root.centroid();
            let normal = DVec2::new(plane.normal.x, plane.normal.z);
            if normal.length() > 1e-9 {
                let unit = normal.normalize();
                let along = unit.perp();
                let at = top(center);
                if let Some((a, b)) = clip_line(at, along, bounds) {
                    scene.dashed(a, b, Role::Guide);
                }
                let offset = unit * size * 0.05;
                scene.text(at + offset, "front", Anchor::Center, Role::Positive);
                scene.text(at - offset, "back", Anchor::Center, Role::Negative);
            } else {
                scene.text(
                    top(center) + DVec2::new(0.0, size * 0.05),
                    format!("plane {} (horizontal)", plane.equation()),
                    Anchor::Center,
                    Role::Guide,
                );
            }
            scene.push(Shape::Polygon {
                points: root.vertices.iter().map(|p| top(*p)).collect(),
                role: Role::Current,
            });
        }
        // The polygon being classified, and where the current node's list went so far.
        let classified = match self.last {
            Last::Classified { node, at } => Some((node, at + 1)),
            Last::Recursed { node } => Some((node, self.node(node).outcomes.len())),
            _ => None,
        };
        if let Some((node, done)) = classified {
            let n = self.node(node);
            for outcome in &n.outcomes[..done] {
                let mark = |scene: &mut Scene, piece: usize, role: Role, label: &str| {
                    let c = top(self.piece(piece).centroid());
                    scene.point(c, label, role);
                };
                match outcome.class {
                    Class::Front | Class::Coplanar => {
                        mark(&mut scene, outcome.piece, Role::Positive, "F");
                    }
                    Class::Back => mark(&mut scene, outcome.piece, Role::Negative, "B"),
                    Class::Split { front, back } => {
                        mark(&mut scene, front, Role::Positive, "F");
                        mark(&mut scene, back, Role::Negative, "B");
                    }
                }
            }
            if let Last::Classified { at, .. } = self.last {
                let outcome = &n.outcomes[at];
                let shown = match outcome.class {
                    Class::Split { front, back } => vec![front, back],
                    _ => vec![outcome.piece],
                };
                for piece in shown {
                    scene.push(Shape::Polygon {
                        points: self.piece(piece).vertices.iter().map(|p| top(*p)).collect(),
                        role: Role::Chosen,
                    });
                }
                if let Class::Split { front, .. } = outcome.class {
                    // The new vertices on the plane.
                    let plane = self.piece(n.piece).plane;
                    for p in &self.piece(front).vertices {
                        if plane.value(*p).abs() <= tree.tolerance * 10.0 {
                            scene.point(top(*p), "", Role::Chosen);
                        }
                    }
                }
            }
        }
        // The polygons a candidate root's plane would cut.
        if let Last::Candidate { node, at } = self.last {
            let n = self.node(node);
            let plane = self.piece(n.list[at]).plane;
            for &p in &n.list {
                if p != n.list[at] && is_cut(&self.piece(p).vertices, &plane, tree.tolerance) {
                    scene.point(top(self.piece(p).centroid()), "cut", Role::Negative);
                }
            }
        }
        // Names of the live pieces.
        for (index, piece) in tree.pieces.iter().enumerate() {
            if self.live(index) {
                let n = DVec2::new(piece.plane.normal.x, piece.plane.normal.z);
                let shift = if n.length() > 1e-9 {
                    n.normalize() * size * 0.025
                } else {
                    DVec2::ZERO
                };
                scene.text(
                    top(piece.centroid()) + shift,
                    piece.name.clone(),
                    Anchor::Center,
                    Role::Label,
                );
            }
        }
        // The viewer and its lines of sight to the piece just drawn.
        let last_drawn = match self.last {
            Last::Drew { node } => Some(self.node(node).piece),
            _ => None,
        };
        match fixed.viewer {
            Viewer::At(p) => {
                let eye = top(p);
                if let Some(piece) = last_drawn {
                    for v in &self.piece(piece).vertices {
                        scene.dashed(eye, top(*v), Role::Guide);
                    }
                }
                scene.point(eye, "viewer", Role::Current);
            }
            Viewer::FarAlongNegativeZ => {
                let bottom = bounds.min.y;
                let middle = (bounds.min.x + bounds.max.x) * 0.5;
                // In the margin below the polygons: an arrow along +z, the viewing direction.
                scene.push(Shape::Arrow {
                    from: DVec2::new(middle, bottom + size * 0.035),
                    to: DVec2::new(middle, bottom + size * 0.075),
                    role: Role::Current,
                });
                scene.text(
                    DVec2::new(middle, bottom + size * 0.015),
                    "viewer far along -z",
                    Anchor::Center,
                    Role::Current,
                );
                if let Some(piece) = last_drawn {
                    for v in &self.piece(piece).vertices {
                        scene.dashed(DVec2::new(v.x, bottom), top(*v), Role::Guide);
                    }
                }
            }
        }
        // Drawing numbers.
        for (k, &node) in self.drawn.iter().enumerate() {
            let role = if Some(node) == self.current_node() && last_drawn.is_some() {
                Role::Current
            } else {
                Role::Chosen
            };
            scene.point(
                top(self.piece(self.node(node).piece).centroid()),
                (k + 1).to_string(),
                role,
            );
        }
        if let Some(diagram) = self.diagram() {
            scene.add_panel(Panel::Scene(Box::new(diagram)));
        }
        scene
    }

    /// The tree diagram: nodes made so far, front children on the left.
    fn diagram(&self) -> Option<Scene> {
        let layout = self.fixed.layout.as_ref()?;
        let margin = DVec2::splat(self.fixed.bounds.size().y * 0.08);
        let view = WorldRect::around(layout.iter().copied())?;
        let view = WorldRect::from_corners(view.min - margin, view.max + margin);
        let mut scene = Scene::new(view).titled("BSP tree (front left, back right)");
        let current = self.current_node();
        for (index, node) in self
            .fixed
            .tree
            .nodes
            .iter()
            .enumerate()
            .take(self.nodes_made)
        {
            for (side, child) in [
                (Side::Front, node.front_child),
                (Side::Back, node.back_child),
            ] {
                if let Some(child) = child.filter(|c| *c < self.nodes_made) {
                    let role = match side {
                        Side::Front => Role::Positive,
                        Side::Back => Role::Negative,
                    };
                    scene.segment(layout[index], layout[child], role);
                }
            }
            let role = if Some(index) == current {
                Role::Current
            } else {
                face_role(self.piece(node.piece).id)
            };
            scene.point(layout[index], self.node_name(index).to_owned(), role);
        }
        Some(scene)
    }
}

/// Positions of the nodes in the tree diagram: in-order across (front subtrees left), depth down,
/// at the top view's scale.
fn diagram_layout(tree: &BspTree, bounds: WorldRect) -> Vec<DVec2> {
    let count = tree.nodes.len();
    let mut column = vec![0_usize; count];
    // In-order walk: front subtree, node, back subtree.
    let mut next = 0;
    let mut stack: Vec<(usize, bool)> = if count > 0 { vec![(0, false)] } else { vec![] };
    while let Some((node, expanded)) = stack.pop() {
        if expanded {
            column[node] = next;
            next += 1;
            continue;
        }
        let n = &tree.nodes[node];
        if let Some(back) = n.back_child {
            stack.push((back, false));
        }
        stack.push((node, true));
        if let Some(front) = n.front_child {
            stack.push((front, false));
        }
    }
    let height = bounds.size().y;
    let depth = tree.nodes.iter().map(|n| n.depth).max().unwrap_or(0).max(1) as f64;
    let spacing = height * 0.12;
    let row = (height * 0.85 / depth).min(spacing * 1.5);
    let left = bounds.max.x + spacing;
    let top = bounds.max.y - height * 0.1;
    tree.nodes
        .iter()
        .enumerate()
        .map(|(i, n)| {
            DVec2::new(
                left + column[i] as f64 * spacing,
                top - n.depth as f64 * row,
            )
        })
        .collect()
}

/// The part of the line through `at` along `direction` inside `rect`.
fn clip_line(at: DVec2, direction: DVec2, rect: WorldRect) -> Option<(DVec2, DVec2)> {
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for axis in 0..2 {
        let (p, d, min, max) = (at[axis], direction[axis], rect.min[axis], rect.max[axis]);
        if d.abs() < 1e-12 {
            if p < min || p > max {
                return None;
            }
        } else {
            let (a, b) = ((min - p) / d, (max - p) / d);
            lo = lo.max(a.min(b));
            hi = hi.min(a.max(b));
        }
    }
    (lo < hi).then(|| (at + direction * lo, at + direction * hi))
}

fn side_name(side: Side) -> &'static str {
    match side {
        Side::Front => "front",
        Side::Back => "back",
    }
}

/// Tables longer than this show their first rows and a count of the rest.
const MAX_ROWS: usize = 64;

fn cap_rows(mut rows: Vec<Vec<String>>, total: usize) -> Vec<Vec<String>> {
    if total > rows.len() {
        let columns = rows.first().map_or(1, Vec::len);
        let mut last = vec![format!("... {} more", total - rows.len())];
        last.resize(columns, String::new());
        rows.push(last);
    }
    rows
}

/// Inputs that show the algorithm well, named for the app.
pub mod presets {
    use super::{BspInput, RootChoice};
    use crate::hidden::PolygonSpec;

    /// A vertical wall standing on the segment from `(x0, z0)` to `(x1, z1)` of the floor, from
    /// y = 2 to y = 12.
    fn wall(from: [f64; 2], to: [f64; 2]) -> PolygonSpec {
        let (low, high) = (2.0, 12.0);
        PolygonSpec {
            // This order makes the normal point towards -z, the viewers' side.
            vertices: vec![
                [from[0], low, from[1]],
                [from[0], high, from[1]],
                [to[0], high, to[1]],
                [to[0], low, to[1]],
            ],
        }
    }

    fn walls_scene(viewer: Option<[f64; 3]>, root: RootChoice) -> BspInput {
        BspInput {
            width: 26,
            height: 14,
            polygons: vec![
                wall([3.0, 6.0], [11.0, 10.0]),
                wall([14.0, 15.0], [20.0, 9.0]),
                wall([2.0, 14.0], [8.0, 16.0]),
                wall([13.0, 3.0], [22.0, 6.0]),
                wall([6.0, 19.0], [17.0, 21.0]),
            ],
            viewer,
            root,
        }
    }

    /// Five walls seen from above like the script's Fig. 7.11, the viewer in front: the first
    /// polygon as root splits one wall.
    pub fn walls() -> BspInput {
        walls_scene(Some([12.0, 7.0, -4.0]), RootChoice::First)
    }

    /// The same walls with the fewest-splits root choice: no wall is split.
    pub fn walls_fewest_splits() -> BspInput {
        walls_scene(Some([12.0, 7.0, -4.0]), RootChoice::FewestSplits)
    }

    /// The same walls seen from behind and to the side (Fig. 7.12's second viewer).
    pub fn walls_from_behind() -> BspInput {
        walls_scene(Some([24.0, 7.0, 26.0]), RootChoice::First)
    }

    /// The same walls for the default viewer far along -z: the order paints the image correctly.
    pub fn walls_far_viewer() -> BspInput {
        walls_scene(None, RootChoice::First)
    }

    /// Every preset with a name for the app.
    pub fn all() -> Vec<(&'static str, BspInput)> {
        vec![
            ("walls (Fig. 7.11), first roots", walls()),
            ("walls, fewest splits", walls_fewest_splits()),
            ("walls seen from behind", walls_from_behind()),
            ("walls, viewer far along -z", walls_far_viewer()),
        ]
    }
}

impl AlgorithmSpec for Bsp {
    type Input = BspInput;
    type Stepper = BspStepper;

    const META: Meta = Meta {
        id: "hidden.bsp",
        title: "BSP tree",
        section: "7.2.3",
        chapter: crate::chapters::HIDDEN,
    };

    fn presets() -> Vec<(&'static str, BspInput)> {
        presets::all()
    }

    fn example_input() -> BspInput {
        presets::walls()
    }

    fn listing(input: &BspInput) -> Listing {
        match input.root {
            RootChoice::First => LISTING_FIRST,
            RootChoice::FewestSplits => LISTING_FEWEST,
        }
    }

    fn stepper(input: &BspInput) -> Result<BspStepper, InputError> {
        let scene = input.scene();
        let faces = scene.faces()?;
        let viewer = scene.viewer()?;
        BspStepper::new(&faces, input.root, viewer)
    }

    /// `null` until every piece is drawn, then the ids painted in drawing order, the order as
    /// `[polygon id, piece name]` pairs, and the number of splits.
    fn output(input: &BspInput, items: &[BspItem]) -> Value {
        let mut splits = 0;
        let mut drawn = Vec::new();
        for item in items {
            match item {
                BspItem::Split { .. } => splits += 1,
                BspItem::Draw { piece, .. } => drawn.push(piece),
            }
        }
        // Each split turns one piece into two; the run ends when all pieces are drawn.
        if drawn.len() < input.polygons.len() + splits {
            return Value::Null;
        }
        let pieces: Vec<(usize, Vec<DVec2>)> = drawn
            .iter()
            .map(|p| (p.id, p.vertices.iter().map(|v| v.truncate()).collect()))
            .collect();
        let ids = paint(&pieces, input.width as usize, input.height as usize);
        json!({
            "ids": ids.to_json(),
            "order": drawn.iter().map(|p| json!([p.id, p.name])).collect::<Vec<_>>(),
            "splits": splits,
        })
    }
}
