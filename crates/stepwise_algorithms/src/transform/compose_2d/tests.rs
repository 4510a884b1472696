//! The composition against glam, the script's examples, and the input contract.

#![allow(clippy::float_cmp, reason = "the values compared are exact in binary")]

use super::*;
use crate::testing::Rng;
use glam::{DMat3, DVec2 as V};
use serde_json::json;
use stepwise_core::Stepper;

impl Rng {
    fn op2d(&mut self) -> Op2d {
        let about = |rng: &mut Self| {
            rng.bits()
                .is_multiple_of(2)
                .then(|| [rng.real(-5.0, 5.0), rng.real(-5.0, 5.0)])
        };
        match self.bits() % 5 {
            0 => Op2d::Translate([self.real(-5.0, 5.0), self.real(-5.0, 5.0)]),
            1 => Op2d::Scale {
                factors: [self.real(-3.0, 3.0), self.real(-3.0, 3.0)],
                about: about(self),
            },
            2 => Op2d::Rotate {
                degrees: self.real(-360.0, 360.0),
                about: about(self),
            },
            3 => Op2d::ShearX(self.real(-2.0, 2.0)),
            _ => Op2d::ShearY(self.real(-2.0, 2.0)),
        }
    }
}

/// The operation as glam builds it, independently of `Op2d::matrix`.
fn glam_matrix(op: &Op2d) -> DMat3 {
    let around = |m: DMat3, about: Option<[f64; 2]>| match about {
        Some(p) => {
            DMat3::from_translation(V::from_array(p))
                * m
                * DMat3::from_translation(-V::from_array(p))
        }
        None => m,
    };
    match *op {
        Op2d::Translate(t) => DMat3::from_translation(V::from_array(t)),
        Op2d::Scale { factors, about } => around(DMat3::from_scale(V::from_array(factors)), about),
        Op2d::Rotate { degrees, about } => around(DMat3::from_angle(degrees.to_radians()), about),
        // glam's columns: x' = x + a y puts a in column 1, row 0.
        Op2d::ShearX(a) => DMat3::from_cols_array(&[1.0, 0.0, 0.0, a, 1.0, 0.0, 0.0, 0.0, 1.0]),
        Op2d::ShearY(b) => DMat3::from_cols_array(&[1.0, b, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]),
    }
}

fn final_output(input: &Compose2dInput) -> Value {
    crate::testing::output_at_end("transform.compose_2d", input)
}

#[test]
fn random_compositions_agree_with_glam_and_every_entry_is_its_product() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for _ in 0..300 {
        let count = 1 + (rng.bits() % 6) as usize;
        let ops: Vec<Op2d> = (0..count).map(|_| rng.op2d()).collect();
        let by_glam = ops
            .iter()
            .fold(DMat3::IDENTITY, |m, op| glam_matrix(op) * m);
        let m = compose(&ops);
        assert!(m.approx_eq(&Matrix::from(by_glam), 1e-9), "{ops:?}");
        let input = Compose2dInput {
            shape: vec![[1.0, 2.0], [-3.0, 0.5], [4.0, -1.0]],
            ops: Ops2d(ops.clone()),
        };
        let stepper = run(&input);
        // Every partial product's entries are those of the finished product.
        for step in 0..=stepper.len() {
            let mut at = stepper.clone();
            for _ in 0..step {
                at.step(&mut Vec::new());
            }
            if let Some(partial) = &at.state().composition.partial {
                let full = partial.left.mul(&partial.right);
                for (i, row) in partial.entries.iter().enumerate() {
                    for (j, entry) in row.iter().enumerate() {
                        if let Some(value) = entry {
                            assert!((value - full.0[i][j]).abs() < 1e-9);
                        }
                    }
                }
            }
        }
        let output = final_output(&input);
        for (vertex, moved) in input
            .shape
            .iter()
            .zip(output["shape"].as_array().expect("shape"))
        {
            let expected = by_glam.transform_point2(V::from_array(*vertex));
            let got = V::new(moved[0].as_f64().expect("x"), moved[1].as_f64().expect("y"));
            assert!((got - expected).length() < 1e-9, "{ops:?}");
        }
    }
}

