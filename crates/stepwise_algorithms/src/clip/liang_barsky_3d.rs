//! Parametric line clipping in 3D (script 5.4.2): Liang-Barsky's `CLIPt` applied to the six planes of
//! the parallel box or the perspective pyramid, as the script's `Clip3D` does.
//!
//! The segment is `P(t) = P0 + t D` with `D = P1 - P0` and `0 <= t <= 1`. For each plane, with outward
//! normal `N` and a point `PE` on it, `CLIPt` gets `denom = -N . D` and `num = N . (P0 - PE)`: for the
//! pyramid's right plane `x = -z` that is `denom = -dx - dz`, `num = x0 + z0` (Table 5.2). A positive
//! `denom` marks a potential entering point (PE) at `t = num / denom` that may raise `tE`, a negative
//! one a potential leaving point (PL) that may lower `tL`, and `denom = 0` a line parallel to the
//! plane, rejected when `P0` lies outside (`num > 0`). The script calls `tE` and `tL` `tmin` and
//! `tmax`. The first call that empties the interval rejects the segment and the remaining planes are
//! not tested. The planes come in `Clip3D`'s order: right, left, bottom, top, front, back (for the box,
//! its planes in the same order).
//!
//! After the six calls the endpoints are recomputed only where needed: `P1` when `tL < 1`, `P0` when
//! `tE > 0`. (The script's listing tests `tmin > 1` for the second; `tmin > 0` is meant, see the
//! errata.) The segment keeps its direction from `from` to `to`.
//!
//! The picture shows the interval in space rather than on a separate axis: every cut with
//! `0 <= t <= 1` is marked on the segment with its plane and class, and the part `[tE, tL]` still
//! in play is drawn solid. The table lists every call's `denom`, `num`, `t`, class, `tE` and `tL`.

use std::rc::Rc;

use serde_json::Value;
use stepwise_core::{
    AlgorithmSpec, DVec3, InputError, Listing, Meta, Milestone, Role, Scene, StepEvent, StepInfo,
    Stepper, Table,
};

use super::volume::{
    ClipCall, Cut, Line3ClipInput, PlaneName, Verdict3, ViewVolume, clip_t, line3_output,
    plane_patch, presets, tidy, volume_scene,
};
use super::{num, point3_text};

/// The registry entry.
pub struct LiangBarsky3d;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The whole segment and its direction.
        Start => "tE = 0;  tL = 1;  D = P1 - P0        -- tE, tL: the script's tmin, tmax",
        /// The loop over the planes.
        #[allow(dead_code, reason = "each call is the step of its case")]
        Planes => "for each plane (right, left, bottom, top, front, back):  CLIPt(denom = -N.D, num = N.(P0 - PE))",
        /// An entering cut.
        Enter => "  denom > 0, PE:  t = num/denom;  if t > tL: reject, stop;  else if t > tE: tE = t",
        /// A leaving cut.
        Leave => "  denom < 0, PL:  t = num/denom;  if t < tE: reject, stop;  else if t < tL: tL = t",
        /// A parallel plane.
        Parallel => "  denom = 0, parallel:  if num > 0: reject, stop    -- P0 outside the plane",
        /// Move the end to tL.
        MoveEnd => "accept:  if tL < 1:  P1 = P0 + tL D",
        /// Move the start to tE.
        MoveStart => "         if tE > 0:  P0 = P0 + tE D",
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Start,
    Plane(usize),
    Leave,
    Enter,
    Done,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Last {
    Nothing,
    Started,
    Called(usize),
    Leave { computed: bool },
    Enter { computed: bool },
}

#[derive(Debug)]
struct Fixed {
    volume: ViewVolume,
    from: DVec3,
    to: DVec3,
}

/// The state of a Liang-Barsky 3D run.
#[derive(Debug, Clone)]
pub struct LiangBarsky3dStepper {
    fixed: Rc<Fixed>,
    t_enter: f64,
    t_leave: f64,
    /// The calls made so far, in `Clip3D`'s order.
    calls: Vec<ClipCall>,
    /// The current endpoints (moved at the end).
    p: [DVec3; 2],
    next: Next,
    last: Last,
    verdict: Option<Verdict3>,
}

impl LiangBarsky3dStepper {
    /// A stepper at step 0 for a validated volume and segment.
    pub fn new(volume: ViewVolume, from: DVec3, to: DVec3) -> Self {
        Self {
            fixed: Rc::new(Fixed { volume, from, to }),
            t_enter: 0.0,
            t_leave: 1.0,
            calls: Vec::new(),
            p: [from, to],
            next: Next::Start,
            last: Last::Nothing,
            verdict: None,
        }
    }

