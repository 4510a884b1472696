//! The state machine: a start vertex, then the edges walked depth first with their QI.

use std::rc::Rc;

use stepwise_core::{DVec2, Milestone, Scene, StepEvent, StepInfo, Stepper, Table};

use super::geometry::{Fixed, Kind};
use super::{Line, Piece};
use crate::hidden::polyhedra::Mesh;

/// An edge waiting on the stack.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Pending {
    pub(super) edge: usize,
    pub(super) from: usize,
    pub(super) qi: i64,
}

/// The edge being walked.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Walk {
    pub(super) edge: usize,
    pub(super) from: usize,
    pub(super) to: usize,
    /// The QI the edge had at its start vertex.
    pub(super) vertex_qi: i64,
    /// The faces at the start vertex that hide the edge's start.
    pub(super) hiders: Vec<usize>,
    pub(super) qi: i64,
    /// In-front crossings passed.
    pub(super) passed: usize,
    /// Where the current stretch of constant QI began.
    pub(super) stretch: DVec2,
}

/// What the next step does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Next {
    Classify,
    Contours,
    Start,
    Take,
    Retest,
    Cross,
    Arrive,
    Finish,
    Done,
}

/// What the last step did, for the panels.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Last {
    Nothing,
    Classified,
    Contours,
    Started {
        vertex: usize,
        contour: usize,
        covering: Vec<usize>,
        pushed: Vec<usize>,
    },
    Took,
    Retested {
        before: i64,
    },
    Crossed {
        /// Index into the edge's crossings.
        crossing: usize,
        before: i64,
        delta: i64,
    },
    Arrived {
        walk: Walk,
        hiders: Vec<usize>,
        vertex_qi: i64,
        /// The QI found for the vertex before, if any.
        earlier: Option<i64>,
        pushed: Vec<usize>,
    },
    Done,
}

/// The state of an Appel run.
#[derive(Debug, Clone)]
pub struct AppelStepper {
    pub(super) fixed: Rc<Fixed>,
    /// Per edge: pushed onto the stack (or walked) already.
    pub(super) pushed: Vec<bool>,
    /// Per vertex: its QI once known.
    pub(super) vertex_qi: Vec<Option<i64>>,
    pub(super) stack: Vec<Pending>,
    pub(super) walk: Option<Walk>,
    edges_done: usize,
    pub(super) starts: usize,
    pub(super) visible_pieces: usize,
    pub(super) next: Next,
    pub(super) last: Last,
}

impl AppelStepper {
    /// A stepper at step 0 for a validated mesh.
    pub fn new(mesh: Mesh) -> Self {
        let fixed = Fixed::new(mesh);
        Self {
            pushed: vec![false; fixed.mesh.edges.len()],
            vertex_qi: vec![None; fixed.mesh.points.len()],
            fixed: Rc::new(fixed),
            stack: Vec::new(),
            walk: None,
            edges_done: 0,
            starts: 0,
            visible_pieces: 0,
            next: Next::Classify,
            last: Last::Nothing,
        }
    }

    /// An upper bound of the steps a run takes.
    pub(super) fn step_bound(&self) -> usize {
        let fixed = &self.fixed;
        let crossings: usize = fixed.in_front.iter().map(Vec::len).sum();
        3 + fixed.followed * 5 + crossings
    }

    pub(super) fn mesh(&self) -> &Mesh {
        &self.fixed.mesh
    }

    /// The in-front crossing the walk meets next (its index into the edge's crossings), if any.
    pub(super) fn next_crossing(&self, walk: &Walk) -> Option<usize> {
        let list = &self.fixed.in_front[walk.edge];
        if walk.passed >= list.len() {
            return None;
        }
        let forward = self.mesh().edges[walk.edge].ends[0] == walk.from;
        Some(if forward {
            list[walk.passed]
        } else {
            list[list.len() - 1 - walk.passed]
        })
    }

    /// What follows once the current edge has no more in-front crossings, or a crossing is next.
    fn after_start_of_walk(&self, walk: &Walk) -> Next {
        if self.next_crossing(walk).is_some() {
            Next::Cross
        } else {
            Next::Arrive
        }
    }

    /// Pushes the unvisited followed edges at `vertex` with `qi`, so that the lowest-numbered
    /// one is taken first; returns them.
    fn push_edges(&mut self, vertex: usize, qi: i64) -> Vec<usize> {
        let fixed = Rc::clone(&self.fixed);
        let fresh: Vec<usize> = fixed.edges_at[vertex]
            .iter()
            .copied()
            .filter(|&e| !self.pushed[e])
            .collect();
        for &edge in fresh.iter().rev() {
            self.pushed[edge] = true;
            self.stack.push(Pending {
                edge,
                from: vertex,
                qi,
            });
        }
        fresh
    }

