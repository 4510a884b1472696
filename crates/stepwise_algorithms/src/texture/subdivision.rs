//! Object-space subdivision (8.5.3, 1): the rotated octant's patch is split in four, again and
//! again, keeping the quarter that holds a pixel's centre, until the subpatch covers that one pixel
//! centre; its corners then give the texels it covers, whose mean is the pixel's value. No inverse
//! of the projection and no depth is needed, only the forward mapping of the patch's outline.
//!
//! ```
//! use stepwise_algorithms::texture::inverse::InverseInput;
//! use stepwise_algorithms::texture::subdivision::{script_input, subdivide};
//!
//! // The script's corner subpatch: four splits, 0 ≤ θ ≤ π/32, 31π/64 ≤ φ ≤ π/2, one pixel centre.
//! let levels = subdivide(&script_input()).unwrap();
//! let last = levels.last().unwrap();
//! assert_eq!(levels.len() - 1, 4);
//! assert!((last.theta[1] - std::f64::consts::PI / 32.0).abs() < 1e-12);
//! assert_eq!(last.covered.len(), 1);
//! ```

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};
use std::rc::Rc;

use glam::DVec2;
use serde_json::{Value, json};
use stepwise_core::{
    AlgorithmSpec, Image, InputError, Listing, Meta, Milestone, Panel, Pixels, Role, Scene, Shape,
    StepInfo, Table, VarValue,
};

use super::inverse::{
    InverseInput, Matrix3, corner_at, on_octant, rendered, row_times, transposed,
};
use super::mapping::sphere_point;
use super::{Tap, Texels, Texture, angle_text};
use crate::color::{num, triple};
use crate::trace::{Recorder, Snapshot, TraceStepper};

/// The registry entry.
pub struct Subdivision;

/// The most splits before giving up (a pixel centre on a patch's edge could be shared forever).
pub const MAX_LEVELS: usize = 12;

/// Samples per side of a patch's outline when it is projected.
const OUTLINE: usize = 16;

/// A patch of the octant and the pixel centres its projection covers.
#[derive(Debug, Clone, PartialEq)]
pub struct Patch {
    /// θ from and to.
    pub theta: [f64; 2],
    /// φ from and to.
    pub phi: [f64; 2],
    /// The pixels whose centres the patch's image covers.
    pub covered: Vec<[u32; 2]>,
}

impl Patch {
    /// The patch's corners in texture space, (u, v) by the inverse mapping functions, in the
    /// script's order: (θ0, φ1), (θ0, φ0), (θ1, φ0), (θ1, φ1) with φ1 = the larger φ (v = 0 side).
    pub fn uv_corners(&self) -> [([f64; 2], [f64; 2]); 4] {
        let [t0, t1] = self.theta;
        let [p_low, p_high] = self.phi;
        let uv = |t: f64, p: f64| [t / FRAC_PI_2, (FRAC_PI_2 - p) / FRAC_PI_4];
        [
            ([t0, p_high], uv(t0, p_high)),
            ([t0, p_low], uv(t0, p_low)),
            ([t1, p_low], uv(t1, p_low)),
            ([t1, p_high], uv(t1, p_high)),
        ]
    }

    fn quarters(&self) -> [Self; 4] {
        let [t0, t1] = self.theta;
        let [p0, p1] = self.phi;
        let (tm, pm) = (f64::midpoint(t0, t1), f64::midpoint(p0, p1));
        let patch = |theta, phi| Self {
            theta,
            phi,
            covered: Vec::new(),
        };
        [
            patch([t0, tm], [pm, p1]),
            patch([tm, t1], [pm, p1]),
            patch([t0, tm], [p0, pm]),
            patch([tm, t1], [p0, pm]),
        ]
    }

    fn holds(&self, theta: f64, phi: f64) -> bool {
        (self.theta[0]..=self.theta[1]).contains(&theta)
            && (self.phi[0]..=self.phi[1]).contains(&phi)
    }
}

