//! Warnock's algorithm (script 7.2.4): the image against the nearest face at each pixel centre and
//! against a z-buffer with the shared scan-conversion rule, the cells (a partition of the image,
//! each decided consistently with its case), the case counts of simple scenes, and the four-corner
//! depth test of case 4.

mod common;

use common::visible;
use common::{Rng, cyclic_triple, random_scene};
use stepwise_algorithms::hidden::warnock::{
    Case, Decision, Fill, SplitRule, Warnock, WarnockInput, WarnockStepper, presets,
};
use stepwise_algorithms::hidden::{PolygonSpec, covered_pixels};
use stepwise_core::{AlgorithmSpec, Registered, Stepper};

fn input(polygons: Vec<Vec<[f64; 3]>>, width: u32, height: u32, split: SplitRule) -> WarnockInput {
    WarnockInput {
        width,
        height,
        polygons: polygons
            .into_iter()
            .map(|vertices| PolygonSpec { vertices })
            .collect(),
        viewer: None,
        split,
    }
}

fn run(input: &WarnockInput) -> (Vec<Decision>, WarnockStepper, usize) {
    let mut stepper = Warnock::stepper(input).expect("valid input");
    let mut out = Vec::new();
    let mut steps = 0;
    while stepper.step(&mut out).is_some() {
        steps += 1;
    }
    (out, stepper, steps)
}

fn ids(input: &WarnockInput, items: &[Decision]) -> Vec<Vec<i64>> {
    let output = Warnock::output(input, items);
    output["ids"]
        .as_array()
        .expect("complete")
        .iter()
        .map(|row| {
            row.as_array()
                .expect("a row")
                .iter()
                .map(|v| v.as_i64().expect("an id"))
                .collect()
        })
        .collect()
}

/// Whether the span rule covers the integer point (x, y) of a polygon's projection, computed here
/// in floating point from the raw vertices: an odd number of edges with ymin <= y < ymax cross
/// scanline y at or left of x.
fn span_covers(polygon: &[[f64; 3]], x: f64, y: f64) -> bool {
    let mut crossings = 0;
    for (i, a) in polygon.iter().enumerate() {
        let b = polygon[(i + 1) % polygon.len()];
        let (low, high) = if a[1] <= b[1] { (*a, b) } else { (b, *a) };
        if low[1] <= y && y < high[1] {
            let at = low[0] + (y - low[1]) * (high[0] - low[0]) / (high[1] - low[1]);
            if at <= x {
                crossings += 1;
            }
        }
    }
    crossings % 2 == 1
}

/// A z-buffer written here from the raw vertices with the span rule: ids, and per pixel the gap
/// between the two nearest depths.
fn z_buffer(
    polygons: &[Vec<[f64; 3]>],
    width: usize,
    height: usize,
) -> (Vec<Vec<i64>>, Vec<Vec<f64>>) {
    let mut ids = vec![vec![-1; width]; height];
    let mut best = vec![vec![f64::INFINITY; width]; height];
    let mut second = vec![vec![f64::INFINITY; width]; height];
    for (id, polygon) in polygons.iter().enumerate() {
        for y in 0..height {
            for x in 0..width {
                if !span_covers(polygon, x as f64, y as f64) {
                    continue;
                }
                let Some(z) = visible::depth(polygon, x as f64, y as f64) else {
                    continue;
                };
                if z < best[y][x] {
                    second[y][x] = best[y][x];
                    best[y][x] = z;
                    ids[y][x] = id as i64;
                } else if z < second[y][x] {
                    second[y][x] = z;
                }
            }
        }
    }
    let gaps = best
        .iter()
        .zip(&second)
        .map(|(b, s)| b.iter().zip(s).map(|(b, s)| s - b).collect())
        .collect();
    (ids, gaps)
}

