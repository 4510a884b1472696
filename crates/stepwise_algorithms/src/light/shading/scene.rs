//! What a step shows: its variables, its tables (the inspected pixel's lighting equation at every
//! step, and the phase's table), and the picture: the image filling up with the scanline, span and
//! triangle outlines; the mesh in space with its vertex normals and the light; and for Gouraud and
//! Phong shading the difference of their final images.

use stepwise_core::{
    DVec2, DVec3, Image, Orbit, Panel, Pixels, Rgba, Role, Scene, Shape, Shape3, StepInfo, Table,
    WorldRect,
};

use super::fixed::{Fixed, triangle_name, triangle_text, v3, vertex_name};
use super::run::{Focus, ShadeState, depth_text, edge_name, values_text};
use super::{Mode, Phase, ShadeItem};
use crate::clip::windowed_rows;
use crate::color::num;
use crate::hidden::to_space;
use crate::trace::Snapshot;

/// The most front triangles whose outlines the image shows.
const MAX_OUTLINED: usize = 48;

/// A model intensity as display bytes: clamped to [0, 1].
fn bytes(intensity: [f64; 3]) -> [u8; 3] {
    intensity.map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8)
}

fn dash() -> String {
    "-".to_owned()
}

impl ShadeState {
    fn fixed(&self) -> &Fixed {
        &self.fixed
    }

    /// The triangle being scan-converted.
    fn scanned(&self) -> Option<usize> {
        match self.focus {
            Focus::Scanning(slot) => self.fixed.scans.get(slot).map(|(t, _)| *t),
            _ => None,
        }
    }

    fn phase_text(&self) -> String {
        match (self.phase, self.finished) {
            (_, true) => "done".to_owned(),
            (None, _) => "start".to_owned(),
            (Some(Phase::FaceNormals), _) => "1 face normals".to_owned(),
            (Some(Phase::VertexNormals), _) => "2 vertex normals".to_owned(),
            (Some(Phase::Lighting), _) => "3 lighting".to_owned(),
            (Some(Phase::Scan), _) => "4 scan conversion".to_owned(),
        }
    }

    fn inspection_table(&self) -> Table {
        let inspection = &self.fixed().inspection;
        let [px, py] = inspection.pixel;
        let why = if inspection.chosen {
            String::new()
        } else {
            " (where Gouraud and Phong differ most)".to_owned()
        };
        Table {
            title: format!("lighting at pixel ({px}, {py}){why}"),
            columns: vec!["term", "value"],
            rows: inspection.rows.clone(),
            highlight: None,
        }
    }

    fn triangle_table(&self) -> Table {
        let fixed = self.fixed();
        let input = &fixed.input;
        let current = match self.focus {
            Focus::Face(face) => Some(face),
            _ => None,
        };
        let flat_lit = fixed.mode == Mode::Flat && self.phase == Some(Phase::Lighting);
        let lit_faces: Vec<usize> = if flat_lit {
            (0..input.triangles.len())
                .filter(|t| fixed.front[*t])
                .take(self.lit_done)
                .collect()
        } else {
            Vec::new()
        };
        let (rows, highlight) = windowed_rows(input.triangles.len(), current, 5, |t| {
            let known = t < self.faces_done;
            let normal = fixed.face_normals[t];
            let verdict = if !known {
                dash()
            } else if fixed.front[t] {
                "front".to_owned()
            } else {
                "culled".to_owned()
            };
            let intensity = if lit_faces.contains(&t) {
                v3(fixed.face_light[t].intensity)
            } else {
                dash()
            };
            vec![
                triangle_text(t, input.triangles[t]),
                if known { v3(normal) } else { dash() },
                if known { num(normal[2]) } else { dash() },
                verdict,
                intensity,
            ]
        });
        Table {
            title: "triangles".to_owned(),
            columns: vec!["triangle", "N_T", "N_T · (0, 0, 1)", "facing", "I_T"],
            rows,
            highlight,
        }
    }

