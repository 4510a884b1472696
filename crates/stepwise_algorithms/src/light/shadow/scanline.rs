//! The scan-line algorithm with shadow projections (script 8.4.1).
//!
//! First every polygon C is projected from the light L onto the plane of every other polygon R,
//! the brute force of n (n - 1) projections the script counts: with `f(p)` the distance of p from
//! R's plane, positive on the light's side, only the part of C with `0 <= f < f(L)` can shade R
//! (a part behind R is beyond R's plane; a part beyond the plane through L parallel to R sends its
//! rays away from R). That part is projected centrally, `p' = L + t (p - L)` with
//! `t = f(L) / (f(L) - f(p)) >= 1`, and clipped to R: the shadow polygon S(C, R), a partial
//! polygon on R. A caster that crosses the light's parallel plane is cut a hair short of it
//! (`f <= (1 - 1e-9) f(L)`), so that no vertex is projected to infinity; the sliver dropped could
//! only shade points a billion times farther away than itself: conservative.
//!
//! Then the image is scanned scanline by scanline: the polygons the scanline crosses give spans
//! (the scan rule of chapter 7), so do their shadow polygons; at each covered pixel the nearest
//! polygon R is visible, and the pixel is in shadow when it lies in the span of a shadow polygon
//! S(C, R) on that very R. The viewer field is not used: the image is the orthographic view along
//! +z of chapter 7.

use std::rc::Rc;

use serde_json::Value;
use stepwise_core::{
    AlgorithmSpec, DVec2, DVec3, InputError, Listing, Meta, Milestone, Panel, Role, Scene,
    StepInfo, Table,
};

use super::draw::{image_panel, outline_xy, outline3, readout, space_panel};
use super::geometry::{clip_keep, in_spans, row_spans};
use super::{ShadowInput, ShadowItem, ShadowScene, Visible, point_text};
use crate::clip::{num, outline_cell};
use crate::hidden::{face_name, to_space};
use crate::trace::{Recorder, Snapshot, TraceStepper};

/// The registry entry.
pub struct ShadowScanline;

/// How far short of the light's plane parallel to R a caster is cut, relative to f(L).
pub const LIGHT_PLANE_MARGIN: f64 = 1e-9;

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The loop over pairs.
        Pair => "for each pair (C, R) of different polygons:          -- n (n - 1) projections",
        /// The cut to the part that can shade R.
        Slab => "  f(p) = distance of p from R's plane, > 0 on L's side; keep C where 0 <= f < f(L)",
        /// The central projection.
        Project => "  project each kept p from L:  p' = L + t (p - L),  t = f(L) / (f(L) - f(p))",
        /// The clip to the receiver.
        Clip => "  clip the projection to R: the shadow polygon S(C, R), a partial polygon on R",
        /// The next scanline.
        Row => "for each scanline y: the spans of the polygons it crosses and of their S(C, R)",
        /// The visible polygon.
        Pixel => "  for each covered x: R = the polygon of smallest z among the spans at x",
        /// The shadow decision.
        Shade => "    shadow if x lies in a span of some S(C, R) on this R, else lit",
        /// The end.
        Done => "every scanline is scanned: the image with its cast shadows darkened",
    }
}

/// What became of a pair (C, R).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// C lies behind R's plane, as seen from the light.
    Behind,
    /// C lies beyond the plane through L parallel to R.
    BeyondLight,
    /// C's projection falls outside R.
    Misses,
    /// C casts the shadow polygon S(C, R) on R.
    Casts,
}

/// The projection of caster C onto receiver R.
#[derive(Debug, Clone, PartialEq)]
pub struct Projection {
    /// C.
    pub caster: usize,
    /// R.
    pub receiver: usize,
    /// f(L): the light's distance from R's plane.
    pub light_distance: f64,
    /// f at C's vertices.
    pub distances: Vec<f64>,
    /// C cut to `0 <= f <= (1 - margin) f(L)`.
    pub kept: Vec<DVec3>,
    /// The central projection's t at each kept vertex.
    pub ts: Vec<f64>,
    /// The kept vertices projected onto R's plane.
    pub projected: Vec<DVec3>,
    /// The projection clipped to R: the shadow polygon S(C, R) (empty when there is none).
    pub shadow: Vec<DVec3>,
}

