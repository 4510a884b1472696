//! Both shadow algorithms against ray casting written here from scratch (glam), the z-buffer's ids,
//! the presets' cases, bad input and the null outputs.

use glam::{DVec2 as V2, DVec3 as V3};
use serde_json::Value;

use super::presets;
use super::scanline::{Outcome, all_projections};
use super::volume_model::{Kind, Volumes};
use super::{ShadowInput, Visible};
use crate::hidden::{PolygonSpec, covered_pixels};
use crate::testing::{Rng, output_at_end};

/// Pixels whose answer depends on a hair's breadth: the integer point this close to a polygon's
/// projected edge, two depths this close, or the segment to the light passing this close to an
/// occluder's edge or plane end.
const EPS: f64 = 1e-4;

/// A polygon of the reference: its vertices and plane `n . p = c`.
struct RefPolygon {
    points: Vec<V3>,
    n: V3,
    c: f64,
}

impl RefPolygon {
    fn new(spec: &PolygonSpec) -> Self {
        let points: Vec<V3> = spec.vertices.iter().map(|v| V3::from_array(*v)).collect();
        let n = (points[1] - points[0])
            .cross(points[2] - points[0])
            .normalize();
        let c = n.dot(points[0]);
        Self { points, n, c }
    }

    /// The smallest signed distance of `p` (in the polygon's plane) from the polygon's edges,
    /// positive inside: the polygon is convex, so inside means left of every edge for the
    /// orientation of its normal.
    fn edge_distance(&self, p: V3) -> f64 {
        let count = self.points.len();
        let mut d = f64::INFINITY;
        for i in 0..count {
            let (a, b) = (self.points[i], self.points[(i + 1) % count]);
            let inward = self.n.cross(b - a).normalize();
            d = d.min(inward.dot(p - a));
        }
        d
    }

    /// The same in the image plane, for the projection (`None` seen edge-on).
    fn image_distance(&self, q: V2) -> Option<f64> {
        if self.n.z.abs() < 1e-9 {
            return None;
        }
        let flat: Vec<V2> = self.points.iter().map(|p| p.truncate()).collect();
        let count = flat.len();
        let orientation = self.n.z.signum();
        let mut d = f64::INFINITY;
        for i in 0..count {
            let (a, b) = (flat[i], flat[(i + 1) % count]);
            let e = b - a;
            d = d.min(orientation * e.perp_dot(q - a) / e.length());
        }
        Some(d)
    }

    fn depth(&self, q: V2) -> f64 {
        (self.c - self.n.x * q.x - self.n.y * q.y) / self.n.z
    }
}

/// Ray casting: per pixel the nearest polygon whose projection holds the integer point, and
/// whether the segment from its point there to the light crosses another polygon; `None` where the
/// answer is within [`EPS`] of changing.
fn reference(input: &ShadowInput) -> Vec<Option<(i32, bool)>> {
    let polygons: Vec<RefPolygon> = input.polygons.iter().map(RefPolygon::new).collect();
    let light = V3::from_array(input.light);
    let (w, h) = (input.width as usize, input.height as usize);
    let mut out = Vec::with_capacity(w * h);
    for y in 0..h {
        for x in 0..w {
            let q = V2::new(x as f64, y as f64);
            let mut ambiguous = false;
            let mut best: Option<(usize, f64)> = None;
            let mut depths = Vec::new();
            for (id, p) in polygons.iter().enumerate() {
                let Some(d) = p.image_distance(q) else {
                    continue;
                };
                if d.abs() < EPS {
                    ambiguous = true;
                }
                if d > 0.0 {
                    let z = p.depth(q);
                    depths.push(z);
                    if best.is_none_or(|(_, bz)| z < bz) {
                        best = Some((id, z));
                    }
                }
            }
            if let Some((_, z)) = best
                && depths.iter().filter(|d| (**d - z).abs() < EPS).count() > 1
            {
                ambiguous = true;
            }
            let Some((id, z)) = best else {
                out.push((!ambiguous).then_some((-1, false)));
                continue;
            };
            let point = V3::new(q.x, q.y, z);
            let mut blocked = false;
            for (other, p) in polygons.iter().enumerate() {
                if other == id {
                    continue;
                }
                let along = p.n.dot(light - point);
                if along.abs() < 1e-12 {
                    continue;
                }
                let t = (p.c - p.n.dot(point)) / along;
                let length = (light - point).length();
                if t * length < -EPS || t > 1.0 + EPS / length {
                    continue;
                }
                let hit = point + (light - point) * t;
                let d = p.edge_distance(hit);
                if d.abs() < EPS || (d > 0.0 && (t * length < EPS || (1.0 - t) * length < EPS)) {
                    ambiguous = true;
                }
                if d > 0.0 && t > 0.0 && t < 1.0 {
                    blocked = true;
                }
            }
            out.push((!ambiguous).then_some((id as i32, blocked)));
        }
    }
    out
}

