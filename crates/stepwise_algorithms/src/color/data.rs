//! The colorimetric data of chapter 2 and the arithmetic on it: the CIE 1931 colour matching
//! functions, V(λ) and V'(λ), the spectra of the illuminants A, B, C and D65, the white points
//! (the script's and the standard ones side by side), spectra integrated to XYZ and xy, and
//! Planck's law with its locus.
//!
//! The tables are the CSV files in `assets/colour/` at the top of the repository, written from the
//! colour-science 0.4.6 package (BSD-3-Clause, see `assets/colour/README.md` and
//! `assets/colour/LICENSE-colour-science`) by `assets/colour/extract.py`. They are embedded with
//! `include_str!` and parsed once, on first use. The files stay outside the crate so that the one
//! copy sits beside its licence and its extraction script and other crates (the app, the renderer)
//! can embed the same files; the crate is never packaged on its own (`publish = false`), so nothing
//! is lost by reaching outside it.
//!
//! ```
//! use stepwise_algorithms::color::data;
//!
//! let d65 = data::chromaticity(data::tristimulus(|nm| data::illuminant_d65().at(nm)))
//!     .expect("a bright spectrum");
//! assert!((d65[0] - 0.31271).abs() < 1e-4 && (d65[1] - 0.32902).abs() < 1e-4);
//! ```

use std::sync::LazyLock;

const CMF_CSV: &str = include_str!("../../../../assets/colour/cie1931_2deg_cmf.csv");
const SCOTOPIC_CSV: &str = include_str!("../../../../assets/colour/cie1951_scotopic_v.csv");
const A_CSV: &str = include_str!("../../../../assets/colour/illuminant_a.csv");
const B_CSV: &str = include_str!("../../../../assets/colour/illuminant_b.csv");
const C_CSV: &str = include_str!("../../../../assets/colour/illuminant_c.csv");
const D65_CSV: &str = include_str!("../../../../assets/colour/illuminant_d65.csv");
const WHITE_CSV: &str = include_str!("../../../../assets/colour/white_points.csv");

/// First wavelength of the colour matching functions, nm.
pub const CMF_FIRST_NM: u32 = 360;
/// Last wavelength of the colour matching functions, nm.
pub const CMF_LAST_NM: u32 = 830;

/// Maximum luminous efficacy of photopic vision, lm/W (the constant of Eq. 2.1).
pub const K_M: f64 = 683.0;
/// Maximum luminous efficacy of scotopic vision, lm/W (CIE 1951).
pub const K_M_SCOTOPIC: f64 = 1700.0;

/// Planck's constant, J s (exact in the SI since 2019).
const PLANCK_H: f64 = 6.626_070_15e-34;
/// Speed of light in vacuum, m/s (exact).
const LIGHT_C: f64 = 299_792_458.0;

/// First radiation constant c1 = 2 π h c², W m² (the script prints 3.74e-12 W cm², the same value
/// in other units).
pub const C1: f64 = 2.0 * std::f64::consts::PI * PLANCK_H * LIGHT_C * LIGHT_C;

/// Second radiation constant c2 = h c / k as CIE 015 prescribes it for Planckian radiators (the
/// ITS-90 value), m K. The SI value is 1.438776877e-2; the difference moves a temperature by 8 ppm.
pub const C2: f64 = 1.4388e-2;

/// A spectrum tabulated at evenly spaced wavelengths, read between the samples by linear
/// interpolation (which CIE 015 recommends for the illuminant tables).
#[derive(Debug, Clone, PartialEq)]
pub struct Sampled {
    /// Wavelength of the first sample, nm.
    pub first_nm: f64,
    /// Distance between samples, nm.
    pub step_nm: f64,
    /// The samples.
    pub values: Vec<f64>,
}

impl Sampled {
    /// Wavelength of the last sample, nm.
    pub fn last_nm(&self) -> f64 {
        self.first_nm + self.step_nm * (self.values.len().saturating_sub(1)) as f64
    }

