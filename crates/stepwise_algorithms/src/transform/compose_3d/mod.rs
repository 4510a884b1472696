//! Composite 3D transformations (script 3.4): each operation's 4x4 matrix, the running product
//! `M = M_k ··· M_1` formed entry by entry, every point multiplied as a column (x, y, z, 1), and the
//! normals moved by (M^-1)^T (3.4.7) beside the wrong M n.
//!
//! The inverse-transpose is formed from the 3x3 part A of M by its cofactors: the columns of
//! (A^-1)^T are a2 × a3, a3 × a1 and a1 × a2 over det A, where a1, a2, a3 are A's columns. Each
//! is perpendicular to two moved tangent directions, which is why a normal moved by it stays
//! perpendicular to the moved surface; under a non-uniform scale M n does not.
//!
//! ```
//! use stepwise_algorithms::transform::compose_3d::inverse_transpose;
//! use stepwise_algorithms::transform::ops3d::{Op3d, compose};
//!
//! let m = compose(&[Op3d::Scale { factors: [2.0, 1.0, 1.0], about: None }]);
//! let (det, n) = inverse_transpose(&m).expect("invertible");
//! assert_eq!(det, 2.0);
//! assert_eq!(n.apply([1.0, 1.0, 0.0, 0.0]), [0.5, 1.0, 0.0, 0.0]);
//! ```

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use stepwise_core::edit::{Editor, Field, Number, vertex_name};
use stepwise_core::{AlgorithmSpec, Edit, InputError, Listing, Meta, Milestone};

use super::composition::{Composition, FoldLines, record_fold};
use super::matrix::{Matrix, clean, homogeneous};
use super::ops3d::{Axis, Op3d, Ops3d, compose};
use super::vector::{angle_degrees, cross, dot, normalized};
use super::{MAX_OPS, MAX_VERTICES, check_components, check_count, check_points};
use crate::color::num;
use crate::trace::{Recorder, TraceStepper};

mod scene;

pub use scene::{bounding_box, outline3};

/// The registry entry.
pub struct Compose3d;

/// Points, normals and the operations applied to them, `ops[0]` first.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Compose3dInput {
    /// The points (a face's vertices when there are three or more).
    pub points: Vec<[f64; 3]>,
    /// Normals, normal i sitting at point i (at the points' centroid when there is no point i);
    /// may be empty.
    #[serde(default)]
    pub normals: Vec<[f64; 3]>,
    /// The operations, first applied first.
    pub ops: Ops3d,
}

/// Coordinates of points and normals in the fields.
pub const COORDINATE_3D: Number = Number::range(-100.0, 100.0).snap(0.5);

impl Edit for Compose3dInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.polygon_3d(
            &Field::new("points", "points"),
            &mut self.points,
            &COORDINATE_3D,
        );
        e.polygon_3d(
            &Field::new("normals", "normals (normal i at point i)"),
            &mut self.normals,
            &COORDINATE_3D,
        );
        e.lines(
            &Field::new("ops", "operations (first applied first)"),
            &mut self.ops,
        );
    }
}

impl Compose3dInput {
    /// Checks the points, normals and operations, naming the field at fault; with normals, M
    /// must have an inverse.
    pub fn validated(&self) -> Result<(), InputError> {
        check_points("points", &self.points)?;
        if self.normals.len() > MAX_VERTICES {
            return Err(InputError::field(
                "normals",
                format!(
                    "{} normals is more than the {MAX_VERTICES} allowed",
                    self.normals.len()
                ),
            ));
        }
        for (i, n) in self.normals.iter().enumerate() {
            check_components(&format!("normals[{i}]"), n)?;
            if normalized(*n).is_none() {
                return Err(InputError::field(
                    format!("normals[{i}]"),
                    "the normal (0, 0, 0) has no direction",
                ));
            }
        }
        check_count("ops", self.ops.0.len(), MAX_OPS, "operations")?;
        for (index, op) in self.ops.0.iter().enumerate() {
            op.check(&format!("ops[{index}]"))?;
        }
        if !self.normals.is_empty() && inverse_transpose(&compose(&self.ops.0)).is_none() {
            return Err(InputError::field(
                "ops",
                "singular matrix where the inverse is needed: det A = 0 (a scale factor 0 \
                 flattens space), so (M^-1)^T does not exist to move the normals",
            ));
        }
        Ok(())
    }
}

