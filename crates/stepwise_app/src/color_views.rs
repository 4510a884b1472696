//! Input editors for the colour algorithms (script chapter 2): colours as sliders with presets,
//! tristimulus values, and monitor primaries dragged on the chromaticity chart.

use egui::Ui;
use stepwise_algorithms::color::calibration::{CalibrationInput, Primaries};
use stepwise_algorithms::color::chart_colors::{ChartColorsInput, GamutHandling};
use stepwise_algorithms::color::cie_chart::{ChartInput, ChartWhite};
use stepwise_algorithms::color::hexcone_colors::HexconeColorsInput;
use stepwise_algorithms::color::hsv_to_rgb::HsvInput;
use stepwise_algorithms::color::spectrum::{Source, SpectrumInput, Vision};
use stepwise_algorithms::color::xyz_space::XyzSpaceInput;
use stepwise_algorithms::color::{CHART_SCALE, Formula, RgbInput, XyzInput};
use stepwise_core::DVec2;

use crate::link::{Link, reals_param, reals_value};
use crate::views::{EditableInput, Handle, presets_ui};

fn triple(link: &Link, key: &str) -> Result<[f64; 3], String> {
    let v = reals_param(link, key, 3)?;
    Ok([v[0], v[1], v[2]])
}

fn pair(link: &Link, key: &str) -> Result<[f64; 2], String> {
    let v = reals_param(link, key, 2)?;
    Ok([v[0], v[1]])
}

/// A slider from 0 to 1 with its name.
fn unit_ui(ui: &mut Ui, label: &str, value: &mut f64) -> bool {
    ui.label(label);
    let changed = ui
        .add(egui::Slider::new(value, 0.0..=1.0).max_decimals(3))
        .changed();
    ui.end_row();
    changed
}

impl EditableInput for RgbInput {
    fn to_params(&self) -> Vec<(String, String)> {
        vec![("rgb".to_owned(), reals_value(&self.rgb))]
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        Ok(Self {
            rgb: triple(link, "rgb")?,
        })
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        let mut changed = false;
        changed |= presets_ui(ui, &mut self.rgb, stepwise_algorithms::color::presets::ALL);
        egui::Grid::new("rgb_input").show(ui, |ui| {
            for (value, name) in self.rgb.iter_mut().zip(["red r", "green g", "blue b"]) {
                changed |= unit_ui(ui, name, value);
            }
        });
        changed
    }
}

impl EditableInput for HsvInput {
    fn to_params(&self) -> Vec<(String, String)> {
        vec![("hsv".to_owned(), reals_value(&self.hsv))]
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        Ok(Self {
            hsv: triple(link, "hsv")?,
        })
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        let mut changed = false;
        egui::Grid::new("hsv_input").show(ui, |ui| {
            ui.label("hue h (degrees, -1 undefined)");
            changed |= ui
                .add(egui::Slider::new(&mut self.hsv[0], -1.0..=360.0).max_decimals(2))
                .changed();
            ui.end_row();
            let [_, s, v] = &mut self.hsv;
            changed |= unit_ui(ui, "saturation s", s);
            changed |= unit_ui(ui, "value v", v);
        });
        // The script's rule: no hue without saturation and none missing with it.
        if self.hsv[1] == 0.0 && self.hsv[0] >= 0.0 {
            ui.label("s = 0 needs h = -1 (undefined)");
        }
        changed
    }
}

