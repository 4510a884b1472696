//! The listing, the state after each step (a counter over the recorded walk), the narration, and
//! the picture: the pixel magnified with its quadtree, the rays in their colours with their
//! names, the pair being compared; for a scene, the whole image supersampled the same way beside
//! it, and the rays each pixel took as a heat map.

use std::rc::Rc;

use glam::DVec2;
use stepwise_core::{
    Image, InputError, Milestone, Panel, Pixels, Role, Scene, Shape, StepInfo, Table, VarValue,
    WorldRect,
};

use super::{AdaptiveInput, CORNERS, Event, Ray, Record, formula, walk, weights};
use crate::color::num;
use crate::ray::world::{bytes, short_text};
use crate::trace::{Recorder, Snapshot, TraceStepper};

stepwise_core::listing! {
    /// The lines of adaptive supersampling.
    pub enum Line {
        /// The first five rays.
        Start => "trace the rays through the pixel's corners A, B, C, D (from the top left, clockwise) and its centre E",
        /// A corner against the centre.
        Compare => "for each corner X of the region:   X and the centre are alike if no colour channel differs by more than the threshold",
        /// A quarter traced.
        Subdivide => "    if they differ (and the depth allows): trace the quarter between X and the centre, the rays it lacks, and judge it the same way",
        /// Bottom-up.
        Combine => "colour(region) = 1/4 Σ over its corners X of (X + centre)/2, or of colour(X's quarter) where it was subdivided",
        /// The result.
        Return => "return colour(pixel)",
    }
}

/// What is written for good: the rays, and the pixel's colour.
#[derive(Debug, Clone, PartialEq)]
pub enum Written {
    /// A ray traced.
    Ray(Ray),
    /// The pixel's colour.
    Color([f64; 3]),
}

/// The whole image supersampled the same way (a scene's only).
#[derive(Debug, PartialEq)]
pub struct Whole {
    /// Every pixel's colour, rows from the bottom.
    pub colors: Vec<[f64; 3]>,
    /// The rays every pixel took.
    pub rays: Vec<usize>,
}

/// The state after a step.
#[derive(Debug, Clone, PartialEq)]
pub struct AdaptiveState {
    /// The input.
    pub input: Rc<AdaptiveInput>,
    /// The walk.
    pub record: Rc<Record>,
    /// Events done.
    pub events_done: usize,
    /// Whether the colour was returned.
    pub done: bool,
    /// The whole image, for a scene.
    pub whole: Option<Rc<Whole>>,
}

/// World units across the magnified pixel.
const PIXEL_SIDE: f64 = 16.0;

impl AdaptiveState {
    fn events(&self) -> &[Event] {
        &self.record.events[..self.events_done]
    }

    /// Rays traced so far.
    pub fn rays(&self) -> usize {
        self.events()
            .iter()
            .map(|event| match event {
                Event::Start => 5,
                Event::Subdivide { rays, .. } => rays.len(),
                _ => 0,
            })
            .sum()
    }

    /// Regions made so far.
    fn regions(&self) -> usize {
        1 + self
            .events()
            .iter()
            .filter(|e| matches!(e, Event::Subdivide { .. }))
            .count()
    }

    fn combined(&self, region: usize) -> bool {
        self.events()
            .iter()
            .any(|e| matches!(e, Event::Combine { region: r } if *r == region))
    }

    fn world(&self, lattice: [u32; 2]) -> DVec2 {
        let scale = PIXEL_SIDE / f64::from(self.record.lattice);
        DVec2::new(f64::from(lattice[0]), f64::from(lattice[1])) * scale
    }
}

