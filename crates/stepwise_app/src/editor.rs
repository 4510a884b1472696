//! The one input editor: an [`Editor`] that draws every field kind as egui widgets.
//!
//! Algorithms describe their inputs ([`stepwise_core::Edit`]); this file turns each field kind into
//! widgets once (numbers as drag fields or sliders, choices as buttons or a list, polygons as
//! vertex rows or text), so a new algorithm needs no editor code.

use egui::{Color32, RichText, Ui};
use stepwise_core::AnyInput;
use stepwise_core::edit::{
    ChoiceOption, Editor, Field, Lines, MAX_VERTEX_HANDLES, Number, Place, Polygons,
    parse_polygons, polygons_text, vertex_name,
};

/// Draws an input's fields into `ui`; `changed` tells whether the user changed any.
pub struct EguiEditor<'a> {
    ui: &'a mut Ui,
    /// Whether a widget changed the input.
    pub changed: bool,
    /// Set by an optional field whose checkbox already showed the label.
    label_shown: bool,
    id_salt: &'static str,
}

impl<'a> EguiEditor<'a> {
    /// An editor drawing into `ui`; `id_salt` keeps widget state apart per algorithm.
    pub fn new(ui: &'a mut Ui, id_salt: &'static str) -> Self {
        Self {
            ui,
            changed: false,
            label_shown: false,
            id_salt,
        }
    }

    /// A row: the field's label, then its widgets.
    fn row(&mut self, field: &Field, add: impl FnOnce(&mut Ui) -> bool) {
        let label = !std::mem::take(&mut self.label_shown);
        let changed = self
            .ui
            .horizontal_wrapped(|ui| {
                if label {
                    ui.label(field.label);
                }
                add(ui)
            })
            .inner;
        self.changed |= changed;
    }
}

/// A real number's widget.
fn real_ui(ui: &mut Ui, value: &mut f64, number: &Number, prefix: &str) -> bool {
    let prefix = if prefix.is_empty() {
        String::new()
    } else {
        format!("{prefix} ")
    };
    if number.slider {
        ui.add(
            egui::Slider::new(value, number.min..=number.max)
                .logarithmic(number.logarithmic)
                .max_decimals(number.decimals)
                .prefix(prefix),
        )
        .changed()
    } else {
        ui.add(
            egui::DragValue::new(value)
                .range(number.min..=number.max)
                .speed(number.drag_speed())
                .max_decimals(number.decimals)
                .prefix(prefix),
        )
        .changed()
    }
}

/// An integer's widget.
fn integer_ui(ui: &mut Ui, value: &mut i64, number: &Number, prefix: &str) -> bool {
    let (min, max) = (number.min as i64, number.max as i64);
    let prefix = if prefix.is_empty() {
        String::new()
    } else {
        format!("{prefix} ")
    };
    if number.slider {
        ui.add(egui::Slider::new(value, min..=max).prefix(prefix))
            .changed()
    } else {
        ui.add(
            egui::DragValue::new(value)
                .range(min..=max)
                .speed(number.drag_speed().max(0.05))
                .prefix(prefix),
        )
        .changed()
    }
}

/// The component's prefix: empty for single values.
fn prefix(field: &Field, count: usize, index: usize) -> &'static str {
    if count == 1 {
        ""
    } else {
        field.components.get(index).copied().unwrap_or("")
    }
}

/// A colour swatch of `rgb` (components in [0, 1]).
fn swatch_ui(ui: &mut Ui, rgb: &[f64]) {
    let byte = |v: f64| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    if let [r, g, b] = rgb {
        let (rect, _) = ui.allocate_exact_size(egui::vec2(28.0, 18.0), egui::Sense::hover());
        ui.painter()
            .rect_filled(rect, 3.0, Color32::from_rgb(byte(*r), byte(*g), byte(*b)));
    }
}

