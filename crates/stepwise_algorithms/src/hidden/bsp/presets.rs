//! Inputs that show the algorithm well, named for the app.

use super::{BspInput, RootChoice};
use crate::hidden::PolygonSpec;

/// A vertical wall standing on the segment from `(x0, z0)` to `(x1, z1)` of the floor, from
/// y = 2 to y = 12.
fn wall(from: [f64; 2], to: [f64; 2]) -> PolygonSpec {
    let (low, high) = (2.0, 12.0);
    PolygonSpec {
        // This order makes the normal point towards -z, the viewers' side.
        vertices: vec![
            [from[0], low, from[1]],
            [from[0], high, from[1]],
            [to[0], high, to[1]],
            [to[0], low, to[1]],
        ],
    }
}

fn walls_scene(viewer: Option<[f64; 3]>, root: RootChoice) -> BspInput {
    BspInput {
        width: 26,
        height: 14,
        polygons: vec![
            wall([3.0, 6.0], [11.0, 10.0]),
            wall([14.0, 15.0], [20.0, 9.0]),
            wall([2.0, 14.0], [8.0, 16.0]),
            wall([13.0, 3.0], [22.0, 6.0]),
            wall([6.0, 19.0], [17.0, 21.0]),
        ],
        viewer,
        root,
    }
}

/// Five walls seen from above like the script's Fig. 7.11, the viewer in front: the first
/// polygon as root splits one wall.
pub fn walls() -> BspInput {
    walls_scene(Some([12.0, 7.0, -4.0]), RootChoice::First)
}

/// The same walls with the fewest-splits root choice: no wall is split.
pub fn walls_fewest_splits() -> BspInput {
    walls_scene(Some([12.0, 7.0, -4.0]), RootChoice::FewestSplits)
}

/// The same walls seen from behind and to the side (Fig. 7.12's second viewer).
pub fn walls_from_behind() -> BspInput {
    walls_scene(Some([24.0, 7.0, 26.0]), RootChoice::First)
}

/// The same walls for the default viewer far along -z: the order paints the image correctly.
pub fn walls_far_viewer() -> BspInput {
    walls_scene(None, RootChoice::First)
}

/// Every preset with a name for the app.
pub fn all() -> Vec<(&'static str, BspInput)> {
    vec![
        ("walls (Fig. 7.11), first roots", walls()),
        ("walls, fewest splits", walls_fewest_splits()),
        ("walls seen from behind", walls_from_behind()),
        ("walls, viewer far along -z", walls_far_viewer()),
    ]
}