impl Snapshot for AdaptiveState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let text = VarValue::Text;
        let info = info.var("rays", text(self.rays().to_string()));
        match self.events().last() {
            Some(Event::Compare {
                region,
                corner,
                difference,
                alike,
            }) => {
                let r = &self.record.regions[*region];
                let name = |ray: usize| self.record.rays[ray].name.clone();
                info.var("depth", text(r.depth.to_string()))
                    .var(
                        "pair",
                        text(format!("{}{}", name(r.corners[*corner]), name(r.centre))),
                    )
                    .var("difference", text(num(*difference)))
                    .var("alike", text(if *alike { "yes" } else { "no" }.to_owned()))
            }
            _ => info
                .var("depth", text("-".to_owned()))
                .var("pair", text("-".to_owned())),
        }
    }

    fn tables(&self) -> Vec<Table> {
        if !self.done {
            return Vec::new();
        }
        let weights = weights(&self.record);
        let denominator = 8u64 << (2 * self.input.max_depth);
        let rows = self
            .record
            .rays
            .iter()
            .zip(&weights)
            .map(|(ray, weight)| {
                vec![
                    ray.name.clone(),
                    fraction((weight * denominator as f64).round() as u64, denominator),
                    short_text(ray.color),
                ]
            })
            .collect();
        vec![Table {
            title: "each ray's weight in the pixel (Fig. 11.12, right)".to_owned(),
            columns: vec!["ray", "weight", "colour"],
            rows,
            highlight: None,
        }]
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        draw(self)
    }
}

/// `numerator / denominator` in lowest terms.
fn fraction(numerator: u64, denominator: u64) -> String {
    fn gcd(a: u64, b: u64) -> u64 {
        if b == 0 { a } else { gcd(b, a % b) }
    }
    let divisor = gcd(numerator, denominator).max(1);
    if numerator == 0 {
        "0".to_owned()
    } else {
        format!("{}/{}", numerator / divisor, denominator / divisor)
    }
}

fn square(lo: DVec2, side: f64) -> Vec<DVec2> {
    vec![
        lo,
        lo + DVec2::new(side, 0.0),
        lo + DVec2::splat(side),
        lo + DVec2::new(0.0, side),
    ]
}

fn draw(st: &AdaptiveState) -> Scene {
    let record = &st.record;
    let mut scene = Scene::new(WorldRect::from_corners(
        DVec2::splat(-2.0),
        DVec2::splat(PIXEL_SIDE + 2.0),
    ))
    .titled(format!(
        "pixel ({}, {}): {} rays, threshold {}",
        st.input.pixel[0],
        st.input.pixel[1],
        st.rays(),
        num(st.input.threshold)
    ));
    let regions = st.regions();
    let scale = PIXEL_SIDE / f64::from(record.lattice);
    // Regions whose colour is formed, filled with it, the larger first.
    let mut filled: Vec<usize> = (0..regions).filter(|&r| st.combined(r)).collect();
    filled.sort_by_key(|&r| record.regions[r].depth);
    for r in filled {
        let region = &record.regions[r];
        scene.push(Shape::Polygon {
            points: square(st.world(region.lo), f64::from(region.side) * scale),
            role: Role::Rgb(bytes(region.color)),
        });
    }
    let current = match st.events().last() {
        Some(Event::Compare { region, .. } | Event::Combine { region }) => Some(*region),
        Some(Event::Subdivide { child, .. }) => Some(*child),
        _ => None,
    };
    for r in 0..regions {
        let region = &record.regions[r];
        let mut outline = square(st.world(region.lo), f64::from(region.side) * scale);
        outline.push(outline[0]);
        scene.push(Shape::Polyline {
            points: outline,
            role: if Some(r) == current && !st.done {
                Role::Current
            } else {
                Role::Label
            },
            dashed: false,
        });
    }
    if let Some(Event::Compare {
        region,
        corner,
        alike,
        ..
    }) = st.events().last()
    {
        let r = &record.regions[*region];
        let (a, b) = (&record.rays[r.corners[*corner]], &record.rays[r.centre]);
        scene.push(Shape::Segment {
            from: st.world(a.lattice),
            to: st.world(b.lattice),
            role: if *alike {
                Role::Positive
            } else {
                Role::Negative
            },
            dashed: false,
        });
    }
    let swatch = scale.min(2.0) * 0.45;
    for ray in &record.rays[..st.rays()] {
        let at = st.world(ray.lattice);
        scene.push(Shape::Polygon {
            points: square(at - DVec2::splat(swatch / 2.0), swatch),
            role: Role::Rgb(bytes(ray.color)),
        });
        scene.point(at, ray.name.clone(), Role::Label);
    }
    if let Some(whole) = &st.whole {
        panels(&mut scene, st, whole);
    }
    scene
}

