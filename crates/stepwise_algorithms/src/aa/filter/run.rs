//! The listing, the state after each step (how far the run has got over a study made once), the
//! narration, the kernel's table and the pictures: the 1D filters and their responses with the
//! bands, then the image with the kernel over the pixel being filtered beside the result.

use std::rc::Rc;
use std::sync::Arc;

use glam::DVec2;
use stepwise_core::{
    Image, Milestone, Panel, Pixels, Plot, Role, Scene, Series, Shape, StepInfo, Table, VarValue,
};

use super::{
    Bands, CUT_OFF, FilterInput, Kernel, MAX_FREQUENCY, PASS, STOP, Sampled, bands, bspline,
    filtered_at, gaussian, image_of, low_pass, sinc, spectrum, widened,
};
use crate::color::num;
use crate::texture::{Texels, channel_byte};
use crate::trace::{Recorder, Snapshot, TraceStepper};

stepwise_core::listing! {
    /// The lines of the filters and the kernel.
    pub enum Line {
        /// The box.
        Box => "g1(x) = 1 for |x| ≤ 1/2, else 0   <->   G1(f) = sinc f   -- (11.26)",
        /// One more convolution.
        Widen => "g_n = g_(n-1) * g1   <->   G_n(f) = sinc^n f   -- (11.27)",
        /// The Gaussian of the same variance.
        Gauss => "Gauss, σ² = n/12 as g_n's: g(x) = e^(-x²/2σ²) / (σ√(2π))   <->   e^(-2π²σ² f²)   -- (11.28)",
        /// The ideal low pass.
        LowPass => "ideal low pass: 2 f_c sinc(2 f_c x)   <->   1 for |f| ≤ f_c, else 0   -- (11.29)",
        /// The discrete kernel.
        Kernel => "the 7 x 7 kernel w(m, n), m, n = -3 .. 3;   S = Σ w",
        /// A pixel filtered.
        Pixel => "for each pixel (i, j):   h(i, j) = Σ_(m,n) w(m, n) f(i + m, j + n) / S",
        /// The result.
        Return => "return h: the image band-limited, and blurred",
    }
}

/// What is written for good: the filtered image's size, then its pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Written {
    /// The filtered image's size, `[width, height]`.
    Size([usize; 2]),
    /// A filtered pixel's colour, row by row from the bottom.
    Pixel([f64; 3]),
}

/// A 1D filter of the study.
#[derive(Debug, PartialEq)]
pub struct Design {
    /// Its name in the plots.
    pub name: String,
    /// Its impulse response, thinned for drawing.
    pub impulse: Vec<[f64; 2]>,
    /// `|G(f)|` from its samples.
    pub response: Vec<[f64; 2]>,
    /// `|G(f)|` in closed form.
    pub closed: Vec<[f64; 2]>,
    /// Its bands.
    pub bands: Bands,
}

/// Everything the run shows, computed once.
#[derive(Debug, PartialEq)]
pub struct Study {
    /// The B-splines of order 1 ..= n, then the Gaussian and the low pass.
    pub designs: Vec<Design>,
    /// The image filtered.
    pub image: Arc<Texels>,
    /// The factor the image was averaged down by (1: not at all).
    pub factor: usize,
    /// The filtered pixels, row by row from the bottom.
    pub filtered: Vec<[f64; 3]>,
}

/// The state after a step.
#[derive(Debug, Clone, PartialEq)]
pub struct FilterState {
    /// The input.
    pub input: FilterInput,
    /// The whole study.
    pub study: Rc<Study>,
    /// 1D filters shown so far.
    pub designs: usize,
    /// Whether the discrete kernel is shown (the 2D part has begun).
    pub kernel: bool,
    /// Pixels filtered so far.
    pub pixels: usize,
}

impl FilterState {
    fn width(&self) -> usize {
        self.study.image.width
    }

    /// The pixel filtered last.
    fn current(&self) -> Option<[usize; 2]> {
        let width = self.width();
        self.pixels
            .checked_sub(1)
            .map(|index| [index % width, index / width])
    }
}

fn rgb_text(c: [f64; 3]) -> String {
    format!("({}, {}, {})", num(c[0]), num(c[1]), num(c[2]))
}

fn band_text(bands: Bands) -> String {
    let stop = bands.stop_start.map_or_else(
        || format!("none up to f = {}", num(MAX_FREQUENCY)),
        |f| format!("from f = {}", num(f)),
    );
    format!(
        "pass band below f = {}, stop band {stop}",
        num(bands.pass_end)
    )
}

