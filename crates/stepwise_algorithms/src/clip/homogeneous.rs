//! Clipping in homogeneous coordinates (script 5.5): the perspective pyramid is turned into the
//! parallel box by the matrix `M` of (5.12), and the segment is clipped in homogeneous coordinates
//! before the division by `W`.
//!
//! The input's points are points of the perspective eye space: `[x, y, z]` stands for
//! `(x, y, z, 1)`, and four components `[X, Y, Z, W]` give a homogeneous point directly (so `P` and
//! `-P` are two names of one point). Both are multiplied by
//!
//! ```text
//!     | 1  0        0                 0         |
//! M = | 0  1        0                 0         |      (zmin != -1; here -1 < zmin < 0)
//!     | 0  0  1/(1+zmin)   -zmin/(1+zmin)       |
//!     | 0  0       -1                 0         |
//! ```
//!
//! which maps the pyramid `z <= x, y <= -z`, `-1 <= z <= zmin` onto the box
//! `-1 <= x, y <= 1`, `-1 <= z <= 0` (its front plane to `z = 0`, its back plane to `z = -1`). For
//! `W > 0` the box is region A, `-W <= X <= W`, `-W <= Y <= W`, `-W <= Z <= 0`: six linear conditions
//! `f(P) >= 0` (`W - X`, `W + X`, `W + Y`, `W - Y`, `-Z`, `W + Z`, in the order right, left, bottom,
//! top, front, back of the script's `Clip3D`). Along `P(t) = P0 + t (P1 - P0)` each `f` is linear in t,
//! so `CLIPt(denom = f(P1) - f(P0), num = -f(P0))` clips against it exactly as Liang-Barsky does.
//!
//! For `W < 0` the box is region B, where every inequality is reversed (`-f(P) >= 0`). A point and its
//! negation are the same 3D point; when that point lies in the box, one of the two is in region A and
//! the other in region B, and clipping against region A alone throws away the one with `W < 0`. So when an endpoint has `W < 0`, the segment is clipped against
//! region B as well. When the endpoints' `W` have opposite signs, `W` passes through 0 on the way:
//! the homogeneous segment crosses the plane at infinity, and its 3D image is not the segment between
//! the two 3D points but the rest of their line, running from one point out to infinity and back in
//! from the other side. Each region can keep one piece of it, so there may be two pieces; each is
//! divided by `W` to give a segment of the box.
//!
//! The script names a pair `P1`, `P2 = -P1` with the same 3D point but lists no numbers in our copy;
//! the presets use `P1 = (1, 3, -4, 6)`, which for `zmin = -1/2` `M` maps to `(1, 3, -2, 4)`, the 3D
//! point `(0.25, 0.75, -0.5)` inside the box, and `P2 = -P1`, which `M` maps to `(-1, -3, 2, -4)`.
//!
//! A segment whose endpoints are multiples of each other is a single 3D point (the line through them
//! passes through the homogeneous origin); its pieces are all that point, and it is written once.

use std::fmt::Write as _;
use std::rc::Rc;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field};
use stepwise_core::{
    AlgorithmSpec, DVec3, Edit, InputError, Listing, Meta, Milestone, Role, Scene, StepEvent,
    StepInfo, Stepper, Table,
};

use super::volume;
use super::volume::{
    ClipCall, Cut, PlaneName, ViewVolume, check_zmin, clip_t, plane_patch, tidy, volume_scene,
};
use super::{check_coordinate, num, point3_text};

/// The registry entry.
pub struct Homogeneous;

/// The input: the front plane of the perspective pyramid and a segment of eye space, each end with
/// three components (a point, `W = 1`) or four (a homogeneous point).
///
/// As JSON: `{"zmin": z, "from": [x, y, z] or [X, Y, Z, W], "to": [x, y, z] or [X, Y, Z, W]}`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HomogeneousClipInput {
    /// The pyramid's front plane `z = zmin`, `-1 < zmin < 0`.
    pub zmin: f64,
    /// Start of the segment: `[x, y, z]` or `[X, Y, Z, W]`.
    pub from: Vec<f64>,
    /// End of the segment: `[x, y, z]` or `[X, Y, Z, W]`.
    pub to: Vec<f64>,
}

impl Edit for HomogeneousClipInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.real(
            &Field::new("zmin", "zmin (near plane)"),
            &mut self.zmin,
            &volume::ZMIN,
        );
        for (name, label, end) in [("from", "P0", &mut self.from), ("to", "P1", &mut self.to)] {
            e.real_list(
                &Field::new(name, label),
                end,
                (3, 4),
                &volume::COORDINATE_3D,
            );
        }
    }
}

