//! Cohen-Sutherland line clipping (script 5.2.2): outcodes, trivial accept and reject, subdivision.
//!
//! Each endpoint gets a 4-bit code, one bit per window edge it lies beyond (top, bottom, right, left,
//! written in that order, so `1001` is above and to the left). Both codes zero: the segment is inside.
//! A common bit: both endpoints lie beyond the same edge, so the segment is outside. Otherwise an
//! outside endpoint moves to the segment's intersection with the line of an edge it lies beyond,
//! taking the bits in the fixed order top, bottom, right, left, and the tests repeat. A segment can
//! need up to four subdivisions, some of them (as the script notes) computing intersections that end
//! up outside the window.

use std::rc::Rc;

use serde_json::Value;
use stepwise_core::{
    AlgorithmSpec, Anchor, DVec2, InputError, Listing, Meta, Milestone, Role, Scene, StepEvent,
    StepInfo, Stepper, Table,
};

use super::{
    LineClipInput, LineVerdict, Rect, draw_rect, draw_regions, line_output, point_text, view_around,
};

/// The registry entry.
pub struct CohenSutherland;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// P0's outcode.
        Code0 => "code0 = outcode(P0)       -- bits: top bottom right left",
        /// P1's outcode.
        Code1 => "code1 = outcode(P1)",
        /// The trivial accept.
        Accept => "if (code0 | code1) == 0:  accept P0 P1, stop   -- inside",
        /// The trivial reject.
        Reject => "if (code0 & code1) != 0:  reject, stop         -- outside",
        /// Choose the endpoint outside.
        Choose => "out = code0 if code0 != 0 else code1",
        /// Intersect with the top edge.
        Top => "if out has TOP:     I = (x0 + (x1 - x0)(ymax - y0)/(y1 - y0), ymax)",
        /// Intersect with the bottom edge.
        Bottom => "elif out has BOTTOM: I = (x0 + (x1 - x0)(ymin - y0)/(y1 - y0), ymin)",
        /// Intersect with the right edge.
        Right => "elif out has RIGHT:  I = (xmax, y0 + (y1 - y0)(xmax - x0)/(x1 - x0))",
        /// Intersect with the left edge.
        Left => "elif out has LEFT:   I = (xmin, y0 + (y1 - y0)(xmin - x0)/(x1 - x0))",
        /// Move the endpoint to the intersection.
        Move => "move that endpoint to I, recompute its code; repeat from line 3",
    }
}

/// Outcode bits, valued as in the script's C code.
const TOP: u8 = 8;
const BOTTOM: u8 = 4;
const RIGHT: u8 = 2;
const LEFT: u8 = 1;

/// The edges in the order their bits are tested.
const EDGES: [(u8, &str); 4] = [
    (TOP, "top"),
    (BOTTOM, "bottom"),
    (RIGHT, "right"),
    (LEFT, "left"),
];

/// The outcode of a point: a bit per edge of the window it lies strictly beyond.
pub fn outcode(rect: &Rect, p: DVec2) -> u8 {
    let mut code = 0;
    if p.y > rect.ymax {
        code |= TOP;
    } else if p.y < rect.ymin {
        code |= BOTTOM;
    }
    if p.x > rect.xmax {
        code |= RIGHT;
    } else if p.x < rect.xmin {
        code |= LEFT;
    }
    code
}

/// A code as four binary digits, top bit first.
pub fn code_text(code: u8) -> String {
    format!("{code:04b}")
}

/// A code with the edges its bits name, e.g. `1001 (top, left)`.
fn code_words(code: u8) -> String {
    let names: Vec<&str> = EDGES
        .iter()
        .filter(|(bit, _)| code & bit != 0)
        .map(|(_, name)| *name)
        .collect();
    if names.is_empty() {
        format!("{} (inside)", code_text(code))
    } else {
        format!("{} ({})", code_text(code), names.join(", "))
    }
}

#[derive(Debug)]
struct Fixed {
    rect: Rect,
    from: DVec2,
    to: DVec2,
}

/// What the stepper does next.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Code0,
    Code1,
    AcceptTest,
    RejectTest,
    Choose,
    Intersect,
    Move,
    Done,
}

