//! Inputs that show the algorithm well, named for the app.

use super::{SplitRule, WarnockInput};
use crate::hidden::PolygonSpec;

fn polygon(vertices: &[[f64; 3]]) -> PolygonSpec {
    PolygonSpec {
        vertices: vertices.to_vec(),
    }
}

/// A scene like the script's Fig. 7.14: a large rectangle behind, a triangle in front of it
/// and a small quad beside, on a 16 x 16 image.
pub fn simple() -> WarnockInput {
    WarnockInput {
        width: 16,
        height: 16,
        polygons: vec![
            polygon(&[
                [1.5, 1.5, 10.0],
                [12.5, 1.5, 10.0],
                [12.5, 10.5, 10.0],
                [1.5, 10.5, 10.0],
            ]),
            polygon(&[[6.5, 4.5, 5.0], [15.5, 7.5, 5.0], [9.5, 14.5, 5.0]]),
            polygon(&[
                [2.5, 12.5, 8.0],
                [4.5, 12.5, 8.0],
                [4.5, 14.5, 8.0],
                [2.5, 14.5, 8.0],
            ]),
        ],
        viewer: None,
        split: SplitRule::Quadrants,
    }
}

/// The same scene, subdivided around polygon vertices (Fig. 7.15).
pub fn simple_around_vertices() -> WarnockInput {
    WarnockInput {
        split: SplitRule::Vertices,
        ..simple()
    }
}

/// Case 4 at work and failing (Fig. 7.13): a near square surrounds the image, a polygon lies
/// behind it everywhere, but its tilted plane comes nearer than the square's outside the polygon,
/// so the corner test fails in the cells there and they are subdivided.
pub fn corner_test() -> WarnockInput {
    WarnockInput {
        width: 16,
        height: 16,
        polygons: vec![
            polygon(&[
                [-1.0, -1.0, 5.0],
                [17.0, -1.0, 5.0],
                [17.0, 17.0, 5.0],
                [-1.0, 17.0, 5.0],
            ]),
            // z = 6.4 - 0.8 (x - 1.5): behind the square (z > 5) for x < 3.25 only, and the
            // polygon spans x in [1.5, 3].
            polygon(&[
                [1.5, 2.5, 6.4],
                [3.0, 2.5, 5.2],
                [3.0, 12.5, 5.2],
                [1.5, 12.5, 6.4],
            ]),
        ],
        viewer: None,
        split: SplitRule::Quadrants,
    }
}

/// Every preset with a name for the app.
pub fn all() -> Vec<(&'static str, WarnockInput)> {
    vec![
        ("simple scene (Fig. 7.14)", simple()),
        ("around vertices (Fig. 7.15)", simple_around_vertices()),
        ("corner test fails (Fig. 7.13 b)", corner_test()),
    ]
}