impl Snapshot for FilterState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let text = |s: String| VarValue::Text(s);
        if !self.kernel {
            return match self.designs.checked_sub(1) {
                Some(last) => {
                    let design = &self.study.designs[last];
                    info.var("filter", text(design.name.clone()))
                        .var(
                            "pass band",
                            text(format!("f < {}", num(design.bands.pass_end))),
                        )
                        .var(
                            "stop band",
                            text(
                                design
                                    .bands
                                    .stop_start
                                    .map_or_else(|| "-".to_owned(), |f| format!("f ≥ {}", num(f))),
                            ),
                        )
                }
                None => info.var("filter", text("-".to_owned())),
            };
        }
        let info = info
            .var("kernel", text(self.input.kernel.title().to_owned()))
            .var("S", text(self.input.kernel.sum().to_string()));
        match self.current() {
            Some([i, j]) => {
                let before = self.study.image.values[j * self.width() + i].map(f64::from);
                info.var("pixel", text(format!("({i}, {j})")))
                    .var("f(i, j)", text(rgb_text(before)))
                    .var(
                        "h(i, j)",
                        text(rgb_text(self.study.filtered[self.pixels - 1])),
                    )
            }
            None => info.var("pixel", text("-".to_owned())),
        }
    }

    fn tables(&self) -> Vec<Table> {
        if !self.kernel {
            return Vec::new();
        }
        let kernel = self.input.kernel;
        let rows = kernel
            .weights()
            .iter()
            .enumerate()
            .map(|(row, line)| {
                // Row 0 of the weights is n = -3 (`filtered_at` reads it below the pixel),
                // listed first as the script prints it.
                let mut cells = vec![format!("{}", row as i64 - 3)];
                cells.extend(line.iter().map(u32::to_string));
                cells
            })
            .collect();
        vec![Table {
            title: format!("{} kernel w(m, n), S = {}", kernel.title(), kernel.sum()),
            columns: vec!["n \\ m", "-3", "-2", "-1", "0", "1", "2", "3"],
            rows,
            highlight: Some(3),
        }]
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        if self.kernel {
            image_scene(self)
        } else {
            filters_scene(self)
        }
    }
}

/// The 1D part: no main picture, the impulse responses and the frequency responses as plots.
fn filters_scene(st: &FilterState) -> Scene {
    let mut scene = Scene::default().titled("1D filters");
    let shown = &st.study.designs[..st.designs];
    let roles = |index: usize| Role::Series((index % 8) as u8);
    let impulses = shown
        .iter()
        .enumerate()
        .map(|(index, design)| Series {
            name: design.name.clone(),
            points: design.impulse.clone(),
            role: roles(index),
            filled: false,
            dashed: index + 1 != shown.len(),
        })
        .collect();
    scene.add_panel(Panel::Plot(Plot {
        title: "impulse responses g(x)".to_owned(),
        x_label: "x".to_owned(),
        y_label: "g(x)".to_owned(),
        series: impulses,
    }));
    let mut responses: Vec<Series> = shown
        .iter()
        .enumerate()
        .map(|(index, design)| Series {
            name: format!("|G(f)| of {}", design.name),
            points: design.response.clone(),
            role: roles(index),
            filled: false,
            dashed: index + 1 != shown.len(),
        })
        .collect();
    if let Some(last) = shown.last() {
        responses.push(Series {
            name: "closed form".to_owned(),
            points: last.closed.clone(),
            role: Role::Label,
            filled: false,
            dashed: true,
        });
        let edge = |name: String, f: f64| Series {
            name,
            points: vec![[f, 0.0], [f, 1.05]],
            role: Role::Guide,
            filled: false,
            dashed: true,
        };
        responses.push(edge(
            format!(
                "pass band ends (|G| < {PASS}): {}",
                num(last.bands.pass_end)
            ),
            last.bands.pass_end,
        ));
        if let Some(stop) = last.bands.stop_start {
            responses.push(edge(
                format!("stop band starts (|G| ≤ {STOP}): {}", num(stop)),
                stop,
            ));
        }
    }
    scene.add_panel(Panel::Plot(Plot {
        title: "frequency responses; pass, transition and stop band of the last".to_owned(),
        x_label: "f (cycles per unit)".to_owned(),
        y_label: "|G(f)|".to_owned(),
        series: responses,
    }));
    scene
}

/// The outline of the square `[lo, hi]` in a texel grid (texel (i, j) centred on (i, j)).
fn square(scene: &mut Scene, lo: DVec2, hi: DVec2, role: Role) {
    scene.push(Shape::Polyline {
        points: vec![lo, DVec2::new(hi.x, lo.y), hi, DVec2::new(lo.x, hi.y), lo],
        role,
        dashed: false,
    });
}

