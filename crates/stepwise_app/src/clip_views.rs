//! Input editors for the clipping algorithms (script chapter 5): windows, clip polygons, segments
//! and subject polygons, with their share-link keys and drag handles.

use egui::Ui;
use stepwise_algorithms::clip::homogeneous::HomogeneousClipInput;
use stepwise_algorithms::clip::volume::{Line3ClipInput, Volume};
use stepwise_algorithms::clip::{CLIP_BOUND, LineClipInput, PolygonClipInput};
use stepwise_core::DVec2;

use crate::link::{Link, parse_points, points_value, reals_param, reals_value};
use crate::views::{EditableInput, Handle, presets_ui};

/// Names for handles of polygon vertices.
const NAMES: [&str; 26] = [
    "A", "B", "C", "D", "E", "F", "G", "H", "I", "J", "K", "L", "M", "N", "O", "P", "Q", "R", "S",
    "T", "U", "V", "W", "X", "Y", "Z",
];

/// Names for handles of clip-polygon vertices.
const CLIP_NAMES: [&str; 12] = [
    "C1", "C2", "C3", "C4", "C5", "C6", "C7", "C8", "C9", "C10", "C11", "C12",
];

/// Dragged coordinates snap to quarter units: clipping works on real numbers, and quarters keep the
/// fields and links short.
fn snap(value: f64) -> f64 {
    ((value * 4.0).round() / 4.0).clamp(-CLIP_BOUND, CLIP_BOUND)
}

fn snap_point(world: DVec2) -> [f64; 2] {
    [snap(world.x), snap(world.y)]
}

fn at(point: [f64; 2]) -> DVec2 {
    DVec2::from_array(point)
}

/// A real-number field.
fn real_ui(ui: &mut Ui, value: &mut f64, prefix: &str) -> bool {
    ui.add(
        egui::DragValue::new(value)
            .speed(0.25)
            .prefix(prefix)
            .max_decimals(4)
            .range(-CLIP_BOUND..=CLIP_BOUND),
    )
    .changed()
}

/// A labelled point's two fields in a grid row.
fn point_ui(ui: &mut Ui, label: &str, point: &mut [f64; 2]) -> bool {
    ui.label(label);
    let changed = real_ui(ui, &mut point[0], "x ") | real_ui(ui, &mut point[1], "y ");
    ui.end_row();
    changed
}

/// The window's four fields; keeps the window non-empty.
fn window_ui(ui: &mut Ui, window: &mut [f64; 4]) -> bool {
    let mut changed = false;
    ui.label("window min");
    changed |= real_ui(ui, &mut window[0], "xmin ") | real_ui(ui, &mut window[1], "ymin ");
    ui.end_row();
    ui.label("window max");
    changed |= real_ui(ui, &mut window[2], "xmax ") | real_ui(ui, &mut window[3], "ymax ");
    ui.end_row();
    changed
}

/// The clip polygon's vertex fields.
fn clip_ui(ui: &mut Ui, clip: &mut [[f64; 2]]) -> bool {
    let mut changed = false;
    for (index, vertex) in clip.iter_mut().enumerate() {
        let name = CLIP_NAMES.get(index).copied().unwrap_or("C");
        changed |= point_ui(ui, name, vertex);
    }
    changed
}

/// Handles for the window's lower-left and upper-right corners, or the clip polygon's vertices.
fn region_handles(window: Option<&[f64; 4]>, clip: Option<&Vec<[f64; 2]>>) -> Vec<Handle> {
    if let Some(w) = window {
        vec![
            Handle {
                name: "window min",
                at: DVec2::new(w[0], w[1]),
            },
            Handle {
                name: "window max",
                at: DVec2::new(w[2], w[3]),
            },
        ]
    } else {
        clip.map(|c| {
            c.iter()
                .zip(CLIP_NAMES)
                .map(|(p, name)| Handle { name, at: at(*p) })
                .collect()
        })
        .unwrap_or_default()
    }
}