    fn vertex_table(&self) -> Table {
        let fixed = self.fixed();
        let input = &fixed.input;
        let current = match self.focus {
            Focus::Vertex(v) => Some(v),
            _ => None,
        };
        let gouraud = fixed.mode == Mode::Gouraud;
        let (rows, highlight) = windowed_rows(input.vertices.len(), current, 5, |v| {
            let entry = &fixed.normals[v];
            let known = v < self.normals_done;
            let lit = gouraud && self.phase == Some(Phase::Lighting) && v < self.lit_done;
            vec![
                vertex_name(v),
                v3(input.vertices[v]),
                entry.faces.len().to_string(),
                if known { v3(entry.normal) } else { dash() },
                if lit {
                    v3(fixed.vertex_light[v].intensity)
                } else {
                    dash()
                },
            ]
        });
        Table {
            title: "vertices".to_owned(),
            columns: vec!["vertex", "position", "triangles", "N_V", "I_V"],
            rows,
            highlight,
        }
    }

    fn edge_table(&self, slot: usize) -> Option<Table> {
        let fixed = self.fixed();
        let (t, scan) = fixed.scans.get(slot)?;
        let row = self.row;
        let rows = scan
            .et
            .iter()
            .enumerate()
            .map(|(index, edge)| {
                let crossing = row.and_then(|r| {
                    r.crossings
                        .iter()
                        .take(r.crossed)
                        .find(|c| c.edge == index)
                        .copied()
                });
                let active = row.is_some_and(|r| r.crossings.iter().any(|c| c.edge == index));
                vec![
                    edge_name(edge),
                    format!("{} to {}", num(edge.low.y), num(edge.high.y)),
                    if active { "yes" } else { "no" }.to_owned(),
                    crossing.map_or_else(dash, |c| num(c.t)),
                    crossing.map_or_else(dash, |c| num(c.x)),
                    crossing.map_or_else(dash, |c| values_text(fixed.mode, c.values)),
                ]
            })
            .collect();
        let title = row.map_or_else(
            || format!("ET of {}", triangle_name(*t)),
            |r| format!("ET and AET of {} at y = {}", triangle_name(*t), r.y),
        );
        Some(Table {
            title,
            columns: vec!["edge", "y range", "in AET", "t", "x", "values"],
            rows,
            highlight: None,
        })
    }
}

