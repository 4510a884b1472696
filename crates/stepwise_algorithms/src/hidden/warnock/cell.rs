//! Cells, how a polygon lies with respect to one, the cases that decide it, and the polygons
//! prepared for the tests.

use stepwise_core::{DVec2, WorldRect};

use crate::hidden::Plane;

/// A rectangle of pixels `[x0, x1) x [y0, y1)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Cell {
    /// First column.
    pub x0: u32,
    /// First row.
    pub y0: u32,
    /// One past the last column.
    pub x1: u32,
    /// One past the last row.
    pub y1: u32,
}

impl Cell {
    /// Width in pixels.
    pub fn width(self) -> u32 {
        self.x1 - self.x0
    }

    /// Height in pixels.
    pub fn height(self) -> u32 {
        self.y1 - self.y0
    }

    /// Pixels in the cell.
    pub fn area(self) -> usize {
        self.width() as usize * self.height() as usize
    }

    /// The corners of its rectangle of sample points: lower left, lower right, upper left, upper
    /// right.
    pub fn corners(self) -> [DVec2; 4] {
        let (ax, ay) = (f64::from(self.x0), f64::from(self.y0));
        let (bx, by) = (f64::from(self.x1 - 1), f64::from(self.y1 - 1));
        [
            DVec2::new(ax, ay),
            DVec2::new(bx, ay),
            DVec2::new(ax, by),
            DVec2::new(bx, by),
        ]
    }

    pub(super) fn text(self) -> String {
        format!("[{}, {}) x [{}, {})", self.x0, self.x1, self.y0, self.y1)
    }

    /// The cell's outline in world coordinates (pixel squares around the samples).
    pub(super) fn world(self) -> WorldRect {
        WorldRect::from_corners(
            DVec2::new(f64::from(self.x0) - 0.5, f64::from(self.y0) - 0.5),
            DVec2::new(f64::from(self.x1) - 0.5, f64::from(self.y1) - 0.5),
        )
    }
}

/// How a polygon's projection lies with respect to a cell's samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Relation {
    /// Covers every sample of the cell.
    Surrounding,
    /// Meets the cell's rectangle of samples and is neither surrounding nor contained.
    Intersecting,
    /// Lies inside the cell's rectangle of samples.
    Contained,
    /// Covers no sample of the cell.
    Outside,
}

impl Relation {
    pub(super) fn name(self) -> &'static str {
        match self {
            Self::Surrounding => "surrounding",
            Self::Intersecting => "intersecting",
            Self::Contained => "contained",
            Self::Outside => "outside",
        }
    }
}

/// Which rule decided a cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Case {
    /// Case 1: no polygon meets the cell.
    NoPolygon,
    /// Case 2: one intersecting or contained polygon.
    OnePolygon,
    /// Case 3: one surrounding polygon.
    Surrounded,
    /// Case 4: a surrounding polygon nearest at the four corners.
    NearestSurrounding,
    /// A one-pixel cell decided by depth at the pixel.
    Pixel,
}

impl Case {
    /// The label of the case: `1` to `4`, `z` for a pixel decided by depth.
    pub fn label(self) -> &'static str {
        match self {
            Self::NoPolygon => "1",
            Self::OnePolygon => "2",
            Self::Surrounded => "3",
            Self::NearestSurrounding => "4",
            Self::Pixel => "z",
        }
    }

    pub(super) fn index(self) -> usize {
        match self {
            Self::NoPolygon => 0,
            Self::OnePolygon => 1,
            Self::Surrounded => 2,
            Self::NearestSurrounding => 3,
            Self::Pixel => 4,
        }
    }

    pub(super) const ALL: [Self; 5] = [
        Self::NoPolygon,
        Self::OnePolygon,
        Self::Surrounded,
        Self::NearestSurrounding,
        Self::Pixel,
    ];
}

/// What a decided cell shows.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Fill {
    /// The background everywhere.
    Background,
    /// One polygon everywhere.
    Polygon(usize),
    /// The background, then the listed pixels of one polygon.
    Pixels {
        /// The polygon.
        id: usize,
        /// Its pixels in the cell, `[x, y]`.
        pixels: Vec<[u32; 2]>,
    },
}

/// What the stepper writes: a decided cell.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Decision {
    /// The cell.
    pub cell: Cell,
    /// The rule that decided it.
    pub case: Case,
    /// What it shows.
    pub fill: Fill,
}

/// A polygon prepared for the cell tests.
#[derive(Debug)]
pub(super) struct Poly {
    pub(super) id: usize,
    /// The projection, counter-clockwise.
    pub(super) points: Vec<DVec2>,
    pub(super) plane: Plane,
    pub(super) min: DVec2,
    pub(super) max: DVec2,
    /// Which pixels the shared rule covers, a bit per pixel, row by row.
    pub(super) covered: Vec<u64>,
}

impl Poly {
    pub(super) fn covers(&self, width: u32, x: u32, y: u32) -> bool {
        let bit = y as usize * width as usize + x as usize;
        self.covered[bit / 64] >> (bit % 64) & 1 == 1
    }

    /// The plane's depth at an image point (the polygon is not edge-on).
    pub(super) fn depth(&self, p: DVec2) -> f64 {
        self.plane.depth_at(p.x, p.y).unwrap_or(f64::INFINITY)
    }

    pub(super) fn relation(&self, cell: Cell, eps: f64) -> Relation {
        let corners = cell.corners();
        let (lo, hi) = (corners[0], corners[3]);
        if self.max.x < lo.x - eps
            || self.min.x > hi.x + eps
            || self.max.y < lo.y - eps
            || self.min.y > hi.y + eps
        {
            return Relation::Outside;
        }
        let count = self.points.len();
        let mut surrounding = true;
        for i in 0..count {
            let (a, b) = (self.points[i], self.points[(i + 1) % count]);
            let edge = b - a;
            let length = edge.length();
            if length == 0.0 {
                continue;
            }
            // Positive inside (the polygon is counter-clockwise).
            let distances = corners.map(|c| edge.perp_dot(c - a) / length);
            if distances.iter().all(|d| *d < -eps) {
                return Relation::Outside;
            }
            if distances.iter().any(|d| *d <= eps) {
                surrounding = false;
            }
        }
        if surrounding {
            Relation::Surrounding
        } else if self
            .points
            .iter()
            .all(|p| p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y)
        {
            Relation::Contained
        } else {
            Relation::Intersecting
        }
    }
}
