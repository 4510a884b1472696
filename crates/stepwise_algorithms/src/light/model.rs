//! The lighting model of 8.1, written once: materials, point lights (with attenuation and Warn's
//! spotlight), and the evaluation of the equation at one point term by term.
//!
//! Every term keeps its own value, so that `light.phong` can show each one and the shading and
//! ray-tracing algorithms, which call [`evaluate`] at vertices, pixels or hit points, show the
//! same numbers. The equation is (8.28) with one shadow factor per light, S_i = 1:
//!
//! ```text
//! I = I_a k_a O_d + sum_i f_att,i I_p,i [k_d O_d (N·L_i) + k_s O_s (R_i·V)^n]
//! ```
//!
//! Conventions (the CLI's contract): N·L < 0 counts as 0, and then the light adds no specular
//! term either (the light is behind the surface); R·V < 0 (or N·H < 0) counts as 0; the spot factor
//! is (max(-L·L', 0))^p; f_att = min(1 / (c1 + c2 d + c3 d²), 1), and 1 when the denominator is 0.
//! No clamping: the intensity may exceed 1 and [`Lighting::overflows`] says so (8.19).
//!
//! ```
//! use stepwise_algorithms::light::model::{Material, PointLight, Specular, evaluate};
//!
//! let material = Material { ka: 0.0, kd: 1.0, ks: 0.0, n: 1.0, od: [1.0; 3], os: [1.0; 3] };
//! let light = PointLight::white([0.0, 0.0, 10.0]);
//! let lit = evaluate([0.0; 3], [0.0, 0.0, 1.0], [0.0, 0.0, 5.0], [0.0; 3], &material, &[light], Specular::Reflection);
//! // The light straight above: N·L = 1, no attenuation.
//! assert_eq!(lit.intensity, [1.0, 1.0, 1.0]);
//! ```

use serde::{Deserialize, Serialize};
use stepwise_core::InputError;
use stepwise_core::edit::{Choice, Editor, Field, Number, Place};

use crate::transform::vector::{add, dot, length, normalized, scale, sub};
use crate::transform::{check_components, check_value};

/// The most lights a lighting input may have.
pub const MAX_LIGHTS: usize = 4;

/// The largest specular exponent accepted (beyond it the highlight is a single point anyway).
pub const MAX_EXPONENT: f64 = 10_000.0;

/// A surface's reflection coefficients and colours (8.1, 8.15-8.19).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// The ambient reflection coefficient k_a.
    pub ka: f64,
    /// The diffuse reflection coefficient k_d.
    pub kd: f64,
    /// The specular reflection coefficient k_s.
    pub ks: f64,
    /// The specular exponent n.
    pub n: f64,
    /// The object's diffuse colour O_d.
    pub od: [f64; 3],
    /// The object's specular colour O_s.
    pub os: [f64; 3],
}

/// Warn's spotlight (8.21): the light shines along `direction` with the concentration `p`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spot {
    /// L', the direction the spot points in (from the light towards the scene), any length but 0.
    pub direction: [f64; 3],
    /// The spot's exponent p: larger is narrower.
    pub p: f64,
}

/// A point light source.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointLight {
    /// Where the light is.
    pub position: [f64; 3],
    /// Its intensity I_p per channel.
    pub intensity: [f64; 3],
    /// The attenuation constants c1, c2, c3 of (8.6).
    pub attenuation: [f64; 3],
    /// Warn's spotlight, if the light is one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spot: Option<Spot>,
}

impl PointLight {
    /// A white light of intensity 1 at `position` without attenuation.
    pub fn white(position: [f64; 3]) -> Self {
        Self {
            position,
            intensity: [1.0; 3],
            attenuation: [1.0, 0.0, 0.0],
            spot: None,
        }
    }
}