impl Snapshot for ShadeState {
    type Item = ShadeItem;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let fixed = self.fixed();
        let triangle = match self.focus {
            Focus::Face(face) => Some(face),
            Focus::Scanning(_) => self.scanned(),
            _ => None,
        };
        let vertex = match self.focus {
            Focus::Vertex(v) => Some(v),
            _ => None,
        };
        let normal = match self.focus {
            Focus::Face(face) => Some(fixed.face_normals[face]),
            Focus::Vertex(v) => Some(fixed.normals[v].normal),
            _ => None,
        };
        let intensity = match (self.focus, self.phase) {
            (Focus::Vertex(v), Some(Phase::Lighting)) => Some(fixed.vertex_light[v].intensity),
            (Focus::Face(face), Some(Phase::Lighting)) => Some(fixed.face_light[face].intensity),
            _ => self.pixel.and_then(|p| p.intensity),
        };
        let row = self.row;
        let pixel = self.pixel;
        info.var("phase", self.phase_text())
            .var("T", triangle.map_or_else(dash, triangle_name))
            .var("V", vertex.map_or_else(dash, vertex_name))
            .var("N", normal.map_or_else(dash, v3))
            .var("y", row.map_or_else(dash, |r| r.y.to_string()))
            .var(
                "xl",
                row.filter(|r| r.crossed >= 1)
                    .map_or_else(dash, |r| num(r.crossings[0].x)),
            )
            .var(
                "xr",
                row.filter(|r| r.crossed >= 2)
                    .map_or_else(dash, |r| num(r.crossings[1].x)),
            )
            .var("x", pixel.map_or_else(dash, |p| p.visit.x.to_string()))
            .var("s", pixel.map_or_else(dash, |p| num(p.visit.s)))
            .var("z", pixel.map_or_else(dash, |p| num(p.visit.values[0])))
            .var(
                "zbuffer[x, y]",
                pixel.map_or_else(dash, |p| depth_text(p.visit.stored)),
            )
            .var("I", intensity.map_or_else(dash, v3))
            .var("pixels written", self.written as i64)
    }

    fn tables(&self) -> Vec<Table> {
        let mut tables = vec![self.inspection_table()];
        match (self.phase, self.focus) {
            (_, Focus::Scanning(slot)) => tables.extend(self.edge_table(slot)),
            (Some(Phase::FaceNormals), _) => tables.push(self.triangle_table()),
            (Some(Phase::Lighting), _) if self.fixed().mode == Mode::Flat => {
                tables.push(self.triangle_table());
            }
            (Some(Phase::VertexNormals | Phase::Lighting), _) => tables.push(self.vertex_table()),
            _ => {}
        }
        tables
    }

    fn scene(&self, items: &[ShadeItem]) -> Scene {
        let mut image = self.image_scene(items);
        // A pixel the student clicked gets its equation beside the image, where the click was,
        // not only among the step's tables further down.
        if self.fixed().inspection.chosen {
            image.add_panel(Panel::Table(self.inspection_table()));
        }
        image.add_panel(Panel::Scene(Box::new(self.space_scene())));
        if self.fixed().mode != Mode::Flat {
            image.add_panel(Panel::Scene(Box::new(self.difference_scene())));
        }
        image
    }
}

/// The corners of pixel `(x, y)`, which covers `[x, x + 1] × [y, y + 1]`.
fn pixel_square(x: usize, y: usize) -> Vec<DVec2> {
    let (x, y) = (x as f64, y as f64);
    vec![
        DVec2::new(x, y),
        DVec2::new(x + 1.0, y),
        DVec2::new(x + 1.0, y + 1.0),
        DVec2::new(x, y + 1.0),
    ]
}

fn outline(scene: &mut Scene, points: &[DVec2], role: Role) {
    for (k, a) in points.iter().enumerate() {
        scene.segment(*a, points[(k + 1) % points.len()], role);
    }
}

impl ShadeState {
    fn view(&self) -> WorldRect {
        let input = &self.fixed().input;
        WorldRect::from_corners(
            DVec2::ZERO,
            DVec2::new(input.width as f64, input.height as f64),
        )
        .expand(1.0)
    }

    fn projected(&self, triangle: usize) -> Vec<DVec2> {
        let input = &self.fixed().input;
        input.triangles[triangle]
            .iter()
            .map(|v| DVec2::new(input.vertices[*v][0], input.vertices[*v][1]))
            .collect()
    }