/// A random planar convex polygon with 3 to 6 vertices on an ellipse, facing the viewer enough
/// to cover pixels.
fn random_polygon(rng: &mut Rng, w: f64, h: f64) -> PolygonSpec {
    let centre = V3::new(
        rng.real(1.0, w - 1.0),
        rng.real(1.0, h - 1.0),
        rng.real(2.0, 24.0),
    );
    let normal = loop {
        let n = V3::from_array(rng.vector(1.0));
        if n.length() > 0.2 && n.normalize().z.abs() > 0.3 {
            break n.normalize();
        }
    };
    let u = normal.any_orthonormal_vector();
    let v = normal.cross(u);
    let (a, b) = (rng.real(3.0, 8.0), rng.real(3.0, 8.0));
    let count = 3 + (rng.bits() % 4) as usize;
    // Angles at least 0.4 apart: no vertex crowds its neighbour.
    let mut angles: Vec<f64> = (0..count)
        .map(|i| (i as f64 + rng.real(0.0, 0.55)) * std::f64::consts::TAU / count as f64)
        .collect();
    angles.sort_by(f64::total_cmp);
    PolygonSpec {
        vertices: angles
            .iter()
            .map(|t| (centre + u * (a * t.cos()) + v * (b * t.sin())).to_array())
            .collect(),
    }
}

fn random_scene(rng: &mut Rng, with_viewer: bool) -> ShadowInput {
    let (w, h) = (16, 12);
    loop {
        let count = 2 + (rng.bits() % 4) as usize;
        let polygons: Vec<PolygonSpec> = (0..count)
            .map(|_| random_polygon(rng, f64::from(w), f64::from(h)))
            .collect();
        // Mostly in front, where shadows fall on what the viewer sees; now and then anywhere.
        let far = if rng.bits().is_multiple_of(4) || (with_viewer && rng.bits().is_multiple_of(2)) {
            30.0
        } else {
            0.0
        };
        let light = [
            rng.real(-6.0, 22.0),
            rng.real(-6.0, 18.0),
            rng.real(-16.0, far),
        ];
        let nearest = polygons
            .iter()
            .flat_map(|p| p.vertices.iter().map(|v| v[2]))
            .fold(f64::INFINITY, f64::min);
        let viewer = with_viewer.then(|| {
            [
                rng.real(0.0, 16.0),
                rng.real(0.0, 12.0),
                nearest - rng.real(0.5, 10.0),
            ]
        });
        let input = ShadowInput {
            width: w,
            height: h,
            polygons,
            viewer,
            light,
        };
        if input.validated().is_ok() {
            return input;
        }
    }
}

fn rows(value: &Value) -> Vec<i64> {
    value
        .as_array()
        .expect("rows")
        .iter()
        .flat_map(|row| row.as_array().expect("a row").iter())
        .map(|v| v.as_i64().expect("a number"))
        .collect()
}

