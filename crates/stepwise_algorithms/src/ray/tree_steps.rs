//! The steps of `ray.trace`: the walk of the ray tree with its stack, as narration, the stack table
//! of 10.3.3, and the pictures: the traced image (click a pixel to trace it), the tree as it grows
//! (transmitted rays on the left, reflected on the right), the rays in space, and the rays per
//! pixel as a heat map.

use std::fmt::Write as _;
use std::rc::Rc;

use stepwise_core::{
    DVec2, DVec3, Image, Milestone, Panel, Pixels, Role, Scene, Shape, StepEvent, StepInfo,
    Stepper, Table, WorldRect,
};

use super::cast::{image_scene, pixel_outline};
use super::space::{clipped, world_scene};
use super::tree::{Event, Kind, Ray, TraceInput, Tree, build, pixel_tree, trace_image};
use super::world::{clamped, object_name, short_num, short_text};
use crate::color::num;
use crate::transform::vector::text;

stepwise_core::listing! {
    /// The lines of the listing (Fig. 10.6 in Stepwise's words).
    pub enum Line {
        /// The eye ray.
        Eye => "push the eye ray V through the pixel's centre, weight W = 1",
        /// The ray on top of the stack is intersected.
        Nearest => "ray on top of the stack: its nearest hit P on object o;  none: I = background, pop",
        /// Children.
        Spawn => "  if depth < max_depth:  T = refracted (k_t > 0),  R = mirrored (k_s > 0)",
        /// Shadow rays.
        Shadow => "  for each light j in front of P:  shadow ray S;  S_j = 0 if it is blocked",
        /// The cut-off.
        Cut => "  for T, then R:  if W_child / distance from the eye < threshold: drop it   -- 10.3.4",
        /// Descending.
        Push => "    push the child, W_child = W · k_t (or W · k_s), and trace it first",
        /// Evaluating bottom-up.
        Pop => "  pop:  I = local + k_t I_t + k_s I_s   -- (10.2); corrected: (10.3) has k_t for I_s",
    }
}

/// What the walk computes once: the chosen pixel's tree, the tree without a cut-off (to count
/// the rays saved), and the whole image with its rays per pixel.
#[derive(Debug)]
struct TraceRecord {
    input: TraceInput,
    pixel: [u32; 2],
    tree: Tree,
    /// The event at which each ray appears.
    spawned_at: Vec<usize>,
    /// The event at which each ray is popped (`usize::MAX` if never: shadow and dropped rays).
    popped_at: Vec<usize>,
    /// The event that decides each ray: its push or its cut (its spawn for a shadow ray).
    decided_at: Vec<usize>,
    /// The event that finds each ray's hit: its Nearest step, its cut (which measured it), or
    /// its Shadow step.
    intersected_at: Vec<usize>,
    /// Rays the pixel's tree would cast without the cut-off.
    rays_without_cut: usize,
    colors: Vec<[f64; 3]>,
    counts: Vec<u32>,
    /// Rays the whole image would cast without the cut-off.
    image_rays_without_cut: u64,
}

/// The stepper: a count of the walk's steps done.
#[derive(Debug, Clone)]
pub struct TraceStepper {
    record: Rc<TraceRecord>,
    done: usize,
}

