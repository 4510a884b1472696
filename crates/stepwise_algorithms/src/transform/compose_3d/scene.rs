//! The picture and the tables of a composite 3D transform: the axes, the points before and
//! after, and each normal moved by (M^-1)^T beside the wrong M n.

use crate::transform::space_axes;
use stepwise_core::edit::vertex_name;
use stepwise_core::{DVec3, Orbit, Role, Scene, Shape3, StepInfo, Table};

use super::super::matrix::{clean, homogeneous};
use super::super::ops3d::{Axis, Op3d, compose};
use super::super::vector::{angle_degrees, cross, dot, normalized};
use super::{Compose3dState, Written, direction, point};
use crate::color::num;
use crate::trace::Snapshot;

/// Where normal `index` of `normals` sits among `points`: its own point, or the centroid.
fn anchor(points: &[[f64; 3]], index: usize) -> [f64; 3] {
    points.get(index).copied().unwrap_or_else(|| {
        let count = points.len().max(1) as f64;
        let mut sum = [0.0; 3];
        for p in points {
            for (s, v) in sum.iter_mut().zip(p) {
                *s += v / count;
            }
        }
        sum
    })
}

/// The face edge normal `index` is compared with: from its point to the next (from the first
/// point to the second for a normal at the centroid), if there are two points.
fn edge(points_len: usize, index: usize) -> Option<(usize, usize)> {
    (points_len >= 2).then(|| {
        let from = if index < points_len { index } else { 0 };
        (from, (from + 1) % points_len)
    })
}

/// A point as glam's vector, for the picture.
fn vec3(p: [f64; 3]) -> DVec3 {
    DVec3::from_array(p)
}

/// The smallest box around `points`, or the unit box at the origin when there are none.
pub fn bounding_box(points: impl IntoIterator<Item = DVec3>) -> (DVec3, DVec3) {
    let (lo, hi) = points
        .into_iter()
        .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p), hi.max(p))
        });
    if lo.is_finite() && hi.is_finite() {
        (lo, hi)
    } else {
        (DVec3::ZERO, DVec3::ONE)
    }
}

/// The Newell normal of the polygon `points` (twice its area vector), `None` for fewer than
/// three points or a degenerate polygon.
fn face_normal(points: &[[f64; 3]]) -> Option<[f64; 3]> {
    if points.len() < 3 {
        return None;
    }
    let mut sum = [0.0; 3];
    for (i, p) in points.iter().enumerate() {
        let term = cross(*p, points[(i + 1) % points.len()]);
        for (s, t) in sum.iter_mut().zip(term) {
            *s += t;
        }
    }
    normalized(sum)
}

/// The first of a few views that sees every face in `normals` well (not edge-on), or the one
/// that sees them best.
fn orbit_facing(normals: &[[f64; 3]]) -> Orbit {
    const VIEWS: [(f64, f64); 6] = [
        (0.6, 0.4),
        (0.3, 0.5),
        (1.0, 0.45),
        (-0.4, 0.45),
        (0.6, 0.9),
        (2.2, 0.4),
    ];
    // The direction toward the viewer for (yaw, pitch), as `Orbit::project` measures depth.
    let facing = |(yaw, pitch): (f64, f64)| {
        let toward = [
            yaw.sin() * pitch.cos(),
            pitch.sin(),
            yaw.cos() * pitch.cos(),
        ];
        normals
            .iter()
            .map(|n| dot(*n, toward).abs())
            .fold(1.0_f64, f64::min)
    };
    let best = VIEWS
        .iter()
        .copied()
        .find(|view| facing(*view) >= 0.35)
        .unwrap_or_else(|| {
            VIEWS
                .iter()
                .copied()
                .fold((VIEWS[0], -1.0), |(best, score), view| {
                    let s = facing(view);
                    if s > score { (view, s) } else { (best, score) }
                })
                .0
        });
    Orbit {
        yaw: best.0,
        pitch: best.1,
    }
}

