//! Input editors for the hidden-surface algorithms (script chapter 7): the image size and the
//! polygons as text, one polygon per line.

use egui::Ui;
use stepwise_algorithms::hidden::appel::AppelInput;
use stepwise_algorithms::hidden::backface::BackfaceInput;
use stepwise_algorithms::hidden::bsp::{BspInput, RootChoice};
use stepwise_algorithms::hidden::polyhedra::Polyhedron;
use stepwise_algorithms::hidden::warnock::{SplitRule, WarnockInput};
use stepwise_algorithms::hidden::{MAX_BUFFER_SIDE, PolygonSpec, SceneInput};
use stepwise_core::DVec2;

use crate::link::{Link, parse_reals, reals_param, reals_value};
use crate::views::{EditableInput, Handle, presets_ui};

/// Polygons as text: one polygon per line (or separated by `|` in links), vertices `x,y,z`
/// separated by `;`.
pub fn polygons_text(polygons: &[PolygonSpec], separator: &str) -> String {
    polygons
        .iter()
        .map(|polygon| {
            polygon
                .vertices
                .iter()
                .map(|v| reals_value(v))
                .collect::<Vec<_>>()
                .join(";")
        })
        .collect::<Vec<_>>()
        .join(separator)
}

/// Reads polygons written by [`polygons_text`] (lines or `|` both separate polygons).
pub fn parse_polygons(text: &str) -> Result<Vec<PolygonSpec>, String> {
    text.split(['\n', '|'])
        .map(str::trim)
        .filter(|line| !line.is_empty())
        .enumerate()
        .map(|(index, line)| {
            let vertices = line
                .split(';')
                .map(str::trim)
                .filter(|v| !v.is_empty())
                .map(|vertex| {
                    parse_reals(vertex, 3)
                        .map(|v| [v[0], v[1], v[2]])
                        .ok_or_else(|| {
                            format!("polygon {index}: vertex `{vertex}` is not three numbers x,y,z")
                        })
                })
                .collect::<Result<Vec<_>, _>>()?;
            Ok(PolygonSpec { vertices })
        })
        .collect()
}

/// Link parameters shared by every scene input: `w`, `h`, `p` (polygons) and `viewer`.
pub fn scene_params(
    width: u32,
    height: u32,
    polygons: &[PolygonSpec],
    viewer: Option<&[f64; 3]>,
) -> Vec<(String, String)> {
    let mut params = vec![
        ("w".to_owned(), width.to_string()),
        ("h".to_owned(), height.to_string()),
        ("p".to_owned(), polygons_text(polygons, "|")),
    ];
    if let Some(viewer) = viewer {
        params.push(("viewer".to_owned(), reals_value(viewer)));
    }
    params
}

/// The scene fields of a link.
#[allow(
    clippy::type_complexity,
    reason = "the four fields every scene input shares, read once for all of them"
)]
pub fn scene_from_link(
    link: &Link,
) -> Result<(u32, u32, Vec<PolygonSpec>, Option<[f64; 3]>), String> {
    let size = |key: &str| {
        link.param(key)
            .ok_or_else(|| format!("the link lacks `{key}`"))?
            .parse::<u32>()
            .map_err(|_| format!("`{key}` is not a whole number"))
    };
    let polygons = parse_polygons(link.param("p").ok_or("the link lacks `p` (the polygons)")?)?;
    let viewer = if link.param("viewer").is_some() {
        let v = reals_param(link, "viewer", 3)?;
        Some([v[0], v[1], v[2]])
    } else {
        None
    };
    Ok((size("w")?, size("h")?, polygons, viewer))
}

/// The image size and the polygon text editor; returns whether anything changed. The text is kept
/// while it does not parse, with the reason shown, so typing never loses work.
pub fn scene_fields_ui(
    ui: &mut Ui,
    width: &mut u32,
    height: &mut u32,
    polygons: &mut Vec<PolygonSpec>,
) -> bool {
    let mut changed = false;
    egui::Grid::new("scene_size").show(ui, |ui| {
        ui.label("image");
        ui.horizontal(|ui| {
            changed |= ui
                .add(
                    egui::DragValue::new(width)
                        .range(1..=MAX_BUFFER_SIDE)
                        .prefix("W "),
                )
                .changed();
            changed |= ui
                .add(
                    egui::DragValue::new(height)
                        .range(1..=MAX_BUFFER_SIDE)
                        .prefix("H "),
                )
                .changed();
        });
        ui.end_row();
    });
    ui.label("polygons, one per line: x,y,z; x,y,z; ...");
    let id = ui.id().with("polygons_text");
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
    if response.changed() {
        match parse_polygons(&text) {
            Ok(parsed) if !parsed.is_empty() => {
                *polygons = parsed;
                changed = true;
            }
            Ok(_) => {}
            Err(message) => {
                ui.colored_label(ui.visuals().warn_fg_color, message);
            }
        }
    } else if let Err(message) = parse_polygons(&text) {
        ui.colored_label(ui.visuals().warn_fg_color, message);
    }
    // Remember the text against the polygons it was typed for.
    let shown_for = if changed {
        polygons_text(polygons, "\n")
    } else {
        current
    };
    ui.data_mut(|d| d.insert_temp(id, (shown_for, text)));
    changed
}

