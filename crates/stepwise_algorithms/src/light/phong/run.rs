//! The run: the lighting equation evaluated once by the model, then recorded term by term, each
//! listing line with the numbers it produced and why; the variables and the table of terms.

use stepwise_core::{Milestone, Scene, StepInfo, Table};

use super::{LightOutput, Line, PhongInput, Written};
use crate::color::{num, triple};
use crate::light::model::{LightTerms, Lighting, Specular};
use crate::trace::{Recorder, Snapshot, TraceStepper};
use crate::transform::vector::{dot, length, text};

/// How far the run has got overall.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Default)]
pub enum Stage {
    /// Nothing computed yet.
    #[default]
    Start,
    /// N and V are unit vectors.
    Unit,
    /// The ambient term is known.
    Ambient,
    /// The lights are being evaluated.
    Lights,
    /// The sum is known.
    Sum,
    /// The overflow check is done.
    Overflow,
    /// Depth cueing is done.
    DepthCue,
    /// The result is returned.
    Done,
}

/// How far the run has got with one light, in listing order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Default)]
pub enum Reached {
    /// Not started.
    #[default]
    Nothing,
    /// L and d_L.
    Direction,
    /// f_att.
    Attenuation,
    /// Warn's factor (spots only).
    Spot,
    /// N·L.
    Cosine,
    /// The diffuse colour.
    Diffuse,
    /// R or H.
    Mirror,
    /// (R·V)^n or (N·H)^n.
    Power,
    /// The specular colour.
    Specular,
    /// The light's total.
    Total,
}

/// What the run knows after a line: the model's evaluation, shown as far as the run has got.
#[derive(Debug, Clone, PartialEq)]
pub struct PhongState {
    /// The input.
    pub input: PhongInput,
    /// Every term, from [`crate::light::model::evaluate`].
    pub lit: Lighting,
    /// How far the run has got.
    pub stage: Stage,
    /// How far each light has got.
    pub reached: Vec<Reached>,
    /// The light being evaluated.
    pub current: Option<usize>,
    /// s_0 and the depth-cued intensity, once computed.
    pub cued: Option<(f64, [f64; 3])>,
}

impl PhongState {
    /// Light `index`'s terms with how far the run has got with it.
    pub fn light(&self, index: usize) -> Option<(&LightTerms, Reached)> {
        let terms = self.lit.lights.get(index)?;
        Some((terms, self.reached.get(index).copied().unwrap_or_default()))
    }

    /// Whether the model uses the halfway vector.
    pub fn halfway(&self) -> bool {
        self.input.specular == Specular::Halfway
    }

    /// The result once returned: the depth-cued intensity if cued, else the sum.
    pub fn result(&self) -> Option<[f64; 3]> {
        (self.stage == Stage::Done).then(|| self.cued.map_or(self.lit.intensity, |(_, c)| c))
    }

    /// The light's name: `light 2`, or `the light` when there is only one.
    pub fn light_name(&self, index: usize) -> String {
        if self.input.lights.len() == 1 {
            "the light".to_owned()
        } else {
            format!("light {}", index + 1)
        }
    }

    /// A vector's label with the light's number when there are several: `L`, `L2`.
    pub fn vector_label(&self, name: &str, index: usize) -> String {
        if self.input.lights.len() == 1 {
            name.to_owned()
        } else {
            format!("{name}{}", index + 1)
        }
    }
}

/// The angle in degrees whose cosine is `cosine` (clamped into [-1, 1] against rounding).
pub fn degrees(cosine: f64) -> f64 {
    cosine.clamp(-1.0, 1.0).acos().to_degrees()
}

/// The angle whose cosine is `cosine` as the narration writes it: in degrees, to a tenth.
pub fn angle_text(cosine: f64) -> String {
    num((degrees(cosine) * 10.0).round() / 10.0)
}

fn dash() -> String {
    "-".to_owned()
}

/// `value` as text once `known`.
fn shown(known: bool, value: impl FnOnce() -> String) -> String {
    if known { value() } else { dash() }
}

/// Channel names of the colours that exceed 1.
pub fn overflowing(intensity: [f64; 3]) -> Vec<&'static str> {
    intensity
        .iter()
        .zip(["red", "green", "blue"])
        .filter(|(c, _)| **c > 1.0)
        .map(|(_, name)| name)
        .collect()
}

