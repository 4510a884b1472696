//! The `stepwise` binary's contract: list, describe, run, export, and exit code 2 with one line on
//! stderr for every kind of bad input.

use std::process::{Command, Output};

use serde_json::Value;

fn stepwise(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_stepwise"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn json(output: &Output) -> Value {
    assert!(
        output.status.success(),
        "failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("stdout is JSON")
}

/// Every registered algorithm's id, in the registry's order: the one list of algorithms.
fn ids() -> Vec<&'static str> {
    stepwise_algorithms::registry()
        .iter()
        .map(|algorithm| algorithm.meta().id)
        .collect()
}

#[test]
fn list_shows_every_algorithm_with_its_title() {
    let output = stepwise(&["list"]);
    assert!(output.status.success());
    let text = String::from_utf8(output.stdout).expect("utf-8");
    let ids: Vec<&str> = text
        .lines()
        .map(|line| line.split('\t').next().unwrap_or(""))
        .collect();
    assert_eq!(ids, self::ids());
    assert_eq!(
        ids.len(),
        70,
        "the algorithms of chapters 2 to 8, 10 and 11"
    );
    assert!(
        text.lines()
            .all(|line| line.split('\t').nth(1).is_some_and(|t| !t.is_empty()))
    );
}

#[test]
fn describe_gives_section_example_and_listing() {
    for algorithm in stepwise_algorithms::registry() {
        let meta = algorithm.meta();
        let id = &meta.id;
        let description = json(&stepwise(&["describe", id]));
        assert_eq!(description["id"], *id);
        assert_eq!(description["section"], meta.section);
        // The section lies in the chapter it is grouped under.
        assert!(
            meta.section
                .starts_with(&format!("{}.", meta.chapter.number)),
            "{id}"
        );
        assert_eq!(description["chapter"], meta.chapter.to_string());
        let fields = description["fields"].as_array().expect("fields");
        assert!(!fields.is_empty(), "{id}");
        assert!(
            fields
                .iter()
                .all(|f| f["name"].is_string() && f["kind"].is_string()),
            "{id}"
        );
        assert!(description["title"].as_str().is_some_and(|t| !t.is_empty()));
        assert!(
            description["listing"]
                .as_array()
                .is_some_and(|lines| lines.len() >= 4)
        );
        // The example input runs as given.
        let input = description["example_input"].to_string();
        let report = json(&stepwise(&["run", id, "--input", &input]));
        assert_eq!(report["finished"], true);
    }
}

#[test]
fn every_preset_runs_and_travels_through_its_link() {
    let mut count = 0;
    for algorithm in stepwise_algorithms::registry() {
        let id = algorithm.meta().id;
        let description = json(&stepwise(&["describe", id]));
        let presets = description["presets"].as_array().expect("presets");
        assert_eq!(presets.len(), algorithm.presets().len(), "{id}");
        for preset in presets {
            let input = preset["input"].to_string();
            let direct = json(&stepwise(&["run", id, "--input", &input, "--step", "1"]));
            // The link opens the same input at the same step.
            let link = stepwise(&["link", id, "--input", &input, "--step", "1"]);
            assert!(link.status.success(), "{id}");
            let hash = String::from_utf8(link.stdout).expect("utf-8");
            assert_eq!(hash.lines().count(), 1, "{hash}");
            let via_link = json(&stepwise(&["run", "--link", hash.trim()]));
            assert_eq!(via_link["input"], direct["input"], "{id}: {hash}");
            assert_eq!(via_link["step"], 1, "{hash}");
            assert_eq!(via_link["output"], direct["output"], "{hash}");
            count += 1;
        }
    }
    assert!(count > 80, "{count}");
}

#[test]
fn run_reports_the_scripts_first_octant_line() {
    let report = json(&stepwise(&[
        "run",
        "line.bresenham",
        "--input",
        r#"{"from": [0, 0], "to": [5, 2]}"#,
    ]));
    assert_eq!(report["algorithm"], "line.bresenham");
    assert_eq!(report["input"]["to"], serde_json::json!([5, 2]));
    assert_eq!(report["step"], report["total_steps"]);
    assert_eq!(report["finished"], true);
    assert_eq!(
        report["output"]["pixels"],
        serde_json::json!([[0, 0], [1, 0], [2, 1], [3, 1], [4, 2], [5, 2]])
    );
    assert!(report.get("events").is_none());
}

