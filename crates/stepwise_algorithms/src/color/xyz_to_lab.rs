//! XYZ to L*a*b* (script 2.5.5, Eq. 2.13): cube roots of the colour's tristimulus values relative
//! to the white point's, differences of them as the opponent axes a* (green to red) and b* (blue
//! to yellow), and the lightness L*, either in the script's form (`lecture`) or in CIE 1976's with
//! its straight toe near black (`cie1976`).
//!
//! ```
//! use stepwise_algorithms::color::{Formula, xyz_to_lab::xyz_to_lab};
//!
//! let white = [95.047, 100.0, 108.883];
//! let [l, a, b] = xyz_to_lab(white, white, Formula::Cie1976);
//! assert!((l - 100.0).abs() < 1e-9 && a.abs() < 1e-9 && b.abs() < 1e-9);
//! // The script's form gives 25 * 100^(1/3) - 16 = 100.04 for white.
//! let [l, _, _] = xyz_to_lab(white, white, Formula::Lecture);
//! assert!((l - 100.0397).abs() < 1e-4);
//! ```

use serde_json::{Value, json};
use stepwise_core::{AlgorithmSpec, InputError, Listing, Meta, Milestone, Scene, StepInfo};

use super::{CIE_EPSILON, Formula, XyzInput, cie_f, lightness, maybe, num, triple};
use crate::trace::{Recorder, Snapshot, TraceStepper};

/// The registry entry.
pub struct XyzToLab;

stepwise_core::listing! {
    /// The lines of the lecture's listing (`Line::LISTING`); CIE 1976's numbers its lines alike.
    enum Line {
        /// The function of X.
        Fx => "fx = (X / Xw)^(1/3)",
        /// The function of Y.
        Fy => "fy = (Y / Yw)^(1/3)",
        /// The function of Z.
        Fz => "fz = (Z / Zw)^(1/3)",
        /// The lightness L*.
        Lightness => "L* = 25 * (100 * Y / Yw)^(1/3) - 16   -- the script's lightness",
        /// a*, green to red.
        A => "a* = 500 * (fx - fy)                  -- green (-) to red (+)",
        /// b*, blue to yellow.
        B => "b* = 200 * (fy - fz)                  -- blue (-) to yellow (+)",
        /// Return the colour.
        Return => "return (L*, a*, b*)",
    }
}

/// The CIE 1976 listing, numbered as `Line`.
const CIE1976: Listing = Listing::new(&[
    "fx = f(X / Xw)    -- f(t) = t^(1/3) if t > (6/29)^3, else t / (3 (6/29)^2) + 4/29",
    "fy = f(Y / Yw)",
    "fz = f(Z / Zw)",
    "L* = 116 * fy - 16                    -- CIE 1976 lightness",
    "a* = 500 * (fx - fy)                  -- green (-) to red (+)",
    "b* = 200 * (fy - fz)                  -- blue (-) to yellow (+)",
    "return (L*, a*, b*)",
]);

/// The values known after a line.
#[derive(Debug, Clone, PartialEq)]
pub struct LabState {
    /// The colour.
    pub xyz: [f64; 3],
    /// The white point.
    pub white: [f64; 3],
    /// The lightness formula (the RGB cube's image is drawn with it too).
    pub formula: Formula,
    /// fx, fy, fz as far as computed.
    pub f: [Option<f64>; 3],
    /// L*, a*, b* as far as computed.
    pub lab: [Option<f64>; 3],
    /// Whether the result has been returned.
    pub returned: bool,
}

impl Snapshot for LabState {
    type Item = [f64; 3];

    fn vars(&self, info: StepInfo) -> StepInfo {
        info.var("X", self.xyz[0])
            .var("Y", self.xyz[1])
            .var("Z", self.xyz[2])
            .var("Xw", self.white[0])
            .var("Yw", self.white[1])
            .var("Zw", self.white[2])
            .var("fx", maybe(self.f[0]))
            .var("fy", maybe(self.f[1]))
            .var("fz", maybe(self.f[2]))
            .var("L*", maybe(self.lab[0]))
            .var("a*", maybe(self.lab[1]))
            .var("b*", maybe(self.lab[2]))
    }

