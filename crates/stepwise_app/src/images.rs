//! The user's own images as textures: dropped on the page or the window, or opened with a file
//! dialog on the desktop. Each is decoded once into the algorithms' image store and becomes the
//! texture of the input shown, when that input takes one.

use egui::{Align2, Color32, FontId, Id, Order, Ui};
use stepwise_algorithms::texture::images;
use stepwise_core::AnyInput;
use stepwise_core::edit::{ChoiceOption, Editor, Field, Lines, Number, Polygons};

/// Where the images come from: the desktop's "Open image" dialog, and files dropped on the page
/// or window. In the browser the browser decodes them (its PNG and JPEG decoders cost the web
/// module nothing, where the `image` crate's would add 110 KB gzip); natively the `image` crate
/// does.
#[derive(Default)]
pub struct ImageOpener {
    #[cfg(not(target_arch = "wasm32"))]
    dialog: Option<egui_file::FileDialog>,
    /// How the "Open image" dialog is made (and where it may open files).
    #[cfg(not(target_arch = "wasm32"))]
    pub dialogs: crate::files::Dialogs,
    /// Images the browser has decoded, left here by their decoding tasks (the page has one
    /// thread: a shared list costs the module less than a channel).
    #[cfg(target_arch = "wasm32")]
    decoded: std::rc::Rc<std::cell::RefCell<Vec<ImageFile>>>,
    /// The browser's file input of the last picker opened, removed from the page when the next
    /// one opens.
    #[cfg(target_arch = "wasm32")]
    picker: Option<web_sys::HtmlInputElement>,
}

/// A file to open as a texture: its name and its contents, or why they could not be read.
pub struct ImageFile {
    /// The file's name (without its folder).
    pub name: String,
    /// Its contents.
    pub contents: Contents,
}

/// What a file to open holds.
pub enum Contents {
    /// The file's bytes, for the `image` crate to decode.
    Encoded(Vec<u8>),
    /// Pixels the browser decoded: width, height, and 4 bytes (RGBA) per pixel, top row first.
    #[cfg_attr(
        not(target_arch = "wasm32"),
        expect(dead_code, reason = "only the browser decodes images itself")
    )]
    Rgba([u32; 2], Vec<u8>),
    /// Why the file could not be read or decoded, as a sentence's clause naming the file.
    Failed(String),
}

impl ImageOpener {
    /// The "Open image" button: the desktop's file dialog, or the browser's file picker (for a
    /// tablet, where nothing can be dropped).
    pub fn button_ui(&mut self, ui: &mut Ui) {
        if !ui
            .button("Open image")
            .on_hover_text("A PNG or JPEG as the texture (or drop one on the canvas)")
            .clicked()
        {
            return;
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            let filter = Box::new(|path: &std::path::Path| {
                path.extension()
                    .and_then(|e| e.to_str())
                    .is_some_and(|e| ["png", "jpg", "jpeg"].contains(&e.to_lowercase().as_str()))
            });
            let mut dialog = self.dialogs.open_file(filter);
            dialog.open();
            self.dialog = Some(dialog);
        }
        #[cfg(target_arch = "wasm32")]
        self.pick_file(ui.ctx());
    }

    /// Opens the browser's file picker; the file chosen is decoded and handed over like a
    /// dropped one.
    #[cfg(target_arch = "wasm32")]
    fn pick_file(&mut self, ctx: &egui::Context) {
        use wasm_bindgen::JsCast as _;
        let Some(document) = web_sys::window().and_then(|window| window.document()) else {
            return;
        };
        let Some(input) = document
            .create_element("input")
            .ok()
            .and_then(|element| element.dyn_into::<web_sys::HtmlInputElement>().ok())
        else {
            return;
        };
        input.set_type("file");
        input.set_accept("image/png,image/jpeg");
        // In the page (hidden): some browsers open no picker for an input in no document.
        let _ = input.set_attribute("style", "display: none");
        if let Some(body) = document.body() {
            let _ = body.append_child(&input);
        }
        // The one before, if its picker was cancelled.
        if let Some(old) = self.picker.take() {
            old.remove();
        }
        let decoded = std::rc::Rc::clone(&self.decoded);
        let ctx = ctx.clone();
        let chosen = input.clone();
        // Called once when a file is chosen (never if the picker is cancelled).
        let on_change = wasm_bindgen::closure::Closure::once_into_js(move || {
            let Some(file) = chosen.files().and_then(|files| files.get(0)) else {
                return;
            };
            wasm_bindgen_futures::spawn_local(async move {
                let name = file.name();
                let contents = match wasm_bindgen_futures::JsFuture::from(file.array_buffer()).await
                {
                    Ok(buffer) => {
                        browser_decode(&name, &js_sys::Uint8Array::new(&buffer).to_vec()).await
                    }
                    Err(_) => Contents::Failed(format!("the browser could not read {name}")),
                };
                decoded.borrow_mut().push(ImageFile { name, contents });
                ctx.request_repaint();
            });
        });
        input.set_onchange(Some(on_change.unchecked_ref()));
        input.click();
        self.picker = Some(input);
    }

