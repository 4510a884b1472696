//! The colour chapter against its peers: Python's `colorsys` for HSV, colour-science 0.4.6 for
//! L*a*b*, L*u*v*, the calibration matrix, Planck's locus and dominant wavelengths (fixtures in
//! `tests/fixtures/`, written by `color_fixtures.py`), and the CIE's published numbers for the
//! tables; the constructions (the chart's dominant wavelength, its colours pixel by pixel, the
//! hexcone's colours, spectra and XYZ space) against the data functions and direct sums.

#![allow(
    clippy::float_cmp,
    reason = "exact values are what some checks are about (h = -1, whole wavelengths)"
)]

use serde_json::{Value, json};
use stepwise_algorithms::color::calibration::{self, Calibration, calibrate};
use stepwise_algorithms::color::chart_colors::{ChartColors, GamutHandling, chart_color};
use stepwise_algorithms::color::cie_chart::CieChart;
use stepwise_algorithms::color::hexcone_colors::{HexconeColors, hexcone_hs};
use stepwise_algorithms::color::hsv_to_rgb::{HsvToRgb, hsv_to_rgb};
use stepwise_algorithms::color::rgb_to_cmy::RgbToCmy;
use stepwise_algorithms::color::rgb_to_hsv::{RgbToHsv, rgb_to_hsv};
use stepwise_algorithms::color::rgb_to_yiq::{RgbToYiq, rgb_to_yiq};
use stepwise_algorithms::color::spectrum::Spectrum;
use stepwise_algorithms::color::xyz_space::XyzSpace;
use stepwise_algorithms::color::xyz_to_lab::{XyzToLab, xyz_to_lab};
use stepwise_algorithms::color::xyz_to_luv::{XyzToLuv, xyz_to_luv};
use stepwise_algorithms::color::{
    CIE_EPSILON, D65_WHITE_XYZ, Formula, chromaticity, data, lightness, srgb_transfer, to_byte,
};
use stepwise_core::{Algorithm, AlgorithmSpec, InputError, Registered, Run};

const HSV_FIXTURE: &str = include_str!("fixtures/hsv_colorsys.json");
const COLOUR_FIXTURE: &str = include_str!("fixtures/colour_science.json");

fn fixture(text: &str) -> Value {
    serde_json::from_str(text).expect("a fixture is JSON")
}

fn vec3(value: &Value) -> [f64; 3] {
    let numbers: Vec<f64> = value
        .as_array()
        .expect("an array")
        .iter()
        .map(|v| v.as_f64().expect("a number"))
        .collect();
    [numbers[0], numbers[1], numbers[2]]
}

fn vec2(value: &Value) -> [f64; 2] {
    let numbers: Vec<f64> = value
        .as_array()
        .expect("an array")
        .iter()
        .map(|v| v.as_f64().expect("a number"))
        .collect();
    [numbers[0], numbers[1]]
}

fn matrix(value: &Value) -> [[f64; 3]; 3] {
    let rows = value.as_array().expect("rows");
    [vec3(&rows[0]), vec3(&rows[1]), vec3(&rows[2])]
}

fn close(a: f64, b: f64, tolerance: f64) -> bool {
    (a - b).abs() <= tolerance
}

/// Every colour algorithm with an input that exercises it.
fn algorithms() -> Vec<(Box<dyn Algorithm>, Value)> {
    vec![
        (
            Registered::<RgbToHsv>::boxed(),
            json!({"rgb": [0.2, 0.7, 0.4]}),
        ),
        (
            Registered::<HsvToRgb>::boxed(),
            json!({"hsv": [290.0, 0.5, 0.8]}),
        ),
        (
            Registered::<RgbToCmy>::boxed(),
            json!({"rgb": [0.2, 0.7, 0.4]}),
        ),
        (
            Registered::<RgbToYiq>::boxed(),
            json!({"rgb": [0.2, 0.7, 0.4]}),
        ),
        (
            Registered::<XyzToLab>::boxed(),
            json!({"xyz": [20.0, 30.0, 10.0], "white": D65_WHITE_XYZ, "formula": "cie1976"}),
        ),
        (
            Registered::<XyzToLuv>::boxed(),
            json!({"xyz": [20.0, 30.0, 10.0], "white": D65_WHITE_XYZ, "formula": "lecture"}),
        ),
        (
            Registered::<Calibration>::boxed(),
            serde_json::to_value(calibration::presets::ntsc()).expect("serialisable"),
        ),
        (Registered::<CieChart>::boxed(), json!({})),
        (
            Registered::<CieChart>::boxed(),
            json!({"point": [0.3, 0.5]}),
        ),
        (
            Registered::<CieChart>::boxed(),
            json!({"point": [0.35, 0.2], "white": "A"}),
        ),
        (
            Registered::<ChartColors>::boxed(),
            json!({"resolution": 2, "gamut": "desaturate"}),
        ),
        (
            Registered::<HexconeColors>::boxed(),
            json!({"resolution": 3, "value": 0.5}),
        ),
        (
            Registered::<Spectrum>::boxed(),
            json!({"source": "blackbody", "temperature": 3000.0}),
        ),
        (
            Registered::<Spectrum>::boxed(),
            json!({"source": "A", "vision": "scotopic"}),
        ),
        (
            Registered::<XyzSpace>::boxed(),
            json!({"point": [0.2, 0.3]}),
        ),
    ]
}

fn start(algorithm: &dyn Algorithm, input: &Value) -> Box<dyn Run> {
    algorithm.start(input).expect("a valid input")
}

fn final_output(algorithm: &dyn Algorithm, input: &Value) -> Value {
    let mut run = start(algorithm, input);
    run.seek(run.total_steps());
    run.output()
}

// ---------------------------------------------------------------------------------------------
// HSV

#[test]
fn rgb_to_hsv_agrees_with_colorsys() {
    let cases = fixture(HSV_FIXTURE);
    let cases = cases["cases"].as_array().expect("cases");
    assert!(cases.len() > 900);
    for case in cases {
        let rgb = vec3(&case["rgb"]);
        let [h_py, s_py, v_py] = vec3(&case["hsv"]);
        let [h, s, v] = rgb_to_hsv(rgb);
        assert!(close(v, v_py, 1e-15), "{rgb:?}: v {v} vs {v_py}");
        assert!(close(s, s_py, 1e-12), "{rgb:?}: s {s} vs {s_py}");
        if s_py == 0.0 {
            // colorsys says 0 for a grey's hue; the script says -1, undefined.
            assert_eq!(h, -1.0, "{rgb:?}");
        } else {
            // colorsys's hue is in [0, 1) turns; 360 and 0 are the same hue.
            let difference = (h - h_py).rem_euclid(360.0);
            assert!(
                !(1e-9..=360.0 - 1e-9).contains(&difference),
                "{rgb:?}: h {h} vs {h_py}"
            );
            assert!((0.0..=360.0).contains(&h), "{rgb:?}: h {h}");
        }
    }
}

#[test]
fn hsv_to_rgb_inverts_colorsys_and_round_trips() {
    let cases = fixture(HSV_FIXTURE);
    for case in cases["cases"].as_array().expect("cases") {
        let rgb = vec3(&case["rgb"]);
        let [h_py, s_py, v_py] = vec3(&case["hsv"]);
        let h = if s_py == 0.0 { -1.0 } else { h_py };
        let back = hsv_to_rgb([h, s_py, v_py]);
        let ours = hsv_to_rgb(rgb_to_hsv(rgb));
        for k in 0..3 {
            assert!(
                close(back[k], rgb[k], 1e-12),
                "{rgb:?} from colorsys's hsv: {back:?}"
            );
            assert!(
                close(ours[k], rgb[k], 1e-12),
                "{rgb:?} round trip: {ours:?}"
            );
        }
    }
}

#[test]
fn hsv_round_trips_from_hsv() {
    for h_step in 0..72 {
        for s_step in 1..=4 {
            for v_step in 1..=4 {
                let hsv = [
                    f64::from(h_step) * 5.0,
                    f64::from(s_step) / 4.0,
                    f64::from(v_step) / 4.0,
                ];
                let back = rgb_to_hsv(hsv_to_rgb(hsv));
                let difference = (back[0] - hsv[0]).rem_euclid(360.0);
                assert!(
                    !(1e-9..=360.0 - 1e-9).contains(&difference),
                    "{hsv:?} -> {back:?}"
                );
                assert!(close(back[1], hsv[1], 1e-12) && close(back[2], hsv[2], 1e-12));
            }
        }
    }
    // h = 360 is h = 0.
    assert_eq!(hsv_to_rgb([360.0, 1.0, 1.0]), [1.0, 0.0, 0.0]);
}