/// Which specular term the model uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Specular {
    /// (R·V)^n with the reflection vector R = 2N(N·L) - L (8.15).
    #[default]
    Reflection,
    /// (N·H)^n with the halfway vector H = (L + V) / |L + V| (8.17, 8.18).
    Halfway,
}

impl Choice for Specular {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::Reflection, "reflection (R·V)^n"),
        (Self::Halfway, "halfway (N·H)^n"),
    ];
}

/// Coefficients and colour components: 0 to 1.
pub const UNIT: Number = Number::range(0.0, 1.0).snap(0.01).slider();
/// Colour components, 0 to 1: drag fields, since three sliders in a row are wider than the panel.
pub const COLOUR: Number = Number::range(0.0, 1.0).snap(0.01);
/// Light intensities: 0 to 10 (a light may be brighter than 1; the sum is checked for overflow).
pub const INTENSITY: Number = Number::range(0.0, 10.0).snap(0.01);
/// Attenuation constants.
pub const ATTENUATION: Number = Number::range(0.0, 100.0).snap(0.001);
/// Specular and spot exponents.
pub const EXPONENT: Number = Number::range(0.0, MAX_EXPONENT).snap(1.0).logarithmic();
/// Positions and directions in the lighting fields.
pub const POSITION: Number = Number::range(-1e4, 1e4).snap(0.1);

