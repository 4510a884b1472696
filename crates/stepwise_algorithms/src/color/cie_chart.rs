//! The CIE chart's construction (script 2.4.2, 2.4.3), step by step: the spectral colours' points
//! every 5 nm form the horseshoe, the purple line closes it, the white points A, B, C and D65 go
//! inside, then the black body's colours from 1000 K to 25000 K (the Planckian locus), and last the
//! triangles of the script's phosphors and of sRGB.
//!
//! Given a `point`, the chart then constructs its dominant wavelength against a white point (D65
//! unless `white` names A, B or C): the ray from the white point through the point leaves the chart
//! at a boundary point B; on the spectral locus, B's wavelength is the dominant one; on the purple
//! line, which has no wavelength, the opposite ray gives the complementary wavelength instead. The
//! excitation purity is |P - W| / |B - W|. A point outside the horseshoe is accepted: no light has
//! that chromaticity (the narration says so), but the construction is the same and gives a purity
//! above 1.
//!
//! ```
//! use stepwise_algorithms::color::cie_chart::CieChart;
//! use stepwise_core::Registered;
//!
//! let mut run = Registered::<CieChart>::boxed().start_text("{}").expect("no input needed");
//! run.seek(run.total_steps());
//! assert_eq!(run.output()["spectral_locus"].as_array().map(Vec::len), Some(81));
//!
//! let mut run = Registered::<CieChart>::boxed()
//!     .start_text(r#"{"point": [0.3, 0.5]}"#)
//!     .expect("a chromaticity");
//! run.seek(run.total_steps());
//! let dominant = &run.output()["dominant"];
//! assert_eq!(dominant["complementary"], false);
//! assert!((540.0..560.0).contains(&dominant["wavelength"].as_f64().expect("a number")));
//! ```

use serde::{Deserialize, Serialize};
use serde_json::{Map, Value, json};
use stepwise_core::Edit;
use stepwise_core::edit::{Choice, Editor, Field};
use stepwise_core::{
    AlgorithmSpec, Anchor, DVec2, InputError, Listing, Meta, Milestone, Role, Scene, StepInfo,
    VarValue,
};

use super::chromaticity::{
    Dominant, GAMUTS, chart_spectral_locus, dominant_wavelength, inside_spectral_locus, purple_line,
};
use super::data::{
    PLANCKIAN_TEMPERATURES, WhitePoint, planckian_locus, standard_white, white_points,
};
use super::{CHROMATICITY, chart_field, chart_frame, chart_point, check_xy, draw_triangle, num};
use crate::trace::{Recorder, Snapshot, TraceStepper};

/// The registry entry.
pub struct CieChart;

/// The white points a colour's dominant wavelength can be seen against.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum ChartWhite {
    /// Daylight, (0.3127, 0.3290).
    #[default]
    D65,
    /// The incandescent lamp, (0.44758, 0.40745).
    A,
    /// Afternoon sunlight, (0.34842, 0.35161).
    B,
    /// Overcast daylight, (0.31006, 0.31616).
    C,
}

impl ChartWhite {
    /// The name as the input spells it.
    pub const fn name(self) -> &'static str {
        match self {
            Self::D65 => "D65",
            Self::A => "A",
            Self::B => "B",
            Self::C => "C",
        }
    }

    /// The standard chromaticity (colour-science's table, as the chart draws it).
    pub fn xy(self) -> [f64; 2] {
        standard_white(self.name()).unwrap_or([1.0 / 3.0; 2])
    }
}

/// Input: nothing (`{}`) for the chart alone; a `point` to construct its dominant wavelength, seen
/// against `white` (D65 when left out).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChartInput {
    /// A chromaticity (x, y) to analyse: both in [0, 1], x + y at most 1, not the white point.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub point: Option<[f64; 2]>,
    /// The white point of the construction: `D65` (the default), `A`, `B` or `C`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub white: Option<ChartWhite>,
}

impl Choice for ChartWhite {
    const OPTIONS: &'static [(Self, &'static str)] = &[
        (Self::D65, "D65"),
        (Self::A, "A"),
        (Self::B, "B"),
        (Self::C, "C"),
    ];
}

