//! Phong's lighting model at one point (script 8.1.1-8.1.8), term by term: the ambient term,
//! then for each light the direction L and distance d_L, the attenuation f_att (8.6), Warn's
//! spot factor (8.21), Lambert's N·L (8.3), the diffuse colour, the mirror direction R (8.12) or
//! the halfway vector H (8.18), the highlight (R·V)^n or (N·H)^n, the specular colour; then the
//! sum over the lights (8.19, with the k_s the script drops), the overflow check, and depth
//! cueing (8.9, 8.10) when asked for.
//!
//! Every number comes from [`crate::light::model::evaluate`], the one lighting model the chapter
//! shares, so the shading algorithms show the same values at their vertices and pixels.
//!
//! ```
//! use stepwise_algorithms::light::phong::{Phong, presets};
//! use stepwise_core::AlgorithmSpec;
//!
//! let input = presets::red_ball();
//! assert!(Phong::stepper(&input).is_ok());
//! ```

#![allow(
    clippy::many_single_char_names,
    reason = "the script names its vectors N, L, R, V, H and its exponents n and p"
)]
#![allow(
    clippy::doc_markdown,
    reason = "the docs write the script's quantities (I_a, k_d, O_s, f_att), which are not code"
)]

mod run;
mod scene;
#[cfg(test)]
mod tests;

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field, Number, Place};
use stepwise_core::{AlgorithmSpec, Edit, InputError, Listing, Meta};

use super::model::{self, DepthCue, Material, PointLight, Specular, UNIT};
use crate::trace::TraceStepper;
use crate::transform::check_components;
use crate::transform::vector::{normalized, sub};

pub use run::{PhongState, Reached, Stage, run};

/// The registry entry.
pub struct Phong;

/// A point on a surface, its normal, the viewer, the material and the lights.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PhongInput {
    /// The surface point P.
    pub point: [f64; 3],
    /// The surface normal at P (any length but 0).
    pub normal: [f64; 3],
    /// Where the viewer is (a position, not a direction).
    pub viewer: [f64; 3],
    /// The ambient light's intensity I_a per channel.
    pub ambient: [f64; 3],
    /// The surface's coefficients and colours.
    pub material: Material,
    /// One to four point lights or spotlights.
    pub lights: Vec<PointLight>,
    /// (R·V)^n or (N·H)^n.
    #[serde(default)]
    pub specular: Specular,
    /// Depth cueing, if wanted.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub depth_cue: Option<DepthCue>,
}

/// Coordinates of the point and the viewer: the range the checks accept.
const COORDINATE: Number = Number::range(-1000.0, 1000.0).snap(0.1);
/// Components of the normal.
const DIRECTION: Number = Number::range(-100.0, 100.0).snap(0.01);
/// Where each handle of the top view sits: x across, z up.
const TOP_VIEW: Place = Place::Point {
    x: 0,
    y: 2,
    scale: 1.0,
};
/// The top view's panel (the main panel is 0).
pub const TOP_VIEW_PANEL: usize = 1;
/// Component names of positions.
const XYZ: &[&str] = &["x", "y", "z"];

