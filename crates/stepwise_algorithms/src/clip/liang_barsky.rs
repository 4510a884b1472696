//! Liang-Barsky line clipping against a rectangle (script 5.2.3, `Clip2D` and `CLIPt`).
//!
//! For an upright window every normal has one zero component, so each edge's `N.D` and
//! `N.(P0 - PE)` are a coordinate difference: `CLIPt(denom, num)` gets `denom = -N.D` (`dx`, `-dx`,
//! `dy`, `-dy`) and `num = N.(P0 - PE)` (`xmin - x0`, `x0 - xmax`, `ymin - y0`, `y0 - ymax`). A
//! positive `denom` is an entering cut, a negative one a leaving cut, zero a segment parallel to the
//! edge, which is outside when `num > 0`. Unlike Cyrus-Beck it stops at the first edge that empties
//! the interval, and it only computes the new endpoints that moved.

use std::rc::Rc;

use serde_json::Value;
use stepwise_core::{
    AlgorithmSpec, DVec2, InputError, Listing, Meta, Milestone, Role, Scene, StepEvent, StepInfo,
    Stepper, Table,
};

use super::cyrus_beck::{ParamEdge, ParametricPicture, param_class, parametric_scene};
use super::{AxisMark, LineClipInput, LineVerdict, Rect, line_output, num, point_text};

/// The registry entry.
pub struct LiangBarsky;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The deltas.
        Deltas => "dx = x1 - x0;  dy = y1 - y0",
        /// A segment of length zero.
        Point => "if dx == 0 and dy == 0 and P0 is inside:  visible (a point)",
        /// The whole segment.
        Init => "tE = 0; tL = 1",
        /// A `CLIPt` call for the next edge.
        Clip => "CLIPt(denom, num) for left (dx, xmin - x0), right (-dx, x0 - xmax), bottom (dy, ymin - y0), top (-dy, y0 - ymax):",
        /// An entering cut.
        Enter => "    denom > 0 (PE):  t = num / denom;  if t > tL: reject  elif t > tE: tE = t",
        /// A leaving cut.
        Leave => "    denom < 0 (PL):  t = num / denom;  if t < tE: reject  elif t < tL: tL = t",
        /// A parallel edge.
        Parallel => "    denom = 0 (parallel):  if num > 0: reject",
        /// Move the end to tL.
        MoveEnd => "visible:  if tL < 1:  P1 = P0 + tL (dx, dy)",
        /// Move the start to tE.
        MoveStart => "          if tE > 0:  P0 = P0 + tE (dx, dy)",
    }
}

/// The edges in the order `Clip2D` calls `CLIPt`.
const EDGE_NAMES: [&str; 4] = ["left", "right", "bottom", "top"];

#[derive(Debug)]
struct Fixed {
    rect: Rect,
    edges: Vec<ParamEdge>,
    from: DVec2,
    to: DVec2,
}

/// One `CLIPt` call.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Call {
    denom: f64,
    numerator: f64,
    t: Option<f64>,
    accepted: bool,
}

/// The state of a Liang-Barsky clip.
#[derive(Debug, Clone)]
pub struct LiangBarskyStepper {
    fixed: Rc<Fixed>,
    next: Line,
    calls: Vec<Call>,
    t_enter: f64,
    t_leave: f64,
    /// The clipped endpoints, as they are computed.
    p: [DVec2; 2],
    verdict: Option<bool>,
    last: Option<Line>,
}

impl LiangBarskyStepper {
    /// A stepper at step 0.
    pub fn new(rect: Rect, from: DVec2, to: DVec2) -> Self {
        let [lower_left, lower_right, upper_right, upper_left] = rect.corners();
        let edge = |name: &str, from: DVec2, to: DVec2, normal: DVec2| ParamEdge {
            name: name.to_owned(),
            from,
            to,
            normal,
        };
        let edges = vec![
            edge("left", upper_left, lower_left, DVec2::NEG_X),
            edge("right", lower_right, upper_right, DVec2::X),
            edge("bottom", lower_left, lower_right, DVec2::NEG_Y),
            edge("top", upper_right, upper_left, DVec2::Y),
        ];
        Self {
            fixed: Rc::new(Fixed {
                rect,
                edges,
                from,
                to,
            }),
            next: Line::Deltas,
            calls: Vec::new(),
            t_enter: 0.0,
            t_leave: 1.0,
            p: [from, to],
            verdict: None,
            last: None,
        }
    }

