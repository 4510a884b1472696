//! The scene: the front faces, the edges walked with their QI, and the step's focus.

use stepwise_core::{Anchor, Role, Scene, Shape};

use super::geometry::Kind;
use super::stepper::Last;
use super::{AppelStepper, Piece};
use crate::hidden::face_role;
use crate::hidden::polyhedra::Mesh;

impl AppelStepper {
    /// The front faces, the edges still to walk, the pieces written and the step's focus.
    pub(super) fn picture(&self, items: &[Piece]) -> Scene {
        let fixed = &self.fixed;
        let mesh = self.mesh();
        let mut scene = Scene::new(fixed.view);
        // Front faces, translucent in their solid's colour, far ones first.
        let mut faces: Vec<(f64, usize)> = (0..mesh.faces.len())
            .filter(|&f| fixed.front[f])
            .map(|f| (mesh.centroid(f).z, f))
            .collect();
        stepwise_core::sort_by_number(&mut faces, |face| -face.0);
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
