//! Recursive ray tracing (10.3-10.3.4) for one pixel: the ray tree of Fig. 10.5 built with the
//! stack of 10.3.3, each push and pop a step, the local model of (10.2) at every hit with its
//! shadow rays, and the bottom-up sum I = local + k_t I_t + k_s I_r as each ray is popped.
//!
//! Rays are named as in the script: the eye ray V, transmitted rays T_k, reflected rays R_k and
//! shadow rays S_k, numbered per kind in the order they are spawned (a hit spawns its T and R
//! together, before its shadow rays). The transmitted subtree is walked first and drawn on the
//! left, as in 10.3.1.
//!
//! Solids (spheres, boxes) refract a transmitted ray by Snell's law with the object's η (from
//! 1 into η entering, η into 1 leaving: the space between objects is air, so solids must not
//! overlap); total internal reflection spawns no T, and k_t's share of the light is then lost,
//! as (10.2) has no term for it. Sheets (planes, triangles) let T pass straight on.
//!
//! The adaptive cut-off of 10.3.4 estimates a child's contribution as its weight W (the product
//! of the k_t and k_s along its path) over the distance travelled from the eye to its hit (to its
//! start for a ray that leaves the scene); below the threshold the child is dropped with the
//! rays it would spawn. The script also weights the local model's intensity at the hit; that
//! would drop rays into glass and mirrors (small k_d), whose worth is in what they bring back.

use serde::{Deserialize, Serialize};
use serde_json::Value;
use stepwise_core::edit::{Editor, Field, Number};
use stepwise_core::{AlgorithmSpec, Edit, InputError, Listing, Meta};

use super::cast::{ON_IMAGE, PIXEL, check_pixel, check_size};
use super::geometry::Hit;
use super::world::{World, clamped, edit_world, scenes};
use crate::light::model::reflect;
use crate::light::refraction::refract;
use crate::transform::vector::{add, normalized, scale};

pub use super::tree_steps::{TraceStepper, stepper};

/// The registry entry.
pub struct RayTrace;

/// The deepest tree accepted: a tree of depth 5 has up to 63 rays besides its shadow rays.
pub const MAX_DEPTH: u32 = 5;

/// The largest side of the image traced beside the tree.
pub const MAX_SIDE: u32 = 48;

fn default_width() -> u32 {
    32
}

fn default_height() -> u32 {
    24
}

/// A scene, the pixel whose ray tree is stepped, and the tree's limits.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TraceInput {
    /// The scene.
    pub scene: World,
    /// The pixel (x, y), whole numbers, y from the bottom row.
    pub pixel: [f64; 2],
    /// The deepest level of the tree (the eye ray's hit is level 0).
    pub max_depth: u32,
    /// The adaptive cut-off of 10.3.4: a child whose weight over its distance from the eye is
    /// below it is not traced; 0 traces every child. In units of 1 / scene length.
    pub threshold: f64,
    /// Pixels across the image.
    #[serde(default = "default_width")]
    pub width: u32,
    /// Pixels up.
    #[serde(default = "default_height")]
    pub height: u32,
}

const DEPTH: Number = Number::range(0.0, MAX_DEPTH as f64).snap(1.0).slider();
const THRESHOLD: Number = Number::range(0.0, 1.0).snap(0.001);
const SIDE: Number = Number::range(1.0, MAX_SIDE as f64).snap(1.0);

impl Edit for TraceInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.reals(
            &Field::new("pixel", "pixel")
                .key("px")
                .placed(ON_IMAGE)
                .picked_by_click(),
            &mut self.pixel,
            &PIXEL,
        );
        let mut depth = i64::from(self.max_depth);
        e.integer(
            &Field::new("max_depth", "maximum depth").key("d"),
            &mut depth,
            &DEPTH,
        );
        self.max_depth = u32::try_from(depth.clamp(0, i64::from(MAX_DEPTH))).unwrap_or(0);
        e.real(
            &Field::new("threshold", "cut-off threshold (0: none)").key("th"),
            &mut self.threshold,
            &THRESHOLD,
        );
        e.size(
            &Field::new("width", "image width").key("w"),
            &mut self.width,
            &SIDE,
        );
        e.size(
            &Field::new("height", "image height").key("h"),
            &mut self.height,
            &SIDE,
        );
        edit_world(e, &mut self.scene, None);
    }
}

