//! Helpers shared by the algorithm tests: running steppers directly and reference implementations.

#![allow(
    dead_code,
    reason = "each test file uses a different part of the helpers"
)]

use stepwise_algorithms::raster::Pixel;
use stepwise_core::Stepper;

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
