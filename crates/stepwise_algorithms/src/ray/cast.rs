//! Ray casting (10.1): one primary ray per pixel from the eye, tested against every object; the
//! nearest intersection is lit by the local model with a shadow ray per light, and the image
//! fills row by row from the top.
//!
//! The whole image is computed when the stepper is made (a few milliseconds); the stepper is a
//! step counter over that record, so its keyframes cost nothing and any step can be shown at
//! once. Pixel (x, y) counts x from the left and y upwards from the bottom row, as everywhere in
//! Stepwise; its ray passes through the pixel's centre.
//!
//! ```
//! use stepwise_algorithms::ray::cast::{CastInput, image};
//! use stepwise_algorithms::ray::world::scenes;
//!
//! let input = CastInput { scene: scenes::spheres_on_a_floor(), width: 8, height: 6, pixel: None };
//! let (colors, hits) = image(&input);
//! // The bottom row sees the floor, object 0.
//! assert_eq!(hits[0], Some(0));
//! assert_eq!(colors.len(), 48);
//! ```

use std::rc::Rc;

use serde::{Deserialize, Serialize};
use serde_json::Value;
use stepwise_core::edit::{Editor, Field, Number, Place};
use stepwise_core::{
    AlgorithmSpec, DVec2, DVec3, Edit, Image, InputError, Listing, Meta, Milestone, Panel, Pixels,
    Role, Scene, Shape, StepEvent, StepInfo, Stepper, Table, WorldRect,
};

use super::geometry::Hit;
use super::space::{clipped, plan_scene, world_scene};
use super::world::{
    LocalModel, World, bytes, clamped, closest, edit_world, object_name, scenes, short_num,
    short_text,
};
use crate::color::num;
use crate::transform::vector::{add, scale, text};

/// The registry entry.
pub struct RayCast;

/// The panel of the plan with the scene's drag handles.
const PLAN_PANEL: usize = 2;

/// The largest image side of `ray.cast`.
pub const MAX_SIDE: u32 = 128;

/// A scene and the image to cast it into.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CastInput {
    /// The scene.
    pub scene: World,
    /// Pixels across.
    pub width: u32,
    /// Pixels up.
    pub height: u32,
    /// A picked pixel: a click on the image sets it and opens the run at its primary ray.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pixel: Option<[f64; 2]>,
}

const SIDE: Number = Number::range(1.0, MAX_SIDE as f64).snap(1.0);
/// Pixels on the image: whole numbers, so that a click rounds to the pixel it fell in (pixel
/// (x, y) is centred on (x, y)).
pub(crate) const PIXEL: Number = Number::range(0.0, MAX_SIDE as f64).snap(1.0).decimals(0);
/// A pixel picked on the image panel.
pub(crate) const ON_IMAGE: Place = Place::Point {
    x: 0,
    y: 1,
    scale: 1.0,
};

impl Edit for CastInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.size(
            &Field::new("width", "width").key("w"),
            &mut self.width,
            &SIDE,
        );
        e.size(
            &Field::new("height", "height").key("h"),
            &mut self.height,
            &SIDE,
        );
        e.option(
            &Field::new("pixel", "go to pixel")
                .key("px")
                .placed(ON_IMAGE)
                .picked_by_click(),
            &mut self.pixel,
            || [0.0, 0.0],
            |e, field, pixel| e.reals(field, pixel, &PIXEL),
        );
        edit_world(e, &mut self.scene, Some(PLAN_PANEL));
    }
}

/// Checks an image size, naming `width` and `height`.
pub(crate) fn check_size(width: u32, height: u32, max: u32) -> Result<(), InputError> {
    for (field, value) in [("width", width), ("height", height)] {
        if value == 0 || value > max {
            return Err(InputError::field(
                field,
                format!("{value} is outside 1..={max} pixels"),
            ));
        }
    }
    Ok(())
}

/// The pixel at `at` (whole numbers inside the image), naming `field`.
pub(crate) fn check_pixel(
    field: &str,
    at: [f64; 2],
    width: u32,
    height: u32,
) -> Result<[u32; 2], InputError> {
    let inside = |value: f64, side: u32| {
        value.is_finite() && value >= 0.0 && value < f64::from(side) && value.fract() == 0.0
    };
    if !inside(at[0], width) || !inside(at[1], height) {
        return Err(InputError::field(
            field,
            format!(
                "({}, {}) is not a pixel of the {width} x {height} image (whole numbers from 0)",
                num(at[0]),
                num(at[1])
            ),
        ));
    }
    Ok([at[0] as u32, at[1] as u32])
}

