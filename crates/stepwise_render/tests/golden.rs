//! Golden pictures: every algorithm's scene at chosen steps, rendered by tiny-skia and compared with
//! the PNGs in `tests/golden/` at the repository root.
//!
//! Besides the hand-picked cases below, every registered algorithm's first preset (its example
//! input when it has none) is drawn half way through its run, so a new algorithm gets a golden
//! from its registry line alone.
//!
//! Run with `STEPWISE_BLESS=1` to (re)write the goldens after an intended change, then look at them.

use std::path::PathBuf;

use stepwise_core::{DVec2, Palette, Role, Scene, Shape, WorldRect};
use stepwise_render::{RenderOptions, compare_images, render_rgba};

/// Per-channel difference tolerated: anti-aliasing noise, far below any palette change.
const TOLERANCE: u8 = 2;

/// (golden name, algorithm id, input, step)
const CONCAVE: &str = r#"{"vertices": [[2, 3], [7, 1], [13, 5], [13, 11], [7, 7], [2, 9]]}"#;
const STAR: &str = r#"{"vertices": [[8, 15], [11.5, 1], [1, 10], [15, 10], [4.5, 1]]}"#;

const CASES: &[(&str, &str, &str, usize)] = &[
    (
        "aliasing-zone-plate",
        "sampling.aliasing",
        r#"{"view": "zone_plate", "frequencies": [1], "rate": 2, "filter": "sinc", "pixels": 64}"#,
        1000,
    ),
    (
        "aliasing-checkerboard",
        "sampling.aliasing",
        r#"{"view": "checkerboard", "frequencies": [1], "rate": 2, "filter": "sinc", "pixels": 64}"#,
        1000,
    ),
    (
        "aliasing-two-cosines-tent",
        "sampling.aliasing",
        r#"{"frequencies": [0.5, 1.5], "rate": 4, "filter": "tent"}"#,
        1000,
    ),
    (
        "filter-gauss-beside-order-4",
        "aa.filter",
        r#"{"order": 4, "kernel": "box", "texture": {"checker": 4}}"#,
        5,
    ),
    (
        "filter-bilinear-end",
        "aa.filter",
        r#"{"order": 2, "kernel": "bilinear", "texture": {"lines": 32}}"#,
        100_000,
    ),
    (
        "aliasing-above-nyquist-sinc",
        "sampling.aliasing",
        r#"{"frequencies": [1.25], "rate": 4, "filter": "sinc"}"#,
        1000,
    ),
    (
        "filter-box-bricks",
        "aa.filter",
        r#"{"order": 1, "kernel": "box", "texture": {"bricks": 2}}"#,
        100_000,
    ),
    (
        "stochastic-ffrns-05",
        "aa.stochastic",
        r#"{"cells": 16, "alpha": 1, "r": 0.75, "gap_share": 0.5, "seed": 7}"#,
        1000,
    ),
    (
        "stochastic-ffrns-095",
        "aa.stochastic",
        r#"{"cells": 16, "alpha": 0.5, "r": 0.75, "gap_share": 0.95, "seed": 7}"#,
        1000,
    ),
    (
        "dda-decision",
        "line.dda",
        r#"{"from": [0, 0], "to": [9, 4]}"#,
        16,
    ),
    (
        "dda-steep",
        "line.dda",
        r#"{"from": [2, 9], "to": [-1, -3]}"#,
        25,
    ),
    (
        "bresenham-choose-ne",
        "line.bresenham",
        r#"{"from": [0, 0], "to": [11, 4]}"#,
        9,
    ),
    (
        "bresenham-octant-6",
        "line.bresenham",
        r#"{"from": [3, 4], "to": [-2, -7]}"#,
        20,
    ),
    (
        "bresenham-end",
        "line.bresenham",
        r#"{"from": [0, 0], "to": [11, 4]}"#,
        1000,
    ),
    (
        "circle-float-decision",
        "circle.midpoint",
        r#"{"center": [0, 0], "radius": 8, "variant": "float"}"#,
        9,
    ),
    (
        "circle-points",
        "circle.midpoint",
        r#"{"center": [1, -1], "radius": 6, "variant": "second-order"}"#,
        10,
    ),
    (
        "ellipse-region-1",
        "ellipse.midpoint",
        r#"{"center": [0, 0], "a": 10, "b": 6}"#,
        14,
    ),
    (
        "ellipse-region-2",
        "ellipse.midpoint",
        r#"{"center": [0, 0], "a": 10, "b": 6}"#,
        45,
    ),
    (
        "cohen-sutherland-subdivision",
        "clip.cohen_sutherland",
        r#"{"window": [0, 0, 12, 8], "from": [-6, -2], "to": [14, 9]}"#,
        8,
    ),
    (
        "cohen-sutherland-reject",
        "clip.cohen_sutherland",
        r#"{"window": [0, 0, 12, 8], "from": [-3, 6], "to": [3, 12]}"#,
        1000,
    ),
    (
        "cyrus-beck-leaving",
        "clip.cyrus_beck",
        r#"{"clip": [[2, 0], [9, 0], [12, 4], [9, 9], [3, 9], [0, 4]], "from": [-2, 1], "to": [13, 8]}"#,
        14,
    ),
    (
        "liang-barsky-accept",
        "clip.liang_barsky",
        r#"{"window": [0, 0, 12, 8], "from": [-6, -2], "to": [14, 9]}"#,
        1000,
    ),
    (
        "sutherland-hodgman-script-example",
        "clip.sutherland_hodgman",
        r#"{"window": [-1, -1, 1, 1], "polygon": [[0.5, -1.5], [-2, -1.5], [-2, 2], [1.5, 2], [1.5, 0], [0.5, 0], [0.5, 1.5], [-1.5, 1.5], [-1.5, 0.5]]}"#,
        30,
    ),
    (
        "liang-barsky-polygon-corner",
        "clip.liang_barsky_polygon",
        r#"{"window": [0, 0, 12, 8], "polygon": [[8, 5], [15, 6], [10, 11]]}"#,
        14,
    ),
    (
        "cohen-sutherland-3d-pyramid",
        "clip.cohen_sutherland_3d",
        r#"{"volume": "perspective", "zmin": -0.25, "from": [-1.25, 0.5, -1.25], "to": [0.75, -0.25, 0]}"#,
        8,
    ),
    (
        "liang-barsky-3d-box",
        "clip.liang_barsky_3d",
        r#"{"volume": "parallel", "from": [-1.5, 0.5, -1.2], "to": [0.5, -0.2, 0.4]}"#,
        1000,
    ),
    (
        "homogeneous-negative-w",
        "clip.homogeneous",
        r#"{"zmin": -0.5, "from": [1, 3, -4, 6], "to": [-1, -3, 4, -6]}"#,
        1000,
    ),
    (
        "spectrum-flux",
        "color.spectrum",
        r#"{"source": "blackbody", "temperature": 6500.0, "vision": "photopic"}"#,
        30,
    ),
    (
        "cie-chart-dominant",
        "color.cie_chart",
        r#"{"point": [0.25, 0.55]}"#,
        100_000,
    ),
    (
        "xyz-space",
        "color.xyz_space",
        r#"{"point": [0.3, 0.5]}"#,
        100_000,
    ),
    (
        "calibration-srgb",
        "color.calibration",
        r#"{"primaries": {"r": [0.64, 0.33], "g": [0.3, 0.6], "b": [0.15, 0.06]}, "white": [0.3127, 0.329]}"#,
        100_000,
    ),
    (
        "chart-colors-coarse",
        "color.chart_colors",
        r#"{"resolution": 4}"#,
        100_000,
    ),
    (
        "rgb-to-hsv-hue",
        "color.rgb_to_hsv",
        r#"{"rgb": [1.0, 0.6, 0.2]}"#,
        12,
    ),
    (
        "hexcone-colors",
        "color.hexcone_colors",
        r#"{"resolution": 6}"#,
        100_000,
    ),
    (
        "xyz-to-luv",
        "color.xyz_to_luv",
        r#"{"xyz": [41.24, 34.5, 8.2], "white": [95.04559270516715, 100.0, 108.90577507598785], "formula": "lecture"}"#,
        100_000,
    ),
    (
        "backface-icosahedron",
        "hidden.backface",
        r#"{"polyhedron": "icosahedron", "direction": [0.3, 0.5, 1.0]}"#,
        12,
    ),
    (
        "appel-boxes",
        "hidden.appel",
        r#"{"polyhedron": "boxes"}"#,
        100_000,
    ),
    (
        "zbuffer-compare",
        "hidden.zbuffer",
        r#"{"width": 24, "height": 16, "polygons": [{"vertices": [[1.0, 1.0, 6.5], [14.0, 2.0, 13.0], [13.0, 13.0, 12.5], [2.0, 12.0, 7.0]]}, {"vertices": [[6.0, 3.0, 6.875], [22.0, 5.0, 11.125], [12.0, 15.0, 9.875]]}, {"vertices": [[15.0, 1.0, 15.875], [23.0, 2.0, 16.875], [23.0, 11.0, 16.875], [16.0, 10.0, 16.0]]}, {"vertices": [[3.0, 8.0, 2.375], [10.0, 9.0, 3.25], [5.0, 14.0, 2.625]]}]}"#,
        200,
    ),
    (
        "depth-sort-script-example",
        "hidden.depth_sort",
        r#"{"width": 8, "height": 8, "polygons": [{"vertices": [[1, 1, 1], [4, 5, 2], [5, 2, 5]]}, {"vertices": [[2, 2, 0.5], [3, 3, 1.75], [6, 1, 0.5]]}, {"vertices": [[0.5, 2, 5.5], [2, 5, 3], [4, 4, 5]]}]}"#,
        9,
    ),
    (
        "bsp-traversal",
        "hidden.bsp",
        r#"{"width": 26, "height": 14, "polygons": [{"vertices": [[3.0, 2.0, 6.0], [3.0, 12.0, 6.0], [11.0, 12.0, 10.0], [11.0, 2.0, 10.0]]}, {"vertices": [[14.0, 2.0, 15.0], [14.0, 12.0, 15.0], [20.0, 12.0, 9.0], [20.0, 2.0, 9.0]]}, {"vertices": [[2.0, 2.0, 14.0], [2.0, 12.0, 14.0], [8.0, 12.0, 16.0], [8.0, 2.0, 16.0]]}, {"vertices": [[13.0, 2.0, 3.0], [13.0, 12.0, 3.0], [22.0, 12.0, 6.0], [22.0, 2.0, 6.0]]}, {"vertices": [[6.0, 2.0, 19.0], [6.0, 12.0, 19.0], [17.0, 12.0, 21.0], [17.0, 2.0, 21.0]]}], "viewer": [12.0, 7.0, -4.0], "root": "first"}"#,
        100_000,
    ),
    (
        "warnock-cells",
        "hidden.warnock",
        r#"{"width": 16, "height": 16, "polygons": [{"vertices": [[1.5, 1.5, 10.0], [12.5, 1.5, 10.0], [12.5, 10.5, 10.0], [1.5, 10.5, 10.0]]}, {"vertices": [[6.5, 4.5, 5.0], [15.5, 7.5, 5.0], [9.5, 14.5, 5.0]]}, {"vertices": [[2.5, 12.5, 8.0], [4.5, 12.5, 8.0], [4.5, 14.5, 8.0], [2.5, 14.5, 8.0]]}], "split": "quadrants"}"#,
        100_000,
    ),
    (
        "weiler-atherton-figure",
        "hidden.weiler_atherton",
        r#"{"width": 40, "height": 30, "polygons": [{"vertices": [[4.5, 9.5, 1.0], [4.5, 4.5, 1.0], [30.0, 4.5, 10.0], [30.0, 9.5, 10.0]]}, {"vertices": [[22.958279617218807, 26.68286139414692, 2.0], [18.691870448959016, 29.29011144141679, 2.0], [5.866795415870103, 8.303625023634938, 10.0], [10.133204584129897, 5.696374976365062, 10.0]]}, {"vertices": [[29.691870448959016, 2.709888558583206, 4.0], [33.95827961721881, 5.317138605853081, 4.0], [21.1332045841299, 26.303625023634936, 10.0], [16.8667954158701, 23.696374976365064, 10.0]]}, {"vertices": [[15.0, 0.5, 3.3], [23.0, 0.5, 5.7], [23.0, 7.0, 9.6], [15.0, 7.0, 7.2]]}]}"#,
        100_000,
    ),
    ("polygon-et-build", "polygon.scanline", CONCAVE, 4),
    ("polygon-aet-span", "polygon.scanline", CONCAVE, 62),
    ("polygon-star-end", "polygon.scanline", STAR, 100_000),
    ("parity-intersections", "polygon.parity_fill", CONCAVE, 40),
    (
        "polygon-horizontal-edges",
        "polygon.scanline",
        r#"{"vertices": [[1, 1], [6, 1], [9, 4], [13, 4], [13, 9], [9, 9], [7, 6], [4, 6], [4, 9], [1, 9]]}"#,
        100_000,
    ),
    (
        "polygon-sliver",
        "polygon.scanline",
        r#"{"vertices": [[1, 1], [14, 4.5], [14.25, 5]]}"#,
        100_000,
    ),
    ("convexity-verdict", "polygon.convexity", CONCAVE, 100),
    (
        "left-edge-scan",
        "edge.left_scan",
        r#"{"from": [2, 1], "to": [7, 9]}"#,
        20,
    ),
    (
        "ellipse-end-dark",
        "ellipse.midpoint",
        r#"{"center": [0, 0], "a": 7, "b": 2}"#,
        1000,
    ),
];