/// A homogeneous point `(X, Y, Z, W)`.
pub type Point4 = [f64; 4];

/// Checks one end: three or four finite components in range, not all zero.
fn check_end(field: &str, components: &[f64]) -> Result<(Point4, bool), InputError> {
    if !(3..=4).contains(&components.len()) {
        return Err(InputError::field(
            field,
            format!(
                "has {} components; give a point [x, y, z] or a homogeneous point [X, Y, Z, W]",
                components.len()
            ),
        ));
    }
    for (index, value) in components.iter().enumerate() {
        check_coordinate(&format!("{field}[{index}]"), *value)?;
    }
    match *components {
        [x, y, z] => Ok(([x, y, z, 1.0], true)),
        [x, y, z, w] if [x, y, z, w].iter().any(|c| *c != 0.0) => Ok(([x, y, z, w], false)),
        _ => Err(InputError::field(
            field,
            "(0, 0, 0, 0) is no homogeneous point: at least one component must not be 0",
        )),
    }
}

/// The matrix `M` of (5.12) for the front plane `zmin` (`zmin != -1`).
pub fn perspective_to_parallel(zmin: f64) -> [[f64; 4]; 4] {
    let scale = 1.0 / (1.0 + zmin);
    [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, scale, -zmin * scale],
        [0.0, 0.0, -1.0, 0.0],
    ]
}

fn apply(m: &[[f64; 4]; 4], p: Point4) -> Point4 {
    m.map(|row| row[0] * p[0] + row[1] * p[1] + row[2] * p[2] + row[3] * p[3])
}

fn point4_text(p: Point4) -> String {
    format!(
        "({}, {}, {}, {})",
        num(p[0]),
        num(p[1]),
        num(p[2]),
        num(p[3])
    )
}

/// The 3D point of a homogeneous one, unless `W = 0` (a point at infinity) or the division overflows.
fn divided(p: Point4) -> Option<DVec3> {
    if p[3] == 0.0 {
        return None;
    }
    let q = tidy(DVec3::new(p[0] / p[3], p[1] / p[3], p[2] / p[3]));
    q.is_finite().then_some(q)
}

/// The two regions of (5.15) and (5.16).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Region {
    /// `W > 0`: `-W <= X <= W`, `-W <= Y <= W`, `-W <= Z <= 0`.
    A,
    /// `W < 0`: `-W >= X >= W`, `-W >= Y >= W`, `-W >= Z >= 0`.
    B,
}

impl Region {
    const fn index(self) -> usize {
        match self {
            Self::A => 0,
            Self::B => 1,
        }
    }

    const fn title(self) -> &'static str {
        match self {
            Self::A => "region A (W > 0)",
            Self::B => "region B (W < 0)",
        }
    }

    /// +1 for region A (conditions `f >= 0`), -1 for region B (`-f >= 0`).
    const fn sign(self) -> f64 {
        match self {
            Self::A => 1.0,
            Self::B => -1.0,
        }
    }
}

/// The inside function `f` of region A for a plane (`f >= 0` inside); region B uses `-f`.
#[allow(clippy::many_single_char_names, reason = "the script's X, Y, Z, W")]
fn condition(name: PlaneName, p: Point4) -> f64 {
    let [x, y, z, w] = p;
    0.0 + match name {
        PlaneName::Right => w - x,
        PlaneName::Left => w + x,
        PlaneName::Bottom => w + y,
        PlaneName::Top => w - y,
        PlaneName::Front => -z,
        PlaneName::Back => w + z,
    }
}

/// The inside function of `region` for a plane at `p`: `f` for region A, `-f` for region B.
fn inside(region: Region, name: PlaneName, p: Point4) -> f64 {
    region.sign() * condition(name, p) + 0.0
}

fn condition_text(region: Region, name: PlaneName) -> &'static str {
    match (region, name) {
        (Region::A, PlaneName::Right) => "W - X",
        (Region::A, PlaneName::Left) => "W + X",
        (Region::A, PlaneName::Bottom) => "W + Y",
        (Region::A, PlaneName::Top) => "W - Y",
        (Region::A, PlaneName::Front) => "-Z",
        (Region::A, PlaneName::Back) => "W + Z",
        (Region::B, PlaneName::Right) => "X - W",
        (Region::B, PlaneName::Left) => "-W - X",
        (Region::B, PlaneName::Bottom) => "-W - Y",
        (Region::B, PlaneName::Top) => "Y - W",
        (Region::B, PlaneName::Front) => "Z",
        (Region::B, PlaneName::Back) => "-W - Z",
    }
}

