//! The pictures of the general projection: the space with the plane z = zp, the COP and the
//! projectors; the plane with the images, the cube's edges and its vanishing points.

use stepwise_core::{DVec2, DVec3, Orbit, Panel, Role, Scene, Shape3, StepInfo, Table, WorldRect};

use super::{CubeShape, GeneralState, Written};
use crate::color::num;
use crate::projection::{point_name, reach, vector_text};
use crate::trace::Snapshot;
use crate::transform::matrix::{Matrix, clean, entries_table, homogeneous};
use crate::transform::plane_scene;
use crate::transform::space_axes;

impl GeneralState {
    /// The matrix as far as its rows are known (unknown rows are zero).
    pub(super) fn matrix(&self) -> Matrix<4> {
        Matrix(self.rows.map(|row| row.unwrap_or([0.0; 4])))
    }

    /// Where the current point is, whether a point or a corner.
    fn current_point(&self) -> Option<DVec3> {
        let index = self.current?;
        self.points.get(index).copied().or_else(|| {
            self.cube
                .as_ref()
                .and_then(|cube| cube.corners.get(index - self.points.len()).copied())
        })
    }

    /// The space picture: the plane, the COP or d, the projectors, the points and their images.
    fn space_panel(&self) -> Scene {
        // From the +x side, so that z runs across the picture and the projectors are seen whole.
        let mut scene = Scene::new_space(Orbit {
            yaw: 1.1,
            pitch: 0.3,
        })
        .titled("space: the plane z = zp and the projectors");
        let mut all: Vec<DVec3> = self.points.clone();
        all.extend(self.images.iter().flatten());
        if let Some(cube) = &self.cube {
            all.extend(cube.corners);
        }
        all.extend(self.cop);
        let size = reach(&all);
        space_axes(&mut scene, DVec3::ZERO, DVec3::splat(size * 0.5));
        // The plane as a translucent square around the images.
        // Around every image the run will make, so that it stays put from step to step.
        let around = WorldRect::around(self.extent.iter().copied().chain([DVec2::ZERO]))
            .unwrap_or_else(|| WorldRect::from_corners(DVec2::splat(-1.0), DVec2::splat(1.0)));
        let around = around.expand(around.size().max_element().max(1.0) * 0.1);
        let corner = |sx: f64, sy: f64| {
            let x = if sx < 0.0 { around.min.x } else { around.max.x };
            let y = if sy < 0.0 { around.min.y } else { around.max.y };
            DVec3::new(x, y, self.zp)
        };
        scene.push3(Shape3::Polygon {
            points: vec![
                corner(-1.0, -1.0),
                corner(1.0, -1.0),
                corner(1.0, 1.0),
                corner(-1.0, 1.0),
            ],
            role: Role::Guide,
        });
        scene.point3(corner(1.0, 1.0), "z = zp", Role::Label);
        if let Some(d) = self.d {
            // d from the plane toward the COP, half way there (or a third of the picture).
            let foot = DVec3::new(0.0, 0.0, self.zp);
            let tip = foot + d * self.q.map_or(size * 0.3, |q| q * 0.5);
            scene.segment3(foot, tip, Role::Midpoint, false);
            scene.point3(tip, "d", Role::Midpoint);
        }
        if self.cop_known
            && let Some(cop) = self.cop
        {
            scene.point3(cop, "COP", Role::Midpoint);
        }
        if let Some(cube) = &self.cube {
            for (a, b, _) in CubeShape::edges() {
                scene.segment3(cube.corners[a], cube.corners[b], Role::Ideal, false);
                if let (Some(Some(pa)), Some(Some(pb))) =
                    (self.corner_images.get(a), self.corner_images.get(b))
                {
                    scene.segment3(*pa, *pb, Role::Set, false);
                }
            }
        }
        // Finished projectors dashed, the current one solid.
        let projectors = self.images.iter().enumerate().filter_map(|(index, image)| {
            image.map(|image| (self.points[index], image, Role::Guide, true))
        });
        let current = self
            .current_point()
            .zip(self.projector)
            .map(|(p, (_, image))| (p, image, Role::Current, false));
        for (p, image, role, dashed) in projectors.chain(current) {
            scene.segment3(p, image, role, dashed);
            if let Some(cop) = self.cop {
                scene.segment3(cop, image, role, true);
                scene.segment3(cop, p, role, true);
            }
        }
        for (index, p) in self.points.iter().enumerate() {
            let role = if self.current == Some(index) {
                Role::Current
            } else {
                Role::Ideal
            };
            scene.point3(*p, point_name(index), role);
        }
        for image in self.images.iter().flatten() {
            scene.point3(*image, "", Role::Set);
        }
        scene
    }
}

