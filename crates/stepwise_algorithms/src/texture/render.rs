//! The pictures beside bump mapping: a unit sphere seen orthographically along -z and lit by
//! chapter 8's model, once with its own normal, once with the normal perturbed by a bump map, and
//! once with its points truly moved by the bump height, whose silhouette is no longer round.
//!
//! The sphere is parametrized as the script's (x = sin θ sin φ, y = cos φ, z = cos θ sin φ) with
//! θ = 2π u round the y axis and φ = π (1 - v), so v grows towards the north pole and
//! N = P_u x P_v points outwards. The bump map repeats twice round the sphere, so that its texels
//! are about as wide as they are high there.

use std::f64::consts::{PI, TAU};
use std::sync::Arc;

use glam::DVec2;
use stepwise_core::{Image, Pixels, Role, Scene, Shape, WorldRect};

use super::bump::{Samples, finite_differences, perturbed_normal};
use super::{Texels, Texture};
use crate::light::model::{Material, PointLight, Specular, evaluate};
use crate::transform::vector::{cross, length, scale, sub};

/// Pixels across each picture.
pub const SIDE: usize = 112;

/// How far the pictures reach from the centre, in radii (room for the displaced silhouette).
const REACH: f64 = 1.25;

/// The three pictures and the bump map they use.
#[derive(Debug, Clone, PartialEq)]
pub struct SphereImages {
    /// Lit with the sphere's own normal.
    pub smooth: Scene,
    /// Lit with the perturbed normal N'.
    pub bumped: Scene,
    /// The points moved by B along the normal, lit with the moved surface's normal.
    pub displaced: Scene,
    /// The bump map in grey (its luminance, of which the heights are made).
    pub map: Arc<Texels>,
}

/// The map in grey, its luminance: what the heights are made of, so that a colour image shows
/// as the heights it gives.
fn luminance(map: &Texels) -> Texels {
    Texels {
        values: map
            .values
            .iter()
            .map(|&[r, g, b]| [0.3 * r + 0.59 * g + 0.11 * b; 3])
            .collect(),
        ..*map
    }
}

/// The bump height B(u, v) on the sphere: `amplitude` where the map is black, 0 where white.
struct Heights {
    map: Arc<Texels>,
    amplitude: f64,
}

impl Heights {
    fn at(&self, u: f64, v: f64) -> f64 {
        let [r, g, b] = self.map.bilinear(2.0 * u, v);
        self.amplitude * (1.0 - (0.3 * r + 0.59 * g + 0.11 * b))
    }

    /// B_u and B_v by (8.35, 8.36) over one texel around (u, v).
    fn slopes(&self, u: f64, v: f64) -> [f64; 2] {
        let du = 1.0 / (2.0 * self.map.width as f64);
        let dv = 1.0 / self.map.height as f64;
        let (u1, u2, v1, v2) = (u - du / 2.0, u + du / 2.0, v - dv / 2.0, v + dv / 2.0);
        finite_differences(&Samples {
            b: [
                self.at(u1, v1),
                self.at(u2, v1),
                self.at(u1, v2),
                self.at(u2, v2),
            ],
            du,
            dv,
        })
    }
}

/// The sphere's point and its tangents P_u, P_v at (u, v).
fn sphere(u: f64, v: f64) -> ([f64; 3], [f64; 3], [f64; 3]) {
    let (theta, phi) = (TAU * u, PI * (1.0 - v));
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = phi.sin_cos();
    (
        [st * sp, cp, ct * sp],
        [TAU * ct * sp, 0.0, -TAU * st * sp],
        [-PI * st * cp, PI * sp, -PI * ct * cp],
    )
}

fn shade(point: [f64; 3], normal: [f64; 3]) -> [f64; 3] {
    let material = Material {
        ka: 0.15,
        kd: 0.75,
        ks: 0.35,
        n: 24.0,
        od: [0.86, 0.78, 0.66],
        os: [1.0, 1.0, 1.0],
    };
    evaluate(
        point,
        normal,
        [0.0, 0.0, 10.0],
        [1.0, 1.0, 1.0],
        &material,
        &[PointLight::white([-4.0, 5.0, 6.0])],
        Specular::Halfway,
    )
    .clamped()
}

