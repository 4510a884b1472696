//! What a step of the composition shows: its variables, its tables (M_k, the product being
//! formed, M, the vertices) and its two pictures (the plane, and homogeneous space with the plane
//! W = 1).

use stepwise_core::{Anchor, DVec2, DVec3, Orbit, Panel, Role, Scene, Shape3, StepInfo, Table};

use super::{ComposeState, Written, compose};
use crate::color::num;
use crate::trace::Snapshot;
use crate::transform::matrix::{clean, homogeneous};
use crate::transform::ops::Op2d;
use crate::transform::{outline, plane_scene};

impl ComposeState {
    /// The shape after the first `count` operations.
    fn shape_after(&self, count: usize) -> Vec<DVec2> {
        let m = compose(&self.ops[..count]);
        self.shape
            .iter()
            .map(|p| {
                let [x, y, w] = m.apply([p.x, p.y, 1.0]);
                DVec2::new(x / w, y / w)
            })
            .collect()
    }

    /// The vertices moved so far, homogenized.
    fn moved_points(&self) -> Vec<DVec2> {
        self.moved
            .iter()
            .map(|[x, y, w]| DVec2::new(x / w, y / w))
            .collect()
    }

    /// Every point the picture may show, for its frame.
    fn extent(&self) -> Vec<DVec2> {
        let mut points = self.shape.clone();
        for count in 1..=self.ops.len() {
            points.extend(self.shape_after(count));
        }
        for op in &self.ops {
            if let Op2d::Scale { about: Some(p), .. } | Op2d::Rotate { about: Some(p), .. } = op {
                points.push(DVec2::from_array(*p));
            }
        }
        points
    }

    /// The W = 1 plane in space (Fig. 3.1): the shape lifted to W = 1, each vertex's line through
    /// the origin, and the moved vertices.
    fn homogeneous_panel(&self) -> Scene {
        let mut scene = Scene::new_space(Orbit {
            yaw: 0.6,
            pitch: 0.22,
        })
        .titled("homogeneous space: W up, the plane W = 1");
        let extent = self.extent();
        let reach = extent
            .iter()
            .map(|p| p.abs().max_element())
            .fold(1.0_f64, f64::max);
        // W is drawn at the scale of the shape, so the plane sits as high as the shape is wide.
        let lift = |x: f64, y: f64, w: f64| DVec3::new(x, w * reach, -y);
        plane_and_axes(&mut scene, reach, lift);
        let closed = |points: &[DVec2]| {
            let mut looped: Vec<DVec2> = points.to_vec();
            if points.len() > 2 {
                looped.push(points[0]);
            }
            looped
        };
        for pair in closed(&self.shape).windows(2) {
            scene.segment3(
                lift(pair[0].x, pair[0].y, 1.0),
                lift(pair[1].x, pair[1].y, 1.0),
                Role::Guide,
                true,
            );
        }
        let moved = self.moved_points();
        if moved.len() == self.shape.len() {
            for pair in closed(&moved).windows(2) {
                scene.segment3(
                    lift(pair[0].x, pair[0].y, 1.0),
                    lift(pair[1].x, pair[1].y, 1.0),
                    Role::Set,
                    false,
                );
            }
        }
        // Each point of the plane is a line through the origin: (x, y, 1) and (2x, 2y, 2) alike.
        let current = self.vertex.unwrap_or(usize::MAX);
        for (index, point) in self.shape.iter().enumerate() {
            let name = stepwise_core::edit::vertex_name("", index);
            let role = if index == current {
                Role::Current
            } else {
                Role::Ideal
            };
            scene.segment3(
                lift(0.0, 0.0, 0.0),
                lift(point.x * 1.5, point.y * 1.5, 1.5),
                role,
                true,
            );
            scene.point3(lift(point.x, point.y, 1.0), name.clone(), role);
            if index == current {
                scene.point3(
                    lift(point.x * 1.5, point.y * 1.5, 1.5),
                    format!(
                        "{name} = {}",
                        homogeneous([point.x * 1.5, point.y * 1.5, 1.5])
                    ),
                    Role::Midpoint,
                );
            }
        }
        for (index, &[x, y, w]) in self.moved.iter().enumerate() {
            let role = if index == current {
                Role::Chosen
            } else {
                Role::Set
            };
            scene.point3(
                lift(x / w, y / w, 1.0),
                format!("{}'", stepwise_core::edit::vertex_name("", index)),
                role,
            );
        }
        scene
    }
}

