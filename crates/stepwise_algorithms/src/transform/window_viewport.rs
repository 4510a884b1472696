//! Window to viewport (script 3.3.2, Eq. 3.13): a window in world coordinates mapped onto a
//! viewport of the device as three matrices, M_WV = T(umin, vmin) · S(su, sv) · T(-xmin, -ymin),
//! with every point followed through the three stages.
//!
//! A viewport given upside down (`vmin > vmax`) mirrors the picture, which is what a device whose
//! y axis points down needs; the script's matrix handles it unchanged.
//!
//! ```
//! use stepwise_algorithms::transform::window_viewport::window_to_viewport;
//!
//! let m = window_to_viewport([0.0, 0.0, 10.0, 5.0], [100.0, 50.0, 300.0, 100.0]);
//! assert_eq!(m.apply([5.0, 2.5, 1.0]), [200.0, 75.0, 1.0]);
//! ```

use serde::{Deserialize, Serialize};
use serde_json::Value;
use stepwise_core::edit::{Editor, Field, Number, Place, RECT};
use stepwise_core::{
    AlgorithmSpec, DVec2, Edit, InputError, Listing, Meta, Milestone, Panel, Role, Scene, StepInfo,
    Table,
};

use super::matrix::{Matrix, clean, homogeneous};
use super::ops::{scaling, translation};
use super::{check_points, check_value, outline, plane_scene, plane_scene_with_axes};
use crate::color::num;
use crate::trace::{Recorder, Snapshot, TraceStepper};

/// The registry entry.
pub struct WindowViewport;

/// A window, a viewport and the points to map.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindowViewportInput {
    /// The window in world coordinates, `[xmin, ymin, xmax, ymax]`.
    pub window: [f64; 4],
    /// The viewport in device coordinates, `[umin, vmin, umax, vmax]`.
    pub viewport: [f64; 4],
    /// The points to map.
    pub points: Vec<[f64; 2]>,
}

/// World coordinates of windows and points.
const WORLD: Number = Number::range(-1000.0, 1000.0).snap(0.5);
/// Device coordinates of viewports.
const DEVICE: Number = Number::range(-1000.0, 1000.0).snap(1.0);
/// Component names of viewports.
const VIEWPORT: &[&str] = &["umin", "vmin", "umax", "vmax"];

impl Edit for WindowViewportInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        let window = Field::new("window", "window")
            .components(RECT)
            .placed(Place::Rect);
        e.reals(&window, &mut self.window, &WORLD);
        let viewport = Field::new("viewport", "viewport")
            .components(VIEWPORT)
            .placed(Place::Rect)
            .in_panel(1);
        e.reals(&viewport, &mut self.viewport, &DEVICE);
        e.polygon_2d(
            &Field::new("points", "points").placed(Place::Vertices { prefix: "P" }),
            &mut self.points,
            &WORLD,
        );
    }
}

impl WindowViewportInput {
    /// Checks the rectangles (finite, not of zero width or height) and the points.
    pub fn validated(&self) -> Result<(), InputError> {
        for (field, rect, names) in [
            ("window", self.window, ["x", "y"]),
            ("viewport", self.viewport, ["u", "v"]),
        ] {
            for (index, value) in rect.iter().enumerate() {
                check_value(&format!("{field}[{index}]"), *value)?;
            }
            for axis in 0..2 {
                // A narrower extent would scale by more than 1e9, past any picture (and, near
                // zero, past the largest number).
                if (rect[axis + 2] - rect[axis]).abs() < 1e-6 {
                    return Err(InputError::field(
                        field,
                        format!(
                            "{0}min = {1} and {0}max = {3}: the {field} has no {2} (less than 1e-6), so nothing maps onto it",
                            names[axis],
                            num(rect[axis]),
                            ["width", "height"][axis],
                            num(rect[axis + 2])
                        ),
                    ));
                }
            }
        }
        if self.window[0] > self.window[2] || self.window[1] > self.window[3] {
            return Err(InputError::field(
                "window",
                "give the window as [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax",
            ));
        }
        check_points("points", &self.points)
    }
}

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The first translation.
        ToOrigin => "T1 = T(-xmin, -ymin)          -- the window's corner to the origin",
        /// The scaling.
        Scale => "S = S((umax - umin) / (xmax - xmin), (vmax - vmin) / (ymax - ymin))",
        /// The second translation.
        ToViewport => "T2 = T(umin, vmin)            -- the origin to the viewport's corner",
        /// The product.
        Product => "M_WV = T2 · S · T1             -- T1 acts first",
        /// A point through the three stages.
        Stages => "for each point P: T1 · P, then S · (T1 · P), then T2 · (S · T1 · P)",
        /// The point mapped in one product.
        Point => "    (u, v, 1) = M_WV · (x, y, 1)",
        /// The result.
        Return => "return M_WV and the mapped points",
    }
}