    /// The files ready to open: dropped this frame, chosen in the dialog, or (in the browser)
    /// decoded since the last frame.
    pub fn files(&mut self, ctx: &egui::Context) -> Vec<ImageFile> {
        let mut files = Vec::new();
        for file in ctx.input(|i| i.raw.dropped_files.clone()) {
            let name = if file.name.is_empty() {
                file.path
                    .as_ref()
                    .and_then(|path| path.file_name())
                    .map_or_else(
                        || "the image".to_owned(),
                        |n| n.to_string_lossy().into_owned(),
                    )
            } else {
                file.name.clone()
            };
            let contents = match (&file.bytes, &file.path) {
                (Some(bytes), _) => Contents::Encoded(bytes.to_vec()),
                (None, Some(path)) => read(path),
                (None, None) => Contents::Failed(format!("the contents of {name} did not arrive")),
            };
            self.arrived(ctx, ImageFile { name, contents }, &mut files);
        }
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(dialog) = &mut self.dialog {
            if dialog.show(ctx).selected() {
                if let Some(path) = dialog.path() {
                    let name = path.file_name().map_or_else(
                        || "the image".to_owned(),
                        |n| n.to_string_lossy().into_owned(),
                    );
                    let contents = if self.dialogs.allows(path) {
                        read(path)
                    } else {
                        Contents::Failed(self.dialogs.refusal(path))
                    };
                    files.push(ImageFile { name, contents });
                }
                self.dialog = None;
            } else if !dialog.visible() {
                self.dialog = None;
            }
        }
        #[cfg(target_arch = "wasm32")]
        files.append(&mut self.decoded.borrow_mut());
        files
    }

    /// A file has arrived: natively it is ready; in the browser its decoding starts, and it is
    /// ready in a later frame.
    #[cfg(not(target_arch = "wasm32"))]
    #[expect(
        clippy::unused_self,
        reason = "in the browser the decoding tasks report to it"
    )]
    fn arrived(&self, _: &egui::Context, file: ImageFile, files: &mut Vec<ImageFile>) {
        files.push(file);
    }

    #[cfg(target_arch = "wasm32")]
    fn arrived(&self, ctx: &egui::Context, file: ImageFile, _: &mut Vec<ImageFile>) {
        let decoded = std::rc::Rc::clone(&self.decoded);
        let ctx = ctx.clone();
        wasm_bindgen_futures::spawn_local(async move {
            let contents = match file.contents {
                Contents::Encoded(bytes) => browser_decode(&file.name, &bytes).await,
                other => other,
            };
            decoded.borrow_mut().push(ImageFile {
                name: file.name,
                contents,
            });
            ctx.request_repaint();
        });
    }
}

/// Decodes an image with the browser: a blob, `createImageBitmap`, drawn on an offscreen canvas
/// and read back. A large image is refused before its pixels are copied.
#[cfg(target_arch = "wasm32")]
async fn browser_decode(name: &str, bytes: &[u8]) -> Contents {
    // The bytes are no image the browser can read: the file is at fault.
    let undecodable = || {
        Contents::Failed(
            images::ImageError::Undecodable {
                name: name.to_owned(),
                reason: "the browser cannot read it".to_owned(),
            }
            .to_string(),
        )
    };
    // The browser lacks something (an old one without OffscreenCanvas): the file is not at fault.
    let unsupported =
        |what: &str| Contents::Failed(format!("this browser cannot read images back ({what})"));
    let Some(window) = web_sys::window() else {
        return unsupported("no window");
    };
    let array = js_sys::Uint8Array::from(bytes);
    let Ok(blob) = web_sys::Blob::new_with_u8_array_sequence(&js_sys::Array::of1(&array)) else {
        return unsupported("Blob");
    };
    let Ok(promise) = window.create_image_bitmap_with_blob(&blob) else {
        return unsupported("createImageBitmap");
    };
    let Ok(Ok(bitmap)) = wasm_bindgen_futures::JsFuture::from(promise)
        .await
        .map(wasm_bindgen::JsCast::dyn_into::<web_sys::ImageBitmap>)
    else {
        return undecodable();
    };
    let size = [bitmap.width(), bitmap.height()];
    let contents = if size
        .iter()
        .any(|&side| side > images::MAX_IMAGE_SIDE || side == 0)
    {
        // The store's own check words the message; no pixels are needed for it.
        Contents::Rgba(size, Vec::new())
    } else {
        match read_back(&bitmap, size) {
            Ok(pixels) => Contents::Rgba(size, pixels),
            Err(what) => unsupported(what),
        }
    };
    bitmap.close();
    contents
}

