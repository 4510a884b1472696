//! The hidden-line algorithms of script 7.1 against independent references.
//!
//! Back-face culling: the cube seen along each axis, the front half of centrally symmetric solids,
//! the balance of front and back projected areas (every closed surface), rays that cross as many
//! front as back faces, and, for convex solids, "front" meaning that a ray from the face's centroid
//! towards the viewer meets no other face.
//!
//! Appel: on random scenes of turned boxes and L-blocks, every edge is sampled and each sample's
//! visibility and quantitative invisibility are counted by brute force (every face tested for lying
//! strictly in front of the sample); the algorithm's visible segments and the QI of its pieces must
//! agree wherever a sample is not within 1e-6 of another edge's projection (where visibility can
//! change).

#![allow(
    clippy::float_cmp,
    reason = "zero components of exact axis directions are compared exactly on purpose"
)]

mod common;

use common::Rng;
use serde_json::{Value, json};
use stepwise_algorithms::hidden::PolygonSpec;
use stepwise_algorithms::hidden::appel::{Appel, AppelInput, Piece};
use stepwise_algorithms::hidden::backface::{Backface, BackfaceInput, Culled, Facing};
use stepwise_algorithms::hidden::polyhedra::{Polyhedron, cuboid, l_block};
use stepwise_core::{AlgorithmSpec, DVec2, DVec3, Registered, Run, Stepper};

// ---------------------------------------------------------------------------------------------
// Independent geometry.

fn points(spec: &PolygonSpec) -> Vec<DVec3> {
    spec.vertices
        .iter()
        .map(|v| DVec3::from_array(*v))
        .collect()
}

/// Twice the vector area of a polygon (sum of fan cross products): its outward normal times twice
/// its area.
fn area_vector(poly: &[DVec3]) -> DVec3 {
    (1..poly.len() - 1)
        .map(|i| (poly[i] - poly[0]).cross(poly[i + 1] - poly[0]))
        .sum()
}

/// How a ray meets a polygon.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Hit {
    /// Not at all (or only behind its origin, or edge-on).
    Miss,
    /// Within the margin of an edge: undecided.
    Near,
    /// Strictly inside, at this parameter.
    At(f64),
}

/// Where the ray `origin + t dir`, `t > 1e-9`, meets the inside of a convex polygon, at least
/// `margin` from its edges.
fn ray_hit(poly: &[DVec3], origin: DVec3, dir: DVec3, margin: f64) -> Hit {
    let normal = area_vector(poly).normalize();
    let denominator = normal.dot(dir);
    if denominator.abs() < 1e-12 {
        return Hit::Miss;
    }
    let t = normal.dot(poly[0] - origin) / denominator;
    if t <= 1e-9 {
        return Hit::Miss;
    }
    let at = origin + dir * t;
    let mut near = false;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let side = (b - a).cross(at - a).dot(normal) / (b - a).length();
        if side < -margin {
            return Hit::Miss;
        }
        if side <= margin {
            near = true;
        }
    }
    if near { Hit::Near } else { Hit::At(t) }
}

fn random_direction(rng: &mut Rng) -> DVec3 {
    loop {
        let d = DVec3::new(
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        );
        if d.length() > 0.1 && d.length() <= 1.0 {
            return d * rng.range(0.5, 3.0);
        }
    }
}

fn random_angles(rng: &mut Rng) -> [f64; 3] {
    [
        rng.range(-3.1, 3.1),
        rng.range(-3.1, 3.1),
        rng.range(-3.1, 3.1),
    ]
}

/// A random tetrahedron, oriented outward.
fn random_tetrahedron(rng: &mut Rng) -> Vec<PolygonSpec> {
    loop {
        let p: Vec<DVec3> = (0..4)
            .map(|_| {
                DVec3::new(
                    rng.range(-3.0, 3.0),
                    rng.range(-3.0, 3.0),
                    rng.range(-3.0, 3.0),
                )
            })
            .collect();
        let volume = (p[1] - p[0]).dot((p[2] - p[0]).cross(p[3] - p[0]));
        if volume.abs() < 2.0 {
            continue;
        }
        let centre = p.iter().copied().sum::<DVec3>() / 4.0;
        let faces = [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]];
        return faces
            .iter()
            .map(|&[a, b, c]| {
                let outward = (p[b] - p[a]).cross(p[c] - p[a]).dot(p[a] - centre) > 0.0;
                let order = if outward { [a, b, c] } else { [a, c, b] };
                PolygonSpec {
                    vertices: order.iter().map(|&i| p[i].to_array()).collect(),
                }
            })
            .collect();
    }
}

