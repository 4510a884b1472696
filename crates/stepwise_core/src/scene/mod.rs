//! The display list an algorithm draws: world coordinates, semantic roles, no pixels.

use glam::{DVec2, DVec3};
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
    /// The n-th of several objects told apart by colour (the polygons of a hidden-surface scene);
    /// the eight colours repeat.
    Series(u8),
    /// A colour shown as itself, the same in every theme: a swatch of the input or output of a
    /// colour conversion, a face of a colour solid. Filled opaque.
    Rgb([u8; 3]),
}

impl Role {
    /// A number per role (the series after the named roles, then the colours), for digests.
    pub const fn index(self) -> u32 {
        match self {
            Self::Grid => 0,
            Self::Ideal => 1,
            Self::Set => 2,
            Self::Candidate => 3,
            Self::Current => 4,
            Self::Chosen => 5,
            Self::Midpoint => 6,
            Self::Positive => 7,
            Self::Negative => 8,
            Self::Guide => 9,
            Self::Label => 10,
            Self::Series(n) => 11 + n as u32,
            Self::Rgb([r, g, b]) => 1 << 24 | (r as u32) << 16 | (g as u32) << 8 | b as u32,
        }
    }

    /// How opaque a filled polygon of this role is: a colour shown as itself is opaque, other
    /// roles are translucent, so that what lies under them shows.
    pub const fn fill_alpha(self) -> u8 {
        match self {
            Self::Rgb(_) => 255,
            _ => 90,
        }
    }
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
    /// A raster drawn as one picture with crisp pixels (a frame buffer, a chart's colours).
    Image(Image),
    /// An open chain of segments (a curve, a locus).
    Polyline {
        /// The points, in order.
        points: Vec<DVec2>,
        /// Colour.
        role: Role,
        /// Dashed rather than solid.
        dashed: bool,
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
    /// Shapes in space, seen through an [`Orbit`]; backends call [`Scene::flattened`] to draw them.
    pub space: Option<Space>,
    /// How the app reads out the point under the pointer, when the world's units are not the
    /// scene's own (a chromaticity chart); whole world coordinates otherwise.
    pub readout: Option<Readout>,
    /// What this panel shows, as its heading (empty: none).
    pub title: String,
    /// Further panels shown beside this one (a depth buffer, a tree, a plot), each with its own
    /// world, pan and zoom. Panels of panels are not drawn.
    pub panels: Vec<Panel>,
}

/// A panel beside a scene's main picture.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub enum Panel {
    /// A plane or a space of its own.
    Scene(Box<Scene>),
    /// Curves, which the app draws with a plot widget and exports draw as a scene.
    Plot(crate::Plot),
    /// A table (exports draw the step's tables as panels when asked to).
    Table(crate::Table),
}

impl Panel {
    /// The panel's heading.
    pub fn title(&self) -> &str {
        match self {
            Self::Scene(scene) => &scene.title,
            Self::Plot(plot) => &plot.title,
            Self::Table(table) => &table.title,
        }
    }
}

/// The coordinates a scene's world point stands for: `(world - origin) / per_unit`, shown with
/// `decimals` decimals and the axis names.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Readout {
    /// Where the coordinates are zero, in world units.
    pub origin: DVec2,
    /// World units per coordinate unit, along x and along y.
    pub per_unit: DVec2,
    /// Decimals shown.
    pub decimals: usize,
    /// Names of the two coordinates, e.g. `x` and `y`.
    pub names: [&'static str; 2],
    /// A grid of texels `[columns, rows]`, texel `(i, j)` centred on world `(i, j)`: the texel
    /// under the pointer is named after the coordinates.
    pub cells: Option<[usize; 2]>,
}