fn plane_equation(name: PlaneName) -> &'static str {
    match name {
        PlaneName::Right => "X = W",
        PlaneName::Left => "X = -W",
        PlaneName::Bottom => "Y = -W",
        PlaneName::Top => "Y = W",
        PlaneName::Front => "Z = 0",
        PlaneName::Back => "Z = -W",
    }
}

/// What the algorithm writes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HomogeneousItem {
    /// A region's clip finished: the interval `[tE, tL]` of the homogeneous segment inside it, or
    /// `None` when it rejected the segment.
    Region {
        /// Which region.
        region: Region,
        /// `(tE, tL)`, or `None`.
        interval: Option<(f64, f64)>,
    },
    /// A visible piece after the division by `W`, from the `from` side to the `to` side.
    Piece([DVec3; 2]),
    /// The verdict: whether any piece is visible.
    Verdict(bool),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Matrix,
    Transform(usize),
    Start(Region),
    Call { region: Region, index: usize },
    Piece(Region),
    CheckB,
    Divide(usize),
    Verdict,
    Done,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Last {
    Nothing,
    Matrix,
    Transform(usize),
    Started(Region),
    Called { region: Region, index: usize },
    Piece(Region),
    SkippedB,
    Divided { region: Region, written: bool },
    Verdict,
}

#[derive(Debug)]
struct Fixed {
    zmin: f64,
    m: [[f64; 4]; 4],
    /// The ends as given (W = 1 for three components) and whether they had three components.
    eye: [Point4; 2],
    three: [bool; 2],
    /// `M` times the ends.
    clip: [Point4; 2],
    /// The ends are multiples of each other: the whole segment is one 3D point (or none).
    dependent: bool,
}

impl Fixed {
    fn at(&self, t: f64) -> Point4 {
        let [a, b] = self.clip;
        std::array::from_fn(|i| a[i] + t * (b[i] - a[i]))
    }

    fn needs_b(&self) -> bool {
        self.clip[0][3] < 0.0 || self.clip[1][3] < 0.0
    }

    /// The one 3D point of a segment whose ends are multiples of each other.
    fn single_point(&self) -> Option<DVec3> {
        divided(self.clip[0]).or_else(|| divided(self.clip[1]))
    }

    /// The 3D piece of an interval of the homogeneous segment, if it has one.
    fn piece(&self, (t_enter, t_leave): (f64, f64)) -> Option<[DVec3; 2]> {
        if self.dependent {
            return self.single_point().map(|p| [p, p]);
        }
        match (divided(self.at(t_enter)), divided(self.at(t_leave))) {
            (Some(a), Some(b)) => Some([a, b]),
            (Some(a), None) => Some([a, a]),
            (None, Some(b)) => Some([b, b]),
            (None, None) => None,
        }
    }
}

/// What clipping against a region gave.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Outcome {
    NotRun,
    Rejected,
    Kept(f64, f64),
}

impl Outcome {
    fn interval(self) -> Option<(f64, f64)> {
        match self {
            Self::Kept(t_enter, t_leave) => Some((t_enter, t_leave)),
            Self::NotRun | Self::Rejected => None,
        }
    }
}

/// Whether two homogeneous points are multiples of each other (all 2x2 minors vanish, up to
/// rounding).
fn proportional(a: Point4, b: Point4) -> bool {
    let size = |p: Point4| p.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
    let tolerance = 1e-12 * size(a) * size(b);
    (0..4).all(|i| (i + 1..4).all(|j| (a[i] * b[j] - a[j] * b[i]).abs() <= tolerance))
}

/// The state of a homogeneous clipping run.
#[derive(Debug, Clone)]
pub struct HomogeneousStepper {
    fixed: Rc<Fixed>,
    t_enter: f64,
    t_leave: f64,
    /// The `CLIPt` calls per region.
    calls: [Vec<ClipCall>; 2],
    /// Per region: not run, rejected, or the interval kept.
    results: [Outcome; 2],
    /// The pieces written so far (after the division).
    pieces: Vec<[DVec3; 2]>,
    next: Next,
    last: Last,
    verdict: Option<bool>,
}

