//! Adaptive supersampling (script 11.3.4, Fig. 11.12): rays through a pixel's four corners and its
//! centre; each corner compared with the centre; where they differ by more than a threshold, the
//! quarter of the region between the two is traced again (its corners and centre, rays already
//! traced reused) and judged the same way, down to a largest depth. The colour is then formed
//! bottom-up: each region is the mean over its four corners of `(corner + centre) / 2`, or, for a
//! corner whose quarter was subdivided, of that quarter's colour.
//!
//! Rays are named as they are traced, A to D the pixel's corners from the top left clockwise and
//! E its centre, then the new rays of each subdivision from the top down and left to right,
//! skipping I and O as the script does. Two rays differ when one of their colour channels differs
//! by more than the threshold.
//!
//! ```
//! use stepwise_algorithms::aa::adaptive::{AdaptiveInput, walk};
//!
//! let record = walk(&AdaptiveInput::script()).expect("the script's example");
//! let names: Vec<&str> = record.rays.iter().map(|ray| ray.name.as_str()).collect();
//! assert_eq!(names.concat(), "ABCDEFGHJKLMNPQR");
//! ```

mod run;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Choice, Editor, Field, Number};
use stepwise_core::{AlgorithmSpec, Edit, InputError, Listing, Meta};

use crate::ray::cast::{check_pixel, check_size};
use crate::ray::world::{World, edit_world, scenes};
use crate::trace::TraceStepper;
pub use run::{AdaptiveState, Line, Whole, Written, run};

/// The registry entry.
pub struct Adaptive;

/// The deepest subdivision allowed.
pub const MAX_DEPTH: u32 = 3;

/// The largest image side (every pixel is supersampled for the heat map).
pub const MAX_SIDE: u32 = 16;

/// The only named preset of the CLI's `"preset"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Preset {
    /// The walk of Fig. 11.12.
    Script,
}

impl Choice for Preset {
    const OPTIONS: &'static [(Self, &'static str)] = &[(Self::Script, "the walk of Fig. 11.12")];
}

/// What is sampled, which pixel, and how finely.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AdaptiveInput {
    /// A scene to ray cast (as `ray.cast`'s), or absent with `preset`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scene: Option<World>,
    /// `"script"`: the rays A to R of Fig. 11.12 instead of a scene.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset: Option<Preset>,
    /// The image's pixels across (a scene's image; default 16).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub width: Option<u32>,
    /// The image's pixels up (default 12).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height: Option<u32>,
    /// The pixel supersampled, `[x, y]` from the bottom left (the script's preset has only
    /// pixel `[0, 0]`).
    pub pixel: [f64; 2],
    /// Two rays differ when a colour channel differs by more than this.
    pub threshold: f64,
    /// How many times a region may be subdivided, 0 to [`MAX_DEPTH`].
    pub max_depth: u32,
}

const DEFAULT_SIZE: [u32; 2] = [16, 12];

impl AdaptiveInput {
    /// The script's example: its rays, threshold 0.5, depth 3.
    pub fn script() -> Self {
        Self {
            scene: None,
            preset: Some(Preset::Script),
            width: None,
            height: None,
            pixel: [0.0, 0.0],
            threshold: 0.5,
            max_depth: 3,
        }
    }

    /// The image's size: 1 x 1 for the script's rays.
    pub fn size(&self) -> [u32; 2] {
        if self.scene.is_none() {
            return [1, 1];
        }
        [
            self.width.unwrap_or(DEFAULT_SIZE[0]),
            self.height.unwrap_or(DEFAULT_SIZE[1]),
        ]
    }

