//! Exporting the current step as PNG or SVG, or a milestone range as an animated GIF, through the
//! same renderer as the CLI.

use stepwise_core::{Palette, Run};
use stepwise_render::{RenderOptions, render_gif, render_png, render_svg};

/// Most frames an animation exported from the app may have (rendering is synchronous).
pub const MAX_GIF_FRAMES: usize = 300;

/// The picture formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// The current step as a PNG.
    Png,
    /// The current step as an SVG.
    Svg,
    /// Milestones from one step to another as an animated GIF.
    Gif,
}

impl Format {
    fn extension(self) -> &'static str {
        match self {
            Self::Png => "png",
            Self::Svg => "svg",
            Self::Gif => "gif",
        }
    }

    fn mime(self) -> &'static str {
        match self {
            Self::Png => "image/png",
            Self::Svg => "image/svg+xml",
            Self::Gif => "image/gif",
        }
    }
}

/// The export window's state.
pub struct Export {
    /// Whether the window is open.
    pub open: bool,
    format: Format,
    scale: f64,
    /// GIF range, as milestone numbers (1-based) of the run.
    first_milestone: usize,
    last_milestone: usize,
    frame_ms: u32,
    /// Whether the step's tables go into the picture.
    tables: bool,
    #[cfg(not(target_arch = "wasm32"))]
    dialog: Option<(egui_file::FileDialog, Vec<u8>)>,
}

impl Default for Export {
    fn default() -> Self {
        Self {
            open: false,
            format: Format::Png,
            scale: 24.0,
            first_milestone: 1,
            last_milestone: usize::MAX,
            frame_ms: 400,
            tables: false,
            #[cfg(not(target_arch = "wasm32"))]
            dialog: None,
        }
    }
}

/// What goes into a picture besides the scene's panels.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Contents {
    /// The step's tables, as panels beside the picture.
    pub tables: bool,
}

/// The scene to draw for the current step.
fn scene(run: &dyn Run, contents: Contents) -> stepwise_core::Scene {
    if contents.tables {
        run.scene_with_tables()
    } else {
        run.scene()
    }
}

/// Renders the chosen picture. The run's cursor is restored for GIFs.
pub fn render(
    run: &mut dyn Run,
    format: Format,
    options: &RenderOptions,
    (milestones, contents): ((usize, usize), Contents),
    frame_ms: u32,
) -> Result<Vec<u8>, String> {
    match format {
        Format::Png => render_png(&scene(run, contents), options).map_err(|e| e.to_string()),
        Format::Svg => render_svg(&scene(run, contents), options)
            .map(String::into_bytes)
            .map_err(|e| e.to_string()),
        Format::Gif => {
            let here = run.step_index();
            let steps: Vec<usize> = run
                .milestones()
                .in_range(1, run.total_steps())
                .map(|(step, _)| step)
                .skip(milestones.0.saturating_sub(1))
                .take(milestones.1.saturating_sub(milestones.0) + 1)
                .take(MAX_GIF_FRAMES)
                .collect();
            if steps.is_empty() {
                return Err("the range holds no milestones".to_owned());
            }
            let scenes: Vec<_> = steps
                .into_iter()
                .map(|step| {
                    run.seek(step);
                    scene(run, contents)
                })
                .collect();
            run.seek(here);
            render_gif(&scenes, options, frame_ms).map_err(|e| e.to_string())
        }
    }
}