impl HomogeneousStepper {
    /// A stepper at step 0 for a checked `zmin` (`-1 < zmin < 0`) and the ends as homogeneous points
    /// of eye space; `three` says which ends were given with three components (for the panels).
    pub fn new(zmin: f64, from: Point4, to: Point4, three: [bool; 2]) -> Self {
        let m = perspective_to_parallel(zmin);
        let clip = [apply(&m, from), apply(&m, to)];
        Self {
            fixed: Rc::new(Fixed {
                zmin,
                m,
                eye: [from, to],
                three,
                clip,
                dependent: proportional(clip[0], clip[1]),
            }),
            t_enter: 0.0,
            t_leave: 1.0,
            calls: [Vec::new(), Vec::new()],
            results: [Outcome::NotRun; 2],
            pieces: Vec::new(),
            next: Next::Matrix,
            last: Last::Nothing,
            verdict: None,
        }
    }

    fn transformed(&self) -> usize {
        match self.next {
            Next::Matrix => 0,
            Next::Transform(end) => end,
            _ => 2,
        }
    }

    /// The regions whose intervals become pieces, in order.
    fn kept(&self) -> Vec<(Region, (f64, f64))> {
        [Region::A, Region::B]
            .into_iter()
            .filter_map(|region| {
                self.results[region.index()]
                    .interval()
                    .map(|interval| (region, interval))
            })
            .collect()
    }

    fn after_b(&self) -> Next {
        if self.kept().is_empty() {
            Next::Verdict
        } else {
            Next::Divide(0)
        }
    }
}

fn end_name(end: usize) -> &'static str {
    if end == 0 { "P0" } else { "P1" }
}

impl Stepper for HomogeneousStepper {
    type Item = HomogeneousItem;

