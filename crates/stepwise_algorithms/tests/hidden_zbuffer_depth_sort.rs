//! The z-buffer and depth sort (script 7.2.1, 7.2.2) against the nearest face at every pixel
//! centre (`common::visible::nearest`, written from the raw vertices, which skips centres near an
//! edge or a tie) on random scenes of
//! non-interpenetrating polygons and on cyclic triples; depth sort's splitting of cycles and
//! crossings; the z-buffer's incremental depth against the plane equation; the script's worked
//! example of tests 4 and 5 (Fig. 7.9); outputs, milestones and bad input.

#![allow(
    clippy::float_cmp,
    reason = "the script's example values are exact in f64; exact comparisons are meant"
)]

mod common;

use common::visible;
use common::{Rng, cyclic_triple, random_scene};
use serde_json::{Value, json};
use stepwise_algorithms::hidden::depth_sort::{
    Apart, DepthSort, DepthSortItem, DepthSortStepper, cut_by_plane, presets, separating_axis,
};
use stepwise_algorithms::hidden::zbuffer::{
    ZBuffer, ZBufferItem, ZBufferStepper, presets as zpresets,
};
use stepwise_algorithms::hidden::{Face, Plane, PolygonSpec, SceneInput};
use stepwise_core::{AlgorithmSpec, DVec2, DVec3, Milestone, Registered, Stepper};

const WIDTH: u32 = 32;
const HEIGHT: u32 = 24;

fn scene(polygons: Vec<Vec<[f64; 3]>>, width: u32, height: u32) -> SceneInput {
    SceneInput {
        width,
        height,
        polygons: polygons
            .into_iter()
            .map(|vertices| PolygonSpec { vertices })
            .collect(),
        viewer: None,
    }
}

/// Runs a stepper to the end, asking for its panel and picture at every step (they must not
/// panic), and returns the items and the step events.
fn run_all<S: Stepper>(mut stepper: S, look: bool) -> (Vec<S::Item>, Vec<Milestone>) {
    let mut out = Vec::new();
    let mut levels = Vec::new();
    while let Some(event) = stepper.step(&mut out) {
        levels.push(event.milestone);
        if look {
            let _ = stepper.info();
            let _ = stepper.tables();
            let _ = stepper.scene(&out);
        }
    }
    (out, levels)
}

fn zbuffer_ids(input: &SceneInput) -> Value {
    let (items, _) = run_all(ZBuffer::stepper(input).expect("valid scene"), false);
    ZBuffer::output(input, &items)["ids"].clone()
}

fn depth_sort_run(input: &SceneInput) -> (Value, Vec<DepthSortItem>) {
    let (items, _) = run_all(DepthSort::stepper(input).expect("valid scene"), false);
    (DepthSort::output(input, &items), items)
}

/// Checks `ids` (H rows of W) at every pixel centre where the nearest face is certain; returns
/// how many pixels were checked and how many of them show a polygon.
fn check_ids(input: &SceneInput, ids: &Value, what: &str) -> (usize, usize) {
    let polygons = visible::vertices(&input.polygons);
    let (mut checked, mut covered) = (0, 0);
    for y in 0..input.height as usize {
        for x in 0..input.width as usize {
            let Some(expected) = visible::nearest(&polygons, x as f64, y as f64, 1e-6) else {
                continue;
            };
            let expected = expected.map_or(-1, |id| id as i64);
            let got = ids[y][x].as_i64().expect("an id");
            assert_eq!(
                got, expected,
                "{what}: pixel ({x}, {y}) shows {got}, the nearest face is {expected}; scene {input:?}"
            );
            checked += 1;
            covered += usize::from(expected >= 0);
        }
    }
    (checked, covered)
}

fn random_scenes(seed: u64, count: usize) -> Vec<SceneInput> {
    let mut rng = Rng(seed);
    (0..count)
        .map(|k| {
            let polygons = random_scene(&mut rng, 3 + k % 5, f64::from(WIDTH), f64::from(HEIGHT));
            scene(polygons, WIDTH, HEIGHT)
        })
        .collect()
}

fn cyclic_scenes(seed: u64, count: usize) -> Vec<SceneInput> {
    let mut rng = Rng(seed);
    (0..count)
        .map(|_| {
            scene(
                cyclic_triple(&mut rng, f64::from(WIDTH), f64::from(HEIGHT)),
                WIDTH,
                HEIGHT,
            )
        })
        .collect()
}