impl CastInput {
    /// Checks the scene, the size and the pixel.
    pub fn validated(&self) -> Result<(), InputError> {
        check_size(self.width, self.height, MAX_SIDE)?;
        if let Some(pixel) = self.pixel {
            check_pixel("pixel", pixel, self.width, self.height)?;
        }
        self.scene.validated()
    }
}

stepwise_core::listing! {
    /// The lines of the listing.
    pub enum Line {
        /// The primary ray.
        Primary => "for each pixel (x, y), rows from the top:  R(t) = eye + t d through the pixel's centre",
        /// One object's test.
        Test => "  for each object i:  t_i = nearest intersection of R with object i (none: ∞)",
        /// The nearest hit.
        Nearest => "  nearest = object with the smallest t_i;  none: pixel = background, next pixel",
        /// One shadow ray.
        Shadow => "  for each light j:  S_j = 0 if an object lies between P and light j, else 1",
        /// The local model.
        Local => "  pixel = I_a k_a O_d + Σ_j S_j f_att I_p [k_d O_d (N·L_j) + k_s O_s (N·H_j)^n]",
    }
}

/// One pixel of the image, written once its colour is known.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CastPixel {
    /// Column.
    pub x: u32,
    /// Row from the bottom.
    pub y: u32,
    /// The colour, clamped to [0, 1].
    pub color: [f64; 3],
    /// The object seen, if any.
    pub object: Option<usize>,
}

/// What the run computes for every pixel, in fill order (top row first).
#[derive(Debug)]
struct CastRecord {
    input: CastInput,
    /// The step count before each pixel's first step, and the total at the end.
    first_step: Vec<usize>,
    directions: Vec<[f64; 3]>,
    /// t of every object per pixel (objects consecutive).
    tests: Vec<Option<f64>>,
    nearest: Vec<Option<(usize, Hit)>>,
    /// The blocker of every light per pixel (lights consecutive).
    blockers: Vec<Option<(usize, f64)>>,
    colors: Vec<[f64; 3]>,
}

impl CastRecord {
    fn new(input: &CastInput) -> Self {
        let world = &input.scene;
        let count = (input.width * input.height) as usize;
        let (objects, lights) = (world.objects.0.len(), world.lights.len());
        let mut record = Self {
            input: input.clone(),
            first_step: Vec::with_capacity(count + 1),
            directions: Vec::with_capacity(count),
            tests: Vec::with_capacity(count * objects),
            nearest: Vec::with_capacity(count),
            blockers: Vec::with_capacity(count * lights),
            colors: Vec::with_capacity(count),
        };
        let mut steps = 0;
        for order in 0..count {
            let [x, y] = pixel_of(input, order);
            let direction = world.primary(input.width, input.height, x, y);
            let eye = world.camera.eye;
            // Each object once: its t for the table, and the nearest of them.
            let hits: Vec<Option<Hit>> = world
                .objects
                .0
                .iter()
                .map(|object| object.shape.intersect(eye, direction, super::world::T_MIN))
                .collect();
            record.tests.extend(hits.iter().map(|hit| hit.map(|h| h.t)));
            let nearest = closest(hits);
            record.first_step.push(steps);
            steps += 2 + objects;
            let color = if let Some((index, hit)) = nearest {
                steps += lights + 1;
                let local = world.local(index, &hit, direction, true);
                record.blockers.extend(local.blockers.iter().copied());
                clamped(local.intensity)
            } else {
                record.blockers.extend(std::iter::repeat_n(None, lights));
                world.background
            };
            record.directions.push(direction);
            record.nearest.push(nearest);
            record.colors.push(color);
        }
        record.first_step.push(steps);
        record
    }

    fn total(&self) -> usize {
        self.first_step.last().copied().unwrap_or(0)
    }

    /// The pixel (fill order) and the step within it of 0-based step `k`.
    fn locate(&self, k: usize) -> (usize, usize) {
        let order = self.first_step.partition_point(|first| *first <= k) - 1;
        (order, k - self.first_step[order])
    }

