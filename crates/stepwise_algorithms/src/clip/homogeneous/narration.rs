//! Narration text.

use std::fmt::Write as _;

use stepwise_core::DVec3;

use super::region::{condition_text, inside, plane_equation, point4_text};
use super::stepper::{Fixed, Last, Outcome, end_name};
use super::{HomogeneousStepper, Region};
use crate::clip::volume::{Cut, PlaneName};
use crate::clip::{num, point3_text};

pub(super) fn given_text(fixed: &Fixed, end: usize) -> String {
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

impl HomogeneousStepper {
    /// What the last step did, in a sentence or two.
    pub(super) fn narration(&self) -> String {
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
