//! The one input editor: an [`Editor`] that draws every field kind as egui widgets.
//!
//! Algorithms describe their inputs ([`stepwise_core::Edit`]); this file turns each field kind into
//! widgets once (numbers as drag fields or sliders, choices as buttons or a list, polygons as
//! vertex rows or text), so a new algorithm needs no editor code.

use egui::{Color32, RichText, Ui};
use stepwise_core::AnyInput;
use stepwise_core::edit::{
    ChoiceOption, Editor, Field, MAX_VERTEX_HANDLES, Number, Place, Polygons, parse_polygons,
    polygons_text, vertex_name,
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

    /// Polygons as text, one per line. The text is kept while it does not parse, with the reason
    /// shown, so typing never loses work.
    fn polygon_text(&mut self, field: &Field, polygons: &mut Polygons) {
        let label_shown = std::mem::take(&mut self.label_shown);
        let ui = &mut *self.ui;
        let coordinates = if polygons.dim == 3 { "x,y,z" } else { "x,y" };
        if !label_shown {
            ui.label(field.label);
        }
        ui.label(
            RichText::new(format!(
                "one polygon per line: {coordinates}; {coordinates}; ..."
            ))
            .small(),
        );
        let id = ui.id().with((self.id_salt, field.key));
        let current = polygons_text(polygons, "\n");
        let mut text = ui.data_mut(|d| {
            d.get_temp::<(String, String)>(id)
                .filter(|(shown_for, _)| *shown_for == current)
                .map_or_else(|| current.clone(), |(_, text)| text)
        });
        let response = ui.add(
            egui::TextEdit::multiline(&mut text)
                .code_editor()
                .desired_rows(4)
                .desired_width(f32::INFINITY),
        );
        let mut changed = false;
        match parse_polygons(&text, polygons.dim) {
            Ok(parsed) if response.changed() && !parsed.polygons.is_empty() => {
                *polygons = parsed;
                changed = true;
            }
            Ok(_) => {}
            Err(message) => {
                ui.colored_label(ui.visuals().warn_fg_color, message);
            }
        }
        // Remember the text against the polygons it was typed for.
        let shown_for = if changed {
            polygons_text(polygons, "\n")
        } else {
            current
        };
        ui.data_mut(|d| d.insert_temp(id, (shown_for, text)));
        self.changed |= changed;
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