impl Readout {
    /// The text for a world point, e.g. `x = 0.313, y = 0.329`.
    pub fn text(&self, world: DVec2) -> String {
        let value = (world - self.origin) / self.per_unit;
        let text = format!(
            "{} = {}, {} = {}",
            self.names[0],
            fixed_text(value.x, self.decimals),
            self.names[1],
            fixed_text(value.y, self.decimals)
        );
        // Cell k spans [k - 1/2, k + 1/2); the floor, not `round`, which gives -0 left of 0.
        #[allow(
            clippy::cast_possible_truncation,
            reason = "checked to lie within the grid first"
        )]
        let cell = |x: f64, n: usize| {
            let k = (x + 0.5).floor();
            (k >= 0.0 && k < n as f64).then_some(k as usize)
        };
        match self.cells {
            Some([columns, rows]) => match (cell(world.x, columns), cell(world.y, rows)) {
                (Some(i), Some(j)) => format!("{text}, texel ({i}, {j})"),
                _ => text,
            },
            None => text,
        }
    }
}

/// `value` with `decimals` decimals, without the sign of a value that rounds to zero ("-0.00").
fn fixed_text(value: f64, decimals: usize) -> String {
    let text = format!("{value:.decimals$}");
    match text.strip_prefix('-') {
        Some(unsigned) if unsigned.chars().all(|c| c == '0' || c == '.') => unsigned.to_owned(),
        _ => text,
    }
}

impl Default for Scene {
    fn default() -> Self {
        Self::new(WorldRect::from_corners(
            DVec2::splat(-1.0),
            DVec2::splat(1.0),
        ))
    }
}

impl Scene {
    /// An empty scene showing `view`.
    pub fn new(view: WorldRect) -> Self {
        Self {
            view,
            shapes: Vec::new(),
            caption: String::new(),
            space: None,
            readout: None,
            title: String::new(),
            panels: Vec::new(),
        }
    }

    /// The scene with a heading.
    #[must_use]
    pub fn titled(mut self, title: impl Into<String>) -> Self {
        self.title = title.into();
        self
    }

    /// Whether the main panel has nothing to draw: then only the other panels are shown.
    pub fn main_is_empty(&self) -> bool {
        self.shapes.is_empty() && self.space.is_none()
    }

    /// Adds a panel beside this scene.
    pub fn add_panel(&mut self, panel: Panel) {
        self.panels.push(panel);
    }

    /// An empty scene of shapes in space, first seen from `orbit`.
    pub fn new_space(orbit: Orbit) -> Self {
        Self {
            space: Some(Space {
                shapes: Vec::new(),
                orbit,
                field_of_view: None,
            }),
            ..Self::default()
        }
    }

    /// Appends a shape in space (making this a scene in space if it was not).
    pub fn push3(&mut self, shape: Shape3) {
        self.space
            .get_or_insert_with(|| Space {
                shapes: Vec::new(),
                orbit: Orbit::default(),
                field_of_view: None,
            })
            .shapes
            .push(shape);
    }

    /// Appends a solid or dashed segment in space.
    pub fn segment3(&mut self, from: DVec3, to: DVec3, role: Role, dashed: bool) {
        self.push3(Shape3::Segment {
            from,
            to,
            role,
            dashed,
        });
    }

    /// Appends a labelled point in space.
    pub fn point3(&mut self, at: DVec3, label: impl Into<String>, role: Role) {
        let label = label.into();
        self.push3(Shape3::Point {
            at,
            label: (!label.is_empty()).then_some(label),
            role,
        });
    }

