//! The shadow volumes of a scene and the counting along rays (script 8.4.2), computed once; the
//! stepper in [`super::volumes`] narrates them.
//!
//! Occluders are polygons joined along shared edges where they face the light alike (with the
//! shared edge run in opposite directions, as the faces of a solid run it, the light is on the
//! same side of both); an edge of an occluder is a silhouette edge unless such a neighbour shares
//! it. Independent polygons are occluders of their own, every edge a silhouette edge. Each
//! occluder's volume is closed by its shadow polygons: one quadrilateral per silhouette edge
//! `(a, b, L + k (b - L), L + k (a - L))`, each polygon of the occluder itself (the near cap,
//! normal toward L) and its copy scaled by k from L (the far cap, normal away from L), every
//! normal pointing out of the volume. `k` puts the far caps beyond every point that matters: the
//! polygons, and, when a viewer is given, the eye and the eye plane's image window.
//!
//! A segment that crosses a shadow polygon against its normal enters a volume (+1), along it
//! leaves (-1). For the rays along +z, against the normal is `n_z < 0`: the normal faces the
//! viewer, front-facing. So the count of a point is the count of its ray's origin plus the signs
//! crossed on the way, and the count of the eye is minus the signs along a ray from it to beyond
//! every volume.

use stepwise_core::DVec3;

use super::geometry::{Crossing, centroid, clip_keep, segment_crossing};
use super::{NUDGE, Sample, ShadowScene};

/// One edge of one polygon and the silhouette test on it.
#[derive(Debug, Clone, PartialEq)]
pub struct EdgeCheck {
    /// The polygon.
    pub face: usize,
    /// The edge runs from vertex `index` to the next one.
    pub index: usize,
    /// Its ends.
    pub ends: [DVec3; 2],
    /// The other polygons with the same edge, and whether each faces the light alike.
    pub shared: Vec<(usize, bool)>,
    /// Whether it is a silhouette edge (gets a shadow polygon).
    pub silhouette: bool,
}

/// What a shadow polygon closes its volume with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// The quadrilateral of a silhouette edge (the edge check's index).
    Side {
        /// The index in [`Volumes::edges`].
        edge: usize,
    },
    /// The polygon itself.
    Cap {
        /// The polygon.
        face: usize,
    },
    /// The polygon's copy scaled by k from the light.
    FarCap {
        /// The polygon.
        face: usize,
    },
}

/// A shadow polygon.
#[derive(Debug, Clone, PartialEq)]
pub struct ShadowPolygon {
    /// The occluder whose volume it bounds.
    pub occluder: usize,
    /// What it is.
    pub kind: Kind,
    /// Its vertices.
    pub points: Vec<DVec3>,
    /// Its unit normal, pointing out of the volume.
    pub normal: DVec3,
    /// +1 front-facing (the normal points toward the viewer, `n_z < 0`), -1 back-facing, 0 seen
    /// edge-on (no ray along z crosses it).
    pub facing: i32,
}

/// A crossing of a ray with shadow polygon `polygon`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// The index in [`Volumes::polygons`].
    pub polygon: usize,
    /// Where and how it is crossed.
    pub crossing: Crossing,
}

/// The ray of one covered pixel and its count.
#[derive(Debug, Clone, PartialEq)]
pub struct PixelRay {
    /// Column.
    pub x: usize,
    /// Row.
    pub y: usize,
    /// The visible polygon and its z at the pixel's integer point.
    pub visible: Sample,
    /// The ray's origin O on the eye plane (nudged, see [`NUDGE`]).
    pub origin: DVec3,
    /// The visible point X it ends at.
    pub end: DVec3,
    /// The shadow polygons crossed between the eye E and O, in the eye plane.
    pub transfer: Vec<Hit>,
    /// c(O) = c0 + the transfer's signs: the volumes O lies in.
    pub origin_count: i32,
    /// The shadow polygons crossed between O and X, nearest first.
    pub hits: Vec<Hit>,
    /// Whether X's polygon is seen from the side away from the light (X then lies just inside
    /// its own polygon's volume).
    pub own_unlit: bool,
    /// The counter at X: c(O) + the hits' signs, less 1 for an unlit own side.
    pub counter: i32,
}

