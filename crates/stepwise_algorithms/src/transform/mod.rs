//! Geometric transformations (script chapter 3): composite 2D transforms in homogeneous
//! coordinates, the window-to-viewport mapping, 3D transforms with their normals, the flight
//! simulator's object-to-world matrix, and rotations with quaternions.
//!
//! Matrices are printed row-major and act on column vectors on their right, as in the script;
//! a product `M_2 · M_1` applies `M_1` first. Rotations are counter-clockwise looking from an
//! axis' positive end toward the origin (right-handed). Shared here: [`matrix`] (tables, products
//! entry by entry, homogeneous points), [`ops`] (the 2D operations, their JSON and text forms)
//! and the checks and scene pieces the transforms share.

#![allow(
    clippy::doc_markdown,
    reason = "the docs write the script's formulas (M_k, M_WV, T1), which are not code"
)]
#![allow(
    clippy::many_single_char_names,
    reason = "the script names its quantities m, s, t, u, v, w and x, y, z"
)]

pub mod compose_2d;
pub mod compose_3d;
pub mod composition;
pub mod flight;
pub mod matrix;
pub mod ops;
pub mod ops3d;
pub mod quaternion;
pub mod vector;
pub mod window_viewport;

use stepwise_core::{Anchor, DVec2, DVec3, InputError, Role, Scene, WorldRect};

/// What a transform or projection writes for good: its matrix, then each point it maps.
#[derive(Debug, Clone, PartialEq)]
pub enum Written<const N: usize, P> {
    /// The composite matrix.
    Matrix(matrix::Matrix<N>),
    /// A mapped point.
    Point(P),
}

impl<const N: usize, P: serde::Serialize + Clone> Written<N, P> {
    /// The output of `items` for an input of `count` points: `{"matrix": ..., <points_key>:
    /// [...]}`, each `null` until computed (the points until all are).
    pub fn output(items: &[Self], count: usize, points_key: &str) -> serde_json::Value {
        let matrix = items.iter().find_map(|item| match item {
            Self::Matrix(m) => Some(m.to_json()),
            Self::Point(_) => None,
        });
        let points: Vec<P> = items
            .iter()
            .filter_map(|item| match item {
                Self::Point(p) => Some(p.clone()),
                Self::Matrix(_) => None,
            })
            .collect();
        let points = (points.len() == count).then_some(points);
        serde_json::json!({ "matrix": matrix, points_key: points })
    }
}

/// The largest absolute coordinate, translation or scale factor accepted: far beyond any picture,
/// small enough that products of a dozen matrices stay finite and readable.
pub const TRANSFORM_BOUND: f64 = 1000.0;

/// Most operations in one composite transform: enough for every example of the script, few
/// enough that the product tables stay readable.
pub const MAX_OPS: usize = 12;

/// Most vertices of a shape.
pub const MAX_VERTICES: usize = 32;

/// Checks that `value` is finite and within [`TRANSFORM_BOUND`], naming `field` otherwise.
pub fn check_value(field: &str, value: f64) -> Result<(), InputError> {
    if !value.is_finite() {
        return Err(InputError::field(field, "must be a finite number"));
    }
    if value.abs() > TRANSFORM_BOUND {
        return Err(InputError::field(
            field,
            format!("{value} is outside the allowed range -{TRANSFORM_BOUND}..={TRANSFORM_BOUND}"),
        ));
    }
    Ok(())
}

/// The largest angle accepted, in degrees: ten turns.
pub const ANGLE_BOUND: f64 = 3600.0;

/// Checks that an angle in degrees is finite and within [`ANGLE_BOUND`], naming `field` otherwise.
pub fn check_angle(field: &str, degrees: f64) -> Result<(), InputError> {
    if !degrees.is_finite() {
        return Err(InputError::field(
            field,
            "must be a finite number of degrees",
        ));
    }
    if degrees.abs() > ANGLE_BOUND {
        return Err(InputError::field(
            field,
            format!("{degrees}° is more than ten turns (-{ANGLE_BOUND}..={ANGLE_BOUND})"),
        ));
    }
    Ok(())
}

/// `count` and its noun, `one` for a count of one and `many` otherwise: `1 point`, `3 points`.
pub fn counted(count: usize, one: &str, many: &str) -> String {
    if count == 1 {
        format!("1 {one}")
    } else {
        format!("{count} {many}")
    }
}

