//! Clipping (script chapter 5): lines against rectangles and convex polygons, polygons against
//! windows, lines in 3D against the canonical view volumes, and clipping in homogeneous coordinates.
//!
//! Coordinates are real numbers (`f64`, as the script's `float`), bounded by [`CLIP_BOUND`]. A
//! clipped segment keeps the direction from `from` to `to`. Shared here: the inputs and their
//! validation, the rectangle and convex-polygon types, and the scene pieces every clipper draws (the
//! window with its region codes, the parameter axis of the parametric clippers).

pub mod cohen_sutherland;
pub mod cohen_sutherland_3d;
pub mod cyrus_beck;
pub mod homogeneous;
pub mod liang_barsky;
pub mod liang_barsky_3d;
pub mod liang_barsky_polygon;
pub mod sutherland_hodgman;
pub mod volume;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field, Number, Place, RECT};
use stepwise_core::{Anchor, DVec2, DVec3, Edit, InputError, Role, Scene, VarValue, WorldRect};

/// The largest absolute coordinate accepted: far beyond any picture, small enough that products of
/// coordinates stay exact enough in `f64`.
pub const CLIP_BOUND: f64 = 1e6;

/// A validated clip rectangle (`xmin < xmax`, `ymin < ymax`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rect {
    /// Left edge.
    pub xmin: f64,
    /// Bottom edge.
    pub ymin: f64,
    /// Right edge.
    pub xmax: f64,
    /// Top edge.
    pub ymax: f64,
}

impl Rect {
    /// Checks a `[xmin, ymin, xmax, ymax]` window, naming `field` when it is empty, inverted or out of
    /// range.
    pub fn from_window(field: &str, window: [f64; 4]) -> Result<Self, InputError> {
        for (index, value) in window.iter().enumerate() {
            check_coordinate(&format!("{field}[{index}]"), *value)?;
        }
        let [xmin, ymin, xmax, ymax] = window;
        if xmin >= xmax {
            return Err(InputError::field(
                field,
                format!(
                    "xmin {} is not below xmax {}: the window is empty or inverted ([xmin, ymin, xmax, ymax])",
                    num(xmin),
                    num(xmax)
                ),
            ));
        }
        if ymin >= ymax {
            return Err(InputError::field(
                field,
                format!(
                    "ymin {} is not below ymax {}: the window is empty or inverted ([xmin, ymin, xmax, ymax])",
                    num(ymin),
                    num(ymax)
                ),
            ));
        }
        Ok(Self {
            xmin,
            ymin,
            xmax,
            ymax,
        })
    }

    /// Whether a point lies in the closed rectangle.
    pub fn contains(&self, p: DVec2) -> bool {
        (self.xmin..=self.xmax).contains(&p.x) && (self.ymin..=self.ymax).contains(&p.y)
    }

    /// The corners counter-clockwise from the lower left.
    pub fn corners(&self) -> [DVec2; 4] {
        [
            DVec2::new(self.xmin, self.ymin),
            DVec2::new(self.xmax, self.ymin),
            DVec2::new(self.xmax, self.ymax),
            DVec2::new(self.xmin, self.ymax),
        ]
    }

    /// As a world rectangle.
    pub fn world(&self) -> WorldRect {
        WorldRect::from_corners(
            DVec2::new(self.xmin, self.ymin),
            DVec2::new(self.xmax, self.ymax),
        )
    }
}

/// A validated convex clip polygon: at least three vertices, counter-clockwise, every turn strictly
/// to the left, once around.
#[derive(Debug, Clone, PartialEq)]
pub struct ConvexPolygon {
    /// The vertices, counter-clockwise.
    pub vertices: Vec<DVec2>,
}

