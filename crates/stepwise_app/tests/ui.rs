//! UI tests with `egui_kittest`: AccessKit queries on the real app, no GPU.

use egui::Key;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use stepwise_app::StepwiseApp;

mod common;
use common::{click, harness, harness_at};

/// Whether the `k / n` counter shows `step`.
fn shows_counter(harness: &Harness<'_, StepwiseApp>, step: usize) -> bool {
    let text = format!("{step} / {}", harness.state().total_steps());
    harness.query_by_label(&text).is_some()
}

/// Whether the line the last step executed is on screen (the listing highlights it).
fn shows_highlighted_line(harness: &Harness<'_, StepwiseApp>) -> bool {
    harness
        .state()
        .highlighted_line()
        .is_some_and(|line| harness.query_by_label(&line).is_some())
}

/// The listing line (as displayed) that step `step` of the algorithm's example run executes, from
/// the algorithm itself rather than the app.
fn executed_line(id: &str, step: usize) -> Option<String> {
    let algorithm = stepwise_algorithms::find(id)?;
    let mut run = algorithm.start(&algorithm.example_input()).ok()?;
    run.seek(step);
    let line = usize::from(run.event()?.line);
    run.listing()
        .lines
        .get(line)
        .map(|text| format!("{:>2}  {text}", line + 1))
}

fn view_ids() -> Vec<&'static str> {
    stepwise_app::views::registry()
        .iter()
        .map(|view| view.meta().id)
        .collect()
}

#[test]
fn every_view_opens_steps_and_steps_back() {
    for id in view_ids() {
        let mut harness = harness(Some(&format!("#{id}")));
        assert_eq!(harness.state().selected_id(), id);
        assert_eq!(harness.state().notice(), None, "{id}");
        // Five steps forward and two back, or as many as a short run has.
        let forward = harness.state().total_steps().min(5);
        assert!(forward >= 3, "{id}: a run of at least three steps");
        let back = forward - 2;
        for _ in 0..forward {
            harness.get_by_label("Step").click();
            harness.run();
        }
        assert_eq!(harness.state().step_index(), forward, "{id}");
        assert!(shows_counter(&harness, forward), "{id}: counter");
        assert!(shows_highlighted_line(&harness), "{id}: highlighted line");
        assert_eq!(
            harness.state().highlighted_line(),
            executed_line(id, forward),
            "{id}: at step {forward}"
        );
        for _ in 0..2 {
            harness.get_by_label("Step back").click();
            harness.run();
        }
        assert_eq!(harness.state().step_index(), back, "{id}");
        assert!(shows_counter(&harness, back), "{id}: counter");
        assert!(shows_highlighted_line(&harness), "{id}: highlighted line");
        assert_eq!(
            harness.state().highlighted_line(),
            executed_line(id, back),
            "{id}: the highlight follows the step"
        );
    }
}

#[test]
fn every_view_round_trips_its_share_link() {
    for id in view_ids() {
        let mut harness = harness(Some(&format!("#{id}")));
        harness.get_by_label("Next milestone").click();
        harness.run();
        harness.get_by_label("Step").click();
        harness.run();
        let hash = harness.state().hash();
        let step = harness.state().step_index();
        assert!(hash.starts_with(&format!("#{id}?")), "{hash}");
        assert!(hash.ends_with(&format!("step={step}")), "{hash}");
        let reopened = self::harness(Some(&hash));
        assert_eq!(reopened.state().selected_id(), id);
        assert_eq!(reopened.state().step_index(), step, "{hash}");
        assert_eq!(reopened.state().hash(), hash);
    }
}

