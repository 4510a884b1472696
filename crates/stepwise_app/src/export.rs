//! Exporting the current step as PNG or SVG, or a milestone range as an animated GIF, through the
//! same renderer as the CLI. In the browser the page draws the SVG into a canvas for PNG and GIF
//! (`browser.rs`), a frame at a time without blocking the app, so that the web module carries no
//! rasterizer.

#[cfg(target_arch = "wasm32")]
mod browser;

use stepwise_core::{Palette, Run, Scene};
use stepwise_render::RenderOptions;

/// Most frames an animation exported from the app may have.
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

    #[cfg_attr(
        not(target_arch = "wasm32"),
        expect(dead_code, reason = "only the browser names the type of a download")
    )]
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
    /// How the save dialog is made (and where it may save).
    #[cfg(not(target_arch = "wasm32"))]
    pub dialogs: crate::files::Dialogs,
    /// The export running in the browser.
    #[cfg(target_arch = "wasm32")]
    progress: browser::Shared,
    /// For the browser's export task to ask for frames (kept from the last frame drawn).
    #[cfg(target_arch = "wasm32")]
    repaint: Option<egui::Context>,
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
            #[cfg(not(target_arch = "wasm32"))]
            dialogs: crate::files::Dialogs::default(),
            #[cfg(target_arch = "wasm32")]
            progress: browser::Shared::default(),
            #[cfg(target_arch = "wasm32")]
            repaint: None,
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
fn scene(run: &dyn Run, contents: Contents) -> Scene {
    if contents.tables {
        run.scene_with_tables()
    } else {
        run.scene()
    }
}

/// The scenes the chosen picture is drawn from: the current step, or for a GIF one per milestone in
/// `milestones` (1-based, inclusive; at most [`MAX_GIF_FRAMES`]). The run's cursor is restored.
pub fn scenes(
    run: &mut dyn Run,
    format: Format,
    (milestones, contents): ((usize, usize), Contents),
) -> Result<Vec<Scene>, String> {
    if format != Format::Gif {
        return Ok(vec![scene(run, contents)]);
    }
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
    let scenes = steps
        .into_iter()
        .map(|step| {
            run.seek(step);
            scene(run, contents)
        })
        .collect();
    run.seek(here);
    Ok(scenes)
}

/// Renders the chosen picture on the CPU, as the CLI does. The run's cursor is restored for GIFs.
#[cfg(not(target_arch = "wasm32"))]
pub fn render(
    run: &mut dyn Run,
    format: Format,
    options: &RenderOptions,
    selection: ((usize, usize), Contents),
    frame_ms: u32,
) -> Result<Vec<u8>, String> {
    let scenes = scenes(run, format, selection)?;
    let first = scenes.first().ok_or("nothing to draw")?;
    match format {
        Format::Png => stepwise_render::render_png(first, options).map_err(|e| e.to_string()),
        Format::Svg => stepwise_render::render_svg(first, options)
            .map(String::into_bytes)
            .map_err(|e| e.to_string()),
        Format::Gif => {
            stepwise_render::render_gif(&scenes, options, frame_ms).map_err(|e| e.to_string())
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
                    notice = Some(if self.dialogs.allows(path) {
                        match std::fs::write(path, &bytes[..]) {
                            Ok(()) => format!("Saved {}", path.display()),
                            Err(error) => format!("Could not save {}: {error}", path.display()),
                        }
                    } else {
                        format!("Not saved: {}", self.dialogs.refusal(path))
                    });
                }
                self.dialog = None;
            } else if !dialog.visible() {
                self.dialog = None;
            }
        }
        #[cfg(target_arch = "wasm32")]
        {
            self.repaint = Some(ctx.clone());
            notice = self.progress.borrow_mut().finished.take().or(notice);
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
                match self.running() {
                    Some(status) => {
                        ui.horizontal(|ui| {
                            ui.spinner();
                            ui.label(status);
                        });
                    }
                    None => {
                        if ui.button("Save").clicked() {
                            notice = Some(self.save(run, self.format, palette));
                        }
                    }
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

    /// What the export running in the browser is doing, if one is (natively exports are done at
    /// once).
    #[cfg_attr(
        not(target_arch = "wasm32"),
        expect(clippy::unused_self, reason = "natively nothing runs beside the app")
    )]
    fn running(&self) -> Option<String> {
        #[cfg(target_arch = "wasm32")]
        {
            let progress = self.progress.borrow();
            progress.running.then(|| {
                if progress.total > 1 {
                    format!("drawing frame {} of {}", progress.drawn + 1, progress.total)
                } else {
                    "drawing the picture".to_owned()
                }
            })
        }
        #[cfg(not(target_arch = "wasm32"))]
        {
            None
        }
    }

    /// Renders `format` with the window's settings and hands it to the platform; returns the status.
    /// In the browser the page draws it a frame at a time and the download starts when it is done.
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
        #[cfg(not(target_arch = "wasm32"))]
        {
            match render(run, self.format, &options, (range, contents), self.frame_ms) {
                Ok(bytes) => self.deliver(run, bytes),
                Err(error) => format!("Export failed: {error}"),
            }
        }
        #[cfg(target_arch = "wasm32")]
        {
            if let Some(status) = self.running() {
                return format!("An export is still {status}.");
            }
            match scenes(run, self.format, (range, contents)) {
                Ok(scenes) => {
                    let file_name = self.file_name(run);
                    let message = format!("Exporting {file_name}");
                    let job = browser::Job {
                        scenes,
                        format: self.format,
                        options,
                        frame_ms: self.frame_ms,
                        file_name,
                    };
                    browser::start(job, &self.progress, self.repaint.clone());
                    message
                }
                Err(error) => format!("Export failed: {error}"),
            }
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

    /// Hands the bytes to a save dialog.
    #[cfg(not(target_arch = "wasm32"))]
    fn deliver(&mut self, run: &dyn Run, bytes: Vec<u8>) -> String {
        let name = self.file_name(run);
        let mut dialog = self.dialogs.save_file(&name);
        dialog.open();
        self.dialog = Some((dialog, bytes));
        format!("Choose where to save {name}")
    }
}
