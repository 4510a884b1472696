//! Supersampling (script 11.3.3, Fig. 11.11): every pixel takes the mean of five rays, through
//! its four corners and its centre, instead of one ray through its centre. A corner ray is
//! shared by the (up to) four pixels around it, so a `w` x `h` image costs `(w + 1)(h + 1)`
//! corner rays and `w h` centre rays: about twice the rays of one per pixel, not five times.
//!
//! ```
//! use stepwise_algorithms::aa::supersample::{SupersampleInput, supersampled};
//!
//! let image = supersampled(&SupersampleInput::example());
//! assert_eq!(image.colors.len(), 16 * 12);
//! assert_eq!(image.corner_rays, 17 * 13);
//! ```

use std::rc::Rc;

use glam::DVec2;
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field, Number};
use stepwise_core::{
    AlgorithmSpec, Edit, Image, InputError, Listing, Meta, Milestone, Panel, Pixels, Role, Scene,
    Shape, StepInfo, VarValue, WorldRect,
};

use super::color_at;
use crate::ray::cast::check_size;
use crate::ray::world::{World, bytes, edit_world, scenes, short_text};
use crate::trace::{Recorder, Snapshot, TraceStepper};

/// The registry entry.
pub struct Supersample;

/// The largest image side.
pub const MAX_SIDE: u32 = 48;

/// A scene and the image to sample it into.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SupersampleInput {
    /// The scene, as `ray.cast` takes it.
    pub scene: World,
    /// Pixels across.
    pub width: u32,
    /// Pixels up.
    pub height: u32,
}

impl SupersampleInput {
    /// The scene of `ray.cast` at 16 x 12 pixels.
    pub fn example() -> Self {
        Self {
            scene: scenes::spheres_on_a_floor(),
            width: 16,
            height: 12,
        }
    }

    /// Checks the scene and the size (1 ..= [`MAX_SIDE`]).
    pub fn validated(&self) -> Result<(), InputError> {
        check_size(self.width, self.height, MAX_SIDE)?;
        self.scene.validated()
    }
}

impl Edit for SupersampleInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        let side = Number::range(1.0, f64::from(MAX_SIDE)).snap(1.0);
        e.size(
            &Field::new("width", "width").key("w"),
            &mut self.width,
            &side,
        );
        e.size(
            &Field::new("height", "height").key("h"),
            &mut self.height,
            &side,
        );
        edit_world(e, &mut self.scene, None);
    }
}

/// The image sampled both ways.
#[derive(Debug, Clone, PartialEq)]
pub struct Supersampled {
    /// Each pixel's mean of its five rays, rows from the bottom.
    pub colors: Vec<[f64; 3]>,
    /// Each pixel's centre ray alone (one ray per pixel), rows from the bottom.
    pub centres: Vec<[f64; 3]>,
    /// The corner rays, `(width + 1) x (height + 1)`, rows from the bottom.
    pub corners: Vec<[f64; 3]>,
    /// How many corner rays were cast.
    pub corner_rays: usize,
}

/// Casts every corner and centre ray of a validated input.
pub fn supersampled(input: &SupersampleInput) -> Supersampled {
    let size = [input.width, input.height];
    let (w, h) = (input.width as usize, input.height as usize);
    let mut corners = Vec::with_capacity((w + 1) * (h + 1));
    for j in 0..=h {
        for i in 0..=w {
            corners.push(color_at(
                &input.scene,
                size,
                [i as f64 - 0.5, j as f64 - 0.5],
            ));
        }
    }
    let mut centres = Vec::with_capacity(w * h);
    let mut colors = Vec::with_capacity(w * h);
    for y in 0..h {
        for x in 0..w {
            let centre = color_at(&input.scene, size, [x as f64, y as f64]);
            let around = [
                corners[(y + 1) * (w + 1) + x],
                corners[(y + 1) * (w + 1) + x + 1],
                corners[y * (w + 1) + x + 1],
                corners[y * (w + 1) + x],
            ];
            let mut mean = centre;
            for corner in around {
                for c in 0..3 {
                    mean[c] += corner[c];
                }
            }
            colors.push(mean.map(|c| c / 5.0));
            centres.push(centre);
        }
    }
    let corner_rays = corners.len();
    Supersampled {
        colors,
        centres,
        corners,
        corner_rays,
    }
}

