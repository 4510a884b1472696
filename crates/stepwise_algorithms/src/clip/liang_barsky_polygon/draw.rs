//! The scene: the window's regions, the polygon, the output so far, and the current edge with
//! its parameters.

use stepwise_core::{Anchor, DVec2, Role, Scene, Shape};

use super::LiangBarskyPolygonStepper;
use super::edge::Decision;
use super::stepper::Step;
use crate::clip::{
    AxisMark, Rect, draw_outline, draw_rect, draw_regions, line_across, parameter_axis, view_around,
};

impl LiangBarskyPolygonStepper {
    /// The regions, the polygon, the output so far and the current edge.
    pub(super) fn picture(&self) -> Scene {
        let fixed = &self.fixed;
        let rect = fixed.rect;
        let mut scene = Scene::new(view_around(
            rect.corners()
                .into_iter()
                .chain(fixed.subject.iter().copied()),
        ));
        let area = scene.view;
        let unit = area.size().max_element() * 0.05;
        draw_regions(&mut scene, &rect);
        label_regions(&mut scene, &rect);
        draw_rect(&mut scene, &rect, Role::Ideal);
        draw_outline(&mut scene, &fixed.subject, Role::Candidate, true);
        if fixed.subject.len() <= MAX_LABELS {
            for (index, at) in fixed.subject.iter().enumerate() {
                scene.text(
                    *at + DVec2::new(-unit * 0.5, unit * 0.5),
                    format!("P{}", index + 1),
                    Anchor::Right,
                    Role::Label,
                );
            }
        }
        let points: Vec<DVec2> = self.output.iter().map(|v| v.at).collect();
        let finished = self.last == Step::Finish;
        if finished && !points.is_empty() {
            scene.push(Shape::Polygon {
                points: points.clone(),
                role: Role::Chosen,
            });
        } else {
            for pair in points.windows(2) {
                scene.segment(pair[0], pair[1], Role::Chosen);
            }
        }
        for (index, vertex) in self.output.iter().enumerate() {
            let role = if vertex.kind.is_corner() {
                Role::Midpoint
            } else {
                Role::Set
            };
            let label = if self.output.len() > MAX_LABELS {
                String::new()
            } else if vertex.kind.is_corner() {
                format!("Q{} {}", index + 1, vertex.kind.name())
            } else {
                format!("Q{}", index + 1)
            };
            scene.point(vertex.at, label, role);
        }
        if !finished && self.revealed() >= 1 {
            self.draw_edge(&mut scene, area);
        }
        scene
    }
}

/// Labels would cover a polygon with more vertices than this.
const MAX_LABELS: usize = 40;

/// Names the nine regions by how many of the window's inside half-planes hold them.
fn label_regions(scene: &mut Scene, rect: &Rect) {
    let view = scene.view;
    let columns = [
        (view.min.x, rect.xmin, 1),
        (rect.xmin, rect.xmax, 2),
        (rect.xmax, view.max.x, 1),
    ];
    let rows = [
        (view.min.y, rect.ymin, 1),
        (rect.ymin, rect.ymax, 2),
        (rect.ymax, view.max.y, 1),
    ];
    for (x0, x1, inside_x) in columns {
        for (y0, y1, inside_y) in rows {
            if x1 > x0 && y1 > y0 {
                let at = DVec2::new((x0 + x1) * 0.5, (y0 + y1) * 0.5);
                let text = format!("inside {}", inside_x + inside_y);
                scene.text(at, text, Anchor::Center, Role::Grid);
            }
        }
    }
}

impl LiangBarskyPolygonStepper {
    /// The current edge, its line with the entry and exit points, and the parameter axis.
    fn draw_edge(&self, scene: &mut Scene, area: stepwise_core::WorldRect) {
        let a = &self.current;
        let shown = self.revealed();
        if let Some((from, to)) = line_across(scene.view, a.start, a.end) {
            scene.dashed(from, to, Role::Guide);
        }
        if a.start == a.end {
            scene.point(a.start, "", Role::Current);
        } else {
            scene.push(Shape::Arrow {
                from: a.start,
                to: a.end,
                role: Role::Current,
            });
        }
        let at = |t: f64| a.start + a.d * t;
        let mut on_line = Vec::new();
        let mut marks = Vec::new();
        if shown >= 2 {
            on_line.extend([
                (a.t_out_x, "tOutX", Role::Negative),
                (a.t_out_y, "tOutY", Role::Negative),
            ]);
            marks.extend([
                (a.t_out1, "tOut1", Role::Negative),
                (a.t_out2, "tOut2", Role::Negative),
            ]);
        }
        if let Some(entry) = a.entry.filter(|_| shown >= 3) {
            on_line.extend([
                (entry.t_in_x, "tInX", Role::Positive),
                (entry.t_in_y, "tInY", Role::Positive),
            ]);
            marks.extend([
                (entry.t_in1, "tIn1", Role::Positive),
                (entry.t_in2, "tIn2", Role::Positive),
            ]);
        }
        let view = scene.view;
        for (t, label, role) in on_line {
            let p = at(t);
            let visible = t.is_finite()
                && (view.min.x..=view.max.x).contains(&p.x)
                && (view.min.y..=view.max.y).contains(&p.y);
            if visible {
                scene.point(p, label, role);
            }
        }
        let interval = match (a.decision, a.entry) {
            (Decision::Visible { .. }, Some(entry)) if shown >= 4 => {
                Some((entry.t_in2.max(0.0), a.t_out1.min(1.0)))
            }
            _ => None,
        };
        if !marks.is_empty() {
            let marks: Vec<AxisMark> = marks
                .into_iter()
                .map(|(t, label, role)| AxisMark {
                    t,
                    label: label.to_owned(),
                    role,
                })
                .collect();
            parameter_axis(scene, area, &marks, interval);
        }
    }
}
