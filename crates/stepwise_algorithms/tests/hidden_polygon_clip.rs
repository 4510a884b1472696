//! The concave polygon clipper of the Weiler-Atherton algorithm (`hidden::polygon_clip`): on random
//! pairs of simple, often concave polygons the area inside agrees with an exact reference in
//! rationals (integer vertices, many of them on each other's edges) or an independent floating
//! reference, inside and outside add up to the subject, every part is simple, counter-clockwise and
//! where it belongs, and parts do not overlap; degenerate pairs (identical, shared edges, touching
//! vertices, holes) and pieces of earlier clips used again as subjects and as clip polygons.

mod common;
mod overlap_reference;

use common::Rng;
use overlap_reference::{
    IPoint, area, area_in_convex, is_simple, is_simple_exact, shared_area, shared_area_exact,
    touch, twice_area_exact,
};
use stepwise_algorithms::hidden::polygon_clip::{ClipParts, clip_polygon, signed_area};
use stepwise_core::DVec2;

fn real(points: &[IPoint]) -> Vec<DVec2> {
    points
        .iter()
        .map(|p| DVec2::new(p[0] as f64, p[1] as f64))
        .collect()
}

fn total(parts: &[Vec<DVec2>]) -> f64 {
    parts.iter().map(|p| area(p)).sum()
}

/// A random simple polygon with integer vertices in `0..=size`: star-shaped around a random centre
/// in the middle half with random radii (so often concave), retried until it is simple.
fn random_star(rng: &mut Rng, size: i64) -> Vec<IPoint> {
    loop {
        let count = rng.int(3, 12) as usize;
        // Centres in the middle half, so that most pairs overlap.
        let (lo, hi) = (size as f64 * 0.25, size as f64 * 0.75);
        let (cx, cy) = (rng.range(lo, hi), rng.range(lo, hi));
        let radius = rng.range(size as f64 * 0.15, size as f64 * 0.6);
        let mut angles: Vec<f64> = (0..count)
            .map(|_| rng.range(0.0, std::f64::consts::TAU))
            .collect();
        angles.sort_by(f64::total_cmp);
        let points: Vec<IPoint> = angles
            .iter()
            .map(|a| {
                let r = radius * rng.range(0.25, 1.0);
                [
                    ((cx + r * a.cos()).round() as i64).clamp(0, size),
                    ((cy + r * a.sin()).round() as i64).clamp(0, size),
                ]
            })
            .collect();
        let mut points = points;
        points.dedup();
        if is_simple_exact(&points) {
            if rng.int(0, 1) == 0 {
                points.reverse();
            }
            return points;
        }
    }
}

/// A random simple star-shaped polygon with real vertices, retried until simple (a gap of more
/// than half a turn between angles can make the closing edge cross others).
fn random_real_star(rng: &mut Rng, size: f64) -> Vec<DVec2> {
    loop {
        let count = rng.int(3, 14) as usize;
        let (cx, cy) = (rng.range(0.0, size), rng.range(0.0, size));
        let radius = rng.range(size * 0.15, size * 0.6);
        let mut angles: Vec<f64> = (0..count)
            .map(|_| rng.range(0.0, std::f64::consts::TAU))
            .collect();
        angles.sort_by(f64::total_cmp);
        angles.dedup_by(|a, b| (*a - *b).abs() < 1e-3);
        let points: Vec<DVec2> = angles
            .iter()
            .map(|a| {
                let r = radius * rng.range(0.2, 1.0);
                DVec2::new(cx + r * a.cos(), cy + r * a.sin())
            })
            .collect();
        if points.len() >= 3 && area(&points).abs() > 1e-3 && is_simple(&points, 1e-6) {
            return points;
        }
    }
}

/// Checks everything that holds for any clip of `subject` against `clip`, given the exact area
/// inside; returns a description of the first failure.
fn check_parts(
    subject: &[DVec2],
    clip: &[DVec2],
    parts: &ClipParts,
    expected_inside: f64,
    tolerance: f64,
) -> Result<(), String> {
    check_parts_with(subject, clip, parts, expected_inside, tolerance, 1e-7)
}