/// The three pictures for `bump_map` raised by up to `amplitude`.
pub fn sphere_images(bump_map: &Texture, amplitude: f64) -> SphereImages {
    let heights = Heights {
        map: Arc::new(luminance(&bump_map.texels())),
        amplitude,
    };
    let mut smooth = vec![[0u8; 4]; SIDE * SIDE];
    let mut bumped = smooth.clone();
    for j in 0..SIDE {
        for i in 0..SIDE {
            let [x, y] = pixel_centre(i, j);
            let rest = 1.0 - x * x - y * y;
            if rest < 0.0 {
                continue;
            }
            let point = [x, y, rest.sqrt()];
            let u = (point[0].atan2(point[2]) / TAU).rem_euclid(1.0);
            let v = 1.0 - point[1].clamp(-1.0, 1.0).acos() / PI;
            smooth[j * SIDE + i] = rgba(shade(point, point));
            let (_, pu, pv) = sphere(u, v);
            let normal = if length(cross(pu, pv)) < 1e-9 {
                point
            } else {
                let [bu, bv] = heights.slopes(u, v);
                perturbed_normal(pu, pv, bu, bv)
            };
            bumped[j * SIDE + i] = rgba(shade(point, normal));
        }
    }
    SphereImages {
        smooth: image_panel("smooth: lit with N", smooth),
        bumped: image_panel("bump mapped: lit with N'", bumped),
        displaced: image_panel("displaced: P' = P + B N / |N|", displaced(&heights)),
        map: heights.map,
    }
}

/// The world point (x, y) at the centre of pixel (i, j).
fn pixel_centre(i: usize, j: usize) -> [f64; 2] {
    let to = |k: usize| ((k as f64 + 0.5) / SIDE as f64 * 2.0 - 1.0) * REACH;
    [to(i), to(j)]
}

/// The displaced sphere: a mesh over (u, v) moved by B along the normal, its vertices lit with
/// the moved mesh's normals, drawn with a depth buffer.
fn displaced(heights: &Heights) -> Vec<[u8; 4]> {
    const AROUND: usize = 192;
    const UP: usize = 96;
    let at = |i: usize, j: usize| {
        let (u, v) = (i as f64 / AROUND as f64, j as f64 / UP as f64);
        let (p, _, _) = sphere(u, v);
        scale(1.0 + heights.at(u, v), p)
    };
    let mut points = Vec::with_capacity((AROUND + 1) * (UP + 1));
    for j in 0..=UP {
        for i in 0..=AROUND {
            points.push(at(i, j));
        }
    }
    let index = |i: usize, j: usize| j.min(UP) * (AROUND + 1) + i % (AROUND + 1);
    // The moved surface's normal from its neighbours (across the seam and the poles as well).
    let mut colours = Vec::with_capacity(points.len());
    for j in 0..=UP {
        for i in 0..=AROUND {
            let east = points[index((i + 1) % AROUND, j)];
            let west = points[index((i + AROUND - 1) % AROUND, j)];
            let north = points[index(i, (j + 1).min(UP))];
            let south = points[index(i, j.saturating_sub(1))];
            let mut normal = cross(sub(east, west), sub(north, south));
            if length(normal) < 1e-12 {
                normal = points[index(i, j)];
            }
            colours.push(shade(points[index(i, j)], normal));
        }
    }
    let mut depth = vec![f64::NEG_INFINITY; SIDE * SIDE];
    let mut image = vec![[0u8; 4]; SIDE * SIDE];
    let to_screen = |p: [f64; 3]| {
        let scale = SIDE as f64 / (2.0 * REACH);
        DVec2::new((p[0] + REACH) * scale - 0.5, (p[1] + REACH) * scale - 0.5)
    };
    for j in 0..UP {
        for i in 0..AROUND {
            let quad = [
                index(i, j),
                index(i + 1, j),
                index(i + 1, j + 1),
                index(i, j + 1),
            ];
            for triangle in [[quad[0], quad[1], quad[2]], [quad[0], quad[2], quad[3]]] {
                let corners = triangle.map(|k| (to_screen(points[k]), points[k][2], colours[k]));
                fill_triangle(&corners, &mut depth, &mut image);
            }
        }
    }
    image
}

