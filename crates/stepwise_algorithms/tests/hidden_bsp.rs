//! The BSP tree (script 7.2.3): tree invariants, the traversal order as a painter's order for viewers
//! at random points (checked along random rays from the viewer), the image for the default viewer
//! against the nearest face at each pixel centre, the presets, and the run's bookkeeping.

#![allow(
    clippy::many_single_char_names,
    reason = "rays and planes are named as in geometry: n, t, p, a, b"
)]

mod common;

use common::visible;
use common::{Rng, cyclic_triple, random_scene};
use stepwise_algorithms::hidden::bsp::{
    Bsp, BspInput, BspItem, BspStepper, BspTree, Class, Piece, RootChoice, Side, presets,
};
use stepwise_algorithms::hidden::{PolygonSpec, Viewer};
use stepwise_core::{AlgorithmSpec, DVec3, Registered, Stepper};

const W: u32 = 32;
const H: u32 = 24;

fn input(polygons: Vec<Vec<[f64; 3]>>, viewer: Option<[f64; 3]>, root: RootChoice) -> BspInput {
    BspInput {
        width: W,
        height: H,
        polygons: polygons
            .into_iter()
            .map(|vertices| PolygonSpec { vertices })
            .collect(),
        viewer,
        root,
    }
}

/// Runs the stepper to the end: the items and the final stepper.
fn run(input: &BspInput) -> (Vec<BspItem>, BspStepper) {
    let mut stepper = Bsp::stepper(input).expect("valid input");
    let mut out = Vec::new();
    let mut steps = 0;
    while stepper.step(&mut out).is_some() {
        steps += 1;
        assert!(steps < 1_000_000, "runaway run");
    }
    (out, stepper)
}

fn drawn(items: &[BspItem]) -> Vec<Piece> {
    items
        .iter()
        .filter_map(|item| match item {
            BspItem::Draw { piece, .. } => Some(piece.clone()),
            BspItem::Split { .. } => None,
        })
        .collect()
}

/// Where the ray `from + t * direction` meets the piece strictly inside (at least `margin` from
/// every edge), as `t > 0`.
fn hit(piece: &Piece, from: DVec3, direction: DVec3, margin: f64) -> Option<f64> {
    let n = piece.plane.normal;
    let denominator = n.dot(direction);
    if denominator.abs() < 1e-12 {
        return None;
    }
    let t = -piece.plane.value(from) / denominator;
    if t <= 1e-9 {
        return None;
    }
    let p = from + direction * t;
    let unit = n.normalize();
    let count = piece.vertices.len();
    for i in 0..count {
        let (a, b) = (piece.vertices[i], piece.vertices[(i + 1) % count]);
        let edge = b - a;
        if edge.length() < 1e-12 {
            continue;
        }
        // The vertex order runs counter-clockwise about the normal: the inside is on the left.
        if edge.cross(p - a).dot(unit) / edge.length() < margin {
            return None;
        }
    }
    Some(t)
}

/// A random point inside a piece: a random convex combination of its vertices.
fn inside(rng: &mut Rng, piece: &Piece) -> DVec3 {
    let weights: Vec<f64> = piece
        .vertices
        .iter()
        .map(|_| rng.range(0.05, 1.0))
        .collect();
    let total: f64 = weights.iter().sum();
    piece
        .vertices
        .iter()
        .zip(&weights)
        .map(|(v, w)| *v * (*w / total))
        .sum()
}

/// Checks along `rays` random rays from `viewer` through random points of drawn pieces that every
/// piece drawn later is at least as near along the ray as every piece drawn before it. Returns how
/// many rays met two or more pieces.
fn check_painter_order(
    rng: &mut Rng,
    order: &[Piece],
    viewer: DVec3,
    rays: usize,
    case: &str,
) -> usize {
    let mut informative = 0;
    for _ in 0..rays {
        let target = &order[rng.int(0, order.len() as i64 - 1) as usize];
        let direction = inside(rng, target) - viewer;
        let hits: Vec<(usize, f64)> = order
            .iter()
            .enumerate()
            .filter_map(|(k, piece)| hit(piece, viewer, direction, 1e-7).map(|t| (k, t)))
            .collect();
        if hits.len() >= 2 {
            informative += 1;
        }
        for (i, &(earlier, t_earlier)) in hits.iter().enumerate() {
            for &(later, t_later) in &hits[i + 1..] {
                assert!(
                    t_later <= t_earlier + 1e-7,
                    "{case}: {} (drawn {}) is at t = {t_later}, behind {} (drawn {}) at t = {t_earlier}, from viewer {viewer}",
                    order[later].name,
                    later + 1,
                    order[earlier].name,
                    earlier + 1
                );
            }
        }
    }
    informative
}