stepwise_core::listing! {
    /// The lines of supersampling.
    pub enum Line {
        /// The corner rays.
        Start => "corner rays:   one through every pixel corner, (w + 1)(h + 1) in all, each shared by the pixels around it",
        /// A pixel's rays.
        Rays => "for each pixel:   its corner rays A, B, C, D (from the top left, clockwise) and a ray E through its centre",
        /// Its colour.
        Mean => "    colour = (A + B + C + D + E) / 5",
        /// The result.
        Return => "return the image",
    }
}

/// What is written for good: a pixel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Written {
    /// Pixel `(x, y)` and its colour.
    Pixel(u32, u32, [f64; 3]),
}

/// The state after a step.
#[derive(Debug, Clone, PartialEq)]
pub struct SupersampleState {
    /// The input.
    pub input: Rc<SupersampleInput>,
    /// Everything cast.
    pub image: Rc<Supersampled>,
    /// Pixels finished (in reading order: rows from the top, left to right).
    pub finished: usize,
    /// Whether the current pixel's rays are shown before its colour.
    pub tracing: bool,
    /// Whether the image was returned.
    pub done: bool,
}

impl SupersampleState {
    /// Pixel `(x, y)` of reading-order position `order`.
    fn pixel(&self, order: usize) -> (usize, usize) {
        let w = self.input.width as usize;
        let h = self.input.height as usize;
        (order % w, h - 1 - order / w)
    }

    /// The pixel being worked on.
    fn current(&self) -> Option<(usize, usize)> {
        if self.done {
            return None;
        }
        match (self.tracing, self.finished.checked_sub(1)) {
            (true, _) => Some(self.pixel(self.finished)),
            (false, Some(last)) => Some(self.pixel(last)),
            (false, None) => None,
        }
    }

    /// The five rays of pixel `(x, y)`: A, B, C, D, E.
    fn rays(&self, x: usize, y: usize) -> [[f64; 3]; 5] {
        let w = self.input.width as usize;
        let c = &self.image.corners;
        [
            c[(y + 1) * (w + 1) + x],
            c[(y + 1) * (w + 1) + x + 1],
            c[y * (w + 1) + x + 1],
            c[y * (w + 1) + x],
            self.image.centres[y * w + x],
        ]
    }
}

impl Snapshot for SupersampleState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let info = info.var("pixels", VarValue::Text(self.finished.to_string()));
        match self.current() {
            Some((x, y)) => info.var("pixel", VarValue::Text(format!("({x}, {y})"))),
            None => info.var("pixel", VarValue::Text("-".to_owned())),
        }
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        draw(self)
    }
}

fn image_of(colors: impl Iterator<Item = Option<[f64; 3]>>, w: usize, h: usize) -> Image {
    Image::new(
        DVec2::ZERO,
        w,
        h,
        Pixels::Colors(
            colors
                .map(|color| {
                    color.map_or([0; 4], |c| {
                        let [red, green, blue] = bytes(c);
                        [red, green, blue, 255]
                    })
                })
                .collect(),
        ),
    )
}

fn draw(st: &SupersampleState) -> Scene {
    let (w, h) = (st.input.width as usize, st.input.height as usize);
    let view = WorldRect::from_corners(DVec2::splat(-1.0), DVec2::new(w as f64, h as f64));
    let mut scene = Scene::new(view).titled(format!(
        "five rays per pixel: {} of {} pixels",
        st.finished,
        w * h
    ));
    scene.push(Shape::Grid {
        min: [0, 0],
        max: [w as i64 - 1, h as i64 - 1],
    });
    let done: Vec<bool> = {
        let mut done = vec![false; w * h];
        for order in 0..st.finished {
            let (x, y) = st.pixel(order);
            done[y * w + x] = true;
        }
        done
    };
    scene.push(Shape::Image(image_of(
        st.image
            .colors
            .iter()
            .zip(&done)
            .map(|(c, d)| d.then_some(*c)),
        w,
        h,
    )));
    if let Some((x, y)) = st.current() {
        let centre = DVec2::new(x as f64, y as f64);
        let corners = [
            DVec2::new(-0.5, 0.5),
            DVec2::new(0.5, 0.5),
            DVec2::new(0.5, -0.5),
            DVec2::new(-0.5, -0.5),
        ];
        let mut outline: Vec<DVec2> = corners.iter().map(|c| centre + *c).collect();
        outline.push(outline[0]);
        scene.push(Shape::Polyline {
            points: outline,
            role: Role::Current,
            dashed: false,
        });
        for (name, offset) in ["A", "B", "C", "D"].iter().zip(corners) {
            scene.point(centre + offset, *name, Role::Current);
        }
        scene.point(centre, "E", Role::Current);
    }
    let mut single = Scene::new(view).titled("one ray per pixel (its centre), for comparison");
    single.push(Shape::Image(image_of(
        st.image.centres.iter().map(|c| Some(*c)),
        w,
        h,
    )));
    scene.add_panel(Panel::Scene(Box::new(single)));
    scene
}

