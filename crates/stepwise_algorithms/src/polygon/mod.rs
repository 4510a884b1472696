//! Scan conversion of polygons (script 6.4) and the convexity test (5.3.1).
//!
//! Pixel `(x, y)` is the integer point `(x, y)`. Scanline `y` meets an edge when
//! `ymin <= y < ymax` (so horizontal edges never count and edges are open at their upper end), and a
//! span from `xl` to `xr` sets the pixels `ceil(xl) <= x < ceil(xr)`. Vertices may be fractional:
//! coordinates are taken to the nearest 1/1024 and from then on all arithmetic is exact (integers and
//! fractions with integer numerator and denominator), so no float drift enters a decision.

pub mod convexity;
pub mod left_edge_scan;
pub mod parity_fill;
pub mod scanline;

use std::rc::Rc;

use serde::{Deserialize, Serialize};
use stepwise_core::edit::{Editor, Field, Number, Place, Polygons};
use stepwise_core::{DVec2, Edit, InputError, Role, Scene, Shape, WorldRect};

/// Sub-pixel resolution of vertex coordinates: they are rounded to multiples of `1 / SCALE`.
pub const SCALE: i64 = 1024;

/// Largest absolute vertex coordinate accepted.
pub const POLYGON_BOUND: f64 = 65_536.0;

/// Most vertices accepted over all polygons.
pub const MAX_VERTICES: usize = 100_000;

/// Most pixels the polygons' bounding box may cover (4096 x 4096, the grid of the fill benchmark):
/// every pixel inside may be filled, drawn and kept in the run, and a larger fill would take
/// seconds and hundreds of megabytes.
pub const MAX_FILL_PIXELS: u64 = 1 << 24;

/// Vertex coordinates as the editor and the handles move them: quarter pixels show the span rules
/// at work on fractional vertices.
pub const VERTEX: Number = Number::range(-POLYGON_BOUND, POLYGON_BOUND).snap(0.25);

/// Input of the polygon fills: one polygon, or several that are filled into one picture.
///
/// A `polygons` list holding one polygon reads as `vertices`, the form its share link opens as,
/// so that the CLI and the app hold the same input.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, from = "PolygonFields")]
pub struct PolygonInput {
    /// One polygon's vertices in order (closed implicitly).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertices: Option<Vec<[f64; 2]>>,
    /// Several polygons; their spans accumulate.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub polygons: Option<Vec<Vec<[f64; 2]>>>,
}

/// [`PolygonInput`] as JSON spells it, before one polygon in `polygons` becomes `vertices`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PolygonFields {
    #[serde(default)]
    vertices: Option<Vec<[f64; 2]>>,
    #[serde(default)]
    polygons: Option<Vec<Vec<[f64; 2]>>>,
}

impl From<PolygonFields> for PolygonInput {
    fn from(fields: PolygonFields) -> Self {
        match fields {
            PolygonFields {
                vertices: None,
                polygons: Some(mut polygons),
            } if polygons.len() == 1 => Self::single(polygons.remove(0)),
            PolygonFields { vertices, polygons } => Self { vertices, polygons },
        }
    }
}

impl Edit for PolygonInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        let field = Field::new("vertices", "vertices")
            .key("v")
            .placed(Place::Vertices { prefix: "" });
        let mut polygons = Polygons::from_2d(self.all());
        let before = polygons.clone();
        e.polygons(&field, &mut polygons, &VERTEX);
        if polygons != before {
            let mut all = polygons.to_2d();
            *self = if all.len() == 1 {
                Self::single(all.remove(0))
            } else {
                Self {
                    vertices: None,
                    polygons: Some(all),
                }
            };
        }
    }
}

/// The polygons that show the fills' cases, for every polygon algorithm's preset row.
pub fn input_presets() -> Vec<(&'static str, PolygonInput)> {
    vec![
        (
            "concave (Fig. 6.10)",
            PolygonInput::single(presets::concave()),
        ),
        (
            "horizontal edges",
            PolygonInput::single(presets::horizontal_edges()),
        ),
        ("sliver", PolygonInput::single(presets::sliver())),
        ("star", PolygonInput::single(presets::star())),
    ]
}