    /// The value at `nm`, linearly interpolated; `None` outside the table or for a non-finite `nm`.
    pub fn at(&self, nm: f64) -> Option<f64> {
        if !nm.is_finite() || nm < self.first_nm || nm > self.last_nm() {
            return None;
        }
        let position = (nm - self.first_nm) / self.step_nm;
        let index = position.floor() as usize;
        let below = *self.values.get(index)?;
        let Some(above) = self.values.get(index + 1) else {
            return Some(below);
        };
        Some(below + (above - below) * (position - index as f64))
    }

    /// The samples as `(nm, value)` pairs.
    pub fn samples(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.values
            .iter()
            .enumerate()
            .map(|(i, v)| (self.first_nm + self.step_nm * i as f64, *v))
    }
}

/// One row of the colour matching functions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CmfRow {
    /// Wavelength, nm.
    pub nm: f64,
    /// x̄(λ).
    pub x: f64,
    /// ȳ(λ), which is also V(λ).
    pub y: f64,
    /// z̄(λ).
    pub z: f64,
}

/// Parses a CSV file of numbers with one header line into rows of `N` columns.
fn parse_rows<const N: usize>(text: &str) -> Result<Vec<[f64; N]>, String> {
    text.lines()
        .skip(1)
        .filter(|line| !line.trim().is_empty())
        .enumerate()
        .map(|(index, line)| {
            let mut row = [0.0; N];
            let mut cells = line.split(',');
            for cell in &mut row {
                let text = cells
                    .next()
                    .ok_or_else(|| format!("row {}: too few columns", index + 1))?;
                *cell = text
                    .trim()
                    .parse()
                    .map_err(|_| format!("row {}: `{text}` is not a number", index + 1))?;
            }
            if cells.next().is_some() {
                return Err(format!("row {}: too many columns", index + 1));
            }
            Ok(row)
        })
        .collect()
}

/// A two-column table (nm, value) with evenly spaced wavelengths.
fn parse_sampled(text: &str) -> Result<Sampled, String> {
    let rows = parse_rows::<2>(text)?;
    let (Some(first), Some(second)) = (rows.first(), rows.get(1)) else {
        return Err("fewer than two rows".to_owned());
    };
    let step_nm = second[0] - first[0];
    if let Some(row) = rows
        .iter()
        .enumerate()
        .find(|(i, row)| (row[0] - (first[0] + step_nm * *i as f64)).abs() > 1e-9)
    {
        return Err(format!("wavelength {} breaks the even spacing", row.1[0]));
    }
    Ok(Sampled {
        first_nm: first[0],
        step_nm,
        values: rows.iter().map(|row| row[1]).collect(),
    })
}

/// Parses an embedded table. The files are part of the build and checked by this module's tests,
/// so a failure here is a broken checkout, never a user's input.
fn embedded<T>(name: &str, parsed: Result<T, String>) -> T {
    parsed.unwrap_or_else(|problem| panic!("embedded table {name} is malformed: {problem}"))
}

static CMF: LazyLock<Vec<CmfRow>> = LazyLock::new(|| {
    embedded("cie1931_2deg_cmf.csv", parse_rows::<4>(CMF_CSV))
        .into_iter()
        .map(|[nm, x, y, z]| CmfRow { nm, x, y, z })
        .collect()
});
static SCOTOPIC: LazyLock<Sampled> =
    LazyLock::new(|| embedded("cie1951_scotopic_v.csv", parse_sampled(SCOTOPIC_CSV)));
static ILLUMINANT_A: LazyLock<Sampled> =
    LazyLock::new(|| embedded("illuminant_a.csv", parse_sampled(A_CSV)));
static ILLUMINANT_B: LazyLock<Sampled> =
    LazyLock::new(|| embedded("illuminant_b.csv", parse_sampled(B_CSV)));
static ILLUMINANT_C: LazyLock<Sampled> =
    LazyLock::new(|| embedded("illuminant_c.csv", parse_sampled(C_CSV)));
static ILLUMINANT_D65: LazyLock<Sampled> =
    LazyLock::new(|| embedded("illuminant_d65.csv", parse_sampled(D65_CSV)));

