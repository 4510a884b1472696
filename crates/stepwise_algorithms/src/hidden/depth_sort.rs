//! Depth sort after Newell, Newell and Sancha (script 7.2.2).
//!
//! The polygons are sorted by their largest z, farthest first (in the left-handed camera system a
//! larger z is farther away). The first polygon P of the list may be drawn when it hides no other
//! polygon Q. For every Q, six tests of growing cost look for a reason why P cannot hide Q:
//!
//! 1. P lies entirely beyond Q in depth (`P.zmin >= Q.zmax`);
//! 2. the x extents do not overlap; 3. the y extents do not overlap;
//! 4. P lies entirely on the far side of Q's plane (the side away from the viewer);
//! 5. Q lies entirely on the viewer's side of P's plane;
//! 6. the projections onto the image plane do not overlap (a separating-axis test of the two
//!    convex outlines).
//!
//! When all six fail, P may hide Q, so the roles are swapped for tests 4 and 5: 4' Q lies entirely
//! on the far side of P's plane, 5' P lies entirely on the viewer's side of Q's plane. If one holds,
//! Q must be drawn before P: Q is marked and moved to the front, where it becomes the new P. If Q
//! was marked already, the polygons at the front of the list overlap cyclically; if neither holds,
//! P and Q cut each other's planes. In both cases a polygon is split by the plane of another (P by
//! Q's plane when P crosses it; else Q by P's plane; else, in a cycle, the first polygon of the
//! cycle that crosses the plane of another), the pieces replace it in the list, the marks are
//! cleared, and the tests start again. Each piece is cut from the original by Sutherland-Hodgman
//! against a plane, keeps the original's plane and id, and gets a piece number.
//!
//! Why this ends: a piece never crosses the plane that cut it again, so every split removes a
//! crossing of a polygon's plane, and between splits each polygon is moved at most once. A cycle
//! among the marked polygons always contains a polygon crossing another's plane (without one, a BSP
//! tree of them would give an order, so there would be no cycle); the tolerance could hide it, and
//! then P is drawn as it is: the depths involved agree to within the tolerance.
//!
//! Values within a tolerance of zero count as on the plane (a vertex on Q's plane is on both of its
//! sides), extents that only touch do not overlap, and outlines that only touch are apart.
//!
//! The image is the orthographic projection onto the xy plane, seen from far along -z; a `viewer`
//! in the input is not used (only the BSP traversal takes one).
//!
//! The script's worked example of tests 4 and 5 (Fig. 7.9, the preset `script example`) puts its
//! observer far out on +z instead, so the script's conclusion is the mirror of this run's: there Q1
//! lies on the side of P's plane away from the observer and Q2 on the observer's side; here Q1 is
//! on the viewer's side and Q2 on the far side.

use std::rc::Rc;

use serde_json::{Value, json};
use stepwise_core::{
    AlgorithmSpec, DEFAULT_MAX_STEPS, DVec2, DVec3, InputError, Listing, Meta, Milestone, Orbit,
    Role, Scene, Shape3, StepEvent, StepInfo, Stepper, Table, WorldRect,
};

use super::{Face, IdBuffer, Plane, SceneInput, Viewer, face_name, face_role, paint};
use crate::clip::{num, point3_text};

/// The registry entry.
pub struct DepthSort;

/// The most pieces the polygons may be split into before the input is refused.
pub const MAX_PIECES: usize = 2000;

const LISTING: Listing = Listing::new(&[
    "sort the polygons by zmax, farthest (largest zmax) first;  nothing is marked",
    "P = the first polygon of the list;  test it against every other polygon Q:",
    "  1: P.zmin >= Q.zmax (P lies entirely beyond Q)?  then P cannot hide Q",
    "  2: the x extents of P and Q do not overlap?  then P cannot hide Q",
    "  3: the y extents do not overlap?  then P cannot hide Q",
    "  4: P entirely on the far side of Q's plane (away from the viewer)?  then P cannot hide Q",
    "  5: Q entirely on the viewer's side of P's plane?  then P cannot hide Q",
    "  6: the projections onto the xy plane do not overlap?  then P cannot hide Q",
    "  all failed, P may hide Q:  4': Q entirely on the far side of P's plane?",
    "    5': P entirely on the viewer's side of Q's plane?",
    "    4' or 5' holds and Q is not marked:  mark Q, move it to the front (it becomes P)",
    "    else (Q marked: a cycle; or they cut each other's planes):  split by a plane, restart",
    "  P hides no Q:  draw P over the frame buffer, remove it from the list",
    "the list is empty: every polygon is drawn, back to front",
]);

/// A polygon of the list: a whole input polygon or a piece cut from one.
#[derive(Debug, Clone, PartialEq)]
pub struct Piece {
    /// The input polygon it belongs to (its id in the output).
    pub id: usize,
    /// 0 for the whole polygon; pieces of polygon `id` are numbered 1, 2, ... as they are cut.
    pub number: usize,
    /// The vertices, a convex planar polygon.
    pub vertices: Vec<DVec3>,
    /// The original polygon's plane.
    pub plane: Plane,
    lo: DVec3,
    hi: DVec3,
}

impl Piece {
    fn new(id: usize, number: usize, vertices: Vec<DVec3>, plane: Plane) -> Self {
        let lo = vertices
            .iter()
            .fold(DVec3::splat(f64::INFINITY), |m, p| m.min(*p));
        let hi = vertices
            .iter()
            .fold(DVec3::splat(f64::NEG_INFINITY), |m, p| m.max(*p));
        Self {
            id,
            number,
            vertices,
            plane,
            lo,
            hi,
        }
    }

    /// `P2` for a whole polygon, `P2.1` for its first piece.
    pub fn name(&self) -> String {
        if self.number == 0 {
            face_name(self.id)
        } else {
            format!("{}.{}", face_name(self.id), self.number)
        }
    }

    /// The smallest coordinates of the vertices.
    pub fn min(&self) -> DVec3 {
        self.lo
    }

    /// The largest coordinates of the vertices.
    pub fn max(&self) -> DVec3 {
        self.hi
    }

    /// The projection onto the image plane.
    pub fn projected(&self) -> Vec<DVec2> {
        self.vertices.iter().map(|p| p.truncate()).collect()
    }

    fn centroid(&self) -> DVec3 {
        self.vertices.iter().copied().sum::<DVec3>() / self.vertices.len().max(1) as f64
    }
}

/// What depth sort writes.
#[derive(Debug, Clone, PartialEq)]
pub enum DepthSortItem {
    /// A polygon or piece drawn over the frame buffer, in drawing order.
    Drawn(Rc<Piece>),
    /// The list is empty.
    Finished,
}

/// The tests, in the order they run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TestKind {
    /// 1: P lies entirely beyond Q in depth.
    Depth,
    /// 2: the x extents do not overlap.
    XExtent,
    /// 3: the y extents do not overlap.
    YExtent,
    /// 4: P entirely on the far side of Q's plane.
    PBehindQ,
    /// 5: Q entirely on the viewer's side of P's plane.
    QBeforeP,
    /// 6: the projections do not overlap.
    Projections,
    /// 4': Q entirely on the far side of P's plane.
    QBehindP,
    /// 5': P entirely on the viewer's side of Q's plane.
    PBeforeQ,
}

