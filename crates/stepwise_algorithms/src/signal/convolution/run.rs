//! The listing, the state after each line, the recorded run with its narration, and the picture:
//! f, g mirrored and shifted, their products and h so far, one band each over a shared m axis.

use std::rc::Rc;

use glam::DVec2;
use stepwise_core::{Anchor, Milestone, Role, Scene, StepInfo, Table, VarValue, WorldRect};

use super::{ConvolutionInput, convolve, overlap};
use crate::color::num;
use crate::signal::stems::{Band, area, band_top, bands_height, baselines, curve, stems, ticks};
use crate::trace::{Recorder, Snapshot, TraceStepper};

stepwise_core::listing! {
    /// The lines of the convolution.
    pub enum Line {
        /// The result's length.
        Start => "n = len(f) + len(g) - 1;   h(0 .. n-1) = 0       -- the full convolution",
        /// g mirrored and shifted.
        Shift => "for x = 0 .. n-1:   mirror g and move its sample 0 to m = x: g(x - m) lies under f(m)",
        /// The products over the overlap.
        Product => "    p(m) = f(m) · g(x - m)   for every m where both have a sample",
        /// Their sum, (11.2) corrected.
        Sum => "    h(x) = Σ_m p(m) · dx   -- (11.2), corrected: g(x - m), printed g(xm); dx = 1 for samples",
        /// The result.
        Return => "return h",
    }
}

/// What is written for good: a sample of the result.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Written {
    /// `h(x)`.
    Sample(usize, f64),
}

/// How far the current x has got.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// g is mirrored and shifted to x.
    Shifted,
    /// The products are known.
    Multiplied,
    /// h(x) is summed.
    Summed,
}

/// The values known after a line.
#[derive(Debug, Clone, PartialEq)]
pub struct ConvolutionState {
    /// f.
    pub f: Rc<[f64]>,
    /// g.
    pub g: Rc<[f64]>,
    /// The sample spacing: 1 for discrete signals, smaller for functions sampled finely.
    pub dx: f64,
    /// The whole result, for the picture's scale (the picture shows only what is summed).
    pub full: Rc<[f64]>,
    /// The x being computed, and how far.
    pub at: Option<(usize, Phase)>,
    /// h(0), h(1), ... as far as summed.
    pub h: Vec<f64>,
    /// Whether h was returned.
    pub done: bool,
}

impl ConvolutionState {
    /// Whether the signals stand for functions sampled finely (a spacing below 1).
    pub fn is_sampled_function(&self) -> bool {
        self.dx < 1.0
    }

    /// World units between samples in the picture: a function sampled finely gets about 32
    /// units in all (at most four samples to a unit), so that its bands keep the proportions of
    /// a discrete signal's.
    fn step(&self) -> f64 {
        if self.is_sampled_function() {
            (32.0 / self.full.len() as f64).clamp(0.25, 1.0)
        } else {
            1.0
        }
    }

    fn products(&self, x: usize) -> Vec<(usize, f64, f64)> {
        overlap(x, self.f.len(), self.g.len())
            .map(|m| (m, self.f[m], self.g[x - m]))
            .collect()
    }
}

impl Snapshot for ConvolutionState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let n = self.full.len();
        let info = info.var("n", VarValue::Text(n.to_string()));
        match self.at {
            Some((x, phase)) => {
                let range = overlap(x, self.f.len(), self.g.len());
                let info = info.var("x", VarValue::Text(x.to_string())).var(
                    "m",
                    VarValue::Text(format!("{} .. {}", range.start(), range.end())),
                );
                match phase {
                    Phase::Summed => info.var("h(x)", VarValue::Text(num(self.h[x]))),
                    _ => info.var("h(x)", VarValue::Text("-".to_owned())),
                }
            }
            None => info
                .var("x", VarValue::Text("-".to_owned()))
                .var("m", VarValue::Text("-".to_owned()))
                .var("h(x)", VarValue::Text("-".to_owned())),
        }
    }

    fn tables(&self) -> Vec<Table> {
        let mut tables = Vec::new();
        if let Some((x, phase)) = self.at
            && phase != Phase::Shifted
        {
            let mut rows: Vec<Vec<String>> = self
                .products(x)
                .iter()
                .map(|&(m, f, g)| vec![m.to_string(), num(f), num(g), num(f * g)])
                .collect();
            if phase == Phase::Summed {
                rows.push(vec![
                    "Σ".to_owned(),
                    String::new(),
                    String::new(),
                    num(self.h[x]),
                ]);
            }
            tables.push(Table {
                title: format!("the products at x = {x}"),
                columns: vec!["m", "f(m)", "g(x - m)", "f(m) g(x - m)"],
                rows,
                highlight: None,
            });
        }
        if !self.h.is_empty() {
            tables.push(Table {
                title: "h so far".to_owned(),
                columns: vec!["x", "h(x)"],
                rows: self
                    .h
                    .iter()
                    .enumerate()
                    .map(|(x, h)| vec![x.to_string(), num(*h)])
                    .collect(),
                highlight: self.at.map(|(x, _)| x).filter(|&x| x < self.h.len()),
            });
        }
        tables
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        draw(self)
    }
}