/// The 3x3 part A of `m` (rotation, scaling, shear), as its columns a1, a2, a3.
fn columns(m: &Matrix<4>) -> [[f64; 3]; 3] {
    [0, 1, 2].map(|j| [m.0[0][j], m.0[1][j], m.0[2][j]])
}

/// det A and (A^-1)^T placed in a 4x4 matrix that leaves W alone, from the cofactors: the
/// columns a2 × a3, a3 × a1, a1 × a2 over det A. `None` when A is singular (relative to its size).
pub fn inverse_transpose(m: &Matrix<4>) -> Option<(f64, Matrix<4>)> {
    let [a1, a2, a3] = columns(m);
    let det = dot(a1, cross(a2, a3));
    let size = [a1, a2, a3].iter().map(|a| dot(*a, *a)).sum::<f64>().sqrt();
    if !det.is_finite() || det.abs() <= 1e-12 * size.powi(3) {
        return None;
    }
    let cols = [cross(a2, a3), cross(a3, a1), cross(a1, a2)];
    let mut n = Matrix::identity();
    for (i, row) in n.0.iter_mut().take(3).enumerate() {
        for (j, col) in cols.iter().enumerate() {
            row[j] = col[i] / det;
        }
    }
    Some((det, n))
}

/// The first three components of `m` times the direction (v, 0).
pub(crate) fn direction(m: &Matrix<4>, v: [f64; 3]) -> [f64; 3] {
    let out = m.apply([v[0], v[1], v[2], 0.0]);
    [out[0], out[1], out[2]]
}

/// `m` times the point (p, 1), homogenized.
pub(crate) fn point(m: &Matrix<4>, p: [f64; 3]) -> [f64; 3] {
    let out = m.apply([p[0], p[1], p[2], 1.0]);
    [out[0] / out[3], out[1] / out[3], out[2] / out[3]]
}

stepwise_core::listing! {
    /// The lines of the listing.
    enum Line {
        /// The product starts as the identity.
        Start => "M = I                                        -- nothing done yet",
        /// The next operation's matrix.
        OpMatrix => "for k = 1 .. n:  M_k = 4x4 matrix of operation k",
        /// A rotation about any axis by (3.23).
        Axis => "    any axis U: u = U / |U|, R_u(θ) by (3.23)  -- the script prints + u_x sin θ at (2, 3)",
        /// One entry of the product.
        Entry => "    (M_k · M)[i][j] = row i of M_k · column j of M",
        /// The product complete.
        Product => "    M = M_k · M                              -- M_k acts after all before it",
        /// A point multiplied.
        Point => "for each point P = (x, y, z, 1):  P' = M · P = (X, Y, Z, W)",
        /// The determinant of the 3x3 part.
        Det => "A = upper-left 3x3 of M;  det A = a1 · (a2 × a3), not 0",
        /// The inverse-transpose.
        InverseT => "N = (M^-1)^T:  (A^-1)^T = [a2 × a3 | a3 × a1 | a1 × a2] / det A",
        /// A normal moved.
        Normal => "for each normal n:  n' = N · (n, 0), then n' / |n'|",
        /// The wrong way, for comparison.
        Wrong => "    beside it M · (n, 0)                     -- wrong unless A is a turn times a number",
        /// The result.
        Return => "return M, the moved points and the unit normals",
    }
}

/// What is written for good: the matrix, each moved point, each moved unit normal.
#[derive(Debug, Clone, PartialEq)]
pub enum Written {
    /// The composite matrix.
    Matrix(Matrix<4>),
    /// A moved point (homogenized).
    Point([f64; 3]),
    /// A moved normal at unit length.
    Normal([f64; 3]),
}

/// A normal moved both ways.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MovedNormal {
    /// N · n before normalizing.
    pub raw: [f64; 3],
    /// N · n at unit length.
    pub unit: [f64; 3],
    /// M · n (the wrong way), once shown.
    pub wrong: Option<[f64; 3]>,
}

