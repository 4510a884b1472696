//! The filtering stepper: the pyramid or the table built (when the method needs one), then every
//! pixel's footprint and sample, all computed when the stepper is made; a step is a count over the
//! record, and narration, tables and pictures are made for the step shown.

use std::rc::Rc;

use glam::DVec2;
use stepwise_core::{
    Image, Milestone, Panel, Pixels, Plot, Role, Scene, Series, Shape, StepEvent, StepInfo,
    Stepper, Table, VarValue, WorldRect,
};

use super::{FilterInput, FilteredPixel, Filters, Footprint, Line, Method, SKY, Sampled, Scene3};
use crate::color::{num, triple};
use crate::texture::Texels;

/// One step before the pixels: a level of the pyramid or a row of the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Build {
    Level(usize),
    Row(usize),
}

/// Everything the run shows, computed once.
#[derive(Debug)]
struct Record {
    input: FilterInput,
    camera: Scene3,
    filters: Filters,
    builds: Vec<Build>,
    /// Per pixel in the order visited (rows from the top): its footprint and value.
    pixels: Vec<(Option<Footprint>, [f64; 3])>,
    /// The first step of each pixel.
    starts: Vec<usize>,
    total: usize,
    /// Every method's whole image, for the comparison, rows from the bottom.
    comparison: Vec<Vec<[u8; 4]>>,
}

impl Record {
    fn new(input: &FilterInput) -> Self {
        let camera = Scene3::new(input);
        let texels = input.texture.texels();
        let filters = Filters::new(&texels);
        let builds: Vec<Build> = match input.method {
            Method::Mipmap | Method::Trilinear => {
                (1..=filters.pyramid.top()).map(Build::Level).collect()
            }
            Method::Sat => (1..=texels.height).map(Build::Row).collect(),
            Method::Nearest | Method::Bilinear => Vec::new(),
        };
        let [w, h] = input.size;
        let mut pixels = Vec::with_capacity((w * h) as usize);
        let mut starts = Vec::with_capacity((w * h) as usize);
        let mut at = builds.len();
        for order in 0..w * h {
            let [x, y] = [order % w, h - 1 - order / w];
            let footprint = camera.footprint(x, y);
            let value = footprint.map_or(SKY, |f| filters.sample(input.method, &f).0);
            starts.push(at);
            at += if footprint.is_some() { 2 } else { 1 };
            pixels.push((footprint, value));
        }
        let comparison = Method::ALL
            .iter()
            .map(|&method| {
                let mut image = vec![[0u8; 4]; (w * h) as usize];
                for y in 0..h {
                    for x in 0..w {
                        let value = camera
                            .footprint(x, y)
                            .map_or(SKY, |f| filters.sample(method, &f).0);
                        image[(y * w + x) as usize] = rgba(value);
                    }
                }
                image
            })
            .collect();
        Self {
            input: input.clone(),
            camera,
            filters,
            builds,
            pixels,
            starts,
            total: at,
            comparison,
        }
    }

    fn pixel_of(&self, order: usize) -> [u32; 2] {
        let [w, h] = self.input.size;
        let order = u32::try_from(order).unwrap_or(0);
        [order % w, h - 1 - order / w]
    }

    fn order_of(&self, [x, y]: [u32; 2]) -> usize {
        let [w, h] = self.input.size;
        ((h - 1 - y) * w + x) as usize
    }

    /// What step `k` (0-based) does: a build, or a pixel's footprint (false) or sample (true).
    fn locate(&self, k: usize) -> Located {
        if let Some(build) = self.builds.get(k) {
            return Located::Build(*build);
        }
        let order = self
            .starts
            .partition_point(|&start| start <= k)
            .saturating_sub(1);
        let sample = k > self.starts[order];
        Located::Pixel { order, sample }
    }
}

#[derive(Debug, Clone, Copy)]
enum Located {
    Build(Build),
    Pixel { order: usize, sample: bool },
}

use crate::texture::rgba_bytes as rgba;