impl TraceInput {
    /// Checks the scene, the image, the pixel and the limits; returns the pixel.
    pub fn validated(&self) -> Result<[u32; 2], InputError> {
        check_size(self.width, self.height, MAX_SIDE)?;
        let pixel = check_pixel("pixel", self.pixel, self.width, self.height)?;
        if self.max_depth > MAX_DEPTH {
            return Err(InputError::field(
                "max_depth",
                format!("{} is more than the allowed {MAX_DEPTH}", self.max_depth),
            ));
        }
        if !self.threshold.is_finite() || !(0.0..=1.0).contains(&self.threshold) {
            return Err(InputError::field(
                "threshold",
                format!("{} is outside 0..=1", self.threshold),
            ));
        }
        self.scene.validated()?;
        Ok(pixel)
    }
}

/// What a ray is, with the letter of the CLI and the stack table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// The line of sight from the eye.
    Eye,
    /// A reflected ray.
    Reflected,
    /// A transmitted ray.
    Transmitted,
    /// A shadow ray to a light.
    Shadow,
}

impl Kind {
    /// `v`, `r`, `p` or `s`, as 10.3.3 writes the type.
    pub fn letter(self) -> &'static str {
        match self {
            Self::Eye => "v",
            Self::Reflected => "r",
            Self::Transmitted => "p",
            Self::Shadow => "s",
        }
    }
}

/// One ray of the tree.
#[derive(Debug, Clone, PartialEq)]
pub struct Ray {
    /// Its kind.
    pub kind: Kind,
    /// Its number among the rays of its kind (T_1, T_2, ...; the eye ray is 0).
    pub number: usize,
    /// The ray that spawned it.
    pub parent: Option<usize>,
    /// Its level: the eye ray's hit is level 0, its children's hits level 1.
    pub depth: u32,
    /// Where it starts.
    pub origin: [f64; 3],
    /// Its unit direction.
    pub direction: [f64; 3],
    /// W: the product of the k_t and k_s on the way from the eye (1 for the eye ray).
    pub weight: f64,
    /// The distance travelled from the eye to its origin.
    pub travelled: f64,
    /// The nearest object it meets and where (for a shadow ray: the object blocking the light).
    pub hit: Option<(usize, Hit)>,
    /// For a shadow ray: its light.
    pub light: Option<usize>,
    /// For a hit: the local model's intensity with the shadow rays' S_j.
    pub local: Option<[f64; 3]>,
    /// The estimate of 10.3.4 (W over the distance from the eye), when a threshold is set.
    pub estimate: Option<f64>,
    /// Whether the estimate fell below the threshold, so the ray was dropped.
    pub cut: bool,
    /// The transmitted child, if spawned.
    pub transmitted: Option<usize>,
    /// The reflected child, if spawned.
    pub reflected: Option<usize>,
    /// Whether transmission was impossible: total internal reflection.
    pub total_internal: bool,
    /// Its shadow rays.
    pub shadows: Vec<usize>,
    /// I: the intensity it carries back, once popped.
    pub intensity: [f64; 3],
}

impl Ray {
    /// `V`, `T1`, `R2` or `S3`.
    pub fn name(&self) -> String {
        match self.kind {
            Kind::Eye => "V".to_owned(),
            Kind::Reflected => format!("R{}", self.number),
            Kind::Transmitted => format!("T{}", self.number),
            Kind::Shadow => format!("S{}", self.number),
        }
    }

    /// The length of the ray to its hit, if any.
    pub fn length(&self) -> Option<f64> {
        self.hit.map(|(_, hit)| hit.t)
    }
}

/// What one step of the walk does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Event {
    /// The eye ray or a child is pushed.
    Push(usize),
    /// The ray on top is intersected with the scene.
    Nearest(usize),
    /// Its children are spawned (or not, and why).
    Spawn(usize),
    /// A shadow ray is cast.
    Shadow(usize),
    /// A child is dropped by the cut-off.
    Cut(usize),
    /// The ray on top is evaluated and popped.
    Pop(usize),
}