/// The CIE 1931 2° colour matching functions, 360-830 nm in 1 nm steps (471 rows).
pub fn cmf_table() -> &'static [CmfRow] {
    &CMF
}

/// x̄, ȳ, z̄ at `nm`, linearly interpolated between the 1 nm rows; `None` outside 360-830 nm.
pub fn cmf(nm: f64) -> Option<[f64; 3]> {
    let table = cmf_table();
    if !nm.is_finite() || nm < f64::from(CMF_FIRST_NM) || nm > f64::from(CMF_LAST_NM) {
        return None;
    }
    let position = nm - f64::from(CMF_FIRST_NM);
    let index = position.floor() as usize;
    let below = table.get(index)?;
    let Some(above) = table.get(index + 1) else {
        return Some([below.x, below.y, below.z]);
    };
    let t = position - index as f64;
    Some([
        below.x + (above.x - below.x) * t,
        below.y + (above.y - below.y) * t,
        below.z + (above.z - below.z) * t,
    ])
}

/// The sums of x̄, ȳ, z̄ over the 1 nm table (the CIE publishes them as a check of the table).
pub fn cmf_column_sums() -> [f64; 3] {
    cmf_table().iter().fold([0.0; 3], |sum, row| {
        [sum[0] + row.x, sum[1] + row.y, sum[2] + row.z]
    })
}

/// The photopic luminous efficiency V(λ), which the CIE 1931 observer defines as ȳ(λ).
pub fn photopic_v(nm: f64) -> Option<f64> {
    cmf(nm).map(|[_, y, _]| y)
}

/// The CIE 1951 scotopic luminous efficiency V'(λ), 380-780 nm in 1 nm steps.
pub fn scotopic_v() -> &'static Sampled {
    &SCOTOPIC
}

/// CIE illuminant A as tabulated (300-780 nm, 5 nm).
pub fn illuminant_a() -> &'static Sampled {
    &ILLUMINANT_A
}

/// CIE illuminant B as tabulated (320-780 nm, 5 nm).
pub fn illuminant_b() -> &'static Sampled {
    &ILLUMINANT_B
}

/// CIE illuminant C as tabulated (300-780 nm, 5 nm).
pub fn illuminant_c() -> &'static Sampled {
    &ILLUMINANT_C
}

/// CIE illuminant D65 as tabulated (300-780 nm, 5 nm).
pub fn illuminant_d65() -> &'static Sampled {
    &ILLUMINANT_D65
}

/// CIE illuminant A from its definition: a Planckian radiator of 2848 K computed with the older
/// c2 = 1.435e-2 m K, normalised to 100 at 560 nm (equivalent to 2856 K with today's c2).
pub fn illuminant_a_formula(nm: f64) -> f64 {
    let c2_nm: f64 = 1.435e7; // c2 in nm K
    let t: f64 = 2848.0;
    100.0 * (560.0 / nm).powi(5) * (c2_nm / (t * 560.0)).exp_m1() / (c2_nm / (t * nm)).exp_m1()
}

/// Tristimulus values of a spectrum: X = Σ S(λ) x̄(λ) Δλ and likewise Y, Z, over the 1 nm rows of
/// the colour matching functions (Δλ = 1 nm) where `spectrum` has a value (Eq. 2.7 as a sum). The
/// result is not normalised; scale it yourself (for example so that Y = 100).
pub fn tristimulus(spectrum: impl Fn(f64) -> Option<f64>) -> [f64; 3] {
    cmf_table().iter().fold([0.0; 3], |sum, row| {
        spectrum(row.nm).map_or(sum, |s| {
            [sum[0] + s * row.x, sum[1] + s * row.y, sum[2] + s * row.z]
        })
    })
}

/// Chromaticity x = X / (X + Y + Z), y = Y / (X + Y + Z) (Eq. 2.8); `None` for X + Y + Z = 0 or
/// non-finite values.
pub fn chromaticity(xyz: [f64; 3]) -> Option<[f64; 2]> {
    let sum = xyz[0] + xyz[1] + xyz[2];
    (sum.is_finite() && sum != 0.0).then(|| [xyz[0] / sum, xyz[1] / sum])
}