/// The values known after a line.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Compose3dState {
    /// The points.
    pub points: Vec<[f64; 3]>,
    /// The normals.
    pub normals: Vec<[f64; 3]>,
    /// The operations.
    pub ops: Vec<Op3d>,
    /// The running product and the operation being folded into it.
    pub composition: Composition<4>,
    /// Its unit axis, for a rotation about any axis.
    pub unit_axis: Option<[f64; 3]>,
    /// The point being moved, if any.
    pub point: Option<usize>,
    /// Each point moved so far, as (X, Y, Z, W).
    pub moved: Vec<[f64; 4]>,
    /// det A, once formed.
    pub det: Option<f64>,
    /// N = (M^-1)^T, once formed.
    pub inverse_t: Option<Matrix<4>>,
    /// The normal being moved, if any.
    pub normal: Option<usize>,
    /// Each normal moved so far.
    pub moved_normals: Vec<MovedNormal>,
    /// Whether the result has been returned.
    pub returned: bool,
}

/// Records the composition, the moved points and the moved normals line by line.
#[allow(
    clippy::too_many_lines,
    reason = "the listing's lines in order, each with its narration"
)]
pub fn run(input: &Compose3dInput) -> TraceStepper<Compose3dState> {
    let mut st = Compose3dState {
        points: input.points.clone(),
        normals: input.normals.clone(),
        ops: input.ops.0.clone(),
        ..Compose3dState::default()
    };
    let mut rec = Recorder::new(
        format!(
            "Compose {} in space and apply them to {} and {}.",
            super::counted(st.ops.len(), "operation", "operations"),
            super::counted(st.points.len(), "point", "points"),
            super::counted(st.normals.len(), "normal", "normals")
        ),
        &st,
    );
    rec.line(
        Line::Start,
        "M = I, the 4x4 identity: the product of no operations moves nothing.",
        &st,
    );
    for k in 0..st.ops.len() {
        let op = st.ops[k];
        let m = op.matrix();
        st.composition.k = Some(k);
        st.composition.op_matrix = Some(m);
        st.unit_axis = None;
        rec.line(
            Line::OpMatrix,
            format!("M_{} = {}: {}.", k + 1, op.formula(), op.meaning()),
            &st,
        );
        if let Op3d::Rotate {
            degrees,
            axis: axis @ Axis::Vector(u),
            ..
        } = op
            && let Some(unit) = axis.unit()
        {
            st.unit_axis = Some(unit);
            let (s, c) = degrees.to_radians().sin_cos();
            let [ux, uy, uz] = unit;
            let right = uy * uz * (1.0 - c) - ux * s;
            let printed = uy * uz * (1.0 - c) + ux * s;
            rec.line(
                Line::Axis,
                format!(
                    "u = U / |U| = {} / {} = {}: (3.23) needs a unit axis. Its entry (2, 3) is \
                     u_y u_z (1 - cos θ) - u_x sin θ = {}; the script's + u_x sin θ would give {}, \
                     and that matrix would not even keep u fixed.",
                    homogeneous(u),
                    num(clean(super::vector::length(u))),
                    homogeneous(unit),
                    num(clean(right)),
                    num(clean(printed))
                ),
                &st,
            );
        }
        let count = st.ops.len();
        record_fold(
            &mut rec,
            &mut st,
            |st| &mut st.composition,
            (k, count, m),
            FoldLines {
                entry: Line::Entry,
                product: Line::Product,
            },
            Written::Matrix,
        );
    }
    st.composition.k = None;
    st.composition.op_matrix = None;
    st.unit_axis = None;
    for index in 0..st.points.len() {
        let [x, y, z] = st.points[index];
        let moved = st.composition.product.apply([x, y, z, 1.0]);
        st.point = Some(index);
        st.moved.push(moved);
        let w = moved[3];
        let cartesian = [moved[0] / w, moved[1] / w, moved[2] / w].map(clean);
        rec.write(
            Line::Point,
            Milestone::Write,
            format!(
                "{}' = M · {} = {}: each row of M times the column; W = {} because M's last row \
                 is (0, 0, 0, 1), as for every affine operation.",
                vertex_name("", index),
                homogeneous([x, y, z, 1.0]),
                homogeneous(moved),
                num(clean(w))
            ),
            &st,
            vec![Written::Point(cartesian)],
        );
    }
    st.point = None;
    if !st.normals.is_empty()
        && let Some((det, n)) = inverse_transpose(&st.composition.product)
    {
        record_normals(&mut rec, &mut st, det, n);
    }
    st.normal = None;
    st.returned = true;
    rec.write(
        Line::Return,
        Milestone::Phase,
        return_note(&st),
        &st,
        Vec::new(),
    );
    rec.finish()
}

