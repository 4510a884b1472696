//! Where a scene's labels go on screen, shared by the app and the exports, so that labels never
//! pile up: the names of points that coincide become one label, and each label takes the first
//! place beside its point (right, left, above, below, the diagonals, then stacked to the right)
//! that overlaps no label placed before it and stays inside the picture.

use glam::DVec2;

use super::{Anchor, Role, Scene, Shape};

/// A label placed on screen.
#[derive(Debug, Clone, PartialEq)]
pub struct PlacedLabel {
    /// The text (the names of coinciding points joined by ", ").
    pub text: String,
    /// Its colour's role.
    pub role: Role,
    /// Screen position of the text's left end, vertically at its middle.
    pub at: DVec2,
    /// Its size on screen.
    pub size: DVec2,
    /// Whether it names a point (drawn on a backing, so that it reads over lines) rather than
    /// being free text of the scene.
    pub names_point: bool,
    /// Whether it lies on one of the scene's images: drawn on a backing too, since any colour of
    /// the image may be under it (an orange text on a black and white zone plate does not read).
    pub over_image: bool,
}

impl PlacedLabel {
    /// The opacity of the background-coloured box it is drawn on, if any: a point's name on a
    /// light one, so that lines show through; a text over an image on a nearly opaque one, since
    /// a black and white pattern under it (a zone plate, a checkerboard) hides any thin glyph.
    pub fn backing_alpha(&self) -> Option<u8> {
        if self.over_image {
            Some(235)
        } else if self.names_point {
            Some(200)
        } else {
            None
        }
    }

    /// The label's box: top-left and bottom-right corners.
    pub fn bounds(&self) -> (DVec2, DVec2) {
        let half = DVec2::new(0.0, self.size.y / 2.0);
        (
            self.at - half,
            self.at + DVec2::new(self.size.x, 0.0) + half,
        )
    }
}

/// Points closer than this on screen (pixels) are one point for labelling.
const COINCIDENT: f64 = 1.5;

/// Space kept between two labels (pixels).
const GAP: f64 = 2.0;

/// How the picture's labels are measured and placed: world to screen, a text's size, the gap
/// between a point and its label, and the picture's rectangle on screen.
pub struct LabelSpace<'a> {
    /// World to screen.
    pub to_screen: &'a dyn Fn(DVec2) -> DVec2,
    /// A text's size on screen.
    pub measure: &'a dyn Fn(&str) -> DVec2,
    /// Distance from a point's centre to its label's near edge.
    pub offset: f64,
    /// The picture's rectangle on screen (top-left, bottom-right).
    pub bounds: (DVec2, DVec2),
}

/// The labels of `scene` (its points' names and its text shapes) placed in `space`. Text shapes
/// are placed first, where the scene puts them unless another text is there already; then the
/// points' names, beside their points.
pub fn place_labels(scene: &Scene, space: &LabelSpace<'_>) -> Vec<PlacedLabel> {
    let mut placed: Vec<PlacedLabel> = Vec::new();
    for shape in &scene.shapes {
        if let Shape::Text {
            at,
            text,
            anchor,
            role,
        } = shape
        {
            let size = (space.measure)(text);
            let at = (space.to_screen)(*at);
            let left = match anchor {
                Anchor::Left => at.x,
                Anchor::Center => at.x - size.x / 2.0,
                Anchor::Right => at.x - size.x,
            };
            let step = size.y + GAP;
            let candidates: Vec<DVec2> = [0.0, 1.0, -1.0, 2.0, -2.0, 3.0, -3.0]
                .iter()
                .map(|k| DVec2::new(left, at.y + k * step))
                .collect();
            let chosen = choose(&candidates, size, &placed, space.bounds);
            placed.push(PlacedLabel {
                text: text.clone(),
                role: *role,
                at: chosen,
                size,
                names_point: false,
                over_image: false,
            });
        }
    }
    for (center, text, role) in point_names(scene, space) {
        let size = (space.measure)(&text);
        // Beside the point, on the diagonals a little closer in, then stacked to the right.
        let (beside, diagonal) = (space.offset, space.offset * 0.7);
        let (width, height) = (size.x, size.y);
        let mut candidates = vec![
            DVec2::new(center.x + beside, center.y),
            DVec2::new(center.x - beside - width, center.y),
            DVec2::new(center.x - width / 2.0, center.y - beside - height / 2.0),
            DVec2::new(center.x - width / 2.0, center.y + beside + height / 2.0),
            DVec2::new(center.x + diagonal, center.y - diagonal - height / 2.0),
            DVec2::new(center.x + diagonal, center.y + diagonal + height / 2.0),
            DVec2::new(
                center.x - diagonal - width,
                center.y - diagonal - height / 2.0,
            ),
            DVec2::new(
                center.x - diagonal - width,
                center.y + diagonal + height / 2.0,
            ),
        ];
        for row in 1..=4 {
            let down = f64::from(row) * (height + GAP);
            candidates.push(DVec2::new(center.x + beside, center.y + down));
            candidates.push(DVec2::new(center.x + beside, center.y - down));
        }
        let chosen = choose(&candidates, size, &placed, space.bounds);
        placed.push(PlacedLabel {
            text,
            role,
            at: chosen,
            size,
            names_point: true,
            over_image: false,
        });
    }
    mark_labels_over_images(scene, space, &mut placed);
    placed
}