impl Snapshot for GeneralState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let text = |v: Option<DVec3>| v.map_or_else(|| "-".to_owned(), vector_text);
        let cop = if self.cop_known {
            self.cop
                .map_or_else(|| "at infinity".to_owned(), vector_text)
        } else {
            "-".to_owned()
        };
        let name = self.current.map_or_else(
            || "-".to_owned(),
            |i| {
                if i < self.points.len() {
                    point_name(i)
                } else {
                    format!("corner {}", i - self.points.len() + 1)
                }
            },
        );
        let h = self
            .current
            .filter(|i| *i < self.points.len())
            .and_then(|i| self.homogeneous.get(i))
            .map_or_else(|| "-".to_owned(), |h| homogeneous(*h));
        info.var("d", text(self.d))
            .var("COP", cop)
            .var("point", name)
            .var("P", text(self.current_point()))
            .var(
                "t (or s)",
                self.projector
                    .map_or_else(|| "-".to_owned(), |(t, _)| num(clean(t))),
            )
            .var("(X, Y, Z, W)", h)
    }

    fn tables(&self) -> Vec<Table> {
        let mut tables = vec![entries_table(
            "M_general (4.5, corrected)",
            &self.rows.map(|row| row.map_or([None; 4], |r| r.map(Some))),
            None,
        )];
        if !self.homogeneous.is_empty() {
            let rows = self
                .homogeneous
                .iter()
                .enumerate()
                .map(|(index, h)| {
                    let p = self.points[index];
                    let image = self.images.get(index).map_or_else(
                        || "…".to_owned(),
                        |image| image.map_or_else(|| "none (W = 0)".to_owned(), vector_text),
                    );
                    vec![point_name(index), vector_text(p), homogeneous(*h), image]
                })
                .collect();
            tables.push(Table {
                title: "points".to_owned(),
                columns: vec!["", "P", "M · (P, 1)", "P_p"],
                rows,
                highlight: self.current.filter(|i| *i < self.points.len()),
            });
        }
        if let Some(cube) = &self.cube
            && !self.vanishing.is_empty()
        {
            let rows = self
                .vanishing
                .iter()
                .enumerate()
                .map(|(k, (h, point))| {
                    vec![
                        format!("e{}", k + 1),
                        vector_text(cube.directions[k]),
                        homogeneous(*h),
                        point.map_or_else(|| "none".to_owned(), vector_text),
                    ]
                })
                .collect();
            tables.push(Table {
                title: "vanishing points".to_owned(),
                columns: vec!["", "e", "M · (e, 0)", "vanishing"],
                rows,
                highlight: None,
            });
        }
        tables
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        let mut scene = self.space_panel();
        let mut plane = plane_scene(self.extent.clone()).titled("the plane z = zp: (x_p, y_p)");
        let flat = |p: DVec3| DVec2::new(p.x, p.y);
        if self.cube.is_some() {
            for (a, b, k) in CubeShape::edges() {
                let (Some(Some(pa)), Some(Some(pb))) =
                    (self.corner_images.get(a), self.corner_images.get(b))
                else {
                    continue;
                };
                plane.segment(flat(*pa), flat(*pb), Role::Set);
                // Each edge continued to its direction's vanishing point.
                if let Some((_, Some(v))) = self.vanishing.get(k) {
                    let v = flat(*v);
                    let near = if flat(*pa).distance(v) < flat(*pb).distance(v) {
                        pa
                    } else {
                        pb
                    };
                    plane.dashed(flat(*near), v, Role::Guide);
                }
            }
        }
        for (k, (_, point)) in self.vanishing.iter().enumerate() {
            if let Some(v) = point {
                plane.point(flat(*v), format!("V{}", k + 1), Role::Chosen);
            }
        }
        for (index, image) in self.images.iter().enumerate() {
            if let Some(image) = image {
                let role = if self.current == Some(index) {
                    Role::Current
                } else {
                    Role::Set
                };
                plane.point(flat(*image), format!("{}'", point_name(index)), role);
            }
        }
        scene.add_panel(Panel::Scene(Box::new(plane)));
        scene
    }
}