impl TestKind {
    const ALL: [Self; 8] = [
        Self::Depth,
        Self::XExtent,
        Self::YExtent,
        Self::PBehindQ,
        Self::QBeforeP,
        Self::Projections,
        Self::QBehindP,
        Self::PBeforeQ,
    ];

    /// The test's number as the script counts: `1` to `6`, `4'`, `5'`.
    pub fn label(self) -> &'static str {
        match self {
            Self::Depth => "1",
            Self::XExtent => "2",
            Self::YExtent => "3",
            Self::PBehindQ => "4",
            Self::QBeforeP => "5",
            Self::Projections => "6",
            Self::QBehindP => "4'",
            Self::PBeforeQ => "5'",
        }
    }

    fn question(self) -> &'static str {
        match self {
            Self::Depth => "P.zmin >= Q.zmax",
            Self::XExtent => "x extents apart",
            Self::YExtent => "y extents apart",
            Self::PBehindQ => "P beyond Q's plane",
            Self::QBeforeP => "Q on the viewer's side of P's plane",
            Self::Projections => "projections apart",
            Self::QBehindP => "Q beyond P's plane",
            Self::PBeforeQ => "P on the viewer's side of Q's plane",
        }
    }

    fn line(self) -> u16 {
        match self {
            Self::Depth => 2,
            Self::XExtent => 3,
            Self::YExtent => 4,
            Self::PBehindQ => 5,
            Self::QBeforeP => 6,
            Self::Projections => 7,
            Self::QBehindP => 8,
            Self::PBeforeQ => 9,
        }
    }
}

/// One entry of the list.
#[derive(Debug, Clone)]
struct Entry {
    piece: Rc<Piece>,
    marked: bool,
}

/// What a plane test evaluated: the plane of one polygon at the vertices of the other.
#[derive(Debug, Clone, PartialEq)]
struct PlaneValues {
    /// Whose plane (its name and equation).
    owner: String,
    equation: String,
    /// Whose vertices.
    subject: String,
    vertices: Vec<DVec3>,
    values: Vec<f64>,
    /// The sign the viewer's side has (0 for a plane seen edge-on).
    viewer_sign: f64,
    tolerance: f64,
}

impl PlaneValues {
    fn side(&self, value: f64) -> Side {
        if value.abs() <= self.tolerance || self.viewer_sign == 0.0 {
            Side::On
        } else if (value > 0.0) == (self.viewer_sign > 0.0) {
            Side::Viewer
        } else {
            Side::Far
        }
    }

    fn all_on(&self, wanted: Side) -> bool {
        self.viewer_sign != 0.0
            && self
                .values
                .iter()
                .all(|v| matches!(self.side(*v), Side::On) || self.side(*v) == wanted)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    Viewer,
    Far,
    On,
}

impl Side {
    fn text(self) -> &'static str {
        match self {
            Self::Viewer => "viewer's side",
            Self::Far => "far side",
            Self::On => "on the plane",
        }
    }
}

/// The evidence a test looked at.
#[derive(Debug, Clone, PartialEq)]
enum Evidence {
    /// Two intervals of one axis: P's and Q's.
    Extents {
        axis: &'static str,
        p: (f64, f64),
        q: (f64, f64),
    },
    Plane(PlaneValues),
    /// Why the projections are apart, or `None` when they overlap.
    Separation {
        apart: Option<Apart>,
    },
}

/// How a cycle or a crossing was resolved.
#[derive(Debug, Clone, PartialEq)]
struct SplitRecord {
    cut: String,
    by: String,
    pieces: [String; 2],
    /// The cut line's endpoints.
    chord: Option<[DVec3; 2]>,
    reason: SplitReason,
}

/// Why a polygon was split.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum SplitReason {
    /// P and Q cross each other's planes: neither order is safe.
    Crossing,
    /// Q was marked: a cycle, and P crosses Q's plane or Q crosses P's.
    Cycle,
    /// A cycle in which neither P nor Q crosses the other's plane: another polygon of the cycle
    /// crosses the plane of another.
    ElsewhereInCycle,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Sort,
    Pick,
    Test { q: usize, test: TestKind },
    Resolve { q: usize },
    Draw,
    Finish,
    Done,
}

#[derive(Debug, Clone, PartialEq)]
enum Last {
    Nothing,
    Sorted,
    Picked,
    Tested {
        q: usize,
        test: TestKind,
        holds: bool,
        evidence: Evidence,
    },
    Moved {
        name: String,
        from: usize,
    },
    Split(SplitRecord),
    /// A cycle whose polygons cross no plane of another by more than the tolerance.
    Unresolved {
        q: String,
    },
    Drawn {
        name: String,
        count: usize,
    },
    Finished,
}

/// Everything computed once at the start and shared by all clones.
#[derive(Debug)]
struct Fixed {
    width: usize,
    height: usize,
    polygons: usize,
    /// The tolerance for lengths: 1e-9 of the scene's size.
    tolerance: f64,
    /// The scene's bounds, for the space view.
    lo: DVec3,
    hi: DVec3,
    viewer_given: bool,
}

/// The state of a depth-sort run.
#[derive(Debug, Clone)]
pub struct DepthSortStepper {
    fixed: Rc<Fixed>,
    list: Vec<Entry>,
    /// Pieces cut so far per input polygon, for numbering.
    cut: Vec<usize>,
    /// The results of the tests of P against the current Q.
    results: Vec<(TestKind, bool)>,
    /// That P and Q.
    pair: Option<[Rc<Piece>; 2]>,
    drawn: usize,
    splits: usize,
    moves: usize,
    next: Next,
    last: Last,
}

impl DepthSortStepper {
    /// A stepper at step 0 for validated faces on a `width` x `height` image.
    pub fn new(faces: Vec<Face>, width: usize, height: usize, viewer_given: bool) -> Self {
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        for p in faces.iter().flat_map(|f| &f.vertices) {
            lo = lo.min(*p);
            hi = hi.max(*p);
        }
        let size = lo.abs().max(hi.abs()).max_element();
        let size = if size.is_finite() { size } else { 0.0 };
        let count = faces.len();
        let list = faces
            .into_iter()
            .map(|face| Entry {
                // In lowest terms, so that equations and test values read like the script's.
                piece: Rc::new(Piece::new(face.id, 0, face.vertices, face.plane.reduced())),
                marked: false,
            })
            .collect();
        Self {
            fixed: Rc::new(Fixed {
                width,
                height,
                polygons: count,
                tolerance: 1e-9 * (1.0 + size),
                lo,
                hi,
                viewer_given,
            }),
            list,
            cut: vec![0; count],
            results: Vec::new(),
            pair: None,
            drawn: 0,
            splits: 0,
            moves: 0,
            next: Next::Sort,
            last: Last::Nothing,
        }
    }

    /// How many pieces exist now, drawn or not.
    pub fn pieces(&self) -> usize {
        self.drawn + self.list.len()
    }

    /// How many splits the run has made so far.
    pub fn splits(&self) -> usize {
        self.splits
    }

    /// How many polygons have been moved to the front so far.
    pub fn moves(&self) -> usize {
        self.moves
    }

