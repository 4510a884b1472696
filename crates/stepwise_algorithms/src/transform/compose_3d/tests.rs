use super::*;
use crate::testing::Rng;
use crate::transform::ops3d::{Coord, rotation_about};
use glam::{DMat3, DMat4, DVec3 as V};
use stepwise_core::Stepper;

impl Rng {
    fn maybe_point(&mut self) -> Option<[f64; 3]> {
        self.bits().is_multiple_of(2).then(|| self.vector(5.0))
    }

    /// A random operation; scale factors stay away from 0 so that M is invertible.
    fn op3d(&mut self) -> Op3d {
        let coord = |rng: &mut Self| [Coord::X, Coord::Y, Coord::Z][(rng.bits() % 3) as usize];
        match self.bits() % 8 {
            0 => Op3d::Translate(self.vector(5.0)),
            1 => {
                let factor = |rng: &mut Self| {
                    let f = rng.real(0.3, 3.0);
                    if rng.bits().is_multiple_of(4) { -f } else { f }
                };
                Op3d::Scale {
                    factors: [factor(self), factor(self), factor(self)],
                    about: self.maybe_point(),
                }
            }
            2 => Op3d::Rotate {
                degrees: self.real(-360.0, 360.0),
                axis: Axis::Named(coord(self)),
                through: self.maybe_point(),
            },
            3 => Op3d::Rotate {
                degrees: self.real(-360.0, 360.0),
                axis: Axis::Vector(self.vector(3.0)),
                through: self.maybe_point(),
            },
            4 => Op3d::Mirror(coord(self)),
            5 => Op3d::ShearXy([self.real(-2.0, 2.0), self.real(-2.0, 2.0)]),
            6 => Op3d::ShearXz([self.real(-2.0, 2.0), self.real(-2.0, 2.0)]),
            _ => Op3d::ShearYz([self.real(-2.0, 2.0), self.real(-2.0, 2.0)]),
        }
    }
}

