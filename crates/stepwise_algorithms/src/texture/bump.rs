//! Bump mapping (8.5.4): the surface normal N = P_s x P_t perturbed by a bump map's slopes B_u and
//! B_v, found by finite differences (8.35, 8.36), to first order the normal of the surface moved by
//! B along N. Beside the steps: a sphere lit with its own normal, with the perturbed normal, and
//! with its points truly displaced, whose silhouette shows the difference.
//!
//! ```
//! use stepwise_algorithms::texture::bump::perturbed_normal;
//!
//! // A flat patch (N = z) whose bump map rises along u: the normal tilts back against u.
//! let n = perturbed_normal([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], 0.5, 0.0);
//! assert_eq!(n, [-0.5, 0.0, 1.0]);
//! ```

use std::rc::Rc;

use glam::DVec3;
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field, Number};
use stepwise_core::{
    AlgorithmSpec, Edit, InputError, Listing, Meta, Milestone, Orbit, Panel, Role, Scene, Shape3,
    StepInfo, Table, VarValue,
};

use super::render::{SphereImages, sphere_images};
use super::{Texture, TextureFields};
use crate::color::num;
use crate::trace::{Recorder, Snapshot, TraceStepper};
use crate::transform::check_components;
use crate::transform::vector::{add, cross, cross_text, length, scale, sub, text};

/// The registry entry.
pub struct BumpMapping;

/// The smallest spacing Δu, Δv of the four bump values.
pub const MIN_SPACING: f64 = 1e-3;

/// The largest amplitude of the pictures' bump map, in radii of the sphere.
pub const MAX_AMPLITUDE: f64 = 0.2;

/// The four bump values around a point and the texel spacing, from which (8.35) and (8.36) find
/// B_u and B_v.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Samples {
    /// B(u1, v1), B(u2, v1), B(u1, v2), B(u2, v2).
    pub b: [f64; 4],
    /// Δu = u2 - u1.
    pub du: f64,
    /// Δv = v2 - v1.
    pub dv: f64,
}

/// A point's partial derivatives and the bump map's slopes there: given as B_u and B_v, or as four
/// bump values and their spacing.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BumpInput {
    /// P_s = ∂P/∂s.
    pub ps: [f64; 3],
    /// P_t = ∂P/∂t.
    pub pt: [f64; 3],
    /// B_u, the bump map's slope along u (with `bv`, instead of `samples`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bu: Option<f64>,
    /// B_v, its slope along v.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bv: Option<f64>,
    /// Four bump values whose finite differences give B_u and B_v (instead of `bu` and `bv`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub samples: Option<Samples>,
    /// The bump map of the pictures: its brightness is the height, dark raised.
    #[serde(default = "bricks")]
    pub bump_map: Texture,
    /// The pictures' largest height B, in radii of the sphere.
    #[serde(default = "default_amplitude")]
    pub amplitude: f64,
}

const fn bricks() -> Texture {
    Texture::Bricks(4)
}

const fn default_amplitude() -> f64 {
    0.06
}

/// Vector components.
const COMPONENT: Number = Number::range(-100.0, 100.0).snap(0.01);
/// Slopes and bump values.
const SLOPE: Number = Number::range(-100.0, 100.0).snap(0.01);
/// Spacings.
const SPACING: Number = Number::range(0.001, 1.0).snap(0.001).decimals(4);
/// Amplitudes.
const AMPLITUDE: Number = Number::range(0.0, MAX_AMPLITUDE).snap(0.01);

/// The fields of the pictures' bump map.
const BUMP_FIELDS: TextureFields = TextureFields {
    name: "bump_map",
    label: "bump map of the pictures",
    key: "map",
    count_names: ["bump_map.lines", "bump_map.checker", "bump_map.bricks"],
    count_label: "texels / squares / rows",
    count_key: "mapn",
    image_name: "bump_map.image",
    image_key: "mapimg",
};