    /// The names of the list's entries, front first, with their marks.
    pub fn list(&self) -> Vec<(String, bool)> {
        self.list
            .iter()
            .map(|e| (e.piece.name(), e.marked))
            .collect()
    }

    fn p(&self) -> Option<&Rc<Piece>> {
        self.list.first().map(|e| &e.piece)
    }

    fn q(&self, q: usize) -> Option<&Rc<Piece>> {
        self.list.get(q).map(|e| &e.piece)
    }

    fn plane_tolerance(&self, plane: &Plane) -> f64 {
        self.fixed.tolerance * plane.normal.length()
    }

    /// The plane of `owner` evaluated at the vertices of `subject`.
    fn plane_values(&self, owner: &Piece, subject: &Piece) -> PlaneValues {
        let plane = owner.plane;
        let tolerance = self.plane_tolerance(&plane);
        // The viewer far along -z sees the side where the plane's value has the sign of -C.
        let c = Viewer::FarAlongNegativeZ.side(&plane);
        let viewer_sign = if c.abs() <= 1e-12 * plane.normal.length() {
            0.0
        } else {
            c.signum()
        };
        PlaneValues {
            owner: owner.name(),
            equation: plane.equation(),
            subject: subject.name(),
            vertices: subject.vertices.clone(),
            values: subject.vertices.iter().map(|v| plane.value(*v)).collect(),
            viewer_sign,
            tolerance,
        }
    }

    /// Whether `piece` has vertices strictly on both sides of `plane`.
    fn crosses(&self, piece: &Piece, plane: &Plane) -> bool {
        let tolerance = self.plane_tolerance(plane);
        let values = piece.vertices.iter().map(|v| plane.value(*v));
        let (mut above, mut below) = (false, false);
        for value in values {
            above |= value > tolerance;
            below |= value < -tolerance;
        }
        above && below
    }

    fn run_test(&self, p: &Piece, q: &Piece, test: TestKind) -> (bool, Evidence) {
        let tolerance = self.fixed.tolerance;
        let extents = |axis: &'static str, index: usize| {
            let (pl, ph) = (p.lo[index], p.hi[index]);
            let (ql, qh) = (q.lo[index], q.hi[index]);
            (
                ph <= ql + tolerance || qh <= pl + tolerance,
                Evidence::Extents {
                    axis,
                    p: (pl, ph),
                    q: (ql, qh),
                },
            )
        };
        match test {
            TestKind::Depth => {
                let evidence = Evidence::Extents {
                    axis: "z",
                    p: (p.lo.z, p.hi.z),
                    q: (q.lo.z, q.hi.z),
                };
                (p.lo.z >= q.hi.z - tolerance, evidence)
            }
            TestKind::XExtent => extents("x", 0),
            TestKind::YExtent => extents("y", 1),
            TestKind::PBehindQ => {
                let values = self.plane_values(q, p);
                (values.all_on(Side::Far), Evidence::Plane(values))
            }
            TestKind::QBeforeP => {
                let values = self.plane_values(p, q);
                (values.all_on(Side::Viewer), Evidence::Plane(values))
            }
            TestKind::QBehindP => {
                let values = self.plane_values(p, q);
                (values.all_on(Side::Far), Evidence::Plane(values))
            }
            TestKind::PBeforeQ => {
                let values = self.plane_values(q, p);
                (values.all_on(Side::Viewer), Evidence::Plane(values))
            }
            TestKind::Projections => {
                let apart = separating_axis(&p.projected(), &q.projected(), tolerance);
                (apart.is_some(), Evidence::Separation { apart })
            }
        }
    }

    /// Replaces the entry at `target` by its two pieces cut by `plane`; clears the marks.
    fn split(&mut self, target: usize, by: &Piece, reason: SplitReason) -> Option<SplitRecord> {
        let piece = Rc::clone(&self.list.get(target)?.piece);
        let plane = by.plane;
        let tolerance = self.plane_tolerance(&plane);
        let Cut {
            negative,
            positive,
            chord,
        } = cut_by_plane(&piece.vertices, &plane, tolerance)?;
        // The piece on the far side first: it is the likelier to be drawn first.
        let viewer_positive = -plane.normal.z > 0.0;
        let (far, near) = if viewer_positive {
            (negative, positive)
        } else {
            (positive, negative)
        };
        let mut names = [String::new(), String::new()];
        let mut entries = Vec::with_capacity(2);
        for (slot, vertices) in [far, near].into_iter().enumerate() {
            self.cut[piece.id] += 1;
            let new = Piece::new(piece.id, self.cut[piece.id], vertices, piece.plane);
            names[slot] = new.name();
            entries.push(Entry {
                piece: Rc::new(new),
                marked: false,
            });
        }
        self.list.splice(target..=target, entries);
        for entry in &mut self.list {
            entry.marked = false;
        }
        self.splits += 1;
        Some(SplitRecord {
            cut: piece.name(),
            by: by.name(),
            pieces: names,
            chord,
            reason,
        })
    }

    /// Resolves P (the front) against Q at `q`, whose tests all failed.
    fn resolve(&mut self, q: usize) -> Last {
        let swapped = self
            .results
            .iter()
            .any(|(test, holds)| *holds && matches!(test, TestKind::QBehindP | TestKind::PBeforeQ));
        let (Some(p_piece), Some(q_entry)) = (self.p().cloned(), self.list.get(q).cloned()) else {
            return Last::Nothing;
        };
        if swapped && !q_entry.marked {
            let mut entry = self.list.remove(q);
            entry.marked = true;
            let name = entry.piece.name();
            self.list.insert(0, entry);
            self.moves += 1;
            return Last::Moved { name, from: q };
        }
        let cycle = q_entry.marked;
        let reason = if cycle {
            SplitReason::Cycle
        } else {
            SplitReason::Crossing
        };
        let q_piece = q_entry.piece;
        let split = if self.crosses(&p_piece, &q_piece.plane) {
            self.split(0, &q_piece, reason)
        } else if self.crosses(&q_piece, &p_piece.plane) {
            self.split(q, &p_piece, reason)
        } else if cycle {
            // The marked polygons in front of Q, and Q, form the cycle: split one of them that
            // crosses the plane of another, preferring a pair whose outlines overlap.
            self.cycle_split(q)
        } else {
            None
        };
        split.map_or_else(|| Last::Unresolved { q: q_piece.name() }, Last::Split)
    }

    fn cycle_split(&mut self, q: usize) -> Option<SplitRecord> {
        let members: Vec<Rc<Piece>> = self.list[..=q]
            .iter()
            .map(|e| Rc::clone(&e.piece))
            .collect();
        let tolerance = self.fixed.tolerance;
        let mut fallback = None;
        for (a, first) in members.iter().enumerate() {
            for (b, second) in members.iter().enumerate() {
                if a != b && self.crosses(first, &second.plane) {
                    let overlap =
                        separating_axis(&first.projected(), &second.projected(), tolerance)
                            .is_none();
                    if overlap {
                        return self.split(a, &Rc::clone(second), SplitReason::ElsewhereInCycle);
                    }
                    fallback.get_or_insert((a, b));
                }
            }
        }
        let (a, b) = fallback?;
        let by = Rc::clone(&members[b]);
        self.split(a, &by, SplitReason::ElsewhereInCycle)
    }

    /// Runs one test of P against the Q at `q` and chooses what comes next.
    fn test(&mut self, q: usize, test: TestKind) {
        if test == TestKind::Depth {
            self.results.clear();
        }
        let (Some(p), Some(q_piece)) = (self.p().cloned(), self.q(q).cloned()) else {
            self.next = Next::Draw;
            return;
        };
        let (holds, evidence) = self.run_test(&p, &q_piece, test);
        self.results.push((test, holds));
        self.pair = Some([p, q_piece]);
        self.next = match (test, holds) {
            (TestKind::QBehindP, true) | (TestKind::PBeforeQ, _) => Next::Resolve { q },
            (TestKind::QBehindP, false) => Next::Test {
                q,
                test: TestKind::PBeforeQ,
            },
            (_, true) => self.after_test(q),
            (_, false) => {
                // The next test in order (test 6 is followed by 4').
                let at = TestKind::ALL.iter().position(|t| *t == test).unwrap_or(0);
                Next::Test {
                    q,
                    test: TestKind::ALL
                        .get(at + 1)
                        .copied()
                        .unwrap_or(TestKind::PBeforeQ),
                }
            }
        };
        self.last = Last::Tested {
            q,
            test,
            holds,
            evidence,
        };
    }

    fn after_test(&self, q: usize) -> Next {
        if q + 1 < self.list.len() {
            Next::Test {
                q: q + 1,
                test: TestKind::Depth,
            }
        } else {
            Next::Draw
        }
    }
}

