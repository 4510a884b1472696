//! Warnock's algorithm (script 7.2.4): recursive subdivision of the image into cells until each cell
//! is simple enough to decide.
//!
//! Cells are rectangles of pixels `[x0, x1) x [y0, y1)`. Since pixel `(x, y)` is sampled at the
//! integer point `(x, y)`, a cell's samples fill the closed rectangle `S = [x0, x1 - 1] x [y0, y1 - 1]`
//! (a single point for a one-pixel cell). Each polygon's projection `Q` onto the image plane is
//! classified against `S`, with a small margin `eps` (`1e-9` of the largest coordinate, at least
//! `1e-9`) that keeps rounding on the safe side:
//!
//! - *surrounding*: every corner of `S` lies inside `Q`, farther than `eps` from each edge line, so
//!   every sample of the cell is inside `Q`;
//! - *outside*: a separating line, an axis of `S` or an edge line of `Q`, has `Q` and `S` more than
//!   `eps` apart on its two sides (exact for convex shapes), so no sample is inside `Q`;
//! - *contained*: otherwise, when every vertex of `Q` lies in `S`;
//! - *intersecting*: otherwise.
//!
//! A cell is then decided by the script's cases, in order: (1) no polygon meets it: background;
//! (2) one polygon meets it, intersecting or contained: background, then that polygon's pixels within
//! the cell, by the shared scan-conversion rule ([`super::covered_pixels`]); (3) one polygon meets it
//! and surrounds it: its colour; (4) several meet it, and one surrounding polygon's plane is nearer
//! (smaller z) at all four corners of `S` than every other meeting polygon's plane: its colour (the
//! difference of two planes' depths is affine, so being nearer at the corners means being nearer at
//! every sample). Otherwise a cell of one pixel takes the nearest polygon covering the pixel by the
//! shared rule (a z-buffer of one pixel; the lowest id wins ties), and a larger cell is subdivided:
//! into four quadrants at its centre (`"split": "quadrants"`), or, with `"split": "vertices"`, around
//! the first vertex of a meeting, non-surrounding polygon that lies inside the cell (as in the
//! script's Fig. 7.15), falling back to the centre. A side of one pixel is not split, so a cell
//! becomes two or four cells. Polygons outside a cell are left out of its subcells.
//!
//! The margins make the image agree pixel for pixel with painting by the shared rule in depth order
//! (a z-buffer). Polygons seen edge-on (their plane contains the z direction) cover no pixel and are
//! left out. The input's `viewer` is accepted for uniformity and not used: the image is the
//! orthographic projection along +z.
//!
//! Every cell is a leaf or has at least two children, and there are at most `width * height`
//! leaves, so a run takes at most about `4 * width * height` steps.

use std::rc::Rc;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::Edit;
use stepwise_core::edit::{Choice, Editor, Field};
use stepwise_core::{
    AlgorithmSpec, Anchor, DVec2, InputError, Listing, Meta, Milestone, Role, Scene, Shape,
    StepEvent, StepInfo, Stepper, Table, WorldRect,
};

use super::{
    Face, IdBuffer, Plane, PolygonSpec, SceneInput, covered_pixels, edit_scene, face_name,
    face_role, id_image,
};
use crate::clip::{draw_outline, num};

/// The registry entry.
pub struct Warnock;

/// How an undecided cell is subdivided.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SplitRule {
    /// Into four quadrants at the centre.
    #[default]
    Quadrants,
    /// Around a polygon vertex inside the cell, else at the centre.
    Vertices,
}

/// The input: a [`SceneInput`] plus how cells are subdivided.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WarnockInput {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The polygons, their index being their id in the output.
    pub polygons: Vec<PolygonSpec>,
    /// Accepted for uniformity with the other hidden-surface inputs; not used.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub viewer: Option<[f64; 3]>,
    /// How cells are subdivided: `"quadrants"` (the default) or `"vertices"`.
    #[serde(default)]
    pub split: SplitRule,
}

impl Choice for SplitRule {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::Quadrants, "into quadrants"),
        (Self::Vertices, "around a vertex (Fig. 7.15)"),
    ];
}

impl Edit for WarnockInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        let size = (&mut self.width, &mut self.height);
        edit_scene(e, size, &mut self.polygons, &mut self.viewer, None);
        e.choose(
            &Field::new("split", "subdivide").omit_first(),
            &mut self.split,
        );
    }
}