/// Records the run: the corner rays, then two steps per pixel.
pub fn run(input: &SupersampleInput) -> TraceStepper<SupersampleState> {
    let image = Rc::new(supersampled(input));
    let mut st = SupersampleState {
        input: Rc::new(input.clone()),
        image: Rc::clone(&image),
        finished: 0,
        tracing: false,
        done: false,
    };
    let (w, h) = (input.width as usize, input.height as usize);
    let mut rec = Recorder::new(
        format!(
            "Supersampling a {w} x {h} image: five rays per pixel, averaged, instead of one \
             through its centre; edges come out as mixed colours rather than stairs."
        ),
        &st,
    );
    rec.line(
        Line::Start,
        format!(
            "{} corner rays, one per pixel corner; with the {} centre rays that is {} rays, \
             against {} for five per pixel without sharing.",
            image.corner_rays,
            w * h,
            image.corner_rays + w * h,
            5 * w * h
        ),
        &st,
    );
    for order in 0..w * h {
        st.tracing = true;
        let (x, y) = st.pixel(order);
        let rays = st.rays(x, y);
        let names = ["A", "B", "C", "D", "E"];
        let listed: Vec<String> = names
            .iter()
            .zip(rays)
            .map(|(name, color)| format!("{name} = {}", short_text(color)))
            .collect();
        rec.line(
            Line::Rays,
            format!("Pixel ({x}, {y}): {}.", listed.join(", ")),
            &st,
        );
        st.tracing = false;
        st.finished = order + 1;
        let color = image.colors[y * w + x];
        let centre = image.centres[y * w + x];
        let differs = (0..3).any(|c| (color[c] - centre[c]).abs() > 1.0 / 255.0);
        rec.write(
            Line::Mean,
            Milestone::Write,
            format!(
                "Pixel ({x}, {y}) = {}{}.",
                short_text(color),
                if differs {
                    format!(
                        ", where its centre ray alone gives {}: the pixel straddles an edge \
                         or a shading change",
                        short_text(centre)
                    )
                } else {
                    String::new()
                }
            ),
            &st,
            vec![Written::Pixel(x as u32, y as u32, color)],
        );
    }
    st.done = true;
    rec.line(
        Line::Return,
        format!(
            "The image: {} rays in all, about {:.1} per pixel.",
            image.corner_rays + w * h,
            (image.corner_rays + w * h) as f64 / (w * h) as f64
        ),
        &st,
    );
    rec.finish()
}

impl AlgorithmSpec for Supersample {
    type Input = SupersampleInput;
    type Stepper = TraceStepper<SupersampleState>;

    const META: Meta = Meta {
        id: "aa.supersample",
        title: "Supersampling",
        section: "11.3.3",
        chapter: crate::chapters::ANTIALIASING,
    };

    fn example_input() -> SupersampleInput {
        SupersampleInput::example()
    }

    fn presets() -> Vec<(&'static str, SupersampleInput)> {
        vec![(
            "the spheres of ray casting, 16 x 12",
            SupersampleInput::example(),
        )]
    }

    fn listing(_input: &SupersampleInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &SupersampleInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(input: &SupersampleInput, items: &[Written]) -> Value {
        let (w, h) = (input.width as usize, input.height as usize);
        if items.len() < w * h {
            return Value::Null;
        }
        let mut image = vec![vec![[0.0; 3]; w]; h];
        for Written::Pixel(x, y, color) in items {
            if let Some(row) = image.get_mut(*y as usize)
                && let Some(pixel) = row.get_mut(*x as usize)
            {
                *pixel = *color;
            }
        }
        json!({ "image": image })
    }
}