#[test]
fn shortcuts_step_and_navigate() {
    let mut harness = harness(Some("#line.bresenham?from=0,0&to=11,4"));
    let step = |h: &Harness<'_, StepwiseApp>| h.state().step_index();
    harness.key_press(Key::ArrowRight);
    harness.run();
    harness.key_press(Key::ArrowRight);
    harness.run();
    harness.key_press(Key::PageDown);
    harness.run();
    assert_eq!(step(&harness), 3);
    harness.key_press(Key::ArrowLeft);
    harness.run();
    assert_eq!(step(&harness), 2);
    harness.key_press(Key::PageUp);
    harness.run();
    assert_eq!(step(&harness), 1);
    harness.key_press(Key::Space);
    harness.run();
    assert_eq!(step(&harness), 2);
    // Next milestone from step 2 is the start pixel's write at step 4.
    harness.key_press_modifiers(egui::Modifiers::SHIFT, Key::ArrowRight);
    harness.run();
    assert_eq!(step(&harness), 4);
    harness.key_press_modifiers(egui::Modifiers::SHIFT, Key::ArrowLeft);
    harness.run();
    assert_eq!(step(&harness), 0);
    harness.key_press(Key::End);
    harness.run();
    let total = step(&harness);
    assert!(total > 30);
    harness.key_press(Key::Home);
    harness.run();
    assert_eq!(step(&harness), 0);

    harness.key_press(Key::F);
    harness.run();
    assert!(harness.state().settings.presenter);
    // Presenter mode zooms as far as the window allows (`presenter_zoom`'s own test has the sizes).
    let zoom = harness.ctx.zoom_factor();
    assert!(
        zoom > 1.0 && zoom <= stepwise_app::PRESENTER_ZOOM,
        "zoom {zoom}"
    );
    harness.key_press(Key::F);
    harness.run();
    assert!(!harness.state().settings.presenter);

    let speed = harness.state().settings.speed;
    harness.key_press(Key::Plus);
    harness.run();
    assert!(harness.state().settings.speed > speed);
    harness.key_press(Key::Minus);
    harness.run();
    assert!((harness.state().settings.speed - speed).abs() < 1e-9);

    harness.key_press(Key::Questionmark);
    harness.run();
    assert!(
        harness.query_by_label("Keys, mouse and touch").is_some(),
        "the overlay opens"
    );
    harness.key_press(Key::Escape);
    harness.run();
    assert!(
        harness.query_by_label("Keys, mouse and touch").is_none(),
        "Esc closes it"
    );
}

#[test]
fn presses_within_one_frame_all_count() {
    let mut harness = harness(Some("#line.bresenham?from=0,0&to=11,4"));
    harness.key_press(Key::ArrowRight);
    harness.key_press(Key::ArrowRight);
    harness.key_press(Key::PageDown);
    harness.run();
    assert_eq!(harness.state().step_index(), 3);
}

#[test]
fn page_down_steps_even_while_typing_in_a_field() {
    let mut harness = harness(Some("#line.dda?from=0,0&to=5,2"));
    harness.get_by_label("Filter").focus();
    harness.run();
    harness.key_press(Key::ArrowRight);
    harness.run();
    assert_eq!(
        harness.state().step_index(),
        0,
        "arrows belong to the text field"
    );
    harness.key_press(Key::PageDown);
    harness.run();
    assert_eq!(
        harness.state().step_index(),
        1,
        "a clicker's PageDown always steps"
    );
}

#[test]
fn playing_runs_to_the_end_and_stops() {
    let mut harness = harness(Some("#line.bresenham?from=0,0&to=3,1"));
    harness.key_press(Key::P);
    // Each harness step advances time; 60 steps/s covers the short run quickly.
    harness.state_mut().settings.speed = 60.0;
    for _ in 0..400 {
        harness.step();
    }
    let total = harness.state().total_steps();
    assert!(total > 5, "{total}");
    assert_eq!(
        harness.state().step_index(),
        total,
        "playback reached the last step"
    );
    assert!(
        harness.query_by_label("Play").is_some(),
        "playback stopped at the end"
    );
    // Stopped means stopped: more frames leave it at the last step.
    for _ in 0..120 {
        harness.step();
    }
    assert_eq!(harness.state().step_index(), total);
    assert!(harness.query_by_label("Pause").is_none());
}

