//! The algorithm against glam, Rodrigues' formula and the script's checks.

use super::*;
use crate::testing::Rng;
use glam::{DMat3, DQuat, DVec3};
use serde_json::json;
use stepwise_core::Stepper;

use super::algebra::Quaternion;
use crate::transform::matrix::Matrix;

impl Rng {
    fn rotations(&mut self) -> Vec<Rotation> {
        let count = 1 + (self.bits() % 5) as usize;
        (0..count)
            .map(|_| Rotation {
                axis: self.vector(3.0),
                deg: self.real(-400.0, 400.0),
            })
            .collect()
    }
}

fn start(input: &QuaternionInput) -> Box<dyn stepwise_core::Run> {
    let algorithm = crate::find("quaternion.rotate").expect("registered");
    let json = serde_json::to_value(input).expect("serializes");
    algorithm.start(&json).expect("valid input")
}

fn final_output(input: &QuaternionInput) -> Value {
    let mut run = start(input);
    run.seek(run.total_steps());
    run.output()
}

fn triple(value: &Value) -> DVec3 {
    let a = value.as_array().expect("three numbers");
    DVec3::new(
        a[0].as_f64().expect("x"),
        a[1].as_f64().expect("y"),
        a[2].as_f64().expect("z"),
    )
}

fn quat(value: &Value) -> DQuat {
    let a: Vec<f64> = value
        .as_array()
        .expect("four numbers")
        .iter()
        .map(|v| v.as_f64().expect("a number"))
        .collect();
    DQuat::from_xyzw(a[1], a[2], a[3], a[0])
}

fn matrix(value: &Value) -> Matrix<3> {
    let rows = value.as_array().expect("rows");
    Matrix([0, 1, 2].map(|i| [0, 1, 2].map(|j| rows[i][j].as_f64().expect("a number"))))
}

fn glam_quat(rotation: &Rotation) -> DQuat {
    DQuat::from_axis_angle(
        DVec3::from_array(rotation.axis).normalize(),
        rotation.deg.to_radians(),
    )
}

/// Rodrigues' formula: v cos θ + (n × v) sin θ + n (n · v)(1 - cos θ).
fn rodrigues(rotation: &Rotation, v: DVec3) -> DVec3 {
    let n = DVec3::from_array(rotation.axis).normalize();
    let (s, c) = rotation.deg.to_radians().sin_cos();
    v * c + n.cross(v) * s + n * n.dot(v) * (1.0 - c)
}

/// q equals `reference` or its negative (both are the same rotation).
fn same_rotation(q: DQuat, reference: DQuat) -> bool {
    q.abs_diff_eq(reference, 1e-9) || q.abs_diff_eq(-reference, 1e-9)
}

#[test]
fn random_rotations_agree_with_glam_and_rodrigues_applied_in_order() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for _ in 0..200 {
        let rotations = rng.rotations();
        let input = QuaternionInput {
            rotations: Rotations(rotations.clone()),
            point: rng.vector(5.0),
            translations: None,
        };
        let output = final_output(&input);
        // q = q_k ··· q_1: each later rotation multiplies from the left.
        let product = rotations
            .iter()
            .fold(DQuat::IDENTITY, |q, r| glam_quat(r) * q);
        let q = quat(&output["q"]);
        assert!(
            same_rotation(q, product),
            "{rotations:?}: {q:?} {product:?}"
        );
        let by_rodrigues = rotations
            .iter()
            .fold(DVec3::from_array(input.point), |v, r| rodrigues(r, v));
        let by_glam = rotations
            .iter()
            .fold(DVec3::from_array(input.point), |v, r| glam_quat(r) * v);
        let point = triple(&output["point"]);
        assert!((point - by_rodrigues).length() < 1e-9, "{rotations:?}");
        assert!((point - by_glam).length() < 1e-9);
        assert!(
            matrix(&output["matrix"]).approx_eq(&Matrix::from(DMat3::from_quat(product)), 1e-9)
        );
    }
}