impl Export {
    /// The export window. Returns a message for the status line when something was saved or failed.
    pub fn window_ui(
        &mut self,
        ctx: &egui::Context,
        run: &mut dyn Run,
        palette: Palette,
    ) -> Option<String> {
        let mut notice = None;
        #[cfg(not(target_arch = "wasm32"))]
        if let Some((dialog, bytes)) = &mut self.dialog {
            if dialog.show(ctx).selected() {
                if let Some(path) = dialog.path() {
                    notice = Some(match std::fs::write(path, &bytes[..]) {
                        Ok(()) => format!("Saved {}", path.display()),
                        Err(error) => format!("Could not save {}: {error}", path.display()),
                    });
                }
                self.dialog = None;
            } else if !dialog.visible() {
                self.dialog = None;
            }
        }
        if !self.open {
            return notice;
        }
        let milestone_count = run.milestones().len();
        let mut open = self.open;
        egui::Window::new("Export")
            .open(&mut open)
            .resizable(false)
            .collapsible(false)
            .show(ctx, |ui| {
                ui.horizontal(|ui| {
                    ui.selectable_value(&mut self.format, Format::Png, "PNG (this step)");
                    ui.selectable_value(&mut self.format, Format::Svg, "SVG (this step)");
                    ui.selectable_value(&mut self.format, Format::Gif, "GIF (milestones)");
                });
                ui.add(egui::Slider::new(&mut self.scale, 4.0..=64.0).text("pixels per cell"));
                ui.checkbox(&mut self.tables, "with the step's tables");
                if self.format == Format::Gif {
                    let max = milestone_count.max(1);
                    self.last_milestone = self.last_milestone.min(max);
                    ui.horizontal(|ui| {
                        ui.label("milestones");
                        ui.add(egui::DragValue::new(&mut self.first_milestone).range(1..=max));
                        ui.label("to");
                        ui.add(egui::DragValue::new(&mut self.last_milestone).range(1..=max));
                        ui.label(format!("of {milestone_count}"));
                    });
                    ui.add(egui::Slider::new(&mut self.frame_ms, 50..=2000).text("ms per frame"));
                    let frames = self.last_milestone.saturating_sub(self.first_milestone) + 1;
                    if frames > MAX_GIF_FRAMES {
                        ui.label(format!(
                            "Only the first {MAX_GIF_FRAMES} frames are exported."
                        ));
                    }
                }
                if ui.button("Save").clicked() {
                    notice = Some(self.save(run, self.format, palette));
                }
            });
        self.open = open;
        notice
    }

    /// Whether a save dialog is waiting for a file name (always false in the browser).
    pub fn dialog_open(&self) -> bool {
        #[cfg(not(target_arch = "wasm32"))]
        {
            self.dialog.is_some()
        }
        #[cfg(target_arch = "wasm32")]
        {
            false
        }
    }

    /// Renders `format` with the window's settings and hands it to the platform; returns the status.
    pub fn save(&mut self, run: &mut dyn Run, format: Format, palette: Palette) -> String {
        self.format = format;
        let options = RenderOptions {
            scale: self.scale,
            palette,
            caption: true,
        };
        let last = self
            .last_milestone
            .min(run.milestones().len())
            .max(self.first_milestone);
        let range = (self.first_milestone.max(1), last);
        let contents = Contents {
            tables: self.tables,
        };
        match render(run, self.format, &options, (range, contents), self.frame_ms) {
            Ok(bytes) => self.deliver(run, bytes),
            Err(error) => format!("Export failed: {error}"),
        }
    }

    fn file_name(&self, run: &dyn Run) -> String {
        format!(
            "{}-step{}.{}",
            run.meta().id.replace('.', "-"),
            run.step_index(),
            self.format.extension()
        )
    }

    /// Hands the bytes to the platform: a download in the browser, a save dialog natively.
    #[cfg_attr(
        target_arch = "wasm32",
        expect(
            clippy::needless_pass_by_value,
            reason = "natively the dialog keeps the bytes"
        )
    )]
    fn deliver(&mut self, run: &dyn Run, bytes: Vec<u8>) -> String {
        let name = self.file_name(run);
        #[cfg(target_arch = "wasm32")]
        {
            match crate::platform::download(&name, self.format.mime(), &bytes) {
                Ok(()) => format!("Downloaded {name}"),
                Err(error) => error,
            }
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            let _ = self.format.mime();
            let mut dialog = egui_file::FileDialog::save_file(std::env::current_dir().ok())
                .default_filename(&name);
            dialog.open();
            self.dialog = Some((dialog, bytes));
            format!("Choose where to save {name}")
        }
    }
}
