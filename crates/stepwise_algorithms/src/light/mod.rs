//! Lighting, shading, transparency and shadows (script 8.1-8.4).
//!
//! The lighting model of 8.1 is evaluated term by term in [`model`], which every algorithm of the
//! chapter (and the ray tracer after it) calls, so that a term is written once and every picture
//! agrees with the numbers `light.phong` shows.

#![allow(
    clippy::doc_markdown,
    reason = "the docs write the script's formulas (k_a, O_d, N·L, f_att), which are not code"
)]
#![allow(
    clippy::many_single_char_names,
    reason = "the script names its vectors N, L, R, V, H and its colours I, O"
)]
pub mod alpha_blend;
pub mod model;
pub mod phong;
pub mod refraction;
pub mod shading;
pub mod shadow;

/// `text` with its first letter upper case. ASCII only, on purpose: a variable such as θ at the
/// start of a sentence keeps its case, and the web module needs no Unicode case tables.
pub(crate) fn capitalized(text: &str) -> String {
    let mut chars = text.chars();
    chars.next().map_or_else(String::new, |first| {
        let mut capitalized = String::with_capacity(text.len());
        capitalized.push(first.to_ascii_uppercase());
        capitalized.push_str(chars.as_str());
        capitalized
    })
}
