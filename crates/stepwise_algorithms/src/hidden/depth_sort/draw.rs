//! The scene: the pieces in space before the frame buffer, with what the last test looked at.

use std::rc::Rc;

use stepwise_core::{DVec2, DVec3, Orbit, Role, Scene, Shape3};

use super::piece::{Evidence, Side};
use super::stepper::Last;
use super::{DepthSortItem, DepthSortStepper, Piece};
use crate::clip::num;
use crate::hidden::{face_name, face_role, paint};

impl DepthSortStepper {
    #[allow(
        clippy::too_many_lines,
        reason = "the space view's layers, one after the other"
    )]
    pub(super) fn space_scene(&self, items: &[DepthSortItem]) -> Scene {
        let fixed = &self.fixed;
        let mut scene = Scene::new_space(Orbit::default());
        // The space view's camera is right-handed and looks along -z at yaw 0; with z mirrored it
        // looks along +z as our viewer does, and x stays to the right.
        let at = |p: DVec3| DVec3::new(p.x, p.y, -p.z);
        let back = fixed.hi.z + 2.0;
        let (w, h) = (fixed.width as f64, fixed.height as f64);
        // The frame buffer as a screen behind the scene: runs of equal ids, row by row.
        let pieces: Vec<(usize, Vec<DVec2>)> = items
            .iter()
            .filter_map(|item| match item {
                DepthSortItem::Drawn(piece) => Some((piece.id, piece.projected())),
                DepthSortItem::Finished => None,
            })
            .collect();
        let image = paint(&pieces, fixed.width, fixed.height);
        for y in 0..image.height {
            let mut x = 0;
            while x < image.width {
                let id = image.get(x, y);
                let start = x;
                while x < image.width && image.get(x, y) == id {
                    x += 1;
                }
                if let Ok(id) = usize::try_from(id) {
                    let (x0, x1, yf) = (start as f64 - 0.5, x as f64 - 0.5, y as f64);
                    scene.push3(Shape3::Polygon {
                        points: [
                            DVec3::new(x0, yf - 0.5, back),
                            DVec3::new(x1, yf - 0.5, back),
                            DVec3::new(x1, yf + 0.5, back),
                            DVec3::new(x0, yf + 0.5, back),
                        ]
                        .map(at)
                        .to_vec(),
                        role: face_role(id),
                    });
                }
            }
        }
        let corners = [
            DVec3::new(-0.5, -0.5, back),
            DVec3::new(w - 0.5, -0.5, back),
            DVec3::new(w - 0.5, h - 0.5, back),
            DVec3::new(-0.5, h - 0.5, back),
        ];
        for i in 0..4 {
            scene.segment3(at(corners[i]), at(corners[(i + 1) % 4]), Role::Grid, false);
        }
        scene.push3(Shape3::Text {
            at: at(DVec3::new(w / 2.0, h + 0.5, back)),
            text: "frame buffer (as seen from -z)".to_owned(),
            role: Role::Label,
        });
        // The legend under the frame buffer: each polygon's name in its colour.
        let shown = fixed.polygons.min(8);
        for id in 0..shown {
            scene.push3(Shape3::Text {
                at: at(DVec3::new((id as f64 + 0.5) * w / shown as f64, -1.5, back)),
                text: face_name(id),
                role: face_role(id),
            });
        }
        // Drawn pieces stay as dashed outlines; the list's pieces are translucent faces.
        for piece in pieces_of(items) {
            outline(&mut scene, &piece.vertices, Role::Guide, true, at);
        }
        for entry in &self.list {
            let piece = &entry.piece;
            scene.push3(Shape3::Polygon {
                points: piece.vertices.iter().map(|p| at(*p)).collect(),
                role: face_role(piece.id),
            });
            scene.push3(Shape3::Text {
                at: at(piece.centroid()),
                text: piece.name(),
                role: Role::Label,
            });
        }
        let q = match self.last {
            Last::Tested { q, .. } => self.q(q),
            _ => None,
        };
        if !matches!(
            self.last,
            Last::Nothing | Last::Drawn { .. } | Last::Finished
        ) && let Some(p) = self.p()
        {
            outline(&mut scene, &p.vertices, Role::Current, false, at);
        }
        if let Some(q) = q {
            outline(&mut scene, &q.vertices, Role::Candidate, false, at);
        }
        match &self.last {
            Last::Tested { evidence, .. } => match evidence {
                Evidence::Extents { axis, p, q } => {
                    // Bars beside the image (on the screen) for x and y, beside the scene for z.
                    let (left, below) = (fixed.lo.x.min(0.0) - 1.5, fixed.lo.y.min(0.0) - 1.5);
                    for (offset, (lo, hi), role, label) in [
                        (0.0, *p, Role::Current, "P"),
                        (0.5, *q, Role::Candidate, "Q"),
                    ] {
                        let (from, to) = match *axis {
                            "x" => (
                                DVec3::new(lo, below - offset, back),
                                DVec3::new(hi, below - offset, back),
                            ),
                            "y" => (
                                DVec3::new(left - offset, lo, back),
                                DVec3::new(left - offset, hi, back),
                            ),
                            _ => (
                                DVec3::new(left - offset, below, lo),
                                DVec3::new(left - offset, below, hi),
                            ),
                        };
                        scene.segment3(at(from), at(to), role, false);
                        scene.point3(at(to), format!("{label} {axis}"), role);
                    }
                }
                Evidence::Plane(values) => {
                    for (vertex, value) in values.vertices.iter().zip(&values.values) {
                        let role = match values.side(*value) {
                            Side::Viewer => Role::Positive,
                            Side::Far => Role::Negative,
                            Side::On => Role::Guide,
                        };
                        scene.point3(at(*vertex), format!("v = {}", num(*value)), role);
                    }
                }
                Evidence::Separation { .. } => {
                    for (piece, role) in self
                        .p()
                        .into_iter()
                        .map(|p| (p, Role::Current))
                        .chain(q.into_iter().map(|q| (q, Role::Candidate)))
                    {
                        let flat: Vec<DVec3> = piece
                            .vertices
                            .iter()
                            .map(|v| DVec3::new(v.x, v.y, back))
                            .collect();
                        outline(&mut scene, &flat, role, true, at);
                    }
                }
            },
            Last::Split(split) => {
                if let Some([a, b]) = split.chord {
                    scene.segment3(at(a), at(b), Role::Chosen, false);
                }
            }
            Last::Drawn { .. } => {
                if let Some(DepthSortItem::Drawn(piece)) = items.last() {
                    let flat: Vec<DVec3> = piece
                        .vertices
                        .iter()
                        .map(|v| DVec3::new(v.x, v.y, back))
                        .collect();
                    outline(&mut scene, &flat, Role::Chosen, false, at);
                    outline(&mut scene, &piece.vertices, Role::Chosen, false, at);
                }
            }
            _ => {}
        }
        scene
    }
}

pub(super) fn pieces_of(items: &[DepthSortItem]) -> impl Iterator<Item = &Rc<Piece>> {
    items.iter().filter_map(|item| match item {
        DepthSortItem::Drawn(piece) => Some(piece),
        DepthSortItem::Finished => None,
    })
}

fn outline(
    scene: &mut Scene,
    vertices: &[DVec3],
    role: Role,
    dashed: bool,
    at: impl Fn(DVec3) -> DVec3,
) {
    for (i, a) in vertices.iter().enumerate() {
        let b = vertices[(i + 1) % vertices.len()];
        scene.segment3(at(*a), at(b), role, dashed);
    }
}