#[test]
fn every_step_is_consistent() {
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    for round in 0..40 {
        let rotations = rng.rotations();
        let translations = (round % 2 == 0)
            .then(|| Translations((0..rotations.len()).map(|_| rng.vector(4.0)).collect()));
        let input = QuaternionInput {
            rotations: Rotations(rotations),
            point: rng.vector(5.0),
            translations,
        };
        let stepper = run(&input);
        let mut at = stepper.clone();
        loop {
            let st = at.state();
            // Every product being formed has its terms adding up to the product of its factors.
            if let Some(forming) = &st.forming {
                let t = &forming.terms;
                let reference = DQuat::from_xyzw(t.left.x, t.left.y, t.left.z, t.left.w)
                    * DQuat::from_xyzw(t.right.x, t.right.y, t.right.z, t.right.w);
                let product = t.product();
                let got = DQuat::from_xyzw(product.x, product.y, product.z, product.w);
                assert!(got.abs_diff_eq(reference, 1e-9));
            }
            let _ = at.tables();
            let _ = at.scene(&[]);
            if at.step(&mut Vec::new()).is_none() {
                break;
            }
        }
        let st = stepper.last();
        let qpq = st.qpq.expect("q p q*");
        assert!(qpq.w.abs() < 1e-9, "the real part of q p q* is 0");
        let terms = st.terms.expect("(3.50)");
        let sum =
            DVec3::from_array(terms[0]) + DVec3::from_array(terms[1]) + DVec3::from_array(terms[2]);
        assert!((sum - DVec3::from_array(qpq.vector())).length() < 1e-9);
        let image = DVec3::from_array(st.image.expect("P'"));
        assert!((DVec3::from_array(st.applied.expect("R v")) - image).length() < 1e-9);
        assert!(st.returned);
        assert!((st.q.norm() - 1.0).abs() < 1e-12);
    }
}

#[test]
fn q_and_minus_q_give_the_same_point() {
    let plus = final_output(&presets::quarter_turn_about_z());
    let minus = final_output(&presets::minus_q());
    let (q, q_minus) = (quat(&plus["q"]), quat(&minus["q"]));
    assert!(q.abs_diff_eq(-q_minus, 1e-12), "{q:?} {q_minus:?}");
    assert_eq!(plus["point"], minus["point"]);
    assert_eq!(plus["matrix"], minus["matrix"]);
    // And for random rotations, directly.
    let mut rng = Rng(7);
    for _ in 0..100 {
        let q = Quaternion::rotation(
            algebra::scale(1.0 / 2.0_f64.sqrt(), [1.0, 1.0, 0.0]),
            rng.real(-360.0, 360.0),
        );
        let v = rng.vector(5.0);
        let (a, b) = (q.rotate(v), q.neg().rotate(v));
        assert!((DVec3::from_array(a) - DVec3::from_array(b)).length() < 1e-12);
        assert!(q.matrix().approx_eq(&q.neg().matrix(), 1e-15));
    }
}