/// Tristimulus values with luminance `luminance` at chromaticity `xy`: X = x Y / y,
/// Z = (1 - x - y) Y / y; `None` for y = 0.
pub fn xy_to_xyz(xy: [f64; 2], luminance: f64) -> Option<[f64; 3]> {
    let [x, y] = xy;
    (y != 0.0).then(|| [x * luminance / y, luminance, (1.0 - x - y) * luminance / y])
}

/// Luminous flux of a spectral power distribution given in W/nm: F = 683 lm/W Σ P(λ) V(λ) Δλ
/// (Eq. 2.1 as a sum over 1 nm steps, 360-830 nm), in lumen.
pub fn luminous_flux(power_w_per_nm: impl Fn(f64) -> Option<f64>) -> f64 {
    K_M * tristimulus(power_w_per_nm)[1]
}

/// Scotopic luminous flux: 1700 lm/W Σ P(λ) V'(λ) Δλ over 380-780 nm in 1 nm steps, in lumen.
pub fn scotopic_flux(power_w_per_nm: impl Fn(f64) -> Option<f64>) -> f64 {
    K_M_SCOTOPIC
        * scotopic_v()
            .samples()
            .filter_map(|(nm, v)| power_w_per_nm(nm).map(|p| p * v))
            .sum::<f64>()
}

/// Planck's law (Eq. 2.5): spectral radiant exitance of a black body at `kelvin`, in W m⁻² nm⁻¹,
/// M = c1 / (λ⁵ (exp(c2 / (λ T)) - 1)).
pub fn planck(nm: f64, kelvin: f64) -> f64 {
    let lambda = nm * 1e-9;
    C1 / (lambda.powi(5) * (C2 / (lambda * kelvin)).exp_m1()) * 1e-9
}

/// The chromaticity of a black body at `kelvin` (a point of the Planckian locus); NaN for a
/// temperature whose visible radiation underflows to nothing (at or below about 100 K, or not
/// positive).
pub fn planck_xy(kelvin: f64) -> [f64; 2] {
    chromaticity(tristimulus(|nm| Some(planck(nm, kelvin)))).unwrap_or([f64::NAN; 2])
}

/// The temperatures of the Planckian locus drawn in the chart, K (1000-25000, with 2856 K for
/// illuminant A).
pub const PLANCKIAN_TEMPERATURES: [f64; 21] = [
    1000.0, 1500.0, 2000.0, 2500.0, 2856.0, 3000.0, 3500.0, 4000.0, 4500.0, 5000.0, 5500.0, 6000.0,
    6500.0, 7000.0, 8000.0, 9000.0, 10000.0, 12000.0, 15000.0, 20000.0, 25000.0,
];

/// The Planckian locus at `temperatures`: `[T, x, y]` per temperature.
pub fn planckian_locus(temperatures: &[f64]) -> Vec<[f64; 3]> {
    temperatures
        .iter()
        .map(|t| {
            let [x, y] = planck_xy(*t);
            [*t, x, y]
        })
        .collect()
}

/// A white point of the script (2.4.2) with the standard chromaticity beside it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WhitePoint {
    /// The illuminant's name: `A`, `B`, `C`, `D65`.
    pub name: &'static str,
    /// What the script says it stands for.
    pub meaning: &'static str,
    /// The chromaticity the script prints (three decimals).
    pub script: [f64; 2],
    /// The standard chromaticity for the CIE 1931 2° observer, as colour-science 0.4.6 lists it
    /// (citing CIE 015:2004), from `assets/colour/white_points.csv`.
    pub standard: [f64; 2],
}

static WHITE_POINTS: LazyLock<Vec<(String, [f64; 2])>> = LazyLock::new(|| {
    WHITE_CSV
        .lines()
        .skip(1)
        .filter_map(|line| {
            let mut cells = line.split(',');
            let name = cells.next()?.trim().to_owned();
            let x = cells.next()?.trim().parse().ok()?;
            let y = cells.next()?.trim().parse().ok()?;
            Some((name, [x, y]))
        })
        .collect()
});

