use serde_json::{Value, json};
use stepwise_core::InputError;

use super::slab::{BoxInput, slab_test};
use super::sphere::{SphereInput, sphere_test};
use crate::testing::{Rng, output_at_end, with_value};

fn interval(output: &Value) -> Option<[f64; 2]> {
    assert_eq!(
        output["hit"].as_bool(),
        Some(!output["t"].is_null()),
        "{output}"
    );
    serde_json::from_value(output["t"].clone()).expect("null or [t_near, t_far]")
}

fn start_error(id: &str, input: &Value) -> InputError {
    match crate::find(id).expect("registered").start(input) {
        Ok(_) => panic!("{id} accepted {input}"),
        Err(error) => error,
    }
}

fn field_of(error: &InputError) -> String {
    match error {
        InputError::Field { field, .. } => field.clone(),
        other => panic!("not a field error: {other}"),
    }
}

#[test]
fn the_box_presets_give_the_worked_out_intervals() {
    let expected: [Option<[f64; 2]>; 8] = [
        // x enters at (1 - -1) / 2 = 1, y leaves at (3 - 0.5) / 1.5 = 5/3.
        Some([1.0, 5.0 / 3.0]),
        // Parallel to y and z and inside both: the x slab alone, [1, 4].
        Some([1.0, 4.0]),
        None,
        // On the plane y = 3: inside.
        Some([1.0, 4.0]),
        // Grazing the edge x = 1, y = 3 at t = 1.
        Some([1.0, 1.0]),
        None,
        // From inside: back to t = -2, forward to x = 1 at t = 1.
        Some([-2.0, 1.0]),
        None,
    ];
    let presets = super::slab::presets::all();
    assert_eq!(presets.len(), expected.len());
    for ((name, input), want) in presets.iter().zip(expected) {
        let got = interval(&output_at_end("ray.box", input));
        assert_eq!(got, want, "{name}");
        assert_eq!(slab_test(input), want, "{name}: the plain test");
    }
}

#[test]
fn the_stepped_slab_test_equals_the_plain_one_on_random_rays() {
    let mut rng = Rng(0x51ab_5eed);
    let mut hits = 0;
    for case in 0..600 {
        let min = rng.vector(2.0);
        let size = rng.vector_in(0.0, 3.0);
        let mut origin = rng.vector(5.0);
        if case % 7 == 0 {
            origin[0] = min[0] + size[0];
        }
        // Half the rays aim at a point near the box, the others anywhere.
        let mut direction = if case % 2 == 0 {
            let target = rng.vector_in(0.0, 1.2);
            std::array::from_fn(|k| min[k] + target[k] * size[k] - origin[k])
        } else {
            rng.vector(3.0)
        };
        // A third of the rays have a zero component, some with the origin on a plane.
        if case % 3 == 0 {
            direction[case % 2] = 0.0;
        }
        if direction == [0.0; 3] {
            direction[2] = 1.0;
        }
        let input = BoxInput {
            origin,
            direction,
            bounds: super::slab::Extent {
                min,
                max: std::array::from_fn(|k| min[k] + size[k]),
            },
        };
        let got = interval(&output_at_end("ray.box", &input));
        assert_eq!(got, slab_test(&input), "{input:?}");
        if let Some([near, far]) = got {
            hits += 1;
            assert!(near <= far && far >= 0.0);
            // The points inside the interval are in the box (up to rounding).
            let mid = super::slab::point_at(&input, f64::midpoint(near.max(0.0), far));
            for (k, coordinate) in mid.iter().enumerate() {
                assert!(*coordinate >= input.bounds.min[k] - 1e-9, "{input:?}");
                assert!(*coordinate <= input.bounds.max[k] + 1e-9, "{input:?}");
            }
        }
    }
    assert!(hits > 60, "{hits} hits");
}