/// The bitmap's pixels, RGBA, top row first.
#[cfg(target_arch = "wasm32")]
fn read_back(bitmap: &web_sys::ImageBitmap, [w, h]: [u32; 2]) -> Result<Vec<u8>, &'static str> {
    use wasm_bindgen::JsCast as _;
    let canvas = web_sys::OffscreenCanvas::new(w, h).map_err(|_| "OffscreenCanvas")?;
    let context: web_sys::OffscreenCanvasRenderingContext2d = canvas
        .get_context("2d")
        .ok()
        .flatten()
        .and_then(|context| context.dyn_into().ok())
        .ok_or("a 2D context")?;
    context
        .draw_image_with_image_bitmap(bitmap, 0.0, 0.0)
        .map_err(|_| "drawImage")?;
    let data = context
        .get_image_data(0.0, 0.0, f64::from(w), f64::from(h))
        .map_err(|_| "getImageData")?
        .data();
    Ok(data.0)
}

/// The file's bytes, unless it is far larger than any image accepted.
#[cfg(not(target_arch = "wasm32"))]
fn read(path: &std::path::Path) -> Contents {
    let cannot = |error: std::io::Error| {
        Contents::Failed(format!("cannot read {}: {error}", path.display()))
    };
    match std::fs::metadata(path) {
        Err(error) => cannot(error),
        Ok(meta) if meta.len() > images::MAX_FILE_BYTES => Contents::Failed(format!(
            "{} is {} MB, more than an image of at most {} x {} pixels needs",
            path.display(),
            meta.len() >> 20,
            images::MAX_IMAGE_SIDE,
            images::MAX_IMAGE_SIDE
        )),
        Ok(_) => std::fs::read(path).map_or_else(cannot, Contents::Encoded),
    }
}

#[cfg(target_arch = "wasm32")]
fn read(_: &std::path::Path) -> Contents {
    Contents::Failed("the browser gave no contents for it".to_owned())
}

/// Puts `file` into the image store; returns the image or the message saying why not.
pub fn open(file: ImageFile) -> Result<images::LoadedImage, String> {
    let opened = match file.contents {
        #[cfg(not(target_arch = "wasm32"))]
        Contents::Encoded(bytes) => images::load(&file.name, &bytes),
        // In the browser every file is decoded by the browser before it is opened.
        #[cfg(target_arch = "wasm32")]
        Contents::Encoded(_) => {
            return Err(format!("Could not open {}: it was not decoded.", file.name));
        }
        Contents::Rgba(size, pixels) => images::load_rgba(&file.name, size, &pixels),
        Contents::Failed(message) => return Err(format!("Could not open the image: {message}.")),
    };
    opened.map_err(|error| format!("Could not open the image: {error}."))
}

/// While files are dragged over the page, a large hint over everything says what a drop does.
pub fn hover_ui(ctx: &egui::Context) {
    if ctx.input(|i| i.raw.hovered_files.is_empty()) {
        return;
    }
    let screen = ctx.content_rect();
    let painter = ctx.layer_painter(egui::LayerId::new(Order::Foreground, Id::new("image drop")));
    painter.rect_filled(screen, 0.0, Color32::from_black_alpha(170));
    painter.text(
        screen.center(),
        Align2::CENTER_CENTER,
        "Drop a PNG or JPEG to use it as the texture",
        FontId::proportional(28.0),
        Color32::WHITE,
    );
}

/// An editor that makes an input's first texture the image `name`: it chooses the texture's
/// "image" kind, then writes the name into the field that follows it. Texture fields are known by
/// their options, so that any algorithm taking a texture takes an image without more code.
pub struct UseImage<'a> {
    name: &'a str,
    state: Progress,
    /// The label of the texture field chosen ("texture", "bump map of the pictures").
    label: &'static str,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Progress {
    Looking,
    Chosen,
    Done,
}

impl<'a> UseImage<'a> {
    /// Makes `input`'s first texture the image `name`; returns that texture's label, if it
    /// has one.
    pub fn apply(input: &mut dyn AnyInput, name: &'a str) -> Option<&'static str> {
        let mut editor = Self {
            name,
            state: Progress::Looking,
            label: "",
        };
        input.edit(&mut editor);
        (editor.state == Progress::Done).then_some(editor.label)
    }
}

impl Editor for UseImage<'_> {
    fn integers(&mut self, _: &Field, _: &mut [i64], _: &Number) {}
    fn reals(&mut self, _: &Field, _: &mut [f64], _: &Number) {}
    fn real_list(&mut self, _: &Field, _: &mut Vec<f64>, _: (usize, usize), _: &Number) {}