/// The stepper at step 0 for a validated input and its pixel.
pub fn stepper(input: &TraceInput, pixel: [u32; 2]) -> TraceStepper {
    let tree = pixel_tree(input, pixel);
    let count = tree.rays.len();
    let mut spawned_at = vec![0; count];
    let mut popped_at = vec![usize::MAX; count];
    let mut decided_at = vec![usize::MAX; count];
    let mut intersected_at = vec![usize::MAX; count];
    for (index, (event, _)) in tree.events.iter().enumerate() {
        match *event {
            Event::Spawn(parent) => {
                let ray = &tree.rays[parent];
                for child in [ray.transmitted, ray.reflected].into_iter().flatten() {
                    spawned_at[child] = index;
                }
            }
            Event::Shadow(ray) => {
                spawned_at[ray] = index;
                decided_at[ray] = index;
                intersected_at[ray] = index;
            }
            Event::Push(ray) => decided_at[ray] = index,
            Event::Cut(ray) => {
                decided_at[ray] = index;
                intersected_at[ray] = index;
            }
            Event::Nearest(ray) => intersected_at[ray] = index,
            Event::Pop(ray) => popped_at[ray] = index,
        }
    }
    let direction = input
        .scene
        .primary(input.width, input.height, pixel[0], pixel[1]);
    let rays_without_cut = if input.threshold > 0.0 {
        build(&input.scene, direction, input.max_depth, 0.0).rays_cast()
    } else {
        tree.rays_cast()
    };
    let (colors, counts) = trace_image(input);
    let image_rays_without_cut = if input.threshold > 0.0 {
        let uncut = TraceInput {
            threshold: 0.0,
            ..input.clone()
        };
        trace_image(&uncut).1.iter().map(|c| u64::from(*c)).sum()
    } else {
        counts.iter().map(|c| u64::from(*c)).sum()
    };
    TraceStepper {
        record: Rc::new(TraceRecord {
            input: input.clone(),
            pixel,
            tree,
            spawned_at,
            popped_at,
            decided_at,
            intersected_at,
            rays_without_cut,
            colors,
            counts,
            image_rays_without_cut,
        }),
        done: 0,
    }
}

fn opt_text(value: Option<[f64; 3]>) -> String {
    value.map_or_else(|| "-".to_owned(), text)
}

impl TraceStepper {
    /// The event of the last step, with its index.
    fn current(&self) -> Option<(usize, Event)> {
        let index = self.done.checked_sub(1)?;
        Some((index, self.record.tree.events.get(index)?.0))
    }

    fn rays(&self) -> &[Ray] {
        &self.record.tree.rays
    }

    /// Whether ray `ray` exists after the current step.
    fn known(&self, ray: usize) -> bool {
        self.done > 0 && self.record.spawned_at[ray] < self.done
    }

    /// Whether ray `ray` has been popped (its I is known).
    fn popped(&self, ray: usize) -> bool {
        self.record.popped_at[ray] < self.done
    }

    /// Whether ray `ray` has been pushed or dropped.
    fn decided(&self, ray: usize) -> bool {
        self.record.decided_at[ray] < self.done
    }

    /// Whether ray `ray`'s hit (or miss) is known.
    fn intersected(&self, ray: usize) -> bool {
        self.record.intersected_at[ray] < self.done
    }

    /// Whether ray `ray` has been dropped by the cut-off, as of the current step.
    fn dropped(&self, ray: usize) -> bool {
        self.rays()[ray].cut && self.decided(ray)
    }

    fn carried(&self, child: Option<usize>) -> String {
        match child {
            Some(c) if !self.known(c) => "-".to_owned(),
            Some(c) if self.dropped(c) => "dropped".to_owned(),
            Some(c) if self.popped(c) => short_text(self.rays()[c].intensity),
            Some(_) => "…".to_owned(),
            None => "-".to_owned(),
        }
    }