impl Edit for BumpInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.reals(
            &Field::new("ps", "P_s = ∂P/∂s").key("ps"),
            &mut self.ps,
            &COMPONENT,
        );
        e.reals(
            &Field::new("pt", "P_t = ∂P/∂t").key("pt"),
            &mut self.pt,
            &COMPONENT,
        );
        e.option(
            &Field::new("samples", "four bump values (8.35, 8.36)").key("bb"),
            &mut self.samples,
            || Samples {
                b: [0.0, 0.1, 0.0, 0.1],
                du: 0.1,
                dv: 0.1,
            },
            |e, _, samples| {
                e.reals(
                    &Field::new("samples.b", "B(u1,v1), B(u2,v1), B(u1,v2), B(u2,v2)")
                        .key("bb")
                        .components(&["11", "21", "12", "22"]),
                    &mut samples.b,
                    &SLOPE,
                );
                e.real(
                    &Field::new("samples.du", "Δu").key("du"),
                    &mut samples.du,
                    &SPACING,
                );
                e.real(
                    &Field::new("samples.dv", "Δv").key("dv"),
                    &mut samples.dv,
                    &SPACING,
                );
            },
        );
        if self.samples.is_none() {
            let mut bu = self.bu.unwrap_or(0.0);
            let mut bv = self.bv.unwrap_or(0.0);
            e.real(&Field::new("bu", "B_u").key("bu"), &mut bu, &SLOPE);
            e.real(&Field::new("bv", "B_v").key("bv"), &mut bv, &SLOPE);
            self.bu = Some(bu);
            self.bv = Some(bv);
        } else {
            self.bu = None;
            self.bv = None;
        }
        self.bump_map.edit(e, &BUMP_FIELDS);
        e.real(
            &Field::new("amplitude", "pictures' bump height").key("amp"),
            &mut self.amplitude,
            &AMPLITUDE,
        );
    }
}

impl BumpInput {
    /// B_u and B_v, given or by (8.35) and (8.36).
    pub fn slopes(&self) -> Option<[f64; 2]> {
        match (self.samples, self.bu, self.bv) {
            (Some(s), None, None) => Some(finite_differences(&s)),
            (None, Some(bu), Some(bv)) => Some([bu, bv]),
            _ => None,
        }
    }

    /// Checks the vectors (finite, not parallel) and that the slopes are given one way.
    pub fn validated(&self) -> Result<(), InputError> {
        check_components("ps", &self.ps)?;
        check_components("pt", &self.pt)?;
        if length(cross(self.ps, self.pt)) <= 1e-9 * length(self.ps) * length(self.pt) {
            return Err(InputError::field(
                "pt",
                "P_s and P_t are parallel (or one is zero): they span no tangent plane, so \
                 N = P_s x P_t is zero",
            ));
        }
        match (self.samples, self.bu, self.bv) {
            (Some(s), None, None) => {
                check_components("samples.b", &s.b)?;
                for (field, value) in [("samples.du", s.du), ("samples.dv", s.dv)] {
                    check_components(field, &[value])?;
                    if value.partial_cmp(&MIN_SPACING) == Some(std::cmp::Ordering::Less) {
                        return Err(InputError::field(
                            field,
                            format!("{} is below the smallest spacing {MIN_SPACING}", num(value)),
                        ));
                    }
                }
                // The slopes the differences give must be numbers the normal can take.
                let [bu, bv] = finite_differences(&s);
                check_components("samples.b", &[bu, bv])?;
            }
            (None, Some(bu), Some(bv)) => {
                check_components("bu", &[bu])?;
                check_components("bv", &[bv])?;
            }
            (None, None, _) => {
                return Err(InputError::field(
                    "bu",
                    "missing: give bu and bv, or samples (four bump values)",
                ));
            }
            (None, Some(_), None) => {
                return Err(InputError::field(
                    "bv",
                    "missing: give bu and bv, or samples (four bump values)",
                ));
            }
            (Some(_), _, _) => {
                return Err(InputError::field(
                    "samples",
                    "give bu and bv, or samples, not both",
                ));
            }
        }
        self.bump_map.validated("bump_map")?;
        check_components("amplitude", &[self.amplitude])?;
        if !(0.0..=MAX_AMPLITUDE).contains(&self.amplitude) {
            return Err(InputError::field(
                "amplitude",
                format!(
                    "{} is not between 0 and {MAX_AMPLITUDE} radii",
                    num(self.amplitude)
                ),
            ));
        }
        Ok(())
    }
}

/// B_u and B_v by (8.35) and (8.36): the mean of the two differences along each direction.
pub fn finite_differences(s: &Samples) -> [f64; 2] {
    let [b11, b21, b12, b22] = s.b;
    [
        (b21 - b11 + b22 - b12) / (2.0 * s.du),
        (b12 - b11 + b22 - b21) / (2.0 * s.dv),
    ]
}