/// Records det A, N = (M^-1)^T and every normal moved both ways.
fn record_normals(
    rec: &mut Recorder<Compose3dState>,
    st: &mut Compose3dState,
    det: f64,
    n: Matrix<4>,
) {
    st.det = Some(det);
    let sense = if det < 0.0 {
        " It is negative: M mirrors, a right-handed system becomes a left-handed one."
    } else {
        ""
    };
    rec.line(
        Line::Det,
        format!(
            "det A = a1 · (a2 × a3) = {}: not 0, so M has an inverse.{sense}",
            num(clean(det))
        ),
        st,
    );
    st.inverse_t = Some(n);
    rec.line(
        Line::InverseT,
        "The columns of (A^-1)^T are a2 × a3, a3 × a1 and a1 × a2 over det A: each is \
         perpendicular to two columns of A, the moved axis directions. The translation does not \
         enter, since a direction has W = 0.",
        st,
    );
    for index in 0..st.normals.len() {
        let normal = st.normals[index];
        let raw = direction(&n, normal);
        let unit = normalized(raw).unwrap_or_default().map(clean);
        st.normal = Some(index);
        st.moved_normals.push(MovedNormal {
            raw,
            unit,
            wrong: None,
        });
        let at = if index < st.points.len() {
            vertex_name("", index)
        } else {
            "the centroid".to_owned()
        };
        let angles = st.angles(index);
        let measured = angles.as_ref().map_or_else(
            || " There is no edge to measure it against.".to_owned(),
            |(edge, [before, after, _])| {
                format!(
                    " With the moved edge {} it makes {} (n made {} with {edge}).",
                    moved_edge(edge),
                    Compose3dState::degrees(*after),
                    Compose3dState::degrees(*before)
                )
            },
        );
        rec.write(
            Line::Normal,
            Milestone::Write,
            format!(
                "n{} = {} at {at}: N · n{} = {}, at unit length {}.{measured}",
                index + 1,
                homogeneous(normal),
                index + 1,
                homogeneous(raw.map(clean)),
                homogeneous(unit)
            ),
            st,
            vec![Written::Normal(unit)],
        );
        let wrong = direction(&st.composition.product, normal);
        if let Some(moved) = st.moved_normals.get_mut(index) {
            moved.wrong = Some(wrong);
        }
        let agree = angle_degrees(wrong, raw).is_some_and(|a| a < 1e-6);
        let verdict = match st.angles(index) {
            Some((edge, [_, _, wrong_angle])) if !agree => format!(
                " It makes {} with {}: it is no longer perpendicular to the moved face, so it \
                 would light the surface wrongly.",
                Compose3dState::degrees(wrong_angle),
                moved_edge(&edge)
            ),
            _ if agree => " For this normal it points the same way as N · n (up to length), \
                           so M n would do here; in general it does not."
                .to_owned(),
            _ => " It points another way than N · n.".to_owned(),
        };
        rec.line(
            Line::Wrong,
            format!(
                "Beside it the wrong M · n{} = {}.{verdict}",
                index + 1,
                homogeneous(wrong.map(clean))
            ),
            st,
        );
    }
}

/// The moved edge's name: `A'B'` for `AB`.
fn moved_edge(edge: &str) -> String {
    let mut name = String::new();
    for c in edge.chars() {
        if c.is_ascii_uppercase() && !name.is_empty() {
            name.push('\'');
        }
        name.push(c);
    }
    name.push('\'');
    name
}

/// The last narration: what was computed and whether M n would have done.
fn return_note(st: &Compose3dState) -> String {
    if st.normals.is_empty() {
        return "Done: M and the moved points (no normals given).".to_owned();
    }
    let differ = st.moved_normals.iter().any(|m| {
        m.wrong
            .and_then(|w| angle_degrees(w, m.raw))
            .is_some_and(|a| a > 1e-6)
    });
    if differ {
        "Done: the normals moved by (M^-1)^T stay perpendicular to the moved surface; M n \
         does not, because M stretches unevenly."
            .to_owned()
    } else {
        "Done: for the normals given M n points the same way as (M^-1)^T n; under a \
         non-uniform scale or a shear they part for most normals."
            .to_owned()
    }
}

impl AlgorithmSpec for Compose3d {
    type Input = Compose3dInput;
    type Stepper = TraceStepper<Compose3dState>;

    const META: Meta = Meta {
        id: "transform.compose_3d",
        title: "Composite 3D transformations",
        section: "3.4",
        chapter: crate::chapters::TRANSFORMATIONS,
    };