/// One to three turned boxes (or L-blocks when `l_blocks`) whose bounding spheres keep apart,
/// spread in depth so that they hide each other in the view along +z.
fn random_solids(rng: &mut Rng, count: usize, l_blocks: bool) -> Vec<PolygonSpec> {
    let mut spheres: Vec<(DVec3, f64)> = Vec::new();
    let mut faces = Vec::new();
    let mut attempts = 0;
    while spheres.len() < count && attempts < 500 {
        attempts += 1;
        let at = [
            rng.range(-3.0, 3.0),
            rng.range(-3.0, 3.0),
            rng.range(0.0, 24.0),
        ];
        let solid = if l_blocks && rng.int(0, 1) == 1 {
            l_block(at, random_angles(rng))
        } else {
            let half = [
                rng.range(0.6, 2.4),
                rng.range(0.6, 2.4),
                rng.range(0.6, 2.4),
            ];
            cuboid(at, half, random_angles(rng))
        };
        let centre = DVec3::from_array(at);
        let radius = solid
            .iter()
            .flat_map(|f| f.vertices.iter())
            .map(|v| DVec3::from_array(*v).distance(centre))
            .fold(0.0, f64::max);
        if spheres
            .iter()
            .all(|(c, r)| c.distance(centre) > r + radius + 0.1)
        {
            spheres.push((centre, radius));
            faces.extend(solid);
        }
    }
    faces
}

// ---------------------------------------------------------------------------------------------
// Back-face culling.

fn cull(input: &BackfaceInput) -> Vec<Culled> {
    let mut stepper = Backface::stepper(input).expect("valid input");
    let mut out = Vec::new();
    while stepper.step(&mut out).is_some() {}
    out
}

fn preset_input(polyhedron: Polyhedron, direction: DVec3) -> BackfaceInput {
    BackfaceInput {
        polyhedron: Some(polyhedron),
        faces: None,
        direction: Some(direction.to_array()),
    }
}

fn custom_input(faces: Vec<PolygonSpec>, direction: DVec3) -> BackfaceInput {
    BackfaceInput {
        polyhedron: None,
        faces: Some(faces),
        direction: Some(direction.to_array()),
    }
}

#[test]
fn the_cube_along_each_axis_has_one_front_and_four_edge_on_faces() {
    let faces = Polyhedron::Cube.faces();
    for axis in 0..3 {
        for sign in [1.0, -1.0] {
            let mut r = DVec3::ZERO;
            r[axis] = sign * 2.0;
            let out = cull(&preset_input(Polyhedron::Cube, r));
            let count = |f: Facing| out.iter().filter(|c| c.facing == f).count();
            assert_eq!(
                (
                    count(Facing::Front),
                    count(Facing::Back),
                    count(Facing::EdgeOn)
                ),
                (1, 1, 4),
                "R = {r}"
            );
            // The front face is the one whose outward side looks back along -R.
            let front = out
                .iter()
                .find(|c| c.facing == Facing::Front)
                .expect("one front face");
            let normal = area_vector(&points(&faces[front.face]));
            assert!(normal.dot(r) < 0.0 && normal.cross(r).length() == 0.0);
        }
    }
}

#[test]
fn centrally_symmetric_solids_are_half_front_for_any_direction() {
    let mut rng = Rng(0x5eed_0001);
    for polyhedron in [Polyhedron::Cube, Polyhedron::Icosahedron, Polyhedron::Boxes] {
        let total = polyhedron.faces().len();
        for _ in 0..100 {
            let r = random_direction(&mut rng);
            let out = cull(&preset_input(polyhedron, r));
            let front = out.iter().filter(|c| c.facing == Facing::Front).count();
            assert_eq!(front * 2, total, "{} R = {r}", polyhedron.name());
            assert!(out.iter().all(|c| c.facing != Facing::EdgeOn));
        }
    }
}

