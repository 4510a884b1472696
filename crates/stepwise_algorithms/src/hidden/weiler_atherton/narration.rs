//! Narration text, and the tables of the stack, the list and the in and out lists.

use stepwise_core::Table;

use super::stepper::{Clipped, Frame, Last, Next, Status, Verdict};
use super::{Piece, WeilerAthertonStepper};
use crate::clip::num;
use crate::hidden::face_name;

impl WeilerAthertonStepper {
    pub(super) fn stack_table(&self) -> Table {
        let rows: Vec<Vec<String>> = self
            .frames
            .iter()
            .enumerate()
            .map(|(level, frame)| {
                let role = if level + 1 == self.frames.len() {
                    "current clip polygon"
                } else {
                    "on the stack"
                };
                vec![
                    (level + 1).to_string(),
                    face_name(frame.clip),
                    role.to_owned(),
                ]
            })
            .collect();
        Table {
            title: "Stack (and the current clip polygon)".to_owned(),
            columns: vec!["level", "polygon", ""],
            highlight: rows.len().checked_sub(1),
            rows,
        }
    }

    pub(super) fn list_table(&self, frame: &Frame) -> Table {
        let rows = frame
            .list
            .iter()
            .enumerate()
            .map(|(i, piece)| {
                let state = match i.cmp(&frame.clipped) {
                    std::cmp::Ordering::Less => "clipped",
                    std::cmp::Ordering::Equal => "next",
                    std::cmp::Ordering::Greater => "",
                };
                vec![
                    piece.name(),
                    piece.points.len().to_string(),
                    state.to_owned(),
                ]
            })
            .collect();
        let clipped_last = matches!(self.last, Last::Clipped { .. });
        capped(Table {
            title: format!("list (clipped against {})", face_name(frame.clip)),
            columns: vec!["piece", "vertices", "state"],
            rows,
            highlight: if clipped_last {
                frame.clipped.checked_sub(1)
            } else {
                None
            },
        })
    }

    pub(super) fn inside_table(&self, frame: &Frame) -> Table {
        let clip = face_name(frame.clip);
        let displaying = self.next == Next::Return
            || self.next == Next::Display
            || matches!(self.last, Last::Displayed { .. });
        let rows = frame
            .inside
            .iter()
            .enumerate()
            .map(|(i, entry)| {
                let mut state = match entry.status {
                    Status::OfClip => format!("of {clip}"),
                    Status::Untested => "to compare".to_owned(),
                    Status::InFront => format!("in front of {clip}"),
                    Status::Stacked => {
                        format!("in front, {} on the stack", face_name(entry.piece.id))
                    }
                };
                if displaying && i < frame.cursor {
                    state.push_str(", displayed");
                }
                vec![piece_polygon(&entry.piece), entry.piece.name(), state]
            })
            .collect();
        let highlight = match (&self.last, self.next) {
            (Last::Displayed { .. }, _) => frame.cursor.checked_sub(1),
            (_, Next::Push(index)) => Some(index),
            (_, Next::Test) => Some(frame.cursor),
            _ => None,
        };
        capped(Table {
            title: format!("in (inside {clip}'s outline)"),
            columns: vec!["polygon", "piece", "state"],
            rows,
            highlight,
        })
    }
}

/// Tables longer than this show their first rows and a count of the rest.
const MAX_ROWS: usize = 64;

pub(super) fn capped(mut table: Table) -> Table {
    let total = table.rows.len();
    if total > MAX_ROWS {
        table.rows.truncate(MAX_ROWS);
        let mut last = vec![format!("... {} more", total - MAX_ROWS)];
        last.resize(table.columns.len(), String::new());
        table.rows.push(last);
        table.highlight = table.highlight.filter(|h| *h < MAX_ROWS);
    }
    table
}

pub(super) fn piece_polygon(piece: &Piece) -> String {
    face_name(piece.id)
}

fn names(list: &[String]) -> String {
    match list.len() {
        0 => "none".to_owned(),
        1..=6 => list.join(", "),
        n => format!("{}, … ({n} in all)", list[..5].join(", ")),
    }
}

fn pieces(count: usize) -> String {
    if count == 1 {
        "1 piece".to_owned()
    } else {
        format!("{count} pieces")
    }
}

