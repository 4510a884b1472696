//! The ray intersections against references written here: the slab test against exact rational
//! interval arithmetic on integer rays (many with a zero direction component, an origin on a slab
//! plane, rays grazing edges and corners), and the sphere's hit decision against the exact
//! integer discriminant.

#![allow(
    clippy::many_single_char_names,
    reason = "the references use the names of the formulas: o, d, l, h, a, b, c, r"
)]
#![allow(
    clippy::float_cmp,
    reason = "one division of small integers rounds once: the slab test must match it exactly"
)]

use serde_json::json;
use stepwise_algorithms::find;

/// A rational p / q with q > 0, enough for comparisons and one division.
#[derive(Debug, Clone, Copy)]
struct Q {
    p: i128,
    q: i128,
}

impl Q {
    fn new(p: i128, q: i128) -> Self {
        if q < 0 {
            Self { p: -p, q: -q }
        } else {
            Self { p, q }
        }
    }
    fn less(self, other: Self) -> bool {
        self.p * other.q < other.p * self.q
    }
    fn value(self) -> f64 {
        // Exact for the small integers here: both convert exactly and the division rounds once.
        self.p as f64 / self.q as f64
    }
}

/// The slab test in exact arithmetic: the interval of all t where o + t d lies in the box (`t_near`
/// may be below 0), as rationals, or None when it is empty or ends before t = 0. The conventions
/// of the CLI contract: a ray parallel to a slab with its origin on a plane is inside; a box met
/// only at t < 0 is no hit.
fn reference(o: [i64; 3], d: [i64; 3], min: [i64; 3], max: [i64; 3]) -> Option<(Q, Q)> {
    let mut near: Option<Q> = None;
    let mut far: Option<Q> = None;
    for k in 0..3 {
        let (o, d, l, h) = (
            i128::from(o[k]),
            i128::from(d[k]),
            i128::from(min[k]),
            i128::from(max[k]),
        );
        if d == 0 {
            if o < l || o > h {
                return None;
            }
            continue;
        }
        let (a, b) = (Q::new(l - o, d), Q::new(h - o, d));
        let (enter, leave) = if b.less(a) { (b, a) } else { (a, b) };
        if near.is_none_or(|n| n.less(enter)) {
            near = Some(enter);
        }
        if far.is_none_or(|f| leave.less(f)) {
            far = Some(leave);
        }
    }
    let (near, far) = (near?, far?);
    (!far.less(near) && !far.less(Q::new(0, 1))).then_some((near, far))
}

/// A small deterministic generator.
struct Rng(u64);

impl Rng {
    fn next(&mut self, lo: i64, hi: i64) -> i64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (self.0 % (hi - lo + 1) as u64) as i64
    }
}

fn ray_box(o: [i64; 3], d: [i64; 3], min: [i64; 3], max: [i64; 3]) -> serde_json::Value {
    let algorithm = find("ray.box").expect("registered");
    let input = json!({"origin": o, "direction": d, "box": {"min": min, "max": max}});
    let mut run = algorithm.start(&input).expect("a valid ray and box");
    run.seek(run.total_steps());
    run.output()
}

