//! XYZ to L*u*v* (script 2.5.5, Eq. 2.14): the chromaticity in the CIE 1976 UCS diagram,
//! u' = 4X / (X + 15Y + 3Z) and v' = 9Y / (X + 15Y + 3Z), its offset from the white point's,
//! scaled by 13 L*. The script prints v' with 9X in the numerator; that is a misprint (see
//! `docs/errata.md`) and Stepwise uses 9Y. L* is the script's form (`lecture`) or CIE 1976's
//! (`cie1976`).
//!
//! ```
//! use stepwise_algorithms::color::{Formula, xyz_to_luv::xyz_to_luv};
//!
//! let white = [95.047, 100.0, 108.883];
//! let [l, u, v] = xyz_to_luv(white, white, Formula::Cie1976);
//! assert!((l - 100.0).abs() < 1e-9 && u.abs() < 1e-9 && v.abs() < 1e-9);
//! ```

use serde_json::{Value, json};
use stepwise_core::{AlgorithmSpec, InputError, Listing, Meta, Milestone, Scene, StepInfo};

use super::{CIE_EPSILON, Formula, XyzInput, lightness, maybe, num, triple};
use crate::trace::{Recorder, Snapshot, TraceStepper};

/// The registry entry.
pub struct XyzToLuv;

stepwise_core::listing! {
    /// The lines of the lecture's listing (`Line::LISTING`); CIE 1976's numbers its lines alike.
    enum Line {
        /// The colour's denominator.
        D => "d = X + 15 Y + 3 Z",
        /// u'.
        U => "u' = 4 X / d",
        /// v'.
        V => "v' = 9 Y / d                          -- the script prints 9 X: a misprint",
        /// The white's denominator.
        Dw => "dw = Xw + 15 Yw + 3 Zw",
        /// The white point's chromaticity.
        WhiteUv => "u'w = 4 Xw / dw;  v'w = 9 Yw / dw     -- the white point's chromaticity",
        /// The lightness L*.
        Lightness => "L* = 25 * (100 * Y / Yw)^(1/3) - 16   -- the script's lightness",
        /// u*.
        UStar => "u* = 13 L* (u' - u'w)",
        /// v*.
        VStar => "v* = 13 L* (v' - v'w)",
        /// Return the colour.
        Return => "return (L*, u*, v*)",
    }
}

/// The CIE 1976 listing, numbered as `Line`.
const CIE1976: Listing = Listing::new(&[
    "d = X + 15 Y + 3 Z",
    "u' = 4 X / d",
    "v' = 9 Y / d                          -- the script prints 9 X: a misprint",
    "dw = Xw + 15 Yw + 3 Zw",
    "u'w = 4 Xw / dw;  v'w = 9 Yw / dw     -- the white point's chromaticity",
    "L* = 116 (Y/Yw)^(1/3) - 16 if Y/Yw > (6/29)^3, else (29/3)^3 Y/Yw",
    "u* = 13 L* (u' - u'w)",
    "v* = 13 L* (v' - v'w)",
    "return (L*, u*, v*)",
]);

/// The values known after a line.
#[derive(Debug, Clone, PartialEq)]
pub struct LuvState {
    /// The colour.
    pub xyz: [f64; 3],
    /// The white point.
    pub white: [f64; 3],
    /// The lightness formula (the RGB cube's image is drawn with it too).
    pub formula: Formula,
    /// The colour's denominator X + 15Y + 3Z.
    pub d: Option<f64>,
    /// The colour's u', v'.
    pub uv: [Option<f64>; 2],
    /// The white's denominator.
    pub dw: Option<f64>,
    /// The white's u'w, v'w.
    pub uv_white: Option<[f64; 2]>,
    /// L*, u*, v* as far as computed.
    pub luv: [Option<f64>; 3],
    /// Whether the result has been returned.
    pub returned: bool,
}

impl Snapshot for LuvState {
    type Item = [f64; 3];

    fn vars(&self, info: StepInfo) -> StepInfo {
        let white = self.uv_white.map_or([None; 2], |w| w.map(Some));
        info.var("X", self.xyz[0])
            .var("Y", self.xyz[1])
            .var("Z", self.xyz[2])
            .var("d", maybe(self.d))
            .var("u'", maybe(self.uv[0]))
            .var("v'", maybe(self.uv[1]))
            .var("dw", maybe(self.dw))
            .var("u'w", maybe(white[0]))
            .var("v'w", maybe(white[1]))
            .var("L*", maybe(self.luv[0]))
            .var("u*", maybe(self.luv[1]))
            .var("v*", maybe(self.luv[2]))
    }

    fn scene(&self, _items: &[[f64; 3]]) -> Scene {
        let [l, u, v] = self.luv;
        let (white, formula) = (self.white, self.formula);
        let image = super::cube_image(white, |xyz| xyz_to_luv(xyz, white, formula));
        super::opponent_plane(["u*", "v*"], l, u.zip(v).map(|(u, v)| [u, v]), &image)
    }
}

/// u', v' of tristimulus values; `None` when X + 15Y + 3Z = 0 (black has no chromaticity).
pub fn uv_prime(xyz: [f64; 3]) -> Option<[f64; 2]> {
    let d = xyz[0] + 15.0 * xyz[1] + 3.0 * xyz[2];
    (d > 0.0).then(|| [4.0 * xyz[0] / d, 9.0 * xyz[1] / d])
}

