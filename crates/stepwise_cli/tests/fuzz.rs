//! Fuzz targets for the decoders, run in-process with generated inputs: share links (the whole
//! hash), every algorithm's JSON input, and the CLI's arguments. Each input must decode without a
//! panic within 1 s, and the app and the CLI must agree: an input one side accepts, the other
//! accepts too, as the same input.
//!
//! `STEPWISE_FUZZ=<inputs per target>` sets the count (default 2,000, the short run of `cargo test`);
//! `cargo xtask fuzz` runs 1,000,000 per target in release. `STEPWISE_FUZZ_SEED` picks the seed
//! (default fixed, so a failure reproduces). Inputs that once failed are kept in
//! `tests/data/fuzz_regressions.json` and run first.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::{Duration, Instant};

use serde_json::{Value, json};
use stepwise_core::edit::Random;
use stepwise_core::{Algorithm, Link};

/// The longest one input may take to decode (a link or a JSON input), or a CLI command other than
/// `export` to run: 1 s in the release build of `cargo xtask fuzz`; the unoptimized short run of
/// `cargo test` is about ten times slower.
const HANG: Duration = Duration::from_secs(if cfg!(debug_assertions) { 10 } else { 1 });

/// The longest the whole check of a decoded input may take, building its run (validation)
/// included: the bounded-run benchmark holds every run under 2 s; this leaves room for a loaded
/// machine.
const BUILD_LIMIT: Duration = Duration::from_secs(if cfg!(debug_assertions) { 60 } else { 10 });

/// The longest an `export` or `run --events` command line may take: drawing up to 2,000 GIF frames
/// or writing 100,000 step records is work, not a hang (the slowest is reported).
const EXPORT_LIMIT: Duration = Duration::from_secs(30);

fn count() -> usize {
    std::env::var("STEPWISE_FUZZ")
        .ok()
        .and_then(|n| n.replace('_', "").parse().ok())
        .unwrap_or(2_000)
}

/// Prints how far a long run has got, every 100,000 inputs.
fn progress(target: &str, done: usize, total: usize) {
    if done > 0 && done.is_multiple_of(100_000) {
        println!("fuzz {target}: {done} of {total} inputs");
    }
}

/// A small fast generator (xorshift64*).
struct Rng(u64);

impl Rng {
    fn new(salt: u64) -> Self {
        let seed = std::env::var("STEPWISE_FUZZ_SEED")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(0x5eed_1234_abcd_ef01_u64);
        Self((seed ^ salt.wrapping_mul(0x9e37_79b9_7f4a_7c15)) | 1)
    }

    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }

    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

/// Numbers and words that break careless decoders.
const NASTY: &[&str] = &[
    "",
    "0",
    "-0",
    "1e309",
    "-1e309",
    "NaN",
    "inf",
    "1e-320",
    "18446744073709551616",
    "-9223372036854775809",
    "2147483648",
    "0x10",
    "1,2,3,4,5,6,7,8",
    ",,",
    "1;2",
    "%",
    "%zz",
    "%00",
    "%E2%82%AC",
    "€",
    "λ",
    "\u{0}",
    "true",
    "null",
    "[]",
    "{}",
    "1.5",
    "-1048577",
    "4294967296",
    "99999999999",
    "1e5",
    "--",
    "?",
    "&",
    "=",
    "#",
];

/// Every algorithm's example and presets as (id, JSON input, link).
fn corpus(registry: &[Box<dyn Algorithm>]) -> Vec<(String, Value, String)> {
    let mut found = Vec::new();
    for algorithm in registry {
        let id = algorithm.meta().id;
        let mut inputs = vec![algorithm.example()];
        inputs.extend(algorithm.presets().into_iter().map(|(_, input)| input));
        for mut input in inputs {
            let json = input.to_json();
            let link = Link::of(id, &mut *input, None).to_hash();
            found.push((id.to_owned(), json, link));
        }
    }
    let snapshot: Value = serde_json::from_str(include_str!(
        "../../stepwise_algorithms/tests/data/link_snapshot.json"
    ))
    .expect("the link snapshot parses");
    for entry in snapshot.as_array().into_iter().flatten() {
        if let (Some(link), Some(input)) = (entry["link"].as_str(), entry.get("input"))
            && let Ok(Some(parsed)) = Link::parse(link)
        {
            found.push((parsed.id, input.clone(), link.to_owned()));
        }
    }
    found
}