impl Edit for ChartInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        let point = chart_field("point", "colour").picked_by_click();
        e.option(
            &point,
            &mut self.point,
            || [0.25, 0.55],
            |e, field, xy| {
                e.reals(field, xy, &CHROMATICITY);
            },
        );
        e.option(
            &Field::new("white", "white point"),
            &mut self.white,
            ChartWhite::default,
            |e, field, white| {
                e.choose(field, white);
            },
        );
    }
}

impl ChartInput {
    /// The white point the construction uses.
    pub fn white(&self) -> ChartWhite {
        self.white.unwrap_or_default()
    }

    /// Checks the point and constructs its dominant wavelength (`None` without a point).
    pub fn validated(&self) -> Result<Option<Dominant>, InputError> {
        let Some(point) = self.point else {
            return Ok(None);
        };
        check_xy("point", point)?;
        let white = self.white().xy();
        dominant_wavelength(point, white).map(Some).ok_or_else(|| {
            InputError::field(
                "point",
                format!(
                    "({}, {}) is the white point {}: a grey has no dominant wavelength",
                    num(point[0]),
                    num(point[1]),
                    self.white().name()
                ),
            )
        })
    }
}

/// Chromaticities that show the construction.
pub mod presets {
    use super::{ChartInput, ChartWhite};

    fn at(point: [f64; 2], white: Option<ChartWhite>) -> ChartInput {
        ChartInput {
            point: Some(point),
            white,
        }
    }

    /// Every preset with its name: the chart alone, a green, an orange and a purple against D65,
    /// the green against the incandescent lamp A, and an imaginary colour outside the horseshoe.
    pub fn all() -> [(&'static str, ChartInput); 6] {
        [
            ("chart only", ChartInput::default()),
            ("green", at([0.3, 0.5], None)),
            ("orange", at([0.5, 0.4], None)),
            ("purple", at([0.35, 0.2], None)),
            ("green under A", at([0.3, 0.5], Some(ChartWhite::A))),
            ("imaginary", at([0.05, 0.9], None)),
        ]
    }
}

stepwise_core::listing! {
    /// The lines of the chart's listing.
    enum Line {
        /// The spectral locus.
        Locus => "for λ = 380, 385, ..., 780 nm:  (x, y) of (xbar(λ), ybar(λ), zbar(λ))    -- the spectral locus",
        /// The purple line.
        Purple => "join 380 nm to 780 nm                                         -- the purple line",
        /// The white points.
        Whites => "for W in A, B, C, D65:  mark the white point W",
        /// The Planckian locus.
        Planck => "for T = 1000 ... 25000 K:  (x, y) of Planck's spectrum at T    -- the Planckian locus",
        /// The gamuts.
        Gamuts => "for each set of primaries:  draw its triangle                 -- the gamuts",
        /// The chart is done.
        Done => "done",
    }
}

stepwise_core::listing! {
    /// The listing when a point is analysed: the chart (its lines numbered as `Line`), then the
    /// construction.
    enum PointLine {
        /// The spectral locus, as `Line::Locus`.
        #[allow(dead_code, reason = "recorded as the chart's `Line`, numbered alike")]
        Locus => "for λ = 380, 385, ..., 780 nm:  (x, y) of (xbar(λ), ybar(λ), zbar(λ))    -- the spectral locus",
        /// The purple line, as `Line::Purple`.
        #[allow(dead_code, reason = "recorded as the chart's `Line`, numbered alike")]
        Purple => "join 380 nm to 780 nm                                         -- the purple line",
        /// The white points, as `Line::Whites`.
        #[allow(dead_code, reason = "recorded as the chart's `Line`, numbered alike")]
        Whites => "for W in A, B, C, D65:  mark the white point W",
        /// The Planckian locus, as `Line::Planck`.
        #[allow(dead_code, reason = "recorded as the chart's `Line`, numbered alike")]
        Planck => "for T = 1000 ... 25000 K:  (x, y) of Planck's spectrum at T    -- the Planckian locus",
        /// The gamuts, as `Line::Gamuts`.
        #[allow(dead_code, reason = "recorded as the chart's `Line`, numbered alike")]
        Gamuts => "for each set of primaries:  draw its triangle                 -- the gamuts",
        /// The colour and the white point.
        Point => "P = the colour's (x, y);  W = the chosen white point",
        /// The direction from the white through the colour.
        Direction => "d = P - W                                   -- from the white through the colour",
        /// Where the ray leaves the chart.
        Boundary => "B = W + t d with the largest t > 0 on the boundary   -- where the ray leaves the chart",
        /// The dominant wavelength.
        Dominant => "if B is on the spectral locus:  λd = B's wavelength       -- the dominant wavelength",
        /// Or the complementary wavelength.
        Complementary => "else:  C = where W - t d meets the locus;  λc = C's wavelength   -- complementary",
        /// The excitation purity.
        Purity => "purity = |P - W| / |B - W|                  -- excitation purity",
        /// The chart and the construction are done.
        Done => "done",
    }
}

/// What the construction writes.
#[derive(Debug, Clone, PartialEq)]
pub enum ChartItem {
    /// A point of the spectral locus: `[nm, x, y]`.
    Locus([f64; 3]),
    /// The purple line from 380 nm to 780 nm.
    PurpleLine([[f64; 2]; 2]),
    /// A white point with the script's value beside the standard one.
    White(WhitePoint),
    /// A point of the Planckian locus: `[T, x, y]`.
    Planck([f64; 3]),
    /// A gamut: index into [`GAMUTS`].
    Gamut(usize),
    /// The point's dominant (or complementary) wavelength and purity.
    Dominant(Dominant),
}

/// The dominant-wavelength construction for a point, as far as it has got.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Construction {
    /// The colour P.
    pub point: [f64; 2],
    /// The white point W.
    pub white: ChartWhite,
    /// The result (computed up front; `stage` says how much of it the steps have shown).
    pub dominant: Dominant,
    /// Lines of the construction done: 1 P and W, 2 d, 3 B, 4 the wavelength (or the purple
    /// line), 5 the complementary wavelength, 6 the purity.
    pub stage: u8,
}

