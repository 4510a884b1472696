//! Shadow volumes (script 8.4.2).
//!
//! Each occluder and the light bound a shadow volume, closed by invisible shadow polygons whose
//! normals point out of it: a quadrilateral for every silhouette edge (the edge, the two rays from
//! L through its ends, the far edge scaled by k from L), the occluder's polygons (normal toward L)
//! and their scaled copies (normal inverted). See [`super::volume_model`] for the construction.
//!
//! A point is in shadow when its viewing ray, started with the count of volumes the eye is in,
//! has crossed more front-facing (+1) than back-facing (-1) shadow polygons: the counter is >= 1.
//! The eye's count is found once, by a ray from the eye beyond every volume: each crossing adds its
//! +1 or -1, and the negated sum is the number of volumes the eye lies in.
//!
//! How "the eye" maps to chapter 7's orthographic view along +z: each pixel's viewing ray starts at
//! its own origin O = (x, y, z_eye) on the eye plane and runs along +z to the visible point X. The
//! eye E is the viewer when one is given (z_eye is its z, which must lie in front of every
//! polygon); otherwise E sits in front of every polygon and every volume, at the image's centre,
//! and counts 0. The eye ray runs from E along +z, the viewing direction, so front and back mean
//! the same along it as along the viewing rays. An origin O counts what E counts, corrected by the
//! shadow polygons crossed on the way from E to O in the eye plane (none when the whole window
//! lies in the same volumes as E, as in the presets).
//!
//! The output marks shadows cast by *other* polygons (the factor S of (8.28)). A point on the side
//! of its polygon that faces away from the light lies just inside that polygon's own volume; the
//! counter counts that 1 too, and it is taken off (the listing's `own` line), since that side is
//! dark by N·L < 0, not by a cast shadow. Rays pass a hair beside the pixel's integer point
//! ([`super::NUDGE`]) so that no ray runs exactly along an edge where two shadow polygons meet.

use std::rc::Rc;

use serde_json::Value;
use stepwise_core::{AlgorithmSpec, InputError, Listing, Meta, Milestone, StepInfo, Table};

use super::volume_model::{Hit, Kind, PixelRay, ShadowPolygon, Volumes};
use super::{ShadowInput, ShadowItem, ShadowScene, Visible, point_text};
use crate::clip::num;
use crate::hidden::face_name;
use crate::trace::{Recorder, Snapshot, TraceStepper};

/// The registry entry.
pub struct ShadowVolumes;

stepwise_core::listing! {
    /// The lines of the listing.
    pub(super) enum Line {
        /// The silhouette test.
        Edge => "for each edge e of each polygon: a silhouette edge unless a polygon facing L alike shares it",
        /// The quadrilateral of a silhouette edge.
        Side => "  silhouette e = (a, b): shadow polygon a, b, L + k (b - L), L + k (a - L), normal out",
        /// The near cap.
        Cap => "  the polygon itself closes its volume, normal toward L",
        /// The far cap.
        FarCap => "  its copy scaled by k from L closes it far away, normal inverted (away from L)",
        /// The eye ray.
        EyeRay => "ray from the eye E along +z: sum += +1 per front-facing (n_z < 0), -1 per back-facing",
        /// The eye's count.
        EyeCount => "c0 = -sum: the number of shadow volumes the eye lies in",
        /// A pixel's ray.
        Pixel => "for each covered pixel: ray from O = (x, y, z_eye) to the visible X; counter = c(O)",
        /// A crossing.
        Cross => "  each shadow polygon crossed before X: counter += +1 if front-facing, -1 if back-facing",
        /// The own volume.
        Own => "  if X's polygon turns its unlit side to the viewer: counter -= 1 (X is in its own volume)",
        /// The decision.
        Decide => "  X is in shadow if counter >= 1, else lit",
        /// The end.
        Done => "every covered pixel is decided",
    }
}