/// The perturbed normal N' = N + (B_u (N x P_t) - B_v (N x P_s)) / |N|, N = P_s x P_t, unnormalized:
/// to first order the normal P'_s x P'_t of the surface P' = P + B N / |N|.
pub fn perturbed_normal(ps: [f64; 3], pt: [f64; 3], bu: f64, bv: f64) -> [f64; 3] {
    let n = cross(ps, pt);
    let length = length(n);
    let along_t = cross(n, pt);
    let along_s = cross(n, ps);
    add(
        n,
        scale(1.0 / length, sub(scale(bu, along_t), scale(bv, along_s))),
    )
}

stepwise_core::listing! {
    /// The lines of the listing.
    pub enum Line {
        /// (8.35).
        Bu => "B_u = (B(u2,v1) - B(u1,v1) + B(u2,v2) - B(u1,v2)) / 2Δu   -- (8.35)",
        /// (8.36).
        Bv => "B_v = (B(u1,v2) - B(u1,v1) + B(u2,v2) - B(u2,v1)) / 2Δv   -- (8.36)",
        /// (8.32).
        Normal => "N = P_s x P_t                              -- (8.32)",
        /// Its length.
        Length => "|N|                                        -- P' = P + B N / |N|  (8.33)",
        /// The first cross product.
        AlongT => "N x P_t",
        /// The second.
        AlongS => "N x P_s",
        /// (8.34), corrected.
        Perturb => "N' = N + (B_u (N x P_t) - B_v (N x P_s)) / |N|   -- corrected: the script adds B_v (N x P_s), without 1/|N|",
        /// The change of direction.
        Tilt => "tilt = angle between N and N'",
    }
}

/// The values known after a line.
#[derive(Debug, Clone, PartialEq)]
pub struct BumpState {
    /// The input.
    pub input: Rc<BumpInput>,
    /// The pictures, made once.
    pub images: Rc<SphereImages>,
    /// B_u and B_v once known.
    pub slopes: [Option<f64>; 2],
    /// N.
    pub n: Option<[f64; 3]>,
    /// |N|.
    pub length: Option<f64>,
    /// N x P_t.
    pub along_t: Option<[f64; 3]>,
    /// N x P_s.
    pub along_s: Option<[f64; 3]>,
    /// N'.
    pub perturbed: Option<[f64; 3]>,
    /// The tilt in degrees.
    pub tilt: Option<f64>,
}

fn vector(value: Option<[f64; 3]>) -> VarValue {
    VarValue::Text(value.map_or_else(|| "?".to_owned(), text))
}

impl Snapshot for BumpState {
    type Item = [f64; 3];

    fn vars(&self, info: StepInfo) -> StepInfo {
        info.var("P_s", text(self.input.ps))
            .var("P_t", text(self.input.pt))
            .var("B_u", crate::color::maybe(self.slopes[0]))
            .var("B_v", crate::color::maybe(self.slopes[1]))
            .var("N", vector(self.n))
            .var("|N|", crate::color::maybe(self.length))
            .var("N x P_t", vector(self.along_t))
            .var("N x P_s", vector(self.along_s))
            .var("N'", vector(self.perturbed))
            .var(
                "tilt",
                VarValue::Text(
                    self.tilt
                        .map_or_else(|| "?".to_owned(), |t| format!("{}°", num(t))),
                ),
            )
    }

    fn tables(&self) -> Vec<Table> {
        let Some(s) = self.input.samples else {
            return Vec::new();
        };
        let [b11, b21, b12, b22] = s.b;
        vec![Table {
            title: "the bump values around the point (Fig. 8.33)".to_owned(),
            columns: vec!["", "u1", "u2"],
            rows: vec![
                vec!["v2".to_owned(), num(b12), num(b22)],
                vec!["v1".to_owned(), num(b11), num(b21)],
            ],
            highlight: None,
        }]
    }

    fn scene(&self, _items: &[[f64; 3]]) -> Scene {
        let mut scene = self.vectors();
        for panel in [
            &self.images.smooth,
            &self.images.bumped,
            &self.images.displaced,
        ] {
            scene.add_panel(Panel::Scene(Box::new(panel.clone())));
        }
        scene.add_panel(Panel::Scene(Box::new(
            self.images
                .map
                .panel("bump map B, grey: dark is high (twice round)"),
        )));
        scene
    }
}