    /// Checks that exactly one of `scene` and `preset` is given, the scene, the size (1 ..=
    /// [`MAX_SIDE`]), the pixel, the threshold (0 ..= 1) and the depth.
    pub fn validated(&self) -> Result<(), InputError> {
        match (&self.scene, self.preset) {
            (Some(_), Some(_)) => {
                return Err(InputError::field(
                    "preset",
                    "give a scene or the preset \"script\", not both",
                ));
            }
            (None, None) => {
                return Err(InputError::field(
                    "scene",
                    "give a scene to ray cast, or \"preset\": \"script\"",
                ));
            }
            (Some(world), None) => world.validated()?,
            (None, Some(_)) => {}
        }
        let [width, height] = self.size();
        check_size(width, height, MAX_SIDE)?;
        check_pixel("pixel", self.pixel, width, height)?;
        if !self.threshold.is_finite() || !(0.0..=1.0).contains(&self.threshold) {
            return Err(InputError::field(
                "threshold",
                format!("{} is not a colour difference from 0 to 1", self.threshold),
            ));
        }
        if self.max_depth > MAX_DEPTH {
            return Err(InputError::field(
                "max_depth",
                format!(
                    "{} subdivisions: max_depth must be from 0 to {MAX_DEPTH}",
                    self.max_depth
                ),
            ));
        }
        Ok(())
    }
}

impl Edit for AdaptiveInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.option(
            &Field::new("preset", "the script's rays"),
            &mut self.preset,
            || Preset::Script,
            <dyn Editor>::choose,
        );
        // A link marks an option present by the option's key; the scene has no value of its
        // own, so it is present when the link carries its camera's eye (its first field).
        e.option(
            &Field::new("scene", "a scene to ray cast").key("eye"),
            &mut self.scene,
            scenes::spheres_on_a_floor,
            |e, _, world| edit_world(e, world, None),
        );
        let side = Number::range(1.0, f64::from(MAX_SIDE)).snap(1.0);
        e.option(
            &Field::new("width", "image width").key("w"),
            &mut self.width,
            || DEFAULT_SIZE[0],
            |e, field, width| e.size(field, width, &side),
        );
        e.option(
            &Field::new("height", "image height").key("h"),
            &mut self.height,
            || DEFAULT_SIZE[1],
            |e, field, height| e.size(field, height, &side),
        );
        e.reals(
            &Field::new("pixel", "pixel").key("px"),
            &mut self.pixel,
            &Number::range(0.0, f64::from(MAX_SIDE - 1))
                .snap(1.0)
                .decimals(0),
        );
        e.real(
            &Field::new("threshold", "threshold"),
            &mut self.threshold,
            &Number {
                decimals: 2,
                slider: true,
                ..Number::range(0.0, 1.0)
            },
        );
        e.size(
            &Field::new("max_depth", "deepest subdivision"),
            &mut self.max_depth,
            &Number::range(0.0, f64::from(MAX_DEPTH)),
        );
    }
}

/// The script's rays: where they are in the pixel (x to the right, y up, the pixel [0, 1]²) and
/// the grey level this preset gives them. The script names only which rays are alike; at
/// threshold 0.5 these levels make exactly its pairs alike (AE, DE, FG, BG, HG, JK, GK, LK, EK,
/// EM, HM, NM, MQ, PQ, CQ, RQ) and the others differ (BE, CE, GE, CM).
pub const SCRIPT_RAYS: [(&str, [f64; 2], f64); 16] = [
    ("A", [0.0, 1.0], 0.2),
    ("B", [1.0, 1.0], 0.7),
    ("C", [1.0, 0.0], 1.0),
    ("D", [0.0, 0.0], 0.2),
    ("E", [0.5, 0.5], 0.0),
    ("F", [0.5, 1.0], 0.5),
    ("G", [0.75, 0.75], 0.6),
    ("H", [1.0, 0.5], 0.5),
    ("J", [0.5, 0.75], 0.3),
    ("K", [0.625, 0.625], 0.3),
    ("L", [0.75, 0.5], 0.3),
    ("M", [0.75, 0.25], 0.45),
    ("N", [0.5, 0.0], 0.3),
    ("P", [1.0, 0.25], 0.8),
    ("Q", [0.875, 0.125], 0.7),
    ("R", [0.75, 0.0], 0.6),
];

/// The grey level of the script's preset at `at` in the pixel: a ray of the script its own level,
/// elsewhere the levels weighted by the inverse squared distance (for thresholds and depths that
/// ask for other rays).
pub fn script_level(at: [f64; 2]) -> f64 {
    let mut weighted = 0.0;
    let mut total = 0.0;
    for (_, position, level) in SCRIPT_RAYS {
        let d2 = (at[0] - position[0]).powi(2) + (at[1] - position[1]).powi(2);
        if d2 < 1e-18 {
            return level;
        }
        weighted += level / d2;
        total += 1.0 / d2;
    }
    weighted / total
}

