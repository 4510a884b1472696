//! Flight simulation, object to world (script 3.4.9): an aeroplane given in its own coordinates
//! (`x_p` along the wings, `y_p` up, `z_p` through the nose) is placed at the position P, its nose along
//! the direction of flight DOF, without roll. Instead of composing rotations, the rotation's
//! columns are built directly: r3 = DOF / |DOF|, r1 = (y × DOF) / |y × DOF|, r2 = r3 × r1, and the
//! object-to-world matrix is M = T(P) · R.
//!
//! The script leaves out both normalizations (errata #11): with DOF = (1, 1, 1) / √3 the length
//! |y × DOF| is √6 / 3, and the unnormalized R has determinant 2/3, so it would shrink the plane.
//!
//! ```
//! use stepwise_algorithms::transform::flight::object_to_world;
//!
//! let (r, m) = object_to_world([3.0, 2.0, 1.0], [1.0, 0.0, 1.0]).expect("not vertical");
//! // Level flight: the pilot's up is the world's up.
//! assert!((r[1][1] - 1.0).abs() < 1e-12);
//! // The object's origin lands on the position.
//! assert_eq!(m.apply([0.0, 0.0, 0.0, 1.0]), [3.0, 2.0, 1.0, 1.0]);
//! ```

use std::fmt::Write as _;

use serde::{Deserialize, Serialize};
use serde_json::Value;
use stepwise_core::edit::{Editor, Field, Number};
use stepwise_core::{
    AlgorithmSpec, DVec3, Edit, InputError, Listing, Meta, Milestone, Orbit, Role, Scene, StepInfo,
    Table,
};

use super::compose_3d::{COORDINATE_3D, bounding_box, outline3};
use super::matrix::{Matrix, clean, homogeneous};
use super::ops3d::{linear, translation};
use super::space_axes;
use super::vector::{cross, length, normalized};
use super::{check_components, check_points};
use crate::color::num;
use crate::trace::{Recorder, Snapshot, TraceStepper};

/// The registry entry.
pub struct Flight;

/// Where the aeroplane is, where it flies, and its outline in object coordinates.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlightInput {
    /// The position P in world coordinates.
    pub position: [f64; 3],
    /// The direction of flight (any length but 0, not vertical).
    pub dof: [f64; 3],
    /// The aeroplane's points in object coordinates (`x_p`, `y_p`, `z_p`).
    pub points: Vec<[f64; 3]>,
}

/// Components of directions in the fields.
const DIRECTION: Number = Number::range(-100.0, 100.0).snap(0.1);

impl Edit for FlightInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.reals(
            &Field::new("position", "position P"),
            &mut self.position,
            &COORDINATE_3D,
        );
        e.reals(
            &Field::new("dof", "direction of flight DOF"),
            &mut self.dof,
            &DIRECTION,
        );
        e.polygon_3d(
            &Field::new("points", "aeroplane (object coordinates)"),
            &mut self.points,
            &COORDINATE_3D,
        );
    }
}

impl FlightInput {
    /// Checks the numbers and that DOF has a direction that is not vertical, naming the field.
    pub fn validated(&self) -> Result<(), InputError> {
        check_components("position", &self.position)?;
        check_components("dof", &self.dof)?;
        if normalized(self.dof).is_none() {
            return Err(InputError::field(
                "dof",
                "the direction of flight (0, 0, 0) is zero: there is no direction to fly",
            ));
        }
        if wing(self.dof).is_none() {
            return Err(InputError::field(
                "dof",
                "the direction of flight is vertical: y x DOF is zero, so no wing direction",
            ));
        }
        check_points("points", &self.points)
    }
}

/// y × r3 for the unit direction r3 of `dof`: `(r3_z, 0, -r3_x)`, and its length, `None` when DOF
/// is zero or (nearly) vertical.
fn wing(dof: [f64; 3]) -> Option<([f64; 3], f64)> {
    let r3 = normalized(dof)?;
    let c = cross([0.0, 1.0, 0.0], r3);
    let l = length(c);
    (l > 1e-9).then_some((c, l))
}

/// The rotation's columns r1, r2, r3 (as rows of the returned array: `r[j]` is column j) and
/// M = T(P) · R, or `None` when DOF is zero or vertical.
pub fn object_to_world(position: [f64; 3], dof: [f64; 3]) -> Option<([[f64; 3]; 3], Matrix<4>)> {
    let r3 = normalized(dof)?;
    let (c, l) = wing(dof)?;
    let r1 = c.map(|v| v / l);
    let r2 = cross(r3, r1);
    let columns = [r1, r2, r3];
    Some((columns, translation(position).mul(&rotation(columns))))
}