/// Fills a triangle given in pixel coordinates (pixel (i, j) centred on (i, j)), interpolating
/// depth and colour, keeping the nearest (largest z) sample at each pixel.
fn fill_triangle(corners: &[(DVec2, f64, [f64; 3]); 3], depth: &mut [f64], image: &mut [[u8; 4]]) {
    let [(a, za, ca), (b, zb, cb), (c, zc, cc)] = *corners;
    let area = (b - a).perp_dot(c - a);
    if area.abs() < 1e-12 {
        return;
    }
    let lo = a.min(b).min(c).ceil().max(DVec2::ZERO);
    let hi = a.max(b).max(c).floor().min(DVec2::splat(SIDE as f64 - 1.0));
    if lo.x > hi.x || lo.y > hi.y {
        return;
    }
    #[allow(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "clamped to the picture's pixels above"
    )]
    let (x0, x1, y0, y1) = (lo.x as usize, hi.x as usize, lo.y as usize, hi.y as usize);
    for y in y0..=y1 {
        for x in x0..=x1 {
            let p = DVec2::new(x as f64, y as f64);
            let wa = (b - p).perp_dot(c - p) / area;
            let wb = (c - p).perp_dot(a - p) / area;
            let wc = 1.0 - wa - wb;
            if wa < 0.0 || wb < 0.0 || wc < 0.0 {
                continue;
            }
            let z = wa * za + wb * zb + wc * zc;
            let slot = y * SIDE + x;
            if z > depth[slot] {
                depth[slot] = z;
                let colour = [0, 1, 2].map(|k| wa * ca[k] + wb * cb[k] + wc * cc[k]);
                image[slot] = rgba(colour);
            }
        }
    }
}

use super::rgba_bytes as rgba;

fn image_panel(title: &str, pixels: Vec<[u8; 4]>) -> Scene {
    let side = SIDE as f64;
    let mut scene = Scene::new(WorldRect::from_corners(
        DVec2::new(-0.5, -0.5),
        DVec2::new(side - 0.5, side * 1.08),
    ))
    .titled(title);
    scene.push(Shape::Image(Image::new(
        DVec2::ZERO,
        SIDE,
        SIDE,
        Pixels::Colors(pixels),
    )));
    // The smooth sphere's outline, against which the displaced silhouette is seen.
    let centre = (side - 1.0) / 2.0;
    let radius = side / (2.0 * REACH);
    let circle = (0..=96)
        .map(|k| {
            let a = f64::from(k) * TAU / 96.0;
            DVec2::new(centre + radius * a.cos(), centre + radius * a.sin())
        })
        .collect();
    scene.push(Shape::Polyline {
        points: circle,
        role: Role::Guide,
        dashed: true,
    });
    scene
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sphere_s_normal_from_its_tangents_points_outwards() {
        for (u, v) in [(0.1, 0.3), (0.6, 0.8), (0.35, 0.5)] {
            let (p, pu, pv) = sphere(u, v);
            let n = cross(pu, pv);
            let cosine = crate::transform::vector::dot(n, p) / length(n);
            assert!((cosine - 1.0).abs() < 1e-12, "{u} {v}: {cosine}");
        }
    }

    #[test]
    fn only_the_displaced_sphere_reaches_past_the_smooth_outline() {
        let images = sphere_images(&Texture::Checker(8), 0.15);
        let covered = |scene: &Scene| {
            let Some(Shape::Image(image)) = scene.shapes.first() else {
                return 0;
            };
            let Pixels::Colors(colours) = &image.pixels else {
                return 0;
            };
            colours.iter().filter(|c| c[3] > 0).count()
        };
        let (smooth, bumped, displaced) = (
            covered(&images.smooth),
            covered(&images.bumped),
            covered(&images.displaced),
        );
        assert_eq!(smooth, bumped);
        assert!(displaced > smooth + smooth / 20, "{displaced} vs {smooth}");
    }
}
