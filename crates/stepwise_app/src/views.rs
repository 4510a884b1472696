//! One view per algorithm: its input editor, its drag handles and its share-link keys.
//!
//! Every view is registered in [`registry`], in the order of the lecture script, so that tests can
//! loop over all of them. A view's run is a type-erased [`Run`]; everything beyond the input (the
//! canvas, the listing, the variables, the player) is shared by all views.

use egui::Ui;
use stepwise_algorithms::clip::{
    cohen_sutherland::CohenSutherland, cohen_sutherland_3d::CohenSutherland3d,
    cyrus_beck::CyrusBeck, homogeneous::Homogeneous, liang_barsky::LiangBarsky,
    liang_barsky_3d::LiangBarsky3d, liang_barsky_polygon::LiangBarskyPolygon,
    sutherland_hodgman::SutherlandHodgman,
};
use stepwise_algorithms::color::{
    calibration::Calibration, chart_colors::ChartColors, cie_chart::CieChart,
    hexcone_colors::HexconeColors, hsv_to_rgb::HsvToRgb, rgb_to_cmy::RgbToCmy,
    rgb_to_hsv::RgbToHsv, rgb_to_yiq::RgbToYiq, spectrum::Spectrum, xyz_space::XyzSpace,
    xyz_to_lab::XyzToLab, xyz_to_luv::XyzToLuv,
};
use stepwise_algorithms::hidden::{
    appel::Appel, backface::Backface, bsp::Bsp, depth_sort::DepthSort, warnock::Warnock,
    weiler_atherton::WeilerAtherton, zbuffer::ZBuffer,
};
use stepwise_algorithms::polygon::{
    PolygonInput, convexity::Convexity, left_edge_scan::LeftEdgeScan, parity_fill::ParityFill,
    presets, scanline::PolygonScanline,
};
use stepwise_algorithms::raster::{
    COORDINATE_BOUND, LineInput,
    bresenham::Bresenham,
    dda::Dda,
    midpoint_circle::{CircleInput, CircleVariant, MidpointCircle},
    midpoint_ellipse::{EllipseInput, MidpointEllipse},
};
use stepwise_core::{AlgorithmSpec, DVec2, Meta, Registered, Run, TypedRun};

use crate::link::{Link, int_param, point_param, point_value};

/// A point of the input that can be dragged on the canvas.
#[derive(Debug, Clone, PartialEq)]
pub struct Handle {
    /// What it sets, shown beside it (`from`, `radius`, ...).
    pub name: &'static str,
    /// Where it is, in world coordinates.
    pub at: DVec2,
}

/// An input the app can edit: share-link keys, drag handles and numeric fields.
pub trait EditableInput: Sized + Clone + PartialEq {
    /// The share-link parameters of this input.
    fn to_params(&self) -> Vec<(String, String)>;
    /// Reads an input from a share link's parameters.
    fn from_link(link: &Link) -> Result<Self, String>;
    /// The draggable points; none by default (inputs edited through their fields only).
    fn handles(&self) -> Vec<Handle> {
        Vec::new()
    }
    /// Moves handle `index` to `world` (snapped); inputs without handles ignore it.
    fn drag(&mut self, _index: usize, _world: DVec2) {}
    /// A click on the canvas background at `world` (the chart's colour to analyse); returns whether
    /// the input changed. Most inputs ignore clicks.
    fn click(&mut self, _world: DVec2) -> bool {
        false
    }
    /// Numeric fields (and presets) for the input of the algorithm `algorithm_id`; returns whether
    /// anything changed.
    fn fields_ui(&mut self, ui: &mut Ui, algorithm_id: &str) -> bool;
}

/// What the app needs from an algorithm's view.
pub trait View {
    /// The algorithm's identity.
    fn meta(&self) -> Meta;
    /// The run for the current input, unless the input is invalid.
    fn run(&self) -> Option<&dyn Run>;
    /// The run, mutable (to seek).
    fn run_mut(&mut self) -> Option<&mut dyn Run>;
    /// Why the current input was refused.
    fn error(&self) -> Option<&str>;
    /// The share-link parameters of the current input.
    fn link_params(&self) -> Vec<(String, String)>;
    /// Takes the input from a share link; on error the view keeps its input.
    fn apply_link(&mut self, link: &Link) -> Result<(), String>;
    /// The draggable points of the input.
    fn handles(&self) -> Vec<Handle>;
    /// Drags handle `index` to `world`; returns whether the input changed (and the run restarted).
    fn drag_handle(&mut self, index: usize, world: DVec2) -> bool;
    /// A click on the canvas background; returns whether the input changed (and the run restarted).
    fn click(&mut self, world: DVec2) -> bool;
    /// The input editor; returns whether the input changed.
    fn input_ui(&mut self, ui: &mut Ui) -> bool;
    /// Goes back to the example input.
    fn reset_input(&mut self);
}