#[test]
fn the_hsv_steps_follow_the_scripts_lines() {
    let algorithm = Registered::<RgbToHsv>::boxed();
    let run = start(algorithm.as_ref(), &json!({"rgb": [1.0, 0.6, 0.2]}));
    let lines: Vec<u16> = run.events().iter().map(|e| e.line).collect();
    // v, temp, v == 0?, s, s == 0?, else, cr, cg, cb, three sector tests, degrees, h < 0?, return.
    assert_eq!(lines, [0, 1, 2, 4, 5, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]);
    let last = run.events().pop().expect("steps");
    assert_eq!(last.variables["h"], json!(30.0));
    let grey = start(algorithm.as_ref(), &json!({"rgb": [0.5, 0.5, 0.5]}));
    let lines: Vec<u16> = grey.events().iter().map(|e| e.line).collect();
    assert_eq!(lines, [0, 1, 2, 4, 5, 6, 16]);
    let black = start(algorithm.as_ref(), &json!({"rgb": [0.0, 0.0, 0.0]}));
    let lines: Vec<u16> = black.events().iter().map(|e| e.line).collect();
    assert_eq!(lines, [0, 1, 2, 3, 5, 6, 16]);
    assert_eq!(
        final_output(algorithm.as_ref(), &json!({"rgb": [0.0, 0.0, 0.0]})),
        json!({"hsv": [-1.0, 0.0, 0.0]})
    );
}

#[test]
fn ties_for_the_maximum_give_the_same_hue_either_way() {
    // The script tests r == v, g == v and b == v without else; where two tie both formulas agree.
    for (rgb, hue) in [
        ([1.0, 1.0, 0.0], 60.0),
        ([0.0, 0.8, 0.8], 180.0),
        ([0.6, 0.2, 0.6], 300.0),
        ([0.9, 0.9, 0.3], 60.0),
    ] {
        assert_eq!(rgb_to_hsv(rgb)[0], hue, "{rgb:?}");
    }
}