impl BumpState {
    /// P_s, P_t, N and N' at the point, with the terms that tilt N.
    fn vectors(&self) -> Scene {
        let mut scene = Scene::new_space(Orbit {
            yaw: 0.6,
            pitch: 0.4,
        })
        .titled("the tangent plane at P: P_s, P_t, N and N'");
        let (ps, pt) = (DVec3::from(self.input.ps), DVec3::from(self.input.pt));
        // Every vector at a length the picture can hold: N is scaled to the tangents' size.
        let reach = ps.length().max(pt.length());
        let tangent_plane = [ps + pt, ps - pt, -ps - pt, -ps + pt]
            .map(|c| c * 0.6)
            .to_vec();
        scene.push3(Shape3::Polygon {
            points: tangent_plane,
            role: Role::Grid,
        });
        arrow(&mut scene, ps, "P_s", Role::Ideal);
        arrow(&mut scene, pt, "P_t", Role::Ideal);
        if let (Some(n), Some(length)) = (self.n, self.length) {
            let unit = reach / length;
            let n = DVec3::from(n) * unit;
            arrow(&mut scene, n, "N", Role::Chosen);
            if let (Some(along_t), Some(along_s), [Some(bu), Some(bv)]) =
                (self.along_t, self.along_s, self.slopes)
            {
                let tilt_t = DVec3::from(along_t) * (bu / length) * unit;
                let tilt_s = DVec3::from(along_s) * (-bv / length) * unit;
                if self.perturbed.is_some() {
                    scene.segment3(n, n + tilt_t, Role::Candidate, true);
                    scene.segment3(n + tilt_t, n + tilt_t + tilt_s, Role::Candidate, true);
                }
            }
            if let Some(perturbed) = self.perturbed {
                arrow(
                    &mut scene,
                    DVec3::from(perturbed) * unit,
                    "N'",
                    Role::Current,
                );
            }
        }
        scene.point3(DVec3::ZERO, "P", Role::Label);
        scene
    }
}

fn arrow(scene: &mut Scene, to: DVec3, name: &str, role: Role) {
    scene.segment3(DVec3::ZERO, to, role, false);
    scene.point3(to, name, role);
}

/// Records the perturbation line by line.
#[allow(
    clippy::too_many_lines,
    reason = "the listing's lines in order, each with its narration"
)]
pub fn run(input: &BumpInput) -> TraceStepper<BumpState> {
    let images = sphere_images(&input.bump_map, input.amplitude);
    let mut st = BumpState {
        input: Rc::new(input.clone()),
        images: Rc::new(images),
        slopes: [None; 2],
        n: None,
        length: None,
        along_t: None,
        along_s: None,
        perturbed: None,
        tilt: None,
    };
    let mut rec = Recorder::new(
        format!(
            "At a point P of a surface P(s, t) the tangents P_s = {} and P_t = {} span the \
             tangent plane. A bump map B(u, v) moves P along its normal, P' = P + B N / |N|; \
             instead of moving it, bump mapping only tilts the normal the lighting model uses, by \
             the slopes B_u and B_v.",
            text(input.ps),
            text(input.pt)
        ),
        &st,
    );
    let [bu, bv] = input.slopes().unwrap_or([0.0; 2]);
    if let Some(s) = input.samples {
        let [b11, b21, b12, b22] = s.b;
        st.slopes[0] = Some(bu);
        rec.line(
            Line::Bu,
            format!(
                "B_u = ({} - {} + {} - {}) / (2 · {}) = {}: the two differences along u, at v1 and \
                 at v2, averaged.",
                num(b21),
                num(b11),
                num(b22),
                num(b12),
                num(s.du),
                num(bu)
            ),
            &st,
        );
        st.slopes[1] = Some(bv);
        rec.line(
            Line::Bv,
            format!(
                "B_v = ({} - {} + {} - {}) / (2 · {}) = {}.",
                num(b12),
                num(b11),
                num(b22),
                num(b21),
                num(s.dv),
                num(bv)
            ),
            &st,
        );
    } else {
        st.slopes = [Some(bu), Some(bv)];
    }
    let n = cross(input.ps, input.pt);
    st.n = Some(n);
    rec.line(
        Line::Normal,
        format!("N = P_s x P_t = {}.", cross_text(input.ps, input.pt)),
        &st,
    );
    let len = length(n);
    st.length = Some(len);
    rec.line(
        Line::Length,
        format!(
            "|N| = {}: N / |N| is the unit normal the bump height is measured along.",
            num(len)
        ),
        &st,
    );
    let along_t = cross(n, input.pt);
    st.along_t = Some(along_t);
    rec.line(
        Line::AlongT,
        format!(
            "N x P_t = {}: in the tangent plane, across P_t, the way a slope along u tilts N.",
            cross_text(n, input.pt)
        ),
        &st,
    );
    let along_s = cross(n, input.ps);
    st.along_s = Some(along_s);
    rec.line(
        Line::AlongS,
        format!(
            "N x P_s = {}: across P_s, the way a slope along v tilts N (with a minus sign).",
            cross_text(n, input.ps)
        ),
        &st,
    );
    let perturbed = perturbed_normal(input.ps, input.pt, bu, bv);
    st.perturbed = Some(perturbed);
    rec.line(
        Line::Perturb,
        format!(
            "N' = {} + ({} · {} - {} · {}) / {} = {}. The surface moved by B has tangents P_s + \
             B_u N/|N| and P_t + B_v N/|N|, whose cross product is this to first order; the \
             script's + B_v (N x P_s) would tilt the normal the wrong way along v.",
            text(n),
            crate::transform::vector::term(bu),
            text(along_t),
            crate::transform::vector::term(bv),
            text(along_s),
            num(len),
            text(perturbed)
        ),
        &st,
    );
    let tilt = crate::transform::vector::angle_degrees(n, perturbed).unwrap_or(0.0);
    st.tilt = Some(tilt);
    rec.write(
        Line::Tilt,
        Milestone::Write,
        format!(
            "The normal tilts by {}°; the lighting model evaluated with N' shades the point as \
             if the surface were bumped, while its outline stays smooth (compare the sphere \
             pictures: only the displaced one has a rough silhouette).",
            num(tilt)
        ),
        &st,
        vec![perturbed],
    );
    rec.finish()
}