/// What is written for good.
pub type Written = crate::transform::Written<3, [f64; 2]>;

/// The values known after a line.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct WindowViewportState {
    /// The window.
    pub window: [f64; 4],
    /// The viewport.
    pub viewport: [f64; 4],
    /// The points.
    pub points: Vec<DVec2>,
    /// T1, S, T2 as far as known.
    pub factors: [Option<Matrix<3>>; 3],
    /// M_WV, once formed.
    pub matrix: Option<Matrix<3>>,
    /// The point followed, and its stages after T1, S and T2.
    pub followed: Option<(usize, [DVec2; 3])>,
    /// The points mapped so far.
    pub mapped: Vec<DVec2>,
}

/// The window's corners, or the viewport's.
fn corners(rect: [f64; 4]) -> Vec<DVec2> {
    let [x0, y0, x1, y1] = rect;
    vec![
        DVec2::new(x0, y0),
        DVec2::new(x1, y0),
        DVec2::new(x1, y1),
        DVec2::new(x0, y1),
    ]
}

/// `points` moved by `m`.
fn moved(m: &Matrix<3>, points: &[DVec2]) -> Vec<DVec2> {
    points
        .iter()
        .map(|p| {
            let [x, y, _] = m.apply([p.x, p.y, 1.0]);
            DVec2::new(x, y)
        })
        .collect()
}