    fn objects(&self) -> usize {
        self.input.scene.objects.0.len()
    }

    fn lights(&self) -> usize {
        self.input.scene.lights.len()
    }

    /// What step `sub` of a pixel is.
    fn phase(&self, order: usize, sub: usize) -> Phase {
        let objects = self.objects();
        match sub {
            0 => Phase::Primary,
            s if s <= objects => Phase::Test(s - 1),
            s if s == objects + 1 => Phase::Nearest,
            s if self.nearest[order].is_some() && s < objects + 2 + self.lights() => {
                Phase::Shadow(s - objects - 2)
            }
            _ => Phase::Local,
        }
    }

    fn pixel_item(&self, order: usize) -> CastPixel {
        let [x, y] = pixel_of(&self.input, order);
        CastPixel {
            x,
            y,
            color: self.colors[order],
            object: self.nearest[order].map(|(index, _)| index),
        }
    }

    /// S_j as the narration and the table write it: 1 or 0, or `-` for a light behind the
    /// surface (no shadow ray; the light adds nothing either way).
    fn shadow_factor(&self, order: usize, local: Option<&LocalModel>, light: usize) -> String {
        if local.is_some_and(|l| l.lighting.lights[light].behind()) {
            return "-".to_owned();
        }
        let blocked = self.blockers[order * self.lights() + light].is_some();
        u8::from(!blocked).to_string()
    }

    fn local(&self, order: usize) -> Option<LocalModel> {
        let (index, hit) = self.nearest[order]?;
        Some(
            self.input
                .scene
                .local(index, &hit, self.directions[order], true),
        )
    }
}

/// "1 object" or "3 objects": `one` for a single thing, `many` with the count otherwise.
fn counted(count: usize, one: &str, many: &str) -> String {
    if count == 1 {
        one.to_owned()
    } else {
        format!("{many} ({count})")
    }
}

/// Pixel (x, y) of fill-order index `order`: rows from the top, each from the left.
fn pixel_of(input: &CastInput, order: usize) -> [u32; 2] {
    let width = input.width.max(1) as usize;
    let row = order / width;
    [
        (order % width) as u32,
        input.height.saturating_sub(1 + row as u32),
    ]
}

/// The fill-order index of pixel (x, y).
fn order_of(input: &CastInput, [x, y]: [u32; 2]) -> usize {
    (input.height - 1 - y) as usize * input.width as usize + x as usize
}

/// Where the stepper is within a pixel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Primary,
    Test(usize),
    Nearest,
    Shadow(usize),
    Local,
}

/// The stepper: a count of steps done over the record.
#[derive(Debug, Clone)]
pub struct CastStepper {
    record: Rc<CastRecord>,
    done: usize,
}

impl CastStepper {
    fn at(&self) -> Option<(usize, usize, Phase)> {
        let k = self.done.checked_sub(1)?;
        let (order, sub) = self.record.locate(k);
        Some((order, sub, self.record.phase(order, sub)))
    }

    fn ends_pixel(&self, order: usize, phase: Phase) -> bool {
        match phase {
            Phase::Local => true,
            Phase::Nearest => self.record.nearest[order].is_none(),
            _ => false,
        }
    }
}

impl Stepper for CastStepper {
    type Item = CastPixel;

    fn step(&mut self, out: &mut Vec<CastPixel>) -> Option<StepEvent> {
        if self.done >= self.record.total() {
            return None;
        }
        self.done += 1;
        let (order, _, phase) = self.at()?;
        let line = match phase {
            Phase::Primary => Line::Primary,
            Phase::Test(_) => Line::Test,
            Phase::Nearest => Line::Nearest,
            Phase::Shadow(_) => Line::Shadow,
            Phase::Local => Line::Local,
        };
        let milestone = if self.ends_pixel(order, phase) {
            out.push(self.record.pixel_item(order));
            // The last pixel of a row is a phase: "next phase" moves row by row.
            let width = self.record.input.width as usize;
            if (order + 1) % width == 0 {
                Milestone::Phase
            } else {
                Milestone::Write
            }
        } else {
            Milestone::Line
        };
        Some(StepEvent::new(line, milestone))
    }

