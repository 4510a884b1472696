//! Narration text, and the tables of the tree, the list being built and the stacks.

use stepwise_core::Table;

use super::stepper::Last;
use super::tree::{Slot, Task, is_cut};
use super::{BspStepper, Class, RootChoice, Side};
use crate::clip::num;
use crate::hidden::Viewer;

/// Plane values as the panels show them.
pub(super) fn values_text(values: &[f64]) -> String {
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
    pub(super) fn narration(&self) -> String {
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

    pub(super) fn tree_table(&self) -> Table {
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
            rows: Table::capped(rows, shown),
            highlight: self.current_node().filter(|n| *n < MAX_ROWS),
        }
    }

    /// The list of the node being built, with each entry's verdict so far.
    pub(super) fn list_table(&self) -> Option<Table> {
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
            rows: Table::capped(rows, n.list.len()),
            highlight: highlight.filter(|h| *h < MAX_ROWS),
        })
    }

    pub(super) fn calls_table(&self) -> Table {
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
            rows: Table::capped(rows, self.calls.len()),
            highlight: None,
        }
    }

    pub(super) fn tasks_table(&self) -> Table {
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
            rows: Table::capped(rows, self.tasks.len()),
            highlight: None,
        }
    }
}

fn side_name(side: Side) -> &'static str {
    match side {
        Side::Front => "front",
        Side::Back => "back",
    }
}

/// Tables longer than this show their first rows and a count of the rest.
const MAX_ROWS: usize = 64;
