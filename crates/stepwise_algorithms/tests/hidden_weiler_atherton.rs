//! Weiler-Atherton (script 7.2.5): on random scenes of non-interpenetrating polygons, on cyclic
//! triples and on piercing polygons the image equals the nearest polygon at every pixel centre the
//! reference decides, the displayed pieces do not overlap and lie in their polygons; the scene like
//! the script's Fig. 7.16 clips, deletes and displays as the script tells; the output, the timeline,
//! the panels and input validation.

mod common;
mod overlap_reference;

use common::visible;
use common::{Rng, cyclic_triple, random_polygon, random_scene};
use overlap_reference::{area, shared_area};
use serde_json::{Value, json};
use stepwise_algorithms::hidden::weiler_atherton::{
    Piece, WaItem, WeilerAtherton, WeilerAthertonStepper, presets,
};
use stepwise_algorithms::hidden::{Face, PolygonSpec, SceneInput};
use stepwise_core::{AlgorithmSpec, Registered, Stepper, VarValue};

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

/// A whole run: the items, and for every step its line and narration.
struct Trace {
    items: Vec<WaItem>,
    lines: Vec<u16>,
    narrations: Vec<String>,
    /// The clip polygon of every `subdivide` call, in order.
    clips: Vec<usize>,
    /// The deepest stack seen.
    deepest: usize,
}

fn run(input: &SceneInput) -> Trace {
    let mut stepper = WeilerAtherton::stepper(input).expect("valid input");
    let mut trace = Trace {
        items: Vec::new(),
        lines: Vec::new(),
        narrations: Vec::new(),
        clips: Vec::new(),
        deepest: 0,
    };
    while let Some(event) = stepper.step(&mut trace.items) {
        trace.lines.push(event.line);
        trace.narrations.push(stepper.info().narration);
        if event.line == 3 {
            trace
                .clips
                .push(stepper.current_clip().expect("in subdivide"));
        }
        trace.deepest = trace.deepest.max(stepper.stacked().len());
    }
    trace
}

fn drawn(items: &[WaItem]) -> Vec<&Piece> {
    items
        .iter()
        .filter_map(|item| match item {
            WaItem::Drawn(piece) => Some(&**piece),
            WaItem::Finished => None,
        })
        .collect()
}

/// Checks the image against the nearest polygon at every pixel centre the reference decides, and
/// the displayed pieces for overlaps and for lying in their polygons. Returns how many pixels were
/// decided.
fn check(input: &SceneInput, what: &str) -> usize {
    let faces: Vec<Face> = input.faces().expect("valid scene");
    let polygons = visible::vertices(&input.polygons);
    let trace = run(input);
    assert_eq!(trace.items.last(), Some(&WaItem::Finished), "{what}");
    let output = WeilerAtherton::output(input, &trace.items);
    let ids: Vec<Vec<i64>> = serde_json::from_value(output["ids"].clone()).expect("ids");
    let mut decided = 0;
    assert_eq!(ids.len(), input.height as usize);
    for (y, row) in ids.iter().enumerate() {
        assert_eq!(row.len(), input.width as usize);
        for (x, &id) in row.iter().enumerate() {
            let Some(expected) = visible::nearest(&polygons, x as f64, y as f64, 1e-6) else {
                continue;
            };
            decided += 1;
            let expected = expected.map_or(-1, |id| id as i64);
            assert_eq!(
                id,
                expected,
                "{what}: pixel ({x}, {y}) shows {id} instead of {expected}\n{}",
                serde_json::to_string(input).unwrap_or_default()
            );
        }
    }
    let pieces = drawn(&trace.items);
    for (i, a) in pieces.iter().enumerate() {
        let own = faces[a.id].projected();
        let piece_area = area(&a.points);
        assert!(
            piece_area > 0.0,
            "{what}: {} is not counter-clockwise",
            a.name()
        );
        let inside_own = shared_area(&a.points, &own);
        assert!(
            (inside_own - piece_area).abs() < 1e-6,
            "{what}: {} has {inside_own} of {piece_area} inside its polygon",
            a.name()
        );
        for b in &pieces[i + 1..] {
            let overlap = shared_area(&a.points, &b.points);
            assert!(
                overlap.abs() < 1e-6,
                "{what}: {} and {} overlap by {overlap}",
                a.name(),
                b.name()
            );
        }
    }
    decided
}

