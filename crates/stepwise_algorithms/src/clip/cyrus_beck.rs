//! Cyrus-Beck parametric line clipping against a convex polygon (script 5.2.3).
//!
//! The segment is `P(t) = P0 + t D` with `D = P1 - P0` and `t` in `[0, 1]`. Each clip edge `i` has an
//! outward normal `N_i` and a point `PE_i`; the segment meets the edge's line at
//! `t = N_i.(P0 - PE_i) / -N_i.D`. The sign of `N_i.D` says whether the segment enters there (PE,
//! `N_i.D < 0`) or leaves (PL, `N_i.D > 0`); the visible part runs from the largest entering `tE` to
//! the smallest leaving `tL`, and is empty when `tE > tL`.
//!
//! The script's pseudocode skips edges parallel to the segment; a segment parallel to an edge and
//! beyond it would then be accepted. Stepwise rejects it there, as the script's `CLIPt` does (see
//! `docs/errata.md`).

use std::rc::Rc;

use serde_json::Value;
use stepwise_core::{
    AlgorithmSpec, Anchor, DVec2, InputError, Listing, Meta, Milestone, Role, Scene, Shape,
    StepEvent, StepInfo, Stepper, Table,
};

use super::{
    AxisMark, ConvexPolygon, LineClipInput, LineVerdict, draw_outline, line_output, num,
    parameter_axis, point_text, view_around,
};

/// The registry entry.
pub struct CyrusBeck;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The direction and every edge's normal.
        Normals => "D = P1 - P0;  for every clip edge i: outward normal N[i], a point PE[i] on it",
        /// A segment of length zero.
        Point => "if D == 0:  the segment is a point: visible iff inside every edge",
        /// The whole segment.
        Init => "tE = 0; tL = 1",
        /// The edge loop: N.D and N.(P0 - PE).
        Edge => "for each clip edge i:",
        /// A parallel edge.
        Parallel => "    if N[i].D == 0 (parallel):  reject if N[i].(P0 - PE[i]) > 0  -- script: ignored",
        /// The parameter of the cut.
        Cut => "    t = N[i].(P0 - PE[i]) / -N[i].D",
        /// An entering cut raises tE.
        Enter => "    if N[i].D < 0 (PE, entering):  tE = max(tE, t)",
        /// A leaving cut lowers tL.
        Leave => "    if N[i].D > 0 (PL, leaving):   tL = min(tL, t)",
        /// The reject test.
        Reject => "if tE > tL:  reject",
        /// Accept the visible part.
        Accept => "else:  accept P(tE) .. P(tL)",
    }
}

/// One clip edge with the values the algorithm computes for it.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ParamEdge {
    /// Name shown in the table and beside the edge.
    pub name: String,
    /// Start and end of the edge.
    pub from: DVec2,
    /// End of the edge.
    pub to: DVec2,
    /// Outward normal.
    pub normal: DVec2,
}

impl ParamEdge {
    fn midpoint(&self) -> DVec2 {
        (self.from + self.to) * 0.5
    }
}

#[derive(Debug)]
struct Fixed {
    clip: ConvexPolygon,
    edges: Vec<ParamEdge>,
    from: DVec2,
    to: DVec2,
}

/// What was found for an edge.
#[derive(Debug, Clone, Copy, PartialEq)]
struct EdgeResult {
    n_dot_d: f64,
    numerator: f64,
    t: Option<f64>,
}

/// The state of a Cyrus-Beck clip.
#[derive(Debug, Clone)]
pub struct CyrusBeckStepper {
    fixed: Rc<Fixed>,
    /// The next line to execute.
    next: Line,
    /// The edge being handled.
    edge: usize,
    results: Vec<EdgeResult>,
    t_enter: f64,
    t_leave: f64,
    verdict: Option<bool>,
    last: Option<Line>,
}

/// Outward normals of a counter-clockwise polygon's edges, named `e1`, `e2`, ... or, for a window,
/// by side.
fn param_edges(clip: &ConvexPolygon, window: bool) -> Vec<ParamEdge> {
    const SIDES: [&str; 4] = ["bottom", "right", "top", "left"];
    clip.edges()
        .enumerate()
        .map(|(index, (from, to))| {
            let d = to - from;
            ParamEdge {
                name: if window {
                    SIDES[index].to_owned()
                } else {
                    format!("e{}", index + 1)
                },
                from,
                to,
                // Left of travel is inside for a counter-clockwise polygon, so outward is right.
                normal: DVec2::new(d.y, -d.x),
            }
        })
        .collect()
}