/// The patch's outline on the screen, in pixel coordinates.
fn outline(patch: &Patch, camera: &Matrix3, resolution: u32) -> Vec<DVec2> {
    let half = f64::from(resolution) / 2.0;
    let [t0, t1] = patch.theta;
    let [p0, p1] = patch.phi;
    let mut points = Vec::with_capacity(4 * OUTLINE);
    let edges: [(f64, f64, f64, f64); 4] = [
        (t0, p1, t1, p1),
        (t1, p1, t1, p0),
        (t1, p0, t0, p0),
        (t0, p0, t0, p1),
    ];
    for (ta, pa, tb, pb) in edges {
        for k in 0..OUTLINE {
            let s = k as f64 / OUTLINE as f64;
            let world = sphere_point(ta + s * (tb - ta), pa + s * (pb - pa));
            let c = row_times(world, camera);
            points.push(DVec2::new((c[0] + 1.0) * half, (c[1] + 1.0) * half));
        }
    }
    points
}

/// The pixels whose centres lie inside `outline` (even-odd rule).
fn covered_centres(outline: &[DVec2], resolution: u32) -> Vec<[u32; 2]> {
    let (lo, hi) = outline.iter().fold(
        (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    let range = |a: f64, b: f64| {
        let clamp = |v: f64| {
            #[allow(
                clippy::cast_possible_truncation,
                clippy::cast_sign_loss,
                reason = "clamped to the image's pixels"
            )]
            let p = v.clamp(0.0, f64::from(resolution)) as u32;
            p
        };
        clamp((a - 0.5).floor())..clamp((b + 0.5).ceil())
    };
    let mut out = Vec::new();
    for j in range(lo.y, hi.y) {
        for i in range(lo.x, hi.x) {
            let p = DVec2::new(f64::from(i) + 0.5, f64::from(j) + 0.5);
            let mut inside = false;
            for k in 0..outline.len() {
                let (a, b) = (outline[k], outline[(k + 1) % outline.len()]);
                if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)
                {
                    inside = !inside;
                }
            }
            if inside {
                out.push([i, j]);
            }
        }
    }
    out
}

/// The script's example: the pixel whose centre the corner subpatch (θ = 0, φ = π/2) covers.
pub fn script_input() -> InverseInput {
    InverseInput {
        pixel: [5.0, 9.0],
        ..InverseInput::script()
    }
}

/// The patches from the whole octant down to the one covering only the pixel's centre.
///
/// # Errors
/// A pixel whose centre does not show the textured octant.
pub fn subdivide(input: &InverseInput) -> Result<Vec<Patch>, InputError> {
    input.validated_view()?;
    let camera = input.camera();
    let inverse = transposed(&camera);
    let [px, py] = input.pixel;
    let centre = corner_at([px + 0.5, py + 0.5], input.resolution, &inverse)
        .filter(on_octant)
        .ok_or_else(|| {
            InputError::field(
                "pixel",
                "its centre does not show the textured octant: choose a pixel on the patch",
            )
        })?;
    let target = [px, py].map(|v| {
        #[allow(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "a whole pixel of the image, checked"
        )]
        let p = v as u32;
        p
    });
    let mut patch = Patch {
        theta: [0.0, FRAC_PI_2],
        phi: [FRAC_PI_4, FRAC_PI_2],
        covered: Vec::new(),
    };
    patch.covered = covered_centres(
        &outline(&patch, &camera, input.resolution),
        input.resolution,
    );
    let mut levels = vec![patch];
    while levels.len() <= MAX_LEVELS {
        let Some(last) = levels.last() else { break };
        if last.covered.len() <= 1 {
            break;
        }
        let Some(mut next) = last
            .quarters()
            .into_iter()
            .find(|q| q.holds(centre.theta, centre.phi))
        else {
            break;
        };
        next.covered =
            covered_centres(&outline(&next, &camera, input.resolution), input.resolution);
        // The pixel's own centre stays covered; an outline drawn through it may miss it by a hair.
        if !next.covered.contains(&target) {
            next.covered.push(target);
        }
        levels.push(next);
    }
    Ok(levels)
}

stepwise_core::listing! {
    /// The lines of the listing.
    pub enum Line {
        /// The whole patch.
        Start => "patch = the whole octant: 0 ≤ θ ≤ π/2, π/4 ≤ φ ≤ π/2",
        /// The loop.
        While => "while the patch's image covers more than one pixel centre:",
        /// A split.
        Split => "    split it in four at the middle θ and φ; project each quarter's outline",
        /// The choice.
        Keep => "    patch = the quarter holding the pixel's centre",
        /// To texture space.
        Corners => "(u, v) of the corners: u = θ / (π/2), v = (π/2 - φ) / (π/4)",
        /// The texels.
        Average => "value = mean of the texels the subpatch covers (bilinear if it is under one)",
    }
}