#[test]
fn the_script_checks() {
    // q = cos 45° + sin 45° k takes (1, 0, 0) to (0, 1, 0) (3.5.3).
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let output = final_output(&presets::quarter_turn_about_z());
    assert!(quat(&output["q"]).abs_diff_eq(DQuat::from_xyzw(0.0, 0.0, h, h), 1e-15));
    assert_eq!(
        output["matrix"],
        json!([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    );
    assert_eq!(output["point"], json!([0.0, 1.0, 0.0]));
    assert_eq!(
        output.as_object().map(serde_json::Map::len),
        Some(3),
        "{output}"
    );
    // 120° about (1, 1, 1) cycles the axes: x to y, y to z, z to x.
    let output = final_output(&presets::about_the_diagonal());
    assert_eq!(output["point"], json!([0.0, 1.0, 0.0]));
    assert_eq!(
        output["matrix"],
        json!([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    );
    assert!(quat(&output["q"]).abs_diff_eq(DQuat::from_xyzw(0.5, 0.5, 0.5, 0.5), 1e-15));
}

#[test]
fn two_rotations_do_not_commute_and_the_narration_says_so() {
    let input = presets::two_rotations();
    let output = final_output(&input);
    // R_y(90°) R_x(90°) takes (1, 2, 0) via (1, 0, 2) to (2, 0, -1).
    assert_eq!(output["point"], json!([2.0, 0.0, -1.0]));
    let run = start(&input);
    let events = run.events();
    let concat = events
        .iter()
        .map(|event| &event.narration)
        .find(|n| n.contains("The other order"))
        .expect("the reverse order is compared");
    // The reverse order q_1 q_2 takes (1, 2, 0) via (0, 2, -1) to (0, 1, 2).
    assert!(concat.contains("does not commute"), "{concat}");
    assert!(concat.contains("(0, 1, 2)"), "{concat}");
}

/// The camera path as the module documents it: `M = M_1 · M_2 ··· M_k` with "·" the
/// composition of the maps `p ↦ q_i p q*_i + t_i`, so the last step acts on the point first.
fn compose_maps(rotations: &[Rotation], translations: &[[f64; 3]], p: DVec3) -> DVec3 {
    rotations
        .iter()
        .zip(translations)
        .rev()
        .fold(p, |v, (r, t)| glam_quat(r) * v + DVec3::from_array(*t))
}

#[test]
fn a_camera_path_composes_its_maps_with_the_last_step_acting_first() {
    let mut rng = Rng(0xdead_beef_cafe_f00d);
    for _ in 0..200 {
        let rotations = rng.rotations();
        let translations: Vec<[f64; 3]> = (0..rotations.len()).map(|_| rng.vector(4.0)).collect();
        let input = QuaternionInput {
            rotations: Rotations(rotations.clone()),
            point: rng.vector(5.0),
            translations: Some(Translations(translations.clone())),
        };
        let output = final_output(&input);
        let want = compose_maps(&rotations, &translations, DVec3::from_array(input.point));
        assert!((triple(&output["point"]) - want).length() < 1e-9);
        // t is where the last camera frame's origin lies, and q = q_1 q_2 ··· q_k.
        let origin = compose_maps(&rotations, &translations, DVec3::ZERO);
        assert!((triple(&output["t"]) - origin).length() < 1e-9);
        let product = rotations
            .iter()
            .fold(DQuat::IDENTITY, |q, r| q * glam_quat(r));
        assert!(same_rotation(quat(&output["q"]), product));
        assert!(
            matrix(&output["matrix"]).approx_eq(&Matrix::from(DMat3::from_quat(product)), 1e-9)
        );
        // Every frame of the path is M_1 ··· M_i: its origin and its axes.
        let st = run(&input).last().clone();
        for (i, frame) in st.frames.iter().enumerate() {
            let (r, t) = (&rotations[..=i], &translations[..=i]);
            let at = compose_maps(r, t, DVec3::ZERO);
            assert!((DVec3::from_array(frame.t) - at).length() < 1e-9);
            let x_tip = compose_maps(r, t, DVec3::X) - at;
            assert!((DVec3::from_array(frame.r.rotate([1.0, 0.0, 0.0])) - x_tip).length() < 1e-9);
        }
    }
}

#[test]
fn zero_translations_turn_about_the_moving_axes() {
    // With a path the rotations multiply on the right (the camera's own axes), so zero
    // translations give the reverse order of the plain concatenation.
    let mut plain = presets::two_rotations();
    let plain_q = quat(&final_output(&plain)["q"]);
    plain.translations = Some(Translations(vec![[0.0; 3]; 2]));
    let path_q = quat(&final_output(&plain)["q"]);
    let (q1, q2) = (
        glam_quat(&plain.rotations.0[0]),
        glam_quat(&plain.rotations.0[1]),
    );
    assert!(same_rotation(plain_q, q2 * q1));
    assert!(same_rotation(path_q, q1 * q2));
    assert!(!same_rotation(plain_q, path_q));
}

#[test]
fn the_camera_path_preset() {
    let input = presets::camera_path();
    let output = final_output(&input);
    let translations = &input.translations.as_ref().expect("a path").0;
    let want = compose_maps(
        &input.rotations.0,
        translations,
        DVec3::from_array(input.point),
    );
    assert!((triple(&output["point"]) - want).length() < 1e-9);
    assert_eq!(
        output.as_object().map(serde_json::Map::len),
        Some(4),
        "q, matrix, point and t: {output}"
    );
}

#[test]
fn outputs_are_null_until_computed() {
    let algorithm = crate::find("quaternion.rotate").expect("registered");
    let mut run = algorithm
        .start_text(r#"{"rotations": [{"axis": [0, 0, 2], "deg": 90}], "point": [1, 0, 0]}"#)
        .expect("valid");
    assert_eq!(
        run.output(),
        json!({"q": null, "matrix": null, "point": null})
    );
    run.seek(run.total_steps());
    assert_eq!(run.output()["point"], json!([0.0, 1.0, 0.0]));
    let mut run = algorithm
        .start_text(
            r#"{"rotations": [{"axis": [0, 0, 1], "deg": 90}], "point": [1, 0, 0], "translations": [[1, 2, 3]]}"#,
        )
        .expect("valid");
    assert_eq!(
        run.output(),
        json!({"q": null, "matrix": null, "point": null, "t": null})
    );
    run.seek(run.total_steps());
    assert_eq!(run.output()["point"], json!([1.0, 3.0, 3.0]));
    assert_eq!(run.output()["t"], json!([1.0, 2.0, 3.0]));
}

#[test]
fn bad_input_names_the_field() {
    let algorithm = crate::find("quaternion.rotate").expect("registered");
    for (text, field) in [
        (r#"{"rotations": [], "point": [1, 0, 0]}"#, "rotations"),
        (
            r#"{"rotations": [{"axis": [0, 0, 1], "deg": 9}, {"axis": [0, 0, 0], "deg": 90}], "point": [1, 0, 0]}"#,
            "rotations[1].axis",
        ),
        (
            r#"{"rotations": [{"axis": [0, 1e9, 1], "deg": 90}], "point": [1, 0, 0]}"#,
            "rotations[0].axis[1]",
        ),
        (
            r#"{"rotations": [{"axis": [0, 0, 1], "deg": 1e6}], "point": [1, 0, 0]}"#,
            "rotations[0].deg",
        ),
        (
            r#"{"rotations": [{"axis": [0, 0, 1], "deg": 9}], "point": [1, 0, 1e5]}"#,
            "point[2]",
        ),
        (
            r#"{"rotations": [{"axis": [0, 0, 1], "deg": 9}], "point": [1, 0, 0], "translations": []}"#,
            "translations",
        ),
        (
            r#"{"rotations": [{"axis": [0, 0, 1], "deg": 9}], "point": [1, 0, 0], "translations": [[0, -1e7, 0]]}"#,
            "translations[0][1]",
        ),
    ] {
        let Err(error) = algorithm.start_text(text) else {
            panic!("{text} is refused")
        };
        assert!(
            error.to_string().contains(&format!("`{field}`")),
            "{text}: {error}"
        );
    }
    // NaN cannot be written in JSON; built directly it is refused by name too.
    let mut input = presets::two_rotations();
    input.rotations.0[1].axis[0] = f64::NAN;
    let error = input.validated().expect_err("refused");
    assert!(
        error.to_string().contains("`rotations[1].axis[0]`"),
        "{error}"
    );
    input.rotations.0[1].axis[0] = 1.0;
    input.rotations.0[0].deg = f64::NAN;
    let error = input.validated().expect_err("refused");
    assert!(error.to_string().contains("`rotations[0].deg`"), "{error}");
    input.rotations.0 = vec![input.rotations.0[0]; MAX_OPS + 1];
    let error = input.validated().expect_err("refused");
    assert!(error.to_string().contains("`rotations`"), "{error}");
}

#[test]
fn the_text_forms_round_trip_and_refuse_bad_lines() {
    let rotations = Rotations(vec![
        Rotation {
            axis: [1.0, -2.5, 0.0],
            deg: 120.0,
        },
        Rotation {
            axis: [0.0, 0.0, 1.0],
            deg: -45.5,
        },
    ]);
    let lines = rotations.lines();
    assert_eq!(lines[0], "axis 1 -2.5 0 deg 120");
    let mut back = Rotations::default();
    let borrowed: Vec<&str> = lines.iter().map(String::as_str).collect();
    back.set_lines(&borrowed).expect("reads");
    assert_eq!(back, rotations);
    let translations = Translations(vec![[1.0, 0.5, -3.0]]);
    let lines = translations.lines();
    assert_eq!(lines, ["move 1 0.5 -3"]);
    let mut back = Translations::default();
    back.set_lines(&["move 1 0.5 -3"]).expect("reads");
    assert_eq!(back, translations);
    for line in [
        "axis 0 0 1",
        "axis 0 0 deg 90",
        "90 about 0 0 1",
        "axis 0 0 1 deg NaN",
        "axis 0 0 1 deg 90 9",
    ] {
        assert!(line.parse::<Rotation>().is_err(), "{line}");
    }
    assert!(Translations::default().set_lines(&["move 1 2"]).is_err());
}
