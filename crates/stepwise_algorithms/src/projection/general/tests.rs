//! Tests against the line-plane intersection computed from its definition, the script's tables
//! and worked examples (corrected), vanishing points as limits, and the input contract.

#![allow(clippy::float_cmp, reason = "the values compared are exact in binary")]

use super::*;
use crate::testing::Rng;

fn final_output(text: &str) -> Value {
    let algorithm = crate::find("projection.general").expect("registered");
    let mut run = algorithm.start_text(text).expect("valid input");
    run.seek(run.total_steps());
    run.output()
}

fn output_of(input: &GeneralInput) -> Value {
    final_output(&serde_json::to_string(input).expect("serializes"))
}

fn point(value: &Value) -> DVec3 {
    DVec3::new(
        value[0].as_f64().expect("x"),
        value[1].as_f64().expect("y"),
        value[2].as_f64().expect("z"),
    )
}

#[test]
fn random_projections_meet_the_plane_where_the_projector_does() {
    let mut rng = Rng(0x853c_49e6_748f_ea9b);
    for _ in 0..300 {
        let zp = rng.real(-5.0, 5.0);
        let q = (rng.real(0.0, 1.0) < 0.7).then(|| rng.real(0.5, 10.0));
        let mut direction = rng.vector_in(-2.0, 2.0);
        if direction[2].abs() < 0.2 {
            direction[2] = 1.0;
        }
        let points: Vec<[f64; 3]> = (0..4).map(|_| rng.vector_in(-6.0, 6.0)).collect();
        let input = GeneralInput {
            zp,
            q,
            direction,
            points: points.clone(),
            cube: None,
        };
        let output = output_of(&input);
        // The reference: the line through P and the COP (or along d) cut with z = zp, by
        // glam and the definition, independent of M.
        let d = DVec3::from_array(direction).normalize();
        let cop = q.map(|q| DVec3::new(0.0, 0.0, zp) + d * q);
        for (p, got) in points
            .iter()
            .zip(output["points"].as_array().expect("points"))
        {
            let p = DVec3::from_array(*p);
            let along = cop.map_or(d, |cop| p - cop);
            if along.z.abs() < 1e-6 {
                continue;
            }
            let s = (zp - p.z) / along.z;
            let expected = p + along * s;
            let got = point(got);
            assert!(
                (got - expected).length() < 1e-6 * (1.0 + expected.length()),
                "{input:?}: {got} vs {expected}"
            );
        }
    }
}

#[test]
fn the_script_tables_give_the_special_matrices() {
    let down = DVec3::new(0.0, 0.0, -1.0);
    let identity_xy = |rows: [[f64; 4]; 2]| rows == [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]];
    // M_ort = diag(1, 1, 0, 1) (4.4), with dz = -1 or +1.
    for dz in [-1.0, 1.0] {
        let m = general_matrix(0.0, None, DVec3::new(0.0, 0.0, dz));
        assert_eq!(m.0[2], [0.0, 0.0, 0.0, 0.0]);
        assert_eq!(m.0[3], [0.0, 0.0, 0.0, 1.0]);
        assert!(identity_xy([m.0[0], m.0[1]]));
    }
    // M_per (4.1) and M'_per (4.3) with d = 2.
    let m = general_matrix(2.0, Some(2.0), down);
    assert_eq!(m.0[2], [0.0, 0.0, 1.0, 0.0]);
    assert_eq!(m.0[3], [0.0, 0.0, 0.5, 0.0]);
    let m = general_matrix(0.0, Some(2.0), down);
    assert_eq!(m.0[2], [0.0, 0.0, 0.0, 0.0]);
    assert_eq!(m.0[3], [0.0, 0.0, 0.5, 1.0]);
    assert!(identity_xy([m.0[0], m.0[1]]));
}

#[test]
fn the_worked_example_and_the_oblique_projections() {
    // M_per with d = 2: (2, 4, 8, 1) -> (2, 4, 8, 4) -> (0.5, 1, 2).
    let output = output_of(&presets::perspective());
    assert_eq!(output["points"][0], json!([0.5, 1.0, 2.0]));
    // Cavalier and cabinet (errata #34): (0, 0, 1) goes to (l cos α, l sin α, 0), l = 1 or 1/2.
    for (input, l) in [(presets::cavalier(), 1.0), (presets::cabinet(), 0.5)] {
        let got = point(&output_of(&input)["points"][0]);
        let (sin, cos) = 30_f64.to_radians().sin_cos();
        assert!(
            (got - DVec3::new(l * cos, l * sin, 0.0)).length() < 1e-4,
            "{got}"
        );
    }
    // With the script's cavalier row dz = +1, the receding axis points the other way.
    let m = general_matrix(0.0, None, DVec3::new(0.86603, 0.5, 1.0).normalize());
    assert!(m.apply([0.0, 0.0, 1.0, 1.0])[0] < 0.0);
}