/// The values known after a line.
#[derive(Debug, Clone, PartialEq)]
pub struct SubdivisionState {
    /// The input.
    pub input: Rc<InverseInput>,
    /// Every level of the run (the picture shows those reached).
    pub levels: Rc<[Patch]>,
    /// The level reached.
    pub level: usize,
    /// The quarters of the current level, once split.
    pub quarters: Option<Rc<[Patch; 4]>>,
    /// Whether the corners were mapped.
    pub mapped: bool,
    /// The texels averaged and the value, at the end.
    pub value: Option<(Rc<[Tap]>, [f64; 3])>,
    /// The octant's image, rendered once.
    pub image: Rc<[[u8; 4]]>,
    /// The texture's texels, as the run was started with (an image opened since changes no run).
    pub texels: std::sync::Arc<Texels>,
}

impl Snapshot for SubdivisionState {
    type Item = [f64; 3];

    fn vars(&self, info: StepInfo) -> StepInfo {
        let patch = &self.levels[self.level];
        info.var("level", VarValue::Text(self.level.to_string()))
            .var(
                "θ",
                VarValue::Text(format!(
                    "{} to {}",
                    angle_text(patch.theta[0]),
                    angle_text(patch.theta[1])
                )),
            )
            .var(
                "φ",
                VarValue::Text(format!(
                    "{} to {}",
                    angle_text(patch.phi[0]),
                    angle_text(patch.phi[1])
                )),
            )
            .var(
                "centres covered",
                VarValue::Text(patch.covered.len().to_string()),
            )
            .var(
                "value",
                VarValue::Text(
                    self.value
                        .as_ref()
                        .map_or_else(|| "?".to_owned(), |(_, v)| triple(*v)),
                ),
            )
    }

    fn tables(&self) -> Vec<Table> {
        let mut tables = Vec::new();
        if let Some(quarters) = &self.quarters {
            let target = pixel_of(&self.input);
            tables.push(Table {
                title: format!("the quarters of level {}", self.level),
                columns: vec!["θ", "φ", "centres", "holds the pixel"],
                rows: quarters
                    .iter()
                    .map(|q| {
                        vec![
                            format!("{} to {}", angle_text(q.theta[0]), angle_text(q.theta[1])),
                            format!("{} to {}", angle_text(q.phi[0]), angle_text(q.phi[1])),
                            q.covered.len().to_string(),
                            if q.covered.contains(&target) {
                                "yes"
                            } else {
                                ""
                            }
                            .to_owned(),
                        ]
                    })
                    .collect(),
                highlight: quarters.iter().position(|q| {
                    self.levels
                        .get(self.level + 1)
                        .is_some_and(|next| same_patch(next, q))
                }),
            });
        }
        if self.mapped {
            let patch = &self.levels[self.level];
            tables.push(Table {
                title: "the subpatch's corners in texture space".to_owned(),
                columns: vec!["θ", "φ", "u", "v"],
                rows: patch
                    .uv_corners()
                    .iter()
                    .map(|([t, p], [u, v])| vec![angle_text(*t), angle_text(*p), num(*u), num(*v)])
                    .collect(),
                highlight: None,
            });
        }
        tables
    }

    fn scene(&self, _items: &[[f64; 3]]) -> Scene {
        let texels = &self.texels;
        let mut scene = self.screen();
        scene.add_panel(Panel::Scene(Box::new(self.texture_panel(texels))));
        scene
    }
}

/// Whether two patches span the same parameters (a quarter and the level it became).
#[allow(
    clippy::float_cmp,
    reason = "a quarter's bounds are copied, not recomputed"
)]
fn same_patch(a: &Patch, b: &Patch) -> bool {
    a.theta == b.theta && a.phi == b.phi
}

fn pixel_of(input: &InverseInput) -> [u32; 2] {
    input.pixel.map(|v| {
        #[allow(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "a whole pixel of the image, checked"
        )]
        let p = v as u32;
        p
    })
}