impl PhongState {
    /// The variables of the light being evaluated, each once computed.
    fn light_vars(&self, info: StepInfo) -> StepInfo {
        let current = self.current.and_then(|i| self.light(i));
        let at = |level: Reached| current.filter(|(_, reached)| *reached >= level);
        let light = self.current.map_or_else(dash, |i| {
            format!("{} of {}", i + 1, self.input.lights.len())
        });
        let lit_at = |level: Reached| at(level).filter(|(t, _)| !t.behind());
        let (mirror_name, cosine_name, power_name) = if self.halfway() {
            ("H", "N·H", "(N·H)^n")
        } else {
            ("R", "R·V", "(R·V)^n")
        };
        info.var("light", light)
            .var(
                "d_L",
                at(Reached::Direction).map_or_else(dash, |(t, _)| num(t.distance)),
            )
            .var(
                "L",
                at(Reached::Direction).map_or_else(dash, |(t, _)| text(t.l)),
            )
            .var(
                "c1 + c2 d + c3 d²",
                at(Reached::Attenuation).map_or_else(dash, |(t, _)| num(t.denominator)),
            )
            .var(
                "f_att",
                at(Reached::Attenuation).map_or_else(dash, |(t, _)| num(t.f_att)),
            )
            .var(
                "-L·L'",
                at(Reached::Spot)
                    .and_then(|(t, _)| t.spot)
                    .map_or_else(dash, |s| num(s.cosine)),
            )
            .var(
                "spot factor",
                at(Reached::Spot)
                    .and_then(|(t, _)| t.spot)
                    .map_or_else(dash, |s| num(s.factor)),
            )
            .var(
                "I_p",
                at(Reached::Attenuation).map_or_else(dash, |(t, reached)| {
                    // Before Warn's factor is applied a spot's I_p is not known yet.
                    if t.spot.is_some() && reached < Reached::Spot {
                        dash()
                    } else {
                        triple(t.ip)
                    }
                }),
            )
            .var(
                "N·L",
                at(Reached::Cosine).map_or_else(dash, |(t, _)| num(t.n_dot_l_raw)),
            )
            .var(
                "diffuse",
                lit_at(Reached::Diffuse).map_or_else(dash, |(t, _)| triple(t.diffuse)),
            )
            .var(
                mirror_name,
                lit_at(Reached::Mirror)
                    .map_or_else(dash, |(t, _)| text(if self.halfway() { t.h } else { t.r })),
            )
            .var(
                cosine_name,
                lit_at(Reached::Power).map_or_else(dash, |(t, _)| num(t.specular_cosine_raw)),
            )
            .var(
                power_name,
                lit_at(Reached::Power).map_or_else(dash, |(t, _)| num(t.specular_power)),
            )
            .var(
                "specular",
                lit_at(Reached::Specular).map_or_else(dash, |(t, _)| triple(t.specular)),
            )
            .var(
                "I_i",
                at(Reached::Total).map_or_else(dash, |(t, _)| triple(t.total)),
            )
    }
}

