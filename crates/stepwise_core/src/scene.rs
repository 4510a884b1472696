//! The display list an algorithm draws: world coordinates, semantic roles, no pixels.

use glam::DVec2;
use serde::Serialize;

/// What a shape means; each backend maps roles to colours through a [`Palette`], so a light, dark or
/// presenter theme recolours every algorithm at once.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Role {
    /// Grid lines and axis labels.
    Grid,
    /// The ideal geometry the algorithm approximates (the true line, circle, ellipse).
    Ideal,
    /// Pixels already written.
    Set,
    /// Pixels the next decision chooses between.
    Candidate,
    /// The pixel or point the algorithm is at.
    Current,
    /// The candidate the last decision chose.
    Chosen,
    /// The midpoint M or another point where a decision variable is evaluated.
    Midpoint,
    /// A decision variable that is positive (or a test that passed).
    Positive,
    /// A decision variable that is negative or zero (or a test that failed).
    Negative,
    /// Construction lines: octant borders, region switches, symmetry arrows.
    Guide,
    /// Plain text.
    Label,
}

/// An axis-aligned rectangle in world coordinates (y grows upwards).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WorldRect {
    /// Lower-left corner.
    pub min: DVec2,
    /// Upper-right corner.
    pub max: DVec2,
}

impl WorldRect {
    /// The rectangle spanned by two corners in any order.
    pub fn from_corners(a: DVec2, b: DVec2) -> Self {
        Self {
            min: a.min(b),
            max: a.max(b),
        }
    }

    /// The smallest rectangle holding all `points`, or `None` for no points.
    pub fn around(points: impl IntoIterator<Item = DVec2>) -> Option<Self> {
        let mut points = points.into_iter();
        let first = points.next()?;
        Some(
            points.fold(Self::from_corners(first, first), |rect, p| Self {
                min: rect.min.min(p),
                max: rect.max.max(p),
            }),
        )
    }

    /// The rectangle grown by `margin` on every side.
    #[must_use]
    pub fn expand(self, margin: f64) -> Self {
        Self {
            min: self.min - DVec2::splat(margin),
            max: self.max + DVec2::splat(margin),
        }
    }

    /// Width and height.
    pub fn size(self) -> DVec2 {
        self.max - self.min
    }
}

/// Where a text's position lies relative to the text.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Anchor {
    /// The position is the text's centre.
    Center,
    /// The position is the left end of the text's baseline middle.
    Left,
    /// The position is the right end of the text's middle.
    Right,
}

/// One element of a [`Scene`].
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "shape", rename_all = "kebab-case")]
pub enum Shape {
    /// A pixel grid: one cell per integer point `(x, y)` with `min <= (x, y) <= max`, the cell centred
    /// on the point, with coordinate labels along the lower and left edges.
    Grid {
        /// Lowest cell.
        min: [i64; 2],
        /// Highest cell.
        max: [i64; 2],
    },
    /// Unit cells centred on integer points, drawn in one colour.
    Cells {
        /// The cells' integer centres.
        cells: Vec<[i64; 2]>,
        /// Their meaning.
        role: Role,
    },
    /// A straight segment.
    Segment {
        /// Start.
        from: DVec2,
        /// End.
        to: DVec2,
        /// Its meaning.
        role: Role,
        /// Drawn dashed (construction lines).
        dashed: bool,
    },
    /// An axis-aligned ellipse outline (a circle when both radii agree).
    Ellipse {
        /// Centre.
        center: DVec2,
        /// Semi-axes along x and y.
        radii: DVec2,
        /// Its meaning.
        role: Role,
    },
    /// A small dot with an optional label beside it.
    Point {
        /// Position.
        at: DVec2,
        /// Text beside the dot.
        label: Option<String>,
        /// Its meaning.
        role: Role,
    },
    /// An arrow from one point to another.
    Arrow {
        /// Tail.
        from: DVec2,
        /// Head.
        to: DVec2,
        /// Its meaning.
        role: Role,
    },
    /// A filled polygon with an outline.
    Polygon {
        /// Vertices in order.
        points: Vec<DVec2>,
        /// Its meaning.
        role: Role,
    },
    /// Text placed in the world.
    Text {
        /// Position.
        at: DVec2,
        /// The text.
        text: String,
        /// How the text sits relative to `at`.
        anchor: Anchor,
        /// Its meaning.
        role: Role,
    },
}

/// A display list in world coordinates (y up, pixel `(x, y)` centred on the integer point `(x, y)`),
/// built by an algorithm from its state. Shapes are drawn in order.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Scene {
    /// The part of the world worth showing.
    pub view: WorldRect,
    /// The shapes, back to front.
    pub shapes: Vec<Shape>,
    /// A caption for exports (the step's narration); the app shows it beside the canvas instead.
    pub caption: String,
}

impl Default for Scene {
    fn default() -> Self {
        Self {
            view: WorldRect::from_corners(DVec2::splat(-1.0), DVec2::splat(1.0)),
            shapes: Vec::new(),
            caption: String::new(),
        }
    }
}

impl Scene {
    /// An empty scene showing `view`.
    pub fn new(view: WorldRect) -> Self {
        Self {
            view,
            shapes: Vec::new(),
            caption: String::new(),
        }
    }

    /// Appends a shape.
    pub fn push(&mut self, shape: Shape) {
        self.shapes.push(shape);
    }

    /// Appends a labelled point.
    pub fn point(&mut self, at: DVec2, label: impl Into<String>, role: Role) {
        let label = label.into();
        self.push(Shape::Point {
            at,
            label: (!label.is_empty()).then_some(label),
            role,
        });
    }

    /// Appends a solid segment.
    pub fn segment(&mut self, from: DVec2, to: DVec2, role: Role) {
        self.push(Shape::Segment {
            from,
            to,
            role,
            dashed: false,
        });
    }

