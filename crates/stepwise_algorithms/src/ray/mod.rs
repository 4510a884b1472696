//! Chapter 10: ray tracing. Ray casting (10.1) and the recursive ray tree with its stack and
//! adaptive depth (10.3), over one scene model (`world`) and its shapes (`geometry`); and the
//! intersections a ray tracer spends its time in, each stepped like the clippers of chapter 5:
//! the slab test of a ray against an axis-aligned box (10.3.5) and the quadratic of a ray against
//! a sphere.
//!
//! Both take the ray as `R(t) = origin + t · direction` with the direction as given, not
//! normalized, so that `t` counts lengths of the direction vector; `t < 0` lies behind the origin.

#![allow(
    clippy::doc_markdown,
    reason = "the docs write the script's formulas (t_near, x_l), which are not code"
)]
#![allow(
    clippy::many_single_char_names,
    reason = "the quadratic's a, b, c, L and q and the ray's o, d, l, h are the script's names"
)]
#![allow(
    clippy::float_cmp,
    reason = "the tests are exact on purpose: a ray on a slab's plane, a zero component, Δ = 0"
)]

pub mod cast;
mod draw;
pub mod geometry;
pub mod slab;
mod space;
pub mod sphere;
#[cfg(test)]
mod tests;
pub mod tree;
mod tree_steps;
pub mod world;

use stepwise_core::InputError;

use crate::transform::check_components;

/// The smallest size of a direction component other than 0. Squared it stays a normal number
/// (1e-300), so the sphere's a = R_d · R_d keeps its precision, and a plane's parameter
/// (l - o) / d stays finite.
pub const MIN_COMPONENT: f64 = 1e-150;

/// Checks a ray's origin and direction (finite, within the coordinate bounds, a direction that is
/// not zero and has no component closer to 0 than [`MIN_COMPONENT`]), naming the fields `origin`
/// and `direction`.
pub(crate) fn check_ray(origin: [f64; 3], direction: [f64; 3]) -> Result<(), InputError> {
    check_components("origin", &origin)?;
    check_components("direction", &direction)?;
    if direction.iter().all(|component| *component == 0.0) {
        return Err(InputError::field(
            "direction",
            "(0, 0, 0) is no direction: the ray would stay at its origin",
        ));
    }
    for (index, component) in direction.iter().enumerate() {
        if *component != 0.0 && component.abs() < MIN_COMPONENT {
            return Err(InputError::field(
                format!("direction[{index}]"),
                format!(
                    "{component:e} is too small: give 0 or a component of at least \
                     {MIN_COMPONENT:e} in size"
                ),
            ));
        }
    }
    Ok(())
}

/// What both intersections return: the parameters where the ray enters and leaves, or no hit.
pub type Interval = Option<[f64; 2]>;

/// The CLI's `{"hit": bool, "t": [enter, leave] | null}` for the result written last.
pub(crate) fn hit_output(items: &[Interval]) -> serde_json::Value {
    match items.last() {
        // + 0.0 writes -0 (a ray leaving through a plane at its origin) as 0.
        Some(Some([enter, leave])) => {
            serde_json::json!({"hit": true, "t": [enter + 0.0, leave + 0.0]})
        }
        _ => serde_json::json!({"hit": false, "t": null}),
    }
}

/// A result as the variables show it: `-` before it is known, `no hit`, or `hit, [t, t]`.
pub(crate) fn result_text(result: Option<Interval>) -> String {
    match result {
        None => "-".to_owned(),
        Some(None) => "no hit".to_owned(),
        Some(Some([enter, leave])) => format!("hit, [{}, {}]", t_text(enter), t_text(leave)),
    }
}

/// A parameter value as the narration shows it: `-∞`, `+∞` or the number.
pub(crate) fn t_text(t: f64) -> String {
    if t == f64::INFINITY {
        "+∞".to_owned()
    } else if t == f64::NEG_INFINITY {
        "-∞".to_owned()
    } else {
        crate::color::num(t)
    }
}
