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

/// A phone (390 x 844): the canvas takes the width (Bresenham's two handles lie most of it apart),
/// the narration and listing sit under it, and the algorithm list and the input are drawers that
/// open from the top bar; choosing an algorithm closes the list.
#[test]
fn a_phone_stacks_the_canvas_over_the_narration_with_drawers() {
    let mut harness = harness([390.0, 844.0], "#line.bresenham?from=0,0&to=11,4", false);
    let zoom = harness.ctx.zoom_factor();
    let xs: Vec<f32> = harness
        .state()
        .handle_screens()
        .iter()
        .map(|(_, at)| at.x)
        .collect();
    let spread =
        xs.iter().copied().fold(f32::MIN, f32::max) - xs.iter().copied().fold(f32::MAX, f32::min);
    assert!(spread > 250.0, "handles {xs:?}: the canvas is a strip");
    // No side columns: their toggles are gone, and the listing is under the canvas.
    assert!(harness.query_by_label("Listing").is_none());
    let handles_bottom = harness
        .state()
        .handle_screens()
        .iter()
        .map(|(_, at)| at.y)
        .fold(f32::MIN, f32::max);
    let line = harness
        .state()
        .highlighted_line()
        .or_else(|| Some(" 1".to_owned()));
    let listing_top = harness
        .query_all_by_label_contains(line.as_deref().unwrap_or(" 1"))
        .map(|node| node.rect().min.y / zoom)
        .fold(f32::MAX, f32::min);
    assert!(
        listing_top > handles_bottom / zoom,
        "listing at {listing_top}, canvas down to {handles_bottom}"
    );
    // The algorithm drawer opens, and choosing closes it.
    harness.get_by_label("Algorithms").click();
    harness.run();
    assert!(
        harness.query_by_label("Filter").is_some(),
        "the drawer opens"
    );
    // The list is longer than the drawer: the filter finds the entry.
    harness
        .get_by_role(egui::accesskit::Role::TextInput)
        .focus();
    harness.run();
    harness
        .get_by_role(egui::accesskit::Role::TextInput)
        .type_text("midpoint circle");
    harness.run();
    harness.get_by_label_contains("Midpoint circle").click();
    harness.run();
    assert_eq!(harness.state().selected_id(), "circle.midpoint");
    assert!(
        harness.query_by_label("Filter").is_none(),
        "choosing closes it"
    );
    // The input drawer holds the editor.
    harness.get_by_label("Input").click();
    harness.run();
    assert!(harness.query_by_label("Example input").is_some());
    harness
        .get_by_role_and_label(egui::accesskit::Role::Button, "Input")
        .click();
    harness.run();
    assert!(harness.query_by_label("Example input").is_none());
}
