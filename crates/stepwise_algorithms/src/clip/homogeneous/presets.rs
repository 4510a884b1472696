//! Ready-made inputs.

use super::HomogeneousClipInput;

/// A segment of the pyramid's eye space that leaves it through the right and the front plane.
pub fn perspective_segment() -> HomogeneousClipInput {
    HomogeneousClipInput {
        zmin: -0.5,
        from: vec![-0.25, 0.5, -0.875],
        to: vec![1.0, -0.25, -0.25],
    }
}

/// The script's pair: the point `P2 = -P1 = (-1, -3, 4, -6)` (`M P2 = (-1, -3, 2, -4)`), the
/// same 3D point as `P1 = (1, 3, -4, 6)`. As a one-point segment, region A rejects it and
/// region B keeps it.
pub fn negative_w_point() -> HomogeneousClipInput {
    HomogeneousClipInput {
        zmin: -0.5,
        from: vec![-1.0, -3.0, 4.0, -6.0],
        to: vec![-1.0, -3.0, 4.0, -6.0],
    }
}

/// A segment from `P2 = -P1` to another point with `W < 0`: region A loses all of it, region B
/// keeps the part inside the box.
pub fn negative_w_segment() -> HomogeneousClipInput {
    HomogeneousClipInput {
        zmin: -0.5,
        from: vec![-1.0, -3.0, 4.0, -6.0],
        to: vec![-6.0, 2.0, 4.0, -8.0],
    }
}

/// Ends whose `W` have opposite signs: the segment passes through infinity and two pieces are
/// visible, one from each region.
pub fn through_infinity() -> HomogeneousClipInput {
    HomogeneousClipInput {
        zmin: -0.5,
        from: vec![1.0, 0.0, -2.0, 3.0],
        to: vec![1.0, 0.0, 2.0, -3.0],
    }
}