impl Construction {
    fn white_xy(&self) -> [f64; 2] {
        self.white.xy()
    }

    fn d(&self) -> [f64; 2] {
        let w = self.white_xy();
        [self.point[0] - w[0], self.point[1] - w[1]]
    }

    /// t of the boundary point along W + t d.
    fn t(&self) -> f64 {
        1.0 / self.dominant.purity
    }

    fn pair(xy: [f64; 2]) -> String {
        format!("({}, {})", num(xy[0]), num(xy[1]))
    }

    fn vars(&self, info: StepInfo) -> StepInfo {
        let text =
            |shown: bool, value: String| VarValue::Text(if shown { value } else { "?".to_owned() });
        let real = |shown: bool, value: f64| {
            if shown {
                VarValue::Real(value)
            } else {
                VarValue::Text("?".to_owned())
            }
        };
        let d = self.dominant;
        let wavelength = if d.complementary {
            self.stage >= 5
        } else {
            self.stage >= 4
        };
        info.var("P", text(self.stage >= 1, Self::pair(self.point)))
            .var(
                "W",
                text(
                    self.stage >= 1,
                    format!("{} {}", self.white.name(), Self::pair(self.white_xy())),
                ),
            )
            .var("d", text(self.stage >= 2, Self::pair(self.d())))
            .var("t", real(self.stage >= 3, self.t()))
            .var("B", text(self.stage >= 3, Self::pair(d.boundary)))
            .var(
                if d.complementary { "λc" } else { "λd" },
                real(wavelength, d.wavelength_nm),
            )
            .var("purity", real(self.stage >= 6, d.purity))
    }

    fn draw(&self, scene: &mut Scene) {
        let d = self.dominant;
        let w = chart_point(self.white_xy());
        let p = chart_point(self.point);
        let b = chart_point(d.boundary);
        let outward = (b - w).normalize_or_zero();
        scene.point(w, self.white.name(), Role::Midpoint);
        if self.stage >= 2 {
            scene.segment(w, p, Role::Guide);
        }
        if self.stage >= 3 {
            scene.dashed(p, b, Role::Guide);
            let label = if d.complementary {
                "purple line".to_owned()
            } else if self.stage >= 4 {
                format!("λd = {:.1} nm", d.wavelength_nm)
            } else {
                "B".to_owned()
            };
            scene.point(b, "", Role::Current);
            scene.text(b + outward * 2.0, label, anchor_for(outward), Role::Current);
        }
        if d.complementary && self.stage >= 5 {
            let c = chart_point(d.locus);
            let inward = (c - w).normalize_or_zero();
            scene.dashed(w, c, Role::Guide);
            scene.point(c, "", Role::Current);
            scene.text(
                c + inward * 2.0,
                format!("λc = {:.1} nm (complementary)", d.wavelength_nm),
                anchor_for(inward),
                Role::Current,
            );
        }
        let label = if self.stage >= 6 {
            format!("P  purity {}", num(d.purity))
        } else {
            "P".to_owned()
        };
        scene.point(p, label, Role::Chosen);
    }

