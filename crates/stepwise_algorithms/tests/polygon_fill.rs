//! The ET/AET fill against an independent per-pixel classifier of the span rules, the script's
//! worked example (Fig. 6.10, 6.14), and the AET's invariants after every step.

use std::collections::BTreeSet;

use proptest::prelude::*;
use stepwise_algorithms::polygon::{
    PolygonInput, SCALE, Span, parity_fill::ParityStepper, presets, scanline::ScanlineStepper,
};
use stepwise_core::Stepper;

/// Runs the ET/AET fill and returns its spans, checking the AET invariants after every step.
fn scanline_fill(polygons: &[Vec<[f64; 2]>]) -> Vec<Span> {
    let input = PolygonInput {
        vertices: None,
        polygons: Some(polygons.to_vec()),
    };
    let mut stepper = ScanlineStepper::new(input.to_exact().expect("valid")).expect("in bounds");
    let mut spans = Vec::new();
    while stepper.step(&mut spans).is_some() {
        let (y, entries) = stepper.aet_state();
        // Entries leave when y reaches their ymax, before anything is filled.
        assert!(
            entries.iter().all(|(ymax, _)| *ymax >= y),
            "an entry outlived its ymax"
        );
        if stepper.about_to_fill() {
            assert!(
                entries.iter().all(|(ymax, _)| *ymax > y),
                "an entry with y >= ymax at fill time"
            );
            let xs = stepper.aet_xs();
            assert!(
                xs.windows(2).all(|w| w[0].cmp_exact(w[1]).is_le()),
                "AET not sorted at fill time"
            );
        }
    }
    spans
}

/// Runs the three-step fill; its spans must equal the ET/AET fill's, span for span.
fn parity_fill(polygons: &[Vec<[f64; 2]>]) -> Vec<Span> {
    let input = PolygonInput {
        vertices: None,
        polygons: Some(polygons.to_vec()),
    };
    let mut stepper = ParityStepper::new(input.to_exact().expect("valid"));
    let mut spans = Vec::new();
    while stepper.step(&mut spans).is_some() {}
    spans
}

/// Spans as `(y, x_start, x_end)`, in order: the two fills write them in different orders.
fn sorted(spans: &[Span]) -> Vec<(i64, i64, i64)> {
    let mut spans: Vec<(i64, i64, i64)> = spans.iter().map(|s| (s.y, s.x_start, s.x_end)).collect();
    spans.sort_unstable();
    spans
}

fn pixels(spans: &[Span]) -> BTreeSet<[i64; 2]> {
    spans
        .iter()
        .flat_map(|s| (s.x_start..=s.x_end).map(move |x| [x, s.y]))
        .collect()
}

/// The span rules decided pixel by pixel, independently of any edge table: pixel (x, y) is inside
/// a polygon when an odd number of its edges with ymin <= y < ymax cross scanline y at or left of x
/// (exact rational comparison); several polygons accumulate.
fn classify(polygons: &[Vec<[f64; 2]>]) -> BTreeSet<[i64; 2]> {
    let scale = SCALE as f64;
    let mut inside = BTreeSet::new();
    for polygon in polygons {
        let points: Vec<[i128; 2]> = polygon
            .iter()
            .map(|p| {
                [
                    (p[0] * scale).round() as i128,
                    (p[1] * scale).round() as i128,
                ]
            })
            .collect();
        let lo_y = points.iter().map(|p| p[1]).min().unwrap_or(0) / i128::from(SCALE) - 2;
        let hi_y = points.iter().map(|p| p[1]).max().unwrap_or(0) / i128::from(SCALE) + 2;
        let lo_x = points.iter().map(|p| p[0]).min().unwrap_or(0) / i128::from(SCALE) - 2;
        let hi_x = points.iter().map(|p| p[0]).max().unwrap_or(0) / i128::from(SCALE) + 2;
        for y in lo_y..=hi_y {
            let ys = y * i128::from(SCALE);
            for x in lo_x..=hi_x {
                let xs = x * i128::from(SCALE);
                let mut crossings = 0;
                for i in 0..points.len() {
                    let (a, b) = (points[i], points[(i + 1) % points.len()]);
                    let (low, high) = if a[1] <= b[1] { (a, b) } else { (b, a) };
                    if !(low[1] <= ys && ys < high[1]) {
                        continue;
                    }
                    // crossing x = low.x + (ys - low.y) * (high.x - low.x) / (high.y - low.y) <= xs
                    let dy = high[1] - low[1];
                    if low[0] * dy + (ys - low[1]) * (high[0] - low[0]) <= xs * dy {
                        crossings += 1;
                    }
                }
                if crossings % 2 == 1 {
                    inside.insert([x as i64, y as i64]);
                }
            }
        }
    }
    inside
}

