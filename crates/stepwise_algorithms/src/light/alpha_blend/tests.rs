use serde_json::{Value, json};
use stepwise_core::edit::Lines;

use super::*;
use crate::testing::Rng;

fn colour_of(input: &AlphaBlendInput) -> [f64; 3] {
    let output = crate::testing::output_at_end("light.alpha_blend", input);
    serde_json::from_value(output["color"].clone()).expect("a colour")
}

fn random_layers(rng: &mut Rng, count: usize) -> Vec<Layer> {
    (0..count)
        .map(|_| Layer {
            color: rng.vector_in(0.0, 1.0),
            alpha: rng.real(0.0, 1.0),
        })
        .collect()
}

/// An independent reference: each colour channel as light travelling from the background to
/// the eye, each layer absorbing the fraction α of what passes and emitting α I.
fn reference(layers: &[Layer], background: [f64; 3]) -> [f64; 3] {
    let mut light = background;
    for layer in layers.iter().rev() {
        for (channel, value) in light.iter_mut().enumerate() {
            let absorbed = layer.alpha * *value;
            *value = *value - absorbed + layer.alpha * layer.color[channel];
        }
    }
    light
}

fn near(a: [f64; 3], b: [f64; 3], tolerance: f64) -> bool {
    (0..3).all(|k| (a[k] - b[k]).abs() <= tolerance)
}

#[test]
fn both_orders_and_the_closed_form_agree_with_a_reference_on_random_layers() {
    let mut rng = Rng(0x243f_6a88_85a3_08d3);
    for case in 0..300 {
        let count = 1 + case % MAX_LAYERS;
        let layers = random_layers(&mut rng, count);
        let background = rng.vector_in(0.0, 1.0);
        let want = reference(&layers, background);
        // (8.27) with its products, term by term, written here once more.
        let mut sum = [0.0; 3];
        for i in 0..=count {
            let (colour, alpha) = layers
                .get(i)
                .map_or((background, 1.0), |layer| (layer.color, layer.alpha));
            let mut product = 1.0;
            for layer in &layers[..i] {
                product *= 1.0 - layer.alpha;
            }
            for k in 0..3 {
                sum[k] += alpha * colour[k] * product;
            }
        }
        assert!(near(sum, want, 1e-12), "{layers:?}");
        for order in [Order::FrontToBack, Order::BackToFront] {
            let input = AlphaBlendInput {
                layers: Layers(layers.clone()),
                background,
                order,
            };
            let got = colour_of(&input);
            assert!(near(got, want, 1e-12), "{order:?} {got:?} {want:?}");
        }
        assert!(near(closed_form(&layers, background), want, 1e-12));
        // The weights, background included, add up to 1.
        let total: f64 = (0..=count).map(|i| weight(&layers, i)).sum();
        assert!((total - 1.0).abs() < 1e-12);
    }
}

#[test]
fn the_script_two_polygon_case() {
    // I = α_1 I_1 + (1 - α_1) I_2 with P_2 opaque: the background does not show.
    let input = presets::two_polygons();
    let [p1, p2] = [input.layers.0[0], input.layers.0[1]];
    let want = [0, 1, 2].map(|k| p1.alpha * p1.color[k] + (1.0 - p1.alpha) * p2.color[k]);
    assert!(near(colour_of(&input), want, 1e-12));
    let mut other = input.clone();
    other.background = [0.0, 0.0, 0.0];
    assert!(near(colour_of(&other), want, 1e-12));
}