impl ConvexPolygon {
    /// Checks a clip polygon, naming `field` and the vertex at fault.
    pub fn new(field: &str, vertices: &[[f64; 2]]) -> Result<Self, InputError> {
        if vertices.len() < 3 {
            return Err(InputError::field(
                field,
                format!(
                    "a clip polygon needs at least 3 vertices, not {}",
                    vertices.len()
                ),
            ));
        }
        let points = vertices
            .iter()
            .enumerate()
            .map(|(index, point)| check_point(&format!("{field}[{index}]"), *point))
            .collect::<Result<Vec<_>, _>>()?;
        let count = points.len();
        let mut left = 0;
        let mut right = 0;
        let mut turning = 0.0;
        let mut first_bad = None;
        for index in 0..count {
            let before = points[(index + count - 1) % count];
            let here = points[index];
            let after = points[(index + 1) % count];
            let (incoming, outgoing) = (here - before, after - here);
            if incoming == DVec2::ZERO || outgoing == DVec2::ZERO {
                return Err(InputError::field(
                    format!("{field}[{index}]"),
                    "repeats its neighbour: every clip edge needs a length",
                ));
            }
            let cross = incoming.perp_dot(outgoing);
            turning += cross.atan2(incoming.dot(outgoing));
            if cross > 0.0 {
                left += 1;
            } else {
                right += 1;
                first_bad.get_or_insert((index, cross));
            }
        }
        if left == 0 && right == count && first_bad.is_some_and(|(_, c)| c < 0.0) {
            let all_right = points.iter().enumerate().all(|(index, here)| {
                let before = points[(index + count - 1) % count];
                let after = points[(index + 1) % count];
                (*here - before).perp_dot(after - *here) < 0.0
            });
            if all_right {
                return Err(InputError::field(
                    field,
                    "the vertices run clockwise; list the clip polygon counter-clockwise",
                ));
            }
        }
        if let Some((index, cross)) = first_bad {
            let problem = if cross == 0.0 {
                "lies on the line through its neighbours; drop it so every vertex is a corner"
            } else {
                "turns right: the clip polygon must be convex and counter-clockwise"
            };
            return Err(InputError::field(format!("{field}[{index}]"), problem));
        }
        if turning > 1.5 * std::f64::consts::TAU {
            return Err(InputError::field(
                field,
                "the boundary winds around more than once: not a convex polygon",
            ));
        }
        Ok(Self { vertices: points })
    }

    /// The rectangle as a clip polygon, counter-clockwise from the lower left.
    pub fn from_rect(rect: &Rect) -> Self {
        Self {
            vertices: rect.corners().to_vec(),
        }
    }

    /// The edges as (start, end) pairs, counter-clockwise.
    pub fn edges(&self) -> impl Iterator<Item = (DVec2, DVec2)> + '_ {
        let count = self.vertices.len();
        (0..count).map(move |i| (self.vertices[i], self.vertices[(i + 1) % count]))
    }

    /// Whether a point lies in the closed polygon.
    pub fn contains(&self, p: DVec2) -> bool {
        self.edges().all(|(a, b)| (b - a).perp_dot(p - a) >= 0.0)
    }
}

/// Checks one coordinate against [`CLIP_BOUND`].
pub(crate) fn check_coordinate(field: &str, value: f64) -> Result<(), InputError> {
    if !value.is_finite() {
        return Err(InputError::field(field, "must be a finite number"));
    }
    if value.abs() > CLIP_BOUND {
        return Err(InputError::field(
            field,
            format!(
                "{} is outside the allowed range -{CLIP_BOUND:e}..={CLIP_BOUND:e}",
                num(value)
            ),
        ));
    }
    Ok(())
}

/// Checks a 2D point.
pub(crate) fn check_point(field: &str, point: [f64; 2]) -> Result<DVec2, InputError> {
    check_coordinate(&format!("{field}[0]"), point[0])?;
    check_coordinate(&format!("{field}[1]"), point[1])?;
    Ok(DVec2::new(point[0], point[1]))
}

/// Checks a 3D point.
pub(crate) fn check_point3(field: &str, point: [f64; 3]) -> Result<DVec3, InputError> {
    for (index, value) in point.iter().enumerate() {
        check_coordinate(&format!("{field}[{index}]"), *value)?;
    }
    Ok(DVec3::from_array(point))
}

/// A number as the panels show it: integers without a fraction, others to four decimals.
pub(crate) fn num(value: f64) -> String {
    VarValue::Real(value).to_string()
}

/// A point as the panels show it.
pub(crate) fn point_text(p: DVec2) -> String {
    format!("({}, {})", num(p.x), num(p.y))
}

/// A 3D point as the panels show it.
pub(crate) fn point3_text(p: DVec3) -> String {
    format!("({}, {}, {})", num(p.x), num(p.y), num(p.z))
}

/// The input of the 2D line clippers: a segment and a window (Cohen-Sutherland, Liang-Barsky) or a
/// convex clip polygon (Cyrus-Beck, which also takes a window).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LineClipInput {
    /// The clip rectangle `[xmin, ymin, xmax, ymax]`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub window: Option<[f64; 4]>,
    /// A convex clip polygon, counter-clockwise (Cyrus-Beck only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub clip: Option<Vec<[f64; 2]>>,
    /// Start of the segment.
    pub from: [f64; 2],
    /// End of the segment.
    pub to: [f64; 2],
}

