//! The details panel: the input, the narration, the listing with the current line, the tables
//! and the variables.

use egui::{Color32, RichText, Ui};

use super::StepwiseApp;
use crate::panels::table_ui;

impl StepwiseApp {
    pub(super) fn details_ui(&mut self, ui: &mut Ui) {
        // Vertical only: listing lines wrap to the panel, and a sideways scroll would hide the
        // variable names (tables scroll on their own).
        crate::panels::touch_scroll(egui::ScrollArea::vertical(), ui).show(ui, |ui| {
            // In presenter mode the input folds away (one state per mode), so that the narration,
            // listing and tables fill the panel.
            let presenter = self.settings.presenter;
            egui::CollapsingHeader::new(RichText::new("Input").strong())
                .id_salt(("input", presenter))
                .default_open(!presenter)
                .show(ui, |ui| self.input_ui(ui));
            self.run_details_ui(ui);
        });
    }

    /// The input's editor and the button back to the example.
    pub(super) fn input_ui(&mut self, ui: &mut Ui) {
        if self.view_mut().input_ui(ui) {
            self.panels.refit();
        }
        if ui.small_button("Example input").clicked() {
            self.view_mut().reset_input();
            self.panels.refit();
        }
    }

    /// The input's error, or the step's narration, the listing with the line it executed, the
    /// tables and the variables.
    pub(super) fn run_details_ui(&mut self, ui: &mut Ui) {
        if let Some(error) = self.view().error() {
            ui.colored_label(Color32::from_rgb(200, 60, 0), error);
        }
        let Some(shown) = self.view_mut().shown() else {
            return;
        };
        let Some(run) = self.view().run() else {
            return;
        };
        ui.separator();
        let info = &shown.info;
        ui.label(RichText::new(&info.narration).size(18.0));
        ui.separator();
        let current = run.event().map(|event| usize::from(event.line));
        listing_ui(ui, run.listing().lines, current);
        for table in &info.tables {
            ui.separator();
            table_ui(ui, table);
        }
        ui.separator();
        variables_ui(ui, &info.vars);
    }
}

/// A listing line as displayed: its 1-based number and its text.
pub(super) fn listing_line_text(index: usize, line: &str) -> String {
    format!("{:>2}  {line}", index + 1)
}

/// The pseudocode with line numbers, the line the last step executed highlighted. A line wider than
/// the panel wraps at spaces, its continuation indented under its statement, so that nothing is
/// cut and the panel never scrolls sideways.
fn listing_ui(ui: &mut Ui, lines: &[&str], current: Option<usize>) {
    let highlight = ui.visuals().selection.bg_fill;
    let font = egui::TextStyle::Monospace.resolve(ui.style());
    let char_width = ui.fonts_mut(|fonts| fonts.glyph_width(&font, '0')).max(1.0);
    let columns = ((ui.available_width() / char_width).floor() as usize).max(24);
    for (index, line) in lines.iter().enumerate() {
        let full = listing_line_text(index, line);
        let text = RichText::new(wrap_listing_line(&full, columns).join("\n")).monospace();
        let response = if current == Some(index) {
            let text = text.background_color(highlight).strong();
            ui.add(egui::Label::new(text).wrap_mode(egui::TextWrapMode::Extend))
                .on_hover_text("the line the last step executed")
        } else {
            ui.add(egui::Label::new(text).wrap_mode(egui::TextWrapMode::Extend))
        };
        // Screen readers (and the UI tests) read the line whole, however it wraps.
        response.widget_info(|| egui::WidgetInfo::labeled(egui::WidgetType::Label, true, &full));
    }
}

/// `text` in rows of at most `columns` characters, broken at spaces where it can be; rows after
/// the first start under the statement's first character plus two (a hanging indent).
fn wrap_listing_line(text: &str, columns: usize) -> Vec<String> {
    let chars: Vec<char> = text.chars().collect();
    if chars.len() <= columns {
        return vec![text.to_owned()];
    }
    // "NN  " then the statement's own indentation.
    let indent = 4 + chars.iter().skip(4).take_while(|c| **c == ' ').count() + 2;
    let indent = indent.min(columns / 2);
    let mut rows = Vec::new();
    let mut start = 0;
    let mut width = columns;
    while chars.len() - start > width {
        let window = &chars[start..start + width];
        // The last space in the row (not in its leading indentation) breaks it; a row without one
        // breaks at the width.
        let leading = window.iter().take_while(|c| **c == ' ').count();
        let cut = if chars.get(start + width) == Some(&' ') {
            // The row ends just before a space: it breaks there.
            width
        } else {
            window
                .iter()
                .rposition(|c| *c == ' ')
                .filter(|&at| at > leading)
                .map_or(width, |at| at + 1)
        };
        let row: String = window[..cut].iter().collect();
        rows.push(row.trim_end().to_owned());
        start += cut;
        while chars.get(start) == Some(&' ') {
            start += 1;
        }
        width = columns - indent;
    }
    let rest: String = chars[start..].iter().collect();
    if !rest.is_empty() {
        rows.push(rest);
    }
    let pad = " ".repeat(indent);
    rows.iter()
        .enumerate()
        .map(|(i, row)| {
            if i == 0 {
                row.clone()
            } else {
                format!("{pad}{row}")
            }
        })
        .collect()
}

/// The variables table; values the last step changed are marked.
fn variables_ui(ui: &mut Ui, vars: &[stepwise_core::Var]) {
    egui::Grid::new("variables")
        .striped(true)
        .num_columns(2)
        .show(ui, |ui| {
            for var in vars {
                ui.label(RichText::new(var.name).monospace());
                let value = RichText::new(var.value.to_string()).monospace();
                if var.changed {
                    ui.label(value.strong().color(ui.visuals().warn_fg_color))
                        .on_hover_text("changed by the last step");
                } else {
                    ui.label(value);
                }
                ui.end_row();
            }
        });
}

#[cfg(test)]
mod tests {
    #[test]
    fn long_listing_lines_wrap_under_their_statement() {
        let line = format!(
            "{:>2}  {}",
            5, "    else:  d += 2*(x - y) + 5;  y -= 1   -- M on or outside: SE"
        );
        let rows = super::wrap_listing_line(&line, 40);
        assert!(rows.len() > 1, "{rows:?}");
        assert!(rows.iter().all(|row| row.chars().count() <= 40), "{rows:?}");
        assert_eq!(rows[0], " 5      else:  d += 2*(x - y) + 5;  y -=");
        // Continuation rows start under the statement (column 8) plus two.
        for row in &rows[1..] {
            assert!(
                row.starts_with(&" ".repeat(10)) && !row[10..].starts_with(' '),
                "{row:?}"
            );
        }
        let joined: Vec<&str> = rows.iter().flat_map(|row| row.split_whitespace()).collect();
        let original: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(joined, original, "wrapping loses or adds nothing");
        assert_eq!(super::wrap_listing_line(" 1  x = 0", 40), [" 1  x = 0"]);
    }
}
