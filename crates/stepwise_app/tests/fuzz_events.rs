//! Fuzz target for the app's event handling: random sequences of keys, typed text, pointer
//! presses, drags (on the input's handles and anywhere), double clicks, wheel and pinch zooms on
//! every algorithm, driven through `egui_kittest` frame by frame. No event sequence may panic, no
//! frame may take over 1 s (10 s unoptimized), and the player must stay within its run.
//!
//! The app's file dialogs are confined to a scratch folder (an early long run renamed a folder of
//! this crate through the dialog), and the crate's files must be the same before and after.
//!
//! `STEPWISE_FUZZ=<events>` sets the count (default 2,000, the short run of `cargo test`);
//! `cargo xtask fuzz` runs 1,000,000 in release. `STEPWISE_FUZZ_SEED` picks the seed.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use egui::{Event, Key, Modifiers, PointerButton, Pos2, Vec2};
use egui_kittest::Harness;
use stepwise_app::{Settings, StepwiseApp};

const SLOW_FRAME: Duration = Duration::from_secs(if cfg!(debug_assertions) { 10 } else { 1 });

/// Most actions per episode (one algorithm, one fresh app); short runs use fewer, so that every
/// algorithm gets at least two episodes.
const EPISODE: usize = 400;

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }

    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1_u64 << 24) as f32
    }
}

const KEYS: &[Key] = &[
    Key::ArrowRight,
    Key::ArrowLeft,
    Key::ArrowUp,
    Key::ArrowDown,
    Key::PageDown,
    Key::PageUp,
    Key::Home,
    Key::End,
    Key::Space,
    Key::Enter,
    Key::Tab,
    Key::Backspace,
    Key::Delete,
    Key::Escape,
    Key::P,
    Key::F,
    Key::Plus,
    Key::Minus,
    Key::Questionmark,
    Key::Num0,
    Key::A,
];

const TEXTS: &[&str] = &["1", "-", ".", ",", "e", "99999", "λ", " ", "0.5", "x"];

fn press(pos: Pos2, pressed: bool, modifiers: Modifiers) -> Event {
    Event::PointerButton {
        pos,
        button: PointerButton::Primary,
        pressed,
        modifiers,
    }
}

/// One random user action as events.
fn action(rng: &mut Rng, app: &StepwiseApp, size: Vec2) -> Vec<Event> {
    let anywhere = |rng: &mut Rng| Pos2::new(rng.unit() * size.x, rng.unit() * size.y);
    let modifiers = match rng.below(8) {
        0 => Modifiers::SHIFT,
        1 => Modifiers::COMMAND,
        _ => Modifiers::NONE,
    };
    match rng.below(10) {
        0..=2 => {
            let key = KEYS[rng.below(KEYS.len())];
            vec![
                Event::Key {
                    key,
                    physical_key: None,
                    pressed: true,
                    repeat: false,
                    modifiers,
                },
                Event::Key {
                    key,
                    physical_key: None,
                    pressed: false,
                    repeat: false,
                    modifiers,
                },
            ]
        }
        3 => vec![Event::Text(TEXTS[rng.below(TEXTS.len())].to_owned())],
        4 | 5 => {
            // A drag, from a handle when there is one.
            let handles = app.handle_screens();
            let from = if !handles.is_empty() && rng.below(2) == 0 {
                handles[rng.below(handles.len())].1
            } else {
                anywhere(rng)
            };
            let to = anywhere(rng);
            let mut events = vec![Event::PointerMoved(from), press(from, true, modifiers)];
            for i in 1..=4 {
                events.push(Event::PointerMoved(from + (to - from) * (i as f32 / 4.0)));
            }
            events.push(press(to, false, modifiers));
            events
        }
        6 => {
            let at = anywhere(rng);
            vec![
                Event::PointerMoved(at),
                press(at, true, modifiers),
                press(at, false, modifiers),
                press(at, true, modifiers),
                press(at, false, modifiers),
            ]
        }
        7 => vec![Event::MouseWheel {
            unit: egui::MouseWheelUnit::Point,
            delta: Vec2::new(rng.unit() * 400.0 - 200.0, rng.unit() * 400.0 - 200.0),
            modifiers,
        }],
        8 => vec![Event::Zoom(0.2 + rng.unit() * 4.0)],
        _ => {
            let at = anywhere(rng);
            vec![
                Event::PointerMoved(at),
                press(at, true, modifiers),
                press(at, false, modifiers),
            ]
        }
    }
}