/// The ray tree of one pixel and the walk that built it.
#[derive(Debug, Clone, PartialEq)]
pub struct Tree {
    /// Every ray, the eye ray first, in the order spawned.
    pub rays: Vec<Ray>,
    /// The steps, each with the stack (ray indices, bottom first) after it.
    pub events: Vec<(Event, Vec<usize>)>,
}

impl Tree {
    /// The eye ray's intensity: the pixel's colour before clamping.
    pub fn intensity(&self) -> [f64; 3] {
        self.rays.first().map_or([0.0; 3], |ray| ray.intensity)
    }

    /// How many rays were cast: every ray of the tree, the dropped ones (they were intersected
    /// to estimate them) and the shadow rays.
    pub fn rays_cast(&self) -> usize {
        self.rays.len()
    }
}

/// The mirror direction of the unit `d` about the unit `n`: d - 2 (d · n) n.
pub fn mirror(d: [f64; 3], n: [f64; 3]) -> [f64; 3] {
    // Chapter 8's R = 2N(N·L) - L for L = d, turned round: the same numbers, to the bit.
    scale(-1.0, reflect(n, d))
}

struct Builder<'a> {
    world: &'a World,
    /// Whether to keep the events (the stepped pixel) or only the tree (the whole image).
    record: bool,
    max_depth: u32,
    threshold: f64,
    tree: Tree,
    stack: Vec<usize>,
    counts: [usize; 3],
}