/// Coordinates of the clipping inputs as fields and handles move them: quarter units keep the
/// fields and links short.
pub const COORDINATE: Number = Number::range(-CLIP_BOUND, CLIP_BOUND).snap(0.25);

/// The clip region shared by the 2D clippers: a window or a convex clip polygon.
fn edit_region(
    e: &mut dyn Editor,
    window: &mut Option<[f64; 4]>,
    clip: &mut Option<Vec<[f64; 2]>>,
) {
    let window_field = Field::new("window", "window")
        .key("w")
        .components(RECT)
        .placed(Place::Rect);
    e.option(
        &window_field,
        window,
        || [0.0, 0.0, 12.0, 8.0],
        |e, field, window| {
            e.reals(field, window, &COORDINATE);
        },
    );
    let clip_field = Field::new("clip", "clip polygon").placed(Place::Vertices { prefix: "C" });
    e.option(
        &clip_field,
        clip,
        || vec![[0.0, 0.0], [12.0, 0.0], [6.0, 8.0]],
        |e, field, clip| e.polygon_2d(field, clip, &COORDINATE),
    );
}

impl Edit for LineClipInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        edit_region(e, &mut self.window, &mut self.clip);
        e.reals(
            &Field::new("from", "P0").point(),
            &mut self.from,
            &COORDINATE,
        );
        e.reals(&Field::new("to", "P1").point(), &mut self.to, &COORDINATE);
    }
}

impl Edit for PolygonClipInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        edit_region(e, &mut self.window, &mut self.clip);
        let field = Field::new("polygon", "polygon")
            .key("v")
            .placed(Place::Vertices { prefix: "" });
        e.polygon_2d(&field, &mut self.polygon, &COORDINATE);
    }
}

impl LineClipInput {
    /// The window of an algorithm that clips against a rectangle only.
    pub(crate) fn window_only(&self, algorithm: &str) -> Result<Rect, InputError> {
        if self.clip.is_some() {
            return Err(InputError::field(
                "clip",
                format!(
                    "{algorithm} clips against a rectangle: give `window` [xmin, ymin, xmax, ymax]"
                ),
            ));
        }
        let window = self
            .window
            .ok_or_else(|| InputError::field("window", "is missing"))?;
        Rect::from_window("window", window)
    }

    /// The clip polygon: `clip`, or the window as a rectangle.
    pub(crate) fn convex(&self) -> Result<ConvexPolygon, InputError> {
        match (&self.window, &self.clip) {
            (Some(_), Some(_)) => Err(InputError::field(
                "clip",
                "give either `window` or `clip`, not both",
            )),
            (Some(window), None) => Ok(ConvexPolygon::from_rect(&Rect::from_window(
                "window", *window,
            )?)),
            (None, Some(clip)) => ConvexPolygon::new("clip", clip),
            (None, None) => Err(InputError::field(
                "clip",
                "is missing (a convex polygon [[x, y], ...] counter-clockwise, or `window`)",
            )),
        }
    }

    /// The segment's endpoints.
    pub(crate) fn endpoints(&self) -> Result<(DVec2, DVec2), InputError> {
        Ok((check_point("from", self.from)?, check_point("to", self.to)?))
    }
}

/// The input of the 2D polygon clippers: a subject polygon and a window or a convex clip polygon.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PolygonClipInput {
    /// The clip rectangle `[xmin, ymin, xmax, ymax]`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub window: Option<[f64; 4]>,
    /// A convex clip polygon, counter-clockwise (Sutherland-Hodgman only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub clip: Option<Vec<[f64; 2]>>,
    /// The subject polygon's vertices in order (any orientation, convex or not).
    pub polygon: Vec<[f64; 2]>,
}

impl PolygonClipInput {
    /// The subject's vertices, checked: at least three, in range.
    pub(crate) fn subject(&self) -> Result<Vec<DVec2>, InputError> {
        if self.polygon.len() < 3 {
            return Err(InputError::field(
                "polygon",
                format!(
                    "a polygon needs at least 3 vertices, not {}",
                    self.polygon.len()
                ),
            ));
        }
        if self.polygon.len() > MAX_SUBJECT_VERTICES {
            return Err(InputError::field(
                "polygon",
                format!(
                    "{} vertices is more than the {MAX_SUBJECT_VERTICES} a clipper here shows",
                    self.polygon.len()
                ),
            ));
        }
        self.polygon
            .iter()
            .enumerate()
            .map(|(index, p)| check_point(&format!("polygon[{index}]"), *p))
            .collect()
    }

