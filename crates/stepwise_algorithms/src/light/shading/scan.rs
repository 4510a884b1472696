//! The scan conversion all three shadings share: per triangle an edge table (its edges that are
//! not horizontal, low end first), per scanline the active edge table (the two edges the scanline's
//! centre crosses), values interpolated along the active edges and then along the span, and a
//! depth buffer across the whole mesh.
//!
//! The values are z and three more numbers: nothing (flat), the intensity (Gouraud) or the normal
//! (Phong). The rule is the same for all of them, so that the three images cover the same pixels:
//!
//! - pixel `(x, y)` is sampled at its centre `(x + 0.5, y + 0.5)`;
//! - scanline `y` meets an edge when `y_low <= y + 0.5 < y_high`, so a horizontal edge meets none
//!   and a vertex between two edges belongs to exactly one of them;
//! - the span from `xl` to `xr` covers the pixels with `xl <= x + 0.5 < xr`.
//!
//! An edge's crossing is computed from its two ends alone (`t = (y + 0.5 - y_low) / (y_high -
//! y_low)`, `x = x_low + t (x_high - x_low)`), so the two triangles that share an edge get the same
//! `x` to the last bit, and the half-open span gives a pixel centre on it to exactly one of them.
//! Along an edge this is what adding a constant per scanline does, without its rounding drift.
//!
//! ```
//! use stepwise_algorithms::light::shading::scan::{Corner, TriangleScan};
//!
//! let corner = |x, y| Corner { vertex: 0, x, y, values: [0.0; 4] };
//! let scan = TriangleScan::new([corner(0.0, 0.0), corner(4.0, 4.0), corner(4.0, 0.0)], 8);
//! // Centres y + 0.5 = 0.5, 1.5, 2.5, 3.5 lie in [0, 4).
//! assert_eq!(scan.rows, 0..4);
//! let [left, right] = scan.crossings(1).expect("two edges");
//! // At y = 1.5 the span runs from x = 1.5 to 4: centres 1.5, 2.5 and 3.5.
//! assert_eq!(TriangleScan::span(&left, &right, 8), 1..4);
//! ```

use std::ops::Range;

/// The values interpolated over a triangle: `[z, a, b, c]`.
pub type Values = [f64; 4];

/// A corner of a projected triangle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Corner {
    /// The mesh vertex it is.
    pub vertex: usize,
    /// Image x.
    pub x: f64,
    /// Image y.
    pub y: f64,
    /// z and the shading's three values there.
    pub values: Values,
}

/// An edge table entry: an edge that is not horizontal, its lower end first.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EdgeEntry {
    /// The end with the smaller y.
    pub low: Corner,
    /// The end with the larger y.
    pub high: Corner,
}

impl EdgeEntry {
    /// Whether the scanline through `yc` crosses the edge: `y_low <= yc < y_high`.
    pub fn active(&self, yc: f64) -> bool {
        self.low.y <= yc && yc < self.high.y
    }

    /// Where the scanline through `yc` crosses the edge, and the values there.
    pub fn cross(&self, index: usize, yc: f64) -> Crossing {
        let t = (yc - self.low.y) / (self.high.y - self.low.y);
        Crossing {
            edge: index,
            t,
            x: self.low.x + t * (self.high.x - self.low.x),
            values: lerp(self.low.values, self.high.values, t),
        }
    }
}

/// An active edge at one scanline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    /// The edge's index in the triangle's edge table.
    pub edge: usize,
    /// How far along the edge from its low end: `(yc - y_low) / (y_high - y_low)`.
    pub t: f64,
    /// The crossing's x.
    pub x: f64,
    /// The values there.
    pub values: Values,
}

/// One triangle prepared for scan conversion.
#[derive(Debug, Clone, PartialEq)]
pub struct TriangleScan {
    /// The corners in the triangle's vertex order.
    pub corners: [Corner; 3],
    /// The edge table: the edges that are not horizontal, sorted by `y_low` (then `x_low`).
    pub et: Vec<EdgeEntry>,
    /// The scanlines whose centre lies in `[y_min, y_max)`, clipped to the image.
    pub rows: Range<i64>,
}