    #[allow(
        clippy::too_many_lines,
        reason = "one arm per listing line reads best as one match"
    )]
    fn step(&mut self, out: &mut Vec<HomogeneousItem>) -> Option<StepEvent> {
        let fixed = Rc::clone(&self.fixed);
        let (line, milestone) = match self.next {
            Next::Done => return None,
            Next::Matrix => {
                self.last = Last::Matrix;
                self.next = Next::Transform(0);
                (0, Milestone::Line)
            }
            Next::Transform(end) => {
                self.last = Last::Transform(end);
                self.next = if end == 0 {
                    Next::Transform(1)
                } else {
                    Next::Start(Region::A)
                };
                (1 + end as u16, Milestone::Line)
            }
            Next::Start(region) => {
                self.t_enter = 0.0;
                self.t_leave = 1.0;
                self.last = Last::Started(region);
                self.next = Next::Call { region, index: 0 };
                (if region == Region::A { 3 } else { 9 }, Milestone::Line)
            }
            Next::Call { region, index } => {
                let name = PlaneName::CLIP3D_ORDER[index];
                let f0 = inside(region, name, fixed.clip[0]);
                let f1 = inside(region, name, fixed.clip[1]);
                let call = clip_t(f1 - f0, -f0, self.t_enter, self.t_leave);
                self.t_enter = call.t_enter;
                self.t_leave = call.t_leave;
                self.calls[region.index()].push(call);
                self.last = Last::Called { region, index };
                let line = match call.cut {
                    Cut::Enter => 5,
                    Cut::Leave => 6,
                    Cut::Parallel => 7,
                };
                if call.accept {
                    self.next = if index + 1 < 6 {
                        Next::Call {
                            region,
                            index: index + 1,
                        }
                    } else {
                        Next::Piece(region)
                    };
                    (line, Milestone::Write)
                } else {
                    self.results[region.index()] = Outcome::Rejected;
                    out.push(HomogeneousItem::Region {
                        region,
                        interval: None,
                    });
                    self.next = if region == Region::A {
                        Next::CheckB
                    } else {
                        self.after_b()
                    };
                    (line, Milestone::Phase)
                }
            }
            Next::Piece(region) => {
                let interval = (self.t_enter, self.t_leave);
                self.results[region.index()] = Outcome::Kept(interval.0, interval.1);
                out.push(HomogeneousItem::Region {
                    region,
                    interval: Some(interval),
                });
                self.last = Last::Piece(region);
                self.next = if region == Region::A {
                    Next::CheckB
                } else {
                    self.after_b()
                };
                (8, Milestone::Phase)
            }
            Next::CheckB => {
                if fixed.needs_b() {
                    self.next = Next::Start(Region::B);
                    return self.step(out);
                }
                self.last = Last::SkippedB;
                self.next = self.after_b();
                (9, Milestone::Line)
            }
            Next::Divide(k) => {
                let kept = self.kept();
                let Some(&(region, interval)) = kept.get(k) else {
                    self.next = Next::Verdict;
                    return self.step(out);
                };
                let piece = fixed.piece(interval);
                let written = match piece {
                    Some(piece) if !fixed.dependent || self.pieces.is_empty() => {
                        self.pieces.push(piece);
                        out.push(HomogeneousItem::Piece(piece));
                        true
                    }
                    _ => false,
                };
                self.last = Last::Divided { region, written };
                self.next = if k + 1 < kept.len() {
                    Next::Divide(k + 1)
                } else {
                    Next::Verdict
                };
                (10, Milestone::Write)
            }
            Next::Verdict => {
                let accepted = !self.pieces.is_empty();
                self.verdict = Some(accepted);
                out.push(HomogeneousItem::Verdict(accepted));
                self.last = Last::Verdict;
                self.next = Next::Done;
                (11, Milestone::Phase)
            }
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let fixed = &self.fixed;
        let narration = self.narration();
        let transformed = self.transformed();
        let homogeneous = |end: usize| {
            if end < transformed {
                point4_text(fixed.clip[end])
            } else {
                "?".to_owned()
            }
        };
        let mut info = StepInfo::new(narration)
            .var("zmin", fixed.zmin)
            .var("P0 given", given_text(fixed, 0))
            .var("P1 given", given_text(fixed, 1))
            .var("P0 = M P0", homogeneous(0))
            .var("P1 = M P1", homogeneous(1));
        if let Last::Called { region, index } = self.last {
            let name = PlaneName::CLIP3D_ORDER[index];
            let call = self.calls[region.index()][index];
            info = info
                .var("region", region.title())
                .var("plane", format!("{} {}", name.name(), plane_equation(name)))
                .var("f", condition_text(region, name))
                .var("f(P0)", inside(region, name, fixed.clip[0]))
                .var("f(P1)", inside(region, name, fixed.clip[1]))
                .var("denom", call.denom)
                .var("num", call.num)
                .var("t", call.t.map_or_else(|| "-".to_owned(), num))
                .var("class", call.cut.name());
        }
        info.var("tE", self.t_enter)
            .var("tL", self.t_leave)
            .var("pieces", self.pieces.len() as i64)
            .var(
                "verdict",
                match self.verdict {
                    None => "?",
                    Some(true) => "accepted",
                    Some(false) => "rejected",
                },
            )
    }

    fn tables(&self) -> Vec<Table> {
        let fixed = &self.fixed;
        let mut tables = Vec::new();
        if self.last != Last::Nothing {
            let names = ["X", "Y", "Z", "W"];
            tables.push(Table {
                title: format!("M (5.12) for zmin = {}", num(fixed.zmin)),
                columns: vec!["", "x", "y", "z", "w"],
                rows: fixed
                    .m
                    .iter()
                    .zip(names)
                    .map(|(row, name)| {
                        std::iter::once(name.to_owned())
                            .chain(row.iter().map(|v| num(*v)))
                            .collect()
                    })
                    .collect(),
                highlight: None,
            });
        }
        for region in [Region::A, Region::B] {
            let calls = &self.calls[region.index()];
            let started = !calls.is_empty() || matches!(self.last, Last::Started(r) if r == region);
            if !started {
                continue;
            }
            let rows = PlaneName::CLIP3D_ORDER
                .iter()
                .enumerate()
                .map(|(index, name)| {
                    let mut row = vec![
                        format!("{} {}", name.name(), plane_equation(*name)),
                        condition_text(region, *name).to_owned(),
                    ];
                    if let Some(call) = calls.get(index) {
                        let class = if call.accept {
                            call.cut.name().to_owned()
                        } else {
                            format!("{}, reject", call.cut.name())
                        };
                        row.extend([
                            num(inside(region, *name, fixed.clip[0])),
                            num(inside(region, *name, fixed.clip[1])),
                            num(call.denom),
                            num(call.num),
                            call.t.map_or_else(|| "-".to_owned(), num),
                            class,
                            num(call.t_enter),
                            num(call.t_leave),
                        ]);
                    } else {
                        row.extend(std::iter::repeat_n(String::new(), 8));
                    }
                    row
                })
                .collect();
            let highlight = match self.last {
                Last::Called { region: r, index } if r == region => Some(index),
                _ => None,
            };
            tables.push(Table {
                title: format!("CLIPt in {}", region.title()),
                columns: vec![
                    "plane", "f", "f(P0)", "f(P1)", "denom", "num", "t", "class", "tE", "tL",
                ],
                rows,
                highlight,
            });
        }
        tables
    }

    fn scene(&self, _items: &[HomogeneousItem]) -> Scene {
        let fixed = &self.fixed;
        let volume = ViewVolume::parallel();
        let mut scene = volume_scene(&volume);
        let shown = self.transformed();
        if let Last::Called { region, index } = self.last {
            let name = PlaneName::CLIP3D_ORDER[index];
            let call = self.calls[region.index()][index];
            let cut = call
                .t
                .filter(|t| (0.0..=1.0).contains(t))
                .map(|t| fixed.at(t))
                .filter(|p| p[3] * region.sign() > 0.0)
                .and_then(divided);
            plane_patch(&mut scene, &volume, name, cut.as_slice(), Role::Candidate);
            if let Some(at) = cut {
                scene.point3(
                    at,
                    format!("{} {}", name.name(), call.cut.name()),
                    Role::Current,
                );
            }
        }
        if shown == 2 {
            for (from, to) in image_parts(fixed.clip[0], fixed.clip[1]) {
                scene.segment3(from, to, Role::Guide, true);
            }
        }
        // The intervals kept so far, drawn in space; the written pieces on top.
        for (region, interval) in self.kept() {
            if let Some([a, b]) = fixed.piece(interval) {
                let written = self.pieces.contains(&[a, b]);
                let role = if written { Role::Chosen } else { Role::Ideal };
                scene.segment3(a, b, role, false);
                scene.point3(a, "", role);
                scene.point3(b, region_label(region), role);
            }
        }
        for end in 0..shown {
            if let Some(p) = divided(fixed.clip[end]) {
                let label = format!("{} / W{end}", end_name(end));
                scene.point3(p, label, Role::Set);
            }
        }
        scene
    }
}

