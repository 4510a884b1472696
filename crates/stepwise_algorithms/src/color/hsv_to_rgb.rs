//! HSV to RGB (script 2.5.3), following the script's conversion line by line: the hue picks one of
//! six sectors and the fraction `f` into it; the components are the value `v` and three
//! intermediate levels `m`, `n`, `k`, arranged by sector. A grey must come with the hue -1
//! (undefined), as the script demands; any other hue with s = 0 is the script's error case and is
//! refused with the input.
//!
//! ```
//! use stepwise_algorithms::color::hsv_to_rgb::hsv_to_rgb;
//!
//! assert_eq!(hsv_to_rgb([30.0, 1.0, 1.0]), [1.0, 0.5, 0.0]);
//! assert_eq!(hsv_to_rgb([-1.0, 0.0, 0.25]), [0.25, 0.25, 0.25]);
//! ```

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field, Number};
use stepwise_core::{
    AlgorithmSpec, DVec3, Edit, InputError, Listing, Meta, Milestone, Role, Scene, Shape3,
    StepInfo, VarValue,
};

use super::triple;
use super::{UNIT, check_finite, check_unit, hex_slice, hexcone, hexcone_point, maybe, num};
use crate::trace::{Recorder, Snapshot, TraceStepper};

/// The registry entry.
pub struct HsvToRgb;

/// Input: a colour in HSV.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HsvInput {
    /// Hue in degrees (0 to 360, or -1 for undefined), saturation and value in [0, 1].
    pub hsv: [f64; 3],
}

impl Edit for HsvInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        const HSV: &[Number] = &[Number::range(-1.0, 360.0).decimals(2).slider(), UNIT, UNIT];
        let field = Field::new("hsv", "h (degrees, -1 undefined), s, v")
            .components(&["h", "s", "v"])
            .per_component(HSV);
        e.reals(&field, &mut self.hsv, &UNIT);
    }
}

impl HsvInput {
    /// Checks the ranges and the script's rule that s = 0 goes with h = -1 and only with it.
    pub fn validated(&self) -> Result<[f64; 3], InputError> {
        let [h, s, v] = self.hsv;
        check_finite("hsv[0]", h)?;
        check_unit("hsv[1]", s)?;
        check_unit("hsv[2]", v)?;
        if h != -1.0 && !(0.0..=360.0).contains(&h) {
            return Err(InputError::field(
                "hsv[0]",
                format!(
                    "{} is not a hue: give degrees from 0 to 360, or -1 for undefined",
                    num(h)
                ),
            ));
        }
        if s == 0.0 && h != -1.0 {
            return Err(InputError::field(
                "hsv[0]",
                format!(
                    "with s = 0 the hue must be -1 (undefined); the script's conversion treats \
                     h = {} here as an error",
                    num(h)
                ),
            ));
        }
        if s > 0.0 && h == -1.0 {
            return Err(InputError::field(
                "hsv[0]",
                "h = -1 (undefined) needs s = 0; a saturated colour needs a hue from 0 to 360",
            ));
        }
        Ok(self.hsv)
    }
}

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The achromatic test.
        Achromatic => "if s == 0:                            -- achromatic",
        /// A grey.
        Grey => "  if h == -1:  r = g = b = v          -- a grey",
        /// Otherwise an error, refused with the input.
        #[allow(dead_code, reason = "the input check refuses the colour before the run")]
        Error => "  else:  error                        -- refused with the input",
        /// The chromatic branch.
        Chromatic => "else:                                 -- chromatic",
        /// A hue of 360 is 0.
        Wrap => "  if h == 360:  h = 0",
        /// The hue in sixths of a turn.
        Sixths => "  h = h / 60                          -- in sixths of a turn",
        /// The sector and the fraction into it.
        Sector => "  i = floor(h);  f = h - i            -- the sector and how far into it",
        /// The smallest component.
        M => "  m = v * (1 - s)",
        /// The falling component.
        N => "  n = v * (1 - s * f)",
        /// The rising component.
        K => "  k = v * (1 - s * (1 - f))",
        /// Sector 0's arrangement.
        Sector0 => "  if i == 0:  (r, g, b) = (v, k, m)",
        /// Sector 1's arrangement.
        Sector1 => "  if i == 1:  (r, g, b) = (n, v, m)",
        /// Sector 2's arrangement.
        Sector2 => "  if i == 2:  (r, g, b) = (m, v, k)",
        /// Sector 3's arrangement.
        Sector3 => "  if i == 3:  (r, g, b) = (m, n, v)",
        /// Sector 4's arrangement.
        Sector4 => "  if i == 4:  (r, g, b) = (k, m, v)",
        /// Sector 5's arrangement.
        Sector5 => "  if i == 5:  (r, g, b) = (v, m, n)",
        /// Return the colour.
        Return => "return (r, g, b)",
    }
}

