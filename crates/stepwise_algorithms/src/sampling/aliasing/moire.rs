//! The 2D run (11.2.2): a zone plate or a receding checkerboard sampled once per pixel, row by
//! row, beside the same pattern averaged over 4 x 4 samples per pixel; then where the pattern's
//! frequency passes half a cycle per pixel, the start of the moiré, is marked.
//!
//! Pixel `(i, j)` is centred on `(i, j)`, row 0 at the bottom.
//!
//! - Zone plate: `p = (1 + cos(π k r²)) / 2` with `r` the distance from the picture's centre and
//!   `k = 2 / N`: the local frequency `k r` cycles per pixel is 1/2 at `r = N / 4` and 1 at the
//!   edges' middles.
//! - Checkerboard: squares of side `1/Q` on the ground ([`SQUARES_PER_UNIT`]), the eye
//!   [`EYE_HEIGHT`] `h` above it with a focal length `F = N / 2` pixels, the horizon at
//!   [`HORIZON`] of the height. A row `d` pixels below the horizon sees the ground at distance
//!   `z = h F / d`; a pair of squares in depth spans `2 h F / (Q z²)` rows, fewer than 2 beyond
//!   `z = √(h F / Q)`, which is `√(h F Q)` rows below the horizon.

use std::rc::Rc;

use glam::DVec2;
use stepwise_core::{Image, Panel, Pixels, Role, Scene, Shape, StepInfo, VarValue, WorldRect};

use super::run::{AliasingState, Phase, Study, Written};
use super::{AliasingInput, View};
use crate::color::num;
use crate::trace::{Recorder, TraceStepper};

/// The fewest pixels per side.
pub const MIN_PIXELS: u32 = 16;
/// The most pixels per side (a step per row).
pub const MAX_PIXELS: u32 = 128;
/// Samples per pixel each way in the averaged picture.
pub const SUPERSAMPLES: u32 = 4;

/// The checkerboard's eye height.
pub const EYE_HEIGHT: f64 = 1.0;
/// The checkerboard's squares per unit of ground: eight to the eye's height.
pub const SQUARES_PER_UNIT: f64 = 8.0;
/// The horizon's height as a share of the picture's.
pub const HORIZON: f64 = 0.85;
/// The sky's grey.
const SKY: f64 = 0.7;

stepwise_core::listing! {
    /// The lines of sampling a picture.
    pub enum Line {
        /// The pattern.
        Start => "the pattern p(x, y), finer and finer towards its edge;   one sample per pixel, at its centre",
        /// A row.
        Row => "for each row j:   I(i, j) = p(i, j)   -- p times the 2D impulse comb (11.22)",
        /// The average.
        Average => "beside it: the mean of p over 4 x 4 points in each pixel, a box filter before sampling",
        /// Where the samples alias.
        Mark => "where p's frequency passes 1/2 cycle per pixel (11.24), I shows a moiré instead of p",
        /// The result.
        Return => "return I",
    }
}

/// The pattern's grey (0 to 1) at `(x, y)` in pixel units of an `n` x `n` picture.
pub fn pattern_value(view: View, n: u32, x: f64, y: f64) -> f64 {
    let side = f64::from(n);
    match view {
        View::ZonePlate => {
            let centre = (side - 1.0) / 2.0;
            let r2 = (x - centre).powi(2) + (y - centre).powi(2);
            let k = 2.0 / side;
            f64::midpoint(1.0, (std::f64::consts::PI * k * r2).cos())
        }
        View::Checkerboard | View::Signal => {
            let horizon = HORIZON * side;
            let below = horizon - y;
            if below <= 0.0 {
                return SKY;
            }
            let focal = side / 2.0;
            let z = EYE_HEIGHT * focal / below;
            let across = (x - (side - 1.0) / 2.0) * z / focal;
            let parity = ((across * SQUARES_PER_UNIT).floor() + (z * SQUARES_PER_UNIT).floor())
                .rem_euclid(2.0);
            if parity < 0.5 { 0.92 } else { 0.12 }
        }
    }
}

/// The picture sampled once per pixel, rows from the bottom.
fn sampled_once(view: View, n: u32) -> Vec<f64> {
    (0..n)
        .flat_map(|j| (0..n).map(move |i| pattern_value(view, n, f64::from(i), f64::from(j))))
        .collect()
}