impl WarnockInput {
    /// The scene part of the input.
    pub fn scene(&self) -> SceneInput {
        SceneInput {
            width: self.width,
            height: self.height,
            polygons: self.polygons.clone(),
            viewer: self.viewer,
        }
    }
}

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

    fn text(self) -> String {
        format!("[{}, {}) x [{}, {})", self.x0, self.x1, self.y0, self.y1)
    }

    /// The cell's outline in world coordinates (pixel squares around the samples).
    fn world(self) -> WorldRect {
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
    fn name(self) -> &'static str {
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

    fn index(self) -> usize {
        match self {
            Self::NoPolygon => 0,
            Self::OnePolygon => 1,
            Self::Surrounded => 2,
            Self::NearestSurrounding => 3,
            Self::Pixel => 4,
        }
    }

    const ALL: [Self; 5] = [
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
struct Poly {
    id: usize,
    /// The projection, counter-clockwise.
    points: Vec<DVec2>,
    plane: Plane,
    min: DVec2,
    max: DVec2,
    /// Which pixels the shared rule covers, a bit per pixel, row by row.
    covered: Vec<u64>,
}

impl Poly {
    fn covers(&self, width: u32, x: u32, y: u32) -> bool {
        let bit = y as usize * width as usize + x as usize;
        self.covered[bit / 64] >> (bit % 64) & 1 == 1
    }

    /// The plane's depth at an image point (the polygon is not edge-on).
    fn depth(&self, p: DVec2) -> f64 {
        self.plane.depth_at(p.x, p.y).unwrap_or(f64::INFINITY)
    }

    fn relation(&self, cell: Cell, eps: f64) -> Relation {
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

#[derive(Debug)]
struct Fixed {
    width: u32,
    height: u32,
    polys: Vec<Poly>,
    /// Ids of the polygons left out because they are seen edge-on.
    edge_on: Vec<usize>,
    eps: f64,
    rule: SplitRule,
    /// Projections of all input polygons, for the outlines.
    outlines: Vec<(usize, Vec<DVec2>)>,
}

/// A cell waiting on the stack with the polygons that met its parent.
#[derive(Debug, Clone)]
struct Pending {
    cell: Cell,
    depth: u32,
    polys: Rc<[u16]>,
}

/// The cell being decided: its polygons and their relations.
#[derive(Debug, Clone)]
struct Current {
    cell: Cell,
    depth: u32,
    /// Poly index and relation, for each polygon that met the parent.
    relations: Vec<(u16, Relation)>,
}

/// How the last decision came about.
#[derive(Debug, Clone, PartialEq)]
enum Outcome {
    Decided {
        case: Case,
        /// The polygon that decided it (cases 2 to 4, and a pixel covered by some polygon).
        winner: Option<u16>,
        pixels: usize,
    },
    Subdivided {
        /// The vertex the split was made around, if any.
        vertex: Option<(u16, DVec2)>,
        at: [u32; 2],
        children: usize,
        /// Why case 4 failed: the first surrounding polygon, and a polygon and corner where
        /// another plane is at least as near.
        blocked: Option<(u16, u16, usize)>,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Start,
    Classify,
    Decide,
    Done,
}

/// The state of a Warnock run.
#[derive(Debug, Clone)]
pub struct WarnockStepper {
    fixed: Rc<Fixed>,
    next: Next,
    stack: Vec<Pending>,
    current: Option<Current>,
    outcome: Option<Outcome>,
    /// Cells decided per case, in the order of [`Case::ALL`].
    counts: [usize; 5],
    subdivisions: usize,
}

const LISTING: Listing = Listing::new(&[
    "push the whole image as a cell",
    "pop a cell; classify each polygon: surrounding / intersecting / contained / outside",
    "  case 1: no polygon meets the cell -> background",
    "  case 2: one intersecting or contained polygon -> background, then its pixels in the cell",
    "  case 3: one polygon, surrounding -> fill with its colour",
    "  case 4: a surrounding polygon is nearer than all others at the 4 corners -> its colour",
    "  a single pixel -> the nearest polygon covering it (z-buffer)",
    "  else: subdivide the cell (centre, or around a vertex) and push the parts",
]);

const LINE_START: u16 = 0;
const LINE_CLASSIFY: u16 = 1;
const LINE_PIXEL: u16 = 6;
const LINE_SUBDIVIDE: u16 = 7;

fn case_line(case: Case) -> u16 {
    match case {
        Case::NoPolygon => 2,
        Case::OnePolygon => 3,
        Case::Surrounded => 4,
        Case::NearestSurrounding => 5,
        Case::Pixel => LINE_PIXEL,
    }
}

impl WarnockStepper {
    /// A stepper at step 0 for validated faces and image size.
    pub fn new(faces: &[Face], width: u32, height: u32, rule: SplitRule) -> Self {
        let scale = faces
            .iter()
            .flat_map(|f| f.vertices.iter())
            .fold(1.0_f64, |m, p| m.max(p.abs().max_element()));
        let words = (width as usize * height as usize).div_ceil(64);
        let mut polys = Vec::new();
        let mut edge_on = Vec::new();
        for face in faces {
            if face.plane.depth_at(0.0, 0.0).is_none() {
                edge_on.push(face.id);
                continue;
            }
            let mut points = face.projected();
            // Newell's z is twice the projection's signed area.
            if face.plane.normal.z < 0.0 {
                points.reverse();
            }
            let mut covered = vec![0_u64; words];
            for [x, y] in covered_pixels(&points, width as usize, height as usize) {
                let bit = y * width as usize + x;
                covered[bit / 64] |= 1 << (bit % 64);
            }
            let (min, max) = points.iter().fold(
                (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
                |(lo, hi), p| (lo.min(*p), hi.max(*p)),
            );
            polys.push(Poly {
                id: face.id,
                points,
                plane: face.plane,
                min,
                max,
                covered,
            });
        }
        let outlines = faces.iter().map(|f| (f.id, f.projected())).collect();
        Self {
            fixed: Rc::new(Fixed {
                width,
                height,
                polys,
                edge_on,
                eps: 1e-9 * scale,
                rule,
                outlines,
            }),
            next: Next::Start,
            stack: Vec::new(),
            current: None,
            outcome: None,
            counts: [0; 5],
            subdivisions: 0,
        }
    }

    fn poly(&self, index: u16) -> &Poly {
        &self.fixed.polys[usize::from(index)]
    }

    fn name(&self, index: u16) -> String {
        face_name(self.poly(index).id)
    }

    /// Cells decided so far, per case (1, 2, 3, 4, pixel).
    pub fn case_counts(&self) -> [usize; 5] {
        self.counts
    }

    /// Cells subdivided so far.
    pub fn subdivisions(&self) -> usize {
        self.subdivisions
    }

    /// The surrounding polygon that is nearer than every other meeting polygon at the four corners,
    /// or, when none is, the first surrounding polygon with a rival and the corner where the rival's
    /// plane is at least as near.
    fn nearest_surrounding(&self, current: &Current) -> Result<u16, Option<(u16, u16, usize)>> {
        let corners = current.cell.corners();
        let meeting: Vec<u16> = current
            .relations
            .iter()
            .filter(|(_, r)| *r != Relation::Outside)
            .map(|(p, _)| *p)
            .collect();
        let mut blocked = None;
        for &(candidate, relation) in &current.relations {
            if relation != Relation::Surrounding {
                continue;
            }
            let own = corners.map(|c| self.poly(candidate).depth(c));
            let rival = meeting.iter().find_map(|&other| {
                (other != candidate)
                    .then(|| {
                        (0..4)
                            .find(|&k| self.poly(other).depth(corners[k]) <= own[k])
                            .map(|k| (other, k))
                    })
                    .flatten()
            });
            match rival {
                None => return Ok(candidate),
                Some((other, corner)) => {
                    blocked.get_or_insert((candidate, other, corner));
                }
            }
        }
        Err(blocked)
    }

    fn decide(&mut self, current: &Current, out: &mut Vec<Decision>) -> (u16, Milestone) {
        let cell = current.cell;
        let meeting: Vec<(u16, Relation)> = current
            .relations
            .iter()
            .copied()
            .filter(|(_, r)| *r != Relation::Outside)
            .collect();
        let width = self.fixed.width;
        let (case, winner, fill) = if meeting.is_empty() {
            (Case::NoPolygon, None, Fill::Background)
        } else if let [(only, relation)] = meeting[..] {
            if relation == Relation::Surrounding {
                (
                    Case::Surrounded,
                    Some(only),
                    Fill::Polygon(self.poly(only).id),
                )
            } else {
                let poly = self.poly(only);
                let pixels: Vec<[u32; 2]> = (cell.y0..cell.y1)
                    .flat_map(|y| (cell.x0..cell.x1).map(move |x| [x, y]))
                    .filter(|&[x, y]| poly.covers(width, x, y))
                    .collect();
                (
                    Case::OnePolygon,
                    Some(only),
                    Fill::Pixels {
                        id: poly.id,
                        pixels,
                    },
                )
            }
        } else {
            match self.nearest_surrounding(current) {
                Ok(winner) => (
                    Case::NearestSurrounding,
                    Some(winner),
                    Fill::Polygon(self.poly(winner).id),
                ),
                Err(blocked) if cell.area() > 1 => {
                    return self.subdivide(current, &meeting, blocked);
                }
                Err(_) => {
                    let (x, y) = (cell.x0, cell.y0);
                    let at = DVec2::new(f64::from(x), f64::from(y));
                    let mut best: Option<(f64, u16)> = None;
                    for &(p, _) in &meeting {
                        let poly = self.poly(p);
                        if poly.covers(width, x, y) {
                            let z = poly.depth(at);
                            if best.is_none_or(|(bz, _)| z < bz) {
                                best = Some((z, p));
                            }
                        }
                    }
                    let winner = best.map(|(_, p)| p);
                    let fill = winner.map_or(Fill::Background, |p| Fill::Polygon(self.poly(p).id));
                    (Case::Pixel, winner, fill)
                }
            }
        };
        let pixels = match &fill {
            Fill::Background => 0,
            Fill::Polygon(_) => cell.area(),
            Fill::Pixels { pixels, .. } => pixels.len(),
        };
        self.counts[case.index()] += 1;
        out.push(Decision { cell, case, fill });
        self.outcome = Some(Outcome::Decided {
            case,
            winner,
            pixels,
        });
        (case_line(case), Milestone::Write)
    }

    fn subdivide(
        &mut self,
        current: &Current,
        meeting: &[(u16, Relation)],
        blocked: Option<(u16, u16, usize)>,
    ) -> (u16, Milestone) {
        let cell = current.cell;
        let centre = [cell.x0 + cell.width() / 2, cell.y0 + cell.height() / 2];
        let mut vertex = None;
        if self.fixed.rule == SplitRule::Vertices {
            // The first vertex, of a polygon that meets the cell without surrounding it, that lies in
            // the cell's pixels and splits every side of two pixels or more: the pixels left of it
            // (x < vx) and those right of it.
            let splits = |v: f64, lo: u32, hi: u32| {
                let (lo, hi) = (f64::from(lo), f64::from(hi));
                if hi - lo < 2.0 {
                    v >= lo - 0.5 && v < hi - 0.5
                } else {
                    v.ceil() > lo && v.ceil() < hi
                }
            };
            vertex = meeting
                .iter()
                .filter(|(_, r)| *r != Relation::Surrounding)
                .find_map(|&(p, _)| {
                    self.poly(p)
                        .points
                        .iter()
                        .find(|v| splits(v.x, cell.x0, cell.x1) && splits(v.y, cell.y0, cell.y1))
                        .map(|v| (p, *v))
                });
        }
        let at = match vertex {
            Some((_, v)) => [
                if cell.width() >= 2 {
                    v.x.ceil() as u32
                } else {
                    cell.x1
                },
                if cell.height() >= 2 {
                    v.y.ceil() as u32
                } else {
                    cell.y1
                },
            ],
            None => [
                if cell.width() >= 2 {
                    centre[0]
                } else {
                    cell.x1
                },
                if cell.height() >= 2 {
                    centre[1]
                } else {
                    cell.y1
                },
            ],
        };
        let xs: Vec<(u32, u32)> = if at[0] < cell.x1 {
            vec![(cell.x0, at[0]), (at[0], cell.x1)]
        } else {
            vec![(cell.x0, cell.x1)]
        };
        let ys: Vec<(u32, u32)> = if at[1] < cell.y1 {
            vec![(cell.y0, at[1]), (at[1], cell.y1)]
        } else {
            vec![(cell.y0, cell.y1)]
        };
        let polys: Rc<[u16]> = meeting.iter().map(|(p, _)| *p).collect();
        let mut children = Vec::new();
        for &(y0, y1) in &ys {
            for &(x0, x1) in &xs {
                children.push(Pending {
                    cell: Cell { x0, y0, x1, y1 },
                    depth: current.depth + 1,
                    polys: Rc::clone(&polys),
                });
            }
        }
        let count = children.len();
        // Lower left first: push in reverse.
        self.stack.extend(children.into_iter().rev());
        self.subdivisions += 1;
        self.outcome = Some(Outcome::Subdivided {
            vertex,
            at,
            children: count,
            blocked,
        });
        (LINE_SUBDIVIDE, Milestone::Line)
    }

    fn decided(&self) -> usize {
        self.counts.iter().sum()
    }
}

impl Stepper for WarnockStepper {
    type Item = Decision;

    fn step(&mut self, out: &mut Vec<Decision>) -> Option<StepEvent> {
        let (line, milestone) = match self.next {
            Next::Done => return None,
            Next::Start => {
                let polys: Rc<[u16]> = (0..self.fixed.polys.len() as u16).collect();
                self.stack.push(Pending {
                    cell: Cell {
                        x0: 0,
                        y0: 0,
                        x1: self.fixed.width,
                        y1: self.fixed.height,
                    },
                    depth: 0,
                    polys,
                });
                self.next = Next::Classify;
                (LINE_START, Milestone::Phase)
            }
            Next::Classify => {
                let Some(pending) = self.stack.pop() else {
                    self.next = Next::Done;
                    return None;
                };
                let eps = self.fixed.eps;
                let relations = pending
                    .polys
                    .iter()
                    .map(|&p| (p, self.poly(p).relation(pending.cell, eps)))
                    .collect();
                self.current = Some(Current {
                    cell: pending.cell,
                    depth: pending.depth,
                    relations,
                });
                self.outcome = None;
                self.next = Next::Decide;
                (LINE_CLASSIFY, Milestone::Line)
            }
            Next::Decide => {
                let current = self.current.clone()?;
                let result = self.decide(&current, out);
                self.next = if self.stack.is_empty() {
                    Next::Done
                } else {
                    Next::Classify
                };
                result
            }
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let mut info = StepInfo::new(self.narration());
        if let Some(current) = &self.current {
            let meeting = current
                .relations
                .iter()
                .filter(|(_, r)| *r != Relation::Outside)
                .count();
            info = info
                .var("cell", current.cell.text())
                .var(
                    "size",
                    format!("{} x {}", current.cell.width(), current.cell.height()),
                )
                .var("depth", i64::from(current.depth))
                .var("polygons meeting", meeting as i64);
        }
        let case = match &self.outcome {
            Some(Outcome::Decided { case, .. }) => case.label().to_owned(),
            Some(Outcome::Subdivided { .. }) => "subdivide".to_owned(),
            None => "?".to_owned(),
        };
        info.var("case", case)
            .var("cells waiting", self.stack.len() as i64)
            .var("cells decided", self.decided() as i64)
    }

    fn tables(&self) -> Vec<Table> {
        let mut tables = Vec::new();
        if let Some(current) = &self.current {
            tables.push(self.cell_table(current));
        }
        tables.push(self.stack_table());
        tables.push(Table {
            title: "Cells decided per case".to_owned(),
            columns: vec!["case", "rule", "cells"],
            rows: Case::ALL
                .iter()
                .map(|case| {
                    vec![
                        case.label().to_owned(),
                        match case {
                            Case::NoPolygon => "no polygon: background",
                            Case::OnePolygon => "one intersecting or contained polygon",
                            Case::Surrounded => "one surrounding polygon",
                            Case::NearestSurrounding => "surrounding polygon nearest at corners",
                            Case::Pixel => "single pixel by depth",
                        }
                        .to_owned(),
                        self.counts[case.index()].to_string(),
                    ]
                })
                .chain(std::iter::once(vec![
                    String::new(),
                    "subdivided".to_owned(),
                    self.subdivisions.to_string(),
                ]))
                .collect(),
            highlight: match &self.outcome {
                Some(Outcome::Decided { case, .. }) => Some(case.index()),
                Some(Outcome::Subdivided { .. }) => Some(Case::ALL.len()),
                None => None,
            },
        });
        tables
    }

    fn state_bytes(&self) -> usize {
        size_of::<Self>()
            + self.stack.capacity() * size_of::<Pending>()
            + self
                .current
                .as_ref()
                .map_or(0, |c| c.relations.capacity() * size_of::<(u16, Relation)>())
    }

    fn scene(&self, items: &[Decision]) -> Scene {
        self.picture(items)
    }
}

/// The ids written by the decisions so far.
fn id_buffer(width: u32, height: u32, items: &[Decision]) -> IdBuffer {
    let mut buffer = IdBuffer::new(width as usize, height as usize);
    for item in items {
        let cell = item.cell;
        match &item.fill {
            Fill::Background => {}
            Fill::Polygon(id) => {
                for y in cell.y0..cell.y1 {
                    for x in cell.x0..cell.x1 {
                        buffer.set(x as usize, y as usize, *id as i32);
                    }
                }
            }
            Fill::Pixels { id, pixels } => {
                for [x, y] in pixels {
                    buffer.set(*x as usize, *y as usize, *id as i32);
                }
            }
        }
    }
    buffer
}

impl WarnockStepper {
    fn narration(&self) -> String {
        let Some(current) = &self.current else {
            return if self.next == Next::Start {
                let left_out = if self.fixed.edge_on.is_empty() {
                    String::new()
                } else {
                    let names: Vec<String> =
                        self.fixed.edge_on.iter().map(|id| face_name(*id)).collect();
                    format!(" ({} seen edge-on, covering no pixel)", names.join(", "))
                };
                format!(
                    "Ready: a {} x {} image and {} polygons{left_out}.",
                    self.fixed.width,
                    self.fixed.height,
                    self.fixed.polys.len()
                )
            } else {
                format!(
                    "The whole image [0, {}) x [0, {}) is the first cell.",
                    self.fixed.width, self.fixed.height
                )
            };
        };
        let cell = current.cell;
        match &self.outcome {
            None => self.classified_text(current),
            Some(Outcome::Decided {
                case,
                winner,
                pixels,
            }) => self.decided_text(current, *case, *winner, *pixels),
            Some(Outcome::Subdivided {
                vertex,
                at,
                children,
                blocked,
            }) => self.subdivided_text(cell, *vertex, *at, *children, *blocked),
        }
    }

    fn classified_text(&self, current: &Current) -> String {
        let cell = current.cell;
        let corners = cell.corners();
        let groups: Vec<String> = [
            Relation::Surrounding,
            Relation::Intersecting,
            Relation::Contained,
            Relation::Outside,
        ]
        .iter()
        .filter_map(|relation| {
            let names: Vec<String> = current
                .relations
                .iter()
                .filter(|(_, r)| r == relation)
                .map(|(p, _)| self.name(*p))
                .collect();
            (!names.is_empty()).then(|| format!("{} {}", relation.name(), names.join(", ")))
        })
        .collect();
        format!(
            "Cell {} (samples ({}, {}) to ({}, {})): {}.",
            cell.text(),
            num(corners[0].x),
            num(corners[0].y),
            num(corners[3].x),
            num(corners[3].y),
            if groups.is_empty() {
                "no polygon left to test".to_owned()
            } else {
                groups.join("; ")
            }
        )
    }

    fn subdivided_text(
        &self,
        cell: Cell,
        vertex: Option<(u16, DVec2)>,
        at: [u32; 2],
        children: usize,
        blocked: Option<(u16, u16, usize)>,
    ) -> String {
        let why = match blocked {
            Some((surrounding, rival, corner)) => {
                let c = cell.corners()[corner];
                format!(
                    "{} surrounds the cell, but at corner ({}, {}) {}'s plane has z = {} against its {}",
                    self.name(surrounding),
                    num(c.x),
                    num(c.y),
                    self.name(rival),
                    num(self.poly(rival).depth(c)),
                    num(self.poly(surrounding).depth(c))
                )
            }
            None => "several polygons meet the cell and none surrounds it".to_owned(),
        };
        let how = match vertex {
            Some((p, v)) => format!(
                "around vertex ({}, {}) of {}",
                num(v.x),
                num(v.y),
                self.name(p)
            ),
            None if self.fixed.rule == SplitRule::Vertices => {
                "at the centre (no vertex inside)".to_owned()
            }
            None => "at the centre".to_owned(),
        };
        let lines = match (at[0] < cell.x1, at[1] < cell.y1) {
            (true, true) => format!("x = {}, y = {}", at[0], at[1]),
            (true, false) => format!("x = {}", at[0]),
            _ => format!("y = {}", at[1]),
        };
        format!("No case applies: {why}. Subdivide {how} along {lines} into {children} cells.")
    }

    fn decided_text(
        &self,
        current: &Current,
        case: Case,
        winner: Option<u16>,
        pixels: usize,
    ) -> String {
        let winner_name = winner.map(|p| self.name(p)).unwrap_or_default();
        match case {
            Case::NoPolygon => {
                "Case 1: no polygon meets the cell, so it shows the background.".to_owned()
            }
            Case::OnePolygon => format!(
                "Case 2: only {winner_name} meets the cell: background, then {winner_name}'s {pixels} pixels in it."
            ),
            Case::Surrounded => format!(
                "Case 3: only {winner_name} meets the cell and surrounds it: all {pixels} pixels show {winner_name}."
            ),
            Case::NearestSurrounding => {
                let corners = current.cell.corners();
                let own: Vec<String> = winner
                    .map(|p| {
                        corners
                            .iter()
                            .map(|c| num(self.poly(p).depth(*c)))
                            .collect()
                    })
                    .unwrap_or_default();
                format!(
                    "Case 4: {winner_name} surrounds the cell and its z at the four corners ({}) is below every other polygon's there: all {pixels} pixels show {winner_name}.",
                    own.join(", ")
                )
            }
            Case::Pixel => {
                let cell = current.cell;
                let at = DVec2::new(f64::from(cell.x0), f64::from(cell.y0));
                let covering: Vec<String> = current
                    .relations
                    .iter()
                    .filter(|(p, r)| {
                        *r != Relation::Outside
                            && self.poly(*p).covers(self.fixed.width, cell.x0, cell.y0)
                    })
                    .map(|(p, _)| format!("{} z = {}", self.name(*p), num(self.poly(*p).depth(at))))
                    .collect();
                if let Some(p) = winner {
                    format!(
                        "Pixel ({}, {}) cannot be divided: by depth ({}), {} is nearest.",
                        cell.x0,
                        cell.y0,
                        covering.join(", "),
                        self.name(p)
                    )
                } else {
                    format!(
                        "Pixel ({}, {}) cannot be divided, and no polygon covers it: background.",
                        cell.x0, cell.y0
                    )
                }
            }
        }
    }

    fn cell_table(&self, current: &Current) -> Table {
        let corners = current.cell.corners();
        let winner = match &self.outcome {
            Some(Outcome::Decided { winner, .. }) => *winner,
            _ => None,
        };
        let rows: Vec<Vec<String>> = current
            .relations
            .iter()
            .take(MAX_ROWS)
            .map(|&(p, relation)| {
                let mut row = vec![self.name(p), relation.name().to_owned()];
                for c in corners {
                    row.push(if relation == Relation::Outside {
                        String::new()
                    } else {
                        num(self.poly(p).depth(c))
                    });
                }
                row
            })
            .collect();
        Table {
            title: format!(
                "Cell {}: polygons and plane z at the corners",
                current.cell.text()
            ),
            columns: vec![
                "polygon",
                "relation",
                "z lower left",
                "z lower right",
                "z upper left",
                "z upper right",
            ],
            rows: cap_rows(rows, current.relations.len()),
            highlight: winner
                .and_then(|w| current.relations.iter().position(|(p, _)| *p == w))
                .filter(|h| *h < MAX_ROWS),
        }
    }

    fn stack_table(&self) -> Table {
        let rows: Vec<Vec<String>> = self
            .stack
            .iter()
            .rev()
            .take(MAX_ROWS)
            .map(|pending| {
                vec![
                    pending.cell.text(),
                    format!("{} x {}", pending.cell.width(), pending.cell.height()),
                    pending.polys.len().to_string(),
                ]
            })
            .collect();
        Table {
            title: "Cells waiting (next first)".to_owned(),
            columns: vec!["cell", "size", "polygons to test"],
            rows: cap_rows(rows, self.stack.len()),
            highlight: None,
        }
    }

    fn picture(&self, items: &[Decision]) -> Scene {
        let fixed = &self.fixed;
        let (w, h) = (f64::from(fixed.width), f64::from(fixed.height));
        let image = WorldRect::from_corners(DVec2::splat(-0.5), DVec2::new(w - 0.5, h - 0.5));
        let mut scene = Scene::new(image.expand(1.0));
        let buffer = id_buffer(fixed.width, fixed.height, items);
        scene.push(Shape::Image(id_image(&buffer, DVec2::ZERO)));
        scene.push(Shape::Grid {
            min: [0, 0],
            max: [i64::from(fixed.width) - 1, i64::from(fixed.height) - 1],
        });
        // Outlines of the projections, clipped by the renderer to the view.
        for (id, points) in &fixed.outlines {
            draw_outline(&mut scene, points, face_role(*id), false);
        }
        // Decided cells with their case labels (small ones unlabelled when there are many).
        let many = items.len() > 600;
        for item in items {
            let cell = item.cell;
            if many && cell.area() == 1 {
                continue;
            }
            outline(&mut scene, cell.world(), Role::Guide, false);
            if !many || cell.width() >= 2 && cell.height() >= 2 {
                let r = cell.world();
                scene.text(
                    (r.min + r.max) * 0.5,
                    item.case.label(),
                    Anchor::Center,
                    Role::Label,
                );
            }
        }
        for pending in &self.stack {
            outline(&mut scene, pending.cell.world(), Role::Guide, true);
        }
        if let Some(current) = &self.current {
            outline(&mut scene, current.cell.world(), Role::Current, false);
            if self.outcome.is_none() {
                for c in current.cell.corners() {
                    scene.point(c, "", Role::Midpoint);
                }
            }
            if let Some(Outcome::Subdivided {
                vertex: Some((p, v)),
                ..
            }) = &self.outcome
            {
                scene.point(*v, format!("vertex of {}", self.name(*p)), Role::Chosen);
            }
        }
        for (id, points) in &fixed.outlines {
            if let Some(centroid) = (!points.is_empty())
                .then(|| points.iter().copied().sum::<DVec2>() / points.len() as f64)
                && image.expand(0.0).min.x <= centroid.x
                && centroid.x <= image.max.x
                && image.min.y <= centroid.y
                && centroid.y <= image.max.y
            {
                scene.text(centroid, face_name(*id), Anchor::Center, face_role(*id));
            }
        }
        scene
    }
}

/// Draws a rectangle's outline.
fn outline(scene: &mut Scene, rect: WorldRect, role: Role, dashed: bool) {
    let corners = [
        rect.min,
        DVec2::new(rect.max.x, rect.min.y),
        rect.max,
        DVec2::new(rect.min.x, rect.max.y),
    ];
    draw_outline(scene, &corners, role, dashed);
}

/// Tables longer than this show their first rows and a count of the rest.
const MAX_ROWS: usize = 64;

fn cap_rows(mut rows: Vec<Vec<String>>, total: usize) -> Vec<Vec<String>> {
    if total > rows.len() {
        let columns = rows.first().map_or(1, Vec::len);
        let mut last = vec![format!("... {} more", total - rows.len())];
        last.resize(columns, String::new());
        rows.push(last);
    }
    rows
}

/// Inputs that show the algorithm well, named for the app.
pub mod presets {
    use super::{SplitRule, WarnockInput};
    use crate::hidden::PolygonSpec;

    fn polygon(vertices: &[[f64; 3]]) -> PolygonSpec {
        PolygonSpec {
            vertices: vertices.to_vec(),
        }
    }

    /// A scene like the script's Fig. 7.14: a large rectangle behind, a triangle in front of it
    /// and a small quad beside, on a 16 x 16 image.
    pub fn simple() -> WarnockInput {
        WarnockInput {
            width: 16,
            height: 16,
            polygons: vec![
                polygon(&[
                    [1.5, 1.5, 10.0],
                    [12.5, 1.5, 10.0],
                    [12.5, 10.5, 10.0],
                    [1.5, 10.5, 10.0],
                ]),
                polygon(&[[6.5, 4.5, 5.0], [15.5, 7.5, 5.0], [9.5, 14.5, 5.0]]),
                polygon(&[
                    [2.5, 12.5, 8.0],
                    [4.5, 12.5, 8.0],
                    [4.5, 14.5, 8.0],
                    [2.5, 14.5, 8.0],
                ]),
            ],
            viewer: None,
            split: SplitRule::Quadrants,
        }
    }

    /// The same scene, subdivided around polygon vertices (Fig. 7.15).
    pub fn simple_around_vertices() -> WarnockInput {
        WarnockInput {
            split: SplitRule::Vertices,
            ..simple()
        }
    }

    /// Case 4 at work and failing (Fig. 7.13): a near square surrounds the image, a polygon lies
    /// behind it everywhere, but its tilted plane comes nearer than the square's outside the polygon,
    /// so the corner test fails in the cells there and they are subdivided.
    pub fn corner_test() -> WarnockInput {
        WarnockInput {
            width: 16,
            height: 16,
            polygons: vec![
                polygon(&[
                    [-1.0, -1.0, 5.0],
                    [17.0, -1.0, 5.0],
                    [17.0, 17.0, 5.0],
                    [-1.0, 17.0, 5.0],
                ]),
                // z = 6.4 - 0.8 (x - 1.5): behind the square (z > 5) for x < 3.25 only, and the
                // polygon spans x in [1.5, 3].
                polygon(&[
                    [1.5, 2.5, 6.4],
                    [3.0, 2.5, 5.2],
                    [3.0, 12.5, 5.2],
                    [1.5, 12.5, 6.4],
                ]),
            ],
            viewer: None,
            split: SplitRule::Quadrants,
        }
    }

    /// Every preset with a name for the app.
    pub fn all() -> Vec<(&'static str, WarnockInput)> {
        vec![
            ("simple scene (Fig. 7.14)", simple()),
            ("around vertices (Fig. 7.15)", simple_around_vertices()),
            ("corner test fails (Fig. 7.13 b)", corner_test()),
        ]
    }
}

impl AlgorithmSpec for Warnock {
    type Input = WarnockInput;
    type Stepper = WarnockStepper;

    const META: Meta = Meta {
        id: "hidden.warnock",
        title: "Warnock's area subdivision",
        section: "7.2.4",
        chapter: crate::chapters::HIDDEN,
    };

    fn presets() -> Vec<(&'static str, WarnockInput)> {
        presets::all()
    }

    fn example_input() -> WarnockInput {
        presets::simple()
    }

    fn listing(_input: &WarnockInput) -> Listing {
        LISTING
    }

    fn stepper(input: &WarnockInput) -> Result<WarnockStepper, InputError> {
        let scene = input.scene();
        let faces = scene.faces()?;
        scene.viewer()?;
        Ok(WarnockStepper::new(
            &faces,
            input.width,
            input.height,
            input.split,
        ))
    }

    /// `null` until every pixel is decided, then `{"ids": ...}`.
    fn output(input: &WarnockInput, items: &[Decision]) -> Value {
        let decided: usize = items.iter().map(|d| d.cell.area()).sum();
        if decided < input.width as usize * input.height as usize {
            return Value::Null;
        }
        json!({ "ids": id_buffer(input.width, input.height, items).to_json() })
    }
}
