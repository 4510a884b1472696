//! The layout of a phone or a narrow window: the canvas on top, the narration, listing and
//! variables under it, the player at the bottom, and the algorithm list and the input as drawers
//! over the canvas.

use egui::{Align2, Layout, RichText, Ui};

use super::StepwiseApp;

/// Below this width (points) the three columns do not fit: the canvas would be a strip.
pub const NARROW_WIDTH: f32 = 640.0;

/// The share of a narrow window's height the narration and listing take under the canvas.
const DETAILS_SHARE: f32 = 0.42;

/// A drawer over the canvas of a narrow window.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Drawer {
    /// The algorithm list with its filter.
    Algorithms,
    /// The input's editor.
    Input,
}

/// Whether the window is too narrow for the three columns.
pub fn is_narrow(ctx: &egui::Context) -> bool {
    ctx.content_rect().width() < NARROW_WIDTH
}

impl StepwiseApp {
    /// The stacked layout: top bar, canvas, details, player; drawers on demand.
    pub(super) fn narrow_ui(&mut self, ctx: &egui::Context) {
        egui::TopBottomPanel::top("top_bar").show(ctx, |ui| self.narrow_top_bar_ui(ui));
        egui::TopBottomPanel::bottom("player")
            .resizable(false)
            .show(ctx, |ui| self.player_ui(ui));
        let height = ctx.content_rect().height();
        egui::TopBottomPanel::bottom("details_stacked")
            .resizable(true)
            .default_height(height * DETAILS_SHARE)
            .min_height(80.0_f32.min(height * 0.2))
            .max_height(height * 0.7)
            .show(ctx, |ui| {
                crate::panels::touch_scroll(egui::ScrollArea::vertical(), ui)
                    .show(ui, |ui| self.run_details_ui(ui));
            });
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ctx, |ui| self.canvas_ui(ui));
        if let Some(drawer) = self.drawer {
            self.drawer_ui(ctx, drawer);
        }
    }

    /// Two rows: the drawers' buttons and a menu of the rest, then the algorithm's title.
    fn narrow_top_bar_ui(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            for (drawer, label) in [(Drawer::Algorithms, "Algorithms"), (Drawer::Input, "Input")] {
                if ui
                    .selectable_label(self.drawer == Some(drawer), label)
                    .clicked()
                {
                    self.drawer = (self.drawer != Some(drawer)).then_some(drawer);
                }
            }
            ui.with_layout(Layout::right_to_left(egui::Align::Center), |ui| {
                if ui
                    .button("?")
                    .on_hover_text("Keys, mouse and touch")
                    .clicked()
                {
                    self.show_help = !self.show_help;
                }
                ui.menu_button("More", |ui| self.more_menu_ui(ui));
            });
        });
        let meta = self.view().meta();
        let title = RichText::new(format!("{} {}", meta.section, meta.title)).strong();
        ui.add(egui::Label::new(title).truncate());
        self.notice_ui(ui);
    }

    /// What the wide top bar's buttons do, as a menu.
    fn more_menu_ui(&mut self, ui: &mut Ui) {
        if ui.button("Copy link").clicked() {
            self.copy_link(ui);
            ui.close();
        }
        if ui.button("Export").clicked() {
            self.export.open = true;
            ui.close();
        }
        if ui.button(self.theme_label()).clicked() {
            self.settings.dark = !self.settings.dark;
            ui.close();
        }
        if ui.button(self.presenter_label()).clicked() {
            self.toggle_presenter();
            ui.close();
        }
    }

    /// A drawer over the canvas, most of the window's width; choosing an algorithm closes it.
    fn drawer_ui(&mut self, ctx: &egui::Context, drawer: Drawer) {
        let screen = ctx.content_rect();
        let title = match drawer {
            Drawer::Algorithms => "Algorithms",
            Drawer::Input => "Input",
        };
        let before = self.selected;
        let mut open = true;
        egui::Window::new(title)
            .id(egui::Id::new(("drawer", title)))
            .open(&mut open)
            .collapsible(false)
            .resizable(false)
            .anchor(Align2::LEFT_TOP, [0.0, 56.0])
            .fixed_size([screen.width() * 0.92 - 16.0, screen.height() * 0.62])
            .show(ctx, |ui| match drawer {
                Drawer::Algorithms => self.algorithms_ui(ui),
                Drawer::Input => {
                    crate::panels::touch_scroll(egui::ScrollArea::vertical(), ui)
                        .show(ui, |ui| self.input_ui(ui));
                }
            });
        if !open || self.selected != before {
            self.drawer = None;
        }
    }
}
