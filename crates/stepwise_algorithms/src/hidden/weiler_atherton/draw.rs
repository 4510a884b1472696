//! The scene: the picture displayed so far, with the clip at work in a panel beside it.

use stepwise_core::{Anchor, DVec2, Panel, Role, Scene, Shape};

use super::stepper::Last;
use super::{WaItem, WeilerAthertonStepper};
use crate::clip::{draw_outline, num};
use crate::hidden::{face_name, face_role};

impl WeilerAthertonStepper {
    /// The picture so far, and the clip at work as a panel beside it.
    pub(super) fn picture(&self, items: &[WaItem]) -> Scene {
        let fixed = &self.fixed;
        let mut scene = Scene::new(fixed.view);
        scene.push(Shape::Grid {
            min: [0, 0],
            max: [fixed.width as i64 - 1, fixed.height as i64 - 1],
        });
        for item in items {
            if let WaItem::Drawn(piece) = item {
                scene.push(Shape::Polygon {
                    points: piece.points.clone(),
                    role: face_role(piece.id),
                });
            }
        }
        // The polygons' outlines, faint, with their names.
        for &id in &fixed.sorted {
            draw_outline(&mut scene, self.outline(id), Role::Grid, true);
            let centre = centroid(self.outline(id));
            scene.text(centre, face_name(id), Anchor::Center, Role::Label);
        }
        // The picture so far is the main panel; the clip at work is a panel beside it.
        let title = self.frame().map_or_else(
            || "the list still to display".to_owned(),
            |frame| {
                format!(
                    "clipping by {}: inside solid, outside dashed",
                    face_name(frame.clip)
                )
            },
        );
        let mut work = Scene::new(fixed.view).titled(title);
        work.push(Shape::Grid {
            min: [0, 0],
            max: [fixed.width as i64 - 1, fixed.height as i64 - 1],
        });
        "displayed so far".clone_into(&mut scene.title);
        let scene_main = scene;
        let mut scene = work;
        if let Some(frame) = self.frame() {
            for piece in &frame.list[frame.clipped.min(frame.list.len())..] {
                draw_outline(&mut scene, &piece.points, face_role(piece.id), true);
            }
            for entry in &frame.inside {
                draw_outline(
                    &mut scene,
                    &entry.piece.points,
                    face_role(entry.piece.id),
                    false,
                );
            }
            for piece in &frame.outside {
                draw_outline(&mut scene, &piece.points, face_role(piece.id), true);
            }
            for clip in self.stack() {
                draw_outline(&mut scene, self.outline(clip), Role::Guide, true);
            }
            draw_outline(&mut scene, self.outline(frame.clip), Role::Current, false);
        } else {
            for piece in &self.list {
                draw_outline(&mut scene, &piece.points, face_role(piece.id), true);
            }
        }
        match &self.last {
            Last::Tested { points, .. } => {
                for (p, dz) in points {
                    let role = if *dz >= -fixed.tolerance {
                        Role::Positive
                    } else {
                        Role::Negative
                    };
                    scene.point(*p, format!("dz = {}", num(*dz)), role);
                }
            }
            Last::Displayed { piece, .. } => {
                draw_outline(&mut scene, &piece.points, Role::Chosen, false);
            }
            Last::Clipped { .. } => {
                if let Some(frame) = self.frame()
                    && let Some(piece) = frame.list.get(frame.clipped.wrapping_sub(1))
                {
                    draw_outline(&mut scene, &piece.points, Role::Chosen, false);
                }
            }
            _ => {}
        }
        let mut main = scene_main;
        main.add_panel(Panel::Scene(Box::new(scene)));
        main
    }
}

fn centroid(points: &[DVec2]) -> DVec2 {
    points.iter().copied().sum::<DVec2>() / points.len().max(1) as f64
}
