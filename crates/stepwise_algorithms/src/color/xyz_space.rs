//! The chart as a projection of XYZ space (script 2.4.1, 2.4.2): every spectral colour is a
//! vector f(λ) = (x̄(λ), ȳ(λ), z̄(λ)) (Eq. 2.7 for light of one wavelength), and the rays through
//! them bound the cone of real colours. Each ray meets the plane X + Y + Z = 1 at f / (X + Y + Z),
//! the chromaticity (x, y, z) (Eq. 2.8); dropping z, a parallel projection onto the XY plane, gives
//! the chart's (x, y). A given chromaticity is the same construction backwards: its point
//! (x, y, 1 - x - y) of the plane and the ray of all colours of that chromaticity.
//!
//! The scene is in space (X to the right, Y up, Z toward the viewer), ten world units per unit;
//! the app lets the user orbit it.
//!
//! ```
//! use stepwise_algorithms::color::xyz_space::XyzSpace;
//! use stepwise_core::Registered;
//!
//! let mut run = Registered::<XyzSpace>::boxed().start_text("{}").expect("no input needed");
//! run.seek(run.total_steps());
//! let plane = run.output()["plane"].as_array().expect("points").clone();
//! let [_, x, y, z] = [0, 1, 2, 3].map(|k| plane[10][k].as_f64().expect("a number"));
//! assert!((x + y + z - 1.0).abs() < 1e-12);
//! ```

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::Edit;
use stepwise_core::edit::{Editor, Field};
use stepwise_core::{
    AlgorithmSpec, DVec3, InputError, Listing, Meta, Milestone, Orbit, Role, Scene, Shape3,
    StepInfo, VarValue,
};

use super::chromaticity::{CHART_FIRST_NM, CHART_LAST_NM, purple_line};
use super::data;
use super::{CHROMATICITY, check_xy, compact, compact_triple, num, triple};
use crate::trace::{Recorder, Snapshot, TraceStepper};

/// The registry entry.
pub struct XyzSpace;

/// Nanometres between the spectral colours drawn.
pub const STEP_NM: u32 = 10;

/// World units per unit of X, Y, Z.
const UNIT: f64 = 10.0;

/// Input: optionally a chromaticity to place in space.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct XyzSpaceInput {
    /// A chromaticity (x, y): both in [0, 1], x + y at most 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub point: Option<[f64; 2]>,
}

impl Edit for XyzSpaceInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        let field = Field::new("point", "a chromaticity (x, y)");
        e.option(
            &field,
            &mut self.point,
            || [0.3, 0.5],
            |e, field, xy| {
                e.reals(field, xy, &CHROMATICITY);
            },
        );
    }
}

/// A spectral colour: its wavelength, vector and chromaticity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectralColour {
    /// Wavelength, nm.
    pub nm: f64,
    /// (X, Y, Z) = (x̄, ȳ, z̄).
    pub xyz: [f64; 3],
    /// (x, y, z) = f / (X + Y + Z), on the plane X + Y + Z = 1.
    pub plane: [f64; 3],
}

/// The spectral colours every [`STEP_NM`] nm from 380 to 780 nm.
pub fn spectral_colours() -> Vec<SpectralColour> {
    (CHART_FIRST_NM..=CHART_LAST_NM)
        .step_by(STEP_NM as usize)
        .filter_map(|nm| {
            let nm = f64::from(nm);
            let xyz = data::cmf(nm)?;
            let sum = xyz[0] + xyz[1] + xyz[2];
            (sum > 0.0).then(|| SpectralColour {
                nm,
                xyz,
                plane: xyz.map(|c| c / sum),
            })
        })
        .collect()
}

stepwise_core::listing! {
    /// The lines of the construction's listing.
    enum Line {
        /// The spectral colours as vectors.
        Vectors => "for λ = 380, 390, ..., 780 nm:  f(λ) = (xbar(λ), ybar(λ), zbar(λ))   -- spectral colours as vectors",
        /// The plane X + Y + Z = 1.
        Plane => "the plane X + Y + Z = 1 through (1, 0, 0), (0, 1, 0), (0, 0, 1)",
        /// Where the rays meet the plane.
        OnPlane => "for each λ:  (x, y, z) = f / (X + Y + Z)        -- where the ray meets the plane (2.8)",
        /// Their points of the chart.
        OnChart => "for each λ:  (x, y, 0)                          -- drop z: the chart (parallel to Z)",
        /// The purple line.
        Purple => "join 380 nm to 780 nm                           -- the purple line",
        /// The construction is done.
        Done => "done",
    }
}

