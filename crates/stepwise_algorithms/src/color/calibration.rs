//! Monitor calibration (script 2.4.4): from the chromaticities of a monitor's three phosphors and
//! its white point, the matrix that takes RGB to XYZ (Eq. 2.10) and its inverse. The white is
//! given luminance Y = 1 and is what R = G = B = 1 shows, which fixes the unknown brightness C of
//! each primary: the columns of the chromaticity matrix, scaled by `C_R`, `C_G`, `C_B`, must add up to
//! the white.
//!
//! ```
//! use stepwise_algorithms::color::calibration::{calibrate, presets};
//!
//! let srgb = presets::srgb();
//! let result = calibrate(&srgb).expect("valid primaries");
//! // The middle row is the luminance of each primary: Rec. 709's 0.2126, 0.7152, 0.0722.
//! let y = result.rgb_to_xyz[1];
//! assert!((y[0] - 0.2126).abs() < 1e-4 && (y[1] - 0.7152).abs() < 1e-4 && (y[2] - 0.0722).abs() < 1e-4);
//! ```

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::Edit;
use stepwise_core::edit::Editor;
use stepwise_core::{
    AlgorithmSpec, DVec2, InputError, Listing, Meta, Milestone, Role, Scene, StepInfo, Table,
};

use super::{CHROMATICITY, chart_field, num, triple};
use super::{chart_frame, chart_point, check_xy, draw_locus, draw_triangle, maybe};
use crate::trace::{Recorder, Snapshot, TraceStepper};

/// The registry entry.
pub struct Calibration;

/// A 3 x 3 matrix, rows first.
pub type Matrix3 = [[f64; 3]; 3];

/// The chromaticities of the three phosphors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Primaries {
    /// Red's (x, y).
    pub r: [f64; 2],
    /// Green's (x, y).
    pub g: [f64; 2],
    /// Blue's (x, y).
    pub b: [f64; 2],
}

impl Primaries {
    /// Red, green and blue in order.
    pub fn all(&self) -> [[f64; 2]; 3] {
        [self.r, self.g, self.b]
    }
}

/// Input: the phosphors' chromaticities and the white point's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CalibrationInput {
    /// The phosphors.
    pub primaries: Primaries,
    /// The white point's (x, y); its luminance is taken as Y = 1.
    pub white: [f64; 2],
}

impl Edit for CalibrationInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        let primaries = &mut self.primaries;
        for (name, key, label, xy) in [
            ("primaries.r", "r", "R", &mut primaries.r),
            ("primaries.g", "g", "G", &mut primaries.g),
            ("primaries.b", "b", "B", &mut primaries.b),
            ("white", "w", "white", &mut self.white),
        ] {
            e.reals(&chart_field(name, label).key(key), xy, &CHROMATICITY);
        }
    }
}

/// Monitors from the script and the standards.
pub mod presets {
    use super::{CalibrationInput, Primaries};
    use crate::color::data::standard_white;

    fn with(primaries: [[f64; 2]; 3], white: &str) -> CalibrationInput {
        CalibrationInput {
            primaries: Primaries {
                r: primaries[0],
                g: primaries[1],
                b: primaries[2],
            },
            white: standard_white(white).unwrap_or([1.0 / 3.0; 2]),
        }
    }

    /// sRGB's primaries (IEC 61966-2-1) with D65.
    pub fn srgb() -> CalibrationInput {
        with([[0.64, 0.33], [0.30, 0.60], [0.15, 0.06]], "D65")
    }

    /// The NTSC phosphors of the script's table in 2.5.4 with illuminant C, NTSC's white.
    pub fn ntsc() -> CalibrationInput {
        with([[0.67, 0.33], [0.21, 0.71], [0.14, 0.08]], "C")
    }

    /// The script's short-persistence phosphors (2.4.3) with D65.
    pub fn short_persistence() -> CalibrationInput {
        with([[0.61, 0.35], [0.29, 0.59], [0.15, 0.063]], "D65")
    }

    /// The script's long-persistence phosphors (2.4.3) with D65.
    pub fn long_persistence() -> CalibrationInput {
        with([[0.62, 0.33], [0.21, 0.685], [0.15, 0.063]], "D65")
    }