// ---------------------------------------------------------------------------------------------
// Both algorithms against the reference.

#[test]
fn zbuffer_shows_the_nearest_face_on_random_scenes() {
    let (mut checked, mut covered, mut polygons) = (0, 0, 0);
    for input in random_scenes(0x2b_0ff3_7a11, 40) {
        polygons += input.polygons.len();
        let (c, v) = check_ids(&input, &zbuffer_ids(&input), "z-buffer");
        checked += c;
        covered += v;
    }
    // 40 scenes of 32 x 24: most centres are decidable, and many show a polygon.
    assert!(polygons >= 40 * 3, "{polygons} polygons");
    assert!(checked > 40 * 768 * 8 / 10, "{checked} pixels checked");
    assert!(covered > 40 * 768 / 4, "{covered} covered pixels checked");
}

#[test]
fn depth_sort_shows_the_nearest_face_on_random_scenes() {
    let (mut checked, mut covered, mut splits) = (0, 0, 0);
    for input in random_scenes(0x2b_0ff3_7a11, 40) {
        let (output, items) = depth_sort_run(&input);
        let (c, v) = check_ids(&input, &output["ids"], "depth sort");
        checked += c;
        covered += v;
        splits += items
            .iter()
            .filter(|item| matches!(item, DepthSortItem::Drawn(p) if p.number > 0))
            .count();
        // Every polygon is drawn, whole or in pieces.
        let order = output["order"].as_array().expect("an order");
        for id in 0..input.polygons.len() {
            assert!(
                order.iter().any(|entry| entry[0] == json!(id)),
                "{id} drawn"
            );
        }
    }
    assert!(checked > 40 * 768 * 8 / 10, "{checked} pixels checked");
    assert!(covered > 40 * 768 / 4, "{covered} covered pixels checked");
    // Not a requirement, a record: random scenes do sometimes need pieces.
    println!("pieces drawn from split polygons in 40 random scenes: {splits}");
}

#[test]
fn both_resolve_cyclic_triples_and_depth_sort_splits_them() {
    for (index, input) in cyclic_scenes(0x000c_7c1e_5eed, 20).iter().enumerate() {
        let (c, v) = check_ids(input, &zbuffer_ids(input), "z-buffer");
        assert!(c > 600 && v > 50, "scene {index}: {c} checked, {v} covered");
        let (output, _) = depth_sort_run(input);
        check_ids(input, &output["ids"], "depth sort");
        let order = output["order"].as_array().expect("an order");
        assert!(
            order.iter().any(|entry| entry[1].as_u64() > Some(0)),
            "scene {index}: a cyclic overlap needs a split; order {order:?}"
        );
    }
}

/// Three strips around a triangle, each sloping towards the viewer along its length and twisted
/// across its width, so that their planes differ: cyclic overlaps that the marks detect.
fn twisted_strips(rng: &mut Rng) -> Vec<Vec<[f64; 3]>> {
    let center = [12.0, 9.0];
    let radius = rng.range(5.0, 8.0);
    let turn = rng.range(0.0, std::f64::consts::TAU);
    let corners: Vec<[f64; 2]> = (0..3)
        .map(|i| {
            let a = turn + f64::from(i) * std::f64::consts::TAU / 3.0;
            [center[0] + radius * a.cos(), center[1] + radius * a.sin()]
        })
        .collect();
    let half = rng.range(0.8, 2.0);
    (0..3)
        .map(|i| {
            let (a, b) = (corners[i], corners[(i + 1) % 3]);
            let length = (b[0] - a[0]).hypot(b[1] - a[1]);
            let (ux, uy) = ((b[0] - a[0]) / length, (b[1] - a[1]) / length);
            let (nx, ny) = (-uy * half, ux * half);
            let extend = half * rng.range(1.5, 3.0);
            let (far, near) = (rng.range(10.0, 20.0), rng.range(1.0, 8.0));
            let twist = rng.range(-4.0, 4.0);
            let start = [a[0] - ux * extend, a[1] - uy * extend];
            let end = [b[0] + ux * extend, b[1] + uy * extend];
            vec![
                [start[0] + nx, start[1] + ny, far + twist],
                [start[0] - nx, start[1] - ny, far - twist],
                [end[0] - nx, end[1] - ny, near - twist],
                [end[0] + nx, end[1] + ny, near + twist],
            ]
        })
        .collect()
}