#[test]
fn a_corrupt_link_shows_a_message_and_its_algorithm_or_the_default_view() {
    for hash in [
        "#line.warp?x=1",
        "#line.bresenham?from=zero&to=1,1",
        "#%%%",
        "#circle.midpoint?center=0,0&r=-4",
    ] {
        let harness = harness(Some(hash));
        let notice = harness.state().notice().unwrap_or_default().to_owned();
        assert!(
            notice.starts_with("Could not open the link"),
            "{hash}: {notice}"
        );
        // A link naming an algorithm opens that algorithm with its example input; others the
        // default view.
        let expected = if hash.starts_with("#circle.midpoint") {
            "circle.midpoint"
        } else {
            "line.bresenham"
        };
        assert_eq!(harness.state().selected_id(), expected, "{hash}");
        assert!(harness.query_by_label("Step").is_some());
    }
}

#[test]
fn nothing_is_drawn_while_nothing_changes() {
    let mut harness = harness(None);
    harness.run();
    let before = harness.state().frame_count();
    // With no input and no playback, egui asks for no further frames.
    let ran = harness.run();
    assert!(ran <= 1, "frames while idle: {ran}");
    assert!(harness.state().frame_count() - before <= 1);
}

#[test]
fn the_export_window_saves_through_the_platform() {
    let mut harness = harness(Some(
        "#circle.midpoint?center=0,0&r=5&variant=integer&step=12",
    ));
    harness.get_by_label("Export").click();
    harness.run();
    harness.get_by_label("GIF (milestones)").click();
    harness.run();
    harness.get_by_label("Save").click();
    harness.run();
    // Natively the bytes wait for the save dialog, which is now open.
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert_eq!(notice, "Choose where to save circle-midpoint-step12.gif");
    assert!(
        harness.query_by_label_contains("Save File").is_some(),
        "the save dialog is open"
    );
    assert_eq!(
        harness.state().step_index(),
        12,
        "rendering the frames left the step alone"
    );
}

#[test]
fn gif_export_renders_one_frame_per_milestone() {
    let algorithm = stepwise_algorithms::find("circle.midpoint").expect("registered");
    let mut run = algorithm
        .start_text(r#"{"center": [0, 0], "radius": 4, "variant": "float"}"#)
        .expect("valid");
    run.seek(7);
    let milestones = run.milestones().len();
    let options = stepwise_render::RenderOptions::default();
    let bytes = stepwise_app::export::render(
        run.as_mut(),
        stepwise_app::Format::Gif,
        &options,
        (
            (1, usize::MAX),
            stepwise_app::export::Contents { tables: false },
        ),
        100,
    )
    .expect("renders");
    assert_eq!(run.step_index(), 7);
    let decoder = image::codecs::gif::GifDecoder::new(std::io::Cursor::new(bytes)).expect("a GIF");
    let frames = image::AnimationDecoder::into_frames(decoder)
        .collect_frames()
        .expect("decodes");
    assert_eq!(frames.len(), milestones);
}

/// Presses at `from`, moves in small steps at a human pace and releases at `to`.
fn drag(harness: &mut Harness<'_, StepwiseApp>, from: egui::Pos2, to: egui::Pos2) {
    let press = |pos, pressed| egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: egui::Modifiers::NONE,
    };
    harness
        .input_mut()
        .events
        .push(egui::Event::PointerMoved(from));
    harness.run();
    harness.input_mut().events.push(press(from, true));
    harness.run();
    for i in 1..=8 {
        let at = from + (to - from) * (i as f32 / 8.0);
        harness
            .input_mut()
            .events
            .push(egui::Event::PointerMoved(at));
        harness.run();
    }
    harness.input_mut().events.push(press(to, false));
    harness.run();
}

