//! RGB to HSV (script 2.5.3), following the script's conversion line by line: the value is the
//! largest component, the saturation the spread over the value, and the hue comes from how far the
//! other two components lie below the largest one, in one of three 120° halves named after the
//! largest component. A grey (s = 0) has no hue: h = -1, as in the script.
//!
//! ```
//! use stepwise_algorithms::color::{RgbInput, rgb_to_hsv::rgb_to_hsv};
//!
//! assert_eq!(rgb_to_hsv([1.0, 0.5, 0.0]), [30.0, 1.0, 1.0]);
//! assert_eq!(rgb_to_hsv([0.5, 0.5, 0.5]), [-1.0, 0.0, 0.5]);
//! ```

use serde_json::{Value, json};
use stepwise_core::{AlgorithmSpec, InputError, Listing, Meta, Milestone, Role, Scene, StepInfo};

use super::{RgbInput, hex_slice, hexcone, hexcone_point, maybe, num, presets, triple};
use crate::trace::{Recorder, Snapshot, TraceStepper};

/// The registry entry.
pub struct RgbToHsv;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The value.
        Value => "v = max(r, g, b)                      -- the value",
        /// The smallest component.
        Min => "temp = min(r, g, b)",
        /// The black test.
        Black => "if v == 0:",
        /// Black has no saturation.
        BlackSaturation => "  s = 0                               -- black",
        /// The saturation.
        Saturation => "else:  s = (v - temp) / v             -- the saturation",
        /// The grey test.
        Grey => "if s == 0:",
        /// A grey has no hue.
        NoHue => "  h = -1                              -- grey: the hue is undefined",
        /// The chromatic branch.
        Hue => "else:",
        /// How far red lies below the maximum.
        Cr => "  cr = (v - r) / (v - temp)           -- how far each component lies below the maximum",
        /// How far green lies below the maximum.
        Cg => "  cg = (v - g) / (v - temp)",
        /// How far blue lies below the maximum.
        Cb => "  cb = (v - b) / (v - temp)",
        /// The hue when red is the maximum.
        RedMax => "  if r == v:  h = cb - cg             -- between yellow and magenta",
        /// The hue when green is the maximum.
        GreenMax => "  if g == v:  h = 2 + cr - cb         -- between cyan and yellow",
        /// The hue when blue is the maximum.
        BlueMax => "  if b == v:  h = 4 + cg - cr         -- between magenta and cyan",
        /// The hue in degrees.
        Degrees => "  h = 60 * h                          -- to degrees",
        /// A negative hue turns once around.
        Wrap => "  if h < 0:  h = h + 360",
        /// Return the colour.
        Return => "return (h, s, v)",
    }
}

/// The values known after a line.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct HsvState {
    /// The input colour.
    pub rgb: [f64; 3],
    /// The value.
    pub v: Option<f64>,
    /// The smallest component.
    pub temp: Option<f64>,
    /// The saturation.
    pub s: Option<f64>,
    /// Distances of red, green and blue below the maximum, relative to the spread.
    pub c: [Option<f64>; 3],
    /// The hue so far (in sixths of a turn until converted to degrees).
    pub h: Option<f64>,
    /// Whether `h` is in degrees already.
    pub degrees: bool,
    /// The result, once returned.
    pub hsv: Option<[f64; 3]>,
}

impl Snapshot for HsvState {
    type Item = [f64; 3];

    fn vars(&self, info: StepInfo) -> StepInfo {
        let [r, g, b] = self.rgb;
        info.var("r", r)
            .var("g", g)
            .var("b", b)
            .var("v", maybe(self.v))
            .var("temp", maybe(self.temp))
            .var("s", maybe(self.s))
            .var("cr", maybe(self.c[0]))
            .var("cg", maybe(self.c[1]))
            .var("cb", maybe(self.c[2]))
            .var("h", maybe(self.h))
    }

    fn scene(&self, _items: &[[f64; 3]]) -> Scene {
        let mut scene = super::space_scene();
        hexcone(&mut scene);
        if let Some(v) = self.v {
            hex_slice(&mut scene, 1.0, v, Role::Candidate);
            if let Some(s) = self.s
                && s > 0.0
                && s < 1.0
            {
                hex_slice(&mut scene, s, v, Role::Midpoint);
            }
        }
        if let Some([h, s, v]) = self.hsv {
            let at = hexcone_point(h, s, v);
            scene.segment3(hexcone_point(-1.0, 0.0, v), at, Role::Chosen, false);
            scene.point3(at, format!("hsv {}", triple([h, s, v])), Role::Current);
        }
        // The colour itself, and once known its hue at full saturation and value, and its value
        // as a grey.
        let mut colours = vec![("input rgb".to_owned(), self.rgb.map(super::to_byte))];
        if let Some([h, _, v]) = self.hsv {
            if h >= 0.0 {
                colours.push((format!("hue {}°", num(h)), super::hsv_bytes(h, 1.0, 1.0)));
            }
            colours.push((format!("value {}", num(v)), super::hsv_bytes(0.0, 0.0, v)));
        }
        scene.add_panel(super::swatches(&colours));
        scene
    }
}

