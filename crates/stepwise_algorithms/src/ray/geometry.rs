//! The shapes a ray-traced scene is made of and the nearest intersection of a ray with each:
//! spheres (the quadratic of `ray.sphere`), planes, axis-aligned boxes (the slabs of `ray.box`,
//! keeping the axis that decided t_near or t_far for the normal) and triangles (Möller and
//! Trumbore's barycentric solve).
//!
//! Rays here have unit directions, so `t` is the distance from the origin; an intersection counts
//! when `t > t_min`, which keeps a secondary ray from finding the surface it starts on.

use serde::{Deserialize, Serialize};

use crate::transform::vector::{add, cross, dot, length, normalized, scale, sub};

/// A surface of the scene.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
pub enum Shape {
    /// A sphere.
    Sphere {
        /// Its centre.
        center: [f64; 3],
        /// Its radius.
        radius: f64,
    },
    /// An infinite plane through `point` with the normal `normal` (a thin sheet: a ray passing
    /// it keeps its direction).
    Plane {
        /// A point of the plane.
        point: [f64; 3],
        /// Its normal (any length but 0).
        normal: [f64; 3],
    },
    /// An axis-aligned box.
    Box {
        /// The corner of the smallest coordinates.
        min: [f64; 3],
        /// The corner of the largest.
        max: [f64; 3],
    },
    /// A triangle (a thin sheet, like the plane).
    Triangle {
        /// First corner.
        a: [f64; 3],
        /// Second corner.
        b: [f64; 3],
        /// Third corner.
        c: [f64; 3],
    },
}

/// Where a ray meets a shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// The distance along the unit direction.
    pub t: f64,
    /// The point.
    pub point: [f64; 3],
    /// The unit normal turned towards the ray's origin (against the direction).
    pub normal: [f64; 3],
    /// Whether the ray met the surface from behind its outward normal: it leaves a solid (sphere,
    /// box) or meets a sheet's back.
    pub from_behind: bool,
}

impl Shape {
    /// The shape's name as the narration writes it.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Sphere { .. } => "sphere",
            Self::Plane { .. } => "plane",
            Self::Box { .. } => "box",
            Self::Triangle { .. } => "triangle",
        }
    }

    /// Whether the shape encloses a volume (a transmitted ray refracts into it) rather than being
    /// a sheet.
    pub fn is_solid(&self) -> bool {
        matches!(self, Self::Sphere { .. } | Self::Box { .. })
    }

    /// The nearest intersection beyond `t_min` of the ray `origin + t direction` (unit
    /// direction).
    pub fn intersect(&self, origin: [f64; 3], direction: [f64; 3], t_min: f64) -> Option<Hit> {
        let (t, outward) = match *self {
            Self::Sphere { center, radius } => sphere(origin, direction, center, radius, t_min)?,
            Self::Plane { point, normal } => plane(origin, direction, point, normal, t_min)?,
            Self::Box { min, max } => slabs(origin, direction, min, max, t_min)?,
            Self::Triangle { a, b, c } => triangle(origin, direction, [a, b, c], t_min)?,
        };
        let from_behind = dot(outward, direction) > 0.0;
        Some(Hit {
            t,
            point: add(origin, scale(t, direction)),
            normal: if from_behind {
                scale(-1.0, outward)
            } else {
                outward
            },
            from_behind,
        })
    }

    /// A few points that outline the shape (for framing the scene), planes by their point.
    pub fn anchor_points(&self) -> Vec<[f64; 3]> {
        match *self {
            Self::Sphere { center, radius } => vec![
                add(center, [radius, radius, radius]),
                add(center, [-radius, -radius, -radius]),
            ],
            Self::Plane { point, .. } => vec![point],
            Self::Box { min, max } => vec![min, max],
            Self::Triangle { a, b, c } => vec![a, b, c],
        }
    }
}

/// The smaller root beyond `t_min` of |o + t d - c|² = r², by the stable q of `ray.sphere`.
fn sphere(
    origin: [f64; 3],
    direction: [f64; 3],
    center: [f64; 3],
    radius: f64,
    t_min: f64,
) -> Option<(f64, [f64; 3])> {
    let l = sub(origin, center);
    let a = dot(direction, direction);
    let b = 2.0 * dot(direction, l);
    let c = dot(l, l) - radius * radius;
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return None;
    }
    let q = -0.5 * (b + if b < 0.0 { -1.0 } else { 1.0 } * disc.sqrt());
    let (first, second) = if q == 0.0 {
        (0.0, 0.0)
    } else {
        let (x, y) = (q / a, c / q);
        (x.min(y), x.max(y))
    };
    let t = [first, second].into_iter().find(|t| *t > t_min)?;
    let point = add(origin, scale(t, direction));
    Some((t, scale(1.0 / radius, sub(point, center))))
}