    #[allow(
        clippy::too_many_lines,
        reason = "one narration per kind of step, in the listing's order"
    )]
    fn narration(&self, event: Event) -> String {
        let record = &self.record;
        let world = &record.input.scene;
        let rays = self.rays();
        match event {
            Event::Push(0) => format!(
                "Pixel ({}, {}): the eye ray V from {} along {} is pushed; it has weight W = 1 \
                 and the stack holds it alone.",
                record.pixel[0],
                record.pixel[1],
                text(world.camera.eye),
                text(rays[0].direction)
            ),
            Event::Push(id) => {
                let ray = &rays[id];
                let estimate = ray.estimate.map_or_else(String::new, |e| {
                    format!(
                        " Its estimate {} is not below the threshold {}.",
                        num(e),
                        num(record.input.threshold)
                    )
                });
                format!(
                    "{} is pushed: W = {}, level {}; the stack is now {} deep.{estimate}",
                    ray.name(),
                    num(ray.weight),
                    ray.depth,
                    self.record.tree.events[self.done - 1].1.len()
                )
            }
            Event::Nearest(id) => {
                let ray = &rays[id];
                match ray.hit {
                    Some((object, hit)) => format!(
                        "{} meets {} at P = {} after d = {}{}.",
                        ray.name(),
                        object_name(world, object),
                        text(hit.point),
                        num(hit.t),
                        if hit.from_behind {
                            ", from inside (the normal is turned towards the ray)"
                        } else {
                            ""
                        }
                    ),
                    None => format!(
                        "{} meets no object and leaves the scene: it will bring back the \
                         background {}.",
                        ray.name(),
                        text(world.background)
                    ),
                }
            }
            Event::Spawn(id) => {
                let ray = &rays[id];
                let mut parts = Vec::new();
                if let Some(t) = ray.transmitted {
                    parts.push(format!(
                        "{} along {}",
                        rays[t].name(),
                        text(rays[t].direction)
                    ));
                }
                if let Some(r) = ray.reflected {
                    parts.push(format!(
                        "{} along {}",
                        rays[r].name(),
                        text(rays[r].direction)
                    ));
                }
                let object = ray.hit.map(|(o, _)| world.objects.0[o].material);
                if ray.depth >= record.input.max_depth {
                    format!(
                        "Level {} is the maximum depth: {} spawns no children; its I will be the \
                         local model alone.",
                        ray.depth,
                        ray.name()
                    )
                } else if parts.is_empty() {
                    format!(
                        "The object has k_t = {} and k_s = {}: {} spawns no children{}.",
                        object.map_or(0.0, |m| m.kt),
                        object.map_or(0.0, |m| m.ks),
                        ray.name(),
                        if ray.total_internal {
                            " (total internal reflection: no transmitted ray)"
                        } else {
                            ""
                        }
                    )
                } else {
                    format!(
                        "{} spawns {}{}.",
                        ray.name(),
                        parts.join(" and "),
                        if ray.total_internal {
                            "; no transmitted ray: total internal reflection"
                        } else {
                            ""
                        }
                    )
                }
            }
            Event::Shadow(id) => {
                let ray = &rays[id];
                let light = ray.light.map_or(0, |l| l + 1);
                match ray.hit {
                    Some((object, hit)) => format!(
                        "{} towards light {light} meets {} after {}: S_{light} = 0, the light is \
                         hidden.",
                        ray.name(),
                        object_name(world, object),
                        num(hit.t)
                    ),
                    None => format!(
                        "{} reaches light {light} unblocked: S_{light} = 1.",
                        ray.name()
                    ),
                }
            }
            Event::Cut(id) => {
                let ray = &rays[id];
                format!(
                    "{}: W = {} over the distance {} from the eye to its end gives {}, below the \
                     threshold {}: it is dropped, with all the rays it would spawn.",
                    ray.name(),
                    num(ray.weight),
                    num(ray.travelled + ray.length().unwrap_or(0.0)),
                    num(ray.estimate.unwrap_or(0.0)),
                    num(record.input.threshold)
                )
            }
            Event::Pop(id) => {
                let ray = &rays[id];
                let done = if id == 0 {
                    let cut = if record.input.threshold > 0.0 {
                        format!(", {} without the cut-off", record.rays_without_cut)
                    } else {
                        String::new()
                    };
                    format!(
                        " The tree is complete: the pixel's colour is {} ({} rays cast{cut}).",
                        text(clamped(ray.intensity)),
                        record.tree.rays_cast()
                    )
                } else {
                    String::new()
                };
                match (ray.hit, ray.local) {
                    (Some((object, _)), Some(local)) => {
                        let m = world.objects.0[object].material;
                        // Only the terms the material has: k_t = 0 or k_s = 0 adds nothing.
                        let mut sum = format!("local {}", text(local));
                        for (k, name, child) in
                            [(m.kt, "t", ray.transmitted), (m.ks, "s", ray.reflected)]
                        {
                            if k > 0.0 {
                                let _ = write!(
                                    sum,
                                    " + k_{name} {} · I_{name} {}",
                                    num(k),
                                    self.carried(child)
                                );
                            }
                        }
                        format!(
                            "{} is popped: I = {sum} = {}.{done}",
                            ray.name(),
                            text(ray.intensity)
                        )
                    }
                    _ => format!(
                        "{} is popped: I = the background {}.{done}",
                        ray.name(),
                        text(ray.intensity)
                    ),
                }
            }
        }
    }

    /// The stack of 10.3.3 after the current step, bottom first.
    fn stack_table(&self, stack: &[usize]) -> Table {
        let rays = self.rays();
        let rows = stack
            .iter()
            .map(|id| {
                let ray = &rays[*id];
                let parent = ray.parent.map(|p| &rays[p]);
                let intersected = self.intersected(*id);
                vec![
                    ray.name(),
                    ray.kind.letter().to_owned(),
                    parent.map_or_else(
                        || "-".to_owned(),
                        |p| format!("{} ({})", p.name(), p.kind.letter()),
                    ),
                    // The intersection flag and the object pointer of 10.3.3 in one cell.
                    match ray.hit {
                        _ if !intersected => "-".to_owned(),
                        Some((object, _)) => format!("1: object {}", object + 1),
                        None => "0: none".to_owned(),
                    },
                    match ray.length() {
                        Some(t) if intersected => short_num(t),
                        _ => "-".to_owned(),
                    },
                    self.carried(ray.transmitted),
                    self.carried(ray.reflected),
                ]
            })
            .collect();
        Table {
            title: "the stack (10.3.3), bottom first; type v eye, p transmitted, r reflected"
                .to_owned(),
            columns: vec!["ray", "type", "source", "hit", "d", "I_t", "I_s"],
            rows,
            highlight: stack.len().checked_sub(1),
        }
    }

    /// The rest of each stack entry of 10.3.3: where the ray starts (its source's intersection)
    /// and its direction, a table of its own so that both tables fit beside the picture.
    fn stack_geometry_table(&self, stack: &[usize]) -> Table {
        let rays = self.rays();
        Table {
            title: "the stack's rays: intersection values and direction".to_owned(),
            columns: vec!["ray", "from", "direction"],
            rows: stack
                .iter()
                .map(|id| {
                    let ray = &rays[*id];
                    vec![
                        ray.name(),
                        short_text(ray.origin),
                        short_text(ray.direction),
                    ]
                })
                .collect(),
            highlight: stack.len().checked_sub(1),
        }
    }

    /// The tree drawn so far: transmitted children to the left, reflected to the right, shadow
    /// rays as short dashed stubs.
    fn tree_scene(&self) -> Scene {
        let rays = self.rays();
        let mut x = vec![0.0; rays.len()];
        let mut next_leaf = 0.0;
        layout(rays, 0, &mut x, &mut next_leaf);
        let depth = rays.iter().map(|r| r.depth).max().unwrap_or(0);
        let y = |ray: &Ray| -LEVEL * f64::from(ray.depth);
        // Room above the root for the title, and below the last level for the shadow names.
        // A chain of single children runs off to one side of x = 0: the view holds every node.
        let (left, right) = x
            .iter()
            .fold((0.0f64, 0.0f64), |(lo, hi), at| (lo.min(*at), hi.max(*at)));
        let view = WorldRect::from_corners(
            DVec2::new(left - 1.6, -LEVEL * f64::from(depth) - 1.6),
            DVec2::new(right + 3.0, 1.8),
        );
        let mut scene =
            Scene::new(view).titled("ray tree: T green, R purple, S dashed (blue seen)");
        let current = self.current().map(|(_, e)| match e {
            Event::Push(id)
            | Event::Nearest(id)
            | Event::Spawn(id)
            | Event::Shadow(id)
            | Event::Cut(id)
            | Event::Pop(id) => id,
        });
        for (id, ray) in rays.iter().enumerate() {
            if !self.known(id) {
                continue;
            }
            let at = DVec2::new(x[id], y(ray));
            if let Some(parent) = ray.parent {
                let from = DVec2::new(x[parent], y(&rays[parent]));
                if ray.kind == Kind::Shadow {
                    let k = rays[parent]
                        .shadows
                        .iter()
                        .position(|s| *s == id)
                        .unwrap_or(0);
                    // A narrow fan straight down, between the T edge (down left) and the R edge
                    // (down right); the names in one line under it.
                    let fan = rays[parent].shadows.len();
                    let spread = k as f64 - (fan as f64 - 1.0) / 2.0;
                    let stub = from + DVec2::new(0.3 * spread, -0.7);
                    let role = if ray.hit.is_some() {
                        Role::Negative
                    } else {
                        Role::Positive
                    };
                    scene.dashed(from, stub, role);
                    if k + 1 == fan || !self.known(rays[parent].shadows[k + 1]) {
                        let names: Vec<String> = rays[parent].shadows[..=k]
                            .iter()
                            .map(|s| rays[*s].name())
                            .collect();
                        scene.text(
                            from - DVec2::new(0.0, 1.0),
                            names.join(" "),
                            stepwise_core::Anchor::Center,
                            Role::Label,
                        );
                    }
                    continue;
                }
                if self.dropped(id) {
                    scene.dashed(from, at, Role::Guide);
                } else {
                    scene.segment(from, at, kind_role(ray.kind));
                }
            }
            if ray.kind == Kind::Shadow {
                continue;
            }
            // What the walk has found so far: the object met (or bg), or that the ray was cut.
            let label = match (self.dropped(id), ray.hit) {
                (true, _) => format!("{} cut", ray.name()),
                (false, _) if !self.intersected(id) => ray.name(),
                (false, Some((object, _))) => format!("{} · {}", ray.name(), object + 1),
                (false, None) => format!("{} · bg", ray.name()),
            };
            // The ray the step is about stands out; finished rays are dark, waiting ones grey.
            let role = if Some(id) == current {
                Role::Midpoint
            } else if self.popped(id) {
                Role::Ideal
            } else {
                Role::Guide
            };
            scene.point(at, label, role);
        }
        scene
    }

    /// The rays known so far in space.
    fn space_scene(&self) -> Scene {
        let record = &self.record;
        let world = &record.input.scene;
        let aspect = f64::from(record.input.width) / f64::from(record.input.height.max(1));
        let mut scene = world_scene(world, "the pixel's rays in the scene", aspect);
        for (id, ray) in self.rays().iter().enumerate() {
            if !self.known(id) {
                continue;
            }
            let from = DVec3::from_array(ray.origin);
            match ray.kind {
                Kind::Shadow => {
                    let light = ray
                        .light
                        .and_then(|l| world.lights.get(l))
                        .map_or(from, |l| DVec3::from_array(l.position));
                    let role = if ray.hit.is_some() {
                        Role::Negative
                    } else {
                        Role::Positive
                    };
                    // From a far hit the shadow ray would leave the picture; clipped like the rest.
                    let to_light = light - from;
                    if let Some((a, b, _)) = clipped(
                        world,
                        ray.origin,
                        to_light.normalize_or_zero().to_array(),
                        Some(to_light.length()),
                    ) {
                        scene.segment3(a, b, role, true);
                    }
                }
                kind => {
                    // Before its hit is found, a ray is a short start in its direction.
                    let end = if self.intersected(id) {
                        ray.length()
                    } else {
                        Some(0.6)
                    };
                    let dropped = self.dropped(id);
                    if let Some((a, b, cut)) = clipped(world, ray.origin, ray.direction, end) {
                        scene.segment3(a, b, kind_role(kind), dropped || !self.intersected(id));
                        // Labelled where it ends in the picture (a far hit is cut short).
                        if !dropped {
                            let name = if cut {
                                format!("{} (farther on)", ray.name())
                            } else {
                                ray.name()
                            };
                            scene.point3(b, name, kind_role(kind));
                        }
                    }
                }
            }
        }
        scene
    }

    fn heat_scene(&self) -> Scene {
        let record = &self.record;
        let (w, h) = (record.input.width as usize, record.input.height as usize);
        let most = record.counts.iter().copied().max().unwrap_or(1).max(1);
        let least = record.counts.iter().copied().min().unwrap_or(0);
        let values: Vec<f32> = record
            .counts
            .iter()
            .map(|c| *c as f32 / most as f32)
            .collect();
        let view = super::cast::image_view(w, h);
        let mut scene = Scene::new(view).titled(format!(
            "rays per pixel: {least} to {most} (the strongest shade)"
        ));
        scene.push(Shape::Image(Image::new(
            DVec2::ZERO,
            w,
            h,
            Pixels::Shades {
                role: Role::Current,
                values,
            },
        )));
        pixel_outline(&mut scene, record.pixel, Role::Chosen);
        scene
    }
}