/// R with the columns `columns`, in a 4x4 matrix.
fn rotation(columns: [[f64; 3]; 3]) -> Matrix<4> {
    linear([0, 1, 2].map(|i| columns.map(|c| c[i])))
}

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The nose direction.
        Nose => "r3 = DOF / |DOF|                    -- z_p, the nose",
        /// The horizontal perpendicular.
        Cross => "c = y × r3 = (r3_z, 0, -r3_x)       -- perpendicular to y and DOF: horizontal",
        /// The wing direction.
        Wing => "r1 = c / |c|                        -- x_p, the wings; the script prints y × DOF",
        /// The pilot's up.
        Up => "r2 = r3 × r1                        -- y_p; the script prints DOF × (y × DOF)",
        /// The rotation.
        Rotation => "R = [r1 | r2 | r3]                  -- columns: the images of x_p, y_p, z_p",
        /// The object-to-world matrix.
        Matrix => "M = T(P) · R                        -- turn first, then move to P",
        /// A point placed in the world.
        Point => "for each object point p:  world = M · (x_p, y_p, z_p, 1)",
        /// The result.
        Return => "return M and the world points",
    }
}

/// What is written for good.
pub type Written = crate::transform::Written<4, [f64; 3]>;

/// The values known after a line.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FlightState {
    /// The position P.
    pub position: [f64; 3],
    /// The direction of flight as given.
    pub dof: [f64; 3],
    /// The object points.
    pub points: Vec<[f64; 3]>,
    /// r3 = DOF / |DOF|.
    pub r3: Option<[f64; 3]>,
    /// c = y × r3 and its length.
    pub c: Option<([f64; 3], f64)>,
    /// r1 = c / |c|.
    pub r1: Option<[f64; 3]>,
    /// r2 = r3 × r1.
    pub r2: Option<[f64; 3]>,
    /// R, once formed.
    pub rotation: Option<Matrix<4>>,
    /// M = T(P) · R, once formed.
    pub matrix: Option<Matrix<4>>,
    /// The point being placed, if any.
    pub point: Option<usize>,
    /// The points placed so far.
    pub placed: Vec<[f64; 3]>,
}

fn vec3(p: [f64; 3]) -> DVec3 {
    DVec3::from_array(p)
}

fn text(v: Option<[f64; 3]>) -> String {
    v.map_or_else(|| "-".to_owned(), |v| homogeneous(v.map(clean)))
}

impl FlightState {
    /// How long the aeroplane's axes are drawn: as long as the aeroplane.
    fn size(&self) -> f64 {
        self.points
            .iter()
            .map(|p| length(*p))
            .fold(1.0_f64, f64::max)
    }
}