/// The 2D part: the image with the kernel over the current pixel, the result so far, and the
/// kernel's response along u.
fn image_scene(st: &FilterState) -> Scene {
    let image = &st.study.image;
    let mut scene = image.panel(&format!(
        "the image ({} x {}), the {} kernel over the pixel",
        image.width,
        image.height,
        st.input.kernel.title()
    ));
    let mut result = image.panel("h: filtered so far");
    result.shapes.clear();
    let colours = (0..image.width * image.height)
        .map(|index| match st.study.filtered.get(index) {
            Some(c) if index < st.pixels => {
                let [r, g, b] = c.map(|v| channel_byte(v as f32));
                [r, g, b, 255]
            }
            _ => [0, 0, 0, 0],
        })
        .collect();
    result.push(Shape::Image(Image::new(
        DVec2::ZERO,
        image.width,
        image.height,
        Pixels::Colors(colours),
    )));
    let (w, h) = (image.width as f64, image.height as f64);
    square(
        &mut result,
        DVec2::splat(-0.5),
        DVec2::new(w - 0.5, h - 0.5),
        Role::Label,
    );
    if let Some([i, j]) = st.current() {
        let centre = DVec2::new(i as f64, j as f64);
        square(
            &mut scene,
            centre - DVec2::splat(3.5),
            centre + DVec2::splat(3.5),
            Role::Chosen,
        );
        square(
            &mut scene,
            centre - DVec2::splat(0.5),
            centre + DVec2::splat(0.5),
            Role::Chosen,
        );
        square(
            &mut result,
            centre - DVec2::splat(0.5),
            centre + DVec2::splat(0.5),
            Role::Chosen,
        );
    }
    scene.add_panel(Panel::Scene(Box::new(result)));
    let kernel = st.input.kernel;
    let along_u: Vec<[f64; 2]> = (0..=100)
        .map(|m| {
            let f = f64::from(m) * 0.005;
            [f, kernel.response(f)]
        })
        .collect();
    scene.add_panel(Panel::Plot(Plot {
        title: format!(
            "the {} kernel's response along u, up to the Nyquist frequency",
            kernel.title()
        ),
        x_label: "f (cycles per pixel)".to_owned(),
        y_label: "H(f)".to_owned(),
        series: vec![Series {
            name: format!("{} 7 x 7", kernel.title()),
            points: along_u,
            role: Role::Series(0),
            filled: false,
            dashed: false,
        }],
    }));
    scene
}

/// Every fourth sample: enough for a smooth curve.
const STRIDE: usize = 4;

fn design(name: String, g: &Sampled, closed: impl Fn(f64) -> f64) -> Design {
    let response = spectrum(g);
    // A zero half a sample beyond each end, so that the box is drawn with its edges.
    let mut impulse = vec![[g.first - super::DX / 2.0, 0.0]];
    impulse.extend(g.points(STRIDE));
    impulse.push([g.x(g.values.len().saturating_sub(1)) + super::DX / 2.0, 0.0]);
    Design {
        name,
        impulse,
        closed: response
            .iter()
            .map(|&[f, _]| [f, closed(f).abs()])
            .collect(),
        bands: bands(&response),
        response,
    }
}

/// The study: the filters, the image and its filtered pixels.
fn study(input: &FilterInput) -> Study {
    let n = input.order;
    let mut designs = Vec::new();
    let mut g = bspline(1);
    for order in 1..=n {
        if order > 1 {
            g = widened(&g);
        }
        designs.push(design(format!("B-spline g{order}"), &g, |f| {
            sinc(f).powi(order as i32)
        }));
    }
    let variance = f64::from(n) / 12.0;
    let reach = (f64::from(n) / 2.0 + 1.0).max(2.0);
    designs.push(design(
        format!("Gauss σ² = {}", num(variance)),
        &gaussian(variance, reach),
        |f| (-2.0 * std::f64::consts::PI.powi(2) * variance * f * f).exp(),
    ));
    designs.push(design(
        format!("low pass f_c = {}", num(CUT_OFF)),
        &low_pass(),
        |f| if f <= CUT_OFF { 1.0 } else { 0.0 },
    ));
    let (image, factor) = image_of(&input.texture);
    let filtered = (0..image.height)
        .flat_map(|j| (0..image.width).map(move |i| [i, j]))
        .map(|[i, j]| filtered_at(&image, input.kernel, i, j))
        .collect();
    Study {
        designs,
        image,
        factor,
        filtered,
    }
}

/// The mean difference between horizontal neighbours (the mean of the channels): how much of
/// the image is edges, the highest frequencies.
fn edge_energy(values: &[[f64; 3]], width: usize) -> f64 {
    let mut total = 0.0;
    let mut count = 0usize;
    for row in values.chunks(width.max(1)) {
        for pair in row.windows(2) {
            total += (0..3).map(|c| (pair[1][c] - pair[0][c]).abs()).sum::<f64>() / 3.0;
            count += 1;
        }
    }
    total / count.max(1) as f64
}

