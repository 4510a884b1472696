//! RGB to CMY (script 2.5.2, Eq. 2.11): the subtractive primaries are what each additive one
//! leaves out of white, C = 1 - R, M = 1 - G, Y = 1 - B.
//!
//! ```
//! use stepwise_algorithms::color::rgb_to_cmy::rgb_to_cmy;
//!
//! assert_eq!(rgb_to_cmy([1.0, 0.25, 0.0]), [0.0, 0.75, 1.0]);
//! ```

use serde_json::{Value, json};
use stepwise_core::StepInfo;
use stepwise_core::{AlgorithmSpec, DVec3, InputError, Listing, Meta, Milestone, Role, Scene};

use super::{RGB_CORNERS, RgbInput, maybe, num, presets, rgb_cube, triple};
use crate::trace::{Recorder, Snapshot, TraceStepper};

/// The registry entry.
pub struct RgbToCmy;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// Cyan from red.
        Cyan => "C = 1 - R                             -- cyan: the red that is missing",
        /// Magenta from green.
        Magenta => "M = 1 - G                             -- magenta: the missing green",
        /// Yellow from blue.
        Yellow => "Y = 1 - B                             -- yellow: the missing blue",
        /// Return the colour.
        Return => "return (C, M, Y)",
    }
}

/// The values known after a line.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CmyState {
    /// The input colour.
    pub rgb: [f64; 3],
    /// C, M, Y as far as computed.
    pub cmy: [Option<f64>; 3],
    /// Whether the result has been returned.
    pub returned: bool,
}

impl Snapshot for CmyState {
    type Item = [f64; 3];

    fn vars(&self, info: StepInfo) -> StepInfo {
        let [r, g, b] = self.rgb;
        info.var("R", r)
            .var("G", g)
            .var("B", b)
            .var("C", maybe(self.cmy[0]))
            .var("M", maybe(self.cmy[1]))
            .var("Y", maybe(self.cmy[2]))
    }

    fn scene(&self, _items: &[[f64; 3]]) -> Scene {
        let mut scene = super::space_scene();
        rgb_cube(
            &mut scene,
            Some((self.rgb, format!("rgb {}", triple(self.rgb)))),
            RGB_CORNERS,
        );
        // CMY measures from the white corner: step back along each axis by C, M, Y.
        let unit = 10.0;
        let mut at = DVec3::splat(unit);
        let axes = [DVec3::X, DVec3::Y, DVec3::Z];
        for (amount, axis) in self.cmy.iter().zip(axes) {
            if let Some(amount) = amount {
                let next = at - axis * amount * unit;
                scene.segment3(at, next, Role::Chosen, false);
                at = next;
            }
        }
        if self.returned {
            let cmy = self.cmy.map(|c| c.unwrap_or(0.0));
            scene.point3(at, format!("cmy {}", triple(cmy)), Role::Chosen);
        }
        scene
    }
}

/// The conversion without the steps.
pub fn rgb_to_cmy(rgb: [f64; 3]) -> [f64; 3] {
    rgb.map(|c| 1.0 - c)
}

/// Records the conversion of `rgb` line by line.
pub fn run(rgb: [f64; 3]) -> TraceStepper<CmyState> {
    let mut st = CmyState {
        rgb,
        ..CmyState::default()
    };
    let mut rec = Recorder::new(format!("Convert rgb {} to CMY.", triple(rgb)), &st);
    let names = [
        ("C", "R", "cyan"),
        ("M", "G", "magenta"),
        ("Y", "B", "yellow"),
    ];
    for (k, (name, from, colour)) in names.iter().enumerate() {
        let value = 1.0 - rgb[k];
        st.cmy[k] = Some(value);
        rec.line(
            [Line::Cyan, Line::Magenta, Line::Yellow][k],
            format!(
                "{name} = 1 - {from} = {}: that much {colour} ink filters out {}.",
                num(value),
                ["red", "green", "blue"][k]
            ),
            &st,
        );
    }
    st.returned = true;
    let cmy = rgb_to_cmy(rgb);
    rec.write(
        Line::Return,
        Milestone::Phase,
        format!("cmy = {}.", triple(cmy)),
        &st,
        vec![cmy],
    );
    rec.finish()
}

impl AlgorithmSpec for RgbToCmy {
    type Input = RgbInput;
    type Stepper = TraceStepper<CmyState>;

    const META: Meta = Meta {
        id: "color.rgb_to_cmy",
        title: "RGB to CMY",
        section: "2.5.2",
        chapter: crate::chapters::COLOUR,
    };

    fn presets() -> Vec<(&'static str, RgbInput)> {
        super::rgb_presets()
    }

    fn example_input() -> RgbInput {
        RgbInput { rgb: presets::TEAL }
    }

    fn listing(_input: &RgbInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &RgbInput) -> Result<Self::Stepper, InputError> {
        Ok(run(input.validated()?))
    }

    fn output(_input: &RgbInput, items: &[[f64; 3]]) -> Value {
        json!({ "cmy": items.first() })
    }
}
