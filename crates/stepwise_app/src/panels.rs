//! A scene's panels on screen: the main picture and the panels beside it (a depth buffer, a tree, a
//! plot, a table), side by side or stacked when the window is narrow, each panning and zooming on
//! its own.

use egui::{Color32, RichText, Ui};
use stepwise_core::edit::Handle;
use stepwise_core::{Orbit, Palette, Panel, Plot, Scene, Table};

use crate::canvas::{Canvas, CanvasResponse};

/// Narrowest a panel gets before panels are stacked instead of set side by side.
const MIN_PANEL_WIDTH: f32 = 320.0;

/// One canvas per scene panel, kept across steps.
#[derive(Debug, Default)]
pub struct Panels {
    canvases: Vec<Canvas>,
}

impl Panels {
    /// Every panel refits its view at the next frame (another algorithm, another input).
    pub fn refit(&mut self) {
        for canvas in &mut self.canvases {
            canvas.needs_fit = true;
        }
    }

    /// Refits and turns scenes in space back to their own orbit.
    pub fn reset(&mut self) {
        self.canvases.clear();
    }

    /// Where each handle was drawn in the last frame, by its index among all handles.
    pub fn handle_screens(&self) -> Vec<(usize, egui::Pos2)> {
        self.canvases
            .iter()
            .flat_map(|canvas| canvas.handle_screens.iter().copied())
            .collect()
    }

    /// The world point at the centre of each panel's view.
    pub fn centers(&self) -> Vec<stepwise_core::DVec2> {
        self.canvases.iter().map(|canvas| canvas.center).collect()
    }

    /// The orbit the user turned the main panel to, if any.
    pub fn orbit(&self) -> Option<Orbit> {
        self.canvases.first().and_then(|canvas| canvas.orbit)
    }

    /// Draws `scene` and its panels into the available space. Handles are drawn on the panel they
    /// belong to; drags report the handle's index among all of `handles`, clicks only count on the
    /// main panel.
    pub fn panels_ui(
        &mut self,
        ui: &mut Ui,
        scene: &Scene,
        handles: &[Handle],
        palette: Palette,
        stroke_scale: f32,
    ) -> CanvasResponse {
        if self.canvases.len() < 1 + scene.panels.len() {
            self.canvases
                .resize_with(1 + scene.panels.len(), Canvas::default);
        }
        // The panels shown, by index (0 the main one, which a scene of panels only leaves out).
        let shown: Vec<usize> = (usize::from(scene.main_is_empty())..=scene.panels.len()).collect();
        let count = shown.len().max(1);
        let rect = ui.available_rect_before_wrap();
        let side_by_side = rect.width() / count as f32 >= MIN_PANEL_WIDTH || count == 1;
        let gap = 6.0;
        let cell = |index: usize| {
            let n = count as f32;
            if side_by_side {
                let width = (rect.width() - gap * (n - 1.0)) / n;
                let left = rect.left() + index as f32 * (width + gap);
                egui::Rect::from_min_size(
                    egui::pos2(left, rect.top()),
                    egui::vec2(width, rect.height()),
                )
            } else {
                let height = (rect.height() - gap * (n - 1.0)) / n;
                let top = rect.top() + index as f32 * (height + gap);
                egui::Rect::from_min_size(
                    egui::pos2(rect.left(), top),
                    egui::vec2(rect.width(), height),
                )
            }
        };
        // The gaps between panels show the scene's background with a thin rule, not the window's.
        let [r, g, b, _] = palette.background;
        ui.painter()
            .rect_filled(rect, 0.0, Color32::from_rgb(r, g, b));
        for slot in 1..count {
            let edge = cell(slot);
            let [r, g, b, _] = palette.grid;
            let stroke = egui::Stroke::new(1.0, Color32::from_rgb(r, g, b));
            if side_by_side {
                let x = edge.left() - gap / 2.0;
                ui.painter().vline(x, rect.y_range(), stroke);
            } else {
                let y = edge.top() - gap / 2.0;
                ui.painter().hline(rect.x_range(), y, stroke);
            }
        }
        let mut main = CanvasResponse::default();
        let panel_handles = |panel: usize| -> Vec<(usize, &Handle)> {
            handles
                .iter()
                .enumerate()
                .filter(|(_, handle)| handle.panel == panel)
                .collect()
        };
        for (slot, &index) in shown.iter().enumerate() {
            let builder = egui::UiBuilder::new()
                .max_rect(cell(slot))
                .id_salt(("panel", index));
            ui.scope_builder(builder, |ui| {
                let canvas = &mut self.canvases[index];
                if index == 0 {
                    main = canvas.canvas_ui(ui, scene, &panel_handles(0), palette, stroke_scale);
                    return;
                }
                match &scene.panels[index - 1] {
                    Panel::Scene(panel) => {
                        let response = canvas.canvas_ui(
                            ui,
                            panel,
                            &panel_handles(index),
                            palette,
                            stroke_scale,
                        );
                        if response.dragged.is_some() {
                            main.dragged = response.dragged;
                        }
                    }
                    Panel::Plot(plot) => {
                        paint_background(ui, palette);
                        plot_ui(ui, index, plot, palette);
                    }
                    Panel::Table(table) => {
                        paint_background(ui, palette);
                        touch_scroll(egui::ScrollArea::both(), ui)
                            .id_salt(("panel_table", index))
                            .show(ui, |ui| table_ui(ui, table));
                    }
                }
            });
        }
        ui.allocate_rect(rect, egui::Sense::hover());
        main
    }
}

