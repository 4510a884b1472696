//! The run, recorded step by step: the face normals, the vertex normals, the model at the
//! vertices or faces, then the scan conversion (through [`scan_mesh`], the same code the final
//! images come from), with the narration of each step.
//!
//! The state kept per step is small (indices and the values of the current edge and pixel); the
//! image lives in the items written, from which the picture is rebuilt.

use std::fmt::Write as _;
use std::ops::Range;
use std::rc::Rc;

use stepwise_core::Milestone;

use super::fixed::{Fixed, triangle_name, triangle_text, v3, vertex_name};
use super::listing::{Stage, line};
use super::scan::{Crossing, EdgeEntry, PixelVisit, ScanVisitor, TriangleScan, Values, scan_mesh};
use super::{Mode, NormalRule, Phase, ShadeItem, Source};
use crate::color::num;
use crate::light::model::{Lighting, Specular};
use crate::trace::{Recorder, TraceStepper};
use crate::transform::vector::{length, normalized};

/// What the last step looked at.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Focus {
    /// Nothing yet, or the end.
    Nothing,
    /// A triangle's normal or its lighting.
    Face(usize),
    /// A vertex's normal or its lighting.
    Vertex(usize),
    /// Every vertex normal at once.
    AllVertices,
    /// A triangle being scan-converted (its slot among the front triangles).
    Scanning(usize),
}

/// The scanline being converted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Row {
    /// The scanline.
    pub y: i64,
    /// Its two active edges, left first.
    pub crossings: [Crossing; 2],
    /// How many of them have been crossed (0 to 2).
    pub crossed: usize,
    /// The span's pixels, `first..end`.
    pub span: (i64, i64),
}

/// The pixel the last step tested.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct PixelFocus {
    /// The scan's visit.
    pub visit: PixelVisit,
    /// What was written, if it passed.
    pub intensity: Option<[f64; 3]>,
}

/// The state after a step.
#[derive(Debug, Clone)]
pub struct ShadeState {
    pub(super) fixed: Rc<Fixed>,
    pub(super) phase: Option<Phase>,
    pub(super) faces_done: usize,
    pub(super) normals_done: usize,
    /// Vertices (Gouraud) or front faces (flat) lit so far.
    pub(super) lit_done: usize,
    pub(super) focus: Focus,
    pub(super) row: Option<Row>,
    pub(super) pixel: Option<PixelFocus>,
    pub(super) written: usize,
    pub(super) finished: bool,
}

/// The values the mode interpolates, as narration writes them.
pub(super) fn values_text(mode: Mode, values: Values) -> String {
    let rest = [values[1], values[2], values[3]];
    match mode {
        Mode::Flat => format!("z = {}", num(values[0])),
        Mode::Gouraud => format!("z = {}, I = {}", num(values[0]), v3(rest)),
        Mode::Phong => format!("z = {}, N = {}", num(values[0]), v3(rest)),
    }
}

/// An edge as `V1→V4`, low end first.
pub(super) fn edge_name(edge: &EdgeEntry) -> String {
    format!(
        "{}→{}",
        vertex_name(edge.low.vertex),
        vertex_name(edge.high.vertex)
    )
}

/// The depth buffer's value as narration writes it.
pub(super) fn depth_text(z: f64) -> String {
    if z == f64::INFINITY {
        "+infinity".to_owned()
    } else {
        num(z)
    }
}

/// The model's terms in a sentence: N·L, the specular cosine and the sum.
fn lighting_text(lit: &Lighting, specular: Specular) -> String {
    let Some(t) = lit.lights.first() else {
        return format!("I = {}", v3(lit.intensity));
    };
    let cosine = match specular {
        Specular::Reflection => "R·V",
        Specular::Halfway => "N·H",
    };
    let behind = if t.behind() {
        " (the light is behind: no diffuse, no specular)"
    } else {
        ""
    };
    let overflow = if lit.overflows() {
        "; over 1, so the display clamps it"
    } else {
        ""
    };
    format!(
        "N·L = {}{behind}, {cosine} = {}, ({cosine})^n = {}: I = {} + {} + {} = {}{overflow}",
        num(t.n_dot_l_raw),
        num(t.specular_cosine_raw),
        num(t.specular_power),
        v3(lit.ambient),
        v3(t.diffuse),
        v3(t.specular),
        v3(lit.intensity)
    )
}

