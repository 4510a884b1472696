use super::*;
use crate::testing::Rng;
use glam::DVec3 as V;

fn v(value: &Value) -> Option<V> {
    serde_json::from_value::<Option<[f64; 3]>>(value.clone())
        .expect("an array or null")
        .map(V::from_array)
}

fn outcome(input: &RefractionInput) -> (Option<V>, V) {
    let output = crate::testing::output_at_end("light.refraction", input);
    (
        v(&output["refracted"]),
        v(&output["reflected"]).expect("R always exists"),
    )
}

#[test]
fn random_rays_obey_snell_stay_in_the_plane_and_reflect_mirror_like() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut refracted, mut total) = (0, 0);
    while refracted + total < 400 {
        let incident = rng.vector(5.0);
        let mut normal = rng.vector(5.0);
        let (i, mut n) = (V::from_array(incident), V::from_array(normal));
        if i.length() < 1e-2 || n.length() < 1e-2 {
            continue;
        }
        if n.dot(i) > 0.0 {
            normal = normal.map(|c| -c);
            n = -n;
        }
        let (i, n) = (i.normalize(), n.normalize());
        let cos_i = -n.dot(i);
        if cos_i < 1e-3 {
            continue;
        }
        let input = RefractionInput {
            incident,
            normal,
            eta_i: rng.real(0.8, 2.5),
            eta_t: rng.real(0.8, 2.5),
        };
        let (t, r) = outcome(&input);
        // Reflection: unit, same angle, in the plane, R - I along N.
        assert!((r.length() - 1.0).abs() < 1e-12);
        assert!((r.dot(n) - cos_i).abs() < 1e-12);
        assert!((r - i).cross(n).length() < 1e-12);
        assert!((r - i.reflect(n)).length() < 1e-12, "glam's reflect");
        let sin_i = i.cross(n).length();
        let eta = input.eta_i / input.eta_t;
        if let Some(t) = t {
            refracted += 1;
            assert!(eta * sin_i <= 1.0 + 1e-12, "{input:?}");
            assert!((t.length() - 1.0).abs() < 1e-12, "{input:?}: {t}");
            // Snell's law with the angles from cross products.
            let sin_t = t.cross(n).length();
            assert!(
                (input.eta_i * sin_i - input.eta_t * sin_t).abs() < 1e-9,
                "{input:?}"
            );
            // Coplanar with I and N, across the surface, onward along the surface.
            assert!(i.cross(n).dot(t).abs() < 1e-12);
            assert!(t.dot(n) <= 1e-12);
            let along = |w: V| w - w.dot(n) * n;
            assert!(along(t).dot(along(i)) >= -1e-12);
            assert!((t - i.refract(n, eta)).length() < 1e-12, "glam's refract");
        } else {
            total += 1;
            assert!(eta * sin_i > 1.0, "{input:?}");
        }
    }
    assert!(refracted > 100 && total > 20, "{refracted} {total}");
}

#[test]
fn the_critical_angle_separates_refraction_from_total_reflection() {
    for (eta_i, eta_t) in [
        (presets::CROWN, presets::AIR),
        (presets::WATER, presets::AIR),
        (1.74, 1.33),
        (presets::DENSE_FLINT, presets::CROWN),
    ] {
        let critical = (eta_t / eta_i).asin();
        let ray = |angle: f64| RefractionInput {
            incident: [angle.sin(), -angle.cos(), 0.0],
            normal: [0.0, 1.0, 0.0],
            eta_i,
            eta_t,
        };
        let (below, _) = outcome(&ray(critical - 1e-6));
        let below = below.expect("just below the critical angle: refracted");
        // Nearly along the surface.
        assert!(below.y.abs() < 0.01, "{below}");
        let (above, r) = outcome(&ray(critical + 1e-6));
        assert!(above.is_none(), "just above the critical angle: none");
        assert!((r.y - (critical + 1e-6).cos()).abs() < 1e-12);
    }
    // Into a denser medium there is no critical angle, even at grazing incidence.
    let (t, _) = outcome(&RefractionInput {
        incident: [1.0, -1e-3, 0.0],
        normal: [0.0, 1.0, 0.0],
        eta_i: presets::AIR,
        eta_t: presets::WATER,
    });
    let t = t.expect("refracted");
    let limit = (presets::AIR / presets::WATER).asin();
    assert!((t.x.asin() - limit).abs() < 1e-3);
}

#[test]
fn air_to_water_at_45_degrees_by_hand() {
    let input = Refraction::example_input();
    let (t, r) = outcome(&input);
    let t = t.expect("refracted");
    let [x, y, _] = input.incident;
    let sin_i = x / x.hypot(y);
    let sin_t = 1.0003 * sin_i / 1.33;
    let want = V::new(sin_t, -(1.0 - sin_t * sin_t).sqrt(), 0.0);
    assert!((t - want).length() < 1e-12, "{t} {want}");
    assert!((r - V::new(sin_i, sin_i, 0.0)).length() < 1e-12);
    // The narration shows the angle of refraction, 32.1°.
    let algorithm = crate::find("light.refraction").expect("registered");
    let mut run = algorithm
        .start(&serde_json::to_value(&input).expect("json"))
        .expect("valid");
    run.seek(8);
    let narration = run.info().narration;
    assert!(narration.contains("32.1"), "{narration}");
    assert!(
        narration.contains("Snell's law (8.22) holds"),
        "{narration}"
    );
}

#[test]
fn straight_down_the_ray_goes_straight_on() {
    let (t, r) = outcome(&RefractionInput {
        incident: [0.0, 0.0, -2.0],
        normal: [0.0, 0.0, 3.0],
        eta_i: 1.0,
        eta_t: 1.5,
    });
    assert!((t.expect("refracted") - V::NEG_Z).length() < 1e-12);
    assert!((r - V::Z).length() < 1e-12);
}