/// Everything computed before the run is narrated.
#[derive(Debug)]
pub struct VolumeFixed {
    /// The scene.
    pub scene: ShadowScene,
    /// The visible polygon of every pixel.
    pub visible: Visible,
    /// The volumes and rays.
    pub volumes: Volumes,
}

/// Where the run is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Stage {
    Start,
    Edge(usize),
    Polygon(usize),
    EyeHit(usize),
    EyeCount,
    Pixel(usize),
    Hit(usize, usize),
    Own(usize),
    Decide(usize),
    Done,
}

/// The state after a line.
#[derive(Debug, Clone)]
pub struct VolumeState {
    pub(super) fixed: Rc<VolumeFixed>,
    pub(super) stage: Stage,
}

impl VolumeState {
    /// The ray being followed, if any.
    pub(super) fn ray(&self) -> Option<&PixelRay> {
        match self.stage {
            Stage::Pixel(r) | Stage::Hit(r, _) | Stage::Own(r) | Stage::Decide(r) => {
                self.fixed.volumes.rays.get(r)
            }
            _ => None,
        }
    }

    /// The hits of the current ray crossed so far.
    pub(super) fn hits_so_far(&self) -> &[Hit] {
        let Some(ray) = self.ray() else {
            return &[];
        };
        match self.stage {
            Stage::Pixel(_) => &[],
            Stage::Hit(_, j) => &ray.hits[..=j.min(ray.hits.len().saturating_sub(1))],
            _ => &ray.hits,
        }
    }

    /// The counter now (along a pixel's ray), or the eye ray's sum.
    pub(super) fn counter(&self) -> Option<i32> {
        let volumes = &self.fixed.volumes;
        match self.stage {
            Stage::EyeHit(j) => Some(volumes.eye_hits[..=j].iter().map(|h| h.crossing.sign).sum()),
            Stage::EyeCount => Some(volumes.initial_count()),
            Stage::Decide(_) => self.ray().map(|r| r.counter),
            _ => {
                let ray = self.ray()?;
                let own = matches!(self.stage, Stage::Own(_)) && ray.own_unlit;
                Some(
                    ray.origin_count
                        + self
                            .hits_so_far()
                            .iter()
                            .map(|h| h.crossing.sign)
                            .sum::<i32>()
                        - i32::from(own),
                )
            }
        }
    }

    /// How many shadow polygons are built.
    pub(super) fn built(&self) -> usize {
        match self.stage {
            Stage::Start | Stage::Edge(_) => 0,
            Stage::Polygon(i) => i + 1,
            _ => self.fixed.volumes.polygons.len(),
        }
    }

    /// How many edges are tested.
    pub(super) fn tested(&self) -> usize {
        match self.stage {
            Stage::Start => 0,
            Stage::Edge(i) => i + 1,
            _ => self.fixed.volumes.edges.len(),
        }
    }
}

/// `V(P1)` or `V(P1+P2)`: the volume of an occluder.
pub(super) fn volume_name(volumes: &Volumes, occluder: usize) -> String {
    let members = volumes
        .occluders
        .get(occluder)
        .map_or_else(String::new, |m| {
            m.iter()
                .map(|id| face_name(*id))
                .collect::<Vec<_>>()
                .join("+")
        });
    format!("V({members})")
}

/// What a shadow polygon is, e.g. `side P1 0-1`, `cap P1`, `far cap P1`.
pub(super) fn polygon_name(volumes: &Volumes, polygon: &ShadowPolygon) -> String {
    match polygon.kind {
        Kind::Side { edge } => volumes.edges.get(edge).map_or_else(String::new, |e| {
            format!("side {} {}", face_name(e.face), edge_text(volumes, edge))
        }),
        Kind::Cap { face } => format!("cap {}", face_name(face)),
        Kind::FarCap { face } => format!("far cap {}", face_name(face)),
    }
}