/// Draws `points` as an outline in space (closed from three points on), each vertex named by
/// its letter and `suffix`, or unnamed without one.
pub fn outline3(
    scene: &mut Scene,
    points: &[DVec3],
    role: Role,
    dashed: bool,
    suffix: Option<&str>,
) {
    let count = points.len();
    let edges = match count {
        0 | 1 => 0,
        2 => 1,
        _ => count,
    };
    for i in 0..edges {
        scene.segment3(points[i], points[(i + 1) % count], role, dashed);
    }
    for (index, p) in points.iter().enumerate() {
        let label = suffix.map_or_else(String::new, |s| format!("{}{s}", vertex_name("", index)));
        scene.point3(*p, label, role);
    }
}

/// Vertices are named in the picture only while there are few of them.
const NAMED_POINTS: usize = 8;

impl Compose3dState {
    /// The points after the first `count` operations.
    fn points_after(&self, count: usize) -> Vec<[f64; 3]> {
        let m = compose(&self.ops[..count]);
        self.points.iter().map(|p| point(&m, *p)).collect()
    }

    /// The box around everything the run draws at any step, how long normals are drawn, and
    /// how far a rotation's axis is drawn on either side of its point.
    fn frame(&self) -> (DVec3, DVec3, f64, f64) {
        let mut all: Vec<DVec3> = self.points.iter().map(|p| vec3(*p)).collect();
        for count in 1..=self.ops.len() {
            all.extend(self.points_after(count).into_iter().map(vec3));
        }
        let (lo, hi) = bounding_box(all.iter().copied());
        let size = (hi - lo).length().max(1.0);
        let (length, half_axis) = (0.3 * size, 0.5 * size);
        for op in &self.ops {
            match *op {
                Op3d::Scale { about: Some(p), .. } => all.push(vec3(p)),
                Op3d::Rotate { axis, through, .. } => {
                    let at = vec3(through.unwrap_or_default());
                    let u = vec3(axis.unit().unwrap_or_default()) * half_axis;
                    all.extend([at - u, at + u]);
                }
                _ => {}
            }
        }
        // The normals' tips before and after, both ways.
        let m = compose(&self.ops);
        let inverse_t = super::inverse_transpose(&m).map(|(_, n)| n);
        for (i, n) in self.normals.iter().enumerate() {
            let at = anchor(&self.points, i);
            let moved = vec3(point(&m, at));
            all.push(vec3(at) + vec3(normalized(*n).unwrap_or_default()) * length);
            let mut ways = vec![direction(&m, *n)];
            ways.extend(inverse_t.map(|t| direction(&t, *n)));
            for way in ways {
                all.push(moved + vec3(normalized(way).unwrap_or_default()) * length);
            }
        }
        let (lo, hi) = bounding_box(all);
        (lo, hi, length, half_axis)
    }

    /// The view: one that sees the face before and after the move, if the points make one.
    fn orbit(&self) -> Orbit {
        let faces: Vec<[f64; 3]> = [
            face_normal(&self.points),
            face_normal(&self.points_after(self.ops.len())),
        ]
        .into_iter()
        .flatten()
        .collect();
        orbit_facing(&faces)
    }

    /// Draws the axes of the rotations about any axis or through a point, and the current
    /// operation's fixed point.
    fn draw_fixed(&self, scene: &mut Scene, half_axis: f64) {
        for (index, op) in self.ops.iter().enumerate() {
            let current = self.composition.k == Some(index);
            match *op {
                Op3d::Rotate { axis, through, .. }
                    if through.is_some() || matches!(axis, Axis::Vector(_)) =>
                {
                    let at = vec3(through.unwrap_or_default());
                    let u = vec3(axis.unit().unwrap_or_default()) * half_axis;
                    scene.segment3(at - u, at + u, Role::Midpoint, true);
                    if current {
                        scene.point3(at + u, format!("axis of M_{}", index + 1), Role::Midpoint);
                        scene.point3(at, "through", Role::Midpoint);
                    }
                }
                Op3d::Scale { about: Some(p), .. } if current => {
                    scene.point3(vec3(p), "fixed point", Role::Midpoint);
                }
                _ => {}
            }
        }
    }