#[test]
fn the_sphere_presets_give_the_worked_out_roots() {
    let presets = super::sphere::presets::all();
    let got: Vec<Option<[f64; 2]>> = presets
        .iter()
        .map(|(_, input)| interval(&output_at_end("ray.sphere", input)))
        .collect();
    // Through: |(t, t/4) - (6, 2)|² = 4, 17/16 t² - 13 t + 36 = 0.
    let (a, b, c) = (17.0 / 16.0, -13.0, 36.0_f64);
    let root = (b * b - 4.0 * a * c).sqrt();
    let through = got[0].expect("a hit");
    assert!((through[0] - (-b - root) / (2.0 * a)).abs() < 1e-12);
    assert!((through[1] - (-b + root) / (2.0 * a)).abs() < 1e-12);
    assert_eq!(got[1], None, "passing by");
    assert_eq!(got[2], Some([6.0, 6.0]), "touching at (6, 0)");
    let inside = got[3].expect("a hit from inside");
    assert!(inside[0] < 0.0 && inside[1] > 0.0);
    assert_eq!(got[4], None, "behind");
    // Just off the surface: the small root is c / q, about 1.25e-3, and both points lie on the
    // sphere to rounding.
    let off = got[5].expect("a hit");
    let input = &presets[5].1;
    let at = |t: f64| -> f64 {
        (0..3)
            .map(|k| (input.origin[k] + t * input.direction[k] - input.center[k]).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    assert!((at(off[0]) - 2.0).abs() < 1e-15, "{}", at(off[0]) - 2.0);
    assert!((at(off[1]) - 2.0).abs() < 1e-14);
}

#[test]
fn random_rays_meet_random_spheres_where_the_closed_form_says() {
    let mut rng = Rng(0x5fe7_e5ee_d001);
    let mut hits = 0;
    for _ in 0..600 {
        let (origin, center, radius) = (rng.vector(6.0), rng.vector(4.0), rng.real(0.1, 4.0));
        // Most rays aim near the sphere.
        let aim = rng.vector(1.5 * radius);
        let direction = std::array::from_fn(|k| center[k] + aim[k] - origin[k]);
        let input = SphereInput {
            origin,
            direction,
            center,
            radius,
        };
        if input.validated().is_err() {
            continue;
        }
        let got = interval(&output_at_end("ray.sphere", &input));
        assert_eq!(got, sphere_test(&input));
        // The textbook formula, written out here.
        let l: Vec<f64> = (0..3).map(|k| input.origin[k] - input.center[k]).collect();
        let d = input.direction;
        let a = d.iter().map(|x| x * x).sum::<f64>();
        let b = 2.0 * (0..3).map(|k| d[k] * l[k]).sum::<f64>();
        let c = l.iter().map(|x| x * x).sum::<f64>() - input.radius * input.radius;
        let disc = b * b - 4.0 * a * c;
        if disc.abs() < 1e-9 {
            continue;
        }
        let expected = (disc > 0.0)
            .then(|| {
                let root = disc.sqrt();
                [(-b - root) / (2.0 * a), (-b + root) / (2.0 * a)]
            })
            .filter(|[_, t1]| *t1 >= 0.0);
        match (got, expected) {
            (Some(g), Some(e)) => {
                hits += 1;
                for k in 0..2 {
                    assert!((g[k] - e[k]).abs() < 1e-9 * (1.0 + e[k].abs()), "{input:?}");
                }
            }
            (None, None) => {}
            _ => panic!("{input:?}: {got:?} against {expected:?}"),
        }
    }
    assert!(hits > 50, "{hits} hits");
}

#[test]
fn bad_rays_boxes_and_spheres_are_refused_naming_the_field() {
    let ray_box = serde_json::to_value(super::slab::presets::through()).expect("json");
    for (path, value, field) in [
        (&["direction"][..], json!([0, 0, 0]), "direction"),
        (&["direction", "1"][..], json!(1e-310), "direction[1]"),
        // Not zero, only small: named as too small, not as no direction.
        (&["direction"][..], json!([1e-200, 0, 0]), "direction[0]"),
        (&["origin", "2"][..], json!(1e9), "origin[2]"),
        (&["box", "max", "1"][..], json!(0.5), "box.max[1]"),
    ] {
        let error = start_error("ray.box", &with_value(&ray_box, path, value));
        assert_eq!(field_of(&error), field, "{error}");
    }
    let sphere = serde_json::to_value(&super::sphere::presets::all()[0].1).expect("json");
    for (path, value, field) in [
        (&["direction"][..], json!([0.0, -0.0, 0.0]), "direction"),
        (&["radius"][..], json!(-1), "radius"),
        (&["radius"][..], json!(0), "radius"),
        (&["center", "0"][..], json!(2000), "center[0]"),
    ] {
        let error = start_error("ray.sphere", &with_value(&sphere, path, value));
        assert_eq!(field_of(&error), field, "{error}");
    }
    // A box with no thickness is a slab of width 0, and allowed.
    let flat = with_value(&ray_box, &["box", "max", "2"], json!(1.0));
    assert!(
        crate::find("ray.box")
            .expect("registered")
            .start(&flat)
            .is_ok()
    );
}

#[test]
fn a_plane_met_at_the_origin_gives_zero_not_minus_zero() {
    // Leaving through x = l_x = 1 at the origin, with d_x < 0: (1 - 1) / -1 = -0.
    let input = BoxInput {
        origin: [1.0, 2.0, 1.5],
        direction: [-1.0, 0.0, 0.0],
        bounds: super::slab::Extent {
            min: [1.0, 1.0, 1.0],
            max: [4.0, 3.0, 2.0],
        },
    };
    let output = output_at_end("ray.box", &input);
    assert_eq!(output["t"].to_string(), "[-3.0,0.0]");
}
