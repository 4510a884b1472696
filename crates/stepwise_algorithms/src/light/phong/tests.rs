//! The run against an independent evaluation with glam, the cases the presets show, and the
//! input contract.

#![allow(clippy::float_cmp, reason = "the values compared are exact in binary")]

use super::*;
use crate::light::model::{DepthCue, Material, PointLight, Specular, Spot};
use crate::testing::{Rng, output_at_end};
use crate::trace::Snapshot;
use glam::{DVec2, DVec3 as V};
use serde_json::json;
use stepwise_core::edit::{Drag, Handles};

const ID: &str = "light.phong";

fn v(p: [f64; 3]) -> V {
    V::from_array(p)
}

fn triple_of(value: &Value) -> [f64; 3] {
    serde_json::from_value(value.clone()).expect("an [r, g, b]")
}

fn close(a: [f64; 3], b: [f64; 3], what: &str) {
    for c in 0..3 {
        assert!((a[c] - b[c]).abs() < 1e-9, "{what}: {a:?} vs {b:?}");
    }
}

/// One light's terms from the definitions (8.6, 8.12, 8.17, 8.18, 8.21), with glam.
struct Reference {
    f_att: f64,
    spot: Option<f64>,
    n_dot_l: f64,
    specular_cosine: f64,
    diffuse: [f64; 3],
    specular: [f64; 3],
}

fn reference(input: &PhongInput, light: &PointLight) -> Reference {
    let p = v(input.point);
    let n = v(input.normal).normalize();
    let view = (v(input.viewer) - p).normalize();
    let to_light = v(light.position) - p;
    let d = to_light.length();
    let l = to_light / d;
    let [c1, c2, c3] = light.attenuation;
    let denominator = c1 + c2 * d + c3 * d * d;
    let f_att = if denominator > 0.0 {
        (1.0 / denominator).min(1.0)
    } else {
        1.0
    };
    let spot = light
        .spot
        .map(|s| (-l.dot(v(s.direction).normalize())).max(0.0).powf(s.p));
    let cos_theta = n.dot(l);
    let reflected = 2.0 * cos_theta * n - l;
    let halfway = (l + view).normalize_or_zero();
    let cosine = match input.specular {
        Specular::Reflection => reflected.dot(view),
        Specular::Halfway => n.dot(halfway),
    }
    .max(0.0);
    let m = &input.material;
    let mut diffuse = [0.0; 3];
    let mut specular = [0.0; 3];
    if cos_theta > 0.0 {
        for c in 0..3 {
            let ip = light.intensity[c] * spot.unwrap_or(1.0);
            diffuse[c] = f_att * ip * m.kd * m.od[c] * cos_theta;
            specular[c] = f_att * ip * m.ks * m.os[c] * cosine.powf(m.n);
        }
    }
    Reference {
        f_att,
        spot,
        n_dot_l: cos_theta.max(0.0),
        specular_cosine: cosine,
        diffuse,
        specular,
    }
}

impl Rng {
    fn unit(&mut self) -> [f64; 3] {
        [
            self.real(0.0, 1.0),
            self.real(0.0, 1.0),
            self.real(0.0, 1.0),
        ]
    }

    fn light(&mut self) -> PointLight {
        let spot = self.bits().is_multiple_of(3).then(|| Spot {
            direction: self.vector(1.0),
            p: self.real(0.0, 50.0),
        });
        PointLight {
            position: self.vector(20.0),
            intensity: [
                self.real(0.0, 2.0),
                self.real(0.0, 2.0),
                self.real(0.0, 2.0),
            ],
            attenuation: [
                self.real(0.0, 1.5),
                self.real(0.0, 0.1),
                self.real(0.0, 0.01),
            ],
            spot,
        }
    }