fn golden_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/golden")
}

fn scene_at(id: &str, input: &str, step: usize) -> Scene {
    let algorithm = stepwise_algorithms::find(id).expect("registered algorithm");
    let mut run = algorithm.start_text(input).expect("valid input");
    run.seek(step);
    run.scene()
}

/// Whether to rewrite the goldens: only `STEPWISE_BLESS=1` does.
fn bless() -> bool {
    std::env::var("STEPWISE_BLESS").is_ok_and(|value| value == "1")
}

/// Compares `scene` drawn with `options` with the golden `name`, or rewrites it when blessing;
/// a mismatch is added to `failures`.
fn check(name: &str, scene: &Scene, options: &RenderOptions, failures: &mut Vec<String>) {
    let actual = render_rgba(scene, options).expect("renders");
    let path = golden_dir().join(format!("{name}.png"));
    if bless() {
        actual.save(&path).expect("write golden");
        return;
    }
    let Ok(expected) = image::open(&path) else {
        failures.push(format!(
            "{name}: no golden at {}; run with STEPWISE_BLESS=1",
            path.display()
        ));
        return;
    };
    if let Err(mismatch) = compare_images(&expected.to_rgba8(), &actual, TOLERANCE) {
        let actual_path = golden_dir().join(format!("{name}.actual.png"));
        let _ = actual.save(&actual_path);
        failures.push(format!("{name}: {mismatch}; see {}", actual_path.display()));
    }
}