/// The colour of the ray through image point `at` (pixel (x, y) spans x ± 1/2, y ± 1/2).
pub fn ray_color(input: &AdaptiveInput, at: [f64; 2]) -> [f64; 3] {
    let Some(world) = &input.scene else {
        let [px, py] = input.pixel;
        return [script_level([at[0] - px + 0.5, at[1] - py + 0.5]); 3];
    };
    super::color_at(world, input.size(), at)
}

/// A traced ray.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Ray {
    /// Its name, in the order traced.
    pub name: String,
    /// Where it passes, in image coordinates.
    pub at: [f64; 2],
    /// Its colour.
    pub color: [f64; 3],
    /// Its place on the finest lattice of the pixel, `(0, 0)` the bottom left corner.
    #[serde(skip)]
    pub lattice: [u32; 2],
}

/// The corners of a region, in the order they are compared: top left, top right, bottom right,
/// bottom left.
pub const CORNERS: [&str; 4] = ["top left", "top right", "bottom right", "bottom left"];

/// A square of the quadtree.
#[derive(Debug, Clone, PartialEq)]
pub struct Region {
    /// Its bottom left corner on the lattice.
    pub lo: [u32; 2],
    /// Its side on the lattice.
    pub side: u32,
    /// 0 for the pixel.
    pub depth: u32,
    /// The rays at its corners (in [`CORNERS`] order) and centre.
    pub corners: [usize; 4],
    /// The ray at its centre.
    pub centre: usize,
    /// Per corner: whether it is alike the centre.
    pub alike: [bool; 4],
    /// Per corner: the quarter subdivided between it and the centre.
    pub children: [Option<usize>; 4],
    /// Its colour, formed bottom-up.
    pub color: [f64; 3],
}

/// One step of the walk.
#[derive(Debug, Clone, PartialEq)]
pub enum Event {
    /// The pixel's corners and centre are traced.
    Start,
    /// Corner `corner` of region `region` is compared with its centre.
    Compare {
        /// The region.
        region: usize,
        /// 0 to 3, in [`CORNERS`] order.
        corner: usize,
        /// The largest channel difference.
        difference: f64,
        /// Whether that is at most the threshold.
        alike: bool,
    },
    /// The quarter between corner `corner` of `region` and its centre becomes region `child`;
    /// `rays` are traced for it.
    Subdivide {
        /// The region subdivided.
        region: usize,
        /// Its corner.
        corner: usize,
        /// The new region.
        child: usize,
        /// The rays traced for it.
        rays: Vec<usize>,
    },
    /// Region `region`'s colour is formed from its corners and quarters.
    Combine {
        /// The region.
        region: usize,
    },
}

/// The whole walk.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    /// The rays, in the order traced.
    pub rays: Vec<Ray>,
    /// The regions, the pixel first.
    pub regions: Vec<Region>,
    /// The steps.
    pub events: Vec<Event>,
    /// The lattice's side: `2^(max_depth + 1)`.
    pub lattice: u32,
}

/// The `index`-th ray's name: A to Z without I and O, then AA, AB, ...
pub fn ray_name(index: usize) -> String {
    const LETTERS: &[u8] = b"ABCDEFGHJKLMNPQRSTUVWXYZ";
    let n = LETTERS.len();
    if index < n {
        char::from(LETTERS[index]).to_string()
    } else {
        let rest = index - n;
        format!(
            "{}{}",
            char::from(LETTERS[(rest / n) % n]),
            char::from(LETTERS[rest % n])
        )
    }
}

struct Walker<'a> {
    input: &'a AdaptiveInput,
    record: Record,
    /// Ray index per lattice point, row by row from the bottom.
    traced: Vec<Option<usize>>,
}