fn regressions(target: &str) -> Vec<String> {
    let text = include_str!("data/fuzz_regressions.json");
    let all: Value = serde_json::from_str(text).expect("the regression file parses");
    all[target]
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(|v| v.as_str().map(str::to_owned))
        .collect()
}

/// A mutation of a share link's text.
fn mutate_link(rng: &mut Rng, link: &str, corpus: &[(String, Value, String)]) -> String {
    let mut text: Vec<char> = link.chars().collect();
    for _ in 0..=rng.below(4) {
        match rng.below(9) {
            0 if !text.is_empty() => {
                let at = rng.below(text.len());
                text.remove(at);
            }
            1 => {
                let at = rng.below(text.len() + 1);
                let c = *rng.pick(&[
                    '&', '=', ',', '?', '#', '%', '-', '.', 'e', '0', '9', ' ', 'λ',
                ]);
                text.insert(at, c);
            }
            2 if !text.is_empty() => {
                let at = rng.below(text.len());
                text.truncate(at);
            }
            3 => {
                // Replace a value with a nasty one.
                let joined: String = text.iter().collect();
                if let Some(eq) = joined.match_indices('=').nth(rng.below(4)).map(|(i, _)| i) {
                    let end = joined[eq + 1..]
                        .find('&')
                        .map_or(joined.len(), |e| eq + 1 + e);
                    let replaced =
                        format!("{}{}{}", &joined[..=eq], rng.pick(NASTY), &joined[end..]);
                    text = replaced.chars().collect();
                }
            }
            4 => {
                // A parameter from another algorithm's link.
                let other = &rng.pick(corpus).2;
                if let Some((_, params)) = other.split_once('?') {
                    let param = rng.pick(&params.split('&').collect::<Vec<_>>()).to_owned();
                    text.extend(format!("&{param}").chars());
                }
            }
            5 => text.extend(format!("&step={}", rng.pick(NASTY)).chars()),
            6 => {
                // Another algorithm's id with this link's parameters.
                let joined: String = text.iter().collect();
                let other = &rng.pick(corpus).0;
                let rest = joined.split_once('?').map_or("", |(_, rest)| rest);
                text = format!("#{other}?{rest}").chars().collect();
            }
            7 => {
                let joined: String = text.iter().collect();
                text = format!("{joined}{joined}").chars().collect();
            }
            _ => {
                if !text.is_empty() {
                    let at = rng.below(text.len());
                    text[at] = char::from(b' ' + (rng.below(95) as u8));
                }
            }
        }
    }
    text.into_iter().collect()
}

/// The link of an algorithm's example with every field set by the [`Random`] editor.
fn random_link(rng: &mut Rng, registry: &[Box<dyn Algorithm>]) -> String {
    let algorithm = rng.pick(registry);
    let mut input = algorithm.example();
    let mut next = || rng.next();
    input.edit(&mut Random::new(&mut next));
    Link::of(algorithm.meta().id, &mut *input, None).to_hash()
}

