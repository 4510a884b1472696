//! The polygon clippers (script 5.3.2 Sutherland-Hodgman, 5.3.3 Liang-Barsky): the script's worked
//! example stage by stage, and on thousands of random subjects the area of every result against an
//! exact reference that shares no code with the clippers, plus agreement, containment, inside and
//! outside subjects, input validation and the tables at every step.

use std::cmp::Ordering;
use std::ops::{Add, Mul, Neg, Sub};

use serde_json::{Value, json};
use stepwise_algorithms::clip::PolygonClipInput;
use stepwise_algorithms::clip::liang_barsky_polygon::{
    LbItem, LiangBarskyPolygon, VertexKind, enclosing_example,
};
use stepwise_algorithms::clip::sutherland_hodgman::{
    MAX_CLIP_EDGES, ShItem, SutherlandHodgman, hexagon_example, script_example,
};
use stepwise_core::{AlgorithmSpec, DVec2, Registered, Run, Stepper, VarValue};

// ---------------------------------------------------------------------------------------------
// Running the clippers

fn sh_items(input: &PolygonClipInput) -> Vec<ShItem> {
    let mut stepper = SutherlandHodgman::stepper(input).expect("valid input");
    let mut items = Vec::new();
    while stepper.step(&mut items).is_some() {}
    items
}

fn lb_items(input: &PolygonClipInput) -> Vec<LbItem> {
    let mut stepper = LiangBarskyPolygon::stepper(input).expect("valid input");
    let mut items = Vec::new();
    while stepper.step(&mut items).is_some() {}
    items
}

/// The `polygon` of an output, which must not be `null`.
fn polygon_of(output: &Value) -> Vec<[f64; 2]> {
    serde_json::from_value(output["polygon"].clone()).expect("a finished polygon")
}

fn sh_result(input: &PolygonClipInput) -> Vec<[f64; 2]> {
    polygon_of(&SutherlandHodgman::output(input, &sh_items(input)))
}

fn lb_result(input: &PolygonClipInput) -> Vec<[f64; 2]> {
    polygon_of(&LiangBarskyPolygon::output(input, &lb_items(input)))
}

/// Each stage's `Q`, from the items written.
fn sh_stages(items: &[ShItem]) -> Vec<Vec<[f64; 2]>> {
    let mut stages: Vec<Vec<[f64; 2]>> = Vec::new();
    for item in items {
        match *item {
            ShItem::Vertex { stage, at } => {
                stages.resize_with(stages.len().max(stage + 1), Vec::new);
                stages[stage].push([at.x, at.y]);
            }
            ShItem::Result { stage } => stages.resize_with(stages.len().max(stage + 1), Vec::new),
        }
    }
    stages
}

