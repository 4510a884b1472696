//! The pictures: the vectors at the point in space, a top view with the drag handles, the polar
//! diagrams of cos^n (Fig. 8.6) and of Warn's spot (Fig. 8.10), and the colours as swatches.

use stepwise_core::{Anchor, DVec2, DVec3, Orbit, Panel, Role, Scene, Shape, WorldRect};

use super::run::{PhongState, Reached, Stage, angle_text, degrees, overflowing};
use crate::color::{to_byte, triple};
use crate::transform::plane_scene_with_axes;
use crate::transform::vector::{cross, normalized};

fn vec3(p: [f64; 3]) -> DVec3 {
    DVec3::from_array(p)
}

/// The top view's world point of a position: x across, z up.
fn top(p: [f64; 3]) -> DVec2 {
    DVec2::new(p[0], p[2])
}

/// Curves of the polar diagrams are sampled every this many degrees.
const SAMPLE_DEGREES: f64 = 1.0;

/// Where Warn's diagram is centred in the polar panel, beside cos^n's.
const SPOT_CENTRE: DVec2 = DVec2::new(2.4, 0.35);
/// The radius of Warn's diagram (a point light's circle).
const SPOT_SCALE: f64 = 0.85;

/// The colour a display shows for an intensity.
fn bytes(c: [f64; 3]) -> [u8; 3] {
    c.map(to_byte)
}

/// The polar curve r = max(cos t, 0)^e for t in [-90°, 90°] around `centre`, the lobe pointing
/// along `up` (+1 up, -1 down).
fn lobe(centre: DVec2, exponent: f64, up: f64) -> Vec<DVec2> {
    let steps = (180.0 / SAMPLE_DEGREES) as i32;
    (0..=steps)
        .map(|k| {
            let t = (-90.0 + f64::from(k) * SAMPLE_DEGREES).to_radians();
            let r = t.cos().max(0.0).powf(exponent);
            centre + DVec2::new(r * t.sin(), up * r * t.cos())
        })
        .collect()
}

impl PhongState {
    /// The main picture with its panels.
    pub(super) fn picture(&self) -> Scene {
        let mut scene = self.space_panel();
        scene.add_panel(Panel::Scene(Box::new(self.top_view())));
        scene.add_panel(Panel::Scene(Box::new(self.polar_panel())));
        scene.add_panel(self.colour_panel());
        scene
    }

    /// The view of the space panel: across the plane of N and the first light's L (where L, N
    /// and R show their true angles), tilted towards N so that the patch is not seen edge-on,
    /// from the viewer's side.
    fn orbit(&self) -> Orbit {
        let input = &self.input;
        let n = normalized(input.normal).map_or(DVec3::Y, vec3);
        let v = normalized(crate::transform::vector::sub(input.viewer, input.point))
            .map_or(DVec3::Z, vec3);
        let l = input
            .lights
            .first()
            .and_then(|light| {
                normalized(crate::transform::vector::sub(light.position, input.point))
            })
            .map_or(v, vec3);
        let across = normalized(n.cross(l).to_array())
            .or_else(|| normalized(n.cross(v).to_array()))
            .or_else(|| normalized(n.cross(DVec3::X).to_array()))
            .map_or(DVec3::X, vec3);
        let side = across.dot(v);
        let across = if side < -1e-9 || (side.abs() <= 1e-9 && across.y < 0.0) {
            -across
        } else {
            across
        };
        let c = (across + n * 0.5).normalize_or(DVec3::Z);
        Orbit {
            yaw: c.x.atan2(c.z),
            pitch: c.y.clamp(-1.0, 1.0).asin().clamp(-1.2, 1.2),
        }
    }

    /// The length the vectors at P are drawn with: a fraction of the distances to the viewer and
    /// the lights, so that they show beside far lights and do not overshoot near ones.
    fn arm(&self) -> f64 {
        let p = vec3(self.input.point);
        let distances: Vec<f64> = self
            .input
            .lights
            .iter()
            .map(|l| vec3(l.position).distance(p))
            .chain([vec3(self.input.viewer).distance(p)])
            .collect();
        let near = distances.iter().copied().fold(f64::INFINITY, f64::min);
        let far = distances.iter().copied().fold(0.0_f64, f64::max);
        (0.6 * near).max(0.15 * far).max(1e-6)
    }

    /// Role of light `index`'s vectors: the current one, one behind the surface, the others.
    fn light_role(&self, index: usize, behind: bool) -> Role {
        if behind {
            Role::Negative
        } else if self.current == Some(index) {
            Role::Current
        } else {
            Role::Series(1)
        }
    }