impl Snapshot for PhongState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let lit = &self.lit;
        let info = info
            .var("N", shown(self.stage >= Stage::Unit, || text(lit.n)))
            .var("V", shown(self.stage >= Stage::Unit, || text(lit.v)))
            .var(
                "I_a k_a O_d",
                shown(self.stage >= Stage::Ambient, || triple(lit.ambient)),
            );
        let info = self.light_vars(info);
        let result = self.result();
        info.var(
            "I",
            shown(self.stage >= Stage::Sum, || triple(lit.intensity)),
        )
        .var(
            "overflow",
            shown(self.stage >= Stage::Overflow, || {
                let channels = overflowing(lit.intensity);
                if channels.is_empty() {
                    "none".to_owned()
                } else {
                    channels.join(", ")
                }
            }),
        )
        .var("s_0", self.cued.map_or_else(dash, |(s, _)| num(s)))
        .var(
            "depth cued",
            self.cued.map_or_else(dash, |(_, cued)| triple(cued)),
        )
        .var(
            "shown",
            result.map_or_else(dash, |r| triple(r.map(|c| c.clamp(0.0, 1.0)))),
        )
    }

    fn tables(&self) -> Vec<Table> {
        let columns = if self.halfway() {
            vec![
                "term", "d_L", "f_att", "spot", "N·L", "N·H", "s", "diffuse", "specular", "I_i",
            ]
        } else {
            vec![
                "term", "d_L", "f_att", "spot", "N·L", "R·V", "s", "diffuse", "specular", "I_i",
            ]
        };
        let mut rows = Vec::new();
        let blank = |name: String, total: String| {
            let mut row = vec![name];
            row.extend(std::iter::repeat_n(dash(), 8));
            row.push(total);
            row
        };
        rows.push(blank(
            "ambient".to_owned(),
            shown(self.stage >= Stage::Ambient, || triple(self.lit.ambient)),
        ));
        for index in 0..self.lit.lights.len() {
            let Some((t, reached)) = self.light(index) else {
                continue;
            };
            let lit = !t.behind();
            let cell = |level: Reached, value: &dyn Fn() -> String| shown(reached >= level, value);
            rows.push(vec![
                format!("light {}", index + 1),
                cell(Reached::Direction, &|| num(t.distance)),
                cell(Reached::Attenuation, &|| num(t.f_att)),
                cell(Reached::Spot, &|| {
                    t.spot.map_or_else(dash, |s| num(s.factor))
                }),
                cell(Reached::Cosine, &|| num(t.n_dot_l)),
                shown(lit && reached >= Reached::Power, || num(t.specular_cosine)),
                shown(lit && reached >= Reached::Power, || num(t.specular_power)),
                cell(Reached::Diffuse, &|| triple(t.diffuse)),
                cell(Reached::Specular, &|| triple(t.specular)),
                cell(Reached::Total, &|| triple(t.total)),
            ]);
        }
        rows.push(blank(
            "sum I".to_owned(),
            shown(self.stage >= Stage::Sum, || triple(self.lit.intensity)),
        ));
        let highlight = match self.stage {
            Stage::Ambient => Some(0),
            Stage::Lights => self.current.map(|i| i + 1),
            Stage::Sum | Stage::Overflow => Some(rows.len() - 1),
            _ => None,
        };
        vec![Table {
            title: "the lighting equation, term by term".to_owned(),
            columns,
            rows,
            highlight,
        }]
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        self.picture()
    }
}

/// The light's terms as the output lists them.
fn output_of(t: &LightTerms) -> LightOutput {
    LightOutput {
        f_att: t.f_att,
        n_dot_l: t.n_dot_l,
        specular_cosine: t.specular_cosine,
        spot: t.spot.map(|s| s.factor),
        diffuse: t.diffuse,
        specular: t.specular,
    }
}

/// `a × b × ...` of the factors as text.
fn product(factors: &[String]) -> String {
    factors.join(" × ")
}

/// Records the evaluation line by line.
pub fn run(input: &PhongInput) -> TraceStepper<PhongState> {
    let lit = input.lighting();
    let count = input.lights.len();
    let mut st = PhongState {
        input: input.clone(),
        lit: lit.clone(),
        stage: Stage::Start,
        reached: vec![Reached::Nothing; count],
        current: None,
        cued: None,
    };
    let term = if st.halfway() {
        "the halfway vector's (N·H)^n"
    } else {
        "Phong's (R·V)^n"
    };
    let mut rec = Recorder::new(
        format!(
            "Light the point P = {} with the normal {}, seen from {}, by {} with {term} as the \
             specular term.",
            text(input.point),
            text(input.normal),
            text(input.viewer),
            crate::transform::counted(count, "light", "lights")
        ),
        &st,
    );
    unit_vectors(&mut rec, &mut st);
    ambient(&mut rec, &mut st);
    st.stage = Stage::Lights;
    for index in 0..count {
        one_light(&mut rec, &mut st, index);
    }
    st.current = None;
    sum(&mut rec, &mut st);
    overflow(&mut rec, &mut st);
    depth_cue(&mut rec, &mut st);
    st.stage = Stage::Done;
    let result = st.result().unwrap_or(lit.intensity);
    let clamped = result.map(|c| c.clamp(0.0, 1.0));
    let shown_as = if result.iter().all(|c| (0.0..=1.0).contains(c)) {
        String::new()
    } else {
        format!(", shown as {}", triple(clamped))
    };
    let what = if st.cued.is_some() {
        "the depth-cued intensity"
    } else {
        "the intensity"
    };
    rec.write(
        Line::Return,
        Milestone::Phase,
        format!("The point's colour is {what} {}{shown_as}.", triple(result)),
        &st,
        Vec::new(),
    );
    rec.finish()
}