#[test]
fn marked_cycles_of_twisted_strips_are_resolved() {
    let mut rng = Rng(0x7_3157_0bad);
    let (mut cycles, mut checked) = (0, 0);
    for _ in 0..200 {
        let input = scene(twisted_strips(&mut rng), 24, 18);
        let (output, _) = depth_sort_run(&input);
        checked += check_ids(&input, &output["ids"], "twisted strips").0;
        cycles += narrations(&input)
            .iter()
            .filter(|t| t.contains("moved once already: a cycle"))
            .count();
    }
    assert!(cycles >= 5, "{cycles} cycles detected");
    assert!(checked > 200 * 432 * 8 / 10, "{checked}");
}

#[test]
fn the_presets_agree_with_the_reference() {
    for (name, input) in zpresets::all() {
        check_ids(&input, &zbuffer_ids(&input), name);
    }
    for (name, input) in presets::all() {
        let (output, _) = depth_sort_run(&input);
        let (checked, _) = check_ids(&input, &output["ids"], name);
        assert!(checked > 0, "{name}");
        // Both algorithms paint the same pixels with the same polygons, pixel for pixel.
        assert_eq!(output["ids"], zbuffer_ids(&input), "{name}");
    }
}

// ---------------------------------------------------------------------------------------------
// The z-buffer's own properties.

#[test]
fn incremental_depth_matches_the_plane_equation() {
    let mut writes = 0;
    for input in random_scenes(0x0000_de97_4a11, 20)
        .into_iter()
        .chain([zpresets::overlapping(), zpresets::penetrating()])
    {
        let faces = input.faces().expect("valid");
        let (items, _) = run_all(ZBuffer::stepper(&input).expect("valid"), false);
        for item in &items {
            if let ZBufferItem::Write { x, y, id, z } = *item {
                let exact = faces[id]
                    .plane
                    .depth_at(x as f64, y as f64)
                    .expect("not edge-on");
                assert!(
                    (z - exact).abs() < 1e-9 * (1.0 + exact.abs()),
                    "{z} vs {exact}"
                );
                writes += 1;
            }
        }
    }
    assert!(writes > 3000, "{writes} writes");
}

#[test]
fn zbuffer_steps_and_milestones() {
    let input = ZBuffer::example_input();
    let stepper = ZBuffer::stepper(&input).expect("valid");
    let expected_steps = stepper.total_steps();
    let (items, levels) = run_all(stepper, true);
    assert_eq!(levels.len(), expected_steps);
    let writes = items
        .iter()
        .filter(|i| matches!(i, ZBufferItem::Write { .. }))
        .count();
    let write_steps = levels.iter().filter(|l| **l == Milestone::Write).count();
    assert_eq!(writes, write_steps);
    // One phase to start, one per polygon, one to finish.
    let phases = levels.iter().filter(|l| **l == Milestone::Phase).count();
    assert_eq!(phases, input.polygons.len() + 2);
    // The example replaces pixels (a nearer polygon drawn later) and keeps some (a farther one).
    let compares = levels.len() - phases - count_row_starts(&input);
    assert!(
        write_steps > 200 && compares > write_steps,
        "{write_steps} of {compares}"
    );
    assert!(levels.len() < 2_000, "{} steps", levels.len());
}

fn count_row_starts(input: &SceneInput) -> usize {
    let faces = input.faces().expect("valid");
    faces
        .iter()
        .map(|face| {
            let pixels = stepwise_algorithms::hidden::covered_pixels(
                &face.projected(),
                input.width as usize,
                input.height as usize,
            );
            let mut rows: Vec<usize> = pixels.iter().map(|p| p[1]).collect();
            rows.dedup();
            rows.len()
        })
        .sum()
}

#[test]
fn zbuffer_handles_penetration_like_fig_7_4() {
    let input = zpresets::penetrating();
    let ids = zbuffer_ids(&input);
    // Along row y = 4 the triangle is in front left of the crossing, the rectangle right of it.
    let row: Vec<i64> = (0..16).map(|x| ids[4][x].as_i64().expect("id")).collect();
    assert_eq!(row, [-1, 0, 0, 0, 1, 1, 1, 1, 0, 0, 0, 1, 1, 1, -1, -1]);
}

