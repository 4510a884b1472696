//! Tests against glam's look-at matrix, the errata's worked example, the canonical volume's
//! corners, and the input contract.

#![allow(clippy::float_cmp, reason = "the values compared are exact in binary")]

use super::*;
use crate::testing::Rng;
use glam::{DMat4, DVec4};
use serde_json::json;

fn final_output(input: &ViewInput) -> Value {
    let algorithm = crate::find("projection.view").expect("registered");
    let json = serde_json::to_value(input).expect("serializes");
    let mut run = algorithm.start(&json).expect("valid input");
    run.seek(run.total_steps());
    run.output()
}

fn matrix_of(value: &Value) -> DMat4 {
    let rows: Vec<[f64; 4]> = serde_json::from_value(value.clone()).expect("4 rows");
    DMat4::from(Matrix([rows[0], rows[1], rows[2], rows[3]]))
}

#[test]
fn random_cameras_agree_with_glam_look_at() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let flip = DMat4::from_diagonal(DVec4::new(1.0, 1.0, -1.0, 1.0));
    for _ in 0..300 {
        let eye = DVec3::from_array(rng.vector_in(-20.0, 20.0));
        let look = DVec3::from_array(rng.vector_in(-3.0, 3.0));
        let up = DVec3::from_array(rng.vector_in(-3.0, 3.0));
        if look.length() < 0.1
            || up.length() < 0.1
            || look.normalize().cross(up.normalize()).length() < 0.05
        {
            continue;
        }
        let input = ViewInput {
            eye: eye.to_array(),
            look: look.to_array(),
            up: up.to_array(),
            points: vec![
                (eye + look).to_array(),
                (eye + up).to_array(),
                rng.vector_in(-9.0, 9.0),
            ],
            near: None,
            far: None,
            fov: None,
        };
        let output = final_output(&input);
        let m = matrix_of(&output["matrix"]);
        // glam's look_at_rh looks along -z; flipping z gives the left-handed camera.
        let expected = flip * DMat4::look_at_rh(eye, eye + look, up);
        assert!(m.abs_diff_eq(expected, 1e-9), "{m} vs {expected}");
        // The rotation part is orthonormal with determinant +1 before the flip.
        let rotation = glam::DMat3::from_mat4(flip * m);
        assert!((rotation * rotation.transpose()).abs_diff_eq(glam::DMat3::IDENTITY, 1e-9));
        assert!((rotation.determinant() - 1.0).abs() < 1e-9);
        // The eye to the origin, eye + look to (0, 0, |look|), up into the y-z plane, y > 0.
        assert!(m.transform_point3(eye).length() < 1e-9);
        let ahead = m.transform_point3(eye + look);
        assert!((ahead - DVec3::new(0.0, 0.0, look.length())).length() < 1e-9);
        let up_seen = m.transform_vector3(up);
        assert!(up_seen.x.abs() < 1e-9 && up_seen.y > 0.0, "{up_seen}");
        let points = output["points"].as_array().expect("points");
        for (p, got) in input.points.iter().zip(points) {
            let want = expected.transform_point3(DVec3::from_array(*p));
            let got = DVec3::new(
                got[0].as_f64().expect("x"),
                got[1].as_f64().expect("y"),
                got[2].as_f64().expect("z"),
            );
            assert!((got - want).length() < 1e-9);
        }
    }
}

#[test]
fn the_errata_worked_example() {
    let output = final_output(&presets::worked_example());
    let expected = [
        [0.8594, -0.2181, 0.4624, -4.2098],
        [0.2549, 0.9668, -0.0176, -1.6610],
        [0.4432, -0.1330, -0.8865, 2.3492],
        [0.0, 0.0, 0.0, 1.0],
    ];
    for (i, row) in expected.iter().enumerate() {
        for (j, want) in row.iter().enumerate() {
            let got = output["matrix"][i][j].as_f64().expect("entry");
            assert!((got - want).abs() < 5e-5, "({i}, {j}): {got} vs {want}");
        }
    }
    // eye + look = (4, 0.7, 2) lies at depth |look| = 2.2561 straight ahead.
    let ahead = &output["points"][0];
    assert!(ahead[0].as_f64().expect("x").abs() < 1e-12);
    assert!(ahead[1].as_f64().expect("y").abs() < 1e-12);
    assert!((ahead[2].as_f64().expect("z") - 2.2561).abs() < 5e-5);
    // The script's h_y = up / |up| is not perpendicular to h_z here (errata #37).
    let up = DVec3::new(0.2, 1.0, 0.1);
    let [hz, _, hy] = camera_axes(DVec3::new(1.0, -0.3, -2.0), up);
    assert!((dot(up / up.length(), hz) - 0.130).abs() < 1e-3);
    assert!(dot(hy, hz).abs() < 1e-12);
}