/// Moves region handle `index`; the window's corners stay a quarter unit apart so it never empties.
fn drag_region(
    window: Option<&mut [f64; 4]>,
    clip: Option<&mut Vec<[f64; 2]>>,
    index: usize,
    world: DVec2,
) {
    let [x, y] = snap_point(world);
    if let Some(w) = window {
        match index {
            0 => {
                w[0] = x.min(w[2] - 0.25);
                w[1] = y.min(w[3] - 0.25);
            }
            1 => {
                w[2] = x.max(w[0] + 0.25);
                w[3] = y.max(w[1] + 0.25);
            }
            _ => {}
        }
    } else if let Some(vertex) = clip.and_then(|c| c.get_mut(index)) {
        *vertex = [x, y];
    }
}

/// Region link parameters: `w=xmin,ymin,xmax,ymax` or `clip=x,y;x,y;...`.
fn region_params(window: Option<&[f64; 4]>, clip: Option<&Vec<[f64; 2]>>) -> Vec<(String, String)> {
    let mut params = Vec::new();
    if let Some(w) = window {
        params.push(("w".to_owned(), reals_value(w)));
    }
    if let Some(c) = clip {
        params.push(("clip".to_owned(), points_value(c)));
    }
    params
}

/// The region of a link.
#[allow(
    clippy::type_complexity,
    reason = "a pair of the two optional input fields, used twice"
)]
fn region_from_link(link: &Link) -> Result<(Option<[f64; 4]>, Option<Vec<[f64; 2]>>), String> {
    let window = if link.param("w").is_some() {
        let v = reals_param(link, "w", 4)?;
        Some([v[0], v[1], v[2], v[3]])
    } else {
        None
    };
    let clip = link.param("clip").map(parse_points).transpose()?;
    if window.is_none() && clip.is_none() {
        return Err("the link lacks `w` (the window xmin,ymin,xmax,ymax) or `clip`".to_owned());
    }
    Ok((window, clip))
}

fn point_from_link(link: &Link, key: &str) -> Result<[f64; 2], String> {
    let v = reals_param(link, key, 2)?;
    Ok([v[0], v[1]])
}

impl EditableInput for LineClipInput {
    fn to_params(&self) -> Vec<(String, String)> {
        let mut params = region_params(self.window.as_ref(), self.clip.as_ref());
        params.push(("from".to_owned(), reals_value(&self.from)));
        params.push(("to".to_owned(), reals_value(&self.to)));
        params
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        let (window, clip) = region_from_link(link)?;
        Ok(Self {
            window,
            clip,
            from: point_from_link(link, "from")?,
            to: point_from_link(link, "to")?,
        })
    }

    fn handles(&self) -> Vec<Handle> {
        let mut handles = vec![
            Handle {
                name: "P0",
                at: at(self.from),
            },
            Handle {
                name: "P1",
                at: at(self.to),
            },
        ];
        handles.extend(region_handles(self.window.as_ref(), self.clip.as_ref()));
        handles
    }

    fn drag(&mut self, index: usize, world: DVec2) {
        match index {
            0 => self.from = snap_point(world),
            1 => self.to = snap_point(world),
            _ => drag_region(self.window.as_mut(), self.clip.as_mut(), index - 2, world),
        }
    }

    fn fields_ui(&mut self, ui: &mut Ui, algorithm_id: &str) -> bool {
        let mut changed = false;
        let mut presets = Vec::new();
        if algorithm_id == "clip.cyrus_beck" {
            presets.extend(stepwise_algorithms::clip::cyrus_beck::presets::all());
        }
        presets.extend(stepwise_algorithms::clip::cohen_sutherland::presets::all());
        changed |= presets_ui(ui, self, presets);
        egui::Grid::new("line_clip_input").show(ui, |ui| {
            changed |= point_ui(ui, "from P0", &mut self.from);
            changed |= point_ui(ui, "to P1", &mut self.to);
            if let Some(window) = self.window.as_mut() {
                changed |= window_ui(ui, window);
            }
            if let Some(clip) = self.clip.as_mut() {
                changed |= clip_ui(ui, clip);
            }
        });
        changed
    }
}

impl EditableInput for PolygonClipInput {
    fn to_params(&self) -> Vec<(String, String)> {
        let mut params = region_params(self.window.as_ref(), self.clip.as_ref());
        params.push(("v".to_owned(), points_value(&self.polygon)));
        params
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        let (window, clip) = region_from_link(link)?;
        let text = link
            .param("v")
            .ok_or("the link lacks `v` (the polygon x,y;x,y;...)")?;
        Ok(Self {
            window,
            clip,
            polygon: parse_points(text)?,
        })
    }

