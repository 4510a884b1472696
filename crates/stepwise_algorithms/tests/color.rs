//! The colour chapter against its peers: Python's `colorsys` for HSV, colour-science 0.4.6 for
//! L*a*b*, L*u*v*, the calibration matrix, Planck's locus and dominant wavelengths (fixtures in
//! `tests/fixtures/`, written by `color_fixtures.py`), and the CIE's published numbers for the
//! tables.

#![allow(
    clippy::float_cmp,
    reason = "exact values are what some checks are about (h = -1, whole wavelengths)"
)]

use serde_json::{Value, json};
use stepwise_algorithms::color::calibration::{self, Calibration, calibrate};
use stepwise_algorithms::color::cie_chart::CieChart;
use stepwise_algorithms::color::hsv_to_rgb::{HsvToRgb, hsv_to_rgb};
use stepwise_algorithms::color::rgb_to_cmy::RgbToCmy;
use stepwise_algorithms::color::rgb_to_hsv::{RgbToHsv, rgb_to_hsv};
use stepwise_algorithms::color::rgb_to_yiq::{RgbToYiq, rgb_to_yiq};
use stepwise_algorithms::color::xyz_to_lab::{XyzToLab, xyz_to_lab};
use stepwise_algorithms::color::xyz_to_luv::{XyzToLuv, xyz_to_luv};
use stepwise_algorithms::color::{
    CIE_EPSILON, D65_WHITE_XYZ, Formula, chromaticity, data, lightness,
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
        assert_eq!(algorithm.meta().chapter, "2 Light and colour");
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
            assert!(!flat.shapes.is_empty(), "{id} step {step}");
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
