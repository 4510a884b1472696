//! The shadow volumes' pictures: the image with the counter, the volumes in space, and a side
//! view cut at the current row (x across, z up), where a ray's crossings can be counted by eye.

use stepwise_core::{Anchor, DVec2, DVec3, Panel, Role, Scene, WorldRect};

use super::draw::{face3, image_panel, outline3, readout, space_panel};
use super::volume_model::Kind;
use super::volumes::{Stage, VolumeState};
use super::{NUDGE, ShadowItem};
use crate::clip::{num, outline_cell};
use crate::hidden::{face_role, to_space};

/// How a shadow polygon is coloured: front-facing (+1) magenta, back-facing (-1) grey, in roles
/// that no polygon's colour shares (the first polygons are blue and orange, like Positive and
/// Negative).
fn facing_role(facing: i32) -> Role {
    match facing {
        1 => Role::Midpoint,
        -1 => Role::Guide,
        _ => Role::Grid,
    }
}

/// The three panels.
pub(super) fn scene(st: &VolumeState, items: &[ShadowItem]) -> Scene {
    let fixed = &st.fixed;
    let v = &fixed.volumes;
    let mut image = image_panel(
        &fixed.scene,
        items,
        "image: shadow where the counter is >= 1",
    );
    if let Some(ray) = st.ray() {
        let role = match st.stage {
            Stage::Decide(_) if ray.shadow() => Role::Negative,
            Stage::Decide(_) => Role::Positive,
            _ => Role::Current,
        };
        outline_cell(&mut image, [ray.x as i64, ray.y as i64], role);
    }
    let text = match st.stage {
        Stage::EyeHit(_) => st.counter().map(|c| format!("eye ray: sum = {c}")),
        Stage::EyeCount => Some(format!("c0 = {}", v.initial_count())),
        _ => st.counter().map(|c| format!("counter = {c}")),
    };
    if let Some(text) = text {
        readout(&mut image, text, Role::Current);
    }
    let mut space = space_panel(
        &fixed.scene,
        "space: shadow volumes (front-facing +1 magenta, back-facing -1 grey)",
    );
    draw_space(st, &mut space);
    let side = side_view(st);
    image.add_panel(Panel::Scene(Box::new(space)));
    image.add_panel(Panel::Scene(Box::new(side)));
    image
}

/// The volumes built so far, the edge or polygon being built, the eye and the current ray.
fn draw_space(st: &VolumeState, space: &mut Scene) {
    let v = &st.fixed.volumes;
    space.point3(to_space(v.eye), "E", Role::Chosen);
    for (index, p) in v.polygons.iter().enumerate().take(st.built()) {
        // A near cap is the polygon itself, drawn already.
        if matches!(p.kind, Kind::Cap { .. }) {
            continue;
        }
        if let Some(points) = &v.drawn[index] {
            face3(space, points, facing_role(p.facing));
        }
    }
    match st.stage {
        Stage::Edge(index) => {
            if let Some(e) = v.edges.get(index) {
                let role = if e.silhouette {
                    Role::Current
                } else {
                    Role::Guide
                };
                space.segment3(to_space(e.ends[0]), to_space(e.ends[1]), role, false);
            }
        }
        Stage::Polygon(index) => {
            if let Some(Some(points)) = v.drawn.get(index) {
                outline3(space, points, Role::Current, false);
            }
        }
        Stage::EyeHit(_) | Stage::EyeCount => {
            let end = DVec3::new(v.eye.x, v.eye.y, scene_far_z(st) + 1.0);
            space.segment3(to_space(v.eye), to_space(end), Role::Current, false);
            let crossed = match st.stage {
                Stage::EyeHit(j) => v.eye_hits.get(..=j).unwrap_or_default(),
                _ => &v.eye_hits,
            };
            for hit in crossed {
                if hit.crossing.point.z <= end.z {
                    space.point3(
                        to_space(hit.crossing.point),
                        format!("{:+}", hit.crossing.sign),
                        facing_role(v.polygons[hit.polygon].facing),
                    );
                }
            }
        }
        _ => {}
    }
    if let Some(ray) = st.ray() {
        space.segment3(
            to_space(ray.origin),
            to_space(ray.end),
            Role::Current,
            false,
        );
        space.point3(to_space(ray.origin), "O", Role::Current);
        space.point3(to_space(ray.end), "X", Role::Current);
        for hit in st.hits_so_far() {
            space.point3(
                to_space(hit.crossing.point),
                format!("{:+}", hit.crossing.sign),
                facing_role(v.polygons[hit.polygon].facing),
            );
        }
    }
}

