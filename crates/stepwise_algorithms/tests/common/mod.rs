//! Helpers shared by the algorithm tests: running steppers directly and reference implementations.

#![allow(
    dead_code,
    reason = "each test file uses a different part of the helpers"
)]

pub mod bounds;
pub mod heap;
pub mod visible;

use serde_json::Value;
use stepwise_algorithms::find;
use stepwise_algorithms::raster::Pixel;
use stepwise_core::Stepper;

/// Runs registered algorithm `id` on JSON `input` to its end: its output and its number of steps.
pub fn run_json(id: &str, input: &Value) -> (Value, usize) {
    let algorithm = find(id).expect("registered");
    let mut run = algorithm
        .input(input)
        .and_then(|input| input.start())
        .expect("a valid input");
    let steps = run.total_steps();
    run.seek(steps);
    (run.output(), steps)
}

/// The message algorithm `id` refuses JSON `input` with (read or started), empty if it takes it.
pub fn refusal(id: &str, input: &Value) -> String {
    find(id)
        .expect("registered")
        .input(input)
        .and_then(|input| input.start())
        .err()
        .map(|error| error.to_string())
        .unwrap_or_default()
}

/// Checks that algorithm `id` refuses each input with a message naming exactly its field
/// (``field `rate` ``, ``field `frequencies[0]` ``).
pub fn assert_refusals_name_fields(id: &str, cases: &[(Value, &str)]) {
    for (input, field) in cases {
        let message = refusal(id, input);
        assert!(!message.is_empty(), "{id}: {input} was accepted");
        assert!(
            message.contains(&format!("field `{field}`")),
            "{id}: {input}: {message} (expected field `{field}`)"
        );
    }
}

/// Runs a stepper to the end and returns everything it wrote.
pub fn run_to_end<S: Stepper<Item = Pixel>>(mut stepper: S) -> Vec<Pixel> {
    let mut out = Vec::new();
    while stepper.step(&mut out).is_some() {}
    out
}

/// The lecture script's first-octant line loop, written out independently as the oracle for
/// `0 <= dy <= dx`.
pub fn script_first_octant(x0: i32, y0: i32, x1: i32, y1: i32) -> Vec<Pixel> {
    let (dx, dy) = (x1 - x0, y1 - y0);
    let (mut d, east_increment, northeast_increment) = (2 * dy - dx, 2 * dy, 2 * (dy - dx));
    let (mut x, mut y) = (x0, y0);
    let mut pixels = vec![[x, y]];
    while x < x1 {
        if d <= 0 {
            d += east_increment;
        } else {
            d += northeast_increment;
            y += 1;
        }
        x += 1;
        pixels.push([x, y]);
    }
    pixels
}

/// The script's ellipse in real arithmetic with the corrected start value
/// `d1 = b^2 - a^2 b + a^2 / 4`, one quadrant, plus the walk along the axis that finishes flat
/// ellipses. Returns the first-quadrant points in order.
pub fn corrected_ellipse_quadrant(a: i64, b: i64) -> Vec<[i64; 2]> {
    let (af, bf) = (a as f64, b as f64);
    let (a2, b2) = (af * af, bf * bf);
    let (mut x, mut y) = (0_i64, b);
    let mut points = vec![[x, y]];
    let mut d1 = b2 - a2 * bf + a2 / 4.0;
    while a2 * (y as f64 - 0.5) > b2 * (x as f64 + 1.0) {
        if d1 < 0.0 {
            d1 += b2 * (2.0 * x as f64 + 3.0);
        } else {
            d1 += b2 * (2.0 * x as f64 + 3.0) + a2 * (-2.0 * y as f64 + 2.0);
            y -= 1;
        }
        x += 1;
        points.push([x, y]);
    }
    let (xf, yf) = (x as f64, y as f64);
    let mut d2 = b2 * (xf + 0.5) * (xf + 0.5) + a2 * (yf - 1.0) * (yf - 1.0) - a2 * b2;
    while y > 0 {
        if d2 < 0.0 {
            d2 += b2 * (2.0 * x as f64 + 2.0) + a2 * (-2.0 * y as f64 + 3.0);
            x += 1;
        } else {
            d2 += a2 * (-2.0 * y as f64 + 3.0);
        }
        y -= 1;
        points.push([x, y]);
    }
    while x < a {
        x += 1;
        points.push([x, 0]);
    }
    points
}

/// Whether consecutive pixels are 8-neighbours (and distinct).
pub fn eight_connected(pixels: &[Pixel]) -> bool {
    pixels.windows(2).all(|pair| {
        let (dx, dy) = (
            (pair[1][0] - pair[0][0]).abs(),
            (pair[1][1] - pair[0][1]).abs(),
        );
        dx.max(dy) == 1
    })
}

/// A small deterministic generator (xorshift), so failures reproduce from the seed.
pub struct Rng(pub u64);

impl Rng {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    /// A uniform number in `[lo, hi)`.
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1_u64 << 53) as f64)
    }

    /// A uniform integer in `lo..=hi`.
    pub fn int(&mut self, lo: i64, hi: i64) -> i64 {
        lo + (self.next_u64() % (hi - lo + 1) as u64) as i64
    }
}

