//! Scan conversion of lines and curves (script chapter 6).
//!
//! Pixel `(x, y)` is the unit cell centred on the integer point `(x, y)`; y grows upwards.

pub mod bresenham;
pub mod dda;
pub mod midpoint_circle;
pub mod midpoint_ellipse;

use stepwise_core::edit::{Editor, Field, Number};
use stepwise_core::{DVec2, Edit, InputError, Role, Scene, Shape, WorldRect};

/// A pixel written by a raster algorithm.
pub type Pixel = [i32; 2];

/// Largest absolute coordinate, radius or semi-axis accepted: 2^20.
pub const COORDINATE_BOUND: i64 = 1 << 20;

/// Checks a point's coordinates against [`COORDINATE_BOUND`].
pub(crate) fn check_point(field: &str, point: [i64; 2]) -> Result<(), InputError> {
    InputError::check_bound(&format!("{field}[0]"), point[0], COORDINATE_BOUND)?;
    InputError::check_bound(&format!("{field}[1]"), point[1], COORDINATE_BOUND)
}

/// A world position from integer coordinates.
pub(crate) fn at(x: i64, y: i64) -> DVec2 {
    DVec2::new(x as f64, y as f64)
}

/// A pixel from coordinates already checked against the bounds.
#[inline]
pub(crate) fn pixel(x: i64, y: i64) -> Pixel {
    [x as i32, y as i32]
}

/// A scene with a grid covering the integer box `min..=max` (plus one cell of margin) and the
/// pixels written so far.
pub(crate) fn grid_scene(min: [i64; 2], max: [i64; 2], written: &[Pixel]) -> Scene {
    let min = [min[0] - 1, min[1] - 1];
    let max = [max[0] + 1, max[1] + 1];
    let mut scene =
        Scene::new(WorldRect::from_corners(at(min[0], min[1]), at(max[0], max[1])).expand(0.5));
    scene.push(Shape::Grid { min, max });
    scene.cells(
        written
            .iter()
            .map(|&[x, y]| [i64::from(x), i64::from(y)])
            .collect(),
        Role::Set,
    );
    scene
}

/// Keeps the first occurrence of every pixel, in order: the distinct pixels in the order first
/// written. The output of a prefix is a prefix of the output of the whole.
pub(crate) fn distinct_in_order(pixels: &[Pixel]) -> Vec<Pixel> {
    let mut seen = std::collections::BTreeSet::new();
    pixels.iter().copied().filter(|p| seen.insert(*p)).collect()
}

/// The `{"pixels": [...]}` output object.
pub(crate) fn pixels_output(pixels: &[Pixel]) -> serde_json::Value {
    serde_json::json!({ "pixels": pixels })
}

/// Which role shows a decision variable's sign: positive or not.
pub(crate) fn sign_role(positive: bool) -> Role {
    if positive {
        Role::Positive
    } else {
        Role::Negative
    }
}

/// Input of the line algorithms: two integer endpoints.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LineInput {
    /// The first endpoint; the line is drawn starting here.
    pub from: [i64; 2],
    /// The last endpoint.
    pub to: [i64; 2],
}

/// Whole pixels within [`COORDINATE_BOUND`]: coordinates of the line and curve inputs.
pub const PIXEL: Number =
    Number::range(-(COORDINATE_BOUND as f64), COORDINATE_BOUND as f64).snap(1.0);

/// Whole non-negative lengths (radii, semi-axes) within [`COORDINATE_BOUND`].
pub const LENGTH: Number = Number::range(0.0, COORDINATE_BOUND as f64).snap(1.0);

impl Edit for LineInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.integers(&Field::new("from", "from").point(), &mut self.from, &PIXEL);
        e.integers(&Field::new("to", "to").point(), &mut self.to, &PIXEL);
    }
}

impl LineInput {
    /// Checks both endpoints against [`COORDINATE_BOUND`].
    pub fn validate(&self) -> Result<(), InputError> {
        check_point("from", self.from)?;
        check_point("to", self.to)
    }

    /// The integer box holding both endpoints.
    pub(crate) fn bounds(&self) -> ([i64; 2], [i64; 2]) {
        (
            [self.from[0].min(self.to[0]), self.from[1].min(self.to[1])],
            [self.from[0].max(self.to[0]), self.from[1].max(self.to[1])],
        )
    }
}

/// How a line's octant maps onto the first octant, where the loop of the script runs: the driving
/// axis, and the direction of each world axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Octant {
    /// Whether x is the driving axis (|dx| >= |dy|); otherwise x and y swap roles.
    pub x_major: bool,
    /// +1 or -1: the direction of x from `from` to `to`.
    pub sx: i64,
    /// +1 or -1: the direction of y.
    pub sy: i64,
}

impl Octant {
    /// The octant of the vector `(dx, dy)`; ties |dx| = |dy| count as x-driven.
    pub fn of(dx: i64, dy: i64) -> Self {
        Self {
            x_major: dx.abs() >= dy.abs(),
            sx: if dx < 0 { -1 } else { 1 },
            sy: if dy < 0 { -1 } else { 1 },
        }
    }

    /// The octant's number, 1 to 8 counter-clockwise from the positive x axis (Fig. 6.4).
    pub fn number(self) -> u8 {
        match (self.x_major, self.sx > 0, self.sy > 0) {
            (true, true, true) => 1,
            (false, true, true) => 2,
            (false, false, true) => 3,
            (true, false, true) => 4,
            (true, false, false) => 5,
            (false, false, false) => 6,
            (false, true, false) => 7,
            (true, true, false) => 8,
        }
    }

    /// The world offset of the first-octant offset `(u, v)`: u along the driving axis, v along the
    /// other.
    pub fn world(self, u: f64, v: f64) -> DVec2 {
        let (x, y) = if self.x_major { (u, v) } else { (v, u) };
        DVec2::new(self.sx as f64 * x, self.sy as f64 * y)
    }

    /// Integer version of [`Octant::world`].
    #[inline]
    pub fn world_int(self, u: i64, v: i64) -> [i64; 2] {
        let (x, y) = if self.x_major { (u, v) } else { (v, u) };
        [self.sx * x, self.sy * y]
    }

    /// A sentence saying how the octant is reduced to the first one.
    pub fn describe(self) -> String {
        let axis =
            |positive: bool, name: &str| format!("{}{name}", if positive { "+" } else { "-" });
        let (driving, other) = if self.x_major {
            (axis(self.sx > 0, "x"), axis(self.sy > 0, "y"))
        } else {
            (axis(self.sy > 0, "y"), axis(self.sx > 0, "x"))
        };
        if self.number() == 1 {
            "octant 1: the script's case, no reflection needed".to_owned()
        } else {
            format!(
                "octant {}: the loop runs in octant 1 on the reflected line from (0, 0), with x meaning {driving} and \
                 y meaning {other}",
                self.number()
            )
        }
    }
}
