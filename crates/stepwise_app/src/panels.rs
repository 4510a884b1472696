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

    /// Every panel but the main one refits at the next frame: a click on the main picture changed
    /// the input (a pixel picked), so the panels beside it (a ray tree) may have grown, while the
    /// picture clicked keeps the zoom the user chose.
    pub fn refit_beside_main(&mut self) {
        for canvas in self.canvases.iter_mut().skip(1) {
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
        let cells = layout(rect, count);
        // The gaps between panels show the scene's background with a thin rule, not the window's.
        let [r, g, b, _] = palette.background;
        ui.painter()
            .rect_filled(rect, 0.0, Color32::from_rgb(r, g, b));
        let [r, g, b, _] = palette.grid;
        let stroke = egui::Stroke::new(1.0, Color32::from_rgb(r, g, b));
        for edge in &cells {
            if edge.left() > rect.left() + 1.0 {
                ui.painter()
                    .vline(edge.left() - GAP / 2.0, edge.y_range(), stroke);
            }
            if edge.top() > rect.top() + 1.0 {
                ui.painter()
                    .hline(edge.x_range(), edge.top() - GAP / 2.0, stroke);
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
                .max_rect(cells[slot])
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

/// Points between neighbouring panels.
const GAP: f32 = 6.0;

/// Where `count` panels go in `rect`: side by side when each is at least [`MIN_PANEL_WIDTH`]
/// wide; otherwise, in a narrow column, the main panel on top at full width and the others in
/// two columns below it (three or more panels stacked in one column would each be a flat strip
/// whose pictures come out small); one column when even two columns would be too narrow.
fn layout(rect: egui::Rect, count: usize) -> Vec<egui::Rect> {
    let n = count.max(1);
    let row = |area: egui::Rect, k: usize| -> Vec<egui::Rect> {
        let width = (area.width() - GAP * (k as f32 - 1.0)) / k as f32;
        (0..k)
            .map(|i| {
                egui::Rect::from_min_size(
                    egui::pos2(area.left() + i as f32 * (width + GAP), area.top()),
                    egui::vec2(width, area.height()),
                )
            })
            .collect()
    };
    let column = |area: egui::Rect, k: usize| -> Vec<egui::Rect> {
        let height = (area.height() - GAP * (k as f32 - 1.0)) / k as f32;
        (0..k)
            .map(|i| {
                egui::Rect::from_min_size(
                    egui::pos2(area.left(), area.top() + i as f32 * (height + GAP)),
                    egui::vec2(area.width(), height),
                )
            })
            .collect()
    };
    if n == 1 || rect.width() / n as f32 >= MIN_PANEL_WIDTH {
        return row(rect, n);
    }
    if n < 3 || rect.width() / 2.0 < MIN_PANEL_WIDTH * 0.6 {
        return column(rect, n);
    }
    // The main panel on top; the others in rows of two.
    let rows_below = (n - 1).div_ceil(2);
    let main_height = (rect.height() - GAP) * if rows_below == 1 { 0.5 } else { 0.4 };
    let mut cells = vec![egui::Rect::from_min_size(
        rect.min,
        egui::vec2(rect.width(), main_height),
    )];
    let below_top = rect.top() + main_height + GAP;
    let row_height =
        (rect.bottom() - below_top - GAP * (rows_below as f32 - 1.0)) / rows_below as f32;
    for r in 0..rows_below {
        let in_row = (n - 1 - 2 * r).min(2);
        let area = egui::Rect::from_min_size(
            egui::pos2(rect.left(), below_top + r as f32 * (row_height + GAP)),
            egui::vec2(rect.width(), row_height),
        );
        cells.extend(row(area, in_row));
    }
    cells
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

/// The colour of a plotted series, as on the canvas.
fn series_color(series: &stepwise_core::Series, palette: Palette) -> Color32 {
    let [r, g, b, _] = palette.color(series.role);
    Color32::from_rgb(r, g, b)
}

/// The plot's legend as a line of swatches above it: `egui_plot`'s legend sits over the curves, and
/// a narrow plot's top right corner is often where they are.
fn plot_legend_ui(ui: &mut Ui, plot: &Plot, palette: Palette) {
    ui.horizontal_wrapped(|ui| {
        let height = ui.text_style_height(&egui::TextStyle::Body);
        let swatch = egui::vec2(2.0 * height, height);
        for series in &plot.series {
            let name = egui::WidgetText::from(series.name.as_str()).into_galley(
                ui,
                Some(egui::TextWrapMode::Extend),
                f32::INFINITY,
                egui::TextStyle::Body,
            );
            // A swatch and its name move to the next row together: a name wrapped away from its
            // swatch reads as the next series' label.
            let entry_width = swatch.x + ui.spacing().item_spacing.x + name.size().x;
            let row_started = ui.cursor().min.x > ui.max_rect().min.x + 0.5;
            if row_started && entry_width > ui.available_size_before_wrap().x {
                ui.end_row();
            }
            let color = series_color(series, palette);
            let (rect, _) = ui.allocate_exact_size(swatch, egui::Sense::hover());
            let (left, right) = (rect.left_center(), rect.right_center());
            let stroke = egui::Stroke::new(2.0, color);
            if series.filled {
                ui.painter().rect_filled(
                    egui::Rect::from_min_max(rect.left_center(), rect.right_bottom()),
                    0.0,
                    color.gamma_multiply(0.4),
                );
            }
            if series.dashed {
                ui.painter()
                    .extend(egui::Shape::dashed_line(&[left, right], stroke, 4.0, 3.0));
            } else {
                ui.painter().line_segment([left, right], stroke);
            }
            ui.add(egui::Label::new(name));
            ui.add_space(height * 0.5);
        }
    });
}

/// A plot of the algorithm's curves with `egui_plot`, coloured like the canvas.
fn plot_ui(ui: &mut Ui, index: usize, plot: &Plot, palette: Palette) {
    ui.label(RichText::new(&plot.title).strong());
    plot_legend_ui(ui, plot, palette);
    egui_plot::Plot::new(("algorithm_plot", index))
        .x_axis_label(plot.x_label.clone())
        .y_axis_label(plot.y_label.clone())
        .allow_scroll(false)
        .show(ui, |plot_ui| {
            for series in &plot.series {
                let color = series_color(series, palette);
                let mut line = egui_plot::Line::new(
                    series.name.clone(),
                    egui_plot::PlotPoints::from(series.points.clone()),
                )
                .color(color)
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

#[cfg(test)]
#[allow(
    clippy::float_cmp,
    reason = "the cells' edges are copied from the area's, not computed"
)]
mod tests {
    use super::*;

    #[test]
    fn panels_fill_their_area_without_overlapping() {
        let wide = egui::Rect::from_min_size(egui::pos2(10.0, 20.0), egui::vec2(1600.0, 700.0));
        let narrow = egui::Rect::from_min_size(egui::pos2(10.0, 20.0), egui::vec2(490.0, 710.0));
        let phone = egui::Rect::from_min_size(egui::pos2(0.0, 0.0), egui::vec2(300.0, 500.0));
        for rect in [wide, narrow, phone] {
            for count in 1..=5 {
                let cells = layout(rect, count);
                assert_eq!(cells.len(), count);
                for (i, a) in cells.iter().enumerate() {
                    assert!(
                        rect.expand(0.01).contains_rect(*a),
                        "{a:?} outside {rect:?}"
                    );
                    assert!(a.width() > 50.0 && a.height() > 50.0, "{a:?}");
                    for b in &cells[i + 1..] {
                        assert!(
                            !a.shrink(0.01).intersects(b.shrink(0.01)),
                            "{a:?} and {b:?}"
                        );
                    }
                }
            }
        }
        // Wide: a row. A narrow column of three: the main panel on top, two below it.
        assert!(layout(wide, 3).iter().all(|c| c.top() == wide.top()));
        let three = layout(narrow, 3);
        assert_eq!(three[0].width(), narrow.width());
        assert_eq!(three[1].top(), three[2].top());
        assert!(three[1].width() < narrow.width() / 2.0);
        // Too narrow for two columns: one.
        assert!(layout(phone, 3).iter().all(|c| c.width() == phone.width()));
    }
}