impl Snapshot for WindowViewportState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let [x0, y0, x1, y1] = self.window;
        let [u0, v0, u1, v1] = self.viewport;
        let followed = self.followed.map_or_else(
            || "-".to_owned(),
            |(index, _)| {
                let p = self.points[index];
                format!("P{} = {}", index + 1, homogeneous([p.x, p.y, 1.0]))
            },
        );
        info.var("su", (u1 - u0) / (x1 - x0))
            .var("sv", (v1 - v0) / (y1 - y0))
            .var("P", followed)
            .var("mapped", self.mapped.len() as i64)
    }

    fn tables(&self) -> Vec<Table> {
        let names = ["T1 = T(-xmin, -ymin)", "S", "T2 = T(umin, vmin)"];
        let mut tables: Vec<Table> = self
            .factors
            .iter()
            .zip(names)
            .filter_map(|(m, name)| m.map(|m| m.table(name)))
            .collect();
        if let Some(m) = self.matrix {
            tables.push(m.table("M_WV = T2 · S · T1"));
        }
        if !self.mapped.is_empty() {
            tables.push(Table {
                title: "mapped points".to_owned(),
                columns: vec!["", "(x, y)", "(u, v)"],
                rows: self
                    .mapped
                    .iter()
                    .zip(&self.points)
                    .enumerate()
                    .map(|(index, (q, p))| {
                        vec![
                            format!("P{}", index + 1),
                            format!("({}, {})", num(p.x), num(p.y)),
                            format!("({}, {})", num(q.x), num(q.y)),
                        ]
                    })
                    .collect(),
                highlight: self.followed.map(|(index, _)| index),
            });
        }
        if let Some((index, stages)) = self.followed {
            let p = self.points[index];
            let mut rows = vec![vec!["P".to_owned(), homogeneous([p.x, p.y, 1.0])]];
            for (name, q) in ["T1 · P", "S · T1 · P", "T2 · S · T1 · P"]
                .iter()
                .zip(stages)
            {
                rows.push(vec![(*name).to_owned(), homogeneous([q.x, q.y, 1.0])]);
            }
            tables.push(Table {
                title: format!("P{} through the stages", index + 1),
                columns: vec!["", "(x, y, W)"],
                rows,
                highlight: None,
            });
        }
        tables
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        let window = corners(self.window);
        let at_origin = self.factors[0].map(|t1| moved(&t1, &window));
        let mut world_points = window.clone();
        world_points.extend(at_origin.iter().flatten());
        world_points.extend(&self.points);
        let mut scene = plane_scene(world_points).titled("world: the window");
        outline(&mut scene, &window, Role::Ideal, false, None);
        scene.point(window[0], "(xmin, ymin)", Role::Label);
        if let Some(shifted) = &at_origin {
            outline(&mut scene, shifted, Role::Guide, true, None);
            scene.point(shifted[2], "T1 · window", Role::Guide);
        }
        let followed = self.followed.map(|(index, _)| index);
        for (index, p) in self.points.iter().enumerate() {
            let role = if followed == Some(index) {
                Role::Current
            } else {
                Role::Guide
            };
            scene.point(*p, format!("P{}", index + 1), role);
        }
        if let Some((_, stages)) = self.followed {
            scene.push(stepwise_core::Shape::Arrow {
                from: self.points[followed.unwrap_or(0)],
                to: stages[0],
                role: Role::Guide,
            });
            scene.point(stages[0], "T1 · P", Role::Midpoint);
        }
        // The device: the scaled window at the origin, then the viewport.
        let viewport = corners(self.viewport);
        let scaled = match (self.factors[0], self.factors[1]) {
            (Some(t1), Some(s)) => Some(moved(&s.mul(&t1), &window)),
            _ => None,
        };
        let mut device_points = viewport.clone();
        device_points.extend(scaled.iter().flatten());
        device_points.extend(&self.mapped);
        let mut device =
            plane_scene_with_axes(device_points, ["u", "v"]).titled("device: the viewport");
        outline(&mut device, &viewport, Role::Chosen, false, None);
        device.point(viewport[0], "(umin, vmin)", Role::Label);
        if let Some(scaled) = &scaled {
            outline(&mut device, scaled, Role::Guide, true, None);
            device.point(scaled[2], "S · T1 · window", Role::Guide);
        }
        for (index, q) in self.mapped.iter().enumerate() {
            device.point(*q, format!("P{}'", index + 1), Role::Set);
        }
        if let Some((_, stages)) = self.followed {
            device.point(stages[1], "S · T1 · P", Role::Midpoint);
            device.push(stepwise_core::Shape::Arrow {
                from: stages[1],
                to: stages[2],
                role: Role::Current,
            });
            device.point(stages[2], "", Role::Current);
        }
        scene.add_panel(Panel::Scene(Box::new(device)));
        scene
    }
}

/// T(umin, vmin) · S(su, sv) · T(-xmin, -ymin) (3.13).
pub fn window_to_viewport(window: [f64; 4], viewport: [f64; 4]) -> Matrix<3> {
    let [t1, s, t2] = factors(window, viewport);
    t2.mul(&s).mul(&t1)
}

/// The three factors T1, S, T2.
fn factors(window: [f64; 4], viewport: [f64; 4]) -> [Matrix<3>; 3] {
    let [x0, y0, x1, y1] = window;
    let [u0, v0, u1, v1] = viewport;
    [
        translation([-x0, -y0]),
        scaling([(u1 - u0) / (x1 - x0), (v1 - v0) / (y1 - y0)]),
        translation([u0, v0]),
    ]
}