#[test]
fn zbuffer_skips_a_polygon_seen_edge_on() {
    let input = scene(
        vec![
            vec![
                [1.0, 1.0, 5.0],
                [9.0, 1.0, 5.0],
                [9.0, 7.0, 5.0],
                [1.0, 7.0, 5.0],
            ],
            // A vertical wall: x = 4 for every vertex, C = 0.
            vec![
                [4.0, 0.0, 1.0],
                [4.0, 8.0, 1.0],
                [4.0, 8.0, 9.0],
                [4.0, 0.0, 9.0],
            ],
        ],
        10,
        8,
    );
    let stepper = ZBuffer::stepper(&input).expect("valid");
    let (items, _) = run_all(stepper, true);
    assert!(
        items
            .iter()
            .all(|i| !matches!(i, ZBufferItem::Write { id: 1, .. }))
    );
    check_ids(&input, &ZBuffer::output(&input, &items)["ids"], "edge-on");
}

// ---------------------------------------------------------------------------------------------
// Depth sort's own properties.

/// Every narration of a run.
fn narrations(input: &SceneInput) -> Vec<String> {
    let mut stepper = DepthSort::stepper(input).expect("valid");
    let mut out = Vec::new();
    let mut all = Vec::new();
    while stepper.step(&mut out).is_some() {
        all.push(stepper.info().narration);
    }
    all
}

#[test]
fn the_pinwheel_moves_detects_a_cycle_and_splits() {
    let input = DepthSort::example_input();
    let text = narrations(&input);
    assert!(
        text.iter()
            .any(|t| t.contains("is marked and moved to the front"))
    );
    assert!(
        text.iter()
            .any(|t| t.contains("moved once already: a cycle"))
    );
    assert!(
        text.iter()
            .any(|t| t.contains("The marked polygons overlap cyclically"))
    );
    assert!(
        text.iter()
            .any(|t| t.contains("Each crosses the other's plane"))
    );
    let (output, _) = depth_sort_run(&input);
    // The backdrop first, the flat square before the triangle in front of it, which is last.
    let order = output["order"].as_array().expect("order");
    assert_eq!(order.first(), Some(&json!([6, 0])));
    assert_eq!(&order[order.len() - 2..], &[json!([5, 0]), json!([4, 0])]);
    assert!(text.len() < 1_000, "{} steps", text.len());
}

#[test]
fn every_test_decides_somewhere() {
    let mut seen = std::collections::BTreeSet::new();
    for input in presets::all().into_iter().map(|(_, input)| input) {
        let mut stepper = DepthSort::stepper(&input).expect("valid");
        let mut out = Vec::new();
        while stepper.step(&mut out).is_some() {
            let info = stepper.info();
            let test = info
                .vars
                .iter()
                .find(|v| v.name == "test")
                .map(|v| v.value.to_string())
                .unwrap_or_default();
            if test.ends_with("holds") {
                seen.insert(test);
            }
        }
    }
    let seen: Vec<&str> = seen.iter().map(String::as_str).collect();
    assert_eq!(
        seen,
        [
            "1 holds", "2 holds", "3 holds", "4 holds", "4' holds", "5 holds", "5' holds",
            "6 holds"
        ]
    );
}

#[test]
fn test_6_alone_separates_the_apart_preset() {
    let text = narrations(&presets::apart());
    assert!(
        text.iter()
            .any(|t| t.starts_with("Test 6: the line through edge")),
        "{text:#?}"
    );
    assert!(text.iter().all(|t| !t.contains("is split by")));
}

#[test]
fn penetrating_polygons_are_split_along_their_crossing() {
    let input = presets::penetrating();
    let (output, items) = depth_sort_run(&input);
    assert_eq!(output["order"], json!([[1, 1], [0, 0], [1, 2]]));
    // The two pieces share the cut: their areas add up to the triangle's.
    let area = |points: &[DVec3]| {
        let n = points.len();
        (0..n)
            .map(|i| {
                points[i]
                    .truncate()
                    .perp_dot(points[(i + 1) % n].truncate())
            })
            .sum::<f64>()
            .abs()
            / 2.0
    };
    let pieces: Vec<f64> = items
        .iter()
        .filter_map(|i| match i {
            DepthSortItem::Drawn(p) if p.id == 1 => Some(area(&p.vertices)),
            _ => None,
        })
        .collect();
    let whole = area(&input.faces().expect("valid")[1].vertices);
    assert!(
        (pieces.iter().sum::<f64>() - whole).abs() < 1e-9,
        "{pieces:?} vs {whole}"
    );
}

