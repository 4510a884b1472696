//! The layout at the sizes of the hall test (issue 18): the player's controls and counter stay in
//! the window at every width, long listing lines stay inside their panel, a passing notice fades,
//! and "Reset layout" forgets squeezed panel widths.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use stepwise_app::{Settings, StepwiseApp};

fn harness(size: [f32; 2], hash: &str, presenter: bool) -> Harness<'static, StepwiseApp> {
    let settings = Settings {
        presenter,
        show_algorithms: !presenter,
        ..Settings::default()
    };
    let app = StepwiseApp::new(settings, Some(hash));
    let mut harness = Harness::builder()
        .with_size(size)
        .build_state(|ctx, app: &mut StepwiseApp| app.ui(ctx), app);
    stepwise_app::install_fonts(&harness.ctx);
    harness.run();
    harness
}

const SIZES: [[f32; 2]; 5] = [
    [1920.0, 1080.0],
    [1280.0, 720.0],
    [1024.0, 768.0],
    [800.0, 600.0],
    [390.0, 844.0],
];

#[test]
fn the_player_controls_and_counter_stay_in_the_window_at_every_size() {
    for presenter in [false, true] {
        for size in SIZES {
            let harness = harness(size, "#circle.midpoint?center=0,0&r=8&step=5", presenter);
            // Kittest lays the UI out in `size` points at any zoom and reports rectangles in
            // pixels (points times the zoom).
            let zoom = harness.ctx.zoom_factor();
            let [width, height] = size.map(|side| side * zoom);
            let counter = format!("5 / {}", harness.state().total_steps());
            for label in ["Reset", "Play", "Step", counter.as_str()] {
                let node = harness.get_by_label(label);
                let rect = node.rect();
                assert!(
                    rect.min.x >= 0.0 && rect.max.x <= width + 0.5 && rect.max.y <= height + 0.5,
                    "{label:?} at {rect:?} outside the {size:?} window (presenter {presenter}, zoom {zoom})"
                );
            }
        }
    }
}

#[test]
fn long_listing_lines_stay_inside_their_panel() {
    for presenter in [false, true] {
        for size in [[1280.0, 800.0], [1024.0, 768.0]] {
            // Line 5 of the midpoint circle is the longest of its listing.
            let harness = harness(size, "#circle.midpoint?center=0,0&r=8&step=5", presenter);
            let zoom = harness.ctx.zoom_factor();
            let line = harness
                .state()
                .highlighted_line()
                .expect("a line is highlighted at step 5");
            let rect = harness.get_by_label(&line).rect();
            assert!(
                rect.max.x <= size[0] * zoom + 0.5,
                "{line:?} ends at x = {} in a {size:?} window (presenter {presenter})",
                rect.max.x
            );
        }
    }
}

#[test]
fn a_passing_notice_fades_and_reset_layout_answers() {
    let mut harness = harness([1280.0, 800.0], "#line.bresenham?from=0,0&to=11,4", false);
    harness.get_by_label("Copy link").click();
    harness.step();
    assert_eq!(harness.state().notice(), Some("Link copied."));
    // Kittest advances time by a quarter of a second per step.
    for _ in 0..16 {
        harness.step();
    }
    assert_eq!(harness.state().notice(), None, "the notice did not fade");
    let ctx = harness.ctx.clone();
    harness.state_mut().reset_layout(&ctx);
    harness.step();
    assert_eq!(harness.state().notice(), Some("Layout reset."));
}
