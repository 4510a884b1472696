//! The CPU time of one frame while the view is panned, egui's layout and tessellation included
//! (no GPU upload): a 512 x 512 image panel, a 256 x 256 grid with every cell written, and, for each
//! chapter, the preset and step that draw the most (of 17 steps of each run), opened in the whole
//! app. Prints the median and the
//! slowest of 100 frames after a warm-up frame, and fails when a median is over the budget.

use std::time::{Duration, Instant};

use stepwise_app::panels::Panels;
use stepwise_app::{Settings, StepwiseApp};
use stepwise_core::{DVec2, Image, Link, Palette, Pixels, Role, Scene, Shape, WorldRect};

/// Frames measured per case.
const FRAMES: usize = 100;
/// The budget for a frame's median CPU time.
const BUDGET: Duration = Duration::from_millis(4);

/// A window's worth of input: the pointer pressed on the picture and dragged 2 points a frame,
/// so every frame pans the view.
fn input(frame: usize) -> egui::RawInput {
    let at = egui::pos2(420.0 + 2.0 * frame as f32, 300.0);
    let mut events = vec![egui::Event::PointerMoved(at)];
    if frame == 1 {
        events.push(egui::Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed: true,
            modifiers: egui::Modifiers::NONE,
        });
    }
    egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(1280.0, 800.0),
        )),
        time: Some(frame as f64 / 60.0),
        events,
        ..egui::RawInput::default()
    }
}

/// Median and slowest of `FRAMES` frames of `ui`, after one warm-up frame.
fn measure(mut ui: impl FnMut(&egui::Context)) -> (Duration, Duration) {
    let ctx = egui::Context::default();
    stepwise_app::install_fonts(&ctx);
    let mut times = Vec::with_capacity(FRAMES);
    for frame in 0..=FRAMES {
        let start = Instant::now();
        let output = ctx.run(input(frame), |ctx| ui(ctx));
        let primitives = ctx.tessellate(output.shapes, output.pixels_per_point);
        assert!(!primitives.is_empty(), "the frame draws something");
        std::hint::black_box(primitives);
        if frame > 0 {
            times.push(start.elapsed());
        }
    }
    times.sort();
    (times[times.len() / 2], times[times.len() - 1])
}

fn scene_frames(scene: &Scene) -> (Duration, Duration) {
    let mut panels = Panels::default();
    let mut first_center = None;
    let times = measure(|ctx| {
        egui::CentralPanel::default().show(ctx, |ui| {
            panels.panels_ui(ui, scene, &[], Palette::LIGHT, 1.0);
        });
        first_center.get_or_insert(panels.centers()[0]);
    });
    let moved = panels.centers()[0] - first_center.unwrap_or_default();
    assert!(moved.x < 0.0, "the drag panned the view ({moved:?})");
    times
}

fn image_scene(side: usize) -> Scene {
    let colors = (0..side * side)
        .map(|i| [(i % 256) as u8, (i / side % 256) as u8, 128, 255])
        .collect();
    let mut scene = Scene::new(WorldRect::from_corners(
        DVec2::splat(-1.0),
        DVec2::splat(side as f64),
    ));
    scene.push(Shape::Image(Image::new(
        DVec2::ZERO,
        side,
        side,
        Pixels::Colors(colors),
    )));
    scene
}

fn grid_scene(side: i64) -> Scene {
    let mut scene = Scene::new(WorldRect::from_corners(
        DVec2::splat(-1.0),
        DVec2::splat(side as f64),
    ));
    scene.push(Shape::Grid {
        min: [0, 0],
        max: [side - 1, side - 1],
    });
    let cells = (0..side * side).map(|i| [i % side, i / side]).collect();
    scene.cells(cells, Role::Set);
    scene
}

/// Each run's scene is weighed at its start, its end and the `STEP_INTERVALS - 1` steps that cut it
/// into equal parts.
const STEP_INTERVALS: usize = 16;

/// A scene's weight: its shapes, each cell counted. An image counts as one shape: it becomes one
/// texture, uploaded once, and the 512 x 512 case above measures it.
fn scene_size(scene: &Scene) -> usize {
    scene
        .shapes
        .iter()
        .map(|shape| match shape {
            Shape::Cells { cells, .. } => cells.len(),
            _ => 1,
        })
        .sum()
}

/// Per chapter, the link of the preset (or example) and step whose scene has the most shapes and
/// cells.
fn largest_presets() -> Vec<(String, String)> {
    let mut best: Vec<(String, usize, String)> = Vec::new();
    for algorithm in stepwise_algorithms::registry() {
        let meta = algorithm.meta();
        let mut inputs = algorithm.presets();
        inputs.push(("example", algorithm.example()));
        for (_, mut input) in inputs {
            let Ok(mut run) = input.start() else { continue };
            // The heaviest of 17 evenly spaced steps, the last included: a run's heaviest picture
            // need not be its last (the stochastic patterns draw most while one is analysed).
            let total = run.total_steps();
            let Some((size, step)) = (0..=STEP_INTERVALS)
                .map(|k| total * k / STEP_INTERVALS)
                .map(|step| {
                    run.seek(step);
                    (scene_size(&run.scene()), step)
                })
                .max()
            else {
                continue;
            };
            let chapter = meta.chapter.to_string();
            let link = Link::of(meta.id, &mut *input, Some(step)).to_hash();
            match best.iter_mut().find(|(c, _, _)| *c == chapter) {
                Some(entry) if entry.1 < size => *entry = (chapter, size, link),
                Some(_) => {}
                None => best.push((chapter, size, link)),
            }
        }
    }
    best.into_iter()
        .map(|(chapter, _, link)| (chapter, link))
        .collect()
}

fn main() {
    let mut missed = Vec::new();
    let mut report = |name: &str, (median, slowest): (Duration, Duration)| {
        let ok = median <= BUDGET;
        println!(
            "frame {name}: median {:.3} ms, slowest {:.3} ms (budget {} ms){}",
            median.as_secs_f64() * 1e3,
            slowest.as_secs_f64() * 1e3,
            BUDGET.as_millis(),
            if ok { "" } else { " NOT met" }
        );
        if !ok {
            missed.push(name.to_owned());
        }
    };
    report("512 x 512 image panel", scene_frames(&image_scene(512)));
    report(
        "256 x 256 grid, 65,536 cells",
        scene_frames(&grid_scene(256)),
    );
    for (chapter, link) in largest_presets() {
        let mut app = StepwiseApp::new(Settings::default(), Some(&link));
        let name = format!("chapter {chapter}: {link}");
        let short: String = name.chars().take(110).collect();
        report(&short, measure(|ctx| app.ui(ctx)));
    }
    if !missed.is_empty() {
        eprintln!("frame budget missed: {}", missed.join("; "));
        std::process::exit(1);
    }
}
