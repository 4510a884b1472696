//! Independent references for the area two polygons share, for the tests of the concave polygon
//! clipper and of Weiler-Atherton. They share no code with the clipper: a polygon's indicator is the
//! signed sum of the indicators of its fan triangles (the winding number), so the area two polygons
//! share is the signed sum, over all pairs of fan triangles, of the area two triangles share, which
//! is a convex clip (three half-planes). With integer vertices every vertex of a triangle pair's
//! intersection is the meeting point of two lines through integer points, so the exact reference
//! works in rationals of `i128` and rounds only each pair's area to `f64`.

#![allow(
    dead_code,
    reason = "each test file uses a different part of the helpers"
)]

use stepwise_core::DVec2;

/// An integer point.
pub type IPoint = [i64; 2];

/// Twice the signed area of an integer polygon, exactly.
pub fn twice_area_exact(points: &[IPoint]) -> i128 {
    let n = points.len();
    (0..n)
        .map(|i| {
            let (a, b) = (points[i], points[(i + 1) % n]);
            i128::from(a[0]) * i128::from(b[1]) - i128::from(a[1]) * i128::from(b[0])
        })
        .sum()
}

/// The signed area of a real polygon.
pub fn area(points: &[DVec2]) -> f64 {
    let n = points.len();
    (0..n)
        .map(|i| points[i].perp_dot(points[(i + 1) % n]))
        .sum::<f64>()
        / 2.0
}