    /// Appends a dashed segment.
    pub fn dashed(&mut self, from: DVec2, to: DVec2, role: Role) {
        self.push(Shape::Segment {
            from,
            to,
            role,
            dashed: true,
        });
    }

    /// Appends cells in one role (nothing for an empty list).
    pub fn cells(&mut self, cells: Vec<[i64; 2]>, role: Role) {
        if !cells.is_empty() {
            self.push(Shape::Cells { cells, role });
        }
    }

    /// Appends text.
    pub fn text(&mut self, at: DVec2, text: impl Into<String>, anchor: Anchor, role: Role) {
        self.push(Shape::Text {
            at,
            text: text.into(),
            anchor,
            role,
        });
    }
}

/// Every how many cells a coordinate label goes when a cell is `cell_px` wide and labels need
/// `min_gap_px` between them: 1, 2, 5, 10, 20, 40, ... (shared by the app and the exports, so both
/// label the same coordinates).
pub fn label_interval(cell_px: f64, min_gap_px: f64) -> i64 {
    let mut every = 1_i64;
    while (every as f64) * cell_px < min_gap_px && every < 1 << 40 {
        every = match every {
            1 => 2,
            2 => 5,
            n => n * 2,
        };
    }
    every
}

/// An sRGB colour with straight alpha.
pub type Rgba = [u8; 4];

/// Colours for each [`Role`], plus the background; shared by every backend so that an export looks
/// like the screen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Palette {
    /// Canvas background.
    pub background: Rgba,
    /// Grid lines.
    pub grid: Rgba,
    /// Ideal geometry.
    pub ideal: Rgba,
    /// Pixels written.
    pub set: Rgba,
    /// Candidate pixels.
    pub candidate: Rgba,
    /// The current pixel.
    pub current: Rgba,
    /// The chosen candidate.
    pub chosen: Rgba,
    /// Midpoints.
    pub midpoint: Rgba,
    /// Positive decision values.
    pub positive: Rgba,
    /// Negative or zero decision values.
    pub negative: Rgba,
    /// Construction lines.
    pub guide: Rgba,
    /// Text.
    pub label: Rgba,
}

impl Palette {
    /// Dark text on white, for print and light rooms. Colours are chosen to stay apart for the common
    /// colour-vision deficiencies (blue/orange rather than red/green for the decision's sign).
    pub const LIGHT: Self = Self {
        background: [255, 255, 255, 255],
        grid: [200, 204, 212, 255],
        ideal: [20, 20, 20, 255],
        set: [52, 101, 164, 255],
        candidate: [252, 204, 120, 255],
        current: [30, 60, 110, 255],
        chosen: [230, 140, 20, 255],
        midpoint: [200, 40, 120, 255],
        positive: [0, 114, 178, 255],
        negative: [213, 94, 0, 255],
        guide: [120, 120, 130, 255],
        label: [25, 25, 30, 255],
    };

    /// Light text on near-black, for dark rooms.
    pub const DARK: Self = Self {
        background: [24, 26, 30, 255],
        grid: [70, 74, 82, 255],
        ideal: [240, 240, 240, 255],
        set: [90, 150, 230, 255],
        candidate: [140, 100, 30, 255],
        current: [180, 210, 255, 255],
        chosen: [255, 170, 40, 255],
        midpoint: [255, 90, 170, 255],
        positive: [86, 180, 233, 255],
        negative: [240, 128, 40, 255],
        guide: [150, 150, 160, 255],
        label: [235, 235, 240, 255],
    };

    /// High contrast on white, for projectors: black lines, saturated fills, darker grid.
    pub const LIGHT_HIGH_CONTRAST: Self = Self {
        background: [255, 255, 255, 255],
        grid: [150, 155, 165, 255],
        ideal: [0, 0, 0, 255],
        set: [20, 70, 160, 255],
        candidate: [255, 190, 70, 255],
        current: [0, 25, 80, 255],
        chosen: [215, 100, 0, 255],
        midpoint: [190, 0, 100, 255],
        positive: [0, 90, 170, 255],
        negative: [200, 70, 0, 255],
        guide: [70, 70, 80, 255],
        label: [0, 0, 0, 255],
    };

    /// High contrast on black, for dark rooms with a projector.
    pub const DARK_HIGH_CONTRAST: Self = Self {
        background: [0, 0, 0, 255],
        grid: [110, 115, 125, 255],
        ideal: [255, 255, 255, 255],
        set: [80, 160, 255, 255],
        candidate: [170, 120, 20, 255],
        current: [210, 230, 255, 255],
        chosen: [255, 185, 0, 255],
        midpoint: [255, 80, 200, 255],
        positive: [110, 200, 255, 255],
        negative: [255, 140, 40, 255],
        guide: [200, 200, 210, 255],
        label: [255, 255, 255, 255],
    };

    /// The colour of a role.
    pub const fn color(&self, role: Role) -> Rgba {
        match role {
            Role::Grid => self.grid,
            Role::Ideal => self.ideal,
            Role::Set => self.set,
            Role::Candidate => self.candidate,
            Role::Current => self.current,
            Role::Chosen => self.chosen,
            Role::Midpoint => self.midpoint,
            Role::Positive => self.positive,
            Role::Negative => self.negative,
            Role::Guide => self.guide,
            Role::Label => self.label,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rect_around_points() {
        let rect = WorldRect::around([DVec2::new(3.0, -1.0), DVec2::new(-2.0, 4.0)]);
        assert_eq!(
            rect,
            Some(WorldRect {
                min: DVec2::new(-2.0, -1.0),
                max: DVec2::new(3.0, 4.0)
            })
        );
        assert_eq!(WorldRect::around(std::iter::empty()), None);
    }
}
