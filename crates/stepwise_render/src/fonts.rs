//! The app's and the pictures' two fonts, cut down at build time to the characters Stepwise can
//! show (the ranges are in this crate's `build.rs`). They are statics, so the web module holds one
//! copy of each, whoever uses them.

/// Hack Regular (monospace: code, labels, numbers), as a TrueType file.
pub static HACK: &[u8] = include_bytes!(concat!(env!("OUT_DIR"), "/hack-subset.ttf"));

/// Ubuntu Light (proportional: narration and the interface), renamed "Ubuntu Light derivative
/// Stepwise" as its licence asks of a modified font, as a TrueType file.
pub static UBUNTU_LIGHT: &[u8] =
    include_bytes!(concat!(env!("OUT_DIR"), "/ubuntu-light-subset.ttf"));

/// The font family of labels and captions in SVG pictures (the raster pictures draw [`HACK`]).
pub const FONT_FAMILY: &str = "Hack, DejaVu Sans Mono, monospace";