impl ShadeState {
    fn new(fixed: Rc<Fixed>) -> Self {
        Self {
            fixed,
            phase: None,
            faces_done: 0,
            normals_done: 0,
            lit_done: 0,
            focus: Focus::Nothing,
            row: None,
            pixel: None,
            written: 0,
            finished: false,
        }
    }
}

fn intro(fixed: &Fixed) -> String {
    let input = &fixed.input;
    let (v, t) = (input.vertices.len(), input.triangles.len());
    let mesh = match &input.source {
        Source::Typed => format!("{t} triangles typed in, with {v} vertices"),
        Source::Sphere { asked, grid } => format!(
            "a UV sphere: about {asked} polygons asked, {} bands × {} sectors = {} polygons, split \
             into {t} triangles with {v} vertices",
            grid.bands,
            grid.sectors,
            grid.polygons()
        ),
        Source::Terrain => {
            format!("a terrain of {v} points, Delaunay-triangulated into {t} triangles")
        }
    };
    format!(
        "{} shading of {mesh} on a {} x {} image; the light is at {}, the viewer at {}.",
        crate::light::capitalized(fixed.mode.name()),
        input.width,
        input.height,
        v3(input.light.position),
        v3(input.viewer)
    )
}

/// Records the whole run.
pub(super) fn record(fixed: &Rc<Fixed>) -> TraceStepper<ShadeState> {
    let mut st = ShadeState::new(Rc::clone(fixed));
    let mut rec = Recorder::new(intro(fixed), &st);
    face_normals(&mut rec, &mut st, fixed);
    normals(&mut rec, &mut st, fixed);
    lighting(&mut rec, &mut st, fixed);
    st.phase = Some(Phase::Scan);
    let mut recording = Recording {
        rec: &mut rec,
        st: &mut st,
        fixed,
    };
    scan_mesh(
        &fixed.triangle_scans(),
        fixed.input.width,
        fixed.input.height,
        &mut recording,
    );
    st.focus = Focus::Nothing;
    st.row = None;
    st.pixel = None;
    st.finished = true;
    let fronts = fixed.scans.len();
    let culled = fixed.input.triangles.len() - fronts;
    rec.write(
        line(fixed.mode, Stage::Done, fixed.input.normals),
        Milestone::Phase,
        format!(
            "Done: {fronts} front triangles scan-converted ({culled} culled), {} pixel writes; \
             each pixel shows the nearest triangle.",
            st.written
        ),
        &st,
        vec![ShadeItem::Finished],
    );
    rec.finish()
}

fn face_normals(rec: &mut Recorder<ShadeState>, st: &mut ShadeState, fixed: &Fixed) {
    let input = &fixed.input;
    let count = input.triangles.len();
    st.phase = Some(Phase::FaceNormals);
    for (face, triangle) in input.triangles.iter().enumerate() {
        let normal = fixed.face_normals[face];
        let front = fixed.front[face];
        st.focus = Focus::Face(face);
        st.faces_done = face + 1;
        let [a, b, c] = triangle.map(vertex_name);
        let verdict = if front {
            "< 0: it turns towards the viewer".to_owned()
        } else if normal[2] == 0.0 {
            "= 0: it is seen edge-on, covers no area, and is culled".to_owned()
        } else {
            "> 0: it turns away from the viewer and is culled".to_owned()
        };
        let mut items = vec![ShadeItem::FaceNormal {
            face,
            normal,
            front,
        }];
        if face + 1 == count {
            items.push(ShadeItem::Completed {
                phase: Phase::FaceNormals,
                count,
            });
        }
        let milestone = if face == 0 {
            Milestone::Phase
        } else {
            Milestone::Line
        };
        rec.write(
            line(fixed.mode, Stage::Face, input.normals),
            milestone,
            format!(
                "{}: N_T = ({b} - {a}) × ({c} - {a}) = {}; N_T · (0, 0, 1) = {} {verdict}.",
                triangle_name(face),
                v3(normal),
                num(normal[2])
            ),
            st,
            items,
        );
    }
}

