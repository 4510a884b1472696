//! The picture: the layers as overlapping squares, each region in the colour its layers give
//! on the background, a swatch of the running colour, and the table of weights.

use stepwise_core::{Anchor, DVec2, Image, Panel, Pixels, Role, Scene, Shape, Table, WorldRect};

use super::run::BlendState;
use super::{Layer, Order, back_to_front, over};
use crate::color::{num, to_byte};

/// The background ring around the squares, in world units (one unit per image pixel).
const MARGIN: i64 = 2;

/// The squares' offset from one layer to the next and their side, for `count` layers: every
/// square keeps a corner of its own, and all of them share a square in the middle.
fn layout(count: usize) -> (i64, i64) {
    let count = i64::try_from(count).unwrap_or(i64::MAX).min(1000);
    let step = match count {
        ..=3 => 3,
        4..=6 => 2,
        _ => 1,
    };
    (step, (10_i64).max((count - 1) * step + 5))
}

/// A colour as opaque bytes.
fn bytes(colour: [f64; 3]) -> [u8; 3] {
    colour.map(to_byte)
}

/// Black or white, whichever reads better on `colour`.
fn ink(colour: [f64; 3]) -> Role {
    let luma = 0.299 * colour[0] + 0.587 * colour[1] + 0.114 * colour[2];
    if luma > 0.5 {
        Role::Rgb([0, 0, 0])
    } else {
        Role::Rgb([255, 255, 255])
    }
}

/// The closed outline of an axis-aligned square.
fn square(x: f64, y: f64, side: f64) -> Vec<DVec2> {
    vec![
        DVec2::new(x, y),
        DVec2::new(x + side, y),
        DVec2::new(x + side, y + side),
        DVec2::new(x, y + side),
        DVec2::new(x, y),
    ]
}

impl BlendState {
    /// The lower-left corner of layer `k`'s square: the front one top left, the others
    /// stepping down to the right.
    fn corner(&self, k: usize, step: i64) -> (i64, i64) {
        let count = self.layers.len();
        let at = |i: usize| i64::try_from(i).unwrap_or(0) * step;
        (at(k), at(count.saturating_sub(1 + k)))
    }

    /// The main picture with the swatches and the weights as panels.
    pub(super) fn picture(&self) -> Scene {
        let count = self.layers.len();
        let (step, side) = layout(count);
        let extent = i64::try_from(count.saturating_sub(1)).unwrap_or(0) * step + side;
        let low = -(MARGIN as f64) - 0.5;
        let high = (extent + MARGIN) as f64 + 0.5;
        let mut scene = Scene::new(WorldRect::from_corners(
            DVec2::splat(low),
            DVec2::splat(high),
        ))
        .titled("the layers face on, 1 in front");
        // Every pixel blends the layers that cover it, front first, over the background.
        let pixels_across = usize::try_from(extent + 2 * MARGIN).unwrap_or(0);
        let mut pixels = Vec::with_capacity(pixels_across * pixels_across);
        for row in 0..pixels_across {
            for column in 0..pixels_across {
                let centre = |p: usize| i64::try_from(p).unwrap_or(0) - MARGIN;
                let (cell_x, cell_y) = (centre(column), centre(row));
                let covering: Vec<Layer> = (0..count)
                    .filter(|k| {
                        let (x0, y0) = self.corner(*k, step);
                        (x0..x0 + side).contains(&cell_x) && (y0..y0 + side).contains(&cell_y)
                    })
                    .map(|k| self.layers[k])
                    .collect();
                let [red, green, blue] = bytes(back_to_front(&covering, self.background));
                pixels.push([red, green, blue, 255]);
            }
        }
        let origin = DVec2::splat(-(MARGIN as f64) + 0.5);
        scene.push(Shape::Image(Image::new(
            origin,
            pixels_across,
            pixels_across,
            Pixels::Colors(pixels),
        )));
        // The background's edge, so that a background like the canvas still shows where it ends.
        let edge = -(MARGIN as f64);
        scene.push(Shape::Polyline {
            points: square(edge, edge, (extent + 2 * MARGIN) as f64),
            role: Role::Grid,
            dashed: false,
        });
        let side_f = side as f64;
        for k in (0..count).rev() {
            let (x0, y0) = self.corner(k, step);
            let (role, dashed) = if self.current == Some(k) {
                (Role::Current, false)
            } else if self.hidden(k) {
                (Role::Negative, true)
            } else if self.passed(k) {
                (Role::Set, false)
            } else {
                (Role::Guide, true)
            };
            scene.push(Shape::Polyline {
                points: square(x0 as f64, y0 as f64, side_f),
                role,
                dashed,
            });
            // The corner no other square covers: the layer alone on the background.
            let half = step as f64 / 2.0;
            let alone = over(&self.layers[k], self.background);
            scene.text(
                DVec2::new(x0 as f64 + half, y0 as f64 + half),
                (k + 1).to_string(),
                Anchor::Center,
                ink(alone),
            );
        }
        if count > 1 {
            // The square all layers share is centred in the picture.
            let middle = extent as f64 / 2.0;
            let all = back_to_front(&self.layers, self.background);
            scene.text(
                DVec2::splat(middle),
                format!("all {count}"),
                Anchor::Center,
                ink(all),
            );
        }
        scene.add_panel(self.swatches());
        scene.add_panel(Panel::Table(Table {
            title: "weights α_i ∏_(b<i) (1 - α_b)".to_owned(),
            columns: match self.order {
                Order::FrontToBack => vec!["i", "I_i", "α_i", "∏ (1 - α_b)", "weight"],
                Order::BackToFront => {
                    vec!["i", "I_i", "α_i", "∏ (1 - α_b)", "weight", "C after"]
                }
            },
            rows: self.weight_rows(),
            highlight: self.current,
        }));
        scene
    }

