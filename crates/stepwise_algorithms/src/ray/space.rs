//! The scene of `ray.cast` and `ray.trace` drawn in space: the objects' outlines in their
//! colours, the lights, the eye and the image plane, with the rays each algorithm adds.

use stepwise_core::{DVec2, DVec3, Orbit, Role, Scene, Shape as Shape2, WorldRect};

use super::geometry::Shape;
use super::world::{World, bytes, upright};
use crate::transform::vector::{add, cross, dot, length, normalized, scale, sub};

/// An object's outline in its colour, darkened where it is light (a white glass sphere, a pale
/// floor), so that it stays visible on white paper.
fn outline_role(color: [f64; 3]) -> Role {
    let luma = 0.3 * color[0] + 0.59 * color[1] + 0.11 * color[2];
    let darkest = 0.55;
    Role::Rgb(bytes(if luma > darkest {
        color.map(|c| c * darkest / luma)
    } else {
        color
    }))
}

/// Segments per circle of a sphere.
const CIRCLE_SEGMENTS: u32 = 32;

fn v(p: [f64; 3]) -> DVec3 {
    DVec3::from_array(p)
}

/// How far the objects reach from the point looked at (planes, lights and the eye left out): the
/// size planes are drawn at, and the length rays are drawn to.
pub(crate) fn reach(world: &World) -> f64 {
    world
        .objects
        .0
        .iter()
        .filter(|object| !matches!(object.shape, Shape::Plane { .. }))
        .flat_map(|object| object.shape.anchor_points())
        .map(|p| length(sub(p, world.camera.look_at)) * 1.3)
        .fold(2.0, f64::max)
}

/// The scene in space with every object, light, the eye and the image plane (of `aspect`, width
/// over height) drawn.
pub(crate) fn world_scene(world: &World, title: &str, aspect: f64) -> Scene {
    let mut scene = Scene::new_space(Orbit {
        yaw: 0.7,
        pitch: 0.35,
    })
    .titled(title);
    let size = reach(world);
    for (index, object) in world.objects.0.iter().enumerate() {
        let role = outline_role(object.material.od);
        outline(&mut scene, &object.shape, role, world.camera.look_at, size);
        let label_at = match object.shape {
            Shape::Sphere { center, radius } => add(center, [0.0, radius, 0.0]),
            Shape::Plane { point, normal } => {
                let n = normalized(normal).unwrap_or([0.0, 1.0, 0.0]);
                let along = dot(n, sub(world.camera.look_at, point));
                add(world.camera.look_at, scale(-along, n))
            }
            Shape::Box { max, .. } => max,
            Shape::Triangle { c, .. } => c,
        };
        scene.point3(v(label_at), (index + 1).to_string(), Role::Label);
    }
    for (index, light) in world.lights.iter().enumerate() {
        scene.point3(
            v(light.position),
            format!("light {}", index + 1),
            Role::Midpoint,
        );
    }
    let camera = &world.camera;
    scene.point3(v(camera.eye), "eye", Role::Current);
    // The image plane one unit in front of the eye, as the primary rays cross it.
    {
        let [forward, right, up] = world.basis();
        let half_height = (camera.fov.to_radians() / 2.0).tan();
        let half_width = half_height * aspect;
        let centre = add(camera.eye, forward);
        let corner = |sx: f64, sy: f64| {
            v(add(
                add(centre, scale(sx * half_width, right)),
                scale(sy * half_height, up),
            ))
        };
        let corners = [
            corner(-1.0, -1.0),
            corner(1.0, -1.0),
            corner(1.0, 1.0),
            corner(-1.0, 1.0),
        ];
        for k in 0..4 {
            scene.segment3(corners[k], corners[(k + 1) % 4], Role::Guide, false);
        }
    }
    scene
}

/// The outline of one shape; planes as a square of side `2 size` around the point nearest
/// `focus`, with a few grid lines.
fn outline(scene: &mut Scene, shape: &Shape, role: Role, focus: [f64; 3], size: f64) {
    match *shape {
        Shape::Sphere { center, radius } => {
            let axes = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
            for (a, b) in [(0, 1), (0, 2), (1, 2)] {
                let point = |k: u32| {
                    let angle = f64::from(k) * std::f64::consts::TAU / f64::from(CIRCLE_SEGMENTS);
                    v(add(
                        center,
                        add(
                            scale(radius * angle.cos(), axes[a]),
                            scale(radius * angle.sin(), axes[b]),
                        ),
                    ))
                };
                for k in 0..CIRCLE_SEGMENTS {
                    scene.segment3(point(k), point(k + 1), role, false);
                }
            }
        }
        Shape::Plane { point, normal } => {
            let n = normalized(normal).unwrap_or([0.0, 1.0, 0.0]);
            let centre = add(focus, scale(-dot(n, sub(focus, point)), n));
            let helper = if n[0].abs() < 0.9 {
                [1.0, 0.0, 0.0]
            } else {
                [0.0, 1.0, 0.0]
            };
            let u = normalized(cross(n, helper)).unwrap_or([1.0, 0.0, 0.0]);
            let w = cross(n, u);
            let at = |a: f64, b: f64| v(add(add(centre, scale(a * size, u)), scale(b * size, w)));
            for k in -2i32..=2 {
                let s = f64::from(k) / 2.0;
                scene.segment3(at(s, -1.0), at(s, 1.0), role, k.abs() != 2);
                scene.segment3(at(-1.0, s), at(1.0, s), role, k.abs() != 2);
            }
        }
        Shape::Box { min, max } => {
            let corner = |k: usize| {
                v([
                    if k & 1 == 0 { min[0] } else { max[0] },
                    if k & 2 == 0 { min[1] } else { max[1] },
                    if k & 4 == 0 { min[2] } else { max[2] },
                ])
            };
            for k in 0..8 {
                for bit in [1, 2, 4] {
                    if k & bit == 0 {
                        scene.segment3(corner(k), corner(k | bit), role, false);
                    }
                }
            }
        }
        Shape::Triangle { a, b, c } => {
            scene.segment3(v(a), v(b), role, false);
            scene.segment3(v(b), v(c), role, false);
            scene.segment3(v(c), v(a), role, false);
        }
    }
}

