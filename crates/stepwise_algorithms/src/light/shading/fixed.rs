//! What a run computes once, before its steps: the normals, the model at the vertices and faces,
//! the triangles prepared for the scan, the final images of Gouraud and Phong shading (for the
//! difference panel) and the table of the inspected pixel.

use std::ops::Range;

use super::mesh::{VertexNormal, face_normal, vertex_normals};
use super::scan::{
    Corner, Crossing, PixelVisit, ScanVisitor, StepCount, TriangleScan, Values, scan_mesh,
};
use super::{Mode, Prepared};
use crate::color::num;
use crate::light::model::{Lighting, Specular, evaluate};
use crate::transform::vector::{add, length, scale, sub};

/// A triple as narration and tables write it.
pub(super) fn v3(a: [f64; 3]) -> String {
    format!("({}, {}, {})", num(a[0]), num(a[1]), num(a[2]))
}

/// Vertex `index`'s name: `V1` is index 0, as the handles name them.
pub(super) fn vertex_name(index: usize) -> String {
    format!("V{}", index + 1)
}

/// Triangle `index`'s name: `T1` is index 0.
pub(super) fn triangle_name(index: usize) -> String {
    format!("T{}", index + 1)
}

/// The triangle with its vertices: `T3 (V1, V4, V2)`.
pub(super) fn triangle_text(index: usize, triangle: [usize; 3]) -> String {
    format!(
        "{} ({}, {}, {})",
        triangle_name(index),
        vertex_name(triangle[0]),
        vertex_name(triangle[1]),
        vertex_name(triangle[2])
    )
}

/// The inspected pixel and its table.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Inspection {
    /// The pixel.
    pub pixel: [usize; 2],
    /// Whether the input chose it (otherwise it is where Gouraud and Phong differ most).
    pub chosen: bool,
    /// The triangle shown there, if any.
    pub triangle: Option<usize>,
    /// The table's rows: term, value.
    pub rows: Vec<Vec<String>>,
}

/// Everything computed before the steps; shared by every state of the run.
#[derive(Debug)]
pub(super) struct Fixed {
    /// Which shading runs.
    pub mode: Mode,
    /// The validated input.
    pub input: Prepared,
    /// N_T per triangle, unnormalized.
    pub face_normals: Vec<[f64; 3]>,
    /// Whether each triangle faces the viewer.
    pub front: Vec<bool>,
    /// Each vertex's normal and how it was formed.
    pub normals: Vec<VertexNormal>,
    /// The model at each vertex with its normal (Gouraud's step 3).
    pub vertex_light: Vec<Lighting>,
    /// Each triangle's centroid.
    pub centroids: Vec<[f64; 3]>,
    /// The model at each centroid with the face normal (flat shading).
    pub face_light: Vec<Lighting>,
    /// The front triangles in order, prepared for this mode's scan: (triangle, scan).
    pub scans: Vec<(usize, TriangleScan)>,
    /// This mode's final image, row by row.
    pub image: Vec<Option<[f64; 3]>>,
    /// The triangle shown at each pixel.
    pub owner: Vec<Option<usize>>,
    /// Gouraud's final image minus Phong's.
    pub difference: Vec<Option<[f64; 3]>>,
    /// The inspected pixel.
    pub inspection: Inspection,
    /// The number of steps the run takes.
    pub total_steps: usize,
}

/// The pieces the colour of a pixel needs.
struct Shader<'a> {
    input: &'a Prepared,
    face_light: &'a [Lighting],
}

impl Shader<'_> {
    /// The model at the pixel centre `(x + 0.5, y + 0.5, z)` with the interpolated normal
    /// (`values[1..4]`, any length: the model normalizes it).
    fn phong(&self, x: usize, y: usize, values: Values) -> Lighting {
        let input = self.input;
        let point = [x as f64 + 0.5, y as f64 + 0.5, values[0]];
        evaluate(
            point,
            [values[1], values[2], values[3]],
            input.viewer,
            input.ambient,
            &input.material,
            &[input.light],
            input.specular,
        )
    }

    /// The intensity `mode` writes at pixel `(x, y)` of `triangle` with the interpolated values.
    fn colour(&self, mode: Mode, triangle: usize, x: usize, y: usize, values: Values) -> [f64; 3] {
        match mode {
            Mode::Flat => self
                .face_light
                .get(triangle)
                .map_or([0.0; 3], |lit| lit.intensity),
            Mode::Gouraud => [values[1], values[2], values[3]],
            Mode::Phong => self.phong(x, y, values).intensity,
        }
    }
}