#[test]
fn the_script_rotation_about_p1() {
    // 3.2.7 with P1 = (2, 1) and θ = 90°: M = [0 -1 3; 1 0 -1; 0 0 1], and (3, 1) goes to (2, 2).
    let output = final_output(&presets::rotation_about_p1());
    assert_eq!(
        output["matrix"],
        json!([[0.0, -1.0, 3.0], [1.0, 0.0, -1.0], [0.0, 0.0, 1.0]])
    );
    assert_eq!(output["shape"][1], json!([2.0, 4.0]));
    let one = Op2d::Rotate {
        degrees: 90.0,
        about: Some([2.0, 1.0]),
    };
    assert_eq!(
        one.matrix().apply([3.0, 1.0, 1.0]).map(clean),
        [2.0, 2.0, 1.0]
    );
}

#[test]
fn the_script_square_turned_then_stretched() {
    // 3.2.4: S(2, 1) · R(45°) takes the unit square to a parallelogram.
    let output = final_output(&presets::rotate_then_scale());
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let expected = [[0.0, 0.0], [2.0 * h, h], [0.0, 2.0 * h], [-2.0 * h, h]];
    for (got, want) in output["shape"]
        .as_array()
        .expect("shape")
        .iter()
        .zip(expected)
    {
        assert!((got[0].as_f64().expect("x") - want[0]).abs() < 1e-12);
        assert!((got[1].as_f64().expect("y") - want[1]).abs() < 1e-12);
    }
}

#[test]
fn scaling_and_rotation_commute_only_when_uniform() {
    let rotate = Op2d::Rotate {
        degrees: 30.0,
        about: None,
    };
    let scale = |sx, sy| Op2d::Scale {
        factors: [sx, sy],
        about: None,
    };
    assert!(commuting_note(&[scale(2.0, 2.0), rotate]).contains("1 and 2 commute"));
    assert!(commuting_note(&[scale(2.0, 1.0), rotate]).contains("do not commute"));
    let translate = |x, y| Op2d::Translate([x, y]);
    assert!(
        commuting_note(&[translate(1.0, 2.0), translate(3.0, -1.0)]).contains("1 and 2 commute")
    );
    assert!(commuting_note(&[translate(1.0, 2.0), rotate]).contains("do not commute"));
    assert!(commuting_note(&[translate(1.0, 2.0), scale(2.0, 2.0)]).contains("do not commute"));
}

#[test]
fn outputs_are_null_until_computed() {
    let algorithm = crate::find("transform.compose_2d").expect("registered");
    let mut run = algorithm
        .start_text(r#"{"shape": [[1, 0]], "ops": [{"rotate": 90, "about": [0, 0]}, {"translate": [1, 1]}]}"#)
        .expect("valid");
    assert_eq!(run.output(), json!({"matrix": null, "shape": null}));
    run.seek(run.total_steps());
    assert_eq!(
        run.output(),
        json!({"matrix": [[0.0, -1.0, 1.0], [1.0, 0.0, 1.0], [0.0, 0.0, 1.0]], "shape": [[1.0, 2.0]]})
    );
}

#[test]
fn bad_input_names_the_field() {
    let algorithm = crate::find("transform.compose_2d").expect("registered");
    for (text, field) in [
        (r#"{"shape": [[0, 0]], "ops": []}"#, "ops"),
        (r#"{"shape": [], "ops": [{"shear_x": 1}]}"#, "shape"),
        (
            r#"{"shape": [[0, 0]], "ops": [{"shear_x": 1}, {"translate": [1e9, 0]}]}"#,
            "ops[1].translate[0]",
        ),
        (
            r#"{"shape": [[0, 0]], "ops": [{"rotate": 1e6}]}"#,
            "ops[0].rotate",
        ),
        (
            r#"{"shape": [[0, 0]], "ops": [{"shear_x": 1, "about": [0, 0]}]}"#,
            "ops[0]",
        ),
    ] {
        let error = algorithm.start_text(text).err().expect("refused");
        assert!(
            error.to_string().contains(&format!("`{field}`")),
            "{text}: {error}"
        );
    }
}