#[test]
fn looking_down_minus_z_is_the_flip() {
    let output = final_output(&presets::down_z());
    assert_eq!(
        output["matrix"],
        json!([
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, -1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0]
        ])
    );
    assert_eq!(output["points"][0], json!([1.0, 1.0, 5.0]));
}

#[test]
fn the_normalizing_transform_maps_the_frustum_onto_the_canonical_volume() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    for _ in 0..100 {
        let near = rng.real(0.1, 5.0);
        let far = near + rng.real(0.1, 50.0);
        let fov = rng.real(5.0, 170.0);
        let n = DMat4::from(normalizing(far, fov));
        let t = (fov / 2.0).to_radians().tan();
        let zmin = -near / far;
        for (distance, z) in [(near, zmin), (far, -1.0)] {
            for (sx, sy) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                // A corner of the frustum in the left-handed camera (looking along +z) ...
                let corner = DVec3::new(sx * distance * t, sy * distance * t, distance);
                // ... and the canonical volume's corner: x, y = ±(-z) on z = zmin or -1.
                let want = DVec3::new(-sx * z, -sy * z, z);
                let got = n.transform_point3(corner);
                assert!((got - want).length() < 1e-9, "{got} vs {want}");
            }
        }
    }
}

#[test]
fn outputs_are_null_until_computed() {
    let algorithm = crate::find("projection.view").expect("registered");
    let mut run = algorithm
        .start_text(
            r#"{"eye": [0, 0, 5], "look": [0, 0, -1], "up": [0, 1, 0], "points": [[1, 2, 0]]}"#,
        )
        .expect("valid");
    assert_eq!(run.output(), json!({"matrix": null, "points": null}));
    run.seek(run.total_steps());
    assert_eq!(
        run.output(),
        json!({
            "matrix": [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, -1.0, 5.0], [0.0, 0.0, 0.0, 1.0]],
            "points": [[1.0, 2.0, 5.0]]
        })
    );
}

#[test]
fn the_view_volume_fields_leave_the_output_alone() {
    let mut input = presets::worked_example();
    let plain = final_output(&input);
    input.near = Some(0.5);
    input.far = Some(30.0);
    input.fov = Some(90.0);
    assert_eq!(final_output(&input), plain);
}

#[test]
fn bad_input_names_the_field() {
    let algorithm = crate::find("projection.view").expect("registered");
    let base = r#""eye": [0, 0, 0], "points": [[1, 2, 3]]"#;
    for (text, field) in [
        (
            format!(r#"{{{base}, "look": [0, 0, 0], "up": [0, 1, 0]}}"#),
            "look",
        ),
        (
            format!(r#"{{{base}, "look": [0, 0, -1], "up": [0, 0, 0]}}"#),
            "up",
        ),
        (
            format!(r#"{{{base}, "look": [0, 0, -1], "up": [0, 0, 2]}}"#),
            "up",
        ),
        (
            format!(r#"{{{base}, "look": [0, 0, -1], "up": [0, 1e9, 0]}}"#),
            "up[1]",
        ),
        (
            r#"{"eye": [0, 0, 0], "look": [0, 0, -1], "up": [0, 1, 0], "points": []}"#.to_owned(),
            "points",
        ),
        (
            format!(r#"{{{base}, "look": [0, 0, -1], "up": [0, 1, 0], "near": 0}}"#),
            "near",
        ),
        (
            format!(r#"{{{base}, "look": [0, 0, -1], "up": [0, 1, 0], "near": 20}}"#),
            "near",
        ),
        (
            format!(r#"{{{base}, "look": [0, 0, -1], "up": [0, 1, 0], "far": 0.5}}"#),
            "far",
        ),
        (
            format!(r#"{{{base}, "look": [0, 0, -1], "up": [0, 1, 0], "fov": 180}}"#),
            "fov",
        ),
    ] {
        let error = algorithm.start_text(&text).err().expect("refused");
        assert!(
            error.to_string().contains(&format!("`{field}`")),
            "{text}: {error}"
        );
    }
}