/// The static field names of one light, so that the same editor serves `light` (one light) and
/// `lights[i]` (a list).
#[derive(Debug, Clone, Copy)]
pub struct LightFields {
    /// The light as a whole (`lights[1]`), for lights that may be absent.
    pub whole: &'static str,
    /// Its position.
    pub position: &'static str,
    /// Its intensity.
    pub intensity: &'static str,
    /// Its attenuation.
    pub attenuation: &'static str,
    /// Its spot.
    pub spot: &'static str,
    /// The spot's direction.
    pub spot_direction: &'static str,
    /// The spot's exponent.
    pub spot_p: &'static str,
    /// Link keys: position, intensity, attenuation, spot direction, spot exponent. An optional
    /// part (the light, its spot) has the key of its first field, which a link holds when the part
    /// is present.
    pub keys: [&'static str; 5],
    /// What the editor calls the light.
    pub label: &'static str,
    /// What the editor and the position's drag handle call its position.
    pub position_label: &'static str,
}

/// The fields of a single `light`.
pub const SINGLE_LIGHT: LightFields = LightFields {
    whole: "light",
    position: "light.position",
    intensity: "light.intensity",
    attenuation: "light.attenuation",
    spot: "light.spot",
    spot_direction: "light.spot.direction",
    spot_p: "light.spot.p",
    keys: ["lp", "li", "la", "lsd", "lsp"],
    label: "light",
    position_label: "light position",
};

macro_rules! light_fields {
    ($prefix:literal, $i:literal, $label:literal) => {
        LightFields {
            whole: concat!($prefix, "lights[", $i, "]"),
            position: concat!($prefix, "lights[", $i, "].position"),
            intensity: concat!($prefix, "lights[", $i, "].intensity"),
            attenuation: concat!($prefix, "lights[", $i, "].attenuation"),
            spot: concat!($prefix, "lights[", $i, "].spot"),
            spot_direction: concat!($prefix, "lights[", $i, "].spot.direction"),
            spot_p: concat!($prefix, "lights[", $i, "].spot.p"),
            keys: [
                concat!("l", $i, "p"),
                concat!("l", $i, "i"),
                concat!("l", $i, "a"),
                concat!("l", $i, "sd"),
                concat!("l", $i, "sp"),
            ],
            label: $label,
            position_label: concat!($label, " position"),
        }
    };
}

/// The fields of `lights[0]` to `lights[3]`.
pub const LIST_LIGHTS: [LightFields; MAX_LIGHTS] = [
    light_fields!("", 0, "light 1"),
    light_fields!("", 1, "light 2"),
    light_fields!("", 2, "light 3"),
    light_fields!("", 3, "light 4"),
];

/// The fields of `scene.lights[0]` to `scene.lights[3]` (a ray-traced scene's lights).
pub const SCENE_LIGHTS: [LightFields; MAX_LIGHTS] = [
    light_fields!("scene.", 0, "light 1"),
    light_fields!("scene.", 1, "light 2"),
    light_fields!("scene.", 2, "light 3"),
    light_fields!("scene.", 3, "light 4"),
];

/// Edits one light; `handle` places a drag handle on its position (on the panel `panel`).
pub fn edit_light(
    e: &mut dyn Editor,
    names: &LightFields,
    light: &mut PointLight,
    handle: Option<(Place, usize)>,
) {
    let [position, intensity, attenuation, direction, p] = names.keys;
    let mut field = Field::new(names.position, names.position_label)
        .key(position)
        .components(&["x", "y", "z"]);
    if let Some((place, panel)) = handle {
        field = field.placed(place).in_panel(panel);
    }
    e.reals(&field, &mut light.position, &POSITION);
    e.reals(
        &Field::new(names.intensity, "intensity I_p")
            .key(intensity)
            .colour(),
        &mut light.intensity,
        &INTENSITY,
    );
    e.reals(
        &Field::new(names.attenuation, "attenuation c1, c2, c3")
            .key(attenuation)
            .components(&["c1", "c2", "c3"]),
        &mut light.attenuation,
        &ATTENUATION,
    );
    e.option(
        &Field::new(names.spot, "Warn spotlight").key(direction),
        &mut light.spot,
        || Spot {
            direction: [0.0, -1.0, 0.0],
            p: 10.0,
        },
        |e, _, spot| {
            e.reals(
                &Field::new(names.spot_direction, "spot direction L'")
                    .key(direction)
                    .components(&["x", "y", "z"]),
                &mut spot.direction,
                &POSITION,
            );
            e.real(
                &Field::new(names.spot_p, "spot exponent p").key(p),
                &mut spot.p,
                &EXPONENT,
            );
        },
    );
}

/// Edits a list of one to [`MAX_LIGHTS`] lights named by `fields` ([`LIST_LIGHTS`] or
/// [`SCENE_LIGHTS`]): the first always there, the others switched on and off. `handle(i)` places
/// light i's drag handle.
pub fn edit_lights(
    e: &mut dyn Editor,
    fields: &[LightFields; MAX_LIGHTS],
    lights: &mut Vec<PointLight>,
    handle: impl Fn(usize) -> Option<(Place, usize)>,
) {
    let mut slots: Vec<Option<PointLight>> =
        (0..MAX_LIGHTS).map(|i| lights.get(i).copied()).collect();
    let before = slots.clone();
    for (i, (slot, names)) in slots.iter_mut().zip(fields.iter()).enumerate() {
        if i == 0 {
            let mut first = slot.unwrap_or_else(|| PointLight::white([0.0, 10.0, -10.0]));
            edit_light(e, names, &mut first, handle(0));
            *slot = Some(first);
        } else {
            e.option(
                &Field::new(names.whole, names.label).key(names.keys[0]),
                slot,
                || PointLight::white([-5.0 * i as f64, 10.0, -10.0]),
                |e, _, light| edit_light(e, names, light, handle(i)),
            );
        }
    }
    if slots != before {
        *lights = slots.into_iter().flatten().collect();
    }
}

/// Edits a material under `material.` (`material.ka`, ...).
pub fn edit_material(e: &mut dyn Editor, material: &mut Material) {
    let coefficients = [
        ("material.ka", "k_a ambient", "ka", &mut material.ka),
        ("material.kd", "k_d diffuse", "kd", &mut material.kd),
        ("material.ks", "k_s specular", "ks", &mut material.ks),
    ];
    for (name, label, key, value) in coefficients {
        e.real(&Field::new(name, label).key(key), value, &UNIT);
    }
    e.real(
        &Field::new("material.n", "specular exponent n").key("n"),
        &mut material.n,
        &EXPONENT,
    );
    e.reals(
        &Field::new("material.od", "diffuse colour O_d")
            .key("od")
            .colour(),
        &mut material.od,
        &COLOUR,
    );
    e.reals(
        &Field::new("material.os", "specular colour O_s")
            .key("os")
            .colour(),
        &mut material.os,
        &COLOUR,
    );
}

/// Checks that every component lies in [0, 1], naming `field[j]`.
pub fn check_unit(field: &str, values: &[f64]) -> Result<(), InputError> {
    for (index, value) in values.iter().enumerate() {
        if !value.is_finite() || !(0.0..=1.0).contains(value) {
            return Err(InputError::field(
                format!("{field}[{index}]"),
                format!("{value} is outside 0..=1"),
            ));
        }
    }
    Ok(())
}

fn check_unit_value(field: &str, value: f64) -> Result<(), InputError> {
    if !value.is_finite() || !(0.0..=1.0).contains(&value) {
        return Err(InputError::field(
            field,
            format!("{value} is outside 0..=1"),
        ));
    }
    Ok(())
}

fn check_exponent(field: &str, value: f64) -> Result<(), InputError> {
    if !value.is_finite() || !(0.0..=MAX_EXPONENT).contains(&value) {
        return Err(InputError::field(
            field,
            format!("{value} is outside 0..={MAX_EXPONENT}"),
        ));
    }
    Ok(())
}

impl Material {
    /// Checks the coefficients and colours (0 to 1) and the exponent, naming `material.ka`, ...
    pub fn validated(&self) -> Result<(), InputError> {
        check_unit_value("material.ka", self.ka)?;
        check_unit_value("material.kd", self.kd)?;
        check_unit_value("material.ks", self.ks)?;
        check_exponent("material.n", self.n)?;
        check_unit("material.od", &self.od)?;
        check_unit("material.os", &self.os)
    }
}

impl PointLight {
    /// Checks the light, naming its fields under `field` (`lights[1].position[2]`).
    pub fn validated(&self, field: &str) -> Result<(), InputError> {
        check_components(&format!("{field}.position"), &self.position)?;
        for (index, value) in self.intensity.iter().enumerate() {
            if !value.is_finite() || !(0.0..=INTENSITY.max).contains(value) {
                return Err(InputError::field(
                    format!("{field}.intensity[{index}]"),
                    format!("{value} is outside 0..={}", INTENSITY.max),
                ));
            }
        }
        for (index, value) in self.attenuation.iter().enumerate() {
            check_value(&format!("{field}.attenuation[{index}]"), *value)?;
            if *value < 0.0 {
                return Err(InputError::field(
                    format!("{field}.attenuation[{index}]"),
                    format!("{value} is negative: the light would grow stronger with distance"),
                ));
            }
        }
        if let Some(spot) = &self.spot {
            check_components(&format!("{field}.spot.direction"), &spot.direction)?;
            if normalized(spot.direction).is_none() {
                return Err(InputError::field(
                    format!("{field}.spot.direction"),
                    "is zero: a spotlight needs a direction",
                ));
            }
            check_exponent(&format!("{field}.spot.p"), spot.p)?;
        }
        Ok(())
    }
}

/// Checks one to [`MAX_LIGHTS`] lights, naming `lights[i]...`.
pub fn check_lights(lights: &[PointLight]) -> Result<(), InputError> {
    if lights.is_empty() {
        return Err(InputError::field("lights", "give at least one light"));
    }
    if lights.len() > MAX_LIGHTS {
        return Err(InputError::field(
            "lights",
            format!(
                "{} lights is more than the {MAX_LIGHTS} allowed",
                lights.len()
            ),
        ));
    }
    for (index, light) in lights.iter().enumerate() {
        light.validated(&format!("lights[{index}]"))?;
    }
    Ok(())
}

/// Warn's factor for one light at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpotTerms {
    /// L', the spot's direction at unit length.
    pub direction: [f64; 3],
    /// -L·L', the cosine of the angle between the spot's axis and the way to the point.
    pub cosine: f64,
    /// (max(-L·L', 0))^p.
    pub factor: f64,
}