/// The role a ray of each kind is drawn in.
fn kind_role(kind: Kind) -> Role {
    match kind {
        Kind::Eye => Role::Current,
        // Okabe-Ito green and purple: apart from each other and from the shadow rays' blue
        // (seen) and orange (blocked).
        Kind::Transmitted => Role::Series(2),
        Kind::Reflected => Role::Series(3),
        Kind::Shadow => Role::Positive,
    }
}

/// World units between the levels of the tree.
const LEVEL: f64 = 2.0;

/// World units between neighbouring leaves: room for a label such as `T2 · 3` beside each node.
const LEAF: f64 = 2.4;

/// Places ray `id`'s subtree: leaves [`LEAF`] apart in walk order, a ray with both children
/// between them, with one child half a [`LEAF`] beside it (T to the left, R to the right).
fn layout(rays: &[Ray], id: usize, x: &mut [f64], next_leaf: &mut f64) {
    let ray = &rays[id];
    let children = [ray.transmitted, ray.reflected];
    for child in children.into_iter().flatten() {
        layout(rays, child, x, next_leaf);
    }
    x[id] = match children {
        [Some(t), Some(r)] => f64::midpoint(x[t], x[r]),
        [Some(t), None] => x[t] + LEAF / 2.0,
        [None, Some(r)] => x[r] - LEAF / 2.0,
        [None, None] => {
            let at = *next_leaf;
            *next_leaf += LEAF;
            at
        }
    };
    for shadow in &ray.shadows {
        x[*shadow] = x[id];
    }
}