    #[allow(
        clippy::too_many_lines,
        reason = "one narration per phase of a pixel, in the listing's order"
    )]
    fn info(&self) -> StepInfo {
        let record = &self.record;
        let input = &record.input;
        let world = &input.scene;
        let Some((order, sub, phase)) = self.at() else {
            return StepInfo::new(format!(
                "Ray casting a {} x {} image: for every pixel a ray from the eye {} through the \
                 pixel's centre, tested against {}; the nearest hit is lit by the local model, \
                 with a shadow ray to {}. The image fills row by row from the top. Click a pixel \
                 to go to its ray; drag the eye, the lights and the objects on the plan.",
                input.width,
                input.height,
                text(world.camera.eye),
                counted(record.objects(), "object", "each of the objects"),
                counted(record.lights(), "the light", "each of the lights")
            ))
            .var("pixel", "-".to_owned());
        };
        let [x, y] = pixel_of(input, order);
        let direction = record.directions[order];
        let tests = &record.tests[order * record.objects()..(order + 1) * record.objects()];
        let nearest = record.nearest[order];
        let narration = match phase {
            Phase::Primary => format!(
                "Pixel ({x}, {y}): the primary ray R(t) = eye + t d with the unit direction d = \
                 {} through the pixel's centre; t is the distance from the eye.",
                text(direction)
            ),
            Phase::Test(i) => {
                let name = object_name(world, i);
                match tests[i] {
                    Some(t) => format!(
                        "{name}: the ray meets it at t = {}{}.",
                        num(t),
                        if tests[..i].iter().flatten().all(|u| t < *u) {
                            ", the nearest so far"
                        } else {
                            ", not nearer than an earlier hit"
                        }
                    ),
                    None => format!("{name}: no intersection in front of the eye."),
                }
            }
            Phase::Nearest => match nearest {
                Some((index, hit)) => format!(
                    "The nearest hit is {} at t = {}: P = {}, the normal N = {} turned towards \
                     the eye{}.",
                    object_name(world, index),
                    num(hit.t),
                    text(hit.point),
                    text(hit.normal),
                    if hit.from_behind {
                        " (the ray meets the surface from behind)"
                    } else {
                        ""
                    }
                ),
                None => format!(
                    "No object is hit: the pixel gets the background {}.",
                    text(world.background)
                ),
            },
            Phase::Shadow(j) => {
                let blocker = record.blockers[order * record.lights() + j];
                let local = record.local(order);
                let behind = local
                    .as_ref()
                    .is_some_and(|l| l.lighting.lights[j].behind());
                if behind {
                    format!(
                        "Light {}: it is behind the surface (N·L ≤ 0), so it adds nothing and no \
                         shadow ray is needed.",
                        j + 1
                    )
                } else if let Some((index, t)) = blocker {
                    format!(
                        "Light {}: the shadow ray from P meets {} after {} before reaching the \
                         light: S_{} = 0, P is in its shadow.",
                        j + 1,
                        object_name(world, index),
                        num(t),
                        j + 1
                    )
                } else {
                    format!(
                        "Light {}: the shadow ray from P reaches it unblocked: S_{} = 1.",
                        j + 1,
                        j + 1
                    )
                }
            }
            Phase::Local => {
                let local = record.local(order);
                let lit: Vec<String> = (0..record.lights())
                    .map(|j| {
                        format!(
                            "S_{} = {}",
                            j + 1,
                            record.shadow_factor(order, local.as_ref(), j)
                        )
                    })
                    .collect();
                let intensity = local.map_or(record.colors[order], |l| l.intensity);
                let clamp_note = if intensity == record.colors[order] {
                    String::new()
                } else {
                    format!(" (I = {}, clamped to 1)", text(intensity))
                };
                format!(
                    "The local model at P with {}: the pixel's colour {}{clamp_note}.",
                    lit.join(", "),
                    text(record.colors[order])
                )
            }
        };
        let mut info = StepInfo::new(narration)
            .var("pixel", format!("({x}, {y})"))
            .var("d", text(direction));
        let tested = match phase {
            Phase::Primary => 0,
            Phase::Test(i) => i + 1,
            _ => record.objects(),
        };
        let nearest_so_far = tests[..tested]
            .iter()
            .enumerate()
            .filter_map(|(i, t)| t.map(|t| (i, t)))
            .min_by(|a, b| a.1.total_cmp(&b.1));
        info = info.var(
            "nearest",
            nearest_so_far.map_or_else(
                || "none".to_owned(),
                |(i, t)| format!("object {} at t = {}", i + 1, num(t)),
            ),
        );
        if sub > record.objects()
            && let Some((_, hit)) = nearest
        {
            info = info.var("P", text(hit.point)).var("N", text(hit.normal));
        }
        if matches!(phase, Phase::Local) || nearest.is_none() && phase == Phase::Nearest {
            info = info.var("colour", text(record.colors[order]));
        }
        info
    }

    fn tables(&self) -> Vec<Table> {
        let Some((order, _, phase)) = self.at() else {
            return Vec::new();
        };
        let record = &self.record;
        let world = &record.input.scene;
        let [x, y] = pixel_of(&record.input, order);
        let objects = record.objects();
        let tests = &record.tests[order * objects..(order + 1) * objects];
        let tested = match phase {
            Phase::Primary => 0,
            Phase::Test(i) => i + 1,
            _ => objects,
        };
        let nearest = record.nearest[order].map(|(index, _)| index);
        let rows = (0..objects)
            .map(|i| {
                let known = i < tested;
                vec![
                    (i + 1).to_string(),
                    world.objects.0[i].shape.name().to_owned(),
                    if known {
                        tests[i].map_or_else(|| "no hit".to_owned(), num)
                    } else {
                        "-".to_owned()
                    },
                    if tested == objects && nearest == Some(i) {
                        "nearest".to_owned()
                    } else {
                        String::new()
                    },
                ]
            })
            .collect();
        let mut tables = vec![Table {
            title: format!("the ray of pixel ({x}, {y}) against each object"),
            columns: vec!["object", "shape", "t", ""],
            rows,
            highlight: match phase {
                Phase::Test(i) => Some(i),
                _ => None,
            },
        }];
        if let (Phase::Shadow(_) | Phase::Local, Some(local)) = (phase, record.local(order)) {
            let shown = match phase {
                Phase::Shadow(j) => j + 1,
                _ => record.lights(),
            };
            let rows = local
                .lighting
                .lights
                .iter()
                .zip(&local.blockers)
                .take(shown)
                .enumerate()
                .map(|(j, (terms, blocker))| {
                    let s = record.shadow_factor(order, Some(&local), j);
                    vec![
                        (j + 1).to_string(),
                        short_num(terms.n_dot_l_raw),
                        blocker.map_or_else(
                            || "-".to_owned(),
                            |(index, _)| format!("object {}", index + 1),
                        ),
                        s,
                        short_text(terms.diffuse),
                        short_text(terms.specular),
                    ]
                })
                .collect();
            tables.push(Table {
                title: format!(
                    "lights at P (ambient term {})",
                    text(local.lighting.ambient)
                ),
                columns: vec!["light", "N·L", "blocked by", "S_j", "diffuse", "specular"],
                rows,
                highlight: match phase {
                    Phase::Shadow(j) => Some(j),
                    _ => None,
                },
            });
        }
        tables
    }

    fn scene(&self, items: &[CastPixel]) -> Scene {
        let record = &self.record;
        let input = &record.input;
        let mut scene = image_scene(
            input.width,
            input.height,
            items.iter().map(|p| ([p.x, p.y], p.color)),
            "the image, filling row by row from the top",
        );
        let at = self.at();
        if let Some((order, _, _)) = at {
            let [x, y] = pixel_of(input, order);
            pixel_outline(&mut scene, [x, y], Role::Current);
        }
        let world = &input.scene;
        let aspect = f64::from(input.width) / f64::from(input.height.max(1));
        let mut space = world_scene(world, "the scene: the current pixel's rays", aspect);
        if let Some((order, _, phase)) = at {
            let eye = world.camera.eye;
            let direction = record.directions[order];
            let objects = record.objects();
            let tests = &record.tests[order * objects..(order + 1) * objects];
            let reached = match phase {
                Phase::Primary => None,
                Phase::Test(i) => tests[..=i].iter().flatten().copied().min_by(f64::total_cmp),
                _ => record.nearest[order].map(|(_, hit)| hit.t),
            };
            if let Some((from, to, _)) = clipped(world, eye, direction, reached) {
                space.segment3(from, to, Role::Current, false);
            }
            if let Phase::Test(i) = phase
                && let Some(t) = tests[i]
            {
                space.point3(
                    DVec3::from_array(add(eye, scale(t, direction))),
                    format!("t_{}", i + 1),
                    Role::Candidate,
                );
            }
            if let Some((_, hit)) =
                record.nearest[order].filter(|_| !matches!(phase, Phase::Primary | Phase::Test(_)))
            {
                // A hit far outside the objects (a distant stretch of the floor) is marked where
                // the drawn ray leaves the picture, so that the picture keeps its scale.
                let (end, far) = clipped(world, eye, direction, Some(hit.t))
                    .map_or((DVec3::from_array(hit.point), false), |(_, to, cut)| {
                        (to, cut)
                    });
                space.point3(end, if far { "P (farther on)" } else { "P" }, Role::Chosen);
                // Shadow rays from a far P would leave the picture too; the tables give them.
                let shown = match phase {
                    _ if far => 0,
                    Phase::Shadow(j) => j + 1,
                    Phase::Local => record.lights(),
                    _ => 0,
                };
                let local = record.local(order);
                for j in 0..shown {
                    // A light behind the surface casts no shadow ray.
                    if local
                        .as_ref()
                        .is_some_and(|l| l.lighting.lights[j].behind())
                    {
                        continue;
                    }
                    let blocker = record.blockers[order * record.lights() + j];
                    let light = world.lights[j].position;
                    space.segment3(
                        DVec3::from_array(hit.point),
                        DVec3::from_array(light),
                        if blocker.is_some() {
                            Role::Negative
                        } else {
                            Role::Positive
                        },
                        true,
                    );
                }
            }
        }
        scene.add_panel(Panel::Scene(Box::new(space)));
        // Panel PLAN_PANEL (after the image and the space), where the handles are.
        scene.add_panel(Panel::Scene(Box::new(plan_scene(world, aspect))));
        scene
    }

    fn items_hint(&self) -> usize {
        (self.record.input.width * self.record.input.height) as usize
    }
}