/// The two pieces of a polygon cut by a plane.
#[derive(Debug, Clone, PartialEq)]
pub struct Cut {
    /// The piece where the plane's value is negative (or zero).
    pub negative: Vec<DVec3>,
    /// The piece where it is positive (or zero).
    pub positive: Vec<DVec3>,
    /// The cut line, from one crossing of the outline to the other (for a convex polygon).
    pub chord: Option<[DVec3; 2]>,
}

/// Cuts a convex polygon by a plane (Sutherland-Hodgman against both half-spaces at once):
/// vertices within `tolerance` of the plane go to both pieces, and each edge whose ends lie
/// strictly on opposite sides contributes its crossing to both, so that the pieces share the cut
/// exactly. `None` when the polygon does not cross the plane.
pub fn cut_by_plane(vertices: &[DVec3], plane: &Plane, tolerance: f64) -> Option<Cut> {
    let values: Vec<f64> = vertices.iter().map(|v| plane.value(*v)).collect();
    let class = |v: f64| {
        if v > tolerance {
            1
        } else if v < -tolerance {
            -1
        } else {
            0
        }
    };
    let (mut negative, mut positive, mut on) = (Vec::new(), Vec::new(), Vec::new());
    let count = vertices.len();
    for i in 0..count {
        let j = (i + 1) % count;
        let (a, b) = (vertices[i], vertices[j]);
        let (ca, cb) = (class(values[i]), class(values[j]));
        if ca >= 0 {
            positive.push(a);
        }
        if ca <= 0 {
            negative.push(a);
        }
        if ca == 0 {
            on.push(a);
        }
        if ca * cb < 0 {
            let t = values[i] / (values[i] - values[j]);
            let crossing = a + (b - a) * t;
            positive.push(crossing);
            negative.push(crossing);
            on.push(crossing);
        }
    }
    if negative.len() < 3 || positive.len() < 3 {
        return None;
    }
    let chord = (on.len() == 2).then(|| [on[0], on[1]]);
    Some(Cut {
        negative,
        positive,
        chord,
    })
}

/// Why two convex outlines do not overlap.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Apart {
    /// The line through edge `edge` of the first outline (`of_first`) or of the second has one
    /// outline on each side: a separating axis.
    Axis {
        /// Whether the edge belongs to the first outline.
        of_first: bool,
        /// Its index (from vertex `edge` to the next).
        edge: usize,
    },
    /// The first outline (`first`) or the second has no area: a polygon seen edge-on, which
    /// covers no pixel.
    NoArea {
        /// Whether it is the first outline.
        first: bool,
    },
}

/// Whether two convex outlines are apart, and why: a degenerate outline (no area) or a separating
/// axis among the edges' normals. Outlines that only touch (overlap by at most `tolerance` along
/// an axis) count as apart. `None` when they overlap.
pub fn separating_axis(a: &[DVec2], b: &[DVec2], tolerance: f64) -> Option<Apart> {
    for (first, outline) in [(true, a), (false, b)] {
        let count = outline.len();
        let twice_area: f64 = (0..count)
            .map(|i| outline[i].perp_dot(outline[(i + 1) % count]))
            .sum();
        let extent = WorldRect::around(outline.iter().copied()).map_or(0.0, |r| r.size().length());
        if twice_area.abs() <= tolerance * extent {
            return Some(Apart::NoArea { first });
        }
    }
    for (of_first, outline) in [(true, a), (false, b)] {
        let count = outline.len();
        for i in 0..count {
            let edge = outline[(i + 1) % count] - outline[i];
            if edge.length_squared() == 0.0 {
                continue;
            }
            let axis = edge.perp();
            let range = |points: &[DVec2]| {
                points
                    .iter()
                    .map(|p| axis.dot(*p))
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                        (lo.min(v), hi.max(v))
                    })
            };
            let ((alo, ahi), (blo, bhi)) = (range(a), range(b));
            let slack = tolerance * axis.length();
            if ahi <= blo + slack || bhi <= alo + slack {
                return Some(Apart::Axis { of_first, edge: i });
            }
        }
    }
    None
}

impl Stepper for DepthSortStepper {
    type Item = DepthSortItem;