/// A mutation of a JSON input.
fn mutate_json(rng: &mut Rng, value: &Value, depth: usize) -> Value {
    let leaf = || -> Value { Value::Null };
    match value {
        Value::Object(map) if depth < 4 => {
            let mut map = map.clone();
            let keys: Vec<String> = map.keys().cloned().collect();
            match rng.below(6) {
                0 if !keys.is_empty() => {
                    map.remove(rng.pick(&keys));
                }
                1 => {
                    map.insert("unknown_field".to_owned(), json!(1));
                }
                _ if !keys.is_empty() => {
                    let key = rng.pick(&keys).clone();
                    let inner = mutate_json(rng, &map[&key], depth + 1);
                    map.insert(key, inner);
                }
                _ => {}
            }
            Value::Object(map)
        }
        Value::Array(items) if depth < 5 => {
            let mut items = items.clone();
            match rng.below(6) {
                0 => items.clear(),
                1 if !items.is_empty() => {
                    items.truncate(rng.below(items.len()));
                }
                2 if !items.is_empty() => {
                    let copy = items[rng.below(items.len())].clone();
                    for _ in 0..rng.below(40) {
                        items.push(copy.clone());
                    }
                }
                _ if !items.is_empty() => {
                    let at = rng.below(items.len());
                    items[at] = mutate_json(rng, &items[at], depth + 1);
                }
                _ => items.push(json!(0)),
            }
            Value::Array(items)
        }
        _ => match rng.below(12) {
            0 => json!(1e308),
            1 => json!(-1e308),
            2 => json!(u64::MAX),
            3 => json!(i64::MIN),
            4 => json!("12"),
            5 => json!([]),
            6 => json!({}),
            7 => leaf(),
            8 => json!(true),
            9 => json!(1_048_577),
            10 => json!(-0.0),
            _ => match value.as_f64() {
                Some(number) => json!(number * (rng.below(2000) as f64 - 1000.0) / 10.0),
                None => json!(rng.below(100)),
            },
        },
    }
}

/// Decodes `text` as the app does when it opens a link; if it is accepted, checks that the CLI
/// accepts the same input as JSON and writes the same link. Returns whether the app accepted it.
fn check_link(registry: &[Box<dyn Algorithm>], text: &str, start: bool) -> Result<bool, String> {
    let decoding = Instant::now();
    let decoded = Link::parse(text).ok().flatten().and_then(|link| {
        let algorithm = registry.iter().find(|a| a.meta().id == link.id)?;
        let input = algorithm.input_from_link(&link).ok()?;
        Some((link, algorithm, input))
    });
    if decoding.elapsed() > HANG {
        return Err(format!(
            "decoding {text:?} took {} ms",
            decoding.elapsed().as_millis()
        ));
    }
    let Some((link, algorithm, mut input)) = decoded else {
        return Ok(false);
    };
    if start && input.start().is_err() {
        return Ok(false);
    }
    let json = input.to_json();
    let mut cli_input = algorithm
        .input(&json)
        .map_err(|error| format!("the CLI refuses {json} from link {text:?}: {error}"))?;
    if cli_input.to_json() != json {
        return Err(format!(
            "{text:?}: the CLI reads {json} as {}",
            cli_input.to_json()
        ));
    }
    let app_link = Link::of(&link.id, &mut *input, link.step).to_hash();
    let cli_link = Link::of(&link.id, &mut *cli_input, link.step).to_hash();
    if app_link != cli_link {
        return Err(format!("{text:?}: links differ: {app_link} vs {cli_link}"));
    }
    Ok(true)
}

/// Decodes `json` as the CLI does; if it is accepted, checks that its link opens the same input
/// in the app. Returns whether the CLI accepted it.
///
/// When `start`, the input's run is built first (validation), and only a valid input counts as
/// accepted and must come back from its link as the same JSON; otherwise the link written from the
/// re-read input must be the same link (the app shows the same state).
fn check_json(algorithm: &dyn Algorithm, json: &Value, start: bool) -> Result<bool, String> {
    let decoding = Instant::now();
    let decoded = algorithm.input(json);
    if decoding.elapsed() > HANG {
        return Err(format!(
            "decoding {json} took {} ms",
            decoding.elapsed().as_millis()
        ));
    }
    let Ok(mut input) = decoded else {
        return Ok(false);
    };
    if start && input.start().is_err() {
        return Ok(false);
    }
    let id = algorithm.meta().id;
    let hash = Link::of(id, &mut *input, None).to_hash();
    let link = Link::parse(&hash)
        .map_err(|error| format!("{id} {json}: its link {hash} does not parse: {error}"))?
        .ok_or_else(|| format!("{id} {json}: empty link"))?;
    let mut reread = algorithm
        .input_from_link(&link)
        .map_err(|error| format!("{id} {json}: the app refuses its link {hash}: {error}"))?;
    let rewritten = Link::of(id, &mut *reread, None).to_hash();
    if rewritten != hash {
        return Err(format!(
            "{id} {json}: its link {hash} comes back as {rewritten}"
        ));
    }
    if start && reread.to_json() != input.to_json() {
        return Err(format!(
            "{id} {json}: the app reads {hash} as {}, not {}",
            reread.to_json(),
            input.to_json()
        ));
    }
    Ok(true)
}