/// The decided cells cover every pixel exactly once; case 1 cells hold no polygon's pixel, case 3
/// and 4 cells one polygon throughout, pixel cells are single pixels.
fn check_cells(input: &WarnockInput, items: &[Decision], image: &[Vec<i64>], case: &str) {
    let (w, h) = (input.width as usize, input.height as usize);
    let mut seen = vec![vec![0_u32; w]; h];
    for item in items {
        let cell = item.cell;
        assert!(cell.x0 < cell.x1 && cell.y0 < cell.y1, "{case}: empty cell");
        for row in &mut seen[cell.y0 as usize..cell.y1 as usize] {
            for count in &mut row[cell.x0 as usize..cell.x1 as usize] {
                *count += 1;
            }
        }
        let pixels = || {
            (cell.y0 as usize..cell.y1 as usize)
                .flat_map(move |y| (cell.x0 as usize..cell.x1 as usize).map(move |x| (x, y)))
        };
        match (item.case, &item.fill) {
            (Case::NoPolygon, Fill::Background) => {
                assert!(
                    pixels().all(|(x, y)| image[y][x] == -1),
                    "{case}: case 1 cell {cell:?}"
                );
            }
            (Case::OnePolygon, Fill::Pixels { id, .. }) => {
                let id = *id as i64;
                assert!(
                    pixels().all(|(x, y)| image[y][x] == -1 || image[y][x] == id),
                    "{case}: case 2 cell {cell:?}"
                );
            }
            (Case::Surrounded | Case::NearestSurrounding, Fill::Polygon(id)) => {
                let id = *id as i64;
                assert!(
                    pixels().all(|(x, y)| image[y][x] == id),
                    "{case}: cell {cell:?}"
                );
            }
            (Case::Pixel, Fill::Background | Fill::Polygon(_)) => {
                assert_eq!(cell.area(), 1, "{case}: a pixel cell");
            }
            other => panic!("{case}: case and fill disagree: {other:?}"),
        }
    }
    assert!(
        seen.iter().flatten().all(|c| *c == 1),
        "{case}: the cells are not a partition"
    );
}

#[test]
fn random_scenes_show_the_nearest_face() {
    let mut rng = Rng(0x3a2_70c4);
    let (w, h) = (40_u32, 30_u32);
    let mut compared = 0;
    let mut exact = 0;
    let mut counts = [0_usize; 5];
    for case in 0..48 {
        let polygons = if case % 4 == 3 {
            cyclic_triple(&mut rng, f64::from(w), f64::from(h))
        } else {
            let count = rng.int(1, 9) as usize;
            random_scene(&mut rng, count, f64::from(w), f64::from(h))
        };
        let split = if case % 2 == 0 {
            SplitRule::Quadrants
        } else {
            SplitRule::Vertices
        };
        let input = input(polygons, w, h, split);
        let polygons = visible::vertices(&input.polygons);
        let (items, stepper, steps) = run(&input);
        let image = ids(&input, &items);
        let name = format!("case {case}");
        check_cells(&input, &items, &image, &name);
        assert!(steps <= 4 * (w * h) as usize + 1, "{name}: {steps} steps");
        for (total, count) in counts.iter_mut().zip(stepper.case_counts()) {
            *total += count;
        }
        let (reference, gaps) = z_buffer(&polygons, w as usize, h as usize);
        for y in 0..h as usize {
            for x in 0..w as usize {
                if let Some(expected) = visible::nearest(&polygons, x as f64, y as f64, 1e-6) {
                    let expected = expected.map_or(-1, |id| id as i64);
                    assert_eq!(image[y][x], expected, "{name}: pixel ({x}, {y})");
                    compared += 1;
                }
                // Pixel for pixel the same as a z-buffer, away from near ties of depth (the gap is
                // NaN where no polygon covers the pixel).
                if gaps[y][x].is_nan() || gaps[y][x] > 1e-9 {
                    assert_eq!(
                        image[y][x], reference[y][x],
                        "{name}: z-buffer at ({x}, {y})"
                    );
                    exact += 1;
                }
            }
        }
    }
    assert!(compared > 40_000, "only {compared} pixels compared");
    assert!(
        exact > 50_000,
        "only {exact} pixels compared with the z-buffer"
    );
    // Cases 1 to 4 all occur in such scenes; a one-pixel cell almost always falls under one of them
    // too (its one sample is inside or outside each polygon), so the pixel rule is left to samples
    // on edges (tested below).
    assert!(counts[..4].iter().all(|c| *c > 0), "case counts {counts:?}");
}

