//! The state machine: replaying the build call by call, then the traversal with a stack.

use std::rc::Rc;

use stepwise_core::{
    DEFAULT_MAX_STEPS, DVec2, InputError, Milestone, Scene, StepEvent, StepInfo, Stepper, Table,
    WorldRect,
};

use super::draw::diagram_layout;
use super::narration::values_text;
use super::tree::{Slot, Task};
use super::{BspNode, BspTree, Class, FewestLine, Lines, Piece, RootChoice, Side};
use crate::hidden::{Face, Viewer};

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

/// What the last step did, for the panels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Last {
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
pub(super) struct Fixed {
    pub(super) tree: BspTree,
    pub(super) rule: RootChoice,
    pub(super) viewer: Viewer,
    /// The top view's extent (world x across, world z up), viewer included.
    pub(super) bounds: WorldRect,
    /// Each node's position in the tree diagram, or none when the tree is too large to draw.
    pub(super) layout: Option<Vec<DVec2>>,
    /// For each piece that gets split, the index of its front part.
    parts: Vec<Option<usize>>,
}

/// The state of a BSP run: the tree is built once at the start (see [`BspTree::build`]); the steps
/// replay its construction call by call and then traverse it with a stack.
#[derive(Debug, Clone)]
pub struct BspStepper {
    pub(super) fixed: Rc<Fixed>,
    next: Next,
    pub(super) last: Last,
    /// `make_tree` calls waiting, the next on top.
    pub(super) calls: Vec<Slot>,
    /// Traversal tasks waiting, the next on top.
    pub(super) tasks: Vec<Task>,
    /// Nodes whose root is chosen.
    pub(super) nodes_made: usize,
    /// Pieces that exist: the input polygons and the parts of the splits so far.
    pieces_made: usize,
    /// Splits so far.
    splits: usize,
    /// Nodes drawn, in drawing order.
    pub(super) drawn: Vec<usize>,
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

    pub(super) fn node(&self, node: usize) -> &BspNode {
        &self.fixed.tree.nodes[node]
    }

    pub(super) fn piece(&self, piece: usize) -> &Piece {
        &self.fixed.tree.pieces[piece]
    }

    pub(super) fn node_name(&self, node: usize) -> &str {
        &self.piece(self.node(node).piece).name
    }

    /// The list a call receives.
    pub(super) fn list_of(&self, slot: Slot) -> Vec<usize> {
        match slot {
            Slot::Root => (0..self.fixed.tree.originals).collect(),
            Slot::Child(node, Side::Front) => self.node(node).front.clone(),
            Slot::Child(node, Side::Back) => self.node(node).back.clone(),
        }
    }

    pub(super) fn slot_text(&self, slot: Slot) -> String {
        match slot {
            Slot::Root => "all polygons".to_owned(),
            Slot::Child(node, Side::Front) => format!("the front list of {}", self.node_name(node)),
            Slot::Child(node, Side::Back) => format!("the back list of {}", self.node_name(node)),
        }
    }

    pub(super) fn names(&self, pieces: &[usize]) -> String {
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
    pub(super) fn live(&self, piece: usize) -> bool {
        piece < self.pieces_made && !self.split_already(piece)
    }

    fn split_already(&self, piece: usize) -> bool {
        // A piece is split by at most one node; its parts exist once that step ran.
        self.fixed.parts[piece].is_some_and(|front| front < self.pieces_made)
    }

    /// The node the panels are about: the one being built or traversed (not yet while its root is
    /// being chosen).
    pub(super) fn current_node(&self) -> Option<usize> {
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
                        (lines.empty(), Milestone::Line)
                    }
                    Some(node) => {
                        if lines.fewest {
                            self.last = Last::Candidate { node, at: 0 };
                            self.next = if self.node(node).list.len() > 1 {
                                Next::Candidate { node, at: 1 }
                            } else {
                                Next::Choose { node }
                            };
                            (u16::from(FewestLine::Candidate), Milestone::Line)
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
                (u16::from(FewestLine::Candidate), Milestone::Line)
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