    fn narration(&self) -> String {
        let d = self.dominant;
        match self.stage {
            1 => {
                let seen = format!(
                    "The colour P = {} seen against {} = {}.",
                    Self::pair(self.point),
                    self.white.name(),
                    Self::pair(self.white_xy())
                );
                if inside_spectral_locus(self.point) {
                    seen
                } else {
                    format!(
                        "{seen} P lies outside the horseshoe: no light has this chromaticity, so it \
                         is not a real colour; the construction still works, with a purity above 1."
                    )
                }
            }
            2 => format!(
                "d = P - W = {}: the direction from the white through the colour.",
                Self::pair(self.d())
            ),
            3 => format!(
                "The ray W + t d leaves the chart at t = {}: B = {}, on the {}.",
                num(self.t()),
                Self::pair(d.boundary),
                if d.complementary {
                    "purple line"
                } else {
                    "spectral locus"
                }
            ),
            4 if d.complementary => "B lies on the purple line: mixtures of violet and red have \
                 no wavelength of their own, so look the other way."
                .to_owned(),
            4 => format!(
                "B is the spectral colour of {:.1} nm: the dominant wavelength λd.",
                d.wavelength_nm
            ),
            5 => format!(
                "The opposite ray W - t d meets the locus at C = {}, {:.1} nm: the complementary \
                 wavelength λc (P is a purple, the complement of {:.1} nm).",
                Self::pair(d.locus),
                d.wavelength_nm,
                d.wavelength_nm
            ),
            _ => {
                let near = distance(self.point, self.white_xy());
                let far = distance(d.boundary, self.white_xy());
                format!(
                    "purity = |P - W| / |B - W| = {} / {} = {}{}",
                    num(near),
                    num(far),
                    num(d.purity),
                    if d.purity > 1.0 {
                        ": above 1, beyond the boundary of real colours."
                    } else {
                        "."
                    }
                )
            }
        }
    }
}

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// Text placed beyond a point in `direction` reads away from it.
fn anchor_for(direction: DVec2) -> Anchor {
    if direction.x < -0.3 {
        Anchor::Right
    } else if direction.x > 0.3 {
        Anchor::Left
    } else {
        Anchor::Center
    }
}

/// Where the construction is.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ChartState {
    /// Items written so far.
    pub written: usize,
    /// Locus points so far.
    pub locus: usize,
    /// White points so far.
    pub whites: usize,
    /// Planckian points so far.
    pub planck: usize,
    /// Gamuts so far.
    pub gamuts: usize,
    /// The dominant-wavelength construction, when a point is analysed.
    pub construction: Option<Construction>,
}

/// Roles that keep the gamut triangles apart.
const GAMUT_ROLES: [Role; 4] = [Role::Set, Role::Chosen, Role::Positive, Role::Negative];