    fn after_edge(&self) -> Next {
        if !self.stack.is_empty() {
            Next::Take
        } else if self
            .pushed
            .iter()
            .zip(&self.fixed.kind)
            .any(|(p, k)| !p && *k != Kind::Hidden)
        {
            Next::Start
        } else {
            Next::Finish
        }
    }

    fn piece(walk: &Walk, to: DVec2) -> Piece {
        Piece {
            edge: walk.edge,
            from: walk.stretch,
            to,
            qi: walk.qi,
        }
    }

    /// Writes the stretch up to `to` unless it is empty; true when it was visible.
    fn write(&mut self, out: &mut Vec<Piece>, piece: Piece) -> bool {
        if piece.from == piece.to {
            return false;
        }
        out.push(piece);
        if piece.qi == 0 {
            self.visible_pieces += 1;
        }
        piece.qi == 0
    }

    pub(super) fn edge_text(walk: &Walk) -> String {
        format!(
            "{} to {}",
            Mesh::vertex_name(walk.from),
            Mesh::vertex_name(walk.to)
        )
    }
}

fn write_level(visible: bool) -> Milestone {
    if visible {
        Milestone::Write
    } else {
        Milestone::Line
    }
}

impl Stepper for AppelStepper {
    type Item = Piece;

    fn step(&mut self, out: &mut Vec<Piece>) -> Option<StepEvent> {
        let (line, milestone) = match self.next {
            Next::Done => return None,
            Next::Classify => {
                self.last = Last::Classified;
                self.next = Next::Contours;
                (Line::Classify, Milestone::Line)
            }
            Next::Contours => {
                self.last = Last::Contours;
                self.next = self.after_edge();
                (Line::Contours, Milestone::Line)
            }
            Next::Start => self.start_step(),
            Next::Take => self.take_step(),
            Next::Retest => {
                let mut walk = self.walk.take()?;
                let before = walk.qi;
                walk.qi += walk.hiders.len() as i64;
                self.next = self.after_start_of_walk(&walk);
                self.walk = Some(walk);
                self.last = Last::Retested { before };
                (Line::Retest, Milestone::Line)
            }
            Next::Cross => self.cross_step(out)?,
            Next::Arrive => self.arrive_step(out)?,
            Next::Finish => {
                self.last = Last::Done;
                self.next = Next::Done;
                (Line::Finish, Milestone::Phase)
            }
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let mut info = StepInfo::new(self.narration());
        let walk = self.shown_walk();
        let dash = || "-".to_owned();
        info = info
            .var(
                "e",
                walk.map_or_else(dash, |w| self.mesh().edge_name(w.edge)),
            )
            .var("V", walk.map_or_else(dash, |w| Mesh::vertex_name(w.from)))
            .var("W", walk.map_or_else(dash, |w| Mesh::vertex_name(w.to)))
            .var("QI(V)", walk.map_or_else(dash, |w| w.vertex_qi.to_string()))
            .var("QI", walk.map_or_else(dash, |w| w.qi.to_string()));
        let crossings = walk.map_or_else(dash, |w| {
            format!("{} of {}", w.passed, self.fixed.in_front[w.edge].len())
        });
        info.var("in-front crossings passed", crossings)
            .var("stack", self.stack.len() as i64)
            .var(
                "edges done",
                format!("{} of {}", self.edges_done, self.fixed.followed),
            )
            .var("visible pieces", self.visible_pieces as i64)
    }

    fn tables(&self) -> Vec<Table> {
        let mut tables = Vec::new();
        if let Some(walk) = self.shown_walk() {
            tables.push(self.crossing_table(walk));
        }
        tables.push(Table {
            title: "Stack (top first)".to_owned(),
            columns: vec!["edge", "from", "QI"],
            rows: self
                .stack
                .iter()
                .rev()
                .take(crate::clip::MAX_TABLE_ROWS)
                .map(|p| {
                    vec![
                        self.mesh().edge_name(p.edge),
                        Mesh::vertex_name(p.from),
                        p.qi.to_string(),
                    ]
                })
                .collect(),
            highlight: None,
        });
        tables.push(self.edge_table());
        tables.push(self.vertex_table());
        tables
    }

    fn state_bytes(&self) -> usize {
        size_of::<Self>()
            + self.pushed.capacity()
            + self.vertex_qi.capacity() * size_of::<Option<i64>>()
            + self.stack.capacity() * size_of::<Pending>()
            + self
                .walk
                .as_ref()
                .map_or(0, |w| w.hiders.capacity() * size_of::<usize>())
    }

    fn scene(&self, items: &[Piece]) -> Scene {
        self.picture(items)
    }
}

impl AppelStepper {
    /// Picks a start vertex and counts its QI by brute force.
    fn start_step(&mut self) -> (Line, Milestone) {
        let fixed = Rc::clone(&self.fixed);
        // A vertex of the first unvisited contour line (of any unvisited edge if no contour line is
        // left, which closed solids do not produce).
        let unvisited = |only_contours: bool| {
            (0..fixed.kind.len()).find(|&e| {
                !self.pushed[e]
                    && fixed.kind[e] != Kind::Hidden
                    && (!only_contours || fixed.kind[e] == Kind::Contour)
            })
        };
        let Some(contour) = unvisited(true).or_else(|| unvisited(false)) else {
            // Not reached: a start is only planned while an edge is left.
            self.last = Last::Done;
            self.next = Next::Done;
            return (Line::Finish, Milestone::Phase);
        };
        let vertex = fixed.mesh.edges[contour].ends[0];
        let covering = fixed.covering(vertex);
        let qi = covering.len() as i64;
        self.vertex_qi[vertex] = Some(qi);
        let pushed = self.push_edges(vertex, qi);
        self.starts += 1;
        self.last = Last::Started {
            vertex,
            contour,
            covering,
            pushed,
        };
        self.next = Next::Take;
        (Line::Start, Milestone::Phase)
    }