/// Checks one algorithm's output on `input` against the reference and the z-buffer; returns
/// (pixels compared, pixels left out).
fn check(id: &str, input: &ShadowInput, seed: usize) -> (usize, usize) {
    let output = output_at_end(id, input);
    let ids = rows(&output["ids"]);
    let shadow = rows(&output["shadow"]);
    let zbuffer = output_at_end("hidden.zbuffer", &input.scene_input());
    assert_eq!(ids, rows(&zbuffer["ids"]), "{id} seed {seed}: ids");
    let expected = reference(input);
    let mut left_out = 0;
    for (index, want) in expected.iter().enumerate() {
        let Some((want_id, want_shadow)) = want else {
            left_out += 1;
            continue;
        };
        let (x, y) = (index % input.width as usize, index / input.width as usize);
        assert_eq!(
            ids[index],
            i64::from(*want_id),
            "{id} seed {seed} ({x}, {y})"
        );
        assert_eq!(
            shadow[index] == 1,
            *want_shadow,
            "{id} seed {seed}: shadow at ({x}, {y}) in {}",
            serde_json::to_string(input).expect("json")
        );
    }
    (expected.len(), left_out)
}

#[test]
fn both_algorithms_agree_with_ray_casting_on_random_scenes() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut compared, mut left_out, mut dark, mut eye_inside, mut moved) = (0, 0, 0, 0, 0);
    for seed in 0..200 {
        let input = random_scene(&mut rng, seed % 2 == 1);
        for id in ["shadow.scanline", "shadow.volumes"] {
            let (n, out) = check(id, &input, seed);
            compared += n;
            left_out += out;
        }
        dark += reference(&input)
            .iter()
            .filter(|p| matches!(p, Some((_, true))))
            .count();
        let scene = input.validated().expect("valid");
        let visible = Visible::of(&scene.faces, scene.width, scene.height);
        let volumes = Volumes::build(&scene, &visible);
        if volumes.initial_count() > 0 {
            eye_inside += 1;
        }
        moved += volumes
            .rays
            .iter()
            .filter(|r| !r.transfer.is_empty())
            .count();
    }
    assert!(
        left_out * 50 < compared,
        "{left_out} of {compared} pixels left out"
    );
    // The scenes exercise what they should: shadows, and eyes inside volumes (each scene's
    // pixels are compared once per algorithm).
    let pixels = compared / 2;
    eprintln!(
        "{pixels} pixels: {dark} in shadow, {left_out} of {compared} comparisons left out, the \
         eye inside a volume in {eye_inside} scenes, {moved} origins in other volumes than E"
    );
    assert!(moved > 0, "no ray origin lay in other volumes than the eye");
    assert!(dark * 25 > pixels, "only {dark} of {pixels} in shadow");
    assert!(
        eye_inside >= 5,
        "the eye was inside a volume {eye_inside} times"
    );
}

#[test]
fn every_preset_agrees_with_ray_casting() {
    for (id, list) in [
        ("shadow.scanline", presets::scanline()),
        ("shadow.volumes", presets::volumes()),
    ] {
        for (seed, (name, input)) in list.iter().enumerate() {
            let (n, out) = check(id, input, seed);
            // Integer scenes put edges on pixel points; still most pixels are clear-cut.
            assert!(out * 4 < n, "{id} {name}: {out} of {n} left out");
        }
    }
}

#[test]
fn the_eye_inside_a_volume_needs_the_initial_count() {
    let input = presets::eye_in_shadow();
    let scene = input.validated().expect("valid");
    let visible = Visible::of(&scene.faces, scene.width, scene.height);
    let volumes = Volumes::build(&scene, &visible);
    assert_eq!(
        volumes.initial_count(),
        1,
        "the eye is in exactly one volume"
    );
    // Every ray starts inside that volume: no shadow polygon lies between E and any origin.
    assert!(
        volumes
            .rays
            .iter()
            .all(|r| r.transfer.is_empty() && r.origin_count == 1)
    );
    let expected = reference(&input);
    let mut wrong_without = 0;
    for ray in &volumes.rays {
        let Some((_, want)) = expected[ray.y * scene.width + ray.x] else {
            continue;
        };
        assert_eq!(ray.shadow(), want, "({}, {})", ray.x, ray.y);
        if (ray.counter_without_initial_count() >= 1) != want {
            wrong_without += 1;
        }
    }
    assert!(
        wrong_without > 100,
        "without the initial count only {wrong_without} pixels change"
    );
    // With the eye outside every volume the count is 0 and changes nothing.
    let outside = presets::cards();
    let scene = outside.validated().expect("valid");
    let visible = Visible::of(&scene.faces, scene.width, scene.height);
    let volumes = Volumes::build(&scene, &visible);
    assert_eq!(volumes.initial_count(), 0);
    assert!(
        volumes
            .rays
            .iter()
            .all(|r| r.counter == r.counter_without_initial_count())
    );
}