/// Runs `body` on `input`, turning a panic or a slow input into a failure that names the input.
fn guarded(target: &str, input: &str, body: impl FnOnce() -> Result<bool, String>) -> bool {
    guarded_within(BUILD_LIMIT, target, input, body).0
}

/// [`guarded`] with another time limit; also returns the time taken.
fn guarded_within(
    limit: Duration,
    target: &str,
    input: &str,
    body: impl FnOnce() -> Result<bool, String>,
) -> (bool, Duration) {
    let start = Instant::now();
    let outcome = catch_unwind(AssertUnwindSafe(body));
    let elapsed = start.elapsed();
    match outcome {
        Ok(Ok(accepted)) => {
            assert!(
                elapsed <= limit,
                "{target}: {input:?} took {} ms",
                elapsed.as_millis()
            );
            (accepted, elapsed)
        }
        Ok(Err(message)) => panic!("{target}: {message}"),
        Err(payload) => {
            let message = payload
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| payload.downcast_ref::<&str>().map(|s| (*s).to_owned()))
                .unwrap_or_default();
            panic!("{target}: panicked ({message}) on {input:?}")
        }
    }
}

#[test]
fn share_links() {
    let registry = stepwise_algorithms::registry();
    let corpus = corpus(&registry);
    for text in regressions("links") {
        guarded("links", &text, || check_link(&registry, &text, true));
    }
    let mut rng = Rng::new(1);
    let (mut accepted, total) = (0, count());
    for i in 0..total {
        progress("links", i, total);
        // A third are links written from inputs with random field values (inside their ranges
        // mostly, at and beyond the ends sometimes); the rest are mutated corpus links.
        let text = if i % 3 == 0 {
            random_link(&mut rng, &registry)
        } else {
            let base = &rng.pick(&corpus).2;
            mutate_link(&mut rng, base, &corpus)
        };
        if guarded("links", &text, || check_link(&registry, &text, true)) {
            accepted += 1;
        }
    }
    println!("fuzz links: {total} inputs, {accepted} accepted by the app, 0 failures");
    // Measured: 9.9 % to 11.2 % of the links are accepted, depending on the registry's mix; the
    // bound catches a fuzzer that stops reaching the algorithms, with room for that mix.
    assert!(
        accepted > total / 14,
        "only {accepted} of {total} links were accepted"
    );
}

#[test]
fn json_inputs() {
    let registry = stepwise_algorithms::registry();
    let corpus = corpus(&registry);
    for text in regressions("json") {
        let (id, json) = text.split_once(' ').expect("`<id> <json>`");
        let algorithm = stepwise_algorithms::find(id).expect("a registered id");
        let value: Value = serde_json::from_str(json).expect("regression JSON");
        guarded("json", &text, || {
            check_json(algorithm.as_ref(), &value, true)
        });
    }
    let mut rng = Rng::new(2);
    let (mut accepted, total) = (0, count());
    for i in 0..total {
        progress("json", i, total);
        let (id, base, _) = rng.pick(&corpus);
        let algorithm = registry
            .iter()
            .find(|a| a.meta().id == id)
            .expect("corpus ids are registered");
        let mut value = base.clone();
        for _ in 0..=rng.below(3) {
            value = mutate_json(&mut rng, &value, 0);
        }
        let shown = format!("{id} {value}");
        if guarded("json", &shown, || {
            check_json(algorithm.as_ref(), &value, true)
        }) {
            accepted += 1;
        }
    }
    println!("fuzz json: {total} inputs, {accepted} accepted by the CLI, 0 failures");
    // Measured: 5.0 % to 5.6 % accepted, depending on the registry's mix (see `share_links`).
    assert!(
        accepted > total / 28,
        "only {accepted} of {total} inputs were accepted"
    );
}

