//! The listing, the state after each line, and the recorded run with its narration.

use stepwise_core::{Milestone, Scene, StepInfo, Table};

use super::{MEDIA, RefractionInput, critical_angle, degrees, dot_text, index_text, opt, opt_vec};
use crate::color::num;
use crate::trace::{Recorder, Snapshot, TraceStepper};
use crate::transform::vector::{add, dot, length, normalized, scale, text};

stepwise_core::listing! {
    /// The lines of the listing.
    pub enum Line {
        /// Unit vectors.
        Normalize => "I = I / |I|;   N = N / |N|",
        /// The cosine of the angle of incidence.
        CosineI => "C_i = N · (-I)                  -- cos θ_i; > 0: N faces the ray",
        /// The ratio of the indices.
        Ratio => "η = η_i / η_t                   -- the script's η_it = S_t / S_i (8.24)",
        /// C_t² from Snell's law.
        Radicand => "k = 1 + η² (C_i² - 1)           -- 1 - η² S_i², which is C_t²",
        /// The decision.
        Total => "if k < 0: total internal reflection, no T",
        /// The cosine of the angle of refraction.
        CosineT => "C_t = √k                        -- cos θ_t",
        /// The refracted direction.
        Refracted => "T = η I + (η C_i - C_t) N       -- refracted; 8.3 calls T \"reflected\"",
        /// Snell's law checked.
        Snell => "θ_i = acos C_i, θ_t = acos C_t:   η_i sin θ_i = η_t sin θ_t",
        /// The mirror direction.
        Reflected => "R = I + 2 C_i N                  -- (8.12) with L = -I",
        /// The result.
        Return => "return T, R",
    }
}

/// What is written for good.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Written {
    /// The refracted direction T.
    Refracted([f64; 3]),
    /// The reflected direction R.
    Reflected([f64; 3]),
}

/// The values known after a line.
#[derive(Debug, Clone, PartialEq)]
pub struct RefractionState {
    /// The input as given.
    pub input: RefractionInput,
    /// I / |I|.
    pub i: Option<[f64; 3]>,
    /// N / |N|.
    pub n: Option<[f64; 3]>,
    /// C_i = N · (-I).
    pub c_i: Option<f64>,
    /// η = η_i / η_t.
    pub eta: Option<f64>,
    /// k = 1 + η² (C_i² - 1).
    pub radicand: Option<f64>,
    /// Whether the ray is totally reflected, once decided.
    pub total: Option<bool>,
    /// C_t = √k.
    pub c_t: Option<f64>,
    /// T.
    pub t: Option<[f64; 3]>,
    /// θ_i and θ_t in degrees, once checked.
    pub angles: Option<(f64, f64)>,
    /// R.
    pub r: Option<[f64; 3]>,
}

impl RefractionState {
    fn new(input: &RefractionInput) -> Self {
        Self {
            input: input.clone(),
            i: None,
            n: None,
            c_i: None,
            eta: None,
            radicand: None,
            total: None,
            c_t: None,
            t: None,
            angles: None,
            r: None,
        }
    }
}

impl Snapshot for RefractionState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let angle = |pick: fn((f64, f64)) -> f64| {
            self.angles
                .map_or_else(|| "-".to_owned(), |a| degrees(pick(a)))
        };
        let t = match self.total {
            Some(true) => "none (total internal reflection)".to_owned(),
            _ => opt_vec(self.t),
        };
        info.var("I", text(self.input.incident))
            .var("N", text(self.input.normal))
            .var("I / |I|", opt_vec(self.i))
            .var("N / |N|", opt_vec(self.n))
            .var("C_i", opt(self.c_i))
            .var("η", opt(self.eta))
            .var("k", opt(self.radicand))
            .var("C_t", opt(self.c_t))
            .var("T", t)
            .var("θ_i", angle(|a| a.0))
            .var("θ_t", angle(|a| a.1))
            .var("R", opt_vec(self.r))
    }

    fn tables(&self) -> Vec<Table> {
        let rows = MEDIA
            .iter()
            .map(|(name, index)| {
                let here = [("η_i", self.input.eta_i), ("η_t", self.input.eta_t)]
                    .iter()
                    .filter(|(_, n)| (n - index).abs() < 5e-5)
                    .map(|(which, _)| *which)
                    .collect::<Vec<_>>()
                    .join(", ");
                vec![(*name).to_owned(), num(*index), here]
            })
            .collect();
        vec![Table {
            title: "indices of refraction (Fig. 8.18)".to_owned(),
            columns: vec!["medium", "η", "here"],
            rows,
            highlight: MEDIA
                .iter()
                .position(|(_, n)| (n - self.input.eta_t).abs() < 5e-5),
        }]
    }
    fn scene(&self, _items: &[Written]) -> Scene {
        self.picture()
    }
}

