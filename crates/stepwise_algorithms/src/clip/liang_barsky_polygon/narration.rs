//! Narration text, and the tables of the edges and of the output list.

use stepwise_core::{DVec2, Table, VarValue};

use super::edge::{Decision, EdgeAnalysis};
use super::stepper::Step;
use super::{LiangBarskyPolygonStepper, VertexKind};
use crate::clip::{num, point_text, windowed_rows};

/// A parameter as the variables show it: infinities spelt out.
pub(super) fn t_value(t: f64) -> VarValue {
    if t == f64::INFINITY {
        VarValue::from("+inf")
    } else if t == f64::NEG_INFINITY {
        VarValue::from("-inf")
    } else {
        VarValue::Real(t)
    }
}

fn t_text(t: f64) -> String {
    t_value(t).to_string()
}

/// How the direction along one axis picks the boundaries met first and last.
fn direction_text(axis: &str, d: f64, beyond: bool, first: f64, last: f64) -> String {
    let how = if d > 0.0 {
        format!("d{axis} = {} > 0", num(d))
    } else if d < 0.0 {
        format!("d{axis} = {} < 0", num(d))
    } else {
        let side = if axis == "x" { "right of" } else { "above" };
        if beyond {
            format!("d{axis} = 0 {side} the window, taken as increasing")
        } else {
            format!("d{axis} = 0, not {side} the window, taken as decreasing")
        }
    };
    format!(
        "{how}: {axis}In = {}, {axis}Out = {}",
        num(first),
        num(last)
    )
}

/// How an exit parameter came about, with the special values of `d = 0`.
fn exit_text(axis: &str, d: f64, t: f64) -> String {
    let upper = axis.to_ascii_uppercase();
    if d != 0.0 {
        format!("tOut{upper} = {}", t_text(t))
    } else if t > 0.0 {
        format!("tOut{upper} = +inf (d{axis} = 0 inside the {axis} range: never leaves it)")
    } else {
        format!("tOut{upper} = -inf (d{axis} = 0 outside the {axis} range: left it already)")
    }
}

