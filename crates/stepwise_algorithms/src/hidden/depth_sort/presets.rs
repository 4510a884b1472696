//! Scenes that show depth sort's cases.

use crate::hidden::{PolygonSpec, SceneInput};

fn polygon(vertices: &[[f64; 3]]) -> PolygonSpec {
    PolygonSpec {
        vertices: vertices.to_vec(),
    }
}

/// The script's worked example of tests 4 and 5 (Fig. 7.9) on an 8 x 8 image: polygon 0 is the
/// script's P (plane `15x - 8y - 13z + 6 = 0`), 1 is Q1, 2 is Q2. Our viewer is far along -z,
/// where that plane's value is positive: Q1 (values 13.5, 4.25, 81.5) lies on the viewer's side
/// of P, Q2 (-74, -43, -31) on the far side. (The script puts its observer on +z, which swaps
/// the two.)
pub fn script_example() -> SceneInput {
    SceneInput {
        width: 8,
        height: 8,
        polygons: vec![
            polygon(&[[1.0, 1.0, 1.0], [4.0, 5.0, 2.0], [5.0, 2.0, 5.0]]),
            polygon(&[[2.0, 2.0, 0.5], [3.0, 3.0, 1.75], [6.0, 1.0, 0.5]]),
            polygon(&[[0.5, 2.0, 5.5], [2.0, 5.0, 3.0], [4.0, 4.0, 5.0]]),
        ],
        viewer: None,
    }
}

/// Four bars around a square on 20 x 16, each sloping towards the viewer along its length, so
/// that at every corner the bar ending there lies in front of the bar starting there: a cyclic
/// overlap that only splitting resolves. In the square's middle a tilted triangle with the
/// larger zmax lies in front of a flat square (the square is moved to the front), and a
/// backdrop lies behind everything.
pub fn pinwheel() -> SceneInput {
    SceneInput {
        width: 20,
        height: 16,
        polygons: vec![
            // Bottom, left to right: z from 16 down to 4.
            polygon(&[
                [2.0, 2.0, 16.0],
                [18.0, 2.0, 4.0],
                [18.0, 5.0, 4.0],
                [2.0, 5.0, 16.0],
            ]),
            // Right, bottom to top.
            polygon(&[
                [15.0, 2.0, 16.0],
                [18.0, 2.0, 16.0],
                [18.0, 14.0, 4.0],
                [15.0, 14.0, 4.0],
            ]),
            // Top, right to left.
            polygon(&[
                [18.0, 14.0, 16.0],
                [2.0, 14.0, 4.0],
                [2.0, 11.0, 4.0],
                [18.0, 11.0, 16.0],
            ]),
            // Left, top to bottom.
            polygon(&[
                [2.0, 14.0, 16.0],
                [2.0, 2.0, 4.0],
                [5.0, 2.0, 4.0],
                [5.0, 14.0, 16.0],
            ]),
            // A triangle rising to z = 10.5 at its tip, in front of the square below.
            polygon(&[[6.0, 6.0, 2.0], [14.5, 8.0, 10.5], [6.0, 10.0, 2.0]]),
            polygon(&[
                [7.0, 6.5, 10.0],
                [12.0, 6.5, 10.0],
                [12.0, 9.5, 10.0],
                [7.0, 9.5, 10.0],
            ]),
            // The backdrop.
            polygon(&[
                [1.0, 1.0, 20.0],
                [19.0, 1.0, 20.0],
                [19.0, 15.0, 20.0],
                [1.0, 15.0, 20.0],
            ]),
        ],
        viewer: None,
    }
}

/// Two triangles whose bounding boxes overlap and whose planes cut each other, yet whose
/// projections are apart: only test 6 decides.
pub fn apart() -> SceneInput {
    SceneInput {
        width: 16,
        height: 12,
        polygons: vec![
            polygon(&[[6.0, 6.0, 4.0], [6.0, 10.5, 4.0], [10.5, 10.5, 8.5]]),
            polygon(&[[9.5, 6.0, 10.0], [14.0, 6.0, 1.0], [14.0, 10.5, 1.0]]),
        ],
        viewer: None,
    }
}

/// A rectangle of constant depth pierced by a triangle (as in Fig. 7.4): each lies partly in
/// front of the other, so one is split along the line where they cross.
pub fn penetrating() -> SceneInput {
    crate::hidden::zbuffer::presets::penetrating()
}

/// The presets with names, for the app.
pub fn all() -> Vec<(&'static str, SceneInput)> {
    vec![
        ("pinwheel: cycle and split", pinwheel()),
        ("script example (Fig. 7.9, seen from -z)", script_example()),
        ("apart: only test 6 decides", apart()),
        ("penetrating: split", penetrating()),
    ]
}