fn gcd(a: i128, b: i128) -> i128 {
    let (mut a, mut b) = (a.abs(), b.abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// A line `a x + b y + c = 0`; its inner side is `a x + b y + c >= 0`.
#[derive(Debug, Clone, Copy)]
struct Line {
    a: i128,
    b: i128,
    c: i128,
}

impl Line {
    /// The line through `p` and `q` with the left side (of `p -> q`) inner.
    fn through(p: IPoint, q: IPoint) -> Self {
        let (px, py, qx, qy) = (
            i128::from(p[0]),
            i128::from(p[1]),
            i128::from(q[0]),
            i128::from(q[1]),
        );
        let (a, b) = (-(qy - py), qx - px);
        Self {
            a,
            b,
            c: -(a * px + b * py),
        }
    }
}

/// A rational point `(x / d, y / d)` with `d > 0`.
#[derive(Debug, Clone, Copy)]
struct RPoint {
    x: i128,
    y: i128,
    d: i128,
}

fn meet(l1: Line, l2: Line) -> RPoint {
    let d = l1.a * l2.b - l2.a * l1.b;
    assert!(
        d != 0,
        "consecutive lines of a clipped convex polygon are never parallel"
    );
    let x = l1.b * l2.c - l2.b * l1.c;
    let y = l2.a * l1.c - l1.a * l2.c;
    let s = d.signum();
    RPoint {
        x: x * s,
        y: y * s,
        d: d * s,
    }
}

fn side(line: Line, p: RPoint) -> i128 {
    (line.a * p.x + line.b * p.y + line.c * p.d).signum()
}

/// A convex polygon given by its edge lines in order; vertex `i` is where line `i - 1` meets line
/// `i`.
fn clip_lines(lines: &[Line], h: Line) -> Vec<Line> {
    let n = lines.len();
    if n < 3 {
        return Vec::new();
    }
    let vertex = |i: usize| meet(lines[(i + n - 1) % n], lines[i % n]);
    let inner: Vec<bool> = (0..n).map(|i| side(h, vertex(i)) >= 0).collect();
    let mut out = Vec::new();
    for i in 0..n {
        match (inner[i], inner[(i + 1) % n]) {
            (_, true) => out.push(lines[i]),
            (true, false) => {
                out.push(lines[i]);
                out.push(h);
            }
            (false, false) => {}
        }
    }
    if out.len() < 3 { Vec::new() } else { out }
}

/// Twice the area of a convex polygon of lines, as a reduced fraction.
fn twice_area_lines(lines: &[Line]) -> (i128, i128) {
    let n = lines.len();
    if n < 3 {
        return (0, 1);
    }
    let vertices: Vec<RPoint> = (0..n)
        .map(|i| meet(lines[(i + n - 1) % n], lines[i]))
        .collect();
    let (mut num, mut den) = (0_i128, 1_i128);
    for i in 0..n {
        let (p, q) = (vertices[i], vertices[(i + 1) % n]);
        let t_num = p.x.checked_mul(q.y).expect("fits") - q.x.checked_mul(p.y).expect("fits");
        let t_den = p.d.checked_mul(q.d).expect("fits");
        let g = gcd(t_num, t_den).max(1);
        let (t_num, t_den) = (t_num / g, t_den / g);
        let new_den = den.checked_mul(t_den).expect("fits");
        let new_num = num
            .checked_mul(t_den)
            .expect("fits")
            .checked_add(t_num.checked_mul(den).expect("fits"))
            .expect("fits");
        let g = gcd(new_num, new_den).max(1);
        num = new_num / g;
        den = new_den / g;
    }
    (num, den)
}

/// The fan triangles of a polygon from its first vertex, each counter-clockwise with its sign
/// (zero-area ones left out).
fn fan(points: &[IPoint]) -> Vec<([IPoint; 3], i128)> {
    (1..points.len().saturating_sub(1))
        .filter_map(|i| {
            let t = [points[0], points[i], points[i + 1]];
            let twice = twice_area_exact(&t);
            match twice.signum() {
                0 => None,
                1 => Some((t, 1)),
                _ => Some(([t[0], t[2], t[1]], -1)),
            }
        })
        .collect()
}

/// The area of `a` that lies inside `b`, for simple polygons with integer vertices (either
/// orientation), exact but for rounding each triangle pair's area to `f64`.
pub fn shared_area_exact(a: &[IPoint], b: &[IPoint]) -> f64 {
    let (sa, sb) = (twice_area_exact(a).signum(), twice_area_exact(b).signum());
    if sa == 0 || sb == 0 {
        return 0.0;
    }
    let (fa, fb) = (fan(a), fan(b));
    let mut total = 0.0;
    for (t, st) in &fa {
        let lines_t: Vec<Line> = (0..3)
            .map(|k| Line::through(t[k], t[(k + 1) % 3]))
            .collect();
        for (u, su) in &fb {
            let mut lines = lines_t.clone();
            for k in 0..3 {
                lines = clip_lines(&lines, Line::through(u[k], u[(k + 1) % 3]));
                if lines.is_empty() {
                    break;
                }
            }
            let (num, den) = twice_area_lines(&lines);
            total += (st * su * sa * sb) as f64 * (num as f64 / den as f64) / 2.0;
        }
    }
    total
}

/// Sutherland-Hodgman against one half-plane (left of `from -> to`) in `f64`.
fn clip_half_plane(polygon: &[DVec2], from: DVec2, to: DVec2) -> Vec<DVec2> {
    let count = polygon.len();
    let side = |x: DVec2| (to - from).perp_dot(x - from);
    let mut out = Vec::new();
    for i in 0..count {
        let (start, end) = (polygon[i], polygon[(i + 1) % count]);
        let (ds, de) = (side(start), side(end));
        if ds >= 0.0 {
            out.push(start);
        }
        if (ds >= 0.0) != (de >= 0.0) {
            out.push(start + (end - start) * (ds / (ds - de)));
        }
    }
    out
}

/// The area of `polygon` inside a convex counter-clockwise polygon, by clipping against its
/// half-planes one after the other (Sutherland-Hodgman; the bridges it leaves in a concave result
/// bound no area).
pub fn area_in_convex(polygon: &[DVec2], convex: &[DVec2]) -> f64 {
    let mut current = polygon.to_vec();
    for i in 0..convex.len() {
        current = clip_half_plane(&current, convex[i], convex[(i + 1) % convex.len()]);
        if current.is_empty() {
            return 0.0;
        }
    }
    area(&current)
}

/// The area of `a` inside `b` for simple real polygons (either orientation), from fan triangle
/// pairs in `f64`.
pub fn shared_area(a: &[DVec2], b: &[DVec2]) -> f64 {
    let (sa, sb) = (area(a).signum(), area(b).signum());
    if area(a) == 0.0 || area(b) == 0.0 {
        return 0.0;
    }
    let fan = |points: &[DVec2]| -> Vec<(Vec<DVec2>, f64)> {
        (1..points.len().saturating_sub(1))
            .filter_map(|i| {
                let t = vec![points[0], points[i], points[i + 1]];
                let s = area(&t);
                if s == 0.0 {
                    None
                } else if s > 0.0 {
                    Some((t, 1.0))
                } else {
                    Some((vec![t[0], t[2], t[1]], -1.0))
                }
            })
            .collect()
    };
    let (fa, fb) = (fan(a), fan(b));
    let mut total = 0.0;
    for (t, st) in &fa {
        let (t_min, t_max) = bbox(t);
        for (u, su) in &fb {
            let (u_min, u_max) = bbox(u);
            if t_max.x < u_min.x || u_max.x < t_min.x || t_max.y < u_min.y || u_max.y < t_min.y {
                continue;
            }
            total += st * su * area_in_convex(t, u);
        }
    }
    total * sa * sb
}

fn bbox(points: &[DVec2]) -> (DVec2, DVec2) {
    points.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    )
}

fn orient(a: IPoint, b: IPoint, c: IPoint) -> i128 {
    let (ax, ay, bx, by, cx, cy) = (
        i128::from(a[0]),
        i128::from(a[1]),
        i128::from(b[0]),
        i128::from(b[1]),
        i128::from(c[0]),
        i128::from(c[1]),
    );
    ((bx - ax) * (cy - ay) - (by - ay) * (cx - ax)).signum()
}

fn on_segment(p: IPoint, a: IPoint, b: IPoint) -> bool {
    orient(a, b, p) == 0
        && p[0] >= a[0].min(b[0])
        && p[0] <= a[0].max(b[0])
        && p[1] >= a[1].min(b[1])
        && p[1] <= a[1].max(b[1])
}

fn segments_meet(a: IPoint, b: IPoint, c: IPoint, d: IPoint) -> bool {
    let (o1, o2, o3, o4) = (
        orient(a, b, c),
        orient(a, b, d),
        orient(c, d, a),
        orient(c, d, b),
    );
    (o1 * o2 < 0 && o3 * o4 < 0)
        || on_segment(c, a, b)
        || on_segment(d, a, b)
        || on_segment(a, c, d)
        || on_segment(b, c, d)
}

/// Whether a vertex of either integer polygon lies on the other's outline (a degenerate pair).
pub fn touch(a: &[IPoint], b: &[IPoint]) -> bool {
    let on = |p: &IPoint, polygon: &[IPoint]| {
        (0..polygon.len()).any(|i| on_segment(*p, polygon[i], polygon[(i + 1) % polygon.len()]))
    };
    a.iter().any(|p| on(p, b)) || b.iter().any(|p| on(p, a))
}

/// Whether an integer polygon is simple: distinct vertices, no edge meeting a non-adjacent one,
/// adjacent edges not folding back, some area.
pub fn is_simple_exact(points: &[IPoint]) -> bool {
    let n = points.len();
    if n < 3 || twice_area_exact(points) == 0 {
        return false;
    }
    for i in 0..n {
        for j in i + 1..n {
            if points[i] == points[j] {
                return false;
            }
        }
    }
    for i in 0..n {
        let (a, b, c) = (points[i], points[(i + 1) % n], points[(i + 2) % n]);
        // b -> c must not run back over a -> b.
        if orient(a, b, c) == 0 && on_segment(c, a, b) || on_segment(a, b, c) {
            return false;
        }
        for j in i + 2..n {
            if (j + 1) % n == i {
                continue;
            }
            if segments_meet(a, b, points[j], points[(j + 1) % n]) {
                return false;
            }
        }
    }
    true
}

/// Whether a real polygon is simple up to `eps`: no two non-adjacent edges cross properly, and no
/// vertex lies within `eps` of an edge it is not an end of.
pub fn is_simple(points: &[DVec2], eps: f64) -> bool {
    let count = points.len();
    if count < 3 {
        return false;
    }
    let turn = |p: DVec2, q: DVec2, r: DVec2| (q - p).perp_dot(r - p);
    for i in 0..count {
        let (a0, a1) = (points[i], points[(i + 1) % count]);
        for j in i + 1..count {
            let (b0, b1) = (points[j], points[(j + 1) % count]);
            let adjacent = j == i + 1 || (j + 1) % count == i;
            let scale = (a1 - a0).length() * (b1 - b0).length();
            if !adjacent
                && turn(a0, a1, b0) * turn(a0, a1, b1) < -eps * scale
                && turn(b0, b1, a0) * turn(b0, b1, a1) < -eps * scale
            {
                return false;
            }
        }
        // No vertex on an edge it is not an end of (that is a touching, not simple).
        let on_edge = points
            .iter()
            .enumerate()
            .filter(|(k, _)| *k != i && *k != (i + 1) % count)
            .any(|(_, p)| segment_distance(*p, a0, a1) < eps);
        if on_edge {
            return false;
        }
    }
    true
}

fn segment_distance(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let t = if ab.length_squared() == 0.0 {
        0.0
    } else {
        ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
    };
    (a + ab * t).distance(p)
}