/// The image supersampled adaptively, and the rays per pixel, with the pixel marked.
fn panels(scene: &mut Scene, st: &AdaptiveState, whole: &Whole) {
    let [width, height] = st.input.size();
    let (w, h) = (width as usize, height as usize);
    let view = WorldRect::from_corners(DVec2::splat(-1.0), DVec2::new(w as f64, h as f64));
    let mark = |panel: &mut Scene| {
        let [x, y] = st.input.pixel;
        let lo = DVec2::new(x - 0.5, y - 0.5);
        let mut outline = square(lo, 1.0);
        outline.push(lo);
        panel.push(Shape::Polyline {
            points: outline,
            role: Role::Current,
            dashed: false,
        });
    };
    let mut image = Scene::new(view).titled("the image, every pixel sampled adaptively");
    image.push(Shape::Image(Image::new(
        DVec2::ZERO,
        w,
        h,
        Pixels::Colors(
            whole
                .colors
                .iter()
                .map(|c| {
                    let [red, green, blue] = bytes(*c);
                    [red, green, blue, 255]
                })
                .collect(),
        ),
    )));
    mark(&mut image);
    scene.add_panel(Panel::Scene(Box::new(image)));
    let most = whole.rays.iter().copied().max().unwrap_or(5).max(6);
    let mut heat = Scene::new(view).titled(format!("rays per pixel: 5 (faint) to {most} (strong)"));
    heat.push(Shape::Image(Image::new(
        DVec2::ZERO,
        w,
        h,
        Pixels::Shades {
            role: Role::Series(0),
            values: whole
                .rays
                .iter()
                .map(|&n| ((n - 5) as f64 / (most - 5) as f64) as f32)
                .collect(),
        },
    )));
    mark(&mut heat);
    scene.add_panel(Panel::Scene(Box::new(heat)));
}

/// Every pixel of a scene's image through the same walk.
fn whole_image(input: &AdaptiveInput) -> Result<Whole, InputError> {
    let [width, height] = input.size();
    let mut colors = Vec::new();
    let mut rays = Vec::new();
    for y in 0..height {
        for x in 0..width {
            let pixel = AdaptiveInput {
                pixel: [f64::from(x), f64::from(y)],
                ..input.clone()
            };
            let record = walk(&pixel)?;
            colors.push(record.regions.first().map_or([0.0; 3], |r| r.color));
            rays.push(record.rays.len());
        }
    }
    Ok(Whole { colors, rays })
}

/// What the run is about.
fn intro_text(input: &AdaptiveInput) -> String {
    let source = if input.scene.is_some() {
        "rays cast into the scene"
    } else {
        "the rays of the script's example (Fig. 11.12), grey levels that make its pairs alike \
         or not"
    };
    format!(
        "Adaptive supersampling of pixel ({}, {}): {source}. Rays are added only where the ones \
         traced disagree, at most {} subdivision{} deep.",
        input.pixel[0],
        input.pixel[1],
        input.max_depth,
        if input.max_depth == 1 { "" } else { "s" }
    )
}