/// The standard chromaticity of a CIE illuminant by name (`A`, `B`, `C`, `D50`, `D55`, `D65`,
/// `D75`, `E`), from colour-science's table.
pub fn standard_white(name: &str) -> Option<[f64; 2]> {
    WHITE_POINTS
        .iter()
        .find(|(n, _)| n == name)
        .map(|(_, xy)| *xy)
}

/// The script's four white points (A, B, C, D65) with their standard values. The script's D65 is
/// C's value (see `docs/errata.md`).
pub fn white_points() -> [WhitePoint; 4] {
    let standard = |name| standard_white(name).unwrap_or([f64::NAN; 2]);
    [
        WhitePoint {
            name: "A",
            meaning: "light bulb (incandescent, 2856 K)",
            script: [0.448, 0.408],
            standard: standard("A"),
        },
        WhitePoint {
            name: "B",
            meaning: "sunlight in the afternoon",
            script: [0.349, 0.352],
            standard: standard("B"),
        },
        WhitePoint {
            name: "C",
            meaning: "daylight from an overcast sky",
            script: [0.310, 0.316],
            standard: standard("C"),
        },
        WhitePoint {
            name: "D65",
            meaning: "daylight (the script: the sun)",
            script: [0.310, 0.316],
            standard: standard("D65"),
        },
    ]
}

/// The tabulated spectrum of a white point's illuminant (`A`, `B`, `C`, `D65`).
pub fn illuminant(name: &str) -> Option<&'static Sampled> {
    match name {
        "A" => Some(illuminant_a()),
        "B" => Some(illuminant_b()),
        "C" => Some(illuminant_c()),
        "D65" => Some(illuminant_d65()),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    #![allow(
        clippy::float_cmp,
        reason = "wavelengths in the tables are whole numbers"
    )]

    use super::*;

    #[test]
    fn embedded_tables_parse_with_their_documented_ranges() {
        assert_eq!(cmf_table().len(), 471);
        assert_eq!(cmf_table()[0].nm, 360.0);
        assert_eq!(cmf_table()[470].nm, 830.0);
        assert_eq!(
            (scotopic_v().first_nm, scotopic_v().last_nm()),
            (380.0, 780.0)
        );
        for name in ["A", "B", "C", "D65"] {
            let spectrum = illuminant(name).expect("a known illuminant");
            assert_eq!(spectrum.step_nm, 5.0, "{name}");
            assert_eq!(spectrum.last_nm(), 780.0, "{name}");
            assert!(standard_white(name).is_some(), "{name}");
        }
    }

    #[test]
    fn the_parser_names_the_bad_row() {
        assert_eq!(
            parse_rows::<2>("nm,v\n1,2\n3,x\n"),
            Err("row 2: `x` is not a number".to_owned())
        );
        assert!(parse_sampled("nm,v\n1,2\n2,3\n4,5\n").is_err());
    }

    #[test]
    fn interpolation_is_linear_between_samples() {
        let s = Sampled {
            first_nm: 400.0,
            step_nm: 5.0,
            values: vec![1.0, 3.0, 2.0],
        };
        assert_eq!(s.at(400.0), Some(1.0));
        assert_eq!(s.at(402.5), Some(2.0));
        assert_eq!(s.at(410.0), Some(2.0));
        assert_eq!(s.at(410.5), None);
        assert_eq!(s.at(f64::NAN), None);
        assert_eq!(cmf(830.0).map(|c| c[0]), Some(cmf_table()[470].x));
        assert_eq!(cmf(359.0), None);
    }

    #[test]
    fn the_radiation_constants_match_the_si() {
        assert!((C1 - 3.741_771_852e-16).abs() < 1e-24);
        // The script's c1 is the same in W cm^2.
        assert!((C1 * 1e4 - 3.74e-12).abs() < 0.01e-12);
    }

    #[test]
    fn the_formula_of_illuminant_a_reproduces_its_table() {
        for (nm, value) in illuminant_a().samples() {
            let formula = illuminant_a_formula(nm);
            assert!(
                (formula - value).abs() < 1e-5 * value.max(1.0),
                "{nm} nm: {formula} vs {value}"
            );
        }
    }
}