impl CyrusBeckStepper {
    /// A stepper at step 0; `window` names the edges bottom, right, top, left.
    pub fn new(clip: ConvexPolygon, window: bool, from: DVec2, to: DVec2) -> Self {
        let edges = param_edges(&clip, window);
        Self {
            fixed: Rc::new(Fixed {
                clip,
                edges,
                from,
                to,
            }),
            next: Line::Normals,
            edge: 0,
            results: Vec::new(),
            t_enter: 0.0,
            t_leave: 1.0,
            verdict: None,
            last: None,
        }
    }

    fn d(&self) -> DVec2 {
        self.fixed.to - self.fixed.from
    }

    fn at(&self, t: f64) -> DVec2 {
        self.fixed.from + self.d() * t
    }

    fn decide(&mut self, out: &mut Vec<LineVerdict>, accepted: bool) {
        self.verdict = Some(accepted);
        let segment = accepted.then(|| [self.at(self.t_enter), self.at(self.t_leave)]);
        out.push(LineVerdict { segment });
    }

    fn current(&self) -> Option<&EdgeResult> {
        self.results.last()
    }
}

impl Stepper for CyrusBeckStepper {
    type Item = LineVerdict;

    fn step(&mut self, out: &mut Vec<LineVerdict>) -> Option<StepEvent> {
        if self.verdict.is_some() {
            return None;
        }
        let line = self.next;
        let mut milestone = Milestone::Line;
        match line {
            Line::Normals => self.next = Line::Point,
            Line::Point => {
                if self.d() == DVec2::ZERO {
                    let inside = self.fixed.clip.contains(self.fixed.from);
                    self.decide(out, inside);
                    milestone = Milestone::Phase;
                } else {
                    self.next = Line::Init;
                }
            }
            Line::Init => self.next = Line::Edge,
            Line::Edge => {
                let edge = &self.fixed.edges[self.edge];
                let n_dot_d = edge.normal.dot(self.d());
                let numerator = edge.normal.dot(self.fixed.from - edge.from);
                self.results.push(EdgeResult {
                    n_dot_d,
                    numerator,
                    t: None,
                });
                self.next = if n_dot_d == 0.0 {
                    Line::Parallel
                } else {
                    Line::Cut
                };
            }
            Line::Parallel => {
                if self.current().is_some_and(|r| r.numerator > 0.0) {
                    self.decide(out, false);
                    milestone = Milestone::Phase;
                } else {
                    self.edge += 1;
                    self.next = if self.edge < self.fixed.edges.len() {
                        Line::Edge
                    } else {
                        Line::Reject
                    };
                }
            }
            Line::Cut => {
                if let Some(result) = self.results.last_mut() {
                    result.t = Some(result.numerator / -result.n_dot_d);
                    self.next = if result.n_dot_d < 0.0 {
                        Line::Enter
                    } else {
                        Line::Leave
                    };
                }
            }
            Line::Enter | Line::Leave => {
                let t = self.current().and_then(|r| r.t).unwrap_or(0.0);
                if line == Line::Enter {
                    self.t_enter = self.t_enter.max(t);
                } else {
                    self.t_leave = self.t_leave.min(t);
                }
                self.edge += 1;
                self.next = if self.edge < self.fixed.edges.len() {
                    Line::Edge
                } else {
                    Line::Reject
                };
            }
            Line::Reject => {
                if self.t_enter > self.t_leave {
                    self.decide(out, false);
                    milestone = Milestone::Phase;
                } else {
                    self.next = Line::Accept;
                }
            }
            Line::Accept => {
                self.decide(out, true);
                milestone = Milestone::Phase;
            }
        }
        self.last = Some(line);
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let fixed = &self.fixed;
        let edge = self.results.len().checked_sub(1).map(|i| &fixed.edges[i]);
        let edge_name = edge.map_or("?", |e| e.name.as_str());
        let result = self.current();
        let narration = match self.last {
            None => format!(
                "Clip {} -> {} against a convex polygon of {} edges.",
                point_text(fixed.from),
                point_text(fixed.to),
                fixed.edges.len()
            ),
            Some(Line::Normals) => format!(
                "D = P1 - P0 = {}; each edge's outward normal points away from the polygon.",
                point_text(self.d())
            ),
            Some(Line::Point) if self.verdict == Some(true) => {
                "D = 0: the segment is a point inside every edge, so it is visible.".to_owned()
            }
            Some(Line::Point) if self.verdict == Some(false) => {
                "D = 0: the segment is a point outside an edge, so it is invisible.".to_owned()
            }
            Some(Line::Point) => "D is not zero: a proper segment.".to_owned(),
            Some(Line::Init) => "Start with the whole segment: tE = 0, tL = 1.".to_owned(),
            Some(Line::Edge) => format!(
                "Edge {edge_name}: N = {}, N.D = {}, N.(P0 - PE) = {}.",
                point_text(edge.map_or(DVec2::ZERO, |e| e.normal)),
                num(result.map_or(0.0, |r| r.n_dot_d)),
                num(result.map_or(0.0, |r| r.numerator)),
            ),
            Some(Line::Parallel) if self.verdict == Some(false) => {
                format!("Parallel to {edge_name} and on its outer side (N.(P0 - PE) > 0): reject.")
            }
            Some(Line::Parallel) => {
                format!("Parallel to {edge_name} but on its inner side: no cut, next edge.")
            }
            Some(Line::Cut) => {
                let class = if result.is_some_and(|r| r.n_dot_d < 0.0) {
                    "N.D < 0, so the segment enters here (PE)"
                } else {
                    "N.D > 0, so the segment leaves here (PL)"
                };
                format!(
                    "t = {} / {} = {}: {class}.",
                    num(result.map_or(0.0, |r| r.numerator)),
                    num(result.map_or(0.0, |r| -r.n_dot_d)),
                    num(result.and_then(|r| r.t).unwrap_or(0.0))
                )
            }
            Some(Line::Enter) => format!("tE = max(tE, t) = {}.", num(self.t_enter)),
            Some(Line::Leave) => format!("tL = min(tL, t) = {}.", num(self.t_leave)),
            Some(Line::Reject) if self.verdict == Some(false) => format!(
                "tE = {} > tL = {}: the segment leaves before it enters. Reject.",
                num(self.t_enter),
                num(self.t_leave)
            ),
            Some(Line::Reject) => format!(
                "tE = {} <= tL = {}: a part is visible.",
                num(self.t_enter),
                num(self.t_leave)
            ),
            Some(Line::Accept) => format!(
                "Accept P(tE) = {} .. P(tL) = {}.",
                point_text(self.at(self.t_enter)),
                point_text(self.at(self.t_leave))
            ),
        };
        StepInfo::new(narration)
            .var("D", point_text(self.d()))
            .var("edge", edge_name)
            .var(
                "N",
                edge.map_or_else(|| "-".to_owned(), |e| point_text(e.normal)),
            )
            .var("N.D", result.map_or(0.0, |r| r.n_dot_d))
            .var("N.(P0 - PE)", result.map_or(0.0, |r| r.numerator))
            .var(
                "t",
                result.and_then(|r| r.t).map_or_else(|| "-".to_owned(), num),
            )
            .var("tE", self.t_enter)
            .var("tL", self.t_leave)
            .var(
                "result",
                match self.verdict {
                    None => "?",
                    Some(true) => "accepted",
                    Some(false) => "rejected",
                },
            )
    }

