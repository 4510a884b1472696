//! The 2D line clippers against exact rational clipping and against each other.
//!
//! Inputs are multiples of 1/2 on a small range, so that segments lying on an edge, parallel to one,
//! through a corner, and points are common. The reference works in exact fractions: the visible part
//! of `P(t) = P0 + t D`, `t` in `[0, 1]`, is the interval where every edge's inequality holds.

use stepwise_algorithms::clip::{
    LineClipInput, LineVerdict, cohen_sutherland::CohenSutherland, cyrus_beck::CyrusBeck,
    liang_barsky::LiangBarsky,
};
use stepwise_core::{AlgorithmSpec, DVec2, Stepper};

/// An exact fraction with a positive denominator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Q {
    n: i128,
    d: i128,
}

fn gcd(a: i128, b: i128) -> i128 {
    if b == 0 { a.abs() } else { gcd(b, a % b) }
}

impl Q {
    fn new(n: i128, d: i128) -> Self {
        assert!(d != 0, "zero denominator");
        let g = gcd(n, d).max(1);
        let sign = if d < 0 { -1 } else { 1 };
        Self {
            n: sign * n / g,
            d: sign * d / g,
        }
    }
    fn int(n: i128) -> Self {
        Self { n, d: 1 }
    }
    /// From a multiple of 1/2 given as f64.
    fn half(value: f64) -> Self {
        let twice = (value * 2.0).round();
        assert!(
            (twice / 2.0 - value).abs() < 1e-12,
            "{value} is not a half-integer"
        );
        Self::new(twice as i128, 2)
    }
    fn add(self, o: Self) -> Self {
        Self::new(self.n * o.d + o.n * self.d, self.d * o.d)
    }
    fn sub(self, o: Self) -> Self {
        Self::new(self.n * o.d - o.n * self.d, self.d * o.d)
    }
    fn mul(self, o: Self) -> Self {
        Self::new(self.n * o.n, self.d * o.d)
    }
    fn div(self, o: Self) -> Self {
        Self::new(self.n * o.d, self.d * o.n)
    }
    fn sign(self) -> i128 {
        self.n.signum()
    }
    fn lt(self, o: Self) -> bool {
        self.n * o.d < o.n * self.d
    }
    fn f(self) -> f64 {
        self.n as f64 / self.d as f64
    }
}

/// A half-plane `a x + b y + c <= 0` (inside).
#[derive(Debug, Clone, Copy)]
struct HalfPlane {
    a: Q,
    b: Q,
    c: Q,
}

/// The exact visible part: `None` when empty, else the parameter interval.
fn exact_clip(planes: &[HalfPlane], p0: [Q; 2], p1: [Q; 2]) -> Option<(Q, Q)> {
    let (mut lo, mut hi) = (Q::int(0), Q::int(1));
    for plane in planes {
        // f(t) = f0 + t (f1 - f0) <= 0
        let f = |p: [Q; 2]| plane.a.mul(p[0]).add(plane.b.mul(p[1])).add(plane.c);
        let (f0, f1) = (f(p0), f(p1));
        let slope = f1.sub(f0);
        match slope.sign() {
            0 => {
                if f0.sign() > 0 {
                    return None;
                }
            }
            s => {
                let t = Q::int(0).sub(f0).div(slope);
                if s > 0 {
                    // f grows: inside up to t
                    if t.lt(hi) {
                        hi = t;
                    }
                } else if lo.lt(t) {
                    lo = t;
                }
            }
        }
    }
    if hi.lt(lo) { None } else { Some((lo, hi)) }
}

fn window_planes(w: [f64; 4]) -> Vec<HalfPlane> {
    let [xmin, ymin, xmax, ymax] = w.map(Q::half);
    let (zero, one, minus) = (Q::int(0), Q::int(1), Q::int(-1));
    vec![
        HalfPlane {
            a: minus,
            b: zero,
            c: xmin,
        },
        HalfPlane {
            a: one,
            b: zero,
            c: Q::int(0).sub(xmax),
        },
        HalfPlane {
            a: zero,
            b: minus,
            c: ymin,
        },
        HalfPlane {
            a: zero,
            b: one,
            c: Q::int(0).sub(ymax),
        },
    ]
}

fn polygon_planes(vertices: &[[f64; 2]]) -> Vec<HalfPlane> {
    (0..vertices.len())
        .map(|i| {
            let a = vertices[i].map(Q::half);
            let b = vertices[(i + 1) % vertices.len()].map(Q::half);
            // Inside (left of a->b): (b - a) x (p - a) >= 0, i.e. -(dx (py - ay) - dy (px - ax)) <= 0.
            let (dx, dy) = (b[0].sub(a[0]), b[1].sub(a[1]));
            HalfPlane {
                a: dy,
                b: Q::int(0).sub(dx),
                c: dx.mul(a[1]).sub(dy.mul(a[0])),
            }
        })
        .collect()
}

