//! Plots and tables as scenes, for the backends that draw every panel as a picture (exports).

use glam::DVec2;

use crate::{Anchor, Plot, Role, Scene, Shape, Table, WorldRect};

/// World units across a plot's frame.
const PLOT_WIDTH: f64 = 16.0;
/// World units up a plot's frame.
const PLOT_HEIGHT: f64 = 10.0;
/// World units per character of a table: renderers draw text about 0.3 row heights wide per
/// character, so this leaves a little room.
const CHAR_WIDTH: f64 = 0.34;
/// Rows of a table drawn at most; the app shows them all.
const MAX_TABLE_ROWS: usize = 40;

/// A round step for about `count` ticks over `span`.
fn tick_step(span: f64, count: f64) -> f64 {
    let raw = (span / count).max(f64::MIN_POSITIVE);
    let magnitude = 10f64.powf(raw.log10().floor());
    let unit = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .find(|m| m * magnitude >= raw)
        .unwrap_or(10.0);
    unit * magnitude
}

/// A tick value as text: at most 3 decimals, no trailing zeros.
fn tick_text(value: f64) -> String {
    let text = format!("{value:.3}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" { "0" } else { text }.to_owned()
}

impl Plot {
    /// The plot as a scene: a frame with ticks, the curves as polylines (filled ones as polygons
    /// down to y = 0), the axis names and the title.
    pub fn to_scene(&self) -> Scene {
        let points = self.series.iter().flat_map(|s| s.points.iter());
        let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
        for [x, y] in points {
            lo = lo.min(DVec2::new(*x, *y));
            hi = hi.max(DVec2::new(*x, *y));
        }
        if !lo.is_finite() || !hi.is_finite() {
            (lo, hi) = (DVec2::ZERO, DVec2::ONE);
        }
        lo.y = lo.y.min(0.0);
        let span = (hi - lo).max(DVec2::splat(1e-9));
        let to_world = |x: f64, y: f64| {
            DVec2::new(
                (x - lo.x) / span.x * PLOT_WIDTH,
                (y - lo.y) / span.y * PLOT_HEIGHT,
            )
        };
        let mut scene = Scene::new(WorldRect::from_corners(
            DVec2::new(-2.5, -2.2),
            DVec2::new(PLOT_WIDTH + 1.0, PLOT_HEIGHT + 1.6),
        ))
        .titled(self.title.clone());
        let corners = [
            DVec2::ZERO,
            DVec2::new(PLOT_WIDTH, 0.0),
            DVec2::new(PLOT_WIDTH, PLOT_HEIGHT),
            DVec2::new(0.0, PLOT_HEIGHT),
            DVec2::ZERO,
        ];
        scene.push(Shape::Polyline {
            points: corners.to_vec(),
            role: Role::Grid,
            dashed: false,
        });
        let x_step = tick_step(span.x, 6.0);
        let mut x = (lo.x / x_step).ceil() * x_step;
        while x <= hi.x + x_step * 1e-6 {
            let at = to_world(x, lo.y);
            scene.segment(at, at - DVec2::new(0.0, 0.25), Role::Grid);
            scene.text(
                at - DVec2::new(0.0, 0.7),
                tick_text(x),
                Anchor::Center,
                Role::Label,
            );
            x += x_step;
        }
        let y_step = tick_step(span.y, 5.0);
        let mut y = (lo.y / y_step).ceil() * y_step;
        while y <= hi.y + y_step * 1e-6 {
            let at = to_world(lo.x, y);
            scene.segment(at, at - DVec2::new(0.25, 0.0), Role::Grid);
            scene.text(
                at - DVec2::new(0.4, 0.0),
                tick_text(y),
                Anchor::Right,
                Role::Label,
            );
            y += y_step;
        }
        for series in &self.series {
            let curve: Vec<DVec2> = series
                .points
                .iter()
                .map(|[x, y]| to_world(*x, *y))
                .collect();
            if series.filled
                && let (Some(first), Some(last)) = (curve.first(), curve.last())
            {
                let mut area = curve.clone();
                area.push(DVec2::new(last.x, 0.0));
                area.push(DVec2::new(first.x, 0.0));
                scene.push(Shape::Polygon {
                    points: area,
                    role: series.role,
                });
            }
            scene.push(Shape::Polyline {
                points: curve,
                role: series.role,
                dashed: series.dashed,
            });
        }
        // The legend, top right inside the frame.
        for (row, series) in self.series.iter().enumerate() {
            let at = DVec2::new(PLOT_WIDTH - 0.3, PLOT_HEIGHT - 0.6 - row as f64 * 0.8);
            scene.text(at, series.name.clone(), Anchor::Right, series.role);
        }
        scene.text(
            DVec2::new(PLOT_WIDTH / 2.0, -1.6),
            self.x_label.clone(),
            Anchor::Center,
            Role::Label,
        );
        scene.text(
            DVec2::new(0.0, PLOT_HEIGHT + 0.8),
            self.y_label.clone(),
            Anchor::Left,
            Role::Label,
        );
        scene
    }
}

impl Table {
    /// The table as a scene: one row per world unit, columns as wide as their longest cell, the
    /// highlighted row marked; at most [`MAX_TABLE_ROWS`] rows, then a count of the rest.
    pub fn to_scene(&self) -> Scene {
        let columns = self.columns.len().max(1);
        let mut widths = vec![0usize; columns];
        for (column, heading) in self.columns.iter().enumerate() {
            widths[column] = heading.chars().count();
        }
        for row in self.rows.iter().take(MAX_TABLE_ROWS) {
            for (column, cell) in row.iter().enumerate().take(columns) {
                widths[column] = widths[column].max(cell.chars().count());
            }
        }
        let mut lefts = Vec::with_capacity(columns);
        let mut left = 0.0;
        for width in &widths {
            lefts.push(left);
            left += (*width as f64 + 2.0) * CHAR_WIDTH;
        }
        let shown = self.rows.len().min(MAX_TABLE_ROWS);
        let more = self.rows.len() - shown;
        let height = (shown + 1 + usize::from(more > 0)) as f64;
        let width = left.max(6.0);
        let mut scene = Scene::new(WorldRect::from_corners(
            DVec2::new(-0.5, -0.5),
            DVec2::new(width + 0.5, height + 0.5),
        ))
        .titled(self.title.clone());
        let row_y = |row: usize| height - 0.5 - row as f64;
        for (column, heading) in self.columns.iter().enumerate() {
            scene.text(
                DVec2::new(lefts[column], row_y(0)),
                *heading,
                Anchor::Left,
                Role::Guide,
            );
        }
        scene.segment(
            DVec2::new(0.0, height - 1.0),
            DVec2::new(width, height - 1.0),
            Role::Grid,
        );
        for (index, row) in self.rows.iter().take(shown).enumerate() {
            let y = row_y(index + 1);
            let role = if self.highlight == Some(index) {
                scene.push(Shape::Polygon {
                    points: vec![
                        DVec2::new(-0.2, y - 0.5),
                        DVec2::new(width, y - 0.5),
                        DVec2::new(width, y + 0.5),
                        DVec2::new(-0.2, y + 0.5),
                    ],
                    role: Role::Current,
                });
                Role::Chosen
            } else {
                Role::Label
            };
            for (column, cell) in row.iter().enumerate().take(columns) {
                scene.text(
                    DVec2::new(lefts[column], y),
                    cell.clone(),
                    Anchor::Left,
                    role,
                );
            }
        }
        if more > 0 {
            scene.text(
                DVec2::new(0.0, row_y(shown + 1)),
                format!("... {more} more rows"),
                Anchor::Left,
                Role::Guide,
            );
        }
        scene
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Series;

    #[test]
    fn a_plot_scene_spans_its_frame() {
        let plot = Plot {
            title: "V".into(),
            x_label: "λ / nm".into(),
            y_label: "V".into(),
            series: vec![Series {
                name: "V".into(),
                points: vec![[400.0, 0.0], [555.0, 1.0], [700.0, 0.004]],
                role: Role::Ideal,
                filled: true,
                dashed: false,
            }],
        };
        let scene = plot.to_scene();
        let curve = scene
            .shapes
            .iter()
            .rev()
            .find_map(|shape| match shape {
                Shape::Polyline { points, role, .. } if *role == Role::Ideal => Some(points),
                _ => None,
            })
            .expect("the curve");
        assert_eq!(curve[0], DVec2::ZERO);
        assert!((curve[1].y - PLOT_HEIGHT).abs() < 1e-9);
        assert!((curve[2].x - PLOT_WIDTH).abs() < 1e-9);
        assert_eq!(scene.title, "V");
    }

    #[test]
    fn a_table_scene_caps_its_rows() {
        let table = Table {
            title: "AET".into(),
            columns: vec!["edge", "x"],
            rows: (0..50)
                .map(|i| vec![format!("e{i}"), i.to_string()])
                .collect(),
            highlight: Some(2),
        };
        let scene = table.to_scene();
        let texts: Vec<&str> = scene
            .shapes
            .iter()
            .filter_map(|shape| match shape {
                Shape::Text { text, .. } => Some(text.as_str()),
                _ => None,
            })
            .collect();
        assert!(texts.contains(&"e39") && !texts.contains(&"e40"));
        assert!(texts.contains(&"... 10 more rows"));
    }
}