/// One row of the code table: the segment as it stood at a test.
#[derive(Debug, Clone, PartialEq)]
struct Row {
    names: [String; 2],
    codes: [u8; 2],
}

/// The state of a Cohen-Sutherland clip.
#[derive(Debug, Clone)]
pub struct CohenSutherlandStepper {
    fixed: Rc<Fixed>,
    /// The current endpoints.
    p: [DVec2; 2],
    /// Their names (`P0`, `P1`, then `I1`, `I2`, ... as they move).
    names: [String; 2],
    code: [Option<u8>; 2],
    next: Next,
    /// The endpoint being moved.
    out: Option<usize>,
    /// The bit whose edge the intersection is with.
    edge: Option<u8>,
    intersection: Option<DVec2>,
    /// Pieces cut off so far.
    removed: Vec<[DVec2; 2]>,
    rows: Vec<Row>,
    verdict: Option<bool>,
    last: Option<Line>,
}

impl CohenSutherlandStepper {
    /// A stepper at step 0.
    pub fn new(rect: Rect, from: DVec2, to: DVec2) -> Self {
        Self {
            fixed: Rc::new(Fixed { rect, from, to }),
            p: [from, to],
            names: ["P0".to_owned(), "P1".to_owned()],
            code: [None, None],
            next: Next::Code0,
            out: None,
            edge: None,
            intersection: None,
            removed: Vec::new(),
            rows: Vec::new(),
            verdict: None,
            last: None,
        }
    }

    fn codes(&self) -> [u8; 2] {
        [self.code[0].unwrap_or(0), self.code[1].unwrap_or(0)]
    }

    fn push_row(&mut self) {
        self.rows.push(Row {
            names: self.names.clone(),
            codes: self.codes(),
        });
    }

    /// The intersection of the current segment with the line of the edge of `bit`.
    fn intersect(&self, bit: u8) -> DVec2 {
        let rect = &self.fixed.rect;
        let [p0, p1] = self.p;
        match bit {
            TOP => DVec2::new(
                p0.x + (p1.x - p0.x) * (rect.ymax - p0.y) / (p1.y - p0.y),
                rect.ymax,
            ),
            BOTTOM => DVec2::new(
                p0.x + (p1.x - p0.x) * (rect.ymin - p0.y) / (p1.y - p0.y),
                rect.ymin,
            ),
            RIGHT => DVec2::new(
                rect.xmax,
                p0.y + (p1.y - p0.y) * (rect.xmax - p0.x) / (p1.x - p0.x),
            ),
            _ => DVec2::new(
                rect.xmin,
                p0.y + (p1.y - p0.y) * (rect.xmin - p0.x) / (p1.x - p0.x),
            ),
        }
    }

    fn edge_name(bit: u8) -> &'static str {
        EDGES
            .iter()
            .find(|(b, _)| *b == bit)
            .map_or("?", |(_, name)| name)
    }
}

impl Stepper for CohenSutherlandStepper {
    type Item = LineVerdict;