/// An image panel of `width` x `height` pixels, pixel (x, y) centred on world (x, y), with the
/// given pixels coloured and the rest empty.
pub(crate) fn image_scene(
    width: u32,
    height: u32,
    pixels: impl Iterator<Item = ([u32; 2], [f64; 3])>,
    title: &str,
) -> Scene {
    let (w, h) = (width as usize, height as usize);
    let mut colours = vec![[0u8; 4]; w * h];
    for ([x, y], color) in pixels {
        if let Some(slot) = colours.get_mut(y as usize * w + x as usize) {
            let [r, g, b] = bytes(color);
            *slot = [r, g, b, 255];
        }
    }
    let mut scene = Scene::new(image_view(w, h)).titled(title);
    scene.push(Shape::Image(Image::new(
        DVec2::ZERO,
        w,
        h,
        Pixels::Colors(colours),
    )));
    let corners = [
        DVec2::new(-0.5, -0.5),
        DVec2::new(w as f64 - 0.5, -0.5),
        DVec2::new(w as f64 - 0.5, h as f64 - 0.5),
        DVec2::new(-0.5, h as f64 - 0.5),
        DVec2::new(-0.5, -0.5),
    ];
    scene.push(Shape::Polyline {
        points: corners.to_vec(),
        role: Role::Grid,
        dashed: false,
    });
    scene
}

