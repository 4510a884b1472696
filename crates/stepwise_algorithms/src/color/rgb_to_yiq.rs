//! RGB to YIQ (script 2.5.4, Eq. 2.12), the NTSC television coding: the luminance Y and two
//! colour-difference signals, I (orange to cyan) and Q (green to magenta), each a row of the
//! script's matrix applied to (R, G, B).
//!
//! ```
//! use stepwise_algorithms::color::rgb_to_yiq::rgb_to_yiq;
//!
//! let [y, i, q] = rgb_to_yiq([1.0, 1.0, 1.0]);
//! assert!((y - 1.0).abs() < 1e-12 && i.abs() < 1e-12 && q.abs() < 1e-12);
//! ```

use serde_json::{Value, json};
use stepwise_core::{
    AlgorithmSpec, DVec3, InputError, Listing, Meta, Milestone, Role, Scene, StepInfo,
};

use super::{RgbInput, maybe, num, presets, triple};
use crate::trace::{Recorder, Snapshot, TraceStepper};

/// The registry entry.
pub struct RgbToYiq;

/// The script's matrix (2.12): rows Y, I, Q; columns R, G, B.
pub const YIQ_MATRIX: [[f64; 3]; 3] = [
    [0.299, 0.587, 0.114],
    [0.596, -0.275, -0.321],
    [0.212, -0.523, 0.311],
];

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The luminance Y.
        Luminance => "Y = 0.299 R + 0.587 G + 0.114 B       -- luminance",
        /// The in-phase signal I.
        InPhase => "I = 0.596 R - 0.275 G - 0.321 B       -- in-phase: orange to cyan",
        /// The quadrature signal Q.
        Quadrature => "Q = 0.212 R - 0.523 G + 0.311 B       -- quadrature: green to magenta",
        /// Return the colour.
        Return => "return (Y, I, Q)",
    }
}

/// The values known after a line.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct YiqState {
    /// The input colour.
    pub rgb: [f64; 3],
    /// Y, I, Q as far as computed.
    pub yiq: [Option<f64>; 3],
    /// Whether the result has been returned.
    pub returned: bool,
}

/// A point of YIQ space in the scene: I to the right, Y up, Q toward the viewer.
fn yiq_point(yiq: [f64; 3]) -> DVec3 {
    DVec3::new(yiq[1], yiq[0], yiq[2]) * 10.0
}

impl Snapshot for YiqState {
    type Item = [f64; 3];

    fn vars(&self, info: StepInfo) -> StepInfo {
        let [r, g, b] = self.rgb;
        info.var("R", r)
            .var("G", g)
            .var("B", b)
            .var("Y", maybe(self.yiq[0]))
            .var("I", maybe(self.yiq[1]))
            .var("Q", maybe(self.yiq[2]))
    }

    fn scene(&self, _items: &[[f64; 3]]) -> Scene {
        let mut scene = super::space_scene();
        // The RGB cube as the matrix maps it: a slanted box around the grey axis.
        let corner = |bits: usize| {
            yiq_point(rgb_to_yiq([
                (bits & 1) as f64,
                ((bits >> 1) & 1) as f64,
                ((bits >> 2) & 1) as f64,
            ]))
        };
        for a in 0..8 {
            for bit in [1, 2, 4] {
                if a & bit == 0 {
                    scene.segment3(corner(a), corner(a | bit), Role::Guide, false);
                }
            }
        }
        for (bits, name) in super::RGB_CORNERS.iter().enumerate() {
            scene.point3(corner(bits), *name, Role::Label);
        }
        scene.segment3(corner(0), corner(7), Role::Grid, true);
        scene.segment3(
            DVec3::new(-6.0, 0.0, 0.0),
            DVec3::new(6.0, 0.0, 0.0),
            Role::Grid,
            true,
        );
        scene.point3(DVec3::new(6.0, 0.0, 0.0), "+I", Role::Label);
        scene.segment3(
            DVec3::new(0.0, 0.0, -6.0),
            DVec3::new(0.0, 0.0, 6.0),
            Role::Grid,
            true,
        );
        scene.point3(DVec3::new(0.0, 0.0, 6.0), "+Q", Role::Label);
        let known = self.yiq.map(|c| c.unwrap_or(0.0));
        if self.yiq.iter().any(Option::is_some) {
            let at = yiq_point(known);
            scene.segment3(DVec3::new(0.0, at.y, 0.0), at, Role::Chosen, true);
            let label = if self.returned {
                format!("yiq {}", triple(known))
            } else {
                String::new()
            };
            scene.point3(at, label, Role::Current);
        }
        scene
    }
}

/// The conversion without the steps: the script's matrix times (R, G, B).
pub fn rgb_to_yiq(rgb: [f64; 3]) -> [f64; 3] {
    YIQ_MATRIX.map(|row| row[0] * rgb[0] + row[1] * rgb[1] + row[2] * rgb[2])
}

/// Records the conversion of `rgb` line by line.
pub fn run(rgb: [f64; 3]) -> TraceStepper<YiqState> {
    let mut st = YiqState {
        rgb,
        ..YiqState::default()
    };
    let mut rec = Recorder::new(format!("Convert rgb {} to YIQ.", triple(rgb)), &st);
    let yiq = rgb_to_yiq(rgb);
    let meanings = [
        "the luminance, what a black-and-white set shows",
        "the in-phase signal, orange (+) to cyan (-)",
        "the quadrature signal, magenta (+) to green (-)",
    ];
    for (k, name) in ["Y", "I", "Q"].iter().enumerate() {
        st.yiq[k] = Some(yiq[k]);
        let row = YIQ_MATRIX[k];
        let mut terms = String::new();
        for (j, (coefficient, component)) in row.iter().zip(rgb).enumerate() {
            let sign = match (j, *coefficient < 0.0) {
                (0, false) => "",
                (0, true) => "-",
                (_, false) => " + ",
                (_, true) => " - ",
            };
            terms.push_str(sign);
            terms.push_str(&num(coefficient.abs()));
            terms.push_str(" * ");
            terms.push_str(&num(component));
        }
        rec.line(
            [Line::Luminance, Line::InPhase, Line::Quadrature][k],
            format!("{name} = {terms} = {}: {}.", num(yiq[k]), meanings[k]),
            &st,
        );
    }
    st.returned = true;
    rec.write(
        Line::Return,
        Milestone::Phase,
        format!("yiq = {}.", triple(yiq)),
        &st,
        vec![yiq],
    );
    rec.finish()
}

impl AlgorithmSpec for RgbToYiq {
    type Input = RgbInput;
    type Stepper = TraceStepper<YiqState>;

    const META: Meta = Meta {
        id: "color.rgb_to_yiq",
        title: "RGB to YIQ",
        section: "2.5.4",
        chapter: crate::chapters::COLOUR,
    };

    fn presets() -> Vec<(&'static str, RgbInput)> {
        super::rgb_presets()
    }

    fn example_input() -> RgbInput {
        RgbInput {
            rgb: presets::ORANGE,
        }
    }

    fn listing(_input: &RgbInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &RgbInput) -> Result<Self::Stepper, InputError> {
        Ok(run(input.validated()?))
    }

    fn output(_input: &RgbInput, items: &[[f64; 3]]) -> Value {
        json!({ "yiq": items.first() })
    }
}