/// A final image, drawn without steps.
struct Render<'a> {
    shader: &'a Shader<'a>,
    mode: Mode,
    scans: &'a [(usize, TriangleScan)],
    width: usize,
    triangle: usize,
    image: Vec<Option<[f64; 3]>>,
    owner: Vec<Option<usize>>,
}

impl ScanVisitor for Render<'_> {
    fn triangle(&mut self, index: usize, _: &TriangleScan) {
        self.triangle = self.scans.get(index).map_or(0, |(t, _)| *t);
    }
    fn scanline(&mut self, _: i64, _: &[Crossing; 2]) {}
    fn crossing(&mut self, _: usize, _: &[Crossing; 2], _: &Range<i64>) {}
    fn pixel(&mut self, visit: &PixelVisit) {
        if visit.nearer {
            let at = visit.y * self.width + visit.x;
            let colour =
                self.shader
                    .colour(self.mode, self.triangle, visit.x, visit.y, visit.values);
            self.image[at] = Some(colour);
            self.owner[at] = Some(self.triangle);
        }
    }
}

/// The barycentric weights of the image point `(px, py)` in the projection of `corners`: ratios
/// of the signed areas of the sub-triangles.
pub(super) fn barycentric(corners: [[f64; 3]; 3], px: f64, py: f64) -> [f64; 3] {
    let area = |a: [f64; 3], b: [f64; 3], cx: f64, cy: f64| {
        (b[0] - a[0]) * (cy - a[1]) - (b[1] - a[1]) * (cx - a[0])
    };
    let [a, b, c] = corners;
    let whole = area(a, b, c[0], c[1]);
    if whole == 0.0 {
        return [1.0 / 3.0; 3];
    }
    [
        area(b, c, px, py) / whole,
        area(c, a, px, py) / whole,
        area(a, b, px, py) / whole,
    ]
}

impl Fixed {
    /// Computes everything for `mode` on the validated input.
    pub fn new(mode: Mode, input: Prepared) -> Self {
        let face_normals: Vec<[f64; 3]> = input
            .triangles
            .iter()
            .map(|t| face_normal(&input.vertices, *t))
            .collect();
        // N_T · R with R = (0, 0, 1): negative turns towards the viewer.
        let front = face_normals.iter().map(|n| n[2] < 0.0).collect();
        let normals = vertex_normals(
            &input.vertices,
            &input.triangles,
            &face_normals,
            input.normals,
        );
        let light = |point: [f64; 3], normal: [f64; 3]| {
            evaluate(
                point,
                normal,
                input.viewer,
                input.ambient,
                &input.material,
                &[input.light],
                input.specular,
            )
        };
        let vertex_light = input
            .vertices
            .iter()
            .zip(&normals)
            .map(|(v, n)| light(*v, n.normal))
            .collect();
        let centroids: Vec<[f64; 3]> = input
            .triangles
            .iter()
            .map(|t| {
                let sum = add(
                    add(input.vertices[t[0]], input.vertices[t[1]]),
                    input.vertices[t[2]],
                );
                scale(1.0 / 3.0, sum)
            })
            .collect();
        let face_light = centroids
            .iter()
            .zip(&face_normals)
            .map(|(c, n)| light(*c, *n))
            .collect();
        let mut fixed = Self {
            mode,
            input,
            face_normals,
            front,
            normals,
            vertex_light,
            centroids,
            face_light,
            scans: Vec::new(),
            image: Vec::new(),
            owner: Vec::new(),
            difference: Vec::new(),
            inspection: Inspection {
                pixel: [0, 0],
                chosen: false,
                triangle: None,
                rows: Vec::new(),
            },
            total_steps: 0,
        };
        fixed.scans = fixed.scans_for(mode);
        let (image, owner) = fixed.render(mode);
        let other = |m: Mode| {
            if m == mode {
                image.clone()
            } else {
                fixed.render(m).0
            }
        };
        let (gouraud, phong) = (other(Mode::Gouraud), other(Mode::Phong));
        fixed.difference = gouraud
            .iter()
            .zip(&phong)
            .map(|(g, p)| g.zip(*p).map(|(g, p)| sub(g, p)))
            .collect();
        fixed.image = image;
        fixed.owner = owner;
        fixed.inspection = fixed.inspect();
        fixed.total_steps = fixed.count_steps();
        fixed
    }

    /// The corner values `mode` interpolates: z and the intensity (Gouraud) or normal (Phong).
    fn corner(&self, mode: Mode, vertex: usize) -> Corner {
        let [x, y, z] = self.input.vertices[vertex];
        let [a, b, c] = match mode {
            Mode::Flat => [0.0; 3],
            Mode::Gouraud => self.vertex_light[vertex].intensity,
            Mode::Phong => self.normals[vertex].normal,
        };
        Corner {
            vertex,
            x,
            y,
            values: [z, a, b, c],
        }
    }