/// Records the mapping line by line.
#[allow(
    clippy::too_many_lines,
    reason = "one block per listing line, in listing order, reads like the listing"
)]
pub fn run(input: &WindowViewportInput) -> TraceStepper<WindowViewportState> {
    let mut st = WindowViewportState {
        window: input.window,
        viewport: input.viewport,
        points: input.points.iter().map(|p| DVec2::from_array(*p)).collect(),
        ..WindowViewportState::default()
    };
    let [x0, y0, x1, y1] = input.window;
    let [u0, v0, u1, v1] = input.viewport;
    let mut rec = Recorder::new(
        format!(
            "Map the window [{}, {}] x [{}, {}] onto the viewport [{}, {}] x [{}, {}].",
            num(x0),
            num(x1),
            num(y0),
            num(y1),
            num(u0),
            num(u1),
            num(v0),
            num(v1)
        ),
        &st,
    );
    let [t1, s, t2] = factors(input.window, input.viewport);
    st.factors[0] = Some(t1);
    rec.line(
        Line::ToOrigin,
        format!(
            "T1 = T({}, {}) moves the window's lower-left corner to the origin.",
            num(clean(-x0)),
            num(clean(-y0))
        ),
        &st,
    );
    st.factors[1] = Some(s);
    let (su, sv) = (s.0[0][0], s.0[1][1]);
    let mut uniform = if (su.abs() - sv.abs()).abs() < 1e-12 {
        "uniform: window and viewport have the same aspect ratio".to_owned()
    } else {
        "not uniform: the aspect ratios differ, so the picture is stretched".to_owned()
    };
    for (factor, axis) in [(su, "u"), (sv, "v")] {
        if factor < 0.0 {
            uniform.push_str("; ");
            uniform.push_str(axis);
            uniform.push_str(" runs the other way, so the picture is mirrored");
        }
    }
    rec.line(
        Line::Scale,
        format!(
            "S = S({} / {}, {} / {}) = S({}, {}), {uniform}.",
            num(u1 - u0),
            num(x1 - x0),
            num(v1 - v0),
            num(y1 - y0),
            num(clean(su)),
            num(clean(sv))
        ),
        &st,
    );
    st.factors[2] = Some(t2);
    rec.line(
        Line::ToViewport,
        format!(
            "T2 = T({}, {}) moves the origin to the viewport's corner (umin, vmin).",
            num(u0),
            num(v0)
        ),
        &st,
    );
    let m = t2.mul(&s).mul(&t1);
    st.matrix = Some(m);
    rec.write(
        Line::Product,
        Milestone::Write,
        format!(
            "M_WV = T2 · S · T1: u = {} x + {}, v = {} y + {} (3.13).",
            num(clean(m.0[0][0])),
            num(clean(m.0[0][2])),
            num(clean(m.0[1][1])),
            num(clean(m.0[1][2]))
        ),
        &st,
        vec![Written::Matrix(m)],
    );
    for index in 0..st.points.len() {
        let p = st.points[index];
        let after_t1 = moved(&t1, &[p])[0];
        let after_s = moved(&s, &[after_t1])[0];
        let after_t2 = moved(&t2, &[after_s])[0];
        st.followed = Some((index, [after_t1, after_s, after_t2]));
        rec.line(
            Line::Stages,
            format!(
                "P{} = ({}, {}): T1 gives ({}, {}), S gives ({}, {}), T2 gives ({}, {}).",
                index + 1,
                num(p.x),
                num(p.y),
                num(clean(after_t1.x)),
                num(clean(after_t1.y)),
                num(clean(after_s.x)),
                num(clean(after_s.y)),
                num(clean(after_t2.x)),
                num(clean(after_t2.y))
            ),
            &st,
        );
        let [u, v, w] = m.apply([p.x, p.y, 1.0]);
        let mapped = DVec2::new(clean(u), clean(v));
        st.mapped.push(mapped);
        rec.write(
            Line::Point,
            Milestone::Write,
            format!(
                "M_WV · {} = {}: the one product gives the same point.",
                homogeneous([p.x, p.y, 1.0]),
                homogeneous([u, v, w])
            ),
            &st,
            vec![Written::Point(mapped.to_array())],
        );
    }
    st.followed = None;
    rec.write(
        Line::Return,
        Milestone::Phase,
        "Done: every point of the window lands in the viewport, in the same relative place.",
        &st,
        Vec::new(),
    );
    rec.finish()
}

impl AlgorithmSpec for WindowViewport {
    type Input = WindowViewportInput;
    type Stepper = TraceStepper<WindowViewportState>;

    const META: Meta = Meta {
        id: "transform.window_viewport",
        title: "Window to viewport",
        section: "3.3.2",
        chapter: crate::chapters::TRANSFORMATIONS,
    };

    fn example_input() -> WindowViewportInput {
        WindowViewportInput {
            window: [2.0, 1.0, 12.0, 6.0],
            viewport: [100.0, 50.0, 300.0, 150.0],
            points: vec![[7.0, 3.5], [4.0, 5.0], [11.0, 2.0]],
        }
    }