/// The picture averaged over [`SUPERSAMPLES`]² points per pixel.
fn averaged(view: View, n: u32) -> Vec<f64> {
    let s = f64::from(SUPERSAMPLES);
    let offsets: Vec<f64> = (0..SUPERSAMPLES)
        .map(|a| -0.5 + (f64::from(a) + 0.5) / s)
        .collect();
    (0..n)
        .flat_map(|j| {
            let offsets = offsets.clone();
            (0..n).map(move |i| {
                let mut sum = 0.0;
                for dy in &offsets {
                    for dx in &offsets {
                        sum += pattern_value(view, n, f64::from(i) + dx, f64::from(j) + dy);
                    }
                }
                sum / (s * s)
            })
        })
        .collect()
}

/// Where aliasing starts: the zone plate's radius, or the checkerboard's row.
fn nyquist_edge(view: View, n: u32) -> f64 {
    let side = f64::from(n);
    match view {
        View::ZonePlate => side / 4.0,
        View::Checkerboard | View::Signal => {
            let focal = side / 2.0;
            HORIZON * side - (EYE_HEIGHT * focal * SQUARES_PER_UNIT).sqrt()
        }
    }
}

fn grey_image(values: &[f64], n: u32, rows: usize) -> Image {
    let n = n as usize;
    let colours = values
        .iter()
        .enumerate()
        .map(|(index, v)| {
            if index / n < rows {
                #[allow(
                    clippy::cast_possible_truncation,
                    clippy::cast_sign_loss,
                    reason = "a grey from 0 to 1, clamped"
                )]
                let g = (v.clamp(0.0, 1.0) * 255.0).round() as u8;
                [g, g, g, 255]
            } else {
                [0, 0, 0, 0]
            }
        })
        .collect();
    Image::new(DVec2::ZERO, n, n, Pixels::Colors(colours))
}

fn frame(title: String, n: u32) -> Scene {
    let side = f64::from(n);
    let margin = side * 0.04;
    let mut scene = Scene::new(WorldRect::from_corners(
        DVec2::splat(-0.5 - margin),
        DVec2::splat(side - 0.5 + margin),
    ))
    .titled(title);
    let (lo, hi) = (DVec2::splat(-0.5), DVec2::splat(side - 0.5));
    scene.push(Shape::Polyline {
        points: vec![lo, DVec2::new(hi.x, lo.y), hi, DVec2::new(lo.x, hi.y), lo],
        role: Role::Label,
        dashed: false,
    });
    scene
}

fn mark(scene: &mut Scene, view: View, n: u32) {
    let side = f64::from(n);
    let edge = nyquist_edge(view, n);
    match view {
        View::ZonePlate => {
            let centre = DVec2::splat((side - 1.0) / 2.0);
            scene.push(Shape::Ellipse {
                center: centre,
                radii: DVec2::splat(edge),
                role: Role::Chosen,
            });
            scene.text(
                centre + DVec2::new(0.0, edge + side * 0.03),
                "1/2 cycle per pixel",
                stepwise_core::Anchor::Center,
                Role::Chosen,
            );
        }
        View::Checkerboard | View::Signal => {
            scene.dashed(
                DVec2::new(-0.5, edge),
                DVec2::new(side - 0.5, edge),
                Role::Chosen,
            );
            scene.text(
                DVec2::new(side / 2.0, edge - side * 0.04),
                // Short enough for a panel a third of a 1366 px window wide.
                "above: square pairs < 2 pixel rows",
                stepwise_core::Anchor::Center,
                Role::Chosen,
            );
        }
    }
}

/// The 2D picture: the pattern sampled so far, and the averaged one beside it.
pub(super) fn draw(st: &AliasingState) -> Scene {
    let (view, n) = (st.input.view, st.input.pixels);
    let rows = match st.phase {
        Phase::Rows(rows) => rows,
        Phase::Averaged | Phase::Marked | Phase::Done => n as usize,
        _ => 0,
    };
    let mut scene = frame("sampled once per pixel".to_owned(), n);
    scene.push(Shape::Image(grey_image(&st.study.once, n, rows)));
    if let Phase::Rows(rows) = st.phase
        && rows > 0
    {
        let y = (rows - 1) as f64;
        let side = f64::from(n);
        scene.push(Shape::Polyline {
            points: vec![
                DVec2::new(-0.5, y - 0.5),
                DVec2::new(side - 0.5, y - 0.5),
                DVec2::new(side - 0.5, y + 0.5),
                DVec2::new(-0.5, y + 0.5),
                DVec2::new(-0.5, y - 0.5),
            ],
            role: Role::Current,
            dashed: false,
        });
    }
    let marked = matches!(st.phase, Phase::Marked | Phase::Done);
    if marked {
        mark(&mut scene, view, n);
    }
    if matches!(st.phase, Phase::Averaged | Phase::Marked | Phase::Done) {
        let mut beside = frame(
            format!("{SUPERSAMPLES} x {SUPERSAMPLES} samples per pixel, averaged"),
            n,
        );
        beside.push(Shape::Image(grey_image(&st.study.averaged, n, n as usize)));
        if marked {
            mark(&mut beside, view, n);
        }
        scene.add_panel(Panel::Scene(Box::new(beside)));
    }
    scene
}