    /// The scene as flat shapes: the space (if any) projected through `orbit` (the scene's own orbit
    /// when `None`), followed by the flat shapes. A flat scene comes back unchanged.
    ///
    /// The projection is orthographic and scaled so that the space's bounding sphere is
    /// [`SPACE_DIAMETER`] world units across whatever the orbit, so turning the view never rescales
    /// it. Faces are drawn back to front by their mean depth, then segments, points and text.
    ///
    /// ```
    /// use stepwise_core::{DVec3, Orbit, Role, Scene, Shape};
    ///
    /// let mut scene = Scene::new_space(Orbit { yaw: 0.0, pitch: 0.0 });
    /// scene.segment3(DVec3::ZERO, DVec3::X, Role::Ideal, false);
    /// let flat = scene.flattened(None);
    /// let Shape::Segment { from, to, .. } = &flat.shapes[0] else { panic!("a segment") };
    /// // Seen from the front, x points right: the segment runs from left to right.
    /// assert!(to.x > from.x && (to.y - from.y).abs() < 1e-9);
    /// ```
    pub fn flattened(&self, orbit: Option<Orbit>) -> std::borrow::Cow<'_, Self> {
        let Some(space) = &self.space else {
            return std::borrow::Cow::Borrowed(self);
        };
        let orbit = orbit.unwrap_or(space.orbit);
        let (center, radius) = space.bounds();
        let scale = SPACE_DIAMETER / (2.0 * radius);
        // A perspective camera sits where the bounding sphere just fills its field of view.
        let eye_distance = space.field_of_view.map(|degrees| {
            let half = (degrees.clamp(5.0, 170.0) / 2.0).to_radians();
            radius / half.sin()
        });
        let project = |p: DVec3| {
            let (flat, depth) = orbit.project(p - center);
            match eye_distance {
                // Nearer points (negative depth) spread out; the sphere's centre keeps its scale.
                Some(distance) => {
                    let w = (distance + depth).max(distance * 1e-3);
                    (flat * (scale * distance / w), depth)
                }
                None => (flat * scale, depth),
            }
        };
        let mut faces = Vec::new();
        let mut others = Vec::new();
        for shape in &space.shapes {
            match shape {
                Shape3::Polygon { points, role } => {
                    let projected: Vec<(DVec2, f64)> = points.iter().map(|p| project(*p)).collect();
                    let depth = projected.iter().map(|(_, d)| d).sum::<f64>()
                        / projected.len().max(1) as f64;
                    faces.push((
                        depth,
                        Shape::Polygon {
                            points: projected.into_iter().map(|(p, _)| p).collect(),
                            role: *role,
                        },
                    ));
                }
                Shape3::Segment {
                    from,
                    to,
                    role,
                    dashed,
                } => others.push(Shape::Segment {
                    from: project(*from).0,
                    to: project(*to).0,
                    role: *role,
                    dashed: *dashed,
                }),
                Shape3::Point { at, label, role } => others.push(Shape::Point {
                    at: project(*at).0,
                    label: label.clone(),
                    role: *role,
                }),
                Shape3::Text { at, text, role } => others.push(Shape::Text {
                    at: project(*at).0,
                    text: text.clone(),
                    anchor: Anchor::Center,
                    role: *role,
                }),
            }
        }
        // Larger depth is farther away: draw those first.
        crate::sort_by_number(&mut faces, |face| -face.0);
        let half = SPACE_DIAMETER / 2.0 + 1.0;
        let mut flat = Self::new(WorldRect::from_corners(
            DVec2::splat(-half),
            DVec2::splat(half),
        ));
        flat.caption.clone_from(&self.caption);
        flat.readout.clone_from(&self.readout);
        flat.title.clone_from(&self.title);
        flat.panels.clone_from(&self.panels);
        flat.shapes = faces.into_iter().map(|(_, shape)| shape).collect();
        flat.shapes.extend(others);
        flat.shapes.extend(self.shapes.iter().cloned());
        std::borrow::Cow::Owned(flat)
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

/// How wide, in world units of the flattened scene, a scene's space is drawn (so that the
/// renderers' default scale gives a picture of a useful size).
pub const SPACE_DIAMETER: f64 = 24.0;

/// A direction to look at a scene in space from: turned `yaw` radians about the vertical y axis, then
/// tilted `pitch` radians about the horizontal axis. Yaw 0, pitch 0 looks along -z with x to the
/// right and y up (the script's eye at the origin looking down the negative z axis).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Orbit {
    /// Turn about the y axis, radians (positive brings the +x side toward the viewer).
    pub yaw: f64,
    /// Tilt, radians (positive looks down from above); kept within about ±1.5.
    pub pitch: f64,
}

impl Default for Orbit {
    fn default() -> Self {
        Self {
            yaw: 0.6,
            pitch: 0.35,
        }
    }
}

impl Orbit {
    /// The largest tilt: just short of looking straight down, where "up" on screen is undefined.
    pub const MAX_PITCH: f64 = 1.5;