    /// Every preset with its name.
    pub fn all() -> [(&'static str, CalibrationInput); 4] {
        [
            ("srgb", srgb()),
            ("ntsc", ntsc()),
            ("short-persistence", short_persistence()),
            ("long-persistence", long_persistence()),
        ]
    }
}

/// The result of a calibration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Calibrated {
    /// The brightness of each primary, `C_R`, `C_G`, `C_B`.
    pub c: [f64; 3],
    /// RGB to XYZ (Eq. 2.10).
    pub rgb_to_xyz: Matrix3,
    /// XYZ to RGB, the inverse.
    pub xyz_to_rgb: Matrix3,
}

/// The determinant.
pub fn det3(m: &Matrix3) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// The inverse (the adjugate over the determinant); `None` for a singular matrix.
pub fn inverse3(m: &Matrix3) -> Option<Matrix3> {
    let det = det3(m);
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let cofactor = |r: usize, c: usize| {
        let (r1, r2) = ((r + 1) % 3, (r + 2) % 3);
        let (c1, c2) = ((c + 1) % 3, (c + 2) % 3);
        m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1]
    };
    let mut inverse = [[0.0; 3]; 3];
    for (r, row) in inverse.iter_mut().enumerate() {
        for (c, cell) in row.iter_mut().enumerate() {
            // The adjugate is the transposed cofactor matrix.
            *cell = cofactor(c, r) / det;
        }
    }
    Some(inverse)
}

/// The matrix times a vector.
pub fn apply(m: &Matrix3, v: [f64; 3]) -> [f64; 3] {
    m.map(|row| row[0] * v[0] + row[1] * v[1] + row[2] * v[2])
}

/// The chromaticity matrix: columns (x, y, 1 - x - y) of red, green, blue.
fn chromaticity_matrix(primaries: [[f64; 2]; 3]) -> Matrix3 {
    let column = |k: usize| {
        let [x, y] = primaries[k];
        [x, y, 1.0 - x - y]
    };
    let (r, g, b) = (column(0), column(1), column(2));
    [[r[0], g[0], b[0]], [r[1], g[1], b[1]], [r[2], g[2], b[2]]]
}

/// Validates the input and computes the calibration.
pub fn calibrate(input: &CalibrationInput) -> Result<Calibrated, InputError> {
    let primaries = input.primaries.all();
    for (name, xy) in ["r", "g", "b"].iter().zip(primaries) {
        check_xy(&format!("primaries.{name}"), xy)?;
    }
    check_xy("white", input.white)?;
    if input.white[1] <= 0.0 {
        return Err(InputError::field(
            "white[1]",
            "is 0; a white point needs y > 0 to have luminance",
        ));
    }
    let p = chromaticity_matrix(primaries);
    let [a, b, c] = primaries.map(|[x, y]| DVec2::new(x, y));
    // Twice the triangle's area; tiny means the primaries are (nearly) on one line.
    let area = (b - a).perp_dot(c - a).abs();
    if area < 1e-6 {
        return Err(InputError::field(
            "primaries",
            "the three primaries lie on one line, so they mix no white",
        ));
    }
    let white = white_xyz(input.white);
    let c = cramer(&p, white);
    if let Some(k) = c.iter().position(|value| *value <= 1e-9) {
        return Err(InputError::field(
            "white",
            format!(
                "({}, {}) lies outside the triangle of the primaries (C_{} = {}): no mix of them \
                 with positive amounts shows this white",
                num(input.white[0]),
                num(input.white[1]),
                ["R", "G", "B"][k],
                num(c[k])
            ),
        ));
    }
    let rgb_to_xyz = p.map(|row| [row[0] * c[0], row[1] * c[1], row[2] * c[2]]);
    let xyz_to_rgb = inverse3(&rgb_to_xyz)
        .ok_or_else(|| InputError::field("primaries", "the calibration matrix is singular"))?;
    Ok(Calibrated {
        c,
        rgb_to_xyz,
        xyz_to_rgb,
    })
}

/// Solves `p c = w` by Cramer's rule: `c_k = det(p with column k replaced by w) / det p`.
fn cramer(p: &Matrix3, w: [f64; 3]) -> [f64; 3] {
    let det = det3(p);
    [0, 1, 2].map(|k| {
        let mut replaced = *p;
        for (row, value) in replaced.iter_mut().zip(w) {
            row[k] = value;
        }
        det3(&replaced) / det
    })
}