/// The view of a `w` x `h` image panel, with room above it for the panel's title (which would
/// otherwise be drawn over the top rows when the panel is wide).
pub(crate) fn image_view(w: usize, h: usize) -> WorldRect {
    let (w, h) = (w as f64, h as f64);
    WorldRect::from_corners(
        DVec2::new(-1.5, -1.5),
        DVec2::new(w + 0.5, h + 0.5 + (0.12 * h).max(2.0)),
    )
}

/// A square around pixel (x, y).
pub(crate) fn pixel_outline(scene: &mut Scene, [x, y]: [u32; 2], role: Role) {
    let (x, y) = (f64::from(x), f64::from(y));
    let points = vec![
        DVec2::new(x - 0.5, y - 0.5),
        DVec2::new(x + 0.5, y - 0.5),
        DVec2::new(x + 0.5, y + 0.5),
        DVec2::new(x - 0.5, y + 0.5),
        DVec2::new(x - 0.5, y - 0.5),
    ];
    scene.push(Shape::Polyline {
        points,
        role,
        dashed: false,
    });
}

/// The image without the steps: every pixel's colour (clamped) and object, row by row from the
/// bottom. The input must be validated ([`CastInput::validated`]).
pub fn image(input: &CastInput) -> (Vec<[f64; 3]>, Vec<Option<usize>>) {
    let record = CastRecord::new(input);
    let count = record.colors.len();
    let mut colors = vec![[0.0; 3]; count];
    let mut hits = vec![None; count];
    for order in 0..count {
        let item = record.pixel_item(order);
        let index = (item.y * input.width + item.x) as usize;
        colors[index] = item.color;
        hits[index] = item.object;
    }
    (colors, hits)
}