/// Checks that the list `field` has 1 to `max` items, called `what` in the message.
pub fn check_count(field: &str, len: usize, max: usize, what: &str) -> Result<(), InputError> {
    if len == 0 {
        return Err(InputError::field(
            field,
            format!("give at least one of the {what}"),
        ));
    }
    if len > max {
        return Err(InputError::field(
            field,
            format!("{len} {what} is more than the {max} allowed"),
        ));
    }
    Ok(())
}

/// Checks each component of `values`, naming `field[i]` when one is not finite or out of range.
pub fn check_components(field: &str, values: &[f64]) -> Result<(), InputError> {
    for (index, value) in values.iter().enumerate() {
        check_value(&format!("{field}[{index}]"), *value)?;
    }
    Ok(())
}

/// Checks every component of every point of `points` (named `field[i][j]`) and their count
/// (1 to [`MAX_VERTICES`]).
pub fn check_points<const N: usize>(field: &str, points: &[[f64; N]]) -> Result<(), InputError> {
    if points.is_empty() {
        return Err(InputError::field(field, "give at least one point"));
    }
    if points.len() > MAX_VERTICES {
        return Err(InputError::field(
            field,
            format!(
                "{} points is more than the {MAX_VERTICES} allowed",
                points.len()
            ),
        ));
    }
    for (i, point) in points.iter().enumerate() {
        check_components(&format!("{field}[{i}]"), point)?;
    }
    Ok(())
}

/// A plane scene around `points` with the x and y axes drawn through the origin.
pub fn plane_scene(points: impl IntoIterator<Item = DVec2>) -> Scene {
    plane_scene_with_axes(points, ["x", "y"])
}

/// A plane scene around `points` with the axes drawn through the origin and named `axes` (`u`,
/// `v` on a device).
pub fn plane_scene_with_axes(points: impl IntoIterator<Item = DVec2>, axes: [&str; 2]) -> Scene {
    let around = WorldRect::around(points.into_iter().chain([DVec2::ZERO]))
        .unwrap_or_else(|| WorldRect::from_corners(DVec2::splat(-1.0), DVec2::splat(1.0)));
    let size = around.size().max_element().max(1.0);
    let view = around.expand(size * 0.15);
    let mut scene = Scene::new(view);
    scene.segment(
        DVec2::new(view.min.x, 0.0),
        DVec2::new(view.max.x, 0.0),
        Role::Grid,
    );
    scene.segment(
        DVec2::new(0.0, view.min.y),
        DVec2::new(0.0, view.max.y),
        Role::Grid,
    );
    scene.text(
        DVec2::new(view.max.x, 0.0),
        axes[0],
        Anchor::Right,
        Role::Label,
    );
    scene.text(
        DVec2::new(0.0, view.max.y),
        axes[1],
        Anchor::Left,
        Role::Label,
    );
    scene
}

/// Draws `points` as a closed outline in `role` (dashed if asked), each vertex named by its letter
/// and `suffix` (`A`, `B'`), or unnamed when `suffix` is `None`.
pub fn outline(
    scene: &mut Scene,
    points: &[DVec2],
    role: Role,
    dashed: bool,
    suffix: Option<&str>,
) {
    if points.len() > 1 {
        let mut closed = points.to_vec();
        if points.len() > 2 {
            closed.push(points[0]);
        }
        scene.push(stepwise_core::Shape::Polyline {
            points: closed,
            role,
            dashed,
        });
    }
    for (index, point) in points.iter().enumerate() {
        let label = suffix.map_or_else(String::new, |suffix| {
            format!("{}{suffix}", stepwise_core::edit::vertex_name("", index))
        });
        scene.point(*point, label, role);
    }
}

/// Draws the x, y and z axes through the origin across the box `lo`..`hi` (extended to hold the
/// origin), dashed on the negative side, with their names. The box holds everything a run draws
/// at any step, so the picture's frame stays put from step to step.
pub fn space_axes(scene: &mut Scene, lo: DVec3, hi: DVec3) {
    let lo = lo.min(DVec3::ZERO);
    let hi = hi.max(DVec3::ZERO);
    let span = (hi - lo).max_element().max(1.0);
    let margin = 0.08 * span;
    for (i, (tip, name)) in [(DVec3::X, "x"), (DVec3::Y, "y"), (DVec3::Z, "z")]
        .into_iter()
        .enumerate()
    {
        if lo[i] < 0.0 {
            scene.segment3(tip * (lo[i] - margin), DVec3::ZERO, Role::Grid, true);
        }
        let top = hi[i].max(0.25 * span) + margin;
        scene.segment3(DVec3::ZERO, tip * top, Role::Grid, false);
        scene.point3(tip * top, name, Role::Label);
    }
}