/// Outputs at increasing steps are prefixes of the final one, and `step` is what was asked for.
#[test]
fn every_step_reports_a_prefix_of_the_final_output() {
    let inputs = [
        ("line.dda", r#"{"from": [3, -2], "to": [-4, 6]}"#),
        ("line.bresenham", r#"{"from": [0, 0], "to": [-7, 3]}"#),
        (
            "circle.midpoint",
            r#"{"center": [2, 2], "radius": 4, "variant": "integer"}"#,
        ),
        ("ellipse.midpoint", r#"{"center": [0, 0], "a": 5, "b": 2}"#),
        (
            "polygon.scanline",
            r#"{"vertices": [[0, 0], [6, 1], [3, 5.5]]}"#,
        ),
        (
            "polygon.parity_fill",
            r#"{"polygons": [[[0, 0], [4, 0], [2, 3]], [[5, 0], [8, 1], [6, 2]]]}"#,
        ),
        ("edge.left_scan", r#"{"from": [1, 0], "to": [-3, 7]}"#),
    ];
    for (id, input) in inputs {
        let last = json(&stepwise(&["run", id, "--input", input]));
        let total = last["total_steps"].as_u64().expect("a count");
        let final_pixels = last["output"]["pixels"].as_array().expect("pixels").clone();
        let mut previous_len = 0;
        for step in 0..=total {
            let report = json(&stepwise(&[
                "run",
                id,
                "--input",
                input,
                "--step",
                &step.to_string(),
            ]));
            assert_eq!(report["step"], step, "{id}");
            assert_eq!(report["finished"], step == total, "{id}");
            let pixels = report["output"]["pixels"].as_array().expect("pixels");
            assert!(
                pixels.len() >= previous_len,
                "{id} step {step}: output shrank"
            );
            assert_eq!(
                pixels[..],
                final_pixels[..pixels.len()],
                "{id} step {step}: not a prefix"
            );
            previous_len = pixels.len();
        }
        assert_eq!(previous_len, final_pixels.len());
    }
}

/// The clippers decide once: before that their output is `null` (or a list of pieces growing to
/// the final one), after it the final output.
#[test]
fn clipper_outputs_are_null_until_decided() {
    let inputs = [
        (
            "clip.cohen_sutherland",
            r#"{"window": [0, 0, 12, 8], "from": [-6, -2], "to": [14, 9]}"#,
        ),
        (
            "clip.cyrus_beck",
            r#"{"clip": [[2, 0], [9, 0], [12, 4], [9, 9], [3, 9], [0, 4]], "from": [-2, 1], "to": [13, 8]}"#,
        ),
        (
            "clip.liang_barsky",
            r#"{"window": [0, 0, 12, 8], "from": [-3, 6], "to": [3, 12]}"#,
        ),
        (
            "clip.sutherland_hodgman",
            r#"{"window": [-1, -1, 1, 1], "polygon": [[0.5, -1.5], [-2, -1.5], [-2, 2], [1.5, 2], [1.5, 0], [0.5, 0], [0.5, 1.5], [-1.5, 1.5], [-1.5, 0.5]]}"#,
        ),
        (
            "clip.liang_barsky_polygon",
            r#"{"window": [0, 0, 12, 8], "polygon": [[8, 5], [15, 6], [10, 11]]}"#,
        ),
        (
            "clip.cohen_sutherland_3d",
            r#"{"volume": "perspective", "zmin": -0.25, "from": [-1.5, 0.5, -1.2], "to": [0.5, -0.2, -0.1]}"#,
        ),
        (
            "clip.liang_barsky_3d",
            r#"{"volume": "parallel", "from": [-1.5, 0.5, -1.2], "to": [0.5, -0.2, 0.4]}"#,
        ),
        (
            "clip.homogeneous",
            r#"{"zmin": -0.5, "from": [1, 3, -4, 6], "to": [-1, -3, 4, -6]}"#,
        ),
    ];
    for (id, input) in inputs {
        let last = json(&stepwise(&["run", id, "--input", input]));
        let total = last["total_steps"].as_u64().expect("a count");
        let final_output = last["output"].clone();
        assert!(
            final_output
                .as_object()
                .is_some_and(|o| o.values().any(|v| !v.is_null())),
            "{id}: {final_output}"
        );
        let mut decided = false;
        for step in 0..=total {
            let report = json(&stepwise(&[
                "run",
                id,
                "--input",
                input,
                "--step",
                &step.to_string(),
            ]));
            let output = &report["output"];
            if *output == final_output {
                decided = true;
            } else {
                assert!(!decided, "{id} step {step}: changed after deciding");
                // Undecided: every field null, or a list growing towards the final one.
                let undecided = output.as_object().is_some_and(|o| {
                    o.iter().all(|(key, value)| {
                        value.is_null()
                            || value.as_array().is_some_and(|items| {
                                final_output[key]
                                    .as_array()
                                    .is_some_and(|all| all.starts_with(items))
                            })
                    })
                });
                assert!(undecided, "{id} step {step}: {output}");
            }
        }
        assert!(decided, "{id}");
    }
}

/// The colour conversions' JSON formats, end to end.
#[test]
fn colour_conversions_speak_the_documented_formats() {
    let output =
        |id: &str, input: &str| json(&stepwise(&["run", id, "--input", input]))["output"].clone();
    let hsv = output("color.rgb_to_hsv", r#"{"rgb": [1, 0.5, 0]}"#);
    assert_eq!(hsv["hsv"], serde_json::json!([30.0, 1.0, 1.0]));
    let grey = output("color.rgb_to_hsv", r#"{"rgb": [0.5, 0.5, 0.5]}"#);
    assert_eq!(grey["hsv"][0], -1.0, "undefined hue");
    let rgb = output("color.hsv_to_rgb", r#"{"hsv": [30, 1, 1]}"#);
    assert_eq!(rgb["rgb"], serde_json::json!([1.0, 0.5, 0.0]));
    let cmy = output("color.rgb_to_cmy", r#"{"rgb": [1, 0.5, 0]}"#);
    assert_eq!(cmy["cmy"], serde_json::json!([0.0, 0.5, 1.0]));
    let yiq = output("color.rgb_to_yiq", r#"{"rgb": [1, 1, 1]}"#);
    assert!(
        (yiq["yiq"][0].as_f64().expect("Y") - 1.0).abs() < 1e-3,
        "{yiq}"
    );
    let lab = output(
        "color.xyz_to_lab",
        r#"{"xyz": [95.047, 100, 108.883], "white": [95.047, 100, 108.883], "formula": "cie1976"}"#,
    );
    assert!(
        (lab["lab"][0].as_f64().expect("L") - 100.0).abs() < 1e-9,
        "{lab}"
    );
    let luv = output(
        "color.xyz_to_luv",
        r#"{"xyz": [0, 0, 0], "white": [95.047, 100, 108.883], "formula": "cie1976"}"#,
    );
    assert_eq!(luv["luv"][0], 0.0, "{luv}");
    let srgb = output(
        "color.calibration",
        r#"{"primaries": {"r": [0.64, 0.33], "g": [0.30, 0.60], "b": [0.15, 0.06]}, "white": [0.3127, 0.3290]}"#,
    );
    let m = &srgb["rgb_to_xyz"];
    assert!(
        (m[0][0].as_f64().expect("m00") - 0.4124).abs() < 1e-3,
        "{m}"
    );
    assert!(
        (m[1][1].as_f64().expect("m11") - 0.7152).abs() < 1e-3,
        "{m}"
    );
    let chart = output("color.cie_chart", "{}");
    assert!(
        chart["spectral_locus"]
            .as_array()
            .is_some_and(|l| l.len() >= 81)
    );
    assert!(chart["white_points"]["D65"].is_array());
    let temperatures: Vec<f64> = chart["planckian_locus"]
        .as_array()
        .expect("locus")
        .iter()
        .filter_map(|row| row[0].as_f64())
        .collect();
    for t in [2000.0, 2856.0, 4000.0, 6500.0, 10000.0] {
        assert!(temperatures.contains(&t), "{t} K missing");
    }
}

/// The five visible-surface algorithms draw the same image of a scene through the CLI, in the
/// documented format: `height` rows of `width` ids, -1 for the background.
#[test]
fn visible_surface_algorithms_agree_on_a_scene() {
    let input = r#"{"width": 12, "height": 9, "polygons": [
        {"vertices": [[0, 0, 5], [10, 0, 5], [10, 7, 5], [0, 7, 5]]},
        {"vertices": [[2, 1, 2], [9, 1, 7], [5, 8, 4]]},
        {"vertices": [[4, 3, 1], [11, 3, 1], [11, 8, 1]]}
    ]}"#;
    let mut images = Vec::new();
    for id in [
        "hidden.zbuffer",
        "hidden.depth_sort",
        "hidden.bsp",
        "hidden.warnock",
        "hidden.weiler_atherton",
    ] {
        let output = json(&stepwise(&["run", id, "--input", input]))["output"].clone();
        let rows = output["ids"].as_array().expect("ids").clone();
        assert_eq!(rows.len(), 9, "{id}");
        assert!(
            rows.iter()
                .all(|row| row.as_array().is_some_and(|r| r.len() == 12))
        );
        if id != "hidden.zbuffer" && id != "hidden.warnock" {
            assert!(
                output["order"].as_array().is_some_and(|o| !o.is_empty()),
                "{id}"
            );
        }
        images.push((id, rows));
    }
    // The nearest polygon shows; the background where none covers the pixel.
    assert_eq!(images[0].1[0][11], -1);
    assert_eq!(images[0].1[4][6], 2, "the nearest triangle covers (6, 4)");
    for (id, rows) in &images[1..] {
        assert_eq!(rows, &images[0].1, "{id} differs from the z-buffer");
    }
}

#[test]
fn events_describe_each_step_up_to_the_reported_one() {
    let report = json(&stepwise(&[
        "run",
        "line.bresenham",
        "--input",
        r#"{"from": [0, 0], "to": [5, 2]}"#,
        "--step",
        "6",
        "--events",
    ]));
    let events = report["events"].as_array().expect("events");
    assert_eq!(events.len(), 6);
    let init = &events[2];
    assert_eq!(init["line"], 2);
    assert_eq!(init["variables"]["d"], -1);
    assert_eq!(init["variables"]["incE"], 4);
    assert_eq!(init["variables"]["incNE"], -6);
    assert_eq!(
        events[3]["milestone"], 1,
        "writing the start pixel is a milestone"
    );
    let decision = &events[5];
    assert_eq!(decision["line"], 5, "d = -1 <= 0 chooses E");
    assert!(
        decision["narration"]
            .as_str()
            .is_some_and(|n| n.contains("choose E"))
    );
    assert_eq!(decision["changed"], serde_json::json!(["d"]));
}

#[test]
fn convexity_reports_cross_products_and_the_verdict() {
    let square = json(&stepwise(&[
        "run",
        "polygon.convexity",
        "--input",
        r#"{"vertices": [[0, 0], [2, 0], [2, 2], [0, 2]]}"#,
    ]));
    assert_eq!(
        square["output"],
        serde_json::json!({"convex": true, "kind": "convex", "cross": [4.0, 4.0, 4.0, 4.0]})
    );
    let arrow = json(&stepwise(&[
        "run",
        "polygon.convexity",
        "--input",
        r#"{"vertices": [[0, 0], [4, 2], [0, 4], [1, 2]]}"#,
    ]));
    assert_eq!(arrow["output"]["kind"], "concave");
    let line = json(&stepwise(&[
        "run",
        "polygon.convexity",
        "--input",
        r#"{"vertices": [[0, 0], [1, 1], [2, 2]]}"#,
    ]));
    assert_eq!(line["output"]["kind"], "collinear");
    let star = json(&stepwise(&[
        "run",
        "polygon.convexity",
        "--input",
        r#"{"vertices": [[8, 15], [11.5, 1], [1, 10], [15, 10], [4.5, 1]]}"#,
    ]));
    assert_eq!(
        star["output"]["kind"], "concave",
        "a pentagram turns one way but twice around"
    );
    assert_eq!(star["output"]["convex"], false);
}

#[test]
fn circle_output_is_distinct_pixels() {
    let report = json(&stepwise(&[
        "run",
        "circle.midpoint",
        "--input",
        r#"{"center": [0, 0], "radius": 0}"#,
    ]));
    assert_eq!(report["output"]["pixels"], serde_json::json!([[0, 0]]));
    let report = json(&stepwise(&[
        "run",
        "ellipse.midpoint",
        "--input",
        r#"{"center": [1, 1], "a": 3, "b": 0}"#,
    ]));
    assert_eq!(
        report["output"]["pixels"],
        serde_json::json!([[1, 1], [2, 1], [0, 1], [3, 1], [-1, 1], [4, 1], [-2, 1]])
    );
}

#[test]
fn ray_intersections_speak_the_documented_contract() {
    let run =
        |id: &str, input: &str| json(&stepwise(&["run", id, "--input", input]))["output"].clone();
    // Through the box: x enters at t = 1, y leaves at t = 5/3 (t in lengths of the direction).
    let output = run(
        "ray.box",
        r#"{"origin": [-1, 0.5, 1.5], "direction": [2, 1.5, 0.2], "box": {"min": [1, 1, 1], "max": [4, 3, 2]}}"#,
    );
    assert_eq!(
        output,
        serde_json::json!({"hit": true, "t": [1.0, 5.0 / 3.0]})
    );
    // From inside, t_near < 0; parallel to y on the plane y = 3 counts as inside.
    let output = run(
        "ray.box",
        r#"{"origin": [2, 3, 1.5], "direction": [-1, 0, 0], "box": {"min": [1, 1, 1], "max": [4, 3, 2]}}"#,
    );
    assert_eq!(output, serde_json::json!({"hit": true, "t": [-2.0, 1.0]}));
    let output = run(
        "ray.box",
        r#"{"origin": [6, 2, 1.5], "direction": [1, 0, 0], "box": {"min": [1, 1, 1], "max": [4, 3, 2]}}"#,
    );
    assert_eq!(
        output,
        serde_json::json!({"hit": false, "t": null}),
        "behind"
    );
    let output = run(
        "ray.sphere",
        r#"{"origin": [0, 0, -5], "direction": [0, 0, 2], "center": [0, 0, 0], "radius": 1}"#,
    );
    assert_eq!(output, serde_json::json!({"hit": true, "t": [2.0, 3.0]}));
    let output = run(
        "ray.sphere",
        r#"{"origin": [0, 0, 0.5], "direction": [0, 0, 1], "center": [0, 0, 0], "radius": 1}"#,
    );
    assert_eq!(
        output,
        serde_json::json!({"hit": true, "t": [-1.5, 0.5]}),
        "from inside"
    );
    let output = run(
        "ray.sphere",
        r#"{"origin": [0, 0, 5], "direction": [0, 0, 1], "center": [0, 0, 0], "radius": 1}"#,
    );
    assert_eq!(
        output,
        serde_json::json!({"hit": false, "t": null}),
        "behind"
    );
}

/// A small scene: one sphere straight ahead of the eye, a light behind the eye.
const ONE_SPHERE: &str = r#"{"camera": {"eye": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40},
    "ambient": [0.2, 0.2, 0.2], "background": [0, 0, 0.5],
    "lights": [{"position": [0, 0, 10], "intensity": [1, 1, 1], "attenuation": [1, 0, 0]}],
    "objects": [{"shape": {"kind": "sphere", "center": [0, 0, 0], "radius": 1},
                 "material": {"ka": 0.5, "kd": 0.5, "ks": 0.5, "n": 10, "od": [1, 0, 0]}}]}"#;

#[test]
fn ray_casting_and_tracing_speak_the_documented_contract() {
    let run =
        |id: &str, input: &str| json(&stepwise(&["run", id, "--input", input]))["output"].clone();
    // A 3 x 3 image: the centre pixel looks straight at the sphere, the corners miss it.
    let output = run(
        "ray.cast",
        &format!(r#"{{"scene": {ONE_SPHERE}, "width": 3, "height": 3}}"#),
    );
    assert_eq!(output["hits"][1], serde_json::json!([null, 0, null]));
    assert_eq!(output["image"][0][0], serde_json::json!([0.0, 0.0, 0.5]));
    // N = L = V at the sphere's front: I = 0.5 · 0.2 + 0.5 · 1 + 0.5 · 1 for red, clamped.
    assert_eq!(output["image"][1][1], serde_json::json!([1.0, 0.5, 0.5]));
    // The tree of the centre pixel to depth 1: the eye ray, its reflection back at the eye
    // (which leaves the scene) and one shadow ray.
    let output = run(
        "ray.trace",
        &format!(
            r#"{{"scene": {ONE_SPHERE}, "pixel": [1, 1], "max_depth": 1, "threshold": 0, "width": 3, "height": 3}}"#
        ),
    );
    let types: Vec<&str> = output["tree"]
        .as_array()
        .expect("nodes")
        .iter()
        .map(|node| node["type"].as_str().unwrap_or(""))
        .collect();
    assert_eq!(types, ["v", "r", "s"]);
    assert_eq!(
        output["tree"][0]["point"],
        serde_json::json!([0.0, 0.0, 1.0])
    );
    assert_eq!(output["tree"][1]["parent"], 0);
    assert_eq!(output["tree"][1]["weight"], 0.5);
    assert_eq!(output["tree"][1]["object"], Value::Null);
    // The local (1.1, 0.5, 0.5) plus k_s = 0.5 times the background (0, 0, 0.5) that R brings back.
    assert_eq!(output["color"], serde_json::json!([1.0, 0.5, 0.75]));
}

#[test]
fn texture_mapping_speaks_the_documented_contract() {
    let run =
        |id: &str, input: &str| json(&stepwise(&["run", id, "--input", input]))["output"].clone();
    let output = run(
        "texture.mapping",
        r#"{"surface": "octant", "uv": [[0, 0], [1, 1]]}"#,
    );
    let first = &output["points"][0];
    assert_eq!(first["theta"], 0.0);
    assert_eq!(first["phi"], std::f64::consts::FRAC_PI_2);
    assert_eq!(
        (first["x"].as_f64(), first["z"].as_f64()),
        (Some(0.0), Some(1.0))
    );
    let output = run(
        "texture.mapping",
        r#"{"surface": "cylinder", "radius": 1, "height": 2, "points": [[-1, 0, 1], [0, -1, 2]]}"#,
    );
    assert_eq!(output["uv"], serde_json::json!([[0.5, 0.5], [0.75, 1.0]]));
    let output = run(
        "texture.inverse_mapping",
        r#"{"pixel": [21, 15], "resolution": 32, "rotate_y": -45, "rotate_x": 35}"#,
    );
    assert_eq!(
        output["corners"][2]["pixel"],
        serde_json::json!([22.0, 16.0])
    );
    assert_eq!(output["corners"][0]["camera"][0], 0.3125);
    let output = run(
        "texture.bump",
        r#"{"ps": [2, 0, 0], "pt": [0, 1, 0], "bu": 1, "bv": 0}"#,
    );
    // N = (0, 0, 2), |N| = 2: N' = N + 1 · (N x P_t) / 2 = (0, 0, 2) + (-2, 0, 0) / 2.
    assert_eq!(output["normal"], serde_json::json!([-1.0, 0.0, 2.0]));
}

#[test]
fn a_texture_can_be_an_image_file_and_a_bad_one_is_refused_naming_the_field() {
    let folder = std::env::temp_dir().join(format!("stepwise-cli-images-{}", std::process::id()));
    std::fs::create_dir_all(&folder).expect("a folder");
    let write = |name: &str, bytes: &[u8]| {
        let path = folder.join(name);
        std::fs::write(&path, bytes).expect("written");
        path.to_string_lossy().into_owned()
    };
    // Red in the image's top half, blue below: v >= 1/2 is red.
    let halves = image::RgbImage::from_fn(16, 8, |_, y| {
        image::Rgb(if y < 4 { [255, 0, 0] } else { [0, 0, 255] })
    });
    let mut png = Vec::new();
    halves
        .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .expect("encoded");
    let good = write("halves.png", &png);
    let input =
        serde_json::json!({"texture": {"image": good}, "size": [8, 6], "method": "nearest"});
    let output = json(&stepwise(&[
        "run",
        "texture.filtering",
        "--input",
        &input.to_string(),
    ]));
    assert_eq!(output["input"]["texture"]["image"], good.as_str());
    let colours: Vec<Value> = output["output"]["image"]
        .as_array()
        .expect("rows")
        .iter()
        .flat_map(|row| row.as_array().expect("pixels").clone())
        .collect();
    let (red, blue) = (
        serde_json::json!([1.0, 0.0, 0.0]),
        serde_json::json!([0.0, 0.0, 1.0]),
    );
    assert!(
        colours.contains(&red) && colours.contains(&blue),
        "{colours:?}"
    );
    // Nearest sampling takes texels only (or the sky above the horizon).
    let sky = colours.iter().filter(|c| **c != red && **c != blue).count();
    assert!(sky <= 8 * 2, "{sky} pixels neither red nor blue");

    let huge = image::RgbImage::new(2049, 1);
    let mut huge_png = Vec::new();
    huge.write_to(
        &mut std::io::Cursor::new(&mut huge_png),
        image::ImageFormat::Png,
    )
    .expect("encoded");
    for (file, needle) in [
        (
            write("huge.png", &huge_png),
            "2049 x 1 pixels, larger than the allowed 2048 x 2048",
        ),
        (write("notes.png", b"not an image"), "cannot be decoded"),
        (
            folder.join("missing.png").to_string_lossy().into_owned(),
            "cannot read",
        ),
    ] {
        let input = serde_json::json!({"pixel": [21, 15], "resolution": 32, "rotate_y": -45, "rotate_x": 35, "texture": {"image": file}});
        let output = stepwise(&[
            "run",
            "texture.inverse_mapping",
            "--input",
            &input.to_string(),
        ]);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{stderr}");
        assert!(
            stderr.contains("texture.image") && stderr.contains(needle),
            "{stderr}"
        );
    }
    let _ = std::fs::remove_dir_all(&folder);
}

#[test]
fn signal_convolution_speaks_the_documented_contract() {
    let output = json(&stepwise(&[
        "run",
        "signal.convolution",
        "--input",
        r#"{"f": [1, 2], "g": [1, 1, 1]}"#,
    ]));
    // The full convolution, len(f) + len(g) - 1 samples, index 0 first.
    assert_eq!(
        output["output"]["result"],
        serde_json::json!([1.0, 3.0, 3.0, 2.0])
    );
    // Functions sampled every dx: each sum times dx.
    let output = json(&stepwise(&[
        "run",
        "signal.convolution",
        "--input",
        r#"{"f": [1, 1], "g": [1, 1], "dx": 0.5}"#,
    ]));
    assert_eq!(
        output["output"]["result"],
        serde_json::json!([0.5, 1.0, 0.5])
    );
}

#[test]
fn signal_fourier_speaks_the_documented_contract() {
    // A spike has a flat spectrum, as [re, im] pairs, unnormalized.
    let output = json(&stepwise(&[
        "run",
        "signal.fourier",
        "--input",
        r#"{"samples": [1, 0, 0, 0]}"#,
    ]));
    assert_eq!(
        output["output"]["spectrum"],
        serde_json::json!([[1.0, 0.0], [1.0, 0.0], [1.0, 0.0], [1.0, 0.0]])
    );
    // Complex samples as [re, im]: e^(2πi n/4) is a single spike of height N at k = 1, and the
    // minus sign in the exponent puts it there rather than at k = 3.
    let output = json(&stepwise(&[
        "run",
        "signal.fourier",
        "--input",
        r#"{"samples": [[1, 0], [0, 1], [-1, 0], [0, -1]]}"#,
    ]));
    assert_eq!(
        output["output"]["spectrum"],
        serde_json::json!([[0.0, 0.0], [4.0, 0.0], [0.0, 0.0], [0.0, 0.0]])
    );
    // A real ramp: X(0) is the sum, X(2) the alternating sum.
    let output = json(&stepwise(&[
        "run",
        "signal.fourier",
        "--input",
        r#"{"samples": [0, 1, 2, 3]}"#,
    ]));
    assert_eq!(
        output["output"]["spectrum"],
        serde_json::json!([[6.0, 0.0], [-2.0, 2.0], [-2.0, 0.0], [-2.0, -2.0]])
    );
}

#[test]
fn aa_adaptive_speaks_the_documented_contract() {
    let output = json(&stepwise(&[
        "run",
        "aa.adaptive",
        "--input",
        r#"{"preset": "script", "pixel": [0, 0], "threshold": 0.5, "max_depth": 3}"#,
    ]));
    let rays = output["output"]["rays"].as_array().expect("rays");
    let names: String = rays
        .iter()
        .map(|ray| ray["name"].as_str().expect("a name"))
        .collect();
    assert_eq!(names, "ABCDEFGHJKLMNPQR");
    assert_eq!(
        rays[4]["at"],
        serde_json::json!([0.0, 0.0]),
        "E is the centre"
    );
    assert!(
        rays.iter()
            .all(|ray| ray["color"].as_array().is_some_and(|c| c.len() == 3))
    );
    assert_eq!(output["output"]["color"].as_array().map(Vec::len), Some(3));
    // A scene, as ray.cast takes it.
    let scene = json(&stepwise(&["describe", "ray.cast"]))["example_input"]["scene"].clone();
    let input =
        serde_json::json!({"scene": scene, "pixel": [3, 2], "threshold": 1, "max_depth": 2});
    let output = json(&stepwise(&[
        "run",
        "aa.adaptive",
        "--input",
        &input.to_string(),
    ]));
    assert_eq!(
        output["output"]["rays"].as_array().map(Vec::len),
        Some(5),
        "nothing differs by more than 1"
    );
}

#[test]
fn sampling_patterns_speak_the_documented_contracts() {
    let points = |output: &Value| -> Vec<[f64; 2]> {
        serde_json::from_value(output["output"]["points"].clone()).expect("[[x, y], ...]")
    };
    let poisson = r#"{"width": 8, "height": 5, "r": 1, "k": 30, "seed": 11}"#;
    let first = json(&stepwise(&[
        "run",
        "sampling.poisson_disk",
        "--input",
        poisson,
    ]));
    let again = json(&stepwise(&[
        "run",
        "sampling.poisson_disk",
        "--input",
        poisson,
    ]));
    let samples = points(&first);
    assert!(samples.len() > 10, "{} samples", samples.len());
    assert_eq!(samples, points(&again), "a seed gives the same samples");
    assert!(
        samples
            .iter()
            .all(|p| (0.0..8.0).contains(&p[0]) && (0.0..5.0).contains(&p[1]))
    );
    let jitter = json(&stepwise(&[
        "run",
        "sampling.jitter",
        "--input",
        r#"{"cells": [4, 2], "width": 8, "height": 2, "alpha": 1, "seed": 3}"#,
    ]));
    let jittered = points(&jitter);
    assert_eq!(jittered.len(), 8);
    for (index, p) in jittered.iter().enumerate() {
        let (i, j) = ((index % 4) as f64, (index / 4) as f64);
        assert!((2.0 * i..2.0 * i + 2.0).contains(&p[0]) && (j..j + 1.0).contains(&p[1]));
    }
    // Four points on a 2 x 2 grid: n at DC (the centre) and at the grid's frequencies, 0 between.
    let output = json(&stepwise(&[
        "run",
        "sampling.periodogram",
        "--input",
        r#"{"points": [[0.25, 0.25], [0.75, 0.25], [0.25, 0.75], [0.75, 0.75]], "width": 1, "height": 1, "size": 4}"#,
    ]));
    let power: Vec<Vec<f64>> =
        serde_json::from_value(output["output"]["power"].clone()).expect("n x n numbers");
    assert_eq!(power.len(), 4);
    for (j, row) in power.iter().enumerate() {
        assert_eq!(row.len(), 4);
        for (i, value) in row.iter().enumerate() {
            let expected = if i % 2 == 0 && j % 2 == 0 { 4.0 } else { 0.0 };
            assert!((value - expected).abs() < 1e-9, "P[{j}][{i}] = {value}");
        }
    }
}

/// Bad command lines and a word the message must contain.
const BAD_INPUTS: &[(&[&str], &str)] = &[
    (
        &[
            "run",
            "sampling.aliasing",
            "--input",
            r#"{"frequencies": [], "rate": 2, "filter": "sinc"}"#,
        ],
        "`frequencies`",
    ),
    (
        &[
            "run",
            "aa.filter",
            "--input",
            r#"{"order": 0, "kernel": "gauss", "texture": {"checker": 4}}"#,
        ],
        "`order`",
    ),
    (
        &[
            "run",
            "aa.stochastic",
            "--input",
            r#"{"cells": 16, "alpha": 1, "r": 0, "gap_share": 0.5, "seed": 1}"#,
        ],
        "`r`",
    ),
    (
        &[
            "run",
            "aa.adaptive",
            "--input",
            r#"{"preset": "script", "pixel": [0, 0], "threshold": 0.5, "max_depth": 7}"#,
        ],
        "`max_depth`",
    ),
    (
        &[
            "run",
            "aa.adaptive",
            "--input",
            r#"{"preset": "script", "pixel": [2, 0], "threshold": 0.5, "max_depth": 2}"#,
        ],
        "`pixel`",
    ),
    (
        &[
            "run",
            "sampling.poisson_disk",
            "--input",
            r#"{"width": 8, "height": 5, "r": 0, "k": 30, "seed": 1}"#,
        ],
        "`r`",
    ),
    (
        &[
            "run",
            "sampling.poisson_disk",
            "--input",
            r#"{"width": 40, "height": 40, "r": 0.2, "k": 30, "seed": 1}"#,
        ],
        "1500 allowed",
    ),
    (
        &[
            "run",
            "sampling.jitter",
            "--input",
            r#"{"cells": [100, 100], "width": 8, "height": 8, "alpha": 1, "seed": 1}"#,
        ],
        "`cells`",
    ),
    (
        &[
            "run",
            "sampling.periodogram",
            "--input",
            r#"{"points": [], "width": 1, "height": 1, "size": 8}"#,
        ],
        "`points`",
    ),
    (
        &[
            "run",
            "sampling.periodogram",
            "--input",
            r#"{"points": [[0.5, 2]], "width": 1, "height": 1, "size": 8}"#,
        ],
        "points[0]",
    ),
    (
        &["run", "signal.fourier", "--input", r#"{"samples": []}"#],
        "`samples`",
    ),
    (
        &[
            "run",
            "signal.fourier",
            "--input",
            r#"{"samples": [1, [0, 1, 2]]}"#,
        ],
        "samples[1]",
    ),
    (
        &[
            "run",
            "signal.fourier",
            "--input",
            r#"{"samples": [1, 2], "kernel": [1, 1, 1]}"#,
        ],
        "`kernel`",
    ),
    (
        &[
            "run",
            "signal.convolution",
            "--input",
            r#"{"f": [], "g": [1, 1]}"#,
        ],
        "`f`",
    ),
    (
        &[
            "run",
            "signal.convolution",
            "--input",
            r#"{"f": [1, 1], "g": [1, "x"]}"#,
        ],
        "g",
    ),
    (
        &[
            "run",
            "texture.filtering",
            "--input",
            r#"{"size": [500, 48], "method": "sat"}"#,
        ],
        "`size`",
    ),
    (
        &[
            "run",
            "texture.filtering",
            "--input",
            r#"{"size": [64, 48], "method": "anisotropic"}"#,
        ],
        "method",
    ),
    (
        &[
            "run",
            "texture.inverse_mapping",
            "--input",
            r#"{"pixel": [1, 1], "resolution": 32, "rotate_y": -45, "rotate_x": 35}"#,
        ],
        "`pixel`",
    ),
    (
        &[
            "run",
            "texture.inverse_mapping",
            "--input",
            r#"{"pixel": [21, 15], "resolution": 32, "rotate_y": -45, "rotate_x": 35, "texture": {"checker": 100}}"#,
        ],
        "`texture`",
    ),
    (
        &[
            "run",
            "texture.mapping",
            "--input",
            r#"{"surface": "cylinder", "radius": 1, "height": 1, "points": [[0.5, 0.5, 0.5]]}"#,
        ],
        "`points[0]`",
    ),
    (
        &[
            "run",
            "texture.mapping",
            "--input",
            r#"{"surface": "octant", "uv": [[0.5, 1.5]]}"#,
        ],
        "`uv[0]`",
    ),
    (
        &[
            "run",
            "texture.bump",
            "--input",
            r#"{"ps": [1, 0, 0], "pt": [2, 0, 0], "bu": 1, "bv": 0}"#,
        ],
        "`pt`",
    ),
    (
        &[
            "run",
            "texture.bump",
            "--input",
            r#"{"ps": [1, 0, 0], "pt": [0, 1, 0], "bu": 1}"#,
        ],
        "`bv`",
    ),
    (
        &[
            "run",
            "ray.cast",
            "--input",
            r#"{"scene": {"camera": {"eye": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40}, "ambient": [0, 0, 0], "background": [0, 0, 0], "lights": [{"position": [0, 0, 10], "intensity": [1, 1, 1], "attenuation": [1, 0, 0]}], "objects": [{"shape": {"kind": "sphere", "center": [0, 0, 0], "radius": 1}}]}, "width": 500, "height": 3}"#,
        ],
        "`width`",
    ),
    (
        &[
            "run",
            "ray.cast",
            "--input",
            r#"{"scene": {"camera": {"eye": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40}, "ambient": [0, 0, 0], "background": [0, 0, 0], "lights": [{"position": [0, 0, 10], "intensity": [1, 1, 1], "attenuation": [1, 0, 0]}], "objects": [{"shape": {"kind": "sphere", "center": [0, 0, 0], "radius": -1}}]}, "width": 3, "height": 3}"#,
        ],
        "`scene.objects[0].shape.radius`",
    ),
    (
        &[
            "run",
            "ray.trace",
            "--input",
            r#"{"scene": {"camera": {"eye": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40}, "ambient": [0, 0, 0], "background": [0, 0, 0], "lights": [{"position": [0, 0, 10], "intensity": [1, 1, 1], "attenuation": [1, 0, 0]}], "objects": [{"shape": {"kind": "sphere", "center": [0, 0, 0], "radius": 1}, "material": {"kt": 0.5, "eta": -1.5}}]}, "pixel": [1, 1], "max_depth": 2, "threshold": 0}"#,
        ],
        "`scene.objects[0].material.eta`",
    ),
    (
        &[
            "run",
            "ray.trace",
            "--input",
            r#"{"scene": {"camera": {"eye": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40}, "ambient": [0, 0, 0], "background": [0, 0, 0], "lights": [{"position": [0, 0, 10], "intensity": [1, 1, 1], "attenuation": [1, 0, 0]}], "objects": [{"shape": {"kind": "sphere", "center": [0, 0, 0], "radius": 1}}]}, "pixel": [1, 1], "max_depth": 9, "threshold": 0}"#,
        ],
        "`max_depth`",
    ),
    (
        &[
            "run",
            "ray.cast",
            "--input",
            r#"{"scene": {"camera": {"eye": [0, 0, 5], "look_at": [0, 0, 5], "up": [0, 1, 0], "fov": 40}, "ambient": [0, 0, 0], "background": [0, 0, 0], "lights": [{"position": [0, 0, 10], "intensity": [1, 1, 1], "attenuation": [1, 0, 0]}], "objects": [{"shape": {"kind": "sphere", "center": [0, 0, 0], "radius": 1}}]}, "width": 3, "height": 3}"#,
        ],
        "`scene.camera.look_at`",
    ),
    (
        &[
            "run",
            "ray.trace",
            "--input",
            r#"{"scene": {"camera": {"eye": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40}, "ambient": [0, 0, 0], "background": [0, 0, 0], "lights": [{"position": [0, 0, 10], "intensity": [1, 1, 1], "attenuation": [1, 0, 0]}], "objects": [{"shape": {"kind": "sphere", "center": [0, 0, 0], "radius": 1}, "material": {"kt": 2}}]}, "pixel": [1, 1], "max_depth": 2, "threshold": 0}"#,
        ],
        "`scene.objects[0].material.kt`",
    ),
    (
        &[
            "run",
            "ray.trace",
            "--input",
            r#"{"scene": {"camera": {"eye": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40}, "ambient": [0, 0, 0], "background": [0, 0, 0], "lights": [{"position": [0, 0, 10], "intensity": [1, 1, 1], "attenuation": [1, 0, 0]}], "objects": [{"shape": {"kind": "sphere", "center": [0, 0, 0], "radius": 1}}]}, "pixel": [40, 1], "max_depth": 2, "threshold": 0}"#,
        ],
        "`pixel`",
    ),
    (
        &[
            "run",
            "ray.box",
            "--input",
            r#"{"origin": [0, 0, 0], "direction": [0, 0, 0], "box": {"min": [1, 1, 1], "max": [2, 2, 2]}}"#,
        ],
        "`direction`",
    ),
    (
        &[
            "run",
            "ray.box",
            "--input",
            r#"{"origin": [0, 0, 0], "direction": [1, 0, 0], "box": {"min": [1, 3, 1], "max": [2, 2, 2]}}"#,
        ],
        "`box.max[1]`",
    ),
    (
        &[
            "run",
            "ray.sphere",
            "--input",
            r#"{"origin": [0, 0, 0], "direction": [1, 0, 0], "center": [5, 0, 0], "radius": -1}"#,
        ],
        "`radius`",
    ),
    (
        &[
            "run",
            "hidden.zbuffer",
            "--input",
            r#"{"width": 300, "height": 6, "polygons": [{"vertices": [[0, 0, 1], [1, 0, 1], [0, 1, 1]]}]}"#,
        ],
        "`width`",
    ),
    (
        &[
            "run",
            "hidden.bsp",
            "--input",
            r#"{"width": 8, "height": 6, "polygons": [{"vertices": [[0, 0, 5], [7, 0, 5], [7, 5, 6], [0, 5, 5]]}]}"#,
        ],
        "not planar",
    ),
    (
        &[
            "run",
            "hidden.warnock",
            "--input",
            r#"{"width": 8, "height": 6, "polygons": [{"vertices": [[0, 0, 5], [1, 1, 5], [2, 2, 5]]}]}"#,
        ],
        "degenerate",
    ),
    (
        &[
            "run",
            "hidden.depth_sort",
            "--input",
            r#"{"width": 8, "height": 6, "polygons": [{"vertices": [[0, 0, NaN], [1, 0, 5], [0, 1, 5]]}]}"#,
        ],
        "malformed JSON",
    ),
    (
        &[
            "run",
            "color.rgb_to_hsv",
            "--input",
            r#"{"rgb": [0.5, 1.2, 0]}"#,
        ],
        "`rgb[1]`",
    ),
    (
        &[
            "run",
            "color.rgb_to_yiq",
            "--input",
            r#"{"rgb": [0.5, -0.1, 0]}"#,
        ],
        "`rgb[1]`",
    ),
    (
        &[
            "run",
            "color.hsv_to_rgb",
            "--input",
            r#"{"hsv": [120, 0, 0.5]}"#,
        ],
        "`hsv[0]`",
    ),
    (
        &[
            "run",
            "color.xyz_to_lab",
            "--input",
            r#"{"xyz": [40, 30, 20], "white": [95.05, 100, 108.9]}"#,
        ],
        "`formula`",
    ),
    (
        &[
            "run",
            "clip.cohen_sutherland",
            "--input",
            r#"{"window": [0, 0, 0, 5], "from": [0, 0], "to": [1, 1]}"#,
        ],
        "empty or inverted",
    ),
    (
        &[
            "run",
            "clip.liang_barsky",
            "--input",
            r#"{"window": [4, 0, 1, 5], "from": [0, 0], "to": [1, 1]}"#,
        ],
        "empty or inverted",
    ),
    (
        &[
            "run",
            "clip.cyrus_beck",
            "--input",
            r#"{"clip": [[0, 0], [4, 2], [0, 4], [1, 2]], "from": [0, 0], "to": [1, 1]}"#,
        ],
        "`clip[3]`",
    ),
    (
        &[
            "run",
            "clip.cyrus_beck",
            "--input",
            r#"{"clip": [[0, 0], [0, 4], [4, 4], [4, 0]], "from": [0, 0], "to": [1, 1]}"#,
        ],
        "clockwise",
    ),
    (
        &[
            "run",
            "clip.sutherland_hodgman",
            "--input",
            r#"{"clip": [[0, 0], [4, 2], [0, 4], [1, 2]], "polygon": [[0, 0], [1, 0], [0, 1]]}"#,
        ],
        "`clip",
    ),
    (
        &[
            "run",
            "clip.liang_barsky_polygon",
            "--input",
            r#"{"window": [0, 0, 4, 4], "polygon": [[0, 0], [1, 0]]}"#,
        ],
        "`polygon`",
    ),
    (
        &[
            "run",
            "clip.cohen_sutherland",
            "--input",
            r#"{"window": [0, 0, 4, 4], "from": [NaN, 0], "to": [1, 1]}"#,
        ],
        "malformed JSON",
    ),
    (
        &[
            "run",
            "clip.liang_barsky_3d",
            "--input",
            r#"{"volume": "perspective", "from": [0, 0, -0.5], "to": [1, 1, -0.5]}"#,
        ],
        "`zmin`",
    ),
    (
        &[
            "run",
            "clip.cohen_sutherland_3d",
            "--input",
            r#"{"volume": "cube", "from": [0, 0, -0.5], "to": [1, 1, -0.5]}"#,
        ],
        "`volume`",
    ),
    (
        &[
            "run",
            "clip.homogeneous",
            "--input",
            r#"{"zmin": -0.5, "from": [0, 0], "to": [1, 1, -0.5]}"#,
        ],
        "`from`",
    ),
    (
        &["run", "line.dda", "--input", r#"{"from": [0, 0]}"#],
        "`to`",
    ),
    (
        &[
            "run",
            "line.bresenham",
            "--input",
            r#"{"from": "x", "to": [1, 1]}"#,
        ],
        "`from`",
    ),
    (
        &[
            "run",
            "line.bresenham",
            "--input",
            r#"{"from": [0.5, 0], "to": [1, 1]}"#,
        ],
        "`from[0]`",
    ),
    (
        &[
            "run",
            "line.bresenham",
            "--input",
            r#"{"from": [0, 0], "to": [1, 2000000]}"#,
        ],
        "`to[1]`",
    ),
    (
        &[
            "run",
            "line.bresenham",
            "--input",
            r#"{"from": [0, 0], "to": [1, 1], "colour": 3}"#,
        ],
        "`colour`",
    ),
    (
        &[
            "run",
            "circle.midpoint",
            "--input",
            r#"{"center": [0, 0], "radius": -3}"#,
        ],
        "`radius`",
    ),
    (
        &[
            "run",
            "circle.midpoint",
            "--input",
            r#"{"center": [0, 0], "radius": 2000000}"#,
        ],
        "`radius`",
    ),
    (
        &[
            "run",
            "circle.midpoint",
            "--input",
            r#"{"center": [0, 0], "radius": 3, "variant": "fast"}"#,
        ],
        "`variant`",
    ),
    (
        &[
            "run",
            "ellipse.midpoint",
            "--input",
            r#"{"center": [0, 0], "a": 3, "b": -1}"#,
        ],
        "`b`",
    ),
    (
        &[
            "run",
            "ellipse.midpoint",
            "--input",
            r#"{"center": [0, 0], "a": 3.5, "b": 1}"#,
        ],
        "`a`",
    ),
    (
        &[
            "run",
            "line.dda",
            "--input",
            r#"{"from": [0, 0], "to": [1, 1]"#,
        ],
        "malformed JSON",
    ),
    (&["run", "line.dda", "--input", "[1, 2]"], "`input`"),
    (&["run", "line.warp", "--input", "{}"], "unknown algorithm"),
    (&["describe", "line.warp"], "unknown algorithm"),
    (
        &[
            "run",
            "line.dda",
            "--input",
            r#"{"from": [0, 0], "to": [1, 1]}"#,
            "--step",
            "99",
        ],
        "--step",
    ),
    (
        &[
            "run",
            "line.dda",
            "--input",
            r#"{"from": [0, 0], "to": [1, 1]}"#,
            "--step",
            "-1",
        ],
        "--step",
    ),
    (
        &[
            "export",
            "line.dda",
            "--input",
            r#"{"from": [0, 0], "to": [1, 1]}"#,
            "--out",
            "x.bmp",
        ],
        ".png",
    ),
    (
        &[
            "export",
            "line.dda",
            "--input",
            r#"{"from": [0, 0], "to": [1, 1]}"#,
            "--scale",
            "0",
            "--out",
            "x.png",
        ],
        "--scale",
    ),
    (
        &[
            "export",
            "line.dda",
            "--input",
            r#"{"from": [0, 0], "to": [100000, 1]}"#,
            "--out",
            "x.png",
        ],
        "pixels",
    ),
    (
        &[
            "run",
            "polygon.scanline",
            "--input",
            r#"{"vertices": [[0, 0], [1, 1]]}"#,
        ],
        "`vertices`",
    ),
    (
        &[
            "run",
            "polygon.parity_fill",
            "--input",
            r#"{"vertices": [[0, 0], [1e9, 1], [0, 3]]}"#,
        ],
        "`vertices[1][0]`",
    ),
    (
        &[
            "run",
            "polygon.scanline",
            "--input",
            r#"{"vertices": [[0, 0], [NaN, 1], [0, 3]]}"#,
        ],
        "malformed JSON",
    ),
    (
        &[
            "run",
            "polygon.scanline",
            "--input",
            r#"{"polygons": [[[0, 0], [1, 0], [0, 1]], [[0, 0]]]}"#,
        ],
        "`polygons[1]`",
    ),
    (
        &[
            "run",
            "polygon.convexity",
            "--input",
            r#"{"polygons": [[[0, 0], [1, 0], [0, 1]], [[5, 5], [6, 5], [5, 6]]]}"#,
        ],
        "`polygons`",
    ),
    (
        &[
            "run",
            "edge.left_scan",
            "--input",
            r#"{"from": [0, 5], "to": [3, 5]}"#,
        ],
        "`to[1]`",
    ),
];

/// Each bad input exits with 2 and one line on stderr naming the field or the problem.
#[test]
fn bad_input_exits_2_with_a_one_line_message() {
    for (args, needle) in BAD_INPUTS {
        let output = stepwise(args);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(
            stderr.contains(needle),
            "{args:?}: {stderr:?} lacks {needle:?}"
        );
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        let first_line = stderr.lines().next().unwrap_or("");
        assert!(
            stderr.lines().count() <= 2 && !first_line.is_empty(),
            "{args:?}: {stderr}"
        );
        assert!(output.stdout.is_empty(), "{args:?}: printed to stdout");
    }
}

#[test]
fn export_writes_png_svg_and_gif_that_decode() {
    let dir = std::env::temp_dir().join(format!("stepwise-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let input = r#"{"center": [0, 0], "radius": 5, "variant": "integer"}"#;
    for extension in ["png", "svg", "gif"] {
        let out = dir.join(format!("circle.{extension}"));
        let out_text = out.to_str().expect("utf-8 path");
        let output = stepwise(&[
            "export",
            "circle.midpoint",
            "--input",
            input,
            "--step",
            "12",
            "--scale",
            "16",
            "--out",
            out_text,
        ]);
        assert!(
            output.status.success(),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
        let bytes = std::fs::read(&out).expect("written");
        match extension {
            "png" => {
                let picture = image::load_from_memory(&bytes).expect("a PNG").to_rgba8();
                assert!(picture.width() > 100 && picture.height() > 100);
                let first = picture.get_pixel(0, 0);
                assert!(picture.pixels().any(|p| p != first), "not blank");
            }
            "svg" => {
                let text = String::from_utf8(bytes).expect("utf-8");
                let document = roxmltree::Document::parse(&text).expect("well-formed SVG");
                assert_eq!(document.root_element().tag_name().name(), "svg");
                assert!(
                    document
                        .descendants()
                        .filter(|n| n.has_tag_name("rect"))
                        .count()
                        > 10
                );
            }
            _ => {
                let decoder = image::codecs::gif::GifDecoder::new(std::io::Cursor::new(bytes))
                    .expect("a GIF");
                let frames = image::AnimationDecoder::into_frames(decoder)
                    .collect_frames()
                    .expect("frames decode");
                assert!(
                    frames.len() >= 3,
                    "one frame per milestone: {}",
                    frames.len()
                );
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