/// The white's XYZ with Y = 1.
fn white_xyz([x, y]: [f64; 2]) -> [f64; 3] {
    [x / y, 1.0, (1.0 - x - y) / y]
}

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The white point's XYZ.
        White => "Xw = xw / yw;  Yw = 1;  Zw = (1 - xw - yw) / yw     -- the white with luminance 1",
        /// The phosphors' chromaticity matrix.
        Primaries => "P = [xR xG xB; yR yG yB; zR zG zB],  z = 1 - x - y  -- the phosphors' chromaticities",
        /// Its determinant.
        Det => "det = det P                                         -- not 0: the primaries span a triangle",
        /// Red's brightness by Cramer's rule.
        Cr => "CR = det(P with column R replaced by W) / det       -- Cramer's rule for P C = W",
        /// Green's brightness.
        Cg => "CG = det(P with column G replaced by W) / det",
        /// Blue's brightness.
        Cb => "CB = det(P with column B replaced by W) / det",
        /// The RGB to XYZ matrix.
        RgbToXyz => "M = P * diag(CR, CG, CB)                            -- RGB to XYZ (2.10)",
        /// Its inverse.
        XyzToRgb => "M^-1 = adj(M) / det M                               -- XYZ to RGB",
        /// Check that white maps to white.
        Check => "check: M (1, 1, 1) = (Xw, Yw, Zw)",
    }
}

/// What the calibration writes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CalibrationItem {
    /// RGB to XYZ.
    RgbToXyz(Matrix3),
    /// XYZ to RGB.
    XyzToRgb(Matrix3),
}

/// The values known after a line.
#[derive(Debug, Clone, PartialEq)]
pub struct CalibrationState {
    /// The input.
    pub input: CalibrationInput,
    /// The white's XYZ.
    pub white: Option<[f64; 3]>,
    /// The chromaticity matrix.
    pub p: Option<Matrix3>,
    /// Its determinant.
    pub det: Option<f64>,
    /// `C_R`, `C_G`, `C_B` as far as computed.
    pub c: [Option<f64>; 3],
    /// RGB to XYZ.
    pub m: Option<Matrix3>,
    /// XYZ to RGB.
    pub inverse: Option<Matrix3>,
    /// M (1, 1, 1), once checked.
    pub check: Option<[f64; 3]>,
}

fn matrix_table(title: &str, m: &Matrix3, rows: [&str; 3]) -> Table {
    Table {
        title: title.to_owned(),
        columns: vec!["", "R", "G", "B"],
        rows: m
            .iter()
            .zip(rows)
            .map(|(row, name)| {
                std::iter::once(name.to_owned())
                    .chain(row.iter().map(|v| format!("{v:.6}")))
                    .collect()
            })
            .collect(),
        highlight: None,
    }
}

impl Snapshot for CalibrationState {
    type Item = CalibrationItem;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let w = self.white.map_or([None; 3], |w| w.map(Some));
        info.var("Xw", maybe(w[0]))
            .var("Yw", maybe(w[1]))
            .var("Zw", maybe(w[2]))
            .var("det", maybe(self.det))
            .var("CR", maybe(self.c[0]))
            .var("CG", maybe(self.c[1]))
            .var("CB", maybe(self.c[2]))
    }

    fn tables(&self) -> Vec<Table> {
        let mut tables = Vec::new();
        if let Some(p) = &self.p {
            tables.push(matrix_table("P (chromaticities)", p, ["x", "y", "z"]));
        }
        if let Some(m) = &self.m {
            tables.push(matrix_table("M: RGB to XYZ", m, ["X", "Y", "Z"]));
        }
        if let Some(inverse) = &self.inverse {
            let mut table = matrix_table("M^-1: XYZ to RGB", inverse, ["R", "G", "B"]);
            table.columns = vec!["", "X", "Y", "Z"];
            tables.push(table);
        }
        tables
    }

    fn scene(&self, _items: &[CalibrationItem]) -> Scene {
        let mut scene = chart_frame();
        draw_locus(&mut scene);
        let primaries = self.input.primaries.all();
        draw_triangle(&mut scene, primaries, Role::Set, false);
        for (k, (xy, name)) in primaries.iter().zip(["R", "G", "B"]).enumerate() {
            let label = self.c[k].map_or_else(
                || name.to_owned(),
                |c| format!("{name}  C{name} = {}", num(c)),
            );
            scene.point(chart_point(*xy), label, Role::Set);
        }
        let role = if self.check.is_some() {
            Role::Chosen
        } else {
            Role::Current
        };
        scene.point(chart_point(self.input.white), "white", role);
        scene
    }
}