/// The values known after a line.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RgbState {
    /// The input colour.
    pub hsv: [f64; 3],
    /// The hue as the listing changes it (degrees, then sixths of a turn).
    pub h: f64,
    /// The sector, 0 to 5.
    pub i: Option<i64>,
    /// The fraction into the sector.
    pub f: Option<f64>,
    /// `v (1 - s)`.
    pub m: Option<f64>,
    /// `v (1 - s f)`.
    pub n: Option<f64>,
    /// `v (1 - s (1 - f))`.
    pub k: Option<f64>,
    /// The components, once assigned.
    pub rgb: Option<[f64; 3]>,
    /// Whether the result has been returned.
    pub returned: bool,
}

impl Snapshot for RgbState {
    type Item = [f64; 3];

    fn vars(&self, info: StepInfo) -> StepInfo {
        let [_, s, v] = self.hsv;
        let rgb = self.rgb.map_or([None; 3], |c| c.map(Some));
        info.var("h", self.h)
            .var("s", s)
            .var("v", v)
            .var(
                "i",
                self.i
                    .map_or_else(|| VarValue::Text("?".to_owned()), VarValue::Int),
            )
            .var("f", maybe(self.f))
            .var("m", maybe(self.m))
            .var("n", maybe(self.n))
            .var("k", maybe(self.k))
            .var("r", maybe(rgb[0]))
            .var("g", maybe(rgb[1]))
            .var("b", maybe(rgb[2]))
    }

    fn scene(&self, _items: &[[f64; 3]]) -> Scene {
        let mut scene = super::space_scene();
        hexcone(&mut scene);
        let [h, s, v] = self.hsv;
        hex_slice(&mut scene, 1.0, v, Role::Guide);
        if let Some(i) = self.i {
            let start = i as f64 * 60.0;
            scene.push3(Shape3::Polygon {
                points: vec![
                    hexcone_point(-1.0, 0.0, v),
                    hexcone_point(start, 1.0, v),
                    hexcone_point(start + 60.0, 1.0, v),
                ],
                role: Role::Candidate,
            });
        }
        let at = hexcone_point(h, s, v);
        let label = match (self.returned, self.rgb) {
            (true, Some(rgb)) => format!("rgb {}", triple(rgb)),
            _ => format!("hsv {}", triple(self.hsv)),
        };
        scene.segment3(DVec3::new(0.0, at.y, 0.0), at, Role::Chosen, false);
        scene.point3(at, label, Role::Current);
        // The input's colour, and once returned the colour the computed components make.
        let mut colours = vec![("input hsv".to_owned(), super::hsv_bytes(h, s, v))];
        if let (true, Some(rgb)) = (self.returned, self.rgb) {
            colours.push(("output rgb".to_owned(), rgb.map(super::to_byte)));
        }
        scene.add_panel(super::swatches(&colours));
        scene
    }
}

/// The conversion without the steps (for inputs [`HsvInput::validated`] accepts).
pub fn hsv_to_rgb(hsv: [f64; 3]) -> [f64; 3] {
    run(hsv).last().rgb.unwrap_or([0.0; 3])
}