    fn phong_input(&mut self) -> PhongInput {
        let count = 1 + (self.bits() % 4) as usize;
        let specular = if self.bits().is_multiple_of(2) {
            Specular::Reflection
        } else {
            Specular::Halfway
        };
        let depth_cue = self.bits().is_multiple_of(2).then(|| DepthCue {
            color: self.unit(),
            z_front: self.real(0.0, 10.0),
            z_back: self.real(-20.0, -1.0),
            s_front: self.real(0.5, 1.0),
            s_back: self.real(0.0, 0.5),
        });
        PhongInput {
            point: self.vector(5.0),
            normal: self.vector(1.0),
            viewer: self.vector(20.0),
            ambient: self.unit(),
            material: Material {
                ka: self.real(0.0, 1.0),
                kd: self.real(0.0, 1.0),
                ks: self.real(0.0, 1.0),
                n: self.real(0.0, 100.0),
                od: self.unit(),
                os: self.unit(),
            },
            lights: (0..count).map(|_| self.light()).collect(),
            specular,
            depth_cue,
        }
    }
}

#[test]
fn random_inputs_agree_with_an_independent_evaluation() {
    let mut rng = Rng(0x51_7cc1_b727_220a);
    let mut checked = [0, 0];
    while checked.iter().sum::<usize>() < 400 {
        let input = rng.phong_input();
        if input.validated().is_err() {
            continue;
        }
        checked[usize::from(input.specular == Specular::Halfway)] += 1;
        let output = output_at_end(ID, &input);
        let m = &input.material;
        let ambient: [f64; 3] = std::array::from_fn(|c| input.ambient[c] * m.ka * m.od[c]);
        close(triple_of(&output["ambient"]), ambient, "ambient");
        let mut want = ambient;
        let lights = output["lights"].as_array().expect("lights");
        assert_eq!(lights.len(), input.lights.len());
        for (light, got) in input.lights.iter().zip(lights) {
            let r = reference(&input, light);
            let number = |key: &str| got[key].as_f64().expect("a number");
            assert!((number("f_att") - r.f_att).abs() < 1e-12);
            assert!((number("n_dot_l") - r.n_dot_l).abs() < 1e-12);
            if r.n_dot_l > 0.0 {
                assert!((number("specular_cosine") - r.specular_cosine).abs() < 1e-9);
            }
            match r.spot {
                Some(factor) => {
                    assert!((got["spot"].as_f64().expect("a factor") - factor).abs() < 1e-9);
                }
                None => assert!(got["spot"].is_null()),
            }
            close(triple_of(&got["diffuse"]), r.diffuse, "diffuse");
            close(triple_of(&got["specular"]), r.specular, "specular");
            for (c, channel) in want.iter_mut().enumerate() {
                *channel += r.diffuse[c] + r.specular[c];
            }
        }
        close(triple_of(&output["intensity"]), want, "intensity");
        match &input.depth_cue {
            Some(cue) => {
                let z = input.point[2].clamp(cue.z_back, cue.z_front);
                let s = cue.s_back
                    + (z - cue.z_back) * (cue.s_front - cue.s_back) / (cue.z_front - cue.z_back);
                let cued: [f64; 3] =
                    std::array::from_fn(|c| s * want[c] + (1.0 - s) * cue.color[c]);
                close(triple_of(&output["depth_cued"]), cued, "depth cued");
            }
            None => assert!(output["depth_cued"].is_null()),
        }
    }
    assert!(checked.iter().all(|n| *n > 100), "{checked:?}");
}

#[test]
fn the_per_light_terms_sum_to_the_intensity() {
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    for _ in 0..200 {
        let input = rng.phong_input();
        if input.validated().is_err() {
            continue;
        }
        let output = output_at_end(ID, &input);
        let mut sum = triple_of(&output["ambient"]);
        for light in output["lights"].as_array().expect("lights") {
            let (d, s) = (triple_of(&light["diffuse"]), triple_of(&light["specular"]));
            for c in 0..3 {
                sum[c] += d[c] + s[c];
            }
        }
        close(sum, triple_of(&output["intensity"]), "sum of the terms");
    }
}