    fn step(&mut self, out: &mut Vec<LineVerdict>) -> Option<StepEvent> {
        let rect = self.fixed.rect;
        let (line, milestone) = match self.next {
            Next::Done => return None,
            Next::Code0 => {
                self.code[0] = Some(outcode(&rect, self.p[0]));
                self.next = Next::Code1;
                (Line::Code0, Milestone::Line)
            }
            Next::Code1 => {
                self.code[1] = Some(outcode(&rect, self.p[1]));
                self.push_row();
                self.next = Next::AcceptTest;
                (Line::Code1, Milestone::Line)
            }
            Next::AcceptTest => {
                let [c0, c1] = self.codes();
                if c0 | c1 == 0 {
                    self.verdict = Some(true);
                    self.next = Next::Done;
                    out.push(LineVerdict {
                        segment: Some(self.p),
                    });
                    (Line::Accept, Milestone::Phase)
                } else {
                    self.next = Next::RejectTest;
                    (Line::Accept, Milestone::Line)
                }
            }
            Next::RejectTest => {
                let [c0, c1] = self.codes();
                if c0 & c1 != 0 {
                    self.verdict = Some(false);
                    self.next = Next::Done;
                    out.push(LineVerdict { segment: None });
                    (Line::Reject, Milestone::Phase)
                } else {
                    self.next = Next::Choose;
                    (Line::Reject, Milestone::Line)
                }
            }
            Next::Choose => {
                self.out = Some(usize::from(self.codes()[0] == 0));
                self.intersection = None;
                self.edge = None;
                self.next = Next::Intersect;
                (Line::Choose, Milestone::Line)
            }
            Next::Intersect => {
                let index = self.out.unwrap_or(0);
                let code = self.codes()[index];
                let (position, bit) = EDGES
                    .iter()
                    .enumerate()
                    .find(|(_, (bit, _))| code & bit != 0)
                    .map_or((3, LEFT), |(position, (bit, _))| (position, *bit));
                self.edge = Some(bit);
                self.intersection = Some(self.intersect(bit));
                self.next = Next::Move;
                (
                    [Line::Top, Line::Bottom, Line::Right, Line::Left][position],
                    Milestone::Line,
                )
            }
            Next::Move => {
                let index = self.out.unwrap_or(0);
                let at = self.intersection.unwrap_or(self.p[index]);
                let piece = if index == 0 {
                    [self.p[0], at]
                } else {
                    [at, self.p[1]]
                };
                self.removed.push(piece);
                self.p[index] = at;
                self.code[index] = Some(outcode(&rect, at));
                self.names[index] = format!("I{}", self.removed.len());
                self.push_row();
                self.next = Next::AcceptTest;
                (Line::Move, Milestone::Write)
            }
        };
        self.last = Some(line);
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let [c0, c1] = self.codes();
        let narration = match self.last {
            None => format!(
                "Clip {} -> {} against the window.",
                point_text(self.p[0]),
                point_text(self.p[1])
            ),
            Some(Line::Code0) => format!(
                "{} = {}: code0 = {}.",
                self.names[0],
                point_text(self.p[0]),
                code_words(c0)
            ),
            Some(Line::Code1) => format!(
                "{} = {}: code1 = {}.",
                self.names[1],
                point_text(self.p[1]),
                code_words(c1)
            ),
            Some(Line::Accept) if self.verdict == Some(true) => format!(
                "code0 | code1 = 0000: both endpoints are inside. Accept {} -> {}.",
                point_text(self.p[0]),
                point_text(self.p[1])
            ),
            Some(Line::Accept) => {
                format!("code0 | code1 = {}: not both inside.", code_text(c0 | c1))
            }
            Some(Line::Reject) if self.verdict == Some(false) => format!(
                "code0 & code1 = {}: both endpoints lie beyond the same edge. Reject.",
                code_text(c0 & c1)
            ),
            Some(Line::Reject) => {
                "code0 & code1 = 0000: no edge has both endpoints beyond it, so subdivide."
                    .to_owned()
            }
            Some(Line::Choose) => {
                let index = self.out.unwrap_or(0);
                format!(
                    "{} is outside (code {}): it will move.",
                    self.names[index],
                    code_text(self.codes()[index])
                )
            }
            Some(Line::Move) => {
                let index = self.out.unwrap_or(0);
                format!(
                    "Cut off the piece beyond the {} edge; {} = {} has code {}.",
                    self.edge.map_or("?", Self::edge_name),
                    self.names[index],
                    point_text(self.p[index]),
                    code_words(self.codes()[index])
                )
            }
            Some(_) => {
                let at = self.intersection.unwrap_or_default();
                format!(
                    "The highest bit set is {}: the segment meets the {} edge's line at {}, whose code is {}.",
                    self.edge.map_or("?", Self::edge_name).to_ascii_uppercase(),
                    self.edge.map_or("?", Self::edge_name),
                    point_text(at),
                    code_words(outcode(&self.fixed.rect, at))
                )
            }
        };
        let code_var = |code: Option<u8>| code.map_or_else(|| "?".to_owned(), code_words);
        let mut info = StepInfo::new(narration)
            .var("P0", format!("{} {}", self.names[0], point_text(self.p[0])))
            .var("P1", format!("{} {}", self.names[1], point_text(self.p[1])))
            .var("code0", code_var(self.code[0]))
            .var("code1", code_var(self.code[1]));
        if self.code[1].is_some() {
            info = info
                .var("code0 | code1", code_text(c0 | c1))
                .var("code0 & code1", code_text(c0 & c1));
        }
        info.var(
            "out",
            self.out
                .map_or_else(|| "-".to_owned(), |i| self.names[i].clone()),
        )
        .var(
            "I",
            self.intersection.map_or_else(|| "-".to_owned(), point_text),
        )
        .var("subdivisions", self.removed.len() as i64)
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
            .rows
            .iter()
            .map(|row| {
                vec![
                    format!("{} -> {}", row.names[0], row.names[1]),
                    code_text(row.codes[0]),
                    code_text(row.codes[1]),
                    code_text(row.codes[0] & row.codes[1]),
                    code_text(row.codes[0] | row.codes[1]),
                ]
            })
            .collect::<Vec<_>>();
        let highlight = rows.len().checked_sub(1);
        vec![Table {
            title: "Outcodes (bits: top bottom right left)".to_owned(),
            columns: vec!["segment", "code0", "code1", "AND", "OR"],
            rows,
            highlight,
        }]
    }

