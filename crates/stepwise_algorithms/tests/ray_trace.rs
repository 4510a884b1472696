//! Ray casting and the ray tree against references written here with glam: a caster of spheres
//! and a floor under Lambert lighting with shadow rays, a recursive tracer of mirror spheres with
//! the Blinn highlight, Snell's law at every refracting node, and the script's walk of Fig. 10.4
//! with its rays named as in Fig. 10.5.

#![allow(
    clippy::many_single_char_names,
    reason = "the references use the formulas' names: o, d, t, p, n, l, h"
)]
#![allow(
    clippy::doc_markdown,
    reason = "the docs write the formulas (k_s I_r), which are not code"
)]
#![allow(
    clippy::float_cmp,
    reason = "the depth-0 tree and the cast pixel are the same computation: equal to the bit"
)]

use glam::DVec3;
use serde_json::{Value, json};
use stepwise_algorithms::find;
use stepwise_algorithms::ray::tree::{Event, Kind, TraceInput, build, pixel_tree, stepper};
use stepwise_algorithms::ray::world::{World, scenes};
use stepwise_core::Stepper as _;

/// A xorshift generator: the tests' random scenes, the same on every run.
struct Rng(u64);

impl Rng {
    fn bits(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    fn real(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.bits() >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn output(id: &str, input: &Value) -> Value {
    let algorithm = find(id).expect("registered");
    let mut run = algorithm.start(input).expect("a valid input");
    run.seek(run.total_steps());
    run.output()
}

fn v(a: [f64; 3]) -> DVec3 {
    DVec3::from_array(a)
}

/// The primary ray of pixel (x, y): the pinhole camera written again.
fn primary(camera: &Value, width: u32, height: u32, x: u32, y: u32) -> (DVec3, DVec3) {
    let read = |key: &str| -> DVec3 {
        let a: [f64; 3] = serde_json::from_value(camera[key].clone()).expect("a vector");
        v(a)
    };
    let (eye, at, up) = (read("eye"), read("look_at"), read("up"));
    let fov = camera["fov"].as_f64().expect("fov");
    let w = (at - eye).normalize();
    let u = w.cross(up).normalize();
    let vv = u.cross(w);
    let half = (fov.to_radians() / 2.0).tan();
    let sx = ((f64::from(x) + 0.5) / f64::from(width) * 2.0 - 1.0) * half * f64::from(width)
        / f64::from(height);
    let sy = ((f64::from(y) + 0.5) / f64::from(height) * 2.0 - 1.0) * half;
    (eye, (w + sx * u + sy * vv).normalize())
}

#[derive(Clone, Copy)]
struct Ball {
    center: DVec3,
    radius: f64,
    kd: f64,
    ks: f64,
    od: DVec3,
}

/// The smallest t > 1e-6 where o + t d meets the ball, or the floor y = 0 (index = balls.len()).
fn nearest(balls: &[Ball], floor: bool, o: DVec3, d: DVec3) -> Option<(usize, f64)> {
    let mut best: Option<(usize, f64)> = None;
    for (i, ball) in balls.iter().enumerate() {
        let l = o - ball.center;
        let b = d.dot(l);
        let disc = b * b - (l.length_squared() - ball.radius * ball.radius);
        if disc < 0.0 {
            continue;
        }
        for t in [-b - disc.sqrt(), -b + disc.sqrt()] {
            if t > 1e-6 && best.is_none_or(|(_, u)| t < u) {
                best = Some((i, t));
                break;
            }
        }
    }
    if floor && d.y != 0.0 {
        let t = -o.y / d.y;
        if t > 1e-6 && best.is_none_or(|(_, u)| t < u) {
            best = Some((balls.len(), t));
        }
    }
    best
}

fn ball_json(ball: &Ball) -> Value {
    json!({
        "shape": {"kind": "sphere", "center": ball.center.to_array(), "radius": ball.radius},
        "material": {"ka": 0.3, "kd": ball.kd, "ks": ball.ks, "n": 30.0, "od": ball.od.to_array()}
    })
}

fn random_balls(rng: &mut Rng, count: usize, ks: f64) -> Vec<Ball> {
    (0..count)
        .map(|_| Ball {
            center: DVec3::new(rng.real(-2.0, 2.0), rng.real(0.6, 2.0), rng.real(-2.0, 1.0)),
            radius: rng.real(0.4, 0.9),
            kd: rng.real(0.2, 0.9),
            ks,
            od: DVec3::new(rng.real(0.1, 1.0), rng.real(0.1, 1.0), rng.real(0.1, 1.0)),
        })
        .collect()
}

fn scene_json(balls: &[Ball], floor: bool, lights: &[DVec3]) -> Value {
    let mut objects: Vec<Value> = balls.iter().map(ball_json).collect();
    if floor {
        objects.push(json!({
            "shape": {"kind": "plane", "point": [0, 0, 0], "normal": [0, 1, 0]},
            "material": {"ka": 0.3, "kd": 0.6, "ks": 0.0, "od": [0.9, 0.9, 0.9]}
        }));
    }
    json!({
        "camera": {"eye": [0.0, 2.0, 7.0], "look_at": [0.0, 1.0, 0.0], "up": [0, 1, 0], "fov": 50},
        "ambient": [0.25, 0.25, 0.25],
        "background": [0.1, 0.2, 0.3],
        "lights": lights.iter().map(|l| json!({
            "position": l.to_array(), "intensity": [0.9, 0.9, 0.9], "attenuation": [1, 0, 0]
        })).collect::<Vec<_>>(),
        "objects": objects,
    })
}

/// Lambert (and, for ks > 0, Blinn's halfway highlight) with shadow rays at a hit.
fn local(balls: &[Ball], lights: &[DVec3], index: usize, p: DVec3, d: DVec3) -> DVec3 {
    let floor_index = balls.len();
    let (mut n, kd, ks, od) = if index == floor_index {
        (DVec3::Y, 0.6, 0.0, DVec3::splat(0.9))
    } else {
        let ball = balls[index];
        ((p - ball.center) / ball.radius, ball.kd, ball.ks, ball.od)
    };
    if n.dot(d) > 0.0 {
        n = -n;
    }
    let mut color = 0.3 * 0.25 * od;
    for light in lights {
        let to_light = *light - p;
        let l = to_light.normalize();
        let n_dot_l = n.dot(l);
        if n_dot_l <= 0.0 {
            continue;
        }
        let blocked = nearest(balls, true, p, l).is_some_and(|(_, t)| t < to_light.length());
        if blocked {
            continue;
        }
        color += 0.9 * kd * n_dot_l * od;
        let h = (l - d).normalize();
        color += DVec3::splat(0.9 * ks * n.dot(h).max(0.0).powf(30.0));
    }
    color
}

fn clamp(c: DVec3) -> [f64; 3] {
    c.clamp(DVec3::ZERO, DVec3::ONE).to_array()
}

#[test]
fn casting_agrees_with_an_independent_lambert_caster() {
    let mut rng = Rng(0x00ca_5700);
    let (width, height) = (12, 9);
    let (mut compared, mut different) = (0, 0);
    for _ in 0..60 {
        let count = 1 + (rng.bits() % 3) as usize;
        let balls = random_balls(&mut rng, count, 0.0);
        let lights = vec![DVec3::new(
            rng.real(-6.0, 6.0),
            rng.real(4.0, 9.0),
            rng.real(0.0, 6.0),
        )];
        let scene = scene_json(&balls, true, &lights);
        let out = output(
            "ray.cast",
            &json!({"scene": scene, "width": width, "height": height}),
        );
        for y in 0..height {
            for x in 0..width {
                let (eye, d) = primary(&scene["camera"], width, height, x, y);
                let expected = match nearest(&balls, true, eye, d) {
                    Some((index, t)) => (
                        Some(index),
                        clamp(local(&balls, &lights, index, eye + t * d, d)),
                    ),
                    None => (None, [0.1, 0.2, 0.3]),
                };
                let got: [f64; 3] =
                    serde_json::from_value(out["image"][y as usize][x as usize].clone())
                        .expect("a colour");
                let hit = out["hits"][y as usize][x as usize]
                    .as_u64()
                    .map(|i| i as usize);
                compared += 1;
                let close = (0..3).all(|k| (got[k] - expected.1[k]).abs() < 1e-9);
                if hit != expected.0 || !close {
                    different += 1;
                }
            }
        }
    }
    // Rounding may decide a grazing shadow ray or silhouette either way; nothing else may differ.
    assert!(
        different * 500 < compared,
        "{different} of {compared} pixels differ"
    );
}

/// A recursive tracer of mirror spheres over a matte floor: I = local + k_s I_r, to `depth`.
fn mirror_trace(balls: &[Ball], lights: &[DVec3], o: DVec3, d: DVec3, depth: u32) -> DVec3 {
    let Some((index, t)) = nearest(balls, true, o, d) else {
        return DVec3::new(0.1, 0.2, 0.3);
    };
    let p = o + t * d;
    let mut color = local(balls, lights, index, p, d);
    if index < balls.len() && depth > 0 && balls[index].ks > 0.0 {
        let mut n = (p - balls[index].center) / balls[index].radius;
        if n.dot(d) > 0.0 {
            n = -n;
        }
        let r = d - 2.0 * d.dot(n) * n;
        color += balls[index].ks * mirror_trace(balls, lights, p, r.normalize(), depth - 1);
    }
    color
}

#[test]
fn the_tree_of_mirror_spheres_agrees_with_a_recursive_tracer() {
    let mut rng = Rng(0x0077_ee00);
    let (width, height) = (16, 12);
    let (mut compared, mut different) = (0, 0);
    for _ in 0..30 {
        let ks = rng.real(0.2, 0.8);
        let count = 2 + (rng.bits() % 2) as usize;
        let balls = random_balls(&mut rng, count, ks);
        let lights = vec![
            DVec3::new(rng.real(-6.0, 6.0), rng.real(4.0, 9.0), rng.real(0.0, 6.0)),
            DVec3::new(rng.real(-6.0, 6.0), rng.real(4.0, 9.0), rng.real(0.0, 6.0)),
        ];
        let scene = scene_json(&balls, true, &lights);
        for _ in 0..6 {
            let (x, y) = ((rng.bits() % 16) as u32, (rng.bits() % 12) as u32);
            let depth = (rng.bits() % 4) as u32;
            let out = output(
                "ray.trace",
                &json!({"scene": scene, "pixel": [x, y], "max_depth": depth, "threshold": 0,
                        "width": width, "height": height}),
            );
            let (eye, d) = primary(&scene["camera"], width, height, x, y);
            let expected = clamp(mirror_trace(&balls, &lights, eye, d, depth));
            let got: [f64; 3] = serde_json::from_value(out["color"].clone()).expect("a colour");
            compared += 1;
            if (0..3).any(|k| (got[k] - expected[k]).abs() > 1e-9) {
                different += 1;
            }
        }
    }
    assert!(
        different * 50 < compared,
        "{different} of {compared} pixels differ"
    );
}

fn preset(id: &str, name: &str) -> Value {
    let algorithm = find(id).expect("registered");
    let (_, input) = algorithm
        .presets()
        .into_iter()
        .find(|(preset, _)| *preset == name)
        .expect("the preset");
    input.to_json()
}

/// One sphere seen from the eye: the pixels that see it are those whose ray passes the centre
/// closer than the radius, the disk of angular radius asin(r / distance) around the centre's
/// direction.
#[test]
fn a_single_sphere_casts_the_analytic_disk() {
    let (width, height) = (48, 36);
    let mut compared = 0;
    for (center, radius) in [([0.0, 1.0, 0.0], 1.0), ([0.7, 1.4, -1.0], 0.6)] {
        let ball = Ball {
            center: v(center),
            radius,
            kd: 0.5,
            ks: 0.0,
            od: DVec3::ONE,
        };
        let scene = scene_json(&[ball], false, &[DVec3::new(0.0, 9.0, 9.0)]);
        let out = output(
            "ray.cast",
            &json!({"scene": scene, "width": width, "height": height}),
        );
        for y in 0..height {
            for x in 0..width {
                let (eye, d) = primary(&scene["camera"], width, height, x, y);
                let to_center = ball.center - eye;
                let angle = d.angle_between(to_center);
                let disk = (radius / to_center.length()).asin();
                let hit = out["hits"][y as usize][x as usize] == json!(0);
                // Within 1e-9 of the rim rounding may decide either way.
                if (angle - disk).abs() > 1e-9 {
                    assert_eq!(hit, angle < disk, "pixel ({x}, {y})");
                    compared += 1;
                }
            }
        }
    }
    assert!(compared > 3000);
}

#[test]
fn a_tree_of_depth_zero_is_the_cast_pixel() {
    for scene in [
        scenes::figure_10_4(),
        scenes::glass_sphere(),
        scenes::mirror_room(),
    ] {
        let cast = output(
            "ray.cast",
            &json!({"scene": scene, "width": 10, "height": 8}),
        );
        for (x, y) in [(0, 0), (5, 4), (9, 7), (3, 6)] {
            let trace = output(
                "ray.trace",
                &json!({"scene": scene, "pixel": [x, y], "max_depth": 0, "threshold": 0,
                        "width": 10, "height": 8}),
            );
            assert_eq!(trace["color"], cast["image"][y][x]);
            let eye_object = &trace["tree"][0]["object"];
            assert_eq!(eye_object, &cast["hits"][y][x]);
        }
    }
}

/// The script's walk of Fig. 10.4 and its tree in Fig. 10.5: the eye ray meets the pane ("plane
/// 3"), which spawns T1 and R1; S1 sees light A, S2 is blocked by the sphere in light B's way
/// ("sphere 4"); T1 meets the sphere behind the pane ("sphere 6") and is reflected into R2, with
/// both lights visible (S3, S4); R2 leaves the scene; R1 meets the floor ("plane 9"), which
/// spawns T2 and R3 with both lights visible (S5, S6); both leave the scene.
#[test]
fn the_walk_of_fig_10_4_names_its_rays_as_the_script() {
    let input: TraceInput = serde_json::from_value(preset(
        "ray.trace",
        "Fig. 10.4: the pane, a sphere, the floor",
    ))
    .expect("the preset");
    let tree = pixel_tree(&input, [16, 13]);
    let named: Vec<(String, Option<usize>)> = tree
        .rays
        .iter()
        .map(|ray| (ray.name(), ray.hit.map(|(object, _)| object)))
        .collect();
    let expected: Vec<(String, Option<usize>)> = [
        ("V", Some(0)),
        ("T1", Some(2)),
        ("R1", Some(3)),
        ("S1", None),
        ("S2", Some(1)),
        ("R2", None),
        ("S3", None),
        ("S4", None),
        ("T2", None),
        ("R3", None),
        ("S5", None),
        ("S6", None),
    ]
    .into_iter()
    .map(|(name, hit)| (name.to_owned(), hit))
    .collect();
    assert_eq!(named, expected);
    // T1's subtree is walked before R1's: R2 is popped before R1 is pushed.
    let position = |wanted: Event| {
        tree.events
            .iter()
            .position(|(event, _)| *event == wanted)
            .expect("the event")
    };
    assert!(position(Event::Pop(5)) < position(Event::Push(2)));
    assert_eq!(
        tree.events.last().map(|(event, _)| *event),
        Some(Event::Pop(0))
    );
}

#[test]
fn the_stack_grows_with_the_depth_and_every_pushed_ray_is_popped_after_its_children() {
    for name in [
        "Fig. 10.4: the pane, a sphere, the floor",
        "a glass sphere on a checkerboard",
        "a mirror room, depth 5",
        "the mirror room with the cut-off",
    ] {
        let mut input: TraceInput =
            serde_json::from_value(preset("ray.trace", name)).expect("the preset");
        let mut deepest_of_all = 0;
        for pixel in [[0, 0], [16, 12], [31, 23], [6, 12], [20, 5]] {
            input.pixel = [f64::from(pixel[0]), f64::from(pixel[1])];
            let tree = pixel_tree(&input, pixel);
            let deepest = tree
                .events
                .iter()
                .map(|(_, stack)| stack.len())
                .max()
                .expect("events");
            assert!(deepest <= input.max_depth as usize + 1, "{name} {pixel:?}");
            deepest_of_all = deepest_of_all.max(deepest);
            for (id, ray) in tree.rays.iter().enumerate() {
                let pushes = tree
                    .events
                    .iter()
                    .filter(|(e, _)| *e == Event::Push(id))
                    .count();
                let pops: Vec<usize> = tree
                    .events
                    .iter()
                    .enumerate()
                    .filter(|(_, (e, _))| *e == Event::Pop(id))
                    .map(|(index, _)| index)
                    .collect();
                let traced = ray.kind != Kind::Shadow && !ray.cut;
                assert_eq!(pushes, usize::from(traced), "{name} {}", ray.name());
                assert_eq!(pops.len(), usize::from(traced), "{name} {}", ray.name());
                if let (Some(parent), Some(pop)) = (ray.parent.filter(|_| traced), pops.first()) {
                    let parent_pop = tree
                        .events
                        .iter()
                        .position(|(e, _)| *e == Event::Pop(parent))
                        .expect("the parent is popped");
                    assert!(*pop < parent_pop);
                }
                // No node past the maximum depth.
                assert!(ray.depth <= input.max_depth, "{name} {}", ray.name());
                // A reflected child obeys the law of reflection at its parent's hit: the angle
                // to the normal is kept, the tangential part too, and it leaves on the normal's
                // side.
                if ray.kind == Kind::Reflected
                    && let Some((_, hit)) = ray.parent.and_then(|p| tree.rays[p].hit)
                {
                    let d = v(tree.rays[ray.parent.expect("a parent")].direction);
                    let (r, n) = (v(ray.direction), v(hit.normal));
                    assert!((r.dot(n) + d.dot(n)).abs() < 1e-12, "{name} {}", ray.name());
                    assert!(((r - r.dot(n) * n) - (d - d.dot(n) * n)).length() < 1e-12);
                    assert!(r.dot(n) > 0.0 && (r.length() - 1.0).abs() < 1e-12);
                }
            }
        }
        // Without a cut-off the mirrors keep every level busy: the stack reaches d + 1 rays.
        if name == "a mirror room, depth 5" {
            assert_eq!(deepest_of_all, input.max_depth as usize + 1);
        }
    }
}

/// A step shows only what the walk has found by then: a child is marked dropped, with its
/// estimate, only from its Cut step on, and a ray's I only from its Pop step on.
#[test]
fn a_step_shows_nothing_the_walk_has_not_reached() {
    let mut input: TraceInput =
        serde_json::from_value(preset("ray.trace", "the mirror room with the cut-off"))
            .expect("the preset");
    let mut checked_cuts = 0;
    for pixel in [[6, 12], [16, 12], [28, 20]] {
        input.pixel = [f64::from(pixel[0]), f64::from(pixel[1])];
        let tree = pixel_tree(&input, pixel);
        let mut stepper = stepper(&input, pixel);
        let event_of = |wanted: &dyn Fn(&Event) -> bool| {
            tree.events.iter().position(|(event, _)| wanted(event))
        };
        let mut out = Vec::new();
        for done in 1..=tree.events.len() {
            stepper.step(&mut out).expect("a step");
            let tables = stepper.tables();
            let spawned = tables
                .iter()
                .find(|table| table.title == "the rays spawned so far")
                .expect("the rays' table");
            for row in &spawned.rows {
                let id = tree
                    .rays
                    .iter()
                    .position(|ray| ray.name() == row[0])
                    .expect("a ray of the tree");
                let cut_at = event_of(&|e| *e == Event::Cut(id));
                let pop_at = event_of(&|e| *e == Event::Pop(id));
                if row[5] == "dropped" {
                    assert!(cut_at.is_some_and(|at| at < done), "{} at {done}", row[0]);
                    checked_cuts += 1;
                } else if row[5] != "…" {
                    assert!(pop_at.is_some_and(|at| at < done), "{} at {done}", row[0]);
                }
                if row[4] != "-" {
                    let decided = event_of(&|e| *e == Event::Cut(id) || *e == Event::Push(id));
                    assert!(decided.is_some_and(|at| at < done), "{} at {done}", row[0]);
                }
            }
        }
    }
    assert!(checked_cuts > 0, "the preset drops rays");
}

#[test]
fn refracted_rays_obey_snells_law_and_total_reflection_spawns_no_transmitted_ray() {
    let input: TraceInput =
        serde_json::from_value(preset("ray.trace", "a glass sphere on a checkerboard"))
            .expect("the preset");
    let (mut refracted, mut total) = (0, 0);
    for y in 0..input.height {
        for x in 0..input.width {
            let tree = pixel_tree(&input, [x, y]);
            for ray in &tree.rays {
                let Some((object, hit)) = ray.hit else {
                    continue;
                };
                if object != 2 || ray.kind == Kind::Shadow {
                    continue;
                }
                let (d, n) = (v(ray.direction), v(hit.normal));
                let eta = if hit.from_behind { 1.5 } else { 1.0 / 1.5 };
                let sin_i = d.cross(n).length();
                match ray.transmitted {
                    Some(child) => {
                        let t = v(tree.rays[child].direction);
                        let sin_t = t.cross(n).length();
                        assert!((sin_t - eta * sin_i).abs() < 1e-9, "{sin_t} {sin_i}");
                        // Through the surface, in the plane of incidence.
                        assert!(t.dot(n) < 0.0);
                        assert!(d.cross(n).dot(t).abs() < 1e-9);
                        refracted += 1;
                    }
                    None if ray.depth < input.max_depth => {
                        assert!(eta * sin_i > 1.0, "only total internal reflection stops T");
                        assert!(ray.total_internal);
                        total += 1;
                    }
                    None => {}
                }
            }
        }
    }
    // A sphere never reflects a refracted ray totally: the exit angle equals the entry angle.
    assert!(
        refracted > 100 && total == 0,
        "{refracted} refracted, {total} totally reflected"
    );
}

#[test]
fn a_ray_meeting_a_glass_box_s_side_too_steeply_is_reflected_totally() {
    // Into the top of a tall glass box at 38.66° (sin = 0.625, inside sin = 0.4167); the side
    // x = 1 is then met at sin = 0.909, and 1.5 · 0.909 > 1.
    let world: World = serde_json::from_value(json!({
        "camera": {"eye": [-2.2, 4, 0], "look_at": [0, 0, 0], "up": [0, 0, 1], "fov": 40},
        "ambient": [0.2, 0.2, 0.2], "background": [0, 0, 0],
        "lights": [{"position": [0, 10, 0], "intensity": [1, 1, 1], "attenuation": [1, 0, 0]}],
        "objects": [{"shape": {"kind": "box", "min": [-1, -4, -1], "max": [1, 2, 1]},
                     "material": {"ks": 0.1, "kt": 0.9, "eta": 1.5}}]
    }))
    .expect("a scene");
    let direction = v([0.8, -1.0, 0.0]).normalize().to_array();
    let tree = build(&world, direction, 3, 0.0);
    let inside = tree.rays[0].transmitted.expect("refracted into the box");
    let bent = v(tree.rays[inside].direction);
    assert!(
        (bent.x - 0.8 / 1.64f64.sqrt() / 1.5).abs() < 1e-12,
        "{bent}"
    );
    let side = &tree.rays[inside];
    let (_, hit) = side.hit.expect("the side");
    assert!((hit.point[0] - 1.0).abs() < 1e-12 && hit.from_behind);
    assert!(side.total_internal && side.transmitted.is_none());
    assert!(
        side.reflected.is_some(),
        "the internal reflection is still traced"
    );
}

#[test]
fn the_cut_off_only_ever_removes_rays() {
    let mut input: TraceInput =
        serde_json::from_value(preset("ray.trace", "a mirror room, depth 5")).expect("preset");
    let mut saved_somewhere = false;
    for pixel in [[6, 12], [16, 12], [3, 3], [28, 20]] {
        input.threshold = 0.0;
        let full = pixel_tree(&input, pixel);
        let mut previous = full.rays_cast();
        for threshold in [0.001, 0.01, 0.05, 1.0] {
            input.threshold = threshold;
            let cut = pixel_tree(&input, pixel);
            assert!(cut.rays_cast() <= previous, "{pixel:?} at {threshold}");
            saved_somewhere |= cut.rays_cast() < full.rays_cast();
            previous = cut.rays_cast();
        }
        // At threshold 1 nothing but the eye ray, its shadow rays and its estimated children.
        assert!(pixel_tree(&input, pixel).rays.iter().all(|r| r.depth <= 1));
        // No expanded node under the threshold, and no dropped one at or above it: W / distance
        // from the eye, computed here from the tree.
        for threshold in [0.005, 0.02, 0.05] {
            input.threshold = threshold;
            let tree = pixel_tree(&input, pixel);
            let children = tree
                .rays
                .iter()
                .enumerate()
                .filter(|(_, r)| r.parent.is_some() && r.kind != Kind::Shadow);
            for (id, ray) in children {
                let parent = &tree.rays[ray.parent.expect("a parent")];
                let travelled = parent.travelled + parent.length().expect("a parent that hit");
                let distance = travelled + ray.length().unwrap_or(0.0);
                let estimate = ray.weight / distance;
                assert!((ray.estimate.expect("estimated") - estimate).abs() < 1e-12);
                assert_eq!(ray.cut, estimate < threshold, "{pixel:?} {}", ray.name());
                let expanded = tree.events.iter().any(|(e, _)| *e == Event::Push(id));
                assert_eq!(expanded, !ray.cut);
            }
        }
    }
    assert!(saved_somewhere);
}

#[test]
fn the_cli_tree_lists_parents_before_children_with_the_contract_fields() {
    let out = output("ray.trace", &preset("ray.trace", "a mirror room, depth 5"));
    let tree = out["tree"].as_array().expect("a tree");
    assert_eq!(tree[0]["type"], "v");
    assert_eq!(tree[0]["parent"], Value::Null);
    assert_eq!(tree[0]["weight"], 1.0);
    for (id, node) in tree.iter().enumerate() {
        assert_eq!(node["id"], id);
        for key in ["type", "parent", "object", "point", "direction", "weight"] {
            assert!(node.get(key).is_some(), "{key}");
        }
        if let Some(parent) = node["parent"].as_u64() {
            assert!((parent as usize) < id);
            let weight = node["weight"].as_f64().expect("a weight");
            let parent_weight = tree[parent as usize]["weight"].as_f64().expect("a weight");
            assert!(weight <= parent_weight);
        }
        assert!(["v", "r", "p", "s"].contains(&node["type"].as_str().expect("a type")));
    }
    let color: [f64; 3] = serde_json::from_value(out["color"].clone()).expect("a colour");
    assert!(color.iter().all(|c| (0.0..=1.0).contains(c)));
}

#[test]
fn a_clicked_pixel_opens_the_run_at_its_primary_ray() {
    let algorithm = find("ray.cast").expect("registered");
    let mut input = preset("ray.cast", "a 4 x 3 image, every step readable");
    input["pixel"] = json!([2, 0]);
    let any = algorithm.input(&input).expect("valid");
    let step = any.focus_step().expect("a pixel was given");
    let mut run = any.start().expect("valid");
    run.seek(step);
    assert!(
        run.info().narration.starts_with("Pixel (2, 0)"),
        "{}",
        run.info().narration
    );
    // The bottom row is filled last: pixel (2, 0) comes after the two rows above it.
    assert!(step > run.total_steps() / 2);
    input["pixel"] = json!([4, 0]);
    let error = algorithm.start(&input).err().expect("outside the image");
    assert!(error.to_string().contains("pixel"), "{error}");
}
