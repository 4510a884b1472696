//! The pictures of the viewing transformation: the world with the camera and its view volume,
//! the camera's pinhole picture, and the canonical perspective volume.

use stepwise_core::{DVec2, DVec3, Orbit, Panel, Role, Scene, Shape, StepInfo, Table};

use super::{ViewState, Written};
use crate::clip::volume::{ViewVolume, Volume, volume_scene};
use crate::color::num;
use crate::projection::{point_name, reach, vector_text};
use crate::trace::Snapshot;
use crate::transform::matrix::{clean, homogeneous};
use crate::transform::plane_scene;
use crate::transform::space_axes;

impl ViewState {
    /// The camera's window half-width at distance 1, tan(fov/2).
    pub(super) fn half_window(&self) -> f64 {
        self.camera
            .map_or(1.0, |c| (c.fov / 2.0).to_radians().tan())
    }

    /// The world panel: axes, the eye, look, up, the camera axes, the view volume and the points.
    fn world_panel(&self) -> Scene {
        let Some(c) = self.camera else {
            return Scene::new_space(Orbit::default());
        };
        let mut scene = Scene::new_space(side_view(c.look, c.up)).titled("world: the camera");
        let mut all = self.points.clone();
        all.push(c.eye);
        let size = reach(&all);
        space_axes(&mut scene, DVec3::ZERO, DVec3::splat(size * 0.6));
        let arm = size * 0.25;
        scene.point3(c.eye, "eye", Role::Midpoint);
        let look = c.look / c.look.length();
        scene.segment3(c.eye, c.eye + look * arm * 1.5, Role::Chosen, false);
        scene.point3(c.eye + look * arm * 1.5, "look", Role::Chosen);
        scene.segment3(c.eye, c.eye + c.up / c.up.length() * arm, Role::Guide, true);
        scene.point3(c.eye + c.up / c.up.length() * arm, "up", Role::Guide);
        for (k, (h, name)) in self.h.iter().zip(["h_z", "h_x", "h_y"]).enumerate() {
            if let Some(h) = h {
                let role = Role::Series(u8::try_from(k).unwrap_or(0));
                scene.segment3(c.eye, c.eye + *h * arm, role, false);
                scene.point3(c.eye + *h * arm, name, role);
            }
        }
        if let [Some(hz), Some(hx), Some(hy)] = self.h {
            let t = self.half_window();
            let world = |x: f64, y: f64, z: f64| c.eye + hx * x + hy * y - hz * z;
            let rect = |z: f64| {
                [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
                    .map(|(sx, sy)| world(sx * z * t, sy * z * t, z))
            };
            let (near, far) = (rect(c.near), rect(c.far));
            for i in 0..4 {
                let j = (i + 1) % 4;
                scene.segment3(near[i], near[j], Role::Ideal, false);
                scene.segment3(far[i], far[j], Role::Ideal, false);
                scene.segment3(c.eye, far[i], Role::Guide, true);
            }
        }
        for (index, p) in self.points.iter().enumerate() {
            let current = self.current == Some(index);
            let role = if current { Role::Current } else { Role::Ideal };
            scene.point3(*p, point_name(index), role);
            if current {
                scene.segment3(c.eye, *p, Role::Current, true);
            }
        }
        scene
    }

    /// The camera's picture: the pinhole images in the window [-tan(fov/2), tan(fov/2)]².
    fn camera_panel(&self) -> Scene {
        let t = self.half_window();
        let window = [(-t, -t), (t, -t), (t, t), (-t, t)].map(|(x, y)| DVec2::new(x, y));
        let mut frame: Vec<DVec2> = window.iter().map(|p| *p * 1.2).collect();
        frame.extend(
            self.pinholes
                .iter()
                .flatten()
                .filter(|p| p.abs().max_element() < 3.0 * t),
        );
        let mut scene = plane_scene(frame).titled("camera: pinhole images (d = 1)");
        let mut closed = window.to_vec();
        closed.push(window[0]);
        scene.push(Shape::Polyline {
            points: closed,
            role: Role::Ideal,
            dashed: false,
        });
        for (index, p) in self.pinholes.iter().enumerate() {
            if let Some(p) = p {
                let role = if self.current == Some(index) {
                    Role::Current
                } else if p.abs().max_element() <= t {
                    Role::Set
                } else {
                    Role::Negative
                };
                scene.point(*p, format!("{}'", point_name(index)), role);
            }
        }
        scene
    }

    /// The canonical perspective volume with the normalized points.
    fn canonical_panel(&self) -> Scene {
        let zmin = self.camera.map_or(-0.1, |c| -c.near / c.far);
        let volume = ViewVolume {
            volume: Volume::Perspective,
            front: zmin,
        };
        let mut scene = volume_scene(&volume).titled("canonical volume: N · P_c");
        for (index, p) in self.normalized.iter().enumerate() {
            let role = if volume.contains(*p) {
                Role::Set
            } else {
                Role::Negative
            };
            scene.point3(*p, point_name(index), role);
        }
        if let Some([x, y, z, _]) = self.followed.last() {
            scene.point3(DVec3::new(*x, *y, *z), "corner", Role::Midpoint);
        }
        scene
    }
}

impl Snapshot for ViewState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let text = |v: Option<DVec3>| v.map_or_else(|| "-".to_owned(), vector_text);
        let stage = |k: usize| {
            self.stages
                .get(k)
                .map_or_else(|| "-".to_owned(), |s| homogeneous(*s))
        };
        info.var("h_x", text(self.h[1]))
            .var("h_y", text(self.h[2]))
            .var("h_z", text(self.h[0]))
            .var(
                "point",
                self.current.map_or_else(|| "-".to_owned(), point_name),
            )
            .var("P", stage(0))
            .var("P_T", stage(1))
            .var("P_R", stage(2))
            .var("P_c", stage(3))
    }

    fn tables(&self) -> Vec<Table> {
        let mut tables = Vec::new();
        for (m, title) in [
            (self.mt, "M_T = T(-eye)"),
            (self.mr, "M_R (rows h_x, h_y, h_z)"),
        ] {
            if let Some(m) = m {
                tables.push(m.table(title));
            }
        }
        if let Some(partial) = &self.partial {
            tables.push(partial.table("M_R · M_T, entry by entry"));
        }
        if let Some(m) = self.m.or(self.mk) {
            let title = if self.m.is_some() {
                "M = M_LR · M_R · M_T"
            } else {
                "M_k = M_R · M_T"
            };
            tables.push(m.table(title));
        }
        if !self.stages.is_empty() {
            let names = ["P", "P_T = M_T · P", "P_R = M_R · P_T", "P_c = M_LR · P_R"];
            tables.push(Table {
                title: format!(
                    "{} through the matrices",
                    self.current.map_or_else(String::new, point_name)
                ),
                columns: vec!["", "(x, y, z, W)"],
                rows: self
                    .stages
                    .iter()
                    .zip(names)
                    .map(|(s, name)| vec![name.to_owned(), homogeneous(*s)])
                    .collect(),
                highlight: Some(self.stages.len() - 1),
            });
        }
        if !self.camera_points.is_empty() {
            tables.push(Table {
                title: "the points in camera coordinates".to_owned(),
                columns: vec!["", "P_c = M · P", "(x_p, y_p)"],
                rows: self
                    .camera_points
                    .iter()
                    .zip(&self.pinholes)
                    .enumerate()
                    .map(|(index, (c, image))| {
                        vec![
                            point_name(index),
                            vector_text(*c),
                            image.map_or_else(
                                || "behind the eye".to_owned(),
                                |p| format!("({}, {})", num(clean(p.x)), num(clean(p.y))),
                            ),
                        ]
                    })
                    .collect(),
                highlight: self.current,
            });
        }
        let names = ["N_1 = M_LR", "N_2", "N_3"];
        for (m, name) in self.normalizing.iter().zip(names) {
            if let Some(m) = m {
                tables.push(m.table(name));
            }
        }
        if !self.followed.is_empty() {
            let names = ["camera", "N_1 ·", "N_2 · N_1 ·", "N_3 · N_2 · N_1 ·"];
            tables.push(Table {
                title: "the near top-right corner of the view volume".to_owned(),
                columns: vec!["", "(x, y, z, W)"],
                rows: self
                    .followed
                    .iter()
                    .zip(names)
                    .map(|(s, name)| vec![name.to_owned(), homogeneous(*s)])
                    .collect(),
                highlight: Some(self.followed.len() - 1),
            });
        }
        tables
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        let mut scene = self.world_panel();
        scene.add_panel(Panel::Scene(Box::new(self.camera_panel())));
        if self.n.is_some() {
            scene.add_panel(Panel::Scene(Box::new(self.canonical_panel())));
        }
        scene
    }
}

/// An orbit that sees the camera from its right, a little from behind and from above, so that
/// the view volume is seen from the side whichever way the camera looks.
fn side_view(look: DVec3, up: DVec3) -> Orbit {
    let [_, hx, _] = super::camera_axes(look, up);
    let v = -hx + look / look.length() * 0.4 - DVec3::Y * 0.5;
    let v = v / v.length();
    // The orbit looks along -(cos p sin y, sin p, cos p cos y).
    Orbit {
        yaw: (-v.x).atan2(-v.z),
        pitch: (-v.y).asin().clamp(-1.2, 1.2),
    }
}