fn unit_vectors(rec: &mut Recorder<PhongState>, st: &mut PhongState) {
    let input = &st.input;
    let lit = &st.lit;
    let to_viewer = crate::transform::vector::sub(input.viewer, input.point);
    let n_dot_v = dot(lit.n, lit.v);
    let side = if n_dot_v > 0.0 {
        format!(
            "N·V = {}: the viewer is in front of the surface.",
            num(n_dot_v)
        )
    } else {
        format!(
            "N·V = {} ≤ 0: the viewer sees the surface from behind, where back-face culling \
             would drop it; the terms are computed all the same.",
            num(n_dot_v)
        )
    };
    let narration = format!(
        "N = {} / {} = {}; V = {} / {} = {}. At unit length their dot products with L are the \
         cosines the model needs. {side}",
        text(input.normal),
        num(length(input.normal)),
        text(lit.n),
        text(to_viewer),
        num(length(to_viewer)),
        text(lit.v)
    );
    st.stage = Stage::Unit;
    rec.line(Line::Unit, narration, st);
}

fn ambient(rec: &mut Recorder<PhongState>, st: &mut PhongState) {
    let input = &st.input;
    let narration = format!(
        "I_a k_a O_d = {} × {} × {} = {}: the light scattered everywhere, the same from every \
         direction; a surface that no light reaches still shows this much.",
        triple(input.ambient),
        num(input.material.ka),
        triple(input.material.od),
        triple(st.lit.ambient)
    );
    st.stage = Stage::Ambient;
    let ambient = st.lit.ambient;
    rec.write(
        Line::Ambient,
        Milestone::Line,
        narration,
        st,
        vec![Written::Ambient(ambient)],
    );
}

/// Records one light's lines.
fn one_light(rec: &mut Recorder<PhongState>, st: &mut PhongState, index: usize) {
    let (Some(light), Some(t)) = (
        st.input.lights.get(index).copied(),
        st.lit.lights.get(index).copied(),
    ) else {
        return;
    };
    let material = st.input.material;
    let name = st.light_name(index);
    st.current = Some(index);
    let mut step = |st: &mut PhongState, reached: Reached, line: Line, narration: String| {
        st.reached[index] = reached;
        rec.line(line, narration, st);
    };
    let offset = crate::transform::vector::sub(light.position, st.input.point);
    step(
        st,
        Reached::Direction,
        Line::ToLight,
        format!(
            "{}: P_i - P = {}, d_L = {}, L = {}: the unit vector towards the light.",
            crate::light::capitalized(&name),
            text(offset),
            num(t.distance),
            text(t.l)
        ),
    );
    step(
        st,
        Reached::Attenuation,
        Line::Attenuation,
        attenuation_text(&light.attenuation, &t),
    );
    if let (Some(spot), Some(terms)) = (light.spot, t.spot) {
        let narration = if terms.cosine <= 0.0 {
            format!(
                "-L·L' = {} ≤ 0: the point lies {}° off the spot's axis, behind the spot, so the \
                 factor is 0 and I_p = {}.",
                num(terms.cosine),
                angle_text(terms.cosine),
                triple(t.ip)
            )
        } else {
            format!(
                "-L·L' = cos γ = {}: the point lies γ = {}° off the spot's axis L' = {}. \
                 max(cos γ, 0)^p = {}^{} = {}, so I_p = {} × {} = {}.",
                num(terms.cosine),
                angle_text(terms.cosine),
                text(terms.direction),
                num(terms.cosine),
                num(spot.p),
                num(terms.factor),
                triple(light.intensity),
                num(terms.factor),
                triple(t.ip)
            )
        };
        step(st, Reached::Spot, Line::Spot, narration);
    }
    if t.behind() {
        step(
            st,
            Reached::Cosine,
            Line::Cosine,
            format!(
                "N·L = {} ≤ 0 (θ = {}°): {name} is behind the surface, so it adds neither \
                 diffuse nor specular light; its remaining lines are skipped.",
                num(t.n_dot_l_raw),
                angle_text(t.n_dot_l_raw)
            ),
        );
    } else {
        lit_light(st, &mut step, &t, &material, light.intensity);
    }
    let narration = if t.behind() {
        format!(
            "{} adds nothing: I_i = {}.",
            crate::light::capitalized(&name),
            triple(t.total)
        )
    } else {
        format!(
            "{} adds I_i = diffuse + specular = {} + {} = {}.",
            crate::light::capitalized(&name),
            triple(t.diffuse),
            triple(t.specular),
            triple(t.total)
        )
    };
    st.reached[index] = Reached::Total;
    rec.write(
        Line::Total,
        Milestone::Write,
        narration,
        st,
        vec![Written::Light(output_of(&t))],
    );
}

