//! Share links: every link the app wrote before inputs described themselves still opens the same
//! input, and every input's link reads back to it.

use serde_json::Value;
use stepwise_core::Link;
use stepwise_core::edit::{FieldKind, LinkReader};

/// The links snapshotted from the app's per-algorithm link code (examples, presets, README).
const SNAPSHOT: &str = include_str!("data/link_snapshot.json");

fn decode(hash: &str) -> (Link, Value) {
    let link = Link::parse(hash)
        .unwrap_or_else(|e| panic!("{hash}: {e}"))
        .expect("a link");
    let algorithm = stepwise_algorithms::find(&link.id).expect("registered");
    let input = algorithm
        .input_from_link(&link)
        .unwrap_or_else(|e| panic!("{hash}: {e}"));
    (link, input.to_json())
}

#[test]
fn every_snapshotted_link_decodes_to_the_same_input() {
    let entries: Vec<Value> = serde_json::from_str(SNAPSHOT).expect("snapshot");
    assert!(entries.len() > 200, "{}", entries.len());
    let mut rewritten = 0;
    for entry in &entries {
        let hash = entry["link"].as_str().expect("link");
        let (link, input) = decode(hash);
        assert_eq!(input, entry["input"], "{hash}");
        if entry["written_by_app"] == Value::Bool(true) {
            let algorithm = stepwise_algorithms::find(&link.id).expect("registered");
            let mut typed = algorithm.input(&input).expect("input");
            let again = Link::of(&link.id, &mut *typed, link.step).to_hash();
            assert_eq!(again, hash);
            rewritten += 1;
        }
    }
    assert!(rewritten > 200, "{rewritten}");
}

#[test]
fn every_preset_and_example_round_trips_through_its_link() {
    let mut count = 0;
    for algorithm in stepwise_algorithms::registry() {
        let id = algorithm.meta().id;
        let mut inputs = algorithm.presets();
        inputs.push(("example", algorithm.example()));
        for (name, mut input) in inputs {
            let hash = Link::of(id, &mut *input, Some(3)).to_hash();
            let (link, decoded) = decode(&hash);
            assert_eq!(decoded, input.to_json(), "{id} {name}: {hash}");
            assert_eq!(link.step, Some(3));
            assert!(input.start().is_ok(), "{id} {name} does not start");
            count += 1;
        }
    }
    assert!(count > 100, "{count}");
}

#[test]
fn bad_links_name_the_key() {
    let bresenham = stepwise_algorithms::find("line.bresenham").expect("registered");
    for (hash, expected) in [
        ("#line.bresenham?from=0,0", "lacks `to`"),
        (
            "#line.bresenham?from=0,0&to=1",
            "`to=1` is not 2 whole numbers x,y",
        ),
        ("#line.bresenham?from=0,0&to=a,b", "`to=a,b`"),
        ("#line.bresenham?from=0,0&to=1,2&colour=red", "`colour`"),
    ] {
        let link = Link::parse(hash).expect("parses").expect("a link");
        let error = bresenham
            .input_from_link(&link)
            .err()
            .expect("refused")
            .to_string();
        assert!(error.contains(expected), "{hash}: {error}");
    }
    let circle = stepwise_algorithms::find("circle.midpoint").expect("registered");
    let link = Link::parse("#circle.midpoint?center=0,0&r=3&variant=cubic")
        .expect("parses")
        .expect("a link");
    let error = circle
        .input_from_link(&link)
        .err()
        .expect("refused")
        .to_string();
    assert!(
        error.contains("one of float, integer, second-order"),
        "{error}"
    );
    // A parse that fails leaves nothing half-read behind: the reader reports the first problem.
    let mut input = bresenham.example();
    let params = vec![("from".to_owned(), "x".to_owned())];
    assert!(LinkReader::read(&params, &mut *input).is_err());
}

#[test]
fn schemas_name_the_json_fields() {
    for algorithm in stepwise_algorithms::registry() {
        let id = algorithm.meta().id;
        // Describing an input switches its optional fields on (with their defaults), so the JSON
        // of the described input holds every field of the schema.
        let mut input = algorithm.example();
        let schema = stepwise_core::edit::Schema::of(&mut *input);
        assert_eq!(schema, algorithm.schema(), "{id}");
        assert!(!schema.is_empty(), "{id}");
        let json = input.to_json();
        for field in &schema {
            // A name is a JSON path: `material.kd`, `lights[1].spot.p`.
            let found = field
                .name
                .split('.')
                .try_fold(&json, |value, part| {
                    let (key, indices) = part.split_once('[').unwrap_or((part, ""));
                    let mut value = if key.is_empty() {
                        value
                    } else {
                        value.get(key)?
                    };
                    for index in indices.split('[').filter(|i| !i.is_empty()) {
                        value = value.get(index.trim_end_matches(']').parse::<usize>().ok()?)?;
                    }
                    Some(value)
                })
                .is_some();
            // PolygonInput's `v` is `vertices` or `polygons`; every other name is a JSON path.
            assert!(
                found || field.key == "v",
                "{id}: `{}` is not in {json}",
                field.name
            );
            if let FieldKind::Choice { options } = &field.kind {
                assert!(
                    options.iter().all(|o| !o.name.is_empty()),
                    "{id}: {}",
                    field.name
                );
            }
        }
    }
}

/// Every number in `value`, with its JSON path.
fn numbers(value: &Value, path: &str, out: &mut Vec<(String, f64)>) {
    match value {
        Value::Number(number) => out.extend(number.as_f64().map(|n| (path.to_owned(), n))),
        Value::Array(items) => {
            for (index, item) in items.iter().enumerate() {
                numbers(item, &format!("{path}[{index}]"), out);
            }
        }
        Value::Object(fields) => {
            for (key, item) in fields {
                numbers(item, &format!("{path}.{key}"), out);
            }
        }
        _ => {}
    }
}

/// The numbers a student reads in the input's text fields and links are short: no example or
/// preset has a value with more than five decimals (Weiler-Atherton's strips showed 17 digits;
/// the NTSC white's chromaticity has five).
#[test]
fn examples_and_presets_have_short_numbers() {
    let mut long = Vec::new();
    for algorithm in stepwise_algorithms::registry() {
        let id = algorithm.meta().id;
        let mut inputs = vec![("example".to_owned(), algorithm.example())];
        inputs.extend(
            algorithm
                .presets()
                .into_iter()
                .map(|(name, input)| (name.to_owned(), input)),
        );
        for (name, input) in inputs {
            let mut found = Vec::new();
            numbers(&input.to_json(), "", &mut found);
            for (path, number) in found {
                let text = stepwise_core::edit::real_text(number);
                let decimals = text
                    .split_once('.')
                    .map_or(0, |(_, fraction)| fraction.len());
                if decimals > 5 {
                    long.push(format!("{id} {name}{path} = {text}"));
                }
            }
        }
    }
    assert!(
        long.is_empty(),
        "{} long numbers:\n{}",
        long.len(),
        long.join("\n")
    );
}