    fn handles(&self) -> Vec<Handle> {
        let mut handles: Vec<Handle> = self
            .polygon
            .iter()
            .zip(NAMES)
            .map(|(p, name)| Handle { name, at: at(*p) })
            .collect();
        handles.extend(region_handles(self.window.as_ref(), self.clip.as_ref()));
        handles
    }

    fn drag(&mut self, index: usize, world: DVec2) {
        let subject_handles = self.polygon.len().min(NAMES.len());
        if index < subject_handles {
            self.polygon[index] = snap_point(world);
        } else {
            drag_region(
                self.window.as_mut(),
                self.clip.as_mut(),
                index - subject_handles,
                world,
            );
        }
    }

    fn fields_ui(&mut self, ui: &mut Ui, algorithm_id: &str) -> bool {
        let mut changed = false;
        // Only Sutherland-Hodgman clips against a general convex polygon.
        let fits = |input: &PolygonClipInput| {
            input.clip.is_none() || algorithm_id == "clip.sutherland_hodgman"
        };
        changed |= presets_ui(
            ui,
            self,
            stepwise_algorithms::clip::polygon_presets()
                .into_iter()
                .filter(|(_, input)| fits(input)),
        );
        egui::Grid::new("polygon_clip_input").show(ui, |ui| {
            if let Some(window) = self.window.as_mut() {
                changed |= window_ui(ui, window);
            }
            if let Some(clip) = self.clip.as_mut() {
                changed |= clip_ui(ui, clip);
            }
            if self.polygon.len() <= NAMES.len() {
                for (index, vertex) in self.polygon.iter_mut().enumerate() {
                    changed |= point_ui(ui, NAMES[index], vertex);
                }
            }
        });
        if self.polygon.len() > NAMES.len() {
            ui.label(format!(
                "{} vertices; the first {} have handles",
                self.polygon.len(),
                NAMES.len()
            ));
        }
        ui.horizontal(|ui| {
            if ui.button("Add vertex").clicked() {
                let last = self.polygon.last().copied().unwrap_or([0.0, 0.0]);
                self.polygon.push([last[0] + 1.0, last[1] + 1.0]);
                changed = true;
            }
            if self.polygon.len() > 3 && ui.button("Remove last vertex").clicked() {
                self.polygon.pop();
                changed = true;
            }
        });
        changed
    }
}

/// A labelled 3D point's fields in a grid row.
fn point3_ui(ui: &mut Ui, label: &str, point: &mut [f64; 3]) -> bool {
    ui.label(label);
    let mut changed = false;
    for (value, prefix) in point.iter_mut().zip(["x ", "y ", "z "]) {
        changed |= ui
            .add(
                egui::DragValue::new(value)
                    .speed(0.01)
                    .prefix(prefix)
                    .max_decimals(4)
                    .range(-CLIP_BOUND..=CLIP_BOUND),
            )
            .changed();
    }
    ui.end_row();
    changed
}

fn point3_from_link(link: &Link, key: &str) -> Result<[f64; 3], String> {
    let v = reals_param(link, key, 3)?;
    Ok([v[0], v[1], v[2]])
}

/// The near plane's field; it must stay within (-1, 0).
fn zmin_ui(ui: &mut Ui, zmin: &mut f64) -> bool {
    ui.label("zmin (near plane)");
    let changed = ui
        .add(
            egui::DragValue::new(zmin)
                .speed(0.005)
                .max_decimals(4)
                .range(-0.99..=-0.01),
        )
        .changed();
    ui.end_row();
    changed
}

