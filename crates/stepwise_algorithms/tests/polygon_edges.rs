//! The left-edge walker against the exact ceiling and the script's loop, and the convexity test.

use stepwise_algorithms::polygon::{
    PolygonInput, convexity::ConvexityStepper, left_edge_scan::LeftEdgeStepper, presets,
};
use stepwise_algorithms::raster::LineInput;
use stepwise_core::Stepper;

fn left_scan(from: [i64; 2], to: [i64; 2]) -> Vec<[i32; 2]> {
    let mut stepper = LeftEdgeStepper::new(&LineInput { from, to });
    let mut out = Vec::new();
    while stepper.step(&mut out).is_some() {}
    out
}

/// The script's `LeftEdgeScan` for 0 <= num <= denom, with its slips mended (see errata).
fn script_left_scan(xmin: i32, ymin: i32, xmax: i32, ymax: i32) -> Vec<[i32; 2]> {
    let (mut x, num, denom) = (xmin, xmax - xmin, ymax - ymin);
    let mut inc = denom;
    let mut out = Vec::new();
    for y in ymin..=ymax {
        out.push([x, y]);
        inc += num;
        if inc > denom {
            x += 1;
            inc -= denom;
        }
    }
    out
}

#[test]
fn left_edges_take_the_ceiling_of_the_exact_x_on_every_scanline() {
    for dx in -30_i64..=30 {
        for dy in 1_i64..=30 {
            let pixels = left_scan([5, -3], [5 + dx, -3 + dy]);
            assert_eq!(pixels.len() as i64, dy + 1);
            for (k, [x, y]) in pixels.iter().enumerate() {
                let k = k as i64;
                // ceil(5 + k dx / dy) in integers
                let exact = 5 + (k * dx).div_euclid(dy) + i64::from((k * dx).rem_euclid(dy) != 0);
                assert_eq!(
                    (i64::from(*x), i64::from(*y)),
                    (exact, -3 + k),
                    "edge ({dx}, {dy}) row {k}"
                );
            }
        }
    }
}

#[test]
fn steep_right_leaning_edges_match_the_scripts_loop() {
    for dx in 0..=20 {
        for dy in dx.max(1)..=20 {
            assert_eq!(
                left_scan([0, 0], [dx, dy]),
                script_left_scan(0, 0, dx as i32, dy as i32),
                "({dx}, {dy})"
            );
        }
    }
}

fn verdict(vertices: &[[f64; 2]]) -> serde_json::Value {
    let algorithm = stepwise_algorithms::find("polygon.convexity").expect("registered");
    let mut run = algorithm
        .start(&serde_json::json!({ "vertices": vertices }))
        .expect("valid");
    run.seek(run.total_steps());
    run.output()
}

#[test]
fn convexity_of_the_presets() {
    assert_eq!(verdict(&presets::concave())["kind"], "concave");
    assert_eq!(verdict(&presets::star())["kind"], "concave");
    assert_eq!(
        verdict(&[[0.0, 0.0], [3.0, 0.0], [3.0, 1.0], [0.0, 1.0]])["kind"],
        "convex"
    );
    // A vertex on a straight stretch keeps a convex polygon convex.
    assert_eq!(
        verdict(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [2.0, 2.0]])["kind"],
        "convex"
    );
    assert_eq!(
        verdict(&[[0.0, 0.0], [1.0, 1.0], [3.0, 3.0]])["kind"],
        "collinear"
    );
}

#[test]
fn convexity_steps_one_vertex_at_a_time_then_tests_in_order() {
    let exact = PolygonInput::single(presets::concave())
        .to_exact()
        .expect("valid");
    let mut stepper = ConvexityStepper::new(exact[0].clone());
    let mut out = Vec::new();
    let mut lines = Vec::new();
    while let Some(event) = stepper.step(&mut out) {
        lines.push(event.line);
    }
    // Six cross products, then "all zero?" (no), then "both signs?" (yes: concave).
    assert_eq!(lines, [0, 0, 0, 0, 0, 0, 1, 2]);
}
