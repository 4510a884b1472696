//! Projections (script chapter 4): the general projection matrix of 4.2.3, which holds the
//! orthographic, perspective, cavalier and cabinet projections as special cases, and the viewing
//! transformation of 4.2.4 from world to camera coordinates, with the normalizing step into the
//! canonical perspective volume of chapter 5.
//!
//! The conventions are those of chapter 3: matrices are printed row-major and act on homogeneous
//! column vectors `(x, y, z, W)` on their right, and a product `M_2 · M_1` applies `M_1` first.
//! World coordinates are right-handed; the camera of 4.2.4 is left-handed, looking along +z, so
//! that z grows with the distance from the eye. Shared here: the checks of vectors and point
//! lists, the written-out cross product, 4x4 translations and scalings, homogenizing, and the
//! pieces of the pictures in space.

#![allow(
    clippy::many_single_char_names,
    reason = "the script names its quantities d, t, s, q, m, h, p and x, y, z"
)]
#![allow(
    clippy::doc_markdown,
    reason = "the docs write the script's formulas (M_LR, h_x, zp), which are not code"
)]

pub mod general;
pub mod view;

use stepwise_core::edit::Number;
use stepwise_core::{DVec3, InputError};

use crate::transform::TRANSFORM_BOUND;
use crate::transform::check_components;
use crate::transform::matrix::{Matrix, clean};
use crate::transform::vector;

/// Coordinates, distances and direction components in the editor's fields.
pub const COORDINATE: Number = Number::range(-TRANSFORM_BOUND, TRANSFORM_BOUND).speed(0.05);

/// Checks the three components of `v`, naming `field[i]` when one is not finite or out of range.
pub fn check_vector(field: &str, v: [f64; 3]) -> Result<DVec3, InputError> {
    check_components(field, &v)?;
    Ok(DVec3::from_array(v))
}

/// Checks `v` as [`check_vector`] does and refuses the zero vector, which has no direction.
pub fn check_direction(field: &str, v: [f64; 3]) -> Result<DVec3, InputError> {
    let v = check_vector(field, v)?;
    if v.length() < 1e-9 {
        return Err(InputError::field(
            field,
            "is the zero vector, which points nowhere: give a direction",
        ));
    }
    Ok(v)
}

/// A vector as the narration shows it: `(1, -0.3, 2)`.
pub fn vector_text(v: DVec3) -> String {
    vector::text(v.to_array())
}

/// The cross product `a × b`, component by component (right-handed: x × y = z).
pub fn cross(a: DVec3, b: DVec3) -> DVec3 {
    DVec3::from_array(vector::cross(a.to_array(), b.to_array()))
}

pub use crate::transform::vector::term;

/// The cross product written out: `(a_y b_z - a_z b_y, ...) = (...)`, with the numbers.
pub fn cross_text(a: DVec3, b: DVec3) -> String {
    vector::cross_text(a.to_array(), b.to_array())
}

/// The dot product.
pub fn dot(a: DVec3, b: DVec3) -> f64 {
    vector::dot(a.to_array(), b.to_array())
}

/// T(t): a translation in space.
pub fn translation(t: DVec3) -> Matrix<4> {
    Matrix([
        [1.0, 0.0, 0.0, t.x],
        [0.0, 1.0, 0.0, t.y],
        [0.0, 0.0, 1.0, t.z],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// S(s): a scaling about the origin.
pub fn scaling(s: DVec3) -> Matrix<4> {
    Matrix([
        [s.x, 0.0, 0.0, 0.0],
        [0.0, s.y, 0.0, 0.0],
        [0.0, 0.0, s.z, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// M_LR = M_RL = diag(1, 1, -1, 1) (3.24): between the right-handed and the left-handed system.
pub fn flip_z() -> Matrix<4> {
    scaling(DVec3::new(1.0, 1.0, -1.0))
}

/// `m` times the column `(p, w)`: a point for `w = 1`, a direction for `w = 0`.
pub fn apply(m: &Matrix<4>, p: DVec3, w: f64) -> [f64; 4] {
    m.apply([p.x, p.y, p.z, w])
}

/// The point `(X/W, Y/W, Z/W)`, or `None` when W is 0 (a point at infinity: a direction).
pub fn homogenize([x, y, z, w]: [f64; 4]) -> Option<DVec3> {
    let w = clean(w);
    (w != 0.0).then(|| DVec3::new(clean(x / w), clean(y / w), clean(z / w)))
}

/// The largest absolute coordinate among `points` (at least 1), for sizing pictures.
pub fn reach<'a>(points: impl IntoIterator<Item = &'a DVec3>) -> f64 {
    points
        .into_iter()
        .filter(|p| p.is_finite())
        .map(|p| p.abs().max_element())
        .fold(1.0, f64::max)
}

/// Point names as the tables and pictures show them: P1, P2, ...
pub fn point_name(index: usize) -> String {
    format!("P{}", index + 1)
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "the values compared are exact in binary")]
mod tests {
    use super::*;

    #[test]
    fn the_written_out_cross_product_agrees_with_glam() {
        let mut rng = crate::testing::Rng(0x2545_f491_4f6c_dd1d);
        for _ in 0..100 {
            let a = DVec3::from_array(rng.vector_in(-5.0, 5.0));
            let b = DVec3::from_array(rng.vector_in(-5.0, 5.0));
            assert!((cross(a, b) - a.cross(b)).length() < 1e-12);
            assert!((dot(a, b) - a.dot(b)).abs() < 1e-12);
        }
        assert_eq!(cross(DVec3::X, DVec3::Y), DVec3::Z);
        assert!(cross_text(DVec3::X, DVec3::Y).ends_with("= (0, 0, 1)"));
    }

    #[test]
    fn homogenizing_divides_by_w_and_refuses_w_zero() {
        assert_eq!(
            homogenize([2.0, 4.0, 8.0, 4.0]),
            Some(DVec3::new(0.5, 1.0, 2.0))
        );
        assert_eq!(homogenize([1.0, 0.0, 0.0, 0.0]), None);
        assert_eq!(
            apply(&translation(DVec3::new(1.0, 2.0, 3.0)), DVec3::ONE, 0.0),
            [1.0, 1.0, 1.0, 0.0]
        );
    }

    #[test]
    fn zero_directions_are_refused_by_name() {
        let error = check_direction("look", [0.0, 0.0, 0.0]).expect_err("refused");
        assert!(error.to_string().contains("`look`"), "{error}");
        let error = check_direction("up", [0.0, f64::NAN, 0.0]).expect_err("refused");
        assert!(error.to_string().contains("`up[1]`"), "{error}");
    }
}
