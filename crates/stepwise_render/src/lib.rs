//! Scene to pictures: PNG and GIF through `tiny-skia` (the `raster` feature, on by default), and SVG
//! text. Without `raster` (the web module) the browser rasterizes the SVG and this crate encodes
//! the GIF from its frames.
//!
//! This is the one CPU renderer of Stepwise: the CLI's exports, the app's export buttons and the
//! golden-image tests all go through it, so a slide looks like a golden test and like the screen.
//!
//! ```
//! use stepwise_core::{DVec2, Role, Scene, Shape, WorldRect};
//! use stepwise_render::{RenderOptions, render_png};
//!
//! let mut scene = Scene::new(WorldRect::from_corners(DVec2::splat(-1.0), DVec2::splat(3.0)));
//! scene.push(Shape::Grid { min: [0, 0], max: [2, 2] });
//! scene.cells(vec![[0, 0], [1, 1], [2, 2]], Role::Set);
//! let png = render_png(&scene, &RenderOptions::default()).expect("a small picture");
//! assert_eq!(&png[1..4], b"PNG");
//! ```

mod compose;
pub mod fonts;
mod gif;
#[cfg(feature = "raster")]
mod golden;
mod layout;
#[cfg(feature = "raster")]
mod raster;
mod svg;
#[cfg(feature = "raster")]
mod text;

pub use gif::{RgbaFrame, encode_gif};
#[cfg(feature = "raster")]
pub use golden::{Mismatch, compare_images};
pub use layout::{Layout, RenderOptions};
#[cfg(feature = "raster")]
pub use raster::{render_gif, render_pixmap, render_png, render_rgba};
#[cfg(feature = "raster")]
pub use svg::render_svg;
pub use svg::{EncodeImage, render_svg_with, with_embedded_font};

/// Why a picture could not be made.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// The picture would be too large to allocate or to be of use.
    #[error(
        "the picture would be {width} x {height} pixels, over the limit of {limit} pixels per side; \
         choose a smaller scale"
    )]
    TooLarge {
        /// Width in pixels.
        width: u64,
        /// Height in pixels.
        height: u64,
        /// The largest side allowed.
        limit: u32,
    },
    /// A GIF needs at least one frame.
    #[error("an animation needs at least one frame")]
    NoFrames,
    /// The image encoder failed.
    #[error("could not encode the picture: {0}")]
    Encode(String),
}