/// `low + t (high - low)` for every value.
pub fn lerp(low: Values, high: Values, t: f64) -> Values {
    let mut out = low;
    for (value, (l, h)) in out.iter_mut().zip(low.iter().zip(high)) {
        *value = l + t * (h - l);
    }
    out
}

/// The smallest integer `k` with `k + 0.5 >= v`: the first pixel whose centre is not before `v`.
/// Computed by rounding and then checked with the exact comparison, so that it is the same rule
/// whatever the rounding of `v - 0.5`.
pub fn first_centre_at_or_after(v: f64) -> i64 {
    // Coordinates are bounded at validation; the clamp keeps the loops short for anything else.
    let mut k = (v - 0.5).ceil().clamp(-1e9, 1e9) as i64;
    while (k as f64 + 0.5) < v {
        k += 1;
    }
    while ((k - 1) as f64 + 0.5) >= v {
        k -= 1;
    }
    k
}

impl TriangleScan {
    /// The edge table and the scanlines of the triangle with `corners`, on an image `height`
    /// pixels high.
    pub fn new(corners: [Corner; 3], height: usize) -> Self {
        let mut et = Vec::with_capacity(3);
        for (a, b) in [(0, 1), (1, 2), (2, 0)] {
            let (p, q) = (corners[a], corners[b]);
            // Exactly horizontal: no scanline centre satisfies y_low <= yc < y_high.
            #[allow(
                clippy::float_cmp,
                reason = "an edge is horizontal only when exactly so"
            )]
            if p.y == q.y {
                continue;
            }
            let (low, high) = if p.y < q.y { (p, q) } else { (q, p) };
            et.push(EdgeEntry { low, high });
        }
        // By the lower end's y, then its x (two stable sorts, the last by the first key).
        stepwise_core::sort_by_number(&mut et, |edge| edge.low.x);
        stepwise_core::sort_by_number(&mut et, |edge| edge.low.y);
        let y_min = corners.iter().map(|c| c.y).fold(f64::INFINITY, f64::min);
        let y_max = corners
            .iter()
            .map(|c| c.y)
            .fold(f64::NEG_INFINITY, f64::max);
        let rows = if et.is_empty() {
            0..0
        } else {
            let first = first_centre_at_or_after(y_min).max(0);
            let end = first_centre_at_or_after(y_max).min(height as i64);
            first..end.max(first)
        };
        Self { corners, et, rows }
    }

    /// The two active edges at scanline `y`, left one first, with their crossings; `None` if the
    /// scanline does not meet the triangle (outside [`Self::rows`]).
    pub fn crossings(&self, y: i64) -> Option<[Crossing; 2]> {
        let yc = y as f64 + 0.5;
        let mut active = self
            .et
            .iter()
            .enumerate()
            .filter(|(_, edge)| edge.active(yc))
            .map(|(index, edge)| edge.cross(index, yc));
        let (first, second) = (active.next()?, active.next()?);
        if first.x <= second.x {
            Some([first, second])
        } else {
            Some([second, first])
        }
    }

    /// The pixels of the span between two crossings: `xl <= x + 0.5 < xr`, clipped to `width`.
    pub fn span(left: &Crossing, right: &Crossing, width: usize) -> Range<i64> {
        let first = first_centre_at_or_after(left.x).max(0);
        let end = first_centre_at_or_after(right.x).min(width as i64);
        first..end.max(first)
    }

    /// The parameter `s = (x + 0.5 - xl) / (xr - xl)` of pixel `x` on the span and the values
    /// there.
    pub fn at(left: &Crossing, right: &Crossing, x: i64) -> (f64, Values) {
        let width = right.x - left.x;
        let s = if width > 0.0 {
            (x as f64 + 0.5 - left.x) / width
        } else {
            0.0
        };
        (s, lerp(left.values, right.values, s))
    }
}