/// The 2D run's variables: the picture's size and the row sampled last.
pub(super) fn vars(st: &AliasingState, info: StepInfo) -> StepInfo {
    let text = |s: String| VarValue::Text(s);
    let info = info.var("pixels", text(format!("{0} x {0}", st.input.pixels)));
    match st.phase {
        Phase::Rows(rows) => info.var("row j", text(rows.saturating_sub(1).to_string())),
        _ => info.var("row j", text("-".to_owned())),
    }
}

/// Records the 2D run: a step per row, the average, the mark, the return.
pub(super) fn run(input: &AliasingInput) -> TraceStepper<AliasingState> {
    let (view, n) = (input.view, input.pixels);
    let once = sampled_once(view, n);
    let study = Rc::new(Study {
        samples: Vec::new(),
        averaged: averaged(view, n),
        once,
    });
    let mut st = AliasingState {
        input: input.clone(),
        study: Rc::clone(&study),
        phase: Phase::Rows(0),
    };
    let what = match view {
        View::ZonePlate => format!(
            "a zone plate, (1 + cos(π k r²)) / 2 with k = 2/{n}: at a distance r from the centre \
             its local frequency is k r cycles per pixel, the rings 1/(k r) pixels apart"
        ),
        View::Checkerboard | View::Signal => {
            "a checkerboard on the ground, seen towards the horizon: its squares shrink with the \
             distance"
                .to_owned()
        }
    };
    let mut rec = Recorder::new(
        format!("Sampling a picture once per pixel, {n} x {n} pixels (11.2.2): {what}."),
        &st,
    );
    rec.line(
        Line::Start,
        format!(
            "One sample per pixel is a sampling rate of 1 per pixel: only frequencies below 1/2 \
             cycle per pixel are held (11.24). This pattern goes beyond that {}.",
            match view {
                View::ZonePlate => format!("outside r = {}", num(nyquist_edge(view, n))),
                View::Checkerboard | View::Signal =>
                    format!("above row {}", num(nyquist_edge(view, n).ceil())),
            }
        ),
        &st,
    );
    let side = n as usize;
    for j in 0..side {
        st.phase = Phase::Rows(j + 1);
        let row = study.once[j * side..(j + 1) * side].to_vec();
        rec.write(
            Line::Row,
            stepwise_core::Milestone::Write,
            format!("Row {j}: {side} samples, one at each pixel's centre."),
            &st,
            vec![Written::Row(row)],
        );
    }
    st.phase = Phase::Averaged;
    rec.line(
        Line::Average,
        format!(
            "The same pattern averaged over {} points in each pixel: where the pattern is too \
             fine it turns an even grey instead of a false pattern.",
            SUPERSAMPLES * SUPERSAMPLES
        ),
        &st,
    );
    st.phase = Phase::Marked;
    rec.line(
        Line::Mark,
        match view {
            View::ZonePlate => format!(
                "Inside the circle r = {} the rings are wider than 2 pixels and both pictures \
                 agree; outside it the samples show rings around false centres, copies of the \
                 spectrum shifted by one cycle per pixel.",
                num(nyquist_edge(view, n))
            ),
            View::Checkerboard | View::Signal => format!(
                "Below row {} a pair of squares covers 2 pixel rows or more; above it the samples \
                 show stripes and curves that are not on the ground.",
                num(nyquist_edge(view, n).ceil())
            ),
        },
        &st,
    );
    st.phase = Phase::Done;
    rec.line(
        Line::Return,
        "Sampled once per pixel, frequencies above 1/2 cycle per pixel come back as moiré; \
         filtering before sampling (here the 4 x 4 average) trades them for grey.",
        &st,
    );
    rec.finish()
}