#[test]
fn scenes_in_space_turn_by_dragging_and_stay_turned_while_stepping() {
    for id in [
        "clip.cohen_sutherland_3d",
        "clip.liang_barsky_3d",
        "clip.homogeneous",
    ] {
        let mut harness = harness(Some(&format!("#{id}")));
        assert_eq!(harness.state().orbit(), None);
        drag(
            &mut harness,
            egui::pos2(420.0, 420.0),
            egui::pos2(520.0, 380.0),
        );
        let turned = harness.state().orbit().expect("the drag turned the view");
        assert_eq!(
            harness.state().step_index(),
            0,
            "{id}: dragging does not step"
        );
        let default = stepwise_core::Orbit::default();
        assert!(
            (turned.yaw - default.yaw).abs() > 0.1 || (turned.pitch - default.pitch).abs() > 0.1,
            "{id}: {turned:?}"
        );
        harness.key_press(Key::ArrowRight);
        harness.run();
        harness.key_press(Key::ArrowRight);
        harness.run();
        assert_eq!(harness.state().step_index(), 2, "{id}");
        assert_eq!(
            harness.state().orbit(),
            Some(turned),
            "{id}: stepping keeps the view"
        );
    }
}

#[test]
fn a_step_past_the_end_opens_the_last_step_of_that_algorithm() {
    let harness = harness(Some("#clip.cohen_sutherland?step=100000"));
    assert_eq!(harness.state().selected_id(), "clip.cohen_sutherland");
    assert_eq!(harness.state().step_index(), harness.state().total_steps());
    assert!(
        harness
            .state()
            .notice()
            .is_some_and(|n| n.contains("past the end")),
        "{:?}",
        harness.state().notice()
    );
}

#[test]
fn dragging_the_bsp_viewer_changes_the_drawing_order() {
    let mut views = stepwise_app::views::registry();
    let bsp = views
        .iter_mut()
        .find(|view| view.meta().id == "hidden.bsp")
        .expect("registered");
    let order = |view: &mut stepwise_app::views::View| {
        let run = view.run_mut().expect("a run");
        run.seek(run.total_steps());
        run.output()["order"].clone()
    };
    let before = order(bsp);
    let viewer = bsp.handles()[0].at;
    // Walk the viewer to the other side of the scene (the top view's y is the world's z).
    assert!(bsp.drag_handle(0, viewer + stepwise_core::DVec2::new(0.0, 40.0)));
    let after = order(bsp);
    assert!(before.is_array() && after.is_array());
    assert_ne!(before, after, "the order follows the viewer");
}

/// The screen position of handle `index` in the last frame.
fn handle_screen(harness: &Harness<'_, StepwiseApp>, index: usize) -> egui::Pos2 {
    harness
        .state()
        .handle_screens()
        .into_iter()
        .find(|(i, _)| *i == index)
        .map(|(_, at)| at)
        .expect("the handle is drawn")
}

#[test]
fn a_click_on_a_handle_never_edits_and_a_drag_follows_the_pointer() {
    let mut harness = harness(Some("#polygon.scanline?step=3"));
    harness.run();
    let before = harness.state().hash();
    let a = handle_screen(&harness, 0);
    // Off the handle's centre, as a real click is: neither a click nor a double-click moves it.
    click(&mut harness, a + egui::vec2(7.0, -6.0));
    assert_eq!(harness.state().hash(), before, "a click edited the input");
    click(&mut harness, a + egui::vec2(7.0, -6.0));
    click(&mut harness, a + egui::vec2(7.0, -6.0));
    assert_eq!(
        harness.state().hash(),
        before,
        "a double-click edited the input"
    );
    // A real drag moves the vertex by the pointer's travel, not to the pointer.
    drag(
        &mut harness,
        a + egui::vec2(7.0, -6.0),
        a + egui::vec2(67.0, -6.0),
    );
    assert_ne!(harness.state().hash(), before);
    let moved = handle_screen(&harness, 0);
    assert!(
        (moved.x - (a.x + 60.0)).abs() < 8.0 && (moved.y - a.y).abs() < 8.0,
        "the handle went from {a:?} to {moved:?}"
    );
    assert_eq!(
        harness.state().step_index(),
        3,
        "the run restarted at the same step"
    );
}

