//! The inverse mapping's steps: the listing, the state after each line, the pictures (the image
//! with the pixel, the footprint on the texture, the corners on the octant) and the recorded run.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};

use glam::{DVec2, DVec3};
use stepwise_core::{
    Image, Milestone, Orbit, Panel, Pixels, Role, Scene, Shape, StepInfo, Table, VarValue,
};

use super::{
    CORNER_OFFSETS, Corner, Filtered, InverseInput, filter, rendered, row_times, transposed,
};
use crate::color::{num, triple};
use crate::texture::mapping::sphere_point;
use crate::texture::{Texels, angle_text};
use crate::trace::{Recorder, Snapshot, TraceStepper};
use crate::transform::space_axes;

stepwise_core::listing! {
    /// The lines of the listing.
    pub enum Line {
        /// The camera.
        Camera => "T = R_y(α_y) · R_x(α_x),  T⁻¹ = transpose of T   -- [x' y' z'] = [x y z] · T",
        /// The loop.
        ForCorner => "for each corner (P_x, P_y) of the pixel:",
        /// To the normalized image.
        Screen => "    x' = P_x / (n/2) - 1,  y' = P_y / (n/2) - 1",
        /// Onto the sphere.
        Depth => "    z' = √(1 - (x'² + y'²))           -- the depth: the unit sphere faces us",
        /// Into the world.
        World => "    [x y z 1] = [x' y' z' 1] · T⁻¹",
        /// The sphere's parameters.
        Angles => "    φ = acos y,  θ = asin(x / sin φ)",
        /// Into texture space.
        Texture => "    u = θ / (π/2),  v = (π/2 - φ) / (π/4)",
        /// The filter.
        Filter => "value = average of the texels under the footprint (bilinear if it is under one texel)",
    }
}

/// The values known after a line.
#[derive(Debug, Clone, PartialEq)]
pub struct InverseState {
    /// The input.
    pub input: std::rc::Rc<InverseInput>,
    /// The whole run's corners (the picture shows those reached).
    pub corners: std::rc::Rc<[Corner; 4]>,
    /// How far each corner has got: 0 none, 1 screen, 2 depth, 3 world, 4 angles, 5 texture.
    pub reached: [u8; 4],
    /// Whether T is known.
    pub camera: bool,
    /// The corner being followed.
    pub current: Option<usize>,
    /// The filtered value once computed.
    pub filtered: Option<std::rc::Rc<Filtered>>,
    /// The whole image, rendered once.
    pub image: std::rc::Rc<[[u8; 4]]>,
    /// The texture's texels, as the run was started with (an image opened since changes no run).
    pub texels: std::sync::Arc<Texels>,
}

const SCREEN: u8 = 1;
const DEPTH: u8 = 2;
const WORLD: u8 = 3;
const ANGLES: u8 = 4;
const TEXTURE: u8 = 5;

fn cell(value: f64, reached: bool) -> String {
    if reached {
        format!("{value:.4}")
    } else {
        String::new()
    }
}

impl Snapshot for InverseState {
    type Item = [f64; 3];

    fn vars(&self, info: StepInfo) -> StepInfo {
        let corner = self.current.map(|k| (self.corners[k], self.reached[k]));
        let show = |level: u8, text: &dyn Fn(&Corner) -> String| {
            corner.map_or_else(
                || "-".to_owned(),
                |(c, reached)| {
                    if reached >= level {
                        text(&c)
                    } else {
                        "?".to_owned()
                    }
                },
            )
        };
        info.var(
            "pixel",
            VarValue::Text(format!(
                "[{}, {}] to [{}, {}]",
                num(self.input.pixel[0]),
                num(self.input.pixel[1]),
                num(self.input.pixel[0] + 1.0),
                num(self.input.pixel[1] + 1.0)
            )),
        )
        .var(
            "corner",
            VarValue::Text(corner.map_or_else(
                || "-".to_owned(),
                |(c, _)| format!("({}, {})", num(c.pixel[0]), num(c.pixel[1])),
            )),
        )
        .var(
            "(x', y')",
            VarValue::Text(show(SCREEN, &|c| {
                format!("({}, {})", num(c.camera[0]), num(c.camera[1]))
            })),
        )
        .var("z'", VarValue::Text(show(DEPTH, &|c| num(c.camera[2]))))
        .var(
            "(x, y, z)",
            VarValue::Text(show(WORLD, &|c| triple(c.world))),
        )
        .var("φ", VarValue::Text(show(ANGLES, &|c| angle_text(c.phi))))
        .var("θ", VarValue::Text(show(ANGLES, &|c| angle_text(c.theta))))
        .var(
            "(u, v)",
            VarValue::Text(show(TEXTURE, &|c| format!("({}, {})", num(c.u), num(c.v)))),
        )
        .var(
            "value",
            VarValue::Text(
                self.filtered
                    .as_ref()
                    .map_or_else(|| "?".to_owned(), |f| triple(f.value)),
            ),
        )
    }

