//! The listing, the state after each step (a counter over the recorded events: the run is made
//! once, each step only says how far it has got), the narration and the picture: the domain with
//! its background grid, the samples (active or retired), the annulus and the candidate; at the
//! end the periodogram, its radial average, and the Delaunay triangulation and Voronoi diagram.

use std::rc::Rc;

use glam::DVec2;
use spade::{DelaunayTriangulation, Point2, Triangulation as _};
use stepwise_core::{Milestone, Role, Scene, Shape, StepInfo, VarValue, WorldRect};

use super::{Event, PoissonDiskInput, Record, Verdict, bridson, cell_size};
use crate::color::num;
use crate::sampling::outline;
use crate::sampling::periodogram::{add_panels, periodogram, white_noise};
use crate::trace::{Recorder, Snapshot, TraceStepper};

stepwise_core::listing! {
    /// The lines of Bridson's algorithm.
    pub enum Line {
        /// The grid.
        Start => "grid of cells r/√2 (at most one sample each);   active = []",
        /// The first sample.
        Seed => "x0 = uniform in the domain;   add x0 to the grid and to active",
        /// A sample picked.
        Pick => "while active is not empty:   s = a sample of active, picked at random",
        /// A candidate rejected.
        Reject => "    c = uniform in the annulus r ≤ |c - s| < 2r;   reject c if outside, or a sample of the 5 x 5 cells around c is closer than r",
        /// A candidate accepted.
        Accept => "    else accept c: a sample, in its cell, active;   go on with the while",
        /// A sample retired.
        Retire => "    after k rejections: remove s from active",
        /// The result.
        Return => "return the samples",
    }
}

/// What is written for good: a sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Written {
    /// A sample's position.
    Sample([f64; 2]),
}

/// What the end shows beside the samples.
#[derive(Debug, PartialEq)]
pub struct Analysis {
    /// The periodogram, DC at the centre.
    pub power: Vec<Vec<f64>>,
    /// Delaunay edges.
    pub delaunay: Vec<[DVec2; 2]>,
    /// Voronoi edges between two inner vertices, both in the domain.
    pub voronoi: Vec<[DVec2; 2]>,
}

/// The frequencies per side of the periodogram shown.
pub const PERIODOGRAM_SIZE: usize = 64;

/// The state after a step.
#[derive(Debug, Clone, PartialEq)]
pub struct PoissonDiskState {
    /// The input.
    pub input: PoissonDiskInput,
    /// The whole run.
    pub record: Rc<Record>,
    /// Events done.
    pub events_done: usize,
    /// The end's analysis, once returned.
    pub analysis: Option<Rc<Analysis>>,
}

impl PoissonDiskState {
    /// The last event done.
    fn last(&self) -> Option<Event> {
        self.events_done
            .checked_sub(1)
            .and_then(|i| self.record.events.get(i).copied())
    }

    /// Samples so far.
    pub fn samples(&self) -> usize {
        self.record.events[..self.events_done]
            .iter()
            .filter(|e| {
                matches!(
                    e,
                    Event::Seed
                        | Event::Candidate {
                            verdict: Verdict::Accepted(_),
                            ..
                        }
                )
            })
            .count()
    }

    /// The active list after the events done, replayed.
    pub fn active(&self) -> Vec<usize> {
        let mut active = Vec::new();
        for event in &self.record.events[..self.events_done] {
            match event {
                Event::Seed => active.push(0),
                Event::Candidate {
                    verdict: Verdict::Accepted(index),
                    ..
                } => active.push(*index),
                Event::Retire { sample } => {
                    if let Some(slot) = active.iter().position(|s| s == sample) {
                        active.swap_remove(slot);
                    }
                }
                _ => {}
            }
        }
        active
    }
}

impl Snapshot for PoissonDiskState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let text = |s: String| VarValue::Text(s);
        let info = info
            .var("samples", text(self.samples().to_string()))
            .var("active", text(self.active().len().to_string()));
        match self.last() {
            Some(Event::Pick { sample, .. }) => info
                .var("s", text(format!("x{sample}")))
                .var("try", text(format!("0 of {}", self.input.k))),
            Some(Event::Candidate {
                around,
                attempt,
                at,
                ..
            }) => info
                .var("s", text(format!("x{around}")))
                .var("try", text(format!("{attempt} of {}", self.input.k)))
                .var("c", text(format!("({}, {})", num(at[0]), num(at[1])))),
            _ => info
                .var("s", text("-".to_owned()))
                .var("try", text("-".to_owned())),
        }
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        draw(self)
    }
}

fn pt(p: [f64; 2]) -> DVec2 {
    DVec2::new(p[0], p[1])
}

