//! Properties of the line algorithms over every line vector of [-100, 100]^2 (so every line between
//! points of [-50, 50]^2, since the pixels relative to `from` depend only on `to - from`), the
//! script's first-octant algorithm as the oracle, and `line_drawing` as an independent peer.

mod common;

use common::{eight_connected, run_to_end, script_first_octant};
use proptest::prelude::*;
use stepwise_algorithms::raster::{LineInput, Pixel, bresenham::BresenhamStepper, dda::DdaStepper};

const REACH: i64 = 100;

fn bresenham(from: [i64; 2], to: [i64; 2]) -> Vec<Pixel> {
    run_to_end(BresenhamStepper::new(&LineInput { from, to }))
}

fn dda(from: [i64; 2], to: [i64; 2]) -> Vec<Pixel> {
    run_to_end(DdaStepper::new(&LineInput { from, to }))
}

fn as_pixel(p: [i64; 2]) -> Pixel {
    [
        i32::try_from(p[0]).expect("small"),
        i32::try_from(p[1]).expect("small"),
    ]
}

/// Checks the shape every line algorithm must have: it starts at `from`, ends at `to`, has
/// max(|dx|, |dy|) + 1 pixels, and is 8-connected.
fn check_line_shape(name: &str, from: [i64; 2], to: [i64; 2], pixels: &[Pixel]) {
    let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
    let expected_len = usize::try_from(dx.abs().max(dy.abs()) + 1).expect("small");
    assert_eq!(
        pixels.len(),
        expected_len,
        "{name} {from:?}->{to:?}: pixel count"
    );
    assert_eq!(
        pixels.first(),
        Some(&as_pixel(from)),
        "{name} {from:?}->{to:?}: start"
    );
    assert_eq!(
        pixels.last(),
        Some(&as_pixel(to)),
        "{name} {from:?}->{to:?}: end"
    );
    assert!(
        eight_connected(pixels),
        "{name} {from:?}->{to:?}: not 8-connected: {pixels:?}"
    );
}

/// Whether the midpoint of some column lies exactly on the line, so that the tie rule decides.
fn has_tie(dx: i64, dy: i64) -> bool {
    let (major, minor) = (dx.abs().max(dy.abs()), dx.abs().min(dy.abs()));
    (1..major).any(|k| (2 * minor * k) % major == 0 && ((2 * minor * k) / major) % 2 == 1)
}

#[test]
fn bresenham_lines_have_the_right_shape_in_every_octant() {
    for dx in -REACH..=REACH {
        for dy in -REACH..=REACH {
            let to = [dx, dy];
            check_line_shape("bresenham", [0, 0], to, &bresenham([0, 0], to));
        }
    }
}

#[test]
fn bresenham_first_octant_is_the_scripts_algorithm() {
    for dx in 0..=REACH {
        for dy in 0..=dx {
            let ours = bresenham([-50, -50], [-50 + dx, -50 + dy]);
            let script = script_first_octant(-50, -50, -50 + dx as i32, -50 + dy as i32);
            assert_eq!(ours, script, "line (-50, -50) + ({dx}, {dy})");
        }
    }
}

#[test]
fn bresenham_picks_the_nearest_pixel_in_every_column() {
    for dx in -REACH..=REACH {
        for dy in -REACH..=REACH {
            let pixels = bresenham([0, 0], [dx, dy]);
            let x_major = dx.abs() >= dy.abs();
            for p in &pixels {
                let (u, v) = if x_major { (p[0], p[1]) } else { (p[1], p[0]) };
                let (du, dv) = if x_major { (dx, dy) } else { (dy, dx) };
                // |v - dv/du * u| <= 1/2, in integers: |2 (v du - dv u)| <= |du|.
                if du != 0 {
                    let error = 2 * (i64::from(v) * du - dv * i64::from(u));
                    assert!(
                        error.abs() <= du.abs(),
                        "({dx}, {dy}): pixel {p:?} is not nearest"
                    );
                }
            }
        }
    }
}

#[test]
fn bresenham_agrees_with_line_drawing_except_at_ties() {
    // line_drawing's Midpoint takes NE on a tie where the script takes E; everywhere else the
    // nearest pixel is unique and the two must agree.
    let mut tie_lines = 0;
    for dx in -REACH..=REACH {
        for dy in -REACH..=REACH {
            let ours = bresenham([0, 0], [dx, dy]);
            let peer: Vec<Pixel> =
                line_drawing::Midpoint::<f64, i32>::new((0.0, 0.0), (dx as f64, dy as f64))
                    .map(|(x, y)| [x, y])
                    .collect();
            if has_tie(dx, dy) {
                tie_lines += 1;
                assert_eq!(ours.len(), peer.len());
            } else {
                assert_eq!(ours, peer, "line (0, 0) -> ({dx}, {dy})");
            }
        }
    }
    assert!(tie_lines > 0, "the tie case was exercised");
}