    fn tables(&self) -> Vec<Table> {
        let rows = self
            .results
            .iter()
            .zip(&self.fixed.edges)
            .map(|(result, edge)| {
                vec![
                    edge.name.clone(),
                    point_text(edge.normal),
                    num(result.n_dot_d),
                    param_class(result.n_dot_d).to_owned(),
                    result.t.map_or_else(|| "-".to_owned(), num),
                ]
            })
            .collect::<Vec<_>>();
        vec![Table {
            title: "Clip edges".to_owned(),
            columns: vec!["edge", "N", "N.D", "class", "t"],
            highlight: rows.len().checked_sub(1),
            rows,
        }]
    }

    fn scene(&self, _items: &[LineVerdict]) -> Scene {
        let fixed = &self.fixed;
        let current = self
            .results
            .len()
            .checked_sub(1)
            .filter(|_| {
                matches!(
                    self.last,
                    Some(Line::Edge | Line::Parallel | Line::Cut | Line::Enter | Line::Leave)
                )
            })
            .map(|i| &fixed.edges[i]);
        let marks = self
            .results
            .iter()
            .zip(&fixed.edges)
            .filter_map(|(result, edge)| {
                result.t.map(|t| AxisMark {
                    t,
                    label: format!("{} {}", edge.name, param_class(result.n_dot_d)),
                    role: if result.n_dot_d < 0.0 {
                        Role::Positive
                    } else {
                        Role::Negative
                    },
                })
            })
            .collect::<Vec<_>>();
        parametric_scene(&ParametricPicture {
            region: &fixed.clip.vertices,
            edges: &fixed.edges,
            current,
            cut: self
                .current()
                .and_then(|r| r.t)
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

/// PE, PL or parallel from the sign of N.D.
pub(crate) fn param_class(n_dot_d: f64) -> &'static str {
    if n_dot_d < 0.0 {
        "PE"
    } else if n_dot_d > 0.0 {
        "PL"
    } else {
        "parallel"
    }
}

/// What a parametric clipper shows.
pub(crate) struct ParametricPicture<'a> {
    /// The clip region's vertices.
    pub region: &'a [DVec2],
    /// Its edges with normals.
    pub edges: &'a [ParamEdge],
    /// The edge being handled.
    pub current: Option<&'a ParamEdge>,
    /// Where the segment meets the current edge's line, as a parameter.
    pub cut: Option<f64>,
    /// The segment.
    pub from: DVec2,
    /// The segment's end.
    pub to: DVec2,
    /// The entering parameter so far.
    pub t_enter: f64,
    /// The leaving parameter so far.
    pub t_leave: f64,
    /// The decision, once made.
    pub verdict: Option<bool>,
    /// The t values found, for the axis.
    pub marks: &'a [AxisMark],
}

/// The picture of a parametric clipper: the region with edge names, the segment, the current edge
/// with its outward normal and cut, the visible part `[tE, tL]`, and the parameter axis below.
pub(crate) fn parametric_scene(picture: &ParametricPicture<'_>) -> Scene {
    let p = picture;
    let area = view_around(p.region.iter().copied().chain([p.from, p.to]));
    let mut scene = Scene::new(area);
    draw_outline(&mut scene, p.region, Role::Ideal, false);
    let scale = area.size().max_element();
    for edge in p.edges {
        let outward = edge.normal.normalize_or_zero() * scale * 0.04;
        scene.text(
            edge.midpoint() + outward,
            &edge.name,
            Anchor::Center,
            Role::Guide,
        );
    }
    if let Some(edge) = p.current {
        let direction = (edge.to - edge.from).normalize_or_zero() * scale * 2.0;
        scene.dashed(edge.from - direction, edge.to + direction, Role::Positive);
        scene.segment(edge.from, edge.to, Role::Positive);
        let normal = edge.normal.normalize_or_zero() * scale * 0.08;
        scene.push(Shape::Arrow {
            from: edge.midpoint(),
            to: edge.midpoint() + normal,
            role: Role::Positive,
        });
        scene.text(
            edge.midpoint() + normal * 1.4,
            "N",
            Anchor::Center,
            Role::Positive,
        );
    }
    scene.dashed(p.from, p.to, Role::Guide);
    let at = |t: f64| p.from + (p.to - p.from) * t;
    let visible = p.t_enter <= p.t_leave && p.verdict != Some(false);
    if visible {
        let role = if p.verdict == Some(true) {
            Role::Chosen
        } else {
            Role::Current
        };
        scene.segment(at(p.t_enter), at(p.t_leave), role);
    }
    scene.point(p.from, "P0", Role::Current);
    scene.point(p.to, "P1", Role::Current);
    if p.from != p.to {
        scene.push(Shape::Arrow {
            from: at(0.45),
            to: at(0.55),
            role: Role::Current,
        });
        // The ends of the visible part, unless they are still P0 and P1 (already labelled).
        if visible && p.t_enter > 0.0 {
            scene.point(
                at(p.t_enter),
                format!("P(tE) tE = {}", num(p.t_enter)),
                Role::Chosen,
            );
        }
        if visible && p.t_leave < 1.0 {
            scene.point(
                at(p.t_leave),
                format!("P(tL) tL = {}", num(p.t_leave)),
                Role::Chosen,
            );
        }
    }
    if let Some(t) = p.cut {
        scene.point(at(t), format!("t = {}", num(t)), Role::Midpoint);
    }
    let mut marks = p.marks.to_vec();
    marks.push(AxisMark {
        t: p.t_enter,
        label: "tE".to_owned(),
        role: Role::Chosen,
    });
    marks.push(AxisMark {
        t: p.t_leave,
        label: "tL".to_owned(),
        role: Role::Chosen,
    });
    parameter_axis(&mut scene, area, &marks, Some((p.t_enter, p.t_leave)));
    scene
}

impl AlgorithmSpec for CyrusBeck {
    type Input = LineClipInput;
    type Stepper = CyrusBeckStepper;

    const META: Meta = Meta {
        id: "clip.cyrus_beck",
        title: "Cyrus-Beck parametric line clipping",
        section: "5.2.3",
        chapter: crate::chapters::CLIPPING,
    };

    fn presets() -> Vec<(&'static str, LineClipInput)> {
        let mut all = presets::all();
        all.extend(super::cohen_sutherland::presets::all());
        all
    }

    fn example_input() -> LineClipInput {
        presets::hexagon()
    }

    fn listing(_input: &LineClipInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &LineClipInput) -> Result<CyrusBeckStepper, InputError> {
        let clip = input.convex()?;
        let (from, to) = input.endpoints()?;
        Ok(CyrusBeckStepper::new(
            clip,
            input.window.is_some(),
            from,
            to,
        ))
    }

    fn output(_input: &LineClipInput, items: &[LineVerdict]) -> Value {
        line_output(items)
    }
}

/// Inputs that show the cases.
pub mod presets {
    use super::LineClipInput;

    /// A convex hexagon, counter-clockwise.
    pub const HEXAGON: [[f64; 2]; 6] = [
        [2.0, 0.0],
        [9.0, 0.0],
        [12.0, 4.0],
        [9.0, 9.0],
        [3.0, 9.0],
        [0.0, 4.0],
    ];

    fn hexagon_line(from: [f64; 2], to: [f64; 2]) -> LineClipInput {
        LineClipInput {
            window: None,
            clip: Some(HEXAGON.to_vec()),
            from,
            to,
        }
    }

    /// A segment crossing the hexagon: two entering and two leaving cuts.
    pub fn hexagon() -> LineClipInput {
        hexagon_line([-2.0, 1.0], [13.0, 8.0])
    }

    /// A segment that misses a corner: tE > tL.
    pub fn missed_corner() -> LineClipInput {
        hexagon_line([8.0, 11.0], [14.0, 5.0])
    }

    /// A segment parallel to the top edge, above it.
    pub fn parallel_outside() -> LineClipInput {
        hexagon_line([1.0, 10.0], [11.0, 10.0])
    }

    /// A point inside.
    pub fn point_inside() -> LineClipInput {
        hexagon_line([5.0, 5.0], [5.0, 5.0])
    }

    /// Every preset with a name for the app.
    pub fn all() -> Vec<(&'static str, LineClipInput)> {
        vec![
            ("through the hexagon", hexagon()),
            ("misses a corner", missed_corner()),
            ("parallel, outside", parallel_outside()),
            ("a point", point_inside()),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(input: &LineClipInput) -> Option<[DVec2; 2]> {
        let mut stepper = CyrusBeck::stepper(input).expect("valid");
        let mut out = Vec::new();
        while stepper.step(&mut out).is_some() {}
        out[0].segment
    }

    #[test]
    fn presets_give_their_cases() {
        let [a, b] = run(&presets::hexagon()).expect("accepted");
        assert!(a.x > 0.0 && b.x < 12.0, "{a} {b}");
        assert_eq!(run(&presets::missed_corner()), None);
        assert_eq!(run(&presets::parallel_outside()), None);
        assert_eq!(
            run(&presets::point_inside()),
            Some([DVec2::new(5.0, 5.0); 2])
        );
    }

    #[test]
    fn a_window_is_a_rectangle_with_named_sides() {
        let input = LineClipInput {
            window: Some([0.0, 0.0, 4.0, 4.0]),
            clip: None,
            from: [-2.0, 2.0],
            to: [6.0, 2.0],
        };
        let stepper = CyrusBeck::stepper(&input).expect("valid");
        let names: Vec<&str> = stepper
            .fixed
            .edges
            .iter()
            .map(|e| e.name.as_str())
            .collect();
        assert_eq!(names, ["bottom", "right", "top", "left"]);
        assert_eq!(
            run(&input),
            Some([DVec2::new(0.0, 2.0), DVec2::new(4.0, 2.0)])
        );
    }
}