/// Steps over the record.
#[derive(Debug, Clone)]
pub struct FilterStepper {
    record: Rc<Record>,
    done: usize,
}

impl FilterStepper {
    /// The stepper at step 0, its record computed.
    pub fn new(input: &FilterInput) -> Self {
        Self {
            record: Rc::new(Record::new(input)),
            done: 0,
        }
    }

    /// The step that shows pixel `pixel`'s footprint.
    pub fn footprint_step(&self, pixel: [u32; 2]) -> usize {
        let order = self.record.order_of(pixel);
        self.record.starts.get(order).map_or(0, |start| start + 1)
    }

    fn at(&self) -> Option<Located> {
        Some(self.record.locate(self.done.checked_sub(1)?))
    }

    /// The pixel the step is at, with whether its sample is taken.
    fn current(&self) -> Option<(usize, bool)> {
        match self.at()? {
            Located::Pixel { order, sample } => Some((order, sample)),
            Located::Build(_) => None,
        }
    }
}

impl Stepper for FilterStepper {
    type Item = FilteredPixel;

    fn step(&mut self, out: &mut Vec<FilteredPixel>) -> Option<StepEvent> {
        if self.done >= self.record.total {
            return None;
        }
        self.done += 1;
        let record = &self.record;
        let event = match self.at()? {
            Located::Build(Build::Level(_)) => StepEvent::new(Line::BuildLevel, Milestone::Phase),
            Located::Build(Build::Row(_)) => StepEvent::new(Line::BuildSat, Milestone::Line),
            Located::Pixel { order, sample } => {
                let (footprint, value) = record.pixels[order];
                if footprint.is_some() && !sample {
                    StepEvent::new(Line::Footprint, Milestone::Line)
                } else {
                    let [x, y] = record.pixel_of(order);
                    out.push(FilteredPixel {
                        x,
                        y,
                        value,
                        lambda: footprint.map(|f| f.lambda),
                    });
                    let line = if footprint.is_some() {
                        record.input.method.line()
                    } else {
                        Line::Sky
                    };
                    let last_of_row = (order + 1) % record.input.size[0] as usize == 0;
                    StepEvent::new(
                        line,
                        if last_of_row {
                            Milestone::Phase
                        } else {
                            Milestone::Write
                        },
                    )
                }
            }
        };
        Some(event)
    }

    fn info(&self) -> StepInfo {
        let record = &self.record;
        let input = &record.input;
        let Some(located) = self.at() else {
            return StepInfo::new(format!(
                "A plane textured with {} runs from under the camera to the horizon; the camera \
                 looks down by {}° and takes a {} x {} image. Near the camera a pixel covers less \
                 than a texel; towards the horizon it covers many, and one sample per pixel picks \
                 among them at random: the image aliases (moiré). Method: {}.",
                input.texture.describe(),
                num(input.tilt),
                input.size[0],
                input.size[1],
                input.method.name()
            ))
            .var("pixel", "-".to_owned());
        };
        match located {
            Located::Build(Build::Level(level)) => {
                let texels = &record.filters.pyramid.levels[level];
                let [across, up] = record.filters.pyramid.span(level).map(num);
                StepInfo::new(format!(
                    "Mip level {level}: {} x {} texels, each the mean of the 2 x 2 texels of level \
                     {} under it (of those left, where a side is odd or has shrunk to 1). A texel \
                     of this level stands for {across} x {up} texels of the texture, about 2^{level} \
                     each way, so a pixel that covers ρ texels reads level log2 ρ.",
                    texels.width,
                    texels.height,
                    level - 1
                ))
                .var("level", VarValue::Text(level.to_string()))
            }
            Located::Build(Build::Row(row)) => StepInfo::new(format!(
                "Summed-area table, row {row}: S(i, {row}) adds the texel t(i - 1, {}) to the sums \
                 left of it and below it and takes off what both counted. Once the table is \
                 built, any box of texels sums with four lookups, however large it is.",
                row - 1
            ))
            .var("row", VarValue::Text(row.to_string())),
            Located::Pixel { order, sample } => self.pixel_info(order, sample),
        }
    }