/// The conversion without the steps (for inputs [`XyzInput::validated`] accepts). Black takes
/// the white point's chromaticity, so that u* = v* = 0.
pub fn xyz_to_luv(xyz: [f64; 3], white: [f64; 3], formula: Formula) -> [f64; 3] {
    let uv_white = uv_prime(white).unwrap_or([0.0; 2]);
    let uv = uv_prime(xyz).unwrap_or(uv_white);
    let l = lightness(xyz[1] / white[1], formula);
    [
        l,
        13.0 * l * (uv[0] - uv_white[0]),
        13.0 * l * (uv[1] - uv_white[1]),
    ]
}

/// Records the conversion line by line.
#[allow(
    clippy::too_many_lines,
    reason = "one block per listing line, in the listing's order, reads best as one function"
)]
pub fn run(xyz: [f64; 3], white: [f64; 3], formula: Formula) -> TraceStepper<LuvState> {
    let mut st = LuvState {
        xyz,
        white,
        formula,
        d: None,
        uv: [None; 2],
        dw: None,
        uv_white: None,
        luv: [None; 3],
        returned: false,
    };
    let mut rec = Recorder::new(
        format!(
            "Convert XYZ {} seen under the white {} to L*u*v* ({} formula).",
            triple(xyz),
            triple(white),
            formula.name()
        ),
        &st,
    );
    let d = xyz[0] + 15.0 * xyz[1] + 3.0 * xyz[2];
    st.d = Some(d);
    rec.line(Line::D, format!("d = X + 15 Y + 3 Z = {}.", num(d)), &st);
    let dw = white[0] + 15.0 * white[1] + 3.0 * white[2];
    let uv_white = [4.0 * white[0] / dw, 9.0 * white[1] / dw];
    let uv = uv_prime(xyz);
    if let Some([u, v]) = uv {
        st.uv[0] = Some(u);
        rec.line(Line::U, format!("u' = 4 X / d = {}.", num(u)), &st);
        st.uv[1] = Some(v);
        rec.line(
            Line::V,
            format!("v' = 9 Y / d = {} (9 Y, not the script's 9 X).", num(v)),
            &st,
        );
    } else {
        st.uv[0] = Some(uv_white[0]);
        rec.line(
            Line::U,
            "d = 0: black has no chromaticity; take the white's, so that u* = v* = 0.",
            &st,
        );
        st.uv[1] = Some(uv_white[1]);
        rec.line(Line::V, "Likewise v' = v'w.", &st);
    }
    st.dw = Some(dw);
    rec.line(
        Line::Dw,
        format!("dw = Xw + 15 Yw + 3 Zw = {}.", num(dw)),
        &st,
    );
    st.uv_white = Some(uv_white);
    rec.line(
        Line::WhiteUv,
        format!(
            "The white point's chromaticity: u'w = {}, v'w = {}.",
            num(uv_white[0]),
            num(uv_white[1])
        ),
        &st,
    );
    let t = xyz[1] / white[1];
    let l = lightness(t, formula);
    st.luv[0] = Some(l);
    let note = match formula {
        Formula::Lecture if 100.0 * t < 1.0 => {
            " (100 Y / Yw is below 1, where the script's form is no longer meant to be used)"
        }
        Formula::Cie1976 if t <= CIE_EPSILON => " (on the straight toe near black)",
        _ => "",
    };
    rec.line(Line::Lightness, format!("L* = {}{note}.", num(l)), &st);
    let [u, v] = st.uv.map(|c| c.unwrap_or(0.0));
    let u_star = 13.0 * l * (u - uv_white[0]);
    st.luv[1] = Some(u_star);
    rec.line(
        Line::UStar,
        format!(
            "u* = 13 * {} * ({} - {}) = {}.",
            num(l),
            num(u),
            num(uv_white[0]),
            num(u_star)
        ),
        &st,
    );
    let v_star = 13.0 * l * (v - uv_white[1]);
    st.luv[2] = Some(v_star);
    rec.line(
        Line::VStar,
        format!(
            "v* = 13 * {} * ({} - {}) = {}.",
            num(l),
            num(v),
            num(uv_white[1]),
            num(v_star)
        ),
        &st,
    );
    st.returned = true;
    let luv = [l, u_star, v_star];
    rec.write(
        Line::Return,
        Milestone::Phase,
        format!("L*u*v* = {}.", triple(luv)),
        &st,
        vec![luv],
    );
    rec.finish()
}

impl AlgorithmSpec for XyzToLuv {
    type Input = XyzInput;
    type Stepper = TraceStepper<LuvState>;

    const META: Meta = Meta {
        id: "color.xyz_to_luv",
        title: "XYZ to L*u*v*",
        section: "2.5.5",
        chapter: crate::chapters::COLOUR,
    };

    fn example_input() -> XyzInput {
        XyzInput::example(Formula::Lecture)
    }

    fn listing(input: &XyzInput) -> Listing {
        match input.formula {
            Formula::Lecture => Line::LISTING,
            Formula::Cie1976 => CIE1976,
        }
    }

    fn stepper(input: &XyzInput) -> Result<Self::Stepper, InputError> {
        let (xyz, white) = input.validated()?;
        Ok(run(xyz, white, input.formula))
    }

    fn output(_input: &XyzInput, items: &[[f64; 3]]) -> Value {
        json!({ "luv": items.first() })
    }
}