    /// The point, its patch of surface and the vectors N, V, L, R, H, with the lights and the
    /// viewer.
    fn space_panel(&self) -> Scene {
        let mut scene = Scene::new_space(self.orbit())
            .titled("at the point: N, V and each light's L and R (or H)");
        let input = &self.input;
        let p = vec3(input.point);
        let arm = self.arm();
        let n = normalized(input.normal).map_or(DVec3::Y, vec3);
        // The patch: a square perpendicular to N, in the point's colour once it is known.
        let helper = if n.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
        let u = normalized(cross(n.to_array(), helper.to_array())).map_or(DVec3::Z, vec3);
        let w = n.cross(u);
        let half = 0.6 * arm;
        let patch = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
            .map(|(a, b)| p + u * (a * half) + w * (b * half))
            .to_vec();
        let patch_role = self.result().map_or(Role::Ideal, |r| Role::Rgb(bytes(r)));
        scene.push3(stepwise_core::Shape3::Polygon {
            points: patch,
            role: patch_role,
        });
        let viewer = vec3(input.viewer);
        scene.segment3(p, viewer, Role::Guide, true);
        scene.point3(viewer, "viewer", Role::Midpoint);
        let vectors_known = self.stage >= Stage::Unit;
        let unit_role = |series: u8| {
            if vectors_known {
                Role::Series(series)
            } else {
                Role::Guide
            }
        };
        scene.segment3(p, p + n * arm, unit_role(0), false);
        scene.point3(p + n * arm, "N", unit_role(0));
        let v = normalized(crate::transform::vector::sub(input.viewer, input.point))
            .map_or(DVec3::Z, vec3);
        scene.segment3(p, p + v * arm, unit_role(4), false);
        scene.point3(p + v * arm, "V", unit_role(4));
        for (index, light) in input.lights.iter().enumerate() {
            let at = vec3(light.position);
            scene.segment3(p, at, Role::Guide, true);
            scene.point3(at, self.light_label(index), Role::Chosen);
            if let Some(spot) = light.spot
                && let Some(axis) = normalized(spot.direction)
            {
                let reach = at.distance(p);
                scene.segment3(at, at + vec3(axis) * reach, Role::Series(5), true);
                scene.point3(at + vec3(axis) * (0.4 * reach), "L'", Role::Series(5));
            }
            self.light_vectors(&mut scene, index, p, arm);
        }
        scene.point3(p, "P", Role::Current);
        scene
    }

    fn light_label(&self, index: usize) -> String {
        if self.input.lights.len() == 1 {
            "light".to_owned()
        } else {
            format!("light {}", index + 1)
        }
    }

    /// Light `index`'s L, and R or H once computed.
    fn light_vectors(&self, scene: &mut Scene, index: usize, p: DVec3, arm: f64) {
        let Some((t, reached)) = self.light(index) else {
            return;
        };
        if reached < Reached::Direction {
            return;
        }
        let behind = reached >= Reached::Cosine && t.behind();
        let role = self.light_role(index, behind);
        let l = p + vec3(t.l) * arm;
        scene.segment3(p, l, role, false);
        scene.point3(l, self.vector_label("L", index), role);
        if behind || reached < Reached::Mirror {
            return;
        }
        let r = p + vec3(t.r) * arm;
        if self.halfway() {
            // R dashed beside H: α against β.
            scene.segment3(p, r, Role::Guide, true);
            scene.point3(r, self.vector_label("R", index), Role::Guide);
            let h = p + vec3(t.h) * arm;
            scene.segment3(p, h, Role::Series(3), false);
            scene.point3(h, self.vector_label("H", index), Role::Series(3));
        } else {
            scene.segment3(p, r, Role::Series(2), false);
            scene.point3(r, self.vector_label("R", index), Role::Series(2));
        }
    }