    /// The edge normal `index` is compared with (its name before the move, `AB`), and the
    /// angles in degrees that n makes with it and N n and M n make with the moved edge.
    pub(super) fn angles(&self, index: usize) -> Option<(String, [Option<f64>; 3])> {
        let (a, b) = edge(self.points.len(), index)?;
        let sub = |p: [f64; 3], q: [f64; 3]| [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
        let before = sub(self.points[a], self.points[b]);
        let after = direction(&self.composition.product, before);
        let moved = self.moved_normals.get(index)?;
        let name = format!("{}{}", vertex_name("", a), vertex_name("", b));
        Some((
            name,
            [
                angle_degrees(self.normals[index], before),
                angle_degrees(moved.raw, after),
                moved.wrong.and_then(|w| angle_degrees(w, after)),
            ],
        ))
    }

    /// An angle as the tables show it, `-` when there is none.
    pub(super) fn degrees(angle: Option<f64>) -> String {
        angle.map_or_else(|| "-".to_owned(), |a| format!("{}°", num(clean(a))))
    }
}

impl Snapshot for Compose3dState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let k = self
            .composition
            .k
            .map_or_else(|| "-".to_owned(), |k| (k + 1).to_string());
        let op = self
            .composition
            .k
            .and_then(|k| self.ops.get(k))
            .map_or_else(|| "-".to_owned(), Op3d::formula);
        let p = self.point.map_or_else(
            || "-".to_owned(),
            |i| {
                let [x, y, z] = self.points[i];
                format!("{} = {}", vertex_name("", i), homogeneous([x, y, z, 1.0]))
            },
        );
        let moved = self
            .point
            .and_then(|i| self.moved.get(i))
            .map_or_else(|| "-".to_owned(), |p| homogeneous(*p));
        let current = self.normal.and_then(|i| self.moved_normals.get(i));
        let n = self
            .normal
            .map_or_else(|| "-".to_owned(), |i| homogeneous(self.normals[i]));
        let correct = current.map_or_else(|| "-".to_owned(), |m| homogeneous(m.unit));
        let wrong = current
            .and_then(|m| m.wrong)
            .map_or_else(|| "-".to_owned(), homogeneous);
        let det = self.det.map_or_else(|| "-".to_owned(), |d| num(clean(d)));
        info.var("k", k)
            .var("M_k", op)
            .var("operations in M", self.composition.folded as i64)
            .var("P", p)
            .var("P' = M · P", moved)
            .var("det A", det)
            .var("n", n)
            .var("n' (unit)", correct)
            .var("M · n", wrong)
    }

    fn tables(&self) -> Vec<Table> {
        let mut tables = Vec::new();
        tables.extend(self.composition.tables(|k| self.ops[k].formula()));
        if !self.moved.is_empty() {
            let rows = self
                .moved
                .iter()
                .enumerate()
                .map(|(i, moved)| {
                    let [x, y, z] = self.points[i];
                    vec![
                        vertex_name("", i),
                        homogeneous([x, y, z, 1.0]),
                        homogeneous(*moved),
                    ]
                })
                .collect();
            tables.push(Table {
                title: "points".to_owned(),
                columns: vec!["", "P", "M · P"],
                rows,
                highlight: self.point,
            });
        }
        if let Some(n) = self.inverse_t {
            tables.push(n.table("N = (A^-1)^T, the 3x3 of (M^-1)^T that moves directions"));
        }
        if !self.moved_normals.is_empty() {
            let rows = self
                .moved_normals
                .iter()
                .enumerate()
                .map(|(i, moved)| {
                    let (edge, [_, correct, wrong]) = self.angles(i).map_or_else(
                        || ("-".to_owned(), [None; 3]),
                        |(edge, angles)| (super::moved_edge(&edge), angles),
                    );
                    vec![
                        format!("n{}", i + 1),
                        homogeneous(self.normals[i]),
                        homogeneous(moved.unit),
                        moved
                            .wrong
                            .and_then(normalized)
                            .map_or_else(|| "-".to_owned(), homogeneous),
                        edge,
                        Self::degrees(correct),
                        Self::degrees(wrong),
                    ]
                })
                .collect();
            tables.push(Table {
                title: "normals".to_owned(),
                columns: vec!["", "n", "N · n", "M · n", "moved edge", "∠ N n", "∠ M n"],
                rows,
                highlight: self.normal,
            });
        }
        tables
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        let mut scene =
            Scene::new_space(self.orbit()).titled("space: the points before (dashed) and after M");
        let (lo, hi, length, half_axis) = self.frame();
        space_axes(&mut scene, lo, hi);
        self.draw_fixed(&mut scene, half_axis);
        let named = self.points.len() <= NAMED_POINTS;
        let original: Vec<DVec3> = self.points.iter().map(|p| vec3(*p)).collect();
        outline3(
            &mut scene,
            &original,
            Role::Guide,
            true,
            named.then_some(""),
        );
        if self.moved.is_empty() {
            // The points after each operation folded in so far, the newest strongest.
            for count in 1..=self.composition.folded {
                let after: Vec<DVec3> = self.points_after(count).into_iter().map(vec3).collect();
                if count == self.composition.folded {
                    outline3(
                        &mut scene,
                        &after,
                        Role::Chosen,
                        false,
                        named.then_some("'"),
                    );
                } else {
                    let role = Role::Series(u8::try_from(count % 8).unwrap_or(0));
                    outline3(&mut scene, &after, role, true, None);
                }
            }
        } else {
            let moved: Vec<DVec3> = self
                .moved
                .iter()
                .map(|[x, y, z, w]| DVec3::new(x / w, y / w, z / w))
                .collect();
            let complete = moved.len() == self.points.len();
            if complete && moved.len() >= 3 {
                scene.push3(Shape3::Polygon {
                    points: moved.clone(),
                    role: Role::Set,
                });
            }
            let role = if complete { Role::Set } else { Role::Candidate };
            outline3(&mut scene, &moved, role, false, named.then_some("'"));
            if let Some(i) = self.point
                && let Some(to) = moved.get(i)
            {
                scene.segment3(original[i], *to, Role::Current, true);
            }
        }
        // The normals: before at the original points, after at the moved ones.
        let labelled = self.normal.unwrap_or(0);
        for (i, n) in self.normals.iter().enumerate() {
            let at = vec3(anchor(&self.points, i));
            let tip = at + vec3(normalized(*n).unwrap_or_default()) * length;
            scene.segment3(at, tip, Role::Guide, true);
            scene.point3(tip, if i == labelled { "n" } else { "" }, Role::Guide);
        }
        for (i, moved) in self.moved_normals.iter().enumerate() {
            let at = vec3(point(&self.composition.product, anchor(&self.points, i)));
            let tip = at + vec3(moved.unit) * length;
            scene.segment3(at, tip, Role::Positive, false);
            let label = if i == labelled { "(M^-1)^T n" } else { "" };
            scene.point3(tip, label, Role::Positive);
            if let Some(wrong) = moved.wrong.and_then(normalized) {
                let tip = at + vec3(wrong) * length;
                scene.segment3(at, tip, Role::Negative, false);
                scene.point3(tip, if i == labelled { "M n" } else { "" }, Role::Negative);
            }
        }
        // The moved edge the current normal is measured against.
        if let Some(i) = self.normal
            && let Some((a, b)) = edge(self.points.len(), i)
        {
            let from = vec3(point(&self.composition.product, self.points[a]));
            let to = vec3(point(&self.composition.product, self.points[b]));
            scene.segment3(from, to, Role::Current, false);
        }
        scene
    }
}