fn region_label(region: Region) -> &'static str {
    match region {
        Region::A => "piece of A",
        Region::B => "piece of B",
    }
}

fn given_text(fixed: &Fixed, end: usize) -> String {
    let p = fixed.eye[end];
    if fixed.three[end] {
        point3_text(DVec3::new(p[0], p[1], p[2]))
    } else {
        point4_text(p)
    }
}

fn called_text(stepper: &HomogeneousStepper, region: Region, index: usize) -> String {
    let fixed = &stepper.fixed;
    let name = PlaneName::CLIP3D_ORDER[index];
    let call = stepper.calls[region.index()][index];
    let head = format!(
        "{} {}: f = {}, f(P0) = {}, f(P1) = {}; CLIPt(denom = {}, num = {})",
        name.name(),
        plane_equation(name),
        condition_text(region, name),
        num(inside(region, name, fixed.clip[0])),
        num(inside(region, name, fixed.clip[1])),
        num(call.denom),
        num(call.num)
    );
    match (call.cut, call.t, call.accept) {
        (Cut::Parallel, _, true) => {
            format!("{head}: f is constant and not negative, nothing changes.")
        }
        (Cut::Parallel, _, false) => format!(
            "{head}: f is constant and negative, so no point of the segment meets the condition: {} rejects it.",
            region.title()
        ),
        (cut, Some(t), false) => format!(
            "{head}, t = {}: a {} that empties the interval [tE, tL]: {} rejects the segment.",
            num(t),
            cut.name(),
            region.title()
        ),
        (cut, Some(t), true) => {
            let change = match (cut, call.moved) {
                (Cut::Enter, true) => format!("tE = {}", num(t)),
                (Cut::Leave, true) => format!("tL = {}", num(t)),
                (Cut::Enter, false) => format!("tE = {} stays", num(call.t_enter)),
                _ => format!("tL = {} stays", num(call.t_leave)),
            };
            format!("{head}, t = {}: {}, {change}.", num(t), cut.name())
        }
        (_, None, _) => head,
    }
}

/// The 3D image of the homogeneous segment, as finite pieces to draw dashed: the segment between
/// the ends' 3D points when their `W` have one sign, the two rays beyond them when the signs differ,
/// the ray from the finite end toward the point at infinity when one `W` is 0.
fn image_parts(a: Point4, b: Point4) -> Vec<(DVec3, DVec3)> {
    const RAY: f64 = 2.0;
    let direction = |p: Point4, w_other: f64| {
        let d = DVec3::new(p[0], p[1], p[2]) * w_other.signum();
        d.try_normalize()
    };
    match (divided(a), divided(b)) {
        (Some(p), Some(q)) if a[3] * b[3] > 0.0 => vec![(p, q)],
        (Some(p), Some(q)) => match (p - q).try_normalize() {
            Some(away) => vec![(p, p + away * RAY), (q, q - away * RAY)],
            None => Vec::new(),
        },
        (Some(p), None) => direction(b, a[3]).map_or_else(Vec::new, |d| vec![(p, p + d * RAY)]),
        (None, Some(q)) => direction(a, b[3]).map_or_else(Vec::new, |d| vec![(q, q + d * RAY)]),
        (None, None) => Vec::new(),
    }
}