/// A random convex polygon over the image `[0, width] x [0, height]`: 3 to 6 vertices on an ellipse
/// (so its projection is convex), on a random tilted plane at a random depth (so z ranges of
/// different polygons overlap often).
pub fn random_polygon(rng: &mut Rng, width: f64, height: f64) -> Vec<[f64; 3]> {
    let count = rng.int(3, 6) as usize;
    let (cx, cy) = (rng.range(0.0, width), rng.range(0.0, height));
    let (rx, ry) = (
        rng.range(width / 10.0, width / 2.5),
        rng.range(height / 10.0, height / 2.5),
    );
    let (z0, gx, gy) = (
        rng.range(1.0, 30.0),
        rng.range(-0.6, 0.6),
        rng.range(-0.6, 0.6),
    );
    let mut angles: Vec<f64> = (0..count)
        .map(|_| rng.range(0.0, std::f64::consts::TAU))
        .collect();
    angles.sort_by(f64::total_cmp);
    angles.dedup_by(|a, b| (*a - *b).abs() < 0.2);
    if angles.len() < 3 {
        angles = vec![0.0, 2.1, 4.2];
    }
    angles
        .iter()
        .map(|a| {
            let (x, y) = (cx + rx * a.cos(), cy + ry * a.sin());
            [x, y, z0 + gx * (x - cx) + gy * (y - cy)]
        })
        .collect()
}

/// The plane `(normal, d)` of a polygon through three of its vertices.
fn plane_of(polygon: &[[f64; 3]]) -> ([f64; 3], f64) {
    let [first, second, third] = [polygon[0], polygon[1], polygon[2]];
    let along = [
        second[0] - first[0],
        second[1] - first[1],
        second[2] - first[2],
    ];
    let across = [
        third[0] - first[0],
        third[1] - first[1],
        third[2] - first[2],
    ];
    let normal = [
        along[1] * across[2] - along[2] * across[1],
        along[2] * across[0] - along[0] * across[2],
        along[0] * across[1] - along[1] * across[0],
    ];
    let d = -(normal[0] * first[0] + normal[1] * first[1] + normal[2] * first[2]);
    (normal, d)
}

/// Whether every vertex of `a` lies strictly on one side of `b`'s plane.
fn one_side_of(a: &[[f64; 3]], b: &[[f64; 3]]) -> bool {
    let (n, d) = plane_of(b);
    let scale = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    let values: Vec<f64> = a
        .iter()
        .map(|p| (n[0] * p[0] + n[1] * p[1] + n[2] * p[2] + d) / scale)
        .collect();
    values.iter().all(|v| *v > 1e-3) || values.iter().all(|v| *v < -1e-3)
}

/// Random scenes of polygons that do not interpenetrate: a new polygon is kept only when, with
/// each earlier one, one of the two lies entirely on one side of the other's plane (a sufficient
/// condition for not interpenetrating).
pub fn random_scene(rng: &mut Rng, count: usize, width: f64, height: f64) -> Vec<Vec<[f64; 3]>> {
    let mut polygons: Vec<Vec<[f64; 3]>> = Vec::new();
    let mut attempts = 0;
    while polygons.len() < count && attempts < count * 200 {
        attempts += 1;
        let candidate = random_polygon(rng, width, height);
        if polygons
            .iter()
            .all(|p| one_side_of(&candidate, p) || one_side_of(p, &candidate))
        {
            polygons.push(candidate);
        }
    }
    polygons
}

/// Three long quads around a triangle, each sloping towards the viewer along its length, so that at
/// every corner the quad ending there is in front of the quad starting there: 0 in front of 1, 1 of
/// 2, 2 of 0, a cyclic overlap no order of whole polygons can draw. Jittered by `rng`.
pub fn cyclic_triple(rng: &mut Rng, width: f64, height: f64) -> Vec<Vec<[f64; 3]>> {
    let center = [
        width / 2.0 + rng.range(-2.0, 2.0),
        height / 2.0 + rng.range(-2.0, 2.0),
    ];
    let radius = width.min(height) * rng.range(0.3, 0.4);
    let turn = rng.range(0.0, std::f64::consts::TAU);
    let corners: Vec<[f64; 2]> = (0..3)
        .map(|i| {
            let a = turn + f64::from(i) * std::f64::consts::TAU / 3.0;
            [center[0] + radius * a.cos(), center[1] + radius * a.sin()]
        })
        .collect();
    let half_width = radius * rng.range(0.12, 0.2);
    let (z_start, z_end) = (rng.range(14.0, 20.0), rng.range(2.0, 6.0));
    (0..3)
        .map(|i| {
            let (a, b) = (corners[i], corners[(i + 1) % 3]);
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let length = (dx * dx + dy * dy).sqrt();
            let (ux, uy) = (dx / length, dy / length);
            let (nx, ny) = (-uy * half_width, ux * half_width);
            // Extend past both corners so neighbouring quads overlap there.
            let extend = half_width * 2.5;
            let start = [a[0] - ux * extend, a[1] - uy * extend];
            let end = [b[0] + ux * extend, b[1] + uy * extend];
            vec![
                [start[0] + nx, start[1] + ny, z_start],
                [start[0] - nx, start[1] - ny, z_start],
                [end[0] - nx, end[1] - ny, z_end],
                [end[0] + nx, end[1] + ny, z_end],
            ]
        })
        .collect()
}