    /// The orbit turned by `d_yaw` and tilted by `d_pitch`, the tilt clamped to ±[`Orbit::MAX_PITCH`].
    #[must_use]
    pub fn turned(self, d_yaw: f64, d_pitch: f64) -> Self {
        Self {
            yaw: (self.yaw + d_yaw).rem_euclid(std::f64::consts::TAU),
            pitch: (self.pitch + d_pitch).clamp(-Self::MAX_PITCH, Self::MAX_PITCH),
        }
    }

    /// The point on screen (x right, y up) and its depth (larger is farther from the viewer).
    pub fn project(self, point: DVec3) -> (DVec2, f64) {
        let (sin_yaw, cos_yaw) = self.yaw.sin_cos();
        let (sin_pitch, cos_pitch) = self.pitch.sin_cos();
        // Turn about y, then tilt about the screen's x axis.
        let x = cos_yaw * point.x - sin_yaw * point.z;
        let z = sin_yaw * point.x + cos_yaw * point.z;
        // Tilting by +pitch brings the top (+y) towards the viewer (+z): seen from above.
        let y = cos_pitch * point.y - sin_pitch * z;
        let depth = -(sin_pitch * point.y + cos_pitch * z);
        (DVec2::new(x, y), depth)
    }
}

/// One element of a scene's [`Space`].
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "shape", rename_all = "kebab-case")]
pub enum Shape3 {
    /// A straight segment.
    Segment {
        /// Start.
        from: DVec3,
        /// End.
        to: DVec3,
        /// Its meaning.
        role: Role,
        /// Drawn dashed (hidden or construction lines).
        dashed: bool,
    },
    /// A dot with an optional label.
    Point {
        /// Position.
        at: DVec3,
        /// Text beside the dot.
        label: Option<String>,
        /// Its meaning.
        role: Role,
    },
    /// A translucent planar face.
    Polygon {
        /// Vertices in order.
        points: Vec<DVec3>,
        /// Its meaning.
        role: Role,
    },
    /// Text centred on a point.
    Text {
        /// Position.
        at: DVec3,
        /// The text.
        text: String,
        /// Its meaning.
        role: Role,
    },
}

/// Shapes in space and the direction they are first seen from; the app lets the user orbit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Space {
    /// The shapes.
    pub shapes: Vec<Shape3>,
    /// The initial view direction (exports use it).
    pub orbit: Orbit,
    /// A perspective camera's vertical field of view in degrees, looking at the shapes' centre
    /// from the orbit's direction; `None` projects orthographically.
    pub field_of_view: Option<f64>,
}