impl Stepper for TraceStepper {
    type Item = usize;

    fn step(&mut self, out: &mut Vec<usize>) -> Option<StepEvent> {
        let (event, _) = self.record.tree.events.get(self.done)?;
        let event = *event;
        self.done += 1;
        let (line, milestone) = match event {
            Event::Push(0) => (Line::Eye, Milestone::Line),
            Event::Push(_) => (Line::Push, Milestone::Line),
            Event::Nearest(_) => (Line::Nearest, Milestone::Line),
            Event::Spawn(_) => (Line::Spawn, Milestone::Line),
            Event::Shadow(_) => (Line::Shadow, Milestone::Line),
            Event::Cut(_) => (Line::Cut, Milestone::Line),
            Event::Pop(id) => {
                out.push(id);
                (
                    Line::Pop,
                    if id == 0 {
                        Milestone::Phase
                    } else {
                        Milestone::Write
                    },
                )
            }
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let record = &self.record;
        let Some((index, event)) = self.current() else {
            return StepInfo::new(format!(
                "Recursive ray tracing of pixel ({}, {}) to depth {}{}: every hit spawns a \
                 transmitted and a reflected ray where its material has k_t or k_s, the stack \
                 holds the rays still to finish, and each ray's intensity is summed bottom-up \
                 as it is popped. The image beside it is traced at the same settings; click a \
                 pixel to trace its tree.",
                record.pixel[0],
                record.pixel[1],
                record.input.max_depth,
                if record.input.threshold > 0.0 {
                    format!(" with the cut-off {}", num(record.input.threshold))
                } else {
                    String::new()
                }
            ))
            .var("stack", "empty".to_owned());
        };
        let stack = &record.tree.events[index].1;
        let rays = self.rays();
        let names: Vec<String> = stack.iter().map(|id| rays[*id].name()).collect();
        let cast = rays
            .iter()
            .enumerate()
            .filter(|(id, _)| self.known(*id))
            .count();
        let mut info = StepInfo::new(self.narration(event))
            .var(
                "stack",
                if names.is_empty() {
                    "empty".to_owned()
                } else {
                    names.join(" ")
                },
            )
            .var("rays cast", cast as i64);
        if let Event::Push(id) | Event::Nearest(id) | Event::Spawn(id) | Event::Pop(id) = event {
            let ray = &rays[id];
            info = info
                .var("ray", ray.name())
                .var("level", i64::from(ray.depth))
                .var("W", num(ray.weight));
            if matches!(event, Event::Pop(_)) {
                info = info.var("I", text(ray.intensity));
            }
        }
        if index + 1 == record.tree.events.len() {
            let image_cast: u64 = record.counts.iter().map(|c| u64::from(*c)).sum();
            let saved = if record.input.threshold > 0.0 {
                format!(
                    "{} of {} here, {} of {} in the image",
                    record.rays_without_cut - record.tree.rays_cast(),
                    record.rays_without_cut,
                    record.image_rays_without_cut - image_cast,
                    record.image_rays_without_cut
                )
            } else {
                format!("none (threshold 0); {image_cast} rays in the image")
            };
            info = info
                .var("saved by the cut-off", saved)
                .var("colour", opt_text(Some(clamped(record.tree.intensity()))));
        }
        info
    }

    fn tables(&self) -> Vec<Table> {
        let Some((index, _)) = self.current() else {
            return Vec::new();
        };
        let stack = self.record.tree.events[index].1.clone();
        let rays = self.rays();
        let rows: Vec<Vec<String>> = rays
            .iter()
            .enumerate()
            .filter(|(id, ray)| self.known(*id) && ray.kind != Kind::Shadow)
            .map(|(id, ray)| {
                vec![
                    ray.name(),
                    ray.parent
                        .map_or_else(|| "-".to_owned(), |p| rays[p].name()),
                    ray.depth.to_string(),
                    num(ray.weight),
                    ray.estimate
                        .filter(|_| self.decided(id))
                        .map_or_else(|| "-".to_owned(), num),
                    if self.dropped(id) {
                        "dropped".to_owned()
                    } else if self.popped(id) {
                        short_text(ray.intensity)
                    } else {
                        "…".to_owned()
                    },
                ]
            })
            .collect();
        vec![
            self.stack_table(&stack),
            self.stack_geometry_table(&stack),
            Table {
                title: "the rays spawned so far".to_owned(),
                columns: vec!["ray", "parent", "level", "W", "estimate", "I"],
                rows,
                highlight: None,
            },
        ]
    }

    fn scene(&self, _items: &[usize]) -> Scene {
        let record = &self.record;
        let (w, h) = (record.input.width, record.input.height);
        let mut scene = image_scene(
            w,
            h,
            record.colors.iter().enumerate().map(|(index, color)| {
                (
                    [(index % w as usize) as u32, (index / w as usize) as u32],
                    *color,
                )
            }),
            &format!(
                "the image traced to depth {} (click a pixel to trace it)",
                record.input.max_depth
            ),
        );
        pixel_outline(&mut scene, record.pixel, Role::Current);
        scene.add_panel(Panel::Scene(Box::new(self.tree_scene())));
        scene.add_panel(Panel::Scene(Box::new(self.space_scene())));
        scene.add_panel(Panel::Scene(Box::new(self.heat_scene())));
        scene
    }

    fn items_hint(&self) -> usize {
        self.record.tree.rays.len()
    }
}