/// Records the calibration line by line (for an input [`calibrate`] accepts).
pub fn run(input: &CalibrationInput) -> Result<TraceStepper<CalibrationState>, InputError> {
    let result = calibrate(input)?;
    let mut st = CalibrationState {
        input: input.clone(),
        white: None,
        p: None,
        det: None,
        c: [None; 3],
        m: None,
        inverse: None,
        check: None,
    };
    let mut rec = Recorder::new(
        "Calibrate a monitor from its phosphors' chromaticities and its white point.",
        &st,
    );
    let white = white_xyz(input.white);
    st.white = Some(white);
    rec.line(
        Line::White,
        format!(
            "The white with luminance 1: (Xw, Yw, Zw) = {}.",
            triple(white)
        ),
        &st,
    );
    let p = chromaticity_matrix(input.primaries.all());
    st.p = Some(p);
    rec.line(
        Line::Primaries,
        "The columns of P are the phosphors' (x, y, z); only their brightness is unknown.",
        &st,
    );
    let det = det3(&p);
    st.det = Some(det);
    rec.line(
        Line::Det,
        format!("det P = {}: the primaries span a triangle.", num(det)),
        &st,
    );
    for (k, c) in result.c.iter().enumerate() {
        st.c[k] = Some(*c);
        let name = ["CR", "CG", "CB"][k];
        rec.line(
            [Line::Cr, Line::Cg, Line::Cb][k],
            format!(
                "{name} = {}: how bright the {} phosphor must glow for the white.",
                num(*c),
                ["red", "green", "blue"][k]
            ),
            &st,
        );
    }
    st.m = Some(result.rgb_to_xyz);
    rec.write(
        Line::RgbToXyz,
        Milestone::Write,
        format!(
            "M = P diag(CR, CG, CB); its middle row {} is the luminance of each primary.",
            triple(result.rgb_to_xyz[1])
        ),
        &st,
        vec![CalibrationItem::RgbToXyz(result.rgb_to_xyz)],
    );
    st.inverse = Some(result.xyz_to_rgb);
    rec.write(
        Line::XyzToRgb,
        Milestone::Write,
        format!(
            "M^-1 takes XYZ to the monitor's RGB (det M = {}).",
            num(det3(&result.rgb_to_xyz))
        ),
        &st,
        vec![CalibrationItem::XyzToRgb(result.xyz_to_rgb)],
    );
    let check = apply(&result.rgb_to_xyz, [1.0; 3]);
    st.check = Some(check);
    rec.write(
        Line::Check,
        Milestone::Phase,
        format!(
            "R = G = B = 1 gives {}, the white point: the monitor is calibrated.",
            triple(check)
        ),
        &st,
        Vec::new(),
    );
    Ok(rec.finish())
}

impl AlgorithmSpec for Calibration {
    type Input = CalibrationInput;
    type Stepper = TraceStepper<CalibrationState>;

    const META: Meta = Meta {
        id: "color.calibration",
        title: "Monitor calibration",
        section: "2.4.4",
        chapter: crate::chapters::COLOUR,
    };

    fn presets() -> Vec<(&'static str, CalibrationInput)> {
        presets::all().into()
    }

    fn example_input() -> CalibrationInput {
        presets::srgb()
    }

    fn listing(_input: &CalibrationInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &CalibrationInput) -> Result<Self::Stepper, InputError> {
        run(input)
    }

    fn output(_input: &CalibrationInput, items: &[CalibrationItem]) -> Value {
        let forward = items.iter().find_map(|item| match item {
            CalibrationItem::RgbToXyz(m) => Some(*m),
            CalibrationItem::XyzToRgb(_) => None,
        });
        let backward = items.iter().find_map(|item| match item {
            CalibrationItem::XyzToRgb(m) => Some(*m),
            CalibrationItem::RgbToXyz(_) => None,
        });
        json!({ "rgb_to_xyz": forward, "xyz_to_rgb": backward })
    }
}