stepwise_core::listing! {
    /// The listing with a point: the construction (its lines numbered as `Line`), then the point's.
    enum PointLine {
        /// The spectral colours as vectors, as `Line::Vectors`.
        #[allow(dead_code, reason = "recorded as the construction's `Line`, numbered alike")]
        Vectors => "for λ = 380, 390, ..., 780 nm:  f(λ) = (xbar(λ), ybar(λ), zbar(λ))   -- spectral colours as vectors",
        /// The plane, as `Line::Plane`.
        #[allow(dead_code, reason = "recorded as the construction's `Line`, numbered alike")]
        Plane => "the plane X + Y + Z = 1 through (1, 0, 0), (0, 1, 0), (0, 0, 1)",
        /// Where the rays meet the plane, as `Line::OnPlane`.
        #[allow(dead_code, reason = "recorded as the construction's `Line`, numbered alike")]
        OnPlane => "for each λ:  (x, y, z) = f / (X + Y + Z)        -- where the ray meets the plane (2.8)",
        /// Their points of the chart, as `Line::OnChart`.
        #[allow(dead_code, reason = "recorded as the construction's `Line`, numbered alike")]
        OnChart => "for each λ:  (x, y, 0)                          -- drop z: the chart (parallel to Z)",
        /// The purple line, as `Line::Purple`.
        #[allow(dead_code, reason = "recorded as the construction's `Line`, numbered alike")]
        Purple => "join 380 nm to 780 nm                           -- the purple line",
        /// The point's ray.
        Point => "P = (x, y, 1 - x - y);  the ray t P, t > 0      -- every colour of this chromaticity",
        /// The point's place in the chart.
        Drop => "(x, y, 0)                                       -- P's place in the chart",
        /// The construction is done.
        Done => "done",
    }
}

/// What the construction writes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpaceItem {
    /// A spectral colour's vector: `[nm, X, Y, Z]`.
    Vector([f64; 4]),
    /// Its point of the plane: `[nm, x, y, z]`.
    Plane([f64; 4]),
    /// Its point of the chart: `[nm, x, y]`.
    Chart([f64; 3]),
    /// The given chromaticity on the plane.
    Point([f64; 3]),
}

/// How far the construction has got.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SpaceState {
    /// Vectors drawn.
    pub vectors: usize,
    /// Whether the plane is drawn.
    pub plane: bool,
    /// Plane points found.
    pub on_plane: usize,
    /// Chart points found.
    pub on_chart: usize,
    /// Whether the purple line is drawn.
    pub purple: bool,
    /// Steps done on the given point: 1 on the plane, 2 in the chart.
    pub point_stage: u8,
    /// The step's spectral colour (its index), if the step was about one.
    pub current: Option<usize>,
}

fn at(v: [f64; 3]) -> DVec3 {
    DVec3::from_array(v) * UNIT
}

fn on_chart(p: [f64; 3]) -> DVec3 {
    at([p[0], p[1], 0.0])
}

impl SpaceState {
    fn draw_axes(scene: &mut Scene) {
        let axes = [
            (DVec3::X * 1.15, "X"),
            (DVec3::Y * 1.15, "Y"),
            (DVec3::Z * 1.9, "Z"),
        ];
        for (end, name) in axes {
            scene.segment3(DVec3::ZERO, end * UNIT, Role::Grid, false);
            scene.push3(Shape3::Text {
                at: end * UNIT * 1.04,
                text: name.to_owned(),
                role: Role::Label,
            });
        }
        scene.point3(DVec3::ZERO, "0", Role::Label);
    }
}

impl SpaceState {
    fn with_point(self, point: Option<[f64; 2]>) -> PointedState {
        PointedState { state: self, point }
    }
}

/// The state with the input's point, which the scene needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointedState {
    /// The construction's progress.
    pub state: SpaceState,
    /// The input's chromaticity.
    pub point: Option<[f64; 2]>,
}