impl Projection {
    /// What the pair gives.
    pub fn outcome(&self) -> Outcome {
        if self.kept.is_empty() {
            let nearest = self.distances.iter().fold(f64::INFINITY, |m, f| m.min(*f));
            if nearest >= self.light_distance * (1.0 - LIGHT_PLANE_MARGIN) {
                Outcome::BeyondLight
            } else {
                Outcome::Behind
            }
        } else if self.shadow.is_empty() {
            Outcome::Misses
        } else {
            Outcome::Casts
        }
    }

    /// Whether the cut removed a part behind R.
    fn cut_behind(&self) -> bool {
        self.distances.iter().any(|f| *f < 0.0)
    }

    /// Whether the cut removed a part at or beyond the light's plane.
    fn cut_beyond(&self) -> bool {
        let limit = self.light_distance * (1.0 - LIGHT_PLANE_MARGIN);
        self.distances.iter().any(|f| *f > limit)
    }
}

/// Projects caster `caster` from the light onto the plane of `receiver` and clips it to the
/// receiver.
pub fn project(scene: &ShadowScene, caster: usize, receiver: usize) -> Projection {
    let r = &scene.faces[receiver];
    let c = &scene.faces[caster];
    let light = scene.light;
    // f is the signed distance from R's plane, turned so that the light's side is positive.
    let turn = scene.light_side[receiver].signum() / r.plane.normal.length();
    let f = |p: DVec3| r.plane.value(p) * turn;
    let light_distance = f(light);
    let limit = light_distance * (1.0 - LIGHT_PLANE_MARGIN);
    let distances = c.vertices.iter().map(|p| f(*p)).collect();
    let in_front = clip_keep(&c.vertices, f);
    let kept = clip_keep(&in_front, |p| limit - f(p));
    let ts: Vec<f64> = kept
        .iter()
        .map(|p| light_distance / (light_distance - f(*p)))
        .collect();
    let projected: Vec<DVec3> = kept
        .iter()
        .zip(&ts)
        .map(|(p, t)| light + (*p - light) * *t)
        .collect();
    // Clipped by each edge of R: the inward side of edge (a, b) is where n × (b - a) points,
    // since R runs counter-clockwise about its normal n.
    let mut shadow = projected.clone();
    let count = r.vertices.len();
    for index in 0..count {
        if shadow.is_empty() {
            break;
        }
        let (a, b) = (r.vertices[index], r.vertices[(index + 1) % count]);
        let inward = r.plane.normal.cross(b - a);
        shadow = clip_keep(&shadow, |p| inward.dot(p - a));
    }
    Projection {
        caster,
        receiver,
        light_distance,
        distances,
        kept,
        ts,
        projected,
        shadow,
    }
}

/// Every pair (C, R), C != R, casters in input order, each onto every receiver in input order.
pub fn all_projections(scene: &ShadowScene) -> Vec<Projection> {
    let n = scene.faces.len();
    let mut out = Vec::with_capacity(n * n.saturating_sub(1));
    for caster in 0..n {
        for receiver in (0..n).filter(|r| *r != caster) {
            out.push(project(scene, caster, receiver));
        }
    }
    out
}

/// The spans one scanline cuts out of the polygons and of their shadow polygons.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RowSpans {
    /// Each crossed polygon with its spans.
    pub polygons: Vec<(usize, Vec<(f64, f64)>)>,
    /// Each crossed shadow polygon (its index in the projections) with its spans.
    pub shadows: Vec<(usize, Vec<(f64, f64)>)>,
}

/// The spans of scanline `y`.
pub fn row(scene: &ShadowScene, projections: &[Projection], y: usize) -> RowSpans {
    let yf = y as f64;
    let flat = |points: &[DVec3]| points.iter().map(|p| p.truncate()).collect::<Vec<DVec2>>();
    let polygons = scene
        .faces
        .iter()
        .filter(|f| f.plane.normal.z != 0.0)
        .map(|f| (f.id, row_spans(&f.projected(), yf)))
        .filter(|(_, spans)| !spans.is_empty())
        .collect();
    let shadows = projections
        .iter()
        .enumerate()
        .filter(|(_, p)| p.outcome() == Outcome::Casts)
        .map(|(index, p)| (index, row_spans(&flat(&p.shadow), yf)))
        .filter(|(_, spans)| !spans.is_empty())
        .collect();
    RowSpans { polygons, shadows }
}

