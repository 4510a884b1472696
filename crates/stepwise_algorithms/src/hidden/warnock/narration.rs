//! Narration text, and the tables of the cell's polygons and of the cells waiting.

use stepwise_core::{DVec2, Table};

use super::stepper::{Current, Next, Outcome};
use super::{Case, Cell, Relation, SplitRule, WarnockStepper};
use crate::clip::num;
use crate::hidden::face_name;

impl WarnockStepper {
    pub(super) fn narration(&self) -> String {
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

    pub(super) fn cell_table(&self, current: &Current) -> Table {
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
            rows: Table::capped(rows, current.relations.len()),
            highlight: winner
                .and_then(|w| current.relations.iter().position(|(p, _)| *p == w))
                .filter(|h| *h < MAX_ROWS),
        }
    }

    pub(super) fn stack_table(&self) -> Table {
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
            rows: Table::capped(rows, self.stack.len()),
            highlight: None,
        }
    }
}

/// Tables longer than this show their first rows and a count of the rest.
const MAX_ROWS: usize = 64;