#[test]
fn swapping_neighbours_changes_the_colour_by_the_predicted_amount() {
    let mut rng = Rng(0x1319_8a2e_0370_7344);
    let mut changed = 0;
    for _ in 0..200 {
        let count = 2 + (rng.bits() % 6) as usize;
        let layers = random_layers(&mut rng, count);
        let background = rng.vector_in(0.0, 1.0);
        let k = (rng.bits() as usize) % (count - 1);
        let mut swapped = layers.clone();
        swapped.swap(k, k + 1);
        let given = reference(&layers, background);
        let other = reference(&swapped, background);
        let (a, b) = (layers[k], layers[k + 1]);
        let in_front: f64 = layers[..k].iter().map(|l| 1.0 - l.alpha).product();
        for j in 0..3 {
            let predicted = in_front * a.alpha * b.alpha * (a.color[j] - b.color[j]);
            assert!((given[j] - other[j] - predicted).abs() < 1e-12);
        }
        if !near(given, other, 1e-6) {
            changed += 1;
        }
        // The run says the same, and its swapped result is the reference's.
        let input = AlphaBlendInput {
            layers: Layers(layers.clone()),
            background,
            order: Order::FrontToBack,
        };
        let state = run(&input);
        let comparison = state
            .last()
            .comparison
            .clone()
            .expect("compared at the end");
        assert!(near(comparison.swaps[k], other, 1e-12));
    }
    assert!(changed > 150, "{changed}");
    // Two filters of different colours and alphas: the order shows.
    let filters = presets::filters();
    let swapped = presets::filters_swapped();
    assert!(!near(colour_of(&filters), colour_of(&swapped), 1e-3));
    // Same colour, different alphas: swapping changes nothing (the difference needs I_k ≠ I_k+1).
    let grey = |alpha| Layer {
        color: [0.4, 0.4, 0.4],
        alpha,
    };
    let white = [1.0; 3];
    assert!(near(
        back_to_front(&[grey(0.2), grey(0.7)], white),
        back_to_front(&[grey(0.7), grey(0.2)], white),
        1e-12
    ));
}

#[test]
fn clear_layers_change_nothing() {
    let mut rng = Rng(0xa409_3822_299f_31d0);
    for _ in 0..100 {
        let layers = random_layers(&mut rng, 4);
        let background = rng.vector_in(0.0, 1.0);
        let mut with_clear = layers.clone();
        let at = (rng.bits() % 5) as usize;
        with_clear.insert(
            at,
            Layer {
                color: rng.vector_in(0.0, 1.0),
                alpha: 0.0,
            },
        );
        let input = |layers: Vec<Layer>| AlphaBlendInput {
            layers: Layers(layers),
            background,
            order: Order::FrontToBack,
        };
        assert!(near(
            colour_of(&input(layers)),
            colour_of(&input(with_clear)),
            1e-12
        ));
    }
}

#[test]
fn an_opaque_layer_stops_the_front_to_back_run_and_says_so() {
    let input = presets::opaque();
    let algorithm = crate::find("light.alpha_blend").expect("registered");
    let mut run = algorithm
        .start(&serde_json::to_value(&input).expect("json"))
        .expect("valid");
    // Start, layer 1, layer 2 (opaque), hidden, return.
    assert_eq!(run.total_steps(), 5);
    run.seek(4);
    let narration = run.info().narration;
    assert!(
        narration.contains("layers 3 and 4 and the background are hidden"),
        "{narration}"
    );
    let want = over(&input.layers.0[0], input.layers.0[1].color);
    assert!(near(colour_of(&input), want, 1e-12));
    // Back to front passes every layer, and ends in the same colour.
    let back = AlphaBlendInput {
        order: Order::BackToFront,
        ..input
    };
    assert!(near(colour_of(&back), want, 1e-12));
}

#[test]
fn the_last_narration_compares_the_other_order_and_a_swap() {
    let algorithm = crate::find("light.alpha_blend").expect("registered");
    for input in [presets::filters(), presets::filters_back_to_front()] {
        let mut run = algorithm
            .start(&serde_json::to_value(&input).expect("json"))
            .expect("valid");
        run.seek(run.total_steps());
        let narration = run.info().narration;
        assert!(
            narration.contains("the order of evaluation does not matter"),
            "{narration}"
        );
        assert!(narration.contains("layers 1 and 2 swapped"), "{narration}");
        let swapped = colour_of(&presets::filters_swapped());
        assert!(
            narration.contains(&crate::color::triple(swapped)),
            "{narration}"
        );
    }
}

#[test]
fn layers_read_and_write_as_lines() {
    let mut layers = Layers::default();
    layers
        .set_lines(&["1 0 0 0.5", "", "0, 0.25, 1, 1"])
        .expect("two layers");
    assert_eq!(
        layers.0,
        vec![
            Layer {
                color: [1.0, 0.0, 0.0],
                alpha: 0.5
            },
            Layer {
                color: [0.0, 0.25, 1.0],
                alpha: 1.0
            }
        ]
    );
    assert_eq!(layers.lines(), ["1 0 0 0.5", "0 0.25 1 1"]);
    let error = layers.set_lines(&["1 0 0"]).expect_err("three numbers");
    assert!(error.contains("line 1"), "{error}");
    assert!(layers.set_lines(&["1 0 0 0.5 2"]).is_err());
    assert_eq!(layers.0.len(), 2, "unchanged after a refused line");
}