/// Everything the run computes before it is narrated, shared by every step.
#[derive(Debug)]
pub struct ScanFixed {
    /// The scene.
    pub scene: ShadowScene,
    /// The visible polygon of every pixel.
    pub visible: Visible,
    /// The n (n - 1) projections.
    pub projections: Vec<Projection>,
    /// The spans of every scanline.
    pub rows: Vec<RowSpans>,
}

impl ScanFixed {
    /// Computes the projections and spans of a validated scene.
    pub fn new(scene: ShadowScene) -> Self {
        let visible = Visible::of(&scene.faces, scene.width, scene.height);
        let projections = all_projections(&scene);
        let rows = (0..scene.height)
            .map(|y| row(&scene, &projections, y))
            .collect();
        Self {
            scene,
            visible,
            projections,
            rows,
        }
    }

    /// The shadow polygons on the visible polygon of `(x, y)` whose spans hold x: (projection
    /// index, span).
    pub fn shadows_at(&self, x: usize, y: usize) -> Vec<(usize, (f64, f64))> {
        let Some(visible) = self.visible.nearest_at(x, y) else {
            return Vec::new();
        };
        self.rows[y]
            .shadows
            .iter()
            .filter(|(index, _)| self.projections[*index].receiver == visible.id)
            .filter_map(|(index, spans)| {
                in_spans(spans, x, self.scene.width).map(|span| (*index, span))
            })
            .collect()
    }
}

/// Where the run is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Stage {
    Start,
    Slab(usize),
    Project(usize),
    Clip(usize),
    Row(usize),
    Pixel { x: usize, y: usize },
    Shade { x: usize, y: usize },
    Done,
}

/// The state after a line: the shared computation and where the run is.
#[derive(Debug, Clone)]
pub struct ScanState {
    fixed: Rc<ScanFixed>,
    stage: Stage,
}

impl ScanState {
    /// The projection being made, if any.
    fn projection(&self) -> Option<&Projection> {
        match self.stage {
            Stage::Slab(i) | Stage::Project(i) | Stage::Clip(i) => self.fixed.projections.get(i),
            _ => None,
        }
    }

    /// How many projections are complete (their shadow polygons known).
    fn projections_done(&self) -> usize {
        match self.stage {
            Stage::Start => 0,
            Stage::Slab(i) | Stage::Project(i) => i,
            Stage::Clip(i) => i + 1,
            _ => self.fixed.projections.len(),
        }
    }

    fn scanline(&self) -> Option<usize> {
        match self.stage {
            Stage::Row(y) | Stage::Pixel { y, .. } | Stage::Shade { y, .. } => Some(y),
            _ => None,
        }
    }

    fn pixel(&self) -> Option<(usize, usize)> {
        match self.stage {
            Stage::Pixel { x, y } | Stage::Shade { x, y } => Some((x, y)),
            _ => None,
        }
    }
}

/// `S(P1, P0)`: the shadow of P1 on P0.
fn shadow_name(p: &Projection) -> String {
    format!("S({}, {})", face_name(p.caster), face_name(p.receiver))
}

fn spans_text(spans: &[(f64, f64)]) -> String {
    spans
        .iter()
        .map(|(l, r)| format!("[{}, {})", num(*l), num(*r)))
        .collect::<Vec<_>>()
        .join(" ")
}

fn list_text(values: impl IntoIterator<Item = String>) -> String {
    let values: Vec<String> = values.into_iter().collect();
    if values.len() > 6 {
        format!("{}, ... ({} in all)", values[..5].join(", "), values.len())
    } else {
        values.join(", ")
    }
}

/// Tables longer than this show their first rows and a count of the rest.
const MAX_ROWS: usize = 64;