/// Scenes that show the algorithm `algorithm_id` well, its own first, then the others'.
fn scene_presets(algorithm_id: &str) -> Vec<(&'static str, SceneInput)> {
    use stepwise_algorithms::hidden::{depth_sort, zbuffer};
    let mut presets = Vec::new();
    if algorithm_id == "hidden.depth_sort" {
        presets.extend(depth_sort::presets::all());
        presets.extend(zbuffer::presets::all());
    } else {
        presets.extend(zbuffer::presets::all());
        presets.extend(depth_sort::presets::all());
    }
    presets
}

impl EditableInput for SceneInput {
    fn to_params(&self) -> Vec<(String, String)> {
        scene_params(
            self.width,
            self.height,
            &self.polygons,
            self.viewer.as_ref(),
        )
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        let (width, height, polygons, viewer) = scene_from_link(link)?;
        Ok(Self {
            width,
            height,
            polygons,
            viewer,
        })
    }

    fn fields_ui(&mut self, ui: &mut Ui, algorithm_id: &str) -> bool {
        let mut changed = false;
        changed |= presets_ui(ui, self, scene_presets(algorithm_id));
        changed | scene_fields_ui(ui, &mut self.width, &mut self.height, &mut self.polygons)
    }
}

/// The link form of a polyhedron input: `solid=<name>` or `faces=<polygons>`.
fn solid_params(
    polyhedron: Option<Polyhedron>,
    faces: Option<&Vec<PolygonSpec>>,
) -> Vec<(String, String)> {
    let mut params = Vec::new();
    if let Some(polyhedron) = polyhedron {
        params.push(("solid".to_owned(), polyhedron.name().to_owned()));
    }
    if let Some(faces) = faces {
        params.push(("faces".to_owned(), polygons_text(faces, "|")));
    }
    params
}

#[allow(
    clippy::type_complexity,
    reason = "the two alternative fields of the polyhedron inputs"
)]
fn solid_from_link(link: &Link) -> Result<(Option<Polyhedron>, Option<Vec<PolygonSpec>>), String> {
    let polyhedron = link
        .param("solid")
        .map(|name| {
            Polyhedron::ALL
                .iter()
                .copied()
                .find(|p| p.name() == name)
                .ok_or_else(|| format!("unknown solid `{name}`"))
        })
        .transpose()?;
    let faces = link.param("faces").map(parse_polygons).transpose()?;
    if polyhedron.is_none() && faces.is_none() {
        return Err(
            "the link lacks `solid` (cube, icosahedron, boxes, l_block) or `faces`".to_owned(),
        );
    }
    Ok((polyhedron, faces))
}

/// Buttons for the built-in solids.
fn solid_ui(
    ui: &mut Ui,
    polyhedron: &mut Option<Polyhedron>,
    faces: &mut Option<Vec<PolygonSpec>>,
) -> bool {
    let mut changed = false;
    ui.horizontal_wrapped(|ui| {
        ui.label("solid");
        for candidate in Polyhedron::ALL {
            let selected = *polyhedron == Some(candidate);
            if ui.selectable_label(selected, candidate.name()).clicked() && !selected {
                *polyhedron = Some(candidate);
                *faces = None;
                changed = true;
            }
        }
    });
    if faces.is_some() {
        ui.label("your own faces (from the link)");
    }
    changed
}

impl EditableInput for BackfaceInput {
    fn to_params(&self) -> Vec<(String, String)> {
        let mut params = solid_params(self.polyhedron, self.faces.as_ref());
        if let Some(direction) = &self.direction {
            params.push(("r".to_owned(), reals_value(direction)));
        }
        params
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        let (polyhedron, faces) = solid_from_link(link)?;
        let direction = if link.param("r").is_some() {
            let v = reals_param(link, "r", 3)?;
            Some([v[0], v[1], v[2]])
        } else {
            None
        };
        Ok(Self {
            polyhedron,
            faces,
            direction,
        })
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        let mut changed = false;
        changed |= presets_ui(ui, self, stepwise_algorithms::hidden::backface::presets());
        changed |= solid_ui(ui, &mut self.polyhedron, &mut self.faces);
        ui.horizontal(|ui| {
            ui.label("projection direction R");
            let direction = self.direction.get_or_insert([0.0, 0.0, 1.0]);
            for (value, prefix) in direction.iter_mut().zip(["x ", "y ", "z "]) {
                changed |= ui
                    .add(
                        egui::DragValue::new(value)
                            .speed(0.02)
                            .prefix(prefix)
                            .max_decimals(3),
                    )
                    .changed();
            }
        });
        changed
    }
}

impl EditableInput for AppelInput {
    fn to_params(&self) -> Vec<(String, String)> {
        solid_params(self.polyhedron, self.faces.as_ref())
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        let (polyhedron, faces) = solid_from_link(link)?;
        Ok(Self { polyhedron, faces })
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        let mut changed = false;
        changed |= presets_ui(ui, self, stepwise_algorithms::hidden::appel::presets());
        changed | solid_ui(ui, &mut self.polyhedron, &mut self.faces)
    }
}