#[test]
fn a_locked_canvas_in_presenter_mode_edits_nothing_but_keys_still_step() {
    let mut harness = harness(Some("#polygon.scanline?step=3"));
    harness.run();
    let a = handle_screen(&harness, 0);
    harness.key_press(Key::F);
    harness.run();
    harness.state_mut().settings.input_locked = true;
    harness.run();
    let before = harness.state().hash();
    assert!(
        harness.state().handle_screens().is_empty(),
        "no handles offered"
    );
    drag(&mut harness, a, a + egui::vec2(80.0, 40.0));
    click(&mut harness, a + egui::vec2(30.0, 30.0));
    assert_eq!(harness.state().hash(), before);
    harness.key_press(Key::ArrowRight);
    harness.run();
    assert_eq!(harness.state().step_index(), 4);
}

/// The arrow keys step the player and never move the keyboard focus: egui's arrow navigation
/// picked a widget not focusable in that frame, an invalid AccessKit tree that panicked (the event
/// fuzz found it on the HSV hexcone at 390 x 768, seed 20261216). Tab still moves the focus.
#[test]
fn arrow_keys_never_move_the_focus() {
    let mut harness = harness_at([390.0, 768.0], Some("#color.hexcone_colors"));
    let mut focused_some = 0;
    for _ in 0..40 {
        harness.key_press(Key::Tab);
        harness.step();
        let focused = harness.ctx.memory(egui::Memory::focused);
        if focused.is_none() {
            continue;
        }
        focused_some += 1;
        for key in [
            Key::ArrowDown,
            Key::ArrowUp,
            Key::ArrowRight,
            Key::ArrowLeft,
        ] {
            harness.key_press(key);
            harness.step();
            let now = harness.ctx.memory(egui::Memory::focused);
            // A text field being typed in keeps the focus too (its arrows move the caret).
            assert_eq!(now, focused, "{key:?} moved the focus");
        }
    }
    assert!(
        focused_some >= 10,
        "Tab focused a widget {focused_some} times"
    );
}

/// Phases, the level above milestones, move a polygon at a time through the z-buffer: Ctrl+Right
/// and Shift+PageDown go to the next step of level 2 in the algorithm's own event list, the
/// player's "Phase" buttons too, and Ctrl+Left / Shift+PageUp come back.
#[test]
fn phases_move_through_a_long_run_a_polygon_at_a_time() {
    let algorithm = stepwise_algorithms::find("hidden.zbuffer").expect("registered");
    let run = algorithm
        .start(&algorithm.example_input())
        .expect("example runs");
    let events = run.events();
    let phases: Vec<usize> = events
        .iter()
        .filter(|event| event.milestone == 2)
        .map(|event| event.step)
        .collect();
    let milestones = events.iter().filter(|event| event.milestone >= 1).count();
    assert!(
        phases.len() >= 3 && phases.len() * 10 < milestones,
        "{} phases, {milestones} milestones",
        phases.len()
    );
    let mut harness = harness(Some("#hidden.zbuffer"));
    for &phase in &phases {
        harness.key_press_modifiers(egui::Modifiers::COMMAND, Key::ArrowRight);
        harness.run();
        assert_eq!(harness.state().step_index(), phase);
    }
    for &phase in phases.iter().rev().skip(1) {
        harness.key_press_modifiers(egui::Modifiers::SHIFT, Key::PageUp);
        harness.run();
        assert_eq!(harness.state().step_index(), phase);
    }
    harness.key_press_modifiers(egui::Modifiers::COMMAND, Key::ArrowLeft);
    harness.run();
    assert_eq!(harness.state().step_index(), 0);
    harness.key_press_modifiers(egui::Modifiers::SHIFT, Key::PageDown);
    harness.run();
    assert_eq!(harness.state().step_index(), phases[0]);
    harness.get_by_label("Phase ⇉").click();
    harness.run();
    assert_eq!(harness.state().step_index(), phases[1]);
    harness.get_by_label("⇇ Phase").click();
    harness.run();
    assert_eq!(harness.state().step_index(), phases[0]);
}

