//! The Stepwise app: the player, the canvas and one view per algorithm, for the browser (the
//! `cdylib` and [`web::WebHandle`]) and the desktop (the `stepwise_app` binary).

mod app;
mod canvas;
mod editor;
pub mod export;
#[cfg(not(target_arch = "wasm32"))]
pub mod files;
mod fill;
mod images;
pub mod panels;
mod platform;
mod settings;
pub mod views;
#[cfg(target_arch = "wasm32")]
pub mod web;

pub use app::{Command, SHORTCUTS, StepwiseApp};
pub use export::Format;
pub use settings::{PRESENTER_ZOOM, Settings, install_fonts, presenter_zoom};

/// Builds the app for eframe: fonts, persisted settings, and the share link to open.
pub fn create_app(cc: &eframe::CreationContext<'_>, hash: Option<&str>) -> StepwiseApp {
    install_fonts(&cc.egui_ctx);
    let settings: Settings = cc
        .storage
        .and_then(|storage| storage.get_string(SETTINGS_KEY))
        .and_then(|json| serde_json::from_str(&json).ok())
        .unwrap_or_default();
    StepwiseApp::new(settings, hash)
}

/// Where the settings are stored (a file natively, local storage on the web), as JSON: `serde_json`
/// is in the module anyway, while eframe's own `get_value` would link `ron`.
pub const SETTINGS_KEY: &str = "stepwise_settings";