impl EditableInput for XyzInput {
    fn to_params(&self) -> Vec<(String, String)> {
        vec![
            ("xyz".to_owned(), reals_value(&self.xyz)),
            ("white".to_owned(), reals_value(&self.white)),
            ("formula".to_owned(), self.formula.name().to_owned()),
        ]
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        let formula = match link.param("formula").unwrap_or("cie1976") {
            "lecture" => Formula::Lecture,
            "cie1976" => Formula::Cie1976,
            other => return Err(format!("unknown formula `{other}` (lecture or cie1976)")),
        };
        Ok(Self {
            xyz: triple(link, "xyz")?,
            white: triple(link, "white")?,
            formula,
        })
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        let mut changed = false;
        egui::Grid::new("xyz_input").show(ui, |ui| {
            for (label, values) in [
                ("colour X Y Z", &mut self.xyz),
                ("white Xw Yw Zw", &mut self.white),
            ] {
                ui.label(label);
                ui.horizontal(|ui| {
                    for value in values.iter_mut() {
                        changed |= ui
                            .add(
                                egui::DragValue::new(value)
                                    .speed(0.5)
                                    .range(0.0..=1000.0)
                                    .max_decimals(3),
                            )
                            .changed();
                    }
                });
                ui.end_row();
            }
            ui.label("formula");
            ui.horizontal(|ui| {
                for (formula, text) in [
                    (Formula::Lecture, "lecture: 25 (100 Y/Yw)^(1/3) - 16"),
                    (Formula::Cie1976, "CIE 1976 (linear toe)"),
                ] {
                    changed |= ui
                        .selectable_value(&mut self.formula, formula, text)
                        .changed();
                }
            });
            ui.end_row();
        });
        changed
    }
}

/// A chromaticity in the chart's world coordinates.
fn chart_at(xy: [f64; 2]) -> DVec2 {
    DVec2::new(xy[0], xy[1]) * CHART_SCALE
}

/// A world point on the chart as a chromaticity, kept inside the chart's square.
fn chart_xy(world: DVec2) -> [f64; 2] {
    let xy = world / CHART_SCALE;
    let snap = |v: f64| ((v * 1000.0).round() / 1000.0).clamp(0.001, 0.9);
    [snap(xy.x), snap(xy.y)]
}

impl EditableInput for CalibrationInput {
    fn to_params(&self) -> Vec<(String, String)> {
        vec![
            ("r".to_owned(), reals_value(&self.primaries.r)),
            ("g".to_owned(), reals_value(&self.primaries.g)),
            ("b".to_owned(), reals_value(&self.primaries.b)),
            ("w".to_owned(), reals_value(&self.white)),
        ]
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        Ok(Self {
            primaries: Primaries {
                r: pair(link, "r")?,
                g: pair(link, "g")?,
                b: pair(link, "b")?,
            },
            white: pair(link, "w")?,
        })
    }

    fn handles(&self) -> Vec<Handle> {
        vec![
            Handle {
                name: "R",
                at: chart_at(self.primaries.r),
            },
            Handle {
                name: "G",
                at: chart_at(self.primaries.g),
            },
            Handle {
                name: "B",
                at: chart_at(self.primaries.b),
            },
            Handle {
                name: "white",
                at: chart_at(self.white),
            },
        ]
    }

    fn drag(&mut self, index: usize, world: DVec2) {
        let xy = chart_xy(world);
        match index {
            0 => self.primaries.r = xy,
            1 => self.primaries.g = xy,
            2 => self.primaries.b = xy,
            3 => self.white = xy,
            _ => {}
        }
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        use stepwise_algorithms::color::calibration::presets;
        let mut changed = false;
        changed |= presets_ui(
            ui,
            self,
            [
                ("sRGB, D65", presets::srgb()),
                ("NTSC, C", presets::ntsc()),
                ("short persistence", presets::short_persistence()),
                ("long persistence", presets::long_persistence()),
            ],
        );
        egui::Grid::new("calibration_input").show(ui, |ui| {
            for (label, xy) in [
                ("red (x, y)", &mut self.primaries.r),
                ("green (x, y)", &mut self.primaries.g),
                ("blue (x, y)", &mut self.primaries.b),
                ("white (x, y)", &mut self.white),
            ] {
                ui.label(label);
                ui.horizontal(|ui| {
                    for value in xy.iter_mut() {
                        changed |= ui
                            .add(
                                egui::DragValue::new(value)
                                    .speed(0.002)
                                    .range(0.0..=1.0)
                                    .max_decimals(4),
                            )
                            .changed();
                    }
                });
                ui.end_row();
            }
        });
        changed
    }
}

/// An enum's name as its serde form spells it (`"fewest_splits"`, `"D65"`).
fn enum_text<T: serde::Serialize>(value: &T) -> String {
    serde_json::to_value(value)
        .ok()
        .and_then(|v| v.as_str().map(str::to_owned))
        .unwrap_or_default()
}

