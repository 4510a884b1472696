//! Cohen-Sutherland line clipping in 3D (script 5.4.1) against the parallel box or the perspective
//! pyramid.
//!
//! Each endpoint gets a 6-bit outcode (top, bottom, right, left, back, front; a bit is set when the
//! point lies strictly beyond that plane). The segment is accepted when the OR of the codes is zero
//! and rejected when their AND is not; otherwise an endpoint with a non-zero code (P0 first) is moved
//! to where the segment meets the plane of its first set bit, its code is computed again, and the
//! tests repeat. The intersection parameter comes from the plane's equation in the endpoints'
//! coordinates, as the script derives it: `t = (1 - y0) / (y1 - y0)` for `y = 1`,
//! `t = (z0 - y0) / ((y1 - y0) - (z1 - z0))` for the pyramid's `y = z`. The segment keeps its
//! direction: P0 stays the `from` end.
//!
//! Rounding: an endpoint moved onto an axis-aligned plane gets that coordinate exactly (`y = 1`), and
//! once an endpoint has been moved onto a plane, that plane's bit is no longer tested for it. Exactly
//! computed, the moved endpoint and every later one lie on the inner side of the plane (the other
//! endpoint does, and the segment only shrinks), so this changes nothing but keeps a rounding error
//! of the last bit from sending the loop around planes it has already clipped; each endpoint is
//! moved at most six times.

use std::rc::Rc;

use serde_json::Value;
use stepwise_core::{
    AlgorithmSpec, DVec3, InputError, Listing, Meta, Milestone, Role, Scene, StepEvent, StepInfo,
    Stepper, Table,
};

use super::volume::{
    Line3ClipInput, Outcode, PlaneName, Verdict3, ViewVolume, Volume, line3_output, plane_patch,
    presets, tidy, volume_scene,
};
use super::{num, point3_text};

/// The registry entry.
pub struct CohenSutherland3d;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// P0's outcode.
        Code0 => "code0 = outcode(P0)        -- bits: top bottom right left back front",
        /// P1's outcode.
        Code1 => "code1 = outcode(P1)",
        /// The loop.
        #[allow(dead_code, reason = "each pass starts with the accept test's step")]
        Loop => "loop:",
        /// The trivial accept.
        Accept => "  if (code0 OR code1) = 000000:  accept P0 P1, stop           -- both inside",
        /// The trivial reject.
        Reject => "  if (code0 AND code1) != 000000:  reject, stop               -- both beyond one plane",
        /// Choose the endpoint outside and its plane.
        Choose => "  out = P0 if code0 != 0, else P1;  plane = first bit set in its code",
        /// Move the endpoint onto the plane.
        Intersect => "  t = where P0 P1 meets the plane;  out = P0 + t (P1 - P0);  recompute its code",
    }
}

/// What the next step does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Next {
    Code(usize),
    Accept,
    Reject,
    Choose,
    Intersect { end: usize, plane: PlaneName },
    Done,
}

/// What the last step did.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Last {
    Nothing,
    Code(usize),
    AcceptTest { accepted: bool },
    RejectTest { rejected: bool },
    Chose { end: usize, plane: PlaneName },
    Moved(Move),
}

/// One subdivision: which endpoint moved onto which plane, from where to where.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Move {
    end: usize,
    plane: PlaneName,
    t: f64,
    before: DVec3,
    after: DVec3,
    /// The other endpoint at the time.
    other: DVec3,
}

/// One pass of the loop: the codes it tested and what it decided.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Pass {
    codes: [Outcode; 2],
    decision: Option<Decision>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Decision {
    Accept,
    Reject,
    Clip { end: usize, plane: PlaneName },
}

#[derive(Debug)]
struct Fixed {
    volume: ViewVolume,
    from: DVec3,
    to: DVec3,
}

/// The state of a Cohen-Sutherland 3D run.
#[derive(Debug, Clone)]
pub struct CohenSutherland3dStepper {
    fixed: Rc<Fixed>,
    /// The current endpoints P0 and P1.
    p: [DVec3; 2],
    /// Their codes (valid once computed).
    code: [Outcode; 2],
    /// Planes each endpoint has been moved onto, as outcode bits (not tested again for it).
    moved: [u8; 2],
    passes: Vec<Pass>,
    next: Next,
    last: Last,
    verdict: Option<Verdict3>,
}

impl CohenSutherland3dStepper {
    /// A stepper at step 0 for a validated volume and segment.
    pub fn new(volume: ViewVolume, from: DVec3, to: DVec3) -> Self {
        Self {
            fixed: Rc::new(Fixed { volume, from, to }),
            p: [from, to],
            code: [Outcode::default(); 2],
            moved: [0; 2],
            passes: Vec::new(),
            next: Next::Code(0),
            last: Last::Nothing,
            verdict: None,
        }
    }