    fn tables(&self) -> Vec<Table> {
        let rows = |columns: &dyn Fn(&Corner, u8) -> Vec<String>| {
            self.corners
                .iter()
                .zip(self.reached)
                .map(|(c, reached)| {
                    let mut row = vec![num(c.pixel[0]), num(c.pixel[1])];
                    row.extend(columns(c, reached));
                    row
                })
                .collect::<Vec<_>>()
        };
        let t = self.input.camera();
        let inverse = transposed(&t);
        let matrix_rows = (0..3)
            .map(|i| {
                let mut row: Vec<String> = t[i].iter().map(|v| format!("{v:.3}")).collect();
                row.extend(inverse[i].iter().map(|v| format!("{v:.3}")));
                row
            })
            .collect();
        let mut tables = Vec::new();
        if self.camera {
            tables.push(Table {
                title: "T and T⁻¹ (without their row and column of the homogeneous 1)".to_owned(),
                columns: vec!["T", "", "", "T⁻¹", "", ""],
                rows: matrix_rows,
                highlight: None,
            });
        }
        tables.extend([
            Table {
                title: "the corners in the camera's coordinates".to_owned(),
                columns: vec!["P_x", "P_y", "x'", "y'", "z'"],
                rows: rows(&|c, r| {
                    vec![
                        cell(c.camera[0], r >= SCREEN),
                        cell(c.camera[1], r >= SCREEN),
                        cell(c.camera[2], r >= DEPTH),
                    ]
                }),
                highlight: self.current,
            },
            Table {
                title: "the corners in the world".to_owned(),
                columns: vec!["P_x", "P_y", "x", "y", "z"],
                rows: rows(&|c, r| c.world.iter().map(|v| cell(*v, r >= WORLD)).collect()),
                highlight: self.current,
            },
            Table {
                title: "the corners in texture space".to_owned(),
                columns: vec!["P_x", "P_y", "φ", "θ", "u", "v"],
                rows: rows(&|c, r| {
                    let degrees = |a: f64| {
                        if r >= ANGLES {
                            format!("{:.2}°", a.to_degrees())
                        } else {
                            String::new()
                        }
                    };
                    vec![
                        degrees(c.phi),
                        degrees(c.theta),
                        cell(c.u, r >= TEXTURE),
                        cell(c.v, r >= TEXTURE),
                    ]
                }),
                highlight: self.current,
            },
        ]);
        tables
    }

    fn scene(&self, _items: &[[f64; 3]]) -> Scene {
        let texels = &self.texels;
        let mut scene = self.image();
        scene.add_panel(Panel::Scene(Box::new(self.texture_panel(texels))));
        scene.add_panel(Panel::Scene(Box::new(self.space())));
        scene
    }
}

impl InverseState {
    /// The image of the rotated octant, each pixel filtered from its footprint as the stepped
    /// pixel is; the pixel outlined, its corners marked as they are reached.
    fn image(&self) -> Scene {
        let n = self.input.resolution as usize;
        let pixels = self.image.to_vec();
        let mut scene = Scene::new(crate::ray::cast::image_view(n, n))
            .titled("the rotated octant, orthographic (click a pixel)");
        scene.push(Shape::Image(Image::new(
            DVec2::ZERO,
            n,
            n,
            Pixels::Colors(pixels),
        )));
        // The sphere's outline: the disc x'² + y'² ≤ 1.
        let half = n as f64 / 2.0;
        let circle = (0..=96)
            .map(|k| {
                let a = f64::from(k) * std::f64::consts::TAU / 96.0;
                DVec2::new(half * (1.0 + a.cos()) - 0.5, half * (1.0 + a.sin()) - 0.5)
            })
            .collect();
        scene.push(Shape::Polyline {
            points: circle,
            role: Role::Guide,
            dashed: true,
        });
        let [px, py] = self.input.pixel;
        // Pixel (i, j) is centred on world (i, j): its corners are at ±1/2.
        let outline = CORNER_OFFSETS
            .iter()
            .chain(std::iter::once(&CORNER_OFFSETS[0]))
            .map(|[dx, dy]| DVec2::new(px + dx - 0.5, py + dy - 0.5))
            .collect();
        scene.push(Shape::Polyline {
            points: outline,
            role: Role::Current,
            dashed: false,
        });
        for (k, corner) in self.corners.iter().enumerate() {
            if self.reached[k] >= SCREEN {
                let role = if self.current == Some(k) {
                    Role::Current
                } else {
                    Role::Chosen
                };
                scene.point(
                    DVec2::new(corner.pixel[0] - 0.5, corner.pixel[1] - 0.5),
                    format!("{}", k + 1),
                    role,
                );
            }
        }
        scene
    }