impl PolygonInput {
    /// One polygon.
    pub fn single(vertices: Vec<[f64; 2]>) -> Self {
        Self {
            vertices: Some(vertices),
            polygons: None,
        }
    }

    /// The polygons, whichever field holds them.
    pub fn all(&self) -> Vec<&[[f64; 2]]> {
        match (&self.vertices, &self.polygons) {
            (Some(vertices), _) => vec![vertices.as_slice()],
            (None, Some(polygons)) => polygons.iter().map(Vec::as_slice).collect(),
            (None, None) => Vec::new(),
        }
    }

    /// Validates and converts the vertices to exact scaled integers.
    pub fn to_exact(&self) -> Result<Vec<Vec<[i64; 2]>>, InputError> {
        let (field, polygons) = match (&self.vertices, &self.polygons) {
            (Some(_), Some(_)) => {
                return Err(InputError::field(
                    "input",
                    "give either `vertices` or `polygons`, not both",
                ));
            }
            (None, None) => return Err(InputError::field("vertices", "is missing")),
            (Some(_), None) => ("vertices", self.all()),
            (None, Some(_)) => ("polygons", self.all()),
        };
        if polygons.iter().map(|p| p.len()).sum::<usize>() > MAX_VERTICES {
            return Err(InputError::field(
                field,
                format!("more than {MAX_VERTICES} vertices"),
            ));
        }
        let mut exact = Vec::with_capacity(polygons.len());
        for (p, polygon) in polygons.iter().enumerate() {
            let name = |i: usize| {
                if field == "vertices" {
                    format!("vertices[{i}]")
                } else {
                    format!("polygons[{p}][{i}]")
                }
            };
            if polygon.len() < 3 {
                let place = if field == "vertices" {
                    "vertices".to_owned()
                } else {
                    format!("polygons[{p}]")
                };
                return Err(InputError::field(
                    place,
                    format!("has {} vertices; a polygon needs at least 3", polygon.len()),
                ));
            }
            let mut points = Vec::with_capacity(polygon.len());
            for (i, [x, y]) in polygon.iter().enumerate() {
                for (axis, value) in [("0", x), ("1", y)] {
                    if !value.is_finite() {
                        return Err(InputError::field(
                            format!("{}[{axis}]", name(i)),
                            "is not a finite number",
                        ));
                    }
                    if value.abs() > POLYGON_BOUND {
                        return Err(InputError::field(
                            format!("{}[{axis}]", name(i)),
                            format!(
                                "{value} is outside the allowed range -{POLYGON_BOUND}..={POLYGON_BOUND}"
                            ),
                        ));
                    }
                }
                points.push([
                    (x * SCALE as f64).round() as i64,
                    (y * SCALE as f64).round() as i64,
                ]);
            }
            exact.push(points);
        }
        if exact.is_empty() {
            return Err(InputError::field(field, "holds no polygon"));
        }
        let (mut low, mut high) = ([i64::MAX; 2], [i64::MIN; 2]);
        for point in exact.iter().flatten() {
            for axis in 0..2 {
                low[axis] = low[axis].min(point[axis]);
                high[axis] = high[axis].max(point[axis]);
            }
        }
        let [width, height] = [0, 1].map(|axis| {
            u64::try_from(high[axis].saturating_sub(low[axis]) / SCALE).unwrap_or(u64::MAX)
        });
        if width.saturating_mul(height) > MAX_FILL_PIXELS {
            return Err(InputError::field(
                field,
                format!(
                    "the polygons' bounding box is {width} x {height} pixels; at most \
                     {MAX_FILL_PIXELS} pixels (4096 x 4096) can be filled"
                ),
            ));
        }
        Ok(exact)
    }
}

/// An exact rational number `num / den` with `den > 0`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Fraction {
    /// Numerator.
    pub num: i128,
    /// Denominator, positive.
    pub den: i128,
}