fn square(x0: f64, y0: f64, x1: f64, y1: f64, z: f64) -> Vec<[f64; 3]> {
    vec![[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z]]
}

/// Samples on a polygon's edge: in a one-pixel cell the polygon is neither surrounding nor outside,
/// so with another polygon there the pixel is decided by depth, by the shared rule (left and bottom
/// edges cover their samples, right and top edges do not).
#[test]
fn pixels_on_edges_are_decided_by_depth() {
    let scene = input(
        vec![
            square(-1.0, -1.0, 20.0, 20.0, 8.0),
            square(2.0, 2.0, 6.0, 6.0, 3.0),
        ],
        10,
        10,
        SplitRule::Quadrants,
    );
    let polygons = visible::vertices(&scene.polygons);
    let (items, stepper, _) = run(&scene);
    let image = ids(&scene, &items);
    assert!(stepper.case_counts()[4] > 0, "{:?}", stepper.case_counts());
    for item in &items {
        if item.case == Case::Pixel {
            let (x, y) = (item.cell.x0, item.cell.y0);
            let on_edge = (x == 2 || x == 6) && (2..=6).contains(&y)
                || (y == 2 || y == 6) && (2..=6).contains(&x);
            assert!(on_edge, "pixel rule at ({x}, {y})");
        }
    }
    let (reference, _) = z_buffer(&polygons, 10, 10);
    assert_eq!(image, reference);
    assert_eq!(image[2][2], 1);
    assert_eq!(image[5][2], 1);
    assert_eq!(image[6][3], 0, "the top edge does not cover");
    assert_eq!(image[3][6], 0, "the right edge does not cover");
}

#[test]
fn simple_scenes_take_the_expected_cases() {
    // One polygon inside the image: case 2 at once.
    let one = input(
        vec![square(2.5, 3.5, 9.5, 7.5, 4.0)],
        16,
        16,
        SplitRule::Quadrants,
    );
    let (items, stepper, steps) = run(&one);
    assert_eq!(items.len(), 1);
    assert_eq!(items[0].case, Case::OnePolygon);
    assert_eq!(stepper.case_counts(), [0, 1, 0, 0, 0]);
    assert_eq!(steps, 3, "start, classify, decide");
    let image = ids(&one, &items);
    assert_eq!(image.iter().flatten().filter(|id| **id == 0).count(), 7 * 4);

    // One polygon over the whole image: case 3 at once.
    let all = input(
        vec![square(-1.0, -1.0, 20.0, 20.0, 4.0)],
        16,
        16,
        SplitRule::Quadrants,
    );
    let (items, _, _) = run(&all);
    assert_eq!(items.len(), 1);
    assert_eq!(items[0].case, Case::Surrounded);

    // A near polygon over the whole image and one behind it: case 4 at once.
    let behind = input(
        vec![
            square(3.0, 3.0, 9.0, 9.0, 8.0),
            square(-1.0, -1.0, 20.0, 20.0, 4.0),
        ],
        16,
        16,
        SplitRule::Quadrants,
    );
    let (items, _, _) = run(&behind);
    assert_eq!(items.len(), 1);
    assert_eq!(items[0].case, Case::NearestSurrounding);
    assert_eq!(items[0].fill, Fill::Polygon(1));

    // No polygon in the image: case 1 at once.
    let away = input(
        vec![square(30.0, 30.0, 40.0, 40.0, 4.0)],
        16,
        16,
        SplitRule::Quadrants,
    );
    let (items, _, _) = run(&away);
    assert_eq!(items.len(), 1);
    assert_eq!(items[0].case, Case::NoPolygon);

    // The small polygon in front of the big one cannot be decided by case 4 at the top: the quadrants
    // away from it are case 4 (or 3) cells, and it shows.
    let front = input(
        vec![
            square(-1.0, -1.0, 20.0, 20.0, 8.0),
            square(5.5, 5.5, 9.5, 9.5, 3.0),
        ],
        16,
        16,
        SplitRule::Quadrants,
    );
    let (items, stepper, _) = run(&front);
    assert!(items.len() > 1);
    assert!(stepper.case_counts()[3] > 0, "{:?}", stepper.case_counts());
    let image = ids(&front, &items);
    assert_eq!(image[7][7], 1);
    assert_eq!(image[2][2], 0);
    assert_eq!(image.iter().flatten().filter(|id| **id == 1).count(), 16);
}

