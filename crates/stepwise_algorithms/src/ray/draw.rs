//! The pictures: the ray and the box in space, and the parameter axis with one row per slab.

use stepwise_core::{Anchor, DVec2, DVec3, Orbit, Panel, Role, Scene, Shape, Shape3, WorldRect};

use super::slab::{AXES, SlabInterval, SlabState, point_at};
use super::t_text;

/// What a row of the parameter axis shows.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Span {
    /// Nothing known yet.
    Unknown,
    /// Every t (a slab the ray runs inside).
    All,
    /// No t at all (a slab the ray runs outside).
    Nothing,
    /// The parameters from the first to the second.
    Between(f64, f64),
}

/// One row of the parameter axis.
pub(crate) struct Row {
    pub label: String,
    pub span: Span,
    pub role: Role,
}

/// The parameter axis: one row per span, t = 0 (the origin) and t = 1 (the origin plus the
/// direction) marked, the axis wide enough for every finite value.
pub(crate) fn t_axis(title: &str, rows: &[Row]) -> Scene {
    let mut lo: f64 = 0.0;
    let mut hi: f64 = 1.0;
    for row in rows {
        if let Span::Between(a, b) = row.span {
            for t in [a, b] {
                if t.is_finite() {
                    lo = lo.min(t);
                    hi = hi.max(t);
                }
            }
        }
    }
    let pad = (hi - lo) * 0.12;
    let (lo, hi) = (lo - pad, hi + pad);
    // The drawing is 12 units wide whatever the range; labels take the left 3.
    let x_of = |t: f64| 3.0 + 9.0 * (t.clamp(lo, hi) - lo) / (hi - lo);
    let height = rows.len() as f64 + 1.0;
    let mut scene = Scene::new(WorldRect::from_corners(
        DVec2::new(0.0, -1.6),
        DVec2::new(12.6, height),
    ))
    .titled(title);
    // The two marks' names are staggered when they would run into each other.
    let close = x_of(1.0) - x_of(0.0) < 1.2;
    for (t, name, below) in [
        (0.0, "t = 0", 0.0),
        (1.0, "t = 1", if close { 0.45 } else { 0.0 }),
    ] {
        let x = x_of(t);
        scene.dashed(
            DVec2::new(x, -0.3),
            DVec2::new(x, height - 0.5),
            Role::Guide,
        );
        scene.text(
            DVec2::new(x, -0.7 - below),
            name,
            Anchor::Center,
            Role::Guide,
        );
    }
    scene.segment(DVec2::new(3.0, -0.3), DVec2::new(12.0, -0.3), Role::Grid);
    for (index, row) in rows.iter().enumerate() {
        let y = height - 1.0 - index as f64;
        scene.text(
            DVec2::new(2.8, y),
            row.label.clone(),
            Anchor::Right,
            row.role,
        );
        match row.span {
            Span::Unknown => {}
            Span::All => {
                scene.push(Shape::Arrow {
                    from: DVec2::new(7.5, y),
                    to: DVec2::new(12.3, y),
                    role: row.role,
                });
                scene.push(Shape::Arrow {
                    from: DVec2::new(7.5, y),
                    to: DVec2::new(2.9, y),
                    role: row.role,
                });
                scene.text(
                    DVec2::new(7.5, y + 0.3),
                    "every t",
                    Anchor::Center,
                    row.role,
                );
            }
            Span::Nothing => {
                scene.text(DVec2::new(7.5, y), "no t", Anchor::Center, row.role);
            }
            Span::Between(a, b) => {
                let (from, to) = (DVec2::new(x_of(a), y), DVec2::new(x_of(b), y));
                scene.segment(from, to, row.role);
                scene.point(from, "", row.role);
                scene.point(to, "", row.role);
                let same = (to.x - from.x).abs() < 0.8;
                scene.text(
                    from + DVec2::new(0.0, 0.35),
                    t_text(a),
                    if same { Anchor::Right } else { Anchor::Center },
                    row.role,
                );
                scene.text(
                    to + DVec2::new(0.0, 0.35),
                    t_text(b),
                    if same { Anchor::Left } else { Anchor::Center },
                    row.role,
                );
            }
        }
    }
    scene
}

/// The box's twelve edges.
fn box_edges(scene: &mut Scene, min: DVec3, max: DVec3, role: Role) {
    let corner = |k: usize| {
        DVec3::new(
            if k & 1 == 0 { min.x } else { max.x },
            if k & 2 == 0 { min.y } else { max.y },
            if k & 4 == 0 { min.z } else { max.z },
        )
    };
    for k in 0..8 {
        for bit in [1, 2, 4] {
            if k & bit == 0 {
                scene.segment3(corner(k), corner(k | bit), role, false);
            }
        }
    }
}