/// A comparison's narration.
fn compare_text(
    record: &Record,
    input: &AdaptiveInput,
    (region, corner): (usize, usize),
    difference: f64,
    alike: bool,
) -> String {
    let name = |ray: usize| record.rays[ray].name.clone();
    let r = &record.regions[region];
    let (x, c) = (name(r.corners[corner]), name(r.centre));
    let verdict = if alike {
        format!("at most {}: alike", num(input.threshold))
    } else if r.depth < input.max_depth {
        format!(
            "more than {}: they differ, and the quarter between them will be traced",
            num(input.threshold)
        )
    } else {
        format!(
            "more than {}, but the region is {} subdivisions deep already: (X + centre)/2 stays",
            num(input.threshold),
            r.depth
        )
    };
    format!(
        "{x}{c}: the {} corner {x} = {} against the centre {c} = {}; the largest difference is \
         {}, {verdict}.",
        CORNERS[corner],
        short_text(record.rays[r.corners[corner]].color),
        short_text(record.rays[r.centre].color),
        num(difference)
    )
}

/// A subdivision's narration.
fn subdivide_text(
    record: &Record,
    (region, corner): (usize, usize),
    child: usize,
    rays: &[usize],
) -> String {
    let name = |ray: usize| record.rays[ray].name.clone();
    let r = &record.regions[region];
    let names: Vec<String> = rays.iter().map(|&ray| name(ray)).collect();
    let reused = 5 - rays.len();
    format!(
        "The quarter between {} and {} (depth {}): its corners and centre need {} new ray{} \
         {}{}.",
        name(r.corners[corner]),
        name(r.centre),
        record.regions[child].depth,
        rays.len(),
        if rays.len() == 1 { "" } else { "s" },
        names.join(", "),
        if reused > 0 {
            format!("; {reused} it has already")
        } else {
            String::new()
        }
    )
}

/// Records the walk: a step per comparison, subdivision and colour formed.
pub fn run(input: &AdaptiveInput) -> Result<TraceStepper<AdaptiveState>, InputError> {
    let record = Rc::new(walk(input)?);
    let whole = input
        .scene
        .as_ref()
        .map(|_| whole_image(input).map(Rc::new))
        .transpose()?;
    let mut st = AdaptiveState {
        input: Rc::new(input.clone()),
        record: Rc::clone(&record),
        events_done: 0,
        done: false,
        whole,
    };
    let mut rec = Recorder::new(intro_text(input), &st);
    let name = |ray: usize| record.rays[ray].name.clone();
    for (index, event) in record.events.iter().enumerate() {
        st.events_done = index + 1;
        match event {
            Event::Start => {
                let rays: Vec<Written> =
                    record.rays[..5].iter().cloned().map(Written::Ray).collect();
                rec.write(
                    Line::Start,
                    Milestone::Write,
                    "Five rays: A, B, C, D through the pixel's corners from the top left \
                     clockwise, E through its centre."
                        .to_owned(),
                    &st,
                    rays,
                );
            }
            Event::Compare {
                region,
                corner,
                difference,
                alike,
            } => rec.line(
                Line::Compare,
                compare_text(&record, input, (*region, *corner), *difference, *alike),
                &st,
            ),
            Event::Subdivide {
                region,
                corner,
                child,
                rays,
            } => rec.write(
                Line::Subdivide,
                Milestone::Write,
                subdivide_text(&record, (*region, *corner), *child, rays),
                &st,
                rays.iter()
                    .map(|&ray| Written::Ray(record.rays[ray].clone()))
                    .collect(),
            ),
            Event::Combine { region } => {
                let r = &record.regions[*region];
                rec.line(
                    Line::Combine,
                    format!(
                        "{} = {}: the region centred on {} (depth {}).",
                        formula(&record, *region),
                        short_text(r.color),
                        name(r.centre),
                        r.depth
                    ),
                    &st,
                );
            }
        }
    }
    st.done = true;
    let color = record.regions.first().map_or([0.0; 3], |r| r.color);
    rec.write(
        Line::Return,
        Milestone::Write,
        format!(
            "The pixel's colour {} from {} rays, against 5 without subdivision: {}.",
            short_text(color),
            record.rays.len(),
            formula(&record, 0)
        ),
        &st,
        vec![Written::Color(color)],
    );
    Ok(rec.finish())
}