/// The conversion without the steps: `[h, s, v]` with h in degrees, -1 for a grey.
pub fn rgb_to_hsv(rgb: [f64; 3]) -> [f64; 3] {
    run(rgb).last().hsv.unwrap_or([-1.0, 0.0, 0.0])
}

/// Records the conversion of `rgb` line by line.
#[allow(
    clippy::too_many_lines,
    reason = "one block per listing line, in the listing's order, reads best as one function"
)]
pub fn run(rgb: [f64; 3]) -> TraceStepper<HsvState> {
    let [r, g, b] = rgb;
    let mut st = HsvState {
        rgb,
        ..HsvState::default()
    };
    let mut rec = Recorder::new(format!("Convert rgb {} to HSV.", triple(rgb)), &st);

    let v = r.max(g).max(b);
    st.v = Some(v);
    rec.line(
        Line::Value,
        format!("The value is the largest component: v = {}.", num(v)),
        &st,
    );
    let temp = r.min(g).min(b);
    st.temp = Some(temp);
    rec.line(
        Line::Min,
        format!("The smallest component: temp = {}.", num(temp)),
        &st,
    );
    rec.line(
        Line::Black,
        if v == 0.0 {
            "v == 0: the colour is black.".to_owned()
        } else {
            format!("v = {} is not 0.", num(v))
        },
        &st,
    );
    let s = if v == 0.0 {
        st.s = Some(0.0);
        rec.line(
            Line::BlackSaturation,
            "Black has no saturation: s = 0.",
            &st,
        );
        0.0
    } else {
        let s = (v - temp) / v;
        st.s = Some(s);
        rec.line(
            Line::Saturation,
            format!(
                "s = (v - temp) / v = ({} - {}) / {} = {}.",
                num(v),
                num(temp),
                num(v),
                num(s)
            ),
            &st,
        );
        s
    };
    let h = if s == 0.0 {
        rec.line(Line::Grey, "s == 0: all three components are equal.", &st);
        st.h = Some(-1.0);
        rec.line(Line::NoHue, "A grey has no hue: h = -1 (undefined).", &st);
        -1.0
    } else {
        rec.line(
            Line::Grey,
            format!("s = {} is not 0, so the colour has a hue.", num(s)),
            &st,
        );
        rec.line(Line::Hue, "Compute the hue.", &st);
        let spread = v - temp;
        let names = ["cr", "cg", "cb"];
        let mut c = [0.0; 3];
        for (k, component) in rgb.iter().enumerate() {
            c[k] = (v - component) / spread;
            st.c[k] = Some(c[k]);
            rec.line(
                [Line::Cr, Line::Cg, Line::Cb][k],
                format!(
                    "{} = (v - {}) / (v - temp) = {}: how far {} lies below the maximum.",
                    names[k],
                    ["r", "g", "b"][k],
                    num(c[k]),
                    ["red", "green", "blue"][k]
                ),
                &st,
            );
        }
        let [cr, cg, cb] = c;
        // The script tests all three without else: where two components tie for the maximum both
        // formulas give the same hue (see the tests), so the last one that applies stands.
        let mut h = f64::NAN;
        let tests = [
            (Line::RedMax, r == v, cb - cg, "r == v: h = cb - cg", "red"),
            (
                Line::GreenMax,
                g == v,
                2.0 + cr - cb,
                "g == v: h = 2 + cr - cb",
                "green",
            ),
            (
                Line::BlueMax,
                b == v,
                4.0 + cg - cr,
                "b == v: h = 4 + cg - cr",
                "blue",
            ),
        ];
        for (line, holds, value, text, name) in tests {
            if holds {
                h = value;
                st.h = Some(h);
                rec.line(
                    line,
                    format!("{text} = {} (sixths of a turn from red).", num(h)),
                    &st,
                );
            } else {
                rec.line(line, format!("{name} is not the maximum."), &st);
            }
        }
        h *= 60.0;
        st.h = Some(h);
        st.degrees = true;
        rec.line(Line::Degrees, format!("In degrees: h = {}.", num(h)), &st);
        if h < 0.0 {
            h += 360.0;
            st.h = Some(h);
            rec.line(
                Line::Wrap,
                format!("h < 0, so add 360: h = {}.", num(h)),
                &st,
            );
        } else {
            rec.line(Line::Wrap, "h >= 0: nothing to add.", &st);
        }
        h
    };
    let hsv = [h, s, v];
    st.hsv = Some(hsv);
    rec.write(
        Line::Return,
        Milestone::Phase,
        format!(
            "hsv = {}{}.",
            triple(hsv),
            if h < 0.0 { ", the hue undefined" } else { "" }
        ),
        &st,
        vec![hsv],
    );
    rec.finish()
}

impl AlgorithmSpec for RgbToHsv {
    type Input = RgbInput;
    type Stepper = TraceStepper<HsvState>;

    const META: Meta = Meta {
        id: "color.rgb_to_hsv",
        title: "RGB to HSV",
        section: "2.5.3",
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
        json!({ "hsv": items.first() })
    }
}