/// The domain, its grid, the samples and the current event.
fn draw(st: &PoissonDiskState) -> Scene {
    let input = &st.input;
    let (width, height, r) = (input.width, input.height, input.r);
    let mut scene = Scene::new(WorldRect::from_corners(
        DVec2::splat(-r),
        DVec2::new(width + r, height + r),
    ))
    .titled(format!(
        "{} samples at least r = {} apart; grid cells r/√2",
        st.samples(),
        num(r)
    ));
    if let Some(analysis) = &st.analysis {
        // The finished set: its Delaunay triangulation and Voronoi cells over the samples.
        scene.title = format!(
            "{} samples: Delaunay triangulation (dashed) and Voronoi cells",
            st.samples()
        );
        domain_and_grid(&mut scene, width, height, width.max(height) * 2.0);
        for [a, b] in &analysis.delaunay {
            scene.dashed(*a, *b, Role::Guide);
        }
        for [a, b] in &analysis.voronoi {
            scene.segment(*a, *b, Role::Series(1));
        }
        for p in &st.record.points {
            scene.push(Shape::Point {
                at: pt(*p),
                label: None,
                role: Role::Label,
            });
        }
        panels(&mut scene, st, analysis);
        return scene;
    }
    domain_and_grid(&mut scene, width, height, cell_size(r));
    let active = st.active();
    let points = &st.record.points[..st.samples()];
    for (index, p) in points.iter().enumerate() {
        // A disc of radius r/2 around each sample: no two overlap.
        scene.push(Shape::Ellipse {
            center: pt(*p),
            radii: DVec2::splat(r / 2.0),
            role: Role::Grid,
        });
        let role = if active.contains(&index) {
            Role::Set
        } else {
            Role::Label
        };
        scene.push(Shape::Point {
            at: pt(*p),
            label: None,
            role,
        });
    }
    match st.last() {
        Some(Event::Pick { sample, .. }) => annulus(&mut scene, st, sample),
        Some(Event::Candidate {
            around,
            at,
            verdict,
            ..
        }) => {
            annulus(&mut scene, st, around);
            neighbourhood(&mut scene, width, height, r, at);
            match verdict {
                Verdict::Accepted(index) => {
                    scene.point(pt(at), format!("x{index}"), Role::Chosen);
                }
                Verdict::Outside => scene.point(pt(at), "c: outside", Role::Negative),
                Verdict::TooClose(index) => {
                    let other = pt(st.record.points[index]);
                    scene.push(Shape::Ellipse {
                        center: pt(at),
                        radii: DVec2::splat(r),
                        role: Role::Negative,
                    });
                    scene.segment(pt(at), other, Role::Negative);
                    scene.point(pt(at), "c", Role::Negative);
                }
            }
        }
        Some(Event::Retire { sample }) => {
            scene.point(
                pt(st.record.points[sample]),
                format!("x{sample} retired"),
                Role::Current,
            );
        }
        _ => {}
    }
    scene
}

/// The domain's outline and the background grid.
fn domain_and_grid(scene: &mut Scene, width: f64, height: f64, cell: f64) {
    let columns = (width / cell).ceil() as usize;
    let rows = (height / cell).ceil() as usize;
    for i in 1..columns {
        let x = i as f64 * cell;
        scene.segment(DVec2::new(x, 0.0), DVec2::new(x, height), Role::Grid);
    }
    for j in 1..rows {
        let y = j as f64 * cell;
        scene.segment(DVec2::new(0.0, y), DVec2::new(width, y), Role::Grid);
    }
    outline(scene, width, height);
}

/// The picked sample and its annulus r ≤ d < 2r.
fn annulus(scene: &mut Scene, st: &PoissonDiskState, sample: usize) {
    let centre = pt(st.record.points[sample]);
    let r = st.input.r;
    for radius in [r, 2.0 * r] {
        scene.push(Shape::Ellipse {
            center: centre,
            radii: DVec2::splat(radius),
            role: Role::Current,
        });
    }
    scene.point(centre, format!("s = x{sample}"), Role::Current);
}

/// The 5 x 5 cells around the candidate's, whose samples are checked.
fn neighbourhood(scene: &mut Scene, width: f64, height: f64, r: f64, at: [f64; 2]) {
    let cell = cell_size(r);
    if !(0.0..width).contains(&at[0]) || !(0.0..height).contains(&at[1]) {
        return;
    }
    let (c, w) = ((at[0] / cell).floor(), (at[1] / cell).floor());
    let lo = DVec2::new(((c - 2.0) * cell).max(0.0), ((w - 2.0) * cell).max(0.0));
    let hi = DVec2::new(
        ((c + 3.0) * cell).min(width),
        ((w + 3.0) * cell).min(height),
    );
    scene.push(Shape::Polyline {
        points: vec![lo, DVec2::new(hi.x, lo.y), hi, DVec2::new(lo.x, hi.y), lo],
        role: Role::Guide,
        dashed: true,
    });
}

/// The periodogram and its radial average beside the samples.
fn panels(scene: &mut Scene, st: &PoissonDiskState, analysis: &Analysis) {
    let ring = st.input.width.max(st.input.height) / st.input.r;
    add_panels(
        scene,
        &analysis.power,
        format!(
            "radial average: low below |k| ≈ {} (1/r cycles per side), about 1 beyond",
            num(ring)
        ),
        white_noise(analysis.power.len()),
    );
}