impl Edit for PhongInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.reals(
            &Field::new("point", "surface point P")
                .key("p")
                .components(XYZ),
            &mut self.point,
            &COORDINATE,
        );
        e.reals(
            &Field::new("normal", "normal N").key("norm").components(XYZ),
            &mut self.normal,
            &DIRECTION,
        );
        e.reals(
            &Field::new("viewer", "viewer")
                .key("v")
                .components(XYZ)
                .placed(TOP_VIEW)
                .in_panel(TOP_VIEW_PANEL),
            &mut self.viewer,
            &COORDINATE,
        );
        e.reals(
            &Field::new("ambient", "ambient light I_a")
                .key("ia")
                .colour(),
            &mut self.ambient,
            &model::COLOUR,
        );
        model::edit_material(e, &mut self.material);
        // Only the first light gets a handle: each light's position field is labelled alike.
        model::edit_lights(e, &model::LIST_LIGHTS, &mut self.lights, |i| {
            (i == 0).then_some((TOP_VIEW, TOP_VIEW_PANEL))
        });
        e.choose(
            &Field::new("specular", "specular term")
                .key("spec")
                .or_first(),
            &mut self.specular,
        );
        let z = self.point[2];
        e.option(
            // A link holds the option when it holds its first field's key (`LinkReader`).
            &Field::new("depth_cue", "depth cueing").key("dcc"),
            &mut self.depth_cue,
            || DepthCue {
                color: [0.8, 0.8, 0.85],
                z_front: COORDINATE.snapped(z + 10.0),
                z_back: COORDINATE.snapped(z - 10.0),
                s_front: 1.0,
                s_back: 0.2,
            },
            |e, _, cue| {
                e.reals(
                    &Field::new("depth_cue.color", "atmosphere colour I_dc")
                        .key("dcc")
                        .colour(),
                    &mut cue.color,
                    &model::COLOUR,
                );
                e.real(
                    &Field::new("depth_cue.z_front", "front z_f").key("dzf"),
                    &mut cue.z_front,
                    &COORDINATE,
                );
                e.real(
                    &Field::new("depth_cue.z_back", "back z_b").key("dzb"),
                    &mut cue.z_back,
                    &COORDINATE,
                );
                e.real(
                    &Field::new("depth_cue.s_front", "share at the front s_f").key("dsf"),
                    &mut cue.s_front,
                    &UNIT,
                );
                e.real(
                    &Field::new("depth_cue.s_back", "share at the back s_b").key("dsb"),
                    &mut cue.s_back,
                    &UNIT,
                );
            },
        );
    }
}

impl PhongInput {
    /// Checks every number and the geometry (a normal with a direction, a viewer and lights away
    /// from the point), naming the field at fault.
    pub fn validated(&self) -> Result<(), InputError> {
        check_components("point", &self.point)?;
        check_components("normal", &self.normal)?;
        if normalized(self.normal).is_none() {
            return Err(InputError::field(
                "normal",
                "is zero: the surface has no direction to face",
            ));
        }
        check_components("viewer", &self.viewer)?;
        if normalized(sub(self.viewer, self.point)).is_none() {
            return Err(InputError::field(
                "viewer",
                "is at the surface point: there is no direction V to the viewer",
            ));
        }
        model::check_unit("ambient", &self.ambient)?;
        self.material.validated()?;
        model::check_lights(&self.lights)?;
        for (index, light) in self.lights.iter().enumerate() {
            if normalized(sub(light.position, self.point)).is_none() {
                return Err(InputError::field(
                    format!("lights[{index}].position"),
                    "is at the surface point: there is no direction L to the light",
                ));
            }
        }
        if let Some(cue) = &self.depth_cue {
            cue.validated()?;
        }
        Ok(())
    }

    /// The model's evaluation of this input: every term the run shows.
    pub fn lighting(&self) -> model::Lighting {
        model::evaluate(
            self.point,
            self.normal,
            self.viewer,
            self.ambient,
            &self.material,
            &self.lights,
            self.specular,
        )
    }
}