impl AlgorithmSpec for BumpMapping {
    type Input = BumpInput;
    type Stepper = TraceStepper<BumpState>;

    const META: Meta = Meta {
        id: "texture.bump",
        title: "Bump mapping: the perturbed normal",
        section: "8.5.4",
        chapter: crate::chapters::LIGHTING,
    };

    fn example_input() -> BumpInput {
        presets::all()[0].1.clone()
    }

    fn presets() -> Vec<(&'static str, BumpInput)> {
        presets::all()
    }

    fn listing(_input: &BumpInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &BumpInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(_input: &BumpInput, items: &[[f64; 3]]) -> Value {
        json!({ "normal": items.last() })
    }
}

/// The presets: slopes from four bump values on a flat patch, a sphere's point with given slopes,
/// a slanted patch, and the pictures with a checkerboard of bumps.
pub mod presets {
    use super::{BumpInput, Samples, Texture};

    fn input(ps: [f64; 3], pt: [f64; 3]) -> BumpInput {
        BumpInput {
            ps,
            pt,
            bu: None,
            bv: None,
            samples: None,
            bump_map: super::bricks(),
            amplitude: super::default_amplitude(),
        }
    }

    /// Every preset with its name.
    pub fn all() -> Vec<(&'static str, BumpInput)> {
        let mut flat = input([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
        flat.samples = Some(Samples {
            b: [0.0, 0.2, 0.1, 0.3],
            du: 0.25,
            dv: 0.25,
        });
        // The sphere x = sin θ sin φ, y = cos φ, z = cos θ sin φ at θ = 0, φ = 60°: s = θ and
        // t = -φ, so that N points outwards; P_s = (sin φ, 0, 0), P_t = (0, sin φ, -cos φ) with
        // sin 60° rounded to 0.866 (the tangents need not be exact for the steps to hold).
        let mut sphere = input([0.866, 0.0, 0.0], [0.0, 0.866, -0.5]);
        sphere.bu = Some(0.3);
        sphere.bv = Some(-0.2);
        let mut slanted = input([2.0, 0.0, 1.0], [0.0, 1.0, 0.5]);
        slanted.bu = Some(0.0);
        slanted.bv = Some(0.8);
        let mut checker = flat.clone();
        checker.bump_map = Texture::Checker(8);
        checker.amplitude = 0.04;
        vec![
            ("flat patch: B_u, B_v from four bump values", flat),
            ("a point of the unit sphere", sphere),
            ("slanted patch, a slope along v only", slanted),
            ("pictures with a checkerboard of bumps", checker),
        ]
    }
}