/// The view of one typed algorithm.
pub struct AlgorithmView<T: AlgorithmSpec> {
    input: T::Input,
    run: Result<TypedRun<T>, String>,
}

impl<T: AlgorithmSpec> AlgorithmView<T>
where
    T::Input: EditableInput,
{
    /// The view with the algorithm's example input, at step 0.
    pub fn boxed() -> Box<dyn View> {
        let input = T::example_input();
        Box::new(Self {
            run: Registered::<T>::run(input.clone()).map_err(|e| e.to_string()),
            input,
        })
    }

    /// Replaces the input and reruns, keeping the current step where the new run is long enough.
    fn set_input(&mut self, input: T::Input) -> bool {
        if input == self.input && self.run.is_ok() {
            return false;
        }
        let step = self.run.as_ref().map_or(0, Run::step_index);
        self.input = input;
        self.run = Registered::<T>::run(self.input.clone()).map_err(|e| e.to_string());
        if let Ok(run) = &mut self.run {
            run.seek(step);
        }
        true
    }
}

impl<T: AlgorithmSpec> View for AlgorithmView<T>
where
    T::Input: EditableInput,
{
    fn meta(&self) -> Meta {
        T::META
    }

    fn run(&self) -> Option<&dyn Run> {
        self.run.as_ref().ok().map(|run| run as &dyn Run)
    }

    fn run_mut(&mut self) -> Option<&mut dyn Run> {
        self.run.as_mut().ok().map(|run| run as &mut dyn Run)
    }

    fn error(&self) -> Option<&str> {
        self.run.as_ref().err().map(String::as_str)
    }

    fn link_params(&self) -> Vec<(String, String)> {
        self.input.to_params()
    }

    fn apply_link(&mut self, link: &Link) -> Result<(), String> {
        if link.params.is_empty() {
            // A bare `#id` opens the algorithm with the input it has.
            return self.run.as_ref().map(|_| ()).map_err(Clone::clone);
        }
        let input = T::Input::from_link(link)?;
        // Validate before replacing, so a bad link leaves the view as it was.
        let run = Registered::<T>::run(input.clone()).map_err(|e| e.to_string())?;
        self.input = input;
        self.run = Ok(run);
        Ok(())
    }

    fn handles(&self) -> Vec<Handle> {
        self.input.handles()
    }

    fn drag_handle(&mut self, index: usize, world: DVec2) -> bool {
        let mut input = self.input.clone();
        input.drag(index, world);
        self.set_input(input)
    }

    fn click(&mut self, world: DVec2) -> bool {
        let mut input = self.input.clone();
        input.click(world) && self.set_input(input)
    }

    fn input_ui(&mut self, ui: &mut Ui) -> bool {
        let mut input = self.input.clone();
        if input.fields_ui(ui, T::META.id) {
            self.set_input(input)
        } else {
            false
        }
    }

    fn reset_input(&mut self) {
        self.set_input(T::example_input());
    }
}