#[test]
fn hsv_to_rgb_visits_each_sector() {
    let algorithm = Registered::<HsvToRgb>::boxed();
    for sector in 0..6 {
        let h = f64::from(sector) * 60.0 + 20.0;
        let run = start(algorithm.as_ref(), &json!({"hsv": [h, 1.0, 1.0]}));
        let events = run.events();
        let chosen: Vec<&str> = events
            .iter()
            .filter(|e| (10..16).contains(&e.line) && e.changed.contains(&"r"))
            .map(|e| e.narration.as_str())
            .collect();
        assert_eq!(chosen.len(), 1, "sector {sector}: {chosen:?}");
        assert!(
            chosen[0].starts_with(&format!("i == {sector}")),
            "{chosen:?}"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// CMY, YIQ

#[test]
fn cmy_and_yiq_use_the_scripts_formulas() {
    let rgb = json!({"rgb": [0.2, 0.7, 0.4]});
    let cmy = final_output(Registered::<RgbToCmy>::boxed().as_ref(), &rgb);
    let expected = [0.8, 1.0 - 0.7, 0.6];
    for (k, value) in expected.iter().enumerate() {
        assert!(close(
            cmy["cmy"][k].as_f64().expect("a number"),
            *value,
            1e-15
        ));
    }
    let yiq = final_output(Registered::<RgbToYiq>::boxed().as_ref(), &rgb);
    let y = 0.299 * 0.2 + 0.587 * 0.7 + 0.114 * 0.4;
    let i = 0.596 * 0.2 - 0.275 * 0.7 - 0.321 * 0.4;
    let q = 0.212 * 0.2 - 0.523 * 0.7 + 0.311 * 0.4;
    assert_eq!(vec3(&yiq["yiq"]), [y, i, q]);
    // Greys carry no chrominance: the I and Q rows of the script's matrix sum to zero.
    let [_, i, q] = rgb_to_yiq([0.4, 0.4, 0.4]);
    assert!(i.abs() < 1e-15 && q.abs() < 1e-15);
}

// ---------------------------------------------------------------------------------------------
// L*a*b*, L*u*v*

#[test]
fn cie1976_lab_and_luv_agree_with_colour_science() {
    let data = fixture(COLOUR_FIXTURE);
    let cases = data["lab_luv"].as_array().expect("cases");
    assert!(cases.len() > 300);
    let mut on_the_toe = 0;
    for case in cases {
        let xyz = vec3(&case["xyz"]);
        let white = vec3(&case["white"]);
        let lab = xyz_to_lab(xyz, white, Formula::Cie1976);
        let luv = xyz_to_luv(xyz, white, Formula::Cie1976);
        let lab_cs = vec3(&case["lab"]);
        let luv_cs = vec3(&case["luv"]);
        for k in 0..3 {
            assert!(
                close(lab[k], lab_cs[k], 1e-9),
                "{xyz:?}: lab {lab:?} vs {lab_cs:?}"
            );
            assert!(
                close(luv[k], luv_cs[k], 1e-9),
                "{xyz:?}: luv {luv:?} vs {luv_cs:?}"
            );
        }
        if xyz[1] / white[1] <= CIE_EPSILON {
            on_the_toe += 1;
        }
    }
    assert!(
        on_the_toe > 20,
        "the fixture reaches the toe {on_the_toe} times"
    );
}

#[test]
fn the_lecture_formula_is_colour_sciences_rescaled() {
    // Above the toe L*_lecture = 25 * 100^(1/3) * (L*_1976 + 16) / 116 - 16, a* and b* agree, and
    // u*, v* scale with L*.
    let data = fixture(COLOUR_FIXTURE);
    let scale = 25.0 * 100.0_f64.cbrt() / 116.0;
    let mut compared = 0;
    for case in data["lab_luv"].as_array().expect("cases") {
        let xyz = vec3(&case["xyz"]);
        let white = vec3(&case["white"]);
        if (0..3).any(|k| xyz[k] / white[k] <= CIE_EPSILON) {
            continue;
        }
        compared += 1;
        let lab_cs = vec3(&case["lab"]);
        let luv_cs = vec3(&case["luv"]);
        let lab = xyz_to_lab(xyz, white, Formula::Lecture);
        let luv = xyz_to_luv(xyz, white, Formula::Lecture);
        let l = scale * (lab_cs[0] + 16.0) - 16.0;
        assert!(close(lab[0], l, 1e-9) && close(luv[0], l, 1e-9), "{xyz:?}");
        assert!(close(lab[1], lab_cs[1], 1e-9) && close(lab[2], lab_cs[2], 1e-9));
        let ratio = l / luv_cs[0];
        assert!(close(luv[1], luv_cs[1] * ratio, 1e-9), "{xyz:?}");
        assert!(close(luv[2], luv_cs[2] * ratio, 1e-9), "{xyz:?}");
    }
    assert!(compared > 200);
    // White in the script's form is 25 * 100^(1/3) - 16, not quite 100.
    assert!(close(lightness(1.0, Formula::Lecture), 100.0397, 1e-4));
    assert!(close(lightness(1.0, Formula::Cie1976), 100.0, 1e-12));
}

#[test]
fn luv_uses_nine_y_not_the_scripts_nine_x() {
    // A colour whose X and Y differ: with 9X in v' the result would change.
    let xyz = [40.0, 20.0, 10.0];
    let white = D65_WHITE_XYZ;
    let [l, _, v] = xyz_to_luv(xyz, white, Formula::Cie1976);
    let d = 40.0 + 15.0 * 20.0 + 3.0 * 10.0;
    let dw = white[0] + 15.0 * white[1] + 3.0 * white[2];
    let expected = 13.0 * l * (9.0 * 20.0 / d - 9.0 * white[1] / dw);
    assert!(close(v, expected, 1e-12), "{v} vs {expected}");
    // Black has no chromaticity; u* = v* = 0.
    let black = xyz_to_luv([0.0; 3], white, Formula::Cie1976);
    assert_eq!(black, [0.0, 0.0, 0.0]);
}

#[test]
fn the_lab_listing_depends_on_the_formula() {
    let lecture = XyzToLab::listing(&stepwise_algorithms::color::XyzInput::example(
        Formula::Lecture,
    ));
    let cie = XyzToLab::listing(&stepwise_algorithms::color::XyzInput::example(
        Formula::Cie1976,
    ));
    assert!(lecture.lines[3].contains("25 * (100 * Y / Yw)^(1/3) - 16"));
    assert!(cie.lines[3].contains("116 * fy - 16"));
}

// ---------------------------------------------------------------------------------------------
// Calibration

#[test]
fn srgb_primaries_with_d65_give_the_srgb_matrix() {
    let result = calibrate(&calibration::presets::srgb()).expect("valid");
    let expected = [
        [0.4124, 0.3576, 0.1805],
        [0.2126, 0.7152, 0.0722],
        [0.0193, 0.1192, 0.9505],
    ];
    for (row, expected_row) in result.rgb_to_xyz.iter().zip(expected) {
        for (value, expected) in row.iter().zip(expected_row) {
            assert!(close(*value, expected, 1e-4), "{:?}", result.rgb_to_xyz);
        }
    }
}

#[test]
fn calibration_agrees_with_colour_sciences_primary_matrix() {
    let data = fixture(COLOUR_FIXTURE);
    for case in data["matrices"].as_array().expect("matrices") {
        let primaries = case["primaries"].as_array().expect("three");
        let input = json!({
            "primaries": {"r": primaries[0], "g": primaries[1], "b": primaries[2]},
            "white": case["white"],
        });
        let output = final_output(Registered::<Calibration>::boxed().as_ref(), &input);
        for key in ["rgb_to_xyz", "xyz_to_rgb"] {
            let ours = matrix(&output[key]);
            let theirs = matrix(&case[key]);
            for r in 0..3 {
                for c in 0..3 {
                    assert!(
                        close(ours[r][c], theirs[r][c], 1e-12),
                        "{} {key}: {ours:?} vs {theirs:?}",
                        case["name"]
                    );
                }
            }
        }
    }
}

#[test]
fn calibration_steps_solve_then_build_then_invert() {
    let run = start(
        Registered::<Calibration>::boxed().as_ref(),
        &serde_json::to_value(calibration::presets::srgb()).expect("serialisable"),
    );
    let lines: Vec<u16> = run.events().iter().map(|e| e.line).collect();
    assert_eq!(lines, [0, 1, 2, 3, 4, 5, 6, 7, 8]);
    let mut run = run;
    run.seek(6);
    assert_eq!(run.output()["rgb_to_xyz"], Value::Null);
    let c: f64 = ["CR", "CG", "CB"]
        .iter()
        .map(|name| {
            run.info()
                .vars
                .iter()
                .find(|v| v.name == *name)
                .and_then(|v| serde_json::to_value(&v.value).ok())
                .and_then(|v| v.as_f64())
                .expect("computed")
        })
        .sum();
    // C_R y_R + C_G y_G + C_B y_B = Y_w = 1, and the C's are positive.
    assert!(c > 0.0);
    run.seek(7);
    assert!(run.output()["rgb_to_xyz"].is_array());
    assert_eq!(run.output()["xyz_to_rgb"], Value::Null);
}

// ---------------------------------------------------------------------------------------------
// The data

#[test]
fn the_tables_column_sums_match_the_cies() {
    let [x, y, z] = data::cmf_column_sums();
    assert!(close(x, 106.865_469_489_595, 1e-9), "{x}");
    assert!(close(y, 106.856_917_101_171_9, 1e-9), "{y}");
    assert!(close(z, 106.892_251_278_636, 1e-9), "{z}");
}

#[test]
fn illuminant_spectra_integrate_to_their_chromaticities() {
    let xy = |name: &str| {
        let spectrum = data::illuminant(name).expect("known");
        data::chromaticity(data::tristimulus(|nm| spectrum.at(nm))).expect("bright")
    };
    let d65 = xy("D65");
    assert!(
        close(d65[0], 0.31271, 1e-4) && close(d65[1], 0.32902, 1e-4),
        "{d65:?}"
    );
    let a = xy("A");
    assert!(
        close(a[0], 0.44757, 1e-4) && close(a[1], 0.40745, 1e-4),
        "{a:?}"
    );
    let a_formula =
        data::chromaticity(data::tristimulus(|nm| Some(data::illuminant_a_formula(nm))))
            .expect("bright");
    assert!(close(a_formula[0], 0.44757, 1e-4) && close(a_formula[1], 0.40745, 1e-4));
    // B and C against their standard values too.
    for white in data::white_points() {
        let computed = xy(white.name);
        assert!(
            close(computed[0], white.standard[0], 1e-4)
                && close(computed[1], white.standard[1], 1e-4),
            "{}: {computed:?} vs {:?}",
            white.name,
            white.standard
        );
    }
}

#[test]
fn the_scripts_white_points_beside_the_standard_ones() {
    let whites = data::white_points();
    let names: Vec<&str> = whites.iter().map(|w| w.name).collect();
    assert_eq!(names, ["A", "B", "C", "D65"]);
    // A, B and C are the standard values rounded (within 0.0015); the script's D65 is C's.
    for white in &whites[..3] {
        for k in 0..2 {
            assert!(
                close(white.script[k], white.standard[k], 1.5e-3),
                "{white:?}"
            );
        }
    }
    let d65 = whites[3];
    assert_eq!(d65.script, whites[2].script);
    assert!((d65.script[1] - d65.standard[1]).abs() > 0.01);
    let standard = data::standard_white("D65").expect("listed");
    let from_constant = data::chromaticity(D65_WHITE_XYZ).expect("bright");
    assert!(
        close(from_constant[0], standard[0], 1e-12) && close(from_constant[1], standard[1], 1e-12)
    );
}

#[test]
fn planck_at_2856_kelvin_is_illuminant_a() {
    let [x, y] = data::planck_xy(2856.0);
    assert!(
        close(x, 0.44757, 2e-4) && close(y, 0.40745, 2e-4),
        "({x}, {y})"
    );
}

#[test]
fn the_planckian_locus_agrees_with_colour_science() {
    let data_cs = fixture(COLOUR_FIXTURE);
    for case in data_cs["planck"].as_array().expect("points") {
        let kelvin = case["kelvin"].as_f64().expect("a number");
        let theirs = vec2(&case["xy"]);
        let ours = data::planck_xy(kelvin);
        assert!(
            close(ours[0], theirs[0], 1e-9) && close(ours[1], theirs[1], 1e-9),
            "{kelvin} K: {ours:?} vs {theirs:?}"
        );
    }
    let locus = data::planckian_locus(&data::PLANCKIAN_TEMPERATURES);
    for kelvin in [1000.0, 2000.0, 2856.0, 4000.0, 6500.0, 10000.0, 25000.0] {
        assert!(locus.iter().any(|p| p[0] == kelvin), "{kelvin} K");
    }
    // From red through the white region toward blue: x falls as T rises.
    assert!(locus.windows(2).all(|pair| pair[1][1] < pair[0][1]));
}

#[test]
fn luminous_efficiency_peaks_where_the_cie_says() {
    let peak = data::cmf_table()
        .iter()
        .max_by(|a, b| a.y.total_cmp(&b.y))
        .expect("rows");
    assert_eq!((peak.nm, peak.y), (555.0, 1.0));
    // V'(λ) is tabulated to three decimals: 1 from 506 to 508 nm, its peak 507 nm in the middle.
    let scotopic = data::scotopic_v();
    let peak = scotopic.values.iter().copied().fold(0.0, f64::max);
    assert_eq!((peak, scotopic.at(507.0)), (1.0, Some(1.0)));
    assert!(
        scotopic.at(505.0).is_some_and(|v| v < 1.0) && scotopic.at(509.0).is_some_and(|v| v < 1.0)
    );
    // One watt at 555 nm is 683 lumen.
    let flux = data::luminous_flux(|nm| (nm == 555.0).then_some(1.0));
    assert!(close(flux, 683.0, 1e-9));
}

// ---------------------------------------------------------------------------------------------
// The chart

#[test]
fn the_chart_data() {
    let locus = chromaticity::chart_spectral_locus();
    assert_eq!(locus.len(), 81);
    assert_eq!((locus[0][0], locus[80][0]), (380.0, 780.0));
    for [nm, x, y] in &locus {
        let xyz = data::cmf(*nm).expect("in range");
        let sum = xyz[0] + xyz[1] + xyz[2];
        assert!(close(*x, xyz[0] / sum, 1e-15) && close(*y, xyz[1] / sum, 1e-15));
    }
    let output = final_output(Registered::<CieChart>::boxed().as_ref(), &json!({}));
    assert_eq!(output["spectral_locus"], json!(locus));
    assert_eq!(
        output["planckian_locus"],
        json!(data::planckian_locus(&data::PLANCKIAN_TEMPERATURES))
    );
    for name in ["A", "B", "C", "D65"] {
        assert_eq!(
            output["white_points"][name],
            json!(data::standard_white(name).expect("listed")),
            "{name}"
        );
    }
}

#[test]
fn dominant_wavelengths_agree_with_colour_science() {
    let data_cs = fixture(COLOUR_FIXTURE);
    let cases = data_cs["dominant"].as_array().expect("cases");
    assert!(cases.len() > 100);
    let mut purples = 0;
    for case in cases {
        let xy = vec2(&case["xy"]);
        let white = vec2(&case["white"]);
        let wavelength = case["wavelength"].as_f64().expect("a number");
        let purity = case["purity"].as_f64().expect("a number");
        let ours = chromaticity::dominant_wavelength(xy, white).expect("a hue");
        // colour-science reports the nearest 1 nm sample, negative for a complementary one.
        assert_eq!(
            ours.complementary,
            wavelength < 0.0,
            "{xy:?}: {ours:?} vs {wavelength}"
        );
        assert!(
            (ours.wavelength_nm - wavelength.abs()).abs() <= 0.5 + 1e-9,
            "{xy:?}: {ours:?} vs {wavelength}"
        );
        // Its purple line joins 360 and 830 nm, ours 380 and 780 nm (the chart's ends), so the
        // purities of purples differ by up to 0.0011.
        let tolerance = if ours.complementary { 2e-3 } else { 1e-12 };
        assert!(
            close(ours.purity, purity, tolerance),
            "{xy:?}: {ours:?} vs {purity}"
        );
        purples += usize::from(ours.complementary);
    }
    assert!(purples > 20, "{purples} purples");
}

// ---------------------------------------------------------------------------------------------
// Every colour algorithm

#[test]
fn outputs_are_null_until_computed_and_then_final() {
    for (algorithm, input) in algorithms() {
        let id = algorithm.meta().id;
        let mut run = start(algorithm.as_ref(), &input);
        let total = run.total_steps();
        run.seek(total);
        let last = run.output();
        for step in 0..=total {
            run.seek(step);
            let output = run.output();
            let object = output.as_object().expect("an object");
            assert_eq!(
                object.len(),
                last.as_object().expect("an object").len(),
                "{id}"
            );
            for (key, value) in object {
                let final_value = &last[key];
                match (value, final_value) {
                    (Value::Null, _) => {}
                    (Value::Array(now), Value::Array(end)) => {
                        assert_eq!(now[..], end[..now.len()], "{id} {key} step {step}");
                    }
                    (Value::Object(now), Value::Object(end)) => {
                        for (name, v) in now {
                            assert_eq!(Some(v), end.get(name), "{id} {key} step {step}");
                        }
                    }
                    _ => assert_eq!(value, final_value, "{id} {key} step {step}"),
                }
            }
        }
        assert!(
            last.as_object()
                .expect("an object")
                .values()
                .all(|v| !v.is_null()),
            "{id}"
        );
    }
}

#[test]
fn every_step_names_a_listing_line_and_draws_a_finite_scene() {
    for (algorithm, input) in algorithms() {
        let id = algorithm.meta().id;
        assert_eq!(algorithm.meta().chapter.to_string(), "2 Light and colour");
        let listing = algorithm.listing();
        let mut run = start(algorithm.as_ref(), &input);
        let lines = run.listing().len();
        assert!(listing.len() >= 4, "{id}");
        for event in run.events() {
            assert!((event.line as usize) < lines, "{id}: line {}", event.line);
            assert!(!event.narration.is_empty(), "{id}");
        }
        for step in 0..=run.total_steps() {
            run.seek(step);
            let scene = run.scene();
            let flat = scene.flattened(None);
            let text = format!("{:?}", flat.shapes);
            assert!(
                !text.contains("NaN") && !text.contains("inf"),
                "{id} step {step}: a non-finite coordinate"
            );
            // A scene of panels only (the spectrum) leaves its main panel empty.
            assert!(
                !flat.shapes.is_empty() || !flat.panels.is_empty(),
                "{id} step {step}"
            );
        }
        // The example input runs too.
        let example = algorithm.example_input();
        let mut run = start(algorithm.as_ref(), &example);
        run.seek(run.total_steps());
        assert!(
            run.output()
                .as_object()
                .is_some_and(|o| o.values().all(|v| !v.is_null()))
        );
    }
}

fn refusal(algorithm: &dyn Algorithm, input: &Value) -> (String, String) {
    match algorithm.start(input) {
        Err(InputError::Field { field, problem }) => (field, problem),
        Err(other) => panic!("{input}: {other}"),
        Ok(_) => panic!("{input} was accepted"),
    }
}

#[test]
fn bad_inputs_are_refused_naming_the_field() {
    let hsv = Registered::<RgbToHsv>::boxed();
    let (field, problem) = refusal(hsv.as_ref(), &json!({"rgb": [0.2, 1.2, 0.0]}));
    assert_eq!(field, "rgb[1]");
    assert!(problem.contains("outside [0, 1]"), "{problem}");
    let (field, _) = refusal(hsv.as_ref(), &json!({"rgb": [-0.1, 0.2, 0.0]}));
    assert_eq!(field, "rgb[0]");
    let (field, problem) = refusal(hsv.as_ref(), &json!({"rgb": [0.1, 0.2, 0.3], "alpha": 1}));
    assert_eq!(field, "alpha");
    assert!(problem.contains("unknown field"), "{problem}");
    let (field, _) = refusal(hsv.as_ref(), &json!({"rgb": [0.1, 0.2]}));
    assert_eq!(field, "rgb");
    for algorithm in [
        Registered::<RgbToCmy>::boxed(),
        Registered::<RgbToYiq>::boxed(),
    ] {
        let (field, _) = refusal(algorithm.as_ref(), &json!({"rgb": [0.2, 0.5, 2.0]}));
        assert_eq!(field, "rgb[2]");
    }

    let rgb = Registered::<HsvToRgb>::boxed();
    let (field, problem) = refusal(rgb.as_ref(), &json!({"hsv": [120.0, 0.0, 0.5]}));
    assert_eq!(field, "hsv[0]");
    assert!(problem.contains("-1"), "{problem}");
    let (field, _) = refusal(rgb.as_ref(), &json!({"hsv": [-1.0, 0.5, 0.5]}));
    assert_eq!(field, "hsv[0]");
    let (field, _) = refusal(rgb.as_ref(), &json!({"hsv": [400.0, 0.5, 0.5]}));
    assert_eq!(field, "hsv[0]");
    let (field, _) = refusal(rgb.as_ref(), &json!({"hsv": [10.0, 1.5, 0.5]}));
    assert_eq!(field, "hsv[1]");
    let (field, _) = refusal(rgb.as_ref(), &json!({"hsv": [10.0, 0.5, -0.5]}));
    assert_eq!(field, "hsv[2]");

    for algorithm in [
        Registered::<XyzToLab>::boxed(),
        Registered::<XyzToLuv>::boxed(),
    ] {
        let good =
            json!({"xyz": [1.0, 1.0, 1.0], "white": [95.0, 100.0, 108.0], "formula": "lecture"});
        assert!(algorithm.start(&good).is_ok());
        let mut bad = good.clone();
        bad["xyz"][2] = json!(-1.0);
        assert_eq!(refusal(algorithm.as_ref(), &bad).0, "xyz[2]");
        let mut bad = good.clone();
        bad["white"][1] = json!(0.0);
        assert_eq!(refusal(algorithm.as_ref(), &bad).0, "white[1]");
        let mut bad = good.clone();
        bad["formula"] = json!("cie1931");
        assert_eq!(refusal(algorithm.as_ref(), &bad).0, "formula");
        let mut bad = good;
        bad.as_object_mut().expect("an object").remove("formula");
        assert_eq!(refusal(algorithm.as_ref(), &bad).0, "formula");
    }

    let calibration = Registered::<Calibration>::boxed();
    let srgb = serde_json::to_value(calibration::presets::srgb()).expect("serialisable");
    let mut bad = srgb.clone();
    bad["primaries"]["g"] = json!([0.395, 0.195]); // on the line from red to blue
    bad["primaries"]["r"] = json!([0.64, 0.33]);
    bad["primaries"]["b"] = json!([0.15, 0.06]);
    assert_eq!(refusal(calibration.as_ref(), &bad).0, "primaries");
    let mut bad = srgb.clone();
    bad["white"] = json!([0.7, 0.25]);
    let (field, problem) = refusal(calibration.as_ref(), &bad);
    assert_eq!(field, "white");
    assert!(problem.contains("outside the triangle"), "{problem}");
    let mut bad = srgb.clone();
    bad["white"] = json!([0.3, 0.0]);
    assert_eq!(refusal(calibration.as_ref(), &bad).0, "white[1]");
    let mut bad = srgb.clone();
    bad["primaries"]["b"] = json!([0.8, 0.4]);
    assert_eq!(refusal(calibration.as_ref(), &bad).0, "primaries.b");
    let mut bad = srgb;
    bad["primaries"]["w"] = json!([0.3, 0.3]);
    assert_eq!(refusal(calibration.as_ref(), &bad).0, "primaries.w");

    let chart = Registered::<CieChart>::boxed();
    assert_eq!(refusal(chart.as_ref(), &json!({"step": 5})).0, "step");
}

// ---------------------------------------------------------------------------------------------
// The dominant wavelength in the chart

fn dominant_of(input: &Value) -> Value {
    final_output(Registered::<CieChart>::boxed().as_ref(), input)["dominant"].clone()
}

#[test]
fn the_charts_dominant_wavelength_agrees_with_colour_science() {
    let data_cs = fixture(COLOUR_FIXTURE);
    let cases = data_cs["dominant"].as_array().expect("cases");
    let mut purples = 0;
    for case in cases {
        let xy = vec2(&case["xy"]);
        let white = vec2(&case["white"]);
        assert_eq!(white, data::standard_white("D65").expect("listed"));
        let wavelength = case["wavelength"].as_f64().expect("a number");
        let purity = case["purity"].as_f64().expect("a number");
        let ours = dominant_of(&json!({"point": xy}));
        let complementary = ours["complementary"].as_bool().expect("a bool");
        let nm = ours["wavelength"].as_f64().expect("a number");
        assert_eq!(
            complementary,
            wavelength < 0.0,
            "{xy:?}: {ours} vs {wavelength}"
        );
        // colour-science reports the nearest 1 nm sample, negative for a complementary one.
        assert!(
            (nm - wavelength.abs()).abs() <= 0.5 + 1e-9,
            "{xy:?}: {ours}"
        );
        // Its purple line joins 360 and 830 nm, the chart's 380 and 780 nm.
        let tolerance = if complementary { 2e-3 } else { 1e-12 };
        let p = ours["purity"].as_f64().expect("a number");
        assert!(close(p, purity, tolerance), "{xy:?}: {p} vs {purity}");
        if !complementary {
            let boundary = vec2(&ours["boundary"]);
            let theirs = vec2(&case["boundary"]);
            assert!(
                close(boundary[0], theirs[0], 1e-9) && close(boundary[1], theirs[1], 1e-9),
                "{xy:?}: {boundary:?} vs {theirs:?}"
            );
        }
        purples += usize::from(complementary);
    }
    assert!(purples > 20, "{purples} purples");
}

#[test]
fn the_construction_steps_through_its_lines() {
    let chart = Registered::<CieChart>::boxed();
    let lines = |input: &Value| -> Vec<u16> {
        let events = start(chart.as_ref(), input).events();
        let first = events
            .iter()
            .position(|e| e.line == 5)
            .expect("a construction");
        events[first..].iter().map(|e| e.line).collect()
    };
    // A green: P and W, d, B, its wavelength, the purity, done.
    assert_eq!(lines(&json!({"point": [0.3, 0.5]})), [5, 6, 7, 8, 10, 11]);
    // A purple: the purple line, then the complementary wavelength.
    assert_eq!(
        lines(&json!({"point": [0.35, 0.2]})),
        [5, 6, 7, 8, 9, 10, 11]
    );
    let run = start(chart.as_ref(), &json!({"point": [0.35, 0.2]}));
    assert_eq!(run.listing().len(), 12);
    let events = run.events();
    let purity = events.iter().find(|e| e.line == 10).expect("the purity");
    assert_eq!(purity.milestone, 1);
    assert!(
        purity.narration.starts_with("purity = |P - W| / |B - W|"),
        "{}",
        purity.narration
    );
    let complementary = events.iter().find(|e| e.line == 9).expect("λc");
    assert!(complementary.narration.contains("complementary"));
    assert!(complementary.variables["λc"].is_number());
    // The chart alone keeps its listing, output and steps.
    let plain = start(chart.as_ref(), &json!({}));
    assert_eq!(plain.listing().len(), 6);
    assert_eq!(plain.events().last().map(|e| e.line), Some(5));
    assert!(
        final_output(chart.as_ref(), &json!({}))
            .get("dominant")
            .is_none()
    );
    // The boundary point is labelled with its wavelength in the scene.
    let mut run = start(chart.as_ref(), &json!({"point": [0.3, 0.5]}));
    run.seek(run.total_steps());
    let scene = format!("{:?}", run.scene().shapes);
    let nm = dominant_of(&json!({"point": [0.3, 0.5]}))["wavelength"]
        .as_f64()
        .expect("a number");
    assert!(scene.contains(&format!("λd = {nm:.1} nm")), "{nm}");
    assert!(scene.contains("purity"));
}

#[test]
fn other_white_points_and_imaginary_colours() {
    let point = [0.3, 0.5];
    for name in ["A", "B", "C", "D65"] {
        let white = data::standard_white(name).expect("listed");
        let ours = dominant_of(&json!({"point": point, "white": name}));
        let direct = chromaticity::dominant_wavelength(point, white).expect("a hue");
        assert_eq!(ours["wavelength"], json!(direct.wavelength_nm), "{name}");
        assert_eq!(ours["purity"], json!(direct.purity), "{name}");
    }
    // Seen from A, the green's hue moves toward the blue end: A is yellowish.
    let from_a = dominant_of(&json!({"point": point, "white": "A"}))["wavelength"]
        .as_f64()
        .expect("a number");
    let from_d65 = dominant_of(&json!({"point": point}))["wavelength"]
        .as_f64()
        .expect("a number");
    assert!(from_a < from_d65, "{from_a} vs {from_d65}");
    // Outside the horseshoe: allowed, said so, purity above 1.
    let chart = Registered::<CieChart>::boxed();
    let imaginary = json!({"point": [0.05, 0.9]});
    let events = start(chart.as_ref(), &imaginary).events();
    let first = events.iter().find(|e| e.line == 5).expect("the point");
    assert!(
        first.narration.contains("not a real colour"),
        "{}",
        first.narration
    );
    let purity = dominant_of(&imaginary)["purity"]
        .as_f64()
        .expect("a number");
    assert!(purity > 1.0, "{purity}");
    // Refused: the white point itself, coordinates out of range, unknown whites.
    let (field, problem) = refusal(chart.as_ref(), &json!({"point": [0.3127, 0.329]}));
    assert_eq!(field, "point");
    assert!(problem.contains("no dominant wavelength"), "{problem}");
    assert_eq!(
        refusal(chart.as_ref(), &json!({"point": [1.2, 0.3]})).0,
        "point[0]"
    );
    assert_eq!(
        refusal(chart.as_ref(), &json!({"point": [0.7, 0.5]})).0,
        "point"
    );
    assert_eq!(
        refusal(
            chart.as_ref(),
            &json!({"point": [0.3, 0.3], "white": "D50"})
        )
        .0,
        "white"
    );
}

// ---------------------------------------------------------------------------------------------
// The chart's colours

#[test]
fn primaries_and_white_map_to_pure_display_values() {
    let srgb = calibrate(&calibration::presets::srgb()).expect("valid");
    let white = data::standard_white("D65").expect("listed");
    for gamut in [GamutHandling::Clip, GamutHandling::Desaturate] {
        let cases = [
            ([0.64, 0.33], [1.0, 0.0, 0.0]),
            ([0.30, 0.60], [0.0, 1.0, 0.0]),
            ([0.15, 0.06], [0.0, 0.0, 1.0]),
            (white, [1.0, 1.0, 1.0]),
        ];
        for (xy, expected) in cases {
            let color = chart_color(xy, &srgb.xyz_to_rgb, gamut).expect("y > 0");
            assert!(!color.out_of_gamut, "{xy:?}");
            for (ours, theirs) in color.scaled.iter().zip(expected) {
                assert!(close(*ours, theirs, 1e-12), "{xy:?}: {color:?}");
            }
            assert_eq!(color.bytes, expected.map(to_byte), "{xy:?}");
        }
    }
    // sRGB's transfer function: the two pieces meet, and 0.5 displays as 188.
    assert!(close(srgb_transfer(0.003_130_8), 0.040_449_936, 1e-8));
    assert_eq!(to_byte(srgb_transfer(0.5)), 188);
    assert_eq!(to_byte(srgb_transfer(1.0)), 255);
}

#[test]
fn desaturating_keeps_the_dominant_wavelength_and_clipping_does_not_need_to() {
    let srgb = calibrate(&calibration::presets::srgb()).expect("valid");
    let white = data::standard_white("D65").expect("listed");
    let mut out_of_gamut = 0;
    for nm in [470.0, 490.0, 505.0, 520.0, 540.0, 570.0, 600.0] {
        let locus = chromaticity::locus_xy(nm).expect("in range");
        // A little inside the locus, toward the white point.
        let xy = [
            locus[0] + 0.1 * (white[0] - locus[0]),
            locus[1] + 0.1 * (white[1] - locus[1]),
        ];
        let color = chart_color(xy, &srgb.xyz_to_rgb, GamutHandling::Desaturate).expect("y > 0");
        assert!(color.in_gamut.iter().all(|c| *c >= 0.0));
        assert!(color.scaled.iter().copied().fold(0.0, f64::max) == 1.0);
        if !color.out_of_gamut {
            continue;
        }
        out_of_gamut += 1;
        // Just enough white: the smallest component becomes 0, so the colour lands on the
        // triangle's edge.
        let min = color.in_gamut.iter().copied().fold(f64::INFINITY, f64::min);
        assert!(min == 0.0, "{nm}: {color:?}");
        let shown = calibration::apply(&srgb.rgb_to_xyz, color.in_gamut);
        let shown = data::chromaticity(shown).expect("bright");
        let before = chromaticity::dominant_wavelength(xy, white).expect("a hue");
        let after = chromaticity::dominant_wavelength(shown, white).expect("a hue");
        assert!(
            (before.wavelength_nm - after.wavelength_nm).abs() < 1e-6,
            "{nm}: {before:?} vs {after:?}"
        );
        assert!(after.purity < before.purity, "{nm}");
        // Clipping keeps the same components where none was negative.
        let clipped = chart_color(xy, &srgb.xyz_to_rgb, GamutHandling::Clip).expect("y > 0");
        assert_eq!(clipped.linear, color.linear);
        assert!(clipped.in_gamut.contains(&0.0));
    }
    assert!(out_of_gamut >= 5, "{out_of_gamut}");
}

#[test]
fn the_chart_colours_every_real_colour_and_only_those() {
    let algorithm = Registered::<ChartColors>::boxed();
    let mut run = start(algorithm.as_ref(), &json!({}));
    let total = run.total_steps();
    assert!(total < 100_000, "{total} steps");
    let phases = run.events().iter().filter(|e| e.milestone == 2).count();
    // One phase per row of 90, and the end.
    assert_eq!(phases, 91);
    run.seek(total);
    let output = run.output();
    assert_eq!(output["cells_per_unit"], json!(100));
    let pixels = output["pixels"].as_array().expect("pixels");
    let mut inside = 0;
    for j in 0..90 {
        for i in 0..80 {
            let xy = [f64::from(i) / 100.0, f64::from(j) / 100.0];
            inside += usize::from(chromaticity::inside_spectral_locus(xy));
        }
    }
    assert_eq!(pixels.len(), inside);
    assert!(inside > 2500, "{inside}");
    let srgb = calibrate(&calibration::presets::srgb()).expect("valid");
    let mut by_cell = std::collections::BTreeMap::new();
    for pixel in pixels {
        let cell = [
            pixel["cell"][0].as_i64().expect("i"),
            pixel["cell"][1].as_i64().expect("j"),
        ];
        let xy = vec2(&pixel["xy"]);
        assert_eq!(xy, [cell[0] as f64 / 100.0, cell[1] as f64 / 100.0]);
        assert!(chromaticity::inside_spectral_locus(xy), "{cell:?}");
        let rgb: Vec<u8> = pixel["rgb"]
            .as_array()
            .expect("rgb")
            .iter()
            .map(|c| u8::try_from(c.as_u64().expect("a byte")).expect("a byte"))
            .collect();
        let expected = chart_color(xy, &srgb.xyz_to_rgb, GamutHandling::Clip).expect("y > 0");
        assert_eq!(rgb, expected.bytes, "{cell:?}");
        // The brightest colour of its chromaticity: one component is full.
        assert_eq!(rgb.iter().max(), Some(&255), "{cell:?}");
        by_cell.insert(cell, rgb);
    }
    assert_eq!(by_cell[&[64, 33]], [255, 0, 0]);
    assert_eq!(by_cell[&[30, 60]], [0, 255, 0]);
    assert_eq!(by_cell[&[15, 6]], [0, 0, 255]);
    assert!(!by_cell.contains_key(&[60, 10]), "below the purple line");
    // The scene's image puts the colours on the cells.
    let scene = run.scene();
    let image = scene
        .shapes
        .iter()
        .find_map(|shape| match shape {
            stepwise_core::Shape::Image(image) => Some(image),
            _ => None,
        })
        .expect("an image");
    let palette = stepwise_core::Palette::LIGHT;
    let painted = (0..image.width * image.height)
        .filter(|index| image.color(&palette, *index).is_some())
        .count();
    assert_eq!(painted, inside);
    let red = image
        .pixel_at(stepwise_core::DVec2::new(64.0, 33.0))
        .expect("the red cell");
    assert_eq!(
        image.color(&palette, red[1] * image.width + red[0]),
        Some([255, 0, 0, 255])
    );
}

#[test]
fn a_chart_pixel_takes_its_steps_in_order() {
    let algorithm = Registered::<ChartColors>::boxed();
    let run = start(algorithm.as_ref(), &json!({"resolution": 1}));
    let events = run.events();
    // The first row (y = 0) lies below the locus: a phase, then two steps per cell.
    let first_row: Vec<u16> = events.iter().take(1 + 2 * 8).map(|e| e.line).collect();
    let mut expected = vec![0];
    expected.extend([1, 2].repeat(8));
    assert_eq!(first_row, expected);
    // A cell inside: xy, inside?, XYZ, RGB, gamut, scale, transfer, write.
    let write = events.iter().position(|e| e.line == 8).expect("a pixel");
    let lines: Vec<u16> = events[write - 7..=write].iter().map(|e| e.line).collect();
    assert_eq!(lines, [1, 2, 3, 4, 5, 6, 7, 8]);
    assert_eq!(events[write].milestone, 1);
    assert!(events[write].narration.starts_with("Write pixel"));
    assert_eq!(events.last().map(|e| e.line), Some(9));
    let chart = Registered::<ChartColors>::boxed();
    assert_eq!(
        refusal(chart.as_ref(), &json!({"resolution": 0})).0,
        "resolution"
    );
    assert_eq!(
        refusal(chart.as_ref(), &json!({"resolution": 51})).0,
        "resolution"
    );
    assert_eq!(
        refusal(chart.as_ref(), &json!({"primaries": "xyz"})).0,
        "primaries"
    );
    assert_eq!(
        refusal(chart.as_ref(), &json!({"gamut": "wrap"})).0,
        "gamut"
    );
}

// ---------------------------------------------------------------------------------------------
// The hexcone's colours

#[test]
fn the_hexcone_face_is_coloured_by_hsv_to_rgb() {
    let algorithm = Registered::<HexconeColors>::boxed();
    let output = final_output(algorithm.as_ref(), &json!({"resolution": 8}));
    let pixels = output["pixels"].as_array().expect("pixels");
    let mut by_cell = std::collections::BTreeMap::new();
    for pixel in pixels {
        let cell = [
            pixel["cell"][0].as_i64().expect("i"),
            pixel["cell"][1].as_i64().expect("j"),
        ];
        let hsv = vec3(&pixel["hsv"]);
        let [h, s] = hexcone_hs([cell[0] as f64 / 8.0, cell[1] as f64 / 8.0]).expect("inside");
        assert_eq!([hsv[0], hsv[1]], [h, s], "{cell:?}");
        let rgb = hsv_to_rgb(hsv);
        assert_eq!(pixel["rgb"], json!(rgb.map(to_byte)), "{cell:?}");
        if s > 1e-9 {
            let back = rgb_to_hsv(rgb);
            let difference = (back[0] - h).rem_euclid(360.0);
            assert!(!(1e-9..=360.0 - 1e-9).contains(&difference), "{cell:?}");
            assert!(close(back[1], s, 1e-12), "{cell:?}");
        }
        by_cell.insert(cell, pixel["rgb"].clone());
    }
    assert_eq!(by_cell[&[8, 0]], json!([255, 0, 0]));
    assert_eq!(by_cell[&[-8, 0]], json!([0, 255, 255]));
    assert_eq!(by_cell[&[0, 0]], json!([255, 255, 255]));
    assert_eq!(by_cell[&[4, 0]], json!([255, 128, 128]));
    assert!(!by_cell.contains_key(&[8, 1]), "outside the hexagon");
    // Straight up from the centre: halfway along the rim edge from yellow to green, h = 90°, and
    // s = 0.75 / (√3 / 2).
    let up = pixels
        .iter()
        .find(|p| p["cell"] == json!([0, 6]))
        .expect("a pixel");
    let hsv = vec3(&up["hsv"]);
    assert!(
        close(hsv[0], 90.0, 1e-9) && close(hsv[1], 0.75 / 0.75_f64.sqrt(), 1e-12),
        "{hsv:?}"
    );
    // Every cell of the hexagon, and only those.
    let inside = (-8..=8)
        .flat_map(|i| (-6..=6).map(move |j| [i, j]))
        .filter(|[i, j]| hexcone_hs([f64::from(*i) / 8.0, f64::from(*j) / 8.0]).is_some())
        .count();
    assert_eq!(pixels.len(), inside);
    let hexcone = Registered::<HexconeColors>::boxed();
    assert_eq!(refusal(hexcone.as_ref(), &json!({"value": 0.0})).0, "value");
    assert_eq!(
        refusal(hexcone.as_ref(), &json!({"resolution": 1})).0,
        "resolution"
    );
}

// ---------------------------------------------------------------------------------------------
// Spectra

fn spectrum_output(input: &Value) -> Value {
    final_output(Registered::<Spectrum>::boxed().as_ref(), input)
}

#[test]
fn a_black_bodys_colour_is_plancks_xy() {
    for kelvin in [1000.0, 1500.0, 2856.0, 4000.0, 6500.0, 10_000.0, 25_000.0] {
        let output = spectrum_output(&json!({"source": "blackbody", "temperature": kelvin}));
        let xy = vec2(&output["xy"]);
        let planck = data::planck_xy(kelvin);
        assert!(
            close(xy[0], planck[0], 1e-9) && close(xy[1], planck[1], 1e-9),
            "{kelvin} K: {xy:?} vs {planck:?}"
        );
        // By day the flux is K Y: ȳ is V.
        let flux = output["flux"].as_f64().expect("a number");
        let y = vec3(&output["xyz"])[1];
        assert!(close(flux, data::K_M * y, 1e-9 * flux), "{kelvin} K");
        assert!(close(
            flux,
            data::luminous_flux(|nm| Some(data::planck(nm, kelvin))),
            1e-9 * flux
        ));
        assert_eq!(output["flux_unit"], json!("lm/m^2"));
    }
}

#[test]
fn the_flux_integrals_match_direct_sums() {
    // Equal energy, 1 W/nm: 683 lm/W times the sum of V over the table's 1 nm rows.
    let direct: f64 = data::cmf_table().iter().map(|row| row.y).sum();
    let e = spectrum_output(&json!({"source": "E"}));
    let flux = e["flux"].as_f64().expect("a number");
    assert!(close(flux, 683.0 * direct, 1e-9), "{flux}");
    assert!(close(flux, 72_983.275, 1e-2), "{flux}");
    // The script's limits, 380-780 nm, change it by 4.6e-6.
    let script: f64 = data::cmf_table()
        .iter()
        .filter(|row| (380.0..=780.0).contains(&row.nm))
        .map(|row| row.y)
        .sum();
    assert!(close((direct - script) / direct, 4.6e-6, 1e-7));
    // E's chromaticity is (1/3, 1/3) up to the table's rounding.
    let xy = vec2(&e["xy"]);
    assert!(
        close(xy[0], 1.0 / 3.0, 2e-4) && close(xy[1], 1.0 / 3.0, 2e-4),
        "{xy:?}"
    );
    // D65 by day.
    let d65 = data::illuminant_d65();
    let direct: f64 = (360..=780)
        .map(|nm| {
            let nm = f64::from(nm);
            d65.at(nm).expect("tabulated") * data::cmf(nm).expect("tabulated")[1]
        })
        .sum();
    let flux = spectrum_output(&json!({"source": "D65"}))["flux"]
        .as_f64()
        .expect("a number");
    assert!(close(flux, 683.0 * direct, 1e-9 * flux), "{flux}");
    // A by night: 1700 lm/W and V', which is tabulated from 380 to 780 nm.
    let a = data::illuminant_a();
    let direct: f64 = (380..=780)
        .map(|nm| {
            let nm = f64::from(nm);
            a.at(nm).expect("tabulated") * data::scotopic_v().at(nm).expect("tabulated")
        })
        .sum();
    let flux = spectrum_output(&json!({"source": "A", "vision": "scotopic"}))["flux"]
        .as_f64()
        .expect("a number");
    assert!(close(flux, 1700.0 * direct, 1e-9 * flux), "{flux}");
    assert!(close(flux, data::scotopic_flux(|nm| a.at(nm)), 1e-9 * flux));
}

#[test]
fn the_spectrum_steps_band_by_band() {
    let algorithm = Registered::<Spectrum>::boxed();
    let run = start(algorithm.as_ref(), &json!({"source": "D65"}));
    let events = run.events();
    let count = |line| events.iter().filter(|e| e.line == line).count();
    // 360-830 nm in 47 bands of 10 nm (the last takes 830 nm too), for the flux and for XYZ.
    assert_eq!(
        (count(0), count(1), count(2), count(3), count(4)),
        (1, 47, 47, 1, 1)
    );
    let scotopic = start(
        algorithm.as_ref(),
        &json!({"source": "D65", "vision": "scotopic"}),
    );
    assert_eq!(scotopic.events().iter().filter(|e| e.line == 1).count(), 40);
    // The flux grows band by band and is written by the last band.
    let fluxes: Vec<f64> = events
        .iter()
        .filter(|e| e.line == 1)
        .map(|e| e.variables["Φ"].as_f64().expect("a number"))
        .collect();
    assert!(fluxes.windows(2).all(|w| w[1] >= w[0]));
    let writes: Vec<u16> = events
        .iter()
        .filter(|e| e.milestone == 1)
        .map(|e| e.line)
        .collect();
    assert_eq!(writes, [1, 2, 3]);
    // The band being summed is shaded, after the bands summed before it.
    let mut run = run;
    run.seek(20);
    let scene = run.scene();
    let plot = scene
        .panels
        .iter()
        .find_map(|panel| match panel {
            stepwise_core::Panel::Plot(plot) => Some(plot),
            _ => None,
        })
        .expect("the plot panel");
    let series = |name: &str| {
        plot.series
            .iter()
            .find(|s| s.name == name)
            .unwrap_or_else(|| panic!("{name}"))
    };
    let (band, summed) = (series("this band"), series("Φe(λ) V(λ) summed"));
    assert!(band.filled && summed.filled);
    let band_from = band.points.first().expect("points")[0];
    let summed_to = summed.points.last().expect("points")[0];
    assert!(
        (band_from - summed_to).abs() < 1e-9,
        "{band_from} {summed_to}"
    );
    // 18 bands before this one (19 drawn, as before), 10 nm each, from the first wavelength.
    let first = summed.points.first().expect("points")[0];
    assert!(
        (band_from - first - 180.0).abs() < 1e-9,
        "{first} {band_from}"
    );
    let spectrum = Registered::<Spectrum>::boxed();
    assert_eq!(
        refusal(spectrum.as_ref(), &json!({"temperature": 500.0})).0,
        "temperature"
    );
    assert_eq!(
        refusal(
            spectrum.as_ref(),
            &json!({"source": "D65", "temperature": 6500.0})
        )
        .0,
        "temperature"
    );
    assert_eq!(
        refusal(spectrum.as_ref(), &json!({"source": "sun"})).0,
        "source"
    );
    assert_eq!(
        refusal(spectrum.as_ref(), &json!({"vision": "mesopic"})).0,
        "vision"
    );
}

// ---------------------------------------------------------------------------------------------
// XYZ space

#[test]
fn the_plane_points_are_the_charts_chromaticities() {
    let algorithm = Registered::<XyzSpace>::boxed();
    let output = final_output(algorithm.as_ref(), &json!({"point": [0.2, 0.3]}));
    let vectors = output["vectors"].as_array().expect("vectors");
    let plane = output["plane"].as_array().expect("plane");
    let chart = output["chart"].as_array().expect("chart");
    assert_eq!((vectors.len(), plane.len(), chart.len()), (41, 41, 41));
    for k in 0..41 {
        let nm = 380.0 + 10.0 * k as f64;
        let v: Vec<f64> = (0..4).map(|c| vectors[k][c].as_f64().expect("n")).collect();
        let p: Vec<f64> = (0..4).map(|c| plane[k][c].as_f64().expect("n")).collect();
        assert_eq!((v[0], p[0]), (nm, nm));
        assert_eq!(v[1..], data::cmf(nm).expect("in range"));
        assert!(close(p[1] + p[2] + p[3], 1.0, 1e-12), "{nm}: {p:?}");
        // The plane point lies on the ray: a multiple of the vector.
        let t = p[2] / v[2];
        assert!(
            close(p[1], t * v[1], 1e-12) && close(p[3], t * v[3], 1e-12),
            "{nm}"
        );
        let xy = chromaticity::locus_xy(nm).expect("in range");
        assert!(
            close(p[1], xy[0], 1e-15) && close(p[2], xy[1], 1e-15),
            "{nm}"
        );
        assert_eq!(chart[k], json!([nm, p[1], p[2]]));
    }
    let point = vec3(&output["point"]);
    assert!(close(point[0] + point[1] + point[2], 1.0, 1e-15));
    assert_eq!([point[0], point[1]], [0.2, 0.3]);
    // The scene is in space, with the plane as a face once it is drawn.
    let mut run = start(algorithm.as_ref(), &json!({}));
    run.seek(41);
    let scene = run.scene();
    let space = scene.space.as_ref().expect("a scene in space");
    assert!(
        !space
            .shapes
            .iter()
            .any(|s| matches!(s, stepwise_core::Shape3::Polygon { .. }))
    );
    run.seek(42);
    let space = run.scene().space.expect("a scene in space");
    assert!(
        space
            .shapes
            .iter()
            .any(|s| matches!(s, stepwise_core::Shape3::Polygon { .. }))
    );
    assert!(
        final_output(algorithm.as_ref(), &json!({}))
            .get("point")
            .is_none()
    );
    assert_eq!(
        refusal(algorithm.as_ref(), &json!({"point": [0.8, 0.5]})).0,
        "point"
    );
}

#[test]
fn the_spectrum_plots_its_curves_on_a_panel() {
    use stepwise_algorithms::color::spectrum::Spectrum;
    use stepwise_core::{AlgorithmSpec, Panel, Registered};
    let mut run = Registered::<Spectrum>::run(Spectrum::example_input()).expect("valid");
    run.seek(run.total_steps() / 2);
    let scene = run.scene();
    // The curves are stored once, as a plot panel; the main panel is left empty.
    assert!(scene.main_is_empty());
    let plots: Vec<_> = scene
        .panels
        .iter()
        .filter_map(|panel| match panel {
            Panel::Plot(plot) => Some(plot.clone()),
            _ => None,
        })
        .collect();
    assert_eq!(plots.len(), 1);
    assert!(
        scene
            .panels
            .iter()
            .any(|p| matches!(p, Panel::Scene(chart) if !chart.shapes.is_empty())),
        "the chart panel"
    );
    let names: Vec<&str> = plots[0].series.iter().map(|s| s.name.as_str()).collect();
    assert!(
        names.contains(&"V(λ) photopic") && names.contains(&"Φe(λ) / max"),
        "{names:?}"
    );
    let photopic = &plots[0].series[0];
    let peak = photopic
        .points
        .iter()
        .max_by(|a, b| a[1].total_cmp(&b[1]))
        .expect("points");
    assert!(
        (peak[0] - 555.0).abs() <= 2.0 && (peak[1] - 1.0).abs() < 1e-3,
        "{peak:?}"
    );
    assert!(
        plots[0].series.iter().any(|s| s.filled),
        "the integral so far is filled"
    );
}

/// Every polygon filled in a colour shown as itself, in the scene and its panels.
fn shown_colours(scene: &stepwise_core::Scene) -> Vec<[u8; 3]> {
    let mut colours = Vec::new();
    let mut scenes = vec![scene];
    while let Some(scene) = scenes.pop() {
        for shape in &scene.shapes {
            if let stepwise_core::Shape::Polygon {
                role: stepwise_core::Role::Rgb(rgb),
                ..
            } = shape
            {
                colours.push(*rgb);
            }
        }
        for panel in &scene.panels {
            if let stepwise_core::Panel::Scene(inner) = panel {
                scenes.push(inner);
            }
        }
    }
    colours
}

/// The conversions show their colours as colour: RGB to HSV a swatch of the input from step 0,
/// then of its hue at full saturation and value and of its value as a grey; HSV to RGB a swatch
/// of the input, and at the end one of the output, the same colour.
#[test]
fn the_hsv_conversions_show_swatches_of_their_colours() {
    let algorithm = stepwise_algorithms::find("color.rgb_to_hsv").expect("registered");
    let mut run = algorithm
        .start(&json!({"rgb": [1.0, 0.6, 0.2]}))
        .expect("valid");
    assert_eq!(shown_colours(&run.scene()), [[255, 153, 51]]);
    run.seek(run.total_steps());
    let mut end = shown_colours(&run.scene());
    end.sort_unstable();
    // Hue 30 degrees at full saturation and value is (1, 0.5, 0); the value 1 is white.
    assert_eq!(end, [[255, 128, 0], [255, 153, 51], [255, 255, 255]]);

    let algorithm = stepwise_algorithms::find("color.hsv_to_rgb").expect("registered");
    let mut run = algorithm
        .start(&json!({"hsv": [200.0, 0.5, 0.8]}))
        .expect("valid");
    let input = shown_colours(&run.scene());
    assert_eq!(input.len(), 1);
    run.seek(run.total_steps());
    let end = shown_colours(&run.scene());
    assert_eq!(end.len(), 2);
    assert_eq!(end[0], end[1], "the output is the input's colour");
    // (200°, 0.5, 0.8): rgb (0.4, 0.667, 0.8).
    assert_eq!(end[0], [102, 170, 204]);
}

/// The CIE chart names its gamut triangles: once drawn, each has its name in the legend, in the
/// triangle's colour.
#[test]
fn the_cie_chart_names_its_gamuts() {
    let algorithm = stepwise_algorithms::find("color.cie_chart").expect("registered");
    let mut run = algorithm
        .start(&algorithm.example_input())
        .expect("example");
    run.seek(run.total_steps());
    let scene = run.scene();
    for name in [
        "sRGB",
        "NTSC",
        "short-persistence phosphors",
        "long-persistence phosphors",
    ] {
        assert!(
            scene.shapes.iter().any(|shape| matches!(shape,
                stepwise_core::Shape::Text { text, role, .. }
                    if text == name && *role != stepwise_core::Role::Label)),
            "{name} is not in the legend"
        );
    }
}
