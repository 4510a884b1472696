//! An independent visible-surface reference, written from the raw input vertices and sharing no
//! code with the crate: the nearest polygon at a pixel centre (the view along +z, smaller z
//! nearer), and the span rule of scan conversion decided pixel by pixel.

/// The depth of the plane through `polygon` at (x, y), from Newell's normal; `None` when the
/// polygon is seen edge-on.
pub fn depth(polygon: &[[f64; 3]], x: f64, y: f64) -> Option<f64> {
    let (mut nx, mut ny, mut nz) = (0.0, 0.0, 0.0);
    let count = polygon.len() as f64;
    let (mut cx, mut cy, mut cz) = (0.0, 0.0, 0.0);
    for (i, a) in polygon.iter().enumerate() {
        let b = polygon[(i + 1) % polygon.len()];
        nx += (a[1] - b[1]) * (a[2] + b[2]);
        ny += (a[2] - b[2]) * (a[0] + b[0]);
        nz += (a[0] - b[0]) * (a[1] + b[1]);
        cx += a[0] / count;
        cy += a[1] / count;
        cz += a[2] / count;
    }
    let size = (nx * nx + ny * ny + nz * nz).sqrt();
    (nz.abs() > 1e-9 * size).then(|| cz - (nx * (x - cx) + ny * (y - cy)) / nz)
}

/// The distance from (px, py) to the segment from-to in the image plane.
fn segment_distance(px: f64, py: f64, from: [f64; 3], to: [f64; 3]) -> f64 {
    let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
    let length2 = dx * dx + dy * dy;
    let along = if length2 > 0.0 {
        (((px - from[0]) * dx + (py - from[1]) * dy) / length2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (px - from[0] - along * dx).hypot(py - from[1] - along * dy)
}

/// Whether (x, y) lies inside the convex polygon's projection (either orientation), farther than
/// `margin` from every edge.
fn strictly_inside(polygon: &[[f64; 3]], x: f64, y: f64, margin: f64) -> bool {
    // The side of every edge the point lies on: all the same, and never on an edge's line.
    let mut side = None;
    for (i, a) in polygon.iter().enumerate() {
        let b = polygon[(i + 1) % polygon.len()];
        let cross = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
        let this = cross.partial_cmp(&0.0);
        if this == Some(std::cmp::Ordering::Equal) || this.is_none() {
            return false;
        }
        if side.is_some_and(|side| side != this) {
            return false;
        }
        side = Some(this);
        if segment_distance(x, y, *a, b) <= margin {
            return false;
        }
    }
    true
}

#[allow(
    clippy::option_option,
    reason = "three outcomes read best as undecided, background and a polygon"
)]
/// The polygon seen at the pixel centre (x, y): `Some(Some(i))` polygon `i`, `Some(None)` the
/// background, `None` undecided (the centre within `margin` of some polygon's edge, or two
/// polygons equally near there).
pub fn nearest(polygons: &[Vec<[f64; 3]>], x: f64, y: f64, margin: f64) -> Option<Option<usize>> {
    let mut best: Option<(f64, usize)> = None;
    let mut tie = false;
    for (id, polygon) in polygons.iter().enumerate() {
        let near_edge = (0..polygon.len()).any(|i| {
            segment_distance(x, y, polygon[i], polygon[(i + 1) % polygon.len()]) <= margin
        });
        if near_edge {
            return None;
        }
        if !strictly_inside(polygon, x, y, margin) {
            continue;
        }
        let Some(z) = depth(polygon, x, y) else {
            continue;
        };
        match best {
            Some((best_z, _)) if (z - best_z).abs() <= 1e-9 => tie = true,
            Some((best_z, _)) if z > best_z => {}
            _ => {
                best = Some((z, id));
                tie = false;
            }
        }
    }
    if tie {
        None
    } else {
        Some(best.map(|(_, id)| id))
    }
}

/// The raw vertices of a scene's polygons.
pub fn vertices(specs: &[stepwise_algorithms::hidden::PolygonSpec]) -> Vec<Vec<[f64; 3]>> {
    specs.iter().map(|spec| spec.vertices.clone()).collect()
}

/// The span rule decided for one pixel with exact integers, for vertices on a 1/`scale` grid: the
/// integer point (x, y) is covered when an odd number of edges with ymin <= y < ymax cross
/// scanline y at or left of x (so a span from xl to xr covers ceil(xl) <= x < ceil(xr)).
pub fn span_rule_covers(points: &[[i64; 2]], scale: i64, x: i64, y: i64) -> bool {
    let (x, y) = (i128::from(x * scale), i128::from(y * scale));
    let mut crossings = 0;
    for (i, a) in points.iter().enumerate() {
        let b = points[(i + 1) % points.len()];
        let (low, high) = if a[1] <= b[1] { (*a, b) } else { (b, *a) };
        let (lx, ly, hx, hy) = (
            i128::from(low[0]),
            i128::from(low[1]),
            i128::from(high[0]),
            i128::from(high[1]),
        );
        if ly <= y && y < hy {
            // The crossing lx + (y - ly) (hx - lx) / (hy - ly) lies at or left of x.
            if lx * (hy - ly) + (y - ly) * (hx - lx) <= x * (hy - ly) {
                crossings += 1;
            }
        }
    }
    crossings % 2 == 1
}