#[test]
fn scenes_match_their_goldens() {
    let mut failures = Vec::new();
    for &(name, id, input, step) in CASES {
        let options = RenderOptions {
            scale: 20.0,
            palette: if name.ends_with("dark") {
                Palette::DARK
            } else {
                Palette::LIGHT
            },
            caption: true,
        };
        check(name, &scene_at(id, input, step), &options, &mut failures);
    }
    assert!(
        failures.is_empty(),
        "golden mismatches:\n{}",
        failures.join("\n")
    );
}

#[test]
fn every_algorithm_has_a_golden_from_its_presets() {
    let mut failures = Vec::new();
    let options = RenderOptions {
        scale: 12.0,
        palette: Palette::LIGHT,
        caption: true,
    };
    for algorithm in stepwise_algorithms::registry() {
        let id = algorithm.meta().id;
        let input = algorithm
            .presets()
            .into_iter()
            .next()
            .map_or_else(|| algorithm.example(), |(_, input)| input);
        let mut run = input.start().expect("presets start");
        run.seek(run.total_steps() / 2);
        check(
            &format!("preset-{id}"),
            &run.scene(),
            &options,
            &mut failures,
        );
    }
    assert!(
        failures.is_empty(),
        "golden mismatches:\n{}",
        failures.join("\n")
    );
}