impl Snapshot for PointedState {
    type Item = SpaceItem;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let st = &self.state;
        let colours = spectral_colours();
        let current = st.current.and_then(|k| colours.get(k));
        let text = |value: Option<String>| VarValue::Text(value.unwrap_or_else(|| "?".to_owned()));
        let info = info
            .var("λ", text(current.map(|c| format!("{} nm", c.nm))))
            .var(
                "f = (X, Y, Z)",
                text(current.map(|c| compact_triple(c.xyz))),
            )
            .var(
                "X + Y + Z",
                text(current.map(|c| compact(c.xyz[0] + c.xyz[1] + c.xyz[2]))),
            )
            .var(
                "(x, y, z)",
                text(current.filter(|_| st.on_plane > 0).map(|c| triple(c.plane))),
            )
            .var("vectors", st.vectors as i64)
            .var("plane points", st.on_plane as i64)
            .var("chart points", st.on_chart as i64);
        match self.point {
            Some([x, y]) => info.var(
                "P",
                text((st.point_stage >= 1).then(|| triple([x, y, 1.0 - x - y]))),
            ),
            None => info,
        }
    }

    #[allow(
        clippy::too_many_lines,
        reason = "one block per kind of shape, in drawing order, reads best as one function"
    )]
    fn scene(&self, _items: &[SpaceItem]) -> Scene {
        let st = &self.state;
        let mut scene = Scene::new_space(Orbit {
            yaw: 0.75,
            pitch: 0.45,
        });
        SpaceState::draw_axes(&mut scene);
        let colours = spectral_colours();
        let latest = |k: usize| st.current == Some(k);
        if st.plane {
            scene.push3(Shape3::Polygon {
                points: vec![
                    at([1.0, 0.0, 0.0]),
                    at([0.0, 1.0, 0.0]),
                    at([0.0, 0.0, 1.0]),
                ],
                role: Role::Candidate,
            });
            scene.push3(Shape3::Text {
                at: at([0.6, -0.08, 0.6]),
                text: "X + Y + Z = 1".to_owned(),
                role: Role::Label,
            });
        }
        // The vectors and the curve of their tips.
        for (k, c) in colours.iter().enumerate().take(st.vectors) {
            let role = if latest(k) && st.on_plane == 0 {
                Role::Current
            } else {
                Role::Ideal
            };
            scene.segment3(DVec3::ZERO, at(c.xyz), role, false);
            if k > 0 {
                scene.segment3(at(colours[k - 1].xyz), at(c.xyz), Role::Ideal, false);
            }
            let labelled = c.nm as u32 % 40 == 20 && (440..=620).contains(&(c.nm as u32));
            if role == Role::Current || labelled {
                scene.point3(at(c.xyz), format!("{} nm", c.nm), role);
            }
        }
        // Where the rays meet the plane, and the rays extended to it.
        for (k, c) in colours.iter().enumerate().take(st.on_plane) {
            let role = if latest(k) && st.on_chart == 0 {
                Role::Current
            } else {
                Role::Chosen
            };
            let sum = c.xyz[0] + c.xyz[1] + c.xyz[2];
            if sum < 1.0 {
                scene.segment3(at(c.xyz), at(c.plane), Role::Guide, true);
            }
            if k > 0 {
                scene.segment3(at(colours[k - 1].plane), at(c.plane), Role::Chosen, false);
            }
            let label = if role == Role::Current {
                format!("{} nm", c.nm)
            } else {
                String::new()
            };
            scene.point3(at(c.plane), label, role);
        }
        // The projections onto the XY plane.
        if st.on_chart > 0 {
            scene.segment3(at([1.0, 0.0, 0.0]), at([0.0, 1.0, 0.0]), Role::Grid, true);
        }
        for (k, c) in colours.iter().enumerate().take(st.on_chart) {
            let role = if latest(k) { Role::Current } else { Role::Set };
            if latest(k) || c.nm as u32 % 40 == 20 {
                scene.segment3(at(c.plane), on_chart(c.plane), Role::Guide, true);
            }
            if k > 0 {
                scene.segment3(
                    on_chart(colours[k - 1].plane),
                    on_chart(c.plane),
                    Role::Set,
                    false,
                );
            }
            let label = if latest(k) {
                format!("({}, {})", num(c.plane[0]), num(c.plane[1]))
            } else {
                String::new()
            };
            scene.point3(on_chart(c.plane), label, role);
        }
        if st.purple {
            let [violet, red] = purple_line();
            let lift = |[x, y]: [f64; 2]| at([x, y, 1.0 - x - y]);
            scene.segment3(lift(violet), lift(red), Role::Chosen, true);
            scene.segment3(
                on_chart([violet[0], violet[1], 0.0]),
                on_chart([red[0], red[1], 0.0]),
                Role::Set,
                true,
            );
        }
        if let (Some([x, y]), true) = (self.point, st.point_stage > 0) {
            let p = [x, y, 1.0 - x - y];
            scene.segment3(DVec3::ZERO, at(p) * 1.6, Role::Guide, true);
            scene.point3(at(p), "P", Role::Current);
            if st.point_stage >= 2 {
                scene.segment3(at(p), on_chart(p), Role::Guide, true);
                scene.point3(
                    on_chart(p),
                    format!("({}, {})", num(x), num(y)),
                    Role::Current,
                );
            }
        }
        scene
    }
}