#[test]
fn a_light_behind_gives_no_specular_even_where_r_meets_v() {
    // N = y, the light below: N·L < 0. The viewer sits on R = 2N(N·L) - L, so R·V = 1, yet the
    // light must add nothing.
    let p = V::ZERO;
    let light = V::new(2.0, -3.0, 1.0);
    let l = (light - p).normalize();
    let r = 2.0 * V::Y.dot(l) * V::Y - l;
    let input = PhongInput {
        point: [0.0; 3],
        normal: [0.0, 1.0, 0.0],
        viewer: (p + r * 5.0).to_array(),
        lights: vec![PointLight::white(light.to_array())],
        ..presets::red_ball()
    };
    let output = output_at_end(ID, &input);
    let terms = &output["lights"][0];
    assert_eq!(terms["n_dot_l"], json!(0.0));
    assert_eq!(triple_of(&terms["specular"]), [0.0; 3]);
    assert_eq!(triple_of(&terms["diffuse"]), [0.0; 3]);
    assert_eq!(output["intensity"], output["ambient"]);
    // The run skips the diffuse and specular lines and says why.
    let run = crate::find(ID)
        .expect("registered")
        .start(&serde_json::to_value(&input).expect("serializes"))
        .expect("valid");
    let events = run.events();
    let lines: Vec<u16> = events.iter().map(|e| e.line).collect();
    for skipped in [Line::Diffuse, Line::Reflect, Line::PowerRv, Line::Specular] {
        assert!(!lines.contains(&u16::from(skipped)), "{skipped:?} ran");
    }
    let cosine = events
        .iter()
        .find(|e| e.line == u16::from(Line::Cosine))
        .expect("the N·L line");
    assert!(cosine.narration.contains("behind"), "{}", cosine.narration);
}

#[test]
fn warns_spot_factor() {
    // The spot 10 above the origin pointing down, p = 4: at (10, 0, 0) the point is 45° off
    // the axis, cos^4 45° = 1/4; at (10, 12, 0) it is above the light, behind the spot.
    let spot_light = PointLight {
        spot: Some(Spot {
            direction: [0.0, -3.0, 0.0],
            p: 4.0,
        }),
        ..PointLight::white([0.0, 10.0, 0.0])
    };
    let input = PhongInput {
        point: [10.0, 0.0, 0.0],
        normal: [0.0, 1.0, 0.0],
        viewer: [10.0, 5.0, 5.0],
        lights: vec![spot_light],
        ..presets::red_ball()
    };
    let output = output_at_end(ID, &input);
    let factor = output["lights"][0]["spot"].as_f64().expect("a factor");
    assert!((factor - 0.25).abs() < 1e-12, "{factor}");
    let cos45 = std::f64::consts::FRAC_1_SQRT_2;
    let want = 0.25 * input.material.kd * input.material.od[0] * cos45;
    let diffuse = triple_of(&output["lights"][0]["diffuse"]);
    assert!((diffuse[0] - want).abs() < 1e-12);
    let above = PhongInput {
        point: [10.0, 12.0, 0.0],
        normal: [-1.0, 0.0, 0.0],
        viewer: [0.0, 12.0, 5.0],
        ..input
    };
    let output = output_at_end(ID, &above);
    assert_eq!(output["lights"][0]["spot"], json!(0.0));
    assert_eq!(triple_of(&output["lights"][0]["diffuse"]), [0.0; 3]);
    // A plain light has no spot factor.
    let output = output_at_end(ID, &presets::red_ball());
    assert!(output["lights"][0]["spot"].is_null());
}