#[test]
fn figure_7_16_runs_as_the_script_tells() {
    let input = presets::like_figure_7_16();
    let trace = run(&input);
    // A, then C inside A (in front of A), then B, D and C: P0, P2, P1, P3, P2.
    assert_eq!(trace.clips, [0, 2, 1, 3, 2]);
    let deleted: Vec<String> = trace
        .narrations
        .iter()
        .filter(|n| n.ends_with("hidden: deleted."))
        .filter_map(|n| n.strip_prefix("z(")?.split(')').next().map(str::to_owned))
        .collect();
    assert_eq!(
        deleted,
        ["P1 in P0", "P3 in P0", "P0 in P2", "P2 out P0 in P1"],
        "B_in A, D_in A, A_in C and C_out A_in B"
    );
    let names: Vec<String> = drawn(&trace.items).iter().map(|p| p.name()).collect();
    assert_eq!(
        names,
        [
            "P2 in P0",
            "P0 out P2",
            "P1 out P0",
            "P3 out P0",
            "P2 out P0 out P1"
        ],
        "C_in A, A_out C, B_out A, D_out A, C_out A_out B"
    );
    assert_eq!(trace.deepest, 1, "A on the stack while C subdivides");
    assert!(check(&input, "Fig. 7.16") > 300);
}

#[test]
fn random_scenes_show_the_nearest_polygon() {
    let mut rng = Rng(0x3a_7a11);
    let mut decided = 0;
    let mut recursions = 0;
    for case in 0..80 {
        let count = rng.int(2, 8) as usize;
        let (width, height) = (32, 24);
        let polygons = random_scene(&mut rng, count, f64::from(width), f64::from(height));
        let input = scene(polygons, width, height);
        decided += check(&input, &format!("random scene {case}"));
        recursions += usize::from(run(&input).deepest > 0);
    }
    println!("random scenes: {decided} pixels decided, {recursions} scenes recursed");
    assert!(decided > 40_000, "only {decided} pixels decided");
    assert!(recursions >= 5, "only {recursions} scenes recursed");
}

#[test]
fn cyclic_triples_show_the_nearest_polygon() {
    let mut rng = Rng(0xc7c_11c);
    let mut compared = 0;
    for case in 0..50 {
        let mut polygons = cyclic_triple(&mut rng, 32.0, 32.0);
        if case % 3 == 0 {
            // Another polygon behind or in front, overlapping the triple.
            polygons.extend(random_scene(&mut rng, 1, 32.0, 32.0));
        }
        let input = scene(polygons, 32, 32);
        compared += check(&input, &format!("cyclic triple {case}"));
    }
    // Pixels whose nearest polygon was decided and compared (about half of 50 x 32 x 32).
    assert!(compared > 20_000, "only {compared} pixels compared");
    check(&presets::cyclic_overlap(), "cyclic preset");
    assert!(run(&presets::cyclic_overlap()).deepest >= 1);
}

/// How many steps met pieces in front whose polygon is on the stack.
fn stack_hits(trace: &Trace) -> usize {
    trace
        .narrations
        .iter()
        .filter(|n| n.contains("on the stack (a cyclic overlap)"))
        .count()
}

#[test]
fn piercing_polygons_are_cut_where_their_depths_agree() {
    // Random polygons without the non-interpenetration filter: many pairs pierce each other.
    let mut rng = Rng(0x0009_1ec3);
    let (mut cuts, mut hits) = (0, 0);
    for case in 0..80 {
        let count = rng.int(2, 4) as usize;
        let polygons: Vec<Vec<[f64; 3]>> = (0..count)
            .map(|_| random_polygon(&mut rng, 24.0, 24.0))
            .collect();
        let input = scene(polygons, 24, 24);
        check(&input, &format!("piercing {case}"));
        let trace = run(&input);
        cuts += trace
            .narrations
            .iter()
            .filter(|n| n.contains("pierces"))
            .count();
        hits += stack_hits(&trace);
    }
    println!("piercing polygons: {cuts} cuts, {hits} stack hits");
    assert!(cuts >= 8, "only {cuts} cuts");
    assert!(hits >= 2, "only {hits} steps met a polygon on the stack");
    // The preset: P1 pierces P0, its part in front makes P1 the clip polygon, and there P0's part
    // in front of P1 belongs to P0, which is on the stack.
    let trace = run(&presets::piercing());
    assert_eq!(trace.clips, [0, 1, 1]);
    assert_eq!(stack_hits(&trace), 1);
    check(&presets::piercing(), "piercing preset");
}

#[test]
fn presets_and_holes() {
    for (name, input) in presets::all() {
        check(&input, name);
    }
    // The small polygon in front of the large one: the large one's part outside it would have a
    // hole, so it is displayed in several simple pieces around it.
    let trace = run(&presets::window());
    let around: Vec<&Piece> = drawn(&trace.items)
        .into_iter()
        .filter(|p| p.id == 0)
        .collect();
    assert!(
        around.len() >= 2,
        "{:?}",
        around.iter().map(|p| p.name()).collect::<Vec<_>>()
    );
}