/// [`check_parts`], with parts simple up to `simple_eps` (no vertex closer to an edge).
fn check_parts_with(
    subject: &[DVec2],
    clip: &[DVec2],
    parts: &ClipParts,
    expected_inside: f64,
    tolerance: f64,
    simple_eps: f64,
) -> Result<(), String> {
    let subject_area = area(subject).abs();
    let inside = total(&parts.inside);
    let outside = total(&parts.outside);
    if (inside - expected_inside).abs() > tolerance {
        return Err(format!(
            "area inside {inside} but the reference says {expected_inside}"
        ));
    }
    if (inside + outside - subject_area).abs() > tolerance {
        return Err(format!(
            "inside {inside} + outside {outside} != subject {subject_area}"
        ));
    }
    for (kind, list) in [("inside", &parts.inside), ("outside", &parts.outside)] {
        for piece in list {
            let a = area(piece);
            if a <= 0.0 {
                return Err(format!(
                    "an {kind} part is not counter-clockwise: {piece:?}"
                ));
            }
            if !is_simple(piece, simple_eps) {
                return Err(format!("an {kind} part is not simple: {piece:?}"));
            }
            let in_subject = shared_area(piece, subject);
            if (in_subject - a).abs() > tolerance {
                return Err(format!(
                    "an {kind} part sticks out of the subject ({in_subject} of {a}): {piece:?}"
                ));
            }
            let in_clip = shared_area(piece, clip);
            let expected = if kind == "inside" { a } else { 0.0 };
            if (in_clip - expected).abs() > tolerance {
                return Err(format!(
                    "an {kind} part has {in_clip} of its {a} inside the clip polygon: {piece:?}"
                ));
            }
        }
        for (i, a) in list.iter().enumerate() {
            for b in &list[i + 1..] {
                let overlap = shared_area(a, b);
                if overlap.abs() > tolerance {
                    return Err(format!("two {kind} parts overlap by {overlap}"));
                }
            }
        }
    }
    Ok(())
}

#[test]
fn integer_pairs_match_the_exact_reference() {
    // On small grids vertices fall on each other's edges and edges overlap all the time.
    let mut rng = Rng(0x5eed_c11f);
    let (mut concave, mut touching, mut overlapping) = (0, 0, 0);
    for case in 0..1500 {
        let size = [6, 10, 24, 40][case % 4];
        let (s, c) = (random_star(&mut rng, size), random_star(&mut rng, size));
        let parts = clip_polygon(&real(&s), &real(&c));
        let expected = shared_area_exact(&s, &c);
        if let Err(problem) = check_parts(&real(&s), &real(&c), &parts, expected, 1e-7) {
            panic!("case {case}: S = {s:?}, C = {c:?}: {problem}");
        }
        if !is_convex(&real(&s)) && !is_convex(&real(&c)) {
            concave += 1;
        }
        touching += usize::from(touch(&s, &c));
        overlapping += usize::from(expected > 0.0);
    }
    println!("{concave} pairs both concave, {touching} touching, {overlapping} overlapping");
    assert!(
        concave > 250,
        "only {concave} pairs had both polygons concave"
    );
    assert!(
        touching > 300,
        "only {touching} pairs had a vertex on the other's outline"
    );
    assert!(overlapping > 900, "only {overlapping} pairs overlapped");
}

fn is_convex(points: &[DVec2]) -> bool {
    let n = points.len();
    let sign = area(points).signum();
    (0..n).all(|i| {
        let (a, b, c) = (points[i], points[(i + 1) % n], points[(i + 2) % n]);
        (b - a).perp_dot(c - b) * sign >= 0.0
    })
}

#[test]
fn real_pairs_match_the_floating_reference() {
    let mut rng = Rng(0xf1_0a7);
    for case in 0..300 {
        let (s, c) = (
            random_real_star(&mut rng, 30.0),
            random_real_star(&mut rng, 30.0),
        );
        let parts = clip_polygon(&s, &c);
        let expected = shared_area(&s, &c);
        if let Err(problem) = check_parts(&s, &c, &parts, expected, 1e-7) {
            panic!("case {case}: S = {s:?}, C = {c:?}: {problem}");
        }
    }
}

#[test]
fn convex_clip_polygons_match_half_plane_clipping() {
    let mut rng = Rng(0xc0_47e7);
    for case in 0..300 {
        let s = random_real_star(&mut rng, 30.0);
        // A convex polygon: points on an ellipse in angle order.
        let count = rng.int(3, 8) as usize;
        let (cx, cy, rx, ry) = (
            rng.range(5.0, 25.0),
            rng.range(5.0, 25.0),
            rng.range(3.0, 15.0),
            rng.range(3.0, 15.0),
        );
        let mut angles: Vec<f64> = (0..count)
            .map(|_| rng.range(0.0, std::f64::consts::TAU))
            .collect();
        angles.sort_by(f64::total_cmp);
        angles.dedup_by(|a, b| (*a - *b).abs() < 0.05);
        if angles.len() < 3 {
            continue;
        }
        let c: Vec<DVec2> = angles
            .iter()
            .map(|a| DVec2::new(cx + rx * a.cos(), cy + ry * a.sin()))
            .collect();
        let parts = clip_polygon(&s, &c);
        let mut s_ccw = s.clone();
        if area(&s_ccw) < 0.0 {
            s_ccw.reverse();
        }
        let expected = area_in_convex(&s_ccw, &c);
        if let Err(problem) = check_parts(&s, &c, &parts, expected, 1e-7) {
            panic!("case {case}: S = {s:?}, C = {c:?}: {problem}");
        }
    }
}