impl Snapshot for ScanState {
    type Item = ShadowItem;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let dash = || "-".to_owned();
        let pair = self.projection();
        let info = info
            .var("C", pair.map_or_else(dash, |p| face_name(p.caster)))
            .var("R", pair.map_or_else(dash, |p| face_name(p.receiver)))
            .var("f(L)", pair.map_or_else(dash, |p| num(p.light_distance)))
            .var(
                "projections",
                format!(
                    "{} of {}",
                    self.projections_done(),
                    self.fixed.projections.len()
                ),
            )
            .var("y", self.scanline().map_or_else(dash, |y| y.to_string()))
            .var("x", self.pixel().map_or_else(dash, |(x, _)| x.to_string()));
        let visible = self
            .pixel()
            .and_then(|(x, y)| self.fixed.visible.nearest_at(x, y));
        let shadow = match self.stage {
            Stage::Shade { x, y } => {
                if self.fixed.shadows_at(x, y).is_empty() {
                    "lit".to_owned()
                } else {
                    "shadow".to_owned()
                }
            }
            _ => dash(),
        };
        info.var("visible", visible.map_or_else(dash, |s| face_name(s.id)))
            .var("z", visible.map_or_else(dash, |s| num(s.z)))
            .var("shadow", shadow)
    }

    fn tables(&self) -> Vec<Table> {
        let fixed = &self.fixed;
        let current = match self.stage {
            Stage::Slab(i) | Stage::Project(i) | Stage::Clip(i) => Some(i),
            _ => None,
        };
        let listed = current.map_or(self.projections_done(), |i| i + 1);
        let rows = fixed
            .projections
            .iter()
            .enumerate()
            .take(listed.min(MAX_ROWS))
            .map(|(index, p)| {
                let open = current == Some(index) && !matches!(self.stage, Stage::Clip(_));
                let result = match p.outcome() {
                    Outcome::Casts | Outcome::Misses if open => "projecting".to_owned(),
                    Outcome::Behind => "behind R".to_owned(),
                    Outcome::BeyondLight => "beyond L".to_owned(),
                    Outcome::Misses => "misses R".to_owned(),
                    Outcome::Casts => format!("{} vertices", p.shadow.len()),
                };
                vec![
                    face_name(p.caster),
                    face_name(p.receiver),
                    num(p.light_distance),
                    list_text(p.distances.iter().map(|f| num(*f))),
                    result,
                ]
            })
            .collect();
        let mut tables = vec![Table {
            title: "projections of C onto R".to_owned(),
            columns: vec!["C", "R", "f(L)", "f at C's vertices", "S(C, R)"],
            rows: Table::capped(rows, listed),
            highlight: current.filter(|i| *i < MAX_ROWS),
        }];
        if let Some(y) = self.scanline() {
            let spans = &fixed.rows[y];
            let mut rows: Vec<Vec<String>> = spans
                .polygons
                .iter()
                .map(|(id, s)| {
                    let z = self
                        .pixel()
                        .and_then(|(x, _)| {
                            fixed
                                .visible
                                .at(x, y)
                                .iter()
                                .find(|s| s.id == *id)
                                .map(|s| s.z)
                        })
                        .map_or_else(|| "-".to_owned(), num);
                    vec![face_name(*id), spans_text(s), z]
                })
                .collect();
            rows.extend(spans.shadows.iter().map(|(index, s)| {
                vec![
                    shadow_name(&fixed.projections[*index]),
                    spans_text(s),
                    "-".to_owned(),
                ]
            }));
            let highlight = self.pixel().and_then(|(x, y)| {
                let visible = fixed.visible.nearest_at(x, y)?;
                spans.polygons.iter().position(|(id, _)| *id == visible.id)
            });
            tables.push(Table {
                title: format!("spans on scanline y = {y}"),
                columns: vec!["span of", "x from, to", "z at x"],
                rows,
                highlight,
            });
        }
        tables
    }

    fn scene(&self, items: &[ShadowItem]) -> Scene {
        let fixed = &self.fixed;
        let scene = &fixed.scene;
        let mut image = image_panel(scene, items, "image, scanline by scanline");
        let done = self.projections_done();
        // The shadow polygons known so far, outlined on their receivers.
        for (index, p) in fixed.projections.iter().enumerate().take(done) {
            if p.outcome() == Outcome::Casts {
                let active = self
                    .pixel()
                    .is_some_and(|(x, y)| fixed.shadows_at(x, y).iter().any(|(i, _)| *i == index));
                let role = if active { Role::Current } else { Role::Guide };
                outline_xy(&mut image, &p.shadow, role, !active);
            }
        }
        if let Some(p) = self.projection()
            && matches!(self.stage, Stage::Clip(_))
            && !p.shadow.is_empty()
        {
            outline_xy(&mut image, &p.shadow, Role::Current, false);
        }
        if let Some(y) = self.scanline() {
            let yf = y as f64;
            image.segment(
                DVec2::new(-0.5, yf),
                DVec2::new(scene.width as f64 - 0.5, yf),
                Role::Candidate,
            );
        }
        if let Some((x, y)) = self.pixel() {
            let shadowed = !fixed.shadows_at(x, y).is_empty();
            let role = match self.stage {
                Stage::Shade { .. } if shadowed => Role::Negative,
                Stage::Shade { .. } => Role::Positive,
                _ => Role::Current,
            };
            outline_cell(&mut image, [x as i64, y as i64], role);
            if let Stage::Shade { .. } = self.stage {
                let verdict = if shadowed { "in shadow" } else { "lit" };
                readout(&mut image, format!("({x}, {y}): {verdict}"), role);
            }
        }
        let mut space = space_panel(scene, "space: polygons, light L, projector lines");
        self.draw_space(&mut space);
        image.add_panel(Panel::Scene(Box::new(space)));
        image
    }
}