    fn volume(&self) -> &ViewVolume {
        &self.fixed.volume
    }

    /// The endpoint's code, leaving out the planes it has already been moved onto.
    fn code_of(&self, end: usize) -> Outcode {
        Outcode(self.volume().outcode(self.p[end]).0 & !self.moved[end])
    }

    fn decide(&mut self, decision: Decision) {
        if let Some(pass) = self.passes.last_mut() {
            pass.decision = Some(decision);
        }
    }

    fn start_pass(&mut self) {
        self.passes.push(Pass {
            codes: self.code,
            decision: None,
        });
    }

    fn codes_known(&self) -> usize {
        match self.next {
            Next::Code(end) => end,
            _ => 2,
        }
    }
}

fn end_name(end: usize) -> &'static str {
    if end == 0 { "P0" } else { "P1" }
}

impl Stepper for CohenSutherland3dStepper {
    type Item = Verdict3;

    fn step(&mut self, out: &mut Vec<Verdict3>) -> Option<StepEvent> {
        let (line, milestone) = match self.next {
            Next::Done => return None,
            Next::Code(end) => {
                self.code[end] = self.code_of(end);
                self.last = Last::Code(end);
                self.next = if end == 0 {
                    Next::Code(1)
                } else {
                    self.start_pass();
                    Next::Accept
                };
                (
                    if end == 0 { Line::Code0 } else { Line::Code1 },
                    Milestone::Line,
                )
            }
            Next::Accept => {
                let accepted = self.code[0].or(self.code[1]).is_zero();
                self.last = Last::AcceptTest { accepted };
                if accepted {
                    self.decide(Decision::Accept);
                    self.verdict = Some(Verdict3 {
                        segment: Some(self.p),
                    });
                    out.push(Verdict3 {
                        segment: Some(self.p),
                    });
                    self.next = Next::Done;
                    (Line::Accept, Milestone::Phase)
                } else {
                    self.next = Next::Reject;
                    (Line::Accept, Milestone::Line)
                }
            }
            Next::Reject => {
                let rejected = !self.code[0].and(self.code[1]).is_zero();
                self.last = Last::RejectTest { rejected };
                if rejected {
                    self.decide(Decision::Reject);
                    self.verdict = Some(Verdict3 { segment: None });
                    out.push(Verdict3 { segment: None });
                    self.next = Next::Done;
                    (Line::Reject, Milestone::Phase)
                } else {
                    self.next = Next::Choose;
                    (Line::Reject, Milestone::Line)
                }
            }
            Next::Choose => {
                let end = usize::from(self.code[0].is_zero());
                // The code is not zero (else the accept test had stopped), so it has a first bit.
                let plane = self.code[end].first().unwrap_or(PlaneName::Top);
                self.decide(Decision::Clip { end, plane });
                self.last = Last::Chose { end, plane };
                self.next = Next::Intersect { end, plane };
                (Line::Choose, Milestone::Line)
            }
            Next::Intersect { end, plane } => {
                let volume = *self.volume();
                let plane_eq = volume.plane(plane);
                let (p0, p1) = (self.p[0], self.p[1]);
                // The chosen endpoint is beyond the plane and the other one is not (their AND is
                // zero), so the segment is not parallel to it.
                let t = plane_eq.t(p0, p1).unwrap_or(0.0);
                let mut at = tidy(p0 + t * (p1 - p0));
                snap(&mut at, &volume, plane);
                let before = self.p[end];
                self.p[end] = at;
                self.moved[end] |= plane.bit();
                self.code[end] = self.code_of(end);
                self.last = Last::Moved(Move {
                    end,
                    plane,
                    t,
                    before,
                    after: at,
                    other: self.p[1 - end],
                });
                self.start_pass();
                self.next = Next::Accept;
                (Line::Intersect, Milestone::Write)
            }
        };
        Some(StepEvent::new(line, milestone))
    }