    /// The texture with the footprint of the corners reached so far, and the texels filtered.
    fn texture_panel(&self, texels: &Texels) -> Scene {
        let mut scene = texels.panel("the pixel's footprint in texture space");
        let reached: Vec<DVec2> = self
            .corners
            .iter()
            .zip(self.reached)
            .filter(|(_, r)| *r >= TEXTURE)
            .map(|(c, _)| texels.world(c.u, c.v))
            .collect();
        if let Some(filtered) = &self.filtered {
            for tap in &filtered.taps {
                Texels::texel_outline(&mut scene, tap.texel, Role::Candidate);
            }
        }
        if reached.len() > 1 {
            let mut points = reached.clone();
            if reached.len() == 4 {
                points.push(reached[0]);
            }
            scene.push(Shape::Polyline {
                points,
                role: Role::Current,
                dashed: false,
            });
        }
        for (k, (corner, r)) in self.corners.iter().zip(self.reached).enumerate() {
            if r >= TEXTURE {
                scene.point(
                    texels.world(corner.u, corner.v),
                    format!("{}", k + 1),
                    Role::Current,
                );
            }
        }
        // Onto the whole footprint from the first step on (the app keeps a panel's view for the
        // run), with a few texels around it and room above for the title.
        let all = self.corners.iter().map(|c| texels.world(c.u, c.v));
        if let Some(view) = stepwise_core::WorldRect::around(all) {
            let size = view.size().max_element().max(4.0);
            let view = view.expand(size * 0.6);
            scene.view = stepwise_core::WorldRect::from_corners(
                view.min,
                view.max + DVec2::new(0.0, view.size().y * 0.15),
            );
        }
        scene
    }

    /// The octant in the world with the corners on it and the direction the camera looks in.
    fn space(&self) -> Scene {
        let mut scene = Scene::new_space(Orbit {
            yaw: 0.5,
            pitch: 0.45,
        })
        .titled("the corners on the octant (world)");
        space_axes(&mut scene, DVec3::ZERO, DVec3::ONE);
        for k in 0..=8 {
            let s = f64::from(k) / 8.0;
            let along_u = |t: f64| sphere_point(t * FRAC_PI_2, FRAC_PI_2 - s * FRAC_PI_4);
            let along_v = |t: f64| sphere_point(s * FRAC_PI_2, FRAC_PI_2 - t * FRAC_PI_4);
            for curve in [&along_u as &dyn Fn(f64) -> [f64; 3], &along_v] {
                let mut last = DVec3::from(curve(0.0));
                for step in 1..=16 {
                    let next = DVec3::from(curve(f64::from(step) / 16.0));
                    scene.segment3(last, next, Role::Grid, false);
                    last = next;
                }
            }
        }
        // The camera looks along -z' towards the sphere: the world direction of +z' is T's
        // third column read as a row of T⁻¹.
        let inverse = transposed(&self.input.camera());
        let toward_eye = DVec3::from(row_times([0.0, 0.0, 1.0], &inverse));
        scene.segment3(toward_eye * 1.6, toward_eye * 1.05, Role::Guide, true);
        scene.point3(toward_eye * 1.6, "to the eye", Role::Guide);
        for (k, (corner, r)) in self.corners.iter().zip(self.reached).enumerate() {
            if r >= WORLD {
                let role = if self.current == Some(k) {
                    Role::Current
                } else {
                    Role::Chosen
                };
                scene.point3(DVec3::from(corner.world), format!("{}", k + 1), role);
            }
        }
        scene
    }
}

