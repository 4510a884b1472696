//! The state machine: the matrix, the transformed ends, `CLIPt` against each region, the
//! division by `W`, and the verdict.

use std::rc::Rc;

use stepwise_core::{DVec3, Milestone, Scene, StepEvent, StepInfo, Stepper, Table};

use super::narration::given_text;
use super::region::{apply, condition_text, divided, inside, plane_equation, point4_text};
use super::{Line, Point4, Region, perspective_to_parallel};
use crate::clip::num;
use crate::clip::volume::{ClipCall, Cut, PlaneName, clip_t};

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

/// What the last step did, for the panels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Last {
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

/// Everything computed once at the start and shared by all clones.
#[derive(Debug)]
pub(super) struct Fixed {
    pub(super) zmin: f64,
    pub(super) m: [[f64; 4]; 4],
    /// The ends as given (W = 1 for three components) and whether they had three components.
    pub(super) eye: [Point4; 2],
    pub(super) three: [bool; 2],
    /// `M` times the ends.
    pub(super) clip: [Point4; 2],
    /// The ends are multiples of each other: the whole segment is one 3D point (or none).
    pub(super) dependent: bool,
}

impl Fixed {
    pub(super) fn at(&self, t: f64) -> Point4 {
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
    pub(super) fn piece(&self, (t_enter, t_leave): (f64, f64)) -> Option<[DVec3; 2]> {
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
pub(super) enum Outcome {
    NotRun,
    Rejected,
    Kept(f64, f64),
}

impl Outcome {
    pub(super) fn interval(self) -> Option<(f64, f64)> {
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
    pub(super) fixed: Rc<Fixed>,
    pub(super) t_enter: f64,
    pub(super) t_leave: f64,
    /// The `CLIPt` calls per region.
    pub(super) calls: [Vec<ClipCall>; 2],
    /// Per region: not run, rejected, or the interval kept.
    pub(super) results: [Outcome; 2],
    /// The pieces written so far (after the division).
    pub(super) pieces: Vec<[DVec3; 2]>,
    next: Next,
    pub(super) last: Last,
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

    pub(super) fn transformed(&self) -> usize {
        match self.next {
            Next::Matrix => 0,
            Next::Transform(end) => end,
            _ => 2,
        }
    }

    /// The regions whose intervals become pieces, in order.
    pub(super) fn kept(&self) -> Vec<(Region, (f64, f64))> {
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

pub(super) fn end_name(end: usize) -> &'static str {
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
                (Line::Matrix, Milestone::Line)
            }
            Next::Transform(end) => {
                self.last = Last::Transform(end);
                self.next = if end == 0 {
                    Next::Transform(1)
                } else {
                    Next::Start(Region::A)
                };
                let line = if end == 0 {
                    Line::TransformP0
                } else {
                    Line::TransformP1
                };
                (line, Milestone::Line)
            }
            Next::Start(region) => {
                self.t_enter = 0.0;
                self.t_leave = 1.0;
                self.last = Last::Started(region);
                self.next = Next::Call { region, index: 0 };
                (
                    if region == Region::A {
                        Line::RegionA
                    } else {
                        Line::RegionB
                    },
                    Milestone::Line,
                )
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
                    Cut::Enter => Line::Enter,
                    Cut::Leave => Line::Leave,
                    Cut::Parallel => Line::Parallel,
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
                (Line::Piece, Milestone::Phase)
            }
            Next::CheckB => {
                if fixed.needs_b() {
                    self.next = Next::Start(Region::B);
                    return self.step(out);
                }
                self.last = Last::SkippedB;
                self.next = self.after_b();
                (Line::RegionB, Milestone::Line)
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
                (Line::Divide, Milestone::Write)
            }
            Next::Verdict => {
                let accepted = !self.pieces.is_empty();
                self.verdict = Some(accepted);
                out.push(HomogeneousItem::Verdict(accepted));
                self.last = Last::Verdict;
                self.next = Next::Done;
                (Line::Verdict, Milestone::Phase)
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
        self.picture()
    }
}