#[test]
fn the_scripts_example_polygon() {
    let spans = scanline_fill(&[presets::concave()]);
    let on_8: Vec<(i64, i64)> = spans
        .iter()
        .filter(|s| s.y == 8)
        .map(|s| (s.x_start, s.x_end))
        .collect();
    // Fig. 6.10: scanline 8 meets a = 2, b = 4.5, c = 8.5, d = 13; right ends are open.
    assert_eq!(on_8, [(2, 4), (9, 12)]);
    // Vertex B (7, 1) is the ymin of AB and BC: a zero-width span, no pixel (see errata).
    assert!(spans.iter().all(|s| s.y != 1));
    // F (2, 9) is the ymax of both its edges: scanline 9 starts right of it.
    assert!(pixels(&spans).iter().all(|p| *p != [2, 9]));
    assert_eq!(pixels(&spans), classify(&[presets::concave()]));
}

#[test]
fn the_edge_table_of_fig_6_14() {
    let algorithm = stepwise_algorithms::find("polygon.scanline").expect("registered");
    let mut run = algorithm
        .start(&serde_json::json!({ "vertices": presets::concave() }))
        .expect("valid");
    run.seek(6); // all six edges inserted
    let info = run.info();
    let et = &info.tables[0];
    let rows: Vec<Vec<&str>> = et
        .rows
        .iter()
        .map(|r| r.iter().map(String::as_str).collect())
        .collect();
    assert_eq!(
        rows,
        [
            ["1", "AB", "3", "7", "-2 1/2"],
            ["1", "BC", "5", "7", "1 1/2"],
            ["3", "FA", "9", "2", "0"],
            ["5", "CD", "11", "13", "0"],
            ["7", "EF", "9", "7", "-2 1/2"],
            ["7", "DE", "11", "7", "1 1/2"],
        ]
    );
}

#[test]
fn presets_match_the_classifier() {
    for polygon in [
        presets::concave(),
        presets::horizontal_edges(),
        presets::sliver(),
        presets::star(),
    ] {
        let expected = classify(std::slice::from_ref(&polygon));
        assert_eq!(
            pixels(&scanline_fill(std::slice::from_ref(&polygon))),
            expected,
            "{polygon:?}"
        );
        assert_eq!(
            pixels(&parity_fill(std::slice::from_ref(&polygon))),
            expected,
            "{polygon:?}"
        );
    }
}

#[test]
fn horizontal_edges_fill_the_bottom_not_the_top() {
    let spans = scanline_fill(&[presets::horizontal_edges()]);
    let filled = pixels(&spans);
    assert!(
        filled.contains(&[1, 1]) && filled.contains(&[5, 1]),
        "lower edge AB is drawn"
    );
    assert!(
        !filled.iter().any(|p| p[1] == 9),
        "upper edges are not drawn"
    );
}

#[test]
fn several_polygons_accumulate() {
    let a = vec![[0.0, 0.0], [6.0, 0.0], [6.0, 6.0], [0.0, 6.0]];
    let b = vec![[3.0, 3.0], [9.0, 3.0], [9.0, 9.0], [3.0, 9.0]];
    let both = pixels(&scanline_fill(&[a.clone(), b.clone()]));
    assert!(
        both.contains(&[4, 4]),
        "the overlap is filled, not cancelled"
    );
    assert_eq!(both, classify(&[a, b]));
}