impl Snapshot for FlightState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let c_length = self
            .c
            .map_or_else(|| "-".to_owned(), |(_, l)| num(clean(l)));
        let point = self.point.map_or_else(
            || "-".to_owned(),
            |i| {
                let [x, y, z] = self.points[i];
                homogeneous([x, y, z, 1.0])
            },
        );
        let world = self
            .point
            .and_then(|i| self.placed.get(i).copied())
            .map_or_else(|| "-".to_owned(), homogeneous);
        info.var("P", homogeneous(self.position))
            .var("DOF", homogeneous(self.dof))
            .var("r3", text(self.r3))
            .var("c = y × r3", text(self.c.map(|(c, _)| c)))
            .var("|c|", c_length)
            .var("r1", text(self.r1))
            .var("r2", text(self.r2))
            .var("p", point)
            .var("world", world)
    }

    fn tables(&self) -> Vec<Table> {
        let mut tables = Vec::new();
        if let Some(r) = self.rotation {
            tables.push(r.table("R = [r1 | r2 | r3]"));
            tables.push(translation(self.position).table("T(P)"));
        }
        if let Some(m) = self.matrix {
            tables.push(m.table("M = T(P) · R"));
        }
        if !self.placed.is_empty() {
            let rows = self
                .placed
                .iter()
                .enumerate()
                .map(|(i, world)| {
                    let [x, y, z] = self.points[i];
                    vec![
                        stepwise_core::edit::vertex_name("", i),
                        homogeneous([x, y, z, 1.0]),
                        homogeneous(*world),
                    ]
                })
                .collect();
            tables.push(Table {
                title: "points".to_owned(),
                columns: vec!["", "object", "world"],
                rows,
                highlight: self.point,
            });
        }
        tables
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        let mut scene = Scene::new_space(Orbit {
            yaw: 0.5,
            pitch: 0.35,
        })
        .titled("world: the aeroplane at P along DOF (object coordinates dashed)");
        // The aeroplane's axes stick out past its outline.
        let size = 1.3 * self.size();
        // Everything the run will show, so that the frame stays put from step to step.
        let at = vec3(self.position);
        let mut all: Vec<DVec3> = self.points.iter().map(|p| vec3(*p)).collect();
        all.push(at);
        if let Some((columns, m)) = object_to_world(self.position, self.dof) {
            all.extend(columns.iter().map(|r| at + vec3(*r) * size));
            all.extend(
                self.points
                    .iter()
                    .map(|p| vec3(super::compose_3d::point(&m, *p))),
            );
        }
        let (lo, hi) = bounding_box(all);
        space_axes(&mut scene, lo, hi);
        // The aeroplane in its own coordinates, at the world's origin.
        let object: Vec<DVec3> = self.points.iter().map(|p| vec3(*p)).collect();
        outline3(&mut scene, &object, Role::Guide, true, None);
        scene.point3(at, "P", Role::Midpoint);
        if let Some((c, _)) = self.c
            && self.r1.is_none()
        {
            // Unnormalized: shorter than the unit axes unless the flight is level.
            scene.segment3(at, at + vec3(c) * size, Role::Guide, true);
            scene.point3(at + vec3(c) * size, "y × r3", Role::Guide);
        }
        let axes = [
            (self.r1, "x_p = r1", 0),
            (self.r2, "y_p = r2", 1),
            (self.r3, "z_p = DOF", 2),
        ];
        for (axis, name, series) in axes {
            if let Some(axis) = axis {
                let tip = at + vec3(axis) * size;
                scene.segment3(at, tip, Role::Series(series), false);
                scene.point3(tip, name, Role::Series(series));
            }
        }
        if !self.placed.is_empty() {
            let world: Vec<DVec3> = self.placed.iter().map(|p| vec3(*p)).collect();
            let role = if world.len() == self.points.len() {
                Role::Set
            } else {
                Role::Candidate
            };
            outline3(&mut scene, &world, role, false, None);
            if let Some(i) = self.point
                && let Some(to) = world.get(i)
            {
                scene.segment3(object[i], *to, Role::Current, true);
            }
        }
        scene
    }
}

