//! Narration text, and the tables of the list, the tests and a plane's values.

use std::rc::Rc;

use stepwise_core::Table;

use super::piece::{Evidence, PlaneValues, SplitReason};
use super::stepper::{Last, Next};
use super::{Apart, DepthSortStepper, Piece, TestKind};
use crate::clip::{num, point3_text};

impl DepthSortStepper {
    #[allow(
        clippy::too_many_lines,
        reason = "one arm per kind of step reads best as one match"
    )]
    pub(super) fn narration(&self) -> String {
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

    pub(super) fn list_table(&self) -> Table {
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
            rows: Table::capped(rows, self.list.len()),
            highlight: last_q.filter(|q| *q < MAX_ROWS),
        }
    }

    pub(super) fn tests_table(&self, [p, q]: &[Rc<Piece>; 2]) -> Table {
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

pub(super) fn values_table(values: &PlaneValues) -> Table {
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