/// Chapter 11's algorithms have a golden of every preset, not only the first: each preset shows a
/// different figure of the chapter (a filter, a pattern, an aliasing case).
#[test]
fn every_antialiasing_preset_has_a_golden() {
    let mut failures = Vec::new();
    let options = RenderOptions {
        scale: 12.0,
        palette: Palette::LIGHT,
        caption: true,
    };
    let mut checked = 0;
    for algorithm in stepwise_algorithms::registry() {
        let meta = algorithm.meta();
        if meta.chapter.number != 11 {
            continue;
        }
        // The first preset is `preset-{id}`, checked above.
        for (index, (_, input)) in algorithm.presets().into_iter().enumerate().skip(1) {
            let mut run = input.start().expect("presets start");
            run.seek(run.total_steps() / 2);
            check(
                &format!("preset-{}-{index}", meta.id),
                &run.scene(),
                &options,
                &mut failures,
            );
            checked += 1;
        }
    }
    assert!(checked >= 30, "only {checked} presets of chapter 11");
    assert!(
        failures.is_empty(),
        "golden mismatches:\n{}",
        failures.join("\n")
    );
}

#[test]
fn a_changed_colour_fails_the_comparison() {
    let scene = |role| {
        let mut scene = Scene::new(WorldRect::from_corners(
            DVec2::splat(-1.5),
            DVec2::splat(1.5),
        ));
        scene.push(Shape::Grid {
            min: [-1, -1],
            max: [1, 1],
        });
        scene.cells(vec![[0, 0]], role);
        scene
    };
    let options = RenderOptions::default();
    let set = render_rgba(&scene(Role::Set), &options).expect("renders");
    let same = render_rgba(&scene(Role::Set), &options).expect("renders");
    let current = render_rgba(&scene(Role::Current), &options).expect("renders");
    assert_eq!(compare_images(&set, &same, TOLERANCE), Ok(()));
    assert!(compare_images(&set, &current, TOLERANCE).is_err());
    // Even a palette entry nudged by a few levels is caught.
    let mut nudged = Palette::LIGHT;
    nudged.set[2] -= 4;
    let slightly = render_rgba(
        &scene(Role::Set),
        &RenderOptions {
            palette: nudged,
            ..options
        },
    )
    .expect("renders");
    assert!(compare_images(&set, &slightly, TOLERANCE).is_err());
}