    fn image_scene(&self, items: &[ShadeItem]) -> Scene {
        let fixed = self.fixed();
        let input = &fixed.input;
        let (w, h) = (input.width, input.height);
        let mut scene = Scene::new(self.view()).titled(format!(
            "{} shading: the image (intensities clamped to 1 for display)",
            fixed.mode.name()
        ));
        let mut colours: Vec<Rgba> = vec![[0; 4]; w * h];
        for item in items {
            if let ShadeItem::Pixel { x, y, intensity } = item
                && *x < w
                && *y < h
            {
                let [r, g, b] = bytes(*intensity);
                colours[y * w + x] = [r, g, b, 255];
            }
        }
        scene.push(Shape::Image(Image::new(
            DVec2::splat(0.5),
            w,
            h,
            Pixels::Colors(colours),
        )));
        outline(
            &mut scene,
            &[
                DVec2::ZERO,
                DVec2::new(w as f64, 0.0),
                DVec2::new(w as f64, h as f64),
                DVec2::new(0.0, h as f64),
            ],
            Role::Grid,
        );
        // The front triangles' outlines once their normals are known, faint; a finer mesh would
        // hide the shading under its lines, so only the current triangle is outlined there.
        if fixed.scans.len() <= MAX_OUTLINED {
            for t in 0..self.faces_done.min(input.triangles.len()) {
                if fixed.front[t] {
                    outline(&mut scene, &self.projected(t), Role::Grid);
                }
            }
        }
        match self.focus {
            Focus::Face(face) => {
                let role = if fixed.front[face] {
                    Role::Chosen
                } else {
                    Role::Negative
                };
                outline(&mut scene, &self.projected(face), role);
                let c = fixed.centroids[face];
                scene.point(DVec2::new(c[0], c[1]), triangle_name(face), role);
            }
            Focus::Vertex(v) => {
                let p = input.vertices[v];
                scene.point(DVec2::new(p[0], p[1]), vertex_name(v), Role::Current);
            }
            Focus::Scanning(_) => self.draw_scan(&mut scene),
            Focus::Nothing | Focus::AllVertices => {}
        }
        let [px, py] = fixed.inspection.pixel;
        if fixed.inspection.triangle.is_some() || fixed.inspection.chosen {
            outline(&mut scene, &pixel_square(px, py), Role::Midpoint);
        }
        let light = input.light.position;
        let at = DVec2::new(light[0], light[1]);
        let view = self.view();
        if at.x >= view.min.x && at.x <= view.max.x && at.y >= view.min.y && at.y <= view.max.y {
            scene.point(at, "light (x, y)", Role::Guide);
        }
        scene
    }

    fn draw_scan(&self, scene: &mut Scene) {
        let fixed = self.fixed();
        let Some(t) = self.scanned() else {
            return;
        };
        outline(scene, &self.projected(t), Role::Chosen);
        let Some(row) = self.row else {
            return;
        };
        let yc = row.y as f64 + 0.5;
        let w = fixed.input.width as f64;
        scene.dashed(DVec2::new(0.0, yc), DVec2::new(w, yc), Role::Guide);
        if let Some((_, scan)) = fixed.scans.iter().find(|(index, _)| *index == t) {
            for crossing in &row.crossings {
                if let Some(edge) = scan.et.get(crossing.edge) {
                    scene.segment(
                        DVec2::new(edge.low.x, edge.low.y),
                        DVec2::new(edge.high.x, edge.high.y),
                        Role::Candidate,
                    );
                }
            }
        }
        let names = ["xl", "xr"];
        for (k, crossing) in row.crossings.iter().take(row.crossed).enumerate() {
            scene.point(DVec2::new(crossing.x, yc), names[k], Role::Current);
        }
        if row.crossed == 2 {
            scene.segment(
                DVec2::new(row.crossings[0].x, yc),
                DVec2::new(row.crossings[1].x, yc),
                Role::Current,
            );
        }
        if let Some(pixel) = self.pixel {
            let role = if pixel.intensity.is_some() {
                Role::Positive
            } else {
                Role::Negative
            };
            outline(scene, &pixel_square(pixel.visit.x, pixel.visit.y), role);
        }
    }

