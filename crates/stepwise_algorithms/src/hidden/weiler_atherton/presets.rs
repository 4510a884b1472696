//! Scenes that show the algorithm's cases, named for the app.

use crate::hidden::{PolygonSpec, SceneInput};

/// A strip from `from` to `to` (extended by `extend` past both ends), `half` wide on each side,
/// its depth running from `z_from` to `z_to` along it.
fn strip(from: [f64; 2], to: [f64; 2], half: f64, extend: [f64; 2], z: [f64; 2]) -> PolygonSpec {
    // Ends and half-width are rounded to hundredths apart, so that the input's text field shows
    // short numbers; the strip stays a parallelogram (slightly sheared), with z equal along each
    // end, hence planar. Sums are rounded again, as float sums of hundredths are not.
    let round = |value: f64| (value * 100.0).round() / 100.0;
    let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
    let length = (dx * dx + dy * dy).sqrt();
    let (ux, uy) = (dx / length, dy / length);
    let (nx, ny) = (round(-uy * half), round(ux * half));
    let start = [
        round(from[0] - ux * extend[0]),
        round(from[1] - uy * extend[0]),
    ];
    let end = [round(to[0] + ux * extend[1]), round(to[1] + uy * extend[1])];
    PolygonSpec {
        vertices: vec![
            [round(start[0] + nx), round(start[1] + ny), z[0]],
            [round(start[0] - nx), round(start[1] - ny), z[0]],
            [round(end[0] - nx), round(end[1] - ny), z[1]],
            [round(end[0] + nx), round(end[1] + ny), z[1]],
        ],
    }
}

/// Like the script's Fig. 7.16: A = P0, B = P1, C = P2, D = P3, sorted A, B, D, C by nearest z.
/// A, B and C are strips around a triangle overlapping cyclically at its corners (A in front of
/// B, B in front of C, C in front of A); D lies behind A only. The clip polygons come in the
/// order A, C (recursing: C's piece inside A is in front of A), B, D, C; the pieces of B and D
/// inside A and the pieces of A inside C and of C inside B are deleted.
pub fn like_figure_7_16() -> SceneInput {
    // Each strip starts a little before one corner of the triangle and ends at the next, inside
    // the strip that starts there, so each pair overlaps at one corner only.
    let (k1, k2, k3) = ([8.0, 7.0], [30.0, 7.0], [19.0, 25.0]);
    SceneInput {
        width: 40,
        height: 30,
        polygons: vec![
            strip(k1, k2, 2.5, [3.5, 0.0], [1.0, 10.0]),
            strip(k3, k1, 2.5, [3.5, 0.0], [2.0, 10.0]),
            strip(k2, k3, 2.5, [3.5, 0.0], [4.0, 10.0]),
            PolygonSpec {
                vertices: vec![
                    [15.0, 0.5, 3.3],
                    [23.0, 0.5, 5.7],
                    [23.0, 7.0, 9.6],
                    [15.0, 7.0, 7.2],
                ],
            },
        ],
        viewer: None,
    }
}

/// Three strips in cyclic overlap, which no order of whole polygons draws: the strip in front of
/// the first clip polygon at one corner becomes the clip polygon there.
pub fn cyclic_overlap() -> SceneInput {
    let (k1, k2, k3) = ([6.0, 6.0], [26.0, 6.0], [16.0, 23.0]);
    SceneInput {
        width: 32,
        height: 28,
        polygons: vec![
            strip(k1, k2, 2.5, [4.0, 4.0], [2.0, 12.0]),
            strip(k2, k3, 2.5, [4.0, 4.0], [2.5, 12.0]),
            strip(k3, k1, 2.5, [4.0, 4.0], [3.0, 12.0]),
        ],
        viewer: None,
    }
}

/// Two polygons piercing each other: P1's piece inside P0 is cut where their depths agree, its
/// part in front makes P1 the clip polygon, and there the part of P0 in front of P1 belongs to
/// P0, which is on the stack.
pub fn piercing() -> SceneInput {
    SceneInput {
        width: 24,
        height: 20,
        polygons: vec![
            PolygonSpec {
                vertices: vec![
                    [2.0, 3.0, 2.0],
                    [20.0, 3.0, 14.0],
                    [20.0, 15.0, 14.0],
                    [2.0, 15.0, 2.0],
                ],
            },
            PolygonSpec {
                vertices: vec![
                    [5.0, 1.0, 9.0],
                    [17.0, 1.0, 9.0],
                    [17.0, 18.0, 6.0],
                    [5.0, 18.0, 6.0],
                ],
            },
        ],
        viewer: None,
    }
}

/// A small polygon in front of a large one: the large one's outside piece would have a hole, so
/// it comes in two pieces.
pub fn window() -> SceneInput {
    SceneInput {
        width: 24,
        height: 20,
        polygons: vec![
            PolygonSpec {
                vertices: vec![
                    [1.0, 1.0, 8.0],
                    [22.0, 1.0, 8.0],
                    [22.0, 18.0, 10.0],
                    [1.0, 18.0, 10.0],
                ],
            },
            PolygonSpec {
                vertices: vec![[8.0, 6.0, 3.0], [16.0, 7.0, 3.0], [11.0, 13.0, 4.0]],
            },
        ],
        viewer: None,
    }
}

/// Every preset with a name for the app.
pub fn all() -> Vec<(&'static str, SceneInput)> {
    vec![
        ("like Fig. 7.16", like_figure_7_16()),
        ("cyclic overlap", cyclic_overlap()),
        ("piercing polygons", piercing()),
        ("outside piece with a hole", window()),
    ]
}