/// Every path under `folder` (its `target` folder left out), sorted.
fn tree(folder: &Path) -> Vec<PathBuf> {
    let mut paths = Vec::new();
    let mut folders = vec![folder.to_path_buf()];
    while let Some(folder) = folders.pop() {
        for entry in std::fs::read_dir(&folder).expect("readable").flatten() {
            let path = entry.path();
            if path.is_dir() && path.file_name().is_some_and(|name| name != "target") {
                folders.push(path.clone());
            }
            paths.push(path);
        }
    }
    paths.sort();
    paths
}

#[test]
fn random_event_sequences_never_break_the_app() {
    let crate_folder = Path::new(env!("CARGO_MANIFEST_DIR"));
    let files_before = tree(crate_folder);
    let scratch = std::env::temp_dir().join(format!("stepwise-fuzz-events-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).expect("a scratch folder");
    let count: usize = std::env::var("STEPWISE_FUZZ")
        .ok()
        .and_then(|n| n.replace('_', "").parse().ok())
        .unwrap_or(2_000);
    let seed = std::env::var("STEPWISE_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0x00f0_0d5e_ed00_1234_u64);
    let ids: Vec<&'static str> = stepwise_app::views::registry()
        .iter()
        .map(|view| view.meta().id)
        .collect();
    let episode_length = (count / (2 * ids.len())).clamp(20, EPISODE);
    let mut rng = Rng(seed | 1);
    let (mut events, mut frames, mut slowest) = (0_usize, 0_usize, Duration::ZERO);
    let mut episode = 0;
    while events < count {
        let id = ids[episode % ids.len()];
        episode += 1;
        let size = Vec2::new(
            [1280.0, 1024.0, 800.0, 390.0][rng.below(4)],
            [800.0, 768.0, 600.0, 844.0][rng.below(4)],
        );
        let mut app = StepwiseApp::new(Settings::default(), Some(&format!("#{id}")));
        app.confine_files_to(scratch.clone());
        let mut harness = Harness::builder()
            .with_size(size)
            .build_state(|ctx, app: &mut StepwiseApp| app.ui(ctx), app);
        stepwise_app::install_fonts(&harness.ctx);
        harness.step();
        let mut in_episode = 0;
        while in_episode < episode_length && events < count {
            let batch = action(&mut rng, harness.state(), size);
            in_episode += 1;
            events += 1;
            if events.is_multiple_of(100_000) {
                println!("fuzz events: {events} of {count} actions");
            }
            let described =
                format!("{id} at {size:?}, episode {episode}, action {in_episode}: {batch:?}");
            harness.input_mut().events.extend(batch);
            let start = Instant::now();
            let outcome = catch_unwind(AssertUnwindSafe(|| harness.step()));
            let took = start.elapsed();
            assert!(
                outcome.is_ok(),
                "the app panicked on {described} (seed {seed})"
            );
            assert!(
                took <= SLOW_FRAME,
                "a frame took {} ms after {described}",
                took.as_millis()
            );
            slowest = slowest.max(took);
            frames += 1;
            let app = harness.state();
            assert!(
                app.step_index() <= app.total_steps(),
                "step {} of {} after {described}",
                app.step_index(),
                app.total_steps()
            );
        }
    }
    let saved = std::fs::read_dir(&scratch).map_or(0, Iterator::count);
    let _ = std::fs::remove_dir_all(&scratch);
    assert_eq!(
        tree(crate_folder),
        files_before,
        "the crate's files changed during the fuzz"
    );
    println!(
        "fuzz events: {events} actions in {frames} frames over {episode} episodes, slowest frame {} ms, {saved} files saved in the scratch folder, 0 failures",
        slowest.as_millis()
    );
}