    /// The front triangles prepared for `mode`'s scan.
    fn scans_for(&self, mode: Mode) -> Vec<(usize, TriangleScan)> {
        self.input
            .triangles
            .iter()
            .enumerate()
            .filter(|(index, _)| self.front[*index])
            .map(|(index, t)| {
                let corners = t.map(|v| self.corner(mode, v));
                (index, TriangleScan::new(corners, self.input.height))
            })
            .collect()
    }

    fn shader(&self) -> Shader<'_> {
        Shader {
            input: &self.input,
            face_light: &self.face_light,
        }
    }

    /// The intensity `self.mode` writes at a pixel of `triangle`.
    pub fn colour(&self, triangle: usize, x: usize, y: usize, values: Values) -> [f64; 3] {
        self.shader().colour(self.mode, triangle, x, y, values)
    }

    /// The model at a pixel centre with the interpolated normal in `values` (Phong).
    pub fn phong(&self, x: usize, y: usize, values: Values) -> Lighting {
        self.shader().phong(x, y, values)
    }

    /// `mode`'s final image and the triangle at each pixel.
    fn render(&self, mode: Mode) -> (Vec<Option<[f64; 3]>>, Vec<Option<usize>>) {
        let scans = if mode == self.mode {
            self.scans.clone()
        } else {
            self.scans_for(mode)
        };
        let (width, height) = (self.input.width, self.input.height);
        let shader = self.shader();
        let triangles: Vec<TriangleScan> = scans.iter().map(|(_, s)| s.clone()).collect();
        let mut render = Render {
            shader: &shader,
            mode,
            scans: &scans,
            width,
            triangle: 0,
            image: vec![None; width * height],
            owner: vec![None; width * height],
        };
        scan_mesh(&triangles, width, height, &mut render);
        (render.image, render.owner)
    }

    /// The triangles of the scan, without their indices.
    pub fn triangle_scans(&self) -> Vec<TriangleScan> {
        self.scans.iter().map(|(_, s)| s.clone()).collect()
    }

    /// Steps: one per face, the vertex normals (one per vertex, or one for flat shading), the
    /// model (per vertex for Gouraud, per front face for flat), the scan, and the end.
    fn count_steps(&self) -> usize {
        let (vertices, faces) = (self.input.vertices.len(), self.input.triangles.len());
        let fronts = self.front.iter().filter(|f| **f).count();
        let (normals, lights) = match self.mode {
            Mode::Flat => (1, fronts),
            Mode::Gouraud => (vertices, vertices),
            Mode::Phong => (vertices, 0),
        };
        let mut count = StepCount::default();
        scan_mesh(
            &self.triangle_scans(),
            self.input.width,
            self.input.height,
            &mut count,
        );
        faces + normals + lights + count.0 + 1
    }

    /// The inspected pixel: the input's, or the covered pixel where Gouraud and Phong differ most.
    fn inspect(&self) -> Inspection {
        let width = self.input.width;
        let (pixel, chosen) = if let Some(pixel) = self.input.inspect {
            (pixel, true)
        } else {
            {
                let mut best: Option<(f64, usize)> = None;
                for (at, difference) in self.difference.iter().enumerate() {
                    if let Some(d) = difference {
                        let size = (d[0].abs() + d[1].abs() + d[2].abs()) / 3.0;
                        if best.is_none_or(|(b, _)| size > b) {
                            best = Some((size, at));
                        }
                    }
                }
                let at = best.map_or(0, |(_, at)| at);
                ([at % width.max(1), at / width.max(1)], false)
            }
        };
        let at = pixel[1] * width + pixel[0];
        let triangle = self.owner.get(at).copied().flatten();
        let rows = triangle.map_or_else(
            || {
                vec![vec![
                    "no front triangle covers it".to_owned(),
                    "-".to_owned(),
                ]]
            },
            |t| self.inspection_rows(pixel, t, self.image.get(at).copied().flatten()),
        );
        Inspection {
            pixel,
            chosen,
            triangle,
            rows,
        }
    }

    fn inspection_rows(
        &self,
        [px, py]: [usize; 2],
        t: usize,
        written: Option<[f64; 3]>,
    ) -> Vec<Vec<String>> {
        let row = |term: &str, value: String| vec![term.to_owned(), value];
        let input = &self.input;
        let triangle = input.triangles[t];
        let corners = triangle.map(|v| input.vertices[v]);
        let (cx, cy) = (px as f64 + 0.5, py as f64 + 0.5);
        let w = barycentric(corners, cx, cy);
        let z = w[0] * corners[0][2] + w[1] * corners[1][2] + w[2] * corners[2][2];
        let names = triangle.map(vertex_name);
        let mut rows = vec![
            row("pixel centre", format!("({}, {})", num(cx), num(cy))),
            row("triangle", triangle_text(t, triangle)),
            row(
                "weights w",
                format!("{} for {}, {}, {}", v3(w), names[0], names[1], names[2]),
            ),
            row("P = Σ w V", v3([cx, cy, z])),
        ];
        let point = [cx, cy, z];
        let interpolated_normal = (0..3).fold([0.0; 3], |sum, k| {
            add(sum, scale(w[k], self.normals[triangle[k]].normal))
        });
        let phong = evaluate(
            point,
            interpolated_normal,
            input.viewer,
            input.ambient,
            &input.material,
            &[input.light],
            input.specular,
        );
        let written_text = written.map_or_else(|| "-".to_owned(), v3);
        match self.mode {
            Mode::Flat => {
                let lit = &self.face_light[t];
                rows.push(row("N_T / |N_T|", v3(lit.n)));
                rows.push(row("centroid C", v3(self.centroids[t])));
                rows.push(row("I_T (model at C)", v3(lit.intensity)));
                rows.push(row("image (flat)", written_text));
                let at_pixel = evaluate(
                    point,
                    self.face_normals[t],
                    input.viewer,
                    input.ambient,
                    &input.material,
                    &[input.light],
                    input.specular,
                );
                rows.push(row("— model at P with N_T —", String::new()));
                model_rows(&mut rows, &at_pixel, input.specular);
                rows.push(row(
                    "flat - model at P",
                    v3(sub(lit.intensity, at_pixel.intensity)),
                ));
                rows.push(row("Phong at P", v3(phong.intensity)));
            }
            Mode::Gouraud => {
                let mut sum = [0.0; 3];
                for k in 0..3 {
                    let intensity = self.vertex_light[triangle[k]].intensity;
                    rows.push(row(&format!("I_{}", names[k]), v3(intensity)));
                    sum = add(sum, scale(w[k], intensity));
                }
                rows.push(row("Σ w I_V", v3(sum)));
                rows.push(row("image (Gouraud)", written_text));
                rows.push(row("— model at P (Phong's) —", String::new()));
                rows.push(row("N = Σ w N_V", v3(interpolated_normal)));
                model_rows(&mut rows, &phong, input.specular);
                rows.push(row("Gouraud - model", v3(sub(sum, phong.intensity))));
            }
            Mode::Phong => {
                for k in 0..3 {
                    rows.push(row(
                        &format!("N_{}", names[k]),
                        v3(self.normals[triangle[k]].normal),
                    ));
                }
                rows.push(row("N = Σ w N_V", v3(interpolated_normal)));
                rows.push(row("|N|", num(length(interpolated_normal))));
                model_rows(&mut rows, &phong, input.specular);
                rows.push(row("image (Phong)", written_text));
                let gouraud = (0..3).fold([0.0; 3], |sum, k| {
                    add(sum, scale(w[k], self.vertex_light[triangle[k]].intensity))
                });
                rows.push(row("Gouraud there", v3(gouraud)));
            }
        }
        rows
    }
}