/// The two handles' horizontal distance on screen (Bresenham's from and to).
fn handle_spread(harness: &Harness<'_, StepwiseApp>) -> f32 {
    let xs: Vec<f32> = harness
        .state()
        .handle_screens()
        .iter()
        .map(|(_, at)| at.x)
        .collect();
    xs.iter().copied().fold(f32::MIN, f32::max) - xs.iter().copied().fold(f32::MAX, f32::min)
}

/// Zooming out stops when the scene is a quarter of the fitted view, not a dot; zooming in stops
/// too.
#[test]
fn zoom_is_bounded_relative_to_the_fitted_view() {
    let mut harness = harness(Some("#line.bresenham?from=0,0&to=11,4"));
    let fitted = handle_spread(&harness);
    assert!(fitted > 200.0, "{fitted}");
    let over_canvas = egui::pos2(640.0, 300.0);
    for delta in [-400.0_f32, 400.0] {
        for _ in 0..60 {
            harness.hover_at(over_canvas);
            harness.event(egui::Event::MouseWheel {
                unit: egui::MouseWheelUnit::Point,
                delta: egui::vec2(0.0, delta),
                modifiers: egui::Modifiers::NONE,
            });
            harness.step();
        }
        let spread = handle_spread(&harness);
        if delta < 0.0 {
            assert!(
                spread >= fitted / 4.0 - 1.0,
                "zoomed out to {spread} of {fitted}"
            );
        } else {
            // Eight times the fitted view, or 200 points per cell (11 cells apart) if more.
            let most = (fitted * 8.0).max(11.0 * 200.0);
            assert!(
                spread > fitted * 4.0 && spread <= most * 1.02,
                "zoomed in to {spread} of {fitted}"
            );
        }
    }
}

/// A line longer than the screen: stepping to its first pixel brings the view to it (the fit of
/// the whole line showed its middle), and the user's own pan away stays while nothing moves.
#[test]
fn the_view_follows_the_current_step_out_of_sight() {
    let mut harness = harness(Some("#line.bresenham?from=0,0&to=100000,0"));
    let from_x = |h: &Harness<'_, StepwiseApp>| {
        h.state()
            .handle_screens()
            .iter()
            .map(|(_, at)| at.x)
            .fold(f32::MAX, f32::min)
    };
    assert!(from_x(&harness) < 0.0, "the start is off-screen at first");
    for _ in 0..6 {
        harness.key_press(Key::ArrowRight);
        harness.run();
    }
    let x = from_x(&harness);
    assert!(
        (0.0..1280.0).contains(&x),
        "the start at {x} after stepping to it"
    );
}

/// Choosing an algorithm low in the scrolled list keeps the list where it is: the chosen entry
/// stays under the pointer.
#[test]
fn choosing_in_the_scrolled_list_keeps_it_in_place() {
    let mut harness = harness(None);
    // Far enough that chapter 6 sits mid-list, not so far that the list's end (which moves as
    // chapters are added) clamps the scroll.
    for _ in 0..4 {
        harness.hover_at(egui::pos2(100.0, 500.0));
        harness.event(egui::Event::MouseWheel {
            unit: egui::MouseWheelUnit::Point,
            delta: egui::vec2(0.0, -120.0),
            modifiers: egui::Modifiers::NONE,
        });
        harness.step();
    }
    harness.run();
    let label = "6.2 Midpoint circle";
    let entry = |h: &Harness<'_, StepwiseApp>| {
        h.get_by_role_and_label(egui::accesskit::Role::Button, label)
            .rect()
    };
    let before = entry(&harness);
    assert!(
        before.min.y > 60.0 && before.max.y < 700.0,
        "{label} on screen after scrolling: {before:?}"
    );
    // The pointer was elsewhere the frame before (a browser delivers the move and the press in
    // one frame): egui's drag-to-scroll took the move as a drag of the list.
    harness.hover_at(egui::pos2(100.0, before.min.y - 150.0));
    harness.step();
    let at = before.center();
    harness.event(egui::Event::PointerMoved(at));
    harness.event(egui::Event::PointerButton {
        pos: at,
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: egui::Modifiers::NONE,
    });
    harness.step();
    harness.event(egui::Event::PointerButton {
        pos: at,
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: egui::Modifiers::NONE,
    });
    for _ in 0..10 {
        harness.step();
    }
    harness.run();
    assert_eq!(harness.state().selected_id(), "circle.midpoint");
    let after = entry(&harness);
    assert!(
        (after.min.y - before.min.y).abs() <= 2.0,
        "the entry moved from {before:?} to {after:?}"
    );
}