stepwise_core::listing! {
    /// The lines of the listing.
    pub enum Line {
        /// Unit normal and viewer direction.
        Unit => "N = N / |N|;  V = (viewer - P) / |viewer - P|     -- unit: dot products are cosines",
        /// The ambient term.
        Ambient => "I_amb = I_a k_a O_d                      -- ambient light (8.1, 8.8)",
        /// The loop over the lights.
        ForLight => "for each light i:",
        /// Direction and distance to the light.
        ToLight => "  d_L = |P_i - P|;  L = (P_i - P) / d_L",
        /// The attenuation factor.
        Attenuation => "  f_att = min(1 / (c1 + c2 d_L + c3 d_L²), 1)   -- (8.6)",
        /// Warn's spotlight.
        Spot => "  if a spot: I_p = I_L' · max(-L·L', 0)^p   -- Warn (8.21); the script's (8.20) writes ^n",
        /// Lambert's cosine.
        Cosine => "  N·L = max(N·L, 0);  if N·L = 0: behind, next light",
        /// The diffuse colour.
        Diffuse => "  diffuse = f_att I_p k_d O_d (N·L)         -- Lambert (8.8)",
        /// The mirror direction.
        Reflect => "  R = 2N(N·L) - L                           -- reflection: L mirrored about N (8.12)",
        /// The halfway vector.
        Halfway => "  H = (L + V) / |L + V|                     -- halfway: instead of R (8.18)",
        /// The highlight with R.
        PowerRv => "  s = max(R·V, 0)^n                         -- cos^n α (8.13, 8.15)",
        /// The highlight with H.
        PowerNh => "  s = max(N·H, 0)^n                         -- cos^n β (8.17)",
        /// The specular colour.
        Specular => "  specular = f_att I_p k_s O_s s            -- with O_s; the script's (8.16) drops it",
        /// The light's share.
        Total => "  I_i = diffuse + specular",
        /// The sum over the lights.
        Sum => "I = I_amb + Σ I_i                         -- (8.19) with k_s; the script drops it",
        /// The overflow check.
        Overflow => "if a channel of I > 1: it is clamped for display   -- the check 8.19 asks for",
        /// Depth cueing.
        DepthCue => "if depth cueing: I = s_0 I + (1 - s_0) I_dc, s_0 from z_0   -- (8.9, 8.10)",
        /// The result.
        Return => "return I",
    }
}

/// One light's terms as the output lists them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LightOutput {
    /// min(1 / (c1 + c2 d + c3 d²), 1).
    pub f_att: f64,
    /// N·L, clamped at 0.
    pub n_dot_l: f64,
    /// R·V (or N·H), clamped at 0.
    pub specular_cosine: f64,
    /// Warn's factor (max(-L·L', 0))^p, for a spot.
    pub spot: Option<f64>,
    /// f_att I_p k_d O_d (N·L).
    pub diffuse: [f64; 3],
    /// f_att I_p k_s O_s (R·V)^n.
    pub specular: [f64; 3],
}

/// What the run writes for good.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Written {
    /// The ambient term I_a k_a O_d.
    Ambient([f64; 3]),
    /// One light's terms, in the lights' order.
    Light(LightOutput),
    /// The sum before any clamping.
    Intensity([f64; 3]),
    /// The depth-cued intensity.
    DepthCued([f64; 3]),
}

impl AlgorithmSpec for Phong {
    type Input = PhongInput;
    type Stepper = TraceStepper<PhongState>;

    const META: Meta = Meta {
        id: "light.phong",
        title: "Phong's lighting model",
        section: "8.1",
        chapter: crate::chapters::LIGHTING,
    };

    fn example_input() -> PhongInput {
        presets::red_ball()
    }

    fn presets() -> Vec<(&'static str, PhongInput)> {
        vec![
            ("red plastic ball", presets::red_ball()),
            ("two lights overflow", presets::two_lights()),
            ("halfway vector", presets::halfway()),
            ("spotlight at the cone's edge", presets::spotlight()),
            ("light behind the surface", presets::behind()),
            ("far light in fog", presets::fog()),
        ]
    }

    fn listing(_input: &PhongInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &PhongInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(input: &PhongInput, items: &[Written]) -> Value {
        let ambient = items.iter().find_map(|item| match item {
            Written::Ambient(a) => Some(*a),
            _ => None,
        });
        let lights: Vec<LightOutput> = items
            .iter()
            .filter_map(|item| match item {
                Written::Light(light) => Some(*light),
                _ => None,
            })
            .collect();
        let lights = (lights.len() == input.lights.len()).then_some(lights);
        let intensity = items.iter().find_map(|item| match item {
            Written::Intensity(i) => Some(*i),
            _ => None,
        });
        let depth_cued = items.iter().find_map(|item| match item {
            Written::DepthCued(i) => Some(*i),
            _ => None,
        });
        json!({
            "intensity": intensity,
            "ambient": ambient,
            "lights": lights,
            "depth_cued": depth_cued,
        })
    }
}

/// The presets' scenes.
pub mod presets {
    use super::PhongInput;
    use crate::light::model::{DepthCue, Material, PointLight, Specular, Spot};