#[test]
fn the_halfway_angle_is_half_of_alpha_when_the_vectors_are_coplanar() {
    // N, L and V in one plane: β = α / 2 (the script's Fig. 8.8 remark that β ≠ α).
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for _ in 0..100 {
        let theta = rng.real(0.0, 80.0_f64.to_radians());
        let phi = rng.real(-80.0_f64.to_radians(), 80.0_f64.to_radians());
        let light = [-10.0 * theta.sin(), 10.0 * theta.cos(), 0.0];
        let viewer = [10.0 * phi.sin(), 10.0 * phi.cos(), 0.0];
        let mut input = PhongInput {
            point: [0.0; 3],
            normal: [0.0, 1.0, 0.0],
            viewer,
            lights: vec![PointLight::white(light)],
            ..presets::red_ball()
        };
        let alpha = output_at_end(ID, &input)["lights"][0]["specular_cosine"]
            .as_f64()
            .expect("R·V");
        input.specular = Specular::Halfway;
        let beta = output_at_end(ID, &input)["lights"][0]["specular_cosine"]
            .as_f64()
            .expect("N·H");
        let (alpha, beta) = (alpha.acos(), beta.acos());
        // α is the angle between R (at θ on the far side) and V.
        let want = (theta - phi).abs();
        if want < 89_f64.to_radians() {
            assert!((alpha - want).abs() < 1e-6, "{alpha} {want}");
            assert!((beta - want / 2.0).abs() < 1e-6, "{beta} {want}");
        }
    }
}

#[test]
fn overflow_is_reported_and_not_clamped_in_the_output() {
    let input = presets::two_lights();
    let output = output_at_end(ID, &input);
    let intensity = triple_of(&output["intensity"]);
    assert!(intensity[0] > 1.0 && intensity[1] < 1.0, "{intensity:?}");
    let run = crate::find(ID)
        .expect("registered")
        .start(&serde_json::to_value(&input).expect("serializes"))
        .expect("valid");
    let overflow = run
        .events()
        .into_iter()
        .find(|e| e.line == u16::from(Line::Overflow))
        .expect("the overflow check");
    assert!(
        overflow.narration.contains("red above 1"),
        "{}",
        overflow.narration
    );
    assert!(
        !overflow.narration.contains("green above"),
        "{}",
        overflow.narration
    );
    assert_eq!(overflow.variables["overflow"], json!("red"));
    // Without an overflow the check says so.
    let quiet = crate::find(ID)
        .expect("registered")
        .start(&serde_json::to_value(presets::red_ball()).expect("serializes"))
        .expect("valid")
        .events()
        .into_iter()
        .find(|e| e.line == u16::from(Line::Overflow))
        .expect("the overflow check");
    assert!(
        quiet.narration.contains("nothing to clamp"),
        "{}",
        quiet.narration
    );
}

#[test]
fn depth_cueing_in_fog_follows_8_9_and_8_10() {
    let input = presets::fog();
    let output = output_at_end(ID, &input);
    // z_0 = -40 in [-60, 0]: s_0 = 0.2 + (-40 + 60)(1 - 0.2) / 60 = 7/15.
    let s = 7.0 / 15.0;
    let intensity = triple_of(&output["intensity"]);
    let want: [f64; 3] =
        std::array::from_fn(|c| s * intensity[c] + (1.0 - s) * [0.8, 0.8, 0.85][c]);
    close(triple_of(&output["depth_cued"]), want, "depth cued");
    // 25 units from the light: f_att = 1 / (1 + 0.02 d + 0.002 d²).
    let d = (v([12.0, 10.0, -20.0]) - v([0.0, 0.0, -40.0])).length();
    let f = output["lights"][0]["f_att"].as_f64().expect("f_att");
    assert!((f - 1.0 / (1.0 + 0.02 * d + 0.002 * d * d)).abs() < 1e-12);
    assert!(f < 0.4);
}

