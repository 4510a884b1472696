//! The pictures both shadow algorithms draw: the image (each pixel in its polygon's colour, the
//! shadowed ones darkened) and the scene in space (the polygons and the light).

use stepwise_core::{
    Anchor, DVec2, DVec3, Image, Orbit, Pixels, Role, Scene, Shape, Shape3, WorldRect,
};

use super::{ShadowItem, ShadowScene, buffers_of};
use crate::hidden::{draw_faces, id_image, polygon_legend, to_space};

/// How a shadowed pixel is darkened: black at this opacity over the polygon's colour, so the
/// face colours of every theme stay recognisable.
const SHADE: [u8; 4] = [0, 0, 0, 125];

/// The image panel: the pixels written so far, the shadowed ones darkened, a grid and a legend,
/// and the light where its (x, y) is near the image (its handle is dragged there).
pub(super) fn image_panel(scene: &ShadowScene, items: &[ShadowItem], title: &str) -> Scene {
    let (w, h) = (scene.width as f64, scene.height as f64);
    // Below the image: the axis' numbers, the legend's row, then the readout.
    let mut corners = vec![DVec2::new(-1.5, -5.6), DVec2::new(w + 0.5, h + 0.5)];
    let light = scene.light.truncate();
    let near = light.x >= -w && light.x <= 2.0 * w && light.y >= -h && light.y <= 2.0 * h;
    if near {
        corners.push(light + DVec2::splat(1.5));
        corners.push(light - DVec2::splat(1.5));
    }
    let view = WorldRect::around(corners)
        .unwrap_or_else(|| WorldRect::from_corners(DVec2::ZERO, DVec2::new(w, h)));
    let mut panel = Scene::new(view).titled(title);
    let (ids, shadow) = buffers_of(items, scene.width, scene.height);
    panel.push(Shape::Image(id_image(&ids, DVec2::ZERO)));
    let dark = shadow
        .iter()
        .map(|&s| if s { SHADE } else { [0; 4] })
        .collect();
    panel.push(Shape::Image(Image::new(
        DVec2::ZERO,
        scene.width,
        scene.height,
        Pixels::Colors(dark),
    )));
    panel.push(Shape::Grid {
        min: [0, 0],
        max: [scene.width as i64 - 1, scene.height as i64 - 1],
    });
    polygon_legend(&mut panel, scene.faces.len(), DVec2::new(0.0, -3.2), w);
    if near {
        panel.point(light, "L", Role::Label);
    }
    panel
}

/// Text under the legend's row (a counter, a verdict), clear of the axis' numbers.
pub(super) fn readout(panel: &mut Scene, text: impl Into<String>, role: Role) {
    panel.text(DVec2::new(-1.0, -4.7), text, Anchor::Left, role);
}

/// The scene in space: the polygons translucent in their colours and the light.
pub(super) fn space_panel(scene: &ShadowScene, title: &str) -> Scene {
    let mut space = Scene::new_space(Orbit::default()).titled(title);
    draw_faces(&mut space, &scene.faces);
    space.point3(to_space(scene.light), "L", Role::Label);
    space
}

/// A closed outline in space (camera coordinates).
pub(super) fn outline3(scene: &mut Scene, points: &[DVec3], role: Role, dashed: bool) {
    let count = points.len();
    for index in 0..count {
        scene.segment3(
            to_space(points[index]),
            to_space(points[(index + 1) % count]),
            role,
            dashed,
        );
    }
}

/// A translucent polygon in space (camera coordinates).
pub(super) fn face3(scene: &mut Scene, points: &[DVec3], role: Role) {
    scene.push3(Shape3::Polygon {
        points: points.iter().copied().map(to_space).collect(),
        role,
    });
}

/// A closed outline in the image plane: the polygon's (x, y).
pub(super) fn outline_xy(scene: &mut Scene, points: &[DVec3], role: Role, dashed: bool) {
    let flat: Vec<DVec2> = points.iter().map(|p| p.truncate()).collect();
    crate::clip::draw_outline(scene, &flat, role, dashed);
}