    /// The top view: the point, the lights and the viewer in (x, z), where the first light and the
    /// viewer are dragged.
    fn top_view(&self) -> Scene {
        let input = &self.input;
        let mut points: Vec<DVec2> = input.lights.iter().map(|l| top(l.position)).collect();
        points.push(top(input.point));
        points.push(top(input.viewer));
        let mut scene = plane_scene_with_axes(points.iter().copied(), ["x", "z"])
            .titled("top view: x across, z up");
        let p = top(input.point);
        let size = scene.view.size().max_element();
        for (index, light) in input.lights.iter().enumerate() {
            let at = top(light.position);
            scene.dashed(p, at, Role::Guide);
            if let Some(spot) = light.spot
                && let Some(axis) = normalized(spot.direction)
            {
                let along =
                    DVec2::new(axis[0], axis[2]) * vec3(light.position).distance(vec3(input.point));
                if along.length() > 1e-9 {
                    scene.dashed(at, at + along, Role::Series(5));
                }
            }
            scene.point(at, self.light_label(index), Role::Chosen);
        }
        scene.dashed(p, top(input.viewer), Role::Guide);
        scene.point(top(input.viewer), "viewer", Role::Midpoint);
        if let Some(n) = normalized(input.normal) {
            let flat = DVec2::new(n[0], n[2]);
            // A normal along y points out of the view: nothing to draw.
            if flat.length() > 1e-6 {
                scene.push(Shape::Arrow {
                    from: p,
                    to: p + flat * (0.12 * size),
                    role: Role::Series(0),
                });
            }
        }
        scene.point(p, "P", Role::Current);
        scene
    }

    /// The light whose highlight the polar diagram marks: the current one, else the last one
    /// that got that far.
    fn marked_light(&self) -> Option<usize> {
        let ready = |i: usize| {
            self.light(i)
                .is_some_and(|(t, reached)| reached >= Reached::Power && !t.behind())
        };
        self.current
            .filter(|i| ready(*i))
            .or_else(|| (0..self.input.lights.len()).rev().find(|i| ready(*i)))
    }

    /// The spotlight Warn's diagram shows: the current light if it is a spot, else the first spot.
    fn marked_spot(&self) -> Option<usize> {
        let is_spot = |i: usize| self.input.lights.get(i).is_some_and(|l| l.spot.is_some());
        self.current
            .filter(|i| is_spot(*i))
            .or_else(|| (0..self.input.lights.len()).find(|i| is_spot(*i)))
    }

    /// cos^n of the material beside n = 1 and a sharper one (Fig. 8.6), the angle marked; for a
    /// spotlight, Warn's cos^p beside a point light's circle (Fig. 8.10).
    fn polar_panel(&self) -> Scene {
        let n = self.input.material.n;
        let spot = self.marked_spot();
        // Both diagrams share one height, so that adding Warn's only widens the panel.
        let right = if spot.is_some() {
            SPOT_CENTRE.x + SPOT_SCALE + 0.5
        } else {
            1.3
        };
        let view = WorldRect::from_corners(DVec2::new(-1.3, -0.85), DVec2::new(right, 1.35));
        let (angle, axis) = if self.halfway() {
            ("β", "N")
        } else {
            ("α", "R")
        };
        let title = if spot.is_some() {
            format!("polar: cos^n {angle} (solid: the material's n); Warn's spot")
        } else {
            format!("polar: cos^n {angle} (solid: the material's n)")
        };
        let mut scene = Scene::new(view).titled(title);
        scene.segment(DVec2::new(-1.15, 0.0), DVec2::new(1.15, 0.0), Role::Grid);
        scene.dashed(DVec2::ZERO, DVec2::new(0.0, 1.12), Role::Guide);
        scene.text(DVec2::new(0.0, 1.24), axis, Anchor::Center, Role::Label);
        let sharper = (4.0 * n).clamp(32.0, crate::light::model::MAX_EXPONENT);
        let mut curves = vec![(n, Role::Series(2))];
        for (comparison, series) in [(1.0, 6), (sharper, 7)] {
            if curves.iter().all(|(e, _)| (e - comparison).abs() > 1e-9) {
                curves.push((comparison, Role::Series(series)));
            }
        }
        for (row, (exponent, role)) in curves.iter().enumerate() {
            let material = row == 0;
            scene.push(Shape::Polyline {
                points: lobe(DVec2::ZERO, *exponent, 1.0),
                role: *role,
                dashed: !material,
            });
            scene.text(
                DVec2::new(-1.25, -0.2 - 0.2 * row as f64),
                format!("n = {}", crate::color::num(*exponent)),
                Anchor::Left,
                *role,
            );
        }
        if let Some(index) = self.marked_light()
            && let Some((t, _)) = self.light(index)
        {
            let a = degrees(t.specular_cosine_raw).to_radians();
            let direction = DVec2::new(a.sin(), a.cos());
            scene.segment(DVec2::ZERO, direction * 1.12, Role::Current);
            scene.point(
                direction * t.specular_power,
                format!("{angle} = {}°", angle_text(t.specular_cosine_raw)),
                Role::Current,
            );
        }
        if let Some(index) = spot {
            self.warn_diagram(&mut scene, index);
        }
        scene
    }