    fn info(&self) -> StepInfo {
        let volume = self.volume();
        let narration = match self.last {
            Last::Nothing => format!(
                "Ready to clip P0 = {} to P1 = {} against {}.",
                point3_text(self.fixed.from),
                point3_text(self.fixed.to),
                volume.describe()
            ),
            Last::Code(end) => {
                let code = self.code[end];
                let beyond: Vec<String> = volume
                    .planes()
                    .iter()
                    .filter(|plane| code.has(plane.name))
                    .map(|plane| format!("{} ({})", plane.name.name(), plane.outside_text()))
                    .collect();
                let place = if beyond.is_empty() {
                    "inside the volume".to_owned()
                } else {
                    format!("beyond {}", beyond.join(" and "))
                };
                format!(
                    "{} = {} lies {place}: code{end} = {}.",
                    end_name(end),
                    point3_text(self.p[end]),
                    code.bits()
                )
            }
            Last::AcceptTest { accepted: true } => format!(
                "code0 OR code1 = {} OR {} = 000000: both ends are inside, accept {} to {}.",
                self.code[0].bits(),
                self.code[1].bits(),
                point3_text(self.p[0]),
                point3_text(self.p[1])
            ),
            Last::AcceptTest { accepted: false } => format!(
                "code0 OR code1 = {}: some end is outside, no trivial accept.",
                self.code[0].or(self.code[1]).bits()
            ),
            Last::RejectTest { rejected: true } => {
                let both = self.code[0].and(self.code[1]);
                format!(
                    "code0 AND code1 = {}: both ends lie beyond the {} plane, so the whole segment does: reject.",
                    both.bits(),
                    both.first().map_or("", PlaneName::name)
                )
            }
            Last::RejectTest { rejected: false } => format!(
                "code0 AND code1 = {}: no plane has both ends beyond it, no trivial reject; subdivide.",
                self.code[0].and(self.code[1]).bits()
            ),
            Last::Chose { end, plane } => format!(
                "{} has code {}; its first bit is {}: cut the segment at the {} plane {}.",
                end_name(end),
                self.code[end].bits(),
                plane.name(),
                plane.name(),
                volume.plane(plane).equation()
            ),
            Last::Moved(step) => format!(
                "{} = {}, so {} moves from {} to {}; its code is now {}.",
                volume.plane(step.plane).t_formula(),
                num(step.t),
                end_name(step.end),
                point3_text(step.before),
                point3_text(step.after),
                self.code[step.end].bits()
            ),
        };
        let known = self.codes_known();
        let code_text = |end: usize| {
            if end < known {
                self.code[end].spelled()
            } else {
                "?".to_owned()
            }
        };
        let mut info = StepInfo::new(narration)
            .var("P0", point3_text(self.p[0]))
            .var("P1", point3_text(self.p[1]))
            .var("code0", code_text(0))
            .var("code1", code_text(1));
        if known == 2 {
            info = info
                .var("code0 AND code1", self.code[0].and(self.code[1]).bits())
                .var("code0 OR code1", self.code[0].or(self.code[1]).bits());
        }
        if let Last::Moved(step) = self.last {
            info = info.var("t", step.t);
        }
        let verdict = match self.verdict {
            None => "?",
            Some(Verdict3 { segment: Some(_) }) => "accepted",
            Some(Verdict3 { segment: None }) => "rejected",
        };
        info.var("verdict", verdict)
    }

    fn tables(&self) -> Vec<Table> {
        let volume = self.volume();
        let known = self.codes_known();
        let bit = |end: usize, plane: PlaneName| {
            if end < known {
                if self.code[end].has(plane) { "1" } else { "0" }.to_owned()
            } else {
                String::new()
            }
        };
        let current_plane = match self.last {
            Last::Chose { plane, .. } => Some(plane),
            Last::Moved(step) => Some(step.plane),
            _ => None,
        };
        let bits = Table {
            title: "Outcode bits".to_owned(),
            columns: vec!["bit", "plane", "outside when", "P0", "P1"],
            rows: volume
                .planes()
                .iter()
                .enumerate()
                .map(|(index, plane)| {
                    vec![
                        (index + 1).to_string(),
                        format!("{} {}", plane.name.name(), plane.equation()),
                        plane.outside_text(),
                        bit(0, plane.name),
                        bit(1, plane.name),
                    ]
                })
                .collect(),
            highlight: current_plane.map(PlaneName::index),
        };
        let passes = Table {
            title: "Codes per pass".to_owned(),
            columns: vec!["pass", "code0", "code1", "AND", "OR", "then"],
            rows: self
                .passes
                .iter()
                .enumerate()
                .map(|(index, pass)| {
                    let [a, b] = pass.codes;
                    let then = match pass.decision {
                        None => String::new(),
                        Some(Decision::Accept) => "accept".to_owned(),
                        Some(Decision::Reject) => "reject".to_owned(),
                        Some(Decision::Clip { end, plane }) => {
                            format!("move {} to {}", end_name(end), plane.name())
                        }
                    };
                    vec![
                        (index + 1).to_string(),
                        a.bits(),
                        b.bits(),
                        a.and(b).bits(),
                        a.or(b).bits(),
                        then,
                    ]
                })
                .collect(),
            highlight: self.passes.len().checked_sub(1),
        };
        vec![bits, passes]
    }