/// The CLI's `{"image": [[[r, g, b], ...], ...], "hits": [[index | null, ...], ...]}`, rows
/// from the bottom (`image[y][x]` is pixel (x, y)); null before the last pixel is written.
pub(crate) fn image_output(width: u32, height: u32, pixels: &[CastPixel]) -> Value {
    let (w, h) = (width as usize, height as usize);
    if pixels.len() < w * h {
        return Value::Null;
    }
    let mut image = vec![vec![[0.0; 3]; w]; h];
    let mut hits = vec![vec![None; w]; h];
    for pixel in pixels {
        if let (Some(row), Some(hit_row)) = (
            image.get_mut(pixel.y as usize),
            hits.get_mut(pixel.y as usize),
        ) && (pixel.x as usize) < w
        {
            row[pixel.x as usize] = pixel.color;
            hit_row[pixel.x as usize] = pixel.object;
        }
    }
    serde_json::json!({"image": image, "hits": hits})
}

impl AlgorithmSpec for RayCast {
    type Input = CastInput;
    type Stepper = CastStepper;

    const META: Meta = Meta {
        id: "ray.cast",
        title: "Ray casting",
        section: "10.1",
        chapter: crate::chapters::RAY_TRACING,
    };

    fn example_input() -> CastInput {
        presets()[0].1.clone()
    }

    fn presets() -> Vec<(&'static str, CastInput)> {
        presets()
    }

    fn listing(_input: &CastInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &CastInput) -> Result<CastStepper, InputError> {
        input.validated()?;
        Ok(CastStepper {
            record: Rc::new(CastRecord::new(input)),
            done: 0,
        })
    }

    fn output(input: &CastInput, items: &[CastPixel]) -> Value {
        image_output(input.width, input.height, items)
    }

    fn focus_step(input: &CastInput) -> Option<usize> {
        let pixel = check_pixel("pixel", input.pixel?, input.width, input.height).ok()?;
        input.validated().ok()?;
        // The steps of the pixels before it (a hit adds its shadow rays and the local model),
        // then the step that shows its primary ray.
        let world = &input.scene;
        let (objects, lights) = (world.objects.0.len(), world.lights.len());
        let before: usize = (0..order_of(input, pixel))
            .map(|order| {
                let [x, y] = pixel_of(input, order);
                let direction = world.primary(input.width, input.height, x, y);
                let hit = world.nearest(world.camera.eye, direction).is_some();
                2 + objects + if hit { lights + 1 } else { 0 }
            })
            .sum();
        Some(before + 1)
    }
}

fn presets() -> Vec<(&'static str, CastInput)> {
    let cast = |scene: World, width: u32, height: u32| CastInput {
        scene,
        width,
        height,
        pixel: None,
    };
    vec![
        (
            "a sphere and a box on a floor",
            cast(scenes::spheres_on_a_floor(), 40, 30),
        ),
        (
            "the scene of Fig. 10.4",
            cast(scenes::figure_10_4(), 40, 30),
        ),
        (
            "a glass sphere (cast: no refraction yet)",
            cast(scenes::glass_sphere(), 40, 30),
        ),
        (
            "a 4 x 3 image, every step readable",
            cast(scenes::spheres_on_a_floor(), 4, 3),
        ),
    ]
}