/// Sets `over_image` on each label whose box overlaps one of the scene's images on screen.
fn mark_labels_over_images(scene: &Scene, space: &LabelSpace<'_>, placed: &mut [PlacedLabel]) {
    let images: Vec<(DVec2, DVec2)> = scene
        .shapes
        .iter()
        .filter_map(|shape| match shape {
            Shape::Image(image) => {
                let bounds = image.bounds();
                let (a, b) = ((space.to_screen)(bounds.min), (space.to_screen)(bounds.max));
                Some((a.min(b), a.max(b)))
            }
            _ => None,
        })
        .collect();
    if images.is_empty() {
        return;
    }
    for label in placed {
        let (lo, hi) = label.bounds();
        label.over_image = images
            .iter()
            .any(|(ilo, ihi)| lo.x < ihi.x && ilo.x < hi.x && lo.y < ihi.y && ilo.y < hi.y);
    }
}

/// The named points on screen, coinciding ones merged: centre, names, the first one's role.
fn point_names(scene: &Scene, space: &LabelSpace<'_>) -> Vec<(DVec2, String, Role)> {
    let mut points: Vec<(DVec2, Vec<String>, Role)> = Vec::new();
    for shape in &scene.shapes {
        if let Shape::Point {
            at,
            label: Some(label),
            role,
        } = shape
        {
            let center = (space.to_screen)(*at);
            if let Some((_, names, _)) = points
                .iter_mut()
                .find(|(other, ..)| other.distance(center) < COINCIDENT)
            {
                if !names.contains(label) {
                    names.push(label.clone());
                }
            } else {
                points.push((center, vec![label.clone()], *role));
            }
        }
    }
    points
        .into_iter()
        .map(|(center, names, role)| (center, names.join(", "), role))
        .collect()
}