    /// The window of an algorithm that clips against a rectangle only.
    pub(crate) fn window_only(&self, algorithm: &str) -> Result<Rect, InputError> {
        LineClipInput {
            window: self.window,
            clip: self.clip.clone(),
            from: [0.0; 2],
            to: [0.0; 2],
        }
        .window_only(algorithm)
    }

    /// The clip polygon: `clip`, or the window as a rectangle.
    pub(crate) fn convex(&self) -> Result<ConvexPolygon, InputError> {
        LineClipInput {
            window: self.window,
            clip: self.clip.clone(),
            from: [0.0; 2],
            to: [0.0; 2],
        }
        .convex()
    }
}

/// Subject polygons and windows that show the polygon clippers' cases, named for the app.
pub fn polygon_presets() -> Vec<(&'static str, PolygonClipInput)> {
    let window = Some([0.0, 0.0, 12.0, 8.0]);
    vec![
        (
            "script example (5.3.2)",
            sutherland_hodgman::script_example(),
        ),
        ("window enclosed", liang_barsky_polygon::enclosing_example()),
        (
            "concave, splits in two",
            PolygonClipInput {
                window,
                clip: None,
                polygon: vec![
                    [-2.0, 2.0],
                    [6.0, -3.0],
                    [14.0, 2.0],
                    [14.0, 10.0],
                    [6.0, 3.0],
                    [-2.0, 10.0],
                ],
            },
        ),
        (
            "around a corner",
            PolygonClipInput {
                window,
                clip: None,
                polygon: vec![[8.0, 5.0], [15.0, 6.0], [10.0, 11.0]],
            },
        ),
        (
            "window inside",
            PolygonClipInput {
                window,
                clip: None,
                polygon: vec![[-3.0, -2.0], [15.0, -2.0], [15.0, 10.0], [-3.0, 10.0]],
            },
        ),
        ("convex clip polygon", sutherland_hodgman::hexagon_example()),
    ]
}

/// The most subject vertices a polygon clipper accepts: each becomes several steps.
pub const MAX_SUBJECT_VERTICES: usize = 4096;

/// What a line clipper writes once it has decided: the visible part of the segment, or nothing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineVerdict {
    /// The clipped segment from the `from` side to the `to` side, or `None` when rejected.
    pub segment: Option<[DVec2; 2]>,
}

/// The JSON output of a 2D line clipper: `accepted` and `segment` are `null` until it decides.
pub(crate) fn line_output(items: &[LineVerdict]) -> Value {
    match items.last() {
        None => json!({"accepted": null, "segment": null}),
        Some(LineVerdict { segment: None }) => json!({"accepted": false, "segment": null}),
        Some(LineVerdict {
            segment: Some([a, b]),
        }) => json!({"accepted": true, "segment": [[a.x, a.y], [b.x, b.y]]}),
    }
}

/// The view of a 2D clipping scene: everything given, with a margin.
pub(crate) fn view_around(points: impl IntoIterator<Item = DVec2>) -> WorldRect {
    let rect = WorldRect::around(points)
        .unwrap_or_else(|| WorldRect::from_corners(DVec2::splat(-1.0), DVec2::splat(1.0)));
    let margin = (rect.size().max_element() * 0.18).max(0.5);
    rect.expand(margin)
}

/// Draws a rectangle's outline.
pub(crate) fn draw_rect(scene: &mut Scene, rect: &Rect, role: Role) {
    let corners = rect.corners();
    for index in 0..4 {
        scene.segment(corners[index], corners[(index + 1) % 4], role);
    }
}

/// The outline of pixel `[x, y]` (a unit square about its centre): a pixel the algorithm is at
/// or looks at, told apart from the filled pixels already written.
pub(crate) fn outline_cell(scene: &mut Scene, [x, y]: [i64; 2], role: Role) {
    let (x, y) = (x as f64, y as f64);
    let corners = [
        DVec2::new(x - 0.5, y - 0.5),
        DVec2::new(x + 0.5, y - 0.5),
        DVec2::new(x + 0.5, y + 0.5),
        DVec2::new(x - 0.5, y + 0.5),
    ];
    draw_outline(scene, &corners, role, false);
}