    fn scene(&self, _items: &[[f64; 3]]) -> Scene {
        let [l, a, b] = self.lab;
        let (white, formula) = (self.white, self.formula);
        let image = super::cube_image(white, |xyz| xyz_to_lab(xyz, white, formula));
        super::opponent_plane(["a*", "b*"], l, a.zip(b).map(|(a, b)| [a, b]), &image)
    }
}

/// The conversion without the steps (for inputs [`XyzInput::validated`] accepts).
pub fn xyz_to_lab(xyz: [f64; 3], white: [f64; 3], formula: Formula) -> [f64; 3] {
    let f = |k: usize| match formula {
        Formula::Lecture => (xyz[k] / white[k]).cbrt(),
        Formula::Cie1976 => cie_f(xyz[k] / white[k]),
    };
    let (fx, fy, fz) = (f(0), f(1), f(2));
    [
        lightness(xyz[1] / white[1], formula),
        500.0 * (fx - fy),
        200.0 * (fy - fz),
    ]
}

/// Records the conversion line by line.
pub fn run(xyz: [f64; 3], white: [f64; 3], formula: Formula) -> TraceStepper<LabState> {
    let mut st = LabState {
        xyz,
        white,
        formula,
        f: [None; 3],
        lab: [None; 3],
        returned: false,
    };
    let mut rec = Recorder::new(
        format!(
            "Convert XYZ {} seen under the white {} to L*a*b* ({} formula).",
            triple(xyz),
            triple(white),
            formula.name()
        ),
        &st,
    );
    let names = [("fx", "X"), ("fy", "Y"), ("fz", "Z")];
    for (k, (f_name, name)) in names.iter().enumerate() {
        let t = xyz[k] / white[k];
        let (value, how) = match formula {
            Formula::Lecture => (t.cbrt(), "the cube root".to_owned()),
            Formula::Cie1976 if t > CIE_EPSILON => {
                (cie_f(t), "above (6/29)^3: the cube root".to_owned())
            }
            Formula::Cie1976 => (
                cie_f(t),
                "at most (6/29)^3 = 0.0089: the straight toe t / (3 (6/29)^2) + 4/29".to_owned(),
            ),
        };
        st.f[k] = Some(value);
        rec.line(
            [Line::Fx, Line::Fy, Line::Fz][k],
            format!(
                "{name} / {name}w = {}, {how}: {f_name} = {}.",
                num(t),
                num(value)
            ),
            &st,
        );
    }
    let t = xyz[1] / white[1];
    let l = lightness(t, formula);
    st.lab[0] = Some(l);
    let note = match formula {
        Formula::Lecture if 100.0 * t < 1.0 => {
            " (100 Y / Yw is below 1, where the script's form is no longer meant to be used)"
        }
        _ => "",
    };
    rec.line(Line::Lightness, format!("L* = {}{note}.", num(l)), &st);
    let [fx, fy, fz] = st.f.map(|f| f.unwrap_or(0.0));
    let a = 500.0 * (fx - fy);
    st.lab[1] = Some(a);
    rec.line(
        Line::A,
        format!(
            "a* = 500 ({} - {}) = {}: {}.",
            num(fx),
            num(fy),
            num(a),
            if a >= 0.0 {
                "toward red"
            } else {
                "toward green"
            }
        ),
        &st,
    );
    let b = 200.0 * (fy - fz);
    st.lab[2] = Some(b);
    rec.line(
        Line::B,
        format!(
            "b* = 200 ({} - {}) = {}: {}.",
            num(fy),
            num(fz),
            num(b),
            if b >= 0.0 {
                "toward yellow"
            } else {
                "toward blue"
            }
        ),
        &st,
    );
    st.returned = true;
    let lab = [l, a, b];
    rec.write(
        Line::Return,
        Milestone::Phase,
        format!("L*a*b* = {}.", triple(lab)),
        &st,
        vec![lab],
    );
    rec.finish()
}

impl AlgorithmSpec for XyzToLab {
    type Input = XyzInput;
    type Stepper = TraceStepper<LabState>;

    const META: Meta = Meta {
        id: "color.xyz_to_lab",
        title: "XYZ to L*a*b*",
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
        json!({ "lab": items.first() })
    }
}