impl Snapshot for ChartState {
    type Item = ChartItem;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let info = info
            .var("locus points", self.locus as i64)
            .var("white points", self.whites as i64)
            .var("Planckian points", self.planck as i64)
            .var("gamuts", self.gamuts as i64);
        match &self.construction {
            Some(construction) => construction.vars(info),
            None => info,
        }
    }

    fn scene(&self, items: &[ChartItem]) -> Scene {
        let mut scene = chart_frame();
        let items = &items[..self.written.min(items.len())];
        let mut previous_locus: Option<[f64; 3]> = None;
        let mut previous_planck: Option<[f64; 3]> = None;
        for (index, item) in items.iter().enumerate() {
            let latest = index + 1 == items.len();
            match item {
                ChartItem::Locus(point @ [nm, x, y]) => {
                    if let Some([_, px, py]) = previous_locus {
                        scene.segment(chart_point([px, py]), chart_point([*x, *y]), Role::Ideal);
                    }
                    previous_locus = Some(*point);
                    let labelled =
                        (*nm as u32 - 380).is_multiple_of(20) && (440.0..=640.0).contains(nm);
                    if latest || labelled {
                        let role = if latest { Role::Current } else { Role::Label };
                        scene.point(chart_point([*x, *y]), format!("{nm:.0}"), role);
                    }
                }
                ChartItem::PurpleLine([a, b]) => {
                    let role = if latest { Role::Current } else { Role::Ideal };
                    scene.dashed(chart_point(*a), chart_point(*b), role);
                }
                ChartItem::White(white) => {
                    let role = if latest {
                        Role::Current
                    } else {
                        Role::Midpoint
                    };
                    scene.point(chart_point(white.standard), white.name, role);
                    let [sx, sy] = white.script;
                    let [x, y] = white.standard;
                    if (sx - x).abs().max((sy - y).abs()) > 0.002 {
                        scene.point(
                            chart_point(white.script),
                            format!("script's {}", white.name),
                            Role::Negative,
                        );
                    }
                }
                ChartItem::Planck(point @ [t, x, y]) => {
                    if let Some([_, px, py]) = previous_planck {
                        scene.segment(chart_point([px, py]), chart_point([*x, *y]), Role::Chosen);
                    }
                    previous_planck = Some(*point);
                    if latest || [1000.0, 2000.0, 4000.0, 10000.0].contains(t) {
                        let role = if latest { Role::Current } else { Role::Chosen };
                        scene.point(chart_point([*x, *y]), format!("{t:.0} K"), role);
                    }
                }
                ChartItem::Gamut(k) => {
                    let gamut = GAMUTS[*k % GAMUTS.len()];
                    draw_triangle(&mut scene, gamut.primaries, GAMUT_ROLES[*k % 4], latest);
                    // The legend, in the empty corner above the red end of the locus: a stroke
                    // of the triangle's colour and its name.
                    let row = 0.86 - 0.05 * (*k % GAMUTS.len()) as f64;
                    let role = GAMUT_ROLES[*k % 4];
                    scene.segment(chart_point([0.5, row]), chart_point([0.55, row]), role);
                    scene.text(chart_point([0.57, row]), gamut.name, Anchor::Left, role);
                }
                ChartItem::Dominant(_) => {}
            }
        }
        if let Some(construction) = self.construction.filter(|c| c.stage > 0) {
            construction.draw(&mut scene);
        }
        scene
    }
}

/// Records the chart's construction step by step, then the dominant wavelength of the input's
/// point (if any).
pub fn run_with(input: &ChartInput) -> Result<TraceStepper<ChartState>, InputError> {
    let dominant = input.validated()?;
    let mut rec = chart_steps();
    let mut st = rec.last_state();
    let done_line = if let (Some(point), Some(dominant)) = (input.point, dominant) {
        let mut construction = Construction {
            point,
            white: input.white(),
            dominant,
            stage: 0,
        };
        let mut advance = |rec: &mut Recorder<ChartState>, line: PointLine, stage: u8, item| {
            construction.stage = stage;
            st.construction = Some(construction);
            let narration = construction.narration();
            match item {
                Some(item) => {
                    st.written += 1;
                    rec.write(line, Milestone::Write, narration, &st, vec![item]);
                }
                None => rec.line(line, narration, &st),
            }
        };
        advance(&mut rec, PointLine::Point, 1, None);
        advance(&mut rec, PointLine::Direction, 2, None);
        advance(&mut rec, PointLine::Boundary, 3, None);
        advance(&mut rec, PointLine::Dominant, 4, None);
        if dominant.complementary {
            advance(&mut rec, PointLine::Complementary, 5, None);
        }
        advance(
            &mut rec,
            PointLine::Purity,
            6,
            Some(ChartItem::Dominant(dominant)),
        );
        (
            u16::from(PointLine::Done),
            "The chart and the construction are complete.",
        )
    } else {
        (u16::from(Line::Done), "The chart is complete.")
    };
    rec.write(done_line.0, Milestone::Phase, done_line.1, &st, Vec::new());
    Ok(rec.finish())
}

/// Records the chart's construction step by step (the chart alone, as for `{}`).
pub fn run() -> TraceStepper<ChartState> {
    let mut rec = chart_steps();
    let st = rec.last_state();
    rec.write(
        Line::Done,
        Milestone::Phase,
        "The chart is complete.",
        &st,
        Vec::new(),
    );
    rec.finish()
}

