//! Adaptive supersampling (11.3.4) against the script's example, written out here from its text
//! and Fig. 11.12: the rays A to R at their places, the pairs compared in its order, the pairs
//! that differ, and its final formula, both as text and evaluated by hand; and on scenes: weights
//! that sum to 1 and reproduce the colour, a uniform pixel that needs five rays, and refusals.

#![allow(
    clippy::float_cmp,
    reason = "ray positions are binary fractions of the pixel, and outputs are copies: exact"
)]
#![allow(
    clippy::needless_range_loop,
    reason = "a channel index runs over several colours at once"
)]

mod common;

use common::{refusal, run_json};
use serde_json::{Value, json};
use stepwise_algorithms::aa::adaptive::{
    AdaptiveInput, CORNERS, Event, SCRIPT_RAYS, formula, walk, weights,
};
use stepwise_algorithms::find;

/// The algorithm these tests run.
const ID: &str = "aa.adaptive";

/// The script's rays in the pixel (x to the right, y down as the figure is drawn).
const FIGURE: [(&str, [f64; 2]); 16] = [
    ("A", [0.0, 0.0]),
    ("B", [1.0, 0.0]),
    ("C", [1.0, 1.0]),
    ("D", [0.0, 1.0]),
    ("E", [0.5, 0.5]),
    ("F", [0.5, 0.0]),
    ("G", [0.75, 0.25]),
    ("H", [1.0, 0.5]),
    ("J", [0.5, 0.25]),
    ("K", [0.625, 0.375]),
    ("L", [0.75, 0.5]),
    ("M", [0.75, 0.75]),
    ("N", [0.5, 1.0]),
    ("P", [1.0, 0.75]),
    ("Q", [0.875, 0.875]),
    ("R", [0.75, 1.0]),
];

#[test]
fn the_scripts_walk_traces_a_to_r_compares_its_pairs_and_gives_its_formula() {
    let record = walk(&AdaptiveInput::script()).expect("valid");
    let names: Vec<&str> = record.rays.iter().map(|r| r.name.as_str()).collect();
    assert_eq!(names, FIGURE.map(|(name, _)| name));
    for (ray, (name, [x, y_down])) in record.rays.iter().zip(FIGURE) {
        // Pixel (0, 0) spans -1/2 ..= 1/2; the figure's y runs down.
        assert_eq!(ray.at, [x - 0.5, 0.5 - y_down], "ray {name}");
    }
    let pair = |region: usize, corner: usize| {
        let r = &record.regions[region];
        format!(
            "{}{}",
            record.rays[r.corners[corner]].name, record.rays[r.centre].name
        )
    };
    let compared: Vec<(String, bool)> = record
        .events
        .iter()
        .filter_map(|event| match event {
            Event::Compare {
                region,
                corner,
                alike,
                ..
            } => Some((pair(*region, *corner), *alike)),
            _ => None,
        })
        .collect();
    let order: Vec<&str> = compared.iter().map(|(p, _)| p.as_str()).collect();
    assert_eq!(
        order,
        [
            "AE", "BE", "CE", "DE", "FG", "BG", "HG", "EG", "JK", "GK", "LK", "EK", "EM", "HM",
            "CM", "NM", "MQ", "PQ", "CQ", "RQ"
        ]
    );
    let differing: Vec<&str> = compared
        .iter()
        .filter(|(_, alike)| !alike)
        .map(|(p, _)| p.as_str())
        .collect();
    assert_eq!(differing, ["BE", "CE", "EG", "CM"]);
    assert_eq!(
        formula(&record, 0),
        "1/4 ((A+E)/2 + (D+E)/2 + 1/4 [(F+G)/2 + (B+G)/2 + (H+G)/2 + 1/4 {(J+K)/2 + (G+K)/2 + \
         (L+K)/2 + (E+K)/2}] + 1/4 [(E+M)/2 + (H+M)/2 + (N+M)/2 + 1/4 {(M+Q)/2 + (P+Q)/2 + \
         (C+Q)/2 + (R+Q)/2}])"
    );
    // The formula evaluated by hand with the preset's grey levels.
    let level = |name: &str| {
        SCRIPT_RAYS
            .iter()
            .find(|(n, _, _)| *n == name)
            .map(|(_, _, level)| *level)
            .expect("a ray of the script")
    };
    let pair_mean = |a: &str, b: &str| f64::midpoint(level(a), level(b));
    let jk =
        (pair_mean("J", "K") + pair_mean("G", "K") + pair_mean("L", "K") + pair_mean("E", "K"))
            / 4.0;
    let mq =
        (pair_mean("M", "Q") + pair_mean("P", "Q") + pair_mean("C", "Q") + pair_mean("R", "Q"))
            / 4.0;
    let bg = (pair_mean("F", "G") + pair_mean("B", "G") + pair_mean("H", "G") + jk) / 4.0;
    let cm = (pair_mean("E", "M") + pair_mean("H", "M") + pair_mean("N", "M") + mq) / 4.0;
    let pixel = (pair_mean("A", "E") + pair_mean("D", "E") + bg + cm) / 4.0;
    let output = run_json(
        ID,
        &serde_json::to_value(AdaptiveInput::script()).expect("json"),
    )
    .0;
    let color: Vec<f64> = serde_json::from_value(output["color"].clone()).expect("rgb");
    for channel in color {
        assert!((channel - pixel).abs() < 1e-12, "{channel} against {pixel}");
    }
    let rays = output["rays"].as_array().expect("rays");
    assert_eq!(rays.len(), 16);
    assert_eq!(rays[0]["name"], "A");
    assert_eq!(rays[0]["at"], json!([-0.5, 0.5]));
    assert_eq!(CORNERS[0], "top left");
}