/// Records the construction line by line.
#[allow(
    clippy::too_many_lines,
    reason = "the listing's lines in order, each with its narration"
)]
pub fn run(input: &FlightInput) -> TraceStepper<FlightState> {
    let mut st = FlightState {
        position: input.position,
        dof: input.dof,
        points: input.points.clone(),
        ..FlightState::default()
    };
    let mut rec = Recorder::new(
        format!(
            "Place an aeroplane of {} points at P = {} flying along DOF = {}.",
            st.points.len(),
            homogeneous(st.position),
            homogeneous(st.dof)
        ),
        &st,
    );
    let (Some(r3), Some((c, c_length)), Some((columns, matrix))) = (
        normalized(input.dof),
        wing(input.dof),
        object_to_world(input.position, input.dof),
    ) else {
        // Validation refuses such inputs; an empty record is all that is left to show.
        return rec.finish();
    };
    st.r3 = Some(r3);
    rec.line(
        Line::Nose,
        format!(
            "r3 = DOF / |DOF| = {} / {} = {}: the object's z_p axis, through the nose.",
            homogeneous(input.dof),
            num(clean(length(input.dof))),
            text(Some(r3))
        ),
        &st,
    );
    st.c = Some((c, c_length));
    let level = if (c_length - 1.0).abs() < 1e-9 {
        "1, because the flight is level".to_owned()
    } else {
        let steep = if c_length < 0.2 {
            "; the flight is close to vertical, where the wing direction is barely defined"
        } else {
            ""
        };
        format!(
            "{}, the sine of the angle between y and DOF: less than 1 because the flight is not \
             level{steep}",
            num(clean(c_length))
        )
    };
    rec.line(
        Line::Cross,
        format!(
            "c = y × r3 = {}: perpendicular to the vertical, so the wings stay horizontal (no \
             roll). Its length is {level}.",
            text(Some(c))
        ),
        &st,
    );
    st.r1 = Some(columns[0]);
    rec.line(
        Line::Wing,
        format!(
            "r1 = c / |c| = {}: the wing axis x_p at unit length. Without the division, r1 and \
             the script's r2 = DOF × (y × DOF) would have length {}, and R would shrink the \
             aeroplane (det {} instead of 1).",
            text(Some(columns[0])),
            num(clean(c_length)),
            num(clean(c_length * c_length))
        ),
        &st,
    );
    st.r2 = Some(columns[1]);
    rec.line(
        Line::Up,
        format!(
            "r2 = r3 × r1 = {}: the pilot's up, perpendicular to nose and wings; at unit length \
             already, since r3 and r1 are perpendicular unit vectors.",
            text(Some(columns[1]))
        ),
        &st,
    );
    st.rotation = Some(rotation(columns));
    rec.line(
        Line::Rotation,
        "R = [r1 | r2 | r3]: R (1, 0, 0) = r1, R (0, 1, 0) = r2, R (0, 0, 1) = r3. Its columns \
         are perpendicular unit vectors and r1 × r2 = r3, so R is a rotation (R^T R = I, det R = 1).",
        &st,
    );
    st.matrix = Some(matrix);
    rec.write(
        Line::Matrix,
        Milestone::Write,
        format!(
            "M = T(P) · R: R in the upper-left 3x3, P = {} in the last column. The object's \
             origin lands on P.",
            homogeneous(st.position)
        ),
        &st,
        vec![Written::Matrix(matrix)],
    );
    for index in 0..st.points.len() {
        let [x, y, z] = st.points[index];
        let out = matrix.apply([x, y, z, 1.0]);
        let world = [out[0] / out[3], out[1] / out[3], out[2] / out[3]].map(clean);
        st.point = Some(index);
        st.placed.push(world);
        rec.write(
            Line::Point,
            Milestone::Write,
            format!(
                "M · {} = {} = {}.",
                homogeneous([x, y, z, 1.0]),
                homogeneous(world),
                combination([x, y, z])
            ),
            &st,
            vec![Written::Point(world)],
        );
    }
    st.point = None;
    rec.write(
        Line::Return,
        Milestone::Phase,
        "Done: the aeroplane flies along DOF with its wings level, placed at P.",
        &st,
        Vec::new(),
    );
    rec.finish()
}

/// `P + x r1 + y r2 + z r3` with the zero terms left out and the signs written as such.
fn combination(p: [f64; 3]) -> String {
    let mut text = "P".to_owned();
    for (value, name) in p.iter().zip(["r1", "r2", "r3"]) {
        let value = clean(*value);
        if value != 0.0 {
            let sign = if value < 0.0 { '-' } else { '+' };
            let size = num(value.abs());
            let factor = if size == "1" {
                String::new()
            } else {
                format!("{size} ")
            };
            let _ = write!(text, " {sign} {factor}{name}");
        }
    }
    text
}

impl AlgorithmSpec for Flight {
    type Input = FlightInput;
    type Stepper = TraceStepper<FlightState>;

    const META: Meta = Meta {
        id: "transform.flight",
        title: "Flight: object to world",
        section: "3.4.9",
        chapter: crate::chapters::TRANSFORMATIONS,
    };

    fn example_input() -> FlightInput {
        presets::flying([3.0, 2.0, 1.0], [1.0, 0.0, 1.0])
    }

    fn presets() -> Vec<(&'static str, FlightInput)> {
        vec![
            ("level flight", Self::example_input()),
            (
                "climbing",
                presets::flying([2.0, 1.0, -2.0], [1.0, 1.0, 1.0]),
            ),
            (
                "diving west",
                presets::flying([4.0, 5.0, 0.0], [-2.0, -1.0, 0.0]),
            ),
            (
                "nearly vertical",
                presets::flying([0.0, 2.0, 3.0], [0.2, 2.0, 0.1]),
            ),
        ]
    }

    fn listing(_input: &FlightInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &FlightInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(input: &FlightInput, items: &[Written]) -> Value {
        Written::output(items, input.points.len(), "points")
    }
}

/// The presets' aeroplane and flights.
pub mod presets {
    use super::FlightInput;