#[test]
fn one_pixel_lines() {
    for algorithm in [bresenham, dda] {
        assert_eq!(algorithm([7, -3], [7, -3]), vec![[7, -3]]);
    }
}

#[test]
fn dda_lines_have_the_right_shape_and_stay_within_half_a_pixel() {
    for dx in -REACH..=REACH {
        for dy in -REACH..=REACH {
            let to = [dx, dy];
            let pixels = dda([0, 0], to);
            check_line_shape("dda", [0, 0], to, &pixels);
            let x_major = dy.abs() <= dx.abs();
            let (du, dv) = if x_major { (dx, dy) } else { (dy, dx) };
            for p in &pixels {
                let (u, v) = if x_major { (p[0], p[1]) } else { (p[1], p[0]) };
                if du != 0 {
                    let exact = dv as f64 / du as f64 * f64::from(u);
                    assert!(
                        (f64::from(v) - exact).abs() <= 0.5 + 1e-9,
                        "({dx}, {dy}): {p:?}"
                    );
                }
            }
        }
    }
}

proptest! {
    /// Bresenham works on integer differences only, so moving both endpoints moves the pixels.
    /// (The DDA is not: rounding half away from zero treats y = -0.5 and y = 0.5 differently.)
    #[test]
    fn bresenham_is_translation_invariant(
        from in prop::array::uniform2(-1000_i64..1000),
        delta in prop::array::uniform2(-60_i64..60),
    ) {
        let to = [from[0] + delta[0], from[1] + delta[1]];
        let moved: Vec<Pixel> = bresenham([0, 0], delta)
            .into_iter()
            .map(|[x, y]| [x + from[0] as i32, y + from[1] as i32])
            .collect();
        prop_assert_eq!(bresenham(from, to), moved);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    #[test]
    fn long_lines_keep_their_shape(
        from in prop::array::uniform2(-(1_i64 << 20)..(1 << 20)),
        to in prop::array::uniform2(-(1_i64 << 20)..(1 << 20)),
    ) {
        // Long lines are slow in debug builds; checking a few covers large coordinates.
        let pixels = bresenham(from, to);
        check_line_shape("bresenham", from, to, &pixels);
    }
}

/// Bresenham's `run` executes whole loop passes at once; after any number of steps, and in chunks of
/// any size, its state, pixels and milestone levels must be those of single steps.
#[test]
fn fused_runs_match_single_steps() {
    use stepwise_core::{Milestone, Stepper};
    for (from, to) in [
        ([0, 0], [11, 4]),
        ([3, 4], [-2, -7]),
        ([5, 5], [5, 5]),
        ([-9, 2], [20, -3]),
    ] {
        let input = LineInput { from, to };
        let mut single = BresenhamStepper::new(&input);
        let mut single_pixels = Vec::new();
        let mut single_levels = Vec::new();
        let mut states = vec![single.clone()];
        while let Some(event) = single.step(&mut single_pixels) {
            single_levels.push(event.milestone);
            states.push(single.clone());
        }
        for chunk in 1..=7 {
            let mut fused = BresenhamStepper::new(&input);
            let mut pixels = Vec::new();
            let mut levels: Vec<Milestone> = Vec::new();
            let mut steps = 0;
            loop {
                let ran = fused.run(&mut pixels, chunk, &mut |level| levels.push(level));
                steps += ran;
                assert_eq!(
                    fused, states[steps],
                    "{from:?}->{to:?}, chunks of {chunk}, after {steps}"
                );
                if ran < chunk {
                    break;
                }
            }
            assert_eq!(pixels, single_pixels);
            assert_eq!(levels, single_levels);
        }
    }
}

/// A variable shows "?" until the step that assigns it has run (the hall test saw dx = 11 and
/// d = 0 at step 0).
#[test]
fn bresenham_variables_are_unknown_until_assigned() {
    let algorithm = stepwise_algorithms::find("line.bresenham").expect("registered");
    let mut run = algorithm
        .start(&serde_json::json!({"from": [0, 0], "to": [11, 4]}))
        .expect("valid");
    let value = |run: &dyn stepwise_core::Run, name: &str| {
        run.info()
            .vars
            .iter()
            .find(|var| var.name == name)
            .map(|var| var.value.to_string())
    };
    run.seek(0);
    for name in ["dx", "dy", "octant", "d", "incE", "incNE", "x", "y", "x1"] {
        assert_eq!(
            value(run.as_ref(), name).as_deref(),
            Some("?"),
            "{name} at step 0"
        );
    }
    run.seek(1);
    assert_eq!(value(run.as_ref(), "dx").as_deref(), Some("11"));
    assert_eq!(value(run.as_ref(), "d").as_deref(), Some("?"));
    run.seek(run.total_steps());
    let d = value(run.as_ref(), "d").expect("d is listed");
    assert!(d.parse::<i64>().is_ok(), "d = {d} at the end");
    assert_eq!(value(run.as_ref(), "x").as_deref(), Some("11"));
}