fn scene_input(pixel: [f64; 2], threshold: f64, max_depth: u32) -> AdaptiveInput {
    AdaptiveInput {
        pixel,
        threshold,
        max_depth,
        ..stepwise_algorithms::aa::adaptive::presets::sphere_edge()
    }
}

#[test]
fn weights_sum_to_one_and_reproduce_the_colour_on_every_pixel() {
    let mut subdivided = 0;
    for y in 0..12 {
        for x in 0..16 {
            let input = scene_input([f64::from(x), f64::from(y)], 0.1, 3);
            let record = walk(&input).expect("valid");
            let weights = weights(&record);
            assert!((weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
            let mut color = [0.0; 3];
            for (ray, weight) in record.rays.iter().zip(&weights) {
                assert!((ray.at[0] - f64::from(x)).abs() <= 0.5);
                assert!((ray.at[1] - f64::from(y)).abs() <= 0.5);
                for c in 0..3 {
                    color[c] += weight * ray.color[c];
                }
            }
            let pixel = record.regions[0].color;
            for c in 0..3 {
                assert!((color[c] - pixel[c]).abs() < 1e-12, "pixel ({x}, {y})");
            }
            if record.rays.len() > 5 {
                subdivided += 1;
            } else {
                // Nothing subdivided: (A + B + C + D) / 8 + E / 2.
                let r = &record.rays;
                for c in 0..3 {
                    let mean = (r[0].color[c] + r[1].color[c] + r[2].color[c] + r[3].color[c])
                        / 8.0
                        + r[4].color[c] / 2.0;
                    assert!((mean - pixel[c]).abs() < 1e-12);
                }
            }
        }
    }
    assert!(subdivided > 5, "only {subdivided} pixels subdivided");
}

#[test]
fn a_lower_threshold_or_a_deeper_limit_never_traces_fewer_rays() {
    for pixel in [[5.0, 7.0], [8.0, 4.0], [3.0, 2.0]] {
        let rays = |threshold, depth| {
            walk(&scene_input(pixel, threshold, depth))
                .expect("valid")
                .rays
                .len()
        };
        assert_eq!(rays(0.0, 0), 5);
        assert!(rays(0.05, 3) >= rays(0.3, 3));
        assert!(rays(0.05, 3) >= rays(0.05, 1));
        assert_eq!(rays(1.0, 3), 5, "nothing differs by more than 1");
    }
}

#[test]
fn bad_inputs_name_their_field() {
    let script = serde_json::to_value(AdaptiveInput::script()).expect("json");
    let with = |key: &str, value: Value| {
        let mut input = script.clone();
        input[key] = value;
        input
    };
    assert!(refusal(ID, &with("threshold", json!(2))).contains("`threshold`"));
    assert!(refusal(ID, &with("max_depth", json!(9))).contains("`max_depth`"));
    assert!(refusal(ID, &with("pixel", json!([1, 0]))).contains("`pixel`"));
    let mut neither = script.clone();
    neither.as_object_mut().expect("an object").remove("preset");
    assert!(refusal(ID, &neither).contains("`scene`"));
    let both = with(
        "scene",
        serde_json::to_value(stepwise_algorithms::ray::world::scenes::spheres_on_a_floor())
            .expect("json"),
    );
    assert!(refusal(ID, &both).contains("`preset`"));
}

#[test]
fn supersampling_takes_the_mean_of_five_rays_with_corners_shared() {
    use stepwise_algorithms::aa::color_at;
    use stepwise_algorithms::aa::supersample::{SupersampleInput, supersampled};
    let input = SupersampleInput {
        width: 8,
        height: 6,
        ..SupersampleInput::example()
    };
    let image = supersampled(&input);
    assert_eq!(image.corner_rays, 9 * 7);
    let mut differing = 0;
    for y in 0..6u32 {
        for x in 0..8u32 {
            let (cx, cy) = (f64::from(x), f64::from(y));
            let rays = [
                [cx - 0.5, cy + 0.5],
                [cx + 0.5, cy + 0.5],
                [cx + 0.5, cy - 0.5],
                [cx - 0.5, cy - 0.5],
                [cx, cy],
            ]
            .map(|at| color_at(&input.scene, [8, 6], at));
            let index = (y * 8 + x) as usize;
            for c in 0..3 {
                let mean = rays.iter().map(|r| r[c]).sum::<f64>() / 5.0;
                assert!((image.colors[index][c] - mean).abs() < 1e-12);
            }
            if (0..3).any(|c| (image.colors[index][c] - rays[4][c]).abs() > 0.01) {
                differing += 1;
            }
        }
    }
    assert!(
        differing > 3,
        "only {differing} pixels differ from their centre ray"
    );
    let algorithm = find("aa.supersample").expect("registered");
    let mut run = algorithm
        .input(&serde_json::to_value(&input).expect("json"))
        .and_then(|input| input.start())
        .expect("valid");
    assert_eq!(run.total_steps(), 2 + 2 * 48);
    run.seek(run.total_steps());
    let rows: Vec<Vec<[f64; 3]>> =
        serde_json::from_value(run.output()["image"].clone()).expect("rows");
    assert_eq!(rows[0][0], image.colors[0]);
    assert_eq!(rows[5][7], image.colors[47]);
}
