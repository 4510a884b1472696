//! Narration text, and the tables of the crossings, the edges and the vertices.

use stepwise_core::{DVec3, Table};

use super::AppelStepper;
use super::geometry::Kind;
use super::stepper::{Last, Next, Walk};
use crate::clip::{num, point_text, point3_text, windowed_rows};
use crate::hidden::backface::{Facing, facing};
use crate::hidden::face_name;
use crate::hidden::polyhedra::Mesh;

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

impl AppelStepper {
    pub(super) fn narration(&self) -> String {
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

    pub(super) fn crossing_table(&self, walk: &Walk) -> Table {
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

    pub(super) fn edge_table(&self) -> Table {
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

    pub(super) fn vertex_table(&self) -> Table {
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
}