impl PixelRay {
    /// Whether the pixel is in a cast shadow.
    pub fn shadow(&self) -> bool {
        self.counter >= 1
    }

    /// The counter without the eye's initial count (as if the eye were in no volume).
    pub fn counter_without_initial_count(&self) -> i32 {
        self.counter - self.origin_count
    }
}

/// A scene's occluders, shadow polygons, eye and rays.
#[derive(Debug, Clone, PartialEq)]
pub struct Volumes {
    /// Each occluder's polygons, in input order; occluders ordered by their first polygon.
    pub occluders: Vec<Vec<usize>>,
    /// Each polygon's occluder.
    pub occluder_of: Vec<usize>,
    /// Every edge of every polygon, polygon by polygon.
    pub edges: Vec<EdgeCheck>,
    /// The shadow polygons, occluder by occluder.
    pub polygons: Vec<ShadowPolygon>,
    /// Each shadow polygon's points as drawn: far ends pulled in to the picture's box.
    pub drawn: Vec<Option<Vec<DVec3>>>,
    /// The far caps' scale from the light.
    pub k: f64,
    /// The eye E.
    pub eye: DVec3,
    /// Whether the viewer gave E (else it is put in front of everything).
    pub eye_given: bool,
    /// The eye ray's crossings, from E along +z past every volume.
    pub eye_hits: Vec<Hit>,
    /// How many volumes of each occluder E lies in: minus its crossings' signs.
    pub eye_inside: Vec<i32>,
    /// The ray of every covered pixel, row by row.
    pub rays: Vec<PixelRay>,
}

impl Volumes {
    /// c0: the number of volumes the eye lies in.
    pub fn initial_count(&self) -> i32 {
        self.eye_inside.iter().sum()
    }

    /// The eye plane's z.
    pub fn z_eye(&self) -> f64 {
        self.eye.z
    }

    /// The eye ray's end, beyond every volume.
    pub fn eye_ray_end(&self) -> DVec3 {
        let far = self
            .polygons
            .iter()
            .flat_map(|p| p.points.iter().map(|v| v.z))
            .fold(self.eye.z, f64::max);
        DVec3::new(self.eye.x, self.eye.y, far + 1.0)
    }
}