    fn example_input() -> Compose3dInput {
        presets::normal_under_scale()
    }

    fn presets() -> Vec<(&'static str, Compose3dInput)> {
        vec![
            (
                "normal under non-uniform scale",
                presets::normal_under_scale(),
            ),
            (
                "rotate about an axis through a point",
                presets::rotate_about_axis_through_point(),
            ),
            ("3.4.8 align P1P2 with z", presets::align_with_z()),
            (
                "mirror into the left system",
                presets::mirror_into_left_system(),
            ),
        ]
    }

    fn listing(_input: &Compose3dInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &Compose3dInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(input: &Compose3dInput, items: &[Written]) -> Value {
        let matrix = items.iter().find_map(|item| match item {
            Written::Matrix(m) => Some(m.to_json()),
            _ => None,
        });
        let points: Vec<[f64; 3]> = items
            .iter()
            .filter_map(|item| match item {
                Written::Point(p) => Some(*p),
                _ => None,
            })
            .collect();
        let normals: Vec<[f64; 3]> = items
            .iter()
            .filter_map(|item| match item {
                Written::Normal(n) => Some(*n),
                _ => None,
            })
            .collect();
        let points_done = points.len() == input.points.len();
        let normals = (points_done && normals.len() == input.normals.len()).then_some(normals);
        let points = points_done.then_some(points);
        json!({ "matrix": matrix, "points": points, "normals": normals })
    }
}

/// The presets: normals under a non-uniform scale, (3.23), the script's 3.4.8 and (3.24).
pub mod presets {
    use super::super::ops3d::{Axis, Coord, Op3d, Ops3d};
    use super::Compose3dInput;

    /// A square face in the plane x + y = 2 (its normal (1, 1, 0) / √2), stretched in x: the
    /// face turns, and M n leaves it while (M^-1)^T n stays perpendicular.
    pub fn normal_under_scale() -> Compose3dInput {
        Compose3dInput {
            points: vec![
                [2.0, 0.0, 0.0],
                [0.0, 2.0, 0.0],
                [0.0, 2.0, 2.82843],
                [2.0, 0.0, 2.82843],
            ],
            normals: vec![[1.0, 1.0, 0.0]],
            ops: Ops3d(vec![Op3d::Scale {
                factors: [2.0, 1.0, 1.0],
                about: None,
            }]),
        }
    }

    /// A triangle turned by 60° about U = (1, 2, 2) through (1, 1, 0), with (3.23) corrected.
    pub fn rotate_about_axis_through_point() -> Compose3dInput {
        Compose3dInput {
            points: vec![[0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]],
            normals: vec![[0.0, 0.0, 1.0]],
            ops: Ops3d(vec![Op3d::Rotate {
                degrees: 60.0,
                axis: Axis::Vector([1.0, 2.0, 2.0]),
                through: Some([1.0, 1.0, 0.0]),
            }]),
        }
    }

    /// Script 3.4.8 with P1 = (1, 2, 3), P2 = (4, 6, 5), P3 = (2, 7, -1): P1 to the origin, then
    /// `R_y(θ - 90°)`, `R_x(φ)` and `R_z(α)` put P1P2 on the z axis and P3 in the y-z plane. The normal
    /// of the triangle ends up along the x axis.
    pub fn align_with_z() -> Compose3dInput {
        let rotate = |degrees, coord| Op3d::Rotate {
            degrees,
            axis: Axis::Named(coord),
            through: None,
        };
        Compose3dInput {
            points: vec![[1.0, 2.0, 3.0], [4.0, 6.0, 5.0], [2.0, 7.0, -1.0]],
            normals: vec![[-26.0, 14.0, 11.0]],
            ops: Ops3d(vec![
                Op3d::Translate([-1.0, -2.0, -3.0]),
                rotate(-56.3099, Coord::Y),
                rotate(47.9689, Coord::X),
                rotate(41.5720, Coord::Z),
            ]),
        }
    }

    /// (3.24): negating z changes between the right- and the left-handed system.
    pub fn mirror_into_left_system() -> Compose3dInput {
        Compose3dInput {
            points: vec![[0.0, 0.0, 1.0], [2.0, 0.0, 2.0], [0.0, 2.0, 3.0]],
            normals: vec![[-2.0, -4.0, 4.0]],
            ops: Ops3d(vec![Op3d::Mirror(Coord::Z)]),
        }
    }
}

#[cfg(test)]
mod tests;