impl Walker<'_> {
    fn image_point(&self, lattice: [u32; 2]) -> [f64; 2] {
        let side = f64::from(self.record.lattice);
        [
            self.input.pixel[0] - 0.5 + f64::from(lattice[0]) / side,
            self.input.pixel[1] - 0.5 + f64::from(lattice[1]) / side,
        ]
    }

    /// The ray at `lattice`, traced now if it was not yet; whether it is new.
    fn ray(&mut self, lattice: [u32; 2]) -> (usize, bool) {
        let slot = (lattice[1] * (self.record.lattice + 1) + lattice[0]) as usize;
        if let Some(index) = self.traced[slot] {
            return (index, false);
        }
        let at = self.image_point(lattice);
        let index = self.record.rays.len();
        self.record.rays.push(Ray {
            name: ray_name(index),
            at,
            color: ray_color(self.input, at),
            lattice,
        });
        self.traced[slot] = Some(index);
        (index, true)
    }

    /// A region's corners (in [`CORNERS`] order) and centre on the lattice.
    fn points(lo: [u32; 2], side: u32) -> ([[u32; 2]; 4], [u32; 2]) {
        let [x, y] = lo;
        (
            [[x, y + side], [x + side, y + side], [x + side, y], [x, y]],
            [x + side / 2, y + side / 2],
        )
    }

    /// A new region's rays: those not yet traced, from the top down and left to right (the
    /// pixel's own: its corners, then its centre).
    fn region(&mut self, lo: [u32; 2], side: u32, depth: u32) -> (usize, Vec<usize>) {
        let (corner_points, centre_point) = Self::points(lo, side);
        let mut order: Vec<[u32; 2]> = corner_points.to_vec();
        order.push(centre_point);
        if depth > 0 {
            order.sort_by_key(|p| (std::cmp::Reverse(p[1]), p[0]));
        }
        let mut new = Vec::new();
        let mut ids = [0; 5];
        for point in &order {
            let (index, fresh) = self.ray(*point);
            if fresh {
                new.push(index);
            }
            let slot = corner_points.iter().position(|c| c == point).unwrap_or(4);
            ids[slot] = index;
        }
        let region = self.record.regions.len();
        self.record.regions.push(Region {
            lo,
            side,
            depth,
            corners: [ids[0], ids[1], ids[2], ids[3]],
            centre: ids[4],
            alike: [true; 4],
            children: [None; 4],
            color: [0.0; 3],
        });
        (region, new)
    }

    /// Compares a region's corners with its centre, subdivides where they differ, and forms its
    /// colour.
    fn judge(&mut self, region: usize) {
        let (corners, centre) = {
            let r = &self.record.regions[region];
            (r.corners, r.centre)
        };
        for (corner, ray) in corners.iter().enumerate() {
            let (a, b) = (self.record.rays[*ray].color, self.record.rays[centre].color);
            let difference = (0..3).map(|c| (a[c] - b[c]).abs()).fold(0.0, f64::max);
            let alike = difference <= self.input.threshold;
            self.record.regions[region].alike[corner] = alike;
            self.record.events.push(Event::Compare {
                region,
                corner,
                difference,
                alike,
            });
        }
        let Region {
            lo,
            side,
            depth,
            alike,
            ..
        } = self.record.regions[region].clone();
        if depth < self.input.max_depth {
            for (corner, alike) in alike.into_iter().enumerate() {
                if alike {
                    continue;
                }
                let half = side / 2;
                let quarter_lo = match corner {
                    0 => [lo[0], lo[1] + half],
                    1 => [lo[0] + half, lo[1] + half],
                    2 => [lo[0] + half, lo[1]],
                    _ => lo,
                };
                let (child, rays) = self.region(quarter_lo, half, depth + 1);
                self.record.regions[region].children[corner] = Some(child);
                self.record.events.push(Event::Subdivide {
                    region,
                    corner,
                    child,
                    rays,
                });
                self.judge(child);
            }
        }
        let r = &self.record.regions[region];
        let mut color = [0.0; 3];
        for (corner, child) in r.children.iter().enumerate() {
            let part = if let Some(child) = child {
                self.record.regions[*child].color
            } else {
                let (a, b) = (
                    self.record.rays[r.corners[corner]].color,
                    self.record.rays[r.centre].color,
                );
                [0, 1, 2].map(|c| f64::midpoint(a[c], b[c]))
            };
            for (sum, value) in color.iter_mut().zip(part) {
                *sum += value / 4.0;
            }
        }
        self.record.regions[region].color = color;
        self.record.events.push(Event::Combine { region });
    }
}