    fn scene(&self, _items: &[Verdict3]) -> Scene {
        let volume = self.volume();
        let mut scene = volume_scene(volume);
        let (from, to) = (self.fixed.from, self.fixed.to);
        let [p0, p1] = self.p;
        match self.last {
            Last::Chose { end, plane } => {
                // The plane, grown to show where the current segment crosses it.
                let crossing = volume
                    .plane(plane)
                    .t(p0, p1)
                    .map(|t| p0 + t * (p1 - p0))
                    .into_iter()
                    .chain([self.p[end]])
                    .collect::<Vec<_>>();
                plane_patch(&mut scene, volume, plane, &crossing, Role::Candidate);
            }
            Last::Moved(step) => {
                plane_patch(
                    &mut scene,
                    volume,
                    step.plane,
                    &[step.after],
                    Role::Candidate,
                );
            }
            _ => {}
        }
        // What is cut away so far, dashed; the part still in play, solid.
        if from != p0 {
            scene.segment3(from, p0, Role::Guide, true);
        }
        if to != p1 {
            scene.segment3(p1, to, Role::Guide, true);
        }
        let role = match self.verdict {
            Some(Verdict3 { segment: Some(_) }) => Role::Chosen,
            Some(Verdict3 { segment: None }) => Role::Negative,
            None => Role::Ideal,
        };
        scene.segment3(
            p0,
            p1,
            role,
            self.verdict == Some(Verdict3 { segment: None }),
        );
        let current = match (self.last, self.next) {
            (Last::Moved(step), _) => Some(step.end),
            (Last::Chose { end, .. }, _) | (_, Next::Intersect { end, .. }) => Some(end),
            _ => None,
        };
        if let Last::Moved(step) = self.last {
            scene.point3(step.before, "", Role::Guide);
            scene.segment3(step.before, step.after, Role::Current, true);
        }
        for end in 0..2 {
            let label = format!("{} {}", end_name(end), self.code[end].bits());
            let label = if end < self.codes_known() {
                label
            } else {
                end_name(end).to_owned()
            };
            let role = if current == Some(end) {
                Role::Current
            } else {
                Role::Set
            };
            scene.point3(self.p[end], label, role);
        }
        scene
    }
}

/// Puts a point exactly onto an axis-aligned plane it was computed to lie on.
fn snap(at: &mut DVec3, volume: &ViewVolume, plane: PlaneName) {
    let offset = volume.plane(plane).offset;
    match (volume.volume, plane) {
        (Volume::Parallel, PlaneName::Top) => at.y = offset,
        (Volume::Parallel, PlaneName::Bottom) => at.y = -offset,
        (Volume::Parallel, PlaneName::Right) => at.x = offset,
        (Volume::Parallel, PlaneName::Left) => at.x = -offset,
        (_, PlaneName::Back) => at.z = -offset,
        (_, PlaneName::Front) => at.z = offset,
        _ => {}
    }
}

impl AlgorithmSpec for CohenSutherland3d {
    type Input = Line3ClipInput;
    type Stepper = CohenSutherland3dStepper;

    const META: Meta = Meta {
        id: "clip.cohen_sutherland_3d",
        title: "Cohen-Sutherland in 3D",
        section: "5.4.1",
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

    fn stepper(input: &Line3ClipInput) -> Result<CohenSutherland3dStepper, InputError> {
        let volume = input.view_volume()?;
        let (from, to) = input.endpoints()?;
        Ok(CohenSutherland3dStepper::new(volume, from, to))
    }

    fn output(_input: &Line3ClipInput, items: &[Verdict3]) -> Value {
        line3_output(items)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(input: &Line3ClipInput) -> (Vec<Verdict3>, usize) {
        let mut stepper = CohenSutherland3d::stepper(input).expect("valid");
        let mut out = Vec::new();
        let mut steps = 0;
        while stepper.step(&mut out).is_some() {
            let _ = stepper.info();
            let _ = stepper.tables();
            let _ = stepper.scene(&out);
            steps += 1;
        }
        (out, steps)
    }

    #[test]
    fn presets_run_to_a_verdict() {
        for input in [
            presets::perspective_crossing(),
            presets::parallel_crossing(),
            presets::perspective_bottom(),
            presets::perspective_miss(),
        ] {
            let (out, steps) = run(&input);
            assert_eq!(out.len(), 1, "{input:?}");
            assert!(steps >= 3);
        }
        let (out, _) = run(&presets::perspective_miss());
        assert_eq!(out[0].segment, None);
    }

    #[test]
    fn the_script_example_for_y_equals_1() {
        // From (0, 0, -0.5) to (0.5, 2, -1): t = (1 - 0) / (2 - 0) = 1/2, x = 0.25, z = -0.75 (5.11).
        let input = Line3ClipInput {
            volume: Volume::Parallel,
            zmin: None,
            from: [0.0, 0.0, -0.5],
            to: [0.5, 2.0, -1.0],
        };
        let (out, _) = run(&input);
        let [a, b] = out[0].segment.expect("accepted");
        assert_eq!(a, DVec3::new(0.0, 0.0, -0.5));
        assert_eq!(b, DVec3::new(0.25, 1.0, -0.75));
    }
}
