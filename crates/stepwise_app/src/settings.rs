//! What the app remembers between visits, and how it styles itself from it.

use serde::{Deserialize, Serialize};
use stepwise_core::Palette;

/// Persisted preferences (eframe storage: a file natively, local storage on the web).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
#[expect(
    clippy::struct_excessive_bools,
    reason = "independent on/off preferences, persisted as they are"
)]
pub struct Settings {
    /// Dark theme instead of light.
    pub dark: bool,
    /// Presenter mode: larger UI, high contrast, thicker strokes.
    pub presenter: bool,
    /// Playback speed in steps per second.
    pub speed: f64,
    /// Whether the algorithm list on the left is shown.
    pub show_algorithms: bool,
    /// Whether the listing and variables on the right are shown.
    pub show_details: bool,
    /// In presenter mode, the canvas edits nothing (handles and clicks are off; stepping keys
    /// still work), so a stray click in front of the room changes no input.
    pub input_locked: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            dark: false,
            presenter: false,
            speed: 4.0,
            show_algorithms: true,
            show_details: true,
            input_locked: false,
        }
    }
}

/// Slowest and fastest playback, in steps per second: from one decision every two seconds to a
/// ray caster filling thousands of pixels a second (about eight steps a pixel); a frame seeks
/// ahead by the steps due, so a fast speed costs one seek per frame, not one per step.
pub const SPEED_RANGE: std::ops::RangeInclusive<f64> = 0.5..=20_000.0;

/// The UI scale in presenter mode.
pub const PRESENTER_ZOOM: f32 = 1.75;

/// The room presenter mode keeps at its zoom, in points: the player bar, the listing and a canvas
/// fit in it. A window smaller than this times [`PRESENTER_ZOOM`] (a 1280 x 720 or 1024 x 768
/// projector) gets a smaller zoom, never below 1.
pub const PRESENTER_ROOM: egui::Vec2 = egui::vec2(1000.0, 600.0);

/// Presenter mode's zoom for a window of `window` points (at zoom 1).
pub fn presenter_zoom(window: egui::Vec2) -> f32 {
    let fit = (window.x / PRESENTER_ROOM.x).min(window.y / PRESENTER_ROOM.y);
    // Quarter steps, so that resizing the window does not change the zoom at every pixel.
    ((fit * 4.0).floor() / 4.0).clamp(1.0, PRESENTER_ZOOM)
}

impl Settings {
    /// The scene palette for the current theme and mode.
    pub fn palette(&self) -> Palette {
        match (self.dark, self.presenter) {
            (false, false) => Palette::LIGHT,
            (true, false) => Palette::DARK,
            (false, true) => Palette::LIGHT_HIGH_CONTRAST,
            (true, true) => Palette::DARK_HIGH_CONTRAST,
        }
    }

    /// How much thicker than normal scene strokes are drawn.
    pub fn stroke_scale(&self) -> f32 {
        if self.presenter { 2.0 } else { 1.0 }
    }

    /// Faster playback by one notch (about a factor 1.5), within [`SPEED_RANGE`].
    pub fn faster(&mut self) {
        self.speed = (self.speed * 1.5).clamp(*SPEED_RANGE.start(), *SPEED_RANGE.end());
    }

    /// Slower playback by one notch.
    pub fn slower(&mut self) {
        self.speed = (self.speed / 1.5).clamp(*SPEED_RANGE.start(), *SPEED_RANGE.end());
    }

    /// Applies theme, contrast and scale to the egui context.
    pub fn apply(&self, ctx: &egui::Context) {
        let mut visuals = if self.dark {
            egui::Visuals::dark()
        } else {
            egui::Visuals::light()
        };
        if self.presenter {
            let text = if self.dark {
                egui::Color32::WHITE
            } else {
                egui::Color32::BLACK
            };
            visuals.override_text_color = Some(text);
            for widget in [
                &mut visuals.widgets.noninteractive,
                &mut visuals.widgets.inactive,
                &mut visuals.widgets.hovered,
                &mut visuals.widgets.active,
            ] {
                widget.fg_stroke.width *= 1.5;
                widget.bg_stroke.width = widget.bg_stroke.width.max(1.0) * 1.5;
            }
            visuals.widgets.noninteractive.bg_stroke.color = text.gamma_multiply(0.5);
        }
        ctx.set_visuals(visuals);
        let zoom = if self.presenter {
            // The window's size in points at zoom 1 (what the zoom divides).
            let window = ctx.content_rect().size() * ctx.zoom_factor();
            presenter_zoom(window)
        } else {
            1.0
        };
        if (ctx.zoom_factor() - zoom).abs() > 0.01 {
            ctx.set_zoom_factor(zoom);
        }
    }
}

/// Installs the two fonts the app uses: Ubuntu Light for text and Hack for code, both shipped with
/// egui and cut down to the characters Stepwise shows (`stepwise_render::fonts`). Leaving out
/// egui's emoji fonts keeps the web download small.
pub fn install_fonts(ctx: &egui::Context) {
    let mut fonts = egui::FontDefinitions::empty();
    fonts.font_data.insert(
        "Hack".to_owned(),
        std::sync::Arc::new(egui::FontData::from_static(stepwise_render::fonts::HACK)),
    );
    fonts.font_data.insert(
        "Ubuntu-Light".to_owned(),
        std::sync::Arc::new(egui::FontData::from_static(
            stepwise_render::fonts::UBUNTU_LIGHT,
        )),
    );
    fonts.families.insert(
        egui::FontFamily::Proportional,
        vec!["Ubuntu-Light".to_owned(), "Hack".to_owned()],
    );
    fonts.families.insert(
        egui::FontFamily::Monospace,
        vec!["Hack".to_owned(), "Ubuntu-Light".to_owned()],
    );
    ctx.set_fonts(fonts);
}

#[cfg(test)]
mod tests {
    use super::{PRESENTER_ZOOM, presenter_zoom};

    #[test]
    fn presenter_zoom_fits_the_projector() {
        let cases = [
            ([1920.0, 1080.0], PRESENTER_ZOOM),
            ([1600.0, 900.0], 1.5),
            ([1280.0, 800.0], 1.25),
            ([1280.0, 720.0], 1.0),
            ([1024.0, 768.0], 1.0),
            ([800.0, 600.0], 1.0),
            ([3840.0, 2160.0], PRESENTER_ZOOM),
        ];
        for ([width, height], expected) in cases {
            let zoom = presenter_zoom(egui::vec2(width, height));
            assert!((zoom - expected).abs() < 1e-6, "{width} x {height}: {zoom}");
        }
    }
}