/// Records the computation line by line.
#[allow(
    clippy::too_many_lines,
    reason = "the listing's lines in order, each with its narration"
)]
pub fn run(input: &RefractionInput) -> TraceStepper<RefractionState> {
    let mut st = RefractionState::new(input);
    let mut rec = Recorder::new(
        format!(
            "A ray along I = {} meets a surface with normal N = {}, passing from {} into {}.",
            text(input.incident),
            text(input.normal),
            index_text("η_i", input.eta_i),
            index_text("η_t", input.eta_t)
        ),
        &st,
    );
    let (Some(i), Some(n)) = (normalized(input.incident), normalized(input.normal)) else {
        // Validation refuses such inputs; an empty record is all that is left to show.
        return rec.finish();
    };
    st.i = Some(i);
    st.n = Some(n);
    let unit = |given: [f64; 3], name: &str, unit: [f64; 3]| {
        let l = length(given);
        if (l - 1.0).abs() < 1e-12 {
            format!("{name} = {} is unit already", text(unit))
        } else {
            format!(
                "|{name}| = {}, so {name} = {} / {} = {}",
                num(l),
                text(given),
                num(l),
                text(unit)
            )
        }
    };
    rec.line(
        Line::Normalize,
        format!(
            "{}; {}. Only for unit vectors are the dot products below cosines.",
            unit(input.incident, "I", i),
            unit(input.normal, "N", n)
        ),
        &st,
    );
    let c_i = -dot(n, i);
    let theta_i = c_i.clamp(-1.0, 1.0).acos().to_degrees();
    st.c_i = Some(c_i);
    rec.line(
        Line::CosineI,
        format!(
            "C_i = N · (-I) = -{} = {} = cos θ_i, so θ_i = {}. It is positive: N points to the \
             side the ray comes from, as the derivation assumes.",
            dot_text(n, i),
            num(c_i),
            degrees(theta_i)
        ),
        &st,
    );
    let eta = input.eta_i / input.eta_t;
    st.eta = Some(eta);
    let bending = if eta < 1.0 {
        "η < 1: the ray enters a denser medium and bends toward the normal".to_owned()
    } else if eta > 1.0 {
        let critical = critical_angle(input).unwrap_or(90.0);
        format!(
            "η > 1: the ray enters a thinner medium and bends away from the normal; beyond \
             the critical angle θ_c = asin(η_t / η_i) = {} it cannot leave at all",
            degrees(critical)
        )
    } else {
        "η = 1: both sides have the same index, so the ray goes straight on".to_owned()
    };
    rec.line(
        Line::Ratio,
        format!(
            "η = η_i / η_t = {} / {} = {} (the script's η_it; by Snell's law also \
             sin θ_t / sin θ_i). {bending}.",
            num(input.eta_i),
            num(input.eta_t),
            num(eta)
        ),
        &st,
    );
    let radicand = 1.0 + eta * eta * (c_i * c_i - 1.0);
    st.radicand = Some(radicand);
    rec.line(
        Line::Radicand,
        format!(
            "k = 1 + η² (C_i² - 1) = 1 + {} · ({} - 1) = {}. This is 1 - η² sin² θ_i = \
             1 - sin² θ_t by Snell's law: if it is not negative, it is C_t².",
            num(eta * eta),
            num(c_i * c_i),
            num(radicand)
        ),
        &st,
    );
    let total = radicand < 0.0;
    st.total = Some(total);
    let sin_t = eta * (1.0 - c_i * c_i).max(0.0).sqrt();
    let decision = if total {
        format!(
            "k = {} < 0: sin θ_t would have to be η sin θ_i = {} > 1, and no angle has that. \
             Total internal reflection: θ_i = {} is beyond the critical angle {}, so no light \
             enters the second medium and T does not exist (output null).",
            num(radicand),
            num(sin_t),
            degrees(theta_i),
            degrees(critical_angle(input).unwrap_or(90.0))
        )
    } else if let Some(critical) = critical_angle(input) {
        let grazing = if radicand == 0.0 {
            "; exactly at the critical angle, T runs along the surface"
        } else {
            ""
        };
        format!(
            "k = {} ≥ 0: the ray gets through, as θ_i = {} does not exceed the critical angle \
             {}{grazing}.",
            num(radicand),
            degrees(theta_i),
            degrees(critical)
        )
    } else {
        format!(
            "k = {} ≥ 0: the ray gets through. Into a medium at least as dense, k ≥ 1 - η² ≥ 0 \
             whatever the angle: no total internal reflection is possible.",
            num(radicand)
        )
    };
    rec.write(Line::Total, Milestone::Phase, decision, &st, Vec::new());
    if !total {
        let c_t = radicand.sqrt();
        st.c_t = Some(c_t);
        rec.line(
            Line::CosineT,
            format!("C_t = √k = √{} = {} = cos θ_t.", num(radicand), num(c_t)),
            &st,
        );
        let beta = eta * c_i - c_t;
        let t = add(scale(eta, i), scale(beta, n));
        st.t = Some(t);
        rec.write(
            Line::Refracted,
            Milestone::Write,
            format!(
                "T = η I + (η C_i - C_t) N = {} · {} + ({} · {} - {}) · {} = {}. |T| = {}: the \
                 second equation of the derivation, T · T = 1, made it a unit vector, and as a \
                 combination of I and N it lies in their plane.",
                num(eta),
                text(i),
                num(eta),
                num(c_i),
                num(c_t),
                text(n),
                text(t),
                num(length(t))
            ),
            &st,
            vec![Written::Refracted(t)],
        );
        let theta_t = c_t.clamp(-1.0, 1.0).acos().to_degrees();
        st.angles = Some((theta_i, theta_t));
        let left = input.eta_i * theta_i.to_radians().sin();
        let right = input.eta_t * theta_t.to_radians().sin();
        let verdict = if (left - right).abs() <= 1e-9 * left.abs().max(1.0) {
            "equal: Snell's law (8.22) holds".to_owned()
        } else {
            format!("they differ by {}", num(left - right))
        };
        let turn = if theta_t < theta_i - 1e-9 {
            "T bends toward the normal"
        } else if theta_t > theta_i + 1e-9 {
            "T bends away from the normal"
        } else {
            "T goes straight on"
        };
        rec.line(
            Line::Snell,
            format!(
                "θ_i = acos {} = {}, θ_t = acos {} = {}; {turn}. η_i sin θ_i = {} · {} = {} and \
                 η_t sin θ_t = {} · {} = {}: {verdict}.",
                num(c_i),
                degrees(theta_i),
                num(c_t),
                degrees(theta_t),
                num(input.eta_i),
                num(theta_i.to_radians().sin()),
                num(left),
                num(input.eta_t),
                num(theta_t.to_radians().sin()),
                num(right)
            ),
            &st,
        );
    }
    let r = add(i, scale(2.0 * c_i, n));
    st.r = Some(r);
    let theta_r = dot(r, n).clamp(-1.0, 1.0).acos().to_degrees();
    let share = if total {
        " With total internal reflection, all the light goes this way."
    } else {
        " The part of the light that does not enter goes this way."
    };
    rec.write(
        Line::Reflected,
        Milestone::Write,
        format!(
            "R = I + 2 C_i N = {} + 2 · {} · {} = {}: the angle of reflection acos(R · N) = {} \
             equals θ_i. This is (8.12), R = 2 N (N · L) - L, with L = -I.{share}",
            text(i),
            num(c_i),
            text(n),
            text(r),
            degrees(theta_r)
        ),
        &st,
        vec![Written::Reflected(r)],
    );
    let done = match st.t {
        Some(t) => format!(
            "Done: the refracted T = {} and the reflected R = {}.",
            text(t),
            text(r)
        ),
        None => format!(
            "Done: no refracted ray (total internal reflection), the reflected R = {}.",
            text(r)
        ),
    };
    rec.write(Line::Return, Milestone::Phase, done, &st, Vec::new());
    rec.finish()
}