impl Fraction {
    /// The smallest integer not below the fraction.
    pub fn ceil(self) -> i64 {
        // 64-bit division when both fit (all coordinates within the bound do): far faster than
        // 128-bit division, and every span needs two.
        if let (Ok(num), Ok(den)) = (i64::try_from(self.num), i64::try_from(self.den)) {
            return -((-num).div_euclid(den));
        }
        (-((-self.num).div_euclid(self.den))) as i64
    }

    /// Compares two fractions exactly.
    pub fn cmp_exact(self, other: Self) -> std::cmp::Ordering {
        (self.num * other.den).cmp(&(other.num * self.den))
    }

    /// The value as a real, for drawing.
    pub fn to_f64(self) -> f64 {
        self.num as f64 / self.den as f64
    }
}

impl std::fmt::Display for Fraction {
    /// Mixed form, reduced: `3`, `4 1/2`, `-2 1/3`, `3/4`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let sign = if self.num < 0 { "-" } else { "" };
        let magnitude = self.num.abs();
        let (whole, rest, den) = match (u64::try_from(magnitude), u64::try_from(self.den)) {
            (Ok(m), Ok(d)) if d > 0 => {
                let (whole, rest) = (m / d, m % d);
                let g = gcd_u64(rest, d);
                (i128::from(whole), i128::from(rest / g), i128::from(d / g))
            }
            _ => {
                let (whole, rest) = (magnitude / self.den, magnitude % self.den);
                let g = gcd(rest, self.den);
                (whole, rest / g, self.den / g)
            }
        };
        match (whole, rest) {
            (_, 0) => write!(f, "{sign}{whole}"),
            (0, _) => write!(f, "{sign}{rest}/{den}"),
            _ => write!(f, "{sign}{whole} {rest}/{den}"),
        }
    }
}

/// The greatest common divisor, at least 1. Remainders and denominators fit 64 bits for
/// coordinates within the bound, and tables format hundreds of fractions per step shown: the
/// binary algorithm (shifts and subtractions) takes a fraction of the time of Euclid's divisions.
fn gcd_u64(mut a: u64, mut b: u64) -> u64 {
    if a == 0 || b == 0 {
        return (a | b).max(1);
    }
    let shift = (a | b).trailing_zeros();
    a >>= a.trailing_zeros();
    loop {
        b >>= b.trailing_zeros();
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        b -= a;
        if b == 0 {
            return a << shift;
        }
    }
}

fn gcd(a: i128, b: i128) -> i128 {
    if let (Ok(a), Ok(b)) = (u64::try_from(a.abs()), u64::try_from(b.abs())) {
        return i128::from(gcd_u64(a, b));
    }
    let (mut a, mut b) = (a.abs(), b.abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a.max(1)
}

/// One non-horizontal edge, oriented upwards, in scaled integer coordinates.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Edge {
    /// Its name from its endpoints, e.g. `AB` (or `2:AB` in the third polygon).
    pub name: String,
    /// Which polygon of the input it belongs to: parity is counted per polygon.
    pub polygon: usize,
    /// Lower endpoint (scaled).
    pub low: [i64; 2],
    /// Upper endpoint (scaled).
    pub high: [i64; 2],
    /// First scanline it meets: `ceil(ymin)`.
    pub first_y: i64,
    /// First scanline it no longer meets: `ceil(ymax)`.
    pub end_y: i64,
}

impl Edge {
    /// The intersection with scanline `y`, exactly.
    pub fn x_at(&self, y: i64) -> Fraction {
        let dy = i128::from(self.high[1] - self.low[1]);
        let dx = i128::from(self.high[0] - self.low[0]);
        let num = i128::from(self.low[0]) * dy
            + (i128::from(y) * i128::from(SCALE) - i128::from(self.low[1])) * dx;
        Fraction {
            num,
            den: i128::from(SCALE) * dy,
        }
    }

    /// What `x` grows by per scanline, `1/m`, over the same denominator as [`Edge::x_at`].
    pub fn increment(&self) -> Fraction {
        let dy = i128::from(self.high[1] - self.low[1]);
        let dx = i128::from(self.high[0] - self.low[0]);
        Fraction {
            num: i128::from(SCALE) * dx,
            den: i128::from(SCALE) * dy,
        }
    }
}