/// Slivers reaching the edges of the coordinate bound: the AET keeps its numbers in 64 bits, and
/// these take them to their largest (the longest edges, the steepest and the flattest slopes). The
/// spans must be the parity fill's, whose arithmetic is 128-bit, and each span's ends are checked
/// against the crossings computed here in 128 bits.
#[test]
fn slivers_at_the_coordinate_bound_fill_exactly() {
    let bound = stepwise_algorithms::polygon::POLYGON_BOUND;
    // The fill limit allows a bounding box of 2^24 pixels: 131,072 x 128 at most across.
    let slivers = [
        vec![
            [-bound, -bound],
            [bound, -bound + 127.0],
            [bound - 0.25, -bound + 127.0],
        ],
        vec![[-bound, 0.0], [bound, 0.25], [bound, 1.75]],
        vec![
            [bound, -bound],
            [bound - 127.0, bound],
            [bound - 127.0, bound - 0.75],
        ],
        vec![
            [bound, bound],
            [bound - 0.5, bound],
            [-bound, bound - 127.0],
        ],
    ];
    for sliver in slivers {
        let polygons = [sliver.clone()];
        let spans = scanline_fill(&polygons);
        assert!(!spans.is_empty(), "{sliver:?} fills some pixels");
        assert_eq!(
            sorted(&spans),
            sorted(&parity_fill(&polygons)),
            "{sliver:?}"
        );
        let scale = i128::from(SCALE);
        let points: Vec<[i128; 2]> = sliver
            .iter()
            .map(|p| [(p[0] * SCALE as f64) as i128, (p[1] * SCALE as f64) as i128])
            .collect();
        for span in &spans {
            // The crossings of scanline y, as exact fractions num / den.
            let ys = i128::from(span.y) * scale;
            let mut crossings: Vec<(i128, i128)> = (0..points.len())
                .filter_map(|i| {
                    let (a, b) = (points[i], points[(i + 1) % points.len()]);
                    let (low, high) = if a[1] <= b[1] { (a, b) } else { (b, a) };
                    (low[1] <= ys && ys < high[1]).then(|| {
                        let dy = high[1] - low[1];
                        (low[0] * dy + (ys - low[1]) * (high[0] - low[0]), dy)
                    })
                })
                .collect();
            crossings.sort_by(|a, b| (a.0 * b.1).cmp(&(b.0 * a.1)));
            let ceil_pixel = |(num, den): (i128, i128)| {
                i64::try_from(-((-num).div_euclid(den * scale))).expect("within the bound")
            };
            assert_eq!(crossings.len(), 2, "a sliver crosses a scanline twice");
            assert_eq!(
                (span.x_start, span.x_end),
                (ceil_pixel(crossings[0]), ceil_pixel(crossings[1]) - 1),
                "{sliver:?} at y = {}",
                span.y
            );
        }
    }
}

/// The stepper's constructor is public and takes scaled coordinates unchecked: numbers that would
/// leave 64 bits anywhere in an edge's run are refused, not wrapped.
#[test]
fn coordinates_beyond_64_bit_runs_are_refused() {
    // The numerator of 1/m is SCALE * 2^52 = 2^62, which fits, and x starts at 0; x after its second
    // increment (of ten) would not fit.
    let steep = vec![vec![[0, 0], [1 << 52, 10 * SCALE], [0, 10 * SCALE]]];
    let error = ScanlineStepper::new(steep).expect_err("refused");
    assert!(error.to_string().contains("field `polygons`"), "{error}");
    let within = vec![vec![[0, 0], [1 << 36, 10 * SCALE], [0, 10 * SCALE]]];
    assert!(ScanlineStepper::new(within).is_ok());
}

fn coordinate(quarters: bool) -> impl Strategy<Value = f64> {
    if quarters {
        (-80_i32..80).prop_map(|q| f64::from(q) / 4.0).boxed()
    } else {
        (-20_i32..20).prop_map(f64::from).boxed()
    }
}

fn polygon(quarters: bool) -> impl Strategy<Value = Vec<[f64; 2]>> {
    prop::collection::vec(
        (coordinate(quarters), coordinate(quarters)).prop_map(|(x, y)| [x, y]),
        3..12,
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn integer_polygons_match_the_classifier(p in polygon(false)) {
        let expected = classify(std::slice::from_ref(&p));
        prop_assert_eq!(pixels(&scanline_fill(std::slice::from_ref(&p))), expected.clone());
        prop_assert_eq!(pixels(&parity_fill(std::slice::from_ref(&p))), expected);
        prop_assert_eq!(sorted(&parity_fill(std::slice::from_ref(&p))), sorted(&scanline_fill(&[p])));
    }

    #[test]
    fn quarter_integer_polygons_match_the_classifier(p in polygon(true)) {
        let expected = classify(std::slice::from_ref(&p));
        prop_assert_eq!(pixels(&scanline_fill(std::slice::from_ref(&p))), expected.clone());
        prop_assert_eq!(pixels(&parity_fill(std::slice::from_ref(&p))), expected);
        prop_assert_eq!(sorted(&parity_fill(std::slice::from_ref(&p))), sorted(&scanline_fill(&[p])));
    }

    #[test]
    fn several_random_polygons_match_the_classifier(a in polygon(true), b in polygon(false)) {
        let both = [a.clone(), b.clone()];
        let expected = classify(&both);
        prop_assert_eq!(pixels(&scanline_fill(&both)), expected.clone());
        prop_assert_eq!(pixels(&parity_fill(&both)), expected);
        prop_assert_eq!(sorted(&parity_fill(&both)), sorted(&scanline_fill(&both)));
    }
}
