//! What the app's UI test files share: a harness around the app, and a click.

#![allow(dead_code, reason = "each test file uses the part it needs")]

use egui_kittest::Harness;
use stepwise_app::{Settings, StepwiseApp};

/// The app at 1280 x 800 opening `hash` (a share link) if given, after its first frame.
pub fn harness(hash: Option<&str>) -> Harness<'static, StepwiseApp> {
    harness_at([1280.0, 800.0], hash)
}

/// The app at `size` opening `hash` if given, after its first frame.
pub fn harness_at(size: [f32; 2], hash: Option<&str>) -> Harness<'static, StepwiseApp> {
    let app = StepwiseApp::new(Settings::default(), hash);
    let mut harness = Harness::builder().with_size(size).build_state(
        |ctx, app: &mut StepwiseApp| {
            app.ui(ctx);
        },
        app,
    );
    stepwise_app::install_fonts(&harness.ctx);
    harness.run();
    harness
}

/// A press and release of the primary button at `at`, a frame each.
pub fn click(harness: &mut Harness<'_, StepwiseApp>, at: egui::Pos2) {
    for pressed in [true, false] {
        harness
            .input_mut()
            .events
            .push(egui::Event::PointerMoved(at));
        harness.input_mut().events.push(egui::Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
        harness.run();
    }
}