fn normal_narration(fixed: &Fixed, vertex: usize) -> String {
    let entry = &fixed.normals[vertex];
    let name = vertex_name(vertex);
    if entry.faces.is_empty() {
        return format!("{name} belongs to no triangle: it has no normal, (0, 0, 0).");
    }
    let faces: Vec<String> = entry.faces.iter().map(|f| triangle_name(*f)).collect();
    let what = match fixed.input.normals {
        NormalRule::Faces => "unit normals",
        NormalRule::Edges => {
            "edge cross products (each its triangle's N_T, twice the triangle's area long, so \
             larger triangles weigh more)"
        }
    };
    let result = if normalized(entry.sum).is_none() {
        "the terms cancel, so it has no direction: N_V = (0, 0, 0)".to_owned()
    } else {
        format!("N_{name} = {}", v3(entry.normal))
    };
    format!(
        "{name} lies in {} triangle{} ({}): the sum of their {what} is {}, of length {}; {result}.",
        faces.len(),
        if faces.len() == 1 { "" } else { "s" },
        faces.join(", "),
        v3(entry.sum),
        num(length(entry.sum))
    )
}

fn normals(rec: &mut Recorder<ShadeState>, st: &mut ShadeState, fixed: &Fixed) {
    let input = &fixed.input;
    let count = input.vertices.len();
    st.phase = Some(Phase::VertexNormals);
    let item = |vertex: usize| ShadeItem::VertexNormal {
        vertex,
        normal: fixed.normals[vertex].normal,
    };
    let stage_line = line(fixed.mode, Stage::Normals, input.normals);
    if fixed.mode == Mode::Flat {
        st.focus = Focus::AllVertices;
        st.normals_done = count;
        let mut items: Vec<ShadeItem> = (0..count).map(item).collect();
        items.push(ShadeItem::Completed {
            phase: Phase::VertexNormals,
            count,
        });
        let rule = match input.normals {
            NormalRule::Faces => "the normalized sums of the unit face normals around them",
            NormalRule::Edges => "the normalized sums of the edge cross products around them",
        };
        rec.write(
            stage_line,
            Milestone::Phase,
            format!(
                "The {count} vertex normals, {rule}, are drawn in the space panel for \
                 comparison; flat shading lights each triangle with its own normal."
            ),
            st,
            items,
        );
        return;
    }
    for vertex in 0..count {
        st.focus = Focus::Vertex(vertex);
        st.normals_done = vertex + 1;
        let mut items = vec![item(vertex)];
        if vertex + 1 == count {
            items.push(ShadeItem::Completed {
                phase: Phase::VertexNormals,
                count,
            });
        }
        let milestone = if vertex == 0 {
            Milestone::Phase
        } else {
            Milestone::Line
        };
        rec.write(
            stage_line,
            milestone,
            normal_narration(fixed, vertex),
            st,
            items,
        );
    }
}

fn lighting(rec: &mut Recorder<ShadeState>, st: &mut ShadeState, fixed: &Fixed) {
    let input = &fixed.input;
    let stage_line = line(fixed.mode, Stage::Light, input.normals);
    match fixed.mode {
        Mode::Phong => {}
        Mode::Gouraud => {
            st.phase = Some(Phase::Lighting);
            let count = input.vertices.len();
            for vertex in 0..count {
                let lit = &fixed.vertex_light[vertex];
                st.focus = Focus::Vertex(vertex);
                st.lit_done = vertex + 1;
                let mut items = vec![ShadeItem::VertexIntensity {
                    vertex,
                    intensity: lit.intensity,
                }];
                if vertex + 1 == count {
                    items.push(ShadeItem::Completed {
                        phase: Phase::Lighting,
                        count,
                    });
                }
                let milestone = if vertex == 0 {
                    Milestone::Phase
                } else {
                    Milestone::Line
                };
                let name = vertex_name(vertex);
                rec.write(
                    stage_line,
                    milestone,
                    format!(
                        "{name} at {} with N_V = {}: {}.",
                        v3(input.vertices[vertex]),
                        v3(lit.n),
                        lighting_text(lit, input.specular)
                    ),
                    st,
                    items,
                );
            }
        }
        Mode::Flat => {
            st.phase = Some(Phase::Lighting);
            let fronts: Vec<usize> = (0..input.triangles.len())
                .filter(|t| fixed.front[*t])
                .collect();
            let count = input.triangles.len();
            if fronts.is_empty() {
                return;
            }
            for (k, &face) in fronts.iter().enumerate() {
                let lit = &fixed.face_light[face];
                st.focus = Focus::Face(face);
                st.lit_done = k + 1;
                let mut items = vec![ShadeItem::FaceIntensity {
                    face,
                    intensity: lit.intensity,
                }];
                if k + 1 == fronts.len() {
                    items.push(ShadeItem::Completed {
                        phase: Phase::Lighting,
                        count,
                    });
                }
                let milestone = if k == 0 {
                    Milestone::Phase
                } else {
                    Milestone::Line
                };
                rec.write(
                    stage_line,
                    milestone,
                    format!(
                        "{} at its centroid {} with N_T / |N_T| = {}: {}.",
                        triangle_name(face),
                        v3(fixed.centroids[face]),
                        v3(lit.n),
                        lighting_text(lit, input.specular)
                    ),
                    st,
                    items,
                );
            }
        }
    }
}