impl WeilerAthertonStepper {
    #[allow(
        clippy::too_many_lines,
        reason = "one arm per kind of step reads best as one match"
    )]
    pub(super) fn narration(&self) -> String {
        let clip = self.frame().map(|f| face_name(f.clip)).unwrap_or_default();
        match &self.last {
            Last::Nothing => format!(
                "Ready: {} polygons on a {} x {} image. Weiler-Atherton cuts them along each other's \
                 outlines, front-most polygon first.",
                self.fixed.faces.len(),
                self.fixed.width,
                self.fixed.height
            ),
            Last::Sorted => {
                let order: Vec<String> = self
                    .fixed
                    .sorted
                    .iter()
                    .map(|&id| format!("{} (z {})", face_name(id), num(self.face(id).z_range().0)))
                    .collect();
                let mut text = format!(
                    "Sorted by nearest z, the smallest first: {}. The list holds a copy of each.",
                    names(&order)
                );
                if !self.fixed.edge_on.is_empty() {
                    let edge_on: Vec<String> =
                        self.fixed.edge_on.iter().map(|&id| face_name(id)).collect();
                    text = format!(
                        "{text} Seen edge-on, so covering no area and left out: {}.",
                        names(&edge_on)
                    );
                }
                text
            }
            Last::Stack => "The stack of clip polygons waiting for their turn is empty.".to_owned(),
            Last::Loop(Some(first)) => format!(
                "The list holds {}; the first is {first}: subdivide with its polygon {} as the clip \
                 polygon.",
                pieces(self.frame().map_or(0, |f| f.list.len())),
                clip
            ),
            Last::Loop(None) => {
                format!(
                    "The list is empty: all {} visible pieces are displayed.",
                    self.drawn
                )
            }
            Last::Enter => format!(
                "subdivide({clip}) at level {}: clip the {} of the list against the outline of the \
                 original {clip}.",
                self.frames.len(),
                pieces(self.frame().map_or(0, |f| f.list.len()))
            ),
            Last::Clipped { piece, how } => match how {
                Clipped::OfClip => {
                    format!("{piece} is a piece of {clip} itself, so it lies inside: -> in.")
                }
                Clipped::Apart => format!(
                    "{piece} and {clip}'s outline have disjoint bounding boxes: -> out, whole."
                ),
                Clipped::Parts { inside, outside } if outside.is_empty() => {
                    format!("{piece} lies wholly inside {clip}'s outline: -> in.")
                }
                Clipped::Parts { inside, .. } if inside.is_empty() => {
                    format!("{piece} lies wholly outside {clip}'s outline: -> out.")
                }
                Clipped::Parts { inside, outside } => format!(
                    "{clip}'s outline cuts {piece}: {} -> in; {} -> out.",
                    names(inside),
                    names(outside)
                ),
            },
            Last::Tested {
                piece,
                points,
                verdict,
            } => {
                let (low, high) = points
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (_, dz)| {
                        (lo.min(*dz), hi.max(*dz))
                    });
                let range = format!(
                    "z({piece}) - z({clip}) at its {} vertices runs from {} to {}",
                    points.len(),
                    num(low),
                    num(high)
                );
                match verdict {
                    Verdict::Behind => format!(
                        "{range}: {clip} is nearer (or as near) everywhere over it, so it is hidden: deleted."
                    ),
                    Verdict::InFront => format!(
                        "{range}: it is nearer than {clip}, so it stays in front (misordered)."
                    ),
                    Verdict::Cut(front) if front.is_empty() => format!(
                        "{range}: it pierces {clip}'s plane, but no area of it lies in front: deleted."
                    ),
                    Verdict::Cut(front) => format!(
                        "{range}: it pierces {clip}'s plane. Cut where the depths agree: the part \
                         behind is deleted, {} stays in front.",
                        names(front)
                    ),
                }
            }
            Last::Scanned { found, stacked } => {
                let cyclic = match stacked.len() {
                    0 => String::new(),
                    1 => format!(
                        " {} lies in front of {clip}, but its polygon is on the stack (a cyclic \
                         overlap): whatever lay behind that polygon here is deleted already, so it \
                         needs no recursion.",
                        stacked[0]
                    ),
                    _ => format!(
                        " {} lie in front of {clip}, but their polygons are on the stack (a cyclic \
                         overlap): whatever lay behind those polygons here is deleted already, so \
                         they need no recursion.",
                        names(stacked)
                    ),
                };
                match found {
                    Some(piece) => format!(
                        "{piece} lies in front of {clip} and its polygon is not on the stack: \
                         recurse with it.{cyclic}"
                    ),
                    None => format!(
                        "No piece in front of {clip} whose polygon is off the stack is left.{cyclic}"
                    ),
                }
            }
            Last::Pushed { pushed, piece } => format!(
                "Push {} onto the stack; subdivide(polygon of {piece}, in): {clip} becomes the clip \
                 polygon for the in list.",
                face_name(*pushed)
            ),
            Last::Popped { child } => format!(
                "Back from subdivide({}): pop {clip} off the stack; in is now the {} that lay \
                 outside {}'s outline.",
                face_name(*child),
                pieces(self.frame().map_or(0, |f| f.inside.len())),
                face_name(*child)
            ),
            Last::Displayed { piece, status } => {
                let why = match status {
                    Status::OfClip => {
                        format!("a piece of {clip}, in front of all that is left here")
                    }
                    _ => format!(
                        "in front of {clip}; its polygon {} is on the stack",
                        face_name(piece.id)
                    ),
                };
                format!("Display {} ({why}).", piece.name())
            }
            Last::Returned {
                clip: done,
                outside,
            } => {
                if self.frames.is_empty() {
                    format!(
                        "subdivide({}) is done: the list is its out list, {}.",
                        face_name(*done),
                        pieces(*outside)
                    )
                } else {
                    format!(
                        "subdivide({}) is done: its out list, {}, becomes the caller's in list.",
                        face_name(*done),
                        pieces(*outside)
                    )
                }
            }
            Last::Done => "Finished.".to_owned(),
        }
    }
}