impl EditableInput for Line3ClipInput {
    fn to_params(&self) -> Vec<(String, String)> {
        let mut params = vec![(
            "vol".to_owned(),
            match self.volume {
                Volume::Parallel => "parallel",
                Volume::Perspective => "perspective",
            }
            .to_owned(),
        )];
        if let Some(zmin) = self.zmin {
            params.push(("zmin".to_owned(), reals_value(&[zmin])));
        }
        params.push(("from".to_owned(), reals_value(&self.from)));
        params.push(("to".to_owned(), reals_value(&self.to)));
        params
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        let volume = match link.param("vol").unwrap_or("parallel") {
            "parallel" => Volume::Parallel,
            "perspective" => Volume::Perspective,
            other => {
                return Err(format!(
                    "unknown volume `{other}` (parallel or perspective)"
                ));
            }
        };
        let zmin = link
            .param("zmin")
            .map(|_| reals_param(link, "zmin", 1).map(|v| v[0]))
            .transpose()?;
        Ok(Self {
            volume,
            zmin,
            from: point3_from_link(link, "from")?,
            to: point3_from_link(link, "to")?,
        })
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        use stepwise_algorithms::clip::volume::presets;
        let mut changed = false;
        changed |= presets_ui(
            ui,
            self,
            [
                ("through the pyramid", presets::perspective_crossing()),
                ("through the box", presets::parallel_crossing()),
                ("bottom plane y = z", presets::perspective_bottom()),
                ("misses", presets::perspective_miss()),
            ],
        );
        egui::Grid::new("line3_clip_input").show(ui, |ui| {
            ui.label("volume");
            ui.horizontal(|ui| {
                for (volume, text) in [
                    (Volume::Parallel, "parallel box"),
                    (Volume::Perspective, "perspective pyramid"),
                ] {
                    if ui
                        .selectable_value(&mut self.volume, volume, text)
                        .changed()
                    {
                        changed = true;
                        if volume == Volume::Perspective && self.zmin.is_none() {
                            self.zmin = Some(-0.25);
                        }
                    }
                }
            });
            ui.end_row();
            if self.volume == Volume::Perspective {
                let zmin = self.zmin.get_or_insert(-0.25);
                changed |= zmin_ui(ui, zmin);
            }
            changed |= point3_ui(ui, "from P0", &mut self.from);
            changed |= point3_ui(ui, "to P1", &mut self.to);
        });
        changed
    }
}

/// One end of a homogeneous segment: three components (a point, W = 1) or four.
fn end_ui(ui: &mut Ui, label: &str, end: &mut Vec<f64>) -> bool {
    ui.label(label);
    let mut changed = false;
    let mut homogeneous = end.len() == 4;
    ui.horizontal(|ui| {
        for (value, prefix) in end.iter_mut().zip(["x ", "y ", "z ", "W "]) {
            changed |= ui
                .add(
                    egui::DragValue::new(value)
                        .speed(0.01)
                        .prefix(prefix)
                        .max_decimals(4)
                        .range(-CLIP_BOUND..=CLIP_BOUND),
                )
                .changed();
        }
        if ui.checkbox(&mut homogeneous, "W").changed() {
            end.resize(if homogeneous { 4 } else { 3 }, 1.0);
            changed = true;
        }
    });
    ui.end_row();
    changed
}

fn end_from_link(link: &Link, key: &str) -> Result<Vec<f64>, String> {
    let text = link
        .param(key)
        .ok_or_else(|| format!("the link lacks `{key}`"))?;
    let count = text.split(',').count();
    if count == 3 || count == 4 {
        reals_param(link, key, count)
    } else {
        Err(format!("`{key}` needs 3 components x,y,z or 4 X,Y,Z,W"))
    }
}

impl EditableInput for HomogeneousClipInput {
    fn to_params(&self) -> Vec<(String, String)> {
        vec![
            ("zmin".to_owned(), reals_value(&[self.zmin])),
            ("from".to_owned(), reals_value(&self.from)),
            ("to".to_owned(), reals_value(&self.to)),
        ]
    }

    fn from_link(link: &Link) -> Result<Self, String> {
        Ok(Self {
            zmin: reals_param(link, "zmin", 1)?[0],
            from: end_from_link(link, "from")?,
            to: end_from_link(link, "to")?,
        })
    }

    fn fields_ui(&mut self, ui: &mut Ui, _algorithm_id: &str) -> bool {
        use stepwise_algorithms::clip::homogeneous::presets;
        let mut changed = false;
        changed |= presets_ui(
            ui,
            self,
            [
                ("perspective segment", presets::perspective_segment()),
                ("P and -P (W < 0)", presets::negative_w_point()),
                ("segment with W < 0", presets::negative_w_segment()),
                ("through infinity", presets::through_infinity()),
            ],
        );
        egui::Grid::new("homogeneous_clip_input").show(ui, |ui| {
            changed |= zmin_ui(ui, &mut self.zmin);
            changed |= end_ui(ui, "from P0", &mut self.from);
            changed |= end_ui(ui, "to P1", &mut self.to);
        });
        changed
    }
}
