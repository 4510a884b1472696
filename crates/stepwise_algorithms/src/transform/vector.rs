//! Vectors in space written out component by component, as chapters 3 and 4 compute them: dot
//! and cross products (3.31, 3.33), lengths and directions, and the way the narration writes
//! them. glam checks them in the tests; here they are the lesson, so they are spelled out.
//!
//! ```
//! use stepwise_algorithms::transform::vector::{cross, dot, term};
//!
//! assert_eq!(cross([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]), [0.0, 0.0, 1.0]);
//! assert_eq!(dot([1.0, 2.0, 3.0], [4.0, -5.0, 6.0]), 12.0);
//! assert_eq!(term(-2.5), "(-2.5)");
//! ```

use super::matrix::clean;
use crate::color::num;

/// The dot product u · u' = x x' + y y' + z z' (3.31).
pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The cross product u × u' = (y z' - z y', z x' - x z', x y' - y x') (3.33), right-handed:
/// x × y = z.
pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `a - b`.
pub fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `s` times the vector `a` (the script's ⟨c u⟩, 3.32).
pub fn scale(s: f64, a: [f64; 3]) -> [f64; 3] {
    a.map(|v| s * v)
}

/// The sum of two vectors.
pub fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// The length |a|.
pub fn length(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

/// `a` scaled to unit length, or `None` when it is zero (or not finite) and has no direction.
pub fn normalized(a: [f64; 3]) -> Option<[f64; 3]> {
    // Divided by its largest component first, so that a direction made tiny or huge by the
    // matrices before it keeps its unit length instead of underflowing.
    let largest = a.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    if !(largest > 0.0 && largest.is_finite()) {
        return None;
    }
    let scaled = a.map(|v| v / largest);
    let l = length(scaled);
    Some(scaled.map(|v| v / l))
}

/// The angle between `a` and `b` in degrees (`None` if either has no direction).
pub fn angle_degrees(a: [f64; 3], b: [f64; 3]) -> Option<f64> {
    let (a, b) = (normalized(a)?, normalized(b)?);
    Some(dot(a, b).clamp(-1.0, 1.0).acos().to_degrees())
}

/// A vector as the narration shows it: `(1, -0.3, 2)`, values whole up to rounding shown whole.
pub fn text(a: [f64; 3]) -> String {
    super::matrix::homogeneous(a)
}

/// A number as a term of a written-out formula: negative numbers in parentheses, `(-2)`.
pub fn term(value: f64) -> String {
    let value = clean(value);
    if value < 0.0 {
        format!("({})", num(value))
    } else {
        num(value)
    }
}

/// The cross product written out with its numbers: `(a_y·b_z - a_z·b_y, ...) = (...)`.
pub fn cross_text(a: [f64; 3], b: [f64; 3]) -> String {
    let component = |i: usize, j: usize| {
        format!(
            "{}·{} - {}·{}",
            term(a[i]),
            term(b[j]),
            term(a[j]),
            term(b[i])
        )
    };
    format!(
        "({}, {}, {}) = {}",
        component(1, 2),
        component(2, 0),
        component(0, 1),
        text(cross(a, b))
    )
}

#[cfg(test)]
mod tests {
    #![allow(clippy::float_cmp, reason = "the values compared are exact in binary")]
    use super::*;
    use glam::DVec3;

    #[test]
    fn products_agree_with_glam() {
        let (a, b) = ([1.5, -2.0, 0.25], [-3.0, 0.5, 4.0]);
        let (ga, gb) = (DVec3::from_array(a), DVec3::from_array(b));
        assert_eq!(cross(a, b), ga.cross(gb).to_array());
        assert_eq!(dot(a, b), ga.dot(gb));
        let unit = normalized([1e-200, 2e-200, -2e-200]).expect("a direction");
        assert!((length(unit) - 1.0).abs() < 1e-15);
        assert_eq!(normalized([0.0; 3]), None);
        assert_eq!(angle_degrees([1.0, 0.0, 0.0], [0.0, 3.0, 0.0]), Some(90.0));
        assert_eq!(
            cross_text([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
            "(0·0 - 0·1, 0·0 - 1·0, 1·1 - 0·0) = (0, 0, 1)"
        );
    }
}