/// The lines of a light in front of the surface: N·L, diffuse, R or H, the power, specular.
fn lit_light(
    st: &mut PhongState,
    step: &mut impl FnMut(&mut PhongState, Reached, Line, String),
    t: &LightTerms,
    material: &crate::light::model::Material,
    intensity: [f64; 3],
) {
    let ip = if t.spot.is_some() {
        triple(t.ip)
    } else {
        triple(intensity)
    };
    step(
        st,
        Reached::Cosine,
        Line::Cosine,
        format!(
            "N·L = cos θ = {} (θ = {}°): the light falls on the front; a beam of unit width \
             covers 1 / cos θ of the surface, so the surface gets cos θ of it (Lambert).",
            num(t.n_dot_l_raw),
            angle_text(t.n_dot_l_raw)
        ),
    );
    step(
        st,
        Reached::Diffuse,
        Line::Diffuse,
        format!(
            "diffuse = {} = {}: matte reflection, the same from every viewing direction.",
            product(&[
                num(t.f_att),
                ip.clone(),
                num(material.kd),
                triple(material.od),
                num(t.n_dot_l)
            ]),
            triple(t.diffuse)
        ),
    );
    let v = st.lit.v;
    let n = st.lit.n;
    let (mirror_line, mirror_text) = if st.halfway() {
        let sum = crate::transform::vector::add(t.l, v);
        let narration = if length(sum) > 0.0 {
            format!(
                "L + V = {}, |L + V| = {}: H = {}, midway between L and V. The highlight is \
                 brightest where H = N.",
                text(sum),
                num(length(sum)),
                text(t.h)
            )
        } else {
            "L + V = 0: the light is exactly opposite the viewer, so there is no halfway \
             direction; H = 0 and there is no highlight."
                .to_owned()
        };
        (Line::Halfway, narration)
    } else {
        (
            Line::Reflect,
            format!(
                "R = 2N(N·L) - L = 2 × {} × {} - {} = {}: L mirrored about N, where a perfect \
                 mirror would send the light.",
                num(t.n_dot_l_raw),
                text(n),
                text(t.l),
                text(t.r)
            ),
        )
    };
    step(st, Reached::Mirror, mirror_line, mirror_text);
    step(
        st,
        Reached::Power,
        power_line(st.halfway()),
        power_text(st, t, material.n),
    );
    step(
        st,
        Reached::Specular,
        Line::Specular,
        format!(
            "specular = {} = {}: the highlight, in the specular colour O_s.",
            product(&[
                num(t.f_att),
                ip,
                num(material.ks),
                triple(material.os),
                num(t.specular_power)
            ]),
            triple(t.specular)
        ),
    );
}

fn power_line(halfway: bool) -> Line {
    if halfway {
        Line::PowerNh
    } else {
        Line::PowerRv
    }
}

/// The highlight's narration: the angle, the power and how sharp n makes it.
fn power_text(st: &PhongState, t: &LightTerms, n: f64) -> String {
    let (name, angle) = if st.halfway() {
        ("N·H", "β")
    } else {
        ("R·V", "α")
    };
    let half = 0.5_f64.powf(1.0 / n.max(1e-9));
    let sharpness = if n > 0.0 {
        format!(
            " With n = {}, cos^n falls to one half at {} = {}°.",
            num(n),
            angle,
            angle_text(half)
        )
    } else {
        " With n = 0 the power is 1 at every angle: no highlight shape at all.".to_owned()
    };
    if t.specular_cosine_raw <= 0.0 {
        return format!(
            "{name} = {} ≤ 0: the viewer is 90° or more from the highlight's direction, so it \
             counts as 0 and s = {}.",
            num(t.specular_cosine_raw),
            num(t.specular_power)
        );
    }
    let compare = if st.halfway() {
        format!(
            " (R·V would give α = {}°: β is smaller, so the same n gives a broader highlight.)",
            angle_text(dot(t.r, st.lit.v))
        )
    } else {
        String::new()
    };
    format!(
        "{name} = cos {angle} = {} ({angle} = {}°){compare}: s = {}^{} = {}.{sharpness}",
        num(t.specular_cosine_raw),
        angle_text(t.specular_cosine_raw),
        num(t.specular_cosine),
        num(n),
        num(t.specular_power)
    )
}