/// Every term one light contributes at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightTerms {
    /// L, the unit vector from the point to the light (zero if the light is at the point).
    pub l: [f64; 3],
    /// d_L, the distance to the light.
    pub distance: f64,
    /// c1 + c2 d + c3 d².
    pub denominator: f64,
    /// f_att = min(1 / (c1 + c2 d + c3 d²), 1).
    pub f_att: f64,
    /// The spotlight's factor, for a spot.
    pub spot: Option<SpotTerms>,
    /// The light's intensity at the point: I_p, times the spot factor for a spot.
    pub ip: [f64; 3],
    /// N·L as computed, before clamping.
    pub n_dot_l_raw: f64,
    /// N·L clamped at 0.
    pub n_dot_l: f64,
    /// R = 2N(N·L) - L (computed with the raw N·L; the reflection of L about N).
    pub r: [f64; 3],
    /// H = (L + V) / |L + V| (zero when L = -V).
    pub h: [f64; 3],
    /// R·V or N·H, the model's choice, before clamping.
    pub specular_cosine_raw: f64,
    /// The same clamped at 0.
    pub specular_cosine: f64,
    /// (R·V)^n or (N·H)^n, and 0 when the light is behind the surface.
    pub specular_power: f64,
    /// f_att I_p k_d O_d (N·L).
    pub diffuse: [f64; 3],
    /// f_att I_p k_s O_s (R·V)^n.
    pub specular: [f64; 3],
    /// diffuse + specular.
    pub total: [f64; 3],
}