/// Dragged viewer positions snap to half units.
fn snap_half(value: f64) -> f64 {
    ((value * 2.0).round() / 2.0).clamp(-1e5, 1e5)
}

impl EditableInput for BspInput {
    fn to_params(&self) -> Vec<(String, String)> {
        let mut params = scene_params(
            self.width,
            self.height,
            &self.polygons,
            self.viewer.as_ref(),
        );
        if self.root == RootChoice::FewestSplits {
            params.push(("root".to_owned(), "fewest_splits".to_owned()));
        }
        params
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        let (width, height, polygons, viewer) = scene_from_link(link)?;
        let root = match link.param("root").unwrap_or("first") {
            "first" => RootChoice::First,
            "fewest_splits" => RootChoice::FewestSplits,
            other => {
                return Err(format!(
                    "unknown root choice `{other}` (first or fewest_splits)"
                ));
            }
        };
        Ok(Self {
            width,
            height,
            polygons,
            viewer,
            root,
        })
    }

    /// The viewer, in the top view's coordinates (x across, z up the picture).
    fn handles(&self) -> Vec<Handle> {
        self.viewer
            .map(|[x, _, z]| {
                vec![Handle {
                    name: "viewer",
                    at: DVec2::new(x, z),
                }]
            })
            .unwrap_or_default()
    }

    fn drag(&mut self, index: usize, world: DVec2) {
        if let (0, Some(viewer)) = (index, self.viewer.as_mut()) {
            viewer[0] = snap_half(world.x);
            viewer[2] = snap_half(world.y);
        }
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        let mut changed = false;
        changed |= presets_ui(ui, self, stepwise_algorithms::hidden::bsp::presets::all());
        ui.horizontal(|ui| {
            ui.label("root");
            changed |= ui
                .selectable_value(&mut self.root, RootChoice::First, "first polygon")
                .changed();
            changed |= ui
                .selectable_value(&mut self.root, RootChoice::FewestSplits, "fewest splits")
                .changed();
        });
        ui.horizontal(|ui| {
            ui.label("viewer");
            if let Some(viewer) = self.viewer.as_mut() {
                for (value, prefix) in viewer.iter_mut().zip(["x ", "y ", "z "]) {
                    changed |= ui
                        .add(egui::DragValue::new(value).speed(0.25).prefix(prefix))
                        .changed();
                }
                if ui.button("far along -z").clicked() {
                    self.viewer = None;
                    changed = true;
                }
            } else {
                ui.label("far along -z");
                if ui
                    .button("place a viewer (drag it on the top view)")
                    .clicked()
                {
                    self.viewer = Some([f64::from(self.width) / 2.0, 0.0, -4.0]);
                    changed = true;
                }
            }
        });
        changed | scene_fields_ui(ui, &mut self.width, &mut self.height, &mut self.polygons)
    }
}

impl EditableInput for WarnockInput {
    fn to_params(&self) -> Vec<(String, String)> {
        let mut params = scene_params(
            self.width,
            self.height,
            &self.polygons,
            self.viewer.as_ref(),
        );
        if self.split == SplitRule::Vertices {
            params.push(("split".to_owned(), "vertices".to_owned()));
        }
        params
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        let (width, height, polygons, viewer) = scene_from_link(link)?;
        let split = match link.param("split").unwrap_or("quadrants") {
            "quadrants" => SplitRule::Quadrants,
            "vertices" => SplitRule::Vertices,
            other => {
                return Err(format!(
                    "unknown split rule `{other}` (quadrants or vertices)"
                ));
            }
        };
        Ok(Self {
            width,
            height,
            polygons,
            viewer,
            split,
        })
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        let mut changed = false;
        changed |= presets_ui(
            ui,
            self,
            stepwise_algorithms::hidden::warnock::presets::all(),
        );
        ui.horizontal(|ui| {
            ui.label("subdivide");
            changed |= ui
                .selectable_value(&mut self.split, SplitRule::Quadrants, "into quadrants")
                .changed();
            changed |= ui
                .selectable_value(
                    &mut self.split,
                    SplitRule::Vertices,
                    "around a vertex (Fig. 7.15)",
                )
                .changed();
        });
        changed | scene_fields_ui(ui, &mut self.width, &mut self.height, &mut self.polygons)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polygons_round_trip_through_text() {
        let polygons = vec![
            PolygonSpec {
                vertices: vec![[0.0, 0.0, 1.0], [4.5, 0.0, 2.0], [0.0, 3.0, -1.25]],
            },
            PolygonSpec {
                vertices: vec![[1.0, 1.0, 5.0], [2.0, 1.0, 5.0], [2.0, 2.0, 5.0]],
            },
        ];
        for separator in ["\n", "|"] {
            let text = polygons_text(&polygons, separator);
            assert_eq!(parse_polygons(&text).expect("parses"), polygons);
        }
        assert!(parse_polygons("1,2;3,4,5").is_err());
    }
}