    fn scene(&self, _items: &[LineVerdict]) -> Scene {
        let fixed = &self.fixed;
        let rect = fixed.rect;
        let corners = rect.corners();
        let mut scene = Scene::new(view_around(
            corners.into_iter().chain([fixed.from, fixed.to]),
        ));
        draw_regions(&mut scene, &rect);
        // Each region's code at its centre.
        let view = scene.view;
        let xs = [
            f64::midpoint(view.min.x, rect.xmin),
            f64::midpoint(rect.xmin, rect.xmax),
            f64::midpoint(rect.xmax, view.max.x),
        ];
        let ys = [
            f64::midpoint(view.min.y, rect.ymin),
            f64::midpoint(rect.ymin, rect.ymax),
            f64::midpoint(rect.ymax, view.max.y),
        ];
        for (column, x) in xs.iter().enumerate() {
            for (row, y) in ys.iter().enumerate() {
                let code = [LEFT, 0, RIGHT][column] | [BOTTOM, 0, TOP][row];
                scene.text(
                    DVec2::new(*x, *y),
                    code_text(code),
                    Anchor::Center,
                    Role::Guide,
                );
            }
        }
        draw_rect(&mut scene, &rect, Role::Ideal);
        let intersected = matches!(
            self.last,
            Some(Line::Top | Line::Bottom | Line::Right | Line::Left)
        );
        if let Some(bit) = self.edge.filter(|_| intersected) {
            let (a, b) = match bit {
                TOP => (
                    DVec2::new(view.min.x, rect.ymax),
                    DVec2::new(view.max.x, rect.ymax),
                ),
                BOTTOM => (
                    DVec2::new(view.min.x, rect.ymin),
                    DVec2::new(view.max.x, rect.ymin),
                ),
                RIGHT => (
                    DVec2::new(rect.xmax, view.min.y),
                    DVec2::new(rect.xmax, view.max.y),
                ),
                _ => (
                    DVec2::new(rect.xmin, view.min.y),
                    DVec2::new(rect.xmin, view.max.y),
                ),
            };
            scene.segment(a, b, Role::Positive);
        }
        scene.dashed(fixed.from, fixed.to, Role::Guide);
        for [a, b] in &self.removed {
            scene.dashed(*a, *b, Role::Negative);
        }
        let role = match self.verdict {
            Some(true) => Role::Chosen,
            Some(false) => Role::Negative,
            None => Role::Current,
        };
        if self.verdict != Some(false) {
            scene.segment(self.p[0], self.p[1], role);
        }
        for index in 0..2 {
            let label = match self.code[index] {
                Some(code) => format!("{} {}", self.names[index], code_text(code)),
                None => self.names[index].clone(),
            };
            let point_role = if self.out == Some(index) && self.next == Next::Move {
                Role::Negative
            } else {
                role
            };
            scene.point(self.p[index], label, point_role);
        }
        if let (Some(at), Next::Move) = (self.intersection, self.next) {
            let label = format!(
                "I{} {}",
                self.removed.len() + 1,
                code_text(outcode(&rect, at))
            );
            scene.point(at, label, Role::Midpoint);
        }
        scene
    }
}

impl AlgorithmSpec for CohenSutherland {
    type Input = LineClipInput;
    type Stepper = CohenSutherlandStepper;