#[test]
fn the_viewer_field_is_accepted_and_not_used() {
    let mut input = presets::script_example();
    let plain = depth_sort_run(&input).0;
    input.viewer = Some([0.0, 0.0, 100.0]);
    assert_eq!(depth_sort_run(&input).0, plain);
    let stepper = DepthSort::stepper(&input).expect("valid");
    assert!(
        stepper
            .info()
            .narration
            .contains("viewer field is not used")
    );
    let stepper = ZBuffer::stepper(&input).expect("valid");
    assert!(
        stepper
            .info()
            .narration
            .contains("viewer field is not used")
    );
}

#[test]
fn cutting_and_separating_helpers() {
    let square = [
        DVec3::new(0.0, 0.0, 1.0),
        DVec3::new(4.0, 0.0, 1.0),
        DVec3::new(4.0, 4.0, 1.0),
        DVec3::new(0.0, 4.0, 1.0),
    ];
    // The plane x = 1 (x - 1 = 0).
    let plane = Plane {
        normal: DVec3::X,
        d: -1.0,
    };
    let cut = cut_by_plane(&square, &plane, 1e-9).expect("crosses");
    assert_eq!(cut.negative.len(), 4);
    assert_eq!(cut.positive.len(), 4);
    assert!(cut.negative.iter().all(|p| p.x <= 1.0));
    assert!(cut.positive.iter().all(|p| p.x >= 1.0));
    assert_eq!(
        cut.chord,
        Some([DVec3::new(1.0, 0.0, 1.0), DVec3::new(1.0, 4.0, 1.0)])
    );
    // Through a vertex and the opposite one: triangles, the diagonal shared.
    let diagonal = Plane {
        normal: DVec3::new(1.0, -1.0, 0.0),
        d: 0.0,
    };
    let cut = cut_by_plane(&square, &diagonal, 1e-9).expect("crosses");
    assert_eq!((cut.negative.len(), cut.positive.len()), (3, 3));
    // Touching the plane at an edge only is no cut.
    let edge = Plane {
        normal: DVec3::X,
        d: 0.0,
    };
    assert_eq!(cut_by_plane(&square, &edge, 1e-9), None);

    let flat: Vec<DVec2> = square.iter().map(|p| p.truncate()).collect();
    let shifted: Vec<DVec2> = flat.iter().map(|p| *p + DVec2::new(4.0, 1.0)).collect();
    // Sharing the edge x = 4 only: apart.
    assert!(matches!(
        separating_axis(&flat, &shifted, 1e-9),
        Some(Apart::Axis { .. })
    ));
    let overlapping: Vec<DVec2> = flat.iter().map(|p| *p + DVec2::new(3.0, 3.0)).collect();
    assert_eq!(separating_axis(&flat, &overlapping, 1e-9), None);
    // A segment across the square (a polygon seen edge-on) has no area.
    let segment = [
        DVec2::new(-1.0, 2.0),
        DVec2::new(5.0, 2.0),
        DVec2::new(2.0, 2.0),
    ];
    assert_eq!(
        separating_axis(&flat, &segment, 1e-9),
        Some(Apart::NoArea { first: false })
    );
}

// ---------------------------------------------------------------------------------------------
// The script's worked example (Fig. 7.9).

#[test]
fn the_scripts_plane_and_test_values() {
    // On the polygons as the script gives them, unscaled.
    let p = Face::new(
        "polygons[0]",
        0,
        &[[1.0, 1.0, 1.0], [4.0, 5.0, 2.0], [5.0, 2.0, 5.0]],
    )
    .expect("valid");
    let plane = p.plane.reduced();
    assert_eq!(plane.equation(), "15x - 8y - 13z + 6 = 0");
    let values = |points: [[f64; 3]; 3]| points.map(|q| plane.value(DVec3::from_array(q)));
    let q1 = values([[2.0, 2.0, 0.5], [3.0, 3.0, 1.75], [6.0, 1.0, 0.5]]);
    let q2 = values([[0.5, 2.0, 5.5], [2.0, 5.0, 3.0], [4.0, 4.0, 5.0]]);
    assert_eq!(q1, [13.5, 4.25, 81.5]);
    assert_eq!(q2, [-74.0, -43.0, -31.0]);
    // The viewer far along -z lies where the value has the sign of -C = 13: positive, Q1's side.
    assert!(-plane.normal.z > 0.0);
}