/// A random command line from the CLI's grammar, with nasty values mixed in.
fn arguments(rng: &mut Rng, corpus: &[(String, Value, String)], out: &str) -> Vec<String> {
    let (id, json, link) = rng.pick(corpus).clone();
    let mut args = vec!["stepwise".to_owned()];
    let command = *rng.pick(&[
        "list", "describe", "run", "run", "link", "export", "bogus", "--help",
    ]);
    args.push(command.to_owned());
    if rng.below(8) != 0 {
        args.push(if rng.below(10) == 0 {
            "no.such".to_owned()
        } else {
            id
        });
    }
    for _ in 0..rng.below(5) {
        let value = match rng.below(6) {
            0 => rng.pick(NASTY).to_string(),
            1 => mutate_json(rng, &json, 0).to_string(),
            2 => link.clone(),
            _ => json.to_string(),
        };
        match rng.below(12) {
            0 | 1 => args.extend(["--input".to_owned(), value]),
            2 => args.extend(["--link".to_owned(), link.clone()]),
            3 => args.extend(["--step".to_owned(), rng.pick(NASTY).to_string()]),
            4 => args.extend(["--step".to_owned(), rng.below(60).to_string()]),
            5 => args.push("--events".to_owned()),
            6 => args.extend([
                "--out".to_owned(),
                format!("{out}.{}", rng.pick(&["png", "svg", "gif", "txt", ""])),
            ]),
            7 => args.extend([
                "--scale".to_owned(),
                rng.pick(&["0", "1", "8", "300", "NaN", "-4"]).to_string(),
            ]),
            8 => args.extend([
                "--theme".to_owned(),
                rng.pick(&["dark", "light", "neon"]).to_string(),
            ]),
            9 => args.extend(["--from-step".to_owned(), rng.below(20).to_string()]),
            10 => args.push("--tables".to_owned()),
            _ => args.push(value),
        }
    }
    args
}

#[test]
fn cli_arguments() {
    let registry = stepwise_algorithms::registry();
    let corpus = corpus(&registry);
    let dir = std::env::temp_dir().join(format!("stepwise-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    let out = dir.join("picture").display().to_string();
    let run = |args: &[String]| {
        let mut sink = Vec::new();
        let result = stepwise_cli::run(args, &mut sink);
        if let Err(error) = &result {
            let text = error.to_string();
            assert!(
                !text.is_empty() && !text.contains('\n'),
                "{args:?}: the error is not one line: {text:?}"
            );
        }
        Ok(result.is_ok())
    };
    // Exports and `run --events` write output in proportion to the run (pictures, a record per
    // step): work, not a hang, bounded by their own limits (frames, pixels, events).
    let limit = |args: &[String]| {
        if args.iter().any(|a| a == "export" || a == "--events") {
            EXPORT_LIMIT
        } else {
            HANG
        }
    };
    for text in regressions("args") {
        let args: Vec<String> = serde_json::from_str(&text).expect("regression arguments");
        guarded_within(limit(&args), "args", &text, || run(&args));
    }
    let mut rng = Rng::new(3);
    let (mut accepted, total) = (0, count());
    let (mut slowest, mut slowest_export) = (Duration::ZERO, Duration::ZERO);
    for i in 0..total {
        progress("args", i, total);
        let args = arguments(&mut rng, &corpus, &out);
        let shown = serde_json::to_string(&args).unwrap_or_default();
        let (ok, took) = guarded_within(limit(&args), "args", &shown, || run(&args));
        accepted += usize::from(ok);
        if limit(&args) == HANG {
            slowest = slowest.max(took);
        } else {
            slowest_export = slowest_export.max(took);
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    println!(
        "fuzz args: {total} command lines, {accepted} succeeded, 0 failures; slowest {} ms \
         (exports {} ms)",
        slowest.as_millis(),
        slowest_export.as_millis()
    );
    assert!(
        accepted > total / 50,
        "only {accepted} of {total} command lines succeeded"
    );
}