impl ScanState {
    /// The shadow polygons in space and the projector lines of the caster in view.
    fn draw_space(&self, space: &mut Scene) {
        let fixed = &self.fixed;
        let light = fixed.scene.light;
        for p in fixed.projections.iter().take(self.projections_done()) {
            if p.outcome() == Outcome::Casts {
                outline3(space, &p.shadow, Role::Set, false);
            }
        }
        // The caster in view: the one being projected, or the one shading the current pixel.
        let shown = self.projection().or_else(|| {
            let (x, y) = self.pixel()?;
            let (index, _) = *fixed.shadows_at(x, y).first()?;
            fixed.projections.get(index)
        });
        let Some(p) = shown else {
            return;
        };
        outline3(
            space,
            &fixed.scene.faces[p.caster].vertices,
            Role::Current,
            false,
        );
        outline3(
            space,
            &fixed.scene.faces[p.receiver].vertices,
            Role::Chosen,
            false,
        );
        let projecting = !matches!(self.stage, Stage::Slab(_));
        if projecting {
            for (kept, projected) in p.kept.iter().zip(&p.projected) {
                space.segment3(to_space(light), to_space(*projected), Role::Guide, true);
                space.point3(to_space(*kept), "", Role::Current);
            }
            if !matches!(self.stage, Stage::Project(_)) && !p.shadow.is_empty() {
                outline3(space, &p.shadow, Role::Negative, false);
            } else {
                outline3(space, &p.projected, Role::Guide, true);
            }
        } else if !p.kept.is_empty() {
            outline3(space, &p.kept, Role::Candidate, true);
        }
    }
}