#[test]
fn outputs_are_null_until_computed() {
    let algorithm = crate::find(ID).expect("registered");
    let input = serde_json::to_value(presets::two_lights()).expect("serializes");
    let mut run = algorithm.start(&input).expect("valid");
    assert_eq!(
        run.output(),
        json!({"intensity": null, "ambient": null, "lights": null, "depth_cued": null})
    );
    let events = run.events();
    let step_of = |line: Line| {
        1 + events
            .iter()
            .position(|e| e.line == u16::from(line))
            .expect("the line runs")
    };
    run.seek(step_of(Line::Ambient));
    assert!(run.output()["ambient"].is_array());
    assert!(run.output()["intensity"].is_null());
    // After the first light's total the list is not complete yet.
    run.seek(step_of(Line::Total));
    assert!(run.output()["lights"].is_null());
    run.seek(step_of(Line::Sum) - 1);
    assert_eq!(run.output()["lights"].as_array().map(Vec::len), Some(2));
    assert!(run.output()["intensity"].is_null());
    run.seek(step_of(Line::Sum));
    assert!(run.output()["intensity"].is_array());
    run.seek(run.total_steps());
    assert!(run.output()["depth_cued"].is_null(), "no depth cue given");
    // With depth cueing, depth_cued is null until its line.
    let mut fog = algorithm
        .start(&serde_json::to_value(presets::fog()).expect("serializes"))
        .expect("valid");
    let fog_events = fog.events();
    let cue = 1 + fog_events
        .iter()
        .position(|e| e.line == u16::from(Line::DepthCue))
        .expect("depth cueing runs");
    fog.seek(cue - 1);
    assert!(fog.output()["depth_cued"].is_null());
    fog.seek(cue);
    assert!(fog.output()["depth_cued"].is_array());
}

#[test]
fn each_lights_total_and_the_sum_are_milestones() {
    let run = crate::find(ID)
        .expect("registered")
        .start(&serde_json::to_value(presets::two_lights()).expect("serializes"))
        .expect("valid");
    let milestones: Vec<u16> = run
        .events()
        .into_iter()
        .filter(|e| e.milestone >= 1)
        .map(|e| e.line)
        .collect();
    assert_eq!(
        milestones,
        [Line::Total, Line::Total, Line::Sum, Line::Return].map(u16::from)
    );
}

#[test]
fn the_top_view_handles_sit_on_x_and_z() {
    let mut input = presets::spotlight();
    let handles = Handles::of(&mut input);
    let on_top: Vec<_> = handles
        .iter()
        .filter(|h| h.panel == TOP_VIEW_PANEL)
        .collect();
    assert_eq!(on_top.len(), 2, "{handles:?}");
    let at: Vec<DVec2> = on_top.iter().map(|h| h.at).collect();
    assert!(at.contains(&DVec2::new(-2.0, 9.0)), "the viewer: {at:?}");
    assert!(at.contains(&DVec2::new(0.0, 0.0)), "the light: {at:?}");
    // Dragging the viewer moves its x and z, not its height.
    let index = handles
        .iter()
        .position(|h| h.at == DVec2::new(-2.0, 9.0))
        .expect("the viewer's handle");
    Drag::apply(&mut input, index, DVec2::new(1.5, 7.0));
    assert_eq!(input.viewer, [1.5, 5.0, 7.0]);
    // The top view's world holds the handles where the points are drawn.
    let scene = run(&input).last().scene(&[]);
    let Some(stepwise_core::Panel::Scene(top)) = scene.panels.first() else {
        panic!("the top view comes first");
    };
    let viewer_drawn = top.shapes.iter().any(|s| {
        matches!(s, stepwise_core::Shape::Point { at, label: Some(l), .. }
            if *at == DVec2::new(1.5, 7.0) && l == "viewer")
    });
    assert!(viewer_drawn);
}

/// `serde_json` writes a NaN or an infinity as `null`: only the optional fields may be null.
fn assert_no_stray_null(value: &Value, key: &str, name: &str) {
    match value {
        Value::Null => assert!(
            ["label", "readout", "space", "field_of_view"].contains(&key),
            "{name}: a null (NaN?) at `{key}`"
        ),
        Value::Array(items) => items
            .iter()
            .for_each(|v| assert_no_stray_null(v, key, name)),
        Value::Object(map) => map
            .iter()
            .for_each(|(k, v)| assert_no_stray_null(v, k, name)),
        _ => {}
    }
}