    /// Red plastic: a red diffuse colour under a white highlight.
    pub const RED_PLASTIC: Material = Material {
        ka: 0.2,
        kd: 0.6,
        ks: 0.4,
        n: 20.0,
        od: [0.85, 0.08, 0.06],
        os: [1.0, 1.0, 1.0],
    };

    /// A point on a ball of radius about 1 round the origin, up and to the left, seen from
    /// (0, 0, 10), lit from above left: 13° off the mirror direction, so the highlight shows.
    pub fn red_ball() -> PhongInput {
        let point = [-0.3, 0.5, 0.8];
        PhongInput {
            point,
            normal: point,
            viewer: [0.0, 0.0, 10.0],
            ambient: [0.25; 3],
            material: RED_PLASTIC,
            lights: vec![PointLight::white([-5.0, 9.0, 1.0])],
            specular: Specular::Reflection,
            depth_cue: None,
        }
    }

    /// The ball with a second, brighter light from the right front: red sums past 1.
    pub fn two_lights() -> PhongInput {
        let mut input = red_ball();
        input.lights.push(PointLight {
            intensity: [1.4; 3],
            ..PointLight::white([4.0, 2.0, 9.0])
        });
        input
    }

    /// The ball with the halfway vector: β is about half of α, so the same n gives a broader,
    /// brighter highlight.
    pub fn halfway() -> PhongInput {
        PhongInput {
            specular: Specular::Halfway,
            ..red_ball()
        }
    }

    /// A floor point 26.6° off the axis of a spotlight 6 above the origin: with p = 8 it gets
    /// 41% of the light.
    pub fn spotlight() -> PhongInput {
        PhongInput {
            point: [3.0, 0.0, 0.0],
            normal: [0.0, 1.0, 0.0],
            viewer: [-2.0, 5.0, 9.0],
            ambient: [0.1; 3],
            material: Material {
                ka: 0.1,
                kd: 0.8,
                ks: 0.3,
                n: 10.0,
                od: [0.8, 0.8, 0.7],
                os: [1.0, 1.0, 1.0],
            },
            lights: vec![PointLight {
                intensity: [1.5, 1.4, 1.2],
                spot: Some(Spot {
                    direction: [0.0, -1.0, 0.0],
                    p: 8.0,
                }),
                ..PointLight::white([0.0, 6.0, 0.0])
            }],
            specular: Specular::Reflection,
            depth_cue: None,
        }
    }

    /// The ball lit from behind and below, under a brighter ambient light: only the ambient
    /// term is left.
    pub fn behind() -> PhongInput {
        PhongInput {
            ambient: [0.6; 3],
            lights: vec![PointLight::white([3.0, -6.0, -8.0])],
            ..red_ball()
        }
    }

    /// A green wall 50 units from the viewer, 25 from a bright light that fades with distance
    /// (f_att = 0.36), in a bluish-grey fog.
    pub fn fog() -> PhongInput {
        PhongInput {
            point: [0.0, 0.0, -40.0],
            normal: [0.0, 0.0, 1.0],
            viewer: [0.0, 2.0, 10.0],
            ambient: [0.2; 3],
            material: Material {
                ka: 0.2,
                kd: 0.8,
                ks: 0.2,
                n: 8.0,
                od: [0.3, 0.6, 0.3],
                os: [1.0, 1.0, 1.0],
            },
            lights: vec![PointLight {
                intensity: [2.5; 3],
                attenuation: [1.0, 0.02, 0.002],
                ..PointLight::white([12.0, 10.0, -20.0])
            }],
            specular: Specular::Reflection,
            depth_cue: Some(DepthCue {
                color: [0.8, 0.8, 0.85],
                z_front: 0.0,
                z_back: -60.0,
                s_front: 1.0,
                s_back: 0.2,
            }),
        }
    }
}