/// An optional enum parameter read through its serde form.
fn enum_param<T: serde::de::DeserializeOwned>(link: &Link, key: &str) -> Result<Option<T>, String> {
    link.param(key)
        .map(|text| {
            serde_json::from_value(serde_json::Value::String(text.to_owned()))
                .map_err(|_| format!("`{key}={text}` is not one of the choices"))
        })
        .transpose()
}

/// A chromaticity point parameter, if present.
fn point_param(link: &Link, key: &str) -> Result<Option<[f64; 2]>, String> {
    if link.param(key).is_some() {
        pair(link, key).map(Some)
    } else {
        Ok(None)
    }
}

impl EditableInput for ChartInput {
    fn to_params(&self) -> Vec<(String, String)> {
        let mut params = Vec::new();
        if let Some(point) = &self.point {
            params.push(("point".to_owned(), reals_value(point)));
        }
        if let Some(white) = &self.white {
            params.push(("white".to_owned(), enum_text(white)));
        }
        params
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        Ok(Self {
            point: point_param(link, "point")?,
            white: enum_param(link, "white")?,
        })
    }

    fn handles(&self) -> Vec<Handle> {
        self.point
            .map(|point| {
                vec![Handle {
                    name: "colour",
                    at: chart_at(point),
                }]
            })
            .unwrap_or_default()
    }

    fn drag(&mut self, index: usize, world: DVec2) {
        if index == 0 {
            self.point = Some(chart_xy(world));
        }
    }

    fn click(&mut self, world: DVec2) -> bool {
        let [x, y] = chart_xy(world);
        // Only clicks on the chart's triangle of possible chromaticities pick a colour.
        if x + y < 1.0 {
            self.point = Some([x, y]);
            true
        } else {
            false
        }
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        let mut changed = false;
        ui.label("Click the chart (or drag the colour) to find its dominant wavelength.");
        changed |= presets_ui(
            ui,
            self,
            stepwise_algorithms::color::cie_chart::presets::all(),
        );
        ui.horizontal(|ui| {
            ui.label("white point");
            let mut white = self.white();
            for candidate in [ChartWhite::D65, ChartWhite::A, ChartWhite::B, ChartWhite::C] {
                if ui
                    .selectable_value(&mut white, candidate, candidate.name())
                    .changed()
                {
                    self.white = Some(white);
                    changed = true;
                }
            }
        });
        let mut clear = false;
        if let Some(point) = self.point.as_mut() {
            ui.horizontal(|ui| {
                ui.label("colour (x, y)");
                for value in point.iter_mut() {
                    changed |= ui
                        .add(
                            egui::DragValue::new(value)
                                .speed(0.002)
                                .range(0.0..=1.0)
                                .max_decimals(4),
                        )
                        .changed();
                }
                if ui.button("no colour").clicked() {
                    clear = true;
                }
            });
        }
        if clear {
            self.point = None;
            changed = true;
        }
        changed
    }
}

impl EditableInput for XyzSpaceInput {
    fn to_params(&self) -> Vec<(String, String)> {
        self.point
            .iter()
            .map(|p| ("point".to_owned(), reals_value(p)))
            .collect()
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        Ok(Self {
            point: point_param(link, "point")?,
        })
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        let mut changed = false;
        ui.horizontal(|ui| {
            let mut shown = self.point.is_some();
            if ui.checkbox(&mut shown, "a chromaticity (x, y)").changed() {
                self.point = shown.then_some([0.3, 0.5]);
                changed = true;
            }
            if let Some(point) = self.point.as_mut() {
                for value in point.iter_mut() {
                    changed |= ui
                        .add(
                            egui::DragValue::new(value)
                                .speed(0.002)
                                .range(0.0..=1.0)
                                .max_decimals(4),
                        )
                        .changed();
                }
            }
        });
        changed
    }
}