fn square(x: f64, y: f64, size: f64) -> Vec<DVec2> {
    vec![
        DVec2::new(x, y),
        DVec2::new(x + size, y),
        DVec2::new(x + size, y + size),
        DVec2::new(x, y + size),
    ]
}

#[test]
fn degenerate_pairs() {
    let mut rng = Rng(0xde_9e7);
    for case in 0..200 {
        let s = random_star(&mut rng, 16);
        let sr = real(&s);
        let s_area = f64::abs(twice_area_exact(&s) as f64) / 2.0;
        // Identical, and identical in the other orientation with an extra vertex on an edge.
        let mut reversed = sr.clone();
        reversed.insert(1, (sr[0] + sr[1]) / 2.0);
        reversed.reverse();
        for clip in [sr.clone(), reversed] {
            let parts = clip_polygon(&sr, &clip);
            check_parts(&sr, &clip, &parts, s_area, 1e-7)
                .unwrap_or_else(|p| panic!("case {case} identical: {p}"));
            assert!(parts.outside.is_empty(), "case {case}: {:?}", parts.outside);
        }
        // A wedge of the star sharing a run of its edges (and two vertices with it).
        let n = s.len();
        let from = rng.int(0, n as i64 - 1) as usize;
        let len = rng.int(1, n as i64 - 1) as usize;
        let centroid = s
            .iter()
            .fold([0, 0], |acc, p| [acc[0] + p[0], acc[1] + p[1]]);
        let centre = [centroid[0] / n as i64, centroid[1] / n as i64];
        let mut wedge = vec![centre];
        wedge.extend((0..=len).map(|k| s[(from + k) % n]));
        if is_simple_exact(&wedge) {
            let expected = shared_area_exact(&s, &wedge);
            for (subject, clip) in [(&s, &wedge), (&wedge, &s)] {
                let (subject, clip) = (real(subject), real(clip));
                let parts = clip_polygon(&subject, &clip);
                check_parts(&subject, &clip, &parts, expected, 1e-7)
                    .unwrap_or_else(|p| panic!("case {case} wedge {wedge:?} of {s:?}: {p}"));
            }
        }
        // Moved by whole units: edges overlap in part, vertices fall on edges.
        let (dx, dy) = (rng.int(-3, 3), rng.int(-3, 3));
        let moved: Vec<IPoint> = s.iter().map(|p| [p[0] + dx, p[1] + dy]).collect();
        let parts = clip_polygon(&sr, &real(&moved));
        check_parts(
            &sr,
            &real(&moved),
            &parts,
            shared_area_exact(&s, &moved),
            1e-7,
        )
        .unwrap_or_else(|p| panic!("case {case} moved by ({dx}, {dy}): {s:?}: {p}"));
    }
}

/// The polygon with every coordinate moved by up to `amount`.
fn jitter(rng: &mut Rng, points: &[DVec2], amount: f64) -> Vec<DVec2> {
    points
        .iter()
        .map(|p| *p + DVec2::new(rng.range(-amount, amount), rng.range(-amount, amount)))
        .collect()
}

#[test]
fn nearly_degenerate_pairs() {
    // Rounding leaves pieces whose vertices lie almost, not exactly, on each other's edges: the
    // degenerate integer pairs again, every vertex moved a little.
    let mut rng = Rng(0x0a1_3057);
    for case in 0..300 {
        let s = random_star(&mut rng, 12);
        let (dx, dy) = (rng.int(-2, 2), rng.int(-2, 2));
        let c: Vec<IPoint> = if case % 2 == 0 {
            s.iter().map(|p| [p[0] + dx, p[1] + dy]).collect()
        } else {
            random_star(&mut rng, 12)
        };
        let expected = shared_area_exact(&s, &c);
        // Within the tolerance, around it and beyond it.
        let amount = [1e-11, 1e-8, 3e-8, 1e-7][case % 4];
        let (sj, cj) = (
            jitter(&mut rng, &real(&s), amount),
            jitter(&mut rng, &real(&c), amount),
        );
        let parts = clip_polygon(&sj, &cj);
        // Features as small as the jitter are real, so simplicity is checked more finely.
        check_parts_with(&sj, &cj, &parts, expected, 1e-6, amount / 100.0)
            .unwrap_or_else(|p| panic!("case {case}: S = {s:?}, C = {c:?}: {p}"));
    }
}