/// Narration and state, line by line.
pub fn run(scene: ShadowScene) -> TraceStepper<ScanState> {
    let fixed = Rc::new(ScanFixed::new(scene));
    let n = fixed.scene.faces.len();
    let mut st = ScanState {
        fixed: Rc::clone(&fixed),
        stage: Stage::Start,
    };
    let mut rec = Recorder::new(
        format!(
            "{n} polygons on a {} x {} image, a point light at L = {}: first the n (n - 1) = {} \
             projections of each polygon onto each other one, then the scanlines.{}",
            fixed.scene.width,
            fixed.scene.height,
            point_text(fixed.scene.light),
            fixed.projections.len(),
            if fixed.scene.viewer.is_some() {
                " The viewer is not used: the image is chapter 7's orthographic view along +z."
            } else {
                ""
            }
        ),
        &st,
    );
    let pairs = fixed.projections.len();
    for (index, p) in fixed.projections.iter().enumerate() {
        st.stage = Stage::Slab(index);
        let line = if index == 0 { Line::Pair } else { Line::Slab };
        rec.write(
            line,
            Milestone::Phase,
            slab_narration(p, index, pairs),
            &st,
            Vec::new(),
        );
        if p.kept.is_empty() {
            continue;
        }
        st.stage = Stage::Project(index);
        rec.line(Line::Project, project_narration(p, fixed.scene.light), &st);
        st.stage = Stage::Clip(index);
        let narration = clip_narration(p);
        rec.write(Line::Clip, Milestone::Write, narration, &st, Vec::new());
    }
    for y in 0..fixed.scene.height {
        st.stage = Stage::Row(y);
        rec.write(
            Line::Row,
            Milestone::Phase,
            row_narration(&fixed, y),
            &st,
            Vec::new(),
        );
        for x in 0..fixed.scene.width {
            let Some(visible) = fixed.visible.nearest_at(x, y) else {
                continue;
            };
            st.stage = Stage::Pixel { x, y };
            rec.line(Line::Pixel, pixel_narration(&fixed, x, y), &st);
            st.stage = Stage::Shade { x, y };
            let shadows = fixed.shadows_at(x, y);
            let narration = shade_narration(&fixed, x, visible.id, &shadows);
            rec.write(
                Line::Shade,
                Milestone::Write,
                narration,
                &st,
                vec![ShadowItem::Pixel {
                    x,
                    y,
                    id: visible.id,
                    shadow: !shadows.is_empty(),
                }],
            );
        }
    }
    st.stage = Stage::Done;
    let dark = (0..fixed.scene.height)
        .flat_map(|y| (0..fixed.scene.width).map(move |x| (x, y)))
        .filter(|&(x, y)| !fixed.shadows_at(x, y).is_empty())
        .count();
    rec.write(
        Line::Done,
        Milestone::Phase,
        format!(
            "Done: {pairs} projections made, {} of them shadow polygons; {dark} visible pixels \
             lie in a cast shadow.",
            fixed
                .projections
                .iter()
                .filter(|p| p.outcome() == Outcome::Casts)
                .count()
        ),
        &st,
        vec![ShadowItem::Finished],
    );
    rec.finish()
}

fn clip_narration(p: &Projection) -> String {
    if p.shadow.is_empty() {
        format!(
            "The projection lies outside {}: {} casts no shadow on it.",
            face_name(p.receiver),
            face_name(p.caster)
        )
    } else {
        format!(
            "Clipped to {}'s edges: {} has {} vertices, {}. Pixels of {} inside it will be \
             dark.",
            face_name(p.receiver),
            shadow_name(p),
            p.shadow.len(),
            list_text(p.shadow.iter().map(|v| point_text(*v))),
            face_name(p.receiver)
        )
    }
}

fn shade_narration(
    fixed: &ScanFixed,
    x: usize,
    id: usize,
    shadows: &[(usize, (f64, f64))],
) -> String {
    if shadows.is_empty() {
        return format!("No shadow polygon on {} spans x = {x}: lit.", face_name(id));
    }
    let which = shadows
        .iter()
        .map(|(i, (l, r))| {
            format!(
                "{}'s span [{}, {})",
                shadow_name(&fixed.projections[*i]),
                num(*l),
                num(*r)
            )
        })
        .collect::<Vec<_>>()
        .join(" and ");
    let casters = shadows
        .iter()
        .map(|(i, _)| face_name(fixed.projections[*i].caster))
        .collect::<Vec<_>>()
        .join(" and ");
    format!("x = {x} lies in {which}: {casters} blocks the light here, darken.")
}