/// The operation as glam builds it, independently of `Op3d::matrix`.
fn glam_matrix(op: &Op3d) -> DMat4 {
    let around = |m: DMat4, p: Option<[f64; 3]>| match p {
        Some(p) => {
            DMat4::from_translation(V::from_array(p))
                * m
                * DMat4::from_translation(-V::from_array(p))
        }
        None => m,
    };
    // glam's matrices from columns: a shear's factor sits in the column of the coordinate it reads.
    let cols = |c: [[f64; 3]; 3]| DMat4::from_mat3(DMat3::from_cols_array_2d(&c));
    match *op {
        Op3d::Translate(t) => DMat4::from_translation(V::from_array(t)),
        Op3d::Scale { factors, about } => around(DMat4::from_scale(V::from_array(factors)), about),
        Op3d::Rotate {
            degrees,
            axis,
            through,
        } => {
            let angle = degrees.to_radians();
            let turn = match axis {
                Axis::Named(Coord::X) => DMat4::from_rotation_x(angle),
                Axis::Named(Coord::Y) => DMat4::from_rotation_y(angle),
                Axis::Named(Coord::Z) => DMat4::from_rotation_z(angle),
                Axis::Vector(u) => DMat4::from_axis_angle(V::from_array(u).normalize(), angle),
            };
            around(turn, through)
        }
        Op3d::Mirror(Coord::X) => DMat4::from_scale(V::new(-1.0, 1.0, 1.0)),
        Op3d::Mirror(Coord::Y) => DMat4::from_scale(V::new(1.0, -1.0, 1.0)),
        Op3d::Mirror(Coord::Z) => DMat4::from_scale(V::new(1.0, 1.0, -1.0)),
        Op3d::ShearXy([a, b]) => cols([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [a, b, 1.0]]),
        Op3d::ShearXz([a, b]) => cols([[1.0, 0.0, 0.0], [a, 1.0, b], [0.0, 0.0, 1.0]]),
        Op3d::ShearYz([a, b]) => cols([[1.0, a, b], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
    }
}

fn final_output(input: &Compose3dInput) -> Value {
    crate::testing::output_at_end("transform.compose_3d", input)
}

fn triples(value: &Value) -> Vec<V> {
    let list: Vec<[f64; 3]> = serde_json::from_value(value.clone()).expect("triples");
    list.into_iter().map(V::from_array).collect()
}

#[test]
fn random_compositions_agree_with_glam_and_every_entry_is_its_product() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for round in 0..200 {
        let count = 1 + (rng.bits() % 5) as usize;
        let ops: Vec<Op3d> = (0..count).map(|_| rng.op3d()).collect();
        let by_glam = ops
            .iter()
            .fold(DMat4::IDENTITY, |m, op| glam_matrix(op) * m);
        let m = compose(&ops);
        assert!(m.approx_eq(&Matrix::from(by_glam), 1e-9), "{ops:?}");
        let input = Compose3dInput {
            points: vec![[1.0, 2.0, 3.0], [-3.0, 0.5, 1.0], [4.0, -1.0, -2.0]],
            normals: vec![[0.0, 0.0, 1.0], [1.0, -1.0, 2.0]],
            ops: Ops3d(ops.clone()),
        };
        if round % 10 == 0 {
            // Every partial product's entries are those of the finished product.
            let mut stepper = run(&input);
            while stepper.step(&mut Vec::new()).is_some() {
                if let Some(partial) = &stepper.state().composition.partial {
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
        }
        let output = final_output(&input);
        for (p, got) in input.points.iter().zip(triples(&output["points"])) {
            let want = by_glam.transform_point3(V::from_array(*p));
            assert!((got - want).length() < 1e-9, "{ops:?}");
        }
        // Normals by glam's inverse, transposed.
        let normal_matrix = DMat3::from_mat4(by_glam).inverse().transpose();
        for (n, got) in input.normals.iter().zip(triples(&output["normals"])) {
            let want = (normal_matrix * V::from_array(*n)).normalize();
            assert!((got - want).length() < 1e-9, "{ops:?}");
            assert!((got.length() - 1.0).abs() < 1e-12);
        }
    }
}

#[test]
fn the_corrected_3_23_is_rodrigues_rotation() {
    // Rodrigues: v' = v cos θ + (u × v) sin θ + u (u · v)(1 - cos θ), for a unit u.
    let rodrigues = |u: V, theta: f64, v: V| {
        v * theta.cos() + u.cross(v) * theta.sin() + u * u.dot(v) * (1.0 - theta.cos())
    };
    let mut rng = Rng(0x0123_4567_89ab_cdef);
    for _ in 0..500 {
        let axis = V::from_array(rng.vector(1.0));
        if axis.length() < 1e-3 {
            continue;
        }
        let axis = axis.normalize();
        let degrees = rng.real(-720.0, 720.0);
        let turned = rotation_about(axis.to_array(), degrees);
        let v = V::from_array(rng.vector(10.0));
        let out = turned.apply([v.x, v.y, v.z, 1.0]);
        assert!((out[3] - 1.0).abs() < 1e-15);
        let want = rodrigues(axis, degrees.to_radians(), v);
        assert!((V::new(out[0], out[1], out[2]) - want).length() < 1e-9);
    }
    // Errata: U = (1, 2, 2) / 3, θ = 60°: R R^T = I and R U = U. The printed sign fails both.
    let u = [1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0];
    let r = DMat4::from(rotation_about(u, 60.0));
    assert!((r * r.transpose()).abs_diff_eq(DMat4::IDENTITY, 1e-12));
    assert!((r.transform_vector3(V::from_array(u)) - V::from_array(u)).length() < 1e-12);
    let mut printed = rotation_about(u, 60.0);
    printed.0[1][2] += 2.0 * u[0] * 60_f64.to_radians().sin();
    let printed = DMat4::from(printed);
    assert!(!(printed * printed.transpose()).abs_diff_eq(DMat4::IDENTITY, 1e-3));
    // The op normalizes its axis: (1, 2, 2) is the same axis as (1, 2, 2) / 3.
    let op = Op3d::Rotate {
        degrees: 60.0,
        axis: Axis::Vector([1.0, 2.0, 2.0]),
        through: None,
    };
    assert!(op.matrix().approx_eq(&rotation_about(u, 60.0), 1e-12));
}

#[test]
fn normals_stay_perpendicular_to_moved_tangents_and_m_n_does_not() {
    let mut rng = Rng(0xdead_beef_cafe_f00d);
    let mut wrong_seen = 0;
    for _ in 0..200 {
        // A random plane: a point, two tangents, the normal their cross product.
        let origin = V::from_array(rng.vector(5.0));
        let (t1, t2) = (
            V::from_array(rng.vector(2.0)),
            V::from_array(rng.vector(2.0)),
        );
        let n = t1.cross(t2);
        if n.length() < 0.1 {
            continue;
        }
        let points =
            [origin, origin + t1, origin + t2, origin + t1 + t2 * 0.5].map(|p| p.to_array());
        let count = 1 + (rng.bits() % 4) as usize;
        let ops: Vec<Op3d> = (0..count).map(|_| rng.op3d()).collect();
        let input = Compose3dInput {
            points: points.to_vec(),
            normals: vec![n.to_array(); 2],
            ops: Ops3d(ops.clone()),
        };
        let output = final_output(&input);
        let moved = triples(&output["points"]);
        let normals = triples(&output["normals"]);
        let m = DMat4::from(compose(&ops));
        for normal in normals {
            for tangent in [
                moved[1] - moved[0],
                moved[2] - moved[0],
                moved[3] - moved[1],
            ] {
                assert!(
                    normal.dot(tangent).abs() < 1e-9 * tangent.length().max(1.0),
                    "{ops:?}"
                );
            }
        }
        let naive = m.transform_vector3(n).normalize();
        if naive.dot(moved[1] - moved[0]).abs() > 1e-6 {
            wrong_seen += 1;
        }
    }
    assert!(
        wrong_seen > 50,
        "M n should usually leave the plane: {wrong_seen}"
    );
}

#[test]
fn the_normals_preset_shows_the_wrong_normal_leaving_the_surface() {
    // S(2, 1, 1) on the face x + y = 2 gives the face x / 2 + y = 2 with normal (1, 2, 0) / √5;
    // M n = (2, 1, 0) / √5 makes 126.87° with the moved edge A'B' = (-4, 2, 0).
    let input = presets::normal_under_scale();
    let output = final_output(&input);
    let normal = triples(&output["normals"])[0];
    assert!((normal - V::new(1.0, 2.0, 0.0) / 5_f64.sqrt()).length() < 1e-5);
    let stepper = run(&input);
    let last = stepper.last();
    let (edge, [before, correct, wrong]) = last.angles(0).expect("an edge");
    assert_eq!(edge, "AB");
    assert!((before.expect("angle") - 90.0).abs() < 1e-3);
    assert!((correct.expect("angle") - 90.0).abs() < 1e-3);
    assert!((wrong.expect("angle") - 126.8699).abs() < 1e-3);
}

#[test]
fn the_script_3_4_8_puts_p1p2_on_z_and_p3_in_the_y_z_plane() {
    let input = presets::align_with_z();
    // The preset's angles are the script's, computed from the points.
    let [p1, p2, p3] = [0, 1, 2].map(|i| V::from_array(input.points[i]));
    let d = p2 - p1;
    let theta_minus_90 = -(d.x.atan2(d.z)).to_degrees();
    assert!((theta_minus_90 - -56.3099).abs() < 1e-4);
    let d1 = d.x.hypot(d.z);
    let phi = d.y.atan2(d1).to_degrees();
    assert!((phi - 47.9689).abs() < 1e-4);
    let output = final_output(&input);
    let moved = triples(&output["points"]);
    assert!(moved[0].length() < 1e-12, "P1 at the origin");
    assert!(moved[1].x.abs() < 1e-4 && moved[1].y.abs() < 1e-4);
    assert!((moved[1].z - 5.38517).abs() < 1e-4, "{}", moved[1]);
    assert!((moved[1].z - d.length()).abs() < 1e-4);
    assert!(moved[2].x.abs() < 1e-4, "P3 in the y-z plane: {}", moved[2]);
    assert!(
        (moved[2] - V::new(0.0, 5.85161, 2.78543)).length() < 1e-4,
        "{}",
        moved[2]
    );
    let _ = p3;
    // The rotation part matches the errata's R; the triangle's normal ends along ±x.
    let m = compose(&input.ops.0);
    let r = [
        [0.825_085, -0.444_277, -0.349_074],
        [-0.094_285_8, 0.500_893, -0.860_358],
        [0.557_086, 0.742_781, 0.371_391],
    ];
    for (i, row) in r.iter().enumerate() {
        for (j, value) in row.iter().enumerate() {
            assert!((m.0[i][j] - value).abs() < 1e-5, "({i}, {j})");
        }
    }
    let normal = triples(&output["normals"])[0];
    assert!((normal.x.abs() - 1.0).abs() < 1e-5, "{normal}");
    // Rotations only: M n and (M^-1)^T n agree, and the narration says so.
    let stepper = run(&input);
    let last = stepper.last();
    let wrong = last.moved_normals[0].wrong.expect("shown");
    assert!(angle_degrees(wrong, last.moved_normals[0].raw).expect("angle") < 1e-6);
}

#[test]
fn the_script_small_examples() {
    // 3.4.4: (1, 0, 0, 1) turned by 90° about z is (0, 1, 0, 1).
    let input = Compose3dInput {
        points: vec![[1.0, 0.0, 0.0]],
        normals: Vec::new(),
        ops: Ops3d(vec![Op3d::Rotate {
            degrees: 90.0,
            axis: Axis::Named(Coord::Z),
            through: None,
        }]),
    };
    let output = final_output(&input);
    assert_eq!(output["points"], json!([[0.0, 1.0, 0.0]]));
    assert_eq!(output["normals"], json!([]));
    // (3.24): the mirror negates z and keeps normals the same way as points (it is orthogonal);
    // det A = -1.
    let output = final_output(&presets::mirror_into_left_system());
    assert_eq!(output["points"][1], json!([2.0, 0.0, -2.0]));
    let n = triples(&output["normals"])[0];
    assert!((n - V::new(-1.0, -2.0, -2.0) / 3.0).length() < 1e-12);
    let stepper = run(&presets::mirror_into_left_system());
    assert_eq!(stepper.last().det, Some(-1.0));
    // The rotation about an axis through a point keeps that point (and the axis) fixed.
    let op = presets::rotate_about_axis_through_point().ops.0[0];
    let m = op.matrix();
    let fixed = m.apply([1.0, 1.0, 0.0, 1.0]);
    assert!((V::new(fixed[0], fixed[1], fixed[2]) - V::new(1.0, 1.0, 0.0)).length() < 1e-12);
    let on_axis = m.apply([2.0, 3.0, 2.0, 1.0]);
    assert!((V::new(on_axis[0], on_axis[1], on_axis[2]) - V::new(2.0, 3.0, 2.0)).length() < 1e-12);
}

#[test]
fn outputs_are_null_until_computed() {
    let algorithm = crate::find("transform.compose_3d").expect("registered");
    let mut run = algorithm
        .start_text(
            r#"{"points": [[1, 0, 0]], "normals": [[1, 1, 0]],
                "ops": [{"scale": [2, 1, 1]}, {"translate": [0, 0, 1]}]}"#,
        )
        .expect("valid");
    assert_eq!(
        run.output(),
        json!({"matrix": null, "points": null, "normals": null})
    );
    let total = run.total_steps();
    // After N is formed, before the normal is moved: the points are known, the normals not.
    run.seek(total - 3);
    assert!(run.output()["matrix"].is_array());
    assert!(run.output()["points"].is_array());
    assert!(run.output()["normals"].is_null());
    run.seek(total);
    let h = 1.0 / 5_f64.sqrt();
    let output = run.output();
    assert_eq!(
        output["matrix"],
        json!([
            [2.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 1.0],
            [0.0, 0.0, 0.0, 1.0]
        ])
    );
    assert_eq!(output["points"], json!([[2.0, 0.0, 1.0]]));
    let n = triples(&output["normals"])[0];
    assert!((n - V::new(h, 2.0 * h, 0.0)).length() < 1e-12);
}

#[test]
fn bad_input_names_the_field() {
    let algorithm = crate::find("transform.compose_3d").expect("registered");
    let ok_ops = r#"[{"translate": [1, 0, 0]}]"#;
    for (text, field) in [
        (r#"{"points": [[0, 0, 0]], "ops": []}"#.to_owned(), "ops".to_owned()),
        (format!(r#"{{"points": [], "ops": {ok_ops}}}"#), "points".to_owned()),
        (format!(r#"{{"points": [[0, 0, 0], [1, 2, 3e6]], "ops": {ok_ops}}}"#), "points[1][2]".to_owned()),
        (format!(r#"{{"points": [[0, 0, 0]], "normals": [[1, 0, 0], [0, 0, 0]], "ops": {ok_ops}}}"#), "normals[1]".to_owned()),
        (format!(r#"{{"points": [[0, 0, 0]], "normals": [[1, 0, 9e9]], "ops": {ok_ops}}}"#), "normals[0][2]".to_owned()),
        (r#"{"points": [[0, 0, 0]], "normals": [[1, 0, 0]], "ops": [{"scale": [1, 0, 1]}]}"#.to_owned(), "ops".to_owned()),
        (r#"{"points": [[0, 0, 0]], "ops": [{"translate": [1, 0, 0]}, {"rotate": 30, "axis": [0, 0, 0]}]}"#.to_owned(), "ops[1].axis".to_owned()),
        (r#"{"points": [[0, 0, 0]], "ops": [{"rotate": 30, "axis": "w"}]}"#.to_owned(), "ops[0].axis".to_owned()),
        (r#"{"points": [[0, 0, 0]], "ops": [{"rotate": 1e5, "axis": "x"}]}"#.to_owned(), "ops[0].rotate".to_owned()),
        (r#"{"points": [[0, 0, 0]], "ops": [{"rotate": 10, "axis": "x", "through": [0, 1e4, 0]}]}"#.to_owned(), "ops[0].through[1]".to_owned()),
        (r#"{"points": [[0, 0, 0]], "ops": [{"scale": [1, 2, 3], "about": [0, 0, -2000]}]}"#.to_owned(), "ops[0].about[2]".to_owned()),
        (r#"{"points": [[0, 0, 0]], "ops": [{"shear_xz": [1, 2000]}]}"#.to_owned(), "ops[0].shear_xz[1]".to_owned()),
        (r#"{"points": [[0, 0, 0]], "ops": [{"mirror": "w"}]}"#.to_owned(), "ops[0].mirror".to_owned()),
        (r#"{"points": [[0, 0, 0]], "ops": [{"rotate": 30}]}"#.to_owned(), "ops[0]".to_owned()),
    ] {
        let error = algorithm.start_text(&text).err().expect("refused").to_string();
        assert!(error.contains(&format!("`{field}`")), "{text}: {error}");
    }
    // A singular M without normals is fine: the points are flattened.
    let mut run = algorithm
        .start_text(r#"{"points": [[1, 2, 3]], "ops": [{"scale": [1, 0, 1]}]}"#)
        .expect("no normals, no inverse needed");
    run.seek(run.total_steps());
    assert_eq!(run.output()["points"], json!([[1.0, 0.0, 3.0]]));
    let error = algorithm
        .start_text(
            r#"{"points": [[0, 0, 0]], "normals": [[1, 0, 0]], "ops": [{"scale": [0, 1, 1]}]}"#,
        )
        .err()
        .expect("refused")
        .to_string();
    assert!(
        error.contains("singular matrix where the inverse is needed"),
        "{error}"
    );
}

#[test]
fn every_step_draws_and_the_text_form_round_trips_the_presets() {
    for (_, input) in Compose3d::presets() {
        let mut stepper = run(&input);
        while stepper.step(&mut Vec::new()).is_some() {
            let scene = stepper.scene(&[]);
            assert!(scene.space.is_some_and(|s| !s.shapes.is_empty()));
            let _ = stepper.tables();
            let _ = stepper.info();
        }
        let lines = stepwise_core::edit::Lines::lines(&input.ops);
        let mut back = Ops3d::default();
        let refs: Vec<&str> = lines.iter().map(String::as_str).collect();
        stepwise_core::edit::Lines::set_lines(&mut back, &refs).expect("reads");
        assert_eq!(back, input.ops);
    }
}