/// The name of vertex `i` as the edges use it: A, B, ..., Z, A1, B1, ...
pub fn vertex_label(i: usize) -> String {
    vertex_name(i)
}

/// Vertex names: A, B, ..., Z, A1, B1, ...
pub(crate) fn vertex_name(i: usize) -> String {
    let letter = char::from(b'A' + (i % 26) as u8);
    if i < 26 {
        letter.to_string()
    } else {
        format!("{letter}{}", i / 26)
    }
}

/// Every edge of every polygon in input order, with `None` for those that meet no scanline
/// (horizontal, or between two scanlines).
pub(crate) fn edges(polygons: &[Vec<[i64; 2]>]) -> Vec<(String, Option<Edge>)> {
    let mut out = Vec::new();
    for (p, polygon) in polygons.iter().enumerate() {
        for i in 0..polygon.len() {
            let j = (i + 1) % polygon.len();
            let prefix = if polygons.len() > 1 {
                format!("{p}:")
            } else {
                String::new()
            };
            let name = format!("{prefix}{}{}", vertex_name(i), vertex_name(j));
            let (a, b) = (polygon[i], polygon[j]);
            let (low, high) = if a[1] <= b[1] { (a, b) } else { (b, a) };
            let first_y = ceil_scaled(low[1]);
            let end_y = ceil_scaled(high[1]);
            let edge = (first_y < end_y).then(|| Edge {
                name: name.clone(),
                polygon: p,
                low,
                high,
                first_y,
                end_y,
            });
            out.push((name, edge));
        }
    }
    out
}

/// `ceil(v / SCALE)`.
pub(crate) fn ceil_scaled(v: i64) -> i64 {
    -((-v).div_euclid(SCALE))
}

/// A world point from scaled coordinates.
pub(crate) fn world(p: [i64; 2]) -> DVec2 {
    DVec2::new(p[0] as f64 / SCALE as f64, p[1] as f64 / SCALE as f64)
}

/// Consecutive pairs of items of the same polygon, given `(polygon, item)` in x order: each polygon
/// fills by its own parity, so the spans of several polygons accumulate instead of cancelling.
pub(crate) fn pairs_by_polygon<T: Copy>(
    items: impl IntoIterator<Item = (usize, T)>,
) -> Vec<(T, T)> {
    // A stable sort by polygon keeps each polygon's items in x order.
    let mut items: Vec<(usize, T)> = items.into_iter().collect();
    stepwise_core::sort_by_number(&mut items, |&(polygon, _)| polygon as f64);
    items
        .chunk_by(|a, b| a.0 == b.0)
        .flat_map(|mine| mine.chunks_exact(2).map(|pair| (pair[0].1, pair[1].1)))
        .collect()
}

/// A filled span: pixels `x_start..=x_end` on scanline `y`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Span {
    /// The scanline.
    pub y: i64,
    /// First pixel.
    pub x_start: i64,
    /// Last pixel.
    pub x_end: i64,
}

/// The `{"pixels", "spans"}` output of a fill.
pub(crate) fn fill_output(spans: &[Span]) -> serde_json::Value {
    let pixels: Vec<[i64; 2]> = spans
        .iter()
        .flat_map(|s| (s.x_start..=s.x_end).map(move |x| [x, s.y]))
        .collect();
    let spans: Vec<[i64; 3]> = spans.iter().map(|s| [s.y, s.x_start, s.x_end]).collect();
    serde_json::json!({ "pixels": pixels, "spans": spans })
}