fn slab_narration(p: &Projection, index: usize, pairs: usize) -> String {
    let (c, r) = (face_name(p.caster), face_name(p.receiver));
    let head = format!(
        "Pair {} of {pairs}: C = {c} onto R = {r}; f(L) = {}, f at {c}'s vertices: {}.",
        index + 1,
        num(p.light_distance),
        list_text(p.distances.iter().map(|f| num(*f)))
    );
    let verdict = match p.outcome() {
        Outcome::Behind => format!(
            " All of {c} is behind {r}'s plane (f <= 0): it cannot shade {r}, nothing to project."
        ),
        Outcome::BeyondLight => format!(
            " All of {c} is beyond the plane through L parallel to {r} (f >= f(L)): its rays \
             from L lead away from {r}, nothing to project."
        ),
        Outcome::Misses | Outcome::Casts => {
            let mut cuts = Vec::new();
            if p.cut_behind() {
                cuts.push(format!("the part behind {r} (f < 0) is cut away"));
            }
            if p.cut_beyond() {
                cuts.push(
                    "the part at or beyond the light's parallel plane is cut away, a hair short \
                     of that plane (f <= (1 - 1e-9) f(L)) so that no vertex goes to infinity: \
                     conservative"
                        .to_owned(),
                );
            }
            if cuts.is_empty() {
                format!(" All of {c} lies between {r} and the light: all of it is projected.")
            } else {
                format!(
                    " {}; {} vertices remain.",
                    crate::light::capitalized(&cuts.join("; ")),
                    p.kept.len()
                )
            }
        }
    };
    format!("{head}{verdict}")
}

fn project_narration(p: &Projection, light: DVec3) -> String {
    let pieces = p
        .kept
        .iter()
        .zip(&p.ts)
        .zip(&p.projected)
        .map(|((_, t), q)| format!("t = {} gives {}", crate::color::compact(*t), point_text(*q)));
    format!(
        "From L = {} through each kept vertex onto {}'s plane: {}.",
        point_text(light),
        face_name(p.receiver),
        list_text(pieces)
    )
}

fn row_narration(fixed: &ScanFixed, y: usize) -> String {
    let spans = &fixed.rows[y];
    if spans.polygons.is_empty() {
        return format!("Scanline y = {y} crosses no polygon: background.");
    }
    let polygons = spans
        .polygons
        .iter()
        .map(|(id, s)| format!("{} {}", face_name(*id), spans_text(s)))
        .collect::<Vec<_>>()
        .join(", ");
    let shadows = if spans.shadows.is_empty() {
        "no shadow polygon".to_owned()
    } else {
        spans
            .shadows
            .iter()
            .map(|(i, s)| format!("{} {}", shadow_name(&fixed.projections[*i]), spans_text(s)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let covered = (0..fixed.scene.width)
        .filter(|x| fixed.visible.nearest_at(*x, y).is_some())
        .count();
    format!(
        "Scanline y = {y} crosses {polygons}; on them {shadows}. {covered} pixels are covered \
         (x from ceil(left) to below ceil(right))."
    )
}

fn pixel_narration(fixed: &ScanFixed, x: usize, y: usize) -> String {
    let samples = fixed.visible.at(x, y);
    let Some(visible) = fixed.visible.nearest_at(x, y) else {
        return String::new();
    };
    let name = face_name(visible.id);
    if samples.len() == 1 {
        return format!(
            "x = {x}: only {name}'s span covers it (z = {}): R = {name}.",
            num(visible.z)
        );
    }
    let all = samples
        .iter()
        .map(|s| format!("{} z = {}", face_name(s.id), num(s.z)))
        .collect::<Vec<_>>()
        .join(", ");
    format!("x = {x}: {all}; the smallest z is {name}'s, so R = {name} is visible.")
}

impl AlgorithmSpec for ShadowScanline {
    type Input = ShadowInput;
    type Stepper = TraceStepper<ScanState>;

    const META: Meta = Meta {
        id: "shadow.scanline",
        title: "Scan-line shadows",
        section: "8.4.1",
        chapter: crate::chapters::LIGHTING,
    };

    fn example_input() -> ShadowInput {
        super::presets::cards()
    }

    fn presets() -> Vec<(&'static str, ShadowInput)> {
        super::presets::scanline()
    }

    fn listing(_input: &ShadowInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &ShadowInput) -> Result<Self::Stepper, InputError> {
        Ok(run(input.validated()?))
    }

    fn output(input: &ShadowInput, items: &[ShadowItem]) -> Value {
        super::output(input, items)
    }
}
