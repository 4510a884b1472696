//! Scene to pictures: PNG and GIF through `tiny-skia`, and SVG text.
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
mod golden;
mod layout;
mod raster;
mod svg;
mod text;

pub use golden::{Mismatch, compare_images};
pub use layout::{Layout, RenderOptions};
pub use raster::{render_gif, render_pixmap, render_png, render_rgba};
pub use svg::render_svg;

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