fn shoelace(points: &[[f64; 2]]) -> f64 {
    let n = points.len();
    (0..n)
        .map(|i| {
            let (a, b) = (points[i], points[(i + 1) % n]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum::<f64>()
        / 2.0
}

fn window_input(window: [f64; 4], polygon: Vec<[f64; 2]>) -> PolygonClipInput {
    PolygonClipInput {
        window: Some(window),
        clip: None,
        polygon,
    }
}

// ---------------------------------------------------------------------------------------------
// The worked example

fn points(list: &[(f64, f64)]) -> Vec<[f64; 2]> {
    list.iter().map(|&(x, y)| [x, y]).collect()
}

#[test]
fn the_scripts_example_comes_out_stage_by_stage() {
    let input = script_example();
    let stages = sh_stages(&sh_items(&input));
    let expected = [
        points(&[
            (0.5, -1.5),
            (-1.0, -1.5),
            (-1.0, 2.0),
            (1.5, 2.0),
            (1.5, 0.0),
            (0.5, 0.0),
            (0.5, 1.5),
            (-1.0, 1.5),
            (-1.0, 0.0),
        ]),
        points(&[
            (0.5, -1.5),
            (-1.0, -1.5),
            (-1.0, 1.0),
            (1.5, 1.0),
            (1.5, 0.0),
            (0.5, 0.0),
            (0.5, 1.0),
            (-1.0, 1.0),
            (-1.0, 0.0),
        ]),
        points(&[
            (0.5, -1.5),
            (-1.0, -1.5),
            (-1.0, 1.0),
            (1.0, 1.0),
            (1.0, 0.0),
            (0.5, 0.0),
            (0.5, 1.0),
            (-1.0, 1.0),
            (-1.0, 0.0),
        ]),
        points(&[
            (-1.0, -1.0),
            (-1.0, 1.0),
            (1.0, 1.0),
            (1.0, 0.0),
            (0.5, 0.0),
            (0.5, 1.0),
            (-1.0, 1.0),
            (-1.0, 0.0),
            (0.0, -1.0),
        ]),
    ];
    assert_eq!(stages.len(), 4, "left, top, right, bottom");
    for (stage, (got, want)) in stages.iter().zip(&expected).enumerate() {
        assert_eq!(got, want, "stage {}", stage + 1);
    }
    assert_eq!(sh_result(&input), expected[3]);
    // The result winds clockwise, as the subject does: area -1.
    assert!((shoelace(&expected[3]) + 1.0).abs() < 1e-12);
}

#[test]
fn the_scripts_example_table_has_the_scripts_columns() {
    let input = script_example();
    let mut stepper = SutherlandHodgman::stepper(&input).expect("valid");
    let mut items = Vec::new();
    while stepper.step(&mut items).is_some() {}
    let tables = stepper.tables();
    let stages = tables.last().expect("the table of stages");
    assert_eq!(
        stages.columns,
        [
            "",
            "original",
            "after left",
            "after top",
            "after right",
            "after bottom"
        ]
    );
    assert_eq!(stages.rows.len(), 9);
    assert_eq!(
        stages.rows[2],
        ["3", "(-2, 2)", "(-1, 2)", "(-1, 1)", "(-1, 1)", "(1, 1)"]
    );
    assert_eq!(stages.rows[8][5], "(0, -1)");
}

#[test]
fn liang_barsky_gives_the_same_polygon_for_the_scripts_example() {
    use VertexKind::{Corner, End, Entering, Leaving};
    let input = script_example();
    assert_eq!(lb_result(&input), sh_result(&input));
    let kinds = lb_kinds(&input);
    // P1P2, P2P3 and P3P4 run outside and each enters a corner region at tOut2: (-1, -1), (-1, 1)
    // and (1, 1); P7P8 enters the upper left one again.
    assert_eq!(
        kinds,
        [
            Corner, Corner, Corner, Entering, End, Leaving, Corner, Entering, Leaving
        ]
    );
}

fn lb_kinds(input: &PolygonClipInput) -> Vec<VertexKind> {
    lb_items(input)
        .iter()
        .filter_map(|item| match item {
            LbItem::Vertex { kind, .. } => Some(*kind),
            LbItem::Done => None,
        })
        .collect()
}

#[test]
fn a_window_around_which_the_polygon_goes_is_the_result() {
    let input = enclosing_example();
    assert_eq!(lb_kinds(&input), [VertexKind::Turning; 4]);
    let result = lb_result(&input);
    assert_eq!(
        result,
        points(&[(1.0, -1.0), (1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0)])
    );
    assert!((shoelace(&sh_result(&input)) - 4.0).abs() < 1e-12);
}

#[test]
fn the_registered_runs_end_with_the_result_and_show_nothing_before() {
    for (id, input) in [
        ("sh", script_example()),
        ("sh", hexagon_example()),
        ("lb", script_example()),
        ("lb", enclosing_example()),
    ] {
        let mut run: Box<dyn Run> = if id == "sh" {
            Registered::<SutherlandHodgman>::run(input).expect("valid")
        } else {
            Registered::<LiangBarskyPolygon>::run(input).expect("valid")
        };
        let total = run.total_steps();
        run.seek(total);
        let last = run.output();
        assert!(last["polygon"].is_array(), "{id}: {last}");
        for step in 0..total {
            run.seek(step);
            assert_eq!(run.output(), json!({ "polygon": null }), "{id} step {step}");
            let _ = run.scene();
            let info = run.info();
            assert!(!info.narration.is_empty());
        }
    }
}

#[test]
fn hexagon_preset_matches_the_reference() {
    let input = hexagon_example();
    let clip: Vec<[i64; 2]> = input
        .clip
        .as_ref()
        .expect("a clip polygon")
        .iter()
        .map(|p| [p[0] as i64 * 2, p[1] as i64 * 2])
        .collect();
    let subject: Vec<[i64; 2]> = input
        .polygon
        .iter()
        .map(|p| [p[0] as i64 * 2, p[1] as i64 * 2])
        .collect();
    let reference = reference_area(&subject, &clip).to_f64() / 4.0;
    assert!((shoelace(&sh_result(&input)) - reference).abs() < 1e-9);
    assert!(reference.abs() > 1.0, "the preset clips something");
}

// ---------------------------------------------------------------------------------------------
// Exact reference: the integral of the subject's winding number over the convex clip region.
//
// Fan the subject from its first vertex O: the triangles (O, P[i], P[i+1]) have boundaries whose
// sum is the subject's boundary (each spoke O P[i] is run once each way), so the subject's winding
// number at any point is the sum of the triangles' signed windings (+1 inside a counter-clockwise
// triangle, -1 inside a clockwise one). Integrated over the clip region C, this gives
// sum_i sign_i * area(T_i ∩ C). Each T_i ∩ C is convex: its vertices are the vertices of either
// polygon inside the other and the crossings of their edge lines lying in both; their convex hull
// gives its area. Everything is in exact rationals. The signed shoelace area of a clipper's output
// is the integral of its own winding number, so the two must agree.

#[derive(Debug, Clone, Copy)]
struct Ratio {
    n: i128,
    d: i128,
}

fn gcd(mut a: i128, mut b: i128) -> i128 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a.abs()
}

impl Ratio {
    fn new(n: i128, d: i128) -> Self {
        assert!(d != 0, "zero denominator");
        let g = gcd(n, d).max(1);
        let sign = d.signum();
        Self {
            n: sign * n / g,
            d: sign * d / g,
        }
    }

    fn int(n: i64) -> Self {
        Self {
            n: i128::from(n),
            d: 1,
        }
    }

    fn zero() -> Self {
        Self::int(0)
    }

    fn div(self, other: Self) -> Self {
        Self::new(self.n * other.d, self.d * other.n)
    }

    fn signum(self) -> i128 {
        self.n.signum()
    }

    fn to_f64(self) -> f64 {
        self.n as f64 / self.d as f64
    }
}

impl Add for Ratio {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self::new(self.n * o.d + o.n * self.d, self.d * o.d)
    }
}
impl Sub for Ratio {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        self + -o
    }
}
impl Neg for Ratio {
    type Output = Self;
    fn neg(self) -> Self {
        Self {
            n: -self.n,
            d: self.d,
        }
    }
}
impl Mul for Ratio {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        Self::new(self.n * o.n, self.d * o.d)
    }
}
impl PartialEq for Ratio {
    fn eq(&self, o: &Self) -> bool {
        self.n == o.n && self.d == o.d
    }
}
impl Eq for Ratio {}
impl PartialOrd for Ratio {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Ratio {
    fn cmp(&self, o: &Self) -> Ordering {
        (self.n * o.d).cmp(&(o.n * self.d))
    }
}

type RPoint = (Ratio, Ratio);

fn rsub(a: RPoint, b: RPoint) -> RPoint {
    (a.0 - b.0, a.1 - b.1)
}

fn rcross(a: RPoint, b: RPoint) -> Ratio {
    a.0 * b.1 - a.1 * b.0
}

/// Whether `p` is in the closed convex polygon `poly` (counter-clockwise).
fn rinside(poly: &[RPoint], p: RPoint) -> bool {
    (0..poly.len()).all(|i| {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        rcross(rsub(b, a), rsub(p, a)).signum() >= 0
    })
}

/// Where the lines `a b` and `c d` cross, if they are not parallel.
fn rline_crossing(
    from: RPoint,
    to: RPoint,
    other_from: RPoint,
    other_to: RPoint,
) -> Option<RPoint> {
    let (along, other) = (rsub(to, from), rsub(other_to, other_from));
    let denominator = rcross(along, other);
    if denominator.signum() == 0 {
        return None;
    }
    let t = rcross(rsub(other_from, from), other).div(denominator);
    Some((from.0 + along.0 * t, from.1 + along.1 * t))
}

/// Twice the area of the convex hull of `points`.
fn hull_area2(mut points: Vec<RPoint>) -> Ratio {
    points.sort();
    points.dedup();
    if points.len() < 3 {
        return Ratio::zero();
    }
    let turn = |o: RPoint, a: RPoint, b: RPoint| rcross(rsub(a, o), rsub(b, o));
    let mut hull: Vec<RPoint> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let ordered: Vec<RPoint> = if pass == 0 {
            points.clone()
        } else {
            points.iter().rev().copied().collect()
        };
        for p in ordered {
            while hull.len() >= start + 2
                && turn(hull[hull.len() - 2], hull[hull.len() - 1], p).signum() <= 0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    let n = hull.len();
    (0..n).fold(Ratio::zero(), |sum, i| {
        sum + rcross(hull[i], hull[(i + 1) % n])
    })
}

/// The integral of the winding number of `subject` over the convex counter-clockwise `clip`,
/// times 4 (coordinates are given doubled, so that half-integers are integers).
fn reference_area(subject: &[[i64; 2]], clip: &[[i64; 2]]) -> Ratio {
    let r = |p: [i64; 2]| (Ratio::int(p[0]), Ratio::int(p[1]));
    let clip: Vec<RPoint> = clip.iter().map(|p| r(*p)).collect();
    let origin = r(subject[0]);
    let n = subject.len();
    let mut total = Ratio::zero();
    for i in 0..n {
        let (a, b) = (r(subject[i]), r(subject[(i + 1) % n]));
        let orientation = rcross(rsub(a, origin), rsub(b, origin)).signum();
        if orientation == 0 {
            continue;
        }
        let triangle = if orientation > 0 {
            vec![origin, a, b]
        } else {
            vec![origin, b, a]
        };
        let mut candidates: Vec<RPoint> = triangle
            .iter()
            .copied()
            .filter(|p| rinside(&clip, *p))
            .collect();
        candidates.extend(clip.iter().copied().filter(|p| rinside(&triangle, *p)));
        for j in 0..3 {
            for k in 0..clip.len() {
                let crossing = rline_crossing(
                    triangle[j],
                    triangle[(j + 1) % 3],
                    clip[k],
                    clip[(k + 1) % clip.len()],
                );
                if let Some(p) = crossing
                    && rinside(&clip, p)
                    && rinside(&triangle, p)
                {
                    candidates.push(p);
                }
            }
        }
        let area2 = hull_area2(candidates);
        total = if orientation > 0 {
            total + area2
        } else {
            total - area2
        };
    }
    total.div(Ratio::int(2))
}

#[test]
fn the_reference_knows_simple_cases() {
    let square = [[0, 0], [4, 0], [4, 4], [0, 4]];
    let shifted = [[2, 2], [6, 2], [6, 6], [2, 6]];
    assert_eq!(reference_area(&shifted, &square), Ratio::int(4));
    let clockwise = [[2, 6], [6, 6], [6, 2], [2, 2]];
    assert_eq!(reference_area(&clockwise, &square), Ratio::int(-4));
    // A bow tie: its two lobes wind opposite ways and cancel over a clip holding both.
    let bow_tie = [[0, 0], [4, 4], [4, 0], [0, 4]];
    assert_eq!(reference_area(&bow_tie, &square), Ratio::zero());
    let left_half = [[0, 0], [2, 0], [2, 4], [0, 4]];
    assert_eq!(reference_area(&bow_tie, &left_half), Ratio::int(4));
    let right_half = [[2, 0], [4, 0], [4, 4], [2, 4]];
    assert_eq!(reference_area(&bow_tie, &right_half), Ratio::int(-4));
    // A loop run twice winds twice.
    let twice = [[1, 1], [3, 1], [3, 3], [1, 1], [3, 1], [3, 3]];
    assert_eq!(reference_area(&twice, &square), Ratio::int(4));
}

// ---------------------------------------------------------------------------------------------
// Random inputs

/// `SplitMix64`: small, seeded, reproducible.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `low..=high`.
    fn range(&mut self, low: i64, high: i64) -> i64 {
        low + (self.next() % (high - low + 1) as u64) as i64
    }
}

/// A random subject in doubled coordinates: 3 to 12 vertices, integer or half-integer, within
/// `±reach`, sometimes with a vertex repeated.
fn random_subject(rng: &mut Rng, reach: i64, halves: bool) -> Vec<[i64; 2]> {
    let count = rng.range(3, 12) as usize;
    let step = if halves { 1 } else { 2 };
    let coordinate = |rng: &mut Rng| rng.range(-reach * 2 / step, reach * 2 / step) * step;
    let mut subject: Vec<[i64; 2]> = (0..count)
        .map(|_| [coordinate(rng), coordinate(rng)])
        .collect();
    if rng.range(0, 5) == 0 {
        let at = rng.range(0, count as i64 - 1) as usize;
        subject.insert(at, subject[at]);
    }
    subject
}

/// A random window with integer coordinates within `±reach`, doubled.
fn random_window(rng: &mut Rng, reach: i64) -> [i64; 4] {
    let pair = |rng: &mut Rng| loop {
        let (a, b) = (rng.range(-reach, reach), rng.range(-reach, reach));
        if a != b {
            return (a.min(b) * 2, a.max(b) * 2);
        }
    };
    let (xmin, xmax) = pair(rng);
    let (ymin, ymax) = pair(rng);
    [xmin, ymin, xmax, ymax]
}

/// The strict convex hull (no collinear vertices), counter-clockwise.
fn convex_hull(mut points: Vec<[i64; 2]>) -> Vec<[i64; 2]> {
    points.sort_unstable();
    points.dedup();
    if points.len() < 3 {
        return points;
    }
    let cross = |o: [i64; 2], a: [i64; 2], b: [i64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<[i64; 2]> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let ordered: Vec<[i64; 2]> = if pass == 0 {
            points.clone()
        } else {
            points.iter().rev().copied().collect()
        };
        for p in ordered {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

fn half(points: &[[i64; 2]]) -> Vec<[f64; 2]> {
    points
        .iter()
        .map(|p| [p[0] as f64 / 2.0, p[1] as f64 / 2.0])
        .collect()
}

fn window_corners(w: [i64; 4]) -> Vec<[i64; 2]> {
    vec![[w[0], w[1]], [w[2], w[1]], [w[2], w[3]], [w[0], w[3]]]
}

fn close(got: f64, want: f64) -> bool {
    (got - want).abs() <= 1e-9 * want.abs().max(1.0)
}

/// Whether every vertex lies in the closed convex `clip` (counter-clockwise), within 1e-9.
fn all_inside(result: &[[f64; 2]], clip: &[[f64; 2]]) -> bool {
    result.iter().all(|p| {
        (0..clip.len()).all(|i| {
            let (a, b) = (clip[i], clip[(i + 1) % clip.len()]);
            let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
            let cross = ex * (p[1] - a[1]) - ey * (p[0] - a[0]);
            cross >= -1e-9 * ex.hypot(ey)
        })
    })
}

/// Whether every vertex is a subject vertex or lies exactly on a window line: intersections with
/// the window get the boundary's coordinate, not a rounded one.
#[allow(clippy::float_cmp, reason = "exactness is the point")]
fn exactly_on_window_lines(result: &[[f64; 2]], subject: &[[f64; 2]], w: [f64; 4]) -> bool {
    result.iter().all(|p| {
        subject.contains(p) || p[0] == w[0] || p[0] == w[2] || p[1] == w[1] || p[1] == w[3]
    })
}

/// Whether a subject has a vertex on the window's boundary (a side or a corner).
fn touches_boundary(subject: &[[i64; 2]], w: [i64; 4]) -> (bool, bool) {
    let on_x = |x: i64| x == w[0] || x == w[2];
    let on_y = |y: i64| y == w[1] || y == w[3];
    let in_x = |x: i64| (w[0]..=w[2]).contains(&x);
    let in_y = |y: i64| (w[1]..=w[3]).contains(&y);
    let side = subject
        .iter()
        .any(|p| (on_x(p[0]) && in_y(p[1])) || (on_y(p[1]) && in_x(p[0])));
    let corner = subject.iter().any(|p| on_x(p[0]) && on_y(p[1]));
    (side, corner)
}

#[test]
fn random_subjects_against_windows_give_the_exact_area() {
    let mut rng = Rng(0x5EED_0532);
    let (mut cases, mut on_side, mut on_corner, mut empty_sh) = (0, 0, 0, 0);
    for case in 0..4000 {
        // Alternate a wide range with a tight one where vertices on the window are frequent.
        let (subject, window) = if case % 2 == 0 {
            (
                random_subject(&mut rng, 12, case % 4 == 0),
                random_window(&mut rng, 8),
            )
        } else {
            (
                random_subject(&mut rng, 4, case % 4 == 1),
                random_window(&mut rng, 3),
            )
        };
        let (side, corner) = touches_boundary(&subject, window);
        on_side += usize::from(side);
        on_corner += usize::from(corner);
        let want = reference_area(&subject, &window_corners(window)).to_f64() / 4.0;
        let w = [
            window[0] as f64 / 2.0,
            window[1] as f64 / 2.0,
            window[2] as f64 / 2.0,
            window[3] as f64 / 2.0,
        ];
        let input = window_input(w, half(&subject));
        let sh = sh_result(&input);
        let lb = lb_result(&input);
        empty_sh += usize::from(sh.is_empty());
        let clip = half(&window_corners(window));
        assert!(
            close(shoelace(&sh), want),
            "SH case {case}: area {} != {want} for {input:?}",
            shoelace(&sh)
        );
        assert!(
            close(shoelace(&lb), want),
            "LB case {case}: area {} != {want} for {input:?}",
            shoelace(&lb)
        );
        assert!(close(shoelace(&sh), shoelace(&lb)), "case {case}");
        assert!(all_inside(&sh, &clip), "SH case {case}: {sh:?}");
        assert!(all_inside(&lb, &clip), "LB case {case}: {lb:?}");
        assert!(
            exactly_on_window_lines(&sh, &input.polygon, w),
            "SH case {case}: {sh:?}"
        );
        assert!(
            exactly_on_window_lines(&lb, &input.polygon, w),
            "LB case {case}: {lb:?}"
        );
        cases += 1;
    }
    println!(
        "{cases} window cases: {on_side} with a vertex on a window side, {on_corner} on a corner, \
         {empty_sh} empty Sutherland-Hodgman results"
    );
    assert!(
        on_side > 400 && on_corner > 100,
        "degenerate cases are common"
    );
}

/// Tenths are not exact in binary: rounded differences must not decide a vertex on a window line
/// twice or not at all.
#[test]
fn decimal_coordinates_give_the_exact_area_too() {
    let mut rng = Rng(0x0DEC_1A11);
    let tenths = |points: &[[i64; 2]]| -> Vec<[f64; 2]> {
        points
            .iter()
            .map(|p| [p[0] as f64 / 10.0, p[1] as f64 / 10.0])
            .collect()
    };
    for case in 0..2000 {
        // Coordinates in tenths; vertices often on the window's lines (x = 0.3, say).
        let window = random_window(&mut rng, 6).map(|v| v / 2 * 3 + 1);
        let corners = window_corners(window);
        let count = rng.range(3, 10) as usize;
        let subject: Vec<[i64; 2]> = (0..count)
            .map(|_| {
                let mut pick = |low: i64, high: i64| match rng.range(0, 3) {
                    0 => low,
                    1 => high,
                    _ => rng.range(low - 12, high + 12),
                };
                [pick(window[0], window[2]), pick(window[1], window[3])]
            })
            .collect();
        let want = reference_area(&subject, &corners).to_f64() / 100.0;
        let w = window.map(|v| v as f64 / 10.0);
        let input = window_input(w, tenths(&subject));
        let (sh, lb) = (sh_result(&input), lb_result(&input));
        assert!(close(shoelace(&sh), want), "SH case {case}: {input:?}");
        assert!(close(shoelace(&lb), want), "LB case {case}: {input:?}");
        let clip = tenths(&corners);
        assert!(
            all_inside(&sh, &clip) && all_inside(&lb, &clip),
            "case {case}"
        );
    }
}

#[test]
fn random_subjects_against_convex_polygons_give_the_exact_area() {
    let mut rng = Rng(0x00C0_4E3C);
    let mut cases = 0;
    while cases < 3000 {
        let count = rng.range(3, 9);
        let points: Vec<[i64; 2]> = (0..count)
            .map(|_| [rng.range(-10, 10) * 2, rng.range(-10, 10) * 2])
            .collect();
        let hull = convex_hull(points);
        if hull.len() < 3 {
            continue;
        }
        let subject = random_subject(
            &mut rng,
            if cases % 2 == 0 { 12 } else { 6 },
            cases % 3 == 0,
        );
        let want = reference_area(&subject, &hull).to_f64() / 4.0;
        let clip = half(&hull);
        let input = PolygonClipInput {
            window: None,
            clip: Some(clip.clone()),
            polygon: half(&subject),
        };
        let sh = sh_result(&input);
        assert!(
            close(shoelace(&sh), want),
            "case {cases}: area {} != {want} for {input:?}",
            shoelace(&sh)
        );
        assert!(all_inside(&sh, &clip), "case {cases}: {sh:?}");
        cases += 1;
    }
}

/// The cycle `points` without the vertices in `corners` that repeat the vertex before them.
#[allow(clippy::float_cmp, reason = "a repeated vertex is the very same point")]
fn without_repeated(points: &[[f64; 2]], corners: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let n = points.len();
    (0..n)
        .filter(|&i| !(corners.contains(&points[i]) && points[(i + n - 1) % n] == points[i]))
        .map(|i| points[i])
        .collect()
}

#[test]
fn a_subject_inside_comes_back_unchanged() {
    let mut rng = Rng(0x001A_51DE);
    for case in 0..1000 {
        let window = random_window(&mut rng, 6);
        let count = rng.range(3, 12) as usize;
        // Every other subject strictly inside, the others with vertices on the boundary too.
        let strict = case % 2 == 0;
        let inset = i64::from(strict);
        let subject: Vec<[i64; 2]> = (0..count)
            .map(|_| {
                [
                    rng.range(window[0] + inset, window[2] - inset),
                    rng.range(window[1] + inset, window[3] - inset),
                ]
            })
            .collect();
        let w = window.map(|v| v as f64 / 2.0);
        let input = window_input(w, half(&subject));
        assert_eq!(sh_result(&input), input.polygon, "SH case {case}");
        let lb = lb_result(&input);
        // Liang-Barsky outputs each edge's end: the same cycle, starting at P2.
        let mut rotated = input.polygon.clone();
        rotated.rotate_left(1);
        if strict {
            assert_eq!(lb, rotated, "LB case {case}");
        } else {
            // An edge that runs into a window corner also outputs that corner as the corner of
            // the region it would enter next: the corner comes twice. Nothing else may repeat.
            let corners = half(&window_corners(window));
            assert_eq!(
                without_repeated(&lb, &corners),
                without_repeated(&rotated, &corners),
                "LB case {case}: {lb:?}"
            );
        }
    }
    // A convex clip polygon, too.
    let input = PolygonClipInput {
        window: None,
        clip: hexagon_example().clip,
        polygon: vec![[-1.0, -1.0], [1.0, 0.0], [0.0, 2.0], [-2.0, 0.0]],
    };
    assert_eq!(sh_result(&input), input.polygon);
}

#[test]
fn a_subject_outside_gives_no_area() {
    let mut rng = Rng(0x0007_51DE);
    let (mut sh_empty, mut lb_empty, mut cases) = (0, 0, 0);
    for case in 0..1500 {
        let window = random_window(&mut rng, 5);
        let [xmin, ymin, xmax, ymax] = window;
        let subject: Vec<[i64; 2]> = match case % 3 {
            // All in one outer half-plane (here right of the window, mirrored at random).
            0 => (0..rng.range(3, 10))
                .map(|_| {
                    [
                        rng.range(xmax + 1, xmax + 16),
                        rng.range(ymin - 16, ymax + 16),
                    ]
                })
                .collect(),
            // All in one corner region.
            1 => (0..rng.range(3, 10))
                .map(|_| {
                    [
                        rng.range(xmax + 1, xmax + 16),
                        rng.range(ymax + 1, ymax + 16),
                    ]
                })
                .collect(),
            // A C shape round three sides of the window, open to the right.
            _ => {
                let gap = rng.range(1, 4);
                let (outer_left, inner_left, right) = (xmin - gap - 4, xmin - gap, xmax + gap);
                let (outer_low, inner_low) = (ymin - gap - 4, ymin - gap);
                let (inner_high, outer_high) = (ymax + gap, ymax + gap + 4);
                vec![
                    [right, outer_low],
                    [right, inner_low],
                    [inner_left, inner_low],
                    [inner_left, inner_high],
                    [right, inner_high],
                    [right, outer_high],
                    [outer_left, outer_high],
                    [outer_left, outer_low],
                ]
            }
        };
        let mirror = rng.range(0, 1) == 1;
        let subject: Vec<[i64; 2]> = if mirror {
            subject.iter().map(|p| [xmin + xmax - p[0], p[1]]).collect()
        } else {
            subject
        };
        assert_eq!(
            reference_area(&subject, &window_corners(window)),
            Ratio::zero()
        );
        let input = window_input(window.map(|v| v as f64 / 2.0), half(&subject));
        let sh = sh_result(&input);
        let lb = lb_result(&input);
        assert!(shoelace(&sh).abs() < 1e-9, "SH case {case}: {sh:?}");
        assert!(shoelace(&lb).abs() < 1e-9, "LB case {case}: {lb:?}");
        assert!(all_inside(&lb, &half(&window_corners(window))));
        if case % 3 == 0 {
            // Beyond one clip line: that stage's Q is empty.
            assert!(sh.is_empty(), "SH case {case}: {sh:?}");
        }
        sh_empty += usize::from(sh.is_empty());
        lb_empty += usize::from(lb.is_empty());
        cases += 1;
    }
    println!(
        "{cases} outside subjects: Sutherland-Hodgman empty {sh_empty} times, Liang-Barsky empty \
         {lb_empty} times (otherwise window corners and boundary points, zero area)"
    );
}

// ---------------------------------------------------------------------------------------------
// Validation

#[test]
fn bad_inputs_are_refused_with_the_field_named() {
    let square = Some(vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]);
    let triangle = vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
    let cases = [
        (
            window_input([0.0, 0.0, 1.0, 1.0], vec![[0.0, 0.0], [1.0, 1.0]]),
            "polygon",
        ),
        (
            window_input([1.0, 0.0, 0.0, 1.0], triangle.clone()),
            "window",
        ),
        (
            window_input([0.0, 0.0, 1.0, f64::NAN], triangle.clone()),
            "window[3]",
        ),
        (
            PolygonClipInput {
                window: None,
                clip: Some(vec![[0.0, 0.0], [4.0, 2.0], [0.0, 4.0], [1.0, 2.0]]),
                polygon: triangle.clone(),
            },
            "clip[3]",
        ),
        (
            PolygonClipInput {
                window: Some([0.0, 0.0, 1.0, 1.0]),
                clip: square.clone(),
                polygon: triangle.clone(),
            },
            "clip",
        ),
        (
            PolygonClipInput {
                window: None,
                clip: None,
                polygon: triangle.clone(),
            },
            "clip",
        ),
    ];
    for (input, field) in &cases {
        let error = SutherlandHodgman::stepper(input).expect_err("refused");
        assert!(error.to_string().contains(field), "{field}: {error}");
    }
    let lb_only_window = PolygonClipInput {
        window: None,
        clip: square,
        polygon: triangle.clone(),
    };
    let error = LiangBarskyPolygon::stepper(&lb_only_window).expect_err("refused");
    assert!(error.to_string().contains("rectangle"), "{error}");
    for (input, field) in &cases[..3] {
        let error = LiangBarskyPolygon::stepper(input).expect_err("refused");
        assert!(error.to_string().contains(field), "{field}: {error}");
    }
    // A circle of more vertices than stages shown.
    let many = (0..=MAX_CLIP_EDGES)
        .map(|i| {
            let angle = i as f64 * std::f64::consts::TAU / (MAX_CLIP_EDGES + 1) as f64;
            [10.0 * angle.cos(), 10.0 * angle.sin()]
        })
        .collect();
    let input = PolygonClipInput {
        window: None,
        clip: Some(many),
        polygon: triangle,
    };
    assert!(SutherlandHodgman::stepper(&input).is_err());
}

#[test]
fn degenerate_subjects_are_clipped_without_fuss() {
    // Each subject with the area its clipped polygon must have: points and segments none, the
    // window itself its 4, a half of it with repeated vertices 2.
    for (polygon, area) in [
        (vec![[0.0, 0.0]; 3], 0.0),
        (vec![[5.0, 5.0]; 4], 0.0),
        (vec![[-3.0, 0.0], [3.0, 0.0], [0.0, 0.0]], 0.0),
        (
            vec![[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]],
            4.0,
        ),
        (
            vec![
                [-1.0, -1.0],
                [-1.0, -1.0],
                [1.0, -1.0],
                [1.0, 1.0],
                [1.0, 1.0],
            ],
            2.0,
        ),
    ] {
        let input = window_input([-1.0, -1.0, 1.0, 1.0], polygon);
        let (sh, lb) = (sh_result(&input), lb_result(&input));
        assert!(close(shoelace(&sh), area), "{input:?}: {sh:?}");
        assert!(close(shoelace(&lb), area), "{input:?}: {lb:?}");
    }
    // The window itself comes back as it is from both.
    let window = window_input(
        [-1.0, -1.0, 1.0, 1.0],
        vec![[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]],
    );
    assert_eq!(sh_result(&window), window.polygon);
    assert!(close(shoelace(&lb_result(&window)), 4.0));
}

// ---------------------------------------------------------------------------------------------
// Tables and outputs at every step

fn cell(point: DVec2) -> String {
    format!("({}, {})", VarValue::Real(point.x), VarValue::Real(point.y))
}

fn random_step_inputs(seed: u64, count: usize) -> Vec<PolygonClipInput> {
    let mut rng = Rng(seed);
    (0..count)
        .map(|case| {
            let subject = random_subject(&mut rng, 5, case % 2 == 0);
            let window = random_window(&mut rng, 4);
            window_input(window.map(|v| v as f64 / 2.0), half(&subject))
        })
        .collect()
}

#[test]
fn sutherland_hodgman_tables_follow_the_items_at_every_step() {
    let mut inputs = random_step_inputs(0x007A_B1E5, 300);
    inputs.push(script_example());
    inputs.push(hexagon_example());
    for input in &inputs {
        let mut stepper = SutherlandHodgman::stepper(input).expect("valid");
        let mut items = Vec::new();
        let mut outputs = vec![SutherlandHodgman::output(input, &items)];
        let mut finished = 0;
        while let Some(event) = stepper.step(&mut items) {
            let tables = stepper.tables();
            let [input_table, q_table, stages] = &tables[..] else {
                panic!("three tables");
            };
            // Q holds exactly the vertices of the running stage written so far.
            let stage = items.iter().next_back().map_or(0, |item| match item {
                ShItem::Vertex { stage, .. } | ShItem::Result { stage } => *stage,
            });
            let mut written: Vec<String> = items
                .iter()
                .filter_map(|item| match item {
                    ShItem::Vertex { stage: s, at } if *s == stage => Some(cell(*at)),
                    _ => None,
                })
                .collect();
            if q_table.title == format!("Q (output of stage {})", stage + 1) {
                let q: Vec<String> = q_table.rows.iter().map(|r| r[1].clone()).collect();
                assert_eq!(q, written, "{input:?}");
            } else {
                // A new stage has begun and written nothing yet.
                assert!(q_table.rows.is_empty(), "{}", q_table.title);
                written.clear();
            }
            if event.milestone == stepwise_core::Milestone::Write {
                assert_eq!(q_table.highlight, Some(q_table.rows.len() - 1));
            }
            for table in &tables {
                assert!(table.highlight.is_none_or(|h| h < table.rows.len()));
                assert!(table.rows.iter().all(|r| r.len() == table.columns.len()));
            }
            if event.line == 7 {
                finished += 1;
                // The closing edge has tested every input vertex.
                assert!(input_table.rows.iter().all(|r| !r[2].is_empty()));
            }
            // One column per stage finished (the last six), after the row number and the original.
            assert_eq!(stages.columns.len(), 2 + finished.min(6));
            let _ = stepper.scene(&items);
            outputs.push(SutherlandHodgman::output(input, &items));
        }
        let last = outputs.pop().expect("the final output");
        assert!(last["polygon"].is_array());
        assert!(outputs.iter().all(|o| o["polygon"].is_null()));
        assert!(matches!(items.last(), Some(ShItem::Result { .. })));
    }
}

#[test]
fn liang_barsky_tables_follow_the_items_at_every_step() {
    let mut inputs = random_step_inputs(0x0001_B7AB, 300);
    inputs.push(script_example());
    inputs.push(enclosing_example());
    for input in &inputs {
        let mut stepper = LiangBarskyPolygon::stepper(input).expect("valid");
        let mut items = Vec::new();
        let mut outputs = vec![LiangBarskyPolygon::output(input, &items)];
        let mut edges_begun = 0;
        while let Some(event) = stepper.step(&mut items) {
            let tables = stepper.tables();
            let [edges, output] = &tables[..] else {
                panic!("two tables");
            };
            if event.line == 0 {
                edges_begun += 1;
                assert_eq!(event.milestone, stepwise_core::Milestone::Phase);
            }
            assert_eq!(
                edges.rows.len(),
                edges_begun.min(64) + usize::from(edges_begun > 64)
            );
            let written: Vec<String> = items
                .iter()
                .filter_map(|item| match item {
                    LbItem::Vertex { at, .. } => Some(cell(*at)),
                    LbItem::Done => None,
                })
                .collect();
            let listed: Vec<String> = output.rows.iter().map(|r| r[1].clone()).collect();
            assert_eq!(listed, written);
            if event.milestone == stepwise_core::Milestone::Write {
                assert_eq!(output.highlight, Some(output.rows.len() - 1));
            }
            for table in &tables {
                assert!(table.highlight.is_none_or(|h| h < table.rows.len()));
                assert!(table.rows.iter().all(|r| r.len() == table.columns.len()));
            }
            let _ = stepper.scene(&items);
            outputs.push(LiangBarskyPolygon::output(input, &items));
        }
        assert_eq!(edges_begun, input.polygon.len());
        let last = outputs.pop().expect("the final output");
        assert!(last["polygon"].is_array());
        assert!(outputs.iter().all(|o| o["polygon"].is_null()));
    }
}

#[test]
fn long_tables_are_cut_around_the_current_row() {
    // 200 vertices on a circle, window cutting it.
    let polygon: Vec<[f64; 2]> = (0..200)
        .map(|i| {
            let angle = f64::from(i) * std::f64::consts::TAU / 200.0;
            [5.0 * angle.cos(), 5.0 * angle.sin()]
        })
        .collect();
    let input = window_input([-4.0, -4.0, 4.0, 4.0], polygon);
    let mut stepper = LiangBarskyPolygon::stepper(&input).expect("valid");
    let mut items = Vec::new();
    let mut steps = 0;
    while stepper.step(&mut items).is_some() {
        steps += 1;
        if steps % 97 == 0 {
            for table in stepper.tables() {
                assert!(table.rows.len() <= 66, "{}", table.title);
                assert!(table.highlight.is_none_or(|h| h < table.rows.len()));
            }
        }
    }
    let result = polygon_of(&LiangBarskyPolygon::output(&input, &items));
    assert!(close(shoelace(&result), shoelace(&sh_result(&input))));
}