impl LiangBarskyPolygonStepper {
    #[allow(
        clippy::too_many_lines,
        reason = "one arm per step of the pseudocode reads best as one match"
    )]
    pub(super) fn narration(&self) -> String {
        let a = &self.current;
        let name = self.edge_name(self.edge);
        match self.last {
            Step::Start => format!(
                "Ready: clip the {} edges of the polygon against the window, one edge at a time.",
                self.n()
            ),
            Step::Direction => {
                let rect = &self.fixed.rect;
                format!(
                    "Edge {name} from {} to {}: {}; {}.",
                    point_text(a.start),
                    point_text(a.end),
                    direction_text("x", a.d.x, a.start.x > rect.xmax, a.x_in, a.x_out),
                    direction_text("y", a.d.y, a.start.y > rect.ymax, a.y_in, a.y_out)
                )
            }
            Step::Exits => format!(
                "Exits: {}, {}; tOut1 = {}, tOut2 = {}.",
                exit_text("x", a.d.x, a.t_out_x),
                exit_text("y", a.d.y, a.t_out_y),
                t_text(a.t_out1),
                t_text(a.t_out2)
            ),
            Step::Entries => match a.entry {
                Some(e) => format!(
                    "tOut2 = {} > 0, so the entries are needed: tInX = {}, tInY = {}; tIn1 = {}, \
                     tIn2 = {}.",
                    t_text(a.t_out2),
                    t_text(e.t_in_x),
                    t_text(e.t_in_y),
                    t_text(e.t_in1),
                    t_text(e.t_in2)
                ),
                None => format!(
                    "tOut2 = {} <= 0: the edge lies wholly in the corner region it entered before \
                     it started; nothing to output.",
                    t_text(a.t_out2)
                ),
            },
            Step::Decide => {
                let t_in2 = a.entry.map_or(f64::NAN, |e| e.t_in2);
                match a.decision {
                    Decision::Passes { .. } if a.t_out1 == f64::NEG_INFINITY => format!(
                        "tOut1 = -inf < tIn2 = {}: the line runs outside one of the window's \
                         ranges all along, so it has no visible part and passes no corner region \
                         between leaving and entering.",
                        t_text(t_in2)
                    ),
                    Decision::Passes { turning } => {
                        let then = if turning.is_some() {
                            "0 < tOut1 <= 1: the edge enters that region, so its corner is output"
                        } else {
                            "tOut1 is not in (0, 1]: this edge does not enter that region"
                        };
                        format!(
                            "tOut1 = {} < tIn2 = {}: no visible part; the line crosses a corner \
                             region between them. {then}.",
                            t_text(a.t_out1),
                            t_text(t_in2)
                        )
                    }
                    Decision::Visible { .. } => format!(
                        "tIn2 = {} <= tOut1 = {}, 0 < tOut1 and tIn2 <= 1: the edge has a visible \
                         part.",
                        t_text(t_in2),
                        t_text(a.t_out1)
                    ),
                    Decision::Misses | Decision::Beyond => format!(
                        "tIn2 = {} <= tOut1 = {}: the line meets the window, but not between t = 0 \
                         and t = 1 of this edge.",
                        t_text(t_in2),
                        t_text(a.t_out1)
                    ),
                }
            }
            Step::Output(_) => {
                let vertex = self.output.last().copied();
                let (at, kind) = vertex.map_or((a.end, VertexKind::End), |v| (v.at, v.kind));
                let why = match kind {
                    VertexKind::Turning => "the turning vertex (window corner)".to_owned(),
                    VertexKind::Entering => format!(
                        "the entering intersection, at t = tIn2 = {}",
                        t_text(a.entry.map_or(f64::NAN, |e| e.t_in2))
                    ),
                    VertexKind::Leaving => {
                        format!(
                            "the leaving intersection, at t = tOut1 = {}",
                            t_text(a.t_out1)
                        )
                    }
                    _ => format!(
                        "the edge's end P{}: tOut1 = {} >= 1, it is still inside there",
                        (self.edge + 1) % self.n() + 1,
                        t_text(a.t_out1)
                    ),
                };
                format!("Output Q{} = {}: {why}.", self.output.len(), point_text(at))
            }
            Step::Corner => match a.corner {
                Some(at) => format!(
                    "0 < tOut2 = {} <= 1: the edge enters the corner region beyond the window; \
                     output its corner Q{} = {}.",
                    t_text(a.t_out2),
                    self.output.len(),
                    point_text(at)
                ),
                None => format!(
                    "tOut2 = {} is not in (0, 1]: no corner region entered at tOut2 on this edge.",
                    t_text(a.t_out2)
                ),
            },
            Step::Finish | Step::Done => format!(
                "Done: the {} vertices output are the clipped polygon.",
                self.output.len()
            ),
        }
    }

    pub(super) fn edge_table(&self) -> Table {
        let shown = self.revealed();
        let rows_known = if shown == 0 { 0 } else { self.edge + 1 };
        let highlight = (shown > 0 && self.last != Step::Finish).then_some(self.edge);
        let (rows, highlight) = windowed_rows(rows_known, highlight, 6, |edge| {
            let (analysis, level, outputs): (EdgeAnalysis, u8, Vec<String>) = if edge == self.edge {
                let outputs = self.output[self.edge_output..]
                    .iter()
                    .map(|v| output_text(v.at, v.kind))
                    .collect();
                (self.current, shown, outputs)
            } else {
                let analysis = self.analyse(edge);
                let outputs = analysis
                    .outputs()
                    .map(|(at, kind)| output_text(at, kind))
                    .collect();
                (analysis, 5, outputs)
            };
            let entry = analysis.entry;
            let done = level == 5 || (level >= 3 && entry.is_none());
            let t = |need: u8, v: Option<f64>| match v {
                Some(v) if level >= need => t_text(v),
                None if level >= need => "-".to_owned(),
                _ => String::new(),
            };
            let output = if outputs.is_empty() && done {
                "-".to_owned()
            } else {
                outputs.join("; ")
            };
            vec![
                self.edge_name(edge),
                t(3, entry.map(|e| e.t_in1)),
                t(3, entry.map(|e| e.t_in2)),
                t(2, Some(analysis.t_out1)),
                t(2, Some(analysis.t_out2)),
                output,
            ]
        });
        Table {
            title: "Edges".to_owned(),
            columns: vec!["edge", "tIn1", "tIn2", "tOut1", "tOut2", "output"],
            rows,
            highlight,
        }
    }

    pub(super) fn output_table(&self) -> Table {
        let appended = matches!(self.last, Step::Output(_))
            || self.last == Step::Corner && self.current.corner.is_some();
        let highlight = (appended && !self.output.is_empty()).then(|| self.output.len() - 1);
        let (rows, highlight) = windowed_rows(self.output.len(), highlight, 3, |i| {
            let v = self.output[i];
            let kind = match v.kind {
                VertexKind::Entering | VertexKind::Leaving => {
                    format!("{} on {}", v.kind.name(), self.edge_name(v.edge))
                }
                VertexKind::End => format!("end vertex P{}", (v.edge + 1) % self.n() + 1),
                VertexKind::Turning | VertexKind::Corner => v.kind.name().to_owned(),
            };
            vec![format!("Q{}", i + 1), point_text(v.at), kind]
        });
        Table {
            title: "Output list".to_owned(),
            columns: vec!["", "vertex", "kind"],
            rows,
            highlight,
        }
    }
}

fn output_text(at: DVec2, kind: VertexKind) -> String {
    format!("{} {}", kind.name(), point_text(at))
}