/// Records the run: a step per 1D filter, the kernel, a step per pixel.
pub fn run(input: &FilterInput) -> TraceStepper<FilterState> {
    let study = Rc::new(study(input));
    let mut st = FilterState {
        input: input.clone(),
        study: Rc::clone(&study),
        designs: 0,
        kernel: false,
        pixels: 0,
    };
    let n = input.order;
    let mut rec = Recorder::new(
        format!(
            "Filters that band-limit an image (11.3.1): the B-splines up to order {n}, the \
             Gaussian and the ideal low pass in both domains, then the {} kernel over {}.",
            input.kernel.title(),
            input.texture.describe()
        ),
        &st,
    );
    for (index, design) in study.designs.iter().enumerate() {
        st.designs = index + 1;
        let (line, what) = design_text(&study, index, n);
        rec.line(line, format!("{what} {}.", band_text(design.bands)), &st);
    }
    st.kernel = true;
    let kernel = input.kernel;
    let [width, height] = [study.image.width, study.image.height];
    let shrunk = if study.factor > 1 {
        format!(
            " (the image averaged down by {} to {width} x {height} first)",
            study.factor
        )
    } else {
        String::new()
    };
    rec.write(
        Line::Kernel,
        Milestone::Write,
        format!(
            "The script's {} kernel, 7 x 7 weights summing to S = {}{}; outside the image the \
             nearest edge pixel is used{shrunk}.",
            kernel.title(),
            kernel.sum(),
            match kernel {
                Kernel::Box => ": every pixel counts the same, the 2D box",
                Kernel::Bilinear =>
                    ": 1 2 3 4 3 2 1 (a box of 4 convolved with itself) times \
                                     itself, the order-2 B-spline in 2D (11.30)",
                Kernel::Gauss => ": not quite a product of two 1D kernels, as printed",
            }
        ),
        &st,
        vec![Written::Size([width, height])],
    );
    for (index, value) in study.filtered.iter().enumerate() {
        st.pixels = index + 1;
        let (i, j) = (index % width, index / width);
        let before = study.image.values[index].map(f64::from);
        rec.write(
            Line::Pixel,
            Milestone::Write,
            format!(
                "Pixel ({i}, {j}): the 49 weights times the pixels under them, divided by {}: \
                 {} becomes {}.",
                kernel.sum(),
                rgb_text(before),
                rgb_text(*value)
            ),
            &st,
            vec![Written::Pixel(*value)],
        );
    }
    let original: Vec<[f64; 3]> = study
        .image
        .values
        .iter()
        .map(|c| c.map(f64::from))
        .collect();
    rec.line(
        Line::Return,
        format!(
            "Filtered: the mean step between neighbouring pixels fell from {} to {}. The highest \
             frequencies are gone, and with them the sharpness of the edges.",
            num(edge_energy(&original, width)),
            num(edge_energy(&study.filtered, width))
        ),
        &st,
    );
    rec.finish()
}

/// The line and the narration of 1D filter `index` of the study: the B-splines, the Gaussian and
/// the low pass.
fn design_text(study: &Study, index: usize, n: u32) -> (Line, String) {
    let order = index as u32 + 1;
    if order == 1 {
        (
            Line::Box,
            "The box g1 and its response sinc f: zeros at whole f, side lobes that fall only \
             as 1/f."
                .to_owned(),
        )
    } else if order <= n {
        (
            Line::Widen,
            format!(
                "g{order} = g{} * g1, spread over |x| ≤ {}: the response is sinc^{order} f, \
                 its side lobes fall as 1/f^{order}.",
                order - 1,
                num(f64::from(order) / 2.0)
            ),
        )
    } else if order == n + 1 {
        (
            Line::Gauss,
            format!(
                "The Gaussian with g{n}'s variance σ² = {}: the B-splines tend to it as n \
                 grows (largest difference from g{n}: {}); its response has no side lobes.",
                num(f64::from(n) / 12.0),
                num(largest_gap(
                    &study.designs[n as usize - 1],
                    &study.designs[index]
                ))
            ),
        )
    } else {
        (
            Line::LowPass,
            format!(
                "The ideal low pass keeps f ≤ {} and removes the rest, but its impulse \
                 response is infinite; cut off at |x| ≤ {}, its response ripples at the \
                 cut-off (Gibbs).",
                num(CUT_OFF),
                num(super::SINC_REACH)
            ),
        )
    }
}

/// The largest difference between two filters' impulse responses at the first one's samples.
fn largest_gap(a: &Design, b: &Design) -> f64 {
    a.impulse
        .iter()
        .map(|[x, y]| {
            let other = b
                .impulse
                .iter()
                .min_by(|p, q| (p[0] - x).abs().total_cmp(&(q[0] - x).abs()))
                .map_or(0.0, |p| p[1]);
            (y - other).abs()
        })
        .fold(0.0, f64::max)
}