/// Runs a clipper's stepper to the end.
fn clip<T: AlgorithmSpec<Input = LineClipInput>>(input: &LineClipInput) -> Option<[DVec2; 2]>
where
    T::Stepper: Stepper<Item = LineVerdict>,
{
    let mut stepper = T::stepper(input).expect("valid input");
    let mut out = Vec::new();
    let mut steps = 0;
    while stepper.step(&mut out).is_some() {
        steps += 1;
        assert!(steps < 1000, "runaway clipper");
    }
    assert_eq!(out.len(), 1, "one verdict");
    out[0].segment
}

/// How a clipper's answer compares with the exact one.
#[derive(Debug, Default)]
struct Tally {
    cases: usize,
    proper: usize,
    single_points: usize,
    rejected: usize,
    /// Exact single points the clipper rejected (measure-zero disagreements).
    point_misses: usize,
}

fn check(
    name: &str,
    input: &LineClipInput,
    exact: Option<(Q, Q)>,
    got: Option<[DVec2; 2]>,
    tally: &mut Tally,
) {
    tally.cases += 1;
    let p0 = DVec2::from_array(input.from);
    let d = DVec2::from_array(input.to) - p0;
    match exact {
        None => {
            tally.rejected += 1;
            assert!(got.is_none(), "{name} {input:?}: exact reject, got {got:?}");
        }
        Some((lo, hi)) => {
            let expected = [p0 + d * lo.f(), p0 + d * hi.f()];
            let single = lo == hi || d == DVec2::ZERO;
            if single {
                tally.single_points += 1;
            } else {
                tally.proper += 1;
            }
            match got {
                Some([a, b]) => assert!(
                    (a - expected[0]).length() < 1e-9 && (b - expected[1]).length() < 1e-9,
                    "{name} {input:?}: expected {expected:?}, got {a} {b}"
                ),
                None if single && d != DVec2::ZERO => tally.point_misses += 1,
                None => panic!("{name} {input:?}: exact {expected:?}, clipper rejected"),
            }
        }
    }
}

/// A small deterministic generator (xorshift), so failures reproduce.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn int(&mut self, lo: i64, hi: i64) -> i64 {
        lo + (self.next() % (hi - lo + 1) as u64) as i64
    }
    fn half(&mut self, lo: i64, hi: i64) -> f64 {
        self.int(2 * lo, 2 * hi) as f64 / 2.0
    }
}

fn random_window(rng: &mut Rng) -> [f64; 4] {
    let (x0, y0) = (rng.int(-6, 4), rng.int(-6, 4));
    [
        x0 as f64,
        y0 as f64,
        (x0 + rng.int(1, 8)) as f64,
        (y0 + rng.int(1, 8)) as f64,
    ]
}

/// A segment of one of the special kinds, or a random one.
fn random_segment(rng: &mut Rng, w: [f64; 4], kind: u64) -> ([f64; 2], [f64; 2]) {
    let [xmin, ymin, xmax, ymax] = w;
    match kind {
        // On an edge's line.
        0 => {
            let y = [ymin, ymax][rng.int(0, 1) as usize];
            ([rng.half(-10, 10), y], [rng.half(-10, 10), y])
        }
        1 => {
            let x = [xmin, xmax][rng.int(0, 1) as usize];
            ([x, rng.half(-10, 10)], [x, rng.half(-10, 10)])
        }
        // Parallel to an edge.
        2 => {
            let y = rng.half(-10, 10);
            ([rng.half(-10, 10), y], [rng.half(-10, 10), y])
        }
        // Through a corner.
        3 => {
            let corner =
                [[xmin, ymin], [xmax, ymin], [xmax, ymax], [xmin, ymax]][rng.int(0, 3) as usize];
            let (a, b) = (rng.int(-3, 3) as f64, rng.int(-3, 3) as f64);
            let (k0, k1) = (rng.int(0, 4) as f64 / 2.0, rng.int(0, 4) as f64 / 2.0);
            (
                [corner[0] - k0 * a, corner[1] - k0 * b],
                [corner[0] + k1 * a, corner[1] + k1 * b],
            )
        }
        // A point.
        4 => {
            let p = [rng.half(-10, 10), rng.half(-10, 10)];
            (p, p)
        }
        _ => (
            [rng.half(-10, 10), rng.half(-10, 10)],
            [rng.half(-10, 10), rng.half(-10, 10)],
        ),
    }
}