    fn d(&self) -> DVec2 {
        self.fixed.to - self.fixed.from
    }

    /// The arguments of the `CLIPt` call for edge `index`.
    fn arguments(&self, index: usize) -> (f64, f64) {
        let (rect, p0, d) = (&self.fixed.rect, self.fixed.from, self.d());
        match index {
            0 => (d.x, rect.xmin - p0.x),
            1 => (-d.x, p0.x - rect.xmax),
            2 => (d.y, rect.ymin - p0.y),
            _ => (-d.y, p0.y - rect.ymax),
        }
    }

    fn reject(&mut self, out: &mut Vec<LineVerdict>) {
        self.verdict = Some(false);
        out.push(LineVerdict { segment: None });
    }

    fn accept(&mut self, out: &mut Vec<LineVerdict>) {
        self.verdict = Some(true);
        out.push(LineVerdict {
            segment: Some(self.p),
        });
    }

    /// The endpoint update after the `CLIPt` calls (or after the end moved), `None` when none is
    /// left: accept.
    fn after_updates(&self, end_moved: bool) -> Option<Line> {
        if !end_moved && self.t_leave < 1.0 {
            Some(Line::MoveEnd)
        } else if self.t_enter > 0.0 {
            Some(Line::MoveStart)
        } else {
            None
        }
    }
}

impl Stepper for LiangBarskyStepper {
    type Item = LineVerdict;