/// The plane n · (x - p) = 0.
fn plane(
    origin: [f64; 3],
    direction: [f64; 3],
    point: [f64; 3],
    normal: [f64; 3],
    t_min: f64,
) -> Option<(f64, [f64; 3])> {
    let n = normalized(normal)?;
    let denominator = dot(n, direction);
    if denominator.abs() < 1e-12 {
        return None;
    }
    let t = dot(n, sub(point, origin)) / denominator;
    (t > t_min).then_some((t, n))
}

/// The slab test of 10.3.5, keeping which face decided: the entry's face when the entry lies
/// beyond `t_min`, else the exit's (the ray starts inside).
fn slabs(
    origin: [f64; 3],
    direction: [f64; 3],
    min: [f64; 3],
    max: [f64; 3],
    t_min: f64,
) -> Option<(f64, [f64; 3])> {
    let (mut near, mut far) = (f64::NEG_INFINITY, f64::INFINITY);
    let (mut near_normal, mut far_normal) = ([0.0; 3], [0.0; 3]);
    for axis in 0..3 {
        let (o, d) = (origin[axis], direction[axis]);
        if d == 0.0 {
            if o < min[axis] || o > max[axis] {
                return None;
            }
            continue;
        }
        let (mut t1, mut t2) = ((min[axis] - o) / d, (max[axis] - o) / d);
        let mut sign = -1.0;
        if t1 > t2 {
            std::mem::swap(&mut t1, &mut t2);
            sign = 1.0;
        }
        if t1 > near {
            near = t1;
            near_normal = [0.0; 3];
            near_normal[axis] = sign;
        }
        if t2 < far {
            far = t2;
            far_normal = [0.0; 3];
            far_normal[axis] = -sign;
        }
        if near > far || far < t_min {
            return None;
        }
    }
    if near > t_min {
        Some((near, near_normal))
    } else if far > t_min {
        Some((far, far_normal))
    } else {
        None
    }
}

/// Möller-Trumbore: o + t d = a + u (b - a) + v (c - a) with u, v ≥ 0 and u + v ≤ 1.
fn triangle(
    origin: [f64; 3],
    direction: [f64; 3],
    [a, b, c]: [[f64; 3]; 3],
    t_min: f64,
) -> Option<(f64, [f64; 3])> {
    let (e1, e2) = (sub(b, a), sub(c, a));
    let p = cross(direction, e2);
    let det = dot(e1, p);
    if det.abs() < 1e-12 * length(e1) * length(e2) {
        return None;
    }
    let inverse = 1.0 / det;
    let s = sub(origin, a);
    let u = dot(s, p) * inverse;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = cross(s, e1);
    let v = dot(direction, q) * inverse;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let t = dot(e2, q) * inverse;
    (t > t_min).then(|| (t, normalized(cross(e1, e2)).unwrap_or([0.0; 3])))
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "axis-aligned rays meet these shapes at exact distances"
)]
mod tests {
    use super::*;
    use crate::testing::Rng;

    const Z: [f64; 3] = [0.0, 0.0, 1.0];

    #[test]
    fn each_shape_is_met_where_its_equation_holds() {
        let sphere = Shape::Sphere {
            center: [0.0, 0.0, 5.0],
            radius: 1.0,
        };
        let hit = sphere.intersect([0.0; 3], Z, 1e-9).expect("in front");
        assert_eq!(
            (hit.t, hit.normal, hit.from_behind),
            (4.0, [0.0, 0.0, -1.0], false)
        );
        let inside = sphere.intersect([0.0, 0.0, 5.0], Z, 1e-9).expect("inside");
        assert_eq!(
            (inside.t, inside.normal, inside.from_behind),
            (1.0, [0.0, 0.0, -1.0], true)
        );
        let plane = Shape::Plane {
            point: [0.0, 0.0, 3.0],
            normal: [0.0, 0.0, 2.0],
        };
        let hit = plane.intersect([1.0, 2.0, 0.0], Z, 1e-9).expect("plane");
        assert_eq!((hit.t, hit.from_behind), (3.0, true));
        let cube = Shape::Box {
            min: [-1.0, -1.0, 2.0],
            max: [1.0, 1.0, 4.0],
        };
        let hit = cube.intersect([0.0; 3], Z, 1e-9).expect("box");
        assert_eq!((hit.t, hit.normal), (2.0, [0.0, 0.0, -1.0]));
        let leaving = cube
            .intersect([0.0, 0.0, 3.0], Z, 1e-9)
            .expect("from inside");
        assert_eq!((leaving.t, leaving.from_behind), (1.0, true));
        let triangle = Shape::Triangle {
            a: [-1.0, -1.0, 2.0],
            b: [1.0, -1.0, 2.0],
            c: [0.0, 1.0, 2.0],
        };
        assert_eq!(
            triangle.intersect([0.0; 3], Z, 1e-9).map(|h| h.t),
            Some(2.0)
        );
        assert_eq!(triangle.intersect([0.9, 0.9, 0.0], Z, 1e-9), None);
        assert_eq!(sphere.intersect([0.0; 3], scale(-1.0, Z), 1e-9), None);
    }