    fn tables(&self) -> Vec<Table> {
        let Some((order, true)) = self.current() else {
            return Vec::new();
        };
        let (Some(footprint), _) = self.record.pixels[order] else {
            return Vec::new();
        };
        let (_, sampled) = self
            .record
            .filters
            .sample(self.record.input.method, &footprint);
        let rows = match sampled {
            Sampled::Nearest([i, j]) => vec![vec![format!("({i}, {j})"), "1".to_owned()]],
            Sampled::Bilinear { taps, .. } | Sampled::Trilinear { taps, .. } => taps
                .iter()
                .map(|t| vec![format!("({}, {})", t.texel[0], t.texel[1]), num(t.weight)])
                .collect(),
            Sampled::Sat { bounds, lookups } => {
                let [x0, y0, x1, y1] = bounds;
                [
                    (format!("+S({x1}, {y1})"), lookups[0]),
                    (format!("-S({x0}, {y1})"), lookups[1]),
                    (format!("-S({x1}, {y0})"), lookups[2]),
                    (format!("+S({x0}, {y0})"), lookups[3]),
                ]
                .into_iter()
                .map(|(name, value)| vec![name, triple(value)])
                .collect()
            }
        };
        vec![Table {
            title: "the texels sampled".to_owned(),
            columns: vec!["texel or lookup", "weight or sum"],
            rows,
            highlight: None,
        }]
    }

    fn scene(&self, items: &[FilteredPixel]) -> Scene {
        let record = &self.record;
        let [w, h] = record.input.size.map(|s| s as usize);
        let mut image = vec![[0u8; 4]; w * h];
        for pixel in items {
            if let Some(slot) = image.get_mut(pixel.y as usize * w + pixel.x as usize) {
                *slot = rgba(pixel.value);
            }
        }
        let mut scene = Scene::new(crate::ray::cast::image_view(w, h))
            .titled(format!("{} (click a pixel)", record.input.method.name()));
        scene.push(Shape::Image(Image::new(
            DVec2::ZERO,
            w,
            h,
            Pixels::Colors(image),
        )));
        if let Some((order, _)) = self.current() {
            let [x, y] = record.pixel_of(order).map(f64::from);
            let corners = [
                (-0.5, -0.5),
                (0.5, -0.5),
                (0.5, 0.5),
                (-0.5, 0.5),
                (-0.5, -0.5),
            ];
            scene.push(Shape::Polyline {
                points: corners
                    .iter()
                    .map(|(dx, dy)| DVec2::new(x + dx, y + dy))
                    .collect(),
                role: Role::Current,
                dashed: false,
            });
        }
        scene.add_panel(Panel::Scene(Box::new(self.texture_panel())));
        scene.add_panel(Panel::Scene(Box::new(self.comparison())));
        scene.add_panel(Panel::Scene(Box::new(self.lambda_map())));
        if let Some(plot) = self.column_plot() {
            scene.add_panel(Panel::Plot(plot));
        }
        scene
    }
}