/// Runs the walk on a validated input.
pub fn walk(input: &AdaptiveInput) -> Result<Record, InputError> {
    input.validated()?;
    let lattice = 1 << (input.max_depth + 1);
    let mut walker = Walker {
        input,
        record: Record {
            rays: Vec::new(),
            regions: Vec::new(),
            events: vec![Event::Start],
            lattice,
        },
        traced: vec![None; ((lattice + 1) * (lattice + 1)) as usize],
    };
    let (pixel, _) = walker.region([0, 0], lattice, 0);
    walker.judge(pixel);
    Ok(walker.record)
}

/// The colour formula of a region as the script writes it: `(X+Y)/2` for each corner alike its
/// centre (or not subdivided), then `1/4 [...]` for each quarter; brackets ( [ { by depth.
pub fn formula(record: &Record, region: usize) -> String {
    let r = &record.regions[region];
    let name = |ray: usize| record.rays[ray].name.as_str();
    let mut terms: Vec<String> = (0..4)
        .filter(|&corner| r.children[corner].is_none())
        .map(|corner| format!("({}+{})/2", name(r.corners[corner]), name(r.centre)))
        .collect();
    terms.extend(
        (0..4)
            .filter_map(|corner| r.children[corner])
            .map(|child| formula(record, child)),
    );
    let (open, close) = [("(", ")"), ("[", "]"), ("{", "}")][r.depth as usize % 3];
    format!("1/4 {open}{}{close}", terms.join(" + "))
}

/// Each ray's weight in the pixel's colour (they sum to 1), by ray.
pub fn weights(record: &Record) -> Vec<f64> {
    fn add(record: &Record, region: usize, share: f64, weights: &mut [f64]) {
        let r = &record.regions[region];
        for (corner, child) in r.children.iter().enumerate() {
            if let Some(child) = child {
                add(record, *child, share / 4.0, weights);
            } else {
                weights[r.corners[corner]] += share / 8.0;
                weights[r.centre] += share / 8.0;
            }
        }
    }
    let mut weights = vec![0.0; record.rays.len()];
    if !record.regions.is_empty() {
        add(record, 0, 1.0, &mut weights);
    }
    weights
}

impl AlgorithmSpec for Adaptive {
    type Input = AdaptiveInput;
    type Stepper = TraceStepper<AdaptiveState>;

    const META: Meta = Meta {
        id: "aa.adaptive",
        title: "Adaptive supersampling",
        section: "11.3.4",
        chapter: crate::chapters::ANTIALIASING,
    };

    fn example_input() -> AdaptiveInput {
        AdaptiveInput::script()
    }

    fn presets() -> Vec<(&'static str, AdaptiveInput)> {
        vec![
            (
                "the script's walk, rays A to R (Fig. 11.12)",
                AdaptiveInput::script(),
            ),
            ("a sphere's edge against the floor", presets::sphere_edge()),
        ]
    }

    fn listing(_input: &AdaptiveInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &AdaptiveInput) -> Result<Self::Stepper, InputError> {
        run(input)
    }

    fn output(_input: &AdaptiveInput, items: &[Written]) -> Value {
        let rays: Vec<&Ray> = items
            .iter()
            .filter_map(|item| match item {
                Written::Ray(ray) => Some(ray),
                Written::Color(_) => None,
            })
            .collect();
        let color = items.iter().find_map(|item| match item {
            Written::Color(color) => Some(*color),
            Written::Ray(_) => None,
        });
        json!({ "rays": rays, "color": color })
    }
}

/// The presets' inputs.
pub mod presets {
    use super::AdaptiveInput;
    use crate::ray::world::scenes;

    /// A pixel on the red sphere's outline in the scene of `ray.cast`.
    pub fn sphere_edge() -> AdaptiveInput {
        AdaptiveInput {
            scene: Some(scenes::spheres_on_a_floor()),
            preset: None,
            width: Some(16),
            height: Some(12),
            pixel: [5.0, 7.0],
            threshold: 0.1,
            max_depth: 3,
        }
    }
}