#[test]
fn swapping_two_operations_changes_the_order_in_the_input_and_the_link() {
    let mut harness = harness(Some(
        "#transform.compose_2d?shape=0,0;1,0;1,1&ops=translate,3,0|rotate,90",
    ));
    assert_eq!(harness.state().selected_id(), "transform.compose_2d");
    let before = harness.state().hash();
    assert!(before.contains("ops=translate,3,0|rotate,90"), "{before}");
    harness
        .get_by_role_and_label(egui::accesskit::Role::Button, "1-2")
        .click();
    harness.run();
    let after = harness.state().hash();
    assert!(after.contains("ops=rotate,90|translate,3,0"), "{after}");
    // The run restarted on the new order and steps to its end.
    harness.key_press(Key::End);
    harness.run();
    assert!(shows_counter(&harness, harness.state().total_steps()));
}

#[test]
fn a_click_on_a_shaded_pixel_opens_its_lighting_equation() {
    let id = "shade.phong";
    let algorithm = stepwise_algorithms::find(id).expect("registered");
    let mut example = algorithm.example();
    let total = algorithm
        .start(&algorithm.example_input())
        .expect("the example runs")
        .total_steps();
    let mut harness = harness(Some(&format!("#{id}?step={total}")));
    harness.run();
    assert_eq!(harness.state().notice(), None);
    // The screen of the image's world from two handles on it (the sphere's centre and the light).
    let handles = stepwise_core::edit::Handles::of(&mut *example);
    let screens = harness.state().handle_screens();
    let on_image: Vec<(stepwise_core::DVec2, egui::Pos2)> = handles
        .iter()
        .enumerate()
        .filter(|(_, handle)| handle.panel == 0)
        .filter_map(|(index, handle)| {
            let screen = screens.iter().find(|(i, _)| *i == index)?.1;
            Some((handle.at, screen))
        })
        .collect();
    let ((w0, s0), (w1, s1)) = on_image
        .iter()
        .flat_map(|a| on_image.iter().map(move |b| (*a, *b)))
        .find(|((w0, _), (w1, _))| (w1.x - w0.x).abs() > 5.0)
        .expect("two handles apart on the image");
    let per_unit = (s1.x - s0.x) / (w1.x - w0.x) as f32;
    let screen_of = |x: f64, y: f64| {
        egui::pos2(
            s0.x + (x - w0.x) as f32 * per_unit,
            s0.y - (y - w0.y) as f32 * per_unit,
        )
    };
    // Pixel (30, 20) lies on the sphere, away from every handle.
    assert!(
        harness
            .query_by_label_contains("lighting at pixel (30, 20)")
            .is_none(),
        "not inspected before the click"
    );
    click(&mut harness, screen_of(30.5, 20.5));
    assert!(
        harness.state().hash().contains("at=30.5"),
        "the click set the inspected pixel: {}",
        harness.state().hash()
    );
    assert_eq!(harness.state().step_index(), total, "the run kept its step");
    // Beside the image (a table panel) and among the step's tables.
    assert!(
        harness
            .query_all_by_label_contains("lighting at pixel (30, 20)")
            .count()
            >= 2,
        "the table of the clicked pixel is shown"
    );
    // Its rows are the model's terms with their numbers.
    assert!(harness.query_all_by_label_contains("N·L").next().is_some());
}