/// The terms of the model at one point, a row each.
pub(super) fn model_rows(rows: &mut Vec<Vec<String>>, lit: &Lighting, specular: Specular) {
    let mut row = |term: &str, value: String| rows.push(vec![term.to_owned(), value]);
    row("N / |N|", v3(lit.n));
    row("V (to the viewer)", v3(lit.v));
    let Some(t) = lit.lights.first() else {
        row("I", v3(lit.intensity));
        return;
    };
    row("L (to the light)", v3(t.l));
    let n_dot_l = if t.behind() {
        format!("{} (light behind: 0)", num(t.n_dot_l_raw))
    } else {
        num(t.n_dot_l_raw)
    };
    row("N · L", n_dot_l);
    match specular {
        Specular::Reflection => {
            row("R = 2N(N·L) - L", v3(t.r));
            row("R · V", num(t.specular_cosine_raw));
            row("(R · V)^n", num(t.specular_power));
        }
        Specular::Halfway => {
            row("H = (L + V) / |L + V|", v3(t.h));
            row("N · H", num(t.specular_cosine_raw));
            row("(N · H)^n", num(t.specular_power));
        }
    }
    row(
        "d_L, f_att",
        format!("{}, {}", num(t.distance), num(t.f_att)),
    );
    if let Some(spot) = t.spot {
        row("spot (-L · L')^p", num(spot.factor));
    }
    row("I_a k_a O_d", v3(lit.ambient));
    row("f_att I_p k_d O_d (N·L)", v3(t.diffuse));
    row("f_att I_p k_s O_s (...)^n", v3(t.specular));
    row("I = sum", v3(lit.intensity));
}