fn random_viewer(rng: &mut Rng) -> [f64; 3] {
    [
        rng.range(-f64::from(W), 2.0 * f64::from(W)),
        rng.range(-f64::from(H), 2.0 * f64::from(H)),
        rng.range(-25.0, 55.0),
    ]
}

#[test]
fn the_order_is_a_painters_order_for_random_viewers() {
    let mut rng = Rng(0x5eed_b5b0);
    let mut informative = 0;
    let mut splits = 0;
    // Cases whose order was checked on rays meeting two or more pieces: a case that checked
    // nothing proves nothing.
    let mut cases_checked = 0;
    for case in 0..60 {
        let polygons = if case % 4 == 3 {
            cyclic_triple(&mut rng, f64::from(W), f64::from(H))
        } else {
            let count = rng.int(3, 9) as usize;
            random_scene(&mut rng, count, f64::from(W), f64::from(H))
        };
        let viewer = random_viewer(&mut rng);
        let root = if case % 2 == 0 {
            RootChoice::First
        } else {
            RootChoice::FewestSplits
        };
        let input = input(polygons, Some(viewer), root);
        let (items, stepper) = run(&input);
        let order = drawn(&items);
        assert_eq!(
            order.len(),
            stepper.tree().nodes.len(),
            "case {case}: every piece drawn once"
        );
        splits += stepper.tree().splits();
        // The stepper's traversal and the tree's own order agree.
        let tree = stepper.tree();
        let names: Vec<&str> = tree
            .order(&Viewer::At(DVec3::from_array(viewer)))
            .iter()
            .map(|&node| tree.pieces[tree.nodes[node].piece].name.as_str())
            .collect();
        assert_eq!(
            names,
            order.iter().map(|p| p.name.as_str()).collect::<Vec<_>>()
        );
        let met = check_painter_order(
            &mut rng,
            &order,
            DVec3::from_array(viewer),
            200,
            &format!("case {case}"),
        );
        informative += met;
        cases_checked += usize::from(met > 0);
    }
    // 40 of the 60 do with this seed.
    assert!(
        cases_checked >= 35,
        "only {cases_checked} of 60 cases met overlapping pieces"
    );
    // The test means something only if rays often meet several pieces and pieces get split.
    assert!(informative > 800, "only {informative} rays met two pieces");
    assert!(splits > 20, "only {splits} splits");
}

#[test]
fn the_default_viewer_paints_the_nearest_face() {
    let mut rng = Rng(0xfa2_b5b0);
    let mut compared = 0;
    for case in 0..40 {
        let polygons = if case % 4 == 3 {
            cyclic_triple(&mut rng, f64::from(W), f64::from(H))
        } else {
            let count = rng.int(2, 9) as usize;
            random_scene(&mut rng, count, f64::from(W), f64::from(H))
        };
        let root = if case % 2 == 0 {
            RootChoice::First
        } else {
            RootChoice::FewestSplits
        };
        let input = input(polygons, None, root);
        let polygons = visible::vertices(&input.polygons);
        let (items, _) = run(&input);
        let output = Bsp::output(&input, &items);
        let ids = &output["ids"];
        for y in 0..H as usize {
            for x in 0..W as usize {
                if let Some(expected) = visible::nearest(&polygons, x as f64, y as f64, 1e-6) {
                    let expected = expected.map_or(-1, |id| id as i64);
                    assert_eq!(
                        ids[y][x].as_i64(),
                        Some(expected),
                        "case {case}: pixel ({x}, {y})"
                    );
                    compared += 1;
                }
            }
        }
    }
    assert!(compared > 20_000, "only {compared} pixels compared");
}