    fn step(&mut self, out: &mut Vec<DepthSortItem>) -> Option<StepEvent> {
        let (line, milestone) = match self.next {
            Next::Done => return None,
            Next::Sort => {
                // Farthest first; a stable sort keeps input order among equal zmax.
                self.list
                    .sort_by(|a, b| b.piece.hi.z.total_cmp(&a.piece.hi.z));
                self.last = Last::Sorted;
                self.next = Next::Pick;
                (0, Milestone::Phase)
            }
            Next::Pick => {
                self.results.clear();
                self.pair = None;
                self.last = Last::Picked;
                self.next = if self.list.len() > 1 {
                    Next::Test {
                        q: 1,
                        test: TestKind::Depth,
                    }
                } else {
                    Next::Draw
                };
                (1, Milestone::Line)
            }
            Next::Test { q, test } => {
                self.test(q, test);
                (test.line(), Milestone::Line)
            }
            Next::Resolve { q } => {
                let last = self.resolve(q);
                let (line, milestone) = match &last {
                    Last::Moved { .. } => (10, Milestone::Line),
                    Last::Split(_) => (11, Milestone::Phase),
                    _ => (11, Milestone::Line),
                };
                self.next = if matches!(last, Last::Unresolved { .. }) {
                    Next::Draw
                } else {
                    Next::Pick
                };
                self.last = last;
                (line, milestone)
            }
            Next::Draw => {
                if self.list.is_empty() {
                    self.next = Next::Finish;
                    return Some(StepEvent::new(12, Milestone::Line));
                }
                let entry = self.list.remove(0);
                self.drawn += 1;
                self.last = Last::Drawn {
                    name: entry.piece.name(),
                    count: self.drawn,
                };
                out.push(DepthSortItem::Drawn(entry.piece));
                self.results.clear();
                self.pair = None;
                self.next = if self.list.is_empty() {
                    Next::Finish
                } else {
                    Next::Pick
                };
                (12, Milestone::Write)
            }
            Next::Finish => {
                out.push(DepthSortItem::Finished);
                self.last = Last::Finished;
                self.next = Next::Done;
                (13, Milestone::Phase)
            }
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let sorted = !matches!(self.last, Last::Nothing);
        let p = if sorted { self.p() } else { None };
        let q = match self.last {
            Last::Tested { q, .. } => self.q(q),
            _ => None,
        };
        let range = |piece: Option<&Rc<Piece>>| {
            piece.map_or_else(
                || "-".to_owned(),
                |piece| format!("{} .. {}", num(piece.lo.z), num(piece.hi.z)),
            )
        };
        let name = |piece: Option<&Rc<Piece>>| piece.map_or_else(|| "-".to_owned(), |p| p.name());
        let test = match &self.last {
            Last::Tested { test, holds, .. } => format!(
                "{} {}",
                test.label(),
                if *holds { "holds" } else { "fails" }
            ),
            _ => "-".to_owned(),
        };
        StepInfo::new(self.narration())
            .var("P", name(p))
            .var("P z", range(p))
            .var("Q", name(q))
            .var("Q z", range(q))
            .var("test", test)
            .var("list", self.list.len() as i64)
            .var("drawn", self.drawn as i64)
            .var("splits", self.splits as i64)
    }

    fn tables(&self) -> Vec<Table> {
        let mut tables = vec![self.list_table()];
        if let Some(pair) = &self.pair {
            tables.push(self.tests_table(pair));
        }
        if let Last::Tested {
            evidence: Evidence::Plane(values),
            ..
        } = &self.last
        {
            tables.push(values_table(values));
        }
        tables
    }

    fn scene(&self, items: &[DepthSortItem]) -> Scene {
        self.space_scene(items)
    }

    fn state_bytes(&self) -> usize {
        size_of::<Self>()
            + self.list.capacity() * size_of::<Entry>()
            + self.cut.capacity() * size_of::<usize>()
            + self.results.capacity() * size_of::<(TestKind, bool)>()
    }
}

impl DepthSortStepper {
    #[allow(
        clippy::too_many_lines,
        reason = "one arm per kind of step reads best as one match"
    )]
    fn narration(&self) -> String {
        let p_name = self.p().map_or_else(String::new, |p| p.name());
        match &self.last {
            Last::Nothing => {
                let note = if self.fixed.viewer_given {
                    " The viewer field is not used: the image is the orthographic view from far \
                     along -z."
                } else {
                    ""
                };
                format!(
                    "Ready: {} polygons, seen from far along -z (smaller z is nearer).{note}",
                    self.fixed.polygons
                )
            }
            Last::Sorted => {
                let order: Vec<String> = self
                    .list
                    .iter()
                    .take(12)
                    .map(|e| format!("{} ({})", e.piece.name(), num(e.piece.hi.z)))
                    .collect();
                let more = if self.list.len() > 12 { ", ..." } else { "" };
                format!(
                    "Sorted by zmax, farthest first: {}{more}.",
                    order.join(", ")
                )
            }
            Last::Picked => {
                let Some(p) = self.p() else {
                    return String::new();
                };
                let marked = if self.list.first().is_some_and(|e| e.marked) {
                    " (marked: it was moved here)"
                } else {
                    ""
                };
                if self.list.len() > 1 {
                    format!(
                        "P = {}{marked}, z from {} to {}: test it against the {} other polygons.",
                        p.name(),
                        num(p.lo.z),
                        num(p.hi.z),
                        self.list.len() - 1
                    )
                } else {
                    format!(
                        "P = {}{marked} is the last polygon: nothing to test.",
                        p.name()
                    )
                }
            }
            Last::Tested {
                q,
                test,
                holds,
                evidence,
            } => {
                let q_name = self.q(*q).map_or_else(String::new, |q| q.name());
                let what = tested_text(*test, *holds, evidence, &p_name, &q_name);
                let then = match self.next {
                    Next::Test {
                        test: TestKind::Depth,
                        q: next_q,
                    } => format!(
                        " Next Q: {}.",
                        self.q(next_q).map_or_else(String::new, |q| q.name())
                    ),
                    Next::Draw => format!(" {p_name} hides none of the others: draw it."),
                    Next::Test { test: next, .. } => format!(" Next: test {}.", next.label()),
                    Next::Resolve { .. } => {
                        let marked = self.list.get(*q).is_some_and(|e| e.marked);
                        let swapped = self.results.iter().any(|(t, h)| {
                            *h && matches!(t, TestKind::QBehindP | TestKind::PBeforeQ)
                        });
                        match (swapped, marked) {
                            (true, false) => format!(" So {q_name} must be drawn before {p_name}."),
                            (true, true) => format!(
                                " {q_name} must be drawn first, but it was moved once already: \
                                 a cycle."
                            ),
                            _ => " Neither order is safe: split.".to_owned(),
                        }
                    }
                    _ => String::new(),
                };
                format!("{what}{then}")
            }
            Last::Moved { name, .. } => format!(
                "{name} is marked and moved to the front of the list: it becomes P, and its \
                 tests start."
            ),
            Last::Split(split) => {
                let why = match split.reason {
                    SplitReason::Crossing => "Each crosses the other's plane",
                    SplitReason::Cycle => "The marked polygons overlap cyclically",
                    SplitReason::ElsewhereInCycle => {
                        "The marked polygons overlap cyclically, and neither P nor Q crosses the \
                         other's plane; in the cycle"
                    }
                };
                format!(
                    "{why}: {} is split by the plane of {} into {} (far side) and {} (viewer's \
                     side); marks are cleared and the tests start again.",
                    split.cut, split.by, split.pieces[0], split.pieces[1]
                )
            }
            Last::Unresolved { q } => format!(
                "A cycle through {q}, but no polygon of it crosses another's plane by more than \
                 the tolerance: their depths agree to within it, so draw {p_name} now."
            ),
            Last::Drawn { name, count } => {
                let next = if self.list.is_empty() {
                    " The list is empty.".to_owned()
                } else {
                    String::new()
                };
                format!("{name} is drawn over the frame buffer (polygon {count} drawn).{next}")
            }
            Last::Finished => format!(
                "Every polygon is drawn, back to front: {} pieces drawn after {} splits and {} \
                 moves.",
                self.drawn, self.splits, self.moves
            ),
        }
    }

    fn list_table(&self) -> Table {
        let current_q = match self.next {
            Next::Test { q, .. } | Next::Resolve { q } => Some(q),
            _ => None,
        };
        let last_q = match self.last {
            Last::Tested { q, .. } => Some(q),
            _ => None,
        };
        let rows = self
            .list
            .iter()
            .enumerate()
            .take(MAX_ROWS)
            .map(|(index, entry)| {
                let role = if matches!(self.last, Last::Nothing) {
                    ""
                } else if index == 0 {
                    "P"
                } else if Some(index) == last_q {
                    "Q"
                } else if last_q.is_some_and(|q| index < q) || current_q.is_some_and(|q| index < q)
                {
                    "cannot be hidden"
                } else {
                    ""
                };
                vec![
                    (index + 1).to_string(),
                    entry.piece.name(),
                    num(entry.piece.lo.z),
                    num(entry.piece.hi.z),
                    if entry.marked { "yes" } else { "" }.to_owned(),
                    role.to_owned(),
                ]
            })
            .collect();
        Table {
            title: "List (front first)".to_owned(),
            columns: vec!["#", "polygon", "zmin", "zmax", "marked", "role"],
            rows: cap_rows(rows, self.list.len()),
            highlight: last_q.filter(|q| *q < MAX_ROWS),
        }
    }

    fn tests_table(&self, [p, q]: &[Rc<Piece>; 2]) -> Table {
        let (p_name, q_name) = (p.name(), q.name());
        let rows = TestKind::ALL
            .iter()
            .map(|test| {
                let result = self
                    .results
                    .iter()
                    .find(|(t, _)| t == test)
                    .map_or("", |(_, holds)| if *holds { "holds" } else { "fails" });
                vec![
                    test.label().to_owned(),
                    test.question().to_owned(),
                    result.to_owned(),
                ]
            })
            .collect();
        let highlight = self
            .results
            .last()
            .and_then(|(last, _)| TestKind::ALL.iter().position(|t| t == last));
        Table {
            title: format!("Tests of P = {p_name} against Q = {q_name}"),
            columns: vec!["test", "question", "result"],
            rows,
            highlight,
        }
    }

    #[allow(
        clippy::too_many_lines,
        reason = "the space view's layers, one after the other"
    )]
    fn space_scene(&self, items: &[DepthSortItem]) -> Scene {
        let fixed = &self.fixed;
        let mut scene = Scene::new_space(Orbit::default());
        // The space view's camera is right-handed and looks along -z at yaw 0; with z mirrored it
        // looks along +z as our viewer does, and x stays to the right.
        let at = |p: DVec3| DVec3::new(p.x, p.y, -p.z);
        let back = fixed.hi.z + 2.0;
        let (w, h) = (fixed.width as f64, fixed.height as f64);
        // The frame buffer as a screen behind the scene: runs of equal ids, row by row.
        let pieces: Vec<(usize, Vec<DVec2>)> = items
            .iter()
            .filter_map(|item| match item {
                DepthSortItem::Drawn(piece) => Some((piece.id, piece.projected())),
                DepthSortItem::Finished => None,
            })
            .collect();
        let image = paint(&pieces, fixed.width, fixed.height);
        for y in 0..image.height {
            let mut x = 0;
            while x < image.width {
                let id = image.get(x, y);
                let start = x;
                while x < image.width && image.get(x, y) == id {
                    x += 1;
                }
                if let Ok(id) = usize::try_from(id) {
                    let (x0, x1, yf) = (start as f64 - 0.5, x as f64 - 0.5, y as f64);
                    scene.push3(Shape3::Polygon {
                        points: [
                            DVec3::new(x0, yf - 0.5, back),
                            DVec3::new(x1, yf - 0.5, back),
                            DVec3::new(x1, yf + 0.5, back),
                            DVec3::new(x0, yf + 0.5, back),
                        ]
                        .map(at)
                        .to_vec(),
                        role: face_role(id),
                    });
                }
            }
        }
        let corners = [
            DVec3::new(-0.5, -0.5, back),
            DVec3::new(w - 0.5, -0.5, back),
            DVec3::new(w - 0.5, h - 0.5, back),
            DVec3::new(-0.5, h - 0.5, back),
        ];
        for i in 0..4 {
            scene.segment3(at(corners[i]), at(corners[(i + 1) % 4]), Role::Grid, false);
        }
        scene.push3(Shape3::Text {
            at: at(DVec3::new(w / 2.0, h + 0.5, back)),
            text: "frame buffer (as seen from -z)".to_owned(),
            role: Role::Label,
        });
        // Drawn pieces stay as dashed outlines; the list's pieces are translucent faces.
        for piece in pieces_of(items) {
            outline(&mut scene, &piece.vertices, Role::Guide, true, at);
        }
        for entry in &self.list {
            let piece = &entry.piece;
            scene.push3(Shape3::Polygon {
                points: piece.vertices.iter().map(|p| at(*p)).collect(),
                role: face_role(piece.id),
            });
            scene.push3(Shape3::Text {
                at: at(piece.centroid()),
                text: piece.name(),
                role: Role::Label,
            });
        }
        let q = match self.last {
            Last::Tested { q, .. } => self.q(q),
            _ => None,
        };
        if !matches!(
            self.last,
            Last::Nothing | Last::Drawn { .. } | Last::Finished
        ) && let Some(p) = self.p()
        {
            outline(&mut scene, &p.vertices, Role::Current, false, at);
        }
        if let Some(q) = q {
            outline(&mut scene, &q.vertices, Role::Candidate, false, at);
        }
        match &self.last {
            Last::Tested { evidence, .. } => match evidence {
                Evidence::Extents { axis, p, q } => {
                    // Bars beside the image (on the screen) for x and y, beside the scene for z.
                    let (left, below) = (fixed.lo.x.min(0.0) - 1.5, fixed.lo.y.min(0.0) - 1.5);
                    for (offset, (lo, hi), role, label) in [
                        (0.0, *p, Role::Current, "P"),
                        (0.5, *q, Role::Candidate, "Q"),
                    ] {
                        let (from, to) = match *axis {
                            "x" => (
                                DVec3::new(lo, below - offset, back),
                                DVec3::new(hi, below - offset, back),
                            ),
                            "y" => (
                                DVec3::new(left - offset, lo, back),
                                DVec3::new(left - offset, hi, back),
                            ),
                            _ => (
                                DVec3::new(left - offset, below, lo),
                                DVec3::new(left - offset, below, hi),
                            ),
                        };
                        scene.segment3(at(from), at(to), role, false);
                        scene.point3(at(to), format!("{label} {axis}"), role);
                    }
                }
                Evidence::Plane(values) => {
                    for (vertex, value) in values.vertices.iter().zip(&values.values) {
                        let role = match values.side(*value) {
                            Side::Viewer => Role::Positive,
                            Side::Far => Role::Negative,
                            Side::On => Role::Guide,
                        };
                        scene.point3(at(*vertex), format!("v = {}", num(*value)), role);
                    }
                }
                Evidence::Separation { .. } => {
                    for (piece, role) in self
                        .p()
                        .into_iter()
                        .map(|p| (p, Role::Current))
                        .chain(q.into_iter().map(|q| (q, Role::Candidate)))
                    {
                        let flat: Vec<DVec3> = piece
                            .vertices
                            .iter()
                            .map(|v| DVec3::new(v.x, v.y, back))
                            .collect();
                        outline(&mut scene, &flat, role, true, at);
                    }
                }
            },
            Last::Split(split) => {
                if let Some([a, b]) = split.chord {
                    scene.segment3(at(a), at(b), Role::Chosen, false);
                }
            }
            Last::Drawn { .. } => {
                if let Some(DepthSortItem::Drawn(piece)) = items.last() {
                    let flat: Vec<DVec3> = piece
                        .vertices
                        .iter()
                        .map(|v| DVec3::new(v.x, v.y, back))
                        .collect();
                    outline(&mut scene, &flat, Role::Chosen, false, at);
                    outline(&mut scene, &piece.vertices, Role::Chosen, false, at);
                }
            }
            _ => {}
        }
        scene
    }
}