impl LightTerms {
    /// The light is behind the surface (N·L <= 0): it adds nothing.
    pub fn behind(&self) -> bool {
        self.n_dot_l_raw <= 0.0
    }
}

/// The lighting equation at one point, term by term.
#[derive(Debug, Clone, PartialEq)]
pub struct Lighting {
    /// N at unit length (zero if the normal given was zero).
    pub n: [f64; 3],
    /// V, the unit vector from the point to the viewer.
    pub v: [f64; 3],
    /// The ambient term I_a k_a O_d.
    pub ambient: [f64; 3],
    /// Each light's terms.
    pub lights: Vec<LightTerms>,
    /// The sum, before any clamping.
    pub intensity: [f64; 3],
}

impl Lighting {
    /// Whether a channel exceeds 1 (the overflow check of 8.19).
    pub fn overflows(&self) -> bool {
        self.intensity.iter().any(|c| *c > 1.0)
    }

    /// The intensity clamped to [0, 1] per channel, as a display shows it.
    pub fn clamped(&self) -> [f64; 3] {
        self.intensity.map(|c| c.clamp(0.0, 1.0))
    }
}

/// The componentwise product of two colours.
pub fn modulate(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] * b[0], a[1] * b[1], a[2] * b[2]]
}

/// f_att = min(1 / (c1 + c2 d + c3 d²), 1) with its denominator (8.6); 1 when the denominator
/// is 0 (no attenuation given).
pub fn attenuation(c: [f64; 3], distance: f64) -> (f64, f64) {
    let denominator = c[0] + c[1] * distance + c[2] * distance * distance;
    let f_att = if denominator > 0.0 {
        (1.0 / denominator).min(1.0)
    } else {
        1.0
    };
    (denominator, f_att)
}

/// The reflection of the unit vector `l` about the unit normal `n`: R = 2N(N·L) - L (8.12).
pub fn reflect(n: [f64; 3], l: [f64; 3]) -> [f64; 3] {
    sub(scale(2.0 * dot(n, l), n), l)
}