/// Every piece of a subtree lies on its side of every ancestor's plane, each piece is the root of
/// exactly one node, and the parts of each polygon have its area.
#[test]
fn tree_invariants_hold() {
    let mut rng = Rng(0x77ee_b5b0);
    for case in 0..40 {
        let count = rng.int(2, 12) as usize;
        let polygons = if case % 5 == 4 {
            cyclic_triple(&mut rng, f64::from(W), f64::from(H))
        } else {
            random_scene(&mut rng, count, f64::from(W), f64::from(H))
        };
        let rule = if case % 2 == 0 {
            RootChoice::First
        } else {
            RootChoice::FewestSplits
        };
        let faces = input(polygons, None, rule).scene().faces().expect("valid");
        let tree = BspTree::build(&faces, rule).expect("small tree");
        let tolerance = 1e-7;
        for (index, node) in tree.nodes.iter().enumerate() {
            // Walk up from this node: at each ancestor, the side we came from.
            let mut at = index;
            while let Some((parent, side)) = tree.nodes[at].parent {
                let plane = tree.pieces[tree.nodes[parent].piece].plane;
                for v in &tree.pieces[node.piece].vertices {
                    let value = plane.value(*v);
                    match side {
                        Side::Front => assert!(value >= -tolerance, "case {case}: {value}"),
                        Side::Back => assert!(value <= tolerance, "case {case}: {value}"),
                    }
                }
                at = parent;
            }
            // Children link back.
            for (side, child) in [
                (Side::Front, node.front_child),
                (Side::Back, node.back_child),
            ] {
                if let Some(child) = child {
                    assert_eq!(tree.nodes[child].parent, Some((index, side)));
                }
            }
            let is_root = node.list.get(node.root_at) == Some(&node.piece);
            assert!(is_root, "case {case}: the root is in its list");
        }
        // Leaves of the splitting: the pieces that are roots; each exactly once.
        let mut roots: Vec<usize> = tree.nodes.iter().map(|n| n.piece).collect();
        roots.sort_unstable();
        roots.dedup();
        assert_eq!(roots.len(), tree.nodes.len());
        let split: Vec<usize> = tree
            .nodes
            .iter()
            .flat_map(|n| n.outcomes.iter())
            .filter(|o| matches!(o.class, Class::Split { .. }))
            .map(|o| o.piece)
            .collect();
        assert_eq!(split.len(), tree.splits());
        assert_eq!(tree.nodes.len(), faces.len() + tree.splits());
        for face in &faces {
            let whole = area(&face.vertices);
            let parts: f64 = tree
                .nodes
                .iter()
                .map(|n| &tree.pieces[n.piece])
                .filter(|p| p.id == face.id)
                .map(|p| area(&p.vertices))
                .sum();
            assert!(
                (whole - parts).abs() <= 1e-9 * whole.max(1.0),
                "case {case}: {whole} vs {parts}"
            );
        }
    }
}

fn area(vertices: &[DVec3]) -> f64 {
    let mut normal = DVec3::ZERO;
    for i in 0..vertices.len() {
        normal += vertices[i].cross(vertices[(i + 1) % vertices.len()]);
    }
    normal.length() / 2.0
}

#[test]
fn presets_split_as_described() {
    let splits = |input: &BspInput| {
        let (items, _) = run(input);
        Bsp::output(input, &items)["splits"].as_u64()
    };
    assert_eq!(splits(&presets::walls()), Some(2));
    assert_eq!(splits(&presets::walls_fewest_splits()), Some(0));
    // The script's viewers: in front, behind; both orders valid.
    let mut rng = Rng(0x1234_5678);
    for (name, input) in presets::all() {
        let (items, _) = run(&input);
        let order = drawn(&items);
        if let Some(viewer) = input.viewer {
            let met = check_painter_order(&mut rng, &order, DVec3::from_array(viewer), 300, name);
            assert!(met > 30, "{name}: {met}");
        }
    }
    // Seen from the front and from behind, the order differs.
    let front = Bsp::output(&presets::walls(), &run(&presets::walls()).0);
    let behind = Bsp::output(
        &presets::walls_from_behind(),
        &run(&presets::walls_from_behind()).0,
    );
    assert_ne!(front["order"], behind["order"]);
}

#[test]
fn the_fewest_splits_counts_are_shown_and_used() {
    let input = presets::walls_fewest_splits();
    let faces = input.scene().faces().expect("valid");
    let tree = BspTree::build(&faces, RootChoice::FewestSplits).expect("small");
    let root = &tree.nodes[0];
    assert_eq!(root.split_counts.len(), root.list.len());
    let best = *root.split_counts.iter().min().expect("some");
    assert_eq!(root.split_counts[root.root_at], best);
    assert!(
        root.split_counts[..root.root_at].iter().all(|c| *c > best),
        "the first of equals"
    );
    // The first polygon's plane cuts some: with "first" roots, there are splits.
    assert!(root.split_counts[0] > 0);
}

