//! The geometry both shadow algorithms share: clipping a convex polygon by a plane, whether a
//! point lies in a convex polygon, where a segment crosses one, and the spans one scanline cuts
//! out of a projected polygon.

use std::ops::Range;

use stepwise_core::{DVec2, DVec3};

/// Sutherland-Hodgman against one plane: the part of the convex polygon `points` where
/// `value(p) >= 0`, the cut edges ending where `value` is zero (linear along an edge, so the
/// crossing is at `t = value(a) / (value(a) - value(b))`). Fewer than 3 points: nothing is left.
pub fn clip_keep(points: &[DVec3], value: impl Fn(DVec3) -> f64) -> Vec<DVec3> {
    let count = points.len();
    let mut kept = Vec::with_capacity(count + 2);
    for index in 0..count {
        let (a, b) = (points[index], points[(index + 1) % count]);
        let (va, vb) = (value(a), value(b));
        if va >= 0.0 {
            kept.push(a);
        }
        if (va >= 0.0) != (vb >= 0.0) {
            let t = va / (va - vb);
            kept.push(a + (b - a) * t);
        }
    }
    // A cut through a vertex repeats it; the repeat is no edge.
    kept.dedup_by(|a, b| (*a - *b).length() <= 1e-12 * (1.0 + a.length()));
    if kept.len() > 1
        && (kept[0] - kept[kept.len() - 1]).length() <= 1e-12 * (1.0 + kept[0].length())
    {
        kept.pop();
    }
    if kept.len() < 3 {
        kept.clear();
    }
    kept
}

/// The polygon's points seen along the axis its normal points most along (so the picture has no
/// zero area unless the polygon has none).
fn flatten(normal: DVec3) -> impl Fn(DVec3) -> DVec2 {
    let a = normal.abs();
    let drop = if a.x >= a.y && a.x >= a.z {
        0
    } else if a.y >= a.z {
        1
    } else {
        2
    };
    move |v: DVec3| match drop {
        0 => DVec2::new(v.y, v.z),
        1 => DVec2::new(v.z, v.x),
        _ => DVec2::new(v.x, v.y),
    }
}

/// Whether `p`, a point of the plane of the convex polygon `points` with normal `normal`, lies in
/// the polygon (its boundary included): on the same side of every edge.
pub fn inside_convex(points: &[DVec3], normal: DVec3, p: DVec3) -> bool {
    let flat = flatten(normal);
    let q = flat(p);
    let count = points.len();
    let (mut left, mut right) = (false, false);
    for index in 0..count {
        let (a, b) = (flat(points[index]), flat(points[(index + 1) % count]));
        let side = (b - a).perp_dot(q - a);
        if side > 0.0 {
            left = true;
        } else if side < 0.0 {
            right = true;
        }
        if left && right {
            return false;
        }
    }
    count >= 3
}

/// Where the segment from `from` to `to` crosses a convex polygon.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    /// The parameter along the segment, strictly between 0 and 1.
    pub t: f64,
    /// The point.
    pub point: DVec3,
    /// +1 when the segment runs against the polygon's normal (the normal faces where the segment
    /// comes from: into a volume whose normals point out), -1 when along it.
    pub sign: i32,
}

/// The crossing of the segment `from`-`to` with the convex polygon `points` (normal `normal`), if
/// the segment crosses its plane strictly between its ends at a point of the polygon. A segment
/// parallel to the plane crosses nothing.
pub fn segment_crossing(
    from: DVec3,
    to: DVec3,
    points: &[DVec3],
    normal: DVec3,
) -> Option<Crossing> {
    let direction = to - from;
    let along = normal.dot(direction);
    if points.is_empty() || along.abs() <= 1e-14 * normal.length() * direction.length() {
        return None;
    }
    let t = normal.dot(points[0] - from) / along;
    if !(t > 0.0 && t < 1.0) {
        return None;
    }
    let point = from + direction * t;
    inside_convex(points, normal, point).then_some(Crossing {
        t,
        point,
        sign: if along < 0.0 { 1 } else { -1 },
    })
}

/// The spans scanline `y` cuts out of the projected polygon `points`, by the rule every
/// scan conversion here follows (`hidden::covered_pixels`): an edge is crossed when
/// `ymin <= y < ymax`, the crossings sorted pair up by parity.
pub fn row_spans(points: &[DVec2], y: f64) -> Vec<(f64, f64)> {
    let count = points.len();
    let mut crossings = Vec::with_capacity(count);
    if count < 3 {
        return Vec::new();
    }
    for index in 0..count {
        let (a, b) = (points[index], points[(index + 1) % count]);
        let (low, high) = if a.y <= b.y { (a, b) } else { (b, a) };
        if low.y <= y && y < high.y {
            crossings.push(low.x + (y - low.y) * (high.x - low.x) / (high.y - low.y));
        }
    }
    stepwise_core::sort_by_number(&mut crossings, |&x| x);
    crossings
        .chunks_exact(2)
        .map(|pair| (pair[0], pair[1]))
        .collect()
}

/// The pixels `ceil(xl) <= x < ceil(xr)` of a span, within `0..width`.
pub fn span_pixels((xl, xr): (f64, f64), width: usize) -> Range<usize> {
    let start = xl.ceil().clamp(0.0, width as f64) as usize;
    let end = xr.ceil().clamp(0.0, width as f64) as usize;
    start..end.max(start)
}

/// Whether pixel `x` lies in one of the spans.
pub fn in_spans(spans: &[(f64, f64)], x: usize, width: usize) -> Option<(f64, f64)> {
    spans
        .iter()
        .copied()
        .find(|span| span_pixels(*span, width).contains(&x))
}

/// The centroid (mean of the vertices) of a polygon.
pub fn centroid(points: &[DVec3]) -> DVec3 {
    points.iter().copied().sum::<DVec3>() / points.len().max(1) as f64
}