/// Each band's baseline and name, and the sample indices of f under the first.
fn axes(scene: &mut Scene, bands: &[Band; 4], left_right: [f64; 2], f_len: usize, dx: f64) {
    let names = if dx < 1.0 {
        ["f(τ)", "g(x - τ)", "f(τ) g(x - τ)", "h(x)"]
    } else {
        ["f(m)", "g(x - m)", "f(m) g(x - m)", "h(x)"]
    };
    baselines(scene, bands, &names, left_right);
    ticks(scene, &bands[0], f_len, dx);
}

/// Stems for samples; a curve for a function sampled finely, zero beyond its ends.
fn marks(
    st: &ConvolutionState,
    scene: &mut Scene,
    band: &Band,
    samples: impl Iterator<Item = (f64, f64)>,
    role: Role,
) {
    if st.is_sampled_function() {
        curve(scene, band, samples, role, true);
    } else {
        stems(scene, band, samples, role);
    }
}

/// The products: stems, or for a function the integrand's area, which h(x) measures.
fn product_marks(
    st: &ConvolutionState,
    scene: &mut Scene,
    band: &Band,
    samples: impl Iterator<Item = (f64, f64)>,
    role: Role,
) {
    if st.is_sampled_function() {
        area(scene, band, samples, role);
    } else {
        stems(scene, band, samples, role);
    }
}

/// The four bands: f(m); g(x - m); their products; h so far.
fn draw(st: &ConvolutionState) -> Scene {
    let (f_len, g_len) = (st.f.len(), st.g.len());
    let n = st.full.len();
    let step = st.step();
    let left = (-(g_len as f64) + 0.5) * step;
    let right = (n as f64 - 0.5) * step;
    let title = match st.at {
        Some((x, _)) => format!("f, g mirrored and moved to x = {x}, their products, h so far"),
        None => "f and g, and their convolution h".to_owned(),
    };
    let height = bands_height(4);
    let mut scene = Scene::new(WorldRect::from_corners(
        DVec2::new(left - 4.5, -1.2),
        DVec2::new(right + 0.8, height + 1.5),
    ))
    .titled(title);
    // Every product that can occur, so that the band's scale stays the same for every x.
    let products: Vec<f64> =
        st.f.iter()
            .flat_map(|a| st.g.iter().map(move |b| a * b))
            .collect();
    let bands = [
        Band::new(band_top(height, 0), &st.f).stepped(step),
        Band::new(band_top(height, 1), &st.g).stepped(step),
        Band::new(band_top(height, 2), &products).stepped(step),
        Band::new(band_top(height, 3), &st.full).stepped(step),
    ];
    axes(&mut scene, &bands, [left, right], f_len, st.dx);
    marks(
        st,
        &mut scene,
        &bands[0],
        st.f.iter().enumerate().map(|(m, v)| (m as f64, *v)),
        Role::Series(0),
    );
    match st.at {
        Some((x, phase)) => {
            // g(x - m) at m: sample k of g sits at m = x - k.
            marks(
                st,
                &mut scene,
                &bands[1],
                st.g.iter()
                    .enumerate()
                    .map(|(k, v)| (x as f64 - k as f64, *v)),
                Role::Series(1),
            );
            scene.text(
                bands[1].at(x as f64, 0.0) - DVec2::Y * 0.5,
                if st.is_sampled_function() {
                    format!("τ = x = {}", num(x as f64 * st.dx))
                } else {
                    format!("m = x = {x}")
                },
                Anchor::Center,
                Role::Current,
            );
            if phase != Phase::Shifted {
                product_marks(
                    st,
                    &mut scene,
                    &bands[2],
                    st.products(x)
                        .into_iter()
                        .map(|(m, f, g)| (m as f64, f * g)),
                    Role::Current,
                );
            }
        }
        None => marks(
            st,
            &mut scene,
            &bands[1],
            st.g.iter().enumerate().map(|(k, v)| (k as f64, *v)),
            Role::Series(1),
        ),
    }
    // h so far: a curve that ends at the last sum, since the rest is not known yet.
    let h = st.h.iter().enumerate().map(|(x, v)| (x as f64, *v));
    if st.is_sampled_function() {
        curve(&mut scene, &bands[3], h, Role::Chosen, false);
    } else {
        stems(&mut scene, &bands[3], h, Role::Chosen);
    }
    if let Some((x, Phase::Summed)) = st.at {
        scene.point(
            bands[3].at(x as f64, st.h[x]),
            format!("h({x})"),
            Role::Current,
        );
    }
    scene
}