/// The JSON output: `{"accepted": bool or null, "segments": [[[x, y, z], [x, y, z]], ...]}`, the
/// pieces as they are divided, `accepted` once decided.
fn output(items: &[HomogeneousItem]) -> Value {
    let segments: Vec<Value> = items
        .iter()
        .filter_map(|item| match item {
            HomogeneousItem::Piece([a, b]) => Some(json!([a.to_array(), b.to_array()])),
            _ => None,
        })
        .collect();
    let accepted = items.iter().find_map(|item| match item {
        HomogeneousItem::Verdict(accepted) => Some(*accepted),
        _ => None,
    });
    json!({"accepted": accepted, "segments": segments})
}

impl HomogeneousStepper {
    /// What the last step did, in a sentence or two.
    fn narration(&self) -> String {
        let fixed = &self.fixed;
        let weight = |end: usize| fixed.clip[end][3];
        match self.last {
            Last::Nothing => format!(
                "Ready to clip {} to {} against the pyramid with zmin = {}, in homogeneous coordinates.",
                given_text(fixed, 0),
                given_text(fixed, 1),
                num(fixed.zmin)
            ),
            Last::Matrix => format!(
                "M for zmin = {}: 1/(1+zmin) = {}, -zmin/(1+zmin) = {}. It maps the pyramid onto the box -1 <= x, y <= 1, -1 <= z <= 0.",
                num(fixed.zmin),
                num(fixed.m[2][2]),
                num(fixed.m[2][3])
            ),
            Last::Transform(end) => {
                let sign = match weight(end) {
                    v if v > 0.0 => "W > 0".to_owned(),
                    v if v < 0.0 => format!(
                        "W < 0; it is the same 3D point as {}, whose W is positive",
                        point4_text(fixed.clip[end].map(|c| -c + 0.0))
                    ),
                    _ => "W = 0: a point at infinity".to_owned(),
                };
                format!(
                    "{} = M {} = {}; {sign}.",
                    end_name(end),
                    given_text(fixed, end),
                    point4_text(fixed.clip[end])
                )
            }
            Last::Started(region) => {
                let mut text = format!("Clip against {}: tE = 0, tL = 1.", region.title());
                if region == Region::B {
                    let _ = write!(
                        text,
                        " W0 = {}, W1 = {}: an end has W < 0, and no point with W < 0 lies in region A, whatever its 3D point.",
                        num(weight(0)),
                        num(weight(1))
                    );
                    if self.results[Region::A.index()] == Outcome::Rejected {
                        text.push_str(" Region A's rejection is therefore not the last word.");
                    }
                    if (weight(0) > 0.0 && weight(1) < 0.0) || (weight(0) < 0.0 && weight(1) > 0.0)
                    {
                        let t = weight(0) / (weight(0) - weight(1));
                        let _ = write!(
                            text,
                            " W changes sign at t = {}: there the segment passes through infinity, so its 3D image runs from one end out to infinity and back in from the other side, and each region may keep a piece of it.",
                            num(t)
                        );
                    }
                }
                text
            }
            Last::Called { region, index } => called_text(self, region, index),
            Last::Piece(region) => format!(
                "All six conditions of {} hold for {} <= t <= {}: that part of the segment lies in the box.",
                region.title(),
                num(self.t_enter),
                num(self.t_leave)
            ),
            Last::SkippedB => format!(
                "W0 = {} and W1 = {} are not negative: no part of the segment lies in region B.",
                num(weight(0)),
                num(weight(1))
            ),
            Last::Divided { region, written } => {
                let (t_enter, t_leave) = self.results[region.index()]
                    .interval()
                    .unwrap_or((0.0, 0.0));
                let (start, end) = (fixed.at(t_enter), fixed.at(t_leave));
                match (written, self.pieces.last()) {
                    (true, Some([first, last])) => format!(
                        "The piece of {}: {} / W = {} to {} / W = {}.",
                        region.title(),
                        point4_text(start),
                        point3_text(*first),
                        point4_text(end),
                        point3_text(*last)
                    ),
                    _ if fixed.dependent && !self.pieces.is_empty() => format!(
                        "The ends are multiples of each other, so the whole segment is one 3D point; the piece of {} is that point again and is not written twice.",
                        region.title()
                    ),
                    _ => format!(
                        "The piece of {} is the homogeneous origin (0, 0, 0, 0), which is no point: nothing to draw.",
                        region.title()
                    ),
                }
            }
            Last::Verdict => match self.pieces.len() {
                0 => "Nothing of the segment lies in the box: rejected.".to_owned(),
                1 => "Accepted: one piece.".to_owned(),
                n => format!("Accepted: {n} pieces, one from each region."),
            },
        }
    }
}