/// A row of preset buttons; a click replaces `target` with the preset. Returns whether one was
/// clicked.
pub(crate) fn presets_ui<T>(
    ui: &mut Ui,
    target: &mut T,
    presets: impl IntoIterator<Item = (&'static str, T)>,
) -> bool {
    let mut changed = false;
    ui.horizontal_wrapped(|ui| {
        ui.label("presets");
        for (name, preset) in presets {
            if ui.button(name).clicked() {
                *target = preset;
                changed = true;
            }
        }
    });
    changed
}

/// Every view, in the order of the script.
pub fn registry() -> Vec<Box<dyn View>> {
    vec![
        AlgorithmView::<Spectrum>::boxed(),
        AlgorithmView::<CieChart>::boxed(),
        AlgorithmView::<XyzSpace>::boxed(),
        AlgorithmView::<Calibration>::boxed(),
        AlgorithmView::<ChartColors>::boxed(),
        AlgorithmView::<RgbToCmy>::boxed(),
        AlgorithmView::<RgbToHsv>::boxed(),
        AlgorithmView::<HsvToRgb>::boxed(),
        AlgorithmView::<HexconeColors>::boxed(),
        AlgorithmView::<RgbToYiq>::boxed(),
        AlgorithmView::<XyzToLab>::boxed(),
        AlgorithmView::<XyzToLuv>::boxed(),
        AlgorithmView::<CohenSutherland>::boxed(),
        AlgorithmView::<CyrusBeck>::boxed(),
        AlgorithmView::<LiangBarsky>::boxed(),
        AlgorithmView::<Convexity>::boxed(),
        AlgorithmView::<SutherlandHodgman>::boxed(),
        AlgorithmView::<LiangBarskyPolygon>::boxed(),
        AlgorithmView::<CohenSutherland3d>::boxed(),
        AlgorithmView::<LiangBarsky3d>::boxed(),
        AlgorithmView::<Homogeneous>::boxed(),
        AlgorithmView::<Dda>::boxed(),
        AlgorithmView::<Bresenham>::boxed(),
        AlgorithmView::<MidpointCircle>::boxed(),
        AlgorithmView::<MidpointEllipse>::boxed(),
        AlgorithmView::<ParityFill>::boxed(),
        AlgorithmView::<LeftEdgeScan>::boxed(),
        AlgorithmView::<PolygonScanline>::boxed(),
        AlgorithmView::<Backface>::boxed(),
        AlgorithmView::<Appel>::boxed(),
        AlgorithmView::<ZBuffer>::boxed(),
        AlgorithmView::<DepthSort>::boxed(),
        AlgorithmView::<Bsp>::boxed(),
        AlgorithmView::<Warnock>::boxed(),
        AlgorithmView::<WeilerAtherton>::boxed(),
    ]
}

/// A whole-pixel coordinate within the accepted range.
fn snap(value: f64) -> i64 {
    let bound = COORDINATE_BOUND as f64;
    value.round().clamp(-bound, bound) as i64
}

fn snap_point(world: DVec2) -> [i64; 2] {
    [snap(world.x), snap(world.y)]
}

fn at(point: [i64; 2]) -> DVec2 {
    DVec2::new(point[0] as f64, point[1] as f64)
}

/// A labelled pair of integer fields; returns whether either changed.
fn point_ui(ui: &mut Ui, label: &str, point: &mut [i64; 2]) -> bool {
    ui.label(label);
    let x = ui.add(
        egui::DragValue::new(&mut point[0])
            .range(-COORDINATE_BOUND..=COORDINATE_BOUND)
            .prefix("x "),
    );
    let y = ui.add(
        egui::DragValue::new(&mut point[1])
            .range(-COORDINATE_BOUND..=COORDINATE_BOUND)
            .prefix("y "),
    );
    ui.end_row();
    x.changed() || y.changed()
}

/// A labelled non-negative integer field.
fn length_ui(ui: &mut Ui, label: &str, value: &mut i64) -> bool {
    ui.label(label);
    let changed = ui
        .add(egui::DragValue::new(value).range(0..=COORDINATE_BOUND))
        .changed();
    ui.end_row();
    changed
}

impl EditableInput for LineInput {
    fn to_params(&self) -> Vec<(String, String)> {
        vec![
            ("from".to_owned(), point_value(self.from)),
            ("to".to_owned(), point_value(self.to)),
        ]
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        Ok(Self {
            from: point_param(link, "from")?,
            to: point_param(link, "to")?,
        })
    }

    fn handles(&self) -> Vec<Handle> {
        vec![
            Handle {
                name: "from",
                at: at(self.from),
            },
            Handle {
                name: "to",
                at: at(self.to),
            },
        ]
    }

    fn drag(&mut self, index: usize, world: DVec2) {
        match index {
            0 => self.from = snap_point(world),
            1 => self.to = snap_point(world),
            _ => {}
        }
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        egui::Grid::new("line_input")
            .show(ui, |ui| {
                point_ui(ui, "from", &mut self.from) | point_ui(ui, "to", &mut self.to)
            })
            .inner
    }
}

impl EditableInput for CircleInput {
    fn to_params(&self) -> Vec<(String, String)> {
        let variant = match self.variant {
            CircleVariant::Float => "float",
            CircleVariant::Integer => "integer",
            CircleVariant::SecondOrder => "second-order",
        };
        vec![
            ("center".to_owned(), point_value(self.center)),
            ("r".to_owned(), self.radius.to_string()),
            ("variant".to_owned(), variant.to_owned()),
        ]
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        let variant = match link.param("variant").unwrap_or("float") {
            "float" => CircleVariant::Float,
            "integer" => CircleVariant::Integer,
            "second-order" => CircleVariant::SecondOrder,
            other => return Err(format!("unknown circle variant `{other}`")),
        };
        Ok(Self {
            center: point_param(link, "center")?,
            radius: int_param(link, "r")?,
            variant,
        })
    }

    fn handles(&self) -> Vec<Handle> {
        vec![
            Handle {
                name: "center",
                at: at(self.center),
            },
            Handle {
                name: "radius",
                at: at(self.center) + DVec2::new(self.radius as f64, 0.0),
            },
        ]
    }

    fn drag(&mut self, index: usize, world: DVec2) {
        match index {
            0 => self.center = snap_point(world),
            1 => self.radius = snap(world.distance(at(self.center))).max(0),
            _ => {}
        }
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        egui::Grid::new("circle_input")
            .show(ui, |ui| {
                let mut changed = point_ui(ui, "center", &mut self.center);
                changed |= length_ui(ui, "radius R", &mut self.radius);
                ui.label("variant");
                egui::ComboBox::from_id_salt("circle_variant")
                    .selected_text(match self.variant {
                        CircleVariant::Float => "float (d = 5/4 - R)",
                        CircleVariant::Integer => "integer (h = 1 - R)",
                        CircleVariant::SecondOrder => "second-order",
                    })
                    .show_ui(ui, |ui| {
                        for (variant, text) in [
                            (CircleVariant::Float, "float (d = 5/4 - R)"),
                            (CircleVariant::Integer, "integer (h = 1 - R)"),
                            (CircleVariant::SecondOrder, "second-order"),
                        ] {
                            changed |= ui
                                .selectable_value(&mut self.variant, variant, text)
                                .changed();
                        }
                    });
                ui.end_row();
                changed
            })
            .inner
    }
}

impl EditableInput for EllipseInput {
    fn to_params(&self) -> Vec<(String, String)> {
        vec![
            ("center".to_owned(), point_value(self.center)),
            ("a".to_owned(), self.a.to_string()),
            ("b".to_owned(), self.b.to_string()),
        ]
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        Ok(Self {
            center: point_param(link, "center")?,
            a: int_param(link, "a")?,
            b: int_param(link, "b")?,
        })
    }

    fn handles(&self) -> Vec<Handle> {
        let center = at(self.center);
        vec![
            Handle {
                name: "center",
                at: center,
            },
            Handle {
                name: "a",
                at: center + DVec2::new(self.a as f64, 0.0),
            },
            Handle {
                name: "b",
                at: center + DVec2::new(0.0, self.b as f64),
            },
        ]
    }

    fn drag(&mut self, index: usize, world: DVec2) {
        let center = at(self.center);
        match index {
            0 => self.center = snap_point(world),
            1 => self.a = snap((world.x - center.x).abs()),
            2 => self.b = snap((world.y - center.y).abs()),
            _ => {}
        }
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        egui::Grid::new("ellipse_input")
            .show(ui, |ui| {
                point_ui(ui, "center", &mut self.center)
                    | length_ui(ui, "semi-axis a", &mut self.a)
                    | length_ui(ui, "semi-axis b", &mut self.b)
            })
            .inner
    }
}

/// A coordinate for links and fields: integers without a fraction.
fn number_text(value: f64) -> String {
    stepwise_core::VarValue::Real(value).to_string()
}

/// Vertex coordinates snap to quarter pixels: fractional vertices show the span rules at work.
fn snap_quarter(value: f64) -> f64 {
    let bound = stepwise_algorithms::polygon::POLYGON_BOUND;
    ((value * 4.0).round() / 4.0).clamp(-bound, bound)
}

impl EditableInput for PolygonInput {
    fn to_params(&self) -> Vec<(String, String)> {
        let polygons: Vec<String> = self
            .all()
            .iter()
            .map(|polygon| {
                polygon
                    .iter()
                    .map(|[x, y]| format!("{},{}", number_text(*x), number_text(*y)))
                    .collect::<Vec<_>>()
                    .join(";")
            })
            .collect();
        vec![("v".to_owned(), polygons.join("|"))]
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        let text = link
            .param("v")
            .ok_or("the link lacks `v` (the vertices x,y;x,y;...)")?;
        let mut polygons = Vec::new();
        for polygon in text.split('|') {
            let mut vertices = Vec::new();
            for vertex in polygon.split(';').filter(|v| !v.is_empty()) {
                let (x, y) = vertex
                    .split_once(',')
                    .ok_or_else(|| format!("vertex `{vertex}` is not x,y"))?;
                let parse = |s: &str| {
                    s.trim()
                        .parse::<f64>()
                        .ok()
                        .filter(|v| v.is_finite())
                        .ok_or_else(|| format!("vertex `{vertex}` is not two numbers"))
                };
                vertices.push([parse(x)?, parse(y)?]);
            }
            polygons.push(vertices);
        }
        Ok(if polygons.len() == 1 {
            Self::single(polygons.remove(0))
        } else {
            Self {
                vertices: None,
                polygons: Some(polygons),
            }
        })
    }

    fn handles(&self) -> Vec<Handle> {
        const NAMES: [&str; 26] = [
            "A", "B", "C", "D", "E", "F", "G", "H", "I", "J", "K", "L", "M", "N", "O", "P", "Q",
            "R", "S", "T", "U", "V", "W", "X", "Y", "Z",
        ];
        // Handles for the first polygon's first 26 vertices: enough to edit by hand.
        self.all()
            .first()
            .map(|polygon| {
                polygon
                    .iter()
                    .zip(NAMES)
                    .map(|([x, y], name)| Handle {
                        name,
                        at: DVec2::new(*x, *y),
                    })
                    .collect()
            })
            .unwrap_or_default()
    }

    fn drag(&mut self, index: usize, world: DVec2) {
        let target = self
            .vertices
            .as_mut()
            .or_else(|| self.polygons.as_mut().and_then(|p| p.first_mut()));
        if let Some(vertex) = target.and_then(|v| v.get_mut(index)) {
            *vertex = [snap_quarter(world.x), snap_quarter(world.y)];
        }
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        let mut changed = false;
        changed |= presets_ui(
            ui,
            self,
            [
                ("concave (Fig. 6.10)", presets::concave()),
                ("horizontal edges", presets::horizontal_edges()),
                ("sliver", presets::sliver()),
                ("star", presets::star()),
            ]
            .map(|(name, vertices)| (name, Self::single(vertices))),
        );
        let Some(vertices) = self.vertices.as_mut() else {
            ui.label(format!(
                "{} polygons; drag the first one's vertices",
                self.all().len()
            ));
            return changed;
        };
        if vertices.len() > 26 {
            ui.label(format!(
                "{} vertices; drag them on the canvas",
                vertices.len()
            ));
            return changed;
        }
        egui::Grid::new("polygon_input").show(ui, |ui| {
            for (i, vertex) in vertices.iter_mut().enumerate() {
                ui.label(stepwise_algorithms::polygon::vertex_label(i));
                let [x, y] = vertex;
                for (axis, value) in [("x ", x), ("y ", y)] {
                    let drag = egui::DragValue::new(value)
                        .speed(0.25)
                        .prefix(axis)
                        .max_decimals(3);
                    changed |= ui.add(drag).changed();
                }
                ui.end_row();
            }
        });
        ui.horizontal(|ui| {
            if ui.button("Add vertex").clicked() {
                let last = vertices.last().copied().unwrap_or([0.0, 0.0]);
                vertices.push([last[0] + 1.0, last[1] + 1.0]);
                changed = true;
            }
            if vertices.len() > 3 && ui.button("Remove last vertex").clicked() {
                vertices.pop();
                changed = true;
            }
        });
        changed
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_algorithm_has_a_view_in_script_order() {
        let views: Vec<&str> = registry().iter().map(|view| view.meta().id).collect();
        let algorithms: Vec<&str> = stepwise_algorithms::registry()
            .iter()
            .map(|a| a.meta().id)
            .collect();
        assert_eq!(views, algorithms);
    }

    #[test]
    fn link_params_round_trip_for_every_view() {
        for mut view in registry() {
            let link = Link {
                id: view.meta().id.to_owned(),
                params: view.link_params(),
                step: None,
            };
            let parsed = Link::parse(&link.to_hash())
                .expect("parses")
                .expect("a link");
            view.apply_link(&parsed).expect("applies");
            assert_eq!(view.link_params(), link.params);
        }
    }

    #[test]
    fn dragging_a_handle_moves_it_to_the_snapped_pointer() {
        for mut view in registry() {
            let handles = view.handles();
            // Views in space are edited through their fields.
            let Some(last) = handles.len().checked_sub(1) else {
                continue;
            };
            let target = handles[last].at + DVec2::new(2.4, 3.6);
            assert!(view.drag_handle(last, target), "{}", view.meta().id);
            let moved = &view.handles()[last];
            assert!(
                moved.at.distance(target) < 5.0,
                "{}: {:?}",
                view.meta().id,
                moved.at
            );
            assert!(view.run().is_some());
        }
    }
}
