//! The scene of `ray.cast` and `ray.trace` drawn in space: the objects' outlines in their
//! colours, the lights, the eye and the image plane, with the rays each algorithm adds.

use stepwise_core::{DVec3, Orbit, Role, Scene};

use super::geometry::Shape;
use super::world::{World, bytes};
use crate::transform::vector::{add, cross, dot, length, normalized, scale};

/// Segments per circle of a sphere.
const CIRCLE_SEGMENTS: u32 = 32;

fn v(p: [f64; 3]) -> DVec3 {
    DVec3::from_array(p)
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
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

/// The scene in space with every object, light, the eye and the image plane drawn.
pub(crate) fn world_scene(world: &World, title: &str) -> Scene {
    let mut scene = Scene::new_space(Orbit {
        yaw: 0.7,
        pitch: 0.35,
    })
    .titled(title);
    let size = reach(world);
    for (index, object) in world.objects.0.iter().enumerate() {
        let role = Role::Rgb(bytes(object.material.od));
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
    if let (Some(forward), Some(right)) = (
        normalized(sub(camera.look_at, camera.eye)),
        normalized(cross(
            normalized(sub(camera.look_at, camera.eye)).unwrap_or([0.0, 0.0, -1.0]),
            camera.up,
        )),
    ) {
        let up = cross(right, forward);
        let half_height = (camera.fov.to_radians() / 2.0).tan();
        let half_width = half_height * 4.0 / 3.0;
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

/// The end of a ray drawn in space: its hit point, or for a miss or a hit far outside the objects
/// (which would shrink the rest of the picture to a dot) the point where it leaves the objects'
/// reach around the point looked at.
pub(crate) fn ray_end(
    world: &World,
    origin: [f64; 3],
    direction: [f64; 3],
    hit_t: Option<f64>,
) -> DVec3 {
    let cap = length(sub(origin, world.camera.look_at)) + reach(world);
    v(add(origin, scale(hit_t.unwrap_or(cap).min(cap), direction)))
}