    /// Takes the edge on top of the stack and finds the faces at its start that hide it.
    fn take_step(&mut self) -> (Line, Milestone) {
        let Some(pending) = self.stack.pop() else {
            // Not reached: a take is only planned while the stack holds an edge.
            self.last = Last::Done;
            self.next = Next::Done;
            return (Line::Finish, Milestone::Phase);
        };
        let fixed = &self.fixed;
        let (from, to) = fixed.walk_ends(pending.edge, pending.from);
        let walk = Walk {
            edge: pending.edge,
            from,
            to,
            vertex_qi: pending.qi,
            hiders: fixed.hiders(from, to),
            qi: pending.qi,
            passed: 0,
            stretch: fixed.mesh.points[from].truncate(),
        };
        self.next = if walk.hiders.is_empty() {
            self.after_start_of_walk(&walk)
        } else {
            Next::Retest
        };
        self.walk = Some(walk);
        self.last = Last::Took;
        (Line::Take, Milestone::Line)
    }

    /// Passes the next contour line in front: writes the stretch before it and counts.
    fn cross_step(&mut self, out: &mut Vec<Piece>) -> Option<(Line, Milestone)> {
        let mut walk = self.walk.take()?;
        let index = self.next_crossing(&walk)?;
        let crossing = self.fixed.crossings[walk.edge][index];
        let forward = self.mesh().edges[walk.edge].ends[0] == walk.from;
        let delta = if crossing.enters == forward { 1 } else { -1 };
        let visible = self.write(out, Self::piece(&walk, crossing.at));
        let before = walk.qi;
        walk.qi += delta;
        walk.passed += 1;
        walk.stretch = crossing.at;
        self.next = self.after_start_of_walk(&walk);
        self.walk = Some(walk);
        self.last = Last::Crossed {
            crossing: index,
            before,
            delta,
        };
        Some((Line::Cross, write_level(visible)))
    }

    /// Reaches the far vertex: writes the last stretch and hands the QI on.
    fn arrive_step(&mut self, out: &mut Vec<Piece>) -> Option<(Line, Milestone)> {
        let walk = self.walk.take()?;
        let end = self.mesh().points[walk.to].truncate();
        let visible = self.write(out, Self::piece(&walk, end));
        let hiders = self.fixed.hiders(walk.to, walk.from);
        let vertex_qi = walk.qi - hiders.len() as i64;
        let earlier = self.vertex_qi[walk.to];
        if earlier.is_none() {
            self.vertex_qi[walk.to] = Some(vertex_qi);
        }
        let pushed = self.push_edges(walk.to, vertex_qi);
        self.edges_done += 1;
        self.last = Last::Arrived {
            walk,
            hiders,
            vertex_qi,
            earlier,
            pushed,
        };
        self.next = self.after_edge();
        Some((Line::Arrive, write_level(visible)))
    }

    /// The walk the panels describe: the current one, or the one just finished.
    pub(super) fn shown_walk(&self) -> Option<&Walk> {
        match &self.last {
            Last::Arrived { walk, .. } => Some(walk),
            _ => self.walk.as_ref(),
        }
    }

    /// The front face whose boundary contour line `contour` is.
    pub(super) fn contour_face(&self, contour: usize) -> usize {
        let faces = self.mesh().edges[contour].faces;
        if self.fixed.front[faces[0]] {
            faces[0]
        } else {
            faces[1]
        }
    }
}
