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

mod draw;
mod input;
mod narration;
pub mod presets;
mod stepper;
mod tree;

use serde_json::{Value, json};
use stepwise_core::{AlgorithmSpec, DVec2, InputError, Listing, Meta};

pub use input::{BspInput, RootChoice};
pub use stepper::{BspItem, BspStepper};
pub use tree::{BspNode, BspTree, Class, MAX_PIECES, Outcome, Piece, Side};

use super::paint;

/// The registry entry.
pub struct Bsp;

stepwise_core::listing! {
    /// The lines of the listing whose roots are the first polygons of their lists.
    enum FirstLine {
        /// The heading of the build.
        #[allow(dead_code, reason = "a heading: no step executes it")]
        MakeTree => "make_tree(list):",
        /// An empty list makes the empty tree.
        Empty => "  if list is empty: return the empty tree",
        /// The root is the list's first polygon.
        Root => "  root = the first polygon of list",
        /// The loop over the others.
        #[allow(dead_code, reason = "a loop heading: each step is one of the cases below it")]
        ForEach => "  for each other polygon p of list, by the root plane's values at p's vertices:",
        /// In front (or in the plane): the front list.
        Front => "    none behind (< 0): add p to the front list",
        /// Behind: the back list.
        Back => "    none in front (> 0): add p to the back list",
        /// Both sides: split.
        Split => "    both: split p along the plane; front part to the front list, back part to the back list",
        /// Build the subtrees.
        Recurse => "  return node(make_tree(front list), root, make_tree(back list))",
        /// The heading of the traversal.
        #[allow(dead_code, reason = "a heading: no step executes it")]
        Display => "display(tree):",
        /// An empty subtree draws nothing.
        NilVisit => "  if tree is empty: return",
        /// The viewer in front: back subtree first.
        InFront => "  if the viewer is in front of the root's plane: first, second = back, front subtree",
        /// Otherwise: front subtree first.
        Behind => "  else: first, second = front, back subtree",
        /// Draw the root between the subtrees.
        Draw => "  display(first);  draw the root polygon;  display(second)",
    }
}

stepwise_core::listing! {
    /// The lines of the listing whose roots cut the fewest others: one line more before the loop.
    enum FewestLine {
        /// The heading of the build.
        #[allow(dead_code, reason = "a heading: no step executes it")]
        MakeTree => "make_tree(list):",
        /// An empty list makes the empty tree.
        Empty => "  if list is empty: return the empty tree",
        /// Count the splits of one candidate.
        Candidate => "  for each candidate c of list: splits(c) = polygons of list that c's plane cuts",
        /// The root is the candidate with the fewest splits.
        Root => "  root = the candidate with the fewest splits (the first of equals)",
        /// The loop over the others.
        #[allow(dead_code, reason = "a loop heading: each step is one of the cases below it")]
        ForEach => "  for each other polygon p of list, by the root plane's values at p's vertices:",
        /// In front (or in the plane): the front list.
        Front => "    none behind (< 0): add p to the front list",
        /// Behind: the back list.
        Back => "    none in front (> 0): add p to the back list",
        /// Both sides: split.
        Split => "    both: split p along the plane; front part to the front list, back part to the back list",
        /// Build the subtrees.
        Recurse => "  return node(make_tree(front list), root, make_tree(back list))",
        /// The heading of the traversal.
        #[allow(dead_code, reason = "a heading: no step executes it")]
        Display => "display(tree):",
        /// An empty subtree draws nothing.
        NilVisit => "  if tree is empty: return",
        /// The viewer in front: back subtree first.
        InFront => "  if the viewer is in front of the root's plane: first, second = back, front subtree",
        /// Otherwise: front subtree first.
        Behind => "  else: first, second = front, back subtree",
        /// Draw the root between the subtrees.
        Draw => "  display(first);  draw the root polygon;  display(second)",
    }
}

/// Listing lines, by meaning, in the listing of the run's root rule.
#[derive(Debug, Clone, Copy)]
struct Lines {
    fewest: bool,
}

impl Lines {
    /// The line of the fewest-splits listing or of the first-root one.
    fn pick(self, first: FirstLine, fewest: FewestLine) -> u16 {
        if self.fewest {
            fewest.into()
        } else {
            first.into()
        }
    }
    fn empty(self) -> u16 {
        self.pick(FirstLine::Empty, FewestLine::Empty)
    }
    fn root(self) -> u16 {
        self.pick(FirstLine::Root, FewestLine::Root)
    }
    fn class(self, class: Class) -> u16 {
        match class {
            Class::Front | Class::Coplanar => self.pick(FirstLine::Front, FewestLine::Front),
            Class::Back => self.pick(FirstLine::Back, FewestLine::Back),
            Class::Split { .. } => self.pick(FirstLine::Split, FewestLine::Split),
        }
    }
    fn recurse(self) -> u16 {
        self.pick(FirstLine::Recurse, FewestLine::Recurse)
    }
    fn nil_visit(self) -> u16 {
        self.pick(FirstLine::NilVisit, FewestLine::NilVisit)
    }
    fn side(self, in_front: bool) -> u16 {
        if in_front {
            self.pick(FirstLine::InFront, FewestLine::InFront)
        } else {
            self.pick(FirstLine::Behind, FewestLine::Behind)
        }
    }
    fn draw(self) -> u16 {
        self.pick(FirstLine::Draw, FewestLine::Draw)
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
            RootChoice::First => FirstLine::LISTING,
            RootChoice::FewestSplits => FewestLine::LISTING,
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