fn pieces_of(items: &[DepthSortItem]) -> impl Iterator<Item = &Rc<Piece>> {
    items.iter().filter_map(|item| match item {
        DepthSortItem::Drawn(piece) => Some(piece),
        DepthSortItem::Finished => None,
    })
}

fn outline(
    scene: &mut Scene,
    vertices: &[DVec3],
    role: Role,
    dashed: bool,
    at: impl Fn(DVec3) -> DVec3,
) {
    for (i, a) in vertices.iter().enumerate() {
        let b = vertices[(i + 1) % vertices.len()];
        scene.segment3(at(*a), at(b), role, dashed);
    }
}

fn tested_text(test: TestKind, holds: bool, evidence: &Evidence, p: &str, q: &str) -> String {
    let label = test.label();
    match evidence {
        Evidence::Extents { p: pr, q: qr, .. } if test == TestKind::Depth => {
            if holds {
                format!(
                    "Test 1: {p}.zmin = {} >= {q}.zmax = {}: {p} lies entirely beyond {q}, so it \
                     cannot hide it.",
                    num(pr.0),
                    num(qr.1)
                )
            } else {
                format!(
                    "Test 1: {p}.zmin = {} < {q}.zmax = {}: their depths overlap (or {q} is \
                     farther).",
                    num(pr.0),
                    num(qr.1)
                )
            }
        }
        Evidence::Extents { axis, p: pr, q: qr } => format!(
            "Test {label}: {axis} extents {}..{} of {p} and {}..{} of {q} {}.",
            num(pr.0),
            num(pr.1),
            num(qr.0),
            num(qr.1),
            if holds {
                "do not overlap: P cannot hide Q"
            } else {
                "overlap"
            }
        ),
        Evidence::Plane(values) => {
            let listed: Vec<String> = values.values.iter().map(|v| num(*v)).collect();
            let viewer = if values.viewer_sign > 0.0 {
                "v > 0"
            } else if values.viewer_sign < 0.0 {
                "v < 0"
            } else {
                "no side (the plane is seen edge-on)"
            };
            let claim = match test {
                TestKind::PBehindQ => format!("{p} entirely on the far side of {q}'s plane"),
                TestKind::QBeforeP => format!("{q} entirely on the viewer's side of {p}'s plane"),
                TestKind::QBehindP => format!("{q} entirely on the far side of {p}'s plane"),
                _ => format!("{p} entirely on the viewer's side of {q}'s plane"),
            };
            format!(
                "Test {label}, {claim}? v = {} at the vertices of {} gives {}; the viewer's side \
                 is {viewer}: {}.",
                values.equation.trim_end_matches(" = 0"),
                values.subject,
                listed.join(", "),
                if holds { "yes" } else { "no" }
            )
        }
        Evidence::Separation { apart } => match apart {
            Some(Apart::Axis { of_first, edge }) => format!(
                "Test 6: the line through edge {} of {}'s outline separates the projections: \
                 they do not overlap, so P cannot hide Q.",
                edge + 1,
                if *of_first { p } else { q }
            ),
            Some(Apart::NoArea { first }) => format!(
                "Test 6: {} is seen edge-on, its projection has no area: P cannot hide Q.",
                if *first { p } else { q }
            ),
            None => format!(
                "Test 6: no edge of either outline separates them: the projections of {p} and \
                 {q} overlap."
            ),
        },
    }
}