/// `0-1`: an edge by its vertex numbers.
fn edge_text(volumes: &Volumes, edge: usize) -> String {
    let Some(e) = volumes.edges.get(edge) else {
        return String::new();
    };
    let count = volumes.edges.iter().filter(|o| o.face == e.face).count();
    format!("{}-{}", e.index, (e.index + 1) % count.max(1))
}

fn facing_text(facing: i32) -> &'static str {
    match facing {
        1 => "front-facing (+1)",
        -1 => "back-facing (-1)",
        _ => "edge-on (0)",
    }
}

/// Tables longer than this show their first rows and a count of the rest.
const MAX_ROWS: usize = 64;

impl Snapshot for VolumeState {
    type Item = ShadowItem;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let volumes = &self.fixed.volumes;
        let dash = || "-".to_owned();
        let ray = self.ray();
        let counter = self.counter().map_or_else(dash, |c| c.to_string());
        let c0 = if matches!(
            self.stage,
            Stage::Start | Stage::Edge(_) | Stage::Polygon(_) | Stage::EyeHit(_)
        ) {
            dash()
        } else {
            volumes.initial_count().to_string()
        };
        info.var("k", num(volumes.k))
            .var("E", point_text(volumes.eye))
            .var("shadow polygons", self.built() as i64)
            .var("c0", c0)
            .var(
                "pixel",
                ray.map_or_else(dash, |r| format!("({}, {})", r.x, r.y)),
            )
            .var(
                "visible",
                ray.map_or_else(dash, |r| face_name(r.visible.id)),
            )
            .var(
                "c(O)",
                ray.map_or_else(dash, |r| r.origin_count.to_string()),
            )
            .var("counter", counter)
    }

    fn tables(&self) -> Vec<Table> {
        let volumes = &self.fixed.volumes;
        let built = self.built();
        let current = match self.stage {
            Stage::Polygon(i) => Some(i),
            _ => None,
        };
        let crossed: Vec<usize> = match self.stage {
            Stage::EyeHit(j) => volumes.eye_hits[..=j].iter().map(|h| h.polygon).collect(),
            _ => self.hits_so_far().iter().map(|h| h.polygon).collect(),
        };
        let rows = volumes
            .polygons
            .iter()
            .take(built.min(MAX_ROWS))
            .map(|p| {
                vec![
                    volume_name(volumes, p.occluder),
                    polygon_name(volumes, p),
                    point_text(p.normal),
                    facing_text(p.facing).to_owned(),
                ]
            })
            .collect();
        let highlight = current.or_else(|| crossed.last().copied());
        let mut tables = vec![Table {
            title: format!("shadow polygons (k = {})", num(volumes.k)),
            columns: vec!["volume", "polygon", "normal (out)", "facing"],
            rows: Table::capped(rows, built),
            highlight: highlight.filter(|i| *i < MAX_ROWS && *i < built),
        }];
        if built == 0 {
            let rows = volumes
                .edges
                .iter()
                .take(self.tested().min(MAX_ROWS))
                .enumerate()
                .map(|(i, e)| {
                    vec![
                        format!("{} {}", face_name(e.face), edge_text(volumes, i)),
                        e.shared
                            .iter()
                            .map(|(id, alike)| {
                                let how = if *alike { "alike" } else { "the other way" };
                                format!("{} ({how})", face_name(*id))
                            })
                            .collect::<Vec<_>>()
                            .join(", "),
                        if e.silhouette { "yes" } else { "no" }.to_owned(),
                    ]
                })
                .collect();
            tables.insert(
                0,
                Table {
                    title: "silhouette test".to_owned(),
                    columns: vec!["edge", "shared with", "silhouette"],
                    rows: Table::capped(rows, self.tested()),
                    highlight: match self.stage {
                        Stage::Edge(i) if i < MAX_ROWS => Some(i),
                        _ => None,
                    },
                },
            );
        }
        if let Some(ray) = self.ray() {
            let mut counter = ray.origin_count;
            let mut rows = vec![vec![
                "O".to_owned(),
                num(ray.origin.z),
                "c(O)".to_owned(),
                counter.to_string(),
            ]];
            for hit in self.hits_so_far() {
                counter += hit.crossing.sign;
                let p = &volumes.polygons[hit.polygon];
                rows.push(vec![
                    format!(
                        "{}: {}",
                        volume_name(volumes, p.occluder),
                        polygon_name(volumes, p)
                    ),
                    num(hit.crossing.point.z),
                    format!("{:+}", hit.crossing.sign),
                    counter.to_string(),
                ]);
            }
            tables.push(Table {
                title: format!("the ray of pixel ({}, {})", ray.x, ray.y),
                columns: vec!["crossed", "z", "adds", "counter"],
                highlight: Some(rows.len() - 1),
                rows,
            });
        }
        tables
    }

    fn scene(&self, items: &[ShadowItem]) -> stepwise_core::Scene {
        super::volume_draw::scene(self, items)
    }
}