    /// A paper plane in object coordinates: the nose on `+z_p`, the wing tips on `±x_p`, a tail
    /// fin up along `+y_p`, as one closed outline.
    pub const AEROPLANE: [[f64; 3]; 7] = [
        [0.0, 0.0, 3.0],
        [2.0, 0.0, -1.5],
        [0.0, 0.0, -0.5],
        [0.0, 1.2, -1.5],
        [0.0, 0.0, -1.5],
        [0.0, 0.0, -0.5],
        [-2.0, 0.0, -1.5],
    ];

    /// The aeroplane at `position` flying along `dof`.
    pub fn flying(position: [f64; 3], dof: [f64; 3]) -> FlightInput {
        FlightInput {
            position,
            dof,
            points: AEROPLANE.to_vec(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::Rng;
    use glam::{DMat3, DMat4, DVec3 as V};
    use serde_json::json;

    fn final_output(input: &FlightInput) -> Value {
        crate::testing::output_at_end("transform.flight", input)
    }

    fn matrix_of(value: &Value) -> DMat4 {
        let rows: Vec<Vec<f64>> = serde_json::from_value(value.clone()).expect("a matrix");
        let mut cols = [0.0; 16];
        for (i, row) in rows.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                cols[j * 4 + i] = *v;
            }
        }
        DMat4::from_cols_array(&cols)
    }

    #[test]
    fn random_flights_give_a_rotation_without_roll_that_glam_agrees_with() {
        let mut rng = Rng(0x2545_f491_4f6c_dd1d);
        let mut checked = 0;
        while checked < 300 {
            let dof = rng.vector(10.0);
            let position = rng.vector(50.0);
            let d = V::from_array(dof);
            if d.length() < 1e-3 || V::Y.cross(d).length() < 1e-3 * d.length() {
                continue;
            }
            checked += 1;
            let (columns, m) = object_to_world(position, dof).expect("not vertical");
            let r = DMat3::from_cols(
                V::from_array(columns[0]),
                V::from_array(columns[1]),
                V::from_array(columns[2]),
            );
            // Orthonormal, right-handed.
            assert!(
                (r.transpose() * r).abs_diff_eq(DMat3::IDENTITY, 1e-12),
                "{dof:?}"
            );
            assert!((r.determinant() - 1.0).abs() < 1e-12);
            // The nose goes along DOF, the wings stay horizontal.
            assert!((r * V::Z - d.normalize()).length() < 1e-12);
            assert!(columns[0][1].abs() < 1e-15, "r1 has no y: no roll");
            // glam's construction from the definitions.
            let r1 = V::Y.cross(d).normalize();
            let reference = DMat3::from_cols(r1, d.cross(r1).normalize(), d.normalize());
            assert!(r.abs_diff_eq(reference, 1e-12));
            let world =
                DMat4::from_translation(V::from_array(position)) * DMat4::from_mat3(reference);
            assert!(DMat4::from(m).abs_diff_eq(world, 1e-12));
            // Through the whole run: the output matrix and points agree with glam.
            let input = FlightInput {
                position,
                dof,
                points: vec![[1.0, 2.0, 3.0], [-0.5, 0.0, 4.0]],
            };
            let output = final_output(&input);
            assert!(matrix_of(&output["matrix"]).abs_diff_eq(world, 1e-9));
            for (p, got) in input
                .points
                .iter()
                .zip(output["points"].as_array().expect("points"))
            {
                let want = world.transform_point3(V::from_array(*p));
                let got: [f64; 3] = serde_json::from_value(got.clone()).expect("a point");
                assert!((V::from_array(got) - want).length() < 1e-9);
            }
        }
    }

    #[test]
    fn the_script_example_needs_the_normalization() {
        // Errata #11: DOF = (1, 1, 1) / √3 gives |y × DOF| = √6 / 3, and the unnormalized
        // columns y × DOF, DOF × (y × DOF), DOF have determinant 2/3.
        let d = V::ONE.normalize();
        let (c, l) = wing([1.0, 1.0, 1.0]).expect("not vertical");
        assert!((l - 6.0_f64.sqrt() / 3.0).abs() < 1e-12);
        assert!((V::from_array(c) - V::Y.cross(d)).length() < 1e-12);
        let printed = DMat3::from_cols(V::Y.cross(d), d.cross(V::Y.cross(d)), d);
        assert!((printed.determinant() - 2.0 / 3.0).abs() < 1e-12);
        let (columns, _) = object_to_world([0.0; 3], [1.0, 1.0, 1.0]).expect("not vertical");
        let r = DMat3::from_cols_array_2d(&columns);
        assert!((r.determinant() - 1.0).abs() < 1e-12);
        // The run says so.
        let algorithm = crate::find("transform.flight").expect("registered");
        let mut run = algorithm
            .start_text(r#"{"position": [0, 0, 0], "dof": [1, 1, 1], "points": [[0, 0, 1]]}"#)
            .expect("valid");
        run.seek(2);
        assert!(
            run.info().narration.contains("0.8165"),
            "{}",
            run.info().narration
        );
    }

    #[test]
    fn level_flight_keeps_the_pilot_upright() {
        // DOF = (1, 0, 1): the nose along (1, 0, 1) / √2, the wings along (1, 0, -1) / √2, up = y.
        let output = final_output(&Flight::example_input());
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let m = matrix_of(&output["matrix"]);
        let want = DMat4::from_cols_array_2d(&[
            [h, 0.0, -h, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [h, 0.0, h, 0.0],
            [3.0, 2.0, 1.0, 1.0],
        ]);
        assert!(m.abs_diff_eq(want, 1e-12), "{m}");
        // The nose (0, 0, 3) is 3 along DOF from P.
        let nose: [f64; 3] = serde_json::from_value(output["points"][0].clone()).expect("a point");
        assert!((V::from_array(nose) - V::new(3.0 + 3.0 * h, 2.0, 1.0 + 3.0 * h)).length() < 1e-12);
    }

    #[test]
    fn outputs_are_null_until_computed() {
        let algorithm = crate::find("transform.flight").expect("registered");
        let mut run = algorithm
            .start_text(
                r#"{"position": [1, 2, 3], "dof": [0, 0, 1], "points": [[1, 0, 0], [0, 0, 1]]}"#,
            )
            .expect("valid");
        assert_eq!(run.output(), json!({"matrix": null, "points": null}));
        // After M is formed, the matrix is known but not yet all points.
        run.seek(6);
        assert!(run.output()["matrix"].is_array());
        assert!(run.output()["points"].is_null());
        run.seek(run.total_steps());
        assert_eq!(
            run.output(),
            json!({
                "matrix": [[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 2.0], [0.0, 0.0, 1.0, 3.0], [0.0, 0.0, 0.0, 1.0]],
                "points": [[2.0, 2.0, 3.0], [1.0, 2.0, 4.0]]
            })
        );
    }

    #[test]
    fn bad_input_names_the_field() {
        let algorithm = crate::find("transform.flight").expect("registered");
        for (text, field, words) in [
            (
                r#"{"position": [0, 0, 0], "dof": [0, 0, 0], "points": [[0, 0, 1]]}"#,
                "dof",
                "zero",
            ),
            (
                r#"{"position": [0, 0, 0], "dof": [0, -3, 0], "points": [[0, 0, 1]]}"#,
                "dof",
                "vertical",
            ),
            (
                r#"{"position": [0, 1e9, 0], "dof": [1, 0, 0], "points": [[0, 0, 1]]}"#,
                "position[1]",
                "",
            ),
            (
                r#"{"position": [0, 0, 0], "dof": [1, 0, 2e4], "points": [[0, 0, 1]]}"#,
                "dof[2]",
                "",
            ),
            (
                r#"{"position": [0, 0, 0], "dof": [1, 0, 0], "points": []}"#,
                "points",
                "",
            ),
            (
                r#"{"position": [0, 0, 0], "dof": [1, 0, 0], "points": [[0, 0, 1], [0, 5000, 0]]}"#,
                "points[1][1]",
                "",
            ),
            (
                r#"{"position": [0, 0], "dof": [1, 0, 0], "points": [[0, 0, 1]]}"#,
                "position",
                "",
            ),
            (
                r#"{"position": [0, 0, 0], "dof": [1, 0, 0], "points": [[0, 0, 1]], "yaw": 3}"#,
                "",
                "yaw",
            ),
        ] {
            let error = algorithm
                .start_text(text)
                .err()
                .expect("refused")
                .to_string();
            if !field.is_empty() {
                assert!(error.contains(&format!("`{field}`")), "{text}: {error}");
            }
            assert!(error.contains(words), "{text}: {error}");
        }
    }
}