    fn volume(&self) -> &ViewVolume {
        &self.fixed.volume
    }

    fn d(&self) -> DVec3 {
        self.fixed.to - self.fixed.from
    }

    fn at(&self, t: f64) -> DVec3 {
        tidy(self.fixed.from + t * self.d())
    }

    fn reject(&mut self, out: &mut Vec<Verdict3>) {
        self.verdict = Some(Verdict3 { segment: None });
        out.push(Verdict3 { segment: None });
        self.next = Next::Done;
    }
}

/// The plane tested by the `index`-th call.
fn plane_at(index: usize) -> PlaneName {
    PlaneName::CLIP3D_ORDER[index.min(5)]
}

/// `denom` and `num` of the plane's `CLIPt` call as the script's Table 5.2 (corrected) writes them.
fn call_terms(volume: &ViewVolume, name: PlaneName) -> (&'static str, &'static str) {
    use super::volume::Volume::{Parallel, Perspective};
    match (volume.volume, name) {
        (Perspective, PlaneName::Right) => ("-dx - dz", "x0 + z0"),
        (Perspective, PlaneName::Left) => ("dx - dz", "-x0 + z0"),
        (Perspective, PlaneName::Bottom) => ("dy - dz", "-y0 + z0"),
        (Perspective, PlaneName::Top) => ("-dy - dz", "y0 + z0"),
        (Perspective, PlaneName::Front) => ("-dz", "z0 - zmin"),
        (Parallel, PlaneName::Right) => ("-dx", "x0 - 1"),
        (Parallel, PlaneName::Left) => ("dx", "-x0 - 1"),
        (Parallel, PlaneName::Bottom) => ("dy", "-y0 - 1"),
        (Parallel, PlaneName::Top) => ("-dy", "y0 - 1"),
        (Parallel, PlaneName::Front) => ("-dz", "z0"),
        (_, PlaneName::Back) => ("dz", "-z0 - 1"),
    }
}

impl Stepper for LiangBarsky3dStepper {
    type Item = Verdict3;