#[test]
fn a_shared_edge_facing_the_light_alike_is_no_silhouette() {
    let scene = presets::bent_card().validated().expect("valid");
    let visible = Visible::of(&scene.faces, scene.width, scene.height);
    let volumes = Volumes::build(&scene, &visible);
    assert_eq!(volumes.occluders, vec![vec![0], vec![1, 2]]);
    let interior: Vec<_> = volumes.edges.iter().filter(|e| !e.silhouette).collect();
    assert_eq!(interior.len(), 2, "the shared edge, once from each side");
    // 4 + 3 + 3 sides (the shared edge has none), and a near and a far cap per polygon.
    let sides = volumes
        .polygons
        .iter()
        .filter(|p| matches!(p.kind, Kind::Side { .. }))
        .count();
    assert_eq!(sides, 10);
    assert_eq!(volumes.polygons.len(), 16);
    // Every normal points out: a point just beyond the near cap of its polygon's own part of the
    // volume (1.5 times as far from the light) lies on the inner side of it.
    let light = scene.light;
    for p in &volumes.polygons {
        let face = match p.kind {
            Kind::Side { edge } => volumes.edges[edge].face,
            Kind::Cap { face } | Kind::FarCap { face } => face,
        };
        let vertices = &scene.faces[face].vertices;
        let centre = vertices.iter().copied().sum::<V3>() / vertices.len() as f64;
        let inside = light + (centre - light) * 1.5;
        assert!(p.normal.dot(inside - p.points[0]) < 0.0, "{p:?}");
    }
    // A fold (one half facing away from the light) makes the shared edge a silhouette edge.
    let mut fold = presets::bent_card();
    fold.light = [4.0, 14.0, 10.0];
    let scene = fold.validated().expect("valid");
    let visible = Visible::of(&scene.faces, scene.width, scene.height);
    let volumes = Volumes::build(&scene, &visible);
    assert!(volumes.edges.iter().all(|e| e.silhouette), "a fold");
    assert_eq!(volumes.occluders.len(), 3);
}

#[test]
fn the_scanline_projections_cut_what_cannot_shade() {
    let scene = presets::behind_and_beyond().validated().expect("valid");
    let projections = all_projections(&scene);
    assert_eq!(projections.len(), 12, "n (n - 1)");
    let outcome = |c: usize, r: usize| {
        projections
            .iter()
            .find(|p| p.caster == c && p.receiver == r)
            .map(super::scanline::Projection::outcome)
    };
    assert_eq!(
        outcome(1, 0),
        Some(Outcome::Behind),
        "the card behind the wall"
    );
    assert_eq!(
        outcome(2, 0),
        Some(Outcome::BeyondLight),
        "the card beyond L"
    );
    assert_eq!(outcome(3, 0), Some(Outcome::Casts));
    // The strip beside the light crosses the light's plane: cut, projected far, still casting
    // to the wall's edge.
    let scene = presets::beside_the_light().validated().expect("valid");
    let p = super::scanline::project(&scene, 1, 0);
    assert_eq!(p.outcome(), Outcome::Casts);
    assert!(p.ts.iter().any(|t| *t > 1e6), "{:?}", p.ts);
    assert!(p.shadow.iter().any(|v| (v.x - 32.0).abs() < 1e-6));
    // Each shadow polygon lies in its receiver's plane and inside it.
    for p in all_projections(&presets::cards().validated().expect("valid")) {
        let r = &presets::cards().validated().expect("valid").faces[p.receiver];
        for v in &p.shadow {
            assert!(r.plane.value(*v).abs() < 1e-6 * r.plane.normal.length());
        }
    }
}