    fn presets() -> Vec<(&'static str, WindowViewportInput)> {
        vec![
            ("same aspect", Self::example_input()),
            (
                "stretched",
                WindowViewportInput {
                    window: [-2.0, 1.0, 2.0, 3.0],
                    viewport: [0.0, 0.0, 640.0, 480.0],
                    points: vec![[1.0, 2.0], [-1.5, 1.5]],
                },
            ),
            (
                "device y down",
                WindowViewportInput {
                    window: [0.0, 0.0, 4.0, 3.0],
                    viewport: [0.0, 480.0, 640.0, 0.0],
                    points: vec![[1.0, 1.0], [3.0, 2.5]],
                },
            ),
        ]
    }

    fn listing(_input: &WindowViewportInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &WindowViewportInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(input: &WindowViewportInput, items: &[Written]) -> Value {
        Written::output(items, input.points.len(), "points")
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::float_cmp, reason = "the values compared are exact in binary")]
    use super::*;
    use serde_json::json;

    fn output(text: &str) -> Value {
        let algorithm = crate::find("transform.window_viewport").expect("registered");
        let mut run = algorithm.start_text(text).expect("valid");
        run.seek(run.total_steps());
        run.output()
    }

    #[test]
    fn the_script_formula_on_two_examples() {
        // (3.13): M = [su 0 umin - xmin su; 0 sv vmin - ymin sv; 0 0 1].
        assert_eq!(
            output(
                r#"{"window": [0, 0, 10, 5], "viewport": [100, 50, 300, 100], "points": [[5, 2.5]]}"#
            ),
            json!({"matrix": [[20.0, 0.0, 100.0], [0.0, 10.0, 50.0], [0.0, 0.0, 1.0]], "points": [[200.0, 75.0]]})
        );
        assert_eq!(
            output(
                r#"{"window": [-2, 1, 2, 3], "viewport": [0, 0, 640, 480], "points": [[1, 2]]}"#
            ),
            json!({"matrix": [[160.0, 0.0, 320.0], [0.0, 240.0, -240.0], [0.0, 0.0, 1.0]], "points": [[480.0, 240.0]]})
        );
    }

    #[test]
    fn corners_go_to_corners_on_random_rectangles() {
        let mut rng = crate::testing::Rng(0x1234_5678_9abc_def1);
        let mut real = move || rng.real(-100.0, 100.0);
        for _ in 0..500 {
            let (x0, y0) = (real(), real());
            let window = [x0, y0, x0 + real().abs() + 0.1, y0 + real().abs() + 0.1];
            let viewport = [real(), real(), real(), real()];
            if viewport[0] == viewport[2] || viewport[1] == viewport[3] {
                continue;
            }
            let m = window_to_viewport(window, viewport);
            for (corner, image) in [(0, 0), (2, 2)].iter().zip([(0, 1), (2, 3)]) {
                let _ = corner;
                let [u, v, w] = m.apply([window[image.0], window[image.1], 1.0]);
                assert!(
                    (u - viewport[image.0]).abs() < 1e-9 && (v - viewport[image.1]).abs() < 1e-9
                );
                assert_eq!(w, 1.0);
            }
            // The centre goes to the centre.
            let [u, v, _] = m.apply([
                window[0].midpoint(window[2]),
                window[1].midpoint(window[3]),
                1.0,
            ]);
            assert!((u - viewport[0].midpoint(viewport[2])).abs() < 1e-9);
            assert!((v - viewport[1].midpoint(viewport[3])).abs() < 1e-9);
        }
    }

    #[test]
    fn degenerate_rectangles_are_refused_by_name() {
        let algorithm = crate::find("transform.window_viewport").expect("registered");
        for (text, field) in [
            (
                r#"{"window": [0, 0, 0, 5], "viewport": [0, 0, 1, 1], "points": [[0, 0]]}"#,
                "window",
            ),
            (
                r#"{"window": [0, 0, 1, 1], "viewport": [0, 3, 1, 3], "points": [[0, 0]]}"#,
                "viewport",
            ),
            (
                r#"{"window": [2, 0, 1, 1], "viewport": [0, 0, 1, 1], "points": [[0, 0]]}"#,
                "window",
            ),
            (
                r#"{"window": [0, 0, 1, 1], "viewport": [0, 0, 1, 1], "points": []}"#,
                "points",
            ),
        ] {
            let error = algorithm.start_text(text).err().expect("refused");
            assert!(
                error.to_string().contains(&format!("`{field}`")),
                "{text}: {error}"
            );
        }
    }
}