/// The solids of the culling tests: every preset and random turned boxes, L-blocks and tetrahedra.
fn culling_solids(rng: &mut Rng) -> Vec<(String, Vec<PolygonSpec>, bool)> {
    let mut solids: Vec<(String, Vec<PolygonSpec>, bool)> = Polyhedron::ALL
        .iter()
        .map(|p| {
            let convex = matches!(p, Polyhedron::Cube | Polyhedron::Icosahedron);
            (p.name().to_owned(), p.faces(), convex)
        })
        .collect();
    for index in 0..20 {
        solids.push((
            format!("tetrahedron {index}"),
            random_tetrahedron(rng),
            true,
        ));
        let angles = random_angles(rng);
        solids.push((
            format!("box {index}"),
            cuboid(
                [rng.range(-2.0, 2.0), 0.0, rng.range(0.0, 5.0)],
                [
                    rng.range(0.3, 3.0),
                    rng.range(0.3, 3.0),
                    rng.range(0.3, 3.0),
                ],
                angles,
            ),
            true,
        ));
        solids.push((
            format!("L-block {index}"),
            l_block([0.0, 1.0, 2.0], random_angles(rng)),
            false,
        ));
    }
    solids
}

#[test]
fn front_and_back_projected_areas_balance() {
    // A closed surface's vector area is zero: along R the front faces' shadows add up to the back
    // faces'. The culling must split the faces so that both sums agree.
    let mut rng = Rng(0x5eed_0002);
    for (name, faces, _) in culling_solids(&mut rng) {
        for _ in 0..10 {
            let r = random_direction(&mut rng).normalize();
            let out = cull(&custom_input(faces.clone(), r));
            let (mut front, mut back) = (0.0, 0.0);
            for culled in &out {
                let shadow = area_vector(&points(&faces[culled.face])).dot(r) / 2.0;
                match culled.facing {
                    Facing::Front => {
                        assert!(shadow < 0.0, "{name}");
                        front -= shadow;
                    }
                    Facing::Back | Facing::EdgeOn => back += shadow,
                }
            }
            assert!(front > 0.0, "{name}: some face is front-facing");
            assert!(
                (front - back).abs() <= 1e-9 * front,
                "{name} R = {r}: {front} vs {back}"
            );
        }
    }
}

#[test]
fn a_ray_along_r_meets_as_many_front_as_back_faces() {
    let mut rng = Rng(0x5eed_0003);
    let mut rays = 0;
    for (name, faces, _) in culling_solids(&mut rng) {
        let polys: Vec<Vec<DVec3>> = faces.iter().map(points).collect();
        let (lo, hi) = polys.iter().flatten().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(*p), hi.max(*p)),
        );
        for _ in 0..5 {
            let r = random_direction(&mut rng).normalize();
            let out = cull(&custom_input(faces.clone(), r));
            'ray: for _ in 0..40 {
                let through = DVec3::new(
                    rng.range(lo.x, hi.x),
                    rng.range(lo.y, hi.y),
                    rng.range(lo.z, hi.z),
                );
                let origin = through - r * 100.0;
                let (mut front, mut back) = (0, 0);
                for culled in &out {
                    match ray_hit(&polys[culled.face], origin, r, 1e-7) {
                        Hit::Near => continue 'ray,
                        Hit::Miss => {}
                        Hit::At(_) if culled.facing == Facing::Front => front += 1,
                        Hit::At(_) => back += 1,
                    }
                }
                assert_eq!(front, back, "{name} R = {r} through {through}");
                rays += 1;
            }
        }
    }
    assert!(rays > 5000, "{rays} rays tested");
}

#[test]
fn on_convex_solids_front_faces_are_those_seen_from_their_centroid() {
    // Independent visibility: from a face's centroid, a ray towards the viewer (along -R) leaves a
    // convex solid at once for a front face and must cross another face for a back face.
    let mut rng = Rng(0x5eed_0004);
    let mut faces_checked = 0;
    for (name, faces, convex) in culling_solids(&mut rng) {
        if !convex {
            continue;
        }
        let polys: Vec<Vec<DVec3>> = faces.iter().map(points).collect();
        for _ in 0..10 {
            let r = random_direction(&mut rng);
            let out = cull(&custom_input(faces.clone(), r));
            for culled in &out {
                let poly = &polys[culled.face];
                let normal = area_vector(poly).normalize();
                if normal.dot(r.normalize()).abs() < 1e-6 {
                    continue;
                }
                let centroid = poly.iter().copied().sum::<DVec3>() / poly.len() as f64;
                let blocked = polys.iter().enumerate().any(|(other, p)| {
                    other != culled.face && matches!(ray_hit(p, centroid, -r, 1e-9), Hit::At(_))
                });
                assert_eq!(
                    culled.facing == Facing::Front,
                    !blocked,
                    "{name} face {} R = {r}",
                    culled.face
                );
                faces_checked += 1;
            }
        }
    }
    assert!(faces_checked > 1000, "{faces_checked}");
}