/// A disjoint-set forest over the polygons.
fn root(parent: &mut [usize], mut i: usize) -> usize {
    while parent[i] != i {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    i
}

/// The silhouette tests and occluders.
fn silhouettes(scene: &ShadowScene) -> (Vec<EdgeCheck>, Vec<Vec<usize>>, Vec<usize>) {
    let faces = &scene.faces;
    let scale = faces
        .iter()
        .flat_map(|f| f.vertices.iter())
        .fold(1.0_f64, |m, p| m.max(p.abs().max_element()));
    let same = |a: DVec3, b: DVec3| (a - b).length() <= 1e-9 * scale;
    let facing = |i: usize| scene.light_side[i] > 0.0;
    let mut edges = Vec::new();
    let mut parent: Vec<usize> = (0..faces.len()).collect();
    for face in faces {
        let count = face.vertices.len();
        for index in 0..count {
            let (a, b) = (face.vertices[index], face.vertices[(index + 1) % count]);
            let mut shared = Vec::new();
            for other in faces.iter().filter(|o| o.id != face.id) {
                let m = other.vertices.len();
                for j in 0..m {
                    let (c, d) = (other.vertices[j], other.vertices[(j + 1) % m]);
                    let opposite = same(a, d) && same(b, c);
                    let along = same(a, c) && same(b, d);
                    if opposite || along {
                        // Turned to run the edge in opposite directions, the two face the light
                        // alike when the light is on the same side of both.
                        let alike = (facing(face.id) == facing(other.id)) == opposite;
                        shared.push((other.id, alike));
                    }
                }
            }
            let silhouette = !(shared.len() == 1 && shared[0].1);
            if !silhouette {
                let (p, q) = (root(&mut parent, face.id), root(&mut parent, shared[0].0));
                parent[p.max(q)] = p.min(q);
            }
            edges.push(EdgeCheck {
                face: face.id,
                index,
                ends: [a, b],
                shared,
                silhouette,
            });
        }
    }
    let mut occluders: Vec<Vec<usize>> = Vec::new();
    let mut occluder_of = vec![0; faces.len()];
    let mut first_of_root = vec![usize::MAX; faces.len()];
    for (id, occluder) in occluder_of.iter_mut().enumerate() {
        let r = root(&mut parent, id);
        if first_of_root[r] == usize::MAX {
            first_of_root[r] = occluders.len();
            occluders.push(Vec::new());
        }
        *occluder = first_of_root[r];
        occluders[first_of_root[r]].push(id);
    }
    (edges, occluders, occluder_of)
}

/// +1 when the normal faces the viewer (n_z < 0), -1 when away, 0 edge-on.
fn facing_of(normal: DVec3) -> i32 {
    if normal.z < -1e-12 {
        1
    } else if normal.z > 1e-12 {
        -1
    } else {
        0
    }
}

/// The far caps' scale: beyond every point in `points`, for every polygon as a caster.
fn far_scale(scene: &ShadowScene, points: &[DVec3]) -> f64 {
    let light = scene.light;
    let mut ratio = 1.0_f64;
    for (face, side) in scene.faces.iter().zip(&scene.light_side) {
        // From the light toward the polygon's plane.
        let toward = -face.plane.normal.normalize() * side.signum();
        let near = (face.vertices[0] - light).dot(toward);
        let far = points
            .iter()
            .map(|p| (*p - light).dot(toward))
            .fold(0.0_f64, f64::max);
        if near > 0.0 {
            ratio = ratio.max(far / near);
        }
    }
    (1.25 * ratio).max(2.0).ceil()
}

impl Volumes {
    /// Builds the volumes of a validated scene and counts along every covered pixel's ray.
    pub fn build(scene: &ShadowScene, visible: &super::Visible) -> Self {
        let light = scene.light;
        let (edges, occluders, occluder_of) = silhouettes(scene);
        let (w, h) = (scene.width as f64, scene.height as f64);
        let mut points: Vec<DVec3> = scene
            .faces
            .iter()
            .flat_map(|f| f.vertices.iter().copied())
            .collect();
        if let Some(eye) = scene.viewer {
            points.push(eye);
            for (x, y) in [(-1.0, -1.0), (w, -1.0), (w, h), (-1.0, h)] {
                points.push(DVec3::new(x, y, eye.z));
            }
        }
        let k = far_scale(scene, &points);
        let far = |v: DVec3| light + (v - light) * k;
        let mut polygons = Vec::new();
        for (occluder, members) in occluders.iter().enumerate() {
            for &id in members {
                let face = &scene.faces[id];
                let inner = centroid(&face.vertices);
                for (e, check) in edges.iter().enumerate() {
                    if check.face != id || !check.silhouette {
                        continue;
                    }
                    let [a, b] = check.ends;
                    let mut normal = (b - a).cross(light - a).normalize();
                    if normal.dot(inner - a) > 0.0 {
                        normal = -normal;
                    }
                    polygons.push(ShadowPolygon {
                        occluder,
                        kind: Kind::Side { edge: e },
                        points: vec![a, b, far(b), far(a)],
                        normal,
                        facing: facing_of(normal),
                    });
                }
                let toward_light = face.plane.normal.normalize() * scene.light_side[id].signum();
                polygons.push(ShadowPolygon {
                    occluder,
                    kind: Kind::Cap { face: id },
                    points: face.vertices.clone(),
                    normal: toward_light,
                    facing: facing_of(toward_light),
                });
                polygons.push(ShadowPolygon {
                    occluder,
                    kind: Kind::FarCap { face: id },
                    points: face.vertices.iter().map(|v| far(*v)).collect(),
                    normal: -toward_light,
                    facing: facing_of(-toward_light),
                });
            }
        }
        // The eye: the viewer, or in front of every polygon and every volume.
        let eye = scene.viewer.unwrap_or_else(|| {
            let nearest = polygons
                .iter()
                .flat_map(|p| p.points.iter().map(|v| v.z))
                .fold(f64::INFINITY, f64::min);
            DVec3::new((w / 2.0).floor(), (h / 2.0).floor(), nearest.floor() - 1.0)
        });
        let drawn = drawn_points(scene, &polygons, eye);
        let mut volumes = Self {
            occluders,
            occluder_of,
            edges,
            polygons,
            drawn,
            k,
            eye,
            eye_given: scene.viewer.is_some(),
            eye_hits: Vec::new(),
            eye_inside: Vec::new(),
            rays: Vec::new(),
        };
        let nudge = NUDGE.extend(0.0);
        volumes.eye_hits = volumes.hits(eye + nudge, volumes.eye_ray_end() + nudge, None);
        volumes.eye_inside = vec![0; volumes.occluders.len()];
        for hit in &volumes.eye_hits {
            volumes.eye_inside[volumes.polygons[hit.polygon].occluder] -= hit.crossing.sign;
        }
        let c0 = volumes.initial_count();
        for y in 0..scene.height {
            for x in 0..scene.width {
                let Some(sample) = visible.nearest_at(x, y) else {
                    continue;
                };
                let ray = volumes.ray(scene, x, y, sample, c0);
                volumes.rays.push(ray);
            }
        }
        volumes
    }

    /// The shadow polygons the segment crosses, nearest first, leaving out polygon `skip`'s cap.
    pub fn hits(&self, from: DVec3, to: DVec3, skip: Option<usize>) -> Vec<Hit> {
        let mut hits: Vec<Hit> = self
            .polygons
            .iter()
            .enumerate()
            .filter(|(_, p)| skip.is_none_or(|id| p.kind != Kind::Cap { face: id }))
            .filter_map(|(index, p)| {
                segment_crossing(from, to, &p.points, p.normal).map(|crossing| Hit {
                    polygon: index,
                    crossing,
                })
            })
            .collect();
        stepwise_core::sort_by_number(&mut hits, |hit| hit.crossing.t);
        hits
    }

    /// The ray of pixel `(x, y)`, whose visible polygon is `sample`, counted from `c0`.
    fn ray(&self, scene: &ShadowScene, x: usize, y: usize, sample: Sample, c0: i32) -> PixelRay {
        let at = DVec3::new(x as f64 + NUDGE.x, y as f64 + NUDGE.y, self.eye.z);
        let face = &scene.faces[sample.id];
        let z = face.plane.depth_at(at.x, at.y).unwrap_or(sample.z);
        let end = DVec3::new(at.x, at.y, z);
        let from_eye = self.eye + NUDGE.extend(0.0);
        let transfer = if (at - from_eye).length() > 0.0 {
            self.hits(from_eye, at, None)
        } else {
            Vec::new()
        };
        let origin_count = c0 + transfer.iter().map(|h| h.crossing.sign).sum::<i32>();
        let hits = self.hits(at, end, Some(sample.id));
        let own_unlit = face.plane.value(at) * scene.light_side[sample.id] < 0.0;
        let counter =
            origin_count + hits.iter().map(|h| h.crossing.sign).sum::<i32>() - i32::from(own_unlit);
        PixelRay {
            x,
            y,
            visible: sample,
            origin: at,
            end,
            transfer,
            origin_count,
            hits,
            own_unlit,
            counter,
        }
    }
}

/// The shadow polygons as drawn: each cut to the box around the polygons, the light and the eye
/// (grown by a fifth), so that far-reaching sides and far caps do not shrink the picture; `None`
/// when nothing of it is inside.
fn drawn_points(
    scene: &ShadowScene,
    polygons: &[ShadowPolygon],
    eye: DVec3,
) -> Vec<Option<Vec<DVec3>>> {
    let light = scene.light;
    let mut lo = light.min(eye);
    let mut hi = light.max(eye);
    for v in scene.faces.iter().flat_map(|f| f.vertices.iter()) {
        lo = lo.min(*v);
        hi = hi.max(*v);
    }
    let margin = (hi - lo) * 0.2;
    let (lo, hi) = (lo - margin, hi + margin);
    polygons
        .iter()
        .map(|p| {
            let mut points = p.points.clone();
            for axis in 0..3 {
                points = clip_keep(&points, |v| v[axis] - lo[axis]);
                points = clip_keep(&points, |v| hi[axis] - v[axis]);
            }
            (!points.is_empty()).then_some(points)
        })
        .collect()
}