impl Builder<'_> {
    fn event(&mut self, event: Event) {
        if self.record {
            self.tree.events.push((event, self.stack.clone()));
        }
    }

    fn new_ray(
        &mut self,
        kind: Kind,
        parent: Option<usize>,
        origin: [f64; 3],
        direction: [f64; 3],
    ) -> usize {
        let (depth, weight, travelled) = parent.map_or((0, 1.0, 0.0), |p| {
            let parent = &self.tree.rays[p];
            let factor = match (kind, parent.hit) {
                (Kind::Transmitted, Some((index, _))) => self.world.objects.0[index].material.kt,
                (Kind::Reflected, Some((index, _))) => self.world.objects.0[index].material.ks,
                _ => 1.0,
            };
            (
                parent.depth + u32::from(kind != Kind::Shadow),
                parent.weight * factor,
                parent.travelled + parent.length().unwrap_or(0.0),
            )
        });
        let number = match kind {
            Kind::Eye => 0,
            Kind::Transmitted => {
                self.counts[0] += 1;
                self.counts[0]
            }
            Kind::Reflected => {
                self.counts[1] += 1;
                self.counts[1]
            }
            Kind::Shadow => {
                self.counts[2] += 1;
                self.counts[2]
            }
        };
        let hit = if kind == Kind::Shadow {
            None
        } else {
            self.world.nearest(origin, direction)
        };
        self.tree.rays.push(Ray {
            kind,
            number,
            parent,
            depth,
            origin,
            direction,
            weight,
            travelled,
            hit,
            light: None,
            local: None,
            estimate: None,
            cut: false,
            transmitted: None,
            reflected: None,
            total_internal: false,
            shadows: Vec::new(),
            intensity: [0.0; 3],
        });
        self.tree.rays.len() - 1
    }

    /// The children of ray `id`: its transmitted and reflected directions.
    fn spawn(&mut self, id: usize) {
        let ray = &self.tree.rays[id];
        let Some((index, hit)) = ray.hit else {
            return;
        };
        if ray.depth >= self.max_depth {
            return;
        }
        let object = self.world.objects.0[index];
        let (point, direction) = (hit.point, ray.direction);
        if object.material.kt > 0.0 {
            let bent = if object.shape.is_solid() {
                let eta = if hit.from_behind {
                    object.material.eta
                } else {
                    1.0 / object.material.eta
                };
                refract(direction, hit.normal, eta).and_then(normalized)
            } else {
                Some(direction)
            };
            match bent {
                Some(t) => {
                    let child = self.new_ray(Kind::Transmitted, Some(id), point, t);
                    self.tree.rays[id].transmitted = Some(child);
                }
                None => self.tree.rays[id].total_internal = true,
            }
        }
        if object.material.ks > 0.0 {
            let r = mirror(direction, hit.normal);
            let child = self.new_ray(Kind::Reflected, Some(id), point, r);
            self.tree.rays[id].reflected = Some(child);
        }
    }

    /// The estimate of 10.3.4 for a spawned child: W / distance from the eye.
    fn estimate(&self, child: usize) -> f64 {
        let ray = &self.tree.rays[child];
        let distance = ray.travelled + ray.length().unwrap_or(0.0);
        ray.weight / distance.max(super::world::T_MIN)
    }

    fn walk(&mut self, id: usize) {
        self.event(Event::Nearest(id));
        let Some((index, hit)) = self.tree.rays[id].hit else {
            self.tree.rays[id].intensity = self.world.background;
            self.stack.pop();
            self.event(Event::Pop(id));
            return;
        };
        self.spawn(id);
        self.event(Event::Spawn(id));
        let direction = self.tree.rays[id].direction;
        let local = self.world.local(index, &hit, direction, true);
        for (light, blocker) in local.blockers.iter().enumerate() {
            if local.lighting.lights[light].behind() {
                continue;
            }
            let to_light = normalized(add(
                self.world.lights[light].position,
                scale(-1.0, hit.point),
            ))
            .unwrap_or([0.0; 3]);
            let shadow = self.new_ray(Kind::Shadow, Some(id), hit.point, to_light);
            let ray = &mut self.tree.rays[shadow];
            ray.light = Some(light);
            ray.hit = blocker.map(|(object, t)| {
                (
                    object,
                    Hit {
                        t,
                        point: add(hit.point, scale(t, to_light)),
                        normal: [0.0; 3],
                        from_behind: false,
                    },
                )
            });
            ray.intensity = if blocker.is_some() {
                [0.0; 3]
            } else {
                [1.0; 3]
            };
            self.tree.rays[id].shadows.push(shadow);
            self.event(Event::Shadow(shadow));
        }
        self.tree.rays[id].local = Some(local.intensity);
        let children = [self.tree.rays[id].transmitted, self.tree.rays[id].reflected];
        for child in children.into_iter().flatten() {
            if self.threshold > 0.0 {
                let estimate = self.estimate(child);
                self.tree.rays[child].estimate = Some(estimate);
                if estimate < self.threshold {
                    self.tree.rays[child].cut = true;
                    self.event(Event::Cut(child));
                    continue;
                }
            }
            self.stack.push(child);
            self.event(Event::Push(child));
            self.walk(child);
        }
        let material = self.world.objects.0[index].material;
        let carried = |child: Option<usize>| {
            child
                .map(|c| &self.tree.rays[c])
                .filter(|c| !c.cut)
                .map_or([0.0; 3], |c| c.intensity)
        };
        let (i_t, i_r) = (carried(children[0]), carried(children[1]));
        self.tree.rays[id].intensity = add(
            local.intensity,
            add(scale(material.kt, i_t), scale(material.ks, i_r)),
        );
        self.stack.pop();
        self.event(Event::Pop(id));
    }
}

/// The ray tree of the ray from the eye along `direction`, to `max_depth` levels, dropping
/// children whose estimate is below `threshold` (0: none), with the walk's events. The world must
/// be validated.
pub fn build(world: &World, direction: [f64; 3], max_depth: u32, threshold: f64) -> Tree {
    build_tree(world, direction, max_depth, threshold, true)
}

fn build_tree(
    world: &World,
    direction: [f64; 3],
    max_depth: u32,
    threshold: f64,
    record: bool,
) -> Tree {
    let mut builder = Builder {
        world,
        record,
        max_depth,
        threshold,
        tree: Tree {
            rays: Vec::new(),
            events: Vec::new(),
        },
        stack: Vec::new(),
        counts: [0; 3],
    };
    let eye = builder.new_ray(Kind::Eye, None, world.camera.eye, direction);
    builder.stack.push(eye);
    builder.event(Event::Push(eye));
    builder.walk(eye);
    builder.tree
}

/// The tree of pixel (x, y) of a `width` x `height` image, with its events. The input must be
/// validated.
pub fn pixel_tree(input: &TraceInput, [x, y]: [u32; 2]) -> Tree {
    let direction = input.scene.primary(input.width, input.height, x, y);
    build(&input.scene, direction, input.max_depth, input.threshold)
}