    fn choice(&mut self, field: &Field, selected: &mut usize, options: &[ChoiceOption]) {
        if self.state == Progress::Looking
            && let Some(image) = texture_image_option(options)
        {
            *selected = image;
            self.state = Progress::Chosen;
            self.label = field.label;
        }
    }

    fn flag(&mut self, _: &Field, _: &mut bool) {}
    fn polygons(&mut self, _: &Field, _: &mut Polygons, _: &Number) {}

    fn optional(&mut self, _: &Field, present: &mut bool) -> bool {
        *present
    }

    fn lines(&mut self, _: &Field, value: &mut dyn Lines) {
        if self.state == Progress::Chosen {
            // The image kind's one field is the image's name.
            self.state = if value.set_lines(&[self.name]).is_ok() {
                Progress::Done
            } else {
                Progress::Looking
            };
        }
    }
}

/// An editor that finds the images an input's textures name; [`ReplaceMissing`] then turns each
/// texture whose image is not open into the script's line texture, so that a link from another
/// machine opens with all its other settings.
struct MissingImages {
    /// Per texture visited: the image it names, if any.
    named: Vec<Option<String>>,
    /// The texture being visited, and whether it chose an image.
    current: Option<(usize, bool)>,
}

/// Makes every texture of `input` whose image is not open the script's line texture; returns the
/// names of those images.
pub fn forget_missing_images(input: &mut dyn AnyInput) -> Vec<String> {
    let mut editor = MissingImages {
        named: Vec::new(),
        current: None,
    };
    input.edit(&mut editor);
    let missing: Vec<String> = editor
        .named
        .iter()
        .flatten()
        .filter(|name| images::get(name).is_none())
        .cloned()
        .collect();
    if !missing.is_empty() {
        input.edit(&mut ReplaceMissing {
            named: &editor.named,
            texture: 0,
        });
    }
    missing
}

impl Editor for MissingImages {
    fn integers(&mut self, _: &Field, _: &mut [i64], _: &Number) {}
    fn reals(&mut self, _: &Field, _: &mut [f64], _: &Number) {}
    fn real_list(&mut self, _: &Field, _: &mut Vec<f64>, _: (usize, usize), _: &Number) {}

    fn choice(&mut self, _: &Field, selected: &mut usize, options: &[ChoiceOption]) {
        if let Some(image) = texture_image_option(options) {
            self.named.push(None);
            self.current = Some((self.named.len() - 1, *selected == image));
        } else {
            self.current = None;
        }
    }

    fn flag(&mut self, _: &Field, _: &mut bool) {}
    fn polygons(&mut self, _: &Field, _: &mut Polygons, _: &Number) {}

    fn optional(&mut self, _: &Field, present: &mut bool) -> bool {
        *present
    }

    fn lines(&mut self, _: &Field, value: &mut dyn Lines) {
        if let Some((index, true)) = self.current.take() {
            self.named[index] = Some(value.lines().join(" "));
        }
    }
}

/// The second pass of [`forget_missing_images`].
struct ReplaceMissing<'a> {
    named: &'a [Option<String>],
    /// Textures visited so far.
    texture: usize,
}

impl Editor for ReplaceMissing<'_> {
    fn integers(&mut self, _: &Field, _: &mut [i64], _: &Number) {}
    fn reals(&mut self, _: &Field, _: &mut [f64], _: &Number) {}
    fn real_list(&mut self, _: &Field, _: &mut Vec<f64>, _: (usize, usize), _: &Number) {}

    fn choice(&mut self, _: &Field, selected: &mut usize, options: &[ChoiceOption]) {
        if texture_image_option(options).is_some() {
            let missing = self
                .named
                .get(self.texture)
                .and_then(Option::as_deref)
                .is_some_and(|name| images::get(name).is_none());
            if missing {
                // The first kind is the script's line texture.
                *selected = 0;
            }
            self.texture += 1;
        }
    }

    fn flag(&mut self, _: &Field, _: &mut bool) {}
    fn polygons(&mut self, _: &Field, _: &mut Polygons, _: &Number) {}

    fn optional(&mut self, _: &Field, present: &mut bool) -> bool {
        *present
    }

    fn lines(&mut self, _: &Field, _: &mut dyn Lines) {}
}

/// The index of the "image" option, when `options` are a texture's kinds.
fn texture_image_option(options: &[ChoiceOption]) -> Option<usize> {
    let named = |name: &str| options.iter().position(|option| option.name == name);
    named("checker").and(named("image"))
}