/// The chart's steps up to (not including) "done".
fn chart_steps() -> Recorder<ChartState> {
    let mut st = ChartState::default();
    let mut rec = Recorder::new(
        "Build the CIE 1931 chromaticity chart from the colour matching functions.",
        &st,
    );
    let write = |rec: &mut Recorder<ChartState>,
                 st: &mut ChartState,
                 line: Line,
                 milestone: Milestone,
                 narration: String,
                 item: ChartItem| {
        st.written += 1;
        rec.write(line, milestone, narration, st, vec![item]);
    };
    for point @ [nm, x, y] in chart_spectral_locus() {
        st.locus += 1;
        let narration = format!(
            "{nm:.0} nm: the spectral colour lies at (x, y) = ({}, {}).",
            num(x),
            num(y)
        );
        write(
            &mut rec,
            &mut st,
            Line::Locus,
            Milestone::Write,
            narration,
            ChartItem::Locus(point),
        );
    }
    let [violet, red] = purple_line();
    write(
        &mut rec,
        &mut st,
        Line::Purple,
        Milestone::Phase,
        "The purple line joins 380 nm to 780 nm: mixtures of violet and red, no spectral colour."
            .to_owned(),
        ChartItem::PurpleLine([violet, red]),
    );
    for white in white_points() {
        st.whites += 1;
        let narration = format!(
            "White point {} ({}): ({}, {}); the script prints ({}, {}).",
            white.name,
            white.meaning,
            num(white.standard[0]),
            num(white.standard[1]),
            num(white.script[0]),
            num(white.script[1])
        );
        write(
            &mut rec,
            &mut st,
            Line::Whites,
            Milestone::Write,
            narration,
            ChartItem::White(white),
        );
    }
    for point @ [t, x, y] in planckian_locus(&PLANCKIAN_TEMPERATURES) {
        st.planck += 1;
        let narration = format!(
            "A black body at {t:.0} K glows at (x, y) = ({}, {}).",
            num(x),
            num(y)
        );
        write(
            &mut rec,
            &mut st,
            Line::Planck,
            Milestone::Write,
            narration,
            ChartItem::Planck(point),
        );
    }
    for (k, gamut) in GAMUTS.iter().enumerate() {
        st.gamuts += 1;
        let narration = format!(
            "The {} triangle: every colour its primaries mix lies inside it.",
            gamut.name
        );
        write(
            &mut rec,
            &mut st,
            Line::Gamuts,
            Milestone::Write,
            narration,
            ChartItem::Gamut(k),
        );
    }
    rec
}

impl AlgorithmSpec for CieChart {
    type Input = ChartInput;
    type Stepper = TraceStepper<ChartState>;

    const META: Meta = Meta {
        id: "color.cie_chart",
        title: "The CIE chart",
        section: "2.4.2",
        chapter: crate::chapters::COLOUR,
    };

    fn presets() -> Vec<(&'static str, ChartInput)> {
        presets::all().into()
    }

    fn example_input() -> ChartInput {
        ChartInput::default()
    }

    fn listing(input: &ChartInput) -> Listing {
        if input.point.is_some() {
            PointLine::LISTING
        } else {
            Line::LISTING
        }
    }

    fn stepper(input: &ChartInput) -> Result<Self::Stepper, InputError> {
        run_with(input)
    }

    fn output(input: &ChartInput, items: &[ChartItem]) -> Value {
        let mut locus = Vec::new();
        let mut whites = Map::new();
        let mut planck = Vec::new();
        let mut dominant = Value::Null;
        for item in items {
            match item {
                ChartItem::Locus(point) => locus.push(json!(point)),
                ChartItem::White(white) => {
                    whites.insert(white.name.to_owned(), json!(white.standard));
                }
                ChartItem::Planck(point) => planck.push(json!(point)),
                ChartItem::Dominant(d) => {
                    dominant = json!({
                        "wavelength": d.wavelength_nm,
                        "complementary": d.complementary,
                        "purity": d.purity,
                        "boundary": d.boundary,
                    });
                }
                ChartItem::PurpleLine(_) | ChartItem::Gamut(_) => {}
            }
        }
        let mut output = json!({
            "spectral_locus": locus,
            "white_points": whites,
            "planckian_locus": planck,
        });
        if input.point.is_some() {
            output["dominant"] = dominant;
        }
        output
    }
}