fn values_table(values: &PlaneValues) -> Table {
    let rows = values
        .vertices
        .iter()
        .zip(&values.values)
        .enumerate()
        .map(|(index, (vertex, value))| {
            vec![
                format!("{}", index + 1),
                point3_text(*vertex),
                num(*value),
                values.side(*value).text().to_owned(),
            ]
        })
        .collect();
    Table {
        title: format!(
            "v = {} of {} at the vertices of {}",
            values.equation.trim_end_matches(" = 0"),
            values.owner,
            values.subject
        ),
        columns: vec!["vertex", "(x, y, z)", "v", "side"],
        rows,
        highlight: None,
    }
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

/// The frame buffer the drawn pieces leave, painted in drawing order.
pub fn ids_of(items: &[DepthSortItem], width: usize, height: usize) -> IdBuffer {
    let pieces: Vec<(usize, Vec<DVec2>)> = pieces_of(items)
        .map(|piece| (piece.id, piece.projected()))
        .collect();
    paint(&pieces, width, height)
}

impl AlgorithmSpec for DepthSort {
    type Input = SceneInput;
    type Stepper = DepthSortStepper;

    const META: Meta = Meta {
        id: "hidden.depth_sort",
        title: "Depth sort (Newell-Newell-Sancha)",
        section: "7.2.2",
        chapter: crate::chapters::HIDDEN,
    };

    fn presets() -> Vec<(&'static str, SceneInput)> {
        presets::all()
    }

    fn example_input() -> SceneInput {
        presets::pinwheel()
    }

    fn listing(_input: &SceneInput) -> Listing {
        LISTING
    }

    fn stepper(input: &SceneInput) -> Result<DepthSortStepper, InputError> {
        let faces = input.faces()?;
        input.viewer()?;
        let stepper = DepthSortStepper::new(
            faces,
            input.width as usize,
            input.height as usize,
            input.viewer.is_some(),
        );
        // A dry run: the splits a scene needs are known only by running it.
        let mut probe = stepper.clone();
        let mut scratch = Vec::new();
        let mut steps = 0_usize;
        while probe.step(&mut scratch).is_some() {
            scratch.clear();
            steps += 1;
            if steps > DEFAULT_MAX_STEPS {
                return Err(InputError::field(
                    "polygons",
                    format!(
                        "depth sort would take more than {DEFAULT_MAX_STEPS} steps for them; give \
                         fewer polygons"
                    ),
                ));
            }
            if probe.pieces() > MAX_PIECES {
                return Err(InputError::field(
                    "polygons",
                    format!(
                        "depth sort would split them into more than {MAX_PIECES} pieces; give \
                         fewer polygons that overlap cyclically or cut each other"
                    ),
                ));
            }
        }
        Ok(stepper)
    }

    /// `{"ids": null, "order": null}` until the last step, then the id buffer and the drawing
    /// order as `[polygon id, piece number]` pairs (piece 0 is a whole polygon).
    fn output(input: &SceneInput, items: &[DepthSortItem]) -> Value {
        if items.last() != Some(&DepthSortItem::Finished) {
            return json!({ "ids": null, "order": null });
        }
        let buffer = ids_of(items, input.width as usize, input.height as usize);
        let order: Vec<[usize; 2]> = pieces_of(items).map(|p| [p.id, p.number]).collect();
        json!({ "ids": buffer.to_json(), "order": order })
    }
}

/// Scenes that show depth sort's cases.
pub mod presets {
    use crate::hidden::{PolygonSpec, SceneInput};

    fn polygon(vertices: &[[f64; 3]]) -> PolygonSpec {
        PolygonSpec {
            vertices: vertices.to_vec(),
        }
    }

    /// The script's worked example of tests 4 and 5 (Fig. 7.9) on an 8 x 8 image: polygon 0 is the
    /// script's P (plane `15x - 8y - 13z + 6 = 0`), 1 is Q1, 2 is Q2. Our viewer is far along -z,
    /// where that plane's value is positive: Q1 (values 13.5, 4.25, 81.5) lies on the viewer's side
    /// of P, Q2 (-74, -43, -31) on the far side. (The script puts its observer on +z, which swaps
    /// the two.)
    pub fn script_example() -> SceneInput {
        SceneInput {
            width: 8,
            height: 8,
            polygons: vec![
                polygon(&[[1.0, 1.0, 1.0], [4.0, 5.0, 2.0], [5.0, 2.0, 5.0]]),
                polygon(&[[2.0, 2.0, 0.5], [3.0, 3.0, 1.75], [6.0, 1.0, 0.5]]),
                polygon(&[[0.5, 2.0, 5.5], [2.0, 5.0, 3.0], [4.0, 4.0, 5.0]]),
            ],
            viewer: None,
        }
    }

    /// Four bars around a square on 20 x 16, each sloping towards the viewer along its length, so
    /// that at every corner the bar ending there lies in front of the bar starting there: a cyclic
    /// overlap that only splitting resolves. In the square's middle a tilted triangle with the
    /// larger zmax lies in front of a flat square (the square is moved to the front), and a
    /// backdrop lies behind everything.
    pub fn pinwheel() -> SceneInput {
        SceneInput {
            width: 20,
            height: 16,
            polygons: vec![
                // Bottom, left to right: z from 16 down to 4.
                polygon(&[
                    [2.0, 2.0, 16.0],
                    [18.0, 2.0, 4.0],
                    [18.0, 5.0, 4.0],
                    [2.0, 5.0, 16.0],
                ]),
                // Right, bottom to top.
                polygon(&[
                    [15.0, 2.0, 16.0],
                    [18.0, 2.0, 16.0],
                    [18.0, 14.0, 4.0],
                    [15.0, 14.0, 4.0],
                ]),
                // Top, right to left.
                polygon(&[
                    [18.0, 14.0, 16.0],
                    [2.0, 14.0, 4.0],
                    [2.0, 11.0, 4.0],
                    [18.0, 11.0, 16.0],
                ]),
                // Left, top to bottom.
                polygon(&[
                    [2.0, 14.0, 16.0],
                    [2.0, 2.0, 4.0],
                    [5.0, 2.0, 4.0],
                    [5.0, 14.0, 16.0],
                ]),
                // A triangle rising to z = 10.5 at its tip, in front of the square below.
                polygon(&[[6.0, 6.0, 2.0], [14.5, 8.0, 10.5], [6.0, 10.0, 2.0]]),
                polygon(&[
                    [7.0, 6.5, 10.0],
                    [12.0, 6.5, 10.0],
                    [12.0, 9.5, 10.0],
                    [7.0, 9.5, 10.0],
                ]),
                // The backdrop.
                polygon(&[
                    [1.0, 1.0, 20.0],
                    [19.0, 1.0, 20.0],
                    [19.0, 15.0, 20.0],
                    [1.0, 15.0, 20.0],
                ]),
            ],
            viewer: None,
        }
    }

    /// Two triangles whose bounding boxes overlap and whose planes cut each other, yet whose
    /// projections are apart: only test 6 decides.
    pub fn apart() -> SceneInput {
        SceneInput {
            width: 16,
            height: 12,
            polygons: vec![
                polygon(&[[6.0, 6.0, 4.0], [6.0, 10.5, 4.0], [10.5, 10.5, 8.5]]),
                polygon(&[[9.5, 6.0, 10.0], [14.0, 6.0, 1.0], [14.0, 10.5, 1.0]]),
            ],
            viewer: None,
        }
    }

    /// A rectangle of constant depth pierced by a triangle (as in Fig. 7.4): each lies partly in
    /// front of the other, so one is split along the line where they cross.
    pub fn penetrating() -> SceneInput {
        crate::hidden::zbuffer::presets::penetrating()
    }

    /// The presets with names, for the app.
    pub fn all() -> Vec<(&'static str, SceneInput)> {
        vec![
            ("pinwheel: cycle and split", pinwheel()),
            ("script example (Fig. 7.9, seen from -z)", script_example()),
            ("apart: only test 6 decides", apart()),
            ("penetrating: split", penetrating()),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stepper(polygons: &[&[[f64; 3]]]) -> DepthSortStepper {
        let faces = polygons
            .iter()
            .enumerate()
            .map(|(id, vertices)| Face::new("polygons[0]", id, vertices).expect("valid"))
            .collect();
        DepthSortStepper::new(faces, 8, 8, false)
    }

    /// Two flat squares at depths 1 and 5 (neither crosses the other's plane) and a tilted square
    /// between them that crosses both planes.
    fn sandwich() -> DepthSortStepper {
        stepper(&[
            &[
                [0.0, 0.0, 1.0],
                [4.0, 0.0, 1.0],
                [4.0, 4.0, 1.0],
                [0.0, 4.0, 1.0],
            ],
            &[
                [1.0, 1.0, 0.0],
                [5.0, 1.0, 8.0],
                [5.0, 5.0, 8.0],
                [1.0, 5.0, 0.0],
            ],
            &[
                [2.0, 2.0, 5.0],
                [6.0, 2.0, 5.0],
                [6.0, 6.0, 5.0],
                [2.0, 6.0, 5.0],
            ],
        ])
    }

    #[test]
    fn a_cycle_whose_ends_do_not_cross_is_split_inside() {
        let mut s = sandwich();
        for entry in &mut s.list {
            entry.marked = true;
        }
        // P = P0 and Q = P2 lie in parallel planes; P0 crosses the plane of P1, whose outline it
        // overlaps: that pair is split.
        s.results = vec![(TestKind::QBehindP, true)];
        let Last::Split(record) = s.resolve(2) else {
            panic!("a split");
        };
        assert_eq!(record.reason, SplitReason::ElsewhereInCycle);
        assert_eq!((record.cut.as_str(), record.by.as_str()), ("P0", "P1"));
        assert_eq!(s.list().len(), 4);
        assert!(s.list().iter().all(|(_, marked)| !marked));
    }

    #[test]
    fn neither_order_and_no_crossing_draws_p() {
        let mut s = sandwich();
        s.list.remove(1);
        // Both swapped tests failed (only rounding can do this), and neither square crosses the
        // other's plane: P is drawn as it is.
        s.results = vec![(TestKind::QBehindP, false), (TestKind::PBeforeQ, false)];
        assert!(matches!(s.resolve(1), Last::Unresolved { .. }));
        assert_eq!(s.list().len(), 2);
    }
}
