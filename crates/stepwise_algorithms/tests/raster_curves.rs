//! The circle variants against each other and against the script's algorithm written out here,
//! with completeness per octant; the ellipse against the corrected script algorithm.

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

/// The script's midpoint circle (6.2, integer form: h = 1 - R, h < 0 chooses E, otherwise SE),
/// written independently of the crate: the second octant from (0, R) while x < y, each point
/// mirrored eightfold about the centre.
fn script_circle(center: [i64; 2], radius: i64) -> BTreeSet<[i64; 2]> {
    let mut pixels = BTreeSet::new();
    let mut put = |x: i64, y: i64| {
        for (px, py) in [
            (x, y),
            (y, x),
            (y, -x),
            (x, -y),
            (-x, -y),
            (-y, -x),
            (-y, x),
            (-x, y),
        ] {
            pixels.insert([center[0] + px, center[1] + py]);
        }
    };
    let (mut x, mut y, mut h) = (0, radius, 1 - radius);
    put(x, y);
    while y > x {
        if h < 0 {
            h += 2 * x + 3;
        } else {
            h += 2 * (x - y) + 5;
            y -= 1;
        }
        x += 1;
        put(x, y);
    }
    pixels
}

#[test]
fn every_variant_equals_the_script_algorithm_and_is_complete() {
    for radius in 0..=200_i64 {
        let expected = script_circle([3, -4], radius);
        for variant in [
            CircleVariant::Float,
            CircleVariant::Integer,
            CircleVariant::SecondOrder,
        ] {
            let pixels: BTreeSet<[i64; 2]> = circle([3, -4], radius, variant)
                .into_iter()
                .map(|[x, y]| [i64::from(x), i64::from(y)])
                .collect();
            assert_eq!(pixels, expected, "R = {radius}, {variant:?}");
        }
        // Complete: in the second octant (0 <= x <= y) one pixel per column from x = 0 to the
        // diagonal, and every pixel 8-connected to the next.
        let octant: Vec<[i64; 2]> = expected
            .iter()
            .map(|[x, y]| [x - 3, y + 4])
            .filter(|[x, y]| 0 <= *x && x <= y)
            .collect();
        let columns: BTreeSet<i64> = octant.iter().map(|[x, _]| *x).collect();
        assert_eq!(
            columns.len(),
            octant.len(),
            "R = {radius}: one pixel per column"
        );
        let last = columns.iter().max().copied().unwrap_or(0);
        assert_eq!(
            columns,
            (0..=last).collect(),
            "R = {radius}: no column skipped"
        );
        // The octant ends at the diagonal: its last pixel is within one step of x = y.
        let end = octant.iter().find(|[x, _]| *x == last).expect("a pixel");
        assert!(end[1] - end[0] <= 1, "R = {radius}: stops at {end:?}");
        let mut sorted = octant.clone();
        sorted.sort_unstable();
        for pair in sorted.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            assert!(
                (a[0] - b[0]).abs() <= 1 && (a[1] - b[1]).abs() <= 1,
                "R = {radius}: {a:?} and {b:?} are not neighbours"
            );
        }
        if radius > 0 {
            // Eight octants of that many pixels, less the ones they share on the axes and
            // diagonals: a circle of four pixels cannot pass.
            assert!(expected.len() >= 4 * octant.len(), "R = {radius}");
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

/// At every step of every circle variant, a filled "current" cell is a pixel already written: the
/// position about to be plotted is drawn as an outline until its points are written.
#[test]
fn the_circles_current_pixel_is_filled_only_once_written() {
    use stepwise_core::{Role, Shape, Stepper as _};
    for variant in [
        CircleVariant::Float,
        CircleVariant::Integer,
        CircleVariant::SecondOrder,
    ] {
        let mut stepper = CircleStepper::new(&CircleInput {
            center: [2, 1],
            radius: 9,
            variant,
        });
        let mut items = Vec::new();
        let mut outlined_steps = 0;
        let mut filled_steps = 0;
        loop {
            let scene = stepper.scene(&items);
            let written: BTreeSet<[i64; 2]> =
                items.iter().map(|p: &Pixel| p.map(i64::from)).collect();
            for shape in &scene.shapes {
                if let Shape::Cells {
                    cells,
                    role: Role::Current,
                } = shape
                {
                    filled_steps += 1;
                    for cell in cells {
                        assert!(
                            written.contains(cell),
                            "{variant:?}: {cell:?} filled before written"
                        );
                    }
                }
            }
            if scene.shapes.iter().any(|shape| {
                matches!(
                    shape,
                    Shape::Segment {
                        role: Role::Current,
                        ..
                    }
                )
            }) {
                outlined_steps += 1;
            }
            if stepper.step(&mut items).is_none() {
                break;
            }
        }
        assert!(
            filled_steps > 0 && outlined_steps > 0,
            "{filled_steps} {outlined_steps}"
        );
    }
}
