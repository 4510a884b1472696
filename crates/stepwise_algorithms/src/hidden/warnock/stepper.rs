//! The state machine: a stack of cells, each classified, then decided or subdivided.

use std::rc::Rc;

use stepwise_core::{DVec2, Milestone, Scene, StepEvent, StepInfo, Stepper, Table};

use super::cell::Poly;
use super::{Case, Cell, Decision, Fill, Line, Relation, SplitRule, case_line};
use crate::hidden::{Face, covered_pixels, face_name};

/// Everything computed once at the start and shared by all clones.
#[derive(Debug)]
pub(super) struct Fixed {
    pub(super) width: u32,
    pub(super) height: u32,
    pub(super) polys: Vec<Poly>,
    /// Ids of the polygons left out because they are seen edge-on.
    pub(super) edge_on: Vec<usize>,
    pub(super) eps: f64,
    pub(super) rule: SplitRule,
    /// Projections of all input polygons, for the outlines.
    pub(super) outlines: Vec<(usize, Vec<DVec2>)>,
}

/// A cell waiting on the stack with the polygons that met its parent.
#[derive(Debug, Clone)]
pub(super) struct Pending {
    pub(super) cell: Cell,
    pub(super) depth: u32,
    pub(super) polys: Rc<[u16]>,
}

/// The cell being decided: its polygons and their relations.
#[derive(Debug, Clone)]
pub(super) struct Current {
    pub(super) cell: Cell,
    pub(super) depth: u32,
    /// Poly index and relation, for each polygon that met the parent.
    pub(super) relations: Vec<(u16, Relation)>,
}

/// How the last decision came about.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Outcome {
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

/// What the next step does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Next {
    Start,
    Classify,
    Decide,
    Done,
}

/// The state of a Warnock run.
#[derive(Debug, Clone)]
pub struct WarnockStepper {
    pub(super) fixed: Rc<Fixed>,
    pub(super) next: Next,
    pub(super) stack: Vec<Pending>,
    pub(super) current: Option<Current>,
    pub(super) outcome: Option<Outcome>,
    /// Cells decided per case, in the order of [`Case::ALL`].
    counts: [usize; 5],
    subdivisions: usize,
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

    pub(super) fn poly(&self, index: u16) -> &Poly {
        &self.fixed.polys[usize::from(index)]
    }

    pub(super) fn name(&self, index: u16) -> String {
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

    fn decide(&mut self, current: &Current, out: &mut Vec<Decision>) -> (Line, Milestone) {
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
    ) -> (Line, Milestone) {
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
        (Line::Subdivide, Milestone::Line)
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
                (Line::Start, Milestone::Phase)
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
                (Line::Classify, Milestone::Line)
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