/// The picture every fill shares: grid, the polygons with vertex names, the pixels filled so far.
pub(crate) fn polygon_scene(polygons: &Rc<Vec<Vec<[i64; 2]>>>, spans: &[Span]) -> Scene {
    let points = polygons.iter().flatten().map(|p| world(*p));
    let bounds =
        WorldRect::around(points).unwrap_or(WorldRect::from_corners(DVec2::ZERO, DVec2::ONE));
    let min = [
        bounds.min.x.floor() as i64 - 1,
        bounds.min.y.floor() as i64 - 1,
    ];
    let max = [
        bounds.max.x.ceil() as i64 + 1,
        bounds.max.y.ceil() as i64 + 1,
    ];
    let mut scene = Scene::new(
        WorldRect::from_corners(
            DVec2::new(min[0] as f64, min[1] as f64),
            DVec2::new(max[0] as f64, max[1] as f64),
        )
        .expand(0.5),
    );
    scene.push(Shape::Grid { min, max });
    let cells: Vec<[i64; 2]> = spans
        .iter()
        .flat_map(|s| (s.x_start..=s.x_end).map(move |x| [x, s.y]))
        .collect();
    scene.cells(cells, Role::Set);
    for (p, polygon) in polygons.iter().enumerate() {
        for (i, vertex) in polygon.iter().enumerate() {
            let next = polygon[(i + 1) % polygon.len()];
            scene.segment(world(*vertex), world(next), Role::Ideal);
            let name = if polygons.len() > 1 {
                format!("{p}:{}", vertex_name(i))
            } else {
                vertex_name(i)
            };
            scene.point(world(*vertex), name, Role::Ideal);
        }
    }
    scene
}

/// Presets of the view and the tests.
pub mod presets {
    /// A concave polygon like Fig. 6.10 (its spans on scanline 8 run from 2 to 4 and from 9).
    pub fn concave() -> Vec<[f64; 2]> {
        vec![
            [2.0, 3.0],
            [7.0, 1.0],
            [13.0, 5.0],
            [13.0, 11.0],
            [7.0, 7.0],
            [2.0, 9.0],
        ]
    }

    /// Horizontal edges at the bottom and the top, like Fig. 6.12.
    pub fn horizontal_edges() -> Vec<[f64; 2]> {
        vec![
            [1.0, 1.0],
            [6.0, 1.0],
            [9.0, 4.0],
            [13.0, 4.0],
            [13.0, 9.0],
            [9.0, 9.0],
            [7.0, 6.0],
            [4.0, 6.0],
            [4.0, 9.0],
            [1.0, 9.0],
        ]
    }

    /// A long thin sliver (6.4.3): few scanlines hold a pixel of it.
    pub fn sliver() -> Vec<[f64; 2]> {
        vec![[1.0, 1.0], [14.0, 4.5], [14.25, 5.0]]
    }

    /// A self-intersecting five-pointed star, filled by parity.
    pub fn star() -> Vec<[f64; 2]> {
        vec![
            [8.0, 15.0],
            [11.5, 1.0],
            [1.0, 10.0],
            [15.0, 10.0],
            [4.5, 1.0],
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::{Fraction, gcd_u64};

    /// Euclid's algorithm, the reference for the binary one.
    fn euclid(mut a: u64, mut b: u64) -> u64 {
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a.max(1)
    }

    #[test]
    fn binary_gcd_matches_euclid() {
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let edges = [0, 1, 2, 3, 1 << 37, (1 << 37) - 1, u64::MAX, u64::MAX - 1];
        for &a in &edges {
            for &b in &edges {
                assert_eq!(gcd_u64(a, b), euclid(a, b), "gcd({a}, {b})");
            }
        }
        for _ in 0..10_000 {
            // Shared powers of two and shared odd factors, as in scaled fractions.
            let common = (next() % 4096) << (next() % 12);
            let (a, b) = (
                (next() >> 24) * common.max(1),
                (next() >> 24) * common.max(1),
            );
            assert_eq!(gcd_u64(a, b), euclid(a, b), "gcd({a}, {b})");
        }
    }

    #[test]
    fn fractions_print_reduced_in_mixed_form() {
        let cases = [
            (9, 2, "4 1/2"),
            (-7, 3, "-2 1/3"),
            (6, 8, "3/4"),
            (1024 * 3, 1024, "3"),
            (0, 5, "0"),
        ];
        for (num, den, text) in cases {
            assert_eq!(Fraction { num, den }.to_string(), text);
        }
    }
}