#[test]
fn the_slab_test_agrees_with_exact_rationals_in_every_edge_case() {
    let mut rng = Rng(0x0b0c_5eed);
    let (mut hits, mut parallel, mut on_plane, mut grazing, mut inside) = (0, 0, 0, 0, 0);
    for case in 0..4000 {
        let min = [rng.next(-3, 2), rng.next(-3, 2), rng.next(-3, 2)];
        let max = [
            min[0] + rng.next(0, 4),
            min[1] + rng.next(0, 4),
            min[2] + rng.next(0, 4),
        ];
        let mut d = [rng.next(-3, 3), rng.next(-3, 3), rng.next(-3, 3)];
        if d == [0, 0, 0] {
            d[case % 3] = 1;
        }
        let mut o = [rng.next(-6, 6), rng.next(-6, 6), rng.next(-6, 6)];
        // Every fifth ray starts on a slab plane, every seventh aims at a corner.
        if case % 5 == 0 {
            let k = case % 3;
            o[k] = if case % 2 == 0 { min[k] } else { max[k] };
        }
        // Every eleventh starts inside the box (or on it, when the box is flat).
        if case % 11 == 0 {
            o = std::array::from_fn(|k| min[k] + (max[k] - min[k]) / 2);
        }
        if case % 7 == 0 {
            let corner = [min[0], max[1], min[2]];
            let t = rng.next(1, 2);
            o = std::array::from_fn(|k| corner[k] - t * d[k]);
        }
        let output = ray_box(o, d, min, max);
        let expected = reference(o, d, min, max);
        assert_eq!(
            output["hit"].as_bool(),
            Some(expected.is_some()),
            "{o:?} {d:?} {min:?} {max:?}"
        );
        if let Some((near, far)) = expected {
            hits += 1;
            let t: [f64; 2] = serde_json::from_value(output["t"].clone()).expect("[t_near, t_far]");
            assert_eq!(
                t,
                [near.value(), far.value()],
                "{o:?} {d:?} {min:?} {max:?}"
            );
            grazing += usize::from(t[0] == t[1]);
            inside += usize::from(t[0] < 0.0);
        } else {
            assert!(output["t"].is_null());
        }
        parallel += usize::from(d.contains(&0));
        on_plane += usize::from((0..3).any(|k| o[k] == min[k] || o[k] == max[k]));
    }
    // The edge cases were all met, many times.
    assert!(
        hits > 400 && parallel > 1000 && on_plane > 800,
        "{hits} {parallel} {on_plane}"
    );
    assert!(
        grazing > 20 && inside > 50,
        "{grazing} grazing, {inside} from inside"
    );
}

#[test]
fn the_sphere_is_hit_exactly_when_the_integer_discriminant_says_so() {
    let algorithm = find("ray.sphere").expect("registered");
    let mut rng = Rng(0x5bee_d5ee);
    let (mut hits, mut tangent, mut behind) = (0, 0, 0);
    for _ in 0..3000 {
        let o = [rng.next(-5, 5), rng.next(-5, 5), rng.next(-5, 5)];
        let mut d = [rng.next(-2, 2), rng.next(-2, 2), rng.next(-2, 2)];
        if d == [0, 0, 0] {
            d[0] = 1;
        }
        let c = [rng.next(-4, 4), rng.next(-4, 4), rng.next(-4, 4)];
        let r = rng.next(1, 4);
        let l: Vec<i128> = (0..3).map(|k| i128::from(o[k] - c[k])).collect();
        let dd: Vec<i128> = d.iter().map(|&x| i128::from(x)).collect();
        let a: i128 = dd.iter().map(|x| x * x).sum();
        let b: i128 = 2 * (0..3).map(|k| dd[k] * l[k]).sum::<i128>();
        let cc: i128 = l.iter().map(|x| x * x).sum::<i128>() - i128::from(r * r);
        let disc = b * b - 4 * a * cc;
        // Both roots negative exactly when their sum -b/a < 0 and product c/a > 0.
        let expected_hit = disc >= 0 && !(b > 0 && cc > 0);
        let input = json!({"origin": o, "direction": d, "center": c, "radius": r});
        let mut run = algorithm.start(&input).expect("a valid ray and sphere");
        run.seek(run.total_steps());
        let output = run.output();
        assert_eq!(output["hit"].as_bool(), Some(expected_hit), "{input}");
        if expected_hit {
            hits += 1;
            tangent += usize::from(disc == 0);
            let t: [f64; 2] = serde_json::from_value(output["t"].clone()).expect("[t0, t1]");
            assert!(t[0] <= t[1] && t[1] >= 0.0);
            // Both points on the sphere.
            for t in t {
                let distance: f64 = (0..3)
                    .map(|k| (o[k] as f64 + t * d[k] as f64 - c[k] as f64).powi(2))
                    .sum::<f64>()
                    .sqrt();
                assert!((distance - r as f64).abs() < 1e-9, "{input}: {t}");
            }
        } else {
            behind += usize::from(disc >= 0);
        }
    }
    assert!(
        hits > 300 && tangent > 5 && behind > 100,
        "{hits} {tangent} {behind}"
    );
}