    fn step(&mut self, out: &mut Vec<LineVerdict>) -> Option<StepEvent> {
        if self.verdict.is_some() {
            return None;
        }
        let line = self.next;
        let mut milestone = Milestone::Line;
        match line {
            Line::Deltas => self.next = Line::Point,
            Line::Point => {
                let d = self.d();
                if d == DVec2::ZERO && self.fixed.rect.contains(self.fixed.from) {
                    self.accept(out);
                    milestone = Milestone::Phase;
                } else {
                    self.next = Line::Init;
                }
            }
            Line::Init => self.next = Line::Clip,
            Line::Clip => {
                let (denom, numerator) = self.arguments(self.calls.len());
                self.calls.push(Call {
                    denom,
                    numerator,
                    t: None,
                    accepted: true,
                });
                self.next = if denom > 0.0 {
                    Line::Enter
                } else if denom < 0.0 {
                    Line::Leave
                } else {
                    Line::Parallel
                };
            }
            Line::Enter | Line::Leave | Line::Parallel => {
                let (t_enter, t_leave) = (self.t_enter, self.t_leave);
                let call = self.calls.last_mut()?;
                let t = call.numerator / call.denom;
                match line {
                    Line::Enter => {
                        call.t = Some(t);
                        if t > t_leave {
                            call.accepted = false;
                        } else if t > t_enter {
                            self.t_enter = t;
                        }
                    }
                    Line::Leave => {
                        call.t = Some(t);
                        if t < t_enter {
                            call.accepted = false;
                        } else if t < t_leave {
                            self.t_leave = t;
                        }
                    }
                    _ => call.accepted = call.numerator <= 0.0,
                }
                if call.accepted {
                    let next = if self.calls.len() < 4 {
                        Some(Line::Clip)
                    } else {
                        self.after_updates(false)
                    };
                    if let Some(next) = next {
                        self.next = next;
                    } else {
                        // No endpoint moves: accept on this step.
                        self.accept(out);
                        milestone = Milestone::Phase;
                    }
                } else {
                    self.reject(out);
                    milestone = Milestone::Phase;
                }
            }
            Line::MoveEnd => {
                self.p[1] = self.fixed.from + self.d() * self.t_leave;
                milestone = Milestone::Write;
                if let Some(next) = self.after_updates(true) {
                    self.next = next;
                } else {
                    self.accept(out);
                    milestone = Milestone::Phase;
                }
            }
            Line::MoveStart => {
                self.p[0] = self.fixed.from + self.d() * self.t_enter;
                self.accept(out);
                milestone = Milestone::Phase;
            }
        }
        self.last = Some(line);
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let fixed = &self.fixed;
        let call = self.calls.last();
        let edge = self
            .calls
            .len()
            .checked_sub(1)
            .map_or("-", |i| EDGE_NAMES[i]);
        let narration = match self.last {
            None => format!(
                "Clip {} -> {} against the window.",
                point_text(fixed.from),
                point_text(fixed.to)
            ),
            Some(Line::Deltas) => format!("dx = {}, dy = {}.", num(self.d().x), num(self.d().y)),
            Some(Line::Point) if self.verdict == Some(true) => {
                "The segment is a point inside the window: visible.".to_owned()
            }
            Some(Line::Point) if self.d() == DVec2::ZERO => {
                "The segment is a point outside the window; the CLIPt calls will reject it."
                    .to_owned()
            }
            Some(Line::Point) => "Not a point.".to_owned(),
            Some(Line::Init) => "Start with the whole segment: tE = 0, tL = 1.".to_owned(),
            Some(Line::Clip) => format!(
                "CLIPt for the {edge} edge: denom = {}, num = {}.",
                num(call.map_or(0.0, |c| c.denom)),
                num(call.map_or(0.0, |c| c.numerator))
            ),
            Some(line @ (Line::Enter | Line::Leave | Line::Parallel)) => {
                let t = call.and_then(|c| c.t).map_or_else(|| "-".to_owned(), num);
                let rejected = self.verdict == Some(false);
                match (line, rejected) {
                    (Line::Enter, true) => format!(
                        "denom > 0: entering at t = {t}, after tL = {}: reject.",
                        num(self.t_leave)
                    ),
                    (Line::Enter, false) => format!(
                        "denom > 0: entering at t = {t}; tE = {}.",
                        num(self.t_enter)
                    ),
                    (Line::Leave, true) => format!(
                        "denom < 0: leaving at t = {t}, before tE = {}: reject.",
                        num(self.t_enter)
                    ),
                    (Line::Leave, false) => {
                        format!("denom < 0: leaving at t = {t}; tL = {}.", num(self.t_leave))
                    }
                    (_, true) => format!(
                        "denom = 0: parallel to the {edge} edge, and num > 0 puts it outside: reject."
                    ),
                    (_, false) => format!(
                        "denom = 0: parallel to the {edge} edge, on its inner side: no cut."
                    ),
                }
            }
            Some(Line::MoveEnd) => format!(
                "tL = {} < 1: the end moves to P1 = {}.",
                num(self.t_leave),
                point_text(self.p[1])
            ),
            Some(Line::MoveStart) => format!(
                "tE = {} > 0: the start moves to P0 = {}.",
                num(self.t_enter),
                point_text(self.p[0])
            ),
        };
        let narration = if self.verdict == Some(true) && self.last != Some(Line::Point) {
            format!(
                "{narration} Visible: {} -> {}.",
                point_text(self.p[0]),
                point_text(self.p[1])
            )
        } else {
            narration
        };
        StepInfo::new(narration)
            .var("dx", self.d().x)
            .var("dy", self.d().y)
            .var("edge", edge)
            .var("denom", call.map_or(0.0, |c| c.denom))
            .var("num", call.map_or(0.0, |c| c.numerator))
            .var(
                "t",
                call.and_then(|c| c.t).map_or_else(|| "-".to_owned(), num),
            )
            .var("tE", self.t_enter)
            .var("tL", self.t_leave)
            .var("P0", point_text(self.p[0]))
            .var("P1", point_text(self.p[1]))
            .var(
                "visible",
                match self.verdict {
                    None => "?",
                    Some(true) => "true",
                    Some(false) => "false",
                },
            )
    }