/// Narration and state, line by line.
#[allow(
    clippy::too_many_lines,
    reason = "the listing's phases in order, each with its narration"
)]
pub fn run(scene: ShadowScene) -> TraceStepper<VolumeState> {
    let visible = Visible::of(&scene.faces, scene.width, scene.height);
    let volumes = Volumes::build(&scene, &visible);
    let fixed = Rc::new(VolumeFixed {
        scene,
        visible,
        volumes,
    });
    let v = &fixed.volumes;
    let mut st = VolumeState {
        fixed: Rc::clone(&fixed),
        stage: Stage::Start,
    };
    let eye_note = if v.eye_given {
        format!(
            "the eye E = {} is the viewer; each pixel's ray starts on its eye plane z = {}",
            point_text(v.eye),
            num(v.z_eye())
        )
    } else {
        format!(
            "no viewer is given, so the eye E = {} sits in front of every polygon and volume; each \
             pixel's ray starts on the eye plane z = {}",
            point_text(v.eye),
            num(v.z_eye())
        )
    };
    let mut rec = Recorder::new(
        format!(
            "{} polygons, light L = {}. The view is orthographic along +z: {eye_note}, at O = \
             (x, y, z_eye), and counts from E's count.",
            fixed.scene.faces.len(),
            point_text(fixed.scene.light)
        ),
        &st,
    );
    for index in 0..v.edges.len() {
        st.stage = Stage::Edge(index);
        rec.write(
            Line::Edge,
            if index == 0 {
                Milestone::Phase
            } else {
                Milestone::Line
            },
            edge_narration(v, index),
            &st,
            Vec::new(),
        );
    }
    for (index, p) in v.polygons.iter().enumerate() {
        st.stage = Stage::Polygon(index);
        let (line, what) = match p.kind {
            Kind::Side { edge } => {
                let e = &v.edges[edge];
                (
                    Line::Side,
                    format!(
                        "Shadow polygon of {}'s silhouette edge {}: {} and its far ends at k = {} \
                         from L, {}",
                        face_name(e.face),
                        edge_text(v, edge),
                        format_args!("{} - {}", point_text(e.ends[0]), point_text(e.ends[1])),
                        num(v.k),
                        format_args!("{} - {}", point_text(p.points[2]), point_text(p.points[3]))
                    ),
                )
            }
            Kind::Cap { face } => (
                Line::Cap,
                format!(
                    "{} itself is the near cap of {}",
                    face_name(face),
                    volume_name(v, p.occluder)
                ),
            ),
            Kind::FarCap { face } => (
                Line::FarCap,
                format!(
                    "{}'s copy scaled by k = {} from L is the far cap of {}, its normal inverted",
                    face_name(face),
                    num(v.k),
                    volume_name(v, p.occluder)
                ),
            ),
        };
        let edge_on = if p.facing == 0 {
            ": no ray along z crosses it"
        } else {
            ""
        };
        rec.write(
            line,
            Milestone::Write,
            format!(
                "{what}. Normal out of the volume n = {}, so it is {}{edge_on}.",
                point_text(p.normal),
                facing_text(p.facing)
            ),
            &st,
            Vec::new(),
        );
    }
    let mut sum = 0;
    for (index, hit) in v.eye_hits.iter().enumerate() {
        st.stage = Stage::EyeHit(index);
        sum += hit.crossing.sign;
        let p = &v.polygons[hit.polygon];
        rec.line(
            Line::EyeRay,
            format!(
                "The eye ray crosses {} of {} at z = {}: {}, sum = {sum}.",
                polygon_name(v, p),
                volume_name(v, p.occluder),
                num(hit.crossing.point.z),
                facing_text(p.facing)
            ),
            &st,
        );
    }
    st.stage = Stage::EyeCount;
    let c0 = v.initial_count();
    let inside: Vec<String> = v
        .eye_inside
        .iter()
        .enumerate()
        .filter(|(_, n)| **n > 0)
        .map(|(o, _)| volume_name(v, o))
        .collect();
    let verdict = if inside.is_empty() {
        "the eye is in no volume, so every counter starts at 0 and the count only confirms it"
            .to_owned()
    } else {
        format!(
            "the eye lies in {}: without this count, points in there would be taken for lit",
            inside.join(", ")
        )
    };
    let crossings = if v.eye_hits.is_empty() {
        "The eye ray from E along +z crosses no shadow polygon: sum = 0".to_owned()
    } else {
        format!(
            "Past every volume the eye ray's sum is {}",
            v.eye_hits.iter().map(|h| h.crossing.sign).sum::<i32>()
        )
    };
    rec.write(
        Line::EyeCount,
        Milestone::Phase,
        format!("{crossings}, so c0 = {c0}: {verdict}."),
        &st,
        Vec::new(),
    );
    for (r, ray) in v.rays.iter().enumerate() {
        st.stage = Stage::Pixel(r);
        rec.line(Line::Pixel, pixel_narration(v, ray, c0), &st);
        let mut counter = ray.origin_count;
        for (j, hit) in ray.hits.iter().enumerate() {
            st.stage = Stage::Hit(r, j);
            let before = counter;
            counter += hit.crossing.sign;
            let p = &v.polygons[hit.polygon];
            rec.line(
                Line::Cross,
                format!(
                    "At z = {} the ray crosses {} of {}, {}: counter {before} -> {counter}.",
                    num(hit.crossing.point.z),
                    polygon_name(v, p),
                    volume_name(v, p.occluder),
                    facing_text(p.facing)
                ),
                &st,
            );
        }
        if ray.own_unlit {
            st.stage = Stage::Own(r);
            let name = face_name(ray.visible.id);
            rec.line(
                Line::Own,
                format!(
                    "The viewer sees {name}'s side away from the light: X lies just inside {name}'s \
                     own volume, which is no cast shadow (that side is dark by N·L < 0): counter \
                     {counter} -> {}.",
                    counter - 1
                ),
                &st,
            );
        }
        st.stage = Stage::Decide(r);
        rec.write(
            Line::Decide,
            Milestone::Write,
            decide_narration(ray),
            &st,
            vec![ShadowItem::Pixel {
                x: ray.x,
                y: ray.y,
                id: ray.visible.id,
                shadow: ray.shadow(),
            }],
        );
    }
    st.stage = Stage::Done;
    let dark = v.rays.iter().filter(|r| r.shadow()).count();
    let needed = v
        .rays
        .iter()
        .filter(|r| r.shadow() != (r.counter_without_initial_count() >= 1))
        .count();
    let note = if needed > 0 {
        format!(" Without the eye's count {needed} of them would have come out wrong.")
    } else {
        String::new()
    };
    rec.write(
        Line::Done,
        Milestone::Phase,
        format!(
            "Done: {} shadow polygons, {} rays followed, {dark} visible points in a cast \
             shadow.{note}",
            v.polygons.len(),
            v.rays.len()
        ),
        &st,
        vec![ShadowItem::Finished],
    );
    rec.finish()
}