#[test]
fn a_click_on_a_cast_pixel_opens_the_run_at_that_pixel_s_ray() {
    let id = "ray.cast";
    let algorithm = stepwise_algorithms::find(id).expect("registered");
    let example = algorithm.example_input();
    // The screen of two pixels, from the pixel handle of two links.
    let hash_at = |x: u32, y: u32| {
        let mut input = example.clone();
        input["pixel"] = serde_json::json!([x, y]);
        let mut input = algorithm.input(&input).expect("valid");
        stepwise_core::Link::of(id, &mut *input, None).to_hash()
    };
    let mut harness = harness(Some(&hash_at(2, 2)));
    harness.run();
    let screen = |harness: &Harness<'_, StepwiseApp>| {
        harness
            .state()
            .handle_screens()
            .first()
            .map(|(_, at)| *at)
            .expect("the pixel's handle")
    };
    let s0 = screen(&harness);
    harness.state_mut().open_link(&hash_at(30, 20));
    harness.run();
    let s1 = screen(&harness);
    let per_pixel = (s1.x - s0.x) / 28.0;
    let target = egui::pos2(s0.x + 9.0 * per_pixel, s0.y - 12.0 * per_pixel);
    click(&mut harness, target);
    assert!(
        harness.state().hash().contains("px=11,14"),
        "the click picked pixel (11, 14): {}",
        harness.state().hash()
    );
    let mut input = example.clone();
    input["pixel"] = serde_json::json!([11, 14]);
    let step = algorithm
        .input(&input)
        .expect("valid")
        .focus_step()
        .expect("a pixel");
    assert_eq!(
        harness.state().step_index(),
        step,
        "the run opened at the pixel's ray"
    );
    assert!(
        harness
            .query_by_label_contains("Pixel (11, 14): the primary ray")
            .is_some(),
        "its narration is shown"
    );
}

#[test]
fn a_click_on_the_filtered_image_follows_that_pixel_s_footprint() {
    let id = "texture.filtering";
    let algorithm = stepwise_algorithms::find(id).expect("registered");
    let example = algorithm.example_input();
    let hash_at = |x: u32, y: u32| {
        let mut input = example.clone();
        input["pixel"] = serde_json::json!([x, y]);
        let mut input = algorithm.input(&input).expect("valid");
        stepwise_core::Link::of(id, &mut *input, None).to_hash()
    };
    let mut harness = harness(Some(&hash_at(2, 2)));
    harness.run();
    let screen = |harness: &Harness<'_, StepwiseApp>| {
        harness
            .state()
            .handle_screens()
            .first()
            .map(|(_, at)| *at)
            .expect("the pixel's handle")
    };
    let s0 = screen(&harness);
    harness.state_mut().open_link(&hash_at(40, 2));
    harness.run();
    let s1 = screen(&harness);
    let per_pixel = (s1.x - s0.x) / 38.0;
    let target = egui::pos2(s0.x + 9.0 * per_pixel, s0.y - 12.0 * per_pixel);
    click(&mut harness, target);
    assert!(
        harness.state().hash().contains("px=11,14"),
        "the click picked pixel (11, 14): {}",
        harness.state().hash()
    );
    let mut input = example.clone();
    input["pixel"] = serde_json::json!([11, 14]);
    let step = algorithm
        .input(&input)
        .expect("valid")
        .focus_step()
        .expect("a pixel");
    assert_eq!(
        harness.state().step_index(),
        step,
        "the run opened at the pixel's footprint"
    );
    assert!(
        harness
            .query_by_label_contains("Pixel (11, 14): its ray meets the plane")
            .is_some(),
        "its narration is shown"
    );
}