/// The periodogram and the diagrams of the finished set.
pub(crate) fn analyse(input: &PoissonDiskInput, points: &[[f64; 2]]) -> Analysis {
    let power = periodogram(points, input.width, input.height, PERIODOGRAM_SIZE);
    let mut delaunay = Vec::new();
    let mut voronoi = Vec::new();
    let vertices: Vec<Point2<f64>> = points.iter().map(|p| Point2::new(p[0], p[1])).collect();
    if let Ok(triangulation) = DelaunayTriangulation::<Point2<f64>>::bulk_load_stable(vertices) {
        let inside = |p: Point2<f64>| {
            (0.0..=input.width).contains(&p.x) && (0.0..=input.height).contains(&p.y)
        };
        for edge in triangulation.undirected_edges() {
            let [a, b] = edge.positions();
            delaunay.push([DVec2::new(a.x, a.y), DVec2::new(b.x, b.y)]);
        }
        for edge in triangulation.undirected_voronoi_edges() {
            let [a, b] = edge.vertices();
            if let (Some(a), Some(b)) = (a.position(), b.position())
                && inside(a)
                && inside(b)
            {
                voronoi.push([DVec2::new(a.x, a.y), DVec2::new(b.x, b.y)]);
            }
        }
    }
    Analysis {
        power,
        delaunay,
        voronoi,
    }
}

/// Records the run: a step per pick, candidate and retirement.
pub fn run(input: &PoissonDiskInput) -> TraceStepper<PoissonDiskState> {
    let record = Rc::new(bridson(input));
    let mut st = PoissonDiskState {
        input: input.clone(),
        record: Rc::clone(&record),
        events_done: 0,
        analysis: None,
    };
    let cell = cell_size(input.r);
    let mut rec = Recorder::new(
        format!(
            "Samples in a {} x {} domain, no two closer than r = {}, by Bridson's algorithm: \
             each new sample is drawn near one that is still active, so the set grows outwards \
             until no gap is left.",
            num(input.width),
            num(input.height),
            num(input.r)
        ),
        &st,
    );
    rec.line(
        Line::Start,
        format!(
            "The background grid has cells {} across (r/√2, so a cell's diagonal is r): no two \
             samples share a cell, and a candidate need only be checked against the 5 x 5 cells \
             around its own.",
            num(cell)
        ),
        &st,
    );
    for (index, event) in record.events.iter().enumerate() {
        st.events_done = index + 1;
        match *event {
            Event::Seed => {
                let p = record.points[0];
                rec.write(
                    Line::Seed,
                    Milestone::Write,
                    format!(
                        "The first sample x0 = ({}, {}), uniform in the domain; it is active.",
                        num(p[0]),
                        num(p[1])
                    ),
                    &st,
                    vec![Written::Sample(p)],
                );
            }
            Event::Pick { sample, active } => rec.line(
                Line::Pick,
                format!(
                    "x{sample} is picked from the {active} active sample{}: its annulus from r \
                     to 2r is where the next sample may go.",
                    if active == 1 { "" } else { "s" }
                ),
                &st,
            ),
            Event::Candidate {
                attempt,
                at,
                verdict,
                ..
            } => candidate(&mut rec, &st, attempt, at, verdict),
            Event::Retire { sample } => rec.line(
                Line::Retire,
                format!(
                    "All {} candidates around x{sample} were rejected: the space around it is \
                     full, and it leaves the active list.",
                    input.k
                ),
                &st,
            ),
        }
    }
    st.analysis = Some(Rc::new(analyse(input, &record.points)));
    rec.line(Line::Return, return_text(input, &record), &st);
    rec.finish()
}

/// A candidate's step: accepted, or rejected and why.
fn candidate(
    rec: &mut Recorder<PoissonDiskState>,
    st: &PoissonDiskState,
    attempt: u32,
    at: [f64; 2],
    verdict: Verdict,
) {
    let c = format!("({}, {})", num(at[0]), num(at[1]));
    match verdict {
        Verdict::Accepted(new) => rec.write(
            Line::Accept,
            Milestone::Write,
            format!(
                "Try {attempt}: c = {c} is in the domain and at least r from every sample of \
                 the cells around it: it becomes x{new}, active."
            ),
            st,
            vec![Written::Sample(at)],
        ),
        Verdict::Outside => rec.line(
            Line::Reject,
            format!("Try {attempt}: c = {c} lies outside the domain: rejected."),
            st,
        ),
        Verdict::TooClose(other) => {
            let d = super::distance(at, st.record.points[other]);
            rec.line(
                Line::Reject,
                format!(
                    "Try {attempt}: c = {c} is {} from x{other}, less than r = {}: rejected.",
                    num(d),
                    num(st.input.r)
                ),
                st,
            );
        }
    }
}

fn return_text(input: &PoissonDiskInput, record: &Record) -> String {
    let n = record.points.len();
    let density = n as f64 * input.r * input.r / (input.width * input.height);
    format!(
        "The active list is empty: {n} samples ({} per r², against at most {} for discs of \
         radius r/2 packed as tightly as can be). Their periodogram has the DC spike of height \
         n and a dark disc around it: no regular frequency to alias with, and beyond about 1/r \
         the flat noise that Poisson samples trade aliasing for.",
        num(density),
        num(2.0 / 3f64.sqrt())
    )
}