fn edge_narration(v: &Volumes, index: usize) -> String {
    let e = &v.edges[index];
    let name = format!("Edge {} of {}", edge_text(v, index), face_name(e.face));
    match e.shared.as_slice() {
        [] => format!("{name} belongs to no other polygon: a silhouette edge."),
        [(other, true)] => format!(
            "{name} is shared with {}, which faces L the same way: inside the occluder {}, not a \
             silhouette edge (their two shadow polygons would cancel).",
            face_name(*other),
            volume_name(v, v.occluder_of[e.face])
        ),
        [(other, false)] => format!(
            "{name} is shared with {}, which faces L the other way: a fold, so a silhouette edge.",
            face_name(*other)
        ),
        many => format!(
            "{name} is shared by {} polygons: kept as a silhouette edge of each.",
            many.len() + 1
        ),
    }
}

fn pixel_narration(v: &Volumes, ray: &PixelRay, c0: i32) -> String {
    let name = face_name(ray.visible.id);
    let start = if ray.transfer.is_empty() {
        format!("c(O) = c0 = {c0}")
    } else {
        let moves = ray
            .transfer
            .iter()
            .map(|h| {
                let p = &v.polygons[h.polygon];
                format!(
                    "{} of {} ({:+})",
                    polygon_name(v, p),
                    volume_name(v, p.occluder),
                    h.crossing.sign
                )
            })
            .collect::<Vec<_>>()
            .join(", ");
        format!(
            "between E and O the eye plane crosses {moves}, so c(O) = {}",
            ray.origin_count
        )
    };
    format!(
        "Pixel ({}, {}): {name} is visible at z = {}. The ray runs from O on the eye plane z = {} \
         to X; {start}, and the counter starts there.",
        ray.x,
        ray.y,
        num(ray.visible.z),
        num(v.z_eye())
    )
}

