//! The CIE chart's construction (script 2.4.2, 2.4.3), step by step: the spectral colours' points
//! every 5 nm form the horseshoe, the purple line closes it, the white points A, B, C and D65 go
//! inside, then the black body's colours from 1000 K to 25000 K (the Planckian locus), and last the
//! triangles of the script's phosphors and of sRGB.
//!
//! ```
//! use stepwise_algorithms::color::cie_chart::CieChart;
//! use stepwise_core::Registered;
//!
//! let mut run = Registered::<CieChart>::boxed().start_text("{}").expect("no input needed");
//! run.seek(run.total_steps());
//! assert_eq!(run.output()["spectral_locus"].as_array().map(Vec::len), Some(81));
//! ```

use serde::{Deserialize, Serialize};
use serde_json::{Map, Value, json};
use stepwise_core::{AlgorithmSpec, InputError, Listing, Meta, Milestone, Role, Scene, StepInfo};

use super::chromaticity::{GAMUTS, chart_spectral_locus, purple_line};
use super::data::{PLANCKIAN_TEMPERATURES, WhitePoint, planckian_locus, white_points};
use super::trace::{Recorder, Snapshot, TraceStepper};
use super::{CHAPTER, chart_frame, chart_point, draw_triangle, num};

/// The registry entry.
pub struct CieChart;

/// The chart needs no input: `{}`.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChartInput {}

const LISTING: Listing = Listing::new(&[
    "for λ = 380, 385, ..., 780 nm:  (x, y) of (x̄(λ), ȳ(λ), z̄(λ))    -- the spectral locus",
    "join 380 nm to 780 nm                                         -- the purple line",
    "for W in A, B, C, D65:  mark the white point W",
    "for T = 1000 ... 25000 K:  (x, y) of Planck's spectrum at T    -- the Planckian locus",
    "for each set of primaries:  draw its triangle                 -- the gamuts",
    "done",
]);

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
}

/// Where the construction is.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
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
}

/// Roles that keep the gamut triangles apart.
const GAMUT_ROLES: [Role; 4] = [Role::Set, Role::Chosen, Role::Positive, Role::Negative];

impl Snapshot for ChartState {
    type Item = ChartItem;

    fn vars(&self, info: StepInfo) -> StepInfo {
        info.var("locus points", self.locus as i64)
            .var("white points", self.whites as i64)
            .var("Planckian points", self.planck as i64)
            .var("gamuts", self.gamuts as i64)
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
                }
            }
        }
        scene
    }
}

/// Records the chart's construction step by step.
pub fn run() -> TraceStepper<ChartState> {
    let mut st = ChartState::default();
    let mut rec = Recorder::new(
        "Build the CIE 1931 chromaticity chart from the colour matching functions.",
        &st,
    );
    let write = |rec: &mut Recorder<ChartState>,
                 st: &mut ChartState,
                 line: u16,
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
            0,
            Milestone::Write,
            narration,
            ChartItem::Locus(point),
        );
    }
    let [violet, red] = purple_line();
    write(
        &mut rec,
        &mut st,
        1,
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
            2,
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
            3,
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
            4,
            Milestone::Write,
            narration,
            ChartItem::Gamut(k),
        );
    }
    rec.write(
        5,
        Milestone::Phase,
        "The chart is complete.",
        &st,
        Vec::new(),
    );
    rec.finish()
}

impl AlgorithmSpec for CieChart {
    type Input = ChartInput;
    type Stepper = TraceStepper<ChartState>;

    const META: Meta = Meta {
        id: "color.cie_chart",
        title: "The CIE chart",
        section: "2.4.2",
        chapter: CHAPTER,
    };

    fn example_input() -> ChartInput {
        ChartInput {}
    }

    fn listing(_input: &ChartInput) -> Listing {
        LISTING
    }

    fn stepper(_input: &ChartInput) -> Result<Self::Stepper, InputError> {
        Ok(run())
    }

    fn output(_input: &ChartInput, items: &[ChartItem]) -> Value {
        let mut locus = Vec::new();
        let mut whites = Map::new();
        let mut planck = Vec::new();
        for item in items {
            match item {
                ChartItem::Locus(point) => locus.push(json!(point)),
                ChartItem::White(white) => {
                    whites.insert(white.name.to_owned(), json!(white.standard));
                }
                ChartItem::Planck(point) => planck.push(json!(point)),
                ChartItem::PurpleLine(_) | ChartItem::Gamut(_) => {}
            }
        }
        json!({
            "spectral_locus": locus,
            "white_points": whites,
            "planckian_locus": planck,
        })
    }
}