/// Draws a closed polygon's outline, optionally with its vertices named.
pub(crate) fn draw_outline(scene: &mut Scene, points: &[DVec2], role: Role, dashed: bool) {
    let count = points.len();
    for index in 0..count {
        let (a, b) = (points[index], points[(index + 1) % count]);
        if dashed {
            scene.dashed(a, b, role);
        } else {
            scene.segment(a, b, role);
        }
    }
}

/// The window's edges extended across the view as dashed lines: the nine regions of the outcodes.
pub(crate) fn draw_regions(scene: &mut Scene, rect: &Rect) {
    let view = scene.view;
    for x in [rect.xmin, rect.xmax] {
        scene.dashed(
            DVec2::new(x, view.min.y),
            DVec2::new(x, view.max.y),
            Role::Guide,
        );
    }
    for y in [rect.ymin, rect.ymax] {
        scene.dashed(
            DVec2::new(view.min.x, y),
            DVec2::new(view.max.x, y),
            Role::Guide,
        );
    }
}

/// The part of the line through `a` and `b` that crosses `view`, for drawing a clip edge or a
/// polygon edge extended (`None` when `a = b` or the line misses the view).
pub(crate) fn line_across(view: WorldRect, a: DVec2, b: DVec2) -> Option<(DVec2, DVec2)> {
    let d = b - a;
    let (mut low, mut high) = (f64::NEG_INFINITY, f64::INFINITY);
    for (start, step, min, max) in [
        (a.x, d.x, view.min.x, view.max.x),
        (a.y, d.y, view.min.y, view.max.y),
    ] {
        if step == 0.0 {
            if start < min || start > max {
                return None;
            }
        } else {
            let (t0, t1) = ((min - start) / step, (max - start) / step);
            low = low.max(t0.min(t1));
            high = high.min(t0.max(t1));
        }
    }
    (low.is_finite() && high.is_finite() && low <= high).then(|| (a + d * low, a + d * high))
}

/// Rows a table shows at most: a projector shows no more.
pub(crate) const MAX_TABLE_ROWS: usize = 64;

/// The rows of a table of `total` rows made by `row`, cut to [`MAX_TABLE_ROWS`] around `highlight`
/// (rows saying how many were left out stand in for the rest), with the highlight's index among
/// the rows returned. Only the rows shown are formatted.
pub(crate) fn windowed_rows(
    total: usize,
    highlight: Option<usize>,
    columns: usize,
    row: impl Fn(usize) -> Vec<String>,
) -> (Vec<Vec<String>>, Option<usize>) {
    let keep = MAX_TABLE_ROWS.min(total);
    let first = highlight
        .map_or(0, |h| h.saturating_sub(keep / 2))
        .min(total - keep);
    let gap = |count: usize, what: &str| {
        let mut cells = vec![format!("... {count} {what}")];
        cells.resize(columns.max(1), String::new());
        cells
    };
    let mut rows = Vec::with_capacity(keep + 2);
    if first > 0 {
        rows.push(gap(first, "earlier"));
    }
    rows.extend((first..first + keep).map(row));
    if first + keep < total {
        rows.push(gap(total - first - keep, "more"));
    }
    let offset = usize::from(first > 0);
    let shown = highlight
        .filter(|h| (first..first + keep).contains(h))
        .map(|h| h - first + offset);
    (rows, shown)
}

/// A mark on the parameter axis.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct AxisMark {
    /// The parameter value.
    pub t: f64,
    /// Text above the mark (`left PE`, `tE`).
    pub label: String,
    /// Colour.
    pub role: Role,
}