/// Records the construction (with the input's point, if any).
#[allow(
    clippy::too_many_lines,
    reason = "one loop per listing line, in the listing's order, reads best as one function"
)]
pub fn run(input: &XyzSpaceInput) -> Result<TraceStepper<PointedState>, InputError> {
    if let Some(point) = input.point {
        check_xy("point", point)?;
    }
    let point = input.point;
    let colours = spectral_colours();
    let mut st = SpaceState::default();
    let mut rec = Recorder::new(
        "Find the chart in XYZ space: spectral colours as vectors, cut by the plane X + Y + Z = 1.",
        &st.with_point(point),
    );
    for (k, c) in colours.iter().enumerate() {
        st.vectors = k + 1;
        st.current = Some(k);
        rec.write(
            Line::Vectors,
            Milestone::Write,
            format!(
                "{} nm: f = {}, the colour of light of this one wavelength; its multiples form a \
                 ray.",
                c.nm,
                compact_triple(c.xyz)
            ),
            &st.with_point(point),
            vec![SpaceItem::Vector([c.nm, c.xyz[0], c.xyz[1], c.xyz[2]])],
        );
    }
    st.plane = true;
    st.current = None;
    rec.write(
        Line::Plane,
        Milestone::Phase,
        "The plane X + Y + Z = 1: it cuts every ray once, and only the direction of a colour \
         (its chromaticity) decides where.",
        &st.with_point(point),
        Vec::new(),
    );
    for (k, c) in colours.iter().enumerate() {
        st.on_plane = k + 1;
        st.current = Some(k);
        let sum = c.xyz[0] + c.xyz[1] + c.xyz[2];
        rec.write(
            Line::OnPlane,
            Milestone::Write,
            format!(
                "{} nm: X + Y + Z = {}, so the ray meets the plane at {}; x + y + z = 1.",
                c.nm,
                compact(sum),
                triple(c.plane)
            ),
            &st.with_point(point),
            vec![SpaceItem::Plane([c.nm, c.plane[0], c.plane[1], c.plane[2]])],
        );
    }
    for (k, c) in colours.iter().enumerate() {
        st.on_chart = k + 1;
        st.current = Some(k);
        rec.write(
            Line::OnChart,
            Milestone::Write,
            format!(
                "{} nm: drop z = {} and keep (x, y) = ({}, {}): a point of the chart's horseshoe.",
                c.nm,
                num(c.plane[2]),
                num(c.plane[0]),
                num(c.plane[1])
            ),
            &st.with_point(point),
            vec![SpaceItem::Chart([c.nm, c.plane[0], c.plane[1]])],
        );
    }
    st.purple = true;
    st.current = None;
    rec.write(
        Line::Purple,
        Milestone::Phase,
        "The purple line joins 380 nm to 780 nm, on the plane and in the chart: mixtures of the \
         spectrum's ends.",
        &st.with_point(point),
        Vec::new(),
    );
    let done_line = if let Some([x, y]) = point {
        let z = 1.0 - x - y;
        st.point_stage = 1;
        rec.write(
            PointLine::Point,
            Milestone::Write,
            format!(
                "P = ({}, {}, {}) on the plane; every colour t P with t > 0 has this chromaticity, \
                 brighter or darker.",
                num(x),
                num(y),
                num(z)
            ),
            &st.with_point(point),
            vec![SpaceItem::Point([x, y, z])],
        );
        st.point_stage = 2;
        rec.line(
            PointLine::Drop,
            format!(
                "Dropping z = {} puts P at ({}, {}) in the chart.",
                num(z),
                num(x),
                num(y)
            ),
            &st.with_point(point),
        );
        u16::from(PointLine::Done)
    } else {
        u16::from(Line::Done)
    };
    rec.write(
        done_line,
        Milestone::Phase,
        "The chart is the plane X + Y + Z = 1 seen along the Z axis.",
        &st.with_point(point),
        Vec::new(),
    );
    Ok(rec.finish())
}

impl AlgorithmSpec for XyzSpace {
    type Input = XyzSpaceInput;
    type Stepper = TraceStepper<PointedState>;

    const META: Meta = Meta {
        id: "color.xyz_space",
        title: "The chart in XYZ space",
        section: "2.4.2",
        chapter: crate::chapters::COLOUR,
    };

    fn example_input() -> XyzSpaceInput {
        XyzSpaceInput {
            point: Some([0.3, 0.5]),
        }
    }

    fn listing(input: &XyzSpaceInput) -> Listing {
        if input.point.is_some() {
            PointLine::LISTING
        } else {
            Line::LISTING
        }
    }

    fn stepper(input: &XyzSpaceInput) -> Result<Self::Stepper, InputError> {
        run(input)
    }

    fn output(input: &XyzSpaceInput, items: &[SpaceItem]) -> Value {
        let mut vectors = Vec::new();
        let mut plane = Vec::new();
        let mut chart = Vec::new();
        let mut point = Value::Null;
        for item in items {
            match item {
                SpaceItem::Vector(v) => vectors.push(json!(v)),
                SpaceItem::Plane(v) => plane.push(json!(v)),
                SpaceItem::Chart(v) => chart.push(json!(v)),
                SpaceItem::Point(v) => point = json!(v),
            }
        }
        let mut output = json!({"vectors": vectors, "plane": plane, "chart": chart});
        if input.point.is_some() {
            output["point"] = point;
        }
        output
    }
}