/// `f(m)·g(x - m)` terms as the narration writes them, at most `shown` of them.
fn terms(st: &ConvolutionState, x: usize, shown: usize) -> String {
    let products = st.products(x);
    let mut text: Vec<String> = products
        .iter()
        .take(shown)
        .map(|&(m, f, g)| {
            format!(
                "f({m}) g({}) = {} · {} = {}",
                x - m,
                num(f),
                num(g),
                num(f * g)
            )
        })
        .collect();
    if products.len() > shown {
        text.push(format!("… ({} more)", products.len() - shown));
    }
    text.join(", ")
}

/// Records the convolution, three lines per x.
pub fn run(input: &ConvolutionInput) -> TraceStepper<ConvolutionState> {
    let (f, g) = (&input.f.0, &input.g.0);
    let dx = input.spacing();
    let full: Vec<f64> = convolve(f, g).iter().map(|h| h * dx).collect();
    let n = full.len();
    let mut st = ConvolutionState {
        dx,
        f: f.as_slice().into(),
        g: g.as_slice().into(),
        full: full.as_slice().into(),
        at: None,
        h: Vec::new(),
        done: false,
    };
    let sampled = if st.is_sampled_function() {
        format!(
            " They are functions sampled every dx = {}: each sum times dx is a Riemann sum of \
             the integral (11.1), h(x) ≈ ∫ f(τ) g(x - τ) dτ.",
            num(dx)
        )
    } else {
        String::new()
    };
    let mut rec = Recorder::new(
        format!(
            "f has {} samples and g {}. Convolution slides g, mirrored, along f: at each x the \
             samples on top of each other are multiplied and the products summed into h(x).\
             {sampled}",
            f.len(),
            g.len()
        ),
        &st,
    );
    rec.line(
        Line::Start,
        format!(
            "The full convolution has len(f) + len(g) - 1 = {} + {} - 1 = {n} samples, h(0) to \
             h({}): beyond them g no longer overlaps f.",
            f.len(),
            g.len(),
            n - 1
        ),
        &st,
    );
    for x in 0..n {
        let range = overlap(x, f.len(), g.len());
        st.at = Some((x, Phase::Shifted));
        rec.line(
            Line::Shift,
            format!(
                "x = {x}: g is mirrored (its sample k goes to -k) and moved by {x}, so g({x} - m) \
                 lies under f(m). They overlap for m = {} to {}: {} product{}.",
                range.start(),
                range.end(),
                range.clone().count(),
                if range.clone().count() == 1 { "" } else { "s" }
            ),
            &st,
        );
        st.at = Some((x, Phase::Multiplied));
        rec.line(Line::Product, format!("{}.", terms(&st, x, 8)), &st);
        let sum: f64 = st.products(x).iter().map(|(_, f, g)| f * g).sum::<f64>() * dx;
        st.h.push(sum);
        st.at = Some((x, Phase::Summed));
        rec.write(
            Line::Sum,
            Milestone::Write,
            sum_text(&st, x),
            &st,
            vec![Written::Sample(x, sum)],
        );
    }
    st.done = true;
    rec.line(Line::Return, return_text(&st), &st);
    rec.finish()
}

/// The sum at `x` (already in `st.h`), for the narration.
fn sum_text(st: &ConvolutionState, x: usize) -> String {
    let products = st.products(x);
    let values: Vec<String> = products
        .iter()
        .take(8)
        .map(|(_, f, g)| num(f * g))
        .collect();
    let more = if products.len() > 8 { " + …" } else { "" };
    let sum = st.h[x];
    if st.is_sampled_function() {
        format!(
            "h({x}) = ({}{more}) · {} = {}: the area under the products, h at position {}.",
            values.join(" + "),
            num(st.dx),
            num(sum),
            num(x as f64 * st.dx)
        )
    } else {
        format!("h({x}) = {}{more} = {}.", values.join(" + "), num(sum))
    }
}

/// The result and its total, for the narration.
fn return_text(st: &ConvolutionState) -> String {
    let shown: Vec<String> = st.full.iter().take(16).map(|v| num(*v)).collect();
    let more = if st.full.len() > 16 { ", …" } else { "" };
    let total = |samples: &[f64]| samples.iter().sum::<f64>() * st.dx;
    let (f, g, h) = (total(&st.f), total(&st.g), total(&st.full));
    if st.is_sampled_function() {
        format!(
            "h = ({}{more}). Its area is the product of the areas of f and g ({} · {} = {}), as \
             for the integral: a kernel of area 1 keeps the total and only spreads it.",
            shown.join(", "),
            num(f),
            num(g),
            num(h)
        )
    } else {
        format!(
            "h = ({}{more}). Its sum is the product of the sums of f and g ({} · {} = {}): \
             convolving with a kernel that sums to 1 keeps the total and only spreads it.",
            shown.join(", "),
            num(f),
            num(g),
            num(h)
        )
    }
}