    /// The running colour (and the transmittance) as swatches; at the end the result and the
    /// first swap of neighbours that changes it.
    fn swatches(&self) -> Panel {
        const SIDE: f64 = 4.0;
        const GAP: f64 = 2.0;
        let mut entries: Vec<(String, [f64; 3])> = Vec::new();
        if let Some(colour) = self.colour
            && self.result.is_none()
        {
            let name = match self.order {
                Order::FrontToBack => "I so far",
                Order::BackToFront => "C so far",
            };
            entries.push((name.to_owned(), colour));
        }
        if let Some(result) = self.result {
            entries.push(("result".to_owned(), result));
            if let Some(comparison) = &self.comparison
                && let Some((k, swapped)) = comparison
                    .swaps
                    .iter()
                    .enumerate()
                    .find(|(_, swapped)| !super::run::close(**swapped, result))
            {
                entries.push((format!("{} ↔ {}", k + 1, k + 2), *swapped));
            }
        }
        let bar = self.order == Order::FrontToBack && self.result.is_none();
        let width = entries.len() as f64 * (SIDE + GAP) + if bar { 1.5 + GAP } else { 0.0 };
        let mut panel = Scene::new(WorldRect::from_corners(
            DVec2::new(-GAP, -2.5),
            DVec2::new(width.max(SIDE + GAP), SIDE + 0.5),
        ))
        .titled(if self.result.is_some() {
            "result, and with a swap"
        } else {
            "colour so far"
        });
        for (index, (name, colour)) in entries.iter().enumerate() {
            let left = index as f64 * (SIDE + GAP);
            let outline = square(left, 0.0, SIDE);
            panel.push(Shape::Polygon {
                points: outline[..4].to_vec(),
                role: Role::Rgb(bytes(*colour)),
            });
            // A thin frame, so that a white or a black swatch shows on either theme.
            panel.push(Shape::Polyline {
                points: outline,
                role: Role::Guide,
                dashed: false,
            });
            panel.text(
                DVec2::new(left + SIDE / 2.0, -1.2),
                name.clone(),
                Anchor::Center,
                Role::Label,
            );
        }
        if bar {
            // The transmittance: how much of the light from behind still gets through.
            let left = entries.len() as f64 * (SIDE + GAP);
            let t = self.transmittance.clamp(0.0, 1.0);
            if t > 0.0 {
                panel.push(Shape::Polygon {
                    points: vec![
                        DVec2::new(left, 0.0),
                        DVec2::new(left + 1.5, 0.0),
                        DVec2::new(left + 1.5, SIDE * t),
                        DVec2::new(left, SIDE * t),
                    ],
                    role: Role::Set,
                });
            }
            panel.push(Shape::Polyline {
                points: vec![
                    DVec2::new(left, 0.0),
                    DVec2::new(left + 1.5, 0.0),
                    DVec2::new(left + 1.5, SIDE),
                    DVec2::new(left, SIDE),
                    DVec2::new(left, 0.0),
                ],
                role: Role::Guide,
                dashed: false,
            });
            panel.text(
                DVec2::new(left + 0.75, -1.2),
                format!("T = {}", num(t)),
                Anchor::Center,
                Role::Label,
            );
        }
        Panel::Scene(Box::new(panel))
    }
}