/// Draws the parameter axis of a parametric clipper below `area` (the geometry's view, which the
/// scene's view is grown to include): t from 0 to 1 spans the area's width, marks outside that range
/// sit at the ends with an arrow, and the interval `[tE, tL]` (when not empty) is drawn thick.
pub(crate) fn parameter_axis(
    scene: &mut Scene,
    area: WorldRect,
    marks: &[AxisMark],
    interval: Option<(f64, f64)>,
) {
    let width = area.size().x;
    let row = (area.size().y * 0.07).max(width * 0.035);
    let x_of = |t: f64| area.min.x + width * (0.2 + 0.6 * t.clamp(-0.1, 1.1));
    let mut order: Vec<&AxisMark> = marks.iter().collect();
    stepwise_core::sort_by_number(&mut order, |mark| mark.t);
    // Labels go to the lowest row where they clear the previous label; a character is taken as
    // 1/70 of the width, about right for the app's canvas and the exports.
    let char_width = width / 70.0;
    let mut row_ends: Vec<f64> = Vec::new();
    let mut levels = Vec::with_capacity(order.len());
    for mark in &order {
        let x = x_of(mark.t);
        let half_width = (mark.label.len() + 8) as f64 * char_width / 2.0;
        let level = row_ends
            .iter()
            .position(|end| *end < x - half_width)
            .unwrap_or(row_ends.len());
        if level == row_ends.len() {
            row_ends.push(f64::NEG_INFINITY);
        }
        row_ends[level] = x + half_width;
        levels.push(level);
    }
    // The axis sits low enough that its label rows stay below the geometry.
    let baseline = area.min.y - row * (row_ends.len() as f64 + 0.5);
    scene.segment(
        DVec2::new(x_of(-0.1), baseline),
        DVec2::new(x_of(1.1), baseline),
        Role::Guide,
    );
    for (t, text) in [(0.0, "t = 0"), (1.0, "t = 1")] {
        let x = x_of(t);
        scene.segment(
            DVec2::new(x, baseline - row * 0.3),
            DVec2::new(x, baseline + row * 0.3),
            Role::Guide,
        );
        scene.text(
            DVec2::new(x, baseline - row * 0.8),
            text,
            Anchor::Center,
            Role::Guide,
        );
    }
    if let Some((t_enter, t_leave)) = interval
        && t_enter <= t_leave
    {
        scene.segment(
            DVec2::new(x_of(t_enter), baseline),
            DVec2::new(x_of(t_leave), baseline),
            Role::Chosen,
        );
    }
    for (mark, level) in order.into_iter().zip(levels) {
        let x = x_of(mark.t);
        let at = DVec2::new(x, baseline);
        let label_at = DVec2::new(x, baseline + row * (1.0 + level as f64));
        scene.segment(at, DVec2::new(x, label_at.y - row * 0.4), mark.role);
        let outside = if mark.t < -0.1 {
            "< "
        } else if mark.t > 1.1 {
            "> "
        } else {
            ""
        };
        scene.text(
            label_at,
            format!("{outside}{} {}", mark.label, num(mark.t)),
            Anchor::Center,
            mark.role,
        );
        scene.point(at, "", mark.role);
    }
    let bottom = baseline - row * 1.4;
    let view = scene.view;
    scene.view = WorldRect::from_corners(DVec2::new(view.min.x, view.min.y.min(bottom)), view.max);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn windows_must_not_be_empty_or_inverted() {
        assert!(Rect::from_window("window", [0.0, 0.0, 4.0, 3.0]).is_ok());
        for window in [
            [0.0, 0.0, 0.0, 3.0],
            [5.0, 0.0, 4.0, 3.0],
            [0.0, 3.0, 4.0, 3.0],
        ] {
            let error = Rect::from_window("window", window).expect_err("refused");
            assert!(error.to_string().contains("empty or inverted"), "{error}");
        }
        let error = Rect::from_window("window", [0.0, 0.0, 2e6, 1.0]).expect_err("refused");
        assert!(error.to_string().contains("window[2]"), "{error}");
    }

    #[test]
    fn clip_polygons_must_be_convex_and_counter_clockwise() {
        let square = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
        assert!(ConvexPolygon::new("clip", &square).is_ok());
        let mut clockwise = square;
        clockwise.reverse();
        let error = ConvexPolygon::new("clip", &clockwise).expect_err("refused");
        assert!(error.to_string().contains("clockwise"), "{error}");
        let arrow = [[0.0, 0.0], [4.0, 2.0], [0.0, 4.0], [1.0, 2.0]];
        let error = ConvexPolygon::new("clip", &arrow).expect_err("refused");
        assert!(error.to_string().contains("clip[3]"), "{error}");
        let collinear = [[0.0, 0.0], [2.0, 0.0], [4.0, 0.0], [2.0, 3.0]];
        let error = ConvexPolygon::new("clip", &collinear).expect_err("refused");
        assert!(error.to_string().contains("clip[1]"), "{error}");
        let star = [
            [-2.0, -3.0],
            [3.0, 1.0],
            [-3.0, 1.0],
            [2.0, -3.0],
            [0.0, 3.0],
        ];
        let error = ConvexPolygon::new("clip", &star).expect_err("refused");
        assert!(error.to_string().contains("more than once"), "{error}");
        let two = [[0.0, 0.0], [1.0, 1.0]];
        assert!(ConvexPolygon::new("clip", &two).is_err());
    }
}