/// Records the corners' journey and the filter.
#[allow(
    clippy::too_many_lines,
    reason = "the listing's lines in order, each with its narration"
)]
pub fn run(input: &InverseInput, corners: [Corner; 4]) -> TraceStepper<InverseState> {
    let texels = input.texture.texels();
    let mut st = InverseState {
        input: std::rc::Rc::new(input.clone()),
        corners: std::rc::Rc::new(corners),
        reached: [0; 4],
        camera: false,
        current: None,
        filtered: None,
        image: rendered(input, &texels).into(),
        texels: std::sync::Arc::clone(&texels),
    };
    let n = input.resolution;
    let [px, py] = input.pixel;
    let mut rec = Recorder::new(
        format!(
            "The octant textured with {}, turned {}° about y and then {}° about x, is seen \
             orthographically in {n} x {n} pixels. Pixel {} ≤ P_x ≤ {}, {} ≤ P_y ≤ {} is taken \
             back corner by corner: to the camera's coordinates, onto the sphere, into the world, \
             to (φ, θ) and to (u, v). What its corners enclose there is what the pixel shows.",
            input.texture.describe(),
            num(input.rotate_y),
            num(input.rotate_x),
            num(px),
            num(px + 1.0),
            num(py),
            num(py + 1.0)
        ),
        &st,
    );
    st.camera = true;
    rec.line(
        Line::Camera,
        format!(
            "T turns the world into the camera's frame (see the table). Its inverse is its \
             transpose, since T is a rotation. With α_y = {}° and α_x = {}°.",
            num(input.rotate_y),
            num(input.rotate_x)
        ),
        &st,
    );
    let half = f64::from(n) / 2.0;
    for (k, corner) in corners.iter().enumerate() {
        st.current = Some(k);
        rec.line(
            Line::ForCorner,
            format!(
                "Corner {} of 4: ({}, {}).",
                k + 1,
                num(corner.pixel[0]),
                num(corner.pixel[1])
            ),
            &st,
        );
        st.reached[k] = SCREEN;
        rec.line(
            Line::Screen,
            format!(
                "x' = {} / {} - 1 = {}, y' = {} / {} - 1 = {}: the image's -1 to 1.",
                num(corner.pixel[0]),
                num(half),
                num(corner.camera[0]),
                num(corner.pixel[1]),
                num(half),
                num(corner.camera[1])
            ),
            &st,
        );
        st.reached[k] = DEPTH;
        rec.line(
            Line::Depth,
            format!(
                "z' = √(1 - ({}² + {}²)) = {}: the point of the unit sphere in front of the \
                 corner (the depth a visible-surface algorithm would have kept).",
                num(corner.camera[0]),
                num(corner.camera[1]),
                num(corner.camera[2])
            ),
            &st,
        );
        st.reached[k] = WORLD;
        rec.line(
            Line::World,
            format!(
                "[x y z] = {} · T⁻¹ = {}.",
                triple(corner.camera),
                triple(corner.world)
            ),
            &st,
        );
        st.reached[k] = ANGLES;
        rec.line(
            Line::Angles,
            format!(
                "φ = acos({}) = {}, θ = asin({} / sin φ) = {}.",
                num(corner.world[1]),
                angle_text(corner.phi),
                num(corner.world[0]),
                angle_text(corner.theta)
            ),
            &st,
        );
        st.reached[k] = TEXTURE;
        rec.line(
            Line::Texture,
            format!(
                "u = θ / 90° = {}° / 90° = {}, v = (90° - φ) / 45° = (90° - {}°) / 45° = {}.",
                num(corner.theta.to_degrees()),
                num(corner.u),
                num(corner.phi.to_degrees()),
                num(corner.v)
            ),
            &st,
        );
    }
    st.current = None;
    let uv = corners.map(|c| [c.u, c.v]);
    let filtered = filter(&texels, &uv);
    let how = if filtered.bilinear {
        format!(
            "The footprint covers {} of a texel: one texel covers several pixels, so the four \
             texels around its centre are interpolated bilinearly.",
            num(filtered.area)
        )
    } else {
        format!(
            "The footprint covers about {} texels; the {} texels it touches are averaged, each \
             weighted by the part of it inside (measured on 4 x 4 points per texel).",
            num(filtered.area),
            filtered.taps.len()
        )
    };
    let value = filtered.value;
    st.filtered = Some(std::rc::Rc::new(filtered));
    rec.write(
        Line::Filter,
        Milestone::Write,
        format!(
            "{how} The pixel's value is {} (the diffuse colour the lighting model would \
             modulate).",
            triple(value)
        ),
        &st,
        vec![value],
    );
    rec.finish()
}