impl Snapshot for ComposeState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let k = self
            .composition
            .k
            .map_or_else(|| "-".to_owned(), |k| (k + 1).to_string());
        let op = self
            .composition
            .k
            .and_then(|k| self.ops.get(k))
            .map_or_else(|| "-".to_owned(), Op2d::formula);
        let vertex = self.vertex.map_or_else(
            || "-".to_owned(),
            |v| {
                let p = self.shape[v];
                format!(
                    "{} = {}",
                    stepwise_core::edit::vertex_name("", v),
                    homogeneous([p.x, p.y, 1.0])
                )
            },
        );
        let moved = self
            .vertex
            .and_then(|v| self.moved.get(v))
            .map_or_else(|| "-".to_owned(), |p| homogeneous(*p));
        info.var("k", k)
            .var("M_k", op)
            .var("operations in M", self.composition.folded as i64)
            .var("P", vertex)
            .var("P' = M · P", moved)
    }

    fn tables(&self) -> Vec<Table> {
        let mut tables = Vec::new();
        tables.extend(self.composition.tables(|k| self.ops[k].formula()));
        if !self.moved.is_empty() {
            let rows = self
                .moved
                .iter()
                .enumerate()
                .map(|(index, &[x, y, w])| {
                    let p = self.shape[index];
                    vec![
                        stepwise_core::edit::vertex_name("", index),
                        homogeneous([p.x, p.y, 1.0]),
                        homogeneous([x, y, w]),
                        format!("({}, {})", num(clean(x / w)), num(clean(y / w))),
                    ]
                })
                .collect();
            tables.push(Table {
                title: "vertices".to_owned(),
                columns: vec!["", "P", "M · P", "P'"],
                rows,
                highlight: self.vertex,
            });
        }
        tables
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        let mut scene = plane_scene(self.extent());
        outline(&mut scene, &self.shape, Role::Guide, true, Some(""));
        // The shape after each operation folded in so far, the newest strongest.
        for count in 1..=self.composition.folded {
            let after = self.shape_after(count);
            let newest = count == self.composition.folded && self.moved.is_empty();
            let role = if newest {
                Role::Chosen
            } else {
                Role::Series(u8::try_from(count % 8).unwrap_or(0))
            };
            outline(&mut scene, &after, role, !newest, newest.then_some("'"));
            // Named at its centre, where it does not crowd the vertices' names.
            if !newest && !after.is_empty() {
                let centre = after.iter().copied().sum::<DVec2>() / after.len() as f64;
                scene.text(centre, format!("after {count}"), Anchor::Center, role);
            }
        }
        if let Some(k) = self.composition.k
            && let Some(Op2d::Scale { about: Some(p), .. } | Op2d::Rotate { about: Some(p), .. }) =
                self.ops.get(k)
        {
            scene.point(DVec2::from_array(*p), "fixed point", Role::Midpoint);
        }
        let moved = self.moved_points();
        if !moved.is_empty() {
            let role = if moved.len() == self.shape.len() {
                Role::Set
            } else {
                Role::Candidate
            };
            outline(&mut scene, &moved, role, false, Some("'"));
        }
        if let Some(v) = self.vertex
            && let Some(to) = moved.get(v)
        {
            scene.push(stepwise_core::Shape::Arrow {
                from: self.shape[v],
                to: *to,
                role: Role::Current,
            });
        }
        scene.add_panel(Panel::Scene(Box::new(self.homogeneous_panel())));
        scene
    }
}

/// The plane W = 1 as a translucent square `reach` wide each way, and the x, y and W axes.
fn plane_and_axes(scene: &mut Scene, reach: f64, lift: impl Fn(f64, f64, f64) -> DVec3) {
    let corners = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
        .map(|(sx, sy)| lift(sx * reach * 1.1, sy * reach * 1.1, 1.0));
    if let Some(space) = scene.space.as_mut() {
        space.shapes.push(Shape3::Polygon {
            points: corners.to_vec(),
            role: Role::Guide,
        });
    }
    scene.segment3(
        lift(0.0, 0.0, 0.0),
        lift(reach, 0.0, 0.0),
        Role::Grid,
        false,
    );
    scene.segment3(
        lift(0.0, 0.0, 0.0),
        lift(0.0, reach, 0.0),
        Role::Grid,
        false,
    );
    scene.segment3(lift(0.0, 0.0, 0.0), lift(0.0, 0.0, 1.6), Role::Grid, false);
    scene.point3(lift(reach, 0.0, 0.0), "x", Role::Label);
    scene.point3(lift(0.0, reach, 0.0), "y", Role::Label);
    scene.point3(lift(0.0, 0.0, 1.6), "W", Role::Label);
    scene.point3(lift(0.0, 0.0, 0.0), "O", Role::Label);
}
