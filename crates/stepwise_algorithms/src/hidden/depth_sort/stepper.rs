//! The state machine: sorting, testing P against each Q, moving, splitting and drawing.

use std::rc::Rc;

use stepwise_core::{DVec3, Milestone, Scene, StepEvent, StepInfo, Stepper, Table};

use super::narration::values_table;
use super::piece::{Entry, Evidence, PlaneValues, Side, SplitReason, SplitRecord};
use super::{Cut, DepthSortItem, Line, Piece, TestKind, cut_by_plane, separating_axis};
use crate::clip::num;
use crate::hidden::{Face, Plane, Viewer};

/// What the next step does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Next {
    Sort,
    Pick,
    Test { q: usize, test: TestKind },
    Resolve { q: usize },
    Draw,
    Finish,
    Done,
}

/// What the last step did, for the panels.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Last {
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
pub(super) struct Fixed {
    pub(super) width: usize,
    pub(super) height: usize,
    pub(super) polygons: usize,
    /// The tolerance for lengths: 1e-9 of the scene's size.
    pub(super) tolerance: f64,
    /// The scene's bounds, for the space view.
    pub(super) lo: DVec3,
    pub(super) hi: DVec3,
    pub(super) viewer_given: bool,
}

/// The state of a depth-sort run.
#[derive(Debug, Clone)]
pub struct DepthSortStepper {
    pub(super) fixed: Rc<Fixed>,
    pub(super) list: Vec<Entry>,
    /// Pieces cut so far per input polygon, for numbering.
    cut: Vec<usize>,
    /// The results of the tests of P against the current Q.
    pub(super) results: Vec<(TestKind, bool)>,
    /// That P and Q.
    pub(super) pair: Option<[Rc<Piece>; 2]>,
    pub(super) drawn: usize,
    pub(super) splits: usize,
    pub(super) moves: usize,
    pub(super) next: Next,
    pub(super) last: Last,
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

    pub(super) fn p(&self) -> Option<&Rc<Piece>> {
        self.list.first().map(|e| &e.piece)
    }

    pub(super) fn q(&self, q: usize) -> Option<&Rc<Piece>> {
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

impl Stepper for DepthSortStepper {
    type Item = DepthSortItem;

    fn step(&mut self, out: &mut Vec<DepthSortItem>) -> Option<StepEvent> {
        let (line, milestone) = match self.next {
            Next::Done => return None,
            Next::Sort => {
                // Farthest first; a stable sort keeps input order among equal zmax.
                stepwise_core::sort_by_number(&mut self.list, |entry| -entry.piece.hi.z);
                self.last = Last::Sorted;
                self.next = Next::Pick;
                (Line::Sort, Milestone::Phase)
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
                (Line::Pick, Milestone::Line)
            }
            Next::Test { q, test } => {
                self.test(q, test);
                (test.line(), Milestone::Line)
            }
            Next::Resolve { q } => {
                let last = self.resolve(q);
                let (line, milestone) = match &last {
                    Last::Moved { .. } => (Line::Move, Milestone::Line),
                    Last::Split(_) => (Line::Split, Milestone::Phase),
                    _ => (Line::Split, Milestone::Line),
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
                    return Some(StepEvent::new(Line::Draw, Milestone::Line));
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
                (Line::Draw, Milestone::Write)
            }
            Next::Finish => {
                out.push(DepthSortItem::Finished);
                self.last = Last::Finished;
                self.next = Next::Done;
                (Line::Finish, Milestone::Phase)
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