#[test]
fn runs_are_well_formed() {
    for (name, input) in presets::all() {
        let entry = Registered::<Bsp>::boxed();
        let value = serde_json::to_value(&input).expect("serializes");
        let mut run = entry.start(&value).expect("valid");
        let total = run.total_steps();
        assert!(total > 10 && total < 500, "{name}: {total} steps");
        let lines = run.listing().len();
        run.seek(total);
        let last = run.output();
        let mut complete = false;
        for step in 0..=total {
            run.seek(step);
            if let Some(event) = run.event() {
                assert!(
                    usize::from(event.line) < lines,
                    "{name}: line {}",
                    event.line
                );
            }
            // Null until the last piece is drawn, then the final value.
            let output = run.output();
            if output.is_null() {
                assert!(!complete, "{name}: output gone at step {step}");
            } else {
                assert_eq!(output, last, "{name}: output at step {step}");
                complete = true;
            }
            let info = run.info();
            assert!(!info.narration.is_empty());
            let scene = run.scene();
            assert!(scene.space.is_none(), "a flat top view");
        }
        assert_eq!(
            last["ids"].as_array().map(Vec::len),
            Some(input.height as usize)
        );
        let order = last["order"].as_array().expect("an order");
        assert_eq!(
            order.len(),
            input.polygons.len() + last["splits"].as_u64().expect("splits") as usize
        );
    }
}

#[test]
fn bad_input_is_refused_by_name() {
    let entry = Registered::<Bsp>::boxed();
    let mut value = serde_json::to_value(presets::walls()).expect("serializes");
    value["root"] = serde_json::json!("best");
    assert!(entry.start(&value).is_err());
    let mut value = serde_json::to_value(presets::walls()).expect("serializes");
    value["roots"] = serde_json::json!("first");
    assert!(entry.start(&value).is_err());
    let mut value = serde_json::to_value(presets::walls()).expect("serializes");
    value["polygons"][1]["vertices"][2][2] = serde_json::json!(30.5);
    let error = entry.start(&value).err().expect("refused").to_string();
    assert!(error.contains("polygons[1]"), "{error}");
    let mut value = serde_json::to_value(presets::walls()).expect("serializes");
    value["width"] = serde_json::json!(1000);
    assert!(entry.start(&value).is_err());
    let mut value = serde_json::to_value(presets::walls()).expect("serializes");
    value["viewer"] = serde_json::json!([1.0, 2.0, 1e300]);
    let error = entry.start(&value).err().expect("refused").to_string();
    assert!(error.contains("viewer"), "{error}");
}

#[test]
fn large_scenes_stay_fast_and_bounded() {
    let mut rng = Rng(0xb16_b5b0);
    let polygons = random_scene(&mut rng, 60, 128.0, 128.0);
    for root in [RootChoice::First, RootChoice::FewestSplits] {
        let mut input = input(polygons.clone(), Some([64.0, 64.0, -40.0]), root);
        input.width = 128;
        input.height = 128;
        let (items, stepper) = run(&input);
        let tree = stepper.tree();
        assert_eq!(drawn(&items).len(), tree.nodes.len());
        // Every split adds exactly one piece, and the tree stays within the pieces allowed.
        assert_eq!(tree.nodes.len(), 60 + tree.splits(), "{root:?}");
        assert!(tree.nodes.len() <= stepwise_algorithms::hidden::bsp::MAX_PIECES);
    }
}

/// A vertex on the root's plane goes to both parts of a split, and a polygon in the root's plane
/// goes to the front list whole.
#[test]
fn vertices_on_the_plane_and_coplanar_polygons() {
    let polygons = vec![
        // The root: in the plane z = 5.
        vec![
            [0.0, 0.0, 5.0],
            [10.0, 0.0, 5.0],
            [10.0, 10.0, 5.0],
            [0.0, 10.0, 5.0],
        ],
        // A triangle in the plane x = 5 with one vertex on z = 5 and one on each side.
        vec![[5.0, 2.0, 5.0], [5.0, 8.0, 2.0], [5.0, 8.0, 8.0]],
        // In the root's plane.
        vec![[12.0, 0.0, 5.0], [14.0, 0.0, 5.0], [14.0, 2.0, 5.0]],
    ];
    let faces = input(polygons, None, RootChoice::First)
        .scene()
        .faces()
        .expect("valid");
    let tree = BspTree::build(&faces, RootChoice::First).expect("small");
    let root = &tree.nodes[0];
    assert_eq!(root.outcomes[1].class, Class::Coplanar);
    assert!(root.front.contains(&2));
    let Class::Split { front, back } = root.outcomes[0].class else {
        panic!("the triangle is split: {:?}", root.outcomes[0].class);
    };
    for part in [front, back] {
        let vertices = &tree.pieces[part].vertices;
        assert_eq!(vertices.len(), 3, "{vertices:?}");
        assert!(
            vertices.contains(&DVec3::new(5.0, 2.0, 5.0)),
            "{vertices:?}"
        );
        assert!(
            vertices.contains(&DVec3::new(5.0, 8.0, 5.0)),
            "{vertices:?}"
        );
        assert!((area(vertices) - 9.0).abs() < 1e-12, "half of 18");
    }
}