/// One pixel the scan reaches, with the depth test's operands.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PixelVisit {
    /// Column.
    pub x: usize,
    /// Row.
    pub y: usize,
    /// The span parameter.
    pub s: f64,
    /// The values interpolated there (`values[0]` is z).
    pub values: Values,
    /// What the depth buffer held.
    pub stored: f64,
    /// Whether the pixel passed the depth test (`z < stored`) and was written.
    pub nearer: bool,
}

/// What the scan reports, in order.
pub trait ScanVisitor {
    /// Triangle `index` (into the list scanned) begins.
    fn triangle(&mut self, index: usize, scan: &TriangleScan);
    /// Scanline `y` of the current triangle begins, with its active edges.
    fn scanline(&mut self, y: i64, crossings: &[Crossing; 2]);
    /// Active edge `which` (0 left, 1 right) is crossed; `span` is the pixels between the two.
    fn crossing(&mut self, which: usize, crossings: &[Crossing; 2], span: &Range<i64>);
    /// A pixel of the span, after its depth test.
    fn pixel(&mut self, visit: &PixelVisit);
}

/// Scan-converts `triangles` in order into a `width` x `height` depth buffer (`+infinity` at the
/// start, a pixel written when its z is smaller than the buffer's), telling `visitor` each
/// step. Returns the depth buffer, row by row.
pub fn scan_mesh(
    triangles: &[TriangleScan],
    width: usize,
    height: usize,
    visitor: &mut impl ScanVisitor,
) -> Vec<f64> {
    let mut depth = vec![f64::INFINITY; width * height];
    for (index, scan) in triangles.iter().enumerate() {
        visitor.triangle(index, scan);
        for y in scan.rows.clone() {
            let Some(crossings) = scan.crossings(y) else {
                continue;
            };
            visitor.scanline(y, &crossings);
            let span = TriangleScan::span(&crossings[0], &crossings[1], width);
            visitor.crossing(0, &crossings, &span);
            visitor.crossing(1, &crossings, &span);
            for x in span {
                let (s, values) = TriangleScan::at(&crossings[0], &crossings[1], x);
                let (x, y) = (x as usize, y as usize);
                let at = y * width + x;
                let stored = depth[at];
                let nearer = values[0] < stored;
                if nearer {
                    depth[at] = values[0];
                }
                visitor.pixel(&PixelVisit {
                    x,
                    y,
                    s,
                    values,
                    stored,
                    nearer,
                });
            }
        }
    }
    depth
}

/// Counts the steps a scan takes: one per triangle, three per scanline (the scanline and its
/// two crossings), one per pixel.
#[derive(Debug, Default)]
pub struct StepCount(pub usize);

impl ScanVisitor for StepCount {
    fn triangle(&mut self, _: usize, _: &TriangleScan) {
        self.0 += 1;
    }
    fn scanline(&mut self, _: i64, _: &[Crossing; 2]) {
        self.0 += 1;
    }
    fn crossing(&mut self, _: usize, _: &[Crossing; 2], _: &Range<i64>) {
        self.0 += 1;
    }
    fn pixel(&mut self, _: &PixelVisit) {
        self.0 += 1;
    }
}

/// The pixels each triangle covers, with repeats (for the tests and the coverage check).
#[derive(Debug, Default)]
pub struct Coverage {
    /// `(triangle, x, y)` per pixel reached.
    pub pixels: Vec<(usize, usize, usize)>,
    triangle: usize,
}

impl ScanVisitor for Coverage {
    fn triangle(&mut self, index: usize, _: &TriangleScan) {
        self.triangle = index;
    }
    fn scanline(&mut self, _: i64, _: &[Crossing; 2]) {}
    fn crossing(&mut self, _: usize, _: &[Crossing; 2], _: &Range<i64>) {}
    fn pixel(&mut self, visit: &PixelVisit) {
        self.pixels.push((self.triangle, visit.x, visit.y));
    }
}