#[test]
fn window_clippers_agree_with_exact_clipping() {
    let mut rng = Rng(0x5eed_c11b);
    let (mut cs, mut lb, mut cb) = (Tally::default(), Tally::default(), Tally::default());
    for case in 0..6000 {
        let window = random_window(&mut rng);
        let (from, to) = random_segment(&mut rng, window, case % 8);
        let input = LineClipInput {
            window: Some(window),
            clip: None,
            from,
            to,
        };
        let exact = exact_clip(&window_planes(window), from.map(Q::half), to.map(Q::half));
        check(
            "cohen-sutherland",
            &input,
            exact,
            clip::<CohenSutherland>(&input),
            &mut cs,
        );
        check(
            "liang-barsky",
            &input,
            exact,
            clip::<LiangBarsky>(&input),
            &mut lb,
        );
        check(
            "cyrus-beck",
            &input,
            exact,
            clip::<CyrusBeck>(&input),
            &mut cb,
        );
    }
    println!("cohen-sutherland {cs:?}\nliang-barsky {lb:?}\ncyrus-beck {cb:?}");
    // The special kinds must actually occur.
    assert!(
        cs.proper > 1500 && cs.rejected > 1000 && cs.single_points > 200,
        "{cs:?}"
    );
    // The parametric clippers compute each cut once from the original endpoints, so on
    // half-integers they find even the segments that only touch a corner. Cohen-Sutherland cuts from
    // the moved, rounded endpoint and may miss a touching corner by a rounding error: allowed for a
    // few of them, never for a proper segment (checked above).
    assert_eq!(lb.point_misses + cb.point_misses, 0);
    assert!(cs.point_misses * 50 <= cs.single_points, "{cs:?}");
}

/// The convex hull of points, counter-clockwise, without collinear vertices (monotone chain).
fn hull(mut points: Vec<[i64; 2]>) -> Vec<[i64; 2]> {
    points.sort_unstable();
    points.dedup();
    let cross = |o: [i64; 2], a: [i64; 2], b: [i64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut lower: Vec<[i64; 2]> = Vec::new();
    for p in &points {
        while lower.len() >= 2 && cross(lower[lower.len() - 2], lower[lower.len() - 1], *p) <= 0 {
            lower.pop();
        }
        lower.push(*p);
    }
    let mut upper: Vec<[i64; 2]> = Vec::new();
    for p in points.iter().rev() {
        while upper.len() >= 2 && cross(upper[upper.len() - 2], upper[upper.len() - 1], *p) <= 0 {
            upper.pop();
        }
        upper.push(*p);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

#[test]
fn cyrus_beck_agrees_with_exact_clipping_on_convex_polygons() {
    let mut rng = Rng(0xc0ff_ee11);
    let mut tally = Tally::default();
    let mut polygons = 0;
    while polygons < 800 {
        let points = (0..rng.int(3, 10))
            .map(|_| [rng.int(-8, 8), rng.int(-8, 8)])
            .collect();
        let vertices: Vec<[f64; 2]> = hull(points)
            .into_iter()
            .map(|[x, y]| [x as f64, y as f64])
            .collect();
        if vertices.len() < 3 {
            continue;
        }
        polygons += 1;
        for kind in 0..6 {
            // Segments along an edge, through a vertex, or random.
            let (from, to) = match kind {
                0 => {
                    let i = rng.int(0, vertices.len() as i64 - 1) as usize;
                    let (a, b) = (vertices[i], vertices[(i + 1) % vertices.len()]);
                    let k = rng.int(-2, 3) as f64 / 2.0;
                    ([a[0] + (b[0] - a[0]) * k, a[1] + (b[1] - a[1]) * k], b)
                }
                1 => {
                    let v = vertices[rng.int(0, vertices.len() as i64 - 1) as usize];
                    let (a, b) = (rng.int(-3, 3) as f64, rng.int(-3, 3) as f64);
                    ([v[0] - a, v[1] - b], [v[0] + 2.0 * a, v[1] + 2.0 * b])
                }
                2 => {
                    let p = [rng.half(-10, 10), rng.half(-10, 10)];
                    (p, p)
                }
                _ => (
                    [rng.half(-10, 10), rng.half(-10, 10)],
                    [rng.half(-10, 10), rng.half(-10, 10)],
                ),
            };
            let input = LineClipInput {
                window: None,
                clip: Some(vertices.clone()),
                from,
                to,
            };
            let exact = exact_clip(
                &polygon_planes(&vertices),
                from.map(Q::half),
                to.map(Q::half),
            );
            check(
                "cyrus-beck",
                &input,
                exact,
                clip::<CyrusBeck>(&input),
                &mut tally,
            );
        }
    }
    println!("cyrus-beck on convex polygons {tally:?}");
    assert!(tally.proper > 1000 && tally.rejected > 300, "{tally:?}");
}

#[test]
fn the_direction_from_from_to_to_is_kept() {
    let window = [0.0, 0.0, 10.0, 10.0];
    for (from, to) in [
        ([-5.0, 5.0], [15.0, 5.0]),
        ([15.0, 5.0], [-5.0, 5.0]),
        ([5.0, 12.0], [5.0, -3.0]),
    ] {
        let input = LineClipInput {
            window: Some(window),
            clip: None,
            from,
            to,
        };
        for got in [
            clip::<CohenSutherland>(&input),
            clip::<LiangBarsky>(&input),
            clip::<CyrusBeck>(&input),
        ] {
            let [a, b] = got.expect("accepted");
            let direction = DVec2::from_array(to) - DVec2::from_array(from);
            assert!((b - a).dot(direction) > 0.0, "{from:?} -> {to:?}: {a} {b}");
        }
    }
}