/// The plane `axis = value` across the box, a little larger than it.
fn slab_plane(min: DVec3, max: DVec3, axis: usize, value: f64) -> Vec<DVec3> {
    let margin = (max - min).max_element().max(1.0) * 0.15;
    let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
    let (lo, hi) = (min - DVec3::splat(margin), max + DVec3::splat(margin));
    [
        (lo[u], lo[v]),
        (hi[u], lo[v]),
        (hi[u], hi[v]),
        (lo[u], hi[v]),
    ]
    .into_iter()
    .map(|(a, b)| {
        let mut p = DVec3::ZERO;
        p[axis] = value;
        p[u] = a;
        p[v] = b;
        p
    })
    .collect()
}

/// The ray and the box in space with the slab under test, and the parameter axis.
pub(crate) fn box_scene(state: &SlabState) -> Scene {
    let input = &state.input;
    let (min, max) = (
        DVec3::from_array(input.bounds.min),
        DVec3::from_array(input.bounds.max),
    );
    let mut scene = Scene::new_space(Orbit::default()).titled("the ray and the box");
    box_edges(&mut scene, min, max, Role::Ideal);
    if let Some(axis) = state.axis {
        for value in [min[axis], max[axis]] {
            scene.push3(Shape3::Polygon {
                points: slab_plane(min, max, axis, value),
                role: Role::Candidate,
            });
        }
        if let SlabInterval::Planes { t1, t2, .. } = state.slabs[axis] {
            for (t, name) in [(t1, "t1"), (t2, "t2")] {
                if t.is_finite() {
                    // A dark label: the slab planes behind it are pale.
                    scene.point3(DVec3::from_array(point_at(input, t)), name, Role::Current);
                }
            }
        }
    }
    // The ray from a little behind its origin to beyond everything it meets.
    let finite = |t: f64| t.is_finite().then_some(t);
    let mut ts: Vec<f64> = vec![0.0, 1.0];
    for slab in &state.slabs {
        if let SlabInterval::Planes { t1, t2, .. } = slab {
            ts.extend([*t1, *t2].into_iter().filter_map(finite));
        }
    }
    let (first, last) = ts
        .iter()
        .fold((0.0_f64, 1.0_f64), |(a, b), t| (a.min(*t), b.max(*t)));
    let size = (max - min).length().max(1.0);
    let reach = size / DVec3::from_array(input.direction).length().max(1e-300);
    let (first, last) = (first.min(-0.2 * reach), last + 0.3 * reach);
    let at = |t: f64| DVec3::from_array(point_at(input, t));
    scene.segment3(at(first), at(0.0), Role::Guide, true);
    scene.segment3(at(0.0), at(last), Role::Current, false);
    scene.point3(at(0.0), "R_0", Role::Current);
    scene.point3(at(1.0), "R_0 + R_d", Role::Current);
    if let Some(Some([near, far])) = state.result {
        scene.segment3(at(near), at(far), Role::Chosen, false);
        scene.point3(at(near), "t_near", Role::Chosen);
        scene.point3(at(far), "t_far", Role::Chosen);
    }
    let mut rows: Vec<Row> = (0..3)
        .map(|axis| Row {
            label: format!("{} slab", AXES[axis]),
            span: match state.slabs[axis] {
                SlabInterval::Unknown => Span::Unknown,
                SlabInterval::Parallel { inside: true } => Span::All,
                SlabInterval::Parallel { inside: false } => Span::Nothing,
                SlabInterval::Planes { t1, t2, .. } => Span::Between(t1, t2),
            },
            role: if state.axis == Some(axis) {
                Role::Current
            } else {
                Role::Set
            },
        })
        .collect();
    let missed = matches!(state.result, Some(None));
    let interval = if state.t_near > state.t_far || missed {
        Span::Nothing
    } else if state.t_near.is_finite() || state.t_far.is_finite() {
        Span::Between(state.t_near, state.t_far)
    } else {
        Span::All
    };
    rows.push(Row {
        label: "[t_near, t_far]".to_owned(),
        span: interval,
        role: if missed { Role::Negative } else { Role::Chosen },
    });
    scene.add_panel(Panel::Scene(Box::new(t_axis(
        "t along the ray: the slabs and their overlap",
        &rows,
    ))));
    scene
}