#[test]
fn backface_output_appears_when_every_face_is_classified() {
    let input = Backface::example_input();
    let mut run = Registered::<Backface>::run(input).expect("valid");
    let total = run.total_steps();
    assert_eq!(total, 20 + 2, "one step for R, one per face, one to sum up");
    run.seek(total - 2);
    assert_eq!(run.output(), json!({"front": null, "back": null}));
    run.seek(total);
    let output = run.output();
    let front = output["front"].as_array().expect("a list").len();
    let back = output["back"].as_array().expect("a list").len();
    assert_eq!((front, back), (10, 10));
}

fn start(input: &Value) -> Result<Box<dyn Run>, String> {
    Registered::<Backface>::boxed()
        .start(input)
        .map_err(|e| e.to_string())
}

#[test]
fn bad_backface_input_names_the_field() {
    let cube = serde_json::to_value(Polyhedron::Cube.faces()).expect("json");
    let cases = [
        (
            json!({"polyhedron": "cube", "direction": [0, 0, 0]}),
            "direction",
        ),
        (
            json!({"polyhedron": "cube", "direction": [0, 1e9, 0]}),
            "direction[1]",
        ),
        (json!({"polyhedron": "dodecahedron"}), "polyhedron"),
        (json!({"polyhedron": "cube", "faces": cube}), "faces"),
        (json!({}), "polyhedron"),
        (json!({"polyhedron": "cube", "colour": 3}), "colour"),
        (
            json!({"faces": cube.as_array().expect("list")[..5]}),
            "not closed",
        ),
        (
            json!({"faces": [
                {"vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0.5], [0, 1, 0]]},
                {"vertices": [[0, 0, 0], [1, 0, 0], [0, 0, 1]]},
                {"vertices": [[0, 0, 0], [1, 0, 0], [0, 0, 1]]},
                {"vertices": [[0, 0, 0], [1, 0, 0], [0, 0, 1]]}
            ]}),
            "not planar",
        ),
    ];
    for (input, expected) in cases {
        let error = start(&input).err().unwrap_or_default();
        assert!(error.contains(expected), "{input}: {error}");
    }
}

// ---------------------------------------------------------------------------------------------
// Appel.

fn appel_pieces(faces: Vec<PolygonSpec>) -> (Vec<Piece>, usize, Vec<String>) {
    let input = AppelInput {
        polyhedron: None,
        faces: Some(faces),
    };
    let mut stepper = Appel::stepper(&input).expect("valid scene");
    let mut out = Vec::new();
    let mut steps = 0;
    let mut notes = Vec::new();
    while stepper.step(&mut out).is_some() {
        steps += 1;
        let narration = stepper.info().narration;
        if narration.contains("degenerate") {
            notes.push(narration);
        }
    }
    (out, steps, notes)
}

fn segment_distance(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let t = if ab.length_squared() == 0.0 {
        0.0
    } else {
        ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
    };
    (a + ab * t).distance(p)
}

/// Whether the projection of convex `poly` strictly contains `p` (at least `margin` inside).
fn projection_contains(poly: &[DVec3], p: DVec2, margin: f64) -> bool {
    let flat: Vec<DVec2> = poly.iter().map(|v| v.truncate()).collect();
    let mut sign = 0.0;
    for i in 0..flat.len() {
        let (a, b) = (flat[i], flat[(i + 1) % flat.len()]);
        let side = (b - a).perp_dot(p - a) / (b - a).length();
        if side.abs() <= margin {
            return false;
        }
        if sign == 0.0 {
            sign = side.signum();
        } else if side.signum() != sign {
            return false;
        }
    }
    true
}

/// Depth of the polygon's plane over an image point.
fn depth(poly: &[DVec3], p: DVec2) -> f64 {
    let n = area_vector(poly);
    poly[0].z - (n.x * (p.x - poly[0].x) + n.y * (p.y - poly[0].y)) / n.z
}

struct Tally {
    samples: usize,
    visible: usize,
    hidden_by_two: usize,
}

/// Compares the run on `faces` with the brute force at 64 samples per edge.
fn check_against_brute_force(faces: &[PolygonSpec], label: &str, tally: &mut Tally) {
    let (pieces, steps, notes) = appel_pieces(faces.to_vec());
    assert!(notes.is_empty(), "{label}: {notes:?}");
    assert!(steps < 5000, "{label}: {steps} steps");
    let polys: Vec<Vec<DVec3>> = faces.iter().map(points).collect();
    let front: Vec<bool> = polys.iter().map(|p| area_vector(p).z < 0.0).collect();
    // Every edge once, with whether one of its faces is front-facing.
    let mut edges: Vec<(DVec3, DVec3, bool)> = Vec::new();
    for (index, poly) in polys.iter().enumerate() {
        for i in 0..poly.len() {
            let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
            match edges
                .iter_mut()
                .find(|(p, q, _)| (*p == a && *q == b) || (*p == b && *q == a))
            {
                Some(edge) => edge.2 |= front[index],
                None => edges.push((a, b, front[index])),
            }
        }
    }
    for (index, &(a, b, of_front_face)) in edges.iter().enumerate() {
        for k in 0..64 {
            let t = (f64::from(k) + 0.5) / 64.0;
            let p = a + (b - a) * t;
            let flat = p.truncate();
            let near_other_edge = edges.iter().enumerate().any(|(other, &(c, d, _))| {
                other != index && segment_distance(flat, c.truncate(), d.truncate()) < 1e-6
            });
            if near_other_edge {
                continue;
            }
            // Faces strictly in front of the sample, counted among the front faces (the QI), and
            // any face at all (visibility).
            let in_front = |face: usize| {
                projection_contains(&polys[face], flat, 1e-9)
                    && depth(&polys[face], flat) < p.z - 1e-9
            };
            let qi = (0..polys.len())
                .filter(|&f| front[f] && in_front(f))
                .count();
            let blocked = (0..polys.len()).any(in_front);
            let visible = of_front_face && !blocked;
            let on_visible = pieces
                .iter()
                .any(|piece| piece.qi == 0 && segment_distance(flat, piece.from, piece.to) < 1e-7);
            assert_eq!(
                on_visible, visible,
                "{label}: edge {a} - {b} at t = {t}: brute force says visible = {visible}"
            );
            if of_front_face {
                let piece = pieces
                    .iter()
                    .find(|piece| segment_distance(flat, piece.from, piece.to) < 1e-7)
                    .unwrap_or_else(|| panic!("{label}: no piece covers {p}"));
                assert_eq!(piece.qi, qi as i64, "{label}: QI at {p}");
                tally.hidden_by_two += usize::from(qi >= 2);
            } else {
                assert!(
                    blocked,
                    "{label}: an edge between back faces is hidden at {p}"
                );
            }
            tally.samples += 1;
            tally.visible += usize::from(visible);
        }
    }
}

#[test]
fn appel_matches_the_brute_force_on_random_boxes() {
    let mut rng = Rng(0x5eed_0005);
    let mut tally = Tally {
        samples: 0,
        visible: 0,
        hidden_by_two: 0,
    };
    for scene in 0..60 {
        let count = 1 + scene % 3;
        let faces = random_solids(&mut rng, count, false);
        check_against_brute_force(&faces, &format!("boxes scene {scene}"), &mut tally);
    }
    assert!(tally.samples > 50_000, "{} samples", tally.samples);
    // The scenes hide a good share, sometimes behind two faces.
    assert!(tally.visible * 10 < tally.samples * 9 && tally.visible * 4 > tally.samples);
    assert!(tally.hidden_by_two > 100, "{}", tally.hidden_by_two);
}

#[test]
fn appel_matches_the_brute_force_on_l_blocks_and_the_presets() {
    let mut rng = Rng(0x5eed_0006);
    let mut tally = Tally {
        samples: 0,
        visible: 0,
        hidden_by_two: 0,
    };
    let mut retests = 0;
    for scene in 0..60 {
        let count = 1 + scene % 2;
        let faces = random_solids(&mut rng, count, true);
        check_against_brute_force(&faces, &format!("L-block scene {scene}"), &mut tally);
        let input = AppelInput {
            polyhedron: None,
            faces: Some(faces),
        };
        let run = Registered::<Appel>::run(input).expect("valid");
        retests += run.events().iter().filter(|e| e.line == 4).count();
    }
    // The vertex special case (line 4) comes up on these non-convex solids.
    assert!(retests > 5, "{retests} re-tests");
    for polyhedron in Polyhedron::ALL {
        check_against_brute_force(&polyhedron.faces(), polyhedron.name(), &mut tally);
    }
}

/// Boxes packed close together, in depth too, kept when they do not penetrate (as the input
/// validation decides): crossings where the two edges are nearly at the same depth, and boxes
/// touching or inside others.
fn packed_boxes(rng: &mut Rng, count: usize) -> Vec<PolygonSpec> {
    loop {
        let mut faces = Vec::new();
        for _ in 0..count {
            let at = [
                rng.range(-2.0, 2.0),
                rng.range(-2.0, 2.0),
                rng.range(0.0, 4.0),
            ];
            let half = [
                rng.range(0.4, 2.0),
                rng.range(0.4, 2.0),
                rng.range(0.2, 1.0),
            ];
            faces.extend(cuboid(at, half, random_angles(rng)));
        }
        let input = AppelInput {
            polyhedron: None,
            faces: Some(faces.clone()),
        };
        if Appel::stepper(&input).is_ok() {
            return faces;
        }
    }
}

#[test]
fn appel_matches_the_brute_force_on_packed_boxes() {
    let mut rng = Rng(0x5eed_0007);
    let mut tally = Tally {
        samples: 0,
        visible: 0,
        hidden_by_two: 0,
    };
    for scene in 0..60 {
        let faces = packed_boxes(&mut rng, 2 + scene % 2);
        check_against_brute_force(&faces, &format!("packed scene {scene}"), &mut tally);
    }
    assert!(tally.samples > 50_000, "{} samples", tally.samples);
}

#[test]
fn the_presets_show_the_special_case_and_two_layers() {
    let l_block = AppelInput {
        polyhedron: Some(Polyhedron::LBlock),
        faces: None,
    };
    let run = Registered::<Appel>::run(l_block).expect("valid");
    assert!(run.events().iter().any(|e| e.line == 4), "a re-test step");
    let (pieces, _, _) = appel_pieces(Polyhedron::Boxes.faces());
    assert!(pieces.iter().any(|p| p.qi == 2), "QI 2 somewhere");
}

#[test]
fn appel_output_grows_by_prefixes() {
    let mut run = Registered::<Appel>::run(Appel::example_input()).expect("valid");
    let total = run.total_steps();
    assert!(total < 200, "{total} steps");
    run.seek(total);
    let last = run.output()["visible"].as_array().expect("a list").clone();
    assert!(!last.is_empty());
    let mut previous = 0;
    for step in 0..=total {
        run.seek(step);
        let now = run.output()["visible"].as_array().expect("a list").clone();
        assert_eq!(now[..], last[..now.len()], "step {step}");
        assert!(now.len() >= previous);
        previous = now.len();
    }
}

#[test]
fn bad_appel_input_is_refused() {
    let appel = Registered::<Appel>::boxed();
    let mut two = cuboid([0.0; 3], [1.0; 3], [0.0; 3]);
    two.extend(cuboid([0.5, 0.5, 0.5], [1.0; 3], [0.3, 0.2, 0.1]));
    let cases = [
        (json!({"faces": two}), "penetrate"),
        (
            json!({"polyhedron": "boxes", "direction": [0, 0, 1]}),
            "direction",
        ),
        (
            json!({"faces": [{"vertices": [[0, 0, 0], [1, 0, 0], [2, 0, 0]]}]}),
            "faces",
        ),
    ];
    for (input, expected) in cases {
        let error = appel
            .start(&input)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(error.contains(expected), "{input}: {error}");
    }
}
