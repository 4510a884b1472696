//! The scene: the top view of the pieces and planes, and the tree diagram beside it.

use stepwise_core::{Anchor, DVec2, DVec3, Panel, Role, Scene, Shape, WorldRect};

use super::stepper::Last;
use super::tree::is_cut;
use super::{BspStepper, BspTree, Class, Side};
use crate::hidden::{Viewer, face_role};

impl BspStepper {
    /// The top view: pieces as their x-z projections, the current node's plane, the viewer with
    /// lines of sight, drawing numbers; the tree diagram is a panel beside it.
    #[allow(
        clippy::too_many_lines,
        reason = "the layers of the picture are drawn in order, each a few lines"
    )]
    pub(super) fn top_view(&self) -> Scene {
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
pub(super) fn diagram_layout(tree: &BspTree, bounds: WorldRect) -> Vec<DVec2> {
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