/// One light's terms at `point` with unit normal `n` and unit viewer direction `v`.
pub fn light_terms(
    point: [f64; 3],
    n: [f64; 3],
    v: [f64; 3],
    material: &Material,
    light: &PointLight,
    specular: Specular,
) -> LightTerms {
    let to_light = sub(light.position, point);
    let distance = length(to_light);
    let l = normalized(to_light).unwrap_or([0.0; 3]);
    let (denominator, f_att) = attenuation(light.attenuation, distance);
    let spot = light.spot.map(|spot| {
        let direction = normalized(spot.direction).unwrap_or([0.0; 3]);
        let cosine = -dot(l, direction);
        SpotTerms {
            direction,
            cosine,
            factor: cosine.max(0.0).powf(spot.p),
        }
    });
    let ip = light.intensity.map(|i| i * spot.map_or(1.0, |s| s.factor));
    let n_dot_l_raw = dot(n, l);
    let n_dot_l = n_dot_l_raw.max(0.0);
    let r = reflect(n, l);
    let h = normalized(add(l, v)).unwrap_or([0.0; 3]);
    let specular_cosine_raw = match specular {
        Specular::Reflection => dot(r, v),
        Specular::Halfway => dot(n, h),
    };
    let specular_cosine = specular_cosine_raw.max(0.0);
    let specular_power = if n_dot_l_raw > 0.0 {
        specular_cosine.powf(material.n)
    } else {
        0.0
    };
    let diffuse = scale(f_att * material.kd * n_dot_l, modulate(ip, material.od));
    let specular = scale(
        f_att * material.ks * specular_power,
        modulate(ip, material.os),
    );
    LightTerms {
        l,
        distance,
        denominator,
        f_att,
        spot,
        ip,
        n_dot_l_raw,
        n_dot_l,
        r,
        h,
        specular_cosine_raw,
        specular_cosine,
        specular_power,
        diffuse,
        specular,
        total: add(diffuse, specular),
    }
}

/// The lighting equation (8.28 with S_i = 1) at `point` with the surface normal `normal` (any
/// length; a zero normal lights nothing but the ambient term), seen from `viewer`, under the
/// ambient light `ambient` and `lights`.
pub fn evaluate(
    point: [f64; 3],
    normal: [f64; 3],
    viewer: [f64; 3],
    ambient: [f64; 3],
    material: &Material,
    lights: &[PointLight],
    specular: Specular,
) -> Lighting {
    let n = normalized(normal).unwrap_or([0.0; 3]);
    let v = normalized(sub(viewer, point)).unwrap_or([0.0; 3]);
    let ambient_term = scale(material.ka, modulate(ambient, material.od));
    let terms: Vec<LightTerms> = lights
        .iter()
        .map(|light| light_terms(point, n, v, material, light, specular))
        .collect();
    let intensity = terms.iter().fold(ambient_term, |sum, t| add(sum, t.total));
    Lighting {
        n,
        v,
        ambient: ambient_term,
        lights: terms,
        intensity,
    }
}

/// Depth cueing (8.9, 8.10): the atmosphere's colour mixed in by depth.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DepthCue {
    /// The atmosphere's colour I_dc.
    pub color: [f64; 3],
    /// z_f, the front of the interpolation interval.
    pub z_front: f64,
    /// z_b, its back.
    pub z_back: f64,
    /// s_f, the share of the object's own colour at the front.
    pub s_front: f64,
    /// s_b, the share at the back.
    pub s_back: f64,
}

impl DepthCue {
    /// Checks the numbers, naming `depth_cue.color[j]`, ...
    pub fn validated(&self) -> Result<(), InputError> {
        check_unit("depth_cue.color", &self.color)?;
        check_value("depth_cue.z_front", self.z_front)?;
        check_value("depth_cue.z_back", self.z_back)?;
        check_unit_value("depth_cue.s_front", self.s_front)?;
        check_unit_value("depth_cue.s_back", self.s_back)?;
        if self.z_front - self.z_back == 0.0 {
            return Err(InputError::field(
                "depth_cue.z_back",
                "equals z_front: the interpolation interval is empty",
            ));
        }
        Ok(())
    }