/// Records the conversion of `hsv` line by line.
#[allow(
    clippy::too_many_lines,
    reason = "one block per listing line, in the listing's order, reads best as one function"
)]
pub fn run(hsv: [f64; 3]) -> TraceStepper<RgbState> {
    let [h0, s, v] = hsv;
    let mut st = RgbState {
        hsv,
        h: h0,
        ..RgbState::default()
    };
    let mut rec = Recorder::new(format!("Convert hsv {} to RGB.", triple(hsv)), &st);
    if s == 0.0 {
        rec.line(Line::Achromatic, "s == 0: the colour is achromatic.", &st);
        st.rgb = Some([v; 3]);
        rec.line(
            Line::Grey,
            format!("h == -1: a grey, r = g = b = v = {}.", num(v)),
            &st,
        );
    } else {
        rec.line(Line::Achromatic, format!("s = {} is not 0.", num(s)), &st);
        rec.line(Line::Chromatic, "The colour is chromatic.", &st);
        if st.h == 360.0 {
            st.h = 0.0;
            rec.line(Line::Wrap, "h == 360 is the same hue as 0: h = 0.", &st);
        } else {
            rec.line(Line::Wrap, format!("h = {} is not 360.", num(st.h)), &st);
        }
        st.h /= 60.0;
        rec.line(
            Line::Sixths,
            format!("h / 60 = {} sixths of a turn.", num(st.h)),
            &st,
        );
        let i = st.h.floor();
        let f = st.h - i;
        st.i = Some(i as i64);
        st.f = Some(f);
        rec.line(
            Line::Sector,
            format!("Sector i = {}, a fraction f = {} into it.", num(i), num(f)),
            &st,
        );
        let m = v * (1.0 - s);
        st.m = Some(m);
        rec.line(
            Line::M,
            format!("m = v (1 - s) = {}: the smallest component.", num(m)),
            &st,
        );
        let n = v * (1.0 - s * f);
        st.n = Some(n);
        rec.line(
            Line::N,
            format!("n = v (1 - s f) = {}: falling through the sector.", num(n)),
            &st,
        );
        let k = v * (1.0 - s * (1.0 - f));
        st.k = Some(k);
        rec.line(
            Line::K,
            format!(
                "k = v (1 - s (1 - f)) = {}: rising through the sector.",
                num(k)
            ),
            &st,
        );
        let arrangements = [
            [v, k, m],
            [n, v, m],
            [m, v, k],
            [m, n, v],
            [k, m, v],
            [v, m, n],
        ];
        let sector_names = [
            "red to yellow",
            "yellow to green",
            "green to cyan",
            "cyan to blue",
            "blue to magenta",
            "magenta to red",
        ];
        for (sector, rgb) in arrangements.iter().enumerate() {
            let line = [
                Line::Sector0,
                Line::Sector1,
                Line::Sector2,
                Line::Sector3,
                Line::Sector4,
                Line::Sector5,
            ][sector];
            if st.i == Some(sector as i64) {
                st.rgb = Some(*rgb);
                rec.line(
                    line,
                    format!(
                        "i == {sector} ({}): (r, g, b) = {}.",
                        sector_names[sector],
                        triple(*rgb)
                    ),
                    &st,
                );
            } else {
                rec.line(line, format!("i is not {sector}."), &st);
            }
        }
    }
    st.returned = true;
    let rgb = st.rgb.unwrap_or([0.0; 3]);
    rec.write(
        Line::Return,
        Milestone::Phase,
        format!("rgb = {}.", triple(rgb)),
        &st,
        vec![rgb],
    );
    rec.finish()
}

impl AlgorithmSpec for HsvToRgb {
    type Input = HsvInput;
    type Stepper = TraceStepper<RgbState>;

    const META: Meta = Meta {
        id: "color.hsv_to_rgb",
        title: "HSV to RGB",
        section: "2.5.3",
        chapter: crate::chapters::COLOUR,
    };

    fn example_input() -> HsvInput {
        HsvInput {
            hsv: [200.0, 0.6, 0.9],
        }
    }

    fn listing(_input: &HsvInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &HsvInput) -> Result<Self::Stepper, InputError> {
        Ok(run(input.validated()?))
    }

    fn output(_input: &HsvInput, items: &[[f64; 3]]) -> Value {
        json!({ "rgb": items.first() })
    }
}