fn attenuation_text(c: &[f64; 3], t: &LightTerms) -> String {
    let d = num(t.distance);
    let sum = format!(
        "c1 + c2 d_L + c3 d_L² = {} + {}·{d} + {}·{d}² = {}",
        num(c[0]),
        num(c[1]),
        num(c[2]),
        num(t.denominator)
    );
    if t.denominator <= 0.0 {
        format!("{sum}: no attenuation is given, so f_att = 1.")
    } else if t.denominator < 1.0 {
        format!(
            "{sum}; 1 / {} = {} would make the light brighter than itself, so the min caps \
             f_att at 1.",
            num(t.denominator),
            num(1.0 / t.denominator)
        )
    } else if t.f_att >= 1.0 {
        format!("{sum}, so f_att = 1: the light does not fade.")
    } else {
        format!(
            "{sum}, so f_att = 1 / {} = {}: {}% of the light arrives.",
            num(t.denominator),
            num(t.f_att),
            num((t.f_att * 1000.0).round() / 10.0)
        )
    }
}

fn sum(rec: &mut Recorder<PhongState>, st: &mut PhongState) {
    let mut parts = vec![triple(st.lit.ambient)];
    parts.extend(st.lit.lights.iter().map(|t| triple(t.total)));
    let narration = format!(
        "I = I_amb + Σ I_i = {} = {}, not clamped yet. Each light adds its own share, so \
         every light makes the point brighter.",
        parts.join(" + "),
        triple(st.lit.intensity)
    );
    st.stage = Stage::Sum;
    let intensity = st.lit.intensity;
    rec.write(
        Line::Sum,
        Milestone::Write,
        narration,
        st,
        vec![Written::Intensity(intensity)],
    );
}

fn overflow(rec: &mut Recorder<PhongState>, st: &mut PhongState) {
    let channels = overflowing(st.lit.intensity);
    let narration = if st.lit.overflows() {
        format!(
            "I = {}: {} above 1, more than a display can show, so it is clamped to {}; the \
             colour turns paler where a channel saturates. Dimmer lights or smaller \
             coefficients would avoid it.",
            triple(st.lit.intensity),
            channels.join(" and "),
            triple(st.lit.clamped())
        )
    } else {
        format!(
            "Every channel of I = {} is at most 1: nothing to clamp.",
            triple(st.lit.intensity)
        )
    };
    st.stage = Stage::Overflow;
    rec.line(Line::Overflow, narration, st);
}

fn depth_cue(rec: &mut Recorder<PhongState>, st: &mut PhongState) {
    let Some(cue) = st.input.depth_cue else {
        return;
    };
    let z = st.input.point[2];
    let share = cue.share(z);
    let cued = cue.apply(st.lit.intensity, z);
    let (low, high) = (cue.z_back.min(cue.z_front), cue.z_back.max(cue.z_front));
    let s_text = if (low..=high).contains(&z) {
        format!(
            "s_0 = s_b + (z_0 - z_b)(s_f - s_b) / (z_f - z_b) = {} + ({} - {})·({} - {}) / ({} \
             - {}) = {}",
            num(cue.s_back),
            num(z),
            num(cue.z_back),
            num(cue.s_front),
            num(cue.s_back),
            num(cue.z_front),
            num(cue.z_back),
            num(share)
        )
    } else {
        let (side, value) = if (z - cue.z_back).abs() < (z - cue.z_front).abs() {
            ("z_b", "s_b")
        } else {
            ("z_f", "s_f")
        };
        format!(
            "z_0 lies outside [z_b, z_f] beyond {side}, so s_0 = {value} = {}",
            num(share)
        )
    };
    let narration = format!(
        "z_0 = {}: {s_text}. I = s_0 I + (1 - s_0) I_dc = {} × {} + {} × {} = {}: {}% of the \
         atmosphere's colour is mixed in.",
        num(z),
        num(share),
        triple(st.lit.intensity),
        num(1.0 - share),
        triple(cue.color),
        triple(cued),
        num(((1.0 - share) * 1000.0).round() / 10.0)
    );
    st.stage = Stage::DepthCue;
    st.cued = Some((share, cued));
    rec.write(
        Line::DepthCue,
        Milestone::Line,
        narration,
        st,
        vec![Written::DepthCued(cued)],
    );
}