#[test]
fn holes_and_containment() {
    let big = square(0.0, 0.0, 10.0);
    let small = square(3.0, 4.0, 2.0);
    // The small one inside: its area inside, the rest outside as simple polygons (no hole).
    let parts = clip_polygon(&big, &small);
    check_parts(&big, &small, &parts, 4.0, 1e-9).expect("a hole");
    assert!(parts.outside.len() >= 2);
    // The big one around: all inside.
    let parts = clip_polygon(&small, &big);
    check_parts(&small, &big, &parts, 4.0, 1e-9).expect("contained");
    assert!(parts.outside.is_empty());
    // Touching the outline from inside at a vertex, and along an edge.
    for clip in [
        vec![
            DVec2::new(5.0, 0.0),
            DVec2::new(7.0, 3.0),
            DVec2::new(3.0, 3.0),
        ],
        square(0.0, 4.0, 2.0),
        square(4.0, 4.0, 2.0),
    ] {
        let expected = area(&clip);
        let parts = clip_polygon(&big, &clip);
        check_parts(&big, &clip, &parts, expected, 1e-9).expect("touching");
    }
    // A concave clip polygon making two holes.
    let comb = vec![
        DVec2::new(2.0, 2.0),
        DVec2::new(8.0, 2.0),
        DVec2::new(8.0, 8.0),
        DVec2::new(6.0, 8.0),
        DVec2::new(6.0, 3.0),
        DVec2::new(4.0, 3.0),
        DVec2::new(4.0, 8.0),
        DVec2::new(2.0, 8.0),
    ];
    let holes = clip_polygon(&big, &comb);
    check_parts(&big, &comb, &holes, area(&comb), 1e-9).expect("a concave hole");
    // Disjoint, and sharing a corner only.
    for clip in [square(20.0, 0.0, 3.0), square(10.0, 10.0, 3.0)] {
        let parts = clip_polygon(&big, &clip);
        assert!(parts.inside.is_empty());
        assert_eq!(parts.outside.len(), 1);
        assert!((total(&parts.outside) - 100.0).abs() < 1e-9);
    }
    // Degenerate inputs: no panic, sensible parts.
    let line = vec![DVec2::ZERO, DVec2::new(1.0, 1.0), DVec2::new(2.0, 2.0)];
    assert_eq!(clip_polygon(&line, &big), ClipParts::default());
    assert_eq!(clip_polygon(&big, &line).outside.len(), 1);
    let nan = vec![DVec2::ZERO, DVec2::new(f64::NAN, 1.0), DVec2::new(2.0, 0.0)];
    assert_eq!(clip_polygon(&nan, &big), ClipParts::default());
    assert!((signed_area(&big) - 100.0).abs() < 1e-12);
}

#[test]
fn pieces_of_clips_clip_again() {
    // Weiler-Atherton clips pieces of earlier clips, and against them: they share edges and
    // vertices with each other and with the polygons they came from.
    let mut rng = Rng(0x0091_ece5);
    for case in 0..120 {
        let s = real(&random_star(&mut rng, 24));
        let c1 = real(&random_star(&mut rng, 24));
        let c2 = real(&random_star(&mut rng, 24));
        let first = clip_polygon(&s, &c1);
        for piece in first.inside.iter().chain(&first.outside) {
            for (subject, clip) in [(piece, &c2), (&c2, piece), (piece, &s), (&s, piece)] {
                let parts = clip_polygon(subject, clip);
                let expected = shared_area(subject, clip);
                check_parts(subject, clip, &parts, expected, 1e-7).unwrap_or_else(|p| {
                    panic!("case {case}: subject {subject:?}, clip {clip:?}: {p}")
                });
            }
        }
        // The pieces against each other: they do not overlap, so nothing is inside.
        for a in first.inside.iter().chain(&first.outside) {
            for b in first.inside.iter().chain(&first.outside) {
                if std::ptr::eq(a, b) {
                    continue;
                }
                let parts = clip_polygon(a, b);
                assert!(
                    total(&parts.inside).abs() < 1e-7,
                    "case {case}: pieces {a:?} and {b:?} overlap by {}",
                    total(&parts.inside)
                );
            }
        }
    }
}