    fn tables(&self) -> Vec<Table> {
        let rows = self
            .calls
            .iter()
            .enumerate()
            .map(|(index, call)| {
                // CLIPt's denom is -N.D.
                let class = param_class(-call.denom);
                vec![
                    EDGE_NAMES[index].to_owned(),
                    num(call.denom),
                    num(call.numerator),
                    call.t.map_or_else(|| "-".to_owned(), num),
                    class.to_owned(),
                    if call.accepted { "go on" } else { "reject" }.to_owned(),
                ]
            })
            .collect::<Vec<_>>();
        vec![Table {
            title: "CLIPt calls".to_owned(),
            columns: vec!["edge", "denom", "num", "t", "class", "result"],
            highlight: rows.len().checked_sub(1),
            rows,
        }]
    }

    fn scene(&self, _items: &[LineVerdict]) -> Scene {
        let fixed = &self.fixed;
        let current = self
            .calls
            .len()
            .checked_sub(1)
            .filter(|_| {
                matches!(
                    self.last,
                    Some(Line::Clip | Line::Enter | Line::Leave | Line::Parallel)
                )
            })
            .map(|i| &fixed.edges[i]);
        let marks = self
            .calls
            .iter()
            .enumerate()
            .filter_map(|(index, call)| {
                call.t.map(|t| AxisMark {
                    t,
                    label: format!("{} {}", EDGE_NAMES[index], param_class(-call.denom)),
                    role: if call.denom > 0.0 {
                        Role::Positive
                    } else {
                        Role::Negative
                    },
                })
            })
            .collect::<Vec<_>>();
        let corners = fixed.rect.corners();
        parametric_scene(&ParametricPicture {
            region: &corners,
            edges: &fixed.edges,
            current,
            cut: self
                .calls
                .last()
                .and_then(|c| c.t)
                .filter(|_| current.is_some()),
            from: fixed.from,
            to: fixed.to,
            t_enter: self.t_enter,
            t_leave: self.t_leave,
            verdict: self.verdict,
            marks: &marks,
        })
    }
}

impl AlgorithmSpec for LiangBarsky {
    type Input = LineClipInput;
    type Stepper = LiangBarskyStepper;

    const META: Meta = Meta {
        id: "clip.liang_barsky",
        title: "Liang-Barsky line clipping (CLIPt)",
        section: "5.2.3",
        chapter: crate::chapters::CLIPPING,
    };

    fn presets() -> Vec<(&'static str, LineClipInput)> {
        super::cohen_sutherland::presets::all()
    }

    fn example_input() -> LineClipInput {
        super::cohen_sutherland::presets::four_subdivisions()
    }

    fn listing(_input: &LineClipInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &LineClipInput) -> Result<LiangBarskyStepper, InputError> {
        let rect = input.window_only("Liang-Barsky")?;
        let (from, to) = input.endpoints()?;
        Ok(LiangBarskyStepper::new(rect, from, to))
    }

    fn output(_input: &LineClipInput, items: &[LineVerdict]) -> Value {
        line_output(items)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::clip::cohen_sutherland::presets;

    fn run(input: &LineClipInput) -> Option<[DVec2; 2]> {
        let mut stepper = LiangBarsky::stepper(input).expect("valid");
        let mut out = Vec::new();
        while stepper.step(&mut out).is_some() {}
        assert_eq!(out.len(), 1);
        out[0].segment
    }

    #[test]
    fn presets_agree_with_cohen_sutherland() {
        for (name, input) in presets::all() {
            let mut cs =
                crate::clip::cohen_sutherland::CohenSutherland::stepper(&input).expect("valid");
            let mut out = Vec::new();
            while cs.step(&mut out).is_some() {}
            let (a, b) = (run(&input), out[0].segment);
            match (a, b) {
                (Some([a0, a1]), Some([b0, b1])) => {
                    assert!(
                        (a0 - b0).length() < 1e-9 && (a1 - b1).length() < 1e-9,
                        "{name}"
                    );
                }
                (None, None) => {}
                _ => panic!("{name}: {a:?} vs {b:?}"),
            }
        }
    }

    #[test]
    fn a_point_outside_is_rejected_by_clipt() {
        let input = LineClipInput {
            window: Some([0.0, 0.0, 4.0, 4.0]),
            clip: None,
            from: [5.0, 1.0],
            to: [5.0, 1.0],
        };
        assert_eq!(run(&input), None);
    }
}
