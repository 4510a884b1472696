//! The texture algorithms in the app: the user's own images, dropped on it, become the texture of
//! the input shown; a pixel clicked off the textured patch says so.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use stepwise_app::StepwiseApp;

mod common;
use common::click;

fn harness(hash: &str) -> Harness<'static, StepwiseApp> {
    common::harness(Some(hash))
}

/// A PNG of `width` x `height` pixels, red in its top half and blue below.
fn halves_png(width: u32, height: u32) -> Vec<u8> {
    let image = image::RgbImage::from_fn(width, height, |_, y| {
        image::Rgb(if y < height / 2 {
            [255, 0, 0]
        } else {
            [0, 0, 255]
        })
    });
    let mut bytes = Vec::new();
    image
        .write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )
        .expect("encoded");
    bytes
}

fn drop_file(harness: &mut Harness<'_, StepwiseApp>, name: &str, bytes: Vec<u8>) {
    harness.input_mut().dropped_files.push(egui::DroppedFile {
        name: name.to_owned(),
        bytes: Some(bytes.into()),
        ..Default::default()
    });
    harness.run();
}

#[test]
fn a_dropped_image_becomes_the_texture_and_its_panel_names_the_texels() {
    let mut harness = harness("#texture.inverse_mapping");
    drop_file(&mut harness, "halves test.png", halves_png(40, 20));
    let hash = harness.state().hash();
    assert!(
        hash.contains("tex=image") && hash.contains("teximg=halves"),
        "the link names the image: {hash}"
    );
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert!(
        notice.contains("halves test.png (40 x 20 texels) is the texture now"),
        "{notice}"
    );
    // The run is of the image: reopened from its link (the image is open), its narration names it.
    harness.state_mut().open_link(&hash);
    harness.run();
    assert!(
        harness
            .query_by_label_contains("your image halves test.png")
            .is_some(),
        "the narration names the image"
    );
}

#[test]
fn a_second_image_replaces_the_first_and_an_odd_name_survives_the_link() {
    let mut harness = harness("#texture.filtering");
    drop_file(&mut harness, "first halves.png", halves_png(8, 4));
    assert!(harness.state().hash().contains("teximg=first,halves.png"));
    // The texture is an image already: the new one takes its place.
    drop_file(&mut harness, "Tom & Jerry, 100%.png", halves_png(6, 6));
    let hash = harness.state().hash();
    assert!(
        hash.contains("tex=image") && hash.contains("teximg=Tom,_,Jerry,100_.png"),
        "{hash}"
    );
    // The link opens again as it is (the image is open): no message, the same state.
    harness.state_mut().open_link(&hash);
    harness.run();
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert!(!notice.contains("Could not"), "{notice}");
    assert_eq!(harness.state().hash(), hash);
}

#[test]
fn a_file_that_is_no_image_gets_a_message_and_changes_nothing() {
    let mut harness = harness("#texture.inverse_mapping");
    let before = harness.state().hash();
    drop_file(&mut harness, "notes.txt", b"no pixels in here".to_vec());
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert!(
        notice.starts_with("Could not open the image: `notes.txt` cannot be decoded"),
        "{notice}"
    );
    assert_eq!(harness.state().hash(), before);
}

#[test]
fn an_image_dropped_on_an_algorithm_without_texture_says_where_it_goes() {
    let mut harness = harness("#line.bresenham");
    let before = harness.state().hash();
    drop_file(&mut harness, "halves other.png", halves_png(8, 8));
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert!(notice.contains("takes no texture"), "{notice}");
    assert_eq!(harness.state().hash(), before);
    // A texture algorithm's link may name it now: it is open.
    harness.state_mut().open_link(
        "#texture.filtering?tex=image&teximg=halves,other.png&size=64,48&m=nearest&tilt=12",
    );
    harness.run();
    assert!(
        harness.state().hash().contains("teximg=halves,other.png"),
        "{} {:?}",
        harness.state().hash(),
        harness.state().notice()
    );
    // A link naming an image that was never opened opens with its other settings and the
    // script's texture, and says how to bring the image.
    harness.state_mut().open_link(
        "#texture.filtering?tex=image&teximg=elsewhere.png&size=64,48&m=bilinear&tilt=20",
    );
    harness.run();
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert!(
        notice.contains("names the image elsewhere.png, which is not open here")
            && notice.contains("Drop the image on the page"),
        "{notice}"
    );
    let hash = harness.state().hash();
    assert!(
        hash.contains("tex=lines") && hash.contains("m=bilinear") && hash.contains("tilt=20"),
        "{hash}"
    );
}

#[test]
fn a_pixel_clicked_off_the_textured_octant_gets_a_message_and_changes_nothing() {
    let id = "texture.inverse_mapping";
    let algorithm = stepwise_algorithms::find(id).expect("registered");
    let hash_at = |x: u32, y: u32| {
        let mut input = algorithm.example_input();
        input["pixel"] = serde_json::json!([x, y]);
        let mut input = algorithm.input(&input).expect("valid");
        stepwise_core::Link::of(id, &mut *input, None).to_hash()
    };
    let mut harness = harness(&hash_at(21, 15));
    let screen = |harness: &Harness<'_, StepwiseApp>| {
        harness
            .state()
            .handle_screens()
            .first()
            .map(|(_, at)| *at)
            .expect("the pixel's handle")
    };
    let s0 = screen(&harness);
    harness.state_mut().open_link(&hash_at(23, 15));
    harness.run();
    let per_pixel = (screen(&harness).x - s0.x) / 2.0;
    let before = harness.state().hash();
    // Pixel (2, 2) is outside the sphere's disc.
    click(
        &mut harness,
        egui::pos2(s0.x - 19.0 * per_pixel, s0.y + 13.0 * per_pixel),
    );
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert!(
        notice.starts_with("Not there: field `pixel`")
            && notice.contains("outside the sphere's image"),
        "{notice}"
    );
    assert_eq!(harness.state().hash(), before);
}

#[test]
fn a_file_dropped_on_the_desktop_window_is_read_from_its_path() {
    // The desktop hands over a path, not the bytes.
    let path = std::env::temp_dir().join(format!("stepwise-drop-{}.png", std::process::id()));
    std::fs::write(&path, halves_png(12, 6)).expect("written");
    let mut harness = harness("#texture.mapping");
    harness.input_mut().dropped_files.push(egui::DroppedFile {
        path: Some(path.clone()),
        ..Default::default()
    });
    harness.run();
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    assert!(
        notice.contains(&format!("{name} (12 x 6 texels) is the texture now")),
        "{notice}"
    );
    // A path that has gone by the time it is read: a message naming it.
    std::fs::remove_file(&path).expect("removed");
    harness.input_mut().dropped_files.push(egui::DroppedFile {
        path: Some(path.clone()),
        ..Default::default()
    });
    harness.run();
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert!(
        notice.contains("cannot read") && notice.contains(&name),
        "{notice}"
    );
}

#[test]
fn a_bump_map_taken_from_an_image_is_named_as_the_bump_map() {
    let mut harness = harness("#texture.bump");
    drop_file(&mut harness, "bumps.png", halves_png(8, 8));
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert!(
        notice.contains("bumps.png (8 x 8 texels) is the bump map of the pictures now"),
        "{notice}"
    );
    assert!(harness.state().hash().contains("map=image"));
}