impl Editor for EguiEditor<'_> {
    fn integers(&mut self, field: &Field, values: &mut [i64], number: &Number) {
        let count = values.len();
        self.row(field, |ui| {
            let mut changed = false;
            for (index, value) in values.iter_mut().enumerate() {
                let number = field.number(index, number);
                changed |= integer_ui(ui, value, number, prefix(field, count, index));
            }
            changed
        });
    }

    fn reals(&mut self, field: &Field, values: &mut [f64], number: &Number) {
        let count = values.len();
        self.row(field, |ui| {
            let mut changed = false;
            for (index, value) in values.iter_mut().enumerate() {
                let number = field.number(index, number);
                changed |= real_ui(ui, value, number, prefix(field, count, index));
            }
            if field.colour {
                swatch_ui(ui, values);
            }
            changed
        });
    }

    fn real_list(
        &mut self,
        field: &Field,
        values: &mut Vec<f64>,
        (fewest, most): (usize, usize),
        number: &Number,
    ) {
        self.row(field, |ui| {
            let mut changed = false;
            for (index, value) in values.iter_mut().enumerate() {
                changed |= real_ui(ui, value, number, prefix(field, most, index));
            }
            if fewest < most {
                // The last component is optional (W of a homogeneous point).
                let name = field.components.get(most - 1).copied().unwrap_or("more");
                let mut full = values.len() == most;
                if ui.checkbox(&mut full, name).changed() {
                    values.resize(if full { most } else { fewest }, 1.0);
                    changed = true;
                }
            }
            changed
        });
    }

    fn choice(&mut self, field: &Field, selected: &mut usize, options: &[ChoiceOption]) {
        let id_salt = (self.id_salt, field.key);
        self.row(field, |ui| {
            let before = *selected;
            if options.len() <= 4 {
                for (index, option) in options.iter().enumerate() {
                    ui.selectable_value(selected, index, option.label);
                }
            } else {
                let current = options.get(*selected).map_or("", |o| o.label);
                egui::ComboBox::from_id_salt(id_salt)
                    .selected_text(current)
                    .show_ui(ui, |ui| {
                        for (index, option) in options.iter().enumerate() {
                            ui.selectable_value(selected, index, option.label);
                        }
                    });
            }
            *selected != before
        });
    }

    fn flag(&mut self, field: &Field, value: &mut bool) {
        self.row(field, |ui| ui.checkbox(value, "").changed());
    }

    fn polygons(&mut self, field: &Field, polygons: &mut Polygons, number: &Number) {
        let one_small_polygon = polygons.dim == 2
            && polygons.polygons.len() == 1
            && polygons.polygons[0].len() <= MAX_VERTEX_HANDLES;
        if one_small_polygon {
            self.vertex_rows(field, polygons, number);
        } else {
            self.polygon_text(field, polygons);
        }
    }

    fn optional(&mut self, field: &Field, present: &mut bool) -> bool {
        let changed = self.ui.checkbox(present, field.label).changed();
        self.changed |= changed;
        self.label_shown = *present;
        *present
    }

    fn lines(&mut self, field: &Field, value: &mut dyn Lines) {
        let hint = format!("one per line: {}", value.syntax());
        let current = value.lines().join("\n");
        let reads = self.text_box(field, &hint, current, |text| {
            // A value pasted from a link has its lines joined by `|`.
            let lines: Vec<&str> = text.split(['\n', '|']).collect();
            value.set_lines(&lines)?;
            Ok(value.lines().join("\n"))
        });
        // Order matters in every such list (a product of matrices, a chain of rotations): one click
        // swaps two neighbours, so the class sees what the order changes.
        let mut lines = value.lines();
        if lines.len() < 2 {
            return;
        }
        let mut swap = None;
        self.ui.horizontal_wrapped(|ui| {
            // Swapping acts on the list last read, so it waits while typed text does not read.
            if !reads {
                ui.disable();
            }
            ui.label("swap");
            for k in 1..lines.len() {
                if ui
                    .small_button(format!("{k}-{}", k + 1))
                    .on_hover_text(format!("swap lines {k} and {}", k + 1))
                    .clicked()
                {
                    swap = Some(k);
                }
            }
        });
        if let Some(k) = swap {
            lines.swap(k - 1, k);
            let lines: Vec<&str> = lines.iter().map(String::as_str).collect();
            // Lines the list wrote itself always read back.
            if value.set_lines(&lines).is_ok() {
                self.changed = true;
            }
        }
    }
}