#[test]
fn the_derivation_has_a_second_root_that_points_back() {
    // The system of 8.3.1 fixes (α C_i - β)² and α² - 2αβ C_i + β², so α = η, β = η C_i + C_t
    // solves it too: the mirror image of T in the surface, on the incident side. C_t > 0
    // (T below the surface) picks the printed root.
    let (eta, c_i) = (1.0003 / 1.33, 0.6_f64);
    let c_t = (1.0 + eta * eta * (c_i * c_i - 1.0)).sqrt();
    for beta in [eta * c_i - c_t, eta * c_i + c_t] {
        let alpha = eta;
        let first = (1.0 - c_i * c_i) * eta * eta - 1.0 + (alpha * c_i - beta).powi(2);
        let second = alpha * alpha - 2.0 * alpha * beta * c_i + beta * beta - 1.0;
        assert!(first.abs() < 1e-12 && second.abs() < 1e-12);
    }
    let i = V::new(0.8, -c_i, 0.0);
    let printed = eta * i + (eta * c_i - c_t) * V::Y;
    let other = eta * i + (eta * c_i + c_t) * V::Y;
    assert!(printed.y < 0.0 && other.y > 0.0);
    let ours = refract(i.to_array(), [0.0, 1.0, 0.0], eta).expect("refracted");
    assert!((V::from_array(ours) - printed).length() < 1e-12);
}

#[test]
fn presets_take_their_indices_from_the_script_table() {
    for (name, input) in Refraction::presets() {
        assert!(medium(input.eta_i).is_some(), "{name}");
        assert!(medium(input.eta_t).is_some(), "{name}");
        input.validated().expect(name);
    }
    let (t, _) = outcome(&presets::at_angle(60.0, presets::WATER, presets::AIR));
    assert!(t.is_none(), "the total reflection preset reflects totally");
}

#[test]
fn outputs_are_null_until_computed() {
    let algorithm = crate::find("light.refraction").expect("registered");
    let mut run = algorithm
        .start_text(r#"{"incident": [1, -1, 0], "normal": [0, 1, 0], "eta_i": 1, "eta_t": 1.5}"#)
        .expect("valid");
    assert_eq!(run.output(), json!({"refracted": null, "reflected": null}));
    run.seek(6);
    assert_eq!(run.output(), json!({"refracted": null, "reflected": null}));
    run.seek(7);
    assert!(run.output()["refracted"].is_array());
    assert!(run.output()["reflected"].is_null());
    run.seek(run.total_steps());
    assert!(run.output()["reflected"].is_array());
    // Totally reflected: T stays null to the end.
    let mut run = algorithm
        .start_text(r#"{"incident": [1, -0.2, 0], "normal": [0, 1, 0], "eta_i": 1.5, "eta_t": 1}"#)
        .expect("valid");
    run.seek(run.total_steps() - 1);
    assert!(run.output()["refracted"].is_null() && run.output()["reflected"].is_array());
    run.seek(run.total_steps());
    assert!(run.output()["refracted"].is_null());
    assert!(run.info().narration.contains("total internal reflection"));
}

#[test]
fn bad_input_names_the_field() {
    let algorithm = crate::find("light.refraction").expect("registered");
    let ray = |i: &str, n: &str, a: &str, b: &str| {
        format!(r#"{{"incident": {i}, "normal": {n}, "eta_i": {a}, "eta_t": {b}}}"#)
    };
    for (text, field, words) in [
        (
            ray("[0, 0, 0]", "[0, 1, 0]", "1", "1.5"),
            "incident",
            "zero",
        ),
        (ray("[1, -1, 0]", "[0, 0, 0]", "1", "1.5"), "normal", "zero"),
        (
            ray("[1, -1, 0]", "[0, -1, 0]", "1", "1.5"),
            "normal",
            "incident side",
        ),
        (
            ray("[1, 0, 0]", "[0, 1, 0]", "1", "1.5"),
            "normal",
            "grazes",
        ),
        (
            ray("[1, -1, 0]", "[0, 1, 0]", "0", "1.5"),
            "eta_i",
            "positive",
        ),
        (
            ray("[1, -1, 0]", "[0, 1, 0]", "1", "-1.33"),
            "eta_t",
            "positive",
        ),
        (
            ray("[1, -1, 0]", "[0, 1, 0]", "1", "40"),
            "eta_t",
            "maximum",
        ),
        (
            ray("[1, -1e5, 0]", "[0, 1, 0]", "1", "1.5"),
            "incident[1]",
            "",
        ),
        (ray("[1, -1]", "[0, 1, 0]", "1", "1.5"), "incident", ""),
        (
            r#"{"incident": [1, -1, 0], "normal": [0, 1, 0], "eta_i": 1, "eta_t": 1.5, "n": 2}"#
                .to_owned(),
            "",
            "n",
        ),
    ] {
        let error = algorithm
            .start_text(&text)
            .err()
            .expect("refused")
            .to_string();
        if !field.is_empty() {
            assert!(error.contains(&format!("`{field}`")), "{text}: {error}");
        }
        assert!(error.contains(words), "{text}: {error}");
    }
    // NaN cannot be written in JSON; the library refuses it all the same.
    let mut input = Refraction::example_input();
    input.incident[0] = f64::NAN;
    assert!(
        input
            .validated()
            .expect_err("NaN")
            .to_string()
            .contains("`incident[0]`")
    );
    let mut input = Refraction::example_input();
    input.eta_i = f64::NAN;
    assert!(
        input
            .validated()
            .expect_err("NaN")
            .to_string()
            .contains("`eta_i`")
    );
}