impl SubdivisionState {
    /// The screen: the octant's image, the pixel, every patch so far outlined, the covered centres.
    fn screen(&self) -> Scene {
        let n = self.input.resolution as usize;
        let camera = self.input.camera();
        let mut scene = Scene::new(crate::ray::cast::image_view(n, n))
            .titled("the screen: the patch's image and the pixel centres it covers");
        scene.push(Shape::Image(Image::new(
            DVec2::ZERO,
            n,
            n,
            Pixels::Colors(self.image.to_vec()),
        )));
        // Pixel (i, j) is centred on world (i, j); screen point (x, y) on world (x - 1/2, y - 1/2).
        let to_world = |p: DVec2| p - DVec2::splat(0.5);
        for (k, patch) in self.levels.iter().take(self.level + 1).enumerate() {
            let mut points: Vec<DVec2> = outline(patch, &camera, self.input.resolution)
                .into_iter()
                .map(to_world)
                .collect();
            points.push(points[0]);
            scene.push(Shape::Polyline {
                points,
                role: if k == self.level {
                    Role::Current
                } else {
                    Role::Guide
                },
                dashed: k != self.level,
            });
        }
        if let Some(quarters) = &self.quarters {
            for q in quarters.iter() {
                let mut points: Vec<DVec2> = outline(q, &camera, self.input.resolution)
                    .into_iter()
                    .map(to_world)
                    .collect();
                points.push(points[0]);
                scene.push(Shape::Polyline {
                    points,
                    role: Role::Candidate,
                    dashed: true,
                });
            }
        }
        let target = pixel_of(&self.input);
        for &[i, j] in &self.levels[self.level].covered {
            let role = if [i, j] == target {
                Role::Current
            } else {
                Role::Chosen
            };
            scene.point(DVec2::new(f64::from(i), f64::from(j)), "", role);
        }
        scene
    }

    /// The texture with the patches as (u, v) rectangles (a quadtree) and, at the end, the texels.
    fn texture_panel(&self, texels: &Texels) -> Scene {
        let mut scene = texels.panel("texture space: the patches as (u, v) rectangles");
        for (k, patch) in self.levels.iter().take(self.level + 1).enumerate() {
            let corners = patch.uv_corners();
            let mut points: Vec<DVec2> = corners
                .iter()
                .map(|(_, [u, v])| texels.world(*u, *v))
                .collect();
            points.push(points[0]);
            scene.push(Shape::Polyline {
                points,
                role: if k == self.level {
                    Role::Current
                } else {
                    Role::Guide
                },
                dashed: false,
            });
        }
        if let Some((taps, _)) = &self.value {
            for tap in taps.iter() {
                Texels::texel_outline(&mut scene, tap.texel, Role::Chosen);
            }
        }
        scene
    }
}