#[test]
fn the_corrected_row_2_mirrors_row_1() {
    // Errata #32: with zp ≠ 0 and dy ≠ 0 the printed zp - dy/dz would move y_p.
    let d = DVec3::new(0.3, 0.4, -1.0).normalize();
    let m = general_matrix(1.5, Some(3.0), d);
    assert!((m.0[1][3] - 1.5 * d.y / d.z).abs() < 1e-12);
    assert!((m.0[0][3] - 1.5 * d.x / d.z).abs() < 1e-12);
}

#[test]
fn a_point_in_the_cop_plane_has_no_image() {
    // COP = (0, 0, 0) for M_per with d = 2: a point with z = 0 has W = 0.
    let output = final_output(
        r#"{"zp": 2, "q": 2, "direction": [0, 0, -1], "points": [[1, 1, 0], [2, 4, 8]]}"#,
    );
    assert_eq!(output["points"], json!([null, [0.5, 1.0, 2.0]]));
}

#[test]
fn turning_the_cube_changes_the_number_of_vanishing_points() {
    let mut input = presets::two_point();
    for (turn, count) in [
        ([0.0, 0.0], 1),
        ([30.0, 0.0], 2),
        ([30.0, 20.0], 3),
        ([90.0, 0.0], 1),
    ] {
        input.cube = input.cube.map(|cube| Cube { turn, ..cube });
        let output = output_of(&input);
        let found = output["vanishing_points"]
            .as_array()
            .expect("three entries");
        assert_eq!(
            found.iter().filter(|v| !v.is_null()).count(),
            count,
            "{turn:?}"
        );
        // Each vanishing point is where the image of a far-away point along e tends.
        let cube = CubeShape::new(input.cube.as_ref().expect("a cube"));
        let m = general_matrix(2.0, Some(2.0), DVec3::new(0.0, 0.0, -1.0));
        for (e, v) in cube.directions.iter().zip(found) {
            if v.is_null() {
                assert!(e.z.abs() < 1e-12);
                continue;
            }
            let sign = if e.z > 0.0 { 1.0 } else { -1.0 };
            let far = cube.corners[0] + *e * (sign * 1e7);
            let image = homogenize(apply(&m, far, 1.0)).expect("an image");
            assert!((image - point(v)).length() < 1e-4, "{image} {v}");
        }
    }
    // A parallel projection has none.
    let output = output_of(&presets::cavalier());
    assert_eq!(output["vanishing_points"], json!([null, null, null]));
}

#[test]
fn outputs_are_null_until_computed() {
    let algorithm = crate::find("projection.general").expect("registered");
    let mut run = algorithm
        .start_text(r#"{"zp": 0, "q": null, "direction": [0, 0, 1], "points": [[1, 2, 3]]}"#)
        .expect("valid");
    assert_eq!(run.output(), json!({"matrix": null, "points": null}));
    run.seek(run.total_steps());
    assert_eq!(
        run.output(),
        json!({
            "matrix": [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]],
            "points": [[1.0, 2.0, 0.0]]
        })
    );
    let mut run = algorithm
        .start(&serde_json::to_value(presets::two_point()).expect("json"))
        .expect("valid");
    assert!(run.output()["vanishing_points"].is_null());
    run.seek(run.total_steps());
    assert_eq!(
        run.output()["vanishing_points"].as_array().map(Vec::len),
        Some(3)
    );
}

#[test]
fn bad_input_names_the_field() {
    let algorithm = crate::find("projection.general").expect("registered");
    let ok = r#""direction": [0, 0, -1], "points": [[1, 2, 3]]"#;
    for (text, field) in [
        (
            r#"{"zp": 0, "q": 2, "direction": [0, 0, 0], "points": [[1, 2, 3]]}"#.to_owned(),
            "direction",
        ),
        (
            r#"{"zp": 0, "q": 2, "direction": [1, 1, 0], "points": [[1, 2, 3]]}"#.to_owned(),
            "direction",
        ),
        (format!(r#"{{"zp": 0, "q": 0, {ok}}}"#), "q"),
        (format!(r#"{{"zp": 1e9, "q": 2, {ok}}}"#), "zp"),
        (
            r#"{"zp": 0, "q": 2, "direction": [0, 0, -1], "points": []}"#.to_owned(),
            "points",
        ),
        (
            r#"{"zp": 0, "q": 2, "direction": [0, 0, -1], "points": [[1, 2, 1e9]]}"#.to_owned(),
            "points[0][2]",
        ),
        (
            format!(r#"{{"zp": 0, "q": 2, {ok}, "cube": {{"center": [0, 0, 0], "size": -1}}}}"#),
            "cube.size",
        ),
        (
            format!(
                r#"{{"zp": 0, "q": 2, {ok}, "cube": {{"center": [0, 0, 0], "size": 1, "turn": [1e5, 0]}}}}"#
            ),
            "cube.turn[0]",
        ),
    ] {
        let error = algorithm.start_text(&text).err().expect("refused");
        assert!(
            error.to_string().contains(&format!("`{field}`")),
            "{text}: {error}"
        );
    }
}