/// The whole image at the input's settings: each pixel's colour (clamped) and the number of
/// rays it cast, row by row from the bottom. The input must be validated.
pub fn trace_image(input: &TraceInput) -> (Vec<[f64; 3]>, Vec<u32>) {
    let mut colors = Vec::with_capacity(input.width as usize * input.height as usize);
    let mut counts = Vec::with_capacity(colors.capacity());
    for y in 0..input.height {
        for x in 0..input.width {
            let direction = input.scene.primary(input.width, input.height, x, y);
            let tree = build_tree(
                &input.scene,
                direction,
                input.max_depth,
                input.threshold,
                false,
            );
            colors.push(clamped(tree.intensity()));
            counts.push(u32::try_from(tree.rays_cast()).unwrap_or(u32::MAX));
        }
    }
    (colors, counts)
}

/// The CLI's `{"tree": [...], "color": [r, g, b]}` for a tree: the rays traced (dropped ones left
/// out), their parents as indices into the list.
pub fn tree_output(tree: &Tree) -> Value {
    let kept: Vec<usize> = (0..tree.rays.len())
        .filter(|i| !tree.rays[*i].cut)
        .collect();
    let id_of = |ray: usize| kept.iter().position(|k| *k == ray);
    let nodes: Vec<Value> = kept
        .iter()
        .enumerate()
        .map(|(id, index)| {
            let ray = &tree.rays[*index];
            serde_json::json!({
                "id": id,
                "type": ray.kind.letter(),
                "parent": ray.parent.and_then(id_of),
                "object": ray.hit.map(|(object, _)| object),
                "point": ray.hit.map(|(_, hit)| hit.point.map(|c| c + 0.0)),
                "direction": ray.direction.map(|c| c + 0.0),
                "weight": ray.weight,
            })
        })
        .collect();
    serde_json::json!({"tree": nodes, "color": clamped(tree.intensity())})
}

impl AlgorithmSpec for RayTrace {
    type Input = TraceInput;
    type Stepper = TraceStepper;

    const META: Meta = Meta {
        id: "ray.trace",
        title: "Recursive ray tracing: the ray tree",
        section: "10.3",
        chapter: crate::chapters::RAY_TRACING,
    };

    fn example_input() -> TraceInput {
        presets()[0].1.clone()
    }

    fn presets() -> Vec<(&'static str, TraceInput)> {
        presets()
    }

    fn listing(_input: &TraceInput) -> Listing {
        super::tree_steps::Line::LISTING
    }

    fn stepper(input: &TraceInput) -> Result<TraceStepper, InputError> {
        let pixel = input.validated()?;
        Ok(stepper(input, pixel))
    }

    fn focus_step(input: &TraceInput) -> Option<usize> {
        // A clicked pixel opens at the end of its walk, with the whole tree drawn.
        let pixel = input.validated().ok()?;
        Some(pixel_tree(input, pixel).events.len())
    }

    fn output(input: &TraceInput, items: &[usize]) -> Value {
        // The eye ray (index 0) is popped last: the tree is complete.
        if !items.contains(&0) {
            return Value::Null;
        }
        match input.validated() {
            Ok(pixel) => tree_output(&pixel_tree(input, pixel)),
            Err(_) => Value::Null,
        }
    }
}

fn presets() -> Vec<(&'static str, TraceInput)> {
    let trace = |scene: World, pixel: [f64; 2], max_depth: u32, threshold: f64| TraceInput {
        scene,
        pixel,
        max_depth,
        threshold,
        width: default_width(),
        height: default_height(),
    };
    vec![
        (
            "Fig. 10.4: the pane, a sphere, the floor",
            trace(scenes::figure_10_4(), [16.0, 13.0], 3, 0.0),
        ),
        (
            "a glass sphere on a checkerboard",
            trace(scenes::glass_sphere(), [16.0, 10.0], 4, 0.0),
        ),
        (
            "a mirror room, depth 5",
            trace(scenes::mirror_room(), [20.0, 20.0], 5, 0.0),
        ),
        (
            "the mirror room with the cut-off",
            trace(scenes::mirror_room(), [20.0, 20.0], 5, 0.02),
        ),
    ]
}