impl AlgorithmSpec for Homogeneous {
    type Input = HomogeneousClipInput;
    type Stepper = HomogeneousStepper;

    const META: Meta = Meta {
        id: "clip.homogeneous",
        title: "Clipping in homogeneous coordinates",
        section: "5.5",
        chapter: crate::chapters::CLIPPING,
    };

    fn presets() -> Vec<(&'static str, HomogeneousClipInput)> {
        vec![
            ("perspective segment", presets::perspective_segment()),
            ("P and -P (W < 0)", presets::negative_w_point()),
            ("segment with W < 0", presets::negative_w_segment()),
            ("through infinity", presets::through_infinity()),
        ]
    }

    fn example_input() -> HomogeneousClipInput {
        presets::perspective_segment()
    }

    fn listing(_input: &HomogeneousClipInput) -> Listing {
        LISTING
    }

    fn stepper(input: &HomogeneousClipInput) -> Result<HomogeneousStepper, InputError> {
        let zmin = check_zmin(input.zmin)?;
        let (from, three_from) = check_end("from", &input.from)?;
        let (to, three_to) = check_end("to", &input.to)?;
        Ok(HomogeneousStepper::new(
            zmin,
            from,
            to,
            [three_from, three_to],
        ))
    }

    fn output(_input: &HomogeneousClipInput, items: &[HomogeneousItem]) -> Value {
        output(items)
    }
}

const LISTING: Listing = Listing::new(&[
    "M = (5.12) for zmin:  rows (1 0 0 0), (0 1 0 0), (0 0 1/(1+zmin) -zmin/(1+zmin)), (0 0 -1 0)",
    "P0 = M P0        -- [x, y, z] stands for (x, y, z, 1)",
    "P1 = M P1",
    "region A (W > 0):  tE = 0;  tL = 1;  f = W-X, W+X, W+Y, W-Y, -Z, W+Z;  inside: every f >= 0",
    "  for each f (right, left, bottom, top, front, back):  CLIPt(denom = f(P1) - f(P0), num = -f(P0))",
    "    denom > 0, PE:  t = num/denom;  if t > tL: reject the region;  else if t > tE: tE = t",
    "    denom < 0, PL:  t = num/denom;  if t < tE: reject the region;  else if t < tL: tL = t",
    "    denom = 0:  if num > 0: reject the region    -- f(P0) < 0 all along",
    "  all six passed:  the piece P(tE) .. P(tL) lies in the region",
    "if W0 < 0 or W1 < 0:  region B (W < 0):  the same with -f in place of f",
    "for each piece:  divide by W:  (X/W, Y/W, Z/W)",
    "accepted if some piece is visible",
]);

/// Ready-made inputs.
pub mod presets {
    use super::HomogeneousClipInput;

    /// A segment of the pyramid's eye space that leaves it through the right and the front plane.
    pub fn perspective_segment() -> HomogeneousClipInput {
        HomogeneousClipInput {
            zmin: -0.5,
            from: vec![-0.25, 0.5, -0.875],
            to: vec![1.0, -0.25, -0.25],
        }
    }

    /// The script's pair: the point `P2 = -P1 = (-1, -3, 4, -6)` (`M P2 = (-1, -3, 2, -4)`), the
    /// same 3D point as `P1 = (1, 3, -4, 6)`. As a one-point segment, region A rejects it and
    /// region B keeps it.
    pub fn negative_w_point() -> HomogeneousClipInput {
        HomogeneousClipInput {
            zmin: -0.5,
            from: vec![-1.0, -3.0, 4.0, -6.0],
            to: vec![-1.0, -3.0, 4.0, -6.0],
        }
    }

    /// A segment from `P2 = -P1` to another point with `W < 0`: region A loses all of it, region B
    /// keeps the part inside the box.
    pub fn negative_w_segment() -> HomogeneousClipInput {
        HomogeneousClipInput {
            zmin: -0.5,
            from: vec![-1.0, -3.0, 4.0, -6.0],
            to: vec![-6.0, 2.0, 4.0, -8.0],
        }
    }

    /// Ends whose `W` have opposite signs: the segment passes through infinity and two pieces are
    /// visible, one from each region.
    pub fn through_infinity() -> HomogeneousClipInput {
        HomogeneousClipInput {
            zmin: -0.5,
            from: vec![1.0, 0.0, -2.0, 3.0],
            to: vec![1.0, 0.0, 2.0, -3.0],
        }
    }
}