impl FilterStepper {
    #[allow(
        clippy::too_many_lines,
        reason = "one narration per kind of sample, in the listing's order"
    )]
    fn pixel_info(&self, order: usize, sample: bool) -> StepInfo {
        let record = &self.record;
        let [x, y] = record.pixel_of(order);
        let (footprint, value) = record.pixels[order];
        let Some(f) = footprint else {
            return StepInfo::new(format!(
                "Pixel ({x}, {y}): its ray passes above the horizon and never meets the plane; \
                 it shows the sky."
            ))
            .var("pixel", VarValue::Text(format!("({x}, {y})")));
        };
        let [across, up] = record.camera.texels.map(|n| n as f64);
        let (u, v) = (f.texel[0] / across, f.texel[1] / up);
        let rho_text = if f.rho.is_finite() {
            num(f.rho)
        } else {
            "∞".to_owned()
        };
        let lambda_text = if f.lambda.is_finite() {
            num(f.lambda)
        } else {
            "∞".to_owned()
        };
        let info = |narration: String| {
            StepInfo::new(narration)
                .var("pixel", VarValue::Text(format!("({x}, {y})")))
                .var(
                    "P (x, z)",
                    VarValue::Text(format!("({}, {})", num(f.hit[0]), num(f.hit[1]))),
                )
                .var(
                    "(u, v)",
                    VarValue::Text(format!("({}, {})", num(u), num(v))),
                )
                .var("w (depth)", f.depth)
                .var("ρ", VarValue::Text(rho_text.clone()))
                .var("λ", VarValue::Text(lambda_text.clone()))
        };
        if !sample {
            let shape = f.jacobian.map_or_else(
                || {
                    "Half a pixel further up, the ray passes the horizon: the footprint reaches \
                     to infinity (ρ = ∞)."
                        .to_owned()
                },
                |[ex, ey]| {
                    format!(
                        "A step of one pixel to the right moves (u, v) by ({}, {}) texels, one up \
                         by ({}, {}): the pixel's circle becomes an ellipse {} texels across at \
                         most.",
                        num(ex[0]),
                        num(ex[1]),
                        num(ey[0]),
                        num(ey[1]),
                        rho_text
                    )
                },
            );
            let verdict = if f.rho < 1.0 {
                "ρ < 1: the pixel is smaller than a texel (magnification); one sample is enough, \
                 bilinear keeps the texel edges from showing blocks."
            } else if f.rho < 2.0 {
                "ρ is between 1 and 2 texels: one sample misses part of the footprint."
            } else {
                "ρ ≥ 2: the pixel covers several texels, one sample picks among them (aliasing \
                 when the pattern is finer than the pixels)."
            };
            return info(format!(
                "Pixel ({x}, {y}): its ray meets the plane at ({}, {}) at depth w = {}, the \
                 texture point (u, v) = ({}, {}) (the texture repeats every {} units). {shape} ρ = \
                 {rho_text}, λ = log2 ρ = {lambda_text}. {verdict}",
                num(f.hit[0]),
                num(f.hit[1]),
                num(f.depth),
                num(u),
                num(v),
                num(super::TILE),
            ));
        }
        let (_, sampled) = record.filters.sample(record.input.method, &f);
        let how = match sampled {
            Sampled::Nearest([i, j]) => {
                format!("The texel under the centre, ({i}, {j}), whatever else the pixel covers.")
            }
            Sampled::Bilinear { level: 0, .. } => {
                "The four texels around (u, v), weighted by how near their centres are (see the \
                 table)."
                    .to_owned()
            }
            Sampled::Bilinear { level, .. } => {
                let level_texels = &record.filters.pyramid.levels[level];
                let [across, up] = record.filters.pyramid.span(level).map(num);
                format!(
                    "λ = {lambda_text} rounds to level d = {level} ({} x {} texels, each the mean \
                     of {across} x {up} texels); bilinear in it.",
                    level_texels.width, level_texels.height,
                )
            }
            Sampled::Trilinear { .. } if f.lambda <= 0.0 => format!(
                "λ = {lambda_text} ≤ 0: the pixel is smaller than a texel, so λ is clamped to 0 \
                 and only level 0 is read, bilinear."
            ),
            Sampled::Trilinear {
                level,
                weight,
                values,
                ..
            } => format!(
                "λ = {lambda_text} lies between levels {level} and {}: bilinear in each gives {} \
                 and {}, blended {} : {} (the weight f = λ - ⌊λ⌋ = {}), so that the blur grows \
                 smoothly with the distance instead of in steps.",
                level + 1,
                triple(values[0]),
                triple(values[1]),
                num(1.0 - weight),
                num(weight),
                num(weight)
            ),
            Sampled::Sat { bounds, .. } => {
                let [x0, y0, x1, y1] = bounds;
                format!(
                    "The footprint's bounding box of texels [{x0}, {x1}) x [{y0}, {y1}) ({}): its \
                     sum is S(x1, y1) - S(x0, y1) - S(x1, y0) + S(x0, y0), four lookups in the \
                     table (the texture repeated), divided by its area. A box over-blurs a long \
                     thin ellipse, since it takes in much that lies outside the ellipse.",
                    crate::transform::counted(
                        usize::try_from((x1 - x0) * (y1 - y0)).unwrap_or(0),
                        "texel",
                        "texels"
                    )
                )
            }
        };
        info(format!(
            "Pixel ({x}, {y}) by {}: {how} Its value is {}.",
            record.input.method.name(),
            triple(value)
        ))
        .var("value", VarValue::Text(triple(value)))
    }

    /// The texture (at the level read) with the current pixel's footprint ellipse and the texels
    /// it takes.
    fn texture_panel(&self) -> Scene {
        let record = &self.record;
        let current = self
            .current()
            .and_then(|(order, sample)| record.pixels[order].0.map(|f| (f, sample)));
        let Some((f, sample)) = current else {
            return record.filters.pyramid.levels[0].panel("the texture (level 0)");
        };
        let (_, sampled) = record.filters.sample(record.input.method, &f);
        let level = match sampled {
            Sampled::Bilinear { level, .. } | Sampled::Trilinear { level, .. } if sample => level,
            _ => 0,
        };
        let texels = &record.filters.pyramid.levels[level];
        // Texture texels per texel of the level, each way (2^level while the sides halve evenly).
        let [across, up] = record.filters.pyramid.span(level);
        let mut scene = texels.panel(&format!(
            "the footprint in texture space (level {level}, {} x {})",
            texels.width, texels.height
        ));
        // The footprint's centre, wrapped into the texture shown, in the level's texels.
        let (w, h) = (texels.width as f64, texels.height as f64);
        let centre = DVec2::new(
            (f.texel[0] / across).rem_euclid(w) - 0.5,
            (f.texel[1] / up).rem_euclid(h) - 0.5,
        );
        if let Some([ex, ey]) = f.jacobian {
            let span = DVec2::new(across, up);
            let (ex, ey) = (DVec2::from(ex) / span, DVec2::from(ey) / span);
            let ellipse = (0..=48)
                .map(|k| {
                    let a = f64::from(k) * std::f64::consts::TAU / 48.0;
                    centre + (ex * a.cos() + ey * a.sin()) * 0.5
                })
                .collect();
            scene.push(Shape::Polyline {
                points: ellipse,
                role: Role::Current,
                dashed: false,
            });
        }
        scene.point(centre, "(u, v)", Role::Current);
        if sample {
            match sampled {
                Sampled::Nearest(texel) => Texels::texel_outline(&mut scene, texel, Role::Chosen),
                Sampled::Bilinear { taps, .. } | Sampled::Trilinear { taps, .. } => {
                    for tap in taps.iter().filter(|t| t.weight > 0.0) {
                        Texels::texel_outline(&mut scene, tap.texel, Role::Chosen);
                    }
                }
                Sampled::Sat { bounds, .. } => {
                    let [x0, y0, x1, y1] = bounds;
                    let shift =
                        DVec2::new(centre.x + 0.5 - f.texel[0], centre.y + 0.5 - f.texel[1]);
                    let corner =
                        |x: i64, y: i64| DVec2::new(x as f64, y as f64) + shift - DVec2::splat(0.5);
                    scene.push(Shape::Polyline {
                        points: vec![
                            corner(x0, y0),
                            corner(x1, y0),
                            corner(x1, y1),
                            corner(x0, y1),
                            corner(x0, y0),
                        ],
                        role: Role::Chosen,
                        dashed: false,
                    });
                }
            }
        }
        scene
    }

    /// Every method's image side by side.
    fn comparison(&self) -> Scene {
        let record = &self.record;
        let [w, h] = record.input.size.map(|s| s as usize);
        let gap = (w as f64 * 0.08).max(2.0);
        let columns = 3;
        let rows = Method::ALL.len().div_ceil(columns);
        let cell = DVec2::new(w as f64 + gap, h as f64 + gap * 3.5);
        let mut scene = Scene::new(WorldRect::from_corners(
            DVec2::new(-0.5 - gap, -0.5 - gap),
            DVec2::new(columns as f64 * cell.x, rows as f64 * cell.y),
        ))
        .titled("the methods side by side");
        for (k, (method, pixels)) in Method::ALL.iter().zip(&record.comparison).enumerate() {
            let column = (k % columns) as f64;
            let row = (rows - 1 - k / columns) as f64;
            let origin = DVec2::new(column * cell.x, row * cell.y);
            scene.push(Shape::Image(Image::new(
                origin,
                w,
                h,
                Pixels::Colors(pixels.clone()),
            )));
            scene.text(
                origin + DVec2::new(w as f64 / 2.0 - 0.5, h as f64 + gap * 0.6),
                method.name(),
                stepwise_core::Anchor::Center,
                if *method == record.input.method {
                    Role::Current
                } else {
                    Role::Label
                },
            );
        }
        scene
    }

    /// λ per pixel as shades: how many texels a pixel covers, on a log scale.
    fn lambda_map(&self) -> Scene {
        let record = &self.record;
        let [w, h] = record.input.size.map(|s| s as usize);
        let top = record.filters.pyramid.top() as f64;
        let mut values = vec![f32::NAN; w * h];
        for (order, (footprint, _)) in record.pixels.iter().enumerate() {
            if let Some(f) = footprint {
                let [x, y] = record.pixel_of(order);
                #[allow(clippy::cast_possible_truncation, reason = "a shade 0 to 1")]
                let shade = (f.lambda.clamp(0.0, top) / top.max(1.0)) as f32;
                values[y as usize * w + x as usize] = shade;
            }
        }
        let mut scene = Scene::new(crate::ray::cast::image_view(w, h)).titled(format!(
            "λ = log2 ρ, 0 (light) to {} (dark): the mip level each pixel needs",
            record.filters.pyramid.top()
        ));
        scene.push(Shape::Image(Image::new(
            DVec2::ZERO,
            w,
            h,
            Pixels::Shades {
                role: Role::Chosen,
                values,
            },
        )));
        scene
    }

    /// Along the current pixel's column: v as the perspective gives it, and as affine
    /// interpolation between the column's ends would (beyond the script).
    fn column_plot(&self) -> Option<Plot> {
        let record = &self.record;
        let (order, _) = self.current()?;
        let [x, _] = record.pixel_of(order);
        let up = record.camera.texels[1] as f64;
        let column: Vec<(f64, f64, f64)> = (0..record.input.size[1])
            .filter_map(|y| {
                let f = record.camera.footprint(x, y)?;
                Some((f64::from(y), f.texel[1] / up, f.depth))
            })
            .collect();
        let (&(y0, v0, w0), &(y1, v1, w1)) = (column.first()?, column.last()?);
        if y1 <= y0 {
            return None;
        }
        let mut affine = Vec::new();
        let mut correct = Vec::new();
        let mut exact = Vec::new();
        for &(y, v, _) in &column {
            let t = (y - y0) / (y1 - y0);
            affine.push([y, v0 + t * (v1 - v0)]);
            // u/w and 1/w are linear in screen space; their ratio is the true v.
            let over_w = (1.0 - t) * v0 / w0 + t * v1 / w1;
            let one_over_w = (1.0 - t) / w0 + t / w1;
            correct.push([y, over_w / one_over_w]);
            exact.push([y, v]);
        }
        Some(Plot {
            title: format!("v along column {x}: affine vs perspective-correct (beyond the script)"),
            x_label: "pixel row y".to_owned(),
            y_label: "v".to_owned(),
            series: vec![
                Series {
                    name: "affine: v interpolated".to_owned(),
                    points: affine,
                    role: Role::Negative,
                    filled: false,
                    dashed: false,
                },
                Series {
                    name: "v/w and 1/w interpolated".to_owned(),
                    points: correct,
                    role: Role::Chosen,
                    filled: false,
                    dashed: false,
                },
                Series {
                    name: "the ray's v".to_owned(),
                    points: exact,
                    role: Role::Guide,
                    filled: false,
                    dashed: true,
                },
            ],
        })
    }
}