#[test]
fn the_worked_example_in_the_panel() {
    let input = presets::script_example();
    let mut stepper: DepthSortStepper = DepthSort::stepper(&input).expect("valid");
    let mut out = Vec::new();
    let mut value_tables = Vec::new();
    let mut deciding = Vec::new();
    while stepper.step(&mut out).is_some() {
        let info = stepper.info();
        let test = info
            .vars
            .iter()
            .find(|v| v.name == "test")
            .map(|v| v.value.to_string())
            .unwrap_or_default();
        let names: Vec<String> = ["P", "Q"]
            .iter()
            .map(|name| {
                info.vars
                    .iter()
                    .find(|v| v.name == *name)
                    .map(|v| v.value.to_string())
                    .unwrap_or_default()
            })
            .collect();
        if test.ends_with("holds") {
            deciding.push(format!("{} vs {}: {test}", names[0], names[1]));
        }
        for table in stepper.tables() {
            if table.title.starts_with("v = ") {
                let values: Vec<String> = table.rows.iter().map(|r| r[2].clone()).collect();
                value_tables.push((table.title, values));
            }
        }
    }
    // P2 (the script's Q2) is farthest: test 4 shows it beyond P0's plane with v4..v6; then P0
    // (the script's P) against P1 (Q1): test 4 fails, test 5 shows P1 on the viewer's side with
    // v1..v3.
    assert_eq!(
        deciding,
        [
            "P2 vs P0: 4 holds",
            "P2 vs P1: 1 holds",
            "P0 vs P1: 5 holds"
        ]
    );
    let of = |title: &str| {
        value_tables.iter().find(|(t, _)| t == title).map_or_else(
            || panic!("no table {title}: {value_tables:?}"),
            |(_, v)| v.clone(),
        )
    };
    assert_eq!(
        of("v = 15x - 8y - 13z + 6 of P0 at the vertices of P2"),
        ["-74", "-43", "-31"]
    );
    assert_eq!(
        of("v = 15x - 8y - 13z + 6 of P0 at the vertices of P1"),
        ["13.5", "4.25", "81.5"]
    );
    assert_eq!(
        of("v = x + 4y - 4z - 8 of P1 at the vertices of P0"),
        ["-7", "8", "-15"]
    );
    let output = DepthSort::output(&input, &out);
    assert_eq!(output["order"], json!([[2, 0], [0, 0], [1, 0]]));
}

// ---------------------------------------------------------------------------------------------
// Outputs, the timeline and input checks.

/// The output is `null` for every proper prefix of the items and the final value at the end.
fn check_prefixes<T: AlgorithmSpec>(input: &T::Input, items: &[<T::Stepper as Stepper>::Item]) {
    let last = T::output(input, items);
    assert!(!last["ids"].is_null());
    for end in 0..items.len() {
        let partial = T::output(input, &items[..end]);
        assert!(
            partial
                .as_object()
                .expect("an object")
                .values()
                .all(Value::is_null),
            "{partial}"
        );
    }
}

#[test]
fn outputs_are_null_until_the_end() {
    for input in [zpresets::overlapping(), zpresets::penetrating()] {
        let (items, _) = run_all(ZBuffer::stepper(&input).expect("valid"), false);
        check_prefixes::<ZBuffer>(&input, &items);
    }
    for (_, input) in presets::all() {
        let (items, _) = run_all(DepthSort::stepper(&input).expect("valid"), false);
        check_prefixes::<DepthSort>(&input, &items);
    }
}

#[test]
fn runs_through_the_timeline_and_seek_back() {
    for (name, run) in [
        (
            "zbuffer",
            Registered::<ZBuffer>::run(ZBuffer::example_input()).expect("valid"),
        ),
        (
            "depth sort",
            Registered::<DepthSort>::run(DepthSort::example_input()).expect("valid"),
        ),
    ] {
        let mut run = run;
        let total = run.total_steps();
        run.seek(total);
        let end = run.output();
        assert!(!end["ids"].is_null(), "{name}");
        for step in [total / 2, 1, total - 1, 0, total] {
            run.seek(step);
            let _ = (run.info(), run.scene());
        }
        assert_eq!(run.output(), end, "{name}");
        assert!(run.milestones().len() > 2, "{name}");
    }
}