impl EguiEditor<'_> {
    /// One row per vertex (named as the canvas names them), and buttons to add or remove one.
    fn vertex_rows(&mut self, field: &Field, polygons: &mut Polygons, number: &Number) {
        let label_shown = std::mem::take(&mut self.label_shown);
        let ui = &mut *self.ui;
        if !label_shown {
            ui.label(field.label);
        }
        let prefix_name = match field.handle {
            Some(Place::Vertices { prefix }) => prefix,
            _ => "",
        };
        let mut changed = false;
        let vertices = &mut polygons.polygons[0];
        for (index, vertex) in vertices.iter_mut().enumerate() {
            ui.horizontal(|ui| {
                ui.label(RichText::new(vertex_name(prefix_name, index)).monospace());
                changed |= real_ui(ui, &mut vertex[0], number, "x");
                changed |= real_ui(ui, &mut vertex[1], number, "y");
            });
        }
        ui.horizontal(|ui| {
            if ui.button("Add vertex").clicked() {
                let last = vertices.last().copied().unwrap_or([0.0; 3]);
                vertices.push([last[0] + 1.0, last[1] + 1.0, 0.0]);
                changed = true;
            }
            if vertices.len() > 3 && ui.button("Remove last vertex").clicked() {
                vertices.pop();
                changed = true;
            }
        });
        self.changed |= changed;
    }

    /// Polygons as text, one per line.
    fn polygon_text(&mut self, field: &Field, polygons: &mut Polygons) {
        let coordinates = if polygons.dim == 3 { "x,y,z" } else { "x,y" };
        let hint = format!("one polygon per line: {coordinates}; {coordinates}; ...");
        let current = polygons_text(polygons, "\n");
        self.text_box(field, &hint, current, |text| {
            let parsed = parse_polygons(text, polygons.dim)?;
            if parsed.polygons.is_empty() {
                return Err("no polygon".to_owned());
            }
            *polygons = parsed;
            Ok(polygons_text(polygons, "\n"))
        });
    }

    /// A text box for a field whose value is written as `current`, with `hint` above it. A changed
    /// text goes to `apply`, which stores it and returns the value written anew, or says why it
    /// cannot be read. The typed text is kept while it does not read, with the reason shown, so
    /// typing never loses work; returns whether the text shown reads (no reason shown).
    fn text_box(
        &mut self,
        field: &Field,
        hint: &str,
        current: String,
        apply: impl FnOnce(&str) -> Result<String, String>,
    ) -> bool {
        let label_shown = std::mem::take(&mut self.label_shown);
        let ui = &mut *self.ui;
        if !label_shown {
            ui.label(field.label);
        }
        // Full size, so that the syntax reads on a projector too.
        ui.label(RichText::new(hint).weak());
        let id = ui.id().with((self.id_salt, field.key));
        let (mut text, mut error) = ui
            .data_mut(|d| d.get_temp::<(String, String, Option<String>)>(id))
            .filter(|(shown_for, _, _)| *shown_for == current)
            .map_or_else(|| (current.clone(), None), |(_, text, error)| (text, error));
        let response = ui.add(
            egui::TextEdit::multiline(&mut text)
                .code_editor()
                .desired_rows(4)
                .desired_width(f32::INFINITY),
        );
        let mut shown_for = current;
        if response.changed() {
            match apply(&text) {
                Ok(written) => {
                    self.changed |= written != shown_for;
                    shown_for = written;
                    error = None;
                }
                Err(message) => error = Some(message),
            }
        }
        if let Some(message) = &error {
            ui.colored_label(ui.visuals().warn_fg_color, message);
        }
        let reads = error.is_none();
        // Remember the text against the value it was typed for.
        ui.data_mut(|d| d.insert_temp(id, (shown_for, text, error)));
        reads
    }
}

/// A row of preset buttons; returns the preset clicked.
pub fn presets_ui(
    ui: &mut Ui,
    presets: &[(&'static str, Box<dyn AnyInput>)],
) -> Option<Box<dyn AnyInput>> {
    if presets.is_empty() {
        return None;
    }
    let mut chosen = None;
    ui.horizontal_wrapped(|ui| {
        ui.label("presets");
        for (name, preset) in presets {
            if ui.button(*name).clicked() {
                chosen = Some(preset.clone());
            }
        }
    });
    chosen
}