/// The box every picture in space is drawn within: the objects, the eye, the lights and the
/// planes' squares, with a margin. Rays are clipped to it, so that the picture keeps its scale
/// from step to step however far a ray goes.
pub(crate) fn frame(world: &World) -> ([f64; 3], [f64; 3]) {
    let size = reach(world);
    let mut points = world.anchor_points();
    let focus = world.camera.look_at;
    points.push(add(focus, [size; 3]));
    points.push(add(focus, [-size; 3]));
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for p in &points {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let margin = 0.1 * length(sub(hi, lo)).max(1.0);
    (add(lo, [-margin; 3]), add(hi, [margin; 3]))
}

/// The part of the ray `origin + t direction`, 0 ≤ t ≤ `end` (∞ for a miss), inside
/// [`frame`], by the slab test of 10.3.5; with whether its end was cut off. `None` when no part
/// of it is inside.
pub(crate) fn clipped(
    world: &World,
    origin: [f64; 3],
    direction: [f64; 3],
    end: Option<f64>,
) -> Option<(DVec3, DVec3, bool)> {
    let (lo, hi) = frame(world);
    let (mut near, mut far) = (0.0, end.unwrap_or(f64::INFINITY));
    let wanted = far;
    for k in 0..3 {
        if direction[k] == 0.0 {
            if origin[k] < lo[k] || origin[k] > hi[k] {
                return None;
            }
            continue;
        }
        let (a, b) = (
            (lo[k] - origin[k]) / direction[k],
            (hi[k] - origin[k]) / direction[k],
        );
        near = f64::max(near, a.min(b));
        far = f64::min(far, a.max(b));
    }
    (near <= far).then(|| {
        (
            v(add(origin, scale(near, direction))),
            v(add(origin, scale(far, direction))),
            far < wanted,
        )
    })
}

/// The plan of the scene seen from above, world (x, -z): x across, z towards the viewer (down the
/// page). Spheres are their outlines, boxes and triangles their shadows on the ground, upright
/// planes their lines; the eye with its horizontal field of view for an image of `aspect` (width
/// over height), the point looked at and the lights. The eye, the point looked at, the lights and
/// the objects' points (centres, corners) carry the input's drag handles here.
pub(crate) fn plan_scene(world: &World, aspect: f64) -> Scene {
    let plan = |p: [f64; 3]| DVec2::new(p[0], -p[2]);
    let size = reach(world);
    let mut points: Vec<DVec2> = world.anchor_points().into_iter().map(plan).collect();
    points.push(plan(world.camera.look_at) + DVec2::splat(size));
    points.push(plan(world.camera.look_at) - DVec2::splat(size));
    let view = WorldRect::around(points)
        .unwrap_or(WorldRect::from_corners(
            DVec2::splat(-5.0),
            DVec2::splat(5.0),
        ))
        .expand(1.0);
    let mut scene = Scene::new(view).titled("plan from above: drag the eye, lights, objects");
    for (index, object) in world.objects.0.iter().enumerate() {
        let role = outline_role(object.material.od);
        let outline: Vec<DVec2> = match object.shape {
            Shape::Sphere { center, radius } => (0..=CIRCLE_SEGMENTS)
                .map(|k| {
                    let angle = f64::from(k) * std::f64::consts::TAU / f64::from(CIRCLE_SEGMENTS);
                    plan(center) + DVec2::new(angle.cos(), angle.sin()) * radius
                })
                .collect(),
            Shape::Box { min, max } => vec![
                DVec2::new(min[0], -min[2]),
                DVec2::new(max[0], -min[2]),
                DVec2::new(max[0], -max[2]),
                DVec2::new(min[0], -max[2]),
                DVec2::new(min[0], -min[2]),
            ],
            Shape::Triangle { a, b, c } => vec![plan(a), plan(b), plan(c), plan(a)],
            Shape::Plane { point, normal } => {
                // An upright plane is a line on the plan; a floor or a ceiling is everywhere.
                if !upright(normal) {
                    continue;
                }
                let across = DVec2::new(normal[2], normal[0]);
                let along = across.normalize() * size * 1.5;
                let centre = plan(point);
                vec![centre - along, centre + along]
            }
        };
        let label_at = outline.first().copied().unwrap_or(DVec2::ZERO);
        scene.push(Shape2::Polyline {
            points: outline,
            role,
            dashed: false,
        });
        scene.text(
            label_at,
            (index + 1).to_string(),
            stepwise_core::Anchor::Left,
            Role::Label,
        );
    }
    let camera = &world.camera;
    let eye = plan(camera.eye);
    let to = plan(camera.look_at);
    if let Some(forward) = (to - eye).try_normalize() {
        let half = ((camera.fov.to_radians() / 2.0).tan() * aspect).atan();
        let reach_out = (to - eye).length() + size;
        for side in [-half, half] {
            let (sin, cos) = side.sin_cos();
            let edge = DVec2::new(
                forward.x * cos - forward.y * sin,
                forward.x * sin + forward.y * cos,
            );
            scene.dashed(eye, eye + edge * reach_out, Role::Guide);
        }
        scene.segment(eye, to, Role::Guide);
    }
    scene.point(to, "", Role::Guide);
    scene.point(eye, "", Role::Current);
    for light in &world.lights {
        scene.point(plan(light.position), "", Role::Midpoint);
    }
    scene
}