#[test]
fn outputs_are_null_until_computed() {
    let algorithm = crate::find("light.alpha_blend").expect("registered");
    let mut run = algorithm
        .start_text(
            r#"{"layers": [{"color": [1, 0, 0], "alpha": 0.5}, {"color": [0, 0, 1], "alpha": 0.5}], "background": [1, 1, 1]}"#,
        )
        .expect("valid");
    assert_eq!(run.output(), json!({"color": null}));
    run.seek(run.total_steps() - 1);
    assert_eq!(run.output(), json!({"color": null}));
    run.seek(run.total_steps());
    assert_eq!(run.output(), json!({"color": [0.75, 0.25, 0.5]}));
}

#[test]
fn bad_input_names_the_field() {
    let algorithm = crate::find("light.alpha_blend").expect("registered");
    let blend = |layers: &str, background: &str| {
        format!(r#"{{"layers": {layers}, "background": {background}}}"#)
    };
    let many = format!(
        "[{}]",
        vec![r#"{"color": [0, 0, 0], "alpha": 0.1}"#; MAX_LAYERS + 1].join(", ")
    );
    for (text, field, words) in [
        (blend("[]", "[1, 1, 1]"), "layers", "at least one"),
        (blend(&many, "[1, 1, 1]"), "layers", "17 layers"),
        (
            blend(r#"[{"color": [1, 0, 0], "alpha": 1.5}]"#, "[1, 1, 1]"),
            "layers[0].alpha",
            "0..=1",
        ),
        (
            blend(
                r#"[{"color": [1, 0, 0], "alpha": 0.5}, {"color": [1, 0, 0], "alpha": -0.1}]"#,
                "[1, 1, 1]",
            ),
            "layers[1].alpha",
            "0..=1",
        ),
        (
            blend(
                r#"[{"color": [1, 0, 0], "alpha": 0.5}, {"color": [0, 2, 0], "alpha": 0.5}]"#,
                "[1, 1, 1]",
            ),
            "layers[1].color[1]",
            "0..=1",
        ),
        (
            blend(r#"[{"color": [1, 0, 0], "alpha": 0.5}]"#, "[1, 1, -1]"),
            "background[2]",
            "0..=1",
        ),
        (
            blend(r#"[{"color": [1, 0], "alpha": 0.5}]"#, "[1, 1, 1]"),
            "",
            "",
        ),
        (
            r#"{"layers": [{"color": [1, 0, 0], "alpha": 0.5}], "background": [1, 1, 1], "order": "sideways"}"#
                .to_owned(),
            "",
            "sideways",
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
    let mut input = presets::filters();
    input.layers.0[2].alpha = f64::NAN;
    let error = input.validated().expect_err("NaN").to_string();
    assert!(error.contains("`layers[2].alpha`"), "{error}");
    let mut input = presets::filters();
    input.background[0] = f64::INFINITY;
    let error = input.validated().expect_err("inf").to_string();
    assert!(error.contains("`background[0]`"), "{error}");
}

#[test]
fn every_preset_runs_and_the_weights_table_has_a_row_per_layer_and_the_background() {
    for (name, input) in AlphaBlend::presets() {
        let json: Value = serde_json::to_value(&input).expect("json");
        let algorithm = crate::find("light.alpha_blend").expect("registered");
        let mut run = algorithm.start(&json).expect(name);
        run.seek(run.total_steps());
        let scene = run.scene();
        let table = scene
            .panels
            .iter()
            .find_map(|panel| match panel {
                stepwise_core::Panel::Table(table) => Some(table),
                _ => None,
            })
            .expect("a weights table");
        assert_eq!(table.rows.len(), input.layers.0.len() + 1, "{name}");
        assert!(
            !run.info().tables.is_empty(),
            "{name}: the order table at the end"
        );
    }
}