/// Fig. 7.13 (b): a polygon behind the surrounding one everywhere inside it, whose plane comes nearer
/// beyond its own extent. The corner test must fail in cells reaching that far, though the
/// surrounding polygon is in front there, and the cells near the hidden polygon pass it.
#[test]
fn the_corner_test_of_case_four() {
    let input = presets::corner_test();
    let (items, stepper, _) = run(&input);
    let image = ids(&input, &items);
    assert!(
        image.iter().flatten().all(|id| *id == 0),
        "the hidden polygon never shows"
    );
    // The whole image, where polygon 0 surrounds and polygon 1 intersects, is not decided at once.
    assert!(items.len() > 1);
    assert!(stepper.subdivisions() >= 1);
    // Cells decided by case 4 lie where polygon 1's plane is behind polygon 0 at all their corners:
    // x <= 3 (1's plane reaches z = 5 at x = 3.25).
    let mut case4 = 0;
    for item in &items {
        if item.case == Case::NearestSurrounding {
            assert!(item.cell.x1 - 1 <= 3, "case 4 at {:?}", item.cell);
            case4 += 1;
        }
    }
    assert!(case4 > 0, "the test passes in small cells");

    // The other way round it must fail for good: a polygon in front inside the cell.
    let mut flipped = presets::corner_test();
    for v in &mut flipped.polygons[1].vertices {
        v[2] = 2.0;
    }
    let polygons = visible::vertices(&flipped.polygons);
    let (items, _, _) = run(&flipped);
    let image = ids(&flipped, &items);
    assert_eq!(image[5][2], 1, "the near polygon shows");
    assert_eq!(image, z_buffer(&polygons, 16, 16).0);
    for item in &items {
        if item.case == Case::NearestSurrounding {
            assert_eq!(
                item.fill,
                Fill::Polygon(1),
                "only the near polygon wins case 4: {item:?}"
            );
        }
    }
}

#[test]
fn the_splitting_rules_agree_and_vertices_split_elsewhere() {
    let quadrants = presets::simple();
    let vertices = presets::simple_around_vertices();
    let (a, sa, _) = run(&quadrants);
    let (b, sb, _) = run(&vertices);
    assert_eq!(ids(&quadrants, &a), ids(&vertices, &b));
    assert_ne!(
        a.iter().map(|d| d.cell).collect::<Vec<_>>(),
        b.iter().map(|d| d.cell).collect::<Vec<_>>()
    );
    // Splitting around vertices needs fewer cells here.
    assert!(
        sb.subdivisions() < sa.subdivisions(),
        "{} vs {}",
        sb.subdivisions(),
        sa.subdivisions()
    );
}