    /// Brute force: march along the ray in small steps and find where the point first lies on
    /// the other side of the surface; the analytic distance must agree.
    #[test]
    fn random_rays_agree_with_marching_along_the_ray() {
        let mut rng = Rng(0x5eed_0f2a);
        let shapes = [
            Shape::Sphere {
                center: [0.5, -0.3, 0.2],
                radius: 1.3,
            },
            Shape::Box {
                min: [-1.0, -0.5, -0.8],
                max: [0.7, 1.2, 0.9],
            },
        ];
        let inside = |shape: &Shape, p: [f64; 3]| match *shape {
            Shape::Sphere { center, radius } => length(sub(p, center)) < radius,
            Shape::Box { min, max } => (0..3).all(|k| p[k] > min[k] && p[k] < max[k]),
            _ => false,
        };
        let mut hits = 0;
        for _ in 0..400 {
            let origin = rng.vector(4.0);
            // Aimed near the shapes, so that most rays meet them and some graze or miss.
            let target = rng.vector(2.0);
            let Some(direction) = normalized(sub(target, origin)) else {
                continue;
            };
            for shape in &shapes {
                let got = shape.intersect(origin, direction, 1e-9);
                let start = inside(shape, origin);
                let step = 1e-3;
                let marched = (1..12_000)
                    .map(|k| f64::from(k) * step)
                    .find(|t| inside(shape, add(origin, scale(*t, direction))) != start);
                match (got, marched) {
                    (Some(hit), Some(t)) => {
                        assert!((hit.t - t).abs() < 2.0 * step, "{shape:?} {origin:?}");
                        assert_eq!(hit.from_behind, start);
                        hits += 1;
                    }
                    (None, None) => {}
                    // A graze shorter than a marching step may be seen by one and not the other.
                    (Some(hit), None) => assert!(hit.t > 11.0 || grazes(shape, origin, direction)),
                    (None, Some(_)) => assert!(grazes(shape, origin, direction)),
                }
            }
        }
        assert!(hits > 100, "{hits}");
    }

    /// Planes and triangles: a hit lies on the plane (and, for the triangle, inside it by its
    /// barycentric areas), its normal is the face's turned against the ray; a miss of the
    /// triangle has its plane point outside it (or behind the origin).
    #[test]
    fn sheets_are_met_on_their_plane_and_inside_their_edges() {
        let mut rng = Rng(0x0005_4ee7);
        let (a, b, c) = ([-1.0, -0.5, 0.3], [1.2, -0.7, -0.2], [0.1, 1.1, 0.4]);
        let face = normalized(cross(sub(b, a), sub(c, a))).expect("a triangle");
        let area = |p: [f64; 3], q: [f64; 3], r: [f64; 3]| length(cross(sub(q, p), sub(r, p)));
        let whole = area(a, b, c);
        let (mut inside, mut outside) = (0, 0);
        for _ in 0..2000 {
            let origin = rng.vector(4.0);
            let Some(direction) = normalized(sub(rng.vector(1.5), origin)) else {
                continue;
            };
            let plane = Shape::Plane {
                point: a,
                normal: scale(3.0, face),
            };
            let along = dot(face, direction);
            let t_plane = dot(face, sub(a, origin)) / along;
            match plane.intersect(origin, direction, 1e-9) {
                Some(hit) => {
                    assert!((hit.t - t_plane).abs() < 1e-9 * t_plane.abs().max(1.0));
                    assert!(dot(hit.normal, direction) < 0.0);
                    assert!((dot(hit.normal, face).abs() - 1.0).abs() < 1e-12);
                    assert_eq!(hit.from_behind, along > 0.0);
                }
                None => assert!(t_plane <= 1e-9 || along.abs() < 1e-12),
            }
            let triangle = Shape::Triangle { a, b, c };
            let p = add(origin, scale(t_plane, direction));
            let parts = area(p, b, c) + area(a, p, c) + area(a, b, p);
            // Away from the edges by a margin, where rounding cannot decide.
            let clearly_in = parts < whole * (1.0 + 1e-6);
            let clearly_out = parts > whole * (1.0 + 1e-3);
            if let Some(hit) = triangle.intersect(origin, direction, 1e-9) {
                assert!(!clearly_out && t_plane > 0.0);
                assert!((hit.t - t_plane).abs() < 1e-9 * t_plane.abs().max(1.0));
                assert!(dot(hit.normal, direction) < 0.0);
                inside += 1;
            } else {
                assert!(!clearly_in || t_plane <= 1e-9);
                outside += 1;
            }
        }
        assert!(inside > 100 && outside > 100, "{inside} {outside}");
    }

    fn grazes(shape: &Shape, origin: [f64; 3], direction: [f64; 3]) -> bool {
        // Nudged sideways the ray changes its verdict: it passes within a marching step.
        let side = normalized(cross(direction, [0.3, 0.7, 0.1])).unwrap_or([1.0, 0.0, 0.0]);
        [-3e-3, 3e-3].iter().any(|offset| {
            shape
                .intersect(add(origin, scale(*offset, side)), direction, 1e-9)
                .is_some()
                != shape.intersect(origin, direction, 1e-9).is_some()
        })
    }
}
