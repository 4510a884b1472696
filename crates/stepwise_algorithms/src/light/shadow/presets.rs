//! Scenes that show the shadow algorithms' cases.

use super::ShadowInput;
use crate::hidden::PolygonSpec;

/// A polygon whose vertices have `z = z0 + gx x + gy y` (planar by construction).
fn sloped(points: &[[f64; 2]], z0: f64, gx: f64, gy: f64) -> PolygonSpec {
    PolygonSpec {
        vertices: points
            .iter()
            .map(|&[x, y]| [x, y, z0 + gx * x + gy * y])
            .collect(),
    }
}

/// An upright rectangle at depth `z` from `(x0, y0)` to `(x1, y1)`.
fn card(x0: f64, y0: f64, x1: f64, y1: f64, z: f64) -> PolygonSpec {
    sloped(&[[x0, y0], [x1, y0], [x1, y1], [x0, y1]], z, 0.0, 0.0)
}

/// A wall at z = 20 behind the whole 32 x 24 image.
fn wall() -> PolygonSpec {
    card(-1.0, -1.0, 32.0, 24.0, 20.0)
}

fn scene(polygons: Vec<PolygonSpec>, light: [f64; 3], viewer: Option<[f64; 3]>) -> ShadowInput {
    ShadowInput {
        width: 32,
        height: 24,
        polygons,
        viewer,
        light,
    }
}

/// A wall, a card and a tilted triangle in front of it, a small card in front of the big one,
/// the light in front above: shadows on the wall and on the card.
pub fn cards() -> ShadowInput {
    scene(
        vec![
            wall(),
            card(5.0, 11.0, 13.0, 19.0, 12.0),
            sloped(&[[17.0, 8.0], [27.0, 10.0], [21.0, 18.0]], 6.0, 0.25, 0.0),
            card(9.0, 15.0, 12.0, 18.0, 5.0),
        ],
        [16.0, 22.0, -6.0],
        None,
    )
}

/// A chain: P3 shades P2, P2 shades P1, P1 shades the wall.
pub fn chain() -> ShadowInput {
    scene(
        vec![
            wall(),
            card(4.0, 3.0, 16.0, 13.0, 15.0),
            card(12.0, 8.0, 22.0, 17.0, 9.0),
            card(19.0, 13.0, 26.0, 20.0, 3.0),
        ],
        [29.0, 23.0, -8.0],
        None,
    )
}

/// A long strip from in front of the light to behind it crosses the plane through L parallel to
/// the wall: the part beyond that plane is cut away before projecting.
pub fn beside_the_light() -> ShadowInput {
    scene(
        vec![
            wall(),
            PolygonSpec {
                vertices: vec![
                    [14.0, 6.0, -4.0],
                    [22.0, 6.0, 18.0],
                    [22.0, 18.0, 18.0],
                    [14.0, 18.0, -4.0],
                ],
            },
        ],
        [8.0, 12.0, 4.0],
        None,
    )
}

/// One card behind the wall (it cannot shade it) and one beyond the light's plane (its rays lead
/// away from the wall), beside one that casts.
pub fn behind_and_beyond() -> ShadowInput {
    scene(
        vec![
            card(-1.0, -1.0, 32.0, 24.0, 14.0),
            card(3.0, 4.0, 11.0, 12.0, 18.0),
            card(20.0, 3.0, 29.0, 10.0, -6.0),
            card(12.0, 13.0, 19.0, 20.0, 7.0),
        ],
        [16.0, 12.0, -3.0],
        None,
    )
}

/// Fig. 8.24 (b): a tall caster left of the image, beside the light, throws its volume over the
/// eye plane, so the eye starts inside it (c0 = 1). A card in that volume is in shadow with no
/// crossing at all; the wall behind is lit only because the ray leaves the volume; a tilted
/// polygon crosses the volume's upper side.
pub fn eye_in_shadow() -> ShadowInput {
    ShadowInput {
        width: 32,
        height: 24,
        polygons: vec![
            card(-1.0, -1.0, 32.0, 24.0, 16.0),
            sloped(
                &[[8.0, 4.0], [14.0, 4.0], [14.0, 12.0], [8.0, 12.0]],
                14.0,
                -1.0,
                0.0,
            ),
            sloped(
                &[[0.0, 14.0], [6.0, 14.0], [6.0, 20.0], [0.0, 20.0]],
                12.0,
                -0.5,
                0.0,
            ),
            sloped(
                &[[16.0, 9.0], [24.0, 9.0], [24.0, 19.0], [16.0, 19.0]],
                30.0,
                -1.0,
                0.0,
            ),
            PolygonSpec {
                vertices: vec![
                    [-12.0, 4.0, 0.0],
                    [-11.0, 4.0, 5.0],
                    [-11.0, 20.0, 5.0],
                    [-12.0, 20.0, 0.0],
                ],
            },
        ],
        viewer: Some([16.0, 12.0, -10.0]),
        light: [-16.0, 12.0, 4.0],
    }
}

/// A card bent along a shared edge, both halves facing the light alike: the shared edge is no
/// silhouette edge, and one volume holds both halves.
pub fn bent_card() -> ShadowInput {
    scene(
        vec![
            wall(),
            PolygonSpec {
                vertices: vec![
                    [6.0, 8.0, 8.0],
                    [14.0, 8.0, 12.0],
                    [14.0, 18.0, 12.0],
                    [6.0, 18.0, 8.0],
                ],
            },
            PolygonSpec {
                vertices: vec![
                    [14.0, 8.0, 12.0],
                    [22.0, 8.0, 8.0],
                    [22.0, 18.0, 8.0],
                    [14.0, 18.0, 12.0],
                ],
            },
        ],
        [14.0, 20.0, -8.0],
        None,
    )
}

/// The light between a card and the wall: the viewer sees the card's unlit side, whose points lie
/// just inside the card's own volume (that 1 is taken off); a second card behind the light casts
/// on the wall.
pub fn lit_from_behind() -> ShadowInput {
    scene(
        vec![
            wall(),
            card(5.0, 5.0, 14.0, 16.0, 6.0),
            card(18.0, 9.0, 24.0, 15.0, 16.0),
        ],
        [14.0, 12.0, 11.0],
        None,
    )
}

/// The scan-line presets.
pub fn scanline() -> Vec<(&'static str, ShadowInput)> {
    vec![
        ("cards on a wall", cards()),
        ("shadow on a shadow caster", chain()),
        ("caster beside the light", beside_the_light()),
        ("behind the wall, beyond the light", behind_and_beyond()),
    ]
}

/// The shadow-volume presets.
pub fn volumes() -> Vec<(&'static str, ShadowInput)> {
    vec![
        ("eye outside the volumes (Fig. 8.24 a)", cards()),
        ("eye inside a volume (Fig. 8.24 b)", eye_in_shadow()),
        ("bent card: a shared edge", bent_card()),
        ("shadow on a shadow caster", chain()),
        ("lit from behind: the own volume", lit_from_behind()),
    ]
}
