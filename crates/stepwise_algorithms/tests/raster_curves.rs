//! The circle variants against each other and the ellipse against the corrected script algorithm.

mod common;

use std::collections::BTreeSet;

use common::{corrected_ellipse_quadrant, run_to_end};
use stepwise_algorithms::raster::{
    Pixel,
    midpoint_circle::{CircleInput, CircleStepper, CircleVariant},
    midpoint_ellipse::{EllipseInput, EllipseStepper},
};

fn circle(center: [i64; 2], radius: i64, variant: CircleVariant) -> Vec<Pixel> {
    run_to_end(CircleStepper::new(&CircleInput {
        center,
        radius,
        variant,
    }))
}

#[test]
fn the_three_circle_variants_write_identical_pixels() {
    for radius in 0..=200 {
        let float = circle([3, -4], radius, CircleVariant::Float);
        assert_eq!(
            float,
            circle([3, -4], radius, CircleVariant::Integer),
            "R = {radius}"
        );
        assert_eq!(
            float,
            circle([3, -4], radius, CircleVariant::SecondOrder),
            "R = {radius}"
        );
    }
}

#[test]
fn circle_pixels_lie_near_the_circle_and_are_symmetric() {
    for radius in 0..=200_i64 {
        let pixels: BTreeSet<Pixel> = circle([0, 0], radius, CircleVariant::Integer)
            .into_iter()
            .collect();
        for &[x, y] in &pixels {
            let distance = f64::from(x).hypot(f64::from(y));
            assert!(
                (distance - radius as f64).abs() <= 0.5 + 1e-9,
                "R = {radius}: ({x}, {y})"
            );
            for mirror in [[y, x], [-x, y], [x, -y]] {
                assert!(
                    pixels.contains(&mirror),
                    "R = {radius}: mirror of ({x}, {y})"
                );
            }
        }
        let r = i32::try_from(radius).expect("small");
        for extreme in [[r, 0], [0, r], [-r, 0], [0, -r]] {
            assert!(pixels.contains(&extreme), "R = {radius}: {extreme:?}");
        }
    }
}

#[test]
fn circle_of_radius_zero_is_its_centre() {
    let pixels: BTreeSet<Pixel> = circle([5, 6], 0, CircleVariant::Float)
        .into_iter()
        .collect();
    assert_eq!(pixels, BTreeSet::from([[5, 6]]));
}

fn ellipse(center: [i64; 2], a: i64, b: i64) -> Vec<Pixel> {
    run_to_end(EllipseStepper::new(&EllipseInput { center, a, b }))
}

#[test]
fn ellipse_matches_the_corrected_script_algorithm() {
    for a in 0..=40 {
        for b in 0..=40 {
            let ours = ellipse([0, 0], a, b);
            // EllipsePoints writes (x, y), (x, -y), (-x, -y), (-x, y) for each quadrant point.
            let expected: Vec<Pixel> = corrected_ellipse_quadrant(a, b)
                .into_iter()
                .flat_map(|[x, y]| {
                    let (x, y) = (
                        i32::try_from(x).expect("small"),
                        i32::try_from(y).expect("small"),
                    );
                    [[x, y], [x, -y], [-x, -y], [-x, y]]
                })
                .collect();
            assert_eq!(ours, expected, "a = {a}, b = {b}");
        }
    }
}

#[test]
fn ellipses_reach_their_vertices_and_stay_connected() {
    for a in 0..=40_i32 {
        for b in 0..=40_i32 {
            let pixels = ellipse([0, 0], i64::from(a), i64::from(b));
            let set: BTreeSet<Pixel> = pixels.iter().copied().collect();
            for vertex in [[a, 0], [-a, 0], [0, b], [0, -b]] {
                assert!(set.contains(&vertex), "a = {a}, b = {b}: {vertex:?}");
            }
            // The first-quadrant walk (every fourth pixel) is 8-connected.
            let quadrant: Vec<Pixel> = pixels.iter().step_by(4).copied().collect();
            assert!(
                quadrant
                    .windows(2)
                    .all(|w| (w[1][0] - w[0][0]).abs().max((w[1][1] - w[0][1]).abs()) == 1),
                "a = {a}, b = {b}: {quadrant:?}"
            );
        }
    }
}

#[test]
fn ellipse_with_equal_axes_is_close_to_the_circle() {
    // Not identical (the region switch differs from the circle's octant), but every pixel is within
    // half a pixel of the true circle.
    for r in 1..=60_i32 {
        for [x, y] in ellipse([0, 0], i64::from(r), i64::from(r)) {
            let distance = f64::from(x).hypot(f64::from(y));
            assert!(
                (distance - f64::from(r)).abs() <= 0.5 + 1e-9,
                "r = {r}: ({x}, {y})"
            );
        }
    }
}

#[test]
fn huge_ellipse_decisions_are_exact() {
    // a^2 b^2 needs 80 bits here; a run must neither overflow nor lose the vertices.
    let pixels = ellipse([0, 0], 1 << 20, 3);
    assert!(pixels.contains(&[1 << 20, 0]));
    assert!(pixels.contains(&[0, 3]));
}