#[test]
fn row_spans_follow_chapter_7s_scan_rule() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    for _ in 0..200 {
        let polygon = random_polygon(&mut rng, 16.0, 12.0);
        let points: Vec<V2> = polygon
            .vertices
            .iter()
            .map(|v| V2::new(v[0], v[1]))
            .collect();
        let mut ours = Vec::new();
        for y in 0..12 {
            for span in super::row_spans(&points, f64::from(y)) {
                for x in super::geometry::span_pixels(span, 16) {
                    ours.push([x, y as usize]);
                }
            }
        }
        assert_eq!(ours, covered_pixels(&points, 16, 12));
    }
}

#[test]
fn outputs_are_null_until_the_end() {
    for id in ["shadow.scanline", "shadow.volumes"] {
        let algorithm = crate::find(id).expect("registered");
        let json = serde_json::to_value(presets::chain()).expect("json");
        let mut run = algorithm.start(&json).expect("valid");
        assert_eq!(
            run.output(),
            serde_json::json!({"ids": null, "shadow": null})
        );
        run.seek(run.total_steps() - 1);
        assert!(run.output()["ids"].is_null() && run.output()["shadow"].is_null());
        run.seek(run.total_steps());
        let output = run.output();
        assert_eq!(output["ids"].as_array().map(Vec::len), Some(24));
        assert_eq!(output["shadow"][0].as_array().map(Vec::len), Some(32));
        assert!(
            run.total_steps() < 6000,
            "{id}: {} steps",
            run.total_steps()
        );
    }
}

#[test]
fn bad_input_names_the_field() {
    let good = serde_json::to_value(presets::cards()).expect("json");
    let with = |path: &[&str], value: Value| crate::testing::with_value(&good, path, value);
    let cases = [
        (with(&["light"], serde_json::json!([1e9, 0, 0])), "`light`"),
        // In the wall's plane z = 20, inside it.
        (with(&["light"], serde_json::json!([10, 10, 20])), "`light`"),
        (with(&["light"], serde_json::json!([1, 2])), "light"),
        (with(&["width"], serde_json::json!(200)), "`width`"),
        (with(&["height"], serde_json::json!(0)), "`height`"),
        (
            with(
                &["polygons", "1", "vertices"],
                serde_json::json!([[0, 0, 1], [1, 1, 1], [2, 2, 1]]),
            ),
            "`polygons[1].vertices`",
        ),
        (
            with(
                &["polygons", "1", "vertices", "0", "2"],
                serde_json::json!(7),
            ),
            "`polygons[1].vertices[0]`",
        ),
        (
            with(&["viewer"], serde_json::json!([0, 0, 1e12])),
            "`viewer[2]`",
        ),
        (with(&["shade"], serde_json::json!(1)), "shade"),
    ];
    for id in ["shadow.scanline", "shadow.volumes"] {
        let algorithm = crate::find(id).expect("registered");
        for (json, field) in &cases {
            let error = algorithm.start(json).err().expect("refused").to_string();
            assert!(error.contains(field), "{id}: {error} should name {field}");
        }
        let mut many = presets::cards();
        many.polygons = vec![many.polygons[1].clone(); 9];
        let error = algorithm
            .start(&serde_json::to_value(many).expect("json"))
            .err()
            .expect("refused")
            .to_string();
        assert!(error.contains("`polygons`"), "{error}");
    }
    // The eye plane must lie in front of the polygons, for the volumes' viewing rays.
    let behind = with(&["viewer"], serde_json::json!([16, 12, 8]));
    let error = crate::find("shadow.volumes")
        .expect("registered")
        .start(&behind)
        .err()
        .expect("refused")
        .to_string();
    assert!(error.contains("`viewer[2]`"), "{error}");
    // The scan-line algorithm does not use the viewer.
    assert!(
        crate::find("shadow.scanline")
            .expect("registered")
            .start(&behind)
            .is_ok()
    );
}