    /// Warn's spot: cos^p γ around the light along L' (downwards), a point light's circle, and the
    /// direction to the point once computed.
    fn warn_diagram(&self, scene: &mut Scene, index: usize) {
        let Some(spot) = self.input.lights.get(index).and_then(|l| l.spot) else {
            return;
        };
        let (c, k) = (SPOT_CENTRE, SPOT_SCALE);
        scene.push(Shape::Ellipse {
            center: c,
            radii: DVec2::splat(k),
            role: Role::Guide,
        });
        let points = lobe(DVec2::ZERO, spot.p, -1.0)
            .into_iter()
            .map(|p| c + p * k)
            .collect();
        scene.push(Shape::Polyline {
            points,
            role: Role::Series(5),
            dashed: false,
        });
        scene.push(Shape::Arrow {
            from: c,
            to: c + DVec2::new(0.0, -1.15 * k),
            role: Role::Series(5),
        });
        scene.text(
            c + DVec2::new(0.08, -1.15 * k),
            "L'",
            Anchor::Left,
            Role::Series(5),
        );
        scene.point(c, "", Role::Chosen);
        scene.text(
            DVec2::new(c.x - k, c.y + k + 0.12),
            format!("cos^p γ, p = {}", crate::color::num(spot.p)),
            Anchor::Left,
            Role::Series(5),
        );
        scene.text(
            DVec2::new(c.x - 0.2, -0.72),
            "circle: a point light",
            Anchor::Right,
            Role::Guide,
        );
        if let Some((t, reached)) = self.light(index)
            && reached >= Reached::Spot
            && let Some(s) = t.spot
        {
            let g = degrees(s.cosine).to_radians();
            let direction = DVec2::new(g.sin(), -g.cos());
            scene.segment(c, c + direction * (1.12 * k), Role::Current);
            scene.point(
                c + direction * (s.factor * k),
                format!("γ = {}°", angle_text(s.cosine)),
                Role::Current,
            );
        }
    }

    /// The colours so far: the ambient term, each light's share, the sum and the depth-cued
    /// result, as a display shows them (clamped to [0, 1]).
    fn colour_panel(&self) -> Panel {
        let mut entries = Vec::new();
        if self.stage >= Stage::Ambient {
            entries.push(("ambient".to_owned(), bytes(self.lit.ambient)));
        }
        for index in 0..self.lit.lights.len() {
            if let Some((t, Reached::Total)) = self.light(index) {
                entries.push((self.light_label(index), bytes(t.total)));
            }
        }
        if self.stage >= Stage::Sum {
            entries.push(("I".to_owned(), bytes(self.lit.intensity)));
        }
        if let Some((_, cued)) = self.cued {
            entries.push(("depth cued".to_owned(), bytes(cued)));
        }
        // Every swatch the run will show, so that the panel's frame stays put from step to step
        // and the last swatch is never outside it.
        let last = 2 + self.lit.lights.len() + usize::from(self.cued.is_some());
        let mut all = entries.clone();
        all.resize(last.max(entries.len()), (String::new(), [0; 3]));
        let frame = match crate::color::swatches(&all) {
            Panel::Scene(scene) => Some(scene.view),
            _ => None,
        };
        let mut panel = crate::color::swatches(&entries);
        if let Panel::Scene(scene) = &mut panel {
            "colours as shown (each clamped to [0, 1])".clone_into(&mut scene.title);
            if let Some(frame) = frame {
                scene.view = frame;
            }
            let note = if entries.is_empty() {
                vec!["no colour yet".to_owned()]
            } else if self.stage >= Stage::Overflow && self.lit.overflows() {
                vec![
                    format!(
                        "I = {} overflows in {}:",
                        triple(self.lit.intensity),
                        overflowing(self.lit.intensity).join(", ")
                    ),
                    format!("shown as {}", triple(self.lit.clamped())),
                ]
            } else {
                Vec::new()
            };
            for (row, line) in note.into_iter().enumerate() {
                let y = -2.9 - 1.3 * row as f64;
                scene.view.min.y = scene.view.min.y.min(y - 0.8);
                scene.text(DVec2::new(0.0, y), line, Anchor::Left, Role::Label);
            }
        }
        panel
    }
}