/// The panel's background in the scene's colour, like the canvases beside it.
fn paint_background(ui: &Ui, palette: Palette) {
    let [r, g, b, _] = palette.background;
    ui.painter()
        .rect_filled(ui.max_rect(), 0.0, Color32::from_rgb(r, g, b));
}

/// A table, its highlighted row marked.
pub fn table_ui(ui: &mut Ui, table: &Table) {
    ui.label(RichText::new(&table.title).strong());
    if table.rows.is_empty() {
        ui.label("(empty)");
        return;
    }
    let highlight = ui.visuals().selection.bg_fill;
    // A wide table scrolls sideways on its own; the panel around it does not.
    touch_scroll(egui::ScrollArea::horizontal(), ui)
        .id_salt(("table_scroll", &table.title))
        .show(ui, |ui| table_grid_ui(ui, table, highlight));
}

/// The table's cells, the highlighted row marked.
fn table_grid_ui(ui: &mut Ui, table: &Table, highlight: Color32) {
    egui::Grid::new(("table", &table.title))
        .striped(true)
        .num_columns(table.columns.len())
        .show(ui, |ui| {
            for column in &table.columns {
                ui.label(RichText::new(*column).monospace().strong());
            }
            ui.end_row();
            for (index, row) in table.rows.iter().enumerate() {
                for cell in row {
                    let text = RichText::new(cell).monospace();
                    if table.highlight == Some(index) {
                        ui.label(text.background_color(highlight).strong());
                    } else {
                        ui.label(text);
                    }
                }
                ui.end_row();
            }
        });
}

/// A plot of the algorithm's curves with `egui_plot`, coloured like the canvas.
fn plot_ui(ui: &mut Ui, index: usize, plot: &Plot, palette: Palette) {
    ui.label(RichText::new(&plot.title).strong());
    egui_plot::Plot::new(("algorithm_plot", index))
        .x_axis_label(plot.x_label.clone())
        .y_axis_label(plot.y_label.clone())
        .legend(egui_plot::Legend::default())
        .allow_scroll(false)
        .show(ui, |plot_ui| {
            for series in &plot.series {
                let [r, g, b, _] = palette.color(series.role);
                let mut line = egui_plot::Line::new(
                    series.name.clone(),
                    egui_plot::PlotPoints::from(series.points.clone()),
                )
                .color(Color32::from_rgb(r, g, b))
                .width(2.0);
                if series.filled {
                    line = line.fill(0.0);
                }
                if series.dashed {
                    line = line.style(egui_plot::LineStyle::dashed_loose());
                }
                plot_ui.line(line);
            }
        });
}

/// A scroll area that a touch drags but a mouse does not. egui drags scroll areas with the pointer
/// by default, and a browser can deliver a mouse move and the press that follows in one frame:
/// the move then counted as a drag, and clicking an entry of the scrolled algorithm list moved the
/// list by the pointer's travel (the chosen entry left the view).
pub fn touch_scroll(area: egui::ScrollArea, ui: &Ui) -> egui::ScrollArea {
    area.scroll_source(egui::scroll_area::ScrollSource {
        drag: ui.input(egui::InputState::any_touches),
        ..egui::scroll_area::ScrollSource::ALL
    })
}
