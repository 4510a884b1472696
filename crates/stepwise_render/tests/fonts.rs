//! The fonts are cut down at build time (`build.rs`); nothing Stepwise writes may fall outside them.
//! Every algorithm's title, listing, narration, variables, tables and scene labels, for its example
//! and each preset at a spread of steps, and every non-ASCII character in the app's and the
//! algorithms' sources, must have a glyph in Hack or in Ubuntu Light (egui falls back from one to
//! the other).

use std::collections::BTreeSet;
use std::path::Path;

use ab_glyph::{Font as _, FontRef};
use stepwise_render::fonts;

fn has_glyph(fonts: &[FontRef<'_>], c: char) -> bool {
    c.is_control() || fonts.iter().any(|font| font.glyph_id(c).0 != 0)
}

fn loaded() -> Vec<FontRef<'static>> {
    [fonts::HACK, fonts::UBUNTU_LIGHT]
        .into_iter()
        .map(|bytes| FontRef::try_from_slice(bytes).expect("the subset font parses"))
        .collect()
}

#[test]
fn the_subsets_are_much_smaller_than_the_originals_and_keep_their_licence_names() {
    assert!(
        fonts::HACK.len() < 120_000,
        "Hack subset: {} B",
        fonts::HACK.len()
    );
    assert!(
        fonts::UBUNTU_LIGHT.len() < 60_000,
        "Ubuntu subset: {} B",
        fonts::UBUNTU_LIGHT.len()
    );
    let needle: Vec<u8> = "Ubuntu Light derivative Stepwise"
        .encode_utf16()
        .flat_map(u16::to_be_bytes)
        .collect();
    assert!(
        fonts::UBUNTU_LIGHT
            .windows(needle.len())
            .any(|w| w == needle),
        "the Ubuntu subset must carry the licence's derivative name"
    );
}

#[test]
fn every_character_an_algorithm_writes_has_a_glyph() {
    let fonts = loaded();
    let mut missing = BTreeSet::new();
    let mut checked = 0_usize;
    for algorithm in stepwise_algorithms::registry() {
        let meta = algorithm.meta();
        let mut texts: Vec<String> = vec![meta.title.to_owned(), meta.section.to_owned()];
        texts.extend(
            algorithm
                .listing()
                .lines
                .iter()
                .map(|line| (*line).to_owned()),
        );
        let mut inputs = vec![algorithm.example()];
        inputs.extend(algorithm.presets().into_iter().map(|(name, input)| {
            texts.push(name.to_owned());
            input
        }));
        for input in inputs {
            let Ok(mut run) = input.start() else { continue };
            let total = run.total_steps();
            for k in 0..=8 {
                run.seek(total * k / 8);
                let (scene, info) = run.shown();
                texts.push(serde_json::to_string(&scene).expect("scenes serialize"));
                texts.push(serde_json::to_string(&info).expect("step info serializes"));
            }
        }
        for text in &texts {
            for c in text.chars() {
                checked += 1;
                if !has_glyph(&fonts, c) {
                    missing.insert((c, meta.id));
                }
            }
        }
    }
    assert!(checked > 100_000, "only {checked} characters checked");
    assert!(
        missing.is_empty(),
        "characters without a glyph: {missing:?}"
    );
}

#[test]
fn every_non_ascii_character_in_the_sources_has_a_glyph() {
    let fonts = loaded();
    let crates = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut missing = BTreeSet::new();
    let mut files = 0;
    for krate in [
        "stepwise_app",
        "stepwise_algorithms",
        "stepwise_core",
        "stepwise_render",
    ] {
        let mut stack = vec![crates.join(krate).join("src")];
        while let Some(dir) = stack.pop() {
            for entry in std::fs::read_dir(&dir).expect("a source folder").flatten() {
                let path = entry.path();
                if path.is_dir() {
                    stack.push(path);
                } else if path.extension().is_some_and(|e| e == "rs") {
                    files += 1;
                    let source = std::fs::read_to_string(&path).expect("a source file");
                    for line in source.lines().filter(|l| !l.trim_start().starts_with("//")) {
                        for c in line.chars().filter(|c| !c.is_ascii()) {
                            if !has_glyph(&fonts, c) {
                                missing.insert((c, path.display().to_string()));
                            }
                        }
                    }
                }
            }
        }
    }
    assert!(files > 50, "only {files} source files found");
    assert!(
        missing.is_empty(),
        "characters without a glyph: {missing:?}"
    );
}
