//! Exports in the browser: the SVG of each scene is drawn into a canvas by the page, which then
//! encodes a PNG, or hands its pixels back for the GIF encoder. Drawing an SVG image is
//! asynchronous, so an export runs as a task beside the app and reports through [`Progress`].

use std::cell::RefCell;
use std::rc::Rc;

use stepwise_core::Scene;
use stepwise_render::{RenderOptions, RgbaFrame};
use wasm_bindgen::{JsCast as _, JsValue};

use super::Format;

/// Where the running export stands, shared between its task and the export window.
#[derive(Debug, Default)]
pub struct Progress {
    /// Whether a task is running.
    pub running: bool,
    /// Frames drawn so far, and how many there are.
    pub drawn: usize,
    /// Frames in all.
    pub total: usize,
    /// The status message of the export that ended, until the app shows it.
    pub finished: Option<String>,
}

/// The shared progress of the export task.
pub type Shared = Rc<RefCell<Progress>>;

/// What to export, and where the task reports.
pub struct Job {
    /// The scenes to draw: one, or a GIF's frames.
    pub scenes: Vec<Scene>,
    /// The picture format.
    pub format: Format,
    /// Scale, palette and caption.
    pub options: RenderOptions,
    /// A GIF's frame time.
    pub frame_ms: u32,
    /// The download's file name.
    pub file_name: String,
}

/// Starts the export task; the app is asked for a frame whenever it has news.
pub fn start(job: Job, progress: &Shared, repaint: Option<egui::Context>) {
    {
        let mut state = progress.borrow_mut();
        *state = Progress {
            running: true,
            drawn: 0,
            total: job.scenes.len(),
            finished: None,
        };
    }
    let progress = Rc::clone(progress);
    wasm_bindgen_futures::spawn_local(async move {
        let file_name = job.file_name.clone();
        let result = run(job, &progress, repaint.as_ref()).await;
        let mut state = progress.borrow_mut();
        state.running = false;
        state.finished = Some(match result {
            Ok(()) => format!("Downloaded {file_name}"),
            Err(error) => format!("Export failed: {error}"),
        });
        drop(state);
        if let Some(ctx) = repaint {
            ctx.request_repaint();
        }
    });
}

async fn run(job: Job, progress: &Shared, repaint: Option<&egui::Context>) -> Result<(), String> {
    let svgs = job
        .scenes
        .iter()
        .map(|scene| stepwise_render::render_svg_with(scene, &job.options, &png_data_url))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|error| error.to_string())?;
    match job.format {
        Format::Svg => {
            let svg = svgs.first().ok_or("nothing to draw")?;
            crate::platform::download(&job.file_name, job.format.mime(), svg.as_bytes())
        }
        Format::Png => {
            let svg = svgs.first().ok_or("nothing to draw")?;
            let (canvas, _) = rasterize(svg).await?;
            let url = canvas
                .to_data_url()
                .map_err(|_| "the browser could not encode the PNG")?;
            crate::platform::download_url(&job.file_name, &url)
        }
        Format::Gif => {
            let mut frames = Vec::with_capacity(svgs.len());
            for svg in &svgs {
                let (canvas, context) = rasterize(svg).await?;
                frames.push(pixels(&canvas, &context)?);
                progress.borrow_mut().drawn += 1;
                if let Some(ctx) = repaint {
                    ctx.request_repaint();
                }
            }
            let gif =
                stepwise_render::encode_gif(&frames, job.frame_ms, job.options.palette.background)
                    .map_err(|error| error.to_string())?;
            crate::platform::download(&job.file_name, job.format.mime(), &gif)
        }
    }
}

fn fail(what: &str) -> String {
    format!("the browser could not draw the picture ({what})")
}

fn document() -> Result<web_sys::Document, String> {
    web_sys::window()
        .and_then(|window| window.document())
        .ok_or_else(|| fail("no document"))
}

fn new_canvas(
    width: u32,
    height: u32,
) -> Result<
    (
        web_sys::HtmlCanvasElement,
        web_sys::CanvasRenderingContext2d,
    ),
    String,
> {
    let canvas: web_sys::HtmlCanvasElement = document()?
        .create_element("canvas")
        .map_err(|_| fail("canvas"))?
        .dyn_into()
        .map_err(|_| fail("canvas type"))?;
    canvas.set_width(width);
    canvas.set_height(height);
    let context: web_sys::CanvasRenderingContext2d = canvas
        .get_context("2d")
        .ok()
        .flatten()
        .ok_or_else(|| fail("2d context"))?
        .dyn_into()
        .map_err(|_| fail("2d context type"))?;
    Ok((canvas, context))
}

/// A raster image of an SVG picture as a PNG data URL, encoded by a canvas (synchronously).
fn png_data_url(width: u32, height: u32, rgba: &[u8]) -> Option<String> {
    let (canvas, context) = new_canvas(width, height).ok()?;
    let data = web_sys::ImageData::new_with_u8_clamped_array_and_sh(
        wasm_bindgen::Clamped(rgba),
        width,
        height,
    )
    .ok()?;
    context.put_image_data(&data, 0.0, 0.0).ok()?;
    canvas.to_data_url().ok()
}

/// The SVG drawn into a canvas of its own size, with the labels' font embedded (an SVG image
/// cannot use the page's fonts).
async fn rasterize(
    svg: &str,
) -> Result<
    (
        web_sys::HtmlCanvasElement,
        web_sys::CanvasRenderingContext2d,
    ),
    String,
> {
    let svg = stepwise_render::with_embedded_font(svg);
    let options = web_sys::BlobPropertyBag::new();
    options.set_type("image/svg+xml");
    let blob = web_sys::Blob::new_with_str_sequence_and_options(
        &js_sys::Array::of1(&JsValue::from_str(&svg)),
        &options,
    )
    .map_err(|_| fail("blob"))?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(|_| fail("object URL"))?;
    let image = web_sys::HtmlImageElement::new().map_err(|_| fail("image"))?;
    image.set_src(&url);
    let decoded = wasm_bindgen_futures::JsFuture::from(image.decode()).await;
    let _ = web_sys::Url::revoke_object_url(&url);
    decoded.map_err(|_| fail("the SVG did not load"))?;
    let (canvas, context) = new_canvas(image.natural_width(), image.natural_height())?;
    context
        .draw_image_with_html_image_element(&image, 0.0, 0.0)
        .map_err(|_| fail("drawing"))?;
    Ok((canvas, context))
}

/// The canvas's pixels (through the context it was drawn with) for the GIF encoder.
fn pixels(
    canvas: &web_sys::HtmlCanvasElement,
    context: &web_sys::CanvasRenderingContext2d,
) -> Result<RgbaFrame, String> {
    let (width, height) = (canvas.width(), canvas.height());
    let data = context
        .get_image_data(0.0, 0.0, f64::from(width), f64::from(height))
        .map_err(|_| fail("reading the pixels back"))?;
    Ok(RgbaFrame {
        width,
        height,
        pixels: data.data().0,
    })
}