    const META: Meta = Meta {
        id: "clip.cohen_sutherland",
        title: "Cohen-Sutherland line clipping",
        section: "5.2.2",
        chapter: crate::chapters::CLIPPING,
    };

    fn presets() -> Vec<(&'static str, LineClipInput)> {
        presets::all()
    }

    fn example_input() -> LineClipInput {
        presets::four_subdivisions()
    }

    fn listing(_input: &LineClipInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &LineClipInput) -> Result<CohenSutherlandStepper, InputError> {
        let rect = input.window_only("Cohen-Sutherland")?;
        let (from, to) = input.endpoints()?;
        Ok(CohenSutherlandStepper::new(rect, from, to))
    }

    fn output(_input: &LineClipInput, items: &[LineVerdict]) -> Value {
        line_output(items)
    }
}

/// Segments that show the cases, all against the window `[0, 0, 12, 8]`.
pub mod presets {
    use super::LineClipInput;

    const WINDOW: [f64; 4] = [0.0, 0.0, 12.0, 8.0];

    fn line(from: [f64; 2], to: [f64; 2]) -> LineClipInput {
        LineClipInput {
            window: Some(WINDOW),
            clip: None,
            from,
            to,
        }
    }

    /// From below left to above right: four subdivisions, two of them at intersections outside the
    /// window (like line E-I of the script's Fig. 5.4).
    pub fn four_subdivisions() -> LineClipInput {
        line([-6.0, -2.0], [14.0, 9.0])
    }

    /// Both endpoints inside: accepted at once.
    pub fn trivial_accept() -> LineClipInput {
        line([2.0, 1.0], [10.0, 6.0])
    }

    /// Both endpoints beyond the right edge: rejected at once.
    pub fn trivial_reject() -> LineClipInput {
        line([13.0, -1.0], [16.0, 9.0])
    }

    /// Not trivially rejected, yet outside: one subdivision shows it.
    pub fn rejected_after_subdivision() -> LineClipInput {
        line([-3.0, 6.0], [3.0, 12.0])
    }

    /// One endpoint inside, one beyond a corner region (like C-D of Fig. 5.1).
    pub fn one_inside() -> LineClipInput {
        line([4.0, 3.0], [-3.0, 11.0])
    }

    /// Every preset with a name for the app.
    pub fn all() -> Vec<(&'static str, LineClipInput)> {
        vec![
            ("four subdivisions", four_subdivisions()),
            ("trivial accept", trivial_accept()),
            ("trivial reject", trivial_reject()),
            ("rejected after a cut", rejected_after_subdivision()),
            ("one end inside", one_inside()),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(input: &LineClipInput) -> (Option<[DVec2; 2]>, usize) {
        let mut stepper = CohenSutherland::stepper(input).expect("valid");
        let mut out = Vec::new();
        while stepper.step(&mut out).is_some() {}
        (out[0].segment, stepper.removed.len())
    }

    #[test]
    fn outcodes_follow_the_script_bits() {
        let rect = Rect::from_window("w", [0.0, 0.0, 12.0, 8.0]).expect("valid");
        assert_eq!(code_text(outcode(&rect, DVec2::new(-1.0, 9.0))), "1001");
        assert_eq!(code_text(outcode(&rect, DVec2::new(13.0, -1.0))), "0110");
        assert_eq!(code_text(outcode(&rect, DVec2::new(12.0, 8.0))), "0000");
    }

    #[test]
    fn presets_take_their_paths() {
        let (segment, cuts) = run(&presets::four_subdivisions());
        assert_eq!(cuts, 4);
        let [a, b] = segment.expect("accepted");
        assert!((a - DVec2::new(0.0, 1.3)).length() < 1e-12, "{a}");
        assert!((b - DVec2::new(12.0, 7.9)).length() < 1e-12, "{b}");
        assert_eq!(
            run(&presets::trivial_accept()),
            (Some([DVec2::new(2.0, 1.0), DVec2::new(10.0, 6.0)]), 0)
        );
        assert_eq!(run(&presets::trivial_reject()), (None, 0));
        assert_eq!(run(&presets::rejected_after_subdivision()), (None, 1));
        assert_eq!(run(&presets::one_inside()).1, 2);
    }
}