#[test]
fn edge_on_polygons_take_no_part() {
    let mut input = presets::like_figure_7_16();
    // A vertical polygon (its plane contains the z direction) across the image.
    input.polygons.push(PolygonSpec {
        vertices: vec![
            [2.0, 2.0, 0.0],
            [30.0, 20.0, 0.0],
            [30.0, 20.0, 20.0],
            [2.0, 2.0, 20.0],
        ],
    });
    let trace = run(&input);
    assert!(drawn(&trace.items).iter().all(|p| p.id != 4));
    assert!(
        trace.narrations[0].contains("edge-on"),
        "{}",
        trace.narrations[0]
    );
    check(&input, "edge-on");
}

#[test]
fn output_is_null_until_the_end() {
    let input = presets::like_figure_7_16();
    let trace = run(&input);
    let last = WeilerAtherton::output(&input, &trace.items);
    for end in 0..trace.items.len() {
        assert_eq!(
            WeilerAtherton::output(&input, &trace.items[..end]),
            Value::Null
        );
    }
    let order = last["order"].as_array().expect("order");
    assert_eq!(order.len(), 5);
    assert_eq!(order[0]["id"], json!(2));
    assert_eq!(order[0]["piece"], json!("P2 in P0"));
    assert!(
        order[0]["vertices"]
            .as_array()
            .is_some_and(|v| v.len() >= 3)
    );
    let ids = last["ids"].as_array().expect("ids");
    assert_eq!(ids.len(), 30);
    assert!(
        ids.iter()
            .all(|row| row.as_array().is_some_and(|r| r.len() == 40))
    );
}

#[test]
fn the_timeline_and_the_panels() {
    let input = presets::like_figure_7_16();
    let mut run = Registered::<WeilerAtherton>::run(input.clone()).expect("valid");
    let total = run.total_steps();
    assert!(total > 30 && total < 200, "{total} steps");
    // Seeking anywhere (replaying from keyframes) gives the same state as stepping there.
    let mut stepper = WeilerAtherton::stepper(&input).expect("valid");
    let mut items = Vec::new();
    for step in 0..=total {
        if step > 0 {
            stepper.step(&mut items).expect("a step");
        }
        run.seek(step);
        let info = run.info();
        assert_eq!(info.narration, stepper.info().narration, "step {step}");
        let tables = info.tables.clone();
        let var = |name: &str| {
            info.vars
                .iter()
                .find(|v| v.name == name)
                .map(|v| v.value.clone())
        };
        // The lists' tables agree with the counts in the variables.
        for (title, name) in [("list (", "list"), ("in (", "in"), ("out (", "out")] {
            if let (Some(table), Some(VarValue::Int(count))) = (
                tables.iter().find(|t| t.title.starts_with(title)),
                var(name),
            ) {
                assert_eq!(table.rows.len() as i64, count, "step {step}: {title}");
            }
        }
        let scene = run.scene();
        assert!(scene.space.is_none(), "a flat scene");
        assert!(!scene.shapes.is_empty());
    }
    assert!(run.info().narration.contains("5 visible pieces"));
}

#[test]
fn bad_input_is_refused() {
    let algorithm = Registered::<WeilerAtherton>::boxed();
    let refused = |value: Value| {
        algorithm
            .start(&value)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default()
    };
    let error = refused(json!({"width": 10, "height": 10, "polygons": [
        {"vertices": [[0, 0, 0], [4, 0, 0], [4, 4, 1], [0, 4, 0]]}]}));
    assert!(
        error.contains("polygons[0].vertices[") && error.contains("planar"),
        "{error}"
    );
    let error = refused(json!({"width": 0, "height": 10, "polygons": [
        {"vertices": [[0, 0, 0], [4, 0, 0], [4, 4, 0]]}]}));
    assert!(error.contains("width"), "{error}");
    let error = refused(json!({"width": 10, "height": 10, "polygon": []}));
    assert!(error.contains("polygon"), "{error}");
    let error = refused(json!({"width": 10, "height": 10, "polygons": [
        {"vertices": [[0, 0, 0], [1, 1, 1], [2, 2, 2]]}]}));
    assert!(error.contains("degenerate"), "{error}");
    // A run longer than the limit is refused with a message naming the cause.
    let faces = presets::like_figure_7_16().faces().expect("valid");
    let error = WeilerAthertonStepper::new(faces, 40, 30)
        .record(20)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(error.contains("more than 20 steps"), "{error}");
}

#[test]
fn many_polygons_stay_within_bounds() {
    // The largest scenes: many overlapping polygons on a large image run in a sane number of steps.
    let mut rng = Rng(0x1a_26e);
    let polygons = random_scene(&mut rng, 30, 128.0, 128.0);
    let input = scene(polygons, 128, 128);
    let trace = run(&input);
    assert!(trace.lines.len() < 200_000, "{} steps", trace.lines.len());
    let pieces = drawn(&trace.items);
    let total: f64 = pieces.iter().map(|p| area(&p.points)).sum();
    assert!(total > 0.0);
}