#[test]
fn runs_are_well_formed() {
    for (name, input) in presets::all() {
        let entry = Registered::<Warnock>::boxed();
        let value = serde_json::to_value(&input).expect("serializes");
        let mut run = entry.start(&value).expect("valid");
        let total = run.total_steps();
        assert!(total > 3 && total < 5000, "{name}: {total} steps");
        let lines = run.listing().len();
        run.seek(total);
        let last = run.output();
        assert!(!last.is_null());
        for step in 0..=total {
            run.seek(step);
            if let Some(event) = run.event() {
                assert!(usize::from(event.line) < lines);
            }
            let output = run.output();
            if step < total {
                assert!(
                    output.is_null(),
                    "{name}: output before the end, step {step}"
                );
            } else {
                assert_eq!(output, last);
            }
            assert!(!run.info().narration.is_empty());
            assert!(run.scene().space.is_none());
        }
    }
}

#[test]
fn bad_input_is_refused_by_name() {
    let entry = Registered::<Warnock>::boxed();
    let mut value = serde_json::to_value(presets::simple()).expect("serializes");
    value["split"] = serde_json::json!("halves");
    assert!(entry.start(&value).is_err());
    let mut value = serde_json::to_value(presets::simple()).expect("serializes");
    value["polygons"][0]["vertices"][1][2] = serde_json::json!(12.0);
    let error = entry.start(&value).err().expect("refused").to_string();
    assert!(error.contains("polygons[0]"), "{error}");
    let mut value = serde_json::to_value(presets::simple()).expect("serializes");
    value["height"] = serde_json::json!(0);
    assert!(entry.start(&value).is_err());
}

#[test]
fn a_full_buffer_stays_within_bounds() {
    let mut rng = Rng(0xb16_70c4);
    let polygons = random_scene(&mut rng, 30, 256.0, 256.0);
    let input = input(polygons, 256, 256, SplitRule::Quadrants);
    let (items, _, steps) = run(&input);
    assert!(steps <= 4 * 256 * 256 + 1);
    let decided: usize = items.iter().map(|d| d.cell.area()).sum();
    assert_eq!(decided, 256 * 256);
}

/// `covered_pixels`, which every visible-surface image is painted with, against the span rule
/// decided exactly pixel by pixel, on random convex and concave polygons with vertices on a
/// quarter grid (so crossings often land exactly on pixels and edges on scanlines).
#[test]
fn covered_pixels_follow_the_span_rule_exactly() {
    let mut rng = Rng(0xc0_7e2e);
    let (mut covered, mut on_edges) = (0, 0);
    for case in 0..400 {
        let count = rng.int(3, 9) as usize;
        let quarter: Vec<[i64; 2]> = (0..count)
            .map(|_| [rng.int(-8, 88), rng.int(-8, 88)])
            .collect();
        let points: Vec<stepwise_core::DVec2> = quarter
            .iter()
            .map(|[x, y]| stepwise_core::DVec2::new(*x as f64 / 4.0, *y as f64 / 4.0))
            .collect();
        let got: std::collections::BTreeSet<[usize; 2]> =
            covered_pixels(&points, 20, 20).into_iter().collect();
        for y in 0..20_i64 {
            for x in 0..20_i64 {
                let expected = visible::span_rule_covers(&quarter, 4, x, y);
                let pixel = [x as usize, y as usize];
                assert_eq!(
                    got.contains(&pixel),
                    expected,
                    "case {case}: pixel ({x}, {y}) of {quarter:?} / 4"
                );
                covered += usize::from(expected);
                // A crossing exactly on the pixel: where the rule alone decides.
                let on_edge = quarter
                    .iter()
                    .zip(quarter.iter().cycle().skip(1))
                    .any(|(a, b)| {
                        let (px, py) = (x * 4, y * 4);
                        let (low, high) = if a[1] <= b[1] { (a, b) } else { (b, a) };
                        low[1] <= py
                            && py < high[1]
                            && low[0] * (high[1] - low[1]) + (py - low[1]) * (high[0] - low[0])
                                == px * (high[1] - low[1])
                    });
                on_edges += usize::from(on_edge);
            }
        }
    }
    assert!(covered > 20_000, "only {covered} pixels covered");
    assert!(on_edges > 300, "only {on_edges} pixels on an edge");
}