    /// s_0 for the depth `z`, held at s_b behind z_b and at s_f in front of z_f (8.10).
    pub fn share(&self, z: f64) -> f64 {
        let t = ((z - self.z_back) / (self.z_front - self.z_back)).clamp(0.0, 1.0);
        self.s_back + t * (self.s_front - self.s_back)
    }

    /// s_0 I + (1 - s_0) I_dc (8.9) at depth `z`.
    pub fn apply(&self, intensity: [f64; 3], z: f64) -> [f64; 3] {
        let s = self.share(z);
        add(scale(s, intensity), scale(1.0 - s, self.color))
    }
}

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "the exact cases (1, 0, the ambient term alone) are exact in floating point"
)]
mod tests {
    use super::*;
    use crate::testing::Rng;
    use glam::DVec3;

    fn material() -> Material {
        Material {
            ka: 0.2,
            kd: 0.6,
            ks: 0.4,
            n: 20.0,
            od: [0.9, 0.4, 0.2],
            os: [1.0, 1.0, 0.8],
        }
    }

    #[test]
    fn random_points_agree_with_an_independent_evaluation() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        for _ in 0..500 {
            let point = rng.vector(5.0);
            let normal = rng.vector(1.0);
            let viewer = rng.vector(20.0);
            let light = PointLight {
                position: rng.vector(20.0),
                intensity: [0.8, 0.9, 1.0],
                attenuation: [1.0, 0.05, 0.01],
                spot: None,
            };
            let m = material();
            let got = evaluate(
                point,
                normal,
                viewer,
                [0.3; 3],
                &m,
                &[light],
                Specular::Reflection,
            );
            // glam, from the definitions.
            let p = DVec3::from_array(point);
            let n = DVec3::from_array(normal).normalize();
            let l = (DVec3::from_array(light.position) - p).normalize();
            let v = (DVec3::from_array(viewer) - p).normalize();
            let d = (DVec3::from_array(light.position) - p).length();
            let f = (1.0 / (1.0 + 0.05 * d + 0.01 * d * d)).min(1.0);
            let r = 2.0 * n.dot(l) * n - l;
            for c in 0..3 {
                let mut want = 0.3 * m.ka * m.od[c];
                if n.dot(l) > 0.0 {
                    want += f
                        * light.intensity[c]
                        * (m.kd * m.od[c] * n.dot(l)
                            + m.ks * m.os[c] * r.dot(v).max(0.0).powf(m.n));
                }
                assert!(
                    (got.intensity[c] - want).abs() < 1e-12,
                    "{c}: {got:?} vs {want}"
                );
            }
        }
    }

    #[test]
    fn the_halfway_vector_bisects_l_and_v() {
        let lit = evaluate(
            [0.0; 3],
            [0.0, 1.0, 0.0],
            [3.0, 3.0, 0.0],
            [0.0; 3],
            &material(),
            &[PointLight::white([-3.0, 3.0, 0.0])],
            Specular::Halfway,
        );
        let terms = lit.lights[0];
        // L and V are mirror images about N, so H = N and R = V.
        assert!((DVec3::from_array(terms.h) - DVec3::Y).length() < 1e-12);
        assert!((terms.specular_cosine - 1.0).abs() < 1e-12);
        assert!((DVec3::from_array(terms.r) - DVec3::from_array(lit.v)).length() < 1e-12);
    }

    #[test]
    fn a_light_behind_the_surface_adds_nothing() {
        let lit = evaluate(
            [0.0; 3],
            [0.0, 1.0, 0.0],
            [0.0, -3.0, 1.0],
            [1.0; 3],
            &material(),
            &[PointLight::white([0.0, -3.0, 0.0])],
            Specular::Reflection,
        );
        assert!(lit.lights[0].behind());
        assert_eq!(lit.lights[0].total, [0.0; 3]);
        assert_eq!(lit.intensity, lit.ambient);
    }

    #[test]
    fn warns_spot_and_attenuation() {
        let mut light = PointLight::white([0.0, 10.0, 0.0]);
        light.spot = Some(Spot {
            direction: [0.0, -2.0, 0.0],
            p: 4.0,
        });
        light.attenuation = [0.0, 0.0, 0.01];
        let m = Material {
            ks: 0.0,
            ..material()
        };
        // 45° off the spot's axis: cos^4 45° = 1/4; d = 10√2, so 1 / (0.01 d²) = 1/2.
        let lit = evaluate(
            [10.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 5.0, 0.0],
            [0.0; 3],
            &m,
            &[light],
            Specular::Reflection,
        );
        let t = lit.lights[0];
        let spot = t.spot.expect("a spot");
        assert!((spot.factor - 0.25).abs() < 1e-12);
        assert!((t.f_att - 0.5).abs() < 1e-12);
        let want = 0.5 * 0.25 * m.kd * m.od[0] * std::f64::consts::FRAC_1_SQRT_2;
        assert!((lit.intensity[0] - want).abs() < 1e-12);
        // Close to the light the factor is capped at 1.
        assert_eq!(attenuation([0.0, 0.0, 0.01], 1.0).1, 1.0);
        assert_eq!(attenuation([0.0; 3], 5.0), (0.0, 1.0));
    }

    #[test]
    fn degenerate_vectors_give_numbers_not_nan() {
        let lit = evaluate(
            [1.0; 3],
            [0.0; 3],
            [1.0; 3],
            [0.5; 3],
            &material(),
            &[PointLight::white([1.0; 3])],
            Specular::Halfway,
        );
        assert!(lit.intensity.iter().all(|c| c.is_finite()));
        assert_eq!(lit.intensity, lit.ambient);
    }

    #[test]
    fn depth_cueing_interpolates_between_the_shares() {
        let cue = DepthCue {
            color: [1.0; 3],
            z_front: 0.0,
            z_back: 10.0,
            s_front: 1.0,
            s_back: 0.2,
        };
        assert!((cue.share(5.0) - 0.6).abs() < 1e-12);
        assert_eq!(cue.share(-3.0), 1.0);
        assert_eq!(cue.share(30.0), 0.2);
        let mixed = cue.apply([0.0; 3], 10.0);
        assert!((mixed[0] - 0.8).abs() < 1e-12);
    }

    #[test]
    fn bad_lights_and_materials_are_named() {
        let mut light = PointLight::white([0.0; 3]);
        light.attenuation[1] = -1.0;
        let error = check_lights(&[light]).expect_err("refused").to_string();
        assert!(error.contains("`lights[0].attenuation[1]`"), "{error}");
        let error = check_lights(&[]).expect_err("refused").to_string();
        assert!(error.contains("`lights`"), "{error}");
        let mut spot = PointLight::white([0.0; 3]);
        spot.spot = Some(Spot {
            direction: [0.0; 3],
            p: 1.0,
        });
        let error = check_lights(&[PointLight::white([0.0; 3]), spot])
            .expect_err("refused")
            .to_string();
        assert!(error.contains("`lights[1].spot.direction`"), "{error}");
        let bad = Material {
            kd: 1.5,
            ..material()
        };
        let error = bad.validated().expect_err("refused").to_string();
        assert!(error.contains("`material.kd`"), "{error}");
        let bad = Material {
            od: [0.0, f64::NAN, 0.0],
            ..material()
        };
        let error = bad.validated().expect_err("refused").to_string();
        assert!(error.contains("`material.od[1]`"), "{error}");
    }
}