fn decide_narration(ray: &PixelRay) -> String {
    let verdict = if ray.shadow() {
        format!("counter = {} >= 1: X is in shadow, darken.", ray.counter)
    } else {
        format!("counter = {} < 1: X is lit.", ray.counter)
    };
    let without = ray.counter_without_initial_count();
    if (without >= 1) == ray.shadow() {
        verdict
    } else {
        format!(
            "{verdict} Without the eye's count the counter would be {without}: the wrong answer."
        )
    }
}

impl AlgorithmSpec for ShadowVolumes {
    type Input = ShadowInput;
    type Stepper = TraceStepper<VolumeState>;

    const META: Meta = Meta {
        id: "shadow.volumes",
        title: "Shadow volumes",
        section: "8.4.2",
        chapter: crate::chapters::LIGHTING,
    };

    fn example_input() -> ShadowInput {
        super::presets::cards()
    }

    fn presets() -> Vec<(&'static str, ShadowInput)> {
        super::presets::volumes()
    }

    fn listing(_input: &ShadowInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &ShadowInput) -> Result<Self::Stepper, InputError> {
        let scene = input.validated()?;
        if let Some(viewer) = scene.viewer {
            let nearest = scene
                .faces
                .iter()
                .map(|f| f.z_range().0)
                .fold(f64::INFINITY, f64::min);
            if viewer.z >= nearest {
                return Err(InputError::field(
                    "viewer[2]",
                    format!(
                        "the eye plane z = {} must lie in front of every polygon (z < {}): the \
                         viewing rays start there",
                        num(viewer.z),
                        num(nearest)
                    ),
                ));
            }
        }
        Ok(run(scene))
    }

    fn output(input: &ShadowInput, items: &[ShadowItem]) -> Value {
        super::output(input, items)
    }
}