impl EditableInput for ChartColorsInput {
    fn to_params(&self) -> Vec<(String, String)> {
        vec![
            ("n".to_owned(), self.resolution.to_string()),
            ("primaries".to_owned(), enum_text(&self.primaries)),
            ("gamut".to_owned(), enum_text(&self.gamut)),
        ]
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        let mut input = Self::default();
        if let Some(n) = link.param("n") {
            input.resolution = n
                .parse()
                .map_err(|_| "`n` is not a whole number".to_owned())?;
        }
        if let Some(primaries) = enum_param(link, "primaries")? {
            input.primaries = primaries;
        }
        if let Some(gamut) = enum_param(link, "gamut")? {
            input.gamut = gamut;
        }
        Ok(input)
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        let mut changed = false;
        changed |= presets_ui(
            ui,
            self,
            stepwise_algorithms::color::chart_colors::input_presets(),
        );
        egui::Grid::new("chart_colors_input").show(ui, |ui| {
            ui.label("cells per 0.1");
            changed |= ui
                .add(egui::Slider::new(&mut self.resolution, 1..=50))
                .changed();
            ui.end_row();
            ui.label("out of gamut");
            ui.horizontal(|ui| {
                changed |= ui
                    .selectable_value(&mut self.gamut, GamutHandling::Clip, "clip")
                    .changed();
                changed |= ui
                    .selectable_value(&mut self.gamut, GamutHandling::Desaturate, "desaturate")
                    .changed();
            });
            ui.end_row();
        });
        changed
    }
}

impl EditableInput for HexconeColorsInput {
    fn to_params(&self) -> Vec<(String, String)> {
        vec![
            ("n".to_owned(), self.resolution.to_string()),
            ("v".to_owned(), reals_value(&[self.value])),
        ]
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        let mut input = Self::default();
        if let Some(n) = link.param("n") {
            input.resolution = n
                .parse()
                .map_err(|_| "`n` is not a whole number".to_owned())?;
        }
        if link.param("v").is_some() {
            input.value = reals_param(link, "v", 1)?[0];
        }
        Ok(input)
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        let mut changed = false;
        changed |= presets_ui(
            ui,
            self,
            stepwise_algorithms::color::hexcone_colors::input_presets(),
        );
        egui::Grid::new("hexcone_colors_input").show(ui, |ui| {
            ui.label("cells across");
            changed |= ui
                .add(egui::Slider::new(&mut self.resolution, 2..=60))
                .changed();
            ui.end_row();
            ui.label("value V");
            changed |= ui
                .add(egui::Slider::new(&mut self.value, 0.01..=1.0))
                .changed();
            ui.end_row();
        });
        changed
    }
}

impl EditableInput for SpectrumInput {
    fn to_params(&self) -> Vec<(String, String)> {
        let mut params = vec![("source".to_owned(), enum_text(&self.source))];
        if let Some(t) = self.temperature {
            params.push(("t".to_owned(), reals_value(&[t])));
        }
        params.push(("vision".to_owned(), enum_text(&self.vision)));
        params
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        let mut input = <stepwise_algorithms::color::spectrum::Spectrum as stepwise_core::AlgorithmSpec>::example_input();
        if let Some(source) = enum_param(link, "source")? {
            input.source = source;
        }
        // The link carries the temperature exactly when the input has one.
        input.temperature = if link.param("t").is_some() {
            Some(reals_param(link, "t", 1)?[0])
        } else {
            None
        };
        if let Some(vision) = enum_param(link, "vision")? {
            input.vision = vision;
        }
        Ok(input)
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        let mut changed = false;
        changed |= presets_ui(
            ui,
            self,
            stepwise_algorithms::color::spectrum::input_presets(),
        );
        if self.source == Source::Blackbody {
            ui.horizontal(|ui| {
                ui.label("temperature T (K)");
                let t = self.temperature.get_or_insert(6500.0);
                changed |= ui
                    .add(egui::Slider::new(t, 1000.0..=25000.0).logarithmic(true))
                    .changed();
            });
        }
        ui.horizontal(|ui| {
            ui.label("vision");
            changed |= ui
                .selectable_value(&mut self.vision, Vision::Photopic, "photopic V(λ)")
                .changed();
            changed |= ui
                .selectable_value(&mut self.vision, Vision::Scotopic, "scotopic V'(λ)")
                .changed();
        });
        changed
    }
}