    fn step(&mut self, out: &mut Vec<Verdict3>) -> Option<StepEvent> {
        let (line, milestone) = match self.next {
            Next::Done => return None,
            Next::Start => {
                self.last = Last::Started;
                self.next = Next::Plane(0);
                (Line::Start, Milestone::Line)
            }
            Next::Plane(index) => {
                let plane = self.volume().plane(plane_at(index));
                let denom = -plane.normal.dot(self.d());
                let num_value = plane.excess(self.fixed.from);
                let call = clip_t(denom, num_value, self.t_enter, self.t_leave);
                self.t_enter = call.t_enter;
                self.t_leave = call.t_leave;
                self.calls.push(call);
                self.last = Last::Called(index);
                let line = match call.cut {
                    Cut::Enter => Line::Enter,
                    Cut::Leave => Line::Leave,
                    Cut::Parallel => Line::Parallel,
                };
                if call.accept {
                    self.next = if index + 1 < 6 {
                        Next::Plane(index + 1)
                    } else {
                        Next::Leave
                    };
                    (line, Milestone::Write)
                } else {
                    self.reject(out);
                    (line, Milestone::Phase)
                }
            }
            Next::Leave => {
                let computed = self.t_leave < 1.0;
                if computed {
                    self.p[1] = self.at(self.t_leave);
                }
                self.last = Last::Leave { computed };
                self.next = Next::Enter;
                (Line::MoveEnd, Milestone::Line)
            }
            Next::Enter => {
                let computed = self.t_enter > 0.0;
                if computed {
                    self.p[0] = self.at(self.t_enter);
                }
                self.last = Last::Enter { computed };
                self.verdict = Some(Verdict3 {
                    segment: Some(self.p),
                });
                out.push(Verdict3 {
                    segment: Some(self.p),
                });
                self.next = Next::Done;
                (Line::MoveStart, Milestone::Phase)
            }
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let volume = self.volume();
        let narration = self.narration();
        let mut info = StepInfo::new(narration)
            .var("P0", point3_text(self.p[0]))
            .var("P1", point3_text(self.p[1]))
            .var("D", point3_text(self.d()));
        if let Last::Called(index) = self.last {
            let call = self.calls[index];
            info = info
                .var("plane", plane_at(index).name())
                .var("N", volume.plane(plane_at(index)).normal_text())
                .var("denom", call.denom)
                .var("num", call.num)
                .var("t", call.t.map_or_else(|| "-".to_owned(), num))
                .var("class", call.cut.name());
        }
        let verdict = match self.verdict {
            None => "?",
            Some(Verdict3 { segment: Some(_) }) => "accepted",
            Some(Verdict3 { segment: None }) => "rejected",
        };
        info.var("tE", self.t_enter)
            .var("tL", self.t_leave)
            .var("verdict", verdict)
    }

    fn tables(&self) -> Vec<Table> {
        let volume = self.volume();
        let rows = PlaneName::CLIP3D_ORDER
            .iter()
            .enumerate()
            .map(|(index, name)| {
                let plane = volume.plane(*name);
                let mut row = vec![
                    format!("{} {}", name.name(), plane.equation()),
                    plane.normal_text(),
                ];
                if let Some(call) = self.calls.get(index) {
                    let class = if call.accept {
                        call.cut.name().to_owned()
                    } else {
                        format!("{}, reject", call.cut.name())
                    };
                    row.extend([
                        num(call.denom),
                        num(call.num),
                        call.t.map_or_else(|| "-".to_owned(), num),
                        class,
                        num(call.t_enter),
                        num(call.t_leave),
                    ]);
                } else {
                    row.extend(std::iter::repeat_n(String::new(), 6));
                }
                row
            })
            .collect();
        let highlight = match self.last {
            Last::Called(index) => Some(index),
            _ => None,
        };
        vec![Table {
            title: "CLIPt per plane (tE, tL after the call)".to_owned(),
            columns: vec!["plane", "N", "denom", "num", "t", "class", "tE", "tL"],
            rows,
            highlight,
        }]
    }

    fn scene(&self, _items: &[Verdict3]) -> Scene {
        let volume = self.volume();
        let mut scene = volume_scene(volume);
        let (from, to) = (self.fixed.from, self.fixed.to);
        if let Last::Called(index) = self.last {
            let extra: Vec<DVec3> = self.calls[index]
                .t
                .filter(|t| (0.0..=1.0).contains(t))
                .map(|t| self.at(t))
                .into_iter()
                .collect();
            plane_patch(&mut scene, volume, plane_at(index), &extra, Role::Candidate);
        }
        let rejected = self.verdict == Some(Verdict3 { segment: None });
        scene.segment3(from, to, Role::Guide, true);
        if !rejected && self.t_enter <= self.t_leave {
            let role = if self.verdict.is_some() {
                Role::Chosen
            } else {
                Role::Ideal
            };
            scene.segment3(self.at(self.t_enter), self.at(self.t_leave), role, false);
        }
        // Marks along the segment: its ends, every cut with 0 <= t <= 1, tE and tL; marks at the
        // same t share one label.
        let mut marks: Vec<(f64, String, Role)> = vec![
            (0.0, "P0 (t = 0)".to_owned(), Role::Set),
            (1.0, "P1 (t = 1)".to_owned(), Role::Set),
        ];
        let last_call = self.calls.len().checked_sub(1);
        for (index, call) in self.calls.iter().enumerate() {
            let Some(t) = call.t.filter(|t| (0.0..=1.0).contains(t)) else {
                continue;
            };
            let role = match (call.cut, Some(index) == last_call) {
                (_, true) => Role::Current,
                (Cut::Enter, false) => Role::Positive,
                _ => Role::Negative,
            };
            let label = format!("{} {}", plane_at(index).name(), call.cut.name());
            marks.push((t, label, role));
        }
        if !rejected && self.t_enter <= self.t_leave {
            if self.t_enter > 0.0 {
                marks.push((self.t_enter, "tE".to_owned(), Role::Chosen));
            }
            if self.t_leave < 1.0 {
                marks.push((self.t_leave, "tL".to_owned(), Role::Chosen));
            }
        }
        stepwise_core::sort_by_number(&mut marks, |mark| mark.0);
        let mut merged: Vec<(f64, String, Role)> = Vec::new();
        for (t, label, role) in marks {
            match merged.last_mut() {
                Some(last) if (last.0 - t).abs() <= 1e-9 => {
                    last.1 = format!("{}, {label}", last.1);
                    if role == Role::Current || last.2 == Role::Set {
                        last.2 = role;
                    }
                }
                _ => merged.push((t, label, role)),
            }
        }
        for (t, label, role) in merged {
            scene.point3(self.at(t), label, role);
        }
        scene
    }
}

impl LiangBarsky3dStepper {
    /// What the last step did, in a sentence or two.
    fn narration(&self) -> String {
        let volume = self.volume();
        match self.last {
            Last::Nothing => format!(
                "Ready to clip P0 = {} to P1 = {} against {}.",
                point3_text(self.fixed.from),
                point3_text(self.fixed.to),
                volume.describe()
            ),
            Last::Started => format!(
                "The whole segment is in play: tE = 0, tL = 1, D = {}.",
                point3_text(self.d())
            ),
            Last::Called(index) => {
                let call = self.calls[index];
                let plane = volume.plane(plane_at(index));
                let (denom_text, num_text) = call_terms(volume, plane.name);
                let head = format!(
                    "{} {}: denom = {denom_text} = {}, num = {num_text} = {}",
                    plane.name.name(),
                    plane.equation(),
                    num(call.denom),
                    num(call.num)
                );
                match (call.cut, call.t, call.accept) {
                    (Cut::Parallel, _, true) => format!(
                        "{head}: parallel to the plane with P0 on its inner side, nothing changes."
                    ),
                    (Cut::Parallel, _, false) => format!(
                        "{head}: parallel to the plane with P0 outside it, so the whole segment is outside: reject."
                    ),
                    (cut, Some(t), false) => {
                        let (bound, value) = if cut == Cut::Enter {
                            ("tL", self.t_leave)
                        } else {
                            ("tE", self.t_enter)
                        };
                        format!(
                            "{head}, t = {}: a {} beyond {bound} = {}, so the interval is empty: reject; the remaining planes are not tested.",
                            num(t),
                            cut.name(),
                            num(value)
                        )
                    }
                    (cut, Some(t), true) => {
                        let change = match (cut, call.moved) {
                            (Cut::Enter, true) => format!("tE = {}", num(t)),
                            (Cut::Leave, true) => format!("tL = {}", num(t)),
                            (Cut::Enter, false) => {
                                format!("not above tE = {}, tE stays", num(self.t_enter))
                            }
                            _ => format!("not below tL = {}, tL stays", num(self.t_leave)),
                        };
                        format!("{head}, t = {}: {}, {change}.", num(t), cut.name())
                    }
                    (_, None, _) => head,
                }
            }
            Last::Leave { computed: true } => format!(
                "tL = {} < 1: P1 = P0 + tL D = {}.",
                num(self.t_leave),
                point3_text(self.p[1])
            ),
            Last::Leave { computed: false } => "tL = 1: P1 is visible and stays.".to_owned(),
            Last::Enter { computed } => {
                let first = if computed {
                    format!(
                        "tE = {} > 0: P0 = P0 + tE D = {}.",
                        num(self.t_enter),
                        point3_text(self.p[0])
                    )
                } else {
                    "tE = 0: P0 is visible and stays.".to_owned()
                };
                format!(
                    "{first} Accepted: {} to {}.",
                    point3_text(self.p[0]),
                    point3_text(self.p[1])
                )
            }
        }
    }
}

impl AlgorithmSpec for LiangBarsky3d {
    type Input = Line3ClipInput;
    type Stepper = LiangBarsky3dStepper;