impl Space {
    /// Centre and radius of a sphere around every shape (at least 1e-9, so a single point works).
    pub fn bounds(&self) -> (DVec3, f64) {
        let mut min = DVec3::splat(f64::INFINITY);
        let mut max = DVec3::splat(f64::NEG_INFINITY);
        let mut add = |p: DVec3| {
            min = min.min(p);
            max = max.max(p);
        };
        for shape in &self.shapes {
            match shape {
                Shape3::Segment { from, to, .. } => {
                    add(*from);
                    add(*to);
                }
                Shape3::Point { at, .. } | Shape3::Text { at, .. } => add(*at),
                Shape3::Polygon { points, .. } => points.iter().copied().for_each(&mut add),
            }
        }
        if !min.is_finite() || !max.is_finite() {
            return (DVec3::ZERO, 1.0);
        }
        let center = (min + max) * 0.5;
        (center, ((max - min).length() * 0.5).max(1e-9))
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

mod image;
mod labels;
mod palette;

pub use image::{Image, Pixels};
pub use labels::{LabelSpace, PlacedLabel, place_labels};
pub use palette::Palette;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pointer_readout_never_prints_minus_zero() {
        let readout = Readout {
            origin: DVec2::ZERO,
            per_unit: DVec2::splat(10.0),
            decimals: 2,
            names: ["x", "y"],
            cells: None,
        };
        assert_eq!(
            readout.text(DVec2::new(-0.0001, -0.04)),
            "x = 0.00, y = 0.00"
        );
        assert_eq!(readout.text(DVec2::new(-0.06, 12.5)), "x = -0.01, y = 1.25");
        // Over a grid of 4 x 2 cells, the cell under the point is named; beside it, none.
        let grid = Readout {
            cells: Some([4, 2]),
            ..readout
        };
        assert_eq!(
            grid.text(DVec2::new(2.6, 0.4)),
            "x = 0.26, y = 0.04, texel (3, 0)"
        );
        assert_eq!(grid.text(DVec2::new(2.6, 1.6)), "x = 0.26, y = 0.16");
        // Left of texel 0's centre is still texel 0, never -0.
        assert_eq!(
            grid.text(DVec2::new(-0.3, -0.2)),
            "x = -0.03, y = -0.02, texel (0, 0)"
        );
        assert_eq!(fixed_text(-0.4, 0), "0");
        assert_eq!(fixed_text(-0.6, 0), "-1");
    }

    #[test]
    fn a_perspective_camera_shrinks_what_is_farther() {
        // Two unit segments across x, one near the viewer (+z) and one far (-z): their drawn
        // lengths with and without a perspective camera.
        let lengths = |field_of_view: Option<f64>| {
            let mut scene = Scene::new_space(Orbit {
                yaw: 0.0,
                pitch: 0.0,
            });
            if let Some(space) = scene.space.as_mut() {
                space.field_of_view = field_of_view;
            }
            for z in [2.0, -2.0] {
                scene.segment3(
                    DVec3::new(-1.0, 0.0, z),
                    DVec3::new(1.0, 0.0, z),
                    Role::Ideal,
                    false,
                );
            }
            let flat = scene.flattened(None);
            let lengths: Vec<f64> = flat
                .shapes
                .iter()
                .filter_map(|shape| match shape {
                    Shape::Segment { from, to, .. } => Some(from.distance(*to)),
                    _ => None,
                })
                .collect();
            (lengths[0], lengths[1])
        };
        let (near, far) = lengths(Some(60.0));
        assert!(near > far * 1.5, "{near} {far}");
        let (near, far) = lengths(None);
        assert!((near - far).abs() < 1e-9, "orthographic: {near} {far}");
    }

    #[test]
    fn images_digest_their_pixels_and_find_the_pixel_under_a_point() {
        let image = |c: u8| {
            Image::new(
                DVec2::new(10.0, 20.0),
                3,
                2,
                Pixels::Colors(vec![[c, 0, 0, 255]; 6]),
            )
        };
        assert_eq!(image(1).revision, image(1).revision);
        assert_ne!(image(1).revision, image(2).revision);
        let one = image(1);
        assert_eq!(one.pixel_at(DVec2::new(10.0, 20.0)), Some([0, 0]));
        assert_eq!(one.pixel_at(DVec2::new(12.4, 21.4)), Some([2, 1]));
        assert_eq!(one.pixel_at(DVec2::new(12.6, 21.0)), None);
        assert_eq!(one.pixel_at(DVec2::new(9.4, 20.0)), None);
        // Rows come out top first.
        let rows = Image::new(
            DVec2::ZERO,
            1,
            2,
            Pixels::Roles(vec![Some(Role::Set), None]),
        )
        .rows_from_top(&Palette::LIGHT);
        assert_eq!(rows, vec![[0, 0, 0, 0], Palette::LIGHT.color(Role::Set)]);
        let cells = Image::from_cells(&[[2, 3], [4, 3]], &[[9, 9, 9, 255]; 2]).expect("an image");
        assert_eq!(
            (cells.width, cells.height, cells.origin),
            (3, 1, DVec2::new(2.0, 3.0))
        );
        assert_eq!(cells.color(&Palette::LIGHT, 1), None);
    }

    #[test]
    fn a_positive_pitch_looks_down_from_above() {
        let orbit = Orbit {
            yaw: 0.0,
            pitch: 0.5,
        };
        let (top, _) = orbit.project(DVec3::Y);
        let (near, near_depth) = orbit.project(DVec3::Z);
        let (_, far_depth) = orbit.project(-DVec3::Z);
        assert!(top.y > 0.0);
        // From above, what is nearer to the viewer (+z) sits lower on the screen.
        assert!(near.y < 0.0, "{near}");
        assert!(near_depth < far_depth);
    }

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