/// Records the subdivision.
#[allow(
    clippy::too_many_lines,
    reason = "the listing's lines in order, each with its narration"
)]
pub fn run(input: &InverseInput, levels: &[Patch]) -> TraceStepper<SubdivisionState> {
    let texels = input.texture.texels();
    let target = pixel_of(input);
    let mut st = SubdivisionState {
        input: Rc::new(input.clone()),
        levels: levels.into(),
        level: 0,
        quarters: None,
        mapped: false,
        value: None,
        image: rendered(input, &texels).into(),
        texels: std::sync::Arc::clone(&texels),
    };
    let mut rec = Recorder::new(
        format!(
            "The octant textured with {}, turned {}° about y and {}° about x, seen in {} x {} \
             pixels. To find what pixel ({}, {}) shows, the patch is split in object space until \
             its image covers only that pixel's centre.",
            input.texture.describe(),
            num(input.rotate_y),
            num(input.rotate_x),
            input.resolution,
            input.resolution,
            target[0],
            target[1]
        ),
        &st,
    );
    rec.line(
        Line::Start,
        format!(
            "The whole octant's image covers {} pixel centres.",
            levels[0].covered.len()
        ),
        &st,
    );
    let camera = input.camera();
    for level in 0..levels.len() - 1 {
        rec.line(
            Line::While,
            format!(
                "Level {level}: the patch covers {} centres, more than one: split it.",
                levels[level].covered.len()
            ),
            &st,
        );
        let mut quarters = levels[level].quarters();
        for q in &mut quarters {
            q.covered = covered_centres(&outline(q, &camera, input.resolution), input.resolution);
        }
        let counts: Vec<String> = quarters
            .iter()
            .map(|q| q.covered.len().to_string())
            .collect();
        st.quarters = Some(Rc::new(quarters));
        rec.line(
            Line::Split,
            format!(
                "The four quarters cover {} pixel centres (see the table); θ and φ are halved, so \
                 each quarter is about a quarter of the patch on the screen too.",
                counts.join(", ")
            ),
            &st,
        );
        st.level = level + 1;
        st.quarters = None;
        let next = &levels[level + 1];
        rec.line(
            Line::Keep,
            format!(
                "Keep the quarter θ = {} to {}, φ = {} to {}, which holds pixel ({}, {})'s centre \
                 and covers {} centres.",
                angle_text(next.theta[0]),
                angle_text(next.theta[1]),
                angle_text(next.phi[0]),
                angle_text(next.phi[1]),
                target[0],
                target[1],
                next.covered.len()
            ),
            &st,
        );
    }
    let last = &levels[levels.len() - 1];
    rec.line(
        Line::While,
        format!(
            "After {} splits the subpatch covers {} pixel centre: done.",
            levels.len() - 1,
            last.covered.len()
        ),
        &st,
    );
    st.mapped = true;
    let corners = last.uv_corners();
    let (us, vs): (Vec<f64>, Vec<f64>) = corners.iter().map(|(_, [u, v])| (*u, *v)).unzip();
    let u_range = [
        us.iter().copied().fold(f64::INFINITY, f64::min),
        us.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    ];
    let v_range = [
        vs.iter().copied().fold(f64::INFINITY, f64::min),
        vs.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    ];
    rec.line(
        Line::Corners,
        format!(
            "With the inverse mapping functions the subpatch is u = {} to {}, v = {} to {} in \
             texture space: {} x {} texels.",
            num(u_range[0]),
            num(u_range[1]),
            num(v_range[0]),
            num(v_range[1]),
            num((u_range[1] - u_range[0]) * texels.width as f64),
            num((v_range[1] - v_range[0]) * texels.height as f64)
        ),
        &st,
    );
    let across = (u_range[1] - u_range[0]) * texels.width as f64;
    let up = (v_range[1] - v_range[0]) * texels.height as f64;
    let (taps, how) = if across < 1.0 && up < 1.0 {
        let centre = [
            f64::midpoint(u_range[0], u_range[1]),
            f64::midpoint(v_range[0], v_range[1]),
        ];
        (
            texels.bilinear_taps(centre[0], centre[1]).to_vec(),
            "The subpatch is smaller than a texel: the texel covers several pixels, so the four \
             around its centre are interpolated bilinearly.",
        )
    } else {
        (
            texels.area_taps(u_range, v_range),
            "The texels it covers are averaged, each weighted by the part of it covered.",
        )
    };
    let value = texels.weighted(&taps);
    let count = taps.len();
    st.value = Some((taps.into(), value));
    rec.write(
        Line::Average,
        Milestone::Write,
        format!(
            "{how} {} give the value {} (the diffuse colour the lighting model would \
             modulate).",
            crate::transform::counted(count, "texel", "texels"),
            triple(value)
        ),
        &st,
        vec![value],
    );
    rec.finish()
}

impl AlgorithmSpec for Subdivision {
    type Input = InverseInput;
    type Stepper = TraceStepper<SubdivisionState>;

    const META: Meta = Meta {
        id: "texture.subdivision",
        title: "Texture mapping: object-space subdivision",
        section: "8.5.3",
        chapter: crate::chapters::LIGHTING,
    };

    fn example_input() -> InverseInput {
        script_input()
    }

    fn presets() -> Vec<(&'static str, InverseInput)> {
        let middle = InverseInput {
            pixel: [16.0, 12.0],
            ..InverseInput::script()
        };
        let fine = InverseInput {
            pixel: [60.0, 50.0],
            resolution: 128,
            ..InverseInput::script()
        };
        let checker = InverseInput {
            texture: Texture::Checker(8),
            ..script_input()
        };
        vec![
            ("the script's corner: four splits", script_input()),
            ("a pixel mid-patch", middle),
            ("128 pixels: more splits", fine),
            ("the corner on a checkerboard", checker),
        ]
    }

    fn listing(_input: &InverseInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &InverseInput) -> Result<Self::Stepper, InputError> {
        let levels = subdivide(input)?;
        Ok(run(input, &levels))
    }

    fn output(input: &InverseInput, items: &[[f64; 3]]) -> Value {
        let Ok(levels) = subdivide(input) else {
            return Value::Null;
        };
        let last = &levels[levels.len() - 1];
        json!({
            "splits": levels.len() - 1,
            "theta": last.theta,
            "phi": last.phi,
            "uv": last.uv_corners().iter().map(|(_, uv)| *uv).collect::<Vec<_>>(),
            "covered": last.covered,
            "value": items.last(),
        })
    }
}