    const META: Meta = Meta {
        id: "clip.liang_barsky_3d",
        title: "Liang-Barsky in 3D",
        section: "5.4.2",
        chapter: crate::chapters::CLIPPING,
    };

    fn presets() -> Vec<(&'static str, Line3ClipInput)> {
        super::volume::input_presets()
    }

    fn example_input() -> Line3ClipInput {
        presets::perspective_crossing()
    }

    fn listing(_input: &Line3ClipInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &Line3ClipInput) -> Result<LiangBarsky3dStepper, InputError> {
        let volume = input.view_volume()?;
        let (from, to) = input.endpoints()?;
        Ok(LiangBarsky3dStepper::new(volume, from, to))
    }

    fn output(_input: &Line3ClipInput, items: &[Verdict3]) -> Value {
        line3_output(items)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejection_stops_at_the_first_empty_interval() {
        // Entirely to the right of the pyramid: the first plane (right) rejects it as parallel.
        let input = Line3ClipInput {
            volume: super::super::volume::Volume::Perspective,
            zmin: Some(-0.25),
            from: [2.0, 0.0, -0.5],
            to: [2.0, 0.5, -0.5],
        };
        let mut stepper = LiangBarsky3d::stepper(&input).expect("valid");
        let mut out = Vec::new();
        let mut lines = Vec::new();
        while let Some(event) = stepper.step(&mut out) {
            lines.push(event.line);
        }
        assert_eq!(lines, [0, 4]);
        assert_eq!(out, [Verdict3 { segment: None }]);
    }
}