    fn space_scene(&self) -> Scene {
        let fixed = self.fixed();
        let input = &fixed.input;
        let mut scene = Scene::new_space(Orbit {
            yaw: 0.45,
            pitch: 0.3,
        })
        .titled("the mesh in space: vertex normals, the light (faces flat-shaded)");
        let points: Vec<DVec3> = input
            .vertices
            .iter()
            .map(|p| DVec3::from_array(*p))
            .collect();
        let (lo, hi) = points.iter().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(*p), hi.max(*p)),
        );
        let centre = (lo + hi) / 2.0;
        let size = (hi - lo).length().max(1e-9);
        for (t, triangle) in input.triangles.iter().enumerate() {
            let [r, g, b] = bytes(fixed.face_light[t].intensity);
            scene.push3(Shape3::Polygon {
                points: triangle.iter().map(|v| to_space(points[*v])).collect(),
                role: Role::Rgb([r, g, b]),
            });
        }
        let highlighted = match self.focus {
            Focus::Face(face) => Some(face),
            Focus::Scanning(_) => self.scanned(),
            _ => None,
        };
        if let Some(t) = highlighted {
            let corners: Vec<DVec3> = input.triangles[t]
                .iter()
                .map(|v| to_space(points[*v]))
                .collect();
            for k in 0..3 {
                scene.segment3(corners[k], corners[(k + 1) % 3], Role::Chosen, false);
            }
        }
        // Normals of the vertices on front triangles (the others point away, behind the mesh).
        let length_drawn = 0.12 * size;
        let current = match self.focus {
            Focus::Vertex(v) => Some(v),
            _ => None,
        };
        for (v, entry) in fixed.normals.iter().enumerate().take(self.normals_done) {
            let seen = entry.faces.iter().any(|t| fixed.front[*t]);
            if !(seen || current == Some(v)) {
                continue;
            }
            let from = points[v];
            let to = from + DVec3::from_array(entry.normal) * length_drawn;
            let role = if current == Some(v) {
                Role::Current
            } else {
                Role::Series(2)
            };
            scene.segment3(to_space(from), to_space(to), role, false);
        }
        if let Some(pixel) = self.pixel {
            let v = pixel.visit;
            let at = DVec3::new(v.x as f64 + 0.5, v.y as f64 + 0.5, v.values[0]);
            scene.point3(to_space(at), "P", Role::Current);
        }
        for (position, name) in [(input.light.position, "light"), (input.viewer, "viewer")] {
            let p = DVec3::from_array(position);
            if (p - centre).length() <= 0.8 * size {
                scene.point3(to_space(p), name, Role::Midpoint);
            } else {
                // Far away: a dashed pointer towards it keeps the mesh large in the panel.
                let towards = centre + (p - centre).normalize_or_zero() * 0.8 * size;
                scene.segment3(to_space(centre), to_space(towards), Role::Guide, true);
                scene.point3(to_space(towards), format!("to the {name}"), Role::Midpoint);
            }
        }
        scene
    }

    fn difference_scene(&self) -> Scene {
        let fixed = self.fixed();
        let input = &fixed.input;
        let (w, h) = (input.width, input.height);
        let means: Vec<Option<f64>> = fixed
            .difference
            .iter()
            .map(|d| d.map(|d| (d[0] + d[1] + d[2]) / 3.0))
            .collect();
        let largest = means.iter().flatten().fold(0.0_f64, |m, d| m.max(d.abs()));
        let scale = if largest > 0.0 { largest } else { 1.0 };
        let mix = |t: f64, to: [f64; 3]| -> Rgba {
            let c = [0, 1, 2].map(|k| (255.0 + t * (to[k] - 255.0)).round() as u8);
            [c[0], c[1], c[2], 255]
        };
        let colours = means
            .iter()
            .map(|m| match m {
                None => [0; 4],
                // The square root, so that a small difference still shows on a projector.
                Some(d) if *d >= 0.0 => mix((d / scale).sqrt(), [200.0, 30.0, 30.0]),
                Some(d) => mix((-d / scale).sqrt(), [30.0, 80.0, 200.0]),
            })
            .collect();
        let mut scene = Scene::new(self.view()).titled(format!(
            "Gouraud - Phong: red Gouraud brighter, blue Phong (full colour = {}, square-root scale)",
            num(largest)
        ));
        scene.push(Shape::Image(Image::new(
            DVec2::splat(0.5),
            w,
            h,
            Pixels::Colors(colours),
        )));
        for (t, _) in &fixed.scans {
            outline(&mut scene, &self.projected(*t), Role::Grid);
        }
        let [px, py] = fixed.inspection.pixel;
        if fixed.inspection.triangle.is_some() {
            outline(&mut scene, &pixel_square(px, py), Role::Midpoint);
        }
        scene
    }
}