/// The first candidate (a label's left end at its middle) whose box overlaps no placed label and
/// lies inside `bounds`; failing that, the one with the least overlap, moved inside.
fn choose(
    candidates: &[DVec2],
    size: DVec2,
    placed: &[PlacedLabel],
    bounds: (DVec2, DVec2),
) -> DVec2 {
    let boxed = |at: DVec2| {
        let half = DVec2::new(0.0, size.y / 2.0);
        (at - half, at + DVec2::new(size.x, 0.0) + half)
    };
    let overlap = |at: DVec2| -> f64 {
        let (lo, hi) = boxed(at);
        placed
            .iter()
            .map(|other| {
                let (olo, ohi) = other.bounds();
                let across = (hi.x.min(ohi.x) - lo.x.max(olo.x) + GAP).max(0.0);
                let down = (hi.y.min(ohi.y) - lo.y.max(olo.y) + GAP).max(0.0);
                across * down
            })
            .sum()
    };
    let inside = |at: DVec2| {
        let (lo, hi) = boxed(at);
        lo.x >= bounds.0.x && lo.y >= bounds.0.y && hi.x <= bounds.1.x && hi.y <= bounds.1.y
    };
    if let Some(free) = candidates
        .iter()
        .copied()
        .find(|&at| inside(at) && overlap(at) == 0.0)
    {
        return free;
    }
    let clamp = |at: DVec2| {
        let x = at.x.min(bounds.1.x - size.x).max(bounds.0.x);
        let y =
            at.y.min(bounds.1.y - size.y / 2.0)
                .max(bounds.0.y + size.y / 2.0);
        DVec2::new(x, y)
    };
    candidates
        .iter()
        .map(|&at| clamp(at))
        .min_by(|a, b| overlap(*a).total_cmp(&overlap(*b)))
        .unwrap_or_else(|| clamp(candidates.first().copied().unwrap_or(DVec2::ZERO)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::WorldRect;

    fn space<'a>(
        to_screen: &'a dyn Fn(DVec2) -> DVec2,
        measure: &'a dyn Fn(&str) -> DVec2,
    ) -> LabelSpace<'a> {
        LabelSpace {
            to_screen,
            measure,
            offset: 8.0,
            bounds: (DVec2::ZERO, DVec2::new(400.0, 300.0)),
        }
    }

    fn overlapping(labels: &[PlacedLabel]) -> Option<(String, String)> {
        for (i, a) in labels.iter().enumerate() {
            for b in &labels[i + 1..] {
                let ((alo, ahi), (blo, bhi)) = (a.bounds(), b.bounds());
                if alo.x < bhi.x && blo.x < ahi.x && alo.y < bhi.y && blo.y < ahi.y {
                    return Some((a.text.clone(), b.text.clone()));
                }
            }
        }
        None
    }

    #[test]
    fn labels_of_nearby_points_do_not_overlap_and_stay_inside() {
        let mut scene = Scene::new(WorldRect::from_corners(DVec2::ZERO, DVec2::splat(10.0)));
        // Four points one pixel row apart, as the exit point of Liang-Barsky 3D gathers.
        for (k, name) in ["right PL, tL", "front PL", "bottom PL", "eye"]
            .iter()
            .enumerate()
        {
            scene.point(DVec2::new(5.0, 5.0 + 0.1 * k as f64), *name, Role::Label);
        }
        // And one at the picture's right edge.
        scene.point(DVec2::new(10.0, 2.0), "at the edge", Role::Label);
        let to_screen = |p: DVec2| DVec2::new(p.x * 40.0, 300.0 - p.y * 30.0);
        let measure = |text: &str| DVec2::new(8.0 * text.chars().count() as f64, 14.0);
        let labels = place_labels(&scene, &space(&to_screen, &measure));
        assert_eq!(labels.len(), 5);
        assert_eq!(overlapping(&labels), None);
        for label in &labels {
            let (lo, hi) = label.bounds();
            assert!(
                lo.x >= 0.0 && lo.y >= 0.0 && hi.x <= 400.0 && hi.y <= 300.0,
                "{label:?}"
            );
        }
    }

    #[test]
    fn coinciding_points_get_one_label() {
        let mut scene = Scene::default();
        scene.point(DVec2::new(1.0, 1.0), "A", Role::Label);
        scene.point(DVec2::new(1.0, 1.0), "P0", Role::Label);
        scene.point(DVec2::new(1.0, 1.0), "A", Role::Label);
        let to_screen = |p: DVec2| p * 50.0 + DVec2::splat(100.0);
        let measure = |text: &str| DVec2::new(8.0 * text.chars().count() as f64, 14.0);
        let labels = place_labels(&scene, &space(&to_screen, &measure));
        assert_eq!(labels.len(), 1);
        assert_eq!(labels[0].text, "A, P0");
    }

    #[test]
    fn texts_stay_where_the_scene_puts_them_unless_taken() {
        let mut scene = Scene::default();
        scene.text(DVec2::new(0.0, 0.0), "first", Anchor::Left, Role::Label);
        scene.text(DVec2::new(0.0, 0.0), "second", Anchor::Left, Role::Label);
        let to_screen = |p: DVec2| p + DVec2::new(100.0, 100.0);
        let measure = |text: &str| DVec2::new(8.0 * text.chars().count() as f64, 14.0);
        let labels = place_labels(&scene, &space(&to_screen, &measure));
        assert!(labels[0].at.distance(DVec2::new(100.0, 100.0)) < 1e-9);
        assert!((labels[1].at.x - 100.0).abs() < 1e-9);
        assert!((labels[1].at.y - 100.0).abs() >= 14.0);
        assert_eq!(overlapping(&labels), None);
    }

    #[test]
    fn texts_and_names_on_an_image_get_an_opaque_backing() {
        // A 10 x 10 image on (-0.5, -0.5)..(9.5, 9.5), drawn at 10 pixels per unit, y down.
        let mut scene = Scene::default();
        scene.push(Shape::Image(crate::Image::new(
            DVec2::ZERO,
            10,
            10,
            crate::Pixels::Colors(vec![[0, 0, 0, 255]; 100]),
        )));
        scene.text(DVec2::new(5.0, 5.0), "on it", Anchor::Center, Role::Chosen);
        scene.text(
            DVec2::new(20.0, 5.0),
            "beside it",
            Anchor::Left,
            Role::Chosen,
        );
        scene.point(DVec2::new(8.0, 1.0), "corner", Role::Label);
        scene.point(DVec2::new(20.0, 12.0), "away", Role::Label);
        let to_screen = |p: DVec2| DVec2::new(20.0 + p.x * 10.0, 200.0 - p.y * 10.0);
        let measure = |text: &str| DVec2::new(8.0 * text.chars().count() as f64, 14.0);
        let labels = place_labels(&scene, &space(&to_screen, &measure));
        let alpha = |text: &str| {
            labels
                .iter()
                .find(|label| label.text == text)
                .map(PlacedLabel::backing_alpha)
        };
        assert_eq!(alpha("on it"), Some(Some(235)));
        assert_eq!(alpha("beside it"), Some(None));
        // The corner's name, placed beside it to the right, reaches over the image's edge.
        assert_eq!(alpha("corner"), Some(Some(235)));
        assert_eq!(alpha("away"), Some(Some(200)));
    }
}