#[test]
fn the_depth_sort_scene_is_in_space_and_flattens() {
    let input = DepthSort::example_input();
    let mut stepper = DepthSort::stepper(&input).expect("valid");
    let mut out = Vec::new();
    for _ in 0..40 {
        stepper.step(&mut out);
    }
    let scene = stepper.scene(&out);
    assert!(scene.space.is_some());
    assert!(!scene.flattened(None).shapes.is_empty());
    let zscene = ZBuffer::stepper(&input).expect("valid").scene(&[]);
    assert!(zscene.space.is_none());
}

#[test]
fn bad_input_is_refused_with_the_field_named() {
    for algorithm in [
        Registered::<ZBuffer>::boxed(),
        Registered::<DepthSort>::boxed(),
    ] {
        let error = |input: Value| {
            algorithm
                .start(&input)
                .err()
                .map(|e| e.to_string())
                .unwrap_or_default()
        };
        let square = json!([[1, 1, 1], [5, 1, 1], [5, 5, 1], [1, 5, 1]]);
        let bent = json!([[1, 1, 1], [5, 1, 1], [5, 5, 3], [1, 5, 1]]);
        let message = error(
            json!({"width": 8, "height": 8, "polygons": [{"vertices": square}, {"vertices": bent}]}),
        );
        assert!(
            message.contains("polygons[1].vertices") && message.contains("not planar"),
            "{message}"
        );
        let message = error(json!({"width": 300, "height": 8, "polygons": [{"vertices": square}]}));
        assert!(message.contains("width"), "{message}");
        let message = error(
            json!({"width": 8, "height": 8, "polygons": [{"vertices": [[0, 0, 0], [1, 1, 1], [2, 2, 2]]}]}),
        );
        assert!(message.contains("degenerate"), "{message}");
        let message = error(
            json!({"width": 8, "height": 8, "polygons": [{"vertices": square}], "colour": 1}),
        );
        assert!(message.contains("colour"), "{message}");
    }
    // NaN cannot be written in JSON; the typed input refuses it too.
    let mut input = presets::script_example();
    input.polygons[0].vertices[1][2] = f64::NAN;
    for message in [
        ZBuffer::stepper(&input).err().map(|e| e.to_string()),
        DepthSort::stepper(&input).err().map(|e| e.to_string()),
    ] {
        let message = message.unwrap_or_default();
        assert!(message.contains("polygons[0].vertices[1][2]"), "{message}");
    }
}

#[test]
fn large_scenes_stay_within_sane_step_counts() {
    // 60 random polygons on the largest buffer.
    let mut rng = Rng(0x0000_512e_ca1e);
    let polygons = (0..60)
        .map(|_| common::random_polygon(&mut rng, 256.0, 256.0))
        .collect();
    let input = scene(polygons, 256, 256);
    let zsteps = ZBufferStepper::total_steps(&ZBuffer::stepper(&input).expect("valid"));
    assert!(zsteps < 2_000_000, "{zsteps}");
    let stepper = DepthSort::stepper(&input).expect("valid");
    let (items, levels) = run_all(stepper, false);
    assert!(levels.len() < 2_000_000, "{}", levels.len());
    assert_eq!(items.last(), Some(&DepthSortItem::Finished));
}

/// The z-buffer's frame buffer has a legend tying each colour to its polygon: a cell of the
/// polygon's colour next to its name, for every polygon of the example.
#[test]
fn the_frame_buffer_has_a_legend() {
    let algorithm = stepwise_algorithms::find("hidden.zbuffer").expect("registered");
    let input = algorithm.example_input();
    let count = input["polygons"].as_array().map_or(0, Vec::len);
    assert!(count >= 2);
    let run = algorithm.start(&input).expect("example");
    let scene = run.scene();
    for id in 0..count {
        let name = format!("P{id}");
        let role = stepwise_core::Role::Series(id as u8);
        assert!(
            scene.shapes.iter().any(|shape| matches!(shape,
                stepwise_core::Shape::Text { text, .. } if *text == name)),
            "no {name} in the legend"
        );
        assert!(
            scene.shapes.iter().any(|shape| matches!(shape,
                stepwise_core::Shape::Cells { role: r, .. } if *r == role)),
            "no cell of {name}'s colour"
        );
    }
}
