//! A long run is built a slice per frame: frames keep coming while it grows, the player works on
//! the part built so far, Cancel ends the run where it is, and the finished run equals the one the
//! CLI builds at once.

use std::time::{Duration, Instant};

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use stepwise_app::{Settings, StepwiseApp};

/// The slowest algorithm's largest input (`cargo bench -p stepwise_algorithms --bench bounds`):
/// the chart's colours at the finest resolution, 861,715 steps.
const LONG_RUN: &str = "#color.chart_colors?n=50&primaries=long-persistence&gamut=desaturate";

/// Longest frame allowed while the run is built: the build takes 8 ms of each frame, and the rest
/// of the frame is the app's own drawing (slower unoptimized).
const FRAME_BUDGET: Duration = Duration::from_millis(if cfg!(debug_assertions) { 400 } else { 50 });

fn harness() -> Harness<'static, StepwiseApp> {
    let app = StepwiseApp::new(Settings::default(), Some(LONG_RUN));
    let harness = Harness::builder()
        .with_size([1280.0, 800.0])
        .build_state(|ctx, app: &mut StepwiseApp| app.ui(ctx), app);
    stepwise_app::install_fonts(&harness.ctx);
    harness
}

fn expected_steps() -> usize {
    let algorithm = stepwise_algorithms::find("color.chart_colors").expect("registered");
    let link = stepwise_core::Link::parse(LONG_RUN)
        .expect("parses")
        .expect("a link");
    let input = algorithm.input_from_link(&link).expect("a valid link");
    input.start().expect("builds").total_steps()
}

#[test]
fn frames_keep_coming_while_a_long_run_is_built() {
    let mut harness = harness();
    assert!(
        harness.state().is_building(),
        "the long run was built at once"
    );
    let (mut frames, mut slowest, mut last_total) = (0, Duration::ZERO, 0);
    while harness.state().is_building() {
        let start = Instant::now();
        harness.step();
        let took = start.elapsed();
        slowest = slowest.max(took);
        frames += 1;
        let total = harness.state().total_steps();
        assert!(
            total >= last_total,
            "the run shrank from {last_total} to {total}"
        );
        last_total = total;
        assert!(frames < 100_000, "the run never finished building");
    }
    println!(
        "built {last_total} steps over {frames} frames, slowest frame {} ms",
        slowest.as_millis()
    );
    assert!(frames > 1, "built in one frame");
    assert!(
        slowest <= FRAME_BUDGET,
        "a frame took {} ms while the run was built",
        slowest.as_millis()
    );
    assert_eq!(harness.state().total_steps(), expected_steps());
}

#[test]
fn the_player_works_on_the_part_built_and_cancel_cuts_the_run() {
    let mut harness = harness();
    harness.step();
    harness.state_mut().command(stepwise_app::Command::End);
    let at_end = harness.state().step_index();
    assert!(at_end > 0 && at_end == harness.state().total_steps());
    harness.step();
    harness.step();
    assert!(
        harness.state().total_steps() > at_end,
        "the run did not grow past the step shown"
    );
    harness.state_mut().command(stepwise_app::Command::Back);
    assert_eq!(harness.state().step_index(), at_end - 1);
    // Cancel, as the player bar's button does.
    let cancel = harness.get_by_label("Cancel");
    cancel.click();
    harness.step();
    harness.step();
    assert!(!harness.state().is_building());
    let cut = harness.state().total_steps();
    assert!(cut < expected_steps(), "{cut} steps: not cut");
    assert!(
        harness
            .state()
            .notice()
            .is_some_and(|notice| notice.contains("Stopped building")),
        "{:?}",
        harness.state().notice()
    );
    harness.step();
    assert_eq!(harness.state().total_steps(), cut);
}