/// The largest z of the polygons.
fn scene_far_z(st: &VolumeState) -> f64 {
    st.fixed
        .scene
        .faces
        .iter()
        .map(|f| f.z_range().1)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Where a convex polygon meets the plane `y = row`: a segment in (x, z).
fn section(points: &[DVec3], row: f64) -> Option<(DVec2, DVec2)> {
    let count = points.len();
    let mut found = Vec::with_capacity(2);
    for index in 0..count {
        let (a, b) = (points[index], points[(index + 1) % count]);
        if (a.y < row) != (b.y < row) {
            let t = (row - a.y) / (b.y - a.y);
            let p = a + (b - a) * t;
            found.push(DVec2::new(p.x, p.z));
        }
    }
    (found.len() >= 2).then(|| (found[0], found[1]))
}

/// The part of segment `a`-`b` inside `view` (Liang-Barsky), so that cuts of far-reaching shadow
/// polygons stay inside the panel.
fn clipped(view: WorldRect, a: DVec2, b: DVec2) -> Option<(DVec2, DVec2)> {
    let d = b - a;
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for (p, q) in [
        (-d.x, a.x - view.min.x),
        (d.x, view.max.x - a.x),
        (-d.y, a.y - view.min.y),
        (d.y, view.max.y - a.y),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    (t0 < t1).then(|| (a + d * t0, a + d * t1))
}

/// The side view at the current row: the polygons' and shadow polygons' cuts, the eye plane and
/// the current ray with its crossings.
fn side_view(st: &VolumeState) -> Scene {
    let fixed = &st.fixed;
    let scene = &fixed.scene;
    let v = &fixed.volumes;
    let row = st.ray().map_or(v.eye.y + NUDGE.y, |r| r.origin.y);
    let (near, far) = scene
        .faces
        .iter()
        .map(crate::hidden::Face::z_range)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (a, b)| {
            (lo.min(a), hi.max(b))
        });
    let depth = (far - near).max(4.0);
    // A distant eye plane is shown at the bottom edge rather than squashing the scene.
    let z_eye_shown = v.z_eye().max(near - depth);
    let (w, light) = (scene.width as f64, scene.light);
    let mut corners = vec![
        DVec2::new(-1.5, z_eye_shown - 1.5),
        DVec2::new(w + 2.0, far + 1.5),
    ];
    if light.x > -w && light.x < 2.0 * w && light.z > near - 2.0 * depth && light.z < far + depth {
        corners.push(DVec2::new(light.x, light.z) + DVec2::splat(1.5));
        corners.push(DVec2::new(light.x, light.z) - DVec2::splat(1.5));
    }
    let view = WorldRect::around(corners)
        .unwrap_or_else(|| WorldRect::from_corners(DVec2::ZERO, DVec2::ONE));
    let mut side = Scene::new(view).titled(format!(
        "side view at y = {} (x across, z up): the volumes' cuts",
        num(row.round())
    ));
    for p in v.polygons.iter().take(st.built()) {
        if matches!(p.kind, Kind::Cap { .. }) {
            continue;
        }
        if let Some((a, b)) = section(&p.points, row)
            && let Some((a, b)) = clipped(view, a, b)
        {
            side.dashed(a, b, facing_role(p.facing));
        }
    }
    for face in &scene.faces {
        if let Some((a, b)) = section(&face.vertices, row)
            && let Some((a, b)) = clipped(view, a, b)
        {
            side.segment(a, b, face_role(face.id));
        }
    }
    let eye_line = (DVec2::new(-1.0, z_eye_shown), DVec2::new(w, z_eye_shown));
    side.dashed(eye_line.0, eye_line.1, Role::Guide);
    let eye_label = if z_eye_shown > v.z_eye() {
        format!("eye plane z = {} (below)", num(v.z_eye()))
    } else {
        format!("eye plane z = {}", num(v.z_eye()))
    };
    side.text(
        DVec2::new(w, z_eye_shown - 0.8),
        eye_label,
        Anchor::Right,
        Role::Label,
    );
    if view.min.x <= light.x && light.x <= view.max.x && view.min.y <= light.z {
        side.point(
            DVec2::new(light.x, light.z),
            format!("L (y = {})", num(light.y)),
            Role::Label,
        );
    }
    if let Some(ray) = st.ray() {
        let from = DVec2::new(ray.origin.x, z_eye_shown);
        let to = DVec2::new(ray.end.x, ray.end.z);
        side.segment(from, to, Role::Current);
        side.point(to, "X", Role::Current);
        for hit in st.hits_so_far() {
            let p = hit.crossing.point;
            side.point(
                DVec2::new(p.x, p.z),
                format!("{:+}", hit.crossing.sign),
                facing_role(v.polygons[hit.polygon].facing),
            );
        }
    } else if let Some(crossed) = match st.stage {
        Stage::EyeHit(j) => v.eye_hits.get(..=j),
        Stage::EyeCount => Some(v.eye_hits.as_slice()),
        _ => None,
    } {
        let from = DVec2::new(v.eye.x, z_eye_shown);
        side.segment(from, DVec2::new(v.eye.x, view.max.y), Role::Current);
        side.point(from, "E", Role::Chosen);
        for hit in crossed {
            let p = hit.crossing.point;
            if p.z <= view.max.y {
                side.point(
                    DVec2::new(p.x, p.z),
                    format!("{:+}", hit.crossing.sign),
                    facing_role(v.polygons[hit.polygon].facing),
                );
            }
        }
    }
    side
}
