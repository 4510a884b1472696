//! The scene: the id buffer so far, the decided cells with their cases, and the cells waiting.

use stepwise_core::{Anchor, DVec2, Role, Scene, Shape, WorldRect};

use super::stepper::Outcome;
use super::{Decision, Fill, WarnockStepper};
use crate::clip::draw_outline;
use crate::hidden::{IdBuffer, face_name, face_role, id_image};

/// The ids written by the decisions so far.
pub(super) fn id_buffer(width: u32, height: u32, items: &[Decision]) -> IdBuffer {
    let mut buffer = IdBuffer::new(width as usize, height as usize);
    for item in items {
        let cell = item.cell;
        match &item.fill {
            Fill::Background => {}
            Fill::Polygon(id) => {
                for y in cell.y0..cell.y1 {
                    for x in cell.x0..cell.x1 {
                        buffer.set(x as usize, y as usize, *id as i32);
                    }
                }
            }
            Fill::Pixels { id, pixels } => {
                for [x, y] in pixels {
                    buffer.set(*x as usize, *y as usize, *id as i32);
                }
            }
        }
    }
    buffer
}

impl WarnockStepper {
    pub(super) fn picture(&self, items: &[Decision]) -> Scene {
        let fixed = &self.fixed;
        let (w, h) = (f64::from(fixed.width), f64::from(fixed.height));
        let image = WorldRect::from_corners(DVec2::splat(-0.5), DVec2::new(w - 0.5, h - 0.5));
        let mut scene = Scene::new(image.expand(1.0));
        let buffer = id_buffer(fixed.width, fixed.height, items);
        scene.push(Shape::Image(id_image(&buffer, DVec2::ZERO)));
        scene.push(Shape::Grid {
            min: [0, 0],
            max: [i64::from(fixed.width) - 1, i64::from(fixed.height) - 1],
        });
        // Outlines of the projections, clipped by the renderer to the view.
        for (id, points) in &fixed.outlines {
            draw_outline(&mut scene, points, face_role(*id), false);
        }
        // Decided cells with their case labels (small ones unlabelled when there are many).
        let many = items.len() > 600;
        for item in items {
            let cell = item.cell;
            if many && cell.area() == 1 {
                continue;
            }
            outline(&mut scene, cell.world(), Role::Guide, false);
            if !many || cell.width() >= 2 && cell.height() >= 2 {
                let r = cell.world();
                scene.text(
                    (r.min + r.max) * 0.5,
                    item.case.label(),
                    Anchor::Center,
                    Role::Label,
                );
            }
        }
        for pending in &self.stack {
            outline(&mut scene, pending.cell.world(), Role::Guide, true);
        }
        if let Some(current) = &self.current {
            outline(&mut scene, current.cell.world(), Role::Current, false);
            if self.outcome.is_none() {
                for c in current.cell.corners() {
                    scene.point(c, "", Role::Midpoint);
                }
            }
            if let Some(Outcome::Subdivided {
                vertex: Some((p, v)),
                ..
            }) = &self.outcome
            {
                scene.point(*v, format!("vertex of {}", self.name(*p)), Role::Chosen);
            }
        }
        for (id, points) in &fixed.outlines {
            if let Some(centroid) = (!points.is_empty())
                .then(|| points.iter().copied().sum::<DVec2>() / points.len() as f64)
                && image.expand(0.0).min.x <= centroid.x
                && centroid.x <= image.max.x
                && image.min.y <= centroid.y
                && centroid.y <= image.max.y
            {
                scene.text(centroid, face_name(*id), Anchor::Center, face_role(*id));
            }
        }
        scene
    }
}

/// Draws a rectangle's outline.
fn outline(scene: &mut Scene, rect: WorldRect, role: Role, dashed: bool) {
    let corners = [
        rect.min,
        DVec2::new(rect.max.x, rect.min.y),
        rect.max,
        DVec2::new(rect.min.x, rect.max.y),
    ];
    draw_outline(scene, &corners, role, dashed);
}
