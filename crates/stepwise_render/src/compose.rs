//! Scenes with panels: every panel drawn as a picture of its own, side by side, with the caption
//! under all of them.

use stepwise_core::{Panel, Scene};

use crate::layout::{MAX_SIDE, wrap};
use crate::{RenderError, RenderOptions};

/// Pixels between two panels.
const GAP: u32 = 16;

/// The panels of `scene` as scenes of their own, main panel first, without captions or panels.
pub(crate) fn parts(scene: &Scene) -> Vec<Scene> {
    let mut main = scene.clone();
    main.panels = Vec::new();
    main.caption = String::new();
    // A scene made only of panels (a plot and a chart) shows no empty picture first.
    let mut parts = if scene.main_is_empty() {
        Vec::new()
    } else {
        vec![main]
    };
    for panel in &scene.panels {
        let mut part = match panel {
            Panel::Scene(scene) => (**scene).clone(),
            Panel::Plot(plot) => plot.to_scene(),
            Panel::Table(table) => table.to_scene(),
        };
        part.panels = Vec::new();
        part.caption = String::new();
        parts.push(part);
    }
    parts
}

/// Where the panels' pictures go in the whole picture, and the caption under them.
pub(crate) struct Frame {
    /// The whole picture's width.
    pub width: u32,
    /// The whole picture's height.
    pub height: u32,
    /// Each panel's left edge.
    pub lefts: Vec<u32>,
    /// The caption, wrapped.
    pub caption_lines: Vec<String>,
    /// Baseline of the first caption line.
    pub caption_top: f64,
    /// Left edge of the caption.
    pub caption_left: f64,
    /// The caption's font size.
    pub caption_font_px: f64,
}

impl Frame {
    /// Lays out panels of `sizes` (width, height) in a row, with `caption` under them.
    pub(crate) fn new(
        sizes: &[(u32, u32)],
        caption: &str,
        options: &RenderOptions,
    ) -> Result<Self, RenderError> {
        let mut lefts = Vec::with_capacity(sizes.len());
        let mut x = 0;
        for (width, _) in sizes {
            lefts.push(x);
            x += width + GAP;
        }
        let width = x.saturating_sub(GAP).max(1);
        let panels_height = sizes.iter().map(|(_, h)| *h).max().unwrap_or(1);
        let caption_font_px = 16.0;
        let caption_left = 12.0;
        let caption_lines = if options.caption && !caption.is_empty() {
            let chars = ((f64::from(width) - 2.0 * caption_left) / (caption_font_px * 0.6))
                .floor()
                .max(10.0) as usize;
            wrap(caption, chars)
        } else {
            Vec::new()
        };
        let caption_h = caption_lines.len() as f64 * caption_font_px * 1.35;
        let height = (f64::from(panels_height) + caption_h + 8.0).ceil() as u32;
        if width > MAX_SIDE || height > MAX_SIDE {
            return Err(RenderError::TooLarge {
                width: u64::from(width),
                height: u64::from(height),
                limit: MAX_SIDE,
            });
        }
        Ok(Self {
            width,
            height,
            lefts,
            caption_lines,
            caption_top: f64::from(panels_height) + caption_font_px,
            caption_left,
            caption_font_px,
        })
    }
}