#[test]
fn every_preset_draws_finite_scenes_at_every_step() {
    for (name, input) in Phong::presets() {
        let stepper = Phong::stepper(&input).expect("valid preset");
        assert!(stepper.len() >= 9, "{name}");
        let algorithm = crate::find(ID).expect("registered");
        let mut run = algorithm
            .start(&serde_json::to_value(&input).expect("serializes"))
            .expect("valid");
        for step in 0..=run.total_steps() {
            run.seek(step);
            let scene = run.scene();
            let flat = serde_json::to_value(scene.flattened(None).as_ref()).expect("serializes");
            assert_no_stray_null(&flat, "", name);
            assert_eq!(scene.panels.len(), 3, "{name}");
            assert!(!run.info().narration.is_empty(), "{name} step {step}");
        }
    }
}

#[test]
fn bad_input_names_the_field() {
    let algorithm = crate::find(ID).expect("registered");
    let base = serde_json::to_value(presets::two_lights()).expect("serializes");
    let with = |path: &[&str], value: Value| crate::testing::with_value(&base, path, value);
    let cases = [
        (with(&["normal"], json!([0, 0, 0])), "normal"),
        (with(&["viewer"], json!([-0.3, 0.5, 0.8])), "viewer"),
        (
            with(&["lights", "1", "position"], json!([-0.3, 0.5, 0.8])),
            "lights[1].position",
        ),
        (with(&["material", "kd"], json!(1.5)), "material.kd"),
        (with(&["material", "n"], json!(-2)), "material.n"),
        (with(&["material", "od", "1"], json!(2)), "material.od[1]"),
        (with(&["point", "1"], json!(1e9)), "point[1]"),
        (with(&["ambient", "2"], json!(-0.5)), "ambient[2]"),
        (
            with(&["lights", "0", "attenuation", "2"], json!(-1)),
            "lights[0].attenuation[2]",
        ),
        (
            with(
                &["lights", "0", "spot"],
                json!({"direction": [0, 0, 0], "p": 3}),
            ),
            "lights[0].spot.direction",
        ),
        (with(&["lights"], json!([])), "lights"),
        (
            with(
                &["depth_cue"],
                json!({"color": [1, 1, 1], "z_front": 3, "z_back": 3, "s_front": 1, "s_back": 0}),
            ),
            "depth_cue.z_back",
        ),
    ];
    for (input, field) in cases {
        let error = algorithm.start(&input).err().expect("refused").to_string();
        assert!(error.contains(&format!("`{field}`")), "{field}: {error}");
    }
    let five = with(
        &["lights"],
        Value::Array(vec![base["lights"][0].clone(); 5]),
    );
    let error = algorithm.start(&five).err().expect("refused").to_string();
    assert!(error.contains("`lights`") && error.contains('4'), "{error}");
    // NaN is not JSON, and a typo is not a field.
    let text = serde_json::to_string(&base)
        .expect("serializes")
        .replacen("-0.3", "NaN", 1);
    assert!(algorithm.start_text(&text).is_err());
    let typo = with(&["specularity"], json!("halfway"));
    let error = algorithm.start(&typo).err().expect("refused").to_string();
    assert!(error.contains("specularity"), "{error}");
}

#[test]
fn depth_cueing_travels_through_a_share_link() {
    let algorithm = crate::find(ID).expect("registered");
    for (with_cue, input) in [(true, presets::fog()), (false, presets::red_ball())] {
        let json = serde_json::to_value(&input).expect("serializes");
        let mut typed = algorithm.input(&json).expect("an input");
        let hash = stepwise_core::Link::of(ID, &mut *typed, None).to_hash();
        assert_eq!(hash.contains("dcc="), with_cue, "{hash}");
        let link = stepwise_core::Link::parse(&hash)
            .expect("parses")
            .expect("a link");
        let decoded = algorithm.input_from_link(&link).expect("reads back");
        assert_eq!(decoded.to_json(), json, "{hash}");
    }
}