/// Records the scan's steps as [`scan_mesh`] reports them.
struct Recording<'a> {
    rec: &'a mut Recorder<ShadeState>,
    st: &'a mut ShadeState,
    fixed: &'a Fixed,
}

impl Recording<'_> {
    fn line(&self, stage: Stage) -> u16 {
        line(self.fixed.mode, stage, self.fixed.input.normals)
    }

    fn current_triangle(&self) -> usize {
        match self.st.focus {
            Focus::Scanning(slot) => self.fixed.scans.get(slot).map_or(0, |(t, _)| *t),
            _ => 0,
        }
    }

    fn scan(&self) -> Option<&TriangleScan> {
        match self.st.focus {
            Focus::Scanning(slot) => self.fixed.scans.get(slot).map(|(_, s)| s),
            _ => None,
        }
    }
}

impl ScanVisitor for Recording<'_> {
    fn triangle(&mut self, index: usize, scan: &TriangleScan) {
        self.st.focus = Focus::Scanning(index);
        self.st.row = None;
        self.st.pixel = None;
        let t = self.current_triangle();
        let edges: Vec<String> = scan
            .et
            .iter()
            .map(|e| format!("{} (y {} to {})", edge_name(e), num(e.low.y), num(e.high.y)))
            .collect();
        let horizontal = if scan.et.len() < 3 {
            "; its horizontal edge meets no scanline and is left out"
        } else {
            ""
        };
        let rows = if scan.rows.is_empty() {
            "No scanline centre inside the image lies between its lowest and highest y: nothing \
             to draw."
                .to_owned()
        } else {
            format!(
                "Scanlines y = {} to {}.",
                scan.rows.start,
                scan.rows.end - 1
            )
        };
        let narration = format!(
            "{}: the ET holds {}, by y_low{horizontal}. {rows}",
            triangle_text(t, self.fixed.input.triangles[t]),
            edges.join(", ")
        );
        let line = self.line(Stage::Triangle);
        self.rec
            .write(line, Milestone::Phase, narration, self.st, Vec::new());
    }

    fn scanline(&mut self, y: i64, crossings: &[Crossing; 2]) {
        self.st.pixel = None;
        self.st.row = Some(Row {
            y,
            crossings: *crossings,
            crossed: 0,
            span: (0, 0),
        });
        let names: Vec<String> = self
            .scan()
            .map(|scan| {
                crossings
                    .iter()
                    .filter_map(|c| scan.et.get(c.edge).map(edge_name))
                    .collect()
            })
            .unwrap_or_default();
        let narration = format!(
            "Scanline y = {y} (centre {}): the AET holds {}, the edges whose y range contains it.",
            num(y as f64 + 0.5),
            names.join(" and ")
        );
        let line = self.line(Stage::Scanline);
        self.rec
            .write(line, Milestone::Write, narration, self.st, Vec::new());
    }

    fn crossing(&mut self, which: usize, crossings: &[Crossing; 2], span: &Range<i64>) {
        let mode = self.fixed.mode;
        let Some(edge) = self
            .scan()
            .and_then(|s| s.et.get(crossings[which].edge))
            .copied()
        else {
            return;
        };
        let c = crossings[which];
        if let Some(row) = &mut self.st.row {
            row.crossed = which + 1;
            row.span = (span.start, span.end);
        }
        let yc = self.st.row.map_or(0.0, |r| r.y as f64 + 0.5);
        let side = if which == 0 { "left" } else { "right" };
        let mut narration = format!(
            "{side} edge {} at y = {}: t = ({} - {}) / ({} - {}) = {}; x = {} + t ({} - {}) = {}, {}.",
            edge_name(&edge),
            num(yc),
            num(yc),
            num(edge.low.y),
            num(edge.high.y),
            num(edge.low.y),
            num(c.t),
            num(edge.low.x),
            num(edge.high.x),
            num(edge.low.x),
            num(c.x),
            values_text(mode, c.values)
        );
        narration = crate::light::capitalized(&narration);
        if which == 1 {
            let (xl, xr) = (crossings[0].x, crossings[1].x);
            if span.is_empty() {
                let _ = write!(
                    narration,
                    " No pixel centre x + 0.5 lies in [{}, {}) inside the image: the span is empty.",
                    num(xl),
                    num(xr)
                );
            } else {
                let _ = write!(
                    narration,
                    " The span [{}, {}) covers the pixels x = {} to {}.",
                    num(xl),
                    num(xr),
                    span.start,
                    span.end - 1
                );
            }
        }
        let line = self.line(Stage::Crossing);
        self.rec
            .write(line, Milestone::Line, narration, self.st, Vec::new());
    }

    fn pixel(&mut self, visit: &PixelVisit) {
        let fixed = self.fixed;
        let t = self.current_triangle();
        let row = self.st.row;
        let (xl, xr) = row.map_or((0.0, 0.0), |r| (r.crossings[0].x, r.crossings[1].x));
        let head = format!(
            "Pixel ({}, {}): s = ({} - {}) / ({} - {}) = {}; z = {}",
            visit.x,
            visit.y,
            num(visit.x as f64 + 0.5),
            num(xl),
            num(xr),
            num(xl),
            num(visit.s),
            num(visit.values[0])
        );
        let mut items = Vec::new();
        let narration = if visit.nearer {
            let intensity = fixed.colour(t, visit.x, visit.y, visit.values);
            self.st.written += 1;
            items.push(ShadeItem::Pixel {
                x: visit.x,
                y: visit.y,
                intensity,
            });
            self.st.pixel = Some(PixelFocus {
                visit: *visit,
                intensity: Some(intensity),
            });
            let test = format!(" < zbuffer = {}", depth_text(visit.stored));
            match fixed.mode {
                Mode::Flat => format!(
                    "{head}{test}: the pixel takes I_{} = {}.",
                    triangle_name(t),
                    v3(intensity)
                ),
                Mode::Gouraud => {
                    let (left, right) = row.map_or(([0.0; 3], [0.0; 3]), |r| {
                        let [l, r] = r.crossings.map(|c| [c.values[1], c.values[2], c.values[3]]);
                        (l, r)
                    });
                    format!(
                        "{head}{test}: I = {} + s ({} - {}) = {} is written.",
                        v3(left),
                        v3(right),
                        v3(left),
                        v3(intensity)
                    )
                }
                Mode::Phong => {
                    let lit = fixed.phong(visit.x, visit.y, visit.values);
                    let n = [visit.values[1], visit.values[2], visit.values[3]];
                    format!(
                        "{head}{test}. N = {}, |N| = {}, N / |N| = {}; {}.",
                        v3(n),
                        num(length(n)),
                        v3(lit.n),
                        lighting_text(&lit, fixed.input.specular)
                    )
                }
            }
        } else {
            self.st.pixel = Some(PixelFocus {
                visit: *visit,
                intensity: None,
            });
            format!(
                "{head} >= zbuffer = {}: a nearer triangle is drawn there, the pixel stays.",
                depth_text(visit.stored)
            )
        };
        let line = self.line(Stage::Pixel);
        self.rec
            .write(line, Milestone::Line, narration, self.st, items);
    }
}
